//! Table lookup, TLU (84) and TLE (63) (MACHINE.md §2.7). The search argument is the
//! distributor; on the drum the search starts at the first word of the DA's band and skips band
//! positions 48 and 49; in IAS it starts at the DA. Each table word is validity-checked as it
//! leaves storage and compared with the argument digit by digit from the high-order end. The
//! result DA + n (SIMH's offset quirk when the DA is not a band start) goes into digits 8–5 of
//! the lower accumulator (the core's address insertion).

use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::Machine;
use biquinary::Word;
use std::cmp::Ordering;

/// Compare the magnitudes of two valid words digit by digit, high order first.
fn compare_magnitudes(a: &Word, b: &Word) -> Ordering {
    for pos in (1..=10u8).rev() {
        match a.digit(pos).value().cmp(&b.digit(pos).value()) {
            Ordering::Equal => {}
            other => return other,
        }
    }
    Ordering::Equal
}

impl Machine {
    /// TLU (`equal` false: first magnitude ≥ argument) and TLE (first equal magnitude).
    pub(super) fn table_lookup(&mut self, x: &Instr, equal: bool) -> Exec {
        let arg = self.dist;
        let hit = |w: &Word| {
            if equal {
                w.digits() == arg.digits()
            } else {
                compare_magnitudes(w, &arg) != Ordering::Less
            }
        };
        let ias = self.is_ias(x.da);
        let (start, end, skip) = if ias {
            (x.da, 9060, false)
        } else {
            (x.da - x.da % 50, self.drum.len() as u16, true)
        };
        let mut a = start;
        loop {
            if a >= end {
                self.ar = a;
                return Err(StopKind::AddressError);
            }
            if !(skip && a % 50 >= 48) && hit(&self.read_checked(a)?) {
                break;
            }
            a += 1;
        }
        let n = (a - start) as u32;
        let result = ((x.da as u32 + n) % 10_000) as u16;
        self.acc.set_lower_address(result);
        Ok(Done::next(x.s0 + n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digit_comparison_is_numeric() {
        let w = |s: &str| s.parse::<Word>().unwrap();
        assert_eq!(compare_magnitudes(&w("-5"), &w("4")), Ordering::Greater);
        assert_eq!(compare_magnitudes(&w("49"), &w("50")), Ordering::Less);
        assert_eq!(
            compare_magnitudes(&w("9000000000"), &w("8999999999")),
            Ordering::Greater
        );
        assert_eq!(compare_magnitudes(&w("-0"), &w("0")), Ordering::Equal);
    }
}
