//! The 20-digit product of two ten-digit magnitudes formed by columns, for a multiply whose
//! lower half starts at zero (MPY after a reset-add, and FMP, whose lower is 0 in practice).
//!
//! The 650 (and SIMH) multiply by shifting the accumulator and adding the multiplicand as many
//! times as each multiplier digit says. When the lower half starts at zero nothing of that can
//! overflow or meet a multiplier digit still waiting in the upper (after k steps the partial
//! product is below 10^(10+k) and the waiting digits sit above it), so the result is exactly the
//! product of the two magnitudes; the caller still counts the additions (the timing).
//!
//! Here that product is formed as a long multiplication on paper is, but on the lines: every
//! digit pair u_i × m_j is looked up in the digit-product table (`lines::PRODUCT`, generated
//! from the line adder), its units digit goes into column i + j and its tens digit into a second
//! set of columns, each column summed with the one-position line adder (`lines::ADD`) into a sum
//! digit and a carry-count digit (stepped by `lines::STEP` on every carry, so the counts stay
//! bi-quinary codes). At most ten units (≤ 9) or ten tens (≤ 8) meet in a column, so each count
//! fits one digit. The four rows — units sums, units counts one place up, tens sums one place
//! up, tens counts two places up — are then added with the ten-digit adder. Each digit pair
//! costs two table additions, where the shift-and-add loop costs a ten-digit addition per
//! multiplier digit and another per multiple formed.

use crate::adder::{add10, add10_wide, pair, Digits, ZEROS};
use crate::digit::{Digit, CODES};
use crate::lines::{ADD, PRODUCT};

/// The code of a count 0..=15 (counts never exceed 9; above, the value mod 10 as
/// `Digit::from_value` gives it).
const COUNT_CODES: [u8; 16] = {
    let mut t = [0u8; 16];
    let mut v = 0;
    while v < 16 {
        t[v] = CODES[v % 10];
        v += 1;
    }
    t
};

/// The columns of one set: sum digits (codes) and how many carries left each column (a count,
/// entering the result as a digit one place up, as a quotient digit's count does in FDV).
/// 32 columns for 20 used, so that indexing by `k & 31` needs no bounds check.
struct Columns {
    sum: [u8; 32],
    count: [u8; 32],
}

impl Columns {
    const ZERO: Columns = Columns {
        sum: [Digit::ZERO.code(); 32],
        count: [0; 32],
    };

    /// Column `k` += digit code `d` (a carry out of the column is counted).
    #[inline(always)]
    fn add(&mut self, k: usize, d: u8) {
        let k = k & 31;
        let e = ADD[pair(Digit::from_code(self.sum[k]), Digit::from_code(d))];
        self.sum[k] = e as u8 & 0x7F;
        self.count[k] += (e >> 14) as u8 & 1;
    }

    /// The counts as digit codes (each at most 9: `CODES` indexed directly, without the
    /// reduction mod 10 of `Digit::from_value`).
    fn count_codes(&self) -> [u8; 20] {
        let mut c = [0u8; 20];
        for (k, code) in c.iter_mut().enumerate() {
            *code = COUNT_CODES[(self.count[k] & 15) as usize];
        }
        c
    }

    /// The sums' codes.
    fn sum_codes(&self) -> [u8; 20] {
        let mut c = [0u8; 20];
        c.copy_from_slice(&self.sum[..20]);
        c
    }
}

/// A row of 20 codes moved up `by` places (the digits shifted out at the top are zero: the
/// product has 20 digits), as two halves of digits.
#[inline(always)]
fn row(codes: &[u8; 20], by: usize) -> (Digits, Digits) {
    let mut d = [Digit::ZERO; 20];
    for k in by..20 {
        d[k] = Digit::from_code(codes[k - by]);
    }
    let mut lo = ZEROS;
    let mut hi = ZEROS;
    lo.copy_from_slice(&d[..10]);
    hi.copy_from_slice(&d[10..]);
    (lo, hi)
}

/// (lo, hi) += row, over 20 digits (no carry can leave the top: the sum is the product).
#[inline(always)]
fn add20(lo: &mut Digits, hi: &mut Digits, r: &(Digits, Digits)) {
    let (l, carry) = add10_wide(lo, &r.0, false);
    *lo = l;
    *hi = add10(hi, &r.1, carry).0;
}

/// u × m (valid digits, units first) as (upper, lower).
pub(crate) fn product(u: &Digits, m: &Digits) -> (Digits, Digits) {
    let zero = Digit::ZERO;
    let mut js = [0usize; 10];
    let mut n = 0;
    for (j, d) in m.iter().enumerate() {
        if *d != zero {
            js[n] = j;
            n += 1;
        }
    }
    let mut units = Columns::ZERO;
    let mut tens = Columns::ZERO;
    for (i, ui) in u.iter().enumerate() {
        if *ui == zero {
            continue;
        }
        for &j in &js[..n] {
            let e = PRODUCT[pair(m[j], *ui)];
            units.add(i + j, e as u8 & 0x7F);
            tens.add(i + j, (e >> 7) as u8 & 0x7F);
        }
    }
    let (mut lo, mut hi) = row(&units.sum_codes(), 0);
    add20(&mut lo, &mut hi, &row(&units.count_codes(), 1));
    add20(&mut lo, &mut hi, &row(&tens.sum_codes(), 1));
    add20(&mut lo, &mut hi, &row(&tens.count_codes(), 2));
    (hi, lo)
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
}
