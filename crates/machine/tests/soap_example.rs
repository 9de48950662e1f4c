//! SOAP II loading and assembling its example, and running the result, exactly as the kit's
//! `run_soap.ini` does in SIMH (`../shared/decks/soap2_example1`): per stage, the stop, the
//! instruction count and the word times must equal SIMH's (`expected_steps.json`), and the punched
//! decks and the print file must be byte-identical to SIMH's output files.

use biquinary::Word;
use cards::{Deck, Wiring};
use machine::{Config, Executed, Machine, RunReport, StopKind};
use serde_json::Value;
use std::ops::ControlFlow;

fn deck(rel: &str) -> Option<Deck> {
    let p = kit::file(rel)?;
    Some(Deck::parse(&std::fs::read(p).unwrap()).unwrap())
}

fn check(stage: &Value, r: &RunReport) {
    let name = stage["name"].as_str().unwrap();
    assert_eq!(
        r.stop.to_string(),
        stage["stop"]["message"].as_str().unwrap(),
        "{name}"
    );
    assert_eq!(
        r.stop.name(),
        stage["stop"]["kind"].as_str().unwrap(),
        "{name}"
    );
    assert_eq!(
        format!("{:04}", r.stop.ar),
        stage["stop"]["ar"].as_str().unwrap(),
        "{name}"
    );
    assert_eq!(
        r.instructions,
        stage["instructions"].as_u64().unwrap(),
        "{name}"
    );
    assert_eq!(
        r.instructions + r.failed_fetches,
        stage["fast_steps"].as_u64().unwrap(),
        "{name}"
    );
    assert_eq!(r.word_times, stage["wordtimes"].as_u64().unwrap(), "{name}");
}

/// Nanoseconds this thread has run on a CPU (Linux), robust to a loaded machine.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

fn bootstrap(m: &mut Machine) {
    m.console.storage_entry = Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
}

/// The kit's `run_soap.ini` stage by stage, each stage run by `run` (which starts it with a GO),
/// checked against SIMH's figures and output files.
fn soap2_example1(mut run: impl FnMut(&mut Machine) -> RunReport) {
    let expected = kit::require!("soap2_example1/expected_steps.json");
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(expected).unwrap()).unwrap();
    let steps = expected["steps"].as_array().unwrap();
    let Some(soap) = deck("soap2_example1/input/soap/soapII.dck") else {
        return;
    };
    let Some(source) = deck("soap2_example1/input/soap/soap_example_1_src.txt") else {
        return;
    };
    let out =
        |f: &str| std::fs::read(kit::file(&format!("soap2_example1/output/{f}")).unwrap()).unwrap();

    let mut m = Machine::new(Config::default());
    // 1: load SOAP II
    m.load_reader(soap.cards, Wiring::EightWord);
    bootstrap(&mut m);
    let r = run(&mut m);
    check(&steps[0], &r);
    // 2: assemble
    m.load_reader(source.cards, Wiring::Soap);
    m.set_punch(Wiring::Soap);
    m.set_ar(1000);
    let r = run(&mut m);
    check(&steps[1], &r);
    let assembled = Deck {
        cards: m.take_punched(),
    };
    assert_eq!(assembled.to_text().as_bytes(), out("deck_out.dck"));
    // 3: load the assembled deck
    m.detach_punch();
    m.load_reader(assembled.cards, Wiring::EightWord);
    m.set_punch(Wiring::EightWord);
    bootstrap(&mut m);
    let r = run(&mut m);
    check(&steps[2], &r);
    // 4: run it
    m.set_ar(1000);
    let r = run(&mut m);
    check(&steps[3], &r);
    assert_eq!(r.stop.kind, StopKind::AddressError);
    let run = Deck {
        cards: m.take_punched(),
    };
    assert_eq!(run.to_text().as_bytes(), out("deck_out_run.dck"));
    let mut print = String::new();
    for line in m.take_print_lines() {
        print.push_str(&line);
        print.push_str("\r\n");
    }
    assert_eq!(print.as_bytes(), out("print.txt"));
    let total = expected["total"]["wordtimes"].as_u64().unwrap();
    assert_eq!(m.counters().word_times, total);
}

#[test]
fn soap2_example1_stages_match_simh() {
    soap2_example1(|m| m.go(u64::MAX));
}

/// Adds up the reports of successive runs of one stage.
fn add(total: &mut RunReport, r: &RunReport) {
    total.stop = r.stop;
    total.instructions += r.instructions;
    total.failed_fetches += r.failed_fetches;
    total.word_times += r.word_times;
}

#[test]
fn single_stepping_gives_the_same_stages_as_one_run() {
    // GO for the first instruction, then one instruction at a time with resume: the same stops,
    // instruction counts, word times and cards as one GO per stage.
    soap2_example1(|m| {
        let mut total = m.go(1);
        while total.stop.kind == StopKind::Limit {
            let r = m.resume(1);
            assert!(r.instructions <= 1);
            add(&mut total, &r);
        }
        total
    });
}

#[test]
fn stepping_in_uneven_slices_and_by_word_times_too() {
    // Slices of 1, 2, 3, … instructions, every other one limited by word times instead.
    soap2_example1(|m| {
        let mut total = m.go(1);
        let mut n = 1;
        while total.stop.kind == StopKind::Limit {
            n += 1;
            let r = if n % 2 == 0 {
                m.resume(n % 7 + 1)
            } else {
                m.resume_observed(u64::MAX, 997 * n, &mut machine::NoObserver)
            };
            add(&mut total, &r);
        }
        total
    });
}

/// Counts what an observer sees and checks each record against the machine.
#[derive(Default)]
struct Tally {
    executed: u64,
    word_times: u64,
    drum_wait: u64,
    last_end: Option<u64>,
    before: u64,
}

impl machine::Observer for Tally {
    fn before_fetch(&mut self, m: &Machine) -> ControlFlow<()> {
        self.before += 1;
        assert_eq!(
            Some(m.clock()).filter(|_| self.last_end.is_some()),
            self.last_end
        );
        ControlFlow::Continue(())
    }
    fn executed(&mut self, m: &Machine, e: &Executed) -> ControlFlow<()> {
        assert!(e.ready <= e.fetch && e.fetch <= e.exec && e.exec <= e.end);
        assert_eq!(m.ic(), e.ic);
        assert_eq!(m.prop(), e.info.code);
        assert!(e.drum_wait + e.interlock_wait + e.tags as u64 <= e.word_times());
        if e.stop.is_none() {
            assert_eq!(m.clock(), e.end);
            assert_eq!(m.ar(), if e.branched { e.da } else { e.ia });
        }
        self.executed += 1;
        self.word_times += e.word_times();
        self.drum_wait += e.drum_wait;
        self.last_end = Some(e.end);
        ControlFlow::Continue(())
    }
}

#[test]
fn an_observer_sees_every_instruction_and_every_word_time() {
    soap2_example1(|m| {
        let mut tally = Tally::default();
        let r = m.go_observed(u64::MAX, u64::MAX, &mut tally);
        assert_eq!(tally.executed, r.instructions);
        assert_eq!(tally.before, r.instructions + r.failed_fetches);
        // a failed fetch at the end consumes the one iteration of the fetch
        assert_eq!(tally.word_times + r.failed_fetches, r.word_times);
        assert!(tally.drum_wait > 0);
        r
    });
}

#[test]
fn a_breakpoint_stops_before_the_fetch_and_resume_carries_on_exactly() {
    // Break every time the machine is about to fetch from 1000 (SOAP II's entry and, in the
    // assembled program, its first word), then resume past it: same stages as one run.
    struct BreakAt {
        addr: u16,
        skip: bool,
        hits: u64,
    }
    impl machine::Observer for BreakAt {
        fn before_fetch(&mut self, m: &Machine) -> ControlFlow<()> {
            if m.ar() == self.addr && !std::mem::take(&mut self.skip) {
                self.hits += 1;
                return ControlFlow::Break(());
            }
            ControlFlow::Continue(())
        }
    }
    let mut hits = 0;
    soap2_example1(|m| {
        let mut b = BreakAt {
            addr: 1000,
            skip: false,
            hits: 0,
        };
        let mut total = m.go_observed(u64::MAX, u64::MAX, &mut b);
        while total.stop.kind == StopKind::Break {
            assert_eq!((total.stop.ar, total.stop.instruction), (1000, None));
            b.skip = true;
            let r = m.resume_observed(u64::MAX, u64::MAX, &mut b);
            add(&mut total, &r);
        }
        hits += b.hits;
        total
    });
    assert!(hits >= 2, "{hits}");
}

#[test]
fn soap2_assembles_itself_like_simh() {
    let expected = kit::require!("soap2_build_from_source/expected_steps.json");
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(expected).unwrap()).unwrap();
    let Some(condensed) = deck("soap2_build_from_source/input/soap/soapII_condensed_card.dck")
    else {
        return;
    };
    let Some(source) = deck("soap2_build_from_source/input/soap/soap_src.txt") else {
        return;
    };
    let out = |f: &str| {
        std::fs::read(kit::file(&format!("soap2_build_from_source/output/{f}")).unwrap()).unwrap()
    };
    let mut m = Machine::new(Config::default());
    let mut cards = condensed.cards;
    cards.extend(source.cards);
    m.load_reader(cards, Wiring::Soap);
    m.set_punch(Wiring::Soap);
    m.console.storage_entry = Word::instruction(70, 1951, 1951);
    m.set_ar(8000);
    let t = std::time::Instant::now();
    let c0 = cpu_ns();
    let r = m.go(u64::MAX);
    let wall = t.elapsed();
    let cpu = c0.zip(cpu_ns()).map(|(a, b)| (b - a) as f64 / 1e9);
    eprintln!(
        "SOAP II self-assembly: {} instructions, {} word times, {:?} wall, {:?} s on CPU",
        r.instructions, r.word_times, wall, cpu
    );
    // no time is asserted (a loaded machine must not fail the suite): the speed is measured by
    // the benchmarks (docs/performance.md)
    check(&expected["steps"][1], &r);
    let deck_out = Deck {
        cards: m.take_punched(),
    };
    assert_eq!(deck_out.to_text().as_bytes(), out("deck_out.dck"));
    let mut print = String::new();
    for line in m.take_print_lines() {
        print.push_str(&line);
        print.push_str("\r\n");
    }
    assert_eq!(print.as_bytes(), out("print.txt"));
}

/// An observer that watches nothing: with it every instruction takes the general step.
struct GeneralStep;

impl machine::Observer for GeneralStep {}

#[test]
fn the_fast_cycle_leaves_the_machine_exactly_as_the_general_step_does() {
    // Every stage run twice, one instruction at a time: unobserved (the fast cycle for almost
    // every instruction) and observed (the general step for every one). After every instruction
    // the two machines, clock and registers included, must be equal, and so must the reports.
    soap2_example1(|m| {
        let mut general = m.clone();
        let mut total = m.go(1);
        assert_eq!(total, general.go_observed(1, u64::MAX, &mut GeneralStep));
        let mut n = 1;
        while total.stop.kind == StopKind::Limit {
            let r = m.resume(1);
            let g = general.resume_observed(1, u64::MAX, &mut GeneralStep);
            assert_eq!(r, g, "instruction {n}");
            assert!(*m == general, "instruction {n}: the machines differ");
            add(&mut total, &r);
            n += 1;
        }
        assert!(*m == general);
        total
    });
}
