//! `macc SRC.mac [--listing]`: compile a MAC program and print the SOAP II cards, or the
//! listing (a development aid; the `ibm650 mac` command is the user's interface).
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.iter().find(|a| !a.starts_with("--")) else {
        eprintln!("usage: macc SRC.mac [--listing]");
        std::process::exit(2);
    };
    let src = match std::fs::read_to_string(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{path}: {e}");
            std::process::exit(2);
        }
    };
    match mac::compile(&src, path) {
        Ok(c) if args.iter().any(|a| a == "--listing") => print!("{}", c.listing),
        Ok(c) => print!("{}", c.soap),
        Err(ds) => {
            for d in ds {
                eprintln!("{d}");
            }
            std::process::exit(1);
        }
    }
}
