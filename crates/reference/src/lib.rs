//! # reference — the native reference model of the 1961 trajectory study
//!
//! Jayne & Wilkinson (MIT, 1961) computed first-stage rocket trajectories on an IBM 650. This
//! crate is the trajectory program (`programs/trajectory.mac`, statement for statement: the
//! model is written once, here) written natively in Rust, generic over the arithmetic
//! ([`Arith`]: host `f64`, or the 650's 8-digit decimal floating point), in two variants
//! ([`Model::Reconstructed`], the rules that reproduce Table V, and [`Model::AsPrinted`], the
//! thesis text alone). It also loads the golden Table V (`tests/golden/table_v.csv`) and
//! compares a trajectory with it.
//!
//! ```
//! use reference::{run, Case, Model, F64};
//! let traj = run::<F64>(&Case::A.params(), Model::Reconstructed);
//! assert_eq!(traj.tilt_end_t(), Some(17.0));
//! ```

pub mod aerodynamics;
pub mod arith;
pub mod atmosphere;
pub mod compare;
pub mod decimal;
pub mod gill;
pub mod golden;
pub mod library;
pub mod params;
pub mod trajectory;

pub use arith::{Arith, F64};
pub use compare::{compare_case, CaseComparison, Point, QuantityComparison};
pub use decimal::Decimal653;
pub use golden::{load_table_v, parse_table_v, Flag, GoldenError, GoldenValue, Quantity};
pub use params::{Case, DataCard, Model, Params, ParamsError, MAX_INTERVALS, N_I_MAX};
pub use trajectory::{
    run, run_with, try_run, try_run_with, Integrator, Outcome, Phase, Row, Trajectory,
};
