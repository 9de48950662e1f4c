//! The 650 console: the storage-entry switches (readable and executable as address 8000), the
//! programmed-stop switch and the overflow-stop switch.

use biquinary::Word;

/// The console switches.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Console {
    /// Storage-entry switches, address 8000 (SIMH `CSW`). Read as data they never give −0.
    pub storage_entry: Word,
    /// Programmed-stop switch (SIMH `CSWPS`): true = STOP (op 01 halts), false = RUN (op 01 is a
    /// no-op). Default STOP.
    pub programmed_stop: bool,
    /// Overflow-stop switch (SIMH `CSWOS`): true = STOP after any instruction that ends with the
    /// overflow indicator on; false = SENSE. Default SENSE.
    pub overflow_stop: bool,
}

impl Default for Console {
    fn default() -> Self {
        Console {
            storage_entry: Word::ZERO,
            programmed_stop: true,
            overflow_stop: false,
        }
    }
}
