//! What a job did: per step the stop, instructions, word times and simulated time, and totals;
//! printed as text or as JSON.

use serde::Serialize;
use std::fmt::Write as _;

/// Seconds per word time (`machine::timing::WORD_TIME_US`, 96 µs).
pub const SECONDS_PER_WORD_TIME: f64 = machine::timing::WORD_TIME_S;

/// How a step stopped.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct StopReport {
    /// The stop kind (`programmed`, `hopper-empty`, `address-error`, …).
    pub kind: String,
    /// The address of the instruction that stopped (SIMH's IC), 4 digits.
    pub address: String,
    /// The address register after the stop, 4 digits.
    pub ar: String,
    /// The instruction word at `address` with its disassembly, when there is one.
    pub instruction: Option<String>,
    /// A one-line message in SIMH's style.
    pub message: String,
}

/// One step of a job.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepReport {
    /// 1-based step number.
    pub step: usize,
    /// The step's name.
    pub name: String,
    /// `run` (the machine ran), `deck` (a deck operation) or `setup` (attach/set only).
    pub action: &'static str,
    /// The stop, for a `run` step.
    pub stop: Option<StopReport>,
    /// Registers after the step (for a `run` step).
    pub registers: Option<Registers>,
    /// Instructions executed.
    pub instructions: u64,
    /// Instruction fetches that failed (e.g. a branch to 9999).
    pub failed_fetches: u64,
    /// Instructions + failed fetches (what SIMH's FAST loop counts, and STATS.md tabulates).
    pub fast_steps: u64,
    /// Word times (96 µs each); 0 with `--no-timing`.
    pub word_times: u64,
    /// Simulated seconds.
    pub simulated_seconds: f64,
    /// Files written by the step.
    pub outputs: Vec<String>,
    /// Existing files the step removed (an empty second half of a split, `deck = { delete }`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub removed: Vec<String>,
}

/// Registers after a run step.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Registers {
    /// Address register.
    pub ar: String,
    /// The op code of the last instruction fetched (SIMH `PROP`), 2 digits.
    pub prop: String,
    /// Distributor.
    pub dist: String,
    /// Upper accumulator.
    pub upper: String,
    /// Lower accumulator.
    pub lower: String,
    /// The overflow indicator.
    pub overflow: bool,
}

/// Totals over the job.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Totals {
    /// Instructions executed.
    pub instructions: u64,
    /// Failed instruction fetches.
    pub failed_fetches: u64,
    /// Instructions + failed fetches.
    pub fast_steps: u64,
    /// Word times.
    pub word_times: u64,
    /// Simulated seconds.
    pub simulated_seconds: f64,
}

/// A whole job.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JobReport {
    /// The job file.
    pub job: String,
    /// The steps, in order.
    pub steps: Vec<StepReport>,
    /// Totals.
    pub total: Totals,
    /// Every file the job wrote, in order of first writing.
    pub outputs: Vec<String>,
    /// The deck reader's warnings (`FILE:LINE:COL: warning: ...`), also printed on stderr.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

/// Simulated seconds for a number of word times, rounded to 0.1 s as SIMH's SHOW TIME.
pub fn seconds(word_times: u64) -> f64 {
    (word_times as f64 * SECONDS_PER_WORD_TIME * 10.0).round() / 10.0
}

impl JobReport {
    /// Recompute the totals from the steps.
    pub fn sum(&mut self) {
        let mut t = Totals::default();
        for s in &self.steps {
            t.instructions += s.instructions;
            t.failed_fetches += s.failed_fetches;
            t.fast_steps += s.fast_steps;
            t.word_times += s.word_times;
        }
        t.simulated_seconds = seconds(t.word_times);
        self.total = t;
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// The report as text, one line per step and a total.
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        for step in &self.steps {
            let _ = writeln!(s, "{}", step_line(step));
        }
        let t = &self.total;
        let failed = t.fast_steps.saturating_sub(t.instructions);
        let _ = writeln!(
            s,
            "total: {}{}, {} {}, {:.1} s simulated",
            count(t.instructions, "instruction", "instructions"),
            if failed > 0 {
                format!(" (+{})", count(failed, "failed fetch", "failed fetches"))
            } else {
                String::new()
            },
            t.word_times,
            plural(t.word_times, "word time", "word times"),
            t.simulated_seconds
        );
        s
    }
}

fn step_line(step: &StepReport) -> String {
    let head = format!("step {} {}:", step.step, step.name);
    match &step.stop {
        None => {
            let mut line = format!("{head} {}", step.action);
            if !step.outputs.is_empty() {
                line.push_str(&format!(", wrote {}", step.outputs.join(", ")));
            }
            if !step.removed.is_empty() {
                let why = match step.outputs.is_empty() {
                    true => "",
                    false => " (the second part is empty)",
                };
                line.push_str(&format!(", removed {}{why}", step.removed.join(", ")));
            }
            line
        }
        Some(stop) => {
            let instr = stop
                .instruction
                .as_ref()
                .map(|i| format!(" ( {i} )"))
                .unwrap_or_default();
            format!(
                "{head} {} stop at {}{instr}, AR {}; {}{}, {}, {:.1} s simulated",
                stop.kind,
                stop.address,
                stop.ar,
                count(step.instructions, "instruction", "instructions"),
                if step.failed_fetches > 0 {
                    format!(
                        " (+{})",
                        count(step.failed_fetches, "failed fetch", "failed fetches")
                    )
                } else {
                    String::new()
                },
                count(step.word_times, "word time", "word times"),
                step.simulated_seconds
            )
        }
    }
}

/// `one` for 1, else `many`.
pub fn plural(n: u64, one: &'static str, many: &'static str) -> &'static str {
    if n == 1 {
        one
    } else {
        many
    }
}

use diag::count;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_grammatical() {
        assert_eq!(count(1, "instruction", "instructions"), "1 instruction");
        assert_eq!(count(0, "instruction", "instructions"), "0 instructions");
        assert_eq!(count(1, "failed fetch", "failed fetches"), "1 failed fetch");
    }

    #[test]
    fn seconds_as_simh_shows_them() {
        // expected_steps.json of soap2_example1: 5373166 word times = 515.8 s.
        assert_eq!(seconds(5_373_166), 515.8);
        assert_eq!(seconds(28_080_728), 2695.7);
    }
}
