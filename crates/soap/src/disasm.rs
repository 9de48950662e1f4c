//! The disassembler: a SOAP-style 1-word load deck (as punched by SOAP II) back to SOAP source
//! lines, one per loaded word, with absolute addresses and SOAP mnemonics.
//!
//! Output lines are SOAP source cards (columns 41–72: sign, location, op, D, I, remarks) in lower
//! case, so the result can be assembled again and loads the same words at the same places
//! (absolute locations are not reserved and absolute D/I are not moved). The remarks keep the
//! original location symbol from the card's echo. Comment cards stay comments; pseudo-op and
//! type-2 cards become comments; PAT availability cards are skipped.

use crate::chars::{line_to_card, unzone_word};
use crate::optable::mnemonic;

/// A deck line that is not a SOAP II output card.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("deck line {line}: {message}")]
pub struct DisasmError {
    /// 1-based line of the deck.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

fn text(cols: &[u8]) -> String {
    cols.iter()
        .map(|&c| (c as char).to_ascii_lowercase())
        .collect()
}

/// A SOAP source line from its fields (columns 41–72), trailing blanks trimmed.
fn source_line(
    card_type: char,
    negative: bool,
    l: &str,
    op: &str,
    d: &str,
    i: &str,
    remarks: &str,
) -> String {
    let s = format!(
        "{:40}{card_type}{}{l:5}{op:3}{d:5} {i:5} {remarks:10}",
        "",
        if negative { '-' } else { ' ' }
    );
    s.trim_end().to_string()
}

/// Disassembles one generating card.
fn generating(raw: &[u8; 80], line: usize) -> Result<String, DisasmError> {
    let err = |m: &str| DisasmError {
        line,
        message: m.to_string(),
    };
    if &raw[20..22] != b"24" || &raw[26..30] != b"800?" {
        return Err(err("columns 21-30 are not `24 LLLL 800?`"));
    }
    let loc = std::str::from_utf8(&raw[22..26])
        .ok()
        .filter(|s| s.bytes().all(|b| b.is_ascii_digit()))
        .ok_or_else(|| err("location in columns 23-26 is not 4 digits"))?;
    let (word, negative, _) = unzone_word(&raw[30..40])
        .ok_or_else(|| err("columns 31-40 are not a zoned 10-digit word"))?;
    let op = (word / 100_000_000) as u8;
    let d = (word / 10_000) % 10_000;
    let i = word % 10_000;
    let op_text = match mnemonic(op) {
        Some(m) => m.to_ascii_lowercase(),
        None => format!(" {op:02}"),
    };
    let symbol = text(&raw[42..47]);
    Ok(source_line(
        ' ',
        negative,
        &format!(" {loc}"),
        &op_text,
        &format!(" {d:04}"),
        &format!(" {i:04}"),
        symbol.trim(),
    ))
}

/// True for an availability card punched by PAT (12-punch on all eight units columns).
fn is_availability(raw: &[u8; 80]) -> bool {
    raw.iter()
        .skip(9)
        .step_by(10)
        .all(|b| matches!(b, b'?' | b'A'..=b'I'))
        && !raw.starts_with(b"6I1954")
}

/// Disassembles a SOAP II 1-word load deck into SOAP source lines.
pub fn disassemble(deck_text: &str) -> Result<Vec<String>, DisasmError> {
    let mut out = Vec::new();
    for (n, l) in deck_text.lines().enumerate() {
        let line = n + 1;
        let raw = line_to_card(l.as_bytes(), line).raw;
        if raw.iter().all(|&b| b == b' ') {
            continue;
        }
        if raw.starts_with(b"6I1954195C") || raw.starts_with(b"6I1954800?") {
            out.push(generating(&raw, line)?);
        } else if raw.starts_with(b"0?0000800?") {
            let echo = text(&raw[42..72]);
            out.push(format!("{:40}1 {echo}", "").trim_end().to_string());
        } else if is_availability(&raw) {
            continue;
        } else {
            return Err(DisasmError {
                line,
                message: "not a SOAP II output card (expected 6I1954195C, 6I1954800? or 0?0000800? in columns 1-10)".into(),
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_card() {
        let deck = "6I1954195C      0016240004800?600007001A  setx rauone   stx   set x\n";
        let lines = disassemble(deck).unwrap();
        assert_eq!(lines, vec![format!("{:40}   0004rau 0007  0011 setx", "")]);
    }

    #[test]
    fn negative_and_numeric_op() {
        let deck = "6I1954195C      0038240050800?000000000O -neg   00 0000  0006\n6I1954195C      0001240001800?120000000?\n";
        let lines = disassemble(deck).unwrap();
        assert_eq!(lines[0], format!("{:40} - 0050nop 0000  0006 neg", ""));
        assert_eq!(lines[1], format!("{:40}   0001 12 0000  0000", ""));
    }

    #[test]
    fn comments_and_errors() {
        let deck = "0?0000800?      0002                    1 example 1\n";
        assert_eq!(
            disassemble(deck).unwrap(),
            vec![format!("{:40}1 example 1", "")]
        );
        let e = disassemble("hello\n").unwrap_err();
        assert_eq!(e.line, 1);
    }
}
