//! Type-2 (relocatable) cards (SOAP.md §10). SOAP II relocates the location and the addresses
//! with the REL deltas; SIMH's punch wiring then punches the card as a non-generating card, so
//! only the side effects (reservations, symbols, OPREG/ORBAL) remain.

use crate::assembler::{Mode, Resolved, Soap};
use crate::fields::{classify, col, numeric, AddrField, SourceCard};
use crate::optable::{decode_op, OpField, Timing, ILLEGAL_TIMING};
use crate::output::{Echo, Flags};
use crate::{CardKind, Halt, HaltKind, Severity};

impl Soap<'_> {
    /// Processes a type-2 card.
    pub(crate) fn type2(&mut self, card: &SourceCard) -> Result<(), Halt> {
        if !self.rel_seen {
            self.diag(
                Severity::Warning,
                col::TYPE,
                "type-2 card before any REL card: SOAP II relocates with junk deltas (unsupported)"
                    .into(),
            );
        }
        let mut flags = Flags::default();
        let t = match decode_op(&card.op) {
            OpField::Machine(code) => {
                self.w = u64::from(code) * 100_000_000;
                self.timing_of(code)
            }
            OpField::Pseudo(_) | OpField::Illegal => {
                flags.blank_op = true;
                Timing::new(ILLEGAL_TIMING)
            }
            OpField::Garbage => return Err(self.halt(HaltKind::GarbageOp, col::OP)),
        };
        self.relocatable_location(card, &mut flags);
        self.address_steps(card, &t, Mode::Type2, &mut flags)?;
        let print = Echo::of(card, false).print_source();
        self.emit_non_generating(card, print, CardKind::Relocatable);
        Ok(())
    }

    /// The location of a type-2 card: fixed (column 43 non-blank) or relocated; reserved when on
    /// the drum. OPREG is not changed.
    fn relocatable_location(&mut self, card: &SourceCard, flags: &mut Flags) {
        let numeric_l = card.l[1..].iter().all(u8::is_ascii_digit);
        let n = numeric(&card.l);
        if card.l[0] != b' ' || !numeric_l {
            if n < 2000 {
                self.tables.reserve(n);
            }
            return;
        }
        if n < 2000 {
            let loc = n + self.ddiff;
            if loc >= 2000 {
                flags.blank_l = true;
            } else {
                self.tables.reserve(loc);
            }
        } else if n + self.cdiff >= 9060 {
            flags.blank_l = true;
        }
    }

    /// Resolves a D or I field of a type-2 card.
    pub(crate) fn resolve_relocatable(
        &mut self,
        field: &[u8; 5],
        column: usize,
    ) -> Result<Resolved, Halt> {
        if field[0] == b' ' {
            if field == &[b' '; 5] {
                self.diag(
                    Severity::Warning,
                    column,
                    "blank field on a type-2 card reads as 9999 (unsupported)".into(),
                );
            }
            let n = numeric(field);
            let delta = if n < 2000 { self.ddiff } else { self.cdiff };
            return Ok(Resolved::Value((n + delta).rem_euclid(10000)));
        }
        match classify(field, self.heading) {
            AddrField::Regional { letter, n } => match letter {
                b'C' => Ok(Resolved::Value((n + self.cdiff).rem_euclid(10000))),
                b'D' => Ok(Resolved::Value((n + self.ddiff).rem_euclid(10000))),
                b'F' => Ok(Resolved::Value(n)),
                _ => Err(self.halt(HaltKind::BadRelocationLetter(letter as char), column)),
            },
            _ => self.resolve(field, column),
        }
    }
}
