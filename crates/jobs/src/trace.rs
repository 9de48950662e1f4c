//! The trace file of `--trace FILE` (`-` = standard error): written through a buffer into a
//! temporary file beside FILE and renamed to FILE when the job ends (also when it ends in an
//! error or at a breakpoint: that trace is the one a user wants to read), so a trace file is
//! never seen half-written.

use crate::error::JobError;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Where the trace goes.
#[derive(Debug)]
pub enum TraceFile {
    /// No trace (breakpoints or watchpoints only).
    None,
    /// Standard error.
    Stderr,
    /// A file: its temporary ([`outputs::Stream`], removed on errors and Ctrl-C) and a handle on
    /// it for the inspector's writer.
    File {
        /// The temporary, renamed to the trace file's name when the job ends.
        stream: outputs::Stream,
        /// The open temporary, until [`TraceFile::writer`] hands it out.
        file: Option<std::fs::File>,
    },
}

impl TraceFile {
    /// Open the trace target: `None` = no trace, `-` = standard error, else a file (checked with
    /// the job's other outputs before the job starts).
    pub fn open(path: Option<&Path>) -> Result<TraceFile, JobError> {
        let Some(path) = path else {
            return Ok(TraceFile::None);
        };
        if path == Path::new("-") {
            return Ok(TraceFile::Stderr);
        }
        let stream = outputs::Stream::create(path)?;
        let file = stream.file().map_err(|source| outputs::Error::Write {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(TraceFile::File {
            stream,
            file: Some(file),
        })
    }

    /// The writer the inspector writes the trace to (once).
    pub fn writer(&mut self) -> Option<Box<dyn Write + Send>> {
        match self {
            TraceFile::None => None,
            TraceFile::Stderr => Some(Box::new(BufWriter::new(std::io::stderr()))),
            TraceFile::File { file, .. } => file
                .take()
                .map(|f| Box::new(BufWriter::with_capacity(1 << 16, f)) as Box<dyn Write + Send>),
        }
    }

    /// Flush the inspector's trace and give the file its name.
    pub fn finish(self, inspector: &mut inspect::Inspector) -> Result<(), JobError> {
        let flushed = inspector.finish();
        match self {
            TraceFile::File { stream, .. } => {
                if let Err(source) = flushed {
                    return Err(JobError::Output(outputs::Error::Write {
                        path: stream.path().to_path_buf(),
                        source,
                    }));
                }
                let mut commit = outputs::Commit::new();
                commit.replace(stream.finish()?);
                commit.apply()?;
                Ok(())
            }
            _ => Ok(()),
        }
    }
}

/// Observe the runs of `session` as `options` asks (a trace, breakpoints, watchpoints): the
/// trace file opened and the inspector attached. `None` when nothing is observed.
pub fn observe(
    session: &mut crate::Session,
    options: &crate::RunOptions,
) -> Result<Option<TraceFile>, JobError> {
    if !options.observed() {
        return Ok(None);
    }
    let mut trace = TraceFile::open(options.trace.as_deref())?;
    session.observe(inspect::Inspector::new(
        options.inspect.clone(),
        options.symbols.clone(),
        trace.writer(),
    ));
    Ok(Some(trace))
}

/// Stop observing `session`: the inspector taken back and the trace written whole.
pub fn finish(session: &mut crate::Session, trace: Option<TraceFile>) -> Result<(), JobError> {
    match (session.take_inspector(), trace) {
        (Some(mut ins), Some(t)) => t.finish(&mut ins),
        _ => Ok(()),
    }
}
