//! Diagnostics: every error names the file, the card (line of the source file, 1-based), the
//! column (1-based, as punched) and what is wrong, in the one form of every tool of the
//! workspace: `FILE:LINE:COL: error: message`.

use std::fmt;

/// A place on a source card.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Pos {
    /// Card number = line number in the source file, starting at 1.
    pub card: usize,
    /// Column on that card, 1..=80.
    pub col: usize,
}

impl Pos {
    /// A position on `card` at `col`.
    pub fn new(card: usize, col: usize) -> Pos {
        Pos { card, col }
    }
}

/// One compile error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// The source file name as given to [`crate::compile`].
    pub file: String,
    /// Where the error is.
    pub pos: Pos,
    /// What is wrong, in plain words.
    pub message: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: error: {}",
            self.file,
            self.pos.card,
            self.pos.col.max(1),
            self.message
        )
    }
}

impl std::error::Error for Diagnostic {}

/// Collects diagnostics for one compilation; keeps them sorted by position on output.
#[derive(Debug, Default)]
pub struct Sink {
    file: String,
    list: Vec<Diagnostic>,
}

impl Sink {
    /// A sink for `file`.
    pub fn new(file: &str) -> Sink {
        Sink {
            file: file.to_string(),
            list: Vec::new(),
        }
    }

    /// Report an error at `pos`.
    pub fn error(&mut self, pos: Pos, message: impl Into<String>) {
        self.list.push(Diagnostic {
            file: self.file.clone(),
            pos,
            message: message.into(),
        });
    }

    /// Whether any error has been reported.
    pub fn has_errors(&self) -> bool {
        !self.list.is_empty()
    }

    /// Number of errors so far.
    pub fn count(&self) -> usize {
        self.list.len()
    }

    /// The diagnostics, sorted by card and column, duplicates removed.
    pub fn finish(mut self) -> Vec<Diagnostic> {
        self.list.sort_by_key(|d| d.pos);
        self.list.dedup();
        self.list
    }
}
