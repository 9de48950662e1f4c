//! Inputs of a trajectory: the run parameters (n_i, Tv, Um), the constants of the thesis's
//! Table III (all overridable), the step schedule of Chapter 5, and the model variant.
//!
//! Defaults are the values printed in the thesis. The four trajectories of Table V are
//! [`Case::A`] … [`Case::D`].

use std::fmt;
use std::str::FromStr;

/// Which set of rules the model follows where the thesis text and its Table V disagree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Model {
    /// The rules measured on Table V (`../shared/spec/MODEL.md`, plus the 4-digit radian tilt
    /// angles found here): C_D0 from a fitted piecewise-linear curve (0.26 below M = 0.75), the
    /// drag constant K = 1.27e-5 (half of ρ0·g0/(W_i/A) rounded to three digits), tilt rate and
    /// Um in radians to 4 digits. Reproduces Table V to medians of 1e-7 to 3e-6.
    #[default]
    Reconstructed,
    /// The text alone: Table I's zero-lift drag curve and equation (8) as written,
    /// D/m = ½ρV²C_D·A·g0·Tu / (W_i·(Tu − T)). Misses Table V by percents.
    AsPrinted,
}

impl Model {
    /// Both models, in the order `--help` lists them.
    pub const ALL: [Model; 2] = [Model::Reconstructed, Model::AsPrinted];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Model::Reconstructed => "reconstructed",
            Model::AsPrinted => "as-printed",
        }
    }
}

impl fmt::Display for Model {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Model {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "reconstructed" => Ok(Model::Reconstructed),
            "as-printed" => Ok(Model::AsPrinted),
            _ => Err(format!(
                "unknown model {s:?} (expected \"reconstructed\" or \"as-printed\")"
            )),
        }
    }
}

/// The four representative trajectories of Table V.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Case {
    /// n_i = 3.0, Tv = 1 s, Um = 20°.
    A,
    /// n_i = 2.5, Tv = 1 s, Um = 26°.
    B,
    /// n_i = 1.5, Tv = 16 s, Um = 18°.
    C,
    /// n_i = 2.0, Tv = 1 s, Um = 12° (Um found by fitting; the OCR lost it).
    D,
}

impl Case {
    /// All four cases in table order.
    pub const ALL: [Case; 4] = [Case::A, Case::B, Case::C, Case::D];

    /// (n_i, Tv in s, Um in degrees) of the case.
    pub fn inputs(self) -> (f64, f64, f64) {
        match self {
            Case::A => (3.0, 1.0, 20.0),
            Case::B => (2.5, 1.0, 26.0),
            Case::C => (1.5, 16.0, 18.0),
            Case::D => (2.0, 1.0, 12.0),
        }
    }

    /// The parameters of the case, every other constant at its Table III default.
    pub fn params(self) -> Params {
        let (n_i, tv, um_deg) = self.inputs();
        Params::new(n_i, tv, um_deg)
    }

    /// The letter of the case.
    pub fn letter(self) -> char {
        match self {
            Case::A => 'A',
            Case::B => 'B',
            Case::C => 'C',
            Case::D => 'D',
        }
    }
}

impl fmt::Display for Case {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.letter())
    }
}

impl FromStr for Case {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "A" | "a" => Ok(Case::A),
            "B" | "b" => Ok(Case::B),
            "C" | "c" => Ok(Case::C),
            "D" | "d" => Ok(Case::D),
            _ => Err(format!("unknown case {s:?} (expected A, B, C or D)")),
        }
    }
}

/// Everything a trajectory depends on. Build with [`Params::new`] or [`Case::params`] and
/// override fields as needed.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Initial thrust-to-weight ratio n_i.
    pub n_i: f64,
    /// Vertical flight time Tv, s.
    pub tv: f64,
    /// Maximum programmed tilt angle Um, degrees.
    pub um_deg: f64,
    /// Sea-level density ρ0, slug/ft³ (Table III: .0023769).
    pub rho0: f64,
    /// Gravitational conversion factor g0, ft/s² (Table III: 32.17405).
    pub g0: f64,
    /// Gravity acting on the vehicle g_ave, ft/s² (Table III: 32.0).
    pub g_ave: f64,
    /// Planform to cross-section area ratio S/A (Table III: 11.0).
    pub s_over_a: f64,
    /// Initial weight per cross-section area W_i/A, lb/ft² (Table III: 3010).
    pub wi_over_a: f64,
    /// Tilt rate DU/DT, degrees per second (Table III: 2).
    pub tilt_rate_deg: f64,
    /// Specific impulse I_s, s (Table III: 300).
    pub is: f64,
    /// Burnout at this fraction of Tu (Chapter 3: 0.9, mass ratio 10).
    pub burnout_fraction: f64,
    /// Drag constant K of D/m = K·V²·R·C_D·Tu/(Tu − T). `None`: derived from ρ0, g0 and W_i/A
    /// according to the model (see [`Params::drag_constant`]).
    pub k: Option<f64>,
    /// Vertical-flight step when Tv ≥ `vertical_long_from`, s (Chapter 5: 4).
    pub h_vertical_long: f64,
    /// Vertical-flight step otherwise, s (Chapter 5: 1).
    pub h_vertical_short: f64,
    /// Threshold on Tv for the long vertical step, s (Chapter 5: 4).
    pub vertical_long_from: f64,
    /// Tilt-phase step, s (Chapter 5: 1).
    pub h_tilt: f64,
    /// Gravity-turn step, s (Chapter 5: 4).
    pub h_gravity: f64,
    /// The near-burnout rule: from the first interval start with T ≥ this fraction of Tu,
    /// every interval is at most [`Params::h_fine`] long. `None`: the model's default
    /// (reconstructed: 0.85, MODEL.md "Near burnout"; as-printed: the burnout fraction, i.e.
    /// no such rule, 4-s steps to the end as the text says).
    pub fine_from_fraction: Option<f64>,
    /// The step of the near-burnout rule, s (MODEL.md: 1, pinned by Table V).
    pub h_fine: f64,
    /// Degrees per radian as the program printed γ (57.29578, 180/π to 8 digits: with π/2 in 8
    /// digits this makes vertical flight print as 89.999999 on the 653; MODEL.md's 57.295779
    /// would print 89.999998).
    pub deg_per_rad: f64,
    /// Significant digits of the tilt rate and of Um as the program held them, in radians.
    /// `None`: the model's default (reconstructed: 4, i.e. DU/DT = 0.03491 rad/s and
    /// Um = 0.3491 for 20°; as-printed: exact). `Some(0)`: exact.
    pub radian_digits: Option<u32>,
    /// Knots (M, C_D0) of the reconstructed zero-lift drag curve (default
    /// [`CD0_KNOTS`](crate::aerodynamics::CD0_KNOTS); MODEL.md's are
    /// [`CD0_KNOTS_MODEL_MD`](crate::aerodynamics::CD0_KNOTS_MODEL_MD)). Unused as-printed.
    pub cd0_knots: Vec<(f64, f64)>,
}

impl Params {
    /// The given run inputs with every constant at its Table III / Chapter 5 value.
    pub fn new(n_i: f64, tv: f64, um_deg: f64) -> Params {
        Params {
            n_i,
            tv,
            um_deg,
            rho0: 0.0023769,
            g0: 32.17405,
            g_ave: 32.0,
            s_over_a: 11.0,
            wi_over_a: 3010.0,
            tilt_rate_deg: 2.0,
            is: 300.0,
            burnout_fraction: 0.9,
            k: None,
            h_vertical_long: 4.0,
            h_vertical_short: 1.0,
            vertical_long_from: 4.0,
            h_tilt: 1.0,
            h_gravity: 4.0,
            fine_from_fraction: None,
            h_fine: 1.0,
            deg_per_rad: 57.29578,
            radian_digits: None,
            cd0_knots: crate::aerodynamics::CD0_KNOTS.to_vec(),
        }
    }

    /// Fictitious burn-up time Tu = I_s / n_i, s.
    pub fn tu(&self) -> f64 {
        self.is / self.n_i
    }

    /// Burnout time Tb = 0.9·Tu, s.
    pub fn tb(&self) -> f64 {
        self.burnout_fraction * self.tu()
    }

    /// Exhaust velocity c = I_s·g0, ft/s.
    pub fn c(&self) -> f64 {
        self.is * self.g0
    }

    /// The drag constant K (1/ft): the override if set, else
    /// - reconstructed: ½ × (ρ0·g0/(W_i/A) rounded to 3 significant digits) = 1.27e-5;
    /// - as-printed: ½·ρ0·g0/(W_i/A) = 1.27034e-5 (equation (8) as written).
    pub fn drag_constant(&self, model: Model) -> f64 {
        if let Some(k) = self.k {
            return k;
        }
        let full = self.rho0 * self.g0 / self.wi_over_a;
        match model {
            Model::Reconstructed => 0.5 * round_significant(full, 3),
            Model::AsPrinted => 0.5 * full,
        }
    }

    /// Check that the parameters describe a computable trajectory of the study, before
    /// anything runs: n_i in (1, [`N_I_MAX`]] (thrust above the weight at lift-off; above the
    /// bound the 8-digit program overflows), 0 ≤ Tv < 0.9·Tu (the tilt starts before burnout),
    /// 0 ≤ Um ≤ 90° (tilt from the vertical), positive, finite constants and steps, a burnout
    /// fraction in (0, 1), at most [`MAX_INTERVALS`] intervals.
    pub fn validate(&self) -> Result<(), ParamsError> {
        let finite = [
            ("n_i", self.n_i),
            ("tv", self.tv),
            ("um_deg", self.um_deg),
            ("rho0", self.rho0),
            ("g0", self.g0),
            ("g_ave", self.g_ave),
            ("s_over_a", self.s_over_a),
            ("tilt_rate_deg", self.tilt_rate_deg),
            ("vertical_long_from", self.vertical_long_from),
            ("deg_per_rad", self.deg_per_rad),
            ("k", self.k.unwrap_or(0.0)),
            ("fine_from_fraction", self.fine_from_fraction.unwrap_or(0.0)),
        ];
        for (name, v) in finite {
            if !v.is_finite() {
                return Err(ParamsError::new(name, v, "must be a finite number"));
            }
        }
        if self.n_i <= 1.0 {
            return Err(ParamsError::new(
                "n_i",
                self.n_i,
                "must be > 1: the thrust must exceed the weight at lift-off",
            ));
        }
        if self.n_i > N_I_MAX {
            return Err(ParamsError::new("n_i", self.n_i, N_I_MAX_REASON));
        }
        let positive = [
            ("is", self.is),
            ("wi_over_a", self.wi_over_a),
            ("h_vertical_long", self.h_vertical_long),
            ("h_vertical_short", self.h_vertical_short),
            ("h_tilt", self.h_tilt),
            ("h_gravity", self.h_gravity),
            ("h_fine", self.h_fine),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(ParamsError::new(name, v, "must be finite and > 0"));
            }
        }
        let f = self.burnout_fraction;
        if !(f > 0.0 && f < 1.0) {
            return Err(ParamsError::new("burnout_fraction", f, "must be in (0, 1)"));
        }
        if self.tv < 0.0 {
            return Err(ParamsError::new("tv", self.tv, "must be >= 0 s"));
        }
        if self.tv >= self.tb() {
            return Err(ParamsError::new(
                "tv",
                self.tv,
                "must be below the burnout time 0.9*Tu = 0.9*300/n_i s: the vertical flight would last to burnout",
            ));
        }
        if !(0.0..=90.0).contains(&self.um_deg) {
            return Err(ParamsError::new(
                "um_deg",
                self.um_deg,
                "must be in [0, 90] degrees (the tilt of the axis from the vertical)",
            ));
        }
        let knots_ok = self
            .cd0_knots
            .iter()
            .all(|(m, c)| m.is_finite() && c.is_finite())
            && self.cd0_knots.windows(2).all(|w| w[0].0 < w[1].0);
        if !knots_ok || self.cd0_knots.is_empty() {
            return Err(ParamsError::new(
                "cd0_knots",
                self.cd0_knots.len() as f64,
                "must be non-empty, finite, with increasing M",
            ));
        }
        let h_min = [
            self.h_vertical_long,
            self.h_vertical_short,
            self.h_tilt,
            self.h_gravity,
            self.h_fine,
        ]
        .into_iter()
        .fold(f64::INFINITY, f64::min);
        if self.tb() / h_min > MAX_INTERVALS as f64 - 8.0 {
            return Err(ParamsError::new(
                "h_*",
                h_min,
                "gives more intervals before burnout than the bound MAX_INTERVALS",
            ));
        }
        Ok(())
    }

    /// The near-burnout fraction under `model` (see [`Params::fine_from_fraction`]).
    pub fn fine_from_fraction(&self, model: Model) -> f64 {
        self.fine_from_fraction.unwrap_or(match model {
            Model::Reconstructed => 0.85,
            Model::AsPrinted => self.burnout_fraction,
        })
    }

    /// These parameters with the rules of `../shared/spec/MODEL.md` as written: exact-degree
    /// tilt angles and MODEL.md's C_D0 knots (what this crate's first version computed).
    pub fn model_md_as_written(mut self) -> Params {
        self.radian_digits = Some(0);
        self.cd0_knots = crate::aerodynamics::CD0_KNOTS_MODEL_MD.to_vec();
        self
    }

    /// Significant digits of the radian tilt rate and Um under `model` (0: exact).
    pub fn radian_digits(&self, model: Model) -> u32 {
        self.radian_digits.unwrap_or(match model {
            Model::Reconstructed => 4,
            Model::AsPrinted => 0,
        })
    }

    /// (tilt rate DU/DT in rad/s, Um in rad) as the program held them under `model`.
    pub fn tilt_radians(&self, model: Model) -> (f64, f64) {
        let rate = self.tilt_rate_deg.to_radians();
        let um = self.um_deg.to_radians();
        match self.radian_digits(model) {
            0 => (rate, um),
            d => (
                round_significant(rate, d as i32),
                round_significant(um, d as i32),
            ),
        }
    }

    /// Step of the vertical-flight phase.
    pub fn h_vertical(&self) -> f64 {
        if self.tv >= self.vertical_long_from {
            self.h_vertical_long
        } else {
            self.h_vertical_short
        }
    }
}

/// A parameter that makes the trajectory uncomputable.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter {name} = {}: {reason}", short(*value))]
pub struct ParamsError {
    /// Field name in [`Params`].
    pub name: &'static str,
    /// The offending value.
    pub value: f64,
    /// What is required.
    pub reason: &'static str,
}

/// A value for a message: `1e308`, not its 309 digits.
fn short(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e15).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

impl ParamsError {
    /// The offending value as a message shows it (`1e308`, not its 309 digits).
    pub fn value_text(&self) -> String {
        short(self.value)
    }

    fn new(name: &'static str, value: f64, reason: &'static str) -> Self {
        ParamsError {
            name,
            value,
            reason,
        }
    }
}

/// At most this many integration intervals per trajectory, on every engine (the native model
/// stops there, and [`Params::validate`] refuses parameters that would need more). A valid
/// trajectory of the study has at most about 280 (n_i just above 1: Tb = 270 s).
pub const MAX_INTERVALS: usize = 10_000;

/// The largest n_i the study accepts. Above it the 8-digit program overflows: the sweep test
/// `n_i_bound_of_the_8_digit_program` (`crates/harness/tests/ranges.rs`: n_i from 1.01 up,
/// Um 0–90°, Tv 0 to 0.99·Tb) finds the first overflow at n_i ≈ 270 (Tv = 0, Um = 0: Vx stays
/// at roundoff level while Vy grows, and Vy/Vx in GAMMA passes 10^49); the bound keeps a
/// margin below it. (Physically such a vehicle burns out within about a second.)
pub const N_I_MAX: f64 = 250.0;

const N_I_MAX_REASON: &str =
    "must be <= 250: above that the 8-digit program overflows (docs/reproduction.md, \"The whole parameter range\")";

/// The words of one data card of `programs/trajectory.mac` (the model is data: the 1961
/// program read its parameters from cards), as the card holds them (8 digits).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DataCard {
    /// Initial thrust-to-weight ratio.
    pub n_i: f64,
    /// Vertical flight time, s.
    pub tv: f64,
    /// Maximum tilt angle in radians (reconstructed: 4 digits, e.g. 0.3491 for 20°).
    pub um: f64,
    /// Drag constant K of D/m = K·V²·R·C_D·Tu/(Tu − T) (reconstructed 1.27E-5; as printed
    /// ½ρ0·g0/(W_i/A) = 1.2703405E-5).
    pub k: f64,
    /// U increment per tilt step, radians (reconstructed .03491; as printed .034906585).
    pub tilt_step: f64,
    /// C_D0 from Table I as printed (word 6 = 1) instead of the fitted curve (0).
    pub table_i: bool,
    /// The near-burnout fraction: 1-s intervals from T >= this × Tu (reconstructed .85; as
    /// printed .9, the burnout fraction: no such rule).
    pub fine_from: f64,
}

impl DataCard {
    /// The card of `p` under `model`.
    pub fn new(p: &Params, model: Model) -> DataCard {
        let (rate, um) = p.tilt_radians(model);
        let r = |x: f64| crate::decimal::round8(x);
        DataCard {
            n_i: r(p.n_i),
            tv: r(p.tv),
            um: r(um),
            k: r(p.drag_constant(model)),
            tilt_step: r(rate * p.h_tilt),
            table_i: model == Model::AsPrinted,
            fine_from: r(p.fine_from_fraction(model)),
        }
    }

    /// The seven words in card order.
    pub fn words(&self) -> [f64; 7] {
        [
            self.n_i,
            self.tv,
            self.um,
            self.k,
            self.tilt_step,
            f64::from(u8::from(self.table_i)),
            self.fine_from,
        ]
    }
}

/// `x` rounded to `digits` significant decimal digits.
pub fn round_significant(x: f64, digits: i32) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let e = x.abs().log10().floor() as i32 + 1 - digits;
    if e < 0 {
        // divide by an exact power of ten so that e.g. 0.3491 comes out as the nearest double
        let scale = 10f64.powi(-e);
        (x * scale).round() / scale
    } else {
        let scale = 10f64.powi(e);
        (x / scale).round() * scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drag_constant_per_model() {
        let p = Case::A.params();
        assert!((p.drag_constant(Model::Reconstructed) - 1.27e-5).abs() < 1e-15);
        assert!((p.drag_constant(Model::AsPrinted) - 1.270342e-5).abs() < 1e-10);
    }

    #[test]
    fn burnout_times_of_table_iii() {
        let tb: Vec<f64> = Case::ALL.iter().map(|c| c.params().tb()).collect();
        assert_eq!(tb, vec![90.0, 108.0, 180.0, 135.0]);
        assert_eq!(Case::C.params().h_vertical(), 4.0);
        assert_eq!(Case::A.params().h_vertical(), 1.0);
    }

    #[test]
    fn tilt_angles_in_four_digit_radians() {
        let (rate, um) = Case::A.params().tilt_radians(Model::Reconstructed);
        assert_eq!((rate, um), (0.03491, 0.3491));
        let um: Vec<f64> = Case::ALL
            .iter()
            .map(|c| c.params().tilt_radians(Model::Reconstructed).1)
            .collect();
        assert_eq!(um, vec![0.3491, 0.4538, 0.3142, 0.2094]);
        let (rate, um) = Case::A.params().tilt_radians(Model::AsPrinted);
        assert_eq!((rate, um), (2f64.to_radians(), 20f64.to_radians()));
        let mut p = Case::A.params();
        p.radian_digits = Some(0);
        assert_eq!(p.tilt_radians(Model::Reconstructed).0, 2f64.to_radians());
    }

    #[test]
    fn validation() {
        for c in Case::ALL {
            assert_eq!(c.params().validate(), Ok(()));
        }
        let mut p = Case::A.params();
        p.n_i = 1.0;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "parameter n_i = 1: must be > 1: the thrust must exceed the weight at lift-off"
        );
        p.n_i = N_I_MAX + 0.001;
        assert!(p.validate().unwrap_err().to_string().contains("overflows"));
        p.n_i = 3.0;
        p.tv = -1.0;
        assert_eq!(p.validate().unwrap_err().name, "tv");
        p.tv = 90.0; // 0.9*Tu
        assert!(p.validate().unwrap_err().to_string().contains("burnout"));
        p.tv = 89.9;
        assert_eq!(p.validate(), Ok(()));
        let mut p = Case::A.params();
        p.burnout_fraction = 1.0;
        assert!(p.validate().is_err());
        let mut p = Case::A.params();
        p.h_gravity = 1e-9;
        assert!(p.validate().is_err());
        let mut p = Case::A.params();
        p.tv = f64::NAN;
        assert!(p.validate().is_err());
        let mut p = Case::A.params();
        p.cd0_knots = vec![(1.0, 0.3), (0.9, 0.4)];
        assert!(p.validate().is_err());
        let mut p = Case::A.params();
        p.um_deg = 90.0;
        assert_eq!(p.validate(), Ok(()));
        for um in [-0.001, 90.001] {
            p.um_deg = um;
            assert_eq!(
                p.validate().unwrap_err().to_string(),
                format!("parameter um_deg = {um}: must be in [0, 90] degrees (the tilt of the axis from the vertical)")
            );
        }
        assert_eq!(Case::A.params().model_md_as_written().validate(), Ok(()));
    }

    #[test]
    fn names_round_trip() {
        for m in [Model::Reconstructed, Model::AsPrinted] {
            assert_eq!(m.name().parse::<Model>().unwrap(), m);
        }
        for c in Case::ALL {
            assert_eq!(c.to_string().parse::<Case>().unwrap(), c);
        }
        assert!("E".parse::<Case>().is_err());
    }
}
