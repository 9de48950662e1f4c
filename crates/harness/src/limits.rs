//! The acceptance thresholds (issues 5 and 8), in one place (the tests assert them; the report prints
//! them next to the measured values).

/// Emulator vs native-decimal: every punched value agrees to this relative difference.
pub const EMULATOR_VS_NATIVE_DECIMAL: f64 = 1e-6;
/// Against Table V (native-f64 reconstructed, and the emulator): median relative error per case
/// and quantity over the unflagged values.
pub const TABLE_V_MEDIAN: f64 = 2e-4;
/// Against Table V: maximum relative error per case and quantity over the unflagged values.
pub const TABLE_V_MAX: f64 = 1e-3;
/// Against Table V (issue 8, with the near-burnout rule): every unflagged value, burnout rows
/// included, within this relative error (native and emulator).
pub const TABLE_V_EVERY_VALUE: f64 = 5e-5;
/// The thesis's time per trajectory on the 650 (Chapter 5: "about ten minutes"), s.
pub const THESIS_SECONDS_PER_TRAJECTORY: f64 = 600.0;
