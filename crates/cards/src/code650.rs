//! The 650 two-digit alphabetic code (SIMH table, MACHINE.md §5.7, SOAP.md §3).
//!
//! Five characters fill a word, two digits each, the first character in digits 10–9. Reading a
//! column alphabetically goes punch → character (026 table) → upper case → code; a character
//! outside the 650 set reads as blank (00). The 4-8 punch (`'`/`@`) is code 49, the second
//! code for minus, in [`hol_to_code`] (the 650's own code, which the host SOAP II keeps apart
//! from 30); the 533 wirings read it as the reference simulator does, as `-` = 30
//! (`wiring::alpha`). Punching goes code → character → punch, letters optionally in lower case.

use crate::code026;

/// The code of a 650 character; `None` for characters outside the set. The first match wins,
/// so `-` gives 30.
pub fn char_to_code(c: char) -> Option<u8> {
    let code = match c {
        ' ' => 0,
        '.' => 18,
        ')' => 19,
        '+' => 20,
        '$' => 28,
        '*' => 29,
        '-' => 30,
        '/' => 31,
        ',' => 38,
        '(' => 39,
        '=' => 48,
        'A'..='I' => 61 + (c as u8 - b'A'),
        'J'..='R' => 71 + (c as u8 - b'J'),
        'S'..='Z' => 82 + (c as u8 - b'S'),
        '0'..='9' => 90 + (c as u8 - b'0'),
        _ => return None,
    };
    Some(code)
}

/// The character of a code; `None` for an invalid code (SIMH displays `~`).
pub fn code_to_char(code: u8) -> Option<char> {
    let c = match code {
        0 => ' ',
        18 => '.',
        19 => ')',
        20 => '+',
        28 => '$',
        29 => '*',
        30 | 49 => '-',
        31 => '/',
        38 => ',',
        39 => '(',
        48 => '=',
        61..=69 => (b'A' + code - 61) as char,
        71..=79 => (b'J' + code - 71) as char,
        82..=89 => (b'S' + code - 82) as char,
        90..=99 => (b'0' + code - 90) as char,
        _ => return None,
    };
    Some(c)
}

/// The code read from one punched column (alphabetic reading): blank for anything outside the
/// 650 set, letters of either case as the upper-case code, the 4-8 punch as 49.
pub fn hol_to_code(hol: u16) -> u8 {
    if hol == 0x022 {
        return 49;
    }
    code026::hol_to_ascii(hol)
        .and_then(|c| char_to_code(c.to_ascii_uppercase()))
        .unwrap_or(0)
}

/// The punch for a code; letters in lower case when `lowercase`. Invalid codes punch blank.
pub fn code_to_hol(code: u8, lowercase: bool) -> u16 {
    let c = code_to_char(code).unwrap_or(' ');
    let c = if lowercase { c.to_ascii_lowercase() } else { c };
    code026::ascii_to_hol(c as u8).unwrap_or(0)
}

/// The characters of a word's codes, digits 10–9 first, `n` characters from the left. An
/// invalid code gives `~`, as the reference simulator's panels print and punch it (its code
/// table holds `~` for every unused code). Invalid bi-quinary digits count as 0.
pub fn word_chars(w: &biquinary::Word, n: usize) -> String {
    word_codes(w)
        .iter()
        .take(n)
        .map(|&c| code_to_char(c).unwrap_or('~'))
        .collect()
}

/// The five two-digit codes of a word, left to right.
pub fn word_codes(w: &biquinary::Word) -> [u8; 5] {
    let mut out = [0u8; 5];
    for (i, o) in out.iter_mut().enumerate() {
        let hi = 10 - 2 * i as u8;
        *o = crate::digit(w, hi) * 10 + crate::digit(w, hi - 1);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_whole_table() {
        let table = [
            (0, ' '),
            (18, '.'),
            (19, ')'),
            (20, '+'),
            (28, '$'),
            (29, '*'),
            (30, '-'),
            (31, '/'),
            (38, ','),
            (39, '('),
            (48, '='),
        ];
        for (code, c) in table {
            assert_eq!(code_to_char(code), Some(c));
            assert_eq!(char_to_code(c), Some(code));
        }
        for (i, c) in ('A'..='I').enumerate() {
            assert_eq!(char_to_code(c), Some(61 + i as u8));
            assert_eq!(code_to_char(61 + i as u8), Some(c));
        }
        for (i, c) in ('J'..='R').enumerate() {
            assert_eq!(char_to_code(c), Some(71 + i as u8));
            assert_eq!(code_to_char(71 + i as u8), Some(c));
        }
        for (i, c) in ('S'..='Z').enumerate() {
            assert_eq!(char_to_code(c), Some(82 + i as u8));
            assert_eq!(code_to_char(82 + i as u8), Some(c));
        }
        for (i, c) in ('0'..='9').enumerate() {
            assert_eq!(char_to_code(c), Some(90 + i as u8));
            assert_eq!(code_to_char(90 + i as u8), Some(c));
        }
        assert_eq!(code_to_char(49), Some('-'));
    }

    #[test]
    fn invalid_codes_and_chars() {
        let valid: Vec<u8> = (0..100).filter(|&c| code_to_char(c).is_some()).collect();
        assert_eq!(valid.len(), 1 + 11 + 9 + 9 + 8 + 10);
        for c in [60u8, 70, 80, 81, 100, 1, 17, 50] {
            assert_eq!(code_to_char(c), None, "{c}");
        }
        for c in ['a', '?', '&', '!', '%', '@', '\'', '#', '~'] {
            assert_eq!(char_to_code(c), None, "{c}");
        }
    }

    #[test]
    fn alphabetic_reading_of_punches() {
        let code = |b: u8| hol_to_code(code026::ascii_to_hol(b).unwrap());
        assert_eq!(code(b'a'), 61);
        assert_eq!(code(b'z'), 89);
        assert_eq!(code(b'%'), 39);
        assert_eq!(code(b'\''), 49);
        assert_eq!(code(b'@'), 49);
        for b in *b"&?!\"#:;<>[\\]^_`{|}~" {
            assert_eq!(code(b), 0, "{}", b as char);
        }
        assert_eq!(hol_to_code(0xFFF), 0);
    }

    #[test]
    fn punching_codes() {
        assert_eq!(code_to_hol(61, true), 0xB00);
        assert_eq!(code_to_hol(61, false), 0x900);
        assert_eq!(code_to_hol(49, true), 0x400);
        assert_eq!(code_to_hol(95, true), 0x010);
        assert_eq!(code_to_hol(7, true), 0);
    }
}
