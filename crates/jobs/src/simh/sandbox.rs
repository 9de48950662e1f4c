//! `ibm650 simh --sandbox DIR`: every file and folder a script names stays inside DIR.
//!
//! A SIMH script can `cd` anywhere, attach, detach and delete any file, `do` any script and
//! name files in `carddeck` and `if -f`. With a sandbox, every such name is resolved — relative
//! to the script's current folder, symbolic links followed component by component, `..` taken
//! after the link it follows — to a real path, and a path that is not inside the sandbox folder
//! is refused with an error naming it (`… is outside the sandbox DIR`); the command then fails
//! as any SIMH command does (reported, the script goes on). The resolved path is the one used,
//! so what was checked is what is opened. `kit:` names are refused too (the kit is outside).
//!
//! It is for running scripts one does not trust to stay in their folder (the fuzzer runs every
//! mutated script in one). It is not a security boundary against a process that changes the
//! folder's links while the script runs.

use std::path::{Component, Path, PathBuf};

/// A folder that a script's paths must stay inside.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sandbox {
    root: PathBuf,
}

impl Sandbox {
    /// The sandbox of folder `dir` (which must exist).
    pub fn new(dir: &Path) -> Result<Sandbox, String> {
        let root = std::fs::canonicalize(dir)
            .map_err(|e| format!("the sandbox {}: {e}", dir.display()))?;
        if !root.is_dir() {
            return Err(format!("the sandbox {} is not a folder", dir.display()));
        }
        Ok(Sandbox { root })
    }

    /// The sandbox folder (its real path).
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The real path of `path` if it is inside the sandbox (the folder itself included), else
    /// an error naming it. `path` need not exist (an output to create); what exists of it is
    /// resolved through its links.
    pub fn check(&self, path: &Path) -> Result<PathBuf, String> {
        let real = resolve(path).map_err(|e| format!("{}: {e}", shown(path)))?;
        if real.starts_with(&self.root) {
            Ok(real)
        } else {
            Err(format!(
                "{} is outside the sandbox {} (--sandbox): refused",
                shown(path),
                self.root.display()
            ))
        }
    }
}

fn shown(path: &Path) -> String {
    diag::shown(&path.display().to_string())
}

/// The most links followed in one path (a loop of links is an error, as for the OS).
const MAX_LINKS: usize = 40;

/// `path` made absolute and real: each component in turn, a link replaced by its target (read
/// relative to the link's folder), `..` the parent of the real path so far; once a component
/// does not exist, the rest is taken as written (`..` then drops the component before it).
fn resolve(path: &Path) -> std::io::Result<PathBuf> {
    let mut todo: Vec<PathBuf> = Vec::new();
    let start = if path.is_absolute() {
        PathBuf::new()
    } else {
        std::fs::canonicalize(".")?
    };
    push_components(&mut todo, path);
    let mut real = start;
    let mut links = 0;
    let mut exists = true;
    while let Some(c) = todo.pop() {
        let name = c.as_os_str();
        if c == Path::new("/") {
            real = PathBuf::from("/");
        } else if name == ".." {
            real.pop();
        } else if name != "." {
            real.push(&c);
            if exists {
                match std::fs::symlink_metadata(&real) {
                    Ok(m) if m.file_type().is_symlink() => {
                        links += 1;
                        if links > MAX_LINKS {
                            return Err(std::io::Error::other("too many levels of links"));
                        }
                        let target = std::fs::read_link(&real)?;
                        real.pop();
                        push_components(&mut todo, &target);
                    }
                    Ok(_) => {}
                    Err(_) => exists = false,
                }
            }
        }
    }
    Ok(real)
}

/// Push `path`'s components on the stack so that the first is popped first (`/` for a root).
fn push_components(todo: &mut Vec<PathBuf>, path: &Path) {
    let mut parts: Vec<PathBuf> = Vec::new();
    for c in path.components() {
        match c {
            Component::RootDir | Component::Prefix(_) => {
                parts.clear();
                parts.push(PathBuf::from("/"));
            }
            Component::CurDir => {}
            Component::ParentDir => parts.push(PathBuf::from("..")),
            Component::Normal(n) => parts.push(PathBuf::from(n)),
        }
    }
    todo.extend(parts.into_iter().rev());
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("jobs-sandbox-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("box/sub")).unwrap();
        std::fs::write(d.join("outside.dck"), "1\n").unwrap();
        std::fs::write(d.join("box/in.dck"), "1\n").unwrap();
        d
    }

    #[test]
    fn paths_inside_are_resolved_and_outside_refused() {
        let d = scratch("check");
        let sb = Sandbox::new(&d.join("box")).unwrap();
        let root = sb.root().to_path_buf();
        assert_eq!(
            sb.check(&d.join("box/in.dck")).unwrap(),
            root.join("in.dck")
        );
        assert_eq!(
            sb.check(&d.join("box/sub/../sub/./new.dck")).unwrap(),
            root.join("sub/new.dck"),
            "an output that does not exist yet"
        );
        assert_eq!(sb.check(&d.join("box")).unwrap(), root);
        assert_eq!(
            sb.check(&d.join("box/nothing/../in.dck")).unwrap(),
            root.join("in.dck")
        );
        for escape in [
            "box/../outside.dck",
            "box/sub/../../outside.dck",
            "box/../box2",
        ] {
            let e = sb.check(&d.join(escape)).unwrap_err();
            assert!(e.contains("is outside the sandbox"), "{escape}: {e}");
            assert!(e.contains("refused"), "{e}");
        }
        assert!(sb.check(Path::new("/etc/passwd")).is_err());
        assert!(sb.check(Path::new("/")).is_err());
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn links_are_followed_before_the_check() {
        let d = scratch("links");
        let b = d.join("box");
        std::os::unix::fs::symlink(d.join("outside.dck"), b.join("out.dck")).unwrap();
        std::os::unix::fs::symlink(&d, b.join("up")).unwrap();
        std::os::unix::fs::symlink("sub", b.join("down")).unwrap();
        std::os::unix::fs::symlink("loop", b.join("loop")).unwrap();
        let sb = Sandbox::new(&b).unwrap();
        let root = sb.root().to_path_buf();
        assert!(
            sb.check(&b.join("out.dck")).is_err(),
            "a link to a file outside"
        );
        assert!(
            sb.check(&b.join("up/box/in.dck")).is_ok(),
            "out and back in"
        );
        assert!(sb.check(&b.join("up/outside.dck")).is_err());
        assert_eq!(
            sb.check(&b.join("down/x.dck")).unwrap(),
            root.join("sub/x.dck")
        );
        // `down/..` is the parent of the link's target (sub), the sandbox itself
        assert_eq!(
            sb.check(&b.join("down/../in.dck")).unwrap(),
            root.join("in.dck")
        );
        let e = sb.check(&b.join("loop")).unwrap_err();
        assert!(e.contains("too many levels of links"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn the_sandbox_must_be_a_folder() {
        let d = scratch("new");
        assert!(Sandbox::new(&d.join("nothing")).is_err());
        let e = Sandbox::new(&d.join("outside.dck")).unwrap_err();
        assert!(e.contains("is not a folder"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
