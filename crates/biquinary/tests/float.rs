//! The 653 floating-point operations (MACHINE.md §2.8): the spec's examples, the real FSB/FAM/FSM
//! behaviour, word times, and the host type `Float8`.

mod common;
use biquinary::float::{self, AddKind};
use biquinary::{Accumulator, Float8, FloatError, Word};
use common::w;

/// Run a floating add of `b` into an accumulator holding `a`: (upper, dist, overflow, S).
fn fadd(a: &str, b: &str, kind: AddKind) -> (String, String, bool, u32) {
    let mut acc = Accumulator::from_halves(w(a), Word::ZERO, w(a).is_negative());
    let mut dist = w(b);
    let o = float::add(&mut acc, &mut dist, kind).unwrap();
    assert!(acc.lower().is_zero());
    (
        acc.upper().to_string(),
        dist.to_string(),
        o.overflow,
        o.word_times,
    )
}

fn fmul(a: &str, b: &str) -> (String, bool) {
    let mut acc = Accumulator::from_halves(w(a), Word::ZERO, w(a).is_negative());
    let o = float::multiply(&mut acc, &w(b)).unwrap();
    (acc.upper().to_string(), o.overflow)
}

fn fdiv(a: &str, b: &str) -> (String, bool) {
    let mut acc = Accumulator::from_halves(w(a), Word::ZERO, w(a).is_negative());
    let o = float::divide(&mut acc, &w(b)).unwrap();
    (acc.upper().to_string(), o.overflow)
}

#[test]
fn fad_examples() {
    let r = fadd("2000000051", "1000000050", AddKind::Add);
    assert_eq!((r.0.as_str(), r.1.as_str()), ("2100000051+", "2000000051+"));
    // exchange (+2), one alignment place (+2): 9 + 4 = 13
    assert_eq!(r.3, 13);
    let r = fadd("1000000050", "2000000051", AddKind::Add);
    assert_eq!(
        (r.0.as_str(), r.1.as_str(), r.3),
        ("2100000051+", "2000000051+", 11)
    );
    assert_eq!(
        fadd("9000000050", "9000000050", AddKind::Add).0,
        "1800000051+"
    );
    assert_eq!(
        fadd("9999999950", "0000000650", AddKind::Add).0,
        "1000000151+"
    );
    assert_eq!(
        fadd("1000000051", "1234567850", AddKind::Add).0,
        "1123456851+"
    );
    // Cancellation: all-zero word, +2.
    let r = fadd("5000000050", "-5000000050", AddKind::Add);
    assert_eq!((r.0.as_str(), r.3), ("0000000000+", 9 + 4 + 2));
    // Normalisation: 3 shifts at 3 word times.
    let r = fadd("5000000050", "-4999000050", AddKind::Add);
    assert_eq!((r.0.as_str(), r.3), ("1000000047+", 9 + 4 + 9));
    assert_eq!(
        fadd("5000000050", "-4999000050", AddKind::Unnormalized).0,
        "0001000050+"
    );
    // k > 8 either way.
    assert_eq!(
        fadd("2000000050", "1000000060", AddKind::Add).0,
        "1000000060+"
    );
    let r = fadd("2000000060", "1000000050", AddKind::Add);
    assert_eq!((r.0.as_str(), r.1.as_str()), ("2000000060+", "2000000060+"));
}

#[test]
fn fad_overflow_and_underflow() {
    let r = fadd("9000000099", "9000000099", AddKind::Add);
    assert_eq!((r.0.as_str(), r.2), ("1800000000+", true));
    let mut acc = Accumulator::from_halves(w("5000000000"), Word::ZERO, false);
    let mut dist = w("-4999000000");
    let o = float::add(&mut acc, &mut dist, AddKind::Add).unwrap();
    assert_eq!(acc.upper().to_string(), "0001000000+");
    assert!(o.overflow && o.underflow);
}

#[test]
fn fsb_fam_fsm_real_653_behaviour() {
    // 2.0 − 0.1 = +1.9 (SIMH gives −1.9); the operand is negated before the exchange.
    let r = fadd("2000000051", "1000000050", AddKind::Subtract);
    assert_eq!((r.0.as_str(), r.1.as_str()), ("1900000051+", "2000000051+"));
    assert_eq!(
        fadd("1000000050", "2000000051", AddKind::Subtract).0,
        "1900000051-"
    );
    assert_eq!(
        fadd("5000000050", "2000000050", AddKind::Subtract).0,
        "3000000050+"
    );
    // k > 8 with the accumulator larger: the result is a, not −a.
    assert_eq!(
        fadd("2000000060", "1000000050", AddKind::Subtract).0,
        "2000000060+"
    );
    // k < −8: the result is −b.
    assert_eq!(
        fadd("2000000050", "1000000060", AddKind::Subtract).0,
        "1000000060-"
    );
    // FAM/FSM apply |.| to the operand, also when the accumulator's characteristic is larger.
    assert_eq!(
        fadd("1000000051", "-1000000051", AddKind::AddAbsolute).0,
        "2000000051+"
    );
    assert_eq!(
        fadd("1000000051", "-1000000051", AddKind::SubtractAbsolute).0,
        "0000000000+"
    );
    assert_eq!(
        fadd("-2000000051", "-1000000050", AddKind::AddAbsolute).0,
        "1900000051-"
    );
    assert_eq!(
        fadd("-2000000051", "1000000050", AddKind::SubtractAbsolute).0,
        "2100000051-"
    );
    assert_eq!(
        fadd("2000000051", "-1000000050", AddKind::SubtractAbsolute).0,
        "1900000051+"
    );
}

#[test]
fn fmp_examples() {
    assert_eq!(
        fmul("2000000051", "3000000051"),
        ("6000000051+".into(), false)
    );
    assert_eq!(
        fmul("-1500000051", "2500000050"),
        ("3750000050-".into(), false)
    );
    assert_eq!(
        fmul("3333333350", "3333333350"),
        ("1111111150+".into(), false)
    );
    assert_eq!(
        fmul("2000000051", "0000000051"),
        ("0000000000+".into(), false)
    );
    assert_eq!(
        fmul("5000000099", "5000000099"),
        ("2500000048+".into(), true)
    );
    assert_eq!(
        fmul("5000000001", "5000000001"),
        ("2500000052+".into(), true)
    );
    assert_eq!(
        fmul("9999999950", "1000000051"),
        ("9999999950+".into(), false)
    );
    // Rounding carries into a ninth digit: 0.10000001 × 0.9999999 = 0.099999999999999 → 0.1.
    let mut acc = Accumulator::from_halves(w("1000000150"), Word::ZERO, false);
    let o = float::multiply(&mut acc, &w("9999999050")).unwrap();
    assert_eq!(acc.upper().to_string(), "1000000050+");
    // 9 + 2 × 10 shifts + 18 × 2 additions + 2 (normalising shift) + 2 (carry shift)
    assert_eq!(o.word_times, 9 + 20 + 36 + 2 + 2);
}

#[test]
fn fdv_examples() {
    assert_eq!(
        fdiv("1000000051", "3000000051"),
        ("3333333350+".into(), false)
    );
    assert_eq!(
        fdiv("2000000051", "4000000051"),
        ("5000000050+".into(), false)
    );
    assert_eq!(
        fdiv("9000000051", "3000000051"),
        ("3000000051+".into(), false)
    );
    assert_eq!(
        fdiv("-1000000051", "8000000051"),
        ("1250000050-".into(), false)
    );
    assert_eq!(
        fdiv("0000000051", "8000000051"),
        ("0000000000+".into(), false)
    );
    let mut acc = Accumulator::from_halves(w("1000000051"), Word::ZERO, false);
    let before = acc;
    assert_eq!(
        float::divide(&mut acc, &w("0000000055")),
        Err(float::FloatDivideError::DivideByZero)
    );
    assert_eq!(acc, before);
}

#[test]
fn float8_conversions() {
    let x = Float8::from_f64(std::f64::consts::PI).unwrap();
    assert_eq!(x.word().to_string(), "3141592751+");
    assert_eq!(x.to_string(), "3.1415927e0");
    assert_eq!(x.to_f64(), 31415927e-7);
    assert_eq!("3.14159265".parse::<Float8>().unwrap(), x);
    // Half up, also on exact ties.
    assert_eq!(Float8::from_f64(123456785.0).unwrap().mantissa(), 12345679);
    assert_eq!(
        "0.123456785".parse::<Float8>().unwrap().mantissa(),
        12345679
    );
    assert_eq!(
        Float8::from_f64(99999999.5).unwrap().word().to_string(),
        "1000000059+"
    );
    assert_eq!(Float8::from_f64(0.0).unwrap(), Float8::ZERO);
    assert_eq!(Float8::from_f64(-0.0).unwrap(), Float8::ZERO);
    assert_eq!(Float8::ZERO.to_string(), "0");
    assert_eq!(
        "-1.25e-1".parse::<Float8>().unwrap().word().to_string(),
        "1250000050-"
    );
    assert_eq!(
        ".5E-3".parse::<Float8>().unwrap().to_string(),
        "5.0000000e-4"
    );
    assert_eq!("0.000".parse::<Float8>().unwrap(), Float8::ZERO);
    // Extreme exponents are range errors, not arithmetic overflow panics.
    for text in ["9.99999999e2147483647", "1e-2147483648", "1e99999999999"] {
        assert!(text.parse::<Float8>().is_err(), "{text}");
    }
    for bad in ["", "x", "1.2.3", "1e", "--1", "e5", "é", "1é"] {
        assert!(bad.parse::<Float8>().is_err(), "{bad:?}");
    }
    assert_eq!(Float8::from_f64(1e49), Err(FloatError::Overflow));
    assert_eq!(Float8::from_f64(1e-52), Err(FloatError::Underflow));
    assert_eq!(Float8::from_f64(f64::NAN), Err(FloatError::NotFinite));
    assert!(Float8::from_f64(9.9999999e48).is_ok());
    assert!(Float8::from_f64(1e-51).is_ok());
}

#[test]
fn float8_arithmetic_matches_the_emulated_ops() {
    let f = |s: &str| s.parse::<Float8>().unwrap();
    assert_eq!(
        f("1").div(f("3")).unwrap().word().to_string(),
        "3333333350+"
    );
    assert_eq!(f("2").sub(f("0.1")).unwrap().to_string(), "1.9000000e0");
    assert_eq!(f("2").mul(f("3")).unwrap().to_f64(), 6.0);
    assert_eq!(f("0.1").add(f("2")).unwrap().to_f64(), 2.1);
    assert_eq!(f("1").div(Float8::ZERO), Err(FloatError::DivideByZero));
    assert_eq!(f("5e48").mul(f("5e48")), Err(FloatError::Overflow));
    assert_eq!(f("5e-50").mul(f("5e-50")), Err(FloatError::Underflow));
    assert_eq!(f("9e48").add(f("9e48")), Err(FloatError::Overflow));
    assert_eq!(f("1.5e-51").sub(f("1.4e-51")), Err(FloatError::Underflow));
    assert_eq!(f("7").sub(f("7")).unwrap(), Float8::ZERO);
    assert_eq!(-f("-7"), f("7"));
    assert_eq!(-Float8::ZERO, Float8::ZERO);
    assert_eq!(f("-7").abs(), f("7"));
}

/// FDV's digit loop literally on integers (MACHINE.md §2.8), then round and normalise.
fn literal_fdv(ma: i128, mb: i128, mut c: i32) -> (i128, i32, u64) {
    let (mut u, mut l, mut subs) = (ma, 0i128, 0u64);
    for digit in 1..=10 {
        while u >= mb {
            u -= mb;
            l += 10;
            subs += 1;
        }
        if digit == 10 {
            break;
        }
        if digit == 9 && l >= 1_000_000_000 {
            c += 1;
            break;
        }
        u = u * 10 + l / 1_000_000_000;
        l = l % 1_000_000_000 * 10;
    }
    let mut x = l;
    if x < 1_000_000_000 {
        x *= 10;
        c -= 1;
    }
    let mut m = x / 100 + (x / 10 % 10 >= 5) as i128;
    if m == 100_000_000 {
        m = 10_000_000;
        c += 1;
    }
    while m != 0 && m < 10_000_000 && c > 0 {
        m *= 10;
        c -= 1;
    }
    (m, c, subs)
}

#[test]
fn fdv_by_an_unnormalised_divisor_is_literal_and_fast() {
    for (a, b) in [("9999999950", "0000000150"), ("1234567850", "0000003750")] {
        let mut acc = Accumulator::from_halves(w(a), Word::ZERO, false);
        let start = std::time::Instant::now();
        let o = float::divide(&mut acc, &w(b)).unwrap();
        assert!(
            start.elapsed().as_secs_f64() < 0.5,
            "block subtraction keeps this fast"
        );
        let ma = w(a).magnitude().unwrap() as i128 / 100;
        let mb = w(b).magnitude().unwrap() as i128 / 100;
        let (m, c, subs) = literal_fdv(ma, mb, 50);
        let want = Word::from_magnitude(false, (m * 100 + c as i128) as u64).unwrap();
        assert_eq!(acc.upper(), want, "{a} / {b}");
        assert!(o.word_times as u64 >= 25 + 18 * subs);
    }
}

#[test]
fn fdv_word_times() {
    // 25 + 18 per subtraction + 2 per shift (MACHINE.md §2.8).
    for (a, b, wt) in [
        ("1000000051", "3000000051", 25 + 18 * 27 + 2 * 9),
        ("9000000051", "3000000051", 25 + 18 * 3 + 2 * 8),
        ("2000000051", "4000000051", 25 + 18 * 5 + 2 * 9),
        ("-1000000051", "8000000051", 25 + 18 * 8 + 2 * 9),
    ] {
        let mut acc = Accumulator::from_halves(w(a), Word::ZERO, w(a).is_negative());
        assert_eq!(
            float::divide(&mut acc, &w(b)).unwrap().word_times,
            wt,
            "{a} / {b}"
        );
    }
}
