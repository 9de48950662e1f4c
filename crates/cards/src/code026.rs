//! The IBM 026 keypunch "FORTRAN" character set as SIMH uses it for text deck files
//! (MACHINE.md §5.1): ASCII byte ↔ 12-row column punch.
//!
//! Rows: 12 = 0x800, 11 = 0x400, 0 = 0x200, 1..9 = 0x100 >> (n-1). Lowercase letters get
//! multi-zone punches (a = 12-0-1, j = 12-11-1, s = 11-0-2) that the 650 numeric decoders treat as
//! blank. The whole table is the one SIMH's card library uses for its 026 mode
//! (`ascii_to_hol_026` in `sim_card.c`), so deck files are read and written as the reference
//! writes them. Where two characters share a punch (`'`/`@` 4-8, `%`/`(` 0-4-8, `^`/`{` 11-7-8)
//! the one written back is the later in ASCII order (`@`, `(`, `{`), as SIMH's reverse table is
//! built by overwriting: the kit's joined decks hold `@` where a source had `'`.

/// Row bit of the 12 (Y, "high") punch.
pub const ROW_12: u16 = 0x800;
/// Row bit of the 11 (X, minus) punch.
pub const ROW_11: u16 = 0x400;
/// Row bit of the 0 punch.
pub const ROW_0: u16 = 0x200;
/// All the zone rows (12, 11, 0).
pub const ZONES: u16 = ROW_12 | ROW_11 | ROW_0;

/// The row bit of digit row `n` (0..=9); row 0 is a zone row too.
pub const fn digit_row(n: u8) -> u16 {
    if n == 0 {
        ROW_0
    } else {
        0x100 >> (n - 1)
    }
}

/// The punch of one special (non-alphanumeric) ASCII character, if it has one.
const fn special_punch(b: u8) -> Option<u16> {
    let h = match b {
        b' ' => 0x000,
        b'!' => ROW_11 | ROW_0,
        b'"' => 0x006,
        b'#' => 0x282,
        b'$' => 0x442,
        b'%' => 0x222,
        b'&' => ROW_12 | ROW_0,
        b'\'' => 0x022,
        b'(' => 0x222,
        b')' => 0x822,
        b'*' => 0x422,
        b'+' => ROW_12,
        b',' => 0x242,
        b'-' => ROW_11,
        b'.' => 0x842,
        b'/' => 0x300,
        b':' => 0x012,
        b';' => 0x40A,
        b'<' => 0x80A,
        b'=' => 0x042,
        b'>' => 0x00A,
        b'?' => 0x882,
        b'@' => 0x022,
        b'[' => 0x812,
        b'\\' => 0x20A,
        b']' => 0x412,
        b'^' => 0x406,
        b'_' => 0x082,
        b'`' => 0x212,
        b'{' => 0x406,
        b'|' => 0x806,
        b'}' => 0x805,
        b'~' => 0x005,
        _ => return None,
    };
    Some(h)
}

/// The 026 punch of an ASCII byte; `None` for control characters and bytes above 0x7E.
#[inline]
pub fn ascii_to_hol(b: u8) -> Option<u16> {
    match ASCII_TO_HOL[b as usize] {
        NO_PUNCH => None,
        h => Some(h),
    }
}

/// [`ascii_to_hol`]'s table entry of a byte without a punch (no 12-row code has bit 15).
const NO_PUNCH: u16 = 0x8000;

/// [`ascii_to_hol`] for every byte, worked out once at compile time (a deck file is read a
/// byte per column).
static ASCII_TO_HOL: [u16; 256] = {
    let mut table = [NO_PUNCH; 256];
    let mut b = 0;
    while b < 256 {
        if let Some(h) = punch_of(b as u8) {
            table[b] = h;
        }
        b += 1;
    }
    table
};

/// The rule of [`ascii_to_hol`].
const fn punch_of(b: u8) -> Option<u16> {
    match b {
        b'0'..=b'9' => Some(digit_row(b - b'0')),
        b'A'..=b'I' => Some(ROW_12 | digit_row(b - b'A' + 1)),
        b'J'..=b'R' => Some(ROW_11 | digit_row(b - b'J' + 1)),
        b'S'..=b'Z' => Some(ROW_0 | digit_row(b - b'S' + 2)),
        b'a'..=b'i' => Some(ROW_12 | ROW_0 | digit_row(b - b'a' + 1)),
        b'j'..=b'r' => Some(ROW_12 | ROW_11 | digit_row(b - b'j' + 1)),
        b's'..=b'z' => Some(ROW_11 | ROW_0 | digit_row(b - b's' + 2)),
        _ => special_punch(b),
    }
}

/// The character SIMH writes for a punched column; `None` when the punch has no character (the
/// card is then written in `~raw` form). Of two characters with the same punch, the later in
/// ASCII order.
pub fn hol_to_ascii(hol: u16) -> Option<char> {
    reverse_table()[(hol & 0xFFF) as usize].map(char::from)
}

/// The character the reference simulator's 650 panels see in a punched column (its
/// `sim_hol_to_ascii` in `i650_sys.c`, used by every wiring and by `carddeck print`): `?` for a
/// 12-punched 0 (12-0), `!` for an 11-punched 0 (11-0), otherwise the first ASCII character with
/// that punch, the aliases shown as `(` (0-4-8) and `-` (4-8), and `~` for a punch without a
/// character. (It differs from [`hol_to_ascii`], which gives what a deck file holds: `&` for
/// 12-0, `@` for 4-8.)
pub fn panel_char(hol: u16) -> char {
    let hol = hol & 0xFFF;
    match hol {
        0xA00 => return '?',
        0x600 => return '!',
        // The panels' table has `}` on 7-8 (the punch of `"`), so 12-7-9, `}` in deck files,
        // has no character there.
        0x805 => return '~',
        _ => {}
    }
    match first_table()[hol as usize] {
        Some(b'%') => '(',
        Some(b'@' | b'\'') => '-',
        Some(b) => b as char,
        None => '~',
    }
}

fn first_table() -> &'static [Option<u8>; 4096] {
    static TABLE: std::sync::OnceLock<[Option<u8>; 4096]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [None; 4096];
        for b in b' '..=b'~' {
            if let Some(h) = ascii_to_hol(b) {
                t[h as usize].get_or_insert(b);
            }
        }
        t
    })
}

fn reverse_table() -> &'static [Option<u8>; 4096] {
    static TABLE: std::sync::OnceLock<[Option<u8>; 4096]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [None; 4096];
        for b in b' '..=b'~' {
            if let Some(h) = ascii_to_hol(b) {
                t[h as usize] = Some(b);
            }
        }
        t
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_the_rule() {
        for b in 0..=255u8 {
            assert_eq!(ascii_to_hol(b), punch_of(b), "byte {b:#04x}");
        }
        assert_eq!(ascii_to_hol(b'A'), Some(ROW_12 | digit_row(1)));
        assert_eq!(ascii_to_hol(0x1b), None);
        assert_eq!(ascii_to_hol(0xff), None);
    }

    #[test]
    fn digits_and_letters() {
        assert_eq!(ascii_to_hol(b'0'), Some(0x200));
        assert_eq!(ascii_to_hol(b'1'), Some(0x100));
        assert_eq!(ascii_to_hol(b'9'), Some(0x001));
        assert_eq!(ascii_to_hol(b'A'), Some(0x900));
        assert_eq!(ascii_to_hol(b'I'), Some(0x801));
        assert_eq!(ascii_to_hol(b'J'), Some(0x500));
        assert_eq!(ascii_to_hol(b'R'), Some(0x401));
        assert_eq!(ascii_to_hol(b'S'), Some(0x280));
        assert_eq!(ascii_to_hol(b'Z'), Some(0x201));
        assert_eq!(ascii_to_hol(b'a'), Some(0xB00));
        assert_eq!(ascii_to_hol(b'j'), Some(0xD00));
        assert_eq!(ascii_to_hol(b's'), Some(0x680));
    }

    #[test]
    fn specials_of_the_spec() {
        let cases: &[(u8, u16)] = &[
            (b'&', 0xA00),
            (b'!', 0x600),
            (b'+', 0x800),
            (b'-', 0x400),
            (b'?', 0x882),
            (b'.', 0x842),
            (b')', 0x822),
            (b'$', 0x442),
            (b'*', 0x422),
            (b'/', 0x300),
            (b',', 0x242),
            (b'(', 0x222),
            (b'%', 0x222),
            (b'=', 0x042),
            (b'\'', 0x022),
            (b'@', 0x022),
            (b' ', 0x000),
        ];
        for &(c, h) in cases {
            assert_eq!(ascii_to_hol(c), Some(h), "{}", c as char);
        }
        assert_eq!(ascii_to_hol(b'\t'), None);
        assert_eq!(ascii_to_hol(0x7F), None);
    }

    #[test]
    fn every_printable_round_trips_except_aliases() {
        for b in b' '..=b'~' {
            let h = ascii_to_hol(b).unwrap();
            let back = hol_to_ascii(h).unwrap() as u8;
            match b {
                b'%' => assert_eq!(back, b'('),
                b'\'' => assert_eq!(back, b'@'),
                b'^' => assert_eq!(back, b'{'),
                _ => assert_eq!(back, b, "{}", b as char),
            }
        }
    }

    #[test]
    fn panel_characters() {
        assert_eq!(panel_char(0xA00), '?');
        assert_eq!(panel_char(0x600), '!');
        assert_eq!(panel_char(0x882), '?');
        assert_eq!(panel_char(0x022), '-');
        assert_eq!(panel_char(0x222), '(');
        assert_eq!(panel_char(0x406), '^');
        assert_eq!(panel_char(0x805), '~');
        assert_eq!(panel_char(0xFFF), '~');
        assert_eq!(panel_char(0xB00), 'a');
        assert_eq!(panel_char(0x900), 'A');
    }

    #[test]
    fn unpunchable_patterns_have_no_character() {
        assert_eq!(hol_to_ascii(0xFFF), None);
        assert_eq!(hol_to_ascii(0x003), None);
        assert_eq!(hol_to_ascii(0x000), Some(' '));
    }
}
