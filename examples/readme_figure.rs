//! Draws the README's picture: µNav and Bug2 (left and right) on the
//! default `spirals` scenario (the paper's Fig. 15 family), side by side,
//! from real runs.
//!
//! `cargo run --release --example readme_figure` writes `docs/readme-figure.svg`
//! and prints each run's outcome.

use munav::analysis::experiments::default_scenario_figure;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let family = std::env::args().nth(1).unwrap_or_else(|| "spirals".into());
    let (svg, traces) = default_scenario_figure(&family)?;
    for t in &traces {
        println!(
            "{:<10} {:<11} {:>7} steps {:>8.2} m",
            t.algorithm.name(),
            t.record.status,
            t.record.steps,
            t.record.path_length
        );
    }
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/readme-figure.svg");
    std::fs::write(&path, svg)?;
    println!("wrote {}", path.display());
    Ok(())
}
