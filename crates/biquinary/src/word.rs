//! The 650 word: ten bi-quinary digits and a sign, with minus zero kept.
//!
//! Digit positions are numbered as in the 650 manual: 10 (leftmost, high order) down to 1 (units).
//! Internally `digits[0]` is position 1. Every conversion to a number checks validity and returns
//! an [`InvalidDigit`] error value naming the position; nothing here panics on bad codes.
//!
//! The sign is held as a checked code too, on two lines of which exactly one is on (like a
//! digit's two bi lines): [`SIGN_PLUS`] or [`SIGN_MINUS`]. Any single-bit fault in it leaves no
//! line or both lines on, which the validity check finds (reported as position 0, "the sign").
//! Negating swaps the two lines and taking the absolute value turns a minus into a plus, so
//! neither can turn a faulty sign into a valid one.

use crate::digit::{Digit, CODES, VALUE_OF_CODE};
use std::fmt;
use std::str::FromStr;

/// A digit (or the sign) that failed the validity check: which position and its raw code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}", describe_invalid(*position, *code))]
pub struct InvalidDigit {
    /// Digit position, 10 = high order, 1 = units (for the accumulator, 1..=20); 0 = the sign.
    pub position: u8,
    /// The 7-bit pattern found (for the sign, its 2-bit code).
    pub code: u8,
}

fn describe_invalid(position: u8, code: u8) -> String {
    if position == 0 {
        format!("validity check: the sign holds the invalid code {code:02b}")
    } else {
        format!("validity check: digit position {position} holds the invalid bi-quinary code {code:07b}")
    }
}

/// The sign code of a plus word: the plus line on.
pub const SIGN_PLUS: u8 = 0b01;
/// The sign code of a minus word: the minus line on.
pub const SIGN_MINUS: u8 = 0b10;

/// The sign code for a flag.
#[inline(always)]
const fn sign_code(negative: bool) -> u8 {
    if negative {
        SIGN_MINUS
    } else {
        SIGN_PLUS
    }
}

/// Error from parsing a word written as text.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseWordError {
    /// Not of the form `[+-]digits[+-]`, at most ten digits.
    #[error("not a 650 word: {0:?} (expected up to 10 digits with an optional sign, e.g. 0000000005+ or -12)")]
    Syntax(String),
}

/// One word of storage: 10 digits and a sign. `-0` is distinct from `+0`.
///
/// Laid out as 16 bytes aligned to 8 (digits at offset 0) so that a copy is two 8-byte moves and
/// the arithmetic's 8- and 2-byte reads of the digits are served straight from those stores.
/// The five bytes after the sign are an explicit, always-zero filler: with implicit padding the
/// compiler copies a word field by field (five moves) instead.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
#[repr(C, align(8))]
pub struct Word {
    /// `digits[i]` is digit position `i + 1` (units first).
    digits: [Digit; 10],
    /// [`SIGN_PLUS`] or [`SIGN_MINUS`] (anything else is a fault).
    sign: u8,
    /// Always zero (see above).
    fill: [u8; 5],
}

/// 10^10, the modulus of a word's magnitude.
pub const WORD_MODULUS: u64 = 10_000_000_000;

impl Default for Word {
    fn default() -> Self {
        Word::ZERO
    }
}

impl Word {
    /// +0.
    pub const ZERO: Word = Word {
        digits: [Digit::ZERO; 10],
        sign: SIGN_PLUS,
        fill: [0; 5],
    };
    /// -0.
    pub const MINUS_ZERO: Word = Word {
        digits: [Digit::ZERO; 10],
        sign: SIGN_MINUS,
        fill: [0; 5],
    };

    /// A word from its digits, high order first (`hi[0]` is position 10).
    pub fn from_digits_high_first(hi: [Digit; 10], negative: bool) -> Word {
        let mut digits = hi;
        digits.reverse();
        Word {
            digits,
            sign: sign_code(negative),
            fill: [0; 5],
        }
    }

    /// A word from its digits, units first (`lo[0]` is position 1).
    #[inline]
    pub const fn from_digits(lo: [Digit; 10], negative: bool) -> Word {
        Word {
            digits: lo,
            sign: sign_code(negative),
            fill: [0; 5],
        }
    }

    /// The digits, units first (`[0]` is position 1).
    #[inline]
    pub const fn digits(&self) -> &[Digit; 10] {
        &self.digits
    }

    /// A word of magnitude `m` (must be below 10^10) and the given sign; `None` if too large.
    /// This is a boundary conversion (cards, consoles, tests), not used by arithmetic.
    pub fn from_magnitude(negative: bool, m: u64) -> Option<Word> {
        if m >= WORD_MODULUS {
            return None;
        }
        let mut digits = [Digit::ZERO; 10];
        let mut x = m;
        for d in digits.iter_mut() {
            *d = Digit::from_value((x % 10) as u8);
            x /= 10;
        }
        Some(Word {
            digits,
            sign: sign_code(negative),
            fill: [0; 5],
        })
    }

    /// A word with the value `v` (|v| < 10^10); `None` if out of range. Zero is +0.
    pub fn from_i64(v: i64) -> Option<Word> {
        Word::from_magnitude(v < 0, v.unsigned_abs())
    }

    /// The magnitude as a number, validity-checked.
    pub fn magnitude(&self) -> Result<u64, InvalidDigit> {
        let mut m = 0u64;
        for pos in (1..=10u8).rev() {
            m = m * 10 + self.digit_value(pos)? as u64;
        }
        Ok(m)
    }

    /// The signed value (−0 gives 0), validity-checked.
    pub fn to_i64(&self) -> Result<i64, InvalidDigit> {
        let m = self.magnitude()? as i64;
        self.check_sign()?;
        Ok(if self.is_negative() { -m } else { m })
    }

    /// Check every digit, then the sign; the error names the highest-order bad digit position,
    /// or position 0 for a bad sign.
    pub fn check(&self) -> Result<(), InvalidDigit> {
        for pos in (1..=10u8).rev() {
            self.digit_value(pos)?;
        }
        self.check_sign()
    }

    /// Check the sign code alone (position 0).
    #[inline]
    pub fn check_sign(&self) -> Result<(), InvalidDigit> {
        if self.sign_is_valid() {
            Ok(())
        } else {
            Err(InvalidDigit {
                position: 0,
                code: self.sign,
            })
        }
    }

    /// True when every digit and the sign are valid codes (the ten codes examined at once).
    #[inline]
    pub fn is_valid(&self) -> bool {
        self.sign_is_valid() && crate::adder::all_valid10(&self.digits)
    }

    /// True when the sign is a valid code (exactly one of its two lines on).
    #[inline(always)]
    pub const fn sign_is_valid(&self) -> bool {
        self.sign == SIGN_PLUS || self.sign == SIGN_MINUS
    }

    /// The raw 2-bit sign code ([`SIGN_PLUS`], [`SIGN_MINUS`], or a fault).
    #[inline]
    pub const fn sign_code(&self) -> u8 {
        self.sign
    }

    /// This word with the raw sign code `code` (bits above the second dropped): a test hook for
    /// the validity check, like [`Digit::from_code`].
    #[inline]
    pub const fn with_sign_code(mut self, code: u8) -> Word {
        self.sign = code & 0b11;
        self
    }

    /// The digit at position `pos` (1..=10).
    #[inline]
    pub fn digit(&self, pos: u8) -> Digit {
        self.digits[(pos - 1) as usize]
    }

    /// The value of the digit at `pos` (1..=10), validity-checked.
    #[inline]
    pub fn digit_value(&self, pos: u8) -> Result<u8, InvalidDigit> {
        let d = self.digits[(pos - 1) as usize];
        match VALUE_OF_CODE[d.code() as usize] {
            0xFF => Err(InvalidDigit {
                position: pos,
                code: d.code(),
            }),
            v => Ok(v),
        }
    }

    /// This word with the digit at `pos` (1..=10) replaced.
    #[inline]
    pub fn with_digit(mut self, pos: u8, d: Digit) -> Word {
        self.digits[(pos - 1) as usize] = d;
        self
    }

    /// The number formed by digit positions `hi` down to `lo` (e.g. `field(8, 5)` is the data
    /// address of an instruction), validity-checked.
    #[inline]
    pub fn field(&self, hi: u8, lo: u8) -> Result<u32, InvalidDigit> {
        let mut v = 0u32;
        let mut pos = hi;
        while pos >= lo {
            v = v * 10 + self.digit_value(pos)? as u32;
            pos -= 1;
        }
        Ok(v)
    }

    /// This word with positions `hi..=lo` set to the low digits of `value` (sign unchanged).
    pub fn with_field(mut self, hi: u8, lo: u8, value: u32) -> Word {
        let mut v = value;
        for pos in lo..=hi {
            self.digits[(pos - 1) as usize] = Digit::from_value((v % 10) as u8);
            v /= 10;
        }
        self
    }

    /// An instruction word `op DDDD IIII`, positive.
    pub fn instruction(op: u8, da: u16, ia: u16) -> Word {
        Word::ZERO
            .with_field(10, 9, op as u32)
            .with_field(8, 5, da as u32)
            .with_field(4, 1, ia as u32)
    }

    /// True for a negative word (including −0): the minus line is on.
    #[inline]
    pub const fn is_negative(&self) -> bool {
        self.sign & SIGN_MINUS != 0
    }

    /// True when all ten digits are the zero code (either sign).
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.digits.iter().all(|d| d.code() == CODES[0])
    }

    /// True for −0.
    #[inline]
    pub fn is_minus_zero(&self) -> bool {
        self.sign == SIGN_MINUS && self.is_zero()
    }

    /// The same digits with the given sign.
    #[inline]
    pub const fn with_sign(mut self, negative: bool) -> Word {
        self.sign = sign_code(negative);
        self
    }

    /// The same digits with the opposite sign (+0 becomes −0): the two sign lines swap, so a
    /// faulty sign stays faulty.
    #[inline]
    pub const fn negated(mut self) -> Word {
        self.sign = ((self.sign & 1) << 1) | (self.sign >> 1);
        self
    }

    /// The same digits with a plus sign (a faulty sign stays faulty).
    #[inline]
    pub const fn abs(mut self) -> Word {
        if self.sign == SIGN_MINUS {
            self.sign = SIGN_PLUS;
        }
        self
    }

    /// Format as SIMH does: ten digits then the sign, `0000000005+`. Invalid digits show as `?`.
    pub fn to_simh_string(&self) -> String {
        let mut s = String::with_capacity(11);
        for pos in (1..=10u8).rev() {
            match self.digit(pos).value() {
                Some(v) => s.push((b'0' + v) as char),
                None => s.push('?'),
            }
        }
        s.push(match self.sign {
            SIGN_PLUS => '+',
            SIGN_MINUS => '-',
            _ => '?',
        });
        s
    }
}

impl fmt::Display for Word {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_simh_string())
    }
}

impl fmt::Debug for Word {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Word({})", self.to_simh_string())
    }
}

impl FromStr for Word {
    type Err = ParseWordError;

    /// Accepts `0000000005+`, `0000000005-`, `-0000000005`, `+5`, `5`, `-0` (leading or trailing
    /// sign, 1 to 10 digits, right-justified).
    fn from_str(s: &str) -> Result<Word, ParseWordError> {
        let t = s.trim();
        let err = || ParseWordError::Syntax(s.to_string());
        let (mut body, mut negative) = (t, false);
        if let Some(rest) = body.strip_prefix('-') {
            body = rest;
            negative = true;
        } else if let Some(rest) = body.strip_prefix('+') {
            body = rest;
        }
        if let Some(rest) = body.strip_suffix('-') {
            if negative || t.starts_with('+') {
                return Err(err());
            }
            body = rest;
            negative = true;
        } else if let Some(rest) = body.strip_suffix('+') {
            if t.starts_with('-') || t.starts_with('+') {
                return Err(err());
            }
            body = rest;
        }
        if body.is_empty() || body.len() > 10 || !body.bytes().all(|b| b.is_ascii_digit()) {
            return Err(err());
        }
        let m: u64 = body.parse().map_err(|_| err())?;
        Word::from_magnitude(negative, m).ok_or_else(err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_print() {
        let w: Word = "0000000005+".parse().unwrap();
        assert_eq!(w.to_i64().unwrap(), 5);
        assert_eq!("-0".parse::<Word>().unwrap(), Word::MINUS_ZERO);
        assert_eq!(
            "-0000000042".parse::<Word>().unwrap().to_string(),
            "0000000042-"
        );
        assert_eq!(
            "0000000042-".parse::<Word>().unwrap().to_i64().unwrap(),
            -42
        );
        assert!("12345678901".parse::<Word>().is_err());
        assert!("12a".parse::<Word>().is_err());
        assert!("".parse::<Word>().is_err());
        assert!("-5-".parse::<Word>().is_err());
    }

    #[test]
    fn fields() {
        let w = Word::instruction(70, 1951, 9999);
        assert_eq!(w.to_string(), "7019519999+");
        assert_eq!(w.field(10, 9).unwrap(), 70);
        assert_eq!(w.field(8, 5).unwrap(), 1951);
        assert_eq!(w.field(4, 1).unwrap(), 9999);
    }

    #[test]
    fn bad_code_is_an_error_value() {
        let w = Word::from_i64(123)
            .unwrap()
            .with_digit(2, Digit::from_code(0b0101010));
        let e = w.magnitude().unwrap_err();
        assert_eq!(e.position, 2);
        assert!(w.check().is_err());
        assert_eq!(w.to_string(), "00000001?3+");
    }

    #[test]
    fn a_single_bit_fault_in_the_sign_is_caught() {
        for w in [Word::ZERO, Word::MINUS_ZERO, Word::from_i64(-42).unwrap()] {
            for bit in 0..2 {
                let f = w.with_sign_code(w.sign_code() ^ (1 << bit));
                assert!(!f.is_valid() && !f.sign_is_valid(), "{w} bit {bit}");
                assert_eq!(f.check().unwrap_err().position, 0);
                assert!(!f.negated().is_valid() && !f.abs().is_valid());
                assert!(f.to_i64().is_err());
                assert!(f.to_string().ends_with('?'));
            }
        }
        assert_eq!(
            Word::from_i64(-5).unwrap().abs(),
            Word::from_i64(5).unwrap()
        );
    }

    #[test]
    fn minus_zero_is_kept() {
        assert!(Word::MINUS_ZERO.is_minus_zero());
        assert_ne!(Word::MINUS_ZERO, Word::ZERO);
        assert_eq!(Word::ZERO.negated(), Word::MINUS_ZERO);
    }
}
