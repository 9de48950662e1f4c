//! Diagnosis: the native model with the library's own SIN/COS/EXP/SQRT (called on the emulator)
//! instead of f64 rounded to 8 digits; compares it with the emulator and lists the calls where
//! the library differs from correct rounding.

use harness::libarith::{take_differences, Lib653};
use reference::{Case, Model};

fn main() {
    let inputs: Vec<harness::Inputs> = Case::ALL
        .iter()
        .map(|&c| harness::Inputs::of_case(c))
        .collect();
    let emu =
        match harness::engine::compute(harness::Engine::Emulator, &inputs, Model::Reconstructed) {
            Ok(e) => e,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
    for (i, e) in inputs.iter().zip(&emu) {
        take_differences();
        let m = reference::run::<Lib653>(&i.params(), Model::Reconstructed);
        let a = harness::agreement(&e.trajectory, &m, "mirror+library");
        let diffs = take_differences();
        println!(
            "case {}: emulator vs mirror with the library's functions: max rel. diff {:.2e}; {} calls differ from correct rounding",
            i.case.map(|c| c.to_string()).unwrap_or_default(),
            a.max_rel(),
            diffs.len()
        );
        for d in &diffs {
            println!(
                "  {:?}({}) = {} (library), {} (rounded f64)",
                d.routine, d.arg, d.library, d.rounded
            );
        }
    }
}
