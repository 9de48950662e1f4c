//! Options, output formats, the --punch deck and errors.

use harness::{CaseSelection, Engine, Error, Format, Options};
use reference::{Case, Model};

fn native(case: CaseSelection) -> Options {
    Options {
        case,
        engine: Engine::NativeF64,
        ..Options::default()
    }
}

#[test]
fn csv_has_one_row_per_interval() {
    let r = harness::run(&native(CaseSelection::One(Case::A))).unwrap();
    let csv = r.render(Format::Csv);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "case,n_i,tv,um,t,v,y,x,gamma,e,v_d,v_g,tilt_end");
    assert_eq!(lines.len() - 1, r.runs[0].computed.trajectory.rows.len());
    assert!(lines[1].starts_with("A,3,1,20,1,"), "{}", lines[1]);
    let star: Vec<&&str> = lines.iter().filter(|l| l.ends_with(",1")).collect();
    assert_eq!(star.len(), 1);
    assert!(star[0].starts_with("A,3,1,20,17,"));
    // plain decimal numbers: no exponents anywhere
    assert!(
        !csv.lines().skip(1).any(|l| l.contains('e')),
        "exponent in the CSV"
    );
    for l in &lines[1..] {
        assert_eq!(l.split(',').count(), 13);
        for f in l.split(',').skip(1) {
            assert!(f.parse::<f64>().is_ok(), "{f}");
        }
    }
}

#[test]
fn custom_trajectory_has_an_empty_case() {
    let o = Options {
        custom: Some((2.0, 8.0, 30.0)),
        engine: Engine::NativeF64,
        ..Options::default()
    };
    let r = harness::run(&o).unwrap();
    assert_eq!(r.runs.len(), 1);
    assert!(r.runs[0].vs_table_v.is_none());
    let csv = r.render(Format::Csv);
    assert!(csv.lines().nth(1).unwrap().starts_with(",2,8,30,"));
    let table = r.render(Format::Table);
    assert!(table.contains("Custom trajectory"), "{table}");
    let last = r.runs[0].computed.trajectory.rows.last().unwrap();
    assert_eq!(last.t, 135.0);
}

#[test]
fn json_is_valid_and_complete() {
    let r = harness::run(&native(CaseSelection::All)).unwrap();
    let v: serde_json::Value = serde_json::from_str(&r.render(Format::Json)).unwrap();
    assert_eq!(v["engine"], "native-f64");
    assert_eq!(v["model"], "reconstructed");
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 4);
    assert_eq!(runs[2]["inputs"]["case"], "C");
    assert_eq!(runs[2]["vs_table_v"]["star"], 31.0);
    assert!(runs[0]["rows"].as_array().unwrap().len() > 30);
    assert_eq!(runs[0]["agreements"][0]["with"], "native");
}

#[test]
fn table_report_has_every_case_and_the_stars() {
    let r = harness::run(&native(CaseSelection::All)).unwrap();
    let t = r.render(Format::Table);
    for (c, star) in [("A", "17*"), ("B", "18*"), ("C", "31*"), ("D", "8*")] {
        assert!(t.contains(&format!("Case {c}")), "{c}");
        assert!(
            t.contains(&format!("tilt ends at T = {star}")),
            "{c} {star}"
        );
    }
    assert!(t.contains("vs Table V: every case and quantity within median 2e-4 / max 1e-3: yes"));
}

#[test]
fn punch_writes_the_program_s_card_format() {
    let dir = std::env::temp_dir().join(format!("harness-punch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("a.dck");
    let mut o = native(CaseSelection::One(Case::D));
    o.punch = Some(path.clone());
    let r = harness::run(&o).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let deck = cards::Deck::parse(text.as_bytes()).unwrap();
    let t = harness::deck::parse_punched(&deck).unwrap();
    assert_eq!(t.len(), 1);
    let rows = &r.runs[0].computed.trajectory.rows;
    assert_eq!(t[0].intervals.len(), rows.len());
    // the cards hold 8 digits
    let v = t[0].intervals[3].values;
    assert_eq!(v[0], rows[3].t);
    assert!(((v[1] - rows[3].v) / rows[3].v).abs() < 5.1e-8);
    assert!(t[0].intervals.iter().filter(|c| c.tilt_end).count() == 1);
    assert_eq!(t[0].burnout[0], 135.0);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn as_printed_model_runs_natively_and_misses_table_v() {
    let mut o = native(CaseSelection::One(Case::A));
    o.model = Model::AsPrinted;
    let r = harness::run(&o).unwrap();
    let c = r.runs[0].vs_table_v.as_ref().unwrap();
    assert!(!harness::report::meets_table_v(c));
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let o = Options {
        custom: Some((0.0, 1.0, 20.0)),
        engine: Engine::NativeF64,
        ..Options::default()
    };
    let e = harness::run(&o).unwrap_err();
    assert!(matches!(e, Error::Params(_)), "{e}");
    assert!(e.to_string().contains("n_i"), "{e}");
    let o = Options {
        custom: Some((2.0, f64::NAN, 20.0)),
        engine: Engine::Native,
        ..Options::default()
    };
    assert!(harness::run(&o).is_err());
}

#[cfg(feature = "emulator")]
#[test]
fn emulator_runs_the_as_printed_model_as_the_native_decimal_does() {
    // the model is data on the card (K, the tilt step, the C_D0 table)
    let o = Options {
        model: Model::AsPrinted,
        case: CaseSelection::One(Case::A),
        ..Options::default()
    };
    let r = harness::run(&o).unwrap();
    let a = r.runs[0].agreement_with(Engine::Native).unwrap();
    assert!(a.same_times && a.max_rel() <= 1e-6, "{a:?}");
    assert!(!harness::report::meets_table_v(
        r.runs[0].vs_table_v.as_ref().unwrap()
    ));
}

#[cfg(feature = "emulator")]
#[test]
fn the_main_command_reports_the_simulated_time() {
    // `ibm650 trajectory` with no arguments: 4 cases on the emulator and both native engines
    // (its speed is measured by the benchmark, not asserted here)
    let r = harness::run(&Options::default()).unwrap();
    let text = r.render(Format::Table);
    assert!(text.contains("simulated 650 time"));
}

#[test]
fn punch_to_a_bad_path_is_refused_before_the_run() {
    let mut o = native(CaseSelection::One(Case::A));
    // below a regular file, and in a folder that does not exist (never created)
    let file = std::env::temp_dir().join(format!("harness-report-{}", std::process::id()));
    std::fs::write(&file, "not a folder").unwrap();
    o.punch = Some(file.join("y.dck"));
    let e = harness::run(&o).unwrap_err();
    assert!(
        matches!(e, Error::Output(outputs::Error::NotAFile { .. })),
        "{e}"
    );
    let missing = std::env::temp_dir().join(format!("harness-nodir-{}", std::process::id()));
    o.punch = Some(missing.join("sub").join("y.dck"));
    let e = harness::run(&o).unwrap_err();
    assert!(
        matches!(&e, Error::Output(outputs::Error::MissingFolder { folder, .. }) if *folder == missing),
        "{e}"
    );
    assert!(!missing.exists());
    let _ = std::fs::remove_file(&file);
}

#[cfg(feature = "emulator")]
#[test]
fn a_vehicle_that_cannot_lift_off_is_refused_before_the_emulator_runs() {
    // n_i = 0.2 used to run until the density's exponent passed EXP's range (a library domain
    // error); now n_i <= 1 is refused up front on every engine
    let o = Options {
        custom: Some((0.2, 1.0, 20.0)),
        ..Options::default()
    };
    let e = harness::run(&o).unwrap_err();
    assert!(matches!(e, Error::Params(_)), "{e}");
    assert!(
        e.to_string().contains("thrust must exceed the weight"),
        "{e}"
    );
}
