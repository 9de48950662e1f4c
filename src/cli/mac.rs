//! `ibm650 mac SRC [-o DECK.dck] [--listing FILE] [--soap FILE] [--run [--data DATA.dck]
//! [--punch OUT.dck]]` — the MAC-like compiler (crates/mac), the host SOAP II (crates/soap) and
//! the runtime library (crates/runtime, 650 code in programs/lib).
//!
//! `-o` writes a load deck: the runtime routines the program uses, then the program (load it with
//! the console `RD 1951 9999` at 8000 and start at 0000), or only the program with
//! `--no-library`. `--run` compiles, loads and runs the program on the emulator in one go and
//! prints each punched card as numbers. Exit codes: 0 success (a run that ended with the
//! program's STOP), 1 the run ended another way (a library domain error, a limit), 2 bad input
//! (compile errors, unreadable files).

use cards::{Card, Deck};
use clap::Args;
use jobs::{files, JobError, Location};
use std::path::{Path, PathBuf};

/// Arguments of `ibm650 mac`.
#[derive(Debug, Args)]
pub struct MacArgs {
    /// The MAC source (card images: column 1 E/M/S/C or blank).
    pub source: PathBuf,
    /// Write the load deck (library + program).
    #[arg(short = 'o', long = "output", value_name = "DECK.dck")]
    pub output: Option<PathBuf>,
    /// With -o: the program only, without the runtime library.
    #[arg(long)]
    pub no_library: bool,
    /// Write the compiler listing (each source card with its SOAP cards).
    #[arg(long, value_name = "FILE")]
    pub listing: Option<PathBuf>,
    /// Keep the intermediate SOAP II source.
    #[arg(long, value_name = "FILE")]
    pub soap: Option<PathBuf>,
    /// Compile, load and run on the emulator; print the punched cards as numbers.
    #[arg(long)]
    pub run: bool,
    /// With --run: the data deck read by READ statements.
    #[arg(long, value_name = "DATA.dck", requires = "run")]
    pub data: Option<PathBuf>,
    /// With --run: keep the punched cards.
    #[arg(long, value_name = "OUT.dck", requires = "run")]
    pub punch: Option<PathBuf>,
    /// With --run: drum timing off (one word time per instruction).
    #[arg(long, requires = "run")]
    pub no_timing: bool,
    /// With --run: stop a runaway program after this many instructions.
    #[arg(long, value_name = "N", default_value_t = 200_000_000)]
    pub max_instructions: u64,
}

/// Run `ibm650 mac`; returns the exit code.
pub fn run(args: &MacArgs) -> i32 {
    match compile_and_run(args) {
        Ok(code) => code,
        Err(e) => {
            super::report_error(&e);
            e.exit_code()
        }
    }
}

fn usage(e: impl std::fmt::Display) -> JobError {
    JobError::Usage(e.to_string())
}

fn compile_and_run(args: &MacArgs) -> Result<i32, JobError> {
    let nothing = [&args.output, &args.listing, &args.soap]
        .iter()
        .all(|o| o.is_none());
    if nothing && !args.run {
        return Err(usage(
            "nothing to do: give -o DECK.dck, --listing FILE, --soap FILE or --run",
        ));
    }
    let at = Location::file(Path::new("command line"));
    let bytes = files::read_bytes(&args.source, &at)?;
    let name = args.source.display().to_string();
    let compiled = match mac::compile(&String::from_utf8_lossy(&bytes), &name) {
        Ok(c) => c,
        Err(diags) => {
            for d in &diags {
                eprintln!("{d}");
            }
            return Err(usage(format!(
                "{name}: {} error(s); nothing written",
                diags.len()
            )));
        }
    };
    let program = runtime::assemble_deck(&compiled.soap, &name).map_err(usage)?;
    if let Some(p) = &args.soap {
        files::write_atomic(p, compiled.soap.as_bytes())?;
    }
    if let Some(p) = &args.listing {
        files::write_atomic(p, compiled.listing.as_bytes())?;
    }
    if let Some(p) = &args.output {
        let mut cards = Vec::new();
        if !args.no_library {
            let used = runtime::routines_used(&program);
            cards.extend(runtime::library_deck_for(&used).map_err(usage)?);
        }
        cards.extend(program.iter().copied());
        files::write_atomic(p, Deck { cards }.to_text().as_bytes())?;
    }
    if args.run {
        return run_on_emulator(args, &program, &at);
    }
    Ok(0)
}

fn run_on_emulator(args: &MacArgs, program: &[Card], at: &Location) -> Result<i32, JobError> {
    let data = match &args.data {
        Some(p) => files::read_deck(p, at)?.cards,
        None => Vec::new(),
    };
    let limits = runtime::Limits {
        instructions: args.max_instructions,
        timing: !args.no_timing,
    };
    let out = runtime::run_program(program, &data, &limits).map_err(usage)?;
    if let Some(p) = &args.punch {
        let deck = Deck {
            cards: out.punched.clone(),
        };
        files::write_atomic(p, deck.to_text().as_bytes())?;
    }
    let mut text = String::new();
    for (k, values) in out.values.iter().enumerate() {
        let row: Vec<String> = values.iter().map(|v| format!("{v:>15.8e}")).collect();
        text.push_str(&format!("card {:4}: {}\n", k + 1, row.join(" ")));
    }
    text.push_str(&format!(
        "stop: {} ({}); {} instructions, {} word times = {:.1} s of 650 time\n",
        out.stop.name(),
        out.stop,
        out.instructions,
        out.word_times,
        out.word_times as f64 * 0.096e-3
    ));
    if let Some(r) = out.domain_error() {
        text.push_str(&format!(
            "the runtime routine {r:?} stopped with a domain error (code {:04})\n",
            r.error_stop().unwrap_or(0)
        ));
    }
    super::print_stdout(&text);
    Ok(if out.stopped_normally() { 0 } else { 1 })
}
