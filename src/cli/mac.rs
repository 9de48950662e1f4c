//! `ibm650 mac SRC [-o DECK.dck] [--listing FILE] [--soap FILE] [--run [--data DATA.dck]
//! [--punch OUT.dck]]` — the MAC-like compiler (crates/mac), the host SOAP II (crates/soap) and
//! the runtime library (crates/runtime, 650 code in programs/lib).
//!
//! `-o` writes a load deck: the runtime routines the program uses, then the program (load it with
//! the console `RD 1951 9999` at 8000 and start at 0000), or only the program with
//! `--no-library`. `--run` compiles, loads and runs the program on the emulator in one go and
//! prints each punched card as the numbers its PUNCH (or PRINT) statement produced, in plain
//! decimal, as the machine punches it (the cards are not kept: `--punch` streams them to its
//! temporary, committed at the end); a stop other than the program's STOP names the source card and statement (for a
//! library domain error, the statement that called the routine). The listing gives each SOAP
//! card's drum location and each statement's drum addresses. `--trace`, `--break`, `--watch`
//! observe the run (docs/inspect.md), with the program's symbols and source cards.
//! No output may be the source, the data deck or another output (refused before compiling);
//! the outputs are replaced together after the compilation. Exit codes: 0 success (a run that
//! ended with the program's STOP), 1 the run ended another way (a library domain error, the
//! instruction limit, `--timeout`, a breakpoint; the reason is on standard error too), 2 bad
//! input (compile errors, unreadable files, refused outputs).

use super::error::Error;
use cards::{Card, Deck};
use clap::Args;
use jobs::{files, Location};
use std::io::Write as _;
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
    /// With --run: stop a program punching in a loop when it punches a card past this many
    /// (the cards are kept in memory until the end).
    #[arg(long, value_name = "N", default_value_t = runtime::DEFAULT_MAX_CARDS)]
    pub max_cards: u64,
    /// With --run: stop the program after this many seconds of wall-clock time.
    #[arg(long, value_name = "SECONDS", requires = "run", value_parser = super::parse_seconds)]
    pub timeout: Option<std::time::Duration>,
    /// With --run: trace and breakpoints.
    #[command(flatten)]
    pub inspect: super::inspect_args::InspectArgs,
}

/// Run `ibm650 mac`; returns the exit code.
pub fn run(args: &MacArgs) -> i32 {
    match compile_and_run(args) {
        Ok(code) => code,
        Err(e) => super::fail(&e),
    }
}

fn usage(e: impl std::fmt::Display) -> Error {
    Error::Usage(e.to_string())
}

fn compile_and_run(args: &MacArgs) -> Result<i32, Error> {
    let nothing = [&args.output, &args.listing, &args.soap]
        .iter()
        .all(|o| o.is_none());
    if nothing && !args.run {
        return Err(usage(
            "nothing to do: give -o DECK.dck, --listing FILE, --soap FILE or --run",
        ));
    }
    let mut plan = outputs::Plan::new();
    plan.input(&args.source, "the source");
    if let Some(d) = &args.data {
        plan.input(d, "the data deck (--data)");
    }
    let outs = [
        (&args.output, "-o"),
        (&args.listing, "--listing"),
        (&args.soap, "--soap"),
        (&args.punch, "--punch"),
    ];
    for (path, role) in outs {
        if let Some(p) = path {
            plan.output(p, role);
        }
    }
    if let Some(t) = args.inspect.trace_file() {
        plan.output(t, "--trace");
    }
    plan.check()?;
    let at = Location::file(Path::new("command line"));
    let source = files::read_text(&args.source, &at, "a MAC source")?;
    let name = args.source.display().to_string();
    let compiled = match mac::compile(&source, &name) {
        Ok(c) => c,
        Err(diags) => {
            for d in &diags {
                eprintln!("{d}");
            }
            return Err(Error::Compile {
                file: args.source.clone(),
                count: diags.len(),
            });
        }
    };
    let (program, asm) = runtime::assemble_program(&compiled.soap, &name)?;
    let mut commit = outputs::Commit::new();
    if let Some(p) = &args.soap {
        commit.replace(outputs::stage(p, compiled.soap.as_bytes())?);
    }
    if let Some(p) = &args.listing {
        let mut locations = vec![None; compiled.soap.lines().count()];
        for e in &asm.listing {
            if let (Some(l), Some(_), false) = (e.location, e.word, e.flags.blank_l) {
                if let Some(slot) = e.line.checked_sub(1).and_then(|k| locations.get_mut(k)) {
                    *slot = u16::try_from(l).ok();
                }
            }
        }
        let text = mac::listing_with_addresses(&source, &compiled, &locations);
        commit.replace(outputs::stage(p, text.as_bytes())?);
    }
    if let Some(p) = &args.output {
        let mut cards = Vec::new();
        if !args.no_library {
            let used = runtime::routines_used(&program);
            cards.extend(runtime::library_deck_for(&used)?);
        }
        cards.extend(program.iter().copied());
        commit.replace(outputs::stage(p, Deck { cards }.to_text().as_bytes())?);
    }
    commit.apply()?;
    if args.run {
        let symbols = inspect::Symbols::from_mac(&asm, &compiled.soap_cards, &name, &source);
        return run_on_emulator(args, &program, symbols, &at);
    }
    if args.inspect.observed() {
        return Err(usage("--trace, --break, --break-op and --watch need --run"));
    }
    Ok(0)
}

fn run_on_emulator(
    args: &MacArgs,
    program: &[Card],
    symbols: inspect::Symbols,
    at: &Location,
) -> Result<i32, Error> {
    let data = match &args.data {
        Some(p) => files::read_deck(p, at)?.cards,
        None => Vec::new(),
    };
    let limits = runtime::Limits {
        instructions: args.max_instructions,
        timing: !args.no_timing,
        timeout: args.timeout,
        cards: args.max_cards,
    };
    let prepared = runtime::prepare_program(program, &data, &limits)?;
    let symbols = args.inspect.symbols(symbols)?;
    let mut all = symbols.clone();
    all.merge(&inspect::Symbols::from_assembly(&prepared.library).names_only());
    // each punched card goes out as the machine punches it: its line of the report to
    // standard output, its text to the --punch file's temporary (committed at the end)
    let mut punch = match &args.punch {
        Some(p) => Some(outputs::Stream::create(p)?),
        None => None,
    };
    let mut report = std::io::BufWriter::new(std::io::stdout().lock());
    let mut failure = None;
    let mut k = 0u64;
    let mut sink = |card: &Card, words: Option<runtime::PunchedWords>| {
        k += 1;
        // standard output closed (a pipe's reader gone): the run goes on, as print_stdout does
        let _ = writeln!(report, "card {k:4}: {}", card_values(card, words));
        if let Some(p) = &mut punch {
            let mut line = card.to_text();
            line.push('\n');
            if let Err(e) = p.write(line.as_bytes()) {
                failure = Some(e);
                return std::ops::ControlFlow::Break(());
            }
        }
        std::ops::ControlFlow::Continue(())
    };
    let (out, hit) = if args.inspect.observed() {
        let settings = args.inspect.settings(&all)?;
        let mut trace = jobs::trace::TraceFile::open(args.inspect.trace.as_deref())?;
        let mut ins = inspect::Inspector::new(settings, all.clone(), trace.writer());
        ins.start_run(&prepared.machine);
        let out = prepared.run_streamed(&limits, &mut ins, &mut sink);
        let hit = ins.hit().map(|h| h.describe(&all));
        trace.finish(&mut ins)?;
        (out, hit)
    } else {
        (
            prepared.run_streamed(&limits, machine::NoObserver, &mut sink),
            None,
        )
    };
    if let Some(e) = failure {
        return Err(e.into());
    }
    if let Some(p) = punch {
        let mut commit = outputs::Commit::new();
        commit.replace(p.finish()?);
        commit.apply()?;
    }
    let _ = report.write_all(stop_text(&out, &symbols, hit.as_deref()).as_bytes());
    let _ = report.flush();
    drop(report);
    explain_stop(args, &out, hit.as_deref());
    if out.overflow {
        eprintln!(
            "ibm650: warning: {}: the overflow indicator is on at the end of the run: a result \
             overflowed (a floating value beyond 10^49, or a fixed-point sum beyond ten digits) \
             and compiled MAC code does not test it; values computed from it are wrong",
            args.source.display()
        );
    }
    Ok(if out.stopped_normally() { 0 } else { 1 })
}

/// Why the run did not end with the program's STOP, on standard error (the report on standard
/// output says it too): a script that checks only the exit code and stderr learns why.
fn explain_stop(args: &MacArgs, out: &runtime::RunOutput, hit: Option<&str>) {
    let file = args.source.display();
    if let Some(r) = out.domain_error() {
        eprintln!(
            "ibm650: error: {file}: the runtime routine {r:?} stopped with a domain error (code {:04})",
            r.error_stop().unwrap_or(0)
        );
    } else if out.card_limit {
        eprintln!(
            "ibm650: error: {file}: stopped after punching {}: the limit (--max-cards {}) was reached; the program may be punching in a loop",
            diag::count(args.max_cards, "card", "cards"),
            args.max_cards
        );
    } else if out.timed_out {
        eprintln!(
            "ibm650: error: {file}: stopped after {} s of wall-clock time (--timeout) and {} instructions",
            args.timeout.unwrap_or_default().as_secs_f64(),
            out.instructions
        );
    } else if let Some(h) = hit {
        eprintln!("ibm650: error: {file}: stopped by {h}");
    } else if out.stop.kind == machine::StopKind::Limit {
        eprintln!(
            "ibm650: error: {file}: stopped after {}: the limit (--max-instructions {}) was reached; the program may be looping",
            diag::count(out.instructions, "instruction", "instructions"),
            args.max_instructions
        );
    } else if !out.stopped_normally() {
        eprintln!(
            "ibm650: error: {file}: the program stopped without reaching its STOP: {}",
            out.stop
        );
    }
}

/// The words of a punched card that its statement filled, as plain decimal numbers.
fn card_values(card: &Card, words: Option<runtime::PunchedWords>) -> String {
    let w = cards::read_card(cards::Wiring::EightWord, card).words;
    let n = words.map_or(8, |p| p.count).min(8);
    let print = words.is_some_and(|p| p.print);
    let mut items: Vec<String> = Vec::new();
    for (k, word) in w[..n].iter().enumerate() {
        if print && k == 0 {
            let tag = word.magnitude().unwrap_or(0);
            items.push(format!("PRINT (card {tag}):"));
            continue;
        }
        items.push(cards::float_text(word).unwrap_or_else(|| "invalid".into()));
    }
    items.join("  ")
}

/// Where in the source an address's code comes from: ` at t.mac:3 (X = 1/0)`.
fn source_of(symbols: &inspect::Symbols, addr: u16) -> Option<String> {
    symbols.source(addr).map(|s| format!("{s} ({})", s.text))
}

/// The report's lines after the cards: the stop, and why it was not the program's STOP.
fn stop_text(out: &runtime::RunOutput, symbols: &inspect::Symbols, hit: Option<&str>) -> String {
    let mut text = String::new();
    let kind = if out.card_limit {
        "card-limit"
    } else if out.timed_out {
        "timeout"
    } else {
        out.stop.name()
    };
    // the machine's own stop text says "Instruction limit" for a run ended between pieces
    let stop = if out.card_limit || out.timed_out {
        format!("IC: {:05}", out.stop.ic)
    } else {
        out.stop.to_string()
    };
    text.push_str(&format!(
        "stop: {kind} ({stop}); {}, {} = {:.1} s of simulated 650 time\n",
        diag::count(out.instructions, "instruction", "instructions"),
        diag::count(out.word_times, "word time", "word times"),
        out.word_times as f64 * machine::timing::WORD_TIME_S
    ));
    if let Some(h) = hit {
        text.push_str(&format!("stopped by {h}\n"));
    }
    if let Some(r) = out.domain_error() {
        text.push_str(&format!(
            "the runtime routine {r:?} stopped with a domain error (code {:04})",
            r.error_stop().unwrap_or(0)
        ));
        if let Some(src) = out.called_from.and_then(|a| source_of(symbols, a)) {
            text.push_str(&format!(", called from {src}"));
        }
        text.push('\n');
    } else if !out.stopped_normally() {
        if let Some(src) = source_of(symbols, out.stop.ic) {
            text.push_str(&format!("stopped at {src}\n"));
        }
    }
    text
}
