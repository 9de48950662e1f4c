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
    let source = soap::disassemble(&deck_text).expect("SOAP II deck disassembles");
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
    let lines = soap::disassemble(&std::fs::read_to_string(path).unwrap()).unwrap();
    // card 16 of the reference deck (SOAP.md §12.3): RAU 0007 0011 at 0004, symbol setx.
    assert_eq!(lines[15], format!("{:42} 0004rau 0007  0011 setx", ""));
    assert_eq!(lines[37], format!("{:41}- 0050nop 0000  0006 neg", ""));
}
