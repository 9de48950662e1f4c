//! `ibm650 study`: the thesis's parametric study recomputed — a grid of (n_i, Tv, Um) points,
//! each one trajectory run exactly as `ibm650 trajectory` runs it, in parallel (rayon; every
//! emulator run on its own clone of the loaded machine), reduced to one burnout row per
//! trajectory ([`BurnoutRow`], written as `burnout.csv` and `burnout.json`) and to the thesis's
//! figures ([`figures`], Figs. 5–31 as SVG, with `index.html`).
//!
//! ```
//! use harness::study::{self, Grid};
//! let grid = Grid { n_i: vec![2.0], tv: vec![8.0], um_deg: vec![10.0, 30.0] };
//! let s = study::run(&grid, harness::Engine::NativeF64, reference::Model::Reconstructed, 1, &|| {})
//!     .unwrap();
//! assert_eq!(s.rows.len(), 2);
//! assert!(s.rows[0].gamma_b.unwrap() > s.rows[1].gamma_b.unwrap());
//! ```

pub mod figures;
pub mod html;

use std::path::{Path, PathBuf};
use std::time::Duration;

use rayon::prelude::*;
use reference::{Model, Outcome};
use serde::{Deserialize, Serialize};

use crate::agree::agreement;
use crate::engine::{self, Computed, Inputs};
use crate::{Engine, Error};

/// The points of a study: every combination of the three lists.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    /// Initial thrust-to-weight ratios.
    pub n_i: Vec<f64>,
    /// Vertical flight times, s.
    pub tv: Vec<f64>,
    /// Maximum tilt angles, degrees (the grid file's key is `um`).
    #[serde(rename = "um")]
    pub um_deg: Vec<f64>,
}

impl Grid {
    /// The thesis's grid (Chapter 6, "Results"): n_i ∈ {1.5, 2.0, 2.5, 3.0}, Tv ∈ {1, 4, 8, 12,
    /// 16, 20, 24} s, Um ∈ {2, 4, …, 30} ∪ {35, 40, …, 90}°: 4 × 7 × 27 = 756 trajectories.
    pub fn thesis() -> Grid {
        Grid {
            n_i: vec![1.5, 2.0, 2.5, 3.0],
            tv: vec![1.0, 4.0, 8.0, 12.0, 16.0, 20.0, 24.0],
            um_deg: (1..=15)
                .map(|k| 2.0 * k as f64)
                .chain((7..=18).map(|k| 5.0 * k as f64))
                .collect(),
        }
    }

    /// A grid file: TOML with the three lists `n_i`, `tv`, `um`, e.g.
    /// `n_i = [2.0, 3.0]`, `tv = [8]`, `um = [10, 20, 30]`. `name` is the file in messages.
    pub fn from_toml(text: &str, name: &str) -> Result<Grid, Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            n_i: Vec<f64>,
            tv: Vec<f64>,
            um: Vec<f64>,
        }
        let f: File = toml::from_str(text).map_err(|source| GridError::Syntax {
            file: name.to_string(),
            source,
        })?;
        let g = Grid {
            n_i: f.n_i,
            tv: f.tv,
            um_deg: f.um,
        };
        for (key, v) in [("n_i", &g.n_i), ("tv", &g.tv), ("um", &g.um_deg)] {
            if v.is_empty() {
                return Err(GridError::Empty {
                    file: name.to_string(),
                    key,
                }
                .into());
            }
        }
        Ok(g)
    }

    /// Read a grid file.
    pub fn load(path: &Path) -> Result<Grid, Error> {
        let text = std::fs::read_to_string(path).map_err(|source| GridError::Read {
            file: path.to_path_buf(),
            source,
        })?;
        Grid::from_toml(&text, &path.display().to_string())
    }

    /// The points, n_i slowest, Um fastest (the table's order).
    pub fn points(&self) -> Vec<Inputs> {
        let mut out = Vec::with_capacity(self.n_i.len() * self.tv.len() * self.um_deg.len());
        for &n_i in &self.n_i {
            for &tv in &self.tv {
                for &um_deg in &self.um_deg {
                    out.push(Inputs {
                        case: None,
                        n_i,
                        tv,
                        um_deg,
                    });
                }
            }
        }
        out
    }

    /// Every point checked before anything runs: the first one without meaning is an error
    /// that names it and says why.
    pub fn validate(&self) -> Result<(), Error> {
        for i in self.points() {
            i.params().validate().map_err(|source| GridError::Point {
                n_i: i.n_i,
                tv: i.tv,
                um_deg: i.um_deg,
                source,
            })?;
        }
        Ok(())
    }
}

/// Why a grid cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum GridError {
    /// The grid file cannot be read.
    #[error("{}: {source}", file.display())]
    Read {
        /// The file.
        file: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The file is not TOML with the three lists.
    #[error("{file}: {}", source.to_string().trim_end())]
    Syntax {
        /// The file, as named in messages.
        file: String,
        /// The TOML reader's error (line and column included).
        source: toml::de::Error,
    },
    /// A list is empty.
    #[error("{file}: `{key}` lists no value")]
    Empty {
        /// The file, as named in messages.
        file: String,
        /// The list.
        key: &'static str,
    },
    /// A point without meaning.
    #[error("the point n_i = {n_i}, Tv = {tv} s, Um = {um_deg} deg: {source}")]
    Point {
        /// Initial thrust-to-weight ratio.
        n_i: f64,
        /// Vertical flight time, s.
        tv: f64,
        /// Maximum tilt angle, degrees.
        um_deg: f64,
        /// Why.
        source: reference::ParamsError,
    },
}

/// How one study trajectory ended, as the table writes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum End {
    /// Burnout reached at T = 0.9·Tu.
    Burnout,
    /// Back below Y = 0 before burnout (the thesis's n_i = 1.5, Tv = 1 s vehicle "heads back
    /// towards the earth before reaching burnout").
    Ground,
    /// The interval bound ([`reference::MAX_INTERVALS`]).
    IntervalLimit,
    /// The engine failed (the message is in [`BurnoutRow::error`]).
    Error,
}

/// One trajectory of the study: its inputs and its burnout values (the thesis's Table IV
/// columns and what its figures plot). Values are `None` where the trajectory has none (no
/// burnout, or the engine does not measure it).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BurnoutRow {
    /// Initial thrust-to-weight ratio.
    pub n_i: f64,
    /// Vertical flight time, s.
    pub tv: f64,
    /// Maximum tilt angle, degrees.
    pub um_deg: f64,
    /// How it ended.
    pub end: End,
    /// T of the tilt-end row (the star of Table V), s.
    pub tilt_end_t: Option<f64>,
    /// Tilt duration: tilt-end T − Tv, s.
    pub tilt_s: Option<f64>,
    /// Burnout velocity V_b, ft/s.
    pub v_b: Option<f64>,
    /// Burnout altitude Y_b, ft.
    pub y_b: Option<f64>,
    /// Burnout range X_b, ft.
    pub x_b: Option<f64>,
    /// Burnout flight-path angle γ_b, degrees, as the thesis's tables print it: the burnout
    /// row's γ, computed at the start of the last (1-s) interval.
    pub gamma_b: Option<f64>,
    /// γ at T = 0.9·Tu itself (the program's burnout card), degrees.
    pub gamma_at_tb: Option<f64>,
    /// Burnout specific energy E_b = V²/2 + g·Y (ft²/s², as Table V).
    pub e_b: Option<f64>,
    /// Drag velocity loss V_D at burnout, ft/s.
    pub v_d: Option<f64>,
    /// Gravity velocity loss V_G at burnout, ft/s.
    pub v_g: Option<f64>,
    /// V_D divided by the ballistic coefficient W_i/(C_D0·A), C_D0 at Mach 2.0 (Table I), in
    /// (ft/s)/(lb/ft²), as Figs. 19–22 plot it.
    pub v_d_over_bc: Option<f64>,
    /// The largest lift load factor n_L = L/(m·g0) (lift over the current weight) of the tilt
    /// phase (docs/study.md).
    pub n_l_max: Option<f64>,
    /// Simulated 650 time, minutes (emulator).
    pub sim_minutes: Option<f64>,
    /// Instructions the 650 executed (emulator).
    pub instructions: Option<u64>,
    /// Decimal digits shared with the native 8-digit model: the worst punched value of the
    /// trajectory (emulator).
    pub digits_native: Option<f64>,
    /// What failed, for [`End::Error`].
    pub error: Option<String>,
}

/// The ballistic coefficient W_i/(C_D0·A) of Figs. 19–22, lb/ft², with C_D0 at Mach 2.0 from
/// Table I (the thesis's own curve, Fig. 2), whatever model the trajectories use.
pub fn ballistic_coefficient() -> f64 {
    let p = reference::Params::new(2.0, 0.0, 0.0);
    p.wi_over_a / reference::aerodynamics::cd0_table_i(reference::F64(2.0)).0
}

/// A whole study: the rows in grid order and how long it took.
#[derive(Clone, Debug)]
pub struct Study {
    /// The grid.
    pub grid: Grid,
    /// The engine.
    pub engine: Engine,
    /// The model.
    pub model: Model,
    /// One row per grid point, in [`Grid::points`] order.
    pub rows: Vec<BurnoutRow>,
    /// Host wall time of the runs.
    pub wall: Duration,
}

impl BurnoutRow {
    fn of(i: &Inputs, c: Result<Computed, Error>, native: Option<&Computed>) -> BurnoutRow {
        let mut row = BurnoutRow {
            n_i: i.n_i,
            tv: i.tv,
            um_deg: i.um_deg,
            end: End::Error,
            tilt_end_t: None,
            tilt_s: None,
            v_b: None,
            y_b: None,
            x_b: None,
            gamma_b: None,
            gamma_at_tb: None,
            e_b: None,
            v_d: None,
            v_g: None,
            v_d_over_bc: None,
            n_l_max: None,
            sim_minutes: None,
            instructions: None,
            digits_native: None,
            error: None,
        };
        let c = match c {
            Ok(c) => c,
            Err(e) => {
                row.error = Some(e.to_string());
                return row;
            }
        };
        let t = &c.trajectory;
        row.end = match t.outcome {
            Outcome::Burnout => End::Burnout,
            Outcome::Ground => End::Ground,
            Outcome::IntervalLimit => End::IntervalLimit,
        };
        row.tilt_end_t = t.tilt_end_t();
        row.tilt_s = row.tilt_end_t.map(|s| s - i.tv);
        row.n_l_max = Some(t.n_l_max);
        if let Some(s) = c.sim {
            row.sim_minutes = Some(s.duration().as_secs_f64() / 60.0);
            row.instructions = Some(s.instructions);
        }
        if let Some(n) = native {
            row.digits_native = Some(agreement(t, &n.trajectory, "native").min_digits().min(8.0));
        }
        if let Some(b) = t.burnout() {
            row.v_b = Some(b.v);
            row.y_b = Some(b.y);
            row.x_b = Some(b.x);
            row.gamma_b = Some(b.gamma_deg);
            row.gamma_at_tb = Some(t.gamma_burnout);
            row.e_b = Some(b.e);
            row.v_d = Some(b.v_d);
            row.v_g = Some(b.v_g);
            row.v_d_over_bc = Some(b.v_d / ballistic_coefficient());
        }
        row
    }
}

/// Run the study: every point of `grid` with `engine` under `model`, on `jobs` threads (0: all
/// cores); `tick` is called once per finished trajectory (a progress bar). Points without
/// meaning are refused before anything runs; a trajectory that fails is a row with
/// [`End::Error`], not the end of the study.
pub fn run(
    grid: &Grid,
    engine: Engine,
    model: Model,
    jobs: usize,
    tick: &(dyn Fn() + Sync),
) -> Result<Study, Error> {
    grid.validate()?;
    if engine == Engine::Emulator {
        // build once, before the threads start, so that a build error is the study's error
        crate::emulator::cached_build()?;
    }
    let points = grid.points();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|source| Error::Threads { jobs, source })?;
    let started = std::time::Instant::now();
    let rows = pool.install(|| {
        points
            .par_iter()
            .map(|i| {
                let row = run_point(i, engine, model);
                tick();
                row
            })
            .collect::<Vec<_>>()
    });
    Ok(Study {
        grid: grid.clone(),
        engine,
        model,
        rows,
        wall: started.elapsed(),
    })
}

/// One point, exactly as `ibm650 trajectory --ni --tv --um --engine` computes it.
pub fn run_point(i: &Inputs, engine: Engine, model: Model) -> BurnoutRow {
    let c = engine::compute(engine, std::slice::from_ref(i), model).map(|mut v| v.remove(0));
    let native = match engine {
        Engine::Emulator => engine::native(i, model, true).ok(),
        _ => None,
    };
    BurnoutRow::of(i, c, native.as_ref())
}

/// The CSV columns, in order.
pub const CSV_COLUMNS: [&str; 20] = [
    "n_i",
    "tv_s",
    "um_deg",
    "end",
    "tilt_end_t_s",
    "tilt_s",
    "v_b_ft_s",
    "y_b_ft",
    "x_b_ft",
    "gamma_b_deg",
    "gamma_at_tb_deg",
    "e_b_ft2_s2",
    "v_d_ft_s",
    "v_g_ft_s",
    "v_d_over_bc",
    "n_l_max",
    "sim_650_min",
    "instructions",
    "digits_native",
    "error",
];

impl Study {
    /// `burnout.csv`: a header ([`CSV_COLUMNS`]) and one row per trajectory; empty fields where
    /// a trajectory has no value.
    pub fn csv(&self) -> Result<String, Error> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(CSV_COLUMNS)?;
        let f = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_default();
        for r in &self.rows {
            let end = serde_json::to_value(r.end)
                .ok()
                .and_then(|v| v.as_str().map(String::from))
                .unwrap_or_default();
            w.write_record([
                r.n_i.to_string(),
                r.tv.to_string(),
                r.um_deg.to_string(),
                end,
                f(r.tilt_end_t),
                f(r.tilt_s),
                f(r.v_b),
                f(r.y_b),
                f(r.x_b),
                f(r.gamma_b),
                f(r.gamma_at_tb),
                f(r.e_b),
                f(r.v_d),
                f(r.v_g),
                f(r.v_d_over_bc),
                f(r.n_l_max),
                f(r.sim_minutes),
                r.instructions.map(|v| v.to_string()).unwrap_or_default(),
                f(r.digits_native),
                r.error.clone().unwrap_or_default(),
            ])?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| csv::Error::from(e.into_error()))?;
        // every field is UTF-8 text
        Ok(String::from_utf8_lossy(&bytes).into_owned())
    }

    /// `burnout.json`: the grid, the engine and model, and the rows.
    pub fn json(&self) -> String {
        let v = serde_json::json!({
            "engine": self.engine.name(),
            "model": self.model.name(),
            "grid": self.grid,
            "ballistic_coefficient_lb_ft2": ballistic_coefficient(),
            "wall_s": self.wall.as_secs_f64(),
            "rows": self.rows,
        });
        serde_json::to_string_pretty(&v).unwrap_or_default() + "\n"
    }

    /// Counts of each ending, e.g. "752 burnout, 4 ground".
    pub fn summary(&self) -> String {
        let mut parts = Vec::new();
        for (end, name) in [
            (End::Burnout, "burnout"),
            (End::Ground, "back below Y = 0"),
            (End::IntervalLimit, "interval bound"),
            (End::Error, "failed"),
        ] {
            let n = self.rows.iter().filter(|r| r.end == end).count();
            if n > 0 || end == End::Burnout {
                parts.push(format!("{n} {name}"));
            }
        }
        let worst = self
            .rows
            .iter()
            .filter_map(|r| r.digits_native)
            .fold(f64::INFINITY, f64::min);
        let agree = if worst >= 8.0 && worst.is_finite() {
            "; emulator = native to the last digit".to_string()
        } else if worst.is_finite() {
            format!("; emulator vs native: {worst:.1} digits at worst")
        } else {
            String::new()
        };
        let sim: f64 = self.rows.iter().filter_map(|r| r.sim_minutes).sum();
        let sim = if sim > 0.0 {
            format!("; {:.1} hours of 650 time", sim / 60.0)
        } else {
            String::new()
        };
        format!(
            "{} trajectories ({}) with {} in {:.2} s{agree}{sim}",
            self.rows.len(),
            parts.join(", "),
            self.engine.name(),
            self.wall.as_secs_f64()
        )
    }

    /// Write `burnout.csv`, `burnout.json`, the figures and `index.html` into `dir` (created if
    /// missing): every file staged first, then all renamed over their targets together
    /// (crates/outputs), so each is whole or not at all. Returns the files written.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, Error> {
        let figs = figures::all(self);
        let mut files: Vec<(PathBuf, Vec<u8>)> = vec![
            (dir.join("burnout.csv"), self.csv()?.into_bytes()),
            (dir.join("burnout.json"), self.json().into_bytes()),
        ];
        for f in &figs {
            files.push((dir.join(f.file_name()), f.svg.clone().into_bytes()));
        }
        files.push((
            dir.join("index.html"),
            html::index(self, &figs).into_bytes(),
        ));
        std::fs::create_dir_all(dir).map_err(|source| Error::OutDir {
            dir: dir.to_path_buf(),
            source,
        })?;
        let mut commit = outputs::Commit::new();
        for (path, bytes) in &files {
            commit.replace(outputs::stage(path, bytes)?);
        }
        Ok(commit.apply()?.written)
    }
}

/// The files [`Study::write`] writes into `dir`, for checking them before the runs.
pub fn output_files(dir: &Path) -> Vec<PathBuf> {
    let mut v = vec![dir.join("burnout.csv"), dir.join("burnout.json")];
    v.extend((5..=31).map(|n| dir.join(format!("fig{n:02}.svg"))));
    v.push(dir.join("index.html"));
    v
}
