//! The historical software kit's runs (`../shared/kit/jobs/`, one job per SIMH script
//! invocation), each by `ibm650 run` from a fresh scratch copy of the kit's `sw/` folder, as the
//! kit's README says: copy `sw/` to a temporary folder, put the job there as `job.toml`, run it
//! there. Every step that names an `expect` must reach that stop (the run fails otherwise), and
//! each program must produce what it produces — checked against sources independent of this
//! emulator:
//!
//! * the SOAP II runs: the reference simulator's outputs shipped in `../shared/decks/`;
//! * the rebuild runs: the kit's own shipped copies of what they rebuild (`bell/is.dck`,
//!   `fortransit/pack.dck`, `fortransit/fortransit_addfn.dck`);
//! * the example programs: what the kit's demo script (`sw/i650_demo_all.ini`) says they print
//!   (IT example 1's one line, FDS's last line, the Regional Assembler's listing), and values
//!   computed here from the programs' definitions and data (the primes below 50 of the sieve
//!   examples, FORTRANSIT's matrix product, cosines, sines and square roots, its card graphic).
//!
//! The four jobs that need the 652 (tapes, RAMAC) are checked by the devices' tests.

mod common;

use cards::{Deck, Wiring};
use common::{copy_tree, stderr, stdout, Scratch};
use serde_json::Value;
use std::path::Path;

/// The 14 kit jobs that need no tape or RAMAC.
const CARD_JOBS: [&str; 14] = [
    "soap2_example1",
    "soap2_build_from_source",
    "it_example1",
    "it_example2",
    "fortransit_build_pack",
    "fortransit_example1",
    "fortransit_example2",
    "fortransit_example3",
    "fortransit_example4",
    "fortransit_example5",
    "bell_is_build",
    "bell_is_example1",
    "fds_example",
    "regional_assembler",
];

/// A kit job run in its scratch copy of `sw/`.
struct KitRun {
    dir: Scratch,
    report: Value,
}

impl KitRun {
    fn file(&self, rel: &str) -> Vec<u8> {
        std::fs::read(self.dir.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
    }

    fn text(&self, rel: &str) -> String {
        String::from_utf8(self.file(rel)).unwrap()
    }

    fn deck(&self, rel: &str) -> Deck {
        Deck::parse(&self.file(rel)).unwrap()
    }
}

/// Run kit job `name` (None when the software kit is absent and not required).
fn run(name: &str) -> Option<KitRun> {
    let job = kit::software_file(&format!("jobs/{name}.toml"))?;
    let sw = kit::software_file("sw")?;
    let dir = Scratch::new(&format!("kit-{name}"));
    copy_tree(&sw, &dir.path);
    std::fs::copy(&job, dir.join("job.toml")).unwrap();
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_ibm650"));
    let o = cmd
        .args(["run", "job.toml", "--json", "--quiet"])
        .current_dir(&dir.path)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{name}: the job failed\n{}\n{}",
        stdout(&o),
        stderr(&o)
    );
    let report: Value = serde_json::from_str(&stdout(&o)).expect("JSON report");
    check_expected_stops(name, &job, &report);
    Some(KitRun { dir, report })
}

/// Every step with an `expect` ran the machine and stopped the way it names (the run checks
/// the details; this makes sure no such step was skipped or merely set up).
fn check_expected_stops(name: &str, job: &Path, report: &Value) {
    let job: toml::Value = toml::from_str(&std::fs::read_to_string(job).unwrap()).unwrap();
    let steps = job["step"].as_array().unwrap();
    let got = report["steps"].as_array().unwrap();
    assert_eq!(got.len(), steps.len(), "{name}: every step ran");
    let mut expects = 0;
    for (want, got) in steps.iter().zip(got) {
        if let Some(stop) = want.get("expect").and_then(|e| e.get("stop")) {
            expects += 1;
            assert_eq!(got["action"], "run", "{name}: {}", got["name"]);
            assert_eq!(
                got["stop"]["kind"].as_str(),
                stop.as_str(),
                "{name}: {}",
                got["name"]
            );
        }
    }
    assert!(expects > 0, "{name}: a kit job names its stops");
}

/// The words of each card of a deck under the 8WORD rule.
fn words(deck: &Deck) -> Vec<[biquinary::Word; 10]> {
    deck.cards
        .iter()
        .map(|c| cards::read_card(Wiring::EightWord, c).words)
        .collect()
}

/// A word as a signed integer.
fn int(w: &biquinary::Word) -> i64 {
    let t = w.to_string(); // "0000000042+" / "0000000042-"
    let v: i64 = t[..10].parse().unwrap();
    if w.is_negative() {
        -v
    } else {
        v
    }
}

/// FORTRANSIT/IT/IS floating point `MMMMMMMM EE` (0.MMMMMMMM × 10^(EE−50)).
fn float8(w: &biquinary::Word) -> f64 {
    let v = int(w);
    let (m, e) = (v.abs() / 100, v.abs() % 100);
    v.signum() as f64 * m as f64 * 1e-8 * 10f64.powi(e as i32 - 50)
}

/// The FORTRANSIT examples' own value of pi (`pi=3.1415926` in their sources).
#[allow(clippy::approx_constant)]
const PROGRAM_PI: f64 = 3.1415926;

fn primes_below(n: i64) -> Vec<i64> {
    (2..n)
        .filter(|&p| (2..p).take_while(|d| d * d <= p).all(|d| p % d != 0))
        .collect()
}

fn reference_output(folder: &str, file: &str) -> Option<Vec<u8>> {
    kit::file(&format!("{folder}/output/{file}")).map(|p| std::fs::read(p).unwrap())
}

/// Each job's report says which files it wrote; those must exist and not be temporaries.
fn check_outputs_exist(run: &KitRun) {
    for o in run.report["outputs"].as_array().unwrap() {
        let p = run.dir.join(o.as_str().unwrap());
        assert!(p.exists(), "{p:?} listed as written");
    }
    let leftovers: Vec<String> = run
        .dir
        .files_in("")
        .into_iter()
        .filter(|f| f.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

#[test]
fn the_card_jobs_are_the_kit_jobs_without_652() {
    let Some(dir) = kit::software_file("jobs") else {
        return;
    };
    let mut all: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            e.unwrap()
                .file_name()
                .to_string_lossy()
                .replace(".toml", "")
        })
        .collect();
    all.sort();
    assert_eq!(all.len(), 18);
    for name in &all {
        let text =
            std::fs::read_to_string(kit::software_file(&format!("jobs/{name}.toml")).unwrap())
                .unwrap();
        let needs_652 = text.contains("\"652\"");
        assert_eq!(
            needs_652,
            !CARD_JOBS.contains(&name.as_str()),
            "{name}: the 14 card jobs are exactly those without the 652"
        );
    }
}

#[test]
fn soap2_example1() {
    let Some(r) = run("soap2_example1") else {
        return;
    };
    check_outputs_exist(&r);
    for f in ["deck_out.dck", "print.txt", "deck_out_run.dck"] {
        let want = reference_output("soap2_example1", f).expect("kit decks present");
        assert!(r.file(f) == want, "{f} differs from the reference run's");
    }
}

#[test]
fn soap2_build_from_source() {
    let Some(r) = run("soap2_build_from_source") else {
        return;
    };
    for f in ["deck_in.dck", "deck_out.dck", "print.txt"] {
        let want = reference_output("soap2_build_from_source", f).expect("kit decks present");
        assert!(r.file(f) == want, "{f} differs from the reference run's");
    }
}

#[test]
fn fortransit_build_pack_rebuilds_the_kit_decks() {
    let Some(r) = run("fortransit_build_pack") else {
        return;
    };
    check_outputs_exist(&r);
    let outputs = r.report["outputs"].to_string();
    for f in ["fortransit/fortransit_addfn.dck", "fortransit/pack.dck"] {
        assert!(outputs.contains(f), "{f} rebuilt: {outputs}");
        let shipped = std::fs::read(kit::software_file(&format!("sw/{f}")).unwrap()).unwrap();
        assert!(r.file(f) == shipped, "{f} differs from the kit's copy");
    }
    // the availability table goes to the file "nul" (an ordinary name on Linux)
    assert!(!r.deck("nul").cards.is_empty());
}

#[test]
fn bell_is_build_rebuilds_the_kit_deck() {
    let Some(r) = run("bell_is_build") else {
        return;
    };
    check_outputs_exist(&r);
    let shipped = std::fs::read(kit::software_file("sw/bell/is.dck").unwrap()).unwrap();
    assert!(r.report["outputs"].to_string().contains("bell/is.dck"));
    assert!(
        r.file("bell/is.dck") == shipped,
        "bell/is.dck differs from the kit's copy"
    );
}

#[test]
fn bell_is_example1_sieve() {
    let Some(r) = run("bell_is_example1") else {
        return;
    };
    // IS output cards: card number, location, word count, then ±10 digits per word, floating
    // point N NNNNNNN EE = N.NNNNNNN × 10^(EE−50) (bell/00_readme.txt: 1500000052 = 150.0).
    let values: Vec<i64> = r
        .deck("deck_out_run.dck")
        .cards
        .iter()
        .map(|c| {
            let t = c.to_text();
            let sign = if &t[10..11] == "-" { -1.0 } else { 1.0 };
            let v: i64 = t[11..21].parse().unwrap();
            let x = sign * (v / 100) as f64 * 1e-7 * 10f64.powi((v % 100) as i32 - 50);
            assert!((x - x.round()).abs() < 1e-9, "{t}");
            x.round() as i64
        })
        .collect();
    assert_eq!(
        values,
        primes_below(50),
        "the sieve prints the primes below 50"
    );
    // the 407 prints location 300 and each prime as ±N NNNNNNN NN
    let print = r.text("print.txt");
    let lines: Vec<&str> = print.lines().collect();
    assert_eq!(lines.len(), 15);
    assert_eq!(lines[14], " 300  +4 7000000 51");
    assert!(print.ends_with("51\r\n"), "407 lines end in CR LF");
}

#[test]
fn it_example1_prints_the_demo_line() {
    let Some(r) = run("it_example1") else {
        return;
    };
    check_outputs_exist(&r);
    // i650_demo_all.ini: "should print one line: 200020005  6400000051   100050005          11"
    let out = r.deck("deck_out.dck");
    assert_eq!(out.cards.len(), 1, "one data card");
    let print = r.text("print.txt");
    let last = print.lines().last().unwrap().trim();
    assert_eq!(last, "200020005  6400000051   100050005          11");
    // the source listing (carddeck print) heads the printer file
    let src =
        std::fs::read_to_string(kit::software_file("sw/it/it_example_1_src.txt").unwrap()).unwrap();
    let first_src = src.lines().next().unwrap().trim_end().to_uppercase();
    assert_eq!(print.lines().next().unwrap().trim_end(), first_src);
    for f in [
        "deck_pit.dck",
        "deck_spit.dck",
        "deck_soap.dck",
        "deck_res.dck",
    ] {
        assert!(!r.dir.join(f).exists(), "{f} deleted at the end");
    }
}

#[test]
fn it_example2_sieve() {
    let Some(r) = run("it_example2") else {
        return;
    };
    // data output cards: (variable, value) pairs; the value of the first pair is the prime
    let primes: Vec<i64> = words(&r.deck("deck_out.dck"))
        .iter()
        .map(|w| int(&w[1]))
        .collect();
    assert_eq!(primes, primes_below(50));
}

#[test]
fn fortransit_example1_sieve() {
    let Some(r) = run("fortransit_example1") else {
        return;
    };
    let primes: Vec<i64> = words(&r.deck("deck_out.dck"))
        .iter()
        .map(|w| int(&w[0]))
        .collect();
    assert_eq!(primes, primes_below(50));
}

#[test]
fn fortransit_example2_matrix_product() {
    let Some(r) = run("fortransit_example2") else {
        return;
    };
    // READ 1,A,B reads A(4,5) then B(5,3), column by column, 7 words per data card
    let data = r.deck("fortransit/fortransit_example_2_data.txt");
    let values: Vec<f64> = words(&data)
        .iter()
        .take(5)
        .flat_map(|w| w[..7].iter().map(float8).collect::<Vec<_>>())
        .collect();
    let a = |i: usize, k: usize| values[k * 4 + i];
    let b = |k: usize, j: usize| values[20 + j * 5 + k];
    // PUNCH 1, SUM, I, J for J = 1..3, I = 1..4
    let out = words(&r.deck("deck_out.dck"));
    assert_eq!(out.len(), 12);
    for (n, w) in out.iter().enumerate() {
        let (i, j) = (n % 4, n / 4);
        assert_eq!((int(&w[1]), int(&w[2])), (i as i64 + 1, j as i64 + 1));
        let want: f64 = (0..5).map(|k| a(i, k) * b(k, j)).sum();
        let got = float8(&w[0]);
        assert!(
            (got - want).abs() <= 1e-6 * want.abs().max(1.0),
            "C({},{}) = {got}, expected {want}",
            i + 1,
            j + 1
        );
    }
}

#[test]
fn fortransit_example3_runs_to_its_stops() {
    let Some(r) = run("fortransit_example3") else {
        return;
    };
    check_outputs_exist(&r);
}

#[test]
fn fortransit_example4_functions() {
    let Some(r) = run("fortransit_example4") else {
        return;
    };
    let out = words(&r.deck("deck_out.dck"));
    // do 1 i=0,20: punch i, a1 = (pi/10)*i, cosf(a1), sinf(a1); then 1111
    let pi = PROGRAM_PI;
    for (i, w) in out.iter().take(21).enumerate() {
        assert_eq!(int(&w[0]), i as i64);
        let a1 = pi / 10.0 * i as f64;
        assert!((float8(&w[1]) - a1).abs() < 1e-6, "a1 at {i}");
        assert!((float8(&w[2]) - a1.cos()).abs() < 5e-7, "cos at {i}");
        assert!((float8(&w[3]) - a1.sin()).abs() < 5e-7, "sin at {i}");
    }
    assert_eq!(int(&out[21][0]), 1111);
    // do 2 i=0,9: punch i, sqrtf(i), its integer part; then 2222
    for (i, w) in out[22..32].iter().enumerate() {
        assert_eq!(int(&w[0]), i as i64);
        let s = (i as f64).sqrt();
        assert!((float8(&w[1]) - s).abs() < 2e-7 * s.max(1.0), "sqrt {i}");
        assert_eq!(int(&w[2]), s.trunc() as i64, "integer part of sqrt {i}");
    }
    assert_eq!(int(&out[32][0]), 2222);
    // maxf(3,1,4,2) = 4, maxf(-3,-1,-4,-2) = -1
    assert_eq!((float8(&out[33][1]), float8(&out[33][2])), (4.0, -1.0));
    assert_eq!(int(&out[34][0]), 3333);
}

#[test]
fn fortransit_example5_card_graphic() {
    let Some(r) = run("fortransit_example5") else {
        return;
    };
    let out = words(&r.deck("deck_out.dck"));
    assert_eq!(out.len(), 21);
    let pi = PROGRAM_PI;
    // intf as the program uses it: the integer part; near an integer the 8-digit arithmetic
    // may land on either side, so both neighbours are accepted there
    let parts = |x: f64| -> Vec<i64> {
        let t = x.trunc() as i64;
        if (x - x.round()).abs() < 1e-5 {
            vec![
                t,
                x.round() as i64,
                x.round() as i64 - x.round().signum() as i64,
            ]
        } else {
            vec![t]
        }
    };
    let pair = |j: i64| -> (i64, i64) {
        match j {
            j if j < 0 => (0, 10i64.pow((10 + j) as u32)),
            0 => (0, 1_000_000_000),
            j => (10i64.pow(j as u32), 1_000_000_000),
        }
    };
    for (i, w) in out.iter().enumerate() {
        let got = [int(&w[0]), int(&w[1]), int(&w[2]), int(&w[3]), int(&w[4])];
        assert_eq!(got[0], i as i64);
        let x = i as f64;
        let c = (x / 20.0 * (2.0 * pi)).cos() * 9.0;
        let s = 9.0 - (100.0 - (x - 10.0) * (x - 10.0)).sqrt() * 1.8;
        let ok12 = parts(c).into_iter().any(|j| pair(j) == (got[1], got[2]));
        let ok34 = parts(s).into_iter().any(|j| pair(j) == (got[3], got[4]));
        assert!(ok12 && ok34, "row {i}: {got:?}");
    }
}

#[test]
fn fds_example_square_roots() {
    let Some(r) = run("fds_example") else {
        return;
    };
    // i650_demo_all.ini: 9 lines, integer 1..9, float 1..9, sqrt 1..9; the last line is
    // "00 0000 0009  50 9000 0000  50 3000 0000"
    let print = r.text("print.txt");
    let lines: Vec<&str> = print.lines().collect();
    assert_eq!(lines.len(), 9);
    assert!(lines[8].starts_with("00 0000 0009  50 9000 0000  50 3000 0000 "));
    // FDS floating point EE MMMMMMMM: M.MMMMMMM × 10^(EE-50)
    let fds = |w: &biquinary::Word| {
        let v = int(w);
        (v % 100_000_000) as f64 * 1e-7 * 10f64.powi((v / 100_000_000) as i32 - 50)
    };
    for (n, w) in words(&r.deck("deck_out.dck")).iter().enumerate() {
        let i = n as f64 + 1.0;
        assert_eq!(int(&w[0]), n as i64 + 1);
        assert_eq!(fds(&w[1]), i);
        assert!((fds(&w[2]) - i.sqrt()).abs() < 1.5e-7, "sqrt({i})");
    }
}

#[test]
fn regional_assembler_listing() {
    let Some(r) = run("regional_assembler") else {
        return;
    };
    // i650_demo_all.ini: "listing is one column, words from 0900-0925, some 1960, 0990, more
    // 1960s, 0401-0411. last line is: 0411  00 0000 0900"
    let print = r.text("print.txt");
    let addresses: Vec<&str> = print.lines().map(|l| &l[2..6]).collect();
    let program: Vec<String> = (900..=925).map(|a| format!("{a:04}")).collect();
    assert_eq!(addresses[..26], program[..]);
    assert!(addresses.contains(&"0990") && addresses.contains(&"1960"));
    assert_eq!(print.lines().last().unwrap().trim(), "0411  00 0000 0900");
    // the program loops over 0401..0411 printing one word per card: 65 (RAL) then 20 (STL) then
    // 71 (WR1), five times
    let ops: Vec<&str> = print.lines().take(26).map(|l| &l[8..10]).collect();
    assert_eq!(ops[0], "70");
    assert_eq!(ops[1..].iter().filter(|&&o| o == "71").count(), 5);
}
