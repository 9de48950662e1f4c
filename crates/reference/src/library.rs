//! The runtime library's SIN, COS and EXP (`programs/lib/08_trig.soap`, `06_exp.soap`), written
//! natively: the same fixed-point steps on the 650's 20-digit accumulator, with the same
//! truncations (SRT, the upper half after MPY), roundings (SRD, `pack`) and normalisation
//! (`nrmx`, SCT), so that a native 8-digit run computes what the 650 program computes, library
//! included, digit for digit.
//!
//! Why not the correctly rounded functions: the library keeps two guard digits (its kernels are
//! good to about 2e-11), so it returns the nearest 8-digit value except for arguments whose
//! exact result lies within a few units of the 10th digit of a half-way point (about one call
//! in a few hundred). One such unit, early in a trajectory tilted to Um = 90°, grows to several
//! units of γ's 8th digit by burnout; with these routines the native 8-digit model and the
//! emulated program agree exactly. `crates/harness/tests/library_port.rs` runs these routines
//! against the library on the emulated 650 for thousands of arguments.
//!
//! Values in the accumulator are signed integers (sign and 20-digit magnitude, one sign for both
//! halves, as on the 650); a 10-digit fixed-point fraction is written `v e10` (v × 10^10).
//! Where the library stops the machine (|x| > 10^6 for SIN/COS: HLT 0103; x > 112.82666 for
//! EXP: HLT 0106) these return `None`.

use biquinary::Float8;

const E10: i128 = 10_000_000_000;

/// SRT: shift right `n` places, dropping digits (toward zero).
fn srt(v: i128, n: u32) -> i128 {
    v / 10i128.pow(n)
}

/// SRD: shift right `n` places and add 1 to the magnitude if the last digit shifted out is ≥ 5.
fn srd(v: i128, n: u32) -> i128 {
    let q = srt(v, n);
    let last = (v.abs() / 10i128.pow(n - 1)) % 10;
    if last >= 5 {
        q + v.signum()
    } else {
        q
    }
}

/// The upper half of the accumulator (with its sign): what `RAU 8003` / `STU` take.
fn upper(v: i128) -> i128 {
    v / E10
}

/// MPY then `RAU 8003`: the upper half of the 20-digit product of two 10-digit values.
fn mul_upper(a: i128, b: i128) -> i128 {
    upper(a * b)
}

/// `hor`: Horner's rule in fixed point e10, coefficients lowest first; returns z·p(z) e10, each
/// product truncated to its upper half.
fn horner(coeffs: &[i128], z: i128) -> i128 {
    let (top, rest) = coeffs.split_last().expect("coefficients");
    let mut p = *top;
    for c in rest.iter().rev() {
        p = mul_upper(p, z) + c;
    }
    mul_upper(p, z)
}

/// `nrmx`: a positive 20-digit value shifted left until digit 10 of the upper half is non-zero;
/// returns the upper half (10 digits, the lower digits dropped) and the number of shifts.
fn nrmx(v: i128) -> (i128, i32) {
    debug_assert!(v > 0 && v < E10 * E10);
    let (mut v, mut shifts) = if upper(v) == 0 { (v * E10, 10) } else { (v, 0) };
    // SCT 0000: at most 10 shifts (the count then overflows; v > 0 never needs them).
    while v / (E10 * E10 / 10) == 0 && shifts < 20 {
        v *= 10;
        shifts += 1;
    }
    (upper(v), shifts)
}

/// `pack`: a 10-digit mantissa y (10^9 ≤ y < 10^10) and characteristic c as a floating word,
/// rounded half up to 8 digits; a carry gives 0.1 × 10^(c+1−50). `None` if c leaves 0..=99.
fn pack(negative: bool, y: i128, c: i32) -> Option<Float8> {
    let m = srd(y, 2);
    let (m, c) = if m >= 100_000_000 {
        (10_000_000, c + 1)
    } else {
        (m, c)
    };
    let c = u8::try_from(c).ok().filter(|c| *c <= 99)?;
    Float8::from_parts(negative, m as u32, c)
}

/// The mantissa (signed, 8 digits) and characteristic of a floating word.
fn parts(x: Float8) -> (i128, i32) {
    let m = i128::from(x.mantissa());
    (
        if x.is_negative() { -m } else { m },
        i32::from(x.characteristic()),
    )
}

/// 1.0 as a floating word.
fn one() -> Float8 {
    Float8::from_parts(false, 10_000_000, 51).expect("1.0")
}

/// 10^(j/10) / 10, e10, j = 0..9 (words 1425–1434).
const EXP_T: [i128; 10] = [
    1_000_000_000,
    1_258_925_412,
    1_584_893_192,
    1_995_262_315,
    2_511_886_432,
    3_162_277_660,
    3_981_071_706,
    5_011_872_336,
    6_309_573_445,
    7_943_282_347,
];
/// p(u) with (10^(u/10) − 1) = u·p(u), lowest coefficient first (words 1488–1493).
const EXP_P: [i128; 6] = [
    2_302_585_093,
    265_094_908,
    20_346_756,
    1_171_384,
    53_691,
    2_286,
];
/// log10 e e10.
const LOG10_E: i128 = 4_342_944_819;

/// EXP as the library computes it; `None` where it stops (x > 112.82666).
pub fn exp(x: Float8) -> Option<Float8> {
    let xf = x.to_f64();
    if xf > 112.82666 {
        return None;
    }
    if xf < -117.43183 {
        return Some(Float8::ZERO);
    }
    let (m, c) = parts(x);
    if c <= 41 {
        return Some(one());
    }
    // y = x log10 e, e10, then + 60: upper n + 60, lower the fraction f e10.
    let p = (m * 100) * LOG10_E;
    let y = if c <= 50 {
        srt(srd(p, 10), (50 - c) as u32)
    } else {
        srt(p, (60 - c) as u32)
    };
    let w = y + 60 * E10;
    let (n60, f) = (upper(w), w % E10);
    let (j, u) = (upper(f * 10), (f * 10) % E10);
    let q = horner(&EXP_P, u);
    let t = EXP_T[j as usize];
    let y = mul_upper(q, t) + t;
    pack(false, y, (n60 - 9) as i32)
}

/// sin r = r (1 + z·ps(z)), z = r², lowest coefficient first (words 1494–1497).
const SIN_P: [i128; 4] = [-1_666_666_666, 83_333_319, -1_984_007, 27_248];
/// cos r = 1 + z·pc(z) (words 1498–1502).
const COS_P: [i128; 5] = [-5_000_000_000, 416_666_666, -13_888_885, 247_998, -2_724];
/// 2/π e10, and π/2 in three parts (Cody–Waite): p1 e9, |p2| e19, p3 e29.
const TWO_OVER_PI: i128 = 6_366_197_724;
const P1: i128 = 1_570_796_327;
const P2: i128 = 2_051_033_808;
const P3: i128 = 3_132_169_164;

/// π/4 as the library's 8-digit word `tgp4` holds it (0.78539816): |x| up to it is not reduced.
#[allow(clippy::approx_constant)] // the 8-digit word, not π/4
const PI_4_WORD: f64 = 0.785_398_16;

/// SIN as the library computes it; `None` where it stops (|x| > 10^6).
pub fn sin(x: Float8) -> Option<Float8> {
    trig(x, 0)
}

/// COS as the library computes it; `None` where it stops (|x| > 10^6).
pub fn cos(x: Float8) -> Option<Float8> {
    trig(x, 1)
}

/// The shared routine: `offset` 0 for SIN, 1 for COS (a quarter turn more).
fn trig(x: Float8, offset: i128) -> Option<Float8> {
    let ax = x.to_f64().abs();
    if ax > 1e6 {
        return None;
    }
    let (m, c) = parts(x);
    // r e19 and k, with x = k π/2 + r
    let (r, k) = if ax <= PI_4_WORD {
        if c <= 39 {
            return Some(if offset == 0 { x } else { one() });
        }
        (m * 10i128.pow((c - 39) as u32), 0)
    } else {
        let k = srd(srd(m * TWO_OVER_PI, 10), (58 - c) as u32);
        let d = m * 10i128.pow((c - 49) as u32) - k * P1;
        (d * E10 + k * P2 - upper(k * P3), k)
    };
    let sign_r: i128 = if r < 0 { -1 } else { 1 };
    let ar = r.abs();
    let r10 = srt(ar, 9);
    let z = mul_upper(r10, r10);
    let (rm, shifts) = nrmx(ar);
    let c_r = 51 - shifts;
    let (sign, y, c) = match (k + offset).rem_euclid(4) {
        q @ (0 | 2) => {
            let zps = horner(&SIN_P, z);
            let (y, sh) = nrmx(rm * E10 + zps * rm);
            (if q == 0 { sign_r } else { -sign_r }, y, c_r - sh)
        }
        q => {
            let zpc = horner(&COS_P, z);
            let (y, sh) = nrmx(E10 + zpc);
            (if q == 1 { 1 } else { -1 }, y, 60 - sh)
        }
    };
    pack(sign < 0, y, c)
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // 8-digit values of e and the like are the point
mod tests {
    use super::*;

    fn f(x: f64) -> Float8 {
        Float8::from_f64(x).unwrap()
    }

    #[test]
    fn shifts_round_and_truncate_on_the_magnitude() {
        assert_eq!(srt(-12345, 2), -123);
        assert_eq!(srd(-12350, 2), -124);
        assert_eq!(srd(12349, 2), 123);
        assert_eq!(nrmx(12), (1_200_000_000, 18));
        assert_eq!(nrmx(E10 * E10 - 1), (9_999_999_999, 0));
    }

    #[test]
    fn known_values() {
        assert_eq!(exp(f(1.0)).unwrap().to_f64(), 2.7182818);
        assert_eq!(exp(f(0.0)).unwrap().to_f64(), 1.0);
        assert_eq!(exp(f(-1.0)).unwrap().to_f64(), 0.36787944);
        assert_eq!(sin(f(0.5)).unwrap().to_f64(), 0.47942554);
        assert_eq!(cos(f(0.5)).unwrap().to_f64(), 0.87758256);
        assert_eq!(sin(f(-2.0)).unwrap().to_f64(), -0.90929743);
        assert_eq!(cos(f(3.0)).unwrap().to_f64(), -0.98999250);
        assert_eq!(sin(f(1e-12)).unwrap().to_f64(), 1e-12);
        assert_eq!(cos(f(1e-12)).unwrap().to_f64(), 1.0);
    }

    #[test]
    fn stops_and_underflow() {
        assert_eq!(exp(f(113.0)), None);
        assert_eq!(exp(f(-118.0)), Some(Float8::ZERO));
        assert_eq!(sin(f(2e6)), None);
        assert_eq!(cos(f(-2e6)), None);
    }
}
