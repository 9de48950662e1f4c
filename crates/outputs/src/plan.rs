//! The checks made before any work starts.
//!
//! A [`Plan`] collects the inputs and outputs of one command (or one job: the `jobs` crate
//! registers every file every step reads and writes) with a role each, for the message, and
//! [`Plan::check`] refuses, naming both files: an output that is an input, two outputs that are
//! the same file, an output whose folder does not exist or is not writable, an output that is a
//! folder or an existing read-only file.

use crate::id::FileId;
use crate::Error;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
struct Entry {
    path: PathBuf,
    role: String,
    id: FileId,
}

/// The files of one command or job, checked together by [`Plan::check`].
#[derive(Debug, Clone, Default)]
pub struct Plan {
    inputs: Vec<Entry>,
    outputs: Vec<Entry>,
}

impl Plan {
    /// An empty plan.
    pub fn new() -> Plan {
        Plan::default()
    }

    /// Register a file the work reads (`role`: how to name it in a message, e.g. `the source`).
    pub fn input(&mut self, path: impl AsRef<Path>, role: impl Into<String>) -> &mut Plan {
        let path = path.as_ref().to_path_buf();
        self.inputs.push(Entry {
            id: FileId::of(&path),
            path,
            role: role.into(),
        });
        self
    }

    /// Register a file the work writes (`role`, e.g. `-o` or `the punch file of step 2`).
    pub fn output(&mut self, path: impl AsRef<Path>, role: impl Into<String>) -> &mut Plan {
        let path = path.as_ref().to_path_buf();
        self.outputs.push(Entry {
            id: FileId::of(&path),
            path,
            role: role.into(),
        });
        self
    }

    /// The outputs registered, in order.
    pub fn outputs(&self) -> impl Iterator<Item = &Path> {
        self.outputs.iter().map(|e| e.path.as_path())
    }

    /// Check everything (see the module docs); the first problem found is the error.
    pub fn check(&self) -> Result<(), Error> {
        for (k, o) in self.outputs.iter().enumerate() {
            if let Some(i) = self.inputs.iter().find(|i| i.id == o.id) {
                return Err(Error::OutputIsInput {
                    output: o.path.clone(),
                    role: o.role.clone(),
                    input: i.path.clone(),
                    input_role: i.role.clone(),
                });
            }
            if let Some(other) = self.outputs[..k].iter().find(|p| p.id == o.id) {
                return Err(Error::SameOutput {
                    path: o.path.clone(),
                    role: o.role.clone(),
                    other: other.path.clone(),
                    other_role: other.role.clone(),
                });
            }
        }
        let mut probed: Vec<PathBuf> = Vec::new();
        for o in &self.outputs {
            let dir = check_place(&o.path)?;
            if !probed.contains(&dir) {
                probe(&o.path, &dir)?;
                probed.push(dir);
            }
        }
        Ok(())
    }
}

/// Check one output location on its own: its folder exists and is writable, and it is not a
/// folder or a read-only file.
pub fn check_location(path: &Path) -> Result<(), Error> {
    let dir = check_place(path)?;
    probe(path, &dir)
}

/// The folder of an output (`.` for a bare name).
pub(crate) fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The checks that need no writing; returns the folder.
fn check_place(path: &Path) -> Result<PathBuf, Error> {
    if path.file_name().is_none() || path.as_os_str().to_string_lossy().ends_with('/') {
        return Err(Error::NotAFile {
            path: path.to_path_buf(),
            what: "names a folder, not a file",
        });
    }
    let dir = folder_of(path);
    if !dir.is_dir() {
        if dir.exists() {
            return Err(Error::NotAFile {
                path: path.to_path_buf(),
                what: "its folder is not a folder",
            });
        }
        let folder = dir
            .ancestors()
            .filter(|a| !a.as_os_str().is_empty() && !a.exists())
            .last()
            .unwrap_or(&dir)
            .to_path_buf();
        return Err(Error::MissingFolder {
            path: path.to_path_buf(),
            folder,
        });
    }
    if let Ok(m) = std::fs::metadata(path) {
        if m.is_dir() {
            return Err(Error::NotAFile {
                path: path.to_path_buf(),
                what: "is a folder, not a file",
            });
        }
        if m.permissions().readonly() {
            return Err(Error::ReadOnly {
                path: path.to_path_buf(),
            });
        }
    }
    Ok(dir)
}

/// Create and remove a temporary in the output's folder: the real test of writability.
fn probe(path: &Path, dir: &Path) -> Result<(), Error> {
    crate::write::temporary(path, dir)
        .map(drop)
        .map_err(|source| Error::Write {
            path: path.to_path_buf(),
            source,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_name_both_files() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let src = d.join("s.soap");
        std::fs::write(&src, "x").unwrap();
        let e = Plan::new()
            .input(&src, "the source")
            .output(d.join("./s.soap"), "-o")
            .check()
            .unwrap_err();
        let s = e.to_string();
        assert!(s.contains("-o is the same file as the source"), "{s}");
        let e = Plan::new()
            .output(d.join("a"), "-o")
            .output(d.join("a"), "--listing")
            .check()
            .unwrap_err();
        assert!(matches!(e, Error::SameOutput { .. }), "{e}");
        let e = Plan::new()
            .output(d.join("typo/sub/x.dck"), "-o")
            .check()
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "{}: the folder {} does not exist",
                d.join("typo/sub/x.dck").display(),
                d.join("typo").display()
            )
        );
        assert!(!d.join("typo").exists());
        let e = Plan::new().output(d, "-o").check().unwrap_err();
        assert!(matches!(e, Error::NotAFile { .. }), "{e}");
        Plan::new()
            .input(&src, "the source")
            .output(d.join("ok.dck"), "-o")
            .check()
            .unwrap();
        // the probe left nothing behind
        assert_eq!(std::fs::read_dir(d).unwrap().count(), 1);
    }

    #[test]
    fn a_read_only_target_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("ro.dck");
        std::fs::write(&p, "x").unwrap();
        let mut perm = std::fs::metadata(&p).unwrap().permissions();
        perm.set_readonly(true);
        std::fs::set_permissions(&p, perm).unwrap();
        assert!(matches!(check_location(&p), Err(Error::ReadOnly { .. })));
    }
}
