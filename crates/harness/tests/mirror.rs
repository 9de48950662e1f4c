//! The native mirror of programs/trajectory.mac is the reference model: run in f64 it agrees
//! with `reference::run::<F64>` to roundoff, on every interval of the four cases and of other
//! trajectories. (Not to 1e-15: the program holds its constants to 8 digits — π/2 as 1.5707963,
//! 57.29578, Gill's coefficients, the C_D0 slopes — which moves the f64 results by ~1e-7.)

use harness::agree::agreement;
use harness::Inputs;
use reference::{Case, Model, F64};

fn check(i: Inputs, limit: f64) {
    check_model(i, Model::Reconstructed, limit);
    check_model(i, Model::AsPrinted, limit);
}

fn check_model(i: Inputs, model: Model, limit: f64) {
    let m = harness::mirror::run::<F64>(&i.card(model));
    let r = reference::run::<F64>(&i.params(), model);
    let a = agreement(&m.trajectory, &r, "reference");
    assert!(a.same_times && a.same_star, "{i:?}: {a:?}");
    // X aside: in vertical flight it is roundoff of cos(π/2) (1.5707963 in the program: the
    // vehicle drifts a few ft sideways before the tilt, where f64 π/2 gives 1e-13 ft)
    for q in a.quantities.iter().filter(|q| q.quantity != "X") {
        assert!(q.max_rel < limit, "{i:?}: {q:?}");
    }
    let (xm, xr) = (
        m.trajectory.rows.last().unwrap().x,
        r.rows.last().unwrap().x,
    );
    assert!(
        ((xm - xr) / xr).abs() < limit,
        "{i:?}: burnout X {xm} vs {xr}"
    );
}

#[test]
fn mirror_in_f64_is_the_reference_model() {
    for c in Case::ALL {
        check(Inputs::of_case(c), 2e-6);
    }
}

#[test]
fn mirror_matches_on_other_trajectories() {
    for (n_i, tv, um_deg) in [(2.0, 8.0, 30.0), (3.0, 24.0, 10.0), (2.5, 2.0, 60.0)] {
        check(
            Inputs {
                case: None,
                n_i,
                tv,
                um_deg,
            },
            2e-6,
        );
    }
}
