//! `ibm650 soap` and `ibm650 deck disasm` as a user runs them: the deck and the 407 listing must
//! be byte-identical to what SOAP II punched and printed on SIMH (the kit's reference outputs).

use std::path::Path;
use std::process::Command;

fn ibm650() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ibm650"))
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ibm650-cli-soap-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn soap_assembles_the_kit_example_byte_identically() {
    let src = kit::require!("soap2_example1/input/soap/soap_example_1_src.txt");
    let ref_deck = kit::require!("soap2_example1/output/deck_out.dck");
    let ref_print = kit::require!("soap2_example1/output/print.txt");
    let dir = temp_dir("example");
    let (deck, print) = (dir.join("deck_out.dck"), dir.join("print.txt"));
    let status = ibm650()
        .arg("soap")
        .arg(&src)
        .arg("-o")
        .arg(&deck)
        .arg("--print")
        .arg(&print)
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(
        std::fs::read(&deck).unwrap(),
        std::fs::read(ref_deck).unwrap()
    );
    // The reference print.txt holds SOAP's listing followed by the run stage's 8WORD lines.
    let ours = std::fs::read(&print).unwrap();
    let reference = std::fs::read(ref_print).unwrap();
    assert!(!ours.is_empty());
    assert_eq!(&reference[..ours.len()], &ours[..]);
}

#[test]
fn soap_assembles_its_own_source_byte_identically() {
    let src = kit::require!("soap2_build_from_source/input/soap/soap_src.txt");
    let ref_deck = kit::require!("soap2_build_from_source/output/deck_out.dck");
    let dir = temp_dir("self");
    let deck = dir.join("deck_out.dck");
    let status = ibm650()
        .arg("soap")
        .arg(&src)
        .arg("-o")
        .arg(&deck)
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(
        std::fs::read(&deck).unwrap(),
        std::fs::read(ref_deck).unwrap()
    );
}

#[test]
fn disasm_lists_every_loaded_word() {
    let deck = kit::require!("soap2_example1/output/deck_out.dck");
    let out = ibm650()
        .args(["deck", "disasm"])
        .arg(&deck)
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    // The example's first instruction: START NOP 0000 SETX at 1000 (SETX = 0004).
    assert!(text.contains("equstart  1000"), "{text}");
    assert!(
        text.lines()
            .any(|l| l.contains("nop") && l.contains("setx")),
        "{text}"
    );
}

#[test]
fn soap_missing_source_is_one_clear_error_and_writes_nothing() {
    let dir = temp_dir("missing");
    let deck = dir.join("out.dck");
    let out = ibm650()
        .arg("soap")
        .arg(Path::new("/nonexistent/src.txt"))
        .arg("-o")
        .arg(&deck)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("/nonexistent/src.txt"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!deck.exists());
}

#[test]
fn soap_halt_is_reported_and_exits_1() {
    // 401 distinct symbols: SOAP II stops with 0111 (symbol table full).
    let mut src = String::new();
    for k in 0..401 {
        src.push_str(&format!("{:42}s{k:<4}nop 0000  0000\n", ""));
    }
    let dir = temp_dir("halt");
    let (file, deck) = (dir.join("full.txt"), dir.join("out.dck"));
    std::fs::write(&file, src).unwrap();
    let out = ibm650()
        .arg("soap")
        .arg(&file)
        .arg("-o")
        .arg(&deck)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("halted"));
    // The cards punched before the halt are kept, as on the real machine.
    assert_eq!(std::fs::read_to_string(&deck).unwrap().lines().count(), 400);
}
