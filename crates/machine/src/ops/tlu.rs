//! Table lookup, TLU (84) and TLE (63) (MACHINE.md §2.7). The search argument is the
//! distributor; on the drum the search starts at the first word of the DA's band and skips band
//! positions 48 and 49; in IAS it starts at the DA. The result DA + n (SIMH's offset quirk when
//! the DA is not a band start) goes into digits 8–5 of the lower accumulator.

use crate::cell::Cell;
use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::timing::odd;
use crate::Machine;

impl Machine {
    /// TLU (`equal` false: first magnitude ≥ argument) and TLE (first equal magnitude).
    pub(super) fn table_lookup(&mut self, x: &Instr, equal: bool) -> Exec {
        let arg = self.dist.mag();
        let hit = |c: Cell| {
            if equal {
                c.mag() == arg
            } else {
                c.mag() >= arg
            }
        };
        let ias = self.is_ias(x.da);
        let (start, end, skip) = if ias {
            (x.da, 9060, false)
        } else {
            (x.da - x.da % 50, self.drum.cells.len() as u16, true)
        };
        let mut a = start;
        loop {
            if a >= end {
                self.ar = a;
                return Err(StopKind::AddressError);
            }
            if !(skip && a % 50 >= 48) && hit(self.read_cell(a)?) {
                break;
            }
            a += 1;
        }
        let n = (a - start) as u32;
        let result = (x.da as u64 + n as u64) % 10_000;
        let lower = Cell::from_i64(self.acc.lower).with_field_of(result * 10_000, 8, 5);
        self.acc.lower = lower.signed();
        Ok(Done::next(6 + odd(x.p) + n))
    }
}
