//! Reading decks and other input files (outputs are the `outputs` crate's). Inputs are only
//! ever read.

use crate::error::{JobError, Location};
use cards::Deck;
use std::path::Path;

/// Read and parse a deck file. `at` is where the file was named (for a missing file).
pub fn read_deck(path: &Path, at: &Location) -> Result<Deck, JobError> {
    let bytes = read_bytes(path, at)?;
    Deck::parse(&bytes).map_err(|e| JobError::Deck {
        at: Location {
            file: path.to_path_buf(),
            line: e.line,
            column: e.column,
        },
        message: e.message.clone(),
    })
}

/// A deck line the reader reads differently from what it says (see [`cards::DeckWarning`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Warning {
    /// File, line and column.
    pub at: Location,
    /// What the reader did.
    pub message: String,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: warning: {}", self.at, self.message)
    }
}

/// [`read_deck`], with a warning for every character read as a blank column and every line
/// with characters past column 80; with `strict`, the first of them is an error instead.
pub fn read_deck_checked(
    path: &Path,
    at: &Location,
    strict: bool,
) -> Result<(Deck, Vec<Warning>), JobError> {
    let bytes = read_bytes(path, at)?;
    let deck_error = |line, column, message| JobError::Deck {
        at: Location {
            file: path.to_path_buf(),
            line,
            column,
        },
        message,
    };
    let (deck, warnings) =
        Deck::parse_checked(&bytes).map_err(|e| deck_error(e.line, e.column, e.message.clone()))?;
    if let (true, Some(w)) = (strict, warnings.first()) {
        return Err(deck_error(
            w.line,
            w.column,
            format!("{} (an error under --strict)", w.message),
        ));
    }
    let warnings = warnings
        .into_iter()
        .map(|w| Warning {
            at: Location {
                file: path.to_path_buf(),
                line: w.line,
                column: w.column,
            },
            message: w.message,
        })
        .collect();
    Ok((deck, warnings))
}

/// Read a file's bytes. `at` is where the file was named.
pub fn read_bytes(path: &Path, at: &Location) -> Result<Vec<u8>, JobError> {
    std::fs::read(path).map_err(|source| JobError::Read {
        at: at.clone(),
        path: path.to_path_buf(),
        source,
    })
}

/// `bytes` of the file `path` as text, or an error at the first byte that is not UTF-8, shown
/// by its value (`byte \xff is not UTF-8 text (a MAC source is UTF-8 text)`): never read
/// lossily, so no message shows a replacement character for it. `what` names the kind of file.
pub fn utf8_text(path: &Path, bytes: Vec<u8>, what: &str) -> Result<String, JobError> {
    String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let prefix = std::str::from_utf8(&bytes[..good]).unwrap_or("");
        JobError::Job {
            at: Location::at_offset(path, prefix, good),
            message: format!(
                "byte \\x{:02x} is not UTF-8 text ({what} is UTF-8 text)",
                bytes[good]
            ),
        }
    })
}

/// Read a text file ([`read_bytes`], then [`utf8_text`]).
pub fn read_text(path: &Path, at: &Location, what: &str) -> Result<String, JobError> {
    utf8_text(path, read_bytes(path, at)?, what)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_byte_that_is_not_utf8_is_shown_by_its_value_and_place() {
        let e = utf8_text(Path::new("p.mac"), b"ab\nc\xffd".to_vec(), "a MAC source").unwrap_err();
        assert_eq!(
            e.to_string(),
            "p.mac:2:2: byte \\xff is not UTF-8 text (a MAC source is UTF-8 text)"
        );
        assert_eq!(utf8_text(Path::new("p.mac"), "é".into(), "x").unwrap(), "é");
    }

    #[test]
    fn a_missing_file_names_where_it_was_asked_for() {
        let at = Location {
            file: "job.toml".into(),
            line: 3,
            column: 7,
        };
        let e = read_bytes(Path::new("/no/such/file.dck"), &at).unwrap_err();
        let s = e.to_string();
        assert!(
            s.starts_with("job.toml:3:7: cannot read /no/such/file.dck"),
            "{s}"
        );
    }
}
