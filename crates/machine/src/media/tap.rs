//! SIMH's standard `.tap` tape image, as a value: the image's bytes and the reel's position.
//!
//! Format (SIMH `sim_tape.c`, standard format): a sequence of objects, each starting with a
//! 32-bit little-endian marker. 0 is a tape mark; 0xFFFFFFFF marks the end of the medium (what
//! follows is never read); 0xFFFFFFFE is an erase gap (skipped). Any other value is a data
//! record: bits 0–30 give its length L in bytes (bit 31 flags a record written with an error),
//! followed by the L data bytes, one pad byte when L is odd, and the same marker again.
//!
//! Motion follows SIMH's: reading goes forward one object; writing writes at the current position
//! *without* truncating what lies beyond it (as SIMH writes into the file); a backspace goes back
//! over one object; after a read that found the end of the medium (or a record too long for the
//! buffer) the position is "not updated", and the next backspace only clears that state. The
//! logical end of the medium is where the scan of the image at mount time stopped, moved on by
//! writes past it.
//!
//! [`TapeImage::from_bytes`] checks the whole image first: a truncated record, a record whose two
//! length markers disagree (a foreign file), stray bytes at the end or a half-gap marker are a
//! [`MediaError`] at the byte where they start. (SIMH only prints a warning and stops reading
//! there; we refuse to mount it, so nothing is read or written on a broken image.)

use super::MediaError;

const TAPE_MARK: u32 = 0;
const END_OF_MEDIUM: u32 = 0xFFFF_FFFF;
const GAP: u32 = 0xFFFF_FFFE;
const HALF_GAP: u32 = 0xFFFE_FFFF;
const ERROR_FLAG: u32 = 0x8000_0000;
/// SIMH's largest record (24-bit lengths).
const MAX_LENGTH: u32 = 0x00FF_FFFF;

/// One object on a tape.
#[derive(Clone, PartialEq, Eq, Debug)]
pub enum TapeRecord {
    /// A data record (`error`: written with the error flag; reads as a tape check).
    Data {
        /// The record's characters.
        bytes: Vec<u8>,
        /// The SIMH error flag.
        error: bool,
    },
    /// A tape mark (end of file).
    Mark,
}

/// What a tape motion met (the SIMH statuses a 650 can meet).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Motion {
    /// A data record.
    Record,
    /// A tape mark.
    TapeMark,
    /// The end of the recorded medium.
    EndOfMedium,
    /// A data record flagged with an error.
    RecordError,
    /// A record longer than the reading buffer, or a broken record (after an overwrite).
    Invalid,
    /// Backspacing at the load point.
    LoadPoint,
}

/// A mounted (or mountable) tape reel: the SIMH `.tap` bytes and the position.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct TapeImage {
    bytes: Vec<u8>,
    /// Byte position of the read/write head.
    pos: usize,
    /// Logical end of the medium (SIMH `tape_eom`; 0 = not known, read to the end of the bytes).
    eom: usize,
    /// "Position not updated" by the last read (SIMH `PNU`).
    pnu: bool,
}

fn marker_at(bytes: &[u8], at: usize) -> Option<u32> {
    let b = bytes.get(at..at.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

const fn padded(len: usize) -> usize {
    (len + 1) & !1
}

impl TapeImage {
    /// A new, blank reel (SIMH `attach -n`: an empty file).
    pub fn new() -> TapeImage {
        TapeImage::default()
    }

    /// Check and mount an image; positioned at the load point.
    pub fn from_bytes(bytes: Vec<u8>) -> Result<TapeImage, MediaError> {
        let eom = scan(&bytes)?;
        Ok(TapeImage {
            bytes,
            pos: 0,
            eom,
            pnu: false,
        })
    }

    /// An image holding `records` (each record framed as SIMH writes it, odd lengths padded with
    /// a zero byte).
    pub fn from_records(records: &[TapeRecord]) -> TapeImage {
        let mut t = TapeImage::new();
        for r in records {
            match r {
                TapeRecord::Mark => t.write_mark(),
                // A record of no characters is not written (SIMH writes nothing).
                TapeRecord::Data { bytes, .. } if bytes.is_empty() => {}
                TapeRecord::Data { bytes, error } => t.write_framed(bytes, *error),
            }
        }
        t.rewind();
        t
    }

    /// The records from the load point to the logical end of the medium.
    pub fn records(&self) -> Vec<TapeRecord> {
        let mut t = self.clone();
        t.rewind();
        let mut out = Vec::new();
        loop {
            match t.read_forward(usize::MAX) {
                (Motion::Record, data) => out.push(TapeRecord::Data {
                    bytes: data,
                    error: false,
                }),
                (Motion::RecordError, data) => out.push(TapeRecord::Data {
                    bytes: data,
                    error: true,
                }),
                (Motion::TapeMark, _) => out.push(TapeRecord::Mark),
                _ => return out,
            }
        }
    }

    /// The image's bytes (what the file holds).
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The image's bytes, consuming the reel.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }

    /// The head's byte position.
    pub fn position(&self) -> u64 {
        self.pos as u64
    }

    /// True at the load point.
    pub(crate) fn at_load_point(&self) -> bool {
        self.pos == 0
    }

    /// Rewind to the load point.
    pub(crate) fn rewind(&mut self) {
        self.pos = 0;
        self.pnu = false;
    }

    /// Read the next object forward. A data record (or a record flagged with an error) gives
    /// its bytes; a record longer than `max` is `Invalid` and leaves the position unchanged.
    pub(crate) fn read_forward(&mut self, max: usize) -> (Motion, Vec<u8>) {
        self.pnu = false;
        let start = self.pos;
        if self.eom > 0 && self.pos >= self.eom {
            self.pnu = true;
            return (Motion::EndOfMedium, Vec::new());
        }
        let mut first = true;
        loop {
            let Some(m) = marker_at(&self.bytes, self.pos) else {
                if first {
                    self.pnu = true;
                    self.eom = self.pos;
                }
                return (Motion::EndOfMedium, Vec::new());
            };
            if m == END_OF_MEDIUM {
                if first {
                    self.pnu = true;
                    self.eom = self.pos;
                }
                return (Motion::EndOfMedium, Vec::new());
            }
            first = false;
            self.pos += 4;
            match m {
                TAPE_MARK => return (Motion::TapeMark, Vec::new()),
                GAP => continue,
                HALF_GAP => {
                    self.pos -= 2;
                    continue;
                }
                _ => {}
            }
            let len = (m & !ERROR_FLAG) as usize;
            let data = self.pos;
            let end = data + padded(len);
            if marker_at(&self.bytes, end) != Some(m) {
                self.pos = start;
                self.pnu = true;
                return (Motion::Invalid, Vec::new());
            }
            if len > max {
                self.pos = start;
                self.pnu = true;
                return (Motion::Invalid, Vec::new());
            }
            self.pos = end + 4;
            let bytes = self.bytes[data..data + len].to_vec();
            let motion = if m & ERROR_FLAG != 0 {
                Motion::RecordError
            } else {
                Motion::Record
            };
            return (motion, bytes);
        }
    }

    /// Write a data record at the position (over whatever is there; the image grows at its end).
    pub(crate) fn write_record(&mut self, data: &[u8]) {
        if !data.is_empty() {
            self.write_framed(data, false);
        }
    }

    /// Write a tape mark at the position.
    pub(crate) fn write_mark(&mut self) {
        self.pnu = false;
        self.put(&TAPE_MARK.to_le_bytes());
    }

    fn write_framed(&mut self, data: &[u8], error: bool) {
        self.pnu = false;
        let m = (data.len() as u32).min(MAX_LENGTH) | if error { ERROR_FLAG } else { 0 };
        let mut framed = Vec::with_capacity(padded(data.len()) + 8);
        framed.extend_from_slice(&m.to_le_bytes());
        framed.extend_from_slice(data);
        if data.len() % 2 == 1 {
            framed.push(0);
        }
        framed.extend_from_slice(&m.to_le_bytes());
        self.put(&framed);
    }

    fn put(&mut self, b: &[u8]) {
        let end = self.pos + b.len();
        if self.bytes.len() < end {
            self.bytes.resize(end, 0);
        }
        self.bytes[self.pos..end].copy_from_slice(b);
        self.pos = end;
        self.eom = self.eom.max(end);
    }

    /// Backspace over one object: the record's length (0 for a tape mark or when only the
    /// "position not updated" state of a failed read was cleared).
    pub(crate) fn space_reverse(&mut self) -> (Motion, usize) {
        if self.pnu {
            self.pnu = false;
            return (Motion::Record, 0);
        }
        loop {
            if self.pos < 4 {
                return (Motion::LoadPoint, 0);
            }
            let Some(m) = marker_at(&self.bytes, self.pos - 4) else {
                return (Motion::Invalid, 0);
            };
            self.pos -= 4;
            match m {
                TAPE_MARK => return (Motion::TapeMark, 0),
                GAP => continue,
                _ if m == END_OF_MEDIUM || (m & !0x80FF) == 0xFFFF_0000 => {
                    self.pos += 2;
                    continue;
                }
                _ => {}
            }
            let len = (m & !ERROR_FLAG) as usize;
            match self.pos.checked_sub(4 + padded(len)) {
                Some(p) => {
                    self.pos = p;
                    return (Motion::Record, len);
                }
                None => return (Motion::Invalid, 0),
            }
        }
    }
}

/// Check a whole image; the logical end of the medium (where reading stops).
fn scan(bytes: &[u8]) -> Result<usize, MediaError> {
    let err = |offset: usize, message: String| MediaError {
        offset: offset as u64,
        message,
    };
    let mut pos = 0;
    loop {
        let rest = bytes.len() - pos;
        if rest == 0 {
            return Ok(pos);
        }
        let Some(m) = marker_at(bytes, pos) else {
            return Err(err(
                pos,
                format!("{rest} stray byte(s) at the end, too few for a record length (truncated image?)"),
            ));
        };
        match m {
            END_OF_MEDIUM => return Ok(pos),
            TAPE_MARK | GAP => {
                pos += 4;
                continue;
            }
            HALF_GAP => {
                return Err(err(
                    pos,
                    "half-gap marker 0xFFFEFFFF: erased tape is not supported".into(),
                ))
            }
            _ => {}
        }
        let len = m & !ERROR_FLAG;
        if len > MAX_LENGTH {
            return Err(err(
                pos,
                format!(
                    "record length {len} is more than a SIMH tape record can hold (16777215): not a SIMH .tap image?"
                ),
            ));
        }
        let need = 8 + padded(len as usize);
        if need > rest {
            return Err(err(
                pos,
                format!(
                    "record of {len} bytes, but only {} bytes follow its length (truncated image?)",
                    rest - 4
                ),
            ));
        }
        let trailer = marker_at(bytes, pos + 4 + padded(len as usize)).unwrap_or(!m);
        if trailer != m {
            return Err(err(
                pos,
                format!(
                    "record length {len} at its start but {} at its end: not a SIMH .tap image?",
                    trailer & !ERROR_FLAG
                ),
            ));
        }
        pos += need;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data(s: &str) -> TapeRecord {
        TapeRecord::Data {
            bytes: s.as_bytes().to_vec(),
            error: false,
        }
    }

    #[test]
    fn records_round_trip_through_bytes() {
        let recs = vec![data("0123456789"), TapeRecord::Mark, data("ABC"), data("")];
        let t = TapeImage::from_records(&recs);
        // "ABC" is padded to 4 bytes; the empty record is not written (SIMH writes nothing).
        assert_eq!(t.as_bytes().len(), (4 + 10 + 4) + 4 + (4 + 4 + 4));
        let back = TapeImage::from_bytes(t.as_bytes().to_vec()).unwrap();
        assert_eq!(back.records(), recs[..3].to_vec());
        assert_eq!(back, t);
        assert_eq!(TapeImage::from_bytes(Vec::new()).unwrap(), TapeImage::new());
    }

    #[test]
    fn forward_reads_marks_and_end_of_medium() {
        let mut t = TapeImage::from_records(&[data("AB"), TapeRecord::Mark]);
        assert_eq!(t.read_forward(1024), (Motion::Record, b"AB".to_vec()));
        assert_eq!(t.read_forward(1024).0, Motion::TapeMark);
        let p = t.position();
        assert_eq!(t.read_forward(1024).0, Motion::EndOfMedium);
        assert_eq!(t.position(), p);
        // The backspace after a failed read only clears "position not updated".
        assert_eq!(t.space_reverse(), (Motion::Record, 0));
        assert_eq!(t.position(), p);
        assert_eq!(t.space_reverse(), (Motion::TapeMark, 0));
        assert_eq!(t.space_reverse(), (Motion::Record, 2));
        assert!(t.at_load_point());
        assert_eq!(t.space_reverse().0, Motion::LoadPoint);
    }

    #[test]
    fn a_record_longer_than_the_buffer_is_invalid_and_does_not_move() {
        let mut t = TapeImage::from_records(&[data(&"9".repeat(2000))]);
        assert_eq!(t.read_forward(1024).0, Motion::Invalid);
        assert!(t.at_load_point());
    }

    #[test]
    fn writing_overwrites_in_place_without_truncating() {
        let mut t = TapeImage::from_records(&[data("0000000000"), data("1111111111")]);
        t.write_record(b"2222222222");
        let recs = t.records();
        assert_eq!(recs, vec![data("2222222222"), data("1111111111")]);
        t.rewind();
        t.write_mark();
        // The first record's header is now a tape mark; its data and trailer are left over.
        let mut r = t.clone();
        r.rewind();
        assert_eq!(r.read_forward(1024).0, Motion::TapeMark);
        assert_eq!(r.read_forward(1024).0, Motion::Invalid);
    }

    #[test]
    fn error_flag_and_gaps() {
        let mut b = Vec::new();
        b.extend_from_slice(&GAP.to_le_bytes());
        let m = 2u32 | ERROR_FLAG;
        b.extend_from_slice(&m.to_le_bytes());
        b.extend_from_slice(b"XY");
        b.extend_from_slice(&m.to_le_bytes());
        b.extend_from_slice(&END_OF_MEDIUM.to_le_bytes());
        b.extend_from_slice(b"ignored after the end of medium");
        let mut t = TapeImage::from_bytes(b).unwrap();
        assert_eq!(t.read_forward(1024), (Motion::RecordError, b"XY".to_vec()));
        assert_eq!(t.read_forward(1024).0, Motion::EndOfMedium);
    }

    #[test]
    fn bad_images_name_the_byte() {
        let good = TapeImage::from_records(&[data("0123456789"), data("abcd")]).into_bytes();
        let mut truncated = good.clone();
        truncated.truncate(good.len() - 3);
        let e = TapeImage::from_bytes(truncated).unwrap_err();
        assert_eq!(e.offset, 18);
        assert!(e.message.contains("truncated"), "{e}");
        let mut stray = good.clone();
        stray.extend_from_slice(&[1, 2]);
        let e = TapeImage::from_bytes(stray).unwrap_err();
        assert_eq!(e.offset, good.len() as u64);
        let foreign = b"this is a text file, not a tape\n".to_vec();
        let e = TapeImage::from_bytes(foreign).unwrap_err();
        assert_eq!(e.offset, 0);
        assert!(e.message.contains("not a SIMH .tap"), "{e}");
        let mut mismatch = good.clone();
        mismatch[14] = 9; // the first record's trailing length
        let e = TapeImage::from_bytes(mismatch).unwrap_err();
        assert_eq!(e.offset, 0);
        assert!(e
            .to_string()
            .starts_with("byte 0: record length 10 at its start but 9"));
        let mut half = Vec::new();
        half.extend_from_slice(&HALF_GAP.to_le_bytes());
        assert!(TapeImage::from_bytes(half).is_err());
    }
}
