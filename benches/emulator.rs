//! The emulator's benchmarks (divan; figures and the side-by-side comparison with the reference
//! simulator in docs/performance.md):
//!
//! * the three loops of `benches/workloads` (countdown; MPY + DIV; FMP + FAD + FDV), with drum
//!   timing on, in emulated instructions per second;
//! * the 100,000-card read → punch loop (in-process: the cards are made once, then loaded,
//!   read, copied and punched);
//! * SOAP II assembling itself (the kit's `build_soap_from_source.ini`; skipped without the
//!   kit);
//! * one trajectory of each of the cases A–D on the emulator (`harness::emulator::run`).
//!
//! `cargo bench --bench emulator` runs them; `-- --smoke` (CI) or divan's own `--test` runs each
//! once. Divan rather than criterion: it builds in a fraction of criterion's time and
//! dependencies (CI builds every benchmark for its smoke run on 2 cores), runs benchmarks as
//! plain functions with per-item throughput counters (instructions/s), and needs no
//! configuration files.

#[path = "workloads/mod.rs"]
mod workloads;

use biquinary::Word;
use cards::{Card, Deck, Wiring};
use divan::counter::ItemsCount;
use divan::{black_box, Bencher};
use machine::{Config, Machine, StopKind};
use reference::{Case, Model};

fn main() {
    if std::env::args().any(|a| a == "--smoke") {
        divan::Divan::default().test_benches();
    } else {
        divan::main();
    }
}

/// Run a loaded loop to its stop; the counter is its instructions.
fn bench_loop(bencher: Bencher, w: workloads::Workload) {
    let loaded = w.machine();
    bencher
        .counter(ItemsCount::new(w.instructions))
        .with_inputs(|| loaded.clone())
        .bench_local_values(|mut m| {
            let r = m.go(u64::MAX);
            assert_eq!(r.instructions, w.instructions);
            r
        });
}

/// Passes of a loop: a short one under `--test`/`--smoke`.
fn passes(full: u64) -> u64 {
    if divan_test_mode() {
        100
    } else {
        full
    }
}

fn divan_test_mode() -> bool {
    std::env::args().any(|a| a == "--test" || a == "--smoke")
}

#[divan::bench(sample_count = 10)]
fn countdown(bencher: Bencher) {
    bench_loop(bencher, workloads::countdown(passes(1_000_000)));
}

#[divan::bench(sample_count = 10)]
fn mpy_div(bencher: Bencher) {
    bench_loop(bencher, workloads::mpy_div(passes(100_000)));
}

#[divan::bench(sample_count = 10)]
fn float_fmp_fad_fdv(bencher: Bencher) {
    bench_loop(bencher, workloads::float(passes(100_000)));
}

#[divan::bench(sample_count = 5)]
fn cards_read_punch(bencher: Bencher) {
    let n = passes(100_000);
    let program = Deck::parse(workloads::load_deck_text(&workloads::card_program()).as_bytes())
        .expect("the load deck parses");
    let data: Vec<Card> = Deck::parse(workloads::card_deck_text(n).as_bytes())
        .expect("the cards parse")
        .cards;
    let mut m = Machine::new(Config::default());
    m.load_reader(program.cards, Wiring::EightWord);
    m.console.storage_entry = Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
    assert_eq!(m.go(u64::MAX).stop.kind, StopKind::HopperEmpty);
    bencher
        .counter(ItemsCount::new(n))
        .with_inputs(|| (m.clone(), data.clone()))
        .bench_local_values(|(mut m, data)| {
            m.load_reader(data, Wiring::EightWord);
            m.set_punch(Wiring::EightWord);
            m.set_ar(0);
            let r = m.go(u64::MAX);
            assert_eq!(r.stop.kind, StopKind::HopperEmpty);
            let punched = m.take_punched();
            assert_eq!(punched.len() as u64, n);
            punched
        });
}

#[divan::bench(sample_count = 10)]
fn soap_self_assembly(bencher: Bencher) {
    let (Some(condensed), Some(source)) = (
        kit::file("soap2_build_from_source/input/soap/soapII_condensed_card.dck"),
        kit::file("soap2_build_from_source/input/soap/soap_src.txt"),
    ) else {
        eprintln!("soap_self_assembly: the kit is not there, skipped");
        return;
    };
    let read = |p| Deck::parse(&std::fs::read(p).expect("kit deck")).expect("kit deck parses");
    let mut cards = read(condensed).cards;
    cards.extend(read(source).cards);
    let mut m = Machine::new(Config::default());
    m.load_reader(cards, Wiring::Soap);
    m.set_punch(Wiring::Soap);
    m.console.storage_entry = Word::instruction(70, 1951, 1951);
    m.set_ar(8000);
    bencher
        .counter(ItemsCount::new(403_419u64))
        .with_inputs(|| m.clone())
        .bench_local_values(|mut m| {
            let r = m.go(u64::MAX);
            assert_eq!((r.instructions, r.word_times), (403_419, 28_080_728));
            (m.take_punched(), m.take_print_lines())
        });
}

#[divan::bench(args = ["A", "B", "C", "D"], sample_count = 20)]
fn trajectory(bencher: Bencher, case: &str) {
    let case = Case::ALL[(case.as_bytes()[0] - b'A') as usize];
    let inputs = [harness::Inputs::of_case(case)];
    // the first call builds (compiles, assembles) and caches the program
    black_box(harness::emulator::run(&inputs, Model::Reconstructed).expect("a trajectory"));
    bencher.bench_local(|| {
        harness::emulator::run(black_box(&inputs), Model::Reconstructed).expect("a trajectory")
    });
}
