//! The example programs run end to end: compiled (mac), assembled (soap), run on the
//! project's 650 with the runtime library loaded first (the `runtime` crate's
//! `run_program`), the punched cards compared with the golden decks
//! `programs/examples/*.out.dck`, and every golden value checked against an independent f64
//! computation with a stated tolerance.
//!
//! `MAC_UPDATE_GOLDEN=1 cargo test -p mac --test run_examples` rewrites the golden decks (then
//! the f64 checks still have to pass).

use machine::{Card, StopKind};
use std::path::PathBuf;

mod common;

fn repo(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

/// Run an example with the runtime library (`runtime::run_program` loads the library deck
/// and the program into a fresh 2K 650 with the 653); returns the punched cards as text.
fn run(name: &str, data: Option<&str>) -> Vec<String> {
    let src = std::fs::read_to_string(repo(&format!("programs/examples/{name}.mac"))).unwrap();
    let c = mac::compile(&src, name).unwrap_or_else(|d| panic!("{d:#?}"));
    let asm = soap::assemble(&c.soap, &soap::Options::default());
    assert!(!asm.has_errors(), "{name}: {:#?}", asm.diagnostics);
    let program: Vec<Card> = asm.deck.iter().map(|l| Card::from_text(l)).collect();
    let data: Vec<Card> = data
        .map(|d| {
            let text = std::fs::read_to_string(repo(&format!("programs/examples/{d}"))).unwrap();
            text.lines().map(Card::from_text).collect()
        })
        .unwrap_or_default();
    let limits = runtime::Limits {
        instructions: 20_000_000,
        timing: false,
        ..Default::default()
    };
    let out = runtime::run_program(&program, &data, &limits).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        out.stop.kind,
        StopKind::Programmed,
        "{name}: {:?}",
        out.stop
    );
    assert_eq!(
        out.stop.ar,
        mac::runtime::STOP_CODE,
        "{name} stopped with code {}",
        out.stop.ar
    );
    out.punched.iter().map(|c| c.to_text()).collect()
}

/// Compare with (or write) the golden deck.
fn golden(name: &str, cards: &[String]) {
    let path = repo(&format!("programs/examples/{name}.out.dck"));
    let text: String = cards.iter().map(|c| format!("{c}\n")).collect();
    if std::env::var_os("MAC_UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, &text).unwrap();
    }
    let want = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    assert_eq!(text, want, "{name}: punched cards differ from {path:?}");
}

/// Decode the 8 words of a punched card (8WORD: 11-punch over the units column = minus).
fn words(card: &str) -> Vec<i64> {
    let card = format!("{card:<80}");
    (0..8)
        .map(|k| {
            let field: Vec<char> = card[10 * k..10 * k + 10].chars().collect();
            let (mut v, mut neg) = (0i64, false);
            for (i, ch) in field.iter().enumerate() {
                let d = match ch {
                    '0'..='9' => *ch as i64 - '0' as i64,
                    '!' => 0,
                    'J'..='R' => *ch as i64 - 'J' as i64 + 1,
                    _ => 0,
                };
                if i == 9 && (*ch == '!' || ('J'..='R').contains(ch)) {
                    neg = true;
                }
                v = v * 10 + d;
            }
            if neg {
                -v
            } else {
                v
            }
        })
        .collect()
}

/// A floating word's value.
fn value(w: i64) -> f64 {
    let v = (w.abs() / 100) as f64 * 10f64.powi((w.abs() % 100) as i32 - 58);
    if w < 0 {
        -v
    } else {
        v
    }
}

fn values(card: &str) -> Vec<f64> {
    words(card).into_iter().map(value).collect()
}

fn near(got: f64, want: f64, rel: f64, what: &str) {
    let scale = want.abs().max(1.0);
    assert!(
        (got - want).abs() <= rel * scale,
        "{what}: got {got}, want {want}"
    );
}

#[test]
fn poly_table() {
    let cards = run("poly", None);
    golden("poly", &cards);
    assert_eq!(cards.len(), 13);
    for (i, card) in cards.iter().enumerate() {
        let v = values(card);
        let x = -1.0 + 0.25 * i as f64;
        let p = 2.0 * x * x * x - 3.0 * x * x + 0.5 * x - 7.0;
        near(v[0], x, 1e-12, "x");
        // Tolerance: 2 units of the 8th digit (the values here are exact in 8 digits).
        near(v[1], p, 2e-7, "p");
        near(v[2], p, 2e-7, "horner");
    }
}

#[test]
fn newton_square_roots() {
    let cards = run("newton", Some("newton.dat"));
    golden("newton", &cards);
    let data = [2.0, 3.0, 10.0, 0.5, 100.0, 12345.0, 1e-6, 2e6];
    assert_eq!(cards.len(), data.len());
    for (card, a) in cards.iter().zip(data) {
        let v = values(card);
        near(v[0], a, 1e-12, "a");
        // Tolerance: the library's SQRT within 1 unit of the 8th significant digit; Newton's
        // iteration in 8-digit arithmetic within 2 (for a root below 1 the sum x + a/x is
        // above 1 and keeps one digit fewer, e.g. sqrt(0.5) gives 0.70710680).
        let r = f64::sqrt(a);
        let ulp = 10f64.powi(r.log10().floor() as i32 - 7);
        assert!((v[1] - r).abs() <= 2.0 * ulp, "newton sqrt({a}) = {}", v[1]);
        assert!((v[3] - r).abs() <= ulp, "SQRT({a}) = {}", v[3]);
        assert!((1.0..60.0).contains(&v[2]), "iterations {}", v[2]);
    }
}

#[test]
fn matrix_multiply() {
    let cards = run("matmul", None);
    golden("matmul", &cards);
    assert_eq!(cards.len(), 3);
    for (i, card) in cards.iter().enumerate() {
        let v = values(card);
        for k in 1..=2 {
            let want: f64 = (1..=4)
                .map(|j| (i as f64 + 1.0 + j as f64 / 10.0) * (j - k) as f64 / 2.0)
                .sum();
            // The products have at most 3 decimals: exact in 8 digits.
            near(v[k as usize - 1], want, 1e-9, "C");
        }
    }
}

#[test]
fn projectile_under_drag() {
    let cards = run("drag", None);
    golden("drag", &cards);
    // Classical RK4 in f64 with the same step (independent of Gill's form and of 8 digits).
    let expected = common::drag_rk4_f64();
    assert_eq!(
        cards.len(),
        expected.len(),
        "both flights land after the same card"
    );
    for (n, (card, e)) in cards.iter().zip(&expected).enumerate() {
        let v = values(card);
        let (t, s) = (e[0], [e[1], e[2], e[3], e[4]]);
        // Tolerance: 2e-6 relative to max(|value|, 1) — 8-digit Gill against f64 RK4 over
        // up to a few hundred steps.
        near(v[0], t, 2e-6, "t");
        for i in 0..4 {
            near(v[i + 1], s[i], 2e-6, &format!("state {i} at t = {t}"));
        }
        if n > 0 {
            near(v[5], (s[2] * s[2] + s[3] * s[3]).sqrt(), 2e-6, "speed");
        }
    }
    let last = values(cards.last().unwrap());
    assert!(last[2] < 0.0, "the flight ends below y = 0");
    assert!(values(&cards[cards.len() - 2])[2] >= 0.0);
}
