//! `ibm650 trajectory`, the project's main job, as a user runs it: the report, the CSV format,
//! the option errors (its speed is measured by `cargo bench -p harness`, never asserted).

use std::process::Command;

fn ibm650() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ibm650"))
}

#[test]
fn main_job_prints_the_table_v_report() {
    let out = ibm650().arg("trajectory").output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for case in ["Case A", "Case B", "Case C", "Case D"] {
        assert!(text.contains(case), "{case} missing:\n{text}");
    }
    assert!(text.contains("thesis: about 10 min"), "{text}");
    assert!(
        text.contains("within median 2e-4 / max 1e-3: yes"),
        "the report says a threshold failed:\n{text}"
    );
}

#[test]
fn csv_has_the_documented_header_and_one_row_per_interval() {
    let out = ibm650()
        .args(["trajectory", "--case", "A", "--format", "csv"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("case,n_i,tv,um,t,v,y,x,gamma,e,v_d,v_g,tilt_end")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() > 20);
    assert!(rows.iter().all(|r| r.len() == 13 && r[0] == "A"));
    // Exactly one tilt-end row, at T = 17 (the star of Table V case A).
    let stars: Vec<&Vec<&str>> = rows.iter().filter(|r| r[12] == "1").collect();
    assert_eq!(stars.len(), 1);
    assert_eq!(stars[0][4].parse::<f64>().unwrap(), 17.0);
}

#[test]
fn bad_options_are_one_clear_error() {
    let out = ibm650().args(["trajectory", "--ni", "2"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--tv") && err.contains("--um"), "{err}");
    let out = ibm650()
        .args(["trajectory", "--case", "E"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("invalid value") && err.contains("A, B, C, D, all"),
        "{err}"
    );
}

#[test]
fn negative_values_reach_the_range_check() {
    let out = ibm650()
        .args(["trajectory", "--ni", "2", "--tv", "-1", "--um", "20"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--tv -1: must be >= 0"), "{err}");
    let out = ibm650()
        .args(["trajectory", "--ni", "1", "--tv", "1", "--um", "20"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--ni 1: must be > 1"), "{err}");
}

#[test]
fn a_huge_value_is_echoed_short() {
    // issue 10 §4: not the 309 digits of 1e308
    let out = ibm650()
        .args(["trajectory", "--ni", "2", "--tv", "10", "--um", "1e308"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--um 1e308: must be in [0, 90]"), "{err}");
    assert!(err.len() < 200, "{err}");
}

#[test]
fn case_with_custom_parameters_is_a_usage_error() {
    let out = ibm650()
        .args([
            "trajectory",
            "--case",
            "A",
            "--ni",
            "2",
            "--tv",
            "1",
            "--um",
            "20",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cannot be used with"), "{err}");
}

#[test]
fn help_lists_every_allowed_value() {
    let out = ibm650().args(["trajectory", "--help"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    for v in [
        "emulator",
        "native-f64",
        "reconstructed",
        "as-printed",
        "table, csv, json",
        "A, B, C, D, all",
    ] {
        assert!(text.contains(v), "{v} missing from --help:\n{text}");
    }
}

#[test]
fn check_turns_a_failed_threshold_into_exit_1() {
    let args = ["trajectory", "--case", "A", "--engine", "native-f64"];
    let ok = ibm650().args(args).arg("--check").output().unwrap();
    assert_eq!(ok.status.code(), Some(0));
    let printed = ["--model", "as-printed"];
    let plain = ibm650().args(args).args(printed).output().unwrap();
    assert_eq!(
        plain.status.code(),
        Some(0),
        "without --check the report is the result"
    );
    assert!(String::from_utf8_lossy(&plain.stdout).contains(": NO"));
    let checked = ibm650()
        .args(args)
        .args(printed)
        .arg("--check")
        .output()
        .unwrap();
    assert_eq!(checked.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&checked.stderr).contains("--check: case A"));
}

#[test]
fn tiny_and_huge_values_and_noise() {
    // Um = 0: X is roundoff throughout; no relative difference is made of it, and the report
    // keeps its columns (scientific notation for |x| < 1e-4)
    let out = ibm650()
        .args([
            "trajectory",
            "--ni",
            "2",
            "--tv",
            "1",
            "--um",
            "0",
            "--engine",
            "native",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("X not compared: below its noise floor"),
        "{text}"
    );
    assert!(!text.contains("0.0000000000"), "{text}");
}
