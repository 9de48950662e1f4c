//! The FDS wiring (MACHINE.md §5.4).

use super::{PunchOut, ReadOut};
use crate::card::Card;
use biquinary::Word;

/// Read one card.
pub fn read(card: &Card) -> ReadOut {
    super::eightword::read(card)
}

/// Punch one card.
pub fn punch(words: &[Word; 10]) -> PunchOut {
    super::eightword::punch(words)
}
