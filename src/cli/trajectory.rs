//! `ibm650 trajectory [--case A|B|C|D|all] [--ni N --tv S --um DEG] [--engine
//! emulator|native|native-f64] [--model reconstructed|as-printed] [--format table|csv|json]
//! [--punch FILE] [--check] [--timeout SECONDS]` — the project's main job (crates/harness).
//!
//! With no arguments: compile `programs/trajectory.mac`, assemble it, run Table V's cases A–D on
//! the emulated 650 and print a Table V-like report (thesis value, emulator value, relative
//! difference per row; max and median per case) with the simulated 650 time per trajectory.
//! `--check` makes the exit code 1 when a threshold the report prints is not met.

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::Args;
use harness::{CaseSelection, Engine, Format, Options};
use reference::Model;
use std::path::PathBuf;

/// Arguments of `ibm650 trajectory`.
#[derive(Debug, Args)]
pub struct TrajectoryArgs {
    /// Which Table V case(s) [default: all].
    #[arg(long, value_parser = case_values(), conflicts_with_all = ["ni", "tv", "um"])]
    pub case: Option<CaseSelection>,
    /// A custom trajectory: initial thrust-to-weight ratio n_i, in (1, 250] (with --tv and --um).
    #[arg(long, allow_negative_numbers = true, value_name = "N")]
    pub ni: Option<f64>,
    /// A custom trajectory: vertical flight time Tv in seconds, in [0, 0.9*300/n_i) (with --ni
    /// and --um).
    #[arg(long, allow_negative_numbers = true, value_name = "S")]
    pub tv: Option<f64>,
    /// A custom trajectory: maximum tilt angle Um in degrees, in [0, 90] (with --ni and --tv).
    #[arg(long, allow_negative_numbers = true, value_name = "DEG")]
    pub um: Option<f64>,
    /// The engine: the emulated 650, or the native model in 8-digit decimal or f64.
    #[arg(long, default_value = "emulator", value_parser = engine_values())]
    pub engine: Engine,
    /// The model: reconstructed (reproduces Table V) or as-printed (the thesis text alone).
    #[arg(long, default_value = "reconstructed", value_parser = model_values())]
    pub model: Model,
    /// The output: a Table V-like report, CSV (one row per interval) or JSON.
    #[arg(long, default_value = "table", value_parser = format_values())]
    pub format: Format,
    /// Keep the punched card deck in this file.
    #[arg(long, value_name = "FILE")]
    pub punch: Option<PathBuf>,
    /// Exit with 1 when a threshold the report prints is not met (vs Table V, emulator vs native).
    #[arg(long)]
    pub check: bool,
    /// Trace and breakpoints (the emulator engine; symbols and source cards of trajectory.mac).
    #[command(flatten)]
    pub inspect: super::inspect_args::InspectArgs,
    /// Stop the emulator engine after this many seconds of wall-clock time.
    #[arg(long, value_name = "SECONDS", value_parser = super::parse_seconds)]
    pub timeout: Option<std::time::Duration>,
}

/// A value parser that lists `names` in `--help` and in its error, then parses with `FromStr`.
fn choices<T>(names: Vec<PossibleValue>) -> impl TypedValueParser<Value = T>
where
    T: std::str::FromStr<Err = String> + Clone + Send + Sync + 'static,
{
    PossibleValuesParser::new(names).try_map(|s: String| s.parse::<T>())
}

/// The `--engine` values (`native-decimal` is an alias of `native`).
pub fn engine_values() -> impl TypedValueParser<Value = Engine> {
    choices(
        Engine::ALL
            .iter()
            .map(|e| {
                let v = PossibleValue::new(e.name()).help(e.description());
                if *e == Engine::Native {
                    v.alias("native-decimal")
                } else {
                    v
                }
            })
            .collect(),
    )
}

/// The `--model` values.
pub fn model_values() -> impl TypedValueParser<Value = Model> {
    choices(
        Model::ALL
            .iter()
            .map(|m| PossibleValue::new(m.name()))
            .collect(),
    )
}

fn format_values() -> impl TypedValueParser<Value = Format> {
    choices(
        Format::ALL
            .iter()
            .map(|f| PossibleValue::new(f.name()))
            .collect(),
    )
}

fn case_values() -> impl TypedValueParser<Value = CaseSelection> {
    let names = [
        ("A", "a"),
        ("B", "b"),
        ("C", "c"),
        ("D", "d"),
        ("all", "ALL"),
    ];
    choices(
        names
            .iter()
            .map(|(n, alias)| PossibleValue::new(*n).alias(*alias))
            .collect(),
    )
}

/// A parameter error in the words of the command line (`--ni 1: must be > 1: ...`).
pub fn params_message(e: &harness::Error) -> String {
    match e {
        harness::Error::Params(p) => {
            let flag = match p.name {
                "n_i" => "--ni",
                "tv" => "--tv",
                "um_deg" => "--um",
                other => other,
            };
            format!("{flag} {}: {}", p.value_text(), p.reason)
        }
        other => other.to_string(),
    }
}

/// Run `ibm650 trajectory`; returns the exit code.
pub fn run(args: &TrajectoryArgs) -> i32 {
    let opts = Options {
        case: args.case.unwrap_or_default(),
        engine: args.engine,
        model: args.model,
        format: args.format,
        punch: args.punch.clone(),
        timeout: args.timeout,
        ..Options::default()
    };
    let opts = match opts.with_custom(args.ni, args.tv, args.um) {
        Ok(o) => o,
        Err(e) => {
            super::report_error(&e);
            return 2;
        }
    };
    // --punch and --trace: checked together before anything runs
    let mut plan = outputs::Plan::new();
    if let Some(p) = &args.punch {
        plan.output(p, "--punch");
    }
    if let Some(t) = args.inspect.trace_file() {
        plan.output(t, "--trace");
    }
    if let Err(e) = plan.check() {
        super::report_error(&e);
        return 2;
    }
    let (opts, trace) = match with_inspector(opts, &args.inspect) {
        Ok(x) => x,
        Err(e) => return super::fail(&e),
    };
    let result = harness::run(&opts);
    if let (Some(i), Some(t)) = (&opts.inspect, trace) {
        if let Ok(mut ins) = i.0.lock() {
            if let Some(h) = ins.hit() {
                eprintln!("ibm650: stopped by {}", h.describe(ins.symbols()));
            }
            if let Err(e) = t.finish(&mut ins) {
                super::report_located(e.location(), &e.text());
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
            let failures = report.check_failures();
            if args.check && !failures.is_empty() {
                for f in &failures {
                    super::report_error(&format!("--check: {f}"));
                }
                return 1;
            }
            0
        }
        Err(e) => {
            super::report_error(&params_message(&e));
            // a run stopped by --timeout ran but did not finish; anything else is bad input
            if matches!(e, harness::Error::Timeout { .. }) {
                1
            } else {
                2
            }
        }
    }
}

/// Attach an inspector for `--trace`/`--break`/`--watch`, with the symbols and source cards of
/// the compiled `programs/trajectory.mac`.
fn with_inspector(
    mut opts: Options,
    a: &super::inspect_args::InspectArgs,
) -> Result<(Options, Option<jobs::trace::TraceFile>), super::error::Error> {
    if !a.observed() {
        return Ok((opts, None));
    }
    let usage = super::error::Error::Usage;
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
