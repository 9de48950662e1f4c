//! Per-op-code tests on small programs. Expected values come from MACHINE.md (SIMH's documented
//! behaviour and examples) or, for the 653 deviations, from hand calculation of the real 653's
//! result — never from this emulator's own output.

use biquinary::Word;
use cards::{Card, Wiring};
use machine::{Config, DrumSize, IndexReg, Machine, RunReport, StopKind};

const REGS: [IndexReg; 3] = [IndexReg::A, IndexReg::B, IndexReg::C];

fn w(s: &str) -> Word {
    s.parse().unwrap()
}

fn ins(op: u8, da: u16, ia: u16) -> Word {
    Word::instruction(op, da, ia)
}

fn basic() -> Config {
    Config::default()
}

fn full() -> Config {
    Config {
        storage_unit: true,
        table_lookup_equal: true,
        ..Config::default()
    }
}

/// A machine with `prog` (address, word) loaded, AR at its first address, then `setup`.
fn loaded(config: Config, prog: &[(u16, Word)], setup: impl FnOnce(&mut Machine)) -> Machine {
    let mut m = Machine::new(config);
    for &(a, word) in prog {
        assert!(m.write(a, word), "write {a}");
    }
    m.set_ar(prog[0].0);
    setup(&mut m);
    m
}

/// Load `prog` (address, word), start at its first address, run.
fn run(
    config: Config,
    prog: &[(u16, Word)],
    setup: impl FnOnce(&mut Machine),
) -> (Machine, RunReport) {
    let mut m = loaded(config, prog, setup);
    let r = m.go(10_000);
    (m, r)
}

/// Run one instruction at 0001 followed by HLT at its IA 0002.
fn one(config: Config, i: Word, setup: impl FnOnce(&mut Machine)) -> (Machine, RunReport) {
    run(config, &[(1, i), (2, ins(1, 0, 0))], setup)
}

fn halted_at_2(r: &RunReport) {
    assert_eq!(r.stop.kind, StopKind::Programmed, "{}", r.stop);
    assert_eq!(r.stop.ic, 2, "{}", r.stop);
}

// ---------------------------------------------------------------- fixed point

#[test]
fn reset_and_add_family() {
    // RAU −42 → upper −42, lower +0 (MACHINE.md §2.1; vector "RAU negative")
    let (m, r) = one(basic(), ins(60, 100, 2), |m| {
        m.write(100, w("-42"));
    });
    halted_at_2(&r);
    assert_eq!((m.upper(), m.lower()), (w("-42"), Word::ZERO));
    // AU then SU of the same value gives +0, not −0
    let (m, r) = run(
        basic(),
        &[
            (1, ins(10, 100, 2)),
            (2, ins(11, 100, 3)),
            (3, ins(1, 0, 0)),
        ],
        |m| {
            m.write(100, w("5"));
        },
    );
    assert_eq!(r.stop.kind, StopKind::Programmed);
    assert_eq!((m.upper(), m.lower()), (Word::ZERO, Word::ZERO));
    // AML / SML / RAM / RSM take the magnitude
    for (op, expect) in [(17u8, "15"), (18, "5"), (67, "5"), (68, "-5")] {
        let (m, r) = one(basic(), ins(op, 100, 2), |m| {
            m.write(100, w("-5"));
            m.set_lower(w("10"));
        });
        halted_at_2(&r);
        assert_eq!(m.lower(), w(expect), "op {op}");
    }
    // RSL −123 → +123; RAL keeps the sign
    let (m, _) = one(basic(), ins(66, 100, 2), |m| {
        m.write(100, w("-123"));
    });
    assert_eq!(m.lower(), w("123"));
    let (m, _) = one(basic(), ins(65, 100, 2), |m| {
        m.write(100, w("-123"));
    });
    assert_eq!(m.lower(), w("-123"));
    // AL carries into the upper half; SL below zero
    let (m, _) = one(basic(), ins(15, 100, 2), |m| {
        m.write(100, w("1"));
        m.set_lower(w("9999999999"));
    });
    assert_eq!((m.upper(), m.lower()), (w("1"), Word::ZERO));
    let (m, _) = one(basic(), ins(16, 100, 2), |m| {
        m.write(100, w("5"));
    });
    assert_eq!(m.lower(), w("-5"));
}

#[test]
fn overflow_indicator_and_overflow_stop_switch() {
    // upper 9999999999 + 1 → 0 with OV; the machine continues with the switch on SENSE
    let (m, r) = one(basic(), ins(10, 100, 2), |m| {
        m.write(100, w("1"));
        m.set_upper(w("9999999999"));
    });
    halted_at_2(&r);
    assert!(m.overflow());
    assert_eq!(m.upper(), Word::ZERO);
    // with the overflow-stop switch on STOP it stops after the AU, AR = DA
    let (m, r) = one(basic(), ins(10, 100, 2), |m| {
        m.write(100, w("1"));
        m.set_upper(w("9999999999"));
        m.console.overflow_stop = true;
    });
    assert_eq!(r.stop.kind, StopKind::Overflow);
    assert_eq!((r.stop.ic, r.stop.ar), (1, 100));
    assert!(m.overflow());
    // BOV branches and clears the indicator
    let (m, r) = run(
        basic(),
        &[(1, ins(47, 50, 2)), (2, ins(1, 2, 0)), (50, ins(1, 50, 0))],
        |m| m.set_overflow(true),
    );
    assert_eq!((r.stop.kind, r.stop.ic), (StopKind::Programmed, 50));
    assert!(!m.overflow());
}

#[test]
fn multiply() {
    // 0000012345 × 0000054321 → upper 0, lower 0670592745 (MACHINE.md §2.2)
    let (m, r) = one(basic(), ins(19, 100, 2), |m| {
        m.write(100, w("54321"));
        m.set_upper(w("12345"));
    });
    halted_at_2(&r);
    assert_eq!((m.upper(), m.lower()), (Word::ZERO, w("0670592745")));
    // sign is the XOR of the signs
    let (m, _) = one(basic(), ins(19, 100, 2), |m| {
        m.write(100, w("-4"));
        m.set_upper(w("-3"));
    });
    assert_eq!(m.lower(), w("12"));
    // a non-zero lower half enters the product's upper half; a large one overflows
    let (m, _) = one(basic(), ins(19, 100, 2), |m| {
        m.write(100, w("9999999999"));
        m.set_upper(w("9999999999"));
        m.set_lower(w("9999999999"));
    });
    assert!(m.overflow());
}

#[test]
fn divide_and_divide_overflow() {
    // −100 ÷ 7 → upper −2, lower −14 (MACHINE.md §2.3)
    let (m, r) = one(basic(), ins(14, 100, 2), |m| {
        m.write(100, w("7"));
        m.set_lower(w("-100"));
    });
    halted_at_2(&r);
    assert_eq!((m.upper(), m.lower()), (w("-2"), w("-14")));
    // DVR clears the remainder
    let (m, _) = one(basic(), ins(64, 100, 2), |m| {
        m.write(100, w("-7"));
        m.set_lower(w("100"));
    });
    assert_eq!((m.upper(), m.lower()), (Word::ZERO, w("-14")));
    // divide by zero and quotient overflow stop with OV, accumulator unchanged, AR = DA,
    // whatever the overflow switch
    for (divisor, upper) in [("0", "0"), ("-0", "0"), ("7", "7"), ("3", "-9")] {
        let (m, r) = one(basic(), ins(14, 100, 2), |m| {
            m.write(100, w(divisor));
            m.set_upper(w(upper));
            m.set_lower(w("5"));
        });
        assert_eq!(r.stop.kind, StopKind::Overflow, "{divisor} {upper}");
        assert_eq!((r.stop.ic, r.stop.ar), (1, 100));
        assert!(m.overflow());
        assert_eq!((m.upper(), m.lower().abs()), (w(upper), w("5")));
    }
}

#[test]
fn shifts_and_shift_and_count() {
    let (m, _) = one(basic(), ins(35, 3, 2), |m| {
        m.set_upper(w("1234567890"));
        m.set_lower(w("1234567890"));
    });
    assert_eq!((m.upper(), m.lower()), (w("4567890123"), w("4567890000")));
    let (m, _) = one(basic(), ins(30, 13, 2), |m| {
        m.set_lower(w("1000"));
    });
    assert_eq!(m.lower(), w("1"));
    // SRD 0 shifts 10 and rounds
    let (m, _) = one(basic(), ins(31, 0, 2), |m| {
        m.set_upper(w("12"));
        m.set_lower(w("5000000000"));
    });
    assert_eq!((m.upper(), m.lower()), (Word::ZERO, w("13")));
    // SCT 0000 on 0000001234 5600000077 → 1234560000 0077000006
    let (m, _) = one(basic(), ins(36, 0, 2), |m| {
        m.set_upper(w("1234"));
        m.set_lower(w("5600000077"));
    });
    assert_eq!((m.upper(), m.lower()), (w("1234560000"), w("0077000006")));
    assert!(!m.overflow());
    // zero accumulator: count 10 and overflow
    let (m, _) = one(basic(), ins(36, 0, 2), |_| {});
    assert_eq!(m.lower(), w("10"));
    assert!(m.overflow());
}

// ---------------------------------------------------------------- stores and loads

#[test]
fn stores_and_distributor() {
    // STL / STU / STD / SDA / SIA
    let (m, _) = one(basic(), ins(20, 100, 2), |m| {
        m.set_lower(w("-42"));
    });
    assert_eq!(m.read(100), Some(w("-42")));
    assert_eq!(m.distributor(), w("-42"));
    let (m, _) = one(basic(), ins(21, 100, 2), |m| {
        m.set_upper(w("77"));
    });
    assert_eq!(m.read(100), Some(w("77")));
    let (m, _) = one(basic(), ins(22, 100, 2), |m| {
        m.set_lower(w("9988776655"));
        m.set_distributor(w("-1122334455"));
    });
    assert_eq!(m.read(100), Some(w("-1188774455")));
    let (m, _) = one(basic(), ins(23, 100, 2), |m| {
        m.set_lower(w("9988776655"));
        m.set_distributor(w("1122334455"));
    });
    assert_eq!(m.read(100), Some(w("1122336655")));
    let (m, _) = one(basic(), ins(24, 100, 2), |m| {
        m.set_distributor(w("-0"));
    });
    assert_eq!(m.read(100), Some(Word::MINUS_ZERO));
    // LDD, and STD into IAS with the 653
    let (m, _) = run(
        full(),
        &[
            (1, ins(69, 100, 2)),
            (2, ins(24, 9055, 3)),
            (3, ins(1, 0, 0)),
        ],
        |m| {
            m.write(100, w("-321"));
        },
    );
    assert_eq!(m.read(9055), Some(w("-321")));
    assert_eq!(m.ias_ring(), 55);
    // the console switches read as data (never −0), the accumulator halves as 8002/8003
    let (m, _) = one(basic(), ins(60, 8000, 2), |m| {
        m.console.storage_entry = Word::MINUS_ZERO;
    });
    assert_eq!(m.distributor(), Word::ZERO);
    let (m, _) = one(basic(), ins(65, 8003, 2), |m| {
        m.set_upper(w("-9"));
    });
    assert_eq!(m.lower(), w("-9"));
}

// ---------------------------------------------------------------- branches

#[test]
fn branches() {
    let taken = |config: Config, i: Word, setup: &dyn Fn(&mut Machine)| {
        let (_, r) = run(
            config,
            &[(1, i), (2, ins(1, 2, 0)), (50, ins(1, 50, 0))],
            |m| setup(m),
        );
        assert_eq!(r.stop.kind, StopKind::Programmed);
        r.stop.ic == 50
    };
    assert!(taken(basic(), ins(44, 50, 2), &|m| {
        m.set_upper(w("1"));
    }));
    assert!(!taken(basic(), ins(44, 50, 2), &|m| {
        m.set_lower(w("1"));
    }));
    assert!(taken(basic(), ins(45, 50, 2), &|m| {
        m.set_lower(w("1"));
    }));
    assert!(!taken(basic(), ins(45, 50, 2), &|_| {}));
    assert!(taken(basic(), ins(46, 50, 2), &|m| {
        m.set_lower(w("-1"));
    }));
    assert!(!taken(basic(), ins(46, 50, 2), &|_| {}));
    // BD: digit 8 branches, 9 continues (sign ignored)
    assert!(taken(basic(), ins(90, 50, 2), &|m| {
        m.set_distributor(w("-8000000000"));
    }));
    assert!(taken(basic(), ins(95, 50, 2), &|m| {
        m.set_distributor(w("80000"));
    }));
    assert!(!taken(basic(), ins(99, 50, 2), &|m| {
        m.set_distributor(w("900000000"));
    }));
    // index branches
    for (op, v, expect) in [
        (40u8, 5, true),
        (40, 0, false),
        (41, -1, true),
        (41, 3, false),
    ] {
        assert_eq!(
            taken(full(), ins(op, 50, 2), &|m| m
                .set_index_register(REGS[0], v)),
            expect
        );
    }
    assert!(taken(full(), ins(42, 50, 2), &|m| m
        .set_index_register(REGS[1], 1)));
    assert!(taken(full(), ins(43, 50, 2), &|m| m
        .set_index_register(REGS[1], -1)));
    assert!(taken(full(), ins(48, 50, 2), &|m| m
        .set_index_register(REGS[2], 1)));
    assert!(taken(full(), ins(49, 50, 2), &|m| m
        .set_index_register(REGS[2], -1)));
    // BD with another digit: execution error, AR = DA
    let (_, r) = one(basic(), ins(91, 50, 2), |m| {
        m.set_distributor(w("5"));
    });
    assert_eq!((r.stop.kind, r.stop.ar), (StopKind::ExecutionError, 50));
    assert_eq!(r.stop.name(), "execution-error");
}

// ---------------------------------------------------------------- 653: index registers, IAS

#[test]
fn index_registers() {
    // RAC 0100 is immediate; RSB from IAS reads the word's low 4 digits
    let (m, _) = one(full(), ins(88, 100, 2), |m| {
        m.write(100, w("777"));
    });
    assert_eq!(m.index_register(REGS[2]), 100);
    let (m, _) = one(full(), ins(83, 9003, 2), |m| {
        m.write(9003, w("-1234567890"));
    });
    assert_eq!(m.index_register(REGS[1]), 7890);
    assert_eq!(m.read(8006), Some(w("7890")));
    // AXA / SXA / AXB / SXB / AXC / SXC
    for (op, which, start, expect) in [
        (50u8, 0usize, 10, 13),
        (51, 0, 10, 7),
        (52, 1, -5, -2),
        (53, 1, 0, -3),
        (58, 2, 9998, 1),
        (59, 2, -9998, -1),
    ] {
        let (m, _) = one(full(), ins(op, 3, 2), |m| {
            m.set_index_register(REGS[which], start)
        });
        assert_eq!(m.index_register(REGS[which]), expect, "op {op}");
    }
    // RAA / RSA / RAB
    let (m, _) = one(full(), ins(81, 5, 2), |_| {});
    assert_eq!(m.read(8005), Some(w("-5")));
    let (m, _) = one(full(), ins(82, 8002, 2), |m| {
        m.set_lower(w("1234567890"));
    });
    assert_eq!(m.index_register(REGS[1]), 7890);
    assert_eq!(m.distributor(), w("1234567890"));
    let (m, _) = one(full(), ins(80, 1999, 2), |_| {});
    assert_eq!(m.index_register(REGS[0]), 1999);
    // index tags: DA 2100 + A, IA 4002 + B
    let (m, r) = run(
        full(),
        &[(1, ins(60, 2100, 4000)), (2, ins(1, 0, 0)), (105, w("55"))],
        |m| {
            m.set_index_register(REGS[0], 5);
            m.set_index_register(REGS[1], 2);
        },
    );
    assert_eq!((r.stop.kind, r.stop.ic), (StopKind::Programmed, 2));
    assert_eq!(m.upper(), w("55"));
}

#[test]
fn index_tag_costs_one_word_time() {
    // RAU 0101 at 0001: the operand is under the heads in the fetch's word time.
    let untagged = one(full(), ins(60, 101, 2), |_| {}).1.word_times;
    // RAU 2101 with A = 0: the same operand, but the tag delays the operand stage by one word
    // time, which misses position 01 and costs a revolution.
    let tagged = one(full(), ins(60, 2101, 2), |_| {}).1.word_times;
    assert_eq!(tagged, untagged + 50);
}

#[test]
fn ias_transfers() {
    // SET 9010, LDI 0100: 0100..0149 → 9010..9059
    let mut prog = vec![
        (1u16, ins(27, 9010, 2)),
        (2, ins(9, 100, 3)),
        (3, ins(1, 0, 0)),
    ];
    for i in 0..50u16 {
        prog.push((100 + i, Word::from_i64(i as i64 + 1).unwrap()));
    }
    let (m, r) = run(full(), &prog, |_| {});
    assert_eq!(r.stop.kind, StopKind::Programmed);
    assert_eq!(m.read(9010), Some(w("1")));
    assert_eq!(m.read(9059), Some(w("50")));
    assert_eq!(m.ias_ring(), 0);
    // LIB stops at the end of the IAS block
    let (m, _) = run(
        full(),
        &[
            (1, ins(27, 9008, 2)),
            (2, ins(8, 100, 3)),
            (3, ins(1, 0, 0)),
            (100, w("1")),
            (101, w("2")),
            (102, w("3")),
        ],
        |_| {},
    );
    assert_eq!(
        (m.read(9009), m.read(9010)),
        (Some(w("2")), Some(Word::ZERO))
    );
    assert_eq!(m.ias_ring(), 10);
    // STI / SIB: IAS → drum
    let (m, _) = run(
        full(),
        &[
            (1, ins(27, 9057, 2)),
            (2, ins(29, 200, 3)),
            (3, ins(1, 0, 0)),
            (9057, w("11")),
            (9058, w("22")),
            (9059, w("33")),
        ],
        |_| {},
    );
    assert_eq!(
        (m.read(200), m.read(202), m.read(203)),
        (Some(w("11")), Some(w("33")), Some(Word::ZERO))
    );
    let (m, _) = run(
        full(),
        &[
            (1, ins(27, 9018, 2)),
            (2, ins(28, 300, 3)),
            (3, ins(1, 0, 0)),
            (9018, w("1")),
            (9019, w("2")),
            (9020, w("3")),
        ],
        |_| {},
    );
    assert_eq!((m.read(301), m.read(302)), (Some(w("2")), Some(Word::ZERO)));
}

// ---------------------------------------------------------------- table lookup

#[test]
fn table_lookup() {
    let table: Vec<(u16, Word)> = (0..5)
        .map(|i| (100 + i, Word::from_i64(10 * (i as i64 + 1)).unwrap()))
        .collect();
    let mut prog = vec![(1u16, ins(84, 100, 2)), (2, ins(1, 0, 0))];
    prog.extend(table.iter().copied());
    let (m, _) = run(basic(), &prog, |m| {
        m.set_distributor(w("35"));
    });
    assert_eq!(m.lower(), w("0001030000"));
    // TLE finds the equal one, needs the option
    prog[0].1 = ins(63, 100, 2);
    let (m, r) = run(full(), &prog, |m| {
        m.set_distributor(w("-30"));
    });
    assert_eq!(r.stop.kind, StopKind::Programmed);
    assert_eq!(m.lower(), w("0001020000"));
    let (_, r) = run(basic(), &prog, |_| {});
    assert_eq!(r.stop.kind, StopKind::UnknownOpcode);
    // running off the end of the drum is an address error
    let (_, r) = one(basic(), ins(84, 1950, 2), |m| {
        m.set_distributor(w("5"));
    });
    assert_eq!(r.stop.kind, StopKind::AddressError);
}

// ---------------------------------------------------------------- floating point (653)

fn float(op: u8, acc: &str, operand: &str) -> (Machine, RunReport) {
    one(full(), ins(op, 100, 2), |m| {
        m.write(100, w(operand));
        m.set_upper(w(acc));
    })
}

#[test]
fn floating_point() {
    // FAD 2.0 + 0.1 = 2.1
    assert_eq!(
        float(32, "2000000051", "1000000050").0.upper(),
        w("2100000051")
    );
    // the real 653: FSB 2.0 − 0.1 = 1.9 (SIMH's bug gives −1.9)
    assert_eq!(
        float(33, "2000000051", "1000000050").0.upper(),
        w("1900000051")
    );
    // FSB 0.1 − 2.0 = −1.9
    assert_eq!(
        float(33, "1000000050", "2000000051").0.upper(),
        w("-1900000051")
    );
    // FAM 2.0 + |−0.1| = 2.1; FSM 2.0 − |−0.1| = 1.9 (SIMH's bug takes |acc| instead)
    assert_eq!(
        float(37, "2000000051", "-1000000050").0.upper(),
        w("2100000051")
    );
    assert_eq!(
        float(38, "2000000051", "-1000000050").0.upper(),
        w("1900000051")
    );
    // FSM with the accumulator negative: −2.0 − |0.1| = −2.1
    assert_eq!(
        float(38, "-2000000051", "1000000050").0.upper(),
        w("-2100000051")
    );
    // UFA does not normalise
    assert_eq!(
        float(2, "5000000050", "-4999000050").0.upper(),
        w("0001000050")
    );
    // FMP 2.0 × 3.0 = 6.0; FDV 1.0 / 3.0, −1.0 / 8.0
    assert_eq!(
        float(39, "2000000051", "3000000051").0.upper(),
        w("6000000051")
    );
    assert_eq!(
        float(34, "1000000051", "3000000051").0.upper(),
        w("3333333350")
    );
    assert_eq!(
        float(34, "-1000000051", "8000000051").0.upper(),
        w("-1250000050")
    );
    // 0.5e49 × 0.5e49: characteristic overflow, OV, machine continues
    let (m, r) = float(39, "5000000099", "5000000099");
    halted_at_2(&r);
    assert!(m.overflow());
    // FDV by a zero mantissa always stops with overflow
    let (m, r) = float(34, "1000000051", "0000000055");
    assert_eq!((r.stop.kind, r.stop.ar), (StopKind::Overflow, 100));
    assert!(m.overflow());
    // without the 653 the FP ops are unknown
    let (_, r) = one(basic(), ins(32, 100, 2), |_| {});
    assert_eq!((r.stop.kind, r.stop.ar), (StopKind::UnknownOpcode, 1));
}

// ---------------------------------------------------------------- 533 read-punch

fn card(text: &str) -> Card {
    Card::from_text(text)
}

#[test]
fn card_read_and_punch() {
    // an 8WORD card read by RD 1999 goes to 1951..1958; 1959, 1960 get 0
    let mut m = Machine::new(basic());
    m.write(1959, w("7"));
    m.write(1, ins(70, 1999, 2));
    m.write(2, ins(1, 0, 0));
    m.load_reader(
        vec![card("00000000010000000002000000000R")],
        Wiring::EightWord,
    );
    m.set_ar(1);
    let r = m.go(100);
    assert_eq!((r.stop.kind, r.stop.ic), (StopKind::Programmed, 2));
    assert_eq!(m.read(1951), Some(w("1")));
    assert_eq!(m.read(1952), Some(w("2")));
    assert_eq!(m.read(1953), Some(w("-9")));
    assert_eq!(m.read(1959), Some(Word::ZERO));
    // a load card (12-punch) continues at the DA
    m.write(1, ins(70, 1951, 2));
    m.load_reader(vec![card("010000000A")], Wiring::EightWord);
    m.set_ar(1);
    let r = m.go(100);
    assert_eq!((r.stop.kind, r.stop.ic), (StopKind::Programmed, 1951));
    // empty hopper: I/O error, AR = the read band start
    m.set_ar(1);
    let r = m.go(100);
    assert_eq!(
        (r.stop.kind, r.stop.ar, r.stop.ic),
        (StopKind::HopperEmpty, 1951, 1)
    );
    assert_eq!(r.stop.name(), "hopper-empty");
    assert_eq!(
        r.stop.to_string(),
        "I/O Error, IC: 00001 ( 7019510002+   RD    1951  0002 )"
    );
    // punch with nothing attached: I/O error
    m.write(1, ins(71, 1977, 2));
    m.set_ar(1);
    let r = m.go(100);
    assert_eq!(r.stop.kind, StopKind::IoError);
    // punch 1977..1986 with the 8WORD wiring
    m.set_punch(Wiring::EightWord);
    m.write(1977, w("1234567890"));
    m.write(1978, w("-5"));
    m.set_ar(1);
    let r = m.go(100);
    assert_eq!((r.stop.kind, r.stop.ic), (StopKind::Programmed, 2));
    let punched = m.take_punched();
    assert_eq!(punched.len(), 1);
    assert_eq!(
        punched[0].to_text(),
        format!("1234567890000000000N{}", "0".repeat(60))
    );
    assert_eq!(m.take_print_lines().len(), 1);
    // with the 407's listing off, the same card and word times, no print line
    let mut quiet = m.clone();
    quiet.set_print_lines(false);
    m.set_ar(1);
    quiet.set_ar(1);
    let (a, b) = (m.go(100), quiet.go(100));
    assert_eq!((a.stop, a.word_times), (b.stop, b.word_times));
    assert_eq!(m.take_punched(), quiet.take_punched());
    assert_eq!(
        (m.take_print_lines().len(), quiet.take_print_lines().len()),
        (1, 0)
    );
    quiet.set_print_lines(true);
    quiet.set_ar(1);
    quiet.go(100);
    assert_eq!(quiet.take_print_lines().len(), 1);
    // RC1 reads like RD1 (653)
    let mut m = Machine::new(full());
    m.write(1, ins(72, 360, 2));
    m.write(2, ins(1, 0, 0));
    m.load_reader(vec![card("0000000042")], Wiring::EightWord);
    m.set_ar(1);
    m.go(100);
    assert_eq!(m.read(351), Some(w("42")));
}

#[test]
fn synchronizers_2_and_3_and_ias_buffers() {
    let mut m = Machine::new(full());
    m.write(1, ins(73, 100, 2)); // RD2 → 0113..0122
    m.write(2, ins(74, 100, 3)); // WR2 ← 0139..0148
    m.write(3, ins(70, 9015, 4)); // RD1 into IAS 9015..9019
    m.write(4, ins(1, 0, 0));
    m.write(139, w("77"));
    m.load_reader_unit(2, vec![card("0000000042")], Wiring::EightWord);
    m.load_reader(
        vec![card(
            "00000000010000000002000000000300000000040000000005000000000600",
        )],
        Wiring::EightWord,
    );
    m.set_punch_unit(2, Wiring::EightWord);
    m.set_ar(1);
    let r = m.go(100);
    assert_eq!(
        (r.stop.kind, r.stop.ic),
        (StopKind::Programmed, 4),
        "{}",
        r.stop
    );
    assert_eq!(m.read(113), Some(w("42")));
    assert_eq!(
        m.take_punched_unit(2)[0].to_text(),
        format!("0000000077{}", "0".repeat(70))
    );
    assert_eq!(m.read(9015), Some(w("1")));
    assert_eq!(m.read(9019), Some(w("5")));
    assert_eq!(m.read(9020), Some(Word::ZERO));
}

#[test]
fn read_interlock_is_300_ms() {
    // two reads in a row: the second waits for the first's 3125-word-time interlock
    let mut m = Machine::new(basic());
    m.write(8, ins(70, 1951, 9));
    m.write(9, ins(70, 1951, 10));
    m.write(10, ins(1, 0, 0));
    m.load_reader(vec![card("1"), card("2")], Wiring::EightWord);
    m.set_ar(8);
    let r = m.go(100);
    // RD at 0008 executes in word time 8; the second RD at 8 + 3125; then 312 + wait for 0010
    let second = 8 + 3125;
    let ready = second + 312 + 1;
    let hlt = ready + (10 + 50 - ready % 50) % 50;
    assert_eq!(r.word_times, hlt);
}

// ---------------------------------------------------------------- stops

#[test]
fn address_errors() {
    // fetch from 9999: no instruction, AR = 9999, one failed fetch
    let mut m = Machine::new(basic());
    m.set_ar(9999);
    let r = m.go(10);
    assert_eq!(
        (r.stop.kind, r.stop.ic, r.stop.ar),
        (StopKind::AddressError, 9999, 9999)
    );
    assert_eq!((r.instructions, r.failed_fetches, r.word_times), (0, 1, 1));
    assert_eq!(r.stop.instruction, None);
    assert_eq!(r.stop.to_string(), "Address Error, IC: 09999");
    // illegal DA per class (op, DA, config): AR = the DA
    let cases: &[(u8, u16, Config)] = &[
        (20, 8001, basic()), // store to a register
        (20, 8003, basic()),
        (60, 8005, basic()), // index registers need the 653
        (
            60,
            1999,
            Config {
                drum: DrumSize::K1,
                ..basic()
            },
        ),
        (0, 8010, basic()),  // tape addresses need the 652
        (30, 9000, basic()), // IAS needs the 653
        (27, 100, full()),   // SET: IAS only
        (9, 9000, full()),   // LDI: drum only
        (80, 8005, full()),  // index ops: not the index registers
        (84, 8001, basic()), // TLU: drum/IAS only
        (70, 8000, basic()), // RD: drum/IAS only
        (44, 8010, basic()),
        (1, 2500, basic()), // even a HLT checks its DA
    ];
    for &(op, da, config) in cases {
        let (_, r) = one(config, ins(op, da, 2), |_| {});
        assert_eq!(r.stop.kind, StopKind::AddressError, "op {op} DA {da}");
        assert_eq!((r.stop.ic, r.stop.ar), (1, da), "op {op} DA {da}");
    }
    // and the same classes are legal where they should be
    for &(op, da, config) in &[
        (60u8, 8001u16, basic()),
        (60, 9059, full()),
        (0, 8003, basic()),
        (24, 9000, full()),
        (60, 8006, full()),
    ] {
        let (_, r) = one(config, ins(op, da, 2), |_| {});
        assert_eq!(
            r.stop.kind,
            StopKind::Programmed,
            "op {op} DA {da}: {}",
            r.stop
        );
    }
}

#[test]
fn unknown_opcodes_and_options() {
    for (op, config) in [
        (12u8, full()),
        (13, full()),
        (62, full()),
        (26, full()),
        (79, full()),
        (4, full()),
        (85, full()),
        (63, basic()),
        (80, basic()),
        (9, basic()),
    ] {
        let (m, r) = one(config, ins(op, 100, 2), |_| {});
        assert_eq!(
            (r.stop.kind, r.stop.ar, r.stop.ic),
            (StopKind::UnknownOpcode, 1, 1),
            "op {op}"
        );
        assert_eq!(m.prop(), op);
    }
}

#[test]
fn programmed_stop_switch_resume_and_halt() {
    // HLT 1234: AR shows 1234, GO resumes at the IA
    let prog = [(1u16, ins(1, 1234, 5)), (5, ins(1, 4321, 0))];
    let mut m = Machine::new(basic());
    for &(a, x) in &prog {
        m.write(a, x);
    }
    m.set_ar(1);
    let r = m.go(10);
    assert_eq!(
        (r.stop.kind, r.stop.ar, r.stop.ic),
        (StopKind::Programmed, 1234, 1)
    );
    assert_eq!(
        r.stop.to_string(),
        "Programmed Stop, IC: 00001 ( 0112340005+   STOP  1234  0005 )"
    );
    let r = m.go(10);
    assert_eq!((r.stop.ar, r.stop.ic), (4321, 5));
    // the switch on RUN makes HLT a no-op; then NOP 0000 0000 at 0000 is SIMH's halt
    let mut m = Machine::new(basic());
    m.console.programmed_stop = false;
    m.write(1, ins(1, 1234, 0));
    m.set_ar(1);
    let r = m.go(10);
    assert_eq!((r.stop.kind, r.stop.ic, r.stop.ar), (StopKind::Halt, 0, 0));
    assert_eq!(r.stop.name(), "halt");
}

#[test]
fn runaway_limit() {
    // NOP 0005 → 0005 forever: stopped by the limit, resumable
    let mut m = Machine::new(basic());
    m.write(5, ins(0, 0, 5));
    m.set_ar(5);
    let r = m.go(1000);
    assert_eq!(
        (r.stop.kind, r.instructions, r.stop.ar),
        (StopKind::Limit, 1000, 5)
    );
    assert_eq!(r.word_times, 5 + 999 * 50);
    let r = m.go(10);
    assert_eq!((r.stop.kind, r.instructions), (StopKind::Limit, 10));
    assert_eq!(m.counters().instructions, 1010);
}

#[test]
fn fault_injection_stops_with_a_validity_check() {
    // a bad code in an operand word: stop at the first read, naming the address and digit
    let (mut m0, _) = (Machine::new(basic()), ());
    m0.write(1, ins(60, 100, 2));
    m0.write(2, ins(1, 0, 0));
    m0.write(100, w("123"));
    m0.inject_fault(100, 3, 0b1111111).unwrap();
    assert!(m0.read(100).unwrap().check().is_err());
    let mut m = m0.clone();
    m.set_ar(1);
    let r = m.go(10);
    assert_eq!(
        r.stop.kind,
        StopKind::Validity {
            address: 100,
            position: 3
        }
    );
    assert_eq!((r.stop.ic, r.stop.name()), (1, "validity"));
    // a faulty instruction word stops at its fetch
    let mut m = m0.clone();
    m.inject_fault(2, 10, 0).unwrap();
    m.write(1, ins(0, 0, 2));
    m.set_ar(1);
    let r = m.go(10);
    assert_eq!(
        r.stop.kind,
        StopKind::Validity {
            address: 2,
            position: 10
        }
    );
    // a faulty word that is never read does nothing; overwriting it repairs it
    let mut m = m0.clone();
    m.write(1, ins(69, 101, 2));
    m.set_ar(1);
    assert_eq!(m.go(10).stop.kind, StopKind::Programmed);
    m.write(100, w("5"));
    m.write(1, ins(60, 100, 2));
    m.set_ar(1);
    assert_eq!(m.go(10).stop.kind, StopKind::Programmed);
    // faults are found by TLU, LDI, punch and in IAS too
    let mut m = Machine::new(full());
    m.write(1, ins(84, 100, 2));
    m.write(2, ins(1, 0, 0));
    m.inject_fault(102, 1, 0).unwrap();
    m.set_distributor(w("1"));
    m.set_ar(1);
    assert_eq!(
        m.go(10).stop.kind,
        StopKind::Validity {
            address: 102,
            position: 1
        }
    );
    m.inject_fault(9007, 5, 3).unwrap();
    m.write(1, ins(65, 9007, 2));
    m.set_ar(1);
    assert_eq!(
        m.go(10).stop.kind,
        StopKind::Validity {
            address: 9007,
            position: 5
        }
    );
    m.write(1, ins(71, 1977, 2));
    m.inject_fault(1980, 2, 0).unwrap();
    m.set_punch(Wiring::EightWord);
    m.set_ar(1);
    assert_eq!(
        m.go(10).stop.kind,
        StopKind::Validity {
            address: 1980,
            position: 2
        }
    );
    assert!(m.inject_fault(8001, 1, 0).is_err());
    assert!(m.inject_fault(100, 11, 0).is_err());
}

#[test]
fn timing_off_counts_one_word_time_per_instruction() {
    let cfg = Config {
        timing: false,
        ..basic()
    };
    let (_, r) = run(
        cfg,
        &[(0, ins(60, 50, 7)), (7, ins(20, 2, 6)), (6, ins(1, 0, 0))],
        |_| {},
    );
    assert_eq!((r.instructions, r.word_times), (3, 3));
}

#[test]
fn four_k_drum_and_its_tags() {
    let cfg = Config {
        drum: DrumSize::K4,
        storage_unit: true,
        ..basic()
    };
    // 3999 is a real address on the 4K drum
    let (m, r) = one(cfg, ins(60, 3999, 2), |m| {
        m.write(3999, w("9"));
    });
    halted_at_2(&r);
    assert_eq!(m.upper(), w("9"));
    // DA 4100 = 0100 tagged B
    let (m, _) = one(cfg, ins(60, 4100, 2), |m| {
        m.write(103, w("7"));
        m.set_index_register(REGS[1], 3);
    });
    assert_eq!(m.upper(), w("7"));
}

#[test]
fn every_implemented_op_code_executes() {
    let mut count = 0;
    for info in isa::OPS.iter().flatten().filter(|o| o.implemented) {
        let da = if info.da.contains(isa::AddrClass::DRUM) {
            1955
        } else if info.da.contains(isa::AddrClass::TAPE) {
            8010
        } else if info.da.contains(isa::AddrClass::IAS_9000) {
            9000
        } else {
            9010
        };
        let mut m = Machine::new(Config {
            control_unit: true,
            ..full()
        });
        m.attach_disk(0, machine::DiskImage::new());
        m.write(1, ins(info.code, da, 2));
        m.write(2, ins(1, 0, 0));
        m.write(1955, w("3000000051"));
        m.set_upper(w("6000000051"));
        let tlu = matches!(info.family, isa::Family::TableLookup { .. });
        let disk = matches!(info.family, isa::Family::Ramac(_));
        m.set_distributor(w(if tlu {
            "3000000051"
        } else if disk {
            "0000000000"
        } else {
            "9999999999"
        }));
        for unit in 1..=3 {
            m.load_reader_unit(unit, vec![card("0000000042")], Wiring::EightWord);
            m.set_punch_unit(unit, Wiring::EightWord);
        }
        m.set_ar(1);
        let r = m.go(10);
        assert!(
            r.instructions >= 1,
            "op {:02} {}: {}",
            info.code,
            info.soap,
            r.stop
        );
        assert!(
            !matches!(
                r.stop.kind,
                StopKind::UnknownOpcode | StopKind::AddressError
            ),
            "op {:02} {}: {}",
            info.code,
            info.soap,
            r.stop
        );
        assert_eq!(
            r.stop.ic != 1,
            !matches!(info.code, 1 | 14 | 64),
            "op {:02}: {}",
            info.code,
            r.stop
        );
        count += 1;
    }
    assert_eq!(count, 44 + 37 + 1 + 13); // basic + 653 + TLE + 652 (without BIN, RPY)
}

#[test]
fn more_reads_punches_and_loads() {
    // RSU of −7 → +7 in the upper half
    let (m, _) = one(basic(), ins(61, 100, 2), |m| {
        m.write(100, w("-7"));
    });
    assert_eq!(m.upper(), w("7"));
    // RSC immediate
    let (m, _) = one(full(), ins(89, 12, 2), |_| {});
    assert_eq!(m.index_register(REGS[2]), -12);
    // RC2 (75) and RD3/RC3 (76, 78) read into band positions 13–22; WR3 (77) punches 39–48
    for op in [75u8, 76, 78] {
        let mut m = Machine::new(full());
        m.write(1, ins(op, 250, 2));
        m.write(2, ins(1, 0, 0));
        let unit = if op == 75 { 2 } else { 3 };
        m.load_reader_unit(unit, vec![card("0000000042")], Wiring::EightWord);
        m.set_ar(1);
        m.go(10);
        assert_eq!(m.read(263), Some(w("42")), "op {op}");
    }
    let mut m = Machine::new(full());
    m.write(1, ins(77, 250, 2));
    m.write(2, ins(1, 0, 0));
    m.write(289, w("5"));
    m.set_punch_unit(3, Wiring::EightWord);
    m.set_ar(1);
    m.go(10);
    assert_eq!(
        m.take_punched_unit(3)[0].to_text(),
        format!("0000000005{}", "0".repeat(70))
    );
    // BD2…BD8 look at their own digit position
    for k in 2..=8u8 {
        let digits = 8 * 10u64.pow(k as u32 - 1);
        let (_, r) = run(
            basic(),
            &[
                (1, ins(90 + k, 50, 2)),
                (2, ins(1, 2, 0)),
                (50, ins(1, 50, 0)),
            ],
            |m| {
                m.set_distributor(Word::from_magnitude(false, digits).unwrap());
            },
        );
        assert_eq!(r.stop.ic, 50, "BD{k}");
    }
}

#[test]
fn word_time_limit() {
    let mut m = Machine::new(basic());
    m.write(5, ins(0, 0, 5));
    m.set_ar(5);
    let r = m.go_limited(u64::MAX, 1000);
    assert_eq!(r.stop.kind, StopKind::Limit);
    // NOPs at 0005 run at word times 5, 55, …, 955, 1005: the limit is checked between
    // instructions, so the one that crosses it completes
    assert_eq!((r.instructions, r.word_times), (21, 1005));
}

// ---------------------------------------------------------------- fast cycle = general step

/// An observer that watches nothing: with it every instruction takes the general step.
struct GeneralStep;

impl machine::Observer for GeneralStep {}

/// Run `prog` from its first address one instruction at a time on two machines, one
/// unobserved (the fast cycle) and one observed (the general step): after every instruction
/// the reports and the whole machines (clock, registers, storage) must be equal. Returns the
/// last report and the number of instructions.
fn lockstep(
    config: Config,
    prog: &[(u16, Word)],
    setup: impl FnOnce(&mut Machine),
) -> (RunReport, u64) {
    let mut fast = loaded(config, prog, setup);
    let mut general = fast.clone();
    let mut r = fast.go(1);
    assert_eq!(r, general.go_observed(1, u64::MAX, &mut GeneralStep));
    let mut n = 1;
    while r.stop.kind == StopKind::Limit && n < 100_000 {
        r = fast.resume(1);
        let g = general.resume_observed(1, u64::MAX, &mut GeneralStep);
        assert_eq!(r, g, "instruction {n}");
        assert!(fast == general, "instruction {n}: the machines differ");
        n += 1;
    }
    (r, n)
}

#[test]
fn the_fast_cycle_leaves_the_machine_exactly_as_the_general_step_does() {
    // A loop over a table with index-tagged drum addresses (read and write), IAS data
    // addresses (read, write, tagged), register DAs, shifts, multiply and divide, and the
    // overflow stop switch; timing on and off.
    let mut prog = vec![
        (1, ins(80, 10, 2)),     // RAA 10
        (2, ins(65, 2100, 3)),   // RAL 100+A
        (3, ins(15, 9005, 4)),   // ALO 9005
        (4, ins(20, 9006, 5)),   // STL 9006
        (5, ins(60, 9006, 6)),   // RAU 9006
        (6, ins(21, 2200, 7)),   // STU 200+A
        (7, ins(15, 8003, 8)),   // ALO 8003
        (8, ins(51, 1, 9)),      // SXA 1
        (9, ins(40, 2, 10)),     // NZA 0002
        (10, ins(11, 9207, 11)), // SUP 9007+A
        (11, ins(35, 3, 12)),    // SLT 3
        (12, ins(30, 2, 13)),    // SRT 2
        (13, ins(69, 9005, 14)), // LDD 9005
        (14, ins(24, 2300, 15)), // STD 300+A
        (15, ins(19, 151, 21)),  // MPY 0151
        (16, ins(14, 152, 17)),  // DIV 0152
        (17, ins(46, 18, 18)),   // BMI 0018
        (18, ins(47, 22, 22)),   // BOV 0022
        (19, ins(10, 153, 20)),  // AUP 0153 (overflows)
        (20, ins(1, 0, 0)),      // HLT
        (21, ins(65, 154, 16)),  // RAL 0154
        (22, ins(60, 153, 19)),  // RAU 0153
    ];
    for i in 0..=10u16 {
        prog.push((100 + i, Word::from_i64(1_234_567 * (i as i64 + 1)).unwrap()));
    }
    prog.push((151, w("31415926")));
    prog.push((152, w("-2718281828")));
    prog.push((153, w("9999999999")));
    prog.push((154, w("987654321")));
    for timing in [true, false] {
        for overflow_stop in [false, true] {
            let config = Config { timing, ..full() };
            let (r, n) = lockstep(config, &prog, |m| {
                assert!(m.write(9005, w("-2500")));
                assert!(m.write(9007, w("77")));
                m.console.overflow_stop = overflow_stop;
            });
            let want = if overflow_stop {
                StopKind::Overflow
            } else {
                StopKind::Programmed
            };
            assert_eq!(r.stop.kind, want, "timing {timing}: {}", r.stop);
            assert!(n > 80, "{n}");
        }
    }
}
