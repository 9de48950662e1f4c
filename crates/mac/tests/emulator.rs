//! Compiled programs run on the project's 650: MAC → SOAP (mac) → load deck (soap) → machine.
//! Only programs that need no runtime library. Results are read from the drum and checked
//! against independent host computations: f64 with a stated tolerance, and, for Gill's method,
//! a host model of the 653's FAD/FMP written here from MACHINE.md §2.8 (8-digit decimal,
//! rounding as the 653 does) that must agree to the last digit.

use biquinary::Word;
use machine::{Card, Config, DrumSize, Machine, StopKind, Wiring};

struct Run {
    m: Machine,
    asm: soap::Assembly,
    compiled: mac::Compiled,
}

fn run(src: &str) -> Run {
    let compiled = mac::compile(src, "t.mac").unwrap_or_else(|d| panic!("{d:#?}"));
    let asm = soap::assemble(&compiled.soap, &soap::Options::default());
    let problems: Vec<String> = asm
        .diagnostics
        .iter()
        .filter(|d| d.severity != soap::Severity::Note)
        .map(|d| d.to_string())
        .collect();
    assert!(
        problems.is_empty() && asm.halt.is_none(),
        "{problems:#?}\n{}",
        compiled.soap
    );
    let cards: Vec<Card> = asm.deck.iter().map(|l| Card::from_text(l)).collect();
    let mut m = Machine::new(Config {
        drum: DrumSize::K2,
        storage_unit: true,
        table_lookup_equal: false,
        timing: false,
        ..Config::default()
    });
    m.load_reader(cards, Wiring::EightWord);
    m.console.storage_entry = Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
    let load = m.go(100_000);
    assert_eq!(load.stop.kind, StopKind::HopperEmpty, "{load:?}");
    m.set_ar(compiled.entry);
    let r = m.go(5_000_000);
    assert_eq!(r.stop.kind, StopKind::Programmed, "{r:?}");
    assert_eq!(r.stop.ar, mac::runtime::STOP_CODE, "{r:?}");
    Run { m, asm, compiled }
}

impl Run {
    fn word(&self, addr: u16) -> i64 {
        self.m
            .read(addr)
            .expect("drum word")
            .to_i64()
            .expect("valid word")
    }

    fn addr(&self, name: &str) -> u16 {
        let s = self
            .asm
            .symbols
            .iter()
            .find(|s| s.name.trim().eq_ignore_ascii_case(name))
            .unwrap_or_else(|| panic!("no symbol {name}"));
        s.value as u16
    }

    /// The word of a scalar variable.
    fn var(&self, name: &str) -> i64 {
        self.word(self.addr(name))
    }

    /// Floating value of a scalar variable.
    fn float(&self, name: &str) -> f64 {
        value(self.var(name))
    }

    /// Word `k` (0-based) of region x (arrays in name order after the padding).
    fn x(&self, k: u16) -> i64 {
        self.word(self.compiled.data_first + k)
    }
}

/// A 653 floating word's value.
fn value(w: i64) -> f64 {
    let m = (w.abs() / 100) as f64;
    let c = (w.abs() % 100) as i32;
    let v = m * 10f64.powi(c - 58);
    if w < 0 {
        -v
    } else {
        v
    }
}

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs().max(1e-30)
}

#[test]
fn arithmetic_and_precedence() {
    let r = run(concat!(
        "      INTEGER I, J, K\n",
        "      A = 3, B = 4, C = 2.5, D = 10, E = 4\n",
        "      Y1 = A + B*C - D/E\n",
        "      Y2 = -(A - B)*(C + D)\n",
        "      Y3 = A**2 + B**3 - A**(-1) + B**0\n",
        "      Y4 = ABS(A - B) + ABS(B - A)\n",
        "      Y5 = (A + B)/(C - D) - A/B/C\n",
        "      I = 7, J = I*3 - 2, K = -J + I\n",
        "      Y6 = C/B*2 + ABS(-E)\n",
        "      Y7 = -E*C - (A - B*(C - 1))\n",
        "      Y8 = MIN(A, B) + 10*MAX(A, B) + 100*MIN(B, A) + 1000*MAX(-A, -B)\n",
        "      Y9 = MIN(C, C) + MAX(-C, -C)\n",
    ));
    let cases = [
        ("Y1", 3.0 + 4.0 * 2.5 - 10.0 / 4.0),
        ("Y2", -(3.0 - 4.0) * (2.5 + 10.0)),
        ("Y3", 9.0 + 64.0 - 1.0 / 3.0 + 1.0),
        ("Y4", 2.0),
        ("Y5", 7.0 / (2.5 - 10.0) - 3.0 / 4.0 / 2.5),
        ("Y6", 2.5 / 4.0 * 2.0 + 4.0),
        ("Y7", -4.0 * 2.5 - (3.0 - 4.0 * 1.5)),
        ("Y8", 3.0 + 40.0 + 300.0 - 3000.0),
        ("Y9", 0.0),
    ];
    for (name, want) in cases {
        let got = r.float(name);
        assert!(close(got, want, 1e-7), "{name}: got {got}, want {want}");
    }
    assert_eq!((r.var("I"), r.var("J"), r.var("K")), (7, 19, -12));
    // Exactly representable results are exact.
    assert_eq!(r.var("Y1"), 1_050_000_052);
    assert_eq!(r.var("Y7"), -7_000_000_051);
}

#[test]
fn relations_loops_and_labels() {
    let r = run(concat!(
        "      INTEGER I, N, S, F\n",
        "      A = 1, B = 2, F = 0\n",
        "      IF A < B GO TO 1\n",
        "      F = F + 1\n",
        "    1 IF A > B GO TO 2\n",
        "      F = F + 10\n",
        "    2 IF A >= A GO TO 3\n",
        "      F = F + 100\n",
        "    3 IF B <= A GO TO 4\n",
        "      F = F + 1000\n",
        "    4 IF A = B GO TO 5\n",
        "      F = F + 10000\n",
        "    5 IF A /= B GO TO 6\n",
        "      F = F + 100000\n",
        "    6 N = 10, S = 0\n",
        "      FOR I = 1 TO N\n",
        "      S = S + I*I\n",
        "      END\n",
        "      FOR I = N TO 1 STEP -3\n",
        "      S = S + 1000*I\n",
        "      END\n",
        "      FOR I = 5 TO 4\n",
        "      S = -1\n",
        "      END\n",
        "      X = 0\n",
        "   10 X = X + 0.25\n",
        "      IF X < 2 GO TO 10\n",
    ));
    // Taken branches skip their increments: < yes, > no (+10), >= yes, <= no (+1000),
    // = no (+10000), /= yes.
    assert_eq!(r.var("F"), 11010);
    assert_eq!(r.var("S"), 385 + 1000 * (10 + 7 + 4 + 1));
    assert_eq!(r.var("I"), 5);
    assert_eq!(r.float("X"), 2.0);
}

#[test]
fn matrix_multiply_with_subscripts() {
    let r = run(concat!(
        "      INTEGER I, J, K\n",
        "      ARRAY A(3,4), B(4,2), C(3,2), V(4)\n",
        "      XI = 0\n",
        "      FOR I = 1 TO 3\n",
        "      XI = XI + 1, XJ = 0\n",
        "      FOR J = 1 TO 4\n",
        "      XJ = XJ + 1\n",
        "      A$(I,J) = XI + XJ/10\n",
        "      END\n",
        "      END\n",
        "      XJ = 0\n",
        "      FOR J = 1 TO 4\n",
        "      V$J = 0, XJ = XJ + 1, XK = 0\n",
        "      FOR K = 1 TO 2\n",
        "      XK = XK + 1\n",
        "      B$(J,K) = (XJ - XK)/2\n",
        "      END\n",
        "      END\n",
        "      FOR I = 1 TO 3\n",
        "      FOR K = 1 TO 2\n",
        "      S = 0\n",
        "      FOR J = 1 TO 4\n",
        "      S = S + A$(I,J)*B$(J,K)\n",
        "      END\n",
        "      C$(I,K) = S\n",
        "      END\n",
        "      END\n",
        "      V$(1+1) = C$(3,2) + V$1\n",
    ));
    // Region x: padding of 4 words (the widest row), then A (12), B (8), C (6), V (4).
    let c0 = 4 + 12 + 8;
    for i in 1..=3 {
        for k in 1..=2 {
            let want: f64 = (1..=4)
                .map(|j| {
                    (f64::from(i) + f64::from(j) / 10.0) * ((f64::from(j) - f64::from(k)) / 2.0)
                })
                .sum();
            let got = value(r.x(c0 + (i - 1) * 2 + (k - 1)));
            assert!(close(got, want, 1e-7), "C({i},{k}) = {got}, want {want}");
        }
    }
    assert_eq!(r.x(c0 + 6 + 1), r.x(c0 + 5));
}

#[test]
fn subroutines_and_statement_functions() {
    let r = run(concat!(
        "      DEF F(U, W) = U*W + C\n",
        "      C = 1, X = 0\n",
        "      CALL BUMP\n",
        "      CALL BUMP\n",
        "      CALL BUMP\n",
        "      Y = F(X, 2) + F(1.0, 1.0)\n",
        "      STOP\n",
        "      SUBROUTINE BUMP\n",
        "      X = X + 1\n",
        "      IF X < 3 GO TO 9\n",
        "      X = X + 10\n",
        "      GO TO 8\n",
        "    9 RETURN\n",
        "    8 END\n",
    ));
    assert_eq!(r.float("X"), 13.0);
    assert_eq!(r.float("Y"), 13.0 * 2.0 + 1.0 + 2.0);
}

// ---------------------------------------------------------------------------------------------
// Host model of the 653 (MACHINE.md §2.8), for Gill's method.

#[derive(Clone, Copy, Debug, PartialEq)]
struct F {
    neg: bool,
    m: i64, // 8-digit mantissa, 0 for zero
    c: i64, // characteristic
}

impl F {
    fn word(self) -> i64 {
        let w = self.m * 100 + self.c;
        if self.neg {
            -w
        } else {
            w
        }
    }
    fn from_word(w: i64) -> F {
        F {
            neg: w < 0,
            m: w.abs() / 100,
            c: w.abs() % 100,
        }
    }
    fn signed(self) -> i64 {
        if self.neg {
            -self.m
        } else {
            self.m
        }
    }
    fn neg(self) -> F {
        F {
            neg: !self.neg && self.m != 0,
            ..self
        }
    }
}

const ZERO: F = F {
    neg: false,
    m: 0,
    c: 0,
};

/// Shift a mantissa right k places, rounding half up on the first digit dropped.
fn shift_round(m: i64, k: i64) -> i64 {
    let p = 10i64.pow(k as u32);
    m / p + i64::from((m % p) * 10 / p >= 5)
}

fn fad(a: F, b: F) -> F {
    let k = a.c - b.c;
    // (smaller-characteristic operand, larger one)
    let (small, big) = if k >= 0 { (b, a) } else { (a, b) };
    let k = k.abs();
    if k > 8 {
        return if big.m == 0 { ZERO } else { big };
    }
    let sm = shift_round(small.m, k);
    let s = big.signed() + if small.neg { -sm } else { sm };
    let mut c = big.c;
    let mut mag = s.abs();
    if mag >= 100_000_000 {
        mag = shift_round(mag, 1);
        c += 1;
    }
    if mag == 0 {
        return ZERO;
    }
    while mag < 10_000_000 {
        mag *= 10;
        c -= 1;
    }
    F {
        neg: s < 0,
        m: mag,
        c,
    }
}

fn fmp(a: F, b: F) -> F {
    if a.m == 0 || b.m == 0 {
        return ZERO;
    }
    let p = a.m as i128 * b.m as i128; // 15 or 16 digits
    let mut c = a.c + b.c - 50;
    let (q, r_digit) = if p >= 1_000_000_000_000_000 {
        (p / 100_000_000, (p / 10_000_000) % 10)
    } else {
        c -= 1;
        (p / 10_000_000, (p / 1_000_000) % 10)
    };
    let mut m = q as i64 + i64::from(r_digit >= 5);
    if m >= 100_000_000 {
        m /= 10;
        c += 1;
    }
    F {
        neg: a.neg != b.neg,
        m,
        c,
    }
}

fn lit(s: &str) -> F {
    F::from_word(mac::word::float_word(s).unwrap().magnitude as i64)
}

/// One Gill step as docs/mac.md §6 specifies; `deriv` gives f from (t, y).
fn gill_step(t: &mut F, y: &mut [F], q: &mut [F], h: F, deriv: &dyn Fn(F, &[F]) -> Vec<F>) {
    let a = [
        lit("0.5"),
        lit("0.29289322"),
        lit("1.7071068"),
        lit("0.16666667"),
    ];
    let b = [lit("2"), lit("1"), lit("1"), lit("2")];
    let c = [lit("0.5"), lit("0.29289322"), lit("1.7071068"), lit("0.5")];
    let three = lit("3");
    let t0 = *t;
    for j in 0..4 {
        match j {
            1 => *t = fad(fmp(h, lit("0.5")), t0),
            3 => *t = fad(h, t0),
            _ => {}
        }
        let f = deriv(*t, y);
        for i in (0..y.len()).rev() {
            let k = fmp(f[i], h);
            let s = fmp(q[i], b[j]);
            let r = fmp(fad(s.neg(), k), a[j]);
            let yn = fad(r, y[i]);
            let dy = fad(y[i].neg(), yn);
            y[i] = yn;
            let u = fmp(dy, three);
            let v = fmp(k, c[j]);
            q[i] = fad(fad(v.neg(), u), q[i]);
        }
    }
}

#[test]
fn host_model_matches_the_machine_spec_examples() {
    assert_eq!(fmp(lit("2"), lit("3")).word(), 6_000_000_051);
    assert_eq!(fad(lit("2.0"), lit("0.1").neg()).word(), 1_900_000_051);
    assert_eq!(fad(lit("0.5"), lit("0.5")).word(), 1_000_000_051);
    assert_eq!(fad(lit("99999999"), lit("1")).word(), 1_000_000_059);
    assert_eq!(fmp(lit("0.33333333"), lit("3")).word(), 9_999_999_950);
}

#[test]
fn gill_exponential_growth_matches_the_host_model_digit_for_digit() {
    let r = run(concat!(
        "      INTEGER N\n",
        "      ARRAY R(10)\n",
        "      T = 0, H = 0.1, Y = 1\n",
        "      FOR N = 1 TO 10\n",
        "      INTEGRATE T STEP H: Y\n",
        "         D Y = Y\n",
        "      END\n",
        "      R$N = Y\n",
        "      END\n",
    ));
    let (mut t, h) = (ZERO, lit("0.1"));
    let (mut y, mut q) = (vec![lit("1")], vec![ZERO]);
    for n in 0..10u16 {
        gill_step(&mut t, &mut y, &mut q, h, &|_, y: &[F]| vec![y[0]]);
        assert_eq!(r.x(n), y[0].word(), "step {}", n + 1);
        let exact = (0.1 * f64::from(n + 1)).exp();
        assert!(close(value(r.x(n)), exact, 1e-6), "step {}", n + 1);
    }
    assert_eq!(r.var("T"), t.word());
    // y, f, q follow R in region x: q holds Gill's accumulator after the last step.
    assert_eq!(r.x(12), q[0].word());
}

#[test]
fn gill_harmonic_oscillator_matches_the_host_model_digit_for_digit() {
    let r = run(concat!(
        "      INTEGER N\n",
        "      ARRAY P(20), Q(20)\n",
        "      T = 0, H = 0.1, W = 4, X = 1, V = 0\n",
        "      FOR N = 1 TO 10\n",
        "      INTEGRATE T STEP H STEPS 2: X, V\n",
        "         ACC = -W*X\n",
        "         D X = V,  D V = ACC\n",
        "      END\n",
        "      P$N = X, Q$N = V\n",
        "      END\n",
    ));
    let (mut t, h, w) = (ZERO, lit("0.1"), lit("4"));
    let (mut y, mut q) = (vec![lit("1"), ZERO], vec![ZERO, ZERO]);
    let deriv = move |_t: F, y: &[F]| vec![y[1], fmp(w.neg(), y[0])];
    for n in 0..10u16 {
        gill_step(&mut t, &mut y, &mut q, h, &deriv);
        gill_step(&mut t, &mut y, &mut q, h, &deriv);
        assert_eq!(r.x(n), y[0].word(), "x after step {}", 2 * (n + 1));
        assert_eq!(r.x(20 + n), y[1].word(), "v after step {}", 2 * (n + 1));
        let tt = 0.2 * f64::from(n + 1);
        // Gill's local error is about (2h)^5/120 = 3e-6 per step here.
        assert!((value(r.x(n)) - (2.0 * tt).cos()).abs() < 1e-4, "x at {tt}");
        assert!(
            (value(r.x(20 + n)) + 2.0 * (2.0 * tt).sin()).abs() < 2e-4,
            "v at {tt}"
        );
    }
    assert_eq!(r.var("T"), t.word());
}

#[test]
fn gill_stage_times_and_held_values() {
    // y' = t² (a body variable recomputed at each stage), z' = c (held over the step).
    let r = run(concat!(
        "      INTEGER N, K\n",
        "      T = 0, H = 0.5, Y = 0, Z = 0, C = 3, N = 4\n",
        "      FOR K = 1 TO 2\n",
        "      INTEGRATE T STEP H STEPS N: Y, Z\n",
        "         S = T*T\n",
        "         D Y = S,  D Z = C\n",
        "      END\n",
        "      N = 0\n",
        "      END\n",
    ));
    let (mut t, h, c) = (ZERO, lit("0.5"), lit("3"));
    let (mut y, mut q) = (vec![ZERO, ZERO], vec![ZERO, ZERO]);
    let deriv = move |t: F, _: &[F]| vec![fmp(t, t), c];
    for _ in 0..4 {
        gill_step(&mut t, &mut y, &mut q, h, &deriv);
    }
    // Y and Z are the first two words of region x (no arrays).
    assert_eq!(r.x(0), y[0].word());
    assert_eq!(r.x(1), y[1].word());
    assert_eq!(r.var("T"), t.word());
    // Simpson's rule is exact for t²: y(2) = 8/3; z(2) = 6. STEPS 0 did nothing.
    assert!(close(value(r.x(0)), 8.0 / 3.0, 1e-7), "{}", value(r.x(0)));
    assert_eq!(value(r.x(1)), 6.0);
    assert_eq!(value(r.var("T")), 2.0);
}

#[test]
fn reset_clears_the_gill_accumulators() {
    let r = run(concat!(
        "      T = 0, H = 0.1, Y = 1\n",
        "      INTEGRATE T STEP H: Y\n",
        "         D Y = Y\n",
        "      END\n",
        "      Q1 = Y\n",
        "      RESET\n",
    ));
    // Region x: y, f, q of the block.
    let (mut t, mut y, mut q) = (ZERO, vec![lit("1")], vec![ZERO]);
    gill_step(&mut t, &mut y, &mut q, lit("0.1"), &|_, y: &[F]| vec![y[0]]);
    assert_ne!(q[0].word(), 0, "the step leaves a non-zero q");
    assert_eq!(r.var("Q1"), y[0].word());
    assert_eq!(r.x(2), 0, "RESET set q to +0");
}
