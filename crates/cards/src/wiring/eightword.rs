//! The 8WORD wiring (MACHINE.md §5.2): columns 1–10, 11–20, …, 71–80 are words 1–8, one digit
//! per column. Also the rule for every load card under the other wirings.

use super::columns::numeric_column;
use super::{PunchOut, ReadOut};
use crate::card::Card;
use biquinary::Word;

/// True when a column holds a 12-punched digit (`A`–`I`, `?`, `&`, or `+` in column 1).
pub fn is_load_card(card: &Card) -> bool {
    first_high_punch(card).is_some()
}

/// The first column (1-based) holding a 12-punched digit under the 8WORD rule (`A`–`I`, `?`,
/// `&`, or `+` in column 1): the column the RA and FDS panels use to tell their card formats
/// apart.
pub fn first_high_punch(card: &Card) -> Option<usize> {
    if card.char_at(1) == '+' {
        return Some(1);
    }
    (1..=80).find(|&col| numeric_column(card, col).y)
}

/// The 8WORD read: words 1–8 from the card, 9 and 10 zero; a 12-punch makes a load card.
pub fn read(card: &Card) -> ReadOut {
    let mut words = [Word::ZERO; 10];
    for (k, w) in words.iter_mut().take(8).enumerate() {
        *w = read_word(card, 10 * k + 1);
    }
    if card.char_at(10) == '-' {
        words[0] = words[0].with_sign(true);
    }
    ReadOut {
        words,
        load_card: is_load_card(card),
    }
}

/// One 10-column word starting at column `first`: the sign is an 11-punch over the units
/// (last) column.
pub fn read_word(card: &Card, first: usize) -> Word {
    let mut m = 0u64;
    for col in first..first + 10 {
        m = m * 10 + numeric_column(card, col).digit as u64;
    }
    crate::word(numeric_column(card, first + 9).x, m)
}

/// The zone punched over the units digit of a word.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Zone {
    /// No zone.
    None,
    /// 12-punch (`?`, `A`–`I`).
    Y,
    /// 11-punch (`!`, `J`–`R`).
    X,
}

/// The character of digit `d` with a zone.
pub fn zoned_digit(d: u8, zone: Zone) -> char {
    let d = d % 10;
    match (zone, d) {
        (Zone::None, _) => (b'0' + d) as char,
        (Zone::Y, 0) => '?',
        (Zone::Y, _) => (b'A' + d - 1) as char,
        (Zone::X, 0) => '!',
        (Zone::X, _) => (b'J' + d - 1) as char,
    }
}

/// The 10 characters of a word, the units digit zoned.
pub fn word_text(w: &Word, units: Zone) -> String {
    let mut s: String = (2..=10u8)
        .rev()
        .map(|p| (b'0' + crate::digit(w, p)) as char)
        .collect();
    s.push(zoned_digit(crate::digit(w, 1), units));
    s
}

/// The units zone of a word punched "12 on the units digit" as SIMH punches load-card words:
/// an 11-punch instead when the word is negative (not for −0).
pub fn high_punch_zone(w: &Word) -> Zone {
    if w.is_negative() && !w.is_zero() {
        Zone::X
    } else {
        Zone::Y
    }
}

/// The five instruction locations of a five-per-card load card, held in two words four digits
/// each (`NNNN NNNN NN|NN NNNN NNNN`), printed as `NNNN ` five times.
pub fn five_locations(a: &Word, b: &Word) -> String {
    let f = crate::field;
    [
        f(a, 10, 7),
        f(a, 6, 3),
        f(a, 2, 1) * 100 + f(b, 10, 9),
        f(b, 8, 5),
        f(b, 4, 1),
    ]
    .iter()
    .map(|l| format!("{l:04} "))
    .collect()
}

/// The units zone of a word punched with its sign (11-punch if negative).
pub fn sign_zone(w: &Word) -> Zone {
    if w.is_negative() {
        Zone::X
    } else {
        Zone::None
    }
}

/// A word printed as `NN NNNN NNNN`.
pub fn print_word(w: &Word) -> String {
    let d = |p: u8| (b'0' + crate::digit(w, p)) as char;
    let mut s = String::with_capacity(12);
    for p in (1..=10u8).rev() {
        s.push(d(p));
        if p == 9 || p == 5 {
            s.push(' ');
        }
    }
    s
}

/// The 8WORD punch: words 1–8 in columns 1–80, 11-punch over the units of negative words;
/// printed as `NN NNNN NNNN` + sign + blank for each.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    PunchOut::printed(punch_card(words), print_line(words))
}

/// The card of the 8WORD punch without its print line.
pub fn punch_card(words: &[Word; 10]) -> Card {
    let mut card = Card::BLANK;
    for (k, w) in words.iter().take(8).enumerate() {
        // `word_text(w, sign_zone(w))` put in columns 10k+1..10k+10, without the string
        for (i, p) in (2..=10u8).rev().enumerate() {
            card.columns[10 * k + i] = digit_punch(b'0' + crate::digit(w, p));
        }
        let units = zoned_digit(crate::digit(w, 1), sign_zone(w));
        card.columns[10 * k + 9] = digit_punch(units as u8);
    }
    card
}

/// The 026 punch of a digit character (plain or zoned).
fn digit_punch(c: u8) -> u16 {
    crate::code026::ascii_to_hol(c).unwrap_or(0)
}

/// The print line of the 8WORD punch.
fn print_line(words: &[Word; 10]) -> String {
    let mut line = String::with_capacity(112);
    for w in words.iter().take(8) {
        line.push_str(&print_word(w));
        line.push(if w.is_negative() { '-' } else { ' ' });
        line.push(' ');
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// The card is the 026 text of `word_text` in each word's ten columns.
        #[test]
        fn the_punched_card_is_the_words_text(
            words in proptest::collection::vec((0u64..10_000_000_000, proptest::bool::ANY), 10)
        ) {
            let mut ws = [Word::ZERO; 10];
            for (w, (m, neg)) in ws.iter_mut().zip(&words) {
                *w = crate::word(*neg, *m);
            }
            ws[3] = Word::ZERO.with_sign(true); // -0 too
            let mut text = Card::BLANK;
            for (k, w) in ws.iter().take(8).enumerate() {
                text.put_text(10 * k + 1, &word_text(w, sign_zone(w)));
            }
            proptest::prop_assert_eq!(punch_card(&ws), text);
        }
    }

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn reads_eight_words() {
        let c = Card::from_text(
            "00000000010000000009000000000019003300037100270077000000000000000000020000000100",
        );
        let r = read(&c);
        assert!(!r.load_card);
        assert_eq!(r.words[0], w("1"));
        assert_eq!(r.words[1], w("9"));
        assert_eq!(r.words[3], w("1900330003"));
        assert_eq!(r.words[7], w("100"));
        assert_eq!(r.words[8], Word::ZERO);
    }

    #[test]
    fn signs_zones_and_load_cards() {
        let c = Card::from_text("6I1954195C      0016240004800?600007001A");
        let r = read(&c);
        assert!(r.load_card);
        assert_eq!(r.words[0], w("6919541953"));
        assert_eq!(r.words[1], w("16"));
        assert_eq!(r.words[2], w("2400048000"));
        assert_eq!(r.words[3], w("6000070011"));
        let c = Card::from_text("000000000O000000000!00000000J0");
        let r = read(&c);
        assert!(!r.load_card);
        assert_eq!(r.words[0], w("-6"));
        assert!(r.words[1].is_minus_zero());
        assert_eq!(r.words[2], w("10"));
    }

    #[test]
    fn quirks_of_columns_1_and_10() {
        let r = read(&Card::from_text("+000000001"));
        assert!(r.load_card);
        assert_eq!(r.words[0], w("1"));
        let r = read(&Card::from_text("000000012-"));
        assert_eq!(r.words[0], w("-120"));
        let r = read(&Card::from_text("          000000012-"));
        assert_eq!(r.words[1], w("120"));
        let r = read(&Card::from_text(" +"));
        assert!(!r.load_card);
        assert!(read(&Card::from_text("          &")).load_card);
    }

    #[test]
    fn lowercase_is_blank() {
        let r = read(&Card::from_text("abcdefghij"));
        assert!(!r.load_card);
        assert_eq!(r.words[0], Word::ZERO);
    }

    #[test]
    fn punch_and_print() {
        let mut words = [Word::ZERO; 10];
        words[0] = w("1900330003");
        words[1] = w("-6");
        words[2] = Word::MINUS_ZERO;
        words[8] = w("123");
        let out = punch(&words);
        let card = out.card.unwrap();
        assert_eq!(
            card.to_text(),
            "1900330003000000000O000000000!00000000000000000000000000000000000000000000000000"
        );
        let line = out.print_line.unwrap();
        assert_eq!(line.len(), 112);
        assert!(line.starts_with("19 0033 0003  00 0000 0006- 00 0000 0000- 00 0000 0000  "));
        assert_eq!(read(&card).words[..8], words[..8]);
    }
}
