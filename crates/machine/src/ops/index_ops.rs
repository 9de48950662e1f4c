//! The 653's index-register arithmetic: RAx/RSx (load) and AXx/SXx (add) (MACHINE.md §2.9).
//! A DA below 8000 is the operand itself (immediate); 8000–8003 and IAS addresses are read into
//! the distributor (validity-checked) and their four low digits (signed) are the operand. The
//! registers themselves are binary (see `index`).

use crate::control::{Done, Exec, Instr};
use crate::Machine;
use isa::IndexReg;

impl Machine {
    /// The operand of an index op.
    fn index_operand(&mut self, x: &Instr) -> Result<i32, crate::stop::StopKind> {
        if x.da < 8000 {
            return Ok(x.da as i32);
        }
        let w = self.read_checked(x.da)?;
        self.dist = w;
        let v = w.field(4, 1).map_err(|e| crate::stop::StopKind::Validity {
            address: x.da,
            position: e.position,
        })? as i32;
        Ok(if w.is_negative() { -v } else { v })
    }

    /// RAA, RSA, RAB, RSB, RAC, RSC.
    pub(super) fn index_load(&mut self, x: &Instr, r: IndexReg, negate: bool) -> Exec {
        let v = self.index_operand(x)?;
        self.index.set(r.index(), if negate { -v } else { v });
        Ok(Done::next(x.s0))
    }

    /// AXA, SXA, AXB, SXB, AXC, SXC.
    pub(super) fn index_add(&mut self, x: &Instr, r: IndexReg, negate: bool) -> Exec {
        let v = self.index_operand(x)?;
        let cur = self.index.get(r.index()) as i32;
        self.index
            .set(r.index(), if negate { cur - v } else { cur + v });
        Ok(Done::next(x.s0))
    }
}
