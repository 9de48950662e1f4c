//! Outputs never destroy inputs (issue 10 §2), through the real `ibm650` binary: every command
//! refuses, before it does anything, an output that is one of its inputs (however spelled, or
//! through a link) and two outputs that are the same file; a missing folder is an error naming
//! it and is never created; an unwritable target stops the command before any file is written;
//! no temporary file is left behind, on errors and on Ctrl-C.

mod common;

use common::{ibm650, stderr, stdout, Scratch};
use std::path::Path;

/// A SOAP II source that assembles to a small deck.
const SOAP: &str = "                    BLR 1000 1999\n                    REG A0100 0109\n       START   LDD 1000\n               HLT 0000\n";

/// A MAC program.
const MAC: &str = " X = 1.5\n PUNCH X\n STOP\n";

/// A two-card deck.
const DECK: &str = "6I19541953 0001 24000080000000000001\n6I19541953 0002 24000080010000000002\n";

/// The files in a folder, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The command fails with exit code 2, says `want` on stderr, and leaves `files` as they were
/// and the folder without new files.
fn refused(s: &Scratch, args: &[&dyn AsRef<std::ffi::OsStr>], want: &str) {
    let before = contents(&s.path);
    let o = ibm650(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains(want), "wanted {want:?} in: {err}");
    // one form: `FILE:LINE:COL: error: ` for a place in a job file, else `ibm650: error: `
    assert!(
        err.starts_with("ibm650: error: ")
            || err.lines().next().unwrap_or("").contains(": error: "),
        "{err}"
    );
    assert_eq!(
        before,
        contents(&s.path),
        "files changed by a refused command"
    );
}

/// The files of a folder with their bytes.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    names(dir)
        .into_iter()
        .filter(|n| dir.join(n).is_file())
        .map(|n| {
            let b = std::fs::read(dir.join(&n)).unwrap();
            (n, b)
        })
        .collect()
}

#[test]
fn soap_refuses_to_write_over_its_source() {
    let s = Scratch::new("out-soap");
    let src = s.write("s.soap", SOAP);
    let dot = s.path.join(".").join("s.soap");
    refused(
        &s,
        &[&"soap", &src, &"-o", &src],
        "-o is the same file as the source",
    );
    refused(
        &s,
        &[&"soap", &src, &"--listing", &dot],
        "--listing is the same file as the source",
    );
    refused(
        &s,
        &[&"soap", &src, &"--print", &src],
        "--print is the same file",
    );
    let deck = s.join("d.dck");
    refused(
        &s,
        &[&"soap", &src, &"-o", &deck, &"--listing", &deck],
        "--listing and -o",
    );
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&src, s.join("link.soap")).unwrap();
        let link = s.join("link.soap");
        refused(
            &s,
            &[&"soap", &src, &"-o", &link],
            "same file as the source",
        );
        std::fs::hard_link(&src, s.join("hard.soap")).unwrap();
        let hard = s.join("hard.soap");
        refused(
            &s,
            &[&"soap", &src, &"-o", &hard],
            "same file as the source",
        );
    }
}

#[test]
fn mac_refuses_to_write_over_its_source_or_data() {
    let s = Scratch::new("out-mac");
    let src = s.write("p.mac", MAC);
    let data = s.write("d.dck", DECK);
    refused(
        &s,
        &[&"mac", &src, &"-o", &src],
        "-o is the same file as the source",
    );
    refused(
        &s,
        &[&"mac", &src, &"--run", &"--data", &data, &"--punch", &data],
        "--punch is the same file as the data deck",
    );
}

#[test]
fn deck_join_and_split_refuse_their_inputs() {
    let s = Scratch::new("out-deck");
    let a = s.write("a.dck", DECK);
    let b = s.write("b.dck", DECK);
    refused(
        &s,
        &[&"deck", &"join", &a, &b, &"--into", &a],
        "--into is the same file as an input deck",
    );
    let x = s.join("x.dck");
    refused(
        &s,
        &[&"deck", &"split", &b, &"--count", &"1", &"--into", &b, &x],
        "FIRST is the same file as the deck to split",
    );
    refused(
        &s,
        &[&"deck", &"split", &b, &"--count", &"1", &"--into", &x, &x],
        "SECOND and FIRST",
    );
}

#[test]
fn a_missing_folder_is_named_and_never_created() {
    let s = Scratch::new("out-folder");
    let a = s.write("a.dck", DECK);
    let typo = s.join("typo_dir/sub/x.dck");
    refused(
        &s,
        &[&"deck", &"join", &a, &"--into", &typo],
        &format!("the folder {} does not exist", s.join("typo_dir").display()),
    );
    assert!(!s.join("typo_dir").exists());
    let src = s.write("s.soap", SOAP);
    refused(
        &s,
        &[&"soap", &src, &"-o", &typo],
        "typo_dir does not exist",
    );
}

#[cfg(unix)]
#[test]
fn split_with_an_unwritable_target_writes_nothing() {
    use std::os::unix::fs::PermissionsExt;
    let s = Scratch::new("out-ro");
    let a = s.write("a.dck", DECK);
    std::fs::create_dir(s.join("ro")).unwrap();
    let second = s.write("ro/second.dck", "old\n");
    std::fs::set_permissions(&second, std::fs::Permissions::from_mode(0o444)).unwrap();
    let first = s.join("first.dck");
    refused(
        &s,
        &[
            &"deck", &"split", &a, &"--count", &"1", &"--into", &first, &second,
        ],
        "read-only",
    );
    assert!(!first.exists());
    assert_eq!(std::fs::read_to_string(&second).unwrap(), "old\n");
}

#[test]
fn split_reports_the_file_it_removes() {
    let s = Scratch::new("out-remove");
    let a = s.write("a.dck", DECK);
    let (f1, f2) = (s.join("f1.dck"), s.write("f2.dck", "old\n"));
    let o = ibm650(&[&"deck", &"split", &a, &"--count", &"9", &"--into", &f1, &f2]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!f2.exists());
    assert!(
        stderr(&o).contains(&format!("note: removed {}", f2.display())),
        "{}",
        stderr(&o)
    );
}

#[test]
fn run_refuses_a_dump_over_the_job_and_jobs_that_eat_their_inputs() {
    let s = Scratch::new("out-run");
    s.write("in.dck", DECK);
    let j = s.write(
        "j.toml",
        "[[step]]\nreader = { decks = [\"in.dck\"] }\nstorage_entry = \"7019519999\"\nstart = 8000\n",
    );
    refused(
        &s,
        &[&"run", &j, &"--dump-drum", &j],
        "--dump-drum is the same file as the job file",
    );
    // the punch file is the reader deck, the printer file is the job file
    let eat = s.write(
        "eat.toml",
        "[[step]]\nreader = { decks = [\"in.dck\"] }\npunch = { file = \"in.dck\" }\nstorage_entry = \"7019519999\"\nstart = 8000\n",
    );
    refused(&s, &[&"run", &eat], "eat.toml:3:18: ");
    refused(
        &s,
        &[&"run", &eat],
        "the punch file of step 1 is the same file as",
    );
    let eat2 = s.write("eat2.toml", "[[step]]\nprinter = \"./eat2.toml\"\n");
    refused(&s, &[&"run", &eat2], "is the same file as the job file");
    // a deck step that would double its input at every run
    let double = s.write(
        "double.toml",
        "[[step]]\ndeck = { join = [\"in.dck\", \"in.dck\"], into = \"in.dck\" }\n",
    );
    refused(
        &s,
        &[&"run", &double],
        "is the same file as an input of the deck step of step 1",
    );
    // an input read by step 1 and overwritten by step 2
    let later = s.write(
        "later.toml",
        "[[step]]\ndeck = { join = [\"in.dck\"], into = \"copy.dck\" }\n[[step]]\ndeck = { join = [\"copy.dck\"], into = \"in.dck\" }\n",
    );
    refused(&s, &[&"run", &later], "in.dck");
    // two outputs of one step
    let twice = s.write(
        "twice.toml",
        "[[step]]\npunch = { file = \"o.dck\" }\nprinter = \"o.dck\"\n",
    );
    refused(&s, &[&"run", &twice], "are the same file");
}

#[test]
fn a_job_may_rewrite_its_own_intermediate_decks_in_place() {
    // as the kit's scripts do: split deck_out.dck into deck_out.dck and a second file
    let s = Scratch::new("out-inter");
    s.write("in.dck", DECK);
    let j = s.write(
        "j.toml",
        "[[step]]\ndeck = { join = [\"in.dck\", \"in.dck\"], into = \"w.dck\" }\n[[step]]\ndeck = { split = \"w.dck\", count = 3, into = [\"w.dck\", \"rest.dck\"] }\n",
    );
    let o = ibm650(&[&"run", &j]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(s.join("w.dck"))
            .unwrap()
            .lines()
            .count(),
        3
    );
    assert_eq!(
        std::fs::read_to_string(s.join("rest.dck"))
            .unwrap()
            .lines()
            .count(),
        1
    );
    // twice: the same result (the job's inputs are untouched)
    let o = ibm650(&[&"run", &j]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(s.join("w.dck"))
            .unwrap()
            .lines()
            .count(),
        3
    );
    assert!(!names(&s.path).iter().any(|n| n.ends_with(".tmp")));
}

#[test]
fn out_dir_is_created_but_not_its_missing_parent() {
    let s = Scratch::new("out-dir");
    s.write("in.dck", DECK);
    let j = s.write(
        "j.toml",
        "[[step]]\ndeck = { join = [\"in.dck\"], into = \"c.dck\" }\n",
    );
    let o = ibm650(&[&"run", &j, &"--out", &s.join("new")]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(s.join("new/c.dck").is_file());
    let o = ibm650(&[&"run", &j, &"--out", &s.join("typo/new")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
    assert!(!s.join("typo").exists());
    // --out naming a file
    let o = ibm650(&[&"run", &j, &"--out", &s.join("in.dck")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("in.dck: --out names a file, not a folder"),
        "{}",
        stderr(&o)
    );
    // an output in a sub-folder of the job that does not exist: refused before step 1
    let j = s.write(
        "sub.toml",
        "[[step]]\ndeck = { join = [\"in.dck\"], into = \"first.dck\" }\n[[step]]\ndeck = { join = [\"in.dck\"], into = \"nodir/c.dck\" }\n",
    );
    let o = ibm650(&[&"run", &j]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("sub.toml:4:"), "{}", stderr(&o));
    assert!(!s.join("first.dck").exists(), "step 1 ran before the check");
    assert!(stdout(&o).is_empty());
}

#[test]
fn stale_temporaries_of_dead_processes_are_cleaned_up() {
    let s = Scratch::new("out-stale");
    let a = s.write("a.dck", DECK);
    // the litter of an earlier version and of a killed run (pids above Linux's pid_max)
    s.write(".c.dck.2147483600.tmp", "");
    s.write(".c.dck.ibm650-2147483600-abcdef.tmp", "");
    let c = s.join("c.dck");
    let o = ibm650(&[&"deck", &"join", &a, &"--into", &c]);
    assert!(o.status.success(), "{}", stderr(&o));
    if Path::new("/proc/self").exists() {
        assert_eq!(names(&s.path), ["a.dck", "c.dck"]);
    }
}

/// With `--out DIR` every output goes inside DIR: an absolute output path, or one that climbs
/// out of DIR with `..`, is refused before anything runs, naming its place in the job file;
/// without `--out` the same job writes where its paths say.
#[test]
fn with_out_every_output_stays_inside_it() {
    let s = Scratch::new("out-inside");
    s.write("in.dck", DECK);
    let out = s.join("o");
    let up = s.write(
        "up.toml",
        "[[step]]\ndeck = { join = [\"in.dck\"], into = \"first.dck\" }\n[[step]]\ndeck = { join = [\"in.dck\"], into = \"../escaped.dck\" }\n",
    );
    let o = ibm650(&[&"run", &up, &"--out", &out]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("up.toml:4:")
            && err.contains("\"../escaped.dck\" climbs out of the --out folder"),
        "{err}"
    );
    assert!(!s.join("escaped.dck").exists());
    assert!(
        !out.join("first.dck").exists(),
        "step 1 ran before the refusal"
    );
    let abs = s.join("abs.dck");
    let j = s.write(
        "abs.toml",
        &format!(
            "[[step]]\ndeck = {{ join = [\"in.dck\"], into = \"{}\" }}\n",
            abs.display()
        ),
    );
    let o = ibm650(&[&"run", &j, &"--out", &out]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("is an absolute path"), "{}", stderr(&o));
    assert!(!abs.exists());
    // without --out: written where the job says
    let o = ibm650(&[&"run", &j]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(abs.is_file());
}
