//! The published documentation: the README's Rust example is the crate
//! documentation's first example (so the first thing docs.rs shows is what
//! the README promises, and `cargo test` runs it as a doctest), and the
//! scenario format's version in docs/FORMAT.md is the crate's.

#![expect(
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use std::path::Path;

fn read(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The lines of the first code block of `text` that opens with a fence in
/// `openers`, without rustdoc's hidden lines (`# …`).
fn first_block(text: &str, openers: &[&str]) -> Vec<String> {
    let mut lines = text.lines();
    lines
        .by_ref()
        .find(|l| openers.contains(&l.trim()))
        .expect("a code block");
    lines
        .take_while(|l| l.trim() != "```")
        .filter(|l| !(l.trim() == "#" || l.trim_start().starts_with("# ")))
        .map(|l| l.trim_end().to_owned())
        .collect()
}

#[test]
fn the_readme_rust_example_is_the_first_example_of_the_crate_docs() {
    let readme = first_block(&read("README.md"), &["```rust"]);
    let lib: String = read("src/lib.rs")
        .lines()
        .filter_map(|l| l.strip_prefix("//!"))
        .map(|l| l.strip_prefix(' ').unwrap_or(l))
        .collect::<Vec<_>>()
        .join("\n");
    let crate_docs = first_block(&lib, &["```", "```rust"]);
    assert!(readme.len() > 5, "the README has a Rust example");
    assert_eq!(
        readme, crate_docs,
        "README.md's Rust example and the first example of src/lib.rs's docs differ"
    );
}

#[test]
fn the_format_reference_names_the_current_version() {
    let format = read("docs/FORMAT.md");
    let current = format!(
        "The current and only version is **{}**.",
        munav::scenario::FORMAT_VERSION
    );
    assert!(
        format.contains(&current),
        "docs/FORMAT.md does not say: {current}"
    );
}
