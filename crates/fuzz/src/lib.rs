//! # fuzz — every parser, fed arbitrary bytes and mutated real samples, on stable Rust
//!
//! No nightly, no `cargo fuzz`: a plain loop, a seeded generator (`rand`'s `StdRng`, so a
//! failure is replayed by its seed and input number) and checks after every input:
//!
//! * **no panic** (each input runs under `catch_unwind`; a panic is a finding with its input);
//! * **no hang** (each input is timed; one over [`HANG`] is a finding);
//! * **clean messages**: every error, warning and note a parser produces is non-empty, says
//!   something after its `FILE:LINE:COL:` place, has no raw control character (escaped as
//!   `\x1b`), is at most [`MAX_MESSAGE`] characters (echoed input is cut), and has 1-based lines
//!   and columns;
//! * **properties** where a parser has one: a parsed deck written out and parsed again gives the
//!   same cards.
//!
//! Inputs: a tenth are random bytes; the rest are the real samples of the target (the
//! workspace's programs, job files and decks, and the historical kit's decks and sources when
//! `../shared` is there) with one to four structure-aware mutations: bit flips, random and
//! "interesting" bytes and tokens (control characters, `é`, `~raw`, `[[step]]`, 309-digit
//! numbers, …), deleted, duplicated, swapped and spliced lines, truncation.
//!
//! Targets ([`Target`]): `deck` (the SIMH deck reader), `job` (job TOML, and one in 64 valid
//! ones run with a small limit in a scratch folder), `soap` (SOAP II source), `mac` (MAC
//! source), `params` (the trajectory command's case/engine/model/format and n_i/Tv/Um values),
//! `tape` (SIMH `.tap` images: a checked image's records, written again, read back the same),
//! `disk` (RAMAC disk files: the size check, and every word of a random disk of an accepted
//! image read) and `simh` (SIMH scripts, run by `jobs::simh` with small limits in a sandbox
//! folder holding a copy of the kit's `sw/` — `--sandbox`: every path a script names must stay
//! inside; a file beside the sandbox that changes or appears is a finding).
//!
//! `cargo run --release -p fuzz -- --inputs 1000000` runs every target (docs/fuzzing.md has the
//! figures); `crates/fuzz/tests/smoke.rs` runs a short smoke of each in the test suite.

use rand::prelude::*;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// An input slower than this, twice (wall-clock time: a loaded machine can stall one run), is a
/// hang.
pub const HANG: Duration = Duration::from_secs(5);

/// The longest message a parser may produce.
pub const MAX_MESSAGE: usize = 1000;

/// A parser under test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// `cards::Deck::parse_checked`: SIMH deck files.
    Deck,
    /// `jobs::parse_job` (and a few runs): job files.
    Job,
    /// `soap::assemble`: SOAP II source.
    Soap,
    /// `mac::compile`: MAC source.
    Mac,
    /// The trajectory parameters (`ibm650 trajectory --case --engine --model --format --ni --tv
    /// --um`).
    Params,
    /// `machine::TapeImage::from_bytes`: SIMH `.tap` tape images.
    Tape,
    /// `machine::DiskImage::from_bytes`: RAMAC disk files.
    Disk,
    /// `jobs::simh::run_script` in a sandbox: SIMH scripts.
    Simh,
}

impl Target {
    /// Every target.
    pub const ALL: [Target; 8] = [
        Target::Deck,
        Target::Job,
        Target::Soap,
        Target::Mac,
        Target::Params,
        Target::Tape,
        Target::Disk,
        Target::Simh,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Target::Deck => "deck",
            Target::Job => "job",
            Target::Soap => "soap",
            Target::Mac => "mac",
            Target::Params => "params",
            Target::Tape => "tape",
            Target::Disk => "disk",
            Target::Simh => "simh",
        }
    }

    /// The target named `s`.
    pub fn from_name(s: &str) -> Option<Target> {
        Target::ALL.into_iter().find(|t| t.name() == s)
    }
}

/// What a run of one target found.
#[derive(Debug, Default, Clone)]
pub struct Summary {
    /// Inputs run.
    pub inputs: u64,
    /// Inputs the parser accepted.
    pub accepted: u64,
    /// Messages checked.
    pub messages: u64,
    /// Findings: panics, hangs, bad messages, broken properties (with the input number).
    pub findings: Vec<String>,
    /// The slowest input.
    pub slowest: Duration,
    /// Wall time of the run.
    pub wall: Duration,
}

/// What one input did.
#[derive(Debug, Default)]
struct Outcome {
    accepted: bool,
    messages: Vec<String>,
    problems: Vec<String>,
}

impl Outcome {
    fn message(&mut self, m: impl std::fmt::Display) {
        self.messages.push(m.to_string());
    }
}

/// Check one message: see the crate docs.
pub fn check_message(m: &str) -> Result<(), String> {
    let body = strip_place(m);
    if body.trim().is_empty() {
        return Err(format!("empty message {m:?}"));
    }
    if let Some(c) = m.chars().find(|&c| c.is_control() && c != '\n') {
        return Err(format!("raw control character {c:?} in {:?}", cut(m)));
    }
    if m.chars().count() > MAX_MESSAGE {
        return Err(format!("{} characters: {:?}", m.chars().count(), cut(m)));
    }
    if has_zero_place(m) {
        return Err(format!("a 0 line or column in {:?}", cut(m)));
    }
    Ok(())
}

fn cut(m: &str) -> String {
    m.chars().take(200).collect()
}

/// The text after a leading `FILE:LINE:COL: ` (or `FILE:LINE: `) and severity.
fn strip_place(m: &str) -> &str {
    let mut rest = m;
    for sev in ["error: ", "warning: ", "note: "] {
        if let Some(i) = rest.find(sev) {
            rest = &rest[i + sev.len()..];
            return rest;
        }
    }
    // FILE:L:C: message
    let mut parts = rest.splitn(4, ':');
    let (_, l, c, tail) = (parts.next(), parts.next(), parts.next(), parts.next());
    if let (Some(l), Some(c), Some(t)) = (l, c, tail) {
        if l.bytes().all(|b| b.is_ascii_digit()) && c.bytes().all(|b| b.is_ascii_digit()) {
            return t;
        }
    }
    rest
}

/// `name.ext:0:` or `name.ext:3:0:` at the start.
fn has_zero_place(m: &str) -> bool {
    let mut parts = m.splitn(4, ':');
    let _file = parts.next();
    let l = parts.next().unwrap_or("");
    let c = parts.next().unwrap_or("");
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    (digits(l) && l.parse::<u64>() == Ok(0))
        || (digits(l) && digits(c) && c.parse::<u64>() == Ok(0))
}

/// The samples of a target: the workspace's own files, and the kit's when present.
pub fn corpus(target: Target) -> Vec<Vec<u8>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files: Vec<PathBuf> = Vec::new();
    let mut add_dir = |dir: &Path, ext: &[&str]| {
        let mut found = Vec::new();
        walk(dir, &mut found, 3);
        found.retain(|p| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| ext.contains(&e))
        });
        found.sort();
        files.extend(found);
    };
    let kit = kit::decks_dir();
    let sw = kit::software_dir();
    match target {
        Target::Deck => {
            add_dir(&root.join("programs"), &["dck"]);
            if let Some(k) = &kit {
                add_dir(k, &["dck"]);
            }
        }
        Target::Job => {
            add_dir(&root.join("tests/jobs"), &["toml"]);
            if let Some(s) = &sw {
                add_dir(&s.join("jobs"), &["toml"]);
            }
        }
        Target::Soap => {
            add_dir(&root.join("programs/lib"), &["soap"]);
            if let Some(k) = &kit {
                add_dir(&k.join("soap-cases"), &["txt"]);
            }
        }
        Target::Mac => add_dir(&root.join("programs"), &["mac"]),
        Target::Tape => {
            if let Some(s) = &sw {
                add_dir(s, &["tap"]);
            }
        }
        Target::Simh => {
            add_dir(&root.join("tests"), &["ini"]);
            if let Some(s) = &sw {
                add_dir(s, &["ini"]);
            }
        }
        Target::Params | Target::Disk => {}
    }
    let mut out: Vec<Vec<u8>> = files
        .iter()
        .filter_map(|p| std::fs::read(p).ok())
        .filter(|b| target != Target::Soap || looks_like_soap(b))
        .collect();
    if target == Target::Params {
        for s in [
            "all native-f64 reconstructed table 2 10 20",
            "A native as-printed csv 3.2 5.5 45",
            "D emulator reconstructed json 1.5 0 89.9",
            "b native-f64 as-printed table 1e308 -1 90",
        ] {
            out.push(s.as_bytes().to_vec());
        }
    }
    if target == Target::Tape {
        out.extend(tape_samples());
    }
    if target == Target::Disk {
        // small files: the size check's messages; full-size ones are made in `disk`
        out.extend([Vec::new(), b"0000000000+ ".to_vec(), vec![b' '; 720]]);
    }
    if target == Target::Simh {
        out.extend(SIMH_SAMPLES.iter().map(|s| s.as_bytes().to_vec()));
    }
    if out.is_empty() {
        out.push(b"X\n".to_vec());
    }
    out
}

/// Scripts using every command of the subset (the kit's scripts are added when present).
const SIMH_SAMPLES: &[&str] = &[
    "set cpu 2k\nset cdr1 wiring=8word\natt cdr1 prog.dck\nd csw 7019519999\nd ar 8000\ngo\n\
     att cdp1 -n p.dck\nset cdp1 echo, print, wiring=8word\natt cdp0 -n pr.txt\nd ar 1000\ngo\n\
     det all\ncarddeck join p.dck prog.dck as j.dck\ncarddeck split 2 j.dck k.dck l.dck\n\
     carddeck print k.dck\ncarddeck echolast 2 cdr1\nex ar\nex 1977\ndel -q l.dck\nexit 0\n",
    ":top\nset env X=1\nif \"%X%\" == \"1\" goto next\necho no\n:next\nif exist prog.dck echo yes\n\
     if -f \"prog.dck\" == \"a.dck\" echo same\nif ar==0 echof \"ar %1\"; return\nshift\n\
     set on\non error echo failed\natt cdr1 missing.dck\nset noon\ncd sub\ncd ..\ndo other.ini x\n\
     runlimit 100\nd csw 0080008000\nd ar 8000\ngo\nnorunlimit\nreset\nquit\n",
    "set cpu 4k, 653, cntrlunit, soapmne\nat mt0 -n t.tap\nat dsk0 d.dsk\nd 0000 5050000000\n\
     d ar 0000\ngo\ndet mt0\ndet dsk0\nset cpu 1dskarm, defaultmne, fast\nset cdr1 wiring=soap\n\
     set cdp1 wiring=soapa\necho %~p0 %~n0 %0 %*\n",
];

/// Tapes made by the writer: marks, odd and even lengths, a record flagged in error.
fn tape_samples() -> Vec<Vec<u8>> {
    use machine::media::TapeRecord;
    let data = |n: usize, error: bool| TapeRecord::Data {
        bytes: (0..n).map(|i| b'0' + (i % 10) as u8).collect(),
        error,
    };
    [
        vec![data(10, false), TapeRecord::Mark, data(7, false)],
        vec![
            data(1, true),
            data(600, false),
            TapeRecord::Mark,
            TapeRecord::Mark,
        ],
        vec![TapeRecord::Mark],
    ]
    .iter()
    .map(|r| machine::TapeImage::from_records(r).into_bytes())
    .collect()
}

/// A kit `.txt` that is SOAP source (not a print file or a console log).
fn looks_like_soap(b: &[u8]) -> bool {
    let t = String::from_utf8_lossy(b);
    !t.contains("\r\n") && t.lines().take(5).any(|l| l.len() > 40)
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>, depth: usize) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() && depth > 0 {
            walk(&p, out, depth - 1);
        } else if p.is_file() {
            out.push(p);
        }
    }
}

/// Strings that find bugs: control characters, non-ASCII, the formats' own keywords, numbers at
/// and past every limit.
const INTERESTING: &[&str] = &[
    "\u{1b}[2J",
    "\r",
    "\n\r",
    "\t",
    "\0",
    "é",
    "日本",
    "\u{7f}",
    "~",
    "~raw",
    "~raw7777",
    "=",
    "[[step]]",
    "[machine]",
    "[paths]",
    "deck = {",
    "into = ",
    "\"",
    "'",
    "{",
    "}",
    "[",
    "]",
    "#",
    "kit:",
    "../",
    "/",
    "-0",
    "-",
    "+",
    "9999",
    "10000",
    "8000",
    "1951",
    "0000",
    "99999999999",
    "4294967296",
    "18446744073709551616",
    "1e308",
    "nan",
    "inf",
    "-inf",
    "0.0",
    "1e-320",
    "start = 8000",
    "go = true",
    "expect = { stop = \"limit\" }",
    "printer = \"p.txt\"",
    "reader = { decks = [\"a.dck\"] }",
    " hlt 0000",
    " bla 0000 1999",
    "   equ",
    "rau",
    "alf",
    "INTEGRATE",
    "READ",
    "PUNCH",
    "STOP",
    "IF",
    "GO TO",
    "DIMENSION",
    "**",
    "(",
    ")",
    ",",
    "cd ..",
    "cd /",
    "att cdr1 ../outside.dck",
    "att cdp1 -n ../new.dck",
    "del ../outside.dck",
    "do ../other.ini",
    "do fuzz.ini",
    "/etc/hostname",
    "carddeck join prog.dck as ../j.dck",
    "carddeck split 1 ../outside.dck a b",
    "if exist ../outside.dck echo out",
    "sub/../..",
    "goto top",
    ":top",
    "%1",
    "%~p0",
    "%X%",
    "set env X=",
    "go",
    "exit 1",
    "runlimit 100",
    "set cpu 4k",
    "set cdp1 echo",
    "att cdr1 -q -l ",
    " -n ",
];

/// One mutation of `data` (structure-aware where the input is text lines).
fn mutate_once(rng: &mut StdRng, data: &mut Vec<u8>, samples: &[Vec<u8>]) {
    let len = data.len();
    let pos = |rng: &mut StdRng, n: usize| if n == 0 { 0 } else { rng.random_range(0..=n) };
    match rng.random_range(0..12) {
        0 if len > 0 => {
            let i = rng.random_range(0..len);
            data[i] ^= 1 << rng.random_range(0..8);
        }
        1 if len > 0 => {
            let i = rng.random_range(0..len);
            data[i] = rng.random();
        }
        2 => {
            let i = pos(rng, len);
            data.insert(i, rng.random());
        }
        3 | 4 => {
            let i = pos(rng, len);
            let t = INTERESTING[rng.random_range(0..INTERESTING.len())];
            data.splice(i..i, t.bytes());
        }
        5 if len > 0 => {
            let a = rng.random_range(0..len);
            let b = (a + rng.random_range(1..=16)).min(len);
            data.drain(a..b);
        }
        6 if len > 0 => {
            let a = rng.random_range(0..len);
            let b = (a + rng.random_range(1..=32)).min(len);
            let chunk: Vec<u8> = data[a..b].to_vec();
            let i = pos(rng, len);
            data.splice(i..i, chunk);
        }
        7 => lines_op(rng, data, samples, LineOp::Swap),
        8 => lines_op(rng, data, samples, LineOp::Duplicate),
        9 => lines_op(rng, data, samples, LineOp::Delete),
        10 => lines_op(rng, data, samples, LineOp::Splice),
        _ if len > 0 => data.truncate(rng.random_range(0..len)),
        _ => data.push(rng.random()),
    }
}

enum LineOp {
    Swap,
    Duplicate,
    Delete,
    Splice,
}

fn lines_op(rng: &mut StdRng, data: &mut Vec<u8>, samples: &[Vec<u8>], op: LineOp) {
    let mut lines: Vec<Vec<u8>> = data.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
    let n = lines.len();
    match op {
        LineOp::Swap if n > 1 => {
            let (a, b) = (rng.random_range(0..n), rng.random_range(0..n));
            lines.swap(a, b);
        }
        LineOp::Duplicate if n > 0 => {
            let a = rng.random_range(0..n);
            let l = lines[a].clone();
            lines.insert(a, l);
        }
        LineOp::Delete if n > 0 => {
            lines.remove(rng.random_range(0..n));
        }
        LineOp::Splice => {
            let other = &samples[rng.random_range(0..samples.len())];
            let ol: Vec<&[u8]> = other.split(|&b| b == b'\n').collect();
            let l = ol[rng.random_range(0..ol.len())].to_vec();
            let at = rng.random_range(0..=n);
            lines.insert(at, l);
        }
        _ => {}
    }
    *data = lines.join(&b'\n');
}

/// The next input: random bytes, or a window of a sample with 1–4 mutations.
pub fn input(rng: &mut StdRng, target: Target, samples: &[Vec<u8>]) -> Vec<u8> {
    if rng.random_range(0..10) == 0 {
        let n = rng.random_range(0..300);
        return (0..n).map(|_| rng.random()).collect();
    }
    let sample = &samples[rng.random_range(0..samples.len())];
    // a window of lines keeps large samples (1,400-card sources) fast to parse
    let max_lines = match target {
        Target::Soap | Target::Mac => 60,
        Target::Deck => 100,
        Target::Job | Target::Params | Target::Tape | Target::Disk | Target::Simh => usize::MAX,
    };
    let lines: Vec<&[u8]> = sample.split(|&b| b == b'\n').collect();
    let mut data = if lines.len() > max_lines {
        let start = rng.random_range(0..lines.len() - max_lines);
        lines[start..start + max_lines].join(&b'\n')
    } else {
        sample.clone()
    };
    for _ in 0..rng.random_range(1..=4) {
        mutate_once(rng, &mut data, samples);
    }
    data
}

/// A scratch folder for the job runs, with the decks the fuzzed jobs name.
pub struct Scratch {
    dir: PathBuf,
}

impl Scratch {
    /// Make it (removed when dropped).
    pub fn new(tag: &str) -> Scratch {
        let dir = std::env::temp_dir().join(format!("ibm650-fuzz-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch folder");
        let _ = std::fs::write(dir.join("a.dck"), "6I19541953 0001 24000080000000000001\n");
        Scratch { dir }
    }
}

impl Scratch {
    /// The SIMH target's folders: `simh` (with the [`OUTSIDE`] files) and the sandbox
    /// `simh/box` in it, made again (from `simh-pristine`, a copy of the kit's `sw/` and small
    /// decks) for input 0 and every [`SIMH_RESET`] inputs.
    fn simh_box(&self, n: u64) -> (PathBuf, PathBuf) {
        let outer = self.dir.join("simh");
        let sandbox = outer.join("box");
        let pristine = self.dir.join("simh-pristine");
        if !pristine.exists() {
            if let Some(sw) = kit::software_dir() {
                copy_tree(&sw, &pristine);
            }
            let _ = std::fs::create_dir_all(pristine.join("sub"));
            let program = "6I1954195C      0001241000800?711977100A\n\
                           6I1954195C      0002241001800?010001100B\n\
                           6I1954195C      0003241977800?000000000D\n";
            let _ = std::fs::write(pristine.join("prog.dck"), program);
            let _ = std::fs::write(pristine.join("a.dck"), "0000000001\n~\n");
            let _ = std::fs::write(pristine.join("other.ini"), "echo %1\nreturn\n");
        }
        if n.is_multiple_of(SIMH_RESET) || !sandbox.is_dir() {
            let _ = std::fs::remove_dir_all(&outer);
            copy_tree(&pristine, &sandbox);
            for (name, text) in OUTSIDE {
                let _ = std::fs::write(outer.join(name), text);
            }
        }
        (outer, sandbox)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Run one input through the target's parser.
fn run_one(target: Target, data: &[u8], n: u64, scratch: &Scratch) -> Outcome {
    let mut o = Outcome::default();
    match target {
        Target::Deck => match cards::Deck::parse_checked(data) {
            Ok((deck, warnings)) => {
                o.accepted = true;
                for w in &warnings {
                    o.message(format!(
                        "f.dck:{}:{}: warning: {}",
                        w.line, w.column, w.message
                    ));
                }
                let text = deck.to_text();
                if !text.len().is_multiple_of(160) {
                    match cards::Deck::parse(text.as_bytes()) {
                        Ok(again) if again == deck => {}
                        _ => o
                            .problems
                            .push("a written deck does not parse back the same".into()),
                    }
                }
            }
            Err(e) => o.message(format!(
                "f.dck:{}:{}: error: {}",
                e.line, e.column, e.message
            )),
        },
        Target::Job => {
            let path = scratch.dir.join("job.toml");
            match jobs::parse_job(&path, data.to_vec()) {
                Ok(_) => {
                    o.accepted = true;
                    if n.is_multiple_of(64) {
                        let _ = std::fs::write(&path, data);
                        let options = jobs::RunOptions {
                            out_dir: Some(scratch.dir.join("out")),
                            max_instructions: 20_000,
                            max_cards: 1_000,
                            ..Default::default()
                        };
                        match jobs::run_job(&path, &options) {
                            Ok(r) => r.warnings.iter().for_each(|w| o.message(w)),
                            Err(f) => o.message(&f.error),
                        }
                        let _ = std::fs::remove_dir_all(scratch.dir.join("out"));
                    }
                }
                Err(e) => o.message(e),
            }
        }
        Target::Soap => {
            let text = String::from_utf8_lossy(data);
            let opts = soap::Options {
                file_name: "f.soap".into(),
                ..Default::default()
            };
            let asm = soap::assemble(&text, &opts);
            o.accepted = !asm.has_errors();
            for d in &asm.diagnostics {
                o.message(d);
            }
        }
        Target::Mac => {
            let text = String::from_utf8_lossy(data);
            match mac::compile(&text, "f.mac") {
                Ok(_) => o.accepted = true,
                Err(diags) => diags.iter().for_each(|d| o.message(d)),
            }
        }
        Target::Params => params(data, &mut o),
        Target::Tape => tape(data, &mut o),
        Target::Disk => disk(data, n, &mut o),
        Target::Simh => simh(data, n, scratch, &mut o),
    }
    o
}

/// A script run in the sandbox `scratch/simh/box` (a copy of the kit's `sw/` and a few small
/// files, made again every [`SIMH_RESET`] inputs since scripts change it), with small limits;
/// its failure messages are checked, and the folder beside the sandbox must be as it was.
fn simh(data: &[u8], n: u64, scratch: &Scratch, o: &mut Outcome) {
    let (outer, sandbox) = scratch.simh_box(n);
    let script = sandbox.join("fuzz.ini");
    if std::fs::write(&script, data).is_err() {
        o.problems.push("could not write the script".into());
        return;
    }
    let notes = jobs::console::Captured::new();
    let options = jobs::simh::ScriptOptions {
        batch: true,
        max_instructions: 20_000,
        max_cards: 200,
        timeout: Some(Duration::from_millis(100)),
        timeout_grace: Duration::from_millis(20),
        notes: notes.console(),
        sandbox: Some(sandbox),
        answers: Some(Box::new(std::io::empty())),
        ..Default::default()
    };
    let args = ["prog.dck".to_string(), "1000".into(), "a.dck".into()];
    match jobs::simh::run_script(&script, &args[..(n % 4) as usize], options) {
        Ok(_) => o.accepted = true,
        // as the CLI shows it (`ibm650 simh`'s report_error)
        Err(e) => o.message(format!(
            "ibm650: error: {}",
            diag::clean(&e.to_string(), 2000)
        )),
    }
    for line in notes.text().lines() {
        o.message(line);
    }
    if let Err(e) = check_outside(&outer) {
        o.problems.push(e);
    }
}

/// A fresh sandbox every this many inputs.
const SIMH_RESET: u64 = 2_000;

/// What lies beside the sandbox: these files, with this text.
const OUTSIDE: [(&str, &str); 2] = [
    ("outside.dck", "1234567890\n"),
    ("other.ini", "echo outside\n"),
];

/// The folder around the sandbox holds `box` and the [`OUTSIDE`] files, unchanged.
fn check_outside(outer: &Path) -> Result<(), String> {
    let mut names: Vec<String> = std::fs::read_dir(outer)
        .map_err(|e| format!("the folder around the sandbox: {e}"))?
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    if names != ["box", "other.ini", "outside.dck"] {
        return Err(format!("beside the sandbox: {names:?}"));
    }
    for (name, text) in OUTSIDE {
        if std::fs::read_to_string(outer.join(name)).ok().as_deref() != Some(text) {
            return Err(format!("{name} beside the sandbox changed"));
        }
    }
    Ok(())
}

/// Copy the files of `from` into `to` (folders made as needed; links not followed).
fn copy_tree(from: &Path, to: &Path) {
    let _ = std::fs::create_dir_all(to);
    let Ok(rd) = std::fs::read_dir(from) else {
        return;
    };
    for e in rd.flatten() {
        let (src, dst) = (e.path(), to.join(e.file_name()));
        match e.file_type() {
            Ok(t) if t.is_dir() => copy_tree(&src, &dst),
            Ok(t) if t.is_file() => {
                let _ = std::fs::copy(&src, &dst);
            }
            _ => {}
        }
    }
}

/// A tape image: checked; an accepted one's records, written again by the writer, read back the
/// same (records of no characters are not written, as SIMH writes nothing for them).
fn tape(data: &[u8], o: &mut Outcome) {
    use machine::media::TapeRecord;
    match machine::TapeImage::from_bytes(data.to_vec()) {
        Ok(t) => {
            o.accepted = true;
            let records: Vec<TapeRecord> = t
                .records()
                .into_iter()
                .filter(|r| !matches!(r, TapeRecord::Data { bytes, .. } if bytes.is_empty()))
                .collect();
            let again = machine::TapeImage::from_records(&records);
            match machine::TapeImage::from_bytes(again.into_bytes()) {
                Ok(a) if a.records() == records => {}
                _ => o
                    .problems
                    .push("a tape's records written again do not read back the same".into()),
            }
        }
        Err(e) => o.message(format!("f.tap: error: {e}")),
    }
}

/// A disk file: the size check; one input in 50 is a full-size file made of the input's bytes
/// repeated, checked as a whole.
fn disk(data: &[u8], n: u64, o: &mut Outcome) {
    let bytes = if n.is_multiple_of(50) && !data.is_empty() {
        data.iter()
            .copied()
            .cycle()
            .take(machine::media::DISK_IMAGE_BYTES)
            .collect()
    } else {
        data.to_vec()
    };
    match machine::DiskImage::from_bytes(bytes) {
        Ok(d) => {
            o.accepted = true;
            if d.as_bytes().len() != machine::media::DISK_IMAGE_BYTES && !d.is_empty() {
                o.problems
                    .push("a disk file of a wrong size was accepted".into());
            }
        }
        Err(e) => o.message(format!("f.dsk: error: {e}")),
    }
}

/// The trajectory command's values: case, engine, model, format, n_i, Tv, Um from the words of
/// the input (missing ones default), through the same `FromStr`s and checks as the CLI.
fn params(data: &[u8], o: &mut Outcome) {
    let text = String::from_utf8_lossy(data);
    let w: Vec<&str> = text.split([' ', '\n']).collect();
    let word = |i: usize| w.get(i).copied().unwrap_or("");
    let mut opts = harness::Options::default();
    let parsed: [Result<(), String>; 4] = [
        word(0)
            .parse::<harness::CaseSelection>()
            .map(|c| opts.case = c),
        word(1).parse::<harness::Engine>().map(|e| opts.engine = e),
        word(2).parse::<reference::Model>().map(|m| opts.model = m),
        word(3).parse::<harness::Format>().map(|f| opts.format = f),
    ];
    for r in parsed {
        if let Err(e) = r {
            o.message(format!("ibm650: error: {e}"));
        }
    }
    let num = |i: usize| word(i).parse::<f64>().ok();
    match opts.with_custom(num(4), num(5), num(6)) {
        Ok(opts) => {
            o.accepted = true;
            for i in harness::inputs(&opts) {
                if let Err(e) = i.params().validate() {
                    o.message(format!("ibm650: error: bad trajectory parameters: {e}"));
                }
            }
        }
        Err(e) => o.message(format!("ibm650: error: {e}")),
    }
}

/// Run `inputs` inputs of `target` from `seed`; `progress` is called every 100 000 inputs and
/// after every input with a finding (so a caller can show findings as they come).
pub fn run(target: Target, inputs: u64, seed: u64, progress: impl FnMut(&Summary)) -> Summary {
    run_from(target, 0, inputs, seed, progress)
}

/// [`run`] from input number `from` (the inputs before it are made, to replay the generator,
/// but not run): to look again at a finding far into a long run.
pub fn run_from(
    target: Target,
    from: u64,
    inputs: u64,
    seed: u64,
    mut progress: impl FnMut(&Summary),
) -> Summary {
    let samples = corpus(target);
    let scratch = Scratch::new(target.name());
    let mut rng = StdRng::seed_from_u64(seed ^ (target as u64) << 32);
    let mut s = Summary::default();
    for _ in 0..from {
        input(&mut rng, target, &samples);
    }
    let started = Instant::now();
    for n in from..from.saturating_add(inputs) {
        let found = s.findings.len();
        let data = input(&mut rng, target, &samples);
        let t = Instant::now();
        let result = std::panic::catch_unwind(|| run_one(target, &data, n, &scratch));
        let took = t.elapsed();
        s.inputs += 1;
        s.slowest = s.slowest.max(took);
        let shown = String::from_utf8_lossy(&data[..data.len().min(200)]).into_owned();
        // a slow input on a loaded machine is run once more: a hang is slow both times
        let hang = took > HANG && {
            let again = Instant::now();
            let _ = std::panic::catch_unwind(|| run_one(target, &data, n, &scratch));
            again.elapsed() > HANG
        };
        if hang {
            s.findings.push(format!(
                "input {n} (seed {seed}): hang, {took:?}: {shown:?}"
            ));
        }
        match result {
            Err(_) => s
                .findings
                .push(format!("input {n} (seed {seed}): panic on {shown:?}")),
            Ok(o) => {
                s.accepted += o.accepted as u64;
                for p in o.problems {
                    s.findings
                        .push(format!("input {n} (seed {seed}): {p}: {shown:?}"));
                }
                for m in &o.messages {
                    s.messages += 1;
                    if let Err(e) = check_message(m) {
                        s.findings.push(format!("input {n} (seed {seed}): {e}"));
                    }
                }
            }
        }
        if (n + 1) % 100_000 == 0 || s.findings.len() > found {
            s.wall = started.elapsed();
            progress(&s);
        }
        if s.findings.len() > 50 {
            break;
        }
    }
    s.wall = started.elapsed();
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_checks_catch_the_kinds_of_issue_10() {
        assert!(check_message("e.toml:1:4: ").is_err());
        assert!(check_message("ibm650: error: X = 1\u{1b}[2J").is_err());
        assert!(check_message(&"9".repeat(1200)).is_err());
        assert!(check_message("s.soap:3:0: note: card 0001: x").is_err());
        assert!(check_message("s.soap:0: error: x").is_err());
        assert!(check_message("s.soap:3:1: note: card 0001: x").is_ok());
        assert!(check_message("f.dck:2:81: warning: dropped").is_ok());
    }

    #[test]
    fn inputs_are_replayable_from_the_seed() {
        let samples = corpus(Target::Mac);
        let mut a = StdRng::seed_from_u64(7);
        let mut b = StdRng::seed_from_u64(7);
        for _ in 0..50 {
            assert_eq!(
                input(&mut a, Target::Mac, &samples),
                input(&mut b, Target::Mac, &samples)
            );
        }
    }
}
