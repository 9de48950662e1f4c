//! Compile and assemble programs/trajectory.mac, print the diagnostics or the sizes; with
//! `--listing` print the compiler's listing, with `--soap` the SOAP source.

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_default();
    match harness::emulator::build() {
        Ok(b) => {
            if arg == "--listing" {
                print!("{}", b.compiled.listing);
            } else if arg == "--soap" {
                print!("{}", b.compiled.soap);
            } else {
                println!(
                    "compiled: {} SOAP cards, {} symbols, data from {}; load deck {} cards",
                    b.compiled.soap.lines().count(),
                    b.compiled.symbols,
                    b.compiled.data_first,
                    b.load_deck.lines().count()
                );
            }
        }
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
