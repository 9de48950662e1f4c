//! Code generation for statements (assignments, GO TO, IF, FOR, READ/PUNCH/PRINT, STOP,
//! subroutines, RESET) and the end of a compilation ([`Gen::finish`], which hands over to
//! [`crate::layout`]).

use crate::ast::*;
use crate::diag::{Pos, Sink};
use crate::emit::{Emitter, Stream};
use crate::expr::{to_float, Lx, Ty};
use crate::layout::{check_symbols, data_cards, header};
use crate::names::{label_symbol, Context, Names};
use crate::runtime::{Routine, LIB_FIRST, PROGRAM_ENTRY, STOP_CODE};
use crate::soap::{Addr, Card, Regions};
use crate::word::{float_word, Word};
use std::collections::HashMap;

/// SOAP II's symbol table size.
pub const SOAP_SYMBOL_LIMIT: usize = 400;

/// Code generator state.
pub struct Gen<'a> {
    /// The emitter.
    pub e: Emitter,
    /// Declarations.
    pub names: &'a Names,
    /// Diagnostics.
    pub sink: &'a mut Sink,
    consts: Vec<Word>,
    const_index: HashMap<Word, usize>,
    scratch_next: usize,
    scratch_max: usize,
    perm_next: usize,
    ctx: Context,
    stop: Addr,
    subs: HashMap<String, (Addr, Addr)>,
    in_gill: bool,
    /// Statement-function parameter bindings (innermost last).
    pub params: Vec<HashMap<String, Lx>>,
    /// Statement functions being inlined.
    pub inlining: Vec<String>,
    /// The INTEGRATE block whose body is being compiled.
    pub gill_vars: Option<crate::names::GillInfo>,
    /// Messages reported with [`Gen::once`].
    pub reported: std::collections::HashSet<String>,
}

/// What the back end produces.
pub struct Output {
    /// All cards in deck order.
    pub cards: Vec<Card>,
    /// Region numbering.
    pub regions: Regions,
    /// First word of the data block.
    pub data_first: u16,
}

impl<'a> Gen<'a> {
    /// A generator over the declarations.
    pub fn new(names: &'a Names, sink: &'a mut Sink) -> Gen<'a> {
        let mut e = Emitter::default();
        let stop = e.new_label();
        let mut subs = HashMap::new();
        let mut perm = 0;
        let mut keys: Vec<&String> = names.subroutines.keys().collect();
        keys.sort();
        for name in keys {
            subs.insert(name.clone(), (e.new_label(), Addr::Perm(perm)));
            perm += 1;
        }
        Gen {
            e,
            names,
            sink,
            consts: Vec::new(),
            const_index: HashMap::new(),
            scratch_next: 0,
            scratch_max: 0,
            perm_next: perm,
            ctx: None,
            stop,
            subs,
            in_gill: false,
            params: Vec::new(),
            inlining: Vec::new(),
            gill_vars: None,
            reported: Default::default(),
        }
    }

    /// A scratch word, free again after the statement.
    pub fn scratch(&mut self) -> Addr {
        let k = self.scratch_next;
        self.scratch_next += 1;
        self.scratch_max = self.scratch_max.max(self.scratch_next);
        Addr::Temp(k)
    }

    /// Free all scratch words.
    pub fn scratch_reset(&mut self) {
        self.scratch_next = 0;
    }

    /// A permanent word in region t.
    pub fn perm(&mut self) -> Addr {
        self.perm_next += 1;
        Addr::Perm(self.perm_next - 1)
    }

    /// A pooled constant word.
    pub fn konst(&mut self, w: Word) -> Addr {
        if let Some(&k) = self.const_index.get(&w) {
            return Addr::Const(k);
        }
        self.consts.push(w);
        self.const_index.insert(w, self.consts.len() - 1);
        Addr::Const(self.consts.len() - 1)
    }

    /// A pooled integer constant.
    pub fn int_const(&mut self, n: i64) -> Addr {
        self.konst(Word::integer(n))
    }

    /// A pooled floating constant from its decimal text.
    pub fn float_const(&mut self, text: &str) -> Addr {
        self.konst(float_word(text).expect("compiler constants are in range"))
    }

    /// Compile the program.
    pub fn program(&mut self, nodes: &[Node]) {
        self.e.label(Addr::Abs(PROGRAM_ENTRY));
        self.nodes(nodes);
        self.e.card = 0;
        self.e.label(self.stop.clone());
        let stop = self.stop.clone();
        self.e.emit("hlt", Addr::Abs(STOP_CODE), None, stop, "stop");
    }

    /// Compile a list of nodes.
    pub fn nodes(&mut self, nodes: &[Node]) {
        for n in nodes {
            match n {
                Node::Simple(s) => self.statement(s),
                Node::Block { head, body, end } => self.block(head, body, end.as_ref()),
            }
        }
    }

    fn begin(&mut self, s: &Stmt) {
        self.scratch_next = 0;
        self.e.card = s.card;
        if let Some((n, _)) = s.label {
            self.e.label(label_symbol(n));
        }
    }

    fn statement(&mut self, s: &Stmt) {
        self.begin(s);
        if self.in_gill && !matches!(s.kind, StmtKind::Assign(_) | StmtKind::Continue) {
            self.sink.error(
                s.pos,
                "only assignments and D statements may stand in an INTEGRATE body",
            );
            return;
        }
        match &s.kind {
            StmtKind::Assign(list) => {
                for a in list {
                    self.scratch_next = 0;
                    self.assign(a);
                }
            }
            StmtKind::GoTo(n, pos) => {
                if self.check_target(*n, *pos) {
                    self.e.goto(label_symbol(*n));
                }
            }
            StmtKind::If {
                lhs,
                rel,
                rhs,
                target,
            } => self.if_goto(lhs, *rel, rhs, *target),
            StmtKind::Read(items) => self.read(items),
            StmtKind::Punch(items) => self.punch(items, None),
            StmtKind::Print(items) => self.punch(items, Some(s.card)),
            StmtKind::Stop => {
                let stop = self.stop.clone();
                self.e.goto(stop);
            }
            StmtKind::Return => match self.ctx.clone() {
                Some(name) => {
                    let exit = self.subs[&name].1.clone();
                    self.e.goto(exit);
                }
                None => self.sink.error(s.pos, "RETURN outside a SUBROUTINE"),
            },
            StmtKind::Call((name, pos)) => match self.subs.get(name).cloned() {
                Some((entry, _)) => self.e.call_local(entry, &name.to_ascii_lowercase()),
                None => self
                    .sink
                    .error(*pos, format!("no SUBROUTINE {name} in this program")),
            },
            StmtKind::Reset => self.reset(),
            StmtKind::Continue
            | StmtKind::Integer(_)
            | StmtKind::Array(_)
            | StmtKind::Def { .. }
            | StmtKind::Bad { .. } => {}
            StmtKind::End
            | StmtKind::For { .. }
            | StmtKind::Integrate { .. }
            | StmtKind::Subroutine(_) => unreachable!("blocks are structured"),
        }
    }

    fn check_target(&mut self, n: u32, pos: Pos) -> bool {
        match self.names.labels.get(&n) {
            None => {
                let _: Option<()> = self.once(pos, format!("statement number {n} is not defined"));
                false
            }
            Some(ctx) if *ctx != self.ctx => {
                self.sink
                    .error(pos, format!("GO TO {n} jumps into or out of a SUBROUTINE"));
                false
            }
            Some(_) => true,
        }
    }

    fn block(&mut self, head: &Stmt, body: &[Node], end: Option<&Stmt>) {
        self.begin(head);
        if self.in_gill {
            self.sink
                .error(head.pos, "no block may stand inside an INTEGRATE body");
            return;
        }
        match &head.kind {
            StmtKind::For {
                var,
                from,
                to,
                step,
            } => self.for_loop(var, from, to, *step, body, end),
            StmtKind::Integrate {
                time, step, steps, ..
            } => {
                self.integrate(head.card, time, step, steps.as_ref(), body);
                if let Some(end) = end {
                    self.begin(end);
                }
            }
            StmtKind::Subroutine((name, _)) => self.subroutine(name, body, end),
            // A block head that did not parse: its body is not compiled (no cascade).
            _ => {}
        }
    }

    fn subroutine(&mut self, name: &str, body: &[Node], end: Option<&Stmt>) {
        let Some((entry, exit)) = self.subs.get(name).cloned() else {
            return self.nodes(body);
        };
        let old = self.e.set_stream(Stream::Routines);
        self.e.comment(&format!("subroutine {name}"));
        self.e.label(entry);
        self.e.emit(
            "std",
            exit.clone(),
            None,
            Addr::Blank,
            &name.to_ascii_lowercase(),
        );
        self.ctx = Some(name.to_string());
        self.nodes(body);
        if let Some(end) = end {
            self.begin(end);
        }
        self.ctx = None;
        self.e.goto(exit);
        self.e.set_stream(old);
    }

    /// Lower an expression to a given type (floating targets accept integers).
    fn value(&mut self, e: &Expr, want: Ty, what: &str) -> Option<Lx> {
        let l = self.lower(e)?;
        match (want, l.ty) {
            (Ty::Float, _) => Some(to_float(l)),
            (Ty::Int, Ty::Int) => Some(l),
            (Ty::Int, Ty::Float) => {
                self.sink.error(
                    e.pos,
                    format!(
                        "{what} needs an integer value; this expression is floating (use FIX(...))"
                    ),
                );
                None
            }
        }
    }

    fn assign(&mut self, a: &Assign) {
        let t = &a.target;
        if a.derivative {
            return self.derivative(a);
        }
        if !t.subs.is_empty() {
            return self.store_element(t, &a.value);
        }
        if let Some(g) = &self.gill_vars {
            if g.vars.contains(&t.name) {
                self.sink.error(
                    t.pos,
                    format!(
                        "{} is integrated here; the body may only give its derivative D {}",
                        t.name, t.name
                    ),
                );
                return;
            }
        }
        let Some((addr, ty)) = self.scalar(&t.name, t.pos) else {
            return;
        };
        let what = format!("counter {}", t.name);
        let Some(v) = self.value(&a.value, ty, &what) else {
            return;
        };
        self.store(addr, &v);
    }

    /// Store a lowered value into a scalar word.
    pub fn store(&mut self, addr: Addr, v: &Lx) {
        if v.ty == Ty::Int {
            self.gen_int(v);
            self.e.op("stl", addr);
        } else {
            self.gen_float(v);
            self.e.op("stu", addr);
        }
    }

    fn store_element(&mut self, t: &Target, value: &Expr) {
        if constant_subscripts(&t.subs) {
            let Some((addr, tag)) = self.element_address(&t.name, &t.subs, t.pos) else {
                return;
            };
            let Some(v) = self.value(value, Ty::Float, "an array element") else {
                return;
            };
            self.gen_float(&v);
            self.e.op_tagged("stu", addr, tag);
            return;
        }
        let Some(v) = self.value(value, Ty::Float, "an array element") else {
            return;
        };
        let held = match self.leaf(&v) {
            Some(a) => a,
            None => {
                self.gen_float(&v);
                let tmp = self.scratch();
                self.e.op("stu", tmp.clone());
                tmp
            }
        };
        let Some((addr, tag)) = self.element_address(&t.name, &t.subs, t.pos) else {
            return;
        };
        self.e.op("rau", held);
        self.e.op_tagged("stu", addr, tag);
    }

    fn if_goto(&mut self, lhs: &Expr, rel: Rel, rhs: &Expr, (n, pos): (u32, Pos)) {
        if !self.check_target(n, pos) {
            return;
        }
        let (Some(a), Some(b)) = (self.lower(lhs), self.lower(rhs)) else {
            return;
        };
        let int = a.ty == Ty::Int && b.ty == Ty::Int;
        let (a, b) = if int {
            (a, b)
        } else {
            (to_float(a), to_float(b))
        };
        let ty = if int { Ty::Int } else { Ty::Float };
        // d = x − y with the operands ordered so that every relation is a sign or zero test.
        let (x, y) = match rel {
            Rel::Gt | Rel::Le => (b, a),
            _ => (a, b),
        };
        let d = Lx {
            k: crate::expr::Lk::Bin(BinOp::Sub, Box::new(x), Box::new(y)),
            ty,
        };
        if int {
            self.gen_int(&d);
        } else {
            self.gen_float(&d);
        }
        let target = label_symbol(n);
        let zero_test = if int { "nze" } else { "nzu" };
        match rel {
            Rel::Lt | Rel::Gt => self.e.op("bmi", target),
            Rel::Ne => self.e.op(zero_test, target),
            Rel::Ge | Rel::Le | Rel::Eq => {
                let skip = self.e.new_label();
                let op = if rel == Rel::Eq { zero_test } else { "bmi" };
                self.e.emit(op, skip.clone(), None, target, "");
                self.e.label(skip);
            }
        }
    }

    fn for_loop(
        &mut self,
        var: &Named,
        from: &Expr,
        to: &Expr,
        step: i64,
        body: &[Node],
        end: Option<&Stmt>,
    ) {
        let Some((addr, ty)) = self.scalar(&var.0, var.1) else {
            return self.nodes(body);
        };
        if ty != Ty::Int {
            self.sink.error(
                var.1,
                format!("the FOR counter {} must be declared INTEGER", var.0),
            );
            return self.nodes(body);
        }
        let (Some(a), Some(b)) = (
            self.value(from, Ty::Int, "the start of a FOR"),
            self.value(to, Ty::Int, "the limit of a FOR"),
        ) else {
            return self.nodes(body);
        };
        let limit = self.perm();
        self.gen_int(&b);
        self.e.op("stl", limit.clone());
        self.store(addr.clone(), &a);
        let top = self.e.new_label();
        let body_l = self.e.new_label();
        let exit = self.e.new_label();
        self.e.label(top.clone());
        if step > 0 {
            self.e.op("ral", addr.clone());
            self.e.op("slo", limit);
        } else {
            self.e.op("ral", limit);
            self.e.op("slo", addr.clone());
        }
        self.e.op("bmi", body_l.clone());
        self.e.op("nze", exit.clone());
        self.e.label(body_l);
        self.nodes(body);
        if let Some(end) = end {
            self.begin(end);
        }
        let k = self.int_const(step);
        self.e.op("ral", addr.clone());
        self.e.op("alo", k);
        self.e.op("stl", addr);
        self.e.goto(top);
        self.e.label(exit);
    }

    fn read(&mut self, items: &[Target]) {
        self.e.call(Routine::RdNew);
        for t in items {
            self.scratch_next = 0;
            if !t.subs.is_empty() && constant_subscripts(&t.subs) {
                let Some((addr, tag)) = self.element_address(&t.name, &t.subs, t.pos) else {
                    continue;
                };
                self.e.call(Routine::RdVal);
                self.e.op_tagged("stu", addr, tag);
                continue;
            }
            self.e.call(Routine::RdVal);
            if !t.subs.is_empty() {
                let tmp = self.scratch();
                self.e.op("stu", tmp.clone());
                let Some((addr, tag)) = self.element_address(&t.name, &t.subs, t.pos) else {
                    continue;
                };
                self.e.op("rau", tmp);
                self.e.op_tagged("stu", addr, tag);
                continue;
            }
            let Some((addr, ty)) = self.scalar(&t.name, t.pos) else {
                continue;
            };
            if ty == Ty::Int {
                self.e.call(Routine::Fix);
                self.e.op("stl", addr);
            } else {
                self.e.op("stu", addr);
            }
        }
    }

    fn punch(&mut self, items: &[Expr], print_card: Option<usize>) {
        if let Some(card) = print_card {
            let tag = self.int_const(card as i64);
            self.e.op("ral", tag);
            self.e.call(Routine::PrNew);
        }
        for x in items {
            self.scratch_next = 0;
            let Some(v) = self.value(x, Ty::Float, "PUNCH") else {
                continue;
            };
            self.gen_float(&v);
            self.e.call(Routine::PcVal);
        }
        self.e.call(Routine::PcEnd);
    }

    fn reset(&mut self) {
        let mut blocks: Vec<_> = self.names.gill.values().collect();
        blocks.sort_by_key(|g| g.q);
        let zero = self.konst(Word::ZERO);
        self.e.op("rau", zero);
        for g in blocks {
            for k in 0..g.vars.len() {
                self.e.op("stu", Addr::X(g.q + k as i64));
            }
        }
    }

    /// Whether an INTEGRATE body is being compiled.
    pub fn set_in_gill(&mut self, on: bool) {
        self.in_gill = on;
    }

    /// Finish: lay out the data block and produce the deck.
    pub fn finish(self, file: &str) -> Output {
        let Gen {
            e,
            names,
            sink,
            consts,
            scratch_max,
            perm_next,
            ..
        } = self;
        let (code, _) = e.finish();
        let nx = names.x_words.max(0) as usize;
        let nt = scratch_max + perm_next;
        let nk = consts.len();
        let total = nx + nt + nk;
        let top = LIB_FIRST as usize;
        let instructions = code.iter().filter(|c| matches!(c, Card::Ins(_))).count();
        if total + instructions + 1 > top {
            sink.error(
                Pos::new(1, 1),
                format!("the program is too large: {instructions} instructions and {total} data words do not fit in drum 0000-{:04}", top - 1),
            );
        }
        let first = top.saturating_sub(total);
        let regions = Regions {
            scratch: scratch_max,
        };
        let mut cards = header(file, first, nx, nt, nk, &code);
        cards.extend(code);
        cards.extend(data_cards(names, &consts));
        let out = Output {
            cards,
            regions,
            data_first: first as u16,
        };
        check_symbols(&out, sink);
        out
    }
}

/// Whether every subscript is an integer literal (the element address needs no code).
fn constant_subscripts(subs: &[Expr]) -> bool {
    subs.iter().all(|s| matches!(s.kind, ExprKind::Int(_)))
}
