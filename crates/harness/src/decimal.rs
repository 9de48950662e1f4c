//! 8-digit decimal floating arithmetics for the native-decimal engine.
//!
//! [`reference::decimal`] is not wired yet, so the harness carries its own [`reference::Arith`]
//! implementations:
//! - [`F8`]: the IBM 653's floating point exactly, over the arithmetic core's host type
//!   [`biquinary::Float8`] (the same FAD/FSB/FMP/FDV routines the emulator runs, so the same
//!   rounding digit for digit). The elementary functions are computed in `f64` and rounded
//!   half up to 8 digits: the runtime library's routines are documented to be within about half
//!   a unit of the 8th digit, so they differ from this in at most one unit, rarely.
//! - [`Dec8`]: every operation in `f64`, rounded to 8 significant digits (round half away from
//!   zero): the 650's roundoff level without its exact digits (kept for comparison).

use std::ops::{Add, Div, Mul, Neg, Sub};

use biquinary::Float8;
use reference::Arith;

/// The 653's floating point (see the module docs). An operation that overflows, underflows or
/// divides by zero gives zero and is counted in [`F8::faults`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F8(pub Float8);

thread_local! {
    static FAULTS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
    /// Constants converted so far (a program's constants are few; the conversion is slow).
    static CONSTANTS: std::cell::RefCell<std::collections::HashMap<u64, F8>> =
        std::cell::RefCell::new(std::collections::HashMap::new());
}

impl F8 {
    /// Operations that had no 653 result on this thread so far (overflow, underflow, ÷0).
    pub fn faults() -> u64 {
        FAULTS.with(|f| f.get())
    }

    fn ok(r: Result<Float8, biquinary::FloatError>) -> F8 {
        match r {
            Ok(v) => F8(v),
            Err(_) => {
                FAULTS.with(|f| f.set(f.get() + 1));
                F8(Float8::ZERO)
            }
        }
    }

    fn via_f64(self, f: impl Fn(f64) -> f64) -> F8 {
        F8::ok(Float8::from_f64(f(self.0.to_f64())))
    }
}

impl PartialOrd for F8 {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        self.0.to_f64().partial_cmp(&other.0.to_f64())
    }
}

impl Add for F8 {
    type Output = F8;
    fn add(self, rhs: F8) -> F8 {
        F8::ok(self.0.add(rhs.0))
    }
}

impl Sub for F8 {
    type Output = F8;
    fn sub(self, rhs: F8) -> F8 {
        F8::ok(self.0.sub(rhs.0))
    }
}

impl Mul for F8 {
    type Output = F8;
    fn mul(self, rhs: F8) -> F8 {
        F8::ok(self.0.mul(rhs.0))
    }
}

impl Div for F8 {
    type Output = F8;
    fn div(self, rhs: F8) -> F8 {
        F8::ok(self.0.div(rhs.0))
    }
}

impl Neg for F8 {
    type Output = F8;
    fn neg(self) -> F8 {
        F8::ok(Float8::ZERO.sub(self.0))
    }
}

impl Arith for F8 {
    fn from_f64(x: f64) -> Self {
        if let Some(v) = CONSTANTS.with(|c| c.borrow().get(&x.to_bits()).copied()) {
            return v;
        }
        let v = F8::ok(Float8::from_f64(x));
        CONSTANTS.with(|c| {
            let mut c = c.borrow_mut();
            if c.len() < 4096 {
                c.insert(x.to_bits(), v);
            }
        });
        v
    }
    fn to_f64(self) -> f64 {
        self.0.to_f64()
    }
    fn sin(self) -> Self {
        self.via_f64(f64::sin)
    }
    fn cos(self) -> Self {
        self.via_f64(f64::cos)
    }
    fn atan2(self, x: Self) -> Self {
        let xv = x.0.to_f64();
        self.via_f64(|y| y.atan2(xv))
    }
    fn exp(self) -> Self {
        self.via_f64(f64::exp)
    }
    fn sqrt(self) -> Self {
        self.via_f64(f64::sqrt)
    }
    fn abs(self) -> Self {
        F8(self.0.abs())
    }
    fn is_zero(self) -> bool {
        self.0.is_zero()
    }
}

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
    fn f8_is_the_653() {
        let a = F8::from_f64(1.0);
        let b = F8::from_f64(3.0);
        assert_eq!((a / b).to_f64(), 0.33333333);
        assert_eq!((F8::from_f64(2.0) - F8::from_f64(0.1)).to_f64(), 1.9);
        assert_eq!((-a).to_f64(), -1.0);
        assert!(F8::from_f64(2.0) > a);
        let before = F8::faults();
        let _ = a / F8::from_f64(0.0);
        assert_eq!(F8::faults(), before + 1);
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
