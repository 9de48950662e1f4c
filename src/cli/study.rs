//! `ibm650 study [--grid thesis|FILE.toml] [--engine emulator|native|native-f64] [--model …]
//! [--jobs N] [--out DIR]` — the thesis's parametric study recomputed (crates/harness,
//! `harness::study`): every grid point one trajectory as `ibm650 trajectory` runs it, in
//! parallel; `burnout.csv`, `burnout.json`, the figures `figNN.svg` and `index.html` in DIR.
//!
//! A progress bar with rate and ETA on stderr when it is a terminal (indicatif), one summary
//! line in every case. Every file is written whole or not at all, after all runs (Ctrl-C during
//! the runs leaves nothing behind).

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use harness::study::{self, Grid};
use harness::Engine;
use reference::Model;

use super::trajectory::{engine_values, model_values};

/// Arguments of `ibm650 study`.
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// The grid: `thesis` (n_i 1.5–3.0 × Tv 1–24 s × Um 2–90°, 756 trajectories) or a TOML file
    /// with the lists `n_i`, `tv` and `um`.
    #[arg(long, default_value = "thesis", value_name = "thesis|FILE.toml")]
    pub grid: String,
    /// The engine: the emulated 650, or the native model in 8-digit decimal or f64.
    #[arg(long, default_value = "emulator", value_parser = engine_values())]
    pub engine: Engine,
    /// The model: reconstructed (reproduces Table V) or as-printed (the thesis text alone).
    #[arg(long, default_value = "reconstructed", value_parser = model_values())]
    pub model: Model,
    /// Threads [default: every core].
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub jobs: usize,
    /// Where to write burnout.csv, burnout.json, the figures and index.html.
    #[arg(long, default_value = "study", value_name = "DIR")]
    pub out: PathBuf,
}

/// Run `ibm650 study`; returns the exit code (2 for a bad grid, 1 when a file cannot be
/// written).
pub fn run(args: &StudyArgs) -> i32 {
    let grid = if args.grid == "thesis" {
        Grid::thesis()
    } else {
        match Grid::load(std::path::Path::new(&args.grid)) {
            Ok(g) => g,
            Err(e) => {
                super::report_error(&e);
                return 2;
            }
        }
    };
    if let Err(e) = grid.validate() {
        super::report_error(&e);
        return 2;
    }
    // the output folder is the study's own: made here, then every output checked before the
    // runs (writable, not a folder, not read-only)
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        super::report_error(&format!("--out {}: {e}", args.out.display()));
        return 2;
    }
    let mut plan = outputs::Plan::new();
    if args.grid != "thesis" {
        plan.input(&args.grid, "--grid");
    }
    for f in study::output_files(&args.out) {
        plan.output(f, "--out");
    }
    if let Err(e) = plan.check() {
        super::report_error(&e);
        return 2;
    }
    let n = grid.points().len() as u64;
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(n);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} trajectories, {per_sec}, ETA {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let tick = || bar.inc(1);
    let s = match study::run(&grid, args.engine, args.model, args.jobs, &tick) {
        Ok(s) => s,
        Err(e) => {
            bar.abandon();
            super::report_error(&e);
            return 2;
        }
    };
    bar.finish_and_clear();
    match s.write(&args.out) {
        Ok(files) => {
            eprintln!(
                "{}; {} files in {}",
                s.summary(),
                files.len(),
                args.out.display()
            );
            0
        }
        Err(e) => {
            super::report_error(&e);
            1
        }
    }
}
