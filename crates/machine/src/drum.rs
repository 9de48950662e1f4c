//! The magnetic drum: 1000, 2000 or 4000 words in bands of 50 (band = address div 50; the word
//! at address a passes the heads when the drum position is a mod 50).
//!
//! Each word is held as the 650 holds it, a [`biquinary::Word`] of ten bi-quinary digits and a
//! sign; a word with an invalid code (fault injection, or a deposit of such a word) is stored as
//! it is and found by the validity check when it is read. Beside the words the drum keeps a
//! [`Decoded`] cache per address: the instruction fields of the word, filled at its first fetch
//! after a write (each write clears it), so that a loop does not re-check and re-decode its
//! instructions on every pass. With it the cache keeps the word's [`Route`] through the
//! instruction cycle (worked out by `cycle` from the decoded fields and the configuration, at
//! the first fetch; cleared by a write and by a change of configuration) and what the fast
//! cycle needs of every execution of the word: the op's family, whether it reads or writes, the
//! drum positions it waits for and its fixed execution times ([`Cached`], one 32-byte record).
//!
//! Beside the cache the drum remembers, per word, that the word passed the operand validity
//! check since its last write (`operand_checked`; docs/machine.md, "Operand-check memory"), so
//! that a constant read on every pass of a loop is checked once.
//!
//! The cache and that memory are not part of the machine's state: they are a function of the
//! words and the configuration, so equality ignores them (two machines with the same words are
//! equal whatever they have fetched) and a clone copies them (a cloned loaded machine starts
//! warm).

use crate::ops::FastOp;
use crate::DrumSize;
use biquinary::Word;
use isa::{AddrClass, Family};

/// The validity-checked instruction fields of a storage word (which determine a valid word
/// completely: op, DA and IA are its ten digits), or "not decoded".
///
/// Eight bytes without implicit padding (`fill` is always 0), so that a copy is one move.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
#[repr(C)]
pub(crate) struct Decoded {
    pub(crate) da: u16,
    pub(crate) ia: u16,
    pub(crate) op: u8,
    /// The word passed the validity check and the fields are its op, DA, IA and sign.
    pub(crate) valid: bool,
    pub(crate) negative: bool,
    pub(crate) fill: u8,
}

impl Decoded {
    /// Not decoded (after a write).
    pub(crate) const NONE: Decoded = Decoded {
        valid: false,
        negative: false,
        op: 0,
        da: 0,
        ia: 0,
        fill: 0,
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
            fill: 0,
        })
    }
}

/// How an instruction word goes through the cycle on this configuration (`cycle`).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) enum Route {
    /// Not worked out since the last write or change of configuration.
    #[default]
    Unknown,
    /// The general step (`control`): an invalid word, an op code this machine does not have,
    /// a device op, a DA the op may not name or the fast cycle does not take (a tape unit).
    General,
    /// The fast cycle (`cycle`): untagged, a legal data address on the drum, in the registers
    /// or in the IAS, no device.
    Fast,
    /// The fast cycle with the addresses developed and the waits worked out at every
    /// execution: a word with the 653's index tags ([`Cached::tag`]);
    /// no device. The developed DA is checked at every execution (an illegal one takes the
    /// general step, which stops).
    FastDeveloped,
}

/// One drum address's cache: the decoded fields, the route, and for a fast word the op's
/// family with what the cycle asks of it, the drum positions and fixed execution times, and its
/// index tags (32 bytes).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Cached {
    /// The decoded word (`valid` false: not decoded since the last write).
    pub(crate) decoded: Decoded,
    /// The route through the cycle (meaningful when `decoded.valid`).
    pub(crate) route: Route,
    /// The op's family (meaningful for a fast route).
    pub(crate) family: Family,
    /// The fast cycle's dispatch key for the family.
    pub(crate) op: FastOp,
    /// The op's legal DA classes (a [`Route::FastDeveloped`] word's developed DA is checked
    /// against them at every execution).
    pub(crate) da_legal: AddrClass,
    /// The op reads its operand from the DA (R).
    pub(crate) reads: bool,
    /// The op writes the distributor to the DA (W).
    pub(crate) writes: bool,
    /// The arithmetic core validity-checks the operand (`control::OpEntry::core_checks`).
    pub(crate) core_checks: bool,
    /// Where the fast word waits on the drum, and its fixed execution times.
    pub(crate) fast: FastTiming,
    /// A tagged word's addresses without their tags, and the registers they name.
    pub(crate) tag: Tag,
}

/// The untagged addresses of a [`Route::FastDeveloped`] word and their index registers (0:
/// none, 1–3: A–C).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Tag {
    pub(crate) da: u16,
    pub(crate) ia: u16,
    pub(crate) da_reg: u8,
    pub(crate) ia_reg: u8,
}

/// What the fast cycle needs of a fast word beyond its fields: where it waits on the drum, and
/// the fixed part of its execution time at either parity of the drum position.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct FastTiming {
    /// The DA is a drum address (for a [`Route::Fast`] word; worked out at each execution of a
    /// [`Route::FastDeveloped`] one).
    pub(crate) da_drum: bool,
    /// The DA is an IAS address (for a [`Route::Fast`] word; worked out at each execution of a
    /// [`Route::FastDeveloped`] one).
    pub(crate) da_ias: bool,
    /// The word's own drum position (address mod 50: where its fetch waits).
    pub(crate) at_pos: u8,
    /// The DA's drum position (DA mod 50; for a drum DA).
    pub(crate) da_pos: u8,
    /// The drum position at the execution with drum timing on (the DA's for an op that reads
    /// the drum, else the word's own; for a [`Route::Fast`] word).
    pub(crate) exec_pos: u8,
    /// Word times from the fetch to the execution with drum timing on (the wait for the
    /// operand; for a [`Route::Fast`] word).
    pub(crate) exec_wait: u8,
    /// The op table's fixed part of the execution time at an even and at an odd drum position
    /// (it depends on nothing else).
    pub(crate) s0: [u8; 2],
}

// One record is 32 bytes (two per 64-byte cache line).
const _: () = assert!(std::mem::size_of::<Cached>() == 32);

impl Cached {
    pub(crate) const NONE: Cached = Cached {
        decoded: Decoded::NONE,
        route: Route::Unknown,
        family: Family::NotImplemented,
        op: FastOp::Other,
        da_legal: AddrClass(0),
        reads: false,
        writes: false,
        core_checks: false,
        fast: FastTiming {
            da_drum: false,
            da_ias: false,
            at_pos: 0,
            da_pos: 0,
            exec_pos: 0,
            exec_wait: 0,
            s0: [0; 2],
        },
        tag: Tag {
            da: 0,
            ia: 0,
            da_reg: 0,
            ia_reg: 0,
        },
    };
}

/// The drum.
#[derive(Clone, Debug)]
pub(crate) struct Drum {
    pub(crate) words: Vec<Word>,
    cache: Vec<Cached>,
    /// Per word: it passed the operand validity check (digits and sign) when it was last read
    /// as an operand and has not been written since, so the fast cycle does not check it
    /// again. Set by [`Drum::set_operand_checked`] and by a write of a word known valid
    /// ([`Drum::set_checked`]), cleared by every other write; like the cache, a
    /// function of the words (not part of the state).
    operand_checked: Vec<bool>,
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
            cache: vec![Cached::NONE; n],
            operand_checked: vec![false; n],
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
        self.cache.resize(n, Cached::NONE);
        self.operand_checked.resize(n, false);
    }

    /// The word at `addr` (must be on the drum), as stored (not checked).
    #[inline]
    pub(crate) fn get(&self, addr: u16) -> Word {
        self.words[addr as usize]
    }

    /// Store a word (valid or not).
    #[inline]
    pub(crate) fn set(&mut self, addr: u16, w: Word) {
        self.set_checked(addr, w, false);
    }

    /// Store a word, known to pass the operand validity check when `valid` (the caller answers
    /// for it: a half of an accumulator whose digits are known valid).
    #[inline]
    pub(crate) fn set_checked(&mut self, addr: u16, w: Word, valid: bool) {
        debug_assert!(!valid || w.is_valid(), "a word stored as checked is valid");
        self.words[addr as usize] = w;
        self.cache[addr as usize] = Cached::NONE;
        self.operand_checked[addr as usize] = valid;
    }

    /// Forget every word's route (the configuration changed); the decoded fields stay.
    pub(crate) fn forget_routes(&mut self) {
        for c in &mut self.cache {
            c.route = Route::Unknown;
        }
    }

    /// The cache entry of `addr` (must be on the drum).
    #[inline(always)]
    pub(crate) fn cached(&self, addr: u16) -> Cached {
        self.cache[addr as usize]
    }

    /// The cache entry of `addr`, `None` off the drum (one bounds check).
    #[inline(always)]
    pub(crate) fn cached_on_drum(&self, addr: u16) -> Option<&Cached> {
        self.cache.get(addr as usize)
    }

    /// Record the route worked out for the (decoded) word at `addr`, with the rest of its
    /// record (`with.decoded` is ignored: the word's own fields stay).
    #[inline]
    pub(crate) fn set_route(&mut self, addr: u16, with: Cached) {
        let c = &mut self.cache[addr as usize];
        *c = Cached {
            decoded: c.decoded,
            ..with
        };
    }

    /// True when the word at `addr` (must be on the drum) passed the operand validity check
    /// and has not been written since.
    #[inline(always)]
    pub(crate) fn operand_checked(&self, addr: u16) -> bool {
        self.operand_checked[addr as usize]
    }

    /// Record that the word at `addr` (on the drum) passed the operand validity check.
    #[inline(always)]
    pub(crate) fn set_operand_checked(&mut self, addr: u16) {
        self.operand_checked[addr as usize] = true;
    }

    /// Record the general route for the word at `addr`.
    #[inline]
    pub(crate) fn set_general(&mut self, addr: u16) {
        self.cache[addr as usize].route = Route::General;
    }

    /// The decoded instruction at `addr`, checking and decoding the word at its first fetch;
    /// `None` for a word with an invalid digit.
    #[inline]
    pub(crate) fn decoded(&mut self, addr: u16) -> Option<Decoded> {
        let d = self.cache[addr as usize].decoded;
        if d.valid {
            return Some(d);
        }
        let d = Decoded::of(&self.words[addr as usize])?;
        self.cache[addr as usize].decoded = d;
        Some(d)
    }
}

impl Decoded {
    /// The word these fields make up (+0 for "not decoded").
    pub(crate) fn word(&self) -> Word {
        Word::instruction(self.op, self.da, self.ia).with_sign(self.negative)
    }
}
