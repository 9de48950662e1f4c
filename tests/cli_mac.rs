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
    assert!(err.contains("bad.mac: card 1, column 14"), "{err}");
    assert!(!deck.exists());
}
