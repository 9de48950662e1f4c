//! # jobs — the operator at the console
//!
//! A job file (TOML, schema in `docs/jobs.md` and [`schema`]) lists steps the way the historical
//! kit's SIMH scripts do: attach decks to the 533 reader with a wiring, attach a punch file and
//! the 407 printer file, set the console switches and registers, start the machine at an address
//! and let it run until it stops; or join and split deck files. [`run_job`] performs the steps on
//! a [`machine::Machine`] and returns a [`JobReport`] (per step the stop, instructions, word
//! times; totals).
//!
//! Decks are read from files (paths relative to the job file, `kit:` for the historical kit, see
//! [`paths`]); before the first step, [`plan::preflight`] checks every file of the whole job (no
//! output is an input, no two outputs of a step are the same file, every output's folder exists
//! and is writable). Punch, printer and deck outputs are written by the `outputs` crate: whole or
//! not at all, punched cards and print lines streamed to temporaries as the machine produces
//! them. Errors are one enum, [`JobError`], each naming the file, line and column and what is
//! wrong.

pub mod console;
pub mod deckops;
pub mod dump;
pub mod error;
pub mod feed;
pub mod files;
pub mod paths;
pub mod plan;
pub mod report;
pub mod schema;
pub mod session;
pub mod simh;
pub mod trace;

pub use console::Console;
pub use error::{JobError, Location};
pub use report::{JobReport, StepReport, StopReport};
pub use session::Session;

use paths::{Paths, Source};
use schema::JobFile;
use std::path::{Path, PathBuf};

/// The default `--max-instructions`: the kit driver's `runlimit 2000M instructions`.
pub const DEFAULT_MAX_INSTRUCTIONS: u64 = 2_000_000_000;

/// The default `--max-cards`: a million punched cards in a job (about 80 MB of deck file; a
/// 533 punching 100 cards a minute would take a week). The largest kit job punches a few
/// thousand.
pub const DEFAULT_MAX_CARDS: u64 = 1_000_000;

/// How to run a job (the command-line options).
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Put outputs here instead of beside the job file.
    pub out_dir: Option<PathBuf>,
    /// Stop the job when this many instructions have been executed in all.
    pub max_instructions: u64,
    /// Run without the drum timing model (faster; word times are then not counted).
    pub timing: bool,
    /// Punch the drum as a load deck at the end of the job.
    pub dump_drum: Option<PathBuf>,
    /// Trace every instruction into this file (`-` = standard error), see [`inspect`].
    pub trace: Option<PathBuf>,
    /// What to trace, where to stop (breakpoints, watchpoints).
    pub inspect: inspect::Settings,
    /// Names and source cards for the trace and the stops (`--symbols LISTING`).
    pub symbols: inspect::Symbols,
    /// Stop the job when this many cards have been punched in all.
    pub max_cards: u64,
    /// Stop the job after this much wall-clock time.
    pub timeout: Option<std::time::Duration>,
    /// A deck character read as a blank column, or columns past 80, is an error, not a warning.
    pub strict: bool,
    /// Where echoed punch lines and `deck = { print }` listings are shown (default: nowhere).
    pub console: Console,
}

impl RunOptions {
    /// True when the runs must be observed (a trace, a breakpoint or a watchpoint).
    pub fn observed(&self) -> bool {
        self.trace.is_some() || !self.inspect.stops_nothing()
    }
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            out_dir: None,
            max_instructions: DEFAULT_MAX_INSTRUCTIONS,
            timing: true,
            dump_drum: None,
            trace: None,
            inspect: inspect::Settings::default(),
            symbols: inspect::Symbols::default(),
            max_cards: DEFAULT_MAX_CARDS,
            timeout: None,
            strict: false,
            console: Console::none(),
        }
    }
}

/// Read a job file and check it against the schema.
pub fn load_job(path: &Path) -> Result<(Source, JobFile), JobError> {
    parse_job(path, files::read_bytes(path, &Location::file(path))?)
}

/// Check the bytes of a job file (named `path` in messages) against the schema.
pub fn parse_job(path: &Path, bytes: Vec<u8>) -> Result<(Source, JobFile), JobError> {
    let text = files::utf8_text(path, bytes, "a job file")?;
    let src = Source {
        file: path.to_path_buf(),
        text,
    };
    let job: JobFile = toml::from_str(&src.text).map_err(|e| {
        let offset = e.span().map_or(0, |s| s.start);
        let message: Vec<&str> = e
            .message()
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect();
        let message = explain(&src.text, offset, &message.join(": "));
        // one line, the quoted input escaped (a tab inside a key is shown as \t)
        JobError::job_at(path, &src.text, offset, diag::one_line(&message, 300))
    })?;
    needs_control_unit(path, &src.text, &job)?;
    Ok((src, job))
}

/// Tapes and RAMAC units hang on the 652 control unit: a step that mounts one in a job whose
/// `[machine] options` lack `"652"` is refused before anything runs (without it the tape and
/// disk operations do not decode; SIMH, likewise, refuses to attach a disabled unit).
fn needs_control_unit(path: &Path, text: &str, job: &JobFile) -> Result<(), JobError> {
    if job
        .machine
        .options
        .contains(&schema::MachineOption::ControlUnit)
    {
        return Ok(());
    }
    for step in job.steps.iter().map(|s| s.get_ref()) {
        let mounted = [
            step.tape
                .as_ref()
                .map(|t| (&t.file, "a tape unit (MT0-MT5)")),
            step.ramac.as_ref().map(|r| (&r.file, "a RAMAC unit")),
        ];
        if let Some((file, what)) = mounted.into_iter().flatten().next() {
            return Err(JobError::job_at(
                path,
                text,
                file.span().start,
                format!("{what} needs the 652 control unit: add options = [\"652\"] to [machine]"),
            ));
        }
    }
    Ok(())
}

/// A TOML error message that always says what was expected, and what was found when it is a
/// character a reader could not see (a control character, a non-ASCII one). `toml` gives an
/// empty message at the end of the file and at a lone carriage return.
fn explain(text: &str, offset: usize, message: &str) -> String {
    let rest = text.get(offset..).unwrap_or("");
    let found = rest.chars().next();
    let before = text
        .get(..offset.min(text.len()))
        .unwrap_or("")
        .trim_end_matches([' ', '\t']);
    let mut m = if !message.is_empty() {
        message.to_string()
    } else if found == Some('\r') {
        "a carriage return (\\r) that does not end a line: lines end in LF or CR LF".to_string()
    } else if before.ends_with('=') {
        "expected a value after `=` (a \"string\", a number, true or false, [an array] or { a table })"
            .to_string()
    } else if rest.trim().is_empty() {
        "the file ends here: expected `key = value`, `[table]` or `[[step]]`".to_string()
    } else {
        "expected `key = value`, `[table]` or `[[step]]`".to_string()
    };
    if let Some(c) = found.filter(|c| c.is_control() || !c.is_ascii()) {
        if c != '\r' || !message.is_empty() {
            let shown = if c.is_control() {
                format!("\\x{:02x}", c as u32)
            } else {
                c.to_string()
            };
            m.push_str(&format!(" (found '{shown}')"));
        }
    }
    m
}

/// A job that did not complete: the report of the steps done so far and the error.
#[derive(Debug)]
pub struct JobFailure {
    /// The steps done (the failing step included when the machine ran in it).
    pub report: JobReport,
    /// Why the job stopped.
    pub error: JobError,
}

/// Run the job in `path`.
pub fn run_job(path: &Path, options: &RunOptions) -> Result<JobReport, Box<JobFailure>> {
    let mut report = JobReport {
        job: path.display().to_string(),
        steps: Vec::new(),
        total: Default::default(),
        outputs: Vec::new(),
        warnings: Vec::new(),
    };
    match run_steps(path, options, &mut report) {
        Ok(()) => Ok(report),
        Err(error) => Err(Box::new(JobFailure { report, error })),
    }
}

fn run_steps(path: &Path, options: &RunOptions, report: &mut JobReport) -> Result<(), JobError> {
    let (src, job) = load_job(path)?;
    let kit_key = job.paths.kit.as_ref().map(|k| k.get_ref().as_str());
    if let Some(dir) = &options.out_dir {
        make_out_dir(dir)?;
    }
    let mut paths = Paths::new(path, options.out_dir.as_deref(), kit_key);
    report.warnings = plan::preflight(&src, &paths, &job, &cli_outputs(options), options.strict)?
        .iter()
        .map(|w| w.to_string())
        .collect();
    let mut session = session::Session::new(&job, options);
    let trace = trace::observe(&mut session, options)?;
    let result = run_session(&src, &mut paths, &job, &mut session, report);
    let finished = trace::finish(&mut session, trace);
    result?;
    finished?;
    if let Some(dump_path) = &options.dump_drum {
        let p = dump::dump_drum(session.machine(), dump_path)?;
        note_outputs(&mut report.outputs, &[p.display().to_string()]);
    }
    Ok(())
}

fn run_session(
    src: &Source,
    paths: &mut Paths,
    job: &JobFile,
    session: &mut session::Session,
    report: &mut JobReport,
) -> Result<(), JobError> {
    for (i, step) in job.steps.iter().enumerate() {
        let (step_report, failure) = match session.step(src, paths, i + 1, step) {
            Ok(r) => (Some(r), None),
            Err(f) => (f.report.map(|b| *b), Some(f.error)),
        };
        if let Some(r) = step_report {
            note_outputs(&mut report.outputs, &r.outputs);
            report.outputs.retain(|o| !r.removed.contains(o));
            report.steps.push(r);
        }
        report.sum();
        if let Some(e) = failure {
            return Err(e);
        }
    }
    Ok(())
}

/// A job run up to one of its run steps, for the operator's console: the steps before it done
/// as [`run_job`] does them (their outputs written), that step's settings made, its START not
/// pressed. `at` is the 1-based step (default: the last step that runs the machine). Returns the
/// machine and the step's number and name.
pub fn job_up_to(
    path: &Path,
    options: &RunOptions,
    at: Option<usize>,
) -> Result<(machine::Machine, usize, String), JobError> {
    let (src, job) = load_job(path)?;
    let kit_key = job.paths.kit.as_ref().map(|k| k.get_ref().as_str());
    if let Some(dir) = &options.out_dir {
        make_out_dir(dir)?;
    }
    let mut paths = Paths::new(path, options.out_dir.as_deref(), kit_key);
    plan::preflight(&src, &paths, &job, &cli_outputs(options), options.strict)?;
    let runs = |s: &schema::Step| s.start.is_some() || s.go;
    let n = match at {
        Some(n) if n >= 1 && n <= job.steps.len() => n,
        Some(n) => {
            return Err(JobError::NoSuchStep {
                file: path.to_path_buf(),
                steps: job.steps.len(),
                asked: n,
            })
        }
        None => job
            .steps
            .iter()
            .rposition(|s| runs(s.get_ref()))
            .map_or(job.steps.len().max(1), |k| k + 1),
    };
    let mut session = session::Session::new(&job, options);
    for (i, step) in job.steps.iter().enumerate().take(n - 1) {
        session
            .step(&src, &mut paths, i + 1, step)
            .map_err(|f| f.error)?;
    }
    let name = match job.steps.get(n - 1) {
        Some(step) => {
            session.set_up(&src, &mut paths, step.get_ref())?;
            step.get_ref()
                .name
                .clone()
                .unwrap_or_else(|| format!("step {n}"))
        }
        None => "no steps".into(),
    };
    Ok((session.into_machine()?, n, name))
}

/// The outputs named on the command line: `--dump-drum`, `--trace` (not `-`).
fn cli_outputs(options: &RunOptions) -> Vec<(&Path, &'static str)> {
    let mut v: Vec<(&Path, &'static str)> = Vec::new();
    if let Some(d) = &options.dump_drum {
        v.push((d, "--dump-drum"));
    }
    if let Some(t) = options.trace.as_deref().filter(|t| *t != Path::new("-")) {
        v.push((t, "--trace"));
    }
    v
}

/// `--out DIR`: created if missing (its parent must exist: a typo is an error naming it).
fn make_out_dir(dir: &Path) -> Result<(), JobError> {
    if dir.is_dir() {
        return Ok(());
    }
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        return Err(JobError::Output(outputs::Error::MissingFolder {
            path: dir.to_path_buf(),
            folder: parent.to_path_buf(),
        }));
    }
    if dir.exists() {
        return Err(JobError::Output(outputs::Error::NotAFile {
            path: dir.to_path_buf(),
            what: "--out names a file, not a folder",
        }));
    }
    std::fs::create_dir(dir).map_err(|source| JobError::OutDir {
        path: dir.to_path_buf(),
        source,
    })
}

fn note_outputs(all: &mut Vec<String>, new: &[String]) {
    for o in new {
        if !all.contains(o) {
            all.push(o.clone());
        }
    }
}

#[cfg(test)]
mod control_unit_tests {
    use std::path::Path;

    #[test]
    fn a_tape_or_ramac_without_the_652_is_refused_naming_its_file() {
        for (field, what) in [
            ("tape = { unit = 0, file = \"t.tap\" }", "a tape unit"),
            ("ramac = { unit = 0, file = \"d.dsk\" }", "a RAMAC unit"),
        ] {
            let text = format!("[machine]\noptions = [\"653\"]\n\n[[step]]\n{field}\n");
            let e = super::parse_job(Path::new("j.toml"), text.into_bytes()).expect_err("refused");
            let m = e.to_string();
            assert!(m.starts_with("j.toml:5:"), "{m}");
            assert!(m.contains(what) && m.contains("options = [\"652\"]"), "{m}");
            let with = format!("[machine]\noptions = [\"652\"]\n\n[[step]]\n{field}\n");
            assert!(super::parse_job(Path::new("j.toml"), with.into_bytes()).is_ok());
        }
    }
}
