//! `ibm650 trajectory` until the CLI is wired: `cargo run -p harness --example trajectory --
//! [--case A|B|C|D|all] [--ni N --tv S --um DEG] [--engine E] [--model M] [--format F]
//! [--punch FILE]`.

use harness::Options;

fn main() {
    let mut o = Options::default();
    let mut custom = (None, None, None);
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let v = it.next().cloned().unwrap_or_default();
        let r: Result<(), String> = (|| {
            match a.as_str() {
                "--case" => o.case = v.parse()?,
                "--engine" => o.engine = v.parse()?,
                "--model" => o.model = v.parse()?,
                "--format" => o.format = v.parse()?,
                "--punch" => o.punch = Some(v.clone().into()),
                "--ni" => custom.0 = Some(v.parse::<f64>().map_err(|e| e.to_string())?),
                "--tv" => custom.1 = Some(v.parse::<f64>().map_err(|e| e.to_string())?),
                "--um" => custom.2 = Some(v.parse::<f64>().map_err(|e| e.to_string())?),
                _ => return Err(format!("unknown option {a}")),
            }
            Ok(())
        })();
        if let Err(e) = r {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
    let o = match o.with_custom(custom.0, custom.1, custom.2) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    match harness::run(&o) {
        Ok(r) => print!("{}", r.render(o.format)),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
