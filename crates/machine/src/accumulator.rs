//! The 20-digit accumulator: upper half (8003) and lower half (8002) with ONE sign.
//!
//! The unit is the arithmetic core's [`biquinary::Accumulator`]: twenty bi-quinary digits and a
//! sign, on which every fixed-point operation is done digit-serially (and validity-checked) by
//! the `biquinary` crate. This module only adds what the console can do that the real one-sign
//! accumulator cannot hold: SIMH lets `d accup` / `d acclo` give the two halves different signs
//! (the instruction vectors store such halves with STL/STU). Such a *split* accumulator keeps its
//! digits in the core with a minus sign and remembers which half was deposited positive; stores
//! and register reads show the halves as deposited, and the first add or subtract brings them to
//! one sign as SIMH does (op's half first, then the other half added in by the core, which
//! reports the "sign flip" complement). Every other operation sees the accumulator as negative
//! (SIMH's test "either half negative").

use biquinary::{AddOutcome, InvalidDigit, Word};

/// The core accumulator and the console's split-sign state.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) struct Accumulator {
    /// Digits and (common) sign.
    core: biquinary::Accumulator,
    /// After a console deposit that left the halves non-zero with different signs: the sign of
    /// the upper half (the lower has the other). `None` in every other case.
    split: Option<bool>,
}

impl Accumulator {
    /// Minus sign (a negative half, or −0).
    #[inline]
    pub(crate) fn is_negative(&self) -> bool {
        self.core.is_negative()
    }

    /// The core accumulator (digits and the common sign).
    #[inline]
    pub(crate) fn core(&self) -> &biquinary::Accumulator {
        &self.core
    }

    /// The upper half as read at 8003.
    #[inline]
    pub(crate) fn upper(&self) -> Word {
        let w = self.core.upper();
        match self.split {
            None => w,
            Some(neg) => w.with_sign(neg),
        }
    }

    /// The lower half as read at 8002.
    #[inline]
    pub(crate) fn lower(&self) -> Word {
        let w = self.core.lower();
        match self.split {
            None => w,
            Some(neg) => w.with_sign(!neg),
        }
    }

    /// Console deposit into one half (`d accup` / `d acclo`): the half takes the word's digits and
    /// sign (a zero half has no sign of its own); the whole accumulator is −0 only when −0 is
    /// deposited into a half while the other is zero. The word must be valid (checked by the
    /// caller).
    pub(crate) fn deposit(&mut self, w: Word, into_upper: bool) {
        let (upper, lower) = if into_upper {
            (w, self.lower())
        } else {
            (self.upper(), w)
        };
        let other_zero = if into_upper {
            lower.is_zero()
        } else {
            upper.is_zero()
        };
        self.set_halves(upper, lower, w.is_minus_zero() && other_zero);
    }

    /// Set both halves from words with their own signs (a zero half has none); `minus_zero`
    /// makes an all-zero accumulator −0.
    fn set_halves(&mut self, upper: Word, lower: Word, minus_zero: bool) {
        let su = upper.is_negative() && !upper.is_zero();
        let sl = lower.is_negative() && !lower.is_zero();
        self.core = biquinary::Accumulator::from_halves(upper, lower, su || sl || minus_zero);
        self.split = (!upper.is_zero() && !lower.is_zero() && su != sl).then_some(su);
    }

    /// Run a core operation; on success the accumulator has one sign again (the operation saw
    /// the split accumulator as negative, as SIMH's "either half negative"); on an error
    /// nothing changed.
    #[inline]
    pub(crate) fn apply<T, E>(
        &mut self,
        f: impl FnOnce(&mut biquinary::Accumulator) -> Result<T, E>,
    ) -> Result<T, E> {
        let r = f(&mut self.core);
        if r.is_ok() {
            self.split = None;
        }
        r
    }

    /// TLU: digits 8–5 of the lower half := `value`, by the core. As in SIMH, the lower half
    /// keeps its own sign, so a zero lower half of a negative accumulator becomes positive (the
    /// halves then differ in sign, or a −0 accumulator becomes +).
    pub(crate) fn set_lower_address(&mut self, value: u16) {
        let (upper, lower) = (self.upper(), self.lower());
        let mut a = self.core;
        a.set_lower_address(value);
        let lower_negative = lower.is_negative() && !lower.is_zero();
        let new_lower = Word::from_digits(*a.lower().digits(), lower_negative);
        self.set_halves(upper, new_lower, false);
    }

    /// Add `operand`'s digits with the sign `negative` (the op's operand negated or made
    /// absolute, without copying the word to do it; a faulty sign is checked as it is, since
    /// negating and taking the absolute value leave it faulty) × 10^10 or × 1 (MACHINE.md §2.1).
    ///
    /// A split accumulator is brought to one sign the way SIMH's signed halves are: the operand
    /// goes into its half first, then the core adds the other half in (the complement it reports
    /// is SIMH's sign flip).
    ///
    /// `prechecked`: the caller has validity-checked the operand (a storage word that passed
    /// the check and has not been written since), and the core checks only the accumulator.
    #[inline(always)]
    pub(crate) fn add_signed(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
        prechecked: bool,
    ) -> Result<AddOutcome, Fault> {
        if self.split.is_none() {
            let r = if prechecked {
                self.core.add_prechecked(operand, negative, into_upper)
            } else {
                self.core.add_signed(operand, negative, into_upper)
            };
            return r.map_err(|e| Fault::locate(e, operand));
        }
        let signed = if operand.sign_is_valid() {
            operand.with_sign(negative)
        } else {
            *operand
        };
        self.add_split(signed, into_upper)
    }

    /// A counter's step of a pre-checked operand (`biquinary::Accumulator::
    /// counter_step_prechecked`) on an accumulator that is not split: `true` when done (no
    /// overflow, no complement), `false` when nothing was done ([`Accumulator::add_signed`]
    /// then does the whole add).
    #[inline(always)]
    pub(crate) fn counter_step(
        &mut self,
        operand: &Word,
        negative: bool,
        into_upper: bool,
    ) -> bool {
        self.split.is_none()
            && self
                .core
                .counter_step_prechecked(operand, negative, into_upper)
    }

    /// [`Accumulator::add_signed`] into a split accumulator (halves of different signs).
    #[cold]
    #[inline(never)]
    fn add_split(&mut self, operand: Word, into_upper: bool) -> Result<AddOutcome, Fault> {
        let (upper, lower) = (self.upper(), self.lower());
        let (first, other) = if into_upper {
            (upper, lower)
        } else {
            (lower, upper)
        };
        let mut a = biquinary::Accumulator::ZERO;
        let r = a
            .reset_add(first, into_upper)
            .and_then(|()| a.add(operand, into_upper))
            .map_err(|e| Fault::locate(e, &operand))?;
        if r.overflow && a.is_zero() {
            // The upper reached exactly 10^10 against a lower of the other sign: SIMH's complement
            // comes before its overflow test, so the unit borrowed by the lower keeps the upper
            // in range. Join the halves first; the operand then adds without overflow.
            return self.join_then_add(operand);
        }
        let j = a.add(other, !into_upper).map_err(Fault::Accumulator)?;
        self.core = a;
        self.split = None;
        Ok(AddOutcome {
            overflow: r.overflow || j.overflow,
            complemented: j.complemented,
            minus_zero_shortcut: false,
        })
    }

    /// A split accumulator joined (lower, then upper added in: the complement), then the operand
    /// added into the upper.
    #[cold]
    fn join_then_add(&mut self, operand: Word) -> Result<AddOutcome, Fault> {
        let mut a = biquinary::Accumulator::ZERO;
        let j = a
            .reset_add(self.lower(), false)
            .and_then(|()| a.add(self.upper(), true))
            .map_err(Fault::Accumulator)?;
        let r = a
            .add(operand, true)
            .map_err(|e| Fault::locate(e, &operand))?;
        self.core = a;
        self.split = None;
        Ok(AddOutcome {
            overflow: r.overflow,
            complemented: j.complemented,
            minus_zero_shortcut: false,
        })
    }
}

/// Where an invalid digit met by the core was.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Fault {
    /// In the operand (position 1..=10).
    Operand(InvalidDigit),
    /// In the accumulator (position 1..=20, 11..=20 the upper half).
    Accumulator(InvalidDigit),
}

impl Fault {
    /// The core checks the operand first: an error is the operand's when the operand is bad.
    #[cold]
    pub(crate) fn locate(e: InvalidDigit, operand: &Word) -> Fault {
        match operand.check() {
            Err(e) => Fault::Operand(e),
            Ok(()) => Fault::Accumulator(e),
        }
    }

    /// The register (8003 upper, 8002 lower) and position of an accumulator digit 1..=20.
    pub(crate) fn register(e: InvalidDigit) -> (u16, u8) {
        if e.position > 10 {
            (8003, e.position - 10)
        } else {
            (8002, e.position.max(1))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(s: &str) -> Word {
        s.parse().unwrap()
    }

    #[test]
    fn split_deposit_reads_back_and_joins_on_add() {
        let mut a = Accumulator::default();
        a.deposit(w("5"), true);
        a.deposit(w("-1"), false);
        assert_eq!((a.upper(), a.lower()), (w("5"), w("-1")));
        assert!(a.is_negative());
        // AU −7: upper −2, lower −1 agree; no complement
        let r = a.add_signed(&w("-7"), true, true, false).unwrap();
        assert!(!r.complemented && !r.overflow);
        assert_eq!((a.upper(), a.lower()), (w("-2"), w("-1")));
        // upper +1, lower −1 brought together by AU +0: 0 | +9999999999, complemented
        let mut a = Accumulator::default();
        a.deposit(w("1"), true);
        a.deposit(w("-1"), false);
        let r = a.add_signed(&Word::ZERO, false, true, false).unwrap();
        assert!(r.complemented);
        assert_eq!((a.upper(), a.lower()), (Word::ZERO, w("9999999999")));
    }

    #[test]
    fn minus_zero_deposit() {
        let mut a = Accumulator::default();
        a.deposit(Word::MINUS_ZERO, true);
        assert_eq!((a.upper(), a.lower()), (Word::MINUS_ZERO, Word::MINUS_ZERO));
        a.deposit(w("5"), false);
        assert_eq!((a.upper(), a.lower()), (Word::ZERO, w("5")));
        assert!(!a.is_negative());
    }

    #[test]
    fn fault_positions() {
        assert_eq!(
            Fault::register(InvalidDigit {
                position: 13,
                code: 0
            }),
            (8003, 3)
        );
        assert_eq!(
            Fault::register(InvalidDigit {
                position: 4,
                code: 0
            }),
            (8002, 4)
        );
    }
}
