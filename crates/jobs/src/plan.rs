//! The files of a whole job, checked before anything runs.
//!
//! [`preflight`] walks the steps as the job will run them and, before the first step:
//! * checks every step's shape, and that every input deck no earlier step writes exists and
//!   parses; collects the reader's warnings about those decks (characters read as blank
//!   columns, columns past 80), errors under `--strict`; and that every tape (`.tap`) and RAMAC
//!   image no earlier step mounted is well formed (an error names the file and the byte). Images
//!   are read-write media, written back in place as SIMH writes its attached files, so they are
//!   not counted as inputs or outputs below;
//! * refuses an output that is an **original input** of the job — the job file itself, or a
//!   file the job reads before (or without) writing it — so a job never destroys its inputs
//!   and running it twice gives the same result. A file the job itself wrote earlier (an
//!   intermediate deck) may be rewritten in place by a deck step, as the kit's scripts do
//!   (`split deck_out.dck into deck_out.dck, deck_out_5cd.dck`);
//! * refuses a punch or printer file that is a deck attached to the reader in the same step
//!   (SIMH would truncate the file the reader is reading), and two outputs of one step that are
//!   the same file (punch and printer, the two halves of a split), and a command-line output
//!   (`--dump-drum`, `--trace`) that is an input or any output of the job;
//! * checks that the folder of every output exists and is writable ([`outputs::check_location`];
//!   `--out DIR` itself is created by [`crate::run_job`]).
//!
//! Files are compared as [`outputs::FileId`]s: canonical paths and inodes, so `./x`, `sub/../x`
//! and links are the same file.

use crate::error::{JobError, Location};
use crate::paths::{Paths, Source};
use crate::schema::{IntoFiles, JobFile, PathText, Step};
use outputs::FileId;
use std::path::{Path, PathBuf};

/// One file of the job with its role, for messages.
#[derive(Debug, Clone)]
struct File {
    path: PathBuf,
    id: FileId,
    role: String,
    at: Location,
}

impl File {
    fn new(path: PathBuf, role: String, at: Location) -> File {
        File {
            id: FileId::of(&path),
            path,
            role,
            at,
        }
    }
}

/// The refusal of `out` because it is the same file as `other`.
fn refuse(out: &File, other: &File, input: bool) -> JobError {
    let error = if input {
        outputs::Error::OutputIsInput {
            output: out.path.clone(),
            role: out.role.clone(),
            input: other.path.clone(),
            input_role: other.role.clone(),
        }
    } else {
        outputs::Error::SameOutput {
            path: out.path.clone(),
            role: out.role.clone(),
            other: other.path.clone(),
            other_role: other.role.clone(),
        }
    };
    JobError::Files {
        at: out.at.clone(),
        error: Box::new(error),
    }
}

/// Check the whole job before anything runs (see the module docs).
pub fn preflight(
    src: &Source,
    paths: &Paths,
    job: &JobFile,
    cli_outputs: &[(&Path, &'static str)],
    strict: bool,
) -> Result<Vec<crate::files::Warning>, JobError> {
    let mut warnings = Vec::new();
    let mut paths = paths.clone();
    let mut produced: Vec<FileId> = Vec::new();
    let job_file = File::new(
        src.file.clone(),
        "the job file".into(),
        Location::file(&src.file),
    );
    let mut originals = vec![job_file];
    let mut all_outputs: Vec<File> = Vec::new();
    let mut punch: Option<File> = None;
    let mut printer: Option<File> = None;
    for (k, spanned) in job.steps.iter().enumerate() {
        let number = k + 1;
        let step = spanned.get_ref();
        crate::session::check_shape(src, step, spanned.span())?;
        if let Some(op) = &step.deck {
            crate::deckops::kind(src, op)?;
            // `delete` removes only what an earlier step of this job wrote
            for t in op.get_ref().delete.iter().flatten() {
                if !paths.was_written(t.get_ref()) {
                    return Err(src.error(
                        t.span(),
                        format!(
                            "{:?}: `delete` removes only files an earlier step of this job wrote",
                            t.get_ref()
                        ),
                    ));
                }
                let id = File::new(paths.input(src, t)?, String::new(), src.at(t.span())).id;
                produced.retain(|p| *p != id);
                paths.forget(t.get_ref());
            }
        }
        let mut inputs: Vec<File> = Vec::new();
        for (t, what) in step_inputs(step) {
            let path = paths.input(src, t)?;
            let f = File::new(path, format!("{what} of step {number}"), src.at(t.span()));
            if !produced.contains(&f.id) {
                let path = paths.input(src, t)?;
                let w = crate::feed::check_deck(&path, &src.at(t.span()), strict)?;
                warnings.extend(w);
                originals.push(f.clone());
            }
            inputs.push(f);
        }
        let mut outs: Vec<File> = Vec::new();
        let mut active: Vec<File> = Vec::new();
        for u in &step.detach {
            match u {
                crate::schema::Unit::Punch => punch = None,
                crate::schema::Unit::Printer => printer = None,
                crate::schema::Unit::All => {
                    punch = None;
                    printer = None;
                }
                crate::schema::Unit::Reader
                | crate::schema::Unit::Tape
                | crate::schema::Unit::Ramac => {}
            }
        }
        // A tape or disk image the job has not written yet must be well formed before anything
        // runs (a new tape is not read). Images are read-write media, written back in place as
        // SIMH writes its attached files: they are neither original inputs nor outputs here.
        let tape = step.tape.as_ref().map(|t| (&t.file, !t.new, true));
        let ramac = step.ramac.as_ref().map(|r| (&r.file, true, false));
        for (t, read, is_tape) in tape.into_iter().chain(ramac) {
            let id = FileId::of(&paths.input(src, t)?);
            if read && !produced.contains(&id) {
                if is_tape {
                    crate::session::read_tape(src, &paths, t)?;
                } else {
                    crate::session::read_disk(src, &paths, t)?;
                }
            }
            produced.push(id);
        }
        for (t, kind) in step_outputs(step) {
            let path = paths.output(src, &t)?;
            let f = File::new(
                path,
                format!("{} of step {number}", kind.role()),
                src.at(t.span()),
            );
            outputs::check_location(&f.path).map_err(|error| JobError::Files {
                at: f.at.clone(),
                error: Box::new(error),
            })?;
            match kind {
                Out::Deck => active.push(f.clone()),
                Out::Punch => punch = Some(f.clone()),
                Out::Printer => printer = Some(f.clone()),
            }
            outs.push(f);
        }
        // what this step writes: its deck outputs, and the files attached to punch and printer
        // (not in a deck step: the machine does not run, the attached files stay as they are,
        // and a deck step may read one, as the Regional Assembler's script joins the deck it
        // has just punched)
        let units: Vec<File> = match step.deck {
            Some(_) => Vec::new(),
            None => punch.iter().chain(printer.iter()).cloned().collect(),
        };
        let first_unit = active.len();
        active.extend(units);
        for (i, o) in active.iter().enumerate() {
            if let Some(other) = active[..i].iter().find(|p| p.id == o.id) {
                return Err(refuse(o, other, false));
            }
            if let Some(i) = originals.iter().find(|i| i.id == o.id) {
                return Err(refuse(o, i, true));
            }
            if let Some(i) = inputs.iter().find(|inp| i >= first_unit && inp.id == o.id) {
                return Err(refuse(o, i, true));
            }
        }
        for o in &outs {
            produced.push(o.id.clone());
        }
        all_outputs.extend(outs);
    }
    // an original input read after a step wrote it is caught above (produced first); one read
    // before a later step writes it:
    for o in &all_outputs {
        if let Some(i) = originals.iter().find(|i| i.id == o.id) {
            return Err(refuse(o, i, true));
        }
    }
    let mut cli: Vec<File> = Vec::new();
    for (d, role) in cli_outputs {
        let f = File::new(
            d.to_path_buf(),
            role.to_string(),
            Location::file(Path::new("command line")),
        );
        outputs::check_location(&f.path).map_err(|error| JobError::Files {
            at: f.at.clone(),
            error: Box::new(error),
        })?;
        if let Some(i) = originals.iter().find(|i| i.id == f.id) {
            return Err(refuse(&f, i, true));
        }
        if let Some(o) = all_outputs.iter().chain(cli.iter()).find(|o| o.id == f.id) {
            return Err(refuse(&f, o, false));
        }
        cli.push(f);
    }
    warnings.dedup();
    Ok(warnings)
}

/// The files a step reads, with what they are.
fn step_inputs(step: &Step) -> Vec<(&PathText, &'static str)> {
    let mut v: Vec<(&PathText, &'static str)> = Vec::new();
    if let Some(op) = &step.deck {
        let op = op.get_ref();
        for t in op
            .join
            .iter()
            .flatten()
            .chain(op.split.iter())
            .chain(op.print.iter())
        {
            v.push((t, "an input of the deck step"));
        }
    }
    for t in step.reader.iter().flat_map(|r| r.decks.iter().flatten()) {
        v.push((t, "a reader deck"));
    }
    v
}

/// What a step writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Out {
    /// A file a deck step writes (may be one of its inputs when the job wrote it earlier).
    Deck,
    /// A new punch file.
    Punch,
    /// A new printer file.
    Printer,
}

impl Out {
    fn role(self) -> &'static str {
        match self {
            Out::Deck => "an output of the deck step",
            Out::Punch => "the punch file",
            Out::Printer => "the printer file",
        }
    }
}

/// The files a step writes, with what they are.
fn step_outputs(step: &Step) -> Vec<(PathText, Out)> {
    let mut v: Vec<(PathText, Out)> = Vec::new();
    if let Some(into) = step.deck.as_ref().and_then(|op| op.get_ref().into.as_ref()) {
        match into.get_ref() {
            IntoFiles::One(name) => {
                v.push((PathText::new(into.span(), name.clone()), Out::Deck));
            }
            IntoFiles::Many(files) => v.extend(files.iter().map(|t| (t.clone(), Out::Deck))),
        }
    }
    if let Some(f) = step.punch.as_ref().and_then(|p| p.file.as_ref()) {
        v.push((f.clone(), Out::Punch));
    }
    if let Some(f) = &step.printer {
        v.push((f.clone(), Out::Printer));
    }
    v
}
