//! The four kit jobs with reference outputs (`../shared/kit/jobs/`), timed as whole jobs with
//! [`jobs::run_job`] (drum timing on): SOAP IIA-4000 assembling its own source, building and using
//! its library tape (727), SuperSoap on the drum, SuperSoap built onto and run from RAMAC (355).
//! Each iteration runs in a fresh scratch copy of the kit's `sw/` (made outside the timed part, as
//! the kit README says); the timed part includes reading the decks and images and writing every
//! output file (the RAMAC job writes its 7.2 MB disk image), as `ibm650 run` does. The counter is
//! the job's emulated instructions. Figures: docs/performance.md; the side-by-side run with the
//! reference simulator: `benches/kit_vs_simh.sh`.
//!
//! `cargo bench -p jobs --bench kit`; `-- --smoke` (CI) or divan's `--test` runs each once.
//! Without the kit the benchmarks print a notice and do nothing.

use divan::counter::ItemsCount;
use divan::Bencher;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

fn main() {
    if std::env::args().any(|a| a == "--smoke") {
        divan::Divan::default().test_benches();
    } else {
        divan::main();
    }
}

/// A scratch copy of `sw/` with the job as `job.toml`; removed when dropped.
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Copy a folder tree, writable (`kit::copy_writable`).
fn copy_tree(from: &Path, to: &Path) {
    kit::copy_writable(from, to).expect("scratch copy of the kit");
}

fn scratch(kit: &Path, job: &str) -> Scratch {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "ibm650-kit-bench-{job}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    copy_tree(&kit.join("sw"), &dir);
    std::fs::copy(
        kit.join("jobs").join(format!("{job}.toml")),
        dir.join("job.toml"),
    )
    .unwrap();
    Scratch(dir)
}

fn run(dir: &Path) -> jobs::JobReport {
    jobs::run_job(&dir.join("job.toml"), &jobs::RunOptions::default())
        .unwrap_or_else(|f| panic!("{}: {}", dir.display(), f.error))
}

/// Time one kit job; the counter is its instructions (from a first, untimed run).
fn bench_job(bencher: Bencher, job: &str) {
    let Some(kit) = kit::software_dir() else {
        eprintln!("NOTICE: the software kit (../shared/kit) is absent; benchmark {job} skipped");
        return;
    };
    let instructions = {
        let s = scratch(&kit, job);
        run(&s.0).total.instructions
    };
    bencher
        .counter(ItemsCount::new(instructions))
        .with_inputs(|| scratch(&kit, job))
        .bench_local_values(|s| {
            let r = run(&s.0);
            assert_eq!(r.total.instructions, instructions);
            (r, s)
        });
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn soap4_build_from_source(bencher: Bencher) {
    bench_job(bencher, "soap4_build_from_source");
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn soap4_tap_lib(bencher: Bencher) {
    bench_job(bencher, "soap4_tap_lib");
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn supersoap_drum_example(bencher: Bencher) {
    bench_job(bencher, "supersoap_drum_example");
}

#[divan::bench(sample_count = 5, sample_size = 1)]
fn supersoap_ramac_build_and_example(bencher: Bencher) {
    bench_job(bencher, "supersoap_ramac_build_and_example");
}
