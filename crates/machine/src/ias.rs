//! The 653's immediate-access (magnetic-core) storage: 60 words at 9000–9059 in six blocks of
//! ten, and its timing ring (0–59), the position used by block transfers and card transfers.

use crate::cell::Cell;
use biquinary::Word;
use std::collections::BTreeMap;

/// IAS words and the timing ring.
#[derive(Clone, PartialEq, Debug)]
pub(crate) struct Ias {
    pub(crate) cells: [Cell; 60],
    faults: BTreeMap<u16, Word>,
    /// Timing ring 0–59.
    pub(crate) ring: u8,
}

impl Default for Ias {
    fn default() -> Self {
        Ias {
            cells: [Cell::ZERO; 60],
            faults: BTreeMap::new(),
            ring: 0,
        }
    }
}

impl Ias {
    /// The cell at IAS position `i` (0..60).
    #[inline]
    pub(crate) fn get(&self, i: usize) -> Cell {
        self.cells[i]
    }

    /// Store a valid cell at position `i`.
    #[inline]
    pub(crate) fn set(&mut self, i: usize, c: Cell) {
        self.cells[i] = c;
        if !self.faults.is_empty() {
            self.faults.remove(&(i as u16));
        }
    }

    /// Store a word with an invalid digit.
    pub(crate) fn set_faulty(&mut self, i: usize, w: Word) {
        self.cells[i] = Cell::FAULTY;
        self.faults.insert(i as u16, w);
    }

    /// The word at position `i`, faulty digits included.
    pub(crate) fn word(&self, i: usize) -> Word {
        let c = self.get(i);
        if c.is_faulty() {
            self.faults.get(&(i as u16)).copied().unwrap_or(Word::ZERO)
        } else {
            c.to_word()
        }
    }

    /// The faulty word at position `i`, if any.
    pub(crate) fn fault(&self, i: usize) -> Option<Word> {
        self.faults.get(&(i as u16)).copied()
    }
}
