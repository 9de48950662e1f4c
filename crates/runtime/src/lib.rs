//! # runtime — the MAC runtime library and the harness that runs compiled MAC programs
//!
//! The library itself is SOAP II symbolic code in `programs/lib/*.soap` (one file per group
//! of routines; `programs/lib/src/*.s` is the compact source they are generated from). It
//! implements the interface fixed by the compiler in [`mac::runtime`]: the transfer vector at
//! 1400 + k in [`mac::runtime::Routine::ALL`] order, the `LDD ret / entry` linkage, floating
//! results in the upper accumulator with the lower accumulator zero, domain errors as
//! programmed stops with the routine's error code, and the READ/PUNCH/PRINT card formats.
//! `docs/runtime.md` describes every routine's algorithm, constants and measured accuracy.
//!
//! This crate assembles the library with the host SOAP II ([`library_deck`]), loads it and a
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
use machine::{Config, DrumSize, Machine, Stop, StopKind};

/// The library source files, in assembly order.
pub const LIBRARY_FILES: [(&str, &str); 2] = [
    (
        "00_core.soap",
        include_str!("../../../programs/lib/00_core.soap"),
    ),
    (
        "01_explog.soap",
        include_str!("../../../programs/lib/01_explog.soap"),
    ),
];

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
    /// A value cannot be written as a 653 floating word.
    #[error("{0} cannot be written as an 8-digit 653 floating word (range 1e-51 .. 1e49)")]
    Range(f64),
}

/// The concatenated library source (all `programs/lib/*.soap`, in order).
pub fn library_source() -> String {
    LIBRARY_FILES.iter().map(|(_, s)| *s).collect()
}

/// Assemble SOAP II source text into a deck of 1-word load cards.
pub fn assemble_deck(source: &str, what: &str) -> Result<Vec<Card>, Error> {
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
    Ok(asm.deck.iter().map(|l| Card::from_text(l)).collect())
}

/// The library as a load deck (assembled with the host SOAP II).
pub fn library_deck() -> Result<Vec<Card>, Error> {
    assemble_deck(&library_source(), "programs/lib")
}

/// Limits and options of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Maximum number of instructions of the program run (after loading).
    pub instructions: u64,
    /// Drum timing on (word times as SIMH REALTIME) or off (one word time per instruction).
    pub timing: bool,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            instructions: 200_000_000,
            timing: true,
        }
    }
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
    /// Why the machine stopped.
    pub stop: Stop,
    /// Instructions executed by the program (loading excluded).
    pub instructions: u64,
    /// Word times of the program run (loading excluded).
    pub word_times: u64,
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

/// Load the library and a compiled program (a load deck) into a fresh machine, attach the
/// data cards (8WORD) and the punch (8WORD), start at [`mac::runtime::PROGRAM_ENTRY`] and run
/// to the stop.
pub fn run_program(program: &[Card], data: &[Card], limits: &Limits) -> Result<RunOutput, Error> {
    let lib = library_deck()?;
    let mut m = new_machine(limits.timing);
    load_deck(&mut m, &lib, "the library deck")?;
    load_deck(&mut m, program, "the program deck")?;
    m.load_reader(data.to_vec(), Wiring::EightWord);
    m.set_punch(Wiring::EightWord);
    m.set_ar(mac::runtime::PROGRAM_ENTRY);
    let r = m.go(limits.instructions);
    let punched = m.take_punched();
    let values = punched.iter().map(decode_card).collect();
    Ok(RunOutput {
        punched,
        values,
        stop: r.stop,
        instructions: r.instructions,
        word_times: r.word_times,
    })
}
