//! The 652 control unit's disk side and the 355 RAMAC units DSK0–DSK3 (MACHINE.md §2.11), as
//! the reference simulator models them (`i650_dsk.c`).
//!
//! **Units.** A unit holds a disk file ([`DiskImage`], given by the caller: 100 disks of 100
//! tracks of 60 words) and three access arms, each at a disk and track (disk 0, track 0 after
//! attaching) and busy while it executes a command.
//!
//! **Ops.** SDS (seek), RDS (read a track into 9000–9059) and WDS (write 9000–9059 to a track)
//! take the disk address from the six low digits of the distributor: unit, disk (2 digits),
//! track (2 digits), arm. An arm above 2 or a unit above 3 stops with I/O error; so does a unit
//! without a file (AR = 9000). `1DSKARM` runs every command on arm 0. The transfer happens when
//! the command completes: RDS fills the IAS and WDS writes the track then, and both set the
//! timing ring to 0; an empty file is filled with blank disks at the first command.
//!
//! **Interlocks and costs.** Every op takes S = 5 word times; it holds the RAMAC control for 781
//! word times (75 ms) and, for RDS/WDS, the IAS until the transfer is done; its arm is busy until
//! the command completes. A command waits for the IAS (RDS/WDS), the control and its arm (SIMH
//! decodes the arm from the distributor for this wait without reducing it to six digits first,
//! so a distributor with digits 7–8 set skips the arm wait: kept). The arm's motion takes, in
//! ms: 50 to start a seek, then, when the platter (disk mod 50) changes, 2 per track to move out
//! of the stack, 200 + 9 per platter + 200 to move up or down, then 2 per track to the track, and
//! 25 to find the track's start; then 110 to read or 135 to write. RDS and WDS on the track the
//! arm is at skip the seek. SIMH checks the arms of a unit every 104 word times (10 ms) from its
//! last command — a command restarts that clock for the whole unit — and a command completes at
//! the first check at which the time since it started, in whole ms, covers its motion.
//!
//! The reference's unit/arm check reads two variables that are only set when debugging is on
//! (MACHINE.md §2.11 [SIMH bug]), so it stops at random; here the intended check is made,
//! deterministically.

use super::{Device, DeviceId, Event, Lock};
use crate::control::{Done, Exec, Instr};
use crate::media::DiskImage;
use crate::stop::StopKind;
use crate::Machine;
use biquinary::Word;
use isa::{Family, RamacOp};

/// How long a command holds the IAS before its completion frees it (5 min).
const HOLD_IAS: u64 = 3_125_000;
/// The RAMAC control's interlock after a command (75 ms).
const CONTROL_INTERLOCK: u64 = 781;
/// SIMH checks the arms every 10 ms.
const SAMPLE: u64 = 104;

/// A command in progress on an arm.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Command {
    op: RamacOp,
    disk: u8,
    track: u8,
    /// The iteration at which it was given.
    start: u64,
    /// Its arm motion and transfer in ms; `None` without timing (SIMH FAST: done at once).
    ms: Option<u32>,
}

/// One access arm.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
struct Arm {
    disk: u8,
    track: u8,
    busy: Option<Command>,
}

/// One 355 unit.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub(crate) struct RamacUnit {
    /// The attached disk file.
    pub(crate) pack: Option<DiskImage>,
    arms: [Arm; 3],
}

/// The four RAMAC units.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub(crate) struct Ramac {
    pub(crate) units: [RamacUnit; 4],
}

impl Ramac {
    /// Attach a file (arms back at disk 0, track 0); returns the one that was there.
    pub(crate) fn attach(&mut self, unit: usize, pack: DiskImage) -> Option<DiskImage> {
        let old = self.detach(unit);
        self.units[unit].pack = Some(pack);
        old
    }

    /// Detach a file (commands in progress are dropped, as SIMH cancels them).
    pub(crate) fn detach(&mut self, unit: usize) -> Option<DiskImage> {
        self.units[unit].arms = [Arm::default(); 3];
        self.units[unit].pack.take()
    }
}

/// The disk address in the distributor: (unit, disk, track, arm), as the op decodes it.
fn disk_address(dist: &Word) -> (u8, u8, u8, u8) {
    let n = dist.magnitude().unwrap_or(0) % 1_000_000;
    (
        (n / 100_000) as u8,
        (n / 1000 % 100) as u8,
        (n / 10 % 100) as u8,
        (n % 10) as u8,
    )
}

/// The arm motion and transfer of a command, in ms (SIMH's movement sequence).
fn motion_ms(arm: &Arm, op: RamacOp, disk: u8, track: u8) -> u32 {
    let mut ms = 0;
    if op == RamacOp::Seek || arm.disk != disk || arm.track != track {
        ms += 50;
        let mut from_track = arm.track as i32;
        let (p1, p2) = ((arm.disk % 50) as i32, (disk % 50) as i32);
        if p1 != p2 {
            ms += 2 * (arm.track as u32 + 1) + 200 + 9 * p1.abs_diff(p2) + 200;
            from_track = -1;
        }
        ms += 2 * from_track.abs_diff(track as i32) + 25;
    }
    ms + match op {
        RamacOp::Seek => 0,
        RamacOp::Read => 110,
        RamacOp::Write => 135,
    }
}

/// The RAMAC side as a [`Device`].
pub(crate) struct RamacControl;

impl Device for RamacControl {
    const NAME: &'static str = "DSK";

    fn ready_at(m: &Machine, family: Family, _da: u16, t: u64) -> u64 {
        let mut free = t.max(m.io.locks.free(Lock::RamacControl));
        if family != Family::Ramac(RamacOp::Seek) {
            free = free.max(m.io.locks.free(Lock::Ias));
        }
        // SIMH's arm wait: digits 1–8 of the distributor, unit = all above digit 5.
        let n = m.dist.magnitude().unwrap_or(0) % 100_000_000;
        let (unit, mut arm) = (n / 100_000, n % 10);
        if arm <= 2 && unit <= 3 {
            if m.config.one_disk_arm {
                arm = 0;
            }
            if m.io.ramac.units[unit as usize].arms[arm as usize]
                .busy
                .is_some()
            {
                return u64::MAX;
            }
        }
        free
    }

    fn execute(m: &mut Machine, x: &Instr) -> Exec {
        let Family::Ramac(op) = x.family else {
            return Err(StopKind::UnknownOpcode);
        };
        let (unit, disk, track, arm) = disk_address(&m.dist);
        if arm > 2 || unit > 3 {
            return Err(StopKind::IoError);
        }
        let arm = if m.config.one_disk_arm { 0 } else { arm };
        if m.io.ramac.units[unit as usize].pack.is_none() {
            return Err(StopKind::IoError);
        }
        if op == RamacOp::Write {
            for i in 9000..9060 {
                m.read_checked(i)?;
            }
        }
        let timing = m.config.timing;
        let a = &mut m.io.ramac.units[unit as usize].arms[arm as usize];
        a.busy = Some(Command {
            op,
            disk,
            track,
            start: x.t,
            ms: timing.then(|| motion_ms(a, op, disk, track)),
        });
        m.io.events.schedule(Event {
            at: x.t + if timing { SAMPLE } else { 0 } + 1,
            device: DeviceId::Ramac,
            unit,
            what: 0,
        });
        m.io.locks.hold(Lock::RamacControl, x.t + CONTROL_INTERLOCK);
        if op != RamacOp::Seek {
            m.io.locks.hold(Lock::Ias, x.t + HOLD_IAS);
        }
        Ok(Done::next(5))
    }

    /// The unit's check of its arms (at the start of iteration `e.at`).
    fn event(m: &mut Machine, e: Event) {
        let unit = e.unit as usize;
        let mut moving = false;
        let mut fast = false;
        for arm in 0..3 {
            let Some(c) = m.io.ramac.units[unit].arms[arm].busy else {
                continue;
            };
            match c.ms {
                None => fast = true,
                Some(ms) => {
                    let elapsed = ((e.at - 1 - c.start) as f64 * 0.096) as i64;
                    if elapsed < ms as i64 {
                        moving = true;
                        continue;
                    }
                }
            }
            m.ramac_transfer(unit, c);
            if c.op != RamacOp::Seek {
                m.io.locks.release(Lock::Ias, e.at);
            }
            let a = &mut m.io.ramac.units[unit].arms[arm];
            a.disk = c.disk;
            a.track = c.track;
            a.busy = None;
        }
        if moving {
            m.io.events.schedule(Event {
                at: e.at + if fast { 0 } else { SAMPLE },
                ..e
            });
        }
    }
}

impl Machine {
    /// A command's work at its completion.
    fn ramac_transfer(&mut self, unit: usize, c: Command) {
        let Some(pack) = self.io.ramac.units[unit].pack.as_mut() else {
            return;
        };
        pack.initialise();
        match c.op {
            RamacOp::Seek => {}
            RamacOp::Read => {
                let words = pack.read_track(c.disk, c.track);
                for (i, w) in words.into_iter().enumerate() {
                    self.ias.set(i, w);
                }
                self.ias.ring = 0;
            }
            RamacOp::Write => {
                pack.write_track(c.disk, c.track, &self.ias.words);
                self.ias.ring = 0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motion_times_follow_the_movement_sequence() {
        let home = Arm::default();
        // Seek on the same track: start and track gap.
        assert_eq!(motion_ms(&home, RamacOp::Seek, 0, 0), 50 + 25);
        // Read where the arm is: no seek.
        assert_eq!(motion_ms(&home, RamacOp::Read, 0, 0), 110);
        // Same platter, track 0 → 33: 33 tracks of 2 ms.
        assert_eq!(motion_ms(&home, RamacOp::Write, 0, 33), 50 + 66 + 25 + 135);
        // Disk 50 is the other side of platter 0: no vertical motion.
        assert_eq!(motion_ms(&home, RamacOp::Seek, 50, 1), 50 + 2 + 25);
        // Platter 3, track 10, from disk 0 track 5: out (6 tracks), 200 + 27 + 200, in (11).
        let at = Arm {
            disk: 0,
            track: 5,
            busy: None,
        };
        assert_eq!(
            motion_ms(&at, RamacOp::Read, 3, 10),
            50 + 12 + 427 + 22 + 25 + 110
        );
    }

    #[test]
    fn the_address_is_the_six_low_digits() {
        let w: Word = "0012345672".parse().unwrap();
        assert_eq!(disk_address(&w), (3, 45, 67, 2));
        let w: Word = "-9912345672".parse().unwrap();
        assert_eq!(disk_address(&w), (3, 45, 67, 2));
    }
}
