//! No temporary left behind: the registry of live temporaries (removed on Ctrl-C / SIGTERM), and
//! the removal of stale temporaries of processes that are gone.
//!
//! Temporaries are named `.NAME.ibm650-PID-XXXXXX.tmp`. Before a new temporary for `NAME` is
//! made, every `.NAME.ibm650-PID-*.tmp` whose process no longer exists is removed, and so is the
//! `.NAME.PID.tmp` form that earlier versions left. Whether a process exists is read from
//! `/proc` (Linux); where there is no `/proc`, stale temporaries are left alone.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, Once};

/// The live temporaries of this process.
#[derive(Debug, Default)]
pub(crate) struct Registry {
    live: HashSet<PathBuf>,
}

impl Registry {
    pub(crate) fn remember(&mut self, p: &Path) {
        self.live.insert(p.to_path_buf());
    }
    pub(crate) fn forget(&mut self, p: &Path) {
        self.live.remove(p);
    }
}

static REGISTRY: Mutex<Option<Registry>> = Mutex::new(None);

/// The registry, locked (a poisoned lock is still used: the set stays valid).
pub(crate) struct Locked(MutexGuard<'static, Option<Registry>>);

impl std::ops::Deref for Locked {
    type Target = Registry;
    fn deref(&self) -> &Registry {
        self.0.as_ref().expect("initialised by lock()")
    }
}

impl std::ops::DerefMut for Locked {
    fn deref_mut(&mut self) -> &mut Registry {
        self.0.as_mut().expect("initialised by lock()")
    }
}

pub(crate) fn lock() -> Locked {
    let mut g = REGISTRY.lock().unwrap_or_else(|e| e.into_inner());
    g.get_or_insert_with(Registry::default);
    Locked(g)
}

pub(crate) fn forget(p: &Path) {
    lock().forget(p);
}

/// The part of a temporary's name after `.NAME.`, up to the random part: `ibm650-PID-`.
pub(crate) fn tag() -> String {
    format!("ibm650-{}-", std::process::id())
}

/// Where an interrupt goes instead of ending the process, while one is set ([`interrupt_to`]).
static INTERRUPT_KEY: Mutex<Option<Arc<AtomicBool>>> = Mutex::new(None);

/// While `key` is `Some`, Ctrl-C / SIGTERM set it instead of ending the process (the console's
/// STOP key while the machine runs; no output is being written then); `None` restores the
/// usual handling. A second interrupt while the key is still set (nobody took the first) ends
/// the process as usual.
pub fn interrupt_to(key: Option<Arc<AtomicBool>>) {
    *INTERRUPT_KEY.lock().unwrap_or_else(|e| e.into_inner()) = key;
}

/// Install the Ctrl-C / SIGTERM handler (once per process): it removes every live temporary,
/// says so on standard error, and exits with status 130. A [`crate::Commit`] in progress
/// finishes its renames first (it holds the same lock). While [`interrupt_to`] has set a key,
/// the interrupt only sets that key.
pub fn remove_temporaries_on_interrupt() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if let Some(key) = &*INTERRUPT_KEY.lock().unwrap_or_else(|e| e.into_inner()) {
                if !key.swap(true, Ordering::Relaxed) {
                    return;
                }
            }
            let mut g = lock();
            let live: Vec<PathBuf> = g.live.drain().collect();
            for p in &live {
                let _ = std::fs::remove_file(p);
            }
            eprintln!("ibm650: interrupted; no output written or replaced after this point");
            std::process::exit(130);
        });
    });
}

/// True when process `pid` is known to be gone.
fn process_gone(pid: u32) -> bool {
    let proc = Path::new("/proc");
    proc.join("self").exists() && !proc.join(pid.to_string()).exists()
}

/// The process id in a temporary's name for `name` (`.NAME.ibm650-PID-XXXXXX.tmp` or the old
/// `.NAME.PID.tmp`), if the file name is one.
pub(crate) fn owner_of(file: &str, name: &str) -> Option<u32> {
    let rest = file
        .strip_prefix('.')?
        .strip_prefix(name)?
        .strip_prefix('.')?
        .strip_suffix(".tmp")?;
    let pid = match rest.strip_prefix("ibm650-") {
        Some(r) => r.split_once('-')?.0,
        None => rest,
    };
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

/// Remove the temporaries for `name` in `dir` whose process is gone.
pub(crate) fn remove_stale(dir: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let me = std::process::id();
    for e in entries.flatten() {
        let file = e.file_name();
        let Some(pid) = owner_of(&file.to_string_lossy(), name) else {
            continue;
        };
        if pid != me && process_gone(pid) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporary_names() {
        assert_eq!(owner_of(".x.dck.ibm650-42-abcdef.tmp", "x.dck"), Some(42));
        assert_eq!(owner_of(".x.dck.42.tmp", "x.dck"), Some(42));
        assert_eq!(owner_of(".x.dck.ibm650--a.tmp", "x.dck"), None);
        assert_eq!(owner_of(".y.dck.42.tmp", "x.dck"), None);
        assert_eq!(owner_of("x.dck", "x.dck"), None);
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed() {
        if !Path::new("/proc/self").exists() {
            return;
        }
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        // pid 0x7fff_fff0 is above Linux's pid_max: never a live process
        let dead = format!(".p.dck.{}.tmp", 0x7fff_fff0u32);
        let dead_new = format!(".p.dck.ibm650-{}-abc123.tmp", 0x7fff_fff0u32);
        let alive = format!(".p.dck.ibm650-{}-abc123.tmp", std::process::id());
        for n in [&dead, &dead_new, &alive, &".other.tmp".to_string()] {
            std::fs::write(d.join(n), "").unwrap();
        }
        crate::write(&d.join("p.dck"), b"x").unwrap();
        let mut left: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        let mut want = vec![alive, ".other.tmp".to_string(), "p.dck".to_string()];
        want.sort();
        assert_eq!(left, want);
    }
}
