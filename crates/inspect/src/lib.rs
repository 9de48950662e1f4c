//! # inspect — watching the IBM 650 run
//!
//! An [`Inspector`] is a [`machine::Observer`]: given to a run ([`machine::Machine::go_observed`]
//! or `resume_observed`) it writes an instruction trace ([`Settings::trace_from`],
//! [`Settings::trace_count`], text or JSON lines), and stops the machine with
//! [`machine::StopKind::Break`] at a breakpoint (an address about to be fetched, or an op code),
//! or after an instruction that changed a watched word. What stopped it is kept as a [`Hit`].
//!
//! [`Symbols`] name addresses and source cards: from a SOAP assembly done on the host, from a
//! MAC compilation (each instruction's MAC card and statement), or from a listing file (the host
//! listing of `ibm650 soap --listing`, or SOAP II's own 407 listing `print.txt`).
//!
//! The inspector only reads the machine (the observer is given `&Machine`): a traced run makes
//! the same word times, stops and cards as an untraced one. It does no file I/O: the trace goes
//! to any [`std::io::Write`] the caller opens.

pub mod panel;
pub mod symbols;
pub mod trace;

pub use symbols::{Source, Symbols, SymbolsError};
pub use trace::Format;

use biquinary::Word;
use machine::observer::ControlFlow;
use machine::{Executed, Machine, Observer};
use std::io::Write;

/// What to trace and where to stop (the command-line options `--trace-from`, `--trace-count`,
/// `--trace-format`, `--break`, `--break-op`, `--watch`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Settings {
    /// Skip this many executed instructions before tracing.
    pub trace_from: u64,
    /// Trace at most this many instructions (None: all).
    pub trace_count: Option<u64>,
    /// Text lines or JSON lines.
    pub format: Format,
    /// Stop before fetching an instruction from one of these addresses.
    pub breaks: Vec<u16>,
    /// Stop before fetching an instruction with one of these op codes.
    pub break_ops: Vec<u8>,
    /// Stop after an instruction that changed one of these words (drum, IAS, registers 8001-8003,
    /// index registers 8005-8007).
    pub watches: Vec<u16>,
}

impl Settings {
    /// True when nothing is asked of a run but a trace (or nothing at all).
    pub fn stops_nothing(&self) -> bool {
        self.breaks.is_empty() && self.break_ops.is_empty() && self.watches.is_empty()
    }
}

/// Why an inspector stopped the machine.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Hit {
    /// A breakpoint: the instruction at `address` is the next to be fetched.
    Break {
        /// The address.
        address: u16,
    },
    /// An op-code breakpoint: the instruction at `address` has op `op`.
    BreakOp {
        /// The op code.
        op: u8,
        /// Where the instruction is.
        address: u16,
    },
    /// The operator pressed the console's STOP key (Ctrl-C in `ibm650 console`): the machine
    /// stops before the next fetch.
    StopKey {
        /// The address of the next instruction.
        address: u16,
    },
    /// A watched word changed.
    Watch {
        /// The word's address.
        address: u16,
        /// Before.
        old: Option<Word>,
        /// After.
        new: Option<Word>,
        /// The instruction that changed it: its address and word.
        by: (u16, Word),
    },
}

impl Hit {
    /// One line for the user, with symbols where known: `breakpoint at 1000 (start)`, `watch
    /// 0027: 0000000000+ -> 0000000001+ by 0011 STU 0027 0030`.
    pub fn describe(&self, symbols: &Symbols) -> String {
        let at = |a: u16| symbols.addr_text(a);
        match self {
            Hit::Break { address } => format!("breakpoint at {}", at(*address)),
            Hit::BreakOp { op, address } => {
                let name = isa::op(*op).map_or(String::new(), |i| format!(" ({})", i.soap));
                format!("op-code breakpoint {op:02}{name} at {}", at(*address))
            }
            Hit::StopKey { address } => format!("the STOP key, before {}", at(*address)),
            Hit::Watch {
                address,
                old,
                new,
                by,
            } => {
                let w = |x: &Option<Word>| x.map_or("-".to_string(), |w| w.to_string());
                format!(
                    "watch {}: {} -> {} by the instruction at {} ({})",
                    at(*address),
                    w(old),
                    w(new),
                    at(by.0),
                    isa::disassemble(&by.1)
                )
            }
        }
    }
}

/// The observer: trace writer, breakpoints and watchpoints.
pub struct Inspector {
    settings: Settings,
    symbols: Symbols,
    out: Option<Box<dyn Write + Send>>,
    /// Instructions executed under this inspector (all runs).
    executed: u64,
    /// A run that continues from the breakpoint it stopped at goes past it once.
    skip: Option<u16>,
    watched: Vec<(u16, Option<Word>)>,
    hit: Option<Hit>,
    error: Option<std::io::Error>,
    /// Set from outside (a signal handler) to stop the machine before the next fetch.
    stop_key: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
}

impl std::fmt::Debug for Inspector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Inspector")
            .field("settings", &self.settings)
            .field("tracing", &self.out.is_some())
            .field("executed", &self.executed)
            .field("hit", &self.hit)
            .finish()
    }
}

impl Inspector {
    /// An inspector; `out` receives the trace (None: no trace).
    pub fn new(settings: Settings, symbols: Symbols, out: Option<Box<dyn Write + Send>>) -> Self {
        Inspector {
            watched: settings.watches.iter().map(|&a| (a, None)).collect(),
            settings,
            symbols,
            out,
            executed: 0,
            skip: None,
            hit: None,
            error: None,
            stop_key: None,
        }
    }

    /// A STOP key: when `key` becomes true the machine stops before the next fetch (and the key
    /// is released).
    pub fn set_stop_key(&mut self, key: std::sync::Arc<std::sync::atomic::AtomicBool>) {
        self.stop_key = Some(key);
    }

    /// Call before each run (GO or resume): takes the watched words' values as they are now
    /// and forgets the last hit. A run that continues from the breakpoint it stopped at goes
    /// past that breakpoint (as SIMH's GO after a breakpoint does); a run started at a
    /// breakpoint's address otherwise stops there at once.
    pub fn start_run(&mut self, m: &Machine) {
        for (a, v) in &mut self.watched {
            *v = m.read(*a);
        }
        self.skip = match self.hit {
            Some(Hit::Break { address }) | Some(Hit::BreakOp { address, .. })
                if address == m.ar() =>
            {
                Some(address)
            }
            _ => None,
        };
        self.hit = None;
    }

    /// What stopped the last run, if this inspector did.
    pub fn hit(&self) -> Option<&Hit> {
        self.hit.as_ref()
    }

    /// The symbols.
    pub fn symbols(&self) -> &Symbols {
        &self.symbols
    }

    /// The settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Change the breakpoints and watchpoints (the console's `break`/`watch`).
    pub fn settings_mut(&mut self) -> &mut Settings {
        &mut self.settings
    }

    /// Instructions executed under this inspector.
    pub fn executed(&self) -> u64 {
        self.executed
    }

    /// Flush the trace; the first write error, if any.
    pub fn finish(&mut self) -> std::io::Result<()> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        match &mut self.out {
            Some(o) => o.flush(),
            None => Ok(()),
        }
    }

    fn tracing(&self) -> bool {
        self.out.is_some()
            && self.error.is_none()
            && self.executed > self.settings.trace_from
            && self
                .settings
                .trace_count
                .is_none_or(|c| self.executed - self.settings.trace_from <= c)
    }
}

impl Observer for Inspector {
    fn before_fetch(&mut self, m: &Machine) -> ControlFlow<()> {
        if self
            .watched
            .iter()
            .map(|w| w.0)
            .ne(self.settings.watches.iter().copied())
        {
            self.watched = self
                .settings
                .watches
                .iter()
                .map(|&a| (a, m.read(a)))
                .collect();
        }
        let ar = m.ar();
        if let Some(key) = &self.stop_key {
            if key.swap(false, std::sync::atomic::Ordering::Relaxed) {
                self.hit = Some(Hit::StopKey { address: ar });
                return ControlFlow::Break(());
            }
        }
        if self.skip.take() == Some(ar) {
            return ControlFlow::Continue(());
        }
        if self.settings.breaks.contains(&ar) {
            self.hit = Some(Hit::Break { address: ar });
            return ControlFlow::Break(());
        }
        if !self.settings.break_ops.is_empty() {
            if let Some(op) = m
                .read(ar)
                .and_then(|w| isa::Fields::from_word(&w).ok())
                .map(|f| f.op)
            {
                if self.settings.break_ops.contains(&op) {
                    self.hit = Some(Hit::BreakOp { op, address: ar });
                    return ControlFlow::Break(());
                }
            }
        }
        ControlFlow::Continue(())
    }

    fn executed(&mut self, m: &Machine, e: &Executed) -> ControlFlow<()> {
        self.executed += 1;
        if self.tracing() {
            let line = trace::line(self.settings.format, self.executed, m, e, &self.symbols);
            if let Some(out) = &mut self.out {
                if let Err(err) = out.write_all(line.as_bytes()) {
                    self.error = Some(err);
                }
            }
        }
        let mut flow = ControlFlow::Continue(());
        for (a, old) in &mut self.watched {
            let new = m.read(*a);
            if new != *old {
                if self.hit.is_none() {
                    self.hit = Some(Hit::Watch {
                        address: *a,
                        old: *old,
                        new,
                        by: (e.ic, e.instruction),
                    });
                }
                *old = new;
                flow = ControlFlow::Break(());
            }
        }
        flow
    }
}

/// Parse an address for `--break`/`--watch`: 4 digits (0000-9999), or a symbol of `symbols`.
pub fn parse_address(text: &str, symbols: &Symbols) -> Result<u16, String> {
    let t = text.trim();
    if !t.is_empty() && t.len() <= 4 && t.bytes().all(|b| b.is_ascii_digit()) {
        return t.parse().map_err(|_| format!("{t:?} is not an address"));
    }
    symbols
        .lookup(t)
        .ok_or_else(|| format!("{t:?} is neither an address (0000-9999) nor a known symbol"))
}

/// Parse an op code for `--break-op`: two digits or a SOAP/SIMH mnemonic (`RAU`, `STOP`).
pub fn parse_op(text: &str) -> Result<u8, String> {
    let t = text.trim();
    if !t.is_empty() && t.len() <= 2 && t.bytes().all(|b| b.is_ascii_digit()) {
        return t.parse().map_err(|_| format!("{t:?} is not an op code"));
    }
    let up = t.to_ascii_uppercase();
    isa::op_by_soap_mnemonic(&up)
        .or_else(|| isa::op_by_mnemonic(&up))
        .map(|i| i.code)
        .ok_or_else(|| format!("{t:?} is neither an op code (00-99) nor a SOAP or SIMH mnemonic"))
}

#[cfg(test)]
mod tests;
