//! Gill's variant of the fourth-order Runge-Kutta method (S. Gill, 1951), the integrator of the
//! MIT Instrumentation Laboratory's MAC system, with Gill's roundoff accumulator q per variable.
//!
//! One step of size h from t0, in the order of operations of MAC's INTEGRATE
//! (`crates/mac/src/gill.rs`), for stages j = 1..4 at times t0, fl(fl(h×0.5)+t0) (twice) and
//! fl(h+t0), and for every variable i (last first):
//!
//! ```text
//! k   = fl(h × f_i(t_j, y))
//! r   = fl(a_j × fl(k − fl(b_j × q_i)))
//! y'  = fl(y_i + r)
//! r'  = fl(y' − y_i)                 the increment actually made (Gill's trick)
//! y_i = y'
//! q_i = fl(fl(fl(3 × r') − fl(c'_j × k)) + q_i)
//! ```
//!
//! with (a, b, c') = (1/2, 2, 1/2), (1 − √½, 1, 1 − √½), (1 + √½, 1, 1 + √½), (1/6, 2, 1/2).
//! In exact arithmetic q returns to 0 after each step; in rounded arithmetic it carries (three
//! times) the step's roundoff into the next step, which is what makes the method attractive on
//! an 8-digit machine. [`rk4_step`] is the classical method, kept for comparison and tests.

use crate::arith::Arith;

/// Gill's stage coefficients (a_j, b_j, c'_j) and stage time fractions, in arithmetic `A`.
#[derive(Clone, Copy, Debug)]
pub struct GillCoefficients<A> {
    a: [A; 4],
    b: [A; 4],
    c: [A; 4],
    half: A,
    three: A,
}

impl<A: Arith> GillCoefficients<A> {
    /// The coefficients, each rounded into `A` once (as a program holds them as constants).
    pub fn new() -> Self {
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let f = A::from_f64;
        GillCoefficients {
            a: [f(0.5), f(1.0 - s), f(1.0 + s), f(1.0 / 6.0)],
            b: [f(2.0), f(1.0), f(1.0), f(2.0)],
            c: [f(0.5), f(1.0 - s), f(1.0 + s), f(0.5)],
            half: f(0.5),
            three: f(3.0),
        }
    }
}

impl<A: Arith> Default for GillCoefficients<A> {
    fn default() -> Self {
        Self::new()
    }
}

/// One Gill step of size `h` from time `t0`: updates `y` and the accumulators `q` in place and
/// returns the time at the end of the step, fl(h + t0) (the last stage time, as MAC leaves T).
/// `f(τ, y)` returns the derivatives at stage time τ.
pub fn gill_step<A: Arith, const N: usize>(
    g: &GillCoefficients<A>,
    t0: A,
    h: A,
    y: &mut [A; N],
    q: &mut [A; N],
    f: impl Fn(A, &[A; N]) -> [A; N],
) -> A {
    let t_half = h * g.half + t0;
    let times = [t0, t_half, t_half, h + t0];
    for (j, &tau) in times.iter().enumerate() {
        let d = f(tau, y);
        for i in (0..N).rev() {
            let k = h * d[i];
            let r = g.a[j] * (k - g.b[j] * q[i]);
            let yn = y[i] + r;
            let made = yn - y[i];
            y[i] = yn;
            q[i] = g.three * made - g.c[j] * k + q[i];
        }
    }
    times[3]
}

/// One classical fourth-order Runge-Kutta step (weights 1/6, 1/3, 1/3, 1/6), for comparison.
pub fn rk4_step<A: Arith, const N: usize>(
    t: A,
    h: A,
    y: &mut [A; N],
    f: impl Fn(A, &[A; N]) -> [A; N],
) {
    let half = A::from_f64(0.5);
    let two = A::from_f64(2.0);
    let sixth = A::from_f64(1.0 / 6.0);
    let stage = |base: &[A; N], k: &[A; N], c: A| {
        let mut s = *base;
        for i in 0..N {
            s[i] = base[i] + c * h * k[i];
        }
        s
    };
    let k1 = f(t, y);
    let k2 = f(t + half * h, &stage(y, &k1, half));
    let k3 = f(t + half * h, &stage(y, &k2, half));
    let k4 = f(t + h, &stage(y, &k3, A::from_f64(1.0)));
    for i in 0..N {
        y[i] = y[i] + sixth * h * (k1[i] + two * k2[i] + two * k3[i] + k4[i]);
    }
}
