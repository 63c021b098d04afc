//! `munav scen MAP SCEN [--algo ALGO]... [--buckets LIST] [--every N] [--limit N] [--json]`:
//! runs the problems of a MovingAI `.scen` file on its map, in parallel,
//! and reports per bucket and algorithm the success rate and the path
//! length over the optimal one (as MovingAI and McGuire et al. 2019 report
//! results: the `.scen`'s optimal octile length, in cells, times the cell
//! size).

use std::io::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use munav::Algorithm;
use munav::sim::{Simulation, Status};
use rayon::prelude::*;
use serde::Serialize;

use super::import::{MapOptions, problem_scenario, read_map, read_scen, refuse_if_no_robot_fits};
use super::run::{algorithm, algorithm_names, refuse_repeated};
use super::{Refused, emit, is_stdin};

/// `munav scen`.
#[derive(Debug, Args)]
pub struct ScenArgs {
    /// The map (`.map`, or any format `munav import` reads; `-` for
    /// standard input).
    #[arg(value_name = "MAP")]
    map: PathBuf,
    /// The MovingAI `.scen` file of problems on it (`-` for standard input).
    #[arg(value_name = "SCEN")]
    scen: PathBuf,
    /// An algorithm to run; repeatable (default: munav).
    #[arg(long, value_name = "ALGO", value_parser = algorithm_names())]
    algo: Vec<String>,
    /// Only these buckets: a list of numbers and ranges, e.g. `0,3,10-20`.
    #[arg(long, value_name = "LIST", value_parser = parse_buckets)]
    buckets: Option<Buckets>,
    /// Run every N-th problem only (after the bucket filter).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = super::positive_whole, allow_negative_numbers = true)]
    every: u64,
    /// Run at most the first N problems (after `--buckets` and `--every`):
    /// a trial of a large `.scen` file (every problem runs by default).
    #[arg(long, value_name = "N", value_parser = super::positive_whole, allow_negative_numbers = true)]
    limit: Option<u64>,
    /// Overrides each run's step budget (default: the larger of the map's,
    /// 5 × its half-perimeter at full speed, and 50 × the problem's optimal
    /// length at full speed, the success benchmark's rule; at most
    /// 10,000,000 steps, the format's limit).
    // `step_budget` refuses a budget outside [1, MAX_STEPS] here, before
    // any run: each run would refuse it and count as invalid, in silence.
    #[arg(long, value_name = "N", value_parser = super::step_budget, allow_negative_numbers = true)]
    max_steps: Option<u64>,
    /// Print one JSON object per (algorithm, bucket) row, in an array:
    /// `algorithm`, `bucket` (`null` for the row over every bucket),
    /// `problems`, `reached`, `success_rate` (`reached / problems`, 0 to 1:
    /// a problem that could not be run counts as not reached), `ratio_median` and
    /// `ratio_p95` (path length ÷ the `.scen`'s optimal length over the
    /// problems reached, nearest rank; `null` when none was), `errors`
    /// (problems that could not be run).
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    options: MapOptions,
}

/// Inclusive bucket ranges.
#[derive(Clone, Debug)]
struct Buckets(Vec<(u32, u32)>);

fn parse_buckets(text: &str) -> Result<Buckets, String> {
    text.split(',')
        .map(|part| {
            let num = |v: &str| {
                let digits = v.trim();
                digits.parse::<u32>().map_err(|_| {
                    if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
                        // A whole number ≥ 0 all the same: it said it was not one.
                        format!("{v:?} is past the largest bucket number, {}", u32::MAX)
                    } else {
                        format!("{v:?} is not a bucket number (a whole number ≥ 0)")
                    }
                })
            };
            match part.split_once('-') {
                // `-1`, `3-`: said `"" is not a bucket number`.
                Some((a, b)) if a.trim().is_empty() || b.trim().is_empty() => Err(format!(
                    "{part:?} is not a bucket number or range (a whole number ≥ 0, or A-B)"
                )),
                Some((a, b)) => {
                    let (a, b) = (num(a)?, num(b)?);
                    if a > b {
                        return Err(format!("range {part:?} is empty"));
                    }
                    Ok((a, b))
                }
                None => num(part).map(|a| (a, a)),
            }
        })
        .collect::<Result<_, _>>()
        .map(Buckets)
}

/// One (algorithm, bucket) row of the report.
#[derive(Debug, Serialize)]
struct Row {
    algorithm: &'static str,
    /// `None` for the row over every bucket.
    bucket: Option<u32>,
    problems: usize,
    reached: usize,
    success_rate: f64,
    /// Median and 95th percentile of path length ÷ optimal length over the
    /// problems reached; `None` when none was.
    ratio_median: Option<f64>,
    ratio_p95: Option<f64>,
    /// Problems that could not be run (invalid scenario).
    errors: usize,
}

/// Quantile `q` of sorted values (nearest rank).
fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let k = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted.get(k - 1).copied()
}

struct Result1 {
    algo: Algorithm,
    bucket: u32,
    /// Index of the problem in the `.scen` file.
    index: usize,
    /// Reached and path ÷ optimal, or why the problem's scenario could not
    /// be run.
    run: Result<(bool, f64), String>,
}

fn row(algo: Algorithm, bucket: Option<u32>, results: &[&Result1]) -> Row {
    let mut ratios: Vec<f64> = results
        .iter()
        .filter_map(|r| {
            r.run
                .as_ref()
                .ok()
                .filter(|(ok, _)| *ok)
                .map(|&(_, ratio)| ratio)
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    let reached = ratios.len();
    Row {
        algorithm: algo.name(),
        bucket,
        problems: results.len(),
        reached,
        success_rate: if results.is_empty() {
            0.0
        } else {
            reached as f64 / results.len() as f64
        },
        ratio_median: quantile(&ratios, 0.5),
        ratio_p95: quantile(&ratios, 0.95),
        errors: results.iter().filter(|r| r.run.is_err()).count(),
    }
}

/// Runs the problems and prints the report.
pub fn run(args: ScenArgs) -> Result<(), Refused> {
    if is_stdin(&args.map) && is_stdin(&args.scen) {
        return Err(Refused(
            "MAP and SCEN are both `-`: standard input can be only one of them".into(),
        ));
    }
    let (map, kind) = read_map(&args.map, &args.options)?;
    let entries = read_scen(&args.scen, &args.map, &map)?;
    refuse_if_no_robot_fits(&args.map, &args.options, kind, &map)?;
    let algos: Vec<Algorithm> = if args.algo.is_empty() {
        vec![Algorithm::MuNav]
    } else {
        args.algo
            .iter()
            .map(|a| algorithm(a))
            .collect::<Result<_, _>>()?
    };
    refuse_repeated("--algo", &algos)?;
    let selected: Vec<_> = entries
        .iter()
        .enumerate()
        .filter(|(_, e)| {
            args.buckets
                .as_ref()
                .is_none_or(|b| b.0.iter().any(|&(lo, hi)| (lo..=hi).contains(&e.bucket)))
        })
        .step_by(usize::try_from(args.every).unwrap_or(usize::MAX))
        .take(
            args.limit
                .map_or(usize::MAX, |n| usize::try_from(n).unwrap_or(usize::MAX)),
        )
        .collect();
    if entries.is_empty() {
        return Err(no_problems(&args.scen));
    }
    if selected.is_empty() {
        return Err(Refused(
            "no problem selected (check --buckets and --every against the .scen file)".into(),
        ));
    }
    let jobs: Vec<_> = algos
        .iter()
        .flat_map(|&a| selected.iter().map(move |&(k, e)| (a, k, e)))
        .collect();
    let bar = super::progress::bar(jobs.len() as u64, "runs", args.json);
    let results: Vec<Result1> = jobs
        .par_iter()
        .map(|&(algo, index, e)| {
            let run = problem_scenario(&map, e)
                .map_err(|e| e.0)
                .and_then(|mut s| {
                    if let Some(n) = args.max_steps {
                        s.max_steps = n;
                    }
                    let mut sim = Simulation::new(&s, algo).map_err(|e| e.to_string())?;
                    sim.set_recording(false);
                    let out = sim.run(s.max_steps);
                    let optimal = e.optimal * map.resolution;
                    let ratio = if optimal > 0.0 {
                        out.path_length / optimal
                    } else {
                        1.0
                    };
                    Ok((out.status == Status::Reached, ratio))
                });
            bar.inc(1);
            Result1 {
                algo,
                bucket: e.bucket,
                index,
                run,
            }
        })
        .collect();
    bar.finish_and_clear();
    let invalid: Vec<&Result1> = results.iter().filter(|r| r.run.is_err()).collect();
    if let Some(first) = invalid.first() {
        // The reason, once: the table counts them.
        let _ = writeln!(
            std::io::stderr(),
            "munav scen: {} of {} runs could not be run; the first, problem {} ({}): {}",
            invalid.len(),
            results.len(),
            first.index,
            first.algo.name(),
            first.run.as_ref().err().map_or("", String::as_str)
        );
    }
    let mut buckets: Vec<u32> = selected.iter().map(|(_, e)| e.bucket).collect();
    buckets.sort_unstable();
    buckets.dedup();
    let mut rows = Vec::new();
    for &algo in &algos {
        let of_algo: Vec<&Result1> = results.iter().filter(|r| r.algo == algo).collect();
        for &b in &buckets {
            let in_bucket: Vec<&Result1> =
                of_algo.iter().copied().filter(|r| r.bucket == b).collect();
            rows.push(row(algo, Some(b), &in_bucket));
        }
        rows.push(row(algo, None, &of_algo));
    }
    if args.json {
        return emit(&serde_json::to_string_pretty(&rows)?);
    }
    // A file read from standard input is named so, not `-`.
    let named = |path: &std::path::Path| {
        if super::is_stdin(path) {
            "standard input".to_owned()
        } else {
            path.display().to_string()
        }
    };
    emit(&format!(
        "{} of the {} problems of {} on {} ({} × {} cells, {} m each)",
        selected.len(),
        entries.len(),
        named(&args.scen),
        named(&args.map),
        map.width(),
        map.height(),
        // Shortest digits: `{}` wrote 1e-300 as 301 decimals.
        munav::error::Number(map.resolution)
    ))?;
    emit("algorithm   bucket  problems  success  path/optimal median  p95")?;
    let fmt = |v: Option<f64>| v.map_or_else(|| "-".to_owned(), |v| format!("{v:.3}"));
    for r in &rows {
        let errors = if r.errors > 0 {
            format!("  ({} invalid)", r.errors)
        } else {
            String::new()
        };
        emit(&format!(
            "{:<11} {:>6}  {:>8}  {:>6.1}%  {:>19}  {:>5}{errors}",
            r.algorithm,
            r.bucket.map_or_else(|| "all".to_owned(), |b| b.to_string()),
            r.problems,
            100.0 * r.success_rate,
            fmt(r.ratio_median),
            fmt(r.ratio_p95),
        ))?;
    }
    Ok(())
}

/// The refusal of a `.scen` file (`path`) that lists no problems.
pub fn no_problems(path: &Path) -> Refused {
    Refused(format!(
        "{:?}: no problems (a .scen file lists one a line after `version 1`)",
        path.display().to_string()
    ))
}
