//! Fixed-point accumulator operations: every special case of MACHINE.md §2.1–2.4 and §2.7, with
//! the expected values taken from the spec's examples and SIMH's instruction vectors.

mod common;
use biquinary::{Accumulator, DivideError, Word};
use common::{acc, show, w};

fn s(a: &str, b: &str) -> (String, String) {
    (a.to_string(), b.to_string())
}

#[test]
fn au_simple_and_overflow() {
    let mut a = acc("3", "7", false);
    let o = a.add(w("5"), true).unwrap();
    assert_eq!(show(&a), s("0000000008+", "0000000007+"));
    assert!(!o.overflow && !o.complemented);
    let mut a = acc("9999999999", "0", false);
    assert!(a.add(w("1"), true).unwrap().overflow);
    assert_eq!(show(&a), s("0000000000+", "0000000000+"));
}

#[test]
fn su_sign_change_borrows_across_halves() {
    let mut a = acc("5", "1", false);
    let o = a.add(w("7").negated(), true).unwrap();
    assert_eq!(show(&a), s("0000000001-", "9999999999-"));
    assert!(o.complemented);
    // Without a lower half to borrow from there is no complement step.
    let mut a = acc("5", "0", false);
    let o = a.add(w("-7"), true).unwrap();
    assert_eq!(show(&a), s("0000000002-", "0000000000+"));
    assert!(!o.complemented);
}

#[test]
fn al_carries_and_borrows() {
    let mut a = acc("0", "9999999999", false);
    a.add(w("1"), false).unwrap();
    assert_eq!(show(&a), s("0000000001+", "0000000000+"));
    let mut a = acc("1", "0", false);
    let o = a.add(w("-1"), false).unwrap();
    assert_eq!(show(&a), s("0000000000+", "9999999999+"));
    assert!(o.complemented);
    let mut a = Accumulator::ZERO;
    let o = a.add(w("-5"), false).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000005-"));
    assert!(!o.complemented);
    let mut a = acc("9999999999", "9999999999", false);
    assert!(a.add(w("1"), false).unwrap().overflow);
    assert_eq!(show(&a), s("0000000000+", "0000000000+"));
}

#[test]
fn abs_forms_via_word_abs() {
    let mut a = acc("0", "10", false);
    a.add(w("-5").abs(), false).unwrap();
    assert_eq!(a.lower().to_string(), "0000000015+");
    let mut a = acc("0", "10", false);
    a.add(w("-5").abs().negated(), false).unwrap();
    assert_eq!(a.lower().to_string(), "0000000005+");
}

#[test]
fn minus_zero_rules() {
    let mz = acc("0", "0", true);
    assert_eq!(show(&mz), s("0000000000-", "0000000000-"));
    // −0 + −0: nothing happens.
    let mut a = mz;
    let o = a.add(Word::MINUS_ZERO, true).unwrap();
    assert!(o.minus_zero_shortcut);
    assert_eq!(a, mz);
    let mut a = mz;
    assert!(a.add(Word::MINUS_ZERO, false).unwrap().minus_zero_shortcut);
    assert_eq!(a, mz);
    // +0 into −0 gives +0.
    let mut a = mz;
    let o = a.add(Word::ZERO, true).unwrap();
    assert!(!o.minus_zero_shortcut);
    assert_eq!(show(&a), s("0000000000+", "0000000000+"));
    // A zero made by subtraction is +0.
    let mut a = acc("0", "5", true);
    a.add(w("5"), false).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000000+"));
    // Reset forms: RAU of −0 and RSU of +0 give +0.
    let mut a = acc("1", "0", false);
    a.reset_add(Word::MINUS_ZERO, true).unwrap();
    assert_eq!(a, Accumulator::ZERO);
    a.reset_add(Word::ZERO.negated(), false).unwrap();
    assert_eq!(a, Accumulator::ZERO);
    // A zero half of a non-zero accumulator reads +0.
    let a = acc("42", "0", true);
    assert_eq!(show(&a), s("0000000042-", "0000000000+"));
}

#[test]
fn reset_add_forms() {
    let mut a = acc("1111111111", "2222222222", false);
    a.reset_add(w("-42"), true).unwrap();
    assert_eq!(show(&a), s("0000000042-", "0000000000+"));
    a.reset_add(w("-123"), false).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000123-"));
    a.reset_add(w("-123").abs(), false).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000123+"));
}

#[test]
fn multiply_examples() {
    let mut a = acc("12345", "0", false);
    let o = a.multiply(w("54321")).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0670592745+"));
    assert_eq!(o.additions, 15);
    let mut a = acc("-3", "0", true);
    a.multiply(w("4")).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000012-"));
    let mut a = acc("9999999999", "0", false);
    let o = a.multiply(w("9999999999")).unwrap();
    assert_eq!(show(&a), s("9999999998+", "0000000001+"));
    assert_eq!(o.additions, 90);
    // A non-zero lower half is added into the product's upper half.
    let mut a = acc("2", "7", false);
    a.multiply(w("3")).unwrap();
    assert_eq!(show(&a), s("0000000007+", "0000000006+"));
    // Overflow only from a non-zero lower; the loop stops there.
    let mut a = acc("9999999999", "9999999999", false);
    let o = a.multiply(w("9999999999")).unwrap();
    assert!(o.overflow);
    assert!(o.additions < 90);
    // Zero products are +0.
    let mut a = acc("0", "0", false);
    a.multiply(w("-5")).unwrap();
    assert_eq!(a, Accumulator::ZERO);
}

#[test]
fn multiply_minus_zero_special_case() {
    let mut a = acc("0", "1", false);
    let o = a.multiply(Word::MINUS_ZERO).unwrap();
    assert!(o.minus_zero_shortcut);
    assert_eq!(show(&a), s("0000000000-", "0000000000-"));
    // Not the special case: upper 0, lower 2.
    let mut a = acc("0", "2", false);
    a.multiply(Word::MINUS_ZERO).unwrap();
    assert_eq!(show(&a), s("0000000002-", "0000000000+"));
}

#[test]
fn divide_examples() {
    let mut a = acc("0", "100", false);
    let o = a.divide(w("7"), false).unwrap();
    assert_eq!(show(&a), s("0000000002+", "0000000014+"));
    assert_eq!(o.subtractions, 5);
    let mut a = acc("0", "100", true);
    a.divide(w("7"), false).unwrap();
    assert_eq!(show(&a), s("0000000002-", "0000000014-"));
    let mut a = acc("0", "100", false);
    a.divide(w("-7"), false).unwrap();
    assert_eq!(show(&a), s("0000000002-", "0000000014-"));
    let mut a = acc("0", "100", false);
    a.divide(w("7"), true).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000014+"));
    let mut a = acc("1", "0", false);
    let o = a.divide(w("3"), false).unwrap();
    assert_eq!(show(&a), s("0000000001+", "3333333333+"));
    assert_eq!(o.subtractions, 30);
}

#[test]
fn divide_overflow_leaves_the_accumulator() {
    for (up, lo, d) in [
        ("7", "0", "7"),
        ("0", "5", "0"),
        ("0", "5", "-0"),
        ("8", "0", "-7"),
    ] {
        let mut a = acc(up, lo, false);
        let before = a;
        assert_eq!(a.divide(w(d), false), Err(DivideError::Overflow));
        assert_eq!(a, before);
    }
}

#[test]
fn shifts() {
    let base = acc("1234567890", "1234567890", false);
    let mut a = base;
    a.shift_left(3).unwrap();
    assert_eq!(show(&a), s("4567890123+", "4567890000+"));
    let mut a = base;
    a.shift_left(0).unwrap();
    assert_eq!(a, base);
    let mut a = base;
    a.shift_right(3).unwrap();
    assert_eq!(show(&a), s("0001234567+", "8901234567+"));
    // Shifting everything out of a negative accumulator leaves −0.
    let mut a = acc("0", "5", true);
    a.shift_right(1).unwrap();
    assert_eq!(show(&a), s("0000000000-", "0000000000-"));
    let mut a = acc("5000000000", "0", true);
    a.shift_left(9).unwrap();
    a.shift_left(2).unwrap();
    assert_eq!(show(&a), s("0000000000-", "0000000000-"));
}

#[test]
fn shift_right_and_round() {
    let mut a = acc("0", "15678", false);
    a.shift_right_round(3).unwrap();
    assert_eq!(a.lower().to_string(), "0000000016+");
    let mut a = acc("0", "15648", false);
    a.shift_right_round(3).unwrap();
    assert_eq!(a.lower().to_string(), "0000000016+"); // the last digit out is 6 (8, 4, 6)
    let mut a = acc("0", "15678", true);
    a.shift_right_round(3).unwrap();
    assert_eq!(a.lower().to_string(), "0000000016-");
    // Count 0 means 10 places.
    let mut a = acc("12", "5000000000", false);
    a.shift_right_round(0).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000013+"));
    // Rounding carries into the upper half.
    let mut a = acc("9", "9999999995", false);
    a.shift_right_round(1).unwrap();
    assert_eq!(show(&a), s("0000000001+", "0000000000+"));
}

#[test]
fn shift_and_count() {
    let mut a = acc("0000001234", "5600000077", false);
    let o = a.shift_left_and_count(0).unwrap();
    assert_eq!(show(&a), s("1234560000+", "0077000006+"));
    assert_eq!((o.shifts, o.overflow), (6, false));
    let mut a = acc("1000000000", "1234567899", false);
    let o = a.shift_left_and_count(0).unwrap();
    assert_eq!(show(&a), s("1000000000+", "1234567800+"));
    assert_eq!((o.shifts, o.overflow), (0, false));
    let mut a = acc("0000001234", "0", false);
    let o = a.shift_left_and_count(3).unwrap();
    assert_eq!(show(&a), s("0001234000+", "0000000010+"));
    assert_eq!((o.shifts, o.overflow), (3, true));
    let mut a = Accumulator::ZERO;
    let o = a.shift_left_and_count(0).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000010+"));
    assert_eq!((o.shifts, o.overflow), (10, true));
    let mut a = acc("12", "0", true);
    a.shift_left_and_count(0).unwrap();
    assert_eq!(show(&a), s("1200000000-", "0000000008-"));
    // −0: the flag is cleared.
    let mut a = acc("0", "0", true);
    a.shift_left_and_count(0).unwrap();
    assert_eq!(show(&a), s("0000000000+", "0000000010+"));
}

#[test]
fn table_lookup_address() {
    let mut a = acc("0", "1111111111", false);
    a.set_lower_address(103);
    assert_eq!(show(&a), s("0000000000+", "1101031111+"));
    let mut a = acc("5", "0", true);
    a.set_lower_address(150);
    assert_eq!(show(&a), s("0000000005-", "0001500000-"));
}
