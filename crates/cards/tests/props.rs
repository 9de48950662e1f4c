//! Property tests: any card survives its text form, 8WORD punch/read is lossless for words 1–8,
//! column-binary decks round-trip.

use biquinary::Word;
use cards::{punch_card, read_card, Card, Deck, Wiring};
use proptest::prelude::*;

fn column() -> impl Strategy<Value = u16> {
    prop_oneof![
        3 => Just(0u16),
        3 => (0u8..10).prop_map(|d| if d == 0 { 0x200 } else { 0x100 >> (d - 1) }),
        2 => prop::sample::select(b"ABCZabz?!&+-.()$*/,=@%'#".to_vec())
            .prop_map(|b| cards::code026::ascii_to_hol(b).unwrap()),
        1 => 0u16..0x1000,
    ]
}

fn card() -> impl Strategy<Value = Card> {
    prop::collection::vec(column(), 80).prop_map(|v| {
        let mut c = Card::BLANK;
        c.columns.copy_from_slice(&v);
        c
    })
}

fn word() -> impl Strategy<Value = Word> {
    (any::<bool>(), 0u64..10_000_000_000).prop_map(|(n, m)| Word::from_magnitude(n, m).unwrap())
}

proptest! {
    #[test]
    fn text_round_trip(c in card()) {
        let text = c.to_text();
        prop_assume!(!text.starts_with('~') || text.starts_with("~raw"));
        let deck = Deck::parse(format!("{text}\n").as_bytes()).unwrap();
        prop_assert_eq!(deck.cards, vec![c]);
    }

    #[test]
    fn column_binary_round_trip(cs in prop::collection::vec(card(), 1..4)) {
        let deck = Deck { cards: cs };
        let bin = deck.to_column_binary();
        prop_assert_eq!(Deck::parse(&bin).unwrap(), deck);
    }

    #[test]
    fn eightword_lossless(ws in prop::collection::vec(word(), 10)) {
        let mut words = [Word::ZERO; 10];
        words.copy_from_slice(&ws);
        let out = punch_card(Wiring::EightWord, &words);
        let r = read_card(Wiring::EightWord, &out.card.unwrap());
        prop_assert!(!r.load_card);
        prop_assert_eq!(&r.words[..8], &words[..8]);
        prop_assert_eq!(out.print_line.unwrap().len(), 112);
    }

    #[test]
    fn load_card_round_trip(addr in 0u16..2000, w in word(), n in 0u32..10_000) {
        let card = cards::load_card_for_word(addr, w, n);
        let r = read_card(Wiring::Soap, &card);
        prop_assert!(r.load_card);
        prop_assert_eq!(r.words[2], Word::instruction(24, addr, 8000));
        prop_assert_eq!(r.words[3], w);
    }
}
