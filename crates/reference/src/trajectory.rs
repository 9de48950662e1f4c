//! The trajectory program: vertical flight, the programmed tilt at 2°/s up to Um, and the
//! gravity turn, integrated with Gill's method, one row per integration interval.
//!
//! The rules (measured on Table V, see `../shared/spec/MODEL.md` and `docs/reproduction.md`):
//! - state (X, Y, Vx, Vy) on an inertial flat earth; F/m = c/(Tu − τ) at every stage time τ;
//! - U, D/m and L/m are computed at the start of each interval and held through it;
//! - steps: vertical 4 s if Tv ≥ 4 else 1 s (ending exactly at Tv), tilt 1 s, gravity turn 4 s,
//!   the last step shortened to end at 0.9·Tu;
//! - the tilt rate and Um are held in radians to 4 digits (0.03491 rad/s; Um = 0.3491 for 20°);
//! - at the start of every interval with T ≥ Tv: U ← min(U + 2°, Um), α = (90° − γ) − U; the
//!   tilt ends at the first such start after the first tilt interval where α ≥ 0: U = 90° − γ,
//!   lift 0, and the row printed at that T carries the star of Table V;
//! - a row holds V, Y, X, E, V_D, V_G at its T but γ from the start of its interval.

use crate::aerodynamics::{cd0_piecewise, cd0_table_i, cdc_table_ii, lift_drag};
use crate::arith::Arith;
use crate::atmosphere::{density_ratio, speed_of_sound};
use crate::gill::{gill_step, rk4_step, GillCoefficients};
use crate::params::{Model, Params, ParamsError};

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

/// A computed trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// One row per integration interval, in time order.
    pub rows: Vec<Row>,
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
    /// Gill's method with its roundoff accumulators (the 1961 program's MAC solver).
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

/// Constants of a run, converted once into the arithmetic.
struct Constants<A> {
    half: A,
    pi_2: A,
    c: A,
    tu: A,
    g_ave: A,
    g0: A,
    k: A,
    s_over_a: A,
    tilt_step: A,
    um: A,
    deg_per_rad: A,
}

impl<A: Arith> Constants<A> {
    fn new(p: &Params, model: Model) -> Self {
        let f = A::from_f64;
        let (rate, um) = p.tilt_radians(model);
        Constants {
            half: f(0.5),
            pi_2: f(std::f64::consts::FRAC_PI_2),
            c: f(p.c()),
            tu: f(p.tu()),
            g_ave: f(p.g_ave),
            g0: f(p.g0),
            k: f(p.drag_constant(model)),
            s_over_a: f(p.s_over_a),
            tilt_step: f(rate * p.h_tilt),
            um: f(um),
            deg_per_rad: f(p.deg_per_rad),
        }
    }
}

/// Quantities held constant through one interval.
struct Interval<A> {
    h: A,
    gamma: A,
    u: A,
    dm: A,
    lm: A,
}

/// The running program: state, accumulators, phase and output.
struct Program<'p, A> {
    p: &'p Params,
    model: Model,
    integrator: Integrator,
    k: Constants<A>,
    gill: GillCoefficients<A>,
    t: A,
    /// (X, Y, Vx, Vy)
    s: [A; 4],
    q: [A; 4],
    u: A,
    phase: Phase,
    first_tilt: bool,
    v_d: A,
    v_g: A,
    rows: Vec<Row>,
}

impl<'p, A: Arith> Program<'p, A> {
    fn new(p: &'p Params, model: Model, integrator: Integrator) -> Self {
        Program {
            p,
            model,
            integrator,
            k: Constants::new(p, model),
            gill: GillCoefficients::new(),
            t: A::zero(),
            s: [A::zero(); 4],
            q: [A::zero(); 4],
            u: A::zero(),
            phase: Phase::Vertical,
            first_tilt: true,
            v_d: A::zero(),
            v_g: A::zero(),
            rows: Vec::with_capacity(64),
        }
    }

    fn eps(&self) -> f64 {
        1e-9 * self.p.tb().abs().max(1.0)
    }

    fn run(mut self) -> Trajectory {
        let tb = self.p.tb();
        while tb - self.t.to_f64() > self.eps() {
            let iv = self.start_interval();
            self.integrate(&iv);
            self.v_d = self.v_d + iv.h * iv.dm;
            self.v_g = self.v_g + iv.h * self.k.g_ave * iv.gamma.sin();
            self.t = self.t + iv.h;
            self.punch(iv.gamma);
        }
        Trajectory { rows: self.rows }
    }

    fn speed(&self) -> A {
        (self.s[2] * self.s[2] + self.s[3] * self.s[3]).sqrt()
    }

    /// Flight-path angle from the horizontal; vertical (π/2) while Vx = 0.
    fn gamma(&self) -> A {
        if self.s[2].is_zero() {
            self.k.pi_2
        } else {
            self.s[3].atan2(self.s[2])
        }
    }

    /// Phase logic, step size and the aerodynamic forces held through the interval.
    fn start_interval(&mut self) -> Interval<A> {
        let t = self.t.to_f64();
        let gamma = self.gamma();
        if self.phase == Phase::Vertical && t >= self.p.tv - self.eps() {
            self.phase = Phase::Tilt;
        }
        let mut alpha = A::zero();
        let mut h = match self.phase {
            Phase::Vertical => self.p.h_vertical().min(self.p.tv - t),
            Phase::Tilt => {
                self.u = (self.u + self.k.tilt_step).min(self.k.um);
                alpha = (self.k.pi_2 - gamma) - self.u;
                if !self.first_tilt && alpha >= A::zero() {
                    self.end_tilt();
                }
                self.first_tilt = false;
                self.p.h_tilt
            }
            Phase::GravityTurn => 0.0,
        };
        if self.phase == Phase::GravityTurn {
            self.u = self.k.pi_2 - gamma;
            alpha = A::zero();
            h = self.p.h_gravity;
        }
        let h = A::from_f64(h.min(self.p.tb() - t));
        let (dm, lm) = self.aero(gamma, alpha);
        Interval {
            h,
            gamma,
            u: self.u,
            dm,
            lm,
        }
    }

    fn end_tilt(&mut self) {
        self.phase = Phase::GravityTurn;
        if let Some(last) = self.rows.last_mut() {
            last.tilt_end = true;
        }
    }

    /// (D/m, L/m) at the interval start: K·V²·R(Y)·C·Tu/(Tu − T).
    fn aero(&self, _gamma: A, alpha: A) -> (A, A) {
        let v = self.speed();
        if v.is_zero() {
            return (A::zero(), A::zero());
        }
        let y = self.s[1];
        let k = &self.k;
        let qd = k.k * v * v * density_ratio(y) * k.tu / (k.tu - self.t);
        let mach = v / speed_of_sound(y);
        let cd0 = match self.model {
            Model::Reconstructed => cd0_piecewise(mach, &self.p.cd0_knots),
            Model::AsPrinted => cd0_table_i(mach),
        };
        if self.phase != Phase::Tilt {
            return (qd * cd0, A::zero());
        }
        let a = alpha.abs();
        let cdc = cdc_table_ii(mach * a.sin());
        let (cl, cd) = lift_drag(cd0, cdc, a, k.s_over_a);
        (qd * cd, qd * cl)
    }

    /// Advance the state over one interval.
    fn integrate(&mut self, iv: &Interval<A>) {
        let k = &self.k;
        let (su, cu) = (iv.u.sin(), iv.u.cos());
        let (sg, cg) = (iv.gamma.sin(), iv.gamma.cos());
        let (c, tu, g, dm, lm) = (k.c, k.tu, k.g_ave, iv.dm, iv.lm);
        let f = move |tau: A, s: &[A; 4]| {
            let fm = c / (tu - tau);
            let ay = fm * cu - g - dm * sg - lm * cg;
            let ax = fm * su - dm * cg + lm * sg;
            [s[2], s[3], ax, ay]
        };
        match self.integrator {
            Integrator::Gill => gill_step(&self.gill, self.t, iv.h, &mut self.s, &mut self.q, f),
            Integrator::ClassicalRk4 => rk4_step(self.t, iv.h, &mut self.s, f),
        }
    }

    /// Append the row for the state at the (new) current time.
    fn punch(&mut self, gamma_start: A) {
        let v = self.speed();
        let e = self.k.half * v * v + self.k.g0 * self.s[1];
        let t = self.t.to_f64();
        self.rows.push(Row {
            t,
            v: v.to_f64(),
            y: self.s[1].to_f64(),
            x: self.s[0].to_f64(),
            gamma_deg: (gamma_start * self.k.deg_per_rad).to_f64(),
            e: e.to_f64(),
            v_d: self.v_d.to_f64(),
            v_g: self.v_g.to_f64(),
            tilt_end: false,
            burnout: self.p.tb() - t <= self.eps(),
            phase: self.phase,
        });
    }
}
