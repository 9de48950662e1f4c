//! The 650 console's displays as text: the bi-quinary lights of the program register, the
//! distributor, the accumulator (upper and lower), the address register and the storage-entry
//! switches, the overflow and stop indicators and the console switches.
//!
//! Each register digit is a column of seven lamps, as on the 650: two "bi" lamps (0 and 5) and
//! five "quinary" lamps (0–4), `●` lit and `·` dark. The lamps show the digit's actual code, so an
//! invalid digit (the cause of a validity check) shows as the pattern it is (two lamps of a
//! group lit, or none). The sign is a lamp pair `-`/`+` beside the digits.

use biquinary::Word;
use machine::{Machine, Stop, StopKind};

const LIT: char = '●';
const DARK: char = '·';

/// The lamp rows of a digit code, top to bottom: bi 5, bi 0, then quinary 4, 3, 2, 1, 0.
fn lamps(code: u8) -> [bool; 7] {
    [
        code & 0b10 != 0,
        code & 0b01 != 0,
        code & (1 << 6) != 0,
        code & (1 << 5) != 0,
        code & (1 << 4) != 0,
        code & (1 << 3) != 0,
        code & (1 << 2) != 0,
    ]
}

const ROW_NAMES: [&str; 7] = ["5", "0", "4", "3", "2", "1", "0"];

/// One display: a title, the digit codes (most significant first) and an optional sign.
struct Display {
    title: String,
    codes: Vec<u8>,
    sign: Option<bool>,
}

impl Display {
    fn word(title: &str, w: &Word) -> Display {
        Display {
            title: title.to_string(),
            codes: (1..=10).rev().map(|p| w.digit(p).code()).collect(),
            sign: Some(w.is_negative()),
        }
    }

    fn width(&self) -> usize {
        (self.codes.len() * 2 + if self.sign.is_some() { 2 } else { 0 })
            .max(self.title.chars().count())
    }

    /// Line `r` (0: title, 1: digit values, 2..=8: lamp rows).
    fn line(&self, r: usize) -> String {
        let w = self.width();
        let s = match r {
            0 => self.title.clone(),
            1 => {
                let mut s: String = self
                    .codes
                    .iter()
                    .map(|&c| match biquinary::Digit::from_code(c).value() {
                        Some(v) => format!("{v} "),
                        None => "? ".to_string(),
                    })
                    .collect();
                if let Some(neg) = self.sign {
                    s.push(if neg { '-' } else { '+' });
                }
                s
            }
            _ => {
                let row = r - 2;
                let mut s: String = self
                    .codes
                    .iter()
                    .flat_map(|&c| [if lamps(c)[row] { LIT } else { DARK }, ' '])
                    .collect();
                if let Some(neg) = self.sign {
                    // the sign lamps: minus on the bi-5 row, plus on the bi-0 row
                    s.push(match row {
                        0 if neg => LIT,
                        1 if !neg => LIT,
                        0 | 1 => DARK,
                        _ => ' ',
                    });
                }
                s
            }
        };
        let n = s.chars().count();
        format!("{s}{}", " ".repeat(w.saturating_sub(n)))
    }
}

fn block(displays: &[Display]) -> String {
    let mut out = String::new();
    for r in 0..9 {
        let label = if r >= 2 { ROW_NAMES[r - 2] } else { " " };
        let kind = match r {
            2 => "bi",
            4 => "qui",
            _ => "",
        };
        let mut line = format!("{kind:>3} {label} ");
        for d in displays {
            line.push_str(&d.line(r));
            line.push_str("   ");
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

fn lamp(on: bool, name: &str) -> String {
    format!("{} {name}", if on { LIT } else { DARK })
}

/// The front panel of `m`; `stop` is the last stop (for the stop indicators), `at` a line saying
/// where the machine is (symbol, source card).
pub fn render(m: &Machine, stop: Option<&Stop>, at: &str) -> String {
    let pr = m.program_register();
    let op = Display {
        title: "OPERATION".into(),
        codes: vec![pr.digit(10).code(), pr.digit(9).code()],
        sign: None,
    };
    let ar = Word::instruction(0, 0, m.ar());
    let address = Display {
        title: "ADDRESS".into(),
        codes: (1..=4).rev().map(|p| ar.digit(p).code()).collect(),
        sign: None,
    };
    let top = [
        Display::word("PROGRAM REGISTER", &pr),
        op,
        address,
        Display::word("DISTRIBUTOR", &m.distributor()),
    ];
    let upper = m.upper();
    let lower = m.lower();
    let acc = Display {
        title: "ACCUMULATOR  upper 8003 | lower 8002".into(),
        codes: (1..=10)
            .rev()
            .map(|p| upper.digit(p).code())
            .chain((1..=10).rev().map(|p| lower.digit(p).code()))
            .collect(),
        sign: Some(upper.is_negative() || lower.is_negative()),
    };
    let bottom = [
        acc,
        Display::word("STORAGE ENTRY 8000", &m.console.storage_entry),
    ];
    let kind = stop.map(|s| s.kind);
    let is = |k: StopKind| kind == Some(k);
    let mut s = String::new();
    s.push_str(&block(&top));
    s.push('\n');
    s.push_str(&block(&bottom));
    s.push('\n');
    s.push_str(&format!(
        "  {}   {}   {}   {}   {}   {}\n",
        lamp(m.overflow(), "OVERFLOW"),
        lamp(is(StopKind::Programmed), "PROGRAM STOP"),
        lamp(is(StopKind::AddressError), "STORAGE SELECTION"),
        lamp(matches!(kind, Some(StopKind::Validity { .. })), "VALIDITY"),
        lamp(is(StopKind::IoError) || is(StopKind::HopperEmpty), "I/O"),
        lamp(is(StopKind::Break), "BREAK"),
    ));
    s.push_str(&format!(
        "  switches: programmed {}   overflow {}   index A {:+05} B {:+05} C {:+05}   IC {:04}\n",
        if m.console.programmed_stop {
            "STOP"
        } else {
            "RUN"
        },
        if m.console.overflow_stop {
            "STOP"
        } else {
            "SENSE"
        },
        m.index_register(machine::IndexReg::A),
        m.index_register(machine::IndexReg::B),
        m.index_register(machine::IndexReg::C),
        m.ic(),
    ));
    if let Some(st) = stop {
        s.push_str(&format!("  stop: {st}\n"));
    }
    if !at.is_empty() {
        s.push_str(&format!("  at: {at}\n"));
    }
    s
}
