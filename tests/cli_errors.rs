//! Bad input and failing jobs through the `ibm650` binary: each gives one clear error naming the
//! file (and line/column where it applies), a non-zero exit code (2 for bad input, 1 for a job
//! that ran but failed), and leaves no output file behind, half-written or otherwise.

mod common;

use common::{ibm650, stderr, stdout, Scratch};

/// Run a job written into a scratch folder, outputs to `out/`.
fn run_job(s: &Scratch, job: &str, extra: &[&str]) -> std::process::Output {
    let path = s.write("job.toml", job);
    let out = s.join("out");
    let mut args: Vec<&dyn AsRef<std::ffi::OsStr>> = vec![&"run", &path, &"--out", &out];
    for e in extra {
        args.push(e);
    }
    ibm650(&args)
}

/// The one error line on stderr.
fn error_line(o: &std::process::Output) -> String {
    let e = stderr(o);
    let lines: Vec<&str> = e.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "one error line expected, got:\n{e}");
    lines[0].to_string()
}

const LOOP_STEP: &str = "[[step]]\nname = \"loop\"\nstorage_entry = \"0000008000\"\nstart = 8000\n";

#[test]
fn malformed_deck_line_names_deck_file_line_and_column() {
    let s = Scratch::new("bad-deck");
    s.write("bad.dck", "0000000001\n~raw00010002x003\n");
    let o = run_job(
        &s,
        "[[step]]\nprinter = \"print.txt\"\n[[step]]\nreader = { decks = [\"bad.dck\"] }\nstart = 8000\n",
        &[],
    );
    assert_eq!(o.status.code(), Some(2));
    let e = error_line(&o);
    assert!(e.contains("bad.dck:2:13: error: malformed deck"), "{e}");
    assert!(e.contains("not an octal digit"), "{e}");
    assert!(s.files_in("out").is_empty(), "{:?}", s.files_in("out"));
}

#[test]
fn unknown_wiring_in_a_job_names_the_line() {
    let s = Scratch::new("wiring");
    let o = run_job(
        &s,
        "[machine]\ndrum = 2000\n[[step]]\nreader = { wiring = \"9word\" }\n",
        &[],
    );
    assert_eq!(o.status.code(), Some(2));
    let e = error_line(&o);
    assert!(
        e.contains("job.toml:4:21: error: unknown wiring \"9word\""),
        "{e}"
    );
    assert!(s.files_in("out").is_empty());
}

#[test]
fn unknown_wiring_on_the_command_line() {
    let s = Scratch::new("wiring-cli");
    let deck = s.write("a.dck", "0000000001\n");
    let o = ibm650(&[&"deck", &"list", &deck, &"--wiring", &"9word"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("unknown wiring \"9word\""),
        "{}",
        stderr(&o)
    );
    // clap's own errors have the same form as every other error
    assert!(
        stderr(&o).starts_with("ibm650: error: invalid value '9word'"),
        "{}",
        stderr(&o)
    );
    let o = ibm650(&[&"run", &"--bogus", &"x.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("ibm650: error: unexpected argument '--bogus'"),
        "{}",
        stderr(&o)
    );
    let o = ibm650(&[&"--version"]);
    assert!(o.status.success());
}

#[test]
fn bad_toml_names_line_and_column() {
    let s = Scratch::new("toml");
    let o = run_job(&s, "[machine]\ndrum = 2000\n[[step]\nstart = 8000\n", &[]);
    assert_eq!(o.status.code(), Some(2));
    let e = error_line(&o);
    assert!(e.contains("job.toml:3:"), "{e}");
    let o = run_job(&s, "[[step]]\nstrat = 8000\n", &[]);
    assert_eq!(o.status.code(), Some(2));
    let e = error_line(&o);
    assert!(
        e.contains("job.toml:2:1: error: unknown field `strat`"),
        "{e}"
    );
    // a tab inside a quoted value is shown escaped, never sent raw (fuzzer finding)
    let o = run_job(&s, "[[step]]\ndetach = [\"punc\th\"]\n", &[]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("job.toml:2:11: error: unknown variant `punc\\th`"),
        "{e}"
    );
    assert!(!e.contains('\t'), "{e:?}");
    let o = run_job(&s, "[machine]\ndrum = 3000\n", &[]);
    let e = error_line(&o);
    assert!(
        e.contains("job.toml:2:8:") && e.contains("1000, 2000 or 4000"),
        "{e}"
    );
    assert!(s.files_in("out").is_empty());
}

#[test]
fn missing_deck_names_the_job_line_and_writes_nothing() {
    let s = Scratch::new("missing");
    let o = run_job(
        &s,
        "[[step]]\nprinter = \"print.txt\"\nstart = 8000\n[[step]]\nreader = { decks = [\"nope.dck\"] }\n",
        &[],
    );
    assert_eq!(o.status.code(), Some(2));
    let e = error_line(&o);
    assert!(e.contains("job.toml:5:21: error: cannot read"), "{e}");
    assert!(e.contains("nope.dck"), "{e}");
    assert!(s.files_in("out").is_empty(), "{:?}", s.files_in("out"));
}

#[test]
fn missing_job_file() {
    let o = ibm650(&[&"run", &"/no/such/job.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(error_line(&o).contains("/no/such/job.toml: cannot read"));
}

#[test]
fn failed_expect_exits_1_and_says_what_differs() {
    let s = Scratch::new("expect");
    let o = run_job(
        &s,
        "[[step]]\nname = \"stop\"\nprinter = \"print.txt\"\nstorage_entry = \"0100008000\"\nstart = 8000\nexpect = { stop = \"hopper-empty\", ar = 1 }\n",
        &[],
    );
    assert_eq!(o.status.code(), Some(1));
    let e = error_line(&o);
    assert!(e.contains("job.toml:6:10: error: step 1 (stop): expected stop hopper-empty, got programmed; AR 0001, got 0000"), "{e}");
    // The step ran: its report is printed and its (whole) printer file written.
    assert!(
        stdout(&o).contains("step 1 stop: programmed stop at 8000"),
        "{}",
        stdout(&o)
    );
    assert_eq!(s.files_in("out"), vec!["print.txt"]);
}

#[test]
fn runaway_program_is_stopped_by_the_limit() {
    let s = Scratch::new("limit");
    let o = run_job(&s, LOOP_STEP, &["--max-instructions", "5000"]);
    assert_eq!(o.status.code(), Some(1));
    let e = error_line(&o);
    assert!(
        e.contains("job.toml:1:1: error: step 1 (loop): stopped after 5000 instructions")
            && e.contains("--max-instructions")
            && e.contains("looping"),
        "{e}"
    );
    // Expecting the limit makes it a success.
    let job = format!("{LOOP_STEP}expect = {{ stop = \"limit\" }}\n");
    let o = run_job(&s, &job, &["--max-instructions", "100", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["steps"][0]["instructions"], 100);
    assert_eq!(v["steps"][0]["stop"]["kind"], "limit");
}

#[test]
fn kit_paths_are_read_only() {
    let s = Scratch::new("kit-ro");
    let o = run_job(&s, "[[step]]\nprinter = \"kit:print.txt\"\n", &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        error_line(&o).contains("job.toml:2:11: error: \"kit:print.txt\": kit files are read-only")
    );
}

#[test]
fn step_shape_errors_name_the_step() {
    let s = Scratch::new("shape");
    let o = run_job(
        &s,
        "[[step]]\nstart = 1000\n\n[[step]]\nstart = 1000\ngo = true\n",
        &[],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(error_line(&o).contains("job.toml:4:1: error: a step has both `start` and `go`"));
    let o = run_job(
        &s,
        "[[step]]\ndeck = { join = [\"a\"], into = \"b\" }\nstart = 1000\n",
        &[],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(error_line(&o)
        .contains("job.toml:2:8: error: a step with `deck` does only the deck operation"));
    let o = run_job(&s, "[[step]]\nexpect = { stop = \"halt\" }\n", &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(error_line(&o)
        .contains("job.toml:2:10: error: `expect` needs a step that runs the machine"));
    assert!(s.files_in("out").is_empty());
}

#[test]
fn a_source_byte_that_is_not_utf8_is_named_by_value_and_place() {
    // issue 10 §4: never a replacement character ('\u{fffd}') in a message
    let s = Scratch::new("not-utf8");
    for (name, text, what) in [
        (
            "p.mac",
            &b"C A COMMENT\n      X = \xff\n"[..],
            "a MAC source",
        ),
        ("s.soap", &b"blr 1000 \xff999\n"[..], "a SOAP source"),
    ] {
        let src = s.join(name);
        std::fs::write(&src, text).unwrap();
        let out = s.join("out.dck");
        let cmd = if name.ends_with(".mac") {
            "mac"
        } else {
            "soap"
        };
        let o = ibm650(&[&cmd, &src, &"-o", &out]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        let e = error_line(&o);
        assert!(
            e.contains(": error: byte \\xff is not UTF-8 text") && e.contains(what),
            "{e}"
        );
        assert!(!e.contains('\u{fffd}'), "{e}");
        assert!(!out.exists());
    }
}

#[test]
fn every_deck_command_warns_about_unreadable_characters_and_fails_under_strict() {
    let s = Scratch::new("deck-strict");
    let deck = s.join("d.dck");
    std::fs::write(&deck, b"0000000001\xff\n").unwrap();
    for cmd in ["list", "show", "disasm"] {
        let o = ibm650(&[&"deck", &cmd, &deck]);
        assert_eq!(o.status.code(), Some(0), "{cmd}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("d.dck:1:11: warning: byte \\xff is not a card character"),
            "{cmd}: {}",
            stderr(&o)
        );
        let o = ibm650(&[&"deck", &cmd, &deck, &"--strict"]);
        assert_eq!(o.status.code(), Some(2), "{cmd} --strict");
        assert!(
            error_line(&o).contains("d.dck:1:11: error: malformed deck"),
            "{cmd}"
        );
    }
}
