//! SOAP II's symbolic-operation table (the machine mnemonics come from the workspace's one
//! op-code table, [`isa::OPS`] with [`isa::op_by_soap_mnemonic`]; the pseudo-ops are here) and its "optimizing table" of timing words (SOAP.md §6, §8.1).
//!
//! A timing word is `D10 D9 | I8 I7 I6 I5 | 0 X S B`: D delta for an even/odd base, I delta for an
//! even/odd base, X = 8 marks an index-register op (with S = 9) or SRD (with S = 8), S = 8 marks a
//! shift, B = 9 means D-based (the base becomes the D equivalent) and 8 means L-based.

/// A pseudo-operation of SOAP II (§9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Pseudo {
    /// ALF: alphabetic constant.
    Alf,
    /// BLA: block availability.
    Bla,
    /// BLR: block reservation.
    Blr,
    /// BOP: begin program (re-initialise).
    Bop,
    /// EQU: equivalence.
    Equ,
    /// HED: heading.
    Hed,
    /// PAT: punch availability table.
    Pat,
    /// RBR: relocatable block reservation.
    Rbr,
    /// REG: region.
    Reg,
    /// REL: relocation deltas.
    Rel,
    /// REQ: relocatable equivalence.
    Req,
    /// SYN: synonym.
    Syn,
}

/// Pseudo-op mnemonics.
const PSEUDOS: &[(&str, Pseudo)] = &[
    ("ALF", Pseudo::Alf),
    ("BLA", Pseudo::Bla),
    ("BLR", Pseudo::Blr),
    ("BOP", Pseudo::Bop),
    ("EQU", Pseudo::Equ),
    ("HED", Pseudo::Hed),
    ("PAT", Pseudo::Pat),
    ("RBR", Pseudo::Rbr),
    ("REG", Pseudo::Reg),
    ("REL", Pseudo::Rel),
    ("REQ", Pseudo::Req),
    ("SYN", Pseudo::Syn),
];

/// What a 3-character op field means.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OpField {
    /// A machine operation code.
    Machine(u8),
    /// A pseudo-operation.
    Pseudo(Pseudo),
    /// Blank or unknown: the BLANK OP error.
    Illegal,
    /// A numeric op with non-digits: SOAP computes a garbage code (unsupported).
    Garbage,
}

/// Decodes the (normalised, upper-case) op field of columns 48–50 (§6.1).
pub fn decode_op(op: &[u8; 3]) -> OpField {
    if op == b"   " {
        return OpField::Illegal;
    }
    if op[0] == b' ' {
        return match (op[1], op[2]) {
            (a @ b'0'..=b'9', b @ b'0'..=b'9') => OpField::Machine((a - b'0') * 10 + (b - b'0')),
            // ` 0 ` is not op 00: SOAP II on the emulator stops with an Opcode Execution Error
            // (BD1 at 1778), found by the differential test
            (b'0', b' ') => OpField::Garbage,
            (a @ b'1'..=b'9', b' ') => OpField::Machine((a - b'0') * 10),
            _ => OpField::Garbage,
        };
    }
    if let Some(info) = std::str::from_utf8(op)
        .ok()
        .and_then(isa::op_by_soap_mnemonic)
    {
        return OpField::Machine(info.code);
    }
    if let Some(&(_, p)) = PSEUDOS.iter().find(|(m, _)| m.as_bytes() == op) {
        return OpField::Pseudo(p);
    }
    OpField::Illegal
}

/// The SOAP mnemonic of an op code that SOAP II's table knows (from the one op-code table,
/// [`isa::OPS`]): `None` for 12, 13, 62 and TLE (63).
pub fn mnemonic(code: u8) -> Option<&'static str> {
    isa::op(code)
        .filter(|o| isa::op_by_soap_mnemonic(o.soap).is_some())
        .map(|o| o.soap)
}

/// True if the op's D address is a drum operand whose timing matters: the data word of a
/// D-based op (not the band of an I/O op) or the target of a branch. False for NOP/HLT, shifts
/// (D is a count), index-register ops (D is a value) and tape/disk ops.
///
/// Derived from the one op-code table ([`isa::OPS`]): ops that read or write their D, the
/// branches the emulator executes, the IAS block transfers (D is the drum band) and TLU (SOAP II
/// has no TLE).
pub fn d_is_timed(code: u8) -> bool {
    use isa::Family as F;
    isa::op(code).is_some_and(|o| {
        o.reads
            || o.writes
            || matches!(
                o.family,
                F::BranchUpperNonZero
                    | F::BranchNonZero
                    | F::BranchMinus
                    | F::BranchOverflow
                    | F::BranchIndexNonZero(_)
                    | F::BranchIndexMinus(_)
                    | F::BranchDigit8 { .. }
                    | F::IasLoad { .. }
                    | F::IasStore { .. }
                    | F::TableLookup { equal: false }
            )
    })
}

/// The timing word used for an illegal (BLANK OP) operation.
pub const ILLEGAL_TIMING: u64 = 5505050999;

/// The timing word of each op code 00–99 (drum 0800–0899 of SOAP II), §8.1.
pub fn timing_word(code: u8) -> u64 {
    match code {
        0 | 1 => 404_0998,
        2 => 33_2322_0999,
        3..=7 | 55..=57 => 505_0998,
        8 | 28 => 33_1212_0999,
        9 | 29 => 33_0202_0999,
        10 | 11 | 15..=18 | 60 | 61 | 65..=68 => 33_0504_0999,
        12 | 13 | 62 | 63 => 99_9999_9999,
        14 | 64 => 33_1110_0999,
        19 => 33_2120_0999,
        20 => 54_0303_0999,
        21 => 45_0303_0999,
        22 | 23 => 34_0303_0999,
        24 | 69 => 33_0303_0999,
        25 | 54 | 90 | 99 => 44_0505_0998,
        26 | 27 => 505_0998,
        30 | 35 | 36 => 988,
        31 => 888,
        32 | 33 | 37 | 38 => 33_2726_0999,
        34 | 39 => 33_0000_0999,
        40..=43 | 46 | 48 | 49 => 33_0404_0998,
        44 => 34_0405_0998,
        45 => 43_0504_0998,
        47 | 91..=98 => 33_0505_0998,
        50..=53 | 58 | 59 | 80..=83 | 88 | 89 => 898,
        70..=78 => 999,
        79 => 505_0999,
        84 => 33_0506_0999,
        85..=87 => 606_0998,
        _ => 99_9999_9999,
    }
}

/// Digit `n` (10 = leftmost … 1 = units) of a 10-digit word.
pub fn digit(w: u64, n: u32) -> u64 {
    (w / 10u64.pow(n - 1)) % 10
}

/// The kind of I-delta rule a timing word selects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IRule {
    /// I delta from digits 8–7 / 6–5.
    Table,
    /// Shift table, SRT/SLT/SCT column.
    Shift,
    /// Shift table, SRD column.
    ShiftSrd,
    /// Index-register table.
    Index,
}

/// A timing word. SOAP II tests its control digits with BD (branch on digit 8/9) instructions
/// only when it needs them, so a damaged digit (§8.4) matters only then: the accessors return
/// `None` where SOAP II would stop with an "Opcode Execution Error".
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Timing {
    /// The raw word.
    pub word: u64,
}

impl Timing {
    /// Wraps a timing word.
    pub fn new(word: u64) -> Timing {
        Timing { word }
    }

    /// True for D-based ops (B = 9), false for L-based (B = 8); tested after a successful D.
    pub fn d_based(&self) -> Option<bool> {
        match digit(self.word, 1) {
            9 => Some(true),
            8 => Some(false),
            _ => None,
        }
    }

    /// Which I-delta rule applies (digits S and X).
    pub fn rule(&self) -> Option<IRule> {
        match (digit(self.word, 2), digit(self.word, 3)) {
            (9, 9) => Some(IRule::Table),
            (9, 8) => Some(IRule::Index),
            (8, 9) => Some(IRule::Shift),
            (8, 8) => Some(IRule::ShiftSrd),
            _ => None,
        }
    }

    /// The D delta for a base of the given parity.
    pub fn d_delta(&self, base: i64) -> i64 {
        let n = if base.rem_euclid(2) == 0 { 10 } else { 9 };
        digit(self.word, n) as i64
    }

    /// The I delta for a base of the given parity and the D address stored in the word.
    pub fn i_delta(&self, base: i64, stored_d: i64) -> Option<i64> {
        let odd = base.rem_euclid(2) == 1;
        Some(match self.rule()? {
            IRule::Table => {
                let (hi, lo) = if odd { (6, 5) } else { (8, 7) };
                (digit(self.word, hi) * 10 + digit(self.word, lo)) as i64
            }
            IRule::Shift => shift_delta(stored_d, odd, false),
            IRule::ShiftSrd => shift_delta(stored_d, odd, true),
            IRule::Index => index_delta(stored_d, odd),
        })
    }
}

/// Shift table (§8.1.1), by the units digit of the D address.
fn shift_delta(d: i64, odd: bool, srd: bool) -> i64 {
    let u = d.rem_euclid(10);
    let even = if srd {
        if u == 0 {
            25
        } else {
            5 + 2 * u
        }
    } else {
        match u {
            0 => 23,
            1 => 7,
            _ => 3 + 2 * u,
        }
    };
    if odd {
        even - 1
    } else {
        even
    }
}

/// Index-register table (§8.1.2), by the value of the D address.
fn index_delta(d: i64, odd: bool) -> i64 {
    match d {
        0..=1999 => 6,
        2000..=7999 => 7,
        8000 => 8,
        8001 => 6,
        8002 if odd => 8,
        8002 => 9,
        8003 if odd => 9,
        8003 => 8,
        8004..=9059 => 8,
        _ => 9,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_has_110_entries() {
        let machine = (0..100).filter(|&c| mnemonic(c).is_some()).count();
        assert_eq!(machine + isa::SOAP_ALIASES.len() + PSEUDOS.len(), 110);
    }

    #[test]
    fn decode_numeric_and_symbolic() {
        assert_eq!(decode_op(b" 69"), OpField::Machine(69));
        assert_eq!(decode_op(b" 1 "), OpField::Machine(10));
        assert_eq!(decode_op(b" 5 "), OpField::Machine(50));
        assert_eq!(decode_op(b" 0 "), OpField::Garbage);
        assert_eq!(decode_op(b" 00"), OpField::Machine(0));
        assert_eq!(decode_op(b"RAU"), OpField::Machine(60));
        assert_eq!(decode_op(b"BDO"), OpField::Machine(90));
        assert_eq!(decode_op(b"WR1"), OpField::Machine(71));
        assert_eq!(decode_op(b"XYZ"), OpField::Illegal);
        assert_eq!(decode_op(b"   "), OpField::Illegal);
        assert_eq!(decode_op(b" RA"), OpField::Garbage);
        assert_eq!(decode_op(b"EQU"), OpField::Pseudo(Pseudo::Equ));
    }

    #[test]
    fn timed_d_from_the_op_table() {
        // the list the listing used before it was derived from isa::OPS, less the codes SOAP II
        // knows no mnemonic for (12, 13, 62, TLE 63: only numeric ops, constants in the listing)
        let timed = |c: u8| {
            matches!(c, 2 | 8..=24 | 28 | 29 | 32..=34 | 37..=49 | 60..=69 | 84 | 90..=99)
                && mnemonic(c).is_some()
        };
        for c in 0..100 {
            assert_eq!(d_is_timed(c), timed(c), "op {c:02}");
        }
    }

    #[test]
    fn deltas() {
        let rau = Timing::new(timing_word(60));
        assert_eq!(rau.d_based(), Some(true));
        assert_eq!(rau.d_delta(4), 3);
        assert_eq!(rau.i_delta(7, 0), Some(4));
        assert_eq!(rau.i_delta(6, 0), Some(5));
        let stl = Timing::new(timing_word(20));
        assert_eq!(stl.d_delta(1), 4);
        assert_eq!(stl.d_delta(2), 5);
        let srt = Timing::new(timing_word(30));
        assert_eq!(srt.rule(), Some(IRule::Shift));
        assert_eq!(srt.i_delta(21, 0), Some(22));
        assert_eq!(srt.i_delta(49, 4), Some(10));
        let srd = Timing::new(timing_word(31));
        assert_eq!(srd.rule(), Some(IRule::ShiftSrd));
        assert_eq!(srd.i_delta(29, 0), Some(24));
        assert_eq!(srd.i_delta(0, 9), Some(23));
        let raa = Timing::new(timing_word(80));
        assert_eq!(raa.rule(), Some(IRule::Index));
        assert_eq!(raa.d_based(), Some(false));
        assert_eq!(raa.i_delta(0, 8002), Some(9));
        assert_eq!(raa.i_delta(1, 8003), Some(9));
        assert_eq!(raa.i_delta(1, 9999), Some(9));
        assert_eq!(Timing::new(33_0504_0990).d_based(), None);
        assert_eq!(Timing::new(33_0504_0909).i_delta(0, 0), None);
    }
}
