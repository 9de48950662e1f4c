//! A 355 RAMAC unit's disk file as the reference simulator keeps it, as a value.
//!
//! The file holds 100 disks × 100 tracks × 60 words, 12 bytes per word: ten digit characters,
//! a sign character (`+` or `-`), and a filler byte that is never written by the 650 (blank, or
//! a carriage return after every sixth word so that a text editor can show the file). Reading a
//! word takes each non-digit character as 0 and the word as negative when its sign character is
//! `-` (so a blank word reads as +0). 7,200,000 bytes in all.
//!
//! A missing file is created empty (0 bytes) when the unit is attached, and filled with blanks
//! (the carriage returns included) at the first seek, read or write — as SIMH does, so an unused
//! unit leaves an empty file. A file of any other size is refused ([`DiskImage::from_bytes`]).

use super::MediaError;
use biquinary::Word;

/// Bytes per word.
const WORD_BYTES: usize = 12;
/// Bytes per disk (100 tracks of 60 words).
const DISK_BYTES: usize = WORD_BYTES * 60 * 100;
/// The size of a RAMAC unit's file.
pub const DISK_IMAGE_BYTES: usize = DISK_BYTES * 100;

/// A RAMAC unit's disk file: empty (never used) or the 7,200,000 bytes.
#[derive(Clone, PartialEq, Eq, Default)]
pub struct DiskImage {
    bytes: Vec<u8>,
}

impl std::fmt::Debug for DiskImage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "DiskImage({} bytes)", self.bytes.len())
    }
}

impl DiskImage {
    /// An empty file (a unit never used).
    pub fn new() -> DiskImage {
        DiskImage::default()
    }

    /// A file's contents: empty or exactly 7,200,000 bytes.
    pub fn from_bytes(bytes: Vec<u8>) -> Result<DiskImage, MediaError> {
        if !bytes.is_empty() && bytes.len() != DISK_IMAGE_BYTES {
            return Err(MediaError {
                offset: bytes.len().min(DISK_IMAGE_BYTES) as u64,
                message: format!(
                    "a RAMAC disk file is 7200000 bytes (or empty), this one is {} bytes",
                    bytes.len()
                ),
            });
        }
        Ok(DiskImage { bytes })
    }

    /// The file's bytes.
    pub fn as_bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The file's bytes, consuming the image.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }

    /// True while the file is empty (never used).
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    /// Fill an empty file with blank disks (at the first operation).
    pub(crate) fn initialise(&mut self) {
        if !self.bytes.is_empty() {
            return;
        }
        let mut disk = vec![b' '; DISK_BYTES];
        // A carriage return after every sixth word, but not after the disk's last one (SIMH).
        for i in 1..1000 {
            disk[i * WORD_BYTES * 6 - 1] = b'\r';
        }
        self.bytes.reserve_exact(DISK_IMAGE_BYTES);
        for _ in 0..100 {
            self.bytes.extend_from_slice(&disk);
        }
    }

    fn at(disk: u8, track: u8, word: usize) -> usize {
        disk as usize * DISK_BYTES + (track as usize * 60 + word) * WORD_BYTES
    }

    /// The 60 words of a track (the file must be initialised).
    pub(crate) fn read_track(&self, disk: u8, track: u8) -> [Word; 60] {
        let mut out = [Word::ZERO; 60];
        for (i, w) in out.iter_mut().enumerate() {
            let b = &self.bytes[Self::at(disk, track, i)..][..WORD_BYTES];
            let m = b[..10].iter().fold(0u64, |m, &c| {
                m * 10
                    + if c.is_ascii_digit() {
                        (c - b'0') as u64
                    } else {
                        0
                    }
            });
            *w = Word::from_magnitude(b[10] == b'-', m).unwrap_or(Word::ZERO);
        }
        out
    }

    /// Write 60 words to a track (the file must be initialised); the filler bytes are kept. A
    /// digit that is not a valid bi-quinary code is written as 0.
    pub(crate) fn write_track(&mut self, disk: u8, track: u8, words: &[Word; 60]) {
        for (i, w) in words.iter().enumerate() {
            let b = &mut self.bytes[Self::at(disk, track, i)..][..WORD_BYTES];
            for (k, c) in b[..10].iter_mut().enumerate() {
                *c = b'0' + w.digit_value(10 - k as u8).unwrap_or(0);
            }
            b[10] = if w.is_negative() { b'-' } else { b'+' };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blank_file_layout_and_word_round_trip() {
        let mut d = DiskImage::new();
        assert!(d.is_empty());
        d.initialise();
        let b = d.as_bytes();
        assert_eq!(b.len(), DISK_IMAGE_BYTES);
        assert_eq!(b[71], b'\r');
        assert_eq!(b[70], b' ');
        assert_eq!(b[DISK_BYTES - 1], b' ');
        assert_eq!(b[DISK_BYTES - 73], b'\r');
        assert_eq!(b.iter().filter(|&&c| c == b'\r').count(), 999 * 100);
        assert_eq!(d.read_track(5, 7), [Word::ZERO; 60]);
        let mut words = [Word::ZERO; 60];
        words[0] = "1234567890-".parse().unwrap();
        words[5] = Word::MINUS_ZERO;
        words[59] = "0000000042+".parse().unwrap();
        d.write_track(99, 99, &words);
        assert_eq!(d.read_track(99, 99), words);
        let at = DiskImage::at(99, 99, 0);
        assert_eq!(&d.as_bytes()[at..at + 12], b"1234567890- ");
        assert_eq!(&d.as_bytes()[at + 60..at + 72], b"0000000000-\r");
        let back = DiskImage::from_bytes(d.as_bytes().to_vec()).unwrap();
        assert_eq!(back, d);
    }

    #[test]
    fn wrong_size_is_refused_with_the_size() {
        let e = DiskImage::from_bytes(vec![b' '; 1000]).unwrap_err();
        assert!(e.message.contains("1000 bytes"), "{e}");
        assert!(DiskImage::from_bytes(Vec::new()).unwrap().is_empty());
    }

    #[test]
    fn foreign_characters_read_as_zero_digits() {
        let mut d = DiskImage::new();
        d.initialise();
        let at = DiskImage::at(0, 0, 1);
        d.bytes[at..at + 11].copy_from_slice(b"12x4 67890-");
        assert_eq!(d.read_track(0, 0)[1], "1204067890-".parse().unwrap());
    }
}
