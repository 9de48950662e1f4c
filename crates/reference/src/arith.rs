//! The arithmetic the trajectory model is written in.
//!
//! The model never uses `f64` directly: every operation goes through [`Arith`], so the same code
//! runs in host double precision ([`F64`]) and, through a second implementation, in the IBM 650's
//! 8-digit decimal floating point with the 653's rounding (see [`crate::decimal`]). The order of
//! operations in the model is therefore part of the model: in 8-digit arithmetic `a*b/c` and
//! `a/c*b` round differently.
//!
//! Elementary functions (`sin`, `cos`, `atan2`, `exp`, `sqrt`) are part of the trait because the
//! 1961 program called subroutines for them; a decimal implementation decides how faithfully it
//! imitates those subroutines.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A number system the trajectory model can be computed in.
///
/// Implementations must be cheap to copy. `from_f64` is how constants enter the model (a decimal
/// implementation rounds them to its precision, as the 1961 program's constants were punched to
/// eight digits); `to_f64` is how results leave it.
pub trait Arith:
    Copy
    + Debug
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A constant or input value, converted (and rounded) into this arithmetic.
    fn from_f64(x: f64) -> Self;
    /// The value as a host double (exact for 8-digit decimal values up to the f64 conversion).
    fn to_f64(self) -> f64;
    /// Sine of an angle in radians.
    fn sin(self) -> Self;
    /// Cosine of an angle in radians.
    fn cos(self) -> Self;
    /// Four-quadrant arctangent of `self / x` (self = y), in radians.
    fn atan2(self, x: Self) -> Self;
    /// e to the power `self`.
    fn exp(self) -> Self;
    /// Square root (of a non-negative value).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;

    /// Zero.
    fn zero() -> Self {
        Self::from_f64(0.0)
    }
    /// True when the value is exactly zero.
    fn is_zero(self) -> bool {
        self.to_f64() == 0.0
    }
    /// The smaller of two values.
    fn min(self, other: Self) -> Self {
        if other < self {
            other
        } else {
            self
        }
    }
}

/// Host IEEE double precision.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd, Default)]
pub struct F64(pub f64);

impl Add for F64 {
    type Output = F64;
    #[inline]
    fn add(self, o: F64) -> F64 {
        F64(self.0 + o.0)
    }
}

impl Sub for F64 {
    type Output = F64;
    #[inline]
    fn sub(self, o: F64) -> F64 {
        F64(self.0 - o.0)
    }
}

impl Mul for F64 {
    type Output = F64;
    #[inline]
    fn mul(self, o: F64) -> F64 {
        F64(self.0 * o.0)
    }
}

impl Div for F64 {
    type Output = F64;
    #[inline]
    fn div(self, o: F64) -> F64 {
        F64(self.0 / o.0)
    }
}

impl Neg for F64 {
    type Output = F64;
    #[inline]
    fn neg(self) -> F64 {
        F64(-self.0)
    }
}

impl Arith for F64 {
    #[inline]
    fn from_f64(x: f64) -> Self {
        F64(x)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.0
    }
    #[inline]
    fn sin(self) -> Self {
        F64(self.0.sin())
    }
    #[inline]
    fn cos(self) -> Self {
        F64(self.0.cos())
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        F64(self.0.atan2(x.0))
    }
    #[inline]
    fn exp(self) -> Self {
        F64(self.0.exp())
    }
    #[inline]
    fn sqrt(self) -> Self {
        F64(self.0.sqrt())
    }
    #[inline]
    fn abs(self) -> Self {
        F64(self.0.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f64_ops_are_ieee() {
        let a = F64(1.5);
        let b = F64(0.25);
        assert_eq!((a + b).0, 1.75);
        assert_eq!((a - b).0, 1.25);
        assert_eq!((a * b).0, 0.375);
        assert_eq!((a / b).0, 6.0);
        assert_eq!((-a).0, -1.5);
        assert_eq!(a.min(b), b);
        assert!(F64::zero().is_zero());
        assert_eq!(F64(1.0).atan2(F64(0.0)).0, std::f64::consts::FRAC_PI_2);
    }
}
