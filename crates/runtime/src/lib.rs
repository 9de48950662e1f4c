//! # runtime — the MAC runtime library and the harness that runs compiled MAC programs
//!
//! The library itself is SOAP II symbolic code in `programs/lib/*.soap` (one file per group
//! of routines; `programs/lib/src/*.s` is the compact source they are generated from). It
//! implements the interface fixed by the compiler in [`mac::runtime`]: the transfer vector at
//! 1000 + k in [`mac::runtime::Routine::ALL`] order, the `LDD ret / entry` linkage, floating
//! results in the upper accumulator with the lower accumulator zero, domain errors as
//! programmed stops with the routine's error code, and the READ/PUNCH/PRINT card formats.
//! `docs/runtime.md` describes every routine's algorithm, constants and measured accuracy.
//!
//! All routines at full accuracy do not fit the library area (1000–1999) together, so a program
//! gets only the routines it uses ([`routines_used`] reads them from the compiler's `EQU`
//! cards), with temporaries and exit words in the 653's immediate-access storage, and — when a
//! selection with ARCTAN/ATAN2 still does not fit — the compact fixed-point ARCTAN/ATAN2 (as
//! accurate), and only as a last resort the smallest, floating-point one ([`Variant`]). A vector word of a routine that is not loaded stops with
//! [`NOT_LOADED_STOP`].
//!
//! This crate assembles the library with the host SOAP II ([`library_deck_for`]), loads it and a
//! compiled program into a fresh 2K machine with the 653 ([`run_program`]), and converts
//! between host floats and 653 floating words ([`decode_float_word`], [`encode_float_word`]).
//! [`Session`] keeps a machine with the library loaded for calling single routines (the
//! accuracy tests use it).

mod float;
mod session;

pub use float::{
    data_cards, decode_card, decode_float_word, encode_float_word, try_encode_float_word,
    ulp_error, ulp_of, word_distance,
};
pub use session::{CallResult, Session};

use cards::{Card, Wiring};
use mac::runtime::Routine;
use machine::{Config, DrumSize, Machine, Stop, StopKind};

/// The library source files (`programs/lib/*.soap`), in assembly order.
pub const LIBRARY_FILES: [(&str, &str); 17] = [
    (
        "00_head.soap",
        include_str!("../../../programs/lib/00_head.soap"),
    ),
    (
        "01_float.soap",
        include_str!("../../../programs/lib/01_float.soap"),
    ),
    (
        "02_fix.soap",
        include_str!("../../../programs/lib/02_fix.soap"),
    ),
    (
        "03_sqrt.soap",
        include_str!("../../../programs/lib/03_sqrt.soap"),
    ),
    (
        "04_io.soap",
        include_str!("../../../programs/lib/04_io.soap"),
    ),
    (
        "05_norm.soap",
        include_str!("../../../programs/lib/05_norm.soap"),
    ),
    (
        "06_exp.soap",
        include_str!("../../../programs/lib/06_exp.soap"),
    ),
    (
        "07_log.soap",
        include_str!("../../../programs/lib/07_log.soap"),
    ),
    (
        "08_trig.soap",
        include_str!("../../../programs/lib/08_trig.soap"),
    ),
    (
        "09_tan.soap",
        include_str!("../../../programs/lib/09_tan.soap"),
    ),
    (
        "10_atan.soap",
        include_str!("../../../programs/lib/10_atan.soap"),
    ),
    (
        "11_atan2.soap",
        include_str!("../../../programs/lib/11_atan2.soap"),
    ),
    (
        "12_pow.soap",
        include_str!("../../../programs/lib/12_pow.soap"),
    ),
    (
        "13_arctan.soap",
        include_str!("../../../programs/lib/13_arctan.soap"),
    ),
    (
        "14_atanfp.soap",
        include_str!("../../../programs/lib/14_atanfp.soap"),
    ),
    (
        "15_nrmx.soap",
        include_str!("../../../programs/lib/15_nrmx.soap"),
    ),
    (
        "16_arctanfp.soap",
        include_str!("../../../programs/lib/16_arctanfp.soap"),
    ),
];

/// Which implementation of ARCTAN and ATAN2 a library build uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Variant {
    /// The fixed-point routines (within 1 unit of the correctly rounded result).
    #[default]
    Accurate,
    /// The compact fixed-point ARCTAN/ATAN2 (`14_atanfp`, also within 1 unit; about 40 words
    /// fewer), used when a selection does not fit with the accurate ones. With the library area
    /// 1000–1999 every selection fits in the accurate form, so this is only chosen explicitly
    /// ([`library_deck_variant`]) by a caller who wants the smaller library.
    CompactArctan,
}

/// The programmed-stop code of a vector word whose routine was not loaded.
pub const NOT_LOADED_STOP: u16 = 199;

/// Where each routine lives: (source files it needs besides `00_head`, exit word, entry).
fn layout(r: Routine, variant: Variant) -> (&'static [&'static str], &'static str, &'static str) {
    use Routine::*;
    match (r, variant) {
        (Arctan, Variant::CompactArctan) => {
            return (&["14_atanfp.soap", "16_arctanfp.soap"], "xatan", "as11")
        }
        (Atan2, Variant::CompactArctan) => return (&["14_atanfp.soap"], "xatn2", "as21"),
        _ => {}
    }
    match r {
        Float => (&["01_float.soap"], "xflot", "flot1"),
        Fix => (&["02_fix.soap"], "xfix", "fix1"),
        Sqrt => (&["03_sqrt.soap"], "xsqrt", "sqrt1"),
        Sin => (&["15_nrmx.soap", "08_trig.soap"], "tgex", "sin1"),
        Cos => (&["15_nrmx.soap", "08_trig.soap"], "tgex", "cos1"),
        Tan => (
            &["15_nrmx.soap", "08_trig.soap", "09_tan.soap"],
            "tgex",
            "tan1",
        ),
        Arctan => (
            &[
                "05_norm.soap",
                "15_nrmx.soap",
                "10_atan.soap",
                "13_arctan.soap",
            ],
            "xatan",
            "atan1",
        ),
        Atan2 => (
            &[
                "05_norm.soap",
                "15_nrmx.soap",
                "10_atan.soap",
                "11_atan2.soap",
            ],
            "xatn2",
            "atn21",
        ),
        Exp => (&["06_exp.soap"], "xexp", "exp1"),
        Log => (&["05_norm.soap", "07_log.soap"], "xlog", "log1"),
        Pow => (
            &["05_norm.soap", "06_exp.soap", "07_log.soap", "12_pow.soap"],
            "xpow",
            "pow1",
        ),
        RdNew => (&["04_io.soap"], "xrdnw", "rdnw1"),
        RdVal => (&["04_io.soap"], "xrdvl", "rdvl1"),
        PcVal => (&["04_io.soap"], "xpcvl", "pcvl1"),
        PcEnd => (&["04_io.soap"], "xpcnd", "pcnd1"),
        PrNew => (&["04_io.soap"], "xprnw", "prnw1"),
    }
}

/// One SOAP II card image (columns 41-72) with absolute location/D/I fields.
fn card(loc: &str, op: &str, d: &str, i: &str, remark: &str) -> String {
    format!("{:40}  {loc:<5}{op:<3}{d:<5} {i:<5} {remark}", "")
        .trim_end()
        .to_string()
}

/// The generated prologue: reservation of the program area, the transfer vector and ARG2.
fn prologue(_loaded: &[Routine]) -> String {
    let mut s = String::new();
    let lib = mac::runtime::LIB_FIRST;
    let last_entry = Routine::ALL.iter().map(|r| r.entry()).max().unwrap_or(lib);
    s.push_str(&card(
        ".",
        "blr",
        &format!(" {:04}", 0),
        &format!(" {:04}", lib - 1),
        "program",
    ));
    s.push('\n');
    s.push_str(&card(
        ".",
        "blr",
        &format!(" {lib:04}"),
        &format!(" {last_entry:04}"),
        "vector",
    ));
    s.push('\n');
    let a2 = mac::runtime::ARG2;
    s.push_str(&card(
        ".",
        "blr",
        &format!(" {a2:04}"),
        &format!(" {a2:04}"),
        "arg2",
    ));
    s.push('\n');
    s.replace(".    ", "     ")
}

/// The generated transfer vector (after `00_head`, which defines the exit words by EQU).
fn vector(loaded: &[Routine], variant: Variant) -> String {
    let mut s = String::new();
    for r in Routine::ALL {
        let loc = format!(" {:04}", r.entry());
        let remark = format!("{r:?}").to_lowercase();
        let line = if loaded.contains(&r) {
            let (_, exit, entry) = layout(r, variant);
            card(&loc, "std", exit, entry, &remark)
        } else {
            card(
                &loc,
                "hlt",
                &format!(" {NOT_LOADED_STOP:04}"),
                &loc,
                "not loaded",
            )
        };
        s.push_str(&line);
        s.push('\n');
    }
    s.replace(".    ", "     ")
}

/// The library source for a selection of routines: the generated prologue, `00_head`, and
/// the files the routines need, in file order.
pub fn library_source_for(routines: &[Routine]) -> String {
    library_source_variant(routines, Variant::Accurate)
}

/// [`library_source_for`] with a choice of implementation.
pub fn library_source_variant(routines: &[Routine], variant: Variant) -> String {
    let mut files: Vec<&str> = vec!["00_head.soap"];
    for &r in routines {
        for f in layout(r, variant).0 {
            if !files.contains(f) {
                files.push(f);
            }
        }
    }
    let mut s = prologue(routines);
    let is_blr = |l: &str| l.get(47..50) == Some("blr");
    // every reservation first, so that SOAP places no code in a table of a later file
    for (name, text) in LIBRARY_FILES {
        if files.contains(&name) {
            for l in text.lines().filter(|l| is_blr(l)) {
                s.push_str(l);
                s.push('\n');
            }
        }
    }
    for (name, text) in LIBRARY_FILES {
        if files.contains(&name) {
            for l in text.lines().filter(|l| !is_blr(l)) {
                s.push_str(l);
                s.push('\n');
            }
            if name == "00_head.soap" {
                s.push_str(&vector(routines, variant));
            }
        }
    }
    s
}

/// The routines a compiled program uses, from the `EQU` cards for the library entry symbols
/// that the compiler puts in its SOAP source (they are echoed in the punched deck).
pub fn routines_used(program: &[Card]) -> Vec<Routine> {
    let mut used = Vec::new();
    for c in program {
        let t = c.to_text();
        let t: Vec<char> = t.chars().collect();
        let field = |a: usize, b: usize| -> String {
            t.get(a - 1..b.min(t.len()))
                .map(|x| x.iter().collect::<String>())
                .unwrap_or_default()
        };
        if field(48, 50) != "equ" {
            continue;
        }
        let sym = field(51, 55);
        for r in Routine::ALL {
            if sym.trim_end() == r.symbol() && !used.contains(&r) {
                used.push(r);
            }
        }
    }
    used
}

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The host SOAP II reported errors for the library (or a program) source.
    #[error("SOAP assembly of {what} failed: {message}")]
    Assembly {
        /// Which source.
        what: String,
        /// The first diagnostics.
        message: String,
    },
    /// Loading a deck did not end with the reader empty.
    #[error("loading {what} stopped with {stop}")]
    Load {
        /// Which deck.
        what: String,
        /// The stop.
        stop: String,
    },
    /// The selected routines need more drum than the library area (1000-1999) has.
    #[error("the runtime routines {routines:?} do not fit together in the library area 1000-1999 (SOAP II: drum full); see docs/runtime.md, \"Space\"")]
    TooLarge {
        /// The routines asked for.
        routines: Vec<Routine>,
    },
    /// A value cannot be written as a 653 floating word.
    #[error("{0} cannot be written as an 8-digit 653 floating word (range 1e-51 .. 1e49)")]
    Range(f64),
}

/// The whole library source: the generated prologue and all `programs/lib/*.soap`, in order.
pub fn library_source() -> String {
    library_source_for(&Routine::ALL)
}

/// Assemble SOAP II source text into a deck of 1-word load cards.
pub fn assemble_deck(source: &str, what: &str) -> Result<Vec<Card>, Error> {
    assemble_program(source, what).map(|(deck, _)| deck)
}

/// Assemble SOAP II source text: the deck of 1-word load cards and the host assembly (its
/// listing places every card, its symbol table names the words).
pub fn assemble_program(source: &str, what: &str) -> Result<(Vec<Card>, soap::Assembly), Error> {
    let asm = soap::assemble(
        source,
        &soap::Options {
            file_name: what.to_string(),
            ..soap::Options::default()
        },
    );
    if asm.has_errors() {
        let mut message: Vec<String> = asm
            .diagnostics
            .iter()
            .filter(|d| d.severity == soap::Severity::Error)
            .take(5)
            .map(|d| d.to_string())
            .collect();
        if let Some(h) = &asm.halt {
            message.push(h.kind.message());
        }
        return Err(Error::Assembly {
            what: what.to_string(),
            message: message.join("; "),
        });
    }
    let deck = asm.deck.iter().map(|l| Card::from_text(l)).collect();
    Ok((deck, asm))
}

/// The whole library as a load deck (assembled with the host SOAP II). All routines together
/// need more than the library area (1000–1999): this fails with SOAP's drum-full halt; use
/// [`library_deck_for`] with the routines a program uses (docs/runtime.md, "Space").
pub fn library_deck() -> Result<Vec<Card>, Error> {
    library_deck_for(&Routine::ALL)
}

/// The library with only the given routines (and what they need) as a load deck: the
/// accurate routines if they fit, else with the compact ARCTAN/ATAN2 ([`Variant`]), else
/// [`Error::TooLarge`].
pub fn library_deck_for(routines: &[Routine]) -> Result<Vec<Card>, Error> {
    library_build(routines).map(|(deck, _)| deck)
}

/// [`library_deck_for`] and the variant it chose.
pub fn library_build(routines: &[Routine]) -> Result<(Vec<Card>, Variant), Error> {
    let mut variants = vec![Variant::Accurate];
    if routines.contains(&Routine::Arctan) || routines.contains(&Routine::Atan2) {
        variants.push(Variant::CompactArctan);
    }
    for v in variants {
        if let Ok(deck) = library_deck_variant(routines, v) {
            return Ok((deck, v));
        }
    }
    Err(Error::TooLarge {
        routines: routines.to_vec(),
    })
}

/// The library for a selection with a given variant, or [`Error::TooLarge`].
pub fn library_deck_variant(routines: &[Routine], variant: Variant) -> Result<Vec<Card>, Error> {
    library_assembly_variant(routines, variant).map(|(deck, _)| deck)
}

/// The library's deck and its host assembly (symbols: routine entries, exit words, the card
/// routines' pointers) for a selection with a given variant.
pub fn library_assembly_variant(
    routines: &[Routine],
    variant: Variant,
) -> Result<(Vec<Card>, soap::Assembly), Error> {
    let src = library_source_variant(routines, variant);
    let asm = soap::assemble(
        &src,
        &soap::Options {
            file_name: "programs/lib".into(),
            ..soap::Options::default()
        },
    );
    if matches!(
        asm.halt.as_ref().map(|h| &h.kind),
        Some(soap::HaltKind::DrumPacked)
    ) {
        return Err(Error::TooLarge {
            routines: routines.to_vec(),
        });
    }
    let deck = assemble_deck(&src, "programs/lib")?;
    Ok((deck, asm))
}

/// The library's deck and assembly for a selection: the variant [`library_build`] chooses.
pub fn library_assembly(routines: &[Routine]) -> Result<(Vec<Card>, soap::Assembly), Error> {
    let (_, variant) = library_build(routines)?;
    library_assembly_variant(routines, variant)
}

/// The number of drum words (inside 1000-1999, bands excluded) the library for these routines
/// loads, or the error if it does not fit.
pub fn library_words(routines: &[Routine]) -> Result<usize, Error> {
    let deck = library_deck_for(routines)?;
    Ok(deck
        .iter()
        .filter(|c| {
            let w = cards::read_card(Wiring::EightWord, c).words;
            w[0].magnitude().ok() == Some(6_919_541_953)
        })
        .count())
}

/// Limits and options of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Maximum number of instructions of the program run (after loading).
    pub instructions: u64,
    /// Drum timing on (word times as SIMH REALTIME) or off (one word time per instruction).
    pub timing: bool,
    /// Stop the run after this much wall-clock time (checked every [`PIECE`] instructions).
    pub timeout: Option<std::time::Duration>,
    /// Stop the run when the program punches a card past this many (the punched cards are
    /// kept in memory: this bounds it, about 600 bytes a card).
    pub cards: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            instructions: 200_000_000,
            timing: true,
            timeout: None,
            cards: DEFAULT_MAX_CARDS,
        }
    }
}

/// [`Limits::cards`] by default: 100 000 cards, some 60 MB (the trajectory program punches a
/// few hundred).
pub const DEFAULT_MAX_CARDS: u64 = 100_000;

/// A program runs in pieces of this many instructions (one uncut GO), between which the
/// timeout is checked.
pub const PIECE: u64 = 100_000;

/// Run `m` from its AR for up to `instructions`, in pieces ([`Machine::go_in_pieces`]); true in
/// the second place when the `timeout` ended the run.
pub fn go_with_timeout(
    m: &mut Machine,
    instructions: u64,
    timeout: Option<std::time::Duration>,
) -> (machine::RunReport, bool) {
    go_with_timeout_observed(m, instructions, timeout, &mut machine::NoObserver)
}

/// [`go_with_timeout`] with an observer told of every instruction.
pub fn go_with_timeout_observed<O: machine::Observer>(
    m: &mut Machine,
    instructions: u64,
    timeout: Option<std::time::Duration>,
    observer: &mut O,
) -> (machine::RunReport, bool) {
    let deadline = timeout.map(|t| std::time::Instant::now() + t);
    m.go_in_pieces_observed(instructions, PIECE, observer, |_| match deadline {
        Some(d) if std::time::Instant::now() >= d => std::ops::ControlFlow::Break(()),
        _ => std::ops::ControlFlow::Continue(()),
    })
}

/// What a program run produced.
#[derive(Clone, Debug)]
pub struct RunOutput {
    /// The punched cards (8WORD punch).
    pub punched: Vec<Card>,
    /// The punched cards decoded as 8 floating words each. PRINT cards keep their integer tag
    /// word decoded as a float too (it is an unnormalised word); use [`RunOutput::punched`] for
    /// exact words.
    pub values: Vec<Vec<f64>>,
    /// Per punched card, how many words its PUNCH/PRINT statement filled.
    pub words: Vec<PunchedWords>,
    /// Why the machine stopped.
    pub stop: Stop,
    /// For a library domain error: the address of the program instruction that called the
    /// routine (the last one that entered the library area 1000-1999).
    pub called_from: Option<u16>,
    /// Instructions executed by the program (loading excluded).
    pub instructions: u64,
    /// Word times of the program run (loading excluded).
    pub word_times: u64,
    /// The run was ended by [`Limits::timeout`] (the stop is then a `limit` stop).
    pub timed_out: bool,
    /// The run was ended by [`Limits::cards`]: the program punched one card more (not kept).
    pub card_limit: bool,
    /// The machine's overflow indicator at the end of the run. Compiled MAC code never tests
    /// it (nor does the library), so it is on when any result overflowed: a floating
    /// characteristic beyond 99 (the 653 wraps it and goes on, MACHINE.md §2.8), a fixed-point
    /// sum beyond ten digits. Values computed from such a result are wrong.
    pub overflow: bool,
}

impl RunOutput {
    /// True if the program ended with its own STOP (programmed stop with D = 0000).
    pub fn stopped_normally(&self) -> bool {
        self.stop.kind == StopKind::Programmed && self.stop.ar == mac::runtime::STOP_CODE
    }

    /// The library domain-error routine, if the run ended with one of its stops.
    pub fn domain_error(&self) -> Option<mac::runtime::Routine> {
        if self.stop.kind != StopKind::Programmed {
            return None;
        }
        mac::runtime::Routine::ALL
            .into_iter()
            .find(|r| r.error_stop() == Some(self.stop.ar))
    }
}

/// A fresh 2K machine with the 653 (floating point, index registers).
pub fn new_machine(timing: bool) -> Machine {
    Machine::new(Config {
        drum: DrumSize::K2,
        storage_unit: true,
        table_lookup_equal: false,
        timing,
        ..Config::default()
    })
}

/// Load a deck of 1-word load cards with the console `RD 1951 9999`, as the kit scripts do;
/// the load must end with the hopper empty.
pub fn load_deck(m: &mut Machine, deck: &[Card], what: &str) -> Result<(), Error> {
    m.load_reader(deck.to_vec(), Wiring::EightWord);
    m.console.storage_entry = biquinary::Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
    let r = m.go(u64::MAX / 4);
    if r.stop.kind != StopKind::HopperEmpty {
        return Err(Error::Load {
            what: what.to_string(),
            stop: r.stop.to_string(),
        });
    }
    Ok(())
}

/// What one PUNCH or PRINT card held: how many of its 8 words the statement filled, and
/// whether it is a PRINT card (word 1 = the statement's card number).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PunchedWords {
    /// Words 1..=count were filled (the rest are +0 padding).
    pub count: usize,
    /// A PRINT card (its word 1 is the integer tag).
    pub print: bool,
}

/// A program loaded and ready to run: the machine (library and program loaded, data cards in
/// the reader, the punch attached, AR at the entry) and the library's symbols.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The machine.
    pub machine: Machine,
    /// The library's host assembly (its symbol table locates the routines).
    pub library: soap::Assembly,
}

/// Load the library and a compiled program (a load deck) into a fresh machine, attach the
/// data cards (8WORD) and the punch (8WORD) and set AR to [`mac::runtime::PROGRAM_ENTRY`].
pub fn prepare_program(
    program: &[Card],
    data: &[Card],
    limits: &Limits,
) -> Result<Prepared, Error> {
    let (lib, library) = library_assembly(&routines_used(program))?;
    let mut m = new_machine(limits.timing);
    load_deck(&mut m, &lib, "the library deck")?;
    load_deck(&mut m, program, "the program deck")?;
    m.load_reader(data.to_vec(), Wiring::EightWord);
    m.set_punch(Wiring::EightWord);
    m.set_ar(mac::runtime::PROGRAM_ENTRY);
    Ok(Prepared {
        machine: m,
        library,
    })
}

/// Watches a program run: at every WR1 the library's punch pointer `pcp` says how many words
/// of the card the PUNCH/PRINT statement filled, `pbase` whether it prints; and the last
/// program instruction that entered the library area is the call of the routine running.
struct PunchCounter<'a, O> {
    pcp: Option<u16>,
    pbase: Option<u16>,
    /// The counts of the cards punched and not yet given to the sink (shared with the run's
    /// between-pieces step, which takes them with the cards).
    counts: &'a std::cell::RefCell<std::collections::VecDeque<PunchedWords>>,
    last_call: Option<u16>,
    inner: O,
}

impl<O: machine::Observer> machine::Observer for PunchCounter<'_, O> {
    fn before_fetch(&mut self, m: &Machine) -> std::ops::ControlFlow<()> {
        self.inner.before_fetch(m)
    }
    fn executed(&mut self, m: &Machine, e: &machine::Executed) -> std::ops::ControlFlow<()> {
        let lib = mac::runtime::LIB_FIRST..=mac::runtime::LIB_LAST;
        if !lib.contains(&e.ic) && lib.contains(&m.ar()) {
            self.last_call = Some(e.ic);
        }
        if e.info.code == 71 && e.stop.is_none() {
            let int = |a: Option<u16>| {
                a.and_then(|a| m.read(a))
                    .and_then(|w| w.magnitude().ok())
                    .unwrap_or(8)
            };
            let count = int(self.pcp).clamp(0, 8) as usize;
            self.counts.borrow_mut().push_back(PunchedWords {
                count: if count == 0 { 8 } else { count },
                print: self.pbase.is_some() && int(self.pbase) == 1,
            });
        }
        self.inner.executed(m, e)
    }
}

impl Prepared {
    /// The address of a library symbol (`pcp`, `xsqrt`, …).
    pub fn library_symbol(&self, name: &str) -> Option<u16> {
        self.library
            .symbols
            .iter()
            .find(|s| s.name.trim().eq_ignore_ascii_case(name))
            .and_then(|s| u16::try_from(s.value).ok())
    }

    /// Run to the stop, every instruction shown to `observer` (a trace, breakpoints); the
    /// punched cards are kept in [`RunOutput::punched`] (with their values and word counts).
    pub fn run<O: machine::Observer>(self, limits: &Limits, observer: O) -> RunOutput {
        let (mut punched, mut values, mut words) = (Vec::new(), Vec::new(), Vec::new());
        let mut out = self.run_streamed(limits, observer, |card, count| {
            punched.push(*card);
            values.push(decode_card(card));
            words.push(count);
            std::ops::ControlFlow::Continue(())
        });
        // a card punched without a word count (none is: each WR1 that punches is counted)
        // would end the counts here, as before
        let counted = words.iter().take_while(|w| w.is_some()).count();
        out.words = words.into_iter().take(counted).flatten().collect();
        out.punched = punched;
        out.values = values;
        out
    }

    /// [`Prepared::run`], with each punched card given to `sink` as the machine punches it
    /// (between pieces of [`PIECE`] instructions), with the word count of its PUNCH or PRINT
    /// statement: nothing is kept, so memory is bounded by the machine whatever the program
    /// punches. At most [`Limits::cards`] cards are given (the one after them ends the run
    /// with [`RunOutput::card_limit`]); `sink` returning `Break` ends the run there (after the
    /// piece in which that card was punched). The [`RunOutput`]'s `punched`, `values` and
    /// `words` are empty.
    pub fn run_streamed<O: machine::Observer>(
        self,
        limits: &Limits,
        observer: O,
        mut sink: impl FnMut(&Card, Option<PunchedWords>) -> std::ops::ControlFlow<()>,
    ) -> RunOutput {
        let counts = std::cell::RefCell::new(std::collections::VecDeque::new());
        let mut counter = PunchCounter {
            pcp: self.library_symbol("pcp"),
            pbase: self.library_symbol("pbase"),
            counts: &counts,
            last_call: None,
            inner: observer,
        };
        let mut m = self.machine;
        // nobody takes the 407's print lines of a program run: none are built (they would
        // pile up, some 120 bytes a card)
        m.set_print_lines(false);
        let deadline = limits.timeout.map(|t| std::time::Instant::now() + t);
        let (given, sink_ended) = (std::cell::Cell::new(0u64), std::cell::Cell::new(false));
        let (mut timed_out, mut card_limit) = (false, false);
        // give the cards punched so far (at most `limits.cards` in all); true when the run
        // must end (one card too many, or the sink said so)
        let mut give = |m: &mut Machine, card_limit: &mut bool| {
            let mut counts = counts.borrow_mut();
            for card in m.take_punched() {
                let count = counts.pop_front();
                if given.get() == limits.cards {
                    *card_limit = true;
                    return true;
                }
                given.set(given.get() + 1);
                if sink(&card, count).is_break() {
                    sink_ended.set(true);
                    return true;
                }
            }
            false
        };
        // at most one card per instruction: pieces no longer than the cards still allowed plus
        // one end the run at the very card that passes the limit
        let room = |_: &Machine| PIECE.min(limits.cards.saturating_add(1) - given.get());
        let (r, _) = m.go_in_sized_pieces(limits.instructions, room, &mut counter, |m| {
            if give(m, &mut card_limit) {
                return std::ops::ControlFlow::Break(());
            }
            if deadline.is_some_and(|d| std::time::Instant::now() >= d) {
                timed_out = true;
                return std::ops::ControlFlow::Break(());
            }
            std::ops::ControlFlow::Continue(())
        });
        if !card_limit && !sink_ended.get() {
            give(&mut m, &mut card_limit);
        }
        if card_limit {
            timed_out = false;
        }
        let mut out = RunOutput {
            punched: Vec::new(),
            values: Vec::new(),
            words: Vec::new(),
            stop: r.stop,
            instructions: r.instructions,
            word_times: r.word_times,
            called_from: None,
            timed_out,
            card_limit,
            overflow: m.overflow(),
        };
        if out.domain_error().is_some() {
            out.called_from = counter.last_call;
        }
        out
    }
}

/// Load the library and a compiled program (a load deck) into a fresh machine, attach the
/// data cards (8WORD) and the punch (8WORD), start at [`mac::runtime::PROGRAM_ENTRY`] and run
/// to the stop.
pub fn run_program(program: &[Card], data: &[Card], limits: &Limits) -> Result<RunOutput, Error> {
    Ok(prepare_program(program, data, limits)?.run(limits, machine::NoObserver))
}
