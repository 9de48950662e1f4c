//! The declared minimum Rust (`rust-version` in the workspace's Cargo.toml, stated in the
//! README) is true: no locked dependency needs a newer one. Reads `cargo metadata` offline (the
//! packages are there once the tests are built), for this host's platform, and compares every
//! package's own `rust-version` with ours. A dependency update that raises the minimum fails
//! here until `rust-version` and the README say so.

use std::process::Command;

/// `1.85`, `1.85.0` → (1, 85, 0).
fn version(s: &str) -> (u32, u32, u32) {
    let mut it = s.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
    (
        it.next().unwrap_or(0),
        it.next().unwrap_or(0),
        it.next().unwrap_or(0),
    )
}

fn host() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc).arg("-vV").output().expect("rustc -vV");
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: ").map(str::to_string))
        .expect("host line")
}

#[test]
fn no_locked_dependency_needs_a_newer_rust_than_declared() {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--offline", "--locked"])
        .args(["--filter-platform", &host()])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata");
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let packages = meta["packages"].as_array().unwrap();
    let ours = packages
        .iter()
        .find(|p| p["name"] == "ibm650")
        .and_then(|p| p["rust_version"].as_str())
        .expect("the root package declares rust-version");
    let declared = version(ours);
    let mut newer: Vec<String> = packages
        .iter()
        .filter_map(|p| {
            let rv = p["rust_version"].as_str()?;
            (version(rv) > declared)
                .then(|| format!("{} {} needs Rust {rv}", p["name"], p["version"]))
        })
        .collect();
    newer.sort();
    assert!(
        newer.is_empty(),
        "rust-version = {ours:?} in Cargo.toml (and the README) is too low:\n{}",
        newer.join("\n")
    );
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    assert!(
        readme.contains(&format!("Rust {ours} or newer")),
        "the README states the minimum Rust as \"Rust {ours} or newer\""
    );
    // and it is the real minimum: some locked package needs exactly it (not a guess too high)
    assert!(
        packages
            .iter()
            .filter_map(|p| p["rust_version"].as_str())
            .any(|rv| version(rv) == declared),
        "no dependency needs Rust {ours}: lower rust-version to the real minimum"
    );
}
