//! The magnetic drum: 1000, 2000 or 4000 words in bands of 50 (band = address div 50; the word
//! at address a passes the heads when the drum position is a mod 50). Words whose bi-quinary
//! code is invalid (fault injection, or a deposit of such a word) are kept whole in a side map so
//! that dumps show them and the machine can stop with a validity check naming the address.

use crate::cell::Cell;
use crate::DrumSize;
use biquinary::Word;
use std::collections::BTreeMap;

/// The drum.
#[derive(Clone, PartialEq, Debug)]
pub(crate) struct Drum {
    pub(crate) cells: Vec<Cell>,
    faults: BTreeMap<u16, Word>,
}

impl Drum {
    pub(crate) fn new(size: DrumSize) -> Drum {
        Drum {
            cells: vec![Cell::ZERO; size.words() as usize],
            faults: BTreeMap::new(),
        }
    }

    /// Change the size, clearing the words above the new size.
    pub(crate) fn resize(&mut self, size: DrumSize) {
        let n = size.words() as usize;
        self.cells.resize(n, Cell::ZERO);
        self.faults.retain(|&a, _| (a as usize) < n);
    }

    /// The cell at `addr` (must be on the drum).
    #[inline]
    pub(crate) fn get(&self, addr: u16) -> Cell {
        self.cells[addr as usize]
    }

    /// Store a valid cell.
    #[inline]
    pub(crate) fn set(&mut self, addr: u16, c: Cell) {
        self.cells[addr as usize] = c;
        if !self.faults.is_empty() {
            self.faults.remove(&addr);
        }
    }

    /// Store a word with an invalid digit.
    pub(crate) fn set_faulty(&mut self, addr: u16, w: Word) {
        self.cells[addr as usize] = Cell::FAULTY;
        self.faults.insert(addr, w);
    }

    /// The word at `addr`, faulty digits included.
    pub(crate) fn word(&self, addr: u16) -> Word {
        let c = self.get(addr);
        if c.is_faulty() {
            self.faults.get(&addr).copied().unwrap_or(Word::ZERO)
        } else {
            c.to_word()
        }
    }

    /// The faulty word at `addr`, if any.
    pub(crate) fn fault(&self, addr: u16) -> Option<Word> {
        self.faults.get(&addr).copied()
    }
}
