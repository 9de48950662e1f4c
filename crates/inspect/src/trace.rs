//! One trace line per executed instruction, as text or as a JSON object.
//!
//! Text: `      clock  IC   word         SIMH   SOAP  D    I    AR   upper        lower        distributor  wait  symbols and source`,
//! one instruction per line, fixed columns (see [`HEADER`]). JSON lines: one object per
//! instruction with the same fields (`n`, `clock`, `ic`, `word`, `simh`, `soap`, `d`, `i`, `ar`,
//! `upper`, `lower`, `dist`, `drum_wait`, `interlock_wait`, `word_times`, `branched`, `stop`,
//! and `sym_ic`/`sym_d`/`sym_i`/`source` when known).

use crate::symbols::Symbols;
use machine::{Executed, Machine};

/// Trace format.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Format {
    /// Fixed-column text lines.
    #[default]
    Text,
    /// One JSON object per line.
    Jsonl,
}

impl std::str::FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "text" => Ok(Format::Text),
            "jsonl" | "json" => Ok(Format::Jsonl),
            _ => Err(format!("unknown trace format {s:?} (text or jsonl)")),
        }
    }
}

/// The column heads of the text trace.
pub const HEADER: &str = "#     n       clock  IC    word         SIMH   SOAP  D     I     AR    upper        lower        distributor  wait  symbols / source\n";

/// The trace line of executed instruction number `n` (1-based, LF-terminated).
pub fn line(format: Format, n: u64, m: &Machine, e: &Executed, symbols: &Symbols) -> String {
    let sym = |a: u16| symbols.name(a);
    let source = symbols.source(e.ic);
    match format {
        Format::Text => {
            let mut s = format!(
                "{n:>7} {:>11}  {:04}  {}  {:<6} {:<4}  {:04}  {:04}  {:04}  {}  {}  {}  {:>4}",
                e.end,
                e.ic,
                e.instruction,
                e.info.simh,
                e.info.soap,
                e.da,
                e.ia,
                m.ar(),
                m.upper(),
                m.lower(),
                m.distributor(),
                e.drum_wait,
            );
            let mut notes = Vec::new();
            for (what, a) in [("", e.ic), ("D=", e.da), ("I=", e.ia)] {
                if let Some(name) = sym(a) {
                    notes.push(format!("{what}{name}"));
                }
            }
            if let Some(src) = source {
                notes.push(src.to_string());
            }
            if let Some(k) = e.stop {
                notes.push(format!("stop: {}", k.name()));
            }
            if !notes.is_empty() {
                s.push_str("  ");
                s.push_str(&notes.join(" "));
            }
            s.push('\n');
            s
        }
        Format::Jsonl => {
            let mut v = serde_json::json!({
                "n": n,
                "clock": e.end,
                "ic": e.ic,
                "word": e.instruction.to_string(),
                "simh": e.info.simh,
                "soap": e.info.soap,
                "d": e.da,
                "i": e.ia,
                "ar": m.ar(),
                "upper": m.upper().to_string(),
                "lower": m.lower().to_string(),
                "dist": m.distributor().to_string(),
                "drum_wait": e.drum_wait,
                "interlock_wait": e.interlock_wait,
                "word_times": e.word_times(),
                "branched": e.branched,
                "stop": e.stop.map(|k| k.name()),
            });
            if let Some(obj) = v.as_object_mut() {
                for (key, a) in [("sym_ic", e.ic), ("sym_d", e.da), ("sym_i", e.ia)] {
                    if let Some(name) = sym(a) {
                        obj.insert(key.into(), name.into());
                    }
                }
                if let Some(src) = source {
                    obj.insert("source".into(), src.to_string().into());
                    obj.insert("statement".into(), src.text.clone().into());
                }
            }
            let mut s = v.to_string();
            s.push('\n');
            s
        }
    }
}
