//! The 653's IAS block transfers: LDI/LIB (drum → IAS) and STI/SIB (IAS → drum)
//! (MACHINE.md §2.10). The drum address starts at the DA and the IAS position at the timing
//! ring; the transfer ends after band position 49, after IAS word 59, or (LIB/SIB) after the last
//! word of an IAS block. SET (27) is handled by the control unit's "DA in IAS moves the ring".

use crate::control::{Done, Exec, Instr};
use crate::Machine;

impl Machine {
    /// Walk the transfer; `f(drum address, IAS position)` moves one word.
    fn ias_transfer(
        &mut self,
        x: &Instr,
        block: bool,
        mut f: impl FnMut(&mut Machine, u16, usize) -> Result<(), crate::stop::StopKind>,
    ) -> Exec {
        let mut d = x.da;
        let mut r = self.ias.ring as usize % 60;
        let mut n = 0;
        loop {
            f(self, d, r)?;
            n += 1;
            let end = d % 50 == 49 || r == 59 || (block && r % 10 == 9);
            d += 1;
            r += 1;
            if end {
                break;
            }
        }
        self.ias.ring = (r % 60) as u8;
        Ok(Done::next(x.s0 + n))
    }

    /// LDI (09), LIB (08).
    pub(crate) fn ias_load(&mut self, x: &Instr, block: bool) -> Exec {
        self.ias_transfer(x, block, |m, d, r| {
            let w = m.read_checked(d)?;
            m.ias.set(r, w);
            Ok(())
        })
    }

    /// STI (29), SIB (28).
    pub(crate) fn ias_store(&mut self, x: &Instr, block: bool) -> Exec {
        self.ias_transfer(x, block, |m, d, r| {
            let w = m.read_checked(9000 + r as u16)?;
            m.drum.set(d, w);
            Ok(())
        })
    }
}
