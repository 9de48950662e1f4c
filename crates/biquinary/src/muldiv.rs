//! Multiply (MPY 19) by repeated digit-serial addition and divide (DIV 14, DVR 64) by repeated
//! digit-serial subtraction, exactly in SIMH's order of steps (MACHINE.md §2.2, §2.3).
//!
//! Multiply: ten times, shift the 20-digit accumulator left one place; the digit that leaves the
//! top of the upper half is the next multiplier digit, and the multiplicand is added into the
//! lower half (carrying into the upper) that many times. The result is therefore
//! original-lower × 10^10 + upper × operand; an overflow (only possible with a non-zero original
//! lower) stops the whole multiply at that addition, leaving the partial result.
//!
//! Divide: ten times, shift left one place keeping the digit that leaves the upper half as an
//! 11th upper digit, then subtract the divisor from the 11-digit upper as often as it goes,
//! stepping the lower units digit each time.

use crate::accumulator::check_operand;
use crate::adder::{
    add10, add10_wide, increment10, is_zero10, pred_digit, sub10, succ_digit, width10, ZEROS,
};
use crate::{Accumulator, Digit, DivOutcome, DivideError, MulOutcome, Word};

/// The number of times a digit says to add (the 650's digit counter counts the code down).
#[inline]
fn count_of(d: Digit) -> u32 {
    d.value().unwrap_or(0) as u32
}

impl Accumulator {
    pub(crate) fn mpy(&mut self, operand: Word) -> Result<MulOutcome, crate::InvalidDigit> {
        check_operand(&operand)?;
        self.check()?;
        let m = *operand.digits();
        let lower_is_one = self.lower[0] == Digit::from_value(1) && self.lower[1..] == ZEROS[1..];
        if operand.is_minus_zero() && !self.negative && self.upper_is_zero() && lower_is_one {
            // SIMH's special case (MACHINE.md §2.2): the result is −0, nothing is added.
            *self = Accumulator {
                negative: true,
                ..Accumulator::ZERO
            };
            return Ok(MulOutcome {
                minus_zero_shortcut: true,
                ..MulOutcome::default()
            });
        }
        let negative = self.negative != operand.is_negative();
        let outcome = self.multiply_magnitudes(&m);
        self.negative = negative;
        self.plus_if_zero();
        Ok(outcome)
    }

    /// The shift-and-add loop on magnitudes (signs are left to the caller).
    pub(crate) fn multiply_magnitudes(&mut self, m: &[Digit; 10]) -> MulOutcome {
        let mut outcome = MulOutcome::default();
        let wide = width10(m) >= 8;
        for _ in 0..10 {
            let digit = self.shift_left_digits(1);
            for _ in 0..count_of(digit) {
                outcome.additions += 1;
                let (l, carry) = if wide {
                    add10_wide(&self.lower, m, false)
                } else {
                    add10(&self.lower, m, false)
                };
                self.lower = l;
                let (u, overflow) = increment10(&self.upper, carry);
                self.upper = u;
                if overflow {
                    outcome.overflow = true;
                    return outcome;
                }
            }
        }
        outcome
    }

    pub(crate) fn div(
        &mut self,
        divisor: Word,
        clear_upper: bool,
    ) -> Result<DivOutcome, DivideError> {
        check_operand(&divisor)?;
        self.check()?;
        let d = *divisor.digits();
        // |divisor| ≤ |upper| (which includes a zero divisor) is a quotient overflow.
        if is_zero10(&d) || sub10(&self.upper, &d, false).1 {
            return Err(DivideError::Overflow);
        }
        let negative = self.negative != divisor.is_negative();
        let outcome = self.divide_magnitudes(&d);
        if clear_upper {
            self.upper = ZEROS;
        }
        self.negative = negative;
        self.plus_if_zero();
        Ok(outcome)
    }

    /// Ten shift-and-subtract steps on magnitudes; the upper must be below the divisor.
    pub(crate) fn divide_magnitudes(&mut self, d: &[Digit; 10]) -> DivOutcome {
        let mut outcome = DivOutcome::default();
        for _ in 0..10 {
            let mut eleventh = self.shift_left_digits(1);
            loop {
                let (r, no_borrow) = sub10(&self.upper, d, false);
                if !no_borrow {
                    // Borrow from the 11th digit, if it has anything to lend.
                    let (e, had) = pred_digit(eleventh);
                    if !had {
                        break;
                    }
                    eleventh = e;
                }
                self.upper = r;
                self.lower[0] = succ_digit(self.lower[0]);
                outcome.subtractions += 1;
            }
        }
        outcome
    }
}
