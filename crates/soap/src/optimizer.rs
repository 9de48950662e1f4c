//! The host's "better" placement (`Optimizer::Better`), an addition to SOAP II.
//!
//! SOAP II places a symbol when it first meets it, at the optimum of that first reference; every
//! later reference has to live with it. Here the deck is first assembled exactly as SOAP II does;
//! then each symbol is moved ("pinned") to the free drum position that minimises the word times
//! lost over *all* its references, and the deck is assembled again with those symbols placed in
//! advance (their words reserved at the start; everything else follows SOAP II's rules). A new
//! placement is kept only if the total lost word times ([`Assembly::lost_word_times`]) drop, so the
//! result is never worse than SOAP II by that measure. Words freed by BLA are never used for
//! pins; decks that re-initialise or reload availability (BOP, availability cards) or make SOAP
//! halt are left as SOAP II places them.

use std::collections::{HashMap, HashSet};

use crate::assembler::Soap;
use crate::chars::alpha_word;
use crate::fields::{class_of, Class};
use crate::{Assembly, Diagnostic, Optimizer, Options, Origin, Severity};

/// Rounds of "move every symbol at once".
const ROUNDS: usize = 6;
/// Single-symbol trials after the rounds stop improving.
const SINGLE_TRIALS: usize = 40;

/// One assembly with the optimizer's bookkeeping.
struct Run {
    asm: Assembly,
    refs: Vec<(u64, i64)>,
    free: Vec<bool>,
    cost: i64,
}

fn run(source: &str, opts: &Options, pins: &HashMap<u64, i64>) -> (Run, bool) {
    let mut soap = Soap::new(opts);
    soap.pins = pins.clone();
    let (asm, refs, free, frees) = soap.run_detailed(source);
    let cost = asm.lost_word_times();
    (
        Run {
            asm,
            refs,
            free,
            cost,
        },
        frees,
    )
}

/// Assembles with the better placement.
pub fn assemble_better(source: &str, opts: &Options) -> Assembly {
    let soap_opts = Options {
        optimizer: Optimizer::Soap,
        ..opts.clone()
    };
    let (first, frees) = run(source, &soap_opts, &HashMap::new());
    let soap_cost = first.cost;
    if frees || first.asm.halt.is_some() {
        return with_note(
            first.asm,
            opts,
            "optimizer: deck re-initialises or reloads availability (BOP, availability cards) or halts: SOAP II placement kept".into(),
        );
    }
    let mut best = first;
    let mut pins: HashMap<u64, i64> = HashMap::new();
    for _ in 0..ROUNDS {
        let proposal = propose(&best, &pins, None);
        if proposal == pins {
            break;
        }
        let (cand, _) = run(source, &soap_opts, &proposal);
        if !acceptable(&cand, &best) {
            break;
        }
        best = cand;
        pins = proposal;
    }
    for w in ranked_symbols(&best, &pins).into_iter().take(SINGLE_TRIALS) {
        let proposal = propose(&best, &pins, Some(w));
        if proposal == pins {
            continue;
        }
        let (cand, _) = run(source, &soap_opts, &proposal);
        if acceptable(&cand, &best) {
            best = cand;
            pins = proposal;
        }
    }
    let msg = format!(
        "optimizer: {} word times lost against the optimum (SOAP II placement: {soap_cost}); {} symbols placed in advance",
        best.cost,
        pins.len()
    );
    with_note(best.asm, opts, msg)
}

/// A candidate is kept only if it assembles as cleanly (no halt, no more continued stops) and
/// loses fewer word times.
fn acceptable(cand: &Run, best: &Run) -> bool {
    cand.asm.halt.is_none() && cand.asm.stops.len() <= best.asm.stops.len() && cand.cost < best.cost
}

fn with_note(mut asm: Assembly, opts: &Options, message: String) -> Assembly {
    asm.diagnostics.push(Diagnostic {
        severity: Severity::Note,
        file: opts.file_name.clone(),
        line: 0,
        card: 0,
        column: 0,
        message,
    });
    asm
}

/// Total word times lost by a symbol at position `pos` over references aiming at `ps`.
fn cost_at(pos: i64, ps: &[i64]) -> i64 {
    ps.iter().map(|&p| (pos - p).rem_euclid(50)).sum()
}

/// References grouped by symbol.
fn grouped(refs: &[(u64, i64)]) -> HashMap<u64, Vec<i64>> {
    let mut g: HashMap<u64, Vec<i64>> = HashMap::new();
    for &(w, p) in refs {
        g.entry(w).or_default().push(p);
    }
    g
}

/// Symbols that may move: placed by SOAP (not EQU/SYN/REQ) on the drum, with their word.
fn movable(best: &Run) -> Vec<(u64, i64)> {
    best.asm
        .symbols
        .iter()
        .filter(|s| matches!(s.origin, Origin::Optimum | Origin::Location))
        .filter(|s| class_of(s.value) == Class::Drum)
        .map(|s| (alpha_word(s.name.as_bytes()), s.value))
        .collect()
}

/// Symbols ordered by the word times they lose now (largest first).
fn ranked_symbols(best: &Run, _pins: &HashMap<u64, i64>) -> Vec<u64> {
    let g = grouped(&best.refs);
    let mut v: Vec<(i64, u64)> = movable(best)
        .into_iter()
        .filter_map(|(w, a)| g.get(&w).map(|ps| (cost_at(a % 50, ps), w)))
        .filter(|&(c, _)| c > 0)
        .collect();
    v.sort_by(|x, y| y.0.cmp(&x.0).then(x.1.cmp(&y.1)));
    v.into_iter().map(|(_, w)| w).collect()
}

/// Words nothing in the program touches: free at the end and never a location, D or I.
fn spare_words(best: &Run) -> Vec<Vec<i64>> {
    let mut used: HashSet<i64> = HashSet::new();
    for e in &best.asm.listing {
        if let (Some(l), Some(w)) = (e.location, e.word) {
            used.insert(l);
            used.insert(((w / 10_000) % 10_000) as i64);
            used.insert((w % 10_000) as i64);
        }
    }
    let mut by_pos = vec![Vec::new(); 50];
    for a in 0..2000i64 {
        if best.free[a as usize] && !used.contains(&a) {
            by_pos[(a % 50) as usize].push(a);
        }
    }
    by_pos
}

/// New pins: every movable symbol (or only `only`) moved to its best position if that loses
/// fewer word times than where it is.
fn propose(best: &Run, pins: &HashMap<u64, i64>, only: Option<u64>) -> HashMap<u64, i64> {
    let g = grouped(&best.refs);
    let mut spare = spare_words(best);
    let mut out = pins.clone();
    for (w, a) in movable(best) {
        if only.is_some_and(|o| o != w) {
            continue;
        }
        let Some(ps) = g.get(&w) else { continue };
        let here = cost_at(a % 50, ps);
        let target = (0..50i64)
            .filter(|&p| !spare[p as usize].is_empty())
            .min_by_key(|&p| (cost_at(p, ps), p));
        if let Some(p) = target {
            if cost_at(p, ps) < here {
                let word = spare[p as usize].remove(0);
                out.insert(w, word);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cost_is_sum_of_forward_distances() {
        assert_eq!(cost_at(10, &[10, 8, 12]), 2 + 48);
        assert_eq!(cost_at(0, &[49]), 1);
    }
}
