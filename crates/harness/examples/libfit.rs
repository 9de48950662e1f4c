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
    for set in [
        vec![Sqrt, Sin, Cos, Arctan, Exp, RdNew, RdVal, PcVal, PcEnd],
        vec![
            Sqrt, Sin, Cos, Arctan, Exp, RdNew, RdVal, PcVal, PcEnd, Float,
        ],
    ] {
        let r = runtime::library_deck_for(&set);
        println!(
            "{set:?}: {}",
            r.map(|d| format!("{} cards", d.len()))
                .unwrap_or_else(|e| e.to_string())
        );
    }
}
