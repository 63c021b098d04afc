//! `munav bench [--json]`: steps/s per algorithm and family, and
//! closest-obstacle queries/s at three world sizes.

use std::time::Instant;

use clap::Args;
use munav::Algorithm;
use munav::presets;
use munav::sim::Simulation;
use nalgebra::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::{Refused, emit};

/// `munav bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Print one JSON object (machine, step rates, query rates).
    #[arg(long)]
    json: bool,
}
/// Steps timed per algorithm and family: one run capped at this many
/// steps, repeated from the start while it finishes sooner.
const BENCH_STEPS: u64 = 20_000;
/// Closest-obstacle queries per world size.
const BENCH_QUERIES: usize = 200_000;

#[derive(Serialize)]
struct Machine {
    cpu: String,
    cores: usize,
}

#[derive(Serialize)]
struct StepRate {
    algorithm: &'static str,
    family: &'static str,
    /// Status and length of one run (capped at [`BENCH_STEPS`]).
    status: &'static str,
    steps: u64,
    /// Steps timed over the repeated runs, and their wall-clock time (s).
    timed_steps: u64,
    seconds: f64,
    steps_per_second: f64,
}

#[derive(Serialize)]
struct QueryRate {
    edges: usize,
    /// Query range (m); `null` for unbounded.
    range: Option<f64>,
    queries: usize,
    seconds: f64,
    queries_per_second: f64,
}

#[derive(Serialize)]
struct Bench {
    machine: Machine,
    steps: Vec<StepRate>,
    closest: Vec<QueryRate>,
}

fn machine() -> Machine {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_owned())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_owned());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Machine { cpu, cores }
}

fn per_second(count: f64, seconds: f64) -> f64 {
    if seconds > 0.0 { count / seconds } else { 0.0 }
}

/// Runs the benchmark and prints it.
pub fn bench(args: BenchArgs) -> Result<(), Refused> {
    let json = args.json;
    let machine = machine();
    if !json {
        emit(&format!(
            "machine: {}, {} cores",
            machine.cpu, machine.cores
        ))?;
        #[cfg(debug_assertions)]
        emit("(debug build: run `cargo run --release -- bench` for meaningful numbers)")?;
    }
    let mut steps = Vec::new();
    for algorithm in Algorithm::ALL {
        for family in presets::NAMES {
            let scenario = presets::default_scenario(family)?;
            let mut sim = Simulation::new(&scenario, algorithm)?;
            sim.set_recording(false);
            // One run of at most BENCH_STEPS steps, repeated from the start
            // until BENCH_STEPS steps have been timed in total.
            let t = Instant::now();
            let outcome = sim.run(BENCH_STEPS);
            let mut timed = outcome.steps.max(1);
            while timed < BENCH_STEPS {
                sim.reset();
                timed += sim.run(BENCH_STEPS - timed).steps.max(1);
            }
            let seconds = t.elapsed().as_secs_f64();
            let rate = StepRate {
                algorithm: algorithm.name(),
                family,
                status: outcome.status.name(),
                steps: outcome.steps,
                timed_steps: timed,
                seconds,
                steps_per_second: per_second(timed as f64, seconds),
            };
            if !json {
                emit(&format!(
                    "steps   {:<10} {:<10} {:>6} steps ({:<11}) {:>12.0} steps/s",
                    rate.algorithm, rate.family, rate.steps, rate.status, rate.steps_per_second
                ))?;
            }
            steps.push(rate);
        }
    }
    let mut closest = Vec::new();
    for edges in [100, 1_000, 10_000] {
        let world = munav::world::random_world(edges, 1);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let points: Vec<Point2<f64>> = (0..BENCH_QUERIES)
            .map(|_| Point2::new(rng.random_range(0.0..100.0), rng.random_range(0.0..100.0)))
            .collect();
        for range in [Some(1.0), None] {
            let t = Instant::now();
            let mut found = 0_usize;
            for &p in &points {
                if world.closest(p, range.unwrap_or(f64::INFINITY)).is_some() {
                    found += 1;
                }
            }
            let seconds = t.elapsed().as_secs_f64();
            std::hint::black_box(found);
            let rate = QueryRate {
                edges: world.edge_count(),
                range,
                queries: points.len(),
                seconds,
                queries_per_second: per_second(points.len() as f64, seconds),
            };
            if !json {
                let range = range.map_or("unbounded".to_owned(), |r| format!("range {r} m"));
                emit(&format!(
                    "closest {:>6} edges {:<13} {:>12.0} queries/s",
                    rate.edges, range, rate.queries_per_second
                ))?;
            }
            closest.push(rate);
        }
    }
    if json {
        let report = Bench {
            machine,
            steps,
            closest,
        };
        emit(&serde_json::to_string(&report)?)?;
    }
    Ok(())
}
