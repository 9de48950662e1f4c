//! The IT wiring (Internal Translator, MACHINE.md §5.4): IT statement and data cards in; data
//! output and SOAP source cards (for the IT/SOAP chain) out.
//!
//! The card layouts follow the spec; where it is silent they follow the reference simulator's
//! `encode_it_wiring` (SIMH `i650_cdp.c`), and the kit's IT runs give the same files as the
//! reference run: the type column 3/4 is punched for reservation cards (word 10 digit 10 = 8)
//! only; in a data-output card both words of the first pair carry a 12-punch over their 3rd
//! digit, a negative word an 11-punch over its units, −0 is punched as 0; the data-output print
//! line shows each word right-aligned in 10 columns with leading zeros blanked, then its sign
//! and a blank (the kit's `it/it_example_1_out.txt` is this line); the SOAP-card print line is
//! `  CCCC  T  LLLLL  S OOO   DDDDD   IIIII      RRRRRRRRRR` (card number right-aligned, type,
//! location, sign, op, D, I, remarks, upper case).

use super::columns::{alpha, num_field};
use super::eightword::{word_text, zoned_digit, Zone};
use super::{PunchOut, ReadOut};
use crate::card::Card;
use crate::code650::word_chars;
use crate::{digit, field, word};
use biquinary::Word;

/// IT read: `+` in column 3 is a data card (8WORD rule); otherwise a statement card.
pub fn read(card: &Card) -> ReadOut {
    if card.char_at(3) == '+' {
        return super::eightword::read(card);
    }
    ReadOut::plain(statement(card, 3))
}

/// A statement card: w1–w5 = cols 43–67 (5 characters each), w6 = cols 68–70 (`last` = 3) or
/// 68–72 (`last` = 5), w7 = the statement number in cols 1–4.
pub fn statement(card: &Card, last: usize) -> [Word; 10] {
    let mut w = [Word::ZERO; 10];
    for (k, x) in w.iter_mut().take(5).enumerate() {
        *x = word(false, alpha(card, 43 + 5 * k, 47 + 5 * k));
    }
    w[5] = word(false, alpha(card, 68, 67 + last));
    w[6] = word(false, num_field(card, 1, 4, true));
    w
}

/// IT punch: type-1 data output (w10 digit 3 = 8) or a SOAP source card.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    let f = &words[9];
    if digit(f, 3) == 8 {
        return data_output(words);
    }
    let mut card = Card::BLANK;
    let ty = match (digit(f, 10) == 8, digit(f, 9) == 8) {
        (true, true) => '4',
        (true, false) => '3',
        _ => ' ',
    };
    let negative = digit(f, 7) == 8;
    card.put_text(41, &ty.to_string());
    if negative {
        card.put_text(42, "-");
    }
    let f = SoapFields::of(words, [0, 1, 2, 3]);
    f.punch(&mut card);
    let line = format!(
        "  {:>4}  {ty}  {}  {} {}   {}   {}      {}",
        field(&words[8], 8, 5),
        f.loc,
        if negative { '-' } else { ' ' },
        f.op,
        f.d,
        f.i,
        f.remarks
    );
    PunchOut::printed(card, line)
}

/// The fields of a SOAP source card that the IT and FORTRANSIT panels punch from words: L
/// (5 characters), OP (the first 3 of its word), D, I, and 10 characters of remarks (words 5
/// and 6), in the 650 character set (`~` for an invalid code).
pub(super) struct SoapFields {
    pub(super) loc: String,
    pub(super) op: String,
    pub(super) d: String,
    pub(super) i: String,
    pub(super) remarks: String,
}

impl SoapFields {
    /// The fields from the words at `[loc, op, d, i]`; remarks from words 5 and 6.
    pub(super) fn of(words: &[Word; 10], at: [usize; 4]) -> SoapFields {
        let text = |k: usize, n: usize| word_chars(&words[k], n);
        SoapFields {
            loc: text(at[0], 5),
            op: text(at[1], 3),
            d: text(at[2], 5),
            i: text(at[3], 5),
            remarks: format!("{}{}", text(4, 5), text(5, 5)),
        }
    }

    /// Punch columns 43–72 (L 43–47, OP 48–50, D 51–55, I 57–61, remarks 63–72), in lower
    /// case as the panels punch letters.
    pub(super) fn punch(&self, card: &mut Card) {
        for (col, text) in [
            (43, &self.loc),
            (48, &self.op),
            (51, &self.d),
            (57, &self.i),
            (63, &self.remarks),
        ] {
            card.put_text(col, &text.to_ascii_lowercase());
        }
    }
}

/// Up to 4 (variable, value) pairs, stopping after a pair when the next word is 0; both words
/// of the first pair are 12-punched on their 3rd digit.
fn data_output(words: &[Word; 10]) -> PunchOut {
    let mut card = Card::BLANK;
    let mut line = String::new();
    for p in 0..4 {
        for k in 0..2 {
            let w = &words[2 * p + k];
            let negative = w.is_negative() && !w.is_zero();
            let col = 20 * p + 10 * k + 1;
            let zone = if negative { Zone::X } else { Zone::None };
            card.put_text(col, &word_text(w, zone));
            if p == 0 {
                card.put_text(col + 2, &zoned_digit(digit(w, 8), Zone::Y).to_string());
            }
            line.push_str(&format!(
                "{:>10}{} ",
                blank_zeros(w),
                if negative { '-' } else { ' ' }
            ));
        }
        if p == 3 || words[2 * p + 2].is_zero() {
            break;
        }
    }
    PunchOut::printed(card, line)
}

/// A word's digits with leading zeros blanked (a zero word prints as `0`).
pub fn blank_zeros(w: &Word) -> String {
    field(w, 10, 1).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn statement_and_data_cards() {
        let mut text = String::from("0012");
        text.push_str(&" ".repeat(38));
        text.push_str(" y1 = x1 + 2.0 *z(3) abc");
        let r = read(&Card::from_text(&text));
        assert!(!r.load_card);
        assert_eq!(r.words[0], w("0088910048"));
        assert_eq!(r.words[6], w("12"));
        assert_eq!(r.words[4], w("0061626300"));
        let r = read(&Card::from_text("00+0000001"));
        assert_eq!(r.words[0], w("1"));
    }

    #[test]
    fn soap_card_and_data_output() {
        let mut words = [Word::ZERO; 10];
        words[0] = w("8265838700");
        words[1] = w("7961840000");
        words[9] = w("8800000000");
        let out = punch(&words);
        assert_eq!(
            out.card.unwrap().to_text(),
            format!("{}4 setx rau", " ".repeat(40))
        );
        let mut words = [Word::ZERO; 10];
        words[0] = w("100");
        words[1] = w("-25");
        words[2] = w("101");
        words[3] = w("7");
        words[9] = w("800");
        let out = punch(&words);
        assert_eq!(
            out.card.unwrap().to_text(),
            "00?000010000?000002N00000001010000000007"
        );
        assert!(out
            .print_line
            .unwrap()
            .starts_with("       100          25- "));
    }
}
