//! Card-deck steps: `join` and `split` (SIMH's `CARDDECK`, MACHINE.md §5.6).
//!
//! * `deck = { join = ["a.dck", "b.txt"], into = "c.dck" }` writes the cards of a, b, … in order.
//! * `deck = { split = "src.dck", count = N, into = ["f1", "f2"] }` puts the first N cards in f1
//!   and the rest in f2; a negative N puts the last |N| cards in f2. `last = N` is `count = -N`.
//! * `deck = { split = "src.dck", by = "5cd" | "pat", into = ["f1", "f2"] }` moves the 5-words-
//!   per-card load cards (5cd) or the availability cards (pat) to f2.
//!
//! * `deck = { print = "f" }` lists the deck on the 407 printer file and the console (done by
//!   the session, which holds the printer: [`print_lines`] gives the lines).
//! * `deck = { delete = ["f", …] }` deletes files that an earlier step of the job wrote (SIMH
//!   `del`, used by the kit scripts to remove intermediate decks); a file already gone is fine.
//!
//! As in SIMH, an empty second file is not written (and an old one at that place is removed;
//! the step report says so). The outputs of a step are replaced together at its end.

use crate::error::JobError;
use crate::files;
use crate::paths::{Paths, Source};
use crate::schema::{DeckOp, IntoFiles, PathText, SplitBy};
use cards::Deck;
use toml::Spanned;

/// The kind of a deck step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `join`.
    Join,
    /// `split`.
    Split,
    /// `print`.
    Print,
    /// `delete`.
    Delete,
}

/// Which operation a deck step is; checks that it has exactly one and only the keys it uses.
pub fn kind(src: &Source, op: &Spanned<DeckOp>) -> Result<Kind, JobError> {
    let span = op.span();
    let op = op.get_ref();
    let kinds = [
        (op.join.is_some(), Kind::Join),
        (op.split.is_some(), Kind::Split),
        (op.print.is_some(), Kind::Print),
        (op.delete.is_some(), Kind::Delete),
    ];
    let present: Vec<Kind> = kinds.iter().filter(|k| k.0).map(|k| k.1).collect();
    let [kind] = present[..] else {
        return Err(src.error(
            span,
            "a deck step needs exactly one of `join = [...]`, `split = \"...\"`, `print = \"...\"` or `delete = [...]`",
        ));
    };
    if kind != Kind::Split && (op.count.is_some() || op.last.is_some() || op.by.is_some()) {
        return Err(src.error(span, "`count`, `last` and `by` belong to `split`"));
    }
    match (kind, &op.into) {
        (Kind::Print | Kind::Delete, Some(into)) => Err(src.error(
            into.span(),
            "`into` belongs to `join` and `split`; `print` and `delete` write no file",
        )),
        (Kind::Join | Kind::Split, None) => Err(src.error(
            span,
            "`join` and `split` need `into` (the file or files to write)",
        )),
        _ => Ok(kind),
    }
}

/// Perform a join, split or delete step (a print step is done by the session: it needs the
/// printer); returns the files written and the existing files removed (deleted).
pub fn run(
    src: &Source,
    paths: &mut Paths,
    op: &Spanned<DeckOp>,
) -> Result<outputs::Applied, JobError> {
    let kind = kind(src, op)?;
    let op = op.get_ref();
    match (kind, &op.into) {
        (Kind::Join, Some(into)) => join(src, paths, op.join.as_deref().unwrap_or(&[]), into),
        (Kind::Split, Some(into)) => split(src, paths, op, into, op.split.as_ref().expect("split")),
        (Kind::Delete, _) => delete(src, paths, op.delete.as_deref().unwrap_or(&[])),
        _ => Ok(outputs::Applied::default()),
    }
}

/// The lines `carddeck print` gives for a deck file named in the job (MACHINE.md §5.5).
pub fn print_lines(src: &Source, paths: &Paths, input: &PathText) -> Result<Vec<String>, JobError> {
    let deck = read_input(src, paths, input)?;
    Ok(deck.cards.iter().map(cards::print_card).collect())
}

/// Delete files the job wrote. Deleting anything else (an input, a `kit:` file) is an error,
/// found before the job runs (the preflight check); a file already gone is not.
fn delete(
    src: &Source,
    paths: &mut Paths,
    files: &[PathText],
) -> Result<outputs::Applied, JobError> {
    let mut commit = outputs::Commit::new();
    for f in files {
        if !paths.was_written(f.get_ref()) {
            return Err(src.error(
                f.span(),
                format!(
                    "{:?}: `delete` removes only files an earlier step of this job wrote",
                    f.get_ref()
                ),
            ));
        }
        commit.remove(paths.output_path(f.get_ref()));
    }
    let done = commit.apply()?;
    for f in files {
        paths.forget(f.get_ref());
    }
    Ok(done)
}

/// Read one input deck named in the job.
pub fn read_input(src: &Source, paths: &Paths, text: &PathText) -> Result<Deck, JobError> {
    let path = paths.input(src, text)?;
    files::read_deck(&path, &src.at(text.span()))
}

fn join(
    src: &Source,
    paths: &mut Paths,
    inputs: &[PathText],
    into: &Spanned<IntoFiles>,
) -> Result<outputs::Applied, JobError> {
    let out = match into.get_ref() {
        IntoFiles::One(name) => Spanned::new(into.span(), name.clone()),
        IntoFiles::Many(v) if v.len() == 1 => v[0].clone(),
        IntoFiles::Many(_) => {
            return Err(src.error(into.span(), "`join` writes one file: `into = \"name\"`"))
        }
    };
    let decks = inputs
        .iter()
        .map(|t| read_input(src, paths, t))
        .collect::<Result<Vec<_>, _>>()?;
    let joined = cards::join(&decks);
    let path = paths.output(src, &out)?;
    let mut commit = outputs::Commit::new();
    commit.replace(outputs::stage(&path, joined.to_text().as_bytes())?);
    Ok(commit.apply()?)
}

fn split(
    src: &Source,
    paths: &mut Paths,
    op: &DeckOp,
    into: &Spanned<IntoFiles>,
    input: &PathText,
) -> Result<outputs::Applied, JobError> {
    let outs = match into.get_ref() {
        IntoFiles::Many(v) if v.len() == 2 => v.clone(),
        _ => {
            return Err(src.error(
                into.span(),
                "`split` writes two files: `into = [\"first\", \"second\"]`",
            ))
        }
    };
    let deck = read_input(src, paths, input)?;
    let (first, second) =
        match (op.count, op.last, op.by) {
            (Some(n), None, None) => cards::split_count(&deck, n),
            (None, Some(n), None) => cards::split_count(&deck, -(n.min(i64::MAX as u64) as i64)),
            (None, None, Some(SplitBy::FiveCd)) => cards::split_5cd(&deck),
            (None, None, Some(SplitBy::Pat)) => cards::split_pat(&deck),
            _ => return Err(src.error(
                input.span(),
                "`split` needs exactly one of `count = N`, `last = N` or `by = \"5cd\" | \"pat\"`",
            )),
        };
    let p1 = paths.output(src, &outs[0])?;
    let p2 = paths.output(src, &outs[1])?;
    Ok(write_halves(&p1, &first, &p2, &second)?)
}

/// Replace the two halves of a split together; an empty second half is not written and an
/// existing file at its place is removed (as SIMH does), which [`outputs::Applied::removed`]
/// reports. The CLI's `deck split` uses this too.
pub fn write_halves(
    p1: &std::path::Path,
    first: &Deck,
    p2: &std::path::Path,
    second: &Deck,
) -> Result<outputs::Applied, outputs::Error> {
    let mut commit = outputs::Commit::new();
    commit.replace(outputs::stage(p1, first.to_text().as_bytes())?);
    if second.cards.is_empty() {
        commit.remove(p2);
    } else {
        commit.replace(outputs::stage(p2, second.to_text().as_bytes())?);
    }
    commit.apply()
}
