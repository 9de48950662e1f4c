//! What "the same file" means: the canonical path (symbolic links, `.` and `..` resolved), or,
//! for two files that both exist, the same device and inode (hard links; Unix only).
//!
//! A file that does not exist yet is identified by its folder's canonical path and its name, so
//! `out/x.dck` and `./out/../out/x.dck` are the same output before either is written.

use std::path::{Path, PathBuf};

/// The identity of a file, existing or not.
#[derive(Clone, Debug, Eq)]
pub struct FileId {
    /// The canonical path (of the folder, plus the name, when the file does not exist).
    pub canonical: PathBuf,
    /// (device, inode) when the file exists (Unix).
    pub node: Option<(u64, u64)>,
}

impl PartialEq for FileId {
    fn eq(&self, other: &FileId) -> bool {
        self.canonical == other.canonical || (self.node.is_some() && self.node == other.node)
    }
}

impl FileId {
    /// The identity of `path`. A path whose folder does not exist is identified by its absolute
    /// lexical form (such an output is refused by [`crate::check_location`] anyway).
    pub fn of(path: &Path) -> FileId {
        if let Ok(canonical) = std::fs::canonicalize(path) {
            let node = std::fs::metadata(&canonical).ok().and_then(|m| node_of(&m));
            return FileId { canonical, node };
        }
        let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
        let canonical = match (absolute.parent(), absolute.file_name()) {
            (Some(dir), Some(name)) => std::fs::canonicalize(dir)
                .map(|d| d.join(name))
                .unwrap_or(absolute.clone()),
            _ => absolute.clone(),
        };
        FileId {
            canonical,
            node: None,
        }
    }
}

#[cfg(unix)]
fn node_of(m: &std::fs::Metadata) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    Some((m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn node_of(_: &std::fs::Metadata) -> Option<(u64, u64)> {
    None
}

/// True when `a` and `b` are the same file (see [`FileId`]).
pub fn same_file(a: &Path, b: &Path) -> bool {
    FileId::of(a) == FileId::of(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_links_and_hard_links_are_the_same_file() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        std::fs::create_dir(d.join("sub")).unwrap();
        let x = d.join("x.dck");
        std::fs::write(&x, "1\n").unwrap();
        assert!(same_file(&x, &d.join("sub").join("..").join("x.dck")));
        assert!(same_file(&x, &d.join(".").join("x.dck")));
        assert!(!same_file(&x, &d.join("y.dck")));
        // not yet existing files: by folder and name
        assert!(same_file(&d.join("new"), &d.join("sub/../new")));
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(&x, d.join("link")).unwrap();
            assert!(same_file(&x, &d.join("link")));
            std::fs::hard_link(&x, d.join("hard")).unwrap();
            assert!(same_file(&x, &d.join("hard")));
        }
    }
}
