//! One test per diagnostic message: the message, its card and column, and that it comes alone
//! (no cascade).

fn diagnose(src: &str) -> Vec<mac::Diagnostic> {
    match mac::compile(src, "t.mac") {
        Ok(c) => panic!("expected an error, got a program:\n{}", c.soap),
        Err(d) => d,
    }
}

/// Assert exactly one diagnostic, at (card, col), containing `text`.
fn one(src: &str, card: usize, col: usize, text: &str) {
    let d = diagnose(src);
    assert_eq!(d.len(), 1, "expected one diagnostic, got {d:#?}");
    let d = &d[0];
    assert!(
        d.message.contains(text),
        "message {:?} does not contain {text:?}",
        d.message
    );
    assert_eq!(
        (d.pos.card, d.pos.col),
        (card, col),
        "position of {:?}",
        d.message
    );
    assert_eq!(d.file, "t.mac");
}

macro_rules! diag_test {
    ($name:ident, $src:expr, $card:expr, $col:expr, $text:expr) => {
        #[test]
        fn $name() {
            one($src, $card, $col, $text);
        }
    };
}

// --- cards and the E/M/S merge ---
diag_test!(
    card_too_long,
    &format!(" X = 1{}2\n", " ".repeat(80)),
    1,
    81,
    "longer than 80 columns"
);
diag_test!(
    unknown_card_type,
    "Q X = 1\n",
    1,
    1,
    "unknown card type 'Q'"
);
diag_test!(
    orphan_exponent,
    "E      2\n  X = 1\n",
    1,
    8,
    "orphan exponent (E) card"
);
diag_test!(
    orphan_subscript,
    "  X = 1\nS      I\n",
    2,
    8,
    "orphan subscript (S) card"
);
diag_test!(
    exponent_over_operator,
    "E    2\nM  Y = X\n",
    1,
    6,
    "misaligned exponent '2': it stands over '='"
);
diag_test!(
    exponent_over_nothing,
    "E          2\nM  Y = X\n",
    1,
    12,
    "misaligned exponent '2': it stands over nothing"
);
diag_test!(
    subscript_under_number,
    "      ARRAY A(3)\nM  Y = 2 \nS       I\n",
    3,
    9,
    "only a name can take a subscript"
);
diag_test!(
    second_exponent_same_token,
    "E      2 4\nM  Y = XY\n",
    1,
    10,
    "a second exponent '4'"
);

// --- lexer and parser ---
diag_test!(
    unexpected_character,
    "  X = 1 # 2\n",
    1,
    9,
    "unexpected character '#'"
);
diag_test!(
    expected_operand,
    "  X = 1 + *\n",
    1,
    11,
    "expected an operand, found '*'"
);
diag_test!(
    expected_close_paren,
    "  X = (1 + 2\n",
    1,
    13,
    "expected ')', found end of card"
);
diag_test!(
    trailing_tokens,
    "  STOP 5\n",
    1,
    8,
    "unexpected number 5 after the end of the statement"
);
diag_test!(
    unknown_statement,
    "  PAUSE\n",
    1,
    3,
    "unknown statement PAUSE"
);
diag_test!(
    expected_statement,
    "  + X\n",
    1,
    3,
    "expected a statement, found '+'"
);
diag_test!(
    label_range,
    "  GO TO 10000\n",
    1,
    9,
    "statement number 10000 is not in 1..9999"
);
diag_test!(
    expected_label,
    "  GO TO X\n",
    1,
    9,
    "expected a statement number, found name X"
);
diag_test!(
    expected_to,
    "  GO 10\n",
    1,
    6,
    "expected TO, found number 10"
);
diag_test!(
    if_without_relation,
    "  IF X GO TO 10\n   10 STOP\n",
    1,
    8,
    "expected a relation"
);
diag_test!(
    for_step_not_constant,
    "      INTEGER I\n  FOR I = 1 TO 2 STEP N\n  END\n",
    2,
    23,
    "the STEP of a FOR must be an integer constant"
);
diag_test!(
    for_step_zero,
    "      INTEGER I\n  FOR I = 1 TO 2 STEP 0\n  END\n",
    2,
    23,
    "the STEP of a FOR must not be zero"
);
diag_test!(
    integrate_without_colon,
    "  INTEGRATE T STEP H X\n  D X = 1\n  END\n",
    1,
    22,
    "expected ':' before the list"
);
diag_test!(
    array_dims_not_constant,
    "  ARRAY A(N)\n",
    1,
    11,
    "array dimensions must be integer constants"
);
diag_test!(
    assignment_without_value,
    "  X = \n",
    1,
    6,
    "expected an operand, found end of card"
);

// --- block structure ---
diag_test!(
    end_without_block,
    "  X = 1\n  END\n",
    2,
    3,
    "END without a FOR, INTEGRATE or SUBROUTINE"
);
diag_test!(
    block_without_end,
    "      INTEGER I\n  FOR I = 1 TO 3\n  X = 1\n",
    2,
    3,
    "this block has no END"
);
diag_test!(
    subroutine_not_outer,
    "      INTEGER I\n  FOR I = 1 TO 3\n  SUBROUTINE S\n  END\n  END\n",
    3,
    14,
    "a SUBROUTINE must stand at the outer level"
);
diag_test!(
    subroutine_twice,
    "  SUBROUTINE S\n  END\n  SUBROUTINE S\n  END\n",
    3,
    14,
    "subroutine S is defined twice"
);
diag_test!(
    return_outside,
    "  RETURN\n",
    1,
    3,
    "RETURN outside a SUBROUTINE"
);
diag_test!(
    call_unknown,
    "  CALL S\n",
    1,
    8,
    "no SUBROUTINE S in this program"
);

// --- statement numbers ---
diag_test!(
    label_undefined,
    "  GO TO 10\n",
    1,
    9,
    "statement number 10 is not defined"
);
diag_test!(
    label_twice,
    "   10 X = 1\n   10 Y = 2\n",
    2,
    4,
    "statement number 10 is used twice"
);
diag_test!(
    goto_into_subroutine,
    "  GO TO 10\n  SUBROUTINE S\n   10 X = 1\n  END\n",
    1,
    9,
    "jumps into or out of a SUBROUTINE"
);

// --- names and declarations ---
diag_test!(
    name_too_long,
    "  ALTITUDE = 1\n",
    1,
    3,
    "name ALTITUDE is longer than 5 characters"
);
diag_test!(
    name_regional,
    "  X1234 = 1\n",
    1,
    3,
    "has the form of a SOAP regional address"
);
diag_test!(
    integer_twice,
    "  INTEGER I, I\n",
    1,
    14,
    "I is declared INTEGER twice"
);
diag_test!(
    array_twice,
    "  ARRAY A(2), A(3)\n",
    1,
    15,
    "array A is declared twice"
);
diag_test!(
    array_three_dims,
    "  ARRAY A(2,2,2)\n",
    1,
    9,
    "array A has more than 2 dimensions"
);
diag_test!(
    array_empty,
    "  ARRAY A(0)\n",
    1,
    9,
    "array A must have 1..1000 elements"
);
diag_test!(
    integer_and_array,
    "  INTEGER A\n  ARRAY A(2)\n",
    1,
    11,
    "A is declared both INTEGER and ARRAY"
);
diag_test!(
    def_builtin,
    "  DEF SIN(X) = X\n",
    1,
    7,
    "SIN is a built-in function"
);
diag_test!(
    def_twice,
    "  DEF F(X) = X\n  DEF F(Y) = Y\n",
    2,
    7,
    "statement function F is defined twice"
);

// --- expressions ---
diag_test!(
    constant_range,
    "  X = 1.0E60\n",
    1,
    7,
    "constant 1.0E60 is outside the 653's range"
);
diag_test!(
    integer_constant_too_long,
    "  INTEGER I\n  I = 12345678901\n",
    2,
    7,
    "integer constant 12345678901 has more than 10 digits"
);
diag_test!(
    array_without_subscripts,
    "  ARRAY A(3)\n  X = A\n",
    2,
    7,
    "array A needs subscripts"
);
diag_test!(
    function_without_arguments,
    "  DEF F(Y) = Y\n  X = F\n",
    2,
    7,
    "statement function F needs arguments"
);
diag_test!(not_an_array, "  X = B$1\n", 1, 7, "B is not an array");
diag_test!(
    wrong_subscript_count,
    "  ARRAY A(3)\n  X = A$(1,2)\n",
    2,
    7,
    "array A has 1 dimension(s) but 2 subscript(s)"
);
diag_test!(
    floating_subscript,
    "  ARRAY A(3)\n  X = A$Y\n",
    2,
    9,
    "a subscript of A must be an integer expression"
);
diag_test!(
    constant_subscript_range,
    "  ARRAY A(3)\n  X = A$4\n",
    2,
    9,
    "subscript 4 is outside 1..3 of array A"
);
diag_test!(
    unknown_function,
    "  X = SINE(1)\n",
    1,
    7,
    "unknown function SINE"
);
diag_test!(
    builtin_arity,
    "  X = SQRT(1, 2)\n",
    1,
    7,
    "SQRT takes 1 argument(s), not 2"
);
diag_test!(
    statement_function_arity,
    "  DEF F(A, B) = A + B\n  X = F(1)\n",
    2,
    7,
    "statement function F takes 2 argument(s), not 1"
);
diag_test!(
    statement_function_before_def,
    "  X = F(1)\n  DEF F(A) = A\n",
    1,
    7,
    "statement function F is used before its DEF"
);
diag_test!(
    floating_to_integer,
    "  INTEGER I\n  I = 2.5\n",
    2,
    7,
    "counter I needs an integer value"
);

// --- FOR, INTEGRATE ---
diag_test!(
    for_counter_not_integer,
    "  FOR X = 1 TO 3\n  END\n",
    1,
    7,
    "the FOR counter X must be declared INTEGER"
);
diag_test!(
    d_outside_integrate,
    "  D X = 1\n",
    1,
    5,
    "a D statement may only stand in an INTEGRATE body"
);
diag_test!(
    d_of_unlisted,
    "  INTEGRATE T STEP H: X\n  D X = 1, D Y = 2\n  END\n",
    2,
    14,
    "Y is not one of the variables"
);
diag_test!(
    d_twice,
    "  INTEGRATE T STEP H: X\n  D X = 1, D X = 2\n  END\n",
    2,
    14,
    "D X is given twice"
);
diag_test!(
    d_missing,
    "  INTEGRATE T STEP H: X, Y\n  D X = 1\n  END\n",
    1,
    13,
    "INTEGRATE has no derivative D Y"
);
diag_test!(
    d_of_element,
    "  ARRAY A(2)\n  INTEGRATE T STEP H: X\n  D X$1 = 1\n  END\n",
    3,
    5,
    "a D statement names a scalar variable"
);
diag_test!(
    integrate_statement_in_body,
    "  INTEGRATE T STEP H: X\n  D X = 1\n  STOP\n  END\n",
    3,
    3,
    "only assignments and D statements"
);
diag_test!(
    integrate_block_in_body,
    "      INTEGER I\n  INTEGRATE T STEP H: X\n  D X = 1\n  FOR I = 1 TO 2\n  END\n  END\n",
    4,
    3,
    "no block may stand inside an INTEGRATE body"
);
diag_test!(
    integrate_assigns_state,
    "  INTEGRATE T STEP H: X\n  X = 2, D X = 1\n  END\n",
    2,
    3,
    "X is integrated here"
);
diag_test!(
    integrate_integer_state,
    "  INTEGER N\n  INTEGRATE T STEP H: N\n  D N = 1\n  END\n",
    2,
    23,
    "N cannot be integrated"
);
diag_test!(
    integrate_time_in_list,
    "  INTEGRATE T STEP H: T\n  D T = 1\n  END\n",
    1,
    23,
    "T is the independent variable"
);
diag_test!(
    integrate_listed_twice,
    "  INTEGRATE T STEP H: X, X\n  D X = 1\n  END\n",
    1,
    26,
    "X is listed twice"
);
diag_test!(
    integrate_two_blocks,
    "  INTEGRATE T STEP H: X\n  D X = 1\n  END\n  INTEGRATE T STEP H: X\n  D X = 2\n  END\n",
    4,
    23,
    "X is already integrated by another INTEGRATE block"
);
diag_test!(
    integrate_integer_time,
    "  INTEGER T\n  INTEGRATE T STEP H: X\n  D X = 1\n  END\n",
    2,
    13,
    "the independent variable T must be floating"
);
diag_test!(
    integrate_floating_steps,
    "  INTEGRATE T STEP H STEPS 2.5: X\n  D X = 1\n  END\n",
    1,
    28,
    "STEPS needs an integer expression"
);

// --- whole-program limits ---
#[test]
fn too_many_symbols() {
    let mut src = String::new();
    for k in 0..420 {
        src += &format!("  V{k} = 1\n");
    }
    let d = diagnose(&src);
    assert_eq!(d.len(), 1, "{d:#?}");
    assert!(d[0]
        .message
        .contains("SOAP symbols; one SOAP II assembly holds 400"));
}

#[test]
fn program_too_large() {
    let src = "  ARRAY A(1000), B(1000)\n  X = 1\n";
    let d = diagnose(src);
    assert_eq!(d.len(), 1, "{d:#?}");
    assert!(d[0].message.contains("the program is too large"));
}

// --- no cascades ---
#[test]
fn a_bad_block_head_does_not_orphan_its_end() {
    let d = diagnose("      INTEGER I\n  FOR I = 1 TO\n  X = 1\n  END\n  Y = 2\n");
    assert_eq!(d.len(), 1, "{d:#?}");
    assert!(d[0].message.contains("expected an operand"));
}

#[test]
fn a_bad_labelled_statement_keeps_its_label() {
    let d = diagnose("   10 X = 1 +\n  GO TO 10\n");
    assert_eq!(d.len(), 1, "{d:#?}");
}

#[test]
fn errors_on_several_cards_are_all_reported_in_order() {
    let d = diagnose("  X = (\n  Y = 1\n  Z = *\n");
    assert_eq!(d.len(), 2, "{d:#?}");
    assert_eq!(d[0].pos.card, 1);
    assert_eq!(d[1].pos.card, 3);
    assert_eq!(
        d[1].to_string(),
        "t.mac:3:7: error: expected an operand, found '*'"
    );
}

diag_test!(
    subroutine_with_label,
    "   10 SUBROUTINE S\n  END\n",
    1,
    4,
    "a SUBROUTINE statement cannot carry a statement number"
);
diag_test!(
    label_in_integrate_body,
    "  INTEGRATE T STEP H: X\n    7 D X = 1\n  END\n",
    2,
    5,
    "statement numbers are not allowed inside an INTEGRATE body"
);
diag_test!(
    min_arity,
    "  X = MIN(1)\n",
    1,
    7,
    "MIN takes 2 argument(s), not 1"
);
diag_test!(
    array_dimension_too_large,
    "  ARRAY A(99999999999999999999)\n",
    1,
    11,
    "array dimension 99999999999999999999 is too large"
);
diag_test!(
    for_step_too_large,
    "      INTEGER I\n  FOR I = 1 TO 2 STEP 99999999999999999999\n  END\n",
    2,
    23,
    "the STEP 99999999999999999999 of a FOR is too large"
);
diag_test!(
    for_limit_floating,
    "      INTEGER I\n  FOR I = 1 TO 2.5\n  END\n",
    2,
    16,
    "the limit of a FOR needs an integer value"
);

#[test]
fn a_misspelt_name_is_reported_once() {
    let d = diagnose("  X = B$1\n  Y = B$2 + SINE(X)\n  Z = SINE(Y)\n  GO TO 9\n  GO TO 9\n");
    let msgs: Vec<&str> = d.iter().map(|x| x.message.as_str()).collect();
    assert_eq!(d.len(), 3, "{msgs:#?}");
    // Card 2 stops at B (already reported), so SINE is first reported on card 3.
    assert_eq!((d[0].pos.card, d[1].pos.card, d[2].pos.card), (1, 3, 4));
}
diag_test!(
    orphan_continuation,
    "+ X = 1\n",
    1,
    1,
    "continuation (+) card with no statement before it"
);
