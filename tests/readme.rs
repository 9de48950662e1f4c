//! The README's commands table names every command of `ibm650 --help` (a command added without
//! its README row fails here), and every command it names exists.

use std::process::Command;

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap()
}

/// The commands `ibm650 --help` lists (without `help`).
fn commands() -> Vec<String> {
    let o = Command::new(env!("CARGO_BIN_EXE_ibm650"))
        .arg("--help")
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let list = text
        .split("Commands:")
        .nth(1)
        .expect("a Commands: section")
        .split("\n\n")
        .next()
        .unwrap();
    // a command's line is indented by two; its wrapped description lines by more
    list.lines()
        .filter(|l| l.starts_with("  ") && !l[2..].starts_with(' '))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

#[test]
fn every_command_has_its_row_in_the_readme_and_every_row_is_a_command() {
    let readme = readme();
    let cmds = commands();
    assert!(cmds.len() >= 8, "{cmds:?}");
    // rows of the commands table: "| `ibm650 NAME ..."
    let rows: Vec<&str> = readme
        .lines()
        .filter_map(|l| l.strip_prefix("| `ibm650 "))
        .filter_map(|l| l.split([' ', '`']).next())
        .collect();
    for c in &cmds {
        assert!(
            rows.contains(&c.as_str()),
            "README has no row for `ibm650 {c}`"
        );
    }
    for r in &rows {
        assert!(
            cmds.iter().any(|c| c == r),
            "README row `ibm650 {r}` is not a command"
        );
    }
}
