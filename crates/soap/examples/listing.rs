//! Prints the host listing of a SOAP source: `cargo run -p soap --example listing -- SRC [--better] [--continue]`.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: listing SRC [--better] [--continue]");
        std::process::exit(2);
    };
    let src = std::fs::read_to_string(path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(1)
    });
    let optimizer = if args.iter().any(|a| a == "--better") {
        soap::Optimizer::Better
    } else {
        soap::Optimizer::Soap
    };
    let opts = soap::Options {
        file_name: path.clone(),
        optimizer,
        continue_after_halt: args.iter().any(|a| a == "--continue"),
    };
    print!("{}", soap::assemble(&src, &opts).listing_text());
}
