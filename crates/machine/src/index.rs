//! The 653's index registers A, B, C (8005–8007): four digits and a sign, −9999…+9999.

/// The three index registers.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct IndexRegisters {
    regs: [i16; 3],
}

impl IndexRegisters {
    /// Register 0, 1, 2 (A, B, C).
    #[inline]
    pub(crate) fn get(&self, which: usize) -> i16 {
        self.regs[which]
    }

    /// Set a register; the value is reduced into −9999…+9999 keeping its sign (MACHINE.md §2.9).
    #[inline]
    pub(crate) fn set(&mut self, which: usize, v: i32) {
        self.regs[which] = (v % 10_000) as i16;
    }
}

impl IndexRegisters {
    /// A developed address: `base` plus the register's contents, reduced modulo 10000 into
    /// 0000–9999 (MACHINE.md §1.4).
    #[inline]
    pub(crate) fn developed(&self, base: u16, reg: Option<isa::IndexReg>) -> u16 {
        match reg {
            None => base,
            Some(r) => (base as i32 + self.regs[r.index()] as i32).rem_euclid(10_000) as u16,
        }
    }
}

impl IndexRegisters {
    /// [`IndexRegisters::developed`] with the register as 0 (none) or 1–3 (A–C), for a `base`
    /// of 0000–9999: the sum is within −9999…19998, so one addition or subtraction of 10000
    /// reduces it.
    #[inline]
    pub(crate) fn developed_by(&self, base: u16, reg: u8) -> u16 {
        if reg == 0 {
            return base;
        }
        debug_assert!(base < 10_000);
        let v = base as i32 + self.regs[(reg - 1) as usize] as i32;
        (if v < 0 {
            v + 10_000
        } else if v >= 10_000 {
            v - 10_000
        } else {
            v
        }) as u16
    }
}
