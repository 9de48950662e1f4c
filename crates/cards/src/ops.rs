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

/// `carddeck print`: each column's panel character ([`crate::code026::panel_char`]) upper
/// case, `?` and `!` (12-0, 11-0) shown as `0`, characters outside the 650 set as blanks — except
/// `~` (a punch without a character), which the reference prints as it is — then trailing
/// blanks trimmed (the caller ends the line with CR LF).
pub fn print_card(card: &Card) -> String {
    let line: String = card
        .columns
        .iter()
        .map(
            |&h| match crate::code026::panel_char(h).to_ascii_uppercase() {
                '?' | '!' => '0',
                '~' => '~',
                c if crate::char_to_code(c).is_some() => c,
                _ => ' ',
            },
        )
        .collect();
    line.trim_end().to_string()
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wiring::{read_card, Wiring};

    fn deck(lines: &[&str]) -> Deck {
        Deck {
            cards: lines.iter().map(|l| Card::from_text(l)).collect(),
        }
    }

    fn texts(d: &Deck) -> Vec<String> {
        d.cards.iter().map(Card::to_text).collect()
    }

    #[test]
    fn join_and_split_count() {
        let d = join(&[deck(&["1", "2"]), deck(&[]), deck(&["3"])]);
        assert_eq!(texts(&d), ["1", "2", "3"]);
        let (a, b) = split_count(&d, 1);
        assert_eq!(
            (texts(&a), texts(&b)),
            (vec!["1".into()], vec!["2".into(), "3".into()])
        );
        let (a, b) = split_count(&d, -1);
        assert_eq!((a.len(), texts(&b)), (2, vec!["3".to_string()]));
        assert_eq!(split_count(&d, 10).1.len(), 0);
        assert_eq!(split_count(&d, -10).0.len(), 0);
        assert_eq!(split_count(&d, 0).0.len(), 0);
    }

    #[test]
    fn split_5cd_and_pat() {
        let pat =
            "000000045?000111111A000500095?111111111A001000145?111111111A001500195?111111111A";
        let five = "01234567890000010203";
        let d = deck(&["0?0000800?      0001", pat, five, "8888880001", "01"]);
        let (rest, moved) = split_5cd(&d);
        assert_eq!(texts(&moved), [five, "8888880001"]);
        assert_eq!(rest.len(), 3);
        let (rest, moved) = split_pat(&d);
        assert_eq!(texts(&moved), [pat]);
        assert_eq!(rest.len(), 4);
    }

    #[test]
    fn carddeck_print() {
        let c = Card::from_text("0?0000800?  abc;#@ !x");
        assert_eq!(print_card(&c), "0000008000  ABC  - 0X");
    }

    #[test]
    fn load_cards_reload_the_word() {
        let cases = [
            (4u16, "6000070011"),
            (50, "-6"),
            (100, "-0"),
            (1999, "9999999999"),
            (0, "0"),
        ];
        for (i, (addr, w)) in cases.into_iter().enumerate() {
            let word: Word = w.parse().unwrap();
            let card = load_card_for_word(addr, word, i as u32 + 1);
            let r = read_card(Wiring::EightWord, &card);
            assert!(r.load_card);
            assert_eq!(r.words[0], "6919541953".parse().unwrap());
            assert_eq!(r.words[1], Word::from_i64(i as i64 + 1).unwrap());
            assert_eq!(r.words[2], Word::instruction(24, addr, 8000));
            assert_eq!(r.words[3], word, "{w}");
            assert_eq!(r.words[3].is_minus_zero(), word.is_minus_zero());
        }
        let card = load_card_for_word(4, "6000070011".parse().unwrap(), 16);
        assert_eq!(card.to_text(), "6I1954195C      0016240004800?600007001A");
        let card = load_card_for_word(8001, "7".parse().unwrap(), 10016);
        assert_eq!(card.to_text(), "6I1954800?      0016248001800?000000000G");
    }
}
