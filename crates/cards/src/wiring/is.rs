//! The IS wiring (Bell Labs interpretive system, MACHINE.md §5.4): the card formats of the
//! interpretive system in, its load and output cards out.
//!
//! The read formats and the card layouts follow the spec. The print line (no IS listing is in
//! the kit; this is the reference simulator's `encode_is_wiring`, and the kit's IS runs give
//! the same `print.txt` as the reference run): the location right-aligned in 4 columns (a
//! blank then 3 digits below 1000), then each word after two blanks as `±N NNNNNNN NN`, or
//! `±N NNN NNN NNN` for the first three words of a trace card.

use super::eightword::{word_text, Zone};
use super::{PunchOut, ReadOut};
use crate::card::Card;
use crate::{digit, field, word};
use biquinary::Word;

/// A column reduced to what the IS panel sees: `+`, `-`, a digit or blank.
fn sym(card: &Card, col: usize) -> char {
    match card.char_at(col) {
        c @ ('+' | '-' | '0'..='9') => c,
        _ => ' ',
    }
}

/// Does the card from column `first` match `pattern` (`_` blank, `N` digit, `±` sign)?
fn matches(card: &Card, first: usize, pattern: &str) -> bool {
    pattern.chars().enumerate().all(|(i, p)| {
        let c = sym(card, first + i);
        match p {
            '_' => c == ' ',
            'N' => c.is_ascii_digit(),
            '±' => c == '+' || c == '-',
            _ => false,
        }
    })
}

/// Digits of columns `c1..=c2`, blanks and signs as 0.
fn digits(card: &Card, c1: usize, c2: usize) -> u64 {
    (c1..=c2).fold(0, |a, c| {
        a * 10 + sym(card, c).to_digit(10).unwrap_or(0) as u64
    })
}

fn blank(card: &Card, c1: usize, c2: usize) -> bool {
    (c1..=c2).all(|c| sym(card, c) == ' ')
}

/// IS read: the first matching card format (MACHINE.md §5.4 (a)–(f)).
pub fn read(card: &Card) -> ReadOut {
    let mut w = [0u64; 10];
    let mut neg = [false; 10];
    let loc = digits(card, 7, 9) * 10_000;
    if blank(card, 7, 25) {
        w[1] = 10_000;
    } else if sym(card, 6) == ' ' && matches(card, 7, "NNN") && blank(card, 10, 12) {
        w[0] = loc;
    } else if matches(card, 6, "_NNN_±N_NNN_NNN_NNN_") {
        w[0] = loc;
        w[1] = 10_000;
        w[2] = digits(card, 12, 12) * 1_000_000_000
            + digits(card, 14, 16) * 1_000_000
            + digits(card, 18, 20) * 1_000
            + digits(card, 22, 24);
        neg[2] = sym(card, 11) == '-';
    } else if matches(card, 6, "_NNN_±N_NNNNNNN_NN_") {
        w[0] = loc;
        w[1] = 10_000;
        w[2] = digits(card, 12, 12) * 1_000_000_000
            + digits(card, 14, 20) * 100
            + digits(card, 22, 23);
        neg[2] = sym(card, 11) == '-';
    } else if system_form(card) {
        w[0] = digits(card, 8, 11) * 10_000;
        w[1] = 10_000;
        w[2] = digits(card, 13, 14) * 100_000_000
            + digits(card, 16, 19) * 10_000
            + digits(card, 21, 24);
    } else {
        return ReadOut::plain(regular(card));
    }
    let mut words = [Word::ZERO; 10];
    for i in 0..10 {
        words[i] = word(neg[i], w[i]);
    }
    ReadOut::plain(words)
}

/// Form (e): `_NNNN_NN_NNNN_NNNN_` from column 7, DA and/or IA may be blank.
fn system_form(card: &Card) -> bool {
    let addr = |c: usize| matches(card, c, "NNNN") || blank(card, c, c + 3);
    matches(card, 7, "_NNNN_NN_")
        && addr(16)
        && matches(card, 20, "_")
        && addr(21)
        && matches(card, 25, "_")
}

/// Form (f): location, word count (col 10, at most 6), that many signed 11-column words, the
/// problem number in cols 77–79.
fn regular(card: &Card) -> [Word; 10] {
    let mut w = [Word::ZERO; 10];
    let loc = super::columns::num_field(card, 7, 9, false);
    let wc = (sym(card, 10).to_digit(10).unwrap_or(0) as usize).min(6);
    w[0] = word(false, loc * 10_000);
    w[1] = word(false, wc as u64 * 10_000);
    for k in 0..wc {
        let first = 11 + 11 * k;
        w[2 + k] = word(sym(card, first) == '-', digits(card, first + 1, first + 10));
    }
    w[9] = word(false, super::columns::num_field(card, 77, 79, false));
    w
}

/// IS punch: a negative w1 makes an 8-word load card (not printed); otherwise an IS output card.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    if words[0].is_negative() {
        return PunchOut {
            card: Some(load_card(words)),
            print_line: None,
        };
    }
    let mut card = Card::BLANK;
    let loc = field(&words[0], 8, 5);
    // The word count is punched with all its digits (`%01d`), as the reference does; only
    // counts up to 6 make sense.
    let wc = field(&words[1], 8, 5);
    let head = if loc < 1000 {
        format!("{:04}  {loc:03}{wc}", field(&words[9], 8, 5))
    } else {
        format!("{:04} {loc:04}{wc}", field(&words[9], 8, 5))
    };
    card.put_text(1, &head);
    let mut col = 1 + head.len();
    for k in 0..6 {
        if (k as u64) < wc {
            let w = &words[2 + k];
            let sign = if w.is_negative() { '-' } else { '+' };
            card.put_text(col, &format!("{sign}{:010}", field(w, 10, 1)));
        }
        col += 11;
    }
    let problem = if words[8].is_negative() {
        0
    } else {
        field(&words[8], 10, 1).min(999)
    };
    card.put_text(col, &format!("{problem:03}"));
    let trace = field(&words[0], 10, 9) != 0;
    let mut line = if loc < 1000 {
        format!(" {loc:03}")
    } else {
        format!("{loc:04}")
    };
    for (k, w) in words[2..2 + (wc as usize).min(6)].iter().enumerate() {
        let sign = if w.is_negative() { '-' } else { '+' };
        let m = field(w, 10, 1);
        let printed = if trace && k < 3 {
            format!(
                "{sign}{} {:03} {:03} {:03}",
                m / 1_000_000_000,
                m / 1_000_000 % 1000,
                m / 1000 % 1000,
                m % 1000
            )
        } else {
            format!(
                "{sign}{} {:07} {:02}",
                m / 1_000_000_000,
                m / 100 % 10_000_000,
                m % 100
            )
        };
        line.push_str("  ");
        line.push_str(&printed);
    }
    PunchOut::printed(card, line)
}

/// The 8-word load card of a negative w1: w1 made positive and 12-punched on its 2nd and units
/// digits, the other words 12-punched on units (11-punched when negative).
fn load_card(words: &[Word; 10]) -> Card {
    let mut card = Card::BLANK;
    for (k, w) in words.iter().take(8).enumerate() {
        let zone = if k > 0 && w.is_negative() {
            Zone::X
        } else {
            Zone::Y
        };
        card.put_text(10 * k + 1, &word_text(w, zone));
    }
    card.put_text(
        2,
        &super::eightword::zoned_digit(digit(&words[0], 9), Zone::Y).to_string(),
    );
    card
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    fn read_text(s: &str) -> [Word; 10] {
        read(&Card::from_text(s)).words
    }

    #[test]
    fn formats_a_to_f() {
        assert_eq!(read_text("")[1], w("10000"));
        let r = read_text("      123");
        assert_eq!((r[0], r[1]), (w("1230000"), Word::ZERO));
        let r = read_text("      123 -1 234 567 890 ");
        assert_eq!(
            (r[0], r[1], r[2]),
            (w("1230000"), w("10000"), w("-1234567890"))
        );
        let r = read_text("      123 +1 2345678 51 ");
        assert_eq!(r[2], w("1234567851"));
        let r = read_text("       1000 21 1234      ");
        assert_eq!((r[0], r[2]), (w("10000000"), w("2112340000")));
        let r = read_text(
            "      1232+0000000012-0000000000                                            007",
        );
        assert_eq!(r[0], w("1230000"));
        assert_eq!(r[1], w("20000"));
        assert_eq!(r[2], w("12"));
        assert!(r[3].is_minus_zero());
        assert_eq!(r[9], w("7"));
    }

    #[test]
    fn output_and_load_cards() {
        let mut words = [Word::ZERO; 10];
        words[0] = w("1230000");
        words[1] = w("20000");
        words[2] = w("12");
        words[3] = w("-5");
        words[8] = w("7");
        words[9] = w("420000");
        let out = punch(&words);
        assert_eq!(
            out.card.unwrap().to_text(),
            format!("0042  1232+0000000012-0000000005{}007", " ".repeat(44))
        );
        assert_eq!(
            out.print_line.unwrap(),
            " 123  +0 0000000 12  -0 0000000 05"
        );
        words[0] = w("-1230000");
        let out = punch(&words);
        assert_eq!(out.print_line, None);
        let c = out.card.unwrap().to_text();
        assert!(
            c.starts_with("0?0123000?000002000?000000001B000000000N"),
            "{c}"
        );
    }
}
