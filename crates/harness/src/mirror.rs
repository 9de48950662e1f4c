//! `programs/trajectory.mac`, statement for statement, as a native program generic over the
//! arithmetic: the native-decimal engine runs it in the 653's floating point (`reference::Decimal653`)
//! so that it rounds where the compiled program rounds.
//!
//! It is the reference model (`crates/reference`, same rules, same constants) in the compiled
//! program's order of operations:
//! - the expressions as `mac` evaluates them (left to right as parsed, `X**2` as `X*X`,
//!   constants rounded to 8 digits, subtraction as the addition of the negated operand);
//! - MAC's INTEGRATE (`crates/mac/src/gill.rs`): stage times t0, fl(fl(h×0.5)+t0) twice and
//!   fl(h+t0); per stage and variable k = fl(h×f), r = fl(a×fl(k − fl(b×q))), y' = fl(y+r),
//!   r' = fl(y' − y) (Gill's trick: the increment actually made), q = fl(fl(fl(3×r') −
//!   fl(c×k)) + q), with a, b, c rounded to 8 digits;
//! - the phase logic, the step schedule and the cards of the program;
//! - the program's SUBROUTINE GAMMA (arctangent by reduction and series) instead of ATAN2.
//!
//! Run in `f64` it agrees with `reference::run::<F64>` to roundoff (a test checks it), which
//! ties the MAC program to the reference model.

use reference::{Arith, Phase, Row, Trajectory};

use crate::engine::DataCard;

/// Gill's constants as MAC holds them (a, b, c), 8 digits.
const GILL: [(f64, f64, f64); 4] = [
    (0.5, 2.0, 0.5),
    (0.29289322, 1.0, 0.29289322),
    (1.7071068, 1.0, 1.7071068),
    (0.16666667, 2.0, 0.5),
];

/// The result of one trajectory: the interval rows and γ at burnout (the burnout card).
#[derive(Clone, Debug, PartialEq)]
pub struct Mirrored {
    /// One row per interval card.
    pub trajectory: Trajectory,
    /// γ at burnout itself, degrees.
    pub gamma_burnout: f64,
}

/// Run the program on one data card.
pub fn run<A: Arith>(card: &DataCard) -> Mirrored {
    Program::<A>::new(card).run()
}

fn k<A: Arith>(x: f64) -> A {
    A::from_f64(x)
}

struct Program<A> {
    ck: A,
    du: A,
    table_i: bool,
    tv: A,
    um: A,
    tu: A,
    tb: A,
    hv: A,
    t: A,
    /// X, Y, VX, VY
    s: [A; 4],
    q: [A; 4],
    u: A,
    vd: A,
    vg: A,
    n: A,
    first_tilt: bool,
    phase: u8,
    rows: Vec<Row>,
}

/// What the start of an interval decides.
struct Interval<A> {
    g: A,
    h: A,
    dm: A,
    lm: A,
}

impl<A: Arith> Program<A> {
    fn new(card: &DataCard) -> Self {
        let ni: A = k(card.n_i);
        let tu = k::<A>(300.0) / ni;
        let tv: A = k(card.tv);
        Program {
            ck: k(card.k),
            du: k(card.tilt_step),
            table_i: card.table_i,
            tv,
            um: k(card.um),
            tu,
            tb: k::<A>(0.9) * tu,
            hv: if tv < k(4.0) { k(1.0) } else { k(4.0) },
            t: A::zero(),
            s: [A::zero(); 4],
            q: [A::zero(); 4],
            u: A::zero(),
            vd: A::zero(),
            vg: A::zero(),
            n: A::zero(),
            first_tilt: true,
            phase: 1,
            rows: Vec::with_capacity(64),
        }
    }

    fn run(mut self) -> Mirrored {
        loop {
            let iv = self.start_interval();
            self.integrate(&iv);
            self.vd = self.vd + iv.h * iv.dm;
            self.vg = self.vg + iv.h * k(32.0) * iv.g.sin();
            self.punch(iv.g);
            // a guard the 650 program does not need: never loop on a non-advancing T
            if self.t >= self.tb || self.rows.len() > 1_000_000 {
                break;
            }
        }
        let [_, _, vx, vy] = self.s;
        let gamma_burnout = (gamma(vy, vx) * k(57.29578)).to_f64();
        if let Some(last) = self.rows.last_mut() {
            last.burnout = true;
        }
        Mirrored {
            trajectory: Trajectory { rows: self.rows },
            gamma_burnout,
        }
    }

    /// Statements 10–40: γ, phase, U, α and the step.
    fn start_interval(&mut self) -> Interval<A> {
        #[allow(clippy::approx_constant)] // the program's 8-digit π/2, on purpose
        let pi_2: A = k(1.5707963);
        let [_, _, vx, vy] = self.s;
        let g = if vx.is_zero() { pi_2 } else { gamma(vy, vx) };
        let mut al = A::zero();
        let mut h;
        if self.phase == 1 && self.t >= self.tv {
            self.phase = 2;
        }
        if self.phase == 1 {
            h = self.tv - self.t;
            if h > self.hv {
                h = self.hv;
            }
        } else {
            h = k(4.0);
            if self.phase == 2 {
                self.u = self.u + self.du;
                if self.u > self.um {
                    self.u = self.um;
                }
                al = (pi_2 - g) - self.u;
                if !self.first_tilt && al >= A::zero() {
                    self.phase = 3;
                    if let Some(last) = self.rows.last_mut() {
                        last.tilt_end = true;
                    }
                } else {
                    self.first_tilt = false;
                    h = k(1.0);
                }
            }
            if self.phase == 3 {
                self.u = pi_2 - g;
                al = A::zero();
                h = k(4.0);
            }
        }
        let dt = self.tb - self.t;
        if h > dt {
            h = dt;
        }
        let (dm, lm) = self.aero(al);
        Interval { g, h, dm, lm }
    }

    fn speed(&self) -> A {
        let [_, _, vx, vy] = self.s;
        (vy * vy + vx * vx).sqrt()
    }

    /// Statements 41–57: D/m and L/m at the interval start.
    fn aero(&self, al: A) -> (A, A) {
        let v = self.speed();
        if v.is_zero() {
            return (A::zero(), A::zero());
        }
        let y = self.s[1];
        let qd = self.ck * v * v * density(y) * self.tu / (self.tu - self.t);
        let m = v / sound(y);
        let cd0 = if self.table_i { cd0_table_i(m) } else { cd0(m) };
        if self.phase != 2 {
            return (qd * cd0, A::zero());
        }
        let a = al.abs();
        let mc = m * a.sin();
        let mut cdc: A = k(0.80);
        if mc >= k(0.4) {
            cdc = k::<A>(-0.49) + k::<A>(3.23) * mc;
            if mc >= k(0.75) {
                cdc = k::<A>(2.36) + k::<A>(-0.573) * mc;
            }
        }
        let a2 = a * a;
        let cl = (k::<A>(2.0) - cd0) * a + k::<A>(11.0) * cdc * a2;
        let cd = cd0 - (k::<A>(1.0) - cd0) * a2 + a * cl;
        (qd * cd, qd * cl)
    }

    /// Statement 60 and the INTEGRATE block.
    fn integrate(&mut self, iv: &Interval<A>) {
        let (su, cu) = (self.u.sin(), self.u.cos());
        let (sg, cg) = (iv.g.sin(), iv.g.cos());
        let (tu, dm, lm) = (self.tu, iv.dm, iv.lm);
        let body = |t: A, s: &[A; 4]| {
            let fm = k::<A>(9652.215) / (tu - t);
            [
                s[2],
                s[3],
                fm * su - dm * cg + lm * sg,
                fm * cu - k(32.0) - dm * sg - lm * cg,
            ]
        };
        let h = iv.h;
        let t0 = self.t;
        for (j, &(a, b, c)) in GILL.iter().enumerate() {
            let t = match j {
                0 => t0,
                1 | 2 => h * k(0.5) + t0,
                _ => h + t0,
            };
            self.t = t;
            let f = body(t, &self.s);
            for i in (0..4).rev() {
                let kk = h * f[i];
                let sq = k::<A>(b) * self.q[i];
                let r = k::<A>(a) * (kk - sq);
                let yn = self.s[i] + r;
                let dr = yn - self.s[i];
                self.s[i] = yn;
                self.q[i] = k::<A>(3.0) * dr - k::<A>(c) * kk + self.q[i];
            }
        }
    }

    /// The interval card.
    fn punch(&mut self, g: A) {
        let v = self.speed();
        let gd = g * k(57.29578);
        let e = k::<A>(0.5) * v * v + k::<A>(32.17405) * self.s[1];
        self.n = self.n + k(1.0);
        let phase = match self.phase {
            1 => Phase::Vertical,
            2 => Phase::Tilt,
            _ => Phase::GravityTurn,
        };
        self.rows.push(Row {
            t: self.t.to_f64(),
            v: v.to_f64(),
            y: self.s[1].to_f64(),
            x: self.s[0].to_f64(),
            gamma_deg: gd.to_f64(),
            e: e.to_f64(),
            v_d: self.vd.to_f64(),
            v_g: self.vg.to_f64(),
            tilt_end: false,
            burnout: false,
            phase,
        });
    }
}

/// SUBROUTINE GAMMA: arctan(VY/|VX|) by argument reduction and the series (the
/// program's own, as the library ARCTAN does not fit beside the other routines). |VX|: VX is
/// negative only by roundoff in vertical flight (cos 1.5707963 ≠ 0), where γ must stay
/// 1.5707963 (Table V prints 89.999999); a vehicle turned past the vertical is out of range.
#[allow(clippy::approx_constant)] // the program's 8-digit π/6 and π/2, on purpose
pub fn gamma<A: Arith>(vy: A, vx: A) -> A {
    let mut z = (vy / vx).abs();
    let mut ga = A::zero();
    let mut sw = false;
    if z > k(1.0) {
        z = k::<A>(1.0) / z;
        sw = true;
    }
    if z > k(0.26794919) {
        z = (k::<A>(1.7320508) * z - k(1.0)) / (k::<A>(1.7320508) + z);
        ga = k(0.52359878);
    }
    let z2 = z * z;
    let mut g = k::<A>(0.090909091) - z2 * k(0.076923077);
    g = k::<A>(0.11111111) - z2 * g;
    g = k::<A>(0.14285714) - z2 * g;
    g = k::<A>(0.2) - z2 * g;
    g = k::<A>(0.33333333) - z2 * g;
    g = z - z * z2 * g + ga;
    if sw {
        // π/2 in two parts: 1.5707963 alone would cost 2.7e-8 rad
        g = k::<A>(1.5707963) - g + k(0.26794897e-7);
    }
    if vy < A::zero() {
        g = -g;
    }
    g
}

/// Statements 41–44: the density ratio of Table VI.
fn density<A: Arith>(y: A) -> A {
    if y < k(36800.0) {
        (-(y / k(32000.0))).exp()
    } else if y < k(120000.0) {
        k::<A>(1.65) * (-(y / k(20800.0))).exp()
    } else if y < k(263000.0) {
        k::<A>(0.51) * (-(y / k(25200.0))).exp()
    } else {
        k::<A>(77.0) * (-(y / k(17000.0))).exp()
    }
}

/// Statements 45–50: the speed of sound of Table VI.
fn sound<A: Arith>(y: A) -> A {
    if y < k(36800.0) {
        k::<A>(1120.0) - k::<A>(0.00417) * y
    } else if y < k(82500.0) {
        k(968.08)
    } else if y < k(168000.0) {
        k::<A>(813.78) + k::<A>(0.00187) * y
    } else if y < k(263000.0) {
        k::<A>(1625.0) - k::<A>(0.00298) * y
    } else {
        k(846.5)
    }
}

/// Statements 49–55: the zero-lift drag coefficient fitted to Table V (the knots of
/// `reference::aerodynamics::CD0_KNOTS`, slopes to 8 digits).
fn cd0<A: Arith>(m: A) -> A {
    if m < k(0.75) {
        k(0.26)
    } else if m < k(1.56083) {
        k::<A>(0.26) + (m - k(0.75)) * k(1.2200091)
    } else if m < k(2.68824) {
        k::<A>(1.24922) + (m - k(1.56083)) * k(-0.29197009)
    } else if m < k(8.9992) {
        k::<A>(0.92005) + (m - k(2.68824)) * k(-0.014305272)
    } else {
        k(0.82977)
    }
}

/// Statements 80–85: C_D0 from Table I as printed (the as-printed model).
fn cd0_table_i<A: Arith>(m: A) -> A {
    if m < k(0.72) {
        k(0.130)
    } else if m < k(1.25) {
        k::<A>(-0.482) + k::<A>(0.850) * m
    } else if m < k(1.90) {
        k::<A>(0.983) + k::<A>(-0.323) * m
    } else if m < k(3.4) {
        k::<A>(0.522) + k::<A>(-0.080) * m
    } else if m < k(7.3) {
        k::<A>(0.328) + k::<A>(-0.023) * m
    } else {
        k(0.155)
    }
}
