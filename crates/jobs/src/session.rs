//! The operator's session: one [`Machine`] and the files attached to its units, stepped through
//! a job as a SIMH script would be.
//!
//! Per run step, in this order: detach what `detach` names; attach the reader's decks (joined,
//! replacing the hopper, as `att cdr1` does) and set its wiring; attach a new, empty punch file
//! (`att cdp1 -n`) and set its wiring and print flag; attach a new, empty printer file (`att cdp0
//! -n`); set the console switches and registers; set the address register (`d ar`) and press
//! PROGRAM START (`go`); when the machine stops, take the punched cards and print lines, write
//! the punch and printer files (whole, atomically: they hold everything since they were
//! attached), and check `expect`.

use crate::deckops;
use crate::error::JobError;
use crate::files;
use crate::paths::{Paths, Source};
use crate::report::{self, Registers, StepReport, StopReport};
use crate::schema::{Expect, JobFile, MachineOption, PathText, Step, Unit, WordValue};
use crate::RunOptions;
use cards::{Card, Deck, Wiring};
use machine::{Config, DrumSize, Machine, RunReport};
use std::collections::HashSet;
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

/// A file attached to the punch: everything punched since it was attached.
#[derive(Debug)]
struct PunchFile {
    path: PathBuf,
    cards: Vec<Card>,
}

/// The printer file: every line since it was attached, each ending in CR LF.
#[derive(Debug)]
struct PrinterFile {
    path: PathBuf,
    text: String,
}

/// The machine and its attached files.
#[derive(Debug)]
pub struct Session {
    machine: Machine,
    reader_wiring: Wiring,
    punch_wiring: Wiring,
    punch_print: bool,
    punch: Option<PunchFile>,
    printer: Option<PrinterFile>,
    max_instructions: u64,
    executed: u64,
    /// The trace, breakpoints and watchpoints, when the runs are observed.
    inspector: Option<inspect::Inspector>,
}

/// Check the whole job before anything runs: step shapes, and every input deck that no earlier
/// step writes must exist and parse. So a bad job stops before any output is written.
pub fn preflight(src: &Source, paths: &Paths, job: &JobFile) -> Result<(), JobError> {
    let mut produced: HashSet<String> = HashSet::new();
    let check = |t: &PathText, produced: &HashSet<String>| -> Result<(), JobError> {
        if produced.contains(&normal(t.get_ref())) {
            return Ok(());
        }
        deckops::read_input(src, paths, t).map(|_| ())
    };
    for spanned in &job.steps {
        let step = spanned.get_ref();
        check_shape(src, step, spanned.span())?;
        if let Some(op) = &step.deck {
            let op = op.get_ref();
            for t in op.join.iter().flatten().chain(op.split.iter()) {
                check(t, &produced)?;
            }
            match op.into.get_ref() {
                crate::schema::IntoFiles::One(s) => {
                    produced.insert(normal(s));
                }
                crate::schema::IntoFiles::Many(v) => {
                    produced.extend(v.iter().map(|t| normal(t.get_ref())));
                }
            }
        }
        for t in step.reader.iter().flat_map(|r| r.decks.iter().flatten()) {
            check(t, &produced)?;
        }
        if let Some(f) = step.punch.as_ref().and_then(|p| p.file.as_ref()) {
            produced.insert(normal(f.get_ref()));
        }
    }
    Ok(())
}

fn normal(s: &str) -> String {
    s.trim_start_matches("./").to_string()
}

/// A deck step does nothing else; `expect` needs a run.
fn check_shape(src: &Source, step: &Step, span: std::ops::Range<usize>) -> Result<(), JobError> {
    if let Some(op) = &step.deck {
        let busy = step.reader.is_some()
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
        };
        Session {
            machine: Machine::new(config),
            reader_wiring: Wiring::EightWord,
            punch_wiring: Wiring::EightWord,
            punch_print: false,
            punch: None,
            printer: None,
            max_instructions: options.max_instructions,
            executed: 0,
            inspector: None,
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

    /// The machine, taken over by the operator's console.
    pub fn into_machine(self) -> Machine {
        self.machine
    }

    /// Do the settings of a run step without pressing START (for the console, which takes
    /// over there): detach, attach the decks and files, set the console switches and registers,
    /// and the address register for `start`.
    pub fn set_up(&mut self, src: &Source, paths: &mut Paths, step: &Step) -> Result<(), JobError> {
        self.detach(&step.detach);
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
        };
        if let Some(op) = &step.deck {
            r.action = "deck";
            r.outputs = deckops::run(src, paths, op)?
                .iter()
                .map(|p| p.display().to_string())
                .collect();
            return Ok(r);
        }
        self.detach(&step.detach);
        self.attach(src, paths, step)?;
        self.set_console(step);
        let run = if let Some(a) = step.start {
            self.machine.set_ar(a.0);
            Some(self.go())
        } else if step.go {
            Some(self.go())
        } else {
            None
        };
        self.collect_output();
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

    fn detach(&mut self, units: &[Unit]) {
        for u in units {
            match u {
                Unit::Reader => self.machine.load_reader(Vec::new(), self.reader_wiring),
                Unit::Punch => {
                    self.collect_output();
                    self.machine.detach_punch();
                    self.punch = None;
                }
                Unit::Printer => self.printer = None,
            }
        }
    }

    fn attach(&mut self, src: &Source, paths: &mut Paths, step: &Step) -> Result<(), JobError> {
        if let Some(reader) = &step.reader {
            if let Some(w) = reader.wiring {
                self.reader_wiring = w.0;
                self.machine.set_reader_wiring(w.0);
            }
            if let Some(decks) = &reader.decks {
                let decks = decks
                    .iter()
                    .map(|t| deckops::read_input(src, paths, t))
                    .collect::<Result<Vec<Deck>, _>>()?;
                self.machine
                    .load_reader(cards::join(&decks).cards, self.reader_wiring);
            }
        }
        if let Some(punch) = &step.punch {
            if let Some(w) = punch.wiring {
                self.punch_wiring = w.0;
            }
            if let Some(p) = punch.print {
                self.punch_print = p;
            }
            if let Some(file) = &punch.file {
                self.collect_output();
                let path = paths.output(src, file)?;
                self.punch = Some(PunchFile {
                    path,
                    cards: Vec::new(),
                });
            }
            if self.punch.is_some() {
                self.machine.set_punch(self.punch_wiring);
            }
        }
        if let Some(file) = &step.printer {
            let path = paths.output(src, file)?;
            self.printer = Some(PrinterFile {
                path,
                text: String::new(),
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

    fn go(&mut self) -> RunReport {
        let left = self.max_instructions.saturating_sub(self.executed);
        let run = match &mut self.inspector {
            Some(ins) => {
                ins.start_run(&self.machine);
                self.machine.go_observed(left, u64::MAX, ins)
            }
            None => self.machine.go(left),
        };
        self.executed += run.instructions;
        run
    }

    /// Move punched cards and print lines from the machine to the attached files.
    fn collect_output(&mut self) {
        let punched = self.machine.take_punched();
        if let Some(p) = &mut self.punch {
            p.cards.extend(punched);
        }
        let lines = self.machine.take_print_lines();
        if let (true, Some(pr)) = (self.punch_print, &mut self.printer) {
            for l in lines {
                pr.text.push_str(&l);
                pr.text.push_str("\r\n");
            }
        }
    }

    /// Write the attached punch and printer files whole.
    fn write_files(&self) -> Result<Vec<String>, JobError> {
        let mut out = Vec::new();
        if let Some(p) = &self.punch {
            let deck = Deck {
                cards: p.cards.clone(),
            };
            files::write_atomic(&p.path, deck.to_text().as_bytes())?;
            out.push(p.path.display().to_string());
        }
        if let Some(pr) = &self.printer {
            files::write_atomic(&pr.path, pr.text.as_bytes())?;
            out.push(pr.path.display().to_string());
        }
        Ok(out)
    }

    fn fill_run(&self, r: &mut StepReport, run: &RunReport) {
        r.action = "run";
        r.stop = Some(stop_report(run));
        r.registers = Some(Registers {
            ar: format!("{:04}", run.stop.ar),
            dist: self.machine.distributor().to_string(),
            upper: self.machine.upper().to_string(),
            lower: self.machine.lower().to_string(),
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
        run: &RunReport,
    ) -> Result<(), JobError> {
        let step = spanned.get_ref();
        let kind = stop_name(run);
        let expects_limit = step
            .expect
            .as_ref()
            .and_then(|e| e.get_ref().stop.as_ref())
            .is_some_and(|s| s.0 == "limit");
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
                what: format!("{what} ({})", run.stop),
            });
        }
        if kind == "limit" && !expects_limit {
            return Err(JobError::Limit {
                at,
                step: number,
                name: r.name.clone(),
                executed: self.executed,
                limit: self.max_instructions,
            });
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

    fn mismatches(&self, expect: &Spanned<Expect>, r: &StepReport, run: &RunReport) -> Vec<String> {
        let e = expect.get_ref();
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
            stop_name(run).to_string(),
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

/// The job's name for a stop kind.
fn stop_name(run: &RunReport) -> &'static str {
    run.stop.name()
}

/// The report of a stop: kind, address (IC), AR, the instruction fetched there.
fn stop_report(run: &RunReport) -> StopReport {
    let s = &run.stop;
    StopReport {
        kind: s.name().to_string(),
        address: format!("{:04}", s.ic),
        ar: format!("{:04}", s.ar),
        instruction: s
            .instruction
            .map(|w| format!("{w}   {}", isa::disassemble(&w))),
        message: s.to_string(),
    }
}
