//! A yardstick, not a controller: what a planner that **knows its position
//! and maps what it senses** achieves on a world, to set µNav's path
//! lengths against (the success benchmark's "What a map buys" table). µNav
//! cannot do this by design: it is given the goal bearing and the closest
//! obstacle vector only, never its position, and keeps no map. Nothing
//! here drives the simulator.
//!
//! # The planner: the free-space assumption
//!
//! The classic "optimistic" navigation in unknown terrain (the use D\* Lite
//! was made for, Koenig & Likhachev 2002): the robot knows where it is and
//! where the goal is, remembers every grid node it has sensed, assumes
//! every node it has not sensed is free, follows the shortest path to the
//! goal on that belief, and repairs the plan when a newly sensed blocked
//! node changes it. It stops when it reaches the goal, or when the belief
//! has no path to it: since the belief is optimistic (it blocks only what
//! is truly blocked), the goal is then truly unreachable on the grid.
//!
//! - **Grid**: the shortest-path yardstick's clearance grid
//!   ([`crate::analysis::shortest`], same construction and
//!   [`Limits`]): spacing `h`, anchored at the
//!   start, 8-connected, a node free for the robot's disc when its
//!   clearance is at least `radius + h/√2` (so every edge between free
//!   nodes is valid for the disc); the start node's edges are tested
//!   exactly, and the path ends at a free node within 1.5 `h` of the goal
//!   that sees it, with that last straight hop.
//! - **Sensing**: at each node it stands on, the robot learns whether each
//!   grid node within the sensing range ρmax of its centre (at least 1.5
//!   `h`, so a move's target is always sensed) is free. That is
//!   *generous* to the planner: µNav's closest-obstacle sensor reports one
//!   point, the closest within ρmax, not the free space around it; and a
//!   node's freedom depends on obstacles up to ρmax + `radius` + `h/√2`
//!   away. Whether the goal is seen from a node next to it is known from
//!   the start.
//! - **Planning**: D\* Lite (its optimised version; the heuristic is the
//!   octile distance to the robot, consistent with the edge costs): the
//!   shortest-path distance to the goal over the belief is kept up to date
//!   incrementally as nodes are found blocked, instead of replanning from
//!   scratch. The `pathfinding` crate has no incremental planner, and
//!   replanning from scratch does not fit the benchmark: its largest maze
//!   takes 4 800 repairs, and one of the crate's A\* searches over a
//!   500 × 500 grid with one long wall took 0.04–0.06 s (release build,
//!   loaded 2-core machine), about 4 minutes for that maze against 0.7 s
//!   here. A move goes to the
//!   neighbour minimising edge cost + distance (ties: the first in
//!   [`crate::geometry::lattice_neighbours`]' order).
//! - **Length**: what it travels on the grid (a straight move `h`, a
//!   diagonal `√2·h`, and the last hop), compared with the **same grid's**
//!   shortest path under full knowledge (A\* of the `pathfinding` crate on
//!   the true free nodes, with the same goal hop), so both carry the same
//!   discretisation: an empty world gives exactly 1.
//! - **Cost**: over the success benchmark's 303 worlds before its large
//!   mazes, 20 s on 2 cores (release build, load ≈ 4); over its 315 worlds
//!   with them, 27 s (load ≈ 8); at most 0.7 s for one small world (a 16 × 10
//!   maze of 4.15 m cells: 250 000 nodes, 1.2 M node expansions, 4 800
//!   repairs, at load ≈ 9).
//! - **Bounds**: each node is sensed once (one clearance query, fewer with
//!   the Lipschitz fill below); the moves are capped at 4 × the node count
//!   ([`Status::Budget`], not met on any benchmark world). Clearance is
//!   1-Lipschitz, so a node at clearance `c` settles every node closer
//!   than `|c − need|` (up to [`FILL`] nodes away).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use nalgebra::Point2;
use pathfinding::directed::astar::astar;

use super::shortest::{Grid, Limits, endpoints_clear};
use crate::scenario::Scenario;
use crate::world::World;

/// "No path" cost.
const INF: u64 = u64::MAX;

/// Most nodes (each way) a clearance query settles by the Lipschitz fill.
pub const FILL: usize = 8;

/// Node flags.
const FREE: u8 = 1;
const BLOCKED: u8 = 2;
const SENSED: u8 = 4;
const GOAL: u8 = 8;
const QUEUED: u8 = 16;

/// How an exploration ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// At the goal.
    Reached,
    /// The belief has no path to the goal: unreachable on the grid.
    Unreachable,
    /// The move cap (4 × the node count) ran out.
    Budget,
}

impl Status {
    /// `reached`, `unreachable` or `budget`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Reached => "reached",
            Status::Unreachable => "unreachable",
            Status::Budget => "budget",
        }
    }
}

/// The outcome of one exploration.
#[derive(Clone, Debug, PartialEq)]
pub struct Exploration {
    /// How it ended.
    pub status: Status,
    /// Length travelled on the grid (m), with the last hop to the goal when
    /// reached.
    pub length: f64,
    /// The same grid's shortest path length under full knowledge (m), with
    /// the same last hop; `None` when the grid has none.
    pub grid_shortest: Option<f64>,
    /// Grid spacing `h` (m).
    pub spacing: f64,
    /// Grid nodes.
    pub nodes: usize,
    /// Grid nodes sensed.
    pub sensed: usize,
    /// Moves from node to node.
    pub moves: u64,
    /// Times sensing changed the belief (one plan repair each).
    pub repairs: u64,
    /// Node expansions of the planner, over every repair.
    pub expansions: u64,
    /// The path travelled: the start, the nodes, and the goal when reached.
    pub path: Vec<Point2<f64>>,
}

impl Exploration {
    /// Length travelled ÷ the same grid's shortest length, when reached.
    pub fn ratio(&self) -> Option<f64> {
        match (self.status, self.grid_shortest) {
            (Status::Reached, Some(l)) if l > 0.0 => Some(self.length / l),
            (Status::Reached, Some(_)) => Some(1.0),
            _ => None,
        }
    }
}

/// The exploration of the scenario's robot (its radius and sensing range)
/// from its start to its goal with the default [`Limits`]; `None` as for
/// [`explore`].
pub fn for_scenario(s: &Scenario) -> Option<Exploration> {
    explore(
        &s.world(),
        s.start_point(),
        s.goal_point(),
        s.robot.radius,
        s.sensor.range,
        &Limits::default(),
    )
}

/// Explores `world` from `start` to `goal` with a disc of `radius` (m)
/// sensing `range` (m) around it (see the module docs). `None` for
/// non-finite input, a start or goal not clear by `radius`, or a grid that
/// cannot be built within `limits`.
pub fn explore(
    world: &World,
    start: Point2<f64>,
    goal: Point2<f64>,
    radius: f64,
    range: f64,
    limits: &Limits,
) -> Option<Exploration> {
    if range.is_nan() || !endpoints_clear(world, start, goal, radius) {
        return None;
    }
    let grid = Grid::new(world, start, goal, radius, limits)?;
    let mut p = Planner::new(world, grid, goal, radius, range);
    let grid_shortest = p.full_knowledge();
    Some(p.run(grid_shortest))
}

/// The grid, what is known of it, and D\* Lite's state.
struct Planner<'a> {
    world: &'a World,
    grid: Grid,
    goal: Point2<f64>,
    /// Sensing radius in m and in nodes.
    range: f64,
    reach: usize,
    /// Straight and diagonal edge costs (µm).
    cs: u64,
    cd: u64,
    /// Per node: [`FREE`]/[`BLOCKED`] (truth, once known), [`SENSED`],
    /// [`GOAL`], [`QUEUED`].
    flags: Vec<u8>,
    /// The start's node and the neighbours its exact edges reach.
    origin: u32,
    origin_ok: Vec<u32>,
    /// Goal nodes and the cost (µm) of their last hop.
    ends: Vec<(u32, u64)>,
    g: Vec<u64>,
    rhs: Vec<u64>,
    key: Vec<(u64, u64)>,
    heap: BinaryHeap<Reverse<((u64, u64), u32)>>,
    /// The robot's node, the node of the last repair, and D\* Lite's key
    /// modifier.
    at: u32,
    last: u32,
    km: u64,
    expansions: u64,
}

impl<'a> Planner<'a> {
    fn new(world: &'a World, grid: Grid, goal: Point2<f64>, radius: f64, range: f64) -> Self {
        let n = grid.ni * grid.nj;
        let (cs, cd) = grid.costs();
        let range = range.max(1.5 * grid.h);
        let reach = (range / grid.h).floor() as usize;
        let origin = (grid.origin.1 * grid.ni + grid.origin.0) as u32;
        let mut p = Planner {
            world,
            grid,
            goal,
            range,
            reach,
            cs,
            cd,
            flags: vec![0; n],
            origin,
            origin_ok: Vec::new(),
            ends: Vec::new(),
            g: vec![INF; n],
            rhs: vec![INF; n],
            key: vec![(INF, INF); n],
            heap: BinaryHeap::new(),
            at: origin,
            last: origin,
            km: 0,
            expansions: 0,
        };
        // The start is free (its clearance exceeds the radius) but may be
        // closer than a node must be: its edges are tested exactly.
        p.flags[origin as usize] |= FREE;
        let exact = world.clearance(start_of(&p.grid)) < p.grid.need;
        let here = start_of(&p.grid);
        for (v, _) in p.neighbours(origin) {
            let there = p.position(v);
            if !exact || world.segment_clear(here, there, radius) {
                p.origin_ok.push(v);
            }
        }
        // The goal nodes: within 1.5 h of the goal, seeing it.
        let gi = ((goal.x - grid.start.x) / grid.h).round() + grid.origin.0 as f64;
        let gj = ((goal.y - grid.start.y) / grid.h).round() + grid.origin.1 as f64;
        for dj in -2..=2_i64 {
            for di in -2..=2_i64 {
                let (i, j) = (gi as i64 + di, gj as i64 + dj);
                if i < 0 || j < 0 || i as usize >= grid.ni || j as usize >= grid.nj {
                    continue;
                }
                let v = (j as usize * grid.ni + i as usize) as u32;
                let q = p.position(v);
                if grid.joins_goal(world, q, goal, radius) {
                    p.flags[v as usize] |= GOAL;
                    p.ends.push((v, micrometres((q - goal).norm())));
                }
            }
        }
        p
    }

    fn position(&self, v: u32) -> Point2<f64> {
        let ni = self.grid.ni;
        self.grid.at((v as usize % ni, v as usize / ni))
    }

    /// The in-grid neighbours of `v` and their edge costs (µm), in
    /// [`crate::geometry::lattice_neighbours`]' order.
    fn neighbours(&self, v: u32) -> impl Iterator<Item = (u32, u64)> + use<> {
        let (ni, nj) = (self.grid.ni, self.grid.nj);
        let (cs, cd) = (self.cs, self.cd);
        let (i, j) = (v as usize % ni, v as usize / ni);
        crate::geometry::lattice_neighbours(i, j, ni, nj)
            .map(move |(a, b, diagonal)| ((b * ni + a) as u32, if diagonal { cd } else { cs }))
    }

    /// Whether `v` is truly free for the disc (memoised; see the module
    /// docs for the Lipschitz fill).
    fn truth(&mut self, v: u32) -> bool {
        let f = self.flags[v as usize];
        if f & FREE != 0 {
            return true;
        }
        if f & BLOCKED != 0 {
            return false;
        }
        let c = self.world.clearance(self.position(v));
        let need = self.grid.need;
        let free = c >= need;
        let margin = (c - need).abs();
        let h = self.grid.h;
        let k = ((margin / h).floor().min(FILL as f64)).max(0.0) as usize;
        let (ni, nj) = (self.grid.ni, self.grid.nj);
        let (i, j) = (v as usize % ni, v as usize / ni);
        let mark = if free { FREE } else { BLOCKED };
        for b in j.saturating_sub(k)..=(j + k).min(nj - 1) {
            for a in i.saturating_sub(k)..=(i + k).min(ni - 1) {
                let (di, dj) = (a.abs_diff(i) as f64, b.abs_diff(j) as f64);
                let d = h * (di * di + dj * dj).sqrt();
                // Free: clearance ≥ c − d ≥ need; blocked: ≤ c + d < need.
                let settled = if free { d <= margin } else { d < margin };
                let slot = &mut self.flags[b * ni + a];
                if (settled || (a, b) == (i, j)) && *slot & (FREE | BLOCKED) == 0 {
                    *slot |= mark;
                }
            }
        }
        free
    }

    /// Whether `v` is blocked in the belief (sensed and not free).
    fn blocked(&self, v: u32) -> bool {
        self.flags[v as usize] & (SENSED | BLOCKED) == SENSED | BLOCKED
    }

    /// The belief's cost of the edge `u–v` of base cost `base`.
    fn cost(&self, u: u32, v: u32, base: u64) -> u64 {
        if self.blocked(u) || self.blocked(v) {
            return INF;
        }
        let other = if u == self.origin {
            v
        } else if v == self.origin {
            u
        } else {
            return base;
        };
        if self.origin_ok.contains(&other) {
            base
        } else {
            INF
        }
    }

    /// The last hop's cost from `v` (INF unless a goal node).
    fn end(&self, v: u32) -> u64 {
        if self.flags[v as usize] & GOAL == 0 {
            return INF;
        }
        self.ends
            .iter()
            .find(|(u, _)| *u == v)
            .map_or(INF, |(_, c)| *c)
    }

    /// Octile distance (µm) between nodes.
    fn octile(&self, a: u32, b: u32) -> u64 {
        let ni = self.grid.ni;
        let dx = (a as usize % ni).abs_diff(b as usize % ni) as u64;
        let dy = (a as usize / ni).abs_diff(b as usize / ni) as u64;
        let (long, short) = if dx > dy { (dx, dy) } else { (dy, dx) };
        (long - short) * self.cs + short * self.cd
    }

    fn calc_key(&self, v: u32) -> (u64, u64) {
        let m = self.g[v as usize].min(self.rhs[v as usize]);
        if m == INF {
            return (INF, INF);
        }
        (
            m.saturating_add(self.octile(self.at, v))
                .saturating_add(self.km),
            m,
        )
    }

    /// `rhs(v)`: the last hop, or the best neighbour's distance plus edge.
    fn rhs_of(&self, v: u32) -> u64 {
        if self.blocked(v) {
            return INF;
        }
        let mut best = self.end(v);
        for (u, base) in self.neighbours(v) {
            let c = self.cost(v, u, base);
            let g = self.g[u as usize];
            if c < INF && g < INF {
                best = best.min(c + g);
            }
        }
        best
    }

    fn update_vertex(&mut self, v: u32) {
        let i = v as usize;
        if self.g[i] != self.rhs[i] {
            let k = self.calc_key(v);
            if self.flags[i] & QUEUED == 0 || self.key[i] != k {
                self.key[i] = k;
                self.flags[i] |= QUEUED;
                self.heap.push(Reverse((k, v)));
            }
        } else {
            self.flags[i] &= !QUEUED;
        }
    }

    /// The queue's least valid entry (stale ones are dropped).
    fn top(&mut self) -> Option<((u64, u64), u32)> {
        while let Some(&Reverse((k, v))) = self.heap.peek() {
            let i = v as usize;
            if self.flags[i] & QUEUED != 0 && self.key[i] == k {
                return Some((k, v));
            }
            self.heap.pop();
        }
        None
    }

    /// D\* Lite's ComputeShortestPath.
    fn compute(&mut self) {
        while let Some((k_old, u)) = self.top() {
            let s = self.at as usize;
            if k_old >= self.calc_key(self.at) && self.rhs[s] <= self.g[s] {
                break;
            }
            self.heap.pop();
            let i = u as usize;
            self.flags[i] &= !QUEUED;
            self.expansions += 1;
            let k_new = self.calc_key(u);
            if k_old < k_new {
                self.key[i] = k_new;
                self.flags[i] |= QUEUED;
                self.heap.push(Reverse((k_new, u)));
            } else if self.g[i] > self.rhs[i] {
                self.g[i] = self.rhs[i];
                let gu = self.g[i];
                for (v, base) in self.neighbours(u) {
                    let c = self.cost(v, u, base);
                    if c < INF && c + gu < self.rhs[v as usize] {
                        self.rhs[v as usize] = c + gu;
                        self.update_vertex(v);
                    }
                }
            } else {
                let g_old = self.g[i];
                self.g[i] = INF;
                self.update_vertex(u);
                for (v, base) in self.neighbours(u) {
                    let c = self.cost(v, u, base);
                    if c < INF && g_old < INF && self.rhs[v as usize] == c + g_old {
                        self.rhs[v as usize] = self.rhs_of(v);
                        self.update_vertex(v);
                    }
                }
            }
        }
    }

    /// Senses around the robot's node; returns whether the belief changed
    /// (a newly sensed node is blocked), after updating D\* Lite for it.
    fn sense(&mut self) -> bool {
        let (ni, nj) = (self.grid.ni, self.grid.nj);
        let (i, j) = (self.at as usize % ni, self.at as usize / ni);
        let k = self.reach;
        let h = self.grid.h;
        let mut changed = false;
        for b in j.saturating_sub(k)..=(j + k).min(nj - 1) {
            for a in i.saturating_sub(k)..=(i + k).min(ni - 1) {
                let v = (b * ni + a) as u32;
                if self.flags[v as usize] & SENSED != 0 {
                    continue;
                }
                let (di, dj) = (a.abs_diff(i) as f64, b.abs_diff(j) as f64);
                if h * (di * di + dj * dj).sqrt() > self.range {
                    continue;
                }
                if self.truth(v) {
                    self.flags[v as usize] |= SENSED;
                    continue;
                }
                if !changed {
                    changed = true;
                    self.km = self.km.saturating_add(self.octile(self.last, self.at));
                    self.last = self.at;
                }
                // Edges into v become infinite: the neighbours whose rhs
                // went through v are recomputed.
                let gv = self.g[v as usize];
                let through: Vec<u32> = self
                    .neighbours(v)
                    .filter(|&(u, base)| {
                        let c = self.cost(u, v, base);
                        c < INF && gv < INF && self.rhs[u as usize] == c + gv
                    })
                    .map(|(u, _)| u)
                    .collect();
                self.flags[v as usize] |= SENSED;
                self.rhs[v as usize] = INF;
                self.update_vertex(v);
                for u in through {
                    self.rhs[u as usize] = self.rhs_of(u);
                    self.update_vertex(u);
                }
            }
        }
        changed
    }

    /// The same grid's shortest path length (m) under full knowledge.
    fn full_knowledge(&mut self) -> Option<f64> {
        const END: u32 = u32::MAX;
        let goal = self.goal;
        let grid = self.grid;
        let origin = self.origin;
        let heuristic = |v: &u32| {
            if *v == END {
                0
            } else {
                let p = grid.at((*v as usize % grid.ni, *v as usize / grid.ni));
                // A hair under the true distance (µm rounding of edges).
                ((p - goal).norm() * 1e6 * (1.0 - 1e-4)).floor() as u64
            }
        };
        let (_, cost) = astar(
            &origin,
            |&u: &u32| {
                let mut out: Vec<(u32, u64)> = Vec::with_capacity(9);
                if u == END {
                    return out;
                }
                let end = self.end(u);
                if end < INF {
                    out.push((END, end));
                }
                let near: Vec<(u32, u64)> = self.neighbours(u).collect();
                for (v, base) in near {
                    let ok = if u == origin {
                        self.origin_ok.contains(&v) && self.truth(v)
                    } else if v == origin {
                        self.origin_ok.contains(&u)
                    } else {
                        self.truth(v)
                    };
                    if ok {
                        out.push((v, base));
                    }
                }
                out
            },
            heuristic,
            |v| *v == END,
        )?;
        Some(cost as f64 * 1e-6)
    }

    /// Runs the robot (module docs) and measures the run.
    fn run(mut self, grid_shortest: Option<f64>) -> Exploration {
        for &(v, c) in &self.ends.clone() {
            self.rhs[v as usize] = c;
            self.update_vertex(v);
        }
        let cap = 4 * (self.grid.ni * self.grid.nj) as u64;
        let h = self.grid.h;
        let mut length = 0.0;
        let mut moves = 0;
        let mut repairs = 0;
        let mut path = vec![start_of(&self.grid)];
        if self.sense() {
            repairs += 1;
        }
        self.compute();
        let status = loop {
            let s = self.at;
            if self.rhs[s as usize] == INF {
                break Status::Unreachable;
            }
            if moves >= cap {
                break Status::Budget;
            }
            let mut best = (self.end(s), None);
            for (v, base) in self.neighbours(s) {
                let c = self.cost(s, v, base);
                let g = self.g[v as usize];
                if c < INF && g < INF && c + g < best.0 {
                    best = (c + g, Some((v, base)));
                }
            }
            match best {
                (_, Some((v, base))) => {
                    length += if base == self.cs {
                        h
                    } else {
                        h * std::f64::consts::SQRT_2
                    };
                    moves += 1;
                    self.at = v;
                    path.push(self.position(v));
                    if self.sense() {
                        repairs += 1;
                        self.compute();
                    }
                }
                (c, None) if c < INF => {
                    let here = self.position(s);
                    length += (self.goal - here).norm();
                    path.push(self.goal);
                    break Status::Reached;
                }
                _ => break Status::Unreachable,
            }
        };
        Exploration {
            status,
            length,
            grid_shortest,
            spacing: h,
            nodes: self.grid.ni * self.grid.nj,
            sensed: self.flags.iter().filter(|f| **f & SENSED != 0).count(),
            moves,
            repairs,
            expansions: self.expansions,
            path,
        }
    }
}

/// The start's node position (the start itself).
fn start_of(grid: &Grid) -> Point2<f64> {
    grid.at(grid.origin)
}

/// `m` in µm, rounded.
fn micrometres(m: f64) -> u64 {
    (m * 1e6).round().max(0.0) as u64
}

#[cfg(test)]
#[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
mod tests {
    use super::*;
    use crate::scenario::Obstacle;

    const R: f64 = 0.1;

    fn limits() -> Limits {
        Limits {
            spacing: 0.05,
            max_cells: 250_000,
            passes: 60,
        }
    }

    fn wall(min: [f64; 2], max: [f64; 2]) -> Obstacle {
        Obstacle::Rect { min, max }
    }

    #[test]
    fn an_empty_world_is_the_shortest_path() {
        // A wall far away bounds the grid; nothing is in the way.
        let world = World::new(&[wall([0.0, 20.0], [1.0, 21.0])], None);
        for goal in [Point2::new(8.0, 0.0), Point2::new(5.0, 3.3)] {
            let e = explore(&world, Point2::new(0.0, 0.0), goal, R, 1.0, &limits()).unwrap();
            assert_eq!(e.status, Status::Reached);
            // Lengths in f64 against whole-µm edge costs.
            assert!((e.ratio().unwrap() - 1.0).abs() < 1e-5, "{e:?}");
            assert_eq!(e.repairs, 0);
            // The octile length of the grid path, within the last hop.
            let (dx, dy) = (goal.x.abs(), goal.y.abs());
            let octile = dx.max(dy) - dx.min(dy) + std::f64::consts::SQRT_2 * dx.min(dy);
            assert!((e.length - octile).abs() < 0.08, "{} {octile}", e.length);
        }
    }

    /// A dead-end corridor pointing at the goal: the optimistic robot
    /// walks in, finds the end closed, walks out and goes round.
    #[test]
    fn a_dead_end_is_entered_and_backed_out_of() {
        // Corridor |y| < 0.3 from x = 2 to the end wall at x = 6; walls
        // 0.2 thick. Start (0, 0), goal (9, 0), h = 0.05, ρ = 1 m.
        let obstacles = [
            wall([6.0, -0.5], [6.2, 0.5]),
            wall([2.0, 0.3], [6.0, 0.5]),
            wall([2.0, -0.5], [6.0, -0.3]),
        ];
        let world = World::new(&obstacles, None);
        let e = explore(
            &world,
            Point2::new(0.0, 0.0),
            Point2::new(9.0, 0.0),
            R,
            1.0,
            &limits(),
        )
        .unwrap();
        assert_eq!(e.status, Status::Reached);
        assert!(e.repairs > 0);
        // By hand. A node is free when 0.1 + 0.05/√2 = 0.135 m clear: in
        // the corridor |y| ≤ 0.15, x ≤ 5.85; outside, |y| ≥ 0.65 along
        // the walls, x ≤ 1.85 before them and x ≥ 6.35 after. Full
        // knowledge, octile legs: (0, 0) → (1.85, 0.65): 1.2 + 0.65√2;
        // → (6.35, 0.65): 4.5; → (9, 0): 2 + 0.65√2.
        let s2 = std::f64::consts::SQRT_2;
        let full = 1.2 + 0.65 * s2 + 4.5 + 2.0 + 0.65 * s2;
        let gs = e.grid_shortest.unwrap();
        // (Edge costs are whole µm.)
        assert!((gs - full).abs() < 1e-4, "{gs} vs {full}");
        // The robot walks in along y = 0 until every neighbour of the
        // corridor's last free nodes is sensed: the corner node (5.9, 0.2)
        // is within 1 m from x = 4.92 on, so it turns at x_t = 4.95 (one
        // node earlier if it drifted sideways). Out: back to (1.9, 0.15)
        // (x_t − 2.05 + 0.15√2), (1.85, 0.2) (0.05√2), up to (1.85, 0.65)
        // (0.45), then as the full-knowledge path: 4.5 + 2 + 0.65√2.
        let x_t = 4.95;
        let by_hand = x_t + (x_t - 2.05 + 0.15 * s2) + 0.05 * s2 + 0.45 + 4.5 + 2.0 + 0.65 * s2;
        assert!(
            (e.length - by_hand).abs() <= 0.15,
            "{} vs {by_hand}",
            e.length
        );
        // Never closer to an obstacle than the disc allows.
        for p in &e.path {
            assert!(world.clearance(*p) > R, "{p:?}");
        }
    }

    #[test]
    fn an_unreachable_goal_terminates_and_says_so() {
        // The goal inside a closed box of walls.
        let t = 0.2;
        let obstacles = [
            wall([4.0, -2.0], [8.0, -2.0 + t]),
            wall([4.0, 2.0 - t], [8.0, 2.0]),
            wall([4.0, -2.0], [4.0 + t, 2.0]),
            wall([8.0 - t, -2.0], [8.0, 2.0]),
        ];
        let world = World::new(&obstacles, None);
        let e = explore(
            &world,
            Point2::new(0.0, 0.0),
            Point2::new(6.0, 0.0),
            R,
            1.0,
            &limits(),
        )
        .unwrap();
        assert_eq!(e.status, Status::Unreachable);
        assert_eq!(e.ratio(), None);
        assert_eq!(e.grid_shortest, None);
        // It had to reach the box and go along it to find out.
        assert!(e.length > 8.0, "{}", e.length);
        assert!(e.sensed < e.nodes);
    }

    #[test]
    fn agrees_with_a_search_from_scratch_on_the_final_belief() {
        // D* Lite's distances equal a plain search over what it believes at
        // the end (unknown = free, sensed blocked = blocked).
        let obstacles = [wall([3.0, -3.0], [3.3, 1.5]), wall([5.0, -1.0], [5.3, 4.0])];
        let world = World::new(&obstacles, None);
        let grid = Grid::new(
            &world,
            Point2::new(0.0, 0.0),
            Point2::new(8.0, 0.0),
            R,
            &Limits {
                spacing: 0.1,
                ..limits()
            },
        )
        .unwrap();
        let mut p = Planner::new(&world, grid, Point2::new(8.0, 0.0), R, 1.0);
        for &(v, c) in &p.ends.clone() {
            p.rhs[v as usize] = c;
            p.update_vertex(v);
        }
        p.sense();
        p.compute();
        // Walk a few steps and repair, as `run` does.
        for _ in 0..40 {
            let s = p.at;
            let next = p
                .neighbours(s)
                .filter(|&(v, b)| p.cost(s, v, b) < INF && p.g[v as usize] < INF)
                .min_by_key(|&(v, b)| p.cost(s, v, b) + p.g[v as usize])
                .unwrap();
            p.at = next.0;
            if p.sense() {
                p.compute();
            }
        }
        let s = p.at;
        let scratch = pathfinding::directed::dijkstra::dijkstra(
            &s,
            |&u| {
                let mut out: Vec<(u32, u64)> = p
                    .neighbours(u)
                    .filter(|&(v, b)| p.cost(u, v, b) < INF)
                    .collect();
                if p.end(u) < INF {
                    out.push((u32::MAX, p.end(u)));
                }
                if u == u32::MAX {
                    out.clear();
                }
                out
            },
            |&u| u == u32::MAX,
        )
        .unwrap()
        .1;
        assert_eq!(p.g[s as usize].min(p.rhs[s as usize]), scratch);
        assert_eq!(p.rhs[s as usize], scratch);
    }

    #[test]
    fn on_generated_mazes_the_path_is_valid_and_no_shorter_than_the_shortest() {
        for seed in 0..3 {
            let params: Vec<(String, f64)> =
                [("cols", 5.0), ("rows", 4.0), ("seed", f64::from(seed))]
                    .iter()
                    .map(|&(k, v)| (k.to_string(), v))
                    .collect();
            let s = crate::scenario::presets::generate("maze", &params).unwrap();
            let e = for_scenario(&s).unwrap();
            assert_eq!(e.status, Status::Reached, "seed {seed}");
            let world = s.world();
            for w in e.path.windows(2) {
                assert!(world.segment_clear(w[0], w[1], s.robot.radius), "{w:?}");
            }
            let gs = e.grid_shortest.unwrap();
            assert!(e.length >= gs * (1.0 - 1e-5), "{} < {gs}", e.length);
            let shortest = crate::analysis::shortest::for_scenario(&s).unwrap().length;
            assert!(gs >= shortest * (1.0 - 1e-4), "{gs} < {shortest}");
            // A perfect maze's corridors are found by sensing.
            assert!(e.repairs > 0 && e.sensed < e.nodes);
        }
    }

    #[test]
    fn bad_input_is_refused() {
        let world = World::new(&[wall([3.0, -1.0], [4.0, 1.0])], None);
        let o = Point2::new(0.0, 0.0);
        let nan = Point2::new(f64::NAN, 0.0);
        assert!(explore(&world, nan, o, R, 1.0, &limits()).is_none());
        // A goal inside the wall.
        assert!(explore(&world, o, Point2::new(3.5, 0.0), R, 1.0, &limits()).is_none());
        assert!(explore(&world, o, Point2::new(8.0, 0.0), f64::NAN, 1.0, &limits()).is_none());
    }
}
