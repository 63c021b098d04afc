//! TangentBug (I. Kamon, E. Rivlin and E. Rimon, "A new range-sensor based
//! globally convergent navigation algorithm for mobile robots", ICRA 1996;
//! Int. J. Robotics Research 17(9), 1998): motion to the goal through the
//! endpoints of the obstacles the range sensor sees, and boundary
//! following with the `d_followed` / `d_reach` leave rule.
//!
//! Localised and given a full range scan ([`Scanned`]: the true pose, the
//! goal, and [`SCAN_RAYS`](crate::sensor::SCAN_RAYS) rays within the
//! sensing range R, plus the ray along the goal bearing).
//!
//! # Behaviour
//!
//! With `x` the robot, `T` the goal, `d = |x − T|`, `F` the free range
//! along the goal bearing (capped at R):
//!
//! - **Motion to goal** (mode 0). If the goal ray is free up to the goal or
//!   to R (`F ≥ min(d, R)`) the robot heads for the goal. Otherwise it
//!   looks at the *discontinuities* of the scan: the last point of an
//!   obstacle seen by a ray whose neighbour sees nothing within R, or sees
//!   something at least [`JUMP`] farther. For each, the subgoal `O` is the
//!   point twice the follow distance past the obstacle's edge, towards the
//!   neighbouring (free side) ray; the robot heads for the `O`
//!   minimising the heuristic distance `|x − O| + |O − T|`, pushed away from
//!   an obstacle closer than the follow distance. When the heuristic
//!   distance of the best subgoal grows above its smallest value since the
//!   last leave (the robot is in a local minimum), or nothing is visible
//!   past a blocking obstacle, it switches to boundary following, on the
//!   side of the chosen subgoal (left of the goal direction: turning left).
//!   The rays are lines and the robot a disc: when an obstacle within the
//!   follow distance lies across the chosen direction (a corner beside the
//!   ray) it switches to boundary following too, keeping that obstacle on
//!   the side it lies on.
//! - **Boundary following** (mode 1): `d_followed` is the smallest distance
//!   to the goal of any point of the followed obstacle the scan has shown
//!   since the switch (the followed obstacle in a scan: the run of
//!   neighbouring rays without a [`JUMP`] between them around the ray
//!   nearest the closest-obstacle vector); `d_reach` is the smallest distance to the goal of a
//!   point of the visible region (each ray's obstacle point, or, for a ray
//!   meeting nothing, its point at `R − follow_distance`). Leave (mode 0)
//!   when `d_reach < d_followed − leave_margin` — free space closer to the
//!   goal than anything on the obstacles seen — and moving towards the goal
//!   is free of the closest obstacle, into the **transition** (mode 2):
//!   head for the visible point that gave `d_reach` until the robot is
//!   closer to the goal than `d_followed` (then motion to goal), or back to
//!   boundary following if an obstacle within the follow distance blocks
//!   the way. Coming back, without leaving, to the
//!   point where the robot first came within the follow distance after the
//!   switch: **unreachable**.
//!
//! Telemetry channels: `mode` (0 motion to goal, 1 boundary following, 2
//! transition), `goal_distance` (m), `heuristic` (the best
//! subgoal's `|x − O| + |O − T|`, m, NaN when heading straight for the
//! goal or following), `d_followed` (m, NaN in motion to goal), `d_reach`
//! (m, NaN outside boundary following), `subgoal_x`, `subgoal_y` (the
//! chosen subgoal, or the transition's target, world frame, m, NaN when
//! there is none), `discontinuities` (how many subgoal candidates the last
//! scan showed: one per side of an edge, so an obstacle seen by a single
//! ray counts twice) and `disc0_x`, `disc0_y`, … `disc5_x`, `disc5_y`: the
//! positions (world frame, m) of the last scan's discontinuity points —
//! the obstacle point at the end of each edge ray, each point once — the
//! [`SHOWN_DISCONTINUITIES`] nearest the goal, nearest first, NaN in the
//! slots beyond how many there are. They are recorded in every mode (the
//! scan is taken in every mode), whereas the subgoal is chosen only in
//! motion to goal.

use nalgebra::{Point2, Vector2};
use rand_chacha::ChaCha8Rng;

use crate::control::boundary::{self, Circuit, Pilot, Sensed};
use crate::control::bug2::{Params, Side};
use crate::control::{Controller, Decision, Scanned};
use crate::error::ScenarioError;
use crate::geometry::cross;
use crate::math;

/// Smallest jump between the ranges of neighbouring rays (m) that counts
/// as a discontinuity.
pub const JUMP: f64 = 0.5;

/// How much the best heuristic distance must exceed its smallest value
/// (m) to count as a local minimum.
pub const MINIMUM_SLACK: f64 = 0.01;

/// How many discontinuity points the telemetry carries (the ones nearest
/// the goal): channels `disc0_x`, `disc0_y` to `disc5_x`, `disc5_y`.
pub const SHOWN_DISCONTINUITIES: usize = 6;

/// Telemetry channel names of [`TangentBug`].
pub const CHANNELS: &[&str] = &[
    "mode",
    "goal_distance",
    "heuristic",
    "d_followed",
    "d_reach",
    "subgoal_x",
    "subgoal_y",
    "discontinuities",
    "disc0_x",
    "disc0_y",
    "disc1_x",
    "disc1_y",
    "disc2_x",
    "disc2_y",
    "disc3_x",
    "disc3_y",
    "disc4_x",
    "disc4_y",
    "disc5_x",
    "disc5_y",
];

/// Where the discontinuity channels start in [`CHANNELS`].
const FIRST_DISC: usize = 8;
const _: () = assert!(FIRST_DISC + 2 * SHOWN_DISCONTINUITIES == CHANNELS.len());

/// The boundary-following episode in progress.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Follow {
    side: Side,
    /// Where the robot first came to the follow distance: the point a
    /// full circuit returns to.
    start: Option<Circuit>,
    d_followed: f64,
    d_reach: f64,
}

/// The transition after a leave (Kamon, Rivlin and Rimon 1998, section
/// 3): the robot heads for the visible point `target` that gave `d_reach`
/// until it is closer to the goal than the `d_followed` it left with.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Transition {
    target: Point2<f64>,
    d_followed: f64,
}

/// The TangentBug controller (name `tangent-bug`).
#[derive(Clone, Debug)]
pub struct TangentBug {
    params: Params,
    pilot: Pilot,
    follow: Option<Follow>,
    transition: Option<Transition>,
    best_heuristic: f64,
    goal_distance: f64,
    heuristic: f64,
    subgoal: Option<Point2<f64>>,
    discontinuities: usize,
    /// The last scan's discontinuity points nearest the goal, nearest
    /// first (world frame, m).
    shown: [Option<Point2<f64>>; SHOWN_DISCONTINUITIES],
}

/// One discontinuity of a scan, seen from one side.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Candidate {
    /// The subgoal just past the edge (world frame, m).
    subgoal: Point2<f64>,
    /// The obstacle point at the end of the edge ray (world frame, m).
    edge: Point2<f64>,
    /// The edge ray's index in the scan.
    ray: usize,
}

/// The subgoals of one scan: world-frame points just past each
/// discontinuity, twice the follow distance towards the free side.
fn subgoals(input: &Scanned, params: &Params) -> Vec<Candidate> {
    let ranges = &input.scan.ranges;
    let n = ranges.len();
    // `rotate` by the heading, its sine and cosine taken once.
    let turn = math::sin_cos(input.truth.heading);
    let x = input.truth.position;
    let mut out = Vec::new();
    for i in 0..n {
        let r = ranges[i];
        if !r.is_finite() {
            continue;
        }
        for j in [(i + 1) % n, (i + n - 1) % n] {
            let other = ranges[j];
            let edge = !other.is_finite() || other - r >= JUMP;
            if edge && r > params.radius {
                // Past the edge, on the free side, by twice the follow
                // distance, so that heading there clears the corner.
                let (ui, uj) = (input.scan.direction(i), input.scan.direction(j));
                let aside = (uj - ui).try_normalize(0.0).unwrap_or(uj);
                let o = ui * r + aside * (2.0 * params.follow_distance);
                out.push(Candidate {
                    subgoal: x + math::rotate_by(turn, o),
                    edge: x + math::rotate_by(turn, ui * r),
                    ray: i,
                });
            }
        }
    }
    out
}

/// The distinct edge points of `candidates` nearest `goal`, nearest first
/// (ties by ray index), at most [`SHOWN_DISCONTINUITIES`]: the first of a
/// stable sort by (distance, ray) with each ray's point once, kept by
/// insertion instead of sorting them all. A ray's candidates (one per side
/// of its edge, the same point) come one after the other, as [`subgoals`]
/// gives them.
fn nearest_edges(
    candidates: &[Candidate],
    goal: Point2<f64>,
) -> [Option<Point2<f64>>; SHOWN_DISCONTINUITIES] {
    const N: usize = SHOWN_DISCONTINUITIES;
    let after = |x: &(f64, usize, Point2<f64>), y: &(f64, usize, Point2<f64>)| {
        x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).is_gt()
    };
    let mut kept = [(0.0, 0, Point2::origin()); N];
    let mut len = 0;
    let mut last_ray = None;
    for c in candidates {
        if last_ray == Some(c.ray) {
            continue;
        }
        last_ray = Some(c.ray);
        let e = ((goal - c.edge).norm(), c.ray, c.edge);
        let mut j = if len < N {
            len += 1;
            len - 1
        } else if after(&kept[N - 1], &e) {
            N - 1
        } else {
            continue;
        };
        kept[j] = e;
        while j > 0 && after(&kept[j - 1], &kept[j]) {
            kept.swap(j - 1, j);
            j -= 1;
        }
    }
    let mut out = [None; N];
    for (slot, e) in out.iter_mut().zip(&kept[..len]) {
        *slot = Some(e.2);
    }
    out
}

impl TangentBug {
    /// Builds the controller.
    ///
    /// # Errors
    /// As [`Bug2::new`](crate::control::bug2::Bug2::new).
    pub fn new(params: Params) -> Result<TangentBug, ScenarioError> {
        crate::control::bug2::Bug2::new(Side::Left, params)?;
        Ok(TangentBug {
            params,
            pilot: Pilot::default(),
            follow: None,
            transition: None,
            best_heuristic: f64::INFINITY,
            goal_distance: f64::NAN,
            heuristic: f64::NAN,
            subgoal: None,
            discontinuities: 0,
            shown: [None; SHOWN_DISCONTINUITIES],
        })
    }

    /// The scan's distances to the goal (m): `(followed, d_reach)`, the
    /// smallest distance of a point the scan sees on the followed obstacle
    /// (the run of neighbouring rays, without a [`JUMP`] between them,
    /// that holds the ray nearest the closest-obstacle direction), and the
    /// smallest distance of a point of the visible region (each ray's end:
    /// its obstacle point, or a point `R − follow_distance` along a ray
    /// that meets nothing, where this robot can still go).
    fn distances(&self, input: &Scanned) -> (f64, f64, Point2<f64>) {
        let p = &self.params;
        let turn = math::sin_cos(input.truth.heading);
        let x = input.truth.position;
        let goal = input.truth.goal;
        let scan = &input.scan;
        let n = scan.ranges.len();
        let point = |range: f64, u: Vector2<f64>| {
            let reach = if range.is_finite() {
                range
            } else {
                (p.range - p.follow_distance).max(0.0)
            };
            x + math::rotate_by(turn, u * reach)
        };
        let end = |range: f64, u: Vector2<f64>| (goal - point(range, u)).norm();
        let mut reach_point = point(scan.goal_range, input.percept.goal_bearing);
        let mut d_reach = (goal - reach_point).norm();
        for (i, &range) in scan.ranges.iter().enumerate() {
            let q = point(range, scan.direction(i));
            let dq = (goal - q).norm();
            if dq < d_reach {
                d_reach = dq;
                reach_point = q;
            }
        }
        // The followed obstacle's run of rays, grown both ways from the ray
        // nearest the closest obstacle.
        let mut followed = f64::INFINITY;
        if let (Some(r), true) = (input.percept.obstacle, n > 0) {
            let angle = math::atan2(r.y, r.x).rem_euclid(std::f64::consts::TAU);
            let first = ((angle / std::f64::consts::TAU * n as f64).round() as usize) % n;
            let connected = |a: usize, b: usize| {
                let (ra, rb) = (scan.ranges[a], scan.ranges[b]);
                ra.is_finite() && rb.is_finite() && (ra - rb).abs() < JUMP
            };
            if scan.ranges[first].is_finite() {
                followed = end(scan.ranges[first], scan.direction(first));
                for step in [1, n - 1] {
                    let mut i = first;
                    for _ in 1..n {
                        let j = (i + step) % n;
                        if !connected(i, j) {
                            break;
                        }
                        followed = followed.min(end(scan.ranges[j], scan.direction(j)));
                        i = j;
                    }
                }
            }
        }
        (followed, d_reach, reach_point)
    }
}

impl Controller for TangentBug {
    type Input = Scanned;

    fn name(&self) -> &'static str {
        "tangent-bug"
    }

    fn channels(&self) -> &'static [&'static str] {
        CHANNELS
    }

    fn step(&mut self, input: &Scanned, _rng: &mut ChaCha8Rng) -> Decision {
        let p = self.params;
        let pos = input.truth.position;
        let goal = input.truth.goal;
        let Sensed {
            local, previous, ..
        } = self
            .pilot
            .sense(&input.percept, &input.truth, p.range, p.dt);
        let d = local.goal_distance;
        self.goal_distance = d;
        let free = input.scan.goal_range.min(p.range);
        let candidates = subgoals(input, &p);
        self.discontinuities = candidates.len();
        self.shown = nearest_edges(&candidates, goal);
        self.heuristic = f64::NAN;
        self.subgoal = None;

        let (followed, d_reach, reach_point) = self.distances(input);
        // The transition after a leave: towards the point that gave
        // d_reach until the robot is closer to the goal than d_followed.
        if let Some(t) = self.transition {
            if d < t.d_followed - p.leave_margin {
                self.transition = None;
                self.best_heuristic = f64::INFINITY;
            } else if boundary::hits(local.f, local.rho, t.target - pos, d, &p) {
                // Blocked on the way: follow on, remembering d_followed.
                self.transition = None;
                let side = match local.r {
                    Some(r) if cross(t.target - pos, r) > 0.0 => Side::Right,
                    _ => Side::Left,
                };
                self.follow = Some(Follow {
                    side,
                    start: None,
                    d_followed: t.d_followed.min(followed),
                    d_reach,
                });
            }
        }
        if let Some(follow) = self.follow.as_mut() {
            follow.d_followed = follow.d_followed.min(followed);
            if follow.start.is_none() && local.rho <= p.follow_distance + p.return_tolerance {
                follow.start = Some(Circuit::new(pos));
            }
            follow.d_reach = d_reach;
            if d_reach < follow.d_followed - p.leave_margin && local.goal_side_free() {
                self.transition = Some(Transition {
                    target: reach_point,
                    d_followed: follow.d_followed,
                });
                self.follow = None;
                self.best_heuristic = f64::INFINITY;
            } else if follow
                .start
                .as_mut()
                .is_some_and(|c| c.returned(previous, pos, self.pilot.longest_step(), &p))
            {
                return Decision::Unreachable;
            }
        }

        let mut target = self.transition.map(|t| t.target - pos);
        if self.follow.is_none() && self.transition.is_none() {
            let goal_in_view = free >= d.min(p.range);
            if goal_in_view {
                self.best_heuristic = self.best_heuristic.min(d);
                target = Some(local.g);
            } else {
                let best = candidates
                    .iter()
                    .map(|c| c.subgoal)
                    .map(|o| (o, (o - pos).norm() + (goal - o).norm()))
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                match best {
                    Some((o, h)) if h <= self.best_heuristic + MINIMUM_SLACK => {
                        self.best_heuristic = self.best_heuristic.min(h);
                        self.heuristic = h;
                        self.subgoal = Some(o);
                        target = Some(o - pos);
                    }
                    _ => {
                        // Local minimum, or nothing visible past the obstacle:
                        // follow it on the side of the best subgoal.
                        let side = match best {
                            Some((o, _)) if cross(local.g, o - pos) < 0.0 => Side::Right,
                            _ => Side::Left,
                        };
                        self.follow = Some(Follow {
                            side,
                            start: None,
                            d_followed: followed,
                            d_reach,
                        });
                    }
                }
            }
        }

        // The goal ray and the scan's rays are lines, the robot a disc: an
        // obstacle within the follow distance across the chosen direction
        // (a corner beside the ray) blocks the motion to goal, which then
        // gives way to boundary following, keeping that obstacle on the
        // side it lies on (without this the robot pushed into the corner
        // for ever, every step clipped).
        if let (None, Some(t)) = (self.follow, target) {
            if boundary::hits(local.f, local.rho, t, d, &p) {
                let side = match local.r {
                    Some(r) if cross(t, r) > 0.0 => Side::Right,
                    _ => Side::Left,
                };
                self.follow = Some(Follow {
                    side,
                    start: None,
                    d_followed: followed,
                    d_reach,
                });
                target = None;
            }
        }

        let direction = match (self.follow, target) {
            (Some(f), _) => self.pilot.follow(f.side, &local, &p),
            (None, Some(t)) => boundary::towards(t, local.f, local.rho, &p),
            (None, None) => local.g,
        };
        self.pilot.drive(direction, &p)
    }

    fn telemetry(&self, out: &mut [f64]) {
        let nan = f64::NAN;
        let (mode, d_followed, d_reach) = match (self.follow, self.transition) {
            (Some(f), _) => (1.0, f.d_followed, f.d_reach),
            (None, Some(t)) => (2.0, t.d_followed, nan),
            (None, None) => (0.0, nan, nan),
        };
        let subgoal = self.subgoal.or(self.transition.map(|t| t.target));
        let (sx, sy) = subgoal.map_or((nan, nan), |o| (o.x, o.y));
        let values = [
            mode,
            self.goal_distance,
            self.heuristic,
            d_followed,
            d_reach,
            sx,
            sy,
            self.discontinuities as f64,
        ];
        for (slot, value) in out.iter_mut().zip(values) {
            *slot = value;
        }
        let points = self
            .shown
            .iter()
            .flat_map(|p| p.map_or([nan, nan], |p| [p.x, p.y]));
        for (slot, value) in out.iter_mut().skip(FIRST_DISC).zip(points) {
            *slot = value;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_edges_are_the_sorted_ones() {
        // The sort and dedup `nearest_edges` stands for, on candidate sets
        // with rays on both sides of an edge, equal distances on different
        // rays, fewer and more than the slots, and NaN.
        let reference = |candidates: &[Candidate], goal: Point2<f64>| {
            let mut edges: Vec<(f64, usize, Point2<f64>)> = candidates
                .iter()
                .map(|c| ((goal - c.edge).norm(), c.ray, c.edge))
                .collect();
            edges.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            edges.dedup_by_key(|e| e.1);
            let mut out = [None; SHOWN_DISCONTINUITIES];
            for (slot, e) in out.iter_mut().zip(edges) {
                *slot = Some(e.2);
            }
            out
        };
        let mut draw = crate::xorshift64(0x2545_f491_4f6c_dd1d);
        let mut next = move |n: u64| draw() % n;
        let goal = Point2::new(0.0, 0.0);
        for round in 0..2000 {
            // As a scan gives them: rays in order, each with no edge, or
            // an edge on one side or both (the same point twice).
            let rays = 1 + next(36) as usize;
            let mut candidates = Vec::new();
            for ray in 0..rays {
                // One point per ray, on a few circles round the goal:
                // equal distances on different rays.
                let (r, a) = (1.0 + (ray % 4) as f64, ray as f64 * 0.17);
                let edge = if round % 97 == 0 && ray == 0 {
                    Point2::new(f64::NAN, 0.0)
                } else {
                    Point2::new(r * math::cos(a), r * math::sin(a))
                };
                for _ in 0..next(3) {
                    candidates.push(Candidate {
                        subgoal: edge,
                        edge,
                        ray,
                    });
                }
            }
            let (got, want) = (
                nearest_edges(&candidates, goal),
                reference(&candidates, goal),
            );
            let bits = |e: [Option<Point2<f64>>; SHOWN_DISCONTINUITIES]| {
                e.map(|p| p.map(|p| (p.x.to_bits(), p.y.to_bits())))
            };
            assert_eq!(bits(got), bits(want), "{candidates:?}");
        }
    }
}
