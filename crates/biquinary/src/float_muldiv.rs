//! FMP 39 and FDV 34 on bi-quinary digits, in SIMH's order of steps and with its word-time
//! counts (MACHINE.md §2.8). FMP forms the product of the mantissas by rows of digit products
//! ([`crate::counts::product`], the additions the 650 makes counted), or with a lower half
//! left over by the fixed-point loop of [`crate::muldiv`]; FDV finds each quotient digit
//! as the number of the divisor's multiples the partial remainder reaches and subtracts once,
//! counting the subtractions the 650 makes, on digit counts ([`crate::counts`]) unless a step
//! would go ten times or carry out of the lower half (an unnormalised divisor, a non-zero
//! lower), which the literal loop does one subtraction at a time. Both end in the common
//! round-and-normalise step.
//!
//! As in SIMH, the lower accumulator is not cleared first: a non-zero lower half perturbs the
//! result (in practice it is 0). Two points MACHINE.md leaves open are decided here: the FDV
//! quotient step "add 10 to the lower" carries into the upper like any accumulator add, and the
//! normalising loop stops with underflow when the characteristic is exactly 0 (as FAD's does);
//! a characteristic that is already negative is only caught by the final wrap.

use crate::accumulator::check_operand;
use crate::adder::{add10, increment10, is_zero10, pred_digit, sub10, Digits, ZEROS};
use crate::counts;
use crate::float::{FloatDivideError, FloatOutcome};
use crate::float_add::{
    characteristic_of, normalise, with_characteristic, CHARACTERISTIC_COUNTS, UNIT_COUNT,
};
use crate::muldiv::Multiples;
use crate::{Accumulator, Digit, InvalidDigit, Word};

/// 10: one unit in position 2 (the FDV quotient step).
const TEN: Digits = {
    let mut d = ZEROS;
    d[1] = Digit::from_value(1);
    d
};

/// The round-and-normalise step shared by FMP and FDV on the 20-digit accumulator as counts
/// (upper half in positions 11–20): the final accumulator, its lower cleared.
fn round_and_normalise(
    mut acc: u128,
    mut c: i32,
    negative: bool,
    out: &mut FloatOutcome,
) -> Accumulator {
    if acc >> 76 == 0 {
        // position 20 is zero: the whole accumulator one place left
        acc = (acc << 4) & ((1u128 << 80) - 1);
        if c == 0 {
            out.overflow = true;
            out.underflow = true;
        }
        c -= 1;
        out.word_times += 2;
    }
    let mut m = (acc >> 40) as u64;
    if (m >> 4) & 0xF >= 5 {
        let (r, carry) = counts::add(m, UNIT_COUNT, false, 10);
        m = r;
        if carry {
            // 99999999 + 1: shift right, the mantissa becomes 10000000.
            m = 1 << 36;
            c += 1;
            out.word_times += 2;
        }
    }
    m &= !CHARACTERISTIC_COUNTS;
    if m != 0 {
        (m, c) = normalise(m, c, 2, out);
    }
    if c < 0 {
        c += 100;
        out.overflow = true;
        out.underflow = true;
    } else if c > 99 {
        c -= 100;
        out.overflow = true;
    }
    if m == 0 {
        Accumulator::ZERO
    } else {
        Accumulator {
            upper: counts::to_codes(with_characteristic(m, c)),
            lower: ZEROS,
            negative,
            valid: true,
        }
    }
}

/// The accumulator's twenty digits as counts (upper half in positions 11–20).
fn counts20(acc: &Accumulator) -> u128 {
    (counts::from_codes(&acc.upper) as u128) << 40 | counts::from_codes(&acc.lower) as u128
}

pub(crate) fn multiply(acc: &mut Accumulator, dist: &Word) -> Result<FloatOutcome, InvalidDigit> {
    check_operand(dist)?;
    acc.check()?;
    let mut out = FloatOutcome {
        word_times: 9,
        ..FloatOutcome::default()
    };
    let a = acc.upper();
    let (ca, cb) = (
        counts::from_codes(a.digits()),
        counts::from_codes(dist.digits()),
    );
    // the mantissas ×100
    let (ma, mb) = (ca & !CHARACTERISTIC_COUNTS, cb & !CHARACTERISTIC_COUNTS);
    if ma == 0 || mb == 0 {
        *acc = Accumulator::ZERO;
        return Ok(out);
    }
    let c = characteristic_of(ca) + characteristic_of(cb) - 50;
    let negative = a.is_negative() != dist.is_negative();
    let product = if is_zero10(&acc.lower) {
        // the product by rows, the additions counted (the multiplier's digit sum)
        out.word_times += 20 + 18 * counts::digit_sum(ma);
        counts::product(ma, mb)
    } else {
        // a lower half left over enters the shift-and-add loop
        acc.upper = counts::to_codes(ma);
        let mo = acc.multiply_magnitudes(&counts::to_codes(mb));
        out.word_times += 20 + 18 * mo.additions;
        out.overflow |= mo.overflow;
        counts20(acc)
    };
    *acc = round_and_normalise(product, c, negative, &mut out);
    Ok(out)
}

/// Subtract `d` from the 11-digit `eleventh:upper` as often as it goes, adding 10 to the 20-digit
/// accumulator each time; returns the number of subtractions.
///
/// By digit when at most nine subtractions go and the tens added to the lower cannot carry out
/// of it (then nothing the subtractions do depends on the additions): q from the multiples,
/// one subtraction of q × d, 10 q added once. Otherwise literally, as below.
fn subtract_as_often(
    acc: &mut Accumulator,
    eleventh: &mut Digit,
    d: &Digits,
    multiples: &mut Multiples,
) -> u32 {
    if let Some(q) = multiples.quotient_digit(*eleventh, &acc.upper) {
        let mut tens = ZEROS;
        tens[1] = Digit::from_value(q as u8);
        let (lower, carry) = add10(&acc.lower, &tens, false);
        if !carry {
            if q > 0 {
                acc.upper = sub10(&acc.upper, multiples.get(q).0, false).0;
                acc.lower = lower;
            }
            *eleventh = Digit::ZERO;
            return q;
        }
    }
    subtract_one_by_one(acc, eleventh, d)
}

/// [`subtract_as_often`] literally: one subtraction at a time.
#[cold]
fn subtract_one_by_one(acc: &mut Accumulator, eleventh: &mut Digit, d: &Digits) -> u32 {
    if *eleventh == Digit::ZERO && is_zero10(&acc.lower) {
        return subtract_in_blocks(acc, d);
    }
    let mut n = 0;
    loop {
        let (r, no_borrow) = sub10(&acc.upper, d, false);
        if !no_borrow {
            let (e, had) = pred_digit(*eleventh);
            if !had {
                return n;
            }
            *eleventh = e;
        }
        let (l, carry) = add10(&acc.lower, &TEN, false);
        acc.lower = l;
        acc.upper = increment10(&r, carry).0;
        n += 1;
    }
}

/// The same repeated subtraction when nothing can carry into the upper (no 11th digit, lower
/// zero): `d` × 10^j is subtracted in blocks, highest j first, each block standing for 10^j of
/// the single subtractions (and adding 10^(j+1) to the lower). Identical result and count; it
/// only matters for an unnormalised divisor, where the count can reach 10^8.
fn subtract_in_blocks(acc: &mut Accumulator, d: &Digits) -> u32 {
    let width = (0..10)
        .rev()
        .find(|&i| d[i] != Digit::ZERO)
        .map_or(0, |i| i + 1);
    let mut n = 0u32;
    for j in (0..=10 - width.max(1)).rev() {
        let mut block = ZEROS;
        block[j..].copy_from_slice(&d[..10 - j]);
        let mut unit = ZEROS;
        if j + 1 < 10 {
            unit[j + 1] = Digit::from_value(1);
        }
        loop {
            let (r, no_borrow) = sub10(&acc.upper, &block, false);
            if !no_borrow {
                break;
            }
            acc.upper = r;
            acc.lower = add10(&acc.lower, &unit, false).0;
            n += 10u32.pow(j as u32);
        }
    }
    n
}

pub(crate) fn divide(acc: &mut Accumulator, dist: &Word) -> Result<FloatOutcome, FloatDivideError> {
    check_operand(dist)?;
    acc.check()?;
    let a = acc.upper();
    let (ca, cb) = (
        counts::from_codes(a.digits()),
        counts::from_codes(dist.digits()),
    );
    // The mantissas moved from positions 10–3 to 8–1.
    let (upper, divisor) = (ca >> 8, cb >> 8);
    if divisor == 0 {
        return Err(FloatDivideError::DivideByZero);
    }
    let mut out = FloatOutcome {
        word_times: 25,
        ..FloatOutcome::default()
    };
    if upper == 0 {
        *acc = Accumulator::ZERO;
        return Ok(out);
    }
    let c = characteristic_of(ca) - characteristic_of(cb) + 50;
    let negative = a.is_negative() != dist.is_negative();
    let lower = counts::from_codes(&acc.lower);
    let (quotient, times, raised) = match divide_by_counts(upper, lower, divisor) {
        Some(r) => r,
        None => {
            let (upper, divisor) = (counts::to_codes(upper), counts::to_codes(divisor));
            let (q, times, raised) = divide_step_by_step(acc, &upper, &divisor);
            (counts::from_codes(&q), times, raised)
        }
    };
    out.word_times += times;
    // the quotient in both halves (the upper takes the lower's copy)
    let both = (quotient as u128) << 40 | quotient as u128;
    *acc = round_and_normalise(both, c + raised as i32, negative, &mut out);
    Ok(out)
}

/// The quotient loop of [`divide`] literally, on the accumulator with `upper` as its upper
/// half: (the lower half at the end, the word times of the steps, whether the characteristic
/// goes up by one).
#[cold]
fn divide_step_by_step(
    acc: &mut Accumulator,
    upper: &Digits,
    divisor: &Digits,
) -> (Digits, u32, bool) {
    acc.upper = *upper;
    let mut eleventh = Digit::ZERO;
    let mut multiples = Multiples::new(divisor);
    let mut times = 0;
    for digit in 1..=10 {
        times += 18 * subtract_as_often(acc, &mut eleventh, divisor, &mut multiples);
        if digit == 10 {
            break;
        }
        if digit == 9 && acc.lower[9] != Digit::ZERO {
            return (acc.lower, times, true);
        }
        eleventh = acc.shift_left_digits(1);
        times += 2;
    }
    (acc.lower, times, false)
}

/// The quotient loop of [`divide`] with the partial remainder and the lower half as digit
/// counts ([`crate::counts`]): each step's quotient digit is the number of the divisor's
/// multiples the 11-digit partial remainder reaches, its multiple subtracted once and 10 × q
/// added to the lower once. (the lower half at the end, the word times of the steps, whether
/// the characteristic goes up by one); `None` (nothing done) when a step would take ten or more
/// subtractions or its tens would carry out of the lower half, which the literal loop of
/// [`subtract_as_often`] then makes one by one.
fn divide_by_counts(upper: u64, lower: u64, d: u64) -> Option<(u64, u32, bool)> {
    let divisor = counts::Divisor::new(d);
    let (mut a, mut l) = (upper, lower);
    let mut times = 0;
    for digit in 1..=10 {
        let (q, rest) = divisor.step(a)?;
        let (tens, carry) = counts::add(l, (q as u64) << 4, false, 10);
        if carry {
            return None;
        }
        (a, l) = (rest, tens);
        times += 18 * q;
        if digit == 10 {
            break;
        }
        if digit == 9 && l >> 36 != 0 {
            return Some((l, times, true));
        }
        (a, l) = counts::shift_left(a, l);
        times += 2;
    }
    Some((l, times, false))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn digits(v: u64) -> Digits {
        *Word::from_magnitude(false, v).unwrap().digits()
    }

    proptest::proptest! {
        /// Where the quotient loop by counts answers, it is the literal loop's answer (lower
        /// halves and unnormalised mantissas included; where it declines, the literal loop runs).
        #[test]
        fn the_loop_by_counts_is_the_literal_loop(
            a in 0u64..100_000_000,
            d in 1u64..100_000_000,
            lower in proptest::prop_oneof![proptest::strategy::Just(0u64), 0u64..10_000_000_000],
        ) {
            let (upper, divisor, lower) = (digits(a), digits(d), digits(lower));
            let c = |d: &Digits| counts::from_codes(d);
            if let Some(got) = divide_by_counts(c(&upper), c(&lower), c(&divisor)) {
                let mut acc = Accumulator { lower, ..Accumulator::ZERO };
                let (q, times, raised) = divide_step_by_step(&mut acc, &upper, &divisor);
                proptest::prop_assert_eq!(got, (counts::from_codes(&q), times, raised));
            } else {
                // declined only when a step would go ten times or its tens would leave the lower
                proptest::prop_assert!(a >= 10 * d || lower != ZEROS);
            }
        }
    }
}
