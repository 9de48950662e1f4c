//! Property tests of the 653 floating operations against straightforward integer references
//! of the documented algorithm (MACHINE.md §2.8, real-653 operand signs), plus error bounds
//! against the exact rational result, and `Float8` round trips.

use biquinary::float::{self, AddKind};
use biquinary::{Accumulator, Float8, Word};
use proptest::prelude::*;

/// A floating word's parts: (negative, mantissa, characteristic); zero is (false, 0, 0).
type Parts = (bool, i128, i32);

fn normalised() -> impl Strategy<Value = Parts> {
    prop_oneof![
        8 => (any::<bool>(), 10_000_000i128..100_000_000, 0i32..100),
        1 => (any::<bool>(), 10_000_000i128..100_000_000, 40i32..60),
        1 => Just((false, 0, 0)),
        1 => (any::<bool>(), prop_oneof![Just(10_000_000i128), Just(99_999_999)], 0i32..100),
    ]
}

fn word((neg, m, c): Parts) -> Word {
    Word::from_magnitude(neg, (m * 100 + c as i128) as u64).unwrap()
}

fn parts(w: &Word) -> Parts {
    let v = w.magnitude().unwrap() as i128;
    (w.is_negative(), v / 100, (v % 100) as i32)
}

/// Round half up on the first dropped digit: m / 10^k.
fn drop_digits(m: i128, k: u32) -> i128 {
    if k == 0 {
        return m;
    }
    m / 10i128.pow(k) + (m / 10i128.pow(k - 1) % 10 >= 5) as i128
}

/// The documented FAD on integers (b already negated / made absolute): (result, overflow);
/// `normalise` false for UFA.
fn reference_add(a: Parts, b: Parts, normalise: bool) -> (Parts, bool) {
    let (big, small) = if a.2 >= b.2 { (a, b) } else { (b, a) };
    let k = (big.2 - small.2) as u32;
    let small_m = if k > 8 { 0 } else { drop_digits(small.1, k) };
    let signed = |neg: bool, m: i128| if neg { -m } else { m };
    let s = signed(big.0, big.1) + signed(small.0, small_m);
    let (neg, mut m, mut c) = (s < 0, s.abs(), big.2);
    let mut overflow = false;
    if m >= 100_000_000 {
        m = drop_digits(m, 1);
        c += 1;
        if c > 99 {
            overflow = true;
            c = 0;
        }
    }
    if m == 0 {
        return ((false, 0, 0), overflow);
    }
    while normalise && m < 10_000_000 {
        if c == 0 {
            overflow = true;
            break;
        }
        c -= 1;
        m *= 10;
    }
    ((neg, m, c), overflow)
}

/// Characteristic wrap modulo 100 with overflow, then the parts.
fn wrap(neg: bool, mut m: i128, mut c: i32) -> (Parts, bool) {
    if m == 100_000_000 {
        m = 10_000_000;
        c += 1;
    }
    ((neg, m, c.rem_euclid(100)), !(0..=99).contains(&c))
}

fn reference_mul(a: Parts, b: Parts) -> (Parts, bool) {
    if a.1 == 0 || b.1 == 0 {
        return ((false, 0, 0), false);
    }
    let p = a.1 * b.1;
    let (keep, c) = if p < 1_000_000_000_000_000 {
        (drop_digits(p, 7), a.2 + b.2 - 51)
    } else {
        (drop_digits(p, 8), a.2 + b.2 - 50)
    };
    wrap(a.0 != b.0, keep, c)
}

fn reference_div(a: Parts, b: Parts) -> (Parts, bool) {
    if a.1 == 0 {
        return ((false, 0, 0), false);
    }
    let (q, c) = if a.1 >= b.1 {
        (a.1 * 100_000_000 / b.1, a.2 - b.2 + 51)
    } else {
        (a.1 * 1_000_000_000 / b.1, a.2 - b.2 + 50)
    };
    wrap(a.0 != b.0, drop_digits(q, 1), c)
}

fn presented(b: Parts, kind: AddKind) -> Parts {
    let zero_or = |neg: bool| if b.1 == 0 { b.0 } else { neg };
    match kind {
        AddKind::Add | AddKind::Unnormalized => b,
        AddKind::Subtract => (zero_or(!b.0), b.1, b.2),
        AddKind::AddAbsolute => (false, b.1, b.2),
        AddKind::SubtractAbsolute => (zero_or(true), b.1, b.2),
    }
}

fn kind() -> impl Strategy<Value = AddKind> {
    prop_oneof![
        Just(AddKind::Add),
        Just(AddKind::Subtract),
        Just(AddKind::AddAbsolute),
        Just(AddKind::SubtractAbsolute),
        Just(AddKind::Unnormalized)
    ]
}

fn rau(a: Parts) -> Accumulator {
    let w = word(a);
    Accumulator::from_halves(w, Word::ZERO, w.is_negative())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn floating_add_matches_reference(a in normalised(), b in normalised(), kind in kind()) {
        let mut acc = rau(a);
        let mut dist = word(b);
        let o = float::add(&mut acc, &mut dist, kind).unwrap();
        let normalise = kind != AddKind::Unnormalized;
        let (r, overflow) = reference_add(a, presented(b, kind), normalise);
        prop_assert_eq!(parts(&acc.upper()), r);
        prop_assert!(acc.lower().is_zero());
        prop_assert_eq!(o.overflow, overflow);
        prop_assert_eq!(dist, if a.2 > b.2 { word(a) } else { word(b) });
        // Against the exact sum (no over/underflow): within 6 units of the larger's last place.
        let bb = presented(b, kind);
        if !overflow && normalise && (a.2 - bb.2).abs() <= 8 {
            let (big, small) = if a.2 >= bb.2 { (a, bb) } else { (bb, a) };
            let k = 10i128.pow((big.2 - small.2) as u32);
            let sg = |p: Parts| if p.0 { -p.1 } else { p.1 };
            let exact = sg(big) * k + sg(small); // in units of 10^(big.c − 58) / k
            let shift = r.2 - big.2; // result scale relative to big
            let scale = if r.1 == 0 { 1 } else { 10i128.pow((-shift).max(0) as u32) };
            let got = if r.1 == 0 { 0 } else { sg(r) * k * 10i128.pow(shift.max(0) as u32) };
            let tolerance = 6 * k * if r.1 == 0 { 1 } else { scale };
            let exact = if r.1 == 0 { exact } else { exact * scale };
            prop_assert!((got - exact).abs() <= tolerance, "{:?} {:?} -> {:?}", a, bb, r);
        }
    }

    #[test]
    fn floating_multiply_matches_reference(a in normalised(), b in normalised()) {
        let mut acc = rau(a);
        let o = float::multiply(&mut acc, &word(b)).unwrap();
        let (r, overflow) = reference_mul(a, b);
        prop_assert_eq!(parts(&acc.upper()), r);
        prop_assert!(acc.lower().is_zero());
        prop_assert_eq!(o.overflow, overflow);
    }

    #[test]
    fn floating_divide_matches_reference(a in normalised(), b in normalised()) {
        let mut acc = rau(a);
        match float::divide(&mut acc, &word(b)) {
            Err(_) => prop_assert_eq!(b.1, 0),
            Ok(o) => {
                let (r, overflow) = reference_div(a, b);
                prop_assert_eq!(parts(&acc.upper()), r);
                prop_assert!(acc.lower().is_zero());
                prop_assert_eq!(o.overflow, overflow);
            }
        }
    }

    #[test]
    fn float8_round_trips(x in -1e40f64..1e40) {
        let Ok(f) = Float8::from_f64(x) else {
            prop_assert!(x.abs() < 1e-50);
            return Ok(());
        };
        let back = f.to_f64();
        prop_assert!((back - x).abs() <= x.abs() * 5.000001e-8, "{} -> {} -> {}", x, f, back);
        prop_assert_eq!(f.to_string().parse::<Float8>().unwrap(), f);
        prop_assert_eq!(Float8::from_f64(back).unwrap(), f);
    }

    #[test]
    fn float8_ops_are_the_machine_ops(a in normalised(), b in normalised()) {
        let (fa, fb) = (Float8::from_word(word(a)).unwrap(), Float8::from_word(word(b)).unwrap());
        let (r, overflow) = reference_add(a, b, true);
        match fa.add(fb) {
            Ok(s) => prop_assert_eq!(parts(&s.word()), r),
            Err(_) => prop_assert!(overflow),
        }
        let (r, overflow) = reference_mul(a, b);
        match fa.mul(fb) {
            Ok(p) => prop_assert_eq!((parts(&p.word()), overflow), (r, false)),
            Err(_) => prop_assert!(overflow),
        }
    }
}

/// The literal FMP/FDV algorithms (MACHINE.md §2.8, SIMH's order of steps) on integers, with
/// whatever the lower half holds and unnormalised mantissas: the 20-digit accumulator as one
/// number. What the core does by digit counts (and by the literal loops where it must) is
/// checked against these, word times and indicators included.
mod literal {
    pub const E10: i128 = 10_000_000_000;
    const E20: i128 = E10 * E10;

    /// (upper, lower, overflow, underflow, word times, negative) of a finished operation.
    pub type Out = (i128, i128, bool, bool, u32, bool);

    /// The round-and-normalise step on the 20-digit accumulator `acc`.
    pub fn round_and_normalise(
        mut acc: i128,
        mut c: i32,
        neg: bool,
        mut wt: u32,
        mut of: bool,
    ) -> Out {
        let mut uf = false;
        if acc / (E20 / 10) == 0 {
            acc = acc * 10 % E20;
            if c == 0 {
                of = true;
                uf = true;
            }
            c -= 1;
            wt += 2;
        }
        let mut m = acc / E10;
        if m / 10 % 10 >= 5 {
            m += 100;
            if m >= E10 {
                m = E10 / 10;
                c += 1;
                wt += 2;
            }
        }
        m -= m % 100;
        while m != 0 && m < E10 / 10 {
            if c == 0 {
                of = true;
                uf = true;
                break;
            }
            c -= 1;
            m *= 10;
            wt += 2;
        }
        if c < 0 {
            c += 100;
            of = true;
            uf = true;
        } else if c > 99 {
            c -= 100;
            of = true;
        }
        if m == 0 {
            (0, 0, of, uf, wt, false)
        } else {
            (m + c as i128, 0, of, uf, wt, neg)
        }
    }

    /// FMP of the accumulator (upper `a` ×100 mantissa and characteristic, lower `lower`) by `b`.
    pub fn fmp(a: (bool, i128, i32), lower: i128, b: (bool, i128, i32)) -> Out {
        if a.1 == 0 || b.1 == 0 {
            return (0, 0, false, false, 9, false);
        }
        let (mut acc, m) = (a.1 * 100 * E10 + lower, b.1 * 100);
        let (mut additions, mut of) = (0u32, false);
        'steps: for _ in 0..10 {
            let d = acc / (E20 / 10);
            acc = acc % (E20 / 10) * 10;
            for _ in 0..d {
                additions += 1;
                acc += m;
                if acc >= E20 {
                    acc -= E20;
                    of = true;
                    break 'steps;
                }
            }
        }
        let c = a.2 + b.2 - 50;
        round_and_normalise(acc, c, a.0 != b.0, 9 + 20 + 18 * additions, of)
    }

    /// FDV of the accumulator (upper `a`, lower `lower`) by `b` (mantissa ≠ 0).
    pub fn fdv(a: (bool, i128, i32), lower: i128, b: (bool, i128, i32)) -> Out {
        if a.1 == 0 {
            return (0, 0, false, false, 25, false);
        }
        let (mut e, mut u, mut l, d) = (0i128, a.1, lower, b.1);
        let (mut c, mut wt) = (a.2 - b.2 + 50, 25u32);
        for digit in 1..=10 {
            loop {
                let (mut r, borrow) = if u >= d {
                    (u - d, false)
                } else {
                    (u - d + E10, true)
                };
                if borrow {
                    if e == 0 {
                        break;
                    }
                    e -= 1;
                }
                l += 10;
                if l >= E10 {
                    l -= E10;
                    r = (r + 1) % E10;
                }
                u = r;
                wt += 18;
            }
            if digit == 10 {
                break;
            }
            if digit == 9 && l / (E10 / 10) != 0 {
                c += 1;
                break;
            }
            e = u / (E10 / 10);
            u = u % (E10 / 10) * 10 + l / (E10 / 10);
            l = l % (E10 / 10) * 10;
            wt += 2;
        }
        round_and_normalise(l * E10 + l, c, a.0 != b.0, wt, false)
    }
}

/// Any mantissa, normalised or not (zero included), any characteristic.
fn any_parts() -> impl Strategy<Value = Parts> {
    (any::<bool>(), 0i128..100_000_000, 0i32..100)
}

/// A lower half: zero (the usual case), anything, or near 10^10 (so that FDV's tens carry out
/// of it into the upper).
fn any_lower() -> impl Strategy<Value = i128> {
    prop_oneof![
        Just(0i128),
        0i128..literal::E10,
        literal::E10 - 1_000..literal::E10,
    ]
}

fn result(acc: &Accumulator, o: &float::FloatOutcome) -> literal::Out {
    let (u, l) = (acc.upper(), acc.lower());
    (
        u.magnitude().unwrap() as i128,
        l.magnitude().unwrap() as i128,
        o.overflow,
        o.underflow,
        o.word_times,
        acc.is_negative(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn fmp_with_any_lower_half_is_the_literal_algorithm(
        a in any_parts(),
        b in any_parts(),
        lower in any_lower(),
    ) {
        let w = word(a);
        let mut acc = Accumulator::from_halves(w, Word::from_magnitude(false, lower as u64).unwrap(), w.is_negative());
        let o = float::multiply(&mut acc, &word(b)).unwrap();
        prop_assert_eq!(result(&acc, &o), literal::fmp(a, lower, b));
    }

    #[test]
    fn fdv_with_any_lower_half_is_the_literal_algorithm(
        a in any_parts(),
        // a normalised divisor (an unnormalised one makes the literal loop long; it has its
        // own tests in tests/float.rs)
        b in (any::<bool>(), 10_000_000i128..100_000_000, 0i32..100),
        lower in any_lower(),
    ) {
        let w = word(a);
        let mut acc = Accumulator::from_halves(w, Word::from_magnitude(false, lower as u64).unwrap(), w.is_negative());
        let o = float::divide(&mut acc, &word(b)).unwrap();
        prop_assert_eq!(result(&acc, &o), literal::fdv(a, lower, b));
    }
}
