//! `cargo run --release -p fuzz -- [--target deck|job|soap|mac|params|tape|disk|simh] [--inputs N]
//! [--seed S] [--from K]`: run the fuzz targets (all by default, 1 000 000 inputs each, from
//! input 0 or K) and print, per target, the inputs run, accepted, messages checked, findings,
//! the slowest input and the rate; each finding (with its seed and input number) on standard
//! error as soon as it is found. Exit code 1 when anything was found.

use fuzz::{run_from, Target};

fn main() {
    let mut targets: Vec<Target> = Target::ALL.to_vec();
    let mut inputs: u64 = 1_000_000;
    let mut seed: u64 = 1;
    let mut from: u64 = 0;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().unwrap_or_default();
        match a.as_str() {
            "--target" => {
                let v = value();
                targets = vec![Target::from_name(&v).unwrap_or_else(|| {
                    eprintln!("fuzz: error: unknown target {v:?} (deck, job, soap, mac, params, tape, disk, simh)");
                    std::process::exit(2)
                })];
            }
            "--inputs" => inputs = value().parse().unwrap_or(inputs),
            "--seed" => seed = value().parse().unwrap_or(seed),
            "--from" => from = value().parse().unwrap_or(from),
            _ => {
                eprintln!("fuzz: error: unknown argument {a:?} (--target T, --inputs N, --seed S, --from K)");
                std::process::exit(2)
            }
        }
    }
    let mut found = false;
    println!(
        "| target | inputs | accepted | messages checked | findings | slowest input | inputs/s |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for t in targets {
        let mut shown = 0;
        let s = run_from(t, from, inputs, seed, |s| {
            for f in &s.findings[shown..] {
                eprintln!("{}: {f}", t.name());
            }
            shown = s.findings.len();
            if s.inputs.is_multiple_of(100_000) {
                eprintln!(
                    "{}: {} inputs, {} findings, {:.0} s",
                    t.name(),
                    s.inputs,
                    s.findings.len(),
                    s.wall.as_secs_f64()
                )
            }
        });
        for f in &s.findings[shown..] {
            eprintln!("{}: {f}", t.name());
        }
        found |= !s.findings.is_empty();
        println!(
            "| {} | {} | {} | {} | {} | {:.1} ms | {:.0} |",
            t.name(),
            s.inputs,
            s.accepted,
            s.messages,
            s.findings.len(),
            s.slowest.as_secs_f64() * 1e3,
            s.inputs as f64 / s.wall.as_secs_f64().max(1e-9)
        );
    }
    std::process::exit(i32::from(found));
}
