//! The per-instruction observer hook of the instruction cycle: what a trace, a breakpoint or a
//! watchpoint needs, at no cost when nobody observes.
//!
//! [`Machine::go_observed`] and [`Machine::resume_observed`] take any `O: Observer` and are
//! monomorphised for it; [`Machine::go`] and [`Machine::resume`] pass [`NoObserver`], whose
//! methods are empty and inlined, so the plain run loop compiles to what it would be without the
//! hook. The observer is told twice per instruction:
//!
//! * [`Observer::before_fetch`], with the machine as it is before the next fetch (AR is the
//!   address about to be fetched): returning [`ControlFlow::Break`] stops the machine there with
//!   [`StopKind::Break`](crate::StopKind::Break) (a breakpoint: nothing is fetched, no time
//!   passes, AR is unchanged, so `resume` continues with exactly that fetch);
//! * [`Observer::executed`], after an instruction was executed (also one that ends in a stop,
//!   whose kind is in [`Executed::stop`]), with the machine as the instruction left it: the
//!   registers, accumulator, distributor and storage are read through the `&Machine`'s public
//!   getters. Returning `Break` stops the machine after it with `StopKind::Break` (a
//!   watchpoint), AR then being the next instruction's address; a stop the instruction made
//!   itself wins over the observer's.
//!
//! A fetch that fails (address error, validity check, unknown op code) is not an executed
//! instruction: the run stops and only `before_fetch` was called for it.
//!
//! This interface is stable: the `inspect` work (trace, break, watch, console) and the 652
//! interlocks are built on it. Add methods only with default bodies.
//!
//! [`Machine::go_observed`]: crate::Machine::go_observed
//! [`Machine::resume_observed`]: crate::Machine::resume_observed
//! [`Machine::go`]: crate::Machine::go
//! [`Machine::resume`]: crate::Machine::resume

pub use std::ops::ControlFlow;

use crate::{Machine, StopKind};
use biquinary::Word;
use isa::OpInfo;

/// One executed instruction, as the control unit saw it.
///
/// Times are absolute word-time iterations of the machine's clock ([`Machine::clock`]): the
/// clock reads `end` after the instruction. `ready ≤ fetch ≤ exec ≤ end`.
#[derive(Clone, Copy, Debug)]
pub struct Executed {
    /// The address the instruction was fetched from (SIMH's IC).
    pub ic: u16,
    /// The op code's table row.
    pub info: &'static OpInfo,
    /// The instruction word as stored (before index tagging).
    pub instruction: Word,
    /// The data address after index tagging.
    pub da: u16,
    /// The instruction address after index tagging.
    pub ia: u16,
    /// Number of index tags applied (one word time each).
    pub tags: u8,
    /// The iteration from which the machine was ready to fetch this instruction.
    pub ready: u64,
    /// The iteration of the fetch (the instruction's word under the heads, for a drum address).
    pub fetch: u64,
    /// The iteration of execution (after tags, interlocks and the operand's drum wait).
    pub exec: u64,
    /// The last iteration the instruction consumed (execution word times and a store's wait
    /// included); the next fetch can happen at `end + 1` at the earliest.
    pub end: u64,
    /// Word times spent waiting for the drum: for the instruction word, for the operand and for
    /// a store's write position.
    pub drum_wait: u64,
    /// Word times spent waiting for an interlock (card reader/punch).
    pub interlock_wait: u64,
    /// Execution word times S charged by the op (MACHINE.md §2 column S).
    pub execution: u32,
    /// The next instruction is taken from the DA (a taken branch or a load card).
    pub branched: bool,
    /// The stop this instruction ended in, if any (programmed stop, overflow stop, an error
    /// found while executing).
    pub stop: Option<StopKind>,
}

impl Executed {
    /// Word times from ready to the end (the instruction's whole cost).
    pub fn word_times(&self) -> u64 {
        self.end + 1 - self.ready
    }
}

/// Watches the instruction cycle; every method has an empty default body.
pub trait Observer {
    /// False only for [`NoObserver`]: the cycle then builds no [`Executed`] record at all.
    const ACTIVE: bool = true;

    /// Before each fetch (AR = the address to fetch from). `Break` stops with
    /// [`StopKind::Break`] before anything happens.
    #[inline(always)]
    fn before_fetch(&mut self, machine: &Machine) -> ControlFlow<()> {
        let _ = machine;
        ControlFlow::Continue(())
    }

    /// After each executed instruction. `Break` stops with [`StopKind::Break`] after it.
    #[inline(always)]
    fn executed(&mut self, machine: &Machine, event: &Executed) -> ControlFlow<()> {
        let _ = (machine, event);
        ControlFlow::Continue(())
    }
}

/// The observer of an unobserved run: nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoObserver;

impl Observer for NoObserver {
    const ACTIVE: bool = false;
}

impl<O: Observer + ?Sized> Observer for &mut O {
    const ACTIVE: bool = O::ACTIVE;
    #[inline(always)]
    fn before_fetch(&mut self, machine: &Machine) -> ControlFlow<()> {
        (**self).before_fetch(machine)
    }
    #[inline(always)]
    fn executed(&mut self, machine: &Machine, event: &Executed) -> ControlFlow<()> {
        (**self).executed(machine, event)
    }
}

/// An observer made of a closure called after each executed instruction.
pub struct OnExecuted<F>(pub F);

impl<F: FnMut(&Machine, &Executed) -> ControlFlow<()>> Observer for OnExecuted<F> {
    #[inline(always)]
    fn executed(&mut self, machine: &Machine, event: &Executed) -> ControlFlow<()> {
        (self.0)(machine, event)
    }
}
