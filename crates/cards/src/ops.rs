//! SIMH `CARDDECK` deck operations (MACHINE.md §5.6) and SOAP-style 1-word load cards for
//! writing a drum image as a load deck.

use crate::card::Card;
use crate::deck::Deck;
use crate::wiring::eightword::{word_text, Zone};
use biquinary::Word;

/// `carddeck join f1 f2 … AS f`: the decks one after the other.
pub fn join(decks: &[Deck]) -> Deck {
    Deck {
        cards: decks.iter().flat_map(|d| d.cards.iter().copied()).collect(),
    }
}

/// `carddeck split n`: the first n cards and the rest; a negative n puts the last |n| cards in
/// the second deck. Counts beyond the deck are clamped.
pub fn split_count(deck: &Deck, n: i64) -> (Deck, Deck) {
    let len = deck.cards.len();
    let at = if n >= 0 {
        (n as u64).min(len as u64) as usize
    } else {
        len.saturating_sub(n.unsigned_abs().min(len as u64) as usize)
    };
    let (a, b) = deck.cards.split_at(at);
    (Deck { cards: a.to_vec() }, Deck { cards: b.to_vec() })
}

/// Split by a predicate: (cards failing it, cards matching it), order kept.
fn split_by(deck: &Deck, moved: impl Fn(&Card) -> bool) -> (Deck, Deck) {
    let (b, a): (Vec<Card>, Vec<Card>) = deck.cards.iter().partition(|c| moved(c));
    (Deck { cards: a }, Deck { cards: b })
}

/// True for a 5-words-per-card load card: columns 1–2 `01` and columns 11–16 punched, or six
/// 8s in columns 1–6 (SuperSoap).
pub fn is_5cd_card(card: &Card) -> bool {
    let text: String = (1..=16).map(|c| card.char_at(c)).collect();
    let punched = (11..=16).all(|c| card.column(c).is_some_and(|h| h != 0));
    (text.starts_with("01") && punched) || text.starts_with("888888")
}

/// True for an availability card: a 12-punch on each of columns 10, 20, …, 80.
pub fn is_pat_card(card: &Card) -> bool {
    (1..=8).all(|k| crate::wiring::numeric_column(card, 10 * k).y)
}

/// `carddeck split 5CD`: (the rest, the 5-words-per-card cards).
pub fn split_5cd(deck: &Deck) -> (Deck, Deck) {
    split_by(deck, is_5cd_card)
}

/// `carddeck split PAT`: (the rest, the availability cards).
pub fn split_pat(deck: &Deck) -> (Deck, Deck) {
    split_by(deck, is_pat_card)
}

/// A SOAP-style 1-word load card storing `word` at drum `address` (MACHINE.md §5.3): word 1
/// `69 1954 1953` (LDD 1954 → 1953) 12-punched, word 2 the card number, word 3 `24 aaaa 8000`
/// (STD aaaa → 8000) 12-punched, word 4 the data word, 12-punched on its units digit (11 if
/// negative). Addresses 8000–8007 use `69 1954 8000`, loading the distributor only.
pub fn load_card_for_word(address: u16, word: Word, card_number: u32) -> Card {
    let mut card = Card::BLANK;
    let head = if (8000..8010).contains(&address) {
        "6I1954800?"
    } else {
        "6I1954195C"
    };
    card.put_text(1, head);
    card.put_text(17, &format!("{:04}", card_number % 10_000));
    card.put_text(21, &format!("24{:04}800?", address % 10_000));
    let zone = if word.is_negative() { Zone::X } else { Zone::Y };
    card.put_text(31, &word_text(&word, zone));
    card
}
