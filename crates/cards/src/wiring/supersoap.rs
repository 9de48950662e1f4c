//! The SUPERSOAP wiring (MACHINE.md §5.4): SuperSoap source cards in (the SOAP fields plus the
//! numeric fields of columns 23–40), SuperSoap output cards out.
//!
//! The card layouts follow the spec; the print line is the reference simulator's SuperSoap
//! listing (checked byte for byte against the kit's reference `print.txt` of the SuperSoap
//! jobs).

use super::columns::num_field;
use super::eightword::{five_locations, high_punch_zone, word_text, Zone};
use super::{PunchOut, ReadOut};
use crate::card::Card;
use crate::code650::word_chars;
use crate::{digit, field, word};
use biquinary::Word;

/// SuperSoap read: w1–w6 as SOAP, w7 = cols 33–40, w8 = cols 23–26, w9 = 0, w10 = type + 8000
/// + 800000 (negative) or 900000.
pub fn read(card: &Card) -> ReadOut {
    let mut w = super::soap::read(card, false);
    let t = card.char_at(41).to_digit(10).unwrap_or(0) as u64;
    let sign = if card.char_at(42) == '-' {
        800_000
    } else {
        900_000
    };
    w[6] = word(
        false,
        num_field(card, 33, 36, true) * 10_000 + num_field(card, 37, 40, true),
    );
    w[7] = word(false, num_field(card, 23, 26, true));
    w[8] = Word::ZERO;
    w[9] = word(false, t + 8000 + sign);
    ReadOut::plain(w)
}

/// SuperSoap punch (MACHINE.md §5.4). The punch-control word (w10) chooses the card: digit 10
/// = 7 an availability (PAT) card, digit 7 = 8 a five-instructions-per-card load card, digit 8 =
/// 8 an 8-word load card, otherwise a one-word load card (digit 10 ≠ 0, or a comment type 1/3:
/// a card that loads nothing; type 2/4 or a location 8000–8009: the "800X" card), with the source
/// reproduced in columns 41–72 (lower case). Digit 6 = 8 makes the word negative.
///
/// The print line follows the reference simulator's SuperSoap listing: card number, type, sign,
/// the source fields, remarks, then the second location (when it differs), the location and the
/// assembled instruction as `+OP DDDD IIII`.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    let f = words[9];
    let blank = digit(&f, 10);
    if blank == 7 {
        return availability(words);
    }
    if digit(&f, 7) == 8 {
        return five_per_card(words);
    }
    if digit(&f, 8) == 8 {
        return eight_words(words);
    }
    let ty = digit(&words[7], 1);
    let negative = digit(&f, 6) == 8;
    let location = field(&words[7], 8, 5);
    let card_number = field(&words[8], 4, 1);
    let comment = blank != 0 || ty == 1 || ty == 3;
    let mut card = Card::BLANK;
    if comment {
        card.put_text(1, "?000008000");
    } else {
        let x800 = ty == 2 || ty == 4 || (8000..8010).contains(&location);
        card.put_text(1, if x800 { "F919548000" } else { "F919541953" });
    }
    // DRC and COD cards carry their location field before the card number.
    let op_codes = field(&words[3], 10, 5);
    if ty != 1 && ty != 3 && (op_codes == 647963 || op_codes == 637664) {
        card.put_text(
            11,
            &format!(" {}{card_number:04}", word_chars(&words[0], 5)),
        );
    } else {
        card.put_text(17, &format!("{card_number:04}"));
    }
    if !comment {
        card.put_text(21, &format!("24{location:04}800?"));
        let zone = if negative { Zone::X } else { Zone::Y };
        card.put_text(31, &word_text(&words[6], zone));
    }
    card.put_text(41, &source_text(words, ty, negative).to_ascii_lowercase());
    let line = listing(words, ty, negative, blank != 0);
    PunchOut::printed(card, line)
}

/// A word's five characters as the reference prints them (an invalid code as `~`).
fn chars(w: &Word) -> String {
    crate::code650::word_codes(w)
        .iter()
        .map(|&c| crate::code650::code_to_char(c).unwrap_or('~'))
        .collect()
}

/// Columns 41–72: type, sign, L, OP, D, D tag, I, I tag, remarks.
fn source_text(words: &[Word; 10], ty: u8, negative: bool) -> String {
    let op = word_chars(&words[3], 5);
    format!(
        "{}{}{}{}{}{}{}{}{}{}",
        if ty == 0 { ' ' } else { (b'0' + ty) as char },
        if negative { '-' } else { ' ' },
        word_chars(&words[0], 5),
        &op[..3],
        word_chars(&words[1], 5),
        &op[3..4],
        word_chars(&words[2], 5),
        &op[4..5],
        word_chars(&words[4], 5),
        word_chars(&words[5], 5),
    )
}

/// The listing line of a one-word card.
fn listing(words: &[Word; 10], ty: u8, negative: bool, blank: bool) -> String {
    let [loc, d, i, op, r1, r2] = [0, 1, 2, 3, 4, 5].map(|k| chars(&words[k]));
    let mut line = format!("{:04}   ", field(&words[8], 4, 1));
    if ty == 1 {
        line.push_str(&format!(
            "1    {loc}{}{d}{}{i}{}{r1}{r2}",
            &op[..3],
            &op[3..4],
            &op[4..5]
        ));
        return line;
    }
    let sign = if negative { '-' } else { ' ' };
    line.push_str(&format!(
        "{}  {sign} {loc}  {}  {d}{} {i}{}   {r1}{r2}    ",
        if ty == 0 { ' ' } else { (b'0' + ty) as char },
        &op[..3],
        &op[3..4],
        &op[4..5]
    ));
    if !blank {
        let location = field(&words[7], 8, 5);
        let second = field(&words[8], 9, 6);
        if second != location {
            line.push_str(&format!("{second:04}"));
        } else {
            line.push_str("    ");
        }
        let w = &words[6];
        line.push_str(&format!(
            " {location:04}  {}{:02} {:04} {:04}",
            if negative { '-' } else { '+' },
            field(w, 10, 9),
            field(w, 8, 5),
            field(w, 4, 1)
        ));
    }
    line
}

/// 8-word binary load cards: 8 words, 12-punched on their units digits when positive; listed
/// as `+NNNNNNNNNN` and two blanks each.
fn eight_words(words: &[Word; 10]) -> PunchOut {
    let mut card = Card::BLANK;
    let mut line = String::new();
    for (k, w) in words.iter().take(8).enumerate() {
        let zone = if w.is_negative() { Zone::X } else { Zone::Y };
        card.put_text(10 * k + 1, &word_text(w, zone));
        let sign = if w.is_negative() { '-' } else { '+' };
        line.push_str(&format!("{sign}{:010}  ", field(w, 10, 1)));
    }
    PunchOut::printed(card, line)
}

/// Availability (PAT) cards: 8 words 12-punched on their units digits (signs not punched);
/// listed as four groups `AAAA  WWWWWWWWWW  BBBB` of five blanks each.
fn availability(words: &[Word; 10]) -> PunchOut {
    let mut card = Card::BLANK;
    let mut line = String::new();
    for (k, w) in words.iter().take(8).enumerate() {
        card.put_text(10 * k + 1, &word_text(w, high_punch_zone(w)));
    }
    for k in 0..4 {
        let (a, b) = (&words[2 * k], &words[2 * k + 1]);
        line.push_str(&format!(
            "{:04}  {:010}  {:04}     ",
            field(a, 8, 5),
            field(b, 10, 1),
            field(a, 4, 1)
        ));
    }
    PunchOut::printed(card, line)
}

/// Five-per-card: `888888`, the card number, w2–w6 12-punched on units, then w7 and w8 plain;
/// listed as `888888 NNNN`, the five words (`NNNNNNNNNN` and their sign or a blank) and the five
/// locations (w7's and w8's digits in groups of four).
fn five_per_card(words: &[Word; 10]) -> PunchOut {
    let mut card = Card::BLANK;
    let number = field(&words[8], 4, 1);
    card.put_text(1, &format!("888888{number:04}"));
    let mut line = format!("888888 {number:04} ");
    for (k, w) in words[1..6].iter().enumerate() {
        card.put_text(11 + 10 * k, &word_text(w, high_punch_zone(w)));
        let sign = if w.is_negative() { '-' } else { ' ' };
        line.push_str(&format!("{:010}{sign}", field(w, 10, 1)));
    }
    let zone = |w: &Word| {
        if w.is_negative() && !w.is_zero() {
            Zone::X
        } else {
            Zone::None
        }
    };
    card.put_text(61, &word_text(&words[6], zone(&words[6])));
    card.put_text(71, &word_text(&words[7], zone(&words[7])));
    line.push(' ');
    line.push_str(&five_locations(&words[6], &words[7]));
    PunchOut::printed(card, line)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn reads_numeric_fields() {
        let mut text = " ".repeat(22);
        text.push_str("0123      00451234");
        text.push_str(" -x");
        let r = read(&Card::from_text(&text));
        assert!(!r.load_card);
        assert_eq!(r.words[6], w("451234"));
        assert_eq!(r.words[7], w("123"));
        assert_eq!(r.words[9], w("808000"));
        assert_eq!(r.words[0], w("8700000000"));
    }

    #[test]
    fn punches_ordinary_800x_and_comment_cards() {
        let mut words = [Word::ZERO; 10];
        words[0] = w("8265838700");
        words[6] = w("6000070011");
        words[7] = w("40000");
        words[8] = w("16");
        let out = punch(&words);
        assert_eq!(
            out.card.unwrap().to_text(),
            "F919541953      0016240004800?600007001A  setx"
        );
        words[7] = w("80010000");
        words[9] = w("800000");
        assert!(punch(&words)
            .card
            .unwrap()
            .to_text()
            .starts_with("F919548000      0016248001800?600007001J"));
        words[7] = w("1");
        words[9] = Word::ZERO;
        assert_eq!(
            punch(&words).card.unwrap().to_text(),
            "?000008000      0016                    1 setx"
        );
    }

    #[test]
    fn punches_table_cards() {
        let mut words = [w("1"); 10];
        words[9] = w("7000000000");
        let c = punch(&words).card.unwrap().to_text();
        assert_eq!(c, "000000000A".repeat(8));
        words[9] = w("800000");
        words[8] = w("12");
        words[9] = w("8000000");
        let c = punch(&words).card.unwrap().to_text();
        assert_eq!(
            c,
            format!("8888880012{}00000000010000000001", "000000000A".repeat(5))
        );
    }
}
