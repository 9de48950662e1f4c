//! `asm SRC.mac`: compile a MAC program and assemble it with the project's SOAP II; prints the
//! SOAP listing (a development aid).
fn main() {
    let p = std::env::args().nth(1).expect("file");
    let src = std::fs::read_to_string(&p).expect("read");
    let c = mac::compile(&src, &p).unwrap_or_else(|d| panic!("{d:#?}"));
    let asm = soap::assemble(&c.soap, &soap::Options::default());
    for d in &asm.diagnostics {
        println!("{d}");
    }
    print!("{}", asm.listing_text());
}
