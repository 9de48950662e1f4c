//! Fixed-point arithmetic: reset-add, add/subtract (upper and lower), multiply, divide
//! (MACHINE.md §2.1–2.3), all done by the arithmetic core (`biquinary::Accumulator`) on the
//! bi-quinary digits, which validity-checks the operand and the accumulator as it works.

use crate::accumulator::Fault;
use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::Machine;
use biquinary::{DivideError, Word};

/// The sign of `operand` as an add or reset-add op presents it: made absolute and/or negated
/// (the word itself is passed on unchanged, so a faulty sign is still checked as it is).
#[inline(always)]
fn presented_sign(operand: &Word, negate: bool, absolute: bool) -> bool {
    (operand.is_negative() && !absolute) != negate
}

impl Machine {
    /// The validity stop for a digit the core found invalid: the operand's address (the DA) or
    /// the accumulator register.
    #[cold]
    pub(crate) fn fault_stop(&self, da: u16, f: Fault) -> StopKind {
        match f {
            Fault::Operand(e) => StopKind::Validity {
                address: da,
                position: e.position,
            },
            Fault::Accumulator(e) => {
                let (address, position) = Fault::register(e);
                StopKind::Validity { address, position }
            }
        }
    }

    /// RAU, RSU, RAL, RSL, RAM, RSM (`prechecked` as for [`Machine::add`]).
    #[inline]
    pub(super) fn reset_add(
        &mut self,
        x: &Instr,
        upper: bool,
        negate: bool,
        absolute: bool,
        prechecked: bool,
    ) -> Exec {
        let negative = presented_sign(&self.dist, negate, absolute);
        let operand = &self.dist;
        let r = if prechecked {
            self.acc
                .apply(|a| a.reset_add_prechecked(operand, negative, upper))
        } else {
            self.acc
                .apply(|a| a.reset_add_signed(operand, negative, upper))
        };
        if let Err(e) = r {
            return Err(self.fault_stop(x.da, Fault::locate(e, &self.dist)));
        }
        Ok(Done::next(x.s0))
    }

    /// AUP, SUP, ALO, SLO, AML, SML (`prechecked`: the operand has been validity-checked
    /// already, so the core checks only the accumulator).
    #[inline(always)]
    pub(super) fn add(
        &mut self,
        x: &Instr,
        upper: bool,
        negate: bool,
        absolute: bool,
        prechecked: bool,
    ) -> Exec {
        let negative = presented_sign(&self.dist, negate, absolute);
        if prechecked && self.acc.counter_step(&self.dist, negative, upper) {
            // A counter's step: no overflow, no complement.
            return Ok(Done::next(x.s0));
        }
        let r = match self.acc.add_signed(&self.dist, negative, upper, prechecked) {
            Ok(r) => r,
            Err(f) => return Err(self.fault_stop(x.da, f)),
        };
        if r.minus_zero_shortcut {
            return Ok(Done::next(0));
        }
        self.overflow |= r.overflow;
        Ok(Done::next(x.s0 + 2 * r.complemented as u32))
    }

    /// MPY: upper × operand, the original lower entering the product's upper half (§2.2).
    #[inline(never)]
    pub(super) fn multiply(&mut self, x: &Instr) -> Exec {
        let op = self.dist;
        let out = match self.acc.apply(|a| a.multiply(op)) {
            Ok(out) => out,
            Err(e) => return Err(self.fault_stop(x.da, Fault::locate(e, &op))),
        };
        if out.minus_zero_shortcut {
            return Ok(Done::next(0));
        }
        self.overflow |= out.overflow;
        Ok(Done::next(x.s0 + 18 * out.additions))
    }

    /// DIV / DVR: quotient to the lower half, remainder to the upper (§2.3); a zero divisor or
    /// |divisor| ≤ |upper| stops with overflow, the accumulator unchanged.
    #[inline(never)]
    pub(super) fn divide(&mut self, x: &Instr, reset_upper: bool) -> Exec {
        let op = self.dist;
        match self.acc.apply(|a| a.divide(op, reset_upper)) {
            Ok(out) => Ok(Done::next(x.s0 + 18 * out.subtractions)),
            Err(DivideError::Overflow) => {
                self.overflow = true;
                Err(StopKind::Overflow)
            }
            Err(DivideError::Invalid(e)) => Err(self.fault_stop(x.da, Fault::locate(e, &op))),
        }
    }
}
