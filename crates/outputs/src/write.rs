//! Temporaries, streams and commits: outputs are written whole or not at all.
//!
//! * [`stage`] writes bytes to a temporary beside the target (flushed, fsynced); [`Stream`]
//!   does the same piece by piece, for outputs produced while a program runs.
//! * [`Commit`] renames staged files over their targets (and removes files, for an empty second
//!   half of a split), all together at the end of a step; it holds the interrupt lock while it
//!   renames, so Ctrl-C either comes before the first rename or after the last.
//! * [`write`] is stage + commit for a single file.
//!
//! A symbolic link as target is written through: the file it points to is replaced, the link
//! stays. The new file gets the old one's permissions, or the usual ones (0666 less the umask).

use crate::cleanup;
use crate::plan::folder_of;
use crate::Error;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A temporary file registered for removal on interrupt; removed when dropped unless renamed.
#[derive(Debug)]
pub(crate) struct Temp {
    file: Option<tempfile::NamedTempFile>,
}

impl Temp {
    fn path(&self) -> &Path {
        self.file.as_ref().map_or(Path::new(""), |f| f.path())
    }

    fn file_mut(&mut self) -> &mut std::fs::File {
        self.file.as_mut().expect("a live temporary").as_file_mut()
    }

    /// Rename over `target` (the caller holds the interrupt lock).
    fn persist(mut self, target: &Path, registry: &mut cleanup::Registry) -> std::io::Result<()> {
        let file = self.file.take().expect("a live temporary");
        let path = file.path().to_path_buf();
        match file.persist(target) {
            Ok(_) => {
                registry.forget(&path);
                Ok(())
            }
            Err(e) => {
                // dropping e.file removes the temporary (not through Drop: the caller holds
                // the registry's lock)
                drop(e.file);
                registry.forget(&path);
                Err(e.error)
            }
        }
    }
}

impl Write for Temp {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file_mut().write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file_mut().flush()
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        if let Some(f) = self.file.take() {
            let path = f.path().to_path_buf();
            drop(f);
            cleanup::forget(&path);
        }
    }
}

/// Where the bytes for `path` really go: through a symbolic link to its target.
fn real_target(path: &Path) -> PathBuf {
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
        }
        _ => path.to_path_buf(),
    }
}

/// A new temporary for `target` in `dir`, named `.NAME.ibm650-PID-XXXXXX.tmp`, after removing
/// stale temporaries of `target` left by processes that are gone.
pub(crate) fn temporary(target: &Path, dir: &Path) -> std::io::Result<Temp> {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    cleanup::remove_stale(dir, &name);
    let prefix = format!(".{name}.{}", cleanup::tag());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp").rand_bytes(6);
    #[cfg(unix)]
    let perms = {
        use std::os::unix::fs::PermissionsExt;
        std::fs::metadata(target)
            .map(|m| m.permissions())
            .unwrap_or_else(|_| std::fs::Permissions::from_mode(0o666))
    };
    #[cfg(unix)]
    builder.permissions(perms);
    let mut registry = cleanup::lock();
    let file = builder.tempfile_in(dir)?;
    registry.remember(file.path());
    Ok(Temp { file: Some(file) })
}

fn write_error(path: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |source| Error::Write {
        path: path.to_path_buf(),
        source,
    }
}

/// An output written to its temporary, ready to be renamed over the target by a [`Commit`].
/// Dropped without a commit, the temporary is removed and the target left as it was.
#[derive(Debug)]
pub struct Staged {
    target: PathBuf,
    shown: PathBuf,
    temp: Temp,
}

impl Staged {
    /// The output as it was named.
    pub fn path(&self) -> &Path {
        &self.shown
    }
}

/// Write `bytes` to a temporary for `path` (flushed and fsynced).
pub fn stage(path: &Path, bytes: &[u8]) -> Result<Staged, Error> {
    let mut s = Stream::create(path)?;
    s.write(bytes)?;
    s.finish()
}

/// An output written piece by piece to its temporary (buffered); [`Stream::finish`] gives the
/// [`Staged`] file, [`Stream::snapshot`] a staged copy of what was written so far.
#[derive(Debug)]
pub struct Stream {
    target: PathBuf,
    shown: PathBuf,
    out: BufWriter<Temp>,
    bytes: u64,
}

impl Stream {
    /// Open a temporary for `path`. The folder must exist (see [`crate::Plan`]).
    pub fn create(path: &Path) -> Result<Stream, Error> {
        let target = real_target(path);
        let temp = temporary(&target, &folder_of(&target)).map_err(write_error(path))?;
        Ok(Stream {
            target,
            shown: path.to_path_buf(),
            out: BufWriter::with_capacity(64 * 1024, temp),
            bytes: 0,
        })
    }

    /// Append bytes.
    pub fn write(&mut self, bytes: &[u8]) -> Result<(), Error> {
        self.bytes += bytes.len() as u64;
        self.out.write_all(bytes).map_err(write_error(&self.shown))
    }

    /// Bytes written so far.
    pub fn len(&self) -> u64 {
        self.bytes
    }

    /// True when nothing has been written.
    pub fn is_empty(&self) -> bool {
        self.bytes == 0
    }

    /// The output as it was named.
    pub fn path(&self) -> &Path {
        &self.shown
    }

    /// Another handle on the temporary (appending where this stream's own writes end, once
    /// they are flushed): for a writer that must own its file, such as the trace's. What is
    /// written through it is committed with the stream.
    pub fn file(&self) -> std::io::Result<std::fs::File> {
        self.out
            .get_ref()
            .file
            .as_ref()
            .expect("a live temporary")
            .as_file()
            .try_clone()
    }

    /// Flush and fsync; the temporary is ready to be committed.
    pub fn finish(self) -> Result<Staged, Error> {
        let shown = self.shown.clone();
        let err = write_error(&shown);
        let mut temp = self.out.into_inner().map_err(|e| err(e.into_error()))?;
        temp.file_mut().sync_all().map_err(&err)?;
        Ok(Staged {
            target: self.target,
            shown: self.shown,
            temp,
        })
    }

    /// A staged copy of everything written so far (the stream goes on): for a punch file that
    /// stays attached after a step, whose target must hold the cards punched until then.
    pub fn snapshot(&mut self) -> Result<Staged, Error> {
        let err = write_error(&self.shown);
        self.out.flush().map_err(&err)?;
        let mut copy = temporary(&self.target, &folder_of(&self.target)).map_err(&err)?;
        let mut from = std::fs::File::open(self.out.get_ref().path()).map_err(&err)?;
        std::io::copy(&mut from, copy.file_mut()).map_err(&err)?;
        copy.file_mut().sync_all().map_err(&err)?;
        Ok(Staged {
            target: self.target.clone(),
            shown: self.shown.clone(),
            temp: copy,
        })
    }
}

#[derive(Debug)]
enum Change {
    Replace(Staged),
    Remove(PathBuf),
}

/// What a [`Commit`] did.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Applied {
    /// Files replaced (as named), in order.
    pub written: Vec<PathBuf>,
    /// Existing files removed (as named); a removal of a file that was not there is not listed.
    pub removed: Vec<PathBuf>,
}

/// Files replaced (and removed) together at the end of a step.
#[derive(Debug, Default)]
pub struct Commit {
    changes: Vec<Change>,
}

impl Commit {
    /// Nothing yet.
    pub fn new() -> Commit {
        Commit::default()
    }

    /// Rename this staged file over its target when applied.
    pub fn replace(&mut self, staged: Staged) -> &mut Commit {
        self.changes.push(Change::Replace(staged));
        self
    }

    /// Remove this file when applied (if it exists).
    pub fn remove(&mut self, path: impl Into<PathBuf>) -> &mut Commit {
        self.changes.push(Change::Remove(path.into()));
        self
    }

    /// Rename every staged file over its target, then remove the files to remove, then fsync
    /// the folders. Stops at the first failure (the temporaries not yet renamed are removed).
    pub fn apply(self) -> Result<Applied, Error> {
        let mut done = Applied::default();
        let mut folders: Vec<PathBuf> = Vec::new();
        let mut changes = self.changes;
        changes.sort_by_key(|c| matches!(c, Change::Remove(_)));
        let mut pending = changes.into_iter();
        let mut failure = None;
        let mut registry = cleanup::lock();
        for change in pending.by_ref() {
            match change {
                Change::Replace(s) => {
                    if let Err(e) = s.temp.persist(&s.target, &mut registry) {
                        failure = Some(write_error(&s.shown)(e));
                        break;
                    }
                    let dir = folder_of(&s.target);
                    if !folders.contains(&dir) {
                        folders.push(dir);
                    }
                    done.written.push(s.shown);
                }
                Change::Remove(p) => match std::fs::remove_file(real_target(&p)) {
                    Ok(()) => done.removed.push(p),
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                    Err(source) => {
                        failure = Some(Error::Remove { path: p, source });
                        break;
                    }
                },
            }
        }
        // the temporaries not renamed are removed after the lock is released (their Drop
        // takes it)
        drop(registry);
        drop(pending);
        for dir in folders {
            sync_folder(&dir);
        }
        match failure {
            Some(e) => Err(e),
            None => Ok(done),
        }
    }
}

/// Make the renames durable (best effort: not every platform can open a folder).
fn sync_folder(dir: &Path) {
    #[cfg(unix)]
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}

/// Write one file whole: [`stage`], then a [`Commit`] of it alone.
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let mut c = Commit::new();
    c.replace(stage(path, bytes)?);
    c.apply().map(drop)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(d: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn staged_files_replace_their_targets_together() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        std::fs::write(&a, "old a").unwrap();
        std::fs::write(&b, "old b").unwrap();
        let sa = stage(&a, b"new a").unwrap();
        let sb = stage(&b, b"new b").unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), b"old a", "nothing renamed yet");
        assert_eq!(names(dir.path()).len(), 4);
        let mut c = Commit::new();
        c.replace(sa).replace(sb).remove(dir.path().join("gone"));
        let done = c.apply().unwrap();
        assert_eq!(done.written, vec![a.clone(), b.clone()]);
        assert!(done.removed.is_empty());
        assert_eq!(std::fs::read(&b).unwrap(), b"new b");
        assert_eq!(names(dir.path()), ["a", "b"]);
    }

    #[test]
    fn a_dropped_stage_leaves_the_target_and_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a");
        std::fs::write(&a, "old").unwrap();
        drop(stage(&a, b"new").unwrap());
        let mut s = Stream::create(&a).unwrap();
        s.write(b"part").unwrap();
        drop(s);
        assert_eq!(std::fs::read(&a).unwrap(), b"old");
        assert_eq!(names(dir.path()), ["a"]);
    }

    #[test]
    fn streams_snapshot_and_go_on() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("punch.dck");
        let mut s = Stream::create(&p).unwrap();
        s.write(b"1\n").unwrap();
        write_all(s.snapshot().unwrap());
        assert_eq!(std::fs::read(&p).unwrap(), b"1\n");
        s.write(b"2\n").unwrap();
        assert_eq!(s.len(), 4);
        write_all(s.finish().unwrap());
        assert_eq!(std::fs::read(&p).unwrap(), b"1\n2\n");
        assert_eq!(names(dir.path()), ["punch.dck"]);
    }

    fn write_all(s: Staged) {
        let mut c = Commit::new();
        c.replace(s);
        c.apply().unwrap();
    }

    #[test]
    fn removal_is_reported_only_for_an_existing_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("second.dck");
        std::fs::write(&p, "x").unwrap();
        let mut c = Commit::new();
        c.remove(&p);
        assert_eq!(c.apply().unwrap().removed, vec![p.clone()]);
        assert!(!p.exists());
    }

    #[cfg(unix)]
    #[test]
    fn links_are_written_through_and_modes_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real");
        std::fs::write(&real, "old").unwrap();
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o640)).unwrap();
        let link = dir.path().join("link");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
        let mode = std::fs::metadata(&real).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        write(&dir.path().join("fresh"), b"x").unwrap();
        let mode = std::fs::metadata(dir.path().join("fresh"))
            .unwrap()
            .permissions()
            .mode();
        assert_ne!(mode & 0o044, 0, "not the 0600 of a raw temporary");
    }
}
