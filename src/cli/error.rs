//! The CLI's own error type: what a subcommand can fail with, and the process exit code.
//!
//! Exit codes: 2 for bad usage or bad input (an unreadable or malformed file, a refused or
//! unwritable output, a program that does not compile), 1 for work that ran but failed (from
//! [`jobs::JobError::exit_code`]).

use std::path::PathBuf;

/// Why a subcommand failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The command line asks for something impossible.
    #[error("{0}")]
    Usage(String),
    /// An input file cannot be read or parsed (decks, sources: read by the jobs layer).
    #[error(transparent)]
    Input(#[from] jobs::JobError),
    /// An output is refused or cannot be written.
    #[error(transparent)]
    Output(#[from] outputs::Error),
    /// A MAC program does not compile (the diagnostics were printed).
    #[error("{}: {count} {}; nothing written", file.display(), plural(*count, "error", "errors"))]
    Compile {
        /// The source.
        file: PathBuf,
        /// How many errors.
        count: usize,
    },
    /// The runtime library or a compiled program could not be assembled or run.
    #[error(transparent)]
    Runtime(#[from] runtime::Error),
}

impl Error {
    /// The place in a file the error is about, when it has one (then the error prints as
    /// `FILE:LINE:COL: error: text`).
    pub fn location(&self) -> Option<&jobs::Location> {
        match self {
            Error::Input(e) => e.location(),
            _ => None,
        }
    }

    /// The message without its place.
    pub fn text(&self) -> String {
        match self {
            Error::Input(e) => e.text(),
            e => e.to_string(),
        }
    }

    /// The process exit code.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input(e) => e.exit_code(),
            _ => 2,
        }
    }
}

/// `1 error`, `2 errors`.
pub fn plural(n: usize, one: &'static str, many: &'static str) -> &'static str {
    if n == 1 {
        one
    } else {
        many
    }
}
