//! The golden data: Table V of the thesis, cleaned of OCR damage, in
//! `tests/golden/table_v.csv` (one line per printed value, with its flag).
//!
//! Lines starting with `#` are comments; the first other line is the header
//! `case,n_i,Tv,Um,T,t_flag,star,quantity,value,flag,ocr,note`. Fields may be double-quoted
//! (a quoted field may contain commas; `""` is a literal quote).

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use crate::params::Case;

/// A quantity printed in Table V.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// Velocity, ft/s.
    V,
    /// Altitude, ft.
    Y,
    /// Flight-path angle, degrees.
    Gamma,
    /// Energy, ft·lb/slug.
    E,
    /// Velocity loss due to drag, ft/s.
    VD,
}

impl Quantity {
    /// The quantities of Table V in column order.
    pub const ALL: [Quantity; 5] = [
        Quantity::V,
        Quantity::Y,
        Quantity::Gamma,
        Quantity::E,
        Quantity::VD,
    ];

    /// The column name used in the CSV and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::V => "V",
            Quantity::Y => "Y",
            Quantity::Gamma => "gamma",
            Quantity::E => "E",
            Quantity::VD => "V_D",
        }
    }

    /// The value of this quantity in a model row.
    pub fn of(self, row: &crate::Row) -> f64 {
        match self {
            Quantity::V => row.v,
            Quantity::Y => row.y,
            Quantity::Gamma => row.gamma_deg,
            Quantity::E => row.e,
            Quantity::VD => row.v_d,
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Quantity {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Quantity::ALL
            .into_iter()
            .find(|q| q.name() == s)
            .ok_or_else(|| format!("unknown quantity {s:?} (expected V, Y, gamma, E or V_D)"))
    }
}

/// Why a golden value is not simply the printed 8 digits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Flag {
    /// Not legible in the OCR; recomputed from E = V²/2 + g0·Y.
    Reconstructed,
    /// OCR damage repaired (the `ocr` field holds what the OCR shows).
    Corrected,
    /// The printed value itself is doubtful.
    Suspect,
    /// Not printed; inferred (a T from the step schedule, a blank read as 0).
    Inferred,
}

impl Flag {
    /// The name used in the CSV.
    pub fn name(self) -> &'static str {
        match self {
            Flag::Reconstructed => "reconstructed",
            Flag::Corrected => "corrected",
            Flag::Suspect => "suspect",
            Flag::Inferred => "inferred",
        }
    }
}

impl fmt::Display for Flag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Flag {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        [
            Flag::Reconstructed,
            Flag::Corrected,
            Flag::Suspect,
            Flag::Inferred,
        ]
        .into_iter()
        .find(|f| f.name() == s)
        .ok_or_else(|| {
            format!("unknown flag {s:?} (expected reconstructed, corrected, suspect or inferred)")
        })
    }
}

/// One golden value of Table V.
#[derive(Clone, Debug, PartialEq)]
pub struct GoldenValue {
    /// The trajectory.
    pub case: Case,
    /// n_i, Tv (s) and Um (degrees) of the case, as listed in the CSV.
    pub n_i: f64,
    /// Vertical flight time, s.
    pub tv: f64,
    /// Maximum tilt angle, degrees.
    pub um_deg: f64,
    /// Time of the row, s.
    pub t: f64,
    /// Flag on T itself (case B's T column is missing: inferred).
    pub t_flag: Option<Flag>,
    /// The row carries the star (end of the tilt phase).
    pub star: bool,
    /// Which column.
    pub quantity: Quantity,
    /// The cleaned value.
    pub value: f64,
    /// Flag on the value (`None`: the printed 8 digits, read as is).
    pub flag: Option<Flag>,
    /// What the OCR shows, for corrected values.
    pub ocr: String,
    /// Free-text note.
    pub note: String,
    /// 1-based line number in the file.
    pub line: usize,
}

/// A problem in the golden file, with its position.
#[derive(Debug, thiserror::Error)]
pub enum GoldenError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A line could not be parsed.
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        /// The file (or a label for in-memory text).
        path: String,
        /// 1-based line.
        line: usize,
        /// 1-based column of the offending field.
        column: usize,
        /// What is wrong.
        message: String,
    },
}

/// The expected header line.
pub const HEADER: &str = "case,n_i,Tv,Um,T,t_flag,star,quantity,value,flag,ocr,note";

/// The golden Table V, `tests/golden/table_v.csv`, embedded in the binary when it is built: an
/// installed `ibm650` works anywhere, without the source checkout.
pub const TABLE_V_CSV: &str = include_str!("../../../tests/golden/table_v.csv");
/// Its name in messages.
pub const TABLE_V_NAME: &str = "tests/golden/table_v.csv";

/// Parse the embedded golden Table V ([`TABLE_V_CSV`]).
pub fn load_table_v() -> Result<Vec<GoldenValue>, GoldenError> {
    parse_table_v(TABLE_V_CSV, TABLE_V_NAME)
}

/// Parse golden text; `label` names the source in error messages.
pub fn parse_table_v(text: &str, label: &str) -> Result<Vec<GoldenValue>, GoldenError> {
    let mut out = Vec::new();
    let mut header_seen = false;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let err = |column: usize, message: String| GoldenError::Parse {
            path: label.to_string(),
            line,
            column,
            message,
        };
        if raw.trim().is_empty() || raw.starts_with('#') {
            continue;
        }
        if !header_seen {
            if raw.trim_end() != HEADER {
                return Err(err(1, format!("expected header {HEADER:?}")));
            }
            header_seen = true;
            continue;
        }
        let fields = split_csv(raw).map_err(|(col, m)| err(col, m))?;
        out.push(parse_record(&fields, line).map_err(|(col, m)| err(col, m))?);
    }
    if !header_seen {
        return Err(GoldenError::Parse {
            path: label.to_string(),
            line: 1,
            column: 1,
            message: "no header line".to_string(),
        });
    }
    Ok(out)
}

/// A field and the 1-based column where it starts.
type Field = (usize, String);

/// Split one CSV line into fields (with their columns).
fn split_csv(line: &str) -> Result<Vec<Field>, (usize, String)> {
    let chars: Vec<char> = line.chars().collect();
    let mut fields = Vec::new();
    let mut i = 0;
    loop {
        let start = i + 1;
        let mut value = String::new();
        if chars.get(i) == Some(&'"') {
            i += 1;
            loop {
                match chars.get(i) {
                    None => return Err((start, "unterminated quoted field".to_string())),
                    Some('"') if chars.get(i + 1) == Some(&'"') => {
                        value.push('"');
                        i += 2;
                    }
                    Some('"') => {
                        i += 1;
                        break;
                    }
                    Some(&c) => {
                        value.push(c);
                        i += 1;
                    }
                }
            }
            if !matches!(chars.get(i), None | Some(',')) {
                return Err((i + 1, "text after a closing quote".to_string()));
            }
        } else {
            while let Some(&c) = chars.get(i) {
                if c == ',' {
                    break;
                }
                value.push(c);
                i += 1;
            }
        }
        fields.push((start, value));
        if chars.get(i).is_none() {
            return Ok(fields);
        }
        i += 1; // the comma
    }
}

fn parse_record(f: &[Field], line: usize) -> Result<GoldenValue, (usize, String)> {
    const N: usize = 12;
    if f.len() != N {
        let col = f.last().map_or(1, |x| x.0);
        return Err((col, format!("expected {N} fields, found {}", f.len())));
    }
    let num = |k: usize| -> Result<f64, (usize, String)> {
        f[k].1
            .trim()
            .parse::<f64>()
            .map_err(|_| (f[k].0, format!("not a number: {:?}", f[k].1)))
    };
    let parsed = |k: usize| -> Result<Option<Flag>, (usize, String)> {
        let s = f[k].1.trim();
        if s.is_empty() {
            Ok(None)
        } else {
            s.parse().map(Some).map_err(|m| (f[k].0, m))
        }
    };
    let star = match f[6].1.trim() {
        "" => false,
        "*" => true,
        s => return Err((f[6].0, format!("star must be empty or '*', found {s:?}"))),
    };
    Ok(GoldenValue {
        case: f[0].1.trim().parse().map_err(|m| (f[0].0, m))?,
        n_i: num(1)?,
        tv: num(2)?,
        um_deg: num(3)?,
        t: num(4)?,
        t_flag: parsed(5)?,
        star,
        quantity: f[7].1.trim().parse().map_err(|m| (f[7].0, m))?,
        value: num(8)?,
        flag: parsed(9)?,
        ocr: f[10].1.clone(),
        note: f[11].1.clone(),
        line,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_and_errors() {
        let text = format!("# c\n{HEADER}\nA,3.0,1,20,17,,*,V,1227.7526,,,\"a, \"\"b\"\"\"\n");
        let v = parse_table_v(&text, "t").unwrap();
        assert_eq!(v.len(), 1);
        assert!(v[0].star);
        assert_eq!(v[0].note, "a, \"b\"");
        assert_eq!(v[0].line, 3);

        let bad = format!("{HEADER}\nA,3.0,1,20,17,,*,V,12x7,,,\n");
        let e = parse_table_v(&bad, "t").unwrap_err().to_string();
        assert_eq!(e, "t:2:20: not a number: \"12x7\"");

        let bad_flag = format!("{HEADER}\nA,3.0,1,20,17,,,V,1,guessed,,\n");
        let e = parse_table_v(&bad_flag, "t").unwrap_err().to_string();
        assert!(e.starts_with("t:2:21: unknown flag"), "{e}");

        assert!(parse_table_v("A,1\n", "t").is_err());
        let short = format!("{HEADER}\nA,3.0\n");
        assert!(parse_table_v(&short, "t").is_err());
    }
}
