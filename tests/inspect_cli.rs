//! Trace, breakpoints and watchpoints through `ibm650 run` on the kit's SOAP II job: a traced
//! run makes exactly the word times, stops and cards of an untraced one; `--symbols` names the
//! addresses from SOAP II's own listing; breakpoints and watchpoints stop where they should.

mod common;

use common::{ibm650, job, stderr, stdout, Scratch};
use serde_json::Value;

fn run_json(args: &[&dyn AsRef<std::ffi::OsStr>]) -> (std::process::Output, Value) {
    let o = ibm650(args);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap_or(Value::Null);
    (o, v)
}

#[test]
fn the_soap_ii_job_traced_is_the_same_run() {
    kit::require!("soap2_example1/expected_steps.json");
    let plain = Scratch::new("trace-plain");
    let traced = Scratch::new("trace-traced");
    let trace = traced.join("trace.txt");
    let (o1, r1) = run_json(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--json",
        &"--out",
        &plain.path,
    ]);
    assert!(o1.status.success(), "{}", stderr(&o1));
    // the trace goes outside the --out folder, so that both folders hold the same files
    let trace_dir = Scratch::new("trace-file");
    let trace = trace_dir.join(trace.file_name().unwrap().to_str().unwrap());
    let (o2, r2) = run_json(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--json",
        &"--out",
        &traced.path,
        &"--trace",
        &trace,
    ]);
    assert!(o2.status.success(), "{}", stderr(&o2));
    for (a, b) in r1["steps"]
        .as_array()
        .unwrap()
        .iter()
        .zip(r2["steps"].as_array().unwrap())
    {
        for key in [
            "stop",
            "registers",
            "instructions",
            "fast_steps",
            "word_times",
        ] {
            assert_eq!(a[key], b[key], "{}: {key}", a["name"]);
        }
    }
    assert_eq!(r1["total"], r2["total"]);
    for f in ["deck_out.dck", "print.txt", "deck_out_run.dck"] {
        assert!(
            std::fs::read(plain.join(f)).unwrap() == std::fs::read(traced.join(f)).unwrap(),
            "{f} differs with the trace on"
        );
    }
    // one line per executed instruction
    let text = std::fs::read_to_string(&trace).unwrap();
    let n = r2["total"]["instructions"].as_u64().unwrap();
    assert_eq!(text.lines().count() as u64, n);
    assert!(
        trace_dir.files_in("").len() == 1,
        "{:?}",
        trace_dir.files_in("")
    );
}

#[test]
fn a_cut_trace_with_soap_ii_symbols() {
    let listing = kit::require!("soap2_example1/output/print.txt");
    let out = Scratch::new("trace-symbols");
    let trace = out.join("t.jsonl");
    let o = ibm650(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--out",
        &out.path,
        &"--trace",
        &trace,
        &"--trace-format",
        &"jsonl",
        &"--trace-from",
        &"2000",
        &"--trace-count",
        &"40",
        &"--symbols",
        &listing,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&trace).unwrap();
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 40);
    assert_eq!(lines[0]["n"], 2001);
    // the assembled example runs at 1000-: its START card is line 15 of print.txt
    let all = ibm650(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--out",
        &out.path,
        &"--trace",
        &"-",
        &"--trace-from",
        &"0",
        &"--symbols",
        &listing,
        &"--break",
        &"1000",
    ]);
    assert_eq!(all.status.code(), Some(1), "{}", stderr(&all));
    let err = stderr(&all);
    assert!(
        err.contains("stopped by breakpoint at 1000 (START)"),
        "{}",
        &err[err.len().saturating_sub(2000)..]
    );
}

#[test]
fn a_watchpoint_stops_the_job_after_the_store() {
    kit::require!("soap2_example1/expected_steps.json");
    let out = Scratch::new("watch");
    let o = ibm650(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--out",
        &out.path,
        &"--json",
        &"--watch",
        &"0027",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let steps = v["steps"].as_array().unwrap();
    let last = steps.last().unwrap();
    assert_eq!(last["stop"]["kind"], "break");
    assert!(v["error"].as_str().unwrap().contains("watch 0027:"), "{v}");
}

#[test]
fn trajectory_traces_with_the_statements_of_trajectory_mac() {
    let dir = Scratch::new("trace-trajectory");
    let trace = dir.join("t.jsonl");
    let o = ibm650(&[
        &"trajectory",
        &"--case",
        &"A",
        &"--format",
        &"csv",
        &"--trace",
        &trace,
        &"--trace-format",
        &"jsonl",
        &"--trace-from",
        &"1000",
        &"--trace-count",
        &"200",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let plain = ibm650(&[&"trajectory", &"--case", &"A", &"--format", &"csv"]);
    assert_eq!(
        stdout(&o),
        stdout(&plain),
        "the same results with the trace on"
    );
    let text = std::fs::read_to_string(&trace).unwrap();
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 200);
    assert!(
        lines.iter().any(|l| l["source"]
            .as_str()
            .is_some_and(|s| s.starts_with("programs/trajectory.mac:"))),
        "{}",
        &text[..text.len().min(3000)]
    );
}

/// A scratch folder holding the kit's `run_soap.ini` and what it reads, for `ibm650 simh`.
fn soap_script_folder(tag: &str) -> Option<Scratch> {
    let script = kit::software_file("sw/run_soap.ini")?;
    let soap = kit::software_file("sw/soap")?;
    let dir = Scratch::new(tag);
    std::fs::copy(&script, dir.join("run_soap.ini")).unwrap();
    std::fs::create_dir_all(dir.join("soap")).unwrap();
    for f in ["soapII.dck", "soap_example_1_src.txt"] {
        std::fs::copy(soap.join(f), dir.join("soap").join(f)).unwrap();
    }
    Some(dir)
}

fn simh_soap(dir: &Scratch, extra: &[&dyn AsRef<std::ffi::OsStr>]) -> std::process::Output {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_ibm650"));
    c.args([
        "simh",
        "--batch",
        "run_soap.ini",
        "soap/soap_example_1_src.txt",
        "1000",
    ]);
    for a in extra {
        c.arg(a);
    }
    c.current_dir(&dir.path).output().unwrap()
}

/// `ibm650 simh` takes the same options: the kit's own script traced writes the same trace as
/// the job that stands for it, and the same files and console output as untraced; a breakpoint
/// ends the script there (exit code 1) with the registers.
#[test]
fn simh_traces_the_kit_script_as_run_traces_the_job() {
    kit::require!("soap2_example1/expected_steps.json");
    let Some(plain) = soap_script_folder("simh-plain") else {
        return;
    };
    let Some(traced) = soap_script_folder("simh-traced") else {
        return;
    };
    let traces = Scratch::new("simh-traces");
    let (by_script, by_job) = (traces.join("simh.txt"), traces.join("run.txt"));
    let o1 = simh_soap(&plain, &[]);
    assert!(o1.status.success(), "{}", stderr(&o1));
    let o2 = simh_soap(&traced, &[&"--trace", &by_script]);
    assert!(o2.status.success(), "{}", stderr(&o2));
    assert_eq!(
        stdout(&o1),
        stdout(&o2),
        "the console output with the trace on"
    );
    for f in ["deck_out.dck", "print.txt", "deck_out_run.dck"] {
        assert!(
            std::fs::read(plain.join(f)).unwrap() == std::fs::read(traced.join(f)).unwrap(),
            "{f} differs with the trace on"
        );
    }
    let out = Scratch::new("simh-job-out");
    let o3 = ibm650(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--out",
        &out.path,
        &"--trace",
        &by_job,
    ]);
    assert!(o3.status.success(), "{}", stderr(&o3));
    let (a, b) = (
        std::fs::read_to_string(&by_script).unwrap(),
        std::fs::read_to_string(&by_job).unwrap(),
    );
    assert!(a.lines().count() > 15_000, "{}", a.lines().count());
    assert!(a == b, "the script's trace differs from the job's");
    // a breakpoint on SOAP II's HLT at 1951 (the end of the load) ends the script there
    let stopped = soap_script_folder("simh-break").unwrap();
    let o = simh_soap(&stopped, &[&"--break-op", &"HLT"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("stopped by op-code breakpoint 01 (HLT) at 1951"),
        "{}",
        stdout(&o)
    );
    assert!(stdout(&o).contains("AR 1951"), "{}", stdout(&o));
    assert!(
        stderr(&o).contains(
            "run_soap.ini:25:1: `go`: stopped by a breakpoint; the rest of the script was not run"
        ),
        "{}",
        stderr(&o)
    );
    assert!(
        !stopped.join("deck_out.dck").exists(),
        "the assembly did not run"
    );
}
