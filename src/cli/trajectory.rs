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
    /// Trace and breakpoints (the emulator engine; symbols and source cards of trajectory.mac).
    #[command(flatten)]
    pub inspect: super::inspect_args::InspectArgs,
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
    let (opts, trace) = match with_inspector(opts, &args.inspect) {
        Ok(x) => x,
        Err(e) => {
            super::report_error(&e);
            return e.exit_code();
        }
    };
    let result = harness::run(&opts);
    if let (Some(i), Some(t)) = (&opts.inspect, trace) {
        if let Ok(mut ins) = i.0.lock() {
            if let Some(h) = ins.hit() {
                eprintln!("ibm650: stopped by {}", h.describe(ins.symbols()));
            }
            if let Err(e) = t.finish(&mut ins) {
                super::report_error(&e);
                return e.exit_code();
            }
        }
    }
    match result {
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

/// Attach an inspector for `--trace`/`--break`/`--watch`, with the symbols and source cards of
/// the compiled `programs/trajectory.mac`.
fn with_inspector(
    mut opts: Options,
    a: &super::inspect_args::InspectArgs,
) -> Result<(Options, Option<jobs::trace::TraceFile>), jobs::JobError> {
    if !a.observed() {
        return Ok((opts, None));
    }
    let usage = |e: String| jobs::JobError::Usage(e);
    let build = harness::emulator::cached_build().map_err(|e| usage(e.to_string()))?;
    let (_, asm) =
        runtime::assemble_program(&build.compiled.soap, harness::engine::TRAJECTORY_MAC_NAME)
            .map_err(|e| usage(e.to_string()))?;
    let symbols = inspect::Symbols::from_mac(
        &asm,
        &build.compiled.soap_cards,
        harness::engine::TRAJECTORY_MAC_NAME,
        harness::engine::TRAJECTORY_MAC,
    );
    let symbols = a.symbols(symbols)?;
    let settings = a.settings(&symbols)?;
    let mut trace = jobs::trace::TraceFile::open(a.trace.as_deref())?;
    let ins = inspect::Inspector::new(settings, symbols, trace.writer());
    opts.inspect = Some(harness::Inspected(std::sync::Arc::new(
        std::sync::Mutex::new(ins),
    )));
    Ok((opts, Some(trace)))
}
