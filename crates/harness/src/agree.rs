//! Agreement between two computed trajectories, interval by interval: for every punched
//! quantity the largest and the median relative difference and the decimal digits reached.

use reference::{Row, Trajectory};
use serde::Serialize;

/// The punched quantities, in card order (T aside).
pub const QUANTITIES: [&str; 7] = ["V", "Y", "X", "gamma", "E", "V_D", "V_G"];

/// The value of punched quantity `k` (index into [`QUANTITIES`]) in a row.
pub fn quantity(row: &Row, k: usize) -> f64 {
    [row.v, row.y, row.x, row.gamma_deg, row.e, row.v_d, row.v_g][k]
}

/// Relative difference |a − b| / |b| (0 when both are 0; |a| when only b is 0).
pub fn rel_diff(a: f64, b: f64) -> f64 {
    rel_diff_floor(a, b, 0.0)
}

/// |a − b| / max(|b|, floor): a relative difference that treats values below `floor` as noise.
pub fn rel_diff_floor(a: f64, b: f64, floor: f64) -> f64 {
    if a == b {
        0.0
    } else if b == 0.0 && floor == 0.0 {
        a.abs()
    } else {
        ((a - b) / b.abs().max(floor)).abs()
    }
}

/// The noise floor per punched quantity: where both values are below it in magnitude the
/// quantity is roundoff, not a result, and gets no relative difference. 10 ft for X, which is
/// pure roundoff in vertical flight (f64 cos(π/2) ≈ 6e-17, the 650's cos(1.5707963) ≈ 3.3e-8:
/// X is 1e-13 ft in one and up to a few ft in the other, e.g. a whole flight with Um = 0); none
/// for the others.
pub const FLOORS: [f64; 7] = [0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0];

/// Decimal digits of agreement for a relative difference (8 digits and more: exact to the
/// 650's precision; capped at 16).
pub fn digits(rel: f64) -> f64 {
    if rel <= 1e-16 {
        16.0
    } else {
        (-rel.log10()).min(16.0)
    }
}

/// One quantity's agreement.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QuantityAgreement {
    /// Quantity name (V, Y, X, gamma, E, V_D, V_G).
    pub quantity: &'static str,
    /// Largest relative difference over the common rows.
    pub max_rel: f64,
    /// T where it occurs.
    pub max_at_t: f64,
    /// Median relative difference.
    pub median_rel: f64,
    /// Number of rows where the two values are identical.
    pub identical: usize,
    /// Number of rows compared (rows where both values are below the noise floor are not).
    pub compared: usize,
}

/// Agreement of a trajectory with another one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Agreement {
    /// What the trajectory is compared with (an engine name).
    pub with: String,
    /// Rows of the trajectory under test.
    pub rows: usize,
    /// Rows of the other trajectory.
    pub other_rows: usize,
    /// Both have the same interval times.
    pub same_times: bool,
    /// The tilt phase ends at the same T.
    pub same_star: bool,
    /// Per quantity, in [`QUANTITIES`] order.
    pub quantities: Vec<QuantityAgreement>,
}

impl Agreement {
    /// Largest relative difference over all quantities (and all rows).
    pub fn max_rel(&self) -> f64 {
        self.quantities
            .iter()
            .map(|q| q.max_rel)
            .fold(0.0, f64::max)
    }

    /// Decimal digits of agreement of the worst value.
    pub fn min_digits(&self) -> f64 {
        digits(self.max_rel())
    }
}

/// Compare `test` with `other` on the rows they share (matched by T).
pub fn agreement(test: &Trajectory, other: &Trajectory, with: &str) -> Agreement {
    let pairs: Vec<(&Row, &Row)> = test
        .rows
        .iter()
        .filter_map(|r| other.row_at(r.t).map(|o| (r, o)))
        .collect();
    let quantities = (0..QUANTITIES.len())
        .map(|k| {
            let mut d: Vec<(f64, f64, bool)> = pairs
                .iter()
                .map(|(a, b)| (quantity(a, k), quantity(b, k), a.t))
                .filter(|(x, y, _)| FLOORS[k] == 0.0 || x.abs().max(y.abs()) >= FLOORS[k])
                .map(|(x, y, t)| (rel_diff_floor(x, y, FLOORS[k]), t, x == y))
                .collect();
            let compared = d.len();
            let identical = d.iter().filter(|x| x.2).count();
            let (max_rel, max_at_t) = d.iter().map(|x| (x.0, x.1)).fold((0.0, f64::NAN), |m, x| {
                if x.0 > m.0 || m.1.is_nan() {
                    x
                } else {
                    m
                }
            });
            d.sort_by(|a, b| a.0.total_cmp(&b.0));
            let median_rel = reference::compare::median(&d.iter().map(|x| x.0).collect::<Vec<_>>())
                .unwrap_or(0.0);
            QuantityAgreement {
                quantity: QUANTITIES[k],
                max_rel,
                max_at_t,
                median_rel,
                identical,
                compared,
            }
        })
        .collect();
    Agreement {
        with: with.to_string(),
        rows: test.rows.len(),
        other_rows: other.rows.len(),
        same_times: pairs.len() == test.rows.len() && test.rows.len() == other.rows.len(),
        same_star: test.tilt_end_t() == other.tilt_end_t(),
        quantities,
    }
}
