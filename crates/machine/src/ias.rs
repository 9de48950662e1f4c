//! The 653's immediate-access (magnetic-core) storage: 60 words at 9000–9059 in six blocks of
//! ten, and its timing ring (0–59), the position used by block transfers and card transfers.
//! Words are bi-quinary [`Word`]s, with the same per-word decode cache as the drum.

use crate::drum::Decoded;
use biquinary::Word;

/// IAS words and the timing ring.
#[derive(Clone, Debug)]
pub(crate) struct Ias {
    pub(crate) words: [Word; 60],
    decoded: [Decoded; 60],
    /// Timing ring 0–59.
    pub(crate) ring: u8,
}

impl PartialEq for Ias {
    /// Equal contents and ring (the decode cache is not part of the state).
    fn eq(&self, other: &Self) -> bool {
        self.words == other.words && self.ring == other.ring
    }
}

impl Default for Ias {
    fn default() -> Self {
        Ias {
            words: [Word::ZERO; 60],
            decoded: [Decoded::NONE; 60],
            ring: 0,
        }
    }
}

impl Ias {
    /// The word at IAS position `i` (0..60), as stored.
    #[inline]
    pub(crate) fn get(&self, i: usize) -> Word {
        self.words[i]
    }

    /// Store a word (valid or not) at position `i`.
    #[inline]
    pub(crate) fn set(&mut self, i: usize, w: Word) {
        self.words[i] = w;
        self.decoded[i] = Decoded::NONE;
    }

    /// The decoded instruction at position `i` (`None` for an invalid word).
    #[inline]
    pub(crate) fn decoded(&mut self, i: usize) -> Option<Decoded> {
        let d = self.decoded[i];
        if d.valid {
            return Some(d);
        }
        let d = Decoded::of(&self.words[i])?;
        self.decoded[i] = d;
        Some(d)
    }
}
