use biquinary::Word;
use mac::runtime::Routine;
use runtime::*;

#[test]
fn smoke() {
    let mut s =
        Session::new(true, &[Routine::Float, Routine::Fix, Routine::Sqrt]).expect("library");
    for n in [1i64, -7, 123456789, 9999999999, 100] {
        let r = s.call(Routine::Float, Word::ZERO, Word::from_i64(n).unwrap(), None);
        println!(
            "float {n} -> {:?} {} {:?} lower {:?} c {} wt {}",
            r.upper,
            decode_float_word(r.upper),
            r.stop,
            r.lower,
            r.index_c,
            r.word_times
        );
    }
    for x in [2.0, 0.25, 10.0, 1e-5, 3.0, 99999999.0] {
        let r = s.call_float(Routine::Sqrt, encode_float_word(x));
        println!(
            "sqrt {x} -> {} {:?} wt {}",
            decode_float_word(r.upper),
            r.stop.kind,
            r.word_times
        );
    }
    for x in [2.5, -1234.5678, 0.5, 9.9e9, 1e10] {
        let r = s.call_float(Routine::Fix, encode_float_word(x));
        println!("fix {x} -> {:?} {:?}", r.lower, r.stop);
    }
}
