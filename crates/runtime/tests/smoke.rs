//! A first end-to-end check: a few calls of FLOAT, SQRT and FIX with known results.

use biquinary::Word;
use mac::runtime::Routine;
use runtime::*;

#[test]
fn smoke() {
    let mut s =
        Session::new(true, &[Routine::Float, Routine::Fix, Routine::Sqrt]).expect("library");
    for (n, want) in [
        (1i64, 1.0),
        (-7, -7.0),
        (123456789, 123456790.0),
        (9999999999, 1e10),
    ] {
        let r = s.call(Routine::Float, Word::ZERO, Word::from_i64(n).unwrap(), None);
        assert!(r.returned());
        assert_eq!(decode_float_word(r.upper), want, "FLOAT({n})");
    }
    for (x, want) in [
        (3.0, 1.7320508),
        (0.25, 0.5),
        (1e-5, 0.0031622777),
        (99999999.0, 9999.9999),
    ] {
        let r = s.call_float(Routine::Sqrt, encode_float_word(x));
        assert_eq!(decode_float_word(r.upper), want, "SQRT({x})");
    }
    for (x, want) in [
        (2.5, 2i64),
        (-1234.5678, -1234),
        (0.5, 0),
        (9.9e9, 9_900_000_000),
    ] {
        let r = s.call_float(Routine::Fix, encode_float_word(x));
        assert_eq!(r.lower.to_i64().unwrap(), want, "FIX({x})");
    }
    let r = s.call_float(Routine::Fix, encode_float_word(1e10));
    assert_eq!(r.error_code(), Some(101));
}
