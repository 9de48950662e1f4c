//! The 407 accounting machine as SIMH models it (`CDP0`, MACHINE.md §5.5): it lists the print
//! line of every punched card (all punches, in punching order). The lines wait in a queue until
//! the caller takes them; the caller decides where they go (the printer file when the punch's
//! "print" flag is set). The 407 executes no op codes of its own and never interlocks.
//!
//! A caller whose lines would go nowhere (no printer file, no echo) turns the listing off
//! ([`crate::Machine::set_print_lines`]): the punch then builds no print lines at all, and the
//! cards it punches are the same.

/// The print lines not yet taken (no line terminators).
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub(crate) struct Printer {
    lines: Vec<String>,
    /// The caller takes no lines: none are built.
    pub(crate) off: bool,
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
