//! Acceptance of the native reference (f64, reconstructed) against the golden Table V: per case
//! and quantity, the median relative error over the unflagged values is at most 2e-4 and the
//! maximum at most 1e-3; the tilt-end star falls on the same T; the summary table is
//! snapshotted.

use reference::compare::summary_table;
use reference::{compare_case, load_table_v, run, Case, CaseComparison, Model, Quantity, F64};

const MEDIAN_LIMIT: f64 = 2e-4;
const MAX_LIMIT: f64 = 1e-3;

fn comparisons(model: Model) -> Vec<CaseComparison> {
    let golden = load_table_v().expect("golden Table V loads");
    Case::ALL
        .iter()
        .map(|&c| compare_case(c, &golden, &run::<F64>(&c.params(), model)))
        .collect()
}

#[test]
fn every_golden_t_has_a_model_row() {
    for c in comparisons(Model::Reconstructed) {
        for q in &c.quantities {
            for p in q.points.iter().chain(&q.flagged) {
                assert!(
                    !p.model.is_nan(),
                    "case {} T={} has no model row",
                    c.case,
                    p.t
                );
            }
        }
    }
}

#[test]
fn reconstructed_f64_meets_the_thresholds() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for c in comparisons(Model::Reconstructed) {
        for q in &c.quantities {
            let (Some(med), Some(max)) = (q.median, q.max) else {
                continue; // B's V is reconstructed everywhere: no unflagged value
            };
            checked += 1;
            if med > MEDIAN_LIMIT || max > MAX_LIMIT {
                failures.push(format!(
                    "case {} {}: median {med:.2e}, max {max:.2e}",
                    c.case, q.quantity
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
    // A, C, D have all five quantities with data; B has Y, gamma, E.
    assert_eq!(checked, 3 * 5 + 3);
}

#[test]
fn every_quantity_with_data_is_compared() {
    for c in comparisons(Model::Reconstructed) {
        let with_data: Vec<Quantity> = c
            .quantities
            .iter()
            .filter(|q| !q.points.is_empty())
            .map(|q| q.quantity)
            .collect();
        let expected: &[Quantity] = match c.case {
            Case::B => &[Quantity::Y, Quantity::Gamma, Quantity::E],
            _ => &Quantity::ALL,
        };
        assert_eq!(with_data, expected, "case {}", c.case);
    }
}

#[test]
fn tilt_ends_at_the_starred_row() {
    let expected = [
        (Case::A, 17.0),
        (Case::B, 18.0),
        (Case::C, 31.0),
        (Case::D, 8.0),
    ];
    for (c, (case, t)) in comparisons(Model::Reconstructed).iter().zip(expected) {
        assert_eq!(c.case, case);
        assert_eq!(c.star_golden, Some(t), "golden star of {case}");
        assert_eq!(c.star_model, Some(t), "model star of {case}");
    }
}

#[test]
fn as_printed_misses_by_percents() {
    // The text alone (Table I, equation (8)) cannot reproduce Table V: V_D is off by tens of
    // percent and V by several percent in every case.
    for c in comparisons(Model::AsPrinted) {
        let vd = c.quantity(Quantity::VD).and_then(|q| q.median);
        if let Some(vd) = vd {
            assert!(vd > 0.2, "case {} V_D median {vd}", c.case);
        }
        let y = c.quantity(Quantity::Y).and_then(|q| q.median).unwrap();
        assert!(y > 0.01, "case {} Y median {y}", c.case);
    }
}

#[test]
fn summary_snapshot() {
    let table = summary_table(&comparisons(Model::Reconstructed));
    insta::assert_snapshot!("reconstructed_f64_vs_table_v", table);
}

#[test]
fn below_mach_0_75_the_model_is_at_the_8_digit_level() {
    // Below the first C_D0 knot (M = 0.75008) nothing fitted is involved: atmosphere, Table II,
    // the tilt program with its 4-digit radians, Gill. There every unflagged value agrees with
    // Table V to a few units of the 8th digit.
    let golden = load_table_v().unwrap();
    let mut n = 0;
    for case in Case::ALL {
        let traj = run::<F64>(&case.params(), Model::Reconstructed);
        let subsonic = |t: f64| {
            traj.rows
                .iter()
                .take_while(|r| r.t <= t + 1e-9)
                .all(|r| r.v < 0.75 * reference::atmosphere::speed_of_sound(F64(r.y)).0)
        };
        let c = compare_case(case, &golden, &traj);
        for q in &c.quantities {
            for p in q.points.iter().filter(|p| subsonic(p.t)) {
                n += 1;
                assert!(
                    p.rel_err < 3e-7,
                    "case {case} {} T={}: {:.2e}",
                    q.quantity,
                    p.t,
                    p.rel_err
                );
            }
        }
    }
    eprintln!("{n} subsonic values");
    assert!(n > 40, "only {n} subsonic values");
}

#[test]
fn four_digit_radians_beat_exact_degrees_in_gamma() {
    // Evidence for the 4-digit radian tilt rate and Um (0.03491 rad/s, Um = 0.3491 ...): with
    // exact degrees γ is worse in every case, by far.
    let golden = load_table_v().unwrap();
    for case in Case::ALL {
        let gamma_median = |digits: Option<u32>| {
            let mut p = case.params();
            p.radian_digits = digits;
            let c = compare_case(case, &golden, &run::<F64>(&p, Model::Reconstructed));
            c.quantity(Quantity::Gamma).unwrap().median.unwrap()
        };
        let four = gamma_median(None);
        let exact = gamma_median(Some(0));
        assert!(
            exact > 2.5 * four,
            "case {case}: exact {exact:.1e}, 4 digits {four:.1e}"
        );
    }
}

#[test]
fn near_the_8_digit_limit_away_from_burnout() {
    // Regression guard for the refitted model: medians at most 5e-6 (γ 1e-6), and every
    // unflagged value within 3e-5 away from the burnout row (a separate, unexplained
    // computation) and below 263,000 ft (the top density layer, where the program's drag is
    // lower than Table VI's formula gives: D's row T = 132 is off by 1.5e-4 in V_D).
    let golden = load_table_v().unwrap();
    let mut worst = (0.0, String::new());
    for case in Case::ALL {
        let p = case.params();
        let traj = run::<F64>(&p, Model::Reconstructed);
        let low = |t: f64| traj.row_at(t).is_some_and(|r| r.y < 263_000.0);
        let c = compare_case(case, &golden, &traj);
        for q in &c.quantities {
            let Some(med) = q.median else { continue };
            let limit = if q.quantity == Quantity::Gamma {
                1e-6
            } else {
                5e-6
            };
            assert!(med <= limit, "case {case} {}: median {med:.2e}", q.quantity);
            for pt in q.points.iter().filter(|pt| pt.t < p.tb() && low(pt.t)) {
                if pt.rel_err > worst.0 {
                    worst = (pt.rel_err, format!("case {case} {} T={}", q.quantity, pt.t));
                }
            }
        }
    }
    eprintln!(
        "largest error away from burnout: {:.2e} ({})",
        worst.0, worst.1
    );
    assert!(worst.0 <= 3e-5, "{worst:?}");
}

#[test]
fn refitted_knots_beat_model_md_knots() {
    // Under the same 4-digit radian tilt angles, MODEL.md's knots (fitted under exact degrees)
    // leave γ 10 to 100 times worse than the refitted ones.
    let golden = load_table_v().unwrap();
    for case in Case::ALL {
        let gamma_median = |p: &reference::Params| {
            let c = compare_case(case, &golden, &run::<F64>(p, Model::Reconstructed));
            c.quantity(Quantity::Gamma).unwrap().median.unwrap()
        };
        let new = gamma_median(&case.params());
        let mut old = case.params();
        old.cd0_knots = reference::aerodynamics::CD0_KNOTS_MODEL_MD.to_vec();
        let old = gamma_median(&old);
        assert!(
            old > 10.0 * new,
            "case {case}: MODEL.md knots {old:.1e}, refit {new:.1e}"
        );
    }
}

#[test]
fn model_md_as_written_still_meets_the_issue_thresholds() {
    // MODEL.md's rules as written (exact degrees, its knots) remain available and acceptable.
    let golden = load_table_v().unwrap();
    for case in Case::ALL {
        let p = case.params().model_md_as_written();
        let c = compare_case(case, &golden, &run::<F64>(&p, Model::Reconstructed));
        for q in &c.quantities {
            if let (Some(med), Some(max)) = (q.median, q.max) {
                assert!(
                    med <= MEDIAN_LIMIT && max <= MAX_LIMIT,
                    "case {case} {}",
                    q.quantity
                );
            }
        }
        assert_eq!(c.star_model, c.star_golden);
    }
}
