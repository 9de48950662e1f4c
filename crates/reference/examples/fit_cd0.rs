//! Refit the reconstructed C_D0 knots to Table V (Nelder-Mead), optionally holding one case out
//! to check the fit on a trajectory it has not seen.
//!
//! `cargo run --release -p reference --example fit_cd0 [-- --holdout C] [-- --from-model-md]`
//!
//! Cost: the sum of squared relative errors of the unflagged V, Y, γ, E and V_D values of the
//! fitted cases, burnout rows included (the near-burnout rule explains them).
//! The first knot is fixed at (0.75, 0.26); the other three (M, C_D0) pairs are free.

use reference::compare::summary_table;
use reference::{compare_case, load_table_v, run, Case, GoldenValue, Model, Params, F64};

fn params(case: Case, x: &[f64]) -> Params {
    let mut p = case.params();
    p.cd0_knots = vec![(0.75, 0.26), (x[0], x[1]), (x[2], x[3]), (x[4], x[5])];
    p
}

fn cost(x: &[f64], golden: &[GoldenValue], cases: &[Case]) -> f64 {
    if !(0.75 < x[0] && x[0] < x[2] && x[2] < x[4]) {
        return f64::INFINITY;
    }
    let mut s = 0.0;
    for &case in cases {
        let p = params(case, x);
        let c = compare_case(case, golden, &run::<F64>(&p, Model::Reconstructed));
        for q in &c.quantities {
            for pt in &q.points {
                s += pt.rel_err * pt.rel_err;
            }
        }
    }
    s
}

fn nelder_mead(f: impl Fn(&[f64]) -> f64, x0: &[f64], steps: &[f64], iters: usize) -> Vec<f64> {
    let n = x0.len();
    let mut pts: Vec<Vec<f64>> = vec![x0.to_vec()];
    for i in 0..n {
        let mut v = x0.to_vec();
        v[i] += steps[i];
        pts.push(v);
    }
    let mut fs: Vec<f64> = pts.iter().map(|v| f(v)).collect();
    for _ in 0..iters {
        let mut idx: Vec<usize> = (0..=n).collect();
        idx.sort_by(|&a, &b| fs[a].total_cmp(&fs[b]));
        pts = idx.iter().map(|&i| pts[i].clone()).collect();
        fs = idx.iter().map(|&i| fs[i]).collect();
        let c: Vec<f64> = (0..n)
            .map(|j| pts[..n].iter().map(|v| v[j]).sum::<f64>() / n as f64)
            .collect();
        let along =
            |t: f64| -> Vec<f64> { (0..n).map(|j| c[j] + t * (pts[n][j] - c[j])).collect() };
        let xr = along(-1.0);
        let fr = f(&xr);
        if fr < fs[0] {
            let xe = along(-2.0);
            let fe = f(&xe);
            (pts[n], fs[n]) = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < fs[n - 1] {
            (pts[n], fs[n]) = (xr, fr);
        } else {
            let xc = along(0.5);
            let fc = f(&xc);
            if fc < fs[n] {
                (pts[n], fs[n]) = (xc, fc);
            } else {
                let best = pts[0].clone();
                for (p, fp) in pts.iter_mut().zip(fs.iter_mut()).skip(1) {
                    for (x, b) in p.iter_mut().zip(&best) {
                        *x = b + 0.5 * (*x - b);
                    }
                    *fp = f(p);
                }
            }
        }
    }
    let best = (0..=n)
        .min_by(|&a, &b| fs[a].total_cmp(&fs[b]))
        .unwrap_or(0);
    pts[best].clone()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let holdout: Option<Case> = args
        .iter()
        .position(|a| a == "--holdout")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok());
    let start = if args.iter().any(|a| a == "--from-model-md") {
        reference::aerodynamics::CD0_KNOTS_MODEL_MD
    } else {
        reference::aerodynamics::CD0_KNOTS
    };
    let golden = match load_table_v() {
        Ok(g) => g,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let cases: Vec<Case> = Case::ALL
        .into_iter()
        .filter(|c| Some(*c) != holdout)
        .collect();
    let x0: Vec<f64> = start[1..].iter().flat_map(|&(m, c)| [m, c]).collect();
    let f = |x: &[f64]| cost(x, &golden, &cases);
    println!("fitting on {cases:?}; start cost {:.4e}", f(&x0));
    let steps = [0.005, 0.005, 0.01, 0.005, 0.1, 0.005];
    let x = nelder_mead(f, &x0, &steps, 3000);
    println!("final cost {:.4e}", f(&x));
    println!(
        "knots: (0.75, 0.26), ({:.7}, {:.7}), ({:.7}, {:.7}), ({:.6}, {:.7})",
        x[0], x[1], x[2], x[3], x[4], x[5]
    );
    let cmps: Vec<_> = Case::ALL
        .iter()
        .map(|&c| {
            compare_case(
                c,
                &golden,
                &run::<F64>(&params(c, &x), Model::Reconstructed),
            )
        })
        .collect();
    if let Some(h) = holdout {
        println!("\nheld-out case {h} (not used in the fit):");
    }
    print!("{}", summary_table(&cmps));
}
