//! Branches (MACHINE.md §2.6): NZU, NZE, BMI, BOV, the 653's index-register branches and
//! branch-on-digit-8 (BD0…BD9). A taken branch continues at the DA and costs one word time more.

use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::Machine;
use isa::IndexReg;

impl Machine {
    /// NZU: upper half ≠ 0 (−0 counts as zero).
    #[inline]
    pub(super) fn branch_upper_non_zero(&mut self, x: &Instr) -> Exec {
        let taken = !self.acc.core().upper_is_zero();
        Ok(Done::branch(x.s0 + taken as u32, taken))
    }

    /// NZE: either half ≠ 0.
    #[inline]
    pub(super) fn branch_non_zero(&mut self, x: &Instr) -> Exec {
        let taken = !self.acc.core().is_zero();
        Ok(Done::branch(x.s0 + taken as u32, taken))
    }

    /// BMI: accumulator sign minus (including −0).
    #[inline]
    pub(super) fn branch_minus(&mut self, x: &Instr) -> Exec {
        let taken = self.acc.is_negative();
        Ok(Done::branch(x.s0 + taken as u32, taken))
    }

    /// BOV: overflow indicator on; always turns it off.
    #[inline]
    pub(super) fn branch_overflow(&mut self, x: &Instr) -> Exec {
        let taken = self.overflow;
        self.overflow = false;
        Ok(Done::branch(x.s0 + taken as u32, taken))
    }

    /// NZA/NZB/NZC (`minus` false) and BMA/BMB/BMC (`minus` true).
    pub(super) fn branch_index(&mut self, x: &Instr, r: IndexReg, minus: bool) -> Exec {
        let v = self.index.get(r.index());
        let taken = if minus { v < 0 } else { v != 0 };
        Ok(Done::branch(x.s0 + taken as u32, taken))
    }

    /// BD: digit 8 in the distributor position → branch; 9 → next; anything else stops.
    pub(super) fn branch_digit_8(&mut self, x: &Instr, position: u8) -> Exec {
        match self.dist.digit(position).value() {
            Some(8) => Ok(Done::branch(x.s0 + 1, true)),
            Some(9) => Ok(Done::branch(x.s0, false)),
            _ => Err(StopKind::ExecutionError),
        }
    }
}
