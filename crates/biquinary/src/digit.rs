//! One decimal digit in the IBM 650's bi-quinary code.
//!
//! The 650 holds every digit on seven lines: two "bi" lines (worth 0 and 5) and five "quinary"
//! lines (worth 0, 1, 2, 3, 4). A valid digit has exactly one bi line and exactly one quinary line
//! on; its value is the sum of the two. Any other pattern is a *validity error*: the real machine
//! stops with a validity check when such a digit enters arithmetic or leaves storage.
//!
//! Bit layout of [`Digit::code`]: bit 0 = bi-0, bit 1 = bi-5, bits 2..=6 = quinary 0..=4.

use std::fmt;

/// A digit as the 650 holds it: a 7-bit bi-quinary code (possibly invalid).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(transparent)]
pub struct Digit(u8);

/// The bi-quinary codes of the digits 0..=9, indexed by value.
pub const CODES: [u8; 10] = {
    let mut t = [0u8; 10];
    let mut v = 0;
    while v < 10 {
        t[v] = (1 << (v / 5)) | (1 << (2 + v % 5));
        v += 1;
    }
    t
};

/// Value of every 7-bit code, or 0xFF for an invalid code (not exactly one bi and one quinary bit).
pub const VALUE_OF_CODE: [u8; 128] = {
    let mut t = [0xFFu8; 128];
    let mut v = 0;
    while v < 10 {
        t[CODES[v] as usize] = v as u8;
        v += 1;
    }
    t
};

impl Digit {
    /// The digit 0.
    pub const ZERO: Digit = Digit(CODES[0]);
    /// The digit 8 (the "branch" digit of BD ops).
    pub const EIGHT: Digit = Digit(CODES[8]);
    /// The digit 9.
    pub const NINE: Digit = Digit(CODES[9]);

    /// The digit with value `v`; `v` must be 0..=9 (values above 9 are reduced mod 10).
    #[inline]
    pub const fn from_value(v: u8) -> Digit {
        Digit(CODES[(v % 10) as usize])
    }

    /// A digit with an arbitrary 7-bit pattern, valid or not (used to inject faults in tests and to
    /// model a failing storage cell). Bits above the seventh are dropped.
    #[inline]
    pub const fn from_code(code: u8) -> Digit {
        Digit(code & 0x7F)
    }

    /// The raw 7-bit bi-quinary pattern.
    #[inline]
    pub const fn code(self) -> u8 {
        self.0
    }

    /// True when exactly one bi bit and exactly one quinary bit are on.
    #[inline]
    pub const fn is_valid(self) -> bool {
        VALUE_OF_CODE[self.0 as usize] != 0xFF
    }

    /// The value 0..=9, or `None` for an invalid code.
    #[inline]
    pub const fn value(self) -> Option<u8> {
        let v = VALUE_OF_CODE[self.0 as usize];
        if v == 0xFF {
            None
        } else {
            Some(v)
        }
    }

    /// The bi part: `true` when the 5-line is on.
    #[inline]
    pub const fn bi_five(self) -> bool {
        self.0 & 0b10 != 0
    }

    /// The quinary one-hot lines (bits 0..=4 for quinary 0..=4).
    #[inline]
    pub const fn quinary_lines(self) -> u8 {
        (self.0 >> 2) & 0x1F
    }
}

/// Ten digits from ten code bytes held in two lanes (positions 1–8 in `lo`, 9–10 in `hi`),
/// for the adder. The bytes must already be 7-bit codes (the adder's tables only hold such).
#[inline(always)]
pub(crate) const fn digits_from_lanes(lo: u64, hi: u16) -> [Digit; 10] {
    let b = lo.to_le_bytes();
    let h = hi.to_le_bytes();
    [
        Digit(b[0]),
        Digit(b[1]),
        Digit(b[2]),
        Digit(b[3]),
        Digit(b[4]),
        Digit(b[5]),
        Digit(b[6]),
        Digit(b[7]),
        Digit(h[0]),
        Digit(h[1]),
    ]
}

impl Default for Digit {
    fn default() -> Self {
        Digit::ZERO
    }
}

impl fmt::Debug for Digit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.value() {
            Some(v) => write!(f, "{v}"),
            None => write!(f, "<bad {:07b}>", self.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_round_trips_and_has_one_bi_one_quinary() {
        for v in 0..10u8 {
            let d = Digit::from_value(v);
            assert_eq!(d.value(), Some(v));
            assert_eq!((d.code() & 0b11).count_ones(), 1);
            assert_eq!(d.quinary_lines().count_ones(), 1);
            assert_eq!(d.bi_five(), v >= 5);
        }
    }

    #[test]
    fn only_ten_codes_are_valid() {
        let valid = (0..128u8)
            .filter(|&c| Digit::from_code(c).is_valid())
            .count();
        assert_eq!(valid, 10);
        assert_eq!(Digit::from_code(0).value(), None);
        assert_eq!(Digit::from_code(0b0000111).value(), None); // two bi bits
    }
}
