//! `munav experiments [--quick] [--family NAME] [--out DIR] [--json]
//! [--algorithm NAMES] [--noise-level K] [--seed N]`: the
//! experiment harness ([`munav::analysis::experiments`]), with a progress bar
//! on a terminal (none with `--json` or when stderr is not a terminal).

use std::path::PathBuf;

use clap::Args;
use munav::analysis::experiments::success::Selection;
use munav::analysis::experiments::{self as harness, Options};
use munav::control::Algorithm;

use super::Refused;

/// `munav experiments`.
#[derive(Debug, Args)]
pub struct ExperimentsArgs {
    /// Fewer cases per row (seconds instead of minutes).
    #[arg(long)]
    quick: bool,
    /// Only one row (its id) or one family's rows; `noise` for the noise
    /// study; `success` for the success benchmark (with its noise part);
    /// `robustness` for the dynamic-worlds study.
    #[arg(long, value_name = "NAME")]
    family: Option<String>,
    /// Where RESULTS.md and figures/ are written.
    #[arg(long, value_name = "DIR", default_value = "docs")]
    out: PathBuf,
    /// Print one JSON object per row on stdout.
    #[arg(long)]
    json: bool,
    /// Success benchmark: only these algorithms (comma-separated names).
    #[arg(long, value_name = "NAMES", value_delimiter = ',', value_parser = parse_algorithm)]
    algorithm: Option<Vec<Algorithm>>,
    /// Success benchmark: only this noise level (0 = noise-free; 3 = the
    /// issue's bounds in the full sweep, 1 with --quick).
    #[arg(long, value_name = "K", value_parser = super::index, allow_negative_numbers = true)]
    noise_level: Option<usize>,
    /// Success benchmark: 0 = the published worlds; another value draws
    /// other mazes, clutter and noise.
    #[arg(long, value_name = "N", default_value_t = 0, value_parser = super::whole, allow_negative_numbers = true)]
    seed: u64,
}

fn parse_algorithm(name: &str) -> Result<Algorithm, String> {
    Algorithm::from_name(name).ok_or_else(|| {
        let known: Vec<&str> = Algorithm::ALL.iter().map(|a| a.name()).collect();
        format!(
            "unknown algorithm {name:?} (expected one of {})",
            known.join(", ")
        )
    })
}

/// Runs the harness.
pub fn experiments(args: ExperimentsArgs) -> Result<(), Refused> {
    super::run::refuse_repeated("--algorithm", args.algorithm.as_deref().unwrap_or_default())?;
    let opts = Options {
        quick: args.quick,
        family: args.family,
        out: args.out,
        json: args.json,
        success: Selection {
            algorithms: args.algorithm,
            noise_level: args.noise_level,
            seed: args.seed,
        },
    };
    let bar = super::progress::Bar(super::progress::bar(0, "runs", opts.json));
    let result = harness::execute_with(&opts, &bar);
    bar.0.finish_and_clear();
    result.map_err(Refused)
}
