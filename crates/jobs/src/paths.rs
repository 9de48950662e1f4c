//! Where the files of a job are.
//!
//! * Paths in a job file are relative to the job file's folder (absolute paths are used as they
//!   are).
//! * `kit:REL` names a file of the historical kit: `REL` inside the kit's `decks` folder, which is
//!   `$IBM650_KIT` if set, else the job's `[paths] kit` (relative to the job file), else the first
//!   `shared/decks` folder found in the job file's folder or one of its ancestors (the layout of
//!   this workspace: `../shared/decks` beside the repository). Kit files are only read, never
//!   written.
//! * Outputs go to `--out DIR` when given (created if needed; its parent must exist), else
//!   beside the job file. Folders inside are never created: they must exist.
//! * A file that an earlier step of the same job wrote is read from where it was written.

use crate::error::{JobError, Location};
use crate::schema::PathText;
use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// The prefix that names a file of the historical kit.
pub const KIT_PREFIX: &str = "kit:";

/// A warning when `$IBM650_KIT` is set but is not a folder (it is then ignored): the CLI prints
/// it, so a misspelt kit path is never silently replaced by another kit.
pub fn kit_env_warning() -> Option<String> {
    let dir = std::env::var_os("IBM650_KIT")?;
    let p = PathBuf::from(dir);
    (!p.is_dir()).then(|| {
        format!(
            "IBM650_KIT={} is not a folder; ignored (kit: paths are looked for in the job's [paths] kit, then in shared/decks beside the job)",
            diag::shown(&p.display().to_string())
        )
    })
}

/// The job file's text, for turning spans into file:line:column.
#[derive(Debug, Clone)]
pub struct Source {
    /// The job file.
    pub file: PathBuf,
    /// Its contents.
    pub text: String,
}

impl Source {
    /// The location of a span's start.
    pub fn at(&self, span: std::ops::Range<usize>) -> Location {
        Location::at_offset(&self.file, &self.text, span.start)
    }

    /// An error at the place of a path value.
    pub fn error(&self, span: std::ops::Range<usize>, message: impl Into<String>) -> JobError {
        JobError::Job {
            at: self.at(span),
            message: message.into(),
        }
    }
}

/// Resolves the job's paths and remembers which outputs have been written.
#[derive(Debug, Clone)]
pub struct Paths {
    job_dir: PathBuf,
    out_dir: Option<PathBuf>,
    kit_key: Option<PathBuf>,
    written: HashSet<String>,
}

impl Paths {
    /// Paths for a job file, an optional output folder and the job's `[paths] kit` value.
    pub fn new(job_file: &Path, out_dir: Option<&Path>, kit_key: Option<&str>) -> Paths {
        let job_dir = job_file
            .parent()
            .map(Path::to_path_buf)
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or_else(|| PathBuf::from("."));
        let kit_key = kit_key.map(|k| job_dir.join(k));
        Paths {
            job_dir,
            out_dir: out_dir.map(Path::to_path_buf),
            kit_key,
            written: HashSet::new(),
        }
    }

    /// The kit's `decks` folder, if it can be found.
    pub fn kit_dir(&self) -> Option<PathBuf> {
        if let Some(env) = std::env::var_os("IBM650_KIT") {
            let p = PathBuf::from(env);
            if p.is_dir() {
                return Some(p);
            }
        }
        if let Some(p) = &self.kit_key {
            return p.is_dir().then(|| p.clone());
        }
        let start = std::fs::canonicalize(&self.job_dir).unwrap_or_else(|_| self.job_dir.clone());
        start
            .ancestors()
            .map(|a| a.join("shared").join("decks"))
            .find(|p| p.is_dir())
    }

    /// The file to read for a path written in the job.
    pub fn input(&self, src: &Source, text: &PathText) -> Result<PathBuf, JobError> {
        let rel = text.get_ref();
        if let Some(kit_rel) = rel.strip_prefix(KIT_PREFIX) {
            let kit = self.kit_dir().ok_or_else(|| {
                src.error(
                    text.span(),
                    format!("\"{}\": the kit was not found (set $IBM650_KIT to the kit's decks folder, or [paths] kit in the job){}", diag::shown(rel), kit_env_warning().map(|w| format!("; {w}")).unwrap_or_default()),
                )
            })?;
            return Ok(kit.join(kit_rel));
        }
        if self.written.contains(&normalise(rel)) {
            return Ok(self.output_path(rel));
        }
        Ok(self.job_dir.join(rel))
    }

    /// The file to write for a path written in the job; remembered as written.
    pub fn output(&mut self, src: &Source, text: &PathText) -> Result<PathBuf, JobError> {
        let rel = text.get_ref();
        if rel.starts_with(KIT_PREFIX) {
            return Err(src.error(
                text.span(),
                format!(
                    "\"{}\": kit files are read-only; write outputs to a plain path",
                    diag::shown(rel)
                ),
            ));
        }
        if rel.trim().is_empty() {
            return Err(src.error(text.span(), "empty file name"));
        }
        if let Some(why) = self.out_dir.as_ref().and_then(|_| escapes(rel)) {
            return Err(src.error(
                text.span(),
                format!(
                    "\"{}\" {why}: with --out every output goes inside the --out folder; name it relative to that folder",
                    diag::shown(rel)
                ),
            ));
        }
        self.written.insert(normalise(rel));
        Ok(self.output_path(rel))
    }

    /// Where an output named `rel` goes (without remembering it).
    pub fn output_path(&self, rel: &str) -> PathBuf {
        match &self.out_dir {
            Some(out) => out.join(rel),
            None => self.job_dir.join(rel),
        }
    }

    /// True when `rel` (as written in the job) has been written by an earlier step.
    pub fn was_written(&self, rel: &str) -> bool {
        self.written.contains(&normalise(rel))
    }

    /// Forget that `rel` was written (it was deleted): a later read looks beside the job file
    /// again.
    pub fn forget(&mut self, rel: &str) {
        self.written.remove(&normalise(rel));
    }
}

/// Why an output path would leave the folder it is joined to (`--out`), looking at the path as
/// written: absolute, or climbing above it with `..`. (A link inside the folder that points out
/// of it is followed, as for any path.)
fn escapes(rel: &str) -> Option<&'static str> {
    let mut depth = 0i32;
    for c in Path::new(rel).components() {
        match c {
            std::path::Component::Prefix(_) | std::path::Component::RootDir => {
                return Some("is an absolute path")
            }
            std::path::Component::ParentDir => {
                depth -= 1;
                if depth < 0 {
                    return Some("climbs out of the --out folder");
                }
            }
            std::path::Component::Normal(_) => depth += 1,
            std::path::Component::CurDir => {}
        }
    }
    None
}

/// The key under which an output is remembered: the path text without `./` segments.
fn normalise(rel: &str) -> String {
    let p: PathBuf = Path::new(rel)
        .components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .collect();
    p.to_string_lossy().into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spanned(s: &str) -> PathText {
        #[derive(serde::Deserialize)]
        struct T {
            p: PathText,
        }
        let t: T = toml::from_str(&format!("p = {s:?}")).unwrap();
        t.p
    }

    #[test]
    fn outputs_go_to_out_and_are_read_back_from_there() {
        let src = Source {
            file: "/j/job.toml".into(),
            text: String::new(),
        };
        let mut p = Paths::new(Path::new("/j/job.toml"), Some(Path::new("/o")), None);
        let d = spanned("deck_out.dck");
        assert_eq!(p.input(&src, &d).unwrap(), PathBuf::from("/j/deck_out.dck"));
        assert_eq!(
            p.output(&src, &d).unwrap(),
            PathBuf::from("/o/deck_out.dck")
        );
        let d2 = spanned("./deck_out.dck");
        assert_eq!(
            p.input(&src, &d2).unwrap(),
            PathBuf::from("/o/deck_out.dck")
        );
        assert!(p.output(&src, &spanned("kit:x")).is_err());
        // with --out, every output stays inside it
        for bad in ["/etc/x.dck", "../x.dck", "sub/../../x.dck"] {
            let e = p.output(&src, &spanned(bad)).unwrap_err().to_string();
            assert!(e.contains("inside the --out folder"), "{bad}: {e}");
        }
        assert_eq!(
            p.output(&src, &spanned("sub/../y.dck")).unwrap(),
            PathBuf::from("/o/sub/../y.dck")
        );
        // without --out, paths are used as written
        let mut q = Paths::new(Path::new("/j/job.toml"), None, None);
        assert_eq!(
            q.output(&src, &spanned("../x.dck")).unwrap(),
            PathBuf::from("/j/../x.dck")
        );
        assert_eq!(
            q.output(&src, &spanned("/tmp/x.dck")).unwrap(),
            PathBuf::from("/tmp/x.dck")
        );
    }

    #[test]
    fn kit_key_is_relative_to_the_job() {
        let dir = std::env::temp_dir().join(format!("jobs-paths-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("k")).unwrap();
        let p = Paths::new(&dir.join("job.toml"), None, Some("k"));
        if std::env::var_os("IBM650_KIT").is_none() {
            assert_eq!(p.kit_dir().unwrap(), dir.join("k"));
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
