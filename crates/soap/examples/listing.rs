fn main() {
    let p = std::env::args().nth(1).unwrap();
    let src = std::fs::read_to_string(&p).unwrap();
    let a = soap::assemble(
        &src,
        &soap::Options {
            file_name: p.clone(),
        },
    );
    print!("{}", a.listing_text());
}
