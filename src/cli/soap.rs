//! `ibm650 soap SRC -o DECK.dck [--print FILE] [--listing FILE] [--json] [--optimizer soap|better]
//! [--continue]` — SOAP II on the host (crates/soap).
//!
//! Writes the punched deck exactly as SOAP II on SIMH punches it (`deck_out.dck`), optionally the
//! 407 listing (`print.txt`, CR LF lines), the host listing with drum locations, latencies and the
//! symbol table, or the whole assembly as JSON on standard output. Diagnostics go to standard error
//! as `file:line:col: severity: card NNNN: message`. Exit code 1 when SOAP II would have halted or
//! flagged a card (BLANK L/OP/D/I, BYPASS) or when a non-empty source assembled to nothing, 2 for
//! unreadable input or a refused or unwritable output.

use super::error::Error;
use clap::{Args, ValueEnum};
use jobs::{files, Location};
use std::path::{Path, PathBuf};

/// Arguments of `ibm650 soap`.
#[derive(Debug, Args)]
pub struct SoapArgs {
    /// SOAP II source (card images, one per line).
    pub source: PathBuf,
    /// The punched deck (SOAP II's `deck_out.dck`).
    #[arg(short = 'o', long = "output", value_name = "DECK.dck")]
    pub output: Option<PathBuf>,
    /// Also write the 407 listing SOAP II prints (`print.txt`).
    #[arg(long, value_name = "FILE")]
    pub print: Option<PathBuf>,
    /// Write the host listing: locations, latencies, symbol table.
    #[arg(long, value_name = "FILE")]
    pub listing: Option<PathBuf>,
    /// Print the whole assembly as JSON on standard output.
    #[arg(long)]
    pub json: bool,
    /// Placement: SOAP II's own (byte-identical decks) or the host's better one.
    #[arg(long, value_enum, default_value_t = OptimizerArg::Soap)]
    pub optimizer: OptimizerArg,
    /// Continue after SOAP II's halts 0111/0222 as an operator pressing GO would.
    #[arg(long = "continue")]
    pub continue_after_halt: bool,
}

/// `--optimizer`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum OptimizerArg {
    /// SOAP II's placement.
    Soap,
    /// Fewer lost word times than SOAP II.
    Better,
}

/// One output file's renderer.
type Render = fn(&soap::Assembly) -> String;

/// Run `ibm650 soap`; returns the exit code.
pub fn run(args: &SoapArgs) -> i32 {
    match assemble(args) {
        Ok(code) => code,
        Err(e) => super::fail(&e),
    }
}

fn assemble(args: &SoapArgs) -> Result<i32, Error> {
    if args.output.is_none() && args.print.is_none() && args.listing.is_none() && !args.json {
        return Err(Error::Usage(
            "nothing to write: give -o DECK.dck, --print FILE, --listing FILE or --json".into(),
        ));
    }
    let outputs: [(&Option<PathBuf>, &str, Render); 3] = [
        (&args.output, "-o", soap::Assembly::deck_text),
        (&args.print, "--print", soap::Assembly::print_text),
        (&args.listing, "--listing", soap::Assembly::listing_text),
    ];
    let mut plan = outputs::Plan::new();
    plan.input(&args.source, "the source");
    for (path, role, _) in &outputs {
        if let Some(p) = path {
            plan.output(p, *role);
        }
    }
    plan.check()?;
    let source = files::read_text(
        &args.source,
        &Location::file(Path::new("command line")),
        "a SOAP source",
    )?;
    let opts = soap::Options {
        file_name: args.source.display().to_string(),
        optimizer: match args.optimizer {
            OptimizerArg::Soap => soap::Optimizer::Soap,
            OptimizerArg::Better => soap::Optimizer::Better,
        },
        continue_after_halt: args.continue_after_halt,
    };
    let asm = soap::assemble(&source, &opts);
    for d in &asm.diagnostics {
        eprintln!("{d}");
    }
    let mut commit = outputs::Commit::new();
    for (path, _, text) in outputs {
        if let Some(p) = path {
            commit.replace(outputs::stage(p, text(&asm).as_bytes())?);
        }
    }
    commit.apply()?;
    if args.json {
        super::print_stdout(&asm.to_json());
        super::print_stdout("\n");
    }
    if let Some(h) = &asm.halt {
        eprintln!(
            "ibm650: SOAP II halted at card {:04} ({}:{}): {}",
            h.card,
            args.source.display(),
            h.line,
            h.kind.message()
        );
    }
    // SOAP II reads all-upper-case cards as load or availability cards: a non-empty source that
    // assembles to no card at all is an error, not a success
    let nothing = asm.deck_text().is_empty() && source.lines().any(|l| !l.trim().is_empty());
    if nothing {
        eprintln!(
            "{}:1:1: error: nothing was assembled: no card of the source became an instruction or a constant (SOAP II reads upper-case cards as load or availability cards; write the source in lower case)",
            args.source.display()
        );
    }
    Ok(if asm.halt.is_some() || asm.has_errors() || nothing {
        1
    } else {
        0
    })
}

/// `ibm650 deck disasm FILE`: a 1-word SOAP load deck as SOAP-style symbolic lines; cards that
/// are not SOAP II output cards are listed as annotated comments, with a note on standard error.
pub fn disasm(path: &Path) -> Result<(), Error> {
    let bytes = files::read_bytes(path, &Location::file(Path::new("command line")))?;
    let d = soap::disassemble(&String::from_utf8_lossy(&bytes));
    for n in &d.notes {
        eprintln!("{}:{}:1: note: {}", path.display(), n.line, n.message);
    }
    let mut out = d.lines.join("\n");
    out.push('\n');
    super::print_stdout(&out);
    Ok(())
}
