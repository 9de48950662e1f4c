//! The RA wiring (Lockheed regional assembler, MACHINE.md §5.4): regional instruction cards and
//! five-field load cards in, five-field cards out. RA decodes load cards itself.
//!
//! Choices where the spec is silent (unverified): a five-field card is reported as a load card
//! (its words are STD instructions executed from the read band), a regional instruction card is
//! not; the print line is each of the first three pairs as address, two blanks, `NN NNNN NNNN`,
//! sign and two blanks.

use super::eightword::{print_word, sign_zone, word_text};
use super::Numeric;
use super::{PunchOut, ReadOut};
use crate::card::Card;
use crate::{field, word};
use biquinary::Word;

/// A column with its zones taken as RA/FDS do: `A`–`I`, `?`, `+` (and `&`) 12-punched,
/// `J`–`R`, `!`, `-` 11-punched, other characters 0.
pub fn zoned(card: &Card, col: usize) -> Numeric {
    match card.char_at(col) {
        '+' => Numeric {
            digit: 0,
            y: true,
            x: false,
        },
        '-' => Numeric {
            digit: 0,
            y: false,
            x: true,
        },
        _ => super::columns::numeric_column(card, col),
    }
}

/// Digits of columns `c1..=c2` under [`zoned`].
pub fn digits(card: &Card, c1: usize, c2: usize) -> u64 {
    (c1..=c2).fold(0, |a, c| a * 10 + zoned(card, c).digit as u64)
}

/// Column ranges of the five (address, word) pairs of a five-field card.
const PAIRS: [(usize, usize); 5] = [(11, 15), (25, 29), (39, 43), (53, 57), (67, 71)];

/// RA read.
pub fn read(card: &Card) -> ReadOut {
    if zoned(card, 11).y {
        return ReadOut::plain(regional(card));
    }
    if zoned(card, 3).y {
        let words = five_field(card, &PAIRS, true, |card, (a, wcol)| {
            (1..=(wcol + 9 - a + 1)).any(|i| zoned(card, a + i - 1).x)
        });
        return ReadOut {
            words,
            load_card: true,
        };
    }
    super::eightword::read(card)
}

/// A regional instruction card: w1–w3 = `rr NNNN 0000` (location, DA, IA), w4 = op, w5 = ±1.
fn regional(card: &Card) -> [Word; 10] {
    let reg = |c: usize| digits(card, c, c + 1) * 100_000_000;
    let addr = |c: usize| digits(card, c, c + 3) * 10_000;
    let mut w = [Word::ZERO; 10];
    w[0] = word(false, reg(11) + addr(13));
    w[1] = word(false, reg(19) + addr(21));
    w[2] = word(false, reg(25) + addr(27));
    w[3] = word(
        false,
        super::columns::num_field(card, 17, 18, true) * 100_000_000,
    );
    let minus = (11..=30).any(|c| zoned(card, c).x);
    w[4] = word(minus, 1);
    w
}

/// The words of a five-field card: w(odd) = `24 aaaa nnnn` (the next pair at 1903, 1904, 1905,
/// 1906, 1901; with `transfers`, IA = aaaa when the address's last digit is 12-punched),
/// w(even) = the word.
pub fn five_field(
    card: &Card,
    pairs: &[(usize, usize); 5],
    transfers: bool,
    negative: impl Fn(&Card, (usize, usize)) -> bool,
) -> [Word; 10] {
    let next = [1903u64, 1904, 1905, 1906, 1901];
    let mut w = [Word::ZERO; 10];
    for (p, &(a, wcol)) in pairs.iter().enumerate() {
        let aaaa = digits(card, a, a + 3);
        let ia = if transfers && zoned(card, a + 3).y {
            aaaa
        } else {
            next[p]
        };
        w[2 * p] = word(false, 24_0000_0000 + aaaa * 10_000 + ia);
        w[2 * p + 1] = word(negative(card, (a, wcol)), digits(card, wcol, wcol + 9));
    }
    w
}

/// RA punch: `  +` in cols 1–3, then the five (address, word) pairs of w1/w2 … w9/w10.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    let mut card = Card::BLANK;
    card.put_text(3, "+");
    let mut line = String::new();
    for (p, &(a, wcol)) in PAIRS.iter().enumerate() {
        let (addr, w) = (field(&words[2 * p], 8, 5), &words[2 * p + 1]);
        card.put_text(a, &format!("{addr:04}"));
        card.put_text(wcol, &word_text(w, sign_zone(w)));
        if p < 3 {
            let sign = if w.is_negative() { '-' } else { ' ' };
            line.push_str(&format!("{addr:04}  {}{sign}  ", print_word(w)));
        }
    }
    PunchOut::printed(card, line)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn regional_instruction() {
        let r = read(&Card::from_text("          A2010065B30100B40200"));
        assert!(!r.load_card);
        assert_eq!(r.words[0], w("1201000000"));
        assert_eq!(r.words[1], w("2301000000"));
        assert_eq!(r.words[2], w("2402000000"));
        assert_eq!(r.words[3], w("6500000000"));
        assert_eq!(r.words[4], w("1"));
        let r = read(&Card::from_text("          A2010065B30100B4020J"));
        assert_eq!(r.words[4], w("-1"));
    }

    #[test]
    fn five_field_round_trip() {
        let mut words = [Word::ZERO; 10];
        for p in 0..5u64 {
            words[2 * p as usize] = w(&format!("24{:04}0000", 100 + p));
            words[2 * p as usize + 1] = w(&format!("{}", 1000 + p));
        }
        words[3] = w("-7");
        let out = punch(&words);
        let card = out.card.unwrap();
        assert!(card.to_text().starts_with("  +       01000000001000"));
        let r = read(&card);
        assert!(r.load_card);
        assert_eq!(r.words[0], w("2401001903"));
        assert_eq!(r.words[3], w("-7"));
        assert_eq!(r.words[8], w("2401041901"));
        assert_eq!(r.words[9], w("1004"));
        assert_eq!(
            out.print_line.unwrap(),
            "0100  00 0000 1000   0101  00 0000 0007-  0102  00 0000 1002   "
        );
    }

    #[test]
    fn transfer_and_fallback() {
        let mut text = "  +       010D".to_string();
        text.push_str("0000000001");
        let r = read(&Card::from_text(&text));
        assert_eq!(r.words[0], w("2401040104"));
        let r = read(&Card::from_text("0000000012"));
        assert!(!r.load_card);
        assert_eq!(r.words[0], w("12"));
    }
}
