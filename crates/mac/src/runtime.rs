//! The runtime-library interface: what compiled MAC code expects of `programs/lib/`.
//!
//! The library is a separate SOAP assembly loaded before the program. It owns drum
//! 1000–1999 ([`LIB_FIRST`]..=[`LIB_LAST`]), including the card bands (read 1951–1960, punch
//! 1977–1986). Compiled programs own 0000–0999 and reserve the library area with
//! `BLR 1000 1999`, so the two decks never overlap. The program's first instruction is at
//! [`PROGRAM_ENTRY`].
//!
//! ## Calling convention
//! Each routine has a fixed entry word in the transfer vector at `1000 + k` ([`Routine::entry`]).
//! The compiled call is
//!
//! ```text
//!        ldd  ret    entry      DIST := the instruction at RET; go to the entry
//!  ret   ...                    the caller's next instruction
//! ```
//!
//! so on entry the distributor holds a copy of the caller's next instruction. The routine's
//! first act is to store it (`STD exit`) and it returns by going to `exit`, which executes that
//! copy (the copy then continues at its own I address, exactly as the original would have).
//! The vector word itself may be the routine's first instruction or a NOP/branch to it, as
//! long as DIST is unchanged on arrival.
//!
//! * A floating argument is in the upper accumulator (8003); the result of a function is
//!   returned in the upper accumulator with the **lower accumulator zero** (the 653's FMP/FDV
//!   do not clear the lower half first, so a non-zero lower half would perturb the caller's
//!   next multiply or divide).
//! * A second floating argument (ARCTAN(Y, X)'s X, the exponent of POW) is stored by the caller
//!   in the word [`ARG2`] just before the call.
//! * FLOAT takes a signed integer word in the lower accumulator; FIX returns one there
//!   (upper zero).
//! * Routines may change the accumulator, the distributor and index registers A and B; they
//!   preserve index register C and every word outside 1000–1999. The overflow indicator is not
//!   tested by compiled code.
//! * A domain error stops the machine with a programmed stop (HLT) whose D address is the
//!   routine's error code ([`Routine::error_stop`]); compiled code's own STOP uses D = 0000.
//!
//! ## Cards
//! * Data cards (READ): 8 words per card in columns 1–10, 11–20, …, 71–80, each the 653
//!   floating word `mmmmmmmmcc` (value ±0.mmmmmmmm × 10^(cc−50)), minus = 11-punch over the
//!   units column (`J`–`R`, `!`), as read by the 8WORD rule. Blank fields read as 0.0. Each
//!   READ statement starts a new card; a list longer than 8 continues on the next cards;
//!   unused words of the last card are skipped. RDVAL normalises an unnormalised non-zero
//!   word (e.g. `0000012351` = 12.3) and returns +0 for a zero mantissa.
//! * Punched cards (PUNCH): 8 words per card in the same format (8WORD punch, minus =
//!   11-punch on the units digit), values in list order, unused words of the last card +0.
//!   Every PUNCH statement starts a new card. Integer items are converted with FLOAT first.
//! * PRINT cards: as PUNCH but word 1 of every card is the plain integer word holding the
//!   source card number of the PRINT statement, so 7 values per card (words 2–8).

/// First word of the library area.
pub const LIB_FIRST: u16 = 1000;
/// Last word of the library area.
pub const LIB_LAST: u16 = 1999;
/// Where the compiled program's first instruction is; start the machine here.
pub const PROGRAM_ENTRY: u16 = 0;
/// The second-argument word.
pub const ARG2: u16 = 1420;
/// The SOAP symbol the compiled code uses for [`ARG2`] (defined by EQU).
pub const ARG2_SYMBOL: &str = "0arg2";
/// The D address of the HLT a STOP statement executes.
pub const STOP_CODE: u16 = 0;

/// The routines of the library, in transfer-vector order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Routine {
    /// Integer word (lower) → float (upper).
    Float,
    /// Float (upper) → integer word (lower), truncated toward zero; error if |x| ≥ 10^10.
    Fix,
    /// Square root, x ≥ 0.
    Sqrt,
    /// Sine (radians), |x| ≤ 10^6.
    Sin,
    /// Cosine (radians), |x| ≤ 10^6.
    Cos,
    /// Tangent (radians), |x| ≤ 10^6; error where cos x is 0 in 8 digits.
    Tan,
    /// Arctangent, result in (−π/2, π/2).
    Arctan,
    /// Two-argument arctangent ARCTAN(Y, X): Y upper, X in ARG2; result in (−π, π]; error if
    /// both are zero.
    Atan2,
    /// e^x, error if the result overflows (x > 113.9).
    Exp,
    /// Natural logarithm, x > 0.
    Log,
    /// x ** y for non-integer or variable y: x upper, y in ARG2; = EXP(y·LOG x), x > 0 (x = 0
    /// with y > 0 gives 0).
    Pow,
    /// Start a READ statement: the next RDVAL reads a new card.
    RdNew,
    /// Next data word → upper (float, normalised).
    RdVal,
    /// Buffer the upper accumulator as the next word of the punch card; punches a full card.
    PcVal,
    /// End of a PUNCH/PRINT list: punch the partly filled card (if any words are buffered).
    PcEnd,
    /// Start a PRINT statement: lower accumulator = the tag (card number) for word 1.
    PrNew,
}

impl Routine {
    /// Every routine, in vector order.
    pub const ALL: [Routine; 16] = [
        Routine::Float,
        Routine::Fix,
        Routine::Sqrt,
        Routine::Sin,
        Routine::Cos,
        Routine::Tan,
        Routine::Arctan,
        Routine::Atan2,
        Routine::Exp,
        Routine::Log,
        Routine::Pow,
        Routine::RdNew,
        Routine::RdVal,
        Routine::PcVal,
        Routine::PcEnd,
        Routine::PrNew,
    ];

    /// Index in the transfer vector.
    pub fn index(self) -> u16 {
        Routine::ALL.iter().position(|&r| r == self).unwrap_or(0) as u16
    }

    /// The entry word (drum address) the compiled code branches to.
    pub fn entry(self) -> u16 {
        LIB_FIRST + self.index()
    }

    /// The SOAP symbol the compiled program defines (by EQU) for the entry.
    pub fn symbol(self) -> &'static str {
        match self {
            Routine::Float => "0flot",
            Routine::Fix => "0fix",
            Routine::Sqrt => "0sqrt",
            Routine::Sin => "0sin",
            Routine::Cos => "0cos",
            Routine::Tan => "0tan",
            Routine::Arctan => "0atan",
            Routine::Atan2 => "0atn2",
            Routine::Exp => "0exp",
            Routine::Log => "0log",
            Routine::Pow => "0pow",
            Routine::RdNew => "0rdnw",
            Routine::RdVal => "0rdvl",
            Routine::PcVal => "0pcvl",
            Routine::PcEnd => "0pcnd",
            Routine::PrNew => "0prnw",
        }
    }

    /// The programmed-stop code (HLT D address) for a domain error, if the routine has one.
    pub fn error_stop(self) -> Option<u16> {
        match self {
            Routine::Fix => Some(101),
            Routine::Sqrt => Some(102),
            Routine::Sin | Routine::Cos => Some(103),
            Routine::Tan => Some(104),
            Routine::Atan2 => Some(105),
            Routine::Exp => Some(106),
            Routine::Log => Some(107),
            Routine::Pow => Some(108),
            _ => None,
        }
    }

    /// The MAC built-in function for this routine, if any, and its number of arguments.
    pub fn builtin(name: &str, args: usize) -> Option<Routine> {
        Some(match (name, args) {
            ("SQRT", 1) => Routine::Sqrt,
            ("SIN", 1) => Routine::Sin,
            ("COS", 1) => Routine::Cos,
            ("TAN", 1) => Routine::Tan,
            ("ARCTAN", 1) => Routine::Arctan,
            ("ARCTAN", 2) => Routine::Atan2,
            ("EXP", 1) => Routine::Exp,
            ("LOG", 1) => Routine::Log,
            _ => return None,
        })
    }
}

/// The names of the built-in functions with their argument counts, for messages.
pub const BUILTINS: [(&str, &str); 12] = [
    ("SIN", "1"),
    ("COS", "1"),
    ("TAN", "1"),
    ("ARCTAN", "1 or 2"),
    ("SQRT", "1"),
    ("EXP", "1"),
    ("LOG", "1"),
    ("ABS", "1"),
    ("FIX", "1"),
    ("FLOAT", "1"),
    ("MIN", "2"),
    ("MAX", "2"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vector_is_dense_and_symbols_unique_in_five_chars() {
        let mut seen = std::collections::HashSet::new();
        for (k, r) in Routine::ALL.iter().enumerate() {
            assert_eq!(r.entry(), LIB_FIRST + k as u16);
            assert!(r.symbol().len() <= 5);
            assert!(seen.insert(r.symbol()));
        }
        assert!(Routine::PrNew.entry() < ARG2);
    }
}
