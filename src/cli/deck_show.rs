//! `ibm650 deck show FILE [--cards N..M] [--svg OUT.svg | --png OUT.png] [--scale S]`: pictures
//! of punched cards as an IBM card looks (crates/cards `picture`): the printed digits, the
//! punched rectangles in rows 12, 11 and 0–9, the interpreted text along the top. Without
//! `--svg`/`--png` the cards are drawn in the terminal with `█` for the holes. Several cards
//! make a strip, one card under the other.

use super::error::Error;
use cards::{picture, Card};
use jobs::{files, Location};
use std::path::{Path, PathBuf};

/// A 1-based inclusive range of cards: `N`, `N..M`, `N..` or `..M`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CardRange {
    /// First card (1-based).
    pub first: usize,
    /// Last card (inclusive), `None` = to the end.
    pub last: Option<usize>,
}

impl std::str::FromStr for CardRange {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad =
            || format!("{s:?} is not a card range (N, N..M, N.. or ..M, cards counted from 1)");
        let num = |t: &str| -> Result<usize, String> {
            t.trim()
                .parse::<usize>()
                .ok()
                .filter(|&n| n >= 1)
                .ok_or_else(bad)
        };
        let r = match s.split_once("..") {
            None => {
                let n = num(s)?;
                CardRange {
                    first: n,
                    last: Some(n),
                }
            }
            Some((a, b)) => CardRange {
                first: if a.trim().is_empty() { 1 } else { num(a)? },
                last: if b.trim().is_empty() {
                    None
                } else {
                    Some(num(b)?)
                },
            },
        };
        if r.last.is_some_and(|l| l < r.first) {
            return Err(bad());
        }
        Ok(r)
    }
}

/// What `deck show` draws and where.
#[derive(Debug)]
pub struct ShowArgs<'a> {
    /// The deck.
    pub file: &'a Path,
    /// Which cards (default: all).
    pub cards: Option<CardRange>,
    /// Write an SVG picture here.
    pub svg: Option<&'a PathBuf>,
    /// Write a PNG picture here.
    pub png: Option<&'a PathBuf>,
    /// PNG pixels per 1/100 inch.
    pub scale: f64,
}

/// The selected cards with their captions (`soapII.dck card 1400`).
fn select(path: &Path, range: Option<CardRange>) -> Result<Vec<(String, Card)>, Error> {
    let deck = files::read_deck(path, &Location::file(path))?;
    let n = deck.cards.len();
    let r = range.unwrap_or(CardRange {
        first: 1,
        last: None,
    });
    let last = r.last.unwrap_or(n).min(n);
    if n == 0 || r.first > n {
        return Err(Error::Usage(format!(
            "{}: the deck has {n} card(s); --cards asks for card {}",
            path.display(),
            r.first
        )));
    }
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    Ok((r.first..=last)
        .map(|k| (format!("{name} card {k}"), deck.cards[k - 1]))
        .collect())
}

/// Encode an RGB raster as PNG bytes.
fn png_bytes(r: &picture::Raster) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, r.width, r.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        w.write_image_data(&r.rgb).map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Run `deck show`.
pub fn show(a: &ShowArgs<'_>) -> Result<(), Error> {
    let mut plan = outputs::Plan::new();
    plan.input(a.file, "the deck");
    if let Some(p) = a.svg {
        plan.output(p, "--svg");
    }
    if let Some(p) = a.png {
        plan.output(p, "--png");
    }
    plan.check()?;
    let cards = select(a.file, a.cards)?;
    if !(0.25..=10.0).contains(&a.scale) {
        return Err(Error::Usage(format!(
            "--scale {} is outside 0.25..10 (pixels per 1/100 inch)",
            a.scale
        )));
    }
    let mut commit = outputs::Commit::new();
    if let Some(p) = a.svg {
        commit.replace(outputs::stage(p, picture::svg(&cards).as_bytes())?);
    }
    if let Some(p) = a.png {
        let bytes = png_bytes(&picture::raster(&cards, a.scale))
            .map_err(|e| Error::Usage(format!("{}: PNG encoding failed: {e}", p.display())))?;
        commit.replace(outputs::stage(p, &bytes)?);
    }
    commit.apply()?;
    if a.svg.is_none() && a.png.is_none() {
        let text: Vec<String> = cards
            .iter()
            .map(|(caption, card)| picture::text(card, caption))
            .collect();
        super::print_stdout(&text.join("\n"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        let r = |s: &str| s.parse::<CardRange>();
        assert_eq!(
            r("3"),
            Ok(CardRange {
                first: 3,
                last: Some(3)
            })
        );
        assert_eq!(
            r("2..5"),
            Ok(CardRange {
                first: 2,
                last: Some(5)
            })
        );
        assert_eq!(
            r("2.."),
            Ok(CardRange {
                first: 2,
                last: None
            })
        );
        assert_eq!(
            r("..4"),
            Ok(CardRange {
                first: 1,
                last: Some(4)
            })
        );
        assert!(r("0").is_err());
        assert!(r("5..2").is_err());
        assert!(r("x").is_err());
    }
}
