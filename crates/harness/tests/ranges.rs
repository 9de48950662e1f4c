//! The whole parameter range (issue 8 §2): every engine refuses what has no meaning before
//! anything runs, Um = 90° works, and the bound on n_i is where the 8-digit program overflows.

use harness::{Engine, Error, Inputs, Options};
use reference::{Model, Outcome, N_I_MAX};

fn custom(n_i: f64, tv: f64, um_deg: f64, engine: Engine) -> Result<harness::Report, Error> {
    harness::run(&Options {
        custom: Some((n_i, tv, um_deg)),
        engine,
        ..Options::default()
    })
}

fn inputs(n_i: f64, tv: f64, um_deg: f64) -> Inputs {
    Inputs {
        case: None,
        n_i,
        tv,
        um_deg,
    }
}

#[test]
fn meaningless_parameters_are_refused_up_front_on_every_engine() {
    let cases = [
        (1.0, 1.0, 20.0, "n_i", "thrust must exceed the weight"),
        (0.5, 1.0, 20.0, "n_i", "thrust must exceed the weight"),
        (N_I_MAX * 1.01, 0.0, 20.0, "n_i", "overflows"),
        (2.0, -1.0, 20.0, "tv", ">= 0"),
        (2.0, 135.0, 20.0, "tv", "burnout"),
        (2.0, 1.0, -0.5, "um_deg", "[0, 90]"),
        (2.0, 1.0, 90.5, "um_deg", "[0, 90]"),
        (2.0, f64::NAN, 20.0, "tv", "finite"),
    ];
    for engine in Engine::ALL {
        for (n_i, tv, um, name, why) in cases {
            match custom(n_i, tv, um, engine) {
                Err(Error::Params(p)) => {
                    assert_eq!(p.name, name, "{engine} {n_i} {tv} {um}");
                    assert!(p.reason.contains(why), "{engine}: {}", p.reason);
                }
                other => panic!("{engine} {n_i} {tv} {um}: {other:?}"),
            }
        }
    }
}

#[test]
fn um_of_90_degrees_runs_on_every_engine() {
    // U climbs to Um = 1.571 rad (4 digits: 90.002°); α = (90° − γ) − U stays negative until the
    // flight path comes down through the horizontal, so the tilt lasts to burnout here
    for engine in [Engine::NativeF64, Engine::Native] {
        let r = custom(3.0, 8.0, 90.0, engine).unwrap_or_else(|e| panic!("{engine}: {e}"));
        let t = &r.runs[0].computed.trajectory;
        assert_eq!(t.outcome, Outcome::Burnout);
        assert!(t.gamma_burnout.is_finite());
        assert!(t.n_l_max > 0.5, "{}", t.n_l_max);
    }
    #[cfg(feature = "emulator")]
    {
        let r = custom(3.0, 8.0, 90.0, Engine::Emulator).unwrap();
        let a = r.runs[0].agreement_with(Engine::Native).unwrap();
        assert!(a.same_times && a.max_rel() < 1e-6, "{a:?}");
    }
}

#[test]
fn a_vehicle_that_returns_to_the_ground_is_a_clear_error() {
    // the thesis: n_i = 1.5, Tv = 1 s "passes through the horizontal and heads back towards the
    // earth before reaching burnout"
    let e = custom(1.5, 1.0, 30.0, Engine::NativeF64).unwrap_err();
    assert!(matches!(e, Error::FellBack { .. }), "{e}");
    assert!(e.to_string().contains("falls back below Y = 0"), "{e}");
    let c = harness::engine::native(&inputs(1.5, 1.0, 30.0), Model::Reconstructed, true).unwrap();
    assert_eq!(c.trajectory.outcome, Outcome::Ground);
    assert!(c.trajectory.rows.last().unwrap().y < 0.0);
    assert!(c.trajectory.rows[..c.trajectory.rows.len() - 1]
        .iter()
        .all(|r| r.y >= 0.0));
}

#[test]
fn n_i_bound_of_the_8_digit_program() {
    // Sweep n_i geometrically from 1.01 to the bound, Um and Tv across their ranges: the 8-digit
    // model (the emulator's arithmetic) never overflows. Just above the first failure it does:
    // the bound is where the program stops working, with a margin.
    let mut n_i = 1.01;
    let mut runs = 0;
    while n_i <= N_I_MAX {
        let tb = 0.9 * 300.0 / n_i;
        for um in [0.0, 2.0, 10.0, 30.0, 60.0, 90.0] {
            for tv in [0.0, 0.1 * tb, 0.5 * tb, 0.99 * tb] {
                let r = harness::engine::native(&inputs(n_i, tv, um), Model::Reconstructed, true);
                assert!(r.is_ok(), "n_i {n_i} Tv {tv} Um {um}: {:?}", r.err());
                runs += 1;
            }
        }
        n_i *= 1.6;
    }
    for n_i in [N_I_MAX * 0.999, N_I_MAX] {
        for um in [0.0, 45.0, 90.0] {
            assert!(
                harness::engine::native(&inputs(n_i, 0.0, um), Model::Reconstructed, true).is_ok()
            );
        }
    }
    assert!(runs > 200);
    // past the bound (refused by validation; computed here with the check bypassed)
    let mut p = inputs(280.0, 0.0, 0.0).params();
    p.n_i = 280.0;
    let overflow = std::panic::catch_unwind(|| {
        let before = reference::decimal::overflow_count();
        let _ =
            reference::trajectory::run_unchecked::<reference::Decimal653>(&p, Model::Reconstructed);
        reference::decimal::overflow_count() > before
    });
    assert_eq!(
        overflow.ok(),
        Some(true),
        "n_i = 280 should overflow the 8-digit program"
    );
    // the emulated program too: its overflow indicator is on, and the engine says so
    #[cfg(feature = "emulator")]
    {
        let e =
            harness::emulator::run(&[inputs(280.0, 0.0, 0.0)], Model::Reconstructed).unwrap_err();
        assert!(matches!(e, harness::Error::Overflowed { .. }), "{e}");
        assert!(e.to_string().contains("overflow indicator"), "{e}");
    }
}
