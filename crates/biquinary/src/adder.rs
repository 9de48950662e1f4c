//! The ten-digit adder built from the one-position line logic of [`crate::lines`]: serial
//! add/subtract with carry, complements, zero and validity tests on the codes.
//!
//! The ten-digit operations look every position up independently (sum without and with carry,
//! "generate" = carries by itself, "propagate" = sum is 9) and then resolve all carries at once
//! with a carry-lookahead on two bit masks, as a parallel adder would; the carry into each
//! position selects the sum or its successor. Callers validity-check digits first.

use crate::digit::{digits_from_lanes, Digit};
use crate::lines::{ADD, GENERATE, PROPAGATE, SUB, SUCC};

/// The index of the code pair (a, b) in a 2^14-entry position table. Codes are 7-bit, so the
/// mask changes nothing; it lets the compiler drop the bounds check of every lookup.
#[inline(always)]
pub(crate) fn pair(a: Digit, b: Digit) -> usize {
    (((a.code() as usize) << 7) | b.code() as usize) & 0x3FFF
}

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
    if n >= 6 {
        return serial_full_call(table, a, b, carry_in);
    }
    if n == 1 {
        // One significant position (a counter's step, SU 1): when its carry is neutral the
        // other nine digits are a's.
        if let Some(units) = units_only(table, a[0], b[0], carry_in, neutral) {
            let mut r = *a;
            r[0] = units;
            return (r, neutral);
        }
    }
    let mut entries = [0u16; 10];
    let (mut generate, mut propagate) = (0u32, 0u32);
    for i in 0..n {
        let e = table[pair(a[i], b[i])];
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
        let e = table[pair(a[i], Digit::ZERO)];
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
///
/// The ten table entries are looked up independently; the bookkeeping on them is done four
/// entries at a time in 64-bit lanes (one 16-bit entry per lane): the generate and propagate
/// lines gathered into bit masks by one multiplication each, the lookahead on the masks, the
/// carry into each position spread back to its lane to choose between the sum without and with
/// carry, and the chosen codes packed into bytes.
#[inline(always)]
fn serial_full(table: &[u16; 1 << 14], a: &Digits, b: &Digits, carry_in: bool) -> (Digits, bool) {
    let e = |i: usize| table[pair(a[i], b[i])] as u64;
    let lanes = [
        e(0) | e(1) << 16 | e(2) << 32 | e(3) << 48,
        e(4) | e(5) << 16 | e(6) << 32 | e(7) << 48,
        e(8) | e(9) << 16,
    ];
    const LANE_BITS: u64 = 0x0001_0001_0001_0001;
    // Bit 16 i of x (i = 0..3) to bit 48 + i, then down to bit i: the partial products of the
    // multiplication land on distinct bits, so nothing carries into the four wanted ones.
    let gather =
        |x: u64| ((x & LANE_BITS).wrapping_mul(1 << 48 | 1 << 33 | 1 << 18 | 1 << 3) >> 48) as u32;
    let masks = |shift: u32| {
        gather(lanes[0] >> shift) | gather(lanes[1] >> shift) << 4 | gather(lanes[2] >> shift) << 8
    };
    let (generate, propagate) = (masks(14), masks(15));
    let either = generate | propagate;
    let carries = (either + generate + carry_in as u32) ^ either ^ generate;
    // Bit i of c (i = 0..3) to bit 16 i (again distinct partial products), as a lane mask.
    let spread = |c: u32| {
        ((c as u64 & 0xF).wrapping_mul(1 | 1 << 15 | 1 << 30 | 1 << 45) & LANE_BITS) * 0x7F
    };
    const CODE_LANES: u64 = 0x007F_007F_007F_007F;
    let pick = |x: u64, c: u32| {
        let without = x & CODE_LANES;
        let with = (x >> 7) & CODE_LANES;
        let r = without ^ ((without ^ with) & spread(c));
        // Four 16-bit lanes to four bytes.
        let t = (r | r >> 8) & 0x0000_FFFF_0000_FFFF;
        (t | t >> 16) & 0xFFFF_FFFF
    };
    let lo = pick(lanes[0], carries) | pick(lanes[1], carries >> 4) << 32;
    let hi = pick(lanes[2], carries >> 8) as u16;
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

/// a − b − borrow_in over ten positions by complement addition: (difference mod 10^10,
/// `true` when NO borrow left the top, i.e. a ≥ b + borrow_in).
#[inline]
pub(crate) fn sub10(a: &Digits, b: &Digits, borrow_in: bool) -> (Digits, bool) {
    serial(&SUB, a, b, !borrow_in, true)
}

/// A counter's step in place: `a += b` (`subtract` false) or `a −= b` (true) when `b` is
/// significant in its units position alone and no carry (or borrow) leaves the ten digits:
/// commonly only `a`'s units digit changes; a carry (borrow) out of the units runs through the
/// digits it passes ([`ripple_step`]). `false` (nothing done) when `b` is wider or the carry
/// (borrow) would leave the top, for the full adder (overflow, recomplement).
#[inline(always)]
pub(crate) fn units_step(a: &mut Digits, b: &Digits, subtract: bool) -> bool {
    let (lo, hi) = pack(b);
    if hi != ZERO_PACKED.1 || (lo ^ ZERO_PACKED.0) >> 8 != 0 {
        return false;
    }
    let table: &[u16; 1 << 14] = if subtract { &SUB } else { &ADD };
    // A subtraction adds the nines' complement with a carry in; its carry out is "no borrow".
    match units_only(table, a[0], b[0], subtract, subtract) {
        Some(units) => {
            a[0] = units;
            true
        }
        None => ripple_step(table, a, b[0], subtract),
    }
}

/// [`units_step`] when a carry (a borrow, `subtract`) leaves the units position: it passes
/// through the 9s (0s) above it, which become 0s (9s), to the first other digit, which goes up
/// (down) by one, as the serial adder's positions with a zero operand digit would have it;
/// `false` (nothing done) when every digit above the units passes it on, so that it would leave
/// the top. Out of line: one counter step in ten.
#[inline(never)]
fn ripple_step(table: &[u16; 1 << 14], a: &mut Digits, b0: Digit, subtract: bool) -> bool {
    let (through, passed) = if subtract {
        (Digit::ZERO, Digit::NINE)
    } else {
        (Digit::NINE, Digit::ZERO)
    };
    let Some(stop) = (1..10).find(|&i| a[i] != through) else {
        return false;
    };
    // The units with the carry (borrow) that leaves them.
    let e = table[pair(a[0], b0)];
    a[0] = Digit::from_code((e >> (7 * subtract as u16)) as u8 & 0x7F);
    a[1..stop].fill(passed);
    // The position the carry (borrow) stops at: + 0 with a carry in (subtracting: + 9, the
    // complement of 0, without the carry in that would mean "no borrow").
    let e = table[pair(a[stop], Digit::ZERO)];
    a[stop] = Digit::from_code((e >> (7 * !subtract as u16)) as u8 & 0x7F);
    true
}

/// The units position of `a + b + carry_in` through `table` when the carry out of it is
/// `neutral` (then no other position changes), `None` otherwise.
#[inline(always)]
fn units_only(
    table: &[u16; 1 << 14],
    a: Digit,
    b: Digit,
    carry_in: bool,
    neutral: bool,
) -> Option<Digit> {
    let e = table[pair(a, b)];
    let carry = e & GENERATE != 0 || (carry_in && e & PROPAGATE != 0);
    (carry == neutral).then(|| Digit::from_code((e >> (7 * carry_in as u16)) as u8 & 0x7F))
}

/// `a += b + carry_in` in place; returns the carry out. Written whole into `a` (the ten digits
/// are assembled in registers and stored as two wide writes). Inlined: out of line it cost
/// more instructions and no less CPU time (measured on the countdown loop).
#[inline]
pub(crate) fn add10_assign(a: &mut Digits, b: &Digits, carry_in: bool) -> bool {
    let (r, carry) = serial(&ADD, a, b, carry_in, false);
    *a = r;
    carry
}

/// `a −= b + borrow_in` in place; returns `true` when no borrow left the top.
#[inline]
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
    let e = ADD[pair(a, b)];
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
pub(crate) fn pack(a: &Digits) -> (u64, u16) {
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

/// The lines of each code byte rearranged so that the bytes order as the digits do: the bi-5
/// line above the five quinary lines (a digit with bi-5 on is larger than any without, and
/// within one bi line the higher quinary line is the larger digit). This is how a comparator on
/// the lines decides, all positions at once; it is not a conversion to numbers.
#[inline(always)]
fn ranks(x: u64, ones: u64) -> u64 {
    ((x << 5) & (ones * 0x40)) | ((x >> 2) & (ones * 0x1F))
}

/// The comparator's key of the 11-digit number `top:a` (valid codes): keys order as the
/// numbers do (see [`ranks`]); a number compared many times keeps its key.
#[inline]
pub(crate) fn key11(top: Digit, a: &Digits) -> (u64, u64) {
    const ONES: u64 = 0x0101_0101_0101_0101;
    let (lo, hi) = pack(a);
    (
        ranks(((top.code() as u64) << 16) | hi as u64, 0x01_0101),
        ranks(lo, ONES),
    )
}

/// Compare the 11-digit numbers `a11:a` and `b11:b` (valid codes), high order first.
#[cfg(test)]
pub(crate) fn compare11(a11: Digit, a: &Digits, b11: Digit, b: &Digits) -> std::cmp::Ordering {
    key11(a11, a).cmp(&key11(b11, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::digit::CODES;
    use crate::lines::complement_lines;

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

    /// Position by position with the one-digit adder: the reference for the ten-digit forms.
    fn ripple(a: &Digits, b: &Digits, carry_in: bool) -> (Digits, bool) {
        let mut r = ZEROS;
        let mut carry = carry_in;
        for i in 0..10 {
            (r[i], carry) = add_digit(a[i], b[i], carry);
        }
        (r, carry)
    }

    fn digits_of(v: &[u8; 10]) -> Digits {
        v.map(Digit::from_value)
    }

    proptest::proptest! {
        #[test]
        fn wide_addition_agrees_with_the_ripple(
            a in proptest::array::uniform10(0u8..10),
            b in proptest::array::uniform10(0u8..10),
            nines in 0usize..=10,
            carry_in: bool,
        ) {
            // Long carry chains: the low `nines` positions of a + b sum to 9.
            let mut b = b;
            for i in 0..nines {
                b[i] = 9 - a[i];
            }
            let (a, b) = (digits_of(&a), digits_of(&b));
            proptest::prop_assert_eq!(serial_full(&ADD, &a, &b, carry_in), ripple(&a, &b, carry_in));
            proptest::prop_assert_eq!(add10(&a, &b, carry_in), ripple(&a, &b, carry_in));
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(4000))]

        /// A counter's step with the carry (borrow) running on: it applies exactly when the full
        /// adder's carry (borrow) does not leave the top, and then gives the full adder's digits.
        #[test]
        fn a_counters_step_with_a_ripple_is_the_full_addition(
            a in proptest::array::uniform10(0u8..10),
            b0 in 0u8..10,
            run in 0usize..=10,
            subtract: bool,
        ) {
            // A run of the digits a carry (borrow) passes, above the units.
            let mut a = a;
            for d in a.iter_mut().skip(1).take(run) {
                *d = if subtract { 0 } else { 9 };
            }
            let (a, b) = (digits_of(&a), digits_of(&[b0, 0, 0, 0, 0, 0, 0, 0, 0, 0]));
            let (full, carry) = if subtract { sub10(&a, &b, false) } else { add10(&a, &b, false) };
            // add10's carry is the overflow; sub10's is "no borrow" out of the top
            let leaves_the_top = carry != subtract;
            let mut stepped = a;
            let applies = units_step(&mut stepped, &b, subtract);
            proptest::prop_assert_eq!(applies, !leaves_the_top);
            proptest::prop_assert_eq!(stepped, if applies { full } else { a });
        }
    }

    #[test]
    fn a_counters_step_is_the_full_addition_where_it_applies() {
        for a0 in 0..10u8 {
            for b0 in 0..10u8 {
                for subtract in [false, true] {
                    let a = digits_of(&[a0, 3, 9, 0, 0, 0, 0, 0, 0, 7]);
                    let b = digits_of(&[b0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
                    let mut stepped = a;
                    let full = if subtract {
                        sub10(&a, &b, false)
                    } else {
                        add10(&a, &b, false)
                    };
                    // the 3 above the units stops any carry (borrow): it always applies
                    assert!(
                        units_step(&mut stepped, &b, subtract),
                        "{a0} {b0} {subtract}"
                    );
                    assert_eq!(stepped, full.0, "{a0} {b0} {subtract}");
                }
            }
        }
        // a wider operand never takes the step
        let mut a = digits_of(&[5; 10]);
        assert!(!units_step(
            &mut a,
            &digits_of(&[1, 1, 0, 0, 0, 0, 0, 0, 0, 0]),
            false
        ));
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
