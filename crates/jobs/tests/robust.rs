//! Bad job files never panic: arbitrary bytes, and random mixtures of plausible job lines (run
//! with a small instruction limit), give a report or a `JobError`, nothing else.

use proptest::prelude::*;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

fn scratch() -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let d = std::env::temp_dir().join(format!(
        "jobs-robust-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(text: &[u8]) {
    let dir = scratch();
    std::fs::write(dir.join("a.dck"), "6I19541953 0001 24000080000000000001\n").unwrap();
    std::fs::write(dir.join("bad.dck"), "~raw9\n").unwrap();
    let job = dir.join("job.toml");
    std::fs::write(&job, text).unwrap();
    let options = jobs::RunOptions {
        out_dir: Some(dir.join("out")),
        max_instructions: 20_000,
        ..Default::default()
    };
    match jobs::run_job(&job, &options) {
        Ok(r) => assert!(r.steps.len() <= 64),
        Err(f) => assert!(!f.error.to_string().is_empty()),
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

const LINES: &[&str] = &[
    "[machine]",
    "drum = 2000",
    "drum = 4000",
    "drum = 7",
    "options = [\"653\"]",
    "options = [\"tle\", \"x\"]",
    "[[step]]",
    "name = \"s\"",
    "reader = { decks = [\"a.dck\"], wiring = \"8word\" }",
    "reader = { decks = [\"a.dck\", \"bad.dck\"] }",
    "reader = { decks = [\"p.dck\"], wiring = \"soap\" }",
    "reader = { wiring = \"nine\" }",
    "punch = { file = \"p.dck\", wiring = \"8word\", print = true }",
    "punch = { wiring = \"soap\" }",
    "printer = \"print.txt\"",
    "detach = [\"punch\", \"reader\", \"printer\"]",
    "storage_entry = \"7019519999\"",
    "storage_entry = \"0000008000\"",
    "storage_entry = \"-0\"",
    "storage_entry = \"71 0027 8000\"",
    "upper = \"-1\"",
    "distributor = 5",
    "start = 8000",
    "start = 0",
    "start = 99999",
    "go = true",
    "expect = { stop = \"hopper-empty\" }",
    "expect = { stop = \"limit\", ar = 8000 }",
    "deck = { join = [\"a.dck\", \"p.dck\"], into = \"j.dck\" }",
    "deck = { split = \"j.dck\", last = 1, into = [\"x.dck\", \"y.dck\"] }",
    "deck = { split = \"a.dck\", by = \"pat\", into = [\"x.dck\"] }",
    "[paths]",
    "kit = \"nowhere\"",
    "= broken",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..200)) {
        run(&bytes);
    }

    #[test]
    fn plausible_jobs_never_panic(picks in proptest::collection::vec(0..LINES.len(), 0..24)) {
        let text: String = picks.iter().map(|&i| format!("{}\n", LINES[i])).collect();
        run(text.as_bytes());
    }
}
