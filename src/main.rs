//! The `ibm650` command-line tool: thin glue over the workspace crates.
fn main() {}
