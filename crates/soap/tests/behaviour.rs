//! Behaviour of the assembler on small hand-written decks. Expected values come from SOAP.md
//! (its worked examples and rules, checked there against SIMH), not from this crate's output.

use soap::{assemble, CardKind, HaltKind, Options, Origin, Severity};

/// A type-0 source card with SOAP's fields at their columns (41 type, 42 sign, 43 L, 48 OP,
/// 51 D, 56 D tag, 57 I, 62 I tag, 63 remarks).
fn card(l: &str, op: &str, d: &str, i: &str) -> String {
    format!("{:40} {:1}{l:5}{op:3}{d:5} {i:5}", "", "")
}

fn tagged(l: &str, op: &str, d: &str, dt: &str, i: &str, it: &str) -> String {
    format!("{:40}  {l:5}{op:3}{d:5}{dt:1}{i:5}{it:1}", "")
}

fn run(lines: &[String]) -> soap::Assembly {
    let mut s = lines.join("\n");
    s.push('\n');
    assemble(
        &s,
        &Options {
            file_name: "t.soap".into(),
            ..Default::default()
        },
    )
}

/// (location, op, D, I) of the generating card at `idx` in the listing.
fn word_at(a: &soap::Assembly, idx: usize) -> (i64, u64, u64, u64) {
    let e = &a.listing[idx];
    let w = e.word.expect("generating card");
    (
        e.location.unwrap(),
        w / 100_000_000,
        (w / 10_000) % 10_000,
        w % 10_000,
    )
}

fn symbol(a: &soap::Assembly, name: &str) -> Option<i64> {
    a.symbols
        .iter()
        .find(|s| s.name.trim_end() == name)
        .map(|s| s.value)
}

#[test]
fn kit_example_placements_from_the_spec() {
    // SOAP.md §8.6: `start nop 0000 setx` with START = 1000 by SYN -> L 1000, I 0004;
    // `setx rau one stx` -> 0004, D 0007, I 0011.
    let a = run(&[
        card("", "syn", "start", " 1000"),
        card("start", "nop", " 0000", "setx"),
        card("setx", "rau", "one", "stx"),
    ]);
    assert_eq!(word_at(&a, 1), (1000, 0, 0, 4));
    assert_eq!(word_at(&a, 2), (4, 60, 7, 11));
}

#[test]
fn blank_location_follows_the_chain() {
    // opt_basic: START -> 0000 (position-0 search); `rau x` D 0003, I 0007; `mpy y` at 0007:
    // D 0010, I 10 + 21 = 31.
    let a = run(&[card("start", "rau", "x", ""), card("", "mpy", "y", "")]);
    assert_eq!(word_at(&a, 0), (0, 60, 3, 7));
    assert_eq!(word_at(&a, 1), (7, 19, 10, 31));
    assert_eq!(symbol(&a, "X"), Some(3));
}

#[test]
fn branch_with_blank_d_and_i_gives_i_equal_d() {
    // opt_branch_shift: `nzu` with D and I blank at 0007: D = 7 odd + 4 = 11, I = D.
    let a = run(&[card(" 0007", "nzu", "", "")]);
    assert_eq!(word_at(&a, 0), (7, 44, 11, 11));
}

#[test]
fn shift_table_uses_the_units_digit() {
    // opt_branch_shift: `srt 0000` at 0021 -> 21 odd + 22 = 43; `srd 0000` at 0029 -> 53 -> 0003.
    let a = run(&[
        card(" 0021", "srt", " 0000", ""),
        card(" 0029", "srd", " 0000", ""),
    ]);
    assert_eq!(word_at(&a, 0).3, 43);
    assert_eq!(word_at(&a, 1).3, 3);
}

#[test]
fn accumulator_parity_rule() {
    // §8.3: at 0040, RAU 8002 gives p = 43, odd, base 44, next 49.
    let a = run(&[card(" 0040", "rau", " 8002", "")]);
    assert_eq!(word_at(&a, 0), (40, 60, 8002, 49));
}

#[test]
fn search_skips_taken_words_within_a_position() {
    // §8.6: `alo b` at 0003 with 0011 already taken: I -> 0061.
    let a = run(&[card(" 0001", "nop", " 0000", "  ")]);
    // NOP at 0001: I = 1 + 4 = 5 -> 0005 (free).
    assert_eq!(word_at(&a, 0).3, 5);
    let b = run(&[
        card(" 0000", "nop", " 0000", ""),
        card(" 0000", "nop", " 0000", ""),
    ]);
    assert_eq!(word_at(&b, 0).3, 4);
    assert_eq!(word_at(&b, 1).3, 54);
}

#[test]
fn index_tags_on_drum_and_core() {
    // §4.4: tags add 2000·t (drum) or 200·t (core); ignored on a symbol's first reference.
    let a = run(&[
        tagged(" 0000", "rau", "tab", "a", " 0100", ""),
        tagged(" 0002", "alo", "tab", "b", " 0100", ""),
        tagged(" 0004", "ldd", " 9020", "c", " 0100", ""),
    ]);
    let tab = symbol(&a, "TAB").unwrap();
    assert_eq!(word_at(&a, 0).2 as i64, tab);
    assert_eq!(word_at(&a, 1).2 as i64, tab + 4000);
    assert_eq!(word_at(&a, 2).2, 9620);
}

#[test]
fn regions_and_regional_addresses() {
    // §9 REG: `reg p0027 0028` defines P0001 = 0027 and reserves 0027-0028; p0000 = origin - 1.
    let a = run(&[
        card("", "reg", "p0027", " 0028"),
        card(" 0000", "rau", "p0001", " 0100"),
        card(" 0002", "rau", "p0000", " 0100"),
        card(" 0004", "rau", "p0002", ""),
        card("x", "hlt", " 0000", " 0000"),
    ]);
    assert_eq!(word_at(&a, 1).2, 27);
    assert_eq!(word_at(&a, 2).2, 26);
    // base 28 even + 5 = 33 (free).
    assert_eq!(word_at(&a, 3).3, 33);
    assert_eq!(a.regions, vec![('P', 27)]);
}

#[test]
fn undefined_region_blanks_the_field() {
    let a = run(&[
        card("q0001", "rau", " 0800", ""),
        card("", "rau", "q0002", ""),
    ]);
    assert!(a.listing[0].flags.blank_l);
    assert_eq!(a.listing[0].location, Some(0));
    assert!(a.print[0].ends_with("BLANK L"));
    assert!(a.listing[1].flags.blank_d);
    assert!(a.print[1].ends_with("BLANK D"));
    let d: Vec<_> = a
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .collect();
    assert!(d
        .iter()
        .any(|d| d.column == 43 && d.message.contains("region Q")));
    assert!(d
        .iter()
        .any(|d| d.column == 51 && d.message.contains("region Q")));
}

#[test]
fn heading_applies_to_short_symbols_only() {
    let a = run(&[
        card("", "hed", "x", ""),
        card(" 0000", "rau", "a", " 0100"),
        card(" 0002", "rau", "abcde", " 0100"),
        card("", "hed", "", ""),
        card(" 0004", "rau", "b", " 0100"),
    ]);
    assert!(symbol(&a, "A   X").is_some());
    assert!(symbol(&a, "ABCDE").is_some());
    assert!(symbol(&a, "B").is_some());
    assert!(symbol(&a, "A").is_none());
}

#[test]
fn equ_syn_req_rel() {
    let a = run(&[
        card("", "equ", "ten", " 0010"),
        card("", "syn", "buf", " 0400"),
        card("", "equ", "also", "ten"),
        card("", "rel", " 0100", " 0010"),
        card("", "req", "zz", " 0300"),
        card("", "req", "zy", " 9005"),
        card("", "equ", "bad", "undef"),
        card(" 0350", "nop", " 0000", ""),
        card(" 0010", "nop", " 0000", ""),
    ]);
    assert_eq!(symbol(&a, "TEN"), Some(10));
    assert_eq!(symbol(&a, "ALSO"), Some(10));
    assert_eq!(symbol(&a, "ZZ"), Some(400));
    assert_eq!(symbol(&a, "ZY"), Some(9015));
    assert_eq!(symbol(&a, "BAD"), None);
    assert!(a.print[6].ends_with("    BYPASS"));
    assert_eq!(a.listing[6].kind, CardKind::Bypass);
    // NOP at 0350 wants position 4: the lowest free word there is 0004; NOP at 0010 wants
    // 0014 (EQU reserved nothing).
    assert_eq!(word_at(&a, 7).3, 4);
    assert_eq!(word_at(&a, 8).3, 14);
    let buf = a
        .symbols
        .iter()
        .find(|s| s.name.trim_end() == "BUF")
        .unwrap();
    assert_eq!(buf.origin, Origin::Syn);
    let b = run(&[
        card("", "syn", "buf", " 0004"),
        card(" 0000", "nop", " 0000", ""),
    ]);
    assert_eq!(word_at(&b, 1).3, 54);
}

#[test]
fn blr_and_bla() {
    // SOAP.md §12.1c: after `blr 0000 0099` a new location symbol goes to 0100.
    let a = run(&[
        card("", "blr", " 0000", " 0099"),
        card("a", "hlt", " 0000", " 0000"),
    ]);
    assert_eq!(word_at(&a, 1).0, 100);
    let b = run(&[
        card("", "blr", " 0000", " 1999"),
        card("", "bla", " 0050", " 0050"),
        card("a", "hlt", " 0000", " 0000"),
    ]);
    assert_eq!(word_at(&b, 2).0, 50);
}

#[test]
fn rbr_reserves_relocated_block() {
    let a = run(&[
        card("", "rel", " 0100", " 0010"),
        card("", "rbr", " 0004", " 0004"),
        card(" 0050", "nop", " 0000", ""),
    ]);
    // NOP at 0050 wants position 4: the lowest free word there is still 0004.
    assert_eq!(word_at(&a, 2).3, 4);
    let pat = run(&[
        card("", "rel", " 0100", " 0010"),
        card("", "rbr", " 0004", " 0004"),
        card("", "pat", "", ""),
    ]);
    // availability card of position 4: word 16 has 0104 (digit 2) reserved.
    assert!(pat.deck[7].starts_with("000004045D110111111A"));
}

#[test]
fn bop_restarts_card_numbers() {
    let a = run(&[
        card("start", "rau", "x", ""),
        card("", "bop", "", ""),
        card("start", "rau", "x", ""),
    ]);
    assert!(a.deck[1].starts_with("0?0000800?      0000"));
    assert!(a.deck[2].starts_with("6I1954195C      0001240000800?600003000G"));
}

#[test]
fn pat_punches_fifty_availability_cards() {
    let a = run(&[card("", "blr", " 0000", " 0099"), card("", "pat", "", "")]);
    assert_eq!(a.deck.len(), 52);
    assert_eq!(
        a.deck[2],
        "000000045?001111111A000500095?111111111A001000145?111111111A001500195?111111111A"
    );
    assert_eq!(a.print[2].len(), 108);
    assert_eq!(a.listing[2].kind, CardKind::Availability);
}

#[test]
fn alf_word_and_soap2_echo() {
    // §9 ALF: `hello` -> 68 6573 7376; a blank I is echoed as SOAP2.
    let a = run(&[card(" 0057", "alf", "hello", "")]);
    assert_eq!(word_at(&a, 0), (57, 68, 6573, 7376));
    assert!(a.deck[0].ends_with(" 0057alfhello soap2"));
    assert!(a.print[0].contains("ALF   HELLO   SOAP2"));
}

#[test]
fn illegal_op_keeps_previous_op_digits() {
    let a = run(&[
        card(" 0000", "rau", " 0100", ""),
        card("", "xyz", " 0200", ""),
    ]);
    assert_eq!(word_at(&a, 1).1, 60);
    assert!(a.listing[1].flags.blank_op);
    assert!(a.print[1].ends_with("BLANK OP"));
    let d = a.diagnostics.iter().find(|d| d.column == 48).unwrap();
    assert_eq!(d.severity, Severity::Error);
    assert_eq!((d.line, d.card), (2, 2));
    assert!(d.message.contains("XYZ"));
    assert!(d.to_string().starts_with("t.soap:2:48: error: card 0002:"));
}

#[test]
fn location_outside_drum_is_blank_l() {
    let a = run(&[card(" 2500", "rau", " 0900", "")]);
    assert!(a.listing[0].flags.blank_l);
    assert!(a.deck[0].contains("240000800?"));
}

#[test]
fn x800_and_core_locations() {
    let a = run(&[
        card(" 8002", "rau", " 0100", ""),
        card(" 9000", "rau", " 0100", ""),
    ]);
    assert!(a.deck[0].starts_with("6I1954800?"));
    assert!(a.listing[0].x800);
    assert!(a.deck[1].starts_with("6I1954195C"));
    assert_eq!(word_at(&a, 1).0, 9000);
}

#[test]
fn numeric_fields_follow_simh() {
    // §2.3: ` 100 ` reads 9999; `0100 ` is a symbol.
    let a = run(&[
        card(" 0005", "rau", " 100", ""),
        card(" 0003", "rau", "0100", ""),
    ]);
    assert_eq!(word_at(&a, 0).2, 9999);
    assert!(symbol(&a, "0100").is_some());
}

#[test]
fn comments_and_signs() {
    let src = format!("{:40}1-x    remarks here\n{}\n", "", {
        let mut c = card("neg", " 00", " 0000", " 0006");
        c.replace_range(41..42, "-");
        c
    });
    let a = assemble(&src, &Options::default());
    assert_eq!(a.print[0], format!("1{:14}{:30}", "", "X    REMARKS HERE"));
    assert!(a.deck[1].contains("000000000O -neg"));
}

#[test]
fn uppercase_a_to_i_makes_an_availability_card() {
    let a = run(&[
        card(" 0000", "rau", " 0100", ""),
        card("", "ALO", " 0200", ""),
    ]);
    assert_eq!(a.deck.len(), 1);
    let w = a
        .diagnostics
        .iter()
        .find(|d| d.severity == Severity::Warning)
        .unwrap();
    assert_eq!((w.line, w.column), (2, 48));
    assert!(w.message.contains("availability card"));
}

#[test]
fn symbol_table_full_halts_0111() {
    let mut lines: Vec<String> = (0..400)
        .map(|n| card("", "equ", &format!("y{n:04}"), " 0001"))
        .collect();
    lines.push(card("za", "rau", "zb", ""));
    let a = run(&lines);
    let h = a.halt.clone().unwrap();
    assert_eq!(h.kind, HaltKind::SymbolTableFull);
    assert_eq!(h.kind.stop_code(), Some(111));
    assert_eq!((h.card, h.line, h.column), (401, 401, 43));
    assert_eq!(a.deck.len(), 400);
    assert!(a.has_errors());
}

#[test]
fn drum_packed_halts_0222() {
    let a = run(&[
        card("", "blr", " 0000", " 1996"),
        card("a", "rau", "b", ""),
        card("", "alo", "c", ""),
    ]);
    assert_eq!(word_at(&a, 1), (1997, 60, 1998, 1999));
    let h = a.halt.unwrap();
    assert_eq!(h.kind, HaltKind::DrumPacked);
    assert_eq!(h.column, 51);
    assert_eq!(a.deck.len(), 2);
}

#[test]
fn unsupported_paths_stop_with_a_reason() {
    let t3 = assemble(&format!("{:40}3\n", ""), &Options::default());
    assert_eq!(t3.halt.unwrap().kind, HaltKind::BadCardType(3));
    let garbage = run(&[card("", " ra", " 0001", "")]);
    assert_eq!(garbage.halt.unwrap().kind, HaltKind::GarbageOp);
    let lp = run(&[card("", "blr", " 0010", " 0005")]);
    assert!(matches!(lp.halt.unwrap().kind, HaltKind::EndlessLoop(_)));
    // §8.4: SYN of 9999 clears digit 1 of ALO's timing word; the next ALO crashes SOAP II.
    let dmg = run(&[
        card("", "syn", "x", " 9999"),
        card(" 0000", "alo", " 0001", ""),
    ]);
    assert_eq!(dmg.halt.unwrap().kind, HaltKind::TimingDamaged(15));
}

#[test]
fn syn_of_core_address_damages_ufa_timing() {
    // quirk_syn_core: SYN 9046 sets UFA's even D delta to 0.
    let a = run(&[
        card("", "syn", "bf2", " 9046"),
        card(" 0004", "ufa", "", ""),
    ]);
    assert_eq!(word_at(&a, 1).2, 4);
}

#[test]
fn type2_cards_are_non_generating_but_reserve() {
    let a = run(&[
        card("", "rel", " 0100", " 0010"),
        format!("{:40}2  0005rau 0010  0020", ""),
        card("", "pat", "", ""),
    ]);
    assert!(a.deck[1].starts_with("0?0000800?      0002"));
    assert!(a.print[1].starts_with("2 0005    RAU"));
    assert_eq!(a.listing[1].kind, CardKind::Relocatable);
    // 0105 = position 5, word 20, digit 2.
    assert!(a.deck[8].starts_with("000005045E110111111A"));
}

#[test]
fn blank_line_is_a_blank_op_instruction() {
    let a = assemble("\n", &Options::default());
    assert_eq!(a.deck[0], "6I1954195C      0001240000800?000005000E");
    assert!(a.print[0].ends_with("0000        0005  0005 BLANK OP"));
}

#[test]
fn json_and_listing() {
    let a = run(&[
        card("start", "rau", "x", ""),
        card("x", " 00", " 0000", " 0005"),
    ]);
    let v: serde_json::Value = serde_json::from_str(&a.to_json()).unwrap();
    assert_eq!(v["deck"].as_array().unwrap().len(), 2);
    assert_eq!(v["listing"][0]["location"], 0);
    assert_eq!(v["symbols"][0]["name"], "START");
    let l = a.listing_text();
    assert!(l.contains("SYMBOLS (2)"));
    assert!(l.contains("START  0000"));
}

#[test]
fn latencies_in_listing() {
    // 0011 taken by the first card's location? No: absolute locations are not reserved, but
    // the searches reserve. Second NOP at 0000 wants 0004 (taken) -> 0054: 0 word times lost
    // (same position); a full position moves one word time later.
    let a = run(&[
        card(" 0000", "nop", " 0000", ""),
        card(" 0000", "nop", " 0000", ""),
    ]);
    assert_eq!(a.listing[1].i_latency, Some(0));
    let mut lines = vec![card("", "blr", " 0004", " 0004")];
    for b in 1..40 {
        lines.push(card(
            "",
            "blr",
            &format!(" {:04}", 4 + 50 * b),
            &format!(" {:04}", 4 + 50 * b),
        ));
    }
    lines.push(card(" 0000", "nop", " 0000", ""));
    let b = run(&lines);
    let e = b.listing.last().unwrap();
    assert_eq!(e.i_optimum, Some(4));
    assert_eq!(e.i_latency, Some(1));
}

#[test]
fn damaged_timing_digit_matters_only_when_tested() {
    // SYN of 9899 clears digit X of ALO's timing word (walk word 215, digit 7). SOAP II tests
    // X only when it computes an I optimum (sub 13), so ALO with a given drum I still assembles.
    let a = run(&[
        card("", "syn", "x", " 9899"),
        card(" 0000", "alo", " 0001", " 0002"),
        card(" 0004", "alo", " 0001", ""),
    ]);
    assert_eq!(word_at(&a, 1), (0, 15, 1, 2));
    let h = a.halt.unwrap();
    assert_eq!(h.kind, HaltKind::TimingDamaged(15));
    assert_eq!(h.column, 57);
}

#[test]
fn equ_value_lookup_halts_when_the_table_is_full() {
    // SOAP II's symbol routine (sub 6) halts on any unknown symbol when 400 are stored, also
    // for the value field of EQU, which would otherwise only be bypassed.
    let mut lines: Vec<String> = (0..400)
        .map(|n| card("", "equ", &format!("y{n:04}"), " 0001"))
        .collect();
    lines.push(card("", "equ", "y0001", "nosym"));
    let a = run(&lines);
    let h = a.halt.unwrap();
    assert_eq!((h.kind, h.column), (HaltKind::SymbolTableFull, 57));
    // an existing symbol as value is fine
    let mut ok: Vec<String> = (0..400)
        .map(|n| card("", "equ", &format!("s{n:03}z"), " 0001"))
        .collect();
    ok.push(card("", "equ", "s000z", "s001z"));
    let a = run(&ok);
    assert!(a.halt.is_none());
    assert_eq!(a.print[400].len(), 45);
}

#[test]
fn blank_i_keeps_the_chain_on_the_data_word() {
    // errors_ops: `rau 0600 q0003` at 0009 -> BLANK I, I digits 0000; OPREG := ORBAL is skipped, so
    // the next blank location is the D equivalent (0600).
    let a = run(&[
        card(" 0009", "rau", " 0600", "q0003"),
        card("", "hlt", " 0000", " 0000"),
    ]);
    assert!(a.listing[0].flags.blank_i);
    assert_eq!(word_at(&a, 0), (9, 60, 600, 0));
    assert!(a.print[0].ends_with("0009    60  0600       BLANK I"));
    assert_eq!(word_at(&a, 1).0, 600);
    assert!(a
        .diagnostics
        .iter()
        .any(|d| d.column == 57 && d.severity == Severity::Error));
}

#[test]
fn negative_regional_address_is_an_error() {
    // region A at origin 0000: a0000 = 0 + 0 - 1 = -1.
    let a = run(&[
        card("", "reg", "a0000", " 0000"),
        card(" 0100", "rau", "a0000", " 0200"),
    ]);
    assert!(a.listing[1].flags.blank_d);
    assert!(a.diagnostics.iter().any(|d| d.message.contains("negative")));
}

#[test]
fn bypass_of_a_bad_regional_value() {
    let a = run(&[card("", "syn", "bd2", "q0001")]);
    assert_eq!(a.listing[0].kind, CardKind::Bypass);
    assert!(a.print[0].ends_with("BYPASS"));
    assert_eq!(a.print[0].len(), 55);
    assert!(a
        .diagnostics
        .iter()
        .any(|d| d.column == 57 && d.message.contains("BYPASS")));
}

#[test]
fn halts_are_explained() {
    let a = run(&[
        card("", "blr", " 0000", " 1999"),
        card("x", "hlt", " 0000", " 0000"),
    ]);
    let h = a.halt.clone().unwrap();
    assert_eq!(h.kind.stop_code(), Some(222));
    assert!(h.kind.simh_stop().unwrap().contains("STOP  0222"));
    assert!(h.kind.message().contains("0222"));
    let listing = a.listing_text();
    assert!(listing.contains("HALT at card 0002"));
}

#[test]
fn type2_before_rel_warns() {
    let a = run(&[format!("{:40}2  0005rau 0010  0020", "")]);
    assert!(a
        .diagnostics
        .iter()
        .any(|d| d.severity == Severity::Warning && d.message.contains("REL")));
}

#[test]
fn pseudo_op_on_a_type2_card_is_an_illegal_instruction() {
    // SOAP.md §6.1/§10: `2 0005 blr 0010 0020` reserves 0105; `2 0007 equ abc` defines ABC as
    // a D symbol.
    let a = run(&[
        card("", "rel", " 0100", " 0010"),
        format!("{:40}2  0005blr 0010  0020", ""),
        format!("{:40}2  0007equabc", ""),
        card("", "pat", "", ""),
    ]);
    assert_eq!(a.listing[1].kind, CardKind::Relocatable);
    assert!(symbol(&a, "ABC").is_some());
    // position 5, word 20: 0105 (digit 2) reserved
    assert!(a.deck[4 + 5].starts_with("000005045E110"));
    // position 7, word 28: 0107 (digit 2) reserved
    assert!(a.deck[4 + 7].starts_with("000007045G110"));
}

fn run_continuing(lines: &[String]) -> soap::Assembly {
    let mut s = lines.join("\n");
    s.push('\n');
    assemble(
        &s,
        &Options {
            continue_after_halt: true,
            ..Default::default()
        },
    )
}

#[test]
fn operator_continues_after_drum_packed() {
    // SOAP.md §13: after GO the drum-full flag makes this and every later search fail (BLANK
    // D/I), a blank location becomes BLANK L, until BLA clears the flag.
    let a = run_continuing(&[
        card("", "blr", " 0000", " 1996"),
        card("a", "rau", "b", ""),
        card("", "alo", "c", ""),
        card("", "stl", "d", ""),
        card("", "bla", " 0100", " 0100"),
        card("e", "hlt", " 0000", " 0000"),
    ]);
    assert!(a.halt.is_none());
    assert_eq!(a.stops.len(), 1);
    assert_eq!(a.stops[0].kind, HaltKind::DrumPacked);
    assert_eq!(a.stops[0].card, 3);
    let f = a.listing[2].flags;
    assert!(!f.blank_l && f.blank_d && f.blank_i);
    assert_eq!(a.listing[2].location, Some(1999));
    let f = a.listing[3].flags;
    assert!(f.blank_l && f.blank_d && f.blank_i);
    assert!(a.print[3].ends_with("BLANK L"));
    assert_eq!(word_at(&a, 5).0, 100);
    assert!(symbol(&a, "C").is_none());
}

#[test]
fn operator_continues_after_symbol_table_full() {
    // SOAP.md §13: the field is treated as an error; later overflows do not stop again until BOP.
    let mut lines: Vec<String> = (0..400)
        .map(|n| card("", "equ", &format!("y{n:04}"), " 0001"))
        .collect();
    lines.push(card("za", "rau", "zb", "zc"));
    lines.push(card("", "equ", "zz", " 0005"));
    lines.push(card("", "bop", "", ""));
    lines.push(card("start", "rau", "x", ""));
    let a = run_continuing(&lines);
    assert!(a.halt.is_none());
    assert_eq!(a.stops.len(), 1);
    assert_eq!(a.stops[0].kind, HaltKind::SymbolTableFull);
    let f = a.listing[400].flags;
    assert!(f.blank_l && f.blank_d && f.blank_i);
    assert_eq!(a.listing[401].kind, CardKind::Bypass);
    assert_eq!(word_at(&a, 403), (0, 60, 3, 7));
}

/// The 4-8 punch (`'`, `@`) reads as `-`, code 30, as the reference simulator's 533 reads it
/// (its column-to-character conversion maps 4-8 to `-`; the kit's SOAP IIA source has `syn'`
/// and `std'`), so `a'b` and `a-b` are one symbol. (The 650's code table also has 49 for a
/// second minus, which no card read delivers.)
#[test]
fn four_eight_punch_reads_as_minus() {
    let a = run(&[card("x", "alf", "a'b@c", "")]);
    assert_eq!(a.listing[0].word, Some(6130623063));
    assert!(a.deck[0].contains("613062306C"), "{}", a.deck[0]);
    assert!(a.deck[0].ends_with("x    alfa-b-c soap2"), "{}", a.deck[0]);
    let a = run(&[card("a'b", "rau", "a-b", ""), card("a-b", "ral", "a'b", "")]);
    assert_eq!(a.symbols.len(), 1);
}

/// Found by the differential test: after a comment and after a pseudo-op that is not bypassed
/// (ALF and PAT excepted), SOAP II reads the next card with the read instruction held in the upper accumulator, so the
/// end of the deck is SIMH's "I/O Error" at IC 08003.
#[test]
fn read_after_non_generating_pseudo_ops_is_at_8003() {
    let end = |last: String| {
        run(&[card("x", "rau", " 0100", ""), last])
            .simh_end
            .unwrap()
    };
    let at = |ic: &str| format!("I/O Error, IC: {ic} ( 7019991998+   RD    1999  1998 )");
    for last in [
        card("", "blr", " 0100", " 0100"),
        card("", "bla", " 0100", " 0100"),
        card("", "reg", "p0100", " 0110"),
        card("", "hed", "j", ""),
        card("", "bop", "", ""),
        card("", "rel", " 0100", " 0010"),
        format!("{:40}1 comment", ""),
        card("", "equ", "y", "x"),
        card("", "syn", "y", "x"),
        card("", "equ", "y", ""),
        card("", "equ", "y", " 0100"),
        card("", "syn", "y", " 0100"),
    ] {
        assert_eq!(end(last.clone()), at("08003"), "{last}");
    }
    for last in [
        card("", "equ", "y", "undef"),
        card("", "syn", "y", "undef"),
        card("y", "alf", "hello", ""),
        card("", "rau", " 0100", ""),
    ] {
        assert_eq!(end(last.clone()), at("01950"), "{last}");
    }
    assert_eq!(end(card("", "pat", "", "")), at("01196"));
}

/// Found by the differential test: an illegal op keeps the op digits of the word SOAP II built
/// last, and after PAT that is 00 1549 1999 (PAT builds its availability cards in the same
/// register; its last position word stays), seen whole with BLANK D and BLANK I.
#[test]
fn illegal_op_after_pat_keeps_pats_last_word() {
    let a = run(&[
        card("", "sib", " 0100", " 0200"),
        card("", "pat", "", ""),
        card("", "xyz", " 0300", " 0400"),
        card("", "pat", "", ""),
        card("", "xyz", "q0001", "q0002"),
    ]);
    let xyz: Vec<_> = a
        .listing
        .iter()
        .filter(|e| e.source.contains("XYZ"))
        .collect();
    let e = xyz[0];
    assert!(e.flags.blank_op);
    assert_eq!(e.word, Some(300_0400));
    let e = xyz[1];
    assert!(e.flags.blank_op && e.flags.blank_d && e.flags.blank_i);
    assert_eq!(e.word, Some(15_491_999));
    let a = run(&[
        card("", "sib", " 0100", " 0200"),
        card("", "xyz", " 0300", " 0400"),
    ]);
    assert_eq!(a.listing.last().unwrap().word, Some(28_0300_0400));
}
