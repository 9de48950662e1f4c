//! The disassembler: a SOAP-style 1-word load deck (as punched by SOAP II) back to SOAP source
//! lines, one per loaded word, with SOAP mnemonics and symbolic addresses where the deck allows.
//!
//! SOAP II echoes each source card in columns 41–72 of its output, so the location symbol of
//! every generating card is known. A symbol that names exactly one location becomes a label: the
//! listing starts with `equ` cards giving each label its address, and D/I addresses that equal a
//! labelled location are written symbolically (not for numeric-op constants, whose fields are
//! data, nor for a D that is not an operand, e.g. of NOP or a shift). Everything else is absolute. Because EQU reserves nothing and absolute or EQU-defined
//! locations and addresses are never moved, assembling the result again loads the same words at
//! the same places. Comment cards stay comments; pseudo-op and type-2 cards become comments; PAT
//! availability cards are skipped. All output is lower case (upper-case A–I would make load
//! cards under SIMH).
//!
//! A card that is not a SOAP II output card (a transfer card that ends a deck, a card of another
//! assembler, a damaged card) does not stop the listing: it becomes a comment card that says what
//! it is (`1 1400 transfer hlt 0000 1000`), and a [`DisasmNote`] names its deck line.

use std::collections::HashMap;

use crate::chars::unzone_word;
use crate::fields::{classify, AddrField};
use crate::optable::{d_is_timed, decode_op, mnemonic, OpField};

/// At most this many labels (SOAP II's table holds 400 symbols).
const MAX_LABELS: usize = 390;

/// A deck line that is not a SOAP II output card (listed as a comment card).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("deck line {line}: {message}")]
pub struct DisasmNote {
    /// 1-based line of the deck.
    pub line: usize,
    /// What the card is and why it is not disassembled.
    pub message: String,
}

/// The result of [`disassemble`]: SOAP source lines, and a note per card that was only
/// annotated.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Disassembly {
    /// SOAP source card images (columns 1–72, trailing blanks trimmed).
    pub lines: Vec<String>,
    /// The cards that are not SOAP II output cards, each listed as a comment.
    pub notes: Vec<DisasmNote>,
}

/// One card of the deck.
enum Card {
    /// A 1-word load card.
    Word {
        loc: i64,
        word: u64,
        negative: bool,
        /// Columns 43–72 of the echo (lower case).
        echo: String,
    },
    /// A non-generating card (comment, pseudo-op, type 2): its echo.
    Text(String),
    /// A card that is not a SOAP II output card: the annotation comment.
    Other(String),
}

fn text(cols: &[u8]) -> String {
    cols.iter()
        .map(|&c| (c as char).to_ascii_lowercase())
        .collect()
}

/// A SOAP source line from its fields (columns 41–72), trailing blanks trimmed.
fn source_line(negative: bool, l: &str, op: &str, d: &str, i: &str, remarks: &str) -> String {
    let s = format!(
        "{:40} {}{l:5}{op:3}{d:5} {i:5} {remarks:10}",
        "",
        if negative { '-' } else { ' ' }
    );
    s.trim_end().to_string()
}

/// Parses one generating card.
fn generating(raw: &[u8; 80], line: usize) -> Result<Card, DisasmNote> {
    let err = |m: &str| DisasmNote {
        line,
        message: m.to_string(),
    };
    if &raw[20..22] != b"24" || &raw[26..30] != b"800?" {
        return Err(err("columns 21-30 are not `24 LLLL 800?`"));
    }
    let loc = std::str::from_utf8(&raw[22..26])
        .ok()
        .and_then(|s| s.parse::<i64>().ok())
        .filter(|_| raw[22..26].iter().all(u8::is_ascii_digit))
        .ok_or_else(|| err("location in columns 23-26 is not 4 digits"))?;
    let (word, negative, _) = unzone_word(&raw[30..40])
        .ok_or_else(|| err("columns 31-40 are not a zoned 10-digit word"))?;
    Ok(Card::Word {
        loc,
        word,
        negative,
        echo: text(&raw[42..72]),
    })
}

/// True for an availability card punched by PAT (12-punch on all eight units columns).
fn is_availability(raw: &[u8; 80]) -> bool {
    raw.iter()
        .skip(9)
        .step_by(10)
        .all(|b| matches!(b, b'?' | b'A'..=b'I'))
        && !raw.starts_with(b"6I1954")
}

/// What a card that is not a SOAP II output card is, for its annotation: a transfer (load) card
/// with its first instruction, or just "not a soap card".
fn annotate(card: &cards::Card, line: usize) -> String {
    let r = cards::read_card(cards::Wiring::EightWord, card);
    let f = r.words[0].magnitude().ok().map(isa::Fields::from_magnitude);
    match f {
        Some(f) if r.load_card => {
            let op = match mnemonic(f.op) {
                Some(m) => m.to_ascii_lowercase(),
                None => format!("{:02}", f.op),
            };
            format!("{line:04} transfer {op} {:04} {:04}", f.da, f.ia)
        }
        _ => format!("{line:04} not a soap card"),
    }
}

/// Reads the cards of a deck; cards that are not SOAP II output cards are annotated.
fn read_deck(deck_text: &str) -> (Vec<Card>, Vec<DisasmNote>) {
    let mut cards = Vec::new();
    let mut notes = Vec::new();
    for (n, l) in deck_text.lines().enumerate() {
        let line = n + 1;
        let card = cards::Card::from_text(l);
        let raw: [u8; 80] = std::array::from_fn(|i| card.char_at(i + 1) as u8);
        if raw.iter().all(|&b| b == b' ') {
            continue;
        }
        let parsed = if raw.starts_with(b"6I1954195C") || raw.starts_with(b"6I1954800?") {
            generating(&raw, line)
        } else if raw.starts_with(b"0?0000800?") {
            Ok(Card::Text(text(&raw[42..72])))
        } else if is_availability(&raw) {
            continue;
        } else {
            let what = if cards::read_card(cards::Wiring::EightWord, &card).load_card {
                "a load card that is not a SOAP II 1-word load card"
            } else {
                "not a SOAP II output card"
            };
            Err(DisasmNote {
                line,
                message: format!("{what} (columns 1-10 are not 6I1954195C, 6I1954800? or 0?0000800?); listed as a comment"),
            })
        };
        match parsed {
            Ok(c) => cards.push(c),
            Err(note) => {
                cards.push(Card::Other(annotate(&card, line)));
                notes.push(note);
            }
        }
    }
    (cards, notes)
}

/// The label of a card: its echoed location field, if that is a symbol (not absolute, regional
/// or blank).
fn label_of(echo: &str) -> Option<String> {
    let mut f = [b' '; 5];
    f.copy_from_slice(&echo.as_bytes()[..5]);
    let upper = f.map(|c| c.to_ascii_uppercase());
    matches!(classify(&upper, None), AddrField::Symbol(_)).then(|| echo[..5].trim_end().to_string())
}

/// Labels naming exactly one drum location: location -> name.
fn labels(cards: &[Card]) -> HashMap<i64, String> {
    let mut by_name: HashMap<String, Option<i64>> = HashMap::new();
    let mut order = Vec::new();
    for c in cards {
        if let Card::Word { loc, echo, .. } = c {
            if let Some(name) = label_of(echo) {
                let e = by_name.entry(name.clone()).or_insert_with(|| {
                    order.push(name.clone());
                    Some(*loc)
                });
                if *e != Some(*loc) {
                    *e = None;
                }
            }
        }
    }
    let mut out: HashMap<i64, String> = HashMap::new();
    for name in order {
        if out.len() >= MAX_LABELS {
            break;
        }
        if let Some(Some(loc)) = by_name.get(&name) {
            if *loc < 2000 {
                out.entry(*loc).or_insert(name);
            }
        }
    }
    out
}

/// An address field: the label of that location, or the absolute address.
fn address(v: u64, labels: &HashMap<i64, String>, symbolic: bool) -> String {
    match labels.get(&(v as i64)) {
        Some(name) if symbolic => name.clone(),
        _ => format!(" {v:04}"),
    }
}

/// The source line of one loaded word.
fn word_line(
    loc: i64,
    word: u64,
    negative: bool,
    echo: &str,
    labels: &HashMap<i64, String>,
) -> String {
    let op = (word / 100_000_000) as u8;
    // Only a card written with a machine mnemonic is an instruction; numeric ops, ALF and blank
    // cards hold data, so their fields stay absolute.
    let mut op_field = [b' '; 3];
    op_field.copy_from_slice(&echo.as_bytes()[5..8]);
    let constant = op_field[0] == b' '
        || !matches!(
            decode_op(&op_field.map(|c| c.to_ascii_uppercase())),
            OpField::Machine(_)
        );
    let op_text = match mnemonic(op) {
        Some(m) if !constant => m.to_ascii_lowercase(),
        _ => format!(" {op:02}"),
    };
    let l = match labels.get(&loc) {
        Some(name) => name.clone(),
        None => format!(" {loc:04}"),
    };
    // D is written symbolically only where it is a drum operand or branch target (not the
    // unused D of NOP/HLT, a shift count, an index value or an I/O band).
    let d = address(
        (word / 10_000) % 10_000,
        labels,
        !constant && d_is_timed(op),
    );
    let i = address(word % 10_000, labels, !constant);
    source_line(negative, &l, &op_text, &d, &i, echo[20..].trim_end())
}

/// Disassembles a SOAP II 1-word load deck into SOAP source lines; cards that are not SOAP II
/// output cards become annotated comment cards (and a note each).
pub fn disassemble(deck_text: &str) -> Disassembly {
    let (cards, notes) = read_deck(deck_text);
    let labels = labels(&cards);
    let mut by_loc: Vec<(&i64, &String)> = labels.iter().collect();
    by_loc.sort();
    let mut out: Vec<String> = by_loc
        .into_iter()
        .map(|(loc, name)| source_line(false, "", "equ", name, &format!(" {loc:04}"), ""))
        .collect();
    for c in &cards {
        out.push(match c {
            Card::Word {
                loc,
                word,
                negative,
                echo,
            } => word_line(*loc, *word, *negative, echo, &labels),
            Card::Text(echo) | Card::Other(echo) => {
                format!("{:40}1 {echo}", "").trim_end().to_string()
            }
        });
    }
    Disassembly { lines: out, notes }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_card_with_its_label() {
        let deck = "6I1954195C      0016240004800?600007001A  setx rauone   stx   set x\n";
        let lines = disassemble(deck).lines;
        assert_eq!(
            lines,
            vec![
                format!("{:40}  {:5}equsetx   0004", "", ""),
                format!("{:42}setx rau 0007  0011 set x", ""),
            ]
        );
    }

    #[test]
    fn labels_are_used_in_addresses_but_not_in_constants() {
        let deck = "6I1954195C      0001240004800?600007001A  setx rauone   stx\n\
                    6I1954195C      0002240007800?000000000D  one   00 0000  0004\n";
        let lines = disassemble(deck).lines;
        assert_eq!(lines[2], format!("{:42}setx rauone    0011", ""));
        assert_eq!(lines[3], format!("{:42}one   00 0000  0004", ""));
    }

    #[test]
    fn negative_numeric_op_and_ambiguous_labels() {
        let deck = "6I1954195C      0038240050800?000000000O -neg   00 0000  0006\n\
                    6I1954195C      0001240001800?120000000?  a    hlt\n\
                    6I1954195C      0002240002800?120000000?  a    hlt\n";
        let lines = disassemble(deck).lines;
        assert_eq!(lines[0], format!("{:40}  {:5}equneg    0050", "", ""));
        assert_eq!(lines[1], format!("{:41}-neg   00 0000  0006", ""));
        // `a` names two locations: absolute; op 12 has no mnemonic.
        assert_eq!(lines[2], format!("{:42} 0001 12 0000  0000", ""));
    }

    #[test]
    fn comments_and_errors() {
        let deck = "0?0000800?      0002                    1 example 1\n";
        assert_eq!(
            disassemble(deck).lines,
            vec![format!("{:40}1 example 1", "")]
        );
        let d = disassemble("hello\n");
        assert_eq!(d.notes[0].line, 1);
        assert_eq!(d.lines, vec![format!("{:40}1 0001 not a soap card", "")]);
    }

    #[test]
    fn a_transfer_card_is_annotated_and_the_rest_listed() {
        // the last card of soapII.dck: HLT 0000 1000 with 12-punches (a load card)
        let deck = "6I1954195C      0016240004800?600007001A  setx rauone   stx   set x\n\
                    0A0000100?      1400\n";
        let d = disassemble(deck);
        assert_eq!(d.lines.len(), 3);
        assert_eq!(
            d.lines[2],
            format!("{:40}1 0002 transfer hlt 0000 1000", "")
        );
        assert_eq!(d.notes.len(), 1);
        assert_eq!(d.notes[0].line, 2);
        assert!(d.notes[0].message.starts_with("a load card that is not"));
    }
}
