//! The FORTRANSIT wiring (MACHINE.md §5.4): FORTRAN statements, IT statements and data cards
//! in; data, IT header, SOAP and IT source cards out.
//!
//! The card layouts follow the spec. The print lines are not given there and no FORTRANSIT
//! listing is in the kit: they follow the reference simulator's `encode_fortransit_wiring`
//! (see [`punch`]), and the kit's FORTRANSIT runs give the same `print.txt` as the reference
//! run. A comment card has `C` (or `c`) in column 1; any character of the 650 set in column 6,
//! `0` included, makes a continuation card.

use super::columns::{alpha, num_field};
use super::eightword::{word_text, Zone};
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
    // Columns 1 and 6 as the panel sees them: upper-cased (the kit's sources are written in
    // lowercase, `c` for a comment), characters outside the 650 set blank; any other character
    // in column 6, `0` included, marks a continuation card.
    let col1 = super::columns::panel_char(card, 1).to_ascii_uppercase();
    let comment = if col1 == 'C' { 8_000_000_000 } else { 0 };
    let continuation = if super::columns::panel_char(card, 6) != ' ' {
        800_000_000
    } else {
        0
    };
    w[9] = word(false, comment + continuation + num_field(card, 2, 5, true));
    ReadOut::plain(w)
}

/// FORTRANSIT punch, by the flags of word 10 (the layouts and print lines of the reference
/// simulator's `encode_fortransit_wiring`).
pub fn punch(words: &[Word; 10]) -> PunchOut {
    let f = &words[9];
    let number = field(&words[8], 4, 1);
    let flag = |k: u8| digit(f, k) == 8;
    let mut card = Card::BLANK;
    let negative = |w: &Word| w.is_negative() && !w.is_zero();
    if flag(10) {
        // Data card: 8 words, negative ones 11-punched; printed with leading zeros blanked, a
        // zero word after the first as blanks.
        let mut line = String::new();
        for (k, w) in words.iter().take(8).enumerate() {
            let zone = if negative(w) { Zone::X } else { Zone::None };
            card.put_text(10 * k + 1, &word_text(w, zone));
            if k > 0 && w.is_zero() {
                line.push_str(&" ".repeat(11));
            } else {
                let sign = if negative(w) { '-' } else { ' ' };
                line.push_str(&format!("{:>10}{sign}", super::it::blank_zeros(w)));
            }
            line.push(' ');
        }
        return PunchOut::printed(card, line);
    }
    if flag(1) {
        // IT header: an 8-word load card (12-punch on each units digit, 11 if negative);
        // printed without separators, word 5 as 10 digits, the others with leading zeros
        // blanked and the units digit shown with its 12-punch (`+` for 0, `A`–`I`).
        let mut line = String::new();
        for (k, w) in words.iter().take(8).enumerate() {
            let zone = if negative(w) { Zone::X } else { Zone::Y };
            card.put_text(10 * k + 1, &word_text(w, zone));
            let m = field(w, 10, 1);
            if k == 4 {
                line.push_str(&format!("{m:010}"));
            } else {
                if m < 10 {
                    line.push_str(&" ".repeat(9));
                } else {
                    line.push_str(&format!("{:>9}", m / 10));
                }
                line.push(match m % 10 {
                    0 => '+',
                    d => (b'A' + d as u8 - 1) as char,
                });
            }
        }
        return PunchOut::printed(card, line);
    }
    let text = |w: &Word, n: usize| word_chars(w, n);
    if flag(2) && !flag(4) {
        // SOAP source card (columns 41-42 blank).
        let f = super::it::SoapFields::of(words, [0, 3, 1, 2]);
        f.punch(&mut card);
        let line = format!(
            "  {number:>4}      {}    {}   {}   {}      {}",
            f.loc, f.op, f.d, f.i, f.remarks
        );
        return PunchOut::printed(card, line);
    }
    if flag(4) {
        // IT source card: number and `+`, the 30 characters in 43-72, the number again.
        let statement: String = words[..6].iter().map(|w| text(w, 5)).collect();
        card.put_text(1, &format!("{number:04}+"));
        card.put_text(43, &statement.to_ascii_lowercase());
        card.put_text(77, &format!("{number:04}"));
        let head = if number == 0 {
            " ".repeat(5)
        } else {
            format!("{number:>4}+")
        };
        let line = format!("{head}{:37}{statement}    {number:04}", "");
        return PunchOut::printed(card, line);
    }
    // No flag: a blank card and an empty print line.
    PunchOut::printed(card, String::new())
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
