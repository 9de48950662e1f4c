//! The declaration pass (checks that need the whole program): counters, arrays, statement
//! functions, subroutines, statement numbers, INTEGRATE blocks, and the layout of region `x`.

use crate::ast::*;
use crate::diag::{Pos, Sink};
use crate::soap::Addr;
use std::collections::HashMap;

/// Most words a single array may have.
pub const MAX_ARRAY: usize = 1000;

/// An array: regional number of element 1 in region `x`, and dimensions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrayInfo {
    /// Regional number of the first element.
    pub base: i64,
    /// 1 or 2 dimensions.
    pub dims: Vec<usize>,
}

/// A statement function.
#[derive(Clone, Debug, PartialEq)]
pub struct FnInfo {
    /// Parameter names.
    pub params: Vec<String>,
    /// The expression.
    pub body: Expr,
    /// Card of the DEF (statement functions may only use earlier DEFs).
    pub card: usize,
}

/// One INTEGRATE block's vectors in region `x` (regional numbers of element 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GillInfo {
    /// State variable names in list order.
    pub vars: Vec<String>,
    /// y vector.
    pub y: i64,
    /// derivative (f) vector.
    pub f: i64,
    /// Gill accumulator (q) vector.
    pub q: i64,
    /// Listed names that were rejected (already reported; their D statements are ignored).
    pub rejected: Vec<String>,
}

/// Where a statement number lives: the main program (None) or a subroutine.
pub type Context = Option<String>;

/// Everything the declaration pass learns.
#[derive(Debug, Default)]
pub struct Names {
    /// INTEGER counters.
    pub integers: HashMap<String, Pos>,
    /// Arrays.
    pub arrays: HashMap<String, ArrayInfo>,
    /// Statement functions.
    pub functions: HashMap<String, FnInfo>,
    /// Subroutines (name → declared at).
    pub subroutines: HashMap<String, Pos>,
    /// Statement numbers → context.
    pub labels: HashMap<u32, Context>,
    /// INTEGRATE blocks, keyed by the card of their INTEGRATE statement.
    pub gill: HashMap<usize, GillInfo>,
    /// State variable → (block card, index 0..n).
    pub state: HashMap<String, (usize, usize)>,
    /// Words used in region x (pad + arrays + integration vectors).
    pub x_words: i64,
}

/// Check a user name for SOAP: at most 5 characters and not of the regional form.
pub fn check_name(name: &str, pos: Pos, sink: &mut Sink) -> bool {
    if name.len() > 5 {
        sink.error(
            pos,
            format!("name {name} is longer than 5 characters (SOAP symbols have 5)"),
        );
        return false;
    }
    if name.len() == 5 && name[1..].bytes().all(|b| b.is_ascii_digit()) {
        sink.error(
            pos,
            format!("name {name} has the form of a SOAP regional address (a letter and 4 digits)"),
        );
        return false;
    }
    true
}

/// Statement numbers inside an INTEGRATE body are refused (the body is a routine called four
/// times per step; nothing may jump into it).
fn no_labels_inside(body: &[Node], sink: &mut Sink) {
    for node in body {
        let s = match node {
            Node::Simple(s) => s,
            Node::Block { head, .. } => head,
        };
        if let Some((_, pos)) = s.label {
            sink.error(
                pos,
                "statement numbers are not allowed inside an INTEGRATE body",
            );
        }
    }
}

/// The SOAP symbol of a statement number.
pub fn label_symbol(n: u32) -> Addr {
    Addr::Sym(format!("{n}s"))
}

impl Names {
    /// Run the declaration pass over the program.
    pub fn collect(nodes: &[Node], sink: &mut Sink) -> Names {
        let mut n = Names::default();
        let mut pad = 0usize;
        n.walk(nodes, &None, 0, sink, &mut pad);
        n.layout(nodes, pad as i64, sink);
        n
    }

    fn walk(
        &mut self,
        nodes: &[Node],
        ctx: &Context,
        depth: usize,
        sink: &mut Sink,
        pad: &mut usize,
    ) {
        for node in nodes {
            match node {
                Node::Simple(s) => self.simple(s, ctx, sink, pad),
                Node::Block { head, body, end } => {
                    let gill = matches!(head.kind, StmtKind::Integrate { .. });
                    if let (StmtKind::Subroutine(_), Some((_, pos))) = (&head.kind, head.label) {
                        sink.error(
                            pos,
                            "a SUBROUTINE statement cannot carry a statement number",
                        );
                    } else {
                        self.define_label(head, ctx, sink);
                    }
                    if gill {
                        no_labels_inside(body, sink);
                    }
                    let mut inner = ctx.clone();
                    if let StmtKind::Subroutine((name, pos)) = &head.kind {
                        if depth > 0 || ctx.is_some() {
                            sink.error(*pos, "a SUBROUTINE must stand at the outer level");
                        } else if self.subroutines.insert(name.clone(), *pos).is_some() {
                            sink.error(*pos, format!("subroutine {name} is defined twice"));
                        }
                        inner = Some(name.clone());
                    }
                    self.walk(body, &inner, depth + 1, sink, pad);
                    if let Some(end) = end {
                        self.define_label(end, &inner, sink);
                    }
                }
            }
        }
    }

    fn define_label(&mut self, s: &Stmt, ctx: &Context, sink: &mut Sink) {
        if let Some((n, pos)) = s.label {
            if self.labels.insert(n, ctx.clone()).is_some() {
                sink.error(pos, format!("statement number {n} is used twice"));
            }
        }
    }

    fn simple(&mut self, s: &Stmt, ctx: &Context, sink: &mut Sink, pad: &mut usize) {
        self.define_label(s, ctx, sink);
        match &s.kind {
            StmtKind::Integer(names) => {
                for (name, pos) in names {
                    if check_name(name, *pos, sink)
                        && self.integers.insert(name.clone(), *pos).is_some()
                    {
                        sink.error(*pos, format!("{name} is declared INTEGER twice"));
                    }
                }
            }
            StmtKind::Array(decls) => {
                for d in decls {
                    self.array(d, sink, pad);
                }
            }
            StmtKind::Def { name, params, body } => {
                let (fname, pos) = name;
                if crate::runtime::BUILTINS.iter().any(|(b, _)| b == fname) {
                    sink.error(*pos, format!("{fname} is a built-in function"));
                } else if self.functions.contains_key(fname) {
                    sink.error(*pos, format!("statement function {fname} is defined twice"));
                } else {
                    self.functions.insert(
                        fname.clone(),
                        FnInfo {
                            params: params.iter().map(|p| p.0.clone()).collect(),
                            body: body.clone(),
                            card: s.card,
                        },
                    );
                }
            }
            _ => {}
        }
    }

    fn array(&mut self, d: &ArrayDecl, sink: &mut Sink, pad: &mut usize) {
        if !check_name(&d.name, d.pos, sink) {
            return;
        }
        let words: usize = d.dims.iter().product();
        if d.dims.len() > 2 {
            sink.error(
                d.pos,
                format!("array {} has more than 2 dimensions", d.name),
            );
        } else if d.dims.contains(&0) || words > MAX_ARRAY {
            sink.error(
                d.pos,
                format!("array {} must have 1..{MAX_ARRAY} elements", d.name),
            );
        } else if self.arrays.contains_key(&d.name) {
            sink.error(d.pos, format!("array {} is declared twice", d.name));
        } else {
            if d.dims.len() == 2 {
                *pad = (*pad).max(d.dims[1]);
            }
            self.arrays.insert(
                d.name.clone(),
                ArrayInfo {
                    base: 0,
                    dims: d.dims.clone(),
                },
            );
        }
    }

    /// Give arrays (in name order) and INTEGRATE vectors their places in region x.
    fn layout(&mut self, nodes: &[Node], pad: i64, sink: &mut Sink) {
        let mut next = pad + 1;
        let mut names: Vec<String> = self.arrays.keys().cloned().collect();
        names.sort();
        for name in names {
            if self.integers.contains_key(&name) {
                let pos = self.integers[&name];
                sink.error(pos, format!("{name} is declared both INTEGER and ARRAY"));
            }
            let a = self.arrays.get_mut(&name).expect("array just listed");
            a.base = next;
            next += a.dims.iter().product::<usize>() as i64;
        }
        self.gill_blocks(nodes, &mut next, sink);
        self.x_words = next - 1;
    }

    fn gill_blocks(&mut self, nodes: &[Node], next: &mut i64, sink: &mut Sink) {
        for node in nodes {
            let Node::Block { head, body, .. } = node else {
                continue;
            };
            if let StmtKind::Integrate { time, vars, .. } = &head.kind {
                self.gill_block(head.card, time, vars, next, sink);
            }
            self.gill_blocks(body, next, sink);
        }
    }

    fn gill_block(
        &mut self,
        card: usize,
        time: &Named,
        vars: &[Named],
        next: &mut i64,
        sink: &mut Sink,
    ) {
        let mut list = Vec::new();
        let mut rejected = Vec::new();
        for (k, (v, pos)) in vars.iter().enumerate() {
            if !check_name(v, *pos, sink) {
                rejected.push(v.clone());
                continue;
            }
            let before = sink.count();
            if self.integers.contains_key(v) || self.arrays.contains_key(v) {
                sink.error(
                    *pos,
                    format!("{v} cannot be integrated: it is an INTEGER counter or an array"),
                );
            } else if v == &time.0 {
                sink.error(
                    *pos,
                    format!("{v} is the independent variable of this INTEGRATE"),
                );
            } else if list.contains(v) {
                sink.error(*pos, format!("{v} is listed twice in this INTEGRATE"));
            } else if self.state.contains_key(v) {
                sink.error(
                    *pos,
                    format!("{v} is already integrated by another INTEGRATE block"),
                );
            } else {
                self.state.insert(v.clone(), (card, k));
                list.push(v.clone());
            }
            if sink.count() > before && !list.contains(v) {
                rejected.push(v.clone());
            }
            let _ = k;
        }
        // Re-number state indices densely in list order.
        for (k, v) in list.iter().enumerate() {
            self.state.insert(v.clone(), (card, k));
        }
        let n = list.len() as i64;
        let info = GillInfo {
            vars: list,
            y: *next,
            f: *next + n,
            q: *next + 2 * n,
            rejected,
        };
        *next += 3 * n;
        self.gill.insert(card, info);
    }
}
