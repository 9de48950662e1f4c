//! Human descriptions of cards for `ibm650 deck list`.

use crate::card::Card;
use crate::wiring::{read_card, Wiring};

/// A description of one card under a wiring: its number, the 80 columns, the words read and,
/// for a load card, the decoded load-card fields.
pub fn describe_card(index: usize, card: &Card, wiring: Wiring) -> String {
    let r = read_card(wiring, card);
    let mut s = format!("card {index}: |{:<80}|\n", card.to_text());
    s.push_str(&format!(
        "  {} read{}:",
        wiring,
        if r.load_card { " (load card)" } else { "" }
    ));
    for (i, w) in r.words.iter().enumerate() {
        s.push_str(&format!(" w{}={}", i + 1, w));
    }
    s
}
