//! FAD/FSB/FAM/FSM/UFA on bi-quinary digits, in SIMH's order of steps and with its word-time
//! counts (MACHINE.md §2.8), except for the operand's sign: the real 653 negates / takes the
//! absolute value of the operand BEFORE the exponent-alignment exchange, so FSB, FAM and FSM are
//! right whatever the characteristics (SIMH applies them after the exchange, i.e. to the wrong
//! word when c(acc) > c(operand)).
//!
//! Characteristics (two digits) are read as small numbers for the control decisions (the 653's
//! characteristic comparison). The mantissas are read from their codes once, aligned, added and
//! normalised as digit counts ([`crate::counts`]: a shift by a place is a shift by four bits,
//! the leading zeros of the sum are counted at once) and written back as codes once.

use crate::accumulator::check_operand;
use crate::adder::ZEROS;
use crate::counts;
use crate::float::{AddKind, FloatOutcome};
use crate::{Accumulator, InvalidDigit, Word};

/// A mantissa ×100 as counts with the characteristic 0 ≤ c ≤ 99 in positions 2–1 (the
/// inverse of [`characteristic_of`]).
#[inline(always)]
pub(crate) fn with_characteristic(m: u64, c: i32) -> u64 {
    m | (c % 10) as u64 | ((c / 10) as u64) << 4
}

/// The normalising shift of a mantissa ×100 as counts (not zero) with the characteristic `c`:
/// a place left per leading zero, the characteristic down by one each, `per_place` word times
/// each, until the characteristic would go below 0 (then overflow and underflow are set). A
/// characteristic already below 0 (FMP, FDV) never meets that test: every zero goes.
#[inline(always)]
pub(crate) fn normalise(m: u64, c: i32, per_place: u32, out: &mut FloatOutcome) -> (u64, i32) {
    let zeros = (m.leading_zeros() - 24) / 4;
    let places = if c >= 0 { zeros.min(c as u32) } else { zeros };
    if zeros > places {
        out.overflow = true;
        out.underflow = true;
    }
    out.word_times += per_place * places;
    (m << (4 * places), c - places as i32)
}

/// The operand as the 653 presents it to the adder (sign handling before the exchange).
fn presented(dist: &Word, kind: AddKind) -> Word {
    match kind {
        AddKind::Add | AddKind::Unnormalized => *dist,
        AddKind::Subtract => dist.negated(),
        AddKind::AddAbsolute => dist.abs(),
        AddKind::SubtractAbsolute => dist.abs().negated(),
    }
}

/// A signed mantissa sum of magnitudes ×100, as counts: (sum, negative, carry out of the top).
#[inline(always)]
fn signed_sum(a: u64, a_neg: bool, v: u64, v_neg: bool) -> (u64, bool, bool) {
    if a_neg == v_neg {
        let (s, carry) = counts::add(a, v, false, 10);
        return (s, a_neg, carry);
    }
    let (d, no_borrow) = counts::sub(a, v, 10);
    if no_borrow {
        (d, a_neg, false)
    } else {
        // the ten's complement
        (counts::sub(0, d, 10).0, v_neg, false)
    }
}

/// 100 as counts: one unit in the mantissa's last place (position 3).
pub(crate) const UNIT_COUNT: u64 = 1 << 8;

/// Positions 2–1 (the characteristic's) of a number as counts.
pub(crate) const CHARACTERISTIC_COUNTS: u64 = 0xFF;

/// The characteristic (positions 2–1) of a word as counts.
#[inline(always)]
pub(crate) fn characteristic_of(c: u64) -> i32 {
    ((c >> 4 & 0xF) * 10 + (c & 0xF)) as i32
}

pub(crate) fn add(
    acc: &mut Accumulator,
    dist: &mut Word,
    kind: AddKind,
) -> Result<FloatOutcome, InvalidDigit> {
    check_operand(dist)?;
    acc.check()?;
    let mut out = FloatOutcome {
        word_times: 9,
        ..FloatOutcome::default()
    };
    let a = acc.upper();
    let v0 = presented(dist, kind);
    // Both words as counts, read once: characteristic in positions 2–1, mantissa above.
    let (ca, cv0) = (
        counts::from_codes(a.digits()),
        counts::from_codes(v0.digits()),
    );
    let k = characteristic_of(ca) - characteristic_of(cv0);
    // Step 2: alignment. `aligned` is the first term's mantissa ×100, aligned.
    let (mut a_neg, v, cv) = if k > 0 {
        (a.is_negative(), a, ca)
    } else {
        (a.is_negative(), v0, cv0)
    };
    let mut aligned = ca & !CHARACTERISTIC_COUNTS;
    if !(-8..=8).contains(&k) {
        if k > 8 {
            *dist = a;
        }
        aligned = 0;
        a_neg = false;
    } else if k != 0 {
        if k > 0 {
            *dist = a;
            aligned = cv0 & !CHARACTERISTIC_COUNTS;
            a_neg = v0.is_negative();
            out.word_times += 2;
        }
        // Shifted right |k| places (the digits leaving position 1 are dropped), rounded on
        // the digit that reached position 2.
        aligned >>= 4 * k.unsigned_abs();
        if (aligned >> 4) & 0xF >= 5 {
            aligned = counts::add(aligned, UNIT_COUNT, false, 10).0;
        }
        aligned &= !CHARACTERISTIC_COUNTS;
        out.word_times += 2 * k.unsigned_abs();
    }
    // Steps 3–4: the signed sum of the mantissas, characteristic of the larger.
    let v_neg = v.is_negative();
    if a_neg != v_neg {
        out.word_times += 4;
    }
    let mut c = characteristic_of(cv);
    let (mut m, negative, carry) = signed_sum(aligned, a_neg, cv & !CHARACTERISTIC_COUNTS, v_neg);
    // Step 5: a ninth digit: divide by 10 rounding half up.
    if carry {
        let dropped = (m >> 8) & 0xF;
        m = (m >> 4) & !CHARACTERISTIC_COUNTS | 1 << 36;
        if dropped >= 5 {
            m = counts::add(m, UNIT_COUNT, false, 10).0;
            out.word_times += 4;
        }
        c += 1;
        out.word_times += 4;
        if c > 99 {
            out.overflow = true;
            c = 0;
        }
    }
    // Step 6: a zero sum is the all-zero word.
    if m == 0 {
        *acc = Accumulator::ZERO;
        out.word_times += 2;
        return Ok(out);
    }
    // Step 8: normalise (not UFA): a place left per leading zero, the characteristic down by
    // one each, until it would go below 0 (underflow).
    if kind != AddKind::Unnormalized {
        (m, c) = normalise(m, c, 3, &mut out);
    }
    *acc = Accumulator {
        upper: counts::to_codes(with_characteristic(m, c)),
        lower: ZEROS,
        negative,
        valid: true,
    };
    Ok(out)
}
