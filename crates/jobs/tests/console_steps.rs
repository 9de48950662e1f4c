//! `punch.echo`, `deck = { print }` and `deck = { delete }` (SIMH `set cdp1 echo`, `carddeck
//! print`, `del`): what reaches the console and the printer file, what is deleted, and the
//! errors for deleting a file the job did not write.

mod common;

use common::{scratch, PROGRAM};
use jobs::console::Captured;

fn run(
    dir: &std::path::Path,
    job: &str,
    console: jobs::Console,
) -> Result<jobs::JobReport, String> {
    std::fs::write(dir.join("prog.dck"), PROGRAM).unwrap();
    std::fs::write(dir.join("src.txt"), "  hello, world? &x\n\n").unwrap();
    let path = dir.join("job.toml");
    std::fs::write(&path, job).unwrap();
    let options = jobs::RunOptions {
        console,
        ..Default::default()
    };
    jobs::run_job(&path, &options).map_err(|f| f.error.to_string())
}

const LOAD_AND_PUNCH: &str = r#"
[[step]]
printer = "print.txt"
[[step]]
deck = { print = "src.txt" }
[[step]]
reader = { decks = ["prog.dck"] }
storage_entry = "7019519999"
start = 8000
[[step]]
punch = { file = "out.dck", print = true, echo = true }
start = 1000
expect = { stop = "programmed", prop = "01", ar = "0001" }
"#;

#[test]
fn echo_shows_each_print_line_and_print_lists_the_deck() {
    let dir = scratch("echo");
    let captured = Captured::new();
    let report = run(&dir, LOAD_AND_PUNCH, captured.console()).unwrap();
    let punched_line = "00 0000 0004  00 0000 0000  00 0000 0000  00 0000 0000  \
                        00 0000 0000  00 0000 0000  00 0000 0000  00 0000 0000  ";
    // carddeck print: upper case, `?` and the 12-0 (`&`) as 0, trailing blanks trimmed; a
    // blank card is an empty line.
    let listing = "  HELLO, WORLD0 0X\n\n";
    assert_eq!(
        captured.text(),
        format!("{listing}{punched_line}\n{punched_line}\n")
    );
    let printed = std::fs::read_to_string(dir.join("print.txt")).unwrap();
    assert_eq!(
        printed,
        format!("  HELLO, WORLD0 0X\r\n\r\n{punched_line}\r\n{punched_line}\r\n")
    );
    assert_eq!(report.steps[3].stop.as_ref().unwrap().kind, "programmed");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn echo_without_print_reaches_only_the_console() {
    let dir = scratch("echo-only");
    let captured = Captured::new();
    let job = LOAD_AND_PUNCH
        .replace("print = true, echo = true", "echo = true")
        .replace("[[step]]\ndeck = { print = \"src.txt\" }\n", "");
    run(&dir, &job, captured.console()).unwrap();
    assert_eq!(captured.text().lines().count(), 2);
    assert_eq!(std::fs::read_to_string(dir.join("print.txt")).unwrap(), "");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn prop_mismatch_fails_the_job() {
    let dir = scratch("prop");
    let job = LOAD_AND_PUNCH.replace("prop = \"01\"", "prop = \"70\"");
    let e = run(&dir, &job, jobs::Console::none()).unwrap_err();
    assert!(e.contains("expected PROP 70, got 01"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn delete_removes_outputs_of_the_job_only() {
    let dir = scratch("delete");
    let job = format!(
        "{LOAD_AND_PUNCH}
[[step]]
detach = [\"punch\"]
[[step]]
deck = {{ split = \"out.dck\", count = 1, into = [\"a.dck\", \"b.dck\"] }}
[[step]]
deck = {{ delete = [\"a.dck\", \"b.dck\"] }}
"
    );
    let report = run(&dir, &job, jobs::Console::none()).unwrap();
    assert!(!dir.join("a.dck").exists() && !dir.join("b.dck").exists());
    assert!(dir.join("out.dck").exists());
    let last = report.steps.last().unwrap();
    assert_eq!(last.removed.len(), 2);
    assert!(report.outputs.iter().all(|o| !o.ends_with("a.dck")));
    let text = report.to_text();
    assert!(
        text.contains("removed") && !text.contains("second part"),
        "{text}"
    );

    for bad in ["prog.dck", "kit:soap/soapII.dck", "never.dck"] {
        let job = format!("[[step]]\ndeck = {{ delete = [\"{bad}\"] }}\n");
        let e = run(&dir, &job, jobs::Console::none()).unwrap_err();
        assert!(
            e.contains("only files an earlier step of this job wrote"),
            "{e}"
        );
        assert!(e.contains("job.toml:2:"), "{e}");
    }
    assert!(dir.join("prog.dck").exists(), "inputs are never deleted");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn deck_step_shapes() {
    let dir = scratch("shapes");
    for (job, want) in [
        (
            "[[step]]\ndeck = { print = \"src.txt\", into = \"x\" }\n",
            "`into` belongs to `join` and `split`",
        ),
        (
            "[[step]]\ndeck = { print = \"src.txt\", join = [\"src.txt\"], into = \"x\" }\n",
            "exactly one of",
        ),
        ("[[step]]\ndeck = { join = [\"src.txt\"] }\n", "need `into`"),
        (
            "[[step]]\ndeck = { print = \"missing.txt\" }\n",
            "missing.txt",
        ),
    ] {
        let e = run(&dir, job, jobs::Console::none()).unwrap_err();
        assert!(e.contains(want), "{job}: {e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
