//! Speed of the emulator on the countdown loop `RAU N; loop: SU one; NZU loop; HLT` held on the
//! drum (optimum-placed, as SOAP would), with timing on and off. Prints emulated instructions per
//! second and the simulated time. Run with `cargo bench -p machine --bench countdown`; set
//! `COUNTDOWN_N` to change N (default 15,000,000 passes = 30 M instructions).

use biquinary::Word;
use machine::{Config, Machine, StopKind};
use std::time::Instant;

fn program(n: u64) -> Machine {
    let mut m = Machine::new(Config {
        timing: true,
        ..Config::default()
    });
    let w = |op, da, ia| Word::instruction(op, da, ia);
    // 0000 RAU 0100 → 0007; loop: 0007 SU 0057 → 0013; 0013 NZU 0007 → 0016; 0016 HLT.
    // Operands at the instruction's own drum position, next instructions where the drum will be:
    // one revolution (50 word times) per pass.
    m.write(0, w(60, 100, 7));
    m.write(7, w(11, 57, 13));
    m.write(13, w(44, 7, 16));
    m.write(16, w(1, 0, 0));
    m.write(100, Word::from_magnitude(false, n).unwrap());
    m.write(57, Word::from_i64(1).unwrap());
    m.set_ar(0);
    m
}

/// Nanoseconds this thread has run on a CPU (Linux `/proc/thread-self/schedstat`), so the
/// figure is meaningful on a shared, loaded machine; `None` elsewhere.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

fn run(n: u64, timing: bool) {
    let mut m = program(n);
    let mut c = m.config();
    c.timing = timing;
    m.set_config(c);
    let t = Instant::now();
    let c0 = cpu_ns();
    let r = m.go(u64::MAX);
    let secs = t.elapsed().as_secs_f64();
    let cpu = c0.zip(cpu_ns()).map(|(a, b)| (b - a) as f64 / 1e9);
    assert_eq!(r.stop.kind, StopKind::Programmed);
    assert_eq!(r.instructions, 2 * n + 2);
    let per_cpu = cpu.map_or(String::new(), |c| {
        format!(
            " ({:.1} M/s of CPU time, {c:.3} s on CPU)",
            r.instructions as f64 / c / 1e6
        )
    });
    println!(
        "countdown N={n} timing={}: {} instructions in {:.3} s wall = {:.1} M instructions/s{per_cpu}; {} word times = {:.1} s of 650 time",
        if timing { "on " } else { "off" },
        r.instructions,
        secs,
        r.instructions as f64 / secs / 1e6,
        r.word_times,
        r.simulated_ms() / 1000.0
    );
}

fn main() {
    let n = std::env::var("COUNTDOWN_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(15_000_000);
    run(n, true);
    run(n, false);
}
