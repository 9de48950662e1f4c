//! Debug: which library routines the program uses and whether the library fits.
fn main() {
    let b = harness::emulator::build().unwrap();
    let prog: Vec<cards::Card> = b.load_deck.lines().map(cards::Card::from_text).collect();
    let used = runtime::routines_used(&prog);
    println!("{used:?}");
    match runtime::library_deck_for(&used) {
        Ok(d) => println!("library {} cards", d.len()),
        Err(e) => println!("{e}"),
    }
    use mac::runtime::Routine::*;
    let io = [RdNew, RdVal, PcVal, PcEnd];
    let sets: Vec<Vec<mac::runtime::Routine>> = vec![
        [&[Sqrt, Sin, Cos, Exp][..], &io].concat(),
        [&[Sqrt, Sin, Cos, Atan2][..], &io].concat(),
        [&[Sqrt, Sin, Cos, Arctan][..], &io].concat(),
        [&[Sqrt, Exp, Atan2][..], &io].concat(),
        [&[Sin, Cos, Exp][..], &io].concat(),
    ];
    for set in sets {
        let r = runtime::library_words(&set);
        println!(
            "{set:?}: {}",
            r.map(|d| format!("{d} words"))
                .unwrap_or_else(|e| e.to_string())
        );
    }
}
