//! The report of a run: per trajectory the computed rows, the comparison with Table V and the
//! agreement with the other engines; rendered as a Table V-like text report, CSV or JSON, and
//! the comparison section of `docs/reproduction.md`.

use std::fmt::Write as _;
use std::time::Duration;

use reference::compare::median;
use reference::{compare_case, load_table_v, CaseComparison, Model, Quantity};
use serde_json::{json, Value};

use crate::agree::{agreement, digits, Agreement};
use crate::engine::{native, Computed, Inputs};
use crate::limits::*;
use crate::{Engine, Error, Format, Options};

/// One trajectory of a report.
#[derive(Clone, Debug)]
pub struct RunReport {
    /// What was computed.
    pub inputs: Inputs,
    /// The engine's result.
    pub computed: Computed,
    /// The comparison with Table V (Table V cases only).
    pub vs_table_v: Option<CaseComparison>,
    /// Agreement with the other engines.
    pub agreements: Vec<Agreement>,
}

/// A whole run.
#[derive(Clone, Debug)]
pub struct Report {
    /// The engine under test.
    pub engine: Engine,
    /// The model variant.
    pub model: Model,
    /// One entry per trajectory.
    pub runs: Vec<RunReport>,
    /// Host time the engine took for all trajectories.
    pub wall: Duration,
}

/// Assemble the report: Table V comparisons and the other engines' agreement.
pub fn build(
    opts: &Options,
    inputs: Vec<Inputs>,
    computed: Vec<Computed>,
    wall: Duration,
) -> Result<Report, Error> {
    let golden = if inputs.iter().any(|i| i.case.is_some()) {
        load_table_v()?
    } else {
        Vec::new()
    };
    let mut runs = Vec::new();
    for (i, c) in inputs.into_iter().zip(computed) {
        let mut agreements = Vec::new();
        for (other, decimal) in [(Engine::Native, true), (Engine::NativeF64, false)] {
            if other != opts.engine {
                let o = native(&i, opts.model, decimal)?;
                agreements.push(agreement(&c.trajectory, &o.trajectory, other.name()));
            }
        }
        let vs_table_v = i
            .case
            .map(|case| compare_case(case, &golden, &c.trajectory));
        runs.push(RunReport {
            inputs: i,
            computed: c,
            vs_table_v,
            agreements,
        });
    }
    Ok(Report {
        engine: opts.engine,
        model: opts.model,
        runs,
        wall,
    })
}

/// 8 significant digits (as the 650 punched them): plain decimal from 1e-4 to below 1e10,
/// scientific notation (`1.2345678e-11`, `2.5092332e18`) outside, so that columns keep their
/// width.
pub fn fmt8(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if !(-4..10).contains(&e) {
        return format!("{x:.7e}");
    }
    let decimals = (7 - e).max(0) as usize;
    format!("{x:.decimals$}")
}

fn fmt_rel(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.is_nan() {
        "-".into()
    } else if x.is_infinite() {
        "missing".into()
    } else {
        format!("{x:.1e}")
    }
}

fn unit(q: Quantity) -> &'static str {
    match q {
        Quantity::V | Quantity::VD => "ft/s",
        Quantity::Y => "ft",
        Quantity::Gamma => "deg",
        Quantity::E => "ft-lb/slug",
    }
}

impl RunReport {
    /// "Case A" or "custom".
    pub fn title(&self) -> String {
        match self.inputs.case {
            Some(c) => format!("Case {c}"),
            None => "Custom trajectory".into(),
        }
    }

    /// The agreement with `engine`, if computed.
    pub fn agreement_with(&self, engine: Engine) -> Option<&Agreement> {
        self.agreements.iter().find(|a| a.with == engine.name())
    }
}

impl Report {
    /// Render in `format`.
    pub fn render(&self, format: Format) -> String {
        match format {
            Format::Table => self.table(),
            Format::Csv => self.csv(),
            Format::Json => serde_json::to_string_pretty(&self.json()).unwrap_or_default() + "\n",
        }
    }

    /// One CSV row per interval.
    pub fn csv(&self) -> String {
        let mut s = String::from("case,n_i,tv,um,t,v,y,x,gamma,e,v_d,v_g,tilt_end\n");
        for r in &self.runs {
            let case = r.inputs.case.map(|c| c.to_string()).unwrap_or_default();
            for row in &r.computed.trajectory.rows {
                let _ = writeln!(
                    s,
                    "{case},{},{},{},{},{},{},{},{},{},{},{},{}",
                    r.inputs.n_i,
                    r.inputs.tv,
                    r.inputs.um_deg,
                    row.t,
                    row.v,
                    row.y,
                    row.x,
                    row.gamma_deg,
                    row.e,
                    row.v_d,
                    row.v_g,
                    u8::from(row.tilt_end)
                );
            }
        }
        s
    }

    /// The report as a JSON value.
    pub fn json(&self) -> Value {
        let runs: Vec<Value> = self.runs.iter().map(run_json).collect();
        json!({
            "engine": self.engine.name(),
            "model": self.model.name(),
            "runs": runs,
        })
    }

    /// The Table V-like text report.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Jayne & Wilkinson (1961), Table V reproduced\nengine: {} ({}), model: {}\n",
            self.engine,
            self.engine.description(),
            self.model
        );
        for r in &self.runs {
            run_table(&mut s, r, self.engine);
        }
        self.overall(&mut s);
        s
    }

    /// The thresholds the report prints that are not met (what `--check` turns into exit 1):
    /// vs Table V (median, max, every value, the star) and, on the emulator, the agreement
    /// with the native decimal model.
    pub fn check_failures(&self) -> Vec<String> {
        let mut out = Vec::new();
        for r in &self.runs {
            if let Some(c) = &r.vs_table_v {
                if !meets_table_v(c) {
                    out.push(format!(
                        "case {}: Table V not within median {TABLE_V_MEDIAN:.0e} / max {TABLE_V_MAX:.0e} / every value {TABLE_V_EVERY_VALUE:.0e} (or a different star)",
                        c.case
                    ));
                }
            }
            if self.engine == Engine::Emulator {
                if let Some(a) = r.agreement_with(Engine::Native) {
                    if !(a.same_times && a.max_rel() <= EMULATOR_VS_NATIVE_DECIMAL) {
                        out.push(format!(
                            "{}: the emulator differs from the native decimal model by {} (limit {EMULATOR_VS_NATIVE_DECIMAL:.0e})",
                            r.title(),
                            fmt_rel(a.max_rel())
                        ));
                    }
                }
            }
        }
        out
    }
    fn overall(&self, s: &mut String) {
        let _ = writeln!(s, "Overall");
        let cmps: Vec<&CaseComparison> = self
            .runs
            .iter()
            .filter_map(|r| r.vs_table_v.as_ref())
            .collect();
        let yes = |ok: bool| if ok { "yes" } else { "NO" };
        if !cmps.is_empty() {
            let ok = cmps.iter().all(|c| meets_table_v(c));
            let _ = writeln!(
                s,
                "  vs Table V: every case and quantity within median {TABLE_V_MEDIAN:.0e} / max {TABLE_V_MAX:.0e}: {}",
                yes(ok)
            );
            let every = cmps.iter().all(|c| {
                c.quantities
                    .iter()
                    .all(|q| q.max.is_none_or(|m| m <= TABLE_V_EVERY_VALUE))
            });
            let _ = writeln!(
                s,
                "  vs Table V: every unflagged value within {TABLE_V_EVERY_VALUE:.0e}: {}",
                yes(every)
            );
        }
        if self.engine == Engine::Emulator {
            let ok = self.runs.iter().all(|r| {
                r.agreement_with(Engine::Native)
                    .is_some_and(|a| a.same_times && a.max_rel() <= EMULATOR_VS_NATIVE_DECIMAL)
            });
            let _ = writeln!(
                s,
                "  emulator vs native decimal: every punched value within {EMULATOR_VS_NATIVE_DECIMAL:.0e}: {}",
                yes(ok)
            );
        }
        let sims: Vec<f64> = self
            .runs
            .iter()
            .filter_map(|r| r.computed.sim.map(|t| t.duration().as_secs_f64()))
            .collect();
        if !sims.is_empty() {
            let _ = writeln!(
                s,
                "  simulated 650 time: {:.1} min per trajectory on average (thesis: about {:.0} min)",
                sims.iter().sum::<f64>() / sims.len() as f64 / 60.0,
                THESIS_SECONDS_PER_TRAJECTORY / 60.0
            );
        }
        let _ = writeln!(
            s,
            "  host time for the engine: {:.1} ms",
            self.wall.as_secs_f64() * 1e3
        );
    }
}

/// Whether a case meets the Table V thresholds (stars included).
pub fn meets_table_v(c: &CaseComparison) -> bool {
    c.star_golden == c.star_model
        && c.quantities.iter().all(|q| {
            q.median.is_none_or(|m| m <= TABLE_V_MEDIAN)
                && q.max
                    .is_none_or(|m| m <= TABLE_V_MAX.min(TABLE_V_EVERY_VALUE))
        })
}

fn star(t: Option<f64>) -> String {
    t.map_or("none".into(), |t| format!("{t}*"))
}

fn run_table(s: &mut String, r: &RunReport, engine: Engine) {
    let i = &r.inputs;
    let rows = &r.computed.trajectory.rows;
    let _ = writeln!(
        s,
        "{}  n_i = {}  Tv = {} s  Um = {} deg  ({} intervals, tilt ends at T = {})",
        r.title(),
        i.n_i,
        i.tv,
        i.um_deg,
        rows.len(),
        star(r.computed.trajectory.tilt_end_t()),
    );
    match &r.vs_table_v {
        Some(c) => table_v_rows(s, c, engine),
        None => plain_rows(s, r),
    }
    for a in &r.agreements {
        let digits = if a.max_rel() == 0.0 {
            "identical cards".to_string()
        } else {
            format!("{:.1} digits", a.min_digits())
        };
        let noise: Vec<&str> = a
            .quantities
            .iter()
            .filter(|q| q.compared == 0)
            .map(|q| q.quantity)
            .collect();
        let digits = if noise.is_empty() {
            digits
        } else {
            format!(
                "{digits}; {} not compared: below its noise floor throughout",
                noise.join(", ")
            )
        };
        let _ = writeln!(
            s,
            "  vs {:<10}: max rel. diff {} ({digits}){}{}",
            a.with,
            fmt_rel(a.max_rel()),
            if a.same_times {
                ""
            } else {
                ", DIFFERENT interval times"
            },
            if a.same_star {
                ""
            } else {
                ", DIFFERENT tilt end"
            },
        );
    }
    if let Some(t) = r.computed.sim {
        let _ = writeln!(
            s,
            "  simulated 650 time: {:.1} min ({} instructions; thesis: about {:.0} min)",
            t.duration().as_secs_f64() / 60.0,
            t.instructions,
            THESIS_SECONDS_PER_TRAJECTORY / 60.0
        );
    }
    s.push('\n');
}

fn plain_rows(s: &mut String, r: &RunReport) {
    let _ = writeln!(
        s,
        "  {:>7} {:>13} {:>13} {:>13} {:>11} {:>14} {:>12} {:>12}",
        "T", "V", "Y", "X", "gamma", "E", "V_D", "V_G"
    );
    for row in &r.computed.trajectory.rows {
        let _ = writeln!(
            s,
            "  {:>6}{} {:>13} {:>13} {:>13} {:>11} {:>14} {:>12} {:>12}",
            row.t,
            if row.tilt_end { '*' } else { ' ' },
            fmt8(row.v),
            fmt8(row.y),
            fmt8(row.x),
            fmt8(row.gamma_deg),
            fmt8(row.e),
            fmt8(row.v_d),
            fmt8(row.v_g)
        );
    }
}

fn table_v_rows(s: &mut String, c: &CaseComparison, engine: Engine) {
    let _ = writeln!(
        s,
        "  {:>5}  {:<6} {:>14} {:>16} {:>9}  flag",
        "T",
        "",
        "Table V",
        engine.name(),
        "rel.diff"
    );
    let mut ts: Vec<f64> = c
        .quantities
        .iter()
        .flat_map(|q| q.points.iter().chain(&q.flagged).map(|p| p.t))
        .collect();
    ts.sort_by(f64::total_cmp);
    ts.dedup();
    for t in ts {
        let mut first = true;
        for q in &c.quantities {
            let Some(p) = q.points.iter().chain(&q.flagged).find(|p| p.t == t) else {
                continue;
            };
            let tcol = if first {
                let st = if c.star_golden == Some(t) { "*" } else { " " };
                format!("{t:>4}{st}")
            } else {
                String::new()
            };
            first = false;
            let _ = writeln!(
                s,
                "  {:>5}  {:<6} {:>14} {:>16} {:>9}  {}",
                tcol,
                q.quantity.name(),
                fmt8(p.golden),
                if p.model.is_nan() {
                    "-".into()
                } else {
                    fmt8(p.model)
                },
                fmt_rel(p.rel_err),
                p.flag.map(|f| f.name()).unwrap_or("")
            );
        }
    }
    let _ = writeln!(s, "  vs Table V (unflagged values):");
    for q in &c.quantities {
        let _ = writeln!(
            s,
            "    {:<6} {:<13} n = {:>2}  median {:>8}  max {:>8}",
            q.quantity.name(),
            format!("({})", unit(q.quantity)),
            q.points.len(),
            q.median.map_or("-".into(), fmt_rel),
            q.max.map_or("-".into(), fmt_rel),
        );
    }
    let _ = writeln!(
        s,
        "    tilt end: Table V {}, {} {}",
        star(c.star_golden),
        engine.name(),
        star(c.star_model)
    );
}

fn run_json(r: &RunReport) -> Value {
    let rows: Vec<Value> = r
        .computed
        .trajectory
        .rows
        .iter()
        .map(|row| {
            json!({"t": row.t, "v": row.v, "y": row.y, "x": row.x, "gamma": row.gamma_deg,
                   "e": row.e, "v_d": row.v_d, "v_g": row.v_g, "tilt_end": row.tilt_end})
        })
        .collect();
    let table_v = r.vs_table_v.as_ref().map(|c| {
        let qs: Vec<Value> = c
            .quantities
            .iter()
            .map(|q| {
                let pts: Vec<Value> = q
                    .points
                    .iter()
                    .chain(&q.flagged)
                    .map(|p| {
                        json!({"t": p.t, "table_v": p.golden,
                               "value": if p.model.is_nan() { Value::Null } else { json!(p.model) },
                               "rel_diff": if p.rel_err.is_finite() { json!(p.rel_err) } else { Value::Null },
                               "flag": p.flag.map(|f| f.name())})
                    })
                    .collect();
                json!({"quantity": q.quantity.name(), "n": q.points.len(),
                       "median": q.median, "max": q.max, "points": pts})
            })
            .collect();
        json!({"star_table_v": c.star_golden, "star": c.star_model, "quantities": qs})
    });
    json!({
        "inputs": r.inputs,
        "rows": rows,
        "outcome": format!("{:?}", r.computed.trajectory.outcome).to_lowercase(),
        "gamma_burnout": finite(r.computed.trajectory.gamma_burnout),
        "n_l_max": r.computed.trajectory.n_l_max,
        "sim": r.computed.sim.map(|t| json!({"instructions": t.instructions,
            "word_times": t.word_times, "seconds": t.duration().as_secs_f64()})),
        "vs_table_v": table_v,
        "agreements": r.agreements,
    })
}

/// A finite number as JSON, anything else as null.
fn finite(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// Per case and quantity, median and max relative error vs Table V, as a Markdown table.
pub fn table_v_markdown(runs: &[RunReport]) -> String {
    let mut s = String::from(
        "| case | quantity | n | median | max | max at T |\n|---|---|---|---|---|---|\n",
    );
    for r in runs {
        let Some(c) = &r.vs_table_v else { continue };
        for q in &c.quantities {
            let worst = q
                .points
                .iter()
                .max_by(|a, b| a.rel_err.total_cmp(&b.rel_err));
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} |",
                c.case,
                q.quantity,
                q.points.len(),
                q.median.map_or("-".into(), fmt_rel),
                q.max.map_or("-".into(), fmt_rel),
                worst.map_or("-".into(), |p| p.t.to_string())
            );
        }
    }
    s.push_str("\nTilt-end rows (Table V / computed): ");
    let stars: Vec<String> = runs
        .iter()
        .filter_map(|r| r.vs_table_v.as_ref())
        .map(|c| {
            format!(
                "{} {} / {}",
                c.case,
                star(c.star_golden),
                star(c.star_model)
            )
        })
        .collect();
    s.push_str(&stars.join(", "));
    s.push('\n');
    s
}

/// Per case, agreement of the runs with engine `with` as a Markdown table (max and median
/// relative difference per punched quantity, and the digits reached).
pub fn agreement_markdown(runs: &[RunReport], with: Engine) -> String {
    let mut s = String::from("| case | quantity | max rel. diff | at T | median | digits | identical |\n|---|---|---|---|---|---|---|\n");
    for r in runs {
        let Some(a) = r.agreement_with(with) else {
            continue;
        };
        let case = r.inputs.case.map(|c| c.to_string()).unwrap_or("-".into());
        for q in &a.quantities {
            let (at, dig) = if q.max_rel == 0.0 {
                ("-".to_string(), "all 8".to_string())
            } else {
                (q.max_at_t.to_string(), format!("{:.1}", digits(q.max_rel)))
            };
            let _ = writeln!(
                s,
                "| {case} | {} | {} | {at} | {} | {dig} | {}/{} |",
                q.quantity,
                fmt_rel(q.max_rel),
                fmt_rel(q.median_rel),
                q.identical,
                a.rows
            );
        }
    }
    s
}

/// The median over runs of a per-run number (for summaries).
pub fn median_of(xs: &[f64]) -> f64 {
    median(xs).unwrap_or(f64::NAN)
}

/// The marker lines of the harness-generated part of `docs/reproduction.md`.
pub const DOCS_BEGIN: &str = "<!-- harness:begin -->";
/// See [`DOCS_BEGIN`].
pub const DOCS_END: &str = "<!-- harness:end -->";

fn engine_report(engine: Engine) -> Result<Report, Error> {
    crate::run(&Options {
        engine,
        ..Options::default()
    })
}

/// The comparison section of `docs/reproduction.md` (between the markers), generated: native
/// f64 and native decimal vs Table V, the emulator vs Table V and vs both native engines, the
/// simulated 650 time. Deterministic (no host timings).
pub fn reproduction_section() -> Result<String, Error> {
    let mut s = String::new();
    s.push_str("## Comparison tables (generated by the harness)\n\n");
    s.push_str(
        "Generated by `HARNESS_UPDATE=1 cargo test -p harness --test docs` from the harness's own \
         runs; the test fails when this section is stale. Relative differences; Table V statistics \
         over the unflagged values only. Acceptance: vs Table V median ≤ 2e-4 and max ≤ 1e-3 per \
         case and quantity, every unflagged value ≤ 5e-5 (reconstructed model), tilt-end stars at \
         the same T; emulator vs native decimal ≤ 1e-6 for every punched value.\n\n",
    );
    s.push_str(PROGRAM_NOTES);
    let f64r = engine_report(Engine::NativeF64)?;
    s.push_str("### Native reference, f64, reconstructed model, vs Table V\n\n");
    s.push_str(&table_v_markdown(&f64r.runs));
    let dec = engine_report(Engine::Native)?;
    s.push_str("\n### Native reference, 8-digit decimal, vs Table V\n\n");
    s.push_str(&table_v_markdown(&dec.runs));
    s.push_str("\n### Native decimal vs native f64 (every interval)\n\n");
    s.push_str(&agreement_markdown(&dec.runs, Engine::NativeF64));
    s.push_str("\n### Emulator (programs/trajectory.mac on the 650)\n\n");
    match engine_report(Engine::Emulator) {
        Ok(emu) => {
            s.push_str("#### vs Table V\n\n");
            s.push_str(&table_v_markdown(&emu.runs));
            s.push_str("\n#### vs native decimal (every interval)\n\n");
            s.push_str(&agreement_markdown(&emu.runs, Engine::Native));
            s.push_str(DIGITS_NOTE);
            s.push_str("\n#### vs native f64 (every interval)\n\n");
            s.push_str(&agreement_markdown(&emu.runs, Engine::NativeF64));
            s.push_str("\n#### Simulated 650 time\n\n| case | instructions | word times | simulated time |\n|---|---|---|---|\n");
            for r in &emu.runs {
                if let (Some(c), Some(t)) = (r.inputs.case, r.computed.sim) {
                    let _ = writeln!(
                        s,
                        "| {c} | {} | {} | {:.1} min |",
                        t.instructions,
                        t.word_times,
                        t.duration().as_secs_f64() / 60.0
                    );
                }
            }
            s.push_str("\nThe thesis (Chapter 5): \"computing an average trajectory in about ten minutes\".\n");
        }
        Err(_) => {
            s.push_str(
                "Not available: the emulator engine failed in the build that generated this \
                 section (`ibm650 trajectory` prints the reason).\n",
            );
        }
    }
    Ok(s)
}

/// How the 650 program and the engines implement the model (part of the generated section).
const PROGRAM_NOTES: &str = "### The 650 program and the engines

- `programs/trajectory.mac` is the trajectory program in the project's MAC-like language (three-line
  notation for the squares, INTEGRATE for Gill's method), compiled by `mac`, assembled by `soap`
  and run with the runtime library on the emulated 650. It implements the reconstructed model
  (the rules above, the near-burnout rule included) with the constants held to 8 digits:
  π/2 = 1.5707963, 57.29578 deg/rad (1.5707963 × 57.29578 prints 89.999999 as Table V does;
  57.295779 would print 89.999998), c = 9652.215, the C_D0 slopes 1.2200091, −.29197009,
  −.014305272. γ comes from the program's own arctangent (SUBROUTINE GAMMA: reduction to
  |z| ≤ tan 15° and the series to z¹³), written when the library area (then 1400–1999) could not
  hold ATAN2 beside SQRT, SIN, COS, EXP and the card routines; it is kept as part of the model.
- Data deck (`programs/table_v.dck`): one card per trajectory, n_i, Tv, **Um in radians to 4
  digits** (0.3491, 0.4538, 0.3142, 0.2094), the drag constant K = 1.27E-5, the tilt step
  .03491 rad, the C_D0 table (0: the fitted curve) and the near-burnout fraction .85, then a
  blank card that stops the program. Um and DU/DT punched by hand in radians is the natural
  1961 origin of the 4-digit radian rule. The model is data: the as-printed model is the same
  program with Um and the tilt step in 8-digit radians, K = 1.2703405E-5, Table I (word 6 = 1)
  and no near-burnout rule (word 7 = .9).
- Punched cards: per interval T, V, Y, X, γ (at the interval start), E, V_D, V_G; after the starred
  interval a tilt-end card (−1, T, U, α); after the last interval a lift card (−3, the largest lift
  load factor of the tilt) and a burnout card (−2, T, V, Y, X, γ at burnout itself, E, number of
  intervals), or, if the vehicle came back below Y = 0 first, a ground card (−4, T, number of
  intervals).
- Engines: `native-f64` and `native` are the same model code, `reference::run` — the program
  written once, statement for statement — in f64 and in the 653's floating point
  (`reference::Decimal653`: the arithmetic core's FAD/FMP/FDV, the emulator's own routines, and
  the runtime library's SIN, COS and EXP written natively, `reference::library`; SQRT, correctly
  rounded in the library, as f64 rounded to 8 digits); `emulator` is the program itself.

";

/// Why the emulator and the native decimal engine agree to the last digit.
const DIGITS_NOTE: &str = "
Digits reached: the emulator and the native decimal model punch the same 8 digits for every
value of every case. They run the same program in the same arithmetic: the 653's FAD/FMP/FDV
(the arithmetic core's own operations) and the runtime library's own SIN, COS and EXP written
natively (`reference::library`, the routines' fixed-point steps; checked against the library on
the emulator for 300,000 arguments by `crates/harness/tests/library_port.rs`). The library is
not correctly rounded: for about one argument in a hundred its last digit differs from the
nearest 8-digit value (e.g. sin 1.0800941 = 0.88200215498: library 0.88200216), which is why
the native engine uses its routines and not f64 rounded to 8 digits; with the latter, case D
differed by one unit of the 8th digit from T = 96 on, and trajectories tilted to Um = 90° by up
to 14 units of γ where γ crosses zero.
";

/// `doc` with the text between the markers replaced by `section` (markers appended if absent).
pub fn splice_docs(doc: &str, section: &str) -> String {
    let body = format!("{DOCS_BEGIN}\n{section}{DOCS_END}\n");
    match (doc.find(DOCS_BEGIN), doc.find(DOCS_END)) {
        (Some(b), Some(e)) if e > b => {
            let rest = &doc[e + DOCS_END.len()..];
            let rest = rest.strip_prefix('\n').unwrap_or(rest);
            format!("{}{body}{rest}", &doc[..b])
        }
        _ => {
            let mut d = doc.to_string();
            if !d.ends_with('\n') {
                d.push('\n');
            }
            d.push('\n');
            d + &body
        }
    }
}
