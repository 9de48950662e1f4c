//! Why the machine stopped (MACHINE.md §4): a typed value, part of normal operation.
//!
//! Every stop carries SIMH's IC (the address the instruction was fetched from, or the address a
//! failed fetch tried), the address register afterwards, and the instruction word when one was
//! fetched. `Display` gives SIMH's console message, e.g.
//! `Programmed Stop, IC: 01951 ( 0100001000+   STOP  0000  1000 )`.

use biquinary::Word;
use isa::Fields;
use std::fmt;

/// The kind of stop.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum StopKind {
    /// HLT (op 01) with the programmed-stop switch on STOP. AR shows the DA.
    Programmed,
    /// A card read with no card in the hopper (SIMH "I/O Error"). AR = the read band start.
    HopperEmpty,
    /// A punch with no punch attached, or another I/O failure (SIMH "I/O Error").
    IoError,
    /// Fetch from an address that does not exist, a DA not legal for the op, TLU past the end of
    /// storage. AR = the bad address.
    AddressError,
    /// Divide overflow / by zero, FDV by zero (always), or overflow with the overflow-stop switch
    /// on. AR = DA.
    Overflow,
    /// A word read from storage holds an invalid bi-quinary code (not in SIMH).
    Validity {
        /// Where the word came from (drum/IAS address, or 8000–8003 for a register).
        address: u16,
        /// The highest-order bad digit position (1..=10), or 0 for the sign.
        position: u8,
    },
    /// An undefined op code or one whose option is not enabled. AR = the instruction's address.
    UnknownOpcode,
    /// BD op with a distributor digit neither 8 nor 9 (SIMH "Opcode Execution Error"). AR = DA.
    ExecutionError,
    /// NOP at 0000 with IA 0000 (SIMH's idle-loop detector, "HALT instruction").
    Halt,
    /// The instruction limit of this GO was reached (AR = the next instruction).
    Limit,
    /// An [`Observer`](crate::Observer) asked to stop (a breakpoint or watchpoint; SIMH
    /// "Breakpoint"). AR = the next instruction to fetch.
    Break,
}

impl StopKind {
    /// Short name: `programmed`, `hopper-empty`, `io-error`, `address-error`, `overflow`,
    /// `validity`, `unknown-opcode`, `execution-error`, `halt`, `limit`, `break`.
    pub const fn name(&self) -> &'static str {
        match self {
            StopKind::Programmed => "programmed",
            StopKind::HopperEmpty => "hopper-empty",
            StopKind::IoError => "io-error",
            StopKind::AddressError => "address-error",
            StopKind::Overflow => "overflow",
            StopKind::Validity { .. } => "validity",
            StopKind::UnknownOpcode => "unknown-opcode",
            StopKind::ExecutionError => "execution-error",
            StopKind::Halt => "halt",
            StopKind::Limit => "limit",
            StopKind::Break => "break",
        }
    }

    /// SIMH's message text (validity and limit are this emulator's own).
    pub fn message(&self) -> String {
        match self {
            StopKind::Programmed => "Programmed Stop".into(),
            StopKind::HopperEmpty | StopKind::IoError => "I/O Error".into(),
            StopKind::AddressError => "Address Error".into(),
            StopKind::Overflow => "Overflow".into(),
            StopKind::Validity {
                address,
                position: 0,
            } => format!("Validity Check at {address:04} sign"),
            StopKind::Validity { address, position } => {
                format!("Validity Check at {address:04} digit {position}")
            }
            StopKind::UnknownOpcode => "Unknown Opcode".into(),
            StopKind::ExecutionError => "Opcode Execution Error".into(),
            StopKind::Halt => "HALT instruction".into(),
            StopKind::Limit => "Instruction limit reached".into(),
            StopKind::Break => "Breakpoint".into(),
        }
    }
}

/// A stop with its addresses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Stop {
    /// What happened.
    pub kind: StopKind,
    /// SIMH's IC: address of the instruction (or of the failed fetch).
    pub ic: u16,
    /// Address register after the stop.
    pub ar: u16,
    /// The instruction word fetched from IC (`None` when the fetch itself failed).
    pub instruction: Option<Word>,
}

impl Stop {
    /// Short kind name (see [`StopKind::name`]).
    pub const fn name(&self) -> &'static str {
        self.kind.name()
    }
}

/// The mnemonics a stop message shows the instruction with (SIMH `SET CPU DEFAULTMNE` /
/// `SOAPMNE`; display only).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub enum Mnemonics {
    /// The Manual of Operation's: `RD`, `STOP`, `BRNZU` (SIMH's default).
    #[default]
    Simh,
    /// SOAP's: `RD1`, `HLT`, `NZU`.
    Soap,
}

impl Stop {
    /// SIMH's stop message with the given mnemonics (`Display` uses [`Mnemonics::Simh`]).
    pub fn message(&self, mnemonics: Mnemonics) -> String {
        let mut out = format!("{}, IC: {:05}", self.kind.message(), self.ic);
        if let Some(w) = self.instruction {
            // SIMH disassembles with the options in force: an op that stopped as unknown shows
            // as "N Unknown opcode" even when it is defined for another option.
            let unknown = |op: u8| format!(" {op} Unknown opcode");
            let text = Fields::from_word(&w).ok().map(|fl| match self.kind {
                StopKind::UnknownOpcode => unknown(fl.op),
                _ => match isa::op(fl.op) {
                    Some(info) => {
                        let name = match mnemonics {
                            Mnemonics::Simh => info.simh,
                            Mnemonics::Soap => info.soap,
                        };
                        format!("{name:<6}{:04}  {:04}", fl.da, fl.ia)
                    }
                    None => unknown(fl.op),
                },
            });
            match text {
                Some(t) if t.starts_with(' ') => out.push_str(&format!(" ( {w}   {t})")),
                Some(t) => out.push_str(&format!(" ( {w}   {t} )")),
                None => out.push_str(&format!(" ( {w} )")),
            }
        }
        out
    }
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(Mnemonics::Simh))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_like_simh() {
        let s = Stop {
            kind: StopKind::Programmed,
            ic: 1951,
            ar: 0,
            instruction: Some(Word::instruction(1, 0, 1000)),
        };
        assert_eq!(
            s.to_string(),
            "Programmed Stop, IC: 01951 ( 0100001000+   STOP  0000  1000 )"
        );
        let s = Stop {
            kind: StopKind::UnknownOpcode,
            ic: 1,
            ar: 1,
            instruction: Some(Word::instruction(12, 0, 2)),
        };
        assert_eq!(
            s.to_string(),
            "Unknown Opcode, IC: 00001 ( 1200000002+    12 Unknown opcode)"
        );
        let s = Stop {
            kind: StopKind::AddressError,
            ic: 9999,
            ar: 9999,
            instruction: None,
        };
        assert_eq!(s.to_string(), "Address Error, IC: 09999");
        assert_eq!(s.name(), "address-error");
        let s = Stop {
            kind: StopKind::HopperEmpty,
            ic: 8000,
            ar: 1951,
            instruction: Some(Word::instruction(70, 1951, 9999)),
        };
        assert_eq!(
            s.message(Mnemonics::Soap),
            "I/O Error, IC: 08000 ( 7019519999+   RD1   1951  9999 )"
        );
        assert_eq!(
            s.to_string(),
            "I/O Error, IC: 08000 ( 7019519999+   RD    1951  9999 )"
        );
        let s = Stop {
            kind: StopKind::UnknownOpcode,
            ic: 1,
            ar: 1,
            instruction: Some(Word::instruction(4, 8010, 2)),
        };
        assert_eq!(
            s.to_string(),
            "Unknown Opcode, IC: 00001 ( 0480100002+    4 Unknown opcode)"
        );
    }
}
