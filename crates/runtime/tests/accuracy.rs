//! Accuracy of the elementary functions against f64 on thousands of points per domain,
//! in units of the 8th significant digit of the correctly rounded result. The target (the
//! issue): within 1 unit of the correctly rounded result everywhere.

mod common;

use common::*;
use mac::runtime::Routine;
use runtime::Session;

fn points(n: usize, seed: u64, gen: impl Fn(&mut Lcg) -> f64) -> Vec<f64> {
    let mut g = Lcg(seed);
    (0..n).map(|_| gen(&mut g)).collect()
}

fn check(name: &str, st: &Stats) {
    println!("{}", st.report(name));
    assert_eq!(st.over_one, 0, "{}", st.report(name));
}

#[test]
fn sqrt_accuracy() {
    let mut s = Session::new(true).unwrap();
    let xs = points(3000, 1, |g| g.log_uniform(1e-45, 1e45, false));
    check(
        "SQRT 1e-45..1e45",
        &sweep(&mut s, Routine::Sqrt, &xs, f64::sqrt),
    );
    let xs = points(2000, 2, |g| g.uniform(0.0, 100.0));
    check("SQRT 0..100", &sweep(&mut s, Routine::Sqrt, &xs, f64::sqrt));
}

#[test]
fn exp_accuracy() {
    let mut s = Session::new(true).unwrap();
    let xs = points(3000, 3, |g| g.uniform(-117.4, 112.8));
    check(
        "EXP -117.4..112.8",
        &sweep(&mut s, Routine::Exp, &xs, f64::exp),
    );
    let xs = points(3000, 4, |g| g.log_uniform(1e-12, 10.0, true));
    check(
        "EXP |x| 1e-12..10",
        &sweep(&mut s, Routine::Exp, &xs, f64::exp),
    );
}

#[test]
fn log_accuracy() {
    let mut s = Session::new(true).unwrap();
    let xs = points(3000, 5, |g| g.log_uniform(1e-50, 1e49, false));
    check(
        "LOG 1e-50..1e49",
        &sweep(&mut s, Routine::Log, &xs, f64::ln),
    );
    let xs = points(3000, 6, |g| 1.0 + g.log_uniform(1e-8, 0.2, true));
    check("LOG near 1", &sweep(&mut s, Routine::Log, &xs, f64::ln));
    let xs = points(2000, 7, |g| g.uniform(0.05, 20.0));
    check("LOG 0.05..20", &sweep(&mut s, Routine::Log, &xs, f64::ln));
}
