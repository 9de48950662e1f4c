//! What to run: the case selection, the engine, the model variant and the output format.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use reference::{Case, Model};

/// Which Table V cases to run (ignored when a custom trajectory is given).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CaseSelection {
    /// Cases A, B, C and D.
    #[default]
    All,
    /// One case.
    One(Case),
}

impl CaseSelection {
    /// The selected cases in table order.
    pub fn cases(self) -> Vec<Case> {
        match self {
            CaseSelection::All => Case::ALL.to_vec(),
            CaseSelection::One(c) => vec![c],
        }
    }
}

impl FromStr for CaseSelection {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if s.eq_ignore_ascii_case("all") {
            return Ok(CaseSelection::All);
        }
        s.parse::<Case>()
            .map(CaseSelection::One)
            .map_err(|_| format!("unknown case {s:?} (expected A, B, C, D or all)"))
    }
}

impl fmt::Display for CaseSelection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CaseSelection::All => f.write_str("all"),
            CaseSelection::One(c) => write!(f, "{c}"),
        }
    }
}

/// Which computation produces the trajectory under test.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Engine {
    /// `programs/trajectory.mac` compiled, assembled and run on the emulated 650.
    #[default]
    Emulator,
    /// The native reference in 8-digit decimal arithmetic.
    Native,
    /// The native reference in host double precision.
    NativeF64,
}

impl Engine {
    /// Every engine, in the order `--help` lists them.
    pub const ALL: [Engine; 3] = [Engine::Emulator, Engine::Native, Engine::NativeF64];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Emulator => "emulator",
            Engine::Native => "native",
            Engine::NativeF64 => "native-f64",
        }
    }

    /// What the name means, for report headings.
    pub fn description(self) -> &'static str {
        match self {
            Engine::Emulator => "trajectory.mac on the emulated IBM 650",
            Engine::Native => "native reference, 8-digit decimal",
            Engine::NativeF64 => "native reference, f64",
        }
    }
}

impl fmt::Display for Engine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Engine {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "emulator" => Ok(Engine::Emulator),
            "native" | "native-decimal" => Ok(Engine::Native),
            "native-f64" => Ok(Engine::NativeF64),
            _ => Err(format!(
                "unknown engine {s:?} (expected emulator, native or native-f64)"
            )),
        }
    }
}

/// How [`crate::Report::render`] writes the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Format {
    /// A Table V-like text report with the comparisons.
    #[default]
    Table,
    /// One CSV row per interval (`case,n_i,tv,um,t,v,y,x,gamma,e,v_d,v_g,tilt_end`).
    Csv,
    /// The whole report as JSON.
    Json,
}

impl Format {
    /// Every format, in the order `--help` lists them.
    pub const ALL: [Format; 3] = [Format::Table, Format::Csv, Format::Json];
}

impl FromStr for Format {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "table" => Ok(Format::Table),
            "csv" => Ok(Format::Csv),
            "json" => Ok(Format::Json),
            _ => Err(format!(
                "unknown format {s:?} (expected table, csv or json)"
            )),
        }
    }
}

impl Format {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Format::Table => "table",
            Format::Csv => "csv",
            Format::Json => "json",
        }
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Everything `ibm650 trajectory` can be asked.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Options {
    /// Table V cases to run (when `custom` is `None`).
    pub case: CaseSelection,
    /// A custom trajectory (n_i, Tv in s, Um in degrees) instead of the Table V cases.
    pub custom: Option<(f64, f64, f64)>,
    /// The engine under test.
    pub engine: Engine,
    /// The model variant.
    pub model: Model,
    /// The output format.
    pub format: Format,
    /// Keep the punched card deck (emulator) or the equivalent cards (native) in this file.
    pub punch: Option<PathBuf>,
    /// Trace / breakpoints / watchpoints for the emulator's runs (`--trace`, `--break`, …).
    pub inspect: Option<Inspected>,
    /// Stop the emulator engine after this much wall-clock time (`--timeout`).
    pub timeout: Option<std::time::Duration>,
}

/// An inspector (crates/inspect) shared with the caller, who flushes its trace and reads what
/// stopped the run. Two options are equal when they share the same inspector.
#[derive(Clone, Debug)]
pub struct Inspected(pub std::sync::Arc<std::sync::Mutex<inspect::Inspector>>);

impl PartialEq for Inspected {
    fn eq(&self, other: &Self) -> bool {
        std::sync::Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Options {
    /// Set the custom trajectory from the three CLI options, which go together: all three
    /// given → `custom`; none → Table V cases; some → an error naming the missing ones.
    pub fn with_custom(
        mut self,
        n_i: Option<f64>,
        tv: Option<f64>,
        um_deg: Option<f64>,
    ) -> Result<Options, String> {
        match (n_i, tv, um_deg) {
            (Some(n), Some(t), Some(u)) => {
                self.custom = Some((n, t, u));
                Ok(self)
            }
            (None, None, None) => Ok(self),
            _ => {
                let missing: Vec<&str> = [("--ni", n_i), ("--tv", tv), ("--um", um_deg)]
                    .iter()
                    .filter(|(_, v)| v.is_none())
                    .map(|(n, _)| *n)
                    .collect();
                Err(format!(
                    "--ni, --tv and --um go together (missing: {})",
                    missing.join(", ")
                ))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse() {
        assert_eq!("all".parse::<CaseSelection>(), Ok(CaseSelection::All));
        assert_eq!(
            "c".parse::<CaseSelection>(),
            Ok(CaseSelection::One(Case::C))
        );
        assert!("E".parse::<CaseSelection>().is_err());
        for e in [Engine::Emulator, Engine::Native, Engine::NativeF64] {
            assert_eq!(e.name().parse::<Engine>(), Ok(e));
        }
        for f in [Format::Table, Format::Csv, Format::Json] {
            assert_eq!(f.to_string().parse::<Format>(), Ok(f));
        }
        assert!("xml".parse::<Format>().is_err());
        assert_eq!(CaseSelection::All.cases().len(), 4);
    }

    #[test]
    fn custom_options_go_together() {
        let o = Options::default().with_custom(Some(2.0), Some(8.0), Some(30.0));
        assert_eq!(o.unwrap().custom, Some((2.0, 8.0, 30.0)));
        assert_eq!(
            Options::default()
                .with_custom(None, None, None)
                .unwrap()
                .custom,
            None
        );
        let e = Options::default()
            .with_custom(Some(2.0), None, None)
            .unwrap_err();
        assert_eq!(e, "--ni, --tv and --um go together (missing: --tv, --um)");
    }
}
