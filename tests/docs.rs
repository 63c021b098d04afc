//! The published documentation: the README's Rust example is the crate
//! documentation's first example (so the first thing docs.rs shows is what
//! the README promises, and `cargo test` runs it as a doctest), the
//! README's figure and the output it quotes are today's runs, and the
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

/// `x` cut (not rounded) to `decimals` decimals, as the README quotes a
/// long number followed by "…".
fn cut(x: f64, decimals: usize) -> String {
    let long = format!("{x:.12}");
    let point = long.find('.').unwrap_or(long.len());
    format!("{}…", &long[..(point + 1 + decimals).min(long.len())])
}

/// The README's text with every run of whitespace one space (its lines
/// wrap inside quoted output).
fn readme_words() -> String {
    read("README.md")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn the_readme_figure_and_its_caption_are_todays_runs() {
    let (svg, traces) =
        munav::analysis::experiments::default_scenario_figure("spirals").expect("figure");
    assert!(
        svg == read("docs/readme-figure.svg"),
        "docs/readme-figure.svg is not what today's code draws: \
         run `cargo run --release --example readme_figure`"
    );
    let steps: Vec<_> = traces.iter().map(|t| t.record.steps).collect();
    let caption = format!(
        "µNav {} steps, Bug2 left {}, Bug2 right {}",
        steps[0], steps[1], steps[2]
    );
    assert!(
        readme_words().contains(&caption),
        "README.md's figure caption does not say: {caption}"
    );
}

#[test]
fn the_readme_node_example_prints_what_the_readme_says() {
    use munav::sim::Simulation;
    // The example's run, natively (tests/parity.rs: the wasm build's runs
    // are the same to the last bit).
    let scenario =
        munav::scenario::presets::generate("spirals", &[("n".to_owned(), 2.0)]).expect("preset");
    let mut sim = Simulation::new(&scenario, munav::Algorithm::MuNav).expect("simulation");
    let o = sim.run(scenario.max_steps);
    let outcome = format!(
        "{{ status: '{}', reached: {}, steps: {}, path_length: {}, time: {}, contacts: {}, \
         obstacle_contacts: {}, min_clearance: {} }}",
        o.status.name(),
        o.reached,
        o.steps,
        cut(o.path_length, 2),
        o.time,
        o.contacts,
        o.obstacle_contacts,
        cut(o.min_clearance, 3)
    );
    let recorder = sim.recorder();
    let xy = recorder.trajectory();
    let alpha_hat = recorder
        .channel_by_name("alpha_hat")
        .expect("α̂ is recorded");
    let samples = format!(
        "{} samples; last position ({:.2}, {:.2}) m; final α̂ {:.3} rad",
        recorder.len(),
        xy[xy.len() - 2],
        xy[xy.len() - 1],
        alpha_hat[alpha_hat.len() - 1]
    );
    let readme = readme_words();
    for printed in [outcome, samples] {
        assert!(
            readme.contains(&format!("`{printed}`")),
            "README.md does not quote what its Node example prints: `{printed}`"
        );
    }
}
