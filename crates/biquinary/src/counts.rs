//! Numbers of up to sixteen digits held as digit counts, one count (0–9) in every four bits
//! of a `u64` (position 1 lowest), for the inside of the multiply, divide and floating-point
//! operations.
//!
//! The 650 multiplies and divides by adding or subtracting over and over and counting; the
//! counts are digits. Here the counts are the working form between reading an operation's
//! operands from their bi-quinary codes and writing its result as codes again: a comparison of
//! two numbers is one comparison of the `u64`s (every position is below 10, so they order as
//! the numbers do), a shift by one place is a shift by four bits, an addition is one `u64`
//! addition whose carries between positions are the decimal carries (each position biased by
//! 6, so that one reaching 10 carries into the next, then the bias taken off the positions that
//! did not carry), and a product is formed by rows of digit products ([`product`]).
//!
//! * divide (DIV, DVR, FDV): each quotient digit is the number of the divisor's multiples the
//!   partial remainder reaches, its multiple subtracted once;
//! * multiply (MPY with a zero lower half, FMP): the product by rows, the additions counted;
//! * FAD and its kin: alignment, sum and normalisation on the mantissas' counts.
//!
//! Digits enter from their codes and leave as codes again ([`from_codes`], [`to_codes`]); the
//! caller validity-checks them first, as everywhere in this crate (an invalid code would give a
//! wrong count, never a panic). Nothing outside one operation sees a count.

use crate::adder::{pack, Digits};
use crate::digit::{digits_from_lanes, CODES};

/// The code of a count 0..=15 (counts are below 10; above, the code of the count mod 10).
const CODE_OF_COUNT: [u8; 16] = {
    let mut t = [0u8; 16];
    let mut v = 0;
    while v < 16 {
        t[v] = CODES[v % 10];
        v += 1;
    }
    t
};

/// One in every position.
const ONES: u64 = 0x1111_1111_1111_1111;

/// The mask of the low `n` positions (n ≤ 15).
#[inline(always)]
pub(crate) const fn low(n: u32) -> u64 {
    (1u64 << (4 * n)) - 1
}

/// Eight code bytes to the eight counts in one byte each: five for the bi-5 line plus the place
/// of the quinary line.
#[inline(always)]
fn byte_counts(x: u64) -> u64 {
    const B: u64 = 0x0101_0101_0101_0101;
    let line = |k: u32| (x >> k) & B;
    // bit 1 = bi-5, bits 2..=6 = quinary 0..=4
    let (q1, q2, q3, q4) = (line(3), line(4), line(5), line(6));
    line(1) * 5 + (q1 | q3) + ((q2 | q3) << 1) + (q4 << 2)
}

/// Eight bytes (each below 16) to eight positions of four bits.
#[inline(always)]
fn pack_bytes(x: u64) -> u64 {
    let x = (x | x >> 4) & 0x00FF_00FF_00FF_00FF;
    let x = (x | x >> 8) & 0x0000_FFFF_0000_FFFF;
    (x | x >> 16) & 0xFFFF_FFFF
}

/// Eight positions of four bits to eight bytes.
#[inline(always)]
fn unpack_bytes(x: u64) -> u64 {
    let x = (x | x << 16) & 0x0000_FFFF_0000_FFFF;
    let x = (x | x << 8) & 0x00FF_00FF_00FF_00FF;
    (x | x << 4) & 0x0F0F_0F0F_0F0F_0F0F
}

/// The counts of ten digit codes (valid codes: one bi and one quinary line each), all ten
/// positions at once.
#[inline(always)]
pub(crate) fn from_codes(d: &Digits) -> u64 {
    let (lo, hi) = pack(d);
    pack_bytes(byte_counts(lo)) | pack_bytes(byte_counts(hi as u64)) << 32
}

/// The ten low counts as digit codes.
#[inline(always)]
pub(crate) fn to_codes(c: u64) -> Digits {
    let lo = unpack_bytes(c & 0xFFFF_FFFF);
    let hi = unpack_bytes((c >> 32) & 0xFF);
    let code = |x: u64, i: u32| (CODE_OF_COUNT[(x >> (8 * i)) as usize & 0xF] as u64) << (8 * i);
    let lo = (0..8).fold(0u64, |acc, i| acc | code(lo, i));
    digits_from_lanes(lo, (code(hi, 0) | code(hi, 1)) as u16)
}

/// `a + b + carry_in` over the low `n` positions (both below 10^n): (sum mod 10^n, carry out).
/// Every position is biased by 6, so that one reaching 10 carries into the next; the bias is
/// then taken off the positions that did not carry.
#[inline(always)]
pub(crate) fn add(a: u64, b: u64, carry_in: bool, n: u32) -> (u64, bool) {
    let biased = a + (ONES & low(n)) * 6;
    let s = biased + b + carry_in as u64;
    // The carry into each bit, and so out of each position (into the next one's low bit).
    let carries = s ^ biased ^ b;
    let out = carries >> 4 & ONES & low(n);
    let kept = (ONES & low(n)) & !out;
    let s = s - kept * 6;
    (s & low(n), (s >> (4 * n)) & 1 != 0)
}

/// `a − b` over the low `n` positions by adding the nines' complement and one:
/// (difference mod 10^n, `true` when nothing was borrowed, i.e. a ≥ b).
#[inline(always)]
pub(crate) fn sub(a: u64, b: u64, n: u32) -> (u64, bool) {
    add(a, (ONES & low(n)) * 9 - b, true, n)
}

/// The sum of the sixteen positions' counts.
#[inline(always)]
pub(crate) fn digit_sum(c: u64) -> u32 {
    // pairs of positions into bytes (each at most 18), then the bytes summed by a multiply
    let bytes = (c & 0x0F0F_0F0F_0F0F_0F0F) + ((c >> 4) & 0x0F0F_0F0F_0F0F_0F0F);
    (bytes.wrapping_mul(0x0101_0101_0101_0101) >> 56) as u32
}

/// `t / 10` for t below 16,384, by a multiplication (a short step in a product's carry chain).
#[inline(always)]
fn tenth(t: usize) -> usize {
    (t * 6554) >> 16
}

/// `t / 100` for t below 43,690, by a multiplication.
#[inline(always)]
fn hundredth(t: usize) -> usize {
    (t * 5243) >> 19
}

/// Ten counts spread sixteen bits apart: positions 1–8 in the `u128`, 9–10 in the `u64`.
#[inline(always)]
fn spread16(c: u64) -> (u128, u64) {
    let bytes = unpack_bytes(c & 0xFFFF_FFFF) as u128;
    let b = (bytes | bytes << 32) & 0x0000_0000_FFFF_FFFF_0000_0000_FFFF_FFFF;
    let b = (b | b << 16) & 0x0000_FFFF_0000_FFFF_0000_FFFF_0000_FFFF;
    let lanes = (b | b << 8) & 0x00FF_00FF_00FF_00FF_00FF_00FF_00FF_00FF;
    let top = (c >> 32) & 0xFF;
    (lanes, (top & 0xF) | (top >> 4) << 16)
}

/// The product of two ten-digit numbers (valid counts) as twenty counts.
///
/// Long multiplication by rows: for each multiplier digit, the multiplicand's counts (sixteen
/// bits apart) times that digit's count form the row's ten digit products at once (each at
/// most 81, so none reaches the next product's bits), added into the columns one place up per
/// row (a column sums at most ten products); the columns are then read upwards with their
/// carries, as the 650's counters carry. Rows and columns stay in registers (a row stored and
/// read back one column further on cost more than its arithmetic).
#[inline(always)]
pub(crate) fn product(u: u64, m: u64) -> u128 {
    let (m_lo, m_hi) = spread16(m);
    // The columns, sixteen bits each: 0–7 in columns[0], 8–15 in [1], 16–23 in [2].
    let mut columns = [0u128; 3];
    // `value` (sixteen-bit lanes) added `lane` lanes up.
    let mut add_at = |value: u128, lane: usize| {
        let (word, within) = (lane / 8, lane % 8);
        if within == 0 {
            columns[word] += value;
        } else {
            columns[word] += value << (16 * within);
            if word < 2 {
                columns[word + 1] += value >> (128 - 16 * within);
            }
        }
    };
    macro_rules! rows {
        ($($i:literal)*) => {$(
            let digit = ((u >> (4 * $i)) & 0xF) as u128;
            add_at(m_lo * digit, $i);
            add_at(m_hi as u128 * digit, $i + 8);
        )*};
    }
    rows!(0 1 2 3 4 5 6 7 8 9);
    // The columns read upwards two at a time (column k and ten times column k + 1, at most
    // 8,910) with the carry of the pair below: the carry chain has ten steps, not twenty.
    let column = |k: usize| (columns[k / 8] >> (16 * (k % 8))) as usize & 0xFFFF;
    let mut carry = 0usize;
    let mut pair = |k: usize| {
        let t = column(k) + 10 * column(k + 1) + carry;
        carry = hundredth(t);
        let r = t - 100 * carry;
        let tens = tenth(r);
        ((r - 10 * tens) | tens << 4) as u64
    };
    let mut lo = 0u64;
    for k in (0..16).step_by(2) {
        lo |= pair(k) << (4 * k);
    }
    let mut hi = 0u64;
    for k in (16..20).step_by(2) {
        hi |= pair(k) << (4 * (k - 16));
    }
    (hi as u128) << 64 | lo as u128
}

/// A divisor of up to ten digits (counts) ready for the quotient steps: its multiples
/// 0..=9 × d (eleven positions), each by one addition of two smaller ones, in four rounds
/// rather than eight (2d; 3d, 4d; 5d to 8d; 9d).
pub(crate) struct Divisor {
    multiples: [u64; 10],
}

impl Divisor {
    #[inline(always)]
    pub(crate) fn new(d: u64) -> Divisor {
        let sum = |a: u64, b: u64| add(a, b, false, 11).0;
        let m2 = sum(d, d);
        let (m3, m4) = (sum(m2, d), sum(m2, m2));
        let (m5, m6, m7, m8) = (sum(m4, d), sum(m3, m3), sum(m4, m3), sum(m4, m4));
        Divisor {
            multiples: [0, d, m2, m3, m4, m5, m6, m7, m8, sum(m8, d)],
        }
    }

    /// How many of the multiples 1..=9 × d are at most `a`: the quotient digit of `a` by d
    /// when `a` < 10 × d.
    #[inline(always)]
    fn quotient_digit(&self, a: u64) -> usize {
        // A search in four halvings over the multiples padded to sixteen (the padding is never
        // reached: a is below 10 × d); cheaper in time than nine comparisons summed.
        let m = |k: usize| if k < 10 { self.multiples[k] } else { u64::MAX };
        let mut q = 8 * (m(8) <= a) as usize;
        q += 4 * (m(q + 4) <= a) as usize;
        q += 2 * (m(q + 2) <= a) as usize;
        q + (m(q + 1) <= a) as usize
    }

    /// One quotient step on the 11-digit partial remainder `a`: (the quotient digit q, the
    /// remainder a − q × d), or `None` when ten or more subtractions would go (a ≥ 10 × d).
    #[inline(always)]
    pub(crate) fn step(&self, a: u64) -> Option<(u32, u64)> {
        // 10 × d: the divisor one place up
        if a >= self.multiples[1] << 4 {
            return None;
        }
        let q = self.quotient_digit(a);
        Some((q as u32, sub(a, self.multiples[q], 11).0))
    }
}

/// The 20-digit `upper:lower` (ten counts each) shifted one place left, the digit leaving the
/// upper kept as its 11th: the divide loops' shift.
#[inline(always)]
pub(crate) fn shift_left(upper: u64, lower: u64) -> (u64, u64) {
    (upper << 4 | (lower >> 36) & 0xF, (lower << 4) & low(10))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Word;

    fn counts(v: u64) -> u64 {
        from_codes(Word::from_magnitude(false, v).unwrap().digits())
    }

    fn number(c: u64) -> u64 {
        (0..16)
            .rev()
            .fold(0, |acc, i| acc * 10 + (c >> (4 * i) & 0xF))
    }

    #[test]
    fn the_quotient_digit_counts_the_multiples_reached() {
        for d in [1u64, 7, 99, 5_000_000_000, 9_999_999_999, 1_234_567_891] {
            let divisor = Divisor::new(counts(d));
            for (k, &mk) in divisor.multiples.iter().enumerate() {
                assert_eq!(number(mk), d * k as u64, "{k} × {d}");
            }
            for a in [0, 1, d - 1, d, d + 1, 5 * d - 1, 5 * d, 9 * d, 10 * d - 1] {
                let a11 = from_wide(a);
                assert_eq!(divisor.quotient_digit(a11) as u64, a / d, "{a} / {d}");
                let (q, r) = divisor.step(a11).unwrap();
                assert_eq!((q as u64, number(r)), (a / d, a % d), "{a} / {d}");
            }
            assert_eq!(divisor.step(from_wide(10 * d)), None);
        }
    }

    /// The counts of an eleven-digit number.
    fn from_wide(v: u64) -> u64 {
        (0..11).fold(0, |acc, i| acc | (v / 10u64.pow(i) % 10) << (4 * i))
    }

    #[test]
    fn a_tenth_and_a_hundredth_by_multiplication_are_exact_where_used() {
        for t in 0..16_384 {
            assert_eq!(tenth(t), t / 10, "{t}");
        }
        for t in 0..43_690 {
            assert_eq!(hundredth(t), t / 100, "{t}");
        }
    }

    #[test]
    fn codes_round_trip_for_every_digit_in_every_position() {
        for v in 0..10u64 {
            for pos in 0..10 {
                let x = v * 10u64.pow(pos);
                let c = counts(x);
                assert_eq!(number(c), x);
                assert_eq!(
                    to_codes(c),
                    *Word::from_magnitude(false, x).unwrap().digits()
                );
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn products_are_exact(
            a in 0u64..10_000_000_000,
            b in 0u64..10_000_000_000,
            low_zeros in 0u32..10,
        ) {
            // zero runs at the low end (FMP's mantissas)
            let a = a - a % 10u64.pow(low_zeros);
            let p = product(counts(a), counts(b));
            let wide = |c: u128| (0..32).rev().fold(0u128, |acc, i| acc * 10 + (c >> (4 * i) & 0xF));
            proptest::prop_assert_eq!(wide(p), a as u128 * b as u128);
        }

        #[test]
        fn additions_and_subtractions_are_decimal(
            a in 0u64..10_000_000_000,
            b in 0u64..10_000_000_000,
            carry_in: bool,
            nines in 0u32..=10,
        ) {
            // long carry chains: the low `nines` digits of a + b are 9s
            let m = 10u64.pow(nines);
            let b = b - b % m + (m - 1 - a % m);
            let (s, carry) = add(counts(a), counts(b), carry_in, 10);
            let t = a + b + carry_in as u64;
            proptest::prop_assert_eq!((number(s), carry), (t % 10_000_000_000, t >= 10_000_000_000));
            let (d, no_borrow) = sub(counts(a), counts(b), 10);
            proptest::prop_assert_eq!(
                (number(d), no_borrow),
                ((a + 10_000_000_000 - b) % 10_000_000_000, a >= b)
            );
            // eleven positions (a partial remainder with its 11th digit)
            let (a11, b11) = (counts(a) | 7 << 40, counts(b));
            let (d, no_borrow) = sub(a11, b11, 11);
            proptest::prop_assert_eq!((number(d), no_borrow), (70_000_000_000 + a - b, true));
            proptest::prop_assert_eq!(a.cmp(&b), counts(a).cmp(&counts(b)));
            let digit_sum = |mut v: u64| { let mut s = 0; while v > 0 { s += v % 10; v /= 10; } s as u32 };
            proptest::prop_assert_eq!(super::digit_sum(counts(a)), digit_sum(a));
        }
    }
}
