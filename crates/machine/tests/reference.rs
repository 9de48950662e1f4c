//! The machine's fixed-point arithmetic (done by the `biquinary` core on bi-quinary digits)
//! against a reference written on binary integers straight from MACHINE.md §2.1–2.4 (SIMH's
//! accumulator: two signed halves and a −0 flag): random accumulators (including halves
//! deposited with different signs, as SIMH's console allows) and operands, every fixed-point op,
//! the same halves, the same overflow indicator, and the execution time S of §2 checked through
//! the word times of the run.

use biquinary::Word;
use machine::{Config, Machine, StopKind};
use proptest::prelude::*;

const D10: i64 = 10_000_000_000;
const D10W: i128 = D10 as i128;
const D20: i128 = D10W * D10W;

fn magnitude() -> impl Strategy<Value = u64> {
    prop_oneof![
        Just(0u64),
        Just(9_999_999_999u64),
        Just(1u64),
        0u64..10,
        0u64..100_000,
        0u64..10_000_000_000,
    ]
}

fn word(negative: bool, m: u64) -> Word {
    Word::from_magnitude(negative, m).unwrap()
}

/// SIMH's accumulator: signed halves and the −0 flag.
#[derive(Clone, Copy, Debug)]
struct Acc {
    u: i64,
    l: i64,
    mz: bool,
}

impl Acc {
    /// As the console deposits give it: upper first, then lower.
    fn deposited(nu: bool, up: u64, nl: bool, lo: u64) -> Acc {
        let s = |n: bool, m: u64| if n { -(m as i64) } else { m as i64 };
        let upper_mz = nu && up == 0;
        let lower_mz = nl && lo == 0;
        Acc {
            u: s(nu, up),
            l: s(nl, lo),
            mz: lower_mz && up == 0 || (upper_mz && lo == 0 && lower_mz),
        }
    }
    fn negative(&self) -> bool {
        self.u < 0 || self.l < 0 || self.mz
    }
    fn is_mz(&self) -> bool {
        self.mz && self.u == 0 && self.l == 0
    }
    fn magnitude(&self) -> i128 {
        self.u.unsigned_abs() as i128 * D10W + self.l.unsigned_abs() as i128
    }
    fn from_magnitude(negative: bool, m: i128) -> Acc {
        let s = if negative { -1 } else { 1 };
        Acc {
            u: s * (m / D10W) as i64,
            l: s * (m % D10W) as i64,
            mz: negative && m == 0,
        }
    }
    /// The halves as 8003 / 8002 show them.
    fn halves(&self) -> (Word, Word) {
        let w = |v: i64| word(v < 0 || (v == 0 && self.is_mz()), v.unsigned_abs());
        (w(self.u), w(self.l))
    }
}

/// §2.1 add: returns (overflow, complemented, −0 shortcut).
fn add(a: &mut Acc, op_neg: bool, op: u64, upper: bool) -> (bool, bool, bool) {
    if op_neg && op == 0 && a.is_mz() {
        return (false, false, true);
    }
    let o = if op_neg { -(op as i64) } else { op as i64 };
    let (mut u, mut l) = (a.u, a.l);
    if upper {
        u += o;
    } else {
        l += o;
        if l >= D10 {
            l -= D10;
            u += 1;
        } else if l <= -D10 {
            l += D10;
            u -= 1;
        }
    }
    let complemented = (u > 0 && l < 0) || (u < 0 && l > 0);
    if u > 0 && l < 0 {
        u -= 1;
        l += D10;
    } else if u < 0 && l > 0 {
        u += 1;
        l -= D10;
    }
    let mut overflow = false;
    if u.abs() >= D10 {
        u -= u.signum() * D10;
        overflow = true;
    }
    *a = Acc { u, l, mz: false };
    (overflow, complemented, false)
}

/// §2.2 multiply, SIMH's loop: (overflow, additions, special −0 case).
fn multiply(a: &mut Acc, op_neg: bool, op: u64) -> (bool, u32, bool) {
    if a.u == 0 && a.l == 1 && !a.mz && op_neg && op == 0 {
        *a = Acc::from_magnitude(true, 0);
        return (false, 0, true);
    }
    let negative = a.negative() ^ op_neg;
    let m = op as i128;
    let top = D20 / 10;
    let mut x = a.magnitude();
    let (mut additions, mut overflow) = (0u32, false);
    for _ in 0..10 {
        let d = x / top;
        x = (x % top) * 10;
        let mut k = 0;
        while k < d {
            x += m;
            additions += 1;
            k += 1;
            if x >= D20 {
                x -= D20;
                overflow = true;
                break;
            }
        }
        if overflow {
            break;
        }
    }
    *a = Acc::from_magnitude(negative && x != 0, x);
    (overflow, additions, false)
}

/// §2.3 divide: `None` for the overflow stop, else the sum of the quotient digits.
fn divide(a: &mut Acc, op_neg: bool, op: u64, reset_upper: bool) -> Option<u32> {
    if op == 0 || op <= a.u.unsigned_abs() {
        return None;
    }
    let negative = a.negative() ^ op_neg;
    let x = a.magnitude();
    let (q, r) = (x / op as i128, x % op as i128);
    let m = if reset_upper { q } else { r * D10W + q };
    *a = Acc::from_magnitude(negative && m != 0, m);
    Some(q.to_string().bytes().map(|b| (b - b'0') as u32).sum())
}

/// §2.4 shifts; returns (overflow, S without the p term).
fn shift(a: &mut Acc, op: u8, n: u32) -> (bool, u32) {
    let neg = a.negative();
    let m = a.magnitude();
    let p = |k: u32| 10i128.pow(k);
    match op {
        30 => {
            *a = Acc::from_magnitude(neg, m / p(n));
            (false, 3 + 2 * n)
        }
        31 => {
            let k = if n == 0 { 10 } else { n };
            let round = (m / p(k - 1)) % 10 >= 5;
            *a = Acc::from_magnitude(neg, m / p(k) + round as i128);
            (false, 4 + 2 * n)
        }
        35 => {
            *a = Acc::from_magnitude(neg, (m * p(n)) % D20);
            (false, 3 + 2 * n)
        }
        _ => {
            let neg = neg && !a.is_mz();
            let top = D20 / 10;
            let (mut x, mut count, mut shifts, mut ov) =
                (m, if n == 0 { 0 } else { 10 - n }, 0, false);
            if x / top != 0 {
                count = 0;
            } else {
                loop {
                    if count == 10 {
                        ov = true;
                        break;
                    }
                    x = (x % top) * 10;
                    count += 1;
                    shifts += 1;
                    if x / top != 0 {
                        break;
                    }
                }
            }
            let x = x - x % 100 + count as i128;
            *a = Acc::from_magnitude(neg, x);
            a.mz = false;
            (ov, 3 + 2 * shifts)
        }
    }
}

/// Run op `op` with DA `da` at 0001 on a machine with the given accumulator deposits and the
/// operand at 0100. The HLT that follows sits at the drum position where the machine is ready
/// if the op took `s` execution word times (MACHINE.md §2's S column), so the word times of the
/// run check S exactly: R ops execute at word time 50 (p = 0), the others at word time 1
/// (p = 1). Returns the machine after the run with the HLT found at once.
fn run(op: u8, da: u16, acc: (bool, u64, bool, u64), operand: Word, s: Option<u32>) -> Machine {
    let exec = if matches!(op, 30 | 31 | 35 | 36) {
        1
    } else {
        50
    };
    let s = s.unwrap_or(0);
    let mut first = None;
    for (early, expect) in [(0u32, exec + s + 1), (1, exec + s + 50)] {
        let hlt = 200 + ((exec + s + 1 - early) % 50) as u16;
        let mut m = Machine::new(Config::default());
        m.write(1, Word::instruction(op, da, hlt));
        m.write(hlt, Word::instruction(1, 0, 0));
        m.write(100, operand);
        assert!(m.set_upper(word(acc.0, acc.1)));
        assert!(m.set_lower(word(acc.2, acc.3)));
        m.set_ar(1);
        let r = m.go(10);
        if r.stop.kind == StopKind::Programmed {
            assert_eq!(r.word_times, expect as u64, "op {op}: S = {s} expected");
        }
        first.get_or_insert(m);
    }
    first.unwrap()
}

fn signs() -> impl Strategy<Value = (bool, bool)> {
    prop_oneof![
        any::<bool>().prop_map(|n| (n, n)),
        (any::<bool>(), any::<bool>())
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn add_family((nu, nl) in signs(), up in magnitude(), lo in magnitude(), oneg: bool,
                  om in magnitude(), which in 0usize..10) {
        let (op, upper, negate, absolute, reset) = [
            (10u8, true, false, false, false), (11, true, true, false, false),
            (15, false, false, false, false), (16, false, true, false, false),
            (17, false, false, true, false), (18, false, true, true, false),
            (60, true, false, false, true), (61, true, true, false, true),
            (65, false, false, false, true), (67, false, false, true, true),
        ][which];
        let mut a = Acc::deposited(nu, up, nl, lo);
        let mut n = oneg && !absolute;
        if negate { n = !n; }
        let (ov, complemented, shortcut) = if reset {
            a = Acc { u: 0, l: 0, mz: false };
            add(&mut a, n, om, upper);
            (false, false, false)
        } else {
            add(&mut a, n, om, upper)
        };
        // p = 0 (even): AU/SU/RAU/RSU 5 + 1, AL… 5 + 0; +2 when complemented; 0 for −0 + −0
        let s = if shortcut { 0 } else { 5 + upper as u32 + 2 * complemented as u32 };
        let m = run(op, 100, (nu, up, nl, lo), word(oneg, om), Some(s));
        prop_assert_eq!((m.upper(), m.lower()), a.halves());
        prop_assert_eq!(m.overflow(), ov);
    }

    #[test]
    fn multiply_by_simh_loop(neg: bool, up in magnitude(), lo in magnitude(), oneg: bool,
                             om in magnitude()) {
        let mut a = Acc::deposited(neg, up, neg, lo);
        let (ov, additions, special) = multiply(&mut a, oneg, om);
        let s = if special { 0 } else { 4 + 20 + 18 * additions };
        let m = run(19, 100, (neg, up, neg, lo), word(oneg, om), Some(s));
        prop_assert_eq!((m.upper(), m.lower()), a.halves());
        prop_assert_eq!(m.overflow(), ov);
    }

    #[test]
    fn divide_with_remainder(neg: bool, up in magnitude(), lo in magnitude(), oneg: bool,
                             om in magnitude(), round: bool) {
        let op = if round { 64 } else { 14 };
        let mut a = Acc::deposited(neg, up, neg, lo);
        let before = a.halves();
        let out = divide(&mut a, oneg, om, round);
        let m = run(op, 100, (neg, up, neg, lo), word(oneg, om), out.map(|d| 64 + 18 * d));
        match out {
            Some(_) => prop_assert_eq!((m.upper(), m.lower()), a.halves()),
            None => {
                prop_assert!(m.overflow());
                prop_assert_eq!((m.upper(), m.lower()), before);
            }
        }
    }

    #[test]
    fn shifts_and_count(neg: bool, up in magnitude(), lo in magnitude(), n in 0u16..10,
                        which in 0usize..4) {
        let op = [30u8, 31, 35, 36][which];
        let mut a = Acc::deposited(neg, up, neg, lo);
        let (ov, s) = shift(&mut a, op, n as u32);
        // p = 1 (odd): +1
        let m = run(op, n, (neg, up, neg, lo), Word::ZERO, Some(s + 1));
        prop_assert_eq!((m.upper(), m.lower()), a.halves());
        prop_assert_eq!(m.overflow(), ov);
    }
}

#[test]
fn split_halves_reaching_ten_to_the_ten() {
    // upper +9999999999, lower −5, AU 1: SIMH complements before testing overflow
    let mut a = Acc::deposited(false, 9_999_999_999, true, 5);
    let (ov, complemented, _) = add(&mut a, false, 1, true);
    assert!(!ov && complemented);
    let m = run(
        10,
        100,
        (false, 9_999_999_999, true, 5),
        word(false, 1),
        Some(8),
    );
    assert_eq!((m.upper(), m.lower()), a.halves());
    assert_eq!(
        a.halves(),
        (word(false, 9_999_999_999), word(false, 9_999_999_995))
    );
    assert!(!m.overflow());
}
