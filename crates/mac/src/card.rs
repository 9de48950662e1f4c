//! Source cards and the E/M/S merge (the first pass).
//!
//! A source file is a deck of card images, one per line, at most 80 columns. Column 1 tags the
//! card: blank = an ordinary one-line statement, `C` = comment, `E` = exponent line, `M` = main
//! line, `S` = subscript line, `+` = continuation (its columns 2–80 are appended to the
//! statement before it). An `E` card stands directly above its `M` card and an `S` card
//! directly below it. The merge turns each E/M/S group into the one-line form: a run of
//! characters on the E card (no blanks inside) becomes `**run` after the M token it stands over,
//! a run on the S card becomes `$run` after the M name it stands under (wrapped in parentheses
//! when it is not a single name or number). A run "stands over" the M token that occupies the
//! column of its first character, or, when the M card is blank there, the token that ends in
//! the column just to its left.

use crate::diag::{Pos, Sink};

/// A character of a logical (merged) statement line with the card position it came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SrcChar {
    /// The character (letters upper-cased).
    pub ch: char,
    /// Where it was punched.
    pub pos: Pos,
}

/// One logical statement line (columns 2–80 of a statement card, or a merged E/M/S group).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Line {
    /// The card holding the statement (the M card of a group).
    pub card: usize,
    /// The characters with their positions.
    pub chars: Vec<SrcChar>,
}

impl Line {
    /// The text of the line, for messages and tests.
    pub fn text(&self) -> String {
        self.chars.iter().map(|c| c.ch).collect()
    }
}

/// Card kinds by column 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Tag {
    Statement,
    Comment,
    Exponent,
    Main,
    Subscript,
    Continuation,
}

struct RawCard {
    number: usize,
    tag: Tag,
    /// Columns 1..=80 as characters (index 0 = column 1).
    cols: Vec<char>,
}

/// Expand TABs to the next multiple of 8 columns, as the card reader does.
fn expand_tabs(line: &str) -> Vec<char> {
    let mut out = Vec::new();
    for ch in line.chars() {
        match ch {
            '\t' => {
                let next = (out.len() | 7) + 1;
                out.resize(next, ' ');
            }
            '\r' => {}
            c => out.push(c),
        }
    }
    out
}

fn read_cards(source: &str, sink: &mut Sink) -> Vec<RawCard> {
    let mut cards = Vec::new();
    for (i, line) in source.lines().enumerate() {
        let number = i + 1;
        let mut cols = expand_tabs(line);
        while cols.last() == Some(&' ') {
            cols.pop();
        }
        if cols.len() > 80 {
            sink.error(
                Pos::new(number, 81),
                "card is longer than 80 columns (the text from column 81 on is ignored)",
            );
            cols.truncate(80);
        }
        let tag = match cols.first().copied().unwrap_or(' ') {
            ' ' => Tag::Statement,
            'C' | 'c' => Tag::Comment,
            'E' | 'e' => Tag::Exponent,
            'M' | 'm' => Tag::Main,
            'S' | 's' => Tag::Subscript,
            '+' => Tag::Continuation,
            other => {
                sink.error(
                    Pos::new(number, 1),
                    format!(
                        "unknown card type '{}' in column 1 (use blank, C, E, M or S)",
                        diag::shown_char(other)
                    ),
                );
                continue;
            }
        };
        cols.resize(80, ' ');
        cards.push(RawCard { number, tag, cols });
    }
    cards
}

/// Read the deck and merge E/M/S groups; returns the logical statement lines in card order.
pub fn logical_lines(source: &str, sink: &mut Sink) -> Vec<Line> {
    let cards = read_cards(source, sink);
    let mut lines = Vec::new();
    let mut i = 0;
    while i < cards.len() {
        let card = &cards[i];
        match card.tag {
            Tag::Comment => {}
            Tag::Statement => lines.push(plain_line(card)),
            Tag::Exponent => {
                if cards.get(i + 1).map(|c| c.tag) == Some(Tag::Main) {
                    i += 1;
                    let sub = take_subscript(&cards, i);
                    lines.push(merge(Some(card), &cards[i], sub, sink));
                    if sub.is_some() {
                        i += 1;
                    }
                } else {
                    sink.error(
                        first_mark(card),
                        "orphan exponent (E) card: it must stand directly above a main (M) card",
                    );
                }
            }
            Tag::Main => {
                let sub = take_subscript(&cards, i);
                lines.push(merge(None, card, sub, sink));
                if sub.is_some() {
                    i += 1;
                }
            }
            Tag::Subscript => sink.error(
                first_mark(card),
                "orphan subscript (S) card: it must stand directly below a main (M) card",
            ),
            Tag::Continuation => match lines.last_mut() {
                Some(line) => {
                    line.chars.push(SrcChar {
                        ch: ' ',
                        pos: Pos::new(card.number, 1),
                    });
                    line.chars.extend(plain_line(card).chars);
                }
                None => sink.error(
                    Pos::new(card.number, 1),
                    "continuation (+) card with no statement before it",
                ),
            },
        }
        i += 1;
    }
    lines
}

fn take_subscript(cards: &[RawCard], main: usize) -> Option<&RawCard> {
    cards.get(main + 1).filter(|c| c.tag == Tag::Subscript)
}

fn first_mark(card: &RawCard) -> Pos {
    let col = (1..80).find(|&c| card.cols[c] != ' ').unwrap_or(0);
    Pos::new(card.number, col + 1)
}

fn plain_line(card: &RawCard) -> Line {
    let chars = (1..80)
        .map(|c| SrcChar {
            ch: card.cols[c].to_ascii_uppercase(),
            pos: Pos::new(card.number, c + 1),
        })
        .collect();
    Line {
        card: card.number,
        chars: trim(chars),
    }
}

fn trim(mut chars: Vec<SrcChar>) -> Vec<SrcChar> {
    while chars.last().map(|c| c.ch) == Some(' ') {
        chars.pop();
    }
    chars
}

/// A token of the M card as the merge sees it: a name, a number or a `)`.
#[derive(Clone, Copy, Debug)]
struct Operand {
    first: usize,
    last: usize,
    is_name: bool,
}

fn is_word_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '.'
}

fn operands(cols: &[char]) -> Vec<Operand> {
    let mut out = Vec::new();
    let mut c = 1;
    while c < 80 {
        if is_word_char(cols[c]) {
            let first = c;
            while c + 1 < 80 && is_word_char(cols[c + 1]) {
                c += 1;
            }
            out.push(Operand {
                first,
                last: c,
                is_name: cols[first].is_ascii_alphabetic(),
            });
        } else if cols[c] == ')' {
            out.push(Operand {
                first: c,
                last: c,
                is_name: false,
            });
        }
        c += 1;
    }
    out
}

/// A run of non-blank characters on an E or S card: (first column index, chars).
fn runs(card: &RawCard) -> Vec<(usize, Vec<SrcChar>)> {
    let mut out = Vec::new();
    let mut c = 1;
    while c < 80 {
        if card.cols[c] != ' ' {
            let first = c;
            let mut chars = Vec::new();
            while c < 80 && card.cols[c] != ' ' {
                chars.push(SrcChar {
                    ch: card.cols[c].to_ascii_uppercase(),
                    pos: Pos::new(card.number, c + 1),
                });
                c += 1;
            }
            out.push((first, chars));
        } else {
            c += 1;
        }
    }
    out
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Exponent,
    Subscript,
}

impl Kind {
    fn noun(self) -> &'static str {
        match self {
            Kind::Exponent => "exponent",
            Kind::Subscript => "subscript",
        }
    }
}

/// Attach each run of `card` to an M operand; returns, per operand index, the run.
fn attach(
    kind: Kind,
    card: &RawCard,
    main: &RawCard,
    ops: &[Operand],
    sink: &mut Sink,
) -> Vec<Option<Vec<SrcChar>>> {
    let mut attached: Vec<Option<Vec<SrcChar>>> = vec![None; ops.len()];
    for (first, chars) in runs(card) {
        let pos = Pos::new(card.number, first + 1);
        let text: String = chars.iter().map(|c| c.ch).collect();
        let under = main.cols[first];
        let found = if under != ' ' {
            ops.iter().position(|o| o.first <= first && first <= o.last)
        } else {
            ops.iter().position(|o| o.last + 1 == first)
        };
        let Some(k) = found else {
            let what = if under == ' ' {
                "nothing (the main card is blank there and no name ends just to the left)"
                    .to_string()
            } else {
                format!("'{}', not a name, number or ')'", diag::shown_char(under))
            };
            sink.error(
                pos,
                format!(
                    "misaligned {} '{}': it stands over {what}",
                    kind.noun(),
                    diag::shown(&text)
                ),
            );
            continue;
        };
        if kind == Kind::Subscript && !ops[k].is_name {
            sink.error(
                pos,
                format!(
                    "misaligned subscript '{}': only a name can take a subscript",
                    diag::shown(&text)
                ),
            );
            continue;
        }
        if attached[k].is_some() {
            sink.error(
                pos,
                format!(
                    "a second {} '{}' for the same main-card token",
                    kind.noun(),
                    diag::shown(&text)
                ),
            );
            continue;
        }
        attached[k] = Some(chars);
    }
    attached
}

/// Whether a run needs parentheses to stand after `**` or `$`.
fn needs_parens(chars: &[SrcChar]) -> bool {
    if chars.iter().all(|c| is_word_char(c.ch)) {
        return false;
    }
    if chars.first().map(|c| c.ch) != Some('(') {
        return true;
    }
    let mut depth = 0i32;
    for (i, c) in chars.iter().enumerate() {
        match c.ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if depth == 0 && i + 1 < chars.len() {
            return true;
        }
    }
    false
}

fn append_run(out: &mut Vec<SrcChar>, prefix: &str, chars: &[SrcChar]) {
    let at = chars[0].pos;
    for ch in prefix.chars() {
        out.push(SrcChar { ch, pos: at });
    }
    let wrap = needs_parens(chars);
    if wrap {
        out.push(SrcChar { ch: '(', pos: at });
    }
    out.extend_from_slice(chars);
    if wrap {
        let end = chars[chars.len() - 1].pos;
        out.push(SrcChar { ch: ')', pos: end });
    }
}

fn merge(exp: Option<&RawCard>, main: &RawCard, sub: Option<&RawCard>, sink: &mut Sink) -> Line {
    let ops = operands(&main.cols);
    let exps = exp.map(|e| attach(Kind::Exponent, e, main, &ops, sink));
    let subs = sub.map(|s| attach(Kind::Subscript, s, main, &ops, sink));
    let mut out = Vec::new();
    for c in 1..80 {
        out.push(SrcChar {
            ch: main.cols[c].to_ascii_uppercase(),
            pos: Pos::new(main.number, c + 1),
        });
        let Some(k) = ops.iter().position(|o| o.last == c) else {
            continue;
        };
        if let Some(Some(s)) = subs.as_ref().map(|v| &v[k]) {
            append_run(&mut out, "$", s);
        }
        if let Some(Some(e)) = exps.as_ref().map(|v| &v[k]) {
            append_run(&mut out, "**", e);
        }
    }
    Line {
        card: main.number,
        chars: trim(out),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn merged(src: &str) -> (Vec<String>, Vec<String>) {
        let mut sink = Sink::new("t.mac");
        let lines = logical_lines(src, &mut sink);
        let texts = lines.iter().map(|l| l.text().trim().to_string()).collect();
        let errs = sink.finish().iter().map(|d| d.to_string()).collect();
        (texts, errs)
    }

    #[test]
    fn plain_statement_card() {
        let (t, e) = merged("  X = 1\nC a comment\n");
        assert_eq!(t, vec!["X = 1"]);
        assert!(e.is_empty());
    }

    #[test]
    fn exponent_over_token_and_after_it() {
        let src = "E      2     3\nM  Y = X  + Z\n";
        // '2' at column 8 stands right after X (column 7); '3' at 14 stands right after Z (13).
        let (t, e) = merged(src);
        assert!(e.is_empty(), "{e:?}");
        assert_eq!(t, vec!["Y = X**2  + Z**3"]);
    }

    #[test]
    fn subscript_and_exponent_together() {
        let src = "E       2\nM  Y = A  + 1\nS       I\n";
        let (t, e) = merged(src);
        assert!(e.is_empty(), "{e:?}");
        assert_eq!(t, vec!["Y = A$I**2  + 1"]);
    }

    #[test]
    fn compound_runs_get_parentheses() {
        let src = "E       N+1\nM  Y = X    \nS    I,J\nM  Z = B\n";
        let (t, e) = merged(src);
        // "I,J" stands over Y? column 6 is '=' -> error; check the exponent part separately.
        assert_eq!(e.len(), 1, "{e:?}");
        assert!(e[0].contains("misaligned subscript 'I,J'"));
        assert_eq!(t[0], "Y = X**(N+1)");
        assert_eq!(t[1], "Z = B");
    }

    #[test]
    fn positions_of_inserted_characters_map_to_the_e_card() {
        let mut sink = Sink::new("t.mac");
        let lines = logical_lines("E      2\nM  Y = X\n", &mut sink);
        let l = &lines[0];
        let two = l.chars.iter().find(|c| c.ch == '2').unwrap();
        assert_eq!(two.pos, Pos::new(1, 8));
        assert_eq!(l.card, 2);
    }
}
