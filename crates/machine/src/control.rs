//! The control unit: program register, address register and the instruction cycle (fetch,
//! index tagging, operand, execute, store), with SIMH's timing (MACHINE.md §3.2) and the stops
//! of §4. Storage addressing helpers (what each address means) are here too.
//!
//! Words leave storage validity-checked: instructions at their fetch (once per stored word,
//! through the drum's and IAS's decode cache), operands of the arithmetic ops by the
//! `biquinary` core as it works on them, every other word by [`Machine::read_checked`].

use crate::devices;
use crate::drum::Decoded;
use crate::observer::{Executed, Observer};
use crate::stop::{Stop, StopKind};
use crate::{Machine, RunReport};
use biquinary::Word;
use isa::{AddrClass, Family, OpInfo, OptionNeeded};

/// Non-drum addresses an instruction can be fetched from (8000–8003, 8005–8007, IAS).
pub(crate) const EXECUTABLE: AddrClass =
    AddrClass(AddrClass::REGISTER.0 | AddrClass::INDEX.0 | AddrClass::IAS.0);

/// The op codes this machine executes: the table rows whose option is enabled (and which are
/// implemented), indexed by op code, with what the cycle asks of every execution worked out
/// once; rebuilt when the configuration changes.
#[derive(Clone, Copy, PartialEq)]
pub(crate) struct OpTable(pub(crate) [Option<OpEntry>; 100]);

/// One executable op code: its table row and, derived from it, the device it waits for and
/// whether the arithmetic core validity-checks its operand.
#[derive(Clone, Copy, PartialEq, Debug)]
pub(crate) struct OpEntry {
    pub(crate) info: &'static OpInfo,
    /// `devices::device_of(info.family)`.
    pub(crate) device: Option<devices::DeviceId>,
    /// Reads an operand that the core checks (`checked_by_core`).
    pub(crate) core_checks: bool,
}

impl OpTable {
    pub(crate) fn new(config: &crate::Config) -> OpTable {
        let mut t = [None; 100];
        for (code, slot) in t.iter_mut().enumerate() {
            *slot = isa::op(code as u8)
                .filter(|info| {
                    info.implemented
                        && match info.option {
                            OptionNeeded::Basic => true,
                            OptionNeeded::StorageUnit => config.storage_unit,
                            OptionNeeded::TableLookupEqual => config.table_lookup_equal,
                            // Without the 653 the RAMAC ops decode but their DA 9000 does not
                            // exist: Address Error, as in SIMH.
                            OptionNeeded::ControlUnit | OptionNeeded::ControlAndStorage => {
                                config.control_unit
                            }
                        }
                })
                .map(|info| OpEntry {
                    info,
                    device: devices::device_of(info.family),
                    core_checks: info.reads && checked_by_core(info.family),
                });
        }
        OpTable(t)
    }
}

/// True when `addr` may carry an index tag under the 1K/2K rule (2000–7999, 9200–9799); an
/// instruction with neither address so is untagged, without working out the tags.
#[inline(always)]
pub(crate) fn may_be_tagged(addr: u16) -> bool {
    (2000..8000).contains(&addr) || (9200..9800).contains(&addr)
}

impl std::fmt::Debug for OpTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.0.iter().flatten().count();
        write!(f, "OpTable({n} op codes enabled)")
    }
}

/// An instruction ready to execute: its op's family (the dispatcher's key), developed
/// addresses, the iteration at which it executes and the fixed part of its execution time. The
/// operand of an R op is in the distributor, where the cycle put it: not yet validity-checked
/// for the ops the arithmetic core executes (it checks), checked for the others.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Instr {
    pub(crate) family: Family,
    pub(crate) da: u16,
    pub(crate) ia: u16,
    /// Iteration of execution.
    pub(crate) t: u64,
    /// The fixed part of the execution time S (the op table's formula at `p`); each op adds
    /// what it counted.
    pub(crate) s0: u32,
}

/// What an executed instruction asks of the control unit.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Done {
    /// Execution word times S.
    pub(crate) s: u32,
    /// Take the next instruction from DA instead of IA.
    pub(crate) branch: bool,
}

impl Done {
    #[inline]
    pub(crate) const fn next(s: u32) -> Done {
        Done { s, branch: false }
    }
    #[inline]
    pub(crate) const fn branch(s: u32, taken: bool) -> Done {
        Done { s, branch: taken }
    }
}

/// The op families executed by the arithmetic core, which validity-checks the operand as part
/// of its digit-serial work (so the control unit does not check it a second time).
#[inline]
fn checked_by_core(family: Family) -> bool {
    matches!(
        family,
        Family::ResetAdd { .. }
            | Family::Add { .. }
            | Family::Multiply
            | Family::Divide { .. }
            | Family::FloatAdd(_)
            | Family::FloatMultiply
            | Family::FloatDivide
    )
}

/// Validity stop for the word `w` read from `addr` (the highest-order bad position).
#[cold]
pub(crate) fn validity(addr: u16, w: &Word) -> StopKind {
    StopKind::Validity {
        address: addr,
        position: w.check().err().map_or(10, |e| e.position),
    }
}

/// How a run begins: SIMH's GO, or a continuation of the previous run.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Start {
    /// GO: drum position 0, interlocks cleared.
    Go,
    /// Carry on: clock, drum phase and interlocks as the last run left them.
    Continue,
}

/// Result of an execution step.
pub(crate) type Exec = Result<Done, StopKind>;

impl Machine {
    /// True for an address of the drum or (with the 653) the IAS.
    #[inline]
    pub(crate) fn drum_or_ias(&self, addr: u16) -> bool {
        addr < self.drum.len() as u16 || self.is_ias(addr)
    }

    /// True for an IAS address on a machine with the 653.
    #[inline]
    pub(crate) fn is_ias(&self, addr: u16) -> bool {
        self.config.storage_unit && (9000..9060).contains(&addr)
    }

    /// The address classes `addr` belongs to on this machine.
    #[inline]
    pub(crate) fn class_of(&self, addr: u16) -> AddrClass {
        if addr < self.drum.len() as u16 {
            return AddrClass::DRUM;
        }
        let su = self.config.storage_unit;
        match addr {
            8000..=8003 => AddrClass::REGISTER,
            8005..=8007 if su => AddrClass::INDEX,
            8010..=8015 if self.config.control_unit => AddrClass::TAPE,
            9000 if su => AddrClass::IAS.or(AddrClass::IAS_9000),
            9001..=9059 if su => AddrClass::IAS,
            _ => AddrClass(0),
        }
    }

    /// Store a word (valid or not) at a drum or IAS address (class-checked already).
    #[inline]
    pub(crate) fn store_word(&mut self, addr: u16, w: Word) {
        self.store_word_checked(addr, w, false);
    }

    /// [`Machine::store_word`] of a word that is known to pass the operand validity check
    /// when `valid` (a drum word is then not checked again when read: `drum::Drum`).
    #[inline]
    pub(crate) fn store_word_checked(&mut self, addr: u16, w: Word, valid: bool) {
        if (addr as usize) < self.drum.len() {
            self.drum.set_checked(addr, w, valid);
        } else {
            self.ias.set((addr - 9000) as usize, w);
        }
    }

    /// The word at a drum or IAS address, invalid digits included.
    #[inline]
    pub(crate) fn storage_word(&self, addr: u16) -> Word {
        if (addr as usize) < self.drum.len() {
            self.drum.get(addr)
        } else {
            self.ias.get((addr - 9000) as usize)
        }
    }

    /// A register as the machine reads it (8001–8003, 8005–8007), without side effects.
    pub(crate) fn peek_register(&self, addr: u16) -> Option<Word> {
        let su = self.config.storage_unit;
        match addr {
            8001 => Some(self.dist),
            8002 => Some(self.acc.lower()),
            8003 => Some(self.acc.upper()),
            8005..=8007 if su => Word::from_i64(self.index.get((addr - 8005) as usize) as i64),
            _ => None,
        }
    }

    /// The word at any readable address as it leaves storage, NOT yet validity-checked (the
    /// arithmetic core checks operands as part of its digit-serial work). The console's
    /// storage-entry switches never give −0 as data.
    #[inline]
    pub(crate) fn read_raw(&self, addr: u16) -> Result<Word, StopKind> {
        if (addr as usize) < self.drum.len() {
            Ok(self.drum.get(addr))
        } else if self.is_ias(addr) {
            Ok(self.ias.get((addr - 9000) as usize))
        } else if addr == 8000 {
            let w = self.console.storage_entry;
            Ok(if w.is_minus_zero() { Word::ZERO } else { w })
        } else {
            self.peek_register(addr).ok_or(StopKind::AddressError)
        }
    }

    /// Read a word for the machine (drum, IAS, console, registers), validity-checked: an invalid
    /// code stops with a validity check naming the address and the highest bad position.
    #[inline]
    pub(crate) fn read_checked(&self, addr: u16) -> Result<Word, StopKind> {
        let w = self.read_raw(addr)?;
        if w.is_valid() {
            Ok(w)
        } else {
            Err(validity(addr, &w))
        }
    }

    /// Make a stop value at iteration `t`.
    #[inline]
    pub(crate) fn stop_at(&mut self, t: u64, kind: StopKind, word: Option<Decoded>) -> Stop {
        self.timing.now = t;
        Stop {
            kind,
            ic: self.ic,
            ar: self.ar,
            instruction: word.map(|d| d.word()),
        }
    }

    /// Run until a stop or a limit: SIMH's GO (`Start::Go`: drum position 0, interlocks
    /// cleared) or a continuation of the last run (`Start::Continue`: the clock, the drum phase
    /// and the interlocks carry on, so that N continuations of one instruction each give exactly
    /// the word times, stops and cards of one run).
    pub(crate) fn run<O: Observer>(
        &mut self,
        limit: u64,
        word_limit: u64,
        start: Start,
        obs: &mut O,
    ) -> RunReport {
        match start {
            Start::Go => {
                self.timing.start_go();
                self.io.start_go();
            }
            Start::Continue => self.timing.ready = self.timing.ready.max(self.timing.now + 1),
        }
        if let Some((ar, ia)) = self.resume.take() {
            if ar == self.ar {
                self.ar = ia;
            }
        }
        let start = self.counters;
        let t0 = self.timing.now;
        // The limits as the instruction count and the fetch iteration they stop at.
        let instructions_end = start.instructions.saturating_add(limit);
        let ready_end = t0.saturating_add(word_limit).saturating_add(1);
        let stop = if O::ACTIVE {
            loop {
                if self.counters.instructions >= instructions_end || self.timing.ready >= ready_end
                {
                    break self.stop_before_fetch(StopKind::Limit);
                }
                if obs.before_fetch(self).is_break() {
                    break self.stop_before_fetch(StopKind::Break);
                }
                if let Err(stop) = self.step(obs) {
                    break stop;
                }
            }
        } else {
            self.run_unobserved(instructions_end, ready_end)
        };
        // The device work due in the last word time is done, as SIMH does it at the start of
        // every word time the machine runs.
        self.fire_events(self.timing.now);
        self.counters.word_times += self.timing.now - t0;
        RunReport {
            stop,
            instructions: self.counters.instructions - start.instructions,
            failed_fetches: self.counters.failed_fetches - start.failed_fetches,
            word_times: self.timing.now - t0,
        }
    }

    /// A stop between instructions (limit, breakpoint): nothing fetched, the clock at the last
    /// iteration consumed.
    #[cold]
    pub(crate) fn stop_before_fetch(&mut self, kind: StopKind) -> Stop {
        self.timing.now = self.timing.ready - 1;
        Stop {
            kind,
            ic: self.ar,
            ar: self.ar,
            instruction: None,
        }
    }

    /// The stop raised by the op of instruction `x` (general step and fast cycle alike), and
    /// whether the instruction counts as executed. An operand that failed the core's check as
    /// it left storage executed nothing: the distributor and the IAS ring get back `saved`.
    #[cold]
    #[inline(never)]
    pub(crate) fn execution_stop(
        &mut self,
        kind: StopKind,
        core_checks: bool,
        x: &Instr,
        saved: (Word, u8),
        word: Decoded,
    ) -> (Stop, bool) {
        if core_checks && matches!(kind, StopKind::Validity { address, .. } if address == x.da) {
            (self.dist, self.ias.ring) = saved;
            return (self.stop_at(x.t, kind, Some(word)), false);
        }
        self.counters.instructions += 1;
        if kind == StopKind::Programmed {
            self.resume = Some((self.ar, x.ia));
        }
        (self.stop_at(x.t, kind, Some(word)), true)
    }

    /// Fetch the instruction at AR: the iteration of the fetch and the word's checked fields
    /// (from the storage's decode cache when the word has been fetched before).
    #[inline]
    fn fetch(&mut self) -> Result<(u64, Decoded), Stop> {
        let ar = self.ar;
        let ready = self.timing.ready;
        self.ic = ar;
        let (t, decoded) = if (ar as usize) < self.drum.len() {
            let t = if self.config.timing {
                self.timing.align(ready, (ar % 50) as u32)
            } else {
                ready
            };
            (t, self.drum.decoded(ar))
        } else if self.is_ias(ar) {
            let t = self.ias_ready(ready, self.config.timing);
            // Reading an IAS word moves the timing ring to it, a fetch too (SIMH).
            self.ias.ring = (ar - 9000) as u8;
            (t, self.ias.decoded((ar - 9000) as usize))
        } else if self.class_of(ar).intersects(EXECUTABLE) {
            match self.read_checked(ar) {
                Ok(w) => (ready, Decoded::of(&w)),
                Err(kind) => return Err(self.stop_at(ready, kind, None)),
            }
        } else {
            self.counters.failed_fetches += 1;
            return Err(self.stop_at(ready, StopKind::AddressError, None));
        };
        match decoded {
            Some(d) => Ok((t, d)),
            None => {
                let kind = validity(ar, &self.storage_word(ar));
                Err(self.stop_at(t, kind, None))
            }
        }
    }

    /// One instruction.
    #[inline]
    pub(crate) fn step<O: Observer>(&mut self, obs: &mut O) -> Result<(), Stop> {
        let ready = self.timing.ready;
        let (fetch_t, f) = self.fetch()?;
        let word = f;
        self.prop = f.op;
        self.pr = f;
        let entry = match self.ops.0[f.op as usize] {
            Some(entry) => entry,
            None => return Err(self.stop_at(fetch_t, StopKind::UnknownOpcode, Some(word))),
        };
        let info = entry.info;
        let (mut da, mut ia, mut e0) = (f.da, f.ia, fetch_t);
        let mut tags = 0;
        let four_k = self.config.drum == crate::DrumSize::K4;
        if self.config.storage_unit && (four_k || may_be_tagged(da) || may_be_tagged(ia)) {
            if let Some(tag) = isa::index_tag(da, ia, four_k) {
                da = self.index.developed(tag.da, tag.da_reg);
                ia = self.index.developed(tag.ia, tag.ia_reg);
                tags = tag.count() as u8;
                if self.config.timing {
                    e0 += tag.count() as u64;
                }
                self.pr = Decoded { da, ia, ..f };
            }
        }
        self.ar = da;
        if !self.class_of(da).intersects(info.da) {
            return Err(self.stop_at(e0, StopKind::AddressError, Some(word)));
        }
        let timing = self.config.timing;
        let tagged = e0;
        if let Some(device) = entry.device {
            e0 = self.io_wait(device, info.family, da, e0);
        }
        let mut t = e0;
        let ias_da = self.is_ias(da);
        if ias_da {
            t = self.ias_ready(t, info.reads && timing);
        }
        let core_checks = entry.core_checks;
        let (saved_dist, saved_ring) = (self.dist, self.ias.ring);
        if info.reads {
            if (da as usize) < self.drum.len() && timing {
                t = self.timing.align(e0, (da % 50) as u32);
            }
            let read = if core_checks {
                self.read_raw(da)
            } else {
                self.read_checked(da)
            };
            match read {
                Ok(w) => self.dist = w,
                Err(kind) => return Err(self.stop_at(t, kind, Some(word))),
            }
        }
        // SIMH moves the ring for every IAS DA except the RAMAC ops' 9000.
        if ias_da && info.da != AddrClass::IAS_9000 {
            self.ias.ring = (da - 9000) as u8;
        }
        let p = self.timing.position(t);
        let x = Instr {
            family: info.family,
            da,
            ia,
            t,
            s0: info.timing.fixed_part(p),
        };
        // The record an observer is given (built only when one is watching).
        let event = |m: &Machine, end: u64, s: u32, branched: bool, stop: Option<StopKind>| {
            let write_wait = if timing && info.writes && end > t + s as u64 {
                end - (t + s as u64)
            } else {
                0
            };
            Executed {
                ic: m.ic,
                info,
                instruction: word.word(),
                da,
                ia,
                tags,
                ready,
                fetch: fetch_t,
                exec: t,
                end,
                drum_wait: (fetch_t - ready) + (t - e0) + write_wait,
                interlock_wait: e0 - tagged,
                execution: s,
                branched,
                stop,
            }
        };
        let done = match self.execute(&x) {
            Ok(done) => done,
            Err(kind) => {
                let (stop, executed) =
                    self.execution_stop(kind, core_checks, &x, (saved_dist, saved_ring), word);
                if O::ACTIVE && executed {
                    let _ = obs.executed(self, &event(self, t, 0, false, Some(kind)));
                }
                return Err(stop);
            }
        };
        self.counters.instructions += 1;
        self.timing.ready = if !timing {
            t + 1
        } else if info.writes && (da as usize) < self.drum.len() {
            self.timing.align(t + done.s as u64, (da % 50) as u32) + 1
        } else if info.writes && ias_da {
            self.ias_ready(t + done.s as u64, true) + 1
        } else {
            t + done.s as u64 + 1
        };
        self.timing.now = self.timing.ready - 1;
        if self.overflow && self.console.overflow_stop {
            let now = self.timing.now;
            let stop = self.stop_at(now, StopKind::Overflow, Some(word));
            if O::ACTIVE {
                let e = event(self, now, done.s, false, Some(StopKind::Overflow));
                let _ = obs.executed(self, &e);
            }
            return Err(stop);
        }
        self.ar = if done.branch { da } else { ia };
        if O::ACTIVE {
            let e = event(self, self.timing.now, done.s, done.branch, None);
            if obs.executed(self, &e).is_break() {
                let now = self.timing.now;
                return Err(self.stop_at(now, StopKind::Break, Some(word)));
            }
        }
        Ok(())
    }
}
