//! The FORTRANSIT wiring (MACHINE.md §5.4): FORTRAN statements, IT statements and data cards
//! in; data, IT header, SOAP and IT source cards out.
//!
//! The card layouts follow the spec. The print lines of SOAP, IT source and IT header cards are
//! not given there and no FORTRANSIT listing is in the kit: the card text in upper case
//! (unverified); data cards print like IT data output (leading zeros blanked).

use super::columns::{alpha, num_field};
use super::eightword::{sign_zone, word_text, Zone};
use super::{PunchOut, ReadOut};
use crate::card::Card;
use crate::code650::word_chars;
use crate::{digit, field, word};
use biquinary::Word;

/// FORTRANSIT read: `+` in col 73 = data card (8WORD rule); `+` in col 5 = IT statement (w6 =
/// cols 68–72); otherwise a FORTRAN card (w1–w6 = cols 7–36, w10 = comment/continuation flags
/// and the statement number of cols 2–5).
pub fn read(card: &Card) -> ReadOut {
    if card.char_at(73) == '+' {
        return super::eightword::read(card);
    }
    if card.char_at(5) == '+' {
        return ReadOut::plain(super::it::statement(card, 5));
    }
    let mut w = [Word::ZERO; 10];
    for (k, x) in w.iter_mut().take(6).enumerate() {
        *x = word(false, alpha(card, 7 + 5 * k, 11 + 5 * k));
    }
    let comment = if card.char_at(1) == 'C' {
        8_000_000_000
    } else {
        0
    };
    let continuation = if card.column(6) != Some(0) {
        800_000_000
    } else {
        0
    };
    w[9] = word(false, comment + continuation + num_field(card, 2, 5, true));
    ReadOut::plain(w)
}

/// FORTRANSIT punch, by the flags of word 10.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    let f = &words[9];
    let number = field(&words[8], 4, 1);
    let flag = |k: u8| digit(f, k) == 8;
    let mut card = Card::BLANK;
    if flag(10) {
        let mut line = String::new();
        for (k, w) in words.iter().take(8).enumerate() {
            card.put_text(10 * k + 1, &word_text(w, sign_zone(w)));
            let sign = if w.is_negative() { '-' } else { ' ' };
            line.push_str(&format!("{:>10}{sign} ", super::it::blank_zeros(w)));
        }
        return PunchOut::printed(card, line);
    }
    if flag(1) {
        for (k, w) in words.iter().take(8).enumerate() {
            card.put_text(10 * k + 1, &word_text(w, Zone::Y));
        }
    } else if flag(2) && !flag(4) {
        let text = |w: &Word, n: usize| word_chars(w, n).to_ascii_lowercase();
        card.put_text(43, &text(&words[0], 5));
        card.put_text(48, &text(&words[3], 3));
        card.put_text(51, &text(&words[1], 5));
        card.put_text(57, &text(&words[2], 5));
        card.put_text(63, &text(&words[4], 5));
        card.put_text(68, &text(&words[5], 5));
    } else if flag(4) {
        card.put_text(1, &format!("{number:04}+"));
        let text: String = words[..6].iter().map(|w| word_chars(w, 5)).collect();
        card.put_text(43, &text.to_ascii_lowercase());
        card.put_text(77, &format!("{number:04}"));
    } else {
        return PunchOut::printed(card, String::new());
    }
    let line = card.to_text().to_ascii_uppercase();
    PunchOut::printed(card, line)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn reads_fortran_it_and_data_cards() {
        let r = read(&Card::from_text("C 12  X=Y"));
        assert_eq!(r.words[0], w("8748880000"));
        assert_eq!(r.words[9], w("8000000120"));
        let r = read(&Card::from_text(" 00120A"));
        assert_eq!(r.words[9], w("800000012"));
        let r = read(&Card::from_text("0001+"));
        assert_eq!(r.words[6], w("1"));
        let mut data = "0000000042".to_string();
        data.push_str(&" ".repeat(62));
        data.push('+');
        assert_eq!(read(&Card::from_text(&data)).words[0], w("42"));
    }

    #[test]
    fn punches_by_flags() {
        let mut words = [Word::ZERO; 10];
        assert_eq!(punch(&words), PunchOut::printed(Card::BLANK, String::new()));
        words[0] = w("8265838700");
        words[3] = w("7961840000");
        words[8] = w("12");
        words[9] = w("80");
        let c = punch(&words).card.unwrap().to_text();
        assert_eq!(c, format!("{}setx rau", " ".repeat(42)));
        words[9] = w("8000");
        let c = punch(&words).card.unwrap().to_text();
        assert!(c.starts_with("0012+"));
        assert!(c.ends_with("0012"));
        assert_eq!(&c[42..52], "setx      ");
        words[9] = w("8");
        let out = punch(&words);
        assert!(crate::wiring::eightword::is_load_card(&out.card.unwrap()));
        words[9] = w("8000000000");
        words[1] = w("-3");
        let out = punch(&words);
        assert_eq!(&out.card.unwrap().to_text()[10..20], "000000000L");
        assert!(out.print_line.unwrap().contains("         3- "));
    }
}
