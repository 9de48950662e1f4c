//! Card images and character codes, as SIMH's card reader and SOAP wiring see them.
//!
//! * text line -> 80 columns (TAB, CR, NUL, padding, `~` end-of-file cards), SOAP.md §2.1;
//! * the normalisation of characters through the IBM 026 punch code and back (lower case is read
//!   as upper case, `%` -> `(`, `'`/`@` -> `-`, characters outside the 650 set -> blank);
//! * the "load card" test (a 12-punch over a digit anywhere, §2.2) and the 8WORD decoding of such
//!   a card (MACHINE.md §5.2);
//! * the 650 two-digit alphabetic code (§3).
//!
//! This module is private on purpose: the workspace's `cards` crate will provide the same
//! services; the integrator may de-duplicate later.

/// Number of columns on a card.
pub const COLUMNS: usize = 80;

/// One card as read from a text deck: the raw column bytes (after TAB expansion) and its line
/// number in the source text (1-based).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CardImage {
    /// The raw characters of columns 1–80 (index 0 = column 1), blank padded.
    pub raw: [u8; COLUMNS],
    /// Line number in the source text (1-based).
    pub line: usize,
}

impl CardImage {
    /// The normalised character (upper case, §2.1) of a 1-based column.
    pub fn col(&self, col: usize) -> u8 {
        normalise(self.raw[col - 1])
    }

    /// Normalised characters of columns `from..=to` (1-based).
    pub fn cols(&self, from: usize, to: usize) -> Vec<u8> {
        (from..=to).map(|c| self.col(c)).collect()
    }

    /// Normalised characters of the `N` columns starting at 1-based column `from`.
    pub fn field<const N: usize>(&self, from: usize) -> [u8; N] {
        std::array::from_fn(|i| normalise(self.raw[from - 1 + i]))
    }
}

/// Splits a text deck into card images following SIMH's rules (SOAP.md §2.1): one card per
/// line, CR and NUL ignored, TAB to the next multiple of 8, columns beyond 80 dropped, a `~` line
/// ends the deck, an empty file gives one blank card.
pub fn split_cards(text: &str) -> Vec<CardImage> {
    let bytes = text.as_bytes();
    if bytes.is_empty() {
        return vec![CardImage {
            raw: [b' '; COLUMNS],
            line: 1,
        }];
    }
    let mut lines: Vec<&[u8]> = bytes.split(|&b| b == b'\n').collect();
    if bytes.ends_with(b"\n") {
        lines.pop();
    }
    let mut cards = Vec::with_capacity(lines.len());
    for (i, line) in lines.iter().enumerate() {
        let card = line_to_card(line, i + 1);
        if is_eof_card(line) {
            break;
        }
        cards.push(card);
    }
    cards
}

/// A line starting with `~` and otherwise blank is an end-of-file card.
fn is_eof_card(line: &[u8]) -> bool {
    line.first() == Some(&b'~')
        && line[1..]
            .iter()
            .all(|&b| b == b' ' || b == b'\r' || b == b'\t' || b == 0)
}

/// Converts one text line into 80 raw columns.
pub fn line_to_card(line: &[u8], line_no: usize) -> CardImage {
    let mut raw = [b' '; COLUMNS];
    let mut col = 0usize;
    for &b in line {
        if col >= COLUMNS {
            break;
        }
        match b {
            b'\r' | 0 => {}
            b'\t' => col = (col | 7) + 1,
            _ => {
                raw[col] = b;
                col += 1;
            }
        }
    }
    CardImage { raw, line: line_no }
}

/// The character SOAP sees for a raw card character (upper case; blank for anything outside the
/// 650 character set).
pub fn normalise(b: u8) -> u8 {
    match b {
        b'A'..=b'Z' | b'0'..=b'9' | b' ' => b,
        b'a'..=b'z' => b.to_ascii_uppercase(),
        b'.' | b')' | b'+' | b'$' | b'*' | b'-' | b'/' | b',' | b'(' | b'=' => b,
        b'%' => b'(',
        b'\'' | b'@' => b'-',
        _ => b' ',
    }
}

/// The 650 two-digit code of a normalised character (§3); 0 for blank or unknown.
pub fn code_of(c: u8) -> u64 {
    match c {
        b'A'..=b'I' => 61 + u64::from(c - b'A'),
        b'J'..=b'R' => 71 + u64::from(c - b'J'),
        b'S'..=b'Z' => 82 + u64::from(c - b'S'),
        b'0'..=b'9' => 90 + u64::from(c - b'0'),
        b'.' => 18,
        b')' => 19,
        b'+' => 20,
        b'$' => 28,
        b'*' => 29,
        b'-' => 30,
        b'/' => 31,
        b',' => 38,
        b'(' => 39,
        b'=' => 48,
        _ => 0,
    }
}

/// The character of a two-digit code (upper case); blank for codes outside the set.
pub fn char_of(code: u64) -> u8 {
    match code {
        61..=69 => b'A' + (code - 61) as u8,
        71..=79 => b'J' + (code - 71) as u8,
        82..=89 => b'S' + (code - 82) as u8,
        90..=99 => b'0' + (code - 90) as u8,
        18 => b'.',
        19 => b')',
        20 => b'+',
        28 => b'$',
        29 => b'*',
        30 | 49 => b'-',
        31 => b'/',
        38 => b',',
        39 => b'(',
        48 => b'=',
        _ => b' ',
    }
}

/// Packs up to five normalised characters into a 10-digit alphabetic word (first character in
/// digits 10–9).
pub fn alpha_word(chars: &[u8]) -> u64 {
    let mut w = 0u64;
    for i in 0..5 {
        let c = chars.get(i).copied().unwrap_or(b' ');
        w = w * 100 + code_of(c);
    }
    w
}

/// Unpacks a 10-digit alphabetic word into five upper-case characters.
pub fn word_chars(w: u64) -> [u8; 5] {
    let mut out = [b' '; 5];
    for (i, slot) in out.iter_mut().enumerate() {
        let code = (w / 10u64.pow(8 - 2 * i as u32)) % 100;
        *slot = char_of(code);
    }
    out
}

/// True when the raw card has a 12-punch over a digit in some column: upper-case A–I, `?`, `&`,
/// or `+` in column 1 (SOAP.md §2.2).
pub fn is_load_card(card: &CardImage) -> bool {
    card.raw
        .iter()
        .enumerate()
        .any(|(i, &b)| matches!(b, b'A'..=b'I' | b'?' | b'&') || (i == 0 && b == b'+'))
}

/// The digit and 11-punch of a raw column under the 8WORD rule (MACHINE.md §5.2).
fn eight_word_digit(b: u8, col0: usize) -> (u64, bool) {
    match b {
        b'0'..=b'9' => (u64::from(b - b'0'), false),
        b'A'..=b'I' => (u64::from(b - b'A' + 1), false),
        b'J'..=b'R' => (u64::from(b - b'J' + 1), true),
        b'?' | b'&' => (0, false),
        b'!' => (0, true),
        b'+' if col0 == 0 => (0, false),
        b'-' if col0 == 9 => (0, true),
        _ => (0, false),
    }
}

/// Decodes the eight 10-column words of a load card; each word is (magnitude, negative).
pub fn eight_words(card: &CardImage) -> [(u64, bool); 8] {
    let mut out = [(0u64, false); 8];
    for (w, slot) in out.iter_mut().enumerate() {
        let mut mag = 0u64;
        let mut neg = false;
        for c in 0..10 {
            let col0 = w * 10 + c;
            let (d, minus) = eight_word_digit(card.raw[col0], col0);
            mag = mag * 10 + d;
            if c == 9 {
                neg = minus;
            }
        }
        *slot = (mag, neg);
    }
    out
}

/// A 10-digit word as punched with a zone over its units digit: 12-punch (`?`, `A`–`I`) when
/// positive, 11-punch (`!`, `J`–`R`) when negative.
pub fn zoned_word(w: u64, negative: bool) -> String {
    let mut s = format!("{:010}", w % 10_000_000_000);
    let units = s.pop().map(|c| c as u8 - b'0').unwrap_or(0);
    let ch = match (units, negative) {
        (0, false) => '?',
        (0, true) => '!',
        (d, false) => (b'A' + d - 1) as char,
        (d, true) => (b'J' + d - 1) as char,
    };
    s.push(ch);
    s
}

/// The inverse of [`zoned_word`] for one 10-character field: (word, negative, zoned).
/// Returns `None` if a character is neither a digit nor a zoned digit.
pub fn unzone_word(field: &[u8]) -> Option<(u64, bool, bool)> {
    if field.len() != 10 {
        return None;
    }
    let mut w = 0u64;
    let mut neg = false;
    let mut zoned = false;
    for (i, &b) in field.iter().enumerate() {
        let (d, z, n) = match b {
            b'0'..=b'9' => (u64::from(b - b'0'), false, false),
            b'?' | b'&' => (0, true, false),
            b'A'..=b'I' => (u64::from(b - b'A' + 1), true, false),
            b'!' => (0, false, true),
            b'J'..=b'R' => (u64::from(b - b'J' + 1), false, true),
            _ => return None,
        };
        w = w * 10 + d;
        if i == 9 {
            neg = n;
            zoned = z;
        } else if z || n {
            zoned = zoned || z;
        }
    }
    Some((w, neg, zoned))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tab_and_cr_and_padding() {
        let c = line_to_card(b"a\tb\r", 1);
        assert_eq!(c.raw[0], b'a');
        assert_eq!(c.raw[8], b'b');
        assert!(c.raw[9..].iter().all(|&b| b == b' '));
    }

    #[test]
    fn eof_card_and_empty_file() {
        assert_eq!(split_cards("").len(), 1);
        assert_eq!(split_cards("x\n~\ny\n").len(), 1);
        assert_eq!(split_cards("x\ny").len(), 2);
        assert_eq!(split_cards("x\n\n").len(), 2);
    }

    #[test]
    fn normalisation() {
        assert_eq!(normalise(b'a'), b'A');
        assert_eq!(normalise(b'%'), b'(');
        assert_eq!(normalise(b'\''), b'-');
        assert_eq!(normalise(b'@'), b'-');
        assert_eq!(normalise(b'#'), b' ');
        assert_eq!(normalise(b'&'), b' ');
    }

    #[test]
    fn alpha_words() {
        assert_eq!(alpha_word(b"SETX "), 8265838700);
        assert_eq!(alpha_word(b"HELLO"), 6865737376);
        assert_eq!(&word_chars(8265838700), b"SETX ");
    }

    #[test]
    fn load_card_test() {
        let mut c = line_to_card(b"abc", 1);
        assert!(!is_load_card(&c));
        c.raw[5] = b'C';
        assert!(is_load_card(&c));
        let plus = line_to_card(b"+", 1);
        assert!(is_load_card(&plus));
        let plus2 = line_to_card(b" +", 1);
        assert!(!is_load_card(&plus2));
        assert!(is_load_card(&line_to_card(b"     ?", 1)));
    }

    #[test]
    fn zoned_words() {
        assert_eq!(zoned_word(6000070011, false), "600007001A");
        assert_eq!(zoned_word(6, true), "000000000O");
        assert_eq!(zoned_word(0, true), "000000000!");
        assert_eq!(zoned_word(0, false), "000000000?");
        assert_eq!(unzone_word(b"000000000O"), Some((6, true, false)));
        assert_eq!(unzone_word(b"6I1954195C"), Some((6919541953, false, true)));
    }

    #[test]
    fn eight_word_decoding() {
        let c = line_to_card(b"000000045?001111111A", 1);
        let w = eight_words(&c);
        assert_eq!(w[0], (450, false));
        assert_eq!(w[1], (11111111, false));
    }
}
