use biquinary::Word;
use mac::runtime::Routine;
use machine::IndexReg;
use runtime::*;
#[test]
fn dbg() {
    let mut s = Session::new(true).expect("library");
    let r: Routine = match std::env::var("R").unwrap_or_default().as_str() {
        "sin" => Routine::Sin,
        "cos" => Routine::Cos,
        "exp" => Routine::Exp,
        "log" => Routine::Log,
        "atan" => Routine::Arctan,
        "tan" => Routine::Tan,
        _ => Routine::Sqrt,
    };
    let x: f64 = std::env::var("X")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2.0);
    let m = &mut s.machine;
    m.write(0, Word::instruction(69, 1, r.entry()));
    m.write(1, Word::instruction(1, 0, 1));
    m.set_upper(encode_float_word(x));
    m.set_lower(Word::ZERO);
    m.set_ar(0);
    for _ in 0..400 {
        let rep = m.go(1);
        println!(
            "{:04} {:?} u={:?} l={:?} d={:?} a={} b={}",
            rep.stop.ic,
            m.program_register(),
            m.upper(),
            m.lower(),
            m.distributor(),
            m.index_register(IndexReg::A),
            m.index_register(IndexReg::B)
        );
        if rep.stop.kind != machine::StopKind::Limit {
            println!("{:?}", rep.stop);
            break;
        }
    }
}
