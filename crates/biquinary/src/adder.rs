//! The digit adder: bi-quinary logic on the seven lines of two digits, tabulated at compile time,
//! and the ten-digit serial add/subtract built from it.
//!
//! One digit position adds two codes as the 650's adder does it on the lines, not on numbers:
//! * the **quinary** ring of the augend is rotated by the addend's quinary position (and one more
//!   step for a carry in). Two one-hot rings combine by a product of powers of two, i.e. a shift;
//!   if the ring passes its 4-line it *wraps* back to line 0 and emits a "five";
//! * the **bi** line toggles once per five seen: the two bi-5 lines and the quinary wrap. An odd
//!   number of fives leaves bi-5 on; two or more fives carry into the next position.
//!
//! Nine's complement swaps the two bi lines and mirrors the quinary ring (line q ↔ line 4 − q).
//!
//! The tables below are generated from those line rules by `const fn`s, so no table is built at
//! run time. The ten-digit operations look every position up independently (sum without carry,
//! "generate" = carries by itself, "propagate" = sum is 9) and then resolve all carries at once
//! with a carry-lookahead on two bit masks, as a parallel adder would; the carry into each
//! position selects the sum or its successor. Callers validity-check digits first: the tables
//! hold zeros for invalid codes, so a missed check cannot panic, only give a wrong digit.

use crate::digit::{digits_from_lanes, Digit, CODES, VALUE_OF_CODE};

/// Lines of one bi-quinary code: (bi-5 on, quinary one-hot 5 bits).
const fn lines(code: u8) -> (u8, u8) {
    ((code >> 1) & 1, (code >> 2) & 0x1F)
}

/// A code from a bi-5 flag and a quinary one-hot.
const fn code_of(bi_five: u8, quinary: u8) -> u8 {
    (if bi_five != 0 { 0b10 } else { 0b01 }) | (quinary << 2)
}

/// Add two codes and a carry on the lines: (sum code, carry out).
pub(crate) const fn add_lines(a: u8, b: u8, carry: u8) -> (u8, u8) {
    let (ba, qa) = lines(a);
    let (bb, qb) = lines(b);
    // Rotate a's quinary ring by b's position (one-hot × one-hot = one-hot at the sum).
    let ring = ((qa as u32) * (qb as u32)) << carry;
    let wrap = (ring >= 1 << 5) as u8;
    let q = if wrap != 0 { ring >> 5 } else { ring } as u8;
    let fives = ba + bb + wrap;
    (code_of(fives & 1, q), fives >> 1)
}

/// Nine's complement on the lines: swap bi, mirror the quinary ring.
pub(crate) const fn complement_lines(a: u8) -> u8 {
    let (b, q) = lines(a);
    let mut m = 0u8;
    let mut i = 0;
    while i < 5 {
        if q & (1 << i) != 0 {
            m |= 1 << (4 - i);
        }
        i += 1;
    }
    code_of(1 - b, m)
}

const fn is_valid_code(c: u8) -> bool {
    VALUE_OF_CODE[c as usize] != 0xFF
}

/// Entry layout of [`ADD`]/[`SUB`]: bits 0–6 the sum code without carry in, bits 7–13 the sum
/// code with a carry in, bit 14 "generate" (carries by itself), bit 15 "propagate" (the sum
/// without carry is 9, so a carry in passes through).
const GENERATE: u16 = 1 << 14;
const PROPAGATE: u16 = 1 << 15;

const fn entry(a: u8, b: u8) -> u16 {
    let (s, c) = add_lines(a, b, 0);
    let (s1, _) = add_lines(a, b, 1);
    let mut e = s as u16 | (s1 as u16) << 7;
    if c != 0 {
        e |= GENERATE;
    }
    if s == CODES[9] {
        e |= PROPAGATE;
    }
    e
}

/// `ADD[a << 7 | b]`: one position of a + b.
static ADD: [u16; 1 << 14] = {
    let mut t = [0u16; 1 << 14];
    let mut a = 0;
    while a < 128 {
        let mut b = 0;
        while b < 128 {
            if is_valid_code(a as u8) && is_valid_code(b as u8) {
                t[a << 7 | b] = entry(a as u8, b as u8);
            }
            b += 1;
        }
        a += 1;
    }
    t
};

/// `SUB[a << 7 | b]`: one position of a + (9 − b), i.e. complement subtraction.
static SUB: [u16; 1 << 14] = {
    let mut t = [0u16; 1 << 14];
    let mut a = 0;
    while a < 128 {
        let mut b = 0;
        while b < 128 {
            if is_valid_code(a as u8) && is_valid_code(b as u8) {
                t[a << 7 | b] = entry(a as u8, complement_lines(b as u8));
            }
            b += 1;
        }
        a += 1;
    }
    t
};

/// `SUCC[c]`: the code one above `c` (9 wraps to 0): the carry-in selection.
static SUCC: [u8; 128] = {
    let mut t = [0u8; 128];
    let mut c = 0;
    while c < 128 {
        if is_valid_code(c as u8) {
            t[c] = add_lines(c as u8, CODES[0], 1).0;
        }
        c += 1;
    }
    t
};

/// Ten digits, units first.
pub(crate) type Digits = [Digit; 10];

/// Ten zero digits.
pub(crate) const ZEROS: Digits = [Digit::ZERO; 10];

/// The codes of ten digits.
#[inline(always)]
fn codes(a: &Digits) -> [u8; 10] {
    a.map(Digit::code)
}

/// Number of significant positions of `b` (0 when b is zero): above them b's digits are 0.
#[inline(always)]
fn significant(b: &Digits) -> usize {
    let (lo, hi) = pack(b);
    let hi = hi ^ ZERO_PACKED.1;
    if hi != 0 {
        return 10 - (hi.leading_zeros() / 8) as usize;
    }
    8 - ((lo ^ ZERO_PACKED.0).leading_zeros() / 8) as usize
}

/// Place code byte `code` at position index `i` of the two lanes.
#[inline(always)]
fn put(lo: &mut u64, hi: &mut u16, i: usize, code: u8) {
    if i < 8 {
        *lo |= (code as u64) << (8 * i);
    } else {
        *hi |= (code as u16) << (8 * (i - 8));
    }
}

/// Ten digits through one table with a carry in; returns the digits and the carry out.
///
/// Positions where b is significant go through the lookahead; above them b is 0 (its table
/// column is the 0 code), so a carry that is `neutral` (no carry for ADD, "no borrow" for SUB)
/// leaves a's digits as they are, and any other carry ripples only as far as it travels. The
/// result is the same as running all ten positions. The new digits are assembled in registers
/// and stored whole (byte stores followed by wide loads would stall the store forwarding).
#[inline(always)]
fn serial(
    table: &[u16; 1 << 14],
    a: &Digits,
    b: &Digits,
    carry_in: bool,
    neutral: bool,
) -> (Digits, bool) {
    let n = significant(b);
    if n >= 8 {
        return serial_full_call(table, a, b, carry_in);
    }
    let mut entries = [0u16; 10];
    let (mut generate, mut propagate) = (0u32, 0u32);
    for i in 0..n {
        let e = table[((a[i].code() as usize) << 7) | b[i].code() as usize];
        entries[i] = e;
        generate |= ((e >> 14) as u32 & 1) << i;
        propagate |= ((e >> 15) as u32) << i;
    }
    // Carry-lookahead: bit i of `carries` is the carry INTO position i.
    let either = generate | propagate;
    let carries = (either + generate + carry_in as u32) ^ either ^ generate;
    let (mut lo, mut hi) = (0u64, 0u16);
    for (i, e) in entries.iter().enumerate().take(n) {
        put(
            &mut lo,
            &mut hi,
            i,
            (e >> (7 * (carries >> i & 1))) as u8 & 0x7F,
        );
    }
    let mut carry = carries >> n & 1 != 0;
    let mut i = n;
    while i < 10 && carry != neutral {
        let e = table[((a[i].code() as usize) << 7) | CODES[0] as usize];
        put(&mut lo, &mut hi, i, (e >> (7 * carry as u16)) as u8 & 0x7F);
        carry = e & GENERATE != 0 || (carry && e & PROPAGATE != 0);
        i += 1;
    }
    // Positions below i were replaced; the rest are a's.
    let (alo, ahi) = pack(a);
    let keep_lo = if i >= 8 { 0 } else { !0u64 << (8 * i) };
    let keep_hi = if i >= 10 {
        0
    } else {
        !0u16 << (8 * i.saturating_sub(8))
    };
    (
        digits_from_lanes(alo & keep_lo | lo, ahi & keep_hi | hi),
        carry,
    )
}

/// [`serial_full`] out of line (keeps the common narrow case of `serial` small).
#[inline(never)]
fn serial_full_call(
    table: &[u16; 1 << 14],
    a: &Digits,
    b: &Digits,
    carry_in: bool,
) -> (Digits, bool) {
    serial_full(table, a, b, carry_in)
}

/// All ten positions through the lookahead, in straight-line code (a wide operand).
#[inline(always)]
fn serial_full(table: &[u16; 1 << 14], a: &Digits, b: &Digits, carry_in: bool) -> (Digits, bool) {
    let mut entries = [0u16; 10];
    let (mut generate, mut propagate) = (0u32, 0u32);
    for i in 0..10 {
        let e = table[((a[i].code() as usize) << 7) | b[i].code() as usize];
        entries[i] = e;
        generate |= ((e >> 14) as u32 & 1) << i;
        propagate |= ((e >> 15) as u32) << i;
    }
    let either = generate | propagate;
    let carries = (either + generate + carry_in as u32) ^ either ^ generate;
    let pick = |i: usize| ((entries[i] >> (7 * (carries >> i & 1))) & 0x7F) as u64;
    let mut lo = 0u64;
    for i in 0..8 {
        lo |= pick(i) << (8 * i);
    }
    let hi = (pick(8) | pick(9) << 8) as u16;
    (digits_from_lanes(lo, hi), carries >> 10 & 1 != 0)
}

/// a + b + carry_in over ten positions: (sum mod 10^10, carry out).
#[inline]
pub(crate) fn add10(a: &Digits, b: &Digits, carry_in: bool) -> (Digits, bool) {
    serial(&ADD, a, b, carry_in, false)
}

/// a + b + carry_in over all ten positions in straight-line code, for loops that add the same
/// wide operand many times (multiply).
#[inline]
pub(crate) fn add10_wide(a: &Digits, b: &Digits, carry_in: bool) -> (Digits, bool) {
    serial_full(&ADD, a, b, carry_in)
}

/// The number of significant positions of `b` (0 for zero).
#[inline]
pub(crate) fn width10(b: &Digits) -> usize {
    significant(b)
}

/// a − b − borrow_in over ten positions by complement addition: (difference mod 10^10,
/// `true` when NO borrow left the top, i.e. a ≥ b + borrow_in).
#[inline]
pub(crate) fn sub10(a: &Digits, b: &Digits, borrow_in: bool) -> (Digits, bool) {
    serial(&SUB, a, b, !borrow_in, true)
}

/// `a += b + carry_in` in place; returns the carry out. Written whole into `a` (out of line,
/// so the ten digits are stored as two wide writes that the next read can be served from).
#[inline(never)]
pub(crate) fn add10_assign(a: &mut Digits, b: &Digits, carry_in: bool) -> bool {
    let (r, carry) = serial(&ADD, a, b, carry_in, false);
    *a = r;
    carry
}

/// `a −= b + borrow_in` in place; returns `true` when no borrow left the top.
#[inline(never)]
pub(crate) fn sub10_assign(a: &mut Digits, b: &Digits, borrow_in: bool) -> bool {
    let (r, no_borrow) = serial(&SUB, a, b, !borrow_in, true);
    *a = r;
    no_borrow
}

/// `a := 10^10 − a` (ten's complement) in place.
#[inline(never)]
pub(crate) fn tens10_assign(a: &mut Digits) {
    *a = tens10(a);
}

/// `a := nine's complement of a` in place.
#[inline(never)]
pub(crate) fn nines10_assign(a: &mut Digits) {
    *a = nines10(a);
}

/// Nine's complement of every digit, on all lines at once: in each code byte the two bi lines
/// swap (bits 0 ↔ 1) and the quinary ring is mirrored (bits 2 ↔ 6, 3 ↔ 5, 4 stays), exactly
/// [`complement_lines`] done eight positions in parallel.
#[inline]
pub(crate) fn nines10(a: &Digits) -> Digits {
    #[inline(always)]
    fn lane(x: u64, ones: u64) -> u64 {
        let bit = |k: u32| ones << k;
        ((x >> 1) & bit(0))
            | ((x << 1) & bit(1))
            | ((x >> 4) & bit(2))
            | ((x >> 2) & bit(3))
            | (x & bit(4))
            | ((x << 2) & bit(5))
            | ((x << 4) & bit(6))
    }
    let (lo, hi) = pack(a);
    digits_from_lanes(
        lane(lo, 0x0101_0101_0101_0101),
        lane(hi as u64, 0x0101) as u16,
    )
}

/// Ten's complement (10^10 − a, mod 10^10).
#[inline]
pub(crate) fn tens10(a: &Digits) -> Digits {
    add10(&nines10(a), &ZEROS, true).0
}

/// a + 1 (`carry` true) over ten positions: (sum, carry out).
#[inline]
pub(crate) fn increment10(a: &Digits, carry: bool) -> (Digits, bool) {
    if !carry {
        return (*a, false);
    }
    add10(a, &ZEROS, true)
}

/// One position: a + b + carry on the lines, (sum, carry out).
#[inline]
pub(crate) fn add_digit(a: Digit, b: Digit, carry: bool) -> (Digit, bool) {
    let e = ADD[((a.code() as usize) << 7) | b.code() as usize];
    let s = (e >> (7 * carry as u16)) as u8 & 0x7F;
    let out = e & GENERATE != 0 || (carry && e & PROPAGATE != 0);
    (Digit::from_code(s), out)
}

/// The digit one above `d` (9 gives 0).
#[inline]
pub(crate) fn succ_digit(d: Digit) -> Digit {
    Digit::from_code(SUCC[d.code() as usize])
}

/// The digit one below `d` and whether no borrow was needed (`d` ≥ 1).
#[inline]
pub(crate) fn pred_digit(d: Digit) -> (Digit, bool) {
    add_digit(d, Digit::NINE, false)
}

/// The ten codes as one u64 (positions 1–8) and one u16 (positions 9–10).
#[inline(always)]
fn pack(a: &Digits) -> (u64, u16) {
    let b = codes(a);
    (
        u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
        u16::from_le_bytes([b[8], b[9]]),
    )
}

const ZERO_PACKED: (u64, u16) = (0x0505_0505_0505_0505, 0x0505);

/// True when all ten digits are the zero code.
#[inline(always)]
pub(crate) fn is_zero10(a: &Digits) -> bool {
    pack(a) == ZERO_PACKED
}

/// Bytes of a packed lane whose code is not exactly one bi and one quinary line (nonzero = bad).
#[inline(always)]
fn bad_bytes(x: u64, ones: u64) -> u64 {
    let high = x & (ones << 7);
    let bi = (x ^ (x >> 1)) & ones; // 1 where exactly one bi line is on
    let q = (x >> 2) & (ones * 0x1F);
    let t = (q | (ones << 7)).wrapping_sub(ones); // per byte 0x80 + q − 1, no cross-byte borrow
    let nonzero = t & (ones << 7); // 0x80 where q != 0
    let single = (t & (ones * 0x7F)) & q; // 0 where q is a power of two (or zero)
    high | (bi ^ ones) | (nonzero ^ (ones << 7)) | single
}

/// True when every digit is a valid code (a fast parallel check).
#[inline(always)]
pub(crate) fn all_valid10(a: &Digits) -> bool {
    let (lo, hi) = pack(a);
    (bad_bytes(lo, 0x0101_0101_0101_0101) | bad_bytes(hi as u64, 0x0101)) == 0
}

/// The highest invalid position (1..=10) and its code, if any.
pub(crate) fn first_invalid10(a: &Digits) -> Option<(u8, u8)> {
    (0..10)
        .rev()
        .find(|&i| !a[i].is_valid())
        .map(|i| (i as u8 + 1, a[i].code()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn val(c: u8) -> u8 {
        VALUE_OF_CODE[c as usize]
    }

    #[test]
    fn line_adder_matches_decimal_for_every_pair() {
        for a in 0..10u8 {
            for b in 0..10u8 {
                for c in 0..2u8 {
                    let (s, co) = add_lines(CODES[a as usize], CODES[b as usize], c);
                    assert_eq!(val(s) as u32, (a + b + c) as u32 % 10, "{a}+{b}+{c}");
                    assert_eq!(co as u32, (a + b + c) as u32 / 10);
                }
            }
        }
    }

    #[test]
    fn complement_is_nine_minus() {
        for a in 0..10u8 {
            assert_eq!(val(complement_lines(CODES[a as usize])), 9 - a);
        }
    }

    #[test]
    fn parallel_complement_agrees_with_the_line_rule() {
        for v in 0..10u8 {
            for pos in 0..10 {
                let mut d = [Digit::from_value(3); 10];
                d[pos] = Digit::from_value(v);
                let c = nines10(&d);
                assert_eq!(c[pos].code(), complement_lines(CODES[v as usize]));
                assert_eq!(c[(pos + 1) % 10].value(), Some(6));
            }
        }
    }

    #[test]
    fn parallel_validity_agrees_with_the_table() {
        for code in 0..128u8 {
            for pos in 0..10 {
                let mut d = ZEROS;
                d[pos] = Digit::from_code(code);
                assert_eq!(
                    all_valid10(&d),
                    Digit::from_code(code).is_valid(),
                    "{code:07b}"
                );
            }
        }
    }
}
