//! Speed of the main job (figures in docs/performance.md):
//! - one Table V trajectory on the emulator (compile, assemble, load library and program, run,
//!   read the cards back), target ≤ 20 ms wall;
//! - the native-f64 reference, target ≥ 10,000 trajectories per second;
//! - the 8-digit native decimal reference, for information.
//!
//! `cargo bench -p harness` runs it in full; `--smoke` (as CI runs `cargo test --benches --
//! --smoke`) runs each measurement once.

use std::hint::black_box;
use std::time::{Duration, Instant};

use harness::{Engine, Inputs};
use reference::{Case, Model};

fn per_second(mut f: impl FnMut(), budget: Duration) -> (f64, u64) {
    let start = Instant::now();
    let mut n = 0u64;
    while n == 0 || start.elapsed() < budget {
        f();
        n += 1;
    }
    (n as f64 / start.elapsed().as_secs_f64(), n)
}

fn main() {
    let smoke = std::env::args().any(|a| a == "--smoke");
    let budget = if smoke {
        Duration::ZERO
    } else {
        Duration::from_secs(2)
    };
    let inputs: Vec<Inputs> = Case::ALL.iter().map(|&c| Inputs::of_case(c)).collect();

    let (rate, n) = per_second(
        || {
            for i in &inputs {
                black_box(harness::engine::native(i, Model::Reconstructed, false).unwrap());
            }
        },
        budget,
    );
    println!(
        "native-f64: {:.0} trajectories/s (cases A-D, {} runs; target >= 10000)",
        rate * 4.0,
        n * 4
    );

    let (rate, n) = per_second(
        || {
            for i in &inputs {
                black_box(harness::engine::native(i, Model::Reconstructed, true).unwrap());
            }
        },
        budget,
    );
    println!(
        "native decimal: {:.0} trajectories/s ({} runs)",
        rate * 4.0,
        n * 4
    );

    let first = Instant::now();
    match harness::engine::compute(Engine::Emulator, &inputs[..1], Model::Reconstructed) {
        Ok(_) => {
            println!(
                "emulator: first trajectory {:.1} ms (compile, assemble, load library and program, run)",
                first.elapsed().as_secs_f64() * 1e3
            );
            for (k, c) in Case::ALL.iter().enumerate() {
                let one = &inputs[k..k + 1];
                let (rate, n) = per_second(
                    || {
                        black_box(
                            harness::engine::compute(Engine::Emulator, one, Model::Reconstructed)
                                .unwrap(),
                        );
                    },
                    budget / 4,
                );
                println!(
                    "emulator: case {c}: {:.2} ms per trajectory (run and read back, {n} runs; target <= 20 ms)",
                    1e3 / rate
                );
            }
        }
        Err(e) => println!("emulator: unavailable ({e})"),
    }
}
