//! The op-code table: one entry per defined op code (97 of them, MACHINE.md §2).
//!
//! Columns: op number, SIMH mnemonic, SOAP mnemonic, option needed, legal data-address classes,
//! reads an operand (R), writes storage (W), timing formula kind, execution family, and whether
//! this emulator implements it (the inquiry ops BIN and RPY are listed but not implemented, as
//! in SIMH; executing them stops with "Unknown Opcode").

use crate::tags::IndexReg;
use biquinary::float::AddKind;

/// The option an op code needs (MACHINE.md §1.2).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum OptionNeeded {
    /// The basic 650.
    Basic,
    /// The 653 storage unit (IAS, index registers, floating point, synchronizers 2/3).
    StorageUnit,
    /// The 652 control unit (tape, RAMAC, inquiry).
    ControlUnit,
    /// The table-lookup-on-equal feature (`SET CPU TLE`).
    TableLookupEqual,
    /// The 652 and the 653 (RAMAC ops, whose only legal address 9000 is an IAS address).
    ControlAndStorage,
}

/// A set of legal data-address classes (MACHINE.md §1.3), as bits.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct AddrClass(pub u8);

impl AddrClass {
    /// D: the drum, 0000 … drum size − 1.
    pub const DRUM: AddrClass = AddrClass(1);
    /// R: 8000–8003 (console switches, distributor, lower and upper accumulator).
    pub const REGISTER: AddrClass = AddrClass(2);
    /// IR: 8005–8007, the index registers (653).
    pub const INDEX: AddrClass = AddrClass(4);
    /// T: 8010–8015, the tape units (652).
    pub const TAPE: AddrClass = AddrClass(8);
    /// IAS: 9000–9059 (653).
    pub const IAS: AddrClass = AddrClass(16);
    /// Exactly 9000 (the RAMAC ops).
    pub const IAS_9000: AddrClass = AddrClass(32);

    /// The union of two sets.
    pub const fn or(self, other: AddrClass) -> AddrClass {
        AddrClass(self.0 | other.0)
    }

    /// True when every class of `other` is in `self`.
    pub const fn contains(self, other: AddrClass) -> bool {
        self.0 & other.0 == other.0 && other.0 != 0
    }

    /// True when the sets share a class.
    pub const fn intersects(self, other: AddrClass) -> bool {
        self.0 & other.0 != 0
    }
}

const D: AddrClass = AddrClass::DRUM;
const DI: AddrClass = AddrClass(1 | 16);
const DRI: AddrClass = AddrClass(1 | 2 | 16);
const DRXI: AddrClass = AddrClass(1 | 2 | 4 | 16);
const ALL: AddrClass = AddrClass(1 | 2 | 4 | 8 | 16);
const T: AddrClass = AddrClass::TAPE;
const I: AddrClass = AddrClass::IAS;
const I9: AddrClass = AddrClass::IAS_9000;

/// The timing formula SIMH charges as the execution time S (MACHINE.md §2 column S and §3).
/// "even"/"odd" refer to the drum position p at which the instruction executes.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Timing {
    /// A constant number of word times (NOP, HLT 0; SET, index ops 3; LDD, STD 4; tape, RAMAC 5).
    Fixed(u8),
    /// `base` + 1 when p is even (RAU/RSU 5, STL 5).
    PlusEven(u8),
    /// `base` + 1 when p is odd (RAL…RSM 5, STU 5, SDA/SIA 4).
    PlusOdd(u8),
    /// AU/SU: 5 + (p even) + 2 when the halves were complemented.
    AddUpper,
    /// AL/SL/AML/SML: 5 + (p odd) + 2 when complemented.
    AddLower,
    /// MPY: 4 + (p odd) + 2 × 10 shifts + 18 × additions.
    Multiply,
    /// DIV/DVR: 64 + (p odd) + 18 × sum of the quotient digits.
    Divide,
    /// SRT/SLT (`base` 3) and SRD (`base` 4): base + (p odd) + 2 × (DA units digit).
    Shift(u8),
    /// SCT: 3 + (p odd) + 2 × shifts done.
    ShiftCount,
    /// Branches: 2 + 1 if taken.
    Branch,
    /// NZU: 2 + (p odd) + 1 if taken.
    BranchOdd,
    /// NZE: 1 + (p even) + 1 if taken.
    BranchEven,
    /// FAD family: 9 + (p odd) + alignment, sign and normalisation steps.
    FloatAdd,
    /// FMP: 9 + (p odd) + shifts, additions and normalisation.
    FloatMultiply,
    /// FDV: 25 + (p odd) + subtractions, shifts and normalisation.
    FloatDivide,
    /// TLU/TLE: 6 + (p odd) + words examined.
    TableLookup,
    /// LDI/LIB/STI/SIB: 3 + words transferred.
    IasTransfer,
    /// Card read: 312 word times (+ the reader interlock of 3125).
    CardRead,
    /// Card punch: 364 word times (+ the punch interlock of 6250).
    CardPunch,
    /// Not implemented by SIMH / by this emulator.
    None,
}

impl Timing {
    /// The part of S that the formula fixes once the drum position `p` of execution is known:
    /// its constant and its parity term (and MPY's 2 × 10 shifts). The op adds what depends on
    /// the data: a complement (+2), 18 per addition or subtraction, 2 per shift place, 1 for a
    /// taken branch, the words of a table lookup or IAS transfer, and for floating point the
    /// step counts of the core (which include the 9 or 25).
    #[inline]
    pub const fn fixed_part(self, p: u32) -> u32 {
        let odd = p & 1;
        let even = odd ^ 1;
        match self {
            Timing::Fixed(n) => n as u32,
            Timing::PlusEven(b) => b as u32 + even,
            Timing::PlusOdd(b) => b as u32 + odd,
            Timing::AddUpper => 5 + even,
            Timing::AddLower => 5 + odd,
            Timing::Multiply => 4 + odd + 2 * 10,
            Timing::Divide => 64 + odd,
            Timing::Shift(b) => b as u32 + odd,
            Timing::ShiftCount => 3 + odd,
            Timing::Branch => 2,
            Timing::BranchOdd => 2 + odd,
            Timing::BranchEven => 1 + even,
            Timing::FloatAdd | Timing::FloatMultiply | Timing::FloatDivide => odd,
            Timing::TableLookup => 6 + odd,
            Timing::IasTransfer => 3,
            Timing::CardRead => 312,
            Timing::CardPunch => 364,
            Timing::None => 0,
        }
    }
}

/// How the machine executes an op code: one family per function of the machine's dispatcher.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Family {
    /// 00 NOP.
    NoOperation,
    /// 01 HLT.
    Stop,
    /// 60, 61, 65–68: reset and add into the upper or lower half.
    ResetAdd {
        /// Into the upper half (RAU/RSU).
        upper: bool,
        /// Negate the operand (RSU/RSL/RSM).
        negate: bool,
        /// Take the absolute value first (RAM/RSM).
        absolute: bool,
    },
    /// 10, 11, 15–18: add into the upper or lower half.
    Add {
        /// Into the upper half (AUP/SUP).
        upper: bool,
        /// Subtract (SUP/SLO/SML).
        negate: bool,
        /// Absolute value of the operand (AML/SML).
        absolute: bool,
    },
    /// 19 MPY.
    Multiply,
    /// 14 DIV, 64 DVR (`reset_upper`).
    Divide {
        /// DVR: clear the upper half (remainder) afterwards.
        reset_upper: bool,
    },
    /// 20 STL.
    StoreLower,
    /// 21 STU.
    StoreUpper,
    /// 22 SDA.
    StoreDataAddress,
    /// 23 SIA.
    StoreInstructionAddress,
    /// 24 STD.
    StoreDistributor,
    /// 69 LDD.
    LoadDistributor,
    /// 30 SRT.
    ShiftRight,
    /// 31 SRD.
    ShiftRightRound,
    /// 35 SLT.
    ShiftLeft,
    /// 36 SCT.
    ShiftLeftCount,
    /// 44 NZU.
    BranchUpperNonZero,
    /// 45 NZE.
    BranchNonZero,
    /// 46 BMI.
    BranchMinus,
    /// 47 BOV.
    BranchOverflow,
    /// 40, 42, 48 NZA/NZB/NZC.
    BranchIndexNonZero(IndexReg),
    /// 41, 43, 49 BMA/BMB/BMC.
    BranchIndexMinus(IndexReg),
    /// 90–99: branch on digit 8 in distributor position `position` (op 90 → 10, 9k → k).
    BranchDigit8 {
        /// Digit position 1..=10.
        position: u8,
    },
    /// 80–83, 88, 89 RAx/RSx.
    IndexLoad {
        /// The register.
        reg: IndexReg,
        /// RSx.
        negate: bool,
    },
    /// 50–53, 58, 59 AXx/SXx.
    IndexAdd {
        /// The register.
        reg: IndexReg,
        /// SXx.
        negate: bool,
    },
    /// 02, 32, 33, 37, 38 the floating add family.
    FloatAdd(AddKind),
    /// 39 FMP.
    FloatMultiply,
    /// 34 FDV.
    FloatDivide,
    /// 84 TLU, 63 TLE (`equal`).
    TableLookup {
        /// TLE: look for equal magnitude.
        equal: bool,
    },
    /// 27 SET.
    SetRing,
    /// 09 LDI, 08 LIB (`block`).
    IasLoad {
        /// Stop at the end of an IAS block too.
        block: bool,
    },
    /// 29 STI, 28 SIB (`block`).
    IasStore {
        /// Stop at the end of an IAS block too.
        block: bool,
    },
    /// 70, 72 (synchronizer 1), 73, 75 (2), 76, 78 (3): read a card.
    CardRead {
        /// Synchronizer 1, 2 or 3.
        sync: u8,
    },
    /// 71 (1), 74 (2), 77 (3): punch a card.
    CardPunch {
        /// Synchronizer 1, 2 or 3.
        sync: u8,
    },
    /// 03 RTC, 04 RTN, 05 RTA, 06 WTN, 07 WTA, 55 RWD, 56 WTM, 57 BST: a 727 tape operation
    /// (652; the unit is the DA's units digit, DA 8010–8015).
    Tape(TapeOp),
    /// 25 NTS (branch when the last tape operation raised no indicator), 54 NEF (`end_of_file`:
    /// branch unless it met a tape mark).
    TapeBranch {
        /// NEF: test for end of file only.
        end_of_file: bool,
    },
    /// 85 SDS, 86 RDS, 87 WDS: a 355 RAMAC operation (652 + 653; DA 9000, the disk address in
    /// the distributor).
    Ramac(RamacOp),
    /// 26 BIN, 79 RPY (the inquiry station): not implemented (not in SIMH either).
    NotImplemented,
}

/// The 727 tape operations.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum TapeOp {
    /// 03 RTC: read a record for checking (nothing transferred).
    ReadCheck,
    /// 04 RTN: read a numeric record into IAS, from the timing ring to 9059.
    ReadNumeric,
    /// 05 RTA: read an alphameric record (control word and 9 words per IAS block).
    ReadAlpha,
    /// 06 WTN: write IAS from the timing ring to 9059 as a numeric record.
    WriteNumeric,
    /// 07 WTA: write IAS as an alphameric record.
    WriteAlpha,
    /// 56 WTM: write a tape mark.
    WriteMark,
    /// 55 RWD: rewind.
    Rewind,
    /// 57 BST: backspace one record.
    Backspace,
}

impl TapeOp {
    /// True for the ops that move words between the tape and the IAS (and hold the IAS).
    pub const fn uses_ias(self) -> bool {
        matches!(
            self,
            TapeOp::ReadNumeric | TapeOp::ReadAlpha | TapeOp::WriteNumeric | TapeOp::WriteAlpha
        )
    }
}

/// The 355 RAMAC operations.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum RamacOp {
    /// 85 SDS: seek (move the arm to the disk and track).
    Seek,
    /// 86 RDS: read the track into 9000–9059.
    Read,
    /// 87 WDS: write 9000–9059 to the track.
    Write,
}

/// One row of the op-code table.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct OpInfo {
    /// Op code 00–99.
    pub code: u8,
    /// SIMH (Manual of Operation) mnemonic, e.g. `BRNZU`.
    pub simh: &'static str,
    /// SOAP mnemonic, e.g. `NZU`.
    pub soap: &'static str,
    /// Option needed.
    pub option: OptionNeeded,
    /// Legal data-address classes (checked for every execution, even when the DA is unused).
    pub da: AddrClass,
    /// R: reads its operand from DA into the distributor (waits for the drum).
    pub reads: bool,
    /// W: writes the distributor to DA (waits for the drum).
    pub writes: bool,
    /// Timing formula: the machine charges [`Timing::fixed_part`] plus what the op counted.
    pub timing: Timing,
    /// Execution family.
    pub family: Family,
    /// False for ops this emulator does not execute (BIN, RPY).
    pub implemented: bool,
}

use Family as F;
use OptionNeeded::{Basic, ControlAndStorage, ControlUnit, StorageUnit, TableLookupEqual};
use Timing as Tm;

#[allow(clippy::too_many_arguments)]
const fn e(
    code: u8,
    simh: &'static str,
    soap: &'static str,
    option: OptionNeeded,
    da: AddrClass,
    rw: u8,
    timing: Timing,
    family: Family,
) -> Option<OpInfo> {
    let implemented = !matches!(family, Family::NotImplemented);
    Some(OpInfo {
        code,
        simh,
        soap,
        option,
        da,
        reads: rw & 1 != 0,
        writes: rw & 2 != 0,
        timing,
        family,
        implemented,
    })
}

const fn ra(upper: bool, negate: bool, absolute: bool) -> Family {
    F::ResetAdd {
        upper,
        negate,
        absolute,
    }
}
const fn ad(upper: bool, negate: bool, absolute: bool) -> Family {
    F::Add {
        upper,
        negate,
        absolute,
    }
}
const fn bd(position: u8) -> Family {
    F::BranchDigit8 { position }
}
const fn ixl(reg: IndexReg, negate: bool) -> Family {
    F::IndexLoad { reg, negate }
}
const fn ixa(reg: IndexReg, negate: bool) -> Family {
    F::IndexAdd { reg, negate }
}

const NI: Family = F::NotImplemented;
const R: u8 = 1;
const W: u8 = 2;
const N: u8 = 0;

/// The table, indexed by op code; `None` for the undefined op codes 12, 13 and 62.
#[rustfmt::skip]
pub static OPS: [Option<OpInfo>; 100] = {
    use IndexReg::{A, B, C};
    let mut t: [Option<OpInfo>; 100] = [None; 100];
    t[0] = e(0, "NOOP", "NOP", Basic, ALL, N, Tm::Fixed(0), F::NoOperation);
    t[1] = e(1, "STOP", "HLT", Basic, ALL, N, Tm::Fixed(0), F::Stop);
    t[2] = e(2, "FASN", "UFA", StorageUnit, DRXI, R, Tm::FloatAdd, F::FloatAdd(AddKind::Unnormalized));
    t[3] = e(3, "RCT", "RTC", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::ReadCheck));
    t[4] = e(4, "RT", "RTN", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::ReadNumeric));
    t[5] = e(5, "RAT", "RTA", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::ReadAlpha));
    t[6] = e(6, "WT", "WTN", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::WriteNumeric));
    t[7] = e(7, "WAT", "WTA", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::WriteAlpha));
    t[8] = e(8, "LBB", "LIB", StorageUnit, D, N, Tm::IasTransfer, F::IasLoad { block: true });
    t[9] = e(9, "LB", "LDI", StorageUnit, D, N, Tm::IasTransfer, F::IasLoad { block: false });
    t[10] = e(10, "AU", "AUP", Basic, DRXI, R, Tm::AddUpper, ad(true, false, false));
    t[11] = e(11, "SU", "SUP", Basic, DRXI, R, Tm::AddUpper, ad(true, true, false));
    t[14] = e(14, "DIV", "DIV", Basic, DRXI, R, Tm::Divide, F::Divide { reset_upper: false });
    t[15] = e(15, "AL", "ALO", Basic, DRXI, R, Tm::AddLower, ad(false, false, false));
    t[16] = e(16, "SL", "SLO", Basic, DRXI, R, Tm::AddLower, ad(false, true, false));
    t[17] = e(17, "AABL", "AML", Basic, DRXI, R, Tm::AddLower, ad(false, false, true));
    t[18] = e(18, "SABL", "SML", Basic, DRXI, R, Tm::AddLower, ad(false, true, true));
    t[19] = e(19, "MULT", "MPY", Basic, DRXI, R, Tm::Multiply, F::Multiply);
    t[20] = e(20, "STL", "STL", Basic, DI, W, Tm::PlusEven(5), F::StoreLower);
    t[21] = e(21, "STU", "STU", Basic, DI, W, Tm::PlusOdd(5), F::StoreUpper);
    t[22] = e(22, "STDA", "SDA", Basic, DI, W, Tm::PlusOdd(4), F::StoreDataAddress);
    t[23] = e(23, "STIA", "SIA", Basic, DI, W, Tm::PlusOdd(4), F::StoreInstructionAddress);
    t[24] = e(24, "STD", "STD", Basic, DI, W, Tm::Fixed(4), F::StoreDistributor);
    t[25] = e(25, "BNTS", "NTS", ControlUnit, DRXI, N, Tm::Branch, F::TapeBranch { end_of_file: false });
    t[26] = e(26, "BIN", "BIN", ControlUnit, D, N, Tm::None, NI);
    t[27] = e(27, "SET", "SET", StorageUnit, I, N, Tm::Fixed(3), F::SetRing);
    t[28] = e(28, "STBB", "SIB", StorageUnit, D, N, Tm::IasTransfer, F::IasStore { block: true });
    t[29] = e(29, "STB", "STI", StorageUnit, D, N, Tm::IasTransfer, F::IasStore { block: false });
    t[30] = e(30, "SRT", "SRT", Basic, ALL, N, Tm::Shift(3), F::ShiftRight);
    t[31] = e(31, "SRD", "SRD", Basic, ALL, N, Tm::Shift(4), F::ShiftRightRound);
    t[32] = e(32, "FA", "FAD", StorageUnit, DRXI, R, Tm::FloatAdd, F::FloatAdd(AddKind::Add));
    t[33] = e(33, "FS", "FSB", StorageUnit, DRXI, R, Tm::FloatAdd, F::FloatAdd(AddKind::Subtract));
    t[34] = e(34, "FD", "FDV", StorageUnit, DRXI, R, Tm::FloatDivide, F::FloatDivide);
    t[35] = e(35, "SLT", "SLT", Basic, ALL, N, Tm::Shift(3), F::ShiftLeft);
    t[36] = e(36, "SCT", "SCT", Basic, ALL, N, Tm::ShiftCount, F::ShiftLeftCount);
    t[37] = e(37, "FAAB", "FAM", StorageUnit, DRXI, R, Tm::FloatAdd, F::FloatAdd(AddKind::AddAbsolute));
    t[38] = e(38, "FSAB", "FSM", StorageUnit, DRXI, R, Tm::FloatAdd, F::FloatAdd(AddKind::SubtractAbsolute));
    t[39] = e(39, "FM", "FMP", StorageUnit, DRXI, R, Tm::FloatMultiply, F::FloatMultiply);
    t[40] = e(40, "BNZA", "NZA", StorageUnit, DRXI, N, Tm::Branch, F::BranchIndexNonZero(A));
    t[41] = e(41, "BMNA", "BMA", StorageUnit, DRXI, N, Tm::Branch, F::BranchIndexMinus(A));
    t[42] = e(42, "BNZB", "NZB", StorageUnit, DRXI, N, Tm::Branch, F::BranchIndexNonZero(B));
    t[43] = e(43, "BMNB", "BMB", StorageUnit, DRXI, N, Tm::Branch, F::BranchIndexMinus(B));
    t[44] = e(44, "BRNZU", "NZU", Basic, DRXI, N, Tm::BranchOdd, F::BranchUpperNonZero);
    t[45] = e(45, "BRNZ", "NZE", Basic, DRXI, N, Tm::BranchEven, F::BranchNonZero);
    t[46] = e(46, "BRMIN", "BMI", Basic, DRXI, N, Tm::Branch, F::BranchMinus);
    t[47] = e(47, "BROV", "BOV", Basic, DRXI, N, Tm::Branch, F::BranchOverflow);
    t[48] = e(48, "BNZC", "NZC", StorageUnit, DRXI, N, Tm::Branch, F::BranchIndexNonZero(C));
    t[49] = e(49, "BMNC", "BMC", StorageUnit, DRXI, N, Tm::Branch, F::BranchIndexMinus(C));
    t[50] = e(50, "AA", "AXA", StorageUnit, DRI, N, Tm::Fixed(3), ixa(A, false));
    t[51] = e(51, "SA", "SXA", StorageUnit, DRI, N, Tm::Fixed(3), ixa(A, true));
    t[52] = e(52, "AB", "AXB", StorageUnit, DRI, N, Tm::Fixed(3), ixa(B, false));
    t[53] = e(53, "SB", "SXB", StorageUnit, DRI, N, Tm::Fixed(3), ixa(B, true));
    t[54] = e(54, "BRNEF", "NEF", ControlUnit, DRXI, N, Tm::Branch, F::TapeBranch { end_of_file: true });
    t[55] = e(55, "RWD", "RWD", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::Rewind));
    t[56] = e(56, "WTM", "WTM", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::WriteMark));
    t[57] = e(57, "BSP", "BST", ControlUnit, T, N, Tm::Fixed(5), F::Tape(TapeOp::Backspace));
    t[58] = e(58, "AC", "AXC", StorageUnit, DRI, N, Tm::Fixed(3), ixa(C, false));
    t[59] = e(59, "SC", "SXC", StorageUnit, DRI, N, Tm::Fixed(3), ixa(C, true));
    t[60] = e(60, "RAU", "RAU", Basic, DRXI, R, Tm::PlusEven(5), ra(true, false, false));
    t[61] = e(61, "RSU", "RSU", Basic, DRXI, R, Tm::PlusEven(5), ra(true, true, false));
    t[63] = e(63, "TLE", "TLE", TableLookupEqual, DI, N, Tm::TableLookup, F::TableLookup { equal: true });
    t[64] = e(64, "DIVRU", "DVR", Basic, DRXI, R, Tm::Divide, F::Divide { reset_upper: true });
    t[65] = e(65, "RAL", "RAL", Basic, DRXI, R, Tm::PlusOdd(5), ra(false, false, false));
    t[66] = e(66, "RSL", "RSL", Basic, DRXI, R, Tm::PlusOdd(5), ra(false, true, false));
    t[67] = e(67, "RAABL", "RAM", Basic, DRXI, R, Tm::PlusOdd(5), ra(false, false, true));
    t[68] = e(68, "RSABL", "RSM", Basic, DRXI, R, Tm::PlusOdd(5), ra(false, true, true));
    t[69] = e(69, "LD", "LDD", Basic, DRXI, R, Tm::Fixed(4), F::LoadDistributor);
    t[70] = e(70, "RD", "RD1", Basic, DI, N, Tm::CardRead, F::CardRead { sync: 1 });
    t[71] = e(71, "PCH", "WR1", Basic, DI, N, Tm::CardPunch, F::CardPunch { sync: 1 });
    t[72] = e(72, "RC1", "RC1", StorageUnit, DI, N, Tm::CardRead, F::CardRead { sync: 1 });
    t[73] = e(73, "RD2", "RD2", StorageUnit, DI, N, Tm::CardRead, F::CardRead { sync: 2 });
    t[74] = e(74, "WR2", "WR2", StorageUnit, DI, N, Tm::CardPunch, F::CardPunch { sync: 2 });
    t[75] = e(75, "RC2", "RC2", StorageUnit, DI, N, Tm::CardRead, F::CardRead { sync: 2 });
    t[76] = e(76, "RDPRT", "RD3", StorageUnit, DI, N, Tm::CardRead, F::CardRead { sync: 3 });
    t[77] = e(77, "PRT", "WR3", StorageUnit, DI, N, Tm::CardPunch, F::CardPunch { sync: 3 });
    t[78] = e(78, "RCPRT", "RC3", StorageUnit, DI, N, Tm::CardRead, F::CardRead { sync: 3 });
    t[79] = e(79, "RPY", "RPY", ControlUnit, D, N, Tm::None, NI);
    t[80] = e(80, "RAA", "RAA", StorageUnit, DRI, N, Tm::Fixed(3), ixl(A, false));
    t[81] = e(81, "RSA", "RSA", StorageUnit, DRI, N, Tm::Fixed(3), ixl(A, true));
    t[82] = e(82, "RAB", "RAB", StorageUnit, DRI, N, Tm::Fixed(3), ixl(B, false));
    t[83] = e(83, "RSB", "RSB", StorageUnit, DRI, N, Tm::Fixed(3), ixl(B, true));
    t[84] = e(84, "TLU", "TLU", Basic, DI, N, Tm::TableLookup, F::TableLookup { equal: false });
    t[85] = e(85, "SDS", "SDS", ControlAndStorage, I9, N, Tm::Fixed(5), F::Ramac(RamacOp::Seek));
    t[86] = e(86, "RDS", "RDS", ControlAndStorage, I9, N, Tm::Fixed(5), F::Ramac(RamacOp::Read));
    t[87] = e(87, "WDS", "WDS", ControlAndStorage, I9, N, Tm::Fixed(5), F::Ramac(RamacOp::Write));
    t[88] = e(88, "RAC", "RAC", StorageUnit, DRI, N, Tm::Fixed(3), ixl(C, false));
    t[89] = e(89, "RSC", "RSC", StorageUnit, DRI, N, Tm::Fixed(3), ixl(C, true));
    t[90] = e(90, "BRD10", "BDO", Basic, DRXI, N, Tm::Branch, bd(10));
    t[91] = e(91, "BRD1", "BD1", Basic, DRXI, N, Tm::Branch, bd(1));
    t[92] = e(92, "BRD2", "BD2", Basic, DRXI, N, Tm::Branch, bd(2));
    t[93] = e(93, "BRD3", "BD3", Basic, DRXI, N, Tm::Branch, bd(3));
    t[94] = e(94, "BRD4", "BD4", Basic, DRXI, N, Tm::Branch, bd(4));
    t[95] = e(95, "BRD5", "BD5", Basic, DRXI, N, Tm::Branch, bd(5));
    t[96] = e(96, "BRD6", "BD6", Basic, DRXI, N, Tm::Branch, bd(6));
    t[97] = e(97, "BRD7", "BD7", Basic, DRXI, N, Tm::Branch, bd(7));
    t[98] = e(98, "BRD8", "BD8", Basic, DRXI, N, Tm::Branch, bd(8));
    t[99] = e(99, "BRD9", "BD9", Basic, DRXI, N, Tm::Branch, bd(9));
    t
};

/// The table row of op code `code` (`None` for undefined codes and codes above 99).
#[inline]
pub fn op(code: u8) -> Option<&'static OpInfo> {
    OPS.get(code as usize).and_then(|o| o.as_ref())
}

/// Find an op by its SOAP or SIMH mnemonic (case-insensitive).
pub fn op_by_mnemonic(name: &str) -> Option<&'static OpInfo> {
    OPS.iter()
        .flatten()
        .find(|o| o.soap.eq_ignore_ascii_case(name))
        .or_else(|| {
            OPS.iter()
                .flatten()
                .find(|o| o.simh.eq_ignore_ascii_case(name))
        })
}

/// SOAP II's other mnemonics for an op code, besides the [`OpInfo::soap`] column: its table
/// lists `RCD` next to `RD1` (70) and `PCH` next to `WR1` (71) (SOAP.md §6).
pub const SOAP_ALIASES: &[(&str, u8)] = &[("RCD", 70), ("PCH", 71)];

/// Find an op by a mnemonic of SOAP II's symbolic-operation table (SOAP.md §6, case-insensitive):
/// the SOAP column and [`SOAP_ALIASES`], not the SIMH names. SOAP II predates the table-lookup-on-
/// equal feature, so `TLE` (63) is not one of them.
pub fn op_by_soap_mnemonic(name: &str) -> Option<&'static OpInfo> {
    let code = OPS
        .iter()
        .flatten()
        .find(|o| o.option != OptionNeeded::TableLookupEqual && o.soap.eq_ignore_ascii_case(name))
        .map(|o| o.code)
        .or_else(|| {
            SOAP_ALIASES
                .iter()
                .find(|(m, _)| m.eq_ignore_ascii_case(name))
                .map(|&(_, c)| c)
        })?;
    op(code)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ninety_seven_ops_with_the_documented_option_counts() {
        let all: Vec<&OpInfo> = OPS.iter().flatten().collect();
        assert_eq!(all.len(), 97);
        let count = |o: OptionNeeded| all.iter().filter(|i| i.option == o).count();
        assert_eq!(count(Basic), 44);
        assert_eq!(count(StorageUnit), 37);
        assert_eq!(count(ControlUnit) + count(ControlAndStorage), 15);
        assert_eq!(count(TableLookupEqual), 1);
        for (i, o) in OPS.iter().enumerate() {
            if let Some(o) = o {
                assert_eq!(o.code as usize, i);
            }
        }
        assert!(op(12).is_none() && op(13).is_none() && op(62).is_none());
    }

    #[test]
    fn mnemonics_are_unique_and_found() {
        for o in OPS.iter().flatten() {
            assert_eq!(op_by_mnemonic(o.soap).unwrap().code, o.code, "{}", o.soap);
        }
        assert_eq!(op_by_mnemonic("brnzu").unwrap().code, 44);
        assert_eq!(op_by_mnemonic("rau").unwrap().code, 60);
    }

    #[test]
    fn soap_ii_mnemonics() {
        // SOAP II's table (SOAP.md §6): 96 machine ops, 98 mnemonics with RCD and PCH.
        let n = OPS
            .iter()
            .flatten()
            .filter(|o| op_by_soap_mnemonic(o.soap).is_some())
            .count();
        assert_eq!(n + SOAP_ALIASES.len(), 98);
        assert_eq!(op_by_soap_mnemonic("rcd").unwrap().code, 70);
        assert_eq!(op_by_soap_mnemonic("PCH").unwrap().code, 71);
        assert_eq!(op_by_soap_mnemonic("WR1").unwrap().code, 71);
        assert_eq!(op_by_soap_mnemonic("BDO").unwrap().code, 90);
        assert!(op_by_soap_mnemonic("TLE").is_none());
        assert!(op_by_soap_mnemonic("RD").is_none());
        assert!(op_by_soap_mnemonic("AU").is_none());
        assert!(op_by_soap_mnemonic("BRNZU").is_none());
    }

    #[test]
    fn address_classes() {
        let rau = op(60).unwrap();
        assert!(rau.da.contains(AddrClass::DRUM));
        assert!(!rau.da.contains(AddrClass::TAPE));
        assert!(op(20).unwrap().writes && !op(20).unwrap().da.contains(AddrClass::REGISTER));
        assert!(op(30).unwrap().da.contains(AddrClass::TAPE));
        assert!(!op(80).unwrap().da.contains(AddrClass::INDEX));
    }
}
