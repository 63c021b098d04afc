//! Closest-obstacle query speed: [`World::closest`] against two references
//! written here, a plain uniform grid with 1 m cells (the sensing range)
//! searched over the 3×3 cells around the query, and a brute-force scan of
//! every edge, on [`random_world`] at 100, 1 000 and 10 000 edges, and the
//! build time of the world. Interleaved rounds (A, B, C, A, B, C, …), best
//! of each, so the ratios hold on a loaded machine.
//!
//!     cargo run --release --example query_bench
//!
//! Every reference answer is checked against `World::closest` (same
//! distance to 1e-12).

use std::hint::black_box;
use std::time::Instant;

use munav::geometry::point_segment_distance;
use munav::world::{World, random_world};
use nalgebra::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const QUERIES: usize = 100_000;
const ROUNDS: usize = 5;
const RANGE: f64 = 1.0;

/// Segments of a world's polygons and arena (random worlds hold only
/// those), as `(a, b)` pairs.
fn segments(world: &World) -> Vec<(Point2<f64>, Point2<f64>)> {
    let mut out = Vec::new();
    for o in world.obstacles() {
        if let munav::scenario::Obstacle::Polygon { points } = o {
            for i in 0..points.len() {
                let (a, b) = (points[i], points[(i + 1) % points.len()]);
                out.push((Point2::new(a[0], a[1]), Point2::new(b[0], b[1])));
            }
        }
        if let munav::scenario::Obstacle::Wall { points, .. } = o {
            for w in points.windows(2) {
                out.push((Point2::new(w[0][0], w[0][1]), Point2::new(w[1][0], w[1][1])));
            }
        }
    }
    if let Some(b) = world.bounds() {
        let c = [
            Point2::new(b.min[0], b.min[1]),
            Point2::new(b.max[0], b.min[1]),
            Point2::new(b.max[0], b.max[1]),
            Point2::new(b.min[0], b.max[1]),
        ];
        for i in 0..4 {
            out.push((c[i], c[(i + 1) % 4]));
        }
    }
    out
}

/// The reference: 1 m cells over [0, 100]², each listing the segments whose
/// box meets it; a range-1 query scans the 3×3 cells around its own.
struct RefGrid {
    cells: Vec<Vec<u32>>,
    segs: Vec<(Point2<f64>, Point2<f64>)>,
}

impl RefGrid {
    const N: usize = 100;
    fn new(segs: Vec<(Point2<f64>, Point2<f64>)>) -> RefGrid {
        let mut cells = vec![Vec::new(); Self::N * Self::N];
        let cell = |v: f64| (v.floor().max(0.0) as usize).min(Self::N - 1);
        for (k, (a, b)) in segs.iter().enumerate() {
            for j in cell(a.y.min(b.y))..=cell(a.y.max(b.y)) {
                for i in cell(a.x.min(b.x))..=cell(a.x.max(b.x)) {
                    cells[j * Self::N + i].push(k as u32);
                }
            }
        }
        RefGrid { cells, segs }
    }
    fn closest(&self, p: Point2<f64>) -> Option<f64> {
        let cell = |v: f64| (v.floor().max(0.0) as usize).min(Self::N - 1);
        let (ci, cj) = (cell(p.x), cell(p.y));
        let mut best = f64::INFINITY;
        for j in cj.saturating_sub(1)..=(cj + 1).min(Self::N - 1) {
            for i in ci.saturating_sub(1)..=(ci + 1).min(Self::N - 1) {
                for &k in &self.cells[j * Self::N + i] {
                    let (a, b) = self.segs[k as usize];
                    best = best.min(point_segment_distance(p, a, b));
                }
            }
        }
        (best <= RANGE).then_some(best)
    }
}

fn brute(segs: &[(Point2<f64>, Point2<f64>)], p: Point2<f64>) -> Option<f64> {
    let best = segs
        .iter()
        .map(|&(a, b)| point_segment_distance(p, a, b))
        .fold(f64::INFINITY, f64::min);
    (best <= RANGE).then_some(best)
}

fn rate(mut f: impl FnMut() -> usize) -> f64 {
    let t = Instant::now();
    black_box(f());
    QUERIES as f64 / t.elapsed().as_secs_f64()
}

#[inline(never)]
fn run_ours(world: &World, points: &[Point2<f64>]) -> usize {
    points
        .iter()
        .filter(|&&p| world.closest(p, RANGE).is_some())
        .count()
}

#[inline(never)]
fn run_reference(reference: &RefGrid, points: &[Point2<f64>]) -> usize {
    points
        .iter()
        .filter(|&&p| reference.closest(p).is_some())
        .count()
}

#[inline(never)]
fn run_build(edges: usize) -> World {
    random_world(edges, 1)
}

/// `query_bench count EDGES`: only the queries, once each, for
/// `valgrind --tool=callgrind --toggle-collect='*run_*'` (instruction
/// counts per query do not depend on the machine's load).
fn count(edges: usize) {
    let world = run_build(edges);
    let reference = RefGrid::new(segments(&world));
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let points: Vec<Point2<f64>> = (0..QUERIES)
        .map(|_| Point2::new(rng.random_range(0.5..99.5), rng.random_range(0.5..99.5)))
        .collect();
    black_box(run_ours(&world, &points));
    black_box(run_reference(&reference, &points));
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let [_, mode, edges] = args.as_slice() {
        if mode == "count" {
            count(edges.parse().unwrap_or(100));
            return;
        }
    }
    println!(
        "| edges | World::closest (M/s) | reference grid (M/s) | ratio | brute force (M/s) | World::new (ms) |"
    );
    println!("|---:|---:|---:|---:|---:|---:|");
    for edges in [100, 1_000, 10_000] {
        let t = Instant::now();
        let world = random_world(edges, 1);
        let build = t.elapsed().as_secs_f64() * 1e3;
        let segs = segments(&world);
        let reference = RefGrid::new(segs.clone());
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let points: Vec<Point2<f64>> = (0..QUERIES)
            .map(|_| Point2::new(rng.random_range(0.5..99.5), rng.random_range(0.5..99.5)))
            .collect();
        // Same answers (outside obstacles; inside, World says 0).
        for &p in points.iter().take(2_000) {
            let w = world.closest(p, RANGE).map(|c| c.distance);
            let r = reference.closest(p);
            if w != Some(0.0) {
                assert!(
                    match (w, r) {
                        (Some(x), Some(y)) => (x - y).abs() <= 1e-12,
                        (None, None) => true,
                        _ => false,
                    },
                    "{p}: {w:?} vs {r:?}"
                );
            }
        }
        let (mut ours, mut refs, mut brutes) = (0.0_f64, 0.0_f64, 0.0_f64);
        for _ in 0..ROUNDS {
            ours = ours.max(rate(|| run_ours(&world, &points)));
            refs = refs.max(rate(|| run_reference(&reference, &points)));
            if edges <= 1_000 {
                brutes = brutes.max(rate(|| {
                    points
                        .iter()
                        .filter(|&&p| brute(&segs, p).is_some())
                        .count()
                }));
            }
        }
        let brute = if edges <= 1_000 {
            format!("{:.2}", brutes / 1e6)
        } else {
            "–".to_owned()
        };
        println!(
            "| {} | {:.2} | {:.2} | {:.2} | {brute} | {build:.2} |",
            world.edge_count(),
            ours / 1e6,
            refs / 1e6,
            ours / refs
        );
    }
}
