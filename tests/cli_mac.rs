//! `ibm650 mac` as a user runs it: compile, assemble with the host SOAP II, load with the runtime
//! library and run on the emulator in one go; and the compile-error path.

use std::process::Command;

fn ibm650() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ibm650"))
}

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ibm650-cli-mac-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// One unit in the 8th significant digit of `x` (the 653's mantissa has 8 digits).
fn ulp(x: f64) -> f64 {
    10f64.powf(x.abs().log10().floor() - 7.0)
}

/// The Newton example on the emulator: the library's SQRT is within 1 unit in the 8th digit of
/// f64's sqrt; Newton's iteration, itself rounded to 8 digits at every step, within 2.
#[test]
fn mac_run_newton_square_roots() {
    let dir = temp_dir("newton");
    let punch = dir.join("out.dck");
    let out = ibm650()
        .arg("mac")
        .arg(root().join("programs/examples/newton.mac"))
        .arg("--run")
        .arg("--data")
        .arg(root().join("programs/examples/newton.dat"))
        .arg("--punch")
        .arg(&punch)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut rows = 0;
    for line in text.lines().filter(|l| l.starts_with("card")) {
        let v: Vec<f64> = line
            .split(':')
            .nth(1)
            .unwrap()
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        let (a, newton, library) = (v[0], v[1], v[3]);
        let exact = a.sqrt();
        for (got, units) in [(library, 1.0), (newton, 2.0)] {
            let err = (got - exact).abs() / ulp(exact);
            assert!(
                err <= units,
                "sqrt({a}) = {got}, f64 {exact}: {err:.2} units"
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 8, "{text}");
    assert!(text.contains("stop: programmed"), "{text}");
    assert_eq!(std::fs::read_to_string(&punch).unwrap().lines().count(), 8);
}

/// `-o` writes a load deck (library + program) that the job runner can load and start at 0000.
#[test]
fn mac_output_deck_is_a_load_deck() {
    let dir = temp_dir("deck");
    let deck = dir.join("poly.dck");
    let status = ibm650()
        .arg("mac")
        .arg(root().join("programs/examples/poly.mac"))
        .arg("-o")
        .arg(&deck)
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&deck).unwrap();
    let cards = cards::Deck::parse(text.as_bytes()).unwrap();
    assert!(cards.cards.len() > 10);
    // Every card is a 1-word SOAP load card or a non-generating card.
    assert!(text
        .lines()
        .all(|l| l.starts_with("6I1954195C") || l.starts_with("0?0000800?")));
}

/// A syntax error: one line per error naming file, card and column; exit 2; nothing written.
#[test]
fn mac_compile_errors_name_card_and_column() {
    let dir = temp_dir("bad");
    let (src, deck) = (dir.join("bad.mac"), dir.join("bad.dck"));
    std::fs::write(&src, "      X = 1 +\n      Y = 2\n").unwrap();
    let out = ibm650()
        .arg("mac")
        .arg(&src)
        .arg("-o")
        .arg(&deck)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.mac:1:14: error: "), "{err}");
    assert!(!deck.exists());
}

/// A small program: one statement with code worth listing and tracing.
const SMALL: &str = "      X = 2.0\n      Y = X*X + 1.0\n      PUNCH Y\n      STOP\n";

fn mac_run(
    dir: &std::path::Path,
    name: &str,
    source: &str,
    extra: &[&str],
) -> (i32, String, String) {
    let src = dir.join(name);
    std::fs::write(&src, source).unwrap();
    let out = ibm650()
        .arg("mac")
        .arg(&src)
        .arg("--run")
        .args(extra)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// `mac --run` prints the words each PUNCH produced (a 0 it punched too, not the padding), as
/// plain decimal numbers; a PRINT card shows its tag.
#[test]
fn mac_run_prints_only_the_punched_words_readably() {
    let dir = temp_dir("punch-words");
    let (code, out, err) = mac_run(
        &dir,
        "p.mac",
        "      X = SQRT(5000.0)\n      PUNCH X, -1, 0\n      PUNCH 0.5\n      PRINT X\n      STOP\n",
        &[],
    );
    assert_eq!(code, 0, "{out}{err}");
    let cards: Vec<&str> = out.lines().filter(|l| l.starts_with("card")).collect();
    assert_eq!(cards[0], "card    1: 70.710678  -1  0");
    assert_eq!(cards[1], "card    2: 0.5");
    assert_eq!(cards[2], "card    3: PRINT (card 4):  70.710678");
}

/// A stop that is not the program's STOP names the source card and statement.
#[test]
fn mac_stops_name_the_source_card_and_statement() {
    let dir = temp_dir("source-stops");
    let (code, out, _) = mac_run(
        &dir,
        "dom.mac",
        "      X = -4.0\n      Y = SQRT(X)\n      PUNCH Y\n      STOP\n",
        &[],
    );
    assert_eq!(code, 1, "{out}");
    let src = dir.join("dom.mac");
    let want = format!("called from {}:2 (Y = SQRT(X))", src.display());
    assert!(out.contains(&want), "{out}");
    let (code, out, _) = mac_run(
        &dir,
        "loop.mac",
        "      X = 1.0\n   10 X = X + 1.0\n      GO TO 10\n",
        &["--max-instructions", "1000"],
    );
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("stop: limit"), "{out}");
    let src = dir.join("loop.mac");
    assert!(
        out.contains(&format!("stopped at {}:", src.display())),
        "{out}"
    );
}

/// The listing gives each SOAP card its drum location and each statement its addresses.
#[test]
fn mac_listing_has_drum_addresses() {
    let dir = temp_dir("listing");
    let src = dir.join("l.mac");
    std::fs::write(&src, SMALL).unwrap();
    let listing = dir.join("l.lst");
    let out = ibm650()
        .arg("mac")
        .arg(&src)
        .arg("--listing")
        .arg(&listing)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&listing).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let y = lines
        .iter()
        .position(|l| l.contains("Y = X*X + 1.0"))
        .unwrap();
    assert!(lines[y + 1].trim_start().starts_with("drum 0"), "{text}");
    // every SOAP card of the statement has its 4-digit location
    let card = lines[y + 2];
    assert!(
        card.starts_with("    0") && card.as_bytes()[8] == b' ',
        "{text}"
    );
}

/// `mac --run --trace` shows the statement of each traced instruction; `--break` stops there.
#[test]
fn mac_run_trace_and_break_show_the_source() {
    let dir = temp_dir("trace");
    let trace = dir.join("t.jsonl");
    let (code, out, err) = mac_run(
        &dir,
        "t.mac",
        SMALL,
        &[
            "--trace",
            trace.to_str().unwrap(),
            "--trace-format",
            "jsonl",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("card    1: 5"), "{out}");
    let text = std::fs::read_to_string(&trace).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert!(lines.len() > 10);
    assert!(
        lines.iter().any(|l| l["statement"] == "Y = X*X + 1.0"),
        "{}",
        &text[..text.len().min(2000)]
    );
    let untraced = mac_run(
        &dir,
        "t.mac",
        &std::fs::read_to_string(dir.join("t.mac")).unwrap(),
        &[],
    );
    assert_eq!(untraced.1, out, "the same run with and without the trace");
    let (code, out, _) = mac_run(&dir, "t.mac", SMALL, &["--break-op", "WR1"]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("stop: break"), "{out}");
    assert!(out.contains("op-code breakpoint 71"), "{out}");
}

/// A floating result beyond the 653's range: the 653 wraps the characteristic and goes on
/// (MACHINE.md §2.8), and compiled code does not test the overflow indicator, so the value
/// punched is wrong; `mac --run` says so on stderr (the run itself ended at its STOP: exit 0).
/// A program without overflow gets no such warning.
#[test]
fn mac_run_warns_when_the_overflow_indicator_is_on_at_the_end() {
    let dir = temp_dir("overflow");
    let (code, out, err) = mac_run(
        &dir,
        "o.mac",
        "      X = 1.0E40\n      Y = X*X\n      PUNCH Y\n      STOP\n",
        &[],
    );
    assert_eq!(code, 0, "{out}{err}");
    // 1e80 with its characteristic wrapped modulo 100: the 653's result, not 1e80
    let card = out.lines().find(|l| l.starts_with("card")).unwrap();
    assert_eq!(card, "card    1: 1e-20");
    assert!(
        err.contains("o.mac: the overflow indicator is on at the end of the run"),
        "{err}"
    );
    let (code, out, err) = mac_run(&dir, "s.mac", SMALL, &[]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(!err.contains("overflow"), "{err}");
}
