//! SOAP II's pseudo-operations on type-0 cards (SOAP.md §9): ALF, BLA, BLR, BOP, EQU, HED, PAT,
//! RBR, REG, REL, REQ, SYN.

use crate::assembler::{Resolved, Soap};
use crate::chars::alpha_word;
use crate::fields::{classify, col, is_letter, numeric, symbol_word, AddrField, SourceCard};
use crate::optable::Pseudo;
use crate::output::{self, Echo, Flags};
use crate::symbols::Origin;
use crate::{CardKind, Halt, HaltKind, ListingEntry, Severity};

impl Soap<'_> {
    /// Executes a pseudo-op card.
    pub(crate) fn pseudo(&mut self, card: &SourceCard, p: Pseudo) -> Result<(), Halt> {
        match p {
            Pseudo::Alf => return self.alf(card),
            Pseudo::Bop => {
                self.initialise();
                self.frees_words = true;
            }
            Pseudo::Blr => self.block(card, 0, 0, p)?,
            Pseudo::Bla => {
                self.drum_full = false;
                let (d, i) = (numeric(&card.d), numeric(&card.i));
                if i >= d {
                    self.freed
                        .extend(crate::avail::Tables::walk_addresses(d, i - d));
                }
                self.block(card, 0, 1, p)?;
            }
            Pseudo::Rbr => self.block(card, self.ddiff, 0, p)?,
            Pseudo::Reg => {
                if is_letter(card.d[0]) {
                    self.regions.set(card.d[0], numeric(&card.d));
                }
                self.block(card, 0, 0, p)?;
            }
            Pseudo::Rel => {
                self.ddiff = if card.d == [b' '; 5] {
                    0
                } else {
                    numeric(&card.d)
                };
                self.cdiff = if card.i == [b' '; 5] {
                    0
                } else {
                    numeric(&card.i)
                };
                self.rel_seen = true;
            }
            Pseudo::Hed => {
                self.heading = (card.d[0] != b' ').then_some(card.d[0]);
            }
            Pseudo::Equ | Pseudo::Syn | Pseudo::Req => return self.equivalence(card, p),
            Pseudo::Pat => {
                self.emit_pseudo(card);
                self.punch_availability();
                // PAT builds its cards in the assembled-word register, which keeps the 7th word
                // of the last one (position 49, words 1549-1999): a following illegal op keeps
                // op 00 and, on a BLANK D/I, D 1549 / I 1999 (found by the differential test)
                self.w = 15_491_999;
                self.read_ic = 1196;
                return Ok(());
            }
        }
        self.emit_pseudo(card);
        Ok(())
    }

    /// Punches and prints a pseudo-op card (non-generating). SOAP II then reads the next card
    /// through the read instruction in the upper accumulator (IC 8003), except after PAT.
    fn emit_pseudo(&mut self, card: &SourceCard) {
        let print = Echo::of(card, false).print_source();
        self.emit_non_generating(card, print, CardKind::Pseudo);
        self.read_ic = 8003;
    }

    /// BLR, BLA, REG, RBR: set the availability of numeric D (+ offset) … numeric I.
    fn block(&mut self, card: &SourceCard, offset: i64, value: u8, p: Pseudo) -> Result<(), Halt> {
        let (d, i) = (numeric(&card.d), numeric(&card.i));
        if i < d {
            return Err(self.halt(HaltKind::EndlessLoop(p), col::I));
        }
        if (p == Pseudo::Rbr) && !self.rel_seen {
            self.diag(
                Severity::Warning,
                col::D,
                "RBR before any REL card uses SOAP II's junk drum delta (unsupported)".into(),
            );
        }
        let start = d + offset;
        if start.rem_euclid(10000) + (i - d) >= 2000 {
            self.diag(
                Severity::Warning,
                col::D,
                format!(
                    "block {:04}–{:04} reaches beyond the drum: SOAP II marks wrong words (or its timing table)",
                    start.rem_euclid(10000),
                    (start + i - d).rem_euclid(10000)
                ),
            );
        }
        self.tables.walk(start, i - d, value);
        Ok(())
    }

    /// EQU, SYN, REQ.
    fn equivalence(&mut self, card: &SourceCard, p: Pseudo) -> Result<(), Halt> {
        let value = match p {
            Pseudo::Req => Some(self.req_value(card)),
            _ => self.equ_value(card)?,
        };
        let Some(value) = value else {
            return self.bypass(card);
        };
        let w = symbol_word(&card.d, self.heading);
        if self.symbols.get(w).is_none() && self.symbols.is_full() {
            self.symbol_table_full(col::D)?;
            return self.bypass(card);
        }
        let origin = match p {
            Pseudo::Equ => Origin::Equ,
            Pseudo::Syn => Origin::Syn,
            _ => Origin::Req,
        };
        self.symbols
            .define(w, value, origin, self.card_no, self.line);
        if p == Pseudo::Syn {
            if value >= 2000 {
                self.diag(
                    Severity::Warning,
                    col::I,
                    format!("SYN of non-drum address {value:04}: SOAP II reserves a wrong word or damages its timing table"),
                );
            }
            self.tables.reserve(value);
        }
        self.emit_pseudo(card);
        Ok(())
    }

    /// Punches and prints a bypassed EQU/SYN/REQ.
    fn bypass(&mut self, card: &SourceCard) -> Result<(), Halt> {
        let print = output::print_bypass(&Echo::of(card, false));
        self.emit_non_generating(card, print, CardKind::Bypass);
        Ok(())
    }

    /// The value of EQU/SYN's I field (None: bypass). SOAP II's symbol lookup halts (0111) on
    /// an unknown symbol when the table is full, even though EQU would not enter it.
    fn equ_value(&mut self, card: &SourceCard) -> Result<Option<i64>, Halt> {
        Ok(match classify(&card.i, self.heading) {
            AddrField::Blank => Some(9999),
            AddrField::Absolute(v) => Some(v),
            AddrField::Regional { letter, n } => match self.regional(letter, n, col::I) {
                Resolved::Value(v) => Some(v),
                _ => {
                    self.diag(
                        Severity::Error,
                        col::I,
                        "value is a bad regional address: card bypassed (BYPASS)".into(),
                    );
                    None
                }
            },
            AddrField::Symbol(w) => {
                let v = self.symbols.get(w);
                if v.is_none() && self.symbols.is_full() {
                    self.symbol_table_full(col::I)?;
                    return Ok(None);
                }
                if v.is_none() {
                    self.diag(
                        Severity::Error,
                        col::I,
                        format!(
                            "undefined symbol {} as value: card bypassed (BYPASS)",
                            String::from_utf8_lossy(&card.i).trim()
                        ),
                    );
                }
                v
            }
        })
    }

    /// REQ's value: numeric I + the drum or core delta.
    fn req_value(&mut self, card: &SourceCard) -> i64 {
        if !self.rel_seen {
            self.diag(
                Severity::Warning,
                col::I,
                "REQ before any REL card uses SOAP II's junk deltas (unsupported)".into(),
            );
        }
        let n = numeric(&card.i);
        (n + if n < 2000 { self.ddiff } else { self.cdiff }).rem_euclid(10000)
    }

    /// ALF: an alphabetic constant at a location.
    fn alf(&mut self, card: &SourceCard) -> Result<(), Halt> {
        let (loc, blank_l, x800) = self.location_of(card)?;
        self.w = alpha_word(&card.d);
        let flags = Flags {
            blank_l,
            ..Flags::default()
        };
        let echo = Echo::of(card, card.i == [b' '; 5]);
        self.emit_generating(card, &echo, loc, x800, flags, None, CardKind::Alf);
        Ok(())
    }

    /// PAT: the 50 availability cards.
    fn punch_availability(&mut self) {
        for p in 0..50 {
            let words = [0, 1, 2, 3].map(|g| self.tables.word(4 * p + g));
            let (punch, print) = output::availability_card(p, words);
            self.out.deck.push(punch);
            self.out.print.push(print);
            self.out.listing.push(ListingEntry::availability(self, p));
        }
    }
}
