//! `macc SRC.mac`: compile a MAC program and print the SOAP II cards (a development aid until
//! the `ibm650 mac` command is wired up).
fn main() {
    let p = std::env::args().nth(1).unwrap();
    let src = std::fs::read_to_string(&p).unwrap();
    match mac::compile(&src, &p) {
        Ok(c) => {
            print!("{}", c.soap);
            eprintln!("symbols {}", c.symbols);
        }
        Err(ds) => {
            for d in ds {
                println!("{d}");
            }
        }
    }
}
