//! Pictures of punched cards, as an IBM card looks: the 80 columns with the digits 0–9 printed
//! in rows 0–9, the rectangular holes of rows 12, 11 and 0–9, the column numbers, and the
//! interpreted text that the 026 keypunch prints along the top edge.
//!
//! Three renderings of the same geometry: [`text`] for a terminal (holes drawn with `█`), [`svg`]
//! (vector, one card or a strip of cards one under the other) and [`raster`] (RGB pixels for a
//! PNG, drawn with the public-domain `font8x8` glyphs). No file I/O: the caller writes the bytes.
//!
//! Geometry (the standard IBM 5081 card, in hundredths of an inch): 737.5 × 325, the top-left
//! corner cut; column c (1–80) centred at x = 25.1 + 8.7 (c − 1); row 12 centred at y = 25,
//! row 11 at 50, row 0 at 75, row n at 75 + 25 n; a hole is 5.5 wide and 12.5 high. The
//! interpreted text is the character of each column in the deck file's character set (SIMH's 026
//! code, lower case kept, a column without a character left blank).

use crate::card::Card;
use crate::code026;

/// Card width, 1/100 inch.
pub const WIDTH: f64 = 737.5;
/// Card height, 1/100 inch.
pub const HEIGHT: f64 = 325.0;
/// Space between two cards of a strip (and the caption), 1/100 inch.
const GAP: f64 = 30.0;
/// Hole width and height.
const HOLE: (f64, f64) = (5.5, 12.5);
/// The top-left corner cut (both legs).
const CUT: f64 = 25.0;

/// The punch rows from top to bottom: 12, 11, 0, 1, …, 9.
pub const ROWS: [&str; 12] = ["12", "11", "0", "1", "2", "3", "4", "5", "6", "7", "8", "9"];

/// The row bit of row index `r` (0 = row 12, 1 = row 11, 2 = row 0, 3 = row 1, … 11 = row 9).
const fn row_bit(r: usize) -> u16 {
    0x800 >> r
}

/// Centre x of column `c` (1-based).
fn col_x(c: usize) -> f64 {
    25.1 + 8.7 * (c as f64 - 1.0)
}

/// Centre y of row index `r` (0 = row 12).
fn row_y(r: usize) -> f64 {
    25.0 * (r as f64 + 1.0)
}

/// The interpreted character of column `c` (1-based): blank when the column has no character.
fn interpreted(card: &Card, c: usize) -> char {
    card.column(c)
        .and_then(code026::hol_to_ascii)
        .unwrap_or(' ')
}

/// A terminal picture of one card: a frame, the interpreted text on top, one line per row with
/// `█` for a hole and the printed digit (rows 0–9) or a blank where there is none, and a
/// column ruler. 88 characters wide.
pub fn text(card: &Card, caption: &str) -> String {
    let mut s = String::new();
    s.push_str(&format!("    {caption}\n"));
    s.push_str("    ");
    s.push('╱');
    s.push_str(&"─".repeat(79));
    s.push_str("┐\n");
    s.push_str("   ╱");
    for c in 1..=80 {
        s.push(interpreted(card, c));
    }
    s.push_str("│\n");
    for (r, name) in ROWS.iter().enumerate() {
        s.push_str(&format!("{name:>3}│"));
        for c in 1..=80 {
            let punched = card.column(c).unwrap_or(0) & row_bit(r) != 0;
            s.push(if punched {
                '█'
            } else if r >= 2 {
                name.chars().next().unwrap_or(' ')
            } else {
                ' '
            });
        }
        s.push_str("│\n");
    }
    s.push_str("   └");
    s.push_str(&"─".repeat(80));
    s.push_str("┘\n");
    let mut ruler = vec![' '; 81];
    for c in [1usize, 10, 20, 30, 40, 50, 60, 70, 80] {
        let label = c.to_string();
        let start = (c + 1).saturating_sub(label.len()).max(1);
        for (k, ch) in label.chars().enumerate() {
            if let Some(slot) = ruler.get_mut(start + k - 1) {
                *slot = ch;
            }
        }
    }
    s.push_str("    ");
    s.push_str(ruler.iter().collect::<String>().trim_end());
    s.push('\n');
    s
}

fn escape(c: char) -> String {
    match c {
        '&' => "&amp;".into(),
        '<' => "&lt;".into(),
        '>' => "&gt;".into(),
        '"' => "&quot;".into(),
        '\'' => "&apos;".into(),
        c => c.to_string(),
    }
}

/// The outline of a card whose top edge is at `y0`: a rectangle with the top-left corner cut.
fn outline(y0: f64) -> String {
    format!("M{CUT},{y0} H{WIDTH} V{} H0 V{} Z", y0 + HEIGHT, y0 + CUT)
}

/// An SVG picture of `cards` (each with its caption, e.g. `card 3`), one under the other.
/// Units are hundredths of an inch; the picture is drawn at one pixel per unit.
pub fn svg(cards: &[(String, Card)]) -> String {
    let n = cards.len().max(1) as f64;
    let height = n * (HEIGHT + GAP);
    let mut s = String::new();
    s.push_str(&format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{height}\" viewBox=\"0 0 {WIDTH} {height}\">\n"
    ));
    s.push_str("<style>\n");
    s.push_str("  .card { fill: #f4e9c4; stroke: #8a7a50; stroke-width: 1; }\n");
    s.push_str("  .digit { font: 7px monospace; fill: #9c4a2c; text-anchor: middle; }\n");
    s.push_str("  .colno { font: 3.6px monospace; fill: #9c4a2c; text-anchor: middle; }\n");
    s.push_str("  .text { font: bold 9px monospace; fill: #222; text-anchor: middle; }\n");
    s.push_str("  .hole { fill: #1d1d1d; }\n");
    s.push_str("  .caption { font: 10px sans-serif; fill: #444; }\n");
    s.push_str("</style>\n");
    for (k, (caption, card)) in cards.iter().enumerate() {
        let y0 = k as f64 * (HEIGHT + GAP);
        s.push_str(&format!("<g><title>{}</title>\n", esc_str(caption)));
        s.push_str(&format!("<path class=\"card\" d=\"{}\"/>\n", outline(y0)));
        for c in 1..=80 {
            let x = col_x(c);
            let ch = interpreted(card, c);
            if ch != ' ' {
                s.push_str(&format!(
                    "<text class=\"text\" x=\"{x:.1}\" y=\"{:.1}\">{}</text>\n",
                    y0 + 13.0,
                    escape(ch)
                ));
            }
            let punches = card.column(c).unwrap_or(0);
            for (r, row_name) in ROWS.iter().enumerate() {
                let y = y0 + row_y(r);
                if punches & row_bit(r) != 0 {
                    s.push_str(&format!(
                        "<rect class=\"hole\" x=\"{:.2}\" y=\"{:.2}\" width=\"{}\" height=\"{}\"/>\n",
                        x - HOLE.0 / 2.0,
                        y - HOLE.1 / 2.0,
                        HOLE.0,
                        HOLE.1
                    ));
                } else if r >= 2 {
                    s.push_str(&format!(
                        "<text class=\"digit\" x=\"{x:.1}\" y=\"{:.1}\">{}</text>\n",
                        y + 2.5,
                        row_name
                    ));
                }
            }
            for y in [y0 + row_y(2) + 9.0, y0 + row_y(11) + 10.0] {
                s.push_str(&format!(
                    "<text class=\"colno\" x=\"{x:.1}\" y=\"{y:.1}\">{c}</text>\n"
                ));
            }
        }
        s.push_str(&format!(
            "<text class=\"caption\" x=\"2\" y=\"{:.1}\">{}</text>\n</g>\n",
            y0 + HEIGHT + 14.0,
            esc_str(caption)
        ));
    }
    s.push_str("</svg>\n");
    s
}

fn esc_str(s: &str) -> String {
    s.chars().map(escape).collect()
}

/// An RGB picture: `width` × `height` pixels, three bytes per pixel, rows top to bottom.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Raster {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGB bytes, row-major.
    pub rgb: Vec<u8>,
}

const BACKGROUND: [u8; 3] = [255, 255, 255];
const CARD: [u8; 3] = [0xf4, 0xe9, 0xc4];
const EDGE: [u8; 3] = [0x8a, 0x7a, 0x50];
const PRINT: [u8; 3] = [0x9c, 0x4a, 0x2c];
const HOLE_RGB: [u8; 3] = [0x1d, 0x1d, 0x1d];
const INK: [u8; 3] = [0x22, 0x22, 0x22];

impl Raster {
    fn new(width: u32, height: u32) -> Raster {
        let rgb = BACKGROUND
            .iter()
            .copied()
            .cycle()
            .take(width as usize * height as usize * 3)
            .collect();
        Raster { width, height, rgb }
    }

    fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x < 0 || y < 0 || x >= self.width as i64 || y >= self.height as i64 {
            return;
        }
        let i = (y as usize * self.width as usize + x as usize) * 3;
        self.rgb[i..i + 3].copy_from_slice(&c);
    }

    /// The colour at (x, y) (for tests).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = (y as usize * self.width as usize + x as usize) * 3;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    fn fill(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, c: [u8; 3]) {
        for y in x_range(y0, y1) {
            for x in x_range(x0, x1) {
                self.put(x, y, c);
            }
        }
    }

    /// One 8×8 glyph scaled by `size/8`, its top-left corner at (x, y).
    fn glyph(&mut self, ch: char, x: f64, y: f64, size: f64, c: [u8; 3]) {
        use font8x8::UnicodeFonts;
        let Some(bits) = font8x8::BASIC_FONTS.get(ch) else {
            return;
        };
        let cell = size / 8.0;
        for (row, byte) in bits.iter().enumerate() {
            for col in 0..8 {
                if byte & (1 << col) != 0 {
                    let (px, py) = (x + col as f64 * cell, y + row as f64 * cell);
                    self.fill(px, py, px + cell, py + cell, c);
                }
            }
        }
    }
}

/// The pixel indices covered by [a, b).
fn x_range(a: f64, b: f64) -> std::ops::Range<i64> {
    (a.round() as i64)..(b.round() as i64).max(a.round() as i64 + 1)
}

/// A raster picture of `cards` one under the other, `scale` pixels per 1/100 inch (2 gives a
/// 1475 × 650-pixel card, the digits 14 pixels high).
pub fn raster(cards: &[(String, Card)], scale: f64) -> Raster {
    let n = cards.len().max(1) as f64;
    let w = (WIDTH * scale).ceil() as u32;
    let h = (n * (HEIGHT + GAP) * scale).ceil() as u32;
    let mut r = Raster::new(w, h);
    for (k, (caption, card)) in cards.iter().enumerate() {
        let y0 = k as f64 * (HEIGHT + GAP);
        // the card with its corner cut, and a one-pixel edge
        for py in 0..(HEIGHT * scale).ceil() as i64 {
            let yy = py as f64 / scale;
            let x_start = if yy < CUT { CUT - yy } else { 0.0 };
            for px in (x_start * scale).round() as i64..(WIDTH * scale).ceil() as i64 {
                let edge = py == 0
                    || px == (x_start * scale).round() as i64
                    || px == (WIDTH * scale).ceil() as i64 - 1
                    || py == (HEIGHT * scale).ceil() as i64 - 1;
                r.put(
                    px,
                    (y0 * scale).round() as i64 + py,
                    if edge { EDGE } else { CARD },
                );
            }
        }
        let s = scale;
        for c in 1..=80 {
            let x = col_x(c);
            let ch = interpreted(card, c);
            if ch != ' ' {
                r.glyph(ch, (x - 4.0) * s, (y0 + 4.0) * s, 8.0 * s, INK);
            }
            let punches = card.column(c).unwrap_or(0);
            for (row, row_name) in ROWS.iter().enumerate() {
                let y = y0 + row_y(row);
                if punches & row_bit(row) != 0 {
                    r.fill(
                        (x - HOLE.0 / 2.0) * s,
                        (y - HOLE.1 / 2.0) * s,
                        (x + HOLE.0 / 2.0) * s,
                        (y + HOLE.1 / 2.0) * s,
                        HOLE_RGB,
                    );
                } else if row >= 2 {
                    let d = row_name.chars().next().unwrap_or('0');
                    r.glyph(d, (x - 3.0) * s, (y - 3.0) * s, 6.0 * s, PRINT);
                }
            }
        }
        for (i, ch) in caption.chars().enumerate() {
            r.glyph(
                ch,
                (2.0 + 8.0 * i as f64) * s,
                (y0 + HEIGHT + 6.0) * s,
                8.0 * s,
                INK,
            );
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    fn card() -> Card {
        Card::from_text("6I1954195C      0001240000800?600100000E  startrau 0100")
    }

    #[test]
    fn text_shows_holes_and_printed_digits() {
        let t = text(&card(), "card 1");
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines[0], "    card 1");
        assert!(
            lines[2].starts_with("   ╱6I1954195C      0001"),
            "{}",
            lines[2]
        );
        // row 12: column 2 (I = 12-9) and column 10 (C = 12-3) are punched, column 1 (6) not
        let row12: Vec<char> = lines[3].chars().collect();
        assert_eq!(&row12[..4].iter().collect::<String>(), " 12│");
        assert_eq!(row12[4], ' ');
        assert_eq!(row12[5], '█');
        assert_eq!(row12[13], '█');
        // row 6: column 1 punched, column 3 (1) shows its printed 6
        let row6: Vec<char> = lines[3 + 8].chars().collect();
        assert_eq!(row6[4], '█');
        assert_eq!(row6[6], '6');
        assert_eq!(lines.len(), 17);
        assert!(
            lines[16].starts_with("    1       10        20"),
            "{}",
            lines[16]
        );
    }

    #[test]
    fn svg_has_one_rect_per_punch() {
        let c = card();
        let punches: u32 = c.columns.iter().map(|h| h.count_ones()).sum();
        let s = svg(&[("card 1".into(), c)]);
        assert_eq!(s.matches("class=\"hole\"").count() as u32, punches);
        assert!(s.starts_with("<svg xmlns"));
        assert!(s.trim_end().ends_with("</svg>"));
        // a column of the strip: the digit 9 printed in an unpunched column 80
        assert!(s.contains(">80</text>"));
        let two = svg(&[("a".into(), c), ("b".into(), Card::BLANK)]);
        assert!(two.contains("height=\"710\""), "{}", &two[..120]);
    }

    #[test]
    fn raster_holes_are_dark_and_the_card_is_manila() {
        let r = raster(&[("card 1".into(), card())], 2.0);
        assert_eq!((r.width, r.height), (1475, 710));
        // column 1 row 6 is punched: its centre is dark
        let (x, y) = (col_x(1) * 2.0, row_y(8) * 2.0);
        assert_eq!(r.pixel(x as u32, y as u32), HOLE_RGB);
        // column 1 row 12 is not punched and has no print: card colour
        let (x, y) = (col_x(1) * 2.0, row_y(0) * 2.0);
        assert_eq!(r.pixel(x as u32, y as u32), CARD);
        // the cut corner is background
        assert_eq!(r.pixel(3, 3), BACKGROUND);
    }

    #[test]
    fn special_characters_are_escaped() {
        let s = svg(&[("<&>".into(), Card::from_text("A&<"))]);
        assert!(s.contains("&amp;"));
        assert!(s.contains("<title>&lt;&amp;&gt;</title>"));
    }
}
