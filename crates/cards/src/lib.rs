//! # cards — punched cards for the IBM 650 emulator
//!
//! Cards as 80 columns of 12-row punches ([`Card`]), SIMH deck files ([`Deck`]), the IBM 026
//! keypunch code ([`code026`]) and the 650 two-digit character code ([`code650`]), what the 533
//! read-punch delivers and punches under each control-panel wiring ([`wiring`]), the 407 print
//! lines, SOAP-style 1-word load cards and the SIMH `CARDDECK` deck operations ([`ops`]).
//!
//! Specification: MACHINE.md §5 and SOAP.md §§2, 3, 12. No machine and no file I/O here: the
//! caller reads and writes files, this crate takes bytes and returns values.
//!
//! What is checked against SIMH's own outputs in the kit (tests/kit_decks.rs): every punched
//! deck round-trips byte for byte; the CARDDECK join of the SOAP build; the 8WORD punch cards
//! and print lines of the example run; the SOAP punch cards and 407 listing lines of every
//! SOAP II run in the kit (example 1, SOAP assembling itself, all soap-cases: generating,
//! non-generating, comment, type 2, BYPASS, BLANK L/OP/D/I, availability cards); the SOAP read
//! of every source card against the fields SOAP II echoed. The SUPERSOAP, IS, IT, FORTRANSIT,
//! RA and FDS wirings follow MACHINE.md §5.4 but have no reference output in the kit; their
//! print lines in particular are this crate's guesses (see each module).

pub mod card;
pub mod code026;
pub mod code650;
pub mod deck;
pub mod describe;
pub mod ops;
pub mod picture;
pub mod wiring;

pub use card::{Card, ColumnIssue};
pub use code650::{char_to_code, code_to_char};
pub use deck::{Deck, DeckError, DeckWarning};
pub use describe::{describe_card, describe_card_with, float_text, words_carried};
pub use ops::{join, load_card_for_word, print_card, split_5cd, split_count, split_pat};
pub use wiring::{
    punch_card, punch_card_only, read_card, ParseWiringError, PunchOut, ReadOut, Wiring,
};

/// The value of digit `pos` (1..=10) of a word; an invalid bi-quinary code counts as 0 (cards
/// and print lines only show digits).
pub(crate) fn digit(w: &biquinary::Word, pos: u8) -> u8 {
    w.digit(pos).value().unwrap_or(0)
}

/// Digits `hi..=lo` of a word as a number (invalid digits count as 0).
pub(crate) fn field(w: &biquinary::Word, hi: u8, lo: u8) -> u64 {
    (lo..=hi)
        .rev()
        .fold(0u64, |a, p| a * 10 + digit(w, p) as u64)
}

/// A word from a sign and a magnitude below 10^10 (larger values are reduced mod 10^10).
pub(crate) fn word(negative: bool, m: u64) -> biquinary::Word {
    biquinary::Word::from_magnitude(negative, m % biquinary::WORD_MODULUS)
        .unwrap_or(biquinary::Word::ZERO)
}
