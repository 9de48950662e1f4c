//! 650 words for constants: the 653 floating format (8-digit mantissa, characteristic c,
//! value ±0.m × 10^(c−50)) and plain integers. Conversion from the decimal literal is exact
//! decimal arithmetic on the digits, rounded half up on the ninth significant digit.

/// A 650 word: sign and 10-digit magnitude.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Word {
    /// Minus sign.
    pub negative: bool,
    /// The 10 digits, 0..=9_999_999_999.
    pub magnitude: u64,
}

impl Word {
    /// The plain integer word `n` (|n| < 10^10).
    pub fn integer(n: i64) -> Word {
        Word {
            negative: n < 0,
            magnitude: n.unsigned_abs(),
        }
    }

    /// The float zero: the all-zero word.
    pub const ZERO: Word = Word {
        negative: false,
        magnitude: 0,
    };

    /// Negated (the float's sign is the word's sign).
    pub fn negate(self) -> Word {
        if self.magnitude == 0 {
            return self;
        }
        Word {
            negative: !self.negative,
            magnitude: self.magnitude,
        }
    }

    /// Digits 10–9, 8–5 and 4–1 (the op, D and I fields of a numeric card).
    pub fn fields(self) -> (u64, u64, u64) {
        let m = self.magnitude;
        (m / 100_000_000, (m / 10_000) % 10_000, m % 10_000)
    }
}

/// Why a literal has no 653 representation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConstError {
    /// The decimal exponent is outside −51..=48 (characteristic outside 00..99).
    OutOfRange,
    /// Not a number at all (should not happen after the lexer).
    Malformed,
}

/// Convert a decimal literal (`12`, `1.5`, `.25`, `6.67E-11`) to a 653 floating word.
pub fn float_word(text: &str) -> Result<Word, ConstError> {
    let (mant, exp) = match text.find('E') {
        Some(k) => (
            &text[..k],
            text[k + 1..]
                .parse::<i64>()
                .map_err(|_| ConstError::Malformed)?,
        ),
        None => (text, 0),
    };
    let (int_part, frac_part) = match mant.find('.') {
        Some(k) => (&mant[..k], &mant[k + 1..]),
        None => (mant, ""),
    };
    let digits: Vec<u8> = int_part
        .bytes()
        .chain(frac_part.bytes())
        .map(|b| b.wrapping_sub(b'0'))
        .collect();
    if digits.iter().any(|&d| d > 9) {
        return Err(ConstError::Malformed);
    }
    let Some(first) = digits.iter().position(|&d| d != 0) else {
        return Ok(Word::ZERO);
    };
    // value = 0.d[first..] × 10^(len(int_part) − first + exp)
    let mut e10 = int_part.len() as i64 - first as i64 + exp;
    let sig = &digits[first..];
    let mut m: u64 = 0;
    for k in 0..8 {
        m = m * 10 + u64::from(*sig.get(k).unwrap_or(&0));
    }
    if sig.get(8).is_some_and(|&d| d >= 5) {
        m += 1;
        if m == 100_000_000 {
            m = 10_000_000;
            e10 += 1;
        }
    }
    let c = e10 + 50;
    if !(0..=99).contains(&c) {
        return Err(ConstError::OutOfRange);
    }
    Ok(Word {
        negative: false,
        magnitude: m * 100 + c as u64,
    })
}

/// The value of a 653 floating word as f64 (for tests and the host side).
pub fn float_value(w: Word) -> f64 {
    let m = (w.magnitude / 100) as f64;
    let c = (w.magnitude % 100) as i32;
    let v = m * 10f64.powi(c - 58);
    if w.negative {
        -v
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mag(s: &str) -> u64 {
        float_word(s).unwrap().magnitude
    }

    #[test]
    fn machine_spec_examples() {
        // MACHINE.md §2.8: 2.0 = 2000000051, 1.0/3.0 = 3333333350, 6.0 = 6000000051.
        assert_eq!(mag("2.0"), 2_000_000_051);
        assert_eq!(mag("6"), 6_000_000_051);
        assert_eq!(mag(".33333333"), 3_333_333_350);
        assert_eq!(mag("1"), 1_000_000_051);
        assert_eq!(mag("0.5"), 5_000_000_050);
    }

    #[test]
    fn rounding_and_exponents() {
        assert_eq!(mag("0.292893218813"), 2_928_932_250);
        assert_eq!(mag("1.70710678118"), 1_707_106_851);
        assert_eq!(mag("0.166666666667"), 1_666_666_750);
        assert_eq!(mag("999999995"), 1_000_000_060);
        assert_eq!(mag("6.67E-11"), 6_670_000_040);
        assert_eq!(mag("1.27E-5"), 1_270_000_046);
        assert_eq!(mag("0"), 0);
        assert_eq!(mag("0.000"), 0);
        assert_eq!(mag("32.17405"), 3_217_405_052);
    }

    #[test]
    fn range() {
        assert_eq!(float_word("1E49"), Err(ConstError::OutOfRange));
        assert!(float_word("1E48").is_ok());
        assert!(float_word("1E-51").is_ok());
        assert_eq!(float_word("1E-52"), Err(ConstError::OutOfRange));
    }

    #[test]
    fn value_back() {
        assert_eq!(float_value(float_word("32.17405").unwrap()), 32.17405);
    }
}
