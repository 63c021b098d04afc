//! The success benchmark (beyond the paper): how often each algorithm
//! reaches the goal, and how long its path is against the shortest
//! possible one, over hundreds of generated worlds; and the same worlds
//! under sensing noise.
//!
//! # Worlds ([`worlds`])
//!
//! - **Mazes** (the `maze` family): cols and rows drawn from 4–16 cells,
//!   corridors (cell − thickness) from 1.2 to 4 m, walls 0.1–0.5 m thick,
//!   both generators, every start/goal placement; half of them perfect
//!   (class `maze, perfect`), half with loops (braid 5–30 %) and some with
//!   open rooms (class `maze, loops`). Parameters are drawn from a fixed
//!   seed, so the list is the same on every run.
//! - **Large mazes** ([`LARGE_MAZES`] of them, class `maze, large`): the
//!   same draw with 24–40 cells a side and corridors of 1.2–2.5 m, half
//!   perfect, half with loops, from a stream of their own, last in the
//!   list (the other worlds, and the noise benchmark's every third one,
//!   are those of a benchmark without them). The scale of a MovingAI maze
//!   map, where a mapless search's path grows faster than the shortest.
//! - **Every family's parameter sweep**: `blocks`, `rooms`, `spirals`,
//!   `s-shaped`, `office`, `cluttered` and `empty` over grids of their
//!   parameters (one class per family).
//! - **Random clutter** (the `random` family: every base pattern plus
//!   30 seeded random obstacles, several seeds).
//!
//! # Measures
//!
//! For each world the shortest path of the robot's disc is computed
//! ([`crate::analysis::shortest`]); a world where none is found is *unsolved* and
//! left out of every rate (it is listed). Each algorithm gets a budget of
//! [`BUDGET_FACTOR`] × the shortest length, converted to steps at full
//! speed (`budget = ⌈50 · L / (speed · dt)⌉`, at most [`MAX_BUDGET`]), and
//! succeeds when it reaches the goal within it. Per world class and
//! algorithm: the success rate, the median and 95th percentile (nearest
//! rank) of path length ÷ shortest over the runs that reached the goal,
//! and contacts (steps clipped at an obstacle), summed and as the number of
//! runs with any.
//!
//! **What a map buys**: on every solved world the harness also runs a
//! yardstick that is not a controller ([`crate::analysis::explorer`]): a
//! planner that knows its position, maps every grid node it senses within
//! ρmax, assumes the rest free and follows the shortest path on that
//! belief (D\* Lite). Its path ÷ shortest is against the same grid's
//! full-knowledge shortest path ([`ExplorerRecord::ratio`]; the table also
//! gives it ÷ the continuous shortest path), per class beside µNav's and
//! the best mapless baseline's. µNav cannot do this by design (no
//! position, no map): the table says what the target of path ≤ 2× the
//! shortest (median) and ≤ 6× (p95) on mazes costs.
//!
//! A run that travels less than [`STALL_DISTANCE`] in [`STALL_STEPS`]
//! steps is stopped as `stalled` (a failure; see [`run_until_stalled`]).
//!
//! The noise benchmark runs the same worlds (every third one in the full
//! sweep, 101 worlds of every class; the first 6 with `--quick`) at
//! [`noise_levels`]: Gaussian bearing noise up to 10°, range noise up to
//! 0.03 m and dropout up to 0.1 together, one seed per world; there
//! Bug2 localises by odometry scaled with the noise
//! ([`crate::control::bug2::odometry_for_sensing`]).
//!
//! # Running a part of it ([`Selection`])
//!
//! `munav experiments --family success` runs the whole benchmark. Three
//! options narrow it, to measure one change quickly: `--algorithm
//! munav,munav-paper` (only those algorithms), `--noise-level 3` (only that
//! index into [`noise_levels`], 3 = the bounds in the full sweep;
//! with `--quick` the levels are 0 and 1) and `--seed N` (N ≠ 0 draws other
//! mazes, other clutter and other noise: worlds a change was not tuned on).
//! The tables then show `–` for what was not run.

use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{Chart, Mode, Progress, algorithm_colour, algorithm_title, charts_figure};
use crate::control::Algorithm;
use crate::scenario::Scenario;
use crate::sim::Simulation;

/// The algorithms compared, in table order: every algorithm of the crate.
pub const ALGORITHMS: [Algorithm; Algorithm::ALL.len()] = Algorithm::ALL;

/// A run's budget: the same as a `.scen` problem's (`munav import --scen`,
/// `importMap`'s `scen`).
pub use crate::scenario::import::{BUDGET_FACTOR, MAX_BUDGET, budget};

/// One generated world of the benchmark.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorldSpec {
    /// Its class in the tables.
    pub class: &'static str,
    /// The preset family.
    pub family: &'static str,
    /// The preset parameters.
    pub params: Vec<(String, f64)>,
}

impl WorldSpec {
    /// `family k=v k=v`.
    pub fn label(&self) -> String {
        let mut s = self.family.to_string();
        for (k, v) in &self.params {
            let _ = write!(s, " {k}={}", super::trim_num(*v));
        }
        s
    }
}

fn spec(class: &'static str, family: &'static str, params: &[(&str, f64)]) -> WorldSpec {
    WorldSpec {
        class,
        family,
        params: params.iter().map(|&(k, v)| (k.to_string(), v)).collect(),
    }
}

/// Rounds to 2 decimals (labels stay short; the preset rounds coordinates).
fn r2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

/// The benchmark's worlds (see the module docs): 315 in the full sweep,
/// 20 with `--quick`.
pub fn worlds(mode: Mode) -> Vec<WorldSpec> {
    worlds_seeded(mode, 0)
}

/// How many large mazes (24–40 cells a side) the full benchmark has: half
/// perfect, half with loops, in one class.
pub const LARGE_MAZES: u32 = 12;

/// A batch of the benchmark's seeded mazes: `count` of them, `cells` a side
/// (columns and rows drawn apart), corridors `corridor` m wide, even ones
/// perfect (`classes[0]`), odd ones with loops and some with open rooms
/// (`classes[1]`); the preset seeds start at `first_seed`. Public so that
/// a study (`examples/maze_sweep.rs`) draws its mazes as the benchmark does.
pub struct MazeDraw {
    /// How many mazes.
    pub count: u32,
    /// Cells a side (columns and rows drawn apart).
    pub cells: std::ops::RangeInclusive<u32>,
    /// Corridor width (m).
    pub corridor: std::ops::RangeInclusive<f64>,
    /// The classes of the perfect mazes and of those with loops.
    pub classes: [&'static str; 2],
    /// The first maze's preset seed.
    pub first_seed: f64,
}

impl MazeDraw {
    /// Appends the batch to `out`, drawing from `rng`; the preset seeds are
    /// offset by `1000 × offset` (the world seed).
    pub fn draw(&self, rng: &mut ChaCha8Rng, offset: f64, out: &mut Vec<WorldSpec>) {
        for k in 0..self.count {
            let cols = f64::from(rng.random_range(self.cells.clone()));
            let rows = f64::from(rng.random_range(self.cells.clone()));
            let corridor = r2(rng.random_range(self.corridor.clone()));
            let thickness = r2(rng.random_range(0.1..=0.5));
            let loops = k % 2 == 1;
            let braid = if loops {
                r2(rng.random_range(0.05..=0.3))
            } else {
                0.0
            };
            let rooms = if loops && k % 4 == 3 {
                f64::from(rng.random_range(1..=3))
            } else {
                0.0
            };
            out.push(spec(
                self.classes[usize::from(loops)],
                "maze",
                &[
                    ("cols", cols),
                    ("rows", rows),
                    ("cell", r2(corridor + thickness)),
                    ("thickness", thickness),
                    ("placement", f64::from(k % 4)),
                    ("braid", braid),
                    ("rooms", rooms),
                    ("method", f64::from(u32::from(k % 3 == 2))),
                    ("seed", self.first_seed + f64::from(k) + 1000.0 * offset),
                ],
            ));
        }
    }
}

/// The benchmark's worlds drawn with seed `seed`: 0 gives [`worlds`];
/// another value the same classes and counts with other mazes (their
/// parameters and layouts), other `cluttered` and `random` seeds.
pub fn worlds_seeded(mode: Mode, seed: u64) -> Vec<WorldSpec> {
    let quick = mode == Mode::Quick;
    let mut out = Vec::new();
    // Preset seeds are exact in f64 far beyond this.
    let offset = (seed % 1_000_000) as f64;
    let small = MazeDraw {
        count: if quick { 4 } else { 150 },
        cells: if quick { 4..=6 } else { 4..=16 },
        corridor: 1.21..=4.0,
        classes: ["maze, perfect", "maze, loops"],
        first_seed: 0.0,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(2009 + seed);
    small.draw(&mut rng, offset, &mut out);
    let sweep = |family: &'static str, axes: &[(&str, &[f64])], out: &mut Vec<WorldSpec>| {
        let grid = super::grid(axes);
        let take: Vec<Vec<(String, f64)>> = if quick {
            // The first and the last case of the grid.
            let mut v: Vec<_> = grid.first().cloned().into_iter().collect();
            if grid.len() > 1 {
                v.extend(grid.last().cloned());
            }
            v
        } else {
            grid
        };
        for params in take {
            out.push(WorldSpec {
                class: family,
                family,
                params,
            });
        }
    };
    sweep(
        "blocks",
        &[
            ("n", &[1.0, 4.0, 8.0]),
            ("d", &[2.0, 5.0]),
            ("angle", &[-60.0, 0.0, 45.0, 90.0]),
        ],
        &mut out,
    );
    sweep(
        "rooms",
        &[
            ("n", &[1.0, 2.0, 4.0, 6.0]),
            ("s", &[1.0, 3.0]),
            ("d", &[4.0, 8.0]),
        ],
        &mut out,
    );
    sweep(
        "spirals",
        &[
            ("n", &[1.0, 2.0, 4.0, 6.0]),
            ("inside", &[0.0, 1.0, 2.0]),
            ("angle", &[0.0, 135.0]),
        ],
        &mut out,
    );
    sweep(
        "s-shaped",
        &[
            ("d", &[4.0, 8.0, 12.0]),
            ("start_inside", &[0.0, 1.0]),
            ("goal_inside", &[0.0, 1.0]),
            ("angle", &[0.0, 90.0]),
        ],
        &mut out,
    );
    sweep(
        "office",
        &[
            ("n", &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]),
            ("configuration", &[0.0, 1.0]),
        ],
        &mut out,
    );
    sweep(
        "cluttered",
        &[
            ("density", &[0.2, 0.6, 1.0]),
            ("goal_inside", &[0.0, 1.0]),
            (
                "seed",
                &[1.0 + 3.0 * offset, 2.0 + 3.0 * offset, 3.0 + 3.0 * offset],
            ),
        ],
        &mut out,
    );
    sweep("empty", &[("distance", &[1.0, 10.0, 40.0])], &mut out);
    let random: Vec<WorldSpec> = super::grid(&[
        ("base", &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 7.0]),
        (
            "seed",
            &[
                1.0 + 4.0 * offset,
                2.0 + 4.0 * offset,
                3.0 + 4.0 * offset,
                4.0 + 4.0 * offset,
            ],
        ),
        ("count", &[30.0]),
    ])
    .into_iter()
    .map(|params| WorldSpec {
        class: "random clutter",
        family: "random",
        params,
    })
    .collect();
    if quick {
        out.extend(random.into_iter().step_by(14));
    } else {
        out.extend(random);
        // Last, and from their own stream: the other worlds, and which of
        // them the noise benchmark runs (every third), stay the same.
        let large = MazeDraw {
            count: LARGE_MAZES,
            cells: 24..=40,
            corridor: 1.21..=2.5,
            classes: ["maze, large", "maze, large"],
            first_seed: 500.0,
        };
        large.draw(
            &mut ChaCha8Rng::seed_from_u64(4018 + seed),
            offset,
            &mut out,
        );
    }
    out
}

/// One level of the noise benchmark.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NoiseSpec {
    /// Standard deviation of the goal-bearing noise (degrees).
    pub bearing_deg: f64,
    /// Standard deviation of the obstacle-range noise (m).
    pub range: f64,
    /// Probability that a reading is lost.
    pub dropout: f64,
}

impl NoiseSpec {
    fn label(&self) -> String {
        format!(
            "{}°, {} m, {}",
            super::trim_num(self.bearing_deg),
            super::trim_num(self.range),
            super::trim_num(self.dropout)
        )
    }

    fn apply(&self, s: &mut Scenario, seed: u64) {
        s.sensor.bearing_noise = self.bearing_deg.to_radians();
        s.sensor.range_noise = self.range;
        s.sensor.dropout = self.dropout;
        s.bug2 = Some(crate::control::bug2::Config {
            odometry: crate::control::bug2::odometry_for_sensing(
                s.sensor.bearing_noise,
                self.range,
            ),
        });
        s.seed = seed;
    }
}

/// The noise levels: none, then growing to the bounds (bearing
/// 10°, range 0.03 m, dropout 0.1) together.
pub fn noise_levels(mode: Mode) -> Vec<NoiseSpec> {
    let all = [
        (0.0, 0.0, 0.0),
        (2.0, 0.01, 0.02),
        (5.0, 0.02, 0.05),
        (10.0, 0.03, 0.1),
    ];
    let chosen: Vec<(f64, f64, f64)> = match mode {
        Mode::Quick => vec![all[0], all[3]],
        Mode::Full => all.to_vec(),
    };
    chosen
        .into_iter()
        .map(|(bearing_deg, range, dropout)| NoiseSpec {
            bearing_deg,
            range,
            dropout,
        })
        .collect()
}

/// One run of the benchmark.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Run {
    /// Index into [`Benchmark::worlds`].
    pub world: usize,
    /// The algorithm's name.
    pub algorithm: &'static str,
    /// Index into [`Benchmark::noise`].
    pub noise: usize,
    /// `reached`, `timeout`, `unreachable`, or `error: …`.
    pub status: String,
    /// Whether the goal was reached within the budget.
    pub reached: bool,
    /// Steps taken.
    pub steps: u64,
    /// Path length (m).
    pub path_length: f64,
    /// Steps clipped at an obstacle.
    pub contacts: u64,
    /// Path length ÷ shortest length, for a run that reached the goal.
    pub ratio: Option<f64>,
}

/// A world's shortest path and budget.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorldRecord {
    /// The world.
    pub spec: WorldSpec,
    /// Shortest path length (m), `None` if none was found (or the world
    /// could not be built).
    pub shortest: Option<f64>,
    /// Step budget of every run on it (0 when unsolved).
    pub budget: u64,
    /// Why the world could not be built, if it could not.
    pub error: Option<String>,
    /// The mapping planner's yardstick on it (`None` when unsolved).
    pub explorer: Option<ExplorerRecord>,
}

/// What the yardstick planner that knows its position and maps what it
/// senses ([`crate::analysis::explorer`]) did on a world.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExplorerRecord {
    /// `reached`, `unreachable` or `budget`.
    pub status: &'static str,
    /// Length travelled on the grid (m).
    pub length: f64,
    /// The same grid's shortest length under full knowledge (m).
    pub grid_shortest: Option<f64>,
    /// Length ÷ the same grid's shortest length, when reached: the
    /// yardstick's number.
    pub ratio: Option<f64>,
    /// Length ÷ the world's shortest length (the continuous one of the
    /// other columns), when reached.
    pub ratio_shortest: Option<f64>,
    /// Grid spacing (m).
    pub spacing: f64,
    /// Moves from grid node to grid node.
    pub moves: u64,
    /// Plan repairs (sensing changed the belief).
    pub repairs: u64,
}

impl ExplorerRecord {
    fn new(e: &crate::analysis::explorer::Exploration, shortest: f64) -> ExplorerRecord {
        let reached = e.status == crate::analysis::explorer::Status::Reached;
        ExplorerRecord {
            status: e.status.name(),
            length: e.length,
            grid_shortest: e.grid_shortest,
            ratio: e.ratio(),
            ratio_shortest: (reached && shortest > 0.0).then(|| e.length / shortest),
            spacing: e.spacing,
            moves: e.moves,
            repairs: e.repairs,
        }
    }
}

/// Everything the benchmark measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Benchmark {
    /// The worlds, their shortest paths and budgets.
    pub worlds: Vec<WorldRecord>,
    /// The noise levels (level 0 is noise-free).
    pub noise: Vec<NoiseSpec>,
    /// Every run.
    pub runs: Vec<Run>,
    /// Wall-clock time (s).
    pub seconds: f64,
}

/// Summary of a set of runs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stats {
    /// Runs counted (on solved worlds).
    pub runs: usize,
    /// Runs that reached the goal within the budget.
    pub reached: usize,
    /// `reached / runs` (NaN without runs; JSON `null`).
    pub success: f64,
    /// Median path ÷ shortest over the reached runs.
    pub median_ratio: Option<f64>,
    /// 95th percentile (nearest rank) of path ÷ shortest over the reached
    /// runs.
    pub p95_ratio: Option<f64>,
    /// Contacts summed over the runs.
    pub contacts: u64,
    /// Runs with at least one contact.
    pub runs_with_contacts: usize,
}

/// The `q`-quantile (0 < q ≤ 1) by nearest rank: the smallest value with
/// at least `q·n` values at or below it.
pub fn nearest_rank(values: &[f64], q: f64) -> Option<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| !x.is_nan()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let rank = (q * v.len() as f64).ceil().max(1.0) as usize;
    v.get(rank.min(v.len()) - 1).copied()
}

/// Statistics of `runs` (runs on unsolved worlds must be left out by the
/// caller).
pub fn stats<'a>(runs: impl IntoIterator<Item = &'a Run>) -> Stats {
    let mut n = 0;
    let mut reached = 0;
    let mut ratios = Vec::new();
    let mut contacts = 0;
    let mut with_contacts = 0;
    for r in runs {
        n += 1;
        if r.reached {
            reached += 1;
        }
        if let Some(x) = r.ratio {
            ratios.push(x);
        }
        contacts += r.contacts;
        if r.contacts > 0 {
            with_contacts += 1;
        }
    }
    Stats {
        runs: n,
        reached,
        success: if n > 0 {
            reached as f64 / n as f64
        } else {
            f64::NAN
        },
        median_ratio: super::median(&ratios),
        p95_ratio: nearest_rank(&ratios, 0.95),
        contacts,
        runs_with_contacts: with_contacts,
    }
}

/// Steps per stall check.
pub const STALL_STEPS: u64 = 20_000;

/// A run whose path grows by less than this (m) in [`STALL_STEPS`] steps
/// is stopped as stalled.
pub const STALL_DISTANCE: f64 = 0.05;

/// Runs to the end of the scenario's budget, or until the robot has
/// travelled less than [`STALL_DISTANCE`] in [`STALL_STEPS`] steps (at
/// full speed it would travel 500 m): standing still, it cannot get
/// anywhere (APF at a local minimum), and the rest of a 50× budget would
/// only cost time. Returns the outcome and whether it stalled.
pub fn run_until_stalled(sim: &mut Simulation) -> (crate::sim::Outcome, bool) {
    let mut last = 0.0;
    loop {
        let o = sim.run(STALL_STEPS);
        if o.status != crate::sim::Status::Running {
            return (o, false);
        }
        if o.path_length - last < STALL_DISTANCE {
            return (o, true);
        }
        last = o.path_length;
    }
}

/// Calls `advance` on its progress when dropped, at the end of a run
/// whichever way the run's closure returns.
struct Advance<'a>(&'a dyn Progress);

impl Drop for Advance<'_> {
    fn drop(&mut self) {
        self.0.advance();
    }
}

/// Which part of the benchmark to run (module docs, "Running a part of
/// it"); the default is all of it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// Only these algorithms (`None`: every one of [`ALGORITHMS`]).
    pub algorithms: Option<Vec<Algorithm>>,
    /// Only this index into [`noise_levels`] (`None`: every level).
    pub noise_level: Option<usize>,
    /// The worlds' and the noise's seed: 0 is the published benchmark
    /// ([`worlds_seeded`]).
    pub seed: u64,
}

impl Selection {
    /// Whether this selection runs algorithm `a` at noise level `k`.
    pub fn includes(&self, a: Algorithm, k: usize) -> bool {
        self.noise_level.is_none_or(|l| l == k)
            && self.algorithms.as_ref().is_none_or(|v| v.contains(&a))
    }
}

/// Runs the benchmark, reporting its two stages (the worlds' shortest
/// paths, then the runs) to `progress`.
pub fn run(mode: Mode, progress: &dyn Progress) -> Benchmark {
    run_selected(mode, &Selection::default(), progress)
}

/// [`run`], restricted to `selection`.
pub fn run_selected(mode: Mode, selection: &Selection, progress: &dyn Progress) -> Benchmark {
    let t0 = std::time::Instant::now();
    let specs = worlds_seeded(mode, selection.seed);
    let noise = noise_levels(mode);
    progress.stage("success benchmark: shortest paths", specs.len() as u64);
    let built: Vec<(WorldRecord, Option<Scenario>)> = specs
        .par_iter()
        .map(|spec| {
            let world = match crate::scenario::presets::generate(spec.family, &spec.params) {
                Err(e) => (
                    WorldRecord {
                        spec: spec.clone(),
                        shortest: None,
                        budget: 0,
                        error: Some(e.to_string()),
                        explorer: None,
                    },
                    None,
                ),
                Ok(s) => {
                    let shortest = crate::analysis::shortest::for_scenario(&s).map(|p| p.length);
                    let budget = shortest.map_or(0, |l| budget(l, &s));
                    (
                        WorldRecord {
                            spec: spec.clone(),
                            shortest,
                            budget,
                            error: None,
                            explorer: None,
                        },
                        Some(s),
                    )
                }
            };
            progress.advance();
            world
        })
        .collect();
    progress.note(&format!(
        "experiments: success benchmark: {} worlds, shortest paths in {:.1} s",
        built.len(),
        t0.elapsed().as_secs_f64()
    ));
    // The mapping planner's yardstick on every solved world.
    let t1 = std::time::Instant::now();
    progress.stage(
        "success benchmark: mapping planner yardstick",
        built.len() as u64,
    );
    let explored: Vec<Option<ExplorerRecord>> = built
        .par_iter()
        .map(|(rec, s)| {
            let _done = Advance(progress);
            let (Some(s), Some(l)) = (s, rec.shortest) else {
                return None;
            };
            crate::analysis::explorer::for_scenario(s).map(|e| ExplorerRecord::new(&e, l))
        })
        .collect();
    let mut built = built;
    for ((rec, _), e) in built.iter_mut().zip(explored) {
        rec.explorer = e;
    }
    progress.note(&format!(
        "experiments: success benchmark: mapping planner yardstick in {:.1} s",
        t1.elapsed().as_secs_f64()
    ));
    // Noisy levels on every third world in the full sweep (101 worlds
    // of every class), on the first 6 with --quick.
    let noisy = |w: usize| match mode {
        Mode::Quick => w < 6,
        Mode::Full => w % 3 == 0,
    };
    let mut jobs: Vec<(usize, Algorithm, usize)> = Vec::new();
    for (w, (rec, s)) in built.iter().enumerate() {
        if s.is_none() || rec.shortest.is_none() {
            continue;
        }
        for (k, _) in noise.iter().enumerate() {
            if k > 0 && !noisy(w) {
                continue;
            }
            for a in ALGORITHMS {
                if selection.includes(a, k) {
                    jobs.push((w, a, k));
                }
            }
        }
    }
    progress.stage("success benchmark: runs", jobs.len() as u64);
    let runs: Vec<Run> = jobs
        .par_iter()
        .map(|&(w, a, k)| {
            let _done = Advance(progress);
            let (rec, s) = &built[w];
            let mut s = s
                .clone()
                .unwrap_or_else(|| Scenario::new([0.0; 2], [1.0, 0.0]));
            if let Some(level) = noise.get(k) {
                level.apply(&mut s, 1 + w as u64 + (selection.seed << 20));
            }
            s.max_steps = rec.budget.max(1);
            let shortest = rec.shortest.unwrap_or(f64::NAN);
            match Simulation::new(&s, a) {
                Err(e) => Run {
                    world: w,
                    algorithm: a.name(),
                    noise: k,
                    status: format!("error: {e}"),
                    reached: false,
                    steps: 0,
                    path_length: 0.0,
                    contacts: 0,
                    ratio: None,
                },
                Ok(mut sim) => {
                    sim.set_recording(false);
                    let (o, stalled) = run_until_stalled(&mut sim);
                    Run {
                        world: w,
                        algorithm: a.name(),
                        noise: k,
                        status: if stalled {
                            "stalled".to_string()
                        } else {
                            o.status.to_string()
                        },
                        reached: o.reached,
                        steps: o.steps,
                        path_length: o.path_length,
                        contacts: o.contacts,
                        ratio: o.reached.then(|| o.path_length / shortest),
                    }
                }
            }
        })
        .collect();
    let bench = Benchmark {
        worlds: built.into_iter().map(|(r, _)| r).collect(),
        noise,
        runs,
        seconds: t0.elapsed().as_secs_f64(),
    };
    progress.note(&format!(
        "experiments: success benchmark: {} runs in {:.1} s",
        bench.runs.len(),
        bench.seconds
    ));
    bench
}

/// A row of the "What a map buys" table.
#[derive(Clone, Copy)]
enum MapRow<'a> {
    /// One class.
    Class(&'a str),
    /// Every maze.
    Mazes,
    /// Every world.
    All,
}

impl MapRow<'_> {
    fn keeps(self, w: &WorldRecord) -> bool {
        match self {
            MapRow::Class(c) => w.spec.class == c,
            MapRow::Mazes => w.spec.family == "maze",
            MapRow::All => true,
        }
    }
}

/// One `--json` object of the benchmark: one class, algorithm and noise
/// level.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct JsonSuccess {
    /// Always `"success"`.
    pub kind: &'static str,
    /// World class, or `all`.
    pub class: String,
    /// Algorithm name.
    pub algorithm: &'static str,
    /// The noise level.
    pub noise: NoiseSpec,
    /// Worlds of the class (solved or not).
    pub worlds: usize,
    /// The statistics (over the solved worlds).
    #[serde(flatten)]
    pub stats: Stats,
}

impl Benchmark {
    /// The classes, in the order of [`worlds`].
    pub fn classes(&self) -> Vec<&'static str> {
        let mut v: Vec<&'static str> = Vec::new();
        for w in &self.worlds {
            if !v.contains(&w.spec.class) {
                v.push(w.spec.class);
            }
        }
        v
    }

    /// Runs of one algorithm at one noise level on the worlds of a class
    /// (`None`: every class).
    fn select<'a>(
        &'a self,
        class: Option<&'a str>,
        algorithm: &'a str,
        noise: usize,
    ) -> impl Iterator<Item = &'a Run> + 'a {
        self.runs.iter().filter(move |r| {
            r.algorithm == algorithm
                && r.noise == noise
                && class.is_none_or(|c| self.worlds.get(r.world).is_some_and(|w| w.spec.class == c))
        })
    }

    /// Whether world `w` is a maze of `class` (of any maze class when
    /// `None`).
    fn in_maze_class(&self, w: usize, class: Option<&str>) -> bool {
        self.worlds
            .get(w)
            .is_some_and(|rec| class.map_or(rec.spec.family == "maze", |c| rec.spec.class == c))
    }

    /// Path ÷ shortest of the two hands of an algorithm pair on the
    /// noise-free mazes of `class` (every maze class when `None`), combined
    /// per world by `combine` over the worlds that both hands reached:
    /// (worlds, median, p95).
    fn paired_hands(
        &self,
        class: Option<&str>,
        left: Algorithm,
        right: Algorithm,
        combine: fn(f64, f64) -> f64,
    ) -> (usize, Option<f64>, Option<f64>) {
        let values: Vec<f64> = self
            .select(None, left.name(), 0)
            .filter(|l| self.in_maze_class(l.world, class))
            .filter_map(|l| {
                let r = self
                    .select(None, right.name(), 0)
                    .find(|r| r.world == l.world)?;
                Some(combine(l.ratio?, r.ratio?))
            })
            .collect();
        (
            values.len(),
            nearest_rank(&values, 0.5),
            nearest_rank(&values, 0.95),
        )
    }

    /// The mazes' path ÷ shortest when a hand must be chosen a priori
    /// (the mean of the two hands per world) and when an oracle picks the
    /// better one, beside µNav's; nothing when the hands were not run.
    fn hands_markdown(&self, o: &mut String) {
        let pairs = [
            ("Bug2", Algorithm::Bug2Left, Algorithm::Bug2Right),
            ("wall follower", Algorithm::WallLeft, Algorithm::WallRight),
        ];
        let ran = |a: Algorithm| self.select(None, a.name(), 0).next().is_some();
        if !pairs.iter().all(|&(_, l, r)| ran(l) && ran(r)) {
            return;
        }
        let mean: fn(f64, f64) -> f64 = |a, b| 0.5 * (a + b);
        let better: fn(f64, f64) -> f64 = f64::min;
        o.push_str("\n### Mazes: choosing a hand a priori\n\nBug2 and the wall follower must choose their hand before they start; the paper mediates Bug2's two hands in Ω. Path ÷ shortest on the noise-free mazes, median / p95 over the worlds both hands reached (their count in brackets): per world the **mean of the two hands** (what a hand chosen by a fair coin gives on average) and the **better hand** (chosen by an oracle that knows the outcome), beside µNav's, which needs no such choice (over the worlds it reached).\n\n| mazes | µNav | µNav (paper) |");
        for (name, _, _) in pairs {
            let _ = write!(o, " {name}, mean of hands | {name}, better hand |");
        }
        o.push_str("\n|---|---|---|---|---|---|---|\n");
        let classes = [
            (Some("maze, perfect"), "perfect"),
            (Some("maze, loops"), "with loops"),
            (None, "all"),
        ];
        let cell = |(n, m, p): (usize, Option<f64>, Option<f64>)| {
            format!("{} / {} ({n})", ratio(m), ratio(p))
        };
        for (class, label) in classes {
            let own = |a: Algorithm| {
                let runs: Vec<&Run> = self
                    .select(None, a.name(), 0)
                    .filter(|r| self.in_maze_class(r.world, class))
                    .collect();
                let s = stats(runs.iter().copied());
                cell((s.reached, s.median_ratio, s.p95_ratio))
            };
            let _ = write!(
                o,
                "| {label} | {} | {} |",
                own(Algorithm::MuNav),
                own(Algorithm::MuNavPaper)
            );
            for (_, l, r) in pairs {
                let _ = write!(
                    o,
                    " {} | {} |",
                    cell(self.paired_hands(class, l, r, mean)),
                    cell(self.paired_hands(class, l, r, better))
                );
            }
            o.push('\n');
        }
    }

    /// The yardstick's rows: per class (`Some`), then every maze and every
    /// world; (label, whether a world is in the row).
    fn map_rows(&self) -> Vec<(String, MapRow<'_>)> {
        let mut rows: Vec<(String, MapRow<'_>)> = self
            .classes()
            .into_iter()
            .map(|c| (c.to_string(), MapRow::Class(c)))
            .collect();
        rows.push(("**all mazes**".to_string(), MapRow::Mazes));
        rows.push(("**all**".to_string(), MapRow::All));
        rows
    }

    /// The mapping planner yardstick's records of the solved worlds in `row`.
    fn explored(&self, row: MapRow<'_>) -> Vec<&ExplorerRecord> {
        self.worlds
            .iter()
            .filter(|w| w.shortest.is_some() && row.keeps(w))
            .filter_map(|w| w.explorer.as_ref())
            .collect()
    }

    /// The mapping planner yardstick's path ÷ the same grid's shortest on
    /// the solved worlds (the mazes only when `mazes`): (worlds it ran on,
    /// worlds it reached, median, p95).
    pub fn yardstick(&self, mazes: bool) -> (usize, usize, Option<f64>, Option<f64>) {
        let recs = self.explored(if mazes { MapRow::Mazes } else { MapRow::All });
        let v: Vec<f64> = recs.iter().filter_map(|e| e.ratio).collect();
        (
            recs.len(),
            v.len(),
            super::median(&v),
            nearest_rank(&v, 0.95),
        )
    }

    /// "What a map buys": per class, the mapping planner's path ÷ shortest
    /// ([`crate::analysis::explorer`]) beside µNav's and the best mapless
    /// baseline's; nothing when the yardstick was not run.
    fn map_markdown(&self, o: &mut String) {
        let explored: Vec<&ExplorerRecord> = self
            .worlds
            .iter()
            .filter_map(|w| w.explorer.as_ref())
            .collect();
        if explored.is_empty() {
            return;
        }
        let solved = self.worlds.iter().filter(|w| w.shortest.is_some()).count();
        let reached = explored.iter().filter(|e| e.status == "reached").count();
        let repairs: Vec<f64> = explored.iter().map(|e| e.repairs as f64).collect();
        let _ = writeln!(
            o,
            "\n### What a map buys\n\nA yardstick, not a controller (`munav::analysis::explorer`): a planner that **knows its position and maps what it senses** — it remembers every node of the shortest-path grid within the sensing range ρmax of where it has been (more than a closest-obstacle sensor reports), assumes the nodes it has not sensed are free, follows the shortest path to the goal on that belief and repairs it (D* Lite) whenever a sensed obstacle blocks it. µNav cannot do this by design: it has no position and keeps no map. Its path ÷ shortest is against the same grid's shortest path under full knowledge (both 8-connected on the grid: an empty world gives 1); *÷ shortest* divides the same length by the continuous shortest path of the other columns. It reached the goal on {reached} of the {} solved worlds it ran on ({solved} solved; median {} plan repairs). Beside it: µNav (default), and the best mapless baseline of the class (the algorithm other than µNav's two variants with the highest success rate, then the lowest median), median / p95 (success).\n",
            explored.len(),
            super::median(&repairs).map_or("–".to_string(), |m| super::trim_num(m.round()))
        );
        o.push_str("| class | worlds | map + position, ÷ same grid | map + position, ÷ shortest | µNav | best mapless baseline |\n|---|---:|---|---|---|---|\n");
        let others: Vec<Algorithm> = ALGORITHMS
            .iter()
            .copied()
            .filter(|a| !matches!(a, Algorithm::MuNav | Algorithm::MuNavPaper))
            .collect();
        for (label, keep) in self.map_rows() {
            let in_row = |w: usize| self.worlds.get(w).is_some_and(|rec| keep.keeps(rec));
            let recs = self.explored(keep);
            let grid: Vec<f64> = recs.iter().filter_map(|e| e.ratio).collect();
            let cont: Vec<f64> = recs.iter().filter_map(|e| e.ratio_shortest).collect();
            let pair = |v: &[f64]| {
                format!(
                    "{} / {}",
                    ratio(super::median(v)),
                    ratio(nearest_rank(v, 0.95))
                )
            };
            let of =
                |a: Algorithm| stats(self.select(None, a.name(), 0).filter(|r| in_row(r.world)));
            let munav = of(Algorithm::MuNav);
            let munav_cell = if munav.runs == 0 {
                "–".to_string()
            } else {
                format!(
                    "{} / {} ({})",
                    ratio(munav.median_ratio),
                    ratio(munav.p95_ratio),
                    pct(munav.success)
                )
            };
            let best = others
                .iter()
                .map(|&a| (a, of(a)))
                .filter(|(_, s)| s.runs > 0)
                .min_by(|(_, x), (_, y)| {
                    y.success.total_cmp(&x.success).then(
                        x.median_ratio
                            .unwrap_or(f64::INFINITY)
                            .total_cmp(&y.median_ratio.unwrap_or(f64::INFINITY)),
                    )
                });
            let best_cell = best.map_or("–".to_string(), |(a, s)| {
                format!(
                    "{}: {} / {} ({})",
                    algorithm_title(a),
                    ratio(s.median_ratio),
                    ratio(s.p95_ratio),
                    pct(s.success)
                )
            });
            let unreached = recs.len() - grid.len();
            let _ = writeln!(
                o,
                "| {label} | {}{} | {} | {} | {munav_cell} | {best_cell} |",
                recs.len(),
                if unreached > 0 {
                    format!(" ({unreached} not reached)")
                } else {
                    String::new()
                },
                pair(&grid),
                pair(&cont)
            );
        }
    }

    /// Statistics of one algorithm at one noise level on a class.
    pub fn stats(&self, class: Option<&str>, algorithm: &str, noise: usize) -> Stats {
        stats(self.select(class, algorithm, noise))
    }

    /// The `--json` objects: per noise level, per class (and `all`), per
    /// algorithm. Noisy levels only for `all`.
    pub fn json(&self) -> Vec<JsonSuccess> {
        let mut out = Vec::new();
        for (k, level) in self.noise.iter().enumerate() {
            let mut classes: Vec<Option<&str>> = vec![None];
            if k == 0 {
                classes.extend(self.classes().into_iter().map(Some));
            }
            for class in classes {
                let worlds = self
                    .worlds
                    .iter()
                    .filter(|w| class.is_none_or(|c| w.spec.class == c))
                    .count();
                for a in ALGORITHMS {
                    out.push(JsonSuccess {
                        kind: "success",
                        class: class.unwrap_or("all").to_string(),
                        algorithm: a.name(),
                        noise: *level,
                        worlds,
                        stats: self.stats(class, a.name(), k),
                    });
                }
            }
        }
        out
    }

    /// The figures: (file name, SVG text, caption).
    pub fn figures(&self) -> Vec<(String, String, String)> {
        let mut out = Vec::new();
        // Fraction of solved worlds reached within k × the shortest path.
        let ks: Vec<f64> = (0..=34).map(|i| f64::from(i) * 0.05).collect();
        let ratio = algorithm_figure(
            "Solved worlds reached within k × the shortest path (noise-free)",
            "log10 k (1 = 10×, 1.7 = 50× the shortest path)",
            "fraction of worlds",
            &ks,
            |a| {
                let runs: Vec<&Run> = self.select(None, a.name(), 0).collect();
                let n = runs.len().max(1) as f64;
                ks.iter()
                    .map(|lk| {
                        let k = crate::math::powf(10.0, *lk);
                        runs.iter()
                            .filter(|r| r.ratio.is_some_and(|x| x <= k))
                            .count() as f64
                            / n
                    })
                    .collect()
            },
        );
        out.push((
            "success-ratio.svg".to_string(),
            ratio,
            "Fraction of the benchmark's solved worlds each algorithm reached with a path at most k times the shortest (noise-free); the right end is the budget, 50×.".to_string(),
        ));
        if self.noise.len() > 1 {
            let xs: Vec<f64> = self.noise.iter().map(|n| n.bearing_deg).collect();
            let noise = algorithm_figure(
                "Success under sensing noise (range σ and dropout grow with the bearing σ)",
                "bearing noise σ (degrees)",
                "success (%)",
                &xs,
                |a| {
                    (0..self.noise.len())
                        .map(|k| 100.0 * self.stats(None, a.name(), k).success)
                        .collect()
                },
            );
            out.push((
                "success-noise.svg".to_string(),
                noise,
                "Success rate within 50× the shortest path against the noise level, on the benchmark's worlds.".to_string(),
            ));
        }
        out
    }

    /// The RESULTS.md section.
    pub fn markdown(&self, figures: &[(String, String)]) -> String {
        let mut o = String::new();
        let solved = self.worlds.iter().filter(|w| w.shortest.is_some()).count();
        let _ = writeln!(
            o,
            "## Success beyond the paper: {} generated worlds\n",
            self.worlds.len()
        );
        let _ = writeln!(
            o,
            "Not in the paper. Worlds: seeded mazes (4–16 cells a side, corridors 1.2–4 m, perfect or with loops and open rooms; and, as `maze, large`, 24–40 cells a side with corridors of 1.2–2.5 m), every family's parameter sweep, and random clutter (module `munav::analysis::experiments::success`). For each world the shortest path of the robot's disc is computed (`munav::analysis::shortest`: A* on a clearance grid, string pulling and relaxation; within 0.002 % of the closed-form answer on its test worlds, never shorter than the optimum); {solved} of {} worlds have one (the others are listed below and left out of every rate). Each run's budget is {} × the shortest length at full speed (at most {} steps); *success* is reaching the goal within it. *path ÷ shortest* is over the runs that reached the goal (median / 95th percentile, nearest rank); a robot that stops within the goal tolerance (0.1 m) can come in slightly under 1. {} runs in {:.0} s.\n",
            self.worlds.len(),
            super::trim_num(BUDGET_FACTOR),
            MAX_BUDGET,
            self.runs.len(),
            self.seconds
        );
        o.push_str("### Success rate, and path ÷ shortest (median / p95), noise-free\n\n");
        o.push_str("| class | worlds |");
        for a in ALGORITHMS {
            let _ = write!(o, " {} |", algorithm_title(a));
        }
        o.push_str("\n|---|---:|");
        for _ in ALGORITHMS {
            o.push_str("---|");
        }
        o.push('\n');
        let mut classes: Vec<Option<&str>> = self.classes().into_iter().map(Some).collect();
        classes.push(None);
        for class in &classes {
            let n = self
                .worlds
                .iter()
                .filter(|w| w.shortest.is_some() && class.is_none_or(|c| w.spec.class == c))
                .count();
            let name = class.map_or("**all**".to_string(), str::to_string);
            let _ = write!(o, "| {name} | {n} |");
            for a in ALGORITHMS {
                let s = self.stats(*class, a.name(), 0);
                let _ = write!(
                    o,
                    " {} ({} / {}) |",
                    pct(s.success),
                    ratio(s.median_ratio),
                    ratio(s.p95_ratio)
                );
            }
            o.push('\n');
        }
        self.hands_markdown(&mut o);
        self.map_markdown(&mut o);
        o.push_str("\n### Contacts (runs with any / steps clipped), noise-free\n\n");
        o.push_str("| algorithm | runs | runs with contacts | contacts |\n|---|---:|---:|---:|\n");
        for a in ALGORITHMS {
            let s = self.stats(None, a.name(), 0);
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} |",
                algorithm_title(a),
                s.runs,
                s.runs_with_contacts,
                s.contacts
            );
        }
        if self.noise.len() > 1 {
            let noisy_worlds: usize = {
                let mut w: Vec<usize> = self
                    .runs
                    .iter()
                    .filter(|r| r.noise > 0)
                    .map(|r| r.world)
                    .collect();
                w.dedup();
                w.len()
            };
            let _ = writeln!(
                o,
                "\n### Under sensing noise ({noisy_worlds} worlds per level, one seed each)\n\nSuccess rate, path ÷ shortest median, and runs with contacts / contacts, per noise level (bearing σ, range σ, dropout probability). At the noisy levels Bug2 localises by odometry, as the paper's Bug2 does: dead reckoning with a heading random walk of {} × the bearing σ per √m and a step-length random walk of {} × the range σ per √m (`munav::control::bug2::odometry_for_sensing`); the other bugs keep the true pose.\n",
                crate::control::bug2::ODOMETRY_HEADING_PER_BEARING,
                crate::control::bug2::ODOMETRY_DISTANCE_PER_RANGE
            );
            o.push_str("| noise |");
            for a in ALGORITHMS {
                let _ = write!(o, " {} |", algorithm_title(a));
            }
            o.push_str("\n|---|");
            for _ in ALGORITHMS {
                o.push_str("---|");
            }
            o.push('\n');
            for (k, level) in self.noise.iter().enumerate() {
                let _ = write!(o, "| {} |", level.label());
                for a in ALGORITHMS {
                    // The same worlds at every level.
                    let s = stats(self.select(None, a.name(), k).filter(|r| {
                        k > 0 || self.runs.iter().any(|q| q.noise > 0 && q.world == r.world)
                    }));
                    let _ = write!(
                        o,
                        " {} ({}; {} / {}) |",
                        pct(s.success),
                        ratio(s.median_ratio),
                        s.runs_with_contacts,
                        s.contacts
                    );
                }
                o.push('\n');
            }
        }
        o.push('\n');
        for (file, caption) in figures {
            let _ = writeln!(o, "![{caption}]({file})\n");
        }
        // Failures of the default µNav, and unsolved worlds.
        let failures: Vec<String> = self
            .select(None, Algorithm::MuNav.name(), 0)
            .filter(|r| !r.reached)
            .filter_map(|r| {
                let w = self.worlds.get(r.world)?;
                Some(format!(
                    "`{}` ({}, {} steps)",
                    w.spec.label(),
                    r.status,
                    r.steps
                ))
            })
            .collect();
        let clean_runs = self.select(None, Algorithm::MuNav.name(), 0).count();
        if clean_runs == 0 {
            // Not run (a `Selection` without level 0 or without µNav).
        } else if failures.is_empty() {
            o.push_str("µNav (default) reached the goal on every solved world, noise-free.\n\n");
        } else {
            let shown: Vec<&String> = failures.iter().take(30).collect();
            let _ = writeln!(
                o,
                "µNav (default) failed on {} solved worlds, noise-free{}: {}.\n",
                failures.len(),
                if failures.len() > shown.len() {
                    " (the first 30)"
                } else {
                    ""
                },
                shown
                    .iter()
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        // The same at the noisiest level (the bounds).
        let last = self.noise.len().saturating_sub(1);
        if last > 0 {
            let noisy: Vec<String> = self
                .select(None, Algorithm::MuNav.name(), last)
                .filter(|r| !r.reached || r.contacts > 0)
                .filter_map(|r| {
                    let w = self.worlds.get(r.world)?;
                    Some(format!(
                        "`{}` ({}, {} steps, {} contacts)",
                        w.spec.label(),
                        r.status,
                        r.steps,
                        r.contacts
                    ))
                })
                .collect();
            if !noisy.is_empty() {
                let _ = writeln!(
                    o,
                    "µNav (default) failed or touched at noise {} on {} worlds: {}.\n",
                    self.noise.get(last).map_or(String::new(), NoiseSpec::label),
                    noisy.len(),
                    noisy.join(", ")
                );
            }
        }
        let unsolved: Vec<String> = self
            .worlds
            .iter()
            .filter(|w| w.shortest.is_none())
            .map(|w| match &w.error {
                Some(e) => format!("`{}` ({e})", w.spec.label()),
                None => format!("`{}`", w.spec.label()),
            })
            .collect();
        if !unsolved.is_empty() {
            let _ = writeln!(
                o,
                "No shortest path found (left out): {}.\n",
                unsolved.join(", ")
            );
        }
        o
    }
}

/// One chart (760 × 340 px) with a line per algorithm of [`ALGORITHMS`]
/// in its colour: `ys(a)` gives algorithm `a`'s values at `xs`.
fn algorithm_figure(
    title: &str,
    x_label: &str,
    y_label: &str,
    xs: &[f64],
    ys: impl Fn(Algorithm) -> Vec<f64>,
) -> String {
    let series: Vec<(Algorithm, Vec<f64>)> = ALGORITHMS.iter().map(|&a| (a, ys(a))).collect();
    let chart = Chart {
        title,
        x_label,
        y_label,
        x: xs,
        series: series
            .iter()
            .map(|(a, ys)| (algorithm_title(*a), ys.as_slice(), algorithm_colour(*a), ""))
            .collect(),
    };
    charts_figure(&[chart], 760.0, 340.0)
}

fn pct(v: f64) -> String {
    if v.is_finite() {
        format!("{:.1} %", 100.0 * v)
    } else {
        "–".to_string()
    }
}

fn ratio(v: Option<f64>) -> String {
    v.map_or_else(|| "–".to_string(), |x| format!("{x:.2}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(reached: bool, ratio: Option<f64>, contacts: u64) -> Run {
        Run {
            world: 0,
            algorithm: "munav",
            noise: 0,
            status: if reached { "reached" } else { "timeout" }.to_string(),
            reached,
            steps: 10,
            path_length: 1.0,
            contacts,
            ratio,
        }
    }

    #[test]
    fn hands_are_combined_per_world_over_the_worlds_both_reached() {
        let world = |class: &'static str| WorldRecord {
            spec: spec(class, "maze", &[]),
            shortest: Some(1.0),
            budget: 100,
            error: None,
            explorer: None,
        };
        let on = |w: usize, a: Algorithm, ratio: Option<f64>| Run {
            world: w,
            algorithm: a.name(),
            ..run(ratio.is_some(), ratio, 0)
        };
        let (l, r) = (Algorithm::WallLeft, Algorithm::WallRight);
        let b = Benchmark {
            worlds: vec![
                world("maze, perfect"),
                world("maze, perfect"),
                world("maze, loops"),
            ],
            noise: vec![NoiseSpec {
                bearing_deg: 0.0,
                range: 0.0,
                dropout: 0.0,
            }],
            runs: vec![
                on(0, l, Some(2.0)),
                on(0, r, Some(6.0)),
                on(1, l, Some(9.0)),
                on(1, r, Some(1.0)),
                // Not reached by the right hand: left out of both.
                on(2, l, Some(3.0)),
                on(2, r, None),
            ],
            seconds: 0.0,
        };
        let mean: fn(f64, f64) -> f64 = |a, b| 0.5 * (a + b);
        // Means 4 and 5; better hands 2 and 1.
        assert_eq!(b.paired_hands(None, l, r, mean), (2, Some(4.0), Some(5.0)));
        assert_eq!(
            b.paired_hands(None, l, r, f64::min),
            (2, Some(1.0), Some(2.0))
        );
        assert_eq!(
            b.paired_hands(Some("maze, loops"), l, r, mean),
            (0, None, None)
        );
    }

    #[test]
    fn what_a_map_buys_by_hand() {
        let explored = |ratio: Option<f64>| ExplorerRecord {
            status: if ratio.is_some() {
                "reached"
            } else {
                "unreachable"
            },
            length: 2.0,
            grid_shortest: Some(1.0),
            ratio,
            ratio_shortest: ratio.map(|r| 1.1 * r),
            spacing: 0.05,
            moves: 40,
            repairs: 3,
        };
        let world =
            |class: &'static str, family: &'static str, e: Option<ExplorerRecord>| WorldRecord {
                spec: spec(class, family, &[]),
                shortest: Some(1.0),
                budget: 100,
                error: None,
                explorer: e,
            };
        let on = |w: usize, a: Algorithm, ratio: Option<f64>| Run {
            world: w,
            algorithm: a.name(),
            ..run(ratio.is_some(), ratio, 0)
        };
        let b = Benchmark {
            worlds: vec![
                world("maze, perfect", "maze", Some(explored(Some(2.0)))),
                world("maze, perfect", "maze", Some(explored(Some(4.0)))),
                world("blocks", "blocks", Some(explored(None))),
            ],
            noise: vec![NoiseSpec {
                bearing_deg: 0.0,
                range: 0.0,
                dropout: 0.0,
            }],
            runs: vec![
                on(0, Algorithm::MuNav, Some(5.0)),
                on(1, Algorithm::MuNav, Some(7.0)),
                on(2, Algorithm::MuNav, Some(1.5)),
                // Bug2 left: lower median, but fails a world; Bug1 reaches
                // both and is the best baseline of the mazes.
                on(0, Algorithm::Bug2Left, Some(1.0)),
                on(1, Algorithm::Bug2Left, None),
                on(0, Algorithm::Bug1, Some(8.0)),
                on(1, Algorithm::Bug1, Some(10.0)),
                on(2, Algorithm::Bug2Left, Some(1.2)),
            ],
            seconds: 0.0,
        };
        let mut o = String::new();
        b.map_markdown(&mut o);
        assert!(o.contains("### What a map buys"), "{o}");
        assert!(o.contains("µNav cannot do this by design"), "{o}");
        assert!(
            o.contains("reached the goal on 2 of the 3 solved worlds"),
            "{o}"
        );
        assert!(
            o.contains("| maze, perfect | 2 | 3.00 / 4.00 | 3.30 / 4.40 | 6.00 / 7.00 (100.0 %) | Bug1: 9.00 / 10.00 (100.0 %) |"),
            "{o}"
        );
        assert!(
            o.contains("| blocks | 1 (1 not reached) | – / – | – / – | 1.50 / 1.50 (100.0 %) | Bug2 left: 1.20 / 1.20 (100.0 %) |"),
            "{o}"
        );
        assert!(o.contains("| **all mazes** | 2 | 3.00 / 4.00 |"), "{o}");
        assert!(
            o.contains("| **all** | 3 (1 not reached) | 3.00 / 4.00 |"),
            "{o}"
        );
        // Without the yardstick, no section.
        let mut none = String::new();
        Benchmark {
            worlds: vec![world("blocks", "blocks", None)],
            ..b
        }
        .map_markdown(&mut none);
        assert!(none.is_empty());
    }

    #[test]
    fn nearest_rank_by_hand() {
        let v: Vec<f64> = (1..=20).map(f64::from).collect();
        // 95 % of 20 = 19: the 19th smallest.
        assert_eq!(nearest_rank(&v, 0.95), Some(19.0));
        assert_eq!(nearest_rank(&v, 0.5), Some(10.0));
        assert_eq!(nearest_rank(&[3.0], 0.95), Some(3.0));
        assert_eq!(nearest_rank(&[2.0, 1.0, 3.0], 0.95), Some(3.0));
        assert_eq!(nearest_rank(&[], 0.5), None);
    }

    #[test]
    fn stats_by_hand() {
        let runs = [
            run(true, Some(1.0), 0),
            run(true, Some(3.0), 2),
            run(false, None, 0),
            run(true, Some(2.0), 0),
            run(false, None, 5),
        ];
        let s = stats(&runs);
        assert_eq!(s.runs, 5);
        assert_eq!(s.reached, 3);
        assert!((s.success - 0.6).abs() < 1e-12);
        assert_eq!(s.median_ratio, Some(2.0));
        assert_eq!(s.p95_ratio, Some(3.0));
        assert_eq!(s.contacts, 7);
        assert_eq!(s.runs_with_contacts, 2);
        let none = stats(&[]);
        assert!(none.success.is_nan() && none.median_ratio.is_none());
    }

    #[test]
    fn budget_is_fifty_shortest_lengths_in_steps() {
        let s = Scenario::new([0.0, 0.0], [1.0, 0.0]);
        // 50 × 10 m at 0.5 m/s × 0.05 s = 0.025 m per step.
        assert_eq!(budget(10.0, &s), 20_000);
        assert_eq!(budget(1e9, &s), MAX_BUDGET);
        assert_eq!(budget(f64::NAN, &s), 0);
    }

    #[test]
    fn at_least_300_worlds_every_class_and_valid_parameters() {
        let w = worlds(Mode::Full);
        assert!(w.len() >= 300, "{}", w.len());
        let mazes = w.iter().filter(|x| x.family == "maze").count();
        assert!(mazes >= 100);
        for family in crate::scenario::presets::NAMES {
            assert!(w.iter().any(|x| x.family == family), "{family}");
        }
        // A sample of them builds (all of them would take a minute in a
        // debug build; the harness reports any that does not).
        for x in w.iter().step_by(25) {
            assert!(
                crate::scenario::presets::generate(x.family, &x.params).is_ok(),
                "{}",
                x.label()
            );
        }
        let q = worlds(Mode::Quick);
        assert_eq!(q.len(), 20);
    }

    #[test]
    fn large_mazes_come_last_and_leave_the_other_worlds_alone() {
        let w = worlds(Mode::Full);
        let n = LARGE_MAZES as usize;
        let (rest, large) = w.split_at(w.len() - n);
        assert!(rest.iter().all(|x| x.class != "maze, large"));
        let param = |x: &WorldSpec, k: &str| {
            x.params
                .iter()
                .find(|(name, _)| name == k)
                .map(|(_, v)| *v)
                .unwrap_or(f64::NAN)
        };
        for x in large {
            assert_eq!((x.class, x.family), ("maze, large", "maze"));
            for k in ["cols", "rows"] {
                assert!((24.0..=40.0).contains(&param(x, k)), "{}", x.label());
            }
            let corridor = param(x, "cell") - param(x, "thickness");
            assert!((1.2..=2.51).contains(&corridor), "{}", x.label());
        }
        // Half perfect, half with loops.
        assert_eq!(
            large.iter().filter(|x| param(x, "braid") > 0.0).count(),
            n / 2
        );
        // The small mazes are the draw they were before the large ones
        // came: the first and the last of the published list.
        assert_eq!(
            rest[0].label(),
            "maze cols=7 rows=4 cell=4.2 thickness=0.43 placement=0 braid=0 rooms=0 method=0 seed=0"
        );
        assert_eq!(
            rest[149].label(),
            "maze cols=11 rows=6 cell=2.17 thickness=0.41 placement=1 braid=0.24 rooms=0 method=1 seed=149"
        );
        let small = rest.iter().filter(|x| x.family == "maze").count();
        assert_eq!(small, 150);
    }
}
