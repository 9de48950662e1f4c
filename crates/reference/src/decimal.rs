//! The 650's 8-digit decimal floating point as an [`Arith`](crate::Arith) — NOT YET WIRED.
//!
//! The plan: a newtype around the arithmetic core's host floating type (crate `biquinary`,
//! module `float`), so that host and emulator round the same way (the 653's add, subtract,
//! multiply and divide). The elementary functions (sin, cos, atan2, exp, sqrt) will be computed
//! in f64 and rounded to 8 digits until the MAC library's algorithms are known.
//!
//! Status: `biquinary::float` exposes only its API contract (bodies `todo!()`), so this module
//! is a placeholder; see docs/reproduction.md ("Next steps").
