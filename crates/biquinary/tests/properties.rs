//! Property tests of the digit-serial arithmetic against i128 arithmetic (MACHINE.md §2.1–2.4):
//! add/subtract into either half with every sign combination (and −0), multiply, divide, shifts.

mod common;
use biquinary::{Accumulator, DivideError, Word};
use common::{acc_of, value};
use proptest::prelude::*;

const D10: i128 = 10_000_000_000;
const D20: i128 = D10 * D10;

/// Magnitudes below 10^digits, biased towards the edges (0, runs of 9s, carries).
fn magnitude(digits: u32) -> impl Strategy<Value = i128> {
    let top = 10i128.pow(digits);
    prop_oneof![
        0..top,
        0..1000i128,
        (0..1000i128).prop_map(move |k| top - 1 - k),
        (0..top / D10.min(top)).prop_map(move |k| k * D10.min(top)),
        (0..digits).prop_map(|p| 10i128.pow(p)),
    ]
}

/// An accumulator: its signed value, and whether it is −0.
fn accumulator() -> impl Strategy<Value = (Accumulator, i128, bool)> {
    (magnitude(20), any::<bool>()).prop_map(|(m, neg)| {
        let a = acc_of(if neg { -m } else { m });
        let a = if neg && m == 0 {
            Accumulator::from_halves(Word::ZERO, Word::ZERO, true)
        } else {
            a
        };
        (a, if neg { -m } else { m }, neg)
    })
}

fn word() -> impl Strategy<Value = Word> {
    (magnitude(10), any::<bool>()).prop_map(|(m, neg)| Word::from_magnitude(neg, m as u64).unwrap())
}

fn wval(w: &Word) -> i128 {
    let m = w.magnitude().unwrap() as i128;
    if w.is_negative() {
        -m
    } else {
        m
    }
}

fn digit_sum(mut x: i128) -> u32 {
    let mut s = 0;
    while x > 0 {
        s += (x % 10) as u32;
        x /= 10;
    }
    s
}

/// The accumulator must hold `v` (zero as +0 unless `minus_zero`).
fn assert_holds(a: &Accumulator, v: i128, minus_zero: bool) {
    assert_eq!(value(a), v, "{a:?}");
    assert_eq!(a.is_negative(), v < 0 || (v == 0 && minus_zero), "{a:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The pre-checked entries (an operand its holder knows valid) do exactly what the checked
    /// ones do with a valid operand, whatever sign the op presents.
    #[test]
    fn prechecked_add_and_reset_add_match_the_checked_ones(
        (a0, _, _) in accumulator(),
        w in word(),
        negative in any::<bool>(),
        upper in any::<bool>(),
    ) {
        let (mut a, mut b) = (a0, a0);
        prop_assert_eq!(a.add_signed(&w, negative, upper), b.add_prechecked(&w, negative, upper));
        prop_assert_eq!(a, b);
        let (mut a, mut b) = (a0, a0);
        prop_assert_eq!(
            a.reset_add_signed(&w, negative, upper),
            b.reset_add_prechecked(&w, negative, upper)
        );
        prop_assert_eq!(a, b);
        // A counter's step, where it applies, is the add (no overflow, no complement), and
        // changes nothing where it does not.
        let (mut a, mut b) = (a0, a0);
        if a.counter_step_prechecked(&w, negative, upper) {
            prop_assert_eq!(b.add_prechecked(&w, negative, upper), Ok(Default::default()));
            prop_assert_eq!(a, b);
            prop_assert_eq!(a.is_negative(), b.is_negative());
        } else {
            prop_assert_eq!(a, a0);
            // declined only for a wider operand, the −0 shortcut's case, or a carry (borrow)
            // that would leave the half
            let half = if upper { a0.upper() } else { a0.lower() };
            let (h, m) = (half.magnitude().unwrap(), w.magnitude().unwrap());
            let leaves = if negative == a0.is_negative() { h + m >= 10_000_000_000 } else { h < m };
            prop_assert!(m >= 10 || w.is_zero() || leaves, "declined: {:?} {:?}", a0, w);
        }
    }

    #[test]
    fn add_matches_i128((a0, v, neg) in accumulator(), w in word(), upper in any::<bool>()) {
        let mut a = a0;
        let o = a.add(w, upper).unwrap();
        let m = wval(&w);
        if neg && v == 0 && w.is_minus_zero() {
            prop_assert!(o.minus_zero_shortcut);
            prop_assert_eq!(a, a0);
            return Ok(());
        }
        let r = v + if upper { m * D10 } else { m };
        prop_assert_eq!(o.overflow, r.abs() >= D20);
        let expect = r.signum() * (r.abs() % D20);
        assert_holds(&a, expect, false);
        // SIMH's "sign flip": the two halves came out with opposite signs.
        let (u, l) = (v.abs() / D10, v.abs() % D10);
        let differ = (m < 0) != neg && m != 0;
        let flip = differ && if upper { l != 0 && m.abs() > u } else { u != 0 && m.abs() > l };
        prop_assert_eq!(o.complemented, flip);
    }

    #[test]
    fn reset_add_matches_i128((a0, _, _) in accumulator(), w in word(), upper in any::<bool>()) {
        let mut a = a0;
        a.reset_add(w, upper).unwrap();
        assert_holds(&a, wval(&w) * if upper { D10 } else { 1 }, false);
    }

    #[test]
    fn multiply_matches_i128((a0, v, neg) in accumulator(), w in word()) {
        let mut a = a0;
        let o = a.multiply(w).unwrap();
        let (u, l) = (v.abs() / D10, v.abs() % D10);
        if u == 0 && l == 1 && !neg && w.is_minus_zero() {
            prop_assert!(o.minus_zero_shortcut);
            assert_holds(&a, 0, true);
            return Ok(());
        }
        // SIMH's loop on a 20-digit integer: carries out of the lower half run into the
        // digits still waiting in the upper (so with a non-zero lower the multiplier digits can
        // change); the first addition that overflows ends the multiply.
        let mm = wval(&w).abs();
        let (mut acc, mut additions, mut overflow) = (v.abs(), 0, false);
        'steps: for _ in 0..10 {
            let d = acc / (D20 / 10);
            acc = acc % (D20 / 10) * 10;
            for _ in 0..d {
                additions += 1;
                acc += mm;
                if acc >= D20 {
                    acc -= D20;
                    overflow = true;
                    break 'steps;
                }
            }
        }
        let sign = if neg != w.is_negative() { -1 } else { 1 };
        prop_assert_eq!((o.overflow, o.additions), (overflow, additions));
        assert_holds(&a, sign * acc, false);
        if l == 0 {
            // The spec's closed form when the lower half starts at zero.
            prop_assert_eq!(acc, u * mm);
            prop_assert_eq!(additions, digit_sum(u));
        }
    }

    #[test]
    fn divide_matches_i128((a0, v, neg) in accumulator(), w in word(), dvr in any::<bool>()) {
        let mut a = a0;
        let d = wval(&w).abs();
        let u = v.abs() / D10;
        match a.divide(w, dvr) {
            Err(DivideError::Overflow) => {
                prop_assert!(d <= u);
                prop_assert_eq!(a, a0);
            }
            Err(e) => prop_assert!(false, "{e}"),
            Ok(o) => {
                prop_assert!(d > u);
                let (q, r) = (v.abs() / d, v.abs() % d);
                let sign = if neg != w.is_negative() { -1 } else { 1 };
                let r = if dvr { 0 } else { r };
                assert_holds(&a, sign * (r * D10 + q), false);
                prop_assert_eq!(o.subtractions, digit_sum(q));
            }
        }
    }

    #[test]
    fn shifts_match_i128((a0, v, neg) in accumulator(), n in 0u32..10) {
        let m = v.abs();
        let signed = |x: i128| if neg { -x } else { x };
        let mut a = a0;
        a.shift_right(n).unwrap();
        prop_assert_eq!(value(&a), signed(m / 10i128.pow(n)));
        prop_assert_eq!(a.is_negative(), neg);
        let mut a = a0;
        a.shift_left(n).unwrap();
        prop_assert_eq!(value(&a), signed(m * 10i128.pow(n) % D20));
        prop_assert_eq!(a.is_negative(), neg);
        let mut a = a0;
        a.shift_right_round(n).unwrap();
        let places = if n == 0 { 10 } else { n };
        let last_out = m / 10i128.pow(places - 1) % 10;
        prop_assert_eq!(value(&a), signed(m / 10i128.pow(places) + (last_out >= 5) as i128));
        prop_assert_eq!(a.is_negative(), neg);
    }

    #[test]
    fn shift_and_count_matches_reference((a0, v, neg) in accumulator(), u in 0u32..10) {
        let mut a = a0;
        let o = a.shift_left_and_count(u).unwrap();
        // Reference from MACHINE.md §2.4 on the integer.
        let mut m = v.abs();
        let top = |m: i128| m / (D20 / 10) != 0;
        let (mut n, mut shifts, mut ov) = (if u == 0 { 0 } else { 10 - u }, 0, false);
        if top(m) {
            n = 0;
        } else {
            loop {
                if n == 10 { ov = true; break; }
                m = m * 10 % D20;
                shifts += 1;
                n += 1;
                if top(m) { break; }
            }
        }
        let m = m - m % 100 + n as i128;
        prop_assert_eq!((o.shifts, o.overflow), (shifts, ov));
        assert_holds(&a, if neg && v != 0 { -m } else { m }, false);
    }
}
