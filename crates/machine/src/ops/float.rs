//! The 653's floating point: FAD, FSB, FAM, FSM, UFA, FMP, FDV (MACHINE.md §2.8), done by the
//! `biquinary` crate's digit-serial routines on the accumulator and the distributor (which the
//! routines validity-check). FSB/FAM/FSM follow the real 653 (operand negated / made absolute
//! before the exponent alignment), not SIMH's exchange-order bug (docs/machine.md).

use crate::accumulator::Fault;
use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::Machine;
use biquinary::float::{self, AddKind, FloatDivideError};

impl Machine {
    /// FAD, FSB, FAM, FSM, UFA.
    #[inline(never)]
    pub(super) fn float_add(&mut self, x: &Instr, kind: AddKind) -> Exec {
        let operand = self.dist;
        let mut dist = self.dist;
        match self.acc.apply(|a| float::add(a, &mut dist, kind)) {
            Ok(out) => {
                self.dist = dist;
                self.overflow |= out.overflow;
                Ok(Done::next(x.s0 + out.word_times))
            }
            Err(e) => Err(self.fault_stop(x.da, Fault::locate(e, &operand))),
        }
    }

    /// FMP.
    #[inline(never)]
    pub(super) fn float_multiply(&mut self, x: &Instr) -> Exec {
        let dist = self.dist;
        match self.acc.apply(|a| float::multiply(a, &dist)) {
            Ok(out) => {
                self.overflow |= out.overflow;
                Ok(Done::next(x.s0 + out.word_times))
            }
            Err(e) => Err(self.fault_stop(x.da, Fault::locate(e, &dist))),
        }
    }

    /// FDV; a zero divisor mantissa always stops with overflow.
    #[inline(never)]
    pub(super) fn float_divide(&mut self, x: &Instr) -> Exec {
        let dist = self.dist;
        match self.acc.apply(|a| float::divide(a, &dist)) {
            Ok(out) => {
                self.overflow |= out.overflow;
                Ok(Done::next(x.s0 + out.word_times))
            }
            Err(FloatDivideError::DivideByZero) => {
                self.overflow = true;
                Err(StopKind::Overflow)
            }
            Err(FloatDivideError::Invalid(e)) => {
                Err(self.fault_stop(x.da, Fault::locate(e, &dist)))
            }
        }
    }
}
