//! The decks of both placements run on the emulator (`machine`), measured in simulated word
//! times: the better optimizer's deck must punch the same cards as SOAP II's and must not take
//! more word times. Programs: the kit example (`soap_example_1_src.txt`, run from 1000 as
//! `run_soap.ini` does), SOAP II itself (`soap_src.txt`, assembled by each placement, loaded
//! and then assembling the kit example) and a small table-summing loop.
//!
//! The figures are printed (`cargo test --test soap_optimizer_emulator -- --nocapture`; it lives in the root package
//! because the assembler itself never depends on the emulator) and quoted in
//! docs/soap.md §5 and docs/performance.md ("SOAP assembler").

use biquinary::Word;
use cards::{Card, Deck, Wiring};
use machine::{Config, Machine, RunReport, StopKind};
use soap::{assemble, Assembly, Optimizer, Options};

fn kit_text(rel: &str) -> Option<String> {
    Some(String::from_utf8_lossy(&std::fs::read(kit::file(rel)?).unwrap()).into_owned())
}

fn assembled(src: &str, optimizer: Optimizer) -> Assembly {
    let a = assemble(
        src,
        &Options {
            optimizer,
            ..Default::default()
        },
    );
    assert!(a.halt.is_none(), "{:?}", a.halt);
    a
}

fn cards_of(text: &str) -> Vec<Card> {
    Deck::parse(text.as_bytes()).unwrap().cards
}

/// Loads a 1-word-per-card deck with 8WORD from the console's 70 1951 9999 at AR 8000, as
/// `run_soap.ini` does; returns the machine after the load stop.
fn load(cards: Vec<Card>) -> (Machine, RunReport) {
    let mut m = Machine::new(Config::default());
    m.load_reader(cards, Wiring::EightWord);
    m.set_punch(Wiring::EightWord);
    m.console.storage_entry = Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
    let r = m.go(u64::MAX);
    (m, r)
}

/// Punched deck text, print lines and the run report of running a deck from `start`.
fn run(deck: &Assembly, start: u16, limit: u64) -> (String, Vec<String>, RunReport) {
    let (mut m, r) = load(cards_of(&deck.deck_text()));
    assert_eq!(r.stop.kind, StopKind::HopperEmpty, "{}", r.stop);
    m.set_ar(start);
    let r = m.go(limit);
    let punched = Deck {
        cards: m.take_punched(),
    };
    (punched.to_text(), m.take_print_lines(), r)
}

fn report(what: &str, soap: &RunReport, better: &RunReport, la: i64, lb: i64) {
    let pct = 100.0 * (better.word_times as f64 - soap.word_times as f64) / soap.word_times as f64;
    println!(
        "{what}: SOAP II placement {} word times ({} instructions, static loss {la}), better {} word times ({} instructions, static loss {lb}), {pct:+.2} %",
        soap.word_times, soap.instructions, better.word_times, better.instructions
    );
}

#[test]
fn kit_example_better_deck_punches_the_same_in_no_more_word_times() {
    let Some(src) = kit_text("soap2_example1/input/soap/soap_example_1_src.txt") else {
        return;
    };
    let expected = kit_text("soap2_example1/output/deck_out_run.dck").unwrap();
    let (a, b) = (
        assembled(&src, Optimizer::Soap),
        assembled(&src, Optimizer::Better),
    );
    let (pa, _, ra) = run(&a, 1000, 10_000_000);
    let (pb, _, rb) = run(&b, 1000, 10_000_000);
    report(
        "kit example",
        &ra,
        &rb,
        a.lost_word_times(),
        b.lost_word_times(),
    );
    assert_eq!(pa, expected, "SOAP II placement run differs from SIMH's");
    assert_eq!(pb, pa, "better placement punches different cards");
    assert_eq!(rb.stop.kind, ra.stop.kind);
    assert!(rb.word_times <= ra.word_times);
}

/// A loop summing a 20-word table (t0001..t0020 hold 1, 4, ..., 58) from the end, modifying the
/// D address of its `aup` (LDD first: SIMH's SDA changes the distributor's digits 8-5, MACHINE.md
/// §2.5); the counter, the sum and the constants are each used several times.
/// (A blank I goes to the next card only when that card's L is blank, so labelled cards are
/// named in the I of the card before them.)
fn table_sum() -> String {
    let card = |l: &str, op: &str, d: &str, i: &str| format!("{:42}{l:5}{op:3}{d:5} {i:5}", "");
    let mut lines = vec![
        card("", "blr", " 1951", " 1960"),
        card("", "reg", "t0100", " 0119"),
        card("", "reg", "p0027", " 0036"),
        card("", "syn", "start", " 1000"),
        card("start", "rau", "zero", ""),
        card("", "stu", "sum", ""),
        card("", "rau", "n", "loop"),
        card("loop", "stu", "k", ""),
        card("", "ral", "k", ""),
        card("", "alo", "base", ""),
        card("", "ldd", "get", ""),
        card("", "sda", "get", ""),
        card("", "rau", "sum", "get"),
        card("get", "aup", " 0000", ""),
        card("", "stu", "sum", ""),
        card("", "rau", "k", ""),
        card("", "sup", "one", ""),
        card("", "nzu", "loop", "done"),
        card("done", "rau", "sum", ""),
        card("", "stu", "p0001", ""),
        card("", "pch", "p0001", "stop"),
        card("stop", "hlt", " 0000", " 9999"),
        card("zero", " 00", " 0000", " 0000"),
        card("one", " 00", " 0001", " 0000"),
        card("n", " 00", " 0020", " 0000"),
        card("base", " 00", " 0099", " 0000"),
    ];
    for k in 0..20 {
        lines.push(card(
            &format!("t{:04}", k + 1),
            " 00",
            " 0000",
            &format!(" {:04}", 3 * k + 1),
        ));
    }
    let mut s = lines.join("\n");
    s.push('\n');
    s
}

#[test]
fn table_sum_better_deck_punches_the_same_in_no_more_word_times() {
    let src = table_sum();
    let (a, b) = (
        assembled(&src, Optimizer::Soap),
        assembled(&src, Optimizer::Better),
    );
    let (pa, _, ra) = run(&a, 1000, 10_000_000);
    let (pb, _, rb) = run(&b, 1000, 10_000_000);
    report(
        "table sum",
        &ra,
        &rb,
        a.lost_word_times(),
        b.lost_word_times(),
    );
    assert_eq!(ra.stop.kind, StopKind::Programmed, "{}", ra.stop);
    // sum of 1, 4, ..., 58 = 590 in word 1 of the punched 8WORD card
    assert!(pa.starts_with("0000000590"), "{pa}");
    assert_eq!(pb, pa);
    assert!(rb.word_times <= ra.word_times);
}

/// SOAP II assembled by each placement (availability cards dropped, the kit's final stop card
/// appended, as soapII.dck is made), loaded, then assembling the kit example.
#[test]
fn soap_ii_assembled_by_the_better_optimizer_assembles_the_same_in_fewer_word_times() {
    let Some(src) = kit_text("soap2_build_from_source/input/soap/soap_src.txt") else {
        return;
    };
    let kit_soap = cards_of(&kit_text("soap2_example1/input/soap/soapII.dck").unwrap());
    let stop_card = *kit_soap.last().unwrap();
    let example = cards_of(&kit_text("soap2_example1/input/soap/soap_example_1_src.txt").unwrap());
    let expected = kit_text("soap2_example1/output/deck_out.dck").unwrap();
    let assemble_example = |asm: &Assembly| {
        let deck = Deck {
            cards: cards_of(&asm.deck_text()),
        };
        let (mut cards, _) = cards::split_pat(&deck);
        cards.cards.push(stop_card);
        let (mut m, r) = load(cards.cards);
        assert!(r.stop.to_string().contains("IC: 01951"), "{}", r.stop);
        m.load_reader(example.clone(), Wiring::Soap);
        m.set_punch(Wiring::Soap);
        m.set_ar(1000);
        let r = m.go(100_000_000);
        let out = Deck {
            cards: m.take_punched(),
        };
        (out.to_text(), r)
    };
    let (a, b) = (
        assembled(&src, Optimizer::Soap),
        assembled(&src, Optimizer::Better),
    );
    {
        let (mut m, _) = load(kit_soap.clone());
        m.load_reader(example.clone(), Wiring::Soap);
        m.set_punch(Wiring::Soap);
        m.set_ar(1000);
        let r = m.go(100_000_000);
        // the kit's soapII.dck differs from SOAP II's self-assembly in cards 564-589
        println!(
            "the kit's soapII.dck assembling the kit example: {} word times",
            r.word_times
        );
    }
    let (oa, ra) = assemble_example(&a);
    let (ob, rb) = assemble_example(&b);
    report(
        "SOAP II assembling the kit example",
        &ra,
        &rb,
        a.lost_word_times(),
        b.lost_word_times(),
    );
    assert_eq!(oa, expected);
    assert_eq!(
        ob, expected,
        "SOAP II assembled by the better optimizer punches differently"
    );
    assert!(rb.word_times < ra.word_times);
}
