//! FAD/FSB/FAM/FSM/UFA on bi-quinary digits, in SIMH's order of steps and with its word-time
//! counts (MACHINE.md §2.8), except for the operand's sign: the real 653 negates / takes the
//! absolute value of the operand BEFORE the exponent-alignment exchange, so FSB, FAM and FSM are
//! right whatever the characteristics (SIMH applies them after the exchange, i.e. to the wrong
//! word when c(acc) > c(operand)).
//!
//! Characteristics (two digits) are read as small numbers for the control decisions (the 653's
//! characteristic comparison); every mantissa operation is digit-serial on the codes.

use crate::accumulator::check_operand;
use crate::adder::{add10, is_zero10, sub10, tens10, Digits, ZEROS};
use crate::float::{AddKind, FloatOutcome};
use crate::{Accumulator, Digit, InvalidDigit, Word};

/// 100: one unit in the mantissa's last place (position 3).
pub(crate) const UNIT: Digits = {
    let mut d = ZEROS;
    d[2] = Digit::from_value(1);
    d
};

/// The characteristic (digits 2–1) of already-checked digits.
#[inline]
pub(crate) fn characteristic(d: &Digits) -> i32 {
    (d[1].value().unwrap_or(0) * 10 + d[0].value().unwrap_or(0)) as i32
}

/// The digits with the characteristic 0 ≤ c ≤ 99 written into positions 2–1.
#[inline]
pub(crate) fn with_characteristic(mut d: Digits, c: i32) -> Digits {
    d[1] = Digit::from_value((c / 10) as u8);
    d[0] = Digit::from_value((c % 10) as u8);
    d
}

/// The mantissa ×100: positions 2–1 zeroed.
#[inline]
pub(crate) fn mantissa(d: &Digits) -> Digits {
    let mut m = *d;
    m[0] = Digit::ZERO;
    m[1] = Digit::ZERO;
    m
}

/// Shift the mantissa (positions 10–3) left one place; zero enters position 3.
#[inline]
pub(crate) fn mantissa_left(d: &mut Digits) {
    d.copy_within(2..9, 3);
    d[2] = Digit::ZERO;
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

/// A signed mantissa sum of magnitudes ×100: (digits, negative, carry out of the top).
fn signed_sum(a: &Digits, a_neg: bool, v: &Digits, v_neg: bool) -> (Digits, bool, bool) {
    if a_neg == v_neg {
        let (s, carry) = add10(a, v, false);
        return (s, a_neg, carry);
    }
    let (d, no_borrow) = sub10(a, v, false);
    if no_borrow {
        (d, a_neg, false)
    } else {
        (tens10(&d), v_neg, false)
    }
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
    let k = characteristic(a.digits()) - characteristic(v0.digits());
    // Step 2: alignment. `work` holds the aligned first term in its upper half.
    let mut work = *acc;
    let (mut a_neg, v) = (a.is_negative(), if k > 0 { a } else { v0 });
    if !(-8..=8).contains(&k) {
        if k > 8 {
            *dist = a;
        }
        work.upper = ZEROS;
        a_neg = false;
    } else if k != 0 {
        if k > 0 {
            *dist = a;
            work.upper = *v0.digits();
            a_neg = v0.is_negative();
            out.word_times += 2;
        }
        work.upper = mantissa(&work.upper);
        work.shift_right_digits(k.unsigned_abs() as usize);
        out.word_times += 2 * k.unsigned_abs();
        if work.upper[1].bi_five() {
            work.upper = add10(&work.upper, &UNIT, false).0;
        }
    }
    // Steps 3–4: the signed sum of the mantissas, characteristic of the larger.
    let v_neg = v.is_negative();
    if a_neg != v_neg {
        out.word_times += 4;
    }
    let mut c = characteristic(v.digits());
    let (mut m, negative, carry) =
        signed_sum(&mantissa(&work.upper), a_neg, &mantissa(v.digits()), v_neg);
    // Step 5: a ninth digit: divide by 10 rounding half up.
    if carry {
        let dropped = m[2];
        m.copy_within(3..10, 2);
        m[9] = Digit::from_value(1);
        if dropped.bi_five() {
            m = add10(&m, &UNIT, false).0;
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
    if is_zero10(&m) {
        *acc = Accumulator::ZERO;
        out.word_times += 2;
        return Ok(out);
    }
    // Step 8: normalise (not UFA).
    if kind != AddKind::Unnormalized {
        while m[9] == Digit::ZERO {
            if c == 0 {
                out.overflow = true;
                out.underflow = true;
                break;
            }
            c -= 1;
            mantissa_left(&mut m);
            out.word_times += 3;
        }
    }
    *acc = Accumulator {
        upper: with_characteristic(m, c),
        lower: ZEROS,
        negative,
        valid: true,
    };
    Ok(out)
}
