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
//!
//! Implementation (the core's side): every operation works on the digit codes through the
//! bi-quinary adder (private module `adder`) — add by complement addition, subtract by adding the
//! nine's complement plus one, recomplement when the sign changes — never by converting a word to
//! a binary number. Errors: operand digits are checked first (positions 1..=10), then the
//! accumulator (1..=20, upper half 11..=20), the highest bad position is named, and nothing
//! changes. The accumulator remembers that its digits are valid (every operation writes only
//! valid codes; [`Accumulator::from_halves`] checks the words it is given), so the per-operation
//! check of its 20 digits costs nothing in the common case.

use crate::adder::{
    add10_assign, all_valid10, first_invalid10, is_zero10, nines10_assign, sub10_assign,
    tens10_assign, units_step, Digits, ZEROS,
};
use crate::{Digit, InvalidDigit, Word};

/// The 20-digit accumulator.
///
/// Equality, hashing and `Debug` look at the digits and the sign only.
#[derive(Clone, Copy)]
pub struct Accumulator {
    /// Upper half digits, units first.
    pub(crate) upper: [Digit; 10],
    /// Lower half digits, units first.
    pub(crate) lower: [Digit; 10],
    pub(crate) negative: bool,
    /// All 20 digits are known to be valid codes: set when [`Accumulator::from_halves`] found
    /// them valid and by every operation (which only ever writes valid codes); `false` only
    /// means "not known", and [`Accumulator::check`] then examines every digit.
    pub(crate) valid: bool,
}

impl PartialEq for Accumulator {
    fn eq(&self, other: &Self) -> bool {
        (self.upper, self.lower, self.negative) == (other.upper, other.lower, other.negative)
    }
}

impl Eq for Accumulator {}

impl Default for Accumulator {
    fn default() -> Self {
        Accumulator::ZERO
    }
}

impl std::hash::Hash for Accumulator {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        (self.upper, self.lower, self.negative).hash(state);
    }
}

impl std::fmt::Debug for Accumulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Accumulator({} {})", self.upper(), self.lower())
    }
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
    /// SIMH's special case "upper 0, lower +1, operand −0": the result is −0 and no time is
    /// charged (S = 0, as for the add −0 shortcut). Added by the core; not in the first contract.
    pub minus_zero_shortcut: bool,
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
        valid: true,
    };

    /// An accumulator from two halves' digits and one sign (the halves' own signs are ignored).
    pub fn from_halves(upper: Word, lower: Word, negative: bool) -> Accumulator {
        Accumulator {
            upper: *upper.digits(),
            lower: *lower.digits(),
            negative,
            valid: upper.is_valid() && lower.is_valid(),
        }
    }

    /// The upper half with the common sign (a zero half of a non-zero accumulator reads +0).
    #[inline]
    pub fn upper(&self) -> Word {
        self.half_word(&self.upper, &self.lower)
    }

    /// The lower half with the common sign (a zero half of a non-zero accumulator reads +0).
    #[inline]
    pub fn lower(&self) -> Word {
        self.half_word(&self.lower, &self.upper)
    }

    /// True when all 20 digits are known to be valid codes (every operation keeps them so;
    /// only an accumulator built from words not known valid is not), so that a half read out
    /// of it passes the validity check.
    #[inline(always)]
    pub fn known_valid(&self) -> bool {
        self.valid
    }

    /// True for a minus sign (including −0).
    pub fn is_negative(&self) -> bool {
        self.negative
    }

    /// True when all 20 digits are zero (either sign).
    #[inline]
    pub fn is_zero(&self) -> bool {
        is_zero10(&self.upper) && is_zero10(&self.lower)
    }

    /// True when the upper half is zero.
    #[inline]
    pub fn upper_is_zero(&self) -> bool {
        is_zero10(&self.upper)
    }

    /// Validity-check all 20 digits (positions 1..=20; 11..=20 are the upper half).
    #[inline(always)]
    pub fn check(&self) -> Result<(), InvalidDigit> {
        if self.valid {
            Ok(())
        } else {
            self.check_every_digit()
        }
    }

    /// Reset-add: accumulator := operand in the upper (RAU/RSU) or lower (RAL/RSL/RAM/RSM) half,
    /// the other half 0. A zero result is +0 (RAU of −0, RSU of +0). The old contents are
    /// validity-checked too, as for every operation.
    #[inline]
    pub fn reset_add(&mut self, operand: Word, into_upper: bool) -> Result<(), InvalidDigit> {
        self.reset_add_signed(&operand, operand.is_negative(), into_upper)
    }

    /// [`Accumulator::reset_add`] of `operand`'s digits with the sign `negative` (the machine's
    /// negated or absolute operand, without making that word): the operand word is checked as
    /// it is (negating or taking the absolute value cannot make a faulty sign valid).
    #[inline]
    pub fn reset_add_signed(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
    ) -> Result<(), InvalidDigit> {
        check_operand(operand)?;
        self.reset_add_prechecked(operand, negative, into_upper)
    }

    /// [`Accumulator::reset_add_signed`] of an operand the caller has already validity-checked
    /// (a storage word that passed the check and has not been written since): only the old
    /// contents are checked. The caller answers for the check: given a word with an invalid
    /// code, the result is some accumulator, not a validity error.
    #[inline]
    pub fn reset_add_prechecked(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
    ) -> Result<(), InvalidDigit> {
        debug_assert!(operand.is_valid(), "a pre-checked operand is valid");
        self.check()?;
        let d = operand.digits();
        if into_upper {
            (self.upper, self.lower) = (*d, ZEROS);
        } else {
            (self.upper, self.lower) = (ZEROS, *d);
        }
        self.negative = negative && !is_zero10(d);
        Ok(())
    }

    /// Add `operand` × 10^10 (`into_upper`) or `operand` to the 20-digit accumulator (AU/SU/AL/SL/
    /// AML/SML after the machine has negated/abs'd the operand).
    ///
    /// Same signs add the magnitudes (a carry out of the upper half is the overflow, the upper
    /// keeps its low ten digits); different signs subtract, and a result of the other sign is
    /// recomplemented. `complemented` follows SIMH's "sign flip" (+2 word times): it is set when
    /// SIMH's two signed halves came out with opposite non-zero signs, i.e. an upper-half
    /// subtraction larger than the upper with a non-zero lower, or a lower-half subtraction
    /// larger than the lower with a non-zero upper (a unit is then borrowed across the halves).
    ///
    /// Operand positions are checked first (an error names position 1..=10 of the operand),
    /// then the accumulator (1..=20). The −0 shortcut applies whenever the operand is −0 and the
    /// accumulator is −0 (so an SU/SL of +0, once negated by the machine, also takes it); nothing
    /// changes and `minus_zero_shortcut` is set (S = 0).
    #[inline(always)]
    pub fn add(&mut self, operand: Word, into_upper: bool) -> Result<AddOutcome, InvalidDigit> {
        self.add_signed(&operand, operand.is_negative(), into_upper)
    }

    /// [`Accumulator::add`] of `operand`'s digits with the sign `negative` (the machine's
    /// negated or absolute operand, without making that word): the operand word is checked as
    /// it is (negating or taking the absolute value cannot make a faulty sign valid).
    #[inline(always)]
    pub fn add_signed(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
    ) -> Result<AddOutcome, InvalidDigit> {
        check_operand(operand)?;
        self.add_prechecked(operand, negative, into_upper)
    }

    /// [`Accumulator::add_signed`] of an operand the caller has already validity-checked (a
    /// storage word that passed the check and has not been written since): only the
    /// accumulator is checked. The caller answers for the check: given a word with an invalid
    /// code, the result is some sum, not a validity error.
    #[inline(always)]
    pub fn add_prechecked(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
    ) -> Result<AddOutcome, InvalidDigit> {
        debug_assert!(operand.is_valid(), "a pre-checked operand is valid");
        self.check()?;
        if self.step_checked(operand, negative, into_upper) {
            return Ok(AddOutcome::default());
        }
        let m = operand.digits();
        if negative && self.negative && is_zero10(m) && self.is_zero() {
            return Ok(AddOutcome {
                minus_zero_shortcut: true,
                ..AddOutcome::default()
            });
        }
        let same_sign = negative == self.negative;
        let outcome = match (same_sign, into_upper) {
            (true, true) => self.add_upper(m),
            (true, false) => self.add_lower(m),
            (false, true) => self.subtract_upper(m),
            (false, false) => self.subtract_lower(m),
        };
        self.plus_if_zero();
        Ok(outcome)
    }

    /// A counter's step (SU 1, AL 1: an operand significant in its units alone, whose carry or
    /// borrow does not leave the half) of a pre-checked operand, as
    /// [`Accumulator::add_prechecked`] would do it, when the accumulator is known valid: `true`
    /// when done (its outcome is no overflow, no complement: the op's fixed time), `false`
    /// when nothing was done (the caller then takes [`Accumulator::add_prechecked`], which also
    /// does the checks this leaves to it).
    #[inline(always)]
    pub fn counter_step_prechecked(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
    ) -> bool {
        debug_assert!(operand.is_valid(), "a pre-checked operand is valid");
        self.valid && self.step_checked(operand, negative, into_upper)
    }

    /// The counter's step of [`Accumulator::counter_step_prechecked`] on checked digits (the
    /// −0 shortcut's case, a −0 operand on a −0 accumulator, is left to the full add).
    #[inline(always)]
    fn step_checked(&mut self, operand: &Word, negative: bool, into_upper: bool) -> bool {
        let m = operand.digits();
        if negative && self.negative && is_zero10(m) && self.is_zero() {
            return false;
        }
        let same_sign = negative == self.negative;
        let half = if into_upper {
            &mut self.upper
        } else {
            &mut self.lower
        };
        if units_step(half, m, !same_sign) {
            // Only the digits the carry reached changed; a zero result is +0.
            self.plus_if_zero();
            return true;
        }
        false
    }

    /// MPY: upper × operand → 20-digit product (plus the original lower × 10^10, MACHINE.md §2.2).
    ///
    /// SIMH's loop exactly: ten times shift the 20-digit accumulator left one place and add the
    /// operand's magnitude into the lower half (carrying into the upper) as many times as the
    /// digit that left the top says; `additions` counts them (18 word times each). With a zero
    /// lower half the result is upper × operand; with a non-zero lower, carries can run into
    /// multiplier digits still waiting in the upper, so the result is exactly SIMH's loop, not
    /// always lower × 10^10 + upper × operand (the closed form in MACHINE.md). An addition that
    /// carries out of the top sets `overflow` and ends the multiply there. Sign: XOR; a zero
    /// product is +0, except SIMH's special case (upper 0, lower +1, operand −0 → −0,
    /// `minus_zero_shortcut`, S = 0).
    pub fn multiply(&mut self, operand: Word) -> Result<MulOutcome, InvalidDigit> {
        self.mpy(operand)
    }

    /// DIV (`clear_upper` false) / DVR (true): 20-digit accumulator ÷ divisor, quotient → lower,
    /// remainder → upper (DVR then clears the upper).
    ///
    /// `Err(Overflow)` (accumulator unchanged) for a zero divisor (+0 or −0) or |divisor| ≤
    /// |upper|; digits are checked before that test. Otherwise ten shift-and-subtract steps;
    /// `subtractions` is the sum of the quotient digits (18 word times each). Quotient and
    /// remainder take the sign XOR(dividend, divisor); an all-zero result is +0.
    pub fn divide(&mut self, divisor: Word, clear_upper: bool) -> Result<DivOutcome, DivideError> {
        self.div(divisor, clear_upper)
    }

    /// SRT: shift right `n` places (0..=9), dropping digits. Shifts keep the sign, so shifting
    /// every significant digit out of a negative accumulator leaves −0.
    pub fn shift_right(&mut self, n: u32) -> Result<(), InvalidDigit> {
        self.srt(n)
    }

    /// SRD: shift right `n` places (0 means 10) and round on the last digit shifted out: if it
    /// is 5 or more (its bi-5 line is on) 1 is added to the magnitude, carrying into the upper.
    pub fn shift_right_round(&mut self, n: u32) -> Result<(), InvalidDigit> {
        self.srd(n)
    }

    /// SLT: shift left `n` places (0..=9); no overflow.
    pub fn shift_left(&mut self, n: u32) -> Result<(), InvalidDigit> {
        self.slt(n)
    }

    /// SCT with the DA units digit `u` (MACHINE.md §2.4): the count starts at 0 (u = 0) or
    /// 10 − u and the shift stops at a non-zero top digit or at count 10 (`overflow`); digits
    /// 2–1 of the lower receive the count. The sign is kept, except that −0 becomes +0 (SIMH
    /// clears the −0 flag).
    pub fn shift_left_and_count(&mut self, u: u32) -> Result<CountOutcome, InvalidDigit> {
        self.sct(u)
    }

    /// Replace digits 8–5 of the lower half by `value`'s low four decimal digits (TLU result);
    /// the rest of the accumulator and the sign are unchanged.
    pub fn set_lower_address(&mut self, value: u16) {
        self.tlu_address(value)
    }
}

/// Validity-check an operand word (positions 1..=10).
#[inline(always)]
pub(crate) fn check_operand(w: &Word) -> Result<(), InvalidDigit> {
    if all_valid10(w.digits()) && w.sign_is_valid() {
        Ok(())
    } else {
        invalid_operand(w)
    }
}

#[cold]
#[inline(never)]
fn invalid_operand(w: &Word) -> Result<(), InvalidDigit> {
    w.check()
}

impl Accumulator {
    /// One half as a word with the common sign, or +0 if the half is zero and the other is not.
    #[inline]
    fn half_word(&self, half: &Digits, other: &Digits) -> Word {
        let negative = self.negative && (!is_zero10(half) || is_zero10(other));
        Word::from_digits(*half, negative)
    }

    /// The full check of all 20 digits (the accumulator was built from words not known valid).
    #[cold]
    #[inline(never)]
    fn check_every_digit(&self) -> Result<(), InvalidDigit> {
        if all_valid10(&self.upper) && all_valid10(&self.lower) {
            Ok(())
        } else {
            Err(self.invalid_position())
        }
    }

    /// The highest-order invalid accumulator position (20..=1). Only called after a failed check.
    pub(crate) fn invalid_position(&self) -> InvalidDigit {
        let (position, code) = match first_invalid10(&self.upper) {
            Some((p, c)) => (p + 10, c),
            None => first_invalid10(&self.lower).unwrap_or((0, 0)),
        };
        InvalidDigit { position, code }
    }

    /// Computed zeros are +0.
    #[inline]
    pub(crate) fn plus_if_zero(&mut self) {
        if self.negative && self.is_zero() {
            self.negative = false;
        }
    }

    /// |acc| += m × 10^10.
    #[inline]
    fn add_upper(&mut self, m: &Digits) -> AddOutcome {
        AddOutcome {
            overflow: add10_assign(&mut self.upper, m, false),
            ..AddOutcome::default()
        }
    }

    /// |acc| += m, carrying into the upper half.
    #[inline]
    fn add_lower(&mut self, m: &Digits) -> AddOutcome {
        let carry = add10_assign(&mut self.lower, m, false);
        AddOutcome {
            overflow: carry && add10_assign(&mut self.upper, &ZEROS, true),
            ..AddOutcome::default()
        }
    }

    /// |acc| −= m × 10^10; the sign changes if m × 10^10 > |acc|.
    #[inline]
    fn subtract_upper(&mut self, m: &Digits) -> AddOutcome {
        if sub10_assign(&mut self.upper, m, false) {
            return AddOutcome::default();
        }
        // The upper now holds U − m + 10^10: recomplement, and the sign changes.
        self.negative = !self.negative;
        if is_zero10(&self.lower) {
            tens10_assign(&mut self.upper);
            return AddOutcome::default();
        }
        // Halves of opposite signs: borrow one unit of the upper into the lower.
        nines10_assign(&mut self.upper);
        tens10_assign(&mut self.lower);
        AddOutcome {
            complemented: true,
            ..AddOutcome::default()
        }
    }

    /// |acc| −= m, borrowing from the upper half; the sign changes if m > |acc|.
    #[inline]
    fn subtract_lower(&mut self, m: &Digits) -> AddOutcome {
        if sub10_assign(&mut self.lower, m, false) {
            return AddOutcome::default();
        }
        if is_zero10(&self.upper) {
            tens10_assign(&mut self.lower);
            self.negative = !self.negative;
            return AddOutcome::default();
        }
        sub10_assign(&mut self.upper, &ZEROS, true);
        AddOutcome {
            complemented: true,
            ..AddOutcome::default()
        }
    }
}
