//! `ibm650 console [JOB.toml [--step N] [--out DIR]] [--deck DECK.dck] [--wiring W] [--drum
//! 1000|2000|4000] [--storage-unit] [--symbols LISTING] [--start ADDR]`: the operator's console
//! of an emulated 650, interactive.
//!
//! Over a deck the machine starts as the kit's scripts leave it before a load: the deck in the
//! hopper of reader 1, the storage-entry switches at `70 1951 9999` (RD 1951, the bootstrap) and
//! the address register at 8000 (or `--start`). Over a job, the job runs up to its last run step
//! (or `--step N`) as `ibm650 run` would, that step's decks, switches and start address are set,
//! and the console takes over before its START. Commands (type `help`): `step [N]`, `go [N]`,
//! `break ADDR|OP`, `watch ADDR`, `delete`, `examine ADDR [N]` (drum, IAS, 8000–8007, or a
//! register: ar, pr, dist, upper, lower, acc, a, b, c, csw, ov), `deposit ADDR|REG WORD`,
//! `disasm ADDR [N]`, `cards`, `stop`, `panel`, `set csw|ps|os VALUE`, `quit`; Ctrl-C while
//! the machine runs is the STOP key (it stops before the next instruction). After every
//! command that runs the machine the front panel is drawn again (inspect::panel).
//!
//! Built on rustyline: a line-oriented console with history and line editing that also works
//! from a pipe or a script (`ibm650 console < commands.txt`), with no full-screen terminal
//! state to restore after a crash; a full-screen TUI (ratatui) would redraw more smoothly but
//! could not be scripted or logged as plainly.

use super::error::Error;
use biquinary::Word;
use clap::Args;
use inspect::{Inspector, Settings, Symbols};
use jobs::{files, Location};
use machine::{Config, DrumSize, Machine, Stop};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Arguments of `ibm650 console`.
#[derive(Debug, Args)]
pub struct ConsoleArgs {
    /// A job file: run it up to its last run step (or --step N) and take over there.
    pub job: Option<PathBuf>,
    /// With a job: the 1-based step at which the console takes over (before its START).
    #[arg(long, value_name = "N", requires = "job")]
    pub step: Option<usize>,
    /// With a job: write its outputs into this folder instead of beside the job file.
    #[arg(long, value_name = "DIR", requires = "job")]
    pub out: Option<PathBuf>,
    /// A deck to put in the hopper of reader 1.
    #[arg(long, value_name = "DECK.dck")]
    pub deck: Option<PathBuf>,
    /// The reader's wiring.
    #[arg(long, default_value = "8word")]
    pub wiring: String,
    /// Drum size in words.
    #[arg(long, default_value_t = 2000)]
    pub drum: u16,
    /// The 653 storage unit (IAS, index registers, floating point).
    #[arg(long)]
    pub storage_unit: bool,
    /// Names and source cards from a SOAP listing.
    #[arg(long, value_name = "LISTING")]
    pub symbols: Option<PathBuf>,
    /// The address register at the start (default 8000: the storage-entry switches).
    #[arg(long, value_name = "ADDR")]
    pub start: Option<String>,
}

/// The console's state: the machine, the inspector (breakpoints, watchpoints), the last stop.
struct Console {
    m: Machine,
    ins: Inspector,
    last: Option<Stop>,
    punched: Vec<cards::Card>,
    /// The STOP key: set by Ctrl-C while the machine runs.
    stop_key: Arc<AtomicBool>,
}

const HELP: &str = "\
step [N]            execute N instructions (1), exactly as a run would (no drum reset)
go [N]              run until a stop, a breakpoint or N instructions (100M); Ctrl-C = STOP key
break ADDR|op OP    stop before the instruction at ADDR / with op code OP (e.g. break op hlt)
watch ADDR          stop after an instruction that changes the word at ADDR
delete              remove every breakpoint and watchpoint
examine ADDR [N]    show N words (drum, IAS 9000-9059, 8000-8007) or a register:
                    ar pr dist upper lower acc a b c csw ov
deposit ADDR WORD   store a word (e.g. 6000500007+) in storage or a register
disasm ADDR [N]     N instructions from ADDR with SOAP mnemonics and symbols
cards               the reader's hopper, the last cards read and the cards punched
stop                why the machine stopped last, and the stop indicators (the STOP key
                    itself is Ctrl-C while the machine runs)
set csw WORD | set ps stop|run | set os stop|sense   the console switches
panel               draw the front panel
quit                leave the console";

fn usage(e: impl std::fmt::Display) -> Error {
    Error::Usage(e.to_string())
}

/// Run the console; returns the exit code.
pub fn run(args: &ConsoleArgs) -> i32 {
    match console(args) {
        Ok(()) => 0,
        Err(e) => super::fail(&e),
    }
}

fn console(args: &ConsoleArgs) -> Result<(), Error> {
    let drum = match args.drum {
        1000 => DrumSize::K1,
        2000 => DrumSize::K2,
        4000 => DrumSize::K4,
        n => {
            return Err(usage(format!(
                "--drum {n}: the drum has 1000, 2000 or 4000 words"
            )))
        }
    };
    let wiring: cards::Wiring = args.wiring.parse().map_err(usage)?;
    let at = Location::file(std::path::Path::new("command line"));
    let (mut m, banner) = match &args.job {
        Some(job) => {
            let options = jobs::RunOptions {
                out_dir: args.out.clone(),
                ..Default::default()
            };
            let (m, n, name) = jobs::job_up_to(job, &options, args.step)?;
            (
                m,
                format!("{}: at step {n} ({name}), before its START", job.display()),
            )
        }
        None => {
            let mut m = Machine::new(Config {
                drum,
                storage_unit: args.storage_unit,
                ..Config::default()
            });
            m.set_punch(cards::Wiring::EightWord);
            m.console.storage_entry = Word::instruction(70, 1951, 9999);
            m.set_ar(8000);
            (m, String::new())
        }
    };
    if let Some(p) = &args.deck {
        m.load_reader(files::read_deck(p, &at)?.cards, wiring);
    }
    let mut symbols = Symbols::new();
    if let Some(p) = &args.symbols {
        let bytes = files::read_bytes(p, &at)?;
        symbols = Symbols::from_listing(&String::from_utf8_lossy(&bytes), &p.display().to_string())
            .map_err(usage)?;
    }
    if let Some(a) = &args.start {
        m.set_ar(inspect::parse_address(a, &symbols).map_err(usage)?);
    }
    let mut ins = Inspector::new(Settings::default(), symbols, None);
    // Ctrl-C while the machine runs is the console's STOP key (Console::run); while a command
    // is typed, rustyline reads Ctrl-C as a key and the line is dropped
    let stop_key = Arc::new(AtomicBool::new(false));
    ins.set_stop_key(stop_key.clone());
    let mut c = Console {
        m,
        ins,
        last: None,
        punched: Vec::new(),
        stop_key,
    };
    let mut rl = rustyline::DefaultEditor::new().map_err(usage)?;
    println!("IBM 650 console. Type help for the commands.");
    if !banner.is_empty() {
        println!("{banner}");
    }
    print!("{}", c.panel());
    loop {
        let line = match rl.readline("650> ") {
            Ok(l) => l,
            Err(rustyline::error::ReadlineError::Interrupted) => continue,
            Err(_) => break,
        };
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let _ = rl.add_history_entry(line);
        if matches!(line, "quit" | "q" | "exit") {
            break;
        }
        if matches!(line.split_whitespace().next(), Some("go" | "g")) {
            println!("running (Ctrl-C is the STOP key)");
            let _ = std::io::Write::flush(&mut std::io::stdout());
        }
        let out = c.command(line);
        print!("{out}");
        if !out.ends_with('\n') {
            println!();
        }
    }
    Ok(())
}

impl Console {
    /// Where the next GO or step starts: AR, or after a programmed stop the STOP's I address.
    fn next(&self) -> u16 {
        match &self.last {
            Some(st) if st.kind == machine::StopKind::Programmed => st
                .instruction
                .and_then(|w| isa::Fields::from_word(&w).ok())
                .map_or(self.m.ar(), |f| f.ia),
            _ => self.m.ar(),
        }
    }

    fn at(&self) -> String {
        let a = self.next();
        let s = self.ins.symbols();
        let mut t = format!("next {}", s.addr_text(a));
        if let Some(w) = self.m.read(a) {
            t.push_str(&format!("  {w}  {}", isa::disassemble(&w)));
        }
        if let Some(src) = s.source(a) {
            t.push_str(&format!("  {src} {}", src.text));
        }
        t
    }

    fn panel(&self) -> String {
        inspect::panel::render(&self.m, self.last.as_ref(), &self.at())
    }

    fn run(&mut self, n: u64) -> String {
        self.ins.start_run(&self.m);
        // the STOP key acts on a running machine only; outside a run Ctrl-C ends the console
        // as it ends every command (outputs' interrupt handler)
        self.stop_key.store(false, Ordering::Relaxed);
        outputs::interrupt_to(Some(self.stop_key.clone()));
        let r = self.m.resume_observed(n, u64::MAX, &mut self.ins);
        outputs::interrupt_to(None);
        self.punched.extend(self.m.take_punched());
        let mut s = String::new();
        if r.stop.kind != machine::StopKind::Limit || n > 1 {
            s.push_str(&format!(
                "{} instruction(s), {} word times\n",
                r.instructions, r.word_times
            ));
        }
        if let Some(h) = self.ins.hit() {
            s.push_str(&format!("stopped by {}\n", h.describe(self.ins.symbols())));
        }
        // stepping ends at the step count: no stop to show
        self.last = (r.stop.kind != machine::StopKind::Limit).then_some(r.stop);
        s.push_str(&self.panel());
        s
    }

    fn addr(&self, t: &str) -> Result<u16, String> {
        inspect::parse_address(t, self.ins.symbols())
    }

    fn command(&mut self, line: &str) -> String {
        let words: Vec<&str> = line.split_whitespace().collect();
        let num = |k: usize, default: u64| -> Result<u64, String> {
            match words.get(k) {
                None => Ok(default),
                Some(t) => t.parse().map_err(|_| format!("{t:?} is not a number")),
            }
        };
        let r: Result<String, String> = (|| match words[0] {
            "help" | "h" | "?" => Ok(HELP.to_string()),
            "step" | "s" => Ok(self.run(num(1, 1)?)),
            "go" | "g" => Ok(self.run(num(1, 100_000_000)?)),
            "panel" | "p" => Ok(self.panel()),
            "break" | "b" => {
                let settings = self.ins.settings_mut();
                if words.get(1) == Some(&"op") {
                    let op = inspect::parse_op(words.get(2).ok_or("break op OP")?)?;
                    settings.break_ops.push(op);
                    return Ok(format!("break before op {op:02}"));
                }
                let a = self.addr(words.get(1).ok_or("break ADDR")?)?;
                self.ins.settings_mut().breaks.push(a);
                Ok(format!("break at {}", self.ins.symbols().addr_text(a)))
            }
            "watch" | "w" => {
                let a = self.addr(words.get(1).ok_or("watch ADDR")?)?;
                self.ins.settings_mut().watches.push(a);
                Ok(format!("watch {}", self.ins.symbols().addr_text(a)))
            }
            "delete" => {
                let s = self.ins.settings_mut();
                s.breaks.clear();
                s.break_ops.clear();
                s.watches.clear();
                Ok("no breakpoints, no watchpoints".into())
            }
            "examine" | "ex" | "e" => self.examine(&words[1..]),
            "deposit" | "d" => self.deposit(&words[1..]),
            "disasm" | "u" => self.disasm(&words[1..]),
            "cards" => Ok(self.cards()),
            "stop" => Ok(match &self.last {
                Some(s) => format!("{s}\n{}", self.panel()),
                None => format!("the machine has not run yet\n{}", self.panel()),
            }),
            "set" => self.set(&words[1..]),
            other => Err(format!("unknown command {other:?} (type help)")),
        })();
        match r {
            Ok(s) => s,
            Err(e) => format!("error: {e}"),
        }
    }

    fn register(&self, name: &str) -> Option<String> {
        let m = &self.m;
        Some(match name {
            "ar" => format!("{:04}", m.ar()),
            "ic" => format!("{:04}", m.ic()),
            "pr" => m.program_register().to_string(),
            "dist" => m.distributor().to_string(),
            "upper" => m.upper().to_string(),
            "lower" => m.lower().to_string(),
            "acc" => format!("{} {}", m.upper(), m.lower()),
            "a" => format!("{:+05}", m.index_register(machine::IndexReg::A)),
            "b" => format!("{:+05}", m.index_register(machine::IndexReg::B)),
            "c" => format!("{:+05}", m.index_register(machine::IndexReg::C)),
            "csw" => m.console.storage_entry.to_string(),
            "ov" => (if m.overflow() { "1" } else { "0" }).to_string(),
            _ => return None,
        })
    }

    fn examine(&self, w: &[&str]) -> Result<String, String> {
        let first = w.first().ok_or("examine ADDR [N] or examine REGISTER")?;
        if let Some(v) = self.register(&first.to_ascii_lowercase()) {
            return Ok(format!("{first}: {v}"));
        }
        let a = self.addr(first)?;
        let n: u16 = match w.get(1) {
            Some(t) => t.parse().map_err(|_| format!("{t:?} is not a number"))?,
            None => 1,
        };
        let mut out = Vec::new();
        for k in 0..n.max(1) {
            let addr = a.saturating_add(k);
            match self.m.read(addr) {
                Some(word) => {
                    let name = self.ins.symbols().name(addr).unwrap_or("");
                    out.push(format!("{addr:04} {name:<5}  {word}"));
                }
                None => {
                    out.push(format!("{addr:04}: no such address on this machine"));
                    break;
                }
            }
        }
        Ok(out.join("\n"))
    }

    fn deposit(&mut self, w: &[&str]) -> Result<String, String> {
        let (Some(target), Some(value)) = (w.first(), w.get(1)) else {
            return Err("deposit ADDR|REGISTER WORD".into());
        };
        let t = target.to_ascii_lowercase();
        if t == "ar" {
            let a = self.addr(value)?;
            self.m.set_ar(a);
            self.last = None;
            return Ok(format!("ar: {a:04}"));
        }
        if let Some(reg) = match t.as_str() {
            "a" => Some(machine::IndexReg::A),
            "b" => Some(machine::IndexReg::B),
            "c" => Some(machine::IndexReg::C),
            _ => None,
        } {
            let v: i32 = value
                .parse()
                .map_err(|_| format!("{value:?} is not a number"))?;
            self.m.set_index_register(reg, v);
            return Ok(format!("{t}: {:+05}", self.m.index_register(reg)));
        }
        let word: Word = value
            .parse()
            .map_err(|e| format!("{value:?} is not a word: {e}"))?;
        let ok = match t.as_str() {
            "dist" => self.m.set_distributor(word),
            "upper" => self.m.set_upper(word),
            "lower" => self.m.set_lower(word),
            "csw" => {
                self.m.console.storage_entry = word;
                true
            }
            _ => {
                let a = self.addr(target)?;
                if !self.m.write(a, word) {
                    return Err(format!(
                        "{a:04} is not a drum or IAS address of this machine"
                    ));
                }
                true
            }
        };
        if !ok {
            return Err(format!("{value:?} has an invalid digit"));
        }
        Ok(format!("{target}: {word}"))
    }

    fn disasm(&self, w: &[&str]) -> Result<String, String> {
        let a = match w.first() {
            Some(t) => self.addr(t)?,
            None => self.m.ar(),
        };
        let n: u16 = match w.get(1) {
            Some(t) => t.parse().map_err(|_| format!("{t:?} is not a number"))?,
            None => 10,
        };
        let s = self.ins.symbols();
        let mut out = Vec::new();
        for k in 0..n {
            let addr = a.saturating_add(k);
            let Some(word) = self.m.read(addr) else { break };
            let sym = |what: &str, x: u16| {
                s.name(x)
                    .map(|n| format!(" {what}={n}"))
                    .unwrap_or_default()
            };
            let mut line = format!(
                "{addr:04} {:<5} {word}  {}",
                s.name(addr).unwrap_or(""),
                isa::disassemble(&word)
            );
            if let Ok(f) = isa::Fields::from_word(&word) {
                let (d, i) = (sym("D", f.da), sym("I", f.ia));
                if !d.is_empty() || !i.is_empty() {
                    line.push_str(&format!("   ;{}{}", d, i));
                }
            }
            if let Some(src) = s.source(addr) {
                line.push_str(&format!("   {src} {}", src.text));
            }
            out.push(line);
        }
        Ok(out.join("\n"))
    }

    fn cards(&self) -> String {
        let mut s = format!(
            "reader 1: {} card(s) in the hopper\n",
            self.m.cards_in_hopper()
        );
        let last = self.m.last_cards_read();
        if !last.is_empty() {
            s.push_str("last read:\n");
            for c in last {
                s.push_str(&format!("  |{}|\n", c.to_text()));
            }
        }
        s.push_str(&format!("punched: {} card(s)\n", self.punched.len()));
        for (k, c) in self.punched.iter().enumerate().rev().take(5).rev() {
            s.push_str(&format!("  {:4} |{}|\n", k + 1, c.to_text()));
        }
        s
    }

    fn set(&mut self, w: &[&str]) -> Result<String, String> {
        let (Some(what), Some(v)) = (w.first(), w.get(1)) else {
            return Err("set csw WORD | set ps stop|run | set os stop|sense".into());
        };
        let c = &mut self.m.console;
        match (*what, v.to_ascii_lowercase().as_str()) {
            ("csw", _) => {
                c.storage_entry = v.parse().map_err(|e| format!("{v:?} is not a word: {e}"))?;
            }
            ("ps", "stop") => c.programmed_stop = true,
            ("ps", "run") => c.programmed_stop = false,
            ("os", "stop") => c.overflow_stop = true,
            ("os", "sense") => c.overflow_stop = false,
            _ => return Err(format!("set {what} {v}: unknown switch or position")),
        }
        Ok(self.panel())
    }
}
