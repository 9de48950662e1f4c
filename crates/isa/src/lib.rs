//! # isa — the IBM 650 instruction set
//!
//! The one op-code table ([`OPS`], looked up with [`op`]) is the single source of truth for the
//! emulator's dispatch, the disassembler ([`disassemble`]) and the assembler: op number, the SIMH
//! (Manual of Operation) mnemonic, the SOAP mnemonic, the option the op needs, the legal classes
//! of its data address, whether it reads an operand / writes storage, its timing formula and its
//! execution family. Everything follows MACHINE.md §2 (the Open SIMH `I650` model).
//!
//! Also here: the instruction-word fields ([`Fields`]) and the 653 index-tag rules
//! ([`index_tag`], MACHINE.md §1.4), which depend only on the drum size.

pub mod table;
pub mod tags;

pub use table::{
    op, op_by_mnemonic, op_by_soap_mnemonic, AddrClass, Family, OpInfo, OptionNeeded, RamacOp,
    TapeOp, Timing, OPS, SOAP_ALIASES,
};
pub use tags::{index_tag, IndexReg, Tagged};

use biquinary::{InvalidDigit, Word};

/// The three fields of an instruction word: op code (digits 10–9), data address (8–5) and
/// instruction address (4–1). The sign of the word is ignored (MACHINE.md §1.1).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub struct Fields {
    /// Operation code 00–99.
    pub op: u8,
    /// Data address 0000–9999.
    pub da: u16,
    /// Instruction address 0000–9999.
    pub ia: u16,
}

impl Fields {
    /// Split a word magnitude (below 10^10) into its fields.
    #[inline]
    pub const fn from_magnitude(m: u64) -> Fields {
        Fields {
            op: (m / 100_000_000) as u8,
            da: ((m / 10_000) % 10_000) as u16,
            ia: (m % 10_000) as u16,
        }
    }

    /// Split a word into its fields, validity-checked.
    pub fn from_word(w: &Word) -> Result<Fields, InvalidDigit> {
        Ok(Fields::from_magnitude(w.magnitude()?))
    }

    /// The magnitude of the instruction word with these fields.
    #[inline]
    pub const fn magnitude(&self) -> u64 {
        self.op as u64 * 100_000_000 + self.da as u64 * 10_000 + self.ia as u64
    }

    /// The positive word with these fields.
    pub fn to_word(&self) -> Word {
        Word::instruction(self.op, self.da, self.ia)
    }
}

/// Disassemble a word with SOAP mnemonics: `"RAU 0050 0007"`. An undefined op code shows as its
/// two digits (`"12 0000 0002"`); a word with an invalid digit as `"???? (invalid digit)"`.
pub fn disassemble(w: &Word) -> String {
    match Fields::from_word(w) {
        Ok(f) => {
            let name = match op(f.op) {
                Some(info) => info.soap.to_string(),
                None => format!("{:02}", f.op),
            };
            format!("{name} {:04} {:04}", f.da, f.ia)
        }
        Err(e) => format!("???? (invalid digit at position {})", e.position),
    }
}

/// Disassemble with the SIMH mnemonics, as SIMH's stop messages show an instruction:
/// `"STOP  0000  1000"` (mnemonic padded to 6, two blanks between addresses); `None` for an
/// undefined op code.
pub fn disassemble_simh(f: &Fields) -> Option<String> {
    op(f.op).map(|info| format!("{:<6}{:04}  {:04}", info.simh, f.da, f.ia))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_and_disassembly() {
        let w = Word::instruction(60, 50, 7);
        assert_eq!(disassemble(&w), "RAU 0050 0007");
        assert_eq!(disassemble(&w.negated()), "RAU 0050 0007");
        assert_eq!(disassemble(&Word::instruction(12, 0, 2)), "12 0000 0002");
        let f = Fields::from_word(&Word::instruction(70, 1951, 9999)).unwrap();
        assert_eq!(
            f,
            Fields {
                op: 70,
                da: 1951,
                ia: 9999
            }
        );
        assert_eq!(f.magnitude(), 7_019_519_999);
        assert_eq!(
            disassemble_simh(&Fields::from_magnitude(100001000)).unwrap(),
            "STOP  0000  1000"
        );
        assert_eq!(
            disassemble_simh(&Fields::from_magnitude(9101000002)).unwrap(),
            "BRD1  0100  0002"
        );
    }

    #[test]
    fn invalid_digit_disassembles_without_panic() {
        let w = Word::instruction(60, 50, 7).with_digit(3, biquinary::Digit::from_code(0));
        assert!(disassemble(&w).starts_with("????"));
    }
}
