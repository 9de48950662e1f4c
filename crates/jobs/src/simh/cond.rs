//! The conditions of SIMH's `if`: string comparisons (`if "%1" == ""`, `-i` ignoring case,
//! `-f` comparing two files), a register or a drum word against a value (`if ar==9898`,
//! `if not prop=01`, `if 0977!=0000000009`), and parenthesised expressions
//! (`if ((PROP==70) && (AR==1951))`).
//!
//! Values are compared as numbers: a register's or word's value is its signed decimal value
//! (−0 equals 0). SIMH parses the constant of a register comparison in the register's radix
//! (16 for the word registers DIST, ACCUP, ACCLO, PR and CSW, 10 for AR, IC and PROP), so there
//! `accup==10` would mean sixteen; here every constant of a register or drum comparison is
//! decimal, which is what the kit's scripts mean (they only compare with 0). In an expression
//! constants follow C as in SIMH (`0x1F` hexadecimal, a leading 0 octal).

use super::text::{next_word, unquote};

/// What a condition can look at.
pub trait Context {
    /// A register's value (`AR`, `PROP`, `ACCUP`, …), upper-case name.
    fn register(&self, name: &str) -> Option<i64>;
    /// The word at a drum (or IAS) address.
    fn memory(&self, address: u16) -> Option<i64>;
    /// An environment variable.
    fn variable(&self, name: &str) -> Option<String>;
    /// A file's bytes (for `-f` and `exist`), `None` when it cannot be read; an error when the
    /// name may not be looked at (outside a sandbox).
    fn file(&self, name: &str) -> Result<Option<Vec<u8>>, String>;
}

/// Evaluate the condition at the start of `text` (after `if` and its switches `switches`);
/// returns its truth and the rest of the line (the actions).
pub fn evaluate<'a>(
    text: &'a str,
    switches: &str,
    ctx: &dyn Context,
) -> Result<(bool, &'a str), String> {
    let mut text = text.trim_start();
    let mut not = false;
    let (w, rest) = next_word(text);
    if w.eq_ignore_ascii_case("NOT") {
        not = true;
        text = rest.trim_start();
    }
    let (w, rest) = next_word(text);
    if w.eq_ignore_ascii_case("EXIST") {
        let (name, rest) = next_word(rest);
        let found = ctx.file(unquote(&name))?.is_some();
        return Ok((found != not, rest));
    }
    let (value, rest) = if text.starts_with('"') || text.starts_with('\'') {
        compare_strings(text, switches, ctx)?
    } else if text.starts_with('(') {
        let end = closing_paren(text).ok_or("unbalanced parentheses in the expression")?;
        let v = Expr::new(&text[..end], ctx).parse()?;
        (v != 0, &text[end..])
    } else {
        compare_register(text, ctx)?
    };
    Ok((value != not, rest))
}

/// `"a" OP "b"`: the operators `==` `!=` `<` `<=` `>` `>=` (and SIMH's EQU NEQ LSS LEQ GTR GEQ).
fn compare_strings<'a>(
    text: &'a str,
    switches: &str,
    ctx: &dyn Context,
) -> Result<(bool, &'a str), String> {
    let (a, rest) = next_word(text);
    let (op, rest) = operator(rest.trim_start())?;
    let (b, rest) = next_word(rest);
    if !(b.starts_with('"') || b.starts_with('\'')) {
        return Err(format!("{b:?}: the second string must be quoted"));
    }
    let ordering = if switches.contains('F') {
        let (fa, fb) = (ctx.file(unquote(&a))?, ctx.file(unquote(&b))?);
        match (fa, fb) {
            (None, None) => std::cmp::Ordering::Equal,
            (None, Some(_)) => std::cmp::Ordering::Less,
            (Some(_), None) => std::cmp::Ordering::Greater,
            (Some(x), Some(y)) => x.cmp(&y),
        }
    } else {
        let (mut x, mut y) = (unquote(&a).to_string(), unquote(&b).to_string());
        if switches.contains('I') {
            x = x.to_ascii_uppercase();
            y = y.to_ascii_uppercase();
        }
        match (c_integer(&x), c_integer(&y)) {
            (Some(m), Some(n)) => m.cmp(&n),
            _ => x.cmp(&y),
        }
    };
    Ok((op.holds(ordering), rest))
}

/// `REG<op>VALUE` or `REG <op>VALUE` (`ar==9898`, `prop=01`, `accup == 0`), or a drum address in
/// place of the register (`0977!=0000000009`).
fn compare_register<'a>(text: &'a str, ctx: &dyn Context) -> Result<(bool, &'a str), String> {
    let (glyph, mut rest) = next_word(text);
    let name_end = glyph
        .find(|c: char| "=!<>".contains(c))
        .unwrap_or(glyph.len());
    let name = glyph[..name_end].to_ascii_uppercase();
    let mut cond = glyph[name_end..].to_string();
    if cond.is_empty() {
        let (c, r) = next_word(rest);
        cond = c;
        rest = r;
    }
    let value = if !name.is_empty() && name.bytes().all(|b| b.is_ascii_digit()) {
        let addr: u16 = name
            .parse()
            .map_err(|_| format!("{name}: not an address"))?;
        ctx.memory(addr)
            .ok_or_else(|| format!("{name}: no such address on this drum"))?
    } else {
        ctx.register(&name)
            .ok_or_else(|| format!("{name}: no such register (AR, IC, PROP, DIST, ACCUP, ACCLO, PR, OV, CSW, CSWPS, CSWOS)"))?
    };
    let (op, constant) = operator(&cond)?;
    let mut constant = constant.trim().to_string();
    if constant.is_empty() {
        // `accup == 0`: the value is the next word (SIMH wants it joined to the operator)
        let (c, r) = next_word(rest);
        constant = c;
        rest = r;
    }
    let n = decimal(&constant).ok_or_else(|| format!("{constant:?}: not a number"))?;
    if rest.trim().is_empty() {
        return Err("`if` needs a command to do when the condition holds".into());
    }
    Ok((op.holds(value.cmp(&n)), rest))
}

/// A signed decimal constant (`0000000009`, `-01`, `+5`).
fn decimal(s: &str) -> Option<i64> {
    let (neg, digits) = match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    };
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) || digits.len() > 18 {
        return None;
    }
    let v: i64 = digits.parse().ok()?;
    Some(if neg { -v } else { v })
}

/// An integer as C's `strtol(s, 0)` reads a whole string: `0x` hexadecimal, leading 0 octal.
fn c_integer(s: &str) -> Option<i64> {
    let t = s.trim();
    let (neg, t) = match t.as_bytes().first() {
        Some(b'-') => (true, &t[1..]),
        Some(b'+') => (false, &t[1..]),
        _ => (false, t),
    };
    if t.is_empty() {
        return None;
    }
    let v = if let Some(h) = t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        i64::from_str_radix(h, 16).ok()?
    } else if t.len() > 1 && t.starts_with('0') {
        i64::from_str_radix(&t[1..], 8).ok()?
    } else {
        t.parse().ok()?
    };
    Some(if neg { -v } else { v })
}

/// A comparison operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Op {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl Op {
    fn holds(self, o: std::cmp::Ordering) -> bool {
        use std::cmp::Ordering::*;
        match self {
            Op::Eq => o == Equal,
            Op::Ne => o != Equal,
            Op::Lt => o == Less,
            Op::Le => o != Greater,
            Op::Gt => o == Greater,
            Op::Ge => o != Less,
        }
    }
}

/// The operator at the start of `s` and the text after it.
fn operator(s: &str) -> Result<(Op, &str), String> {
    const OPS: &[(&str, Op)] = &[
        ("==", Op::Eq),
        ("!=", Op::Ne),
        ("<=", Op::Le),
        (">=", Op::Ge),
        ("=", Op::Eq),
        ("<", Op::Lt),
        (">", Op::Gt),
        ("EQU", Op::Eq),
        ("NEQ", Op::Ne),
        ("LSS", Op::Lt),
        ("LEQ", Op::Le),
        ("GTR", Op::Gt),
        ("GEQ", Op::Ge),
    ];
    let upper = s.to_ascii_uppercase();
    OPS.iter()
        .find(|(t, _)| upper.starts_with(t))
        .map(|(t, op)| (*op, &s[t.len()..]))
        .ok_or_else(|| {
            format!(
                "{:?}: expected a comparison (==, !=, <, <=, >, >=)",
                s.trim()
            )
        })
}

/// The end (exclusive) of the parenthesised group that starts `s`.
fn closing_paren(s: &str) -> Option<usize> {
    let mut depth = 0usize;
    let mut quote = None;
    for (i, c) in s.char_indices() {
        match (quote, c) {
            (Some(q), _) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '(') => depth += 1,
            (None, ')') => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    return Some(i + 1);
                }
            }
            _ => {}
        }
    }
    None
}

/// A value in an expression.
#[derive(Debug, Clone, PartialEq)]
enum Val {
    Num(i64),
    Str(String),
}

impl Val {
    fn num(&self) -> Result<i64, String> {
        match self {
            Val::Num(n) => Ok(*n),
            Val::Str(s) => c_integer(s).ok_or_else(|| format!("{s:?} is not a number")),
        }
    }
}

/// SIMH's expression evaluator, by precedence climbing. Binding, tightest first: `! ~` and
/// unary `-`; `* / %`; `+ -`; `<< >>`; `< <= > >=`; `== !=`; `&`; `^`; `|`; `&&`; `||`.
struct Expr<'a> {
    s: &'a str,
    pos: usize,
    ctx: &'a dyn Context,
}

const BINARY: &[(&str, u8)] = &[
    ("||", 12),
    ("&&", 11),
    ("<<", 5),
    (">>", 5),
    ("==", 7),
    ("!=", 7),
    ("<=", 6),
    (">=", 6),
    ("<", 6),
    (">", 6),
    ("|", 10),
    ("^", 9),
    ("&", 8),
    ("+", 4),
    ("-", 4),
    ("*", 3),
    ("/", 3),
    ("%", 3),
];

impl<'a> Expr<'a> {
    fn new(s: &'a str, ctx: &'a dyn Context) -> Expr<'a> {
        Expr { s, pos: 0, ctx }
    }

    fn parse(&mut self) -> Result<i64, String> {
        let v = self.binary(12)?;
        self.skip();
        if self.pos < self.s.len() {
            return Err(format!(
                "unexpected {:?} in the expression",
                &self.s[self.pos..]
            ));
        }
        v.num()
    }

    fn skip(&mut self) {
        while self.s[self.pos..].starts_with(char::is_whitespace) {
            self.pos += 1;
        }
    }

    fn peek_op(&mut self) -> Option<(&'static str, u8)> {
        self.skip();
        let rest = &self.s[self.pos..];
        BINARY.iter().find(|(t, _)| rest.starts_with(t)).copied()
    }

    fn binary(&mut self, level: u8) -> Result<Val, String> {
        if level < 3 {
            return self.unary();
        }
        let mut left = self.binary(level - 1)?;
        while let Some((op, l)) = self.peek_op() {
            if l != level {
                break;
            }
            self.pos += op.len();
            let right = self.binary(level - 1)?;
            left = apply(op, &left, &right)?;
        }
        Ok(left)
    }

    fn unary(&mut self) -> Result<Val, String> {
        self.skip();
        let rest = &self.s[self.pos..];
        if let Some(c @ ('!' | '~' | '-')) = rest.chars().next() {
            if !rest.starts_with("!=") {
                self.pos += 1;
                let v = self.unary()?.num()?;
                return Ok(Val::Num(match c {
                    '!' => i64::from(v == 0),
                    '~' => !v,
                    _ => -v,
                }));
            }
        }
        self.primary()
    }

    fn primary(&mut self) -> Result<Val, String> {
        self.skip();
        let rest = &self.s[self.pos..];
        if rest.starts_with('(') {
            self.pos += 1;
            let v = self.binary(12)?;
            self.skip();
            if !self.s[self.pos..].starts_with(')') {
                return Err("missing ) in the expression".into());
            }
            self.pos += 1;
            return Ok(v);
        }
        if let Some(q @ ('"' | '\'')) = rest.chars().next() {
            let end = rest[1..]
                .find(q)
                .ok_or("unterminated string in the expression")?;
            self.pos += end + 2;
            return Ok(Val::Str(rest[1..=end].to_string()));
        }
        let len = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'))
            .unwrap_or(rest.len());
        if len == 0 {
            return Err(format!("expected a value at {rest:?}"));
        }
        let word = &rest[..len];
        self.pos += len;
        if word.starts_with(|c: char| c.is_ascii_digit()) {
            return c_integer(word)
                .map(Val::Num)
                .ok_or_else(|| format!("{word:?} is not a number"));
        }
        let upper = word.to_ascii_uppercase();
        if let Some(v) = self.ctx.register(&upper) {
            return Ok(Val::Num(v));
        }
        match self.ctx.variable(word) {
            Some(v) => Ok(c_integer(&v).map_or(Val::Str(v), Val::Num)),
            None => Err(format!("{word}: no such register or variable")),
        }
    }
}

fn apply(op: &str, a: &Val, b: &Val) -> Result<Val, String> {
    if let (Val::Str(x), Val::Str(y)) = (a, b) {
        let o = x.cmp(y);
        let r = match op {
            "==" => Op::Eq.holds(o),
            "!=" => Op::Ne.holds(o),
            "<" => Op::Lt.holds(o),
            "<=" => Op::Le.holds(o),
            ">" => Op::Gt.holds(o),
            ">=" => Op::Ge.holds(o),
            _ => return Err(format!("{op} does not apply to strings")),
        };
        return Ok(Val::Num(i64::from(r)));
    }
    let (x, y) = (a.num()?, b.num()?);
    let v = match op {
        "||" => i64::from(x != 0 || y != 0),
        "&&" => i64::from(x != 0 && y != 0),
        "==" => i64::from(x == y),
        "!=" => i64::from(x != y),
        "<" => i64::from(x < y),
        "<=" => i64::from(x <= y),
        ">" => i64::from(x > y),
        ">=" => i64::from(x >= y),
        "|" => x | y,
        "^" => x ^ y,
        "&" => x & y,
        "<<" => x.checked_shl(y as u32).unwrap_or(0),
        ">>" => x.checked_shr(y as u32).unwrap_or(0),
        "+" => x.wrapping_add(y),
        "-" => x.wrapping_sub(y),
        "*" => x.wrapping_mul(y),
        "/" | "%" if y == 0 => return Err("division by zero in the expression".into()),
        "/" => x / y,
        "%" => x % y,
        _ => return Err(format!("unknown operator {op}")),
    };
    Ok(Val::Num(v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    struct Fake {
        regs: HashMap<&'static str, i64>,
        files: HashMap<&'static str, &'static [u8]>,
    }

    impl Context for Fake {
        fn register(&self, name: &str) -> Option<i64> {
            self.regs.get(name).copied()
        }
        fn memory(&self, address: u16) -> Option<i64> {
            (address < 2000).then_some(i64::from(address == 977) * 9)
        }
        fn variable(&self, name: &str) -> Option<String> {
            (name == "X").then(|| "7".to_string())
        }
        fn file(&self, name: &str) -> Result<Option<Vec<u8>>, String> {
            if name.starts_with("../") {
                return Err(format!("{name} is outside the sandbox"));
            }
            Ok(self.files.get(name).map(|b| b.to_vec()))
        }
    }

    fn fake() -> Fake {
        Fake {
            regs: [("AR", 1951), ("PROP", 70), ("ACCUP", 0), ("DIST", -5)]
                .into_iter()
                .collect(),
            files: [
                ("a.dck", &b"x\n"[..]),
                ("b.dck", &b"x\n"[..]),
                ("c.dck", &b"y\n"[..]),
            ]
            .into_iter()
            .collect(),
        }
    }

    fn eval(text: &str, sw: &str) -> (bool, String) {
        let (v, rest) = evaluate(text, sw, &fake()).unwrap();
        (v, rest.trim().to_string())
    }

    #[test]
    fn string_comparisons() {
        assert_eq!(eval("\"\" == \"\" goto run", ""), (true, "goto run".into()));
        assert_eq!(
            eval("\"x\" != \"\" carddeck", ""),
            (true, "carddeck".into())
        );
        assert_eq!(eval("\"ntr\" == \"TR\" x", "I"), (false, "x".into()));
        assert_eq!(eval("\"tr\" == \"TR\" x", "I"), (true, "x".into()));
        assert_eq!(eval("\"tr\" == \"TR\" x", ""), (false, "x".into()));
        assert_eq!(eval("\"10\" > \"9\" x", ""), (true, "x".into()));
        assert_eq!(eval("not \"a\" EQU \"a\" x", ""), (false, "x".into()));
    }

    #[test]
    fn file_comparisons() {
        assert!(!eval("not \"a.dck\" == \"b.dck\" x", "F").0);
        assert!(eval("not \"a.dck\" == \"c.dck\" x", "F").0);
        assert!(eval("not \"a.dck\" == \"missing\" x", "F").0);
        assert!(eval("exist \"a.dck\" x", "").0);
        assert!(!eval("exist missing x", "").0);
        // a file the context may not look at (outside a sandbox) is an error, not "missing"
        for c in ["exist ../x x", "\"../a\" == \"b.dck\" x"] {
            let e = evaluate(c, "F", &fake()).unwrap_err();
            assert!(e.contains("outside the sandbox"), "{c}: {e}");
        }
    }

    #[test]
    fn register_and_memory_comparisons() {
        assert_eq!(eval("ar==1951 goto ok", ""), (true, "goto ok".into()));
        assert!(!eval("ar!=1951 echo", "").0);
        assert!(eval("not prop=01 goto x;", "").0);
        assert!(eval("accup==0 goto ok", "").0);
        assert!(eval("accup == 0 goto ok", "").0);
        assert!(eval("dist<0 x", "").0);
        assert!(eval("dist==-5 x", "").0);
        assert!(!eval("0977!=0000000009 echof bad", "").0);
        assert!(eval("0978!=0000000009 echof bad", "").0);
        assert!(evaluate("ar==1951", "", &fake()).is_err(), "no action");
        assert!(evaluate("zz==1 x", "", &fake())
            .unwrap_err()
            .contains("no such register"));
        assert!(evaluate("5000==1 x", "", &fake()).is_err());
        assert!(evaluate("ar~1 x", "", &fake()).is_err());
    }

    #[test]
    fn expressions() {
        assert_eq!(
            eval("((PROP==70) && (AR==1951)) goto ok;", ""),
            (true, "goto ok;".into())
        );
        assert!(!eval("((PROP==70) && (AR==1952)) x", "").0);
        assert!(eval("((PROP==1) || (ar == 1951)) x", "").0);
        assert!(eval("(1 + 2 * 3 == 7) x", "").0);
        assert!(eval("(X == 7) x", "").0);
        assert!(eval("(0x10 == 020) x", "").0);
        assert!(eval("(!accup) x", "").0);
        assert!(eval("(-dist > 4) x", "").0);
        assert!(eval("(\"a\" != \"b\") x", "").0);
        assert!(evaluate("((1) x", "", &fake()).is_err());
        assert!(evaluate("(1/0) x", "", &fake()).is_err());
        assert!(evaluate("(nosuch == 1) x", "", &fake()).is_err());
    }
}
