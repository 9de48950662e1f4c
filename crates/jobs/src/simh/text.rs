//! The text of a SIMH script: lines, comments, `%` substitution, switches, words and quoted
//! strings, and the command names with the abbreviations SIMH accepts.
//!
//! These follow the SIMH 4 command language (`scp.c`, and the "Executing command files" part
//! of the SIMH user's guide): a line's leading and trailing blanks are dropped; a line that then
//! starts with `;` or `#` is a comment and one that starts with `:` a label; `%0`…`%9` are the
//! `do` file's name and arguments (a missing one is empty), `%*` all arguments, `%%` a percent
//! sign, `%~p0` the folder of the `do` file, and `%NAME%` an environment variable (those set by
//! `set env`, then the process's, then the few SIMH-defined ones); command words match SIMH's
//! case-insensitively; switches are `-` followed by letters.

use std::collections::HashMap;

/// A `do` file's arguments: `args[0]` is the file name as given, `args[1..]` the arguments.
pub type Args = Vec<String>;

/// Substitute `%` references in one line (SIMH's argument substitution, done before the line is
/// parsed). `vars` holds the script's environment variables (`set env`); `special` answers the
/// SIMH-defined ones (e.g. `SIM_RUNLIMIT`).
pub fn substitute(
    line: &str,
    args: &[String],
    vars: &HashMap<String, String>,
    special: &dyn Fn(&str) -> Option<String>,
) -> String {
    let chars: Vec<char> = line.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    let arg = |n: usize| args.get(n).cloned().unwrap_or_default();
    while i < chars.len() {
        let c = chars[i];
        if c != '%' {
            out.push(c);
            i += 1;
            continue;
        }
        match chars.get(i + 1).copied() {
            Some('%') => {
                out.push('%');
                i += 2;
            }
            Some(d @ '0'..='9') => {
                out.push_str(&arg(d as usize - '0' as usize));
                i += 2;
            }
            Some('*') => {
                out.push_str(&args.iter().skip(1).cloned().collect::<Vec<_>>().join(" "));
                i += 2;
            }
            Some('~') => {
                // %~p0 (and the other path parts SIMH knows: f n x p).
                let mut j = i + 2;
                let mut parts = String::new();
                while let Some(p) = chars.get(j).filter(|p| "fpnxtz".contains(**p)) {
                    parts.push(*p);
                    j += 1;
                }
                match chars.get(j).and_then(|d| d.to_digit(10)) {
                    Some(n) => {
                        out.push_str(&path_parts(&arg(n as usize), &parts));
                        i = j + 1;
                    }
                    None => {
                        out.push('%');
                        i += 1;
                    }
                }
            }
            None => {
                out.push('%');
                i += 1;
            }
            Some(_) => {
                let rest: String = chars[i + 1..].iter().collect();
                let name: String = rest.chars().take_while(|c| *c != '%').collect();
                let closed = rest[name.len()..].starts_with('%');
                let value = vars
                    .get(&name.to_ascii_uppercase())
                    .cloned()
                    .or_else(|| std::env::var(&name).ok())
                    .or_else(|| special(&name.to_ascii_uppercase()))
                    .unwrap_or_default();
                out.push_str(&value);
                i += 1 + name.chars().count() + usize::from(closed);
            }
        }
    }
    out
}

/// SIMH's `%~` path parts of a file name: `p` the folder (with a trailing `/`), `n` the name
/// without extension, `x` the extension, `f` the whole path.
fn path_parts(file: &str, parts: &str) -> String {
    let p = std::path::Path::new(file);
    let mut out = String::new();
    for part in parts.chars() {
        match part {
            'p' => {
                let dir = p
                    .parent()
                    .map(|d| d.display().to_string())
                    .unwrap_or_default();
                if dir.is_empty() {
                    out.push_str("./");
                } else {
                    out.push_str(&dir);
                    out.push('/');
                }
            }
            'n' => out.push_str(&p.file_stem().unwrap_or_default().to_string_lossy()),
            'x' => {
                if let Some(x) = p.extension() {
                    out.push('.');
                    out.push_str(&x.to_string_lossy());
                }
            }
            'f' => out.push_str(file),
            _ => {}
        }
    }
    out
}

/// The arguments of a `do` command: blank-separated, `'…'` or `"…"` quoting a word with blanks.
pub fn split_args(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text.trim_start();
    while !rest.is_empty() {
        let (word, after) = next_word(rest);
        out.push(unquote(&word).to_string());
        rest = after.trim_start();
    }
    out
}

/// The next blank-separated word (a quoted string counts as one word, its quotes kept) and the
/// text after it.
pub fn next_word(text: &str) -> (String, &str) {
    let text = text.trim_start();
    let mut chars = text.char_indices();
    let Some((_, first)) = chars.next() else {
        return (String::new(), text);
    };
    if first == '"' || first == '\'' {
        let mut escaped = false;
        for (i, c) in chars {
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == first {
                return (text[..=i].to_string(), &text[i + 1..]);
            }
        }
        return (text.to_string(), "");
    }
    let end = text.find(char::is_whitespace).unwrap_or(text.len());
    (text[..end].to_string(), &text[end..])
}

/// A word without its surrounding quotes (if it has a matching pair).
pub fn unquote(word: &str) -> &str {
    let b = word.as_bytes();
    if b.len() >= 2 && (b[0] == b'"' || b[0] == b'\'') && b[b.len() - 1] == b[0] {
        &word[1..word.len() - 1]
    } else {
        word
    }
}

/// The C escapes SIMH decodes in quoted strings (`echof "a\r\n"`): `\r \n \t \\ \" \' \e`, and
/// octal `\nnn`.
pub fn decode_escapes(s: &str) -> String {
    let mut out = String::new();
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('r') => out.push('\r'),
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('f') => out.push('\x0c'),
            Some('e') => out.push('\x1b'),
            Some(d @ '0'..='7') => {
                let mut v = d.to_digit(8).unwrap_or(0);
                for _ in 0..2 {
                    match chars.peek().and_then(|c| c.to_digit(8)) {
                        Some(n) => {
                            v = v * 8 + n;
                            chars.next();
                        }
                        None => break,
                    }
                }
                out.push(char::from_u32(v).unwrap_or('?'));
            }
            Some(other) => out.push(other),
            None => out.push('\\'),
        }
    }
    out
}

/// Switches (`-q`, `-n -q`, `-ql`: `-` and letters) at the start of `text`, upper-cased, and
/// the text after them. A `-` followed by a digit (`-10`, `-01 0000 9999`) is not a switch.
pub fn take_switches(text: &str) -> (String, &str) {
    let mut switches = String::new();
    let mut rest = text.trim_start();
    loop {
        let (word, after) = next_word(rest);
        let letters = word
            .strip_prefix('-')
            .filter(|w| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphabetic()));
        match letters {
            Some(l) => {
                switches.push_str(&l.to_ascii_uppercase());
                rest = after.trim_start();
            }
            None => return (switches, rest),
        }
    }
}

/// Split a list of commands on `;` (outside quotes): the actions of `if` and `on`.
pub fn split_actions(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quote: Option<char> = None;
    for c in text.chars() {
        match quote {
            Some(q) if c == q => {
                quote = None;
                cur.push(c);
            }
            Some(_) => cur.push(c),
            None if c == '"' || c == '\'' => {
                quote = Some(c);
                cur.push(c);
            }
            None if c == ';' => out.push(std::mem::take(&mut cur)),
            None => cur.push(c),
        }
    }
    out.push(cur);
    out.into_iter()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

/// The commands of the subset, each with the shortest abbreviation SIMH accepts for it (SIMH
/// matches a typed word against its command table in order, so `d` is DEPOSIT, `det` DETACH and
/// `del` DELETE).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Command {
    /// `set`
    Set,
    /// `attach`, `at`, `att`
    Attach,
    /// `detach`, `det`
    Detach,
    /// `deposit`, `d`, `dep`
    Deposit,
    /// `examine`, `e`, `ex`
    Examine,
    /// `go`, `g`
    Go,
    /// `reset`
    Reset,
    /// `carddeck` (the IBM 650 simulator's own command)
    Carddeck,
    /// `echo`
    Echo,
    /// `echof`
    Echof,
    /// `do`
    Do,
    /// `shift`
    Shift,
    /// `goto`
    Goto,
    /// `if`
    If,
    /// `delete`, `del`
    Delete,
    /// `quit`, `q`
    Quit,
    /// `exit`
    Exit,
    /// `return`
    Return,
    /// `cd`
    Cd,
    /// `runlimit`
    Runlimit,
    /// `norunlimit`
    NoRunlimit,
    /// `on`
    On,
    /// `ignore`, `proceed` (does nothing)
    Noop,
}

const TABLE: &[(&str, usize, Command)] = &[
    ("ATTACH", 2, Command::Attach),
    ("DETACH", 3, Command::Detach),
    ("DEPOSIT", 1, Command::Deposit),
    ("DELETE", 3, Command::Delete),
    ("EXAMINE", 1, Command::Examine),
    ("ECHOF", 5, Command::Echof),
    ("ECHO", 4, Command::Echo),
    ("EXIT", 3, Command::Exit),
    ("GOTO", 3, Command::Goto),
    ("GO", 1, Command::Go),
    ("SET", 3, Command::Set),
    ("SHIFT", 5, Command::Shift),
    ("RESET", 3, Command::Reset),
    ("RETURN", 3, Command::Return),
    ("RUNLIMIT", 8, Command::Runlimit),
    ("NORUNLIMIT", 10, Command::NoRunlimit),
    ("CARDDECK", 8, Command::Carddeck),
    ("DO", 2, Command::Do),
    ("IF", 2, Command::If),
    ("QUIT", 1, Command::Quit),
    ("CD", 2, Command::Cd),
    ("ON", 2, Command::On),
    ("IGNORE", 6, Command::Noop),
    ("PROCEED", 7, Command::Noop),
];

/// The command a word names, if it is one of the subset.
pub fn command(word: &str) -> Option<Command> {
    let w = word.to_ascii_uppercase();
    if w.is_empty() {
        return None;
    }
    TABLE
        .iter()
        .find(|(name, min, _)| w.len() >= *min && name.starts_with(&w))
        .map(|(_, _, c)| *c)
}

/// True when `word` is one of SIMH's names for a value (case-insensitive prefix of `name` of at
/// least `min` letters), as SIMH matches its `set` modifiers.
pub fn matches(word: &str, name: &str, min: usize) -> bool {
    let w = word.to_ascii_uppercase();
    w.len() >= min && name.starts_with(&w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sub(line: &str, args: &[&str]) -> String {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        let mut vars = HashMap::new();
        vars.insert("DUMMY".to_string(), "cont".to_string());
        let special = |n: &str| (n == "SIM_RUNLIMIT").then(|| "50000000".to_string());
        substitute(line, &args, &vars, &special)
    }

    #[test]
    fn arguments_and_variables_are_substituted() {
        assert_eq!(
            sub("att cdr1 -q %1", &["run.ini", "a.txt"]),
            "att cdr1 -q a.txt"
        );
        assert_eq!(
            sub("if \"%2\" == \"\" goto end", &["r"]),
            "if \"\" == \"\" goto end"
        );
        assert_eq!(
            sub("echo 100%% %DUMMY% %SIM_RUNLIMIT%", &["r"]),
            "echo 100% cont 50000000"
        );
        assert_eq!(sub("echo %*", &["r", "a", "b"]), "echo a b");
        assert_eq!(sub("cd %~p0", &["tests/i650_test.ini"]), "cd tests/");
        assert_eq!(sub("cd %~p0", &["i650_test.ini"]), "cd ./");
        assert_eq!(sub("%UNSET_VARIABLE_XYZ% x", &["r"]), " x");
        assert_eq!(sub("echo 5%", &["r"]), "echo 5%");
    }

    #[test]
    fn words_switches_and_actions() {
        assert_eq!(
            split_args("  run_soap4.ini  a.txt   1000 \"x y\""),
            ["run_soap4.ini", "a.txt", "1000", "x y"]
        );
        let (sw, rest) = take_switches("-q -N file.dck");
        assert_eq!((sw.as_str(), rest), ("QN", "file.dck"));
        let (sw, rest) = take_switches("-10 cdp1 a b");
        assert_eq!((sw.as_str(), rest), ("", "-10 cdp1 a b"));
        assert_eq!(
            split_actions("echof \"a;b\";exit 1;"),
            ["echof \"a;b\"", "exit 1"]
        );
        assert_eq!(next_word("\"a b\" c"), ("\"a b\"".to_string(), " c"));
        assert_eq!(unquote("'x'"), "x");
        assert_eq!(decode_escapes(r"\r\n*** x\101"), "\r\n*** xA");
    }

    #[test]
    fn command_abbreviations_follow_simh() {
        assert_eq!(command("d"), Some(Command::Deposit));
        assert_eq!(command("dep"), Some(Command::Deposit));
        assert_eq!(command("det"), Some(Command::Detach));
        assert_eq!(command("del"), Some(Command::Delete));
        assert_eq!(command("at"), Some(Command::Attach));
        assert_eq!(command("ATT"), Some(Command::Attach));
        assert_eq!(command("ex"), Some(Command::Examine));
        assert_eq!(command("echo"), Some(Command::Echo));
        assert_eq!(command("echof"), Some(Command::Echof));
        assert_eq!(command("exit"), Some(Command::Exit));
        assert_eq!(command("go"), Some(Command::Go));
        assert_eq!(command("goto"), Some(Command::Goto));
        assert_eq!(command("quit"), Some(Command::Quit));
        assert_eq!(command("show"), None);
        assert_eq!(command("boot"), None);
        assert!(matches("StorageUnit", "STORAGEUNIT", 4));
        assert!(!matches("Stor", "CNTRLUNIT", 4));
    }
}
