//! Gill's method: fourth-order accuracy (y' = y against exp), agreement with classical RK4 on
//! linear problems and on the trajectory itself (up to roundoff), and the accumulator q.

use reference::gill::{gill_step, rk4_step, GillCoefficients};
use reference::trajectory::{run_with, Integrator};
use reference::{Case, Model, F64};

fn f64s<const N: usize>(y: [F64; N]) -> [f64; N] {
    y.map(|v| v.0)
}

#[test]
fn one_step_of_y_prime_equals_y_is_the_taylor_polynomial() {
    let g = GillCoefficients::<F64>::new();
    for h in [0.1, 0.5, 1.0] {
        let mut y = [F64(1.0)];
        let mut q = [F64(0.0)];
        gill_step(&g, F64(0.0), F64(h), &mut y, &mut q, |_, y| [y[0]]);
        let taylor = 1.0 + h + h * h / 2.0 + h.powi(3) / 6.0 + h.powi(4) / 24.0;
        assert!((y[0].0 - taylor).abs() < 1e-15, "h={h}");
        // local error is h^5/120 to leading order
        let err = h.exp() - y[0].0;
        let lead = h.powi(5) / 120.0;
        assert!((err / lead - 1.0).abs() < h, "h={h}: err {err:e}");
        assert!(q[0].0.abs() < 1e-15, "q returns to 0: {:e}", q[0].0);
    }
}

#[test]
fn convergence_is_fourth_order() {
    let g = GillCoefficients::<F64>::new();
    let solve = |n: usize| {
        let h = 1.0 / n as f64;
        let (mut y, mut q) = ([F64(1.0)], [F64(0.0)]);
        for i in 0..n {
            gill_step(&g, F64(i as f64 * h), F64(h), &mut y, &mut q, |_, y| [y[0]]);
        }
        (y[0].0 - 1f64.exp()).abs()
    };
    let ratio = solve(10) / solve(20);
    assert!((14.0..18.0).contains(&ratio), "error ratio {ratio}");
}

#[test]
fn harmonic_oscillator_matches_classical_rk4() {
    let g = GillCoefficients::<F64>::new();
    let f = |_: F64, y: &[F64; 2]| [y[1], -y[0]];
    let (mut a, mut q) = ([F64(1.0), F64(0.0)], [F64(0.0); 2]);
    let mut b = [F64(1.0), F64(0.0)];
    let h = F64(0.1);
    for i in 0..100 {
        let t = F64(i as f64 * 0.1);
        gill_step(&g, t, h, &mut a, &mut q, f);
        rk4_step(t, h, &mut b, f);
    }
    let (a, b) = (f64s(a), f64s(b));
    for i in 0..2 {
        assert!(
            (a[i] - b[i]).abs() < 1e-13,
            "component {i}: {} vs {}",
            a[i],
            b[i]
        );
    }
    // and both follow cos/−sin
    assert!((a[0] - 10f64.cos()).abs() < 1e-5);
    assert!((a[1] + 10f64.sin()).abs() < 1e-5);
}

#[test]
fn time_dependent_problem_uses_stage_times() {
    // y' = 3t², exact cubic: any 4th-order method is exact
    let g = GillCoefficients::<F64>::new();
    let (mut y, mut q) = ([F64(0.0)], [F64(0.0)]);
    gill_step(&g, F64(1.0), F64(2.0), &mut y, &mut q, |t, _| {
        [F64(3.0) * t * t]
    });
    assert!((y[0].0 - 26.0).abs() < 1e-12);
}

#[test]
fn trajectory_gill_equals_classical_rk4_in_f64() {
    for case in Case::ALL {
        let p = case.params();
        let a = run_with::<F64>(&p, Model::Reconstructed, Integrator::Gill);
        let b = run_with::<F64>(&p, Model::Reconstructed, Integrator::ClassicalRk4);
        assert_eq!(a.rows.len(), b.rows.len());
        for (ra, rb) in a.rows.iter().zip(&b.rows) {
            assert_eq!(ra.t, rb.t);
            assert_eq!(ra.tilt_end, rb.tilt_end);
            for (x, y) in [
                (ra.v, rb.v),
                (ra.y, rb.y),
                (ra.gamma_deg, rb.gamma_deg),
                (ra.v_d, rb.v_d),
            ] {
                let rel = (x - y).abs() / y.abs().max(1.0);
                assert!(rel < 1e-11, "case {case} T={}: {x} vs {y}", ra.t);
            }
        }
    }
}
