//! Shifts of the 20-digit accumulator: SRT, SRD, SLT and shift-and-count SCT (MACHINE.md §2.4).
//! The count is the units digit of the DA.

use crate::accumulator::D20;
use crate::control::{Done, Exec, Instr};
use crate::timing::odd;
use crate::Machine;

const POW10: [u128; 21] = {
    let mut t = [1u128; 21];
    let mut i = 1;
    while i < 21 {
        t[i] = t[i - 1] * 10;
        i += 1;
    }
    t
};

impl Machine {
    /// SRT.
    pub(super) fn shift_right(&mut self, x: &Instr) -> Exec {
        let n = (x.da % 10) as usize;
        let neg = self.acc.is_negative();
        let m = self.acc.magnitude() / POW10[n];
        self.acc.set_magnitude(neg, m);
        Ok(Done::next(3 + odd(x.p) + 2 * n as u32))
    }

    /// SRD: count 0 shifts 10 (but is charged as 0, as in SIMH); round on the last digit out.
    pub(super) fn shift_right_round(&mut self, x: &Instr) -> Exec {
        let u = (x.da % 10) as usize;
        let n = if u == 0 { 10 } else { u };
        let neg = self.acc.is_negative();
        let a = self.acc.magnitude();
        let mut m = a / POW10[n];
        if (a / POW10[n - 1]) % 10 >= 5 {
            m += 1;
        }
        self.acc.set_magnitude(neg, m);
        Ok(Done::next(4 + odd(x.p) + 2 * u as u32))
    }

    /// SLT: digits leaving the top are lost; no overflow.
    pub(super) fn shift_left(&mut self, x: &Instr) -> Exec {
        let n = (x.da % 10) as usize;
        let neg = self.acc.is_negative();
        let m = (self.acc.magnitude() * POW10[n]) % D20;
        self.acc.set_magnitude(neg, m);
        Ok(Done::next(3 + odd(x.p) + 2 * n as u32))
    }

    /// SCT: shift left until digit 20 is non-zero, counting from 10 − u (0 when u = 0); the
    /// count goes into the two low digits of the lower half; a count of 10 sets overflow.
    pub(super) fn shift_left_count(&mut self, x: &Instr) -> Exec {
        let u = (x.da % 10) as u32;
        let mut n = if u == 0 { 0 } else { 10 - u };
        let neg = self.acc.is_negative() && !self.acc.is_minus_zero();
        let mut m = self.acc.magnitude();
        let top = D20 / 10;
        let mut shifts = 0;
        if m / top == 0 {
            loop {
                if n == 10 {
                    self.overflow = true;
                    break;
                }
                m = (m % top) * 10;
                n += 1;
                shifts += 1;
                if m / top != 0 {
                    break;
                }
            }
        } else {
            n = 0;
        }
        let m = m - m % 100 + n as u128;
        self.acc.set_magnitude(neg, m);
        self.acc.minus_zero = false;
        Ok(Done::next(3 + odd(x.p) + 2 * shifts))
    }
}
