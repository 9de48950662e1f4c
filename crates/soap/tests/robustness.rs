//! Robustness: random decks never make the assembler panic, and its outputs keep their shape
//! (one print line per punched card, at most 80 columns per card, an error diagnostic for every
//! halt).

/// A seeded generator (`rand`'s `StdRng`: replayable from its seed).
struct Rng(rand::rngs::StdRng);

impl Rng {
    fn new(seed: u64) -> Rng {
        use rand::SeedableRng;
        Rng(rand::rngs::StdRng::seed_from_u64(seed))
    }
    fn next(&mut self) -> u64 {
        rand::RngExt::random(&mut self.0)
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[(self.next() % items.len() as u64) as usize]
    }
}

const OPS: &[&str] = &[
    "rau", "ral", "alo", "stl", "stu", "std", "ldd", "mpy", "div", "nzu", "nze", "bmi", "srt",
    "srd", "sct", "raa", "axb", "hlt", "nop", "pch", "rcd", "tlu", "fad", "bd1", " 00", " 69",
    " 1 ", "xyz", "   ", "equ", "syn", "req", "blr", "bla", "reg", "rbr", "rel", "hed", "alf",
    "pat", "bop", "ufa",
];
const ADDRS: &[&str] = &[
    "     ", " 0000", " 0100", " 1999", " 8002", " 8003", " 8001", " 9000", " 9059", " 9999",
    " 2500", " 100 ", "p0001", "p0000", "q0003", "c0010", "d0020", "f0030", "x    ", "y    ",
    "loop ", "a.b  ", "01000", "tab  ", "out  ", "z    ", " 1951", " 1960",
];
const TAGS: &[&str] = &[" ", " ", " ", "a", "b", "c", "j", "1"];
const TYPES: &[&str] = &[" ", " ", " ", " ", " ", "1", "2"];
const SIGNS: &[&str] = &[" ", " ", " ", "-"];

fn random_card(r: &mut Rng) -> String {
    format!(
        "{:40}{}{}{}{}{}{}{}{}",
        "",
        r.pick(TYPES),
        r.pick(SIGNS),
        r.pick(ADDRS),
        r.pick(OPS),
        r.pick(ADDRS),
        r.pick(TAGS),
        r.pick(ADDRS),
        r.pick(TAGS),
    )
}

/// (load instruction + location, word) of every generating card.
fn loads(deck: &[String]) -> Vec<(String, String)> {
    deck.iter()
        .filter(|c| c.starts_with("6I1954"))
        .map(|c| {
            (
                format!("{}{}", &c[0..10], &c[20..30]),
                c[30..40].to_string(),
            )
        })
        .collect()
}

#[test]
fn random_decks_do_not_panic() {
    let mut r = Rng::new(0x9e37_79b9_7f4a_7c15);
    for _ in 0..300 {
        let n = 1 + (r.next() % 300) as usize;
        let mut src = String::new();
        for _ in 0..n {
            src.push_str(&random_card(&mut r));
            src.push('\n');
        }
        let a = soap::assemble(&src, &soap::Options::default());
        assert_eq!(a.deck.len(), a.print.len());
        assert_eq!(a.deck.len(), a.listing.len());
        assert!(a.deck.iter().all(|c| c.len() <= 80 && c.is_ascii()));
        if a.halt.is_some() {
            assert!(a
                .diagnostics
                .iter()
                .any(|d| d.severity == soap::Severity::Error));
        }
        let _ = a.to_json();
        let _ = a.listing_text();
        let d = soap::disassemble(&a.deck_text());
        assert!(d.notes.is_empty(), "own decks disassemble: {:?}", d.notes);
        let back = d.lines;
        // A blank location after a tagged drum D can be 2000-7999 (SOAP II does not check it);
        // no source card can state such a location, so those decks cannot round-trip.
        let odd_location = a
            .listing
            .iter()
            .any(|e| e.word.is_some() && e.location.is_some_and(|l| (2000..8000).contains(&l)));
        if !odd_location && !back.is_empty() {
            let again = soap::assemble(&(back.join("\n") + "\n"), &soap::Options::default());
            assert_eq!(
                loads(&again.deck),
                loads(&a.deck),
                "disassembly must reassemble to the same loads"
            );
        }
        if r.next() % 10 == 3 {
            let opts = soap::Options {
                optimizer: soap::Optimizer::Better,
                ..Default::default()
            };
            let b = soap::assemble(&src, &opts);
            assert_eq!(b.deck.len(), a.deck.len());
            assert!(b.lost_word_times() <= a.lost_word_times());
        }
    }
}

#[test]
fn arbitrary_bytes_do_not_panic() {
    let mut r = Rng::new(12345);
    for _ in 0..200 {
        let n = (r.next() % 4000) as usize;
        let bytes: Vec<u8> = (0..n).map(|_| (r.next() % 128) as u8).collect();
        let text = String::from_utf8_lossy(&bytes);
        let a = soap::assemble(&text, &soap::Options::default());
        assert_eq!(a.deck.len(), a.print.len());
        let _ = soap::disassemble(&text);
    }
}
