//! # soap — a SOAP II-compatible symbolic optimal assembler for the IBM 650, on the host
//!
//! [`assemble`] reads SOAP II source card images (one card per text line) and produces exactly
//! what SOAP II, run by the kit script `run_soap.ini` on Open SIMH, punches (`deck_out.dck`) and
//! prints (`print.txt`), byte for byte: the specification is `../shared/spec/SOAP.md`, written
//! from SOAP II's own source and checked against SIMH; `docs/soap.md` describes the input format,
//! the pseudo-ops, the placement algorithm and the output.
//!
//! Beyond SOAP II the [`Assembly`] also carries diagnostics with file/line/card/column, a symbol
//! table, a per-card listing with optimum positions and latencies ([`Assembly::listing_text`]),
//! and a JSON form ([`Assembly::to_json`]). [`disassemble`] turns a 1-word load deck back into
//! SOAP source lines.
//!
//! ```
//! let src = "                                          startrau 0100\n";
//! let asm = soap::assemble(src, &soap::Options::default());
//! assert_eq!(asm.deck[0], "6I1954195C      0001240000800?600100000E  startrau 0100");
//! ```

mod assembler;
mod avail;
mod chars;
mod disasm;
mod fields;
mod listing;
mod optable;
mod optimizer;
mod output;
mod pseudo;
mod reloc;
mod symbols;

pub use disasm::{disassemble, DisasmNote, Disassembly};
pub use optable::{mnemonic, Pseudo};
pub use output::Flags;
pub use symbols::{Origin, Symbol};

/// Options of an assembly.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// The source file name used in diagnostics (may be empty).
    pub file_name: String,
    /// Placement strategy: SOAP II's own (default, byte-identical) or the host's better one.
    pub optimizer: Optimizer,
    /// Behave as if the operator pressed GO after programmed stops 0111 (symbol table full) and
    /// 0222 (drum packed), as SOAP II allows (SOAP.md §13): the field becomes an error (BLANK
    /// L/D/I, BYPASS) and assembly goes on; stop 0111 is not repeated until BOP, and after 0222
    /// every search fails until BLA or BOP. Default (false) is `run_soap.ini`'s behaviour: the
    /// assembly ends at the stop.
    pub continue_after_halt: bool,
}

/// Placement strategy.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Optimizer {
    /// Exactly SOAP II's placement: the deck is byte-identical to SOAP II's.
    #[default]
    Soap,
    /// SOAP II's rules, but symbols first met in an address field may be placed in advance at the
    /// drum position that minimises the word times lost over *all* their references (SOAP II only
    /// sees the first). Accepted only when the total lost word times drop; the deck then differs
    /// from SOAP II's (see docs/soap.md).
    Better,
}

/// Severity of a diagnostic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// SOAP II flags the card (BLANK L/D/I/OP, BYPASS) or halts.
    Error,
    /// Legal for SOAP II but almost certainly not what was meant (or unsupported behaviour).
    Warning,
    /// Information.
    Note,
}

/// A diagnostic about one card.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Diagnostic {
    /// Error, warning or note.
    pub severity: Severity,
    /// Source file name (from [`Options::file_name`]).
    pub file: String,
    /// Source line (1-based; 0 if not tied to a line).
    pub line: usize,
    /// SOAP's card number (0–9999) of the card.
    pub card: u32,
    /// Card column (1-based) of the field concerned; 0 if none.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sev = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Note => "note",
        };
        let file = if self.file.is_empty() {
            "<source>"
        } else {
            &self.file
        };
        if self.line == 0 {
            return write!(f, "{file}: {sev}: {}", self.message);
        }
        write!(
            f,
            "{file}:{}:{}: {sev}: card {:04}: {}",
            self.line,
            self.column.max(1),
            self.card,
            self.message
        )
    }
}

/// Why SOAP II stopped before the end of the deck.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum HaltKind {
    /// Programmed stop 0111: a new symbol when 400 are stored.
    SymbolTableFull,
    /// Programmed stop 0222: the optimum search found no free drum word.
    DrumPacked,
    /// A card of type 3–9: SOAP II jumps into unrelated code.
    BadCardType(u8),
    /// A numeric op with non-digits: SOAP II computes a garbage code.
    GarbageOp,
    /// The timing word of this op was damaged by a reservation ≥ 2000 ("Opcode Execution
    /// Error" on SIMH).
    TimingDamaged(u8),
    /// BLR/BLA/REG/RBR with I < D: SOAP II loops forever.
    EndlessLoop(Pseudo),
    /// A type-2 address with a region letter other than C, D, F.
    BadRelocationLetter(char),
}

impl HaltKind {
    /// The programmed-stop code in the accumulator (0111, 0222), if it is one.
    pub fn stop_code(&self) -> Option<u16> {
        match self {
            HaltKind::SymbolTableFull => Some(111),
            HaltKind::DrumPacked => Some(222),
            _ => None,
        }
    }

    /// The stop as SIMH reports it, when SOAP II stops in a defined way.
    pub fn simh_stop(&self) -> Option<&'static str> {
        match self {
            HaltKind::SymbolTableFull => {
                Some("Programmed Stop, IC: 01664 ( 0101111218+   STOP  0111  1218 )")
            }
            HaltKind::DrumPacked => {
                Some("Programmed Stop, IC: 01914 ( 0102221318+   STOP  0222  1318 )")
            }
            _ => None,
        }
    }

    /// A human description.
    pub fn message(&self) -> String {
        match self {
            HaltKind::SymbolTableFull => {
                "symbol table full (400 symbols): SOAP II halts with programmed stop 0111; this card and the rest of the deck are not assembled".into()
            }
            HaltKind::DrumPacked => {
                "drum full: no free word for the optimum search; SOAP II halts with programmed stop 0222; this card and the rest of the deck are not assembled".into()
            }
            HaltKind::BadCardType(t) => {
                format!("card type {t} is not valid (0, 1 or 2): SOAP II runs into unrelated code; assembly stopped")
            }
            HaltKind::GarbageOp => {
                "numeric operation code with non-digits: SOAP II computes a garbage code (Opcode Execution Error); assembly stopped".into()
            }
            HaltKind::TimingDamaged(op) => format!(
                "the timing word of op {op:02} was damaged by an earlier reservation of an address ≥ 2000: SOAP II stops (Opcode Execution Error)"
            ),
            HaltKind::EndlessLoop(p) => {
                let name = format!("{p:?}").to_uppercase();
                format!("{name} with I < D: SOAP II loops forever; assembly stopped")
            }
            HaltKind::BadRelocationLetter(c) => format!(
                "type-2 address with region letter {c} (only C, D, F relocate): SOAP II runs into unrelated code; assembly stopped"
            ),
        }
    }
}

/// A halt of SOAP II: the output holds the cards punched before it.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Halt {
    /// Why.
    pub kind: HaltKind,
    /// Card number of the card being processed.
    pub card: u32,
    /// Its source line.
    pub line: usize,
    /// The column of the field that caused it.
    pub column: usize,
}

/// What kind of card a listing entry is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CardKind {
    /// An instruction or numeric constant (generating).
    Instruction,
    /// An ALF constant (generating).
    Alf,
    /// A pseudo-op (non-generating).
    Pseudo,
    /// A bypassed EQU/SYN (non-generating).
    Bypass,
    /// A comment (type 1).
    Comment,
    /// A relocatable (type-2) card: SIMH punches it as non-generating.
    Relocatable,
    /// An availability card punched by PAT.
    Availability,
}

/// One punched card, as the listing sees it.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct ListingEntry {
    /// Card number printed on the card (None for availability cards).
    pub card: Option<u32>,
    /// Source line (0 for availability cards).
    pub line: usize,
    /// Kind of card.
    pub kind: CardKind,
    /// Source columns 41–72 (upper case, trailing blanks trimmed).
    pub source: String,
    /// Drum (or 800X/core) location of the word, for generating cards.
    pub location: Option<i64>,
    /// The assembled word (10 digits), for generating cards.
    pub word: Option<u64>,
    /// Sign of the word.
    pub negative: bool,
    /// The word's location is 800X: it is only loaded into the distributor.
    pub x800: bool,
    /// BLANK flags.
    pub flags: Flags,
    /// Optimum position of D (0–49) that SOAP aimed at.
    pub d_optimum: Option<i64>,
    /// Optimum position of I (0–49) that SOAP aimed at.
    pub i_optimum: Option<i64>,
    /// Word times lost on D versus the optimum: drum D of a symbolic op whose D is a timed operand
    /// (data word or branch target; not NOP/HLT, shifts, index, I/O ops, constants).
    pub d_latency: Option<i64>,
    /// Word times lost on I versus the optimum (drum I of a symbolic op only; not for constants).
    pub i_latency: Option<i64>,
}

/// The result of an assembly.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Assembly {
    /// The source file name ([`Options::file_name`]; may be empty).
    pub file: String,
    /// The punched deck, one card per element, as SIMH writes it (trailing blanks removed,
    /// without the LF). See [`Assembly::deck_text`].
    pub deck: Vec<String>,
    /// The 407 print lines, one per punched card, not trimmed, without the CR LF. See
    /// [`Assembly::print_text`].
    pub print: Vec<String>,
    /// SOAP II's halt, if it stopped (the outputs then end with the previous card).
    pub halt: Option<Halt>,
    /// Programmed stops the operator continued from ([`Options::continue_after_halt`]).
    pub stops: Vec<Halt>,
    /// The stop message SIMH prints at the end of the assembly step of `run_soap.ini`: the
    /// "I/O Error" of the read after the last card (IC 01950; 01196 when the last card was
    /// PAT; 08003 after a comment or a pseudo-op other than ALF and PAT that
    /// was not bypassed) or the programmed stop; `None` for stops SOAP II does not make in a defined way.
    pub simh_end: Option<String>,
    /// Errors, warnings and notes.
    pub diagnostics: Vec<Diagnostic>,
    /// The symbol table at the end (in order of entry).
    pub symbols: Vec<Symbol>,
    /// Defined regions (letter, origin).
    pub regions: Vec<(char, i64)>,
    /// One entry per punched card.
    pub listing: Vec<ListingEntry>,
}

impl Assembly {
    /// The deck file exactly as SIMH writes it (LF-terminated lines).
    pub fn deck_text(&self) -> String {
        let mut s = String::with_capacity(self.deck.len() * 72);
        for l in &self.deck {
            s.push_str(l);
            s.push('\n');
        }
        s
    }

    /// The print file exactly as SIMH writes it (CR LF-terminated lines).
    pub fn print_text(&self) -> String {
        let mut s = String::with_capacity(self.print.len() * 80);
        for l in &self.print {
            s.push_str(l);
            s.push_str("\r\n");
        }
        s
    }

    /// True if any diagnostic is an error or SOAP halted.
    pub fn has_errors(&self) -> bool {
        self.halt.is_some()
            || self
                .diagnostics
                .iter()
                .any(|d| d.severity == Severity::Error)
    }

    /// Total word times lost against SOAP's optimum positions, over all symbolic instructions
    /// (each counted once): the listing's DLAT + ILAT.
    pub fn lost_word_times(&self) -> i64 {
        self.listing
            .iter()
            .map(|e| e.d_latency.unwrap_or(0) + e.i_latency.unwrap_or(0))
            .sum()
    }

    /// The whole assembly as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
    }

    /// A human listing: drum locations, words, optimum positions and latencies per card, then
    /// the symbol table and summary statistics.
    pub fn listing_text(&self) -> String {
        listing::render(self)
    }
}

/// Assembles a SOAP II source deck (text, one card per line).
pub fn assemble(source: &str, opts: &Options) -> Assembly {
    let mut a = match opts.optimizer {
        Optimizer::Soap => assembler::Soap::new(opts).run(source),
        Optimizer::Better => optimizer::assemble_better(source, opts),
    };
    a.file = opts.file_name.clone();
    a
}
