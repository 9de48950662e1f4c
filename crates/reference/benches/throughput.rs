//! Throughput of the native reference: trajectories per second, f64 (the 10,000/s target) and
//! 653 decimal, reconstructed model, cycling through cases A–D. Prints the figures;
//! `cargo bench -p reference`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use reference::{run, Case, Decimal653, Model, F64};

fn main() {
    let params: Vec<_> = Case::ALL.iter().map(|c| c.params()).collect();
    // warm-up
    for p in &params {
        black_box(run::<F64>(p, Model::Reconstructed));
    }
    let budget = Duration::from_secs(2);
    let start = Instant::now();
    let mut n = 0u64;
    let mut rows = 0usize;
    while start.elapsed() < budget {
        for p in &params {
            let t = run::<F64>(black_box(p), Model::Reconstructed);
            rows += black_box(t).rows.len();
            n += 1;
        }
    }
    let secs = start.elapsed().as_secs_f64();
    let per_sec = n as f64 / secs;
    println!(
        "native f64 (reconstructed): {n} trajectories in {secs:.2} s = {per_sec:.0} trajectories/s \
         ({:.1} µs each, {} rows per trajectory on average)",
        1e6 / per_sec,
        rows / n as usize
    );
    if per_sec < 10_000.0 {
        println!("WARNING: below the 10,000 trajectories/s target");
    }
    // the 8-digit decimal model goes through the bi-quinary 653 operations (FDV by repeated
    // subtraction), so it is much slower; measured for information
    let start = Instant::now();
    let mut n = 0u64;
    while start.elapsed() < Duration::from_secs(1) {
        for p in &params {
            black_box(run::<Decimal653>(black_box(p), Model::Reconstructed));
            n += 1;
        }
    }
    let secs = start.elapsed().as_secs_f64();
    println!(
        "native 653 decimal (reconstructed): {n} trajectories in {secs:.2} s = {:.0} trajectories/s",
        n as f64 / secs
    );
}
