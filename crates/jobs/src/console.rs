//! The operator's console typewriter: where the lines a job shows while it runs go — each
//! punched card's print line when the punch echoes (`punch.echo = true`, SIMH `set cdp1 echo`)
//! and the listing of a `deck = { print = "…" }` step (SIMH `carddeck print`, which always
//! shows the deck on the console as well as on the 407 printer file).
//!
//! A [`Console`] is a cheap handle to a shared writer (`ibm650 run` gives standard output, or
//! standard error with `--json`, so the report stays parseable); the default console discards
//! everything. Lines are written with LF; a failing console (a closed pipe) is ignored, as a
//! typewriter out of paper does not stop the machine.

use std::fmt;
use std::io::Write;
use std::sync::{Arc, Mutex};

/// Where console lines go.
#[derive(Clone, Default)]
pub struct Console {
    sink: Option<Arc<Mutex<dyn Write + Send>>>,
}

impl fmt::Debug for Console {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.sink.is_some() {
            "Console(attached)"
        } else {
            "Console(none)"
        })
    }
}

impl Console {
    /// A console that discards every line.
    pub fn none() -> Console {
        Console::default()
    }

    /// A console writing to `w`.
    pub fn to(w: impl Write + Send + 'static) -> Console {
        Console {
            sink: Some(Arc::new(Mutex::new(w))),
        }
    }

    /// Standard output.
    pub fn stdout() -> Console {
        Console::to(std::io::stdout())
    }

    /// Standard error.
    pub fn stderr() -> Console {
        Console::to(std::io::stderr())
    }

    /// True when lines go somewhere.
    pub fn is_attached(&self) -> bool {
        self.sink.is_some()
    }

    /// Show one line (a line feed is added).
    pub fn line(&self, text: &str) {
        if let Some(sink) = &self.sink {
            if let Ok(mut w) = sink.lock() {
                let _ = w.write_all(text.as_bytes());
                let _ = w.write_all(b"\n");
                let _ = w.flush();
            }
        }
    }
}

/// A console that keeps its lines in memory (for tests and for callers that want the text).
#[derive(Clone, Default, Debug)]
pub struct Captured(Arc<Mutex<Vec<u8>>>);

impl Captured {
    /// A new, empty capture.
    pub fn new() -> Captured {
        Captured::default()
    }

    /// A console writing into this capture.
    pub fn console(&self) -> Console {
        Console::to(self.clone())
    }

    /// Everything written so far.
    pub fn text(&self) -> String {
        self.0
            .lock()
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .unwrap_or_default()
    }
}

impl Write for Captured {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if let Ok(mut b) = self.0.lock() {
            b.extend_from_slice(buf);
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_reach_the_capture_and_none_discards() {
        let c = Captured::new();
        let console = c.console();
        console.line("0001 ONE");
        console.clone().line("0002 TWO");
        assert_eq!(c.text(), "0001 ONE\n0002 TWO\n");
        assert!(console.is_attached());
        let none = Console::none();
        none.line("lost");
        assert!(!none.is_attached());
        assert_eq!(format!("{none:?}"), "Console(none)");
    }
}
