//! INTEGRATE: one step (or N steps) of Gill's fourth-order Runge–Kutta method, with Gill's
//! roundoff accumulator q kept per variable between steps.
//!
//! The body (assignments and `D X = e` statements) is compiled once, out of line, as a local
//! routine; it is called at each of the four stages with the time variable and the state at
//! that stage. Variables assigned outside the block are held constant over the step; variables
//! assigned inside the body are recomputed at every stage.
//!
//! Per step, with h the step, t0 the time at the start, and for stage j = 1..4 the constants
//! a = (1/2, 1−√½, 1+√½, 1/6), b = (2, 1, 1, 2), c = (1/2, 1−√½, 1+√½, 1/2) rounded to 8 digits:
//!
//! ```text
//! stage 1 at T = t0; stages 2 and 3 at T = t0 + h·0.5 (= fl(fl(h×0.5)+t0)); stage 4 at T = fl(t0+h)
//! for each stage: call the body (it stores f_i for every variable), then for i = n..1:
//!     k  = fl(h × f_i)
//!     s  = fl(b_j × q_i)
//!     r  = fl(a_j × fl(k − s))
//!     y' = fl(y_i + r)
//!     r' = fl(y' − y_i)                 the increment actually made (Gill's trick)
//!     y_i = y'
//!     q_i = fl(fl(fl(3 × r') − fl(c_j × k)) + q_i)
//! ```
//! Every `fl` is one 653 operation (FMP or FAD; subtraction is FAD of the RSU-negated operand).

use crate::ast::{Assign, Expr, Named, Node};
use crate::emit::Stream;
use crate::expr::Ty;
use crate::gen::Gen;
use crate::soap::Addr;

/// Gill's stage constants (a, b, c) as decimal texts, rounded to 8 digits.
pub const GILL: [(&str, &str, &str); 4] = [
    ("0.5", "2", "0.5"),
    ("0.29289322", "1", "0.29289322"),
    ("1.7071068", "1", "1.7071068"),
    ("0.16666667", "2", "0.5"),
];

struct Words {
    h: Addr,
    t0: Addr,
    k: Addr,
    s: Addr,
    yn: Addr,
    r: Addr,
    u: Addr,
    v: Addr,
}

impl Gen<'_> {
    /// Compile an INTEGRATE block.
    pub fn integrate(
        &mut self,
        card: usize,
        time: &Named,
        step: &Expr,
        steps: Option<&Expr>,
        body: &[Node],
    ) {
        let Some(info) = self.names.gill.get(&card).cloned() else {
            return;
        };
        let Some((t_addr, t_ty)) = self.scalar(&time.0, time.1) else {
            return;
        };
        if t_ty != Ty::Float {
            self.sink.error(
                time.1,
                format!(
                    "the independent variable {} must be floating, not INTEGER",
                    time.0
                ),
            );
            return;
        }
        let entry = self.e.new_label();
        self.gill_body(&entry, &info, body, time.1);
        self.e.card = card;
        let Some(h) = self.lower(step).map(crate::expr::to_float) else {
            return;
        };
        let counter = match steps {
            Some(n) => {
                let Some(n) = self.lower(n) else { return };
                if n.ty != Ty::Int {
                    self.sink
                        .error(n_pos(steps), "STEPS needs an integer expression");
                    return;
                }
                Some(n)
            }
            None => None,
        };
        let w = Words {
            h: self.perm(),
            t0: self.perm(),
            k: self.perm(),
            s: self.perm(),
            yn: self.perm(),
            r: self.perm(),
            u: self.perm(),
            v: self.perm(),
        };
        let mut exit = None;
        let mut top = None;
        if let Some(n) = counter {
            let cnt = self.perm();
            self.gen_int(&n);
            self.e.op("stl", cnt.clone());
            let t = self.e.new_label();
            let x = self.e.new_label();
            self.e.label(t.clone());
            let one = self.int_const(1);
            self.e.emit("ral", cnt.clone(), None, Addr::Blank, "steps");
            self.e.op("slo", one);
            self.e.op("bmi", x.clone());
            self.e.op("stl", cnt);
            top = Some(t);
            exit = Some(x);
        }
        self.scratch_reset();
        self.gen_float(&h);
        self.e.emit("stu", w.h.clone(), None, Addr::Blank, "h");
        self.e.op("rau", t_addr.clone());
        self.e.emit("stu", w.t0.clone(), None, Addr::Blank, "t0");
        for (j, stage) in GILL.iter().enumerate() {
            self.stage_time(j, &w, &t_addr);
            self.e
                .call_local(entry.clone(), &format!("stage {}", j + 1));
            self.update(&info, &w, stage);
        }
        if let (Some(t), Some(x)) = (top, exit) {
            self.e.goto(t);
            self.e.label(x);
        }
    }

    fn stage_time(&mut self, j: usize, w: &Words, t: &Addr) {
        match j {
            1 => {
                let half = self.float_const("0.5");
                self.e.op("rau", w.h.clone());
                self.e.op("fmp", half);
                self.e.op("fad", w.t0.clone());
                self.e.emit("stu", t.clone(), None, Addr::Blank, "t0+h/2");
            }
            3 => {
                self.e.op("rau", w.h.clone());
                self.e.op("fad", w.t0.clone());
                self.e.emit("stu", t.clone(), None, Addr::Blank, "t0+h");
            }
            _ => {}
        }
    }

    fn gill_body(
        &mut self,
        entry: &Addr,
        info: &crate::names::GillInfo,
        body: &[Node],
        head: crate::diag::Pos,
    ) {
        let exit = self.perm();
        let old = self.e.set_stream(Stream::Routines);
        self.e.comment("integrate body");
        self.e.label(entry.clone());
        self.e.emit("std", exit.clone(), None, Addr::Blank, "body");
        self.set_in_gill(true);
        self.gill_vars = Some(info.clone());
        self.nodes(body);
        self.check_derivatives(info, body, head);
        self.gill_vars = None;
        self.set_in_gill(false);
        self.e.goto(exit);
        self.e.set_stream(old);
    }

    fn check_derivatives(
        &mut self,
        info: &crate::names::GillInfo,
        body: &[Node],
        head: crate::diag::Pos,
    ) {
        let mut seen = Vec::new();
        for node in body {
            let Node::Simple(s) = node else { continue };
            if let crate::ast::StmtKind::Assign(list) = &s.kind {
                for a in list.iter().filter(|a| a.derivative) {
                    if seen.contains(&a.target.name) {
                        self.sink.error(
                            a.target.pos,
                            format!("D {} is given twice in this INTEGRATE", a.target.name),
                        );
                    }
                    seen.push(a.target.name.clone());
                }
            }
        }
        let missing: Vec<_> = info.vars.iter().filter(|v| !seen.contains(v)).collect();
        if let Some(v) = missing.first() {
            let pos = head;
            self.sink.error(
                pos,
                format!("INTEGRATE has no derivative D {v} = ... for {v}"),
            );
        }
    }

    /// `D X = e` inside an INTEGRATE body.
    pub fn derivative(&mut self, a: &Assign) {
        let t = &a.target;
        let Some(info) = self.gill_vars.clone() else {
            self.sink
                .error(t.pos, "a D statement may only stand in an INTEGRATE body");
            return;
        };
        let Some(k) = info.vars.iter().position(|v| *v == t.name) else {
            if info.rejected.contains(&t.name) {
                return;
            }
            self.sink.error(
                t.pos,
                format!(
                    "{} is not one of the variables this INTEGRATE integrates",
                    t.name
                ),
            );
            return;
        };
        if !t.subs.is_empty() {
            self.sink.error(
                t.pos,
                "a D statement names a scalar variable, not an element",
            );
            return;
        }
        let Some(v) = self.lower(&a.value).map(crate::expr::to_float) else {
            return;
        };
        self.gen_float(&v);
        let remark = format!("d {}", t.name.to_ascii_lowercase());
        self.e.emit(
            "stu",
            Addr::X(info.f + k as i64),
            None,
            Addr::Blank,
            &remark,
        );
    }

    fn update(&mut self, info: &crate::names::GillInfo, w: &Words, (a, b, c): &(&str, &str, &str)) {
        let n = info.vars.len();
        if n == 0 {
            return;
        }
        let ka = self.float_const(a);
        let kb = self.float_const(b);
        let kc = self.float_const(c);
        let three = self.float_const("3");
        let f = Addr::X(info.f - 1);
        let y = Addr::X(info.y - 1);
        let q = Addr::X(info.q - 1);
        let tag = Some('a');
        let top = self.e.new_label();
        self.e
            .emit("raa", Addr::Abs(n as u16), None, Addr::Blank, "i = n");
        self.e.label(top.clone());
        self.e.op_tagged("rau", f, tag);
        self.e.op("fmp", w.h.clone());
        self.e
            .emit("stu", w.k.clone(), None, Addr::Blank, "k = h f");
        self.e.op_tagged("rau", q.clone(), tag);
        self.e.op("fmp", kb);
        self.e
            .emit("stu", w.s.clone(), None, Addr::Blank, "s = b q");
        self.e.op("rsu", w.s.clone());
        self.e.op("fad", w.k.clone());
        self.e.emit("fmp", ka, None, Addr::Blank, "r = a(k-s)");
        self.e.op_tagged("fad", y.clone(), tag);
        self.e.emit("stu", w.yn.clone(), None, Addr::Blank, "y + r");
        self.e.op_tagged("rsu", y.clone(), tag);
        self.e.op("fad", w.yn.clone());
        self.e.emit("stu", w.r.clone(), None, Addr::Blank, "r = dy");
        self.e.op("rau", w.yn.clone());
        self.e.op_tagged("stu", y, tag);
        self.e.op("rau", w.r.clone());
        self.e.op("fmp", three);
        self.e.emit("stu", w.u.clone(), None, Addr::Blank, "3r");
        self.e.op("rau", w.k.clone());
        self.e.op("fmp", kc);
        self.e.emit("stu", w.v.clone(), None, Addr::Blank, "c k");
        self.e.op("rsu", w.v.clone());
        self.e.op("fad", w.u.clone());
        self.e.op_tagged("fad", q.clone(), tag);
        self.e.emit_tagged_remark("stu", q, tag, "q");
        self.e.op("sxa", Addr::Abs(1));
        self.e.op("nza", top);
    }
}

fn n_pos(e: Option<&Expr>) -> crate::diag::Pos {
    e.map(|e| e.pos).unwrap_or_default()
}
