//! One punched card: 80 columns of 12-bit row patterns, and its text form in a SIMH deck file
//! (MACHINE.md §5.1, SOAP.md §2.1).

use crate::code026;

/// One punched card: 80 columns, each a 12-bit row pattern (row 12 = 0x800, row 11 = 0x400,
/// row 0 = 0x200, rows 1..9 = 0x100 >> (n-1)).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Card {
    /// Column 1 is `columns[0]`.
    pub columns: [u16; 80],
}

impl Default for Card {
    fn default() -> Self {
        Card::BLANK
    }
}

/// Something [`Card::from_bytes`] read differently from the line: `byte` is the 0-based byte
/// offset in the line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnIssue {
    /// A byte with no 026 character, read as a blank card column (1-based).
    Unknown {
        /// Byte offset in the line.
        byte: usize,
        /// The card column it fell in.
        column: usize,
    },
    /// The first non-blank byte past card column 80 (it and the rest are dropped).
    PastColumn80 {
        /// Byte offset in the line.
        byte: usize,
    },
}

impl Card {
    /// The unpunched card.
    pub const BLANK: Card = Card { columns: [0; 80] };

    /// A card from one text line with SIMH's rules: 026 FORTRAN punches, TAB to the next
    /// multiple of 8 columns, CR and NUL ignored, columns after 80 ignored, short lines padded
    /// with blanks, lower case kept. Bytes without a punch (control characters, non-ASCII)
    /// become blank columns.
    pub fn from_text(line: &str) -> Card {
        Card::from_bytes(line.as_bytes())
    }

    /// [`Card::from_bytes`], and what it had to change: each byte that is no 026 character
    /// (read as a blank column, as SIMH does) and, once, a non-blank column past 80 (dropped).
    pub fn from_bytes_checked(line: &[u8]) -> (Card, Vec<ColumnIssue>) {
        (Card::from_bytes(line), Card::column_issues(line))
    }

    /// What [`Card::from_bytes`] would have to change in `line` (see
    /// [`Card::from_bytes_checked`]), without making the card.
    pub fn column_issues(line: &[u8]) -> Vec<ColumnIssue> {
        let mut issues = Vec::new();
        let mut col = 0usize;
        let mut past_80 = false;
        for (i, &b) in line.iter().enumerate() {
            match b {
                b'\r' | b'\n' | 0 => continue,
                b'\t' => col = (col | 7) + 1,
                _ => {
                    if col < 80 && code026::ascii_to_hol(b).is_none() {
                        issues.push(ColumnIssue::Unknown {
                            byte: i,
                            column: col + 1,
                        });
                    }
                    if col >= 80 && b != b' ' && !past_80 {
                        past_80 = true;
                        issues.push(ColumnIssue::PastColumn80 { byte: i });
                    }
                    col += 1;
                }
            }
        }
        issues
    }

    /// [`Card::from_text`] on raw bytes (one byte = one column, as SIMH reads).
    pub fn from_bytes(line: &[u8]) -> Card {
        let mut card = Card::BLANK;
        let mut col = 0usize;
        for &b in line {
            match b {
                b'\r' | b'\n' | 0 => continue,
                b'\t' => col = (col | 7) + 1,
                _ => {
                    if col < 80 {
                        card.columns[col] = code026::ascii_to_hol(b).unwrap_or(0);
                    }
                    col += 1;
                }
            }
        }
        card
    }

    /// The line SIMH punches: trailing blanks trimmed; the `~raw` form (`~raw` and 4 octal
    /// digits per column, 80 columns) when some column has no character. A blank card is
    /// written as one blank (`" "`), not as an empty line: SIMH's trimming loop
    /// (`sim_punch_card` in `sim_card.c`) stops before removing the first column, so the kit's
    /// joined decks hold `" "` lines for blank cards; both forms read back as a blank card.
    pub fn to_text(&self) -> String {
        let mut text = String::with_capacity(80);
        let chars = self
            .columns
            .iter()
            .try_for_each(|&h| code026::hol_to_ascii(h).map(|c| text.push(c)))
            .map(|()| text);
        // a card whose text would read back as the end-of-file card (`~` and blanks) or as a
        // `~raw` line is written in the `~raw` form, so that it reads back as itself
        let chars = chars.filter(|s| {
            let rest = s.strip_prefix('~').map(|r| r.trim_end_matches(' '));
            !matches!(rest, Some(r) if r.is_empty() || r.starts_with("raw"))
        });
        match chars {
            Some(mut s) => {
                s.truncate(s.trim_end_matches(' ').len());
                if s.is_empty() {
                    s.push(' ');
                }
                s
            }
            None => self.to_raw_text(),
        }
    }

    /// The `~raw` form of the card.
    pub fn to_raw_text(&self) -> String {
        let mut s = String::with_capacity(4 + 320);
        s.push_str("~raw");
        for &h in &self.columns {
            s.push_str(&format!("{:04o}", h & 0xFFF));
        }
        s
    }

    /// The character of column `col` (1-based) in the 026 set; `~` when the punch has none or
    /// the column is outside 1..=80.
    pub fn char_at(&self, col: usize) -> char {
        self.column(col)
            .and_then(code026::hol_to_ascii)
            .unwrap_or('~')
    }

    /// The punch of column `col` (1-based), `None` outside 1..=80.
    pub fn column(&self, col: usize) -> Option<u16> {
        col.checked_sub(1)
            .and_then(|i| self.columns.get(i))
            .copied()
    }

    /// Set column `col` (1-based; ignored outside 1..=80).
    pub fn set(&mut self, col: usize, hol: u16) {
        if let Some(c) = col.checked_sub(1).and_then(|i| self.columns.get_mut(i)) {
            *c = hol & 0xFFF;
        }
    }

    /// Write `text` (026 punches) starting at column `col` (1-based).
    pub fn put_text(&mut self, col: usize, text: &str) {
        for (i, b) in text.bytes().enumerate() {
            self.set(col + i, code026::ascii_to_hol(b).unwrap_or(0));
        }
    }

    /// True when no column is punched.
    pub fn is_blank(&self) -> bool {
        self.columns.iter().all(|&h| h == 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_rules() {
        let c = Card::from_text("AB\tX\r");
        assert_eq!(c.char_at(1), 'A');
        assert_eq!(c.char_at(2), 'B');
        assert_eq!(c.char_at(3), ' ');
        assert_eq!(c.char_at(9), 'X');
        assert_eq!(c.to_text(), "AB      X");
        let c = Card::from_text("1234567\tZ");
        assert_eq!(c.char_at(9), 'Z');
        let c = Card::from_text("12345678\tZ");
        assert_eq!(c.char_at(17), 'Z');
    }

    #[test]
    fn long_and_short_lines() {
        let long = "9".repeat(85);
        let c = Card::from_text(&long);
        assert_eq!(c.to_text().len(), 80);
        assert!(Card::from_text("").is_blank());
        assert_eq!(Card::from_text("x   ").to_text(), "x");
        // not the end-of-file card, not a `~raw` line: the raw form, read back as itself
        for t in ["~", "~   ", "~raw", "~raw0000"] {
            let c = Card::from_text(t);
            assert!(c.to_text().starts_with("~raw"), "{t:?}");
            let back = crate::Deck::parse(format!("{}\n", c.to_text()).as_bytes()).unwrap();
            assert_eq!(back.cards, vec![c], "{t:?}");
        }
        assert_eq!(Card::from_text("~x").to_text(), "~x");
        assert_eq!(
            Card::from_text("   ").to_text(),
            " ",
            "SIMH keeps one blank"
        );
        assert_eq!(Card::BLANK.to_text(), " ");
        assert!(Card::from_text(" ").is_blank());
    }

    #[test]
    fn lowercase_kept() {
        let c = Card::from_text("soap");
        assert_eq!(c.columns[0], 0x680);
        assert_eq!(c.to_text(), "soap");
    }

    #[test]
    fn raw_when_no_character() {
        let mut c = Card::BLANK;
        c.set(1, 0xFFF);
        c.set(2, 0x100);
        let t = c.to_text();
        assert!(t.starts_with("~raw77770400"));
        assert_eq!(t.len(), 4 + 320);
        assert_eq!(c.char_at(1), '~');
        assert_eq!(c.char_at(81), '~');
    }

    #[test]
    fn control_characters_are_blank() {
        let c = Card::from_bytes(b"\x01A\xffB");
        assert_eq!(c.to_text(), " A B");
    }
}
