//! The SOAP II card images the compiler emits, and their exact column layout.
//!
//! Columns (SOAP.md §2.3): 41 type, 42 sign, 43–47 location, 48–50 op, 51–55 D, 56 D tag,
//! 57–61 I, 62 I tag, 63–72 remarks; columns 1–40 blank. Every letter is lower case (an
//! upper-case A–I anywhere on a card would make SOAP II read it as a load card), and `?`/`&`
//! never appear. Data words live in regions: `x` (arrays and integration vectors), `t`
//! (temporaries and linkage words) and `k` (constants); their regional numbers are resolved
//! when the data block is laid out at the end of the compilation.

/// An address field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Addr {
    /// Blank (SOAP chooses the optimum word).
    Blank,
    /// Absolute 4-digit address.
    Abs(u16),
    /// A symbol (at most 5 characters, lower case).
    Sym(String),
    /// Array region `x`, regional number as given (≥ 0).
    X(i64),
    /// Scratch temporary number k (0-based).
    Temp(usize),
    /// Permanent temporary / linkage word number k (0-based).
    Perm(usize),
    /// Constant pool entry k (0-based).
    Const(usize),
}

/// An instruction or data card.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Ins {
    /// Location.
    pub loc: Addr,
    /// Mnemonic (lower case, 3 letters) — or two digits for a data word.
    pub op: String,
    /// Data address.
    pub d: Addr,
    /// Index tag of D (`a`, `b`, `c`).
    pub dtag: Option<char>,
    /// Instruction address.
    pub i: Addr,
    /// Minus sign (data words).
    pub negative: bool,
    /// Remarks (cut to 10 characters).
    pub remark: String,
    /// The source card it comes from (0 = none).
    pub card: usize,
}

/// One emitted card.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Card {
    /// Instruction or data word.
    Ins(Ins),
    /// Type-1 comment card (text in columns 43–72).
    Comment(String),
    /// A pseudo-operation (`blr`, `reg`, `equ`) with raw D and I fields.
    Pseudo {
        /// Op.
        op: &'static str,
        /// D field (5 characters).
        d: String,
        /// I field (5 characters).
        i: String,
        /// Remarks.
        remark: String,
    },
}

/// Where the regions start; filled in by the layout.
#[derive(Clone, Copy, Debug, Default)]
pub struct Regions {
    /// Number of scratch temporaries (Perm k follows them in region t).
    pub scratch: usize,
}

/// Keep only characters SOAP reads as themselves, lower case.
pub fn clean(text: &str) -> String {
    text.chars()
        .map(|c| {
            let c = c.to_ascii_lowercase();
            if c.is_ascii_alphanumeric() || " .)+$*-/,(=".contains(c) {
                c
            } else {
                ' '
            }
        })
        .collect()
}

fn field(s: &str, width: usize) -> String {
    let mut f: String = s.chars().take(width).collect();
    while f.chars().count() < width {
        f.push(' ');
    }
    f
}

impl Addr {
    /// The 5-column field.
    pub fn field(&self, regions: Regions) -> String {
        match self {
            Addr::Blank => "     ".to_string(),
            Addr::Abs(n) => format!(" {n:04}"),
            Addr::Sym(s) => field(s, 5),
            Addr::X(n) => format!("x{n:04}"),
            Addr::Temp(k) => format!("t{:04}", k + 1),
            Addr::Perm(k) => format!("t{:04}", regions.scratch + k + 1),
            Addr::Const(k) => format!("k{:04}", k + 1),
        }
    }
}

/// Format a card as its 80-column image (trailing blanks removed).
pub fn image(card: &Card, regions: Regions) -> String {
    let mut s = " ".repeat(40);
    match card {
        Card::Ins(ins) => {
            s.push(' ');
            s.push(if ins.negative { '-' } else { ' ' });
            s += &ins.loc.field(regions);
            s += &field(&ins.op, 3);
            s += &ins.d.field(regions);
            s.push(ins.dtag.unwrap_or(' '));
            s += &ins.i.field(regions);
            s.push(' ');
            s += &field(&clean(&ins.remark), 10);
        }
        Card::Comment(text) => {
            s.push('1');
            s.push(' ');
            s += &field(&clean(text), 30);
        }
        Card::Pseudo { op, d, i, remark } => {
            s += "       ";
            s += &field(op, 3);
            s += &field(d, 5);
            s.push(' ');
            s += &field(i, 5);
            s.push(' ');
            s += &field(&clean(remark), 10);
        }
    }
    s.trim_end().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_exact() {
        let ins = Ins {
            loc: Addr::Sym("10s".into()),
            op: "rau".into(),
            d: Addr::X(12),
            dtag: Some('a'),
            i: Addr::Abs(1403),
            negative: false,
            remark: "Sin ABC".into(),
            card: 0,
        };
        let img = image(&Card::Ins(ins), Regions::default());
        assert_eq!(&img[40..41], " ");
        assert_eq!(&img[42..47], "10s  ");
        assert_eq!(&img[47..50], "rau");
        assert_eq!(&img[50..55], "x0012");
        assert_eq!(&img[55..56], "a");
        assert_eq!(&img[56..61], " 1403");
        assert_eq!(&img[62..], "sin abc");
        assert!(!img.chars().any(|c| ('A'..='I').contains(&c)));
    }

    #[test]
    fn data_word_and_comment() {
        let ins = Ins {
            loc: Addr::Const(0),
            op: " 10".into(),
            d: Addr::Abs(0),
            dtag: None,
            i: Addr::Abs(51),
            negative: true,
            remark: String::new(),
            card: 0,
        };
        let img = image(&Card::Ins(ins), Regions::default());
        assert_eq!(&img[40..], " -k0001 10 0000  0051");
        let c = image(
            &Card::Comment("IF X<Y GO TO 10 & ?".into()),
            Regions::default(),
        );
        assert_eq!(&c[40..], "1 if x y go to 10");
    }
}
