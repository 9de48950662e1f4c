//! The atmosphere as the 1961 program used it: the approximation formulas of Table VI
//! (Appendix A), density ratio R = ρ/ρ0 and speed of sound, as functions of altitude Y (ft).
//!
//! The density ratio drops by about 11 % at 36,800 ft (the first two formulas do not meet);
//! this is what the program computed, and moving the break point fits Table V much worse. It
//! also drops 15 % at 120,000 ft and 1.7 % at 263,000 ft.
//! The last density coefficient is 77 (the OCR shows no decimal point, and 77 makes the curve
//! continuous near 262,000 ft).

use crate::arith::Arith;

/// Altitude where the first density and sound-speed formulas end, ft.
pub const TROPOPAUSE_FT: f64 = 36_800.0;

/// Density ratio ρ/ρ0 at altitude `y` (ft), Table VI.
pub fn density_ratio<A: Arith>(y: A) -> A {
    let (coef, scale) = density_segment(y.to_f64());
    let e = (-(y / A::from_f64(scale))).exp();
    if coef == 1.0 {
        e
    } else {
        A::from_f64(coef) * e
    }
}

/// Table VI, density ratio: (from altitude ft, coefficient, scale height ft); R = coef·e^(−Y/scale)
/// from that altitude up to the next segment.
pub const DENSITY_SEGMENTS: [(f64, f64, f64); 4] = [
    (0.0, 1.0, 32_000.0),
    (TROPOPAUSE_FT, 1.65, 20_800.0),
    (120_000.0, 0.51, 25_200.0),
    (263_000.0, 77.0, 17_000.0),
];

/// Table VI, speed of sound: (from altitude ft, a ft/s, b 1/s); a + b·Y up to the next segment.
pub const SOUND_SEGMENTS: [(f64, f64, f64); 5] = [
    (0.0, 1120.0, -0.00417),
    (TROPOPAUSE_FT, 968.08, 0.0),
    (82_500.0, 813.78, 0.00187),
    (168_000.0, 1625.0, -0.00298),
    (263_000.0, 846.5, 0.0),
];

/// The segment of `table` containing `y` (the last one whose start is ≤ y; the first below).
fn segment(table: &[(f64, f64, f64)], y: f64) -> (f64, f64) {
    let s = table.iter().rev().find(|s| y >= s.0).unwrap_or(&table[0]);
    (s.1, s.2)
}

/// (coefficient, scale height) of the Table VI density segment containing `y`.
fn density_segment(y: f64) -> (f64, f64) {
    segment(&DENSITY_SEGMENTS, y)
}

/// Speed of sound (ft/s) at altitude `y` (ft), Table VI: a + b·Y per segment.
pub fn speed_of_sound<A: Arith>(y: A) -> A {
    let (a, b) = sound_segment(y.to_f64());
    if b == 0.0 {
        A::from_f64(a)
    } else {
        A::from_f64(a) + A::from_f64(b) * y
    }
}

/// (a, b) of the Table VI sound-speed segment containing `y`.
fn sound_segment(y: f64) -> (f64, f64) {
    segment(&SOUND_SEGMENTS, y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arith::F64;

    fn r(y: f64) -> f64 {
        density_ratio(F64(y)).0
    }
    fn a(y: f64) -> f64 {
        speed_of_sound(F64(y)).0
    }

    #[test]
    fn density_formulas_of_table_vi() {
        assert_eq!(r(0.0), 1.0);
        assert!((r(32_000.0) - (-1f64).exp()).abs() < 1e-15);
        assert!((r(50_000.0) - 1.65 * (-50_000f64 / 20_800.0).exp()).abs() < 1e-15);
        assert!((r(200_000.0) - 0.51 * (-200_000f64 / 25_200.0).exp()).abs() < 1e-18);
        assert!((r(300_000.0) - 77.0 * (-300_000f64 / 17_000.0).exp()).abs() < 1e-18);
    }

    #[test]
    fn density_jump_at_36800_is_kept() {
        let below = r(36_799.999);
        let above = r(36_800.0);
        let jump = above / below - 1.0;
        assert!((-0.12..-0.11).contains(&jump), "jump {jump}");
    }

    #[test]
    fn density_steps_at_the_other_break_points() {
        // as printed: 15 % down at 120,000 ft, 1.7 % down at 263,000 ft (77, not .77)
        for (y, lo, hi) in [(120_000.0, -0.16, -0.15), (263_000.0, -0.02, -0.01)] {
            let rel = r(y) / r(y - 1e-3) - 1.0;
            assert!((lo..hi).contains(&rel), "at {y}: {rel}");
        }
    }

    #[test]
    fn speed_of_sound_of_table_vi() {
        assert_eq!(a(0.0), 1120.0);
        assert!((a(10_000.0) - 1078.3).abs() < 1e-9);
        assert_eq!(a(50_000.0), 968.08);
        assert!((a(100_000.0) - 1000.78).abs() < 1e-9);
        assert!((a(200_000.0) - 1029.0).abs() < 1e-9);
        assert_eq!(a(300_000.0), 846.5);
        // segments meet to within a few ft/s
        for y in [36_800.0, 82_500.0, 168_000.0, 263_000.0] {
            assert!((a(y) - a(y - 1e-6)).abs() < 6.0, "at {y}");
        }
    }
}
