//! `--dump-drum`: punch the drum as a load deck that reloads to the same state.
//!
//! One SOAP-style 1-word load card per drum word ([`cards::load_card_for_word`]), in address
//! order, zero words included (so loading the deck gives the same drum whatever was there
//! before). Load it with the 8WORD rule through the console: `storage_entry = "7019519999"`,
//! `start = 8000`; the load ends with a hopper-empty stop at 8000.
//!
//! The read band 1951–1960 is not punched: every card read overwrites those ten words (the load
//! program itself runs there), so no load deck can restore them. Words 1951–1960 after a reload
//! hold the last card read.

use crate::error::JobError;
use cards::Deck;
use machine::Machine;
use std::path::{Path, PathBuf};

/// The read band that the load cards pass through (not punched).
pub const READ_BAND: std::ops::RangeInclusive<u16> = 1951..=1960;

/// The load deck for the machine's drum.
pub fn drum_deck(m: &Machine) -> Deck {
    let size = m.config().drum.words();
    let mut cards = Vec::with_capacity(size as usize);
    for addr in (0..size).filter(|a| !READ_BAND.contains(a)) {
        let w = m.read(addr).unwrap_or_default();
        let number = cards.len() as u32 + 1;
        cards.push(cards::load_card_for_word(addr, w, number));
    }
    Deck { cards }
}

/// Write the drum deck to `path` (atomically); returns the path.
pub fn dump_drum(m: &Machine, path: &Path) -> Result<PathBuf, JobError> {
    outputs::write(path, drum_deck(m).to_text().as_bytes())?;
    Ok(path.to_path_buf())
}
