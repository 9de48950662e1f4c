//! Fixed-point arithmetic: reset-add, add/subtract (upper and lower), multiply, divide
//! (MACHINE.md §2.1–2.3).

use crate::accumulator::D20;
use crate::cell::{Cell, D10};
use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::timing::{even, odd};
use crate::Machine;

/// The operand as the op uses it: made absolute and/or negated.
#[inline]
fn transform(op: Cell, negate: bool, absolute: bool) -> Cell {
    let op = if absolute { op.abs() } else { op };
    if negate {
        op.negated()
    } else {
        op
    }
}

/// Sum of the decimal digits of `v`.
pub(crate) fn digit_sum(mut v: u64) -> u32 {
    let mut s = 0;
    while v != 0 {
        s += (v % 10) as u32;
        v /= 10;
    }
    s
}

impl Machine {
    /// RAU, RSU, RAL, RSL, RAM, RSM.
    #[inline]
    pub(super) fn reset_add(
        &mut self,
        x: &Instr,
        upper: bool,
        negate: bool,
        absolute: bool,
    ) -> Exec {
        let op = transform(x.operand, negate, absolute);
        self.acc.reset_add(op.signed(), upper);
        let parity = if upper { even(x.p) } else { odd(x.p) };
        Ok(Done::next(5 + parity))
    }

    /// AUP, SUP, ALO, SLO, AML, SML.
    #[inline]
    pub(super) fn add(&mut self, x: &Instr, upper: bool, negate: bool, absolute: bool) -> Exec {
        let op = transform(x.operand, negate, absolute);
        let r = self.acc.add(op, upper);
        if r.shortcut {
            return Ok(Done::next(0));
        }
        self.overflow |= r.overflow;
        let parity = if upper { even(x.p) } else { odd(x.p) };
        Ok(Done::next(5 + parity + 2 * r.complemented as u32))
    }

    /// MPY: upper × operand, the original lower entering the product's upper half (§2.2).
    pub(super) fn multiply(&mut self, x: &Instr) -> Exec {
        let op = x.operand;
        if self.acc.upper == 0 && self.acc.lower == 1 && !self.acc.minus_zero && op.is_minus_zero()
        {
            self.acc.set_magnitude(true, 0);
            return Ok(Done::next(0));
        }
        let negative = self.acc.is_negative() ^ op.is_negative();
        let m = op.mag() as u128;
        let top = D20 / 10;
        let mut a = self.acc.magnitude();
        let mut additions = 0u32;
        for _ in 0..10 {
            let d = (a / top) as u32;
            a = (a % top) * 10;
            if d == 0 {
                continue;
            }
            let sum = a + d as u128 * m;
            if sum >= D20 {
                let k = (D20 - a).div_ceil(m);
                additions += k as u32;
                a = a + k * m - D20;
                self.overflow = true;
                break;
            }
            a = sum;
            additions += d;
        }
        self.acc.set_magnitude(negative && a != 0, a);
        Ok(Done::next(4 + odd(x.p) + 20 + 18 * additions))
    }

    /// DIV / DVR: quotient to the lower half, remainder to the upper (§2.3).
    pub(super) fn divide(&mut self, x: &Instr, reset_upper: bool) -> Exec {
        let dv = x.operand.mag();
        if dv == 0 || dv <= self.acc.upper.unsigned_abs() {
            self.overflow = true;
            return Err(StopKind::Overflow);
        }
        let negative = self.acc.is_negative() ^ x.operand.is_negative();
        let a = self.acc.magnitude();
        let q = (a / dv as u128) as u64;
        let r = (a % dv as u128) as u64;
        let s: i64 = if negative { -1 } else { 1 };
        self.acc.upper = if reset_upper { 0 } else { s * r as i64 };
        self.acc.lower = s * q as i64;
        self.acc.minus_zero = false;
        debug_assert!(q < D10);
        Ok(Done::next(64 + odd(x.p) + 18 * digit_sum(q)))
    }
}
