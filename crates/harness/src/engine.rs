//! The three engines: the native reference (f64 and 8-digit decimal) and the emulated 650
//! running `programs/trajectory.mac`.

use std::time::Duration;

use reference::decimal::overflow_count;
use reference::{Case, Decimal653, Model, Params, Phase, Row, Trajectory, F64};
use serde::Serialize;

use crate::decimal::round8;
use crate::deck::{self, PunchedTrajectory};
use crate::{Engine, Error};

/// The trajectory program's source, as committed.
pub const TRAJECTORY_MAC: &str = include_str!("../../../programs/trajectory.mac");
/// Its file name in messages.
pub const TRAJECTORY_MAC_NAME: &str = "programs/trajectory.mac";
/// The committed Table V data deck.
pub const TABLE_V_DCK: &str = include_str!("../../../programs/table_v.dck");

/// One trajectory to compute: a Table V case or custom inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Inputs {
    /// The Table V case, if it is one.
    #[serde(serialize_with = "ser_case")]
    pub case: Option<Case>,
    /// Initial thrust-to-weight ratio.
    pub n_i: f64,
    /// Vertical flight time, s.
    pub tv: f64,
    /// Maximum tilt angle, degrees.
    pub um_deg: f64,
}

fn ser_case<S: serde::Serializer>(c: &Option<Case>, s: S) -> Result<S::Ok, S::Error> {
    match c {
        Some(c) => s.serialize_str(&c.to_string()),
        None => s.serialize_none(),
    }
}

impl Inputs {
    /// The inputs of a Table V case.
    pub fn of_case(case: Case) -> Inputs {
        let (n_i, tv, um_deg) = case.inputs();
        Inputs {
            case: Some(case),
            n_i,
            tv,
            um_deg,
        }
    }

    /// The reference parameters.
    pub fn params(&self) -> Params {
        Params::new(self.n_i, self.tv, self.um_deg)
    }

    /// The data card of this trajectory under `model`.
    pub fn card(&self, model: Model) -> DataCard {
        let p = self.params();
        let (rate, um) = p.tilt_radians(model);
        DataCard {
            n_i: self.n_i,
            tv: self.tv,
            um: round8(um),
            k: round8(p.drag_constant(model)),
            tilt_step: round8(rate * p.h_tilt),
            table_i: model == Model::AsPrinted,
        }
    }
}

/// The words of one data card of `programs/trajectory.mac` (the model is data: the 1961 program
/// read its parameters from cards).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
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
    /// U increment per 1-s tilt step, radians (reconstructed .03491; as printed .034906585).
    pub tilt_step: f64,
    /// C_D0 from Table I as printed (word 6 = 1) instead of the fitted curve (0).
    pub table_i: bool,
}

impl DataCard {
    /// The six words in card order.
    pub fn words(&self) -> [f64; 6] {
        [
            self.n_i,
            self.tv,
            self.um,
            self.k,
            self.tilt_step,
            f64::from(u8::from(self.table_i)),
        ]
    }
}

/// What the emulated 650 spent on one trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SimTime {
    /// Instructions executed.
    pub instructions: u64,
    /// Word times (96 µs each).
    pub word_times: u64,
}

impl SimTime {
    /// Simulated 650 time.
    pub fn duration(&self) -> Duration {
        Duration::from_micros(self.word_times * 96)
    }
}

/// A computed trajectory with what the engine reports beside the rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Computed {
    /// One row per interval.
    pub trajectory: Trajectory,
    /// γ at burnout itself (the burnout card), degrees, if the engine punches it.
    pub gamma_burnout: Option<f64>,
    /// Simulated 650 time (emulator only).
    pub sim: Option<SimTime>,
}

/// Compute `inputs` natively: in f64 with the reference model (`reference::run`), or in the
/// 653's decimal floating point with the program's own order of operations ([`crate::mirror`]).
pub fn native(inputs: &Inputs, model: Model, decimal: bool) -> Result<Computed, Error> {
    let p = inputs.params();
    p.validate()?;
    if !decimal {
        return Ok(Computed {
            trajectory: reference::try_run::<F64>(&p, model)?,
            gamma_burnout: None,
            sim: None,
        });
    }
    let faults = overflow_count();
    let c = {
        let m = crate::mirror::run::<Decimal653>(&inputs.card(model));
        Computed {
            trajectory: m.trajectory,
            gamma_burnout: Some(m.gamma_burnout),
            sim: None,
        }
    };
    if overflow_count() != faults {
        return Err(Error::Unsupported(format!(
            "the trajectory leaves the 653's floating-point range ({} operations overflowed, \
             underflowed or divided by zero)",
            overflow_count() - faults
        )));
    }
    Ok(c)
}

/// Compute `inputs` with `engine`.
pub fn compute(engine: Engine, inputs: &[Inputs], model: Model) -> Result<Vec<Computed>, Error> {
    match engine {
        Engine::Native => inputs.iter().map(|i| native(i, model, true)).collect(),
        Engine::NativeF64 => inputs.iter().map(|i| native(i, model, false)).collect(),
        Engine::Emulator => crate::emulator::run(inputs, model).map(|(c, _)| c),
    }
}

/// The rows of a punched trajectory, as reference rows (phase inferred from Tv and the star).
pub fn rows_of(p: &PunchedTrajectory, tv: f64) -> Trajectory {
    let n = p.intervals.len();
    let mut after_star = false;
    let rows = p
        .intervals
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let [t, v, y, x, gamma_deg, e, v_d, v_g] = c.values;
            let phase = if after_star {
                Phase::GravityTurn
            } else if t <= tv + 1e-9 {
                Phase::Vertical
            } else {
                Phase::Tilt
            };
            after_star |= c.tilt_end;
            Row {
                t,
                v,
                y,
                x,
                gamma_deg,
                e,
                v_d,
                v_g,
                tilt_end: c.tilt_end,
                burnout: k + 1 == n,
                phase,
            }
        })
        .collect();
    Trajectory { rows }
}

/// The cards a trajectory punches (interval cards, tilt-end card, burnout card), for `--punch`
/// with a native engine: what the 650 program punches, from the native values.
pub fn cards_of(c: &Computed) -> Result<Vec<cards::Card>, Error> {
    let mut out = Vec::new();
    let rows = &c.trajectory.rows;
    for r in rows {
        out.push(deck::card_of(&[
            r.t,
            r.v,
            r.y,
            r.x,
            r.gamma_deg,
            r.e,
            r.v_d,
            r.v_g,
        ])?);
        if r.tilt_end {
            out.push(deck::card_of(&[-1.0, r.t])?);
        }
    }
    if let Some(b) = rows.last() {
        let g = c.gamma_burnout.unwrap_or(b.gamma_deg);
        out.push(deck::card_of(&[
            -2.0,
            b.t,
            b.v,
            b.y,
            b.x,
            g,
            b.e,
            rows.len() as f64,
        ])?);
    }
    Ok(out)
}
