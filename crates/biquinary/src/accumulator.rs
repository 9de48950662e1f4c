//! The 20-digit accumulator (upper half 8003, lower half 8002) with its single sign, and the
//! fixed-point arithmetic of the 650 done digit-serially on bi-quinary digits.
//!
//! CONTRACT (shared by the arithmetic core and the machine; the bodies are filled in by the core):
//! * The accumulator has ONE sign. It is −0 when every digit is 0 and the sign is minus.
//! * [`Accumulator::upper`] / [`Accumulator::lower`] give a half as a word carrying the common sign,
//!   except that a zero half of a non-zero accumulator reads as +0 (SIMH keeps the halves as two
//!   signed integers and one −0 flag for the whole accumulator).
//! * Operands arrive already negated / made absolute by the machine (`Word::negated`, `Word::abs`).
//! * All arithmetic validity-checks every digit it touches (operand and accumulator) and returns
//!   `Err(InvalidDigit)` before changing anything.
//! * Results that are zero get the + sign, except the documented −0 cases (MACHINE.md §2.1–2.4).

use crate::{Digit, InvalidDigit, Word};

/// The 20-digit accumulator.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub struct Accumulator {
    /// Upper half digits, units first.
    pub(crate) upper: [Digit; 10],
    /// Lower half digits, units first.
    pub(crate) lower: [Digit; 10],
    pub(crate) negative: bool,
}

/// What an add/subtract did, for the overflow indicator and for timing.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct AddOutcome {
    /// The upper half needed an 11th digit (kept modulo 10^10).
    pub overflow: bool,
    /// The halves had to be brought to a common sign by complementing ("sign flip", +2 word times).
    pub complemented: bool,
    /// The −0 + −0 special case: nothing happened (S = 0 in SIMH's timing).
    pub minus_zero_shortcut: bool,
}

/// What a multiply did.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct MulOutcome {
    /// Overflow (only possible when the lower half was non-zero before).
    pub overflow: bool,
    /// Number of additions of the multiplicand (the sum of the multiplier's digits, or fewer if
    /// the loop stopped at an overflow).
    pub additions: u32,
}

/// What a divide did.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct DivOutcome {
    /// Number of subtractions (the sum of the quotient's digits).
    pub subtractions: u32,
}

/// Why a divide did not happen.
#[derive(Clone, Copy, PartialEq, Eq, Debug, thiserror::Error)]
pub enum DivideError {
    /// Divisor zero or |divisor| <= |upper|: the 650 stops with overflow; accumulator unchanged.
    #[error("divide overflow")]
    Overflow,
    /// A digit failed the validity check.
    #[error(transparent)]
    Invalid(#[from] InvalidDigit),
}

/// What shift-left-and-count did.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct CountOutcome {
    /// The count reached 10 (overflow indicator set).
    pub overflow: bool,
    /// Places actually shifted (for timing).
    pub shifts: u32,
}

impl Accumulator {
    /// +0 in both halves.
    pub const ZERO: Accumulator = Accumulator {
        upper: [Digit::ZERO; 10],
        lower: [Digit::ZERO; 10],
        negative: false,
    };

    /// An accumulator from two halves' digits and one sign (the halves' own signs are ignored).
    pub fn from_halves(upper: Word, lower: Word, negative: bool) -> Accumulator {
        Accumulator {
            upper: *upper.digits(),
            lower: *lower.digits(),
            negative,
        }
    }

    /// The upper half with the common sign (a zero half of a non-zero accumulator reads +0).
    pub fn upper(&self) -> Word {
        todo!("core helper")
    }

    /// The lower half with the common sign (a zero half of a non-zero accumulator reads +0).
    pub fn lower(&self) -> Word {
        todo!("core helper")
    }

    /// True for a minus sign (including −0).
    pub fn is_negative(&self) -> bool {
        self.negative
    }

    /// True when all 20 digits are zero (either sign).
    pub fn is_zero(&self) -> bool {
        todo!("core helper")
    }

    /// True when the upper half is zero.
    pub fn upper_is_zero(&self) -> bool {
        todo!("core helper")
    }

    /// Validity-check all 20 digits (positions 1..=20; 11..=20 are the upper half).
    pub fn check(&self) -> Result<(), InvalidDigit> {
        todo!("core helper")
    }

    /// Reset-add: accumulator := operand in the upper (RAU/RSU) or lower (RAL/RSL/RAM/RSM) half,
    /// the other half 0. A zero result is +0.
    pub fn reset_add(&mut self, _operand: Word, _into_upper: bool) -> Result<(), InvalidDigit> {
        todo!("core helper")
    }

    /// Add `operand` × 10^10 (`into_upper`) or `operand` to the 20-digit accumulator (AU/SU/AL/SL/
    /// AML/SML after the machine has negated/abs'd the operand).
    pub fn add(&mut self, _operand: Word, _into_upper: bool) -> Result<AddOutcome, InvalidDigit> {
        todo!("core helper")
    }

    /// MPY: upper × operand → 20-digit product (plus the original lower × 10^10, MACHINE.md §2.2).
    pub fn multiply(&mut self, _operand: Word) -> Result<MulOutcome, InvalidDigit> {
        todo!("core helper")
    }

    /// DIV (`clear_upper` false) / DVR (true): 20-digit accumulator ÷ divisor, quotient → lower,
    /// remainder → upper (DVR then clears the upper).
    pub fn divide(
        &mut self,
        _divisor: Word,
        _clear_upper: bool,
    ) -> Result<DivOutcome, DivideError> {
        todo!("core helper")
    }

    /// SRT: shift right `n` places (0..=9), dropping digits.
    pub fn shift_right(&mut self, _n: u32) -> Result<(), InvalidDigit> {
        todo!("core helper")
    }

    /// SRD: shift right `n` places (0 means 10) and round on the last digit shifted out.
    pub fn shift_right_round(&mut self, _n: u32) -> Result<(), InvalidDigit> {
        todo!("core helper")
    }

    /// SLT: shift left `n` places (0..=9); no overflow.
    pub fn shift_left(&mut self, _n: u32) -> Result<(), InvalidDigit> {
        todo!("core helper")
    }

    /// SCT with the DA units digit `u` (MACHINE.md §2.4).
    pub fn shift_left_and_count(&mut self, _u: u32) -> Result<CountOutcome, InvalidDigit> {
        todo!("core helper")
    }

    /// Replace digits 8–5 of the lower half by `value`'s (TLU result).
    pub fn set_lower_address(&mut self, _value: u16) {
        todo!("core helper")
    }
}
