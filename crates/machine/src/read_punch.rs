//! The 533 read-punch (synchronizer 1) and, with the 653, synchronizers 2 and 3: a hopper of
//! cards with the read wiring, and a punch with its wiring whose stacker and 407 print lines
//! accumulate in memory until the caller takes them (the machine writes no files).

use cards::{Card, Wiring};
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

/// The three synchronizers' readers and punches, and the 407 print lines.
#[derive(Clone, PartialEq, Debug, Default)]
pub(crate) struct ReadPunch {
    pub(crate) readers: [Reader; 3],
    pub(crate) punches: [Punch; 3],
    pub(crate) print_lines: Vec<String>,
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

    /// Stack a punched card and its print line.
    pub(crate) fn stack(&mut self, unit: u8, card: Option<Card>, line: Option<String>) {
        if let Some(c) = card {
            self.punches[unit_index(unit)].stacker.push(c);
        }
        if let Some(l) = line {
            self.print_lines.push(l);
        }
    }

    pub(crate) fn take_punched(&mut self, unit: u8) -> Vec<Card> {
        std::mem::take(&mut self.punches[unit_index(unit)].stacker)
    }

    pub(crate) fn take_print_lines(&mut self) -> Vec<String> {
        std::mem::take(&mut self.print_lines)
    }
}
