//! Source cards as SOAP II receives them, through the workspace's `cards` crate.
//!
//! The text deck is split into cards by [`cards::Deck::parse_for_reader`] (SOAP.md §2.1: one card
//! per line, TAB, CR, NUL, `~` end-of-file and `~raw` lines, an empty file = one blank card),
//! each column goes through the IBM 026 table, and the card is read exactly as the emulator's
//! 533 reads it: [`cards::read_card`] with the SOAP wiring (ten words of 650 two-digit codes and
//! numeric parts, §2.3), or with the 8WORD rule when the card has a 12-punch over a digit
//! (a load card, §2.2).
//!
//! The assembler works on "SOAP characters": one byte per two-digit code, the upper-case 650
//! character of the code, except that the second code for minus (49) is kept apart from 30
//! (`-`) as the byte `'`, since SOAP II compares the codes; it prints and punches as `-`. The
//! 533 (as the reference simulator reads cards) never delivers 49: the 4-8 punch of `'` and `@`
//! reads as `-`, 30, so a symbol `a'b` is `a-b`.

use cards::code650::{char_to_code, code_to_char};
use cards::{Card, Deck, ReadOut, Wiring};

/// The SOAP character standing for code 49 (the second minus).
pub const MINUS_49: u8 = b'\'';

/// One card of the source deck, with its line number in the source text (1-based) and what the
/// 533 reads from it under the SOAP wiring.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CardImage {
    /// The punched card.
    pub card: Card,
    /// Line number in the source text (1-based).
    pub line: usize,
    /// The read: ten words under the SOAP wiring, or the 8WORD words of a load card.
    pub read: ReadOut,
}

impl CardImage {
    /// Reads one card.
    pub fn new(card: Card, line: usize) -> CardImage {
        CardImage {
            read: cards::read_card(Wiring::Soap, &card),
            card,
            line,
        }
    }

    /// Word `n` (1–10) of the read, as (magnitude, negative).
    pub fn word(&self, n: usize) -> (u64, bool) {
        let w = &self.read.words[n - 1];
        (w.magnitude().unwrap_or(0), w.is_negative())
    }

    /// The SOAP character of column `col` (1-based) read alphabetically, as the 533's SOAP
    /// wiring reads it.
    pub fn col(&self, col: usize) -> u8 {
        soap_char(cards::wiring::alpha(&self.card, col, col) as u8)
    }

    /// The character SIMH shows for column `col` (1-based), `~` if none.
    pub fn shown(&self, col: usize) -> char {
        self.card.char_at(col)
    }
}

/// Splits a text deck into cards as SIMH's reader does (SOAP.md §2.1). A malformed `~raw` line
/// is reported as (line, column, message).
pub fn split_cards(text: &str) -> Result<Vec<CardImage>, cards::DeckError> {
    let deck = Deck::parse_for_reader(text.as_bytes())?;
    Ok(deck
        .cards
        .into_iter()
        .enumerate()
        .map(|(i, c)| CardImage::new(c, i + 1))
        .collect())
}

/// The SOAP character of a two-digit code (blank for codes outside the 650 set).
pub fn soap_char(code: u8) -> u8 {
    if code == 49 {
        return MINUS_49;
    }
    code_to_char(code).map_or(b' ', |c| c as u8)
}

/// The character SOAP II prints and punches for a SOAP character (`-` for code 49).
pub fn shown_char(c: u8) -> u8 {
    if c == MINUS_49 {
        b'-'
    } else {
        c
    }
}

/// The 650 two-digit code of a SOAP character; 0 for blank or unknown.
pub fn code_of(c: u8) -> u64 {
    if c == MINUS_49 {
        return 49;
    }
    u64::from(char_to_code(c as char).unwrap_or(0))
}

/// Packs up to five SOAP characters into a 10-digit alphabetic word (first character in digits
/// 10–9).
pub fn alpha_word(chars: &[u8]) -> u64 {
    (0..5).fold(0u64, |w, i| {
        w * 100 + code_of(chars.get(i).copied().unwrap_or(b' '))
    })
}

/// Unpacks a 10-digit alphabetic word into five SOAP characters.
pub fn word_chars(w: u64) -> [u8; 5] {
    std::array::from_fn(|i| soap_char(((w / 10u64.pow(8 - 2 * i as u32)) % 100) as u8))
}

/// The five SOAP characters of read word `n` (1–10) of a card.
pub fn word_field(image: &CardImage, n: usize) -> [u8; 5] {
    word_chars(image.word(n).0)
}

/// A 10-digit word as punched with a zone over its units digit: 12-punch (`?`, `A`–`I`) when
/// positive, 11-punch (`!`, `J`–`R`) when negative (the 8WORD punch of `cards`).
pub fn zoned_word(w: u64, negative: bool) -> String {
    use cards::wiring::eightword::{word_text, Zone};
    let word = biquinary::Word::from_magnitude(negative, w % 10_000_000_000)
        .unwrap_or(biquinary::Word::ZERO);
    word_text(&word, if negative { Zone::X } else { Zone::Y })
}

/// The inverse of [`zoned_word`] for one 10-character field: (word, negative, zoned).
/// Returns `None` if a character is neither a digit nor a zoned digit.
pub fn unzone_word(field: &[u8]) -> Option<(u64, bool, bool)> {
    if field.len() != 10 {
        return None;
    }
    let mut w = 0u64;
    let mut neg = false;
    let mut zoned = false;
    for (i, &b) in field.iter().enumerate() {
        let (d, z, n) = match b {
            b'0'..=b'9' => (u64::from(b - b'0'), false, false),
            b'?' | b'&' => (0, true, false),
            b'A'..=b'I' => (u64::from(b - b'A' + 1), true, false),
            b'!' => (0, false, true),
            b'J'..=b'R' => (u64::from(b - b'J' + 1), false, true),
            _ => return None,
        };
        w = w * 10 + d;
        if i == 9 {
            neg = n;
            zoned = z;
        } else if z || n {
            zoned = zoned || z;
        }
    }
    Some((w, neg, zoned))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(line: &str) -> CardImage {
        CardImage::new(Card::from_text(line), 1)
    }

    #[test]
    fn eof_card_and_empty_file() {
        assert_eq!(split_cards("").unwrap().len(), 1);
        assert_eq!(split_cards("x\n~\ny\n").unwrap().len(), 1);
        assert_eq!(split_cards("x\ny").unwrap().len(), 2);
        assert_eq!(split_cards("x\n\n").unwrap().len(), 2);
    }

    #[test]
    fn characters_through_026_and_650() {
        let c = image("a%'@#&?");
        assert_eq!(c.col(1), b'A');
        assert_eq!(c.col(2), b'(');
        assert_eq!(c.col(3), b'-', "the 4-8 punch reads as code 30");
        assert_eq!(c.col(4), b'-');
        assert_eq!(c.col(5), b' ');
        assert_eq!(c.col(6), b' ');
        assert_eq!(shown_char(c.col(3)), b'-');
        assert_eq!(code_of(MINUS_49), 49);
        assert_eq!(code_of(b'-'), 30);
    }

    #[test]
    fn alpha_words() {
        assert_eq!(alpha_word(b"SETX "), 8265838700);
        assert_eq!(alpha_word(b"HELLO"), 6865737376);
        assert_eq!(&word_chars(8265838700), b"SETX ");
        assert_eq!(&word_chars(6149620000), b"A'B  ");
    }

    #[test]
    fn load_card_test() {
        assert!(!image("abc").read.load_card);
        assert!(image("abcCe").read.load_card);
        assert!(image("+").read.load_card);
        assert!(!image(" +").read.load_card);
        assert!(image("     ?").read.load_card);
    }

    #[test]
    fn zoned_words() {
        assert_eq!(zoned_word(6000070011, false), "600007001A");
        assert_eq!(zoned_word(6, true), "000000000O");
        assert_eq!(zoned_word(0, true), "000000000!");
        assert_eq!(zoned_word(0, false), "000000000?");
        assert_eq!(unzone_word(b"000000000O"), Some((6, true, false)));
        assert_eq!(unzone_word(b"6I1954195C"), Some((6919541953, false, true)));
    }

    #[test]
    fn eight_word_decoding() {
        let c = image("000000045?001111111A");
        assert!(c.read.load_card);
        assert_eq!(c.word(1), (450, false));
        assert_eq!(c.word(2), (11111111, false));
    }
}
