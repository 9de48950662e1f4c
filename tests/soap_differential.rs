//! Differential test of the host SOAP II assembler (`soap::assemble`) against the real SOAP II
//! deck (`soap2_example1/input/soap/soapII.dck`) running on the emulator, as the kit's
//! `run_soap.ini` runs it on SIMH: hundreds of generated sources (tests/support/soapgen.rs) must
//! give the same punched deck, the same 407 print lines and the same final stop (the "I/O Error"
//! of the read after the last card, or the programmed stops 0111 / 0222). A second test presses
//! GO after each programmed stop on the emulator and compares with
//! `Options::continue_after_halt`.
//!
//! `SOAP_DIFF_SEEDS=n` changes the number of seeds (default 250), `SOAP_DIFF_FIRST=k` the first
//! seed, `SOAP_DIFF_TIMING=1` runs the emulator with drum timing on; a failure prints the seed,
//! the source and the first differing line.

#[path = "support/soapgen.rs"]
mod soapgen;

use biquinary::Word;
use cards::{Deck, Wiring};
use machine::{Config, Machine, StopKind};

/// Instructions allowed for one assembly (SOAP II takes about 100 per card; a PAT about 5000).
const LIMIT: u64 = 20_000_000;

/// The host's `simh_end` for stops it does not model.
const UNDEFINED: &str = "<no defined SIMH stop>";

/// What one assembly gives: the punched deck file, the print file and the end of the run.
#[derive(Debug, PartialEq, Eq)]
struct Outcome {
    deck: String,
    print: String,
    end: String,
}

/// A 2K machine with SOAP II loaded by 8WORD from 70 1951 9999 at AR 8000 (stops at 1951).
fn soap_machine(timing: bool) -> Option<Machine> {
    let p = kit::file("soap2_example1/input/soap/soapII.dck")?;
    let deck = Deck::parse(&std::fs::read(p).unwrap()).unwrap();
    let mut m = Machine::new(Config {
        timing,
        ..Config::default()
    });
    m.load_reader(deck.cards, Wiring::EightWord);
    m.console.storage_entry = Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
    let r = m.go(u64::MAX);
    assert_eq!(r.stop.kind, StopKind::Programmed, "{}", r.stop);
    assert!(r.stop.to_string().contains("IC: 01951"), "{}", r.stop);
    Some(m)
}

/// SOAP II on the emulator: SOAP wiring reader with the source, SOAP punch, start at 1000.
fn on_emulator(loaded: &Machine, source: &str) -> Outcome {
    run_soap(loaded, source, false)
}

/// As [`on_emulator`], the operator pressing GO after each programmed stop 0111 / 0222 (the
/// outcome's `end` lists every stop, `; `-separated).
fn on_emulator_continuing(loaded: &Machine, source: &str) -> Outcome {
    run_soap(loaded, source, true)
}

fn run_soap(loaded: &Machine, source: &str, continuing: bool) -> Outcome {
    let mut m = loaded.clone();
    let deck = Deck::parse_for_reader(source.as_bytes()).unwrap();
    m.load_reader(deck.cards, Wiring::Soap);
    m.set_punch(Wiring::Soap);
    m.set_ar(1000);
    let mut ends = Vec::new();
    loop {
        let r = m.go(LIMIT);
        ends.push(r.stop.to_string());
        let code = r.stop.ar;
        let soap_halt = r.stop.kind == StopKind::Programmed && (code == 111 || code == 222);
        if !continuing || !soap_halt || ends.len() > 50 {
            break;
        }
    }
    let deck = Deck {
        cards: m.take_punched(),
    };
    let mut print = String::new();
    for l in m.take_print_lines() {
        print.push_str(&l);
        print.push_str("\r\n");
    }
    Outcome {
        deck: deck.to_text(),
        print,
        end: ends.join("; "),
    }
}

fn on_host(source: &str) -> (Outcome, soap::Assembly) {
    on_host_with(source, false)
}

fn on_host_with(source: &str, continuing: bool) -> (Outcome, soap::Assembly) {
    let asm = soap::assemble(
        source,
        &soap::Options {
            continue_after_halt: continuing,
            ..Default::default()
        },
    );
    let mut ends: Vec<String> = asm
        .stops
        .iter()
        .filter_map(|h| h.kind.simh_stop().map(str::to_string))
        .collect();
    ends.push(asm.simh_end.clone().unwrap_or_else(|| UNDEFINED.into()));
    let out = Outcome {
        deck: asm.deck_text(),
        print: asm.print_text(),
        end: ends.join("; "),
    };
    (out, asm)
}

/// The first differing line of two texts, for the failure message.
fn first_difference(ours: &str, theirs: &str) -> String {
    let (o, t): (Vec<&str>, Vec<&str>) = (ours.lines().collect(), theirs.lines().collect());
    let n = o
        .iter()
        .zip(&t)
        .position(|(a, b)| a != b)
        .unwrap_or(o.len().min(t.len()));
    let at = |v: &Vec<&str>| v.get(n).map_or("<end>".to_string(), |l| format!("{l:?}"));
    format!(
        "line {} (host {} lines, SOAP II {} lines)\n  host:    {}\n  SOAP II: {}",
        n + 1,
        o.len(),
        t.len(),
        at(&o),
        at(&t)
    )
}

/// Compares the outputs; the final stop too unless the host says SOAP II stops in a way it does
/// not model (`simh_end` is `None`: garbage op codes, damaged timing words, ...).
fn compare(seed: u64, source: &str, host: &Outcome, soap2: &Outcome) -> Result<(), String> {
    let what = if host.deck != soap2.deck {
        format!(
            "punched deck: {}",
            first_difference(&host.deck, &soap2.deck)
        )
    } else if host.print != soap2.print {
        format!("print: {}", first_difference(&host.print, &soap2.print))
    } else if host.end != soap2.end && !host.end.ends_with(UNDEFINED) {
        format!("final stop: host {:?}, SOAP II {:?}", host.end, soap2.end)
    } else {
        return Ok(());
    };
    Err(format!(
        "seed {seed}: {what}\n  final stops: host {:?}, SOAP II {:?}\n--- source (seed {seed}) ---\n{source}--- end of source ---",
        host.end, soap2.end
    ))
}

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn generated_sources_assemble_like_soap_ii_on_the_emulator() {
    kit::require!("soap2_example1/input/soap/soapII.dck");
    // SOAP II's results do not depend on drum timing; SIMH FAST mode is quicker to emulate
    // (SOAP_DIFF_TIMING=1 turns drum timing on).
    let Some(loaded) = soap_machine(env("SOAP_DIFF_TIMING", 0) == 1) else {
        return;
    };
    let seeds = env("SOAP_DIFF_SEEDS", 250);
    let first = env("SOAP_DIFF_FIRST", 0);
    let t = std::time::Instant::now();
    let (mut halts_111, mut halts_222, mut undefined, mut cards) = (0, 0, 0, 0usize);
    for seed in first..first + seeds {
        let source = soapgen::generate(seed);
        let (host, asm) = on_host(&source);
        let soap2 = on_emulator(&loaded, &source);
        if let Err(e) = compare(seed, &source, &host, &soap2) {
            panic!("{e}");
        }
        match asm.halt.as_ref().map(|h| h.kind.stop_code()) {
            Some(Some(111)) => halts_111 += 1,
            Some(Some(222)) => halts_222 += 1,
            Some(_) if asm.simh_end.is_none() => undefined += 1,
            _ => {}
        }
        cards += source.lines().count();
    }
    eprintln!(
        "{seeds} generated sources ({cards} cards; {halts_111} end at stop 0111, {halts_222} at 0222, {undefined} in a stop the host does not model) identical in {:?}",
        t.elapsed()
    );
    if seeds >= 200 {
        assert!(halts_111 > 0, "no generated source reached stop 0111");
        assert!(halts_222 > 0, "no generated source reached stop 0222");
    }
}

#[test]
fn timing_does_not_change_soap_iis_output() {
    let Some(fast) = soap_machine(false) else {
        return;
    };
    let Some(real) = soap_machine(true) else {
        return;
    };
    for seed in [1, 2, 3] {
        let source = soapgen::generate(seed);
        assert_eq!(
            on_emulator(&fast, &source),
            on_emulator(&real, &source),
            "seed {seed}"
        );
    }
}

/// The operator presses GO after the programmed stops (SOAP.md §13): the symbol-table and
/// drum-filling families, assembled to the end with `Options::continue_after_halt`.
#[test]
fn continuing_after_stops_0111_and_0222_matches_soap_ii() {
    let Some(loaded) = soap_machine(false) else {
        return;
    };
    let seeds = env("SOAP_DIFF_SEEDS", 250);
    let first = env("SOAP_DIFF_FIRST", 0);
    let mut continued = 0;
    let t = std::time::Instant::now();
    for seed in (first..first + seeds).filter(|s| s % 10 == 3 || s % 10 == 7) {
        let source = soapgen::generate(seed);
        let (host, asm) = on_host_with(&source, true);
        let soap2 = on_emulator_continuing(&loaded, &source);
        if let Err(e) = compare(seed, &source, &host, &soap2) {
            panic!("continuing after the stops: {e}");
        }
        continued += asm.stops.len();
    }
    eprintln!(
        "continuing: {continued} stops continued from, outputs identical in {:?}",
        t.elapsed()
    );
    assert!(seeds < 200 || continued > 0, "no stop was continued from");
}
