//! The benchmark programs, shared by `benches/emulator.rs` (divan) and `examples/workload.rs`
//! (which `benches/vs_simh.sh` runs side by side with the reference simulator).
//!
//! Each loop is a handful of words deposited on the drum (the same words become `d ADDR WORD`
//! lines of a SIMH script) and a start address; the card job is a program on 1-word load cards
//! and a deck of numeric cards, run as a job (`ibm650 run`) and as a SIMH script.

#![allow(dead_code)] // each includer uses a part

use biquinary::Word;
use machine::{Config, DrumSize, Machine};
use std::fmt::Write as _;

/// One benchmark program.
pub struct Workload {
    /// Short name (`countdown`, `mpy-div`, `float`).
    pub name: &'static str,
    /// What it is.
    pub about: &'static str,
    /// With the 653 (floating point).
    pub storage_unit: bool,
    /// (address, word) deposits.
    pub words: Vec<(u16, Word)>,
    /// Where it starts.
    pub start: u16,
    /// Instructions one run executes.
    pub instructions: u64,
}

fn w(op: u8, da: u16, ia: u16) -> Word {
    Word::instruction(op, da, ia)
}

fn num(v: u64) -> Word {
    Word::from_magnitude(false, v).expect("a 10-digit benchmark constant")
}

/// The countdown loop `RAU N; loop: SU one; NZU loop; HLT`, optimum-placed (one drum revolution
/// per pass): 2 N + 2 instructions.
pub fn countdown(n: u64) -> Workload {
    Workload {
        name: "countdown",
        about: "RAU N; SU 1; NZU (2 instructions a pass)",
        storage_unit: false,
        words: vec![
            (0, w(60, 100, 7)),
            (7, w(11, 57, 13)),
            (13, w(44, 7, 16)),
            (16, w(1, 0, 0)),
            (100, num(n)),
            (57, num(1)),
        ],
        start: 0,
        instructions: 2 * n + 2,
    }
}

/// A counted loop of `body` (instructions at 0000, 0001, …) followed by the counter
/// `RAU cnt; SUP one; STU cnt; NZU 0000` and HLT, data from 0100 on (`data`, then the counter
/// and the one): (body + 4) n + 1 instructions.
fn counted(body: &[(u8, u16)], data: &[u64], n: u64) -> (Vec<(u16, Word)>, u64) {
    let mut words = Vec::new();
    let mut a = 0u16;
    for &(op, da) in body {
        words.push((a, w(op, da, a + 1)));
        a += 1;
    }
    let cnt = 100 + data.len() as u16;
    for (op, da) in [(60, cnt), (11, cnt + 1), (21, cnt), (44, 0)] {
        words.push((a, w(op, da, a + 1)));
        a += 1;
    }
    words.push((a, w(1, 0, 0)));
    for (i, &v) in data.iter().enumerate() {
        words.push((100 + i as u16, num(v)));
    }
    words.push((cnt, num(n)));
    words.push((cnt + 1, num(1)));
    (words, (body.len() as u64 + 4) * n + 1)
}

/// `RAU x; MPY y; DIV z` and the counter: MPY and DIV are 2 of the 7 instructions of a pass
/// (x = 0123456789, y = 0987654321: 45 additions; z = 0555555555: a 9-digit quotient).
pub fn mpy_div(n: u64) -> Workload {
    let (words, instructions) = counted(
        &[(60, 100), (19, 101), (14, 102)],
        &[123_456_789, 987_654_321, 555_555_555],
        n,
    );
    Workload {
        name: "mpy-div",
        about: "RAU; MPY; DIV + counter (2 of 7 instructions)",
        storage_unit: false,
        words,
        start: 0,
        instructions,
    }
}

/// `RAU a; FMP b; FAD c; FDV d` and the counter: 3 of the 8 instructions are 653 floating
/// point (0.12345678e1 × 0.87654321e0 + 0.31415926e1, / 0.27182818e1).
pub fn float(n: u64) -> Workload {
    let (words, instructions) = counted(
        &[(60, 100), (39, 101), (32, 102), (34, 103)],
        &[1_234_567_851, 8_765_432_150, 3_141_592_651, 2_718_281_851],
        n,
    );
    Workload {
        name: "float",
        about: "RAU; FMP; FAD; FDV + counter (3 of 8 instructions, 653)",
        storage_unit: true,
        words,
        start: 0,
        instructions,
    }
}

/// The three loops with their default sizes (a few seconds of the reference's CPU each).
pub fn loops() -> Vec<Workload> {
    vec![countdown(15_000_000), mpy_div(1_000_000), float(1_000_000)]
}

impl Workload {
    /// Machine configuration: 2K drum, timing on.
    pub fn config(&self) -> Config {
        Config {
            drum: DrumSize::K2,
            storage_unit: self.storage_unit,
            table_lookup_equal: false,
            timing: true,
            ..Config::default()
        }
    }

    /// A machine with the program deposited and AR at the start.
    pub fn machine(&self) -> Machine {
        let mut m = Machine::new(self.config());
        for &(a, word) in &self.words {
            m.write(a, word);
        }
        m.set_ar(self.start);
        m
    }

    /// The same program as a SIMH script (FAST mode when `fast`), ending with `show time`.
    pub fn simh_ini(&self, fast: bool) -> String {
        let mut s = String::from("set cpu 2k\n");
        if self.storage_unit {
            s.push_str("set cpu storageunit\n");
        }
        if fast {
            s.push_str("set cpu fast\n");
        }
        for &(a, word) in &self.words {
            let _ = writeln!(s, "d {a:04} {}", word.to_simh_string());
        }
        let _ = writeln!(s, "d ar {:04}\ngo\nshow time\nexit", self.start);
        s
    }
}

/// The card job: a program that reads a card (8WORD), copies its 8 words from the read band
/// (1951–1958) to the punch band (1977–1984) and punches it, until the hopper is empty
/// (18 instructions a card); as 1-word load cards for the 8000 bootstrap.
pub fn card_program() -> Vec<(u16, Word)> {
    let mut words = vec![(0, w(70, 1951, 1))];
    for k in 0..8u16 {
        words.push((1 + 2 * k, w(69, 1951 + k, 2 + 2 * k)));
        words.push((2 + 2 * k, w(24, 1977 + k, 3 + 2 * k)));
    }
    words.push((17, w(71, 1977, 0)));
    words
}

/// `words` as SOAP-style 1-word load cards (MACHINE.md §5.3): LDD 1954 → 1953, the card
/// number, STD aaaa → 8000, the word; read with the 8000 bootstrap `RD 1951 9999`.
pub fn load_deck_text(words: &[(u16, Word)]) -> String {
    let mut s = String::new();
    for (i, &(a, word)) in words.iter().enumerate() {
        let mut data = word.abs().to_simh_string();
        data.pop(); // the sign
        if word.is_negative() {
            // an 11-punch over the units digit
            let last = data.pop().unwrap_or('0');
            data.push(b"!JKLMNOPQR"[(last as u8 - b'0') as usize] as char);
        }
        let _ = write!(s, "6I1954195C{:010}24{a:04}800?{data}", i + 1);
        s.push_str(&" ".repeat(40));
        s.push('\n');
    }
    s
}

/// `n` numeric cards of 80 digits (card k holds k in every word, digits varying).
pub fn card_deck_text(n: u64) -> String {
    let mut s = String::with_capacity(81 * n as usize);
    for k in 0..n {
        for j in 0..8 {
            let _ = write!(s, "{:010}", (k * 7919 + j * 104_729) % 10_000_000_000);
        }
        s.push('\n');
    }
    s
}
