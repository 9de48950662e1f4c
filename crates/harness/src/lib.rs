//! # harness — the 1961 trajectory study, run three ways and compared
//!
//! `ibm650 trajectory` is the project's main job: the Jayne–Wilkinson trajectory program
//! written in the MAC-like language (`programs/trajectory.mac`) is compiled ([`mac`]),
//! assembled ([`soap`]) and run with the runtime library on the emulated IBM 650 with the data
//! deck of Table V's four cases (`programs/table_v.dck`); the punched cards are read back and
//! compared three ways — with the native reference in the 653's decimal arithmetic, with the
//! native reference in f64, and with the thesis's Table V.
//!
//! ```
//! use harness::{Engine, Format, Options};
//! let opts = Options { engine: Engine::NativeF64, ..Options::default() };
//! let report = harness::run(&opts).unwrap();
//! assert_eq!(report.runs.len(), 4);
//! assert!(report.render(Format::Table).contains("Case A"));
//! ```
//!
//! The CLI maps onto [`Options`]: `--case A|B|C|D|all` → [`Options::case`], `--ni --tv --um` →
//! [`Options::custom`] (see [`Options::with_custom`]), `--engine emulator|native|native-f64` →
//! [`Options::engine`], `--model reconstructed|as-printed` → [`Options::model`], `--format
//! table|csv|json` → [`Options::format`], `--punch FILE` → [`Options::punch`]; then
//! `harness::run(&opts)?.render(opts.format)`. Every option value parses with `FromStr`.
//!
//! Engines: `emulator` (the default; the program on the 650), `native` (the same program
//! written natively, once, in `crates/reference` — `reference::run` — in the 653's decimal
//! arithmetic `reference::Decimal653`), `native-f64` (`reference::run` in f64). Both models
//! run on all three engines: the model is data on the program's data card
//! (`reference::DataCard`). The emulator engine is the cargo feature
//! `emulator` (default on; it needs `crates/runtime`).
//!
//! Modules: [`options`] (what to run), [`engine`] (the engines and the data card), [`emulator`]
//! (build and run the 650 program), [`deck`] (card formats), [`agree`] (trajectory vs
//! trajectory), [`report`] (rendering, the docs section), [`limits`] (the acceptance
//! thresholds), `libarith` (the library's own functions for the native model, a diagnostic;
//! feature `emulator`).

pub mod agree;
pub mod deck;
pub mod emulator;
pub mod engine;
#[cfg(feature = "emulator")]
pub mod libarith;
pub mod limits;
pub mod options;
pub mod report;

use std::path::PathBuf;

pub use agree::{agreement, Agreement, QuantityAgreement};
pub use engine::{Computed, Inputs, SimTime};
pub use options::{CaseSelection, Engine, Format, Inspected, Options};
pub use report::{Report, RunReport};

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Parameters that do not describe a computable trajectory.
    #[error("bad trajectory parameters: {0}")]
    Params(#[from] reference::ParamsError),
    /// The golden Table V could not be loaded.
    #[error("golden Table V: {0}")]
    Golden(#[from] reference::GoldenError),
    /// `programs/trajectory.mac` did not compile.
    #[error("programs/trajectory.mac does not compile:\n{0}")]
    Compile(String),
    /// The compiled program did not assemble.
    #[error("the compiled trajectory program does not assemble:\n{0}")]
    Assemble(String),
    /// The emulated run failed (a stop other than the program's STOP, a runtime error).
    #[error("emulator: {0}")]
    Emulator(String),
    /// A card could not be made or read.
    #[error("cards: {0}")]
    Deck(String),
    /// The trajectory ended before burnout (back below the ground, or the interval bound).
    #[error("no burnout: {0}")]
    NoBurnout(String),
    /// The combination of options is not supported.
    #[error("{0}")]
    Unsupported(String),
    /// Writing the --punch file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

/// The trajectories `opts` asks for.
pub fn inputs(opts: &Options) -> Vec<Inputs> {
    match opts.custom {
        Some((n_i, tv, um_deg)) => vec![Inputs {
            case: None,
            n_i,
            tv,
            um_deg,
        }],
        None => opts.case.cases().into_iter().map(Inputs::of_case).collect(),
    }
}

/// A trajectory that did not reach burnout is an error of `ibm650 trajectory` (the study
/// records it instead).
pub fn check_outcome(i: &Inputs, t: &reference::Trajectory) -> Result<(), Error> {
    let last = t.rows.last().map_or(0.0, |r| r.t);
    match t.outcome {
        reference::Outcome::Burnout => Ok(()),
        reference::Outcome::Ground => Err(Error::NoBurnout(format!(
            "n_i = {}, Tv = {} s, Um = {} deg: the vehicle falls back below Y = 0 at T = {last} s, \
             before burnout at 0.9*Tu = {} s",
            i.n_i,
            i.tv,
            i.um_deg,
            i.params().tb()
        ))),
        reference::Outcome::IntervalLimit => Err(Error::NoBurnout(format!(
            "the trajectory stopped after {} intervals (T = {last} s), the bound of every engine",
            reference::MAX_INTERVALS
        ))),
    }
}

/// Run what `opts` asks: compute with the engine, compare with the other engines and Table V,
/// write the punched deck if asked.
pub fn run(opts: &Options) -> Result<Report, Error> {
    let inputs = inputs(opts);
    for i in &inputs {
        i.params().validate()?;
    }
    let started = std::time::Instant::now();
    let (computed, punched) = match opts.engine {
        Engine::Emulator => {
            let (c, d) = emulator::run_inspected(&inputs, opts.model, opts.inspect.as_ref())?;
            (c, Some(d))
        }
        e => (engine::compute(e, &inputs, opts.model)?, None),
    };
    let wall = started.elapsed();
    for (i, c) in inputs.iter().zip(&computed) {
        check_outcome(i, &c.trajectory)?;
    }
    if let Some(path) = &opts.punch {
        let deck = match punched {
            Some(d) => d,
            None => cards::Deck {
                cards: computed
                    .iter()
                    .map(engine::cards_of)
                    .collect::<Result<Vec<_>, _>>()?
                    .concat(),
            },
        };
        // Whole or not at all: a temporary file in the same folder, then a rename.
        jobs::files::write_atomic(path, deck.to_text().as_bytes()).map_err(|e| Error::Io {
            path: path.clone(),
            source: std::io::Error::other(e.to_string()),
        })?;
    }
    report::build(opts, inputs, computed, wall)
}
