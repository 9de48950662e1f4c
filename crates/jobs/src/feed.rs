//! The reader's decks as streams: deck files read card by card as the 533 feeds them, so that a
//! job's memory is bounded by the machine, not by the size of its decks.
//!
//! A [`DeckFile`] is opened when a step attaches it to the reader: it is read once to the end
//! to decide its format (text or column binary, as [`cards::Deck::parse`] decides from the whole
//! file) and, for a text deck, to check every line up to the end-of-file card (a malformed
//! `~raw` line is an error naming `file:line:col` then, before the machine runs, as when the
//! deck was read whole); then it is rewound and read again one line (or 160 bytes) at a time as
//! the cards are needed. The file stays open while it is attached, so a deck step that replaces
//! the file (a rename, as every output is written) does not change what the reader reads.
//! Memory per deck: one line.
//!
//! A [`Feed`] is the reader's decks in order (a step's `decks = [...]`, joined as `att cdr1`
//! joins them): the session keeps the machine's hopper loaded from it ([`Feed::top_up`]) before
//! every piece of a run, with at least as many cards as the piece has instructions (an
//! instruction reads at most one card), so the machine never finds the hopper empty while the
//! feed still has cards — the run is the same as with the whole deck in the hopper.
//!
//! [`check_deck`] is the same reading for the job's preflight: errors, and the reader's
//! warnings (characters read as blank columns, columns past 80; the first one an error under
//! `--strict`), with nothing kept but the warnings.

use crate::error::{JobError, Location};
use crate::files::Warning;
use cards::deck::{self, ColumnBinaryTest, DeckLine};
use cards::Card;
use machine::Machine;
use std::collections::VecDeque;
use std::fs::File;
use std::io::{BufRead, BufReader, Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

/// Bytes read at a time.
const BUFFER: usize = 64 * 1024;

/// One deck file attached to the reader, read card by card.
#[derive(Debug)]
pub struct DeckFile {
    path: PathBuf,
    /// Where the job named the file (for a read error).
    at: Location,
    reader: BufReader<File>,
    binary: bool,
    /// Lines read so far (text decks).
    line: usize,
    /// The end of the file or the end-of-file card was reached.
    done: bool,
    buf: Vec<u8>,
}

impl DeckFile {
    /// Open a deck file, decide its format and check it (see the module docs); `at` is where
    /// the job named it.
    pub fn open(path: &Path, at: &Location) -> Result<DeckFile, JobError> {
        let mut deck = DeckFile::start(path, at)?;
        deck.check(&mut |_| Ok(()))?;
        deck.rewind()?;
        Ok(deck)
    }

    /// Open the file and decide its format; positioned at its start.
    fn start(path: &Path, at: &Location) -> Result<DeckFile, JobError> {
        let read_error = |source| JobError::Read {
            at: at.clone(),
            path: path.to_path_buf(),
            source,
        };
        let file = File::open(path).map_err(read_error)?;
        let mut reader = BufReader::with_capacity(BUFFER, file);
        let mut test = ColumnBinaryTest::default();
        while test.may_be_binary() {
            let chunk = reader.fill_buf().map_err(read_error)?;
            if chunk.is_empty() {
                break;
            }
            test.feed(chunk);
            let n = chunk.len();
            reader.consume(n);
        }
        let mut deck = DeckFile {
            path: path.to_path_buf(),
            at: at.clone(),
            reader,
            binary: test.is_column_binary(),
            line: 0,
            done: false,
            buf: Vec::new(),
        };
        deck.rewind()?;
        Ok(deck)
    }

    fn read_error(&self, source: std::io::Error) -> JobError {
        JobError::Read {
            at: self.at.clone(),
            path: self.path.clone(),
            source,
        }
    }

    fn rewind(&mut self) -> Result<(), JobError> {
        self.reader
            .seek(SeekFrom::Start(0))
            .map_err(|e| self.read_error(e))?;
        self.line = 0;
        self.done = false;
        Ok(())
    }

    /// Read every line to the end (or the end-of-file card), calling `each` with the deck at
    /// every card line (`buf` the line, `line` its number); an error at the first malformed
    /// line.
    fn check(
        &mut self,
        each: &mut dyn FnMut(&DeckFile) -> Result<(), JobError>,
    ) -> Result<(), JobError> {
        if self.binary {
            return Ok(());
        }
        while self.next_line()? {
            // only a line starting with `~` can be malformed or the end-of-file card
            if deck::is_tilde_line(&self.buf) && self.parse_line()? == DeckLine::EndOfFile {
                break;
            }
            each(self)?;
        }
        Ok(())
    }

    /// The next line into `buf` (without its LF); false at the end of the file.
    fn next_line(&mut self) -> Result<bool, JobError> {
        self.buf.clear();
        let n = self
            .reader
            .read_until(b'\n', &mut self.buf)
            .map_err(|e| self.read_error(e))?;
        if n == 0 {
            return Ok(false);
        }
        if self.buf.last() == Some(&b'\n') {
            self.buf.pop();
        }
        self.line += 1;
        Ok(true)
    }

    fn parse_line(&self) -> Result<DeckLine, JobError> {
        deck::parse_text_line(&self.buf, self.line).map_err(|e| JobError::Deck {
            at: Location {
                file: self.path.clone(),
                line: e.line,
                column: e.column,
            },
            message: e.message,
        })
    }

    /// The next card, `None` after the last one.
    pub fn next_card(&mut self) -> Result<Option<Card>, JobError> {
        if self.done {
            return Ok(None);
        }
        let card = if self.binary {
            let mut chunk = [0u8; 160];
            match self.reader.read_exact(&mut chunk) {
                Ok(()) => Some(deck::column_binary_card(&chunk)),
                Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => None,
                Err(e) => return Err(self.read_error(e)),
            }
        } else if self.next_line()? {
            match self.parse_line()? {
                DeckLine::Card(c) => Some(c),
                DeckLine::EndOfFile => None,
            }
        } else {
            None
        };
        self.done = card.is_none();
        Ok(card)
    }
}

/// Check a deck file named in a job without keeping its cards: the errors of reading it, and
/// the reader's warnings (with `strict`, the first warning is an error instead). The same
/// messages as [`crate::files::read_deck_checked`], which reads the deck whole.
pub fn check_deck(path: &Path, at: &Location, strict: bool) -> Result<Vec<Warning>, JobError> {
    let mut deck = DeckFile::start(path, at)?;
    let mut warnings = Vec::new();
    deck.check(&mut |d| {
        for w in deck::line_warnings(&d.buf, d.line) {
            warnings.push(Warning {
                at: Location {
                    file: d.path.clone(),
                    line: w.line,
                    column: w.column,
                },
                message: w.message,
            });
        }
        Ok(())
    })?;
    match warnings.first() {
        Some(w) if strict => Err(JobError::Deck {
            at: w.at.clone(),
            message: format!("{} (an error under --strict)", w.message),
        }),
        _ => Ok(warnings),
    }
}

/// The decks attached to the reader, in order, not yet in the hopper.
#[derive(Debug, Default)]
pub struct Feed {
    decks: VecDeque<DeckFile>,
}

impl Feed {
    /// The decks, opened and checked in order (an error names the first bad one).
    pub fn open(decks: &[(PathBuf, Location)]) -> Result<Feed, JobError> {
        let decks = decks
            .iter()
            .map(|(path, at)| DeckFile::open(path, at))
            .collect::<Result<_, _>>()?;
        Ok(Feed { decks })
    }

    /// True when every card has gone to the hopper.
    pub fn is_empty(&self) -> bool {
        self.decks.is_empty()
    }

    /// Add cards to reader 1's hopper until it holds at least `cards` (or the decks are
    /// through).
    pub fn top_up(&mut self, machine: &mut Machine, cards: usize) -> Result<(), JobError> {
        let have = machine.cards_in_hopper();
        if have >= cards || self.decks.is_empty() {
            return Ok(());
        }
        let mut more = Vec::with_capacity((cards - have).min(BUFFER));
        while more.len() < cards - have {
            let Some(deck) = self.decks.front_mut() else {
                break;
            };
            match deck.next_card()? {
                Some(card) => more.push(card),
                None => {
                    self.decks.pop_front();
                }
            }
        }
        machine.append_reader(more);
        Ok(())
    }

    /// Every card left, into the hopper (when the operator's console takes the machine over).
    pub fn empty_into(&mut self, machine: &mut Machine) -> Result<(), JobError> {
        self.top_up(machine, usize::MAX)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cards::Deck;
    use machine::{Config, Wiring};

    /// A file holding `bytes` in a fresh folder; the folder is removed on drop.
    struct Temp(PathBuf);

    impl Temp {
        fn new(tag: &str) -> Temp {
            static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
            let n = N.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            let d =
                std::env::temp_dir().join(format!("jobs-feed-{tag}-{}-{n}", std::process::id()));
            let _ = std::fs::remove_dir_all(&d);
            std::fs::create_dir_all(&d).unwrap();
            Temp(d)
        }
        fn file(&self, name: &str, bytes: &[u8]) -> PathBuf {
            let p = self.0.join(name);
            std::fs::write(&p, bytes).unwrap();
            p
        }
    }

    impl Drop for Temp {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    fn at() -> Location {
        Location {
            file: "job.toml".into(),
            line: 4,
            column: 9,
        }
    }

    fn streamed(path: &Path) -> Result<Vec<Card>, JobError> {
        let mut d = DeckFile::open(path, &at())?;
        let mut cards = Vec::new();
        while let Some(c) = d.next_card()? {
            cards.push(c);
        }
        assert_eq!(d.next_card()?, None, "the end stays the end");
        Ok(cards)
    }

    fn binary_sample() -> Vec<u8> {
        let mut c = Card::BLANK;
        c.columns[0] = 0xABC;
        c.columns[79] = 0x00F;
        Deck {
            cards: vec![c, Card::BLANK, c],
        }
        .to_column_binary()
    }

    /// Every form of the deck format, read as a stream, gives the cards of the whole-file
    /// parse: LF and CR LF, a last line without LF, empty lines, the end-of-file card (and what
    /// follows it unread), `~raw` lines, `~x` cards, an empty file, column binary, a text file
    /// whose length is a multiple of 160.
    #[test]
    fn a_streamed_deck_is_the_deck_read_whole() {
        let t = Temp::new("same");
        let raw = format!("~raw7777{}\r\n", "0001".repeat(79));
        let samples: Vec<Vec<u8>> = vec![
            b"AB\r\nCD\nEF".to_vec(),
            b"".to_vec(),
            b"\n".to_vec(),
            b"\n\n".to_vec(),
            b"1\n~\nnot read\n~raw9\n".to_vec(),
            b"1\n~   \r\n2\n".to_vec(),
            b"1\n~x\n".to_vec(),
            raw.clone().into_bytes(),
            format!("{raw}{raw}").into_bytes(),
            binary_sample(),
            "1".repeat(159)
                .into_bytes()
                .into_iter()
                .chain([b'\n'])
                .collect(),
            "0".repeat(320).into_bytes(),
            "é\x1bZ\n".into(),
        ];
        for (i, bytes) in samples.iter().enumerate() {
            let p = t.file(&format!("d{i}.dck"), bytes);
            let whole = Deck::parse(bytes).unwrap().cards;
            assert_eq!(streamed(&p).unwrap(), whole, "sample {i}: {bytes:?}");
        }
    }

    /// A malformed `~raw` line anywhere before the end-of-file card is found when the deck is
    /// opened (before any card is read), with the whole-file parse's place and message; one
    /// after the end-of-file card is never read.
    #[test]
    fn a_bad_raw_line_is_an_error_when_the_deck_is_opened() {
        let t = Temp::new("raw");
        let mut text = "1\n".repeat(2000);
        text.push_str("~raw0008\n");
        let p = t.file("bad.dck", text.as_bytes());
        let e = DeckFile::open(&p, &at()).unwrap_err();
        let whole = crate::files::read_deck(&p, &at()).unwrap_err().to_string();
        assert!(
            whole.starts_with(&format!("{}:2001:8: ", p.display())),
            "{whole}"
        );
        assert_eq!(e.to_string(), whole);
        let p = t.file("after.dck", b"1\n~\n~raw0008\n");
        assert_eq!(streamed(&p).unwrap().len(), 1);
    }

    /// A missing deck is an error naming where the job asked for it.
    #[test]
    fn a_missing_deck_names_where_it_was_asked_for() {
        let e = DeckFile::open(Path::new("/no/such/deck.dck"), &at()).unwrap_err();
        let s = e.to_string();
        assert!(
            s.starts_with("job.toml:4:9: cannot read /no/such/deck.dck"),
            "{s}"
        );
        let e = check_deck(Path::new("/no/such/deck.dck"), &at(), false).unwrap_err();
        assert!(e.to_string().starts_with("job.toml:4:9: "), "{e}");
    }

    /// The preflight's streamed check gives the warnings (and `--strict` errors) of the
    /// whole-file read, and none for a column-binary deck.
    #[test]
    fn the_streamed_check_warns_as_the_whole_file_read_does() {
        let t = Temp::new("check");
        let line80 = "1".repeat(80);
        let samples: Vec<Vec<u8>> = vec![
            format!("AB\x1bC\n{line80}X\nné\n{line80}   \n~\n\x1b\n").into_bytes(),
            b"~raw0001\nOK\n".to_vec(),
            b"~\xff\n".to_vec(),
            b"ok\n~raw0008\n".to_vec(),
            b"\x1b\n~raw0008\n".to_vec(),
            binary_sample(),
        ];
        for (i, bytes) in samples.iter().enumerate() {
            let p = t.file(&format!("w{i}.dck"), bytes);
            for strict in [false, true] {
                let whole = crate::files::read_deck_checked(&p, &at(), strict)
                    .map(|(_, w)| w)
                    .map_err(|e| e.to_string());
                let streamed = check_deck(&p, &at(), strict).map_err(|e| e.to_string());
                assert_eq!(streamed, whole, "sample {i}, strict {strict}");
            }
        }
    }

    /// A deck file replaced after it was attached (as a deck step writes files: a new file
    /// renamed over it) is read as it was when attached, as SIMH's open file is.
    #[test]
    fn an_attached_deck_replaced_on_disk_reads_on_as_attached() {
        let t = Temp::new("replace");
        let p = t.file("d.dck", b"1\n2\n3\n");
        let mut d = DeckFile::open(&p, &at()).unwrap();
        assert_eq!(d.next_card().unwrap(), Some(Card::from_text("1")));
        let q = t.file("new.dck", b"X\nY\nZ\nW\n");
        std::fs::rename(&q, &p).unwrap();
        assert_eq!(d.next_card().unwrap(), Some(Card::from_text("2")));
        assert_eq!(d.next_card().unwrap(), Some(Card::from_text("3")));
        assert_eq!(d.next_card().unwrap(), None);
    }

    /// The feed fills the hopper only as far as asked, deck after deck (an end-of-file card
    /// ends its own deck only), and gives everything left when the console takes over.
    #[test]
    fn the_feed_tops_the_hopper_up_deck_after_deck() {
        let t = Temp::new("feed");
        let a = t.file("a.dck", "1\n".repeat(250).as_bytes());
        let b = t.file("b.dck", b"2\n~\n9\n");
        let c = t.file("c.dck", b"3\n3\n");
        let named: Vec<(PathBuf, Location)> = [a, b, c].into_iter().map(|p| (p, at())).collect();
        let mut feed = Feed::open(&named).unwrap();
        let mut m = Machine::new(Config::default());
        m.load_reader(Vec::new(), Wiring::EightWord);
        feed.top_up(&mut m, 100).unwrap();
        assert_eq!(m.cards_in_hopper(), 100);
        feed.top_up(&mut m, 50).unwrap();
        assert_eq!(m.cards_in_hopper(), 100, "holds enough: nothing added");
        feed.top_up(&mut m, 252).unwrap();
        assert_eq!(m.cards_in_hopper(), 252);
        assert!(!feed.is_empty());
        feed.empty_into(&mut m).unwrap();
        assert_eq!(m.cards_in_hopper(), 253);
        assert!(feed.is_empty());
        assert!(Feed::default().is_empty());
    }
}
