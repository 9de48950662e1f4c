//! The golden CSV loads completely, and its flags and stars are what the README documents.

use std::collections::BTreeSet;

use reference::{load_table_v, Case, Flag, Quantity};

#[test]
fn every_line_parses() {
    let g = load_table_v().expect("table_v.csv parses");
    // the file in the checkout, read here; the binary's copy is embedded (include_str!) and
    // must be the same text
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden/table_v.csv");
    let text = std::fs::read_to_string(path).unwrap();
    assert_eq!(text, reference::golden::TABLE_V_CSV);
    let data_lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .count();
    assert_eq!(g.len(), data_lines - 1, "one value per data line");
    assert_eq!(g.len(), 368);
}

#[test]
fn rows_and_quantities_per_case() {
    let g = load_table_v().unwrap();
    let rows = |c: Case| -> BTreeSet<u32> {
        g.iter()
            .filter(|v| v.case == c)
            .map(|v| v.t as u32)
            .collect()
    };
    assert_eq!(rows(Case::A).len(), 14);
    assert_eq!(rows(Case::B).len(), 17);
    assert_eq!(rows(Case::C).len(), 27);
    assert_eq!(rows(Case::D).len(), 19);
    // B has no V_D column; every other (case, T) has all five quantities
    for v in &g {
        let n = g.iter().filter(|w| w.case == v.case && w.t == v.t).count();
        assert_eq!(
            n,
            if v.case == Case::B { 4 } else { 5 },
            "{:?} T={}",
            v.case,
            v.t
        );
    }
    assert!(!g
        .iter()
        .any(|v| v.case == Case::B && v.quantity == Quantity::VD));
}

#[test]
fn case_inputs_match_the_model_cases() {
    for v in load_table_v().unwrap() {
        assert_eq!((v.n_i, v.tv, v.um_deg), v.case.inputs(), "line {}", v.line);
    }
}

#[test]
fn flags_are_recognised_and_counted() {
    let g = load_table_v().unwrap();
    let count = |f: Option<Flag>| g.iter().filter(|v| v.flag == f).count();
    assert_eq!(count(None), 338);
    assert_eq!(count(Some(Flag::Reconstructed)), 20);
    assert_eq!(count(Some(Flag::Corrected)), 7);
    assert_eq!(count(Some(Flag::Suspect)), 2);
    assert_eq!(count(Some(Flag::Inferred)), 1);
    // every corrected value records what the OCR showed
    for v in g.iter().filter(|v| v.flag == Some(Flag::Corrected)) {
        assert!(!v.ocr.is_empty(), "line {}", v.line);
    }
    // B's T column is inferred, nobody else's
    for v in &g {
        let inferred = v.t_flag == Some(Flag::Inferred);
        assert_eq!(inferred, v.case == Case::B, "line {}", v.line);
    }
    // the burnout rows (former final-row flags, explained by the near-burnout rule) are
    // ordinary values now
    for v in g.iter().filter(|v| v.t == v.case.params().tb()) {
        assert!(v.flag != Some(Flag::Suspect), "line {}", v.line);
        if v.quantity == Quantity::Gamma {
            assert_eq!(v.flag, None, "line {}", v.line);
        }
    }
}

#[test]
fn one_star_per_case() {
    let g = load_table_v().unwrap();
    for c in Case::ALL {
        let stars: BTreeSet<u32> = g
            .iter()
            .filter(|v| v.case == c && v.star)
            .map(|v| v.t as u32)
            .collect();
        assert_eq!(stars.len(), 1, "case {c}");
    }
}

#[test]
fn energy_identity_holds_in_the_golden_rows() {
    // E = V²/2 + g0·Y to 8 printed digits: an independent check of the cleaning.
    let g = load_table_v().unwrap();
    let get = |c: Case, t: f64, q: Quantity| {
        g.iter()
            .find(|v| v.case == c && v.t == t && v.quantity == q)
            .map(|v| v.value)
            .unwrap()
    };
    for v in g.iter().filter(|v| v.quantity == Quantity::E) {
        let vel = get(v.case, v.t, Quantity::V);
        let y = get(v.case, v.t, Quantity::Y);
        let e = vel * vel / 2.0 + 32.17405 * y;
        let rel = (e - v.value).abs() / v.value;
        assert!(rel < 1e-7, "case {} T={}: {rel:e}", v.case, v.t);
    }
}
