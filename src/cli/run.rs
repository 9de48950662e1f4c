//! `ibm650 run JOB.toml [--out DIR] [--json] [--max-instructions N] [--max-cards N]
//! [--timeout SECONDS] [--strict] [--no-timing] [--dump-drum FILE.dck] [--trace FILE ...]
//! [--break ADDR ...] [--watch ADDR ...] [--quiet]`: run a job file with the `jobs` crate and print the
//! report. A breakpoint or watchpoint ends the job where it stops (exit code 1), its stop and
//! registers in the report.
//!
//! While the job runs, the console lines (the print lines of an echoing punch, `deck = { print
//! }` listings) go to standard output, or to standard error with `--json` so that standard
//! output stays one JSON document; `--quiet` drops them.

use clap::Args;
use std::path::PathBuf;

/// Arguments of `ibm650 run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The job file (TOML).
    pub job: PathBuf,
    /// Write outputs into this folder instead of beside the job file.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Stop the job after this many instructions in all (a runaway program).
    #[arg(long, value_name = "N", default_value_t = jobs::DEFAULT_MAX_INSTRUCTIONS)]
    pub max_instructions: u64,
    /// Stop the job when this many cards have been punched in all (a program punching in a
    /// loop); the punch file keeps the first N cards.
    #[arg(long, value_name = "N", default_value_t = jobs::DEFAULT_MAX_CARDS)]
    pub max_cards: u64,
    /// Stop the job after this many seconds of wall-clock time (e.g. 2.5).
    #[arg(long, value_name = "SECONDS", value_parser = super::parse_seconds)]
    pub timeout: Option<std::time::Duration>,
    /// A deck character that the reader reads as a blank column, or columns past 80, is an
    /// error instead of a warning.
    #[arg(long)]
    pub strict: bool,
    /// Run without the drum timing model (SIMH FAST: one word time per instruction).
    #[arg(long)]
    pub no_timing: bool,
    /// At the end of the job, punch the drum as a load deck that reloads to the same state.
    #[arg(long, value_name = "FILE.dck")]
    pub dump_drum: Option<PathBuf>,
    /// Trace and breakpoints.
    #[command(flatten)]
    pub inspect: super::inspect_args::InspectArgs,
    /// Do not show console lines (echoed punch lines, deck listings) while the job runs.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Run the job; returns the exit code.
pub fn run(args: &RunArgs) -> i32 {
    if let Some(hint) = simh_script_hint(&args.job) {
        super::report_error(&hint);
        return 2;
    }
    let (symbols, settings) = match args.inspect.resolve() {
        Ok(x) => x,
        Err(e) => {
            super::report_error(&e);
            return e.exit_code();
        }
    };
    let console = if args.quiet {
        jobs::Console::none()
    } else if args.json {
        jobs::Console::stderr()
    } else {
        jobs::Console::stdout()
    };
    let options = jobs::RunOptions {
        out_dir: args.out.clone(),
        max_instructions: args.max_instructions,
        timing: !args.no_timing,
        dump_drum: args.dump_drum.clone(),
        trace: args.inspect.trace.clone(),
        inspect: settings,
        symbols,
        max_cards: args.max_cards,
        timeout: args.timeout,
        strict: args.strict,
        console,
    };
    match jobs::run_job(&args.job, &options) {
        Ok(report) => {
            warn(&report);
            print_report(&report, None, args.json);
            0
        }
        Err(failure) => {
            warn(&failure.report);
            let message = failure.error.to_string();
            if !failure.report.steps.is_empty() || args.json {
                print_report(&failure.report, Some(&message), args.json);
            }
            super::report_located(failure.error.location(), &failure.error.text());
            failure.error.exit_code()
        }
    }
}

fn warn(report: &jobs::JobReport) {
    for w in &report.warnings {
        eprintln!("{w}");
    }
}

/// A SIMH script given to `ibm650 run`: say to use `ibm650 simh`.
pub fn simh_script_hint(job: &std::path::Path) -> Option<String> {
    let ext = job.extension()?.to_string_lossy().to_ascii_lowercase();
    (ext == "ini" || ext == "sim").then(|| {
        format!(
            "{}: this is a SIMH script, not a job file; run it with `ibm650 simh {} [ARGS…]` (docs/simh.md)",
            job.display(),
            job.display()
        )
    })
}

fn print_report(report: &jobs::JobReport, error: Option<&str>, json: bool) {
    if !json {
        super::print_stdout(&report.to_text());
        return;
    }
    let mut v = serde_json::to_value(report).unwrap_or(serde_json::Value::Null);
    if let (Some(e), Some(obj)) = (error, v.as_object_mut()) {
        obj.insert("error".into(), serde_json::Value::String(e.to_string()));
    }
    let text = serde_json::to_string_pretty(&v).unwrap_or_else(|_| report.to_json());
    super::print_stdout(&format!("{text}\n"));
}
