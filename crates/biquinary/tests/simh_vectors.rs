//! The pure-arithmetic experiments of SIMH's instruction vectors (read from the kit, never
//! copied): registers before, one instruction, registers after — and the word times from GO,
//! which bound the execution time S computed from this crate's outcome counts with the formulas
//! of MACHINE.md §2 (drum latency model of §3.2).
//!
//! Deliberate difference: FSB/FSM/FAM with c(acc) > c(operand) give the real 653's result, not
//! SIMH's sign bug (MACHINE.md §2.8); those vectors are checked to be exactly SIMH's negated.

mod common;
use biquinary::float::{self, AddKind};
use biquinary::{Accumulator, Word};
use common::w;
use serde_json::Value;

/// Outcome of running one vector here: registers after and S (None when the op stops).
struct Run {
    acc: Accumulator,
    dist: Word,
    ov: bool,
    s: Option<u32>,
}

fn field(instr: &str, from: usize, to: usize) -> u32 {
    instr[from..to].parse().unwrap()
}

fn word_of(v: Option<&Value>) -> Word {
    v.and_then(Value::as_str).map(w).unwrap_or(Word::ZERO)
}

fn setup(v: &Value) -> Option<(Accumulator, Word, bool)> {
    let regs = &v["regs"];
    let up = word_of(regs.get("accup"));
    let lo = word_of(regs.get("acclo"));
    let mut acc = Accumulator::from_halves(up, lo, up.is_negative() || lo.is_negative());
    let mut dist = word_of(regs.get("dist"));
    let ov = regs.get("ov").and_then(Value::as_str) == Some("1");
    for pre in v["pre"].as_array().unwrap() {
        let p = pre.as_str().unwrap();
        match (field(p, 0, 2), field(p, 2, 6)) {
            (65, da) => {
                dist = word_of(v["mem"].get(da.to_string()));
                acc.reset_add(dist, false).unwrap();
            }
            (30, da) => acc.shift_right(da % 10).unwrap(),
            _ => return None,
        }
    }
    Some((acc, dist, ov))
}

/// Run the vector's instruction; `None` when it is not a pure arithmetic op.
fn run(v: &Value) -> Option<Run> {
    let instr = v["instr"].as_str().unwrap();
    let (op, da) = (field(instr, 0, 2), field(instr, 2, 6));
    let (mut acc, mut dist, mut ov) = setup(v)?;
    let reads = !matches!(op, 30 | 31 | 35 | 36);
    if reads {
        dist = word_of(v["mem"].get(da.to_string()));
    }
    // Drum position at execution: the operand's (R ops at a drum DA) or the instruction's (1).
    let p = if reads { da % 50 } else { 1 };
    let (odd, even) = (p % 2, 1 - p % 2);
    let add_s = |o: biquinary::AddOutcome, base_extra: u32| {
        if o.minus_zero_shortcut {
            0
        } else {
            5 + base_extra + 2 * o.complemented as u32
        }
    };
    let s = match op {
        10 | 11 | 15..=18 => {
            let d = match op {
                10 | 15 => dist,
                11 | 16 => dist.negated(),
                17 => dist.abs(),
                _ => dist.abs().negated(),
            };
            let o = acc.add(d, op <= 11).unwrap();
            ov |= o.overflow;
            Some(add_s(o, if op <= 11 { even } else { odd }))
        }
        60 | 61 | 65..=68 => {
            let d = match op {
                60 | 65 => dist,
                61 | 66 => dist.negated(),
                67 => dist.abs(),
                _ => dist.abs().negated(),
            };
            acc.reset_add(d, op <= 61).unwrap();
            Some(5 + if op <= 61 { even } else { odd })
        }
        19 => {
            let o = acc.multiply(dist).unwrap();
            ov |= o.overflow;
            Some(if o.minus_zero_shortcut {
                0
            } else {
                24 + odd + 18 * o.additions
            })
        }
        14 | 64 => match acc.divide(dist, op == 64) {
            Ok(o) => Some(64 + odd + 18 * o.subtractions),
            Err(_) => {
                ov = true;
                None
            }
        },
        30 | 31 | 35 => {
            match op {
                30 => acc.shift_right(da % 10),
                31 => acc.shift_right_round(da % 10),
                _ => acc.shift_left(da % 10),
            }
            .unwrap();
            Some(3 + (op == 31) as u32 + odd + 2 * (da % 10))
        }
        36 => {
            let o = acc.shift_left_and_count(da % 10).unwrap();
            ov |= o.overflow;
            Some(3 + odd + 2 * o.shifts)
        }
        2 | 32 | 33 | 37 | 38 => {
            let kind = match op {
                2 => AddKind::Unnormalized,
                32 => AddKind::Add,
                33 => AddKind::Subtract,
                37 => AddKind::AddAbsolute,
                _ => AddKind::SubtractAbsolute,
            };
            let o = float::add(&mut acc, &mut dist, kind).unwrap();
            ov |= o.overflow;
            Some(o.word_times + odd)
        }
        39 => {
            let o = float::multiply(&mut acc, &dist).unwrap();
            ov |= o.overflow;
            Some(o.word_times + odd)
        }
        34 => match float::divide(&mut acc, &dist) {
            Ok(o) => {
                ov |= o.overflow;
                Some(o.word_times + odd)
            }
            Err(_) => {
                ov = true;
                None
            }
        },
        _ => return None,
    };
    Some(Run { acc, dist, ov, s })
}

/// The word times from GO to the next fetch at IA 0002, after executing in iteration `e` with S.
fn next_fetch(e: u32, s: u32) -> u32 {
    let mut t = e + s + 1;
    while t % 50 != 2 {
        t += 1;
    }
    t
}

#[test]
fn simh_instruction_vectors() {
    let Some(path) = kit::file("instruction_vectors/vectors.json") else {
        return;
    };
    let all: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let (mut checked, mut bug) = (0, 0);
    for v in all.as_array().unwrap() {
        let name = v["name"].as_str().unwrap();
        let stop = v["result"]["stop"].as_str().unwrap();
        let da = field(v["instr"].as_str().unwrap(), 2, 6);
        if !(stop.starts_with("Programmed") || stop.starts_with("Overflow")) || da >= 8000 {
            continue; // not a drum-operand arithmetic experiment
        }
        let Some(r) = run(v) else { continue };
        let res = &v["result"];
        let mut up = res["ACCUP"].as_str().unwrap().to_string();
        if name.contains("SIMH sign bug") || name == "FSB exp diff >8 (acc larger)" {
            // The real 653: SIMH's result with the sign reversed.
            up = w(&up).negated().to_string();
            bug += 1;
        }
        assert_eq!(r.acc.upper().to_string(), up, "{name}: ACCUP");
        assert_eq!(r.acc.lower().to_string(), res["ACCLO"], "{name}: ACCLO");
        assert_eq!(r.dist.to_string(), res["DIST"], "{name}: DIST");
        assert_eq!(r.ov, res["OV"] == "1", "{name}: OV");
        if let Some(s) = r.s {
            let reads = !matches!(field(v["instr"].as_str().unwrap(), 0, 2), 30 | 31 | 35 | 36);
            let e = match (reads, da % 50) {
                (true, 0) => 50,
                (true, m) => m,
                (false, _) => 1,
            };
            let expected = v["wordtimes_this_go"].as_u64().unwrap() as u32;
            assert_eq!(next_fetch(e, s), expected, "{name}: S = {s} word times");
        }
        checked += 1;
    }
    assert_eq!(bug, 2);
    assert!(checked >= 60, "only {checked} vectors checked");
    eprintln!("{checked} SIMH vectors checked");
}
