//! Robustness: random drum and IAS contents (including words with invalid bi-quinary codes),
//! random registers and configurations, random cards in the hoppers: the machine runs until a
//! stop or the limit and never panics; its counters stay consistent.

use biquinary::{Digit, Word};
use cards::{Card, Wiring};
use machine::{Config, DrumSize, Machine, StopKind};
use proptest::prelude::*;

fn any_word() -> impl Strategy<Value = Word> {
    prop_oneof![
        // instructions with plausible addresses
        (0u8..100, 0u16..10_000, 0u16..10_000, any::<bool>())
            .prop_map(|(op, da, ia, neg)| Word::instruction(op, da, ia).with_sign(neg)),
        (0u64..10_000_000_000, any::<bool>())
            .prop_map(|(m, n)| Word::from_magnitude(n, m).unwrap()),
        Just(Word::MINUS_ZERO),
    ]
}

fn any_config() -> impl Strategy<Value = Config> {
    (0usize..3, any::<bool>(), any::<bool>(), any::<bool>()).prop_map(|(d, su, tle, timing)| {
        Config {
            drum: [DrumSize::K1, DrumSize::K2, DrumSize::K4][d],
            storage_unit: su,
            table_lookup_equal: tle,
            timing,
            ..Config::default()
        }
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_programs_never_panic(
        config in any_config(),
        words in proptest::collection::vec((0u16..4000, any_word()), 1..300),
        ias in proptest::collection::vec((0u16..60, any_word()), 0..20),
        faults in proptest::collection::vec((0u16..4000, 1u8..=10, 0u8..128), 0..5),
        regs in (any_word(), any_word(), any_word()),
        start in 0u16..10_000,
        texts in proptest::collection::vec("[0-9A-R?!+\\- ]{0,80}", 0..5),
        wiring in 0usize..9,
        punch: bool,
    ) {
        let mut m = Machine::new(config);
        let size = config.drum.words();
        for (a, w) in words {
            m.write(a % size, w);
        }
        for (i, w) in ias {
            m.write(9000 + i, w);
        }
        for (a, pos, code) in faults {
            let _ = m.inject_fault(a % size, pos, code);
        }
        m.set_upper(regs.0);
        m.set_lower(regs.1);
        m.set_distributor(regs.2);
        m.console.storage_entry = regs.0.with_digit(3, Digit::from_code(0b1010101));
        let cards: Vec<Card> = texts.iter().map(|t| Card::from_text(t)).collect();
        let w = Wiring::ALL[wiring];
        for unit in 1..=3 {
            m.load_reader_unit(unit, cards.clone(), w);
            if punch {
                m.set_punch_unit(unit, w);
            }
        }
        m.set_ar(start);
        for _ in 0..3 {
            let r = m.go(2_000);
            prop_assert!(r.instructions <= 2_000);
            if r.stop.kind == StopKind::Limit {
                prop_assert_eq!(r.instructions, 2_000);
            }
            let _ = r.stop.to_string();
        }
        let _ = m.take_punched();
        let _ = m.take_print_lines();
    }
}
