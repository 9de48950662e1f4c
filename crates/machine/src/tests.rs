//! Unit tests of the instruction cycle on small hand-made programs.

use super::*;

fn w(s: &str) -> Word {
    s.parse().unwrap()
}

/// A 2K machine with `program` (address, word) loaded and AR at `start`.
fn machine(config: Config, program: &[(u16, &str)], start: u16) -> Machine {
    let mut m = Machine::new(config);
    for &(a, word) in program {
        assert!(m.write(a, w(word)));
    }
    m.set_ar(start);
    m
}

#[test]
fn timing_examples_of_section_3_2() {
    for (hlt_at, expect) in [(7u16, 57u64), (8, 58), (6, 106)] {
        let ia = format!("60005000{hlt_at:02}");
        let mut m = machine(Config::default(), &[(0, &ia), (hlt_at, "0100000000")], 0);
        let r = m.go(100);
        assert_eq!(r.stop.kind, StopKind::Programmed);
        assert_eq!(r.word_times, expect, "HLT at {hlt_at}");
    }
    for (da, expect) in [(20u16, 71u64), (2, 121)] {
        let stl = format!("2000{da:02}0021");
        let mut m = machine(Config::default(), &[(0, &stl), (21, "0100000000")], 0);
        let r = m.go(100);
        assert_eq!(r.stop.kind, StopKind::Programmed);
        assert_eq!(r.word_times, expect, "STL {da}");
    }
}

#[test]
fn a_stored_instruction_replaces_the_decoded_one() {
    // 0000 LDD 0100; 0001 STD 0002; 0002 HLT (first 0100 0000 0000, then the word from 0100)
    let mut m = machine(
        Config::default(),
        &[
            (0, "6901000001"),
            (1, "2400020002"),
            (2, "0100000000"),
            (100, "0112340000-"),
        ],
        2,
    );
    assert_eq!(m.go(10).stop.ar, 0);
    m.set_ar(0);
    let r = m.go(10);
    assert_eq!((r.stop.kind, r.stop.ar), (StopKind::Programmed, 1234));
    assert_eq!(m.program_register(), w("0112340000-"));
    assert_eq!(r.stop.instruction, Some(w("0112340000-")));
}

#[test]
fn program_register_holds_developed_addresses() {
    let config = Config {
        storage_unit: true,
        ..Config::default()
    };
    let mut m = machine(config, &[(0, "0121000000")], 0);
    m.set_index_register(IndexReg::A, 5);
    let r = m.go(10);
    assert_eq!((r.stop.kind, r.stop.ar), (StopKind::Programmed, 105));
    assert_eq!(m.program_register(), w("0101050000"));
    assert_eq!(r.stop.instruction, Some(w("0121000000")));
}

#[test]
fn invalid_accumulator_digit_names_the_register() {
    use crate::accumulator::Fault;
    let m = Machine::new(Config::default());
    let e = biquinary::InvalidDigit {
        position: 20,
        code: 0,
    };
    assert_eq!(
        m.fault_stop(100, Fault::Accumulator(e)),
        StopKind::Validity {
            address: 8003,
            position: 10
        }
    );
}

#[test]
fn an_operand_the_core_finds_invalid_stops_before_the_instruction_counts() {
    for (op, config) in [
        (10u8, Config::default()),
        (19, Config::default()),
        (14, Config::default()),
        (
            32,
            Config {
                storage_unit: true,
                ..Config::default()
            },
        ),
    ] {
        let ins = format!("{op:02}01000002");
        let mut m = machine(config, &[(1, &ins), (2, "0100000000"), (100, "55")], 1);
        m.inject_fault(100, 2, 0b1100000).unwrap();
        m.set_distributor(w("7"));
        let r = m.go(10);
        assert_eq!(
            r.stop.kind,
            StopKind::Validity {
                address: 100,
                position: 2
            },
            "op {op}"
        );
        assert_eq!((r.instructions, r.stop.ic), (0, 1), "op {op}");
        assert_eq!(m.distributor(), w("7"), "op {op}");
    }
}

#[test]
fn an_invalid_ias_operand_leaves_the_ring() {
    let config = Config {
        storage_unit: true,
        ..Config::default()
    };
    let mut m = machine(config, &[(1, "6090070002"), (2, "0100000000")], 1);
    m.inject_fault(9007, 4, 0).unwrap();
    let r = m.go(10);
    assert_eq!(
        r.stop.kind,
        StopKind::Validity {
            address: 9007,
            position: 4
        }
    );
    assert_eq!(m.ias_ring(), 0);
}

#[test]
fn a_go_in_pieces_is_the_go_uncut() {
    // a loop that punches (PCH 0027), adds and branches, with the drum timing on: cut into pieces
    // of 7 instructions, the machine ends in the same state, with the same counts and cards
    let program = [
        (0, "7100270001"), // 0000 PCH 0027 -> 0001
        (1, "1000300004"), // 0001 AU 0030 -> 0004
        (4, "4600090000"), // 0004 BMI 0009 else 0000 (never minus: loops)
        (30, "0000000001"),
    ];
    let config = Config::default();
    let mut whole = machine(config, &program, 0);
    whole.set_punch(Wiring::EightWord);
    let mut cut = whole.clone();
    let r1 = whole.go(1000);
    let mut calls = 0;
    let mut cards = Vec::new();
    let (r2, ended) = cut.go_in_pieces(1000, 7, |m| {
        calls += 1;
        cards.extend(m.take_punched());
        std::ops::ControlFlow::Continue(())
    });
    cards.extend(cut.take_punched());
    assert!(!ended);
    assert!(calls > 100, "{calls}");
    assert_eq!(r1, r2);
    assert_eq!(cards, whole.take_punched());
    assert_eq!(cut, whole);
    // `between` can end the run
    let mut m = machine(config, &program, 0);
    m.set_punch(Wiring::EightWord);
    let (r, ended) = m.go_in_pieces(1000, 10, |_| std::ops::ControlFlow::Break(()));
    assert!(ended);
    assert_eq!((r.stop.kind, r.instructions), (StopKind::Limit, 10));
}

#[test]
fn pieces_of_changing_length_are_the_go_uncut() {
    // the same loop, cut into pieces of 1, 2, 3, ... instructions (a card limit shrinks them)
    let program = [
        (0, "7100270001"), // 0000 PCH 0027 -> 0001
        (1, "1000300004"), // 0001 AU 0030 -> 0004
        (4, "4600090000"), // 0004 BMI 0009 else 0000
        (30, "0000000001"),
    ];
    let mut whole = machine(Config::default(), &program, 0);
    whole.set_punch(Wiring::EightWord);
    let mut cut = whole.clone();
    let r1 = whole.go(500);
    let mut n = 0;
    let mut cards = Vec::new();
    let (r2, ended) = cut.go_in_sized_pieces(
        500,
        |_| {
            n += 1;
            n
        },
        &mut crate::NoObserver,
        |m| {
            cards.extend(m.take_punched());
            std::ops::ControlFlow::Continue(())
        },
    );
    cards.extend(cut.take_punched());
    assert!(!ended);
    assert!(n > 20, "{n}");
    assert_eq!(r1, r2);
    assert_eq!(cards, whole.take_punched());
    assert_eq!(cut, whole);
}

/// How a run of `m` from 0000 stops.
fn run_from_zero(m: &mut Machine) -> StopKind {
    m.set_ar(0);
    m.go(100).stop.kind
}

#[test]
fn an_operand_that_passed_the_check_is_checked_again_after_a_write() {
    // 0000 RAU 0100; 0001 AUP 0100; 0002 HLT
    let mut m = machine(
        Config::default(),
        &[
            (0, "6001000001"),
            (1, "1001000002"),
            (2, "0100000000"),
            (100, "0000000005"),
        ],
        0,
    );
    assert!(!m.drum.operand_checked(100), "a deposit is not known valid");
    assert_eq!(run_from_zero(&mut m), StopKind::Programmed);
    assert_eq!(m.acc.upper(), w("0000000010"));
    assert!(m.drum.operand_checked(100), "read and checked");
    // A fault written into the word after it passed: found at the next read.
    m.inject_fault(100, 3, 0).unwrap();
    assert!(!m.drum.operand_checked(100));
    let stop = run_from_zero(&mut m);
    assert_eq!(
        stop,
        StopKind::Validity {
            address: 100,
            position: 3
        }
    );
    // Nor is a word that failed remembered as checked.
    assert!(!m.drum.operand_checked(100));
    assert_eq!(run_from_zero(&mut m), stop);
}

#[test]
fn a_stored_accumulator_half_is_known_valid_until_its_next_write() {
    // 0000 RAU 0100; 0001 STU 0101; 0002 STL 0102; 0003 HLT
    let program = [
        (0, "6001000001"),
        (1, "2101010002"),
        (2, "2001020003"),
        (3, "0100000000"),
        (100, "0000000042-"),
    ];
    let mut m = machine(Config::default(), &program, 0);
    assert_eq!(run_from_zero(&mut m), StopKind::Programmed);
    assert!(m.drum.operand_checked(101) && m.drum.operand_checked(102));
    assert_eq!(m.read(101), Some(w("0000000042-")));
    // 0000 RAU 0101, after a fault in its sign.
    m.write(0, w("6001010003"));
    m.inject_fault(101, 0, 0b11).unwrap();
    assert_eq!(
        run_from_zero(&mut m),
        StopKind::Validity {
            address: 101,
            position: 0
        }
    );
    // An accumulator not known valid (built from a word with a bad digit) stores words that
    // are checked when read.
    let bad = w("0000000007").with_digit(2, biquinary::Digit::from_code(0b1111111));
    m.acc.deposit(bad, true);
    assert!(!m.acc.core().known_valid());
    m.write(0, w("2101030003")); // 0000 STU 0103
    run_from_zero(&mut m);
    assert!(!m.drum.operand_checked(103));
}
