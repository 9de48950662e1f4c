//! The emitter: instruction streams, labels, the "previous instruction's I" rule for GO TO,
//! the library-call linkage, and the SOAP placement rule the compiler must respect.
//!
//! SOAP II places a card with a blank location at the word its predecessor chose (ORBAL). When
//! a card's I address is given, that chain is broken (the next blank location would be the D
//! word or a stale one, SOAP.md §7.5), so [`Emitter::finish`] gives every instruction that follows a
//! card with a given I an explicit generated label.

use crate::runtime::Routine;
use crate::soap::{Addr, Card, Ins};
use std::collections::BTreeSet;

/// Which stream code goes to: the main line, or out-of-line routines (subroutines and
/// INTEGRATE bodies), which follow the main line in the deck.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    /// Main program.
    Main,
    /// Out-of-line routines.
    Routines,
}

/// Builds the instruction streams.
#[derive(Debug, Default)]
pub struct Emitter {
    main: Vec<Card>,
    routines: Vec<Card>,
    in_routines: bool,
    pending: [Option<Addr>; 2],
    next_label: usize,
    /// Source card of the statement being compiled (for the listing).
    pub card: usize,
    /// Library routines referenced.
    pub used: BTreeSet<Routine>,
    /// Whether ARG2 is referenced.
    pub uses_arg2: bool,
}

impl Emitter {
    /// Switch streams; returns the previous one.
    pub fn set_stream(&mut self, s: Stream) -> Stream {
        let old = if self.in_routines {
            Stream::Routines
        } else {
            Stream::Main
        };
        self.in_routines = s == Stream::Routines;
        old
    }

    fn pending(&mut self) -> &mut Option<Addr> {
        &mut self.pending[usize::from(self.in_routines)]
    }

    fn cards(&mut self) -> &mut Vec<Card> {
        if self.in_routines {
            &mut self.routines
        } else {
            &mut self.main
        }
    }

    /// A fresh generated label symbol (`1g`, `2g`, …).
    pub fn new_label(&mut self) -> Addr {
        self.next_label += 1;
        Addr::Sym(format!("{}g", self.next_label))
    }

    /// Attach a label to the next instruction.
    pub fn label(&mut self, l: Addr) {
        if self.pending().is_some() {
            self.emit("nop", Addr::Abs(0), None, Addr::Blank, "");
        }
        *self.pending() = Some(l);
    }

    /// Emit a comment card.
    pub fn comment(&mut self, text: &str) {
        self.cards().push(Card::Comment(text.to_string()));
    }

    /// Emit an instruction. A `rau t` right after `stu t` (t a scratch word, no label in
    /// between) is dropped: the upper accumulator already holds t and the lower is zero
    /// whenever compiled code holds a floating value.
    pub fn emit(&mut self, op: &str, d: Addr, dtag: Option<char>, i: Addr, remark: &str) {
        if op == "rau" && dtag.is_none() && i == Addr::Blank && self.pending().is_none() {
            if let Some(Card::Ins(prev)) = self.cards().last() {
                let scratch = matches!(d, Addr::Temp(_));
                if scratch
                    && prev.op == "stu"
                    && prev.d == d
                    && prev.dtag.is_none()
                    && prev.i == Addr::Blank
                {
                    return;
                }
            }
        }
        let loc = self.pending().take().unwrap_or(Addr::Blank);
        let card = self.card;
        self.cards().push(Card::Ins(Ins {
            loc,
            op: op.to_string(),
            d,
            dtag,
            i,
            negative: false,
            remark: remark.to_string(),
            card,
        }));
    }

    /// Emit `op d` with blank I.
    pub fn op(&mut self, op: &str, d: Addr) {
        self.emit(op, d, None, Addr::Blank, "");
    }

    /// Emit `op d` with an index tag on D.
    pub fn op_tagged(&mut self, op: &str, d: Addr, tag: Option<char>) {
        self.emit(op, d, tag, Addr::Blank, "");
    }

    /// Continue at `target`: sets the I address of the previous instruction when that is
    /// possible, else emits `nop 0000 target`.
    pub fn goto(&mut self, target: Addr) {
        if self.pending().is_none() {
            if let Some(Card::Ins(prev)) = self.cards().last_mut() {
                if prev.i == Addr::Blank {
                    prev.i = target;
                    return;
                }
            }
        }
        self.emit("nop", Addr::Abs(0), None, target, "");
    }

    /// Call a library routine with the LDD linkage.
    pub fn call(&mut self, r: Routine) {
        self.used.insert(r);
        let ret = self.new_label();
        let remark = format!("{:?}", r).to_lowercase();
        self.emit(
            "ldd",
            ret.clone(),
            None,
            Addr::Sym(r.symbol().into()),
            &remark,
        );
        self.label(ret);
    }

    /// Call a compiled routine (subroutine or INTEGRATE body) at `entry`.
    pub fn call_local(&mut self, entry: Addr, remark: &str) {
        let ret = self.new_label();
        self.emit("ldd", ret.clone(), None, entry, remark);
        self.label(ret);
    }

    /// Whether a label is waiting for an instruction.
    pub fn has_pending(&self) -> bool {
        self.pending[usize::from(self.in_routines)].is_some()
    }

    /// Number of generated labels so far.
    pub fn labels_made(&self) -> usize {
        self.next_label
    }

    /// The two streams, main first, with the placement rules applied: an instruction with a
    /// blank I followed by a labelled one gets that label as its I (a blank I would make SOAP
    /// choose a different word), and an instruction after one with a given I gets a label.
    pub fn finish(mut self) -> (Vec<Card>, usize) {
        let mut all = std::mem::take(&mut self.main);
        all.append(&mut self.routines);
        let idx: Vec<usize> = (0..all.len())
            .filter(|&k| matches!(all[k], Card::Ins(_)))
            .collect();
        for w in idx.windows(2) {
            let next_loc = match &all[w[1]] {
                Card::Ins(n) => n.loc.clone(),
                _ => Addr::Blank,
            };
            if let Card::Ins(prev) = &mut all[w[0]] {
                if prev.i == Addr::Blank && next_loc != Addr::Blank {
                    prev.i = next_loc;
                }
            }
        }
        let mut broken = false;
        for &k in &idx {
            let Card::Ins(ins) = &all[k] else { continue };
            let needs = broken && ins.loc == Addr::Blank;
            broken = ins.i != Addr::Blank;
            if needs {
                let l = self.new_label();
                if let Card::Ins(ins) = &mut all[k] {
                    ins.loc = l;
                }
            }
        }
        (all, self.next_label)
    }
}

impl Emitter {
    /// Emit `op d` with a tag and a remark.
    pub fn emit_tagged_remark(&mut self, op: &str, d: Addr, tag: Option<char>, remark: &str) {
        self.emit(op, d, tag, Addr::Blank, remark);
    }
}
