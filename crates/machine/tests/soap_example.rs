//! SOAP II loading and assembling its example, and running the result, exactly as the kit's
//! `run_soap.ini` does in SIMH (`../shared/decks/soap2_example1`): per stage, the stop, the
//! instruction count and the word times must equal SIMH's (`expected_steps.json`), and the punched
//! decks and the print file must be byte-identical to SIMH's output files.

use biquinary::Word;
use cards::{Deck, Wiring};
use machine::{Config, Machine, RunReport, StopKind};
use serde_json::Value;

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

#[test]
fn soap2_example1_stages_match_simh() {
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
    let r = m.go(u64::MAX);
    check(&steps[0], &r);
    // 2: assemble
    m.load_reader(source.cards, Wiring::Soap);
    m.set_punch(Wiring::Soap);
    m.set_ar(1000);
    let r = m.go(u64::MAX);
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
    let r = m.go(u64::MAX);
    check(&steps[2], &r);
    // 4: run it
    m.set_ar(1000);
    let r = m.go(u64::MAX);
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
    // the acceptance figure is 0.1 s wall on an idle machine; CPU time is what can be checked
    // reliably on a shared one
    if let Some(cpu) = cpu {
        assert!(cpu < 0.1, "SOAP II self-assembly took {cpu} s of CPU time");
    }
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
