//! The fuzz smoke run of the test suite (and so of CI): a few thousand inputs per target, no
//! finding. The long run is `cargo run --release -p fuzz` (docs/fuzzing.md).

#[test]
fn every_target_survives_a_short_run() {
    for t in fuzz::Target::ALL {
        // jobs and scripts run the machine and write files: fewer of them
        let n = match t {
            fuzz::Target::Job => 1_500,
            fuzz::Target::Simh => 1_000,
            _ => 3_000,
        };
        let s = fuzz::run(t, n, 20261219, |_| {});
        assert_eq!(s.inputs, n);
        assert!(
            s.findings.is_empty(),
            "{}:\n{}",
            t.name(),
            s.findings.join("\n")
        );
        assert!(s.messages > 0, "{}: no message was checked", t.name());
    }
}
