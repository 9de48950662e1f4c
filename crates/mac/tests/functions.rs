//! Every built-in function called from compiled code, run with the runtime library: the
//! compiler's argument passing (upper accumulator, ARG2 for the two-argument forms), the
//! result, and the domain-error stops. Values are checked against f64 within 1.5 units of the
//! 8th significant digit (the library's target is 1 unit of the correctly rounded result; the
//! extra half unit covers that rounding). While the library is being written, a test whose
//! routine's source file is not yet in `runtime::LIBRARY_FILES` (or whose vector word stops
//! with `runtime::NOT_LOADED_STOP`) prints a notice and ends.

use machine::{Card, StopKind};

enum Outcome {
    Values(Vec<f64>),
    Stopped(u16),
    NotLoaded,
}

fn run(src: &str) -> Outcome {
    let c = mac::compile(src, "f.mac").unwrap_or_else(|d| panic!("{d:#?}"));
    let asm = soap::assemble(&c.soap, &soap::Options::default());
    assert!(!asm.has_errors(), "{:#?}", asm.diagnostics);
    let program: Vec<Card> = asm.deck.iter().map(|l| Card::from_text(l)).collect();
    let limits = runtime::Limits {
        instructions: 5_000_000,
        timing: false,
        ..Default::default()
    };
    let out = runtime::run_program(&program, &[], &limits).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.stop.kind, StopKind::Programmed, "{:?}", out.stop);
    match out.stop.ar {
        mac::runtime::STOP_CODE => Outcome::Values(out.values.into_iter().flatten().collect()),
        runtime::NOT_LOADED_STOP => Outcome::NotLoaded,
        code => Outcome::Stopped(code),
    }
}

/// Whether the library has the source file of a routine (names as in `programs/lib/`).
fn provided(file: &str) -> bool {
    let ok = runtime::LIBRARY_FILES.iter().any(|(n, _)| *n == file);
    if !ok {
        eprintln!("notice: {file} is not in the runtime library yet; test skipped");
    }
    ok
}

fn ulp8(x: f64) -> f64 {
    if x == 0.0 {
        return f64::MIN_POSITIVE;
    }
    10f64.powi(x.abs().log10().floor() as i32 - 7)
}

/// Run `PUNCH` of the expressions and compare with the f64 values.
fn check(what: &str, exprs: &[&str], want: &[f64]) {
    let src = format!("      X = 0.5\n      PUNCH {}\n", exprs.join(", "));
    match run(&src) {
        Outcome::NotLoaded => {
            eprintln!("notice: {what} is not in the runtime library yet; skipped")
        }
        Outcome::Stopped(code) => panic!("{what}: stopped with code {code:04}"),
        Outcome::Values(got) => {
            for (k, (&g, &w)) in got.iter().zip(want).enumerate() {
                assert!(
                    (g - w).abs() <= 1.5 * ulp8(w),
                    "{what}: {} = {g}, want {w}",
                    exprs[k]
                );
            }
        }
    }
}

fn stops(what: &str, expr: &str, code: u16) {
    match run(&format!("      Y = {expr}\n")) {
        Outcome::NotLoaded => {
            eprintln!("notice: {what} is not in the runtime library yet; skipped")
        }
        Outcome::Stopped(c) => assert_eq!(c, code, "{what}"),
        Outcome::Values(_) => panic!("{what}: {expr} did not stop"),
    }
}

#[test]
fn sqrt() {
    check(
        "SQRT",
        &["SQRT(X)", "SQRT(2)", "SQRT(1.0E6)", "SQRT(0)"],
        &[0.5f64.sqrt(), 2f64.sqrt(), 1000.0, 0.0],
    );
    stops(
        "SQRT",
        "SQRT(-1)",
        mac::runtime::Routine::Sqrt.error_stop().unwrap(),
    );
}

#[test]
fn sin_cos_tan() {
    check(
        "SIN",
        &["SIN(X)", "SIN(-X)", "SIN(3)", "SIN(100)"],
        &[0.5f64.sin(), -0.5f64.sin(), 3f64.sin(), 100f64.sin()],
    );
    check(
        "COS",
        &["COS(X)", "COS(-X)", "COS(3)", "COS(0)"],
        &[0.5f64.cos(), 0.5f64.cos(), 3f64.cos(), 1.0],
    );
    check(
        "TAN",
        &["TAN(X)", "TAN(-1.2)"],
        &[0.5f64.tan(), -(1.2f64.tan())],
    );
}

#[test]
fn arctan_one_and_two_arguments() {
    if !provided("10_atan.soap") || !provided("11_atan2.soap") {
        return;
    }
    check(
        "ARCTAN",
        &["ARCTAN(X)", "ARCTAN(-20)"],
        &[0.5f64.atan(), -(20f64.atan())],
    );
    check(
        "ARCTAN(Y, X)",
        &["ARCTAN(1, X)", "ARCTAN(-1, -X)", "ARCTAN(X, 0)"],
        &[1f64.atan2(0.5), (-1f64).atan2(-0.5), 0.5f64.atan2(0.0)],
    );
    stops(
        "ARCTAN(Y, X)",
        "ARCTAN(0, 0)",
        mac::runtime::Routine::Atan2.error_stop().unwrap(),
    );
}

#[test]
fn exp_and_log() {
    check(
        "EXP",
        &["EXP(X)", "EXP(-10)", "EXP(0)"],
        &[0.5f64.exp(), (-10f64).exp(), 1.0],
    );
    check(
        "LOG",
        &["LOG(X)", "LOG(1000)"],
        &[0.5f64.ln(), 1000f64.ln()],
    );
    stops(
        "LOG",
        "LOG(0)",
        mac::runtime::Routine::Log.error_stop().unwrap(),
    );
}

#[test]
fn general_power() {
    if !provided("12_pow.soap") {
        return;
    }
    check(
        "POW",
        &["2**X", "X**1.5"],
        &[2f64.powf(0.5), 0.5f64.powf(1.5)],
    );
}

#[test]
fn inline_functions_and_conversions() {
    check(
        "ABS, MIN, MAX, FIX, FLOAT, powers",
        &[
            "ABS(-X)",
            "MIN(X, -1)",
            "MAX(X, -1)",
            "FLOAT(FIX(-7.9))",
            "X**3",
            "X**-2",
        ],
        &[0.5, -1.0, 0.5, -7.0, 0.125, 4.0],
    );
}
