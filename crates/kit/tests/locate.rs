//! The locator finds both halves of the kit (or skips with a notice).

#[test]
fn software_kit_has_sw_jobs_and_reference() {
    let sw = kit::require_software!("sw");
    assert!(sw.join("run_soap.ini").is_file());
    let jobs = kit::require_software!("jobs");
    let n = std::fs::read_dir(jobs).unwrap().count();
    assert_eq!(n, 18, "the kit ships 18 job files");
    let reference = kit::require_software!("reference");
    assert!(reference.join("soap4_tap_lib/steps.json").is_file());
}
