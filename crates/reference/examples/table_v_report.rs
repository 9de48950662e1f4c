//! Compare the native reference model with the golden Table V and print the summary table.
//!
//! `cargo run -p reference --example table_v_report [-- as-printed] [-- --rows]`

use reference::compare::summary_table;
use reference::{compare_case, load_table_v, run, Case, Model, F64};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let model = if args.iter().any(|a| a == "as-printed") {
        Model::AsPrinted
    } else {
        Model::Reconstructed
    };
    let show_rows = args.iter().any(|a| a == "--rows");
    let golden = match load_table_v() {
        Ok(g) => g,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let mut cmps = Vec::new();
    for case in Case::ALL {
        let traj = run::<F64>(&case.params(), model);
        let c = compare_case(case, &golden, &traj);
        if show_rows {
            for q in &c.quantities {
                for p in q.points.iter().chain(&q.flagged) {
                    println!(
                        "{} {:>5} T={:>5} golden={:>14} model={:>16.8} rel={:+.2e} {}",
                        case,
                        q.quantity.name(),
                        p.t,
                        p.golden,
                        p.model,
                        (p.model - p.golden) / p.golden,
                        p.flag.map_or("", |f| f.name())
                    );
                }
            }
        }
        println!(
            "case {case}: star golden {:?}, model {:?}",
            c.star_golden, c.star_model
        );
        cmps.push(c);
    }
    println!("\nmodel: {model}, arithmetic: f64\n");
    print!("{}", summary_table(&cmps));
}
