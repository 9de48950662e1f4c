//! One storage word as the machine holds it internally: a sign and a magnitude below 10^10
//! packed in a `u64`, with −0 kept, plus a flag for a word whose bi-quinary code failed the
//! validity check (its digits are kept beside, by the storage unit that holds it).
//!
//! Every word enters the machine through [`Cell::from_word`], which validity-checks each digit
//! once; the arithmetic then works on the checked magnitude. A flagged cell stops the machine
//! with a validity check when it is read.

use biquinary::Word;

/// A word: bit 63 = minus, bit 62 = invalid code, bits 0..=61 = magnitude (< 10^10).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub(crate) struct Cell(u64);

const NEG: u64 = 1 << 63;
const FAULT: u64 = 1 << 62;
const MAG: u64 = FAULT - 1;

/// 10^10.
pub(crate) const D10: u64 = 10_000_000_000;

impl Cell {
    /// +0.
    pub(crate) const ZERO: Cell = Cell(0);

    /// A word of magnitude `mag` (< 10^10) and the given sign.
    #[inline]
    pub(crate) const fn new(negative: bool, mag: u64) -> Cell {
        Cell(if negative { NEG | mag } else { mag })
    }

    /// A signed value (|v| < 10^10); 0 is +0.
    #[inline]
    pub(crate) const fn from_i64(v: i64) -> Cell {
        Cell::new(v < 0, v.unsigned_abs())
    }

    /// A signed value with −0 when `v` is 0 and `minus_zero`.
    #[inline]
    pub(crate) const fn from_i64_mz(v: i64, minus_zero: bool) -> Cell {
        Cell::new(v < 0 || (v == 0 && minus_zero), v.unsigned_abs())
    }

    /// A cell flagged as holding an invalid code (the digits live in the owner's fault map).
    pub(crate) const FAULTY: Cell = Cell(FAULT);

    /// Convert a word, validity-checking it: `Err` gives the flagged cell and the bad position.
    #[inline]
    pub(crate) fn from_word(w: Word) -> Result<Cell, u8> {
        match w.magnitude() {
            Ok(m) => Ok(Cell::new(w.is_negative(), m)),
            Err(e) => Err(e.position),
        }
    }

    /// The word (for a flagged cell, the caller substitutes the stored faulty word).
    pub(crate) fn to_word(self) -> Word {
        Word::from_magnitude(self.is_negative(), self.mag()).unwrap_or(Word::ZERO)
    }

    /// Magnitude.
    #[inline]
    pub(crate) const fn mag(self) -> u64 {
        self.0 & MAG
    }

    /// Minus sign (including −0).
    #[inline]
    pub(crate) const fn is_negative(self) -> bool {
        self.0 & NEG != 0
    }

    /// Holds an invalid code.
    #[inline]
    pub(crate) const fn is_faulty(self) -> bool {
        self.0 & FAULT != 0
    }

    /// The signed value (−0 gives 0).
    #[inline]
    pub(crate) const fn signed(self) -> i64 {
        let m = self.mag() as i64;
        if self.is_negative() {
            -m
        } else {
            m
        }
    }

    /// −0.
    #[inline]
    pub(crate) const fn is_minus_zero(self) -> bool {
        self.0 == NEG
    }

    /// Same magnitude, sign flipped (+0 becomes −0).
    #[inline]
    pub(crate) const fn negated(self) -> Cell {
        Cell(self.0 ^ NEG)
    }

    /// Same magnitude, plus sign.
    #[inline]
    pub(crate) const fn abs(self) -> Cell {
        Cell(self.0 & !NEG)
    }

    /// Digit at position `pos` (1..=10) of the magnitude.
    #[inline]
    pub(crate) const fn digit(self, pos: u32) -> u64 {
        (self.mag() / 10u64.pow(pos - 1)) % 10
    }

    /// This word with digit positions `hi..=lo` replaced by the same positions of `from`.
    #[inline]
    pub(crate) const fn with_field_of(self, from: u64, hi: u32, lo: u32) -> Cell {
        let unit = 10u64.pow(lo - 1);
        let span = 10u64.pow(hi - lo + 1) * unit;
        let m = self.mag();
        let kept = m - (m / unit % (span / unit)) * unit;
        let put = (from / unit % (span / unit)) * unit;
        Cell::new(self.is_negative(), kept + put)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_fields() {
        let w: Word = "0000000042-".parse().unwrap();
        let c = Cell::from_word(w).unwrap();
        assert_eq!(c.signed(), -42);
        assert_eq!(c.to_word(), w);
        assert!(Cell::from_word(Word::MINUS_ZERO).unwrap().is_minus_zero());
        let d = Cell::new(true, 1_122_334_455).with_field_of(9_988_776_655, 8, 5);
        assert_eq!(d, Cell::new(true, 1_188_774_455));
        let d = Cell::new(false, 1_122_334_455).with_field_of(9_988_776_655, 4, 1);
        assert_eq!(d.mag(), 1_122_336_655);
        assert_eq!(Cell::new(false, 1_234_567_890).digit(10), 1);
        assert_eq!(Cell::new(false, 1_234_567_890).digit(1), 0);
        assert_eq!(D10, 10u64.pow(10));
    }
}
