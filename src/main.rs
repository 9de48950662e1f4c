//! The `ibm650` command-line tool: a thin dispatcher over the workspace crates.
//!
//! Each subcommand lives in its own module under `src/cli/` (see `cli/mod.rs` for the list and
//! for the places where later subcommands plug in).

mod cli;

fn main() {
    std::process::exit(cli::main());
}
