//! The reader's decks streamed (issue 11, "cards streamed"): a job reads its decks card by card
//! as the machine reads them, and the run is the run with the whole deck in the hopper — the
//! same punched cards, instructions and word times — for decks many pieces long, several decks
//! joined, the end-of-file card and `~raw` cards; a malformed card deep in a deck is still an
//! error before anything runs.

#[path = "../../../benches/workloads/mod.rs"]
mod workloads;

mod common;

use cards::{Card, Deck, Wiring};
use jobs::session::PIECE;
use machine::{Config, Machine};
use std::path::Path;

/// The job: load the copy loop (read a card, move its 8 words to the punch band, punch it),
/// then run it over `decks`.
fn job(decks: &str) -> String {
    format!(
        "[[step]]\nname = \"load\"\nreader = {{ decks = [\"prog.dck\"], wiring = \"8word\" }}\n\
         storage_entry = \"7019519999\"\nstart = 8000\nexpect = {{ stop = \"hopper-empty\" }}\n\n\
         [[step]]\nname = \"copy\"\nreader = {{ decks = [{decks}] }}\n\
         punch = {{ file = \"punched.dck\", wiring = \"8word\" }}\nstart = 0\n\
         expect = {{ stop = \"hopper-empty\" }}\n"
    )
}

/// The same two GOs on a machine given each whole deck at once: (instructions, word times,
/// punched deck text) of the copy.
fn whole(program: &str, decks: &[&[u8]]) -> (u64, u64, String) {
    let mut m = Machine::new(Config::default());
    m.load_reader(
        Deck::parse(program.as_bytes()).unwrap().cards,
        Wiring::EightWord,
    );
    m.console.storage_entry = "7019519999".parse().unwrap();
    m.set_ar(8000);
    m.go(1_000_000);
    let decks: Vec<Deck> = decks.iter().map(|b| Deck::parse(b).unwrap()).collect();
    m.load_reader(cards::join(&decks).cards, Wiring::EightWord);
    m.set_punch(Wiring::EightWord);
    m.set_ar(0);
    let r = m.go(u64::MAX);
    let punched = Deck {
        cards: m.take_punched(),
    };
    (r.instructions, r.word_times, punched.to_text())
}

fn run(dir: &Path) -> Result<jobs::JobReport, Box<jobs::JobFailure>> {
    jobs::run_job(&dir.join("job.toml"), &jobs::RunOptions::default())
}

#[test]
fn a_deck_many_pieces_long_is_read_as_if_whole() {
    let dir = common::scratch("stream-long");
    let program = workloads::load_deck_text(&workloads::card_program());
    std::fs::write(dir.join("prog.dck"), &program).unwrap();
    // 2 pieces and a bit, then a deck with CR LF lines, a `~raw` card, a card starting with
    // `~`, and an end-of-file card with lines after it that are never read; then a third deck
    let n = 2 * PIECE + 7;
    let long = workloads::card_deck_text(n);
    let raw = format!("~raw{}", "0001".repeat(80));
    let second = format!("1234567890\r\n{raw}\r\n~5\n~\nnot read\n~raw9\n");
    let third = "42\n";
    for (name, text) in [
        ("long.dck", long.as_str()),
        ("second.dck", second.as_str()),
        ("third.dck", third),
    ] {
        std::fs::write(dir.join(name), text).unwrap();
    }
    std::fs::write(
        dir.join("job.toml"),
        job("\"long.dck\", \"second.dck\", \"third.dck\""),
    )
    .unwrap();
    let report = run(&dir).unwrap_or_else(|f| panic!("{}", f.error));
    let copy = &report.steps[1];
    let (instructions, word_times, punched) = whole(
        &program,
        &[long.as_bytes(), second.as_bytes(), third.as_bytes()],
    );
    assert_eq!(
        (copy.instructions, copy.word_times),
        (instructions, word_times)
    );
    let on_file = std::fs::read_to_string(dir.join("punched.dck")).unwrap();
    assert_eq!(on_file, punched);
    // every card read was punched (8WORD: columns 1-80 as digits; the `~raw` and `~5` cards
    // read as what their columns hold)
    assert_eq!(on_file.lines().count() as u64, n + 4);
    assert_eq!(
        on_file.lines().next(),
        long.lines().next(),
        "the first card"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_card_deep_in_a_deck_stops_the_job_before_anything_runs() {
    let dir = common::scratch("stream-bad");
    let program = workloads::load_deck_text(&workloads::card_program());
    std::fs::write(dir.join("prog.dck"), &program).unwrap();
    let mut text = workloads::card_deck_text(3 * PIECE);
    text.push_str("~raw00009\n");
    std::fs::write(dir.join("cards.dck"), &text).unwrap();
    std::fs::write(dir.join("job.toml"), job("\"cards.dck\"")).unwrap();
    let failure = run(&dir).unwrap_err();
    let line = 3 * PIECE + 1;
    let e = failure.error.to_string();
    assert!(
        e.starts_with(&format!("{}:{line}:9: ", dir.join("cards.dck").display())),
        "{e}"
    );
    assert!(failure.report.steps.is_empty(), "nothing ran");
    assert!(!dir.join("punched.dck").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_column_binary_deck_is_streamed_too() {
    let dir = common::scratch("stream-binary");
    let program = workloads::load_deck_text(&workloads::card_program());
    std::fs::write(dir.join("prog.dck"), &program).unwrap();
    let cards: Vec<Card> = (0..3)
        .map(|k| Card::from_text(&format!("{:080}", 11 * k + 1)))
        .collect();
    let binary = Deck { cards }.to_column_binary();
    std::fs::write(dir.join("cards.cbn"), &binary).unwrap();
    std::fs::write(dir.join("job.toml"), job("\"cards.cbn\"")).unwrap();
    let report = run(&dir).unwrap_or_else(|f| panic!("{}", f.error));
    let (instructions, _, punched) = whole(&program, &[&binary]);
    assert_eq!(report.steps[1].instructions, instructions);
    assert_eq!(
        std::fs::read_to_string(dir.join("punched.dck")).unwrap(),
        punched
    );
    let _ = std::fs::remove_dir_all(&dir);
}
