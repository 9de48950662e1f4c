//! Cross-check of the machine's fixed-point arithmetic (binary, SIMH's algorithm) against the
//! `biquinary` crate's digit-serial accumulator (an independent implementation of the same
//! MACHINE.md rules): random accumulators and operands, every fixed-point op, same halves, same
//! overflow indicator, and execution times consistent with the core's outcome counts.

use biquinary::{Accumulator, Word};
use machine::{Config, Machine, StopKind};
use proptest::prelude::*;

fn magnitude() -> impl Strategy<Value = u64> {
    prop_oneof![
        Just(0u64),
        Just(9_999_999_999u64),
        0u64..10,
        0u64..100_000,
        0u64..10_000_000_000,
    ]
}

fn word(negative: bool, m: u64) -> Word {
    Word::from_magnitude(negative, m).unwrap()
}

/// Run op `op` with DA `da` at 0001 on a machine with the given accumulator and operand at
/// 0100. The HLT that follows sits at the drum position where the machine is ready if the op
/// took `s` execution word times (MACHINE.md §2's S column), so the word times of the run
/// check S exactly: R ops execute at word time 50 (p = 0), the others at word time 1 (p = 1).
fn machine_run_timed(
    op: u8,
    da: u16,
    neg: bool,
    up: u64,
    lo: u64,
    operand: Word,
    s: u32,
) -> (Machine, machine::RunReport) {
    let exec = if matches!(op, 30 | 31 | 35 | 36) {
        1
    } else {
        50
    };
    // HLT where the machine is ready after S word times: found at once (ready <= exec + S + 1);
    // HLT one position earlier: missed, found a revolution later (ready > exec + S).
    let mut result = None;
    for (early, expect) in [(0u32, exec + s + 1), (1, exec + s + 50)] {
        let hlt = 200 + ((exec + s + 1 - early) % 50) as u16;
        let mut m = Machine::new(Config::default());
        m.write(1, Word::instruction(op, da, hlt));
        m.write(hlt, Word::instruction(1, 0, 0));
        m.write(100, operand);
        m.set_upper(word(neg, up));
        m.set_lower(word(neg, lo));
        m.set_ar(1);
        let r = m.go(10);
        if r.stop.kind == StopKind::Programmed {
            assert_eq!(r.word_times, expect as u64, "op {op}: S = {s} expected");
        }
        result.get_or_insert((m, r));
    }
    result.unwrap()
}

/// Run op `op` with DA 0100 at 0001 on a machine with the given accumulator and operand.
fn machine_run(
    op: u8,
    da: u16,
    neg: bool,
    up: u64,
    lo: u64,
    operand: Word,
) -> (Machine, machine::RunReport) {
    let mut m = Machine::new(Config::default());
    m.write(1, Word::instruction(op, da, 2));
    m.write(2, Word::instruction(1, 0, 0));
    m.write(100, operand);
    m.set_upper(word(neg, up));
    m.set_lower(word(neg, lo));
    m.set_ar(1);
    let r = m.go(10);
    (m, r)
}

fn halves(a: &Accumulator) -> (Word, Word) {
    (a.upper(), a.lower())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn add_family(neg: bool, up in magnitude(), lo in magnitude(), oneg: bool, om in magnitude(),
                  which in 0usize..6) {
        let (op, upper, negate, absolute) = [
            (10u8, true, false, false), (11, true, true, false), (15, false, false, false),
            (16, false, true, false), (17, false, false, true), (18, false, true, true),
        ][which];
        let operand = word(oneg, om);
        let (m, r) = machine_run(op, 100, neg, up, lo, operand);
        prop_assert_eq!(r.stop.kind, StopKind::Programmed);
        let mut core = Accumulator::from_halves(word(false, up), word(false, lo), neg);
        let mut o = operand;
        if absolute { o = o.abs(); }
        if negate { o = o.negated(); }
        let out = core.add(o, upper).unwrap();
        prop_assert_eq!((m.upper(), m.lower()), halves(&core));
        prop_assert_eq!(m.overflow(), out.overflow);
        // p = 0 (even): AU/SU 5 + 1, AL… 5 + 0; +2 when complemented; 0 for the −0 shortcut
        let s = if out.minus_zero_shortcut { 0 } else { 5 + upper as u32 + 2 * out.complemented as u32 };
        machine_run_timed(op, 100, neg, up, lo, operand, s);
    }

    #[test]
    fn multiply(neg: bool, up in magnitude(), lo in magnitude(), oneg: bool, om in magnitude()) {
        let operand = word(oneg, om);
        let (m, r) = machine_run(19, 100, neg, up, lo, operand);
        prop_assert_eq!(r.stop.kind, StopKind::Programmed);
        let mut core = Accumulator::from_halves(word(false, up), word(false, lo), neg);
        let out = core.multiply(operand).unwrap();
        prop_assert_eq!((m.upper(), m.lower()), halves(&core));
        prop_assert_eq!(m.overflow(), out.overflow);
        let special = up == 0 && lo == 1 && !neg && operand == Word::MINUS_ZERO;
        if !special {
            machine_run_timed(19, 100, neg, up, lo, operand, 4 + 20 + 18 * out.additions);
        }
    }

    #[test]
    fn divide(neg: bool, up in magnitude(), lo in magnitude(), oneg: bool, om in magnitude(), round: bool) {
        let operand = word(oneg, om);
        let (m, r) = machine_run(if round { 64 } else { 14 }, 100, neg, up, lo, operand);
        let mut core = Accumulator::from_halves(word(false, up), word(false, lo), neg);
        match core.divide(operand, round) {
            Ok(out) => {
                prop_assert_eq!(r.stop.kind, StopKind::Programmed);
                prop_assert_eq!((m.upper(), m.lower()), halves(&core));
                machine_run_timed(if round { 64 } else { 14 }, 100, neg, up, lo, operand, 64 + 18 * out.subtractions);
            }
            Err(_) => prop_assert_eq!(r.stop.kind, StopKind::Overflow),
        }
    }

    #[test]
    fn shifts(neg: bool, up in magnitude(), lo in magnitude(), n in 0u16..10, which in 0usize..4) {
        let op = [30u8, 31, 35, 36][which];
        let (m, r) = machine_run(op, n, neg, up, lo, Word::ZERO);
        prop_assert_eq!(r.stop.kind, StopKind::Programmed);
        let mut core = Accumulator::from_halves(word(false, up), word(false, lo), neg);
        let mut ov = false;
        // p = 1 (odd): 3 (SRD 4) + 1 + 2 per place (SRD: the DA digit; SCT: places shifted)
        let mut s = 4 + 2 * n as u32;
        match op {
            30 => core.shift_right(n as u32).unwrap(),
            31 => {
                core.shift_right_round(n as u32).unwrap();
                s += 1;
            }
            35 => core.shift_left(n as u32).unwrap(),
            _ => {
                let out = core.shift_left_and_count(n as u32).unwrap();
                ov = out.overflow;
                s = 4 + 2 * out.shifts;
            }
        }
        prop_assert_eq!((m.upper(), m.lower()), halves(&core));
        prop_assert_eq!(m.overflow(), ov);
        machine_run_timed(op, n, neg, up, lo, Word::ZERO, s);
    }
}
