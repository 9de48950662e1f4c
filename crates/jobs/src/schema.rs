//! The job file schema (TOML), as serde types.
//!
//! Values are checked while they are read (drum size, option names, wirings, words, addresses,
//! stop kinds), so a bad value is reported by `toml` with the line and column of the value. File
//! names keep their span ([`toml::Spanned`]) so a missing file can be reported at the line that
//! names it. The meaning of every key is documented in `docs/jobs.md`.

use biquinary::Word;
use cards::Wiring;
use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::fmt;
use toml::Spanned;

/// A path as written in the job file, with its place in the file.
pub type PathText = Spanned<String>;

/// The whole job file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JobFile {
    /// The machine to build.
    #[serde(default)]
    pub machine: MachineSection,
    /// Where `kit:` paths point.
    #[serde(default)]
    pub paths: PathsSection,
    /// The steps, in order.
    #[serde(default, rename = "step")]
    pub steps: Vec<Spanned<Step>>,
}

/// `[machine]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MachineSection {
    /// Drum size in words.
    #[serde(default)]
    pub drum: DrumSize,
    /// Optional units.
    #[serde(default)]
    pub options: Vec<MachineOption>,
    /// The mnemonics of the console's messages (display only).
    #[serde(default)]
    pub mnemonics: MnemonicsName,
}

impl Default for MachineSection {
    fn default() -> Self {
        MachineSection {
            drum: DrumSize(2000),
            options: Vec::new(),
            mnemonics: MnemonicsName::default(),
        }
    }
}

/// `mnemonics = "simh" | "soap"` (SIMH `SET CPU SOAPMNE`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MnemonicsName {
    /// The Manual of Operation's (SIMH's default): `RD`, `STOP`, `BRNZU`.
    #[default]
    Simh,
    /// SOAP's: `RD1`, `HLT`, `NZU`.
    Soap,
}

/// `[paths]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathsSection {
    /// The kit's `decks` folder, relative to the job file (used when `$IBM650_KIT` is not set).
    pub kit: Option<PathText>,
}

/// One `[[step]]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// Name shown in the report.
    pub name: Option<String>,
    /// A card-deck operation (a step with `deck` does nothing else).
    pub deck: Option<Spanned<DeckOp>>,
    /// Units to detach before anything else in this step.
    #[serde(default)]
    pub detach: Vec<Unit>,
    /// Mount a reel on a 727 tape unit (652).
    pub tape: Option<TapeSpec>,
    /// Attach a disk file to a 355 RAMAC unit (652 + 653).
    pub ramac: Option<RamacSpec>,
    /// Attach decks to the reader and/or set its wiring.
    pub reader: Option<ReaderSpec>,
    /// Attach a new punch file and/or set the punch's wiring and print flag.
    pub punch: Option<PunchSpec>,
    /// Attach a new (empty) printer file; it stays attached for later steps.
    pub printer: Option<PathText>,
    /// The console storage-entry switches (address 8000).
    pub storage_entry: Option<WordValue>,
    /// Programmed-stop switch: true = STOP (default), false = RUN.
    pub programmed_stop: Option<bool>,
    /// Overflow switch: true = STOP, false = SENSE (default).
    pub overflow_stop: Option<bool>,
    /// Distributor before the start.
    pub distributor: Option<WordValue>,
    /// Upper accumulator before the start.
    pub upper: Option<WordValue>,
    /// Lower accumulator before the start.
    pub lower: Option<WordValue>,
    /// Set the address register and press PROGRAM START.
    pub start: Option<Address>,
    /// Press PROGRAM START without setting the address register (`go = true`).
    #[serde(default)]
    pub go: bool,
    /// What the step must end with.
    pub expect: Option<Spanned<Expect>>,
}

/// `reader = { decks = [...], wiring = "..." }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReaderSpec {
    /// Decks joined in order into the hopper (replacing what is there). Absent = keep the hopper.
    pub decks: Option<Vec<PathText>>,
    /// The reader's wiring (absent = unchanged; initially 8word).
    pub wiring: Option<WiringName>,
}

/// `punch = { file = "...", wiring = "...", print = true }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PunchSpec {
    /// A new, empty punch file (absent = keep the attached one).
    pub file: Option<PathText>,
    /// The punch's wiring (absent = unchanged; initially 8word).
    pub wiring: Option<WiringName>,
    /// List each punched card's print line on the printer file (absent = unchanged; initially
    /// false).
    pub print: Option<bool>,
    /// Also show each punched card's print line on the console (SIMH `set cdp1 echo`; absent =
    /// unchanged; initially false).
    pub echo: Option<bool>,
}

/// `tape = { unit = N, file = "...", new = true, protect = true }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TapeSpec {
    /// The unit, 0–5 (`MT0`–`MT5`).
    pub unit: TapeUnitNumber,
    /// The `.tap` image (created empty when missing).
    pub file: PathText,
    /// Start a new, empty tape (the file is emptied: SIMH `att -n`).
    #[serde(default)]
    pub new: bool,
    /// Mount without the write ring: writes set the write-protect indicator (SIMH
    /// `set mtN locked`).
    #[serde(default)]
    pub protect: bool,
}

/// `ramac = { unit = N, file = "..." }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RamacSpec {
    /// The unit, 0–3 (`DSK0`–`DSK3`).
    pub unit: RamacUnitNumber,
    /// The disk file (created empty when missing, filled with blank disks at first use).
    pub file: PathText,
}

/// A tape unit number 0–5.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TapeUnitNumber(pub u8);

impl<'de> Deserialize<'de> for TapeUnitNumber {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let n = i64::deserialize(d)?;
        if (0..=5).contains(&n) {
            Ok(TapeUnitNumber(n as u8))
        } else {
            Err(de::Error::custom(format!(
                "tape unit {n}: the 652 has tape units 0 to 5 (MT0-MT5)"
            )))
        }
    }
}

/// A RAMAC unit number 0–3.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RamacUnitNumber(pub u8);

impl<'de> Deserialize<'de> for RamacUnitNumber {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let n = i64::deserialize(d)?;
        if (0..=3).contains(&n) {
            Ok(RamacUnitNumber(n as u8))
        } else {
            Err(de::Error::custom(format!(
                "RAMAC unit {n}: the 652 has RAMAC units 0 to 3 (DSK0-DSK3)"
            )))
        }
    }
}

/// A card-deck operation (MACHINE.md §5.6), or deleting files.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeckOp {
    /// `join = [a, b, ...]`, `into = "c"`.
    pub join: Option<Vec<PathText>>,
    /// `print = "f"`: list the deck on the 407 printer file and the console (`carddeck print`).
    pub print: Option<PathText>,
    /// `delete = ["f", ...]`: delete files an earlier step of the job wrote (SIMH `del`).
    pub delete: Option<Vec<PathText>>,
    /// `split = "src"` with `count`, `last` or `by`, `into = ["first", "second"]`.
    pub split: Option<PathText>,
    /// Split after `count` cards; negative: the last |count| cards go to the second file.
    pub count: Option<i64>,
    /// The last `last` cards go to the second file (same as `count = -last`).
    pub last: Option<u64>,
    /// Split by kind of card.
    pub by: Option<SplitBy>,
    /// The output file(s): one for `join`, two for `split`.
    pub into: Option<Spanned<IntoFiles>>,
}

/// `into = "file"` or `into = ["first", "second"]`.
#[derive(Debug)]
pub enum IntoFiles {
    /// One file.
    One(String),
    /// Several files.
    Many(Vec<PathText>),
}

impl<'de> Deserialize<'de> for IntoFiles {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(IntoVisitor)
    }
}

struct IntoVisitor;

impl<'de> Visitor<'de> for IntoVisitor {
    type Value = IntoFiles;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a file name or an array of file names")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<IntoFiles, E> {
        Ok(IntoFiles::One(v.to_string()))
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<IntoFiles, A::Error> {
        let mut v = Vec::new();
        while let Some(p) = seq.next_element::<PathText>()? {
            v.push(p);
        }
        Ok(IntoFiles::Many(v))
    }
}

/// Split by kind of card.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SplitBy {
    /// 5-words-per-card load cards go to the second file.
    #[serde(rename = "5cd")]
    FiveCd,
    /// Availability (PAT) cards go to the second file.
    Pat,
}

/// Units that can be detached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    /// The 533 read feed (the hopper is emptied).
    Reader,
    /// The 533 punch (the file is closed).
    Punch,
    /// The 407 printer file.
    Printer,
    /// Every tape unit (`det mt0` … `det mt5`).
    Tape,
    /// Every RAMAC unit (`det dsk0` … `det dsk3`).
    Ramac,
    /// Everything (`det all`): reader, punch, printer, tapes, RAMAC units.
    All,
}

/// `expect = { ... }`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    /// The kind of stop.
    pub stop: Option<StopName>,
    /// The address in the stop message (the instruction's address, IC).
    pub address: Option<Address>,
    /// The address register after the stop.
    pub ar: Option<Address>,
    /// Upper accumulator.
    pub upper: Option<WordValue>,
    /// Lower accumulator.
    pub lower: Option<WordValue>,
    /// Distributor.
    pub dist: Option<WordValue>,
    /// The program register's op-code part after the stop (SIMH `PROP`), two digits.
    pub prop: Option<OpCode>,
    /// Instructions executed in the step.
    pub instructions: Option<u64>,
    /// Word times of the step.
    pub word_times: Option<u64>,
}

/// Drum size: 1000, 2000 or 4000 words.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DrumSize(pub u16);

impl Default for DrumSize {
    fn default() -> Self {
        DrumSize(2000)
    }
}

impl<'de> Deserialize<'de> for DrumSize {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let n = i64::deserialize(d)?;
        match n {
            1000 | 2000 | 4000 => Ok(DrumSize(n as u16)),
            _ => Err(de::Error::custom(format!(
                "drum = {n}: the drum holds 1000, 2000 or 4000 words"
            ))),
        }
    }
}

/// An optional unit of the machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineOption {
    /// The 653 storage unit: immediate-access storage, index registers, floating point.
    StorageUnit,
    /// Table lookup on equal (op 63).
    TableLookupEqual,
    /// The 652 control unit: tape units MT0–MT5, RAMAC units DSK0–DSK3 (with the 653).
    ControlUnit,
    /// Every RAMAC op on arm 0 (SIMH `SET CPU 1DSKARM`).
    OneDiskArm,
}

impl<'de> Deserialize<'de> for MachineOption {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        match s.to_ascii_lowercase().as_str() {
            "653" => Ok(MachineOption::StorageUnit),
            "tle" => Ok(MachineOption::TableLookupEqual),
            "652" => Ok(MachineOption::ControlUnit),
            "1dskarm" => Ok(MachineOption::OneDiskArm),
            _ => Err(de::Error::custom(format!(
                "unknown option \"{}\" (known: \"652\", \"653\", \"tle\", \"1dskarm\")",
                diag::shown(&s)
            ))),
        }
    }
}

/// A wiring name (`8word`, `soap`, ...), checked when read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WiringName(pub Wiring);

impl<'de> Deserialize<'de> for WiringName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse::<Wiring>().map(WiringName).map_err(|_| {
            de::Error::custom(format!(
                "unknown wiring \"{}\" (known: 8word, soap, soapa, supersoap, is, it, fortransit, ra, fds)", diag::shown(&s)
            ))
        })
    }
}

/// The stop kinds a job can expect.
pub const STOP_NAMES: &[&str] = &[
    "programmed",
    "hopper-empty",
    "address-error",
    "overflow",
    "validity",
    "limit",
    "card-limit",
    "timeout",
    "halt",
    "unknown-opcode",
    "execution-error",
    "io-error",
];

/// A stop kind, checked against [`STOP_NAMES`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StopName(pub String);

impl<'de> Deserialize<'de> for StopName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        if STOP_NAMES.contains(&s.as_str()) {
            Ok(StopName(s))
        } else {
            Err(de::Error::custom(format!(
                "unknown stop kind \"{}\" (known: {})",
                diag::shown(&s),
                STOP_NAMES.join(", ")
            )))
        }
    }
}

/// A 4-digit address, written as an integer (`1000`) or a string (`"0000"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Address(pub u16);

impl<'de> Deserialize<'de> for Address {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Digits {
            what: "address",
            width: 4,
        })
        .map(|v| Address(v as u16))
    }
}

/// A number of up to `width` decimal digits, written as an integer or a string of digits.
struct Digits {
    what: &'static str,
    width: u32,
}

impl Digits {
    fn max(&self) -> i64 {
        10i64.pow(self.width) - 1
    }

    fn range(&self) -> String {
        format!("{:0w$}..{}", 0, self.max(), w = self.width as usize)
    }
}

impl Visitor<'_> for Digits {
    type Value = u64;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "{} {} (integer or string of digits)",
            self.what,
            self.range()
        )
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<u64, E> {
        if (0..=self.max()).contains(&v) {
            Ok(v as u64)
        } else {
            Err(E::custom(format!(
                "{} {v} is not in {}",
                self.what,
                self.range()
            )))
        }
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<u64, E> {
        self.visit_i64(v.min(i64::MAX as u64) as i64)
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<u64, E> {
        let t = v.trim();
        if t.is_empty() || t.len() > self.width as usize || !t.bytes().all(|b| b.is_ascii_digit()) {
            return Err(E::custom(format!(
                "{} \"{}\" is not 1 to {} digits ({})",
                self.what,
                diag::shown(v),
                self.width,
                self.range()
            )));
        }
        t.parse().map_err(E::custom)
    }
}

/// A two-digit operation code (`"70"`, or an integer 0..99).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OpCode(pub u8);

impl<'de> Deserialize<'de> for OpCode {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Digits {
            what: "operation code",
            width: 2,
        })
        .map(|v| OpCode(v as u8))
    }
}

/// A word, written as a string (`"7019519999"`, `"-0000000001"`, `"70 1951 9999"`, `"-0"`) or a
/// small integer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WordValue(pub Word);

impl<'de> Deserialize<'de> for WordValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(WordVisitor)
    }
}

struct WordVisitor;

impl Visitor<'_> for WordVisitor {
    type Value = WordValue;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a word: up to 10 digits with an optional sign, as a string")
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<WordValue, E> {
        Word::from_i64(v)
            .map(WordValue)
            .ok_or_else(|| E::custom(format!("{v} does not fit in a 10-digit word")))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<WordValue, E> {
        Word::from_magnitude(false, v)
            .map(WordValue)
            .ok_or_else(|| E::custom(format!("{v} does not fit in a 10-digit word")))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<WordValue, E> {
        parse_word(v).map(WordValue).map_err(E::custom)
    }
}

/// Parse a console word: an optional sign, up to 10 digits (blanks and `_` between digit groups
/// allowed), or the SIMH form with a trailing sign.
pub fn parse_word(text: &str) -> Result<Word, String> {
    let compact: String = text
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '_')
        .collect();
    compact.parse::<Word>().map_err(|_| {
        format!("\"{}\" is not a word (up to 10 digits with an optional sign, e.g. \"7019519999\" or \"-0000000001\")", diag::shown(text))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Location;
    use std::path::Path;

    fn parse(text: &str) -> Result<JobFile, toml::de::Error> {
        toml::from_str(text)
    }

    const TEXT: &str = r#"
[machine]
drum = 2000
options = ["653"]
[[step]]
name = "load SOAP II"
reader = { decks = ["soapII.dck"], wiring = "8word" }
storage_entry = "7019519999"
start = 8000
[[step]]
name = "assemble"
reader = { decks = ["src.txt"], wiring = "soap" }
punch = { file = "deck_out.dck", wiring = "soap", print = true }
printer = "print.txt"
start = 1000
expect = { stop = "hopper-empty", ar = "1951" }
[[step]]
deck = { split = "deck_out.dck", last = 10, into = ["body.dck", "res.dck"] }
"#;

    #[test]
    fn minimal_schema_from_the_issue() {
        let j = parse(TEXT).unwrap();
        assert_eq!(j.machine.drum, DrumSize(2000));
        assert_eq!(j.machine.options, vec![MachineOption::StorageUnit]);
        assert_eq!(j.steps.len(), 3);
        let third = Location::at_offset(Path::new("j"), TEXT, j.steps[2].span().start);
        assert_eq!(third.line, 17, "{third}");
        let steps: Vec<&Step> = j.steps.iter().map(|s| s.get_ref()).collect();
        assert_eq!(steps[0].start, Some(Address(8000)));
        assert_eq!(steps[0].storage_entry.unwrap().0.to_string(), "7019519999+");
        let e = steps[1].expect.as_ref().unwrap().get_ref();
        assert_eq!(e.ar, Some(Address(1951)));
        assert_eq!(e.stop.as_ref().unwrap().0, "hopper-empty");
        assert_eq!(steps[2].deck.as_ref().unwrap().get_ref().last, Some(10));
    }

    #[test]
    fn echo_print_and_delete_fields() {
        let j = parse(
            r#"
[[step]]
punch = { file = "d.dck", echo = true }
[[step]]
deck = { print = "src.txt" }
[[step]]
deck = { delete = ["a.dck", "b.dck"] }
"#,
        )
        .unwrap();
        let steps: Vec<&Step> = j.steps.iter().map(|s| s.get_ref()).collect();
        assert_eq!(steps[0].punch.as_ref().unwrap().echo, Some(true));
        let print = steps[1].deck.as_ref().unwrap().get_ref();
        assert_eq!(print.print.as_ref().unwrap().get_ref(), "src.txt");
        assert!(print.into.is_none());
        let delete = steps[2].deck.as_ref().unwrap().get_ref();
        assert_eq!(delete.delete.as_ref().unwrap().len(), 2);
        let e = parse("[[step]]\nstart = 1\nexpect = { prop = \"7\" }\n").unwrap();
        let p = e.steps[0].get_ref().expect.as_ref().unwrap().get_ref().prop;
        assert_eq!(p, Some(OpCode(7)));
        let e = parse("[[step]]\nexpect = { prop = \"700\" }\n").unwrap_err();
        assert!(e.message().contains("00..99"), "{e}");
        let e = parse("[[step]]\npunch = { echo = \"yes\" }\n").unwrap_err();
        assert!(e.message().contains("bool"), "{e}");
    }

    #[test]
    fn bad_values_are_reported_at_their_line() {
        let e = parse("[[step]]\nreader = { wiring = \"9word\" }\n").unwrap_err();
        assert!(e.message().contains("unknown wiring"), "{e}");
        let span = e.span().unwrap();
        assert!(span.start > 8, "{span:?}");
        let e = parse("[machine]\ndrum = 3000\n").unwrap_err();
        assert!(e.message().contains("1000, 2000 or 4000"));
        let e = parse("[[step]]\nstrat = 1000\n").unwrap_err();
        assert!(e.message().contains("strat"), "{e}");
        let e = parse("[[step]]\nstart = 10000\n").unwrap_err();
        assert!(e.message().contains("0000..9999"), "{e}");
        let e = parse("[[step]]\nupper = \"12x\"\n").unwrap_err();
        assert!(e.message().contains("not a word"), "{e}");
        let e = parse("[[step]]\nexpect = { stop = \"crash\" }\n").unwrap_err();
        assert!(e.message().contains("unknown stop kind"), "{e}");
    }

    #[test]
    fn words() {
        assert_eq!(
            parse_word("70 1951 9999").unwrap().to_string(),
            "7019519999+"
        );
        assert_eq!(parse_word("-0").unwrap(), Word::MINUS_ZERO);
        assert_eq!(
            parse_word("-01 0000 9999").unwrap().to_string(),
            "0100009999-"
        );
        assert!(parse_word("123456789012").is_err());
    }
}
