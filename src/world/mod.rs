//! The static world: obstacles, the optional arena, and the geometric
//! queries every sensor, controller and the simulation loop rely on.
//!
//! All coordinates are in the world frame, in metres.
//!
//! # Representation
//!
//! Every obstacle surface is decomposed into [`Capsule`] primitives
//! (a segment plus a radius):
//! - a circle is one zero-length capsule of its radius (exact, not
//!   polygonised);
//! - a polygon or rectangle contributes one zero-radius capsule per edge, and
//!   its interior is a separate *region* tested by point-in-polygon;
//! - a wall (a thick polyline) is the union of one capsule of radius
//!   `thickness / 2` per segment: its end caps and its joints are round;
//!   a one-point wall is a disc;
//! - an occupancy grid contributes the boundary of its occupied region as
//!   zero-radius capsules and its interior as rectangle regions, both made
//!   by [`crate::world::occupancy`] (which measures the choice);
//! - the arena (`bounds`) contributes its four inner walls as zero-radius
//!   capsules; everything outside the box (and on its boundary) counts as
//!   obstacle.
//!
//! # Spatial index
//!
//! The primitives sit in a uniform grid (`src/world/grid.rs`): square cells of about
//! one cell per primitive over the primitives' extent, each cell listing the
//! primitives whose capsule touches it, in one flat array. The
//! closest-obstacle query reads the (at most 3 × 3) cells around the query
//! point when its range is shorter than a cell — the simulation's case,
//! bounded by the sensing range — and otherwise visits rings of cells,
//! nearest first, until the next ring is farther than the best distance
//! found; a distance transform of the empty cells lets an unbounded query
//! jump over empty space. Polygon and rectangle interiors are listed by
//! their boxes in the same grid, and only the regions of the query's cell
//! are tested with point-in-polygon (rings of more than 32 vertices through
//! horizontal bands of their edges, so a large polygon is not scanned edge
//! by edge). Segment and swept-disc tests (`segment_clear`,
//! `first_contact`) visit the cells a capsule around the segment covers,
//! row by row.
//!
//! Why a grid: the queries the simulation makes are bounded by the sensing
//! range, which a grid answers by reading a few cells, with no tree
//! descent; it builds in one counting pass and one filling pass (no sort),
//! so a 50 000-edge occupancy-map world indexes in a few milliseconds.
//! Measured against the options on [`random_world`] at 100, 1 000 and
//! 10 000 edges (`cargo run --release --example query_bench`, callgrind
//! instruction counts per range-1 m query, which the machine's load does
//! not change): the previous rstar R-tree's exact best-first iterator took
//! 2.5–27× the instructions of a plain 1 m grid, a brute-force scan 2× at
//! 100 edges and linear growth beyond; parry2d's QBVH would add its
//! dependency tree to the wasm module for a tree descent per query. This
//! grid: 564, 725 and 1 646 instructions per independent query, against
//! 326, 461 and 1 746 for the 1 m reference grid (0.58×, 0.64×, 1.06× its
//! speed), with the same answers (checked to 1e-12 by the example).
//!
//! A sequence of queries from nearby points (a robot's successive
//! positions) goes through [`World::closest_hinted`]: each full search
//! leaves the primitive it found and a lower bound on the distance of all
//! the others, and since distances change by at most the distance moved,
//! the next queries are answered from that primitive with one distance
//! computation until the robot has moved far enough to need a new search
//! ([`ClosestHint`]); the search itself rejects a cell's primitives by
//! their boxes before computing any distance. The answers are the same, to
//! the last bit, as [`World::closest`]'s. On the `office` default this
//! takes µNav's closest-obstacle query from ≈ 1,035 to ≈ 370 instructions.
//!
//! The index is built once per world from its primitives alone (the
//! `Grid` type knows nothing of obstacles): moving obstacles can be kept in
//! a second, small index queried alongside it, the answers combined by
//! taking the nearer, without rebuilding this one.
//!
//! # Contact semantics
//!
//! Surfaces count as inside: a point on an edge, on a circle or on the arena
//! walls is [`World::contains`]-ed, at distance 0. [`World::first_contact`]
//! treats a disc within [`TOUCH_TOLERANCE`] of a surface as touching it.

use std::ops::ControlFlow;

use crate::math;
use nalgebra::{Point2, Vector2};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::geometry::{
    Capsule, EntryFrom, closest_point_on_segment, point, point_in_polygon, point_segment_distance,
    segment_segment_distance,
};
mod grid;
pub mod motion;
pub mod occupancy;
mod shape;

pub use shape::{Bounds, Obstacle, Xy};

use grid::Grid;
use motion::{Motion, Pose, Track};

/// Distance (m) within which a disc counts as already touching an obstacle
/// in [`World::first_contact`].
pub const TOUCH_TOLERANCE: f64 = 1e-9;

/// The nearest obstacle point to a query point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// The nearest point of any obstacle surface (m, world frame); the query
    /// point itself when it is inside an obstacle.
    pub point: Point2<f64>,
    /// Its distance from the query point (m), ≥ 0; 0 inside an obstacle.
    pub distance: f64,
}

/// What [`World::closest_hinted`] carries from one query to the next: the
/// point of the last full search, the primitive that answered it, and a
/// lower bound on the distance of every other primitive. A robot moves a
/// few centimetres per step, and a distance changes by at most the
/// distance moved, so while that primitive stays nearer than the bound
/// less the distance moved (or, with none within range, while the range is
/// below it), the query is answered from it with one distance computation;
/// otherwise the search runs, starting with that primitive's distance as
/// its bound. The answer never depends on the hint: a fresh hint, a stale
/// one or one from another world gives the same answer, bit for bit (the
/// proof is at the grid's `nearest`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClosestHint(grid::Memo);

/// Which obstacle a primitive belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Owner {
    /// Index into the obstacle list.
    Obstacle(usize),
    /// One of the arena's walls.
    Bounds,
}

/// Rings with more vertices than this are tested for containment through
/// their [`Bands`] rather than by scanning every edge.
const LARGE_RING: usize = 32;

/// A polygon or rectangle interior.
#[derive(Clone, Debug)]
struct Region {
    owner: usize,
    /// Vertices of the ring.
    ring: Vec<Point2<f64>>,
    /// Bounding box (lower corner, upper corner).
    lo: [f64; 2],
    hi: [f64; 2],
    /// For rings of more than [`LARGE_RING`] vertices: their edges sorted
    /// into horizontal bands.
    bands: Option<Bands>,
}

impl Region {
    fn new(owner: usize, ring: Vec<Point2<f64>>) -> Region {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for q in &ring {
            lo = [lo[0].min(q.x), lo[1].min(q.y)];
            hi = [hi[0].max(q.x), hi[1].max(q.y)];
        }
        let bands = (ring.len() > LARGE_RING).then(|| Bands::new(&ring, lo[1], hi[1]));
        Region {
            owner,
            ring,
            lo,
            hi,
            bands,
        }
    }

    /// Even–odd point-in-polygon, `p` within the box. Large rings count the
    /// crossings of a ray towards +x among the edges of `p`'s band (the same
    /// crossing rule as [`point_in_polygon`]).
    fn contains(&self, p: Point2<f64>) -> bool {
        if !(p.x >= self.lo[0] && p.x <= self.hi[0] && p.y >= self.lo[1] && p.y <= self.hi[1]) {
            return false;
        }
        let Some(bands) = &self.bands else {
            return point_in_polygon(p, &self.ring);
        };
        let n = self.ring.len();
        let crossings = bands
            .edges_at(p.y)
            .iter()
            .filter(|&&e| {
                let e = e as usize;
                let (a, b) = (self.ring[e], self.ring[(e + 1) % n]);
                (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)
            })
            .count();
        crossings % 2 == 1
    }
}

/// The edges of a large ring sorted into horizontal bands of equal height:
/// every edge is listed in each band its y range overlaps, so a horizontal
/// ray meets only edges of its own band.
#[derive(Clone, Debug)]
struct Bands {
    y0: f64,
    inv_height: f64,
    start: Vec<u32>,
    edges: Vec<u32>,
}

impl Bands {
    fn new(ring: &[Point2<f64>], lo: f64, hi: f64) -> Bands {
        let n = ring.len();
        let span = hi - lo;
        // n / 4 bands, fewer where the edges are tall: an edge is listed in
        // every band it spans, so a comb of 10 000 full-height teeth in
        // 5 000 bands listed 5·10⁷ edges (200 MB, and seconds to build,
        // for one valid polygon). `tall` is the mean number of edges a
        // horizontal line meets; with at most 8n / tall bands the lists
        // hold at most 10n edges (each edge at most 2 bands more than its
        // share). A ray meets those `tall` edges whatever the banding, so
        // the queries lose little; a ring that no horizontal line crosses
        // more than 32 times keeps n / 4 bands. The banding changes no
        // answer, only which edges are tested.
        let tall = (0..n)
            .map(|e| (ring[e].y - ring[(e + 1) % n].y).abs())
            .sum::<f64>()
            / span;
        let count = if tall * (n / 4) as f64 > (8 * n) as f64 {
            // The cast saturates; `tall` is finite and > 32 here.
            ((8 * n) as f64 / tall) as usize
        } else {
            n / 4
        }
        .max(1);
        let inv_height = if span.is_finite() && span > 0.0 {
            count as f64 / span
        } else {
            0.0
        };
        let band = |y: f64| band_of(y, lo, inv_height, count);
        let range = |e: usize| {
            let (a, c) = (ring[e], ring[(e + 1) % n]);
            (band(a.y.min(c.y)), band(a.y.max(c.y)))
        };
        let mut start = vec![0_u32; count + 1];
        for e in 0..n {
            let (b0, b1) = range(e);
            for s in &mut start[b0 + 1..=b1 + 1] {
                *s += 1;
            }
        }
        for i in 0..count {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut edges = vec![0_u32; start[count] as usize];
        for e in 0..n {
            let (b0, b1) = range(e);
            for slot in &mut fill[b0..=b1] {
                edges[*slot as usize] = e as u32;
                *slot += 1;
            }
        }
        Bands {
            y0: lo,
            inv_height,
            start,
            edges,
        }
    }

    fn edges_at(&self, y: f64) -> &[u32] {
        let b = band_of(y, self.y0, self.inv_height, self.start.len() - 1);
        let (s, e) = (self.start[b] as usize, self.start[b + 1] as usize);
        self.edges.get(s..e).unwrap_or(&[])
    }
}

/// The band of `y` among `count` bands from `y0`, clamped (monotonic in
/// `y`; NaN gives 0).
fn band_of(y: f64, y0: f64, inv_height: f64, count: usize) -> usize {
    // The cast truncates and saturates: `floor` clamped at 0, no libm call.
    (((y - y0) * inv_height) as usize).min(count - 1)
}

/// The static world: obstacles plus the optional arena, indexed for fast
/// closest-obstacle, containment and collision queries (world frame, m).
#[derive(Clone, Debug)]
pub struct World {
    obstacles: Vec<Obstacle>,
    bounds: Option<Bounds>,
    /// Every obstacle surface as capsules, in obstacle order (the arena's
    /// walls last), and the obstacle each belongs to.
    capsules: Vec<Capsule>,
    owners: Vec<Owner>,
    regions: Vec<Region>,
    /// The index over `capsules` and the regions' boxes.
    grid: Grid,
    /// The obstacles kept out of the grid and tested one by one: those
    /// that move, that events add or remove, or that were edited during a
    /// run; in obstacle order.
    movers: Vec<Mover>,
    /// The time (s) the movers' poses are at.
    time: f64,
}

/// An obstacle of the per-step structure: its shape alone, indexed in its
/// own frame (as written, at `t = 0`), and its current pose. Every query
/// maps the query point into that frame (a rigid motion keeps distances),
/// so nothing is rebuilt when it moves.
#[derive(Clone, Debug)]
struct Mover {
    /// Index into the obstacle list.
    index: usize,
    /// Its motion; `None` when it does not move.
    track: Option<Track>,
    /// The motion as given (for drawing and edits).
    motion: Option<Motion>,
    /// Present now.
    active: bool,
    /// Present at the start of a run.
    active_at_start: bool,
    /// The obstacle alone, as at `t = 0`, no arena.
    local: World,
    /// Bounding circle of the shape in its own frame (centre, radius, m).
    center: Point2<f64>,
    radius: f64,
    /// Pose now, and at the previous [`World::advance`].
    pose: Pose,
    prev: Pose,
}

impl Mover {
    fn new(
        index: usize,
        obstacle: &Obstacle,
        motion: Option<&Motion>,
        active: bool,
        bounds: Option<&Bounds>,
    ) -> Mover {
        let (lo, hi) = motion::shape_box(obstacle);
        let center = Point2::new(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
        let radius = 0.5 * math::hypot(hi[0] - lo[0], hi[1] - lo[1]);
        let track = motion.map(|m| Track::new(m, lo, hi, bounds));
        Mover {
            index,
            motion: motion.cloned(),
            track,
            active,
            active_at_start: active,
            local: World::new(std::slice::from_ref(obstacle), None),
            center,
            // NaN-safe: a shape without points has an infinite radius and
            // is never culled.
            radius: if radius.is_nan() {
                f64::INFINITY
            } else {
                radius
            },
            pose: Pose::IDENTITY,
            prev: Pose::IDENTITY,
        }
    }

    fn pose_at(&self, t: f64) -> Pose {
        self.track.as_ref().map_or(Pose::IDENTITY, |tr| tr.pose(t))
    }

    /// Whether `p` is farther than `d` (m) from the shape now (a cheap,
    /// conservative test on the bounding circle).
    fn beyond(&self, p: Point2<f64>, d: f64) -> bool {
        (p - self.pose.apply(self.center)).norm() - self.radius > d
    }

    /// Whether every point of segment `a–b` is farther than `d` (m) from
    /// the shape now (bounding circle).
    fn segment_beyond(&self, a: Point2<f64>, b: Point2<f64>, d: f64) -> bool {
        crate::geometry::point_segment_distance(self.pose.apply(self.center), a, b) - self.radius
            > d
    }
}

/// What [`World::advance`] did to a robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sweep {
    /// The robot's centre after the obstacles moved (m, world frame).
    pub position: Point2<f64>,
    /// Whether a moving obstacle reached the robot's disc during the move
    /// (and pushed it, or overlaps it where it could not be pushed).
    pub hit: bool,
}

/// Distance (m) kept between the robot's disc and an obstacle when a move
/// or a push stops at it, so that rounding never lets it touch.
pub const CONTACT_MARGIN: f64 = 1e-6;

/// The most grid cells a fan of moves from one point may span for
/// [`World::first_contacts`] to gather the items near it once: a fan of
/// rays a few cells long reads fewer cells along each ray than in its box.
const FAN_MAX_CELLS: usize = 16;

/// The fewest moves for which [`World::first_contacts`] gathers the items
/// near the fan (fewer are walked one by one: a walk reads only the cells
/// along its move).
const FAN_MIN_MOVES: usize = 4;

/// A primitive seen from a disc's centre ([`World::contact_from`]).
#[derive(Clone, Copy, Debug)]
enum ContactFrom {
    /// The disc touches it (within [`TOUCH_TOLERANCE`]): the vector from
    /// the closest point of its core segment to the centre, and its length.
    Touching(Vector2<f64>, f64),
    /// Apart from it: its first entry along a move.
    Apart(EntryFrom),
}

impl ContactFrom {
    /// [`World::contact`] of the move `d` (`d_len = |d| > 0`).
    #[inline]
    fn contact(&self, d: Vector2<f64>, d_len: f64, t_min: &mut f64) -> bool {
        match self {
            // Moving inwards (beyond a relative 1e-12 slack so that
            // sliding along a flat wall is not blocked by rounding).
            // The distance to a convex capsule is convex along the
            // move: not decreasing now, it never decreases later.
            ContactFrom::Touching(n, n_len) => *n_len <= 0.0 || n.dot(&d) < -1e-12 * n_len * d_len,
            ContactFrom::Apart(entry) => {
                if let Some(t) = entry.first_entry(d) {
                    *t_min = t_min.min(t);
                }
                false
            }
        }
    }
}

fn push_ring(caps: &mut Vec<Capsule>, owners: &mut Vec<Owner>, ring: &[Point2<f64>], owner: Owner) {
    let n = ring.len();
    for i in 0..n {
        caps.push(Capsule {
            a: ring[i],
            b: ring[(i + 1) % n],
            radius: 0.0,
        });
        owners.push(owner);
    }
}

fn rect_ring(min: [f64; 2], max: [f64; 2]) -> Vec<Point2<f64>> {
    vec![
        Point2::new(min[0], min[1]),
        Point2::new(max[0], min[1]),
        Point2::new(max[0], max[1]),
        Point2::new(min[0], max[1]),
    ]
}

impl World {
    /// Builds and indexes a world. The inputs are assumed to have been
    /// validated ([`Scenario::validate`](crate::scenario::Scenario::validate)); invalid ones do not panic but give
    /// unspecified query answers. With `bounds`, the region outside the box
    /// is obstacle.
    pub fn new(obstacles: &[Obstacle], bounds: Option<&Bounds>) -> World {
        World::build(obstacles, bounds, &[])
    }

    /// Builds a world whose obstacles `i` with `dynamic[i]` (an index past
    /// the end is false) are left out of the grid (the movers are then
    /// added by the caller).
    fn build(obstacles: &[Obstacle], bounds: Option<&Bounds>, dynamic: &[bool]) -> World {
        let mut caps = Vec::new();
        let mut owners = Vec::new();
        let mut regions = Vec::new();
        for (i, obstacle) in obstacles.iter().enumerate() {
            if dynamic.get(i).copied().unwrap_or(false) {
                continue;
            }
            let owner = Owner::Obstacle(i);
            match obstacle {
                Obstacle::Polygon { points } => {
                    let ring: Vec<Point2<f64>> = points.iter().map(|&q| point(q)).collect();
                    push_ring(&mut caps, &mut owners, &ring, owner);
                    if ring.len() >= 3 {
                        regions.push(Region::new(i, ring));
                    }
                }
                Obstacle::Rect { min, max } => {
                    let ring = rect_ring(*min, *max);
                    push_ring(&mut caps, &mut owners, &ring, owner);
                    regions.push(Region::new(i, ring));
                }
                Obstacle::Circle { center, radius } => {
                    caps.push(Capsule {
                        a: point(*center),
                        b: point(*center),
                        radius: *radius,
                    });
                    owners.push(owner);
                }
                Obstacle::Wall { points, thickness } => {
                    let radius = 0.5 * thickness;
                    if let [only] = points.as_slice() {
                        caps.push(Capsule {
                            a: point(*only),
                            b: point(*only),
                            radius,
                        });
                        owners.push(owner);
                    }
                    for w in points.windows(2) {
                        caps.push(Capsule {
                            a: point(w[0]),
                            b: point(w[1]),
                            radius,
                        });
                        owners.push(owner);
                    }
                }
                Obstacle::Grid { .. } => {
                    // The grid's own module turns it into ordinary
                    // primitives: boundary segments and interior rectangles.
                    let geometry = crate::world::occupancy::obstacle_geometry(obstacle);
                    for [a, b] in geometry.segments {
                        caps.push(Capsule {
                            a: point(a),
                            b: point(b),
                            radius: 0.0,
                        });
                        owners.push(owner);
                    }
                    for [min, max] in geometry.rects {
                        regions.push(Region::new(i, rect_ring(min, max)));
                    }
                }
            }
        }
        if let Some(b) = bounds {
            push_ring(
                &mut caps,
                &mut owners,
                &rect_ring(b.min, b.max),
                Owner::Bounds,
            );
        }
        let boxes: Vec<Option<([f64; 2], [f64; 2])>> =
            regions.iter().map(|r| Some((r.lo, r.hi))).collect();
        let grid = Grid::build(&caps, &boxes, &[]);
        World {
            obstacles: obstacles.to_vec(),
            bounds: bounds.copied(),
            capsules: caps,
            owners,
            regions,
            grid,
            movers: Vec::new(),
            time: 0.0,
        }
    }

    /// Lists in the spatial index only the first of primitives that are
    /// exact copies of one another (the same end points and radius, bit for
    /// bit), and of regions whose rings are: every query answers as before,
    /// to the last bit and with the same obstacle index (the first copy has
    /// the lowest index and owner, primitives being numbered in obstacle
    /// order), and stacked identical obstacles cost one. The shortest-path
    /// reference merges its world so ([`crate::analysis::shortest`]); the
    /// simulation does not (its world is in the core wasm module, whose
    /// size this would grow by about 1 kB).
    pub fn merge_copies(&mut self) {
        let skip = grid::copies(&self.capsules);
        let mut seen = std::collections::HashSet::with_capacity(self.regions.len());
        let boxes: Vec<Option<([f64; 2], [f64; 2])>> = self
            .regions
            .iter()
            .map(|r| {
                let ring: Vec<u64> = r
                    .ring
                    .iter()
                    .flat_map(|q| [q.x.to_bits(), q.y.to_bits()])
                    .collect();
                seen.insert(ring).then_some((r.lo, r.hi))
            })
            .collect();
        self.grid = Grid::build(&self.capsules, &boxes, &skip);
    }

    /// A world whose obstacles `i` with `dynamic[i]` are kept out of the
    /// grid, in the per-step structure, moving by `motions[i]` (an index
    /// past the end of either list: false, `None`) and present at the start
    /// of a run when `present[i]` (past the end: true); the others are in
    /// the grid, always present and still. `World::new` is this with
    /// nothing dynamic. A scenario's world ([`crate::scenario::Scenario`]'s
    /// `world()`) puts there the obstacles that move and those its events
    /// add (absent at the start) or remove.
    pub fn with_dynamic(
        obstacles: &[Obstacle],
        bounds: Option<&Bounds>,
        motions: &[Option<&Motion>],
        dynamic: &[bool],
        present: &[bool],
    ) -> World {
        let mut world = World::build(obstacles, bounds, dynamic);
        for (i, o) in obstacles.iter().enumerate() {
            if dynamic.get(i).copied().unwrap_or(false) {
                let motion = motions.get(i).copied().flatten();
                let active = present.get(i).copied().unwrap_or(true);
                world.movers.push(Mover::new(i, o, motion, active, bounds));
            }
        }
        world.set_time(0.0);
        world
    }

    /// The obstacles, as given (at `t = 0`): a scenario's, then those its
    /// events add; [`World::obstacle_now`] gives one as it is now.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Whether the world has obstacles that move, appear or disappear (or
    /// were edited during a run): the per-step structure is not empty.
    pub fn is_dynamic(&self) -> bool {
        !self.movers.is_empty()
    }

    /// The time (s) the moving obstacles are at.
    pub fn time(&self) -> f64 {
        self.time
    }

    fn mover(&self, index: usize) -> Option<&Mover> {
        self.movers.iter().find(|m| m.index == index)
    }

    /// Obstacle `index` as it is now (moved by its motion; a rotated
    /// rectangle is a polygon), or `None` when it is absent (not yet added
    /// or removed) or does not exist.
    pub fn obstacle_now(&self, index: usize) -> Option<Obstacle> {
        match self.mover(index) {
            Some(m) if !m.active => None,
            Some(m) if m.pose.is_identity() => self.obstacles.get(index).cloned(),
            Some(m) => self.obstacles.get(index).map(|o| motion::posed(o, &m.pose)),
            None => self.obstacles.get(index).cloned(),
        }
    }

    /// The indices of the obstacles in the per-step structure (moving,
    /// added or removed by events, edited during a run), increasing.
    pub fn dynamic_indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.movers.iter().map(|m| m.index)
    }

    /// Whether obstacle `index` is present now.
    pub fn is_present(&self, index: usize) -> bool {
        index < self.obstacles.len() && self.mover(index).is_none_or(|m| m.active)
    }

    /// The motion of obstacle `index`, if it moves.
    pub fn motion(&self, index: usize) -> Option<&Motion> {
        self.mover(index).and_then(|m| m.motion.as_ref())
    }

    /// The path of obstacle `index` over one period of its motion from
    /// `t = 0` (flat `x0, y0, x1, y1, …`, world frame, m; at most
    /// `max_points` points), or `None` for an obstacle that does not move.
    /// The point drawn is the centre of the shape's bounding box, or for a
    /// rotation the shape's bounding-box corner farthest from the centre
    /// of rotation (the circle the obstacle sweeps).
    pub fn motion_path(&self, index: usize, max_points: usize) -> Option<Vec<f64>> {
        let m = self.mover(index)?;
        let track = m.track.as_ref()?;
        let reference = match &m.motion {
            Some(Motion::Rotate { center, .. }) => {
                let o = self.obstacles.get(index)?;
                let (lo, hi) = motion::shape_box(o);
                let c = Point2::new(center[0], center[1]);
                [
                    [lo[0], lo[1]],
                    [hi[0], lo[1]],
                    [hi[0], hi[1]],
                    [lo[0], hi[1]],
                ]
                .iter()
                .map(|&q| point(q))
                .max_by(|a, b| (a - c).norm().total_cmp(&(b - c).norm()))
                .unwrap_or(c)
            }
            _ => m.center,
        };
        Some(track.path(reference, max_points))
    }

    /// Puts every moving obstacle at its pose at time `t` (s) without
    /// testing anything against the robot (the start of a run).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
        for m in &mut self.movers {
            m.pose = m.pose_at(t);
            m.prev = m.pose;
        }
    }

    /// Back to the start of a run: every obstacle present as at `t = 0`
    /// (events undone), at its pose at `t = 0`.
    pub fn restart(&mut self) {
        for m in &mut self.movers {
            m.active = m.active_at_start;
        }
        self.set_time(0.0);
    }

    /// Makes obstacle `index` present or absent (an event). Returns whether
    /// anything changed; obstacles in the grid (those no event names) are
    /// always present and do not change.
    pub fn set_present(&mut self, index: usize, present: bool) -> bool {
        match self.movers.iter_mut().find(|m| m.index == index) {
            Some(m) if m.active != present => {
                m.active = present;
                true
            }
            _ => false,
        }
    }

    /// Replaces obstacle `index` (its shape as at `t = 0` and its motion)
    /// during a run: from now on it is the new obstacle at its pose at the
    /// current time. An obstacle in the grid is first moved out of it into
    /// the per-step structure (the grid is rebuilt once, without it: the
    /// index only, from the other obstacles' primitives as they are).
    /// `t` (s) is the current time of the run. Nothing is validated here;
    /// an index past the end does nothing.
    pub fn replace_obstacle(
        &mut self,
        index: usize,
        obstacle: &Obstacle,
        motion: Option<&Motion>,
        t: f64,
    ) {
        if index >= self.obstacles.len() {
            return;
        }
        let active = self.is_present(index);
        if self.mover(index).is_none() {
            // Out of the grid: its primitives and regions leave the lists
            // (the others keep their order, as `World::build` would list
            // them without it) and only the index is rebuilt, not every
            // other obstacle's geometry (a large map's took 0.24 s).
            (self.capsules, self.owners) = self
                .capsules
                .iter()
                .zip(&self.owners)
                .filter(|(_, o)| **o != Owner::Obstacle(index))
                .map(|(c, o)| (*c, *o))
                .unzip();
            self.regions.retain(|r| r.owner != index);
            let boxes: Vec<Option<([f64; 2], [f64; 2])>> =
                self.regions.iter().map(|r| Some((r.lo, r.hi))).collect();
            self.grid = Grid::build(&self.capsules, &boxes, &[]);
        }
        self.obstacles[index] = obstacle.clone();
        let bounds = self.bounds;
        self.time = t;
        let start = self.mover(index).is_none_or(|m| m.active_at_start);
        let mut fresh = Mover::new(index, obstacle, motion, active, bounds.as_ref());
        fresh.active_at_start = start;
        fresh.pose = fresh.pose_at(t);
        fresh.prev = fresh.pose;
        match self.movers.iter().position(|m| m.index >= index) {
            Some(k) if self.movers[k].index == index => self.movers[k] = fresh,
            Some(k) => self.movers.insert(k, fresh),
            None => self.movers.push(fresh),
        }
    }

    /// Moves the moving obstacles to their poses at time `t` (s), pushing
    /// a robot disc of `radius` (m) centred at `robot` out of their way.
    ///
    /// Each obstacle's move is tested exactly as the robot's own is
    /// ([`World::first_contact`]), in the obstacle's frame, where the robot
    /// moves from its position relative to the old pose to its position
    /// relative to the new one (exact for a translation; a rotation's arc
    /// is taken as its chord, and any overlap that leaves is resolved along
    /// the surface normal): the obstacle cannot pass through the robot,
    /// however fast or thin. When it reaches the disc, the disc is pushed,
    /// frictionless: along the contact normal by the component along it of
    /// where the contact point goes (less [`CONTACT_MARGIN`]), any overlap
    /// left then resolved along the normal at the new pose; the push stops
    /// short of any other obstacle on its way, sliding once along a fixed
    /// one's surface with the rest; pinned, the disc stays where it is and
    /// the pusher overlaps it. Obstacles are moved in index
    /// order, each push tested against the others at their new poses.
    pub fn advance(&mut self, t: f64, robot: Point2<f64>, radius: f64) -> Sweep {
        let mut sweep = Sweep {
            position: robot,
            hit: false,
        };
        if self.movers.is_empty() {
            self.time = t;
            return sweep;
        }
        for m in &mut self.movers {
            m.prev = m.pose;
            m.pose = m.pose_at(t);
        }
        self.time = t;
        for k in 0..self.movers.len() {
            let m = &self.movers[k];
            if !m.active || m.prev == m.pose {
                continue;
            }
            let x = sweep.position;
            // Cull on the bounding circle's travel (a rotation's arc lies
            // within the chord's distance times the angle turned).
            let c0 = m.prev.apply(m.center);
            let c1 = m.pose.apply(m.center);
            let bulge = (c1 - c0).norm() * (m.pose.angle - m.prev.angle).abs();
            let reach = m.radius + radius + bulge + 2.0 * TOUCH_TOLERANCE + 1e-9;
            if crate::geometry::point_segment_distance(x, c0, c1) > reach {
                continue;
            }
            let u0 = m.prev.invert(x);
            let u1 = m.pose.invert(x);
            if m.local.obstacle_near(u0, radius).is_some() {
                // Already overlapping (pinned at an earlier step): counted,
                // resolved along the normal if it can be.
                sweep.hit = true;
                sweep.position = self.resolve(k, x, radius);
                continue;
            }
            let s = m.local.first_contact(u0, u1, radius);
            if s < 1.0 {
                sweep.hit = true;
                let len = (u1 - u0).norm();
                let s_safe = if len > 0.0 {
                    (s - CONTACT_MARGIN / len).max(0.0)
                } else {
                    0.0
                };
                let uc = u0 + (u1 - u0) * s_safe;
                let carry = m.pose.apply(uc) - x;
                // Frictionless: the robot takes the carry's component along
                // the contact normal (the surface does not drag it
                // sideways); what overlap is left is resolved along the
                // normal at the new pose.
                let push = match m.local.closest(uc, f64::INFINITY) {
                    Some(c) if c.distance > 0.0 => {
                        let away = uc - c.point;
                        let n = m.pose.rotate(away / away.norm());
                        n * carry.dot(&n).max(0.0)
                    }
                    _ => carry,
                };
                let (pushed, _) = self.push_disc(x, push, radius, Some(k));
                sweep.position = self.resolve(k, pushed, radius);
            } else if m.local.obstacle_near(u1, radius).is_some() {
                // A rotation's chord missed what its arc meets.
                sweep.hit = true;
                sweep.position = self.resolve(k, x, radius);
            }
        }
        sweep
    }

    /// A disc of `radius` at `x` overlapping mover `k`: moved out along the
    /// normal of mover `k`'s nearest surface to `radius` +
    /// [`CONTACT_MARGIN`] from it, stopping short of other obstacles; `x`
    /// when it does not overlap, or when its centre is inside the shape.
    fn resolve(&self, k: usize, x: Point2<f64>, radius: f64) -> Point2<f64> {
        let Some(m) = self.movers.get(k) else {
            return x;
        };
        let u = m.pose.invert(x);
        let Some(c) = m.local.closest(u, radius) else {
            return x;
        };
        let away = u - c.point;
        let len = away.norm();
        if c.distance <= 0.0 || len <= 0.0 {
            return x;
        }
        let target = m
            .pose
            .apply(c.point + away * ((radius + CONTACT_MARGIN) / len));
        self.push_disc(x, target - x, radius, Some(k)).0
    }

    /// Moves a disc of `radius` (m) from `x` by `v` (m), stopping
    /// [`CONTACT_MARGIN`] short of the first obstacle on the way (mover
    /// `skip` ignored); returns the new centre and whether it was stopped.
    fn push_disc(
        &self,
        x: Point2<f64>,
        v: Vector2<f64>,
        radius: f64,
        skip: Option<usize>,
    ) -> (Point2<f64>, bool) {
        let (p, stopped, fixed) = self.push_once(x, v, radius, skip);
        if !stopped || !fixed {
            return (p, stopped);
        }
        // Stopped by a fixed obstacle: slide once along its surface with
        // what is left of the push (frictionless), so that a robot pushed
        // against a wall at a slant is not pinned.
        let Some(along) = self.along_surface(p, x + v - p, radius, true) else {
            return (p, stopped);
        };
        (self.push_once(p, along, radius, skip).0, stopped)
    }

    /// What of `rest` (m), the remainder of a disc's move stopped
    /// [`CONTACT_MARGIN`] short of a contact at `p`, runs along the surface
    /// that stopped it: `rest` less its component along that surface's
    /// normal (a frictionless slide). `None` when no surface is found
    /// within reach or the disc's centre is inside one. The surface is the
    /// one nearest the point just past the contact (`2·CONTACT_MARGIN`
    /// further along `rest`), not the one nearest `p`: in a concave corner
    /// the disc touches both walls, and the nearest to `p` may be the wall
    /// it moves along rather than the one it ran into. `fixed_only` ignores
    /// the movers (the grid's obstacles and the arena only).
    pub fn along_surface(
        &self,
        p: Point2<f64>,
        rest: Vector2<f64>,
        radius: f64,
        fixed_only: bool,
    ) -> Option<Vector2<f64>> {
        let len = rest.norm();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let probe = p + rest * (2.0 * CONTACT_MARGIN / len);
        let reach = radius + 1e-3;
        let c = if fixed_only {
            self.fixed_closest(probe, reach, None)
        } else {
            self.closest(probe, reach)
        }?;
        let away = probe - c.point;
        let a_len = away.norm();
        if c.distance <= 0.0 || a_len <= 0.0 {
            return None;
        }
        let n = away / a_len;
        Some(rest - n * rest.dot(&n))
    }

    /// One swept push (see [`World::push_disc`]): the new centre, whether
    /// it was stopped, and whether by a fixed obstacle (the grid's or the
    /// arena) rather than a mover.
    fn push_once(
        &self,
        x: Point2<f64>,
        v: Vector2<f64>,
        radius: f64,
        skip: Option<usize>,
    ) -> (Point2<f64>, bool, bool) {
        let len = v.norm();
        if len.is_nan() || len <= 0.0 {
            return (x, false, false);
        }
        let b = x + v;
        let t_fixed = self.fixed_first_contact(x, b, radius);
        let mut t = t_fixed;
        for (k, m) in self.movers.iter().enumerate() {
            if Some(k) == skip
                || !m.active
                || m.segment_beyond(x, b, radius + 2.0 * TOUCH_TOLERANCE + 1e-9)
            {
                continue;
            }
            t = t.min(
                m.local
                    .first_contact(m.pose.invert(x), m.pose.invert(b), radius),
            );
        }
        if t < 1.0 {
            (
                x + v * (t - CONTACT_MARGIN / len).max(0.0),
                true,
                t_fixed <= t,
            )
        } else {
            (b, false, false)
        }
    }

    /// Moves a disc of `radius` (m) from `x` by `v` (m) as a push does
    /// (an event or a live edit): swept against every obstacle present,
    /// stopping [`CONTACT_MARGIN`] short of the first one on the way.
    /// Returns the new centre and whether the push was stopped.
    pub fn push(&self, x: Point2<f64>, v: Vector2<f64>, radius: f64) -> (Point2<f64>, bool) {
        self.push_disc(x, v, radius, None)
    }

    /// The arena, if any.
    pub fn bounds(&self) -> Option<&Bounds> {
        self.bounds.as_ref()
    }

    /// Number of primitives in the spatial index: one per polygon,
    /// rectangle or wall edge, one per circle (and per one-point wall), four
    /// for the arena.
    pub fn edge_count(&self) -> usize {
        self.capsules.len()
            + self
                .movers
                .iter()
                .map(|m| m.local.edge_count())
                .sum::<usize>()
    }

    /// The capsule of primitive `i` (an index the grid gave).
    fn capsule(&self, i: u32) -> &Capsule {
        // The grid lists only indices below `capsules.len()`.
        &self.capsules[i as usize]
    }

    /// Whether `p` is outside the arena or on its walls.
    fn outside_bounds(&self, p: Point2<f64>) -> bool {
        self.bounds.is_some_and(|b| {
            !(p.x > b.min[0] && p.x < b.max[0] && p.y > b.min[1] && p.y < b.max[1])
        })
    }

    /// Index of the lowest-numbered polygon or rectangle whose interior
    /// (by point-in-polygon) contains `p`.
    fn region_at(&self, p: Point2<f64>) -> Option<usize> {
        if !self.grid.has_regions() {
            return None;
        }
        self.grid
            .regions_at(p)
            .iter()
            .filter_map(|&r| self.regions.get(r as usize))
            .filter(|r| r.contains(p))
            .map(|r| r.owner)
            .min()
    }

    /// Index (into [`World::obstacles`]) of an obstacle containing `p`
    /// (inside or on its surface), the lowest index if several do. The arena
    /// is not an obstacle index: see [`World::contains`].
    pub fn obstacle_at(&self, p: Point2<f64>) -> Option<usize> {
        self.obstacle_near(p, 0.0)
    }

    /// Index of the lowest-numbered obstacle within `distance` (m, ≥ 0) of
    /// `p` (inside one counts), ignoring the arena; `None` if there is none.
    /// Used to check that a robot of radius `distance` placed at `p` is
    /// clear.
    pub fn obstacle_near(&self, p: Point2<f64>, distance: f64) -> Option<usize> {
        let fixed = self.fixed_obstacle_near(p, distance);
        if self.movers.is_empty() {
            return fixed;
        }
        self.movers
            .iter()
            .filter(|m| m.active && !m.beyond(p, distance))
            .filter(|m| fixed.is_none_or(|f| m.index < f))
            .find(|m| m.local.obstacle_near(m.pose.invert(p), distance).is_some())
            .map(|m| m.index)
            .or(fixed)
    }

    /// [`World::obstacle_near`] among the obstacles in the grid alone:
    /// those that never move, appear or disappear.
    pub fn fixed_obstacle_near(&self, p: Point2<f64>, distance: f64) -> Option<usize> {
        let mut surface: Option<usize> = None;
        let limit = distance * distance;
        self.grid.near_segment(p, p, distance, |i| {
            if let Owner::Obstacle(o) = self.owners[i as usize] {
                if surface.is_none_or(|s| o < s) {
                    let d = self.capsule(i).distance(p);
                    if d * d <= limit {
                        surface = Some(o);
                    }
                }
            }
            false
        });
        match (surface, self.region_at(p)) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// `self.fixed_obstacle_near(p, 0.0).is_some()`, without the lowest
    /// index: stops at the first obstacle primitive at distance 0 from `p`,
    /// and skips those whose box `p` is outside of by more than a margin
    /// beyond rounding (a billionth of the coordinates, and at least
    /// 10⁻¹⁵⁰ m, so that their squared distance cannot underflow to 0).
    fn fixed_obstacle_touches(&self, p: Point2<f64>) -> bool {
        let margin = (self.grid.pad() + 1e-12 * (p.x.abs() + p.y.abs())).max(1e-150);
        self.grid.near_segment(p, p, 0.0, |i| {
            if !matches!(self.owners[i as usize], Owner::Obstacle(_)) {
                return false;
            }
            let c = self.capsule(i);
            let r = c.radius.max(0.0) + margin;
            if p.x < c.a.x.min(c.b.x) - r
                || p.x > c.a.x.max(c.b.x) + r
                || p.y < c.a.y.min(c.b.y) - r
                || p.y > c.a.y.max(c.b.y) + r
            {
                return false;
            }
            let d = c.distance(p);
            d * d <= 0.0
        }) || self.region_at(p).is_some()
    }

    /// Whether `p` is inside or on some obstacle, or outside (or on) the
    /// arena's walls.
    pub fn contains(&self, p: Point2<f64>) -> bool {
        self.outside_bounds(p) || self.obstacle_at(p).is_some()
    }

    /// The nearest obstacle surface point to `p` (world frame) and its
    /// distance (m), exact to rounding, or `None` if nothing is within
    /// `max_range` (m; distance ≤ `max_range` counts). Inside an obstacle
    /// (or outside the arena) the answer is `p` itself at distance 0. When
    /// several primitives are nearest at exactly the same distance, the
    /// first one (in obstacle order, edge order within an obstacle, the
    /// arena last) gives the point. A distance past about 1.3·10¹⁵⁴ m
    /// overflows to ∞ (it is computed from squares); a scenario's points
    /// are within ±10⁶ m and `sampleField`'s within ±10⁹ m.
    ///
    /// # Example
    ///
    /// ```
    /// use munav::world::Obstacle;
    /// use munav::world::World;
    /// use nalgebra::Point2;
    /// let square = Obstacle::Rect { min: [0.0, 0.0], max: [1.0, 1.0] };
    /// let world = World::new(&[square], None);
    /// let c = world.closest(Point2::new(4.0, 5.0), 10.0).unwrap();
    /// assert_eq!((c.point, c.distance), (Point2::new(1.0, 1.0), 5.0));
    /// assert_eq!(world.closest(Point2::new(4.0, 5.0), 4.9), None);
    /// ```
    pub fn closest(&self, p: Point2<f64>, max_range: f64) -> Option<Closest> {
        self.closest_with(p, max_range, None)
    }

    /// [`World::closest`], faster for a sequence of queries from nearby
    /// points, such as a robot's successive positions: `hint` carries the
    /// primitive that answered the previous query to the next (see
    /// [`ClosestHint`]). The answer is the same as [`World::closest`]'s,
    /// whatever the hint.
    pub fn closest_hinted(
        &self,
        p: Point2<f64>,
        max_range: f64,
        hint: &mut ClosestHint,
    ) -> Option<Closest> {
        self.closest_with(p, max_range, Some(hint))
    }

    /// [`World::closest`], with or without a hint. Inlined: a static
    /// world's query is the grid's alone, without the frame of the movers'
    /// loop ([`World::closest_movers`]).
    #[inline]
    fn closest_with(
        &self,
        p: Point2<f64>,
        max_range: f64,
        hint: Option<&mut ClosestHint>,
    ) -> Option<Closest> {
        let fixed = self.fixed_closest(p, max_range, hint);
        if self.movers.is_empty() {
            return fixed;
        }
        self.closest_movers(p, max_range, fixed)
    }

    /// The nearer of `fixed` (the grid's answer) and the moving obstacles'
    /// nearest point within `max_range` of `p`.
    #[inline(never)]
    fn closest_movers(
        &self,
        p: Point2<f64>,
        max_range: f64,
        fixed: Option<Closest>,
    ) -> Option<Closest> {
        let mut best = fixed;
        for m in &self.movers {
            let limit = best.map_or(max_range, |b| b.distance.min(max_range));
            if best.is_some_and(|b| b.distance <= 0.0) {
                break;
            }
            if !m.active || m.beyond(p, limit) {
                continue;
            }
            if let Some(c) = m.local.closest(m.pose.invert(p), limit) {
                if best.is_none_or(|b| c.distance < b.distance) {
                    best = Some(Closest {
                        point: if c.distance <= 0.0 {
                            p
                        } else {
                            m.pose.apply(c.point)
                        },
                        distance: c.distance,
                    });
                }
            }
        }
        best
    }

    /// [`World::closest`] among the grid's obstacles and the arena,
    /// starting from `hint` (if any) and leaving what it learnt in it.
    fn fixed_closest(
        &self,
        p: Point2<f64>,
        max_range: f64,
        hint: Option<&mut ClosestHint>,
    ) -> Option<Closest> {
        let inside = Closest {
            point: p,
            distance: 0.0,
        };
        if self.outside_bounds(p) {
            return Some(inside);
        }
        // The closest point of the segment behind the latest distance,
        // which is most often the answer's, and its distance: the surface
        // point is then derived from them as `Capsule::closest_point` does,
        // without projecting or taking the square root again (the same
        // operations on the same numbers).
        let last = std::cell::Cell::new((u32::MAX, p, 0.0));
        let nearest = self
            .grid
            .nearest(p, max_range, hint.map(|h| &mut h.0), |i| {
                let c = self.capsule(i);
                let q = closest_point_on_segment(p, c.a, c.b);
                let len = (p - q).norm();
                last.set((i, q, len));
                (len - c.radius).max(0.0)
            });
        if nearest.is_some_and(|(_, d)| d <= 0.0) || self.region_at(p).is_some() {
            return Some(inside);
        }
        let (i, distance) = nearest?;
        let c = self.capsule(i);
        let point = match last.get() {
            (j, q, len) if j == i => c.surface_point_at(p, q, len),
            _ => c.closest_point(p),
        };
        Some(Closest { point, distance })
    }

    /// Distance (m) from `p` to the nearest obstacle (0 inside one),
    /// `f64::INFINITY` in an empty world without arena.
    pub fn clearance(&self, p: Point2<f64>) -> f64 {
        self.closest(p, f64::INFINITY)
            .map_or(f64::INFINITY, |c| c.distance)
    }

    /// Whether every point of the segment `a–b` is farther than `clearance`
    /// (m, ≥ 0) from every obstacle and the arena's walls: "is the straight
    /// path free for a disc of this radius".
    pub fn segment_clear(&self, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> bool {
        self.fixed_segment_clear(a, b, clearance)
            && self.movers.iter().all(|m| {
                !m.active
                    || m.segment_beyond(a, b, clearance + 1e-9)
                    || m.local
                        .segment_clear(m.pose.invert(a), m.pose.invert(b), clearance)
            })
    }

    /// [`World::segment_clear`] among the grid's obstacles and the arena.
    fn fixed_segment_clear(&self, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> bool {
        if self.outside_bounds(a) || self.fixed_obstacle_touches(a) {
            return false;
        }
        // a is outside every region and inside the (convex) arena, so the
        // segment can only reach an obstacle by coming near a primitive.
        // Slack for rounding in the cell cover.
        let probe = SegmentProbe::new(a, b, clearance, self.grid.pad());
        !self
            .grid
            .near_segment(a, b, clearance + 1e-9, |i| probe.near(self.capsule(i)))
    }

    /// Largest `t` in [0, 1] such that a disc of radius `clearance` (m)
    /// moved from `a` to `a + t·(b − a)` touches no obstacle: 1.0 when the
    /// whole move is free, 0.0 when the disc is already touching (within
    /// [`TOUCH_TOLERANCE`]) an obstacle and the move goes deeper into it, or
    /// when its centre is inside an obstacle or outside the arena. A disc
    /// that touches an obstacle and moves tangentially or away is not
    /// blocked by it. Exact ray–capsule intersection, accurate to rounding.
    pub fn first_contact(&self, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> f64 {
        let t = self.fixed_first_contact(a, b, clearance);
        self.movers_first_contact(a, b, clearance, t)
    }

    /// [`World::first_contact`] of the moves from `a` to each of `ends`,
    /// in order, into `out` (cleared first): the same values to the last
    /// bit, for a fan of moves from one point (a range scan's rays). The
    /// items near the fan are gathered once and each move tests their
    /// boxes, where a move alone walks the grid's cells along it; a fan
    /// of few moves, or whose box covers many cells (a dense world, long
    /// rays), walks each move as [`World::first_contact`] does.
    pub fn first_contacts(
        &self,
        a: Point2<f64>,
        ends: &[Point2<f64>],
        clearance: f64,
        out: &mut Vec<f64>,
    ) {
        out.clear();
        let margin = clearance + TOUCH_TOLERANCE + 1e-9;
        let (mut lo, mut hi) = (a, a);
        for b in ends {
            lo = Point2::new(lo.x.min(b.x), lo.y.min(b.y));
            hi = Point2::new(hi.x.max(b.x), hi.y.max(b.y));
        }
        let mut near = Vec::new();
        // Only a pruned walk (clearance ≥ 0) skips items by their boxes.
        let start_blocked = self.outside_bounds(a) || self.region_at(a).is_some();
        if !(ends.len() >= FAN_MIN_MOVES
            && clearance >= 0.0
            && self.grid.in_box(lo, hi, margin, FAN_MAX_CELLS, &mut near))
        {
            // Each move walked, as `first_contact` does, the start's test
            // taken once.
            out.extend(ends.iter().map(|&b| {
                let t = if start_blocked {
                    0.0
                } else {
                    self.fixed_first_contact_from(a, b, clearance)
                };
                self.movers_first_contact(a, b, clearance, t)
            }));
            return;
        }
        let loose: Vec<(f64, ContactFrom)> = self
            .grid
            .loose()
            .iter()
            .map(|&i| self.contact_from(i, a, clearance))
            .collect();
        let pad = self.grid.pad();
        // The widening of `Grid::along_segment`'s box test.
        let wide = margin + 3.0 * pad;
        // Nearest first (by the gap between the disc and the item): a move
        // stops reading items at the first one farther from `a` than its
        // contact so far, which the move cannot reach before that contact.
        // Each item once: its entries (one per cell) have the same gap, so
        // they are neighbours in the order by gap and item.
        let mut near: Vec<(f64, u32, [f64; 4], ContactFrom)> = near
            .iter()
            .map(|&(i, bx)| {
                let (gap, from) = self.contact_from(i, a, clearance);
                (gap, i, grid::relative_box(a, wide, &bx), from)
            })
            .collect();
        math::sort_stable_by(&mut near, |x, y| {
            x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).is_lt()
        });
        near.dedup_by_key(|e| e.1);
        // A contact at `t` is within `clearance` of the item, so `gap ≤
        // t·|d|` exactly; the margins (`slack`, and 10⁻⁶ of `|d|` below)
        // are far beyond the rounding of `gap` and of the computed entry
        // (even a grazing one's, whose square root loses half the digits).
        let slack = wide + 1e-12 * (a.x.abs() + a.y.abs());
        for &b in ends {
            let d: Vector2<f64> = b - a;
            let d_len = d.norm();
            let t = if start_blocked {
                0.0
            } else if d_len.is_nan() || d_len <= 0.0 {
                1.0
            } else if !(d.x.is_finite() && d.y.is_finite()) {
                // Ends so far apart that `d` overflows: the walk's own case.
                self.fixed_first_contact(a, b, clearance)
            } else {
                let crossing = grid::Crossing::new(
                    Point2::origin(),
                    d,
                    Vector2::new(1.0 / d.x, 1.0 / d.y),
                    0.0,
                );
                let mut t_min = 1.0_f64;
                let reach = d_len * (1.0 + 1e-6);
                let mut blocked = loose.iter().any(|c| c.1.contact(d, d_len, &mut t_min));
                for (gap, _, rel, c) in &near {
                    if blocked || *gap > t_min * reach + slack {
                        break;
                    }
                    blocked =
                        !crossing.misses(t_min.min(1.0), rel) && c.contact(d, d_len, &mut t_min);
                }
                if blocked { 0.0 } else { t_min.clamp(0.0, 1.0) }
            };
            out.push(self.movers_first_contact(a, b, clearance, t));
        }
    }

    /// The moving obstacles' part of [`World::first_contact`]: `t` (the
    /// fixed obstacles' answer) lowered to their first contact.
    fn movers_first_contact(&self, a: Point2<f64>, b: Point2<f64>, clearance: f64, t: f64) -> f64 {
        if self.movers.is_empty() || t <= 0.0 {
            return t;
        }
        let reach = clearance + 2.0 * TOUCH_TOLERANCE + 1e-9;
        self.movers
            .iter()
            .filter(|m| m.active && !m.segment_beyond(a, b, reach))
            .map(|m| {
                m.local
                    .first_contact(m.pose.invert(a), m.pose.invert(b), clearance)
            })
            .fold(t, f64::min)
    }

    /// Primitive `i` against the move `a + t·d` (`d_len = |d| > 0`) of a
    /// disc of radius `clearance`: `true` when the disc touches it (within
    /// [`TOUCH_TOLERANCE`]) and moves inwards, otherwise lowers `t_min` to
    /// its first contact, if any.
    #[inline]
    fn contact(
        &self,
        i: u32,
        a: Point2<f64>,
        d: Vector2<f64>,
        d_len: f64,
        clearance: f64,
        t_min: &mut f64,
    ) -> bool {
        self.contact_from(i, a, clearance)
            .1
            .contact(d, d_len, t_min)
    }

    /// The part of [`World::contact`] from `a` that does not depend on the
    /// move, for many moves from one point, with the gap (m) between the
    /// disc at `a` and the item (the item's signed distance less
    /// `clearance`).
    #[inline]
    fn contact_from(&self, i: u32, a: Point2<f64>, clearance: f64) -> (f64, ContactFrom) {
        let c = self.capsule(i);
        let gap = c.signed_distance(a) - clearance;
        let from = if gap <= TOUCH_TOLERANCE {
            let q = closest_point_on_segment(a, c.a, c.b);
            let n = a - q;
            ContactFrom::Touching(n, n.norm())
        } else {
            ContactFrom::Apart(c.entry_from(a, clearance))
        };
        (gap, from)
    }

    /// [`World::first_contact`] against the grid's obstacles and the arena.
    fn fixed_first_contact(&self, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> f64 {
        if self.outside_bounds(a) || self.region_at(a).is_some() {
            return 0.0;
        }
        self.fixed_first_contact_from(a, b, clearance)
    }

    /// [`World::fixed_first_contact`] from a start `a` outside every
    /// region and inside the arena.
    fn fixed_first_contact_from(&self, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> f64 {
        let d: Vector2<f64> = b - a;
        let d_len = d.norm();
        if d_len.is_nan() || d_len <= 0.0 {
            return 1.0;
        }
        let mut t_min = 1.0_f64;
        let margin = clearance + TOUCH_TOLERANCE + 1e-9;
        // Front to back, stopping past the first contact found: the
        // minimum over the items read, a superset of those that can touch
        // the disc before `t_min` (a contact at `t` has a surface point
        // within `clearance` of `a + t·d`, less than the margin; a touching
        // item is within it of `a`), so the same minimum as over all of
        // them. A negative or NaN clearance (a disc that is not one) reads
        // every item along the whole segment, as any clearance did before.
        let blocked = self
            .grid
            .along_segment(a, b, margin, clearance >= 0.0, |i| {
                if self.contact(i, a, d, d_len, clearance, &mut t_min) {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(t_min)
                }
            });
        if blocked { 0.0 } else { t_min.clamp(0.0, 1.0) }
    }
}

/// The test of [`World::segment_clear`] against one primitive, which many
/// primitives near the segment (stacked or overlapping obstacles) make the
/// cost of the query: "is `segment_segment_distance(a, b, c.a, c.b) −
/// c.radius ≤ clearance`", decided without computing that distance where
/// a cheaper bound settles it with a margin beyond rounding.
struct SegmentProbe {
    a: Point2<f64>,
    b: Point2<f64>,
    /// The box test, boxes widened by the clearance and the margin.
    crossing: grid::Crossing,
    clearance: f64,
    /// Far beyond the rounding of the distances compared (m): the grid's
    /// pad (a billionth of the world's coordinates) plus 10⁻¹² of the
    /// query's.
    margin: f64,
}

impl SegmentProbe {
    fn new(a: Point2<f64>, b: Point2<f64>, clearance: f64, pad: f64) -> SegmentProbe {
        let d = b - a;
        let size = a.x.abs() + a.y.abs() + b.x.abs() + b.y.abs() + clearance.abs();
        let margin = pad + 1e-12 * size;
        SegmentProbe {
            a,
            b,
            crossing: grid::Crossing::new(
                a,
                d,
                Vector2::new(1.0 / d.x, 1.0 / d.y),
                clearance + margin,
            ),
            clearance,
            margin,
        }
    }

    /// The exact test's answer. The distance from `c.a` to the segment is
    /// one of the terms whose minimum `segment_segment_distance` takes (the
    /// same function on the same numbers), so within the clearance it
    /// answers "near" as the exact test would. For a disc (`c.a == c.b`) it
    /// is also the exact distance up to rounding, so beyond the clearance
    /// by the margin the answer is "not near"; for a segment, it is when a
    /// box round it, widened by the clearance and the margin, misses the
    /// segment. Only between the two is the exact distance computed.
    #[inline]
    fn near(&self, c: &Capsule) -> bool {
        let e = point_segment_distance(c.a, self.a, self.b) - c.radius;
        if e <= self.clearance {
            return true;
        }
        if c.a == c.b {
            if e > self.clearance + self.margin {
                return false;
            }
        } else {
            let r = c.radius.max(0.0);
            let bx = [
                c.a.x.min(c.b.x) - r,
                c.a.y.min(c.b.y) - r,
                c.a.x.max(c.b.x) + r,
                c.a.y.max(c.b.y) + r,
            ];
            if self.crossing.misses(1.0, &bx) {
                return false;
            }
        }
        #[cfg(test)]
        EXACT_TESTS.with(|n| n.set(n.get() + 1));
        segment_segment_distance(self.a, self.b, c.a, c.b) - c.radius <= self.clearance
    }
}

#[cfg(test)]
thread_local! {
    /// Exact distances [`SegmentProbe::near`] computed on this thread.
    static EXACT_TESTS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// A deterministic random world for benchmarks and tests: a 100 m × 100 m
/// arena (min `[0, 0]`, max `[100, 100]`, 4 edges) holding small random
/// star-shaped polygons (3 to 8 vertices, radius 0.3 m to 1.5 m; they may
/// overlap), so that [`World::edge_count`] is exactly `max(edges, 4)`
/// (a final 1- or 2-segment wall tops it up when needed). The same `seed`
/// always gives the same world.
pub fn random_world(edges: usize, seed: u64) -> World {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut obstacles = Vec::new();
    let mut remaining = edges.saturating_sub(4);
    while remaining > 0 {
        let cx = rng.random_range(2.0..98.0);
        let cy = rng.random_range(2.0..98.0);
        if remaining < 3 {
            let mut points = vec![[cx, cy]];
            for _ in 0..remaining {
                points.push([
                    cx + rng.random_range(-1.5..1.5),
                    cy + rng.random_range(-1.5..1.5),
                ]);
            }
            obstacles.push(Obstacle::Wall {
                points,
                thickness: 0.1,
            });
            break;
        }
        let mut n = rng.random_range(3..=8_usize).min(remaining);
        if remaining - n > 0 && remaining - n < 3 {
            n = remaining;
        }
        let base = rng.random_range(0.0..std::f64::consts::TAU);
        let points = (0..n)
            .map(|k| {
                let angle = base
                    + std::f64::consts::TAU * (k as f64 + rng.random_range(0.1..0.9)) / n as f64;
                let r = rng.random_range(0.3..1.5);
                [cx + r * math::cos(angle), cy + r * math::sin(angle)]
            })
            .collect();
        obstacles.push(Obstacle::Polygon { points });
        remaining -= n;
    }
    let bounds = Bounds {
        min: [0.0, 0.0],
        max: [100.0, 100.0],
    };
    World::new(&obstacles, Some(&bounds))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    fn square() -> Obstacle {
        Obstacle::Polygon {
            points: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    /// An obstacle edited out of the grid leaves the world `World::build`
    /// would give with it dynamic: the same primitives, regions and index
    /// (only the index is rebuilt, not the others' geometry).
    #[test]
    #[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
    fn editing_an_obstacle_out_of_the_grid_is_building_without_it() {
        let mut cells = occupancy::Occupancy::new(5, 3).unwrap();
        for (c, r) in [(0, 0), (1, 0), (3, 2), (4, 1)] {
            cells.set(c, r, true);
        }
        let obstacles = [
            square(),
            Obstacle::grid([2.0, -3.0], 0.5, &cells),
            Obstacle::Circle {
                center: [-2.0, 2.0],
                radius: 0.5,
            },
            Obstacle::Rect {
                min: [3.0, 3.0],
                max: [4.0, 5.0],
            },
            Obstacle::Wall {
                points: vec![[-4.0, -4.0], [-2.0, -4.5], [-1.0, -3.0]],
                thickness: 0.2,
            },
        ];
        let bounds = Bounds {
            min: [-6.0, -6.0],
            max: [6.0, 6.0],
        };
        let mut dynamic = [false; 5];
        let mut world = World::new(&obstacles, Some(&bounds));
        for index in [3, 0, 1] {
            world.replace_obstacle(index, &obstacles[index], None, 0.0);
            dynamic[index] = true;
            let built = World::build(&obstacles, Some(&bounds), &dynamic);
            assert_eq!(world.capsules, built.capsules);
            assert_eq!(world.owners, built.owners);
            let rings = |w: &World| {
                w.regions
                    .iter()
                    .map(|r| (r.owner, r.ring.clone()))
                    .collect::<Vec<_>>()
            };
            assert_eq!(rings(&world), rings(&built));
            // The same index but for its id (each build's own, for hints).
            let index = |w: &World| {
                let text = format!("{:?}", w.grid);
                let (head, tail) = text.split_once(", id: ").unwrap();
                format!("{head}{}", &tail[tail.find(',').unwrap()..])
            };
            assert_eq!(index(&world), index(&built));
        }
    }

    #[test]
    fn closest_point_on_a_square() {
        let w = World::new(&[square()], None);
        // Facing an edge.
        let c = w.closest(p(0.5, 3.0), 10.0);
        assert_eq!(
            c,
            Some(Closest {
                point: p(0.5, 1.0),
                distance: 2.0
            })
        );
        // Diagonal from a corner.
        let c = w.closest(p(4.0, 5.0), 10.0).map(|c| (c.point, c.distance));
        assert_eq!(c, Some((p(1.0, 1.0), 5.0)));
        // On an edge: inside-or-on, distance 0.
        let c = w.closest(p(1.0, 0.25), 10.0);
        assert_eq!(c.map(|c| c.distance), Some(0.0));
        // Inside.
        assert_eq!(
            w.closest(p(0.3, 0.6), 10.0),
            Some(Closest {
                point: p(0.3, 0.6),
                distance: 0.0
            })
        );
        // Out of range.
        assert_eq!(w.closest(p(0.5, 3.0), 1.999), None);
        assert!(w.closest(p(0.5, 3.0), 2.0).is_some());
    }

    #[test]
    fn polygon_of_either_winding() {
        let cw = Obstacle::Polygon {
            points: vec![[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]],
        };
        for w in [World::new(&[square()], None), World::new(&[cw], None)] {
            assert!(w.contains(p(0.5, 0.5)));
            assert_eq!(w.obstacle_at(p(0.5, 0.5)), Some(0));
            assert!(!w.contains(p(1.5, 0.5)));
            assert_eq!(w.clearance(p(-2.0, 0.5)), 2.0);
        }
    }

    #[test]
    fn circle_is_exact() {
        let w = World::new(
            &[Obstacle::Circle {
                center: [2.0, 1.0],
                radius: 0.5,
            }],
            None,
        );
        assert!(w.contains(p(2.1, 1.2)));
        assert_eq!(w.closest(p(2.1, 1.2), 1.0).map(|c| c.distance), Some(0.0));
        let c = w.closest(p(2.0, 4.0), 10.0);
        assert_eq!(c.map(|c| (c.point, c.distance)), Some((p(2.0, 1.5), 2.5)));
        // A direction no polygonisation would get exactly.
        let q = p(
            2.0 + 3.0 * math::cos(0.3_f64),
            1.0 + 3.0 * math::sin(0.3_f64),
        );
        assert!(close(w.clearance(q), 2.5));
    }

    #[test]
    fn wall_end_cap_is_round() {
        let w = World::new(
            &[Obstacle::Wall {
                points: vec![[0.0, 0.0], [4.0, 0.0], [4.0, 3.0]],
                thickness: 0.4,
            }],
            None,
        );
        // Beyond the first end, diagonally: round cap of radius 0.2.
        let c = w.closest(p(-3.0, 4.0), 10.0);
        let c = c.map(|c| (c.distance, c.point));
        assert!(c.is_some_and(|(d, q)| close(d, 4.8) && close(q.x, -0.12) && close(q.y, 0.16)));
        // Side of the first segment.
        assert!(close(w.clearance(p(2.0, -1.0)), 0.8));
        // Outside the joint corner: round, distance measured to (4, 0).
        assert!(close(w.clearance(p(7.0, -4.0)), 4.8));
        assert!(w.contains(p(4.1, 1.5)));
        assert!(!w.contains(p(4.3, 1.5)));
    }

    #[test]
    fn bounds_are_walls() {
        let b = Bounds {
            min: [0.0, 0.0],
            max: [10.0, 5.0],
        };
        let w = World::new(&[], Some(&b));
        assert_eq!(w.edge_count(), 4);
        let c = w.closest(p(2.0, 4.0), 10.0);
        assert_eq!(c.map(|c| (c.point, c.distance)), Some((p(2.0, 5.0), 1.0)));
        assert_eq!(w.clearance(p(9.5, 2.0)), 0.5);
        assert!(w.contains(p(11.0, 2.0)));
        assert!(w.contains(p(10.0, 2.0)));
        assert_eq!(w.obstacle_at(p(11.0, 2.0)), None);
        assert_eq!(w.clearance(p(-1.0, 2.0)), 0.0);
        assert!(!w.contains(p(5.0, 2.5)));
        assert!(w.segment_clear(p(1.0, 1.0), p(9.0, 4.0), 0.5));
        assert!(!w.segment_clear(p(1.0, 1.0), p(9.0, 4.8), 0.5));
        assert_eq!(World::new(&[], None).clearance(p(0.0, 0.0)), f64::INFINITY);
    }

    #[test]
    fn segment_clear_sees_obstacles_between() {
        let w = World::new(&[square()], None);
        assert!(!w.segment_clear(p(-1.0, 0.5), p(2.0, 0.5), 0.0));
        assert!(w.segment_clear(p(-1.0, 1.5), p(2.0, 1.5), 0.4));
        assert!(!w.segment_clear(p(-1.0, 1.5), p(2.0, 1.5), 0.5));
        // Starting inside.
        assert!(!w.segment_clear(p(0.5, 0.5), p(0.6, 0.5), 0.0));
    }

    #[test]
    fn first_contact_against_a_wall() {
        let w = World::new(
            &[Obstacle::Wall {
                points: vec![[5.0, -2.0], [5.0, 2.0]],
                thickness: 0.2,
            }],
            None,
        );
        // Disc radius 0.5 moving +x from 0 to 10: touches when x = 5 - 0.1 - 0.5.
        let t = w.first_contact(p(0.0, 0.0), p(10.0, 0.0), 0.5);
        assert!(close(t, 0.44));
        // Free move.
        assert_eq!(w.first_contact(p(0.0, 0.0), p(4.0, 0.0), 0.5), 1.0);
        // Touching, pushing in: blocked at once.
        let touching = p(4.4, 0.0);
        assert_eq!(w.first_contact(touching, p(4.5, 0.0), 0.5), 0.0);
        // Touching, sliding along or leaving: free.
        assert_eq!(w.first_contact(touching, p(4.4, 1.0), 0.5), 1.0);
        assert_eq!(w.first_contact(touching, p(4.0, 1.0), 0.5), 1.0);
        // Towards the round end cap at (5, 2), along y = 2.3: contact where
        // the disc centre is 0.6 from (5, 2), at x = 5 - sqrt(0.36 - 0.09).
        let t = w.first_contact(p(0.0, 2.3), p(10.0, 2.3), 0.5);
        assert!(close(t * 10.0, 5.0 - 0.27_f64.sqrt()));
        // After the clipped move the disc is at distance `clearance`.
        let a = p(0.0, 2.3);
        let stop = a + (p(10.0, 2.3) - a) * t;
        assert!(close(w.clearance(stop), 0.5));
    }

    /// [`World::fixed_first_contact`] as it was before the front-to-back
    /// search: every item listed along the whole segment.
    fn first_contact_of_all(w: &World, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> f64 {
        if w.outside_bounds(a) || w.region_at(a).is_some() {
            return 0.0;
        }
        let d: Vector2<f64> = b - a;
        let d_len = d.norm();
        if d_len.is_nan() || d_len <= 0.0 {
            return 1.0;
        }
        let mut t_min = 1.0_f64;
        let margin = clearance + TOUCH_TOLERANCE + 1e-9;
        let blocked = w.grid.near_segment(a, b, margin, |i| {
            w.contact(i, a, d, d_len, clearance, &mut t_min)
        });
        if blocked { 0.0 } else { t_min.clamp(0.0, 1.0) }
    }

    /// Walls of random points in the square `[c, c + 1]²` (segments
    /// crossing everywhere), a circle, and `random_world`-like polygons.
    fn knot(walls: usize, points: usize, c: f64, seed: u64) -> Vec<Obstacle> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut obstacles: Vec<Obstacle> = (0..walls)
            .map(|_| Obstacle::Wall {
                points: (0..points)
                    .map(|_| {
                        [
                            c + rng.random_range(0.0..1.0),
                            c + rng.random_range(0.0..1.0),
                        ]
                    })
                    .collect(),
                thickness: 0.001,
            })
            .collect();
        obstacles.push(Obstacle::Circle {
            center: [c - 3.0, c + 0.5],
            radius: 0.7,
        });
        obstacles
    }

    /// The front-to-back search gives the full scan's answer to the last
    /// bit: rays and fat sweeps of every length (short moves, sensor rays
    /// far past the world), from free points, from inside obstacles, from
    /// touching positions, in sparse and dense worlds, near the origin and
    /// at large coordinates.
    #[test]
    fn front_to_back_contact_is_the_full_scans() {
        let mut worlds = vec![random_world(3000, 7), random_world(200, 8)];
        for (c, seed) in [(5.0, 1), (-3.5e5, 2), (0.0, 3)] {
            worlds.push(World::new(&knot(3, 300, c, seed), None));
        }
        let bounds = Bounds {
            min: [-2.0, -2.0],
            max: [8.0, 8.0],
        };
        worlds.push(World::new(&knot(2, 200, 5.0, 4), Some(&bounds)));
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut checked = 0;
        for w in &worlds {
            let (lo, hi) = (w.grid.frame_box().0, w.grid.frame_box().1);
            for _ in 0..4000 {
                let mut a = Point2::new(
                    rng.random_range(lo[0] - 2.0..hi[0] + 2.0),
                    rng.random_range(lo[1] - 2.0..hi[1] + 2.0),
                );
                let clearance = [0.0, 0.0, 0.01, 0.2, 1.0, 3.0][rng.random_range(0..6_usize)];
                if rng.random_range(0..4) == 0 {
                    // Touching the nearest surface, or nearly.
                    if let Some(c) = w.closest(a, f64::INFINITY) {
                        let n = (a - c.point).try_normalize(0.0).unwrap_or_else(Vector2::x);
                        let e = [0.0, 1e-10, -1e-10, 2e-9][rng.random_range(0..4_usize)];
                        a = c.point + n * (clearance + e);
                    }
                }
                let length = [0.01, 0.3, 2.0, 30.0, 1000.0][rng.random_range(0..5_usize)];
                let angle = rng.random_range(0.0..std::f64::consts::TAU);
                let b = a + Vector2::new(math::cos(angle), math::sin(angle)) * length;
                let t = w.fixed_first_contact(a, b, clearance);
                let reference = first_contact_of_all(w, a, b, clearance);
                assert_eq!(
                    t.to_bits(),
                    reference.to_bits(),
                    "{a:?} → {b:?}, clearance {clearance}: {t} against {reference}"
                );
                checked += usize::from(t > 0.0 && t < 1.0);
            }
        }
        // Most rays end at a contact somewhere along them.
        assert!(checked > 3000, "{checked}");
    }

    /// [`World::fixed_first_contact`] over every primitive, without the
    /// grid.
    fn first_contact_brute(w: &World, a: Point2<f64>, b: Point2<f64>, clearance: f64) -> f64 {
        if w.outside_bounds(a) || w.region_at(a).is_some() {
            return 0.0;
        }
        let d: Vector2<f64> = b - a;
        let d_len = d.norm();
        if d_len.is_nan() || d_len <= 0.0 {
            return 1.0;
        }
        let mut t_min = 1.0_f64;
        let n = u32::try_from(w.capsules.len()).unwrap_or(u32::MAX);
        let blocked = (0..n).any(|i| w.contact(i, a, d, d_len, clearance, &mut t_min));
        if blocked { 0.0 } else { t_min.clamp(0.0, 1.0) }
    }

    /// Worlds with wide empty space between small dense clusters, where
    /// the walk skips empty slabs by the grid's distance transform: every
    /// cast, sweep and clearance test gives the answer of all the
    /// primitives, to the last bit, at grazing distances too.
    #[test]
    fn skipping_empty_space_keeps_every_answer() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        let mut worlds = Vec::new();
        for (spread, seed) in [(1000.0, 1_u64), (60.0, 2), (5.0e4, 3)] {
            let mut obstacles = Vec::new();
            // A dense cluster (fine cells), a few far circles and a long
            // thin wall across the empty space.
            for _ in 0..200 {
                let (x, y) = (
                    rng.random_range(0.0..0.05 * spread),
                    rng.random_range(0.0..0.05 * spread),
                );
                obstacles.push(Obstacle::Circle {
                    center: [x, y],
                    radius: rng.random_range(0.001..0.01) * spread,
                });
            }
            for _ in 0..6 {
                obstacles.push(Obstacle::Circle {
                    center: [rng.random_range(0.0..spread), rng.random_range(0.0..spread)],
                    radius: rng.random_range(0.0005..0.02) * spread,
                });
            }
            obstacles.push(Obstacle::Wall {
                points: vec![[0.2 * spread, 0.9 * spread], [0.9 * spread, 0.3 * spread]],
                thickness: 0.001 * spread,
            });
            let bounds = Bounds {
                min: [-0.1 * spread, -0.1 * spread],
                max: [1.1 * spread, 1.1 * spread],
            };
            let with_bounds = seed % 2 == 1;
            worlds.push((
                World::new(&obstacles, with_bounds.then_some(&bounds)),
                spread,
            ));
            let _ = seed;
        }
        let mut checked = 0;
        for (w, spread) in &worlds {
            let objects: Vec<Point2<f64>> = w.capsules.iter().map(|c| c.a).collect();
            for k in 0..3000 {
                let mut a = Point2::new(
                    rng.random_range(-0.2 * spread..1.2 * spread),
                    rng.random_range(-0.2 * spread..1.2 * spread),
                );
                let clearance = [0.0, 0.0, 0.001, 0.01, 0.1][rng.random_range(0..5_usize)] * spread;
                if k % 4 == 0 {
                    if let Some(c) = w.closest(a, f64::INFINITY) {
                        let n = (a - c.point).try_normalize(0.0).unwrap_or_else(Vector2::x);
                        let e = [0.0, 1e-10, -1e-10, 2e-9][rng.random_range(0..4_usize)];
                        a = c.point + n * (clearance + e);
                    }
                }
                // Towards a primitive's end (grazing it, or just past it),
                // or anywhere.
                let b = if k % 3 == 0 {
                    let q = objects[rng.random_range(0..objects.len())];
                    let side =
                        Vector2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                    let past = q + side
                        * (clearance + [0.0, 1e-9, 0.01][rng.random_range(0..3_usize)] * spread);
                    a + (past - a) * rng.random_range(0.5..2.0)
                } else {
                    let angle = rng.random_range(0.0..std::f64::consts::TAU);
                    let length = [0.01, 0.3, 1.0, 3.0][rng.random_range(0..4_usize)] * spread;
                    a + Vector2::new(math::cos(angle), math::sin(angle)) * length
                };
                let t = w.fixed_first_contact(a, b, clearance);
                let reference = first_contact_brute(w, a, b, clearance);
                assert_eq!(
                    t.to_bits(),
                    reference.to_bits(),
                    "{a:?} → {b:?}, clearance {clearance}: {t} against {reference}"
                );
                let clear = w.fixed_segment_clear(a, b, clearance);
                let all = !w.outside_bounds(a)
                    && !w.fixed_obstacle_touches(a)
                    && w.capsules.iter().all(|c| {
                        crate::geometry::segment_segment_distance(a, b, c.a, c.b) - c.radius
                            > clearance
                    });
                assert_eq!(clear, all, "{a:?} → {b:?}, clearance {clearance}");
                checked += usize::from(t > 0.0 && t < 1.0);
            }
        }
        assert!(checked > 2500, "{checked}");
    }

    /// A ray across empty space reads few slabs of cells: a count of
    /// work, not a timing.
    #[test]
    fn a_ray_across_empty_space_skips_its_slabs() {
        // Two clusters of 2 000 small circles at opposite corners of a
        // 1 km square: cells about 16 m wide, and a ray of about 1.2 km
        // between them crosses some 75 slabs, nearly all empty.
        let mut rng = ChaCha8Rng::seed_from_u64(32);
        let mut obstacles = Vec::new();
        for corner in [0.0, 950.0] {
            for _ in 0..2000 {
                obstacles.push(Obstacle::Circle {
                    center: [
                        corner + rng.random_range(0.0..50.0),
                        corner + rng.random_range(0.0..50.0),
                    ],
                    radius: 0.2,
                });
            }
        }
        let w = World::new(&obstacles, None);
        let (a, b) = (p(60.0, 60.0), p(940.0, 945.0));
        let slabs = || grid::SLABS.with(|v| v.get());
        let before = slabs();
        let t = w.first_contact(a, b, 0.0);
        let read = slabs() - before;
        assert_eq!(t.to_bits(), first_contact_brute(&w, a, b, 0.0).to_bits());
        assert_eq!(t, 1.0);
        assert!(read < 20, "{read} slabs read");
    }

    /// A sensor ray into a dense knot of segments reads the items up to
    /// its first contact, not those along its whole length: a count of
    /// work, not a timing.
    #[test]
    fn a_ray_into_a_knot_reads_few_items() {
        let w = World::new(&knot(5, 2000, 5.0, 5), None);
        let (a, b) = (p(0.0, 0.0), p(707.0, 707.0));
        let visits = || grid::VISITS.with(|v| v.get());
        let before = visits();
        let t = w.first_contact(a, b, 0.0);
        let front = visits() - before;
        let mut all = 0_u64;
        w.grid.near_segment(a, b, TOUCH_TOLERANCE + 1e-9, |_| {
            all += 1;
            false
        });
        assert_eq!(t.to_bits(), first_contact_of_all(&w, a, b, 0.0).to_bits());
        assert!(t > 0.0 && t < 0.01, "{t}");
        assert!(all > 10_000, "{all}");
        assert!(front < 200, "{front} of {all}");
    }

    /// Copies of obstacles, stacked on the originals (the same numbers),
    /// answer every query as the originals alone, to the last bit and with
    /// the same obstacle index (the first copy's), and are not listed in
    /// the grid: the work of a query does not grow with the copies.
    #[test]
    fn stacked_copies_answer_as_the_first_one() {
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let mut originals = knot(1, 40, 5.0, 6);
        originals.push(square());
        originals.push(Obstacle::Rect {
            min: [2.0, 1.0],
            max: [3.5, 4.0],
        });
        originals.push(Obstacle::Circle {
            center: [7.0, 2.0],
            radius: 1.2,
        });
        let n = originals.len();
        let stacked: Vec<Obstacle> = (0..60).flat_map(|_| originals.clone()).collect();
        let bounds = Bounds {
            min: [-5.0, -4.0],
            max: [12.0, 10.0],
        };
        let one = World::new(&originals, Some(&bounds));
        let mut many = World::new(&stacked, Some(&bounds));
        let unmerged = many.grid.listed();
        many.merge_copies();
        assert!(unmerged > 50 * many.grid.listed());
        assert_eq!(many.grid.listed(), one.grid.listed());
        assert_eq!(many.grid.listed_regions(), one.grid.listed_regions());
        for _ in 0..3000 {
            let a = p(rng.random_range(-6.0..13.0), rng.random_range(-5.0..11.0));
            let b = p(rng.random_range(-6.0..13.0), rng.random_range(-5.0..11.0));
            let r = [0.0, 0.1, 0.4][rng.random_range(0..3_usize)];
            let (x, y) = (one.closest(a, 3.0), many.closest(a, 3.0));
            assert_eq!(
                x.map(|c| c.distance.to_bits()),
                y.map(|c| c.distance.to_bits())
            );
            assert_eq!(
                x.map(|c| [c.point.x.to_bits(), c.point.y.to_bits()]),
                y.map(|c| [c.point.x.to_bits(), c.point.y.to_bits()])
            );
            assert_eq!(one.obstacle_near(a, r), many.obstacle_near(a, r));
            assert!(one.obstacle_near(a, r).is_none_or(|i| i < n));
            assert_eq!(one.contains(a), many.contains(a));
            assert_eq!(
                one.fixed_obstacle_touches(a),
                one.fixed_obstacle_near(a, 0.0).is_some()
            );
            assert_eq!(
                many.fixed_obstacle_touches(a),
                many.fixed_obstacle_near(a, 0.0).is_some()
            );
            if let Some(c) = x {
                // On a surface (or a rounding off it).
                assert_eq!(
                    many.fixed_obstacle_touches(c.point),
                    many.fixed_obstacle_near(c.point, 0.0).is_some()
                );
            }
            assert_eq!(one.segment_clear(a, b, r), many.segment_clear(a, b, r));
            assert_eq!(
                one.first_contact(a, b, r).to_bits(),
                many.first_contact(a, b, r).to_bits()
            );
        }
    }

    /// [`SegmentProbe::near`] answers as the exact test on every
    /// primitive: discs and segments, thin and thick, near and far, at
    /// segments tangent to a disc within a hair of the clearance, at large
    /// coordinates; and, away from the clearance's edge, without the exact
    /// distance.
    #[test]
    fn segment_probe_is_the_exact_test() {
        let mut rng = ChaCha8Rng::seed_from_u64(22);
        let mut exact = 0_u64;
        let mut tests = 0_u64;
        for scale in [1.0, 1e3, 3e5] {
            for _ in 0..20_000 {
                let q = |rng: &mut ChaCha8Rng| {
                    p(
                        scale + rng.random_range(-5.0..5.0),
                        rng.random_range(-5.0..5.0) - scale,
                    )
                };
                let c0 = q(&mut rng);
                let c = Capsule {
                    a: c0,
                    b: if rng.random_range(0..2) == 0 {
                        c0
                    } else {
                        q(&mut rng)
                    },
                    radius: [0.0, 0.05, 1.0, 3.0][rng.random_range(0..4_usize)],
                };
                let clearance = [0.0, 0.2, 1.0][rng.random_range(0..3_usize)];
                let (a, b) = if rng.random_range(0..3) == 0 {
                    // Tangent to the disc round c.a at the clearance, or a
                    // hair nearer or farther.
                    let u = Vector2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
                        .try_normalize(0.0)
                        .unwrap_or_else(Vector2::x);
                    let hair = [0.0, 1e-12, -1e-12, 1e-9, -1e-9][rng.random_range(0..5_usize)];
                    let foot = c.a + u * (c.radius + clearance + hair);
                    let along = Vector2::new(-u.y, u.x) * rng.random_range(0.1..4.0);
                    (foot - along, foot + along)
                } else {
                    (q(&mut rng), q(&mut rng))
                };
                let probe = SegmentProbe::new(a, b, clearance, 1e-9 * (scale + 10.0));
                let before = EXACT_TESTS.with(|n| n.get());
                let near = probe.near(&c);
                exact += EXACT_TESTS.with(|n| n.get()) - before;
                tests += 1;
                let reference = segment_segment_distance(a, b, c.a, c.b) - c.radius <= clearance;
                assert_eq!(near, reference, "{a:?}–{b:?} against {c:?} at {clearance}");
            }
        }
        // A third of the cases sit on the clearance's edge by construction
        // (those of them against segments and far from the tangent point
        // are decided by the box); most others need no exact distance.
        assert!(exact * 3 < tests, "{exact} exact of {tests}");
    }

    #[test]
    fn first_contact_inside_or_outside_the_arena() {
        let b = Bounds {
            min: [0.0, 0.0],
            max: [10.0, 10.0],
        };
        let w = World::new(&[square()], Some(&b));
        assert_eq!(w.first_contact(p(0.5, 0.5), p(0.6, 0.5), 0.1), 0.0);
        assert_eq!(w.first_contact(p(11.0, 5.0), p(12.0, 5.0), 0.1), 0.0);
        let t = w.first_contact(p(5.0, 5.0), p(15.0, 5.0), 1.0);
        assert!(close(t, 0.4));
    }

    #[test]
    fn large_ring_containment_matches_point_in_polygon() {
        // A 500-vertex star (concave), tested through the ray-crossing path.
        let ring: Vec<[f64; 2]> = (0..500)
            .map(|i| {
                let a = std::f64::consts::TAU * f64::from(i) / 500.0;
                let r = if i % 2 == 0 { 5.0 } else { 3.0 };
                [10.0 + r * math::cos(a), 10.0 + r * math::sin(a)]
            })
            .collect();
        let points: Vec<Point2<f64>> = ring.iter().map(|&q| point(q)).collect();
        let w = World::new(&[Obstacle::Polygon { points: ring }], None);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut inside = 0;
        for _ in 0..5000 {
            let q = p(rng.random_range(4.0..16.0), rng.random_range(4.0..16.0));
            let expected = point_in_polygon(q, &points);
            assert_eq!(w.region_at(q).is_some(), expected, "at {q}");
            inside += usize::from(expected);
        }
        assert!(inside > 1000);
    }

    /// A comb of 2 000 full-height teeth: every horizontal line through the
    /// teeth meets 4 000 edges, so n / 4 bands listed 4 000 edges in each of
    /// 2 000 bands (8·10⁶; a 20 000-vertex comb 200 MB). The lists stay
    /// within 10 edges per vertex, and containment is unchanged.
    #[test]
    #[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
    fn a_ring_of_tall_edges_is_banded_in_linear_memory() {
        let (teeth, w, h) = (2000, 0.01, 10.0);
        let mut ring = Vec::new();
        for i in 0..teeth {
            let x = 2.0 * w * f64::from(i);
            ring.extend([[x, 0.1], [x, h], [x + w, h], [x + w, 0.1]]);
        }
        ring.last_mut().unwrap()[1] = 0.0;
        ring.push([0.0, 0.0]);
        let n = ring.len();
        let points: Vec<Point2<f64>> = ring.iter().map(|&q| point(q)).collect();
        let world = World::new(&[Obstacle::Polygon { points: ring }], None);
        let bands = world.regions[0].bands.as_ref().unwrap();
        assert!(
            bands.edges.len() <= 10 * n,
            "{} edges listed",
            bands.edges.len()
        );
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut inside = 0;
        for _ in 0..5000 {
            let q = p(rng.random_range(-1.0..41.0), rng.random_range(-1.0..11.0));
            let expected = point_in_polygon(q, &points);
            assert_eq!(world.region_at(q).is_some(), expected, "at {q}");
            inside += usize::from(expected);
        }
        assert!(inside > 1000);
    }

    #[test]
    fn random_world_has_the_requested_edges() {
        for edges in [4, 5, 6, 7, 100, 1000] {
            assert_eq!(random_world(edges, 7).edge_count(), edges);
        }
        let (a, b) = (random_world(100, 3), random_world(100, 3));
        assert_eq!(a.obstacles(), b.obstacles());
    }
}
