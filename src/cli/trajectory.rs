//! `ibm650 trajectory [--case A|B|C|D|all] [--ni N --tv S --um DEG] [--engine
//! emulator|native|native-f64] [--model reconstructed|as-printed] [--format table|csv|json]
//! [--punch FILE]` — the project's main job (crates/harness).
//!
//! With no arguments: compile `programs/trajectory.mac`, assemble it, run Table V's cases A–D on
//! the emulated 650 and print a Table V-like report (thesis value, emulator value, relative
//! difference per row; max and median per case) with the simulated 650 time per trajectory.

use clap::Args;
use harness::{CaseSelection, Engine, Format, Options};
use reference::Model;
use std::path::PathBuf;

/// Arguments of `ibm650 trajectory`.
#[derive(Debug, Args)]
pub struct TrajectoryArgs {
    /// Which Table V case(s): A, B, C, D or all.
    #[arg(long, default_value = "all", value_parser = parse::<CaseSelection>)]
    pub case: CaseSelection,
    /// A custom trajectory: initial thrust-to-weight ratio n_i (with --tv and --um).
    #[arg(long)]
    pub ni: Option<f64>,
    /// A custom trajectory: end of vertical flight Tv in seconds (with --ni and --um).
    #[arg(long)]
    pub tv: Option<f64>,
    /// A custom trajectory: maximum tilt angle Um in degrees (with --ni and --tv).
    #[arg(long)]
    pub um: Option<f64>,
    /// The engine: the emulated 650, or the native reference in 8-digit decimal or f64.
    #[arg(long, default_value = "emulator", value_parser = parse::<Engine>)]
    pub engine: Engine,
    /// The model: reconstructed (reproduces Table V) or as-printed (the thesis text alone).
    #[arg(long, default_value = "reconstructed", value_parser = parse::<Model>)]
    pub model: Model,
    /// The output: a Table V-like report, CSV (one row per interval) or JSON.
    #[arg(long, default_value = "table", value_parser = parse::<Format>)]
    pub format: Format,
    /// Keep the punched card deck in this file.
    #[arg(long, value_name = "FILE")]
    pub punch: Option<PathBuf>,
}

fn parse<T: std::str::FromStr<Err = String>>(s: &str) -> Result<T, String> {
    s.parse()
}

/// Run `ibm650 trajectory`; returns the exit code.
pub fn run(args: &TrajectoryArgs) -> i32 {
    let opts = Options {
        case: args.case,
        engine: args.engine,
        model: args.model,
        format: args.format,
        punch: args.punch.clone(),
        ..Options::default()
    };
    let opts = match opts.with_custom(args.ni, args.tv, args.um) {
        Ok(o) => o,
        Err(e) => {
            super::report_error(&e);
            return 2;
        }
    };
    match harness::run(&opts) {
        Ok(report) => {
            let mut text = report.render(opts.format);
            if !text.ends_with('\n') {
                text.push('\n');
            }
            super::print_stdout(&text);
            0
        }
        Err(e) => {
            super::report_error(&e);
            2
        }
    }
}
