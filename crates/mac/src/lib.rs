//! # mac — a MAC-like algebraic language for the IBM 650
//!
//! In the spirit of MAC (Laning, Hankins and Werner, MIT Instrumentation Laboratory, 1957):
//! source on cards in the three-line E/M/S notation or in one-line form, floating-point and
//! integer variables, arrays, the usual operators, the elementary functions, READ/PUNCH, and an
//! INTEGRATE block that advances a system of ODEs by Gill's Runge–Kutta method. The compiler
//! emits SOAP II symbolic cards; the project's SOAP assembler turns them into a load deck.
//! The language reference is `docs/mac.md`.
//!
//! Passes: [`card`] (cards, E/M/S merge) → [`lexer`] → [`parser`] (statements, Pratt
//! expressions, block structure) → [`names`] (declarations, labels, layout) → [`gen`] with
//! [`expr`] and [`gill`] (checks and code) → [`soap`] card images.

pub mod ast;
pub mod card;
pub mod diag;
pub mod emit;
pub mod expr;
pub mod gen;
pub mod gill;
pub mod layout;
pub mod lexer;
pub mod names;
pub mod parser;
pub mod runtime;
pub mod soap;
pub mod word;

pub use diag::{Diagnostic, Pos};

/// A compiled program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Compiled {
    /// The SOAP II source: card images, one per line, LF-terminated.
    pub soap: String,
    /// A listing: each source statement followed by the SOAP cards compiled from it.
    pub listing: String,
    /// Where to start the loaded program ([`runtime::PROGRAM_ENTRY`]).
    pub entry: u16,
    /// First drum word of the program's data block (data ends at 0999, below the library).
    pub data_first: u16,
    /// Number of distinct SOAP symbols used (SOAP II holds 400).
    pub symbols: usize,
    /// For each line of [`Compiled::soap`], the source card (1-based line of the MAC source)
    /// whose statement it was compiled from; 0 for the header, the stop and the constants.
    pub soap_cards: Vec<usize>,
}

/// Parse a source into its block structure (for tests and tools); diagnostics on error.
pub fn parse(source: &str, file_name: &str) -> Result<Vec<ast::Node>, Vec<Diagnostic>> {
    let mut sink = diag::Sink::new(file_name);
    let lines = card::logical_lines(source, &mut sink);
    let stmts = parser::parse_lines(&lines, &mut sink);
    let nodes = parser::structure(stmts, &mut sink);
    if sink.has_errors() {
        Err(sink.finish())
    } else {
        Ok(nodes)
    }
}

/// Compile MAC source text to SOAP II source.
///
/// ```
/// let c = mac::compile("      Y = X**2 + 1\n", "t.mac").unwrap();
/// assert!(c.soap.lines().any(|l| l.ends_with("fmpx")));
/// let e = mac::compile("      Y = X +\n", "t.mac").unwrap_err();
/// assert_eq!(e[0].to_string(), "t.mac:1:14: error: expected an operand, found end of card");
/// ```
pub fn compile(source: &str, file_name: &str) -> Result<Compiled, Vec<Diagnostic>> {
    let mut sink = diag::Sink::new(file_name);
    let lines = card::logical_lines(source, &mut sink);
    let stmts = parser::parse_lines(&lines, &mut sink);
    let nodes = parser::structure(stmts, &mut sink);
    let names = names::Names::collect(&nodes, &mut sink);
    let mut g = gen::Gen::new(&names, &mut sink);
    g.program(&nodes);
    let out = g.finish(file_name);
    if sink.has_errors() {
        return Err(sink.finish());
    }
    let images: Vec<String> = out
        .cards
        .iter()
        .map(|c| soap::image(c, out.regions))
        .collect();
    let mut soap_text = images.join("\n");
    soap_text.push('\n');
    Ok(Compiled {
        listing: listing(source, &out, &images),
        soap: soap_text,
        entry: runtime::PROGRAM_ENTRY,
        data_first: out.data_first,
        symbols: layout::symbols(&out.cards).len(),
        soap_cards: out
            .cards
            .iter()
            .map(|c| match c {
                soap::Card::Ins(ins) => ins.card,
                _ => 0,
            })
            .collect(),
    })
}

/// The listing with each SOAP card's drum location (as the assembler placed it) and, under
/// each statement, the drum addresses of its code: `locations[k]` is the location of line k + 1
/// of [`Compiled::soap`] (None for a card that loads no word).
pub fn listing_with_addresses(source: &str, c: &Compiled, locations: &[Option<u16>]) -> String {
    let mut by_card: std::collections::BTreeMap<usize, Vec<(&str, Option<u16>)>> =
        Default::default();
    let mut other = Vec::new();
    for (k, img) in c.soap.lines().enumerate() {
        let loc = locations.get(k).copied().flatten();
        let text = img.get(40..).unwrap_or("");
        match c.soap_cards.get(k).copied().unwrap_or(0) {
            0 => other.push((text, loc)),
            card => by_card.entry(card).or_default().push((text, loc)),
        }
    }
    let card_line = |(text, loc): &(&str, Option<u16>)| match loc {
        Some(a) => format!("    {a:04}  {text}\n"),
        None => format!("          {text}\n"),
    };
    let mut s = String::new();
    for (k, line) in source.lines().enumerate() {
        s += &format!("{:4}  {}\n", k + 1, line.trim_end());
        let cards = by_card.get(&(k + 1));
        let mut addrs: Vec<u16> = cards
            .into_iter()
            .flatten()
            .filter_map(|(_, l)| *l)
            .collect();
        if !addrs.is_empty() {
            addrs.sort_unstable();
            s += &format!("          drum {}\n", ranges(&addrs));
        }
        for card in cards.into_iter().flatten() {
            s += &card_line(card);
        }
    }
    s += "\n      header, stop, constants:\n";
    for card in &other {
        s += &card_line(card);
    }
    s
}

/// Sorted addresses as runs: `0003-0005 0012`.
fn ranges(addrs: &[u16]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < addrs.len() {
        let mut j = i;
        while j + 1 < addrs.len() && addrs[j + 1] == addrs[j] + 1 {
            j += 1;
        }
        out.push(if j == i {
            format!("{:04}", addrs[i])
        } else {
            format!("{:04}-{:04}", addrs[i], addrs[j])
        });
        i = j + 1;
    }
    out.join(" ")
}

/// Source cards interleaved with the SOAP cards compiled from them.
fn listing(source: &str, out: &gen::Output, images: &[String]) -> String {
    let mut by_card: std::collections::BTreeMap<usize, Vec<&str>> = Default::default();
    let mut other = Vec::new();
    for (c, img) in out.cards.iter().zip(images) {
        match c {
            soap::Card::Ins(ins) if ins.card > 0 => {
                by_card.entry(ins.card).or_default().push(&img[40..])
            }
            _ => other.push(&img[40..]),
        }
    }
    let mut s = String::new();
    for (k, line) in source.lines().enumerate() {
        s += &format!("{:4}  {}\n", k + 1, line.trim_end());
        for img in by_card.get(&(k + 1)).into_iter().flatten() {
            s += &format!("          {img}\n");
        }
    }
    s += "\n      header, stop, constants:\n";
    for img in other {
        s += &format!("          {img}\n");
    }
    s
}
