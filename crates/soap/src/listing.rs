//! The host listing (`--listing`): one line per punched card with drum location, word, SOAP's
//! optimum positions and the latencies (word times lost against the optimum), then the symbol
//! table, the regions and a summary. This is an addition to SOAP II, not a SOAP II output.

use std::fmt::Write as _;

use crate::assembler::Soap;
use crate::fields::{class_of, Class, SourceCard};
use crate::optable::d_is_timed;
use crate::output::Flags;
use crate::{Assembly, CardKind, ListingEntry};

/// Word times lost by placing `addr` instead of at optimum position `p` (drum addresses only).
fn latency(addr: i64, p: i64) -> Option<i64> {
    (class_of(addr) == Class::Drum).then(|| (addr - p).rem_euclid(50))
}

fn source_text(card: &SourceCard) -> String {
    card.source_columns().trim_end().to_string()
}

impl ListingEntry {
    /// Entry for a generating card.
    pub(crate) fn generating(
        soap: &Soap<'_>,
        card: &SourceCard,
        loc: i64,
        word: u64,
        flags: Flags,
        optimum: Option<(i64, Option<i64>)>,
        kind: CardKind,
    ) -> ListingEntry {
        let d = ((word / 10_000) % 10_000) as i64;
        let i = (word % 10_000) as i64;
        let (d_opt, i_opt) = match optimum {
            Some((pd, pi)) => (Some(pd), pi),
            None => (None, None),
        };
        // A numeric op (column 48 blank) is almost always a constant: its "addresses" are
        // data, so no latency is reported for it.
        let constant = card.op[0] == b' ' || flags.blank_op;
        let lat = |v: i64, p: Option<i64>, blank: bool| {
            p.filter(|_| !blank && !constant)
                .and_then(|p| latency(v, p))
        };
        let d_timed = d_is_timed((word / 100_000_000) as u8);
        ListingEntry {
            card: Some(soap.card_no),
            line: soap.line,
            kind,
            source: source_text(card),
            location: Some(loc),
            word: Some(word),
            negative: card.negative,
            x800: class_of(loc) == Class::X800 && !flags.blank_l,
            flags,
            d_optimum: d_opt,
            i_optimum: i_opt,
            d_latency: lat(d, d_opt, flags.blank_d || !d_timed),
            i_latency: lat(i, i_opt, flags.blank_i),
        }
    }

    /// Entry for a non-generating card.
    pub(crate) fn non_generating(
        soap: &Soap<'_>,
        card: &SourceCard,
        kind: CardKind,
    ) -> ListingEntry {
        ListingEntry {
            card: Some(soap.card_no),
            line: soap.line,
            kind,
            source: source_text(card),
            location: None,
            word: None,
            negative: card.negative,
            x800: false,
            flags: Flags::default(),
            d_optimum: None,
            i_optimum: None,
            d_latency: None,
            i_latency: None,
        }
    }

    /// Entry for an availability card of position `p`.
    pub(crate) fn availability(soap: &Soap<'_>, p: usize) -> ListingEntry {
        let free = (0..4)
            .map(|g| soap.tables.word(4 * p + g))
            .map(|w| format!("{w:010}").bytes().filter(|&b| b != b'0').count());
        ListingEntry {
            card: None,
            line: 0,
            kind: CardKind::Availability,
            source: format!(
                "availability of position {p:02}: {} free",
                free.sum::<usize>()
            ),
            location: None,
            word: None,
            negative: false,
            x800: false,
            flags: Flags::default(),
            d_optimum: None,
            i_optimum: None,
            d_latency: None,
            i_latency: None,
        }
    }
}

fn opt(v: Option<i64>, width: usize) -> String {
    match v {
        Some(v) => format!("{v:>width$}"),
        None => format!("{:>width$}", ""),
    }
}

fn entry_line(out: &mut String, e: &ListingEntry) {
    let card = e
        .card
        .map(|c| format!("{c:04}"))
        .unwrap_or_else(|| "    ".into());
    let (loc, word) = match (e.location, e.word) {
        (Some(l), Some(w)) if !e.flags.blank_l => (
            format!("{l:04}"),
            format!(
                "{}{:02} {:04} {:04}",
                if e.negative { '-' } else { ' ' },
                w / 100_000_000,
                (w / 10_000) % 10_000,
                w % 10_000
            ),
        ),
        (Some(_), Some(w)) => (
            "----".into(),
            format!(
                "{}{:02} {:04} {:04}",
                if e.negative { '-' } else { ' ' },
                w / 100_000_000,
                (w / 10_000) % 10_000,
                w % 10_000
            ),
        ),
        _ => ("    ".into(), format!("{:13}", "")),
    };
    let msg = e.flags.message().unwrap_or("");
    let _ = writeln!(
        out,
        "{card} {:>5}  {loc} {word}  {} {} {} {}  {:<32} {msg}",
        if e.line > 0 {
            e.line.to_string()
        } else {
            String::new()
        },
        opt(e.d_optimum, 2),
        opt(e.d_latency, 2),
        opt(e.i_optimum, 2),
        opt(e.i_latency, 2),
        e.source,
    );
}

/// Renders the listing.
pub fn render(a: &Assembly) -> String {
    let mut out = String::new();
    out.push_str("SOAP II assembly listing (host)");
    if !a.file.is_empty() {
        let _ = write!(out, " of {}", a.file);
    }
    out.push('\n');
    out.push_str(
        "DOPT/IOPT: optimum positions (0-49) SOAP aimed at; DLAT/ILAT: word times lost\n\n",
    );
    out.push_str("CARD  LINE  LOC   WORD          DOPT DLAT IOPT ILAT  SOURCE (cols 41-72)\n");
    for e in &a.listing {
        entry_line(&mut out, e);
    }
    let _ = writeln!(out, "\nSYMBOLS ({})", a.symbols.len());
    let mut syms: Vec<_> = a.symbols.iter().collect();
    syms.sort_by(|x, y| x.name.cmp(&y.name));
    for s in syms {
        let _ = writeln!(
            out,
            "  {:<5}  {:04}  {:<8}  card {:04}{}",
            s.name,
            s.value,
            format!("{:?}", s.origin).to_lowercase(),
            s.card,
            if s.located || !matches!(s.origin, crate::Origin::Optimum) {
                ""
            } else {
                "  (not located)"
            }
        );
    }
    if !a.regions.is_empty() {
        out.push_str("\nREGIONS\n");
        for (l, o) in &a.regions {
            let _ = writeln!(out, "  {l}  origin {o:04}");
        }
    }
    summary(&mut out, a);
    out
}

fn summary(out: &mut String, a: &Assembly) {
    let words = a.listing.iter().filter(|e| e.word.is_some()).count();
    let lat: i64 = a
        .listing
        .iter()
        .map(|e| e.d_latency.unwrap_or(0) + e.i_latency.unwrap_or(0))
        .sum();
    let _ = writeln!(
        out,
        "\nSUMMARY: {} cards punched, {words} words, {lat} word times lost against the optimum",
        a.deck.len()
    );
    if let Some(h) = &a.halt {
        let _ = writeln!(
            out,
            "HALT at card {:04} (line {}): {}",
            h.card,
            h.line,
            h.kind.message()
        );
    }
    for d in &a.diagnostics {
        let _ = writeln!(out, "{d}");
    }
}
