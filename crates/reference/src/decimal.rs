//! The 650's 8-digit decimal floating point as an [`Arith`]: [`Decimal653`].
//!
//! Add, subtract, multiply and divide are the arithmetic core's own 653 operations
//! (`biquinary::float::{add, multiply, divide}`, FAD/FSB/FMP/FDV on bi-quinary digits, with the
//! 653's rounding), so the native model and the emulated program round identically. This file
//! only moves values in and out of the accumulator and distributor; it contains no arithmetic
//! of its own. (When the core's host floating type lands, this adapter can wrap it instead.)
//!
//! A value is a floating word: 8-digit mantissa 0.m (digits 10–3) and characteristic c
//! (digits 2–1), value ±0.m × 10^(c−50). Conversions from `f64` (constants, inputs, and the
//! results of the elementary functions) are [`Float8::from_f64`], the workspace's one
//! conversion: the nearest 8-digit mantissa, exact halves away from zero. SIN, COS and EXP are
//! the project's runtime library's own routines written natively ([`crate::library`]: the same
//! fixed-point steps, so the same last digit as on the emulated 650, which is not always the
//! correctly rounded one); SQRT is computed in f64 and rounded to 8 digits, which is what the
//! library's SQRT returns (it is correctly rounded); atan2, which the trajectory program does
//! not call (its SUBROUTINE GAMMA is model code), likewise. None of this reconstructs the 1961
//! MIT subroutines, whose algorithms are not known.
//!
//! Overflow of the characteristic is not expected in a valid trajectory; if it happens the word
//! the 653 leaves is kept (as the machine would) and [`overflow_count`] counts it, so that the
//! engine can report it.

use std::cell::Cell;
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

use biquinary::float::{self, AddKind, FloatOutcome};
use biquinary::{Accumulator, Float8, FloatError, Word};

use crate::arith::Arith;
use crate::library;

thread_local! {
    static OVERFLOWS: Cell<u64> = const { Cell::new(0) };
}

/// Number of 653 operations on this thread that set the overflow indicator (or failed) so far.
pub fn overflow_count() -> u64 {
    OVERFLOWS.with(Cell::get)
}

fn note(outcome_overflow: bool) {
    if outcome_overflow {
        OVERFLOWS.with(|c| c.set(c.get() + 1));
    }
}

/// `x` rounded to 8 significant digits by the one conversion ([`Float8::from_f64`]), as a data
/// card or a constant of the program holds it; values outside the 653's range are returned
/// unchanged (they cannot be punched, and the engines refuse them).
pub fn round8(x: f64) -> f64 {
    Float8::from_f64(x).map_or(x, Float8::to_f64)
}

/// An 8-digit decimal floating-point value, held as a 650 floating word.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Decimal653(Word);

impl Decimal653 {
    /// The value of a floating word.
    pub fn from_word(w: Word) -> Decimal653 {
        Decimal653(w)
    }

    /// The floating word.
    pub fn word(self) -> Word {
        self.0
    }

    /// The nearest 8-digit floating word to `x` ([`Float8::from_f64`], the workspace's one
    /// conversion): 0 for values below the 653's range; an overflow (the largest word, counted
    /// by [`overflow_count`]) for values beyond it and for NaN or infinities.
    pub fn encode(x: f64) -> Word {
        match Float8::from_f64(x) {
            Ok(f) => f.word(),
            Err(FloatError::Underflow) => Word::ZERO,
            Err(_) => overflowed(x < 0.0),
        }
    }

    /// The value of a floating word as f64 (correctly rounded; NaN for an invalid word).
    pub fn decode(w: Word) -> f64 {
        Float8::from_word(w).map_or(f64::NAN, Float8::to_f64)
    }

    fn acc(self) -> Accumulator {
        Accumulator::from_halves(self.0, Word::ZERO, self.0.is_negative())
    }

    fn add_kind(self, other: Decimal653, kind: AddKind) -> Decimal653 {
        let mut acc = self.acc();
        let mut dist = other.0;
        let r = float::add(&mut acc, &mut dist, kind);
        finish(acc, r.map_err(|_| ()))
    }
}

/// A result out of the 653's range: counted ([`overflow_count`]), and the largest word of that
/// sign kept in its place.
fn overflowed(negative: bool) -> Word {
    note(true);
    Word::from_magnitude(negative, 9_999_999_999).unwrap_or(Word::ZERO)
}

fn finish(acc: Accumulator, r: Result<FloatOutcome, ()>) -> Decimal653 {
    match r {
        Ok(o) => {
            note(o.overflow);
            Decimal653(acc.upper())
        }
        Err(()) => {
            note(true);
            Decimal653(Word::ZERO)
        }
    }
}

impl fmt::Debug for Decimal653 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({:e})", self.0, Decimal653::decode(self.0))
    }
}

impl fmt::Display for Decimal653 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:.7e}", Decimal653::decode(self.0))
    }
}

impl PartialOrd for Decimal653 {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Decimal653::decode(self.0).partial_cmp(&Decimal653::decode(other.0))
    }
}

impl Add for Decimal653 {
    type Output = Decimal653;
    fn add(self, o: Decimal653) -> Decimal653 {
        self.add_kind(o, AddKind::Add)
    }
}

impl Sub for Decimal653 {
    type Output = Decimal653;
    fn sub(self, o: Decimal653) -> Decimal653 {
        self.add_kind(o, AddKind::Subtract)
    }
}

impl Mul for Decimal653 {
    type Output = Decimal653;
    fn mul(self, o: Decimal653) -> Decimal653 {
        let mut acc = self.acc();
        let r = float::multiply(&mut acc, &o.0);
        finish(acc, r.map_err(|_| ()))
    }
}

impl Div for Decimal653 {
    type Output = Decimal653;
    fn div(self, o: Decimal653) -> Decimal653 {
        let mut acc = self.acc();
        let r = float::divide(&mut acc, &o.0);
        finish(acc, r.map_err(|_| ()))
    }
}

impl Neg for Decimal653 {
    type Output = Decimal653;
    fn neg(self) -> Decimal653 {
        if self.0.is_zero() {
            self
        } else {
            Decimal653(self.0.negated())
        }
    }
}

impl Decimal653 {
    /// A library routine ([`library`]); where the 650 would stop (an argument out of the
    /// routine's range, or an invalid word), the overflow is counted and the largest word kept.
    fn via_library(self, f: fn(Float8) -> Option<Float8>) -> Decimal653 {
        match Float8::from_word(self.0).ok().and_then(f) {
            Some(v) => Decimal653(v.word()),
            None => Decimal653(overflowed(false)),
        }
    }

    fn via_f64(self, f: impl Fn(f64) -> f64) -> Decimal653 {
        Decimal653(Decimal653::encode(f(Decimal653::decode(self.0))))
    }
}

impl Arith for Decimal653 {
    fn from_f64(x: f64) -> Self {
        Decimal653(Decimal653::encode(x))
    }
    fn to_f64(self) -> f64 {
        Decimal653::decode(self.0)
    }
    fn sin(self) -> Self {
        self.via_library(library::sin)
    }
    fn cos(self) -> Self {
        self.via_library(library::cos)
    }
    fn atan2(self, x: Self) -> Self {
        let xf = x.to_f64();
        self.via_f64(|y| y.atan2(xf))
    }
    fn exp(self) -> Self {
        self.via_library(library::exp)
    }
    fn sqrt(self) -> Self {
        self.via_f64(f64::sqrt)
    }
    fn abs(self) -> Self {
        Decimal653(self.0.abs())
    }
    fn is_zero(self) -> bool {
        self.0.is_zero()
    }
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // 8-digit roundings of π/2, e, √2 are the point
mod tests {
    use super::*;

    fn d(x: f64) -> Decimal653 {
        Decimal653::from_f64(x)
    }

    #[test]
    fn encoding_of_machine_md_examples() {
        assert_eq!(d(2.0).word().to_string(), "2000000051+");
        assert_eq!(d(-0.125).word().magnitude().unwrap(), 1250000050);
        assert!(d(-0.125).word().is_negative());
        assert_eq!(d(0.0).word(), Word::ZERO);
        // rounding to 8 digits
        assert_eq!(d(std::f64::consts::FRAC_PI_2).to_f64(), 1.5707963);
        assert_eq!(d(57.2957795).to_f64(), 57.29578);
        assert_eq!(d(9652.215).to_f64(), 9652.215);
        assert_eq!(d(1.27e-5).to_f64(), 1.27e-5);
    }

    #[test]
    fn arithmetic_is_the_653s() {
        // MACHINE.md §2.8 examples
        assert_eq!((d(2.0) * d(3.0)).word().magnitude().unwrap(), 6000000051);
        assert_eq!((d(1.0) / d(3.0)).word().magnitude().unwrap(), 3333333350);
        assert_eq!((d(9.0) / d(3.0)).to_f64(), 3.0);
        assert_eq!((d(-1.0) / d(8.0)).to_f64(), -0.125);
        assert_eq!((d(2.0) - d(0.1)).to_f64(), 1.9);
        assert_eq!((d(0.1) - d(2.0)).to_f64(), -1.9);
        assert_eq!((d(1.0) + d(1e-9)).to_f64(), 1.0);
        // 2/3 rounds up in the 8th digit
        assert_eq!((d(2.0) / d(3.0)).to_f64(), 0.66666667);
        assert_eq!((-d(2.5)).to_f64(), -2.5);
        assert_eq!((d(2.5) - d(2.5)).to_f64(), 0.0);
        assert!(d(1.0) < d(1.0000001));
        assert!(d(-3.0) < d(2.0));
    }

    #[test]
    fn vertical_flight_gamma_prints_89_999999() {
        // Table V prints 89.999999 in vertical flight: 1.5707963 × 57.29578 on the 653.
        // (MODEL.md's 57.295779 would give 89.999998: 0.15707963 × 0.57295779 = 0.08999999766.)
        let g = d(std::f64::consts::FRAC_PI_2) * d(57.29578);
        assert_eq!(g.to_f64(), 89.999999);
        let g = d(std::f64::consts::FRAC_PI_2) * d(57.295779);
        assert_eq!(g.to_f64(), 89.999998);
    }

    #[test]
    fn functions_round_to_8_digits() {
        assert_eq!(d(1.0).exp().to_f64(), 2.7182818);
        assert_eq!(d(2.0).sqrt().to_f64(), 1.4142136);
        assert_eq!(d(1.0).atan2(d(0.0)).to_f64(), 1.5707963);
        assert_eq!(d(-2.0).abs().to_f64(), 2.0);
    }
}
