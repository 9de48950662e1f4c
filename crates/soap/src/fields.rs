//! The fields of a SOAP source card under SIMH's SOAP wiring (SOAP.md §2.3) and the
//! classification of address fields (§4).

use crate::chars::{alpha_word, code_of, shown_char, word_chars, word_field, CardImage};

/// First column of each field (1-based), for diagnostics.
pub mod col {
    /// Card type.
    pub const TYPE: usize = 41;
    /// Sign.
    pub const SIGN: usize = 42;
    /// Location field.
    pub const L: usize = 43;
    /// Operation field.
    pub const OP: usize = 48;
    /// Data address field.
    pub const D: usize = 51;
    /// Instruction address field.
    pub const I: usize = 57;
}

/// A source card split into SOAP's fields (characters normalised, upper case).
#[derive(Debug, Clone)]
pub struct SourceCard {
    /// The card image.
    pub image: CardImage,
    /// Card type digit (column 41; blank or non-digit = 0).
    pub card_type: u8,
    /// Column 42 is `-`.
    pub negative: bool,
    /// Location field, columns 43–47.
    pub l: [u8; 5],
    /// Operation field, columns 48–50.
    pub op: [u8; 3],
    /// Data address, columns 51–55.
    pub d: [u8; 5],
    /// D tag, column 56.
    pub d_tag: u8,
    /// Instruction address, columns 57–61.
    pub i: [u8; 5],
    /// I tag, column 62.
    pub i_tag: u8,
}

impl SourceCard {
    /// Splits a card into fields, from the ten words the SOAP wiring reads (SOAP.md §2.3).
    pub fn parse(image: &CardImage) -> SourceCard {
        let (w4, _) = image.word(4);
        let op = word_chars(w4 / 10_000);
        let (w10, _) = image.word(10);
        SourceCard {
            card_type: ((w10 / 100) % 10) as u8,
            negative: w10 % 10 == 8,
            l: word_field(image, 1),
            op: [op[2], op[3], op[4]],
            d: word_field(image, 2),
            d_tag: word_chars((w4 / 100) % 100)[4],
            i: word_field(image, 3),
            i_tag: word_chars(w4 % 100)[4],
            image: image.clone(),
        }
    }

    /// Columns 43–72 as SOAP echoes them (upper case, code 49 as `-`).
    pub fn echo(&self) -> [u8; 30] {
        let (r1, r2) = (word_field(&self.image, 5), word_field(&self.image, 6));
        let parts: [&[u8]; 7] = [
            &self.l,
            &self.op,
            &self.d,
            &[self.d_tag],
            &self.i,
            &[self.i_tag],
            &[r1, r2].concat(),
        ];
        let all: Vec<u8> = parts.concat();
        std::array::from_fn(|k| shown_char(all[k]))
    }

    /// Columns 41–72 (upper case) for the host listing.
    pub fn source_columns(&self) -> String {
        let t = if self.card_type == 0 {
            shown_char(self.image.col(col::TYPE))
        } else {
            b'0' + self.card_type
        };
        let mut s = String::with_capacity(32);
        s.push(t as char);
        s.push(shown_char(self.image.col(col::SIGN)) as char);
        s.extend(self.echo().iter().map(|&c| c as char));
        s
    }
}

/// The "numeric part" of a 5-character field (§2.3): its last four columns as a number, or
/// 9999 unless all four are digits.
pub fn numeric(field: &[u8; 5]) -> i64 {
    let tail = &field[1..];
    if tail.iter().all(u8::is_ascii_digit) {
        tail.iter().fold(0i64, |n, &c| n * 10 + i64::from(c - b'0'))
    } else {
        9999
    }
}

/// The tag value of a tag character: the units digit of its 650 code (§4.4).
pub fn tag_value(c: u8) -> i64 {
    (code_of(c) % 10) as i64
}

/// How SOAP reads a L, D or I field (§4.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AddrField {
    /// All five columns blank.
    Blank,
    /// First column blank: the numeric part.
    Absolute(i64),
    /// A letter followed by four digits.
    Regional {
        /// The region letter (upper case).
        letter: u8,
        /// The number n (origin + n − 1).
        n: i64,
    },
    /// Anything else: a symbol, as its (headed) alphabetic word.
    Symbol(u64),
}

/// True for the characters SOAP counts as letters (codes 61–89).
pub fn is_letter(c: u8) -> bool {
    c.is_ascii_uppercase()
}

/// The symbol word of a field, headed with `heading` if its 5th character is blank (§4.2).
pub fn symbol_word(field: &[u8; 5], heading: Option<u8>) -> u64 {
    let mut w = alpha_word(field);
    if let Some(h) = heading {
        if field[4] == b' ' {
            w += code_of(h);
        }
    }
    w
}

/// Classifies an address field.
pub fn classify(field: &[u8; 5], heading: Option<u8>) -> AddrField {
    if field.iter().all(|&c| c == b' ') {
        AddrField::Blank
    } else if field[0] == b' ' {
        AddrField::Absolute(numeric(field))
    } else if is_letter(field[0]) && field[1..].iter().all(u8::is_ascii_digit) {
        AddrField::Regional {
            letter: field[0],
            n: numeric(field),
        }
    } else {
        AddrField::Symbol(symbol_word(field, heading))
    }
}

/// Range class of an address value (§4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Class {
    /// 0000–1999.
    Drum,
    /// 8000–8003, 8005–8007.
    X800,
    /// 9000–9059.
    Core,
    /// Everything else.
    Other,
}

/// The range class of a value.
pub fn class_of(v: i64) -> Class {
    match v {
        0..=1999 => Class::Drum,
        8000..=8003 | 8005..=8007 => Class::X800,
        9000..=9059 => Class::Core,
        _ => Class::Other,
    }
}

/// The 800X equivalent of address `v` at optimum position `p` (§8.3).
pub fn x800_equivalent(v: i64, p: i64) -> i64 {
    let odd = p % 2 == 1;
    if (odd && v == 8002) || (!odd && v == 8003) {
        p + 1
    } else {
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chars::CardImage;

    fn f(s: &str) -> [u8; 5] {
        let mut a = [b' '; 5];
        a.copy_from_slice(s.as_bytes());
        a
    }

    #[test]
    fn numeric_parts() {
        assert_eq!(numeric(&f(" 0027")), 27);
        assert_eq!(numeric(&f(" 27  ")), 9999);
        assert_eq!(numeric(&f(" 100 ")), 9999);
        assert_eq!(numeric(&f("  12 ")), 9999);
        assert_eq!(numeric(&f("P0027")), 27);
    }

    #[test]
    fn classification() {
        assert_eq!(classify(&f("     "), None), AddrField::Blank);
        assert_eq!(classify(&f(" 8002"), None), AddrField::Absolute(8002));
        assert_eq!(classify(&f(" 100 "), None), AddrField::Absolute(9999));
        assert_eq!(
            classify(&f("P0001"), None),
            AddrField::Regional { letter: b'P', n: 1 }
        );
        assert_eq!(classify(&f("8002 "), None), AddrField::Symbol(9890909200));
        assert_eq!(classify(&f("01000"), None), AddrField::Symbol(9091909090));
        assert_eq!(classify(&f("A.B  "), None), AddrField::Symbol(6118620000));
        assert_eq!(
            classify(&f("P0001"), Some(b'X')),
            classify(&f("P0001"), None)
        );
    }

    #[test]
    fn heading() {
        assert_eq!(symbol_word(&f("A    "), Some(b'X')), 6100000087);
        assert_eq!(symbol_word(&f("ABCDE"), Some(b'X')), 6162636465);
        assert_eq!(symbol_word(&f("A    "), None), 6100000000);
    }

    #[test]
    fn classes_and_800x() {
        assert_eq!(class_of(1999), Class::Drum);
        assert_eq!(class_of(8004), Class::Other);
        assert_eq!(class_of(8007), Class::X800);
        assert_eq!(class_of(9059), Class::Core);
        assert_eq!(class_of(9060), Class::Other);
        assert_eq!(class_of(2000), Class::Other);
        assert_eq!(x800_equivalent(8002, 43), 44);
        assert_eq!(x800_equivalent(8002, 14), 14);
        assert_eq!(x800_equivalent(8003, 30), 31);
        assert_eq!(x800_equivalent(8001, 31), 31);
    }

    #[test]
    fn tags() {
        assert_eq!(tag_value(b'A'), 1);
        assert_eq!(tag_value(b'B'), 2);
        assert_eq!(tag_value(b'C'), 3);
        assert_eq!(tag_value(b'J'), 1);
        assert_eq!(tag_value(b'1'), 1);
        assert_eq!(tag_value(b' '), 0);
    }

    #[test]
    fn parse_card() {
        let img = CardImage::new(
            cards::Card::from_text(
                "                                         -neg   00 0000  0006 remark",
            ),
            1,
        );
        let c = SourceCard::parse(&img);
        assert!(c.negative);
        assert_eq!(&c.l, b"NEG  ");
        assert_eq!(&c.op, b" 00");
        assert_eq!(&c.i, b" 0006");
        assert_eq!(&c.echo()[20..], b"REMARK    ");
    }
}
