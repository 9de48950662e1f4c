//! # machine — the IBM 650 with the 653 storage unit and the 533 read-punch
//!
//! A plain value ([`Machine`], `Clone + PartialEq + Debug`) holding the drum, the distributor, the
//! 20-digit accumulator with its single sign, the program and address registers, the overflow
//! indicator, the console, the 653 units (index registers A/B/C at 8005–8007, immediate-access
//! storage 9000–9059 with its timing ring, floating point) and the 533's hopper and stacker.
//! It does no file I/O: it is given cards and yields punched cards and print lines.
//!
//! Execution follows the Open SIMH `I650` model (MACHINE.md §1–§4) except for the documented
//! deviations (docs/machine.md): the 653's correct FSB/FAM/FSM, and bi-quinary validity checking
//! of every word read from storage. Timing is SIMH's model of one loop iteration per word time,
//! computed arithmetically ([`timing`]).
//!
//! Representation: every storage word and register (drum, IAS, distributor, program register,
//! card buffers) is a [`biquinary::Word`] of ten bi-quinary digits and a sign, and the
//! accumulator is the arithmetic core's [`biquinary::Accumulator`]; all arithmetic (add and
//! subtract, multiply, divide, shifts, SCT, TLU's address insertion, floating point) is done by
//! the `biquinary` crate's digit-serial routines. An invalid code stops the machine with a
//! validity check naming the address (or register) and digit position. Instruction fields are
//! decoded to numbers (as the hardware decodes addresses), once per stored word: the drum and IAS
//! keep a decode cache that every write clears (the drum's also holds each word's route through
//! the cycle, cleared by a write and by a change of configuration; see `cycle`). The index registers are held as signed binary
//! numbers (four digits and a sign; see `index`).
//!
//! Running: [`Machine::go`] is SIMH's GO; [`Machine::resume`] continues without GO's drum reset
//! (exact single-stepping); the `_observed` forms take an [`Observer`] told of every instruction
//! ([`observer`]: traces, breakpoints, watchpoints), at no cost to the unobserved loop.
//!
//! Layout: one module per hardware unit (`drum`, `accumulator`, `console`, `ias`, `index`,
//! `timing`, `control` — the program/address registers and the instruction cycle; `cycle`, its
//! fast path for the common unobserved instruction — and `stop`),
//! one module per op-code family under `ops`, and the peripheral devices behind one seam under
//! `devices` (the 533 read-punch, the 407's print lines; how to add a device is documented
//! there).

mod accumulator;
mod console;
mod control;
mod cycle;
mod devices;
mod drum;
mod ias;
mod index;
pub mod media;
pub mod observer;
mod ops;
mod stop;
pub mod timing;

pub use cards::{Card, Wiring};
pub use console::Console;
pub use devices::tape::TapeIndicator;
pub use devices::Unit;
pub use isa::IndexReg;
pub use media::{DiskImage, MediaError, TapeImage};
pub use observer::{Executed, NoObserver, Observer};
pub use stop::{Mnemonics, Stop, StopKind};

use accumulator::Accumulator;
use biquinary::{Digit, Word};
use control::Start;
use devices::Io;
use drum::Drum;
use ias::Ias;
use index::IndexRegisters;
use timing::Timing;

/// Drum size (`SET CPU 1K|2K|4K`).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum DrumSize {
    /// 1000 words.
    K1,
    /// 2000 words.
    K2,
    /// 4000 words ("Model 4"; index tags encoded differently, MACHINE.md §1.4).
    K4,
}

impl DrumSize {
    /// Number of words.
    pub const fn words(self) -> u16 {
        match self {
            DrumSize::K1 => 1000,
            DrumSize::K2 => 2000,
            DrumSize::K4 => 4000,
        }
    }
}

/// Machine configuration (SIMH's `SET CPU` options that this emulator models).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Config {
    /// Drum size.
    pub drum: DrumSize,
    /// The 653 storage unit (IAS, index registers, floating point, synchronizers 2/3).
    pub storage_unit: bool,
    /// Table lookup on equal (op 63).
    pub table_lookup_equal: bool,
    /// Drum timing on (SIMH REALTIME). Off = SIMH FAST: every instruction costs one word time.
    pub timing: bool,
    /// The 652 control unit (`SET CPU CNTRLUNIT`): tape units MT0–MT5, and with the 653 the 355
    /// RAMAC units DSK0–DSK3.
    pub control_unit: bool,
    /// `SET CPU 1DSKARM`: every RAMAC op uses arm 0 of its unit.
    pub one_disk_arm: bool,
}

impl Default for Config {
    /// 2K drum, no options, timing on.
    fn default() -> Self {
        Config {
            drum: DrumSize::K2,
            storage_unit: false,
            table_lookup_equal: false,
            timing: true,
            control_unit: false,
            one_disk_arm: false,
        }
    }
}

/// What one `go` did.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct RunReport {
    /// Why the machine stopped.
    pub stop: Stop,
    /// Instructions executed in this GO (a fetch that failed is not an instruction).
    pub instructions: u64,
    /// Instruction fetches that failed with an address error in this GO.
    pub failed_fetches: u64,
    /// Word times that passed in this GO.
    pub word_times: u64,
}

impl RunReport {
    /// Simulated 650 time of this GO in milliseconds (one word time = 0.096 ms).
    pub fn simulated_ms(&self) -> f64 {
        timing::word_times_to_ms(self.word_times)
    }
}

/// Cumulative counters since the machine was made.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct Counters {
    /// Instructions executed.
    pub instructions: u64,
    /// Failed instruction fetches.
    pub failed_fetches: u64,
    /// Word times.
    pub word_times: u64,
}

/// Why a fault could not be injected.
#[derive(Clone, Copy, PartialEq, Eq, Debug, thiserror::Error)]
pub enum FaultError {
    /// Not a drum or IAS address of this machine.
    #[error("address {0:04} is not a drum or IAS address of this machine")]
    NotStorage(u16),
    /// Position outside 0..=10 (0 is the sign).
    #[error("digit position {0} is not 1..=10 (or 0, the sign)")]
    Position(u8),
}

/// The IBM 650.
#[derive(Clone, PartialEq, Debug)]
pub struct Machine {
    config: Config,
    ops: control::OpTable,
    /// The console: storage-entry switches (8000), programmed-stop and overflow-stop switches.
    pub console: Console,
    drum: Drum,
    ias: Ias,
    dist: Word,
    acc: Accumulator,
    /// Program register: the instruction being executed (with developed addresses), held as its
    /// checked fields.
    pr: drum::Decoded,
    /// Address register.
    ar: u16,
    /// Address the current instruction was fetched from (SIMH's IC).
    ic: u16,
    /// Op code of the last instruction fetched (SIMH's PROP).
    prop: u8,
    overflow: bool,
    index: IndexRegisters,
    /// The I/O side: the devices, their interlocks and pending work (`devices`).
    io: Io,
    timing: Timing,
    /// Set by a programmed stop: (AR at the stop, the STOP's IA) so GO resumes at the IA.
    resume: Option<(u16, u16)>,
    counters: Counters,
}

impl Machine {
    /// A machine with cleared storage and registers.
    pub fn new(config: Config) -> Machine {
        Machine {
            config,
            ops: control::OpTable::new(&config),
            console: Console::default(),
            drum: Drum::new(config.drum),
            ias: Ias::default(),
            dist: Word::ZERO,
            acc: Accumulator::default(),
            pr: drum::Decoded::NONE,
            ar: 0,
            ic: 0,
            prop: 0,
            overflow: false,
            index: IndexRegisters::default(),
            io: Io::default(),
            timing: Timing::default(),
            resume: None,
            counters: Counters::default(),
        }
    }

    /// The configuration.
    pub fn config(&self) -> Config {
        self.config
    }

    /// Change the configuration. A different drum size clears the drum words above the new size
    /// and the IAS, as SIMH's `SET CPU nK` does; the other options just switch.
    pub fn set_config(&mut self, config: Config) {
        if config.drum != self.config.drum {
            self.drum.resize(config.drum);
            self.ias = Ias::default();
        }
        self.config = config;
        self.ops = control::OpTable::new(&config);
        self.drum.forget_routes();
    }

    /// SIMH `RESET`: clears the distributor, accumulator, program and address registers,
    /// overflow, IC, the IAS timing ring and the index registers. Storage is kept.
    pub fn reset(&mut self) {
        self.dist = Word::ZERO;
        self.acc = Accumulator::default();
        self.pr = drum::Decoded::NONE;
        self.ar = 0;
        self.ic = 0;
        self.overflow = false;
        self.ias.ring = 0;
        self.index = IndexRegisters::default();
        self.resume = None;
    }

    // ---- registers (SIMH `ex` / `d`) ----

    /// Address register.
    pub fn ar(&self) -> u16 {
        self.ar
    }
    /// Set the address register (`d ar`); the next GO starts there.
    pub fn set_ar(&mut self, ar: u16) {
        self.ar = ar % 10_000;
        self.resume = None;
    }
    /// Distributor (8001).
    pub fn distributor(&self) -> Word {
        self.dist
    }
    /// Set the distributor (`d dist`). Returns false (and changes nothing) for a word with an
    /// invalid digit.
    pub fn set_distributor(&mut self, w: Word) -> bool {
        if w.is_valid() {
            self.dist = w;
        }
        w.is_valid()
    }
    /// Upper accumulator (8003), as SIMH shows it (the common sign; −0 only if the whole
    /// accumulator is −0).
    pub fn upper(&self) -> Word {
        self.acc.upper()
    }
    /// Lower accumulator (8002).
    pub fn lower(&self) -> Word {
        self.acc.lower()
    }
    /// Set the upper half (`d accup`); its sign is kept as given, as in SIMH.
    /// Returns false (and changes nothing) for a word with an invalid digit.
    pub fn set_upper(&mut self, w: Word) -> bool {
        if w.is_valid() {
            self.acc.deposit(w, true);
        }
        w.is_valid()
    }
    /// Set the lower half (`d acclo`); returns false for a word with an invalid digit.
    pub fn set_lower(&mut self, w: Word) -> bool {
        if w.is_valid() {
            self.acc.deposit(w, false);
        }
        w.is_valid()
    }
    /// Program register (the last instruction, with developed addresses).
    pub fn program_register(&self) -> Word {
        self.pr.word()
    }
    /// SIMH's IC: the address the last instruction was fetched from.
    pub fn ic(&self) -> u16 {
        self.ic
    }
    /// SIMH's PROP: the op code of the last instruction fetched.
    pub fn prop(&self) -> u8 {
        self.prop
    }
    /// Overflow indicator.
    pub fn overflow(&self) -> bool {
        self.overflow
    }
    /// Set the overflow indicator (`d ov`).
    pub fn set_overflow(&mut self, ov: bool) {
        self.overflow = ov;
    }
    /// Index register A, B or C as a signed value −9999…+9999.
    pub fn index_register(&self, reg: IndexReg) -> i16 {
        self.index.get(reg.index())
    }
    /// Set an index register (the value is reduced into −9999…+9999).
    pub fn set_index_register(&mut self, reg: IndexReg, v: i32) {
        self.index.set(reg.index(), v);
    }
    /// IAS timing ring (0–59).
    pub fn ias_ring(&self) -> u8 {
        self.ias.ring
    }

    // ---- storage ----

    /// Read any readable address as SIMH's `ex` does (drum, 8000–8003, 8005–8007 with the 653,
    /// IAS with the 653). `None` for an address that does not exist on this machine.
    pub fn read(&self, addr: u16) -> Option<Word> {
        match addr {
            8000 => Some(self.console.storage_entry),
            _ if self.drum_or_ias(addr) => Some(self.storage_word(addr)),
            _ => self.peek_register(addr),
        }
    }

    /// Write a drum or IAS word (SIMH `d`). Returns false for any other address. A word with an
    /// invalid digit is stored as it is and stops the machine with a validity check when read.
    pub fn write(&mut self, addr: u16, w: Word) -> bool {
        if !self.drum_or_ias(addr) {
            return false;
        }
        self.store_word(addr, w);
        true
    }

    /// Replace digit `position` (1..=10) of the drum or IAS word at `addr` by the raw bi-quinary
    /// `code`, or with `position` 0 its sign by the raw 2-bit sign code (a test hook for the
    /// validity check; [`biquinary::word::SIGN_PLUS`] and `SIGN_MINUS` are the valid ones).
    pub fn inject_fault(&mut self, addr: u16, position: u8, code: u8) -> Result<(), FaultError> {
        if position > 10 {
            return Err(FaultError::Position(position));
        }
        let w = self
            .read(addr)
            .filter(|_| self.drum_or_ias(addr))
            .ok_or(FaultError::NotStorage(addr))?;
        let faulty = if position == 0 {
            w.with_sign_code(code)
        } else {
            w.with_digit(position, Digit::from_code(code))
        };
        self.write(addr, faulty);
        Ok(())
    }

    // ---- the 533 read-punch ----

    /// Put cards in the hopper of reader 1, replacing what is there, with a wiring.
    pub fn load_reader(&mut self, cards: Vec<Card>, wiring: Wiring) {
        self.io.read_punch.load(1, cards, wiring);
    }
    /// Add cards to the end of reader 1's hopper.
    pub fn append_reader(&mut self, cards: Vec<Card>) {
        self.io.read_punch.append(1, cards);
    }
    /// Change reader 1's wiring (`set cdr1 wiring=`).
    pub fn set_reader_wiring(&mut self, wiring: Wiring) {
        self.io.read_punch.set_read_wiring(1, wiring);
    }
    /// Load the hopper of synchronizer `unit` (1, 2 or 3; 2 and 3 need the 653).
    pub fn load_reader_unit(&mut self, unit: u8, cards: Vec<Card>, wiring: Wiring) {
        self.io.read_punch.load(unit, cards, wiring);
    }
    /// Cards still in reader 1's hopper.
    pub fn cards_in_hopper(&self) -> usize {
        self.io.read_punch.hopper_len(1)
    }
    /// The last cards read by reader 1, oldest first (at most 10; SIMH `carddeck echolast`).
    pub fn last_cards_read(&self) -> Vec<Card> {
        self.io.read_punch.last_read(1)
    }
    /// Attach punch 1 with a wiring (a punch with nothing attached stops with I/O error).
    pub fn set_punch(&mut self, wiring: Wiring) {
        self.io.read_punch.attach_punch(1, wiring);
    }
    /// Attach the punch of synchronizer `unit` (1, 2 or 3).
    pub fn set_punch_unit(&mut self, unit: u8, wiring: Wiring) {
        self.io.read_punch.attach_punch(unit, wiring);
    }
    /// Detach punch 1 (`det cdp1`); punched cards stay until taken.
    pub fn detach_punch(&mut self) {
        self.io.read_punch.detach_punch(1);
    }
    /// Take the cards punched by punch 1 since the last call.
    pub fn take_punched(&mut self) -> Vec<Card> {
        self.io.read_punch.take_punched(1)
    }
    /// Take the cards punched by punch `unit`.
    pub fn take_punched_unit(&mut self, unit: u8) -> Vec<Card> {
        self.io.read_punch.take_punched(unit)
    }
    /// Take the 407 print lines (all punches, in punching order; no line terminators).
    pub fn take_print_lines(&mut self) -> Vec<String> {
        self.io.printer.take()
    }
    /// Whether punching builds the 407 print lines (on when made). Off, for a caller whose
    /// lines would go nowhere: no lines are built or queued; the cards punched are the same.
    pub fn set_print_lines(&mut self, on: bool) {
        self.io.printer.off = !on;
    }

    // ---- the 652: 727 tapes and 355 RAMAC disks ----

    /// Mount a reel on tape unit `unit` (0–5; `MT0`–`MT5`), rewound, with or without its write
    /// ring (`protect`: writes set the write-protect indicator and write nothing). Returns the
    /// reel that was there (a command it was executing is dropped, as SIMH's re-attach does).
    pub fn attach_tape(&mut self, unit: u8, reel: TapeImage, protect: bool) -> Option<TapeImage> {
        let u = unit.min(5);
        self.io.events.cancel(devices::DeviceId::Tape, u);
        self.io.tapes.mount(u as usize, reel, protect)
    }
    /// Unload tape unit `unit` (`det mtN`); the reel as it is now.
    pub fn detach_tape(&mut self, unit: u8) -> Option<TapeImage> {
        let u = unit.min(5);
        self.io.events.cancel(devices::DeviceId::Tape, u);
        self.io.tapes.unmount(u as usize)
    }
    /// The reel on tape unit `unit`, if any.
    pub fn tape(&self, unit: u8) -> Option<&TapeImage> {
        self.io.tapes.units.get(unit as usize)?.reel.as_ref()
    }
    /// The tape indicator (what the last tape operation met; NTS branches when it is off).
    pub fn tape_indicator(&self) -> TapeIndicator {
        self.io.tapes.indicator
    }
    /// Attach a disk file to RAMAC unit `unit` (0–3; `DSK0`–`DSK3`); its arms start at disk 0,
    /// track 0. Returns the file that was there (commands in progress on it are dropped).
    pub fn attach_disk(&mut self, unit: u8, pack: DiskImage) -> Option<DiskImage> {
        let u = unit.min(3);
        self.io.events.cancel(devices::DeviceId::Ramac, u);
        self.io.ramac.attach(u as usize, pack)
    }
    /// Detach RAMAC unit `unit` (`det dskN`); the file as it is now.
    pub fn detach_disk(&mut self, unit: u8) -> Option<DiskImage> {
        let u = unit.min(3);
        self.io.events.cancel(devices::DeviceId::Ramac, u);
        self.io.ramac.detach(u as usize)
    }
    /// The disk file attached to RAMAC unit `unit`, if any.
    pub fn disk(&self, unit: u8) -> Option<&DiskImage> {
        self.io.ramac.units.get(unit as usize)?.pack.as_ref()
    }

    // ---- running ----

    /// SIMH `GO`: drum position reset to 0, interlocks cleared, then run from AR (or from the IA
    /// of a programmed stop if AR was not changed) until a stop or until `limit` instructions
    /// have been executed in this GO.
    pub fn go(&mut self, limit: u64) -> RunReport {
        self.run(limit, u64::MAX, Start::Go, &mut NoObserver)
    }

    /// GO with a limit on instructions and one on word times (SIMH's `RUNLIMIT`, which counts
    /// word times in its REALTIME mode). Checked between instructions: the machine stops with
    /// [`StopKind::Limit`] before the next fetch once either is reached (the instruction that
    /// crosses the word-time limit completes).
    pub fn go_limited(&mut self, instructions: u64, word_times: u64) -> RunReport {
        self.run(instructions, word_times, Start::Go, &mut NoObserver)
    }

    /// Continue where the last run stopped, WITHOUT GO's reset: the clock, the drum phase and
    /// the interlocks carry on (from AR, or from the IA of a programmed stop if AR was not
    /// changed). Running `resume(1)` N times gives exactly the stops, word times and cards of
    /// one run of N instructions: this is single-stepping. On a machine that has never run it
    /// is the same as a GO.
    pub fn resume(&mut self, limit: u64) -> RunReport {
        self.run(limit, u64::MAX, Start::Continue, &mut NoObserver)
    }

    /// [`Machine::go_limited`] with an [`Observer`] told of every instruction (see
    /// [`observer`]); it can stop the run with [`StopKind::Break`].
    pub fn go_observed<O: Observer>(
        &mut self,
        instructions: u64,
        word_times: u64,
        observer: &mut O,
    ) -> RunReport {
        self.run(instructions, word_times, Start::Go, observer)
    }

    /// [`Machine::resume`] with limits and an [`Observer`].
    pub fn resume_observed<O: Observer>(
        &mut self,
        instructions: u64,
        word_times: u64,
        observer: &mut O,
    ) -> RunReport {
        self.run(instructions, word_times, Start::Continue, observer)
    }

    /// [`Machine::go`] with `limit` instructions, run as pieces of at most `piece` instructions
    /// (each after the first a [`Machine::resume`]: the same run as uncut). After every piece
    /// that ended at its limit, `between` is called with the machine (to take the punched cards
    /// and print lines, to check a wall-clock deadline); when it returns `Break`, the run ends
    /// there. Returns the report summed over the pieces (its stop is the last piece's) and
    /// whether `between` ended the run.
    pub fn go_in_pieces(
        &mut self,
        limit: u64,
        piece: u64,
        between: impl FnMut(&mut Machine) -> std::ops::ControlFlow<()>,
    ) -> (RunReport, bool) {
        self.go_in_pieces_observed(limit, piece, &mut NoObserver, between)
    }

    /// [`Machine::go_in_pieces`] with an [`Observer`] told of every instruction.
    pub fn go_in_pieces_observed<O: Observer>(
        &mut self,
        limit: u64,
        piece: u64,
        observer: &mut O,
        between: impl FnMut(&mut Machine) -> std::ops::ControlFlow<()>,
    ) -> (RunReport, bool) {
        self.go_in_sized_pieces(limit, |_| piece, observer, between)
    }

    /// [`Machine::go_in_pieces_observed`] with each piece's length chosen before it by
    /// `piece(&machine)` (at least 1): e.g. no more instructions than cards may still be
    /// punched, so that a card limit stops the run at the very card that passes it.
    pub fn go_in_sized_pieces<O: Observer>(
        &mut self,
        limit: u64,
        mut piece: impl FnMut(&Machine) -> u64,
        observer: &mut O,
        mut between: impl FnMut(&mut Machine) -> std::ops::ControlFlow<()>,
    ) -> (RunReport, bool) {
        let first = piece(self).max(1);
        let mut total = self.go_observed(limit.min(first), u64::MAX, observer);
        loop {
            if total.stop.kind != StopKind::Limit || total.instructions >= limit {
                return (total, false);
            }
            if between(self).is_break() {
                return (total, true);
            }
            let next = piece(self).max(1);
            let r =
                self.resume_observed((limit - total.instructions).min(next), u64::MAX, observer);
            total = RunReport {
                stop: r.stop,
                instructions: total.instructions + r.instructions,
                failed_fetches: total.failed_fetches + r.failed_fetches,
                word_times: total.word_times + r.word_times,
            };
        }
    }

    /// The machine's clock: word times (loop iterations) since it was made, i.e. the last
    /// iteration consumed. [`observer::Executed`]'s times are on this clock.
    pub fn clock(&self) -> u64 {
        self.timing.now
    }

    /// The drum position (0–49) at the machine's clock (SIMH's p; 0 right after a GO).
    pub fn drum_position(&self) -> u32 {
        self.timing.position(self.timing.now)
    }

    /// Cumulative counters.
    pub fn counters(&self) -> Counters {
        self.counters
    }

    /// Cumulative simulated time in milliseconds.
    pub fn simulated_ms(&self) -> f64 {
        timing::word_times_to_ms(self.counters.word_times)
    }
}

#[cfg(test)]
mod tests;
