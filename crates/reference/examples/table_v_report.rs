//! Compare the native reference model (f64) with the golden Table V and print Markdown: the
//! summary table of the reconstructed model, the flagged values, and the summaries of MODEL.md
//! as written and of the as-printed model.
//!
//! `cargo run -p reference --example table_v_report [-- --rows]`

use reference::compare::summary_table;
use reference::{
    compare_case, load_table_v, run, Case, CaseComparison, Decimal653, GoldenValue, Model, F64,
};

fn compare_all(golden: &[GoldenValue], model: Model, model_md: bool) -> Vec<CaseComparison> {
    Case::ALL
        .iter()
        .map(|&c| {
            let p = if model_md {
                c.params().model_md_as_written()
            } else {
                c.params()
            };
            compare_case(c, golden, &run::<F64>(&p, model))
        })
        .collect()
}

fn print_values(cmps: &[CaseComparison], flagged: bool) {
    println!("| case | quantity | T | golden | model | model/golden − 1 | flag |");
    println!("|---|---|---|---|---|---|---|");
    for c in cmps {
        for q in &c.quantities {
            let list = if flagged { &q.flagged } else { &q.points };
            for p in list {
                println!(
                    "| {} | {} | {} | {} | {:.8} | {:+.2e} | {} |",
                    c.case,
                    q.quantity,
                    p.t,
                    p.golden,
                    p.model,
                    (p.model - p.golden) / p.golden,
                    p.flag.map_or("", |f| f.name())
                );
            }
        }
    }
}

fn main() {
    let show_rows = std::env::args().any(|a| a == "--rows");
    let golden = match load_table_v() {
        Ok(g) => g,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let rec = compare_all(&golden, Model::Reconstructed, false);
    println!("### Reconstructed model, f64, unflagged values\n");
    print!("{}", summary_table(&rec));
    println!("\nTilt-end (star) rows, golden vs model:");
    for c in &rec {
        println!(
            "- {}: T = {:?} / {:?}",
            c.case,
            c.star_golden.unwrap_or(f64::NAN),
            c.star_model.unwrap_or(f64::NAN)
        );
    }
    println!("\n### Flagged values (not in the statistics)\n");
    print_values(&rec, true);
    if show_rows {
        println!("\n### Every unflagged value\n");
        print_values(&rec, false);
    }
    println!("\n### Reconstructed model, 8-digit 653 decimal arithmetic, unflagged values\n");
    let dec: Vec<CaseComparison> = Case::ALL
        .iter()
        .map(|&c| {
            compare_case(
                c,
                &golden,
                &run::<Decimal653>(&c.params(), Model::Reconstructed),
            )
        })
        .collect();
    print!("{}", summary_table(&dec));
    println!("\n### MODEL.md as written (exact-degree tilt, MODEL.md's knots), f64\n");
    print!(
        "{}",
        summary_table(&compare_all(&golden, Model::Reconstructed, true))
    );
    println!("\n### As-printed model, f64, unflagged values\n");
    print!(
        "{}",
        summary_table(&compare_all(&golden, Model::AsPrinted, false))
    );
}
