//! Snapshot tests of the generated SOAP code (columns 41–72 of each card, i.e. without the
//! 40 blank columns in front) for small programs, one per construct. Each snapshot was read
//! and checked by hand when it was first recorded. Every program must also assemble with the
//! project's SOAP II without an error or warning.

mod common;

fn code(src: &str) -> String {
    let c = mac::compile(src, "t.mac").unwrap_or_else(|d| panic!("{d:#?}"));
    for line in c.soap.lines() {
        assert!(line.len() <= 72, "card too long: {line:?}");
        assert!(
            line[..40.min(line.len())].trim().is_empty(),
            "cols 1-40 used: {line:?}"
        );
        assert!(
            !line
                .chars()
                .any(|ch| ('A'..='I').contains(&ch) || ch == '?' || ch == '&'),
            "a 12-punch character would make a load card: {line:?}"
        );
    }
    common::assemble_clean(&c.soap);
    c.soap
        .lines()
        .map(|l| l.get(40..).unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

macro_rules! snap {
    ($name:ident, $src:expr) => {
        #[test]
        fn $name() {
            insta::assert_snapshot!(stringify!($name), code($src));
        }
    };
}

snap!(
    arithmetic_precedence,
    "  Y = A + B*C - D/E\n  Z = -(A - B)*(C + D)\n"
);
snap!(
    powers,
    "  Y = X**2 + X**3 - X**(-2) + X**0\n  Z = X**Y + 2**0.5\n"
);
snap!(
    integers,
    "      INTEGER I, J, K\n  I = 3\n  J = I*2 + 1 - K\n  K = -J\n  X = I + 1.5\n  Y = I/J\n"
);
snap!(
    functions,
    "  Y = SIN(X) + COS(X) + TAN(X) + ARCTAN(X) + SQRT(X) + EXP(X) + LOG(X)\n  Z = ARCTAN(Y, X)\n"
);
snap!(
    abs_fix_float,
    "      INTEGER N\n  Y = ABS(X - 1)\n  N = FIX(Y) + ABS(N)\n  Z = FLOAT(N)\n"
);
snap!(relations_float, "   1 IF A < B GO TO 1\n   2 IF A <= B GO TO 2\n   3 IF A > B GO TO 3\n   4 IF A >= B GO TO 4\n   5 IF A = B GO TO 5\n   6 IF A /= B GO TO 6\n");
snap!(
    relations_integer,
    "      INTEGER I, N\n   1 IF I < N GO TO 1\n   2 IF I = N GO TO 2\n   3 IF I >= 3 GO TO 3\n"
);
snap!(goto_and_labels, "   10 X = 1\n      GO TO 20\n   15 X = 2\n   20 CONTINUE\n   30 Y = X\n      IF Y < 0 GO TO 10\n      GO TO 15\n");
snap!(for_loops, "      INTEGER I, N\n      S = 0\n      FOR I = 1 TO N\n      S = S + I\n      END\n      FOR I = 10 TO 1 STEP -3\n      S = S - I\n      END\n");
snap!(arrays, "      INTEGER I, J\n      ARRAY V(4), M(3,4)\n      V$2 = M$(3,4)\n      V$(I+1) = V$I + M$(I,J) + M$(2,J) + M$(I,1)\n      M$(I,J) = 0\n");
snap!(
    array_negative_offset,
    "      INTEGER I\n      ARRAY V(4)\n      X = V$(I-3)\n"
);
snap!(io, "      INTEGER N\n      ARRAY A(3)\n      READ X, N, A$N\n      PUNCH X, N, A$1*2\n      PRINT X\n");
snap!(
    stop_statement,
    "      IF X < 0 GO TO 9\n      STOP\n    9 X = 0\n"
);
snap!(subroutines, "      CALL S\n      CALL S\n      STOP\n      SUBROUTINE S\n      X = X + 1\n      IF X > 2 GO TO 5\n      RETURN\n    5 X = 0\n      END\n");
snap!(
    statement_functions,
    "      DEF F(A, B) = A*B + C\n      DEF G(A) = F(A, A) - 1\n      Y = G(X + 1)\n"
);
snap!(
    integrate_growth,
    "      T = 0, H = 0.1, Y = 1\n      INTEGRATE T STEP H: Y\n         D Y = Y\n      END\n"
);
snap!(integrate_steps_and_reset, "      INTEGER N\n      INTEGRATE T STEP H STEPS N: X, V\n         A = -W*X\n         D X = V,  D V = A\n      END\n      RESET\n");
snap!(min_max, "  Y = MIN(A, B) + MAX(A*2, 3)\n");

#[test]
fn listing() {
    let c = mac::compile(
        "C A LISTING\n      X = 1\nE          2\nM     Y = X  + 1\n      IF Y > 1 GO TO 5\n    5 STOP\n",
        "l.mac",
    )
    .unwrap();
    insta::assert_snapshot!("listing", c.listing);
}
