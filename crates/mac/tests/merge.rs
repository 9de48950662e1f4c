//! The E/M/S merge: the three-line form and the one-line form are the same program.

fn soap(src: &str) -> String {
    mac::compile(src, "t.mac")
        .unwrap_or_else(|d| panic!("{d:#?}"))
        .soap
        .lines()
        .skip(1) // the file-name comment is the same anyway
        .collect::<Vec<_>>()
        .join("\n")
}

fn merged(src: &str) -> Vec<String> {
    let mut sink = mac::diag::Sink::new("t.mac");
    let lines = mac::card::logical_lines(src, &mut sink);
    assert!(!sink.has_errors(), "{:#?}", sink.finish());
    lines.iter().map(|l| l.text().trim().to_string()).collect()
}

#[test]
fn three_line_and_one_line_forms_compile_alike() {
    let three = concat!(
        "      INTEGER I\n",
        "      ARRAY A(5)\n",
        "E           2         3\n",
        "M      Y = A   + (X+1)  / B\n",
        "S           I\n",
    );
    let one = concat!(
        "      INTEGER I\n",
        "      ARRAY A(5)\n",
        "      Y = A$I**2 + (X+1)**3 / B\n",
    );
    assert_eq!(soap(three), soap(one));
}

#[test]
fn exponent_over_the_last_character_of_a_name() {
    assert_eq!(merged("E        2\nM  Y = VEL\n"), vec!["Y = VEL**2"]);
    assert_eq!(merged("E       2\nM  Y = VEL\n"), vec!["Y = VEL**2"]);
}

#[test]
fn compound_exponents_and_subscripts_are_parenthesised() {
    assert_eq!(
        merged("E       N-1\nM  Y = X    + B\nS              I,J\n"),
        vec!["Y = X**(N-1)    + B$(I,J)"]
    );
    assert_eq!(merged("M  Y = B\nS       (I,J)\n"), vec!["Y = B$(I,J)"]);
    assert_eq!(merged("E       (N+1)\nM  Y = X\n"), vec!["Y = X**(N+1)"]);
}

#[test]
fn exponent_of_a_parenthesis_and_a_number() {
    assert_eq!(
        merged("E           2\nM  Y = (A+B)\n"),
        vec!["Y = (A+B)**2"]
    );
    assert_eq!(merged("E        N\nM  Y = 10\n"), vec!["Y = 10**N"]);
}

#[test]
fn subscripted_name_with_exponent_takes_subscript_first() {
    assert_eq!(
        merged("E       2\nM  Y = A\nS       K\n"),
        vec!["Y = A$K**2"]
    );
}

#[test]
fn m_card_alone_and_comment_cards() {
    assert_eq!(
        merged("C heading\nM  Y = 1\nC between\n  Z = 2\n"),
        vec!["Y = 1", "Z = 2"]
    );
}

#[test]
fn a_group_is_one_statement_with_several_assignments() {
    assert_eq!(
        merged("E       2      2\nM  R = X , S = Y\n"),
        vec!["R = X**2 , S = Y**2"]
    );
}

/// The three-line examples of docs/mac.md read as the document says.
#[test]
fn examples_in_the_language_reference() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/mac.md"))
        .expect("docs/mac.md");
    let cases = [
        (
            "E        2      N-1\nM   Y = X  + 2*Z      + A  + (P+Q)\nS                        I,J\n",
            "Y = X**2  + 2*Z**(N-1)      + A$(I,J)  + (P+Q)",
        ),
        ("E         2      -1\nM   Y = -X  + A/B   *C\n", "Y = -X**2  + A/B**(-1)   *C"),
        (
            "M   Y = A  + M     + A\nS        I    I,J     I+1\n",
            "Y = A$I  + M$(I,J)     + A$(I+1)",
        ),
        (
            "E          2    2    2\nM     IF  X  + Y  >  R  GO TO 50\n",
            "IF  X**2  + Y**2  >  R**2  GO TO 50",
        ),
        (
            "E                   2    2\nM        V = SQRT(VX  + VY )\n",
            "V = SQRT(VX**2  + VY**2 )",
        ),
        (
            "E               3      2\nM        P = 2*X  - 3*X  + 0.5*X - 7\n",
            "P = 2*X**3  - 3*X**2  + 0.5*X - 7",
        ),
    ];
    for (cards, one_line) in cases {
        assert!(doc.contains(cards.trim_end()), "not in the doc: {cards}");
        assert_eq!(merged(cards), vec![one_line.to_string()], "{cards}");
    }
}

/// docs/mac.md §2.2: each statement's three-line form reads as its one-line form.
#[test]
fn every_statement_in_both_forms() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/mac.md"))
        .expect("docs/mac.md");
    let cases = [
        (
            "E          2\nM     Y = A  + B       - C\nS               I,J       K+1\n",
            "      Y = A**2 + B$(I,J) - C$(K+1)",
        ),
        (
            "E         2     N\nM     IF X   < R  GO TO 10\n",
            "      IF X**2 < R**N GO TO 10",
        ),
        ("M     FOR I = 1 TO N\n", "      FOR I = 1 TO N"),
        (
            "M     READ A , B\nS           I   I,J\n",
            "      READ A$I, B$(I,J)",
        ),
        (
            "E                2\nM     PUNCH X , V  /2\nS            N\n",
            "      PUNCH X$N, V**2/2",
        ),
        (
            "E                   2\nM        D VX = -K*V *VX\n",
            "         D VX = -K*V**2*VX",
        ),
        (
            "E                 3\nM     DEF F(U) = U  + 1\n",
            "      DEF F(U) = U**3 + 1",
        ),
    ];
    for (three, one) in cases {
        assert!(doc.contains(three.trim_end()), "not in the doc: {three}");
        assert!(doc.contains(one), "not in the doc: {one}");
        let squeeze = |s: &str| s.chars().filter(|c| *c != ' ').collect::<String>();
        assert_eq!(squeeze(&merged(three)[0]), squeeze(one), "{three}");
    }
}

/// docs/mac.md §1: the first program in both forms compiles to the same SOAP code.
#[test]
fn the_first_program_in_both_forms() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/mac.md"))
        .expect("docs/mac.md");
    let blocks: Vec<&str> = doc.split("```\n").skip(1).step_by(2).take(2).collect();
    assert!(blocks[0].starts_with("C TABLE OF A CUBIC"), "{}", blocks[0]);
    assert!(blocks[1].contains("P = 2*X**3"), "{}", blocks[1]);
    assert_eq!(soap(blocks[0]), soap(blocks[1]));
}

#[test]
fn continuation_cards_extend_the_statement_before_them() {
    assert_eq!(
        merged("      Y = A + B\nC a comment between is allowed\n+       + C*D\n+     - E\n"),
        vec!["Y = A + B        + C*D      - E"]
    );
    let (three, one) = (
        "E          2\nM     Y = X  + 1\n+     + Z\n",
        "      Y = X**2 + 1 + Z\n",
    );
    assert_eq!(soap(three), soap(one));
}
