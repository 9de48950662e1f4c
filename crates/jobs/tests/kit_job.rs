//! The jobs library on the kit's SOAP II example (`tests/jobs/soap2_example1.toml` of the
//! workspace): [`jobs::run_job`] writes the three output files byte-identical to SIMH's and
//! reports the per-step counts of `expected_steps.json`.

use std::path::{Path, PathBuf};

fn job_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/jobs")
        .join(name)
}

#[test]
fn run_soap_ini_as_a_job() {
    let expected = kit::require!("soap2_example1/expected_steps.json");
    let expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(expected).unwrap()).unwrap();
    let decks = kit::decks_dir().unwrap();
    std::env::set_var("IBM650_KIT", &decks);
    let out = std::env::temp_dir().join(format!("jobs-kit-job-{}", std::process::id()));
    let options = jobs::RunOptions {
        out_dir: Some(out.clone()),
        ..Default::default()
    };
    let report = jobs::run_job(&job_file("soap2_example1.toml"), &options)
        .unwrap_or_else(|f| panic!("{}", f.error));
    for (got, want) in report
        .steps
        .iter()
        .zip(expected["steps"].as_array().unwrap())
    {
        assert_eq!(got.instructions, want["instructions"].as_u64().unwrap());
        assert_eq!(got.fast_steps, want["fast_steps"].as_u64().unwrap());
        assert_eq!(got.word_times, want["wordtimes"].as_u64().unwrap());
        let stop = got.stop.as_ref().unwrap();
        assert_eq!(stop.message, want["stop"]["message"].as_str().unwrap());
    }
    assert_eq!(report.total.word_times, 5_373_166);
    for f in ["deck_out.dck", "print.txt", "deck_out_run.dck"] {
        let reference = std::fs::read(decks.join("soap2_example1/output").join(f)).unwrap();
        assert!(std::fs::read(out.join(f)).unwrap() == reference, "{f}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_failed_expect_keeps_the_report_of_the_step() {
    let dir = std::env::temp_dir().join(format!("jobs-expect-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let job = dir.join("job.toml");
    std::fs::write(
        &job,
        "[[step]]\nname = \"stop\"\nstorage_entry = \"0100008000\"\nstart = 8000\nexpect = { stop = \"programmed\", upper = \"1\" }\n",
    )
    .unwrap();
    let f = jobs::run_job(&job, &jobs::RunOptions::default()).unwrap_err();
    assert_eq!(f.error.exit_code(), 1);
    assert_eq!(f.report.steps.len(), 1);
    assert_eq!(f.report.steps[0].instructions, 1);
    assert!(
        f.error
            .to_string()
            .ends_with("step 1 (stop): expected upper 0000000001+, got 0000000000+"),
        "{}",
        f.error
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
