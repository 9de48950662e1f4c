//! Runaway programs stay bounded (issue 10 §3): a program that punches forever is stopped by
//! `--max-cards` with its own stop kind (the punch file holds exactly the first N cards, written
//! while the machine ran), one that loops forever by `--timeout` (stop kind `timeout`), and
//! Ctrl-C leaves neither a half-written output nor a temporary file; `mac --run` and `simh` are
//! bounded the same way.

mod common;

use common::{ibm650, stderr, stdout, Scratch};

/// A job whose program punches forever: PCH 0027 with IA 8000, executed from the console's
/// storage-entry switches.
const PUNCH_FOREVER: &str = "[[step]]\nname = \"punch forever\"\npunch = { file = \"p.dck\", wiring = \"8word\" }\nstorage_entry = \"7100278000\"\nstart = 8000\n";

/// A job whose program loops forever without punching (NOP 8000 8000).
const LOOP_FOREVER: &str =
    "[[step]]\nname = \"loop\"\nstorage_entry = \"0080008000\"\nstart = 8000\n";

#[test]
fn max_cards_stops_a_punching_loop_with_its_own_stop_kind() {
    let s = Scratch::new("runaway-cards");
    let j = s.write("j.toml", PUNCH_FOREVER);
    let o = ibm650(&[&"run", &j, &"--max-cards", &"25000", &"--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["steps"][0]["stop"]["kind"], "card-limit");
    // one card per instruction here: stopped at the very punch of card 25001, not a piece later
    assert_eq!(v["steps"][0]["instructions"], 25001);
    let err = stderr(&o);
    assert!(err.contains("stopped after punching 25000 cards"), "{err}");
    assert!(err.contains("--max-cards"), "{err}");
    let p = std::fs::read_to_string(s.join("p.dck")).unwrap();
    assert_eq!(p.lines().count(), 25000);
    assert!(!common::Scratch::files_in(&s, ".")
        .iter()
        .any(|n| n.ends_with(".tmp")));
    // expected, it is not an error
    let j = s.write(
        "k.toml",
        &format!("{PUNCH_FOREVER}expect = {{ stop = \"card-limit\" }}\n"),
    );
    let o = ibm650(&[&"run", &j, &"--max-cards", &"10"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("card-limit stop"), "{}", stdout(&o));
}

#[test]
fn timeout_stops_an_endless_loop_with_its_own_stop_kind() {
    let s = Scratch::new("runaway-time");
    let j = s.write("j.toml", LOOP_FOREVER);
    let o = ibm650(&[
        &"run",
        &j,
        &"--timeout",
        &"0.2",
        &"--max-instructions",
        &"100000000000",
        &"--json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["steps"][0]["stop"]["kind"], "timeout");
    assert!(stderr(&o).contains("(--timeout)"), "{}", stderr(&o));
    for bad in ["0", "-1", "soon", "nan"] {
        let o = ibm650(&[&"run", &j, &"--timeout", &bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(stderr(&o).starts_with("ibm650: error:"), "{}", stderr(&o));
    }
}

#[test]
fn a_run_in_pieces_is_the_run_uncut() {
    // the SOAP II example job: the same instructions and word times as SIMH (expect in the job)
    // although the machine now runs in pieces between which its punch is drained
    kit::require!("soap2_example1/input/soap/soapII.dck");
    let s = Scratch::new("runaway-pieces");
    let o = ibm650(&[
        &"run",
        &common::job("soap2_example1.toml"),
        &"--out",
        &s.path,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[cfg(target_os = "linux")]
#[test]
fn ctrl_c_leaves_no_temporary_and_no_partial_output() {
    let s = Scratch::new("runaway-int");
    let j = s.write("j.toml", PUNCH_FOREVER);
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .args(["run", "--max-cards", "1000000000000"])
        .arg(&j)
        .stderr(std::process::Stdio::piped())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // wait (bounded) until the punch file's temporary exists and has grown
    let mut seen = false;
    for _ in 0..600 {
        let grown = std::fs::read_dir(&s.path).unwrap().flatten().any(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            n.ends_with(".tmp") && e.metadata().map(|m| m.len() > 100_000).unwrap_or(false)
        });
        if grown {
            seen = true;
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let kill = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    assert!(seen, "the punch file was not streamed to its temporary");
    assert_eq!(out.status.code(), Some(130));
    assert!(String::from_utf8_lossy(&out.stderr).contains("interrupted"));
    let left = s.files_in(".");
    assert_eq!(left, ["j.toml"], "left behind: {left:?}");
}

/// A MAC program that never reaches its STOP.
const MAC_LOOP: &str =
    "      INTEGER I\n      I = 0\n   10 I = I + 1\n      GO TO 10\n      STOP\n";

#[test]
fn mac_run_says_why_it_stopped_on_stderr() {
    let s = Scratch::new("runaway-mac");
    let src = s.write("loop.mac", MAC_LOOP);
    let o = ibm650(&[&"mac", &src, &"--run", &"--max-instructions", &"5000"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains(
            "stopped after 5000 instructions: the limit (--max-instructions 5000) was reached"
        ),
        "{err}"
    );
    assert!(stdout(&o).contains("stop: limit"), "{}", stdout(&o));
    let o = ibm650(&[
        &"mac",
        &src,
        &"--run",
        &"--timeout",
        &"0.2",
        &"--max-instructions",
        &"100000000000",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("(--timeout)"), "{}", stderr(&o));
    assert!(stdout(&o).contains("stop: timeout"), "{}", stdout(&o));
}

#[test]
fn mac_run_bounds_a_program_punching_forever() {
    // `mac --run` streams its cards; --max-cards still stops a program punching forever
    let s = Scratch::new("runaway-mac-cards");
    let src = s.write(
        "punch.mac",
        "      X = 1\n    5 PUNCH X\n      GO TO 5\n      STOP\n",
    );
    let deck = s.join("p.dck");
    let o = ibm650(&[
        &"mac",
        &src,
        &"--run",
        &"--max-cards",
        &"7",
        &"--punch",
        &deck,
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("stopped after punching 7 cards: the limit (--max-cards 7) was reached"),
        "{err}"
    );
    let out = stdout(&o);
    assert!(
        out.contains("card    7: 1\nstop: card-limit (IC: "),
        "{out}"
    );
    assert!(!out.contains("card    8"), "{out}");
    let punched = std::fs::read_to_string(&deck).unwrap();
    assert_eq!(punched.lines().count(), 7);
}

#[test]
fn simh_scripts_are_bounded_too() {
    let s = Scratch::new("runaway-simh");
    let punch = s.write(
        "punch.ini",
        "set cpu 2k\nset cdp1 wiring=8word\natt cdp1 -n p.dck\nd csw 7100278000\nd ar 8000\ngo\n\
         echo the script goes on\n",
    );
    let o = ibm650(&[&"simh", &punch, &"--max-cards", &"5"]);
    let err = stderr(&o);
    assert!(err.contains("punch.ini:6:1: `go`"), "{err}");
    assert!(err.contains("stopped after punching 5 cards"), "{err}");
    // the script went on after the stopped `go`, as SIMH's does, but exits 1, not 0
    assert!(stdout(&o).contains("the script goes on"), "{}", stdout(&o));
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("a run was stopped by --max-cards: exit status 1"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(s.join("p.dck"))
            .unwrap()
            .lines()
            .count(),
        5
    );
    let looping = s.write("loop.ini", "d csw 0080008000\nd ar 8000\ngo\ngo\n");
    let o = ibm650(&[
        &"simh",
        &looping,
        &"--timeout",
        &"0.2",
        &"--max-instructions",
        &"100000000000",
    ]);
    let err = stderr(&o);
    assert!(err.contains("loop.ini:3:1: `go`"), "{err}");
    assert!(err.contains("loop.ini:4:1: `go`"), "{err}");
    assert!(err.contains("(--timeout)"), "{err}");
    assert_eq!(o.status.code(), Some(1), "{err}");
}

#[test]
fn simh_exit_status_after_a_command_line_limit() {
    let s = Scratch::new("runaway-simh-status");
    let run = |name: &str, text: &str, args: &[&str]| {
        let script = s.write(name, text);
        let mut all: Vec<&dyn AsRef<std::ffi::OsStr>> = vec![&"simh", &script];
        all.extend(args.iter().map(|a| a as &dyn AsRef<std::ffi::OsStr>));
        let o = ibm650(&all);
        (o.status.code(), stderr(&o))
    };
    let loop_go = "d csw 0080008000\nd ar 8000\ngo\n";
    // the script's own `exit N` wins over the 1
    let (code, err) = run(
        "exit3.ini",
        &format!("{loop_go}exit 3\n"),
        &["--max-instructions", "1000"],
    );
    assert_eq!(code, Some(3), "{err}");
    // --max-instructions without a runlimit of the script: 1
    let (code, err) = run("mi.ini", loop_go, &["--max-instructions", "1000"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("stopped by --max-instructions"), "{err}");
    // the script's own runlimit is SIMH's: the script decides (0 here)
    let (code, err) = run("rl.ini", &format!("runlimit 1000\n{loop_go}"), &[]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("Run time limit exhausted"), "{err}");
    // a script that loops without running the machine is stopped 1 s after --timeout
    let (code, err) = run("goto.ini", ":top\ngoto top\n", &["--timeout", "0.1"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("goto.ini:2:1: `goto top`: the script was still running 1 s after --timeout: stopped here"),
        "{err}"
    );
}

#[test]
fn trajectory_timeout_is_its_own_stop() {
    let o = ibm650(&[&"trajectory", &"--timeout", &"0.01"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("(--timeout)"), "{}", stderr(&o));
}
