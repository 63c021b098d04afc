//! The `munav` command-line tool: a thin shell over the library.
//!
//! ```text
//! munav presets                                   list the scenario generators
//! munav preset NAME [--set key=value ...]         print a generated scenario (JSON)
//! munav run FILE|- --algo ALGO [--max-steps N] [--json]
//!                                                 run one scenario (ALGO: munav,
//!                                                 munav-paper, bug2-left,
//!                                                 bug2-right, apf)
//! munav bench [--json]                            steps/s and closest-obstacle queries/s
//! munav experiments ...                           the paper's experiments (issue 6)
//! ```
//!
//! Exit status: 0 when the command ran (for `run`, whatever the outcome),
//! 2 with a one-line message on stderr for bad input.
//!
//! The arguments are parsed by hand: five subcommands with a handful of
//! flags each do not justify a dependency, and the parser below accepts
//! both `--flag value` and `--flag=value`.

use std::io::Read;
use std::process::ExitCode;
use std::time::Instant;

use munav::presets;
use munav::sim::{Outcome, Simulation};
use munav::{Algorithm, Scenario};
use nalgebra::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

const USAGE: &str = "usage:
  munav presets
  munav preset NAME [--set key=value ...]
  munav run FILE|- --algo ALGO [--max-steps N] [--json]
  munav bench [--json]
  munav experiments [--quick] [--family NAME] [--out DIR] [--json]";

/// A refused command line or input: printed on one line, exit status 2.
struct Refused(String);

impl<E: std::fmt::Display> From<E> for Refused {
    fn from(e: E) -> Self {
        Refused(e.to_string())
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest = args.get(1..).unwrap_or_default();
    let result = match args.first().map(String::as_str) {
        Some("presets") => list_presets(rest),
        Some("preset") => preset(rest),
        Some("run") => run(rest),
        Some("bench") => bench(rest),
        Some("experiments") => experiments(rest),
        Some("help" | "--help" | "-h") => emit(USAGE),
        Some(other) => Err(Refused(format!(
            "unknown command {other:?} (expected presets, preset, run, bench or experiments)"
        ))),
        None => Err(Refused(
            "missing command (presets, preset, run, bench or experiments; see `munav help`)".into(),
        )),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Refused(msg)) => {
            eprintln!("munav: {msg}");
            ExitCode::from(2)
        }
    }
}

/// Command-line words after the subcommand, consumed flag by flag.
struct Args<'a> {
    words: std::slice::Iter<'a, String>,
    /// The value of a `--flag=value` word, pending for [`Args::value`].
    inline: Option<&'a str>,
}

impl<'a> Args<'a> {
    fn new(words: &'a [String]) -> Self {
        Args {
            words: words.iter(),
            inline: None,
        }
    }

    /// The next word, split at `=` when it is a `--flag=value`.
    fn next(&mut self) -> Option<&'a str> {
        let word = self.words.next()?.as_str();
        match word.split_once('=') {
            Some((flag, value)) if flag.starts_with("--") => {
                self.inline = Some(value);
                Some(flag)
            }
            _ => {
                self.inline = None;
                Some(word)
            }
        }
    }

    /// The value of the flag just read.
    fn value(&mut self, flag: &str) -> Result<&'a str, Refused> {
        match self.inline.take() {
            Some(v) => Ok(v),
            None => self
                .words
                .next()
                .map(String::as_str)
                .ok_or_else(|| Refused(format!("{flag} needs a value"))),
        }
    }

    /// Refuses a `--flag=value` given to a flag that takes no value.
    fn no_value(&mut self, flag: &str) -> Result<(), Refused> {
        match self.inline.take() {
            Some(_) => Err(Refused(format!("{flag} takes no value"))),
            None => Ok(()),
        }
    }
}

/// Prints one line on standard output. A closed pipe (`munav presets |
/// head -1`) ends the output quietly instead of panicking.
fn emit(line: &str) -> Result<(), Refused> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{line}") {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.map_err(|e| Refused(format!("standard output: {e}"))),
    }
}

fn unknown(word: &str) -> Refused {
    if word.starts_with('-') && word != "-" {
        Refused(format!("unknown flag {word:?}"))
    } else {
        Refused(format!("unexpected argument {word:?}"))
    }
}

fn list_presets(words: &[String]) -> Result<(), Refused> {
    if let Some(word) = words.first() {
        return Err(unknown(word));
    }
    for p in presets::presets() {
        let params: Vec<String> = p
            .params
            .iter()
            .map(|s| format!("{}={}", s.name, s.default))
            .collect();
        let line = format!("{} {}", p.name, params.join(" "));
        emit(line.trim_end())?;
    }
    Ok(())
}

fn preset(words: &[String]) -> Result<(), Refused> {
    let mut args = Args::new(words);
    let mut name = None;
    let mut params = Vec::new();
    while let Some(word) = args.next() {
        match word {
            "--set" => {
                let pair = args.value("--set")?;
                let (key, value) = pair
                    .split_once('=')
                    .ok_or_else(|| Refused(format!("--set expects key=value, got {pair:?}")))?;
                let value: f64 = value
                    .parse()
                    .map_err(|_| Refused(format!("--set {key}: {value:?} is not a number")))?;
                params.push((key.to_owned(), value));
            }
            w if name.is_none() && !w.starts_with('-') => name = Some(w),
            w => return Err(unknown(w)),
        }
    }
    let name = name.ok_or_else(|| Refused("preset needs a NAME (see `munav presets`)".into()))?;
    let scenario = presets::generate(name, &params)?;
    emit(&scenario.to_json())
}

fn read_scenario(path: &str) -> Result<Scenario, Refused> {
    let text = if path == "-" {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| Refused(format!("standard input: {e}")))?;
        text
    } else {
        std::fs::read_to_string(path).map_err(|e| Refused(format!("{path}: {e}")))?
    };
    let source = if path == "-" { "standard input" } else { path };
    Scenario::from_json(&text).map_err(|e| Refused(format!("{source}: {e}")))
}

fn run(words: &[String]) -> Result<(), Refused> {
    let mut args = Args::new(words);
    let (mut file, mut algo, mut max_steps, mut json) = (None, None, None, false);
    while let Some(word) = args.next() {
        match word {
            "--algo" => {
                let name = args.value(word)?;
                algo = Some(
                    Algorithm::from_name(name)
                        .ok_or_else(|| munav::ScenarioError::UnknownAlgorithm(name.to_owned()))?,
                );
            }
            "--max-steps" => {
                let n = args.value(word)?;
                max_steps = Some(n.parse::<u64>().map_err(|_| {
                    Refused(format!("--max-steps: {n:?} is not a non-negative integer"))
                })?);
            }
            "--json" => {
                args.no_value(word)?;
                json = true;
            }
            w if file.is_none() && (w == "-" || !w.starts_with('-')) => file = Some(w),
            w => return Err(unknown(w)),
        }
    }
    let file = file.ok_or_else(|| Refused("run needs a scenario FILE or - for stdin".into()))?;
    let algo = algo.ok_or_else(|| {
        Refused("run needs --algo (munav, munav-paper, bug2-left, bug2-right or apf)".into())
    })?;
    let mut scenario = read_scenario(file)?;
    if let Some(n) = max_steps {
        scenario.max_steps = n;
    }
    let mut sim = Simulation::new(&scenario, algo)?;
    sim.set_recording(false);
    let outcome = sim.run(scenario.max_steps);
    if json {
        emit(&serde_json::to_string(&outcome)?)?;
    } else {
        print_outcome(algo, &outcome)?;
    }
    Ok(())
}

fn print_outcome(algo: Algorithm, o: &Outcome) -> Result<(), Refused> {
    emit(&format!(
        "{}: {} after {} steps ({:.2} s simulated), path {:.3} m, {} contacts, min clearance {:.3} m",
        algo.name(),
        o.status,
        o.steps,
        o.time,
        o.path_length,
        o.contacts,
        o.min_clearance
    ))
}

/// `munav experiments`: the experiment harness of issue 6
/// (`munav::experiments::cli`), given the arguments after `experiments`.
#[cfg(not(target_arch = "wasm32"))]
fn experiments(words: &[String]) -> Result<(), Refused> {
    munav::experiments::cli(words).map_err(Refused)
}

/// The experiment harness is native-only (`munav::experiments` is not
/// compiled for wasm32, where `cargo test --target wasm32-unknown-unknown`
/// still builds this binary).
#[cfg(target_arch = "wasm32")]
fn experiments(_words: &[String]) -> Result<(), Refused> {
    Err(Refused(
        "experiments: not available in a wasm32 build".into(),
    ))
}

// ---------------------------------------------------------------------------
// bench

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

fn bench(words: &[String]) -> Result<(), Refused> {
    let mut args = Args::new(words);
    let mut json = false;
    while let Some(word) = args.next() {
        match word {
            "--json" => {
                args.no_value(word)?;
                json = true;
            }
            w => return Err(unknown(w)),
        }
    }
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
