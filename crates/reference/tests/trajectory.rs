//! Structure of a computed trajectory: step schedule, phases, burnout row, γ conventions and
//! parameter overrides.

use reference::{run, Case, Model, Params, Phase, F64};

fn times(case: Case) -> Vec<f64> {
    run::<F64>(&case.params(), Model::Reconstructed)
        .rows
        .iter()
        .map(|r| r.t)
        .collect()
}

#[test]
fn step_schedule_of_chapter_5() {
    // A: 1-s vertical step to Tv = 1, 1-s tilt steps to 17, 4-s steps to 85 = 0.85·Tu, then
    // 1-s steps to 90 (the near-burnout rule).
    let a = times(Case::A);
    let mut expected: Vec<f64> = (1..=17).map(f64::from).collect();
    expected.extend((21..=85).step_by(4).map(f64::from));
    expected.extend((86..=90).map(f64::from));
    assert_eq!(a, expected);
    // C: 4-s vertical steps to Tv = 16, 1-s tilt steps to 31, 4-s steps to 171 (the first
    // start >= 170), then 1-s steps to 180.
    let c = times(Case::C);
    assert_eq!(&c[..4], &[4.0, 8.0, 12.0, 16.0]);
    assert_eq!(&c[4..19], &(17..=31).map(f64::from).collect::<Vec<_>>()[..]);
    assert_eq!(c[19], 35.0);
    let tail: Vec<f64> = (171..=180).map(f64::from).collect();
    assert_eq!(&c[c.len() - 10..], &tail[..]);
    assert_eq!(c[c.len() - 11], 167.0);
    // MODEL.md's switch points: D 124 -> 128, then 1 s to 135; B 98 -> 102, then 1 s to 108.
    let d = times(Case::D);
    assert_eq!(
        &d[d.len() - 9..],
        &[124.0, 128.0, 129.0, 130.0, 131.0, 132.0, 133.0, 134.0, 135.0]
    );
    let b = times(Case::B);
    assert_eq!(
        &b[b.len() - 8..],
        &[98.0, 102.0, 103.0, 104.0, 105.0, 106.0, 107.0, 108.0]
    );
}

#[test]
fn phases_burnout_and_star() {
    let t = run::<F64>(&Case::C.params(), Model::Reconstructed);
    assert!(t.rows[..4].iter().all(|r| r.phase == Phase::Vertical));
    assert!(t.rows[4..19].iter().all(|r| r.phase == Phase::Tilt));
    assert!(t.rows[19..].iter().all(|r| r.phase == Phase::GravityTurn));
    assert_eq!(t.rows.iter().filter(|r| r.tilt_end).count(), 1);
    assert_eq!(t.rows.iter().filter(|r| r.burnout).count(), 1);
    assert_eq!(t.burnout().unwrap().t, 180.0);
}

#[test]
fn vertical_flight_prints_89_999999() {
    // in f64 π/2 × 57.29578 = 90.0000003; the 8-digit 89.999999 is tested in decimal.rs
    let t = run::<F64>(&Case::C.params(), Model::Reconstructed);
    for r in &t.rows[..4] {
        assert!((r.gamma_deg - 89.999999).abs() < 2e-6, "{}", r.gamma_deg);
        assert!(r.x.abs() < 1e-12, "x = {}", r.x); // only cos(π/2) roundoff
    }
}

#[test]
fn energy_and_losses_are_consistent() {
    for case in Case::ALL {
        let t = run::<F64>(&case.params(), Model::Reconstructed);
        let mut prev = 0.0;
        for r in &t.rows {
            assert!((r.e - (r.v * r.v / 2.0 + 32.17405 * r.y)).abs() < 1e-6 * r.e);
            assert!(r.v_d >= prev, "V_D never decreases");
            prev = r.v_d;
            assert!(r.v_g > 0.0);
        }
        // ideal velocity c·ln(Tu/(Tu − Tb)) = c·ln 10 minus the losses ≈ V at burnout
        let b = t.burnout().unwrap();
        let ideal = 300.0 * 32.17405 * 10f64.ln();
        let rel = (ideal - b.v_d - b.v_g - b.v) / b.v;
        assert!(rel.abs() < 0.03, "case {case}: {rel}");
    }
}

#[test]
fn gamma_is_printed_from_the_interval_start() {
    // A: the interval [0, 1] is vertical and [1, 2] starts vertical, so rows 1 and 2 both print
    // 89.999999 although the vehicle has turned by T = 2; row 3 prints the γ of T = 2.
    let t = run::<F64>(&Case::A.params(), Model::Reconstructed);
    assert!((t.rows[0].gamma_deg - 89.999999).abs() < 2e-6);
    assert!((t.rows[1].gamma_deg - 89.999999).abs() < 2e-6);
    assert!(t.rows[1].x > 0.0, "turned by T = 2");
    assert!(t.rows[2].gamma_deg < 89.99);
    // C: the starred row T = 31 prints γ of T = 30, where α was still negative (≈ −0.77°)
    let c = run::<F64>(&Case::C.params(), Model::Reconstructed);
    let star = c.rows.iter().find(|r| r.tilt_end).unwrap();
    assert_eq!(star.t, 31.0);
    let alpha = (90.0 - star.gamma_deg) - 18.0;
    assert!((-0.8..-0.7).contains(&alpha), "alpha {alpha}");
}

#[test]
fn overrides_change_the_result() {
    let base = run::<F64>(&Case::A.params(), Model::Reconstructed);
    let mut p: Params = Case::A.params();
    p.g_ave = 32.17405;
    let heavier = run::<F64>(&p, Model::Reconstructed);
    assert!(heavier.burnout().unwrap().v < base.burnout().unwrap().v);
    let mut p = Case::A.params();
    p.k = Some(0.0);
    let vacuum = run::<F64>(&p, Model::Reconstructed);
    assert_eq!(vacuum.burnout().unwrap().v_d, 0.0);
    // no drag and no lift: tilt still ends (thrust turns the vehicle)
    assert!(vacuum.tilt_end_t().is_some());
}

#[test]
fn custom_inputs_run() {
    // a long vertical flight, Tv not a multiple of the 4-s step
    let p = Params::new(2.0, 6.0, 10.0);
    let t = run::<F64>(&p, Model::Reconstructed);
    assert_eq!(t.rows[0].t, 4.0);
    assert_eq!(t.rows[1].t, 6.0);
    assert_eq!(t.rows[2].phase, Phase::Tilt);
    assert_eq!(t.burnout().unwrap().t, 135.0);
}

#[test]
fn bad_parameters_are_errors_not_hangs() {
    let mut p = Case::A.params();
    p.n_i = 0.0; // Tu infinite
    let e = reference::try_run::<F64>(&p, Model::Reconstructed).unwrap_err();
    assert_eq!(e.name, "n_i");
    let mut p = Case::A.params();
    p.n_i = 1.0; // thrust equal to the weight: refused before anything runs
    let e = reference::try_run::<F64>(&p, Model::Reconstructed).unwrap_err();
    assert_eq!(e.name, "n_i");
    assert!(
        e.to_string().contains("thrust must exceed the weight"),
        "{e}"
    );
}
