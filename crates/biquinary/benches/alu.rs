//! Micro-benchmarks of the arithmetic core: ns per operation for the accumulator add (the
//! countdown loop's SU), reset-add, the half reads and tests, multiply, divide and the 653
//! floating add/multiply/divide. `cargo bench -p biquinary` for figures; `--smoke` (as CI runs it
//! through `cargo test --benches -- --smoke`) only runs each a few times.

use biquinary::float::{self, AddKind};
use biquinary::{Accumulator, Word};
use std::hint::black_box;
use std::time::Instant;

/// Time `iters` calls in 20 batches and report the fastest batch (the machine is shared, so
/// the minimum is the best estimate of the uncontended cost).
fn bench(name: &str, iters: u64, mut f: impl FnMut(u64)) {
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    if !filter.is_empty() && !filter.iter().any(|x| name.contains(x.as_str())) {
        return;
    }
    let batch = (iters / 20).max(1);
    let mut best = f64::INFINITY;
    for b in 0..20 {
        let start = Instant::now();
        for i in 0..batch {
            f(b * batch + i);
        }
        best = best.min(start.elapsed().as_nanos() as f64 / batch as f64);
    }
    println!("{name:<40} {best:>9.2} ns/op");
}

fn main() {
    let smoke = std::env::args().any(|a| a == "--smoke");
    let n = if smoke { 1_000 } else { 20_000_000 };
    let slow = if smoke { 100 } else { 1_000_000 };
    let one = Word::from_i64(1).unwrap().negated();
    let start = Word::from_i64(9_999_999_999).unwrap();

    // Operands come from storage, as in the machine (a drum-like array, not a fresh value).
    let drum = [one; 50];
    let mut acc = Accumulator::ZERO;
    acc.reset_add(start, true).unwrap();
    bench("add (SU 1 into upper, countdown)", n, |i| {
        let a = black_box(&mut acc);
        if a.upper_is_zero() {
            a.reset_add(start, true).unwrap();
        }
        black_box(a.add(black_box(&drum)[(i % 50) as usize], true).unwrap());
    });
    let mut acc = Accumulator::ZERO;
    bench("add (AL, carry into upper)", n, |i| {
        let w = Word::from_digits(*start.digits(), i & 1 == 0);
        black_box(black_box(&mut acc).add(w, false).unwrap());
    });
    let mut acc = Accumulator::ZERO;
    bench("reset_add (RAU)", n, |_| {
        black_box(&mut acc)
            .reset_add(black_box(start), true)
            .unwrap();
    });
    let acc = Accumulator::from_halves(start, start, true);
    bench("upper_is_zero", n, |_| {
        black_box(black_box(&acc).upper_is_zero());
    });
    bench("upper()", n, |_| {
        black_box(black_box(&acc).upper());
    });
    bench("lower()", n, |_| {
        black_box(black_box(&acc).lower());
    });
    let m = Word::from_i64(1_234_567_891).unwrap();
    bench("multiply (digit sum 45)", slow, |_| {
        let mut a = Accumulator::from_halves(m, Word::ZERO, false);
        black_box(black_box(&mut a).multiply(black_box(m)).unwrap());
    });
    let d = Word::from_i64(7).unwrap();
    bench("divide (1e10 / 7)", slow, |_| {
        let mut a = Accumulator::from_halves(Word::from_i64(1).unwrap(), Word::ZERO, false);
        black_box(black_box(&mut a).divide(black_box(d), false).unwrap());
    });
    let x: Word = "3141592751".parse().unwrap();
    let y: Word = "2718281850".parse().unwrap();
    bench("float add (FAD, k = 1)", slow, |_| {
        let mut a = Accumulator::from_halves(x, Word::ZERO, false);
        let mut dist = y;
        black_box(float::add(black_box(&mut a), &mut dist, AddKind::Add).unwrap());
    });
    bench("float multiply (FMP)", slow, |_| {
        let mut a = Accumulator::from_halves(x, Word::ZERO, false);
        black_box(float::multiply(black_box(&mut a), black_box(&y)).unwrap());
    });
    bench("float divide (FDV)", slow, |_| {
        let mut a = Accumulator::from_halves(x, Word::ZERO, false);
        black_box(float::divide(black_box(&mut a), black_box(&y)).unwrap());
    });
}
