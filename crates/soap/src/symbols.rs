//! SOAP II's symbol table (400 entries, §5) and region table (REG, §9).

use std::collections::HashMap;

use crate::chars::word_chars;

/// Capacity of SOAP II's symbol table.
pub const CAPACITY: usize = 400;

/// How a symbol got its equivalent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Origin {
    /// Placed by the search when first met in an L field.
    Location,
    /// Placed by the optimum search when first met in a D or I field.
    Optimum,
    /// Given by EQU.
    Equ,
    /// Given by SYN.
    Syn,
    /// Given by REQ.
    Req,
}

/// One symbol.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Symbol {
    /// The symbol as five characters (upper case, heading included).
    pub name: String,
    /// Its 4-digit equivalent.
    pub value: i64,
    /// How it was (last) defined.
    pub origin: Origin,
    /// Card number where it was (last) defined.
    pub card: u32,
    /// Source line where it was (last) defined.
    pub line: usize,
    /// True once an instruction or constant has been placed at it (an L field).
    pub located: bool,
}

/// The symbol table.
#[derive(Debug, Clone, Default)]
pub struct SymbolTable {
    index: HashMap<u64, usize>,
    entries: Vec<(u64, Symbol)>,
}

impl SymbolTable {
    /// Looks a symbol up.
    pub fn get(&self, w: u64) -> Option<i64> {
        self.index.get(&w).map(|&i| self.entries[i].1.value)
    }

    /// True when a new symbol cannot be entered.
    pub fn is_full(&self) -> bool {
        self.entries.len() >= CAPACITY
    }

    /// Enters or redefines a symbol (the caller checks capacity first).
    pub fn define(&mut self, w: u64, value: i64, origin: Origin, card: u32, line: usize) {
        let sym = Symbol {
            name: String::from_utf8_lossy(&word_chars(w)).into_owned(),
            value: value.rem_euclid(10000),
            origin,
            card,
            line,
            located: origin == Origin::Location,
        };
        match self.index.get(&w) {
            Some(&i) => {
                let located = self.entries[i].1.located;
                self.entries[i].1 = Symbol {
                    located: located || sym.located,
                    ..sym
                };
            }
            None => {
                self.index.insert(w, self.entries.len());
                self.entries.push((w, sym));
            }
        }
    }

    /// Notes that an instruction was located at a defined symbol.
    pub fn mark_located(&mut self, w: u64) {
        if let Some(&i) = self.index.get(&w) {
            self.entries[i].1.located = true;
        }
    }

    /// All symbols in the order they were entered.
    pub fn symbols(&self) -> impl Iterator<Item = &Symbol> {
        self.entries.iter().map(|(_, s)| s)
    }

    /// Empties the table (BOP).
    pub fn clear(&mut self) {
        self.index.clear();
        self.entries.clear();
    }
}

/// Region origins, by letter.
#[derive(Debug, Clone, Default)]
pub struct Regions {
    origin: [Option<i64>; 26],
}

impl Regions {
    /// The origin of a region letter (upper case).
    pub fn origin(&self, letter: u8) -> Option<i64> {
        self.origin
            .get(usize::from(letter.wrapping_sub(b'A')))
            .copied()
            .flatten()
    }

    /// Defines a region.
    pub fn set(&mut self, letter: u8, origin: i64) {
        if let Some(slot) = self.origin.get_mut(usize::from(letter.wrapping_sub(b'A'))) {
            *slot = Some(origin);
        }
    }

    /// Forgets all regions (BOP).
    pub fn clear(&mut self) {
        self.origin = [None; 26];
    }

    /// Defined regions as (letter, origin).
    pub fn defined(&self) -> Vec<(char, i64)> {
        (0..26u8)
            .filter_map(|i| self.origin[i as usize].map(|o| ((b'A' + i) as char, o)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn define_redefine_and_capacity() {
        let mut t = SymbolTable::default();
        t.define(6100000000, 3, Origin::Optimum, 1, 1);
        assert_eq!(t.get(6100000000), Some(3));
        t.define(6100000000, 20, Origin::Equ, 2, 2);
        assert_eq!(t.get(6100000000), Some(20));
        assert_eq!(t.symbols().count(), 1);
        for i in 1..CAPACITY as u64 {
            t.define(i, 0, Origin::Equ, 3, 3);
        }
        assert!(t.is_full());
        assert_eq!(t.symbols().next().unwrap().name, "A    ");
    }

    #[test]
    fn regions() {
        let mut r = Regions::default();
        assert_eq!(r.origin(b'P'), None);
        r.set(b'P', 27);
        assert_eq!(r.origin(b'P'), Some(27));
        assert_eq!(r.defined(), vec![('P', 27)]);
        r.clear();
        assert_eq!(r.origin(b'P'), None);
    }
}
