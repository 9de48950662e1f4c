//! The 653's index tagging of instruction addresses (MACHINE.md §1.4), as SIMH models it.
//!
//! A tagged address names an index register whose contents are added to the untagged base; the
//! machine does the addition (it holds the registers). On a 1K/2K drum the ranges 2000–7999 and
//! 9200–9799 are tags; on a 4K drum ("Model 4") 0000–3999 are real addresses and the tag is
//! encoded in the DA's and IA's thousands digits instead.

/// One of the 653's three index registers (8005, 8006, 8007).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum IndexReg {
    /// Index register A, 8005.
    A,
    /// Index register B, 8006.
    B,
    /// Index register C, 8007.
    C,
}

impl IndexReg {
    /// 0, 1, 2 for A, B, C.
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            IndexReg::A => 0,
            IndexReg::B => 1,
            IndexReg::C => 2,
        }
    }

    /// The register's storage address (8005–8007).
    pub const fn address(self) -> u16 {
        8005 + self.index() as u16
    }

    const fn from_tag(tag: u8) -> Option<IndexReg> {
        match tag {
            1 => Some(IndexReg::A),
            2 => Some(IndexReg::B),
            3 => Some(IndexReg::C),
            _ => None,
        }
    }
}

/// The untagged addresses of an instruction and the registers to add to them.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Tagged {
    /// DA with the tag removed.
    pub da: u16,
    /// Register to add to the DA.
    pub da_reg: Option<IndexReg>,
    /// IA with the tag removed.
    pub ia: u16,
    /// Register to add to the IA.
    pub ia_reg: Option<IndexReg>,
}

impl Tagged {
    /// Number of tags applied (each costs one word time).
    pub const fn count(&self) -> u32 {
        self.da_reg.is_some() as u32 + self.ia_reg.is_some() as u32
    }
}

/// The 1K/2K rule, also used for IAS tags (9200–9799) on any drum.
const fn small_drum(addr: u16) -> (u16, Option<IndexReg>) {
    match addr {
        2000..=3999 => (addr - 2000, Some(IndexReg::A)),
        4000..=5999 => (addr - 4000, Some(IndexReg::B)),
        6000..=7999 => (addr - 6000, Some(IndexReg::C)),
        _ => ias_tag(addr),
    }
}

const fn ias_tag(addr: u16) -> (u16, Option<IndexReg>) {
    match addr {
        9200..=9399 => (addr - 200, Some(IndexReg::A)),
        9400..=9599 => (addr - 400, Some(IndexReg::B)),
        9600..=9799 => (addr - 600, Some(IndexReg::C)),
        _ => (addr, None),
    }
}

/// Split the DA and IA of an instruction into base and index register, for a 4K drum
/// (`four_k`) or a 1K/2K drum. Returns `None` when neither address is tagged (the common case).
#[inline]
pub const fn index_tag(da: u16, ia: u16, four_k: bool) -> Option<Tagged> {
    let t = if !four_k {
        let (d, dr) = small_drum(da);
        let (i, ir) = small_drum(ia);
        Tagged {
            da: d,
            da_reg: dr,
            ia: i,
            ia_reg: ir,
        }
    } else if da >= 9200 && da <= 9799 {
        let (d, dr) = ias_tag(da);
        let (i, ir) = ias_tag(ia);
        Tagged {
            da: d,
            da_reg: dr,
            ia: i,
            ia_reg: ir,
        }
    } else {
        let mut tag = 0u8;
        let mut d = da;
        if da >= 4000 && da <= 7999 {
            d = da - 4000;
            tag |= 2;
        }
        let mut i = ia;
        if ia >= 4000 && ia <= 7999 {
            i = ia - 4000;
            tag |= 1;
        } else if (ia >= 8800 && ia <= 8899) || (ia >= 9800 && ia <= 9899) {
            i = ia - 800;
            tag |= 1;
        }
        let (i2, ir) = ias_tag(i);
        Tagged {
            da: d,
            da_reg: IndexReg::from_tag(tag),
            ia: i2,
            ia_reg: ir,
        }
    };
    if t.da == da && t.ia == ia && t.da_reg.is_none() && t.ia_reg.is_none() {
        None
    } else {
        Some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_k_tags() {
        let t = index_tag(2100, 6001, false).unwrap();
        assert_eq!((t.da, t.da_reg), (100, Some(IndexReg::A)));
        assert_eq!((t.ia, t.ia_reg), (1, Some(IndexReg::C)));
        assert_eq!(t.count(), 2);
        let t = index_tag(9250, 1, false).unwrap();
        assert_eq!((t.da, t.da_reg), (9050, Some(IndexReg::A)));
        assert!(index_tag(100, 1999, false).is_none());
        assert!(index_tag(8001, 9059, false).is_none());
    }

    #[test]
    fn four_k_tags() {
        assert!(index_tag(3999, 100, true).is_none());
        let t = index_tag(4100, 5000, true).unwrap();
        // tag bits 2 (DA) + 1 (IA) = 3 → C, added to the DA only
        assert_eq!(
            (t.da, t.da_reg, t.ia, t.ia_reg),
            (100, Some(IndexReg::C), 1000, None)
        );
        let t = index_tag(100, 9850, true).unwrap();
        assert_eq!((t.da, t.da_reg, t.ia), (100, Some(IndexReg::A), 9050));
        let t = index_tag(9450, 9650, true).unwrap();
        assert_eq!((t.da_reg, t.ia_reg), (Some(IndexReg::B), Some(IndexReg::C)));
    }
}
