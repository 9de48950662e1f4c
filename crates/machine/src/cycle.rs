//! The fast instruction cycle: the common case of [`Machine::step`](crate::control) done with
//! nothing but what it needs, for unobserved runs.
//!
//! An instruction takes the fast cycle when it is fetched from the drum and its word's
//! [`Route`] (kept in the drum's per-word cache, worked out once per word at its first fetch
//! after a write or a change of configuration) is [`Route::Fast`]: a valid word whose op code
//! this machine executes, without an index tag, without a device (no interlock to wait for, no
//! event to fire), whose data address is legal for the op and is on the drum or in the
//! registers (8000–8007), not in the IAS (whose timing ring and interlock the general step
//! handles). Everything else — IAS and register fetches, tagged words, the 533/652/IAS ops, a
//! word that fails its validity check, an address error at the fetch or the DA — goes through
//! the general step, as does every instruction of an observed run (traces, breakpoints and
//! watchpoints see exactly what they saw before).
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
use crate::drum::{FastTiming, Route};
use crate::observer::NoObserver;
use crate::stop::Stop;
use crate::Machine;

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
        let four_k = self.config.drum == crate::DrumSize::K4;
        let tagged = self.config.storage_unit
            && (four_k || may_be_tagged(d.da) || may_be_tagged(d.ia))
            && isa::index_tag(d.da, d.ia, four_k).is_some();
        let da_drum = (d.da as usize) < self.drum.len();
        let Some(entry) = self.ops.0[d.op as usize] else {
            return Route::General;
        };
        let fast = !tagged
            && entry.device.is_none()
            && !self.is_ias(d.da)
            && self.class_of(d.da).intersects(entry.info.da)
            && (da_drum || self.class_of(d.da).intersects(EXECUTABLE));
        if !fast {
            self.drum
                .set_route(ar, Route::General, FastTiming::default());
            return Route::General;
        }
        let at_pos = (ar % 50) as u32;
        let da_pos = if da_drum { (d.da % 50) as u32 } else { 0 };
        let (exec_pos, exec_wait) = if entry.info.reads && da_drum {
            (da_pos, wait(at_pos, da_pos))
        } else {
            (at_pos, 0)
        };
        let timing = FastTiming {
            da_drum,
            at_pos: at_pos as u8,
            da_pos: da_pos as u8,
            exec_pos: exec_pos as u8,
            exec_wait: exec_wait as u8,
            s0: entry.info.timing.fixed_part(exec_pos) as u16,
        };
        self.drum.set_route(ar, Route::Fast, timing);
        Route::Fast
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
        if c.route != Route::Fast {
            if c.route != Route::Unknown || self.work_out_route(ar) != Route::Fast {
                return self.step_general();
            }
            c = self.drum.cached(ar);
        }
        let Some(entry) = self.ops.0[c.decoded.op as usize] else {
            return self.step_general();
        };
        let info = entry.info;
        let (d, f) = (c.decoded, c.fast);
        let (da, ia) = (d.da, d.ia);
        let timing = self.config.timing;
        let ready = self.timing.ready;
        self.ic = ar;
        self.prop = d.op;
        self.pr = d;
        self.ar = da;
        // The iteration and drum position of the execution, and the fixed execution time.
        let p_ready = self.timing.position(ready);
        let (t, p, s0) = if timing {
            let t = ready + (wait(p_ready, f.at_pos as u32) + f.exec_wait as u32) as u64;
            (t, f.exec_pos as u32, f.s0 as u32)
        } else {
            (ready, p_ready, info.timing.fixed_part(p_ready))
        };
        let saved = (self.dist, self.ias.ring);
        let mut operand = biquinary::Word::ZERO;
        if info.reads {
            if f.da_drum {
                operand = self.drum.get(da);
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
