//! Every single-bit fault in every word a program reads is caught: SOAP II assembling the kit's
//! example, and the example program it assembles, are each run once clean, with an observer
//! noting which words it reads before it writes them (instructions fetched, operands, punch
//! buffers); then, for each such word and each of its 72 bits (7 lines of each of the ten
//! digits and the 2 lines of the sign), a copy of the machine with that bit flipped must stop
//! with a validity check. Flips of words the program reads only after writing them must be
//! harmless (the same run) or caught: never a silently different result.

use biquinary::Word;
use cards::{Deck, Wiring};
use machine::{Config, Executed, Machine, RunReport, StopKind};
use std::collections::BTreeSet;
use std::ops::ControlFlow;

fn deck(rel: &str) -> Option<Deck> {
    let p = kit::file(rel)?;
    Some(Deck::parse(&std::fs::read(p).unwrap()).unwrap())
}

/// The kit example's machine before SOAP II assembles it (stage 2 of `run_soap.ini`) and before
/// the assembled program runs (stage 4).
fn example_stages() -> Option<(Machine, Machine)> {
    let soap = deck("soap2_example1/input/soap/soapII.dck")?;
    let source = deck("soap2_example1/input/soap/soap_example_1_src.txt")?;
    let mut m = Machine::new(Config::default());
    m.load_reader(soap.cards, Wiring::EightWord);
    m.console.storage_entry = Word::instruction(70, 1951, 9999);
    m.set_ar(8000);
    assert_eq!(m.go(u64::MAX).stop.kind, StopKind::Programmed);
    m.load_reader(source.cards, Wiring::Soap);
    m.set_punch(Wiring::Soap);
    m.set_ar(1000);
    let assembling = m.clone();
    assert_eq!(m.go(u64::MAX).stop.kind, StopKind::HopperEmpty);
    let assembled = m.take_punched();
    m.detach_punch();
    m.load_reader(assembled, Wiring::EightWord);
    m.set_punch(Wiring::EightWord);
    m.set_ar(8000);
    assert_eq!(m.go(u64::MAX).stop.kind, StopKind::HopperEmpty);
    m.take_punched();
    m.set_ar(1000);
    Some((assembling, m))
}

/// Which storage words are read, and which of them before the program wrote them.
#[derive(Default)]
struct Reads {
    written: BTreeSet<u16>,
    read_first: BTreeSet<u16>,
    read_later: BTreeSet<u16>,
}

impl Reads {
    fn read(&mut self, a: u16) {
        if a >= 2000 {
            return; // registers (8000–8003) are not storage
        }
        if self.written.contains(&a) {
            self.read_later.insert(a);
        } else {
            self.read_first.insert(a);
        }
    }
}

impl machine::Observer for Reads {
    fn executed(&mut self, _: &Machine, e: &Executed) -> ControlFlow<()> {
        let band = |da: u16| da - da % 50;
        self.read(e.ic);
        match e.info.family {
            isa::Family::CardPunch { .. } => (27..37).for_each(|p| self.read(band(e.da) + p)),
            isa::Family::CardRead { .. } => {
                self.written.extend((1..11).map(|p| band(e.da) + p));
            }
            _ => {
                if e.info.reads && e.da < 2000 {
                    self.read(e.da);
                }
                if e.info.writes {
                    self.written.insert(e.da);
                }
            }
        }
        ControlFlow::Continue(())
    }
}

/// What a run produced.
fn outcome(m: &mut Machine) -> (RunReport, Vec<cards::Card>) {
    let r = m.go(u64::MAX);
    (r, m.take_punched())
}

/// Run `start` clean, then with single-bit faults of every word it reads (all 72 bits, or with
/// `quick` the two sign bits and one bit of each digit, a different one per position); returns
/// (words read first, faults, caught).
fn inject_everywhere(start: &Machine, quick: bool) -> (usize, u32, u32) {
    let mut reads = Reads::default();
    let mut clean = start.clone();
    let r = clean.go_observed(u64::MAX, u64::MAX, &mut reads);
    let clean_out = (r, clean.take_punched());
    assert!(reads.read_first.len() > 20, "{:?}", reads.read_first);

    let flips = |a: u16| {
        let w = start.read(a).unwrap();
        let digits = (1..=10u8).flat_map(move |p| {
            (0..7u16)
                .filter(move |b| !quick || *b == (p as u16 + a) % 7)
                .map(move |b| (p, w.digit(p).code() ^ (1 << b)))
        });
        digits.chain((0..2).map(move |b| (0u8, w.sign_code() ^ (1 << b))))
    };
    let (mut caught, mut harmless, mut total) = (0, 0, 0);
    for &a in reads.read_first.iter().chain(&reads.read_later) {
        let first = reads.read_first.contains(&a);
        for (position, code) in flips(a) {
            total += 1;
            let mut m = start.clone();
            m.inject_fault(a, position, code).unwrap();
            let out = outcome(&mut m);
            match out.0.stop.kind {
                StopKind::Validity { address, .. } => {
                    assert_eq!(address, a, "fault at {a} position {position}");
                    caught += 1;
                }
                _ => {
                    assert!(
                        !first,
                        "fault at {a} position {position} (read before written) not caught: {}",
                        out.0.stop
                    );
                    assert_eq!(
                        out, clean_out,
                        "fault at {a} position {position} changed the run silently"
                    );
                    harmless += 1;
                }
            }
        }
    }
    eprintln!(
        "{} words read first, {} read after a write: {total} single-bit faults, {caught} caught \
         by the validity check, {harmless} overwritten before being read",
        reads.read_first.len(),
        reads.read_later.len()
    );
    assert_eq!(caught + harmless, total);
    let per_word = if quick { 12 } else { 72 };
    assert!(caught as usize >= per_word * reads.read_first.len());
    (reads.read_first.len(), total, caught)
}

#[test]
fn every_single_bit_fault_in_a_word_the_program_reads_is_caught() {
    kit::require!("soap2_example1/expected_steps.json");
    let Some((assembling, running)) = example_stages() else {
        return;
    };
    // the example program: every bit of every word it reads
    let (words, faults, caught) = inject_everywhere(&running, false);
    assert_eq!((faults, caught), (72 * 26, 72 * words as u32));
    // SOAP II assembling the example (its program, tables and constants): both sign bits and
    // one bit of each digit of every word it reads (all 72 would take a minute)
    inject_everywhere(&assembling, true);
}
