//! Tests against the SIMH reference outputs of the kit (never copied into the repo): deck
//! round trips, the CARDDECK join, and the SOAP and 8WORD punch wirings reproducing SIMH's
//! cards and 407 print lines byte for byte.

use biquinary::Word;
use cards::wiring::{eightword, soap};
use cards::{join, punch_card, read_card, Card, Deck, Wiring};

fn load(rel: &str) -> Option<Vec<u8>> {
    let p = kit::file(rel)?;
    Some(std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
}

fn print_lines(bytes: &[u8]) -> Vec<String> {
    let text = String::from_utf8(bytes.to_vec()).expect("print.txt is ASCII");
    assert!(text.ends_with("\r\n"));
    text.split_terminator("\r\n").map(str::to_string).collect()
}

const PUNCHED: &[&str] = &[
    "soap2_example1/output/deck_out.dck",
    "soap2_example1/output/deck_out_run.dck",
    "soap2_build_from_source/output/deck_out.dck",
];

fn soap_cases() -> Vec<String> {
    let Some(dir) = kit::folder("soap-cases") else {
        return vec![];
    };
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn simh_punch_files_round_trip_byte_identically() {
    let mut files: Vec<String> = PUNCHED.iter().map(|s| s.to_string()).collect();
    files.extend(
        soap_cases()
            .iter()
            .map(|c| format!("soap-cases/{c}/deck_out.dck")),
    );
    for f in files {
        let Some(bytes) = load(&f) else { return };
        let deck = Deck::parse(&bytes).unwrap_or_else(|e| panic!("{f}:{e}"));
        assert_eq!(deck.to_text().as_bytes(), &bytes[..], "{f}");
    }
}

#[test]
fn carddeck_join_gives_deck_in() {
    let (Some(a), Some(b), Some(want)) = (
        load("soap2_build_from_source/input/soap/soapII_condensed_card.dck"),
        load("soap2_build_from_source/input/soap/soap_src.txt"),
        load("soap2_build_from_source/output/deck_in.dck"),
    ) else {
        return;
    };
    let joined = join(&[Deck::parse(&a).unwrap(), Deck::parse(&b).unwrap()]);
    assert_eq!(joined.to_text(), String::from_utf8(want).unwrap());
}

/// The run stage of soap2_example1: print.txt lines after the SOAP listing are the 8WORD print
/// lines of deck_out_run.dck.
#[test]
fn eightword_punch_reproduces_run_stage() {
    let (Some(deck), Some(print), Some(listing)) = (
        load("soap2_example1/output/deck_out_run.dck"),
        load("soap2_example1/output/print.txt"),
        load("soap2_example1/output/deck_out.dck"),
    ) else {
        return;
    };
    let deck = Deck::parse(&deck).unwrap();
    let lines = print_lines(&print);
    let skip = Deck::parse(&listing).unwrap().len();
    assert_eq!(lines.len(), skip + deck.len());
    for (i, card) in deck.cards.iter().enumerate() {
        let r = read_card(Wiring::EightWord, card);
        let out = punch_card(Wiring::EightWord, &r.words);
        assert_eq!(out.card.as_ref(), Some(card), "card {}", i + 1);
        assert_eq!(
            out.print_line.as_deref(),
            Some(&lines[skip + i][..]),
            "card {}",
            i + 1
        );
    }
}

/// Rebuild the 10 punch-band words SOAP II gave the SOAP punch wiring from its output card and
/// listing line: w1–w6 from the echoed source (cols 41–72), w7 the assembled word, w8 location
/// and type, w9 card number, w10 the flags (from the card's form and the listing's blanks).
fn soap_punch_words(card: &Card, line: &str) -> [Word; 10] {
    let text = card.to_text();
    let head = &text[..text.len().min(10)];
    let w = |s: &str| -> Word { s.parse().unwrap() };
    if !matches!(head, "0?0000800?" | "6I1954195C" | "6I1954800?") {
        // availability card: 8 words 12-punched on units
        let r = eightword::read(card);
        let mut words = r.words;
        words[9] = w("800000");
        return words;
    }
    let mut words = soap::read(card, false);
    let full = eightword::read(card);
    let generating = head != "0?0000800?";
    let negative = card.char_at(42) == '-';
    words[6] = if generating {
        full.words[3].with_sign(negative)
    } else {
        Word::ZERO
    };
    let ty = card.char_at(41).to_digit(10).unwrap_or(0) as u64;
    let loc = full.words[2].field(8, 5).unwrap() as u64;
    words[7] = Word::from_magnitude(false, loc * 10_000 + ty).unwrap();
    words[8] = full.words[1];
    let mut flags = 0u64;
    let mut set = |k: u32, on: bool| {
        if on {
            flags += 8 * 10u64.pow(k - 1);
        }
    };
    set(10, card.char_at(41) != ' ');
    set(9, negative);
    set(8, line.ends_with("BYPASS"));
    set(7, !generating && ty == 0);
    set(5, head == "6I1954800?");
    if generating {
        let blank = |a: usize, b: usize| line.get(a - 1..b).is_some_and(|s| s.trim().is_empty());
        set(4, blank(50, 53));
        set(3, blank(62, 65));
        set(2, blank(68, 71));
        set(1, blank(58, 59));
    }
    words[9] = Word::from_magnitude(false, flags).unwrap();
    words
}

fn check_soap_listing(deck_rel: &str, print_rel: &str) {
    let (Some(deck), Some(print)) = (load(deck_rel), load(print_rel)) else {
        return;
    };
    let deck = Deck::parse(&deck).unwrap();
    let lines = print_lines(&print);
    assert!(lines.len() >= deck.len(), "{print_rel}");
    for (i, card) in deck.cards.iter().enumerate() {
        let words = soap_punch_words(card, &lines[i]);
        let out = punch_card(Wiring::Soap, &words);
        let ctx = format!("{deck_rel} card {}", i + 1);
        assert_eq!(out.card.map(|c| c.to_text()), Some(card.to_text()), "{ctx}");
        assert_eq!(out.print_line.as_deref(), Some(&lines[i][..]), "{ctx}");
    }
}

#[test]
fn soap_punch_reproduces_example1_listing() {
    check_soap_listing(
        "soap2_example1/output/deck_out.dck",
        "soap2_example1/output/print.txt",
    );
}

#[test]
fn soap_punch_reproduces_soap_assembling_itself() {
    check_soap_listing(
        "soap2_build_from_source/output/deck_out.dck",
        "soap2_build_from_source/output/print.txt",
    );
}

#[test]
fn soap_punch_reproduces_every_soap_case() {
    for c in soap_cases() {
        check_soap_listing(
            &format!("soap-cases/{c}/deck_out.dck"),
            &format!("soap-cases/{c}/print.txt"),
        );
    }
}

/// Reading the SOAP source of example 1 with the SOAP wiring and echoing the fields through the
/// punch gives SIMH's cols 41–72.
#[test]
fn soap_read_of_example1_source_matches_the_echo() {
    let (Some(src), Some(out)) = (
        load("soap2_example1/input/soap/soap_example_1_src.txt"),
        load("soap2_example1/output/deck_out.dck"),
    ) else {
        return;
    };
    let src = Deck::parse(&src).unwrap();
    let out = Deck::parse(&out).unwrap();
    assert_eq!(src.len(), out.len());
    for (i, (s, o)) in src.cards.iter().zip(&out.cards).enumerate() {
        let r = read_card(Wiring::Soap, s);
        assert!(!r.load_card);
        let echoed = soap::read(o, false);
        assert_eq!(r.words[..6], echoed[..6], "card {}", i + 1);
        assert_eq!(r.words[9], echoed[9], "card {}", i + 1);
    }
}

/// soapII.dck is an 8WORD deck of 1-word load cards: every card is a load card whose word 3 is
/// STD aaaa 8000 (or a NOP card), and load_card_for_word rebuilds the same card.
#[test]
fn soap_deck_load_cards_rebuild() {
    let Some(bytes) = load("soap2_example1/input/soap/soapII.dck") else {
        return;
    };
    let deck = Deck::parse(&bytes).unwrap();
    let mut rebuilt = 0;
    for (i, card) in deck.cards.iter().enumerate() {
        let r = read_card(Wiring::Soap, card);
        assert!(r.load_card, "card {}", i + 1);
        let w = r.words;
        if w[0].magnitude().unwrap() == 6919541953 && w[2].field(10, 9).unwrap() == 24 {
            let addr = w[2].field(8, 5).unwrap() as u16;
            let num = w[1].magnitude().unwrap() as u32;
            let again = cards::load_card_for_word(addr, w[3], num);
            let text = card.to_text();
            assert_eq!(
                again.to_text(),
                text[..text.len().min(40)].trim_end(),
                "card {}",
                i + 1
            );
            rebuilt += 1;
        }
    }
    assert!(rebuilt > 1000, "{rebuilt}");
}

/// PAT output: the availability cards of pseudo_pat are exactly the 12-punched 8-word cards.
#[test]
fn split_pat_finds_the_availability_cards() {
    let Some(bytes) = load("soap-cases/pseudo_pat/deck_out.dck") else {
        return;
    };
    let deck = Deck::parse(&bytes).unwrap();
    let (rest, pat) = cards::split_pat(&deck);
    assert_eq!(pat.len(), 50);
    assert_eq!(rest.len(), deck.len() - 50);
    assert!(rest.cards.iter().all(|c| !c.to_text().ends_with('A')));
    let (_, five) = cards::split_5cd(&deck);
    assert!(five.is_empty());
}

/// Every input deck of the kit parses, and every card of the self-starting condensed SOAP deck
/// is a load card.
#[test]
fn kit_input_decks_parse() {
    for f in [
        "soap2_example1/input/soap/soapII.dck",
        "soap2_example1/input/soap/soap_example_1_src.txt",
        "soap2_build_from_source/input/soap/soapII_condensed_card.dck",
        "soap2_build_from_source/input/soap/soap_src.txt",
    ] {
        let Some(bytes) = load(f) else { return };
        let deck = Deck::parse(&bytes).unwrap_or_else(|e| panic!("{f}:{e}"));
        assert!(!deck.is_empty(), "{f}");
    }
    let Some(bytes) = load("soap2_build_from_source/input/soap/soapII_condensed_card.dck") else {
        return;
    };
    let deck = Deck::parse(&bytes).unwrap();
    assert!(deck
        .cards
        .iter()
        .all(|c| read_card(Wiring::EightWord, c).load_card));
}

/// For every SOAP case, the non-load source cards read with the SOAP wiring carry the same
/// fields (words 1–6 and the type/sign word) as SOAP II echoed into the punched cards, card for
/// card; source cards with a 12-punch (upper case A–I) are load cards and produce no output.
#[test]
fn soap_read_of_every_case_matches_the_echo() {
    let mut compared = 0;
    let cases = soap_cases();
    for c in &cases {
        let (Some(src), Some(out)) = (
            load(&format!("soap-cases/{c}/src.txt")),
            load(&format!("soap-cases/{c}/deck_out.dck")),
        ) else {
            return;
        };
        let src = Deck::parse(&src).unwrap();
        let out = Deck::parse(&out).unwrap();
        let read: Vec<_> = src
            .cards
            .iter()
            .map(|s| read_card(Wiring::Soap, s))
            .filter(|r| !r.load_card)
            .collect();
        let echoed: Vec<_> = out
            .cards
            .iter()
            .filter(|o| !cards::ops::is_pat_card(o))
            .collect();
        assert!(echoed.len() <= read.len(), "{c}");
        for (i, (r, o)) in read.iter().zip(&echoed).enumerate() {
            let e = soap::read(o, false);
            let ctx = format!("{c} output card {}", i + 1);
            let alf = r.words[3].field(10, 5).unwrap() == 617366;
            assert_eq!(r.words[..2], e[..2], "{ctx}");
            if !(alf && r.words[2].is_zero()) {
                assert_eq!(r.words[2], e[2], "{ctx}");
            }
            assert_eq!(r.words[3..6], e[3..6], "{ctx}");
            assert_eq!(r.words[9], e[9], "{ctx}");
            compared += 1;
        }
    }
    assert!(cases.is_empty() || compared > 200, "{compared}");
}
