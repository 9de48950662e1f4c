//! How much of the 600-word library area each routine needs, and which selections fit.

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
fn the_whole_library_does_not_fit() {
    assert!(matches!(
        library_words(&Routine::ALL),
        Err(Error::TooLarge { .. })
    ));
}

#[test]
fn the_trajectory_selection_fits_with_the_float_arctan() {
    use Routine::*;
    let sel = [
        RdNew, RdVal, PcVal, PcEnd, PrNew, Float, Fix, Sqrt, Sin, Cos, Exp, Atan2,
    ];
    let (deck, v) = runtime::library_build(&sel).unwrap();
    // The 1-unit compact ARCTAN/ATAN2 needs about 35 words more than this selection leaves.
    assert_eq!(v, runtime::Variant::FloatArctan);
    println!("trajectory selection: {} cards, {v:?}", deck.len());
}

#[test]
fn the_compact_arctan_is_chosen_before_the_float_one() {
    use Routine::*;
    let sel = [RdNew, RdVal, PcVal, PcEnd, PrNew, Float, Fix, Tan, Atan2];
    let (_, v) = runtime::library_build(&sel).unwrap();
    assert_eq!(v, runtime::Variant::CompactArctan);
}
