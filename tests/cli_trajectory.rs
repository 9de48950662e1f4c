//! `ibm650 trajectory`, the project's main job, as a user runs it: the report, the CSV format,
//! the option errors, and its wall time (the issue asks for under 10 s on a fresh build).

use std::process::Command;
use std::time::Instant;

fn ibm650() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ibm650"))
}

#[test]
fn main_job_prints_the_table_v_report_quickly() {
    let started = Instant::now();
    let out = ibm650().arg("trajectory").output().unwrap();
    let wall = started.elapsed();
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
    // Test builds are optimised (profile.test opt-level 2); allow slack for a loaded machine.
    assert!(wall.as_secs_f64() < 10.0, "main job took {wall:?}");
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
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown case"));
}
