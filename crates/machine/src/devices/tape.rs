//! The 652 control unit's tape side and the 727 tape units MT0–MT5 (MACHINE.md §2.11, §3.4), as
//! the reference simulator models them (`i650_mt.c`).
//!
//! **Units.** A unit holds a reel ([`TapeImage`], a SIMH `.tap` image given by the caller), a
//! write-protect state (no write ring), how much tape has passed the heads (SIMH counts
//! 0.005 inch per character and 0.75 inch per record gap; past 2400 feet the end-of-tape
//! indicator comes on), and whether it is ready for a command.
//!
//! **Ops.** The unit is the DA's units digit (DA 8010–8015). Every tape op first turns the tape
//! indicator off; what it meets turns it on again ([`TapeIndicator`]), and NTS/NEF branch on it.
//! RTN reads a record of exactly (60 − ring) × 10 characters into IAS from the timing ring to
//! 9059, ten characters per word, the sign over-punched on the last one (`?`, `A`–`I` = +0…+9,
//! `!`, `J`–`R` = −0…−9); RTA reads one IAS block of a control word (stored in the block's word
//! x9) and nine words, a word being five characters when the control word's digit for it is 8
//! and ten otherwise; WTN/WTA write the same forms (WTA block by block from the ring to 9059);
//! RTC reads a record without transferring it; WTM writes a tape mark; RWD rewinds; BST
//! backspaces one record. A record of the wrong length sets the long/short-record indicator, a
//! character that does not belong sets "bad character", a tape mark "end of file", the end of
//! the recorded tape "end of tape", a write on a protected reel "write protected" (nothing
//! written). A unit without a reel sets "no reel".
//!
//! **Interlocks and costs.** Every op takes S = 5 word times. A command holds the tape control
//! (TCI) and, for RTN/RTA/WTN/WTA, the IAS until it completes; the unit is busy until then. SIMH
//! completes a read or write after `11 + 0.708 × characters` word times (its ms-to-word-time macro
//! divides only the per-character part by 0.096 ms: "11 ms + 0.068 ms per character" becomes 11
//! word times + …; kept, since the reference word times depend on it), a rewind frees the control
//! after 364 word times (35 ms) and the unit 10416 later (1 s: the tape counter is already zero),
//! a backspace after `38.5 + 0.708 × characters` and 267. NTS/NEF wait for the control only.
//! The transfer itself happens when the command executes; the completion is an event.
//!
//! Deviation: SIMH (timing on) waits forever for a unit without a reel to become ready; here
//! the op sets the "no reel" indicator at once, as SIMH does in FAST mode.

use super::{Device, DeviceId, Event, Lock};
use crate::control::{Done, Exec, Instr};
use crate::media::tap::Motion;
use crate::media::TapeImage;
use crate::stop::StopKind;
use crate::Machine;
use biquinary::Word;
use isa::{Family, TapeOp};

/// The tape indicator: what the last tape operation met (SIMH's `LastTapeIndicator`).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub enum TapeIndicator {
    /// Nothing: NTS branches.
    #[default]
    Off,
    /// A write on a reel without its write ring.
    WriteProtected,
    /// A record written with an error (the `.tap` error flag).
    TapeCheck,
    /// A tape mark was read (end of file): NEF does not branch.
    EndOfFile,
    /// The end of the recorded tape, or the end of the reel's 2400 feet.
    EndOfTape,
    /// The record is longer than the IAS area it is read into.
    LongRecord,
    /// The record is shorter than the IAS area.
    ShortRecord,
    /// No reel mounted on the unit.
    NoReel,
    /// A character that is not a digit, sign or 650 character where one is expected.
    BadCharacter,
}

impl TapeIndicator {
    /// SIMH's wording.
    pub fn message(&self) -> &'static str {
        match self {
            TapeIndicator::Off => "OK",
            TapeIndicator::WriteProtected => "WRITE PROTECTED",
            TapeIndicator::TapeCheck => "IO CHECK",
            TapeIndicator::EndOfFile => "END OF FILE",
            TapeIndicator::EndOfTape => "END OF TAPE",
            TapeIndicator::LongRecord => "LONG RECORD",
            TapeIndicator::ShortRecord => "SHORT RECORD",
            TapeIndicator::NoReel => "NO REEL LOADED",
            TapeIndicator::BadCharacter => "BAD CHAR",
        }
    }
}

/// The largest record the control reads (SIMH's buffer): a longer one stops with I/O error.
const READ_BUFFER: usize = 1024;
/// How long a command holds the control and the IAS before its completion frees them (5 min).
const HOLD: u64 = 3_125_000;
/// A 2400-foot reel, in inches.
const REEL_INCHES: i64 = 28_800;

/// One 727 tape unit.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub(crate) struct TapeUnit {
    /// The mounted reel.
    pub(crate) reel: Option<TapeImage>,
    /// No write ring.
    pub(crate) protect: bool,
    /// Ready for a command.
    ready: bool,
    /// Tape past the heads since the load point, in thousandths of an inch (SIMH `u3`).
    used: i64,
    /// The command being executed (for its completion event).
    command: Option<TapeOp>,
}

/// The six tape units and the indicator.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub(crate) struct Tapes {
    pub(crate) units: [TapeUnit; 6],
    pub(crate) indicator: TapeIndicator,
}

impl Tapes {
    /// Mount a reel (rewound); returns the one that was there.
    pub(crate) fn mount(
        &mut self,
        unit: usize,
        mut reel: TapeImage,
        protect: bool,
    ) -> Option<TapeImage> {
        reel.rewind();
        let old = self.unmount(unit);
        let u = &mut self.units[unit];
        u.reel = Some(reel);
        u.protect = protect;
        u.ready = true;
        u.used = 0;
        old
    }

    /// Unload a reel.
    pub(crate) fn unmount(&mut self, unit: usize) -> Option<TapeImage> {
        let u = &mut self.units[unit];
        u.ready = false;
        u.used = 0;
        u.command = None;
        u.reel.take()
    }
}

/// SIMH's tape counter step for a record of `chars` characters (and its gap).
fn tape_used(chars: usize) -> i64 {
    ((chars as f64 * 0.005 + 0.75) * 1000.0) as i64
}

/// The 652's tape side as a [`Device`].
pub(crate) struct TapeControl;

impl Device for TapeControl {
    const NAME: &'static str = "MT";

    fn ready_at(m: &Machine, family: Family, da: u16, t: u64) -> u64 {
        let mut free = t.max(m.io.locks.free(Lock::TapeControl));
        if let Family::Tape(op) = family {
            if op.uses_ias() {
                free = free.max(m.io.locks.free(Lock::Ias));
            }
            let u = &m.io.tapes.units[(da % 10) as usize];
            if u.reel.is_some() && !u.ready {
                return u64::MAX;
            }
        }
        free
    }

    fn execute(m: &mut Machine, x: &Instr) -> Exec {
        match x.family {
            Family::Tape(op) => m.tape_op(x, op),
            Family::TapeBranch { end_of_file } => {
                let taken = if end_of_file {
                    m.io.tapes.indicator != TapeIndicator::EndOfFile
                } else {
                    m.io.tapes.indicator == TapeIndicator::Off
                };
                Ok(Done::branch(2 + taken as u32, taken))
            }
            _ => Err(StopKind::UnknownOpcode),
        }
    }

    fn event(m: &mut Machine, e: Event) {
        let unit = e.unit as usize;
        let Some(op) = m.io.tapes.units[unit].command else {
            return;
        };
        if matches!(op, TapeOp::Rewind | TapeOp::Backspace)
            && m.io.locks.free(Lock::TapeControl) > e.at
        {
            // SIMH: while the control's interlock is held, the rewind or backspace frees it and
            // the unit keeps moving (1 s for a rewind, scaled by the tape used, which is zero
            // by now; 267 word times for a backspace). Its test is on the control's interlock,
            // whichever unit holds it.
            m.io.locks.release(Lock::TapeControl, e.at);
            let after = if !m.config.timing {
                0
            } else if op == TapeOp::Rewind {
                let used = m.io.tapes.units[unit].used as f64;
                let seconds = ((used / (REEL_INCHES as f64 * 1000.0)) * 1.2 * 60.0 + 1.0) as u64;
                (seconds as f64 * 1000.0 / 0.096) as u64
            } else {
                (38.5 + 22.0 / 0.096) as u64
            };
            m.io.events.schedule(Event {
                at: e.at + after,
                device: DeviceId::Tape,
                unit: e.unit,
                what: 0,
            });
            return;
        }
        if !matches!(op, TapeOp::Rewind | TapeOp::Backspace) {
            m.io.locks.release(Lock::TapeControl, e.at);
            m.io.locks.release(Lock::Ias, e.at);
        }
        let u = &mut m.io.tapes.units[unit];
        u.command = None;
        u.ready = true;
    }
}

impl Machine {
    /// RTC, RTN, RTA, WTN, WTA, WTM, RWD, BST.
    fn tape_op(&mut self, x: &Instr, op: TapeOp) -> Exec {
        let unit = (x.da % 10) as usize;
        if self.io.tapes.units[unit].reel.is_none() {
            self.io.tapes.indicator = TapeIndicator::NoReel;
            return Ok(Done::next(5));
        }
        // A write's words are checked (and the ring moved) before the tape moves.
        let record = match op {
            TapeOp::WriteNumeric => Some(self.ias_numeric_record()?),
            TapeOp::WriteAlpha => Some(self.ias_alpha_record()?),
            _ => None,
        };
        self.io.tapes.indicator = TapeIndicator::Off;
        let limit = REEL_INCHES * 1000;
        let u = &mut self.io.tapes.units[unit];
        u.ready = false;
        let reel = u.reel.as_mut().expect("mounted");
        let mut indicator = TapeIndicator::Off;
        let mut read = None;
        let time = match op {
            TapeOp::ReadCheck | TapeOp::ReadNumeric | TapeOp::ReadAlpha => {
                let (motion, data) = reel.read_forward(READ_BUFFER);
                u.used += tape_used(data.len());
                indicator = match motion {
                    Motion::TapeMark => TapeIndicator::EndOfFile,
                    Motion::EndOfMedium => TapeIndicator::EndOfTape,
                    _ if u.used > limit => TapeIndicator::EndOfTape,
                    Motion::RecordError => TapeIndicator::TapeCheck,
                    Motion::Record => TapeIndicator::Off,
                    Motion::Invalid | Motion::LoadPoint => {
                        u.ready = true;
                        return Err(StopKind::IoError);
                    }
                };
                let time = (11.0 + data.len() as f64 * 0.068 / 0.096) as u64;
                if op != TapeOp::ReadCheck && indicator == TapeIndicator::Off {
                    read = Some(data);
                }
                time
            }
            TapeOp::WriteMark | TapeOp::WriteNumeric | TapeOp::WriteAlpha => {
                let chars = match &record {
                    None => {
                        if !u.protect {
                            reel.write_mark();
                        }
                        1
                    }
                    Some(r) => {
                        if !u.protect {
                            reel.write_record(r);
                        }
                        r.len()
                    }
                };
                u.used += tape_used(chars);
                if u.protect {
                    indicator = TapeIndicator::WriteProtected;
                } else if u.used > limit {
                    indicator = TapeIndicator::EndOfTape;
                }
                (11.0 + chars as f64 * 0.068 / 0.096) as u64
            }
            TapeOp::Rewind | TapeOp::Backspace => {
                if reel.at_load_point() {
                    u.ready = true;
                    u.used = 0;
                    return Ok(Done::next(5));
                }
                if op == TapeOp::Rewind {
                    reel.rewind();
                    u.used = 0;
                    364
                } else {
                    let (motion, len) = reel.space_reverse();
                    if !matches!(motion, Motion::Record | Motion::TapeMark) {
                        u.ready = true;
                        return Err(StopKind::IoError);
                    }
                    u.used -= tape_used(len);
                    (38.5 + len as f64 * 0.068 / 0.096) as u64
                }
            }
        };
        u.command = Some(op);
        if let Some(data) = read {
            indicator = if op == TapeOp::ReadNumeric {
                self.numeric_record_to_ias(&data)
            } else {
                self.alpha_record_to_ias(&data)
            };
        }
        self.io.tapes.indicator = indicator;
        let time = if self.config.timing { time } else { 0 };
        self.io.locks.hold(Lock::TapeControl, x.t + HOLD);
        if op.uses_ias() {
            self.io.locks.hold(Lock::Ias, x.t + HOLD);
        }
        self.io.events.schedule(Event {
            at: x.t + time + 1,
            device: DeviceId::Tape,
            unit: unit as u8,
            what: 0,
        });
        Ok(Done::next(5))
    }

    /// The IAS words from the ring to 9059 as a numeric record (validity-checked); the ring
    /// ends at 0.
    fn ias_numeric_record(&mut self) -> Result<Vec<u8>, StopKind> {
        let mut r = self.ias.ring as usize % 60;
        let mut out = Vec::with_capacity((60 - r) * 10);
        loop {
            let w = self.read_checked(9000 + r as u16)?;
            out.extend_from_slice(&numeric_chars(&w, w.is_negative()));
            r = (r + 1) % 60;
            if r == 0 {
                break;
            }
        }
        self.ias.ring = 0;
        Ok(out)
    }

    /// The IAS words from the ring to 9059 as an alphameric record: per block its control word
    /// (word x9), then nine words from the ring, five characters for a word whose control digit
    /// is 8, ten otherwise (SIMH's walk, which crosses blocks when the ring is not at a block
    /// start).
    fn ias_alpha_record(&mut self) -> Result<Vec<u8>, StopKind> {
        let mut r = self.ias.ring as usize % 60;
        let mut out = Vec::new();
        'blocks: loop {
            let ctrl_addr = 9000 + (r / 10 * 10 + 9) as u16;
            let ctrl = self.read_checked(ctrl_addr)?;
            let positive_ctrl = !ctrl.is_negative() || ctrl.is_zero();
            out.extend_from_slice(&numeric_chars(&ctrl, !positive_ctrl));
            for k in 0..9u8 {
                let w = self.read_checked(9000 + r as u16)?;
                if positive_ctrl && ctrl.digit_value(k + 1).unwrap_or(0) == 8 {
                    out.extend_from_slice(&alpha_chars(&w));
                } else {
                    out.extend_from_slice(&numeric_chars(&w, w.is_negative()));
                }
                r = (r + 1) % 60;
                if r == 0 {
                    break 'blocks;
                }
            }
            r = (r + 1) % 60;
            if r == 0 {
                break;
            }
        }
        self.ias.ring = 0;
        Ok(out)
    }

    /// RTN's transfer: the indicator it ends with.
    fn numeric_record_to_ias(&mut self, data: &[u8]) -> TapeIndicator {
        let r = self.ias.ring as usize % 60;
        let expected = (60 - r) * 10;
        if data.len() != expected {
            return if data.len() > expected {
                TapeIndicator::LongRecord
            } else {
                TapeIndicator::ShortRecord
            };
        }
        for chunk in data.chunks(10) {
            let Some(w) = numeric_word(chunk) else {
                return TapeIndicator::BadCharacter;
            };
            let ring = self.ias.ring as usize;
            self.ias.set(ring, w);
            self.ias.ring = ((ring + 1) % 60) as u8;
        }
        TapeIndicator::Off
    }

    /// RTA's transfer (one IAS block from the ring): the indicator it ends with.
    fn alpha_record_to_ias(&mut self, data: &[u8]) -> TapeIndicator {
        if data.len() < 10 + 9 * 5 {
            return TapeIndicator::ShortRecord;
        }
        if data.len() > 10 + 9 * 10 {
            return TapeIndicator::LongRecord;
        }
        let mut at = 0;
        loop {
            let Some(ctrl_chars) = data.get(at..at + 10) else {
                return TapeIndicator::ShortRecord;
            };
            let Some(ctrl) = numeric_word(ctrl_chars) else {
                return TapeIndicator::BadCharacter;
            };
            at += 10;
            let ring = self.ias.ring as usize;
            // The control word goes to the block's word x9 (a −0 as +0).
            let stored = if ctrl.is_zero() { Word::ZERO } else { ctrl };
            self.ias.set(ring / 10 * 10 + 9, stored);
            let positive_ctrl = !ctrl.is_negative();
            for k in 0..9u8 {
                let alpha = positive_ctrl && ctrl.digit_value(k + 1).unwrap_or(0) == 8;
                let n = if alpha { 5 } else { 10 };
                let Some(chars) = data.get(at..at + n) else {
                    return TapeIndicator::ShortRecord;
                };
                let w = if alpha {
                    alpha_word(chars)
                } else {
                    numeric_word(chars)
                };
                let Some(w) = w else {
                    return TapeIndicator::BadCharacter;
                };
                at += n;
                let ring = self.ias.ring as usize;
                self.ias.set(ring, w);
                self.ias.ring = ((ring + 1) % 60) as u8;
                if self.ias.ring == 0 {
                    return TapeIndicator::LongRecord;
                }
            }
            self.ias.ring = (self.ias.ring + 1) % 60;
            if self.ias.ring == 0 && at != data.len() {
                return TapeIndicator::LongRecord;
            }
            if at == data.len() {
                return if self.ias.ring != 0 {
                    TapeIndicator::ShortRecord
                } else {
                    TapeIndicator::Off
                };
            }
        }
    }
}

/// A word as ten characters, the sign over-punched on the last (`negative` chooses − for
/// a zero too).
fn numeric_chars(w: &Word, negative: bool) -> [u8; 10] {
    let mut c = [b'0'; 10];
    for (k, ch) in c.iter_mut().enumerate() {
        *ch = b'0' + w.digit_value(10 - k as u8).unwrap_or(0);
    }
    let d = c[9] - b'0';
    c[9] = match (negative, d) {
        (false, 0) => b'?',
        (false, d) => b'A' + d - 1,
        (true, 0) => b'!',
        (true, d) => b'J' + d - 1,
    };
    c
}

/// Ten characters as a word; `None` for a bad character (the last must carry the sign).
fn numeric_word(c: &[u8]) -> Option<Word> {
    let mut m = 0u64;
    for &ch in &c[..9] {
        if !ch.is_ascii_digit() {
            return None;
        }
        m = m * 10 + (ch - b'0') as u64;
    }
    let (negative, d) = match c[9] {
        b'?' => (false, 0),
        b'A'..=b'I' => (false, c[9] - b'A' + 1),
        b'!' => (true, 0),
        b'J'..=b'R' => (true, c[9] - b'J' + 1),
        _ => return None,
    };
    Word::from_magnitude(negative, m * 10 + d as u64)
}

/// A word as five 650 characters (two digits each, digits 10–9 first); an invalid code as `~`
/// (SIMH).
fn alpha_chars(w: &Word) -> [u8; 5] {
    let mut c = [b' '; 5];
    for (k, ch) in c.iter_mut().enumerate() {
        let hi = w.digit_value(10 - 2 * k as u8).unwrap_or(0);
        let lo = w.digit_value(9 - 2 * k as u8).unwrap_or(0);
        *ch = cards::code650::code_to_char(hi * 10 + lo).map_or(b'~', |c| c as u8);
    }
    c
}

/// Five characters as a word; `None` for a character outside the 650 set. Letters of either
/// case; SIMH reads `~` (what it writes for an invalid code) as code 01.
fn alpha_word(c: &[u8]) -> Option<Word> {
    let mut m = 0u64;
    for &ch in c {
        let code = match ch {
            b'~' => 1,
            _ => cards::code650::char_to_code((ch as char).to_ascii_uppercase())?,
        };
        m = m * 100 + code as u64;
    }
    Word::from_magnitude(false, m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn numeric_words_carry_the_sign_on_the_last_character() {
        assert_eq!(&numeric_chars(&w("0000000000"), false), b"000000000?");
        assert_eq!(&numeric_chars(&w("1234567891"), false), b"123456789A");
        assert_eq!(&numeric_chars(&w("-1234567899"), true), b"123456789R");
        assert_eq!(&numeric_chars(&Word::MINUS_ZERO, true), b"000000000!");
        for s in [
            "000000000?",
            "123456789A",
            "999999999I",
            "000000000!",
            "000000001J",
        ] {
            let word = numeric_word(s.as_bytes()).unwrap();
            assert_eq!(&numeric_chars(&word, word.is_negative()), s.as_bytes());
        }
        assert_eq!(numeric_word(b"0000000000"), None); // no sign
        assert_eq!(numeric_word(b"00000000x?"), None);
        assert_eq!(numeric_word(b"000000000a"), None); // SIMH: upper case only
    }

    #[test]
    fn alphabetic_words_are_five_characters() {
        let word = w("6162636465"); // ABCDE
        assert_eq!(&alpha_chars(&word), b"ABCDE");
        assert_eq!(alpha_word(b"abcde"), Some(word));
        assert_eq!(alpha_word(b"A-1 ."), Some(w("6130910018")));
        assert_eq!(&alpha_chars(&w("0102030405")), b"~~~~~");
        assert_eq!(&alpha_chars(&w("1")), b"    ~");
        assert_eq!(alpha_word(b"~    "), Some(w("0100000000")));
        assert_eq!(alpha_word(b"A@   "), None);
    }
}
