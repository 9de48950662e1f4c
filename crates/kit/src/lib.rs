//! # kit — where the historical decks are
//!
//! Tests that need the historical kit (SOAP II, its sources, the SIMH reference outputs, the
//! instruction vectors) find it here. The kit is never copied into the repository.
//!
//! Search order: `$IBM650_KIT` (the `decks` folder itself), then `../shared/decks` relative to the
//! workspace root. The software kit of the reference simulator (`sw/`, the 18 kit job files and
//! the reference outputs of four of them) is the `kit` folder beside `decks`: `$IBM650_KIT/../kit`
//! or `../shared/kit` ([`software_dir`], [`software_file`], [`require_software!`]). When the kit is absent a test prints a notice and skips — unless
//! `IBM650_REQUIRE_KIT=1` is set (as `.ci/run` does), in which case it fails, so CI can never skip
//! these tests silently.

use std::path::{Path, PathBuf};

/// The workspace root (the folder holding the top-level `Cargo.toml`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .and_then(Path::parent)
        .expect("kit crate lives in crates/kit")
        .to_path_buf()
}

/// `$IBM650_KIT` when it is set. Set but not a folder, it is ignored with a warning (once per
/// test process), and fails the test under `IBM650_REQUIRE_KIT=1`: a misspelt kit path is not
/// silently replaced by `../shared`.
fn env_kit() -> Option<PathBuf> {
    let dir = std::env::var_os("IBM650_KIT")?;
    let p = PathBuf::from(&dir);
    if p.is_dir() {
        return Some(p);
    }
    if required() {
        panic!(
            "IBM650_KIT={} is not a folder (IBM650_REQUIRE_KIT=1)",
            p.display()
        );
    }
    static WARNED: std::sync::Once = std::sync::Once::new();
    WARNED.call_once(|| {
        eprintln!(
            "WARNING: IBM650_KIT={} is not a folder; ignored (looking in ../shared instead)",
            p.display()
        )
    });
    None
}

/// The kit's `decks` folder if it is present.
pub fn decks_dir() -> Option<PathBuf> {
    if let Some(p) = env_kit() {
        return Some(p);
    }
    let p = workspace_root().join("../shared/decks");
    p.is_dir().then(|| p.canonicalize().unwrap_or(p))
}

/// True when `IBM650_REQUIRE_KIT=1`.
pub fn required() -> bool {
    std::env::var("IBM650_REQUIRE_KIT").is_ok_and(|v| v == "1")
}

/// The path of `rel` inside the kit, or `None` after printing a skip notice. Panics (fails the
/// test) when the kit or the file is missing and [`required`] is set.
pub fn file(rel: &str) -> Option<PathBuf> {
    match decks_dir().map(|d| d.join(rel)) {
        Some(p) if p.exists() => Some(p),
        _ => {
            if required() {
                panic!("IBM650_REQUIRE_KIT=1 but the kit file {rel} was not found (set IBM650_KIT or provide ../shared/decks)");
            }
            eprintln!(
                "NOTICE: kit file {rel} not found (../shared/decks or $IBM650_KIT); test skipped"
            );
            None
        }
    }
}

/// `file()` for a folder.
pub fn folder(rel: &str) -> Option<PathBuf> {
    file(rel).filter(|p| p.is_dir())
}

/// The software kit's folder (`shared/kit`: `sw/`, `jobs/`, `reference/`) if it is present.
pub fn software_dir() -> Option<PathBuf> {
    if let Some(dir) = env_kit() {
        let p = dir.join("../kit");
        if p.is_dir() {
            return Some(p.canonicalize().unwrap_or(p));
        }
    }
    let p = workspace_root().join("../shared/kit");
    p.is_dir().then(|| p.canonicalize().unwrap_or(p))
}

/// The path of `rel` inside the software kit (e.g. `sw/run_it.ini`, `jobs/fds_example.toml`), or
/// `None` after printing a skip notice. Panics (fails the test) when it is missing and
/// [`required`] is set.
pub fn software_file(rel: &str) -> Option<PathBuf> {
    match software_dir().map(|d| d.join(rel)) {
        Some(p) if p.exists() => Some(p),
        _ => {
            if required() {
                panic!("IBM650_REQUIRE_KIT=1 but the software-kit file {rel} was not found (set IBM650_KIT or provide ../shared/kit)");
            }
            eprintln!(
                "NOTICE: software-kit file {rel} not found (../shared/kit or $IBM650_KIT/../kit); test skipped"
            );
            None
        }
    }
}

/// Skip the current test (return) when the software-kit file is absent.
#[macro_export]
macro_rules! require_software {
    ($rel:expr) => {
        match $crate::software_file($rel) {
            Some(p) => p,
            None => return,
        }
    };
}

/// Skip the current test (return) when the kit file is absent.
#[macro_export]
macro_rules! require {
    ($rel:expr) => {
        match $crate::file($rel) {
            Some(p) => p,
            None => return,
        }
    };
}

/// Copy a folder tree (the kit's `sw/`, say) into `to`, every copied file writable: the kit is
/// read-only, and its jobs overwrite the files they rebuild, as the scripts do in `sw/` itself.
pub fn copy_writable(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_writable(&entry.path(), &target)?;
        } else {
            std::fs::copy(entry.path(), &target)?;
            let mut perm = std::fs::metadata(&target)?.permissions();
            #[allow(clippy::permissions_set_readonly_false)]
            perm.set_readonly(false);
            std::fs::set_permissions(&target, perm)?;
        }
    }
    Ok(())
}

/// One of the kit's jobs (`KIT/jobs/JOB.toml`) ready to run as the kit README says: a writable
/// copy of `KIT/sw/` in a fresh folder of the system's temporary folder, the job copied into it
/// as `job.toml`; the folder is removed when this is dropped. `tag` tells apart the folders of
/// one process.
pub struct JobFolder {
    /// The folder (holding `job.toml`).
    pub dir: PathBuf,
}

impl JobFolder {
    /// Make the folder for `job` of the kit at `kit` (the folder holding `sw/` and `jobs/`).
    pub fn new(kit: &Path, job: &str, tag: &str) -> std::io::Result<JobFolder> {
        let dir =
            std::env::temp_dir().join(format!("ibm650-kit-{tag}-{job}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let folder = JobFolder { dir };
        copy_writable(&kit.join("sw"), &folder.dir)?;
        std::fs::copy(
            kit.join("jobs").join(format!("{job}.toml")),
            folder.dir.join("job.toml"),
        )?;
        Ok(folder)
    }
}

impl Drop for JobFolder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
