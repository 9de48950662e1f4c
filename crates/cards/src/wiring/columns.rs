//! Column decoders shared by the wirings: the 8WORD numeric rule per column (MACHINE.md §5.2),
//! alphabetic fields in the two-digit code, and decimal fields.

use crate::card::Card;
use crate::{code026, code650};

/// One column read numerically.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct Numeric {
    /// The digit (0 for anything that is not a digit).
    pub digit: u8,
    /// A 12 (Y) punch over the digit.
    pub y: bool,
    /// An 11 (X) punch over the digit.
    pub x: bool,
}

/// The 8WORD rule for one column (1-based): digits with or without a 12 or 11 zone (`?` and
/// `&` are a 12-punched 0, `!` an 11-punched 0); anything else is a blank (digit 0, no zones).
/// The quirks of columns 1 (`+` = 12-punched 0) and 10 (bare `-`) are applied by the 8WORD
/// reader, not here.
pub fn numeric_column(card: &Card, col: usize) -> Numeric {
    let c = card.char_at(col);
    let n = |digit: u8, y: bool, x: bool| Numeric { digit, y, x };
    match c {
        '0'..='9' => n(c as u8 - b'0', false, false),
        'A'..='I' => n(c as u8 - b'A' + 1, true, false),
        'J'..='R' => n(c as u8 - b'J' + 1, false, true),
        '?' | '&' => n(0, true, false),
        '!' => n(0, false, true),
        _ => Numeric::default(),
    }
}

/// The codes of columns `c1..=c2` (1-based) packed into the low digits of a number, first
/// column highest (5 columns fill a word): each [`panel_char`] upper-cased, so the 4-8 punch
/// reads as `-` (30), as in the reference simulator.
pub fn alpha(card: &Card, c1: usize, c2: usize) -> u64 {
    (c1..=c2).fold(0u64, |a, col| {
        let c = panel_char(card, col).to_ascii_uppercase();
        a * 100 + code650::char_to_code(c).unwrap_or(0) as u64
    })
}

/// The character an alphabetic panel sees in column `col` (1-based): the panel character
/// ([`code026::panel_char`]; the 4-8 punch is `-`), kept as it is (lowercase stays lowercase)
/// when its upper case is in the 650 set, otherwise a blank.
pub fn panel_char(card: &Card, col: usize) -> char {
    let c = code026::panel_char(card.column(col).unwrap_or(0));
    if code650::char_to_code(c.to_ascii_uppercase()).is_some() {
        c
    } else {
        ' '
    }
}

/// The decimal number in columns `c1..=c2` (as [`panel_char`] sees them): plain digits only;
/// any other character makes the whole field all 9s — except a blank, which counts as 0 when
/// `blank_zero` (the "num_blank=0" fields). A character outside the 650 set is a blank.
pub fn num_field(card: &Card, c1: usize, c2: usize, blank_zero: bool) -> u64 {
    let mut v = 0u64;
    for col in c1..=c2 {
        let d = match panel_char(card, col) {
            c @ '0'..='9' => c as u64 - '0' as u64,
            ' ' if blank_zero => 0,
            _ => return 10u64.pow((c2 - c1 + 1) as u32) - 1,
        };
        v = v * 10 + d;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numeric_rule() {
        let c = Card::from_text("1A?&!Ja+-x");
        let got: Vec<_> = (1..=10).map(|i| numeric_column(&c, i)).collect();
        let n = |digit, y, x| Numeric { digit, y, x };
        assert_eq!(
            got,
            vec![
                n(1, false, false),
                n(1, true, false),
                n(0, true, false),
                n(0, true, false),
                n(0, false, true),
                n(1, false, true),
                n(0, false, false),
                n(0, false, false),
                n(0, false, false),
                n(0, false, false),
            ]
        );
    }

    #[test]
    fn alpha_and_num() {
        let c = Card::from_text("setx 0027 27");
        assert_eq!(alpha(&c, 1, 5), 8265838700);
        assert_eq!(alpha(&c, 1, 3), 826583);
        assert_eq!(num_field(&c, 6, 9, false), 27);
        assert_eq!(num_field(&c, 10, 13, false), 9999);
        assert_eq!(num_field(&c, 10, 13, true), 270);
        let c = Card::from_text("1a2 ?&4");
        assert_eq!(num_field(&c, 1, 3, true), 999, "a letter is not a blank");
        assert_eq!(
            num_field(&c, 4, 7, true),
            4,
            "characters outside the 650 set are blanks"
        );
        assert_eq!(panel_char(&c, 2), 'a');
        assert_eq!(panel_char(&c, 5), ' ');
        assert_eq!(panel_char(&Card::from_text("'@"), 2), '-');
    }
}
