//! Card input/output through the 533 (MACHINE.md §5.3): RD1/RC1 (70, 72), RD2/RC2 (73, 75),
//! RD3/RC3 (76, 78) and WR1 (71), WR2 (74), WR3 (77). A read fills band positions 01–10
//! (synchronizer 1) or 13–22 (2, 3) of the DA's band, or IAS from the DA to the end of its
//! block; a load card makes the next instruction come from the DA. A punch takes band positions
//! 27–36 (1) or 39–48 (2, 3), or IAS from the DA to the end of its block. The words are decoded
//! and encoded by the `cards` crate's wirings. Interlocks: a read sets its reader's for 3125 word
//! times; WR1 sets reader 1's for 6250 (SIMH's model, see docs/machine.md); WR2/WR3 the shared
//! synchronizer-2/3 punch interlock.

use crate::control::{Done, Exec, Instr};
use crate::stop::StopKind;
use crate::timing::{PUNCH_INTERLOCK, PUNCH_TIME, READ_INTERLOCK, READ_TIME};
use crate::Machine;
use biquinary::Word;

impl Machine {
    /// The storage addresses of a card buffer: `first` band position on the drum, or the DA to
    /// the end of its IAS block.
    fn buffer(&self, da: u16, first: u16) -> (u16, usize) {
        if self.is_ias(da) {
            (da, (10 - (da - 9000) % 10) as usize)
        } else {
            (da - da % 50 + first, 10)
        }
    }

    /// RD1/RC1 (sync 1), RD2/RC2 (2), RD3/RC3 (3).
    pub(super) fn card_read(&mut self, x: &Instr, sync: u8) -> Exec {
        let (start, n) = self.buffer(x.da, if sync == 1 { 1 } else { 13 });
        let Some((card, wiring)) = self.read_punch.next_card(sync) else {
            self.ar = start;
            return Err(StopKind::HopperEmpty);
        };
        let out = cards::read_card(wiring, &card);
        for (i, w) in out.words.iter().take(n).enumerate() {
            self.store_word(start + i as u16, *w);
        }
        if self.is_ias(x.da) {
            self.ias.ring = (x.da - 9000) as u8;
        }
        let free = x.t + READ_INTERLOCK;
        if sync == 1 {
            self.timing.reader1 = free;
        } else {
            self.timing.sync23_read = free;
        }
        Ok(Done::branch(READ_TIME, out.load_card))
    }

    /// WR1 (sync 1), WR2 (2), WR3 (3).
    pub(super) fn card_punch(&mut self, x: &Instr, sync: u8) -> Exec {
        let (start, n) = self.buffer(x.da, if sync == 1 { 27 } else { 39 });
        let Some(wiring) = self.read_punch.punch_wiring(sync) else {
            self.ar = start;
            return Err(StopKind::IoError);
        };
        let mut words = [Word::ZERO; 10];
        for (i, w) in words.iter_mut().take(n).enumerate() {
            *w = self.read_checked(start + i as u16)?;
        }
        let out = cards::punch_card(wiring, &words);
        self.read_punch.stack(sync, out.card, out.print_line);
        let free = x.t + PUNCH_INTERLOCK;
        if sync == 1 {
            self.timing.reader1 = free;
        } else {
            self.timing.sync23_punch = free;
        }
        Ok(Done::next(PUNCH_TIME))
    }
}
