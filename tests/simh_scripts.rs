//! `ibm650 simh`: the kit's own SIMH scripts (`../shared/kit/sw/*.ini`), run unchanged.
//!
//! * Each kit job is one script invocation (`../shared/kit/jobs/`, its first line names it):
//!   the script, run by `ibm650 simh` in a fresh scratch copy of `sw/`, must leave exactly the
//!   files that `ibm650 run` of the job leaves in another fresh copy — the same names, byte for
//!   byte (the jobs' outputs are themselves checked against independent sources by
//!   `tests/kit_runs.rs` and the devices' `kit_reference` test).
//! * The kit's demo, `i650_demo_all.ini`, runs end to end under `--batch`, and shows what its
//!   own text says each program prints.
//! * `ibm650 run X.ini` says to use `ibm650 simh`; a command outside the subset is an error
//!   naming the script, the line and the command.

mod common;

use common::{copy_tree, ibm650, stderr, stdout, Scratch};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// The kit jobs and the script invocation each stands for (the first four need the 652).
const KIT_SCRIPTS: [(&str, &str); 18] = [
    ("soap4_build_from_source", "run_soap4.ini soap/soap4_src.txt"),
    ("soap4_tap_lib", "build_soap4_tap_lib.ini"),
    ("supersoap_drum_example", "run_supersoap.ini supersoap/ssoap_example_src.txt"),
    ("supersoap_ramac_build_and_example", "build_ssoap_ramac_from_decks.ini"),
    ("soap2_example1", "run_soap.ini soap/soap_example_1_src.txt 1000"),
    ("soap2_build_from_source", "build_soap_from_source.ini"),
    ("it_example1", "run_it.ini it/it_example_1_src.txt it/it_example_1_data.txt"),
    ("it_example2", "run_it.ini it/it_example_2_src.txt nul"),
    ("fortransit_build_pack", "build_fortransit_pack.ini"),
    ("fortransit_example1", "run_fortransit.ini fortransit/fortransit_example_1_src.txt nul"),
    (
        "fortransit_example2",
        "run_fortransit.ini fortransit/fortransit_example_2_src.txt fortransit/fortransit_example_2_data.txt",
    ),
    ("fortransit_example3", "run_fortransit.ini fortransit/fortransit_example_3_src.txt"),
    ("fortransit_example4", "run_fortransit.ini fortransit/fortransit_example_4_src.txt"),
    ("fortransit_example5", "run_fortransit.ini fortransit/fortransit_example_5_src.txt"),
    ("bell_is_build", "build_is_from_decks.ini ntr lbox"),
    ("bell_is_example1", "run_is.ini bell/is_example_1_src.txt"),
    ("fds_example", "run_fds.ini fds/example.txt"),
    (
        "regional_assembler",
        "run_ra.ini regional/print_five_field_ctrl_cards.txt regional/print_five_field_src.txt 0900 deck_in.dck",
    ),
];

/// Every file under `dir` (relative path → bytes).
fn tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                let rel = p.strip_prefix(base).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Run `job` (by `ibm650 run`) and `invocation` (by `ibm650 simh --batch`), each in its own copy
/// of `sw/`, and compare what they leave.
fn script_matches_job(job: &str, invocation: &str) -> Option<()> {
    let job_file = kit::software_file(&format!("jobs/{job}.toml"))?;
    let sw = kit::software_file("sw")?;
    let by_job = Scratch::new(&format!("simh-job-{job}"));
    let by_script = Scratch::new(&format!("simh-ini-{job}"));
    copy_tree(&sw, &by_job.path);
    copy_tree(&sw, &by_script.path);
    std::fs::copy(&job_file, by_job.join("job.toml")).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .args(["run", "job.toml", "--quiet"])
        .current_dir(&by_job.path)
        .output()
        .unwrap();
    assert!(o.status.success(), "{job}: the job failed\n{}", stderr(&o));
    std::fs::remove_file(by_job.join("job.toml")).unwrap();
    let mut args = vec!["simh", "--batch"];
    args.extend(invocation.split_whitespace());
    let o = Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .args(&args)
        .current_dir(&by_script.path)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{invocation}: {}", stderr(&o));
    assert!(
        stdout(&o).contains("Stop") || stdout(&o).contains("Error") || stdout(&o).contains("Empty"),
        "{invocation}: the script ran the machine\n{}",
        stdout(&o)
    );
    let (a, b) = (tree(&by_job.path), tree(&by_script.path));
    let names = |t: &BTreeMap<String, Vec<u8>>| t.keys().cloned().collect::<Vec<_>>();
    assert_eq!(
        names(&a),
        names(&b),
        "{job} vs {invocation}: the same files"
    );
    for (name, bytes) in &a {
        assert!(
            bytes == &b[name],
            "{job} vs {invocation}: {name} differs (job {} bytes, script {} bytes)",
            bytes.len(),
            b[name].len()
        );
    }
    Some(())
}

#[test]
fn each_kit_script_leaves_the_files_of_its_job() {
    for (job, invocation) in KIT_SCRIPTS {
        if script_matches_job(job, invocation).is_none() {
            return;
        }
    }
}

#[test]
fn run_of_an_ini_file_points_to_simh() {
    let dir = Scratch::new("simh-hint");
    let ini = dir.write("run_x.ini", "echo hi\n");
    let o = ibm650(&[&"run", &ini]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("SIMH script") && e.contains("ibm650 simh"),
        "{e}"
    );
}

#[test]
fn a_command_outside_the_subset_names_script_line_and_command() {
    let dir = Scratch::new("simh-unknown");
    let ini = dir.write("x.ini", "; comment\necho before\nshow cpu\necho after\n");
    let o = ibm650(&[&"simh", &ini]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("x.ini:3") && e.contains("`show cpu`"), "{e}");
    assert!(e.contains("unknown command"), "{e}");
    assert_eq!(stdout(&o), "before\n");
    let o = ibm650(&[&"simh", &dir.join("x.ini"), &"a", &"--quiet"]);
    assert_eq!(
        (o.status.code(), stdout(&o).as_str()),
        (Some(2), ""),
        "flags after the arguments"
    );
}

/// A script in the style of SIMH's own regression script for this simulator
/// (`I650/tests/i650_test.ini`): started from another folder, it moves to the kit with `cd
/// %~p0`, bounds the run, runs the FDS example and checks AR and three drum words against the
/// values SIMH's regression script expects of it (0977 = 9, 0978 = 5090000000, 0979 =
/// 5030000000: the FDS interpreter's integer, floating and square-root results for 9).
#[test]
fn a_regression_style_script_checks_the_fds_results() {
    let Some(sw) = kit::software_file("sw") else {
        return;
    };
    let dir = Scratch::new("simh-regression");
    copy_tree(&sw, &dir.join("sw"));
    std::fs::create_dir_all(dir.join("tests")).unwrap();
    let check = |limit: &str| {
        format!(
            "\
:: checks in the style of SIMH's regression scripts
cd %~p0
cd ../sw
set console -n log=console.txt
runlimit {limit} instructions
set on
on error ignore
on runtime echof \"runtime limit %SIM_RUNLIMIT% %SIM_RUNLIMIT_UNITS%\"; exit 1
do run_fds.ini fds/example.txt
if ar!=9999 echof \"FDS failed (bad ar)\";exit 1
if 0977!=0000000009 echof \"FDS failed (bad 0977)\";exit 1
if 0978!=5090000000 echof \"FDS failed (bad 0978)\";exit 1
if 0979!=5030000000 echof \"FDS failed (bad 0979)\";exit 1
if -f not \"deck_out.dck\" == \"deck_out.dck\" echof \"compare failed\"; exit 1
echof \"FDS Ok\"
exit 0
"
        )
    };
    let ini = dir.write("tests/check.ini", &check("50M"));
    let o = ibm650(&[&"simh", &ini, &"--batch"]);
    assert_eq!(o.status.code(), Some(0), "{}\n{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).ends_with("FDS Ok\n"), "{}", stdout(&o));
    assert!(stderr(&o).contains("check.ini:4:1: note"), "{}", stderr(&o));
    // A limit the FDS run cannot meet: the run in run_fds.ini (no `set on` there) fails and is
    // reported, the script goes on, and the check of AR ends it with status 1.
    let ini = dir.write("tests/check.ini", &check("1000"));
    let o = ibm650(&[&"simh", &ini, &"--batch"]);
    assert_eq!(o.status.code(), Some(1), "{}\n{}", stdout(&o), stderr(&o));
    assert!(
        stdout(&o).ends_with("FDS failed (bad ar)\n"),
        "{}",
        stdout(&o)
    );
    assert!(
        stderr(&o).contains("Run time limit exhausted"),
        "{}",
        stderr(&o)
    );
}

/// The demo runs every script of the kit in one session. Its text says what some programs print
/// ("should print one line: …", "last line is: …", "should display A up to B"): each of those
/// must be shown after the text that announces it.
#[test]
fn the_demo_runs_end_to_end_and_shows_what_it_announces() {
    let Some(sw) = kit::software_file("sw") else {
        return;
    };
    let dir = Scratch::new("simh-demo");
    copy_tree(&sw, &dir.path);
    let o = Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .args(["simh", "i650_demo_all.ini", "--batch"])
        .current_dir(&dir.path)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let shown = stdout(&o);
    let lines: Vec<&str> = shown.lines().collect();
    let demo = std::fs::read_to_string(sw.join("i650_demo_all.ini")).unwrap();
    let mut announced = Vec::new();
    for l in demo.lines() {
        for marker in ["should print one line: ", "last line is: "] {
            if let Some(i) = l.find(marker) {
                announced.push((
                    l.trim_start_matches("echo ").to_string(),
                    l[i + marker.len()..].trim().to_string(),
                ));
            }
        }
        if let Some(rest) = l.split("should display ").nth(1) {
            for part in rest.split(" up to ") {
                announced.push((
                    l.trim_start_matches("echo ").to_string(),
                    part.trim().to_string(),
                ));
            }
        }
    }
    assert!(announced.len() >= 5, "{announced:?}");
    for (announcement, text) in &announced {
        let at = lines
            .iter()
            .position(|l| l.trim_end() == announcement.trim_end())
            .unwrap_or_else(|| panic!("the demo shows {announcement:?}"));
        assert!(
            lines[at + 1..]
                .iter()
                .any(|l| l.trim_start().starts_with(text.as_str())),
            "after {announcement:?} the demo shows a line starting {text:?}"
        );
    }
    for stop in ["Programmed Stop", "Address Error", "I/O Error"] {
        assert!(shown.contains(stop), "{stop}");
    }
}

/// `carddeck split … cdp1` after a `cd`, with the script named by a relative path: the punch
/// file is the one attached (it was read relative to the `cd`'s folder).
#[test]
fn split_of_cdp1_after_cd_reads_the_attached_file() {
    let s = Scratch::new("simh-split-cd");
    std::fs::create_dir_all(s.join("d/sub")).unwrap();
    s.write(
        "d/main.ini",
        "set cpu 2k\nset cdp1 wiring=8word\natt cdp1 -n p.dck\nd csw 7100278000\nd ar 8000\ngo\n\
         cd sub\ncarddeck split 1 cdp1 a.dck b.dck\n",
    );
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .args(["simh", "d/main.ini", "--max-cards", "3"])
        .current_dir(s.join(""))
        .output()
        .unwrap();
    let err = stderr(&o);
    assert!(!err.contains("cannot read"), "{err}");
    assert_eq!(
        std::fs::read_to_string(s.join("d/sub/a.dck"))
            .unwrap()
            .lines()
            .count(),
        1,
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(s.join("d/sub/b.dck"))
            .unwrap()
            .lines()
            .count(),
        2
    );
}
