//! The `munav` command-line tool.
fn main() {}
