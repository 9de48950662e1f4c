//! Aerodynamic coefficients: the zero-lift drag curve C_D0(M) (the reconstructed one and the
//! printed Table I), the cross-flow drag curve C_Dc(Mc) of Table II, and the cross-flow lift and
//! drag formulas of Chapter 2:
//!
//! C_L = (2 − C_D0)·a + (S/A)·C_Dc·a²,  C_D = C_D0 − (1 − C_D0)·a² + a·C_L,
//!
//! with a = |α| in radians and Mc = M·sin a.

use crate::arith::Arith;

/// Knots (M, C_D0) of the zero-lift drag curve that reproduces Table V: 0.26 below the first
/// knot, linear between knots, constant beyond the last. Refitted (docs/reproduction.md,
/// `examples/fit_cd0.rs`) under the 4-digit radian tilt angles and the near-burnout rule, burnout
/// rows included; the first knot is M = 0.75. (Before the near-burnout rule: (1.56083, 1.24922),
/// (2.68824, 0.92005), (8.9992, 0.82977), [`CD0_KNOTS_BEFORE_NEAR_BURNOUT`].)
pub const CD0_KNOTS: [(f64, f64); 4] = [
    (0.75, 0.26),
    (1.5608441, 1.2492284),
    (2.688167, 0.9200593),
    (8.986375, 0.8299953),
];

/// The knots fitted before the near-burnout rule (burnout rows excluded from the fit).
pub const CD0_KNOTS_BEFORE_NEAR_BURNOUT: [(f64, f64); 4] = [
    (0.75, 0.26),
    (1.56083, 1.24922),
    (2.68824, 0.92005),
    (8.9992, 0.82977),
];

/// The knots of `../shared/spec/MODEL.md`, fitted under exact-degree tilt angles.
pub const CD0_KNOTS_MODEL_MD: [(f64, f64); 4] = [
    (0.75008, 0.26),
    (1.56054, 1.24952),
    (2.68656, 0.92022),
    (8.34639, 0.83815),
];

/// C_D0(M) of the reconstructed model with the default knots [`CD0_KNOTS`].
pub fn cd0_reconstructed<A: Arith>(m: A) -> A {
    cd0_piecewise(m, &CD0_KNOTS)
}

/// C_D0(M) piecewise linear through `knots` (sorted by M): the first value below the first knot,
/// the last value beyond the last knot. An empty slice gives 0.
pub fn cd0_piecewise<A: Arith>(m: A, knots: &[(f64, f64)]) -> A {
    let Some(&(m_first, c_first)) = knots.first() else {
        return A::zero();
    };
    let mf = m.to_f64();
    if mf < m_first {
        return A::from_f64(c_first);
    }
    for w in knots.windows(2) {
        let ((m0, c0), (m1, c1)) = (w[0], w[1]);
        if mf < m1 {
            let slope = (c1 - c0) / (m1 - m0);
            return A::from_f64(c0) + (m - A::from_f64(m0)) * A::from_f64(slope);
        }
    }
    A::from_f64(knots[knots.len() - 1].1)
}

/// One straight line `a + b·M` valid from `from` (inclusive) up to the next segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Start of the segment (Mach number).
    pub from: f64,
    /// Constant term.
    pub a: f64,
    /// Slope.
    pub b: f64,
}

/// Table I as printed: C_D0 = a + b·M per Mach range.
pub const TABLE_I: [Line; 6] = [
    Line {
        from: 0.0,
        a: 0.130,
        b: 0.0,
    },
    Line {
        from: 0.72,
        a: -0.482,
        b: 0.850,
    },
    Line {
        from: 1.25,
        a: 0.983,
        b: -0.323,
    },
    Line {
        from: 1.90,
        a: 0.522,
        b: -0.080,
    },
    Line {
        from: 3.4,
        a: 0.328,
        b: -0.023,
    },
    Line {
        from: 7.3,
        a: 0.155,
        b: 0.0,
    },
];

/// Table II: C_Dc = a + b·Mc per cross-flow Mach range (the last line is used beyond .75).
pub const TABLE_II: [Line; 3] = [
    Line {
        from: 0.0,
        a: 0.80,
        b: 0.0,
    },
    Line {
        from: 0.4,
        a: -0.49,
        b: 3.23,
    },
    Line {
        from: 0.75,
        a: 2.36,
        b: -0.573,
    },
];

/// Evaluate a table of straight lines at `x`.
fn eval_lines<A: Arith>(lines: &[Line], x: A) -> A {
    let xf = x.to_f64();
    let line = lines
        .iter()
        .rev()
        .find(|l| xf >= l.from)
        .unwrap_or(&lines[0]);
    if line.b == 0.0 {
        A::from_f64(line.a)
    } else {
        A::from_f64(line.a) + A::from_f64(line.b) * x
    }
}

/// C_D0(M) from the thesis's Table I as printed (the as-printed model).
pub fn cd0_table_i<A: Arith>(m: A) -> A {
    eval_lines(&TABLE_I, m)
}

/// Cross-flow drag coefficient C_Dc(Mc), Table II.
pub fn cdc_table_ii<A: Arith>(mc: A) -> A {
    eval_lines(&TABLE_II, mc)
}

/// Lift and drag coefficients (C_L, C_D) at |angle of attack| `a` (radians) from C_D0, C_Dc
/// and S/A (Chapter 2).
pub fn lift_drag<A: Arith>(cd0: A, cdc: A, a: A, s_over_a: A) -> (A, A) {
    let one = A::from_f64(1.0);
    let two = A::from_f64(2.0);
    let a2 = a * a;
    let cl = (two - cd0) * a + s_over_a * cdc * a2;
    let cd = cd0 - (one - cd0) * a2 + a * cl;
    (cl, cd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arith::F64;

    fn rec(m: f64) -> f64 {
        cd0_reconstructed(F64(m)).0
    }
    fn t1(m: f64) -> f64 {
        cd0_table_i(F64(m)).0
    }

    #[test]
    fn reconstructed_curve_passes_through_knots() {
        assert_eq!(rec(0.0), 0.26);
        assert_eq!(rec(0.75), 0.26);
        for (m, c) in CD0_KNOTS {
            assert!((rec(m) - c).abs() < 1e-12, "knot {m}");
        }
        assert_eq!(rec(20.0), 0.8299953);
        let mid = rec((1.5608441 + 2.688167) / 2.0);
        assert!((mid - (1.2492284 + 0.9200593) / 2.0).abs() < 1e-12);
        let old = |m: f64| cd0_piecewise(F64(m), &CD0_KNOTS_MODEL_MD).0;
        assert_eq!(old(0.75), 0.26);
        assert!((old(1.56054) - 1.24952).abs() < 1e-12);
        assert_eq!(cd0_piecewise(F64(1.0), &[]).0, 0.0);
    }

    #[test]
    fn table_i_as_printed() {
        assert_eq!(t1(0.5), 0.130);
        assert!((t1(1.0) - 0.368).abs() < 1e-12);
        assert!((t1(1.5) - 0.4985).abs() < 1e-12);
        assert!((t1(2.0) - 0.362).abs() < 1e-12);
        assert!((t1(5.0) - 0.213).abs() < 1e-12);
        assert_eq!(t1(8.0), 0.155);
        // the printed lines nearly meet at the printed break points
        for m in [0.72, 1.25, 1.90, 3.4, 7.3] {
            assert!((t1(m) - t1(m - 1e-9)).abs() < 0.006, "at {m}");
        }
    }

    #[test]
    fn table_ii_cross_flow() {
        let c = |m: f64| cdc_table_ii(F64(m)).0;
        assert_eq!(c(0.1), 0.80);
        assert!((c(0.5) - 1.125).abs() < 1e-12);
        assert!((c(1.0) - 1.787).abs() < 1e-12);
        assert!((c(0.4) - c(0.4 - 1e-9)).abs() < 0.01);
        assert!((c(0.75) - c(0.75 - 1e-9)).abs() < 0.01);
    }

    #[test]
    fn zero_angle_gives_pure_zero_lift_drag() {
        let (cl, cd) = lift_drag(F64(0.3), F64(1.2), F64(0.0), F64(11.0));
        assert_eq!(cl.0, 0.0);
        assert_eq!(cd.0, 0.3);
    }

    #[test]
    fn lift_and_drag_at_an_angle() {
        let a = 2f64.to_radians();
        let (cl, cd) = lift_drag(F64(0.26), F64(0.8), F64(a), F64(11.0));
        let cl_ref = (2.0 - 0.26) * a + 11.0 * 0.8 * a * a;
        assert!((cl.0 - cl_ref).abs() < 1e-15);
        let cd_ref = 0.26 - (1.0 - 0.26) * a * a + a * cl_ref;
        assert!((cd.0 - cd_ref).abs() < 1e-15);
    }
}
