//! `ibm650 simh SCRIPT.ini [ARGS…] [--batch] [--no-timing] [--max-instructions N]
//! [--max-cards N] [--timeout SECONDS] [--sandbox DIR] [--quiet] [--trace FILE ...]
//! [--break ADDR ...] [--watch ADDR ...]`: run one of the kit's SIMH scripts unchanged, in the script's folder
//! (`jobs::simh`, docs/simh.md); the trace and breakpoint options are those of every way of
//! running (docs/inspect.md): a breakpoint or watchpoint ends the script where it stopped
//! (exit code 1).
//!
//! What the script shows (`echo`, `ex`, stop messages, echoed punch lines, deck listings) goes
//! to standard output; notes on ignored settings and the messages of failed commands to
//! standard error. Exit code: the script's `exit N` (0 when it runs to its end), except that a
//! run stopped by `--max-cards`, `--timeout` or `--max-instructions` (without a `runlimit` of
//! the script) makes a 0 a 1 (the script still goes on after that `go`, as SIMH's does); 2 when
//! a command is outside the subset, the script cannot be read or is outside `--sandbox`.

use clap::Args;
use std::path::PathBuf;

/// Arguments of `ibm650 simh`.
#[derive(Debug, Args)]
pub struct SimhArgs {
    /// The SIMH script (`.ini`).
    pub script: PathBuf,
    /// The script's arguments (`%1` … `%9`).
    pub args: Vec<String>,
    /// Do not wait at the script's "Press Enter" prompts (`set env -P`): take their defaults.
    #[arg(long)]
    pub batch: bool,
    /// Run without the drum timing model (as `set cpu fast` for every run).
    #[arg(long)]
    pub no_timing: bool,
    /// Stop a run after this many instructions in all, unless the script sets a `runlimit`.
    #[arg(long, value_name = "N", default_value_t = jobs::DEFAULT_MAX_INSTRUCTIONS)]
    pub max_instructions: u64,
    /// Stop a run when this many cards have been punched in all (a program punching in a loop);
    /// the punch file keeps the first N cards.
    #[arg(long, value_name = "N", default_value_t = jobs::DEFAULT_MAX_CARDS)]
    pub max_cards: u64,
    /// Stop the runs after this many seconds of wall-clock time (e.g. 2.5).
    #[arg(long, value_name = "SECONDS", value_parser = super::parse_seconds)]
    pub timeout: Option<std::time::Duration>,
    /// Refuse every file and folder the script names outside DIR (cd, attach, do, del,
    /// carddeck, if -f): for a script one does not trust to stay in its folder.
    #[arg(long, value_name = "DIR")]
    pub sandbox: Option<PathBuf>,
    /// Show nothing on standard output (notes and failed commands still go to standard error).
    #[arg(long, short)]
    pub quiet: bool,
    /// Trace and breakpoints (docs/inspect.md); a breakpoint or watchpoint ends the script.
    #[command(flatten)]
    pub inspect: super::inspect_args::InspectArgs,
}

/// Run the script; returns the exit code.
pub fn run(args: &SimhArgs) -> i32 {
    let (symbols, settings) = match args.inspect.resolve() {
        Ok(x) => x,
        Err(e) => {
            super::report_error(&e);
            return e.exit_code();
        }
    };
    let options = jobs::simh::ScriptOptions {
        batch: args.batch,
        timing: !args.no_timing,
        max_instructions: args.max_instructions,
        max_cards: args.max_cards,
        timeout: args.timeout,
        console: match args.quiet {
            true => jobs::Console::none(),
            false => jobs::Console::stdout(),
        },
        notes: jobs::Console::stderr(),
        answers: None,
        trace: args.inspect.trace.clone(),
        inspect: settings,
        symbols,
        sandbox: args.sandbox.clone(),
        timeout_grace: jobs::simh::TIMEOUT_GRACE,
    };
    match jobs::simh::run_script(&args.script, &args.args, options) {
        Ok(outcome) => {
            if outcome.failed_commands > 0 {
                eprintln!(
                    "ibm650 simh: {} failed (reported above); the script went on, as SIMH does",
                    diag::count(outcome.failed_commands as u64, "command", "commands")
                );
            }
            if let (Some(limit), 0) = (outcome.limited, outcome.exit_code) {
                eprintln!("ibm650 simh: a run was stopped by {limit}: exit status 1");
            }
            outcome.status()
        }
        Err(e) => {
            super::report_error(&e);
            2
        }
    }
}
