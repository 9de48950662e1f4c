//! The three engines: the native reference (f64 and 8-digit decimal) and the emulated 650
//! running `programs/trajectory.mac`.

use std::time::Duration;

use reference::decimal::overflow_count;
use reference::{Case, DataCard, Decimal653, Model, Outcome, Params, Phase, Row, Trajectory, F64};
use serde::Serialize;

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
        DataCard::new(&self.params(), model)
    }
}

/// What the emulated 650 spent on one trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SimTime {
    /// Instructions executed.
    pub instructions: u64,
    /// Word times (`machine::timing::WORD_TIME_US` each).
    pub word_times: u64,
}

impl SimTime {
    /// Simulated 650 time.
    pub fn duration(&self) -> Duration {
        Duration::from_micros(self.word_times * machine::timing::WORD_TIME_US)
    }
}

/// A computed trajectory with what the engine reports beside the rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Computed {
    /// One row per interval, γ at burnout, the largest lift load factor, how it ended.
    pub trajectory: Trajectory,
    /// Simulated 650 time (emulator only).
    pub sim: Option<SimTime>,
}

/// Compute `inputs` natively with the model (`reference::run`, the program written once): in
/// the 653's decimal floating point (`decimal`, the `native` engine) or in f64 (`native-f64`).
pub fn native(inputs: &Inputs, model: Model, decimal: bool) -> Result<Computed, Error> {
    let p = inputs.params();
    p.validate()?;
    if !decimal {
        return Ok(Computed {
            trajectory: reference::try_run::<F64>(&p, model)?,
            sim: None,
        });
    }
    let faults = overflow_count();
    let trajectory = reference::try_run::<Decimal653>(&p, model)?;
    if overflow_count() != faults {
        return Err(Error::OutOfRange(overflow_count() - faults));
    }
    Ok(Computed {
        trajectory,
        sim: None,
    })
}

/// Compute `inputs` with `engine`.
pub fn compute(engine: Engine, inputs: &[Inputs], model: Model) -> Result<Vec<Computed>, Error> {
    match engine {
        Engine::Native => inputs.iter().map(|i| native(i, model, true)).collect(),
        Engine::NativeF64 => inputs.iter().map(|i| native(i, model, false)).collect(),
        Engine::Emulator => crate::emulator::run(inputs, model).map(|(c, _)| c),
    }
}

/// The trajectory of a punched deck part, as the model's type (phase inferred from Tv and the
/// star).
pub fn rows_of(p: &PunchedTrajectory, tv: f64) -> Trajectory {
    let n = p.intervals.len();
    let mut after_star = false;
    let burnout = p.outcome == Outcome::Burnout;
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
                burnout: burnout && k + 1 == n,
                phase,
            }
        })
        .collect();
    Trajectory {
        rows,
        outcome: p.outcome,
        gamma_burnout: if burnout { p.burnout[4] } else { f64::NAN },
        n_l_max: p.n_l_max,
    }
}

/// The cards a trajectory punches (interval cards, tilt-end card, lift card, burnout or ground
/// card), for `--punch` with a native engine: what the 650 program punches, from the native
/// values.
pub fn cards_of(c: &Computed) -> Result<Vec<cards::Card>, Error> {
    let mut out = Vec::new();
    let t = &c.trajectory;
    for r in &t.rows {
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
    out.push(deck::card_of(&[-3.0, t.n_l_max])?);
    let n = t.rows.len() as f64;
    if let Some(b) = t.rows.last() {
        out.push(match t.outcome {
            Outcome::Burnout => {
                deck::card_of(&[-2.0, b.t, b.v, b.y, b.x, t.gamma_burnout, b.e, n])?
            }
            _ => deck::card_of(&[-4.0, b.t, n])?,
        });
    }
    Ok(out)
}
