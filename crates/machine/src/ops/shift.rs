//! Shifts of the 20-digit accumulator: SRT, SRD, SLT and shift-and-count SCT (MACHINE.md §2.4),
//! done by the arithmetic core on the digits. The count is the units digit of the DA.

use crate::accumulator::Fault;
use crate::control::{Done, Exec, Instr};
use crate::Machine;
use biquinary::InvalidDigit;

impl Machine {
    /// The validity stop for an accumulator digit (shifts have no operand).
    #[cold]
    fn accumulator_fault(&self, x: &Instr, e: InvalidDigit) -> crate::stop::StopKind {
        self.fault_stop(x.da, Fault::Accumulator(e))
    }

    /// SRT.
    pub(super) fn shift_right(&mut self, x: &Instr) -> Exec {
        let n = (x.da % 10) as u32;
        if let Err(e) = self.acc.apply(|a| a.shift_right(n)) {
            return Err(self.accumulator_fault(x, e));
        }
        Ok(Done::next(x.s0 + 2 * n))
    }

    /// SRD: count 0 shifts 10 (but is charged as 0, as in SIMH); round on the last digit out.
    pub(super) fn shift_right_round(&mut self, x: &Instr) -> Exec {
        let u = (x.da % 10) as u32;
        if let Err(e) = self.acc.apply(|a| a.shift_right_round(u)) {
            return Err(self.accumulator_fault(x, e));
        }
        Ok(Done::next(x.s0 + 2 * u))
    }

    /// SLT: digits leaving the top are lost; no overflow.
    pub(super) fn shift_left(&mut self, x: &Instr) -> Exec {
        let n = (x.da % 10) as u32;
        if let Err(e) = self.acc.apply(|a| a.shift_left(n)) {
            return Err(self.accumulator_fault(x, e));
        }
        Ok(Done::next(x.s0 + 2 * n))
    }

    /// SCT: shift left until digit 20 is non-zero, counting from 10 − u (0 when u = 0); the
    /// count goes into the two low digits of the lower half; a count of 10 sets overflow.
    pub(super) fn shift_left_count(&mut self, x: &Instr) -> Exec {
        let u = (x.da % 10) as u32;
        let out = match self.acc.apply(|a| a.shift_left_and_count(u)) {
            Ok(out) => out,
            Err(e) => return Err(self.accumulator_fault(x, e)),
        };
        self.overflow |= out.overflow;
        Ok(Done::next(x.s0 + 2 * out.shifts))
    }
}
