//! How much of the library area (1000-1999) each routine needs, and which selections fit.

use mac::runtime::Routine;
use runtime::{library_words, Error};

#[test]
fn every_routine_fits_alone_and_sizes_are_reported() {
    for r in Routine::ALL {
        let n = library_words(&[r]).unwrap_or_else(|e| panic!("{r:?}: {e}"));
        println!("{r:?}: {n} words loaded (with the shared head)");
    }
}

#[test]
fn typical_selections_fit() {
    use Routine::*;
    let io = [RdNew, RdVal, PcVal, PcEnd, PrNew, Float, Fix];
    for extra in [
        vec![Sqrt, Sin, Cos, Exp],
        vec![Sqrt, Sin, Cos, Tan],
        vec![Sqrt, Exp, Log, Pow],
        vec![Sqrt, Arctan, Atan2, Exp],
        vec![Sin, Cos, Arctan],
    ] {
        let mut sel = io.to_vec();
        sel.extend(extra.iter().copied());
        match library_words(&sel) {
            Ok(n) => println!("{extra:?} + I/O: {n} words"),
            Err(e) => panic!("{e}"),
        }
    }
}

#[test]
fn the_whole_library_fits_in_the_accurate_form() {
    let (deck, v) = runtime::library_build(&Routine::ALL).unwrap();
    assert_eq!(v, runtime::Variant::Accurate);
    let words = library_words(&Routine::ALL).unwrap();
    println!("whole library: {} cards, {words} words loaded", deck.len());
    // It needs more than the old 600-word area (1400-1999) had.
    assert!(words > 600, "{words}");
}

#[test]
fn the_trajectory_selection_gets_the_accurate_arctan() {
    use Routine::*;
    let sel = [
        RdNew, RdVal, PcVal, PcEnd, PrNew, Float, Fix, Sqrt, Sin, Cos, Exp, Atan2,
    ];
    let (_, v) = runtime::library_build(&sel).unwrap();
    assert_eq!(v, runtime::Variant::Accurate);
}

#[test]
fn the_compact_arctan_is_smaller() {
    use Routine::*;
    let sel = [Arctan, Atan2];
    let count = |v| {
        runtime::library_deck_variant(&sel, v)
            .unwrap()
            .iter()
            .filter(|c| c.to_text().starts_with("6I1954195C"))
            .count()
    };
    let (accurate, compact) = (
        count(runtime::Variant::Accurate),
        count(runtime::Variant::CompactArctan),
    );
    assert!(compact < accurate, "compact {compact}, accurate {accurate}");
    assert!(matches!(
        Error::TooLarge { routines: vec![] },
        Error::TooLarge { .. }
    ));
}
