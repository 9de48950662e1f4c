//! `ibm650 deck list|join|split|disasm|show` on the kit's decks.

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

#[test]
fn list_shows_the_eight_words_of_8word_aligned_with_their_values() {
    let s = Scratch::new("deck-list-float");
    // a data card of the MAC runtime's format: 70.710678, -1 (11-punch over the units 1), 0.5
    let deck = s.write("data.dck", "7071067852100000005J5000000050\n");
    let o = ibm650(&[&"deck", &"list", &deck, &"--float"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[1], "  8word, 8 words:");
    assert_eq!(
        lines[2],
        "      w1 7071067852+   w2 1000000051-   w3 5000000050+   w4 0000000000+"
    );
    assert_eq!(
        lines[3],
        "           70.710678               -1              0.5                0"
    );
    assert!(lines[4].starts_with("      w5 "));
    assert!(!out.contains("w9"), "8WORD carries 8 words, not 10:\n{out}");
}

#[test]
fn disasm_of_the_soap_ii_deck_lists_it_and_annotates_the_transfer_card() {
    let src = kit::require!("soap2_example1/input/soap/soapII.dck");
    let o = ibm650(&[&"deck", &"disasm", &src]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.lines().count() > 1400, "{} lines", out.lines().count());
    assert_eq!(
        out.lines().last().unwrap(),
        format!("{:40}1 1400 transfer hlt 0000 1000", "")
    );
    let err = stderr(&o);
    assert!(
        err.starts_with(&format!("{}:1400:1: note: a load card", src.display())),
        "{err}"
    );
}

/// The punches of one column of a terminal picture: the rows whose character is a hole.
fn holes_in_column(picture: &str, col: usize) -> Vec<String> {
    picture
        .lines()
        .skip(3)
        .take(12)
        .filter(|l| l.chars().nth(3 + col) == Some('█'))
        .map(|l| l[..3].trim().to_string())
        .collect()
}

#[test]
fn show_draws_the_transfer_card_of_soap_ii_in_the_terminal() {
    let src = kit::require!("soap2_example1/input/soap/soapII.dck");
    let o = ibm650(&[&"deck", &"show", &src, &"--cards", &"1400"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    // `0A0000100?`: 0 = row 0, A = 12-1, the digits of 0000100, ? = 12-2-8 in SIMH's 026 code
    assert_eq!(holes_in_column(&out, 1), ["0"]);
    assert_eq!(holes_in_column(&out, 2), ["12", "1"]);
    assert_eq!(holes_in_column(&out, 7), ["1"]);
    assert_eq!(holes_in_column(&out, 10), ["12", "2", "8"]);
    assert_eq!(holes_in_column(&out, 11), Vec::<String>::new());
    insta::assert_snapshot!("soap_ii_transfer_card", out);
}

#[test]
fn show_writes_an_svg_strip_and_a_png() {
    let src = kit::require!("soap2_example1/input/soap/soapII.dck");
    let s = Scratch::new("deck-show");
    let (svg, png) = (s.join("cards.svg"), s.join("cards.png"));
    let o = ibm650(&[
        &"deck", &"show", &src, &"--cards", &"1..3", &"--svg", &svg, &"--png", &png,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert_eq!(text.matches("<title>").count(), 3);
    assert!(text.contains("<title>soapII.dck card 3</title>"));
    // one hole per punch of the three cards, counted from the deck file's characters
    let deck = std::fs::read_to_string(&src).unwrap();
    let punches: u32 = deck
        .lines()
        .take(3)
        .map(|l| {
            cards::Card::from_text(l)
                .columns
                .iter()
                .map(|h| h.count_ones())
                .sum::<u32>()
        })
        .sum();
    assert_eq!(text.matches("class=\"hole\"").count() as u32, punches);
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    assert_eq!((be(16), be(20)), (1475, 3 * 710), "IHDR width and height");
}

#[test]
fn show_of_a_card_beyond_the_deck_is_a_clear_error() {
    let s = Scratch::new("deck-show-range");
    let deck = s.write("one.dck", "12345\n");
    let o = ibm650(&[&"deck", &"show", &deck, &"--cards", &"2..3"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the deck has 1 card(s)"),
        "{}",
        stderr(&o)
    );
    let o = ibm650(&[&"deck", &"show", &deck, &"--cards", &"3..2"]);
    assert_eq!(o.status.code(), Some(2));
}

/// The card pictures in docs/reproduction.md are what `deck show` draws today, from the
/// project's data deck and from the cards the emulated 650 punches for case A.
#[test]
fn the_card_pictures_of_the_docs_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let s = Scratch::new("docs-cards");
    let data = s.join("data.svg");
    let o = ibm650(&[
        &"deck",
        &"show",
        &root.join("programs/table_v.dck"),
        &"--cards",
        &"1",
        &"--svg",
        &data,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let punched = s.join("a.dck");
    let o = ibm650(&[
        &"trajectory",
        &"--case",
        &"A",
        &"--format",
        &"csv",
        &"--punch",
        &punched,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let result = s.join("result.svg");
    let o = ibm650(&[
        &"deck", &"show", &punched, &"--cards", &"2", &"--svg", &result,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (ours, doc) in [
        (&data, "docs/img/trajectory-data-card.svg"),
        (&result, "docs/img/trajectory-result-card.svg"),
    ] {
        let want = std::fs::read_to_string(root.join(doc)).unwrap();
        let got = std::fs::read_to_string(ours).unwrap();
        // the caption names the deck file; compare the card itself
        let strip = |t: &str| -> String {
            t.lines()
                .filter(|l| !l.contains("<title>") && !l.contains("class=\"caption\""))
                .collect::<Vec<_>>()
                .join("\n")
        };
        assert!(
            strip(&got) == strip(&want),
            "{doc} is stale: regenerate it (docs/reproduction.md, \"The cards\")"
        );
    }
}
