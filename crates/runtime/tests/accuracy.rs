//! Accuracy of the elementary functions against f64 on thousands of points per domain,
//! in units of the 8th significant digit of the correctly rounded result. The target (the
//! issue): within 1 unit of the correctly rounded result everywhere.

mod common;

use common::*;
use mac::runtime::Routine;
use runtime::Session;

fn points(n: usize, seed: u64, gen: impl Fn(&mut Lcg) -> f64) -> Vec<f64> {
    let mut g = Lcg::new(seed);
    (0..n).map(|_| gen(&mut g)).collect()
}

fn check(name: &str, st: &Stats) {
    println!("{}", st.report(name));
    assert_eq!(st.over_one, 0, "{}", st.report(name));
}

#[test]
fn sqrt_accuracy() {
    let mut s = Session::new(true, &[Routine::Sqrt]).unwrap();
    let xs = points(3000, 1, |g| g.log_uniform(1e-45, 1e45, false));
    check(
        "SQRT 1e-45..1e45",
        &sweep(&mut s, Routine::Sqrt, &xs, f64::sqrt, |x| 0.5 / x.sqrt()),
    );
    let xs = points(2000, 2, |g| g.uniform(0.0, 100.0));
    check(
        "SQRT 0..100",
        &sweep(&mut s, Routine::Sqrt, &xs, f64::sqrt, |x| 0.5 / x.sqrt()),
    );
}

#[test]
fn exp_accuracy() {
    let mut s = Session::new(true, &[Routine::Exp]).unwrap();
    let xs = points(3000, 3, |g| g.uniform(-117.4, 112.8));
    check(
        "EXP -117.4..112.8",
        &sweep(&mut s, Routine::Exp, &xs, f64::exp, f64::exp),
    );
    let xs = points(3000, 4, |g| g.log_uniform(1e-12, 10.0, true));
    check(
        "EXP |x| 1e-12..10",
        &sweep(&mut s, Routine::Exp, &xs, f64::exp, f64::exp),
    );
}

#[test]
fn log_accuracy() {
    let mut s = Session::new(true, &[Routine::Log]).unwrap();
    let xs = points(3000, 5, |g| g.log_uniform(1e-50, 1e49, false));
    check(
        "LOG 1e-50..1e49",
        &sweep(&mut s, Routine::Log, &xs, f64::ln, |x| 1.0 / x),
    );
    let xs = points(3000, 6, |g| 1.0 + g.log_uniform(1e-8, 0.2, true));
    check(
        "LOG near 1",
        &sweep(&mut s, Routine::Log, &xs, f64::ln, |x| 1.0 / x),
    );
    let xs = points(2000, 7, |g| g.uniform(0.05, 20.0));
    check(
        "LOG 0.05..20",
        &sweep(&mut s, Routine::Log, &xs, f64::ln, |x| 1.0 / x),
    );
}

fn trig_points(seed: u64) -> Vec<Vec<f64>> {
    vec![
        points(2000, seed, |g| g.uniform(-10.0, 10.0)),
        points(2000, seed + 1, |g| g.log_uniform(1e-12, 1e6, true)),
        points(1000, seed + 2, |g| {
            let k = (g.uniform(-2000.0, 2000.0)).round();
            k * std::f64::consts::FRAC_PI_2 * (1.0 + g.log_uniform(1e-9, 1e-6, true))
        }),
    ]
}

#[test]
fn sin_cos_accuracy() {
    let mut s = Session::new(true, &[Routine::Sin, Routine::Cos]).unwrap();
    let names = ["-10..10", "|x| 1e-12..1e6", "near k pi/2"];
    for (xs, n) in trig_points(11).iter().zip(names) {
        check(
            &format!("SIN {n}"),
            &sweep(&mut s, Routine::Sin, xs, f64::sin, f64::cos),
        );
        check(
            &format!("COS {n}"),
            &sweep(&mut s, Routine::Cos, xs, f64::cos, |x| -x.sin()),
        );
    }
}

#[test]
fn tan_accuracy() {
    let mut s = Session::new(true, &[Routine::Tan]).unwrap();
    let names = ["-10..10", "|x| 1e-12..1e6", "near k pi/2"];
    for (xs, n) in trig_points(21).iter().zip(names) {
        check(
            &format!("TAN {n}"),
            &sweep(&mut s, Routine::Tan, xs, f64::tan, |x| {
                1.0 / (x.cos() * x.cos())
            }),
        );
    }
}

#[test]
fn arctan_accuracy() {
    let mut s = Session::new(true, &[Routine::Arctan]).unwrap();
    let xs = points(3000, 31, |g| g.uniform(-3.0, 3.0));
    check(
        "ARCTAN -3..3",
        &sweep(&mut s, Routine::Arctan, &xs, f64::atan, |x| {
            1.0 / (1.0 + x * x)
        }),
    );
    let xs = points(3000, 32, |g| g.log_uniform(1e-40, 1e40, true));
    check(
        "ARCTAN |x| 1e-40..1e40",
        &sweep(&mut s, Routine::Arctan, &xs, f64::atan, |x| {
            1.0 / (1.0 + x * x)
        }),
    );
}

#[test]
fn atan2_accuracy() {
    let mut s = Session::new(true, &[Routine::Atan2]).unwrap();
    let mut g = Lcg::new(41);
    let pairs: Vec<_> = (0..4000)
        .map(|_| {
            (
                g.log_uniform(1e-6, 1e6, true),
                Some(g.log_uniform(1e-6, 1e6, true)),
            )
        })
        .collect();
    check(
        "ATAN2 |y|,|x| 1e-6..1e6",
        &sweep2(&mut s, Routine::Atan2, &pairs, f64::atan2),
    );
}

#[test]
fn pow_accuracy() {
    let mut s = Session::new(true, &[Routine::Pow]).unwrap();
    let mut g = Lcg::new(51);
    let pairs: Vec<_> = (0..3000)
        .map(|_| (g.log_uniform(1e-3, 1e3, false), Some(g.uniform(-3.0, 3.0))))
        .collect();
    check(
        "POW x 1e-3..1e3, y -3..3",
        &sweep2(&mut s, Routine::Pow, &pairs, f64::powf),
    );
    let pairs: Vec<_> = (0..3000)
        .map(|_| {
            (
                g.log_uniform(1e-10, 1e10, false),
                Some(g.uniform(-4.8, 4.8)),
            )
        })
        .collect();
    // |y ln x| up to 110: w = y ln x is carried as a 20-digit product into exp's argument
    // reduction (docs/runtime.md), so the 1-unit target holds here too.
    check(
        "POW x 1e-10..1e10, y -4.8..4.8",
        &sweep2(&mut s, Routine::Pow, &pairs, f64::powf),
    );
    // The whole domain: x anywhere, w = y ln x anywhere the result neither overflows nor
    // underflows (y = w / ln x, so |y| reaches 1e3 for x away from 1, 1e9 near 1).
    let pairs: Vec<_> = (0..3000)
        .map(|_| {
            let x = as_word(g.log_uniform(1e-49, 1e49, false)).1;
            let w = g.uniform(-117.0, 112.5);
            (x, Some(w / x.ln()))
        })
        .collect();
    // |y| up to 1e3 (1e9 near 1) multiplies any error of ln x: LOG carries ln x to about
    // 1e-16 (docs/runtime.md), so this meets the target too.
    check(
        "POW x 1e-49..1e49, y ln x -117..112.5",
        &sweep2(&mut s, Routine::Pow, &pairs, f64::powf),
    );
    let pairs: Vec<_> = (0..3000)
        .map(|_| {
            let x = as_word(1.0 + g.log_uniform(1e-7, 0.3, true)).1;
            let w = g.uniform(-117.0, 112.5);
            (x, Some(w / x.ln()))
        })
        .collect();
    // Near 1 the binary x differs from the decimal one by up to 1e-16 relative, which |y|
    // up to 1e9 turns into several units: the reference adds y dx / x.
    let st = sweep_words(&mut s, Routine::Pow, &pairs, |x, y, dx| {
        x.powf(y) * (1.0 + y * dx / x)
    });
    check("POW x 1 +- 1e-7..0.3, y ln x -117..112.5", &st);
}

#[test]
fn compact_arctan_accuracy() {
    let mut s = Session::with_variant(
        true,
        &[Routine::Arctan, Routine::Atan2],
        runtime::Variant::CompactArctan,
    )
    .unwrap();
    let xs = points(3000, 61, |g| g.uniform(-3.0, 3.0));
    check(
        "compact ARCTAN -3..3",
        &sweep(&mut s, Routine::Arctan, &xs, f64::atan, |x| {
            1.0 / (1.0 + x * x)
        }),
    );
    let xs = points(3000, 63, |g| g.log_uniform(1e-40, 1e40, true));
    check(
        "compact ARCTAN |x| 1e-40..1e40",
        &sweep(&mut s, Routine::Arctan, &xs, f64::atan, |x| {
            1.0 / (1.0 + x * x)
        }),
    );
    let mut g = Lcg::new(62);
    let pairs: Vec<_> = (0..4000)
        .map(|_| {
            (
                g.log_uniform(1e-6, 1e6, true),
                Some(g.log_uniform(1e-6, 1e6, true)),
            )
        })
        .collect();
    check(
        "compact ATAN2 |y|,|x| 1e-6..1e6",
        &sweep2(&mut s, Routine::Atan2, &pairs, f64::atan2),
    );
    let pairs: Vec<_> = (0..3000)
        .map(|_| {
            (
                g.log_uniform(1e-20, 1e20, true),
                Some(g.log_uniform(1e-20, 1e20, true)),
            )
        })
        .collect();
    check(
        "compact ATAN2 |y|,|x| 1e-20..1e20",
        &sweep2(&mut s, Routine::Atan2, &pairs, f64::atan2),
    );
}
