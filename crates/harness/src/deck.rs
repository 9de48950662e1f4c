//! The cards of the trajectory program: the data deck it reads and the cards it punches.
//!
//! Both use the runtime library's card format (`mac::runtime`): 8 words per card in columns
//! 1–10, 11–20, …, 71–80, each a 653 floating word `mmmmmmmmcc` = ±0.mmmmmmmm × 10^(cc−50),
//! minus as an 11-punch over the units column (the 8WORD wiring).
//!
//! **Data deck** (`programs/table_v.dck`): one card per trajectory, words n_i, Tv (s), Um
//! (radians, as the program held it: 4 significant digits under the reconstructed model), the
//! drag constant K, the tilt step (rad per 1-s step) and the C_D0 table (0 fitted, 1 Table I)
//! and the near-burnout fraction — see [`reference::DataCard`]; a final card with n_i = 0 (a
//! blank card) stops the program.
//!
//! **Punched deck**, per trajectory, in time order:
//! - one *interval card* per integration interval: T, V, Y, X, γ (degrees, at the interval's
//!   start), E, V_D, V_G — T > 0;
//! - right after the card of the interval that ends the tilt phase (the star of Table V), a
//!   *tilt-end card*: −1, T, U (rad), α (rad) at that T;
//! - after the last interval, a *lift card*: −3, the largest lift load factor n_L = (L/m)/g0 of
//!   the tilt phase;
//! - then a *burnout card*: −2, T_b, V_b, Y_b, X_b, γ_b (degrees, at burnout itself, not at the
//!   start of the last step), E_b, the number of interval cards; or, when the vehicle came back
//!   below Y = 0 before burnout, a *ground card*: −4, T, the number of interval cards.

use biquinary::{Float8, Word};
use cards::{punch_card, read_card, Card, Deck, Wiring};

use reference::Outcome;

/// A value that cannot be punched, or a punched deck that is not the program's.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeckError {
    /// Not a number the 653's floating word can hold.
    #[error("{value} cannot be punched as a 653 floating word: {reason}")]
    NotFloat {
        /// The value.
        value: f64,
        /// Why not.
        reason: biquinary::FloatError,
    },
    /// A punched word holds an invalid digit.
    #[error("invalid digit in a punched word: {0}")]
    InvalidDigit(biquinary::InvalidDigit),
    /// The 8WORD punch gave no card (cannot happen with 8 words; kept as an error, not a panic).
    #[error("the 8WORD punch produced no card")]
    NoCard,
    /// A problem with one punched card (1-based).
    #[error("punched card {card}: {problem}")]
    Card {
        /// 1-based card number.
        card: usize,
        /// What is wrong.
        problem: CardProblem,
    },
    /// The deck ends in the middle of a trajectory.
    #[error("the punched deck ends without a burnout card")]
    NoBurnout,
    /// Not as many trajectories punched as asked for.
    #[error("{asked} trajectories asked, {punched} punched")]
    Count {
        /// Trajectories asked for.
        asked: usize,
        /// Trajectories punched.
        punched: usize,
    },
}

/// What is wrong with one punched card.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CardProblem {
    /// A tilt-end card came first.
    #[error("tilt-end card before any interval card")]
    TiltEndFirst,
    /// The burnout or ground card's count disagrees.
    #[error("the final card counts {counted} intervals, {punched} were punched")]
    BurnoutCount {
        /// What the card says.
        counted: f64,
        /// Interval cards seen.
        punched: usize,
    },
    /// The first word is no card code.
    #[error("unknown card code {0}")]
    UnknownCode(f64),
}

type Error = DeckError;

/// A 653 floating word for `x` (the one conversion, `biquinary::Float8::from_f64`: 8-digit
/// mantissa, exact halves away from zero; zero is +0000000000).
pub fn float_word(x: f64) -> Result<Word, Error> {
    Float8::from_f64(x)
        .map(Float8::word)
        .map_err(|reason| DeckError::NotFloat { value: x, reason })
}

/// The value of a 653 floating word (unnormalised mantissas allowed; zero mantissa is 0).
pub fn word_value(w: &Word) -> Result<f64, Error> {
    Float8::from_word(*w)
        .map(Float8::to_f64)
        .map_err(DeckError::InvalidDigit)
}

/// One card punched from up to 8 values (missing words +0).
pub fn card_of(values: &[f64]) -> Result<Card, Error> {
    let mut words = [Word::from_magnitude(false, 0).expect("zero"); 10];
    for (k, &v) in values.iter().take(8).enumerate() {
        words[k] = float_word(v)?;
    }
    punch_card(Wiring::EightWord, &words)
        .card
        .ok_or(DeckError::NoCard)
}

/// The 8 values of a card read with the 8WORD rule.
pub fn values_of(card: &Card) -> Result<[f64; 8], Error> {
    let out = read_card(Wiring::EightWord, card);
    let mut v = [0.0; 8];
    for (k, w) in out.words.iter().take(8).enumerate() {
        v[k] = word_value(w)?;
    }
    Ok(v)
}

/// The data deck for trajectories given by their card words, with the stop card.
pub fn data_deck(runs: &[[f64; 7]]) -> Result<Deck, Error> {
    let mut cards = Vec::new();
    for words in runs {
        cards.push(card_of(words)?);
    }
    cards.push(Card::BLANK);
    Ok(Deck { cards })
}

/// One decoded interval card.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntervalCard {
    /// T, V, Y, X, γ (deg), E, V_D, V_G.
    pub values: [f64; 8],
    /// A tilt-end card followed this card.
    pub tilt_end: bool,
}

/// The cards of one trajectory, decoded.
#[derive(Clone, Debug, PartialEq)]
pub struct PunchedTrajectory {
    /// The interval cards in order.
    pub intervals: Vec<IntervalCard>,
    /// The tilt-end card's (T, U, α), if one was punched.
    pub tilt_end: Option<[f64; 3]>,
    /// The lift card's largest lift load factor.
    pub n_l_max: f64,
    /// How the trajectory ended: its burnout card or its ground card.
    pub outcome: Outcome,
    /// The burnout card's T, V, Y, X, γ_b, E, N (zeros after a ground card).
    pub burnout: [f64; 7],
}

impl Default for PunchedTrajectory {
    fn default() -> Self {
        PunchedTrajectory {
            intervals: Vec::new(),
            tilt_end: None,
            n_l_max: 0.0,
            outcome: Outcome::Burnout,
            burnout: [0.0; 7],
        }
    }
}

/// Split a punched deck into trajectories (each ends with its burnout or ground card).
pub fn parse_punched(deck: &Deck) -> Result<Vec<PunchedTrajectory>, Error> {
    let mut out = Vec::new();
    let mut cur = PunchedTrajectory::default();
    for (k, card) in deck.cards.iter().enumerate() {
        let v = values_of(card)?;
        let at = |problem: CardProblem| DeckError::Card {
            card: k + 1,
            problem,
        };
        let count = |n: f64, cur: &PunchedTrajectory| {
            if n as usize == cur.intervals.len() {
                Ok(())
            } else {
                Err(at(CardProblem::BurnoutCount {
                    counted: n,
                    punched: cur.intervals.len(),
                }))
            }
        };
        if v[0] > 0.0 {
            cur.intervals.push(IntervalCard {
                values: v,
                tilt_end: false,
            });
        } else if v[0] == -1.0 {
            let last = cur
                .intervals
                .last_mut()
                .ok_or_else(|| at(CardProblem::TiltEndFirst))?;
            last.tilt_end = true;
            cur.tilt_end = Some([v[1], v[2], v[3]]);
        } else if v[0] == -3.0 {
            cur.n_l_max = v[1];
        } else if v[0] == -2.0 {
            cur.burnout.copy_from_slice(&v[1..8]);
            count(cur.burnout[6], &cur)?;
            cur.outcome = Outcome::Burnout;
            out.push(std::mem::take(&mut cur));
        } else if v[0] == -4.0 {
            count(v[2], &cur)?;
            cur.outcome = Outcome::Ground;
            out.push(std::mem::take(&mut cur));
        } else {
            return Err(at(CardProblem::UnknownCode(v[0])));
        }
    }
    if !cur.intervals.is_empty() {
        return Err(DeckError::NoBurnout);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_words_round_trip() {
        for x in [
            3.0,
            1.0,
            0.3491,
            265.78352,
            -12.5,
            1.27e-5,
            187094520.0,
            0.0,
        ] {
            let w = float_word(x).unwrap();
            assert_eq!(word_value(&w).unwrap(), x, "{x}");
        }
        assert_eq!(float_word(3.0).unwrap().magnitude().unwrap(), 3000000051);
        assert_eq!(float_word(0.3491).unwrap().magnitude().unwrap(), 3491000050);
        assert_eq!(
            word_value(&float_word(1.0 / 3.0).unwrap()).unwrap(),
            0.33333333
        );
        assert!(float_word(f64::NAN).is_err());
        assert!(float_word(1e60).is_err());
        // the one rounding rule: exact halves away from zero (not to even)
        assert_eq!(
            word_value(&float_word(12345678.5).unwrap()).unwrap(),
            12345679.0
        );
        assert_eq!(
            word_value(&float_word(-12345678.5).unwrap()).unwrap(),
            -12345679.0
        );
    }

    #[test]
    fn cards_round_trip_through_text() {
        let c = card_of(&[3.0, -1.0, 0.3491]).unwrap();
        let text = c.to_text();
        assert!(text.starts_with("3000000051100000005"), "{text}");
        let back = values_of(&Card::from_text(&text)).unwrap();
        assert_eq!(back, [3.0, -1.0, 0.3491, 0.0, 0.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn punched_deck_structure() {
        let cards = vec![
            card_of(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]).unwrap(),
            card_of(&[-1.0, 1.0, 0.1, 0.0]).unwrap(),
            card_of(&[2.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]).unwrap(),
            card_of(&[-2.0, 2.0, 2.0, 3.0, 4.0, 5.5, 6.0, 2.0]).unwrap(),
        ];
        let t = parse_punched(&Deck {
            cards: cards.clone(),
        })
        .unwrap();
        assert_eq!(t.len(), 1);
        assert!(t[0].intervals[0].tilt_end);
        assert!(!t[0].intervals[1].tilt_end);
        assert_eq!(t[0].burnout[4], 5.5);
        let bad = parse_punched(&Deck {
            cards: cards[..3].to_vec(),
        });
        assert!(bad.is_err());
    }
}
