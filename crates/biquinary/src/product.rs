//! The 20-digit product of two ten-digit magnitudes formed by columns, for a multiply whose
//! lower half starts at zero (MPY after a reset-add, and FMP, whose lower is 0 in practice).
//!
//! The 650 (and SIMH) multiply by shifting the accumulator and adding the multiplicand as many
//! times as each multiplier digit says. When the lower half starts at zero nothing of that can
//! overflow or meet a multiplier digit still waiting in the upper (after k steps the partial
//! product is below 10^(10+k) and the waiting digits sit above it), so the result is exactly the
//! product of the two magnitudes; the caller still counts the additions (the timing).
//!
//! Here that product is formed as a long multiplication on paper is. Every digit pair
//! u_i × m_j is looked up by its two bi-quinary codes in the digit-product table
//! ([`PRODUCT_COUNT`]: the product as a count 0..=81, generated from the line adder's
//! digit-product table, so it holds nothing the lines do not give) and counted into column
//! i + j. The columns are then read from the lowest up, each with the carry count of the one
//! below: its units become the result digit (a bi-quinary code again) and the rest carries on,
//! as the 650's counters carry. Only the significant positions of each factor are visited
//! (an FMP's mantissas have eight digits: 64 pairs).

use crate::adder::{significant_range, Digits};
use crate::digit::{Digit, CODES, VALUE_OF_CODE};
use crate::lines::PRODUCT;

/// `PRODUCT_COUNT[a << 7 | b]`: the product of the digits with codes a and b as a count
/// (tens × 10 + units of the line table [`PRODUCT`]); 0 for invalid codes.
pub(crate) static PRODUCT_COUNT: [u8; 1 << 14] = {
    let mut t = [0u8; 1 << 14];
    let mut i = 0;
    while i < 1 << 14 {
        let e = PRODUCT[i];
        let (units, tens) = (
            VALUE_OF_CODE[(e & 0x7F) as usize],
            VALUE_OF_CODE[(e >> 7 & 0x7F) as usize],
        );
        if units != 0xFF && tens != 0xFF {
            t[i] = tens * 10 + units;
        }
        i += 1;
    }
    t
};

/// `COLUMN[t]` for a column count t (with the carry from below; at most 10 × 81 + 89):
/// the code of its units digit (bits 0–6) and the carry on (bits 8–15).
static COLUMN: [u16; 1024] = {
    let mut t = [0u16; 1024];
    let mut v = 0;
    while v < 1024 {
        t[v] = CODES[v % 10] as u16 | ((v / 10) as u16) << 8;
        v += 1;
    }
    t
};

/// u × m (valid digits, units first) as (upper, lower).
pub(crate) fn product(u: &Digits, m: &Digits) -> (Digits, Digits) {
    let (Some((ulo, uhi)), Some(_)) = (significant_range(u), significant_range(m)) else {
        return (crate::adder::ZEROS, crate::adder::ZEROS);
    };
    let ms: [usize; 10] = m.map(|d| d.code() as usize & 0x7F);
    // 32 columns for 20 used: a row's ten columns are a slice in bounds for every i ≤ 9.
    let mut columns = [0u32; 32];
    for i in ulo..=uhi.min(9) {
        let row = &PRODUCT_COUNT[((u[i].code() as usize) << 7) & 0x3F80..][..128];
        for (c, &mj) in columns[i..i + 10].iter_mut().zip(&ms) {
            *c += row[mj] as u32;
        }
    }
    // The columns read upwards with their carries, each units count to its code.
    let mut codes = [0u8; 20];
    let mut carry = 0usize;
    for (code, c) in codes.iter_mut().zip(&columns) {
        let e = COLUMN[(*c as usize + carry) & 1023];
        carry = (e >> 8) as usize;
        *code = e as u8 & 0x7F;
    }
    let digits = |at: usize| -> Digits {
        let mut d = [0u8; 10];
        d.copy_from_slice(&codes[at..at + 10]);
        d.map(Digit::from_code)
    };
    (digits(10), digits(0))
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::Word;

    fn digits(v: u64) -> Digits {
        *Word::from_magnitude(false, v).unwrap().digits()
    }

    fn value(d: &Digits) -> u128 {
        Word::from_digits(*d, false).magnitude().unwrap() as u128
    }

    #[test]
    fn products_are_exact() {
        let vals = [
            0u64,
            1,
            9,
            10,
            99,
            9_999_999_999,
            1_234_567_891,
            5_000_000_000,
            987_654_321,
            1_111_111_111,
            9_090_909_090,
            4_999_999_999,
            3_141_592_600,
        ];
        for &a in &vals {
            for &b in &vals {
                let (hi, lo) = product(&digits(a), &digits(b));
                let got = value(&hi) * 10_000_000_000 + value(&lo);
                assert_eq!(got, a as u128 * b as u128, "{a} × {b}");
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn products_of_any_digits_are_exact(
            a in proptest::array::uniform10(0u8..10),
            b in proptest::array::uniform10(0u8..10),
            zeros in 0usize..10,
        ) {
            // Zero runs at either end (narrower factors, FMP's mantissas).
            let mut a = a;
            for d in a.iter_mut().take(zeros) {
                *d = 0;
            }
            let (u, m) = (a.map(Digit::from_value), b.map(Digit::from_value));
            let (hi, lo) = product(&u, &m);
            let got = value(&hi) * 10_000_000_000 + value(&lo);
            proptest::prop_assert_eq!(got, value(&u) * value(&m));
        }
    }

    #[test]
    fn the_count_table_is_the_line_table() {
        use crate::digit::CODES;
        for a in 0..10usize {
            for b in 0..10usize {
                let i = (CODES[a] as usize) << 7 | CODES[b] as usize;
                assert_eq!(PRODUCT_COUNT[i] as usize, a * b);
                let e = PRODUCT[i];
                assert_eq!(e as u8 & 0x7F, CODES[a * b % 10]);
                assert_eq!((e >> 7) as u8 & 0x7F, CODES[a * b / 10]);
            }
        }
        assert_eq!(PRODUCT_COUNT.iter().filter(|&&c| c != 0).count(), 81);
    }
}
