//! Command-line parsing (clap derive) and dispatch to one module per subcommand.
//!
//! Exit codes: 0 success; 1 a job ran but failed (an `expect` that does not hold, the instruction
//! limit); 2 bad usage or bad input (job file, deck, wiring, missing file).
//!
//! To add a subcommand: add a module here (`src/cli/NAME.rs`) with an `Args` type and a
//! `fn run(args) -> i32`, and a variant in [`Command`] at the marked place.

use clap::{Parser, Subcommand};

pub mod console;
pub mod deck;
pub mod deck_show;
pub mod error;
pub mod inspect_args;
pub mod mac;
pub mod run;
pub mod simh;
pub mod soap;
pub mod study;
pub mod trajectory;

/// IBM 650 emulator, SOAP II assembler, MAC-like compiler and the 1961 trajectory study.
#[derive(Debug, Parser)]
#[command(name = "ibm650", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a job file: steps at the console of an emulated 650 (docs/jobs.md).
    Run(run::RunArgs),
    /// Card-deck tools: list, show, disasm, join, split.
    Deck(deck::DeckArgs),
    /// Assemble SOAP II source on the host, byte-identical to SOAP II's own deck.
    Soap(soap::SoapArgs),
    /// Compile a MAC-like program to a 650 load deck, or compile and run it (--run).
    Mac(mac::MacArgs),
    /// The main job: the 1961 trajectory program on the emulated 650, compared with Table V.
    Trajectory(trajectory::TrajectoryArgs),
    /// The thesis's parametric study recomputed: burnout table and Figs. 5–31 (docs/study.md).
    Study(study::StudyArgs),
    /// The operator's console, interactive: step, go, breakpoints, examine, deposit, the panel.
    Console(console::ConsoleArgs),
    /// Run a SIMH script of the historical kit unchanged (docs/simh.md).
    Simh(simh::SimhArgs),
}

/// Parse the command line and run; returns the exit code.
pub fn main() -> i32 {
    outputs::remove_temporaries_on_interrupt();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e),
    };
    if let Some(w) = jobs::paths::kit_env_warning() {
        eprintln!("ibm650: warning: {w}");
    }
    match cli.command {
        Command::Run(args) => run::run(&args),
        Command::Deck(args) => deck::run(&args),
        Command::Soap(args) => soap::run(&args),
        Command::Mac(args) => mac::run(&args),
        Command::Trajectory(args) => trajectory::run(&args),
        Command::Study(args) => study::run(&args),
        Command::Console(args) => console::run(&args),
        Command::Simh(args) => simh::run(&args),
    }
}

/// A command line clap rejects, in the form of every other error (`ibm650: error: ...`, exit
/// code 2); `--help` and `--version` print as clap prints them (exit code 0).
fn usage_error(e: &clap::Error) -> i32 {
    use clap::error::ErrorKind;
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        let _ = e.print();
        return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
            2
        } else {
            0
        };
    }
    let text = e.render().to_string();
    let text = text.trim_end();
    let text = text.strip_prefix("error: ").unwrap_or(text);
    eprintln!("ibm650: error: {text}");
    2
}

/// Print an error the way every subcommand does: `FILE:LINE:COL: error: text` when it is about
/// a place in a file, else `ibm650: error: text` (control characters escaped, cut at 2000
/// characters).
pub fn report_error(e: &dyn std::fmt::Display) {
    eprintln!("ibm650: error: {}", diag::clean(&e.to_string(), 2000));
}

/// [`report_error`] for a located error.
pub fn report_located(at: Option<&jobs::Location>, text: &str) {
    let text = diag::clean(text, 2000);
    match at {
        Some(at) => eprintln!("{at}: error: {text}"),
        None => eprintln!("ibm650: error: {text}"),
    }
}

/// Print a subcommand's error; returns its exit code.
pub fn fail(e: &error::Error) -> i32 {
    report_located(e.location(), &e.text());
    e.exit_code()
}

/// Write to standard output; a closed pipe (e.g. `| head`) is not an error.
pub fn print_stdout(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|()| out.flush());
}

/// A `--timeout SECONDS` value: a positive number of seconds (fractions allowed).
pub fn parse_seconds(s: &str) -> Result<std::time::Duration, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a number of seconds"))?;
    if !(v > 0.0 && v <= 1e9) {
        return Err(format!(
            "{s:?}: a timeout is a number of seconds above 0 (at most 1e9)"
        ));
    }
    Ok(std::time::Duration::from_secs_f64(v))
}
