//! docs/reproduction.md carries the harness-generated comparison section (between
//! `<!-- harness:begin -->` and `<!-- harness:end -->`); this test fails when it is stale.
//! `HARNESS_UPDATE=1 cargo test -p harness --test docs` rewrites it.

/// The committed section includes the emulator's results, so it is checked in builds with the
/// emulator engine (the default).
#[cfg(feature = "emulator")]
#[test]
fn reproduction_md_section_is_current() {
    let path =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/reproduction.md");
    let doc = std::fs::read_to_string(&path).expect("docs/reproduction.md");
    let section = harness::report::reproduction_section().unwrap_or_else(|e| panic!("{e}"));
    let want = harness::report::splice_docs(&doc, &section);
    if std::env::var_os("HARNESS_UPDATE").is_some() && want != doc {
        std::fs::write(&path, &want).unwrap();
        return;
    }
    assert!(
        want == doc,
        "the harness section of docs/reproduction.md is stale; run \
         HARNESS_UPDATE=1 cargo test -p harness --test docs"
    );
}

#[test]
fn splice_replaces_only_the_marked_part() {
    use harness::report::splice_docs;
    let d = splice_docs("# T\n\ntext\n", "A\n");
    assert_eq!(
        d,
        "# T\n\ntext\n\n<!-- harness:begin -->\nA\n<!-- harness:end -->\n"
    );
    let d2 = splice_docs(&format!("{d}after\n"), "B\n");
    assert_eq!(
        d2,
        "# T\n\ntext\n\n<!-- harness:begin -->\nB\n<!-- harness:end -->\nafter\n"
    );
}
