//! `ibm650 deck list|join|split` on the kit's decks.

mod common;

use common::{ibm650, stderr, stdout, Scratch};

#[test]
fn join_reproduces_simhs_carddeck_join() {
    let reference = kit::require!("soap2_build_from_source/output/deck_in.dck");
    let a = kit::require!("soap2_build_from_source/input/soap/soapII_condensed_card.dck");
    let b = kit::require!("soap2_build_from_source/input/soap/soap_src.txt");
    let s = Scratch::new("deck-join");
    let into = s.join("deck_in.dck");
    let o = ibm650(&[&"deck", &"join", &a, &b, &"--into", &into]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(&into).unwrap() == std::fs::read(reference).unwrap());
}

#[test]
fn split_by_count_and_last() {
    let src = kit::require!("soap2_example1/output/deck_out.dck");
    let text = std::fs::read_to_string(&src).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let s = Scratch::new("deck-split");
    let (f1, f2) = (s.join("a.dck"), s.join("b.dck"));
    let o = ibm650(&[
        &"deck", &"split", &src, &"--last", &"3", &"--into", &f1, &f2,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let a = std::fs::read_to_string(&f1).unwrap();
    let b = std::fs::read_to_string(&f2).unwrap();
    assert_eq!(a.lines().count(), lines.len() - 3);
    assert_eq!(b.lines().collect::<Vec<_>>(), lines[lines.len() - 3..]);
    // Everything in the first file: the empty second file is not written (and the old one goes).
    let o = ibm650(&[
        &"deck", &"split", &src, &"--count", &"1000", &"--into", &f1, &f2,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&f1).unwrap(), text);
    assert!(!f2.exists());
}

#[test]
fn list_shows_every_card() {
    let src = kit::require!("soap2_example1/input/soap/soapII.dck");
    let o = ibm650(&[&"deck", &"list", &src]);
    assert!(o.status.success(), "{}", stderr(&o));
    let n = std::fs::read_to_string(&src).unwrap().lines().count();
    let out = stdout(&o);
    assert!(
        out.contains(&format!("{n}")),
        "the last card number is shown"
    );
    assert!(out.lines().count() >= n);
}

#[test]
fn list_of_a_missing_file_is_one_error() {
    let o = ibm650(&[&"deck", &"list", &"/no/such.dck"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with("ibm650: error: /no/such.dck: cannot read"));
}
