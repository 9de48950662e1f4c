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
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

fn main() {
    if std::env::args().any(|a| a == "--smoke") {
        divan::Divan::default().test_benches();
    } else {
        divan::main();
    }
}

/// A fresh scratch copy of `sw/` with the job as `job.toml` (`kit::JobFolder`).
fn scratch(kit: &Path, job: &str) -> kit::JobFolder {
    static N: AtomicUsize = AtomicUsize::new(0);
    let tag = format!("bench-{}", N.fetch_add(1, Ordering::SeqCst));
    kit::JobFolder::new(kit, job, &tag).expect("scratch copy of the kit")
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
        run(&s.dir).total.instructions
    };
    bencher
        .counter(ItemsCount::new(instructions))
        .with_inputs(|| scratch(&kit, job))
        .bench_local_values(|s| {
            let r = run(&s.dir);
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
