//! Obstacle motion: the rigid pose of a moving obstacle as a deterministic
//! function of the simulated time.
//!
//! An obstacle's shape, as the scenario writes it, is its geometry at time
//! `t = 0` (for an oscillation: the centre of the oscillation). A
//! [`Motion`] maps a time `t` (s) to a [`Pose`], a rotation followed by a
//! translation (world frame, m), applied to every point of that shape:
//! - [`Motion::Linear`]: constant velocity, bouncing (elastic, per axis) off
//!   the walls of a box: the obstacle's bounding box stays inside the box;
//! - [`Motion::Waypoints`]: a closed loop through waypoints at a constant
//!   speed (the obstacle is translated by `path(t) − points[0]`);
//! - [`Motion::Oscillate`]: a sinusoidal oscillation along a direction,
//!   `amplitude · sin(2π t / period + phase)`;
//! - [`Motion::Rotate`]: a rotation about a point at a constant rate.
//!
//! Every pose is a closed-form function of `t` (no integration, no state),
//! computed with [`crate::math`] (libm), so the same scenario gives the same
//! poses natively and in wasm, and a pose at step `k` is computed from
//! `k · dt`, never accumulated. No motion has a random element: random
//! worlds come from seeded generators (`crate::scenario::presets`).

use nalgebra::{Point2, Vector2};
use serde::Serialize;

use super::{Bounds, Obstacle, Xy};
use crate::math;

/// The axis-aligned bounding box (lower corner, upper corner; m) of a shape
/// as written (at `t = 0`), surfaces included (a circle's radius, half a
/// wall's thickness). Empty point lists give an inverted box.
pub fn shape_box(o: &Obstacle) -> (Xy, Xy) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut take = |q: Xy, r: f64| {
        lo = [lo[0].min(q[0] - r), lo[1].min(q[1] - r)];
        hi = [hi[0].max(q[0] + r), hi[1].max(q[1] + r)];
    };
    match o {
        Obstacle::Polygon { points } => points.iter().for_each(|&q| take(q, 0.0)),
        Obstacle::Wall { points, thickness } => {
            points.iter().for_each(|&q| take(q, 0.5 * thickness));
        }
        Obstacle::Rect { min, max } => {
            take(*min, 0.0);
            take(*max, 0.0);
        }
        Obstacle::Circle { center, radius } => take(*center, *radius),
        Obstacle::Grid {
            origin,
            resolution,
            width,
            height,
            ..
        } => {
            let (min, max) = super::occupancy::extent(*origin, *resolution, *width, *height);
            take(min, 0.0);
            take(max, 0.0);
        }
    }
    (lo, hi)
}

/// The shape `o` moved by `pose`: the same type, except that a rotated
/// rectangle becomes a polygon (its corners in the same order) and a grid
/// is returned unchanged (grids do not move).
pub fn posed(o: &Obstacle, pose: &Pose) -> Obstacle {
    let map = |q: &Xy| {
        let r = pose.apply(Point2::new(q[0], q[1]));
        [r.x, r.y]
    };
    match o {
        Obstacle::Polygon { points } => Obstacle::Polygon {
            points: points.iter().map(map).collect(),
        },
        Obstacle::Wall { points, thickness } => Obstacle::Wall {
            points: points.iter().map(map).collect(),
            thickness: *thickness,
        },
        Obstacle::Circle { center, radius } => Obstacle::Circle {
            center: map(center),
            radius: *radius,
        },
        Obstacle::Rect { min, max } if pose.angle == 0.0 => Obstacle::Rect {
            min: map(min),
            max: map(max),
        },
        Obstacle::Rect { min, max } => Obstacle::Polygon {
            points: [
                [min[0], min[1]],
                [max[0], min[1]],
                [max[0], max[1]],
                [min[0], max[1]],
            ]
            .iter()
            .map(map)
            .collect(),
        },
        Obstacle::Grid { .. } => o.clone(),
    }
}

/// The shape `o` translated by `v` (m): the same type.
pub fn translated(o: &Obstacle, v: Xy) -> Obstacle {
    let mut moved = o.clone();
    translate(&mut moved, v);
    moved
}

/// Translates the shape `o` by `v` (m) in place, exactly as [`translated`]
/// does (a grid by its origin, without copying its cells).
pub fn translate(o: &mut Obstacle, v: Xy) {
    let pose = Pose::translation(Vector2::new(v[0], v[1]));
    let map = |q: &mut Xy| {
        let r = pose.apply(Point2::new(q[0], q[1]));
        *q = [r.x, r.y];
    };
    match o {
        Obstacle::Polygon { points } | Obstacle::Wall { points, .. } => {
            points.iter_mut().for_each(map);
        }
        Obstacle::Circle { center, .. } => map(center),
        Obstacle::Rect { min, max } => {
            map(min);
            map(max);
        }
        Obstacle::Grid { origin, .. } => *origin = [origin[0] + v[0], origin[1] + v[1]],
    }
}

/// For a linear bounce `motion` of shape `o` (arena `bounds`): the
/// translation of the shape (as at `t = 0`) that moves the obstacle *at
/// time `t`* by `by` (m): per axis, `by` on a forward leg, `−by` on a
/// reflected one, limited so that the shape stays inside its box. For
/// other motions, `by`.
pub fn linear_drag(motion: &Motion, o: &Obstacle, bounds: Option<&Bounds>, t: f64, by: Xy) -> Xy {
    let Motion::Linear { velocity, within } = motion else {
        return by;
    };
    let Some(b) = within.as_ref().or(bounds) else {
        return by;
    };
    let (lo, hi) = shape_box(o);
    let track = Track::new(motion, lo, hi, bounds);
    let now = track.pose(t).shift;
    let mut out = by;
    for axis in 0..2 {
        // The leg's direction: the sign of the offset's change just after t
        // against the velocity's.
        let later = track.pose(t + 1e-3).shift;
        let d = [later.x - now.x, later.y - now.y][axis];
        let reflected = d * velocity[axis] < 0.0;
        let mut s = if reflected { -by[axis] } else { by[axis] };
        s = s.max(b.min[axis] - lo[axis]).min(b.max[axis] - hi[axis]);
        out[axis] = s;
    }
    out
}

impl Motion {
    /// The same motion with its anchors (waypoints, centre of rotation)
    /// translated by `v` (m); a linear motion's box and an oscillation have
    /// none.
    pub fn translated(&self, v: Xy) -> Motion {
        let add = |q: &Xy| [q[0] + v[0], q[1] + v[1]];
        match self {
            Motion::Waypoints { points, speed } => Motion::Waypoints {
                points: points.iter().map(add).collect(),
                speed: *speed,
            },
            Motion::Rotate { center, rate } => Motion::Rotate {
                center: add(center),
                rate: *rate,
            },
            Motion::Linear { .. } | Motion::Oscillate { .. } => self.clone(),
        }
    }
}

/// How an obstacle moves (the `motion` field of an obstacle in the JSON
/// scenario format; see `docs/FORMAT.md`). Units: m, s, rad, world frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Motion {
    /// Constant velocity, bouncing off the walls of `within` (or of the
    /// scenario's `bounds` when `within` is absent): each axis of the
    /// obstacle's bounding box reflects independently, elastically, when it
    /// meets the box, so the obstacle never leaves it. The obstacle must
    /// start inside the box.
    Linear {
        /// Velocity at `t = 0` (m/s).
        velocity: Xy,
        /// The box it bounces in; the scenario's `bounds` when absent.
        #[serde(skip_serializing_if = "Option::is_none")]
        within: Option<Bounds>,
    },
    /// A closed loop through `points` (the last joins back to the first)
    /// at constant `speed`: at time `t` the obstacle is translated by
    /// `path(speed · t) − points[0]`, where `path(s)` is the point at arc
    /// length `s` along the loop.
    Waypoints {
        /// At least 2 waypoints (m), consecutive ones distinct.
        points: Vec<Xy>,
        /// Speed along the loop (m/s), > 0.
        speed: f64,
    },
    /// A sinusoidal oscillation: translated by
    /// `amplitude · sin(2π t / period + phase) · direction / |direction|`.
    Oscillate {
        /// Direction of the oscillation (any non-zero length).
        direction: Xy,
        /// Amplitude (m), > 0.
        amplitude: f64,
        /// Period (s), > 0.
        period: f64,
        /// Phase at `t = 0` (rad); 0 when absent.
        phase: f64,
    },
    /// A rotation about `center` at `rate` (rad/s, counter-clockwise
    /// positive): at time `t` the shape is turned by `rate · t`.
    Rotate {
        /// Centre of rotation (m).
        center: Xy,
        /// Angular rate (rad/s), non-zero.
        rate: f64,
    },
}

/// A rigid transform of the plane: `p ↦ R(angle) p + shift` (world frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation (rad, counter-clockwise).
    pub angle: f64,
    /// `cos(angle)`.
    pub cos: f64,
    /// `sin(angle)`.
    pub sin: f64,
    /// Translation after the rotation (m).
    pub shift: Vector2<f64>,
}

impl Pose {
    /// The identity.
    pub const IDENTITY: Pose = Pose {
        angle: 0.0,
        cos: 1.0,
        sin: 0.0,
        shift: Vector2::new(0.0, 0.0),
    };

    /// A pure translation by `shift` (m).
    pub fn translation(shift: Vector2<f64>) -> Pose {
        Pose {
            shift,
            ..Pose::IDENTITY
        }
    }

    /// A rotation by `angle` (rad) about `center` (m).
    pub fn rotation(angle: f64, center: Point2<f64>) -> Pose {
        let (sin, cos) = math::sin_cos(angle);
        let c = center.coords;
        let rc = Vector2::new(cos * c.x - sin * c.y, sin * c.x + cos * c.y);
        Pose {
            angle,
            cos,
            sin,
            shift: c - rc,
        }
    }

    /// Whether this is exactly the identity (no rotation, no translation).
    pub fn is_identity(&self) -> bool {
        self.angle == 0.0 && self.shift.x == 0.0 && self.shift.y == 0.0
    }

    /// The image of `p`.
    pub fn apply(&self, p: Point2<f64>) -> Point2<f64> {
        Point2::new(
            self.cos * p.x - self.sin * p.y + self.shift.x,
            self.sin * p.x + self.cos * p.y + self.shift.y,
        )
    }

    /// The image of the vector `v` (rotation only).
    pub fn rotate(&self, v: Vector2<f64>) -> Vector2<f64> {
        Vector2::new(
            self.cos * v.x - self.sin * v.y,
            self.sin * v.x + self.cos * v.y,
        )
    }

    /// The point whose image is `q` (the inverse transform).
    pub fn invert(&self, q: Point2<f64>) -> Point2<f64> {
        let d = q.coords - self.shift;
        Point2::new(
            self.cos * d.x + self.sin * d.y,
            -self.sin * d.x + self.cos * d.y,
        )
    }

    /// This pose followed by a translation by `v` (m).
    pub fn then_translate(mut self, v: Vector2<f64>) -> Pose {
        self.shift += v;
        self
    }
}

/// A [`Motion`] prepared for fast evaluation against one obstacle's shape.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    kind: TrackKind,
}

#[derive(Clone, Debug, PartialEq)]
enum TrackKind {
    /// Per axis: free interval `[lo, hi]` of the offset (lo ≤ 0 ≤ hi) and
    /// the velocity.
    Linear {
        lo: [f64; 2],
        hi: [f64; 2],
        v: [f64; 2],
    },
    /// Loop vertices, cumulative arc length at each vertex (the last entry
    /// is the perimeter), speed.
    Waypoints {
        points: Vec<Point2<f64>>,
        cumulative: Vec<f64>,
        speed: f64,
    },
    Oscillate {
        unit: Vector2<f64>,
        amplitude: f64,
        omega: f64,
        phase: f64,
    },
    Rotate {
        center: Point2<f64>,
        rate: f64,
    },
}

/// The offset in `[lo, hi]` of a point that starts at 0 and moves at `v`
/// for `t` seconds, reflecting at both ends (a triangle wave).
fn bounce(lo: f64, hi: f64, v: f64, t: f64) -> f64 {
    let span = hi - lo;
    if span.is_nan() || span <= 0.0 || v == 0.0 {
        return 0.0;
    }
    // Unfolded coordinate from `lo`, folded into one period [0, 2 span).
    let u = (v * t - lo).rem_euclid(2.0 * span);
    let folded = if u <= span { u } else { 2.0 * span - u };
    lo + folded
}

impl Track {
    /// Prepares `motion` for an obstacle whose bounding box at `t = 0` is
    /// `shape_lo`–`shape_hi` (m), in a scenario whose arena is `bounds`.
    /// The motion is assumed valid ([`crate::Scenario::validate`]); an
    /// invalid one gives unspecified (but finite-time, non-panicking) poses.
    pub fn new(motion: &Motion, shape_lo: Xy, shape_hi: Xy, bounds: Option<&Bounds>) -> Track {
        let kind = match motion {
            Motion::Linear { velocity, within } => {
                let (lo, hi) = match within.as_ref().or(bounds) {
                    Some(b) => (
                        [
                            (b.min[0] - shape_lo[0]).min(0.0),
                            (b.min[1] - shape_lo[1]).min(0.0),
                        ],
                        [
                            (b.max[0] - shape_hi[0]).max(0.0),
                            (b.max[1] - shape_hi[1]).max(0.0),
                        ],
                    ),
                    None => ([0.0; 2], [0.0; 2]),
                };
                TrackKind::Linear {
                    lo,
                    hi,
                    v: *velocity,
                }
            }
            Motion::Waypoints { points, speed } => {
                let points: Vec<Point2<f64>> =
                    points.iter().map(|&q| Point2::new(q[0], q[1])).collect();
                let mut cumulative = Vec::with_capacity(points.len() + 1);
                let mut total = 0.0;
                cumulative.push(0.0);
                let n = points.len();
                for k in 0..n {
                    total += (points[(k + 1) % n] - points[k]).norm();
                    cumulative.push(total);
                }
                TrackKind::Waypoints {
                    points,
                    cumulative,
                    speed: *speed,
                }
            }
            Motion::Oscillate {
                direction,
                amplitude,
                period,
                phase,
            } => {
                let d = Vector2::new(direction[0], direction[1]);
                let len = d.norm();
                TrackKind::Oscillate {
                    unit: if len > 0.0 { d / len } else { Vector2::zeros() },
                    amplitude: *amplitude,
                    omega: std::f64::consts::TAU / *period,
                    phase: *phase,
                }
            }
            Motion::Rotate { center, rate } => TrackKind::Rotate {
                center: Point2::new(center[0], center[1]),
                rate: *rate,
            },
        };
        Track { kind }
    }

    /// The pose at time `t` (s).
    pub fn pose(&self, t: f64) -> Pose {
        match &self.kind {
            TrackKind::Linear { lo, hi, v } => Pose::translation(Vector2::new(
                bounce(lo[0], hi[0], v[0], t),
                bounce(lo[1], hi[1], v[1], t),
            )),
            TrackKind::Waypoints {
                points,
                cumulative,
                speed,
            } => {
                let perimeter = cumulative.last().copied().unwrap_or(0.0);
                let (Some(&first), true) = (points.first(), perimeter > 0.0) else {
                    return Pose::IDENTITY;
                };
                let s = (speed * t).rem_euclid(perimeter);
                // The segment holding arc length s: the last vertex whose
                // cumulative length is ≤ s.
                let k = cumulative.partition_point(|&c| c <= s).saturating_sub(1);
                let n = points.len();
                let (Some(&a), Some(&b), Some(&c0), Some(&c1)) = (
                    points.get(k % n),
                    points.get((k + 1) % n),
                    cumulative.get(k),
                    cumulative.get(k + 1),
                ) else {
                    return Pose::IDENTITY;
                };
                let len = c1 - c0;
                let f = if len > 0.0 { (s - c0) / len } else { 0.0 };
                Pose::translation(a + (b - a) * f.clamp(0.0, 1.0) - first)
            }
            TrackKind::Oscillate {
                unit,
                amplitude,
                omega,
                phase,
            } => Pose::translation(unit * (amplitude * math::sin(omega * t + phase))),
            TrackKind::Rotate { center, rate } => Pose::rotation(rate * t, *center),
        }
    }

    /// The times in `(t0, t1)` (s) at which the pose's motion changes
    /// direction abruptly (bounces, waypoint corners), sorted, at most
    /// `max` of them: the vertices of an exact polyline drawing of a
    /// translation (see [`Track::path`]).
    fn corners(&self, t0: f64, t1: f64, max: usize) -> Vec<f64> {
        let mut out = Vec::new();
        match &self.kind {
            TrackKind::Linear { lo, hi, v } => {
                for axis in 0..2 {
                    let span = hi[axis] - lo[axis];
                    let speed = v[axis].abs();
                    if !(span > 0.0 && speed > 0.0) {
                        continue;
                    }
                    // Bounces happen when the unfolded coordinate crosses a
                    // multiple of span: u(t) = v t − lo.
                    let half = span / speed;
                    let first = if v[axis] > 0.0 {
                        hi[axis] / speed
                    } else {
                        -lo[axis] / speed
                    };
                    let mut k = ((t0 - first) / half).ceil().max(0.0);
                    while out.len() < max {
                        let t = first + k * half;
                        if t >= t1 {
                            break;
                        }
                        if t > t0 {
                            out.push(t);
                        }
                        k += 1.0;
                    }
                }
            }
            TrackKind::Waypoints {
                cumulative, speed, ..
            } => {
                let perimeter = cumulative.last().copied().unwrap_or(0.0);
                if perimeter > 0.0 && *speed > 0.0 {
                    let lap = perimeter / speed;
                    let mut base = (t0 / lap).floor() * lap;
                    'laps: while base < t1 {
                        for &c in cumulative.iter().take(cumulative.len().saturating_sub(1)) {
                            let t = base + c / speed;
                            if out.len() >= max || t >= t1 {
                                break 'laps;
                            }
                            if t > t0 {
                                out.push(t);
                            }
                        }
                        base += lap;
                    }
                }
            }
            TrackKind::Oscillate { .. } | TrackKind::Rotate { .. } => {}
        }
        math::sort_stable_by(&mut out, |a, b| a.total_cmp(b).is_lt());
        out.dedup();
        out
    }

    /// The time (s) after which the motion repeats, or for a linear bounce
    /// the time to cross its box twice along its slower axis (the drawing
    /// of [`Track::path`] covers it); 0 for a motion that does not move.
    pub fn period(&self) -> f64 {
        match &self.kind {
            TrackKind::Linear { lo, hi, v } => (0..2)
                .filter(|&a| hi[a] > lo[a] && v[a] != 0.0)
                .map(|a| 2.0 * (hi[a] - lo[a]) / v[a].abs())
                .fold(0.0, f64::max),
            TrackKind::Waypoints {
                cumulative, speed, ..
            } => cumulative.last().copied().unwrap_or(0.0) / speed,
            TrackKind::Oscillate { omega, .. } => std::f64::consts::TAU / omega,
            TrackKind::Rotate { rate, .. } => std::f64::consts::TAU / rate.abs(),
        }
    }

    /// The path of the point `p` (m, as at `t = 0`) over one
    /// [`Track::period`] from `t = 0`, as a polyline of at most
    /// `max_points` points (flat `x0, y0, x1, y1, …`, world frame): exact at
    /// the bounces and waypoint corners, sampled uniformly in time
    /// elsewhere (an oscillation or a rotation: a closed curve).
    pub fn path(&self, p: Point2<f64>, max_points: usize) -> Vec<f64> {
        let period = self.period();
        let max_points = max_points.max(2);
        if !(period.is_finite() && period > 0.0) {
            return vec![p.x, p.y];
        }
        let mut times = match &self.kind {
            TrackKind::Linear { .. } | TrackKind::Waypoints { .. } => {
                self.corners(0.0, period, max_points.saturating_sub(2))
            }
            TrackKind::Oscillate { .. } | TrackKind::Rotate { .. } => {
                let n = max_points - 1;
                (1..n).map(|k| period * k as f64 / n as f64).collect()
            }
        };
        times.insert(0, 0.0);
        times.push(period);
        let mut out = Vec::with_capacity(2 * times.len());
        for t in times {
            let q = self.pose(t).apply(p);
            out.push(q.x);
            out.push(q.y);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn linear_motion_bounces_inside_its_box() {
        // A unit box [0, 1]² moving at (1, 0.5) inside [0, 4] × [0, 2]:
        // free offsets x ∈ [0, 3], y ∈ [0, 1].
        let motion = Motion::Linear {
            velocity: [1.0, 0.5],
            within: Some(Bounds {
                min: [0.0, 0.0],
                max: [4.0, 2.0],
            }),
        };
        let track = Track::new(&motion, [0.0, 0.0], [1.0, 1.0], None);
        let at = |t: f64| track.pose(t).shift;
        assert_eq!(at(0.0), Vector2::new(0.0, 0.0));
        assert!(close(at(1.0).x, 1.0) && close(at(1.0).y, 0.5));
        // x reaches the wall (3) at t = 3 and comes back: at t = 4, x = 2.
        assert!(close(at(3.0).x, 3.0));
        assert!(close(at(4.0).x, 2.0));
        // y bounces at t = 2 (y = 1) and t = 4 (y = 0).
        assert!(close(at(2.0).y, 1.0) && close(at(3.0).y, 0.5) && close(at(4.0).y, 0.0));
        // Period 6 in x: back at the start.
        assert!(close(at(6.0).x, 0.0) && close(at(7.0).x, 1.0));
        // Never outside the box, at any time.
        for k in 0..10_000 {
            let s = at(f64::from(k) * 0.0137);
            assert!(
                (0.0..=3.0).contains(&s.x) && (0.0..=1.0).contains(&s.y),
                "{s}"
            );
        }
        // Bounce times are the polyline's corners.
        assert_eq!(track.corners(0.0, 6.5, 10), vec![2.0, 3.0, 4.0, 6.0]);
    }

    #[test]
    fn linear_motion_against_a_negative_velocity_starts_back() {
        let motion = Motion::Linear {
            velocity: [-2.0, 0.0],
            within: None,
        };
        let bounds = Bounds {
            min: [-1.0, -1.0],
            max: [3.0, 1.0],
        };
        // A disc of radius 0.5 at x = 1: x offset in [−1.5, 1.5].
        let track = Track::new(&motion, [0.5, -0.5], [1.5, 0.5], Some(&bounds));
        assert!(close(track.pose(0.5).shift.x, -1.0));
        assert!(close(track.pose(0.75).shift.x, -1.5));
        assert!(close(track.pose(1.0).shift.x, -1.0));
        assert!(close(track.pose(2.25).shift.x, 1.5));
        assert_eq!(track.pose(1.0).shift.y, 0.0);
        assert!(close(track.period(), 3.0));
    }

    #[test]
    fn waypoint_loop_at_constant_speed() {
        // A 2 × 1 rectangle loop, perimeter 6, at 2 m/s: one lap in 3 s.
        let motion = Motion::Waypoints {
            points: vec![[1.0, 1.0], [3.0, 1.0], [3.0, 2.0], [1.0, 2.0]],
            speed: 2.0,
        };
        let track = Track::new(&motion, [0.0; 2], [0.0; 2], None);
        let at = |t: f64| track.pose(t).apply(Point2::new(1.0, 1.0));
        assert_eq!(at(0.0), Point2::new(1.0, 1.0));
        assert_eq!(at(0.5), Point2::new(2.0, 1.0));
        assert_eq!(at(1.0), Point2::new(3.0, 1.0));
        assert_eq!(at(1.25), Point2::new(3.0, 1.5));
        assert_eq!(at(2.0), Point2::new(2.0, 2.0));
        assert_eq!(at(2.75), Point2::new(1.0, 1.5));
        assert_eq!(at(3.0), Point2::new(1.0, 1.0));
        assert!(close(at(4.0).x, 3.0));
        assert!(close(track.period(), 3.0));
        // The drawn path is the loop itself.
        assert_eq!(
            track.path(Point2::new(1.0, 1.0), 64),
            vec![1.0, 1.0, 3.0, 1.0, 3.0, 2.0, 1.0, 2.0, 1.0, 1.0]
        );
    }

    #[test]
    fn oscillation_and_rotation() {
        let motion = Motion::Oscillate {
            direction: [0.0, 2.0],
            amplitude: 0.5,
            period: 4.0,
            phase: 0.0,
        };
        let track = Track::new(&motion, [0.0; 2], [0.0; 2], None);
        assert!(close(track.pose(1.0).shift.y, 0.5));
        assert!(close(track.pose(2.0).shift.y, 0.0));
        assert!(close(track.pose(3.0).shift.y, -0.5));
        assert_eq!(track.pose(3.0).shift.x, 0.0);

        let motion = Motion::Rotate {
            center: [1.0, 1.0],
            rate: std::f64::consts::FRAC_PI_2,
        };
        let track = Track::new(&motion, [0.0; 2], [0.0; 2], None);
        // A quarter turn per second about (1, 1): (2, 1) → (1, 2) → (0, 1).
        let q = track.pose(1.0).apply(Point2::new(2.0, 1.0));
        assert!(close(q.x, 1.0) && close(q.y, 2.0));
        let q = track.pose(2.0).apply(Point2::new(2.0, 1.0));
        assert!(close(q.x, 0.0) && close(q.y, 1.0));
        let pose = track.pose(0.7);
        let back = pose.invert(pose.apply(Point2::new(3.0, -2.0)));
        assert!(close(back.x, 3.0) && close(back.y, -2.0));
        assert!(close(track.period(), 4.0));
        assert_eq!(track.path(Point2::new(2.0, 1.0), 5).len(), 10);
    }
}
