//! Validity checking: an invalid bi-quinary code in any position of the operand or of the
//! accumulator makes every operation return an error naming that position, and changes nothing.

use biquinary::float::{self, AddKind, FloatDivideError};
use biquinary::{Accumulator, Digit, DivideError, InvalidDigit, Word};

/// Invalid codes: none, two bi lines, two quinary lines, a valid pattern plus the 8th bit lost.
const BAD: [u8; 4] = [0, 0b0000111, 0b0001101, 0b1111111];

fn operand() -> Word {
    "1234567851".parse().unwrap()
}

fn good_acc() -> Accumulator {
    Accumulator::from_halves(
        "9876543251".parse().unwrap(),
        "1111111111".parse().unwrap(),
        false,
    )
}

type Op = fn(&mut Accumulator, Word) -> Result<(), InvalidDigit>;

fn ops() -> Vec<(&'static str, Op)> {
    fn div_err(e: DivideError) -> InvalidDigit {
        match e {
            DivideError::Invalid(i) => i,
            DivideError::Overflow => panic!("overflow instead of a validity error"),
        }
    }
    fn fdiv_err(e: FloatDivideError) -> InvalidDigit {
        match e {
            FloatDivideError::Invalid(i) => i,
            FloatDivideError::DivideByZero => panic!("divide by zero instead of a validity error"),
        }
    }
    vec![
        ("reset_add", |a, w| a.reset_add(w, true)),
        ("add upper", |a, w| a.add(w, true).map(drop)),
        ("add lower", |a, w| a.add(w.negated(), false).map(drop)),
        ("multiply", |a, w| a.multiply(w).map(drop)),
        // (the digits are checked before the quotient-overflow test)
        ("divide", |a, w| {
            a.divide(w, false).map(drop).map_err(div_err)
        }),
        ("FAD", |a, mut w| {
            float::add(a, &mut w, AddKind::Add).map(drop)
        }),
        ("FSB", |a, mut w| {
            float::add(a, &mut w, AddKind::Subtract).map(drop)
        }),
        ("FMP", |a, w| float::multiply(a, &w).map(drop)),
        ("FDV", |a, w| {
            float::divide(a, &w).map(drop).map_err(fdiv_err)
        }),
    ]
}

type Shift = fn(&mut Accumulator) -> Result<(), InvalidDigit>;

fn shifts() -> Vec<(&'static str, Shift)> {
    vec![
        ("SRT", |a| a.shift_right(3)),
        ("SRD", |a| a.shift_right_round(0)),
        ("SLT", |a| a.shift_left(4)),
        ("SCT", |a| a.shift_left_and_count(0).map(drop)),
        ("check", |a| a.check()),
    ]
}

#[test]
fn invalid_operand_digit_is_reported_and_nothing_changes() {
    for (name, op) in ops() {
        for pos in 1..=10u8 {
            for code in BAD {
                let w = operand().with_digit(pos, Digit::from_code(code));
                let mut a = good_acc();
                let e = op(&mut a, w).expect_err(name);
                assert_eq!(
                    e,
                    InvalidDigit {
                        position: pos,
                        code
                    },
                    "{name} pos {pos}"
                );
                assert_eq!(a, good_acc(), "{name} changed the accumulator");
            }
        }
    }
}

/// The accumulator with digit position `pos` (1..=20) replaced by `code`.
fn bad_acc(pos: u8, code: u8) -> Accumulator {
    let (mut up, mut lo) = (good_acc().upper(), good_acc().lower());
    if pos > 10 {
        up = up.with_digit(pos - 10, Digit::from_code(code));
    } else {
        lo = lo.with_digit(pos, Digit::from_code(code));
    }
    Accumulator::from_halves(up, lo, false)
}

#[test]
fn invalid_accumulator_digit_is_reported_and_nothing_changes() {
    for pos in 1..=20u8 {
        for code in BAD {
            let before = bad_acc(pos, code);
            for (name, op) in ops() {
                let mut a = before;
                let mut dist = operand();
                let e = op(&mut a, dist).expect_err(name);
                assert_eq!(
                    e,
                    InvalidDigit {
                        position: pos,
                        code
                    },
                    "{name} pos {pos}"
                );
                assert_eq!(a, before, "{name} changed the accumulator");
                // The floating add must not exchange the distributor either.
                let _ = float::add(&mut a, &mut dist, AddKind::Add);
                assert_eq!(dist, operand());
            }
            for (name, op) in shifts() {
                let mut a = before;
                let e = op(&mut a).expect_err(name);
                assert_eq!(
                    e,
                    InvalidDigit {
                        position: pos,
                        code
                    },
                    "{name} pos {pos}"
                );
                assert_eq!(a, before, "{name} changed the accumulator");
            }
        }
    }
}

#[test]
fn the_highest_bad_position_is_named() {
    let w = operand()
        .with_digit(3, Digit::from_code(0))
        .with_digit(7, Digit::from_code(0));
    let mut a = good_acc();
    assert_eq!(a.add(w, true).unwrap_err().position, 7);
    let a = Accumulator::from_halves(w, w, false);
    assert_eq!(a.check().unwrap_err().position, 17);
}

mod never_panics {
    //! Arbitrary 7-bit codes in every position (mostly invalid, some valid): every operation
    //! returns a value or an error, never panics, and a failed operation changes nothing.
    use super::*;
    use proptest::prelude::*;

    fn any_word() -> impl Strategy<Value = Word> {
        let code = prop_oneof![
            1 => 0u8..128,
            12 => (0u8..10).prop_map(|v| Digit::from_value(v).code())
        ];
        (proptest::array::uniform10(code), any::<bool>())
            .prop_map(|(c, neg)| Word::from_digits(c.map(Digit::from_code), neg))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn every_operation_is_total(up in any_word(), lo in any_word(), w in any_word(), n in 0u32..12) {
            let start = Accumulator::from_halves(up, lo, up.is_negative());
            type Total = fn(&mut Accumulator, Word) -> bool;
            let all: [Total; 9] = [
                |a, w| a.reset_add(w, false).is_err(),
                |a, w| a.add(w, true).is_err(),
                |a, w| a.add(w, false).is_err(),
                |a, w| a.multiply(w).is_err(),
                |a, w| a.divide(w, true).is_err(),
                |a, mut w| float::add(a, &mut w, AddKind::Unnormalized).is_err(),
                |a, mut w| float::add(a, &mut w, AddKind::Subtract).is_err(),
                |a, w| float::multiply(a, &w).is_err(),
                |a, w| float::divide(a, &w).is_err(),
            ];
            for op in all {
                let mut a = start;
                if op(&mut a, w) {
                    prop_assert_eq!(a, start);
                }
            }
            let mut a = start;
            let _ = a.shift_left_and_count(n);
            let mut a = start;
            let _ = a.shift_right_round(n);
            let mut a = start;
            a.set_lower_address(n as u16 * 1234);
            let mut dist = w;
            let mut a = start;
            let _ = float::add(&mut a, &mut dist, AddKind::SubtractAbsolute);
        }
    }
}
