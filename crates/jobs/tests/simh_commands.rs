//! `jobs::simh`: every command of the SIMH subset, on small scripts written here (the kit's own
//! scripts are run in the workspace's `tests/simh_scripts.rs`). What the scripts show is
//! captured from the console; the files they write are read back.

mod common;

use common::{scratch, PROGRAM};
use jobs::console::Captured;
use jobs::simh::{run_script, Outcome, ScriptError, ScriptOptions};
use std::path::{Path, PathBuf};

struct Run {
    outcome: Result<Outcome, ScriptError>,
    shown: String,
    notes: String,
    dir: PathBuf,
}

impl Run {
    fn ok(&self) -> &Outcome {
        self.outcome
            .as_ref()
            .unwrap_or_else(|e| panic!("{e}\n{}", self.shown))
    }

    fn lines(&self) -> Vec<&str> {
        self.shown.lines().collect()
    }

    fn file(&self, rel: &str) -> String {
        std::fs::read_to_string(self.dir.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
    }
}

/// Write `files` (name, text) into a scratch folder and run `main.ini` there with `args`.
fn run_with(tag: &str, files: &[(&str, &str)], args: &[&str], batch: bool, answers: &str) -> Run {
    let dir = scratch(tag);
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, text).unwrap();
    }
    let (shown, notes) = (Captured::new(), Captured::new());
    let options = ScriptOptions {
        batch,
        console: shown.console(),
        notes: notes.console(),
        answers: Some(Box::new(std::io::Cursor::new(answers.as_bytes().to_vec()))),
        ..ScriptOptions::default()
    };
    let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    let outcome = run_script(&dir.join("main.ini"), &args, options);
    Run {
        outcome,
        shown: shown.text(),
        notes: notes.text(),
        dir,
    }
}

fn run(tag: &str, script: &str) -> Run {
    run_with(
        tag,
        &[("main.ini", script), ("prog.dck", PROGRAM)],
        &[],
        true,
        "",
    )
}

#[test]
fn set_cpu_changes_the_drum_and_options() {
    let r = run(
        "cpu",
        "set cpu 2k\nd 1999 5\nex 1999\nset cpu 1k\nex 1999\nset cpu 4k\nd 3999 -7\nex 3999\n\
         set cpu StorageUnit, tle\nset cpu fast\nset cpu realtime\nset cpu debug=cmd;data;detail\n",
    );
    assert_eq!(r.ok().failed_commands, 1, "1999 is not on a 1000-word drum");
    assert_eq!(r.lines(), ["1999:\t0000000005+", "3999:\t0000000007-"]);
    assert!(r.notes.contains("main.ini:5:"), "{}", r.notes);
    assert!(
        r.notes
            .contains("note: `set cpu debug=cmd;data;detail` ignored"),
        "{}",
        r.notes
    );
    let r = run("cpu-bad", "set cpu 3k\n");
    let e = r.outcome.unwrap_err();
    assert!(e.message.contains("CPU option"), "{e}");
}

#[test]
fn deposit_and_examine_registers() {
    let r = run(
        "regs",
        "d csw 70 1951 9999\nex csw\nd ar 8000\nex ar\nd dist -01 0000 9999\nex dist\n\
         dep accup 5\nd acclo 6\nex accup acclo\nd ov 1\nd cswps 0\nd cswos 1\nex ov,cswps,cswos\n\
         reset\nex ar\nd ar 10000\nd zz 1\n",
    );
    assert_eq!(
        r.lines(),
        [
            "CSW:\t7019519999+",
            "AR:\t08000",
            "DIST:\t0100009999-",
            "ACCUP:\t0000000005+",
            "ACCLO:\t0000000006+",
            "OV:\t1",
            "CSWPS:\t0",
            "CSWOS:\t1",
            "AR:\t00000",
        ]
    );
    assert_eq!(
        r.ok().failed_commands,
        2,
        "AR 10000 and register ZZ: {}",
        r.notes
    );
    let e = run("regs-pr", "d pr 1\n").outcome.unwrap_err();
    assert!(e.message.contains("not supported"), "{e}");
}

#[test]
fn go_runs_to_the_stop_and_shows_it() {
    // 1000: STOP 0000 1000 (op 01); 1001: NOP 0000 1001 (a loop).
    let r = run(
        "go",
        "set cpu 2k\nd 1000 0100001000\nd ar 1000\ngo\nif prop==01 echo programmed\nex ar\ngo 1000\n\
         if ((PROP==1) && (AR==0)) echo again\n",
    );
    r.ok();
    let lines = r.lines();
    assert_eq!(lines[0], "");
    assert!(
        lines[1].starts_with("Programmed Stop, IC: 01000 ("),
        "{}",
        r.shown
    );
    assert_eq!(lines[2], "programmed");
    assert_eq!(lines[3], "AR:\t00000");
    assert_eq!(lines.last(), Some(&"again"));
}

#[test]
fn attach_punch_print_and_carddeck() {
    let script = "\
set cpu 2k
att cdp0 -n -q print.txt
carddeck -q print src.txt
set cdr1 wiring=8word
att cdr1 -q -l prog.dck
d csw 7019519999
d ar 8000
go
att cdp1 -n -q out.dck
set cdp1 echo, print, wiring=8word
d ar 1000
go
carddeck -q split 1 cdp1 first.dck second.dck
carddeck -q join second.dck first.dck as both.dck
carddeck echolast 2 cdr1
carddeck -q split 5cd both.dck both.dck none.dck
del second.dck
det all
";
    let r = run_with(
        "cards",
        &[
            ("main.ini", script),
            ("prog.dck", PROGRAM),
            ("src.txt", "  hello\n"),
        ],
        &[],
        true,
        "",
    );
    assert_eq!(r.ok().failed_commands, 0, "{}", r.notes);
    let out = r.file("out.dck");
    assert_eq!(out.lines().count(), 2, "two cards punched");
    let first = r.file("first.dck");
    assert_eq!(first.lines().count(), 1);
    assert_eq!(r.file("both.dck").lines().count(), 2);
    assert!(!r.dir.join("second.dck").exists(), "deleted");
    assert!(
        !r.dir.join("none.dck").exists(),
        "an empty second file is not written"
    );
    let print = r.file("print.txt");
    let printed: Vec<&str> = print.split("\r\n").collect();
    assert_eq!(
        printed[0], "  HELLO",
        "carddeck print: the 407's upper case"
    );
    assert_eq!(
        printed.len(),
        4,
        "listing + two punched cards' print lines: {print:?}"
    );
    let shown = r.lines();
    assert_eq!(shown[0], "  HELLO", "carddeck print also shows the deck");
    let echoed: Vec<&&str> = shown
        .iter()
        .filter(|l| l.starts_with("00 0000 0004"))
        .collect();
    assert_eq!(
        echoed.len(),
        2,
        "set cdp1 echo shows each punched card: {}",
        r.shown
    );
    let last: Vec<&&str> = shown
        .iter()
        .filter(|l| l.starts_with("6I1954195C"))
        .collect();
    assert_eq!(
        last.len(),
        2,
        "echolast 2 shows the last two cards read: {}",
        r.shown
    );
}

#[test]
fn a_punch_attached_without_new_keeps_its_cards() {
    let script = "\
set cpu 2k
att cdr1 prog.dck
d csw 7019519999
d ar 8000
go
att cdp1 out.dck
d ar 1000
go
det cdp1
att cdp1 out.dck
d ar 1000
go
att cdr1 missing.dck
d ar 8000
go
";
    let r = run("append", script);
    assert_eq!(r.ok().failed_commands, 1, "the missing deck: {}", r.notes);
    assert_eq!(r.file("out.dck").lines().count(), 4, "appended");
    assert!(r.notes.contains("main.ini:13:"), "{}", r.notes);
    assert!(r.notes.contains("missing.dck"), "{}", r.notes);
    assert!(
        r.shown.contains("Card Read Hopper Empty") || r.shown.contains("I/O Error"),
        "{}",
        r.shown
    );
}

#[test]
fn do_arguments_shift_goto_and_return() {
    let sub = "\
echo %0 [%1] [%2] [%3] [%4]
shift
echo [%1]
goto SKIP
echo never
:skip
echo %*
return
echo never either
";
    let main = "do sub.ini a \"b c\" d\necho back %1\nif \"%1\" == \"\" echo no-arg\n";
    let r = run_with("do", &[("main.ini", main), ("sub.ini", sub)], &[], true, "");
    assert_eq!(r.ok().failed_commands, 0, "{}", r.notes);
    assert_eq!(
        r.lines(),
        [
            "sub.ini [a] [b c] [d] []",
            "[b c]",
            "b c d",
            "back",
            "no-arg"
        ]
    );
    let r = run_with(
        "do-arg",
        &[("main.ini", "echo %1-%2\n")],
        &["x", "y"],
        true,
        "",
    );
    assert_eq!(r.lines(), ["x-y"]);
    let r = run("goto-missing", "goto nowhere\necho on\n");
    assert_eq!(r.ok().failed_commands, 1);
    assert!(
        r.notes.contains("goto target 'nowhere' not found"),
        "{}",
        r.notes
    );
    assert_eq!(r.lines(), ["on"]);
    let r = run("goto-eof", "goto :eof\necho never\n");
    assert!(r.lines().is_empty());
}

#[test]
fn if_conditions() {
    let script = "\
d 0977 0000000009
if 0977!=0000000009 echo bad-0977
if 0977==9 echo word
if -i \"ntr\" == \"NTR\" echo case
if \"ntr\" == \"NTR\" echo bad-case
if not \"a\" == \"b\" echo not
if -f not \"a.txt\" == \"b.txt\" echo bad-same
if -f not \"a.txt\" == \"c.txt\" echo differ
if exist \"a.txt\" echo exists
if accup==0 echo acc;echo second
if (1 + 2 * 3 == 7) echo expr
if ar==\n";
    let r = run_with(
        "if",
        &[
            ("main.ini", script),
            ("a.txt", "x\n"),
            ("b.txt", "x\n"),
            ("c.txt", "y\n"),
        ],
        &[],
        true,
        "",
    );
    assert_eq!(r.ok().failed_commands, 1, "{}", r.notes);
    assert_eq!(
        r.lines(),
        ["word", "case", "not", "differ", "exists", "acc", "second", "expr"]
    );
    assert!(r.notes.contains("main.ini:12:"), "{}", r.notes);
}

#[test]
fn echo_echof_and_variables() {
    let script = "\
echo   plain   text
echo
echof \"a\\tb\\r\\n\"
echof unquoted
set env -P \"Press Enter to continue . . . \" dummy=cont
echo [%DUMMY%] 100%%
";
    let r = run_with("echo", &[("main.ini", script)], &[], true, "");
    assert_eq!(
        r.lines(),
        ["plain   text", "", "a\tb", "", "unquoted", "[cont] 100%"]
    );
    let r = run_with("prompt", &[("main.ini", script)], &[], false, "yes\n");
    assert!(r.shown.contains("Press Enter to continue"), "{}", r.shown);
    assert!(r.shown.contains("[yes]"), "{}", r.shown);
    let r = run_with("prompt-enter", &[("main.ini", script)], &[], false, "\n");
    assert!(
        r.shown.contains("[cont]"),
        "Enter keeps the default: {}",
        r.shown
    );
}

#[test]
fn delete_cd_and_exit() {
    let script = "\
del gone.txt
del -q gone.txt
del here.txt
cd sub
do inner.ini
echo never
";
    let r = run_with(
        "files",
        &[
            ("main.ini", script),
            ("here.txt", "x"),
            ("sub/inner.ini", "echo in %~p0\ncd ..\nexit 3\n"),
        ],
        &[],
        true,
        "",
    );
    let o = r.ok();
    assert_eq!(o.exit_code, 3, "exit in a nested file ends the script");
    assert_eq!(o.failed_commands, 1, "del of a missing file without -q");
    assert!(!r.dir.join("here.txt").exists());
    assert_eq!(r.lines(), ["in ./"]);
    let r = run("quit", "quit\necho never\n");
    assert_eq!((r.ok().exit_code, r.lines().len()), (0, 0));
    let r = run("cd-bad", "cd nowhere\n");
    assert_eq!(r.ok().failed_commands, 1);
}

#[test]
fn runlimit_set_on_and_on_actions() {
    // 1000: NOP 0000 1000 — loops until the run limit.
    let script = "\
set cpu 2k
runlimit 1K instructions
set on
on runtime echof \"limit %SIM_RUNLIMIT% %SIM_RUNLIMIT_UNITS%\"; exit 7
d 1000 0000001000
d ar 1000
go
echo never
";
    let r = run("limit", script);
    assert_eq!(r.ok().exit_code, 7, "{}\n{}", r.shown, r.notes);
    assert_eq!(r.lines(), ["limit 1000 instructions"]);
    let r = run(
        "limit-off",
        "set cpu 2k\nrunlimit 100\nd 1000 0000001000\nd ar 1000\ngo\necho after\n",
    );
    assert_eq!(
        r.ok().failed_commands,
        1,
        "without set on the script goes on"
    );
    assert!(r.notes.contains("Run time limit exhausted"), "{}", r.notes);
    assert_eq!(r.lines(), ["after"]);
    let r = run(
        "on-error",
        "set on\non error ignore\ndel gone\necho went on\n",
    );
    assert_eq!(r.lines(), ["went on"]);
    let r = run("noon", "set on\nset noon\ndel gone\necho went on\nignore\n");
    assert_eq!(r.lines(), ["went on"]);
    // an `on` action that fails is reported and does not run itself again (it recursed until
    // the stack overflowed: found by the fuzzer)
    let r = run(
        "on-error-fails",
        "set on\non error del gone; echo handled\ndel gone\necho went on\n",
    );
    assert_eq!(r.lines(), ["handled", "went on"], "{}", r.notes);
    assert_eq!(r.ok().failed_commands, 2, "{}", r.notes);
    let r = run(
        "on-error-loops",
        "set on\non error do main.ini\ndel gone\necho went on\n",
    );
    assert!(r.outcome.is_ok(), "{}", r.notes);
    let r = run_with(
        "on-return",
        &[
            ("main.ini", "do sub.ini\necho back\n"),
            ("sub.ini", "set on\ndel gone\necho never\n"),
        ],
        &[],
        true,
        "",
    );
    assert_eq!(
        r.lines(),
        ["back"],
        "set on with no action: a failure returns from the file"
    );
    let r = run("runlimit-bad", "runlimit 5 seconds\n");
    assert!(r.outcome.is_err());
    let r = run(
        "norunlimit",
        "set cpu 2k\nrunlimit 10\nnorunlimit\nd 1000 0100001000\nd ar 1000\ngo\n",
    );
    assert_eq!(r.ok().failed_commands, 0);
}

#[test]
fn commands_outside_the_subset_stop_the_script() {
    let r = run(
        "unknown",
        "echo first\n\n; a comment\n# another\nboot cdr1\necho never\n",
    );
    let e = r.outcome.unwrap_err();
    assert_eq!(e.at.line, 5);
    assert!(e.at.file.ends_with("main.ini"));
    assert_eq!(e.command, "boot cdr1");
    assert!(e.message.contains("unknown command \"boot\""), "{e}");
    assert!(e.to_string().contains("main.ini:5"), "{e}");
    assert_eq!(r.shown, "first\n");
    let r = run_with(
        "unknown-nested",
        &[
            ("main.ini", "do sub.ini\n"),
            ("sub.ini", "echo x\nshow cpu\n"),
        ],
        &[],
        true,
        "",
    );
    let e = r.outcome.unwrap_err();
    assert!(e.at.file.ends_with("sub.ini") && e.at.line == 2, "{e}");
    for bad in [
        "set lpt on\n",
        "att cdr2 x\n",
        "set cdp1 format=auto\n",
        "runlimit 5 seconds\n",
    ] {
        let e = run("unsupported", bad).outcome.unwrap_err();
        assert!(
            e.message.contains("not in the subset") || e.message.contains("only"),
            "{bad}: {e}"
        );
    }
    let r = run(
        "notes",
        "set console -n log=console.txt\nset debug -q stdout\nset throttle 11k\n",
    );
    assert_eq!(r.ok().failed_commands, 0);
    assert_eq!(r.notes.matches("ignored").count(), 3, "{}", r.notes);
    let e = run_script(
        Path::new("/nonexistent/x.ini"),
        &[],
        ScriptOptions::default(),
    )
    .unwrap_err();
    assert!(e.message.contains("cannot read"), "{e}");
}

#[test]
fn tapes_disks_and_the_control_unit() {
    let script = "\
set cpu 2k
set cpu CntrlUnit, StorageUnit, 1dskarm
at mt2 -q -n t.tap
at dsk0 d.dsk
det mt2
set cpu soapmne
d 1000 0100001000
d ar 1000
go
set cpu defaultmne
go 1000
det all
";
    let r = run("media", script);
    assert_eq!(r.ok().failed_commands, 0, "{}", r.notes);
    assert_eq!(
        std::fs::metadata(r.dir.join("t.tap")).unwrap().len(),
        0,
        "a new, empty reel"
    );
    assert!(r.dir.join("d.dsk").exists(), "the disk file is created");
    let stops: Vec<&str> = r
        .lines()
        .into_iter()
        .filter(|l| l.contains("Stop"))
        .collect();
    assert_eq!(stops.len(), 2, "{}", r.shown);
    assert!(stops[0].contains("HLT"), "SOAP mnemonics: {}", stops[0]);
    assert!(stops[1].contains("STOP"), "SIMH's: {}", stops[1]);
    for bad in ["at mt6 x.tap\n", "at dsk4 x.dsk\n", "det mt9\n"] {
        let e = run("media-bad", bad).outcome.unwrap_err();
        assert!(e.message.contains("not in the subset"), "{bad}: {e}");
    }
}

/// `--sandbox`: every way a script names a file or folder is refused outside the sandbox (the
/// command fails, reported with its line; the script goes on), and works inside it.
#[test]
fn a_sandbox_refuses_every_path_outside_it() {
    let dir = scratch("sandbox");
    let sandbox = dir.join("box");
    std::fs::create_dir_all(sandbox.join("sub")).unwrap();
    std::fs::write(dir.join("outside.dck"), "1\n").unwrap();
    std::fs::write(dir.join("other.ini"), "echo other\n").unwrap();
    std::fs::write(sandbox.join("prog.dck"), PROGRAM).unwrap();
    let escapes = [
        "cd ..",
        "cd /",
        "att cdr1 ../outside.dck",
        "att cdr1 prog.dck,../outside.dck",
        "att cdp1 -n ../p.dck",
        "att cdp1 ../outside.dck",
        "att cdp0 ../pr.txt",
        "att cdp0 -n sub/../../pr.txt",
        "del ../outside.dck",
        "do ../other.ini",
        "carddeck join prog.dck as ../j.dck",
        "carddeck join ../outside.dck as j.dck",
        "carddeck split 1 prog.dck a.dck ../b.dck",
        "carddeck split 1 ../outside.dck a.dck b.dck",
        "carddeck print ../outside.dck",
        "if exist ../outside.dck echo yes",
        "if -f \"../outside.dck\" == \"prog.dck\" echo yes",
        "att mt0 ../t.tap",
        "att dsk0 ../d.dsk",
        "att cdr1 kit:soap/soapII.dck",
    ];
    let mut script = String::from("set cpu 2k, 653, cntrlunit\n");
    for e in escapes {
        script.push_str(e);
        script.push('\n');
    }
    // inside: a folder, a deck, a punch file named through `..` that stays inside
    script.push_str(
        "cd sub\natt cdr1 ../prog.dck\natt cdp1 -n ../p.dck\nd csw 7019519999\nd ar 8000\ngo\n\
         det cdp1\ncd ..\ncarddeck join p.dck as j.dck\ndel p.dck\necho done\n",
    );
    std::fs::write(sandbox.join("main.ini"), &script).unwrap();
    let (shown, notes) = (Captured::new(), Captured::new());
    let options = ScriptOptions {
        console: shown.console(),
        notes: notes.console(),
        sandbox: Some(sandbox.clone()),
        ..ScriptOptions::default()
    };
    let o = run_script(&sandbox.join("main.ini"), &[], options)
        .unwrap_or_else(|e| panic!("{e}\n{}", notes.text()));
    let notes = notes.text();
    assert_eq!(o.failed_commands, escapes.len(), "{notes}");
    for (i, e) in escapes.iter().enumerate() {
        let line = i + 2;
        let note = notes
            .lines()
            .find(|l| l.contains(&format!("main.ini:{line}:")))
            .unwrap_or_else(|| panic!("`{e}`: no message\n{notes}"));
        assert!(
            note.contains("outside the sandbox") && note.contains("refused"),
            "`{e}`: {note}"
        );
    }
    assert!(shown.text().ends_with("done\n"), "{}", shown.text());
    assert!(!shown.text().contains("yes") && !shown.text().contains("other"));
    // nothing outside was written or removed; inside, the run's deck was joined
    let mut outside: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    outside.sort();
    assert_eq!(outside, ["box", "other.ini", "outside.dck"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("outside.dck")).unwrap(),
        "1\n"
    );
    assert!(sandbox.join("j.dck").exists() && !sandbox.join("p.dck").exists());
    // a script outside the sandbox is not run
    let e = run_script(
        &dir.join("other.ini"),
        &[],
        ScriptOptions {
            sandbox: Some(sandbox.clone()),
            ..ScriptOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("outside the sandbox"), "{e}");
    let e = run_script(
        &sandbox.join("main.ini"),
        &[],
        ScriptOptions {
            sandbox: Some(dir.join("no such folder")),
            ..ScriptOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("the sandbox"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A script is read as bytes: a comment line may hold any bytes (Latin-1 here), a command
/// with a byte that is not UTF-8 is an error naming the byte by value and its place (never a
/// U+FFFD read in its stead); in a `do` file the `do` fails with that message.
#[test]
fn a_byte_that_is_not_utf8_in_a_command_is_named_by_value_and_place() {
    let dir = scratch("bytes");
    let write = |name: &str, bytes: &[u8]| std::fs::write(dir.join(name), bytes).unwrap();
    write(
        "ok.ini",
        b"; caf\xe9 (Latin-1 in a comment)\n  # \xff\xfe\necho caf\xc3\xa9\n",
    );
    write("bad.ini", b"; fine\necho ok\necho caf\xe9\n");
    write("outer.ini", b"do bad.ini\necho after\n");
    let (shown, notes) = (Captured::new(), Captured::new());
    let options = || ScriptOptions {
        console: shown.console(),
        notes: notes.console(),
        ..ScriptOptions::default()
    };
    let o = run_script(&dir.join("ok.ini"), &[], options()).unwrap();
    assert_eq!((o.exit_code, o.failed_commands), (0, 0));
    assert_eq!(shown.text(), "café\n");
    let e = run_script(&dir.join("bad.ini"), &[], options()).unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with(&format!("{}:3:9: ", dir.join("bad.ini").display())),
        "{text}"
    );
    assert!(text.contains("byte \\xe9 is not UTF-8 text"), "{text}");
    assert!(!text.contains('\u{fffd}'), "{text}");
    assert!(!shown.text().contains("ok\n"), "nothing of it was done");
    let o = run_script(&dir.join("outer.ini"), &[], options()).unwrap();
    assert_eq!(o.failed_commands, 1);
    let notes = notes.text();
    assert!(notes.contains("outer.ini:1:1: `do bad.ini`: "), "{notes}");
    assert!(
        notes.contains("bad.ini:3:9: byte \\xe9 is not UTF-8 text"),
        "{notes}"
    );
    assert!(shown.text().ends_with("after\n"), "{}", shown.text());
    let _ = std::fs::remove_dir_all(&dir);
}
