//! # outputs — the one owner of output files
//!
//! Every file a command or a job writes goes through this crate, so every output gets the same
//! guarantees (docs/ARCHITECTURE.md, "Output files"):
//!
//! 1. **Checked before any work starts** ([`Plan`]): an output is never an input of the same
//!    command or job (compared by canonical path *and* by device/inode, so `./x`, `../d/x`,
//!    symbolic and hard links all count); two outputs are never the same file; the folder of
//!    every output exists (outputs never create folders: a typo is an error naming the missing
//!    folder) and is writable (a probe temporary is created and removed there); an existing
//!    target is a file and not read-only.
//! 2. **Written whole or not at all** ([`stage`], [`Stream`], [`Commit`]): the bytes go to a
//!    temporary file in the target's folder (`tempfile`), which is flushed and fsynced, then
//!    renamed over the target (and the folder fsynced). When a step replaces several files, all
//!    temporaries are written first and then renamed one after the other in a [`Commit`]; a
//!    crash *between* two renames leaves the first targets new and the others old, with the
//!    remaining temporaries beside them (removed by the next run, point 4).
//! 3. **Streamed when large** ([`Stream`]): punched cards and print lines are appended to the
//!    temporary file as they are produced, so memory does not grow with the output.
//! 4. **No litter**: temporaries are removed on every error path (drop), and on Ctrl-C or
//!    SIGTERM once [`remove_temporaries_on_interrupt`] is installed (the CLI does it first
//!    thing). Temporaries are named `.NAME.ibm650-PID-XXXXXX.tmp`; one whose process is gone (a
//!    crash, a `kill -9`) is removed the next time that output is written.
//!
//! ```
//! # let dir = tempfile::tempdir().unwrap();
//! # let (src, out) = (dir.path().join("s.soap"), dir.path().join("s.dck"));
//! # std::fs::write(&src, "x").unwrap();
//! // before the work: register inputs and outputs, then check them all at once
//! let mut plan = outputs::Plan::new();
//! plan.input(&src, "the source").output(&out, "-o");
//! plan.check()?;
//! // the work ... then write (several files: stage each, then one Commit)
//! let mut commit = outputs::Commit::new();
//! commit.replace(outputs::stage(&out, b"deck\n")?);
//! let done = commit.apply()?;
//! assert_eq!(done.written, vec![out.clone()]);
//! // an output that is an input is refused before anything is written
//! let mut plan = outputs::Plan::new();
//! plan.input(&src, "the source").output(&src, "-o");
//! assert!(matches!(plan.check(), Err(outputs::Error::OutputIsInput { .. })));
//! # Ok::<(), outputs::Error>(())
//! ```
//!
//! Modules: [`id`] (what "the same file" means), [`plan`] (the checks), [`write`] (temporaries,
//! streams, commits), [`cleanup`] (interrupts and stale temporaries).

pub mod cleanup;
pub mod id;
pub mod plan;
pub mod write;

pub use cleanup::{interrupt_to, remove_temporaries_on_interrupt};
pub use id::{same_file, FileId};
pub use plan::{check_location, Plan};
pub use write::{stage, write, Applied, Commit, Staged, Stream};

use std::path::PathBuf;

/// Why an output cannot be (or was not) written. Every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An output is the same file as an input of the same command or job.
    #[error("{}: {role} is the same file as {input_role} ({}); refusing to overwrite an input", output.display(), input.display())]
    OutputIsInput {
        /// The output as given.
        output: PathBuf,
        /// What the output is (`-o`, `--listing`, `the punch file of step 2`).
        role: String,
        /// The input as given.
        input: PathBuf,
        /// What the input is (`the source`, `a reader deck of step 2`).
        input_role: String,
    },
    /// Two outputs of the same command or step are the same file.
    #[error("{}: {role} and {other_role} ({}) are the same file; give each output its own file", path.display(), other.display())]
    SameOutput {
        /// One output.
        path: PathBuf,
        /// Its role.
        role: String,
        /// The other output.
        other: PathBuf,
        /// Its role.
        other_role: String,
    },
    /// The folder an output goes in does not exist (outputs never create folders).
    #[error("{}: the folder {} does not exist", path.display(), folder.display())]
    MissingFolder {
        /// The output.
        path: PathBuf,
        /// The first folder of its path that does not exist.
        folder: PathBuf,
    },
    /// The output names a folder (or its parent is not a folder).
    #[error("{}: {what}", path.display())]
    NotAFile {
        /// The output.
        path: PathBuf,
        /// What it is instead.
        what: &'static str,
    },
    /// The existing target is read-only.
    #[error("{}: the file is read-only; not replacing it", path.display())]
    ReadOnly {
        /// The output.
        path: PathBuf,
    },
    /// Writing (a temporary, the rename, the probe of the folder) failed.
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        /// The output.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// Removing an existing output (an empty second half of a split) failed.
    #[error("{}: cannot remove: {source}", path.display())]
    Remove {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
}

impl Error {
    /// The output file the error is about.
    pub fn path(&self) -> &std::path::Path {
        match self {
            Error::OutputIsInput { output: p, .. }
            | Error::SameOutput { path: p, .. }
            | Error::MissingFolder { path: p, .. }
            | Error::NotAFile { path: p, .. }
            | Error::ReadOnly { path: p }
            | Error::Write { path: p, .. }
            | Error::Remove { path: p, .. } => p,
        }
    }
}
