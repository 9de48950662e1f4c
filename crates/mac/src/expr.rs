//! Expressions: type checking and lowering (names resolved, statement functions inlined,
//! array elements fetched), then code for the upper accumulator (floating) or the lower
//! accumulator (integer).
//!
//! Floating code uses the 653 ops directly: `rau` loads, `fad`/`fmp`/`fdv` combine with a
//! memory operand. The compiler never emits FSB: `a − b` is computed as `(−b) + a` with RSU
//! and FAD (SIMH's FSB returns the wrong sign when the accumulator's characteristic is the
//! larger one, MACHINE.md §2.8; the sum is the same rounded value either way). Integer code
//! uses RAL/ALO/SLO and MPY.

use crate::ast::{BinOp, Expr, ExprKind};
use crate::diag::Pos;
use crate::gen::Gen;
use crate::names::check_name;
use crate::runtime::Routine;
use crate::soap::Addr;
use crate::word::{float_word, Word};
use std::collections::HashMap;

/// The two value types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    /// 653 floating point.
    Float,
    /// Integer counter word.
    Int,
}

/// Largest constant exponent expanded into multiplications.
pub const MAX_INLINE_POWER: i64 = 16;

/// A lowered expression.
#[derive(Clone, Debug)]
pub struct Lx {
    /// What it is.
    pub k: Lk,
    /// Its type.
    pub ty: Ty,
}

/// Lowered expression kinds.
#[derive(Clone, Debug)]
pub enum Lk {
    /// A word in memory.
    Mem(Addr),
    /// An integer constant.
    Int(i64),
    /// A floating constant.
    Flt(Word),
    /// Negation.
    Neg(Box<Lx>),
    /// Binary operation (operands already of the result's type, except Pow).
    Bin(BinOp, Box<Lx>, Box<Lx>),
    /// x ** n for a small integer constant n.
    PowInt(Box<Lx>, i64),
    /// A library routine (FLOAT and FIX included).
    Call(Routine, Vec<Lx>),
    /// Absolute value.
    Abs(Box<Lx>),
    /// MIN (false) or MAX (true) of two floating values.
    MinMax(bool, Box<Lx>, Box<Lx>),
}

fn boxed(k: Lk, ty: Ty) -> Lx {
    Lx { k, ty }
}

impl Gen<'_> {
    /// Lower an expression; `None` if an error was reported.
    pub fn lower(&mut self, e: &Expr) -> Option<Lx> {
        match &e.kind {
            ExprKind::Int(s) => self.int_literal(s, e.pos),
            ExprKind::Real(s) => match float_word(s) {
                Ok(w) => Some(boxed(Lk::Flt(w), Ty::Float)),
                Err(_) => self.err(
                    e.pos,
                    format!("constant {s} is outside the 653's range (about 1E-51 to 1E49)"),
                ),
            },
            ExprKind::Var(name) => self.variable(name, e.pos),
            ExprKind::Elem(name, subs) => self.element(name, subs, e.pos),
            ExprKind::Call(name, args) => self.call(name, args, e.pos),
            ExprKind::Neg(x) => {
                let x = self.lower(x)?;
                let ty = x.ty;
                Some(match x.k {
                    Lk::Int(n) => boxed(Lk::Int(-n), ty),
                    Lk::Flt(w) => boxed(Lk::Flt(w.negate()), ty),
                    k => boxed(Lk::Neg(Box::new(Lx { k, ty })), ty),
                })
            }
            ExprKind::Bin(op, a, b) => self.binary(*op, a, b),
        }
    }

    fn err<T>(&mut self, pos: Pos, msg: impl Into<String>) -> Option<T> {
        self.sink.error(pos, msg);
        None
    }

    /// Report a message only the first time it occurs (a misspelt name used on many cards
    /// gives one error, not one per card).
    pub fn once<T>(&mut self, pos: Pos, msg: String) -> Option<T> {
        if self.reported.insert(msg.clone()) {
            self.sink.error(pos, msg);
        }
        None
    }

    fn int_literal(&mut self, s: &str, pos: Pos) -> Option<Lx> {
        match s.parse::<i64>() {
            Ok(v) if v <= 9_999_999_999 => Some(boxed(Lk::Int(v), Ty::Int)),
            _ => self.err(pos, format!("integer constant {s} has more than 10 digits")),
        }
    }

    /// The storage and type of a scalar name.
    pub fn scalar(&mut self, name: &str, pos: Pos) -> Option<(Addr, Ty)> {
        if self.names.arrays.contains_key(name) {
            return self.once(pos, format!("array {name} needs subscripts ({name}$I)"));
        }
        if self.names.functions.contains_key(name) {
            return self.err(pos, format!("statement function {name} needs arguments"));
        }
        if !check_name(name, pos, self.sink) {
            return None;
        }
        if let Some(&(card, k)) = self.names.state.get(name) {
            let y = self.names.gill[&card].y;
            return Some((Addr::X(y + k as i64), Ty::Float));
        }
        let ty = if self.names.integers.contains_key(name) {
            Ty::Int
        } else {
            Ty::Float
        };
        Some((Addr::Sym(name.to_ascii_lowercase()), ty))
    }

    fn variable(&mut self, name: &str, pos: Pos) -> Option<Lx> {
        if let Some(v) = self.params.last().and_then(|m| m.get(name)).cloned() {
            return Some(v);
        }
        let (a, ty) = self.scalar(name, pos)?;
        Some(boxed(Lk::Mem(a), ty))
    }

    fn element(&mut self, name: &str, subs: &[Expr], pos: Pos) -> Option<Lx> {
        let (addr, tag) = self.element_address(name, subs, pos)?;
        if tag.is_none() {
            return Some(boxed(Lk::Mem(addr), Ty::Float));
        }
        let t = self.scratch();
        self.e.op_tagged("rau", addr, tag);
        self.e.op("stu", t.clone());
        Some(boxed(Lk::Mem(t), Ty::Float))
    }

    /// The address of an array element; emits code that sets index register A when the
    /// subscripts are not constant (then the tag is `a`).
    pub fn element_address(
        &mut self,
        name: &str,
        subs: &[Expr],
        pos: Pos,
    ) -> Option<(Addr, Option<char>)> {
        let Some(info) = self.names.arrays.get(name).cloned() else {
            return self.once(
                pos,
                format!("{name} is not an array (declare it with ARRAY {name}(n))"),
            );
        };
        if subs.len() != info.dims.len() {
            return self.err(
                pos,
                format!(
                    "array {name} has {} dimension(s) but {} subscript(s) are given",
                    info.dims.len(),
                    subs.len()
                ),
            );
        }
        let mut parts = Vec::new();
        for (s, &dim) in subs.iter().zip(&info.dims) {
            let l = self.lower(s)?;
            if l.ty != Ty::Int {
                return self.err(
                    s.pos,
                    format!("a subscript of {name} must be an integer expression (a counter, an integer constant or FIX(...))"),
                );
            }
            let (var, c) = split_linear(l);
            if var.is_none() && !(1..=dim as i64).contains(&c) {
                return self.err(
                    s.pos,
                    format!("subscript {c} is outside 1..{dim} of array {name}"),
                );
            }
            parts.push((var, c));
        }
        let (k, vars) = if parts.len() == 1 {
            let (v, c) = parts.pop().expect("one subscript");
            (info.base + c - 1, (v, None))
        } else {
            let n = info.dims[1] as i64;
            let (jv, jc) = parts.pop().expect("two subscripts");
            let (iv, ic) = parts.pop().expect("two subscripts");
            (info.base + (ic - 1) * n + jc - 1, (iv, jv))
        };
        let mut k = k;
        match vars {
            (None, None) => return Some((Addr::X(k), None)),
            (Some(e), None) if info.dims.len() == 1 => self.gen_int(&e),
            (None, Some(j)) => self.gen_int(&j),
            (i, j) => self.row_offset(i.expect("row part"), j, info.dims[1] as i64),
        }
        if k < 0 {
            let c = self.int_const(k);
            self.e.op("alo", c);
            k = 0;
        }
        self.e
            .emit("raa", Addr::Abs(8002), None, Addr::Blank, "index a");
        Some((Addr::X(k), Some('a')))
    }

    /// Lower accumulator := i·n (+ j).
    fn row_offset(&mut self, i: Lx, j: Option<Lx>, n: i64) {
        let j_addr = j.map(|j| match self.leaf(&j) {
            Some(a) => a,
            None => {
                self.gen_int(&j);
                let t = self.scratch();
                self.e.op("stl", t.clone());
                t
            }
        });
        let i_addr = self.int_in_memory(&i);
        let kn = self.int_const(n);
        self.e.op("rau", i_addr);
        self.e.op("mpy", kn);
        if let Some(j) = j_addr {
            self.e.op("alo", j);
        }
    }

    fn int_in_memory(&mut self, l: &Lx) -> Addr {
        if let Some(a) = self.leaf(l) {
            return a;
        }
        self.gen_int(l);
        let t = self.scratch();
        self.e.op("stl", t.clone());
        t
    }

    fn call(&mut self, name: &str, args: &[Expr], pos: Pos) -> Option<Lx> {
        if let Some(f) = self.names.functions.get(name).cloned() {
            return self.inline(name, &f, args, pos);
        }
        let arity_ok = |n: usize| match name {
            "ARCTAN" => n == 1 || n == 2,
            "MIN" | "MAX" => n == 2,
            _ => n == 1,
        };
        let Some((_, count)) = crate::runtime::BUILTINS.iter().find(|(b, _)| *b == name) else {
            return self.once(pos, format!("unknown function {name}"));
        };
        if !arity_ok(args.len()) {
            return self.err(
                pos,
                format!("{name} takes {count} argument(s), not {}", args.len()),
            );
        }
        let mut ls = Vec::new();
        for a in args {
            ls.push(self.lower(a)?);
        }
        let x = ls.remove(0);
        match name {
            "ABS" => {
                let ty = x.ty;
                Some(boxed(Lk::Abs(Box::new(x)), ty))
            }
            "FIX" => Some(boxed(Lk::Call(Routine::Fix, vec![to_float(x)]), Ty::Int)),
            "FLOAT" => Some(to_float(x)),
            "MIN" | "MAX" => {
                let y = to_float(ls.remove(0));
                let k = Lk::MinMax(name == "MAX", Box::new(to_float(x)), Box::new(y));
                Some(boxed(k, Ty::Float))
            }
            _ => {
                let r = Routine::builtin(name, args.len()).expect("checked arity");
                let mut all = vec![to_float(x)];
                all.extend(ls.into_iter().map(to_float));
                Some(boxed(Lk::Call(r, all), Ty::Float))
            }
        }
    }

    fn inline(
        &mut self,
        name: &str,
        f: &crate::names::FnInfo,
        args: &[Expr],
        pos: Pos,
    ) -> Option<Lx> {
        if f.params.len() != args.len() {
            return self.err(
                pos,
                format!(
                    "statement function {name} takes {} argument(s), not {}",
                    f.params.len(),
                    args.len()
                ),
            );
        }
        if f.card >= self.e.card || self.inlining.contains(&name.to_string()) {
            return self.err(
                pos,
                format!("statement function {name} is used before its DEF (or calls itself)"),
            );
        }
        let mut map = HashMap::new();
        for (p, a) in f.params.iter().zip(args) {
            let l = self.lower(a)?;
            map.insert(p.clone(), l);
        }
        self.inlining.push(name.to_string());
        self.params.push(map);
        let out = self.lower(&f.body);
        self.params.pop();
        self.inlining.pop();
        out
    }

    fn binary(&mut self, op: BinOp, a: &Expr, b: &Expr) -> Option<Lx> {
        let la = self.lower(a)?;
        if op == BinOp::Pow {
            if let Some(n) = int_exponent(b) {
                if n.abs() <= MAX_INLINE_POWER {
                    return Some(boxed(Lk::PowInt(Box::new(to_float(la)), n), Ty::Float));
                }
            }
        }
        let lb = self.lower(b)?;
        let both_int = la.ty == Ty::Int && lb.ty == Ty::Int;
        if both_int && matches!(op, BinOp::Add | BinOp::Sub | BinOp::Mul) {
            return Some(boxed(Lk::Bin(op, Box::new(la), Box::new(lb)), Ty::Int));
        }
        let (fa, fb) = (to_float(la), to_float(lb));
        if op == BinOp::Pow {
            return Some(boxed(Lk::Call(Routine::Pow, vec![fa, fb]), Ty::Float));
        }
        Some(boxed(Lk::Bin(op, Box::new(fa), Box::new(fb)), Ty::Float))
    }

    /// The memory address of a leaf (constants go to the pool).
    pub fn leaf(&mut self, l: &Lx) -> Option<Addr> {
        match &l.k {
            Lk::Mem(a) => Some(a.clone()),
            Lk::Int(n) => Some(self.int_const(*n)),
            Lk::Flt(w) => Some(self.konst(*w)),
            _ => None,
        }
    }

    /// Floating code: result in the upper accumulator, lower accumulator zero.
    pub fn gen_float(&mut self, l: &Lx) {
        if let Some(a) = self.leaf(l) {
            self.e.op("rau", a);
            return;
        }
        match &l.k {
            Lk::Neg(x) => self.negated(x, "rsu", "stu", Self::gen_float),
            Lk::Bin(BinOp::Add, a, b) => self.commutative("fad", a, b),
            Lk::Bin(BinOp::Mul, a, b) => self.commutative("fmp", a, b),
            Lk::Bin(BinOp::Sub, a, b) => self.float_sub(a, b),
            Lk::Bin(BinOp::Div, a, b) => self.float_div(a, b),
            Lk::Bin(BinOp::Pow, ..) => unreachable!("Pow is lowered to PowInt or a call"),
            Lk::PowInt(x, n) => self.power(x, *n),
            Lk::Call(Routine::Float, args) => {
                self.gen_int(&args[0]);
                self.e.call(Routine::Float);
            }
            Lk::Call(r, args) => self.library(*r, args),
            Lk::Abs(x) => self.float_abs(x),
            Lk::MinMax(max, a, b) => self.min_max(*max, a, b),
            Lk::Mem(_) | Lk::Int(_) | Lk::Flt(_) => unreachable!("leaves handled above"),
        }
    }

    fn in_memory(&mut self, l: &Lx) -> Addr {
        if let Some(a) = self.leaf(l) {
            return a;
        }
        self.gen_float(l);
        let t = self.scratch();
        self.e.op("stu", t.clone());
        t
    }

    fn negated(&mut self, x: &Lx, rs: &str, st: &str, gen: fn(&mut Self, &Lx)) {
        if let Some(a) = self.leaf(x) {
            self.e.op(rs, a);
        } else {
            gen(self, x);
            let t = self.scratch();
            self.e.op(st, t.clone());
            self.e.op(rs, t);
        }
    }

    fn commutative(&mut self, op: &str, a: &Lx, b: &Lx) {
        if let Some(r) = self.leaf(b) {
            self.gen_float(a);
            self.e.op(op, r);
        } else if let Some(l) = self.leaf(a) {
            self.gen_float(b);
            self.e.op(op, l);
        } else {
            let t = self.in_memory(b);
            self.gen_float(a);
            self.e.op(op, t);
        }
    }

    /// a − b as (−b) + a.
    fn float_sub(&mut self, a: &Lx, b: &Lx) {
        let b_addr = self.in_memory(b);
        let a_addr = match self.leaf(a) {
            Some(x) => x,
            None => {
                self.gen_float(a);
                let t = self.scratch();
                self.e.op("stu", t.clone());
                t
            }
        };
        self.e.op("rsu", b_addr);
        self.e.op("fad", a_addr);
    }

    fn float_div(&mut self, a: &Lx, b: &Lx) {
        let d = self.in_memory(b);
        self.gen_float(a);
        self.e.op("fdv", d);
    }

    /// x ** n by n−1 successive multiplications (left to right); negative n: 1 / x**|n|.
    fn power(&mut self, x: &Lx, n: i64) {
        if n == 0 {
            let one = self.konst(float_word("1").expect("1.0"));
            self.e.op("rau", one);
            return;
        }
        let b = self.in_memory(x);
        self.e.op("rau", b.clone());
        for _ in 1..n.abs() {
            self.e.op("fmp", b.clone());
        }
        if n < 0 {
            let t = self.scratch();
            self.e.op("stu", t.clone());
            let one = self.konst(float_word("1").expect("1.0"));
            self.e.op("rau", one);
            self.e.op("fdv", t);
        }
    }

    fn library(&mut self, r: Routine, args: &[Lx]) {
        if args.len() == 2 {
            let second = self.in_memory(&args[1]);
            self.gen_float(&args[0]);
            self.e.op("ldd", second);
            self.e.uses_arg2 = true;
            self.e
                .op("std", Addr::Sym(crate::runtime::ARG2_SYMBOL.into()));
        } else {
            self.gen_float(&args[0]);
        }
        self.e.call(r);
    }

    fn float_abs(&mut self, x: &Lx) {
        self.gen_float(x);
        let neg = self.e.new_label();
        let join = self.e.new_label();
        self.e.emit("bmi", neg.clone(), None, join.clone(), "abs");
        self.e.label(neg);
        let t = self.scratch();
        self.e.op("stu", t.clone());
        self.e.op("rsu", t);
        self.e.goto(join.clone());
        self.e.label(join);
    }

    /// MIN(a, b) / MAX(a, b): d = a − b; a negative d means a < b, so MIN takes a and MAX b;
    /// otherwise MIN takes b and MAX a.
    fn min_max(&mut self, max: bool, a: &Lx, b: &Lx) {
        let ta = self.in_memory(a);
        let tb = self.in_memory(b);
        let (if_less, otherwise) = if max {
            (tb.clone(), ta.clone())
        } else {
            (ta.clone(), tb.clone())
        };
        self.e.op("rsu", tb);
        self.e.op("fad", ta);
        let pick = self.e.new_label();
        let join = self.e.new_label();
        self.e.emit(
            "bmi",
            pick.clone(),
            None,
            Addr::Blank,
            if max { "max" } else { "min" },
        );
        self.e.op("rau", otherwise);
        self.e.goto(join.clone());
        self.e.label(pick);
        self.e.emit("rau", if_less, None, join.clone(), "");
        self.e.label(join);
    }

    /// Integer code: result in the lower accumulator.
    pub fn gen_int(&mut self, l: &Lx) {
        if let Some(a) = self.leaf(l) {
            self.e.op("ral", a);
            return;
        }
        match &l.k {
            Lk::Neg(x) => self.negated(x, "rsl", "stl", Self::gen_int),
            Lk::Bin(BinOp::Add, a, b) => self.int_add(a, b),
            Lk::Bin(BinOp::Sub, a, b) => {
                let r = self.int_in_memory(b);
                self.gen_int(a);
                self.e.op("slo", r);
            }
            Lk::Bin(BinOp::Mul, a, b) => {
                let r = self.int_in_memory(b);
                let l = self.int_in_memory(a);
                self.e.op("rau", l);
                self.e.op("mpy", r);
            }
            Lk::Call(Routine::Fix, args) => {
                self.gen_float(&args[0]);
                self.e.call(Routine::Fix);
            }
            Lk::Abs(x) => {
                let a = self.int_in_memory(x);
                self.e.op("ram", a);
            }
            other => unreachable!("not an integer expression: {other:?}"),
        }
    }

    fn int_add(&mut self, a: &Lx, b: &Lx) {
        if let Some(r) = self.leaf(b) {
            self.gen_int(a);
            self.e.op("alo", r);
        } else if let Some(l) = self.leaf(a) {
            self.gen_int(b);
            self.e.op("alo", l);
        } else {
            let t = self.int_in_memory(b);
            self.gen_int(a);
            self.e.op("alo", t);
        }
    }
}

/// Convert to floating (integer constants are converted at compile time).
pub fn to_float(l: Lx) -> Lx {
    match (l.ty, &l.k) {
        (Ty::Float, _) => l,
        (Ty::Int, Lk::Int(n)) => {
            let w = float_word(&n.unsigned_abs().to_string()).expect("10-digit integers fit");
            let w = if *n < 0 { w.negate() } else { w };
            boxed(Lk::Flt(w), Ty::Float)
        }
        (Ty::Int, _) => boxed(Lk::Call(Routine::Float, vec![l]), Ty::Float),
    }
}

/// Split `e + c` / `e − c` / `c` into the variable part and the constant.
fn split_linear(l: Lx) -> (Option<Lx>, i64) {
    match l.k {
        Lk::Int(n) => (None, n),
        Lk::Bin(BinOp::Add, a, b) if matches!(b.k, Lk::Int(_)) => {
            let Lk::Int(n) = b.k else { unreachable!() };
            let (v, c) = split_linear(*a);
            (v, c + n)
        }
        Lk::Bin(BinOp::Add, a, b) if matches!(a.k, Lk::Int(_)) => {
            let Lk::Int(n) = a.k else { unreachable!() };
            let (v, c) = split_linear(*b);
            (v, c + n)
        }
        Lk::Bin(BinOp::Sub, a, b) if matches!(b.k, Lk::Int(_)) => {
            let Lk::Int(n) = b.k else { unreachable!() };
            let (v, c) = split_linear(*a);
            (v, c - n)
        }
        k => (Some(Lx { k, ty: Ty::Int }), 0),
    }
}

/// The exponent if it is an integer constant (possibly negated).
fn int_exponent(e: &Expr) -> Option<i64> {
    match &e.kind {
        ExprKind::Int(s) => s.parse().ok(),
        ExprKind::Neg(x) => int_exponent(x).map(|n: i64| -n),
        _ => None,
    }
}
