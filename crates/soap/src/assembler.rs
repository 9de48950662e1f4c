//! The SOAP II card loop and the assembly of one instruction (SOAP.md §7, §15): location, data
//! address and instruction address, with SOAP's registers OPREG, ORBAL, ORXEQ and ORCEQ.

use crate::avail::Tables;
use crate::chars::{split_cards, CardImage};
use crate::fields::{
    class_of, classify, col, tag_value, x800_equivalent, AddrField, Class, SourceCard,
};
use crate::optable::{decode_op, OpField, Timing, ILLEGAL_TIMING};
use crate::output::{self, Assembled, Echo, Flags};
use crate::symbols::{Origin, Regions, SymbolTable};
use crate::{Assembly, CardKind, Diagnostic, Halt, HaltKind, ListingEntry, Options, Severity};

/// SOAP's junk relocation deltas before any REL card (§1).
pub const JUNK_DDIFF: i64 = 100000975;
/// SOAP's junk relocation deltas before any REL card (§1).
pub const JUNK_CDIFF: i64 = 100001264;

/// A field after symbol and region lookup.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Resolved {
    /// Blank field.
    Blank,
    /// A value (absolute, regional or defined symbol).
    Value(i64),
    /// A symbol met for the first time.
    New(u64),
    /// Undefined region, negative regional address, or a new symbol with the table full
    /// (after the operator continued from stop 0111).
    Error,
}

/// The whole state of SOAP II between cards.
pub(crate) struct Soap<'o> {
    pub opts: &'o Options,
    /// OPREG: the timing base; between cards, the blank-location register.
    pub opreg: i64,
    /// ORBAL: the "next location" candidate, copied to OPREG at the end of a normal card.
    pub orbal: i64,
    /// ORXEQ: the last 800X equivalent.
    pub orxeq: i64,
    /// ORCEQ: the last core equivalent.
    pub orceq: i64,
    /// The assembled-word register (not cleared between cards).
    pub w: u64,
    /// The op code of the current card (for halts on damaged timing words).
    pub opcode: u8,
    /// Drum relocation delta (REL).
    pub ddiff: i64,
    /// Core relocation delta (REL).
    pub cdiff: i64,
    /// A REL card has been seen (before it the deltas are SOAP's junk words).
    pub rel_seen: bool,
    /// Availability and timing tables.
    pub tables: Tables,
    /// The symbol table.
    pub symbols: SymbolTable,
    /// Region origins.
    pub regions: Regions,
    /// HED character.
    pub heading: Option<u8>,
    /// Card number (mod 10000).
    pub card_no: u32,
    /// Source line of the current card.
    pub line: usize,
    /// What has been punched and printed so far.
    pub out: Assembly,
    /// Optimizer: symbol words placed in advance (the word is reserved at the start).
    pub pins: std::collections::HashMap<u64, i64>,
    /// Optimizer: every symbolic D/I reference as (symbol word, optimum position aimed at).
    pub refs: Vec<(u64, i64)>,
    /// Optimizer: the deck re-initialises or reloads availability (BOP, load cards), so pins are unsafe.
    pub frees_words: bool,
    /// Optimizer: drum words made available by BLA (never safe to pin).
    pub freed: Vec<i64>,
    /// Drum-full flag (set when the operator continued after stop 0222).
    pub drum_full: bool,
    /// Stop 0111 still armed (it stops once, then is disarmed until BOP).
    pub sym_stop_armed: bool,
    /// Where SOAP II's read of the next card is (the IC of SIMH's "I/O Error" when the deck is
    /// exhausted): 1950 normally; 1196 after PAT (its own read); 8003 after a comment and a
    /// non-bypassed pseudo-op (BLR, BLA, RBR, REG, REL, HED, BOP, EQU, SYN, REQ), which return
    /// through the read instruction kept in the upper accumulator (observed with SOAP II on the
    /// emulator).
    pub read_ic: u16,
}

/// Which address field.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Which {
    D,
    I,
}

/// How address fields are read: type 0 (symbolic/regional/absolute) or type 2 (relocatable).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mode {
    Type0,
    Type2,
}

/// Result of one address step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Step {
    /// The value stored in the word (None = BLANK error).
    value: Option<i64>,
    /// The equivalent used as the next base.
    equiv: i64,
}

impl Step {
    /// A failed step (BLANK D).
    const FAILED: Step = Step {
        value: None,
        equiv: 0,
    };
}

impl<'o> Soap<'o> {
    pub fn new(opts: &'o Options) -> Self {
        Soap {
            opts,
            opreg: 0,
            orbal: 0,
            orxeq: 0,
            orceq: 0,
            w: 0,
            opcode: 0,
            ddiff: JUNK_DDIFF,
            cdiff: JUNK_CDIFF,
            rel_seen: false,
            tables: Tables::default(),
            symbols: SymbolTable::default(),
            regions: Regions::default(),
            heading: None,
            card_no: 0,
            line: 0,
            out: Assembly::default(),
            pins: std::collections::HashMap::new(),
            refs: Vec::new(),
            frees_words: false,
            freed: Vec::new(),
            drum_full: false,
            sym_stop_armed: true,
            read_ic: 1950,
        }
    }

    /// Re-initialisation at entry and by BOP (§7.1).
    pub fn initialise(&mut self) {
        self.card_no = 0;
        self.heading = None;
        self.symbols.clear();
        self.tables.free_all();
        self.regions.clear();
        self.drum_full = false;
        self.sym_stop_armed = true;
    }

    /// A programmed stop: ends the assembly, or (operator continues) is recorded and SOAP goes on.
    pub fn stop(&mut self, kind: HaltKind, column: usize) -> Result<(), Halt> {
        let h = self.halt(kind, column);
        if !self.opts.continue_after_halt {
            return Err(h);
        }
        let msg = format!(
            "{} (operator pressed GO: SOAP II continues)",
            h.kind.message()
        );
        self.diag(Severity::Error, column, msg);
        self.out.stops.push(h);
        Ok(())
    }

    /// A new symbol met with 400 stored: stop 0111 (once until BOP if continued); the field is
    /// then an error.
    pub fn symbol_table_full(&mut self, column: usize) -> Result<(), Halt> {
        if self.sym_stop_armed {
            self.stop(HaltKind::SymbolTableFull, column)?;
            self.sym_stop_armed = false;
        } else {
            self.diag(
                Severity::Error,
                column,
                "symbol table full (400 symbols): field not assembled".into(),
            );
        }
        Ok(())
    }

    /// Runs SOAP over a whole source deck.
    pub fn run(self, source: &str) -> Assembly {
        self.run_detailed(source).0
    }

    /// Runs SOAP and also returns what the optimizer needs: the references, the drum words
    /// still free at the end, and whether the deck frees words.
    pub fn run_detailed(mut self, source: &str) -> (Assembly, Vec<(u64, i64)>, Vec<bool>, bool) {
        self.initialise();
        let pins: Vec<i64> = self.pins.values().copied().collect();
        for a in pins {
            self.tables.reserve(a);
        }
        let images = split_cards(source).unwrap_or_else(|e| {
            self.line = e.line;
            self.diag(
                Severity::Error,
                e.column,
                format!("SIMH cannot read this deck: {}", e.message),
            );
            Vec::new()
        });
        for image in images {
            self.line = image.line;
            if let Err(h) = self.card(&image) {
                self.diag(Severity::Error, h.column, h.kind.message());
                self.out.halt = Some(h);
                break;
            }
        }
        let mut free: Vec<bool> = (0..2000).map(|a| self.tables.is_free(a)).collect();
        for &a in &self.freed {
            free[a as usize] = false;
        }
        let refs = std::mem::take(&mut self.refs);
        let frees = self.frees_words;
        self.out.simh_end = match &self.out.halt {
            Some(h) => h.kind.simh_stop().map(str::to_string),
            None => Some(format!(
                "I/O Error, IC: {:05} ( 7019991998+   RD    1999  1998 )",
                self.read_ic
            )),
        };
        (self.finish(), refs, free, frees)
    }

    /// A word for a symbol met for the first time: its pin, or the search from `p`.
    fn place(&mut self, w: u64, p: i64, column: usize) -> Result<Option<i64>, Halt> {
        match self.pins.get(&w) {
            Some(&a) => Ok(Some(a)),
            None => self.search(p, column),
        }
    }

    /// Records a symbolic reference for the optimizer.
    fn note_ref(&mut self, field: &[u8; 5], p: i64) {
        if let AddrField::Symbol(w) = classify(field, self.heading) {
            self.refs.push((w, p));
        }
    }

    fn finish(mut self) -> Assembly {
        for s in self.symbols.symbols() {
            if !s.located && matches!(s.origin, Origin::Optimum) {
                self.out.diagnostics.push(Diagnostic {
                    severity: Severity::Note,
                    file: self.opts.file_name.clone(),
                    line: s.line,
                    card: s.card,
                    column: 0,
                    message: format!(
                        "symbol {} is never located: word {:04} is reserved but nothing is loaded there",
                        s.name.trim_end(),
                        s.value
                    ),
                });
            }
        }
        self.out.symbols = self.symbols.symbols().cloned().collect();
        self.out.regions = self.regions.defined();
        self.out
    }

    /// Records a diagnostic for the current card.
    pub fn diag(&mut self, severity: Severity, column: usize, message: String) {
        self.out.diagnostics.push(Diagnostic {
            severity,
            file: self.opts.file_name.clone(),
            line: self.line,
            card: self.card_no,
            column,
            message,
        });
    }

    /// A halt of SOAP at the current card.
    pub fn halt(&self, kind: HaltKind, column: usize) -> Halt {
        Halt {
            kind,
            card: self.card_no,
            line: self.line,
            column,
        }
    }

    /// Processes one card.
    fn card(&mut self, image: &CardImage) -> Result<(), Halt> {
        self.read_ic = 1950;
        if image.read.load_card {
            self.load_availability(image);
            return Ok(());
        }
        self.card_no = (self.card_no + 1) % 10000;
        let card = SourceCard::parse(image);
        match card.card_type {
            0 => self.type0(&card),
            1 => {
                let echo = Echo::of(&card, false);
                self.emit_non_generating(&card, echo.print_comment(), CardKind::Comment);
                self.read_ic = 8003;
                Ok(())
            }
            2 => self.type2(&card),
            t => Err(self.halt(HaltKind::BadCardType(t), col::TYPE)),
        }
    }

    /// An availability (load) card read back (§11).
    fn load_availability(&mut self, image: &CardImage) {
        self.frees_words = true;
        let words: Vec<(u64, bool)> = (1..=8).map(|n| image.word(n)).collect();
        let p = ((words[0].0 / 10_000) % 10_000) as usize;
        let is_pat = (10..=80)
            .step_by(10)
            .all(|c| matches!(image.shown(c), '?' | 'A'..='I'));
        if !is_pat {
            let col = (1..=80)
                .find(|&c| matches!(image.shown(c), 'A'..='I' | '?' | '&'))
                .unwrap_or(1);
            self.diag(
                Severity::Warning,
                col,
                format!(
                    "line {} has a 12-punch ('{}' in column {col}) and is read as an availability card: SOAP II neither assembles nor lists it, and it overwrites availability words (write source in lower case)",
                    image.line,
                    image.shown(col),
                ),
            );
        }
        if p > 49 || words.iter().skip(1).step_by(2).any(|w| w.1) {
            self.diag(
                Severity::Warning,
                3,
                "availability card with position > 49 or a negative word: SOAP II misbehaves (unsupported)".into(),
            );
        }
        for g in 0..4 {
            self.tables.set_word(4 * p + g, words[2 * g + 1].0);
        }
    }

    /// A type-0 card: pseudo-op or instruction.
    fn type0(&mut self, card: &SourceCard) -> Result<(), Halt> {
        match decode_op(&card.op) {
            OpField::Pseudo(p) => self.pseudo(card, p),
            OpField::Machine(code) => {
                self.w = u64::from(code) * 100_000_000;
                let t = self.timing_of(code);
                self.instruction(card, t, Flags::default())
            }
            OpField::Illegal => {
                let t = Timing::new(ILLEGAL_TIMING);
                self.diag_bad_op(card);
                let flags = Flags {
                    blank_op: true,
                    ..Flags::default()
                };
                self.instruction(card, t, flags)
            }
            OpField::Garbage => Err(self.halt(HaltKind::GarbageOp, col::OP)),
        }
    }

    fn diag_bad_op(&mut self, card: &SourceCard) {
        let op = String::from_utf8_lossy(&card.op).into_owned();
        let msg = if card.op == *b"   " {
            "blank operation code (BLANK OP)".to_string()
        } else {
            format!(
                "unknown operation code '{}' (BLANK OP)",
                diag::shown(op.trim())
            )
        };
        self.diag(Severity::Error, col::OP, msg);
    }

    /// The current timing word of an op (SOAP's table may have been damaged, §8.4).
    pub fn timing_of(&mut self, code: u8) -> Timing {
        self.opcode = code;
        Timing::new(self.tables.timing(code))
    }

    /// SOAP II's BD test of a damaged timing digit: "Opcode Execution Error".
    fn damaged(&self, column: usize) -> Halt {
        self.halt(HaltKind::TimingDamaged(self.opcode), column)
    }

    /// Resolves an L, D or I field of a type-0 card.
    pub fn resolve(&mut self, field: &[u8; 5], column: usize) -> Result<Resolved, Halt> {
        match classify(field, self.heading) {
            AddrField::Blank => Ok(Resolved::Blank),
            AddrField::Absolute(v) => Ok(Resolved::Value(v)),
            AddrField::Regional { letter, n } => Ok(self.regional(letter, n, column)),
            AddrField::Symbol(w) => match self.symbols.get(w) {
                Some(v) => Ok(Resolved::Value(v)),
                None if self.symbols.is_full() => {
                    self.symbol_table_full(column)?;
                    Ok(Resolved::Error)
                }
                None => Ok(Resolved::New(w)),
            },
        }
    }

    /// A regional address: origin + n − 1 (error if undefined or negative).
    pub fn regional(&mut self, letter: u8, n: i64, column: usize) -> Resolved {
        match self.regions.origin(letter) {
            None => {
                self.diag(
                    Severity::Error,
                    column,
                    format!("region {} is not defined by REG", letter as char),
                );
                Resolved::Error
            }
            Some(o) if o + n - 1 < 0 => {
                self.diag(
                    Severity::Error,
                    column,
                    format!("regional address {}{n:04} is negative", letter as char),
                );
                Resolved::Error
            }
            Some(o) => Resolved::Value((o + n - 1).rem_euclid(10000)),
        }
    }

    /// The search from position `p`: stop 0222 when the drum is packed; `None` (the field is an
    /// error) once the operator has continued from it, until BLA or BOP.
    pub fn search(&mut self, p: i64, column: usize) -> Result<Option<i64>, Halt> {
        if self.drum_full {
            return Ok(None);
        }
        let found = self.tables.find_and_reserve(p);
        if found.is_none() {
            self.stop(HaltKind::DrumPacked, column)?;
            self.drum_full = true;
        }
        Ok(found)
    }

    fn define(&mut self, w: u64, v: i64, origin: Origin) {
        self.symbols.define(w, v, origin, self.card_no, self.line);
    }

    /// The location step (§7.3); returns (location, BLANK L, 800X).
    pub(crate) fn location_of(&mut self, card: &SourceCard) -> Result<(i64, bool, bool), Halt> {
        let r = self.resolve(&card.l, col::L)?;
        let v = match r {
            Resolved::Blank => return Ok((self.opreg, self.drum_full, false)),
            Resolved::Error => return Ok((0, true, false)),
            Resolved::New(w) => {
                let Some(a) = self.place(w, 0, col::L)? else {
                    return Ok((0, true, false));
                };
                self.define(w, a, Origin::Location);
                self.opreg = a;
                return Ok((a, false, false));
            }
            Resolved::Value(v) => v,
        };
        if let AddrField::Symbol(w) = classify(&card.l, self.heading) {
            self.symbols.mark_located(w);
        }
        match class_of(v) {
            Class::Drum => {
                self.opreg = v;
                Ok((v, false, false))
            }
            Class::X800 => {
                self.opreg = self.orxeq;
                Ok((v, false, true))
            }
            Class::Core => {
                self.opreg = self.orceq;
                Ok((v, false, false))
            }
            Class::Other => {
                self.diag(
                    Severity::Error,
                    col::L,
                    format!("location {v:04} is not a drum, 800X or core address (BLANK L)"),
                );
                Ok((0, true, false))
            }
        }
    }

    /// The data-address step (§7.4) for a resolved D.
    pub(crate) fn data_step(&mut self, r: Resolved, tag: i64, p_d: i64) -> Result<Step, Halt> {
        Ok(match r {
            Resolved::Blank => match self.search(p_d, col::D)? {
                Some(a) => {
                    self.orbal = a;
                    Step {
                        value: Some(a),
                        equiv: a,
                    }
                }
                None => Step::FAILED,
            },
            Resolved::New(w) => match self.place(w, p_d, col::D)? {
                Some(a) => {
                    self.define(w, a, Origin::Optimum);
                    Step {
                        value: Some(a),
                        equiv: a,
                    }
                }
                None => Step::FAILED,
            },
            Resolved::Error => Step::FAILED,
            Resolved::Value(v) => match class_of(v) {
                Class::Drum => {
                    let d = (v + 2000 * tag).rem_euclid(10000);
                    self.orbal = d;
                    Step {
                        value: Some(d),
                        equiv: d,
                    }
                }
                Class::X800 => {
                    self.orxeq = x800_equivalent(v, p_d);
                    Step {
                        value: Some(v),
                        equiv: self.orxeq,
                    }
                }
                Class::Core => {
                    self.orceq = p_d;
                    Step {
                        value: Some((v + 200 * tag).rem_euclid(10000)),
                        equiv: p_d,
                    }
                }
                Class::Other => Step {
                    value: Some(v),
                    equiv: v,
                },
            },
        })
    }

    /// The instruction-address step (§7.5) for a resolved I; `d_blank`: the D field was blank.
    pub(crate) fn instr_step(
        &mut self,
        r: Resolved,
        tag: i64,
        p_i: Option<i64>,
        d_blank: bool,
    ) -> Result<Option<i64>, Halt> {
        let needs_p_i = matches!(r, Resolved::New(_))
            || (r == Resolved::Blank && !d_blank)
            || matches!(r, Resolved::Value(v) if matches!(class_of(v), Class::X800 | Class::Core));
        let p_i = match p_i {
            Some(p) => p,
            None if needs_p_i => return Err(self.damaged(col::I)),
            None => 0,
        };
        Ok(match r {
            Resolved::Blank if d_blank => (!self.drum_full).then_some(self.orbal),
            Resolved::Blank => {
                let a = self.search(p_i, col::I)?;
                if let Some(a) = a {
                    self.orbal = a;
                }
                a
            }
            Resolved::New(w) => {
                let a = self.place(w, p_i, col::I)?;
                if let Some(a) = a {
                    self.define(w, a, Origin::Optimum);
                }
                a
            }
            Resolved::Error => None,
            Resolved::Value(v) => Some(match class_of(v) {
                Class::Drum => (v + 2000 * tag).rem_euclid(10000),
                Class::X800 => {
                    self.orxeq = x800_equivalent(v, p_i);
                    v
                }
                Class::Core => {
                    self.orceq = p_i;
                    (v + 200 * tag).rem_euclid(10000)
                }
                Class::Other => v,
            }),
        })
    }

    /// Resolves the D or I field of a card, with its tag value (tags apply to values only).
    fn field(
        &mut self,
        card: &SourceCard,
        which: Which,
        mode: Mode,
    ) -> Result<(Resolved, i64), Halt> {
        let (f, tag, column) = match which {
            Which::D => (&card.d, card.d_tag, col::D),
            Which::I => (&card.i, card.i_tag, col::I),
        };
        let r = match mode {
            Mode::Type0 => self.resolve(f, column)?,
            Mode::Type2 => self.resolve_relocatable(f, column)?,
        };
        let t = if matches!(r, Resolved::Value(_)) {
            tag_value(tag)
        } else {
            0
        };
        Ok((r, t))
    }

    /// D and I steps shared by type-0 and type-2 cards; returns (P_D, P_I).
    pub(crate) fn address_steps(
        &mut self,
        card: &SourceCard,
        t: &Timing,
        mode: Mode,
        flags: &mut Flags,
    ) -> Result<(i64, Option<i64>), Halt> {
        let base_l = self.opreg;
        let p_d = (base_l + t.d_delta(base_l)).rem_euclid(50);
        let (d, d_tag) = self.field(card, Which::D, mode)?;
        self.note_ref(&card.d, p_d);
        let step = self.data_step(d, d_tag, p_d)?;
        match step.value {
            Some(v) => {
                self.w = self.w / 100_000_000 * 100_000_000 + (v as u64) * 10_000 + self.w % 10_000;
                if t.d_based().ok_or_else(|| self.damaged(col::D))? {
                    self.opreg = step.equiv;
                }
            }
            None => flags.blank_d = true,
        }
        // The I field is resolved after the D step: a new D symbol may also be the I symbol.
        let (i, i_tag) = self.field(card, Which::I, mode)?;
        let base = self.opreg;
        let stored_d = ((self.w / 10_000) % 10_000) as i64;
        let p_i = t
            .i_delta(base, stored_d)
            .map(|delta| (base + delta).rem_euclid(50));
        if let Some(p) = p_i {
            self.note_ref(&card.i, p);
        }
        match self.instr_step(i, i_tag, p_i, d == Resolved::Blank)? {
            Some(v) => {
                self.w = self.w / 10_000 * 10_000 + v as u64;
                self.opreg = self.orbal;
            }
            None => flags.blank_i = true,
        }
        Ok((p_d, p_i))
    }

    /// Assembles a type-0 instruction (or constant) card.
    fn instruction(&mut self, card: &SourceCard, t: Timing, mut flags: Flags) -> Result<(), Halt> {
        let (loc, blank_l, x800) = self.location_of(card)?;
        flags.blank_l = blank_l;
        let optimum = self.address_steps(card, &t, Mode::Type0, &mut flags)?;
        self.report_blank_fields(&flags);
        let echo = Echo::of(card, false);
        self.emit_generating(
            card,
            &echo,
            loc,
            x800,
            flags,
            Some(optimum),
            CardKind::Instruction,
        );
        Ok(())
    }

    pub(crate) fn report_blank_fields(&mut self, flags: &Flags) {
        if flags.blank_l {
            self.diag(
                Severity::Error,
                col::L,
                "location could not be assigned (BLANK L); the word is punched for 0000".into(),
            );
        }
        if flags.blank_d {
            self.diag(
                Severity::Error,
                col::D,
                "data address could not be assigned (BLANK D)".into(),
            );
        }
        if flags.blank_i {
            self.diag(
                Severity::Error,
                col::I,
                "instruction address could not be assigned (BLANK I)".into(),
            );
        }
    }

    /// Punches and prints a generating card and records it in the listing.
    #[allow(clippy::too_many_arguments)]
    pub fn emit_generating(
        &mut self,
        card: &SourceCard,
        echo: &Echo,
        loc: i64,
        x800: bool,
        flags: Flags,
        optimum: Option<(i64, Option<i64>)>,
        kind: CardKind,
    ) {
        let loc = if flags.blank_l { 0 } else { loc };
        let word = self.w;
        self.out.deck.push(output::punch_generating(
            self.card_no,
            loc,
            word,
            x800,
            echo,
        ));
        self.out.print.push(output::print_generating(
            echo,
            &Assembled { loc, word, flags },
        ));
        let entry = ListingEntry::generating(self, card, loc, word, flags, optimum, kind);
        self.out.listing.push(entry);
    }

    /// Punches and prints a non-generating card.
    pub fn emit_non_generating(&mut self, card: &SourceCard, print: String, kind: CardKind) {
        let echo = Echo::of(card, false);
        self.out
            .deck
            .push(output::punch_non_generating(self.card_no, &echo));
        self.out.print.push(print);
        let entry = ListingEntry::non_generating(self, card, kind);
        self.out.listing.push(entry);
    }
}
