//! The one error type of the jobs layer.
//!
//! Every variant names the file it is about and, where it applies, the 1-based line and column,
//! and says in plain words what is wrong. [`JobError::exit_code`] gives the process exit code the
//! CLI uses: 2 for bad input (usage, job file, decks, missing files, I/O), 1 when the job ran but
//! did not do what it should (an `expect` that does not hold, a runaway program stopped by the
//! instruction, card or time limit).

use std::fmt;
use std::path::{Path, PathBuf};

/// A place in a text file: file, 1-based line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The file.
    pub file: PathBuf,
    /// 1-based line (0 = unknown).
    pub line: usize,
    /// 1-based column (0 = unknown or not applicable).
    pub column: usize,
}

impl Location {
    /// The location of byte `offset` in `text` (the contents of `file`).
    pub fn at_offset(file: &Path, text: &str, offset: usize) -> Location {
        let offset = offset.min(text.len());
        let before = &text.as_bytes()[..offset];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |p| p + 1);
        let column = String::from_utf8_lossy(&before[line_start..])
            .chars()
            .count()
            + 1;
        Location {
            file: file.to_path_buf(),
            line,
            column,
        }
    }

    /// A location naming only a file.
    pub fn file(file: &Path) -> Location {
        Location {
            file: file.to_path_buf(),
            line: 0,
            column: 0,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if self.line > 0 {
            write!(f, ":{}", self.line)?;
            if self.column > 0 {
                write!(f, ":{}", self.column)?;
            }
        }
        Ok(())
    }
}

/// Everything that can go wrong while reading or running a job.
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// The job file is not valid TOML or does not follow the schema (unknown key, bad value,
    /// unknown wiring, bad word, ...).
    #[error("{at}: {message}")]
    Job {
        /// Where in the job file.
        at: Location,
        /// What is wrong.
        message: String,
    },
    /// A file named by the job (or on the command line) cannot be read.
    #[error("{at}: cannot read {}: {source}", path.display())]
    Read {
        /// Where the file was named (the job file line, or the file itself).
        at: Location,
        /// The file as resolved.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A deck file holds a line that is not a card.
    #[error("{at}: malformed deck: {message}")]
    Deck {
        /// File, line and column in the deck file.
        at: Location,
        /// What is wrong.
        message: String,
    },
    /// A tape or disk image named by the job is malformed (a truncated or foreign `.tap`, a
    /// RAMAC file of the wrong size). Nothing is mounted and the file is left as it is.
    #[error("{at}: {}: byte {offset}: {message}", path.display())]
    Media {
        /// Where the file was named in the job.
        at: Location,
        /// The image file.
        path: PathBuf,
        /// Byte offset in the file.
        offset: u64,
        /// What is wrong.
        message: String,
    },
    /// An output file could not be written.
    #[error(transparent)]
    Output(#[from] outputs::Error),
    /// An output named in the job is refused before the job runs (it is an input, it is
    /// another output of the step, its folder does not exist, ...).
    #[error("{at}: {error}")]
    Files {
        /// Where the job names the output.
        at: Location,
        /// What is wrong.
        error: Box<outputs::Error>,
    },
    /// `--step N` names a step the job does not have.
    #[error("{}: the job has {} {}; there is no step {asked}", file.display(), steps, if *steps == 1 { "step" } else { "steps" })]
    NoSuchStep {
        /// The job file.
        file: PathBuf,
        /// How many steps it has.
        steps: usize,
        /// The step asked for.
        asked: usize,
    },
    /// `--out DIR` cannot be created.
    #[error("{}: cannot create the --out folder: {source}", path.display())]
    OutDir {
        /// The folder.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A step's `expect` does not hold.
    #[error("{at}: step {step} ({name}): expected {what}")]
    Expect {
        /// The step's `expect` in the job file.
        at: Location,
        /// 1-based step number.
        step: usize,
        /// Step name.
        name: String,
        /// What was expected and what happened.
        what: String,
    },
    /// The program ran past the instruction limit (a runaway or a program that needs a larger
    /// `--max-instructions`).
    #[error("{at}: step {step} ({name}): stopped after {executed} instructions: the job's limit of {limit} instructions (--max-instructions) was reached; the program may be looping")]
    Limit {
        /// The step in the job file.
        at: Location,
        /// 1-based step number.
        step: usize,
        /// Step name.
        name: String,
        /// Instructions executed in the whole job.
        executed: u64,
        /// The limit.
        limit: u64,
    },
    /// A breakpoint or watchpoint (`--break`, `--break-op`, `--watch`) stopped the machine:
    /// the job ends there, its remaining steps not run.
    #[error("{at}: step {step} ({name}): stopped by {what}; the rest of the job was not run")]
    Break {
        /// The step in the job file.
        at: Location,
        /// 1-based step number.
        step: usize,
        /// Step name.
        name: String,
        /// The breakpoint or watchpoint and what it saw.
        what: String,
    },
    /// The job punched `--max-cards` cards (a runaway program, or a job that needs a larger
    /// limit); the punch file holds the first `limit` cards.
    #[error("{at}: step {step} ({name}): stopped after punching {}: the job's limit (--max-cards) was reached; the program may be punching in a loop", diag::count(*limit, "card", "cards"))]
    CardLimit {
        /// The step in the job file.
        at: Location,
        /// 1-based step number.
        step: usize,
        /// Step name.
        name: String,
        /// The limit.
        limit: u64,
    },
    /// The job ran for `--timeout` seconds of wall-clock time.
    #[error("{at}: step {step} ({name}): stopped after {seconds} s of wall-clock time (--timeout) and {executed} instructions")]
    Timeout {
        /// The step in the job file.
        at: Location,
        /// 1-based step number.
        step: usize,
        /// Step name.
        name: String,
        /// The timeout.
        seconds: f64,
        /// Instructions executed in the whole job.
        executed: u64,
    },
}

impl JobError {
    /// The process exit code for this error: 1 for a job that ran but failed (expect, limits), 2
    /// for everything else.
    pub fn exit_code(&self) -> i32 {
        match self {
            JobError::Expect { .. }
            | JobError::Limit { .. }
            | JobError::Break { .. }
            | JobError::CardLimit { .. }
            | JobError::Timeout { .. } => 1,
            _ => 2,
        }
    }

    /// The place in a file the error is about (file, line and column), when it has one.
    pub fn location(&self) -> Option<&Location> {
        let at = match self {
            JobError::Job { at, .. }
            | JobError::Read { at, .. }
            | JobError::Deck { at, .. }
            | JobError::Media { at, .. }
            | JobError::Files { at, .. }
            | JobError::Expect { at, .. }
            | JobError::Limit { at, .. }
            | JobError::CardLimit { at, .. }
            | JobError::Timeout { at, .. }
            | JobError::Break { at, .. } => at,
            JobError::Output(_) | JobError::OutDir { .. } | JobError::NoSuchStep { .. } => {
                return None
            }
        };
        (at.line > 0).then_some(at)
    }

    /// The message without its place (see [`JobError::location`]).
    pub fn text(&self) -> String {
        let all = self.to_string();
        match self.location() {
            Some(at) => all
                .strip_prefix(&format!("{at}: "))
                .map(str::to_string)
                .unwrap_or(all),
            None => all,
        }
    }

    /// A job-file error at byte `offset` of the job text.
    pub fn job_at(file: &Path, text: &str, offset: usize, message: impl Into<String>) -> JobError {
        JobError::Job {
            at: Location::at_offset(file, text, offset),
            message: message.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let t = "ab\ncd\nef";
        let p = Path::new("x.toml");
        assert_eq!(Location::at_offset(p, t, 0).to_string(), "x.toml:1:1");
        assert_eq!(Location::at_offset(p, t, 4).to_string(), "x.toml:2:2");
        assert_eq!(Location::at_offset(p, t, 99).to_string(), "x.toml:3:3");
        assert_eq!(Location::file(p).to_string(), "x.toml");
    }

    #[test]
    fn exit_codes() {
        let e = JobError::Deck {
            at: Location::file(Path::new("d")),
            message: "x".into(),
        };
        assert_eq!(e.exit_code(), 2);
        let e = JobError::Expect {
            at: Location::file(Path::new("j")),
            step: 1,
            name: "n".into(),
            what: "w".into(),
        };
        assert_eq!(e.exit_code(), 1);
    }
}
