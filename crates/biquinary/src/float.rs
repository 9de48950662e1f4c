//! The IBM 653's floating-point operations (MACHINE.md §2.8), done on bi-quinary digits in the
//! accumulator and distributor, and a host floating type that uses the very same routines.
//!
//! CONTRACT (shared by the arithmetic core and the machine; the bodies are filled in by the core):
//! a floating word has the 8-digit mantissa in digits 10–3 and the characteristic c in digits 2–1,
//! value ±0.m × 10^(c−50). The operations take the accumulator (its upper half is the first
//! operand, `a`) and the distributor (`dist`, the operand read from storage; FAD-family ops may
//! exchange it with `a`, so it is `&mut`).

use crate::{Accumulator, InvalidDigit, Word};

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
pub fn add(
    _acc: &mut Accumulator,
    _dist: &mut Word,
    _kind: AddKind,
) -> Result<FloatOutcome, InvalidDigit> {
    todo!("core helper")
}

/// FMP 39.
pub fn multiply(_acc: &mut Accumulator, _dist: &Word) -> Result<FloatOutcome, InvalidDigit> {
    todo!("core helper")
}

/// FDV 34.
pub fn divide(_acc: &mut Accumulator, _dist: &Word) -> Result<FloatOutcome, FloatDivideError> {
    todo!("core helper")
}
