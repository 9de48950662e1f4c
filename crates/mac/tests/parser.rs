//! Lexer and parser: tokens, every operator and precedence rule, every statement.

use mac::ast::{BinOp, Expr, ExprKind, Node, Rel, StmtKind};
use mac::card::logical_lines;
use mac::diag::Sink;
use mac::lexer::{lex, Tok};

fn render(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Int(s) | ExprKind::Real(s) => s.clone(),
        ExprKind::Var(n) => n.clone(),
        ExprKind::Elem(n, subs) => {
            let s: Vec<_> = subs.iter().map(render).collect();
            format!("{n}$[{}]", s.join(","))
        }
        ExprKind::Call(n, args) => {
            let s: Vec<_> = args.iter().map(render).collect();
            format!("{n}({})", s.join(","))
        }
        ExprKind::Neg(x) => format!("(-{})", render(x)),
        ExprKind::Bin(op, a, b) => {
            let o = match op {
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                BinOp::Div => "/",
                BinOp::Pow => "**",
            };
            format!("({} {o} {})", render(a), render(b))
        }
    }
}

fn stmts(src: &str) -> Vec<Node> {
    mac::parse(src, "t.mac").unwrap_or_else(|d| panic!("{d:#?}"))
}

fn kind(src: &str) -> StmtKind {
    match stmts(src).remove(0) {
        Node::Simple(s) => s.kind,
        Node::Block { head, .. } => head.kind,
    }
}

/// The right side of `X = <e>`, fully parenthesised.
fn expr(e: &str) -> String {
    match kind(&format!("  X = {e}\n")) {
        StmtKind::Assign(list) => render(&list[0].value),
        other => panic!("{other:?}"),
    }
}

fn tokens(text: &str) -> Vec<Tok> {
    let mut sink = Sink::new("t.mac");
    let lines = logical_lines(&format!(" {text}\n"), &mut sink);
    lex(&lines[0], &mut sink)
        .expect("lexes")
        .into_iter()
        .map(|t| t.tok)
        .collect()
}

#[test]
fn lexer_tokens() {
    use Tok::*;
    assert_eq!(
        tokens("A1 = 12 + 1.5E-3 ** .5 $ (,) : <= >= /= < > / * -"),
        vec![
            Name("A1".into()),
            Eq,
            Int("12".into()),
            Plus,
            Real("1.5E-3".into()),
            Power,
            Real(".5".into()),
            Dollar,
            LParen,
            Comma,
            RParen,
            Colon,
            Le,
            Ge,
            Ne,
            Lt,
            Gt,
            Slash,
            Star,
            Minus,
            End
        ]
    );
}

#[test]
fn lexer_upper_cases_and_keeps_e_apart_from_names() {
    use Tok::*;
    assert_eq!(
        tokens("x = 2E"),
        vec![Name("X".into()), Eq, Int("2".into()), Name("E".into()), End]
    );
    assert_eq!(tokens("3."), vec![Real("3.".into()), End]);
}

#[test]
fn lexer_positions_are_card_columns() {
    let mut sink = Sink::new("t.mac");
    let lines = logical_lines("  X =  12\n", &mut sink);
    let toks = lex(&lines[0], &mut sink).unwrap();
    let cols: Vec<usize> = toks.iter().map(|t| t.pos.col).collect();
    assert_eq!(cols, vec![3, 5, 8, 10]);
}

#[test]
fn additive_and_multiplicative_are_left_associative() {
    assert_eq!(expr("A - B - C"), "((A - B) - C)");
    assert_eq!(expr("A / B * C"), "((A / B) * C)");
    assert_eq!(expr("A + B - C + D"), "(((A + B) - C) + D)");
}

#[test]
fn multiplication_binds_tighter_than_addition() {
    assert_eq!(expr("A + B * C"), "(A + (B * C))");
    assert_eq!(expr("A * B + C / D"), "((A * B) + (C / D))");
}

#[test]
fn power_binds_tightest_and_is_right_associative() {
    assert_eq!(expr("A * B ** 2"), "(A * (B ** 2))");
    assert_eq!(expr("2 ** 3 ** 2"), "(2 ** (3 ** 2))");
    assert_eq!(expr("-X ** 2"), "(-(X ** 2))");
    assert_eq!(expr("X ** -1"), "(X ** (-1))");
}

#[test]
fn unary_minus_and_plus() {
    assert_eq!(expr("-A * B"), "((-A) * B)");
    assert_eq!(expr("A * -B"), "(A * (-B))");
    assert_eq!(expr("+A"), "A");
    assert_eq!(expr("- -A"), "(-(-A))");
}

#[test]
fn parentheses_override() {
    assert_eq!(expr("(A + B) * C"), "((A + B) * C)");
    assert_eq!(expr("(A + B) ** (N + 1)"), "((A + B) ** (N + 1))");
}

#[test]
fn subscripts_and_calls() {
    assert_eq!(expr("A$I + B$(I, J+1)"), "(A$[I] + B$[I,(J + 1)])");
    assert_eq!(expr("A$I ** 2"), "(A$[I] ** 2)");
    assert_eq!(
        expr("ARCTAN(Y, X) + SIN(2*T)"),
        "(ARCTAN(Y,X) + SIN((2 * T)))"
    );
    assert_eq!(expr("A$2"), "A$[2]");
}

#[test]
fn several_assignments_on_a_card() {
    let StmtKind::Assign(list) = kind("  X = 1, Y = F(A, B), Z$I = 3\n") else {
        panic!()
    };
    assert_eq!(list.len(), 3);
    assert_eq!(list[1].target.name, "Y");
    assert_eq!(render(&list[1].value), "F(A,B)");
    assert_eq!(list[2].target.subs.len(), 1);
}

#[test]
fn derivative_statements() {
    let StmtKind::Assign(list) = kind("  D X = VX, D = 2\n") else {
        panic!()
    };
    assert!(list[0].derivative);
    assert_eq!(list[0].target.name, "X");
    assert!(!list[1].derivative);
    assert_eq!(list[1].target.name, "D");
}

#[test]
fn labels() {
    let Node::Simple(s) = stmts("   10 X = 1\n").remove(0) else {
        panic!()
    };
    assert_eq!(s.label.map(|l| l.0), Some(10));
}

#[test]
fn control_statements() {
    assert!(matches!(kind("  GO TO 20\n"), StmtKind::GoTo(20, _)));
    assert!(matches!(kind("  GOTO 20\n"), StmtKind::GoTo(20, _)));
    let StmtKind::If { rel, target, .. } = kind("  IF X + 1 <= Y GO TO 5\n") else {
        panic!()
    };
    assert_eq!((rel, target.0), (Rel::Le, 5));
    for (text, want) in [
        ("<", Rel::Lt),
        (">", Rel::Gt),
        (">=", Rel::Ge),
        ("=", Rel::Eq),
        ("/=", Rel::Ne),
    ] {
        let StmtKind::If { rel, .. } = kind(&format!("  IF A {text} B GOTO 5\n")) else {
            panic!()
        };
        assert_eq!(rel, want);
    }
    assert_eq!(kind("  STOP\n"), StmtKind::Stop);
    assert_eq!(kind("  CONTINUE\n"), StmtKind::Continue);
    assert_eq!(kind("  RETURN\n"), StmtKind::Return);
    assert_eq!(kind("  RESET\n"), StmtKind::Reset);
    assert!(matches!(kind("  CALL S\n"), StmtKind::Call((n, _)) if n == "S"));
}

#[test]
fn io_statements() {
    let StmtKind::Read(t) = kind("  READ X, A$I, N\n") else {
        panic!()
    };
    assert_eq!(t.len(), 3);
    let StmtKind::Punch(p) = kind("  PUNCH X, X*2\n") else {
        panic!()
    };
    assert_eq!(render(&p[1]), "(X * 2)");
    let StmtKind::Print(p) = kind("  PRINT T\n") else {
        panic!()
    };
    assert_eq!(p.len(), 1);
}

#[test]
fn declarations() {
    let StmtKind::Integer(n) = kind("  INTEGER I, J\n") else {
        panic!()
    };
    assert_eq!(n.len(), 2);
    let StmtKind::Array(a) = kind("  ARRAY A(10), M(3,4)\n") else {
        panic!()
    };
    assert_eq!(a[1].dims, vec![3, 4]);
    let StmtKind::Def { name, params, body } = kind("  DEF F(X, Y) = X*Y\n") else {
        panic!()
    };
    assert_eq!((name.0.as_str(), params.len()), ("F", 2));
    assert_eq!(render(&body), "(X * Y)");
}

#[test]
fn blocks_nest() {
    let nodes = stmts(
        "      INTEGER I, J\n  FOR I = 1 TO N STEP -2\n  FOR J = 1 TO 3\n  X = 1\n  END\n  END\n  SUBROUTINE S\n  RETURN\n  END\n  INTEGRATE T STEP H STEPS 4: X, Y\n  D X = Y, D Y = -X\n  END\n",
    );
    assert_eq!(nodes.len(), 4);
    let Node::Block { head, body, end } = &nodes[1] else {
        panic!()
    };
    assert!(matches!(head.kind, StmtKind::For { step: -2, .. }));
    assert_eq!(body.len(), 1);
    assert!(end.is_some());
    assert!(
        matches!(&nodes[2], Node::Block { head, .. } if matches!(head.kind, StmtKind::Subroutine(_)))
    );
    let Node::Block { head, .. } = &nodes[3] else {
        panic!()
    };
    let StmtKind::Integrate { vars, steps, .. } = &head.kind else {
        panic!()
    };
    assert_eq!(vars.len(), 2);
    assert!(steps.is_some());
}
