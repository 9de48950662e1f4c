//! The operator's session: one [`Machine`] and the files attached to its units, stepped through
//! a job as a SIMH script would be.
//!
//! Per run step, in this order: detach what `detach` names; mount a tape reel (`att mtN`, a new
//! empty one with `new`) and attach a RAMAC disk file (`att dskN`); attach the reader's decks
//! (joined, replacing the hopper, as `att cdr1` does) and set its wiring; attach a new, empty
//! punch file (`att cdp1 -n`) and set its wiring and print flag; attach a new, empty printer file
//! (`att cdp0 -n`); set the console switches and registers; set the address register (`d ar`)
//! and press PROGRAM START (`go`). The machine runs in pieces of [`PIECE`] instructions (one uncut GO);
//! after each piece its punched cards and print lines are appended to the temporaries of the
//! attached files ([`outputs::Stream`]), so memory stays bounded whatever a program punches,
//! and the job's `--max-cards` and `--timeout` are checked. When the machine stops, the punch and
//! printer files are replaced together by everything written since they were attached
//! ([`outputs::Commit`]), with every tape and disk image that changed, and `expect` is checked. Print lines go to the printer file when the
//! punch prints (`print = true`) and to the [`Console`] when it echoes (`echo = true`).
//!
//! Tape and disk images are read when they are mounted (a malformed one is an error naming the
//! file and the byte, and nothing is mounted or written) and written back whole, atomically, at
//! the end of every step in which they changed — so after each step the files are what SIMH's
//! would be.
//!
//! A deck step joins, splits or deletes files ([`deckops`]), or lists a deck (`print`) on the
//! printer file, if one is attached, and on the console.

use crate::console::Console;
use crate::deckops::{self, Kind};
use crate::error::JobError;
use crate::feed::Feed;
use crate::files;
use crate::paths::{Paths, Source};
use crate::report::{self, Registers, StepReport, StopReport};
use crate::schema::{
    Expect, JobFile, MachineOption, MnemonicsName, PathText, Step, Unit, WordValue,
};
use crate::RunOptions;
use cards::Wiring;
use machine::{Config, DiskImage, DrumSize, Machine, Mnemonics, RunReport, TapeImage};
use std::ops::ControlFlow;
use std::path::PathBuf;
use toml::Spanned;

/// A failed step: the error, and the step's report when the machine ran.
#[derive(Debug)]
pub struct StepFailure {
    /// What the step did before it failed (None when it did not get to run).
    pub report: Option<Box<StepReport>>,
    /// Why the job stops here.
    pub error: JobError,
}

impl From<JobError> for Box<StepFailure> {
    fn from(error: JobError) -> Self {
        Box::new(StepFailure {
            report: None,
            error,
        })
    }
}

/// A file attached to the punch or the printer: everything since it was attached, streamed to
/// its temporary as the machine produces it (punch: one card per LF line; printer: CR LF lines).
#[derive(Debug)]
struct Attached {
    stream: outputs::Stream,
}

/// How many instructions the machine runs between two drains of its punch and print queues:
/// the queues never hold more than this many cards (a card punch is an instruction).
pub const PIECE: u64 = 10_000;

/// What ended a run step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ended {
    /// The machine stopped (its own stop, or the instruction limit).
    Machine,
    /// `--max-cards` cards were punched in the job.
    CardLimit,
    /// `--timeout` passed.
    Timeout,
}

/// The files attached to the punch and the printer, and the job's card count.
#[derive(Debug)]
struct Files {
    punch: Option<Attached>,
    printer: Option<Attached>,
    punch_print: bool,
    /// `echo = true`: each punched card's print line is also shown on the console.
    punch_echo: bool,
    console: Console,
    max_cards: u64,
    cards: u64,
    /// A card was punched past `max_cards` (not written): the run stops there.
    over: bool,
}

impl Files {
    /// True when the punched cards' print lines go somewhere (the printer file with `print =
    /// true`, the console with `echo = true`): otherwise the machine need not build them.
    fn wants_lines(&self) -> bool {
        self.punch_echo || (self.punch_print && self.printer.is_some())
    }

    /// Move punched cards and print lines from the machine to the attached files (at most
    /// `--max-cards` cards in the whole job).
    fn drain(&mut self, machine: &mut Machine) -> Result<(), JobError> {
        let punched = machine.take_punched();
        let room = self.max_cards.saturating_sub(self.cards);
        let keep = (punched.len() as u64).min(room) as usize;
        self.cards += keep as u64;
        self.over |= keep < punched.len();
        let lines = machine.take_print_lines();
        // lines go with their cards: cut them where the cards were cut
        let lines_kept = if keep < punched.len() {
            keep.min(lines.len())
        } else {
            lines.len()
        };
        if let Some(p) = &mut self.punch {
            let mut text = String::with_capacity(keep * 81);
            for c in &punched[..keep] {
                text.push_str(&c.to_text());
                text.push('\n');
            }
            p.stream.write(text.as_bytes())?;
        }
        let lines = &lines[..lines_kept];
        if self.punch_print {
            self.print(lines, self.punch_echo)?;
        } else if self.punch_echo {
            for l in lines {
                self.console.line(l);
            }
        }
        Ok(())
    }

    /// Print lines on the printer file (when one is attached) and, with `show`, on the
    /// console.
    fn print(&mut self, lines: &[String], show: bool) -> Result<(), JobError> {
        if let Some(pr) = &mut self.printer {
            let mut text = String::new();
            for l in lines {
                text.push_str(l);
                text.push_str("\r\n");
            }
            pr.stream.write(text.as_bytes())?;
        }
        if show {
            for l in lines {
                self.console.line(l);
            }
        }
        Ok(())
    }

    /// Replace the attached punch and printer files by everything written to them since they
    /// were attached, together with the `media` images staged (they stay attached: the streams
    /// go on).
    fn commit(&mut self, media: Vec<outputs::Staged>) -> Result<Vec<String>, JobError> {
        let mut commit = outputs::Commit::new();
        for m in media {
            commit.replace(m);
        }
        for a in self.punch.iter_mut().chain(self.printer.iter_mut()) {
            commit.replace(a.stream.snapshot()?);
        }
        let done = commit.apply()?;
        Ok(done
            .written
            .iter()
            .map(|p| p.display().to_string())
            .collect())
    }
}

/// A run step's GO: the machine's report (summed over the pieces) and what ended it.
#[derive(Debug, Clone, Copy)]
struct Run {
    report: RunReport,
    ended: Ended,
}

/// A tape or disk image file mounted on a unit: where it is written, and the bytes the file
/// holds now (to write it only when the medium changed).
#[derive(Debug)]
struct MediumFile {
    path: PathBuf,
    on_file: Option<Vec<u8>>,
}

/// The machine and its attached files.
#[derive(Debug)]
pub struct Session {
    machine: Machine,
    mnemonics: Mnemonics,
    tapes: [Option<MediumFile>; 6],
    disks: [Option<MediumFile>; 4],
    reader_wiring: Wiring,
    punch_wiring: Wiring,
    /// The reader's decks not yet in the hopper (read as the machine reads cards).
    feed: Feed,
    files: Files,
    max_instructions: u64,
    executed: u64,
    /// The trace, breakpoints and watchpoints, when the runs are observed.
    inspector: Option<inspect::Inspector>,
    timeout: Option<std::time::Duration>,
    deadline: Option<std::time::Instant>,
}

/// A deck step does nothing else; `expect` needs a run.
pub(crate) fn check_shape(
    src: &Source,
    step: &Step,
    span: std::ops::Range<usize>,
) -> Result<(), JobError> {
    if let Some(op) = &step.deck {
        let busy = step.reader.is_some()
            || step.tape.is_some()
            || step.ramac.is_some()
            || step.punch.is_some()
            || step.printer.is_some()
            || !step.detach.is_empty()
            || step.storage_entry.is_some()
            || step.distributor.is_some()
            || step.upper.is_some()
            || step.lower.is_some()
            || step.start.is_some()
            || step.go
            || step.expect.is_some()
            || step.programmed_stop.is_some()
            || step.overflow_stop.is_some();
        if busy {
            return Err(src.error(
                op.span(),
                "a step with `deck` does only the deck operation; put the other settings in their own step",
            ));
        }
    }
    if let Some(e) = &step.expect {
        if step.start.is_none() && !step.go {
            return Err(src.error(
                e.span(),
                "`expect` needs a step that runs the machine (`start = ADDR` or `go = true`)",
            ));
        }
    }
    if step.start.is_some() && step.go {
        return Err(src.error(span, "a step has both `start` and `go`; use one"));
    }
    Ok(())
}

impl Session {
    /// A fresh machine as the job's `[machine]` describes.
    pub fn new(job: &JobFile, options: &RunOptions) -> Session {
        let drum = match job.machine.drum.0 {
            1000 => DrumSize::K1,
            4000 => DrumSize::K4,
            _ => DrumSize::K2,
        };
        let config = Config {
            drum,
            storage_unit: job.machine.options.contains(&MachineOption::StorageUnit),
            table_lookup_equal: job
                .machine
                .options
                .contains(&MachineOption::TableLookupEqual),
            timing: options.timing,
            control_unit: job.machine.options.contains(&MachineOption::ControlUnit),
            one_disk_arm: job.machine.options.contains(&MachineOption::OneDiskArm),
        };
        Session {
            machine: Machine::new(config),
            mnemonics: match job.machine.mnemonics {
                MnemonicsName::Simh => Mnemonics::Simh,
                MnemonicsName::Soap => Mnemonics::Soap,
            },
            tapes: Default::default(),
            disks: Default::default(),
            reader_wiring: Wiring::EightWord,
            punch_wiring: Wiring::EightWord,
            feed: Feed::default(),
            files: Files {
                punch: None,
                printer: None,
                punch_print: false,
                punch_echo: false,
                console: options.console.clone(),
                max_cards: options.max_cards,
                cards: 0,
                over: false,
            },
            max_instructions: options.max_instructions,
            executed: 0,
            inspector: None,
            timeout: options.timeout,
            deadline: options.timeout.map(|t| std::time::Instant::now() + t),
        }
    }

    /// Observe every run from now on (trace, breakpoints, watchpoints).
    pub fn observe(&mut self, inspector: inspect::Inspector) {
        self.inspector = Some(inspector);
    }

    /// The inspector, taken back (to flush its trace).
    pub fn take_inspector(&mut self) -> Option<inspect::Inspector> {
        self.inspector.take()
    }

    /// The inspector, if the runs are observed.
    pub fn inspector(&self) -> Option<&inspect::Inspector> {
        self.inspector.as_ref()
    }

    /// The machine (for `--dump-drum`).
    pub fn machine(&self) -> &Machine {
        &self.machine
    }

    /// The machine, taken over by the operator's console: the reader's decks go into its
    /// hopper whole (the console reads its own cards from there).
    pub fn into_machine(mut self) -> Result<Machine, JobError> {
        self.feed.empty_into(&mut self.machine)?;
        Ok(self.machine)
    }

    /// Do the settings of a run step without pressing START (for the console, which takes
    /// over there): detach, attach the decks and files, set the console switches and registers,
    /// and the address register for `start`.
    pub fn set_up(&mut self, src: &Source, paths: &mut Paths, step: &Step) -> Result<(), JobError> {
        self.detach(&step.detach)?;
        self.attach(src, paths, step)?;
        self.set_console(step);
        if let Some(a) = step.start {
            self.machine.set_ar(a.0);
        }
        Ok(())
    }

    /// Perform step `number` (1-based).
    pub fn step(
        &mut self,
        src: &Source,
        paths: &mut Paths,
        number: usize,
        spanned: &Spanned<Step>,
    ) -> Result<StepReport, Box<StepFailure>> {
        let step = spanned.get_ref();
        let name = step
            .name
            .clone()
            .unwrap_or_else(|| format!("step {number}"));
        let mut r = StepReport {
            step: number,
            name,
            action: "setup",
            stop: None,
            registers: None,
            instructions: 0,
            failed_fetches: 0,
            fast_steps: 0,
            word_times: 0,
            simulated_seconds: 0.0,
            outputs: Vec::new(),
            removed: Vec::new(),
        };
        if let Some(op) = &step.deck {
            r.action = "deck";
            if deckops::kind(src, op)? == Kind::Print {
                let input = op.get_ref().print.as_ref().expect("a print step");
                let lines = deckops::print_lines(src, paths, input)?;
                self.files.print(&lines, true)?;
                r.outputs = self.write_files()?;
                return Ok(r);
            }
            let done = deckops::run(src, paths, op)?;
            let shown = |v: &[PathBuf]| v.iter().map(|p| p.display().to_string()).collect();
            r.outputs = shown(&done.written);
            r.removed = shown(&done.removed);
            return Ok(r);
        }
        self.detach(&step.detach)?;
        self.attach(src, paths, step)?;
        self.set_console(step);
        let run = if let Some(a) = step.start {
            self.machine.set_ar(a.0);
            Some(self.go()?)
        } else if step.go {
            Some(self.go()?)
        } else {
            None
        };
        self.collect_output()?;
        r.outputs = self.write_files()?;
        let Some(run) = run else { return Ok(r) };
        self.fill_run(&mut r, &run);
        if let Err(error) = self.check(src, number, spanned, &r, &run) {
            return Err(Box::new(StepFailure {
                report: Some(Box::new(r)),
                error,
            }));
        }
        Ok(r)
    }

    fn detach(&mut self, units: &[Unit]) -> Result<(), JobError> {
        for u in units {
            let all = *u == Unit::All;
            if all || *u == Unit::Reader {
                self.feed = Feed::default();
                self.machine.load_reader(Vec::new(), self.reader_wiring);
            }
            if all || *u == Unit::Punch {
                self.collect_output()?;
                self.machine.detach_punch();
                self.files.punch = None;
            }
            if all || *u == Unit::Printer {
                self.files.printer = None;
            }
            if all || *u == Unit::Tape {
                for unit in 0..6 {
                    self.machine.detach_tape(unit);
                    self.tapes[unit as usize] = None;
                }
            }
            if all || *u == Unit::Ramac {
                for unit in 0..4 {
                    self.machine.detach_disk(unit);
                    self.disks[unit as usize] = None;
                }
            }
        }
        Ok(())
    }

    fn attach(&mut self, src: &Source, paths: &mut Paths, step: &Step) -> Result<(), JobError> {
        if let Some(t) = &step.tape {
            let (reel, on_file) = if t.new {
                (TapeImage::new(), None)
            } else {
                read_tape(src, paths, &t.file)?
            };
            let from = paths.input(src, &t.file)?;
            let path = paths.output(src, &t.file)?;
            // read elsewhere (`--out`): written to the output folder at the end of the step
            let on_file = on_file.filter(|_| from == path);
            self.machine.detach_tape(t.unit.0);
            self.machine.attach_tape(t.unit.0, reel, t.protect);
            self.tapes[t.unit.0 as usize] = Some(MediumFile { path, on_file });
        }
        if let Some(r) = &step.ramac {
            let (pack, on_file) = read_disk(src, paths, &r.file)?;
            let from = paths.input(src, &r.file)?;
            let path = paths.output(src, &r.file)?;
            let on_file = on_file.filter(|_| from == path);
            self.machine.detach_disk(r.unit.0);
            self.machine.attach_disk(r.unit.0, pack);
            self.disks[r.unit.0 as usize] = Some(MediumFile { path, on_file });
        }
        if let Some(reader) = &step.reader {
            if let Some(w) = reader.wiring {
                self.reader_wiring = w.0;
                self.machine.set_reader_wiring(w.0);
            }
            if let Some(decks) = &reader.decks {
                let named = decks
                    .iter()
                    .map(|t| Ok((paths.input(src, t)?, src.at(t.span()))))
                    .collect::<Result<Vec<_>, JobError>>()?;
                self.feed = Feed::open(&named)?;
                self.machine.load_reader(Vec::new(), self.reader_wiring);
                self.feed.top_up(&mut self.machine, PIECE as usize)?;
            }
        }
        if let Some(punch) = &step.punch {
            if let Some(w) = punch.wiring {
                self.punch_wiring = w.0;
            }
            if let Some(p) = punch.print {
                self.files.punch_print = p;
            }
            if let Some(e) = punch.echo {
                self.files.punch_echo = e;
            }
            if let Some(file) = &punch.file {
                self.collect_output()?;
                let path = paths.output(src, file)?;
                self.files.punch = Some(Attached {
                    stream: outputs::Stream::create(&path)?,
                });
            }
            if self.files.punch.is_some() {
                self.machine.set_punch(self.punch_wiring);
            }
        }
        if let Some(file) = &step.printer {
            let path = paths.output(src, file)?;
            self.files.printer = Some(Attached {
                stream: outputs::Stream::create(&path)?,
            });
        }
        Ok(())
    }

    fn set_console(&mut self, step: &Step) {
        let c = &mut self.machine.console;
        if let Some(w) = step.storage_entry {
            c.storage_entry = w.0;
        }
        if let Some(b) = step.programmed_stop {
            c.programmed_stop = b;
        }
        if let Some(b) = step.overflow_stop {
            c.overflow_stop = b;
        }
        if let Some(w) = step.distributor {
            self.machine.set_distributor(w.0);
        }
        if let Some(w) = step.upper {
            self.machine.set_upper(w.0);
        }
        if let Some(w) = step.lower {
            self.machine.set_lower(w.0);
        }
    }

    /// PROGRAM START: the machine runs in pieces of at most [`PIECE`] instructions (one uncut
    /// GO, see [`Machine::go_in_sized_pieces`]); after each piece its punched cards and print lines go to the
    /// attached files, and the card limit and the timeout are checked.
    fn go(&mut self) -> Result<Run, JobError> {
        let left = self.max_instructions.saturating_sub(self.executed);
        // the hopper holds at least a piece's cards before every piece (one card at most per
        // instruction): the feed never runs the machine short of cards the decks still have
        self.feed.top_up(&mut self.machine, PIECE as usize)?;
        self.machine.set_print_lines(self.files.wants_lines());
        let (files, feed, deadline) = (&mut self.files, &mut self.feed, self.deadline);
        let mut failure = None;
        let mut ended = Ended::Machine;
        // at most one card per instruction: pieces no longer than the cards still allowed plus
        // one stop the run at the very card that passes the limit (a program that punches
        // exactly `--max-cards` cards and stops is not cut)
        let room = std::cell::Cell::new(files.max_cards.saturating_sub(files.cards) + 1);
        let piece = |_: &Machine| PIECE.min(room.get());
        let between = |m: &mut Machine| {
            if let Err(e) = files.drain(m) {
                failure = Some(e);
                return ControlFlow::Break(());
            }
            room.set(files.max_cards.saturating_sub(files.cards) + 1);
            if files.over {
                ended = Ended::CardLimit;
                return ControlFlow::Break(());
            }
            if deadline.is_some_and(|d| std::time::Instant::now() >= d) {
                ended = Ended::Timeout;
                return ControlFlow::Break(());
            }
            if let Err(e) = feed.top_up(m, PIECE as usize) {
                failure = Some(e);
                return ControlFlow::Break(());
            }
            ControlFlow::Continue(())
        };
        let (report, _) = match &mut self.inspector {
            Some(ins) => {
                ins.start_run(&self.machine);
                self.machine.go_in_sized_pieces(left, piece, ins, between)
            }
            None => self
                .machine
                .go_in_sized_pieces(left, piece, &mut machine::NoObserver, between),
        };
        self.executed += report.instructions;
        self.machine.set_print_lines(true);
        if let Some(e) = failure {
            return Err(e);
        }
        self.collect_output()?;
        Ok(Run { report, ended })
    }

    fn collect_output(&mut self) -> Result<(), JobError> {
        self.files.drain(&mut self.machine)
    }

    /// Replace the punch and printer files, and the tape and disk images that changed, together.
    fn write_files(&mut self) -> Result<Vec<String>, JobError> {
        let mut media = Vec::new();
        let mut changed = Vec::new();
        let tapes = self.tapes.iter_mut().enumerate().map(|(u, f)| {
            let reel = self.machine.tape(u as u8).map(|r| r.as_bytes());
            (f, reel)
        });
        let disks = self.disks.iter_mut().enumerate().map(|(u, f)| {
            let pack = self.machine.disk(u as u8).map(|p| p.as_bytes());
            (f, pack)
        });
        for (slot, bytes) in tapes.chain(disks) {
            if let (Some(f), Some(bytes)) = (slot.as_mut(), bytes) {
                if f.on_file.as_deref() != Some(bytes) {
                    media.push(outputs::stage(&f.path, bytes)?);
                    changed.push((f, bytes.to_vec()));
                }
            }
        }
        let written = self.files.commit(media)?;
        for (f, bytes) in changed {
            f.on_file = Some(bytes);
        }
        Ok(written)
    }

    fn fill_run(&self, r: &mut StepReport, run: &Run) {
        r.action = "run";
        r.stop = Some(self.stop_report(run));
        let run = &run.report;
        r.registers = Some(Registers {
            ar: format!("{:04}", run.stop.ar),
            prop: format!("{:02}", self.machine.prop()),
            dist: self.machine.distributor().to_string(),
            upper: self.machine.upper().to_string(),
            lower: self.machine.lower().to_string(),
            overflow: self.machine.overflow(),
        });
        r.instructions = run.instructions;
        r.failed_fetches = run.failed_fetches;
        r.fast_steps = run.instructions + run.failed_fetches;
        r.word_times = run.word_times;
        r.simulated_seconds = report::seconds(run.word_times);
    }

    fn check(
        &self,
        src: &Source,
        number: usize,
        spanned: &Spanned<Step>,
        r: &StepReport,
        run: &Run,
    ) -> Result<(), JobError> {
        let step = spanned.get_ref();
        let kind = stop_name(run);
        let expected = step
            .expect
            .as_ref()
            .and_then(|e| e.get_ref().stop.as_ref())
            .is_some_and(|s| s.0 == kind);
        let at = match &step.expect {
            Some(e) => src.at(e.span()),
            None => src.at(spanned.span()),
        };
        if kind == "break" {
            let what = self
                .inspector
                .as_ref()
                .and_then(|ins| ins.hit().map(|h| h.describe(ins.symbols())))
                .unwrap_or_else(|| "a breakpoint".into());
            return Err(JobError::Break {
                at,
                step: number,
                name: r.name.clone(),
                what: format!("{what} ({})", run.report.stop),
            });
        }
        let (step_number, name) = (number, r.name.clone());
        let limit_error = match kind {
            "limit" => Some(JobError::Limit {
                at: at.clone(),
                step: step_number,
                name: name.clone(),
                executed: self.executed,
                limit: self.max_instructions,
            }),
            "card-limit" => Some(JobError::CardLimit {
                at: at.clone(),
                step: step_number,
                name: name.clone(),
                limit: self.files.max_cards,
            }),
            "timeout" => Some(JobError::Timeout {
                at: at.clone(),
                step: step_number,
                name: name.clone(),
                seconds: self.timeout.unwrap_or_default().as_secs_f64(),
                executed: self.executed,
            }),
            _ => None,
        };
        if let (Some(e), false) = (limit_error, expected) {
            return Err(e);
        }
        let Some(expect) = &step.expect else {
            return Ok(());
        };
        let mismatches = self.mismatches(expect, r, run);
        if mismatches.is_empty() {
            return Ok(());
        }
        Err(JobError::Expect {
            at,
            step: number,
            name: r.name.clone(),
            what: mismatches.join("; "),
        })
    }

    fn mismatches(&self, expect: &Spanned<Expect>, r: &StepReport, run: &Run) -> Vec<String> {
        let e = expect.get_ref();
        let kind = stop_name(run);
        let run = &run.report;
        let stop = r.stop.as_ref();
        let mut out = Vec::new();
        let mut want = |what: &str, expected: Option<String>, got: String| {
            if let Some(x) = expected {
                if x != got {
                    out.push(format!("{what} {x}, got {got}"));
                }
            }
        };
        want(
            "stop",
            e.stop.as_ref().map(|s| s.0.clone()),
            kind.to_string(),
        );
        want(
            "stop address",
            e.address.map(|a| format!("{:04}", a.0)),
            stop.map(|s| s.address.clone()).unwrap_or_default(),
        );
        want(
            "AR",
            e.ar.map(|a| format!("{:04}", a.0)),
            format!("{:04}", run.stop.ar),
        );
        want(
            "PROP",
            e.prop.map(|p| format!("{:02}", p.0)),
            format!("{:02}", self.machine.prop()),
        );
        let word = |w: Option<WordValue>| w.map(|w| w.0.to_string());
        want("upper", word(e.upper), self.machine.upper().to_string());
        want("lower", word(e.lower), self.machine.lower().to_string());
        want(
            "distributor",
            word(e.dist),
            self.machine.distributor().to_string(),
        );
        want(
            "instructions",
            e.instructions.map(|n| n.to_string()),
            r.instructions.to_string(),
        );
        want(
            "word times",
            e.word_times.map(|n| n.to_string()),
            r.word_times.to_string(),
        );
        out
    }
}

/// The job's name for a stop kind: the machine's, or `card-limit` / `timeout`.
fn stop_name(run: &Run) -> &'static str {
    match run.ended {
        Ended::Machine => run.report.stop.name(),
        Ended::CardLimit => "card-limit",
        Ended::Timeout => "timeout",
    }
}

impl Session {
    /// The report of a stop: kind, address (IC), AR, the instruction fetched there.
    fn stop_report(&self, run: &Run) -> StopReport {
        let s = &run.report.stop;
        let message = match run.ended {
            Ended::Machine => s.message(self.mnemonics),
            Ended::CardLimit => format!(
                "Card limit reached: {} punched (--max-cards), IC: {:05}",
                diag::count(self.files.max_cards, "card", "cards"),
                s.ic
            ),
            Ended::Timeout => format!(
                "Timeout: {} s of wall-clock time (--timeout), IC: {:05}",
                self.timeout.unwrap_or_default().as_secs_f64(),
                s.ic
            ),
        };
        StopReport {
            kind: stop_name(run).to_string(),
            address: format!("{:04}", s.ic),
            ar: format!("{:04}", s.ar),
            instruction: s
                .instruction
                .map(|w| format!("{w}   {}", isa::disassemble(&w))),
            message,
        }
    }
}

/// What the SIMH script interpreter ([`crate::simh`]) does at the console beyond job steps: the
/// machine itself (`d`, `ex`, `set cpu`), the run limit (`runlimit`), and a punch or printer
/// file attached without `-n`, which SIMH appends to.
impl Session {
    /// The machine, to change (deposit, examine, configure).
    pub fn machine_mut(&mut self) -> &mut Machine {
        &mut self.machine
    }

    /// Stop any run after `instructions` more instructions in all (None: no limit,
    /// `norunlimit`).
    pub fn limit_from_now(&mut self, instructions: Option<u64>) {
        self.max_instructions = match instructions {
            Some(n) => self.executed.saturating_add(n),
            None => u64::MAX,
        };
    }

    /// The instructions executed in the whole session.
    pub fn executed(&self) -> u64 {
        self.executed
    }

    /// The file the punch is attached to.
    pub fn punch_path(&self) -> Option<&std::path::Path> {
        self.files.punch.as_ref().map(|a| a.stream.path())
    }

    /// The cards a punch file held before it was attached (attached without `-n`, SIMH keeps
    /// them and punches after them): call right after attaching it.
    pub fn keep_punched(&mut self, cards: &[cards::Card]) -> Result<(), JobError> {
        if let Some(p) = &mut self.files.punch {
            let mut text = String::new();
            for c in cards {
                text.push_str(&c.to_text());
                text.push('\n');
            }
            p.stream.write(text.as_bytes())?;
        }
        Ok(())
    }

    /// The text a printer file held before it was attached (without `-n`): call right after
    /// attaching it.
    pub fn keep_printed(&mut self, text: &str) -> Result<(), JobError> {
        if let Some(p) = &mut self.files.printer {
            p.stream.write(text.as_bytes())?;
        }
        Ok(())
    }

    /// The console the session shows lines on.
    pub fn console(&self) -> &Console {
        &self.files.console
    }

    /// The mnemonics of the stop messages (SIMH `SET CPU SOAPMNE` / `DEFAULTMNE`).
    pub fn set_mnemonics(&mut self, mnemonics: Mnemonics) {
        self.mnemonics = mnemonics;
    }

    /// Unload tape unit `unit` (`det mtN`); its image file holds what was written.
    pub fn detach_tape(&mut self, unit: u8) {
        self.machine.detach_tape(unit);
        if let Some(slot) = self.tapes.get_mut(unit as usize) {
            *slot = None;
        }
    }

    /// Detach RAMAC unit `unit` (`det dskN`); its disk file holds what was written.
    pub fn detach_disk(&mut self, unit: u8) {
        self.machine.detach_disk(unit);
        if let Some(slot) = self.disks.get_mut(unit as usize) {
            *slot = None;
        }
    }
}

/// Read a tape image named in the job: the reel and the bytes on file (`None` when the file does
/// not exist yet: SIMH creates it, empty, when it is attached).
pub(crate) fn read_tape(
    src: &Source,
    paths: &Paths,
    text: &PathText,
) -> Result<(TapeImage, Option<Vec<u8>>), JobError> {
    read_image(src, paths, text, TapeImage::new, TapeImage::from_bytes)
}

/// Read a RAMAC disk file named in the job (`None` for the bytes when it does not exist yet).
pub(crate) fn read_disk(
    src: &Source,
    paths: &Paths,
    text: &PathText,
) -> Result<(DiskImage, Option<Vec<u8>>), JobError> {
    read_image(src, paths, text, DiskImage::new, DiskImage::from_bytes)
}

/// A medium image named in the job, made by `parse` from its bytes (kept beside it), or `empty`
/// when the file does not exist yet; a bad image is an error at the path's place in the job.
fn read_image<T>(
    src: &Source,
    paths: &Paths,
    text: &PathText,
    empty: fn() -> T,
    parse: fn(Vec<u8>) -> Result<T, machine::MediaError>,
) -> Result<(T, Option<Vec<u8>>), JobError> {
    let path = paths.input(src, text)?;
    let Some(bytes) = read_medium(src, &path, text)? else {
        return Ok((empty(), None));
    };
    let image = parse(bytes.clone()).map_err(|e| JobError::Media {
        at: src.at(text.span()),
        path: path.clone(),
        offset: e.offset,
        message: e.message,
    })?;
    Ok((image, Some(bytes)))
}

/// A medium file's bytes, `None` when it does not exist.
fn read_medium(
    src: &Source,
    path: &std::path::Path,
    text: &PathText,
) -> Result<Option<Vec<u8>>, JobError> {
    if !path.exists() {
        return Ok(None);
    }
    files::read_bytes(path, &src.at(text.span())).map(Some)
}
