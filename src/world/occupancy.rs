//! Occupancy grids: the cell encoding of the scenario format's `grid`
//! obstacle, and its conversion into ordinary world geometry.
//!
//! # The `grid` obstacle
//!
//! ```json
//! { "type": "grid", "origin": [x, y], "resolution": 0.05,
//!   "width": 4, "height": 2, "cells": "8Q==" }
//! ```
//!
//! - `origin` (m, world frame): the lower-left corner of cell (0, 0);
//! - `resolution` (m per cell, > 0): the side of a square cell;
//! - `width`, `height` (cells, ≥ 1, `width · height` ≤ [`MAX_GRID_CELLS`]);
//! - `cells`: the occupied cells as a **bitset**, encoded in standard
//!   base64 with padding (RFC 4648 §4). Cell (column `c`, row `r`) is bit
//!   `i = r · width + c`: bit `i % 8` (least significant first) of byte
//!   `i / 8`; 1 is occupied, 0 is free. Rows run **bottom to top**: row 0
//!   is the lowest (smallest y), as in a ROS occupancy grid, so cell
//!   (c, r) covers `[x + c·res, x + (c+1)·res] × [y + r·res, y + (r+1)·res]`.
//!   The bitset has exactly `⌈width · height / 8⌉` bytes and its unused
//!   high bits in the last byte are 0.
//!
//! In the example, the bottom row is `1 0 0 0` and the top row `1 1 1 1`
//! (byte `0b1111_0001` = `0xF1`, base64 `8Q==`).
//!
//! A 512 × 512 grid takes 32,768 bytes, 43,692 base64 characters, whatever
//! it holds; importers of image and benchmark formats live in
//! [`crate::scenario::import`].
//!
//! # Geometry
//!
//! [`Occupancy::geometry`] gives the world two ordinary primitives, both
//! exact (the union of the occupied cells, nothing approximated):
//!
//! - the **boundary** of the occupied region as maximal axis-aligned
//!   segments (every cell edge between an occupied and a free cell, or the
//!   outside of the grid, with collinear neighbours merged): these are the
//!   surfaces the distance and contact queries see;
//! - the **interior** as disjoint rectangles (runs of occupied cells in a
//!   row, merged with identical runs in the rows above): these answer "is
//!   this point inside", as the interiors of `rect` obstacles do.
//!
//! Boundary runs longer than [`MAX_SEGMENT_CELLS`] are cut into pieces of
//! that length, so that no primitive's box spans a large part of the map.
//!
//! The alternative, each merged rectangle as a `rect` obstacle with its own
//! four edges, gives the same answers but also indexes the edges inside the
//! occupied region. Measured by `cargo run --release --example
//! grid_geometry` (2-core AMD EPYC VM, load average 15 from other work, so
//! fastest of 5 runs and still ±50 %), on a random 512 × 512 grid (21 %
//! blocked, squares of 1 to 8 cells) and a 511 × 511 maze of one-cell
//! corridors (50 % blocked), `closest` with the 1 m sensing range at random
//! points:
//!
//! | grid | merged rects | primitives: boundary | primitives: rect edges | build: boundary | build: rect edges | `closest`: boundary | `closest`: rect edges |
//! |---|---:|---:|---:|---:|---:|---:|---:|
//! | random 21 % | 2,654 | 8,738 | 10,616 | 14 ms | 10 ms | 1.8 µs | 11 µs |
//! | maze 50 % | 38,229 | 92,334 | 152,916 | 671 ms | 712 ms | 33 µs | 25 µs |
//!
//! The boundary needs 20–40 % fewer primitives and builds no slower; query
//! times are within the machine's noise of each other except on the random
//! grid. The world uses the boundary. On the random 512 × 512 map, import +
//! validation + world build takes 87 ms and the scenario's JSON is 44 kB.

use super::{Obstacle, Xy};

/// Most cells a grid may have (`width · height`): 2²⁴ = 16,777,216, a
/// 4096 × 4096 map. Its bitset is 2 MiB (2.8 MB of base64); what its world
/// costs depends on its detail, limited by [`MAX_GRID_PRIMITIVES`].
pub const MAX_GRID_CELLS: u64 = 1 << 24;

/// Most primitives (boundary segments and interior rectangles,
/// [`Occupancy::primitive_count`]) the grids of one scenario may give its
/// world together: 2²⁰ = 1,048,576. The world's memory and build time grow
/// with them, not with the cells: a 4096 × 4096 map of a building (long
/// walls, large free and occupied areas) needs a few 10 000, a 1024 × 1024
/// map of random noise (25 % of the cells occupied, one by one) 665 000,
/// and a 2048 × 2048 one 2.7 million, whose world took 3.8 s and 0.9 GB to
/// build natively. Validation counts them before anything is built.
pub const MAX_GRID_PRIMITIVES: usize = 1 << 20;

/// Why a grid's size or cell string was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GridError {
    /// The field at fault: `width`, `height` or `cells`.
    pub field: &'static str,
    /// What is wrong with it.
    pub problem: String,
}

impl std::fmt::Display for GridError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field, self.problem)
    }
}

impl std::error::Error for GridError {}

/// The standard base64 alphabet (RFC 4648, section 4).
const BASE64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// The value of each byte as a base64 character, [`NOT_BASE64`] for the
/// bytes that are not one.
const SEXTETS: [u8; 256] = {
    let mut table = [NOT_BASE64; 256];
    let mut i = 0;
    while i < 64 {
        table[BASE64[i] as usize] = i as u8;
        i += 1;
    }
    table
};

/// [`SEXTETS`]' mark of a byte that is not a base64 character.
const NOT_BASE64: u8 = 0xFF;

/// `bytes` in standard base64 with `=` padding (RFC 4648, section 4).
fn base64_encode(bytes: &[u8]) -> String {
    let mut out = Vec::with_capacity(bytes.len().div_ceil(3) * 4);
    let sextet = |v: u32, k: u32| BASE64[(v >> (18 - 6 * k) & 63) as usize];
    for group in bytes.chunks(3) {
        let mut v = [0u8; 3];
        v[..group.len()].copy_from_slice(group);
        let v = u32::from(v[0]) << 16 | u32::from(v[1]) << 8 | u32::from(v[2]);
        out.extend_from_slice(&[sextet(v, 0), sextet(v, 1), sextet(v, 2), sextet(v, 3)]);
        let end = out.len();
        if let Some(padding) = out.get_mut(end + group.len() - 3..) {
            padding.fill(b'=');
        }
    }
    // Only ASCII was written.
    String::from_utf8(out).unwrap_or_default()
}

/// The bytes of standard base64 text with canonical `=` padding, as the
/// `base64` crate's `STANDARD` engine reads it (tested against it): the
/// length a multiple of 4, `=` only as the last one or two characters,
/// and the unused low bits of the last character before them 0 (so each
/// bitset has one text). The crate is not linked: its decoder took 1.5 kB
/// of the gzipped wasm module. The error says what is wrong where
/// (offsets count bytes from 0).
fn base64_decode(text: &[u8]) -> Result<Vec<u8>, String> {
    if text.len() % 4 != 0 {
        return Err(format!("{} characters, not a multiple of 4", text.len()));
    }
    let quads = text.len() / 4;
    let mut out = Vec::with_capacity(quads * 3);
    for (q, quad) in text.chunks_exact(4).enumerate() {
        let s = [0, 1, 2, 3].map(|k| quad.get(k).map_or(NOT_BASE64, |&c| SEXTETS[usize::from(c)]));
        let v =
            u32::from(s[0]) << 18 | u32::from(s[1]) << 12 | u32::from(s[2]) << 6 | u32::from(s[3]);
        if s.iter().all(|&x| x != NOT_BASE64) {
            out.extend_from_slice(&[(v >> 16) as u8, (v >> 8) as u8, v as u8]);
        } else if q + 1 == quads {
            out.extend_from_slice(&last_quad(quad, 4 * q)?);
        } else {
            return Err(not_base64(quad, 4 * q, 4));
        }
    }
    Ok(out)
}

/// The 1 to 3 bytes of the text's last four characters (at `offset`),
/// which one or two `=` may end.
#[inline(never)]
fn last_quad(quad: &[u8], offset: usize) -> Result<Vec<u8>, String> {
    let pad = quad.iter().rev().take_while(|&&c| c == b'=').count().min(3);
    let data = quad.get(..4 - pad).unwrap_or_default();
    if pad > 2 {
        return Err(misplaced_padding(offset + 4 - pad));
    }
    if data.iter().any(|&c| SEXTETS[usize::from(c)] == NOT_BASE64) {
        return Err(not_base64(quad, offset, 4 - pad));
    }
    let v = data.iter().enumerate().fold(0u32, |v, (k, &c)| {
        v | u32::from(SEXTETS[usize::from(c)]) << (18 - 6 * k)
    });
    // 1 or 2 bytes before the padding; what the last character carries
    // beyond them must be 0.
    if v & ((1 << (8 * pad)) - 1) != 0 {
        return Err(format!(
            "the character at offset {} has bits after the last byte",
            offset + 3 - pad
        ));
    }
    Ok(v.to_be_bytes()
        .iter()
        .skip(1)
        .take(3 - pad)
        .copied()
        .collect())
}

/// Why the first `len` bytes of `quad` (at `offset`) are not all base64
/// characters.
#[inline(never)]
fn not_base64(quad: &[u8], offset: usize, len: usize) -> String {
    let Some((k, &c)) = quad
        .iter()
        .take(len)
        .enumerate()
        .find(|&(_, &c)| SEXTETS[usize::from(c)] == NOT_BASE64)
    else {
        return format!("offset {offset}: not base64");
    };
    let at = offset + k;
    if c == b'=' {
        misplaced_padding(at)
    } else if c.is_ascii_graphic() {
        format!(
            "'{}' at offset {at} is not a base64 character",
            char::from(c)
        )
    } else {
        format!(
            "byte {} at offset {at} is not a base64 character",
            u32::from(c)
        )
    }
}

fn misplaced_padding(offset: usize) -> String {
    format!("'=' at offset {offset} (padding is one or two '=' at the end)")
}

/// A `width × height` occupancy grid, row 0 at the bottom, stored as the
/// format's bitset (see the module docs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Occupancy {
    width: usize,
    height: usize,
    bits: Vec<u8>,
}

/// Checks a grid size against the format's limits; returns the cell count.
///
/// # Errors
/// A zero side, or more than [`MAX_GRID_CELLS`] cells.
pub fn check_size(width: u64, height: u64) -> Result<usize, GridError> {
    if width == 0 {
        return Err(GridError {
            field: "width",
            problem: "must be ≥ 1".into(),
        });
    }
    if height == 0 {
        return Err(GridError {
            field: "height",
            problem: "must be ≥ 1".into(),
        });
    }
    match width.checked_mul(height) {
        Some(n) if n <= MAX_GRID_CELLS => usize::try_from(n).map_err(|_| too_large(width, height)),
        _ => Err(too_large(width, height)),
    }
}

fn too_large(width: u64, height: u64) -> GridError {
    GridError {
        field: "width",
        problem: format!(
            "grid of {width} × {height} cells is too large (at most {MAX_GRID_CELLS} cells)"
        ),
    }
}

impl Occupancy {
    /// An all-free grid.
    ///
    /// # Errors
    /// As [`check_size`].
    pub fn new(width: usize, height: usize) -> Result<Occupancy, GridError> {
        Occupancy::new_checked(width as u64, height as u64)
    }

    /// An all-free grid of a size given as read from a file (any `u64`).
    ///
    /// # Errors
    /// As [`check_size`].
    pub fn new_checked(width: u64, height: u64) -> Result<Occupancy, GridError> {
        let n = check_size(width, height)?;
        Ok(Occupancy {
            width: width as usize,
            height: height as usize,
            bits: vec![0; n.div_ceil(8)],
        })
    }

    /// Decodes the format's `cells` string for a `width × height` grid.
    ///
    /// # Errors
    /// A bad size ([`check_size`]), text that is not base64, a bitset of
    /// the wrong length, or unused bits that are not 0; the error names the
    /// field.
    pub fn decode(width: u64, height: u64, cells: &str) -> Result<Occupancy, GridError> {
        let n = check_size(width, height)?;
        let expected = n.div_ceil(8);
        // Base64 carries 3 bytes per 4 characters: refuse a wrong length
        // before decoding (and allocating) anything.
        let chars = expected.div_ceil(3) * 4;
        if cells.len() != chars {
            return Err(GridError {
                field: "cells",
                problem: format!(
                    "a {width} × {height} grid needs {expected} bytes, {chars} base64 characters (got {} characters)",
                    cells.len()
                ),
            });
        }
        let bits = base64_decode(cells.as_bytes()).map_err(|e| GridError {
            field: "cells",
            problem: format!("not valid base64 ({e})"),
        })?;
        if bits.len() != expected {
            return Err(GridError {
                field: "cells",
                problem: format!(
                    "a {width} × {height} grid needs {expected} bytes (got {})",
                    bits.len()
                ),
            });
        }
        let used = n % 8;
        if used != 0 && bits.last().is_some_and(|&b| b >> used != 0) {
            return Err(GridError {
                field: "cells",
                problem: format!("bits after cell {n} (the last one) must be 0"),
            });
        }
        Ok(Occupancy {
            width: width as usize,
            height: height as usize,
            bits,
        })
    }

    /// The format's `cells` string (standard base64 of the bitset).
    pub fn encode(&self) -> String {
        base64_encode(&self.bits)
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Whether cell (`col`, `row`) is occupied (row 0 at the bottom);
    /// cells outside the grid are free.
    pub fn get(&self, col: usize, row: usize) -> bool {
        if col >= self.width || row >= self.height {
            return false;
        }
        let i = row * self.width + col;
        self.bits.get(i / 8).is_some_and(|b| b >> (i % 8) & 1 == 1)
    }

    /// Like [`Occupancy::get`] with signed indices (negative is outside).
    fn get_signed(&self, col: isize, row: isize) -> bool {
        col >= 0 && row >= 0 && self.get(col as usize, row as usize)
    }

    /// Marks cell (`col`, `row`) occupied or free; cells outside the grid
    /// are ignored.
    pub fn set(&mut self, col: usize, row: usize, occupied: bool) {
        if col >= self.width || row >= self.height {
            return;
        }
        let i = row * self.width + col;
        if let Some(b) = self.bits.get_mut(i / 8) {
            let mask = 1 << (i % 8);
            if occupied {
                *b |= mask;
            } else {
                *b &= !mask;
            }
        }
    }

    /// Number of occupied cells.
    pub fn count_occupied(&self) -> usize {
        self.bits.iter().map(|b| b.count_ones() as usize).sum()
    }

    /// The runs of occupied cells of one row, as half-open column ranges.
    fn runs(&self, row: usize, out: &mut Vec<(usize, usize)>) {
        out.clear();
        let mut c = 0;
        while c < self.width {
            if self.get(c, row) {
                let start = c;
                while c < self.width && self.get(c, row) {
                    c += 1;
                }
                out.push((start, c));
            } else {
                c += 1;
            }
        }
    }

    /// The occupied region as disjoint rectangles in cell units
    /// `(col0, row0, col1, row1)`, half-open: the runs of each row, merged
    /// upwards with identical runs of the rows above. Their union is exactly
    /// the occupied cells.
    pub fn rects(&self) -> Vec<[usize; 4]> {
        let mut done = Vec::new();
        self.for_each_rect(|r| done.push(r));
        done
    }

    /// Calls `f` with each rectangle of [`Occupancy::rects`], in its order.
    fn for_each_rect(&self, mut f: impl FnMut([usize; 4])) {
        // Open rectangles: (col0, col1, row0), sorted by col0.
        let mut open: Vec<(usize, usize, usize)> = Vec::new();
        let mut next_open = Vec::new();
        let mut runs = Vec::new();
        for row in 0..=self.height {
            if row < self.height {
                self.runs(row, &mut runs);
            } else {
                runs.clear();
            }
            next_open.clear();
            let mut k = 0;
            for &(c0, c1) in &runs {
                while open.get(k).is_some_and(|o| o.0 < c0) {
                    if let Some(&(a, b, r0)) = open.get(k) {
                        f([a, r0, b, row]);
                    }
                    k += 1;
                }
                match open.get(k) {
                    Some(&(a, b, r0)) if a == c0 && b == c1 => {
                        next_open.push((a, b, r0));
                        k += 1;
                    }
                    _ => next_open.push((c0, c1, row)),
                }
            }
            for &(a, b, r0) in open.get(k..).unwrap_or_default() {
                f([a, r0, b, row]);
            }
            std::mem::swap(&mut open, &mut next_open);
        }
    }

    /// The boundary of the occupied region in cell units: horizontal
    /// segments `(row, col0, col1)` on the line y = row and vertical ones
    /// `(col, row0, row1)` on x = col, maximal runs of cell edges that
    /// separate an occupied cell from a free one (or from the outside).
    pub fn boundary(&self) -> (Vec<[usize; 3]>, Vec<[usize; 3]>) {
        let mut horizontal = Vec::new();
        let mut vertical = Vec::new();
        self.for_each_boundary_run(|is_horizontal, run| {
            if is_horizontal {
                horizontal.push(run);
            } else {
                vertical.push(run);
            }
        });
        (horizontal, vertical)
    }

    /// Calls `f(horizontal, run)` with each run of [`Occupancy::boundary`]:
    /// the horizontal ones first, then the vertical ones, each in its order.
    fn for_each_boundary_run(&self, mut f: impl FnMut(bool, [usize; 3])) {
        let (w, h) = (self.width as isize, self.height as isize);
        for line in 0..=h {
            let mut start = None;
            for c in 0..=w {
                let edge = c < w && self.get_signed(c, line - 1) != self.get_signed(c, line);
                match (edge, start) {
                    (true, None) => start = Some(c),
                    (false, Some(s)) => {
                        f(true, [line as usize, s as usize, c as usize]);
                        start = None;
                    }
                    _ => {}
                }
            }
        }
        for line in 0..=w {
            let mut start = None;
            for r in 0..=h {
                let edge = r < h && self.get_signed(line - 1, r) != self.get_signed(line, r);
                match (edge, start) {
                    (true, None) => start = Some(r),
                    (false, Some(s)) => {
                        f(false, [line as usize, s as usize, r as usize]);
                        start = None;
                    }
                    _ => {}
                }
            }
        }
    }

    /// How many primitives [`Occupancy::geometry`] gives the world: its
    /// boundary segments (runs cut into pieces of at most
    /// [`MAX_SEGMENT_CELLS`]) plus its interior rectangles, counted without
    /// building them (validation compares it with
    /// [`MAX_GRID_PRIMITIVES`]).
    pub fn primitive_count(&self) -> usize {
        let mut n = 0_usize;
        self.for_each_boundary_run(|_, [_, a, b]| {
            n = n.saturating_add((b - a).div_ceil(MAX_SEGMENT_CELLS));
        });
        self.for_each_rect(|_| n = n.saturating_add(1));
        n
    }

    /// The grid as world geometry, for a grid whose cell (0, 0) has its
    /// lower-left corner at `origin` (m) and whose cells are `resolution`
    /// (m) wide. Corners are computed as `origin + k · resolution`, so the
    /// segments and rectangles meet exactly.
    pub fn geometry(&self, origin: Xy, resolution: f64) -> GridGeometry {
        let x = |c: usize| origin[0] + c as f64 * resolution;
        let y = |r: usize| origin[1] + r as f64 * resolution;
        let (horizontal, vertical) = self.boundary();
        let mut segments = Vec::with_capacity(horizontal.len() + vertical.len());
        let max = MAX_SEGMENT_CELLS;
        for &[r, c0, c1] in &horizontal {
            for (a, b) in pieces(c0, c1, max) {
                segments.push([[x(a), y(r)], [x(b), y(r)]]);
            }
        }
        for &[c, r0, r1] in &vertical {
            for (a, b) in pieces(r0, r1, max) {
                segments.push([[x(c), y(a)], [x(c), y(b)]]);
            }
        }
        let rects = self
            .rects()
            .iter()
            .map(|&[c0, r0, c1, r1]| [[x(c0), y(r0)], [x(c1), y(r1)]])
            .collect();
        GridGeometry { segments, rects }
    }
}

/// Longest boundary segment handed to the world (cells): longer runs are
/// cut into pieces this long, so that no primitive's box spans a large part
/// of the map (long thin boxes overlap many others and make the R-tree's
/// nearest-neighbour search visit most of them).
pub const MAX_SEGMENT_CELLS: usize = 8;

/// `[start, end)` cut into consecutive pieces of at most `max` (≥ 1).
fn pieces(start: usize, end: usize, max: usize) -> impl Iterator<Item = (usize, usize)> {
    let max = max.max(1);
    (start..end)
        .step_by(max)
        .map(move |a| (a, (a + max).min(end)))
}

/// A grid as world geometry (m, world frame); see the module docs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GridGeometry {
    /// The boundary of the occupied region: axis-aligned segments `[a, b]`.
    pub segments: Vec<[Xy; 2]>,
    /// The occupied region as disjoint axis-aligned rectangles `[min, max]`.
    pub rects: Vec<[Xy; 2]>,
}

/// The geometry of a `grid` obstacle ([`Occupancy::geometry`]); empty for
/// any other obstacle or for a grid that does not decode (validation
/// refuses those).
pub fn obstacle_geometry(obstacle: &Obstacle) -> GridGeometry {
    match obstacle {
        Obstacle::Grid {
            origin,
            resolution,
            width,
            height,
            cells,
        } => Occupancy::decode(*width, *height, cells)
            .map(|g| g.geometry(*origin, *resolution))
            .unwrap_or_default(),
        _ => GridGeometry::default(),
    }
}

/// [`Occupancy::primitive_count`] of a `grid` obstacle; 0 for any other
/// obstacle or for a grid that does not decode.
pub fn primitive_count(obstacle: &Obstacle) -> usize {
    match obstacle {
        Obstacle::Grid {
            width,
            height,
            cells,
            ..
        } => Occupancy::decode(*width, *height, cells).map_or(0, |g| g.primitive_count()),
        _ => 0,
    }
}

/// The box `(min, max)` (m, world frame) a grid with this `origin`,
/// `resolution` and size covers.
pub fn extent(origin: Xy, resolution: f64, width: u64, height: u64) -> (Xy, Xy) {
    (
        origin,
        [
            origin[0] + width as f64 * resolution,
            origin[1] + height as f64 * resolution,
        ],
    )
}

/// Total length (m) of the boundary of a `grid` obstacle's occupied
/// region (0 for other obstacles).
pub fn boundary_length(obstacle: &Obstacle) -> f64 {
    obstacle_geometry(obstacle)
        .segments
        .iter()
        .map(|[a, b]| (b[0] - a[0]).abs() + (b[1] - a[1]).abs())
        .sum()
}

/// The cell (column, row) of a grid with this `origin` and `resolution`
/// that contains the point `p` (m, world frame), if it is inside the grid.
pub fn cell_of(
    p: Xy,
    origin: Xy,
    resolution: f64,
    width: usize,
    height: usize,
) -> Option<(usize, usize)> {
    let c = ((p[0] - origin[0]) / resolution).floor();
    let r = ((p[1] - origin[1]) / resolution).floor();
    let inside = c >= 0.0 && r >= 0.0 && c < width as f64 && r < height as f64;
    inside.then_some((c as usize, r as usize))
}

#[cfg(test)]
#[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
mod tests {
    use super::*;

    #[test]
    fn base64_is_the_base64_crates_standard_engine() {
        use base64::Engine as _;
        use base64::engine::general_purpose::STANDARD;
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(64);
        let odd = b"=!- \n\x00\xc3\xa9_.~";
        let (mut accepted, mut refused) = (0, 0);
        for round in 0..20_000 {
            let len = rng.random_range(0..40);
            let bytes: Vec<u8> = (0..len).map(|_| rng.random()).collect();
            let text = base64_encode(&bytes);
            assert_eq!(text, STANDARD.encode(&bytes));
            assert_eq!(base64_decode(text.as_bytes()), Ok(bytes));
            // Mutated texts: accepted and refused alike.
            let mut t = text.into_bytes();
            for _ in 0..rng.random_range(1..4) {
                if t.is_empty() {
                    break;
                }
                let i = rng.random_range(0..t.len());
                t[i] = match rng.random_range(0..3) {
                    0 => BASE64[rng.random_range(0..64)],
                    1 => b'=',
                    _ => odd[rng.random_range(0..odd.len())],
                };
            }
            if round % 10 == 0 {
                t.truncate(rng.random_range(0..=t.len()));
            }
            let ours = base64_decode(&t);
            assert_eq!(
                ours.as_ref().ok(),
                STANDARD.decode(&t).ok().as_ref(),
                "{t:?}"
            );
            if ours.is_ok() {
                accepted += 1;
            } else {
                refused += 1;
            }
        }
        assert!(accepted > 1000 && refused > 1000, "{accepted} {refused}");
        assert_eq!(
            base64_decode(b"8Q!="),
            Err("'!' at offset 2 is not a base64 character".to_owned())
        );
        assert_eq!(
            base64_decode(b"AB=="),
            Err("the character at offset 1 has bits after the last byte".to_owned())
        );
        assert_eq!(base64_decode(b"AA==AAAA"), Err(misplaced_padding(2)));
        assert_eq!(base64_decode(b"A=A="), Err(misplaced_padding(1)));
        assert_eq!(
            base64_decode("AAé".as_bytes()),
            Err("byte 195 at offset 2 is not a base64 character".to_owned())
        );
    }

    /// A grid from rows of `#` (occupied) and `.`, written top row first.
    fn grid(rows: &[&str]) -> Occupancy {
        let h = rows.len();
        let w = rows.first().map_or(0, |r| r.len());
        let mut g = Occupancy::new(w, h).unwrap();
        for (k, row) in rows.iter().enumerate() {
            for (c, ch) in row.chars().enumerate() {
                g.set(c, h - 1 - k, ch == '#');
            }
        }
        g
    }

    #[test]
    fn the_documented_example() {
        let g = grid(&["####", "#..."]);
        assert_eq!(g.encode(), "8Q==");
        assert_eq!(Occupancy::decode(4, 2, "8Q==").unwrap(), g);
        assert!(g.get(0, 0) && !g.get(1, 0) && g.get(3, 1));
        assert_eq!(g.count_occupied(), 5);
    }

    #[test]
    fn decode_names_the_field() {
        let e = Occupancy::decode(4, 2, "8Q=").unwrap_err();
        assert_eq!(e.field, "cells");
        assert!(e.problem.contains("needs 1 bytes"), "{e}");
        let e = Occupancy::decode(4, 2, "8Q!=").unwrap_err();
        assert!(e.problem.starts_with("not valid base64"), "{e}");
        // 0xF1 for a 3 × 2 grid: bits 6 and 7 are beyond the 6 cells.
        let e = Occupancy::decode(3, 2, "8Q==").unwrap_err();
        assert!(e.problem.contains("must be 0"), "{e}");
        assert_eq!(Occupancy::decode(0, 2, "").unwrap_err().field, "width");
        assert_eq!(Occupancy::decode(2, 0, "").unwrap_err().field, "height");
        let e = Occupancy::decode(100_000, 100_000, "").unwrap_err();
        assert!(e.problem.contains("too large"), "{e}");
        assert!(Occupancy::decode(u64::MAX, u64::MAX, "").is_err());
    }

    #[test]
    fn rects_cover_exactly_the_occupied_cells() {
        let g = grid(&["##..#", "##.##", "....#", "###.#"]);
        let rects = g.rects();
        let mut covered = Occupancy::new(5, 4).unwrap();
        for [c0, r0, c1, r1] in &rects {
            for r in *r0..*r1 {
                for c in *c0..*c1 {
                    assert!(!covered.get(c, r), "overlap at {c}, {r}");
                    covered.set(c, r, true);
                }
            }
        }
        assert_eq!(covered, g);
        // The 2 × 2 block top left is one rectangle; column 4 merges rows
        // 0–1 (row 2's run is wider).
        assert!(rects.contains(&[0, 2, 2, 4]));
        assert!(rects.contains(&[4, 0, 5, 2]));
        assert!(rects.contains(&[3, 2, 5, 3]));
        assert_eq!(rects.len(), 5);
    }

    #[test]
    fn boundary_of_a_block_is_its_four_sides() {
        let g = grid(&["....", ".##.", ".##.", "...."]);
        let (h, v) = g.boundary();
        assert_eq!(h, vec![[1, 1, 3], [3, 1, 3]]);
        assert_eq!(v, vec![[1, 1, 3], [3, 1, 3]]);
        let geo = g.geometry([10.0, 20.0], 0.5);
        assert_eq!(geo.rects, vec![[[10.5, 20.5], [11.5, 21.5]]]);
        assert!(geo.segments.contains(&[[10.5, 20.5], [11.5, 20.5]]));
    }

    #[test]
    fn boundary_includes_the_grid_edge() {
        let g = grid(&["#"]);
        let (h, v) = g.boundary();
        assert_eq!(h, vec![[0, 0, 1], [1, 0, 1]]);
        assert_eq!(v, vec![[0, 0, 1], [1, 0, 1]]);
    }

    #[test]
    fn primitive_count_is_what_geometry_builds() {
        // Random grids of several densities and shapes, with long runs (cut
        // into pieces) and single cells: the count never builds anything,
        // yet equals the segments and rectangles `geometry` makes.
        let mut next = crate::xorshift64(0x2545_f491_4f6c_dd1d);
        for k in 0..40_usize {
            let (w, h) = (1 + k % 7 * 9, 1 + k % 5 * 11);
            let density = (k % 4) as u64;
            let mut g = Occupancy::new(w, h).unwrap();
            for r in 0..h {
                for c in 0..w {
                    g.set(c, r, next() % 4 < density);
                }
            }
            let geo = g.geometry([0.0, 0.0], 1.0);
            assert_eq!(
                g.primitive_count(),
                geo.segments.len() + geo.rects.len(),
                "grid {k}: {w} × {h}"
            );
        }
        let stripes = grid(&["#.#.#.#.#.#.#.#.#.#."; 20]);
        // 10 stripes, 20 cells tall: 2 sides in 3 pieces each, 2 ends, 1 rectangle.
        assert_eq!(stripes.primitive_count(), 10 * (2 * 3 + 2 + 1));
    }

    #[test]
    fn cell_of_a_point() {
        assert_eq!(cell_of([0.75, 0.25], [0.0, 0.0], 0.5, 2, 1), Some((1, 0)));
        assert_eq!(cell_of([1.0, 0.25], [0.0, 0.0], 0.5, 2, 1), None);
        assert_eq!(cell_of([-0.1, 0.25], [0.0, 0.0], 0.5, 2, 1), None);
        assert_eq!(cell_of([f64::NAN, 0.0], [0.0, 0.0], 0.5, 2, 1), None);
    }
}
