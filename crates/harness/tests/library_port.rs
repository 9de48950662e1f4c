//! `reference::library` (the runtime library's SIN, COS and EXP written natively, which the
//! native 8-digit engine uses) against the library itself, called on the emulated 650
//! (`runtime::Session`): the same word for every argument, and the same stops. The arguments
//! are seeded (`rand`'s `StdRng`) and include the hard places: near multiples of π/2 (argument
//! reduction), tiny and huge magnitudes, the ends of EXP's range, and the trajectory's own
//! arguments (tilt angles up to 90°, densities' exponents).

#![allow(clippy::approx_constant)] // 8-digit words of π/4 and π/2 are the point

use biquinary::{Float8, Word};
use mac::runtime::Routine;
use rand::{RngExt, SeedableRng};
use reference::library;

fn session() -> runtime::Session {
    runtime::Session::new(false, &[Routine::Sin, Routine::Cos, Routine::Exp]).unwrap()
}

/// The port's word (None = the library stops) and the library's, for one call.
fn both(s: &mut runtime::Session, r: Routine, x: Float8) -> (Option<Word>, Option<Word>) {
    let port = match r {
        Routine::Sin => library::sin(x),
        Routine::Cos => library::cos(x),
        Routine::Exp => library::exp(x),
        _ => unreachable!(),
    };
    let c = s.call_float(r, x.word());
    (port.map(Float8::word), c.returned().then_some(c.upper))
}

/// Arguments of `r`: seeded, `n` of them.
fn arguments(r: Routine, n: usize, seed: u64) -> Vec<f64> {
    let mut g = rand::rngs::StdRng::seed_from_u64(seed);
    let mut xs = Vec::with_capacity(n);
    let sign = |g: &mut rand::rngs::StdRng| if g.random::<bool>() { -1.0 } else { 1.0 };
    for i in 0..n {
        let u: f64 = g.random();
        let x = match (r, i % 4) {
            (Routine::Exp, 0) => -117.5 + 230.4 * u,
            (Routine::Exp, 1) => sign(&mut g) * 10f64.powf(-11.0 + 13.0 * u),
            (Routine::Exp, 2) => -(u * 6.0), // densities: -(Y/H) for Y up to ~200,000 ft
            (Routine::Exp, _) => -3.0 + 6.0 * u,
            (_, 0) => sign(&mut g) * 8.0 * u,
            (_, 1) => sign(&mut g) * 10f64.powf(-12.0 + 18.1 * u),
            (_, 2) => {
                // k π/2 plus a little
                let k = (g.random::<f64>() * 40.0).floor() - 20.0;
                k * std::f64::consts::FRAC_PI_2 + sign(&mut g) * 10f64.powf(-9.0 * u)
            }
            (_, _) => 1.5707963 * u, // tilt angles and flight-path angles, 0..90°
        };
        xs.push(x);
    }
    xs
}

fn check(r: Routine, n: usize, seed: u64) {
    let mut s = session();
    let mut fixed = vec![
        0.0, 1.0, -1.0, 0.78539816, 0.78539817, 1.5707963, -1.5707963, 1e6, -1e6,
    ];
    if r == Routine::Exp {
        fixed = vec![
            0.0, 1.0, -1.0, 112.82666, 112.82667, -117.43183, -117.43184, 1e-9, 2e-9,
        ];
    }
    let mut not_nearest = 0;
    let mut stops = 0;
    for x in fixed.into_iter().chain(arguments(r, n, seed)) {
        let Ok(x) = Float8::from_f64(x) else { continue };
        let (port, lib) = both(&mut s, r, x);
        assert_eq!(port, lib, "{r:?}({:e}): port vs library", x.to_f64());
        match lib.map(|w| Float8::from_word(w).unwrap().to_f64()) {
            None => stops += 1,
            Some(v) => {
                let exact = match r {
                    Routine::Sin => x.to_f64().sin(),
                    Routine::Cos => x.to_f64().cos(),
                    _ => x.to_f64().exp(),
                };
                not_nearest += usize::from(Float8::from_f64(exact).map(Float8::to_f64) != Ok(v));
            }
        }
    }
    eprintln!(
        "{r:?}: {} arguments, port = library on all; {not_nearest} not the nearest 8-digit value, {stops} stops",
        n + 9
    );
    // The arguments reach the cases that make a port necessary, and the stops.
    assert!(not_nearest > 0 && stops > 0, "{not_nearest} {stops}");
}

#[test]
fn sin_is_the_librarys_on_every_argument() {
    check(Routine::Sin, 100_000, 1);
}

#[test]
fn cos_is_the_librarys_on_every_argument() {
    check(Routine::Cos, 100_000, 2);
}

#[test]
fn exp_is_the_librarys_on_every_argument() {
    check(Routine::Exp, 100_000, 3);
}
