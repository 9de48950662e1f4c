//! # biquinary — the IBM 650's arithmetic core
//!
//! Digits are held in the 650's bi-quinary code ([`Digit`]), words are ten digits and a sign with
//! minus zero kept ([`Word`]), and the 20-digit accumulator arithmetic and the 653 floating-point
//! operations work digit by digit on that representation. Every digit that enters arithmetic is
//! validity-checked; an invalid code is returned as an [`InvalidDigit`] error value.
//!
//! This crate knows nothing of the machine: no drum, no I/O. It reports what an operation did
//! (carries, complements, additions, subtractions, shifts, and for floating point SIMH's word-time
//! count) so that the machine can charge SIMH's execution times.
//!
//! * [`Accumulator`]: reset-add, add/subtract into either half, MPY, DIV/DVR, SRT/SRD/SLT/SCT
//!   and the TLU address insertion (MACHINE.md §2.1–2.4, §2.7).
//! * [`float`]: the 653's FAD/FSB/FAM/FSM/UFA, FMP and FDV (§2.8) in SIMH's order of steps, with
//!   the real 653's operand sign handling for FSB/FAM/FSM (SIMH's sign bug is not reproduced).
//! * [`Float8`]: a host floating type running the same routines, for host-side models that must
//!   round exactly like an emulated program.
//!
//! The digit adder (private modules `lines` and `adder`) is a table generated at compile time
//! from the line logic of bi-quinary addition, with a carry-lookahead over the ten positions;
//! multiply, divide and the floating operations read their operands' codes once and work on
//! digit counts inside (`counts`: a product by rows of digit products, a quotient digit by
//! counting multiples), writing codes again at the end.
//! An SU of a one-digit operand costs about 10 ns on the shared development machine, an FMP
//! about 55 ns (`cargo bench -p biquinary --bench alu`).

mod adder;
mod counts;
pub mod digit;
pub mod float8;
mod float_add;
mod float_muldiv;
mod lines;
mod muldiv;
mod shift;
pub mod word;

pub use digit::Digit;
pub use word::{InvalidDigit, ParseWordError, Word, WORD_MODULUS};
pub mod accumulator;
pub mod float;

pub use accumulator::{Accumulator, AddOutcome, CountOutcome, DivOutcome, DivideError, MulOutcome};
pub use float::{Float8, FloatError, ParseFloat8Error};
