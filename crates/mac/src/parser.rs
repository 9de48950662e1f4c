//! The parser: statements from token lines, expressions by precedence climbing (Pratt), and the
//! block structure (FOR / INTEGRATE / SUBROUTINE … END).
//!
//! Precedence, lowest first: `+ -` (left), `* /` (left), unary `-`, `**` (right; its right
//! operand may carry a unary minus), then `$` subscripts and function calls. So `-X**2` is
//! `-(X**2)` and `A/B*C` is `(A/B)*C`, `2**3**2` is `2**(3**2)`.

use crate::ast::*;
use crate::card::Line;
use crate::diag::{Pos, Sink};
use crate::lexer::{lex, Tok, Token};

type PResult<T> = Result<T, ()>;

struct Parser<'a> {
    toks: Vec<Token>,
    i: usize,
    sink: &'a mut Sink,
}

/// Parse all logical lines into statements; one error at most per line.
pub fn parse_lines(lines: &[Line], sink: &mut Sink) -> Vec<Stmt> {
    let mut out = Vec::new();
    for line in lines {
        if line.chars.iter().all(|c| c.ch == ' ') {
            continue;
        }
        let Ok(toks) = lex(line, sink) else {
            out.push(bad_stmt(line, None, false));
            continue;
        };
        let mut p = Parser { toks, i: 0, sink };
        out.push(p.statement(line.card));
    }
    out
}

fn bad_stmt(line: &Line, label: Option<(u32, Pos)>, opens: bool) -> Stmt {
    let pos = line
        .chars
        .iter()
        .find(|c| c.ch != ' ')
        .map(|c| c.pos)
        .unwrap_or_default();
    Stmt {
        label,
        kind: StmtKind::Bad { opens },
        pos,
        card: line.card,
    }
}

const BLOCK_WORDS: [&str; 3] = ["FOR", "INTEGRATE", "SUBROUTINE"];

impl Parser<'_> {
    fn peek(&self) -> &Tok {
        &self.toks[self.i].tok
    }

    fn peek_at(&self, k: usize) -> &Tok {
        let j = (self.i + k).min(self.toks.len() - 1);
        &self.toks[j].tok
    }

    fn pos(&self) -> Pos {
        self.toks[self.i].pos
    }

    fn bump(&mut self) -> Token {
        let t = self.toks[self.i].clone();
        if self.i + 1 < self.toks.len() {
            self.i += 1;
        }
        t
    }

    fn fail<T>(&mut self, msg: impl Into<String>) -> PResult<T> {
        let pos = self.pos();
        self.sink.error(pos, msg);
        Err(())
    }

    fn expect(&mut self, t: Tok, what: &str) -> PResult<Pos> {
        if *self.peek() == t {
            Ok(self.bump().pos)
        } else {
            let found = self.peek().describe();
            self.fail(format!("expected {what}, found {found}"))
        }
    }

    fn is_word(&self, w: &str) -> bool {
        matches!(self.peek(), Tok::Name(n) if n == w)
    }

    fn expect_word(&mut self, w: &str) -> PResult<()> {
        if self.is_word(w) {
            self.bump();
            Ok(())
        } else {
            let found = self.peek().describe();
            self.fail(format!("expected {w}, found {found}"))
        }
    }

    fn name(&mut self, what: &str) -> PResult<Named> {
        if let Tok::Name(n) = self.peek().clone() {
            let pos = self.bump().pos;
            Ok((n, pos))
        } else {
            let found = self.peek().describe();
            self.fail(format!("expected {what}, found {found}"))
        }
    }

    fn label_number(&mut self) -> PResult<(u32, Pos)> {
        if let Tok::Int(s) = self.peek().clone() {
            let pos = self.pos();
            match s.parse::<u32>() {
                Ok(n) if (1..=9999).contains(&n) => {
                    self.bump();
                    Ok((n, pos))
                }
                _ => self.fail(format!("statement number {s} is not in 1..9999")),
            }
        } else {
            let found = self.peek().describe();
            self.fail(format!("expected a statement number, found {found}"))
        }
    }

    fn end_of_statement(&mut self) -> PResult<()> {
        if *self.peek() == Tok::End {
            Ok(())
        } else {
            let found = self.peek().describe();
            self.fail(format!("unexpected {found} after the end of the statement"))
        }
    }

    fn statement(&mut self, card: usize) -> Stmt {
        let mut label = None;
        if matches!(self.peek(), Tok::Int(_)) {
            match self.label_number() {
                Ok(l) => label = Some(l),
                Err(()) => return self.bad(card, None),
            }
        }
        let pos = self.pos();
        match self.statement_kind() {
            Ok(kind) => Stmt {
                label,
                kind,
                pos,
                card,
            },
            Err(()) => self.bad(card, label),
        }
    }

    fn bad(&self, card: usize, label: Option<(u32, Pos)>) -> Stmt {
        let opens = self
            .toks
            .iter()
            .find(|t| !matches!(t.tok, Tok::Int(_)))
            .is_some_and(|t| matches!(&t.tok, Tok::Name(n) if BLOCK_WORDS.contains(&n.as_str())));
        Stmt {
            label,
            kind: StmtKind::Bad { opens },
            pos: self.toks[0].pos,
            card,
        }
    }

    fn statement_kind(&mut self) -> PResult<StmtKind> {
        let Tok::Name(word) = self.peek().clone() else {
            let found = self.peek().describe();
            return self.fail(format!("expected a statement, found {found}"));
        };
        let next = self.peek_at(1).clone();
        if matches!(next, Tok::Eq | Tok::Dollar) || (word == "D" && matches!(next, Tok::Name(_))) {
            return self.assignments();
        }
        self.bump();
        let kind = match word.as_str() {
            "GO" => {
                self.expect_word("TO")?;
                let (n, p) = self.label_number()?;
                StmtKind::GoTo(n, p)
            }
            "GOTO" => {
                let (n, p) = self.label_number()?;
                StmtKind::GoTo(n, p)
            }
            "IF" => self.if_statement()?,
            "FOR" => self.for_statement()?,
            "INTEGRATE" => self.integrate_statement()?,
            "END" => StmtKind::End,
            "STOP" => StmtKind::Stop,
            "CONTINUE" => StmtKind::Continue,
            "RETURN" => StmtKind::Return,
            "RESET" => StmtKind::Reset,
            "READ" => StmtKind::Read(self.list(|p| p.target())?),
            "PUNCH" => StmtKind::Punch(self.list(|p| p.expr())?),
            "PRINT" => StmtKind::Print(self.list(|p| p.expr())?),
            "INTEGER" => StmtKind::Integer(self.list(|p| p.name("a counter name"))?),
            "ARRAY" => StmtKind::Array(self.list(|p| p.array_decl())?),
            "DEF" => self.def_statement()?,
            "SUBROUTINE" => StmtKind::Subroutine(self.name("a subroutine name")?),
            "CALL" => StmtKind::Call(self.name("a subroutine name")?),
            _ => {
                self.i -= 1;
                return self.fail(format!(
                    "unknown statement {word} (an assignment needs '=' after the name)"
                ));
            }
        };
        self.end_of_statement()?;
        Ok(kind)
    }

    fn list<T>(&mut self, mut item: impl FnMut(&mut Self) -> PResult<T>) -> PResult<Vec<T>> {
        let mut out = vec![item(self)?];
        while *self.peek() == Tok::Comma {
            self.bump();
            out.push(item(self)?);
        }
        Ok(out)
    }

    fn assignments(&mut self) -> PResult<StmtKind> {
        let mut out = Vec::new();
        loop {
            let derivative = self.is_word("D") && matches!(self.peek_at(1), Tok::Name(_));
            if derivative {
                self.bump();
            }
            let target = self.target()?;
            self.expect(Tok::Eq, "'=' in an assignment")?;
            let value = self.expr()?;
            out.push(Assign {
                derivative,
                target,
                value,
            });
            if *self.peek() != Tok::Comma {
                break;
            }
            self.bump();
        }
        self.end_of_statement()?;
        Ok(StmtKind::Assign(out))
    }

    fn target(&mut self) -> PResult<Target> {
        let (name, pos) = self.name("a variable name")?;
        let subs = if *self.peek() == Tok::Dollar {
            self.bump();
            self.subscripts()?
        } else {
            Vec::new()
        };
        Ok(Target { name, subs, pos })
    }

    fn subscripts(&mut self) -> PResult<Vec<Expr>> {
        if *self.peek() == Tok::LParen {
            self.bump();
            let subs = self.list(|p| p.expr())?;
            self.expect(Tok::RParen, "')' after the subscripts")?;
            Ok(subs)
        } else {
            Ok(vec![self.primary()?])
        }
    }

    fn if_statement(&mut self) -> PResult<StmtKind> {
        let lhs = self.expr()?;
        let rel = match self.peek() {
            Tok::Lt => Rel::Lt,
            Tok::Le => Rel::Le,
            Tok::Gt => Rel::Gt,
            Tok::Ge => Rel::Ge,
            Tok::Eq => Rel::Eq,
            Tok::Ne => Rel::Ne,
            other => {
                let found = other.describe();
                return self.fail(format!(
                    "expected a relation (< <= > >= = /=) in IF, found {found}"
                ));
            }
        };
        self.bump();
        let rhs = self.expr()?;
        if self.is_word("GOTO") {
            self.bump();
        } else {
            self.expect_word("GO")?;
            self.expect_word("TO")?;
        }
        let target = self.label_number()?;
        Ok(StmtKind::If {
            lhs,
            rel,
            rhs,
            target,
        })
    }

    fn for_statement(&mut self) -> PResult<StmtKind> {
        let var = self.name("a counter name after FOR")?;
        self.expect(Tok::Eq, "'=' after the FOR counter")?;
        let from = self.expr()?;
        self.expect_word("TO")?;
        let to = self.expr()?;
        let mut step = 1;
        if self.is_word("STEP") {
            self.bump();
            let neg = *self.peek() == Tok::Minus;
            if neg {
                self.bump();
            }
            let Tok::Int(s) = self.peek().clone() else {
                return self.fail("the STEP of a FOR must be an integer constant");
            };
            let Ok(v) = s.parse::<i64>() else {
                return self.fail(format!("the STEP {s} of a FOR is too large"));
            };
            if v == 0 {
                return self.fail("the STEP of a FOR must not be zero");
            }
            self.bump();
            step = if neg { -v } else { v };
        }
        Ok(StmtKind::For {
            var,
            from,
            to,
            step,
        })
    }

    fn integrate_statement(&mut self) -> PResult<StmtKind> {
        let time = self.name("the independent variable after INTEGRATE")?;
        self.expect_word("STEP")?;
        let step = self.expr()?;
        let steps = if self.is_word("STEPS") {
            self.bump();
            Some(self.expr()?)
        } else {
            None
        };
        self.expect(Tok::Colon, "':' before the list of integrated variables")?;
        let vars = self.list(|p| p.name("an integrated variable"))?;
        Ok(StmtKind::Integrate {
            time,
            step,
            steps,
            vars,
        })
    }

    fn array_decl(&mut self) -> PResult<ArrayDecl> {
        let (name, pos) = self.name("an array name")?;
        self.expect(Tok::LParen, "'(' and the dimensions after the array name")?;
        let dims = self.list(|p| {
            if let Tok::Int(s) = p.peek().clone() {
                match s.parse::<usize>() {
                    Ok(v) => {
                        p.bump();
                        Ok(v)
                    }
                    Err(_) => p.fail(format!("array dimension {s} is too large")),
                }
            } else {
                p.fail("array dimensions must be integer constants")
            }
        })?;
        self.expect(Tok::RParen, "')' after the dimensions")?;
        Ok(ArrayDecl { name, dims, pos })
    }

    fn def_statement(&mut self) -> PResult<StmtKind> {
        let name = self.name("a function name after DEF")?;
        self.expect(Tok::LParen, "'(' and the parameters")?;
        let params = self.list(|p| p.name("a parameter name"))?;
        self.expect(Tok::RParen, "')' after the parameters")?;
        self.expect(Tok::Eq, "'=' before the function's expression")?;
        let body = self.expr()?;
        Ok(StmtKind::Def { name, params, body })
    }

    /// expression := term { (+|-) term }
    pub fn expr(&mut self) -> PResult<Expr> {
        self.binary(0)
    }

    fn binary(&mut self, min_prec: u8) -> PResult<Expr> {
        let mut lhs = self.unary()?;
        loop {
            let (op, prec) = match self.peek() {
                Tok::Plus => (BinOp::Add, 1),
                Tok::Minus => (BinOp::Sub, 1),
                Tok::Star => (BinOp::Mul, 2),
                Tok::Slash => (BinOp::Div, 2),
                _ => break,
            };
            if prec < min_prec {
                break;
            }
            let pos = self.bump().pos;
            let rhs = self.binary(prec + 1)?;
            lhs = Expr {
                kind: ExprKind::Bin(op, Box::new(lhs), Box::new(rhs)),
                pos,
            };
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> PResult<Expr> {
        match self.peek() {
            Tok::Minus => {
                let pos = self.bump().pos;
                let e = self.unary()?;
                Ok(Expr {
                    kind: ExprKind::Neg(Box::new(e)),
                    pos,
                })
            }
            Tok::Plus => {
                self.bump();
                self.unary()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> PResult<Expr> {
        let base = self.primary()?;
        if *self.peek() != Tok::Power {
            return Ok(base);
        }
        let pos = self.bump().pos;
        let exp = self.unary()?;
        Ok(Expr {
            kind: ExprKind::Bin(BinOp::Pow, Box::new(base), Box::new(exp)),
            pos,
        })
    }

    fn primary(&mut self) -> PResult<Expr> {
        let pos = self.pos();
        let kind = match self.peek().clone() {
            Tok::Int(s) => {
                self.bump();
                ExprKind::Int(s)
            }
            Tok::Real(s) => {
                self.bump();
                ExprKind::Real(s)
            }
            Tok::LParen => {
                self.bump();
                let e = self.expr()?;
                self.expect(Tok::RParen, "')'")?;
                return Ok(e);
            }
            Tok::Name(n) => {
                self.bump();
                match self.peek() {
                    Tok::Dollar => {
                        self.bump();
                        ExprKind::Elem(n, self.subscripts()?)
                    }
                    Tok::LParen => {
                        self.bump();
                        let args = self.list(|p| p.expr())?;
                        self.expect(Tok::RParen, "')' after the arguments")?;
                        ExprKind::Call(n, args)
                    }
                    _ => ExprKind::Var(n),
                }
            }
            other => {
                let found = other.describe();
                return self.fail(format!("expected an operand, found {found}"));
            }
        };
        Ok(Expr { kind, pos })
    }
}

/// Build the block structure: FOR, INTEGRATE and SUBROUTINE open blocks closed by END.
pub fn structure(stmts: Vec<Stmt>, sink: &mut Sink) -> Vec<Node> {
    let mut stack: Vec<(Stmt, Vec<Node>)> = Vec::new();
    let mut top: Vec<Node> = Vec::new();
    for s in stmts {
        let opens = matches!(
            s.kind,
            StmtKind::For { .. }
                | StmtKind::Integrate { .. }
                | StmtKind::Subroutine(_)
                | StmtKind::Bad { opens: true }
        );
        if opens {
            stack.push((s, Vec::new()));
            continue;
        }
        if s.kind == StmtKind::End {
            match stack.pop() {
                Some((head, body)) => {
                    let node = Node::Block {
                        head,
                        body,
                        end: Some(s),
                    };
                    push(&mut stack, &mut top, node);
                }
                None => sink.error(s.pos, "END without a FOR, INTEGRATE or SUBROUTINE to close"),
            }
            continue;
        }
        push(&mut stack, &mut top, Node::Simple(s));
    }
    while let Some((head, body)) = stack.pop() {
        if !matches!(head.kind, StmtKind::Bad { .. }) {
            sink.error(head.pos, "this block has no END");
        }
        let node = Node::Block {
            head,
            body,
            end: None,
        };
        push(&mut stack, &mut top, node);
    }
    top
}

fn push(stack: &mut [(Stmt, Vec<Node>)], top: &mut Vec<Node>, node: Node) {
    match stack.last_mut() {
        Some((_, body)) => body.push(node),
        None => top.push(node),
    }
}
