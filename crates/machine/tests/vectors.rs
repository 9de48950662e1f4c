//! The 116 instruction vectors recorded with Open SIMH (`../shared/decks/instruction_vectors`):
//! each test block of `vectors.ini` is replayed on the emulator by a tiny interpreter of the SIMH
//! commands it uses (`reset cpu`, `set cpu …`, `d …`, `go`), and the results are compared with
//! `vectors.json`: the stop message (SIMH's exact text), AR, the accumulator halves, the
//! distributor, OV, the memory words examined, and the word times of every GO.
//!
//! Deliberate deviations (the 653's correct FSB where SIMH has its exchange-order bug,
//! MACHINE.md §2.8 / docs/machine.md) are listed in [`DEVIATIONS`] with the value we assert.

use biquinary::Word;
use machine::{Config, DrumSize, Machine, RunReport};
use serde_json::Value;
use std::collections::BTreeMap;

/// (vector name, register or memory key, our value). SIMH's value is printed for the record.
const DEVIATIONS: &[(&str, &str, &str)] = &[
    // 2.0 − 0.1 = 1.9 (SIMH: −1.9)
    (
        "FSB 2.0-0.1 (SIMH sign bug when acc exp larger)",
        "ACCUP",
        "1900000051+",
    ),
    // 2.0e10 − 0.1: the operand vanishes in the alignment, the result is the accumulator (SIMH: −a)
    ("FSB exp diff >8 (acc larger)", "ACCUP", "2000000060+"),
];

struct Block {
    name: String,
    lines: Vec<String>,
}

fn blocks(ini: &str) -> Vec<Block> {
    let mut out: Vec<Block> = Vec::new();
    for line in ini.lines() {
        let line = line.trim();
        if let Some(rest) = line.strip_prefix("echo ===TEST ") {
            let name = rest.split_once(' ').map_or("", |(_, n)| n).to_string();
            out.push(Block {
                name,
                lines: Vec::new(),
            });
        } else if let Some(b) = out.last_mut() {
            b.lines.push(line.to_string());
        }
    }
    out
}

fn word(s: &str) -> Word {
    s.parse()
        .unwrap_or_else(|e| panic!("bad word {s:?} in vectors.ini: {e}"))
}

/// Run one block; returns the machine and the reports of its GOs.
fn replay(block: &Block) -> (Machine, Vec<RunReport>) {
    let mut config = Config {
        drum: DrumSize::K2,
        storage_unit: false,
        table_lookup_equal: false,
        timing: true,
        ..Config::default()
    };
    let mut m = Machine::new(config);
    let mut reports = Vec::new();
    for line in &block.lines {
        let parts: Vec<&str> = line.split_whitespace().collect();
        match parts.as_slice() {
            ["reset", "cpu"] => m.reset(),
            ["set", "cpu", opt] => {
                match *opt {
                    "1k" => config.drum = DrumSize::K1,
                    "2k" => config.drum = DrumSize::K2,
                    "4k" => config.drum = DrumSize::K4,
                    "storageunit" => config.storage_unit = true,
                    "nostorageunit" => config.storage_unit = false,
                    other => panic!("unknown option {other}"),
                }
                m.set_config(config);
            }
            ["d", "ar", v] => m.set_ar(v.parse().unwrap()),
            ["d", "accup", v] => assert!(m.set_upper(word(v))),
            ["d", "acclo", v] => assert!(m.set_lower(word(v))),
            ["d", "dist", v] => assert!(m.set_distributor(word(v))),
            ["d", "ov", v] => m.set_overflow(*v == "1"),
            ["d", range, v] => {
                let (a, b) = match range.split_once('-') {
                    Some((a, b)) => (a.parse::<u16>().unwrap(), b.parse::<u16>().unwrap()),
                    None => (range.parse().unwrap(), range.parse().unwrap()),
                };
                for addr in a..=b {
                    assert!(m.write(addr, word(v)), "deposit to {addr}");
                }
            }
            ["go"] => reports.push(m.go(1_000_000)),
            ["show", "time"] | ["ex", ..] | ["exit"] | [] => {}
            other => panic!("unhandled SIMH command {other:?}"),
        }
    }
    (m, reports)
}

fn register(m: &Machine, key: &str) -> String {
    match key {
        "ACCUP" => m.upper().to_string(),
        "ACCLO" => m.lower().to_string(),
        "DIST" => m.distributor().to_string(),
        "OV" => (m.overflow() as u8).to_string(),
        "AR" => format!("{:05}", m.ar()),
        k if k.starts_with("mem") => m
            .read(k[3..].parse().unwrap())
            .map(|w| w.to_string())
            .unwrap_or_else(|| "<none>".into()),
        other => panic!("unknown result key {other}"),
    }
}

#[test]
fn all_116_instruction_vectors() {
    let ini_path = kit::require!("instruction_vectors/vectors.ini");
    let json_path = kit::require!("instruction_vectors/vectors.json");
    let ini = std::fs::read_to_string(ini_path).unwrap();
    let vectors: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(json_path).unwrap()).unwrap();
    let blocks = blocks(&ini);
    assert_eq!(blocks.len(), 116);
    assert_eq!(vectors.len(), 116);
    let deviations: BTreeMap<(&str, &str), &str> =
        DEVIATIONS.iter().map(|&(n, k, v)| ((n, k), v)).collect();
    let mut failures = Vec::new();
    let mut deviations_used = 0;
    let mut previous_end = 0u64;
    for (i, (block, v)) in blocks.iter().zip(&vectors).enumerate() {
        let name = v["name"].as_str().unwrap();
        assert_eq!(block.name, name, "block {i}");
        let (m, reports) = replay(block);
        let result = v["result"].as_object().unwrap();
        let times: Vec<u64> = v["times"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t.as_u64().unwrap())
            .collect();
        let mut fail = |what: String| failures.push(format!("#{i} {name}: {what}"));
        let last = reports.last().expect("every vector has a GO");
        if let Some(pre) = result.get("prestop").and_then(Value::as_str) {
            let first = &reports[0];
            if first.stop.to_string() != pre {
                fail(format!("pre stop {} != {pre}", first.stop));
            }
            let pre_wt = times[0] - previous_end;
            if first.word_times != pre_wt {
                fail(format!(
                    "pre GO word times {} != {pre_wt}",
                    first.word_times
                ));
            }
        }
        previous_end = *times.last().unwrap();
        let stop = result["stop"].as_str().unwrap();
        if last.stop.to_string() != stop {
            fail(format!("stop {} != {stop}", last.stop));
        }
        let wt = v["wordtimes_this_go"].as_u64().unwrap();
        if last.word_times != wt {
            fail(format!("word times {} != {wt}", last.word_times));
        }
        for (key, expect) in result {
            if key == "stop" || key == "prestop" {
                continue;
            }
            let expect = expect.as_str().unwrap();
            let got = register(&m, key);
            let want = match deviations.get(&(name, key.as_str())) {
                Some(ours) => {
                    deviations_used += 1;
                    eprintln!("deviation #{i} {name}: {key} = {ours} (SIMH: {expect})");
                    *ours
                }
                None => expect,
            };
            if got != want {
                fail(format!("{key} = {got}, expected {want}"));
            }
        }
    }
    assert_eq!(
        deviations_used,
        DEVIATIONS.len(),
        "every deviation is exercised"
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
