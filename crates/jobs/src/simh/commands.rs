//! The commands of the subset, one function each. What each does, and where it departs from
//! SIMH, is in `docs/simh.md`.

use super::text::{self, next_word, take_switches, unquote, Command};
use super::{cond, fail, paths_in, Done, Failed, Flow, Frame, Interp, Script, View};
use super::{Rc, MAX_DO_DEPTH};
use crate::schema::{
    DeckOp, IntoFiles, PathText, PunchSpec, RamacSpec, RamacUnitNumber, ReaderSpec, SplitBy, Step,
    TapeSpec, TapeUnitNumber, Unit, WiringName,
};
use biquinary::Word;
use cards::Wiring;
use machine::{DrumSize, Machine, Mnemonics};
use toml::Spanned;

/// A register's value as `if` and expressions see it (words as signed numbers).
pub(super) fn register_value(m: &Machine, name: &str) -> Option<i64> {
    let word = |w: Word| w.to_i64().ok();
    match name {
        "AR" => Some(i64::from(m.ar())),
        "IC" => Some(i64::from(m.ic())),
        "PROP" => Some(i64::from(m.prop())),
        "DIST" => word(m.distributor()),
        "ACCUP" => word(m.upper()),
        "ACCLO" => word(m.lower()),
        "PR" => word(m.program_register()),
        "CSW" => word(m.console.storage_entry),
        "OV" => Some(i64::from(m.overflow())),
        "CSWPS" => Some(i64::from(m.console.programmed_stop)),
        "CSWOS" => Some(i64::from(m.console.overflow_stop)),
        _ => None,
    }
}

/// `ex REG` / `ex ADDR` as SIMH shows it: `AR:\t01951`, `ACCUP:\t0000000000+`, `0977:\t…`.
fn examine_text(m: &Machine, name: &str) -> Option<String> {
    let upper = name.to_ascii_uppercase();
    let value = match upper.as_str() {
        "AR" => format!("{:05}", m.ar()),
        "IC" => format!("{:05}", m.ic()),
        "PROP" => format!("{:05}", m.prop()),
        "DIST" => m.distributor().to_string(),
        "ACCUP" => m.upper().to_string(),
        "ACCLO" => m.lower().to_string(),
        "PR" => m.program_register().to_string(),
        "CSW" => m.console.storage_entry.to_string(),
        "OV" => u8::from(m.overflow()).to_string(),
        "CSWPS" => u8::from(m.console.programmed_stop).to_string(),
        "CSWOS" => u8::from(m.console.overflow_stop).to_string(),
        a if !a.is_empty() && a.len() <= 4 && a.bytes().all(|b| b.is_ascii_digit()) => {
            let addr: u16 = a.parse().ok()?;
            return Some(format!("{addr:04}:\t{}", m.read(addr)?));
        }
        _ => return None,
    };
    Some(format!("{upper}:\t{value}"))
}

fn parse_flag(value: &str) -> Option<bool> {
    match value.trim() {
        "0" => Some(false),
        "1" => Some(true),
        _ => None,
    }
}

fn wiring(name: &str) -> Result<WiringName, Failed> {
    name.trim().parse::<Wiring>().map(WiringName).map_err(|_| {
        fail(format!(
            "unknown wiring {name:?} (known: 8word, soap, soapa, supersoap, is, it, fortransit, ra, fds)"
        ))
    })
}

impl Interp {
    pub(super) fn dispatch(
        &mut self,
        frame: &mut Frame,
        cmd: Command,
        rest: &str,
        line: &str,
    ) -> Done {
        match cmd {
            Command::Set => self.set(frame, rest, line),
            Command::Attach => self.attach(frame, rest),
            Command::Detach => self.detach(frame, rest),
            Command::Deposit => self.deposit(rest),
            Command::Examine => self.examine(rest),
            Command::Go => self.go(frame, rest),
            Command::Reset => {
                self.session.machine_mut().reset();
                Ok(Flow::Next)
            }
            Command::Carddeck => self.carddeck(frame, rest),
            Command::Echo => {
                self.console.line(rest.trim_start());
                Ok(Flow::Next)
            }
            Command::Echof => {
                let (_, t) = take_switches(rest);
                let t = t.trim();
                let shown = match t.starts_with('"') || t.starts_with('\'') {
                    true => text::decode_escapes(unquote(t)),
                    false => t.to_string(),
                };
                self.console.line(&shown.replace('\r', ""));
                Ok(Flow::Next)
            }
            Command::Do => self.do_file(frame, rest),
            Command::Shift => {
                if frame.args.len() > 1 {
                    frame.args.remove(1);
                }
                Ok(Flow::Next)
            }
            Command::Goto => self.goto(frame, rest),
            Command::If => self.if_cmd(frame, rest),
            Command::Delete => self.delete(rest),
            Command::Quit | Command::Exit => {
                let (_, t) = take_switches(rest);
                let code = match t.trim() {
                    "" => 0,
                    n => n
                        .parse::<i32>()
                        .map_err(|_| fail(format!("{n:?}: exit status must be a number")))?,
                };
                Ok(Flow::Exit(code))
            }
            Command::Return => Ok(Flow::Return),
            Command::Cd => self.cd(rest),
            Command::Runlimit => self.runlimit(rest),
            Command::NoRunlimit => {
                self.runlimit = None;
                self.session.limit_from_now(None);
                Ok(Flow::Next)
            }
            Command::On => {
                let (cond, action) = next_word(rest);
                if cond.is_empty() {
                    return Err(fail("`on` needs a condition (ERROR, RUNTIME, …)"));
                }
                let cond = cond.to_ascii_uppercase();
                match action.trim() {
                    "" => frame.on.remove(&cond),
                    a => frame.on.insert(cond, a.to_string()),
                };
                Ok(Flow::Next)
            }
            Command::Noop => Ok(Flow::Next),
        }
    }

    // ---- set ----

    fn set(&mut self, frame: &mut Frame, rest: &str, line: &str) -> Done {
        let (_, rest) = take_switches(rest);
        let (target, args) = next_word(rest);
        let target = target.to_ascii_uppercase();
        let args = args.trim();
        match target.as_str() {
            "CPU" => {
                for item in args.split(',').map(str::trim).filter(|s| !s.is_empty()) {
                    self.set_cpu(frame, item, line)?;
                }
                Ok(Flow::Next)
            }
            "CDR" | "CDR1" => {
                let mut spec = ReaderSpec {
                    decks: None,
                    wiring: None,
                };
                for item in args.split(',').map(str::trim).filter(|s| !s.is_empty()) {
                    let (key, value) = item.split_once('=').unwrap_or((item, ""));
                    match key.trim().to_ascii_uppercase().as_str() {
                        "WIRING" => spec.wiring = Some(wiring(value)?),
                        _ => return Err(unsupported(item, "the reader's setting")),
                    }
                }
                self.step(
                    frame,
                    Step {
                        reader: Some(spec),
                        ..Step::default()
                    },
                )?;
                Ok(Flow::Next)
            }
            "CDP" | "CDP1" => {
                let mut spec = PunchSpec {
                    file: None,
                    wiring: None,
                    print: None,
                    echo: None,
                };
                for item in args.split(',').map(str::trim).filter(|s| !s.is_empty()) {
                    let (key, value) = match item.split_once('=') {
                        Some((k, v)) => (k.trim(), Some(v.trim())),
                        None => (item, None),
                    };
                    let flag = || match value {
                        None => Ok(true),
                        Some(v) => parse_flag(v)
                            .ok_or_else(|| fail(format!("{item}: the value is 0 or 1"))),
                    };
                    match key.to_ascii_uppercase().as_str() {
                        "WIRING" => spec.wiring = Some(wiring(value.unwrap_or(""))?),
                        "ECHO" => spec.echo = Some(flag()?),
                        "PRINT" => spec.print = Some(flag()?),
                        _ => return Err(unsupported(item, "the punch's setting")),
                    }
                }
                self.step(
                    frame,
                    Step {
                        punch: Some(spec),
                        ..Step::default()
                    },
                )?;
                Ok(Flow::Next)
            }
            "ENV" => self.set_env(args),
            "ON" => {
                match args.to_ascii_uppercase().as_str() {
                    "" | "INHERIT" | "NOINHERIT" => frame.on_check = true,
                    _ => {
                        return Err(fail(format!(
                            "set on {args}: expected INHERIT or NOINHERIT"
                        )))
                    }
                }
                Ok(Flow::Next)
            }
            "NOON" => {
                frame.on_check = false;
                Ok(Flow::Next)
            }
            "CONSOLE" | "DEBUG" | "NODEBUG" | "THROTTLE" | "NOTHROTTLE" => {
                self.note(
                    frame,
                    line,
                    "debug, log and throttle settings are not emulated",
                );
                Ok(Flow::Next)
            }
            "MT" | "DSK" if is_debug(args) => {
                self.note(frame, line, "debug settings are not emulated");
                Ok(Flow::Next)
            }
            _ => Err(unsupported(&target, "`set` target")),
        }
    }

    fn set_cpu(&mut self, frame: &Frame, item: &str, line: &str) -> Result<(), Failed> {
        let m = self.session.machine_mut();
        let mut c = m.config();
        match item.to_ascii_uppercase().as_str() {
            "1K" => c.drum = DrumSize::K1,
            "2K" => c.drum = DrumSize::K2,
            "4K" => c.drum = DrumSize::K4,
            "STORAGEUNIT" | "653" => c.storage_unit = true,
            "NOSTORAGEUNIT" => c.storage_unit = false,
            "TLE" => c.table_lookup_equal = true,
            "NOTLE" => c.table_lookup_equal = false,
            "FAST" => c.timing = false,
            "REALTIME" => c.timing = true,
            "SOAPMNE" | "DEFAULTMNE" => {
                self.set_mnemonics(item.eq_ignore_ascii_case("SOAPMNE"));
                return Ok(());
            }
            "CNTRLUNIT" | "652" | "NOCNTRLUNIT" | "1DSKARM" => {
                return self.set_control_unit(&item.to_ascii_uppercase());
            }
            _ if is_debug(item) => {
                self.note(frame, line, "debug settings are not emulated");
                return Ok(());
            }
            _ => return Err(unsupported(item, "CPU option")),
        }
        self.session.machine_mut().set_config(c);
        Ok(())
    }

    fn set_mnemonics(&mut self, soap: bool) {
        self.session.set_mnemonics(match soap {
            true => Mnemonics::Soap,
            false => Mnemonics::Simh,
        });
    }

    /// `set cpu CntrlUnit` (the 652: tapes, and with the 653 the RAMAC units), `NoCntrlUnit`,
    /// `1dskarm` (every RAMAC operation on arm 0).
    fn set_control_unit(&mut self, item: &str) -> Result<(), Failed> {
        let m = self.session.machine_mut();
        let mut c = m.config();
        match item {
            "NOCNTRLUNIT" => c.control_unit = false,
            "1DSKARM" => c.one_disk_arm = true,
            _ => c.control_unit = true,
        }
        m.set_config(c);
        Ok(())
    }

    fn set_env(&mut self, args: &str) -> Done {
        let (sw, rest) = take_switches(args);
        let (prompt, rest) = match sw.contains('P') {
            true => {
                let (p, r) = next_word(rest);
                (Some(unquote(&p).to_string()), r)
            }
            false => (None, rest),
        };
        let rest = rest.trim();
        let (name, value) = rest.split_once('=').unwrap_or((rest, ""));
        let name = name.trim().to_ascii_uppercase();
        if name.is_empty() {
            return Err(fail("set env needs NAME=VALUE"));
        }
        let mut value = unquote(value.trim()).to_string();
        if let Some(p) = prompt {
            let answer = self.answer(&p);
            if !answer.is_empty() {
                value = answer;
            }
        }
        self.vars.insert(name, value);
        Ok(Flow::Next)
    }

    // ---- attach / detach ----

    fn attach(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (mut sw, rest) = take_switches(rest);
        let (unit, rest) = next_word(rest);
        let (sw2, rest) = take_switches(rest);
        sw.push_str(&sw2);
        let (file, extra) = next_word(rest);
        let file = unquote(&file).to_string();
        if file.is_empty() {
            return Err(fail(format!("attach {unit}: which file?")));
        }
        if !extra.trim().is_empty() {
            return Err(fail(format!(
                "attach {unit}: one file (got {:?} after it)",
                extra.trim()
            )));
        }
        let new = sw.contains('N');
        match unit.to_ascii_uppercase().as_str() {
            "CDR" | "CDR1" => {
                // SIMH detaches first: when the new deck cannot be read the hopper stays empty.
                self.step(
                    frame,
                    Step {
                        detach: vec![Unit::Reader],
                        ..Step::default()
                    },
                )?;
                let decks = file
                    .split(',')
                    .map(|f| self.path_text(frame, f.trim()))
                    .collect::<Result<_, _>>()?;
                self.step(
                    frame,
                    Step {
                        reader: Some(ReaderSpec {
                            decks: Some(decks),
                            wiring: None,
                        }),
                        ..Step::default()
                    },
                )?;
            }
            "CDP" | "CDP1" => {
                let before = self.kept_cards(&file, new)?;
                self.step(
                    frame,
                    Step {
                        punch: Some(PunchSpec {
                            file: Some(self.path_text(frame, &file)?),
                            wiring: None,
                            print: None,
                            echo: None,
                        }),
                        ..Step::default()
                    },
                )?;
                if let Some(cards) = before {
                    self.session.keep_punched(&cards)?;
                }
            }
            "CDP0" => {
                let before = match new {
                    true => None,
                    false => std::fs::read(self.file(&file)?).ok(),
                };
                self.step(
                    frame,
                    Step {
                        printer: Some(self.path_text(frame, &file)?),
                        ..Step::default()
                    },
                )?;
                if let Some(bytes) = before {
                    self.session
                        .keep_printed(&String::from_utf8_lossy(&bytes))?;
                }
            }
            u => return self.attach_medium(frame, u, &file, new),
        }
        Ok(Flow::Next)
    }

    /// `at mtN [-n] F` (a tape reel; `-n` a new, empty one) and `at dskN F` (a RAMAC disk file,
    /// created blank when missing).
    fn attach_medium(&mut self, frame: &mut Frame, unit: &str, file: &str, new: bool) -> Done {
        let step = match medium_unit(unit) {
            Some(Medium::Tape(n)) => Step {
                tape: Some(TapeSpec {
                    unit: TapeUnitNumber(n),
                    file: self.path_text(frame, file)?,
                    new,
                    protect: false,
                }),
                ..Step::default()
            },
            Some(Medium::Disk(n)) => Step {
                ramac: Some(RamacSpec {
                    unit: RamacUnitNumber(n),
                    file: self.path_text(frame, file)?,
                }),
                ..Step::default()
            },
            None => return Err(unsupported(unit, "unit to attach")),
        };
        self.step(frame, step)?;
        Ok(Flow::Next)
    }

    /// The cards already in a punch file attached without `-n` (SIMH punches after them).
    fn kept_cards(&self, file: &str, new: bool) -> Result<Option<Vec<cards::Card>>, Failed> {
        let path = self.file(file)?;
        if new || !path.exists() {
            return Ok(None);
        }
        let deck = crate::files::read_deck(&path, &crate::Location::file(&path))?;
        Ok(Some(deck.cards))
    }

    fn detach(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (_, rest) = take_switches(rest);
        let (unit, _) = next_word(rest);
        let units = match unit.to_ascii_uppercase().as_str() {
            "CDR" | "CDR1" => vec![Unit::Reader],
            "CDP" | "CDP1" => vec![Unit::Punch],
            "CDP0" => vec![Unit::Printer],
            "ALL" => vec![Unit::All],
            u => return self.detach_medium(frame, u),
        };
        self.step(
            frame,
            Step {
                detach: units,
                ..Step::default()
            },
        )?;
        Ok(Flow::Next)
    }

    fn detach_medium(&mut self, _frame: &mut Frame, unit: &str) -> Done {
        match medium_unit(unit) {
            Some(Medium::Tape(n)) => self.session.detach_tape(n),
            Some(Medium::Disk(n)) => self.session.detach_disk(n),
            None => return Err(unsupported(unit, "unit to detach")),
        }
        Ok(Flow::Next)
    }

    // ---- deposit / examine / go ----

    fn deposit(&mut self, rest: &str) -> Done {
        let (_, rest) = take_switches(rest);
        let (target, value) = next_word(rest);
        let value = value.trim();
        if value.is_empty() {
            return Err(fail(format!("deposit {target}: which value?")));
        }
        let upper = target.to_ascii_uppercase();
        let m = self.session.machine_mut();
        let as_word = || crate::schema::parse_word(value).map_err(fail);
        let ok = match upper.as_str() {
            "AR" => {
                let a: u16 = value
                    .parse()
                    .ok()
                    .filter(|a| *a <= 9999)
                    .ok_or_else(|| fail(format!("{value:?}: an address 0000..9999")))?;
                m.set_ar(a);
                true
            }
            "CSW" => {
                m.console.storage_entry = as_word()?;
                true
            }
            "DIST" => m.set_distributor(as_word()?),
            "ACCUP" => m.set_upper(as_word()?),
            "ACCLO" => m.set_lower(as_word()?),
            "OV" | "CSWPS" | "CSWOS" => {
                let b = parse_flag(value).ok_or_else(|| fail(format!("{upper}: 0 or 1")))?;
                match upper.as_str() {
                    "OV" => m.set_overflow(b),
                    "CSWPS" => m.console.programmed_stop = b,
                    _ => m.console.overflow_stop = b,
                }
                true
            }
            "PR" | "IC" | "PROP" => {
                return Err(Failed::Fatal(format!(
                    "deposit {upper}: not supported (set AR and GO instead)"
                )))
            }
            a if !a.is_empty() && a.len() <= 4 && a.bytes().all(|b| b.is_ascii_digit()) => {
                let addr: u16 = a.parse().unwrap_or(u16::MAX);
                if !m.write(addr, as_word()?) {
                    return Err(fail(format!("{a}: no such address on this drum")));
                }
                true
            }
            _ => return Err(fail(format!("{target}: no such register"))),
        };
        if !ok {
            return Err(fail(format!("{value:?}: not a valid word for {upper}")));
        }
        Ok(Flow::Next)
    }

    fn examine(&mut self, rest: &str) -> Done {
        let (_, rest) = take_switches(rest);
        let names: Vec<&str> = rest.split([' ', ',']).filter(|s| !s.is_empty()).collect();
        if names.is_empty() {
            return Err(fail("examine what?"));
        }
        for n in names {
            let t = examine_text(self.session.machine(), n)
                .ok_or_else(|| fail(format!("{n}: no such register or address")))?;
            self.console.line(&t);
        }
        Ok(Flow::Next)
    }

    fn go(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (_, rest) = take_switches(rest);
        if let Some(a) = rest.split_whitespace().next() {
            let a: u16 = a
                .parse()
                .ok()
                .filter(|a| *a <= 9999)
                .ok_or_else(|| fail(format!("go {a}: an address 0000..9999")))?;
            self.session.machine_mut().set_ar(a);
        }
        let report = self.step(
            frame,
            Step {
                go: true,
                ..Step::default()
            },
        )?;
        if let Some(stop) = &report.stop {
            self.console.line("");
            self.console.line(&stop.message);
        }
        Ok(Flow::Next)
    }

    // ---- carddeck ----

    fn carddeck(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (_, rest) = take_switches(rest);
        let (op, args) = next_word(rest);
        let words: Vec<String> = text::split_args(args);
        match op.to_ascii_uppercase().as_str() {
            "JOIN" => {
                let Some(as_at) = words.iter().position(|w| w.eq_ignore_ascii_case("AS")) else {
                    return Err(fail("carddeck join F1 F2 … AS DEST: missing AS"));
                };
                let (inputs, dest) = (&words[..as_at], &words[as_at + 1..]);
                let [dest] = dest else {
                    return Err(fail("carddeck join: one destination file after AS"));
                };
                if inputs.is_empty() {
                    return Err(fail("carddeck join: no file to join"));
                }
                let join = inputs
                    .iter()
                    .map(|f| self.path_text(frame, f))
                    .collect::<Result<_, _>>()?;
                let dest = self.path_text(frame, dest)?;
                let into = Spanned::new(dest.span(), IntoFiles::One(dest.into_inner()));
                self.deck_step(
                    frame,
                    DeckOp {
                        join: Some(join),
                        into: Some(into),
                        ..deck_op()
                    },
                )
            }
            "SPLIT" => {
                let [count, source, first, second] = &words[..] else {
                    return Err(fail("carddeck split COUNT|5CD|PAT SOURCE FILE1 FILE2"));
                };
                let mut op = deck_op();
                match count.to_ascii_uppercase().as_str() {
                    "5CD" => op.by = Some(SplitBy::FiveCd),
                    "PAT" => op.by = Some(SplitBy::Pat),
                    n => {
                        let v: i64 = n
                            .parse()
                            .ok()
                            .filter(|v: &i64| *v != 0 && v.abs() <= 10_000)
                            .ok_or_else(|| fail(format!("{n:?}: invalid count value")))?;
                        op.count = Some(v);
                    }
                }
                let source = self.split_source(frame, source)?;
                op.split = Some(self.path_text(frame, &source)?);
                op.into = Some(Spanned::new(
                    frame.span(),
                    IntoFiles::Many(vec![
                        self.path_text(frame, first)?,
                        self.path_text(frame, second)?,
                    ]),
                ));
                self.deck_step(frame, op)
            }
            "PRINT" => {
                let [file] = &words[..] else {
                    return Err(fail("carddeck print FILE"));
                };
                let print = self.path_text(frame, file)?;
                self.deck_step(
                    frame,
                    DeckOp {
                        print: Some(print),
                        ..deck_op()
                    },
                )
            }
            "ECHOLAST" => {
                let [count, unit] = &words[..] else {
                    return Err(fail("carddeck echolast COUNT CDR1"));
                };
                let n: usize = count
                    .parse()
                    .ok()
                    .filter(|n| (1..=10).contains(n))
                    .ok_or_else(|| fail(format!("{count:?}: invalid count value (1..10)")))?;
                if !unit.eq_ignore_ascii_case("CDR1") {
                    return Err(fail(format!("{unit}: the take hopper of CDR1 only")));
                }
                let last = self.session.machine().last_cards_read();
                for c in &last[last.len().saturating_sub(n)..] {
                    self.console.line(&cards::print_card(c));
                }
                Ok(Flow::Next)
            }
            _ => Err(fail(format!(
                "{op:?}: unknown carddeck operation (join, split, print, echolast)"
            ))),
        }
    }

    /// `carddeck split`'s source: a file, or `cdp1` — the file the punch is attached to, which
    /// is detached first.
    fn split_source(&mut self, frame: &mut Frame, source: &str) -> Result<String, Failed> {
        if !source.to_ascii_uppercase().starts_with("CDP") {
            return Ok(source.to_string());
        }
        if !source.eq_ignore_ascii_case("CDP1") {
            return Err(Failed::Fatal(format!(
                "{source}: only CDP1 is attached by ibm650 simh"
            )));
        }
        // absolute: the punch file was named relative to the folder of its `attach`, which a
        // `cd` may have left since
        let path = self
            .session
            .punch_path()
            .map(|p| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()))
            .map(|p| p.display().to_string())
            .ok_or_else(|| fail("CDP1 is not attached"))?;
        self.step(
            frame,
            Step {
                detach: vec![Unit::Punch],
                ..Step::default()
            },
        )?;
        Ok(path)
    }

    fn deck_step(&mut self, frame: &Frame, op: DeckOp) -> Done {
        self.step(
            frame,
            Step {
                deck: Some(Spanned::new(frame.span(), op)),
                ..Step::default()
            },
        )?;
        Ok(Flow::Next)
    }

    /// A file name as a path value of a step, placed at the word in the script line.
    /// In a sandbox, the name is the real path it resolves to, refused outside the sandbox
    /// (and a `kit:` name, the kit being outside).
    fn path_text(&self, frame: &Frame, word: &str) -> Result<PathText, Failed> {
        let span = frame.span_of(word);
        if self.sandbox.is_none() {
            return Ok(Spanned::new(span, word.to_string()));
        }
        if word.starts_with(crate::paths::KIT_PREFIX) {
            return Err(fail(format!(
                "{}: kit: files are outside the sandbox (--sandbox): refused",
                diag::shown(word)
            )));
        }
        let real = self.file(word)?;
        let text = real.to_str().ok_or_else(|| {
            fail(format!(
                "{}: the sandbox's path of it is not UTF-8 text",
                diag::shown(word)
            ))
        })?;
        Ok(Spanned::new(span, text.to_string()))
    }

    // ---- files and folders ----

    fn delete(&mut self, rest: &str) -> Done {
        let (sw, rest) = take_switches(rest);
        let (file, _) = next_word(rest);
        let file = unquote(&file);
        if file.is_empty() {
            return Err(fail("delete which file?"));
        }
        let path = self.file(file)?;
        match std::fs::remove_file(&path) {
            Ok(()) => Ok(Flow::Next),
            Err(_) if sw.contains('Q') => Ok(Flow::Next),
            Err(e) => Err(fail(format!("{}: {e}", path.display()))),
        }
    }

    fn cd(&mut self, rest: &str) -> Done {
        let dir = unquote(rest.trim());
        let target = self.file(dir)?;
        if !target.is_dir() {
            return Err(fail(format!("{}: no such folder", target.display())));
        }
        self.cwd = target;
        self.paths = paths_in(&self.cwd);
        Ok(Flow::Next)
    }

    fn runlimit(&mut self, rest: &str) -> Done {
        let (n, units) = next_word(rest);
        let units = units.trim().to_ascii_uppercase();
        if !(units.is_empty()
            || text::matches(&units, "INSTRUCTIONS", 4)
            || text::matches(&units, "CYCLES", 1))
        {
            return Err(Failed::Fatal(format!(
                "runlimit {units}: only instruction limits are emulated"
            )));
        }
        let upper = n.to_ascii_uppercase();
        let (digits, scale) = match upper.chars().last() {
            Some('K') => (&upper[..upper.len() - 1], 1_000),
            Some('M') => (&upper[..upper.len() - 1], 1_000_000),
            Some('G') => (&upper[..upper.len() - 1], 1_000_000_000),
            _ => (upper.as_str(), 1u64),
        };
        let v: u64 = digits
            .parse::<u64>()
            .ok()
            .and_then(|v| v.checked_mul(scale))
            .ok_or_else(|| fail(format!("runlimit {n:?}: a number of instructions")))?;
        self.runlimit = Some(v);
        self.session.limit_from_now(Some(v));
        Ok(Flow::Next)
    }

    // ---- script flow ----

    fn do_file(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (_, rest) = take_switches(rest);
        let args = text::split_args(rest);
        let Some(name) = args.first().cloned() else {
            return Err(fail("do which file?"));
        };
        if self.depth >= MAX_DO_DEPTH {
            return Err(fail(format!(
                "do {name}: nested too deep ({MAX_DO_DEPTH} levels)"
            )));
        }
        let mut path = self.file(&name)?;
        if !path.exists() {
            if let Ok(sim) = self.file(&format!("{name}.sim")) {
                if sim.exists() {
                    path = sim;
                }
            }
        }
        let script = Script::load(&path).map_err(|(at, e)| match at.line {
            0 => fail(format!("{}: {e}", path.display())),
            _ => fail(format!("{at}: {e}")),
        })?;
        let mut inner = Frame::new(Rc::new(script), args);
        self.depth += 1;
        let flow = self.run_frame(&mut inner);
        self.depth -= 1;
        let _ = frame;
        match flow {
            Ok(Flow::Exit(c)) => Ok(Flow::Exit(c)),
            Ok(_) => Ok(Flow::Next),
            Err(e) => Err(Failed::Script(Box::new(e))),
        }
    }

    fn goto(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (label, _) = next_word(rest);
        if label.is_empty() {
            return Err(fail("missing goto target"));
        }
        if label.eq_ignore_ascii_case(":EOF") {
            frame.pc = frame.script.lines.len();
            return Ok(Flow::Next);
        }
        let found = frame.script.lines.iter().position(|(_, l)| {
            l.trim()
                .strip_prefix(':')
                .map(|t| next_word(t).0.eq_ignore_ascii_case(&label))
                .unwrap_or(false)
        });
        match found {
            Some(i) => {
                frame.pc = i + 1;
                Ok(Flow::Next)
            }
            None => Err(fail(format!("goto target '{label}' not found"))),
        }
    }

    fn if_cmd(&mut self, frame: &mut Frame, rest: &str) -> Done {
        let (sw, rest) = take_switches(rest);
        let (holds, actions) = cond::evaluate(rest, &sw, &View(self)).map_err(fail)?;
        if actions.trim().is_empty() {
            return Err(fail("`if` needs a command to do when the condition holds"));
        }
        if !holds {
            return Ok(Flow::Next);
        }
        self.run_actions(frame, actions)
            .map_err(|e| Failed::Script(Box::new(e)))
    }
}

/// A tape or RAMAC unit named in a command.
enum Medium {
    /// `MT0`…`MT5`.
    Tape(u8),
    /// `DSK0`…`DSK3`.
    Disk(u8),
}

fn medium_unit(unit: &str) -> Option<Medium> {
    let u = unit.to_ascii_uppercase();
    let number = |rest: &str, max: u8| rest.parse::<u8>().ok().filter(|n| *n <= max);
    if let Some(n) = u.strip_prefix("MT").and_then(|r| number(r, 5)) {
        return Some(Medium::Tape(n));
    }
    u.strip_prefix("DSK")
        .and_then(|r| number(r, 3))
        .map(Medium::Disk)
}

/// True for `debug=…` and `nodebug` settings.
fn is_debug(s: &str) -> bool {
    let u = s.trim().to_ascii_uppercase();
    u.starts_with("DEBUG") || u.starts_with("NODEBUG")
}

fn unsupported(what: &str, kind: &str) -> Failed {
    Failed::Fatal(format!(
        "{what:?}: {kind} not in the subset ibm650 simh runs (docs/simh.md)"
    ))
}

fn deck_op() -> DeckOp {
    DeckOp {
        join: None,
        print: None,
        delete: None,
        split: None,
        count: None,
        last: None,
        by: None,
        into: None,
    }
}
