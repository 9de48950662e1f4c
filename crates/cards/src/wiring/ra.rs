//! The RA wiring (Lockheed regional assembler, MACHINE.md §5.4): regional instruction cards and
//! five-field load cards in, five-field cards out. RA decodes load cards itself.
//!
//! Neither a five-field card nor a regional instruction card is a load card: the read
//! instruction continues at its IA (a five-field deck is read by `RD 1901 1901`-style loops whose
//! IA executes the `STD` words just read). Only an ordinary card with a 12-punched digit, read by
//! the 8WORD rule, is a load card. This is what the reference simulator's RA panel does
//! (`decode_ra_wiring` in SIMH's `i650_cdr.c` returns "load card" only for that last case); the
//! kit's Regional Assembler run depends on it.
//!
//! The print line (SIMH's `encode_ra_wiring`): two blanks, then for each of the first three
//! pairs the address, two blanks, `NN NNNN NNNN` with the sign (blank or `-`) and four blanks; a
//! second or third pair whose address and word are both zero is printed as 23 blanks.

use super::eightword::{print_word, word_text};
use super::Numeric;
use super::{PunchOut, ReadOut};
use crate::card::Card;
use crate::{field, word};
use biquinary::Word;

/// A column with its zones taken as the RA and FDS panels do: the character upper-cased (so a
/// lowercase `g` counts as `G`), then `?`, `&` (12-0) and `+` are a 12-punched 0, `!` and `-` an
/// 11-punched 0, `A`–`I` 12-punched 1–9, `J`–`R` 11-punched 1–9, digits themselves, and every
/// other character 0 without zones.
pub fn zoned(card: &Card, col: usize) -> Numeric {
    let n = |digit: u8, y: bool, x: bool| Numeric { digit, y, x };
    let c = crate::code026::panel_char(card.column(col).unwrap_or(0));
    match c.to_ascii_uppercase() {
        '?' | '+' => n(0, true, false),
        '!' | '-' => n(0, false, true),
        c @ 'A'..='I' => n(c as u8 - b'A' + 1, true, false),
        c @ 'J'..='R' => n(c as u8 - b'J' + 1, false, true),
        c @ '1'..='9' => n(c as u8 - b'0', false, false),
        _ => Numeric::default(),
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
        return ReadOut::plain(words);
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
    w[3] = word(false, digits(card, 17, 18) * 100_000_000);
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

/// RA punch: `  +` in cols 1–3, then the five (address, word) pairs of w1/w2 … w9/w10 (a
/// negative word 11-punched over its units digit; −0 is punched as 0, as the reference's panel
/// does). Printed: two blanks, then each of the first three pairs as the address, two blanks,
/// `NN NNNN NNNN` and its sign, four blanks; an all-zero second or third pair prints as blanks.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    let mut card = Card::BLANK;
    card.put_text(3, "+");
    let mut line = String::from("  ");
    for (p, &(a, wcol)) in PAIRS.iter().enumerate() {
        let (addr, w) = (field(&words[2 * p], 8, 5), &words[2 * p + 1]);
        let negative = w.is_negative() && !w.is_zero();
        card.put_text(a, &format!("{addr:04}"));
        let zone = if negative {
            super::eightword::Zone::X
        } else {
            super::eightword::Zone::None
        };
        card.put_text(wcol, &word_text(w, zone));
        if p == 0 || (p < 3 && (addr != 0 || !w.is_zero())) {
            let sign = if negative { '-' } else { ' ' };
            line.push_str(&format!("{addr:04}  {}{sign}    ", print_word(w)));
        } else if p < 3 {
            line.push_str(&" ".repeat(23));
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
        assert!(!r.load_card, "a five-field card continues at the read's IA");
        assert_eq!(r.words[0], w("2401001903"));
        assert_eq!(r.words[3], w("-7"));
        assert_eq!(r.words[8], w("2401041901"));
        assert_eq!(r.words[9], w("1004"));
        assert_eq!(
            out.print_line.unwrap(),
            "  0100  00 0000 1000     0101  00 0000 0007-    0102  00 0000 1002     "
        );
        words[2] = Word::ZERO;
        words[3] = Word::MINUS_ZERO;
        let out = punch(&words);
        let line = out.print_line.unwrap();
        assert_eq!(&line[25..48], &" ".repeat(23), "{line:?}");
        assert!(out.card.unwrap().to_text().contains("00000000000102"));
    }

    #[test]
    fn lowercase_letters_count_as_capitals() {
        let r = read(&Card::from_text("          a2010065b30100b40200"));
        assert_eq!(r.words[0], w("1201000000"));
        assert_eq!(r.words[1], w("2301000000"));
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
