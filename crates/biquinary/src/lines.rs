//! The line logic of one bi-quinary digit position and the adder tables generated from it at
//! compile time.
//!
//! * Addition: the **quinary** ring of the augend is rotated by the addend's quinary position
//!   (and one more step for a carry in): two one-hot rings combine by a product of powers of
//!   two, i.e. a shift; if the ring passes its 4-line it *wraps* back to line 0 and emits a
//!   "five". The **bi** line toggles once per five seen (the two bi-5 lines and the wrap): an
//!   odd number of fives leaves bi-5 on, two or more carry into the next position.
//! * Nine's complement: the two bi lines swap and the quinary ring is mirrored (q ↔ 4 − q).
//!
//! Tables hold entries only for pairs of valid codes (zeros elsewhere), so a missed validity
//! check can give a wrong digit but never a panic.

use crate::digit::{CODES, VALUE_OF_CODE};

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
pub(crate) const GENERATE: u16 = 1 << 14;
pub(crate) const PROPAGATE: u16 = 1 << 15;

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
pub(crate) static ADD: [u16; 1 << 14] = {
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
pub(crate) static SUB: [u16; 1 << 14] = {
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
pub(crate) static SUCC: [u8; 128] = {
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

/// `PRODUCT[a << 7 | b]`: one position of a × b: bits 0–6 the code of the product's units
/// digit, bits 7–13 that of its tens digit. Generated from the line adder: `a` added to itself
/// `b` times, the carries counted in the tens digit (so the table holds nothing the lines do not
/// give).
pub(crate) static PRODUCT: [u16; 1 << 14] = {
    let mut t = [0u16; 1 << 14];
    let mut a = 0;
    while a < 128 {
        let mut b = 0;
        while b < 128 {
            if is_valid_code(a as u8) && is_valid_code(b as u8) {
                let (mut units, mut tens) = (CODES[0], CODES[0]);
                let mut k = 0;
                while k < VALUE_OF_CODE[b] {
                    let (s, c) = add_lines(units, a as u8, 0);
                    units = s;
                    if c != 0 {
                        tens = add_lines(tens, CODES[0], 1).0;
                    }
                    k += 1;
                }
                t[a << 7 | b] = units as u16 | (tens as u16) << 7;
            }
            b += 1;
        }
        a += 1;
    }
    t
};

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
}
