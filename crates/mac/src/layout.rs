//! The back end's data layout and deck framing: the header cards (reservations, regions,
//! library EQUs), the constant and Gill-accumulator words, and the SOAP symbol budget.
//!
//! The data block ends at 0999, just below the library (1000–1999): region `x` (padding, arrays,
//! INTEGRATE vectors) first, then `t` (scratch and permanent words), then `k` (constants). One
//! `reg x` card spans and reserves the whole block.

use crate::diag::{Pos, Sink};
use crate::gen::{Output, SOAP_SYMBOL_LIMIT};
use crate::names::Names;
use crate::runtime::{Routine, ARG2, ARG2_SYMBOL, LIB_FIRST, LIB_LAST, PROGRAM_ENTRY};
use crate::soap::{Addr, Card, Ins};
use crate::word::Word;

pub fn data_cards(names: &Names, consts: &[Word]) -> Vec<Card> {
    let mut cards = vec![Card::Comment("constants".into())];
    for (k, w) in consts.iter().enumerate() {
        cards.push(word_card(Addr::Const(k), *w, ""));
    }
    let mut blocks: Vec<_> = names.gill.values().collect();
    blocks.sort_by_key(|g| g.q);
    if !blocks.is_empty() {
        cards.push(Card::Comment("gill accumulators q".into()));
    }
    for g in blocks {
        for (k, v) in g.vars.iter().enumerate() {
            let remark = format!("q {}", v.to_ascii_lowercase());
            cards.push(word_card(Addr::X(g.q + k as i64), Word::ZERO, &remark));
        }
    }
    cards
}

fn word_card(loc: Addr, w: Word, remark: &str) -> Card {
    let (op, d, i) = w.fields();
    Card::Ins(Ins {
        loc,
        op: format!(" {op:02}"),
        d: Addr::Abs(d as u16),
        dtag: None,
        i: Addr::Abs(i as u16),
        negative: w.negative,
        remark: remark.to_string(),
        card: 0,
    })
}

fn pseudo(op: &'static str, d: String, i: String, remark: &str) -> Card {
    Card::Pseudo {
        op,
        d,
        i,
        remark: remark.to_string(),
    }
}

pub fn header(
    file: &str,
    first: usize,
    nx: usize,
    nt: usize,
    nk: usize,
    code: &[Card],
) -> Vec<Card> {
    let mut c = vec![
        Card::Comment(format!("mac program {file}")),
        pseudo(
            "blr",
            format!(" {LIB_FIRST:04}"),
            format!(" {LIB_LAST:04}"),
            "library",
        ),
        pseudo(
            "blr",
            format!(" {PROGRAM_ENTRY:04}"),
            format!(" {PROGRAM_ENTRY:04}"),
            "entry",
        ),
    ];
    let last = LIB_FIRST as usize - 1;
    if nx + nt + nk > 0 {
        // Region x spans the whole data block so one REG reserves it.
        c.push(pseudo(
            "reg",
            format!("x{first:04}"),
            format!(" {last:04}"),
            "data",
        ));
    }
    if nt > 0 {
        let t = first + nx;
        c.push(pseudo(
            "reg",
            format!("t{t:04}"),
            format!(" {t:04}"),
            "temps",
        ));
    }
    if nk > 0 {
        let k = first + nx + nt;
        c.push(pseudo(
            "reg",
            format!("k{k:04}"),
            format!(" {k:04}"),
            "constants",
        ));
    }
    let used = used_library(code);
    for r in Routine::ALL {
        if used.contains(&r.symbol().to_string()) {
            let remark = format!("{r:?}").to_lowercase();
            c.push(pseudo(
                "equ",
                r.symbol().into(),
                format!(" {:04}", r.entry()),
                &remark,
            ));
        }
    }
    if used.contains(&ARG2_SYMBOL.to_string()) {
        c.push(pseudo(
            "equ",
            ARG2_SYMBOL.into(),
            format!(" {ARG2:04}"),
            "arg 2",
        ));
    }
    c
}

fn used_library(code: &[Card]) -> Vec<String> {
    let mut out = Vec::new();
    for card in code {
        if let Card::Ins(ins) = card {
            for a in [&ins.d, &ins.i] {
                if let Addr::Sym(s) = a {
                    if s.starts_with('0') && !out.contains(s) {
                        out.push(s.clone());
                    }
                }
            }
        }
    }
    out
}

/// Count the distinct SOAP symbols of the deck and report if SOAP II cannot hold them.
pub fn check_symbols(out: &Output, sink: &mut Sink) {
    let n = symbols(&out.cards).len();
    if n > SOAP_SYMBOL_LIMIT {
        sink.error(
            Pos::new(1, 1),
            format!("the program needs {n} SOAP symbols; one SOAP II assembly holds {SOAP_SYMBOL_LIMIT} (use fewer statement numbers, variables or IF statements)"),
        );
    }
}

/// The distinct symbols a deck uses.
pub fn symbols(cards: &[Card]) -> std::collections::BTreeSet<String> {
    let mut set = std::collections::BTreeSet::new();
    for card in cards {
        match card {
            Card::Ins(ins) => {
                for a in [&ins.loc, &ins.d, &ins.i] {
                    if let Addr::Sym(s) = a {
                        set.insert(s.clone());
                    }
                }
            }
            Card::Pseudo { op: "equ", d, .. } => {
                set.insert(d.trim().to_string());
            }
            _ => {}
        }
    }
    set
}
