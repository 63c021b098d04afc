//! Success and path length of one algorithm over a set of large worlds,
//! for measuring a change to µNav's maze behaviour beyond the success
//! benchmark (module docs of `control::munav`, "Large mazes: the kept
//! side's negative laps"): per class, the runs that reached, the median
//! and 95th percentile (nearest rank) of path ÷ shortest and of steps over
//! them.
//!
//!     cargo build --release --example maze_sweep
//!     target/release/examples/maze_sweep SET NOISE ALGORITHM [OUT.tsv]
//!
//! `NOISE` is an index into the success benchmark's noise levels (0 =
//! noise-free, 3 = 10°, 0.03 m, 0.1). Each run gets the benchmark's budget
//! (50 × the shortest length at full speed, at most `CAP` steps: the
//! environment variable, default 2 000 000). `OUT.tsv` gets one line per
//! run: index, class, world, status, reached, steps, path ÷ shortest,
//! shortest (m). The sets (`SET`):
//! - `success:S`: the success benchmark's worlds of world seed `S`, with
//!   its scenario seeds (noisy levels on every third world, as there);
//!   `mazes:S` only its mazes, `large:S` only its large ones (every one at
//!   every level);
//! - `set16`: 16 `maze` presets of 24–40 cells a side drawn as the
//!   benchmark's large mazes but from their own stream (ChaCha8 seed
//!   7000; preset seeds 700–715; even ones perfect);
//! - `grid:S:N:LO:HI`: `N` grid mazes of `LO`–`HI` rooms a side (corridors
//!   two cells, walls one cell, cells of 0.6–1.2 m, depth-first carved;
//!   odd ones braided 5–30 %), start in the left tenth, goal in the right
//!   tenth, as a `grid` obstacle (the maps importers' form);
//! - `rgrid`: 36 random grid maps (96² and 128² cells of 1 m, 20, 25 and
//!   30 % blocked, xorshift64 seeds 1–6, as `tests/munav_variants.rs`;
//!   `rgrid:LO:HI` with seeds LO–HI),
//!   from near the top-left corner to near the bottom-right one;
//! - `spirals`: 72 `spirals` presets (n 1–6, inside 0–2, angle 0, 45, 135,
//!   −135).

use std::io::Write as _;

use munav::Algorithm;
use munav::analysis::experiments::Mode;
use munav::analysis::experiments::success::{
    MazeDraw, WorldSpec, run_until_stalled, worlds_seeded,
};
use munav::scenario::Scenario;
use munav::scenario::import::{GridMap, budget_at_most};
use munav::world::occupancy::Occupancy;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

type Error = Box<dyn std::error::Error + Send + Sync>;

fn params(list: &[(&str, f64)]) -> Vec<(String, f64)> {
    list.iter().map(|&(k, v)| (k.to_string(), v)).collect()
}

/// `set16`: drawn as the success benchmark draws its large mazes.
fn set16() -> Vec<WorldSpec> {
    let mut out = Vec::new();
    MazeDraw {
        count: 16,
        cells: 24..=40,
        corridor: 1.21..=2.5,
        classes: ["set16, perfect", "set16, loops"],
        first_seed: 700.0,
    }
    .draw(&mut ChaCha8Rng::seed_from_u64(7000), 0.0, &mut out);
    out
}

/// A grid maze of `n × m` rooms (see the module docs), seeded by `seed`.
fn grid_maze(n: usize, m: usize, braid: f64, res: f64, seed: u64) -> Result<Scenario, Error> {
    const C: usize = 2;
    let (w, h) = (n * (C + 1) + 1, m * (C + 1) + 1);
    let mut occ = Occupancy::new(w, h)?;
    for x in 0..w {
        for y in 0..h {
            occ.set(x, y, true);
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let open_room = |occ: &mut Occupancy, i: usize, j: usize| {
        for dx in 0..C {
            for dy in 0..C {
                occ.set(1 + i * (C + 1) + dx, 1 + j * (C + 1) + dy, false);
            }
        }
    };
    // The wall between room (i, j) and (i + 1, j) (`east`) or (i, j + 1).
    let open_wall = |occ: &mut Occupancy, i: usize, j: usize, east: bool| {
        for k in 0..C {
            if east {
                occ.set((i + 1) * (C + 1), 1 + j * (C + 1) + k, false);
            } else {
                occ.set(1 + i * (C + 1) + k, (j + 1) * (C + 1), false);
            }
        }
    };
    let mut seen = vec![false; n * m];
    let mut opened = std::collections::HashSet::new();
    let mut stack = vec![(0_usize, 0_usize)];
    seen[0] = true;
    open_room(&mut occ, 0, 0);
    while let Some(&(i, j)) = stack.last() {
        let mut next = Vec::new();
        if i + 1 < n && !seen[j * n + i + 1] {
            next.push((i + 1, j));
        }
        if i > 0 && !seen[j * n + i - 1] {
            next.push((i - 1, j));
        }
        if j + 1 < m && !seen[(j + 1) * n + i] {
            next.push((i, j + 1));
        }
        if j > 0 && !seen[(j - 1) * n + i] {
            next.push((i, j - 1));
        }
        next.shuffle(&mut rng);
        let Some(&(a, b)) = next.first() else {
            stack.pop();
            continue;
        };
        seen[b * n + a] = true;
        open_room(&mut occ, a, b);
        let wall = if a == i {
            (i, j.min(b), false)
        } else {
            (i.min(a), j, true)
        };
        open_wall(&mut occ, wall.0, wall.1, wall.2);
        opened.insert(wall);
        stack.push((a, b));
    }
    for i in (0..n).filter(|_| braid > 0.0) {
        for j in 0..m {
            for east in [true, false] {
                let inner = if east { i + 1 < n } else { j + 1 < m };
                if inner && !opened.contains(&(i, j, east)) && rng.random::<f64>() < braid {
                    open_wall(&mut occ, i, j, east);
                }
            }
        }
    }
    let map = GridMap {
        occupancy: occ,
        resolution: res,
        origin: [0.0, 0.0],
    };
    let tenth = (n / 10).max(1);
    let start = (rng.random_range(0..tenth), rng.random_range(0..m));
    let goal = (n - 1 - rng.random_range(0..tenth), rng.random_range(0..m));
    // (column, row from the top) of a room's lower-left cell.
    let cell = |(i, j): (usize, usize)| (1 + i * (C + 1), h - 2 - j * (C + 1));
    Ok(map.scenario(cell(start), cell(goal))?)
}

/// A random grid map (see the module docs).
fn random_grid(width: usize, per_mille: u64, seed: u64) -> Result<Scenario, Error> {
    let mut x = seed;
    let mut occ = Occupancy::new(width, width)?;
    for r in 0..width {
        for c in 0..width {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            occ.set(c, width - 1 - r, x % 1000 < per_mille);
        }
    }
    let map = GridMap {
        occupancy: occ,
        resolution: 1.0,
        origin: [0.0, 0.0],
    };
    // A free cell with its four neighbours free, nearest to (c0, r0).
    let free = |c: usize, r: usize| {
        !map.blocked(c, r)
            && !map.blocked(c + 1, r)
            && !map.blocked(c - 1, r)
            && !map.blocked(c, r + 1)
            && !map.blocked(c, r - 1)
    };
    let find = |c0: usize, r0: usize| -> Result<(usize, usize), Error> {
        for d in 0..width {
            for c in c0.saturating_sub(d).max(1)..=(c0 + d).min(width - 2) {
                for r in r0.saturating_sub(d).max(1)..=(r0 + d).min(width - 2) {
                    if free(c, r) {
                        return Ok((c, r));
                    }
                }
            }
        }
        Err("no free cell".into())
    };
    Ok(map.scenario(find(4, width - 5)?, find(width - 8, 2)?)?)
}

fn build(spec: &WorldSpec) -> Result<Scenario, Error> {
    let p = |k: &str| {
        spec.params
            .iter()
            .find(|(n, _)| n == k)
            .map(|&(_, v)| v)
            .ok_or_else(|| Error::from(format!("no parameter {k}")))
    };
    match spec.family {
        "grid" => {
            let seed = p("seed")? as u64;
            let (lo, hi) = (p("lo")? as usize, p("hi")? as usize);
            let mut rng = ChaCha8Rng::seed_from_u64(seed + 77);
            let n = rng.random_range(lo..=hi);
            let m = rng.random_range(lo..=hi);
            let res = rng.random_range(0.6..=1.2);
            let braid = if seed % 2 == 1 {
                rng.random_range(0.05..=0.3)
            } else {
                0.0
            };
            grid_maze(n, m, braid, res, seed)
        }
        "rgrid" => random_grid(
            p("width")? as usize,
            p("per_mille")? as u64,
            p("seed")? as u64,
        ),
        family => Ok(munav::scenario::presets::generate(family, &spec.params)?),
    }
}

/// The nearest-rank `q` quantile.
fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    let Some(last) = v.len().checked_sub(1) else {
        return f64::NAN;
    };
    let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
    v[(rank - 1).min(last)]
}

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "maze_sweep SET NOISE ALGORITHM [OUT.tsv] (see the source's docs)";
    let (Some(set), Some(noise), Some(algorithm)) = (args.get(1), args.get(2), args.get(3)) else {
        return Err(usage.into());
    };
    let noise: usize = noise.parse()?;
    let algorithm = Algorithm::from_name(algorithm).ok_or("unknown algorithm")?;
    let cap: u64 = match std::env::var("CAP") {
        Ok(v) => v.parse()?,
        Err(_) => 2_000_000,
    };
    let parts: Vec<&str> = set.split(':').collect();
    let arg = |i: usize| -> Result<u64, Error> { Ok(parts.get(i).ok_or(usage)?.parse()?) };
    let mut world_seed = 0;
    let worlds: Vec<WorldSpec> = match parts[0] {
        "success" | "mazes" | "large" => {
            world_seed = arg(1)?;
            worlds_seeded(Mode::Full, world_seed)
        }
        "set16" => set16(),
        "grid" => {
            let (seed, count, lo, hi) = (arg(1)?, arg(2)?, arg(3)?, arg(4)?);
            (0..count)
                .map(|k| WorldSpec {
                    class: if k % 2 == 1 {
                        "grid, loops"
                    } else {
                        "grid, perfect"
                    },
                    family: "grid",
                    params: params(&[
                        ("seed", (seed * 1000 + k) as f64),
                        ("lo", lo as f64),
                        ("hi", hi as f64),
                    ]),
                })
                .collect()
        }
        "rgrid" => {
            // `rgrid` is xorshift64 seeds 1–6; `rgrid:LO:HI` seeds LO–HI.
            let seeds = if parts.len() > 1 {
                arg(1)?..=arg(2)?
            } else {
                1..=6
            };
            let mut v = Vec::new();
            for width in [96.0, 128.0] {
                for per_mille in [200.0, 250.0, 300.0] {
                    for seed in seeds.clone() {
                        v.push(WorldSpec {
                            class: "rgrid",
                            family: "rgrid",
                            params: params(&[
                                ("width", width),
                                ("per_mille", per_mille),
                                ("seed", seed as f64),
                            ]),
                        });
                    }
                }
            }
            v
        }
        "spirals" => {
            let mut v = Vec::new();
            for n in 1..=6 {
                for inside in 0..=2 {
                    for angle in [0.0, 45.0, 135.0, -135.0] {
                        v.push(WorldSpec {
                            class: "spirals",
                            family: "spirals",
                            params: params(&[
                                ("n", f64::from(n)),
                                ("inside", f64::from(inside)),
                                ("angle", angle),
                            ]),
                        });
                    }
                }
            }
            v
        }
        _ => return Err(usage.into()),
    };
    let levels = [
        (0.0, 0.0, 0.0),
        (2.0, 0.01, 0.02),
        (5.0, 0.02, 0.05),
        (10.0, 0.03, 0.1),
    ];
    let &(bearing_deg, range, dropout) = levels.get(noise).ok_or("NOISE: 0–3")?;
    let jobs: Vec<usize> = (0..worlds.len())
        .filter(|&w| match parts[0] {
            "success" => noise == 0 || w % 3 == 0,
            "mazes" => worlds[w].family == "maze",
            "large" => worlds[w].class == "maze, large",
            _ => true,
        })
        .collect();
    type Row = (usize, String, bool, u64, f64, f64);
    let rows: Vec<Row> = jobs
        .par_iter()
        .map(|&w| -> Result<Row, Error> {
            let mut s = build(&worlds[w])?;
            let Some(shortest) = munav::analysis::shortest::for_scenario(&s).map(|p| p.length)
            else {
                return Ok((w, "unsolved".into(), false, 0, 0.0, f64::NAN));
            };
            s.max_steps = budget_at_most(shortest, &s, cap);
            s.sensor.bearing_noise = f64::to_radians(bearing_deg);
            s.sensor.range_noise = range;
            s.sensor.dropout = dropout;
            s.seed = 1 + w as u64 + (world_seed << 20);
            let mut sim = munav::sim::Simulation::new(&s, algorithm)?;
            sim.set_recording(false);
            let (o, stalled) = run_until_stalled(&mut sim);
            let status = if stalled {
                "stalled".to_string()
            } else {
                o.status.to_string()
            };
            Ok((w, status, o.reached, o.steps, o.path_length, shortest))
        })
        .collect::<Result<_, _>>()?;
    if let Some(path) = args.get(4) {
        let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
        for (w, status, reached, steps, length, shortest) in &rows {
            writeln!(
                f,
                "{w}\t{}\t{}\t{status}\t{reached}\t{steps}\t{:.3}\t{shortest:.3}",
                worlds[*w].class,
                worlds[*w].label(),
                length / shortest
            )?;
        }
    }
    let mut classes: Vec<&str> = Vec::new();
    for r in &rows {
        if !classes.contains(&worlds[r.0].class) {
            classes.push(worlds[r.0].class);
        }
    }
    for class in classes {
        let runs: Vec<&Row> = rows
            .iter()
            .filter(|r| worlds[r.0].class == class && r.1 != "unsolved")
            .collect();
        let reached: Vec<&&Row> = runs.iter().filter(|r| r.2).collect();
        let mut ratios: Vec<f64> = reached.iter().map(|r| r.4 / r.5).collect();
        let mut steps: Vec<f64> = reached.iter().map(|r| r.3 as f64).collect();
        println!(
            "{class:16} {}/{}  path ÷ shortest {:.2} / {:.2}  steps {:.0} / {:.0}",
            reached.len(),
            runs.len(),
            quantile(&mut ratios, 0.5),
            quantile(&mut ratios, 0.95),
            quantile(&mut steps, 0.5),
            quantile(&mut steps, 0.95),
        );
    }
    Ok(())
}
