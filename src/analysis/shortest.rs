//! The shortest collision-free path of the robot's disc in the continuous
//! world: the yardstick of the success benchmark (path length ÷ shortest,
//! and a step budget of a multiple of it) and of the page's "try to trap
//! it" comparison.
//!
//! # Method
//!
//! 1. **A\* on a clearance grid** (the `pathfinding` crate's [`astar`]): a
//!    square grid of spacing `h` anchored at the start, 8-connected, over
//!    the arena (or the obstacles' box plus 3 m without one). A node is free
//!    when [`World::clearance`] is at least `radius + h/√2`: clearance is
//!    1-Lipschitz, so then every point of every edge to a free neighbour is
//!    at least `radius` clear, and the grid path is itself a valid path for
//!    the disc. The start joins the grid by exact swept-disc tests
//!    ([`World::segment_clear`]), and the goal is reached from any node
//!    within 1.5 `h` of it that sees it. Known clearance bounds are
//!    propagated to neighbours (a node at clearance `c` makes one `δ` away
//!    at least `c − δ` clear) so open space costs few queries.
//! 2. **String pulling**: from each kept vertex, the last of the run of
//!    following vertices it sees (exact swept-disc test) becomes the next.
//! 3. **Relaxation** (`relax`): passes that drop a vertex whose
//!    neighbours see each other, move each other vertex as far as it can
//!    go (bisection) towards the chord of its neighbours while both of its
//!    segments stay clear (`|a − v| + |v − b|` is convex along that move, so
//!    it shortens the path), and cut each corner (a vertex becomes two on
//!    its segments, as far from it as a clear cut allows: the triangle
//!    inequality shortens the path). A vertex pressed against an obstacle
//!    splits and wraps it, and the polyline converges towards the taut
//!    string (segments tangent to the obstacles inflated by `radius`, arcs
//!    approximated by ever shorter chords, at most [`MAX_VERTICES`]
//!    vertices).
//!
//! The answer is the length of a path that is valid for the disc (every
//! segment is checked with [`World::segment_clear`] at `radius`), so it is
//! never shorter than the true optimum; `tests/shortest.rs` measures how
//! much longer it is on worlds with known answers: exact for a straight
//! line; around discs of radius 0.4–2.5 m and through a gap in a wall,
//! 0.0007–0.002 % longer than the closed-form taut string with the default
//! limits (the test allows 0.02 %).
//!
//! # Limits
//!
//! The grid spacing is [`Limits::spacing`] (default 0.05 m), coarsened so
//! the grid holds at most [`Limits::max_cells`] nodes (default 250 000: an
//! arena of 25 m × 25 m at 0.05 m, 100 m × 100 m at 0.2 m). A passage whose
//! free band (width less `2·radius`) is narrower than about `2.4 h` may be
//! missed, and then no path is returned: `None` means "not found at this
//! resolution", not "unreachable" (a goal or start closer than
//! `radius + h/√2` to an obstacle can have the same effect). The work is
//! bounded by the node count and [`MAX_VERTICES`]: measured in a release
//! build on a loaded 2-core machine, 0.03 s for the default maze, 0.2–0.5 s
//! for the largest generated worlds (16 × 16 maze of 4 m cells, 6-turn
//! spiral, 4 × 6 nested rooms).
//!
//! The length is measured to the goal point itself; a run counts as
//! reached within the scenario's `goal_tolerance`, so a robot's path can be
//! up to that much shorter.

use nalgebra::Point2;
use pathfinding::directed::astar::astar;

use crate::scenario::Scenario;
use crate::world::World;

/// Extra clearance (m) kept while relaxing.
const SLACK: f64 = 1e-9;

/// Resolution and size limits of [`shortest_path`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Finest grid spacing (m, > 0).
    pub spacing: f64,
    /// Most grid nodes; the spacing is coarsened to stay within it.
    pub max_cells: usize,
    /// Most relaxation passes over the path.
    pub passes: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            spacing: 0.05,
            max_cells: 250_000,
            passes: 60,
        }
    }
}

/// A collision-free path for a disc.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    /// Its vertices, from the start to the goal (world frame, m).
    pub points: Vec<Point2<f64>>,
    /// Its length (m).
    pub length: f64,
    /// Grid spacing used (m).
    pub spacing: f64,
}

/// Length (m) of a polyline.
fn polyline_length(points: &[Point2<f64>]) -> f64 {
    points.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// Whether `start` and `goal` are finite, `radius` is finite and ≥ 0, and
/// both points are clear of `world` by more than `radius`: what the grid
/// searches here and in [`crate::analysis::explorer`] need of their input.
pub(super) fn endpoints_clear(
    world: &World,
    start: Point2<f64>,
    goal: Point2<f64>,
    radius: f64,
) -> bool {
    let finite = start
        .coords
        .iter()
        .chain(goal.coords.iter())
        .all(|c| c.is_finite());
    if !finite || !radius.is_finite() || radius < 0.0 {
        return false;
    }
    if world.clearance(start) <= radius || world.clearance(goal) <= radius {
        return false;
    }
    true
}

/// The shortest path found for the scenario's robot (its radius) from its
/// start to its goal, with the default [`Limits`]; `None` when the grid
/// finds none (see the module docs) or the scenario has non-finite
/// coordinates.
pub fn for_scenario(s: &Scenario) -> Option<Path> {
    let mut world = s.world();
    // Stacked copies of an obstacle cost as one; every answer the same.
    world.merge_copies();
    shortest_path(
        &world,
        s.start_point(),
        s.goal_point(),
        s.robot.radius,
        &Limits::default(),
    )
}

/// The shortest path found for a disc of `radius` (m) from `start` to
/// `goal` in `world` (see the module docs for the method, its error and
/// its limits). `None` when none is found, when start or goal are not
/// clear by `radius`, or for non-finite input.
pub fn shortest_path(
    world: &World,
    start: Point2<f64>,
    goal: Point2<f64>,
    radius: f64,
    limits: &Limits,
) -> Option<Path> {
    if !endpoints_clear(world, start, goal, radius) {
        return None;
    }
    if world.segment_clear(start, goal, radius) {
        return Some(Path {
            points: vec![start, goal],
            length: (goal - start).norm(),
            spacing: 0.0,
        });
    }
    let (h, raw) = grid_path(world, start, goal, radius, limits)?;
    let pulled = string_pull(world, &raw, radius);
    // Relaxed 1 nm clear of the obstacles, so a sub-segment of a checked
    // segment stays clear after rounding (relaxation drives segments to
    // exact tangency).
    let relaxed = relax(world, pulled, radius + SLACK, limits.passes);
    // Every segment is valid by construction; checked again because the
    // answer is a guarantee (fall back on the grid path, valid by the
    // Lipschitz argument).
    let points = if relaxed
        .windows(2)
        .all(|w| world.segment_clear(w[0], w[1], radius))
    {
        relaxed
    } else {
        raw
    };
    Some(Path {
        length: polyline_length(&points),
        points,
        spacing: h,
    })
}

/// Integer edge costs for A\* (µm), straight and diagonal.
fn costs(h: f64) -> (u64, u64) {
    let straight = (h * 1e6).round().max(1.0) as u64;
    let diagonal = (h * std::f64::consts::SQRT_2 * 1e6).round().max(1.0) as u64;
    (straight, diagonal)
}

/// The clearance grid of [`shortest_path`] (module docs, step 1): square,
/// of spacing `h`, anchored at the start, over the arena (or the
/// obstacles' box plus 3 m without one). The planner yardstick
/// ([`crate::analysis::explorer`]) works on the same grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Grid {
    /// Spacing (m).
    pub h: f64,
    /// The start's node (the grid's origin).
    pub origin: (usize, usize),
    /// Nodes across and down.
    pub ni: usize,
    pub nj: usize,
    /// The start (world frame, m): node `origin` sits on it.
    pub start: Point2<f64>,
    /// Clearance (m) a node needs to be free: `radius + h/√2`.
    pub need: f64,
}

impl Grid {
    /// The grid for a disc of `radius` from `start` to `goal` in `world`
    /// with `limits`; `None` when it cannot be built (non-finite extent or
    /// spacing, or more than twice `limits.max_cells` nodes).
    pub fn new(
        world: &World,
        start: Point2<f64>,
        goal: Point2<f64>,
        radius: f64,
        limits: &Limits,
    ) -> Option<Grid> {
        let (lo, hi) = match world.bounds() {
            Some(b) => (b.min, b.max),
            None => {
                let mut lo = [start.x.min(goal.x), start.y.min(goal.y)];
                let mut hi = [start.x.max(goal.x), start.y.max(goal.y)];
                for o in world.obstacles() {
                    let (a, b) = crate::world::motion::shape_box(o);
                    for k in 0..2 {
                        lo[k] = lo[k].min(a[k]);
                        hi[k] = hi[k].max(b[k]);
                    }
                }
                ([lo[0] - 3.0, lo[1] - 3.0], [hi[0] + 3.0, hi[1] + 3.0])
            }
        };
        let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
        if !area.is_finite() || !limits.spacing.is_finite() || limits.spacing <= 0.0 {
            return None;
        }
        let h = limits
            .spacing
            .max((area / limits.max_cells.max(1) as f64).sqrt());
        // Node (i, j) sits at start + h·(i − i0, j − j0), 0 ≤ i < ni.
        let i0 = ((start.x - lo[0]) / h).floor().max(0.0) as usize;
        let j0 = ((start.y - lo[1]) / h).floor().max(0.0) as usize;
        let ni = i0 + ((hi[0] - start.x) / h).floor().max(0.0) as usize + 1;
        let nj = j0 + ((hi[1] - start.y) / h).floor().max(0.0) as usize + 1;
        if ni.saturating_mul(nj) > 2 * limits.max_cells.max(1) {
            return None;
        }
        Some(Grid {
            h,
            origin: (i0, j0),
            ni,
            nj,
            start,
            need: radius + h * std::f64::consts::FRAC_1_SQRT_2,
        })
    }

    /// Node `(i, j)`'s position.
    pub fn at(&self, (i, j): (usize, usize)) -> Point2<f64> {
        Point2::new(
            self.start.x + (i as f64 - self.origin.0 as f64) * self.h,
            self.start.y + (j as f64 - self.origin.1 as f64) * self.h,
        )
    }

    /// Integer edge costs (µm), straight and diagonal.
    pub fn costs(&self) -> (u64, u64) {
        costs(self.h)
    }

    /// Whether the path may end at node position `p`: within 1.5 `h` of
    /// the goal, with the straight segment to it clear for the disc.
    pub fn joins_goal(
        &self,
        world: &World,
        p: Point2<f64>,
        goal: Point2<f64>,
        radius: f64,
    ) -> bool {
        (p - goal).norm() <= 1.5 * self.h && world.segment_clear(p, goal, radius)
    }
}

/// A\* over the clearance grid: the grid spacing and the path's vertices
/// (start, grid nodes, goal).
fn grid_path(
    world: &World,
    start: Point2<f64>,
    goal: Point2<f64>,
    radius: f64,
    limits: &Limits,
) -> Option<(f64, Vec<Point2<f64>>)> {
    let grid = Grid::new(world, start, goal, radius, limits)?;
    let Grid {
        h,
        origin,
        ni,
        nj,
        need,
        ..
    } = grid;
    let (i0, j0) = origin;
    let at = |n: (usize, usize)| grid.at(n);
    // Lower bounds on each node's clearance (NaN: not known yet).
    let mut bound = vec![f64::NAN; ni * nj];
    let (cs, cd) = costs(h);
    let gi = ((goal.x - start.x) / h).round() + i0 as f64;
    let gj = ((goal.y - start.y) / h).round() + j0 as f64;
    let octile = |&(i, j): &(usize, usize)| {
        let dx = (i as f64 - gi).abs() as u64;
        let dy = (j as f64 - gj).abs() as u64;
        let (a, b) = if dx > dy { (dx, dy) } else { (dy, dx) };
        (a - b) * cs + b * cd
    };
    let successors = |&(i, j): &(usize, usize)| {
        let here = at((i, j));
        let c = if (i, j) == origin {
            world.clearance(here)
        } else {
            bound.get(j * ni + i).copied().unwrap_or(f64::NAN)
        };
        let mut out: Vec<((usize, usize), u64)> = Vec::with_capacity(8);
        for (a, b, diagonal) in crate::geometry::lattice_neighbours(i, j, ni, nj) {
            let step = if diagonal {
                h * std::f64::consts::SQRT_2
            } else {
                h
            };
            let Some(slot) = bound.get_mut(b * ni + a) else {
                continue;
            };
            if slot.is_nan() || *slot < need {
                let inherited = c - step;
                *slot = if inherited >= need && slot.is_nan() {
                    inherited
                } else if slot.is_nan() {
                    world.clearance(at((a, b)))
                } else {
                    *slot
                };
            }
            if *slot < need {
                continue;
            }
            // The start may sit closer to an obstacle than a grid node
            // must: its edges are tested exactly.
            if (i, j) == origin && c < need && !world.segment_clear(here, at((a, b)), radius) {
                continue;
            }
            out.push(((a, b), if diagonal { cd } else { cs }));
        }
        out
    };
    let success = |n: &(usize, usize)| grid.joins_goal(world, at(*n), goal, radius);
    let (nodes, _) = astar(&origin, successors, octile, success)?;
    let mut points: Vec<Point2<f64>> = nodes.into_iter().map(at).collect();
    if let Some(first) = points.first_mut() {
        *first = start;
    }
    points.push(goal);
    Some((h, points))
}

/// Greedy string pulling: from each kept vertex, the last vertex of the run
/// of later vertices it sees becomes the next.
fn string_pull(world: &World, points: &[Point2<f64>], radius: f64) -> Vec<Point2<f64>> {
    let Some(&first) = points.first() else {
        return Vec::new();
    };
    let mut out = vec![first];
    let mut i = 0;
    while i + 1 < points.len() {
        // Walk on while the vertex stays visible (linear in the path's
        // length; relaxation does the rest).
        let mut next = i + 1;
        while next + 1 < points.len() && world.segment_clear(points[i], points[next + 1], radius) {
            next += 1;
        }
        out.push(points[next]);
        i = next;
    }
    out
}

/// Most vertices corner cutting may create.
pub const MAX_VERTICES: usize = 4000;

/// Bisection steps of each vertex move.
const BISECT: usize = 8;

/// Largest `s` in [0, `max`] (bisection) for which `ok(s)` holds, or 0.
fn bisect(max: f64, ok: impl Fn(f64) -> bool) -> f64 {
    if ok(max) {
        return max;
    }
    let (mut lo, mut hi) = (0.0_f64, max);
    for _ in 0..BISECT {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Shortens a valid path while keeping it valid (see the module docs), for
/// at most `passes` passes or until a pass gains less than [`MIN_GAIN`]. Each
/// pass drops vertices whose neighbours see each other, moves every other
/// vertex as far as it can go towards its neighbours' chord, then cuts
/// every corner: vertex `v` between `a` and `b` becomes `v + s(a − v)` and
/// `v + s(b − v)` for the largest `s ≤ ½` whose cut is clear. Every step
/// shortens the path (triangle inequality, convexity), and the cuts let a
/// vertex pressed against an obstacle split and wrap it, so the polyline
/// converges towards the taut string.
fn relax(world: &World, points: Vec<Point2<f64>>, radius: f64, passes: usize) -> Vec<Point2<f64>> {
    let mut path = points;
    let clear = |a: Point2<f64>, b: Point2<f64>| world.segment_clear(a, b, radius);
    let mut length = polyline_length(&path);
    for _ in 0..passes {
        let mut i = 1;
        while i + 1 < path.len() {
            let (a, v, b) = (path[i - 1], path[i], path[i + 1]);
            if clear(a, b) {
                path.remove(i);
                continue;
            }
            // Towards the foot of the perpendicular from v on a–b.
            let ab = b - a;
            let len2 = ab.norm_squared();
            let t = if len2 > 0.0 {
                ((v - a).dot(&ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let target = a + ab * t;
            let s = bisect(1.0, |s| {
                let q = v + (target - v) * s;
                clear(a, q) && clear(q, b)
            });
            if s > 0.0 {
                path[i] = v + (target - v) * s;
            }
            i += 1;
        }
        if path.len() < MAX_VERTICES {
            let mut cut = Vec::with_capacity(2 * path.len());
            if let Some(&first) = path.first() {
                cut.push(first);
            }
            for w in path.windows(3) {
                let (a, v, b) = (w[0], w[1], w[2]);
                let s = if cut.len() + path.len() < MAX_VERTICES {
                    bisect(0.5, |s| clear(v + (a - v) * s, v + (b - v) * s))
                } else {
                    0.0
                };
                let (p, q) = (v + (a - v) * s, v + (b - v) * s);
                if (p - v).norm() + (q - v).norm() - (q - p).norm() > MIN_GAIN {
                    cut.push(p);
                    cut.push(q);
                } else {
                    cut.push(v);
                }
            }
            if path.len() > 1 {
                if let Some(&last) = path.last() {
                    cut.push(last);
                }
            }
            path = cut;
        }
        let now = polyline_length(&path);
        let gained = length - now;
        length = now;
        if gained < MIN_GAIN {
            break;
        }
    }
    path
}

/// Least gain (m) of a corner cut, and of a relaxation pass to go on.
const MIN_GAIN: f64 = 1e-5;

#[cfg(test)]
#[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
mod tests {
    use super::*;
    use crate::scenario::Obstacle;

    #[test]
    fn costs_keep_the_octile_heuristic_admissible() {
        for h in [0.05, 0.07, 0.13, 1.0] {
            let (s, d) = costs(h);
            assert!(d < 2 * s && d > s);
            // A diagonal never costs more than its true length in µm + 1.
            assert!((d as f64 - h * std::f64::consts::SQRT_2 * 1e6).abs() <= 0.5);
        }
    }

    #[test]
    fn relax_straightens_a_detour_in_open_space() {
        let world = World::new(&[], None);
        let pts = vec![
            Point2::new(0.0, 0.0),
            Point2::new(1.0, 3.0),
            Point2::new(2.0, 0.0),
        ];
        let out = relax(&world, pts, 0.1, 10);
        assert!((polyline_length(&out) - 2.0).abs() < 1e-9, "{out:?}");
    }

    #[test]
    fn grid_path_is_valid_for_the_disc() {
        let wall = Obstacle::Rect {
            min: [4.0, -3.0],
            max: [5.0, 3.0],
        };
        let world = World::new(&[wall], None);
        let (h, raw) = grid_path(
            &world,
            Point2::new(0.0, 0.0),
            Point2::new(9.0, 0.0),
            0.1,
            &Limits::default(),
        )
        .unwrap();
        assert!(h >= 0.05);
        for w in raw.windows(2) {
            assert!(world.segment_clear(w[0], w[1], 0.1));
        }
    }
}
