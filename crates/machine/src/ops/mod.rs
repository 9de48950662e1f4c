//! The op-code families: one function per family, one file per group, dispatched from the
//! op-code table's [`isa::Family`].

mod arith;
mod branch;
mod float;
mod ias_ops;
mod index_ops;
mod shift;
mod store;
mod tlu;

use crate::control::{Done, Exec, Instr};
use crate::devices::DeviceId;
use crate::stop::StopKind;
use crate::Machine;
use isa::Family as F;

/// The op families the fast cycle dispatches itself, each add and reset-add form with its flags
/// as constants: one byte of the drum's per-word record (`drum::Cached`), worked out once per
/// word from its family ([`FastOp::of`]). Every other family is [`FastOp::Other`], executed
/// through [`Machine::execute`].
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub(crate) enum FastOp {
    #[default]
    Other,
    AddUpper,
    SubtractUpper,
    AddLower,
    SubtractLower,
    ResetAddUpper,
    ResetSubtractUpper,
    ResetAddLower,
    ResetSubtractLower,
    Multiply,
    Divide,
    StoreLower,
    StoreUpper,
    StoreDistributor,
    LoadDistributor,
    BranchUpperNonZero,
    BranchNonZero,
    BranchMinus,
    BranchOverflow,
    FloatAdd,
    FloatSubtract,
    FloatMultiply,
    FloatDivide,
}

impl FastOp {
    /// The fast cycle's key for `family`.
    pub(crate) fn of(family: F) -> FastOp {
        use biquinary::float::AddKind;
        match family {
            F::Add {
                upper,
                negate,
                absolute: false,
            } => match (upper, negate) {
                (true, false) => FastOp::AddUpper,
                (true, true) => FastOp::SubtractUpper,
                (false, false) => FastOp::AddLower,
                (false, true) => FastOp::SubtractLower,
            },
            F::ResetAdd {
                upper,
                negate,
                absolute: false,
            } => match (upper, negate) {
                (true, false) => FastOp::ResetAddUpper,
                (true, true) => FastOp::ResetSubtractUpper,
                (false, false) => FastOp::ResetAddLower,
                (false, true) => FastOp::ResetSubtractLower,
            },
            F::Multiply => FastOp::Multiply,
            F::Divide { reset_upper: false } => FastOp::Divide,
            F::StoreLower => FastOp::StoreLower,
            F::StoreUpper => FastOp::StoreUpper,
            F::StoreDistributor => FastOp::StoreDistributor,
            F::LoadDistributor => FastOp::LoadDistributor,
            F::BranchUpperNonZero => FastOp::BranchUpperNonZero,
            F::BranchNonZero => FastOp::BranchNonZero,
            F::BranchMinus => FastOp::BranchMinus,
            F::BranchOverflow => FastOp::BranchOverflow,
            F::FloatAdd(AddKind::Add) => FastOp::FloatAdd,
            F::FloatAdd(AddKind::Subtract) => FastOp::FloatSubtract,
            F::FloatMultiply => FastOp::FloatMultiply,
            F::FloatDivide => FastOp::FloatDivide,
            _ => FastOp::Other,
        }
    }
}

impl Machine {
    /// Execute one instruction (operand already read for R ops). Inlined into both cycles, so
    /// that the instruction's fields stay in registers.
    #[inline(always)]
    pub(crate) fn execute(&mut self, x: &Instr) -> Exec {
        match x.family {
            F::NoOperation => self.no_operation(x),
            F::Stop => self.programmed_stop(),
            F::ResetAdd {
                upper,
                negate,
                absolute,
            } => self.reset_add(x, upper, negate, absolute, false),
            F::Add {
                upper,
                negate,
                absolute,
            } => self.add(x, upper, negate, absolute, false),
            F::Multiply => self.multiply(x),
            F::Divide { reset_upper } => self.divide(x, reset_upper),
            F::StoreLower => self.store_lower(x),
            F::StoreUpper => self.store_upper(x),
            F::StoreDataAddress => self.store_address(x, 8, 5),
            F::StoreInstructionAddress => self.store_address(x, 4, 1),
            F::StoreDistributor => self.store_distributor(x),
            F::LoadDistributor => Ok(Done::next(x.s0)),
            F::ShiftRight => self.shift_right(x),
            F::ShiftRightRound => self.shift_right_round(x),
            F::ShiftLeft => self.shift_left(x),
            F::ShiftLeftCount => self.shift_left_count(x),
            F::BranchUpperNonZero => self.branch_upper_non_zero(x),
            F::BranchNonZero => self.branch_non_zero(x),
            F::BranchMinus => self.branch_minus(x),
            F::BranchOverflow => self.branch_overflow(x),
            F::BranchIndexNonZero(r) => self.branch_index(x, r, false),
            F::BranchIndexMinus(r) => self.branch_index(x, r, true),
            F::BranchDigit8 { position } => self.branch_digit_8(x, position),
            F::IndexLoad { reg, negate } => self.index_load(x, reg, negate),
            F::IndexAdd { reg, negate } => self.index_add(x, reg, negate),
            F::FloatAdd(kind) => self.float_add(x, kind),
            F::FloatMultiply => self.float_multiply(x),
            F::FloatDivide => self.float_divide(x),
            F::TableLookup { equal } => self.table_lookup(x, equal),
            F::SetRing | F::IasLoad { .. } | F::IasStore { .. } => {
                self.io_execute(DeviceId::Ias, x)
            }
            F::CardRead { .. } | F::CardPunch { .. } => self.io_execute(DeviceId::ReadPunch, x),
            F::Tape(_) | F::TapeBranch { .. } => self.io_execute(DeviceId::Tape, x),
            F::Ramac(_) => self.io_execute(DeviceId::Ramac, x),
            F::NotImplemented => Err(StopKind::UnknownOpcode),
        }
    }

    /// The fast cycle's dispatcher, keyed by the word's [`FastOp`]: the short, common
    /// families inlined with their flags as constants (so that the instruction's fields stay in
    /// registers), the long ones called straight (with a copy of `x`, for the same reason),
    /// every other one through [`Machine::execute`] out of line. `prechecked`: the operand in
    /// the distributor has been validity-checked already (a drum word that passed the check and
    /// has not been written since); the add and reset-add families then have the core check
    /// only the accumulator.
    #[inline(always)]
    pub(crate) fn execute_fast(&mut self, op: FastOp, x: &Instr, prechecked: bool) -> Exec {
        match op {
            FastOp::Other => {
                // A copy, so that `x` itself can stay in registers on the inlined arms.
                let x = *x;
                self.execute_out_of_line(&x)
            }
            FastOp::AddUpper => self.add(x, true, false, false, prechecked),
            FastOp::SubtractUpper => self.add(x, true, true, false, prechecked),
            FastOp::AddLower => self.add(x, false, false, false, prechecked),
            FastOp::SubtractLower => self.add(x, false, true, false, prechecked),
            FastOp::ResetAddUpper => self.reset_add(x, true, false, false, prechecked),
            FastOp::ResetSubtractUpper => self.reset_add(x, true, true, false, prechecked),
            FastOp::ResetAddLower => self.reset_add(x, false, false, false, prechecked),
            FastOp::ResetSubtractLower => self.reset_add(x, false, true, false, prechecked),
            FastOp::Multiply => self.multiply(&{ *x }),
            FastOp::Divide => self.divide(&{ *x }, false),
            FastOp::StoreLower => self.store_lower(x),
            FastOp::StoreUpper => self.store_upper(x),
            FastOp::StoreDistributor => self.store_distributor(x),
            FastOp::LoadDistributor => Ok(Done::next(x.s0)),
            FastOp::BranchUpperNonZero => self.branch_upper_non_zero(x),
            FastOp::BranchNonZero => self.branch_non_zero(x),
            FastOp::BranchMinus => self.branch_minus(x),
            FastOp::BranchOverflow => self.branch_overflow(x),
            FastOp::FloatAdd => self.float_add(&{ *x }, biquinary::float::AddKind::Add),
            FastOp::FloatSubtract => self.float_add(&{ *x }, biquinary::float::AddKind::Subtract),
            FastOp::FloatMultiply => self.float_multiply(&{ *x }),
            FastOp::FloatDivide => self.float_divide(&{ *x }),
        }
    }

    /// [`Machine::execute`], not inlined.
    #[inline(never)]
    fn execute_out_of_line(&mut self, x: &Instr) -> Exec {
        self.execute(x)
    }

    /// NOP; SIMH's idle detector stops on a NOP at 0000 whose IA is 0000.
    fn no_operation(&mut self, x: &Instr) -> Exec {
        if self.ic == 0 && x.ia == 0 {
            self.ar = 0;
            return Err(StopKind::Halt);
        }
        Ok(Done::next(x.s0))
    }

    /// HLT: stop if the programmed-stop switch is on STOP (AR shows the DA).
    fn programmed_stop(&mut self) -> Exec {
        if self.console.programmed_stop {
            Err(StopKind::Programmed)
        } else {
            Ok(Done::next(0))
        }
    }
}
