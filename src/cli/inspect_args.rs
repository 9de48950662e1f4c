//! The options every way of running shares (`run`, `mac --run`, `trajectory`, `simh`): `--trace FILE` (`-` = standard error), `--trace-from N`, `--trace-count N`,
//! `--trace-format text|jsonl`, `--symbols LISTING`, `--break ADDR` (several), `--break-op OP`
//! (several), `--watch ADDR` (several). See docs/inspect.md.

use super::error::Error;
use clap::Args;
use jobs::{files, Location};
use std::path::{Path, PathBuf};

/// Trace and breakpoint options.
#[derive(Debug, Args, Clone, Default)]
pub struct InspectArgs {
    /// Trace every instruction into FILE (`-` = standard error).
    #[arg(long, value_name = "FILE", help_heading = "Trace and breakpoints")]
    pub trace: Option<PathBuf>,
    /// Start the trace after N executed instructions.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 0,
        help_heading = "Trace and breakpoints"
    )]
    pub trace_from: u64,
    /// Trace at most N instructions.
    #[arg(long, value_name = "N", help_heading = "Trace and breakpoints")]
    pub trace_count: Option<u64>,
    /// Trace format: text (fixed columns) or jsonl (one JSON object per instruction).
    #[arg(long, value_name = "FORMAT", default_value = "text", value_parser = parse_format, help_heading = "Trace and breakpoints")]
    pub trace_format: inspect::Format,
    /// Names and source cards from a SOAP listing (`ibm650 soap --listing`, or SOAP II's print.txt).
    #[arg(long, value_name = "LISTING", help_heading = "Trace and breakpoints")]
    pub symbols: Option<PathBuf>,
    /// Stop before the instruction at ADDR (4 digits or a symbol); may be given several times.
    #[arg(
        long = "break",
        value_name = "ADDR",
        help_heading = "Trace and breakpoints"
    )]
    pub breaks: Vec<String>,
    /// Stop before an instruction with this op code (2 digits or a mnemonic: RAU, HLT, STOP).
    #[arg(
        long = "break-op",
        value_name = "OP",
        help_heading = "Trace and breakpoints"
    )]
    pub break_ops: Vec<String>,
    /// Stop after an instruction that changes the word at ADDR; may be given several times.
    #[arg(
        long = "watch",
        value_name = "ADDR",
        help_heading = "Trace and breakpoints"
    )]
    pub watches: Vec<String>,
}

fn parse_format(s: &str) -> Result<inspect::Format, String> {
    s.parse()
}

impl InspectArgs {
    /// The `--trace` file when it is a file (not `-`, standard error): an output to check.
    pub fn trace_file(&self) -> Option<&Path> {
        self.trace.as_deref().filter(|t| *t != Path::new("-"))
    }

    /// True when a run must be observed.
    pub fn observed(&self) -> bool {
        self.trace.is_some()
            || !self.breaks.is_empty()
            || !self.break_ops.is_empty()
            || !self.watches.is_empty()
    }

    /// The symbols of `--symbols`, merged into `known` (the program's own, when we assembled or
    /// compiled it).
    pub fn symbols(&self, mut known: inspect::Symbols) -> Result<inspect::Symbols, Error> {
        if let Some(p) = &self.symbols {
            let bytes = files::read_bytes(p, &Location::file(Path::new("command line")))?;
            let text = String::from_utf8_lossy(&bytes);
            let s = inspect::Symbols::from_listing(&text, &p.display().to_string())
                .map_err(|e| Error::Usage(e.to_string()))?;
            known.merge(&s);
        }
        Ok(known)
    }

    /// The symbols of `--symbols` alone and the settings resolved with them (for runs of
    /// programs we did not assemble: `run`, `simh`).
    pub fn resolve(&self) -> Result<(inspect::Symbols, inspect::Settings), Error> {
        let symbols = self.symbols(inspect::Symbols::new())?;
        let settings = self.settings(&symbols)?;
        Ok((symbols, settings))
    }

    /// The settings, addresses resolved with `symbols`.
    pub fn settings(&self, symbols: &inspect::Symbols) -> Result<inspect::Settings, Error> {
        let usage = |opt: &str, e: String| Error::Usage(format!("--{opt}: {e}"));
        let addrs = |opt: &str, v: &[String]| -> Result<Vec<u16>, Error> {
            v.iter()
                .map(|a| inspect::parse_address(a, symbols).map_err(|e| usage(opt, e)))
                .collect()
        };
        Ok(inspect::Settings {
            trace_from: self.trace_from,
            trace_count: self.trace_count,
            format: self.trace_format,
            breaks: addrs("break", &self.breaks)?,
            watches: addrs("watch", &self.watches)?,
            break_ops: self
                .break_ops
                .iter()
                .map(|o| inspect::parse_op(o).map_err(|e| usage("break-op", e)))
                .collect::<Result<_, _>>()?,
        })
    }
}
