//! The FDS wiring (IBM interpretive floating decimal system, MACHINE.md §5.4): one-word and
//! five-word program cards decoded by the panel, other cards by the 8WORD rule. FDS punches as
//! 8WORD.
//!
//! Columns are read as the RA panel reads them ([`zoned`]: upper-cased, `+`/`?`/`&` a
//! 12-punched 0, `-`/`!` an 11-punched 0). A card whose column 2 is a 12-punched 0 (the kit's
//! program cards start ` +`), or whose first 12-punched digit column (8WORD rule) is column 2,
//! is a one-word card; one whose first 12-punched digit column is 6 is a five-word card. Neither
//! is a load card: the read instruction continues at its IA, which executes the `STD` words
//! just read (SIMH's `decode_fds_wiring` reports a load card only for an ordinary 12-punched
//! card read by the 8WORD rule, and the kit's FDS run depends on it). A `g` or `G` in column 3
//! makes a one-word card a transfer card (w1 = the address).

use super::ra::{digits, five_field, zoned};
use super::ReadOut;
use crate::card::Card;
use crate::word;
use biquinary::Word;

/// Column ranges of the five (address, word) pairs of a five-word card.
const PAIRS: [(usize, usize); 5] = [(3, 7), (19, 23), (35, 39), (51, 55), (67, 71)];

/// FDS read.
pub fn read(card: &Card) -> ReadOut {
    let c2 = zoned(card, 2);
    let first = super::eightword::first_high_punch(card);
    if (c2.y && c2.digit == 0) || first == Some(2) {
        return ReadOut::plain(one_word(card));
    }
    if first == Some(6) {
        return ReadOut::plain(five_field(card, &PAIRS, false, |_, _| false));
    }
    super::eightword::read(card)
}

/// A one-word card: w1 = `24 aaaa 1903` (or `00 0000 aaaa` when col 3 is `G`), w2 = op DA IA
/// (cols 10–11, 13–16, 18–21; negative if col 22 is `-` or `!`), then `24 0000 1904/1905/1906/1901`
/// with zero words.
fn one_word(card: &Card) -> [Word; 10] {
    let aaaa = digits(card, 4, 7);
    let mut w = [Word::ZERO; 10];
    w[0] = if card.char_at(3).eq_ignore_ascii_case(&'G') {
        word(false, aaaa)
    } else {
        word(false, 24_0000_0000 + aaaa * 10_000 + 1903)
    };
    let m =
        digits(card, 10, 11) * 100_000_000 + digits(card, 13, 16) * 10_000 + digits(card, 18, 21);
    w[1] = word(zoned(card, 22).x && zoned(card, 22).digit == 0, m);
    for (k, next) in [1904u64, 1905, 1906, 1901].into_iter().enumerate() {
        w[2 + 2 * k] = word(false, 24_0000_0000 + next);
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn one_word_cards() {
        let r = read(&Card::from_text(" ? 0100  65 1234 5678-"));
        assert!(!r.load_card, "continues at the read's IA");
        assert_eq!(r.words[0], w("2401001903"));
        assert_eq!(r.words[1], w("-6512345678"));
        assert_eq!(r.words[2], w("2400001904"));
        assert_eq!(r.words[8], w("2400001901"));
        let r = read(&Card::from_text(" AG0100"));
        assert_eq!(r.words[0], w("100"));
        let r = read(&Card::from_text(" +g1000                  transfer card"));
        assert_eq!(r.words[0], w("1000"), "lowercase g is a transfer too");
        assert_eq!(r.words[1], Word::ZERO);
    }

    #[test]
    fn five_word_cards_and_fallback() {
        let mut text = "  010?0000000012".to_string();
        text.push_str("  ");
        text.push_str("0200000000000J");
        let r = read(&Card::from_text(&text));
        assert!(!r.load_card);
        assert_eq!(r.words[0], w("2401001903"));
        assert_eq!(r.words[1], w("12"));
        assert_eq!(r.words[2], w("2402001904"));
        assert_eq!(r.words[3], w("1"));
        let r = read(&Card::from_text("000000001A"));
        assert!(r.load_card);
        assert_eq!(r.words[0], w("11"));
    }
}
