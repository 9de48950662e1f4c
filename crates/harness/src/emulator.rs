//! The emulator engine: `programs/trajectory.mac` compiled by `mac`, assembled by `soap`, loaded
//! with the runtime library and run on the emulated 650 with the data deck; the punched cards
//! are read back into rows.

use cards::Deck;
use reference::Model;

use crate::deck;
use crate::engine::{rows_of, Computed, Inputs, SimTime, TRAJECTORY_MAC, TRAJECTORY_MAC_NAME};
use crate::Error;

/// The program, compiled and assembled.
#[derive(Clone, Debug)]
pub struct Build {
    /// The compiler's output (SOAP source, listing).
    pub compiled: mac::Compiled,
    /// The assembler's 1-word load deck, one card image per line.
    pub load_deck: String,
}

/// The program compiled and assembled once per process (see [`build`]).
/// A failed build is not kept: it fails again the same way, with its own diagnostics.
pub fn cached_build() -> Result<&'static Build, Error> {
    static BUILD: std::sync::OnceLock<Build> = std::sync::OnceLock::new();
    if let Some(b) = BUILD.get() {
        return Ok(b);
    }
    let b = build()?;
    Ok(BUILD.get_or_init(|| b))
}

/// Compile and assemble `programs/trajectory.mac`.
pub fn build() -> Result<Build, Error> {
    let compiled = mac::compile(TRAJECTORY_MAC, TRAJECTORY_MAC_NAME).map_err(Error::Compile)?;
    let opts = soap::Options {
        file_name: format!("{TRAJECTORY_MAC_NAME} (SOAP)"),
        ..Default::default()
    };
    let asm = soap::assemble(&compiled.soap, &opts);
    if asm.has_errors() {
        return Err(Error::Assemble {
            diagnostics: asm
                .diagnostics
                .iter()
                .filter(|d| d.severity == soap::Severity::Error)
                .cloned()
                .collect(),
            halt: asm.halt.clone(),
        });
    }
    Ok(Build {
        load_deck: asm.deck_text(),
        compiled,
    })
}

/// The data deck for `inputs` under `model`.
pub fn data_deck(inputs: &[Inputs], model: Model) -> Result<Deck, Error> {
    let cards: Vec<[f64; 7]> = inputs.iter().map(|i| i.card(model).words()).collect();
    Ok(deck::data_deck(&cards)?)
}

/// Run `inputs` on the emulator; returns the trajectories and the punched deck.
pub fn run(inputs: &[Inputs], model: Model) -> Result<(Vec<Computed>, Deck), Error> {
    run_inspected(inputs, model, None, None)
}

/// [`run`], every instruction of the trajectory runs shown to `inspect` (trace, breakpoints),
/// stopped with [`Error::Timeout`] after `timeout` of wall-clock time.
pub fn run_inspected(
    inputs: &[Inputs],
    model: Model,
    inspect: Option<&crate::Inspected>,
    timeout: Option<std::time::Duration>,
) -> Result<(Vec<Computed>, Deck), Error> {
    let build = cached_build()?;
    let data = data_deck(inputs, model)?;
    let deadline = timeout.map(|t| (std::time::Instant::now() + t, t));
    let (punched, sims) = execute(build, &data, inputs.len(), inspect, deadline)?;
    let trajs = deck::parse_punched(&punched)?;
    if trajs.len() != inputs.len() {
        return Err(Error::Deck(deck::DeckError::Count {
            asked: inputs.len(),
            punched: trajs.len(),
        }));
    }
    let out = trajs
        .iter()
        .zip(inputs)
        .enumerate()
        .map(|(k, (p, i))| Computed {
            trajectory: rows_of(p, i.tv),
            sim: sims.get(k).copied(),
        })
        .collect();
    Ok((out, punched))
}

/// Load the library and the program, read `data`, run to the program's STOP; the punched deck
/// and the time per trajectory. Each trajectory is run on a fresh machine (its data card and
/// the stop card), so that the simulated time is per trajectory.
#[cfg(feature = "emulator")]
fn execute(
    build: &Build,
    data: &Deck,
    n: usize,
    inspect: Option<&crate::Inspected>,
    deadline: Option<(std::time::Instant, std::time::Duration)>,
) -> Result<(Deck, Vec<SimTime>), Error> {
    let loaded = loaded_machine(build)?;
    let mut punched = Vec::new();
    let mut sims = Vec::new();
    for card in data.cards.iter().take(n) {
        let mut m = loaded.clone();
        m.load_reader(vec![*card, cards::Card::BLANK], cards::Wiring::EightWord);
        m.set_punch(cards::Wiring::EightWord);
        m.set_ar(mac::runtime::PROGRAM_ENTRY);
        let limit = runtime::Limits::default().instructions;
        let left = deadline.map(|(d, _)| d.saturating_duration_since(std::time::Instant::now()));
        let (r, timed_out) = match inspect {
            Some(i) => {
                let mut ins = i.0.lock().map_err(|_| Error::TracePoisoned)?;
                ins.start_run(&m);
                runtime::go_with_timeout_observed(&mut m, limit, left, &mut *ins)
            }
            None => runtime::go_with_timeout(&mut m, limit, left),
        };
        if let (true, Some((_, t))) = (timed_out, deadline) {
            return Err(Error::Timeout {
                seconds: t.as_secs_f64(),
                instructions: r.instructions,
            });
        }
        let out = m.take_punched();
        // compiled code never tests the overflow indicator: on at the end, some result left
        // the 653's range (the native decimal engine refuses the same trajectory)
        if m.overflow() {
            return Err(Error::Overflowed {
                instructions: r.instructions,
            });
        }
        let normal =
            r.stop.kind == machine::StopKind::Programmed && r.stop.ar == mac::runtime::STOP_CODE;
        let last = out.last().map(runtime::decode_card);
        // the trajectory's final card: burnout (-2) or ground (-4)
        let burnout = last.is_some_and(|v| matches!(v.first(), Some(&-2.0) | Some(&-4.0)));
        if !normal || !burnout {
            let routine = (r.stop.kind == machine::StopKind::Programmed)
                .then(|| {
                    mac::runtime::Routine::ALL
                        .into_iter()
                        .find(|x| x.error_stop() == Some(r.stop.ar))
                })
                .flatten();
            return Err(Error::Stopped {
                stop: r.stop,
                routine,
                instructions: r.instructions,
                cards: out.len(),
                burnout,
            });
        }
        punched.extend(out);
        sims.push(SimTime {
            instructions: r.instructions,
            word_times: r.word_times,
        });
    }
    Ok((Deck { cards: punched }, sims))
}

/// A machine with the runtime library (the routines the program uses) and the program loaded,
/// built once per process and cloned for every trajectory.
#[cfg(feature = "emulator")]
fn loaded_machine(build: &Build) -> Result<&'static machine::Machine, Error> {
    static LOADED: std::sync::OnceLock<machine::Machine> = std::sync::OnceLock::new();
    if let Some(m) = LOADED.get() {
        return Ok(m);
    }
    let program: Vec<cards::Card> = build
        .load_deck
        .lines()
        .map(cards::Card::from_text)
        .collect();
    let lib = runtime::library_deck_for(&runtime::routines_used(&program))?;
    let mut m = runtime::new_machine(runtime::Limits::default().timing);
    runtime::load_deck(&mut m, &lib, "the library deck")?;
    runtime::load_deck(&mut m, &program, "the program deck")?;
    Ok(LOADED.get_or_init(|| m))
}

#[cfg(not(feature = "emulator"))]
fn execute(
    _: &Build,
    _: &Deck,
    _: usize,
    _: Option<&crate::Inspected>,
    _: Option<(std::time::Instant, std::time::Duration)>,
) -> Result<(Deck, Vec<SimTime>), Error> {
    Err(Error::NoEmulator)
}

/// The data deck of Table V's four cases under the reconstructed model, as committed in
/// `programs/table_v.dck` (a test checks that the file is this text).
pub fn table_v_deck_text() -> Result<String, Error> {
    let inputs: Vec<Inputs> = reference::Case::ALL
        .iter()
        .map(|&c| Inputs::of_case(c))
        .collect();
    Ok(data_deck(&inputs, Model::Reconstructed)?.to_text())
}
