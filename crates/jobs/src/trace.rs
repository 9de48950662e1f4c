//! The trace file of `--trace FILE` (`-` = standard error): written through a buffer into a
//! temporary file beside FILE and renamed to FILE when the job ends (also when it ends in an
//! error or at a breakpoint: that trace is the one a user wants to read), so a trace file is
//! never seen half-written.

use crate::error::JobError;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Where the trace goes.
#[derive(Debug)]
pub enum TraceFile {
    /// No trace (breakpoints or watchpoints only).
    None,
    /// Standard error.
    Stderr,
    /// A file: the temporary one being written and the final name.
    File {
        /// The temporary file.
        temp: PathBuf,
        /// The trace file's name.
        path: PathBuf,
        /// The open temporary file, until [`TraceFile::writer`] hands it out.
        file: Option<std::fs::File>,
    },
}

impl TraceFile {
    /// Open the trace target: `None` = no trace, `-` = standard error, else a file.
    pub fn open(path: Option<&Path>) -> Result<TraceFile, JobError> {
        let Some(path) = path else {
            return Ok(TraceFile::None);
        };
        if path == Path::new("-") {
            return Ok(TraceFile::Stderr);
        }
        let dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_else(|| "trace".into());
        let temp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
        let file = std::fs::File::create(&temp).map_err(|source| JobError::Write {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(TraceFile::File {
            temp,
            path: path.to_path_buf(),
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
            TraceFile::File { temp, path, .. } => {
                if let Err(source) = flushed {
                    let _ = std::fs::remove_file(&temp);
                    return Err(JobError::Write { path, source });
                }
                std::fs::rename(&temp, &path).map_err(|source| {
                    let _ = std::fs::remove_file(&temp);
                    JobError::Write { path, source }
                })
            }
            _ => Ok(()),
        }
    }
}
