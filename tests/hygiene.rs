//! The project's standards that a test can hold (the developers' guide): every Rust file opens
//! with its module docs (`//!`), and docs/ARCHITECTURE.md's code map has a heading for every
//! crate of `crates/`.

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every `.rs` file below `dir`, `target` folders left out.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "target" && n != ".git") {
                rust_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn every_rust_file_opens_with_module_docs() {
    let mut files = Vec::new();
    for d in ["crates", "src", "tests", "examples", "benches"] {
        rust_files(&Path::new(ROOT).join(d), &mut files);
    }
    assert!(files.len() > 100, "{} files", files.len());
    let missing: Vec<String> = files
        .iter()
        .filter(|f| {
            let text = std::fs::read_to_string(f).unwrap_or_default();
            // the first line that is not blank and not an inner attribute is the module docs
            let first = text
                .lines()
                .map(str::trim)
                .find(|l| !l.is_empty() && !l.starts_with("#!["));
            !first.is_some_and(|l| l.starts_with("//!"))
        })
        .map(|f| f.strip_prefix(ROOT).unwrap_or(f).display().to_string())
        .collect();
    assert!(missing.is_empty(), "without module docs (//!): {missing:?}");
}

#[test]
fn the_code_map_has_a_heading_for_every_crate() {
    let map = std::fs::read_to_string(Path::new(ROOT).join("docs/ARCHITECTURE.md")).unwrap();
    let mut crates: Vec<String> = std::fs::read_dir(Path::new(ROOT).join("crates"))
        .unwrap()
        .flatten()
        .filter(|e| e.path().join("Cargo.toml").is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    crates.sort();
    assert!(crates.len() >= 10, "{crates:?}");
    for c in &crates {
        assert!(
            map.lines()
                .any(|l| l.starts_with(&format!("### `crates/{c}`"))),
            "docs/ARCHITECTURE.md has no heading for crates/{c}"
        );
    }
}
