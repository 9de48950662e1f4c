//! Multiply (MPY 19) and divide (DIV 14, DVR 64) by digit, in SIMH's order of steps
//! (MACHINE.md §2.2, §2.3), with the counts of the 650's repeated additions and subtractions.
//!
//! Multiply with a zero lower half (MPY after a reset-add, FMP): the product by rows of digit
//! products on digit counts ([`crate::counts::product`]), the same result as the loop below
//! (nothing can overflow or meet a waiting multiplier digit: after k steps the partial product
//! is below 10^(10+k) and the waiting digits sit above it), the additions counted the same.
//!
//! Multiply otherwise: ten times, shift the 20-digit accumulator left one place; the digit that leaves the
//! top of the upper half is the next multiplier digit d, and the 650 adds the multiplicand into
//! the lower half (carrying into the upper) d times. Here the d additions are one: the partial
//! product d × multiplicand (one of the multiplicand's multiples, [`Multiples`], each formed
//! once by one addition of two smaller ones) is added once, and `additions` is still counted up by d (the timing depends on it). Adding d × m
//! once is the same as adding m d times unless the accumulator overflows on the way, which is
//! only possible with a non-zero original lower; then that digit's additions are redone one by
//! one, so that the multiply stops at exactly the addition that overflowed, as SIMH's does.
//!
//! Divide: ten times, shift left one place keeping the digit that leaves the upper half as an
//! 11th upper digit; the 650 then subtracts the divisor as often as it goes, stepping the lower
//! units digit each time. Here the quotient digit q is the number of the divisor's multiples
//! the 11-digit upper reaches, q × divisor is subtracted once, the units digit set to q and
//! `subtractions` counted up by q. The ten steps run on digit counts ([`crate::counts`]: the
//! codes are read once at the start and written once at the end); the literal steps on the
//! codes (a quotient digit by comparison on the lines, [`crate::adder::compare11`]) remain for
//! a step that would go ten times, which an upper below the divisor never reaches.

use crate::accumulator::check_operand;
use crate::adder::{
    add10, add10_wide, add_digit, increment10, is_zero10, key11, pair, pred_digit, sub10,
    succ_digit, Digits, ZEROS,
};
use crate::counts;
use crate::lines::PRODUCT;
use crate::{Accumulator, Digit, DivOutcome, DivideError, MulOutcome, Word};

/// The number of times a digit says to add (the 650's digit counter counts the code down).
#[inline]
fn count_of(d: Digit) -> u32 {
    d.value().unwrap_or(0) as u32
}

/// k × `base` for k = 1..=9 as 11-digit numbers (ten low digits and the 11th), each formed once,
/// when first needed, by one addition (see `make`).
pub(crate) struct Multiples {
    base: Digits,
    made: u16,
    low: [Digits; 10],
    top: [Digit; 10],
    /// The comparator keys of the multiples formed (`key11`), for the quotient digit search.
    keys: [(u64, u64); 10],
    /// The key of 10 × base, once formed (`made` bit 10).
    ten: (u64, u64),
}

impl Multiples {
    #[inline]
    pub(crate) fn new(base: &Digits) -> Multiples {
        Multiples {
            base: *base,
            made: 0,
            low: [ZEROS; 10],
            top: [Digit::ZERO; 10],
            keys: [(0, 0); 10],
            ten: (0, 0),
        }
    }

    /// k × base (1 ≤ k ≤ 9): (ten low digits, 11th digit).
    #[inline]
    pub(crate) fn get(&mut self, k: u32) -> (&Digits, Digit) {
        let k = k as usize;
        if self.made & (1 << k) == 0 {
            self.make(k);
        }
        (&self.low[k], self.top[k])
    }

    /// Form k × base with one ten-digit addition: from a multiple already formed when one
    /// serves ((k − 1) × base + base, or j × base + j × base for k = 2j), otherwise from the
    /// digit-product table (the units digits of the ten digit products plus their tens digits
    /// one place up). The 11th digits are added on the lines with the carry.
    #[inline(never)]
    fn make(&mut self, k: usize) {
        let made = |m: usize| m >= 1 && self.made & (1 << m) != 0;
        let (low, top) = if k == 1 {
            (self.base, Digit::ZERO)
        } else if made(k - 1) || (k.is_multiple_of(2) && made(k / 2)) {
            let (i, j) = if made(k - 1) {
                (k - 1, 1)
            } else {
                (k / 2, k / 2)
            };
            let (a, b) = if j == 1 {
                ((&self.low[i], self.top[i]), (&self.base, Digit::ZERO))
            } else {
                ((&self.low[i], self.top[i]), (&self.low[j], self.top[j]))
            };
            let (low, carry) = add10_wide(a.0, b.0, false);
            (low, add_digit(a.1, b.1, carry).0)
        } else {
            let mut units = ZEROS;
            let mut tens = ZEROS;
            let mut top = Digit::ZERO;
            for (i, d) in self.base.iter().enumerate() {
                let e = PRODUCT[pair(*d, Digit::from_value(k as u8))];
                units[i] = Digit::from_code(e as u8 & 0x7F);
                let t = Digit::from_code((e >> 7) as u8 & 0x7F);
                if i < 9 {
                    tens[i + 1] = t;
                } else {
                    top = t;
                }
            }
            let (low, carry) = add10_wide(&units, &tens, false);
            (low, if carry { succ_digit(top) } else { top })
        };
        self.low[k] = low;
        self.top[k] = top;
        self.keys[k] = key11(top, &low);
        self.made |= 1 << k;
    }

    /// The largest q in 0..=9 with q × base ≤ (eleventh, upper), or `None` when the 11-digit
    /// number is 10 × base or more (more than nine subtractions would go).
    #[inline]
    pub(crate) fn quotient_digit(&mut self, eleventh: Digit, upper: &Digits) -> Option<u32> {
        if self.made & (1 << 10) == 0 {
            // 10 × base: the base one place up.
            let mut ten = ZEROS;
            ten[1..].copy_from_slice(&self.base[..9]);
            self.ten = key11(self.base[9], &ten);
            self.made |= 1 << 10;
        }
        let n = key11(eleventh, upper);
        if n >= self.ten {
            return None;
        }
        let (mut lo, mut hi) = (0u32, 9u32);
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            if self.made & (1 << mid) == 0 {
                self.make(mid as usize);
            }
            if n < self.keys[mid as usize] {
                hi = mid - 1;
            } else {
                lo = mid;
            }
        }
        Some(lo)
    }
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

    /// The shift-and-add loop on magnitudes (signs are left to the caller), one partial product
    /// per multiplier digit.
    pub(crate) fn multiply_magnitudes(&mut self, m: &[Digit; 10]) -> MulOutcome {
        let mut outcome = MulOutcome::default();
        if is_zero10(&self.lower) {
            // Nothing can overflow or carry into a waiting multiplier digit: the product by
            // rows, the additions the 650 makes counted (the multiplier's digit sum).
            let u = counts::from_codes(&self.upper);
            outcome.additions = counts::digit_sum(u);
            let p = counts::product(u, counts::from_codes(m));
            self.upper = counts::to_codes((p >> 40) as u64);
            self.lower = counts::to_codes(p as u64 & counts::low(10));
            return outcome;
        }
        let mut multiples = Multiples::new(m);
        for _ in 0..10 {
            let digit = self.shift_left_digits(1);
            let d = count_of(digit);
            if d == 0 {
                continue;
            }
            let (low, top) = multiples.get(d);
            let (l, carry) = add10_wide(&self.lower, low, false);
            let mut t = ZEROS;
            t[0] = top;
            let (u, overflow) = add10(&self.upper, &t, carry);
            if overflow {
                // One of the d additions overflows: make them one by one, stopping there.
                self.add_repeatedly(m, d, &mut outcome);
                outcome.overflow = true;
                return outcome;
            }
            self.lower = l;
            self.upper = u;
            outcome.additions += d;
        }
        outcome
    }

    /// The 650's additions of one multiplier digit, one at a time, up to the one that
    /// overflows (which is counted and ends the multiply).
    #[cold]
    fn add_repeatedly(&mut self, m: &Digits, d: u32, outcome: &mut MulOutcome) {
        for _ in 0..d {
            outcome.additions += 1;
            let (l, carry) = add10(&self.lower, m, false);
            self.lower = l;
            let (u, overflow) = increment10(&self.upper, carry);
            self.upper = u;
            if overflow {
                return;
            }
        }
    }

    pub(crate) fn div(
        &mut self,
        divisor: Word,
        clear_upper: bool,
    ) -> Result<DivOutcome, DivideError> {
        check_operand(&divisor)?;
        self.check()?;
        let d = *divisor.digits();
        let (upper, dc) = (counts::from_codes(&self.upper), counts::from_codes(&d));
        // |divisor| ≤ |upper| (which includes a zero divisor) is a quotient overflow.
        if dc == 0 || upper >= dc {
            return Err(DivideError::Overflow);
        }
        let negative = self.negative != divisor.is_negative();
        let outcome = self.divide_magnitudes(upper, &d, dc);
        if clear_upper {
            self.upper = ZEROS;
        }
        self.negative = negative;
        self.plus_if_zero();
        Ok(outcome)
    }

    /// Ten shift-and-subtract steps on magnitudes; the upper must be below the divisor, so every
    /// quotient digit is at most 9. `upper` and `divisor` are the counts of the upper half and
    /// of `d`.
    fn divide_magnitudes(&mut self, upper: u64, d: &Digits, divisor: u64) -> DivOutcome {
        let lower = counts::from_codes(&self.lower);
        if let Some((upper, lower, subtractions)) = divide_by_counts(upper, lower, divisor) {
            (self.upper, self.lower) = (upper, lower);
            return DivOutcome { subtractions };
        }
        self.divide_step_by_step(d)
    }

    /// [`Accumulator::divide_magnitudes`] one step at a time, a quotient digit found by
    /// comparison with the divisor's multiples on the lines.
    #[cold]
    fn divide_step_by_step(&mut self, d: &Digits) -> DivOutcome {
        let mut outcome = DivOutcome::default();
        let mut multiples = Multiples::new(d);
        for _ in 0..10 {
            let eleventh = self.shift_left_digits(1);
            let Some(q) = multiples.quotient_digit(eleventh, &self.upper) else {
                // Not reached (the upper is below the divisor before every step, so at most
                // nine subtractions go); the literal loop keeps even that case exact.
                outcome.subtractions += self.subtract_repeatedly(eleventh, d);
                continue;
            };
            if q > 0 {
                let (low, _) = multiples.get(q);
                self.upper = sub10(&self.upper, low, false).0;
                self.lower[0] = Digit::from_value(q as u8);
                outcome.subtractions += q;
            }
        }
        outcome
    }

    /// Subtract `d` from the 11-digit `eleventh:upper` as often as it goes, one subtraction at
    /// a time, stepping the lower units digit; returns the number of subtractions.
    #[cold]
    fn subtract_repeatedly(&mut self, mut eleventh: Digit, d: &Digits) -> u32 {
        let mut n = 0;
        loop {
            let (r, no_borrow) = sub10(&self.upper, d, false);
            if !no_borrow {
                let (e, had) = pred_digit(eleventh);
                if !had {
                    return n;
                }
                eleventh = e;
            }
            self.upper = r;
            self.lower[0] = succ_digit(self.lower[0]);
            n += 1;
        }
    }
}

/// The ten shift-and-subtract steps of [`Accumulator::divide_magnitudes`] with the partial
/// remainder as digit counts ([`crate::counts`]): each quotient digit is the number of the
/// divisor's multiples the 11-digit partial remainder reaches, its multiple subtracted once.
/// (remainder, quotient, subtractions); `None` (nothing done) if a step would take ten or more
/// subtractions, which the caller's literal loop then makes one by one.
fn divide_by_counts(upper: u64, lower: u64, d: u64) -> Option<(Digits, Digits, u32)> {
    let divisor = counts::Divisor::new(d);
    let (mut a, mut l) = (upper, lower);
    let mut subtractions = 0;
    for _ in 0..10 {
        // Shift left one place: the lower's top digit enters the upper, the upper's top digit
        // becomes the 11th.
        (a, l) = counts::shift_left(a, l);
        let (q, rest) = divisor.step(a)?;
        (a, l) = (rest, l | q as u64);
        subtractions += q;
    }
    Some((counts::to_codes(a), counts::to_codes(l), subtractions))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn digits(v: u64) -> Digits {
        *Word::from_magnitude(false, v).unwrap().digits()
    }

    fn value(top: Digit, low: &Digits) -> u64 {
        top.value().unwrap() as u64 * 10_000_000_000
            + Word::from_digits(*low, false).magnitude().unwrap()
    }

    const BASES: [u64; 8] = [
        1,
        7,
        9_999_999_999,
        1_234_567_891,
        5_000_000_000,
        987_654_321,
        1_111_111_111,
        9_090_909_090,
    ];

    proptest::proptest! {
        /// Where the steps by counts answer, they are the literal steps' answer.
        #[test]
        fn the_steps_by_counts_are_the_literal_steps(
            divisor in 1u64..10_000_000_000,
            upper in 0u64..10_000_000_000,
            lower in 0u64..10_000_000_000,
        ) {
            let upper = upper % divisor;
            let (u, l, d) = (digits(upper), digits(lower), digits(divisor));
            let got = divide_by_counts(
                counts::from_codes(&u),
                counts::from_codes(&l),
                counts::from_codes(&d),
            );
            proptest::prop_assert!(got.is_some(), "the upper is below the divisor: every step goes at most nine times");
            let mut acc = Accumulator { upper: u, lower: l, ..Accumulator::ZERO };
            let outcome = acc.divide_step_by_step(&d);
            proptest::prop_assert_eq!(got, Some((acc.upper, acc.lower, outcome.subtractions)));
            let n = upper as u128 * 10_000_000_000 + lower as u128;
            proptest::prop_assert_eq!(value(Digit::ZERO, &acc.lower) as u128, n / divisor as u128);
        }
    }

    #[test]
    fn multiples_are_exact_in_any_order_of_forming() {
        // ascending: each from the one below; descending: from the digit products; odd ones
        // first, then the even ones from their halves
        let orders: [[u32; 9]; 3] = [
            [1, 2, 3, 4, 5, 6, 7, 8, 9],
            [9, 8, 7, 6, 5, 4, 3, 2, 1],
            [1, 3, 5, 7, 9, 2, 4, 6, 8],
        ];
        for b in BASES {
            for order in orders {
                let mut m = Multiples::new(&digits(b));
                for k in order {
                    let (low, top) = m.get(k);
                    assert_eq!(value(top, low), b * k as u64, "{b} × {k}");
                }
            }
        }
    }

    #[test]
    fn the_quotient_digit_is_the_number_of_subtractions() {
        for b in BASES {
            let mut m = Multiples::new(&digits(b));
            for e in [0u64, 1, 3, 9] {
                for u in [0u64, 1, 4_999_999_999, 9_999_999_999, 123_456_789] {
                    let n = e * 10_000_000_000 + u;
                    let got = m.quotient_digit(Digit::from_value(e as u8), &digits(u));
                    let q = n / b;
                    assert_eq!(got, (q <= 9).then_some(q as u32), "{n} / {b}");
                }
            }
        }
    }

    #[test]
    fn the_line_comparator_orders_like_the_numbers() {
        use crate::adder::compare11;
        let vals = [
            0u64,
            1,
            4,
            5,
            9,
            10,
            45,
            54,
            99,
            4_999_999_999,
            5_000_000_000,
        ];
        for &a in &vals {
            for &b in &vals {
                for (ea, eb) in [(0u8, 0u8), (4, 5), (5, 4), (9, 9)] {
                    let na = ea as u64 * 10_000_000_000 + a;
                    let nb = eb as u64 * 10_000_000_000 + b;
                    let c = compare11(
                        Digit::from_value(ea),
                        &digits(a),
                        Digit::from_value(eb),
                        &digits(b),
                    );
                    assert_eq!(c, na.cmp(&nb), "{na} vs {nb}");
                }
            }
        }
    }
}
