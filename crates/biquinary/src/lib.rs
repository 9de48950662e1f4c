//! # biquinary — the IBM 650's arithmetic core
//!
//! Digits are held in the 650's bi-quinary code ([`Digit`]), words are ten digits and a sign with
//! minus zero kept ([`Word`]), and the 20-digit accumulator arithmetic and the 653 floating-point
//! operations work digit by digit on that representation. Every digit that enters arithmetic is
//! validity-checked; an invalid code is returned as an [`InvalidDigit`] error value.
//!
//! This crate knows nothing of the machine: no drum, no timing, no I/O.

mod adder;
pub mod digit;
mod float8;
mod float_add;
mod float_muldiv;
mod muldiv;
mod shift;
pub mod word;

pub use digit::Digit;
pub use word::{InvalidDigit, ParseWordError, Word, WORD_MODULUS};
pub mod accumulator;
pub mod float;

pub use accumulator::{Accumulator, AddOutcome, CountOutcome, DivOutcome, DivideError, MulOutcome};
pub use float::{Float8, FloatError, ParseFloat8Error};
