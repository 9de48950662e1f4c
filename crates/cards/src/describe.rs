//! Human descriptions of cards for `ibm650 deck list`: the card number, its 80 columns, the
//! words the reader delivers under a wiring and, for a load card, what its words do.

use crate::card::Card;
use crate::wiring::{read_card, Wiring};
use biquinary::Word;

/// A description of one card (`index` is shown as given, conventionally 1-based): a header
/// line with the card text, a line with the words read, and for load cards a decoding of the
/// SOAP-style 1-word load card fields or of the instructions the card holds.
pub fn describe_card(index: usize, card: &Card, wiring: Wiring) -> String {
    let r = read_card(wiring, card);
    let mut s = format!("card {index} |{:<80}|\n", card.to_text());
    s.push_str(&format!(
        "  {wiring}{}:",
        if r.load_card { " load card" } else { "" }
    ));
    for (i, w) in r.words.iter().enumerate() {
        s.push_str(&format!(" w{}={}", i + 1, w));
    }
    if r.load_card {
        s.push('\n');
        s.push_str(&describe_load(&r.words));
    }
    s
}

/// `op DDDD IIII` of a word.
fn instruction(w: &Word) -> (u64, u64, u64) {
    (
        crate::field(w, 10, 9),
        crate::field(w, 8, 5),
        crate::field(w, 4, 1),
    )
}

fn describe_load(words: &[Word; 10]) -> String {
    let (op1, d1, i1) = instruction(&words[0]);
    let (op3, d3, i3) = instruction(&words[2]);
    let number = crate::field(&words[1], 4, 1);
    match (op1, d1, i1) {
        (69, 1954, 1953) if op3 == 24 => format!(
            "  1-word load card {number:04}: store {} at {d3:04} (STD {d3:04} {i3:04})",
            words[3]
        ),
        (69, 1954, 8000) => format!(
            "  1-word load card {number:04}: load {} into the distributor",
            words[3]
        ),
        (0, 0, 8000) => format!("  no-op load card {number:04} (NOP 0000 8000)"),
        (op, d, i) => format!("  load card: first instruction {op:02} {d:04} {i:04}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_word_load_card() {
        let c = Card::from_text("6I1954195C      0016240004800?600007001A  setx rauone");
        let d = describe_card(16, &c, Wiring::EightWord);
        assert!(d.starts_with("card 16 |6I1954195C      0016"), "{d}");
        assert!(
            d.contains("8word load card: w1=6919541953+ w2=0000000016+"),
            "{d}"
        );
        assert!(
            d.ends_with("1-word load card 0016: store 6000070011+ at 0004 (STD 0004 8000)"),
            "{d}"
        );
        let c = Card::from_text("0?0000800?      0001                    1");
        assert!(
            describe_card(1, &c, Wiring::Soap).ends_with("no-op load card 0001 (NOP 0000 8000)")
        );
        let c = Card::from_text("6I1954800?      0002240000800?000000012?");
        assert!(
            describe_card(2, &c, Wiring::Soap).ends_with("load 0000000120+ into the distributor")
        );
    }

    #[test]
    fn plain_card() {
        let c = Card::from_text("  setx");
        let d = describe_card(3, &c, Wiring::Soap);
        assert_eq!(d.lines().count(), 2);
        assert!(d.contains("  soap: w1="));
    }
}
