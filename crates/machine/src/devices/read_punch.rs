//! The 533 read-punch (synchronizer 1) and, with the 653, synchronizers 2 and 3 (MACHINE.md §5.3):
//! per synchronizer a hopper of cards with the read wiring and a punch with its wiring, whose
//! stacker accumulates in memory until the caller takes it (the machine writes no files). The
//! print line of each punched card goes to the 407 ([`super::printer`]).
//!
//! Ops: RD1/RC1 (70, 72), RD2/RC2 (73, 75), RD3/RC3 (76, 78) and WR1 (71), WR2 (74), WR3 (77).
//! A read fills band positions 01–10 (synchronizer 1) or 13–22 (2, 3) of the DA's band, or IAS
//! from the DA to the end of its block; a load card makes the next instruction come from the DA.
//! A punch takes band positions 27–36 (1) or 39–48 (2, 3), or IAS from the DA to the end of its
//! block. The words are decoded and encoded by the `cards` crate's wirings.
//!
//! Interlocks and costs: a read takes S = 312 word times and holds its reader for 3125 (300 ms);
//! a punch takes S = 364 and holds for 6250 (600 ms) — WR1 holds **reader 1** (SIMH's model,
//! MACHINE.md §7.3, kept because the reference word times depend on it) and waits for a punch-1
//! lock that nothing holds; WR2/WR3 hold and wait for the shared synchronizer-2/3 punch lock.

use super::{Device, Lock};
use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::timing::{PUNCH_INTERLOCK, READ_INTERLOCK};
use crate::Machine;
use biquinary::Word;
use cards::{Card, Wiring};
use isa::Family;
use std::collections::VecDeque;

/// How many of the last cards read are remembered (for `echolast`).
const REMEMBER: usize = 10;

/// One reader: hopper, wiring, the last cards read.
#[derive(Clone, PartialEq, Debug, Default)]
pub(crate) struct Reader {
    pub(crate) hopper: VecDeque<Card>,
    pub(crate) wiring: Wiring,
    pub(crate) last: VecDeque<Card>,
}

/// One punch: attached or not, wiring, stacker.
#[derive(Clone, PartialEq, Debug, Default)]
pub(crate) struct Punch {
    pub(crate) wiring: Option<Wiring>,
    pub(crate) stacker: Vec<Card>,
}

/// The three synchronizers' readers and punches.
#[derive(Clone, PartialEq, Debug, Default)]
pub(crate) struct ReadPunch {
    pub(crate) readers: [Reader; 3],
    pub(crate) punches: [Punch; 3],
}

fn unit_index(unit: u8) -> usize {
    (unit.clamp(1, 3) - 1) as usize
}

impl ReadPunch {
    pub(crate) fn load(&mut self, unit: u8, cards: Vec<Card>, wiring: Wiring) {
        let r = &mut self.readers[unit_index(unit)];
        r.hopper = cards.into();
        r.wiring = wiring;
    }

    pub(crate) fn append(&mut self, unit: u8, cards: Vec<Card>) {
        self.readers[unit_index(unit)].hopper.extend(cards);
    }

    pub(crate) fn set_read_wiring(&mut self, unit: u8, wiring: Wiring) {
        self.readers[unit_index(unit)].wiring = wiring;
    }

    pub(crate) fn hopper_len(&self, unit: u8) -> usize {
        self.readers[unit_index(unit)].hopper.len()
    }

    pub(crate) fn last_read(&self, unit: u8) -> Vec<Card> {
        self.readers[unit_index(unit)]
            .last
            .iter()
            .copied()
            .collect()
    }

    /// Take the next card from a hopper (and remember it).
    pub(crate) fn next_card(&mut self, unit: u8) -> Option<(Card, Wiring)> {
        let r = &mut self.readers[unit_index(unit)];
        let card = r.hopper.pop_front()?;
        if r.last.len() == REMEMBER {
            r.last.pop_front();
        }
        r.last.push_back(card);
        Some((card, r.wiring))
    }

    pub(crate) fn attach_punch(&mut self, unit: u8, wiring: Wiring) {
        self.punches[unit_index(unit)].wiring = Some(wiring);
    }

    pub(crate) fn detach_punch(&mut self, unit: u8) {
        self.punches[unit_index(unit)].wiring = None;
    }

    pub(crate) fn punch_wiring(&self, unit: u8) -> Option<Wiring> {
        self.punches[unit_index(unit)].wiring
    }

    /// Stack a punched card.
    pub(crate) fn stack(&mut self, unit: u8, card: Card) {
        self.punches[unit_index(unit)].stacker.push(card);
    }

    pub(crate) fn take_punched(&mut self, unit: u8) -> Vec<Card> {
        std::mem::take(&mut self.punches[unit_index(unit)].stacker)
    }
}

/// The 533 as a [`Device`].
pub(crate) struct ReadPunchUnit;

impl Device for ReadPunchUnit {
    const NAME: &'static str = "CDR/CDP";

    fn ready_at(m: &Machine, family: Family, _da: u16, t: u64) -> u64 {
        let lock = match family {
            Family::CardRead { sync: 1 } => Lock::Reader1,
            Family::CardRead { .. } => Lock::Sync23Read,
            Family::CardPunch { sync: 1 } => Lock::Punch1,
            _ => Lock::Sync23Punch,
        };
        t.max(m.io.locks.free(lock))
    }

    fn execute(m: &mut Machine, x: &Instr) -> Exec {
        match x.family {
            Family::CardRead { sync } => m.card_read(x, sync),
            Family::CardPunch { sync } => m.card_punch(x, sync),
            _ => Err(StopKind::UnknownOpcode),
        }
    }
}

impl Machine {
    /// The storage addresses of a card buffer: `first` band position on the drum, or the DA to
    /// the end of its IAS block.
    fn buffer(&self, da: u16, first: u16) -> (u16, usize) {
        if self.is_ias(da) {
            (da, (10 - (da - 9000) % 10) as usize)
        } else {
            (da - da % 50 + first, 10)
        }
    }

    /// RD1/RC1 (sync 1), RD2/RC2 (2), RD3/RC3 (3).
    fn card_read(&mut self, x: &Instr, sync: u8) -> Exec {
        let (start, n) = self.buffer(x.da, if sync == 1 { 1 } else { 13 });
        let Some((card, wiring)) = self.io.read_punch.next_card(sync) else {
            self.ar = start;
            return Err(StopKind::HopperEmpty);
        };
        let out = cards::read_card(wiring, &card);
        for (i, w) in out.words.iter().take(n).enumerate() {
            self.store_word(start + i as u16, *w);
        }
        if self.is_ias(x.da) {
            self.ias.ring = (x.da - 9000) as u8;
        }
        let lock = if sync == 1 {
            Lock::Reader1
        } else {
            Lock::Sync23Read
        };
        self.io.locks.hold(lock, x.t + READ_INTERLOCK);
        Ok(Done::branch(x.s0, out.load_card))
    }

    /// WR1 (sync 1), WR2 (2), WR3 (3).
    fn card_punch(&mut self, x: &Instr, sync: u8) -> Exec {
        let (start, n) = self.buffer(x.da, if sync == 1 { 27 } else { 39 });
        let Some(wiring) = self.io.read_punch.punch_wiring(sync) else {
            self.ar = start;
            return Err(StopKind::IoError);
        };
        let mut words = [Word::ZERO; 10];
        for (i, w) in words.iter_mut().take(n).enumerate() {
            *w = self.read_checked(start + i as u16)?;
        }
        let (card, line) = if self.io.printer.off {
            (cards::punch_card_only(wiring, &words), None)
        } else {
            let out = cards::punch_card(wiring, &words);
            (out.card, out.print_line)
        };
        if let Some(card) = card {
            self.io.read_punch.stack(sync, card);
        }
        if let Some(line) = line {
            self.io.printer.print(line);
        }
        let lock = if sync == 1 {
            Lock::Reader1
        } else {
            Lock::Sync23Punch
        };
        self.io.locks.hold(lock, x.t + PUNCH_INTERLOCK);
        Ok(Done::next(x.s0))
    }
}
