//! Helpers shared by the integration tests: accumulators and words from SIMH-style text.
#![allow(dead_code)]

use biquinary::{Accumulator, Word};

/// A word from text (`"0000000005"`, `"-5"`, `"1000000051"`).
pub fn w(s: &str) -> Word {
    s.parse().unwrap_or_else(|e| panic!("{s}: {e}"))
}

/// An accumulator from two halves and the common sign.
pub fn acc(upper: &str, lower: &str, negative: bool) -> Accumulator {
    Accumulator::from_halves(w(upper), w(lower), negative)
}

/// The accumulator as SIMH shows it: `(ACCUP, ACCLO)`.
pub fn show(a: &Accumulator) -> (String, String) {
    (a.upper().to_string(), a.lower().to_string())
}

/// The 20-digit signed value of an accumulator.
pub fn value(a: &Accumulator) -> i128 {
    let m = a.upper().magnitude().unwrap() as i128 * 10_000_000_000
        + a.lower().magnitude().unwrap() as i128;
    if a.is_negative() {
        -m
    } else {
        m
    }
}

/// An accumulator holding the signed 20-digit value `v` (|v| < 10^20).
pub fn acc_of(v: i128) -> Accumulator {
    let m = v.unsigned_abs();
    let up = Word::from_magnitude(false, (m / 10_000_000_000) as u64).unwrap();
    let lo = Word::from_magnitude(false, (m % 10_000_000_000) as u64).unwrap();
    Accumulator::from_halves(up, lo, v < 0)
}
