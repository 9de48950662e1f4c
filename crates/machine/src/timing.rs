//! Drum timing, SIMH's model (MACHINE.md §3): one loop iteration per word time, the drum
//! position p advancing by one (mod 50) per iteration, p = 0 at every GO so that the first
//! iteration of a GO has p = 1. Waiting for the drum is computed with modular arithmetic, never by
//! stepping word by word. The devices' interlocks are kept (in `devices::Interlocks`) as the
//! iteration from which each is free.

/// One word time in microseconds (12,500 rpm, 50 words per revolution): the one word-time
/// constant of the workspace; the others are derived from it.
pub const WORD_TIME_US: u64 = 96;
/// One word time in milliseconds.
pub const WORD_TIME_MS: f64 = WORD_TIME_US as f64 / 1000.0;
/// One word time in seconds.
pub const WORD_TIME_S: f64 = WORD_TIME_US as f64 / 1e6;

/// Word times → milliseconds.
pub fn word_times_to_ms(word_times: u64) -> f64 {
    word_times as f64 * WORD_TIME_MS
}

/// Read interlock after a card read: 300 ms.
pub const READ_INTERLOCK: u64 = 3125;
/// Interlock after a punch: 600 ms.
pub const PUNCH_INTERLOCK: u64 = 6250;
// The execution times of the card ops (312 and 364 word times), like every op's, are the op
// table's timing column (`isa::Timing::fixed_part`).

/// The clock and the interlocks. Times are absolute iteration numbers since the machine was
/// made; `base` is the iteration count at the last GO (its iteration `base + 1` has p = 1).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Timing {
    /// Last iteration consumed.
    pub(crate) now: u64,
    /// Earliest iteration of the next fetch.
    pub(crate) ready: u64,
    /// `now` at the last GO.
    pub(crate) base: u64,
}

impl Timing {
    /// GO: drum position 0 (the devices clear their interlocks themselves).
    pub(crate) fn start_go(&mut self) {
        self.base = self.now;
        self.ready = self.now + 1;
    }

    /// Drum position at iteration `t`.
    #[inline]
    pub(crate) fn position(&self, t: u64) -> u32 {
        ((t - self.base) % 50) as u32
    }

    /// The first iteration at or after `t` at which drum position `pos` is under the heads.
    #[inline]
    pub(crate) fn align(&self, t: u64, pos: u32) -> u64 {
        let p = self.position(t);
        // pos and p are both below 50: one conditional subtraction instead of a second `%`.
        let wait = pos + 50 - p;
        t + if wait >= 50 { wait - 50 } else { wait } as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn align_waits_modulo_fifty() {
        let mut t = Timing {
            now: 1000,
            ..Timing::default()
        };
        t.start_go();
        assert_eq!(t.position(1001), 1);
        assert_eq!(t.align(1001, 0), 1050);
        assert_eq!(t.align(1001, 1), 1001);
        assert_eq!(t.align(1001, 49), 1049);
    }
}
