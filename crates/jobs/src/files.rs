//! Reading decks and writing output files.
//!
//! Outputs are written whole or not at all: the bytes go to a temporary file in the same folder,
//! which is then renamed over the target, so a reader (or a later step) sees the old file or the
//! new one, never a part. (No fsync: this guards against our own errors and interruptions, not
//! against power loss.) Inputs are only ever read.

use crate::error::{JobError, Location};
use cards::Deck;
use std::io::Write;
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

/// Read a file's bytes. `at` is where the file was named.
pub fn read_bytes(path: &Path, at: &Location) -> Result<Vec<u8>, JobError> {
    std::fs::read(path).map_err(|source| JobError::Read {
        at: at.clone(),
        path: path.to_path_buf(),
        source,
    })
}

/// Write `bytes` to `path` atomically (temporary file in the same folder, then rename). Creates
/// the folder if needed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), JobError> {
    let err = |source| JobError::Write {
        path: path.to_path_buf(),
        source,
    };
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(err)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(err)
}

/// Remove an output file if it exists (an empty second half of a split, as SIMH does).
pub fn remove_output(path: &Path) -> Result<(), JobError> {
    match std::fs::remove_file(path) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(source) => Err(JobError::Write {
            path: path.to_path_buf(),
            source,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_whole_file_and_leaves_no_temp() {
        let dir = std::env::temp_dir().join(format!("jobs-files-{}", std::process::id()));
        let p = dir.join("sub").join("a.txt");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(dir.join("sub")).unwrap().collect();
        assert_eq!(names.len(), 1);
        remove_output(&p).unwrap();
        remove_output(&p).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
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
