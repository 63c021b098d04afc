//! A uniform grid over the world's primitives: the spatial index behind
//! every [`World`](super::World) query.
//!
//! The extent of the (finite) primitives is cut into square cells of side
//! `h`, chosen from the density of the primitives (about
//! [`CELLS_PER_ITEM`] cells per primitive, see [`Grid::cell_size`]). Each
//! primitive is listed in every cell its capsule (or box, for regions)
//! touches, in compressed rows (`start[c]..start[c + 1]` into `items`), so a
//! query reads contiguous memory. Items that are not finite (or beyond
//! ±1e300 m, whose extent would overflow) go to a `loose`
//! list that every query scans, so unvalidated input gives unspecified
//! answers but never an unbounded index.
//!
//! The nearest-item search visits the rings of cells around the query's
//! cell, nearest ring first, and stops as soon as the next ring is farther
//! than the best distance found (or than the query's range); a Chebyshev
//! distance transform of the empty cells lets an unbounded query skip the
//! empty rings around it in one step, so a query far from everything does
//! not walk the empty space ring by ring. Segment queries visit the cells
//! that a capsule around the segment covers, row by row.
//!
//! Cell membership is conservative: every item is listed in each cell whose
//! box comes within a small pad (a billionth of the world's scale) of it,
//! and every distance bound used to stop a search is lowered by the same
//! pad, so rounding can make a query look at one cell too many, never one
//! too few.

use std::sync::atomic::{AtomicU64, Ordering};

use std::ops::ControlFlow;

use nalgebra::{Point2, Vector2};

use crate::geometry::Capsule;

/// Target number of cells per indexed primitive.
pub const CELLS_PER_ITEM: f64 = 1.0;

/// Most cells along one axis.
const MAX_DIM: f64 = 4096.0;

/// Most cells in all.
const MAX_CELLS: f64 = (1 << 21) as f64;

/// The grid's geometry: origin, cell size and dimensions.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    x0: f64,
    y0: f64,
    h: f64,
    inv_h: f64,
    nx: usize,
    ny: usize,
    /// Rounding slack (m): items are registered this much wider, and
    /// distance bounds are lowered by it.
    pad: f64,
}

impl Frame {
    /// A frame covering `[lo, hi]` with cells of side `h` (finite, > 0).
    fn new(lo: [f64; 2], hi: [f64; 2], h: f64) -> Frame {
        let scale = lo[0]
            .abs()
            .max(lo[1].abs())
            .max(hi[0].abs())
            .max(hi[1].abs())
            + h;
        let pad = 1e-9 * scale;
        let x0 = lo[0] - pad;
        let y0 = lo[1] - pad;
        let nx = (((hi[0] + pad - x0) / h) as usize).saturating_add(1);
        let ny = (((hi[1] + pad - y0) / h) as usize).saturating_add(1);
        Frame {
            x0,
            y0,
            h,
            inv_h: 1.0 / h,
            nx,
            ny,
            pad,
        }
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.nx * self.ny
    }

    /// Column of `x`, clamped into the grid (NaN gives 0). The cast
    /// truncates and saturates, which is `floor` clamped at 0 without a
    /// libm call; monotonic in `x`.
    fn col(&self, x: f64) -> usize {
        index((x - self.x0) * self.inv_h, self.nx)
    }

    /// Row of `y`, clamped into the grid (as [`Frame::col`]).
    fn row(&self, y: f64) -> usize {
        index((y - self.y0) * self.inv_h, self.ny)
    }

    /// Lower x edge of column `i` (m).
    fn left(&self, i: usize) -> f64 {
        self.x0 + float(i) * self.h
    }

    /// Lower y edge of row `j` (m).
    fn bottom(&self, j: usize) -> f64 {
        self.y0 + float(j) * self.h
    }

    /// Distance (m) from `p` to the box of cell `(i, j)`, less the pad.
    fn cell_distance(&self, p: Point2<f64>, i: usize, j: usize) -> f64 {
        let (l, b) = (self.left(i), self.bottom(j));
        let dx = (l - p.x).max(p.x - (l + self.h)).max(0.0);
        let dy = (b - p.y).max(p.y - (b + self.h)).max(0.0);
        (dx * dx + dy * dy).sqrt() - self.pad
    }

    /// The first and last rows that [`Frame::cover`] visits for the same
    /// capsule: it visits at least one cell in each.
    fn rows(&self, a: Point2<f64>, b: Point2<f64>, r: f64) -> (usize, usize) {
        let m = r + self.pad;
        (self.row(a.y.min(b.y) - m), self.row(a.y.max(b.y) + m))
    }

    /// Calls `visit(row, first column, last column)` for every run of cells
    /// in a row that the capsule of segment `a–b` and radius `r` (m, ≥ 0)
    /// comes near (within the pad): a superset of the cells it touches.
    /// All inputs finite.
    pub fn cover(
        &self,
        a: Point2<f64>,
        b: Point2<f64>,
        r: f64,
        mut visit: impl FnMut(usize, usize, usize),
    ) {
        let m = r + self.pad;
        let (j0, j1) = self.rows(a, b, r);
        let d = b - a;
        for j in j0..=j1 {
            // The part of the segment whose y is within m of row j's band.
            let band_lo = self.bottom(j) - m;
            let band_hi = self.bottom(j) + self.h + m;
            let (xa, xb) = if d.y == 0.0 {
                (a.x.min(b.x), a.x.max(b.x))
            } else {
                let t1 = (band_lo - a.y) / d.y;
                let t2 = (band_hi - a.y) / d.y;
                let (t1, t2) = (t1.min(t2).max(0.0), t1.max(t2).min(1.0));
                if t1 > t2 {
                    // Rounding at the band's edge: take the nearer end.
                    let t = t1.min(1.0);
                    (a.x + t * d.x, a.x + t * d.x)
                } else {
                    let (x1, x2) = (a.x + t1 * d.x, a.x + t2 * d.x);
                    (x1.min(x2), x1.max(x2))
                }
            };
            visit(j, self.col(xa - m), self.col(xb + m));
        }
    }
}

/// `(x as usize).min(n - 1)` (`n ≥ 1`; NaN gives 0), through a signed
/// conversion: one instruction on x86-64, where the unsigned one takes a
/// dozen.
#[inline]
fn index(x: f64, n: usize) -> usize {
    if cfg!(target_arch = "wasm32") {
        // One instruction either way there: the smaller code.
        (x as usize).min(n - 1)
    } else {
        (x as i64).max(0).min(n as i64 - 1) as usize
    }
}

/// `k as f64` for an index (below 2⁶³), through a signed conversion: one
/// instruction on x86-64, where the unsigned one takes several.
#[inline]
fn float(k: usize) -> f64 {
    if cfg!(target_arch = "wasm32") {
        k as f64
    } else {
        k as i64 as f64
    }
}

/// The smaller of `x` and `y`, `y` when either is NaN: `f64::min` without
/// the instructions of its NaN handling, where no NaN can occur.
#[inline]
fn min_of(x: f64, y: f64) -> f64 {
    if x < y { x } else { y }
}

/// The larger of `x` and `y`, `y` when either is NaN (as [`min_of`]).
#[inline]
fn max_of(x: f64, y: f64) -> f64 {
    if x > y { x } else { y }
}

/// Items listed per cell, in compressed rows, plus the distance transform
/// of the empty cells.
#[derive(Clone, Debug)]
pub struct Cells {
    start: Vec<u32>,
    items: Vec<u32>,
    /// Chebyshev distance (cells) from each cell to the nearest non-empty
    /// cell, saturated at `u16::MAX`; `u16::MAX` everywhere when all cells
    /// are empty.
    empty_rings: Vec<u16>,
}

impl Cells {
    /// The number of entries of each cell (`start`, one more for the
    /// end) and in all: `cover(item, emit)` calls `emit(row, col_lo,
    /// col_hi)` for the cell runs of each of the `count` items. Stops at
    /// the first item that takes the total past `limit` (the counts are
    /// then incomplete).
    fn count(
        frame: &Frame,
        count: usize,
        limit: usize,
        mut cover: impl FnMut(usize, &mut dyn FnMut(usize, usize, usize)),
    ) -> (Vec<u32>, usize) {
        let nx = frame.nx;
        let mut start = vec![0_u32; frame.cells() + 1];
        let mut entries = 0_usize;
        for item in 0..count {
            cover(item, &mut |j, i0, i1| {
                entries += i1 - i0 + 1;
                for c in &mut start[j * nx + i0..=j * nx + i1] {
                    *c += 1;
                }
            });
            if entries > limit {
                break;
            }
        }
        (start, entries)
    }

    /// Builds the lists from the complete counts of [`Cells::count`]
    /// (`start`) and the same `cover`.
    fn build(
        frame: &Frame,
        mut start: Vec<u32>,
        count: usize,
        mut cover: impl FnMut(usize, &mut dyn FnMut(usize, usize, usize)),
    ) -> Cells {
        let nx = frame.nx;
        // Prefix sums: start[c] is the end of cell c's run, then moved back.
        let mut total = 0_u32;
        for c in &mut start {
            total += *c;
            *c = total;
        }
        let mut items = vec![0_u32; total as usize];
        for item in (0..count).rev() {
            cover(item, &mut |j, i0, i1| {
                for c in j * nx + i0..=j * nx + i1 {
                    start[c] -= 1;
                    items[start[c] as usize] = item as u32;
                }
            });
        }
        let empty_rings = chebyshev_transform(&start, frame.nx, frame.ny);
        Cells {
            start,
            items,
            empty_rings,
        }
    }

    /// Items of cell `c`, in increasing order.
    fn of(&self, c: usize) -> &[u32] {
        let (s, e) = (self.start[c] as usize, self.start[c + 1] as usize);
        self.items.get(s..e).unwrap_or(&[])
    }
}

/// Chebyshev distance transform (two passes over the 8-neighbourhood) of
/// the non-empty cells of a grid.
fn chebyshev_transform(start: &[u32], nx: usize, ny: usize) -> Vec<u16> {
    let mut d: Vec<u16> = (0..nx * ny)
        .map(|c| if start[c + 1] > start[c] { 0 } else { u16::MAX })
        .collect();
    let relax = |d: &mut Vec<u16>, c: usize, n: usize| {
        let v = d[n].saturating_add(1);
        if v < d[c] {
            d[c] = v;
        }
    };
    for j in 0..ny {
        for i in 0..nx {
            let c = j * nx + i;
            if i > 0 {
                relax(&mut d, c, c - 1);
            }
            if j > 0 {
                relax(&mut d, c, c - nx);
                if i > 0 {
                    relax(&mut d, c, c - nx - 1);
                }
                if i + 1 < nx {
                    relax(&mut d, c, c - nx + 1);
                }
            }
        }
    }
    for j in (0..ny).rev() {
        for i in (0..nx).rev() {
            let c = j * nx + i;
            if i + 1 < nx {
                relax(&mut d, c, c + 1);
            }
            if j + 1 < ny {
                relax(&mut d, c, c + nx);
                if i + 1 < nx {
                    relax(&mut d, c, c + nx + 1);
                }
                if i > 0 {
                    relax(&mut d, c, c + nx - 1);
                }
            }
        }
    }
    d
}

/// A nearest-item search in progress.
struct Search {
    /// The nearest item so far and its distance.
    best: Option<(u32, f64)>,
    /// When `floor` is asked for: the second-nearest item considered
    /// within the range, and its distance (ties broken by item, as for
    /// `best`).
    second: Option<(u32, f64)>,
    /// The bound items must beat: the range, then the best distance, or,
    /// when `floor` is asked for, the distance of the third-nearest item
    /// considered. In that case every item considered, other than the
    /// best and the second, is at least this far, and the search only
    /// skips cells and items farther than it, so at the end it bounds from
    /// below the distance of every item but those two ([`Memo`]).
    bound: f64,
    /// Whether to keep `bound` at the third-nearest distance (for a
    /// [`Memo`]) rather than the nearest (the tighter search).
    floor: bool,
}

impl Search {
    #[inline]
    fn consider(&mut self, item: u32, d: f64) {
        if self.floor {
            self.consider_floor(item, d);
            return;
        }
        match self.best {
            None => {
                if d <= self.bound {
                    self.best = Some((item, d));
                    if !self.floor {
                        self.bound = d;
                    }
                }
            }
            Some((b, bd)) => {
                if item == b {
                    // An item listed in several cells.
                } else if d < bd || (d == bd && item < b) {
                    self.best = Some((item, d));
                    self.bound = if self.floor { self.bound.min(bd) } else { d };
                } else if self.floor && d < self.bound {
                    self.bound = d;
                }
            }
        }
    }

    /// [`Search::consider`] keeping the two nearest items and the bound
    /// below every other one.
    #[inline]
    fn consider_floor(&mut self, item: u32, d: f64) {
        let Some((b, bd)) = self.best else {
            if d <= self.bound {
                self.best = Some((item, d));
            }
            return;
        };
        if item == b || self.second.is_some_and(|(s, _)| s == item) {
            // An item listed in several cells.
            return;
        }
        if d < bd || (d == bd && item < b) {
            if let Some((_, sd)) = self.second {
                self.bound = self.bound.min(sd);
            }
            self.second = Some((b, bd));
            self.best = Some((item, d));
            return;
        }
        match self.second {
            None => {
                if d <= self.bound {
                    self.second = Some((item, d));
                }
            }
            Some((s, sd)) => {
                if d < sd || (d == sd && item < s) {
                    self.bound = self.bound.min(sd);
                    self.second = Some((item, d));
                } else if d < self.bound {
                    self.bound = d;
                }
            }
        }
    }

    /// Whether an item at distance 0 was found: nothing can beat it (ties
    /// at 0 do not matter to the caller, which answers "inside").
    fn done(&self) -> bool {
        self.best.is_some_and(|(_, d)| d <= 0.0)
    }
}

/// The box test of a segment `a + s·d` (`0 ≤ s ≤ s_max`): whether a box
/// (`[x_lo, y_lo, x_hi, y_hi]`), widened by `wide`, misses every point of
/// it, for many boxes. Per axis, `1/d` (given as `inv`, finite and
/// non-zero) bounds `s` between the parameters of the box's two edges; the
/// edge that gives the smaller one (the low edge for a positive slope) is
/// picked once per segment, not per box. An axis along which `d` is 0
/// holds `+∞`, so that the start lying beyond an edge gives a parameter of
/// `+∞` or `−∞` (and an edge through the start NaN, which bounds nothing):
/// "the start must lie within the box". An axis along which `d` is too
/// small or too large for its inverse to be finite and non-zero holds NaN
/// and bounds nothing, so rounding or overflow can only make a box look
/// nearer.
#[derive(Clone, Copy, Debug)]
pub(super) struct Crossing {
    a: [f64; 2],
    ip: [f64; 2],
    /// Per axis, the box entry (0–3) of the nearer edge and of the
    /// farther one, and the widening added to each.
    near: [usize; 2],
    far: [usize; 2],
    w_near: [f64; 2],
    w_far: [f64; 2],
}

impl Crossing {
    /// The test for segments from `a` along `d` (`inv` holding `1/d.x`,
    /// `1/d.y`), boxes widened by `wide`.
    pub(super) fn new(a: Point2<f64>, d: Vector2<f64>, inv: Vector2<f64>, wide: f64) -> Crossing {
        let ip = [(d.x, inv.x), (d.y, inv.y)].map(|(dp, ip)| {
            if dp == 0.0 {
                f64::INFINITY
            } else if ip.is_finite() && ip != 0.0 {
                ip
            } else {
                f64::NAN
            }
        });
        let pick = |axis: usize| {
            if ip[axis] > 0.0 {
                (axis, axis + 2, -wide, wide)
            } else {
                (axis + 2, axis, wide, -wide)
            }
        };
        let (x, y) = (pick(0), pick(1));
        Crossing {
            a: [a.x, a.y],
            ip,
            near: [x.0, y.0],
            far: [x.1, y.1],
            w_near: [x.2, y.2],
            w_far: [x.3, y.3],
        }
    }

    /// Whether the box `bx` (`x_lo ≤ x_hi`, `y_lo ≤ y_hi`), widened, misses
    /// the segment's part `0 ≤ s ≤ s_max` (`s_max` not NaN). (The start
    /// lies below an edge `l` exactly when `l − a > 0`: a difference of
    /// floats has the sign of the exact difference.)
    #[inline]
    pub(super) fn misses(&self, s_max: f64, bx: &[f64; 4]) -> bool {
        let t = |axis: usize, entry: usize, w: f64| {
            ((bx[entry & 3] + w) - self.a[axis]) * self.ip[axis]
        };
        let lo = max_of(
            t(1, self.near[1], self.w_near[1]),
            max_of(t(0, self.near[0], self.w_near[0]), 0.0),
        );
        let hi = min_of(
            t(1, self.far[1], self.w_far[1]),
            min_of(t(0, self.far[0], self.w_far[0]), s_max),
        );
        lo > hi
    }
}

/// The box `bx` widened by `wide`, relative to the start `a`:
/// `[x_lo − a.x, y_lo − a.y, x_hi − a.x, y_hi − a.y]`: for
/// [`Crossing::misses`] from the origin without widening (the same values
/// as from `a` with it), many segments from one start.
#[inline]
pub(super) fn relative_box(a: Point2<f64>, wide: f64, bx: &[f64; 4]) -> [f64; 4] {
    [
        (bx[0] - wide) - a.x,
        (bx[1] - wide) - a.y,
        (bx[2] + wide) - a.x,
        (bx[3] + wide) - a.y,
    ]
}

#[cfg(test)]
thread_local! {
    /// Items [`Grid::along_segment`] passed to its visitor on this thread.
    pub static VISITS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
    /// Slabs [`Grid::along_segment`] read the cells of on this thread.
    pub static SLABS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// What a nearest-item search leaves for the next one (see
/// [`Grid::nearest`]): at `at`, every item but `best` was at least `floor`
/// away, and every item but `best` and `second` at least `floor2`
/// (computed distances), in the grid numbered `grid`. Since a distance
/// changes by at most the distance moved, a query from a point `δ` from
/// `at` whose `best` is nearer than `floor − δ` (less a margin for
/// rounding) has `best` for its answer without searching; so does the
/// nearer of `best` and `second` when it is nearer than `floor2 − δ` (a
/// robot between two walls, or at a corner, where the two nearest swap);
/// and "none" for a query whose range is below `floor − δ` when there was
/// no `best`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Memo {
    grid: u64,
    at: Point2<f64>,
    best: Option<u32>,
    second: Option<u32>,
    floor: f64,
    floor2: f64,
}

impl Default for Memo {
    fn default() -> Memo {
        Memo {
            grid: u64::MAX,
            at: Point2::origin(),
            best: None,
            second: None,
            floor: f64::NEG_INFINITY,
            floor2: f64::NEG_INFINITY,
        }
    }
}

/// Numbers every grid built, so a [`Memo`] is only used with its own.
static GRIDS: AtomicU64 = AtomicU64::new(0);

/// The grid over a list of capsules, and over the boxes of the regions.
#[derive(Clone, Debug)]
pub struct Grid {
    frame: Frame,
    capsules: Cells,
    /// The box of each entry of `capsules.items` (same order: cell by
    /// cell), `[x_lo, y_lo, x_hi, y_hi]` (m), inflated by the capsule's
    /// radius: a lower bound of the distance to the item, read without
    /// touching the item, so most items of a cell are rejected by four
    /// subtractions once the search has a good bound.
    boxes: Vec<[f64; 4]>,
    /// Number of items the grid was built over (hints at or past it are
    /// ignored).
    count: usize,
    /// This grid's number, from [`GRIDS`] (clones share it: same items).
    id: u64,
    regions: Cells,
    /// Capsules with a non-finite coordinate or radius: scanned by every
    /// query.
    loose: Vec<u32>,
}

/// Largest coordinate or radius (m) of a capsule the cells index; larger
/// ones are `loose`, as non-finite ones are. A world's extent, its frame's
/// sides and a query's cell arithmetic then stay finite: a rectangle from
/// −1e308 to 1e308 (an unvalidated world; a scenario's coordinates are
/// within ±1e6 m) made an extent of ∞, a column count that overflowed,
/// and an index past the cell counts' end (a panic in `World::new`).
const MAX_INDEXED: f64 = 1e300;

/// Whether a capsule is indexed in cells: every number finite and within
/// [`MAX_INDEXED`] (a negative radius is treated as finite: it only
/// shrinks the capsule).
fn finite(c: &Capsule) -> bool {
    let small = |v: f64| v.abs() <= MAX_INDEXED;
    small(c.a.x)
        && small(c.a.y)
        && small(c.b.x)
        && small(c.b.y)
        && c.radius.is_finite()
        && c.radius <= MAX_INDEXED
}

/// Which capsules are exact copies of an earlier one: the same end points
/// and radius, bit for bit, so every distance, contact and test gives the
/// same numbers for both, and the earlier one (the lower index, so the
/// lower owner: the world numbers primitives in obstacle order) decides
/// every query: stacked identical obstacles cost one.
pub(super) fn copies(capsules: &[Capsule]) -> Vec<bool> {
    let mut seen = std::collections::HashSet::with_capacity(capsules.len());
    capsules
        .iter()
        .map(|c| {
            let key = [c.a.x, c.a.y, c.b.x, c.b.y, c.radius].map(f64::to_bits);
            finite(c) && !seen.insert(key)
        })
        .collect()
}

/// A capsule's box, inflated by its radius (when positive).
fn capsule_box(c: &Capsule) -> ([f64; 2], [f64; 2]) {
    let r = c.radius.max(0.0);
    (
        [c.a.x.min(c.b.x) - r, c.a.y.min(c.b.y) - r],
        [c.a.x.max(c.b.x) + r, c.a.y.max(c.b.y) + r],
    )
}

impl Grid {
    /// The cell side (m) for `n` items spread over `[lo, hi]`: about
    /// [`CELLS_PER_ITEM`] cells per item, within [`MAX_DIM`] cells along
    /// each axis and [`MAX_CELLS`] in all.
    fn cell_size(lo: [f64; 2], hi: [f64; 2], n: usize) -> f64 {
        let (w, t) = (hi[0] - lo[0], hi[1] - lo[1]);
        let longest = w.max(t);
        if !(longest.is_finite() && longest > 0.0) {
            return 1.0;
        }
        let target = (n as f64 * CELLS_PER_ITEM).clamp(1.0, MAX_CELLS);
        // A thin extent still gets square cells; keep the count bounded.
        let area = w.max(longest / MAX_DIM) * t.max(longest / MAX_DIM);
        if area >= f64::MIN_POSITIVE * MAX_CELLS {
            return (area / target).sqrt().max(longest / MAX_DIM);
        }
        // An extent under about 1e-151 m (circles of radius 1e-200 at the
        // origin): its area underflowed to 0, so the cells were sized
        // `longest / MAX_DIM`, 4097 × 4097 of them (2 GB and seconds per
        // build). The same in units of the longest side; not used above,
        // where it would change the bits of a rounding.
        let area = (w / longest).max(1.0 / MAX_DIM) * (t / longest).max(1.0 / MAX_DIM);
        longest * (area / target).sqrt().max(1.0 / MAX_DIM)
    }

    /// The cell side (m) the coarsening of [`Grid::build`] starts from,
    /// for `n` items over `[lo, hi]`: [`Grid::cell_size`], made safe for
    /// extents too small for the frame's pad.
    fn first_cell_size(lo: [f64; 2], hi: [f64; 2], n: usize) -> f64 {
        let mut h = Grid::cell_size(lo, hi, n);
        // The frame is padded by 1e-9 of the coordinates' size. Around an
        // extent smaller than that (a 1e-15 m triangle at (1, 1), a 1e-12
        // m grid cell), cells sized for the extent numbered in the
        // trillions (a failed allocation: an abort) or in the millions
        // (gigabytes, and queries from outside scanning them all, seconds
        // per step): there, size them for the padded extent. No world whose
        // obstacles span more than 2e-9 of their coordinates' size changes.
        let pad = Frame::new(lo, hi, h).pad;
        if n > 0 && 2.0 * pad > (hi[0] - lo[0]).max(hi[1] - lo[1]) {
            let (plo, phi) = ([lo[0] - pad, lo[1] - pad], [hi[0] + pad, hi[1] + pad]);
            h = h.max(Grid::cell_size(plo, phi, n));
        }
        // A subnormal extent (a circle of radius 5e-324) gave h = 0: cells
        // of zero width, an infinite column count, an index overflow.
        h.max(f64::MIN_POSITIVE)
    }

    /// Indexes `capsules`, and `regions` by their boxes (`(lo, hi)`, each
    /// within the capsules' extent: a region's edges are capsules; `None`
    /// for a region not to list). A capsule whose entry of `skip` is true
    /// (an exact copy of an earlier one, [`copies`]) is not listed; `skip`
    /// may be shorter than `capsules` (empty: list all).
    pub fn build(
        capsules: &[Capsule],
        regions: &[Option<([f64; 2], [f64; 2])>],
        skip: &[bool],
    ) -> Grid {
        let copy = |i: usize| skip.get(i).copied().unwrap_or(false);
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        let mut loose = Vec::new();
        let mut indexed = Vec::with_capacity(capsules.len());
        for (i, c) in capsules.iter().enumerate() {
            if copy(i) {
                continue;
            }
            if finite(c) {
                let (l, h) = capsule_box(c);
                lo = [lo[0].min(l[0]), lo[1].min(l[1])];
                hi = [hi[0].max(h[0]), hi[1].max(h[1])];
                indexed.push(i);
            } else {
                loose.push(i as u32);
            }
        }
        if indexed.is_empty() {
            lo = [0.0, 0.0];
            hi = [0.0, 0.0];
        }
        let mut h = Grid::first_cell_size(lo, hi, indexed.len());
        loop {
            let frame = Frame::new(lo, hi, h);
            // Long or large items in small cells could make the entries
            // explode: past the budget, coarsen the grid. The count stops
            // at the first item past it (a world of long segments spent
            // most of its build counting them all in cells too small).
            let budget = 16 * indexed.len() + 4 * frame.cells() + 64;
            let limit = if frame.cells() > 1 {
                budget
            } else {
                usize::MAX
            };
            let mut cover = |item: usize, emit: &mut dyn FnMut(usize, usize, usize)| {
                let c = &capsules[item];
                if finite(c) && !copy(item) {
                    frame.cover(c.a, c.b, c.radius.max(0.0), emit);
                }
            };
            // Each row a capsule spans holds at least one of its entries: a
            // bound that refuses most frames too fine without covering.
            let mut rows = 0_usize;
            for &i in &indexed {
                let c = &capsules[i];
                let (j0, j1) = frame.rows(c.a, c.b, c.radius.max(0.0));
                rows += j1 - j0 + 1;
                if rows > limit {
                    break;
                }
            }
            if rows > limit {
                h *= 2.0;
                continue;
            }
            let (start, entries) = Cells::count(&frame, capsules.len(), limit, &mut cover);
            if entries > limit {
                h *= 2.0;
                continue;
            }
            let caps = Cells::build(&frame, start, capsules.len(), &mut cover);
            let mut cover = |item: usize, emit: &mut dyn FnMut(usize, usize, usize)| {
                let Some((l, h)) = regions[item] else {
                    return;
                };
                if l.iter().chain(&h).all(|v| v.is_finite()) && l[0] <= h[0] && l[1] <= h[1] {
                    let (i0, i1) = (frame.col(l[0]), frame.col(h[0]));
                    for j in frame.row(l[1])..=frame.row(h[1]) {
                        emit(j, i0, i1);
                    }
                }
            };
            let (start, _) = Cells::count(&frame, regions.len(), usize::MAX, &mut cover);
            let regs = Cells::build(&frame, start, regions.len(), &mut cover);
            let boxes = caps
                .items
                .iter()
                .map(|&i| {
                    let (l, h) = capsule_box(&capsules[i as usize]);
                    [l[0], l[1], h[0], h[1]]
                })
                .collect();
            return Grid {
                frame,
                capsules: caps,
                boxes,
                count: capsules.len(),
                id: GRIDS.fetch_add(1, Ordering::Relaxed),
                regions: regs,
                loose,
            };
        }
    }

    /// The corners (m) of the box the grid's cells cover.
    #[cfg(test)]
    pub fn frame_box(&self) -> ([f64; 2], [f64; 2]) {
        let f = &self.frame;
        (
            [f.x0, f.y0],
            [f.x0 + f.nx as f64 * f.h, f.y0 + f.ny as f64 * f.h],
        )
    }

    /// The rounding slack (m) of the grid's cells: a billionth of the
    /// coordinates' size.
    pub fn pad(&self) -> f64 {
        self.frame.pad
    }

    /// Number of capsule entries in the cells (an item once per cell).
    #[cfg(test)]
    pub fn listed(&self) -> usize {
        self.capsules.items.len()
    }

    /// Number of region entries in the cells.
    #[cfg(test)]
    pub fn listed_regions(&self) -> usize {
        self.regions.items.len()
    }

    /// Regions whose box cell holds `p` (a superset of those containing it;
    /// none for a point outside the grid).
    pub fn regions_at(&self, p: Point2<f64>) -> &[u32] {
        let f = &self.frame;
        let (fx, fy) = ((p.x - f.x0) * f.inv_h, (p.y - f.y0) * f.inv_h);
        if !(fx >= 0.0 && fy >= 0.0 && fx < f.nx as f64 && fy < f.ny as f64) {
            return &[];
        }
        self.regions.of(f.row(p.y) * f.nx + f.col(p.x))
    }

    /// Whether no region box is listed anywhere (the world has no polygon
    /// or rectangle interiors): containment needs no region test.
    pub fn has_regions(&self) -> bool {
        !self.regions.items.is_empty()
    }

    /// The item minimising `distance(item)` among those within `max_range`
    /// (m, inclusive) of `p`, ties to the lowest item; `distance` must be
    /// the exact distance from `p` to the item's capsule (≥ 0, computed the
    /// same way every time). Stops at the first item at distance 0.
    ///
    /// `memo`, if any, carries what the previous query learnt to this one
    /// (any memo, even a default, stale or foreign one, gives the same
    /// answer; without one the search keeps the tightest bound):
    /// when it shows that its best item is still the nearest, or that
    /// nothing is within range, the answer costs one distance; otherwise
    /// the search starts with its best item's distance as the bound, so
    /// it rejects almost everything else by cell and item boxes, and
    /// leaves a new memo.
    ///
    /// Why the shortcut gives the search's answer to the last bit: the
    /// computed distance to a capsule moves by at most the distance moved
    /// plus rounding (a few ulps of the coordinates' size), far below the
    /// margin taken (the pad plus 1e-12 of the query's coordinates); so
    /// every other item is still farther than `floor − δ − margin`, and an
    /// item nearer than that is the unique nearest; a range below both
    /// bounds has no item within it. Non-finite items
    /// (`loose`) keep no such bound: their worlds always search.
    pub fn nearest(
        &self,
        p: Point2<f64>,
        max_range: f64,
        memo: Option<&mut Memo>,
        distance: impl Fn(u32) -> f64,
    ) -> Option<(u32, f64)> {
        let Some(memo) = memo else {
            return self.search(p, max_range, None, false, &distance).best;
        };
        let f = &self.frame;
        // `p.x.is_finite() && p.y.is_finite()` as two comparisons (the
        // compiler makes a float-class test of `is_finite`, several times
        // the instructions).
        let finite_p = p.x.abs() <= f64::MAX && p.y.abs() <= f64::MAX;
        if memo.grid == self.id && self.loose.is_empty() && finite_p {
            let m = p - memo.at;
            let moved = (m.x * m.x + m.y * m.y).sqrt();
            let margin = moved + (f.pad + 1e-12 * (p.x.abs() + p.y.abs()));
            let lower = memo.floor - margin;
            match memo.best {
                Some(i) if (i as usize) < self.count => {
                    let d = distance(i);
                    if d < lower {
                        return (d <= max_range).then_some((i, d));
                    }
                    // Every item is at least min(d, lower) away, even when
                    // `best` is not the unique nearest (a tie).
                    if max_range < d.min(lower) {
                        return None;
                    }
                    if let Some(j) = memo.second.filter(|&j| (j as usize) < self.count) {
                        // The nearer of the two (ties to the lower item, as
                        // the search breaks them), if nearer than every
                        // other item.
                        let e = distance(j);
                        let (k, dk) = if e < d || (e == d && j < i) {
                            (j, e)
                        } else {
                            (i, d)
                        };
                        let lower2 = memo.floor2 - margin;
                        if dk < lower2 {
                            return (dk <= max_range).then_some((k, dk));
                        }
                        if max_range < dk.min(lower2) {
                            return None;
                        }
                    }
                }
                None if max_range < lower => return None,
                _ => {}
            }
        }
        let hint = memo.best;
        let found = self.search(p, max_range, hint, true, &distance);
        let keep = !found.done() && finite_p;
        *memo = Memo {
            grid: self.id,
            at: p,
            best: found.best.map(|(i, _)| i),
            second: found.second.map(|(i, _)| i),
            // Every item but the best is at least as far as the second.
            floor: match found.second {
                _ if !keep => f64::NEG_INFINITY,
                Some((_, d)) => d.min(found.bound),
                None => found.bound,
            },
            floor2: if keep { found.bound } else { f64::NEG_INFINITY },
        };
        found.best
    }

    /// The search behind [`Grid::nearest`], started with the distance of
    /// `hint` (any item) as its bound, keeping the bound for a [`Memo`]
    /// when `floor`.
    fn search(
        &self,
        p: Point2<f64>,
        max_range: f64,
        hint: Option<u32>,
        floor: bool,
        distance: &impl Fn(u32) -> f64,
    ) -> Search {
        let mut s = Search {
            best: None,
            second: None,
            bound: max_range,
            floor,
        };
        for &item in &self.loose {
            s.consider(item, distance(item));
        }
        let f = &self.frame;
        if !(p.x.abs() <= f64::MAX && p.y.abs() <= f64::MAX) {
            // Not finite: scan everything, no cell is nearer than another.
            for &item in &self.capsules.items {
                s.consider(item, distance(item));
            }
            return s;
        }
        if let Some(h) = hint.filter(|&h| (h as usize) < self.count) {
            s.consider(h, distance(h));
        }
        let (ci, cj) = (f.col(p.x), f.row(p.y));
        let c0 = cj * f.nx + ci;
        // A query bounded by less than a cell (the simulation's case): its
        // own cell, then those of the 8 neighbours that the bound found so
        // far still reaches. A cell two columns or rows away is at least
        // `h` less rounding away, more than `max_range` plus the pad.
        if max_range + 2.0 * f.pad <= f.h {
            self.scan(ci, cj, p, &mut s, distance);
            if s.done() {
                return s;
            }
            let reach = s.bound + f.pad;
            let (l, b) = (f.left(ci), f.bottom(cj));
            let left = ci > 0 && p.x - l <= reach;
            let right = ci + 1 < f.nx && l + f.h - p.x <= reach;
            let down = cj > 0 && p.y - b <= reach;
            let up = cj + 1 < f.ny && b + f.h - p.y <= reach;
            let cols = [(left, ci.wrapping_sub(1)), (right, ci + 1)];
            let rows = [(down, cj.wrapping_sub(1)), (up, cj + 1)];
            for (near, i) in cols {
                if near {
                    self.scan(i, cj, p, &mut s, distance);
                }
            }
            for (near_row, j) in rows {
                if !near_row {
                    continue;
                }
                self.scan(ci, j, p, &mut s, distance);
                for (near_col, i) in cols {
                    if near_col {
                        self.scan(i, j, p, &mut s, distance);
                    }
                }
            }
            return s;
        }
        // Otherwise rings of cells, nearest first. Rings nearer than the
        // nearest non-empty cell are empty.
        let first = usize::from(
            self.capsules
                .empty_rings
                .get(c0)
                .copied()
                .unwrap_or(u16::MAX),
        );
        if first == usize::from(u16::MAX) {
            return s;
        }
        let mut k = first;
        loop {
            if s.done() {
                return s;
            }
            // Cells of ring k lie outside the box of rings < k: the
            // distance from p to its sides that still have cells beyond.
            let (i_lo, i_hi) = (ci as isize - k as isize, ci + k);
            let (j_lo, j_hi) = (cj as isize - k as isize, cj + k);
            let mut reach = f64::INFINITY;
            if i_lo >= 0 {
                reach = reach.min(p.x - f.left(ci + 1 - k));
            }
            if i_hi < f.nx {
                reach = reach.min(f.left(ci + k) - p.x);
            }
            if j_lo >= 0 {
                reach = reach.min(p.y - f.bottom(cj + 1 - k));
            }
            if j_hi < f.ny {
                reach = reach.min(f.bottom(cj + k) - p.y);
            }
            if reach == f64::INFINITY {
                return s; // The ring is past every side of the grid.
            }
            if k > 0 && reach.max(0.0) - f.pad > s.bound {
                return s;
            }
            if k == 0 {
                self.scan(ci, cj, p, &mut s, distance);
            } else {
                let i0 = i_lo.max(0) as usize;
                let i1 = i_hi.min(f.nx - 1);
                // Bottom and top rows of the ring, then its two sides.
                if j_lo >= 0 {
                    for i in i0..=i1 {
                        self.scan(i, j_lo as usize, p, &mut s, distance);
                    }
                }
                if j_hi < f.ny {
                    for i in i0..=i1 {
                        self.scan(i, j_hi, p, &mut s, distance);
                    }
                }
                let j0 = (j_lo + 1).max(0) as usize;
                let j1 = (j_hi - 1).min(f.ny - 1);
                for j in j0..=j1 {
                    if i_lo >= 0 {
                        self.scan(i_lo as usize, j, p, &mut s, distance);
                    }
                    if i_hi < f.nx {
                        self.scan(i_hi, j, p, &mut s, distance);
                    }
                }
            }
            k += 1;
        }
    }

    /// Considers the items of cell `(i, j)` unless the cell is farther than
    /// the search's bound (or the search is done), skipping items whose
    /// box is farther than the bound. The boxes and the cell are lowered by
    /// the pad, which covers the rounding of these bounds, so an item
    /// whose computed distance is within the bound is never skipped.
    #[inline]
    fn scan(
        &self,
        i: usize,
        j: usize,
        p: Point2<f64>,
        s: &mut Search,
        distance: &impl Fn(u32) -> f64,
    ) {
        let f = &self.frame;
        let c = j * f.nx + i;
        let (Some(&start), Some(&end)) =
            (self.capsules.start.get(c), self.capsules.start.get(c + 1))
        else {
            return;
        };
        let (start, end) = (start as usize, end as usize);
        if start >= end || s.done() || f.cell_distance(p, i, j) > s.bound {
            return;
        }
        let (Some(items), Some(boxes)) = (
            self.capsules.items.get(start..end),
            self.boxes.get(start..end),
        ) else {
            return;
        };
        for (&item, bx) in items.iter().zip(boxes) {
            let reach = s.bound + f.pad;
            if bx[0] - p.x > reach
                || p.x - bx[2] > reach
                || bx[1] - p.y > reach
                || p.y - bx[3] > reach
            {
                continue;
            }
            s.consider(item, distance(item));
        }
    }

    /// Visits the items whose capsule may come within `margin` (m, ≥ 0) of
    /// the segment `a–b` front to back, for a first-contact search:
    /// `visit(item)` returns `Continue(t)`, the smallest parameter along
    /// the segment (`a + t·(b − a)`) that can still matter (a first contact
    /// found so far; never increasing from one call to the next), or
    /// `Break(())` to stop, and then `along_segment` returns `true`.
    ///
    /// Every item with a point within `margin` of a point `a + s·(b − a)`,
    /// `0 ≤ s ≤ min(t, 1)`, is visited (an item may be visited more than
    /// once); items only farther along are skipped. The cells are read in
    /// slabs across the segment's major axis, from `a`'s side, and the
    /// search stops at the first slab that begins beyond `t`; within a
    /// slab, an item is skipped when its box, widened by `margin`, misses
    /// the part `s ∈ [0, min(t, 1)]` of the segment. Both tests are widened
    /// by twice the pad, so rounding can make the search read an item too
    /// many, never one too few. Cost: the items near the segment up to the
    /// first contact, instead of along all of it ([`Grid::near_segment`]).
    ///
    /// Without `prune`, every item of every covered cell is visited, as
    /// [`Grid::near_segment`] does, and the bound is ignored.
    pub fn along_segment(
        &self,
        a: Point2<f64>,
        b: Point2<f64>,
        margin: f64,
        prune: bool,
        mut visit: impl FnMut(u32) -> ControlFlow<(), f64>,
    ) -> bool {
        self.walk(a, b, margin, prune, &mut visit)
    }

    /// The traversal behind [`Grid::along_segment`] (`prune`) and
    /// [`Grid::near_segment`] (every item of every covered cell, the bound
    /// ignored): one copy of the code for every visitor.
    #[inline(never)]
    fn walk(
        &self,
        a: Point2<f64>,
        b: Point2<f64>,
        margin: f64,
        prune: bool,
        visit: &mut dyn FnMut(u32) -> ControlFlow<(), f64>,
    ) -> bool {
        let mut bound = f64::INFINITY;
        let mut take = |item: u32, bound: &mut f64| match visit(item) {
            ControlFlow::Break(()) => true,
            ControlFlow::Continue(t) => {
                *bound = t;
                false
            }
        };
        for &item in &self.loose {
            if take(item, &mut bound) {
                return true;
            }
        }
        let d = b - a;
        // `d` too (end points near ±f64::MAX can overflow it).
        let finite = a.x.is_finite()
            && a.y.is_finite()
            && b.x.is_finite()
            && b.y.is_finite()
            && d.x.is_finite()
            && d.y.is_finite();
        if !(finite && margin.is_finite()) {
            // Not coverable: every item is a candidate.
            return self
                .capsules
                .items
                .iter()
                .any(|&item| take(item, &mut bound));
        }
        let f = &self.frame;
        // The cover's margin (as `cover`), and the slack of the tests that
        // skip: the listing's pad and the bounds' rounding.
        let m = margin.max(0.0) + f.pad;
        let wide = m + 2.0 * f.pad;
        let inv = Vector2::new(1.0 / d.x, 1.0 / d.y);
        // (u, v): the major and minor axes.
        let x_major = d.x.abs() >= d.y.abs();
        let (au, av, du, dv) = if x_major {
            (a.x, a.y, d.x, d.y)
        } else {
            (a.y, a.x, d.y, d.x)
        };
        let (nu, nv) = if x_major { (f.nx, f.ny) } else { (f.ny, f.nx) };
        let (u0, v0) = if x_major { (f.x0, f.y0) } else { (f.y0, f.x0) };
        let index_u = |u: f64| index((u - u0) * f.inv_h, nu);
        let index_v = |v: f64| index((v - v0) * f.inv_h, nv);
        let inv_du = if x_major { inv.x } else { inv.y };
        // Slabs from a's side to b's: k = first, first ± 1, …, last.
        let forward = du >= 0.0;
        let (first, last) = if forward {
            (index_u(au - m), index_u(au + du + m))
        } else {
            (index_u(au + m), index_u(au + du - m))
        };
        let count = first.abs_diff(last) + 1;
        // The segment's v as a function of u, `av + (u − au)·slope` over
        // its u extent: one division per walk instead of two per slab.
        // The rows' margin `m_v` adds to `m` a slack far beyond the
        // rounding of that product and of the parameter form `av + t·dv`
        // it replaces (a few units in the last place of the coordinates).
        let slope = if du == 0.0 { 0.0 } else { dv / du };
        let (u_min, u_max) = (au.min(au + du), au.max(au + du));
        let m_v = m + 1e-12 * (au.abs() + av.abs() + du.abs() + dv.abs());
        // The rows of the cells that slabs `k_lo..=k_hi` cover: the part of
        // the segment whose u is within m of them (or its nearer end), its
        // v range ± m.
        // All finite here (a slab's u is within the grid), so `min_of` and
        // `max_of` are `f64::min` and `f64::max`.
        let rows = |k_lo: usize, k_hi: usize| {
            let lo_u = u0 + float(k_lo) * f.h;
            let hi_u = u0 + float(k_hi) * f.h + f.h;
            let ua = min_of(max_of(lo_u - m, u_min), u_max);
            let ub = max_of(min_of(hi_u + m, u_max), u_min);
            let (v1, v2) = (av + (ua - au) * slope, av + (ub - au) * slope);
            (index_v(min_of(v1, v2) - m_v), index_v(max_of(v1, v2) + m_v))
        };
        let cell = |k: usize, r: usize| if x_major { r * f.nx + k } else { k * f.nx + r };
        let crossing = Crossing::new(a, d, inv, wide);
        // The cells' entries indexed in the whole lists rather than
        // through each cell's subslices: the box test's per-segment edge
        // picks then give addresses computed once per walk, not once per
        // cell (2.5 % fewer instructions a TangentBug step on ros-maze).
        let len = self.capsules.items.len().min(self.boxes.len());
        let (listed, boxes) = (&self.capsules.items[..len], &self.boxes[..len]);
        let mut n = 0;
        'slabs: while n < count {
            let k = if forward { first + n } else { first - n };
            let lo_u = u0 + float(k) * f.h;
            let hi_u = lo_u + f.h;
            // Every point listed in slab k is at least this far along the
            // segment (less the slack): stop once it is beyond the bound.
            if prune && inv_du.is_finite() {
                let entry = if forward {
                    (lo_u - wide - au) * inv_du
                } else {
                    (hi_u + wide - au) * inv_du
                };
                if entry > bound {
                    return false;
                }
            }
            // The cells of the slab: `rows(k, k)`.
            let (r0, r1) = rows(k, k);
            // Empty space: the cells within Chebyshev distance e − 1 of
            // the slab's first cell are empty, so the next slabs whose cells all
            // lie among them (with a row to spare for the rounding of
            // their rows) hold nothing to visit: skip them, which the
            // bound's test above would not have stopped at either.
            let e = usize::from(
                self.capsules
                    .empty_rings
                    .get(cell(k, r0))
                    .copied()
                    .unwrap_or(0),
            );
            if e >= 3 {
                // The rows of that square.
                let (lo, hi) = (r0.saturating_sub(e - 1), r0 + (e - 1));
                let mut skip = (e - 1).min(count - n);
                while skip > 0 {
                    let (q0, q1) = if forward {
                        rows(k, k + skip - 1)
                    } else {
                        rows(k + 1 - skip, k)
                    };
                    if q0.saturating_sub(1) >= lo && q1 < hi {
                        n += skip;
                        continue 'slabs;
                    }
                    skip /= 4;
                }
            }
            n += 1;
            #[cfg(test)]
            SLABS.with(|v| v.set(v.get() + 1));
            for r in r0..=r1 {
                let c = cell(k, r);
                let (Some(&start), Some(&end)) =
                    (self.capsules.start.get(c), self.capsules.start.get(c + 1))
                else {
                    continue;
                };
                let (start, end) = (start as usize, (end as usize).min(listed.len()));
                for idx in start..end {
                    let (item, bx) = (listed[idx], &boxes[idx]);
                    if prune && crossing.misses(bound.min(1.0), bx) {
                        continue;
                    }
                    #[cfg(test)]
                    if prune {
                        VISITS.with(|v| v.set(v.get() + 1));
                    }
                    if take(item, &mut bound) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// The items that [`Grid::along_segment`] could visit for some segment
    /// within the box `[lo, hi]` (m) and `margin` (m, ≥ 0): the entries of
    /// every cell that the box widened by the margin and the pad covers,
    /// with their boxes (an item listed in several of those cells comes
    /// once per cell, with the same box), into `out` (cleared first); not the
    /// [`Grid::loose`] items, which every query visits unconditionally.
    /// Returns `false`, with `out` unspecified, when the box
    /// or the margin is not finite, or the box covers more than
    /// `max_cells` cells: the caller then walks each segment instead.
    pub fn in_box(
        &self,
        lo: Point2<f64>,
        hi: Point2<f64>,
        margin: f64,
        max_cells: usize,
        out: &mut Vec<(u32, [f64; 4])>,
    ) -> bool {
        out.clear();
        let f = &self.frame;
        let m = margin.max(0.0) + f.pad;
        if ![lo.x, lo.y, hi.x, hi.y, m].iter().all(|v| v.is_finite()) {
            return false;
        }
        let (i0, i1) = (f.col(lo.x - m), f.col(hi.x + m));
        let (j0, j1) = (f.row(lo.y - m), f.row(hi.y + m));
        if (i1 - i0 + 1).saturating_mul(j1 - j0 + 1) > max_cells {
            return false;
        }
        for j in j0..=j1 {
            let (Some(&start), Some(&end)) = (
                self.capsules.start.get(j * f.nx + i0),
                self.capsules.start.get(j * f.nx + i1 + 1),
            ) else {
                continue;
            };
            let (start, end) = (start as usize, end as usize);
            if let (Some(items), Some(boxes)) = (
                self.capsules.items.get(start..end),
                self.boxes.get(start..end),
            ) {
                out.extend(items.iter().copied().zip(boxes.iter().copied()));
            }
        }
        true
    }

    /// Capsules with a non-finite coordinate or radius, which every query
    /// visits.
    pub fn loose(&self) -> &[u32] {
        &self.loose
    }

    /// Calls `visit(item)` for every item whose capsule may come within
    /// `margin` (m, ≥ 0) of segment `a–b` (a superset; an item may be
    /// visited more than once); stops early when `visit` returns `true`,
    /// and then returns `true`.
    pub fn near_segment(
        &self,
        a: Point2<f64>,
        b: Point2<f64>,
        margin: f64,
        mut visit: impl FnMut(u32) -> bool,
    ) -> bool {
        self.walk(a, b, margin, false, &mut |item| {
            if visit(item) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(f64::INFINITY)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every entry [`Frame::cover`] gives `capsules` in `frame`.
    fn entries(frame: &Frame, capsules: &[Capsule]) -> usize {
        let mut n = 0;
        for c in capsules {
            frame.cover(c.a, c.b, c.radius, |_, i0, i1| n += i1 - i0 + 1);
        }
        n
    }

    /// A capsule from (x0, y0) to (x1, y1).
    fn capsule(x0: f64, y0: f64, x1: f64, y1: f64, radius: f64) -> Capsule {
        Capsule {
            a: Point2::new(x0, y0),
            b: Point2::new(x1, y1),
            radius,
        }
    }

    #[test]
    fn coarsening_keeps_the_finest_frame_within_the_budget() {
        let mut draw = crate::xorshift64(0x9e37_79b9_7f4a_7c15);
        let mut next = move || (draw() >> 11) as f64 / (1u64 << 53) as f64;
        // Long segments crossing a square (coarsened several times), short
        // ones (not coarsened), and short ones with a few long ones.
        let long: Vec<Capsule> = (0..4000)
            .map(|_| capsule(next(), next(), next(), next(), 0.001))
            .collect();
        let short: Vec<Capsule> = (0..4000)
            .map(|_| {
                let (x, y) = (100.0 * next(), 100.0 * next());
                capsule(x, y, x + next(), y + next(), 0.0)
            })
            .collect();
        let mixed: Vec<Capsule> = short
            .iter()
            .take(1000)
            .copied()
            .chain((0..300).map(|k| {
                let y = f64::from(k) / 3.0;
                capsule(0.0, y, 100.0, 100.0 - y, 3.0)
            }))
            .collect();
        let mut coarsened = 0;
        for capsules in [&long, &short, &mixed] {
            let grid = Grid::build(capsules, &[], &[]);
            let frame = grid.frame;
            let n = capsules.len();
            let budget = |f: &Frame| 16 * n + 4 * f.cells() + 64;
            assert_eq!(grid.listed(), entries(&frame, capsules));
            assert!(grid.listed() <= budget(&frame));
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for c in capsules.iter() {
                let (l, h) = capsule_box(c);
                lo = [lo[0].min(l[0]), lo[1].min(l[1])];
                hi = [hi[0].max(h[0]), hi[1].max(h[1])];
            }
            let first = Grid::first_cell_size(lo, hi, n);
            let mut doubled = first;
            while doubled < frame.h {
                doubled *= 2.0;
            }
            assert_eq!(doubled, frame.h, "{first}");
            if frame.h > first {
                coarsened += 1;
                let finer = Frame::new(lo, hi, frame.h / 2.0);
                assert!(entries(&finer, capsules) > budget(&finer));
            }
        }
        assert!(coarsened >= 2, "{coarsened}");
    }

    #[test]
    fn a_tiny_extent_gets_as_few_cells_as_a_unit_one() {
        // Two discs, a segment and a thin box, scaled from 1 m down to
        // subnormal sizes, at the origin (where the frame's pad, 1e-9 of
        // the coordinates, is as small as they are) and off it.
        let shapes = |s: f64, x: f64| {
            vec![
                capsule(x, 0.0, x, 0.0, s),
                capsule(x + s, s, x + s, s, s),
                capsule(x - 3.0 * s, 2.0 * s, x + s, -s, 0.0),
                capsule(x, 0.0, x + 4.0 * s, 0.0, 0.01 * s),
            ]
        };
        let unit = Grid::build(&shapes(1.0, 0.0), &[], &[]).frame.cells();
        let mut s = 1.0;
        for k in 0..=323 {
            if k > 0 {
                s /= 10.0;
            }
            for x in [0.0, 1.0, -1e6] {
                let grid = Grid::build(&shapes(s, x), &[], &[]);
                let cells = grid.frame.cells();
                assert!(
                    cells <= 4 * unit + 16,
                    "1e-{k} at {x}: {cells} cells, {unit} at 1 m"
                );
            }
        }
    }

    /// The box test as it was written before [`Crossing`] (one match on
    /// each axis' kind per box, the two parameters sorted per box): the
    /// reference `Crossing::misses` must agree with exactly.
    fn reference_misses(
        a: Point2<f64>,
        d: Vector2<f64>,
        s_max: f64,
        wide: f64,
        bx: &[f64; 4],
    ) -> bool {
        let rel = relative_box(a, wide, bx);
        let (mut lo, mut hi) = (0.0_f64, s_max);
        for (dp, l, h) in [(d.x, rel[0], rel[2]), (d.y, rel[1], rel[3])] {
            let ip = 1.0 / dp;
            if dp == 0.0 {
                if l > 0.0 || h < 0.0 {
                    return true;
                }
            } else if ip.is_finite() && ip != 0.0 {
                let (t1, t2) = (l * ip, h * ip);
                let (t1, t2) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
                lo = lo.max(t1);
                hi = hi.min(t2);
            }
        }
        lo > hi
    }

    #[test]
    fn the_box_test_agrees_with_the_sorted_one() {
        // Directions of every kind along each axis (0, tiny enough for
        // 1/d to overflow, ordinary, huge), both signs; boxes around,
        // beside and through the start (edges at exactly its coordinates
        // too); bounds on the parameter from 0 to 1; with and without the
        // widening, and from the origin against boxes made relative.
        let mut draw = crate::xorshift64(0x9e37_79b9_7f4a_7c15);
        let mut next = move || (draw() >> 11) as f64 / (1u64 << 53) as f64;
        let components = [
            0.0, -0.0, 1e-310, -1e-310, 0.3, -0.3, 2.0, -7.5, 1e300, -1e300,
        ];
        let (mut misses, mut checks) = (0, 0);
        for _ in 0..4000 {
            let a = Point2::new(next() * 4.0 - 2.0, next() * 4.0 - 2.0);
            let pick = |u: f64| components[(u * components.len() as f64) as usize];
            let d = Vector2::new(pick(next()), pick(next()));
            let inv = Vector2::new(1.0 / d.x, 1.0 / d.y);
            let mut edge = |c: f64| match (next() * 4.0) as usize {
                0 => c,
                _ => c + next() * 6.0 - 3.0,
            };
            let (x1, x2, y1, y2) = (edge(a.x), edge(a.x), edge(a.y), edge(a.y));
            let bx = [x1.min(x2), y1.min(y2), x1.max(x2), y1.max(y2)];
            let s_max = [0.0, 0.25, 1.0][(next() * 3.0) as usize];
            for wide in [0.0, 0.01, 0.5] {
                let expected = reference_misses(a, d, s_max, wide, &bx);
                let crossing = Crossing::new(a, d, inv, wide);
                assert_eq!(
                    crossing.misses(s_max, &bx),
                    expected,
                    "{a:?} {d:?} {bx:?} {s_max} {wide}"
                );
                let from_origin = Crossing::new(Point2::origin(), d, inv, 0.0);
                let rel = relative_box(a, wide, &bx);
                assert_eq!(
                    from_origin.misses(s_max, &rel),
                    expected,
                    "{a:?} {d:?} {bx:?} {s_max} {wide}"
                );
                misses += usize::from(expected);
                checks += 1;
            }
        }
        // Both answers common among the cases.
        assert!(
            misses > checks / 5 && misses < checks * 4 / 5,
            "{misses} of {checks}"
        );
    }
}
