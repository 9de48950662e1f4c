//! The host's better placement (`Optimizer::Better`): fewer word times lost than SOAP II's
//! placement, same program (same ops, signs, absolute fields, no new overlaps).

use std::collections::HashMap;

use soap::{assemble, Assembly, Optimizer, Options};

fn both(src: &str) -> (Assembly, Assembly) {
    let soap = assemble(src, &Options::default());
    let better = assemble(
        src,
        &Options {
            optimizer: Optimizer::Better,
            ..Default::default()
        },
    );
    (soap, better)
}

/// Locations stored by more than one generating card.
fn overlaps(a: &Assembly) -> usize {
    let mut n: HashMap<i64, usize> = HashMap::new();
    for e in a
        .listing
        .iter()
        .filter(|e| e.word.is_some() && !e.flags.blank_l)
    {
        *n.entry(e.location.unwrap()).or_default() += 1;
    }
    n.values().filter(|&&c| c > 1).count()
}

fn same_program(a: &Assembly, b: &Assembly) {
    assert_eq!(a.deck.len(), b.deck.len());
    for (x, y) in a.listing.iter().zip(&b.listing) {
        assert_eq!(x.kind, y.kind);
        if x.kind == soap::CardKind::Availability {
            continue;
        }
        assert_eq!(x.source, y.source);
        assert_eq!(x.negative, y.negative);
        assert_eq!(
            x.word.map(|w| w / 100_000_000),
            y.word.map(|w| w / 100_000_000),
            "op of {}",
            x.source
        );
    }
    assert!(
        overlaps(b) <= overlaps(a),
        "better placement must not overlap words"
    );
    // symbols that share a word in the better placement share it in SOAP's too
    let sv: HashMap<&str, i64> = a
        .symbols
        .iter()
        .map(|s| (s.name.as_str(), s.value))
        .collect();
    let mut by_value: HashMap<i64, Vec<&str>> = HashMap::new();
    for s in &b.symbols {
        by_value.entry(s.value).or_default().push(&s.name);
    }
    for names in by_value.values().filter(|v| v.len() > 1) {
        let first = sv[names[0]];
        assert!(
            names.iter().all(|n| sv[n] == first),
            "{names:?} share a word only in the better placement"
        );
    }
}

#[test]
fn better_placement_of_soap_ii_itself() {
    let p = kit::require!("soap2_build_from_source/input/soap/soap_src.txt");
    let src = std::fs::read_to_string(p).unwrap();
    let (a, b) = both(&src);
    assert!(b.halt.is_none());
    same_program(&a, &b);
    let (sa, sb) = (a.lost_word_times(), b.lost_word_times());
    println!("soap_src.txt: SOAP II placement loses {sa} word times, better placement {sb}");
    assert!(sb < sa);
    assert!(b
        .diagnostics
        .iter()
        .any(|d| d.message.starts_with("optimizer:")));
}

#[test]
fn better_placement_never_worse_on_the_cases() {
    let Some(dir) = kit::folder("soap-cases") else {
        return;
    };
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let src = std::fs::read_to_string(e.path().join("src.txt")).unwrap();
        let (a, b) = both(&src);
        assert!(b.lost_word_times() <= a.lost_word_times(), "{:?}", e.path());
        if a.halt.is_none() {
            same_program(&a, &b);
        }
    }
}

#[test]
fn better_placement_keeps_the_example_when_nothing_is_gained() {
    let p = kit::require!("soap2_example1/input/soap/soap_example_1_src.txt");
    let src = std::fs::read_to_string(p).unwrap();
    let (a, b) = both(&src);
    assert!(b.lost_word_times() <= a.lost_word_times());
    same_program(&a, &b);
}

#[test]
fn a_data_word_used_twice_moves_to_serve_both() {
    // x is first met by `rau x` at 0000 (optimum 0003); two later loads at 0020 and 0022 aim at
    // positions 23 and 25. SOAP II leaves x at 0003 (losing 20 + 22 word times); at position 25
    // the three loads lose 22 + 2 + 0.
    let card = |l: &str, op: &str, d: &str, i: &str| format!("{:42}{l:5}{op:3}{d:5} {i:5}", "");
    let src = [
        card(" 0000", "rau", "x", " 0100"),
        card(" 0020", "rau", "x", " 0200"),
        card(" 0022", "rau", "x", " 0300"),
    ]
    .join("\n");
    let (a, b) = both(&src);
    assert_eq!(a.symbols[0].value, 3);
    assert!(b.lost_word_times() < a.lost_word_times());
    assert_eq!(b.symbols[0].value % 50, 25);
}
