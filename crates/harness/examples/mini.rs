//! Debug helper: compile a MAC file, run it with a data deck, print the punched values.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let src = std::fs::read_to_string(&a[1]).unwrap();
    let c = mac::compile(&src, &a[1]).unwrap_or_else(|d| panic!("{d:?}"));
    let asm = soap::assemble(&c.soap, &soap::Options::default());
    let prog: Vec<cards::Card> = asm.deck.iter().map(|l| cards::Card::from_text(l)).collect();
    let data = cards::Deck::parse(std::fs::read(&a[2]).unwrap().as_slice()).unwrap();
    let out = runtime::run_program(&prog, &data.cards, &runtime::Limits::default()).unwrap();
    println!("stop {} after {} instr", out.stop, out.instructions);
    for v in out.values {
        println!("{v:?}");
    }
}
