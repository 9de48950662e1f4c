//! The model in the 653's 8-digit decimal floating point (the arithmetic core's FAD/FSB/FMP/FDV):
//! it meets the same thresholds as f64, reproduces case C's vertical-flight V exactly, and
//! prints vertical flight as 89.999999 like Table V.

use reference::compare::summary_table;
use reference::{compare_case, load_table_v, run, Case, CaseComparison, Decimal653, Model};

fn comparisons() -> Vec<CaseComparison> {
    let golden = load_table_v().expect("golden Table V loads");
    Case::ALL
        .iter()
        .map(|&c| {
            compare_case(
                c,
                &golden,
                &run::<Decimal653>(&c.params(), Model::Reconstructed),
            )
        })
        .collect()
}

#[test]
fn decimal_meets_the_thresholds_and_stars() {
    for c in comparisons() {
        assert_eq!(c.star_model, c.star_golden, "case {}", c.case);
        for q in &c.quantities {
            if let (Some(med), Some(max)) = (q.median, q.max) {
                assert!(
                    med <= 2e-4 && max <= 1e-3,
                    "case {} {}: {med:e} {max:e}",
                    c.case,
                    q.quantity
                );
                assert!(
                    med <= 5e-6,
                    "case {} {}: median {med:e}",
                    c.case,
                    q.quantity
                );
            }
        }
    }
}

#[test]
fn case_c_vertical_flight_is_exact() {
    // MODEL.md: in 8-digit Gill arithmetic case C's vertical-phase V is exact at T = 8, 12, 16.
    let golden = load_table_v().unwrap();
    let t = run::<Decimal653>(&Case::C.params(), Model::Reconstructed);
    for (time, v) in [(8.0, 137.96242), (12.0, 212.91698), (16.0, 291.88676)] {
        let row = t.row_at(time).unwrap();
        assert_eq!(row.v, v, "T = {time}");
        let g = golden
            .iter()
            .find(|g| g.case == Case::C && g.t == time && g.quantity == reference::Quantity::V)
            .unwrap();
        assert_eq!(g.value, v);
        assert_eq!(row.gamma_deg, 89.999999);
    }
}

#[test]
fn no_overflow_in_the_table_v_cases() {
    let before = reference::decimal::overflow_count();
    for c in Case::ALL {
        run::<Decimal653>(&c.params(), Model::Reconstructed);
    }
    assert_eq!(reference::decimal::overflow_count(), before);
}

#[test]
fn decimal_summary_snapshot() {
    insta::assert_snapshot!(
        "reconstructed_decimal_vs_table_v",
        summary_table(&comparisons())
    );
}
