//! Comparison of a computed trajectory with the golden Table V: per case and quantity, the
//! relative error of every value, and the median and maximum over the values that carry no
//! flag (flagged values are listed separately and never enter the statistics).

use std::fmt::Write as _;

use crate::golden::{Flag, GoldenValue, Quantity};
use crate::params::Case;
use crate::trajectory::Trajectory;

/// One compared value.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Time of the row, s.
    pub t: f64,
    /// Golden value.
    pub golden: f64,
    /// Model value (NaN if the model has no row at this T).
    pub model: f64,
    /// |model − golden| / |golden| (infinite if the model has no row at this T).
    pub rel_err: f64,
    /// The golden value's flag.
    pub flag: Option<Flag>,
}

/// All values of one quantity in one case.
#[derive(Clone, Debug, PartialEq)]
pub struct QuantityComparison {
    /// The quantity.
    pub quantity: Quantity,
    /// Non-flagged values (the statistics are over these).
    pub points: Vec<Point>,
    /// Flagged values, for information.
    pub flagged: Vec<Point>,
    /// Median relative error over `points` (`None` if there are none).
    pub median: Option<f64>,
    /// Maximum relative error over `points`.
    pub max: Option<f64>,
}

/// The comparison of one case.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseComparison {
    /// The case.
    pub case: Case,
    /// One entry per quantity present in the golden data, in Table V column order.
    pub quantities: Vec<QuantityComparison>,
    /// T of the starred golden row.
    pub star_golden: Option<f64>,
    /// T of the model's tilt-end row.
    pub star_model: Option<f64>,
}

impl CaseComparison {
    /// The entry of quantity `q`.
    pub fn quantity(&self, q: Quantity) -> Option<&QuantityComparison> {
        self.quantities.iter().find(|c| c.quantity == q)
    }
}

/// Compare `traj` with the golden values of `case` (other cases in `golden` are ignored).
pub fn compare_case(case: Case, golden: &[GoldenValue], traj: &Trajectory) -> CaseComparison {
    let mine: Vec<&GoldenValue> = golden.iter().filter(|g| g.case == case).collect();
    let quantities = Quantity::ALL
        .into_iter()
        .filter(|q| mine.iter().any(|g| g.quantity == *q))
        .map(|q| compare_quantity(q, &mine, traj))
        .collect();
    CaseComparison {
        case,
        quantities,
        star_golden: mine.iter().find(|g| g.star).map(|g| g.t),
        star_model: traj.tilt_end_t(),
    }
}

fn compare_quantity(q: Quantity, golden: &[&GoldenValue], traj: &Trajectory) -> QuantityComparison {
    let (mut points, mut flagged) = (Vec::new(), Vec::new());
    for g in golden.iter().filter(|g| g.quantity == q) {
        let model = traj.row_at(g.t).map_or(f64::NAN, |r| q.of(r));
        let rel_err = if model.is_nan() {
            f64::INFINITY
        } else {
            ((model - g.value) / g.value).abs()
        };
        let p = Point {
            t: g.t,
            golden: g.value,
            model,
            rel_err,
            flag: g.flag,
        };
        if g.flag.is_some() {
            flagged.push(p);
        } else {
            points.push(p);
        }
    }
    let errs: Vec<f64> = points.iter().map(|p| p.rel_err).collect();
    QuantityComparison {
        quantity: q,
        median: median(&errs),
        max: errs.iter().copied().reduce(f64::max),
        points,
        flagged,
    }
}

/// Median of a list (mean of the two middle values for an even count).
pub fn median(xs: &[f64]) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    })
}

/// A Markdown table of median and maximum relative errors, one line per case and quantity.
pub fn summary_table(cmps: &[CaseComparison]) -> String {
    let mut s =
        String::from("| case | quantity | n | median rel. err | max rel. err | max at T |\n");
    s.push_str("|---|---|---|---|---|---|\n");
    for c in cmps {
        for q in &c.quantities {
            let worst = q
                .points
                .iter()
                .max_by(|a, b| a.rel_err.total_cmp(&b.rel_err));
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} |",
                c.case,
                q.quantity,
                q.points.len(),
                fmt_opt(q.median),
                fmt_opt(q.max),
                worst.map_or("-".to_string(), |p| format!("{}", p.t)),
            );
        }
    }
    s
}

fn fmt_opt(x: Option<f64>) -> String {
    x.map_or("-".to_string(), |v| format!("{v:.1e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_odd_even_empty() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }
}
