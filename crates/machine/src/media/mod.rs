//! # Media: tape reels and disk packs as values
//!
//! The 652's media as the reference simulator stores them, parsed from and serialised to bytes
//! (the machine does no file I/O; `jobs` reads and writes the files):
//!
//! * [`TapeImage`] — a SIMH `.tap` tape image (records framed by 32-bit lengths, tape marks);
//! * [`DiskImage`] — a 355 RAMAC unit's SIMH file (100 disks × 100 tracks × 60 words × 12 bytes).
//!
//! A malformed image (a truncated or foreign `.tap`, a disk file of the wrong size) is a
//! [`MediaError`] giving the byte position and what is wrong, never a panic.

mod disk;
pub(crate) mod tap;

pub use disk::{DiskImage, DISK_IMAGE_BYTES};
pub use tap::{TapeImage, TapeRecord};

/// A malformed medium: where (byte offset in the image) and what is wrong.
#[derive(Clone, PartialEq, Eq, Debug, thiserror::Error)]
#[error("byte {offset}: {message}")]
pub struct MediaError {
    /// Byte offset in the image where the problem is.
    pub offset: u64,
    /// What is wrong.
    pub message: String,
}
