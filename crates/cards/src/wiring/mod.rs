//! The 533 read-punch control-panel wirings (`SET CDRn/CDPn WIRING=…`, MACHINE.md §5.4): what
//! the read brushes deliver as 10 words for one card, and what the punch makes of the 10
//! punch-band words (the card and the 407 print line).
//!
//! Load cards (a 12-punch in a digit column, §5.2) are read with the 8WORD rule whatever the
//! wiring, except RA and FDS, which decode load cards themselves.

mod columns;
pub mod eightword;
pub mod fds;
pub mod fortransit;
pub mod is;
pub mod it;
pub mod ra;
pub mod soap;
pub mod supersoap;

pub use columns::{alpha, num_field, numeric_column, Numeric};

use crate::card::Card;
use biquinary::Word;
use std::fmt;
use std::str::FromStr;

/// A 533 control-panel wiring.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub enum Wiring {
    /// 8 words of 10 digits per card (the default).
    #[default]
    EightWord,
    /// SOAP II source cards / SOAP II output.
    Soap,
    /// SOAP IIA (4000): SOAP with the multipass flags.
    SoapA,
    /// SuperSoap.
    SuperSoap,
    /// Bell Labs interpretive system.
    Is,
    /// IT (Internal Translator).
    It,
    /// FORTRANSIT.
    Fortransit,
    /// Lockheed regional assembler.
    Ra,
    /// IBM interpretive floating decimal system.
    Fds,
}

impl Wiring {
    /// Every wiring, in the order of the spec.
    pub const ALL: [Wiring; 9] = [
        Wiring::EightWord,
        Wiring::Soap,
        Wiring::SoapA,
        Wiring::SuperSoap,
        Wiring::Is,
        Wiring::It,
        Wiring::Fortransit,
        Wiring::Ra,
        Wiring::Fds,
    ];

    /// The lowercase SIMH name (`8word`, `soap`, …).
    pub const fn name(self) -> &'static str {
        match self {
            Wiring::EightWord => "8word",
            Wiring::Soap => "soap",
            Wiring::SoapA => "soapa",
            Wiring::SuperSoap => "supersoap",
            Wiring::Is => "is",
            Wiring::It => "it",
            Wiring::Fortransit => "fortransit",
            Wiring::Ra => "ra",
            Wiring::Fds => "fds",
        }
    }
}

impl fmt::Display for Wiring {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown wiring name.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown 533 wiring {0:?} (expected one of 8word, soap, soapa, supersoap, is, it, fortransit, ra, fds)")]
pub struct ParseWiringError(pub String);

impl FromStr for Wiring {
    type Err = ParseWiringError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Wiring::ALL
            .into_iter()
            .find(|w| w.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| ParseWiringError(s.to_string()))
    }
}

/// What the 533 read brushes deliver for one card under a wiring.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct ReadOut {
    /// The 10 buffer words (read band positions 01–10).
    pub words: [Word; 10],
    /// True for a load card: the next instruction comes from the read instruction's DA.
    pub load_card: bool,
}

impl ReadOut {
    /// A non-load card with these words.
    pub fn plain(words: [Word; 10]) -> ReadOut {
        ReadOut {
            words,
            load_card: false,
        }
    }
}

/// What the punch makes of the 10 punch-band words under a wiring.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct PunchOut {
    /// The punched card (`None`: nothing punched).
    pub card: Option<Card>,
    /// The 407 print line WITHOUT line terminator (the caller writes CR LF); `None`: not printed.
    pub print_line: Option<String>,
}

impl PunchOut {
    /// A card and its print line.
    pub fn printed(card: Card, line: String) -> PunchOut {
        PunchOut {
            card: Some(card),
            print_line: Some(line),
        }
    }
}

/// Read one card under a wiring (MACHINE.md §5.2–5.4).
pub fn read_card(wiring: Wiring, card: &Card) -> ReadOut {
    match wiring {
        Wiring::Ra => return ra::read(card),
        Wiring::Fds => return fds::read(card),
        _ => {}
    }
    if eightword::is_load_card(card) {
        return eightword::read(card);
    }
    match wiring {
        Wiring::EightWord => eightword::read(card),
        Wiring::Soap => ReadOut::plain(soap::read(card, false)),
        Wiring::SoapA => ReadOut::plain(soap::read(card, true)),
        Wiring::SuperSoap => supersoap::read(card),
        Wiring::Is => is::read(card),
        Wiring::It => it::read(card),
        Wiring::Fortransit => fortransit::read(card),
        Wiring::Ra | Wiring::Fds => unreachable!("handled above"),
    }
}

/// Punch the 10 punch-band words under a wiring (MACHINE.md §5.4, SOAP.md §12).
pub fn punch_card(wiring: Wiring, words: &[Word; 10]) -> PunchOut {
    match wiring {
        Wiring::EightWord | Wiring::Fds => eightword::punch(words),
        Wiring::Soap => soap::punch(words, false),
        Wiring::SoapA => soap::punch(words, true),
        Wiring::SuperSoap => supersoap::punch(words),
        Wiring::Is => is::punch(words),
        Wiring::It => it::punch(words),
        Wiring::Fortransit => fortransit::punch(words),
        Wiring::Ra => ra::punch(words),
    }
}

/// The card [`punch_card`] punches, without building its 407 print line (for a punch whose
/// lines go nowhere): the same card.
pub fn punch_card_only(wiring: Wiring, words: &[Word; 10]) -> Option<Card> {
    match wiring {
        Wiring::EightWord | Wiring::Fds => Some(eightword::punch_card(words)),
        _ => punch_card(wiring, words).card,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// Punching without the print line punches the same card, under every wiring.
        #[test]
        fn the_card_without_its_line_is_the_same_card(
            digits in proptest::collection::vec((0u64..10_000_000_000, proptest::bool::ANY), 10)
        ) {
            let mut words = [Word::ZERO; 10];
            for (w, (m, neg)) in words.iter_mut().zip(&digits) {
                *w = crate::word(*neg, *m);
            }
            for wiring in Wiring::ALL {
                proptest::prop_assert_eq!(
                    punch_card_only(wiring, &words),
                    punch_card(wiring, &words).card,
                    "{}", wiring
                );
            }
        }
    }

    #[test]
    fn names() {
        for w in Wiring::ALL {
            assert_eq!(w.to_string().parse::<Wiring>().unwrap(), w);
            assert_eq!(w.name().to_uppercase().parse::<Wiring>().unwrap(), w);
        }
        assert_eq!("8WORD".parse::<Wiring>().unwrap(), Wiring::EightWord);
        assert_eq!("SuperSoap".parse::<Wiring>().unwrap(), Wiring::SuperSoap);
        let e = "1word".parse::<Wiring>().unwrap_err();
        assert!(e.to_string().contains("1word"));
    }

    #[test]
    fn load_cards_read_as_8word_except_ra_fds() {
        let card = Card::from_text("6I1954195C      0016240004800?600007001A  setx rauone");
        for w in [
            Wiring::Soap,
            Wiring::SoapA,
            Wiring::SuperSoap,
            Wiring::Is,
            Wiring::It,
            Wiring::Fortransit,
        ] {
            let r = read_card(w, &card);
            assert!(r.load_card, "{w}");
            assert_eq!(r.words, read_card(Wiring::EightWord, &card).words, "{w}");
        }
    }
}
