//! The compiler never panics: random card decks and damaged example programs either compile or
//! produce diagnostics (at least one), each with a card and column inside the deck.

use proptest::prelude::*;

fn check(src: &str) {
    match mac::compile(src, "fuzz.mac") {
        Ok(c) => assert!(!c.soap.is_empty()),
        Err(d) => {
            assert!(!d.is_empty(), "an error without a diagnostic");
            let cards = src.lines().count().max(1);
            for x in &d {
                assert!(
                    x.pos.card >= 1 && x.pos.card <= cards,
                    "{x} (deck of {cards})"
                );
                assert!(x.pos.col >= 1 && x.pos.col <= 81, "{x}");
            }
        }
    }
}

fn card() -> impl Strategy<Value = String> {
    let tag = prop_oneof![
        Just(" "),
        Just(" "),
        Just("E"),
        Just("M"),
        Just("S"),
        Just("C"),
        Just("+")
    ];
    let body = proptest::collection::vec(
        prop_oneof![
            Just(" "),
            Just("X"),
            Just("A$"),
            Just("I"),
            Just("12"),
            Just("1.5E3"),
            Just("+"),
            Just("-"),
            Just("*"),
            Just("**"),
            Just("/"),
            Just("("),
            Just(")"),
            Just(","),
            Just("="),
            Just("<"),
            Just(":"),
            Just("IF"),
            Just("GO TO"),
            Just("FOR"),
            Just("TO"),
            Just("END"),
            Just("INTEGRATE"),
            Just("STEP"),
            Just("D"),
            Just("READ"),
            Just("PUNCH"),
            Just("INTEGER"),
            Just("ARRAY"),
            Just("DEF"),
            Just("SUBROUTINE"),
            Just("CALL"),
            Just("RETURN"),
            Just("SIN"),
            Just("10"),
        ],
        0..20,
    );
    (tag, body).prop_map(|(t, b)| format!("{t}{}", b.join(" ")))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_decks_never_panic(cards in proptest::collection::vec(card(), 1..12)) {
        check(&cards.join("\n"));
    }

    #[test]
    fn damaged_examples_never_panic(which in 0usize..4, at in 0usize..2000, ch in "[ -~]") {
        let name = ["poly", "newton", "drag", "matmul"][which];
        let path = format!("{}/../../programs/examples/{name}.mac", env!("CARGO_MANIFEST_DIR"));
        let mut src: Vec<char> = std::fs::read_to_string(path).unwrap().chars().collect();
        let k = at % src.len();
        if src[k] != '\n' {
            src[k] = ch.chars().next().unwrap();
        }
        check(&src.into_iter().collect::<String>());
    }
}
