//! The cards SOAP II punches and the 407 print lines SIMH writes for them (SOAP.md §12).

use crate::chars::zoned_word;
use crate::fields::SourceCard;

/// Error flags of a generating card (§12.2: the first that applies is printed).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct Flags {
    /// BLANK L.
    pub blank_l: bool,
    /// BLANK OP.
    pub blank_op: bool,
    /// BLANK D.
    pub blank_d: bool,
    /// BLANK I.
    pub blank_i: bool,
}

impl Flags {
    /// The printed message, if any.
    pub fn message(&self) -> Option<&'static str> {
        if self.blank_l {
            Some("BLANK L")
        } else if self.blank_op {
            Some("BLANK OP")
        } else if self.blank_d {
            Some("BLANK D")
        } else if self.blank_i {
            Some("BLANK I")
        } else {
            None
        }
    }
}

/// What SOAP echoes of a source card in columns 41–72 of its output.
#[derive(Debug, Clone)]
pub struct Echo {
    /// Type digit (0 = blank).
    pub card_type: u8,
    /// Sign column.
    pub negative: bool,
    /// Columns 43–72, upper case.
    pub text: [u8; 30],
}

impl Echo {
    /// The echo of a source card (`alf_soap2`: replace a blank I by `SOAP2`).
    pub fn of(card: &SourceCard, alf_soap2: bool) -> Echo {
        let mut text = card.echo();
        if alf_soap2 {
            text[14..19].copy_from_slice(b"SOAP2");
        }
        Echo {
            card_type: card.card_type,
            negative: card.negative,
            text,
        }
    }

    fn type_char(&self) -> char {
        if self.card_type == 0 {
            ' '
        } else {
            (b'0' + self.card_type) as char
        }
    }

    fn sign_char(&self) -> char {
        if self.negative {
            '-'
        } else {
            ' '
        }
    }

    /// Columns 41–72 as punched (lower case).
    fn punched(&self) -> String {
        let mut s = String::with_capacity(32);
        s.push(self.type_char());
        s.push(self.sign_char());
        s.extend(self.text.iter().map(|&c| c.to_ascii_lowercase() as char));
        s
    }

    fn part(&self, from: usize, to: usize) -> &str {
        std::str::from_utf8(&self.text[from - 43..to - 42]).unwrap_or("")
    }

    /// Print columns 1–45: type, L, sign, OP, D, D tag, I, I tag, remarks.
    pub fn print_source(&self) -> String {
        format!(
            "{}{}  {} {}   {}{}  {}{}     {}",
            self.type_char(),
            self.part(43, 47),
            self.sign_char(),
            self.part(48, 50),
            self.part(51, 55),
            self.part(56, 56),
            self.part(57, 61),
            self.part(62, 62),
            self.part(63, 72),
        )
    }

    /// Print line of a comment card: type, 14 blanks, columns 43–72.
    pub fn print_comment(&self) -> String {
        format!("{}              {}", self.type_char(), self.part(43, 72))
    }
}

fn trim_end(mut s: String) -> String {
    let n = s.trim_end_matches(' ').len();
    s.truncate(n);
    s
}

/// A generating (1-word load) card, §12.1a.
pub fn punch_generating(card_no: u32, loc: i64, word: u64, x800: bool, echo: &Echo) -> String {
    let head = if x800 { "6I1954800?" } else { "6I1954195C" };
    trim_end(format!(
        "{head}      {card_no:04}24{loc:04}800?{}{}",
        zoned_word(word, echo.negative),
        echo.punched()
    ))
}

/// A non-generating card, §12.1b.
pub fn punch_non_generating(card_no: u32, echo: &Echo) -> String {
    trim_end(format!(
        "0?0000800?      {card_no:04}{:20}{}",
        "",
        echo.punched()
    ))
}

/// The assembled part of a generating card's print line, columns 46–72 and the message.
pub struct Assembled {
    /// Location (printed unless BLANK L).
    pub loc: i64,
    /// The assembled word.
    pub word: u64,
    /// Error flags.
    pub flags: Flags,
}

/// The print line of a generating card, §12.2.
pub fn print_generating(echo: &Echo, a: &Assembled) -> String {
    use std::fmt::Write as _;
    let f = &a.flags;
    let mut s = echo.print_source();
    s.reserve(36);
    let field = |s: &mut String, blank: bool, v: u64, width: usize, gap: &str| {
        if blank {
            s.push_str(&"    "[..width]);
        } else {
            let _ = write!(s, "{v:0width$}");
        }
        s.push_str(gap);
    };
    s.push_str("    ");
    field(&mut s, f.blank_l, a.loc as u64, 4, "  ");
    s.push(echo.sign_char());
    s.push(' ');
    field(&mut s, f.blank_op, a.word / 100_000_000, 2, "  ");
    field(&mut s, f.blank_d, (a.word / 10_000) % 10_000, 4, "  ");
    field(&mut s, f.blank_i, a.word % 10_000, 4, " ");
    if let Some(m) = f.message() {
        s.push_str(m);
    }
    s
}

/// The print line of a bypassed EQU/SYN.
pub fn print_bypass(echo: &Echo) -> String {
    format!("{}    BYPASS", echo.print_source())
}

/// An availability card for position `p` (§12.1c): punched and printed forms.
pub fn availability_card(p: usize, words: [u64; 4]) -> (String, String) {
    let mut punch = String::with_capacity(80);
    let mut print = String::with_capacity(108);
    for (g, w) in words.iter().enumerate() {
        let first = 500 * g + p;
        let last = first + 450;
        punch.push_str(&zoned_word((first * 10_000 + last) as u64, false));
        punch.push_str(&zoned_word(*w, false));
        print.push_str(&format!("{first:04}  {w:010}  {last:04}     "));
    }
    (punch, print)
}
