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
//! shortest (m); with the environment variable `DUMP` (a directory), each
//! run's scenario is written there as `W.json` (for `munav run --trace`).
//! `examples/maze_compare.rs` compares two builds' `OUT.tsv` run for run.
//! With the environment variable `OFF` (comma-separated names of
//! `munav.extensions` flags, e.g. `OFF=brief_releases`), every run has
//! those flags off (the scenario's `munav.extensions`, read back through
//! `Scenario::from_json`, which refuses an unknown name): one build
//! measures a flag against the default.
//! The sets (`SET`):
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
//! - `mai:S:N`: `N` MovingAI-style maps (1 m cells; `room`, `random` and
//!   `maze` in turn, 40–120 cells a side; `movingai_map`), written as
//!   `.map` text and read back by the importer, two problems each: the
//!   importer's default pair (what `munav import` runs) and a random
//!   `.scen`-style pair (a clear start, a clear goal from the farther half
//!   of its free region);
//! - `ros:S:N`: `N` ROS-style office floors (`map_server` PGM + YAML at
//!   0.05–0.1 m a pixel, SLAM speckle and ragged walls, unknown outside;
//!   `ros_map`), read back by the importer, the same two problems each;
//!   a generated map without a clear pair, and a default pair on one cell,
//!   count as `unsolved`; with the environment variable `SPECKLE` (a
//!   fraction, e.g. `SPECKLE=0`), every floor has that rate of speckles
//!   (each a free pixel made occupied) instead of its own draw of 0–0.2 %,
//!   the rest of the floor unchanged;
//! - `open:S:N`: `N` open MovingAI-style maps (`city`, `clutter` and
//!   `walls` in turn: streets between blocks, scattered clutter, long thin
//!   walls with one-cell gaps; `open_map`), the same two problems each;
//! - `caves:S:N`: `N` cave maps (a game map's irregular walls, grown by a
//!   cellular automaton; `cave_map`), the same two problems each;
//! - `spirals`: 72 `spirals` presets (n 1–6, inside 0–2, angle 0, 45, 135,
//!   −135).

use std::io::Write as _;

use munav::Algorithm;
use munav::analysis::experiments::Mode;
use munav::analysis::experiments::success::{
    MazeDraw, WorldSpec, run_until_stalled, worlds_seeded,
};
use munav::scenario::Scenario;
use munav::scenario::import::image::{Picture, write_pgm};
use munav::scenario::import::ros::write_yaml;
use munav::scenario::import::{GridMap, Kind, Options, Pair, budget_at_most};
use munav::world::occupancy::Occupancy;
use rand::seq::{IndexedRandom, SliceRandom};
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

/// A random free cell of `occ` (column, row from the bottom) whose
/// `(2k + 1)²` block is free, from `tries` draws.
fn clear_cell(occ: &Occupancy, k: usize, rng: &mut ChaCha8Rng) -> Option<(usize, usize)> {
    let (w, h) = (occ.width(), occ.height());
    if w <= 2 * k + 1 || h <= 2 * k + 1 {
        return None;
    }
    (0..4000).find_map(|_| {
        let (c, r) = (rng.random_range(k..w - k), rng.random_range(k..h - k));
        let free = (c - k..=c + k).all(|x| (r - k..=r + k).all(|y| !occ.get(x, y)));
        free.then_some((c, r))
    })
}

/// The free cells 4-connected to `from` (row from the bottom), as a
/// breadth-first walk's order.
fn reachable(occ: &Occupancy, from: (usize, usize)) -> Vec<(usize, usize)> {
    let (w, h) = (occ.width(), occ.height());
    let mut seen = vec![false; w * h];
    let mut order = vec![from];
    seen[from.1 * w + from.0] = true;
    let mut k = 0;
    while let Some(&(c, r)) = order.get(k) {
        k += 1;
        let next = [
            (c > 0).then(|| (c - 1, r)),
            (c + 1 < w).then(|| (c + 1, r)),
            (r > 0).then(|| (c, r - 1)),
            (r + 1 < h).then(|| (c, r + 1)),
        ];
        for (x, y) in next.into_iter().flatten() {
            if !occ.get(x, y) && !seen[y * w + x] {
                seen[y * w + x] = true;
                order.push((x, y));
            }
        }
    }
    order
}

/// The scenario of `map` for pair kind `pair`: 0 the importers' default
/// pair ([`GridMap::roomy_pair`], what `munav import` runs), 1 a random
/// clear start and a clear goal from the farther half of its free region
/// (a `.scen`-style problem).
fn map_scenario(map: &GridMap, pair: u64, rng: &mut ChaCha8Rng) -> Result<Scenario, Error> {
    if pair == 0 {
        return Ok(map.scenario_for(Pair::Default)?);
    }
    // A (2k + 1)² free block: the centre more than 0.3 m from a wall.
    let k = (0.3 / map.resolution - 0.5).ceil().max(0.0) as usize;
    let h = map.height();
    for _ in 0..20 {
        let start = clear_cell(&map.occupancy, k, rng).ok_or("no clear cell")?;
        let region = reachable(&map.occupancy, start);
        let far = &region[region.len() / 2..];
        for _ in 0..200 {
            let (c, r) = far[rng.random_range(0..far.len())];
            let clear = c >= k
                && r >= k
                && (c - k..=c + k).all(|x| (r - k..=r + k).all(|y| !map.occupancy.get(x, y)));
            if clear {
                let s = map.scenario((start.0, h - 1 - start.1), (c, h - 1 - r))?;
                s.validate()?;
                return Ok(s);
            }
        }
    }
    Err("no clear pair".into())
}

/// `mai`: a MovingAI-style map (1 m cells), written as a `.map` file and
/// read back by the importer: `room` (rooms of 6–16 cells, one-cell walls,
/// doors of 1–3 cells on a spanning tree of the rooms and on 40 % of the
/// other walls), `random` (10–35 % of cells blocked) or `maze` (corridors
/// and walls of 1–4 cells, 5–25 % of walls braided on odd seeds), 40–120
/// cells a side.
fn movingai_map(seed: u64) -> Result<(GridMap, ChaCha8Rng), Error> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6d61_6931);
    let kind = seed % 3;
    let (w, h) = (rng.random_range(40..=120), rng.random_range(40..=120));
    let mut occ = Occupancy::new(w, h)?;
    match kind {
        0 => {
            let size = rng.random_range(6..=16);
            let (nx, ny) = ((w - 1) / (size + 1), (h - 1) / (size + 1));
            let (w, h) = (nx * (size + 1) + 1, ny * (size + 1) + 1);
            occ = Occupancy::new(w, h)?;
            for x in 0..w {
                for y in 0..h {
                    occ.set(x, y, x % (size + 1) == 0 || y % (size + 1) == 0);
                }
            }
            // Walls (i, j, east) on a depth-first spanning tree, and others.
            let mut tree = std::collections::HashSet::new();
            let mut seen = vec![false; nx * ny];
            let mut stack = vec![(0_usize, 0_usize)];
            seen[0] = true;
            while let Some(&(i, j)) = stack.last() {
                let mut next = Vec::new();
                if i + 1 < nx && !seen[j * nx + i + 1] {
                    next.push((i + 1, j));
                }
                if i > 0 && !seen[j * nx + i - 1] {
                    next.push((i - 1, j));
                }
                if j + 1 < ny && !seen[(j + 1) * nx + i] {
                    next.push((i, j + 1));
                }
                if j > 0 && !seen[(j - 1) * nx + i] {
                    next.push((i, j - 1));
                }
                let Some(&(a, b)) = next.choose(&mut rng) else {
                    stack.pop();
                    continue;
                };
                seen[b * nx + a] = true;
                tree.insert(if a == i {
                    (i, j.min(b), false)
                } else {
                    (i.min(a), j, true)
                });
                stack.push((a, b));
            }
            for i in 0..nx {
                for j in 0..ny {
                    for east in [true, false] {
                        let inner = if east { i + 1 < nx } else { j + 1 < ny };
                        if !inner || !(tree.contains(&(i, j, east)) || rng.random::<f64>() < 0.4) {
                            continue;
                        }
                        let door = rng.random_range(1..=3_usize.min(size));
                        let at = rng.random_range(0..=size - door);
                        for d in 0..door {
                            let along = j * (size + 1) + 1 + at + d;
                            let across = i * (size + 1) + 1 + at + d;
                            if east {
                                occ.set((i + 1) * (size + 1), along, false);
                            } else {
                                occ.set(across, (j + 1) * (size + 1), false);
                            }
                        }
                    }
                }
            }
        }
        1 => {
            let p = rng.random_range(0.10..=0.35);
            for x in 0..w {
                for y in 0..h {
                    occ.set(x, y, rng.random::<f64>() < p);
                }
            }
        }
        _ => {
            let c = rng.random_range(1..=4_usize);
            let braid = if seed % 2 == 1 {
                rng.random_range(0.05..=0.25)
            } else {
                0.0
            };
            let (n, m) = ((w - c) / (2 * c), (h - c) / (2 * c));
            let s = grid_maze_cells(n, m, c, braid, &mut rng)?;
            occ = s;
        }
    }
    Ok((read_back(&occ)?, rng))
}

/// `occ` written as MovingAI `.map` text and read back by the importer at
/// its defaults, as a user's map file would be.
fn read_back(occ: &Occupancy) -> Result<GridMap, Error> {
    let text = munav::scenario::import::movingai::write_map(occ);
    Ok(munav::scenario::import::import(
        Kind::MovingAi,
        text.as_bytes(),
        None,
        &Options::default(),
    )?)
}

/// A perfect (or braided) maze of `n × m` rooms whose corridors and walls
/// are both `c` cells wide (MovingAI's `maze512-C` form), depth-first carved.
fn grid_maze_cells(
    n: usize,
    m: usize,
    c: usize,
    braid: f64,
    rng: &mut ChaCha8Rng,
) -> Result<Occupancy, Error> {
    let (w, h) = (n * 2 * c + c, m * 2 * c + c);
    let mut occ = Occupancy::new(w, h)?;
    for x in 0..w {
        for y in 0..h {
            occ.set(x, y, true);
        }
    }
    let clear = |occ: &mut Occupancy, x0: usize, y0: usize| {
        for dx in 0..c {
            for dy in 0..c {
                occ.set(x0 + dx, y0 + dy, false);
            }
        }
    };
    let room = |i: usize, j: usize| (c + i * 2 * c, c + j * 2 * c);
    let mut seen = vec![false; n * m];
    let mut opened = std::collections::HashSet::new();
    let mut stack = vec![(0_usize, 0_usize)];
    seen[0] = true;
    let (x, y) = room(0, 0);
    clear(&mut occ, x, y);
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
        let Some(&(a, b)) = next.choose(rng) else {
            stack.pop();
            continue;
        };
        seen[b * n + a] = true;
        let (x, y) = room(a, b);
        clear(&mut occ, x, y);
        let (pi, pj) = (i.min(a), j.min(b));
        let (x, y) = room(pi, pj);
        if a == i {
            clear(&mut occ, x, y + c);
        } else {
            clear(&mut occ, x + c, y);
        }
        opened.insert((pi, pj, a != i));
        stack.push((a, b));
    }
    for i in 0..n {
        for j in 0..m {
            for east in [true, false] {
                let inner = if east { i + 1 < n } else { j + 1 < m };
                if inner && !opened.contains(&(i, j, east)) && rng.random::<f64>() < braid {
                    let (x, y) = room(i, j);
                    if east {
                        clear(&mut occ, x + c, y);
                    } else {
                        clear(&mut occ, x, y + c);
                    }
                }
            }
        }
    }
    Ok(occ)
}

/// A filled rectangle of `occ`, clipped to the map (cells `x0..x1`,
/// `y0..y1`).
fn fill_cells(occ: &mut Occupancy, x0: usize, y0: usize, x1: usize, y1: usize, v: bool) {
    for x in x0..x1.min(occ.width()) {
        for y in y0..y1.min(occ.height()) {
            occ.set(x, y, v);
        }
    }
}

/// `open`: an open MovingAI-style map (1 m cells, 60–160 cells a side),
/// written as a `.map` file and read back by the importer: `city` (blocks
/// of 6–24 cells between streets of 2–6, each block one building, an L of
/// two, or two to four buildings with alleys of 1–2 cells, a tenth of the
/// blocks left open as squares), `clutter` (an open floor with 1–8 % of
/// its cells single blocked cells and 3–12 blobs of 2–6 cells) or `walls`
/// (3–8 long walls of 1–2 cells across the floor, horizontal or vertical,
/// 60–100 % of the side, each with 1–3 gaps of one cell: at least one if
/// it spans the side).
fn open_map(seed: u64) -> Result<(GridMap, ChaCha8Rng), Error> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6f70_656e);
    let (w, h) = (rng.random_range(60..=160), rng.random_range(60..=160));
    let mut occ = Occupancy::new(w, h)?;
    match seed % 3 {
        0 => {
            let street = rng.random_range(2..=6);
            let mut y = street;
            while y + 6 < h {
                let bh = rng.random_range(6..=24).min(h - y - 1);
                let mut x = street;
                while x + 6 < w {
                    let bw = rng.random_range(6..=24).min(w - x - 1);
                    let (x1, y1) = (x + bw, y + bh);
                    match rng.random_range(0..10) {
                        0 => {}
                        1..=4 => fill_cells(&mut occ, x, y, x1, y1, true),
                        5..=6 => {
                            // An L: the block less one corner quarter.
                            fill_cells(&mut occ, x, y, x1, y1, true);
                            let (cx, cy) = (x + bw / 2, y + bh / 2);
                            match rng.random_range(0..4) {
                                0 => fill_cells(&mut occ, x, y, cx, cy, false),
                                1 => fill_cells(&mut occ, cx, y, x1, cy, false),
                                2 => fill_cells(&mut occ, x, cy, cx, y1, false),
                                _ => fill_cells(&mut occ, cx, cy, x1, y1, false),
                            }
                        }
                        _ => {
                            fill_cells(&mut occ, x, y, x1, y1, true);
                            let alley = rng.random_range(1..=2);
                            if bw > 8 && rng.random::<bool>() {
                                let at = rng.random_range(x + 3..x1 - 3);
                                fill_cells(&mut occ, at, y, at + alley, y1, false);
                            }
                            if bh > 8 && rng.random::<bool>() {
                                let at = rng.random_range(y + 3..y1 - 3);
                                fill_cells(&mut occ, x, at, x1, at + alley, false);
                            }
                        }
                    }
                    x = x1 + rng.random_range(2..=6);
                }
                y += bh + rng.random_range(2..=6);
            }
        }
        1 => {
            let p = rng.random_range(0.01..=0.08);
            for x in 0..w {
                for y in 0..h {
                    occ.set(x, y, rng.random::<f64>() < p);
                }
            }
            for _ in 0..rng.random_range(3..=12) {
                let (bw, bh) = (rng.random_range(2..=6), rng.random_range(2..=6));
                let (x, y) = (rng.random_range(0..w - bw), rng.random_range(0..h - bh));
                fill_cells(&mut occ, x, y, x + bw, y + bh, true);
            }
        }
        _ => {
            for _ in 0..rng.random_range(3..=8) {
                let across = rng.random::<bool>();
                let (side, other) = if across { (w, h) } else { (h, w) };
                let len = (side as f64 * rng.random_range(0.6..=1.0)).round() as usize;
                let from = if len >= side {
                    0
                } else {
                    rng.random_range(0..=side - len)
                };
                let thick = rng.random_range(1..=2);
                let at = rng.random_range(4..other - 4 - thick);
                let gaps = if len >= side {
                    rng.random_range(1..=3)
                } else {
                    rng.random_range(0..=3)
                };
                let gap_at: Vec<usize> = (0..gaps)
                    .map(|_| rng.random_range(from + 1..from + len - 1))
                    .collect();
                for k in from..from + len {
                    let v = !gap_at.contains(&k);
                    for t in 0..thick {
                        if across {
                            occ.set(k, at + t, v);
                        } else {
                            occ.set(at + t, k, v);
                        }
                    }
                }
            }
        }
    }
    Ok((read_back(&occ)?, rng))
}

/// `caves`: a cave map (1 m cells, 60–160 cells a side; a game map's
/// irregular walls, as MovingAI's game maps have), written as a `.map`
/// file and read back by the importer: 40–50 % of the cells blocked at
/// random, then 4–6 rounds of the cellular automaton's 4–5 rule (a cell is
/// blocked where at least 5 of the 9 cells around and at it are, the
/// map's outside counting as blocked).
fn cave_map(seed: u64) -> Result<(GridMap, ChaCha8Rng), Error> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6361_7665);
    let (w, h) = (rng.random_range(60..=160), rng.random_range(60..=160));
    let p = rng.random_range(0.40..=0.50);
    let mut cells: Vec<bool> = (0..w * h).map(|_| rng.random::<f64>() < p).collect();
    for _ in 0..rng.random_range(4..=6) {
        let mut next = cells.clone();
        for y in 0..h {
            for x in 0..w {
                let mut n = 0;
                for dy in -1_isize..=1 {
                    for dx in -1_isize..=1 {
                        let (a, b) = (x as isize + dx, y as isize + dy);
                        let outside = a < 0 || b < 0 || a >= w as isize || b >= h as isize;
                        if outside || cells[b as usize * w + a as usize] {
                            n += 1;
                        }
                    }
                }
                next[y * w + x] = n >= 5;
            }
        }
        cells = next;
    }
    let mut occ = Occupancy::new(w, h)?;
    for y in 0..h {
        for x in 0..w {
            occ.set(x, y, cells[y * w + x]);
        }
    }
    Ok((read_back(&occ)?, rng))
}

/// The environment variable `SPECKLE`: a fraction in [0, 1], or `None`
/// when it is not set.
fn speckle_override() -> Result<Option<f64>, Error> {
    match std::env::var("SPECKLE") {
        Ok(v) => match v.parse::<f64>() {
            Ok(x) if (0.0..=1.0).contains(&x) => Ok(Some(x)),
            _ => Err(format!("SPECKLE: not a fraction in [0, 1]: {v}").into()),
        },
        Err(_) => Ok(None),
    }
}

/// `ros`: a ROS-style office floor (`map_server` PGM + YAML, read back by
/// the importer): a building of 14–36 × 10–24 m at 0.05–0.1 m a pixel,
/// walls 0.1–0.25 m thick, one or two corridors (1.4–2.4 m) with rooms of
/// 2.5–6 m on both sides, a door of 0.8–1.1 m into each room from the
/// corridor and, for a third of them, into the next room, furniture blocks
/// in rooms, unknown (grey) outside the walls, and a SLAM map's noise:
/// speckles in free space and ragged wall faces.
fn ros_map(seed: u64) -> Result<(GridMap, ChaCha8Rng), Error> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x726f_7331);
    let res = [0.05, 0.05, 0.1, 0.075][rng.random_range(0..4)];
    let bw = rng.random_range(14.0..=36.0);
    let bh = rng.random_range(10.0..=24.0);
    let margin = 1.0;
    let (w, h) = (
        ((bw + 2.0 * margin) / res) as usize,
        ((bh + 2.0 * margin) / res) as usize,
    );
    // Values: 0 occupied, 254 free, 205 unknown; rows from the top.
    let mut v = vec![205_u16; w * h];
    let px = |m: f64| (m / res).round() as isize;
    let fill = |v: &mut [u16], x0: f64, y0: f64, x1: f64, y1: f64, val: u16| {
        let (a, b) = (px(x0 + margin).max(0), px(x1 + margin).min(w as isize));
        let (c, d) = (px(y0 + margin).max(0), px(y1 + margin).min(h as isize));
        for x in a..b {
            for y in c..d {
                v[(h - 1 - y as usize) * w + x as usize] = val;
            }
        }
    };
    let t = rng.random_range(0.1..=0.25);
    fill(&mut v, -t, -t, bw + t, bh + t, 0);
    fill(&mut v, 0.0, 0.0, bw, bh, 254);
    // Corridors: horizontal bands; rooms fill the rest between walls.
    let two = bh > 16.0 && rng.random::<bool>();
    let cw = rng.random_range(1.4..=2.4);
    let bands: Vec<f64> = if two {
        vec![bh / 3.0 - cw / 2.0, 2.0 * bh / 3.0 - cw / 2.0]
    } else {
        vec![bh / 2.0 - cw / 2.0]
    };
    // Room rows: between building edges and corridors.
    let mut edges = vec![0.0];
    for &b in &bands {
        edges.push(b);
        edges.push(b + cw);
    }
    edges.push(bh);
    let mut furniture = Vec::new();
    for row in edges.chunks(2) {
        let (y0, y1) = (row[0], row[1]);
        let below_corridor = y1 < bh; // a corridor above this row
        let above_corridor = y0 > 0.0; // a corridor below this row
        // The corridor walls of this row.
        if below_corridor {
            fill(&mut v, 0.0, y1 - t, bw, y1, 0);
        }
        if above_corridor {
            fill(&mut v, 0.0, y0, bw, y0 + t, 0);
        }
        let mut x = 0.0;
        let mut first_room = true;
        while x < bw - 2.0 {
            let rw = rng.random_range(2.5..=6.0_f64).min(bw - x);
            let x1 = x + rw;
            if x1 < bw - 0.5 {
                fill(&mut v, x1 - t / 2.0, y0, x1 + t / 2.0, y1, 0);
            }
            // A door into the corridor(s).
            let dw = rng.random_range(0.8..=1.1);
            let dx = rng.random_range(x + 0.3..=(x1 - dw - 0.3).max(x + 0.3));
            if below_corridor {
                fill(&mut v, dx, y1 - t - 0.01, dx + dw, y1 + 0.01, 254);
            }
            if above_corridor && (!below_corridor || rng.random::<bool>()) {
                fill(&mut v, dx, y0 - 0.01, dx + dw, y0 + t + 0.01, 254);
            }
            // A door into the previous room.
            if !first_room && rng.random::<f64>() < 0.33 {
                let dy = rng.random_range(y0 + t + 0.3..=(y1 - t - dw - 0.3).max(y0 + t + 0.3));
                fill(
                    &mut v,
                    x - t / 2.0 - 0.01,
                    dy,
                    x + t / 2.0 + 0.01,
                    dy + dw,
                    254,
                );
            }
            // Furniture: up to two blocks clear of the doors' fronts.
            for _ in 0..rng.random_range(0..=2) {
                let (fw, fh) = (rng.random_range(0.4..=1.5), rng.random_range(0.4..=1.2));
                let fx = rng.random_range(x + 0.9..=(x1 - 0.9 - fw).max(x + 0.9));
                let fy = rng.random_range(y0 + 0.9..=(y1 - 0.9 - fh).max(y0 + 0.9));
                if fx + fw < x1 - 0.8 && fy + fh < y1 - 0.8 {
                    furniture.push((fx, fy, fx + fw, fy + fh));
                }
            }
            first_room = false;
            x = x1;
        }
    }
    for (a, b, c, d) in furniture {
        fill(&mut v, a, b, c, d, 0);
    }
    // SLAM noise: speckles in free space and ragged wall faces.
    let speckle = rng.random_range(0.0..=0.002);
    // `SPECKLE`: every floor's speckle rate instead (the draw is kept, so
    // the rest of the floor is the same).
    let speckle = speckle_override()?.unwrap_or(speckle);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let i = y * w + x;
            if v[i] == 254 {
                let wall_next = [i - 1, i + 1, i - w, i + w].iter().any(|&j| v[j] == 0);
                if rng.random::<f64>() < speckle || (wall_next && rng.random::<f64>() < 0.15) {
                    v[i] = 1;
                }
            }
        }
    }
    for x in &mut v {
        if *x == 1 {
            *x = 0;
        }
    }
    let picture = Picture {
        width: w,
        height: h,
        max: 255,
        values: v,
    };
    let pgm = write_pgm(&picture);
    let yaml = write_yaml("floor.pgm", res, [-margin, -margin]);
    let map = munav::scenario::import::import(
        Kind::Ros,
        yaml.as_bytes(),
        Some(&pgm),
        &Options::default(),
    )?;
    Ok((map, rng))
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
        "mai" | "ros" | "open" | "caves" => {
            let seed = p("seed")? as u64;
            let (map, mut rng) = match spec.family {
                "mai" => movingai_map(seed)?,
                "open" => open_map(seed)?,
                "caves" => cave_map(seed)?,
                _ => ros_map(seed)?,
            };
            map_scenario(&map, p("pair")? as u64, &mut rng)
        }
        "rgrid" => random_grid(
            p("width")? as usize,
            p("per_mille")? as u64,
            p("seed")? as u64,
        ),
        family => Ok(munav::scenario::presets::generate(family, &spec.params)?),
    }
}

/// `s` with the `munav.extensions` flags named in `off` set to false,
/// through the scenario's JSON form (the reader names an unknown flag).
fn extensions_off(s: &Scenario, off: &[String]) -> Result<Scenario, Error> {
    let mut v = serde_json::to_value(s)?;
    let root = v
        .as_object_mut()
        .ok_or("a scenario serialises as an object")?;
    let munav = root.entry("munav").or_insert_with(|| serde_json::json!({}));
    if munav.is_null() {
        *munav = serde_json::json!({});
    }
    let munav = munav.as_object_mut().ok_or("munav: not an object")?;
    let flags = munav
        .entry("extensions")
        .or_insert_with(|| serde_json::json!({}));
    let flags = flags
        .as_object_mut()
        .ok_or("munav.extensions: not an object")?;
    for name in off {
        flags.insert(name.clone(), false.into());
    }
    Scenario::from_json(&v.to_string()).map_err(|e| format!("OFF: {e}").into())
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
    let off: Vec<String> = match std::env::var("OFF") {
        Ok(v) => v
            .split(',')
            .map(str::trim)
            .filter(|n| !n.is_empty())
            .map(str::to_owned)
            .collect(),
        Err(_) => Vec::new(),
    };
    // Refused here: a map that fails to build counts as `unsolved`.
    speckle_override()?;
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
        "mai" | "ros" | "open" | "caves" => {
            let (seed, count) = (arg(1)?, arg(2)?);
            let (family, classes): (&'static str, &[&'static str]) = match parts[0] {
                "mai" => ("mai", &["mai, room", "mai, random", "mai, maze"]),
                "open" => ("open", &["open, city", "open, clutter", "open, walls"]),
                "caves" => ("caves", &["caves"]),
                _ => ("ros", &["ros, office"]),
            };
            (0..count)
                .flat_map(|k| {
                    let world = seed * 1000 + k;
                    (0..2).map(move |pair| WorldSpec {
                        class: classes[(world % classes.len() as u64) as usize],
                        family,
                        params: params(&[("seed", world as f64), ("pair", pair as f64)]),
                    })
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
            let mut s = match build(&worlds[w]) {
                Ok(s) => s,
                // A generated map without a clear pair (a random map's
                // default pair, walled in): nothing to run.
                Err(_) if matches!(worlds[w].family, "mai" | "ros" | "open" | "caves") => {
                    return Ok((w, "unsolved".into(), false, 0, 0.0, f64::NAN));
                }
                Err(e) => return Err(e),
            };
            let Some(shortest) = munav::analysis::shortest::for_scenario(&s).map(|p| p.length)
            else {
                return Ok((w, "unsolved".into(), false, 0, 0.0, f64::NAN));
            };
            if shortest < 1.0 {
                // A default pair on one clear cell: nothing to run.
                return Ok((w, "unsolved".into(), false, 0, 0.0, f64::NAN));
            }
            s.max_steps = budget_at_most(shortest, &s, cap);
            s.sensor.bearing_noise = f64::to_radians(bearing_deg);
            s.sensor.range_noise = range;
            s.sensor.dropout = dropout;
            s.seed = 1 + w as u64 + (world_seed << 20);
            if !off.is_empty() {
                s = extensions_off(&s, &off)?;
            }
            if let Ok(dir) = std::env::var("DUMP") {
                // The run's scenario, for `munav run --trace` (`DUMP`: a
                // directory).
                std::fs::write(format!("{dir}/{w}.json"), serde_json::to_string(&s)?)?;
            }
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
