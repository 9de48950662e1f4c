//! The historical SOAP II jobs, run by `ibm650 run` from the job files in tests/jobs/ (which read
//! the kit's decks in place through `kit:` paths), checked against SIMH's reference run:
//! every output file byte-identical to the kit's `output/`, and per step the stop, the
//! instruction count (with and without failed fetches) and the word times equal to
//! `expected_steps.json` (the numbers STATS.md tabulates).

mod common;

use common::{ibm650, job, stderr, stdout, Scratch};
use serde_json::Value;

fn expected(folder: &str) -> Option<Value> {
    let p = kit::file(&format!("{folder}/expected_steps.json"))?;
    Some(serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap())
}

/// Run a kit job with --json into a scratch --out folder and compare with the reference.
fn run_and_compare(job_file: &str, folder: &str, outputs: &[&str]) -> (Value, std::time::Duration) {
    let want = expected(folder).expect("kit present");
    let out = Scratch::new(folder);
    let t = std::time::Instant::now();
    let o = ibm650(&[&"run", &job(job_file), &"--json", &"--out", &out.path]);
    let wall = t.elapsed();
    assert!(o.status.success(), "{}\n{}", stdout(&o), stderr(&o));
    let got: Value = serde_json::from_str(&stdout(&o)).expect("JSON report");
    let (gs, ws) = (
        got["steps"].as_array().unwrap(),
        want["steps"].as_array().unwrap(),
    );
    assert_eq!(gs.len(), ws.len(), "number of steps");
    for (g, w) in gs.iter().zip(ws) {
        let name = w["name"].as_str().unwrap();
        assert_eq!(g["name"], w["name"]);
        if w.get("stop").is_none() {
            assert_eq!(g["action"], "deck", "{name}");
            continue;
        }
        for key in ["kind", "address", "ar", "message"] {
            assert_eq!(g["stop"][key], w["stop"][key], "{name}: stop {key}");
        }
        assert_eq!(g["instructions"], w["instructions"], "{name}: instructions");
        assert_eq!(g["fast_steps"], w["fast_steps"], "{name}: fast steps");
        assert_eq!(g["word_times"], w["wordtimes"], "{name}: word times");
    }
    assert_eq!(got["total"]["instructions"], want["total"]["instructions"]);
    assert_eq!(got["total"]["fast_steps"], want["total"]["fast_steps"]);
    assert_eq!(got["total"]["word_times"], want["total"]["wordtimes"]);
    assert_eq!(
        got["total"]["simulated_seconds"],
        want["total"]["simulated_seconds"]
    );
    for f in outputs {
        let reference = std::fs::read(kit::file(&format!("{folder}/output/{f}")).unwrap()).unwrap();
        let ours = std::fs::read(out.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(ours == reference, "{f} differs from the kit's output/{f}");
        assert_eq!(
            want["outputs"][f]["size"].as_u64().unwrap(),
            ours.len() as u64
        );
    }
    assert_eq!(
        out.files_in("").len(),
        outputs.len(),
        "exactly the reference outputs are written (no temporary files left): {:?}",
        out.files_in("")
    );
    (got, wall)
}

#[test]
fn soap2_example1_four_stages_like_simh() {
    kit::require!("soap2_example1/expected_steps.json");
    run_and_compare(
        "soap2_example1.toml",
        "soap2_example1",
        &["deck_out.dck", "print.txt", "deck_out_run.dck"],
    );
}

#[test]
fn soap2_assembles_itself_like_simh() {
    kit::require!("soap2_build_from_source/expected_steps.json");
    let (_, wall) = run_and_compare(
        "soap2_build_from_source.toml",
        "soap2_build_from_source",
        &["deck_in.dck", "deck_out.dck", "print.txt"],
    );
    eprintln!("SOAP II self-assembly job: {wall:?} wall (whole ibm650 process)");
}

#[test]
fn text_report_names_each_stop_and_the_total() {
    kit::require!("soap2_example1/expected_steps.json");
    let out = Scratch::new("text");
    let o = ibm650(&[&"run", &job("soap2_example1.toml"), &"--out", &out.path]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "{text}");
    assert!(lines[0].starts_with("step 1 Load SOAP deck into drum: programmed stop at 1951"));
    assert!(lines[0].contains("3906 instructions, 4372201 word times, 419.7 s simulated"));
    assert!(lines[3].contains("address-error stop at 9999"));
    assert!(lines[3].contains("1201 instructions (+1 failed fetch)"));
    assert_eq!(
        lines[4],
        "total: 15894 instructions (+1 failed fetch), 5373166 word times, 515.8 s simulated"
    );
}

#[test]
fn no_timing_gives_the_same_cards_and_instruction_counts() {
    let want = expected("soap2_example1");
    kit::require!("soap2_example1/expected_steps.json");
    let want = want.unwrap();
    let out = Scratch::new("no-timing");
    let o = ibm650(&[
        &"run",
        &job("soap2_example1.toml"),
        &"--json",
        &"--no-timing",
        &"--out",
        &out.path,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let got: Value = serde_json::from_str(&stdout(&o)).unwrap();
    for (g, w) in got["steps"]
        .as_array()
        .unwrap()
        .iter()
        .zip(want["steps"].as_array().unwrap())
    {
        assert_eq!(g["instructions"], w["instructions"]);
        assert_eq!(g["stop"]["kind"], w["stop"]["kind"]);
    }
    for f in ["deck_out.dck", "print.txt", "deck_out_run.dck"] {
        let reference =
            std::fs::read(kit::file(&format!("soap2_example1/output/{f}")).unwrap()).unwrap();
        assert!(std::fs::read(out.join(f)).unwrap() == reference, "{f}");
    }
}
