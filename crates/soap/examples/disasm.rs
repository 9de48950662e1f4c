//! Disassembles a SOAP II load deck: `cargo run -p soap --example disasm -- DECK.dck`.

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: disasm DECK.dck");
        std::process::exit(2);
    };
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(1)
    });
    let d = soap::disassemble(&text);
    d.lines.iter().for_each(|l| println!("{l}"));
    for n in &d.notes {
        eprintln!("{path}:{}:1: note: {}", n.line, n.message);
    }
}
