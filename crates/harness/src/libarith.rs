//! [`Lib653`]: the 653's arithmetic (`reference::Decimal653`) with the runtime library's own
//! SQRT, SIN, COS and EXP, each call run on the emulator (`runtime::Session`). A diagnostic: the
//! native model (the program written once, `reference::run`) in this arithmetic reproduces the emulator's cards digit for digit,
//! which shows that the only difference between the emulator and the native decimal engine is
//! the library's rounding of a few near-halfway function values.

use std::cell::RefCell;
use std::ops::{Add, Div, Mul, Neg, Sub};

use mac::runtime::Routine;
use reference::{Arith, Decimal653 as D};

thread_local! {
    static SESSION: RefCell<Option<runtime::Session>> = const { RefCell::new(None) };
    static DIFFS: RefCell<Vec<LibraryCall>> = const { RefCell::new(Vec::new()) };
}

/// A library call whose result differs from the f64 value rounded to 8 digits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LibraryCall {
    /// The routine.
    pub routine: Routine,
    /// Its argument.
    pub arg: f64,
    /// What the library returned.
    pub library: f64,
    /// The f64 result rounded to 8 digits.
    pub rounded: f64,
}

/// Take (and clear) the calls of this thread where the library differed from f64 rounding.
pub fn take_differences() -> Vec<LibraryCall> {
    DIFFS.with(|d| std::mem::take(&mut *d.borrow_mut()))
}

/// 653 arithmetic with the library's elementary functions (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Lib653(pub D);

macro_rules! op {
    ($t:ident, $f:ident) => {
        impl $t for Lib653 {
            type Output = Lib653;
            fn $f(self, o: Lib653) -> Lib653 {
                Lib653(self.0.$f(o.0))
            }
        }
    };
}
op!(Add, add);
op!(Sub, sub);
op!(Mul, mul);
op!(Div, div);

impl Neg for Lib653 {
    type Output = Lib653;
    fn neg(self) -> Lib653 {
        Lib653(-self.0)
    }
}

/// Call `r` on the emulator; falls back to `rounded` if the library cannot be loaded or fails.
fn call(r: Routine, x: D, rounded: D) -> D {
    let got = SESSION.with(|s| {
        let mut s = s.borrow_mut();
        if s.is_none() {
            let routines = [Routine::Sqrt, Routine::Sin, Routine::Cos, Routine::Exp];
            *s = runtime::Session::new(false, &routines).ok();
        }
        s.as_mut().map(|s| s.call_float(r, x.word()))
    });
    let v = match got {
        Some(c) if c.returned() => D::from_word(c.upper),
        _ => rounded,
    };
    if v != rounded {
        DIFFS.with(|d| {
            d.borrow_mut().push(LibraryCall {
                routine: r,
                arg: x.to_f64(),
                library: v.to_f64(),
                rounded: rounded.to_f64(),
            })
        });
    }
    v
}

impl Arith for Lib653 {
    fn from_f64(x: f64) -> Self {
        Lib653(D::from_f64(x))
    }
    fn to_f64(self) -> f64 {
        self.0.to_f64()
    }
    fn sin(self) -> Self {
        Lib653(call(Routine::Sin, self.0, self.0.sin()))
    }
    fn cos(self) -> Self {
        Lib653(call(Routine::Cos, self.0, self.0.cos()))
    }
    fn atan2(self, x: Self) -> Self {
        Lib653(self.0.atan2(x.0))
    }
    fn exp(self) -> Self {
        Lib653(call(Routine::Exp, self.0, self.0.exp()))
    }
    fn sqrt(self) -> Self {
        Lib653(call(Routine::Sqrt, self.0, self.0.sqrt()))
    }
    fn abs(self) -> Self {
        Lib653(self.0.abs())
    }
    fn is_zero(self) -> bool {
        self.0.is_zero()
    }
}
