//! Runs one benchmark program of `benches/workloads` on the emulator and prints its figures, or
//! writes the same program as a script for the reference simulator. Used by
//! `benches/vs_simh.sh`; see docs/performance.md.
//!
//! ```sh
//! cargo run --release --example workload -- list
//! cargo run --release --example workload -- run countdown [RUNS]   # min CPU of RUNS (5)
//! cargo run --release --example workload -- run float 1 10000      # 10,000 passes (callgrind)
//! cargo run --release --example workload -- simh countdown [--realtime] > countdown.ini
//! cargo run --release --example workload -- card-job DIR CARDS      # job + SIMH script + decks
//! cargo run --release --example workload -- trajectory [RUNS]         # CPU per case A–D
//! ```

#[path = "../benches/workloads/mod.rs"]
mod workloads;

use std::process::ExitCode;
use workloads::Workload;

/// Nanoseconds this thread has run on a CPU (Linux), so figures hold on a loaded machine.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

fn find(name: &str) -> Option<Workload> {
    workloads::loops().into_iter().find(|w| w.name == name)
}

/// The loop `name` with `passes` passes (a short run for a profiler such as callgrind).
fn find_sized(name: &str, passes: Option<u64>) -> Option<Workload> {
    match (name, passes) {
        (_, None) => find(name),
        ("countdown", Some(n)) => Some(workloads::countdown(n)),
        ("mpy-div", Some(n)) => Some(workloads::mpy_div(n)),
        ("float", Some(n)) => Some(workloads::float(n)),
        _ => None,
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize| args.get(i).map(String::as_str);
    match (arg(0), arg(1)) {
        (Some("list"), _) => {
            for w in workloads::loops() {
                println!("{}\t{}", w.name, w.about);
            }
            ExitCode::SUCCESS
        }
        (Some("run"), Some(name)) => {
            let passes = arg(3).and_then(|s| s.parse().ok());
            let Some(w) = find_sized(name, passes) else {
                eprintln!("workload: no program {name:?} (see `list`)");
                return ExitCode::from(2);
            };
            let runs: u32 = arg(2).and_then(|s| s.parse().ok()).unwrap_or(5);
            let loaded = w.machine();
            let mut best = u64::MAX;
            let mut report = None;
            for _ in 0..runs.max(1) {
                let mut m = loaded.clone();
                let c0 = cpu_ns().unwrap_or(0);
                let r = m.go(u64::MAX);
                best = best.min(cpu_ns().unwrap_or(0) - c0);
                report = Some(r);
            }
            let r = report.expect("one run");
            if r.instructions != w.instructions {
                eprintln!(
                    "workload: {name} executed {} instructions, expected {}",
                    r.instructions, w.instructions
                );
                return ExitCode::FAILURE;
            }
            // name, stop, instructions (+ failed fetches), word times, min CPU seconds
            println!(
                "{name}\t{}\t{}\t{}\t{:.6}",
                r.stop.name(),
                r.instructions + r.failed_fetches,
                r.word_times,
                best as f64 / 1e9
            );
            ExitCode::SUCCESS
        }
        (Some("simh"), Some(name)) => {
            let Some(w) = find(name) else {
                eprintln!("workload: no program {name:?} (see `list`)");
                return ExitCode::from(2);
            };
            print!("{}", w.simh_ini(arg(2) != Some("--realtime")));
            ExitCode::SUCCESS
        }
        (Some("trajectory"), _) => {
            // one Table V trajectory per case on the emulator: thread CPU of RUNS runs / RUNS
            // (the scheduler's run-time counter moves in ticks, so one short run is not timed
            // alone)
            let runs: u32 = arg(1).and_then(|s| s.parse().ok()).unwrap_or(200);
            for case in reference::Case::ALL {
                let inputs = [harness::Inputs::of_case(case)];
                let model = reference::Model::Reconstructed;
                if let Err(e) = harness::emulator::run(&inputs, model) {
                    eprintln!("workload: trajectory {case:?}: {e}");
                    return ExitCode::FAILURE;
                }
                let runs = runs.max(1);
                let c0 = cpu_ns().unwrap_or(0);
                for _ in 0..runs {
                    std::hint::black_box(harness::emulator::run(&inputs, model).ok());
                }
                let mean = (cpu_ns().unwrap_or(0) - c0) as f64 / runs as f64;
                println!("trajectory-{case:?}\t{:.3} ms", mean / 1e6);
            }
            ExitCode::SUCCESS
        }
        (Some("card-job"), Some(dir)) => {
            let n: u64 = arg(2).and_then(|s| s.parse().ok()).unwrap_or(100_000);
            match card_job(std::path::Path::new(dir), n) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("workload: {dir}: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        _ => {
            eprintln!(
                "usage: workload list | run NAME [RUNS [PASSES]] | simh NAME [--realtime] | \
                 card-job DIR [CARDS] | trajectory [RUNS]"
            );
            ExitCode::from(2)
        }
    }
}

/// Write `prog.dck` (the copy loop as load cards), `cards.dck` (`n` numeric cards), `job.toml`
/// (load, then run: `ibm650 run job.toml --out DIR`) and `simh.ini` (the same in FAST mode).
fn card_job(dir: &std::path::Path, n: u64) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(
        dir.join("prog.dck"),
        workloads::load_deck_text(&workloads::card_program()),
    )?;
    std::fs::write(dir.join("cards.dck"), workloads::card_deck_text(n))?;
    std::fs::write(
        dir.join("job.toml"),
        format!(
            r#"# {n} cards read and punched (8WORD), generated by `workload card-job`
[[step]]
name = "load the copy loop"
reader = {{ decks = ["prog.dck"], wiring = "8word" }}
storage_entry = "7019519999"
start = 8000
expect = {{ stop = "hopper-empty" }}

[[step]]
name = "copy the cards"
reader = {{ decks = ["cards.dck"], wiring = "8word" }}
punch = {{ file = "punched.dck", wiring = "8word" }}
start = 0
expect = {{ stop = "hopper-empty" }}
"#
        ),
    )?;
    std::fs::write(
        dir.join("simh.ini"),
        "set cpu 2k\nset cpu fast\nset cdr1 wiring=8word\natt cdr1 prog.dck\nd csw 7019519999\n\
         d ar 8000\ngo\ndet cdr1\natt cdr1 cards.dck\nset cdp1 wiring=8word\n\
         att cdp1 -n simh_punched.dck\nd ar 0000\ngo\nshow time\ndet cdp1\nexit\n",
    )
}
