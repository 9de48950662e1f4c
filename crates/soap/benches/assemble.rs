//! Benchmark: milliseconds per assembly of SOAP II's own source (`soap_src.txt`, 1399 cards).
//! Run with `cargo bench -p soap`; skipped with a notice when the kit is absent.

use std::time::Instant;

fn main() {
    let Some(dir) = kit::decks_dir() else {
        eprintln!("NOTICE: kit not found (../shared/decks or $IBM650_KIT); benchmark skipped");
        return;
    };
    let path = dir.join("soap2_build_from_source/input/soap/soap_src.txt");
    let Ok(src) = std::fs::read_to_string(&path) else {
        eprintln!("NOTICE: {} not found; benchmark skipped", path.display());
        return;
    };
    let opts = soap::Options::default();
    let warm = soap::assemble(&src, &opts);
    assert!(warm.halt.is_none());
    let runs = 50;
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            let a = soap::assemble(&src, &opts);
            std::hint::black_box(&a);
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let mean = times.iter().sum::<f64>() / runs as f64;
    println!(
        "soap_src.txt ({} cards punched): median {:.3} ms, best {:.3} ms, mean {mean:.3} ms per assembly ({runs} runs; limit 20 ms)",
        warm.deck.len(),
        times[runs / 2],
        times[0]
    );
}
