//! The inspector on small programs: a traced run equals an untraced one, breakpoints,
//! op-code breakpoints and watchpoints stop where they should, and symbols come from SOAP.

use super::*;
use machine::{Config, StopKind};
use std::sync::{Arc, Mutex};

/// A `Write` whose bytes the test can read afterwards.
#[derive(Clone, Default)]
struct Shared(Arc<Mutex<Vec<u8>>>);

impl Write for Shared {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0.lock().unwrap().extend_from_slice(b);
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Shared {
    fn text(&self) -> String {
        String::from_utf8(self.0.lock().unwrap().clone()).unwrap()
    }
}

/// A loop: 0000 RAU 0100 -> 0001 AUP 0101 -> 0002 STU 0100 -> 0003 NZU 0004 0000 ... stops
/// via 0004 HLT after counting 0100 up from -3 to 0 (three passes and a last one).
fn machine() -> Machine {
    let mut m = Machine::new(Config::default());
    let w = |op, d, i| Word::instruction(op, d, i);
    m.write(0, w(60, 100, 1)); // RAU 0100
    m.write(1, w(10, 101, 2)); // AUP 0101
    m.write(2, w(21, 100, 3)); // STU 0100
    m.write(3, w(44, 5, 4)); // NZU: upper non-zero -> 0005, zero -> 0004
    m.write(4, w(1, 0, 4)); // HLT (programmed stop)
    m.write(5, w(0, 0, 0)); // NOP -> 0000
    m.write(100, Word::from_i64(-3).unwrap());
    m.write(101, Word::from_i64(1).unwrap());
    m.set_ar(0);
    m
}

#[test]
fn a_traced_run_is_the_same_run() {
    let mut plain = machine();
    let r1 = plain.go(1000);
    let mut traced = machine();
    let out = Shared::default();
    let mut ins = Inspector::new(
        Settings::default(),
        Symbols::new(),
        Some(Box::new(out.clone())),
    );
    ins.start_run(&traced);
    let r2 = traced.go_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r1, r2);
    assert_eq!(plain, traced, "the machine state is the same");
    assert_eq!(r1.stop.kind, StopKind::Programmed);
    let text = out.text();
    assert_eq!(text.lines().count() as u64, r1.instructions);
    // the first line: instruction 1, RAU 0100 at 0000, the upper then holding -3
    let first = text.lines().next().unwrap();
    assert!(
        first.contains("  0000  6001000001+  RAU    RAU   0100  0001  0001  0000000003-"),
        "{first}"
    );
    let last = text.lines().last().unwrap();
    assert!(last.contains("STOP   HLT"), "{last}");
    assert!(last.ends_with("stop: programmed"), "{last}");
}

#[test]
fn trace_from_and_count_cut_it_and_jsonl_has_the_fields() {
    let mut m = machine();
    let out = Shared::default();
    let settings = Settings {
        trace_from: 2,
        trace_count: Some(3),
        format: Format::Jsonl,
        ..Settings::default()
    };
    let mut ins = Inspector::new(settings, Symbols::new(), Some(Box::new(out.clone())));
    ins.start_run(&m);
    m.go_observed(1000, u64::MAX, &mut ins);
    let text = out.text();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[0]["n"], 3);
    assert_eq!(lines[0]["ic"], 2);
    assert_eq!(lines[0]["soap"], "STU");
    assert_eq!(lines[0]["d"], 100);
    assert_eq!(lines[2]["n"], 5);
    assert!(lines[0]["clock"].as_u64().unwrap() > 0);
    assert!(lines[0]["drum_wait"].is_u64());
}

#[test]
fn breakpoint_stops_before_the_fetch_and_resume_goes_past_it() {
    let mut m = machine();
    let settings = Settings {
        breaks: vec![2],
        ..Settings::default()
    };
    let mut ins = Inspector::new(settings, Symbols::new(), None);
    ins.start_run(&m);
    let r = m.go_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Break);
    assert_eq!(m.ar(), 2);
    assert_eq!(r.instructions, 2);
    assert_eq!(ins.hit(), Some(&Hit::Break { address: 2 }));
    // resume: past the breakpoint, round the loop, and at it again
    ins.start_run(&m);
    let r = m.resume_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Break);
    assert_eq!(r.instructions, 5, "STU NZU NOP RAU AUP");
    // a stepped run with breakpoints gives the same end as one plain run
    let mut plain = machine();
    let end = plain.go(1000);
    let mut total = 2 + 5;
    loop {
        ins.start_run(&m);
        let r = m.resume_observed(1000, u64::MAX, &mut ins);
        total += r.instructions;
        if r.stop.kind != StopKind::Break {
            break;
        }
    }
    assert_eq!(total, end.instructions);
    assert_eq!(m.clock(), plain.clock(), "the same word times");
}

#[test]
fn op_breakpoint_and_watch() {
    let mut m = machine();
    let settings = Settings {
        break_ops: vec![parse_op("hlt").unwrap()],
        ..Settings::default()
    };
    let mut ins = Inspector::new(settings, Symbols::new(), None);
    ins.start_run(&m);
    let r = m.go_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Break);
    assert_eq!(ins.hit(), Some(&Hit::BreakOp { op: 1, address: 4 }));

    let mut m = machine();
    let settings = Settings {
        watches: vec![100],
        ..Settings::default()
    };
    let mut ins = Inspector::new(settings, Symbols::new(), None);
    ins.start_run(&m);
    let r = m.go_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Break);
    assert_eq!(r.instructions, 3, "stops after the STU");
    assert_eq!(m.ar(), 3);
    let hit = ins.hit().unwrap().clone();
    assert_eq!(
        hit,
        Hit::Watch {
            address: 100,
            old: Word::from_i64(-3),
            new: Word::from_i64(-2),
            by: (2, Word::instruction(21, 100, 3)),
        }
    );
    assert_eq!(
        hit.describe(&Symbols::new()),
        "watch 0100: 0000000003- -> 0000000002- by the instruction at 0002 (STU 0100 0003)"
    );
}

#[test]
fn symbols_from_a_soap_assembly_name_addresses_and_source_lines() {
    let card =
        |l: &str, op: &str, d: &str, i: &str| format!("{:42}{l:<5}{op:<3}{d:<5} {i:<5}\n", "");
    let src = card("start", "rau", "one", "")
        + &card("stx", "stu", "one", "start")
        + &card("one", " 00", " 0000", " 0001");
    let asm = soap::assemble(
        &src,
        &soap::Options {
            file_name: "t.soap".into(),
            ..Default::default()
        },
    );
    assert!(!asm.has_errors(), "{:?}", asm.diagnostics);
    let s = Symbols::from_assembly(&asm);
    let start = s.lookup("start").unwrap();
    assert_eq!(s.name(start), Some("START"));
    let src = s.source(start).unwrap();
    assert_eq!(src.to_string(), "t.soap:1");
    assert!(src.text.contains("START"), "{src:?}");
    assert_eq!(parse_address("start", &s), Ok(start));
    assert_eq!(parse_address("0123", &s), Ok(123));
    assert!(parse_address("nosuch", &s).is_err());
    // the host listing gives the same
    let from_listing = Symbols::from_listing(&asm.listing_text(), "t.lst").unwrap();
    assert_eq!(from_listing.lookup("stx"), s.lookup("stx"));
    assert_eq!(from_listing.source(start).unwrap().to_string(), "t.soap:1");
    assert!(Symbols::from_listing("hello\n", "x.txt").is_err());
}

#[test]
fn the_front_panel_lights_show_the_bi_quinary_codes() {
    let mut m = machine();
    m.go(1); // RAU 0100: the program register holds 60 0100 0001, the upper -3
    let p = panel::render(&m, None, "");
    let lines: Vec<&str> = p.lines().collect();
    assert!(
        lines[0].contains("PROGRAM REGISTER") && lines[0].contains("DISTRIBUTOR"),
        "{p}"
    );
    assert!(lines[1].starts_with("      6 0 0 1 0 0 0 0 0 1 +"), "{p}");
    // the program register's digits 6 0 0 1 0 0 0 0 0 1: bi 5 lit for the 6 only
    let bi5 = lines[2];
    assert!(bi5.starts_with(" bi 5 ● · · · · · · · · ·"), "{p}");
    let bi0 = lines[3];
    assert!(bi0.starts_with("    0 · ● ● ● ● ● ● ● ● ●"), "{p}");
    // quinary 1 lit for the 6 and the two 1s
    let q1 = lines[7];
    assert!(q1.starts_with("    1 ● · · ● · · · · · ●"), "{p}");
    // an invalid digit shows its own pattern: no quinary lamp at all
    let mut bad = machine();
    bad.console.storage_entry = Word::ZERO.with_digit(1, biquinary::Digit::from_code(0b01));
    let p = panel::render(&bad, None, "next 0000");
    assert!(p.contains("STORAGE ENTRY 8000"), "{p}");
    assert!(p.contains("0 0 0 0 0 0 0 0 0 ? +"), "{p}");
    assert!(
        p.contains("switches: programmed STOP   overflow SENSE"),
        "{p}"
    );
    assert!(p.trim_end().ends_with("at: next 0000"), "{p}");
}

#[test]
fn the_stop_key_stops_before_the_next_fetch() {
    let mut m = machine();
    let key = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let mut ins = Inspector::new(Settings::default(), Symbols::new(), None);
    ins.set_stop_key(key.clone());
    ins.start_run(&m);
    let r = m.go_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Break);
    assert_eq!(r.instructions, 0);
    assert_eq!(ins.hit(), Some(&Hit::StopKey { address: 0 }));
    assert!(
        !key.load(std::sync::atomic::Ordering::Relaxed),
        "the key is released"
    );
    ins.start_run(&m);
    let r = m.resume_observed(1000, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Programmed);
}

#[test]
fn the_trace_shows_d_and_i_after_index_tagging() {
    // 653 index register A = 5; RAU 2100 2002 (both addresses tagged A) at 0000: D 0105, I 0007
    let mut m = Machine::new(Config {
        storage_unit: true,
        ..Config::default()
    });
    m.set_index_register(machine::IndexReg::A, 5);
    m.write(0, Word::instruction(60, 2100, 2002));
    m.write(105, Word::from_i64(7).unwrap());
    m.write(7, Word::instruction(1, 0, 7)); // HLT
    m.set_ar(0);
    let out = Shared::default();
    let mut ins = Inspector::new(
        Settings::default(),
        Symbols::new(),
        Some(Box::new(out.clone())),
    );
    ins.start_run(&m);
    let r = m.go_observed(10, u64::MAX, &mut ins);
    assert_eq!(r.stop.kind, StopKind::Programmed);
    let text = out.text();
    let first = text.lines().next().unwrap();
    // the word as stored, then D and I as developed, AR, and the upper holding the 7 read at 0105
    assert!(
        first.contains("  0000  6021002002+  RAU    RAU   0105  0007  0007  0000000007+"),
        "{first}"
    );
    assert!(
        text.lines().nth(1).unwrap().contains("  0007  0100000007+"),
        "{text}"
    );
}
