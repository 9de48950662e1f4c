//! Human descriptions of cards for `ibm650 deck list`: the card number, its 80 columns, the
//! words the reader delivers under a wiring and, for a load card, what its words do.

use crate::card::Card;
use crate::wiring::{read_card, Wiring};
use biquinary::Word;

/// How many of the 10 buffer words a wiring fills from this card; the words after them are
/// always 0 and `deck list` does not show them. 8 for every card read by the 8WORD rule (load
/// cards, 8WORD, the data cards of IT, FORTRANSIT, RA and FDS), 7 for an IT statement card, 5
/// for an RA regional instruction, 10 otherwise (SOAP, SOAPA, SUPERSOAP and IS use all ten,
/// FORTRAN cards end with their flags in word 10).
pub fn words_carried(wiring: Wiring, card: &Card) -> usize {
    use crate::wiring::eightword;
    let col = |c: usize| card.char_at(c);
    match wiring {
        Wiring::Ra | Wiring::Fds => {
            let r = read_card(wiring, card);
            let e = eightword::read(card);
            if r == e {
                8
            } else if wiring == Wiring::Ra && card.column(11).unwrap_or(0) & 0x800 != 0 {
                5
            } else {
                10
            }
        }
        _ if eightword::is_load_card(card) => 8,
        Wiring::EightWord => 8,
        Wiring::It if col(3) == '+' => 8,
        Wiring::It => 7,
        Wiring::Fortransit if col(73) == '+' => 8,
        Wiring::Fortransit if col(5) == '+' => 7,
        _ => 10,
    }
}

/// A 653 floating word as a plain decimal number, exactly as its digits say (no binary
/// rounding): the word `7071067852` (0.70710678 × 10^2) is `70.710678`, `1000000051` is `1`,
/// `1234567845` is `1.2345678e-6`; zero is `0` (`-0` for minus zero). Plain notation for
/// magnitudes from 0.001 to below 10^10, else `d.ddddddde±n`. `None` for a word with an
/// invalid digit.
pub fn float_text(w: &Word) -> Option<String> {
    let m = w.magnitude().ok()?;
    let sign = if w.is_negative() { "-" } else { "" };
    let mantissa = m / 100;
    let c = (m % 100) as i32;
    if mantissa == 0 {
        return Some(format!("{sign}0"));
    }
    // value = 0.mmmmmmmm × 10^(c-50): strip the leading zeros of an unnormalised mantissa
    let digits = format!("{mantissa:08}");
    let lead = digits.len() - digits.trim_start_matches('0').len();
    let digits = &digits[lead..];
    // value = 0.digits × 10^point
    let point = c - 50 - lead as i32;
    let n = digits.len() as i32;
    let body = if (-2..=10).contains(&point) {
        if point <= 0 {
            format!("0.{}{}", "0".repeat((-point) as usize), digits)
        } else if point >= n {
            format!("{digits}{}", "0".repeat((point - n) as usize))
        } else {
            format!(
                "{}.{}",
                &digits[..point as usize],
                &digits[point as usize..]
            )
        }
    } else {
        format!("{}.{}e{}", &digits[..1], &digits[1..], point - 1)
    };
    let body = if body.contains('.') && !body.contains('e') {
        body.trim_end_matches('0').trim_end_matches('.').to_string()
    } else if let Some((mant, exp)) = body.split_once('e') {
        let mant = mant.trim_end_matches('0').trim_end_matches('.');
        format!("{mant}e{exp}")
    } else {
        body
    };
    Some(format!("{sign}{body}"))
}

/// Words per line of `deck list`.
const PER_LINE: usize = 4;

/// A description of one card (`index` is shown as given, conventionally 1-based): a header
/// line with the card text, the words the wiring carries (aligned, four to a line, each with
/// its value as a 653 floating word when `float`), and for load cards a decoding of the
/// SOAP-style 1-word load card fields or of the instructions the card holds.
pub fn describe_card_with(index: usize, card: &Card, wiring: Wiring, float: bool) -> String {
    let r = read_card(wiring, card);
    let n = words_carried(wiring, card);
    let mut s = format!("card {index:>4} |{:<80}|\n", card.to_text());
    s.push_str(&format!(
        "  {wiring}{}, {n} words:\n",
        if r.load_card { " load card" } else { "" }
    ));
    for (row, chunk) in r.words[..n].chunks(PER_LINE).enumerate() {
        let mut line = String::from("   ");
        let mut values = String::from("   ");
        for (k, w) in chunk.iter().enumerate() {
            let i = row * PER_LINE + k + 1;
            line.push_str(&format!(" {:>4} {w}", format!("w{i}")));
            let v = float_text(w).unwrap_or_else(|| "invalid".into());
            values.push_str(&format!(" {v:>16}"));
        }
        s.push_str(line.trim_end());
        s.push('\n');
        if float {
            s.push_str(values.trim_end());
            s.push('\n');
        }
    }
    if r.load_card {
        s.push_str(&describe_load(&r.words));
        s.push('\n');
    }
    s
}

/// [`describe_card_with`] without the floating values.
pub fn describe_card(index: usize, card: &Card, wiring: Wiring) -> String {
    describe_card_with(index, card, wiring, false)
}

/// `op DDDD IIII` of a word.
fn instruction(w: &Word) -> (u64, u64, u64) {
    (
        crate::field(w, 10, 9),
        crate::field(w, 8, 5),
        crate::field(w, 4, 1),
    )
}

fn describe_load(words: &[Word; 10]) -> String {
    let (op1, d1, i1) = instruction(&words[0]);
    let (op3, d3, i3) = instruction(&words[2]);
    let number = crate::field(&words[1], 4, 1);
    match (op1, d1, i1) {
        (69, 1954, 1953) if op3 == 24 => format!(
            "  1-word load card {number:04}: store {} at {d3:04} (STD {d3:04} {i3:04})",
            words[3]
        ),
        (69, 1954, 8000) => format!(
            "  1-word load card {number:04}: load {} into the distributor",
            words[3]
        ),
        (0, 0, 8000) => format!("  no-op load card {number:04} (NOP 0000 8000)"),
        (op, d, i) => format!("  load card: first instruction {op:02} {d:04} {i:04}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_word_load_card() {
        let c = Card::from_text("6I1954195C      0016240004800?600007001A  setx rauone");
        let d = describe_card(16, &c, Wiring::EightWord);
        assert!(d.starts_with("card   16 |6I1954195C      0016"), "{d}");
        assert!(d.contains("  8word load card, 8 words:\n"), "{d}");
        assert!(
            d.contains("\n      w1 6919541953+   w2 0000000016+   w3 2400048000+   w4 6000070011+\n      w5 "),
            "{d}"
        );
        assert!(
            d.ends_with("1-word load card 0016: store 6000070011+ at 0004 (STD 0004 8000)\n"),
            "{d}"
        );
        assert!(!d.contains("w9"), "8WORD carries 8 words: {d}");
        let c = Card::from_text("0?0000800?      0001                    1");
        assert!(
            describe_card(1, &c, Wiring::Soap).ends_with("no-op load card 0001 (NOP 0000 8000)\n")
        );
        let c = Card::from_text("6I1954800?      0002240000800?000000012?");
        assert!(
            describe_card(2, &c, Wiring::Soap).ends_with("load 0000000120+ into the distributor\n")
        );
    }

    #[test]
    fn plain_card() {
        let c = Card::from_text("  setx");
        let d = describe_card(3, &c, Wiring::Soap);
        assert_eq!(d.lines().count(), 5, "{d}");
        assert!(d.contains("  soap, 10 words:\n"), "{d}");
        assert!(d.contains("      w9 0000009999+  w10 0000000000+\n"), "{d}");
    }

    #[test]
    fn floats_are_plain_decimal_numbers() {
        let f = |m: u64, neg: bool| float_text(&Word::from_magnitude(neg, m).unwrap()).unwrap();
        assert_eq!(f(7071067852, false), "70.710678");
        assert_eq!(f(1000000051, false), "1");
        assert_eq!(f(1000000051, true), "-1");
        assert_eq!(f(5000000050, false), "0.5");
        assert_eq!(f(1234567845, false), "1.2345678e-6");
        assert_eq!(f(1234567860, false), "1234567800");
        assert_eq!(f(1234567861, false), "1.2345678e10");
        assert_eq!(f(1000000048, false), "0.001");
        assert_eq!(f(0, true), "-0");
        assert_eq!(f(0, false), "0");
        // unnormalised: 0.00123 × 10^2
        assert_eq!(f(12300052, false), "0.123");
        assert_eq!(f(9999999999, false), "9.9999999e48");
    }

    #[test]
    fn eight_word_data_card_with_values() {
        let c = Card::from_text("7071067852100000005J");
        let d = describe_card_with(1, &c, Wiring::EightWord, true);
        assert!(d.contains("         70.710678               -1"), "{d}");
    }
}
