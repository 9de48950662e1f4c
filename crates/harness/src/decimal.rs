//! An 8-digit decimal floating arithmetic for the native-decimal engine.
//!
//! [`reference::decimal`] (the 650's floating point over the arithmetic core's host type) is not
//! wired yet, so the harness carries this stand-in: every operation is done in `f64` and the
//! result rounded to 8 significant decimal digits (round half away from zero, as the 653 rounds
//! FMP/FDV results; MODEL.md: "the 653 rounds, and rounding fits better than truncation").
//! Constants enter rounded to 8 digits, as they were punched on the 1961 program's cards. The
//! elementary functions are computed in `f64` and rounded (the runtime library's algorithms are
//! not mirrored). This reproduces the 8-digit roundoff *level* of the 650 but not its exact
//! digits; the emulator vs native-decimal agreement reported by the harness says how close it
//! comes.

use std::ops::{Add, Div, Mul, Neg, Sub};

use reference::Arith;

/// A value held to 8 significant decimal digits.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd, Default)]
pub struct Dec8(f64);

/// `x` rounded to 8 significant decimal digits (exponent range as f64; zero stays zero).
pub fn round8(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    // the shortest exact route: format with 8 significant digits (correctly rounded) and parse
    let s = format!("{:.7e}", x);
    let r: f64 = s.parse().unwrap_or(x);
    // `{:e}` rounds half to even on the exact binary value; a tie at 8 digits is impossible for
    // a binary double that is not itself a short decimal, and for those away-from-zero applies:
    let tie = format!("{:.8e}", x);
    if tie
        .as_bytes()
        .get(tie.find('e').unwrap_or(0).wrapping_sub(1))
        == Some(&b'5')
    {
        let exact: f64 = tie.parse().unwrap_or(x);
        if exact == x {
            let up = x + x.signum() * x.abs() * 1e-12;
            let s = format!("{:.7e}", up);
            return s.parse().unwrap_or(r);
        }
    }
    r
}

impl Dec8 {
    /// The value rounded into 8 digits.
    pub fn new(x: f64) -> Dec8 {
        Dec8(round8(x))
    }
}

macro_rules! op {
    ($tr:ident, $f:ident, $o:tt) => {
        impl $tr for Dec8 {
            type Output = Dec8;
            #[inline]
            fn $f(self, rhs: Dec8) -> Dec8 {
                Dec8::new(self.0 $o rhs.0)
            }
        }
    };
}
op!(Add, add, +);
op!(Sub, sub, -);
op!(Mul, mul, *);
op!(Div, div, /);

impl Neg for Dec8 {
    type Output = Dec8;
    fn neg(self) -> Dec8 {
        Dec8(-self.0)
    }
}

impl Arith for Dec8 {
    fn from_f64(x: f64) -> Self {
        Dec8::new(x)
    }
    fn to_f64(self) -> f64 {
        self.0
    }
    fn sin(self) -> Self {
        Dec8::new(self.0.sin())
    }
    fn cos(self) -> Self {
        Dec8::new(self.0.cos())
    }
    fn atan2(self, x: Self) -> Self {
        Dec8::new(self.0.atan2(x.0))
    }
    fn exp(self) -> Self {
        Dec8::new(self.0.exp())
    }
    fn sqrt(self) -> Self {
        Dec8::new(self.0.sqrt())
    }
    fn abs(self) -> Self {
        Dec8(self.0.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_to_eight_digits() {
        assert_eq!(round8(1.0 / 3.0), 0.33333333);
        assert_eq!(round8(2.0 / 3.0), 0.66666667);
        assert_eq!(round8(123456785.0), 123456790.0);
        assert_eq!(round8(-123456785.0), -123456790.0);
        assert_eq!(round8(0.0), 0.0);
        assert_eq!(round8(9.9999999e-5), 9.9999999e-5);
        assert_eq!(round8(99999999.5), 100000000.0);
    }

    #[test]
    fn ops_round() {
        let a = Dec8::new(1.0);
        let b = Dec8::new(3.0);
        assert_eq!((a / b).to_f64(), 0.33333333);
        assert_eq!((Dec8::new(1e8) + Dec8::new(1.0)).to_f64(), 1e8);
        assert_eq!(Dec8::new(3.0f64.sqrt()).to_f64(), 1.7320508);
    }
}
