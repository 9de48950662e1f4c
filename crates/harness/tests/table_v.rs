//! Acceptance (issue 5): the three-way comparison. Snapshots of the comparison tables are
//! reviewed; the threshold assertions below are separate, so that accepting a snapshot cannot
//! hide a regression.
//! - native-f64 (reconstructed) vs Table V: median ≤ 2e-4, max ≤ 1e-3 per case and quantity
//!   over the unflagged values; tilt-end stars at the same T as Table V;
//! - emulator vs Table V: the same;
//! - emulator vs native-decimal: every punched value ≤ 1e-6 relative;
//! - every unflagged value, burnout rows included, within 5e-5 of Table V (issue 8).

use harness::limits::*;
use harness::report::{agreement_markdown, meets_table_v, table_v_markdown};
use harness::{Engine, Options, Report};
use reference::{Case, Quantity};

fn report(engine: Engine) -> Report {
    harness::run(&Options {
        engine,
        ..Options::default()
    })
    .unwrap_or_else(|e| panic!("{engine}: {e}"))
}

/// Every failed threshold of a report vs Table V, as text.
fn table_v_failures(r: &Report) -> Vec<String> {
    let mut out = Vec::new();
    let mut checked = 0;
    for run in &r.runs {
        let c = run.vs_table_v.as_ref().expect("Table V case");
        if c.star_golden != c.star_model {
            out.push(format!(
                "{}: star {:?} vs {:?}",
                c.case, c.star_golden, c.star_model
            ));
        }
        for q in &c.quantities {
            let (Some(med), Some(max)) = (q.median, q.max) else {
                continue;
            };
            checked += 1;
            if med > TABLE_V_MEDIAN || max > TABLE_V_MAX || max > TABLE_V_EVERY_VALUE {
                out.push(format!(
                    "{} {}: median {med:.2e}, max {max:.2e}",
                    c.case, q.quantity
                ));
            }
        }
        assert!(meets_table_v(c) == out.is_empty() || !out.is_empty());
    }
    // A, C, D have all five quantities; B has Y, gamma and E (its V is reconstructed, no V_D).
    assert_eq!(checked, 3 * 5 + 3, "quantities with unflagged data");
    out
}

#[test]
fn native_f64_meets_the_table_v_thresholds() {
    let f = table_v_failures(&report(Engine::NativeF64));
    assert!(f.is_empty(), "{f:#?}");
}

#[test]
fn native_decimal_meets_the_table_v_thresholds() {
    let f = table_v_failures(&report(Engine::Native));
    assert!(f.is_empty(), "{f:#?}");
}

#[test]
fn stars_fall_on_the_table_v_rows() {
    let r = report(Engine::NativeF64);
    let stars: Vec<(Case, Option<f64>)> = r
        .runs
        .iter()
        .map(|x| (x.inputs.case.unwrap(), x.computed.trajectory.tilt_end_t()))
        .collect();
    assert_eq!(
        stars,
        vec![
            (Case::A, Some(17.0)),
            (Case::B, Some(18.0)),
            (Case::C, Some(31.0)),
            (Case::D, Some(8.0))
        ]
    );
}

#[test]
fn native_decimal_stays_close_to_f64() {
    // 8-digit rounding over ~40-70 steps: the trajectories agree to a few parts in 1e6
    let r = report(Engine::Native);
    for run in &r.runs {
        let a = run.agreement_with(Engine::NativeF64).unwrap();
        assert!(a.same_times && a.same_star, "{:?}", run.inputs);
        assert!(
            a.max_rel() < 1e-4,
            "{:?}: {:.2e}",
            run.inputs.case,
            a.max_rel()
        );
    }
}

#[test]
fn snapshot_native_f64_vs_table_v() {
    insta::assert_snapshot!(table_v_markdown(&report(Engine::NativeF64).runs));
}

#[test]
fn snapshot_native_decimal_vs_f64() {
    insta::assert_snapshot!(agreement_markdown(
        &report(Engine::Native).runs,
        Engine::NativeF64
    ));
}

#[cfg(feature = "emulator")]
mod emulator {
    use super::*;

    #[test]
    fn emulator_meets_the_table_v_thresholds() {
        let f = table_v_failures(&report(Engine::Emulator));
        assert!(f.is_empty(), "{f:#?}");
    }

    #[test]
    fn emulator_agrees_with_native_decimal() {
        let r = report(Engine::Emulator);
        for run in &r.runs {
            let a = run.agreement_with(Engine::Native).unwrap();
            assert!(a.same_times && a.same_star, "{:?}", run.inputs);
            for q in &a.quantities {
                assert!(
                    q.max_rel <= EMULATOR_VS_NATIVE_DECIMAL,
                    "case {:?} {}: {:.2e} at T = {}",
                    run.inputs.case,
                    q.quantity,
                    q.max_rel,
                    q.max_at_t
                );
            }
        }
    }

    #[test]
    fn snapshot_emulator_vs_table_v() {
        insta::assert_snapshot!(table_v_markdown(&report(Engine::Emulator).runs));
    }

    #[test]
    fn snapshot_emulator_vs_native_decimal() {
        insta::assert_snapshot!(agreement_markdown(
            &report(Engine::Emulator).runs,
            Engine::Native
        ));
    }

    #[test]
    fn native_decimal_model_is_the_emulator_to_the_last_digit() {
        // the compiled order of operations is mirrored exactly, and the native decimal engine
        // has the library's own SIN, COS and EXP (`reference::library`): the native program
        // punches the emulator's digits, every value
        let r = report(Engine::Emulator);
        for run in &r.runs {
            let m = reference::run::<reference::Decimal653>(
                &run.inputs.params(),
                reference::Model::Reconstructed,
            );
            let cards = |t: &reference::Trajectory| -> Vec<[f64; 9]> {
                t.rows
                    .iter()
                    .map(|r| {
                        let mark = f64::from(u8::from(r.tilt_end));
                        [r.t, r.v, r.y, r.x, r.gamma_deg, r.e, r.v_d, r.v_g, mark]
                    })
                    .collect()
            };
            assert_eq!(
                cards(&m),
                cards(&run.computed.trajectory),
                "case {:?}",
                run.inputs.case
            );
            assert_eq!(m.gamma_burnout, run.computed.trajectory.gamma_burnout);
            assert_eq!(m.n_l_max, run.computed.trajectory.n_l_max);
            assert_eq!(m.outcome, run.computed.trajectory.outcome);
        }
    }

    #[test]
    fn simulated_time_is_of_the_thesis_order() {
        // "about ten minutes" per trajectory: the emulated program should take minutes, not
        // seconds or hours (it is not the 1961 code, so only the order is checked)
        for run in &report(Engine::Emulator).runs {
            let t = run.computed.sim.unwrap().duration().as_secs_f64();
            assert!((10.0..6000.0).contains(&t), "{:?}: {t} s", run.inputs.case);
        }
    }
}

#[test]
fn quantities_are_table_v_columns() {
    assert_eq!(Quantity::ALL.len(), 5);
}
