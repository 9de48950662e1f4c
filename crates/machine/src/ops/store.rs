//! Stores (STL, STU, SDA, SIA, STD): the distributor takes the value and is written to the DA
//! (MACHINE.md §2.5). The control unit charges the wait for the drum. A half of an accumulator
//! whose digits are known valid is stored as a word known to pass the operand check.

use crate::control::{Done, Exec, Instr};
use crate::Machine;

impl Machine {
    /// STL.
    #[inline]
    pub(super) fn store_lower(&mut self, x: &Instr) -> Exec {
        self.dist = self.acc.lower();
        self.store_word_checked(x.da, self.dist, self.acc.core().known_valid());
        Ok(Done::next(x.s0))
    }

    /// STU.
    #[inline]
    pub(super) fn store_upper(&mut self, x: &Instr) -> Exec {
        self.dist = self.acc.upper();
        self.store_word_checked(x.da, self.dist, self.acc.core().known_valid());
        Ok(Done::next(x.s0))
    }

    /// SDA (positions 8–5) / SIA (4–1): the lower half's digits replace those of the
    /// distributor, which keeps its sign.
    #[inline]
    pub(super) fn store_address(&mut self, x: &Instr, hi: u8, lo: u8) -> Exec {
        let lower = self.acc.lower();
        for pos in lo..=hi {
            self.dist = self.dist.with_digit(pos, lower.digit(pos));
        }
        self.store_word(x.da, self.dist);
        Ok(Done::next(x.s0))
    }

    /// STD.
    #[inline]
    pub(super) fn store_distributor(&mut self, x: &Instr) -> Exec {
        self.store_word(x.da, self.dist);
        Ok(Done::next(x.s0))
    }
}
