//! Shared helpers of the accuracy tests: deterministic arguments, a sweep that calls a routine
//! on every argument and compares with the f64 reference in units of the 8th digit.
#![allow(dead_code)]

use biquinary::Word;
use mac::runtime::Routine;
use runtime::{decode_float_word, encode_float_word, ulp_error, word_distance, Session};

/// A seeded generator of arguments (`rand`'s `StdRng`: the same arguments for the same seed).
pub struct Lcg(rand::rngs::StdRng);

impl Lcg {
    pub fn new(seed: u64) -> Lcg {
        use rand::SeedableRng;
        Lcg(rand::rngs::StdRng::seed_from_u64(seed))
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        rand::RngExt::random(&mut self.0)
    }
    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next_f64()
    }
    /// Log-uniform magnitude in [a, b) (a > 0), random sign if `signed`.
    pub fn log_uniform(&mut self, a: f64, b: f64, signed: bool) -> f64 {
        let v = (a.ln() + (b.ln() - a.ln()) * self.next_f64()).exp();
        if signed && self.next_f64() < 0.5 {
            -v
        } else {
            v
        }
    }
}

/// Statistics of one sweep.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    pub points: usize,
    pub max_ulp: f64,
    pub worst_x: f64,
    pub worst_got: f64,
    pub not_cr: usize,
    pub over_one: usize,
    pub word_times_max: u64,
    pub word_times_sum: u64,
}

impl Stats {
    pub fn report(&self, name: &str) -> String {
        format!(
            "{name}: {} points, max error {:.3} units of the 8th digit (at x = {:e}, got {:e}), {} not correctly rounded, {} beyond 1 unit; word times mean {} max {}",
            self.points,
            self.max_ulp,
            self.worst_x,
            self.worst_got,
            self.not_cr,
            self.over_one,
            self.word_times_sum / self.points.max(1) as u64,
            self.word_times_max
        )
    }
}

/// The 8-digit value an argument becomes on a card.
pub fn as_word(x: f64) -> (Word, f64) {
    let w = encode_float_word(x);
    (w, decode_float_word(w))
}

/// The difference between the decimal value of a floating word and the nearest f64 `x8`
/// (decimal - binary), computed exactly enough with an FMA.
pub fn decimal_residual(w: Word, x8: f64) -> f64 {
    let mag = w.magnitude().unwrap_or(0);
    let (m, c) = ((mag / 100) as f64, (mag % 100) as i32);
    let e = c - 58;
    let sign = if w.is_negative() { -1.0 } else { 1.0 };
    if !(-22..0).contains(&e) {
        return 0.0;
    }
    let p10 = 10f64.powi(-e); // exact for -e <= 22
    let ax = x8.abs();
    let prod = ax * p10;
    let err = ax.mul_add(p10, -prod);
    sign * ((m - prod) - err) / p10
}

/// Call a one-argument routine on each x and compare with `f` at the exact decimal argument
/// (first-order correction with the derivative `df`).
pub fn sweep(
    s: &mut Session,
    r: Routine,
    xs: &[f64],
    f: impl Fn(f64) -> f64,
    df: impl Fn(f64) -> f64,
) -> Stats {
    let pairs: Vec<_> = xs.iter().map(|&x| (x, None)).collect();
    sweep_words(s, r, &pairs, |x, _, dx| f(x) + df(x) * dx)
}

/// Call a routine on (x, arg2) pairs and compare with `f` (at the binary values).
pub fn sweep2(
    s: &mut Session,
    r: Routine,
    xs: &[(f64, Option<f64>)],
    f: impl Fn(f64, f64) -> f64,
) -> Stats {
    sweep_words(s, r, xs, |x, y, _| f(x, y))
}

/// The sweep itself; `f(x, y, dx)` with dx the decimal residual of x.
pub fn sweep_words(
    s: &mut Session,
    r: Routine,
    xs: &[(f64, Option<f64>)],
    f: impl Fn(f64, f64, f64) -> f64,
) -> Stats {
    let mut st = Stats::default();
    for &(x, y) in xs {
        let (wx, x8) = as_word(x);
        let (wy, y8) = match y {
            Some(y) => {
                let (w, v) = as_word(y);
                (Some(w), v)
            }
            None => (None, 0.0),
        };
        let exact = f(x8, y8, decimal_residual(wx, x8));
        let res = s.call(r, wx, Word::ZERO, wy);
        assert!(
            res.returned(),
            "{r:?}({x8:e}, {y8:e}) did not return: {:?}",
            res.stop
        );
        assert_eq!(res.index_c, 1234, "{r:?} changed index register C");
        assert!(
            res.lower.is_zero(),
            "{r:?}({x8:e}) left the lower accumulator {:?}",
            res.lower
        );
        let got = decode_float_word(res.upper);
        let crw = encode_float_word(exact);
        let cr = decode_float_word(crw);
        let e = ulp_error(got, exact);
        let dist = word_distance(res.upper, crw);
        st.points += 1;
        st.word_times_sum += res.word_times;
        st.word_times_max = st.word_times_max.max(res.word_times);
        if got != cr {
            st.not_cr += 1;
        }
        if dist > 1 {
            st.over_one += 1;
        }
        if e > st.max_ulp || e.is_nan() {
            st.max_ulp = e;
            st.worst_x = x8;
            st.worst_got = got;
        }
    }
    st
}
