//! The lexer: a logical line (one-line form) into tokens with card positions.

use crate::card::{Line, SrcChar};
use crate::diag::{Pos, Sink};

/// Token kinds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Tok {
    /// A name (letters and digits, starting with a letter), upper case.
    Name(String),
    /// An unsigned integer literal, as written.
    Int(String),
    /// A real literal (with `.` or an `E` exponent), as written.
    Real(String),
    /// `+`
    Plus,
    /// `-`
    Minus,
    /// `*`
    Star,
    /// `**`
    Power,
    /// `/`
    Slash,
    /// `$`
    Dollar,
    /// `(`
    LParen,
    /// `)`
    RParen,
    /// `,`
    Comma,
    /// `:`
    Colon,
    /// `=`
    Eq,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `/=`
    Ne,
    /// End of the statement line.
    End,
}

impl Tok {
    /// How the token reads in a message.
    pub fn describe(&self) -> String {
        match self {
            Tok::Name(n) => format!("name {n}"),
            Tok::Int(s) | Tok::Real(s) => format!("number {}", diag::shown(s)),
            Tok::End => "end of card".to_string(),
            other => format!("'{}'", other.symbol()),
        }
    }

    fn symbol(&self) -> &'static str {
        match self {
            Tok::Plus => "+",
            Tok::Minus => "-",
            Tok::Star => "*",
            Tok::Power => "**",
            Tok::Slash => "/",
            Tok::Dollar => "$",
            Tok::LParen => "(",
            Tok::RParen => ")",
            Tok::Comma => ",",
            Tok::Colon => ":",
            Tok::Eq => "=",
            Tok::Lt => "<",
            Tok::Le => "<=",
            Tok::Gt => ">",
            Tok::Ge => ">=",
            Tok::Ne => "/=",
            _ => "?",
        }
    }
}

/// The error was reported to the sink; nothing more to say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reported;

/// A token and where it starts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Token {
    /// What it is.
    pub tok: Tok,
    /// Where its first character was punched.
    pub pos: Pos,
}

/// Tokenize one logical line. On a bad character the error is reported and the line's tokens
/// end there (the parser then reports nothing more for this line).
pub fn lex(line: &Line, sink: &mut Sink) -> Result<Vec<Token>, Reported> {
    let cs = &line.chars;
    let mut out = Vec::new();
    let mut i = 0;
    while i < cs.len() {
        let c = cs[i].ch;
        let pos = cs[i].pos;
        if c == ' ' {
            i += 1;
            continue;
        }
        let (tok, len) = if c.is_ascii_alphabetic() {
            let n = run(cs, i, |c| c.is_ascii_alphanumeric());
            (Tok::Name(text(cs, i, n)), n)
        } else if c.is_ascii_digit() || (c == '.' && next_is_digit(cs, i + 1)) {
            number(cs, i)
        } else if let Some(t) = punct(cs, i) {
            t
        } else {
            sink.error(
                pos,
                format!("unexpected character '{}'", diag::shown_char(c)),
            );
            return Err(Reported);
        };
        out.push(Token { tok, pos });
        i += len;
    }
    let end = cs.last().map(|c| Pos::new(c.pos.card, c.pos.col + 1));
    out.push(Token {
        tok: Tok::End,
        pos: end.unwrap_or(Pos::new(line.card, 2)),
    });
    Ok(out)
}

fn run(cs: &[SrcChar], i: usize, f: impl Fn(char) -> bool) -> usize {
    cs[i..].iter().take_while(|c| f(c.ch)).count()
}

fn text(cs: &[SrcChar], i: usize, n: usize) -> String {
    cs[i..i + n].iter().map(|c| c.ch).collect()
}

fn next_is_digit(cs: &[SrcChar], i: usize) -> bool {
    cs.get(i).is_some_and(|c| c.ch.is_ascii_digit())
}

fn number(cs: &[SrcChar], i: usize) -> (Tok, usize) {
    let mut n = run(cs, i, |c| c.is_ascii_digit());
    let mut real = false;
    if cs.get(i + n).map(|c| c.ch) == Some('.') {
        real = true;
        n += 1;
        n += run(cs, i + n, |c| c.is_ascii_digit());
    }
    if cs.get(i + n).map(|c| c.ch) == Some('E') {
        let mut k = i + n + 1;
        if matches!(cs.get(k).map(|c| c.ch), Some('+') | Some('-')) {
            k += 1;
        }
        if next_is_digit(cs, k) {
            let d = run(cs, k, |c| c.is_ascii_digit());
            n = k + d - i;
            real = true;
        }
    }
    let t = text(cs, i, n);
    (if real { Tok::Real(t) } else { Tok::Int(t) }, n)
}

fn punct(cs: &[SrcChar], i: usize) -> Option<(Tok, usize)> {
    let c = cs[i].ch;
    let next = cs.get(i + 1).map(|c| c.ch);
    let two = match (c, next) {
        ('*', Some('*')) => Some(Tok::Power),
        ('<', Some('=')) => Some(Tok::Le),
        ('>', Some('=')) => Some(Tok::Ge),
        ('/', Some('=')) => Some(Tok::Ne),
        _ => None,
    };
    if let Some(t) = two {
        return Some((t, 2));
    }
    let one = match c {
        '+' => Tok::Plus,
        '-' => Tok::Minus,
        '*' => Tok::Star,
        '/' => Tok::Slash,
        '$' => Tok::Dollar,
        '(' => Tok::LParen,
        ')' => Tok::RParen,
        ',' => Tok::Comma,
        ':' => Tok::Colon,
        '=' => Tok::Eq,
        '<' => Tok::Lt,
        '>' => Tok::Gt,
        _ => return None,
    };
    Some((one, 1))
}
