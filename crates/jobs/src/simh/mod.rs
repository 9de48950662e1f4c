//! `ibm650 simh SCRIPT.ini [ARGS…]`: the kit's SIMH scripts, run unchanged.
//!
//! The historical kit drives the reference simulator with SIMH command files (`run_soap.ini`,
//! `build_is_from_decks.ini`, `i650_demo_all.ini`, …). This module reads such a file line by
//! line as SIMH's command processor does and performs each command on a [`Session`] — the same
//! machine and attached files a job's steps use, so a script and the equivalent job write the
//! same files. The command subset and every choice are in `docs/simh.md`:
//!
//! * [`text`]: lines, comments, labels, `%` substitution, switches, command abbreviations;
//! * [`cond`]: the conditions of `if` (strings, files, registers, drum words, expressions);
//! * `commands`: one function per command (`set`, `attach`, `go`, `carddeck`, …).
//!
//! A command outside the subset stops the script with an error naming the script, the line and
//! the command ([`ScriptError`]). A command of the subset that fails (a deck that cannot be
//! read, a `goto` to no label) is reported with its script and line and the script goes on, as
//! SIMH does — unless `set on` is in force, when the `on error`/`on runtime` action runs.

mod commands;
pub mod cond;
pub mod sandbox;
pub mod text;

use crate::console::Console;
use crate::error::Location;
use crate::paths::{Paths, Source};
use crate::schema::{JobFile, Step};
use crate::session::Session;
use crate::RunOptions;
use std::collections::HashMap;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use toml::Spanned;

/// How to run a script (the command-line options).
pub struct ScriptOptions {
    /// Skip the "press Enter" prompts (`set env -P`), taking their default values.
    pub batch: bool,
    /// Drum timing on (off = SIMH FAST for every run, as `set cpu fast`).
    pub timing: bool,
    /// Stop any run after this many instructions in all, until a `runlimit` sets another limit
    /// (a runaway program; SIMH has no limit by default).
    pub max_instructions: u64,
    /// Stop a run when the script's runs have punched a card past this many in all (a program
    /// punching in a loop; `--max-cards`).
    pub max_cards: u64,
    /// Stop runs once this much wall-clock time has passed since the script started
    /// (`--timeout`; each later run stops at once, so the script ends soon).
    pub timeout: Option<std::time::Duration>,
    /// Where `echo`, `ex`, stop messages, echoed punch lines and deck listings go.
    pub console: Console,
    /// Where notes (ignored settings) and the messages of failed commands go.
    pub notes: Console,
    /// Answers to prompts, one a line (None: standard input).
    pub answers: Option<Box<dyn BufRead + Send>>,
    /// Trace every instruction into this file (`-` = standard error), as `ibm650 run --trace`.
    pub trace: Option<PathBuf>,
    /// What to trace, where to stop: a breakpoint or watchpoint ends the script there.
    pub inspect: inspect::Settings,
    /// Names and source cards for the trace and the stops (`--symbols LISTING`).
    pub symbols: inspect::Symbols,
    /// Every file and folder the script names must be inside this folder (`--sandbox DIR`,
    /// [`sandbox`]); the script itself too.
    pub sandbox: Option<PathBuf>,
    /// How long after `timeout` a script still running is stopped where it is (default
    /// [`TIMEOUT_GRACE`]; the fuzzer's is shorter).
    pub timeout_grace: std::time::Duration,
}

impl Default for ScriptOptions {
    fn default() -> Self {
        ScriptOptions {
            batch: true,
            timing: true,
            max_instructions: crate::DEFAULT_MAX_INSTRUCTIONS,
            max_cards: crate::DEFAULT_MAX_CARDS,
            timeout: None,
            console: Console::none(),
            notes: Console::none(),
            answers: None,
            trace: None,
            inspect: inspect::Settings::default(),
            symbols: inspect::Symbols::default(),
            sandbox: None,
            timeout_grace: TIMEOUT_GRACE,
        }
    }
}

/// How a script ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Outcome {
    /// `exit N` / `quit`'s status, 0 when the script ran to its end.
    pub exit_code: i32,
    /// Commands of the subset that failed (reported, the script went on).
    pub failed_commands: usize,
    /// Instructions executed in all.
    pub instructions: u64,
    /// The command-line limit (`--max-cards`, `--timeout`, `--max-instructions` when no
    /// `runlimit` was in force) that stopped a run, if one did: the script went on, as SIMH's
    /// does after a failed `go`, but `ibm650 simh` then exits 1 rather than 0.
    pub limited: Option<&'static str>,
}

impl Outcome {
    /// The process exit status: the script's `exit N`; 1 instead of 0 when a command-line
    /// limit stopped a run ([`Outcome::limited`]).
    pub fn status(&self) -> i32 {
        match (self.exit_code, self.limited) {
            (0, Some(_)) => 1,
            (c, _) => c,
        }
    }
}

/// How long after `--timeout` a script that has not ended (a `goto` loop that runs nothing) is
/// stopped where it is.
pub const TIMEOUT_GRACE: std::time::Duration = std::time::Duration::from_secs(1);

/// A script that cannot go on: a command outside the subset, or a script that cannot be read.
#[derive(Debug, thiserror::Error)]
#[error("{at}: `{}`: {}", diag::shown(command), diag::one_line(message, 2000))]
pub struct ScriptError {
    /// The script and line.
    pub at: Location,
    /// The command as written (after `%` substitution).
    pub command: String,
    /// What is wrong.
    pub message: String,
}

/// Run `script` with `args` (`%1`…`%9`), in the script's folder.
pub fn run_script(
    script: &Path,
    args: &[String],
    options: ScriptOptions,
) -> Result<Outcome, ScriptError> {
    let refused = |message| ScriptError {
        at: Location::file(script),
        command: format!("do {}", script.display()),
        message,
    };
    let sandbox = match &options.sandbox {
        Some(dir) => Some(sandbox::Sandbox::new(dir).map_err(refused)?),
        None => None,
    };
    // in a sandbox the script is named by its real path, which must be inside
    let real;
    let script = match &sandbox {
        Some(sb) => {
            real = sb.check(script).map_err(refused)?;
            real.as_path()
        }
        None => script,
    };
    let loaded = Script::load(script).map_err(|(at, message)| ScriptError {
        at,
        command: format!("do {}", script.display()),
        message,
    })?;
    let dir = script
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let name = script
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let observing = RunOptions {
        trace: options.trace.clone(),
        inspect: options.inspect.clone(),
        symbols: options.symbols.clone(),
        ..RunOptions::default()
    };
    let mut interp = Interp::new(dir, options);
    interp.sandbox = sandbox;
    let trace_error = |e: crate::JobError| ScriptError {
        at: Location::file(script),
        command: "--trace".into(),
        message: e.to_string(),
    };
    let trace = crate::trace::observe(&mut interp.session, &observing).map_err(trace_error)?;
    let mut frame_args = vec![name];
    frame_args.extend(args.iter().cloned());
    let mut frame = Frame::new(Rc::new(loaded), frame_args);
    interp.depth = 1;
    let flow = interp.run_frame(&mut frame);
    let finished = crate::trace::finish(&mut interp.session, trace);
    let flow = flow?;
    finished.map_err(trace_error)?;
    Ok(Outcome {
        exit_code: match flow {
            Flow::Exit(c) => c,
            _ => 0,
        },
        failed_commands: interp.failed,
        instructions: interp.session.executed(),
        limited: interp.limited,
    })
}

/// A script's text: its lines and where each starts.
#[derive(Debug)]
struct Script {
    src: Source,
    /// Byte offset of each line in `src.text`, and the line without its end.
    lines: Vec<(usize, String)>,
}

impl Script {
    /// Read a script. Its commands are UTF-8 text: a byte that is not is an error naming it by
    /// value and place (never read as U+FFFD); a comment line (`;` or `#` first) may hold any
    /// bytes (Latin-1 in a comment is shown as U+FFFD, and never done).
    fn load(path: &Path) -> Result<Script, (Location, String)> {
        let bytes = std::fs::read(path)
            .map_err(|e| (Location::file(path), format!("cannot read the script: {e}")))?;
        let mut text = String::with_capacity(bytes.len());
        let mut lines = Vec::new();
        for (n, l) in bytes.split_inclusive(|&b| b == b'\n').enumerate() {
            let start = text.len();
            let piece = match std::str::from_utf8(l) {
                Ok(s) => std::borrow::Cow::Borrowed(s),
                Err(_) if is_comment(l) => String::from_utf8_lossy(l),
                Err(e) => {
                    let good = e.valid_up_to();
                    let column = std::str::from_utf8(&l[..good]).map_or(0, |p| p.chars().count());
                    let at = Location {
                        file: path.to_path_buf(),
                        line: n + 1,
                        column: column + 1,
                    };
                    return Err((
                        at,
                        format!(
                            "byte \\x{:02x} is not UTF-8 text (a SIMH script's commands are UTF-8 text; only comment lines may hold other bytes)",
                            l[good]
                        ),
                    ));
                }
            };
            text.push_str(&piece);
            let body = piece.trim_end_matches(['\n', '\r']);
            let body = body.strip_prefix('\u{feff}').unwrap_or(body);
            lines.push((start, body.to_string()));
        }
        Ok(Script {
            src: Source {
                file: path.to_path_buf(),
                text,
            },
            lines,
        })
    }
}

/// A comment line: `;` or `#` before anything but blanks (and a byte-order mark).
fn is_comment(line: &[u8]) -> bool {
    let line = line.strip_prefix("\u{feff}".as_bytes()).unwrap_or(line);
    matches!(
        line.iter().find(|&&b| b != b' ' && b != b'\t'),
        Some(b';' | b'#')
    )
}

/// One `do` level: the script, its arguments, where it is, its `on` settings.
struct Frame {
    script: Rc<Script>,
    args: Vec<String>,
    /// The next line to read.
    pc: usize,
    /// The line being done.
    line: usize,
    /// `set on` in force.
    on_check: bool,
    /// `on COND action` (COND upper case: ERROR, RUNTIME, …).
    on: HashMap<String, String>,
}

impl Frame {
    fn new(script: Rc<Script>, args: Vec<String>) -> Frame {
        Frame {
            script,
            args,
            pc: 0,
            line: 0,
            on_check: false,
            on: HashMap::new(),
        }
    }

    /// The span of the current line in the script.
    fn span(&self) -> std::ops::Range<usize> {
        let (start, text) = &self.script.lines[self.line];
        *start..start + text.len()
    }

    /// The span of `word` in the current line, if it is written there as it is (else the line).
    fn span_of(&self, word: &str) -> std::ops::Range<usize> {
        let (start, text) = &self.script.lines[self.line];
        match text.find(word).filter(|_| !word.is_empty()) {
            Some(i) => start + i..start + i + word.len(),
            None => self.span(),
        }
    }

    fn location(&self) -> Location {
        self.script.src.at(self.span())
    }
}

/// What to do after a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Flow {
    /// The next line.
    Next,
    /// Leave this `do` file (`return`).
    Return,
    /// Leave the simulator (`exit N`, `quit`).
    Exit(i32),
}

/// Why a SIMH condition failed, for `on`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Status {
    /// Any failure (`on error`).
    Error,
    /// The run limit was reached (`on runtime`).
    Runtime,
}

/// A command that did not do what it should.
#[derive(Debug)]
enum Failed {
    /// A SIMH failure: reported, then the script goes on (or `on` acts).
    Status(Status, String),
    /// Outside what `ibm650 simh` does: the script stops.
    Fatal(String),
    /// A nested script (`do`, or an `if` action) stopped.
    Script(Box<ScriptError>),
    /// A breakpoint or watchpoint of the command line (`--break`, `--watch`) stopped a run:
    /// what it saw; the script ends there.
    Break(String),
}

impl From<crate::JobError> for Failed {
    fn from(e: crate::JobError) -> Failed {
        Failed::Status(Status::Error, e.to_string())
    }
}

type Done = Result<Flow, Failed>;

fn fail(message: impl Into<String>) -> Failed {
    Failed::Status(Status::Error, message.into())
}

/// The deepest `do` nesting (SIMH's is 20).
const MAX_DO_DEPTH: usize = 20;

/// The interpreter: the session and the state SIMH's command processor keeps.
struct Interp {
    session: Session,
    /// The current folder (`cd`); files are named relative to it.
    cwd: PathBuf,
    paths: Paths,
    /// `set env` variables (upper-case names).
    vars: HashMap<String, String>,
    batch: bool,
    console: Console,
    notes: Console,
    answers: Option<Box<dyn BufRead + Send>>,
    /// Steps given to the session (for its reports).
    steps: usize,
    /// Commands that failed.
    failed: usize,
    /// `runlimit N`, for `%SIM_RUNLIMIT%`.
    runlimit: Option<u64>,
    /// `do` nesting.
    depth: usize,
    /// Every file named must be inside it (`--sandbox`).
    sandbox: Option<sandbox::Sandbox>,
    /// `--timeout`: runs stop at once after it; [`TIMEOUT_GRACE`] later the script stops.
    deadline: Option<std::time::Instant>,
    /// How long after the deadline the script itself is stopped.
    grace: std::time::Duration,
    /// An `on` action is being done (its failures run no `on` action).
    in_on_action: bool,
    /// The command-line limit that stopped a run ([`Outcome::limited`]).
    limited: Option<&'static str>,
}

impl Interp {
    fn new(cwd: PathBuf, options: ScriptOptions) -> Interp {
        let mut job: JobFile = toml::from_str("").expect("an empty job is valid");
        // SIMH's 650 starts with the 1000-word drum (`set cpu 2k` changes it).
        job.machine.drum = crate::schema::DrumSize(1000);
        let run = RunOptions {
            max_instructions: options.max_instructions,
            max_cards: options.max_cards,
            timeout: options.timeout,
            timing: options.timing,
            console: options.console.clone(),
            ..RunOptions::default()
        };
        let session = Session::new(&job, &run);
        Interp {
            session,
            paths: paths_in(&cwd),
            cwd,
            vars: HashMap::new(),
            batch: options.batch,
            console: options.console,
            notes: options.notes,
            answers: options.answers,
            steps: 0,
            failed: 0,
            runlimit: None,
            depth: 0,
            sandbox: None,
            deadline: options.timeout.map(|t| std::time::Instant::now() + t),
            grace: options.timeout_grace,
            in_on_action: false,
            limited: None,
        }
    }

    /// Do the lines of a frame until its end, `return` or `exit`.
    fn run_frame(&mut self, frame: &mut Frame) -> Result<Flow, ScriptError> {
        while frame.pc < frame.script.lines.len() {
            frame.line = frame.pc;
            frame.pc += 1;
            let raw = frame.script.lines[frame.line].1.trim();
            if raw.starts_with(';') || raw.starts_with('#') {
                continue;
            }
            let line = self.substitute(raw, &frame.args);
            let line = line.trim();
            if line.is_empty() || line.starts_with(':') {
                continue;
            }
            if self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d + self.grace)
            {
                self.limited = Some("--timeout");
                self.report(&format!(
                    "{}: `{}`: the script was still running {} s after --timeout: stopped here",
                    frame.location(),
                    diag::shown(line),
                    self.grace.as_secs_f64()
                ));
                return Ok(Flow::Exit(1));
            }
            match self.exec(frame, line)? {
                Flow::Next => {}
                Flow::Return => return Ok(Flow::Next),
                Flow::Exit(c) => return Ok(Flow::Exit(c)),
            }
        }
        Ok(Flow::Next)
    }

    fn substitute(&self, line: &str, args: &[String]) -> String {
        let special = |name: &str| self.special(name);
        text::substitute(line, args, &self.vars, &special)
    }

    /// The SIMH-defined variables the subset knows.
    fn special(&self, name: &str) -> Option<String> {
        match name {
            "SIM_RUNLIMIT" => self.runlimit.map(|n| n.to_string()),
            "SIM_RUNLIMIT_UNITS" => self.runlimit.map(|_| "instructions".to_string()),
            _ => None,
        }
    }

    /// Do one command (a line, or one action of `if`/`on`).
    fn exec(&mut self, frame: &mut Frame, line: &str) -> Result<Flow, ScriptError> {
        let (word, rest) = text::next_word(line);
        let result = match text::command(&word) {
            Some(cmd) => self.dispatch(frame, cmd, rest, line),
            None => Err(Failed::Fatal(format!(
                "unknown command {word:?}: ibm650 simh does the SIMH command subset of docs/simh.md"
            ))),
        };
        match result {
            Ok(flow) => Ok(flow),
            Err(Failed::Script(e)) => Err(*e),
            Err(Failed::Break(what)) => {
                let m = self.session.machine();
                self.console.line("");
                self.console.line(&format!("stopped by {what}"));
                self.console.line(&format!(
                    "AR {:04}  DIST {}  ACCUP {}  ACCLO {}",
                    m.ar(),
                    m.distributor(),
                    m.upper(),
                    m.lower()
                ));
                self.report(&format!(
                    "{}: `{}`: stopped by a breakpoint; the rest of the script was not run",
                    frame.location(),
                    diag::shown(line)
                ));
                Ok(Flow::Exit(1))
            }
            Err(Failed::Fatal(message)) => Err(ScriptError {
                at: frame.location(),
                command: line.to_string(),
                message,
            }),
            Err(Failed::Status(status, message)) => {
                self.failed += 1;
                let at = frame.location();
                // A file error names this line already: say it once.
                let here = format!("{}:{}:", at.file.display(), at.line);
                let message = match message.strip_prefix(&here) {
                    Some(m) => m.split_once(": ").map_or(m, |(_, m)| m).to_string(),
                    None => message,
                };
                self.report(&format!("{at}: `{}`: {message}", diag::shown(line)));
                self.on_failure(frame, status)
            }
        }
    }

    /// After a failed command: with `set on`, the `on` action for the condition (or `on
    /// error`'s; in a nested `do` file, `return` when there is none). A command of an `on`
    /// action that fails is reported and does not run an `on` action again (`on error att cdr1
    /// missing.dck` would otherwise call itself without end).
    fn on_failure(&mut self, frame: &mut Frame, status: Status) -> Result<Flow, ScriptError> {
        if !frame.on_check || self.in_on_action {
            return Ok(Flow::Next);
        }
        let name = match status {
            Status::Runtime => "RUNTIME",
            Status::Error => "ERROR",
        };
        let action = frame
            .on
            .get(name)
            .or_else(|| frame.on.get("ERROR"))
            .cloned();
        match action {
            Some(a) => {
                self.in_on_action = true;
                let flow = self.run_actions(frame, &a);
                self.in_on_action = false;
                flow
            }
            None if self.depth > 1 => Ok(Flow::Return),
            None => Ok(Flow::Next),
        }
    }

    /// Do `;`-separated commands (the actions of `if` and `on`).
    fn run_actions(&mut self, frame: &mut Frame, actions: &str) -> Result<Flow, ScriptError> {
        let pc = frame.pc;
        for a in text::split_actions(actions) {
            let flow = self.exec(frame, &a)?;
            // A `goto` in an action ends the actions (SIMH drops the rest).
            if flow != Flow::Next || frame.pc != pc {
                return Ok(flow);
            }
        }
        Ok(Flow::Next)
    }

    /// Perform a session step written as this line of the script.
    fn step(&mut self, frame: &Frame, step: Step) -> Result<crate::StepReport, Failed> {
        self.steps += 1;
        let spanned = Spanned::new(frame.span(), step);
        self.session
            .step(&frame.script.src, &mut self.paths, self.steps, &spanned)
            .map_err(|f| match f.error {
                crate::JobError::Limit { executed, .. } => {
                    if self.runlimit.is_none() {
                        self.limited.get_or_insert("--max-instructions");
                    }
                    Failed::Status(
                        Status::Runtime,
                        format!("Run time limit exhausted ({executed} instructions)"),
                    )
                }
                e @ crate::JobError::CardLimit { .. } => {
                    self.limited.get_or_insert("--max-cards");
                    e.into()
                }
                e @ crate::JobError::Timeout { .. } => {
                    self.limited.get_or_insert("--timeout");
                    e.into()
                }
                crate::JobError::Break { what, .. } => Failed::Break(what),
                e => e.into(),
            })
    }

    /// A note on the notes console: a setting accepted and ignored.
    fn note(&self, frame: &Frame, line: &str, why: &str) {
        self.report(&format!(
            "{}: note: `{}` ignored: {why}",
            frame.location(),
            diag::shown(line.trim())
        ));
    }

    /// A line on the notes console, made safe (control characters escaped, tabs and line ends
    /// too): a failed command's message may quote the script's words and file names it made.
    fn report(&self, text: &str) {
        self.notes.line(&diag::one_line(text, 2000));
    }

    /// A file named in the script, relative to the current folder; in a sandbox its real path,
    /// refused outside it.
    fn file(&self, name: &str) -> Result<PathBuf, Failed> {
        let path = self.cwd.join(name);
        match &self.sandbox {
            Some(sb) => sb.check(&path).map_err(fail),
            None => Ok(path),
        }
    }

    /// A prompt's answer (`set env -P`): a line from the answers, empty in `--batch` or at the
    /// end of the input.
    fn answer(&mut self, prompt: &str) -> String {
        if self.batch {
            return String::new();
        }
        self.console.line(prompt);
        let mut line = String::new();
        let read = match &mut self.answers {
            Some(r) => r.read_line(&mut line),
            None => std::io::stdin().lock().read_line(&mut line),
        };
        match read {
            Ok(_) => line.trim_end_matches(['\n', '\r']).to_string(),
            Err(_) => String::new(),
        }
    }
}

/// Paths for files named relative to `dir`.
fn paths_in(dir: &Path) -> Paths {
    Paths::new(&dir.join("script.ini"), None, None)
}

/// What `if` conditions see: the machine's registers and drum, the variables, the files.
struct View<'a>(&'a Interp);

impl cond::Context for View<'_> {
    fn register(&self, name: &str) -> Option<i64> {
        commands::register_value(self.0.session.machine(), name)
    }

    fn memory(&self, address: u16) -> Option<i64> {
        self.0.session.machine().read(address)?.to_i64().ok()
    }

    fn variable(&self, name: &str) -> Option<String> {
        self.0
            .vars
            .get(&name.to_ascii_uppercase())
            .cloned()
            .or_else(|| std::env::var(name).ok())
            .or_else(|| self.0.special(&name.to_ascii_uppercase()))
    }

    fn file(&self, name: &str) -> Result<Option<Vec<u8>>, String> {
        match self.0.file(name) {
            Ok(path) => Ok(std::fs::read(path).ok()),
            Err(Failed::Status(_, m)) => Err(m),
            Err(_) => Err(format!("{}: refused", diag::shown(name))),
        }
    }
}
