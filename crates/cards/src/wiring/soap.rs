//! The SOAP and SOAPA wirings (MACHINE.md §5.4, SOAP.md §2.3 and §12): SOAP II source cards in,
//! SOAP II output cards and the 407 assembly listing out.
//!
//! A type-5 card (the comment card of the SOAP II that IT patches, kit `it/soapII_patch.dck`)
//! is punched by its flags like any other card but printed as a comment, `5`, 14 blanks and
//! the card text, as the reference simulator's panel does for types 1 and 5.

use super::columns::{alpha, num_field};
use super::eightword::{five_locations, high_punch_zone, word_text, Zone};
use crate::card::Card;
use crate::code650::{code_to_char, word_codes};
use crate::{digit, field, word};
use biquinary::Word;

use super::PunchOut;

/// The SOAP read of a source card (col 41 type, 42 sign, 43–47 L, 48–50 op, 51–55 D, 56 D tag,
/// 57–61 I, 62 I tag, 63–72 remarks). SOAPA adds 999 000 000 to word 10.
pub fn read(card: &Card, soapa: bool) -> [Word; 10] {
    let t = match card.char_at(41) {
        c @ '0'..='9' => c as u64 - '0' as u64,
        _ => 0,
    };
    let negative = super::columns::panel_char(card, 42) == '-';
    let w10 = 100 * t + if t != 0 { 80 } else { 0 } + if negative { 8 } else { 0 };
    let op_tags = alpha(card, 48, 50) * 10_000 + alpha(card, 56, 56) * 100 + alpha(card, 62, 62);
    let v = [
        alpha(card, 43, 47),
        alpha(card, 51, 55),
        alpha(card, 57, 61),
        op_tags,
        alpha(card, 63, 67),
        alpha(card, 68, 72),
        num_field(card, 44, 47, false),
        num_field(card, 52, 55, false),
        num_field(card, 58, 61, false),
        w10 + if soapa { 999_000_000 } else { 0 },
    ];
    v.map(|m| word(false, m))
}

/// The control flags of punch word 10 (digit k = 8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Flags(Word);

impl Flags {
    fn on(self, k: u8) -> bool {
        digit(&self.0, k) == 8
    }
    /// Digit 10: the card has a non-blank type.
    pub fn typed(self) -> bool {
        self.on(10)
    }
    /// Digit 9: negative (column 42 was `-`).
    pub fn negative(self) -> bool {
        self.on(9)
    }
    /// Digit 8: bypassed EQU/SYN.
    pub fn bypass(self) -> bool {
        self.on(8)
    }
    /// Digit 7: "punch A", a non-generating card.
    pub fn punch_a(self) -> bool {
        self.on(7)
    }
    /// Digit 6: "punch B", an availability (or 5-per-card) card.
    pub fn punch_b(self) -> bool {
        self.on(6)
    }
    /// Digit 5: 800X location (word only loaded into the distributor).
    pub fn loc_800x(self) -> bool {
        self.on(5)
    }
    /// Digit 4: BLANK L.
    pub fn blank_l(self) -> bool {
        self.on(4)
    }
    /// Digit 3: BLANK D.
    pub fn blank_d(self) -> bool {
        self.on(3)
    }
    /// Digit 2: BLANK I.
    pub fn blank_i(self) -> bool {
        self.on(2)
    }
    /// Digit 1: BLANK OP.
    pub fn blank_op(self) -> bool {
        self.on(1)
    }
}

/// The SOAP punch (SOAPA: availability/5-per-card cards with w1 starting `01` print as 8 words).
pub fn punch(words: &[Word; 10], soapa: bool) -> PunchOut {
    let flags = Flags(words[9]);
    if flags.punch_b() {
        return punch_table(words, soapa && field(&words[0], 10, 9) == 1);
    }
    let src = Source::of(words, flags);
    let mut card = Card::BLANK;
    card.put_text(41, &src.card_text());
    card.put_text(17, &format!("{:04}", field(&words[8], 4, 1)));
    if src.type_char == '1' {
        card.put_text(1, "0?0000800?");
        return PunchOut::printed(card, src.comment_line());
    }
    if flags.punch_a() || src.type_char == '2' {
        card.put_text(1, "0?0000800?");
        if src.type_char == '5' {
            return PunchOut::printed(card, src.comment_line());
        }
        let mut line = src.listing_part();
        if flags.bypass() {
            line.push_str("    BYPASS");
        }
        return PunchOut::printed(card, line);
    }
    let location = field(&words[7], 8, 5);
    let head = if flags.loc_800x() {
        "6I1954800?"
    } else {
        "6I1954195C"
    };
    card.put_text(1, head);
    card.put_text(21, &format!("24{location:04}800?"));
    let zone = if flags.negative() { Zone::X } else { Zone::Y };
    card.put_text(31, &word_text(&words[6], zone));
    if src.type_char == '5' {
        return PunchOut::printed(card, src.comment_line());
    }
    PunchOut::printed(card, generating_line(&src, &words[6], location, flags))
}

/// The source fields carried by punch words 1–6.
struct Source {
    type_char: char,
    sign: char,
    /// L(5) OP(3) D(5) Dtag(1) I(5) Itag(1) remarks(10), upper case.
    text: String,
}

impl Source {
    fn of(words: &[Word; 10], flags: Flags) -> Source {
        let codes = |w: &Word| word_codes(w).to_vec();
        let op = word_codes(&words[3]);
        let mut all = codes(&words[0]);
        all.extend_from_slice(&op[..3]);
        all.extend(codes(&words[1]));
        all.push(op[3]);
        all.extend(codes(&words[2]));
        all.push(op[4]);
        all.extend(codes(&words[4]));
        all.extend(codes(&words[5]));
        Source {
            // The type digit as SIMH punches and prints it: blank for type 0 (SOAPA marks
            // typed cards in the flags word without a type digit).
            type_char: match digit(&words[7], 1) {
                0 => ' ',
                t => (b'0' + t) as char,
            },
            sign: if flags.negative() { '-' } else { ' ' },
            text: all
                .into_iter()
                .map(|c| code_to_char(c).unwrap_or('~'))
                .collect(),
        }
    }

    fn part(&self, from: usize, len: usize) -> &str {
        &self.text[from..from + len]
    }

    /// Columns 41–72 of the card: letters in lower case.
    fn card_text(&self) -> String {
        format!(
            "{}{}{}",
            self.type_char,
            self.sign,
            self.text.to_ascii_lowercase()
        )
    }

    /// The type (`1` for SOAP II comments, `5` for the comments of the SOAP that IT patches),
    /// 14 blanks, card columns 43–72.
    fn comment_line(&self) -> String {
        format!("{}{:14}{}", self.type_char, "", self.text)
    }

    /// Print columns 1–45: type, L, sign, OP, D, D tag, I, I tag, remarks.
    fn listing_part(&self) -> String {
        format!(
            "{}{}  {} {}   {}{}  {}{}     {}",
            self.type_char,
            self.part(0, 5),
            self.sign,
            self.part(5, 3),
            self.part(8, 5),
            self.part(13, 1),
            self.part(14, 5),
            self.part(19, 1),
            self.part(20, 10),
        )
    }
}

/// The 72-column listing line of a generating card plus the first BLANK message.
fn generating_line(src: &Source, w: &Word, location: u64, flags: Flags) -> String {
    let blank_or = |blank: bool, s: String| {
        if blank {
            " ".repeat(s.len())
        } else {
            s
        }
    };
    let mut line = src.listing_part();
    line.push_str(&format!(
        "    {}  {} {}  {}  {} ",
        blank_or(flags.blank_l(), format!("{location:04}")),
        src.sign,
        blank_or(flags.blank_op(), format!("{:02}", field(w, 10, 9))),
        blank_or(flags.blank_d(), format!("{:04}", field(w, 8, 5))),
        blank_or(flags.blank_i(), format!("{:04}", field(w, 4, 1))),
    ));
    let message = [
        (flags.blank_l(), "BLANK L"),
        (flags.blank_op(), "BLANK OP"),
        (flags.blank_d(), "BLANK D"),
        (flags.blank_i(), "BLANK I"),
    ]
    .into_iter()
    .find(|(on, _)| *on);
    if let Some((_, m)) = message {
        line.push_str(m);
    }
    line
}

/// "Punch B": words 1–8, each 12-punched on its units digit (11-punched when negative). Printed
/// as the availability table (4 × first address, word, last address) or, for a SOAPA
/// 5-per-card card, as `01 AAAA NNNN`, the five instructions (`NNNNNNNNNN` and their sign or a
/// blank) and their five locations.
fn punch_table(words: &[Word; 10], five_per_card: bool) -> PunchOut {
    let mut card = Card::BLANK;
    for (k, w) in words.iter().take(8).enumerate() {
        card.put_text(10 * k + 1, &word_text(w, high_punch_zone(w)));
    }
    let line = if five_per_card {
        let mut line = format!(
            "01 {:04} {:04} ",
            field(&words[0], 8, 5),
            field(&words[0], 4, 1)
        );
        for w in &words[1..6] {
            let sign = if w.is_negative() { '-' } else { ' ' };
            line.push_str(&format!("{:010}{sign}", field(w, 10, 1)));
        }
        line.push(' ');
        line.push_str(&five_locations(&words[6], &words[7]));
        line
    } else {
        (0..4)
            .map(|g| {
                let (a, b) = (&words[2 * g], &words[2 * g + 1]);
                format!(
                    "{:04}  {:010}  {:04}     ",
                    field(a, 8, 5),
                    field(b, 10, 1),
                    field(a, 4, 1)
                )
            })
            .collect()
    };
    PunchOut::printed(card, line)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn reads_the_fields() {
        let card =
            Card::from_text("                                          setx rauone   stx   set x");
        let r = read(&card, false);
        assert_eq!(r[0], w("8265838700"));
        assert_eq!(r[1], w("7675650000"));
        assert_eq!(r[2], w("8283870000"));
        assert_eq!(r[3], w("7961840000"));
        assert_eq!(r[4], w("8265830087"));
        assert_eq!(r[5], Word::ZERO);
        assert_eq!(r[6], w("9999"));
        assert_eq!(r[7], w("9999"));
        assert_eq!(r[8], w("9999"));
        assert_eq!(r[9], Word::ZERO);
    }

    #[test]
    fn numeric_fields_type_and_sign() {
        let mut text = " ".repeat(40);
        text.push_str("1- 0050alo 0101x 27  y");
        let r = read(&Card::from_text(&text), false);
        assert_eq!(r[6], w("50"));
        assert_eq!(r[7], w("101"));
        assert_eq!(r[8], w("9999"));
        assert_eq!(r[9], w("188"));
        assert_eq!(r[3], w("6173768788"));
        let r = read(&Card::from_text(&text), true);
        assert_eq!(r[9], w("999000188"));
    }

    fn punch_words(src: &str, w7: &str, w8: &str, w9: &str, w10: &str) -> [Word; 10] {
        let mut text = " ".repeat(40);
        text.push_str(src);
        let mut words = read(&Card::from_text(&text), false);
        words[6] = w(w7);
        words[7] = w(w8);
        words[8] = w(w9);
        words[9] = w(w10);
        words
    }

    #[test]
    fn generating_card_of_the_spec() {
        let words = punch_words(
            "  setx rauone   stx   set x",
            "6000070011",
            "40000",
            "16",
            "0",
        );
        let out = punch(&words, false);
        assert_eq!(
            out.card.unwrap().to_text(),
            "6I1954195C      0016240004800?600007001A  setx rauone   stx   set x"
        );
        assert_eq!(
            out.print_line.unwrap(),
            " SETX     RAU   ONE     STX        SET X         0004    60  0007  0011 "
        );
    }

    #[test]
    fn negative_and_comment() {
        let words = punch_words(" -neg   00 0000  0006", "6", "500000", "38", "0800000000");
        let out = punch(&words, false);
        assert_eq!(
            out.card.unwrap().to_text(),
            "6I1954195C      0038240050800?000000000O -neg   00 0000  0006"
        );
        let words = punch_words("1", "0", "1", "1", "8000000000");
        let out = punch(&words, false);
        assert_eq!(
            out.card.unwrap().to_text(),
            "0?0000800?      0001                    1"
        );
        assert_eq!(out.print_line.unwrap(), format!("1{}", " ".repeat(44)));
    }

    #[test]
    fn blank_fields_and_bypass() {
        let words = punch_words(
            "       xyz 0200       illegal op",
            "6002000055",
            "50000",
            "3",
            "8",
        );
        let out = punch(&words, false);
        assert!(out
            .print_line
            .unwrap()
            .ends_with("0005        0200  0055 BLANK OP"));
        let words = punch_words("       equbad   undef bypass", "0", "0", "18", "88000000");
        let out = punch(&words, false);
        assert_eq!(
            out.print_line.unwrap(),
            "          EQU   BAD     UNDEF      BYPASS        BYPASS"
        );
    }

    #[test]
    fn availability_card() {
        let mut words = [Word::ZERO; 10];
        for g in 0..4u64 {
            words[2 * g as usize] = w(&format!("{}", 500 * g * 10_000 + 500 * g + 450));
            words[2 * g as usize + 1] = w("1111111111");
        }
        words[1] = w("0001111111");
        words[9] = w("800000");
        let out = punch(&words, false);
        assert_eq!(
            out.card.unwrap().to_text(),
            "000000045?000111111A000500095?111111111A001000145?111111111A001500195?111111111A"
        );
        assert_eq!(
            out.print_line.unwrap(),
            "0000  0001111111  0450     0500  1111111111  0950     1000  1111111111  1450     1500  1111111111  1950     "
        );
    }
}
