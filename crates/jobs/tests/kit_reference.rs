//! The four kit jobs with reference outputs (`../shared/kit/reference/JOB/`): SOAP IIA-4000
//! assembling its own source, building and using its library tape (727), SuperSoap on the drum
//! and from RAMAC (355). Each runs as the kit README says — the job copied as `job.toml` into a
//! scratch copy of the kit's `sw/` folder in a temporary folder, never inside `../shared` — and
//! must give the reference simulator's output files byte for byte (the 7.2 MB disk image
//! compared whole) and, per step, its stop message, kind, IC, AR, registers and word times
//! (`steps.json`).
//!
//! The RAMAC job is also run repeatedly: the reference simulator's RAMAC unit/arm check reads
//! uninitialised variables and fails at random (MACHINE.md §2.11); ours must give the same
//! outputs every time: 100 runs (under a minute, most of it copying `sw/` and writing the 7.2 MB disk
//! image; `IBM650_RAMAC_RUNS=N` changes the count).

use std::path::Path;

/// A scratch copy of `sw/` with the job as `job.toml` (`kit::JobFolder`).
fn scratch(kit: &Path, job: &str, tag: usize) -> kit::JobFolder {
    kit::JobFolder::new(kit, job, &tag.to_string()).expect("scratch copy of the kit")
}

fn run(dir: &Path) -> jobs::JobReport {
    jobs::run_job(&dir.join("job.toml"), &jobs::RunOptions::default())
        .unwrap_or_else(|f| panic!("{}: {}", dir.display(), f.error))
}

/// A reference output: `reference/JOB/NAME` (`/` written as `__`), gunzipped for `.gz`.
fn reference(kit: &Path, job: &str, name: &str) -> Vec<u8> {
    let base = kit.join("reference").join(job);
    let flat = name.replace('/', "__");
    let plain = base.join(&flat);
    if plain.exists() {
        return std::fs::read(plain).unwrap();
    }
    let gz = base.join(format!("{flat}.gz"));
    let out = std::process::Command::new("gzip")
        .arg("-dc")
        .arg(&gz)
        .output()
        .unwrap_or_else(|e| panic!("gzip -dc {}: {e}", gz.display()));
    assert!(out.status.success(), "gzip -dc {}", gz.display());
    out.stdout
}

fn steps_json(kit: &Path, job: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(kit.join("reference").join(job).join("steps.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn number(v: &serde_json::Value) -> u64 {
    v.as_str().unwrap().trim().parse().unwrap()
}

/// Every step's stop, registers and word times against `steps.json`.
fn check_steps(job: &str, report: &jobs::JobReport, expected: &serde_json::Value) {
    let want = expected["steps"].as_array().unwrap();
    assert_eq!(report.steps.len(), want.len(), "{job}: number of steps");
    for (got, want) in report.steps.iter().zip(want) {
        let what = format!("{job} step {} ({})", got.step, got.name);
        assert_eq!(got.name, want["name"].as_str().unwrap(), "{what}");
        let Some(message) = want.get("stop") else {
            assert!(got.stop.is_none(), "{what}: ran, the reference did not");
            continue;
        };
        let stop = got
            .stop
            .as_ref()
            .unwrap_or_else(|| panic!("{what}: did not run"));
        let regs = got.registers.as_ref().unwrap();
        let r = &want["regs"];
        assert_eq!(stop.message, message.as_str().unwrap(), "{what}: stop");
        assert_eq!(stop.kind, want["kind"].as_str().unwrap(), "{what}: kind");
        assert_eq!(
            stop.address.parse::<u64>().unwrap(),
            number(&want["ic"]),
            "{what}: IC"
        );
        assert_eq!(
            stop.address.parse::<u64>().unwrap(),
            number(&r["IC"]),
            "{what}: IC"
        );
        assert_eq!(
            regs.ar.parse::<u64>().unwrap(),
            number(&want["ar"]),
            "{what}: AR"
        );
        assert_eq!(
            regs.ar.parse::<u64>().unwrap(),
            number(&r["AR"]),
            "{what}: AR"
        );
        assert_eq!(
            regs.prop.parse::<u64>().unwrap(),
            number(&r["PROP"]),
            "{what}: PROP"
        );
        assert_eq!(regs.upper, r["ACCUP"].as_str().unwrap(), "{what}: ACCUP");
        assert_eq!(regs.lower, r["ACCLO"].as_str().unwrap(), "{what}: ACCLO");
        assert_eq!(regs.dist, r["DIST"].as_str().unwrap(), "{what}: DIST");
        assert_eq!(regs.overflow, number(&r["OV"]) == 1, "{what}: OV");
        assert_eq!(
            got.word_times,
            want["wordtimes"].as_u64().unwrap(),
            "{what}: word times"
        );
    }
}

/// The job's output files (as listed in `steps.json`), read from the scratch folder.
fn outputs(dir: &Path, expected: &serde_json::Value) -> Vec<(String, Vec<u8>)> {
    expected["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| {
            let name = o.as_str().unwrap().to_string();
            let bytes = std::fs::read(dir.join(&name))
                .unwrap_or_else(|e| panic!("{}: {e}", dir.join(&name).display()));
            (name, bytes)
        })
        .collect()
}

fn check_job(job: &str) {
    let kit_job = kit::require_software!(&format!("jobs/{job}.toml"));
    let kit = kit_job.parent().unwrap().parent().unwrap().to_path_buf();
    let expected = steps_json(&kit, job);
    let s = scratch(&kit, job, 0);
    let report = run(&s.dir);
    check_steps(job, &report, &expected);
    for (name, bytes) in outputs(&s.dir, &expected) {
        let want = reference(&kit, job, &name);
        assert!(
            bytes == want,
            "{job}: {name} differs from the reference ({} bytes, reference {} bytes)",
            bytes.len(),
            want.len()
        );
    }
}

#[test]
fn soap4_build_from_source() {
    check_job("soap4_build_from_source");
}

#[test]
fn soap4_tap_lib() {
    check_job("soap4_tap_lib");
}

#[test]
fn supersoap_drum_example() {
    check_job("supersoap_drum_example");
}

#[test]
fn supersoap_ramac_build_and_example() {
    check_job("supersoap_ramac_build_and_example");
}

#[test]
fn the_ramac_job_gives_the_same_outputs_every_time() {
    let job = "supersoap_ramac_build_and_example";
    let kit_job = kit::require_software!(&format!("jobs/{job}.toml"));
    let kit = kit_job.parent().unwrap().parent().unwrap().to_path_buf();
    let expected = steps_json(&kit, job);
    let runs: usize = std::env::var("IBM650_RAMAC_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100);
    let reference: Vec<(String, Vec<u8>)> = outputs_of(&expected)
        .into_iter()
        .map(|n| {
            let b = reference(&kit, job, &n);
            (n, b)
        })
        .collect();
    for i in 0..runs {
        let s = scratch(&kit, job, i + 1);
        let report = run(&s.dir);
        let got = outputs(&s.dir, &expected);
        assert!(got == reference, "run {} of {runs}: outputs differ", i + 1);
        let times: Vec<u64> = report.steps.iter().map(|st| st.word_times).collect();
        let want: Vec<u64> = expected["steps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|st| st["wordtimes"].as_u64().unwrap_or(0))
            .collect();
        assert_eq!(times, want, "run {} of {runs}: word times", i + 1);
    }
    eprintln!("{job}: {runs} runs, identical outputs and word times");
}

fn outputs_of(expected: &serde_json::Value) -> Vec<String> {
    expected["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o.as_str().unwrap().to_string())
        .collect()
}
