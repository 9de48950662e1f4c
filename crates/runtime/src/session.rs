//! A machine with the library loaded, for calling one routine at a time: a two-word driver at
//! 0000 (`LDD 0001 entry`, then `HLT 0000 0001`) makes the call exactly as compiled code does,
//! so a return shows up as a programmed stop with AR = 0000 and a domain error as a programmed
//! stop with AR = the routine's error code.

use biquinary::Word;
use mac::runtime::{Routine, ARG2};
use machine::{Machine, Stop, StopKind};

use crate::{library_deck_for, library_deck_variant, load_deck, new_machine, Error, Variant};

/// What one call did.
#[derive(Clone, Copy, Debug)]
pub struct CallResult {
    /// Upper accumulator after the return.
    pub upper: Word,
    /// Lower accumulator after the return.
    pub lower: Word,
    /// The stop (programmed stop at AR 0000 = a normal return).
    pub stop: Stop,
    /// Index register C after the call (the session sets it to 1234 before).
    pub index_c: i16,
    /// Instructions executed (the two driver instructions included).
    pub instructions: u64,
    /// Word times (the driver and drum latency to reach it included).
    pub word_times: u64,
}

impl CallResult {
    /// True if the routine returned (rather than stopping with an error or a fault).
    pub fn returned(&self) -> bool {
        self.stop.kind == StopKind::Programmed && self.stop.ar == 0
    }

    /// The error code of a domain-error stop.
    pub fn error_code(&self) -> Option<u16> {
        (self.stop.kind == StopKind::Programmed && self.stop.ar != 0).then_some(self.stop.ar)
    }
}

/// A 2K machine with the 653 and the library loaded.
#[derive(Clone, Debug)]
pub struct Session {
    /// The machine (public so tests can inspect it).
    pub machine: Machine,
}

/// Index register C's value before each call.
pub const C_SENTINEL: i32 = 1234;

impl Session {
    /// Assemble the library with the given routines and load it into a fresh machine.
    pub fn new(timing: bool, routines: &[Routine]) -> Result<Session, Error> {
        let mut machine = new_machine(timing);
        load_deck(
            &mut machine,
            &library_deck_for(routines)?,
            "the library deck",
        )?;
        Ok(Session { machine })
    }

    /// A session with a given implementation variant (for testing the compact routines).
    pub fn with_variant(
        timing: bool,
        routines: &[Routine],
        variant: Variant,
    ) -> Result<Session, Error> {
        let mut machine = new_machine(timing);
        let deck = library_deck_variant(routines, variant)?;
        load_deck(&mut machine, &deck, "the library deck")?;
        Ok(Session { machine })
    }

    /// Call `routine` with the given accumulator halves (and ARG2), as compiled code does.
    pub fn call(
        &mut self,
        routine: Routine,
        upper: Word,
        lower: Word,
        arg2: Option<Word>,
    ) -> CallResult {
        let m = &mut self.machine;
        m.write(0, Word::instruction(69, 1, routine.entry()));
        m.write(1, Word::instruction(1, 0, 1));
        if let Some(a) = arg2 {
            m.write(ARG2, a);
        }
        m.set_upper(upper);
        m.set_lower(lower);
        m.set_index_register(machine::IndexReg::C, C_SENTINEL);
        m.set_ar(0);
        let r = m.go(1_000_000);
        CallResult {
            upper: m.upper(),
            lower: m.lower(),
            stop: r.stop,
            index_c: m.index_register(machine::IndexReg::C),
            instructions: r.instructions,
            word_times: r.word_times,
        }
    }

    /// Call a one-argument floating function: x in the upper accumulator, lower zero.
    pub fn call_float(&mut self, routine: Routine, x: Word) -> CallResult {
        self.call(routine, x, Word::ZERO, None)
    }

    /// The machine, mutably (to attach cards, read words).
    pub fn machine_mut(&mut self) -> &mut Machine {
        &mut self.machine
    }
}
