//! Host floats and 653 floating words (MACHINE.md §1.1): `±mmmmmmmmcc`, value
//! ±0.mmmmmmmm × 10^(cc−50), and the data-card format the library reads and punches
//! (8 such words per card, 8WORD rule).

use biquinary::{Float8, Word};
use cards::{Card, Wiring};

use crate::Error;

/// The value of a 653 floating word (an unnormalised word is read the same way; a word with
/// an invalid digit reads as NaN): `biquinary::Float8::to_f64`, the workspace's one conversion.
pub fn decode_float_word(w: Word) -> f64 {
    Float8::from_word(w).map_or(f64::NAN, Float8::to_f64)
}

/// The 653 floating word nearest to `x` (8 significant digits, exact halves away from zero:
/// `biquinary::Float8::from_f64`, the workspace's one conversion), or an error when the
/// characteristic would leave 00..99.
pub fn try_encode_float_word(x: f64) -> Result<Word, Error> {
    Float8::from_f64(x)
        .map(Float8::word)
        .map_err(|_| Error::Range(x))
}

/// [`try_encode_float_word`], with values too small for the 653 given as +0 and values too
/// large (or not finite) as the largest magnitude ±0.99999999 × 10^49.
pub fn encode_float_word(x: f64) -> Word {
    match try_encode_float_word(x) {
        Ok(w) => w,
        Err(_) if x.is_finite() && x.abs() < 1.0 => Word::ZERO,
        Err(_) => Word::from_magnitude(x < 0.0, 9_999_999_999).unwrap_or(Word::ZERO),
    }
}

/// The unit in the 8th significant digit of the correctly rounded `exact` (1e-60 for zero).
pub fn ulp_of(exact: f64) -> f64 {
    match Float8::from_f64(exact) {
        Ok(f) if f.mantissa() != 0 => format!("1e{}", f.characteristic() as i32 - 58)
            .parse()
            .unwrap_or(f64::NAN),
        _ => 1e-60,
    }
}

/// |got − exact| in units of the 8th significant digit of the correctly rounded `exact`.
pub fn ulp_error(got: f64, exact: f64) -> f64 {
    (got - exact).abs() / ulp_of(exact)
}

/// The exact distance between two floating words in units of the last digit of `reference`
/// (an integer; large values are clamped to 10^12). Zero words count as 0 × 10^(−60).
pub fn word_distance(got: Word, reference: Word) -> u64 {
    fn parts(w: Word) -> (i128, i32) {
        let mag = w.magnitude().unwrap_or(0) as i128;
        let (m, c) = (mag / 100, (mag % 100) as i32);
        let m = if w.is_negative() { -m } else { m };
        if m == 0 {
            (0, -60)
        } else {
            (m, c)
        }
    }
    let (mg, cg) = parts(got);
    let (mr, cr) = parts(reference);
    let d = if cg >= cr {
        let k = (cg - cr).min(12) as u32;
        mg * 10i128.pow(k) - mr
    } else {
        let k = (cr - cg).min(30) as u32;
        // got is finer than the reference unit: compare in got's units, round up
        let scale = 10i128.pow(k);
        let diff = mg - mr * scale;
        (diff.abs() + scale - 1) / scale
    };
    d.unsigned_abs().min(1_000_000_000_000) as u64
}

/// Data cards (the READ format): 8 floating words per card, the last card padded with +0.
pub fn data_cards(values: &[f64]) -> Result<Vec<Card>, Error> {
    let mut cards = Vec::new();
    for chunk in values.chunks(8) {
        let mut words = [Word::ZERO; 10];
        for (k, &v) in chunk.iter().enumerate() {
            words[k] = try_encode_float_word(v)?;
        }
        if let Some(c) = cards::punch_card(Wiring::EightWord, &words).card {
            cards.push(c);
        }
    }
    Ok(cards)
}

/// The 8 words of a punched (or data) card read by the 8WORD rule, as floats.
pub fn decode_card(card: &Card) -> Vec<f64> {
    cards::read_card(Wiring::EightWord, card).words[..8]
        .iter()
        .map(|w| decode_float_word(*w))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_round_trip() {
        let w = try_encode_float_word(1.0).unwrap();
        assert_eq!(w.magnitude().unwrap(), 1_000_000_051);
        assert_eq!(decode_float_word(w), 1.0);
        let w = try_encode_float_word(-0.012345678).unwrap();
        assert_eq!(w.magnitude().unwrap(), 1_234_567_849);
        assert!(w.is_negative());
        assert_eq!(decode_float_word(w), -0.012345678);
        assert_eq!(
            try_encode_float_word(std::f64::consts::PI)
                .unwrap()
                .magnitude()
                .unwrap(),
            3_141_592_751
        );
        assert!(try_encode_float_word(1e60).is_err());
        assert!(try_encode_float_word(1e-60).is_err());
        assert_eq!(encode_float_word(1e-60), Word::ZERO);
    }

    #[test]
    fn ulps() {
        assert_eq!(ulp_of(1.0), 1e-7);
        assert_eq!(ulp_of(0.99999999), 1e-8);
        assert!((ulp_error(1.0000001, 1.0) - 1.0).abs() < 1e-6);
    }
}
