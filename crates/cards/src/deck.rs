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
            // `~raw` lines are checked by the parser (the end-of-file card ended the deck)
            if line.starts_with(b"~raw") {
                continue;
            }
            let (_, issues) = Card::from_bytes_checked(line);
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
                    line: i + 1,
                    column: char_column(line, message.0),
                    message: message.1,
                });
            }
        }
        Ok((deck, warnings))
    }

    /// Parse a deck file. A line starting with `~` followed only by blanks ends the deck (the
    /// rest of the file is not read, as SIMH's reader reports end of file there).
    pub fn parse(bytes: &[u8]) -> Result<Deck, DeckError> {
        if is_column_binary(bytes) {
            return Ok(Deck {
                cards: bytes.chunks(160).map(binary_card).collect(),
            });
        }
        let mut cards = Vec::new();
        for (i, line) in split_lines(bytes).enumerate() {
            match parse_line(line, i + 1)? {
                Line::Card(c) => cards.push(c),
                Line::EndOfFile => break,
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
    !bytes.is_empty()
        && bytes.len().checked_rem(160) == Some(0)
        && bytes.iter().step_by(2).all(|b| b & 0x0F == 0)
}

fn binary_card(chunk: &[u8]) -> Card {
    let mut card = Card::BLANK;
    for (col, pair) in chunk.chunks(2).enumerate() {
        card.columns[col] = ((pair[0] >> 4) as u16) | ((pair[1] as u16) << 4);
    }
    card
}

/// The lines of a text file without their LF; a final line without LF counts if non-empty.
fn split_lines(bytes: &[u8]) -> impl Iterator<Item = &[u8]> {
    let body = bytes.strip_suffix(b"\n").unwrap_or(bytes);
    let empty = bytes.is_empty();
    body.split(|&b| b == b'\n').filter(move |_| !empty)
}

enum Line {
    Card(Card),
    EndOfFile,
}

fn parse_line(line: &[u8], number: usize) -> Result<Line, DeckError> {
    let content: Vec<u8> = line.iter().copied().filter(|&b| b != b'\r').collect();
    if content.first() == Some(&b'~') {
        let rest = &content[1..];
        if rest.iter().all(|&b| b == b' ' || b == b'\t') {
            return Ok(Line::EndOfFile);
        }
        if rest.starts_with(b"raw") {
            return parse_raw(&content, number).map(Line::Card);
        }
    }
    Ok(Line::Card(Card::from_bytes(&content)))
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

    #[test]
    fn text_is_not_binary() {
        let text = "1".repeat(159) + "\n";
        let d = Deck::parse(text.as_bytes()).unwrap();
        assert_eq!(d.len(), 1);
    }
}
