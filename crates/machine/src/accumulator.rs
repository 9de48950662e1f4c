//! The 20-digit accumulator: upper half (8003) and lower half (8002) with ONE sign.
//!
//! Held as SIMH holds it: two signed halves (|half| < 10^10) that arithmetic keeps at equal signs,
//! plus one −0 flag for the whole accumulator. Console deposits may set the halves with different
//! signs (SIMH allows it and the instruction vectors use it); the next add brings them together.
//! The digit-serial arithmetic lives in the `biquinary` crate for the arithmetic core; the machine
//! keeps the accumulator as checked binary numbers because every digit that can enter it has been
//! validity-checked on its way out of storage (see `cell`), which is what makes it fast.

use crate::cell::{Cell, D10};

/// 10^20 as u128.
pub(crate) const D20: u128 = (D10 as u128) * (D10 as u128);

/// The accumulator.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Accumulator {
    pub(crate) upper: i64,
    pub(crate) lower: i64,
    pub(crate) minus_zero: bool,
}

/// What an add did (for the overflow indicator and timing).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct AddResult {
    pub(crate) overflow: bool,
    pub(crate) complemented: bool,
    pub(crate) shortcut: bool,
}

impl Accumulator {
    /// Minus sign (a negative half, or −0).
    #[inline]
    pub(crate) fn is_negative(&self) -> bool {
        self.upper < 0 || self.lower < 0 || self.minus_zero
    }

    /// All 20 digits zero.
    #[inline]
    pub(crate) fn is_zero(&self) -> bool {
        self.upper == 0 && self.lower == 0
    }

    /// −0.
    #[inline]
    pub(crate) fn is_minus_zero(&self) -> bool {
        self.minus_zero && self.is_zero()
    }

    /// The upper half as read at 8003.
    #[inline]
    pub(crate) fn upper_cell(&self) -> Cell {
        Cell::from_i64_mz(self.upper, self.is_minus_zero())
    }

    /// The lower half as read at 8002.
    #[inline]
    pub(crate) fn lower_cell(&self) -> Cell {
        Cell::from_i64_mz(self.lower, self.is_minus_zero())
    }

    /// The 20-digit magnitude (halves assumed to agree in sign).
    #[inline]
    pub(crate) fn magnitude(&self) -> u128 {
        self.upper.unsigned_abs() as u128 * D10 as u128 + self.lower.unsigned_abs() as u128
    }

    /// Set from a sign and a 20-digit magnitude; a zero with a minus sign is −0.
    #[inline]
    pub(crate) fn set_magnitude(&mut self, negative: bool, mag: u128) {
        let hi = (mag / D10 as u128) as i64;
        let lo = (mag % D10 as u128) as i64;
        let s = if negative { -1 } else { 1 };
        self.upper = s * hi;
        self.lower = s * lo;
        self.minus_zero = negative && mag == 0;
    }

    /// Console deposit into the upper half (`d accup`).
    pub(crate) fn deposit_upper(&mut self, v: i64, minus_zero: bool) {
        self.upper = v;
        self.minus_zero = minus_zero && self.lower == 0;
    }

    /// Console deposit into the lower half (`d acclo`).
    pub(crate) fn deposit_lower(&mut self, v: i64, minus_zero: bool) {
        self.lower = v;
        self.minus_zero = minus_zero && self.upper == 0;
    }

    /// Reset-add: the signed value into one half, the other half 0; a zero result is +0.
    #[inline]
    pub(crate) fn reset_add(&mut self, v: i64, into_upper: bool) {
        if into_upper {
            self.upper = v;
            self.lower = 0;
        } else {
            self.upper = 0;
            self.lower = v;
        }
        self.minus_zero = false;
    }

    /// Add `op` (already negated / made absolute) × 10^10 or × 1 (MACHINE.md §2.1).
    #[inline]
    pub(crate) fn add(&mut self, op: Cell, into_upper: bool) -> AddResult {
        let mut r = AddResult::default();
        if op.is_minus_zero() && self.is_minus_zero() {
            r.shortcut = true;
            return r;
        }
        let d10 = D10 as i64;
        let (mut u, mut l) = (self.upper, self.lower);
        if into_upper {
            u += op.signed();
        } else {
            l += op.signed();
            if l >= d10 {
                l -= d10;
                u += 1;
            } else if l <= -d10 {
                l += d10;
                u -= 1;
            }
        }
        if u > 0 && l < 0 {
            u -= 1;
            l += d10;
            r.complemented = true;
        } else if u < 0 && l > 0 {
            u += 1;
            l -= d10;
            r.complemented = true;
        }
        if u >= d10 {
            u -= d10;
            r.overflow = true;
        } else if u <= -d10 {
            u += d10;
            r.overflow = true;
        }
        self.upper = u;
        self.lower = l;
        self.minus_zero = false;
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complement_brings_halves_to_one_sign() {
        let mut a = Accumulator {
            upper: 5,
            lower: 1,
            minus_zero: false,
        };
        let r = a.add(Cell::from_i64(-7), true);
        assert!(r.complemented && !r.overflow);
        assert_eq!((a.upper, a.lower), (-1, -9_999_999_999));
    }

    #[test]
    fn minus_zero_shortcut_and_magnitudes() {
        let mut a = Accumulator::default();
        a.set_magnitude(true, 0);
        assert!(a.is_minus_zero() && a.is_negative());
        assert!(a.add(Cell::new(true, 0), false).shortcut);
        assert!(a.is_minus_zero());
        a.set_magnitude(false, 12 * D10 as u128 + 5);
        assert_eq!((a.upper, a.lower), (12, 5));
        assert_eq!(a.magnitude(), 120_000_000_005);
    }
}
