//! The magnetic drum: 1000, 2000 or 4000 words in bands of 50 (band = address div 50; the word
//! at address a passes the heads when the drum position is a mod 50).
//!
//! Each word is held as the 650 holds it, a [`biquinary::Word`] of ten bi-quinary digits and a
//! sign; a word with an invalid code (fault injection, or a deposit of such a word) is stored as
//! it is and found by the validity check when it is read. Beside the words the drum keeps a
//! [`Decoded`] cache per address: the instruction fields of the word, filled at its first fetch
//! after a write (each write clears it), so that a loop does not re-check and re-decode its
//! instructions on every pass.

use crate::DrumSize;
use biquinary::Word;

/// The validity-checked instruction fields of a storage word (which determine a valid word
/// completely: op, DA and IA are its ten digits), or "not decoded".
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Decoded {
    /// The word passed the validity check and the fields below are its op, DA, IA and sign.
    pub(crate) valid: bool,
    pub(crate) negative: bool,
    pub(crate) op: u8,
    pub(crate) da: u16,
    pub(crate) ia: u16,
}

impl Decoded {
    /// Not decoded (after a write).
    pub(crate) const NONE: Decoded = Decoded {
        valid: false,
        negative: false,
        op: 0,
        da: 0,
        ia: 0,
    };

    /// Check and decode a word; `None` if a digit or the sign is invalid (the sign of an
    /// instruction is ignored by the decoding, not by the validity check).
    #[inline]
    pub(crate) fn of(w: &Word) -> Option<Decoded> {
        if !w.sign_is_valid() {
            return None;
        }
        let f = (
            w.field(10, 9).ok()?,
            w.field(8, 5).ok()?,
            w.field(4, 1).ok()?,
        );
        Some(Decoded {
            valid: true,
            negative: w.is_negative(),
            op: f.0 as u8,
            da: f.1 as u16,
            ia: f.2 as u16,
        })
    }
}

/// The drum.
#[derive(Clone, Debug)]
pub(crate) struct Drum {
    pub(crate) words: Vec<Word>,
    decoded: Vec<Decoded>,
}

impl PartialEq for Drum {
    /// Equal contents (the decode cache is not part of the state).
    fn eq(&self, other: &Self) -> bool {
        self.words == other.words
    }
}

impl Drum {
    pub(crate) fn new(size: DrumSize) -> Drum {
        let n = size.words() as usize;
        Drum {
            words: vec![Word::ZERO; n],
            decoded: vec![Decoded::NONE; n],
        }
    }

    /// Number of words.
    #[inline]
    pub(crate) fn len(&self) -> usize {
        self.words.len()
    }

    /// Change the size, clearing the words above the new size.
    pub(crate) fn resize(&mut self, size: DrumSize) {
        let n = size.words() as usize;
        self.words.resize(n, Word::ZERO);
        self.decoded.resize(n, Decoded::NONE);
    }

    /// The word at `addr` (must be on the drum), as stored (not checked).
    #[inline]
    pub(crate) fn get(&self, addr: u16) -> Word {
        self.words[addr as usize]
    }

    /// Store a word (valid or not).
    #[inline]
    pub(crate) fn set(&mut self, addr: u16, w: Word) {
        self.words[addr as usize] = w;
        self.decoded[addr as usize] = Decoded::NONE;
    }

    /// The decoded instruction at `addr`, checking and decoding the word at its first fetch;
    /// `None` for a word with an invalid digit.
    #[inline]
    pub(crate) fn decoded(&mut self, addr: u16) -> Option<Decoded> {
        let d = self.decoded[addr as usize];
        if d.valid {
            return Some(d);
        }
        let d = Decoded::of(&self.words[addr as usize])?;
        self.decoded[addr as usize] = d;
        Some(d)
    }
}

impl Decoded {
    /// The word these fields make up (+0 for "not decoded").
    pub(crate) fn word(&self) -> Word {
        Word::instruction(self.op, self.da, self.ia).with_sign(self.negative)
    }
}
