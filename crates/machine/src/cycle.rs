//! The fast instruction cycle: the common case of [`Machine::step`](crate::control) done with
//! nothing but what it needs, for unobserved runs.
//!
//! An instruction takes the fast cycle when it is fetched from the drum and its word's
//! [`Route`] (kept in the drum's per-word cache, worked out once per word at its first fetch
//! after a write or a change of configuration) is one of the fast ones: a valid word whose op
//! code this machine executes, without a device (no device interlock to wait for), whose data
//! address is legal for the op and is on the drum, in the registers (8000–8007) or in the IAS.
//! [`Route::Fast`] words (untagged, DA on the drum or in the registers) have their drum waits
//! and fixed execution time worked out once; [`Route::FastDeveloped`] words (index tags, or an
//! IAS DA with its timing ring and interlock) have their addresses developed and their waits
//! worked out at every execution, as the general step does. Everything else — IAS and register
//! fetches, the 533/652/IAS ops, a word that fails its validity check, an address error at the
//! fetch or the DA — goes through the general step, as does every instruction of an observed
//! run (traces, breakpoints and watchpoints see exactly what they saw before).
//!
//! The fast cycle does what the general step does for such a word, in the same order and with
//! the same timing (MACHINE.md §3.2), and executes it with the same op functions (`ops`):
//! the drum waits are worked out from the drum position of the fetch, computed once per
//! instruction, and the word's cached DA position, with conditional subtractions instead of
//! `%` chains; a stop raised by the op is finished by the same code as in the general step
//! ([`Machine::execution_stop`]). The instruction vectors, the kit's jobs, SOAP II's
//! self-assembly and the trajectories check that the two give the same results, stops, word
//! times and cards.

use crate::control::{may_be_tagged, validity, Instr, EXECUTABLE};
use crate::drum::{Decoded, FastTiming, Route, Tag};
use crate::observer::NoObserver;
use crate::stop::Stop;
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

impl Machine {
    /// Work out the route of the drum word at `ar` (and record it with the fast cycle's timing).
    #[cold]
    #[inline(never)]
    fn work_out_route(&mut self, ar: u16) -> Route {
        let Some(d) = self.drum.decoded(ar) else {
            return Route::General;
        };
        let Some(entry) = self.ops.0[d.op as usize] else {
            return Route::General;
        };
        let four_k = self.config.drum == crate::DrumSize::K4;
        let tagged =
            if self.config.storage_unit && (four_k || may_be_tagged(d.da) || may_be_tagged(d.ia)) {
                isa::index_tag(d.da, d.ia, four_k)
            } else {
                None
            };
        let general = |m: &mut Machine| {
            m.drum
                .set_route(ar, Route::General, FastTiming::default(), Tag::default());
            Route::General
        };
        if entry.device.is_some() {
            return general(self);
        }
        let at_pos = (ar % 50) as u32;
        let developed = |m: &mut Machine, tag: Tag| {
            let timing = FastTiming {
                at_pos: at_pos as u8,
                ..FastTiming::default()
            };
            m.drum.set_route(ar, Route::FastDeveloped, timing, tag);
            Route::FastDeveloped
        };
        if let Some(tag) = tagged {
            let reg = |r: Option<isa::IndexReg>| r.map_or(0, |r| r.index() as u8 + 1);
            let tag = Tag {
                da: tag.da,
                ia: tag.ia,
                da_reg: reg(tag.da_reg),
                ia_reg: reg(tag.ia_reg),
            };
            return developed(self, tag);
        }
        if !self.fast_data_address(d.da, entry.info) {
            return general(self);
        }
        if self.is_ias(d.da) {
            let tag = Tag {
                da: d.da,
                ia: d.ia,
                ..Tag::default()
            };
            return developed(self, tag);
        }
        let da_drum = (d.da as usize) < self.drum.len();
        let da_pos = if da_drum { (d.da % 50) as u32 } else { 0 };
        let (exec_pos, exec_wait) = if entry.info.reads && da_drum {
            (da_pos, wait(at_pos, da_pos))
        } else {
            (at_pos, 0)
        };
        let timing = FastTiming {
            da_drum,
            da_ias: false,
            at_pos: at_pos as u8,
            da_pos: da_pos as u8,
            exec_pos: exec_pos as u8,
            exec_wait: exec_wait as u8,
            s0: entry.info.timing.fixed_part(exec_pos) as u16,
        };
        self.drum.set_route(ar, Route::Fast, timing, Tag::default());
        Route::Fast
    }

    /// True when the fast cycle can execute an op of `info` with data address `da`: legal for
    /// the op, and on the drum, in the registers or in the IAS (not a tape unit, not the
    /// RAMAC ops' 9000, which only device ops name).
    #[inline(always)]
    fn fast_data_address(&self, da: u16, info: &isa::OpInfo) -> bool {
        let class = self.class_of(da);
        class.intersects(info.da)
            && info.da != AddrClass::IAS_9000
            && ((da as usize) < self.drum.len() || class.intersects(EXECUTABLE))
    }

    /// The developed addresses of a [`Route::FastDeveloped`] word and the iteration, drum
    /// position and fixed time of its execution (the IAS interlock waited for and the device
    /// work due fired, as in the general step), with its timing record for this execution;
    /// `None` (nothing changed) when the developed DA is one the fast cycle cannot take.
    #[inline(never)]
    #[allow(clippy::type_complexity)]
    fn developed(
        &mut self,
        c: &crate::drum::Cached,
        info: &isa::OpInfo,
        ready: u64,
        p_ready: u32,
    ) -> Option<(u16, u16, u64, u32, u32, FastTiming)> {
        let timing = self.config.timing;
        let mut f = c.fast;
        let da = self.index.developed_by(c.tag.da, c.tag.da_reg);
        if !self.fast_data_address(da, info) {
            return None;
        }
        let ia = self.index.developed_by(c.tag.ia, c.tag.ia_reg);
        f.da_drum = (da as usize) < self.drum.len();
        f.da_pos = if f.da_drum { (da % 50) as u8 } else { 0 };
        let da_ias = !f.da_drum && self.is_ias(da);
        let (mut t, mut p) = if timing {
            // Each tag costs a word time after the fetch.
            let tags = (c.tag.da_reg != 0) as u32 + (c.tag.ia_reg != 0) as u32;
            let mut p = f.at_pos as u32 + tags;
            if p >= 50 {
                p -= 50;
            }
            (ready + (wait(p_ready, f.at_pos as u32) + tags) as u64, p)
        } else {
            (ready, p_ready)
        };
        if da_ias {
            // The IAS: its interlock (for a read with timing on), and the device work due.
            t = self.ias_ready(t, info.reads && timing);
            p = self.timing.position(t);
        } else if info.reads && f.da_drum && timing {
            t += wait(p, f.da_pos as u32) as u64;
            p = f.da_pos as u32;
        }
        f.da_ias = da_ias;
        self.pr = Decoded {
            da,
            ia,
            ..c.decoded
        };
        Some((da, ia, t, p, info.timing.fixed_part(p), f))
    }

    /// The general step, out of line (the fast loop stays small).
    #[inline(never)]
    fn step_general(&mut self) -> Result<(), Stop> {
        self.step(&mut NoObserver)
    }

    /// One instruction of an unobserved run: the fast cycle when the word at AR takes it, the
    /// general step otherwise.
    #[inline(always)]
    pub(crate) fn step_unobserved(&mut self) -> Result<(), Stop> {
        let ar = self.ar;
        if (ar as usize) >= self.drum.len() {
            return self.step_general();
        }
        let mut c = self.drum.cached(ar);
        if c.route == Route::Unknown {
            self.work_out_route(ar);
            c = self.drum.cached(ar);
        }
        if c.route == Route::General || c.route == Route::Unknown {
            return self.step_general();
        }
        let Some(entry) = self.ops.0[c.decoded.op as usize] else {
            return self.step_general();
        };
        let info = entry.info;
        let (d, mut f) = (c.decoded, c.fast);
        let timing = self.config.timing;
        let ready = self.timing.ready;
        // The drum position at `ready`.
        let p_ready = self.timing.position(ready);
        // The developed addresses, and the iteration, drum position and fixed execution time
        // of the execution.
        let (da, ia, t, p, s0) = if c.route == Route::Fast {
            let (t, p, s0) = if timing {
                let t = ready + (wait(p_ready, f.at_pos as u32) + f.exec_wait as u32) as u64;
                (t, f.exec_pos as u32, f.s0 as u32)
            } else {
                (ready, p_ready, info.timing.fixed_part(p_ready))
            };
            self.pr = d;
            (d.da, d.ia, t, p, s0)
        } else {
            match self.developed(&c, info, ready, p_ready) {
                Some((da, ia, t, p, s0, developed)) => {
                    f = developed;
                    (da, ia, t, p, s0)
                }
                None => return self.step_general(),
            }
        };
        self.ic = ar;
        self.prop = d.op;
        self.ar = da;
        let saved = (self.dist, self.ias.ring);
        let mut operand = biquinary::Word::ZERO;
        if info.reads {
            if f.da_drum || f.da_ias {
                operand = self.storage_word(da);
                if !entry.core_checks && !operand.is_valid() {
                    return Err(self.operand_stop(t, validity(da, &operand), d));
                }
            } else {
                let read = if entry.core_checks {
                    self.read_raw(da)
                } else {
                    self.read_checked(da)
                };
                match read {
                    Ok(w) => operand = w,
                    Err(kind) => return Err(self.operand_stop(t, kind, d)),
                }
            }
            self.dist = operand;
        }
        if f.da_ias {
            // Every IAS DA moves the timing ring to it.
            self.ias.ring = (da - 9000) as u8;
        }
        let x = Instr {
            info,
            da,
            ia,
            t,
            s0,
            operand,
        };
        let done = match self.execute(&x) {
            Ok(done) => done,
            Err(kind) => {
                let (stop, _) = self.execution_stop(kind, entry.core_checks, &x, saved, d);
                return Err(stop);
            }
        };
        self.counters.instructions += 1;
        let end = t + done.s as u64;
        self.timing.ready = if !timing {
            t + 1
        } else if info.writes && f.da_drum {
            let at_end = (p + done.s % 50) % 50;
            end + wait(at_end, f.da_pos as u32) as u64 + 1
        } else if info.writes && f.da_ias {
            self.ias_ready(end, true) + 1
        } else {
            end + 1
        };
        self.timing.now = self.timing.ready - 1;
        if self.overflow && self.console.overflow_stop {
            return Err(self.overflow_stop(d));
        }
        self.ar = if done.branch { da } else { ia };
        Ok(())
    }

    /// The stop for an operand that could not be read (a validity check, a register that does
    /// not exist): nothing executed.
    #[cold]
    #[inline(never)]
    fn operand_stop(&mut self, t: u64, kind: crate::StopKind, word: crate::drum::Decoded) -> Stop {
        self.stop_at(t, kind, Some(word))
    }

    /// The overflow stop after an instruction that set the indicator (switch on STOP).
    #[cold]
    #[inline(never)]
    fn overflow_stop(&mut self, word: crate::drum::Decoded) -> Stop {
        let now = self.timing.now;
        self.stop_at(now, crate::StopKind::Overflow, Some(word))
    }
}
