//! The trajectory program, written once: `programs/trajectory.mac` statement for statement, in
//! its order of operations, generic over the arithmetic. Run in the 653's decimal floating point
//! ([`crate::Decimal653`]) it rounds where the compiled program rounds (the `native` engine); run
//! in `f64` it is the reference model (the `native-f64` engine). Every constant comes from one
//! place: [`Params`] (Table III, the step schedule, the model's choices), the tables of
//! [`crate::atmosphere`] (Table VI) and [`crate::aerodynamics`] (Tables I and II, the fitted
//! C_D0 knots) and Gill's coefficients ([`crate::gill`]); the 650 program holds the same values
//! as 8-digit literals (a test in `crates/harness` checks them, and its cards card for card).
//!
//! The rules (measured on Table V, see `../shared/spec/MODEL.md` and `docs/reproduction.md`):
//! - state (X, Y, Vx, Vy) on an inertial flat earth; F/m = c/(Tu − τ) at every stage time τ;
//! - U, D/m and L/m are computed at the start of each interval and held through it;
//! - steps: vertical 4 s if Tv ≥ 4 else 1 s (ending exactly at Tv), tilt 1 s, gravity turn 4 s;
//!   from the first interval start with T ≥ 0.85·Tu every interval is 1 s (the near-burnout
//!   rule: it lands exactly on 0.9·Tu in Table V's cases); a step that would pass 0.9·Tu is
//!   shortened to end there (it never happens in Table V's cases);
//! - the tilt rate and Um are held in radians to 4 digits (0.03491 rad/s; Um = 0.3491 for 20°);
//! - at the start of every interval with T ≥ Tv: U ← min(U + 2°, Um), α = (90° − γ) − U; the
//!   tilt ends at the first such start after the first tilt interval where α ≥ 0: U = 90° − γ,
//!   lift 0, and the row printed at that T carries the star of Table V;
//! - a row holds V, Y, X, E, V_D, V_G at its T but γ from the start of its interval;
//! - γ = arctan(Vy/|Vx|) by the program's own series (SUBROUTINE GAMMA).
//!
//! Bounds: a trajectory stops at burnout, when the vehicle falls back below Y = 0
//! ([`Outcome::Ground`]), or after [`MAX_INTERVALS`] intervals ([`Outcome::IntervalLimit`],
//! unreachable with parameters that pass [`Params::validate`]).

use crate::aerodynamics::{cd0_piecewise, cd0_table_i, cdc_table_ii, lift_drag};
use crate::arith::Arith;
use crate::atmosphere::{density_ratio, speed_of_sound};
use crate::gill::{gill_step, rk4_step, GillCoefficients};
use crate::params::{DataCard, Model, Params, ParamsError, MAX_INTERVALS};

/// Flight phase of an integration interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Vertical flight, T < Tv.
    Vertical,
    /// Programmed tilt, with lift.
    Tilt,
    /// Gravity turn: thrust along the velocity of the interval start, no lift.
    GravityTurn,
}

/// One punched row: the state at the end of an integration interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Time at the end of the interval, s.
    pub t: f64,
    /// Velocity, ft/s.
    pub v: f64,
    /// Altitude, ft.
    pub y: f64,
    /// Horizontal range, ft.
    pub x: f64,
    /// Flight-path angle in degrees, as printed: computed at the START of the interval.
    pub gamma_deg: f64,
    /// Specific energy E = V²/2 + g0·Y, ft·lb/slug.
    pub e: f64,
    /// Velocity loss due to drag, Σ h·(D/m) with D/m at interval starts, ft/s.
    pub v_d: f64,
    /// Velocity loss due to gravity, Σ h·g_ave·sin γ with γ at interval starts, ft/s.
    pub v_g: f64,
    /// The tilt phase ended at this T (the star of Table V).
    pub tilt_end: bool,
    /// This is the burnout row (T = 0.9·Tu).
    pub burnout: bool,
    /// Phase of the interval that ends at T.
    pub phase: Phase,
}

/// How a trajectory ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Outcome {
    /// At burnout, T = 0.9·Tu (the burnout card).
    Burnout,
    /// The vehicle came back below Y = 0 before burnout (the program's ground card); the last
    /// row is the first one with Y < 0.
    Ground,
    /// More than [`MAX_INTERVALS`] intervals (a guard; unreachable with valid parameters).
    IntervalLimit,
}

/// A computed trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// One row per integration interval, in time order.
    pub rows: Vec<Row>,
    /// How it ended.
    pub outcome: Outcome,
    /// γ at burnout itself (the burnout card), degrees; NaN unless [`Outcome::Burnout`].
    pub gamma_burnout: f64,
    /// The largest lift load factor n_L = (L/m)/g0 of the tilt phase (L/m at interval starts,
    /// as integrated); 0 without a tilt interval.
    pub n_l_max: f64,
}

impl Trajectory {
    /// The row whose T equals `t` (to 1e-6 s).
    pub fn row_at(&self, t: f64) -> Option<&Row> {
        self.rows.iter().find(|r| (r.t - t).abs() < 1e-6)
    }

    /// T of the tilt-end row (the star), if the tilt phase ended before burnout.
    pub fn tilt_end_t(&self) -> Option<f64> {
        self.rows.iter().find(|r| r.tilt_end).map(|r| r.t)
    }

    /// The burnout row.
    pub fn burnout(&self) -> Option<&Row> {
        self.rows.last().filter(|r| r.burnout)
    }
}

/// The integrator driving each interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Gill's method with its roundoff accumulators (the 1961 program's MAC solver), in MAC's
    /// order of operations.
    #[default]
    Gill,
    /// Classical RK4 (for comparison only).
    ClassicalRk4,
}

/// Compute the trajectory of `p` with `model` rules in arithmetic `A`, integrated with Gill's
/// method.
///
/// # Panics
/// If `p` fails [`Params::validate`]; use [`try_run`] for untrusted input.
pub fn run<A: Arith>(p: &Params, model: Model) -> Trajectory {
    run_with::<A>(p, model, Integrator::Gill)
}

/// As [`run`], choosing the integrator.
///
/// # Panics
/// If `p` fails [`Params::validate`].
pub fn run_with<A: Arith>(p: &Params, model: Model, integrator: Integrator) -> Trajectory {
    match try_run_with::<A>(p, model, integrator) {
        Ok(t) => t,
        Err(e) => panic!("reference::run: {e}"),
    }
}

/// As [`run`], returning an error for parameters that fail [`Params::validate`].
pub fn try_run<A: Arith>(p: &Params, model: Model) -> Result<Trajectory, ParamsError> {
    try_run_with::<A>(p, model, Integrator::Gill)
}

/// As [`try_run`], choosing the integrator.
pub fn try_run_with<A: Arith>(
    p: &Params,
    model: Model,
    integrator: Integrator,
) -> Result<Trajectory, ParamsError> {
    p.validate()?;
    Ok(Program::<A>::new(p, model, integrator).run())
}

/// As [`run`] without [`Params::validate`]: for tests that probe past the documented bounds
/// (the loop still stops after [`MAX_INTERVALS`] intervals).
#[doc(hidden)]
pub fn run_unchecked<A: Arith>(p: &Params, model: Model) -> Trajectory {
    Program::<A>::new(p, model, Integrator::Gill).run()
}

/// The constants of a run, each converted once into the arithmetic (the program's literals and
/// its data card).
struct Constants<A> {
    /// π/2 as the program holds it (1.5707963 in 8 digits).
    pi_2: A,
    /// The rest of π/2 (0 in f64; .26794897E-7 in 8 digits): GAMMA adds it after 1.5707963.
    pi_2_low: A,
    half: A,
    one: A,
    c: A,
    g_ave: A,
    g0: A,
    s_over_a: A,
    deg_per_rad: A,
    h_vertical_short: A,
    h_vertical_long: A,
    vertical_long_from: A,
    h_tilt: A,
    h_gravity: A,
    h_fine: A,
    /// The data card: n_i, Tv, Um (rad), K, the U step, Table I, the near-burnout fraction.
    n_i: A,
    tv: A,
    um: A,
    k: A,
    du: A,
    table_i: bool,
    fine_from: A,
    burnout_fraction: A,
    is: A,
    atan: AtanConstants<A>,
}

/// The constants of SUBROUTINE GAMMA: tan 15°, √3, π/6 and the series coefficients
/// 1/13, 1/11, …, 1/3.
struct AtanConstants<A> {
    tan_15: A,
    sqrt_3: A,
    pi_6: A,
    series: [A; 6],
}

impl<A: Arith> Constants<A> {
    fn new(p: &Params, model: Model) -> Self {
        let f = A::from_f64;
        let card = DataCard::new(p, model);
        let pi_2 = f(std::f64::consts::FRAC_PI_2);
        Constants {
            pi_2,
            pi_2_low: f(std::f64::consts::FRAC_PI_2 - pi_2.to_f64()),
            half: f(0.5),
            one: f(1.0),
            c: f(p.c()),
            g_ave: f(p.g_ave),
            g0: f(p.g0),
            s_over_a: f(p.s_over_a),
            deg_per_rad: f(p.deg_per_rad),
            h_vertical_short: f(p.h_vertical_short),
            h_vertical_long: f(p.h_vertical_long),
            vertical_long_from: f(p.vertical_long_from),
            h_tilt: f(p.h_tilt),
            h_gravity: f(p.h_gravity),
            h_fine: f(p.h_fine),
            n_i: f(card.n_i),
            tv: f(card.tv),
            um: f(card.um),
            k: f(card.k),
            du: f(card.tilt_step),
            table_i: card.table_i,
            fine_from: f(card.fine_from),
            burnout_fraction: f(p.burnout_fraction),
            is: f(p.is),
            atan: AtanConstants {
                tan_15: f((std::f64::consts::PI / 12.0).tan()),
                sqrt_3: f(3f64.sqrt()),
                pi_6: f(std::f64::consts::FRAC_PI_6),
                series: [13.0, 11.0, 9.0, 7.0, 5.0, 3.0].map(|n| f(1.0 / n)),
            },
        }
    }
}

/// What the start of an interval decides.
struct Interval<A> {
    g: A,
    h: A,
    dm: A,
    lm: A,
}

/// The running program: the variables of `programs/trajectory.mac`.
struct Program<'p, A> {
    p: &'p Params,
    model: Model,
    integrator: Integrator,
    c: Constants<A>,
    gill: GillCoefficients<A>,
    tu: A,
    tb: A,
    ts: A,
    hv: A,
    t: A,
    /// X, Y, VX, VY
    s: [A; 4],
    q: [A; 4],
    u: A,
    vd: A,
    vg: A,
    lx: A,
    first_tilt: bool,
    phase: Phase,
    rows: Vec<Row>,
}

impl<'p, A: Arith> Program<'p, A> {
    /// Statements 1–9: read the card, TU, TB, TS, the state and the vertical step.
    fn new(p: &'p Params, model: Model, integrator: Integrator) -> Self {
        let c = Constants::<A>::new(p, model);
        let tu = c.is / c.n_i;
        let hv = if c.tv < c.vertical_long_from {
            c.h_vertical_short
        } else {
            c.h_vertical_long
        };
        Program {
            p,
            model,
            integrator,
            tb: c.burnout_fraction * tu,
            ts: c.fine_from * tu,
            tu,
            hv,
            c,
            gill: GillCoefficients::new(),
            t: A::zero(),
            s: [A::zero(); 4],
            q: [A::zero(); 4],
            u: A::zero(),
            vd: A::zero(),
            vg: A::zero(),
            lx: A::zero(),
            first_tilt: true,
            phase: Phase::Vertical,
            rows: Vec::with_capacity(64),
        }
    }

    fn run(mut self) -> Trajectory {
        let outcome = loop {
            let iv = self.start_interval();
            self.integrate(&iv);
            self.vd = self.vd + iv.h * iv.dm;
            self.vg = self.vg + iv.h * self.c.g_ave * iv.g.sin();
            self.punch(iv.g);
            if self.s[1] < A::zero() {
                break Outcome::Ground;
            }
            if self.t >= self.tb {
                break Outcome::Burnout;
            }
            if self.rows.len() >= MAX_INTERVALS {
                break Outcome::IntervalLimit;
            }
        };
        let gamma_burnout = if outcome == Outcome::Burnout {
            if let Some(last) = self.rows.last_mut() {
                last.burnout = true;
            }
            let [_, _, vx, vy] = self.s;
            (self.gamma(vy, vx) * self.c.deg_per_rad).to_f64()
        } else {
            f64::NAN
        };
        Trajectory {
            rows: self.rows,
            outcome,
            gamma_burnout,
            n_l_max: (self.lx / self.c.g0).to_f64(),
        }
    }

    /// Statements 10–40: γ, phase, U, α and the step.
    fn start_interval(&mut self) -> Interval<A> {
        let pi_2 = self.c.pi_2;
        let [_, _, vx, vy] = self.s;
        let g = if vx.is_zero() {
            pi_2
        } else {
            self.gamma(vy, vx)
        };
        let mut al = A::zero();
        let mut h;
        if self.phase == Phase::Vertical && self.t >= self.c.tv {
            self.phase = Phase::Tilt;
        }
        if self.phase == Phase::Vertical {
            h = self.c.tv - self.t;
            if h > self.hv {
                h = self.hv;
            }
        } else {
            h = self.c.h_gravity;
            if self.phase == Phase::Tilt {
                self.u = self.u + self.c.du;
                if self.u > self.c.um {
                    self.u = self.c.um;
                }
                al = (pi_2 - g) - self.u;
                if !self.first_tilt && al >= A::zero() {
                    self.phase = Phase::GravityTurn;
                    if let Some(last) = self.rows.last_mut() {
                        last.tilt_end = true;
                    }
                } else {
                    self.first_tilt = false;
                    h = self.c.h_tilt;
                }
            }
            if self.phase == Phase::GravityTurn {
                self.u = pi_2 - g;
                al = A::zero();
                h = self.c.h_gravity;
            }
        }
        // near burnout (T >= .85 TU) every interval is 1 s
        if self.t >= self.ts && h > self.c.h_fine {
            h = self.c.h_fine;
        }
        // a step never passes burnout, T = .9 TU
        let dt = self.tb - self.t;
        if h > dt {
            h = dt;
        }
        let (dm, lm) = self.aero(al);
        if lm > self.lx {
            self.lx = lm;
        }
        Interval { g, h, dm, lm }
    }

    fn speed(&self) -> A {
        let [_, _, vx, vy] = self.s;
        (vy * vy + vx * vx).sqrt()
    }

    /// Statements 41–57: D/m and L/m at the interval start, K·V²·R(Y)·C·Tu/(Tu − T).
    fn aero(&self, al: A) -> (A, A) {
        let v = self.speed();
        if v.is_zero() {
            return (A::zero(), A::zero());
        }
        let y = self.s[1];
        let qd = self.c.k * v * v * density_ratio(y) * self.tu / (self.tu - self.t);
        let m = v / speed_of_sound(y);
        let cd0 = match (self.c.table_i, self.model) {
            (true, _) | (false, Model::AsPrinted) => cd0_table_i(m),
            (false, Model::Reconstructed) => cd0_piecewise(m, &self.p.cd0_knots),
        };
        if self.phase != Phase::Tilt {
            return (qd * cd0, A::zero());
        }
        let a = al.abs();
        let cdc = cdc_table_ii(m * a.sin());
        let (cl, cd) = lift_drag(cd0, cdc, a, self.c.s_over_a);
        (qd * cd, qd * cl)
    }

    /// Statement 60 and the INTEGRATE block.
    fn integrate(&mut self, iv: &Interval<A>) {
        let (su, cu) = (self.u.sin(), self.u.cos());
        let (sg, cg) = (iv.g.sin(), iv.g.cos());
        let (c, tu, g, dm, lm) = (self.c.c, self.tu, self.c.g_ave, iv.dm, iv.lm);
        let body = move |t: A, s: &[A; 4]| {
            let fm = c / (tu - t);
            [
                s[2],
                s[3],
                fm * su - dm * cg + lm * sg,
                fm * cu - g - dm * sg - lm * cg,
            ]
        };
        match self.integrator {
            Integrator::Gill => {
                self.t = gill_step(&self.gill, self.t, iv.h, &mut self.s, &mut self.q, body)
            }
            Integrator::ClassicalRk4 => {
                rk4_step(self.t, iv.h, &mut self.s, body);
                self.t = iv.h + self.t;
            }
        }
    }

    /// The interval card: T, V, Y, X, γ (deg, at the interval start), E, V_D, V_G.
    fn punch(&mut self, g: A) {
        let v = self.speed();
        let gd = g * self.c.deg_per_rad;
        let e = self.c.half * v * v + self.c.g0 * self.s[1];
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
            phase: self.phase,
        });
    }

    /// SUBROUTINE GAMMA: arctan(VY/|VX|) by argument reduction and the series (the program's
    /// own). |VX|: VX is negative only by roundoff in vertical flight (cos 1.5707963 ≠ 0), where
    /// γ must stay 1.5707963 (Table V prints 89.999999).
    fn gamma(&self, vy: A, vx: A) -> A {
        let k = &self.c.atan;
        let one = self.c.one;
        let mut z = (vy / vx).abs();
        let mut ga = A::zero();
        let mut sw = false;
        if z > one {
            z = one / z;
            sw = true;
        }
        if z > k.tan_15 {
            z = (k.sqrt_3 * z - one) / (k.sqrt_3 + z);
            ga = k.pi_6;
        }
        let z2 = z * z;
        let [c13, c11, c9, c7, c5, c3] = k.series;
        let mut g = c11 - z2 * c13;
        g = c9 - z2 * g;
        g = c7 - z2 * g;
        g = c5 - z2 * g;
        g = c3 - z2 * g;
        g = z - z * z2 * g + ga;
        if sw {
            // π/2 in two parts: 1.5707963 alone would cost 2.7e-8 rad
            g = self.c.pi_2 - g + self.c.pi_2_low;
        }
        if vy < A::zero() {
            g = -g;
        }
        g
    }
}
