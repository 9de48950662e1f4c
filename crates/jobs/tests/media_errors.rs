//! Bad tape and disk images named by a job: every malformed `.tap` (truncated, foreign, lengths
//! that disagree, stray bytes after the last record, a half-gap marker) and every RAMAC file of
//! the wrong size is a `JobError::Media` naming the job's line and column, the image file and
//! the byte; nothing runs, nothing is written, and the bad file keeps its bytes. Good images
//! (empty, missing, `new = true` over anything) are accepted.

mod common;

use std::path::Path;

fn scratch() -> std::path::PathBuf {
    common::scratch("media")
}

/// A SIMH `.tap` data record: length, bytes (padded to even), length.
fn record(data: &[u8]) -> Vec<u8> {
    let len = (data.len() as u32).to_le_bytes();
    let mut b = len.to_vec();
    b.extend_from_slice(data);
    if data.len() % 2 == 1 {
        b.push(0);
    }
    b.extend_from_slice(&len);
    b
}

/// Two records and a tape mark: 4+10+4, 4+5+1+4, 4 bytes.
fn good_tape() -> Vec<u8> {
    let mut b = record(b"0123456789");
    b.extend(record(b"ABCDE"));
    b.extend_from_slice(&0u32.to_le_bytes());
    b
}

/// A job mounting `medium` (a `tape = {…}` or `ramac = {…}` value) in its first step, with a
/// punch file that would be written if anything ran.
fn job_text(medium: &str) -> String {
    format!(
        "[machine]\noptions = [\"652\", \"653\"]\n\n[[step]]\nname = \"mount\"\n{medium}\n\
         punch = {{ file = \"p.dck\" }}\nstorage_entry = \"0100008000\"\nstart = 8000\n"
    )
}

struct Failure {
    message: String,
    exit_code: i32,
    steps: usize,
}

/// Run the job in `dir` (outputs beside it) and return its failure.
fn fail(dir: &Path, text: &str) -> Failure {
    let job = dir.join("job.toml");
    std::fs::write(&job, text).unwrap();
    let f = jobs::run_job(&job, &jobs::RunOptions::default())
        .expect_err("the job should refuse the image");
    assert!(
        matches!(f.error, jobs::JobError::Media { .. }),
        "not a media error: {}",
        f.error
    );
    Failure {
        message: f.error.to_string(),
        exit_code: f.error.exit_code(),
        steps: f.report.steps.len(),
    }
}

/// The job names the tape image `bad.tap` holding `bytes`: the error names the job's line of the
/// `tape` value, the file and `byte {offset}`, and neither the image nor any output is touched.
fn refused_tape(bytes: &[u8], offset: u64, what: &str) {
    let dir = scratch();
    std::fs::write(dir.join("bad.tap"), bytes).unwrap();
    let f = fail(&dir, &job_text("tape = { unit = 2, file = \"bad.tap\" }"));
    let image = dir.join("bad.tap");
    let want = format!("{}: byte {offset}: ", image.display());
    assert!(f.message.contains(&want), "{want:?} not in {:?}", f.message);
    assert!(f.message.contains(what), "{what:?} not in {:?}", f.message);
    // The job's location: line 6 (the `tape` line), column of the file name.
    assert!(
        f.message
            .starts_with(&format!("{}:6:", dir.join("job.toml").display())),
        "{}",
        f.message
    );
    assert_eq!(f.exit_code, 2);
    assert_eq!(f.steps, 0, "nothing ran");
    assert_eq!(
        std::fs::read(&image).unwrap(),
        bytes,
        "the image is unchanged"
    );
    assert!(!dir.join("p.dck").exists(), "no output written");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_truncated_record_names_its_start() {
    let good = good_tape();
    // Cut inside the second record's data: the record starts at byte 18.
    refused_tape(&good[..22], 18, "truncated");
    // Cut inside the second record's trailing length.
    refused_tape(&good[..good.len() - 6], 18, "truncated");
    // A length marker cut short at the end.
    refused_tape(&good[..20], 18, "");
}

#[test]
fn a_foreign_file_is_refused_at_byte_0() {
    refused_tape(
        b"6I19541953 0001 24000080000000000001\n",
        0,
        "not a SIMH .tap",
    );
    // A big first "length" (bytes of a PNG header) is refused too, without reading it.
    refused_tape(b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 0, "");
}

#[test]
fn lengths_that_disagree_name_the_record() {
    let mut b = good_tape();
    b[14] = 9; // the first record's trailing length: 10 at its start, 9 at its end
    refused_tape(&b, 0, "record length 10 at its start but 9");
    let mut b = good_tape();
    b[28] = 4; // the second record's trailing length
    refused_tape(&b, 18, "record length 5 at its start but 4");
}

#[test]
fn stray_bytes_after_the_last_object_are_refused_where_they_start() {
    let mut b = good_tape();
    let end = b.len() as u64;
    b.extend_from_slice(&[7, 0]);
    refused_tape(&b, end, "");
}

#[test]
fn a_half_gap_marker_is_refused() {
    let mut b = record(b"AB");
    let at = b.len() as u64;
    b.extend_from_slice(&0xFFFE_FFFFu32.to_le_bytes());
    refused_tape(&b, at, "");
}

/// A RAMAC file of `len` bytes is refused with its size; the file keeps its bytes.
fn refused_disk(len: usize) {
    let dir = scratch();
    let bytes: Vec<u8> = (0..len).map(|i| b"0123456789+ "[i % 12]).collect();
    std::fs::write(dir.join("ramac0.dsk"), &bytes).unwrap();
    let f = fail(
        &dir,
        &job_text("ramac = { unit = 1, file = \"ramac0.dsk\" }"),
    );
    let image = dir.join("ramac0.dsk");
    let offset = len.min(machine::media::DISK_IMAGE_BYTES);
    let want = format!("{}: byte {offset}: ", image.display());
    assert!(f.message.contains(&want), "{want:?} not in {:?}", f.message);
    assert!(
        f.message.contains(&format!("this one is {len} bytes")),
        "{}",
        f.message
    );
    assert!(f.message.contains("7200000"), "{}", f.message);
    assert_eq!(f.exit_code, 2);
    assert_eq!(f.steps, 0);
    assert_eq!(
        std::fs::read(&image).unwrap(),
        bytes,
        "the file is unchanged"
    );
    assert!(!dir.join("p.dck").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_disk_file_of_the_wrong_size_is_refused() {
    refused_disk(1);
    refused_disk(machine::media::DISK_IMAGE_BYTES - 1);
    refused_disk(machine::media::DISK_IMAGE_BYTES + 12);
}

#[test]
fn an_image_made_by_an_earlier_step_is_checked_when_mounted() {
    // Step 1 punches one card into p.dck (PCH 0027, then the blank word at 0000 halts); step 2
    // mounts that card file as a tape: refused at the mount, after step 1's outputs were written,
    // and p.dck keeps the card step 1 punched.
    let dir = scratch();
    let text = "[machine]\noptions = [\"652\"]\n\n[[step]]\nname = \"punch\"\n\
                punch = { file = \"p.dck\" }\nstorage_entry = \"7100270000\"\nstart = 8000\n\
                expect = { stop = \"halt\" }\n\n[[step]]\nname = \"mount\"\n\
                tape = { unit = 0, file = \"p.dck\" }\n";
    let job = dir.join("job.toml");
    std::fs::write(&job, text).unwrap();
    let f = jobs::run_job(&job, &jobs::RunOptions::default()).expect_err("step 2 should fail");
    let message = f.error.to_string();
    assert!(matches!(f.error, jobs::JobError::Media { .. }), "{message}");
    assert!(
        message.contains(&format!("{}: byte 0: ", dir.join("p.dck").display())),
        "{message}"
    );
    assert!(
        message.starts_with(&format!("{}:13:", job.display())),
        "{message}"
    );
    assert_eq!(f.report.steps.len(), 1, "step 1 ran");
    let punched = std::fs::read(dir.join("p.dck")).unwrap();
    assert_eq!(
        punched.iter().filter(|&&b| b == b'\n').count(),
        1,
        "one card"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn good_images_missing_files_and_new_tapes_are_accepted() {
    let dir = scratch();
    std::fs::write(dir.join("good.tap"), good_tape()).unwrap();
    std::fs::write(dir.join("empty.tap"), b"").unwrap();
    std::fs::write(dir.join("foreign.tap"), b"not a tape").unwrap();
    let text = "[machine]\noptions = [\"652\", \"653\"]\n\n\
                [[step]]\ntape = { unit = 0, file = \"good.tap\" }\n\n\
                [[step]]\ntape = { unit = 1, file = \"empty.tap\" }\n\n\
                [[step]]\ntape = { unit = 2, file = \"missing.tap\" }\n\n\
                [[step]]\ntape = { unit = 3, file = \"foreign.tap\", new = true }\n\n\
                [[step]]\nramac = { unit = 0, file = \"missing.dsk\" }\n\
                storage_entry = \"0100008000\"\nstart = 8000\nexpect = { stop = \"programmed\" }\n";
    let job = dir.join("job.toml");
    std::fs::write(&job, text).unwrap();
    let report =
        jobs::run_job(&job, &jobs::RunOptions::default()).unwrap_or_else(|f| panic!("{}", f.error));
    assert_eq!(report.steps.len(), 5);
    // Nothing wrote to the tapes: the images keep their bytes.
    assert_eq!(std::fs::read(dir.join("good.tap")).unwrap(), good_tape());
    assert_eq!(std::fs::read(dir.join("empty.tap")).unwrap(), b"");
    // A RAMAC unit never used leaves an empty file (SIMH creates it at the attach).
    let unused = std::fs::read(dir.join("missing.dsk")).unwrap_or_default();
    assert!(unused.is_empty(), "{} bytes", unused.len());
    std::fs::remove_dir_all(&dir).unwrap();
}
