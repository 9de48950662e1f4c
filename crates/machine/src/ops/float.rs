//! The 653's floating point: FAD, FSB, FAM, FSM, UFA, FMP, FDV (MACHINE.md §2.8), done by the
//! `biquinary` crate's digit-serial routines on a bi-quinary copy of the accumulator and the
//! distributor. FSB/FAM/FSM follow the real 653 (operand negated / made absolute before the
//! exponent alignment), not SIMH's exchange-order bug (docs/machine.md).

use crate::cell::Cell;
use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::timing::odd;
use crate::Machine;
use biquinary::float::{self, AddKind, FloatDivideError};
use biquinary::{Accumulator, Word};

impl Machine {
    /// The accumulator as the arithmetic core holds it.
    fn core_accumulator(&self) -> Accumulator {
        let a = &self.acc;
        let w = |v: i64| Word::from_magnitude(false, v.unsigned_abs()).unwrap_or(Word::ZERO);
        Accumulator::from_halves(w(a.upper), w(a.lower), a.is_negative())
    }

    /// Back from the core's accumulator.
    fn set_from_core(&mut self, a: &Accumulator) -> Result<(), StopKind> {
        let invalid = |e: biquinary::InvalidDigit| StopKind::Validity {
            address: 8003,
            position: e.position,
        };
        let hi = a.upper().magnitude().map_err(invalid)?;
        let lo = a.lower().magnitude().map_err(invalid)?;
        let mag = hi as u128 * crate::cell::D10 as u128 + lo as u128;
        self.acc.set_magnitude(a.is_negative(), mag);
        Ok(())
    }

    /// FAD, FSB, FAM, FSM, UFA.
    pub(super) fn float_add(&mut self, x: &Instr, kind: AddKind) -> Exec {
        let mut acc = self.core_accumulator();
        let mut dist = self.dist.to_word();
        let out = float::add(&mut acc, &mut dist, kind).map_err(|e| StopKind::Validity {
            address: 8001,
            position: e.position,
        })?;
        self.set_from_core(&acc)?;
        self.dist = Cell::from_word(dist).unwrap_or(Cell::ZERO);
        self.overflow |= out.overflow;
        Ok(Done::next(out.word_times + odd(x.p)))
    }

    /// FMP.
    pub(super) fn float_multiply(&mut self, x: &Instr) -> Exec {
        let mut acc = self.core_accumulator();
        let dist = self.dist.to_word();
        let out = float::multiply(&mut acc, &dist).map_err(|e| StopKind::Validity {
            address: 8001,
            position: e.position,
        })?;
        self.set_from_core(&acc)?;
        self.overflow |= out.overflow;
        Ok(Done::next(out.word_times + odd(x.p)))
    }

    /// FDV; a zero divisor mantissa always stops with overflow.
    pub(super) fn float_divide(&mut self, x: &Instr) -> Exec {
        let mut acc = self.core_accumulator();
        let dist = self.dist.to_word();
        match float::divide(&mut acc, &dist) {
            Ok(out) => {
                self.set_from_core(&acc)?;
                self.overflow |= out.overflow;
                Ok(Done::next(out.word_times + odd(x.p)))
            }
            Err(FloatDivideError::DivideByZero) => {
                self.overflow = true;
                Err(StopKind::Overflow)
            }
            Err(FloatDivideError::Invalid(e)) => Err(StopKind::Validity {
                address: 8001,
                position: e.position,
            }),
        }
    }
}
