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
pub mod inspect_args;
pub mod mac;
pub mod run;
pub mod soap;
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
    /// The operator's console, interactive: step, go, breakpoints, examine, deposit, the panel.
    Console(console::ConsoleArgs),
}

/// Parse the command line and run; returns the exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    match cli.command {
        Command::Run(args) => run::run(&args),
        Command::Deck(args) => deck::run(&args),
        Command::Soap(args) => soap::run(&args),
        Command::Mac(args) => mac::run(&args),
        Command::Trajectory(args) => trajectory::run(&args),
        Command::Console(args) => console::run(&args),
    }
}

/// Print an error the way every subcommand does.
pub fn report_error(e: &dyn std::fmt::Display) {
    eprintln!("ibm650: error: {e}");
}

/// Write to standard output; a closed pipe (e.g. `| head`) is not an error.
pub fn print_stdout(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|()| out.flush());
}
