//! `ibm650 console` as a user drives it: started in a tmux session, commands typed with
//! `send-keys`, the screen captured with `capture-pane` and compared with a reviewed snapshot.
//! The deck is the kit's SOAP II deck: the console starts at the bootstrap (RD 1951 at 8000).
//! A second test feeds the console from a pipe over the kit's SOAP II job.

mod common;

use std::process::Command;

use common::tmux::Tmux;

#[test]
fn console_steps_the_soap_ii_bootstrap_under_tmux() {
    let deck = kit::require!("soap2_example1/input/soap/soapII.dck");
    let cmd = format!(
        "{} console --deck {}",
        env!("CARGO_BIN_EXE_ibm650"),
        deck.display()
    );
    let Some(t) = Tmux::start(&cmd) else { return };
    let first = t.wait(|s| s.trim_end().ends_with("650>"));
    assert!(first.contains("IBM 650 console"), "{first}");
    assert!(first.contains("PROGRAM REGISTER"), "{first}");
    // one step: the console's RD 1951 9999 reads the first (load) card and goes to 1951
    let s = t.command("step");
    assert!(s.contains("next 1951"), "{s}");
    insta::assert_snapshot!("console_after_one_step", s);
    // a breakpoint at the start of SOAP II, go, examine and the cards
    let s = t.command("break 1000");
    assert!(s.contains("break at 1000"), "{s}");
    let s = t.command("go");
    assert!(
        s.contains("Programmed Stop") || s.contains("stopped by"),
        "{s}"
    );
    let s = t.command("examine 1951 3");
    assert_eq!(s.lines().filter(|l| l.starts_with("195")).count(), 3, "{s}");
    let s = t.command("cards");
    assert!(s.contains("card(s) in the hopper"), "{s}");
    // the STOP key: a program that loops (NOP 0000 0100 at 0100; SIMH's idle detector stops
    // the same loop at 0000 by itself) stopped with Ctrl-C
    t.command("deposit 0100 0000000100+");
    t.command("deposit ar 0100");
    t.keys(&["C-l"]);
    t.wait(|s| s.trim() == "650>");
    t.keys(&["go", "Enter"]);
    // the console says so once it has left the line editor (Ctrl-C is then a signal)
    t.wait(|s| s.contains("running (Ctrl-C is the STOP key)"));
    t.keys(&["C-c"]);
    let s = t.wait(|s| s.trim_end().ends_with("650>") && s.contains("stopped by"));
    assert!(s.contains("stopped by the STOP key, before 0100"), "{s}");
    t.keys(&["quit", "Enter"]);
}

/// Over a job: the job runs up to its last run step, the console takes over before its START
/// (commands from a pipe, as a script would give them).
#[test]
fn console_over_the_soap_ii_job_from_a_pipe() {
    use std::io::Write;
    kit::require!("soap2_example1/expected_steps.json");
    let listing = kit::require!("soap2_example1/output/print.txt");
    let job =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/jobs/soap2_example1.toml");
    let out = std::env::temp_dir().join(format!("ibm650-console-job-{}", std::process::id()));
    let mut child = Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .arg("console")
        .arg(&job)
        .arg("--out")
        .arg(&out)
        .arg("--symbols")
        .arg(&listing)
        .env("IBM650_KIT", kit::decks_dir().unwrap())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"disasm 1000 1\nstep 3\nexamine ar\nquit\n")
        .unwrap();
    let o = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        text.contains("at step 4 (Run assembled program), before its START"),
        "{text}"
    );
    // the example's first instruction, with SOAP II's own listing for names and cards
    assert!(
        text.contains("1000 START 0000000004+  NOP 0000 0004"),
        "{text}"
    );
    assert!(text.contains("print.txt:15"), "{text}");
    // NOP, RAU ONE, STU P0001: three steps from 1000 lead to 0030 (MPY A)
    assert!(text.contains("ar: 0030"), "{text}");
    let _ = std::fs::remove_dir_all(&out);
}
