//! The IBM 653's floating-point operations (MACHINE.md §2.8), done on bi-quinary digits in the
//! accumulator and distributor, and a host floating type that uses the very same routines.
//!
//! CONTRACT (shared by the arithmetic core and the machine; the bodies are filled in by the core):
//! a floating word has the 8-digit mantissa in digits 10–3 and the characteristic c in digits 2–1,
//! value ±0.m × 10^(c−50). The operations take the accumulator (its upper half is the first
//! operand, `a`) and the distributor (`dist`, the operand read from storage; FAD-family ops may
//! exchange it with `a`, so it is `&mut`).

use crate::{Accumulator, InvalidDigit, Word};

pub use crate::float8::{Float8, FloatError, ParseFloat8Error};

/// The floating add family.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum AddKind {
    /// FAD 32: normalised add.
    Add,
    /// FSB 33: normalised subtract (the real 653's behaviour, not SIMH's sign bug).
    Subtract,
    /// FAM 37: add absolute value of the operand.
    AddAbsolute,
    /// FSM 38: subtract absolute value of the operand.
    SubtractAbsolute,
    /// UFA 02: add without normalising.
    Unnormalized,
}

/// What a floating operation did.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct FloatOutcome {
    /// Characteristic overflow or underflow (the overflow indicator is set; never cleared).
    pub overflow: bool,
    /// Set together with `overflow` when the cause was a characteristic underflow (below 00).
    /// Added by the core for the host type; the machine only needs `overflow`.
    pub underflow: bool,
    /// The execution word times SIMH charges, WITHOUT the "(p odd)" term, which the machine adds.
    pub word_times: u32,
}

/// Why a floating divide did not happen.
#[derive(Clone, Copy, PartialEq, Eq, Debug, thiserror::Error)]
pub enum FloatDivideError {
    /// Divisor mantissa zero: the machine stops with overflow.
    #[error("floating divide by zero")]
    DivideByZero,
    /// A digit failed the validity check.
    #[error(transparent)]
    Invalid(#[from] InvalidDigit),
}

/// FAD/FSB/FAM/FSM/UFA.
///
/// Follows SIMH's algorithm step by step (MACHINE.md §2.8, including its word-time counts) with
/// ONE deliberate difference: the operand is negated (FSB, FSM) or made absolute (FAM, FSM)
/// *before* the exponent-alignment exchange, as on the real 653. SIMH does it after the
/// exchange, so when c(acc) > c(operand) it negates/abs'es the accumulator's value instead
/// (SIMH: 2.0 − 0.1 = −1.9; here +1.9). `dist` ends as SIMH leaves it: the old accumulator
/// word after an exchange (1 ≤ k ≤ 8) or when c(acc) − c(operand) > 8, else unchanged (never
/// the negated operand). Digits are checked first (operand, then accumulator); on error nothing
/// changes.
pub fn add(
    acc: &mut Accumulator,
    dist: &mut Word,
    kind: AddKind,
) -> Result<FloatOutcome, InvalidDigit> {
    crate::float_add::add(acc, dist, kind)
}

/// FMP 39: the mantissas are multiplied by the fixed-point MPY loop (18 word times per
/// addition, 2 per shift), then rounded and normalised; the characteristic wraps modulo 100 with
/// overflow (MACHINE.md §2.8). As in SIMH the lower half is not cleared first.
pub fn multiply(acc: &mut Accumulator, dist: &Word) -> Result<FloatOutcome, InvalidDigit> {
    crate::float_muldiv::multiply(acc, dist)
}

/// FDV 34: repeated subtraction of the divisor mantissa, ten quotient digits (nine when the
/// dividend mantissa is not smaller than the divisor's), then round and normalise. A zero divisor
/// mantissa is [`FloatDivideError::DivideByZero`] with the accumulator unchanged.
///
/// The repeated subtraction is literal: an unnormalised divisor much smaller than the dividend
/// makes the first quotient "digit" large (up to 10^8 subtractions, as SIMH counts them).
pub fn divide(acc: &mut Accumulator, dist: &Word) -> Result<FloatOutcome, FloatDivideError> {
    crate::float_muldiv::divide(acc, dist)
}
