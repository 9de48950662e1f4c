//! Speed of `ibm650 study` (figures in docs/performance.md): the thesis's default grid (756
//! trajectories) on every core, targets ≤ 10 s wall on the emulator and ≤ 0.2 s with
//! native-f64 on 2 cores; the table and the figures made from it.
//!
//! `cargo bench -p harness --bench study` runs it in full; `--smoke` (CI) runs a 4-point grid
//! once per engine.

use std::time::Instant;

use harness::study::{self, figures, Grid};
use harness::Engine;
use reference::Model;

fn main() {
    let smoke = std::env::args().any(|a| a == "--smoke");
    let grid = if smoke {
        Grid {
            n_i: vec![2.0, 3.0],
            tv: vec![8.0],
            um_deg: vec![10.0, 30.0],
        }
    } else {
        Grid::thesis()
    };
    let n = grid.points().len();
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    for (engine, repeats) in [
        (Engine::NativeF64, 20),
        (Engine::Native, 3),
        (Engine::Emulator, 1),
    ] {
        let repeats = if smoke { 1 } else { repeats };
        let mut best = f64::INFINITY;
        let mut s = None;
        for _ in 0..repeats {
            let r = study::run(&grid, engine, Model::Reconstructed, 0, &|| {}).unwrap();
            best = best.min(r.wall.as_secs_f64());
            s = Some(r);
        }
        let s = s.unwrap();
        let start = Instant::now();
        let figs = figures::all(&s);
        let table = s.csv().unwrap();
        let drawn = start.elapsed().as_secs_f64();
        println!(
            "study {engine}: {n} trajectories in {best:.3} s wall on {cores} threads (best of \
             {repeats}), {:.0} trajectories/s; table and {} figures in {drawn:.3} s ({} bytes of CSV)",
            n as f64 / best,
            figs.len(),
            table.len()
        );
    }
}
