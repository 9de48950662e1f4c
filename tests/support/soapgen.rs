//! A generator of random SOAP II source decks for the differential test (host assembler versus
//! the real SOAP II deck running on the emulator).
//!
//! Each deck is a random mix of instructions (every op family, index tags, drum / 800X / core
//! locations and addresses, blank fields, forward references, signs), numeric constants (also
//! SOAP's odd numeric fields such as ` 27  `), symbols (with `'`/`@`, the second minus code 49,
//! and upper case J–Z), regions (REG and regional addresses), BLR/BLA reservations, EQU/SYN,
//! HED, ALF, PAT, BOP, REL with type-2 relocatable cards, blank cards, comments and availability
//! cards as PAT punches them (read back as load cards, the only upper case A–I).
//!
//! Two families end in SOAP II's programmed stops, compared up to the stop: every tenth seed
//! (seed % 10 == 3) defines more than 400 symbols (stop 0111), and every tenth (seed % 10 == 7)
//! reserves nearly the whole drum with BLR first (stop 0222).
//!
//! It stays inside what SOAP II handles predictably (SOAP.md §13): no upper-case A–I outside
//! availability cards (that makes a load card), no I < D reservations (SOAP loops forever), no type 3–9 cards, type 2
//! only after REL and with regions C, D, F, no RBR/REQ, no SYN of non-drum values.

/// A seeded generator (`rand`'s `StdRng`, so a failing seed can be replayed), with the few
/// draws the generator needs.
pub struct Rng(rand::rngs::StdRng);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        use rand::SeedableRng;
        Rng(rand::rngs::StdRng::seed_from_u64(seed))
    }
    pub fn below(&mut self, n: u64) -> u64 {
        rand::RngExt::random_range(&mut self.0, 0..n)
    }
    pub fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len() as u64) as usize]
    }
}

/// Op mnemonics SOAP II accepts for instructions (lower case), grouped so every family appears.
const OPS: &[&str] = &[
    "nop", "hlt", "aup", "sup", "div", "alo", "slo", "aml", "sml", "mpy", "stl", "stu", "sda",
    "sia", "std", "srt", "srd", "slt", "sct", "nzu", "nze", "bmi", "bov", "rau", "rsu", "dvr",
    "ral", "rsl", "ram", "rsm", "ldd", "tlu", "rd1", "wr1", "rcd", "pch", "bd1", "bd2", "bd5",
    "bd8", "bd9", "bdo", "fad", "fsb", "fmp", "fdv", "fam", "fsm", "ufa", "nza", "nzb", "nzc",
    "bma", "bmb", "bmc", "raa", "rsa", "axa", "sxa", "rab", "rsb", "axb", "sxb", "rac", "rsc",
    "axc", "sxc", "ldi", "sti", "lib", "sib", "set", "rc1", "rd2", "wr2",
];

/// Symbol names: never a letter followed by four digits (that is a regional address).
const NAMES: &[&str] = &[
    "x", "y", "z", "one", "two", "ten", "loop", "next", "exit", "start", "temp", "sum", "cnt", "k",
    "m", "n", "w1", "w2", "w3", "out", "in", "tab", "pi", "e", "half", "r1x", "q", "save", "back",
    "go", "top", "end", "mask", "acc", "lo", "up", "t1", "t2", "t3", "t4",
];

/// One source card: the SOAP fields placed in their columns (41 type, 42 sign, 43–47 L, 48–50 op,
/// 51–55 D, 56 D tag, 57–61 I, 62 I tag, 63–72 remarks).
#[derive(Default)]
struct Fields {
    kind: char,
    sign: char,
    l: String,
    op: String,
    d: String,
    dtag: char,
    i: String,
    itag: char,
    remarks: String,
}

impl Fields {
    fn line(&self) -> String {
        let mut cols = vec![b' '; 72];
        let mut put = |col: usize, s: &str, width: usize| {
            for (k, b) in s.bytes().take(width).enumerate() {
                cols[col - 1 + k] = b;
            }
        };
        put(41, &self.kind.to_string(), 1);
        put(42, &self.sign.to_string(), 1);
        put(43, &self.l, 5);
        put(48, &self.op, 3);
        put(51, &self.d, 5);
        put(56, &self.dtag.to_string(), 1);
        put(57, &self.i, 5);
        put(62, &self.itag.to_string(), 1);
        put(63, &self.remarks, 10);
        String::from_utf8(cols).unwrap().trim_end().to_string()
    }
}

fn blank() -> Fields {
    Fields {
        kind: ' ',
        sign: ' ',
        dtag: ' ',
        itag: ' ',
        ..Fields::default()
    }
}

struct Gen {
    rng: Rng,
    regions: Vec<char>,
    used_names: Vec<String>,
    /// A REL card was generated (type-2 cards are safe after it).
    rel: bool,
}

impl Gen {
    fn symbol(&mut self) -> String {
        let base = *self.rng.pick(NAMES);
        let name = if self.rng.chance(30) {
            format!("{base}{}", self.rng.below(10))
        } else {
            base.to_string()
        };
        let name: String = name.chars().take(5).collect();
        if !self.used_names.contains(&name) {
            self.used_names.push(name.clone());
        }
        name
    }

    fn absolute(&mut self) -> String {
        let v = match self.rng.below(12) {
            0 => 8000 + *self.rng.pick(&[0u64, 1, 2, 3]),
            1 => 9000 + self.rng.below(60),
            2 => 8005 + self.rng.below(3),
            _ => self.rng.below(2000),
        };
        if self.rng.chance(3) {
            // SOAP's numeric part is 9999 unless the last four columns are digits
            return (*self.rng.pick(&[" 27  ", " 100 ", "  12 ", " 0 1 "])).to_string();
        }
        format!(" {v:04}")
    }

    fn address(&mut self) -> String {
        match self.rng.below(10) {
            0..=2 => String::new(),
            3..=6 => self.symbol(),
            7 | 8 => self.absolute(),
            _ => match self.regions.clone().as_slice() {
                [] => self.symbol(),
                rs => format!("{}{:04}", self.rng.pick(rs), 1 + self.rng.below(20)),
            },
        }
    }

    fn tag(&mut self) -> char {
        if self.rng.chance(8) {
            *self.rng.pick(&['a', 'b', 'c'])
        } else {
            ' '
        }
    }

    fn remarks(&mut self) -> String {
        if self.rng.chance(25) {
            (*self.rng.pick(&[
                "set x", "loop", "compute", "store it", "next", "a+b", "x(1)",
            ]))
            .to_string()
        } else {
            String::new()
        }
    }

    fn instruction(&mut self) -> Fields {
        let mut f = blank();
        f.op = (*self.rng.pick(OPS)).to_string();
        if self.rng.chance(10) && !f.op.contains(|c: char| ('a'..='i').contains(&c)) {
            f.op = f.op.to_uppercase(); // STU, NZU, SLT, ... (no 12-punch letters)
        }
        if self.rng.chance(25) {
            f.l = self.symbol();
        } else if self.rng.chance(4) {
            f.l = format!(" {:04}", self.rng.below(2000));
        } else if self.rng.chance(3) {
            f.l = format!(
                " {:04}",
                *self
                    .rng
                    .pick(&[8000u64, 8001, 8002, 8003, 9000, 9031, 9059])
            );
        }
        if self.rng.chance(5) {
            f.sign = '-';
        }
        let shift = matches!(f.op.as_str(), "srt" | "srd" | "slt" | "sct");
        f.d = if shift {
            format!(" {:04}", self.rng.below(10))
        } else {
            self.address()
        };
        f.dtag = self.tag();
        f.i = self.address();
        f.itag = self.tag();
        f.remarks = self.remarks();
        f
    }

    fn constant(&mut self) -> Fields {
        let mut f = blank();
        f.l = self.symbol();
        f.sign = if self.rng.chance(30) { '-' } else { ' ' };
        f.op = if self.rng.chance(10) {
            // ` 0 ` is not op 00: it stops SOAP II (Opcode Execution Error), keep it rare
            let d = if self.rng.chance(3) {
                0
            } else {
                1 + self.rng.below(9)
            };
            format!(" {d} ")
        } else {
            format!(" {:02}", self.rng.below(100))
        };
        f.d = format!(" {:04}", self.rng.below(10000));
        f.i = format!(" {:04}", self.rng.below(10000));
        f
    }

    fn pseudo(&mut self) -> Vec<Fields> {
        let mut f = blank();
        match self.rng.below(9) {
            0 => {
                let letter = *self.rng.pick(&['p', 'r', 's', 't', 'u', 'v', 'w']);
                let start = 100 + self.rng.below(1800);
                let len = self.rng.below(8);
                f.op = "reg".into();
                f.d = format!("{letter}{start:04}");
                f.i = format!(" {:04}", start + len);
                if !self.regions.contains(&letter) {
                    self.regions.push(letter);
                }
            }
            1 | 2 => {
                let start = self.rng.below(1990);
                f.op = if self.rng.chance(70) { "blr" } else { "bla" }.into();
                f.d = format!(" {start:04}");
                f.i = format!(" {:04}", start + self.rng.below(10));
            }
            3 | 4 => {
                f.op = if self.rng.chance(50) { "equ" } else { "syn" }.into();
                f.d = self.symbol();
                f.i = match self.rng.below(3) {
                    0 => {
                        let s = self.used_names.clone();
                        (*self.rng.pick(&s)).clone()
                    }
                    _ => format!(" {:04}", self.rng.below(2000)),
                };
            }
            5 => {
                f.op = "hed".into();
                f.d = if self.rng.chance(60) {
                    (*self.rng.pick(&["j", "k", "x", "z", "'", "-", "1"])).to_string()
                } else {
                    String::new()
                };
            }
            6 => {
                f.op = "alf".into();
                f.l = self.symbol();
                f.sign = if self.rng.chance(20) { '-' } else { ' ' };
                f.d = (*self.rng.pick(&[
                    "hello", "x=1", "soap", "  ab", "(y)", "it's", "a@b", "$-,./",
                ]))
                .to_string();
                f.i = if self.rng.chance(50) {
                    String::new()
                } else {
                    "world".into()
                };
            }
            7 => {
                f.kind = '1';
                f.l = "comme".into();
                f.op = "nt ".into();
                f.d = "text ".into();
                f.remarks = "here".into();
            }
            _ => f.op = "pat".into(),
        }
        vec![f]
    }

    /// A rarer card: BOP, a blank card, or a type-2 (relocatable) card after REL.
    fn rare(&mut self) -> Fields {
        let mut f = blank();
        match self.rng.below(6) {
            0 => f.op = "bop".into(),
            1 => {}
            2 | 3 => {
                // an illegal or blank op: BLANK OP, the word keeps the last op digits
                f = self.instruction();
                f.op = (*self.rng.pick(&["xyz", "   ", "rax", "tle"])).into();
            }
            _ if self.rel => {
                f = self.instruction();
                f.kind = '2';
                // a region letter other than C, D, F sends SOAP II into unrelated code, and a
                // blank field (or any numeric part 9999) is not optimised (SOAP.md §10): both
                // unsupported
                let reloc = |g: &mut Gen, field: &mut String| {
                    let regional = field.len() == 5
                        && field[1..].bytes().all(|b| b.is_ascii_digit())
                        && !field.starts_with(' ');
                    let odd = field.starts_with(' ')
                        && !(field.len() == 5 && field[1..].bytes().all(|b| b.is_ascii_digit()));
                    if regional || odd || field.trim().is_empty() || g.rng.chance(60) {
                        let letter = *g.rng.pick(&['c', 'd', 'f']);
                        *field = format!("{letter}{:04}", g.rng.below(1000));
                    }
                };
                reloc(self, &mut f.d);
                reloc(self, &mut f.i);
                if self.rng.chance(50) {
                    f.l = format!(" {:04}", self.rng.below(1000));
                }
            }
            _ => {
                self.rel = true;
                f.op = "rel".into();
                f.d = format!(" {:04}", self.rng.below(500));
                f.i = format!(" {:04}", self.rng.below(50));
            }
        }
        f
    }

    /// An availability card as PAT punches it (SOAP.md §11, read back as a load card): position
    /// p, for each of the four 500-word groups the word `00 LLLL HHHH` (first and last word of the
    /// position in the group) and ten availability digits, every units column 12-punched.
    fn availability_card(&mut self) -> String {
        let zoned = |w: u64| {
            let s = format!("{w:010}");
            let units = s.as_bytes()[9] - b'0';
            let z = if units == 0 {
                '?'
            } else {
                (b'A' + units - 1) as char
            };
            format!("{}{z}", &s[..9])
        };
        let p = self.rng.below(50);
        let mut card = String::new();
        for g in 0..4 {
            let first = 500 * g + p;
            card.push_str(&zoned(first * 10_000 + first + 450));
            let bits = (0..10).fold(0u64, |a, _| a * 10 + u64::from(self.rng.chance(80)));
            card.push_str(&zoned(bits));
        }
        card
    }

    /// A name for the symbol-table family: letter, three digits, letter (never regional).
    fn fresh(&mut self, n: u64) -> String {
        let a = (b'j' + (n % 17) as u8) as char;
        let z = (b'j' + (n / 17 % 17) as u8) as char;
        format!("{a}{:03}{z}", n % 1000)
    }

    /// More than 400 symbols: SOAP II stops with 0111.
    fn many_symbols(&mut self, lines: &mut Vec<String>) {
        let mut n = self.rng.below(100);
        for _ in 0..230 + self.rng.below(40) {
            let mut f = self.instruction();
            f.l = self.fresh(n);
            f.d = self.fresh(n + 1);
            n += 2;
            lines.push(f.line());
        }
    }

    /// The drum nearly reserved by BLR, then instructions: SOAP II stops with 0222.
    fn fill_drum(&mut self, lines: &mut Vec<String>) {
        let mut f = blank();
        f.op = "blr".into();
        f.d = format!(" {:04}", self.rng.below(20));
        f.i = format!(" {:04}", 1940 + self.rng.below(50));
        lines.push(f.line());
        for _ in 0..60 {
            let f = if self.rng.chance(80) {
                self.instruction()
            } else {
                self.constant()
            };
            lines.push(f.line());
        }
    }
}

/// A random SOAP II source deck (text, one card per line, LF line ends).
pub fn generate(seed: u64) -> String {
    let mut g = Gen {
        rng: Rng::new(seed),
        regions: Vec::new(),
        used_names: vec!["x".into()],
        rel: false,
    };
    let cards = 40 + g.rng.below(120);
    let mut lines = Vec::new();
    match seed % 10 {
        3 => g.many_symbols(&mut lines),
        7 => g.fill_drum(&mut lines),
        _ => {}
    }
    for _ in 0..cards {
        let fields = match g.rng.below(40) {
            0..=24 => vec![g.instruction()],
            25..=31 => vec![g.constant()],
            32 | 33 => vec![g.rare()],
            34 if g.rng.chance(25) => {
                lines.push(g.availability_card());
                continue;
            }
            // PAT punches 50 cards: keep it rare.
            _ => g.pseudo(),
        };
        lines.extend(fields.iter().map(Fields::line));
    }
    for (n, line) in lines.iter_mut().enumerate() {
        if line.len() == 80 {
            continue; // an availability card
        }
        // columns 1-40 and 73-80 are ignored (no 12-punch letters there either)
        if g.rng.chance(5) {
            let junk = *g
                .rng
                .pick(&["program x  ", "jk.lm,(n) ", "0123456789", "-+*/$=    "]);
            let mut cols: Vec<u8> = format!("{line:72}").into_bytes();
            cols[..junk.len()].copy_from_slice(junk.as_bytes());
            *line = String::from_utf8(cols).unwrap().trim_end().to_string();
        }
        if g.rng.chance(10) {
            *line = format!("{line:72}{:08}", 10 * n);
        }
    }
    let mut text = lines.join("\n");
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decks_are_deterministic_lower_case_and_within_72_columns_but_availability_cards() {
        assert_eq!(generate(7), generate(7));
        assert_ne!(generate(7), generate(8));
        for seed in 0..50 {
            for line in generate(seed).lines() {
                assert!(line.len() <= 80, "{line:?}");
                let availability = line.len() == 80 && line.starts_with("0000");
                assert!(
                    availability || !line.bytes().any(|b| (b'A'..=b'I').contains(&b)),
                    "{line:?}"
                );
            }
        }
    }
}
