//! The example programs in `programs/examples/`: each compiles, assembles with the project's
//! SOAP II without errors or warnings, and its SOAP code is snapshotted (reviewed by hand).
//!
//! Running them needs the runtime library (PUNCH, READ, SQRT, FLOAT); that is done by the
//! `runtime` crate. The independent f64 expectations those runs are checked against are the
//! `expected_*` functions below (with their tolerances), kept here beside the sources.

use std::path::PathBuf;

fn example(name: &str) -> (String, PathBuf) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../programs/examples")
        .join(name);
    let src = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    (src, path)
}

mod common;

fn compile_and_assemble(name: &str) -> String {
    let (src, _) = example(name);
    let c = mac::compile(&src, name).unwrap_or_else(|d| panic!("{d:#?}"));
    common::assemble_clean(&c.soap);
    assert!(c.symbols <= 400);
    c.soap
}

#[test]
fn poly() {
    insta::assert_snapshot!("poly", compile_and_assemble("poly.mac"));
}

#[test]
fn newton() {
    insta::assert_snapshot!("newton", compile_and_assemble("newton.mac"));
}

#[test]
fn drag() {
    insta::assert_snapshot!("drag", compile_and_assemble("drag.mac"));
}

#[test]
fn matmul() {
    insta::assert_snapshot!("matmul", compile_and_assemble("matmul.mac"));
}

/// poly.mac: 13 cards (x, p(x), p(x) by Horner), x = −1 … 2 by 0.25. Tolerance: 2e-7
/// relative to max(|p|, 1) (two different 8-digit evaluation orders).
pub fn expected_poly() -> Vec<[f64; 3]> {
    (0..=12)
        .map(|i| {
            let x = -1.0 + 0.25 * f64::from(i);
            let p = 2.0 * x * x * x - 3.0 * x * x + 0.5 * x - 7.0;
            [x, p, p]
        })
        .collect()
}

/// newton.mac with newton.dat: per value a, the card (a, √a, iterations, SQRT(a)).
/// Tolerance: 1e-8 relative on √a; the iteration count is not checked.
pub fn expected_newton() -> Vec<[f64; 2]> {
    [2.0, 3.0, 10.0, 0.5, 100.0, 12345.0, 1e-6, 2e6]
        .iter()
        .map(|&a: &f64| [a, a.sqrt()])
        .collect()
}

/// matmul.mac: C = A·B, A(i,j) = i + j/10, B(j,k) = (j − k)/2; rows of C. Tolerance 1e-7
/// relative (the values have at most 3 decimals, so the 650's results should be exact).
pub fn expected_matmul() -> Vec<[f64; 2]> {
    (1..=3)
        .map(|i| {
            let c = |k: i32| -> f64 {
                (1..=4)
                    .map(|j| (f64::from(i) + f64::from(j) / 10.0) * f64::from(j - k) / 2.0)
                    .sum()
            };
            [c(1), c(2)]
        })
        .collect()
}

/// drag.mac: the state (t, x, y, vx, vy) every 0.1 s by classical RK4 in f64 with the same
/// step 0.02 s, until y < 0. Tolerance: 1e-5 relative to max(|value|, 1) (8-digit Gill
/// against f64 RK4 over ~250 steps).
pub fn expected_drag() -> Vec<[f64; 5]> {
    common::drag_rk4_f64()
}

#[test]
fn the_references_are_sane() {
    let p = expected_poly();
    assert_eq!(p.len(), 13);
    assert_eq!(p[4], [0.0, -7.0, -7.0]);
    assert_eq!(p[8][1], 2.0 - 3.0 + 0.5 - 7.0);
    let n = expected_newton();
    assert_eq!(n[4], [100.0, 10.0]);
    let m = expected_matmul();
    // Row 1: sum over j of (1 + j/10)(j − 1)/2 = (0 + 1.2 + 2.6 + 4.2)/2 = 4.0.
    assert!((m[0][0] - 4.0).abs() < 1e-12);
    let d = expected_drag();
    let last = d.last().unwrap();
    assert!(last[2] < 0.0 && d[d.len() - 2][2] >= 0.0);
    // Drag shortens the flight below the vacuum time 2·vy/g = 4.4 s.
    assert!(last[0] > 3.0 && last[0] < 4.5, "{}", last[0]);
}

#[test]
fn the_newton_data_card_holds_the_values_it_claims() {
    let (data, _) = example("newton.dat");
    let card = data.lines().next().unwrap();
    assert_eq!(card.len(), 80);
    let want = expected_newton();
    for (k, [a, _]) in want.iter().enumerate() {
        let w: i64 = card[10 * k..10 * k + 10].parse().unwrap();
        let v = (w / 100) as f64 * 10f64.powi((w % 100) as i32 - 58);
        assert!((v - a).abs() <= 1e-12 * a.abs(), "word {k}: {v} vs {a}");
    }
}
