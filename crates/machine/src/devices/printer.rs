//! The 407 accounting machine as SIMH models it (`CDP0`, MACHINE.md §5.5): it lists the print
//! line of every punched card (all punches, in punching order). The lines wait in a queue until
//! the caller takes them; the caller decides where they go (the printer file when the punch's
//! "print" flag is set). The 407 executes no op codes of its own and never interlocks.

/// The print lines not yet taken (no line terminators).
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub(crate) struct Printer {
    lines: Vec<String>,
}

impl Printer {
    /// Queue one line.
    #[inline]
    pub(crate) fn print(&mut self, line: String) {
        self.lines.push(line);
    }

    /// Take every queued line, oldest first.
    pub(crate) fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.lines)
    }
}
