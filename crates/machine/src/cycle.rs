//! The fast instruction cycle: the run loop of unobserved runs, doing the common instruction
//! with nothing but what it needs and handing every other one to the general step
//! ([`Machine::step`](crate::control)).
//!
//! An instruction takes the fast cycle when it is fetched from the drum and its word's record
//! in the drum's per-word cache ([`Cached`], worked out once per word at its first fetch after
//! a write or a change of configuration) has a fast [`Route`]: a valid word whose op code this
//! machine executes, without a device (no device interlock to wait for), whose data address is
//! legal for the op and is on the drum, in the registers (8000–8007) or in the IAS. The record
//! holds what the cycle asks of every execution: the op's dispatch key ([`FastOp`]) and
//! family, whether it reads or writes its DA and whether the arithmetic core checks its
//! operand, the word's drum positions and the fixed part of its execution time at either
//! parity of the drum position.
//! [`Route::Fast`] words (untagged) have their drum waits worked out once, and an IAS DA's
//! interlock and device work checked at every execution; [`Route::FastDeveloped`] words (index
//! tags) have their addresses developed and their waits worked out at every execution, as the
//! general step does. A drum operand is validity-checked once after each write: the drum
//! remembers a word that passed ([`Drum`](crate::drum) `operand_checked`), and the cycle then
//! tells the add and reset-add families that the operand is checked. Everything else — IAS
//! and register fetches, the
//! 533/652/IAS ops, a word that fails its validity check, an address error at the fetch or the
//! DA — goes through the general step, as does every instruction of an observed run (traces,
//! breakpoints and watchpoints see exactly what they saw before).
//!
//! The fast cycle does what the general step does for such a word, in the same order and with
//! the same timing (MACHINE.md §3.2), and executes it with the same op functions (`ops`),
//! leaving the machine's state after every instruction exactly as the general step would. The
//! drum position of the next fetch is carried from one instruction to the next (the
//! execution's position plus the word times it took, reduced mod 50 by a subtraction for the
//! common short execution) instead of dividing the clock by 50 at every instruction; it is
//! worked out from the clock again after every general step. A stop raised by the op is
//! finished by the same code as in the general step ([`Machine::execution_stop`]). The
//! instruction vectors, the kit's jobs, SOAP II's self-assembly and the trajectories check
//! that the two give the same results, stops, word times and cards.

use crate::control::{may_be_tagged, validity, Instr, EXECUTABLE};
use crate::drum::{Cached, Decoded, FastTiming, Route, Tag};
use crate::observer::NoObserver;
use crate::ops::FastOp;
use crate::stop::{Stop, StopKind};
use crate::Machine;
use isa::AddrClass;

/// `(to − from) mod 50` for drum positions below 50: the word times from position `from` to
/// position `to`.
#[inline(always)]
fn wait(from: u32, to: u32) -> u32 {
    let w = to + 50 - from;
    if w >= 50 {
        w - 50
    } else {
        w
    }
}

/// `x mod 50`, by one subtraction for the common `x` below 100.
#[inline(always)]
fn mod50(x: u32) -> u32 {
    if x < 50 {
        x
    } else if x < 100 {
        x - 50
    } else {
        x % 50
    }
}

impl Machine {
    /// Work out the route of the drum word at `ar` and record it, with the rest of the word's
    /// record, in the drum's cache.
    #[cold]
    #[inline(never)]
    fn work_out_route(&mut self, ar: u16) {
        let Some(d) = self.drum.decoded(ar) else {
            return self.drum.set_general(ar);
        };
        let Some(entry) = self.ops.0[d.op as usize] else {
            return self.drum.set_general(ar);
        };
        let info = entry.info;
        let s0 = [info.timing.fixed_part(0), info.timing.fixed_part(1)];
        if entry.device.is_some() || s0[0] > 255 || s0[1] > 255 {
            return self.drum.set_general(ar);
        }
        let four_k = self.config.drum == crate::DrumSize::K4;
        let tagged =
            if self.config.storage_unit && (four_k || may_be_tagged(d.da) || may_be_tagged(d.ia)) {
                isa::index_tag(d.da, d.ia, four_k)
            } else {
                None
            };
        let at_pos = (ar % 50) as u32;
        let record = Cached {
            decoded: d,
            route: Route::FastDeveloped,
            family: info.family,
            op: FastOp::of(info.family),
            da_legal: info.da,
            reads: info.reads,
            writes: info.writes,
            core_checks: entry.core_checks,
            fast: FastTiming {
                at_pos: at_pos as u8,
                s0: [s0[0] as u8, s0[1] as u8],
                ..FastTiming::default()
            },
            tag: Tag::default(),
        };
        if let Some(tag) = tagged {
            let reg = |r: Option<isa::IndexReg>| r.map_or(0, |r| r.index() as u8 + 1);
            let tag = Tag {
                da: tag.da,
                ia: tag.ia,
                da_reg: reg(tag.da_reg),
                ia_reg: reg(tag.ia_reg),
            };
            return self.drum.set_route(ar, Cached { tag, ..record });
        }
        if !self.fast_data_address(d.da, info.da) {
            return self.drum.set_general(ar);
        }
        let da_drum = (d.da as usize) < self.drum.len();
        let da_pos = if da_drum { (d.da % 50) as u32 } else { 0 };
        let (exec_pos, exec_wait) = if info.reads && da_drum {
            (da_pos, wait(at_pos, da_pos))
        } else {
            (at_pos, 0)
        };
        let fast = FastTiming {
            da_drum,
            da_ias: self.is_ias(d.da),
            da_pos: da_pos as u8,
            exec_pos: exec_pos as u8,
            exec_wait: exec_wait as u8,
            ..record.fast
        };
        self.drum.set_route(
            ar,
            Cached {
                route: Route::Fast,
                fast,
                ..record
            },
        );
    }

    /// True when the fast cycle can execute an op whose legal DA classes are `legal` with data
    /// address `da`: legal for the op, and on the drum, in the registers or in the IAS (not a
    /// tape unit, not the RAMAC ops' 9000, which only device ops name).
    #[inline(always)]
    fn fast_data_address(&self, da: u16, legal: AddrClass) -> bool {
        let class = self.class_of(da);
        class.intersects(legal)
            && legal != AddrClass::IAS_9000
            && ((da as usize) < self.drum.len() || class.intersects(EXECUTABLE))
    }

    /// The developed addresses of a [`Route::FastDeveloped`] word and the iteration and drum
    /// position of its execution (the IAS interlock waited for and the device work due fired,
    /// as in the general step), with its timing record for this execution; `None` (nothing
    /// changed) when the developed DA is one the fast cycle cannot take.
    #[inline(never)]
    fn developed(
        &mut self,
        ar: u16,
        ready: u64,
        p_ready: u32,
    ) -> Option<(u16, u16, u64, u32, FastTiming)> {
        let c = self.drum.cached(ar);
        let timing = self.config.timing;
        let mut f = c.fast;
        let da = self.index.developed_by(c.tag.da, c.tag.da_reg);
        f.da_drum = (da as usize) < self.drum.len();
        if f.da_drum {
            if !c.da_legal.intersects(AddrClass::DRUM) {
                return None;
            }
        } else if !self.fast_data_address(da, c.da_legal) {
            return None;
        }
        let ia = self.index.developed_by(c.tag.ia, c.tag.ia_reg);
        f.da_pos = if f.da_drum { (da % 50) as u8 } else { 0 };
        let da_ias = !f.da_drum && self.is_ias(da);
        let (mut t, mut p) = if timing {
            // Each tag costs a word time after the fetch.
            let tags = (c.tag.da_reg != 0) as u32 + (c.tag.ia_reg != 0) as u32;
            let p = mod50(f.at_pos as u32 + tags);
            (ready + (wait(p_ready, f.at_pos as u32) + tags) as u64, p)
        } else {
            (ready, p_ready)
        };
        if da_ias {
            (t, p) = self.ias_wait(t, p, c.reads && timing);
        } else if c.reads && f.da_drum && timing {
            t += wait(p, f.da_pos as u32) as u64;
            p = f.da_pos as u32;
        }
        f.da_ias = da_ias;
        Some((da, ia, t, p, f))
    }

    /// A word whose route is not [`Route::Fast`]: a [`Route::FastDeveloped`] word's developed
    /// addresses and execution (as [`Machine::developed`], PR set); `Err(true)` when the
    /// route was worked out now (look again), `Err(false)` for the general step. Out of line,
    /// so that the fast cycle's test is for [`Route::Fast`] alone (inline, the four routes
    /// became a jump table).
    #[inline(never)]
    fn not_fast(
        &mut self,
        ar: u16,
        route: Route,
        ready: u64,
        p_ready: u32,
    ) -> Result<(u16, u16, u64, u32, FastTiming), bool> {
        match route {
            Route::FastDeveloped => match self.developed(ar, ready, p_ready) {
                Some((da, ia, t, p, f)) => {
                    self.pr = Decoded {
                        da,
                        ia,
                        ..self.drum.cached(ar).decoded
                    };
                    Ok((da, ia, t, p, f))
                }
                None => Err(false),
            },
            Route::Unknown => {
                self.work_out_route(ar);
                Err(true)
            }
            _ => Err(false),
        }
    }

    /// An IAS data address at iteration `t`, drum position `p`: its interlock waited for (for
    /// a read with timing on, `interlock`) and the device work due done, as in the general
    /// step; the iteration and position after (the position kept when nothing was waited for).
    #[inline(always)]
    fn ias_wait(&mut self, t: u64, p: u32, interlock: bool) -> (u64, u32) {
        let free = self.ias_ready(t, interlock);
        if free == t {
            (t, p)
        } else {
            (free, self.timing.position(free))
        }
    }

    /// The general step, out of line (the fast loop stays small).
    #[inline(never)]
    fn step_general(&mut self) -> Result<(), Stop> {
        self.step(&mut NoObserver)
    }

    /// Run an unobserved GO or continuation until a stop, or until `instructions_end`
    /// instructions have been executed or the next fetch would be at or after iteration
    /// `ready_end` (the limits of [`Machine::run`](crate::control)).
    pub(crate) fn run_unobserved(&mut self, instructions_end: u64, ready_end: u64) -> Stop {
        let timing = self.config.timing;
        let overflow_stops = self.console.overflow_stop;
        loop {
            // The drum position at `ready`, carried from instruction to instruction.
            let mut p_ready = self.timing.position(self.timing.ready);
            loop {
                let ready = self.timing.ready;
                if self.counters.instructions >= instructions_end || ready >= ready_end {
                    return self.stop_before_fetch(StopKind::Limit);
                }
                let ar = self.ar;
                let Some(&c) = self.drum.cached_on_drum(ar) else {
                    break;
                };
                let d = c.decoded;
                // The developed addresses, and the iteration and drum position of the
                // execution.
                let (da, ia, t, p, f) = if c.route == Route::Fast {
                    let f = c.fast;
                    let (mut t, mut p) = if timing {
                        let w = wait(p_ready, f.at_pos as u32) + f.exec_wait as u32;
                        (ready + w as u64, f.exec_pos as u32)
                    } else {
                        (ready, p_ready)
                    };
                    if f.da_ias {
                        (t, p) = self.ias_wait(t, p, c.reads && timing);
                    }
                    self.pr = d;
                    (d.da, d.ia, t, p, f)
                } else {
                    match self.not_fast(ar, c.route, ready, p_ready) {
                        Ok(go) => go,
                        Err(true) => continue,
                        Err(false) => break,
                    }
                };
                self.ic = ar;
                self.prop = d.op;
                self.ar = da;
                let (saved_dist, saved_ring) = (self.dist, self.ias.ring);
                let mut prechecked = false;
                if c.reads {
                    // The operand, into the distributor (stored straight from where it is).
                    if f.da_drum {
                        self.dist = self.drum.get(da);
                        // A drum word is checked once after each write (the drum remembers
                        // that it passed until the next write); a word that fails is left to
                        // the check below or to the core's.
                        prechecked = self.drum.operand_checked(da);
                        if !prechecked && self.dist.is_valid() {
                            self.drum.set_operand_checked(da);
                            prechecked = true;
                        }
                    } else if f.da_ias {
                        self.dist = self.ias.get((da - 9000) as usize);
                    } else {
                        let read = if c.core_checks {
                            self.read_raw(da)
                        } else {
                            self.read_checked(da)
                        };
                        match read {
                            Ok(w) => self.dist = w,
                            Err(kind) => return self.operand_stop(t, kind, d),
                        }
                    }
                    if !c.core_checks && !prechecked && !self.dist.is_valid() {
                        // Nothing executed: the distributor keeps what it held.
                        let kind = validity(da, &self.dist);
                        self.dist = saved_dist;
                        return self.operand_stop(t, kind, d);
                    }
                }
                if f.da_ias {
                    // Every IAS DA moves the timing ring to it.
                    self.ias.ring = (da - 9000) as u8;
                }
                let x = Instr {
                    family: c.family,
                    da,
                    ia,
                    t,
                    s0: f.s0[(p & 1) as usize] as u32,
                };
                let done = match self.execute_fast(c.op, &x, prechecked) {
                    Ok(done) => done,
                    Err(kind) => {
                        // A copy, so that `x` itself can stay in registers.
                        let x = Instr { ..x };
                        let saved = (saved_dist, saved_ring);
                        let (stop, _) = self.execution_stop(kind, c.core_checks, &x, saved, d);
                        return stop;
                    }
                };
                self.counters.instructions += 1;
                let s = done.s;
                // The next fetch's earliest iteration and its drum position.
                let (next, p_next) = if !timing {
                    (t + 1, mod50(p + 1))
                } else if c.writes && f.da_drum {
                    // The write waits for the DA to come under the heads.
                    let w = wait(mod50(p + s), f.da_pos as u32);
                    (t + (s + w + 1) as u64, mod50(f.da_pos as u32 + 1))
                } else if c.writes && f.da_ias {
                    // The write waits for the IAS interlock.
                    let end = t + s as u64;
                    let free = self.ias_ready(end, true);
                    if free == end {
                        (end + 1, mod50(p + s + 1))
                    } else {
                        (free + 1, self.timing.position(free + 1))
                    }
                } else {
                    (t + (s + 1) as u64, mod50(p + s + 1))
                };
                // (`timing.now`, one before `ready` between instructions, is set by every
                // way out of the loop instead: the stops and the general step.)
                self.timing.ready = next;
                if overflow_stops & self.overflow {
                    return self.overflow_stop(d);
                }
                self.ar = if done.branch { da } else { ia };
                p_ready = p_next;
            }
            if let Err(stop) = self.step_general() {
                return stop;
            }
        }
    }

    /// The stop for an operand that could not be read (a validity check, a register that does
    /// not exist): nothing executed.
    #[cold]
    #[inline(never)]
    fn operand_stop(&mut self, t: u64, kind: StopKind, word: Decoded) -> Stop {
        self.stop_at(t, kind, Some(word))
    }

    /// The overflow stop after an instruction that set the indicator (switch on STOP).
    #[cold]
    #[inline(never)]
    fn overflow_stop(&mut self, word: Decoded) -> Stop {
        let now = self.timing.ready - 1;
        self.stop_at(now, StopKind::Overflow, Some(word))
    }
}
