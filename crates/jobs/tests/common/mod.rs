//! What the jobs crate's tests share: scratch folders and a small load deck.

#![allow(dead_code)]

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A fresh, empty folder under the system temp dir for test `tag`.
pub fn scratch(tag: &str) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!("jobs-test-{tag}-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// SOAP-style load cards for a program that punches the band 1977–1986 twice and stops: 1000
/// WR1 1977 → 1001; 1001 WR1 1977 → 1002; 1002 HLT 0001; word 1977 = 4.
pub const PROGRAM: &str = "\
6I1954195C      0001241000800?711977100A
6I1954195C      0002241001800?711977100B
6I1954195C      0003241002800?010001100B
6I1954195C      0004241977800?000000000D
";
