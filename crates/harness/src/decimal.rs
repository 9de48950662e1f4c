//! Decimal helpers. The 653's arithmetic itself is `reference::Decimal653` (the arithmetic
//! core's FAD/FSB/FMP/FDV as a [`reference::Arith`]); the native-decimal engine runs
//! [`crate::mirror`] in it.

/// `x` rounded to 8 significant decimal digits, half away from zero (as a data card holds it).
pub fn round8(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    // format with 9 digits first so that an exact decimal tie is seen as one
    let nine = format!("{:.8e}", x.abs());
    let (mant, exp) = nine.split_once('e').unwrap_or((&nine, "0"));
    let digits: String = mant.chars().filter(char::is_ascii_digit).collect();
    let exp: i32 = exp.parse().unwrap_or(0);
    let exact_tie = digits.ends_with('5') && format!("{mant}e{exp}").parse::<f64>() == Ok(x.abs());
    let s = if exact_tie {
        // round half away from zero on the 8th digit
        let m: u64 = digits[..8].parse().unwrap_or(0) + 1;
        format!("{m}e{}", exp - 7)
    } else {
        format!("{:.7e}", x.abs())
    };
    let r: f64 = s.parse().unwrap_or(x.abs());
    r.copysign(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_to_eight_digits() {
        assert_eq!(round8(1.0 / 3.0), 0.33333333);
        assert_eq!(round8(2.0 / 3.0), 0.66666667);
        assert_eq!(round8(123456785.0), 123456790.0);
        assert_eq!(round8(-123456785.0), -123456790.0);
        assert_eq!(round8(0.0), 0.0);
        assert_eq!(round8(9.9999999e-5), 9.9999999e-5);
        assert_eq!(round8(99999999.5), 100000000.0);
        assert_eq!(round8(20f64.to_radians()), 0.34906585);
    }
}
