//! [`Float8`]: the IBM 653's 8-digit decimal floating point as a host type.
//!
//! A `Float8` is exactly a 653 floating word — mantissa in digits 10–3, characteristic c in
//! digits 2–1, value ±0.m × 10^(c−50) — and its arithmetic sets up an [`Accumulator`] and calls
//! THE SAME routines the emulator runs for FAD, FSB, FMP and FDV ([`crate::float`]). Host code
//! (the native reference trajectory model, the compiler's host integrator) therefore rounds
//! exactly as an emulated 650 program does, digit for digit, including the 653's quirks
//! (alignment rounding, round half up on the first dropped digit, truncated division quotients).
//!
//! The range is 0.10000000 × 10^−50 ≤ |x| ≤ 0.99999999 × 10^49 for normalised values. Overflow,
//! underflow and division by zero are [`FloatError`] values, never panics and never wrapped
//! results (the machine wraps the characteristic and sets the overflow indicator; the host type
//! reports it instead). Zero is the all-zero word (+0, characteristic 00), as the 653 produces.
//!
//! Text form ([`std::fmt::Display`] / [`std::str::FromStr`]): scientific notation with all eight
//! digits, e.g. `3.1415927e0`, `-1.2500000e-1`, `0` for zero. Parsing accepts any decimal
//! number (`2`, `-0.125`, `6.02e23`, `.5E-3`) and rounds it half up to eight digits without
//! going through binary floating point.
//!
//! ```
//! use biquinary::Float8;
//! let third = Float8::from_f64(1.0)?.div(Float8::from_f64(3.0)?)?;
//! assert_eq!(third.to_string(), "3.3333333e-1");
//! assert_eq!(third.word().to_string(), "3333333350+");
//! let x: Float8 = "2.0".parse()?;
//! assert_eq!(x.sub("0.1".parse()?)?.to_f64(), 1.9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::float::{self, AddKind, FloatDivideError, FloatOutcome};
use crate::{Accumulator, InvalidDigit, Word};
use std::fmt;
use std::str::FromStr;

/// A 653 floating-point number (one word). See the [module docs](crate::float8).
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Float8(Word);

/// Why a [`Float8`] operation or conversion has no result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FloatError {
    /// The characteristic would exceed 99 (|x| ≥ 10^49).
    #[error("floating overflow: the characteristic would exceed 99 (|x| >= 1e49)")]
    Overflow,
    /// The characteristic would go below 00 (|x| < 10^−51).
    #[error("floating underflow: the characteristic would go below 00 (|x| < 1e-51)")]
    Underflow,
    /// The divisor's mantissa is zero.
    #[error("floating divide by zero")]
    DivideByZero,
    /// NaN or an infinity has no 653 form.
    #[error("not a finite number")]
    NotFinite,
    /// A digit of an operand failed the validity check.
    #[error(transparent)]
    Invalid(#[from] InvalidDigit),
}

/// Error from parsing a [`Float8`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseFloat8Error {
    /// Not a decimal number.
    #[error("not a decimal number: {0:?} (expected e.g. 3.1415927, -0.125 or 6.02e23)")]
    Syntax(String),
    /// A number outside the 653's range.
    #[error("{text:?}: {error}")]
    Range {
        /// The text parsed.
        text: String,
        /// Overflow or underflow.
        error: FloatError,
    },
}

impl Float8 {
    /// Zero: the all-zero word.
    pub const ZERO: Float8 = Float8(Word::ZERO);

    /// A floating word as it is (normalised or not; the sign of a zero mantissa is kept as given
    /// in the word), validity-checked.
    pub fn from_word(w: Word) -> Result<Float8, InvalidDigit> {
        w.check()?;
        Ok(Float8(w))
    }

    /// The machine word.
    pub fn word(self) -> Word {
        self.0
    }

    /// ±0.m × 10^(c − 50) from an 8-digit mantissa `m` (< 10^8) and characteristic `c` (≤ 99);
    /// `None` if out of range. A zero mantissa gives [`Float8::ZERO`].
    pub fn from_parts(negative: bool, mantissa: u32, characteristic: u8) -> Option<Float8> {
        if mantissa >= 100_000_000 || characteristic > 99 {
            return None;
        }
        if mantissa == 0 {
            return Some(Float8::ZERO);
        }
        let m = mantissa as u64 * 100 + characteristic as u64;
        Word::from_magnitude(negative, m).map(Float8)
    }

    /// The 8-digit mantissa as a number (digits 10–3).
    pub fn mantissa(self) -> u32 {
        self.0.field(10, 3).unwrap_or(0)
    }

    /// The characteristic (digits 2–1), 0..=99.
    pub fn characteristic(self) -> u8 {
        self.0.field(2, 1).unwrap_or(0) as u8
    }

    /// True for a negative sign.
    pub fn is_negative(self) -> bool {
        self.0.is_negative()
    }

    /// True when the mantissa is zero.
    pub fn is_zero(self) -> bool {
        self.mantissa() == 0
    }

    /// The absolute value.
    pub fn abs(self) -> Float8 {
        Float8(self.0.abs())
    }

    /// The nearest `Float8` to `x`: eight significant digits, rounded half away from zero
    /// (the 653's "half up" on the magnitude) on the exact binary value of `x`. ±0 gives
    /// [`Float8::ZERO`]; |x| < 10^−51 after rounding is [`FloatError::Underflow`], |x| ≥ 10^49
    /// [`FloatError::Overflow`].
    ///
    /// This is THE conversion of the workspace (the native model's constants, data cards,
    /// library tests, MAC literals through [`FromStr`], which applies the same rule to the
    /// exact decimal text): one rounding rule everywhere. Ties are exact halves only, e.g.
    /// 12345678.5 → 12345679 (`format!("{:.7e}")` would round it to even, 12345678).
    pub fn from_f64(x: f64) -> Result<Float8, FloatError> {
        if !x.is_finite() {
            return Err(FloatError::NotFinite);
        }
        if x == 0.0 {
            return Ok(Float8::ZERO);
        }
        if let Some(f) = fast_from_f64(x) {
            return f;
        }
        // 40 digits are exact enough to decide every half-way case of a double.
        let text = format!("{:.40e}", x.abs());
        let (digits, exp) = text.split_once('e').ok_or(FloatError::NotFinite)?;
        let digits: String = digits.chars().filter(char::is_ascii_digit).collect();
        let exp: i32 = exp.parse().map_err(|_| FloatError::NotFinite)?;
        round_digits(x < 0.0, &digits, exp + 1)
    }

    /// The value as the nearest `f64` (correctly rounded).
    pub fn to_f64(self) -> f64 {
        let m = self.mantissa();
        if m == 0 {
            return 0.0;
        }
        let e = self.characteristic() as i32 - 58;
        // m < 10^8 and 10^|e| ≤ 10^22 are exact doubles: one multiplication or division is
        // correctly rounded. Beyond, go through the decimal text.
        let v = if (0..=22).contains(&e) {
            m as f64 * POW10[e as usize]
        } else if (-22..0).contains(&e) {
            m as f64 / POW10[(-e) as usize]
        } else {
            format!("{m}e{e}").parse().unwrap_or(0.0)
        };
        if self.is_negative() {
            -v
        } else {
            v
        }
    }

    /// FAD: `self + rhs`, rounded as the 653 does.
    #[allow(clippy::should_implement_trait)]
    pub fn add(self, rhs: Float8) -> Result<Float8, FloatError> {
        self.add_kind(rhs, AddKind::Add)
    }

    /// FSB: `self − rhs` (the real 653's subtraction, which the emulator also runs).
    #[allow(clippy::should_implement_trait)]
    pub fn sub(self, rhs: Float8) -> Result<Float8, FloatError> {
        self.add_kind(rhs, AddKind::Subtract)
    }

    /// FMP: `self × rhs`.
    #[allow(clippy::should_implement_trait)]
    pub fn mul(self, rhs: Float8) -> Result<Float8, FloatError> {
        let mut acc = self.accumulator();
        let o = float::multiply(&mut acc, &rhs.0)?;
        result(o, &acc)
    }

    /// FDV: `self ÷ rhs`.
    #[allow(clippy::should_implement_trait)]
    pub fn div(self, rhs: Float8) -> Result<Float8, FloatError> {
        let mut acc = self.accumulator();
        match float::divide(&mut acc, &rhs.0) {
            Ok(o) => result(o, &acc),
            Err(FloatDivideError::DivideByZero) => Err(FloatError::DivideByZero),
            Err(FloatDivideError::Invalid(e)) => Err(FloatError::Invalid(e)),
        }
    }

    fn add_kind(self, rhs: Float8, kind: AddKind) -> Result<Float8, FloatError> {
        let mut acc = self.accumulator();
        let mut dist = rhs.0;
        let o = float::add(&mut acc, &mut dist, kind)?;
        result(o, &acc)
    }

    /// The accumulator as RAU of this word leaves it (upper = the word, lower 0).
    fn accumulator(self) -> Accumulator {
        Accumulator::from_halves(
            self.0,
            Word::ZERO,
            self.0.is_negative() && !self.0.is_zero(),
        )
    }
}

/// The upper half after an operation, or the error the outcome reports.
fn result(o: FloatOutcome, acc: &Accumulator) -> Result<Float8, FloatError> {
    match (o.overflow, o.underflow) {
        (true, true) => Err(FloatError::Underflow),
        (true, false) => Err(FloatError::Overflow),
        _ => Ok(Float8(acc.upper())),
    }
}

/// Round the decimal digits `digits` (value 0.digits × 10^exp10, first digit non-zero unless
/// all are zero) half up to eight and build the word.
fn round_digits(negative: bool, digits: &str, exp10: i32) -> Result<Float8, FloatError> {
    if digits.bytes().all(|d| d == b'0') {
        return Ok(Float8::ZERO);
    }
    let b = digits.as_bytes();
    let mut m: u64 = 0;
    for i in 0..8 {
        m = m * 10 + b.get(i).map_or(0, |d| (d - b'0') as u64);
    }
    let mut exp = exp10;
    if b.get(8).is_some_and(|&d| d >= b'5') {
        m += 1;
        if m == 100_000_000 {
            m = 10_000_000;
            exp = exp.saturating_add(1);
        }
    }
    let c = exp.saturating_add(50);
    if c > 99 {
        return Err(FloatError::Overflow);
    }
    if c < 0 {
        return Err(FloatError::Underflow);
    }
    Ok(Float8::from_parts(negative, m as u32, c as u8).unwrap_or(Float8::ZERO))
}

/// Exact powers of ten as doubles (10^0 … 10^22).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// [`Float8::from_f64`] without text when the answer is certain: |x| scaled to 8 integer
/// digits by an exact power of ten (one rounding, relative error ≤ 2^−53, i.e. at most 2e-8 of
/// a unit of the 8th digit) and not within 1e-6 units of a half, where the rounding direction
/// could depend on that error. `None`: decide on the exact digits.
fn fast_from_f64(x: f64) -> Option<Result<Float8, FloatError>> {
    let a = x.abs();
    let e10 = a.log10().floor() as i32 + 1; // a ≈ 0.d × 10^e10
    let shift = 8 - e10; // a × 10^shift in [10^7, 10^8)
    let scaled = if (0..=22).contains(&shift) {
        a * POW10[shift as usize]
    } else if (-22..0).contains(&shift) {
        a / POW10[(-shift) as usize]
    } else {
        return None;
    };
    if !(1e7..1e8).contains(&scaled) {
        return None; // log10 was off by one near a power of ten
    }
    let floor = scaled.floor();
    let frac = scaled - floor;
    if (frac - 0.5).abs() < 1e-6 {
        return None;
    }
    let mut m = floor as u64 + u64::from(frac > 0.5);
    let mut exp = e10;
    if m == 100_000_000 {
        m = 10_000_000;
        exp += 1;
    }
    let c = exp + 50;
    Some(if c > 99 {
        Err(FloatError::Overflow)
    } else if c < 0 {
        Err(FloatError::Underflow)
    } else {
        Ok(Float8::from_parts(x < 0.0, m as u32, c as u8).unwrap_or(Float8::ZERO))
    })
}

impl fmt::Display for Float8 {
    /// `3.1415927e0`: sign, eight digits, decimal exponent; `0` for zero. Unnormalised words
    /// print their digits as they are (`0.0012000e-1`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return f.write_str("0");
        }
        let m = format!("{:08}", self.mantissa());
        let sign = if self.is_negative() { "-" } else { "" };
        let e = self.characteristic() as i32 - 51;
        write!(f, "{sign}{}.{}e{e}", &m[..1], &m[1..])
    }
}

impl std::ops::Neg for Float8 {
    type Output = Float8;

    /// The same number with the other sign (zero stays +0).
    fn neg(self) -> Float8 {
        if self.is_zero() {
            Float8::ZERO
        } else {
            Float8(self.0.negated())
        }
    }
}

impl fmt::Debug for Float8 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Float8({} = {self})", self.0)
    }
}

impl FromStr for Float8 {
    type Err = ParseFloat8Error;

    fn from_str(s: &str) -> Result<Float8, ParseFloat8Error> {
        let syntax = || ParseFloat8Error::Syntax(s.to_string());
        let t = s.trim();
        let (negative, body) = match t.as_bytes().first() {
            Some(b'-') => (true, &t[1..]),
            Some(b'+') => (false, &t[1..]),
            _ => (false, t),
        };
        let (number, exp) = match body.find(['e', 'E']) {
            Some(i) => (
                &body[..i],
                body[i + 1..].parse::<i32>().map_err(|_| syntax())?,
            ),
            None => (body, 0),
        };
        let (int, frac) = number.split_once('.').unwrap_or((number, ""));
        let all_digits = |x: &str| x.bytes().all(|b| b.is_ascii_digit());
        if int.is_empty() && frac.is_empty() || !all_digits(int) || !all_digits(frac) {
            return Err(syntax());
        }
        // 0.digits × 10^exp10 with the leading zeros removed.
        let joined = format!("{int}{frac}");
        let trimmed = joined.trim_start_matches('0');
        let exp10 = exp.saturating_add(int.len() as i32 - (joined.len() - trimmed.len()) as i32);
        round_digits(negative, trimmed, exp10).map_err(|error| ParseFloat8Error::Range {
            text: s.to_string(),
            error,
        })
    }
}

#[cfg(test)]
mod conversion_tests {
    use super::*;

    /// The conversion on the exact digits alone (no fast path).
    fn by_digits(x: f64) -> Result<Float8, FloatError> {
        let text = format!("{:.40e}", x.abs());
        let (digits, exp) = text.split_once('e').unwrap();
        let digits: String = digits.chars().filter(char::is_ascii_digit).collect();
        round_digits(x < 0.0, &digits, exp.parse::<i32>().unwrap() + 1)
    }

    #[test]
    fn fast_path_agrees_with_the_exact_digits() {
        // a deterministic spread of magnitudes and mantissas, ties and near-ties included
        let mut x = 1.234_567_891e-45_f64;
        let mut n = 0;
        while x < 1e47 {
            for v in [
                x,
                -x,
                x * 1.000_000_05,
                x * 0.999_999_95,
                (x * 1e3).round() / 1e3,
            ] {
                if v != 0.0 && v.is_finite() {
                    assert_eq!(Float8::from_f64(v), by_digits(v), "{v:e}");
                    n += 1;
                }
            }
            x *= 1.618_033_99;
        }
        assert!(n > 1000);
        for v in [
            12345678.5,
            0.5,
            1.0,
            99999999.5,
            999999995.0,
            1e-51,
            9.99999995e48,
            1e49,
        ] {
            assert_eq!(Float8::from_f64(v), by_digits(v), "{v:e}");
        }
    }

    #[test]
    fn one_rounding_rule_exact_halves_away_from_zero() {
        assert_eq!(Float8::from_f64(12345678.5).unwrap().to_f64(), 12345679.0);
        assert_eq!(Float8::from_f64(-12345678.5).unwrap().to_f64(), -12345679.0);
        assert_eq!(Float8::from_f64(99999999.5).unwrap().to_f64(), 100000000.0);
        // the same rule on decimal text
        assert_eq!("12345678.5".parse::<Float8>().unwrap().to_f64(), 12345679.0);
        assert_eq!(Float8::from_f64(1e49), Err(FloatError::Overflow));
        assert_eq!(Float8::from_f64(1e-52), Err(FloatError::Underflow));
    }

    #[test]
    fn to_f64_is_correctly_rounded_everywhere() {
        for c in [0u8, 10, 35, 36, 50, 58, 80, 81, 99] {
            for m in [10_000_000u32, 12_345_678, 99_999_999] {
                let f = Float8::from_parts(false, m, c).unwrap();
                let text: f64 = format!("{m}e{}", c as i32 - 58).parse().unwrap();
                assert_eq!(f.to_f64(), text, "{m} c{c}");
            }
        }
    }
}
