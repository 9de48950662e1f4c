//! # The device seam: every peripheral unit of the 650 behind one shape
//!
//! The 533 read-punch ([`read_punch`]), the 407's print lines ([`printer`]), the 652 control
//! unit's 727 tapes ([`tape`]) and 355 RAMAC disks ([`ramac`]) are described the same way:
//!
//! * **What a unit is.** Each device is a plain value (its units, their media and state) held in
//!   [`Io`], the machine's I/O side, and a zero-sized marker type implementing [`Device`]. Units
//!   are named as SIMH names them ([`Unit`]: `CDR1`, `CDP1`, `CDP0`, `MT2`, `DSK0`, …).
//! * **How it is attached.** A medium (a hopper of cards, a punch stacker, a tape reel, a disk
//!   file — see `crate::media`) is given to the machine as a value by the caller and taken back
//!   as a value: the machine does no file I/O.
//!   Each device offers `attach`/`detach` functions on [`Machine`](crate::Machine).
//! * **How it interlocks.** A device's controls are [`Lock`]s in one [`Interlocks`] table, each
//!   held as the word time from which it is free (SIMH counts them down every word time; GO
//!   clears them). [`Device::ready_at`] says from which word time an op may execute; while the
//!   machine waits, the [`Events`] that fall due are fired, since a device can be freed by an
//!   event rather than by a counter.
//! * **What it costs.** [`Device::execute`] does the op at its execution word time and returns
//!   the execution word times S ([`Done`]); it may set its interlocks (e.g. a card read keeps the
//!   reader busy for 3125 word times) and schedule [`Event`]s (work that completes later, at the
//!   start of a given word time, as SIMH's event queue does).
//!
//! The control unit (`control.rs`) knows only this module: for an op whose family belongs to a
//! device ([`device_of`]) it calls [`Machine::io_wait`] before the operand stage and
//! [`Machine::io_execute`] to execute it.
//!
//! ## Adding a device
//!
//! 1. A new file here with the device's state (`#[derive(Clone, PartialEq, Debug)]`) and a marker
//!    type implementing [`Device`] (`ready_at`, `execute`, and `event` if it schedules work).
//! 2. Its op families in `isa` (`Family`), mapped to it in [`device_of`]; its locks (if any) in
//!    [`Lock`].
//! 3. A field in [`Io`], the dispatch arms in [`Machine::io_wait`], [`Machine::io_execute`] and
//!    [`Machine::fire_events`], and its attach/detach functions on `Machine`.
//!
//! Timing follows SIMH (MACHINE.md §3.4): word times are absolute iteration numbers since the
//! machine was made (see `timing.rs`); "free at t" means an op may execute in iteration t.

pub(crate) mod printer;
pub(crate) mod ramac;
pub(crate) mod read_punch;
pub(crate) mod tape;

use crate::control::{Exec, Instr};
use crate::Machine;
use isa::Family;
use std::fmt;

pub(crate) use printer::Printer;
pub(crate) use ramac::Ramac;
pub(crate) use read_punch::ReadPunch;
pub(crate) use tape::Tapes;

/// A unit of a peripheral device, named as SIMH names it.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Unit {
    /// The read feed of synchronizer 1, 2 or 3 (`CDR1`–`CDR3`).
    Reader(u8),
    /// The punch of synchronizer 1, 2 or 3 (`CDP1`–`CDP3`).
    Punch(u8),
    /// The 407 accounting machine printing the punched cards' lines (SIMH `CDP0`).
    Printer,
    /// A 727 tape unit, 0–5 (`MT0`–`MT5`).
    Tape(u8),
    /// A 355 RAMAC unit, 0–3 (`DSK0`–`DSK3`).
    Disk(u8),
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unit::Reader(n) => write!(f, "CDR{n}"),
            Unit::Punch(n) => write!(f, "CDP{n}"),
            Unit::Printer => f.write_str("CDP0"),
            Unit::Tape(n) => write!(f, "MT{n}"),
            Unit::Disk(n) => write!(f, "DSK{n}"),
        }
    }
}

/// The devices that execute op codes.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum DeviceId {
    /// The 533 (and the 653's synchronizers 2 and 3).
    ReadPunch,
    /// The 653's immediate-access storage, as far as it interlocks (LDI/LIB/STI/SIB/SET wait
    /// for the IAS interlock that tape and disk transfers set).
    Ias,
    /// The 652's tape control and the 727 units.
    Tape,
    /// The 652's RAMAC control and the 355 units.
    Ramac,
}

/// The device that executes (or interlocks) an op family; `None` for the CPU's own ops.
#[inline]
pub(crate) fn device_of(family: Family) -> Option<DeviceId> {
    match family {
        Family::CardRead { .. } | Family::CardPunch { .. } => Some(DeviceId::ReadPunch),
        Family::IasLoad { .. } | Family::IasStore { .. } | Family::SetRing => Some(DeviceId::Ias),
        Family::Tape(_) | Family::TapeBranch { .. } => Some(DeviceId::Tape),
        Family::Ramac(_) => Some(DeviceId::Ramac),
        _ => None,
    }
}

/// The interlocks, one per I/O control.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Lock {
    /// Reader 1 (set by RD1 for 300 ms, and by WR1 for 600 ms: SIMH quirk §7.3).
    Reader1,
    /// Punch 1 (waited for by WR1, never set: SIMH).
    Punch1,
    /// The synchronizer 2/3 read feeds (shared).
    Sync23Read,
    /// The synchronizer 2/3 punches (shared).
    Sync23Punch,
    /// The immediate-access storage (held by tape and disk transfers).
    Ias,
    /// The 652's tape control (TCI), held by a tape command until it completes.
    TapeControl,
    /// The 652's RAMAC control, held 75 ms after a disk command.
    RamacControl,
}

impl Lock {
    const COUNT: usize = 7;
}

/// Every lock as the iteration from which it is free (0 = free).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Interlocks {
    free: [u64; Lock::COUNT],
}

impl Interlocks {
    /// The iteration from which `lock` is free.
    #[inline]
    pub(crate) fn free(&self, lock: Lock) -> u64 {
        self.free[lock as usize]
    }

    /// Hold `lock` until iteration `until` (SIMH: set the counter to `until − now`).
    #[inline]
    pub(crate) fn hold(&mut self, lock: Lock, until: u64) {
        self.free[lock as usize] = until;
    }

    /// Free `lock` from iteration `t` on, if it is held longer (SIMH: clear the counter).
    #[inline]
    pub(crate) fn release(&mut self, lock: Lock, t: u64) {
        let f = &mut self.free[lock as usize];
        *f = (*f).min(t);
    }

    /// GO: every lock is cleared.
    pub(crate) fn clear(&mut self) {
        self.free = [0; Lock::COUNT];
    }
}

/// Work a device scheduled: it is done at the start of iteration `at`, before anything else in
/// that word time (as SIMH processes its event queue).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Event {
    /// The iteration at whose start the event fires.
    pub(crate) at: u64,
    /// The device that scheduled it.
    pub(crate) device: DeviceId,
    /// Its unit.
    pub(crate) unit: u8,
    /// What to do (the device's own code).
    pub(crate) what: u8,
}

/// The pending events (few: at most one or two per unit), fired in time order.
#[derive(Clone, PartialEq, Eq, Debug)]
pub(crate) struct Events {
    pending: Vec<Event>,
    /// The earliest `at` (u64::MAX when none): the one test on the instruction cycle's path.
    next: u64,
}

impl Default for Events {
    fn default() -> Self {
        Events {
            pending: Vec::new(),
            next: u64::MAX,
        }
    }
}

impl Events {
    /// The earliest pending event's iteration (u64::MAX when none).
    #[inline]
    pub(crate) fn next(&self) -> u64 {
        self.next
    }

    /// Schedule an event (one per device and unit: a new one replaces the old, as SIMH's
    /// `sim_cancel` + `sim_activate`).
    pub(crate) fn schedule(&mut self, e: Event) {
        self.cancel(e.device, e.unit);
        self.pending.push(e);
        self.next = self.next.min(e.at);
    }

    /// Drop the pending events of a unit (detach, or a new command for it).
    pub(crate) fn cancel(&mut self, device: DeviceId, unit: u8) {
        self.pending
            .retain(|p| !(p.device == device && p.unit == unit));
        self.recompute();
    }

    /// Take the earliest event due at or before `t` (ties in scheduling order).
    fn pop_due(&mut self, t: u64) -> Option<Event> {
        if self.next > t {
            return None;
        }
        let (i, _) = self
            .pending
            .iter()
            .enumerate()
            .min_by_key(|(i, e)| (e.at, *i))?;
        let e = self.pending.remove(i);
        self.recompute();
        Some(e)
    }

    fn recompute(&mut self) {
        self.next = self.pending.iter().map(|e| e.at).min().unwrap_or(u64::MAX);
    }
}

/// The machine's I/O side: the devices, their interlocks and pending events.
#[derive(Clone, PartialEq, Debug, Default)]
pub(crate) struct Io {
    /// The 533 read-punch (synchronizers 1–3).
    pub(crate) read_punch: ReadPunch,
    /// The 407's print lines.
    pub(crate) printer: Printer,
    /// The 727 tape units and the tape indicator.
    pub(crate) tapes: Tapes,
    /// The 355 RAMAC units.
    pub(crate) ramac: Ramac,
    /// The interlocks.
    pub(crate) locks: Interlocks,
    /// Scheduled device work.
    pub(crate) events: Events,
}

impl Io {
    /// GO pressed: SIMH clears every interlock (pending device work stays scheduled).
    pub(crate) fn start_go(&mut self) {
        self.locks.clear();
    }
}

/// The shape every device has (see the module documentation). The functions take the whole
/// machine: a device moves words between its medium and the drum or IAS, and sets the machine's
/// interlocks and events; its own state is its field of [`Io`].
pub(crate) trait Device {
    /// SIMH's device name; unit n is named `NAME` followed by n.
    #[allow(dead_code)]
    const NAME: &'static str;

    /// The first iteration ≥ `t` at which an op of this device with data address `da` may
    /// execute, as far as counters tell (interlocks held until a known time); `u64::MAX` when it
    /// waits for an event (a unit that becomes ready when its work completes).
    fn ready_at(m: &Machine, family: Family, da: u16, t: u64) -> u64;

    /// Execute the op at iteration `x.t`: move its words, set its interlocks, schedule its
    /// events; the execution word times S (or the stop).
    fn execute(m: &mut Machine, x: &Instr) -> Exec;

    /// A scheduled event fires (at the start of iteration `e.at`).
    fn event(_m: &mut Machine, _e: Event) {}
}

/// The IAS as an interlocked unit: the block transfers and SET wait for the IAS interlock.
pub(crate) struct IasUnit;

impl Device for IasUnit {
    const NAME: &'static str = "IAS";

    fn ready_at(m: &Machine, _family: Family, _da: u16, t: u64) -> u64 {
        t.max(m.io.locks.free(Lock::Ias))
    }

    fn execute(m: &mut Machine, x: &Instr) -> Exec {
        match x.family {
            Family::IasLoad { block } => m.ias_load(x, block),
            Family::IasStore { block } => m.ias_store(x, block),
            _ => Ok(crate::control::Done::next(x.s0)), // SET: the ring is moved by the DA
        }
    }
}

impl Machine {
    /// Wait for the device an op needs (its interlocks, its unit): the first iteration ≥ `t` at
    /// which it may execute. Events falling due on the way are fired in order. Without timing
    /// (SIMH FAST) nothing waits, but due events still fire.
    pub(crate) fn io_wait(&mut self, device: DeviceId, family: Family, da: u16, mut t: u64) -> u64 {
        loop {
            self.fire_events(t);
            if !self.config.timing {
                return t;
            }
            let free = match device {
                DeviceId::ReadPunch => read_punch::ReadPunchUnit::ready_at(self, family, da, t),
                DeviceId::Ias => IasUnit::ready_at(self, family, da, t),
                DeviceId::Tape => tape::TapeControl::ready_at(self, family, da, t),
                DeviceId::Ramac => ramac::RamacControl::ready_at(self, family, da, t),
            };
            if free <= t {
                return t;
            }
            let next = free.min(self.io.events.next());
            if next == u64::MAX {
                // Nothing will ever free it (SIMH would wait forever): go on.
                return t;
            }
            t = next;
        }
    }

    /// An instruction touches the IAS at iteration `t` (its fetch, its operand or its store, or
    /// its DA moves the timing ring): the device work due by then is done first; with `wait`
    /// (timing on, and a fetch, an operand read or a store) it waits for the IAS interlock, as
    /// SIMH's storage wait does.
    #[inline]
    pub(crate) fn ias_ready(&mut self, t: u64, wait: bool) -> u64 {
        self.fire_events(t);
        if !wait || self.io.locks.free(Lock::Ias) <= t {
            return t;
        }
        self.io_wait(DeviceId::Ias, Family::SetRing, 9000, t)
    }

    /// Execute an op of a device.
    pub(crate) fn io_execute(&mut self, device: DeviceId, x: &Instr) -> Exec {
        match device {
            DeviceId::ReadPunch => read_punch::ReadPunchUnit::execute(self, x),
            DeviceId::Ias => IasUnit::execute(self, x),
            DeviceId::Tape => tape::TapeControl::execute(self, x),
            DeviceId::Ramac => ramac::RamacControl::execute(self, x),
        }
    }

    /// Fire every event due at or before iteration `t`, in time order.
    #[inline]
    pub(crate) fn fire_events(&mut self, t: u64) {
        if self.io.events.next() > t {
            return;
        }
        self.fire_due(t);
    }

    #[cold]
    fn fire_due(&mut self, t: u64) {
        while let Some(e) = self.io.events.pop_due(t) {
            match e.device {
                DeviceId::ReadPunch => read_punch::ReadPunchUnit::event(self, e),
                DeviceId::Ias => IasUnit::event(self, e),
                DeviceId::Tape => tape::TapeControl::event(self, e),
                DeviceId::Ramac => ramac::RamacControl::event(self, e),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn events_fire_in_time_order_and_replace_per_unit() {
        let mut q = Events::default();
        assert_eq!(q.next(), u64::MAX);
        let ev = |at, unit| Event {
            at,
            device: DeviceId::ReadPunch,
            unit,
            what: 0,
        };
        q.schedule(ev(50, 1));
        q.schedule(ev(20, 2));
        q.schedule(ev(30, 1)); // replaces the one at 50
        assert_eq!(q.next(), 20);
        assert_eq!(q.pop_due(19), None);
        assert_eq!(q.pop_due(100).map(|e| e.at), Some(20));
        assert_eq!(q.pop_due(100).map(|e| e.at), Some(30));
        assert_eq!(q.pop_due(100), None);
        assert_eq!(q.next(), u64::MAX);
    }

    #[test]
    fn locks_hold_release_and_clear() {
        let mut l = Interlocks::default();
        l.hold(Lock::Ias, 100);
        l.release(Lock::Ias, 150);
        assert_eq!(l.free(Lock::Ias), 100);
        l.release(Lock::Ias, 60);
        assert_eq!(l.free(Lock::Ias), 60);
        l.clear();
        assert_eq!(l.free(Lock::Ias), 0);
        assert_eq!(Unit::Printer.to_string(), "CDP0");
        assert_eq!(Unit::Reader(2).to_string(), "CDR2");
    }
}
