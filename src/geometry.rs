//! Plane geometry on [`nalgebra`] points and vectors, world frame, metres.
//!
//! The helpers here are exact up to floating-point rounding: circles are true
//! circles (not polygonised), rectangles are true rectangles, and a thick wall
//! is the union of [`Capsule`]s, one per polyline segment (so its end caps and
//! its joints are round).
//!
//! Polygons are slices of vertices forming a closed ring (the last vertex
//! connects back to the first and is not repeated), of either winding.

use crate::math;
use nalgebra::{Point2, Vector2};

/// Converts a JSON `[x, y]` pair to a point (m, world frame).
pub fn point(xy: [f64; 2]) -> Point2<f64> {
    Point2::new(xy[0], xy[1])
}

/// z component of the 2-D cross product `u × v`.
pub fn cross(u: Vector2<f64>, v: Vector2<f64>) -> f64 {
    u.x * v.y - u.y * v.x
}

/// Orientation of `c` relative to the directed line `a → b`: positive when
/// `c` is to the left (counter-clockwise), negative to the right, zero when
/// collinear. Twice the signed area of the triangle `a b c` (m²).
pub fn orient(a: Point2<f64>, b: Point2<f64>, c: Point2<f64>) -> f64 {
    cross(b - a, c - a)
}

/// The point of segment `a–b` closest to `p`. A degenerate segment
/// (`a == b`) returns `a`.
pub fn closest_point_on_segment(p: Point2<f64>, a: Point2<f64>, b: Point2<f64>) -> Point2<f64> {
    let ab = b - a;
    let len2 = ab.norm_squared();
    // Not positive and finite (`0 < len2 ≤ f64::MAX`, which a NaN fails;
    // two comparisons, where `is_finite` becomes a float-class test).
    if !(len2 > 0.0 && len2 <= f64::MAX) {
        return a;
    }
    let t = ((p - a).dot(&ab) / len2).clamp(0.0, 1.0);
    a + ab * t
}

/// Distance (m) from `p` to segment `a–b`.
pub fn point_segment_distance(p: Point2<f64>, a: Point2<f64>, b: Point2<f64>) -> f64 {
    (p - closest_point_on_segment(p, a, b)).norm()
}

/// The in-range 8-connected neighbours of node `(i, j)` of a lattice of
/// `ni × nj` nodes (indices from 0): `(a, b, diagonal)`, in a fixed order
/// (by column `i − 1`, `i`, `i + 1`, then row), for the lattice walks of
/// the preset checks and the shortest-path search.
pub fn lattice_neighbours(
    i: usize,
    j: usize,
    ni: usize,
    nj: usize,
) -> impl Iterator<Item = (usize, usize, bool)> {
    const OFFSETS: [(isize, isize); 8] = [
        (-1, -1),
        (-1, 0),
        (-1, 1),
        (0, -1),
        (0, 1),
        (1, -1),
        (1, 0),
        (1, 1),
    ];
    OFFSETS.into_iter().filter_map(move |(di, dj)| {
        let a = i.checked_add_signed(di)?;
        let b = j.checked_add_signed(dj)?;
        (a < ni && b < nj).then_some((a, b, di != 0 && dj != 0))
    })
}

/// Signed area of a polygon (m²): positive for a counter-clockwise ring,
/// negative for a clockwise one, 0 for fewer than 3 vertices.
pub fn polygon_signed_area(points: &[Point2<f64>]) -> f64 {
    let Some(&first) = points.first() else {
        return 0.0;
    };
    // Shoelace formula relative to the first vertex (better conditioned far
    // from the origin).
    let mut twice = 0.0;
    for w in points.windows(2) {
        twice += cross(w[0] - first, w[1] - first);
    }
    0.5 * twice
}

/// Whether `p` lies inside the polygon `points` (even–odd rule, so either
/// winding works). Points exactly on the boundary may go either way; callers
/// that need "inside or on" also test the distance to the edges.
pub fn point_in_polygon(p: Point2<f64>, points: &[Point2<f64>]) -> bool {
    let n = points.len();
    if n < 3 {
        return false;
    }
    let mut inside = false;
    let mut j = n - 1;
    for i in 0..n {
        let (pi, pj) = (points[i], points[j]);
        if (pi.y > p.y) != (pj.y > p.y) {
            let x = pi.x + (p.y - pi.y) * (pj.x - pi.x) / (pj.y - pi.y);
            if p.x < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

/// Whether `c` (known collinear with `a–b`) lies within the segment's box.
fn on_collinear_segment(a: Point2<f64>, b: Point2<f64>, c: Point2<f64>) -> bool {
    c.x >= a.x.min(b.x) && c.x <= a.x.max(b.x) && c.y >= a.y.min(b.y) && c.y <= a.y.max(b.y)
}

/// Whether the closed segments `a–b` and `c–d` share at least one point
/// (crossing, touching or overlapping).
pub fn segments_intersect(a: Point2<f64>, b: Point2<f64>, c: Point2<f64>, d: Point2<f64>) -> bool {
    let d1 = orient(c, d, a);
    let d2 = orient(c, d, b);
    let d3 = orient(a, b, c);
    let d4 = orient(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_collinear_segment(c, d, a))
        || (d2 == 0.0 && on_collinear_segment(c, d, b))
        || (d3 == 0.0 && on_collinear_segment(a, b, c))
        || (d4 == 0.0 && on_collinear_segment(a, b, d))
}

/// Distance (m) between the closed segments `a–b` and `c–d` (0 when they
/// intersect).
pub fn segment_segment_distance(
    a: Point2<f64>,
    b: Point2<f64>,
    c: Point2<f64>,
    d: Point2<f64>,
) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

/// Distance (m) from `p` to the axis-aligned box `[lo, hi]` (0 inside).
pub fn point_box_distance(p: Point2<f64>, lo: Point2<f64>, hi: Point2<f64>) -> f64 {
    let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
    let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
    math::hypot(dx, dy)
}

/// Distance (m) between segment `a–b` and the axis-aligned box `[lo, hi]`
/// (0 when they meet). When they are disjoint the nearest pair involves an
/// endpoint of the segment or a corner of the box (two disjoint convex
/// polygons).
pub fn segment_box_distance(
    a: Point2<f64>,
    b: Point2<f64>,
    lo: Point2<f64>,
    hi: Point2<f64>,
) -> f64 {
    // Liang–Barsky clipping of the segment against the box.
    let d = b - a;
    let mut t_lo = 0.0_f64;
    let mut t_hi = 1.0_f64;
    let mut meets = true;
    for (s, dd, l, h) in [(a.x, d.x, lo.x, hi.x), (a.y, d.y, lo.y, hi.y)] {
        if dd == 0.0 {
            if s < l || s > h {
                meets = false;
                break;
            }
            continue;
        }
        let (t1, t2) = ((l - s) / dd, (h - s) / dd);
        let (t1, t2) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
        t_lo = t_lo.max(t1);
        t_hi = t_hi.min(t2);
        if t_lo > t_hi {
            meets = false;
            break;
        }
    }
    if meets {
        return 0.0;
    }
    let corners = [lo, Point2::new(hi.x, lo.y), hi, Point2::new(lo.x, hi.y)];
    corners
        .iter()
        .map(|&c| point_segment_distance(c, a, b))
        .fold(
            point_box_distance(a, lo, hi).min(point_box_distance(b, lo, hi)),
            f64::min,
        )
}

/// Whether edges `i < j` of the ring `points` meet where they should not:
/// non-adjacent edges must not touch at all; adjacent edges may share only
/// their common vertex.
fn edges_conflict(points: &[Point2<f64>], i: usize, j: usize) -> bool {
    let n = points.len();
    let (a, b) = (points[i], points[(i + 1) % n]);
    let (c, d) = (points[j], points[(j + 1) % n]);
    if j == i + 1 {
        // Shared vertex b == c: they overlap beyond it iff collinear and
        // folding back.
        orient(a, b, d) == 0.0 && (b - a).dot(&(d - c)) < 0.0
    } else if i == 0 && j == n - 1 {
        // Shared vertex a == d.
        orient(c, d, b) == 0.0 && (d - c).dot(&(b - a)) < 0.0
    } else {
        segments_intersect(a, b, c, d)
    }
}

/// Rings with more vertices than this are checked through a grid of
/// their edges' boxes rather than pair by pair.
const SELF_INTERSECTION_BRUTE_MAX: usize = 64;

/// The first pair of edges `(i, j)`, `i < j` (smallest `i`, then smallest
/// `j`), of a polygon ring that meet where they should not, or `None` if
/// the ring is simple. Edge `i` joins vertex `i` to vertex `i + 1` (the last
/// edge closes the ring). Non-adjacent edges must not touch at all; adjacent
/// edges may share only their common vertex (an edge folding back onto its
/// neighbour counts as self-intersection). Small rings are checked pair by
/// pair (O(n²)); larger ones only test pairs whose boxes overlap, found
/// with a uniform grid of the edges' boxes (about O(n) for
/// rings without many overlapping boxes), and when that takes more than 32
/// tests per edge (or the grid more than 64 cell reads per edge), a
/// Shamos–Hoey sweep line decides in O(n log n) (its pair is a conflicting
/// one, not necessarily the first).
pub fn polygon_self_intersection(points: &[Point2<f64>]) -> Option<(usize, usize)> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    if n <= SELF_INTERSECTION_BRUTE_MAX {
        return (0..n)
            .flat_map(|i| ((i + 1)..n).map(move |j| (i, j)))
            .find(|&(i, j)| edges_conflict(points, i, j));
    }
    let boxes: Vec<[f64; 4]> = (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            [a.x.min(b.x), a.y.min(b.y), a.x.max(b.x), a.y.max(b.y)]
        })
        .collect();
    let Some(grid) = EdgeGrid::new(&boxes) else {
        return sweep_self_intersection(points);
    };
    // Pairs of overlapping boxes tested, and cell entries read, before
    // falling back to the sweep.
    let mut budget = SELF_INTERSECTION_PAIRS_PER_EDGE.saturating_mul(n);
    let mut reads = SELF_INTERSECTION_READS_PER_EDGE.saturating_mul(n);
    for (i, bi) in boxes.iter().enumerate() {
        let mut first: Option<usize> = None;
        let (c0, r0) = grid.cell(bi[0], bi[1]);
        let (c1, r1) = grid.cell(bi[2], bi[3]);
        for r in r0..=r1 {
            for c in c0..=c1 {
                for &j in grid.items(c, r) {
                    if reads == 0 {
                        return sweep_self_intersection(points);
                    }
                    reads -= 1;
                    let bj = boxes[j];
                    let lo = [bi[0].max(bj[0]), bi[1].max(bj[1])];
                    // Boxes overlap (boundaries included), and this is the
                    // one cell holding the overlap's lower corner, so that
                    // each pair is seen once.
                    if lo[0] > bi[2].min(bj[2])
                        || lo[1] > bi[3].min(bj[3])
                        || grid.cell(lo[0], lo[1]) != (c, r)
                    {
                        continue;
                    }
                    if budget == 0 {
                        return sweep_self_intersection(points);
                    }
                    budget -= 1;
                    if j > i && first.is_none_or(|f| j < f) && edges_conflict(points, i, j) {
                        first = Some(j);
                    }
                }
            }
        }
        if let Some(j) = first {
            return Some((i, j));
        }
    }
    None
}

/// Pairs of edges with overlapping boxes [`polygon_self_intersection`]
/// tests per edge before it switches to the sweep line.
const SELF_INTERSECTION_PAIRS_PER_EDGE: usize = 32;

/// Grid cell entries [`polygon_self_intersection`] reads per edge before it
/// switches to the sweep line (long edges cover many cells).
const SELF_INTERSECTION_READS_PER_EDGE: usize = 64;

/// Most cell entries per box, on average, of an [`EdgeGrid`].
const EDGE_GRID_ENTRIES_PER_BOX: usize = 16;

/// A uniform grid over boxes `[min x, min y, max x, max y]` (finite): about
/// one square cell per box over their common extent, each box listed in
/// every cell it touches (compressed rows: `start[k]..start[k + 1]` into
/// `items` for cell `k = row · cols + col`).
///
/// Points map to cells by a monotone, clamped floor, so a box's cells are
/// the range between its corners' cells and the cell of any point of a box
/// is one of them.
struct EdgeGrid {
    x0: f64,
    y0: f64,
    inv_h: f64,
    cols: usize,
    rows: usize,
    start: Vec<usize>,
    items: Vec<usize>,
}

impl EdgeGrid {
    /// The grid of `boxes`, or `None` when they would be listed more than
    /// [`EDGE_GRID_ENTRIES_PER_BOX`] times each on average (many long
    /// edges).
    fn new(boxes: &[[f64; 4]]) -> Option<EdgeGrid> {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for b in boxes {
            lo = [lo[0].min(b[0]), lo[1].min(b[1])];
            hi = [hi[0].max(b[2]), hi[1].max(b[3])];
        }
        let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
        let n = boxes.len().max(1) as f64;
        // Side of a cell: the extent's area shared out among the boxes (or
        // its length, for a flat extent); 1 for a single point.
        // At most 2n cells along an axis (and 4n in all) whatever the shape.
        let limit = 2.0 * n;
        let side = if w > 0.0 && h > 0.0 {
            (w * h / n).sqrt()
        } else {
            w.max(h) / n
        }
        .max(w.max(h) / limit);
        let side = if side > 0.0 && side.is_finite() {
            side
        } else {
            1.0
        };
        let inv_h = 1.0 / side;
        let cols = ((w * inv_h).floor().min(limit) as usize).saturating_add(1);
        let rows = ((h * inv_h).floor().min(limit) as usize)
            .saturating_add(1)
            .min((4 * boxes.len()).div_ceil(cols).max(1));
        let mut grid = EdgeGrid {
            x0: lo[0],
            y0: lo[1],
            inv_h,
            cols,
            rows,
            start: Vec::new(),
            items: Vec::new(),
        };
        let cap = EDGE_GRID_ENTRIES_PER_BOX.saturating_mul(boxes.len());
        let mut entries = 0usize;
        for b in boxes {
            let (c0, r0) = grid.cell(b[0], b[1]);
            let (c1, r1) = grid.cell(b[2], b[3]);
            entries = entries.saturating_add((c1 - c0 + 1).saturating_mul(r1 - r0 + 1));
            if entries > cap {
                return None;
            }
        }
        // Counting sort of (cell, box) memberships into compressed rows.
        let mut count = vec![0usize; cols * rows + 1];
        for b in boxes {
            let (c0, r0) = grid.cell(b[0], b[1]);
            let (c1, r1) = grid.cell(b[2], b[3]);
            for r in r0..=r1 {
                for c in c0..=c1 {
                    count[r * cols + c + 1] += 1;
                }
            }
        }
        for k in 1..count.len() {
            count[k] += count[k - 1];
        }
        let mut next = count.clone();
        let mut items = vec![0usize; entries];
        for (i, b) in boxes.iter().enumerate() {
            let (c0, r0) = grid.cell(b[0], b[1]);
            let (c1, r1) = grid.cell(b[2], b[3]);
            for r in r0..=r1 {
                for c in c0..=c1 {
                    let k = r * cols + c;
                    items[next[k]] = i;
                    next[k] += 1;
                }
            }
        }
        grid.start = count;
        grid.items = items;
        Some(grid)
    }

    /// The cell `(col, row)` of a point, clamped to the grid.
    fn cell(&self, x: f64, y: f64) -> (usize, usize) {
        // The casts saturate (a negative offset from rounding gives 0).
        let c = (((x - self.x0) * self.inv_h) as usize).min(self.cols - 1);
        let r = (((y - self.y0) * self.inv_h) as usize).min(self.rows - 1);
        (c, r)
    }

    /// The boxes listed in cell `(col, row)`.
    fn items(&self, c: usize, r: usize) -> &[usize] {
        let k = r * self.cols + c;
        &self.items[self.start[k]..self.start[k + 1]]
    }
}

/// Shamos–Hoey sweep line: whether any two edges of the ring conflict (as
/// [`edges_conflict`] decides), in O(n log n) comparisons whatever the
/// shape (the box grid's worst case is a ring of many long edges whose boxes
/// overlap, such as a star with thousands of spikes). Returns a
/// conflicting pair `(i, j)`, `i < j`, not necessarily the first.
///
/// Edges are ordered left to right (by x, then y); at each endpoint, in
/// that order, an edge enters the sweep status (ordered by height at the
/// sweep position) and is tested against its neighbours there, or leaves
/// it and its two neighbours are tested against each other. Any two
/// intersecting edges are neighbours at some event before the first
/// intersection point, so the first conflict found proves one exists.
fn sweep_self_intersection(points: &[Point2<f64>]) -> Option<(usize, usize)> {
    let n = points.len();
    let lex = |a: Point2<f64>, b: Point2<f64>| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y));
    // Each edge as (left, right) endpoints.
    let ends: Vec<(Point2<f64>, Point2<f64>)> = (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            if lex(a, b).is_le() { (a, b) } else { (b, a) }
        })
        .collect();
    // Events: (point, 0 = enter / 1 = leave, edge). Entering first at a
    // shared point, so that edges meeting there are compared.
    let mut events: Vec<(Point2<f64>, u8, usize)> = Vec::with_capacity(2 * n);
    for (i, &(l, r)) in ends.iter().enumerate() {
        events.push((l, 0, i));
        events.push((r, 1, i));
    }
    math::sort_stable_by(&mut events, |a, b| {
        lex(a.0, b.0)
            .then(a.1.cmp(&b.1))
            .then(a.2.cmp(&b.2))
            .is_lt()
    });
    let pair = |i: usize, j: usize| (i.min(j), i.max(j));
    let conflict = |i: usize, j: usize| edges_conflict(points, i.min(j), i.max(j));
    // Is edge `s` (entering at its left end) below edge `t` in the status?
    let below = |s: usize, t: usize| -> bool {
        let (sl, sr) = ends[s];
        let (tl, tr) = ends[t];
        let o = orient(tl, tr, sl);
        if o != 0.0 {
            return o < 0.0;
        }
        let o = orient(tl, tr, sr);
        if o != 0.0 {
            return o < 0.0;
        }
        s < t
    };
    let mut status: Vec<usize> = Vec::new();
    for &(_, kind, i) in &events {
        if kind == 0 {
            let k = status.partition_point(|&t| !below(i, t));
            status.insert(k, i);
            if k > 0 && conflict(i, status[k - 1]) {
                return Some(pair(i, status[k - 1]));
            }
            if let Some(&next) = status.get(k + 1) {
                if conflict(i, next) {
                    return Some(pair(i, next));
                }
            }
        } else if let Some(k) = status.iter().position(|&t| t == i) {
            status.remove(k);
            if k > 0 {
                if let Some(&next) = status.get(k) {
                    let prev = status[k - 1];
                    if conflict(prev, next) {
                        return Some(pair(prev, next));
                    }
                }
            }
        }
    }
    None
}

/// A capsule: every point within `radius` (m, ≥ 0) of the segment `a–b`
/// (world frame). A zero-length segment is a disc; a zero radius is the bare
/// segment. Circles, polygon and rectangle edges, wall segments and arena
/// walls are all stored as capsules in [`crate::world::World`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// First end of the core segment (m).
    pub a: Point2<f64>,
    /// Second end of the core segment (m).
    pub b: Point2<f64>,
    /// Radius around the segment (m), ≥ 0.
    pub radius: f64,
}

impl Capsule {
    /// Signed distance (m) from `p` to the capsule's surface: positive
    /// outside, ≤ 0 inside (negative only for `radius > 0`).
    pub fn signed_distance(&self, p: Point2<f64>) -> f64 {
        point_segment_distance(p, self.a, self.b) - self.radius
    }

    /// Distance (m) from `p` to the capsule (0 inside).
    pub fn distance(&self, p: Point2<f64>) -> f64 {
        self.signed_distance(p).max(0.0)
    }

    /// The point of the capsule's surface closest to `p`, for `p` outside
    /// (for `p` inside, the closest point of the core segment is returned
    /// when `p` is on it, else the surface point along the outward ray).
    pub fn closest_point(&self, p: Point2<f64>) -> Point2<f64> {
        self.surface_point(p, closest_point_on_segment(p, self.a, self.b))
    }

    /// [`Capsule::closest_point`] for `p`, given `q`, the closest point of
    /// the core segment to `p` ([`closest_point_on_segment`]), for a
    /// caller that has it already.
    pub fn surface_point(&self, p: Point2<f64>, q: Point2<f64>) -> Point2<f64> {
        self.surface_point_at(p, q, (p - q).norm())
    }

    /// [`Capsule::surface_point`] given also `len`, `(p − q).norm()`, for a
    /// caller that has computed it (the same bits).
    pub fn surface_point_at(&self, p: Point2<f64>, q: Point2<f64>, len: f64) -> Point2<f64> {
        if self.radius <= 0.0 || len <= 0.0 {
            return q;
        }
        q + (p - q) * (self.radius / len)
    }

    /// Smallest `t ≥ 0` at which the moving point `s + t·d` comes within
    /// `radius + inflate` of the core segment (`Some(0.0)` if it already
    /// is), or `None` if it never does. Exact ray–capsule intersection: the
    /// earliest entry into the union of the two end discs and the body
    /// rectangle.
    pub fn first_entry(&self, s: Point2<f64>, d: Vector2<f64>, inflate: f64) -> Option<f64> {
        self.entry_from(s, inflate).first_entry(d)
    }

    /// The part of [`Capsule::first_entry`] from `s` that does not depend
    /// on the move, for many moves from one point (a range scan's rays).
    pub fn entry_from(&self, s: Point2<f64>, inflate: f64) -> EntryFrom {
        let r = self.radius + inflate;
        let disc = |c: Point2<f64>| {
            let m = s - c;
            (m, m.norm_squared() - r * r)
        };
        let ab = self.b - self.a;
        let len = ab.norm();
        let body = (len > 0.0).then(|| {
            let u = ab / len;
            let v = Vector2::new(-u.y, u.x);
            let rel = s - self.a;
            (u, v, rel.dot(&u), rel.dot(&v))
        });
        EntryFrom {
            ends: [disc(self.a), disc(self.b)],
            body,
            len,
            r,
        }
    }
}

/// A capsule seen from a start point `s` ([`Capsule::entry_from`]): the end
/// discs' `s − c` and `|s − c|² − r²`, and the body's axes with `s`'s
/// coordinates along them.
#[derive(Clone, Copy, Debug)]
pub struct EntryFrom {
    ends: [(Vector2<f64>, f64); 2],
    body: Option<(Vector2<f64>, Vector2<f64>, f64, f64)>,
    len: f64,
    r: f64,
}

impl EntryFrom {
    /// [`Capsule::first_entry`] of the move `s + t·d`.
    pub fn first_entry(&self, d: Vector2<f64>) -> Option<f64> {
        let mut best: Option<f64> = None;
        let mut take = |t: Option<f64>| {
            if let Some(t) = t {
                if best.is_none_or(|b| t < b) {
                    best = Some(t);
                }
            }
        };
        for (m, k) in self.ends {
            take(ray_disc_entry(m, k, d));
        }
        if let Some((u, v, su, sv)) = self.body {
            take(ray_slabs_entry([
                (su, d.dot(&u), 0.0, self.len),
                (sv, d.dot(&v), -self.r, self.r),
            ]));
        }
        best
    }
}

/// Earliest `t ≥ 0` with `|s + t·d − c| ≤ r`, given `m = s − c` and
/// `k = |m|² − r²`.
fn ray_disc_entry(m: Vector2<f64>, k: f64, d: Vector2<f64>) -> Option<f64> {
    if k <= 0.0 {
        return Some(0.0);
    }
    let a = d.norm_squared();
    let b = m.dot(&d);
    if a <= 0.0 || b >= 0.0 {
        return None;
    }
    let disc = b * b - a * k;
    if disc < 0.0 {
        return None;
    }
    // Smaller root of a t² + 2 b t + k = 0, in the cancellation-free form.
    Some(k / (-b + disc.sqrt()))
}

/// Earliest `t ≥ 0` at which `start + t·dir` is inside every slab
/// `[lo, hi]`, each given as `(start, dir, lo, hi)`.
fn ray_slabs_entry(slabs: [(f64, f64, f64, f64); 2]) -> Option<f64> {
    let mut t_lo = 0.0_f64;
    let mut t_hi = f64::INFINITY;
    for (s, d, lo, hi) in slabs {
        if d == 0.0 {
            if s < lo || s > hi {
                return None;
            }
            continue;
        }
        let (t1, t2) = ((lo - s) / d, (hi - s) / d);
        let (t1, t2) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
        t_lo = t_lo.max(t1);
        t_hi = t_hi.min(t2);
        if t_lo > t_hi {
            return None;
        }
    }
    Some(t_lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    #[test]
    fn lattice_neighbours_stay_in_range_in_a_fixed_order() {
        let all: Vec<_> = lattice_neighbours(1, 1, 3, 3).collect();
        assert_eq!(
            all,
            vec![
                (0, 0, true),
                (0, 1, false),
                (0, 2, true),
                (1, 0, false),
                (1, 2, false),
                (2, 0, true),
                (2, 1, false),
                (2, 2, true),
            ]
        );
        let corner: Vec<_> = lattice_neighbours(0, 0, 3, 2).collect();
        assert_eq!(corner, vec![(0, 1, false), (1, 0, false), (1, 1, true)]);
        let far: Vec<_> = lattice_neighbours(2, 1, 3, 2).collect();
        assert_eq!(far, vec![(1, 0, true), (1, 1, false), (2, 0, false)]);
        assert_eq!(lattice_neighbours(0, 0, 1, 1).count(), 0);
    }

    #[test]
    fn closest_point_on_segment_clamps_to_ends() {
        let (a, b) = (p(0.0, 0.0), p(2.0, 0.0));
        assert_eq!(closest_point_on_segment(p(1.0, 3.0), a, b), p(1.0, 0.0));
        assert_eq!(closest_point_on_segment(p(-1.0, 1.0), a, b), a);
        assert_eq!(closest_point_on_segment(p(5.0, -1.0), a, b), b);
        assert_eq!(closest_point_on_segment(p(5.0, -1.0), a, a), a);
    }

    #[test]
    fn signed_area_and_winding() {
        let ccw = [p(0.0, 0.0), p(2.0, 0.0), p(2.0, 1.0), p(0.0, 1.0)];
        let mut cw = ccw;
        cw.reverse();
        assert_eq!(polygon_signed_area(&ccw), 2.0);
        assert_eq!(polygon_signed_area(&cw), -2.0);
        assert_eq!(
            polygon_signed_area(&[p(0.0, 0.0), p(1.0, 1.0), p(2.0, 2.0)]),
            0.0
        );
    }

    #[test]
    fn point_in_polygon_either_winding() {
        // A concave "L".
        let ccw = [
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 1.0),
            p(1.0, 1.0),
            p(1.0, 2.0),
            p(0.0, 2.0),
        ];
        let mut cw = ccw;
        cw.reverse();
        for poly in [&ccw[..], &cw[..]] {
            assert!(point_in_polygon(p(0.5, 0.5), poly));
            assert!(point_in_polygon(p(0.5, 1.5), poly));
            assert!(!point_in_polygon(p(1.5, 1.5), poly));
            assert!(!point_in_polygon(p(-0.5, 0.5), poly));
        }
    }

    #[test]
    fn segment_intersection_cases() {
        let (a, b) = (p(0.0, 0.0), p(2.0, 2.0));
        assert!(segments_intersect(a, b, p(0.0, 2.0), p(2.0, 0.0)));
        assert!(
            segments_intersect(a, b, p(1.0, 1.0), p(3.0, 0.0)),
            "touching"
        );
        assert!(
            segments_intersect(a, b, p(1.0, 1.0), p(3.0, 3.0)),
            "overlap"
        );
        assert!(
            !segments_intersect(a, b, p(3.0, 3.0), p(4.0, 4.0)),
            "collinear apart"
        );
        assert!(
            !segments_intersect(a, b, p(1.0, 0.0), p(2.0, 1.0)),
            "parallel"
        );
        assert_eq!(
            segment_segment_distance(a, b, p(1.0, 0.0), p(2.0, 1.0)),
            0.5_f64.sqrt()
        );
        assert_eq!(
            segment_segment_distance(a, b, p(0.0, 2.0), p(2.0, 0.0)),
            0.0
        );
    }

    #[test]
    fn segment_box_distance_cases() {
        let (lo, hi) = (p(0.0, 0.0), p(2.0, 1.0));
        assert_eq!(segment_box_distance(p(-1.0, 0.5), p(3.0, 0.5), lo, hi), 0.0);
        assert_eq!(segment_box_distance(p(1.0, 0.5), p(1.2, 0.6), lo, hi), 0.0);
        assert_eq!(segment_box_distance(p(-1.0, 3.0), p(3.0, 3.0), lo, hi), 2.0);
        // Diagonal passing the corner (2, 1) at distance sqrt(2)/2.
        let d = segment_box_distance(p(2.0, 3.0), p(4.0, 1.0), lo, hi);
        assert!((d - 2.0_f64.sqrt()).abs() < 1e-15);
        let d = segment_box_distance(p(3.0, 0.0), p(5.0, -2.0), lo, hi);
        assert_eq!(d, 1.0);
        assert_eq!(
            segment_box_distance(p(3.0, 2.0), p(3.0, 2.0), lo, hi),
            2.0_f64.sqrt()
        );
    }

    #[test]
    fn self_intersection_names_edges() {
        let square = [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)];
        assert_eq!(polygon_self_intersection(&square), None);
        let bowtie = [p(0.0, 0.0), p(1.0, 1.0), p(1.0, 0.0), p(0.0, 1.0)];
        assert_eq!(polygon_self_intersection(&bowtie), Some((0, 2)));
        // Edge 1 folds back onto edge 0.
        let fold = [p(0.0, 0.0), p(2.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)];
        assert_eq!(polygon_self_intersection(&fold), Some((0, 1)));
        let triangle = [p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)];
        assert_eq!(polygon_self_intersection(&triangle), None);
    }

    /// A star ring of `n` vertices, optionally with vertex `k` pushed across
    /// the ring so that its edges cross others.
    fn star(n: usize, broken: Option<usize>) -> Vec<Point2<f64>> {
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                let r = if broken == Some(i) {
                    -3.0
                } else if i % 2 == 0 {
                    1.0
                } else {
                    2.0
                };
                p(r * math::cos(a), r * math::sin(a))
            })
            .collect()
    }

    #[test]
    fn the_sweep_agrees_with_pairwise() {
        for n in [10, 65, 300] {
            assert_eq!(sweep_self_intersection(&star(n, None)), None, "n = {n}");
            for k in [0, 1, n / 2, n - 1] {
                let ring = star(n, Some(k));
                let found = sweep_self_intersection(&ring);
                assert!(
                    found.is_some_and(|(i, j)| i < j && edges_conflict(&ring, i, j)),
                    "n = {n}, k = {k}: {found:?}"
                );
            }
        }
        // A dense spiky star: the box grid's worst case goes to the sweep.
        let spikes: Vec<Point2<f64>> = (0..4000)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(k) / 4000.0;
                let r = if k % 2 == 0 { 20.0 } else { 10.0 };
                p(r * math::cos(a), r * math::sin(a))
            })
            .collect();
        assert_eq!(polygon_self_intersection(&spikes), None);
        let mut crossed = spikes.clone();
        crossed.swap(1000, 1002);
        let found = polygon_self_intersection(&crossed);
        assert!(
            found.is_some_and(|(i, j)| edges_conflict(&crossed, i, j)),
            "{found:?}"
        );
    }

    #[test]
    fn indexed_self_intersection_matches_pairwise() {
        for n in [10, 65, 300] {
            assert_eq!(polygon_self_intersection(&star(n, None)), None, "n = {n}");
            for k in [0, 1, n / 2, n - 1] {
                let ring = star(n, Some(k));
                let expected = (0..n)
                    .flat_map(|i| ((i + 1)..n).map(move |j| (i, j)))
                    .find(|&(i, j)| edges_conflict(&ring, i, j));
                assert!(expected.is_some());
                assert_eq!(
                    polygon_self_intersection(&ring),
                    expected,
                    "n = {n}, k = {k}"
                );
            }
        }
    }

    /// The first conflicting pair, pair by pair (the definition).
    fn pairwise_first(ring: &[Point2<f64>]) -> Option<(usize, usize)> {
        let n = ring.len();
        (0..n)
            .flat_map(|i| ((i + 1)..n).map(move |j| (i, j)))
            .find(|&(i, j)| edges_conflict(ring, i, j))
    }

    #[test]
    fn the_box_grid_finds_the_first_pair_on_random_rings() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(16);
        let mut crossing = 0;
        for round in 0..40 {
            let n = [65, 100, 257, 600][round % 4];
            // A wobbly star (simple), then some vertices moved anywhere in
            // its box (crossings), or squashed flat (collinear runs).
            let mut ring: Vec<Point2<f64>> = (0..n)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / n as f64;
                    let r = rng.random_range(5.0..6.0);
                    p(r * math::cos(a), r * math::sin(a))
                })
                .collect();
            match round % 3 {
                0 => {}
                1 => {
                    for _ in 0..rng.random_range(1..4) {
                        let k = rng.random_range(0..n);
                        ring[k] = p(rng.random_range(-6.0..6.0), rng.random_range(-6.0..6.0));
                    }
                }
                _ => {
                    for q in ring.iter_mut().take(rng.random_range(3..n)) {
                        q.y = 0.0;
                    }
                }
            }
            let expected = pairwise_first(&ring);
            crossing += usize::from(expected.is_some());
            assert_eq!(polygon_self_intersection(&ring), expected, "round {round}");
        }
        assert!(crossing >= 12, "{crossing}");
    }

    #[test]
    fn the_box_grid_gives_up_on_long_edges() {
        // Every edge spans the ring's whole width: too many cell entries
        // for the grid, so the sweep decides (a conflicting pair).
        let mut comb: Vec<Point2<f64>> = (0..200)
            .map(|k| p(if k % 2 == 0 { 0.0 } else { 100.0 }, f64::from(k)))
            .collect();
        comb.push(p(-1.0, 199.0));
        comb.push(p(-1.0, 0.0));
        assert!(EdgeGrid::new(&[[0.0, 0.0, 100.0, 1.0]; 200]).is_none());
        assert_eq!(polygon_self_intersection(&comb), pairwise_first(&comb));
        comb[50] = p(50.0, 300.0);
        let found = polygon_self_intersection(&comb);
        assert!(
            found.is_some_and(|(i, j)| i < j && edges_conflict(&comb, i, j)),
            "{found:?}"
        );
    }

    #[test]
    fn capsule_distance_and_entry() {
        let c = Capsule {
            a: p(0.0, 0.0),
            b: p(2.0, 0.0),
            radius: 0.5,
        };
        assert_eq!(c.distance(p(1.0, 2.0)), 1.5);
        assert_eq!(c.closest_point(p(1.0, 2.0)), p(1.0, 0.5));
        // End cap: round.
        assert!((c.distance(p(3.0, 1.0)) - (2.0_f64.sqrt() - 0.5)).abs() < 1e-15);
        // Moving down from (1, 2) towards the body: enters at y = 0.5 + 0.25.
        let t = c.first_entry(p(1.0, 2.0), Vector2::new(0.0, -2.0), 0.25);
        assert_eq!(t, Some(0.625));
        // Moving towards the end cap along the axis.
        let t = c.first_entry(p(4.0, 0.0), Vector2::new(-1.0, 0.0), 0.0);
        assert_eq!(t, Some(1.5));
        assert_eq!(
            c.first_entry(p(4.0, 0.0), Vector2::new(1.0, 0.0), 0.0),
            None
        );
        assert_eq!(
            c.first_entry(p(1.0, 0.1), Vector2::new(1.0, 0.0), 0.0),
            Some(0.0)
        );
    }
}
