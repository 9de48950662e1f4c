//! # diag — message text made safe
//!
//! Every tool of the workspace writes its diagnostics in one form, `FILE:LINE:COL: error|warning|
//! note: text` (1-based line and column), and quotes input through this crate:
//! * [`shown`] / [`shown_char`]: control characters escaped (`\x1b`, `\r`, C1 controls as
//!   `\u{9d}`), so no message sends an escape sequence to the terminal; other characters shown
//!   as themselves (`é`, not its UTF-8 bytes); long input cut to [`MAX_ECHO`] characters with a
//!   count of what was left out;
//! * [`clean`]: a whole message escaped and cut; [`one_line`]: the same with line ends and tabs
//!   escaped too;
//! * [`count`]: `1 instruction`, `2 instructions`.
//!
//! No dependencies: the lowest crates (cards, soap, mac) use it.

/// At most this many characters of input are echoed in one message.
pub const MAX_ECHO: usize = 60;

/// One character for a message: itself when printable, else escaped.
pub fn shown_char(c: char) -> String {
    match c {
        '\n' => "\\n".into(),
        '\r' => "\\r".into(),
        '\t' => "\\t".into(),
        c if c.is_control() && (c as u32) < 0x80 => format!("\\x{:02x}", c as u32),
        c if c.is_control() => format!("\\u{{{:x}}}", c as u32),
        c => c.to_string(),
    }
}

/// `text` escaped and cut for a message.
pub fn shown(text: &str) -> String {
    let mut out = String::new();
    let total = text.chars().count();
    for c in text.chars().take(MAX_ECHO) {
        out.push_str(&shown_char(c));
    }
    if total > MAX_ECHO {
        out.push_str(&format!("… ({} more characters)", total - MAX_ECHO));
    }
    out
}

/// A message made safe: control characters escaped, never cut (the message is ours; the input
/// it quotes should have gone through [`shown`]), but at most `limit` characters.
pub fn clean(message: &str, limit: usize) -> String {
    let mut out = String::new();
    let total = message.chars().count();
    for c in message.chars().take(limit) {
        match c {
            '\n' | '\t' => out.push(c),
            c => out.push_str(&shown_char(c)),
        }
    }
    if total > limit {
        out.push_str(&format!("… ({} more characters)", total - limit));
    }
    out
}

/// A one-line message made safe: every control character escaped, line ends and tabs too (a
/// message quoting input it did not cut, such as a script's command words), at most `limit`
/// characters.
pub fn one_line(message: &str, limit: usize) -> String {
    let escaped: String = message.chars().map(shown_char).collect();
    clean(&escaped, limit)
}

/// `1 instruction`, `2 instructions`.
pub fn count(n: u64, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_cuts() {
        assert_eq!(shown("X = 1\u{1b}[2J"), "X = 1\\x1b[2J");
        assert_eq!(shown("é\r"), "é\\r");
        let long = "9".repeat(309);
        let s = shown(&long);
        assert!(s.ends_with("… (249 more characters)"), "{s}");
        assert_eq!(clean("a\u{7}b\nc", 100), "a\\x07b\nc");
        assert_eq!(one_line("a\tb\nc\u{1b}", 100), "a\\tb\\nc\\x1b");
        assert!(one_line(&"x".repeat(50), 10).starts_with("xxxxxxxxxx… (40 more"));
        assert_eq!(shown_char('\u{9d}'), "\\u{9d}");
        assert_eq!(count(1, "card", "cards"), "1 card");
    }
}
