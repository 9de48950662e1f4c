//! `ibm650 deck list|join|split`: look at and rearrange card-deck files.
//!
//! * `deck list FILE [--wiring W] [--float]` — each card: number, the 80 columns, the words
//!   the wiring carries (8 under 8word, the default), aligned, with `--float` their values as
//!   653 floating words; load-card fields decoded.
//! * `deck join A B ... --into C` — SIMH `carddeck join`.
//! * `deck split SRC (--count N | --last N | --by 5cd|pat) --into F1 F2` — SIMH `carddeck split`
//!   (an empty F2 is not written).
//!
//! * `deck disasm FILE` — a 1-word SOAP load deck as SOAP-style symbolic lines (crates/soap);
//!   cards that are not SOAP II cards are listed as annotated comments.
//! * `deck show FILE [--cards N..M] [--svg F | --png F]` — card pictures (`deck_show.rs`).
//!
//! The reader warns (`FILE:LINE:COL: warning: ...`) about characters it reads as blank columns
//! and columns past 80; `--strict` makes them errors.

use super::error::Error;
use cards::{Deck, Wiring};
use clap::{Args, Subcommand, ValueEnum};
use jobs::{files, Location};
use std::path::{Path, PathBuf};

/// Arguments of `ibm650 deck`.
#[derive(Debug, Args)]
pub struct DeckArgs {
    /// The deck tool.
    #[command(subcommand)]
    pub command: DeckCommand,
    /// A character that the reader reads as a blank column, or columns past 80, is an error
    /// instead of a warning.
    #[arg(long, global = true)]
    pub strict: bool,
}

/// The deck tools.
#[derive(Debug, Subcommand)]
pub enum DeckCommand {
    /// Show each card: number, columns, the words under a wiring, load-card fields.
    List {
        /// The deck file.
        file: PathBuf,
        /// The 533 wiring (8word, soap, soapa, supersoap, is, it, fortransit, ra, fds).
        #[arg(long, default_value = "8word", value_parser = parse_wiring)]
        wiring: Wiring,
        /// Also show each word's value as a 653 floating word (mmmmmmmmcc).
        #[arg(long)]
        float: bool,
    },
    /// Draw cards as they look: printed digits, punched holes, interpreted text.
    Show {
        /// The deck file.
        file: PathBuf,
        /// Which cards: N, N..M, N.. or ..M (counted from 1; default all).
        #[arg(long, value_name = "N..M", value_parser = parse_range)]
        cards: Option<super::deck_show::CardRange>,
        /// Write the picture as SVG (a strip for several cards).
        #[arg(long, value_name = "OUT.svg")]
        svg: Option<PathBuf>,
        /// Write the picture as PNG.
        #[arg(long, value_name = "OUT.png")]
        png: Option<PathBuf>,
        /// PNG resolution: pixels per 1/100 inch (2 = a 1475 x 650 card).
        #[arg(long, default_value_t = 2.0)]
        scale: f64,
    },
    /// Join decks in order into one file.
    Join {
        /// The decks.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// The output file.
        #[arg(long, value_name = "FILE")]
        into: PathBuf,
    },
    /// Split a deck in two.
    Split {
        /// The deck to split.
        file: PathBuf,
        /// Split after N cards (negative: the last |N| cards go to the second file).
        #[arg(long, allow_negative_numbers = true, conflicts_with_all = ["last", "by"])]
        count: Option<i64>,
        /// The last N cards go to the second file.
        #[arg(long, conflicts_with = "by")]
        last: Option<u64>,
        /// Move 5-words-per-card load cards (5cd) or availability cards (pat) to the second file.
        #[arg(long)]
        by: Option<SplitKind>,
        /// The two output files.
        #[arg(long, num_args = 2, value_names = ["FIRST", "SECOND"], required = true)]
        into: Vec<PathBuf>,
    },
    /// List a 1-word SOAP load deck as SOAP-style symbolic lines (other cards annotated).
    Disasm {
        /// The deck file.
        file: PathBuf,
    },
}

/// What `split --by` moves.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum SplitKind {
    /// 5-words-per-card load cards.
    #[value(name = "5cd")]
    FiveCd,
    /// Availability cards.
    Pat,
}

fn parse_range(s: &str) -> Result<super::deck_show::CardRange, String> {
    s.parse()
}

fn parse_wiring(s: &str) -> Result<Wiring, String> {
    s.parse::<Wiring>().map_err(|_| {
        format!("unknown wiring {s:?} (known: 8word, soap, soapa, supersoap, is, it, fortransit, ra, fds)")
    })
}

/// Run a deck tool; returns the exit code.
pub fn run(args: &DeckArgs) -> i32 {
    let strict = args.strict;
    let result = match &args.command {
        DeckCommand::List {
            file,
            wiring,
            float,
        } => list(file, *wiring, *float, strict),
        // show and disasm read the deck their own way: its warnings (errors under --strict) first
        DeckCommand::Show {
            file,
            cards,
            svg,
            png,
            scale,
        } => read(file, strict).and_then(|_| {
            super::deck_show::show(&super::deck_show::ShowArgs {
                file,
                cards: *cards,
                svg: svg.as_ref(),
                png: png.as_ref(),
                scale: *scale,
            })
        }),
        DeckCommand::Join { files, into } => join(files, into, strict),
        DeckCommand::Split {
            file,
            count,
            last,
            by,
            into,
        } => split(file, *count, *last, *by, into, strict),
        DeckCommand::Disasm { file } => read(file, strict).and_then(|_| super::soap::disasm(file)),
    };
    match result {
        Ok(()) => 0,
        Err(e) => super::fail(&e),
    }
}

/// Read a deck; the reader's warnings go to standard error (errors with `strict`).
fn read(path: &Path, strict: bool) -> Result<Deck, Error> {
    let (deck, warnings) = files::read_deck_checked(path, &Location::file(path), strict)?;
    for w in warnings {
        eprintln!("{w}");
    }
    Ok(deck)
}

fn list(path: &Path, wiring: Wiring, float: bool, strict: bool) -> Result<(), Error> {
    let deck = read(path, strict)?;
    let mut out = String::new();
    for (i, card) in deck.cards.iter().enumerate() {
        out.push_str(&cards::describe_card_with(i + 1, card, wiring, float));
        if !out.ends_with('\n') {
            out.push('\n');
        }
    }
    super::print_stdout(&out);
    Ok(())
}

fn join(inputs: &[PathBuf], into: &Path, strict: bool) -> Result<(), Error> {
    let mut plan = outputs::Plan::new();
    for p in inputs {
        plan.input(p, "an input deck");
    }
    plan.output(into, "--into").check()?;
    let decks = inputs
        .iter()
        .map(|p| read(p, strict))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(outputs::write(
        into,
        cards::join(&decks).to_text().as_bytes(),
    )?)
}

fn split(
    path: &Path,
    count: Option<i64>,
    last: Option<u64>,
    by: Option<SplitKind>,
    into: &[PathBuf],
    strict: bool,
) -> Result<(), Error> {
    outputs::Plan::new()
        .input(path, "the deck to split")
        .output(&into[0], "FIRST")
        .output(&into[1], "SECOND")
        .check()?;
    let deck = read(path, strict)?;
    let (first, second) = match (count, last, by) {
        (Some(n), None, None) => cards::split_count(&deck, n),
        (None, Some(n), None) => cards::split_count(&deck, -(n.min(i64::MAX as u64) as i64)),
        (None, None, Some(SplitKind::FiveCd)) => cards::split_5cd(&deck),
        (None, None, Some(SplitKind::Pat)) => cards::split_pat(&deck),
        _ => {
            return Err(Error::Usage(
                "deck split needs one of --count N, --last N or --by 5cd|pat".into(),
            ))
        }
    };
    let done = jobs::deckops::write_halves(&into[0], &first, &into[1], &second)?;
    for p in &done.removed {
        eprintln!(
            "ibm650: note: removed {} (the second part is empty)",
            p.display()
        );
    }
    Ok(())
}
