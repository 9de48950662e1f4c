//! The calling convention and the domain errors: every routine returns through the caller's
//! next instruction with index register C preserved; domain errors stop with the routine's
//! error code (mac::runtime::Routine::error_stop); FLOAT and FIX are exact conversions.

mod common;

use biquinary::Word;
use common::Lcg;
use mac::runtime::Routine;
use runtime::{decode_float_word, encode_float_word, Session, NOT_LOADED_STOP};

fn f(x: f64) -> Word {
    encode_float_word(x)
}

fn stop_code(s: &mut Session, r: Routine, x: f64, arg2: Option<f64>) -> Option<u16> {
    let res = s.call(r, f(x), Word::ZERO, arg2.map(f));
    assert_eq!(
        res.stop.kind,
        machine::StopKind::Programmed,
        "{r:?}({x}): {:?}",
        res.stop
    );
    res.error_code()
}

#[test]
fn domain_errors_stop_with_the_routine_code() {
    let cases: [(Routine, f64, Option<f64>); 12] = [
        (Routine::Fix, 1e10, None),
        (Routine::Fix, -2.5e11, None),
        (Routine::Sqrt, -1.0, None),
        (Routine::Sin, 1.5e6, None),
        (Routine::Cos, -2e6, None),
        (Routine::Tan, 1.1e6, None),
        (Routine::Atan2, 0.0, Some(0.0)),
        (Routine::Exp, 112.82667, None),
        (Routine::Exp, 1000.0, None),
        (Routine::Log, 0.0, None),
        (Routine::Log, -3.0, None),
        (Routine::Log, -0.0, None),
    ];
    for (r, x, a) in cases {
        let mut s = Session::new(false, &[r]).unwrap();
        assert_eq!(
            stop_code(&mut s, r, x, a),
            r.error_stop(),
            "{r:?}({x}, {a:?})"
        );
    }
    // just inside the domains: no stop
    for (r, x, a) in [
        (Routine::Fix, 9_999_999_900.0, None),
        (Routine::Sqrt, 0.0, None),
        (Routine::Sin, 1e6, None),
        (Routine::Tan, -1e6, None),
        (Routine::Exp, 112.82666, None),
        (Routine::Exp, -1000.0, None),
        (Routine::Atan2, 0.0, Some(-1.0)),
    ] {
        let mut s = Session::new(false, &[r]).unwrap();
        assert_eq!(stop_code(&mut s, r, x, a), None, "{r:?}({x}, {a:?})");
    }
}

#[test]
fn pow_domain() {
    let mut s = Session::new(false, &[Routine::Pow]).unwrap();
    for (x, y) in [(-2.0, 0.5), (0.0, -1.0), (0.0, 0.0), (10.0, 60.0)] {
        assert_eq!(
            stop_code(&mut s, Routine::Pow, x, Some(y)),
            Some(108),
            "{x}**{y}"
        );
    }
    let r = s.call(Routine::Pow, f(0.0), Word::ZERO, Some(f(2.5)));
    assert!(r.returned() && r.upper.is_zero());
}

#[test]
fn routines_not_loaded_stop_with_0199() {
    let mut s = Session::new(false, &[Routine::Sqrt]).unwrap();
    let r = s.call(Routine::Exp, f(1.0), Word::ZERO, None);
    assert_eq!(r.error_code(), Some(NOT_LOADED_STOP));
}

#[test]
fn float_is_exact_and_rounds_half_up() {
    let mut s = Session::new(false, &[Routine::Float]).unwrap();
    let mut g = Lcg::new(7);
    let mut ns: Vec<i64> = vec![
        0,
        1,
        -1,
        9,
        10,
        99_999_999,
        100_000_000,
        123_456_785,
        9_999_999_949,
        9_999_999_950,
        -9_999_999_999,
    ];
    for _ in 0..3000 {
        let digits = 1 + (g.next_f64() * 10.0) as u32;
        let v = (g.next_f64() * 10f64.powi(digits as i32)) as i64;
        ns.push(if g.next_f64() < 0.5 { -v } else { v });
    }
    for n in ns {
        let r = s.call(Routine::Float, Word::ZERO, Word::from_i64(n).unwrap(), None);
        assert!(r.returned() && r.lower.is_zero() && r.index_c == 1234);
        // exact expectation: round |n| to 8 digits half up
        let a = n.unsigned_abs();
        let d = if a == 0 { 0 } else { a.ilog10() + 1 };
        let want = if d <= 8 {
            a as f64
        } else {
            let k = 10u64.pow(d - 8);
            (((a + k / 2) / k) * k) as f64
        };
        let want = if n < 0 { -want } else { want };
        assert_eq!(
            decode_float_word(r.upper),
            want,
            "FLOAT({n}) = {:?}",
            r.upper
        );
    }
}

#[test]
fn fix_truncates_toward_zero() {
    let mut s = Session::new(false, &[Routine::Fix]).unwrap();
    let mut g = Lcg::new(8);
    for _ in 0..3000 {
        let x = g.log_uniform(1e-3, 9.9e9, true);
        let w = f(x);
        let x8 = decode_float_word(w);
        let r = s.call(Routine::Fix, w, Word::ZERO, None);
        assert!(r.returned() && r.upper.is_zero() && r.index_c == 1234);
        let got = r.lower.to_i64().unwrap();
        assert_eq!(got, x8.trunc() as i64, "FIX({x8})");
    }
}

#[test]
fn every_routine_preserves_index_c() {
    let all = [
        Routine::Sqrt,
        Routine::Sin,
        Routine::Cos,
        Routine::Tan,
        Routine::Arctan,
        Routine::Atan2,
        Routine::Exp,
        Routine::Log,
        Routine::Pow,
        Routine::RdNew,
        Routine::PcEnd,
    ];
    for r in all {
        let mut s = Session::new(false, &[r]).unwrap();
        let res = s.call(r, f(0.7), Word::ZERO, Some(f(1.3)));
        assert!(res.returned(), "{r:?}: {:?}", res.stop);
        assert_eq!(res.index_c, 1234, "{r:?}");
    }
}

#[test]
fn atan2_special_arguments_in_every_variant() {
    use runtime::Variant;
    for v in [Variant::Accurate, Variant::CompactArctan] {
        let mut s = Session::with_variant(false, &[Routine::Atan2], v).unwrap();
        let pi = std::f64::consts::PI;
        for (y, x, want) in [
            (1.0_f64, 0.0_f64, pi / 2.0),
            (-2.5e-30, 0.0, -pi / 2.0),
            (0.0, 3.0, 0.0),
            (0.0, -3.0, pi),
            (1.0, 1.0, pi / 4.0),
            (-7.0, -7.0, -3.0 * pi / 4.0),
            (1e-45, 1e40, 0.0), // underflow: +0
            (-1e-45, -1e40, -pi),
        ] {
            let res = s.call(Routine::Atan2, f(y), Word::ZERO, Some(f(x)));
            assert!(res.returned(), "{v:?} atan2({y}, {x}): {:?}", res.stop);
            let got = runtime::decode_float_word(res.upper);
            let tol = if want.abs() < 1e-50 {
                1e-50
            } else {
                2e-8 * want.abs()
            };
            assert!((got - want).abs() <= tol, "{v:?} atan2({y}, {x}) = {got}");
        }
        assert_eq!(
            stop_code(&mut s, Routine::Atan2, 0.0, Some(0.0)),
            Routine::Atan2.error_stop()
        );
    }
}

#[test]
fn log_of_one_and_its_neighbours() {
    let mut s = Session::new(false, &[Routine::Log]).unwrap();
    for (x, want) in [
        (1.0, 0.0),
        (0.99999999, -1.000000005e-8),
        (1.0000001, 9.9999995e-8),
        (10.0, std::f64::consts::LN_10),
        (0.1, -std::f64::consts::LN_10),
    ] {
        let res = s.call(Routine::Log, f(x), Word::ZERO, None);
        assert!(res.returned(), "LOG({x}): {:?}", res.stop);
        let got = decode_float_word(res.upper);
        assert_eq!(res.upper, encode_float_word(want), "LOG({x}) = {got}");
    }
}
