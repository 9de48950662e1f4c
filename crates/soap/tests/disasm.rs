//! The disassembler against real SOAP II output: disassembling the reference decks and
//! assembling the result again must load the same words at the same locations.

fn loads(deck: &[String]) -> Vec<(String, String)> {
    // (columns 1-10 + 21-30 = load instruction and location, columns 31-40 = word)
    deck.iter()
        .filter(|c| c.starts_with("6I1954"))
        .map(|c| {
            (
                format!("{}{}", &c[0..10], &c[20..30]),
                c[30..40].to_string(),
            )
        })
        .collect()
}

fn round_trip(rel: &str) {
    let path = kit::require!(rel);
    let deck_text = std::fs::read_to_string(path).unwrap();
    let deck: Vec<String> = deck_text.lines().map(str::to_string).collect();
    let d = soap::disassemble(&deck_text);
    assert!(d.notes.is_empty(), "{rel}: {:?}", d.notes);
    let source = d.lines;
    let again = soap::assemble(&(source.join("\n") + "\n"), &soap::Options::default());
    assert!(again.halt.is_none(), "{rel}: {:?}", again.halt);
    assert_eq!(
        loads(&again.deck),
        loads(&deck),
        "{rel}: loaded words differ"
    );
    assert!(again
        .diagnostics
        .iter()
        .all(|d| d.severity != soap::Severity::Error));
}

#[test]
fn example_deck_round_trips() {
    round_trip("soap2_example1/output/deck_out.dck");
}

#[test]
fn soap_self_assembly_deck_round_trips() {
    round_trip("soap2_build_from_source/output/deck_out.dck");
}

#[test]
fn every_case_deck_round_trips() {
    for name in [
        "comments_signs",
        "errors_ops",
        "opt_basic",
        "opt_branch_shift",
        "opt_collisions",
        "opt_index_core",
        "pseudo_hed_alf",
        "pseudo_reg_equ_syn",
        "quirk_numeric_fields",
    ] {
        round_trip(&format!("soap-cases/{name}/deck_out.dck"));
    }
}

#[test]
fn example_disassembly_lines() {
    let path = kit::require!("soap2_example1/output/deck_out.dck");
    let lines = soap::disassemble(&std::fs::read_to_string(path).unwrap()).lines;
    let has = |l: &str| lines.iter().any(|x| x == l);
    // labels come first as EQU cards
    assert!(has(&format!("{:47}equsetx   0004", "")));
    assert!(has(&format!("{:47}equstart  1000", "")));
    // card 16 of the reference deck (SOAP.md §12.3): RAU ONE STX at SETX
    assert!(has(&format!("{:42}setx rauone   stx   set x", "")));
    // NOP's D stays absolute; regional P0001 = 0027 has no label
    assert!(has(&format!("{:42}startnop 0000 setx", "")));
    assert!(has(&format!("{:42}stx  stu 0027  0030 to 1", "")));
    // constants keep absolute fields; the sign survives
    assert!(has(&format!("{:42}one   00 0000  0001 constants", "")));
    assert!(has(&format!("{:41}-neg   00 0000  0006", "")));
    // pseudo-ops become comments
    assert!(has(&format!("{:40}1      blr 1951  1960 read area", "")));
}

#[test]
fn the_soap_ii_deck_itself_lists_every_card_and_annotates_its_transfer_card() {
    let path = kit::require!("soap2_example1/input/soap/soapII.dck");
    let text = std::fs::read_to_string(path).unwrap();
    let d = soap::disassemble(&text);
    // 1400 cards: 1399 SOAP cards and the transfer card 0A0000100? (HLT 0000 1000)
    assert_eq!(d.notes.len(), 1, "{:?}", d.notes);
    assert_eq!(d.notes[0].line, 1400);
    assert_eq!(
        d.lines.last().unwrap(),
        &format!("{:40}1 1400 transfer hlt 0000 1000", "")
    );
    let words = d
        .lines
        .iter()
        .filter(|l| !l.contains("equ") && l.get(40..41) != Some("1"));
    assert!(words.count() > 1000);
}
