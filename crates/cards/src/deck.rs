//! SIMH deck files (MACHINE.md §5.1): text decks (one card per line, CR LF or LF, the `~`
//! end-of-file card, `~raw` lines) and column-binary decks (160 bytes per card), detected
//! automatically. Bytes in, cards out; the caller does the file I/O.

use crate::card::Card;

/// A deck = a sequence of cards as a SIMH deck file holds them.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct Deck {
    /// The cards, first card first.
    pub cards: Vec<Card>,
}

/// A malformed deck file: 1-based line (card number for column-binary files) and column, for
/// `file:line:col: message`.
#[derive(Clone, PartialEq, Eq, Debug, thiserror::Error)]
#[error("{line}:{column}: {message}")]
pub struct DeckError {
    /// 1-based line of the text file.
    pub line: usize,
    /// 1-based column (byte) in that line.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// A line the reader read differently from what it says: a character with no 026 code (read as
/// a blank column) or columns past 80 (dropped). 1-based line and column (in characters) of the
/// text file, for `file:line:col: warning: message`.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct DeckWarning {
    /// 1-based line.
    pub line: usize,
    /// 1-based column (characters, so `é` is one column).
    pub column: usize,
    /// What the reader did.
    pub message: String,
}

/// A character for a message: itself when printable (a multi-byte UTF-8 character as itself),
/// else its byte value (`\x1b`).
fn shown_at(line: &[u8], byte: usize) -> String {
    let b = line[byte];
    if b.is_ascii_graphic() {
        return format!("'{}'", b as char);
    }
    if b >= 0x80 {
        // the UTF-8 character starting at byte (or the byte, if it starts none)
        let end = (byte + 4).min(line.len());
        for e in (byte + 1..=end).rev() {
            if let Ok(s) = std::str::from_utf8(&line[byte..e]) {
                if let Some(c) = s.chars().next() {
                    return format!("'{}' (U+{:04X})", diag::shown_char(c), c as u32);
                }
            }
        }
    }
    format!("byte \\x{b:02x}")
}

/// The 1-based character column of byte `byte` of `line`.
fn char_column(line: &[u8], byte: usize) -> usize {
    String::from_utf8_lossy(&line[..byte]).chars().count() + 1
}

impl Deck {
    /// [`Deck::parse`], and a warning for every character the reader reads as a blank column
    /// and for every line with characters past column 80 (dropped). A multi-byte character is
    /// several columns (SIMH reads one byte per column) and is warned about once.
    pub fn parse_checked(bytes: &[u8]) -> Result<(Deck, Vec<DeckWarning>), DeckError> {
        let deck = Deck::parse(bytes)?;
        let mut warnings = Vec::new();
        if is_column_binary(bytes) {
            return Ok((deck, warnings));
        }
        for (i, line) in split_lines(bytes).enumerate().take(deck.cards.len()) {
            warnings.extend(line_warnings(line, i + 1));
        }
        Ok((deck, warnings))
    }

    /// Parse a deck file. A line starting with `~` followed only by blanks ends the deck (the
    /// rest of the file is not read, as SIMH's reader reports end of file there).
    pub fn parse(bytes: &[u8]) -> Result<Deck, DeckError> {
        if is_column_binary(bytes) {
            return Ok(Deck {
                cards: bytes.chunks(160).map(column_binary_card).collect(),
            });
        }
        let mut cards = Vec::new();
        for (i, line) in split_lines(bytes).enumerate() {
            match parse_text_line(line, i + 1)? {
                DeckLine::Card(c) => cards.push(c),
                DeckLine::EndOfFile => break,
            }
        }
        Ok(Deck { cards })
    }

    /// The cards a 533 reader gets from a deck file attached to it: [`Deck::parse`], except that
    /// an empty file (zero bytes) gives one blank card, as SIMH's reader does (SOAP.md §2.1). `CARDDECK` operations use
    /// [`Deck::parse`].
    pub fn parse_for_reader(bytes: &[u8]) -> Result<Deck, DeckError> {
        let mut deck = Deck::parse(bytes)?;
        if deck.cards.is_empty() && bytes.is_empty() {
            deck.cards.push(Card::BLANK);
        }
        Ok(deck)
    }

    /// The deck as SIMH writes a punch file: one LF-terminated line per card.
    pub fn to_text(&self) -> String {
        let mut s = String::with_capacity(self.cards.len() * 81);
        for c in &self.cards {
            s.push_str(&c.to_text());
            s.push('\n');
        }
        s
    }

    /// The deck in SIMH column-binary form (160 bytes per card).
    pub fn to_column_binary(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.cards.len() * 160);
        for c in &self.cards {
            for &h in &c.columns {
                out.push(((h & 0xF) << 4) as u8);
                out.push((h >> 4) as u8);
            }
        }
        out
    }

    /// Number of cards.
    pub fn len(&self) -> usize {
        self.cards.len()
    }

    /// True for a deck without cards.
    pub fn is_empty(&self) -> bool {
        self.cards.is_empty()
    }
}

/// Column binary: a non-empty whole number of 160-byte cards, every even byte with a zero low
/// nibble.
fn is_column_binary(bytes: &[u8]) -> bool {
    let mut test = ColumnBinaryTest::default();
    test.feed(bytes);
    test.is_column_binary()
}

/// The test of [`Deck::parse`] for a column-binary file, fed the file piece by piece (so a
/// caller reading a file as a stream decides as the whole-file parse does): a non-empty whole
/// number of 160-byte cards, every even byte with a zero low nibble.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct ColumnBinaryTest {
    len: u64,
    even_bytes_fit: bool,
}

impl Default for ColumnBinaryTest {
    fn default() -> Self {
        ColumnBinaryTest {
            len: 0,
            even_bytes_fit: true,
        }
    }
}

impl ColumnBinaryTest {
    /// The next bytes of the file.
    pub fn feed(&mut self, bytes: &[u8]) {
        if self.even_bytes_fit {
            let first = (self.len % 2) as usize;
            self.even_bytes_fit = bytes.iter().skip(first).step_by(2).all(|b| b & 0x0F == 0);
        }
        self.len += bytes.len() as u64;
    }

    /// False once a byte has shown the file is text: the rest need not be read.
    pub fn may_be_binary(&self) -> bool {
        self.even_bytes_fit
    }

    /// The answer for the bytes fed so far (the whole file).
    pub fn is_column_binary(&self) -> bool {
        self.even_bytes_fit && self.len > 0 && self.len.is_multiple_of(160)
    }
}

/// One 160-byte card of a column-binary file (two bytes per column: rows 12–3 and 4–9 packed
/// as SIMH writes them); a shorter chunk leaves the missing columns blank.
pub fn column_binary_card(chunk: &[u8]) -> Card {
    let mut card = Card::BLANK;
    for (col, pair) in chunk.chunks(2).enumerate().take(80) {
        let hi = pair.get(1).copied().unwrap_or(0);
        card.columns[col] = ((pair[0] >> 4) as u16) | ((hi as u16) << 4);
    }
    card
}

/// The lines of a text file without their LF; a final line without LF counts if non-empty.
fn split_lines(bytes: &[u8]) -> impl Iterator<Item = &[u8]> {
    let body = bytes.strip_suffix(b"\n").unwrap_or(bytes);
    let empty = bytes.is_empty();
    body.split(|&b| b == b'\n').filter(move |_| !empty)
}

/// One line of a text deck file, read.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum DeckLine {
    /// A card (a text line or a `~raw` line).
    Card(Card),
    /// The end-of-file card (`~` and blanks): the reader reads nothing after it.
    EndOfFile,
}

/// Parse one line of a text deck file (without its LF; CRs anywhere are dropped), the
/// `number`th (1-based, for errors): [`Deck::parse`] is this for every line until the
/// end-of-file card. A caller reading the file as a stream (one line at a time, e.g. with
/// `BufRead::read_until`) gets the same cards and errors.
pub fn parse_text_line(line: &[u8], number: usize) -> Result<DeckLine, DeckError> {
    let content: std::borrow::Cow<[u8]> = if line.contains(&b'\r') {
        line.iter().copied().filter(|&b| b != b'\r').collect()
    } else {
        line.into()
    };
    if content.first() == Some(&b'~') {
        let rest = &content[1..];
        if rest.iter().all(|&b| b == b' ' || b == b'\t') {
            return Ok(DeckLine::EndOfFile);
        }
        if rest.starts_with(b"raw") {
            return parse_raw(&content, number).map(DeckLine::Card);
        }
    }
    Ok(DeckLine::Card(Card::from_bytes(&content)))
}

/// True when [`parse_text_line`] may find an error in this line or read it as the end-of-file
/// card: its first byte other than CR is `~`. Every other line is a card, whatever it holds.
pub fn is_tilde_line(line: &[u8]) -> bool {
    line.iter().find(|&&b| b != b'\r') == Some(&b'~')
}

/// The reader's warnings about one card line of a text deck file, the `number`th (1-based):
/// [`Deck::parse_checked`] is this for every line read as a card. `~raw` lines are checked by
/// [`parse_text_line`] instead (an error, not a warning).
pub fn line_warnings(line: &[u8], number: usize) -> Vec<DeckWarning> {
    let mut warnings = Vec::new();
    if line.starts_with(b"~raw") {
        return warnings;
    }
    let issues = Card::column_issues(line);
    let mut skip_until = 0;
    for issue in issues {
        let message = match issue {
            crate::card::ColumnIssue::Unknown { byte, column } => {
                if byte < skip_until {
                    continue;
                }
                // the rest of a multi-byte character: one warning
                skip_until = byte + 1;
                while skip_until < line.len() && line[skip_until] & 0xC0 == 0x80 {
                    skip_until += 1;
                }
                (
                    byte,
                    format!(
                        "{} is not a card character; read as a blank column {column}",
                        shown_at(line, byte)
                    ),
                )
            }
            crate::card::ColumnIssue::PastColumn80 { byte } => (
                byte,
                "characters past column 80 are not on the card (dropped)".to_string(),
            ),
        };
        warnings.push(DeckWarning {
            line: number,
            column: char_column(line, message.0),
            message: message.1,
        });
    }
    warnings
}

/// `~raw` followed by 4 octal digits per column (at most 80 columns; trailing blanks allowed).
fn parse_raw(content: &[u8], line: usize) -> Result<Card, DeckError> {
    let digits = &content[4..];
    let len = digits.iter().rposition(|&b| b != b' ').map_or(0, |p| p + 1);
    let digits = &digits[..len];
    let err = |column: usize, message: String| DeckError {
        line,
        column,
        message,
    };
    if let Some(p) = digits.iter().position(|b| !(b'0'..=b'7').contains(b)) {
        return Err(err(
            5 + p,
            format!("`~raw` card: {:?} is not an octal digit", digits[p] as char),
        ));
    }
    if digits.len().checked_rem(4) != Some(0) {
        return Err(err(
            5 + len,
            format!(
                "`~raw` card: {} octal digits is not 4 per column",
                digits.len()
            ),
        ));
    }
    if digits.len() > 320 {
        return Err(err(5 + 320, "`~raw` card: more than 80 columns".into()));
    }
    let mut card = Card::BLANK;
    for (i, group) in digits.chunks(4).enumerate() {
        let v = group.iter().fold(0u16, |a, &b| a * 8 + (b - b'0') as u16);
        if v > 0o7777 {
            return Err(err(
                5 + 4 * i,
                format!("`~raw` column {}: {v:o} exceeds 12 rows", i + 1),
            ));
        }
        card.columns[i] = v;
    }
    Ok(card)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crlf_and_lf() {
        let d = Deck::parse(b"AB\r\nCD\nEF").unwrap();
        assert_eq!(d.len(), 3);
        assert_eq!(d.to_text(), "AB\nCD\nEF\n");
        assert_eq!(Deck::parse(b"").unwrap().len(), 0);
        assert_eq!(Deck::parse(b"\n").unwrap().len(), 1);
        assert_eq!(Deck::parse(b"\n\n").unwrap().len(), 2);
        assert_eq!(
            Deck::parse_for_reader(b"").unwrap().cards,
            vec![Card::BLANK]
        );
        assert_eq!(Deck::parse_for_reader(b"x\n").unwrap().len(), 1);
    }

    #[test]
    fn end_of_file_card() {
        let d = Deck::parse(b"1\n~\n2\n").unwrap();
        assert_eq!(d.len(), 1);
        let d = Deck::parse(b"1\n~   \r\n2\n").unwrap();
        assert_eq!(d.len(), 1);
        let d = Deck::parse(b"1\n~x\n").unwrap();
        assert_eq!(d.len(), 2);
        assert_eq!(d.cards[1].char_at(1), '~');
    }

    #[test]
    fn raw_lines() {
        let mut line = b"~raw7777".to_vec();
        line.extend_from_slice(b"0001\r\n");
        let d = Deck::parse(&line).unwrap();
        assert_eq!(d.cards[0].columns[0], 0xFFF);
        assert_eq!(d.cards[0].columns[1], 0x001);
        assert_eq!(d.cards[0].columns[2], 0);
        let text = d.to_text();
        assert_eq!(Deck::parse(text.as_bytes()).unwrap(), d);
    }

    #[test]
    fn bad_raw_lines() {
        let e = Deck::parse(b"ok\n~raw0008\n").unwrap_err();
        assert_eq!((e.line, e.column), (2, 8));
        assert!(e.to_string().starts_with("2:8: "), "{e}");
        let e = Deck::parse(b"~raw000\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 8));
        let long = format!("~raw{}", "0000".repeat(81));
        let e = Deck::parse(long.as_bytes()).unwrap_err();
        assert_eq!(e.column, 325);
    }

    #[test]
    fn column_binary() {
        let mut card = Card::BLANK;
        card.columns[0] = 0xABC;
        card.columns[79] = 0x00F;
        let deck = Deck {
            cards: vec![card, Card::BLANK],
        };
        let bin = deck.to_column_binary();
        assert_eq!(bin.len(), 320);
        assert_eq!(&bin[..2], &[0xC0, 0xAB]);
        assert_eq!(Deck::parse(&bin).unwrap(), deck);
        // decided the same when fed in pieces of any length
        for piece in [1, 3, 7, 160, 161] {
            let mut test = ColumnBinaryTest::default();
            for chunk in bin.chunks(piece) {
                test.feed(chunk);
            }
            assert!(test.is_column_binary(), "pieces of {piece}");
            test.feed(b"\x01");
            assert!(!test.may_be_binary() || !test.is_column_binary());
        }
        let mut odd = bin.clone();
        odd[2] |= 1;
        let mut test = ColumnBinaryTest::default();
        test.feed(&odd[..1]);
        test.feed(&odd[1..]);
        assert!(!test.may_be_binary() && !test.is_column_binary());
        assert!(!ColumnBinaryTest::default().is_column_binary(), "empty");
        assert_eq!(column_binary_card(&bin[..160]), deck.cards[0]);
    }

    #[test]
    fn unknown_characters_and_long_lines_are_warned_about() {
        let line80 = "1".repeat(80);
        let text = format!("AB\x1bC\n{line80}X\nné\n{line80}   \n");
        let (deck, w) = Deck::parse_checked(text.as_bytes()).unwrap();
        assert_eq!(deck.len(), 4);
        let got: Vec<(usize, usize, &str)> = w
            .iter()
            .map(|w| (w.line, w.column, w.message.as_str()))
            .collect();
        assert_eq!(
            got,
            [
                (
                    1,
                    3,
                    "byte \\x1b is not a card character; read as a blank column 3"
                ),
                (
                    2,
                    81,
                    "characters past column 80 are not on the card (dropped)"
                ),
                (
                    3,
                    2,
                    "'é' (U+00E9) is not a card character; read as a blank column 2"
                ),
            ]
        );
        assert!(Deck::parse_checked(b"~raw0001\nOK\n").unwrap().1.is_empty());
        // a card starting with `~` is still checked (fuzzing found it was skipped)
        let (d, w) = Deck::parse_checked(b"~\xff\n").unwrap();
        assert_eq!(d.cards.len(), 1);
        assert_eq!((w.len(), w[0].line, w[0].column), (1, 1, 2), "{w:?}");
    }

    /// The bytes deck files are made of, `~raw` lines and end-of-file cards among them.
    fn deck_bytes() -> impl proptest::strategy::Strategy<Value = Vec<u8>> {
        use proptest::prelude::*;
        let pieces = prop_oneof![
            Just(b"~".to_vec()),
            Just(b"~raw".to_vec()),
            Just(b"0001".to_vec()),
            Just(b"\r".to_vec()),
            Just(b"\n".to_vec()),
            Just(b" ".to_vec()),
            Just(b"\t".to_vec()),
            Just(vec![0x10]),
            Just(vec![0x00]),
            any::<u8>().prop_map(|b| vec![b]),
            "[0-9A-Z]{1,90}".prop_map(String::into_bytes),
        ];
        proptest::collection::vec(pieces, 0..40).prop_map(|v| v.concat())
    }

    proptest::proptest! {
        /// Line by line (as `BufRead::read_until` gives them) and whole, the same cards and
        /// errors; a line that does not start with `~` is always a card; the column-binary test
        /// fed in any pieces decides as on the whole file.
        #[test]
        fn a_deck_read_line_by_line_is_the_deck_read_whole(
            bytes in deck_bytes(),
            cut in 0usize..400,
        ) {
            let whole = Deck::parse(&bytes);
            let mut streamed = Vec::new();
            let mut error = None;
            let mut rest = &bytes[..];
            let mut number = 0;
            while !rest.is_empty() && !is_column_binary(&bytes) {
                let end = rest.iter().position(|&b| b == b'\n').map_or(rest.len(), |p| p + 1);
                let line = rest[..end].strip_suffix(b"\n").unwrap_or(&rest[..end]);
                rest = &rest[end..];
                number += 1;
                let parsed = parse_text_line(line, number);
                if !is_tilde_line(line) {
                    proptest::prop_assert!(matches!(parsed, Ok(DeckLine::Card(_))));
                }
                match parsed {
                    Ok(DeckLine::Card(c)) => streamed.push(c),
                    Ok(DeckLine::EndOfFile) => break,
                    Err(e) => {
                        error = Some(e);
                        break;
                    }
                }
            }
            match (whole, error) {
                (Err(w), Some(e)) => proptest::prop_assert_eq!(w, e),
                (Ok(w), None) if !is_column_binary(&bytes) => {
                    proptest::prop_assert_eq!(w.cards, streamed)
                }
                (Ok(_), None) => {}
                (w, e) => proptest::prop_assert!(false, "whole {:?}, streamed {:?}", w, e),
            }
            let mut test = ColumnBinaryTest::default();
            let cut = cut.min(bytes.len());
            test.feed(&bytes[..cut]);
            test.feed(&bytes[cut..]);
            proptest::prop_assert_eq!(test.is_column_binary(), is_column_binary(&bytes));
        }
    }

    #[test]
    fn text_is_not_binary() {
        let text = "1".repeat(159) + "\n";
        let d = Deck::parse(text.as_bytes()).unwrap();
        assert_eq!(d.len(), 1);
    }
}
