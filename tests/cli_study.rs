//! `ibm650 study` as a user runs it: a grid file holding Table V's four cases, on the emulator;
//! the burnout table's Table V points equal what `ibm650 trajectory --case X` prints; the files
//! written; grid errors (the speed is measured by `cargo bench`, never asserted).

mod common;

use std::process::Command;

fn ibm650() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ibm650"))
}

#[test]
fn table_v_points_of_the_burnout_table_equal_ibm650_trajectory() {
    let s = common::Scratch::new("study");
    // n_i x Tv x Um holds the four cases: A 3/1/20, B 2.5/1/26, C 1.5/16/18, D 2/1/12
    let grid = s.write(
        "grid.toml",
        "n_i = [1.5, 2.0, 2.5, 3.0]\ntv = [1, 16]\num = [12, 18, 20, 26]\n",
    );
    let out_dir = s.join("out");
    let o = ibm650()
        .arg("study")
        .arg("--grid")
        .arg(&grid)
        .arg("--out")
        .arg(&out_dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("32 trajectories"), "{stderr}");
    let files = s.files_in("out");
    for f in [
        "burnout.csv",
        "burnout.json",
        "index.html",
        "fig05.svg",
        "fig31.svg",
    ] {
        assert!(files.iter().any(|x| x == f), "{f} missing: {files:?}");
    }
    assert!(!files.iter().any(|x| x.ends_with(".tmp")), "{files:?}");
    let table = std::fs::read_to_string(out_dir.join("burnout.csv")).unwrap();
    let mut rd = csv::Reader::from_reader(table.as_bytes());
    let header = rd.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = rd.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 32);
    for (case, n_i, tv, um) in [
        ("A", "3", "1", "20"),
        ("B", "2.5", "1", "26"),
        ("C", "1.5", "16", "18"),
        ("D", "2", "1", "12"),
    ] {
        let row = rows
            .iter()
            .find(|r| r[col("n_i")] == *n_i && r[col("tv_s")] == *tv && r[col("um_deg")] == *um)
            .unwrap_or_else(|| panic!("case {case} not in the table"));
        assert_eq!(&row[col("end")], "burnout");
        let o = ibm650()
            .args(["trajectory", "--case", case, "--format", "csv"])
            .output()
            .unwrap();
        assert!(o.status.success());
        let text = String::from_utf8(o.stdout).unwrap();
        let last: Vec<&str> = text.lines().last().unwrap().split(',').collect();
        let star: Vec<&str> = text
            .lines()
            .map(|l| l.split(',').collect::<Vec<_>>())
            .find(|l| l[12] == "1")
            .map(|l| l[4])
            .into_iter()
            .collect();
        let f = |s: &str| s.parse::<f64>().unwrap();
        for (name, k) in [
            ("v_b_ft_s", 5),
            ("y_b_ft", 6),
            ("x_b_ft", 7),
            ("gamma_b_deg", 8),
            ("e_b_ft2_s2", 9),
            ("v_d_ft_s", 10),
            ("v_g_ft_s", 11),
        ] {
            assert_eq!(f(&row[col(name)]), f(last[k]), "case {case} {name}");
        }
        assert_eq!(f(&row[col("tilt_end_t_s")]), f(star[0]), "case {case} star");
        let digits = f(&row[col("digits_native")]);
        // every punched value identical to the native engine's (harness tests/study.rs)
        assert_eq!(digits, 8.0, "case {case}: {digits} digits");
    }
    let html = std::fs::read_to_string(out_dir.join("index.html")).unwrap();
    assert_eq!(html.matches("<figure").count(), 27);
    assert!(html.contains("fig27.svg") && html.contains("<table>"));
}

#[test]
fn a_bad_grid_is_a_usage_error_naming_the_file() {
    let s = common::Scratch::new("study-bad");
    let grid = s.write("g.toml", "n_i = [0.5]\ntv = [1]\num = [10]\n");
    let o = ibm650()
        .arg("study")
        .arg("--grid")
        .arg(&grid)
        .arg("--out")
        .arg(s.join("out"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("n_i = 0.5") && err.contains("must be"),
        "{err}"
    );
    assert!(s.files_in("out").is_empty(), "nothing written on error");
    let o = ibm650()
        .args(["study", "--grid", "/nonexistent/grid.toml"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("/nonexistent/grid.toml"), "{err}");
}

/// `ibm650 study` at a terminal (tmux): the progress bar shows the count, the rate and the ETA;
/// Ctrl-C during the runs ends the study with 130 and leaves the output folder as it was (an
/// earlier burnout.csv untouched, no temporaries, no new files).
#[test]
fn at_a_terminal_the_progress_bar_shows_and_ctrl_c_leaves_the_outputs_as_they_were() {
    let s = common::Scratch::new("study-tty");
    let out_dir = s.join("out");
    std::fs::create_dir_all(&out_dir).unwrap();
    std::fs::write(out_dir.join("burnout.csv"), "an earlier study\n").unwrap();
    // one thread, the whole thesis grid on the emulator: seconds of runs, time to interrupt
    let cmd = format!(
        "trap true INT; {} study --jobs 1 --out {}; echo EXIT=$?; sleep 60",
        env!("CARGO_BIN_EXE_ibm650"),
        out_dir.display()
    );
    let Some(t) = common::tmux::Tmux::start(&cmd) else {
        return;
    };
    let bar = t.wait(|s| {
        s.contains("/756 trajectories, ") && s.contains("/s, ETA ") && !s.contains(" 0/756")
    });
    assert!(
        bar.contains("/756 trajectories, ") && bar.contains("/s, ETA "),
        "no progress bar: {bar}"
    );
    t.keys(&["C-c"]);
    let end = t.wait(|s| s.contains("EXIT="));
    assert!(end.contains("EXIT=130"), "{end}");
    assert!(end.contains("interrupted"), "{end}");
    assert_eq!(
        std::fs::read_to_string(out_dir.join("burnout.csv")).unwrap(),
        "an earlier study\n"
    );
    assert_eq!(s.files_in("out"), ["burnout.csv"]);
}

/// At a terminal a study that completes clears its bar and prints the summary line.
#[test]
fn at_a_terminal_a_finished_study_prints_its_summary() {
    let s = common::Scratch::new("study-tty-done");
    let grid = s.write("g.toml", "n_i = [2.0, 3.0]\ntv = [1]\num = [10, 90]\n");
    let out_dir = s.join("out");
    let cmd = format!(
        "{} study --grid {} --out {}; echo EXIT=$?; sleep 60",
        env!("CARGO_BIN_EXE_ibm650"),
        grid.display(),
        out_dir.display()
    );
    let Some(t) = common::tmux::Tmux::start(&cmd) else {
        return;
    };
    let end = t.wait(|s| s.contains("EXIT="));
    assert!(end.contains("EXIT=0"), "{end}");
    assert!(
        end.contains("4 trajectories (") && end.contains(") with emulator in "),
        "{end}"
    );
    assert!(!end.contains("ETA"), "the bar was not cleared: {end}");
    assert!(s.files_in("out").contains(&"burnout.csv".to_string()));
}
