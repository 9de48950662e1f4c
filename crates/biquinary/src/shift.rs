//! Shifts of the 20-digit accumulator (SRT 30, SRD 31, SLT 35, SCT 36) and the TLU address
//! insertion (MACHINE.md §2.4, §2.7). Shifting moves digit codes; the sign is always kept, so
//! shifting every significant digit out of a negative accumulator leaves −0.

use crate::adder::increment10;
use crate::{Accumulator, CountOutcome, Digit, InvalidDigit};

/// The 20 accumulator digits, units first (`[0..10]` lower, `[10..20]` upper).
pub(crate) type Digits20 = [Digit; 20];

impl Accumulator {
    /// All 20 digits, units first.
    #[inline]
    pub(crate) fn joined(&self) -> Digits20 {
        let mut d = [Digit::ZERO; 20];
        d[..10].copy_from_slice(&self.lower);
        d[10..].copy_from_slice(&self.upper);
        d
    }

    /// Store 20 digits, units first.
    #[inline]
    pub(crate) fn set_joined(&mut self, d: &Digits20) {
        self.lower.copy_from_slice(&d[..10]);
        self.upper.copy_from_slice(&d[10..]);
    }

    /// Shift left `n` places (zeros enter at the right); returns the digit that left the top
    /// last (zero when `n` is 0).
    #[inline]
    pub(crate) fn shift_left_digits(&mut self, n: usize) -> Digit {
        if n == 1 {
            // The multiply and divide loops' step: one place, in place.
            let out = self.upper[9];
            self.upper.copy_within(0..9, 1);
            self.upper[0] = self.lower[9];
            self.lower.copy_within(0..9, 1);
            self.lower[0] = Digit::ZERO;
            return out;
        }
        if n == 0 {
            return Digit::ZERO;
        }
        let d = self.joined();
        let mut out = [Digit::ZERO; 20];
        if n < 20 {
            out[n..].copy_from_slice(&d[..20 - n]);
        }
        self.set_joined(&out);
        if n <= 20 {
            d[20 - n]
        } else {
            Digit::ZERO
        }
    }

    /// Shift right `n` places (zeros enter at the top); returns the last digit shifted out
    /// (zero when `n` is 0).
    #[inline]
    pub(crate) fn shift_right_digits(&mut self, n: usize) -> Digit {
        if n == 0 {
            return Digit::ZERO;
        }
        let d = self.joined();
        let mut out = [Digit::ZERO; 20];
        if n < 20 {
            out[..20 - n].copy_from_slice(&d[n..]);
        }
        self.set_joined(&out);
        if n <= 20 {
            d[n - 1]
        } else {
            Digit::ZERO
        }
    }

    /// Add 1 to the magnitude of the lower half, carrying into the upper (no overflow is
    /// possible after a right shift).
    pub(crate) fn round_up_lower(&mut self) {
        let (l, carry) = increment10(&self.lower, true);
        self.lower = l;
        self.upper = increment10(&self.upper, carry).0;
    }

    pub(crate) fn srt(&mut self, n: u32) -> Result<(), InvalidDigit> {
        self.check()?;
        self.shift_right_digits(n as usize);
        Ok(())
    }

    pub(crate) fn srd(&mut self, n: u32) -> Result<(), InvalidDigit> {
        self.check()?;
        let places = if n == 0 { 10 } else { n as usize };
        // "≥ 5" is the bi-5 line of the last digit shifted out.
        if self.shift_right_digits(places).bi_five() {
            self.round_up_lower();
        }
        Ok(())
    }

    pub(crate) fn slt(&mut self, n: u32) -> Result<(), InvalidDigit> {
        self.check()?;
        self.shift_left_digits(n as usize);
        Ok(())
    }

    pub(crate) fn sct(&mut self, u: u32) -> Result<CountOutcome, InvalidDigit> {
        self.check()?;
        if self.negative && self.is_zero() {
            self.negative = false; // the −0 flag is cleared
        }
        let mut outcome = CountOutcome::default();
        if self.upper[9] != Digit::ZERO {
            self.set_low_count(0);
            return Ok(outcome);
        }
        let units = u % 10;
        let mut n = if units == 0 { 0 } else { 10 - units };
        loop {
            if n == 10 {
                outcome.overflow = true;
                break;
            }
            self.shift_left_digits(1);
            outcome.shifts += 1;
            n += 1;
            if self.upper[9] != Digit::ZERO {
                break;
            }
        }
        self.set_low_count(n);
        Ok(outcome)
    }

    /// Digits 2–1 of the lower half := the count `n` (0..=10, two digits).
    fn set_low_count(&mut self, n: u32) {
        self.lower[1] = Digit::from_value((n / 10) as u8);
        self.lower[0] = Digit::from_value((n % 10) as u8);
    }

    pub(crate) fn tlu_address(&mut self, value: u16) {
        let mut v = value;
        for pos in 4..8 {
            self.lower[pos] = Digit::from_value((v % 10) as u8);
            v /= 10;
        }
    }
}
