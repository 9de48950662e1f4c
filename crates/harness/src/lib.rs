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
//! thresholds), [`study`] (the thesis's whole study: grid, burnout table, figures).

pub mod agree;
pub mod deck;
pub mod emulator;
pub mod engine;
#[cfg(feature = "emulator")]
pub mod limits;
pub mod options;
pub mod report;
pub mod study;

pub use agree::{agreement, Agreement, QuantityAgreement};
pub use engine::{Computed, Inputs, SimTime};
pub use options::{CaseSelection, Engine, Format, Inspected, Options};
pub use report::{Report, RunReport};

/// Why a run failed. Every variant holds the typed cause (diagnostics, the machine's stop, the
/// card problem), not a message.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Parameters that do not describe a computable trajectory.
    #[error("bad trajectory parameters: {0}")]
    Params(#[from] reference::ParamsError),
    /// The golden Table V could not be loaded.
    #[error("golden Table V: {0}")]
    Golden(#[from] reference::GoldenError),
    /// `programs/trajectory.mac` did not compile.
    #[error("programs/trajectory.mac does not compile:\n{}", lines(.0))]
    Compile(Vec<mac::Diagnostic>),
    /// The compiled program did not assemble.
    #[error("the compiled trajectory program does not assemble:\n{}{}", lines(diagnostics), halt.as_ref().map(|h| format!("\nSOAP II halted: {h:?}")).unwrap_or_default())]
    Assemble {
        /// SOAP's error diagnostics.
        diagnostics: Vec<soap::Diagnostic>,
        /// SOAP II's halt, if it halted.
        halt: Option<soap::Halt>,
    },
    /// The runtime library or the program could not be assembled or loaded.
    #[cfg(feature = "emulator")]
    #[error("emulator: {0}")]
    Runtime(#[from] runtime::Error),
    /// The program stopped another way than at its STOP after a burnout card.
    #[error("emulator: the program stopped ({stop}{}) after {instructions} instructions with {cards} cards punched{}", routine.map(|r| format!(" — a domain error of the library routine {r:?}")).unwrap_or_default(), if *burnout { "" } else { ", no burnout card" })]
    Stopped {
        /// The machine's stop.
        stop: machine::Stop,
        /// The library routine whose error stop it is, if it is one.
        routine: Option<mac::runtime::Routine>,
        /// Instructions executed.
        instructions: u64,
        /// Cards punched.
        cards: usize,
        /// Whether the last card is a burnout card.
        burnout: bool,
    },
    /// A card could not be made or read.
    #[error("cards: {0}")]
    Deck(#[from] deck::DeckError),
    /// The vehicle came back below Y = 0 before burnout.
    #[error("no burnout: n_i = {n_i}, Tv = {tv} s, Um = {um_deg} deg: the vehicle falls back below Y = 0 at T = {t} s, before burnout at 0.9*Tu = {tb} s")]
    FellBack {
        /// Initial thrust-to-weight ratio.
        n_i: f64,
        /// Vertical flight time, s.
        tv: f64,
        /// Maximum tilt angle, degrees.
        um_deg: f64,
        /// Time of the last interval, s.
        t: f64,
        /// Burnout time 0.9·Tu, s.
        tb: f64,
    },
    /// The trajectory reached the interval bound of every engine before burnout.
    #[error("no burnout: the trajectory stopped after {intervals} intervals (T = {t} s), the bound of every engine")]
    IntervalLimit {
        /// The bound (`reference::MAX_INTERVALS`).
        intervals: usize,
        /// Time of the last interval, s.
        t: f64,
    },
    /// A study grid file that cannot be read, or a grid point without meaning.
    #[error("grid: {0}")]
    Grid(#[from] study::GridError),
    /// The study's output folder cannot be made.
    #[error("--out {}: {source}", dir.display())]
    OutDir {
        /// The folder.
        dir: std::path::PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The study's burnout table could not be made.
    #[error("burnout table: {0}")]
    Table(#[from] csv::Error),
    /// The study's thread pool could not be started.
    #[error("cannot start {jobs} threads: {source}")]
    Threads {
        /// Threads asked for (0 = every core).
        jobs: usize,
        /// Why.
        source: rayon::ThreadPoolBuildError,
    },
    /// The emulator engine ran past `--timeout`.
    #[error("emulator: stopped after {seconds} s of wall-clock time (--timeout), {instructions} instructions into the trajectory")]
    Timeout {
        /// The timeout.
        seconds: f64,
        /// Instructions of the trajectory that was running.
        instructions: u64,
    },
    /// The shared inspector's lock was poisoned (a panic while tracing).
    #[error("emulator: the trace's lock was poisoned by an earlier failure")]
    TracePoisoned,
    /// This build has no emulator engine.
    #[error("this build has no emulator engine (feature `emulator` off); use --engine native or native-f64")]
    NoEmulator,
    /// The native decimal engine left the 653's floating-point range.
    #[error("the trajectory leaves the 653's floating-point range ({0} operations overflowed, underflowed or divided by zero)")]
    OutOfRange(u64),
    /// The emulated program's overflow indicator came on (compiled code does not test it).
    #[error("emulator: the overflow indicator came on during the trajectory ({instructions} instructions): it leaves the 653's floating-point range")]
    Overflowed {
        /// Instructions of the trajectory's run.
        instructions: u64,
    },
    /// The --punch file is refused or cannot be written.
    #[error(transparent)]
    Output(#[from] outputs::Error),
}

/// Diagnostics one per line.
fn lines<T: std::fmt::Display>(v: &[T]) -> String {
    v.iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join("\n")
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
        reference::Outcome::Ground => Err(Error::FellBack {
            n_i: i.n_i,
            tv: i.tv,
            um_deg: i.um_deg,
            t: last,
            tb: i.params().tb(),
        }),
        reference::Outcome::IntervalLimit => Err(Error::IntervalLimit {
            intervals: reference::MAX_INTERVALS,
            t: last,
        }),
    }
}

/// Run what `opts` asks: compute with the engine, compare with the other engines and Table V,
/// write the punched deck if asked.
pub fn run(opts: &Options) -> Result<Report, Error> {
    let inputs = inputs(opts);
    for i in &inputs {
        i.params().validate()?;
    }
    if let Some(path) = &opts.punch {
        outputs::Plan::new().output(path, "--punch").check()?;
    }
    let started = std::time::Instant::now();
    let (computed, punched) = match opts.engine {
        Engine::Emulator => {
            let (c, d) =
                emulator::run_inspected(&inputs, opts.model, opts.inspect.as_ref(), opts.timeout)?;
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
        // Whole or not at all (checked before the run: the folder exists and is writable).
        outputs::write(path, deck.to_text().as_bytes())?;
    }
    report::build(opts, inputs, computed, wall)
}
