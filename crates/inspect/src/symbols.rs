//! Names and source cards of drum addresses, for traces, stops and the console.
//!
//! Built from what assembled the program: a host SOAP assembly ([`Symbols::from_assembly`]:
//! every located symbol, and each loaded word's source line), a MAC compilation
//! ([`Symbols::from_mac`]: each instruction's MAC card and statement), or a listing file
//! ([`Symbols::from_listing`]): the host listing that `ibm650 soap --listing` writes, or the 407
//! listing SOAP II itself prints (`print.txt`, as the kit's jobs write it), whose line numbers
//! are then the listing's own.

use std::collections::HashMap;
use std::fmt;

/// Where a word came from: a source file, its line, and the text of the card or statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Source {
    /// The file (as it was named to the assembler or compiler).
    pub file: String,
    /// 1-based line (card) in it.
    pub line: usize,
    /// The card's text (SOAP columns 41–72, or the MAC statement), trimmed.
    pub text: String,
}

impl fmt::Display for Source {
    /// `trajectory.mac:57`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.file, self.line)
    }
}

/// A listing file that is neither kind [`Symbols::from_listing`] reads.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}: not a SOAP listing (neither the host listing of `ibm650 soap --listing` nor SOAP II's 407 listing print.txt)")]
pub struct SymbolsError {
    /// The file.
    pub file: String,
}

/// Address → symbol name, address → source.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Symbols {
    names: HashMap<u16, String>,
    by_name: HashMap<String, u16>,
    source: HashMap<u16, Source>,
}

impl Symbols {
    /// No symbols.
    pub fn new() -> Symbols {
        Symbols::default()
    }

    /// True when nothing is known.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty() && self.source.is_empty()
    }

    /// Number of named addresses.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Give `addr` a name (the first name given wins for the address; every name is looked up).
    pub fn name_address(&mut self, addr: u16, name: &str) {
        let name = name.trim().to_string();
        if name.is_empty() {
            return;
        }
        self.by_name
            .entry(name.to_ascii_lowercase())
            .or_insert(addr);
        self.names.entry(addr).or_insert(name);
    }

    /// Record where the word at `addr` came from (the first source given wins).
    pub fn set_source(&mut self, addr: u16, source: Source) {
        self.source.entry(addr).or_insert(source);
    }

    /// Add everything `other` knows that this does not.
    pub fn merge(&mut self, other: &Symbols) {
        for (a, n) in &other.names {
            self.name_address(*a, n);
        }
        for (a, s) in &other.source {
            self.set_source(*a, s.clone());
        }
    }

    /// The names only (no source cards): for code whose source lines are not a file a user
    /// has (the generated runtime-library source).
    pub fn names_only(&self) -> Symbols {
        Symbols {
            names: self.names.clone(),
            by_name: self.by_name.clone(),
            source: HashMap::new(),
        }
    }

    /// The name of an address.
    pub fn name(&self, addr: u16) -> Option<&str> {
        self.names.get(&addr).map(String::as_str)
    }

    /// The address of a name (case-insensitive).
    pub fn lookup(&self, name: &str) -> Option<u16> {
        self.by_name.get(&name.trim().to_ascii_lowercase()).copied()
    }

    /// Where the word at `addr` came from.
    pub fn source(&self, addr: u16) -> Option<&Source> {
        self.source.get(&addr)
    }

    /// `1000 (start)`, or `1000`.
    pub fn addr_text(&self, addr: u16) -> String {
        match self.name(addr) {
            Some(n) => format!("{addr:04} ({n})"),
            None => format!("{addr:04}"),
        }
    }

    /// From a host SOAP assembly: the located symbols, and each loaded word's source line in
    /// the assembly's file.
    pub fn from_assembly(asm: &soap::Assembly) -> Symbols {
        Symbols::from_assembly_with(asm, |e| {
            Some(Source {
                file: if asm.file.is_empty() {
                    "<soap>".into()
                } else {
                    asm.file.clone()
                },
                line: e.line,
                text: e.source.trim().to_string(),
            })
        })
    }

    fn from_assembly_with(
        asm: &soap::Assembly,
        source_of: impl Fn(&soap::ListingEntry) -> Option<Source>,
    ) -> Symbols {
        let mut s = Symbols::new();
        let mut syms: Vec<&soap::Symbol> = asm.symbols.iter().collect();
        // names of locations first, then the others (EQU, SYN, ...)
        syms.sort_by_key(|x| !matches!(x.origin, soap::Origin::Location));
        for sym in syms {
            if let Ok(a) = u16::try_from(sym.value) {
                if a < 10_000 {
                    s.name_address(a, &sym.name);
                }
            }
        }
        for e in &asm.listing {
            let (Some(loc), Some(_)) = (e.location, e.word) else {
                continue;
            };
            if e.flags.blank_l || !(0..10_000).contains(&loc) || e.x800 {
                continue;
            }
            if let Some(src) = source_of(e) {
                s.set_source(loc as u16, src);
            }
        }
        s
    }

    /// From a MAC compilation: the assembly of its SOAP source, `soap_cards[k]` the MAC card
    /// (1-based line of `source`) of SOAP line k + 1 (0 = generated code of no statement); each
    /// instruction's source is its MAC card and statement in `file`.
    pub fn from_mac(
        asm: &soap::Assembly,
        soap_cards: &[usize],
        file: &str,
        source: &str,
    ) -> Symbols {
        let lines: Vec<&str> = source.lines().collect();
        Symbols::from_assembly_with(asm, |e| {
            let card = *soap_cards.get(e.line.checked_sub(1)?)?;
            let text = lines.get(card.checked_sub(1)?)?;
            Some(Source {
                file: file.to_string(),
                line: card,
                text: statement_text(text),
            })
        })
    }

    /// From a listing file's text: the host listing (`ibm650 soap --listing`) or SOAP II's 407
    /// listing (`print.txt`). `file` names the listing (for print.txt, the source lines are the
    /// listing's own lines).
    pub fn from_listing(text: &str, file: &str) -> Result<Symbols, SymbolsError> {
        if text.starts_with("SOAP II assembly listing (host)") {
            return Ok(host_listing(text, file));
        }
        let s = print_listing(text, file);
        if s.source.is_empty() {
            return Err(SymbolsError {
                file: file.to_string(),
            });
        }
        Ok(s)
    }
}

/// A MAC card's statement: the text after column 1 (E/M/S/C or blank), trimmed.
fn statement_text(card: &str) -> String {
    let mut chars = card.chars();
    chars.next();
    chars.as_str().trim().to_string()
}

/// A label field (5 columns): a symbol, not blank and not an absolute address.
fn label(field: &str) -> Option<&str> {
    let t = field.trim();
    (!t.is_empty() && !t.bytes().all(|b| b.is_ascii_digit())).then_some(t)
}

fn digits4(s: &str) -> Option<u16> {
    (s.len() == 4 && s.bytes().all(|b| b.is_ascii_digit()))
        .then(|| s.parse().ok())
        .flatten()
}

/// The host listing: `CARD  LINE  LOC   WORD ...  SOURCE` lines, then `SYMBOLS (n)`.
fn host_listing(text: &str, file: &str) -> Symbols {
    let first = text.lines().next().unwrap_or("");
    let src_file = first
        .split_once(" of ")
        .map_or(file.to_string(), |(_, f)| f.trim().to_string());
    let mut s = Symbols::new();
    let mut in_symbols = false;
    for l in text.lines() {
        if l.starts_with("SYMBOLS (") {
            in_symbols = true;
            continue;
        }
        if in_symbols {
            if l.trim().is_empty() {
                in_symbols = false;
                continue;
            }
            // "  NAME   VVVV  origin    card NNNN"
            let name = l.get(2..7).unwrap_or("");
            if let Some(v) = l.get(9..13).and_then(digits4) {
                s.name_address(v, name);
            }
            continue;
        }
        let (Some(line), Some(loc), Some(src)) = (
            l.get(5..10).and_then(|x| x.trim().parse::<usize>().ok()),
            l.get(12..16).and_then(digits4),
            l.get(45..),
        ) else {
            continue;
        };
        let src = src.get(..32.min(src.len())).unwrap_or(src).trim_end();
        s.set_source(
            loc,
            Source {
                file: src_file.clone(),
                line,
                text: src.trim().to_string(),
            },
        );
        if let Some(name) = src.get(2..7).and_then(label) {
            s.name_address(loc, name);
        }
    }
    s
}

/// SOAP II's 407 listing: a generating card prints its assembled location in columns 50–53.
fn print_listing(text: &str, file: &str) -> Symbols {
    let mut s = Symbols::new();
    for (k, l) in text.lines().enumerate() {
        let l = l.trim_end_matches('\r');
        let Some(loc) = l.get(49..53).and_then(digits4) else {
            continue;
        };
        if l.get(57..59).and_then(|x| x.parse::<u8>().ok()).is_none() {
            continue;
        }
        s.set_source(
            loc,
            Source {
                file: file.to_string(),
                line: k + 1,
                text: l.get(..45).unwrap_or(l).trim().to_string(),
            },
        );
        if let Some(name) = l.get(1..6).and_then(label) {
            s.name_address(loc, name);
        }
    }
    s
}
