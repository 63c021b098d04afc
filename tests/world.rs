//! The indexed world queries agree with a brute-force reference written
//! independently here, on random worlds (fixed seeds) of every obstacle type.

#![expect(clippy::panic, reason = "a test fails by panicking")]

use munav::scenario::{Bounds, Obstacle};
use munav::world::{ClosestHint, World, random_world};
use nalgebra::{Point2, Vector2};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const EXACT: f64 = 1e-12;

fn pt(q: [f64; 2]) -> Point2<f64> {
    Point2::new(q[0], q[1])
}

fn seg_dist(p: Point2<f64>, a: Point2<f64>, b: Point2<f64>) -> f64 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(&ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

/// Winding number, independent of the crate's even–odd test.
fn winding(p: Point2<f64>, ring: &[Point2<f64>]) -> i32 {
    let mut w = 0;
    for (i, &a) in ring.iter().enumerate() {
        let b = ring[(i + 1) % ring.len()];
        let side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
        if a.y <= p.y && b.y > p.y && side > 0.0 {
            w += 1;
        } else if a.y > p.y && b.y <= p.y && side < 0.0 {
            w -= 1;
        }
    }
    w
}

fn rect_ring(min: [f64; 2], max: [f64; 2]) -> Vec<Point2<f64>> {
    vec![pt(min), pt([max[0], min[1]]), pt(max), pt([min[0], max[1]])]
}

/// An obstacle prepared for the reference: vertices as points, and a box
/// (lower x, lower y, upper x, upper y) enclosing it.
struct Shape {
    obstacle: Obstacle,
    points: Vec<Point2<f64>>,
    aabb: [f64; 4],
}

/// The brute-force reference: scans every obstacle (skipping one only when
/// its box is already farther than the best distance found).
struct Reference {
    shapes: Vec<Shape>,
    bounds: Option<Bounds>,
}

impl Reference {
    fn new(w: &World) -> Reference {
        let shapes = w
            .obstacles()
            .iter()
            .map(|o| {
                let (points, pad) = match o {
                    Obstacle::Polygon { points } => (points.iter().map(|&q| pt(q)).collect(), 0.0),
                    Obstacle::Rect { min, max } => (rect_ring(*min, *max), 0.0),
                    Obstacle::Circle { center, radius } => (vec![pt(*center)], *radius),
                    Obstacle::Wall { points, thickness } => {
                        (points.iter().map(|&q| pt(q)).collect(), thickness / 2.0)
                    }
                    Obstacle::Grid {
                        origin,
                        resolution,
                        width,
                        height,
                        ..
                    } => {
                        let (min, max) =
                            munav::world::occupancy::extent(*origin, *resolution, *width, *height);
                        (rect_ring(min, max), 0.0)
                    }
                };
                let mut aabb = [
                    f64::INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ];
                for q in &points {
                    aabb = [
                        aabb[0].min(q.x),
                        aabb[1].min(q.y),
                        aabb[2].max(q.x),
                        aabb[3].max(q.y),
                    ];
                }
                let aabb = [aabb[0] - pad, aabb[1] - pad, aabb[2] + pad, aabb[3] + pad];
                Shape {
                    obstacle: o.clone(),
                    points,
                    aabb,
                }
            })
            .collect();
        Reference {
            shapes,
            bounds: w.bounds().copied(),
        }
    }

    /// Distance from `p` to obstacle `i` (0 inside).
    fn distance(&self, i: usize, p: Point2<f64>) -> f64 {
        let s = &self.shapes[i];
        let ring = &s.points;
        let ring_distance = || {
            if winding(p, ring) != 0 {
                return 0.0;
            }
            (0..ring.len())
                .map(|i| seg_dist(p, ring[i], ring[(i + 1) % ring.len()]))
                .fold(f64::INFINITY, f64::min)
        };
        match &s.obstacle {
            Obstacle::Polygon { .. } | Obstacle::Rect { .. } => ring_distance(),
            Obstacle::Circle { radius, .. } => ((p - ring[0]).norm() - radius).max(0.0),
            Obstacle::Wall { thickness, .. } => {
                let core = if ring.len() == 1 {
                    (p - ring[0]).norm()
                } else {
                    ring.windows(2)
                        .map(|w| seg_dist(p, w[0], w[1]))
                        .fold(f64::INFINITY, f64::min)
                };
                (core - thickness / 2.0).max(0.0)
            }
            Obstacle::Grid {
                origin,
                resolution,
                width,
                height,
                cells,
            } => {
                // Every occupied cell is a box.
                let Ok(g) = munav::world::occupancy::Occupancy::decode(*width, *height, cells)
                else {
                    return f64::INFINITY;
                };
                let mut best = f64::INFINITY;
                for r in 0..g.height() {
                    for c in 0..g.width() {
                        if g.get(c, r) {
                            let x0 = origin[0] + c as f64 * resolution;
                            let y0 = origin[1] + r as f64 * resolution;
                            let dx = (x0 - p.x).max(p.x - (x0 + resolution)).max(0.0);
                            let dy = (y0 - p.y).max(p.y - (y0 + resolution)).max(0.0);
                            best = best.min(munav::math::hypot(dx, dy));
                        }
                    }
                }
                best
            }
        }
    }

    fn clearance(&self, p: Point2<f64>) -> f64 {
        let mut best = self
            .bounds
            .as_ref()
            .map_or(f64::INFINITY, |b| bounds_distance(p, b));
        for (i, s) in self.shapes.iter().enumerate() {
            let dx = (s.aabb[0] - p.x).max(p.x - s.aabb[2]).max(0.0);
            let dy = (s.aabb[1] - p.y).max(p.y - s.aabb[3]).max(0.0);
            if dx * dx + dy * dy < best * best {
                best = best.min(self.distance(i, p));
            }
        }
        best
    }
}

fn bounds_distance(p: Point2<f64>, b: &Bounds) -> f64 {
    let d = (p.x - b.min[0])
        .min(b.max[0] - p.x)
        .min(p.y - b.min[1])
        .min(b.max[1] - p.y);
    d.max(0.0)
}

/// A world of every obstacle type, inside a 60 m × 40 m arena.
fn mixed_world(n: usize, seed: u64) -> World {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut obs = Vec::new();
    for k in 0..n {
        let c = [rng.random_range(2.0..58.0), rng.random_range(2.0..38.0)];
        obs.push(match k % 4 {
            0 => {
                // Some large rings, to exercise the indexed containment test.
                let m = if k % 16 == 0 {
                    rng.random_range(40..200)
                } else {
                    rng.random_range(3..12)
                };
                let base = rng.random_range(0.0..6.3);
                Obstacle::Polygon {
                    points: (0..m)
                        .map(|i| {
                            let a = base
                                + std::f64::consts::TAU * (i as f64 + rng.random_range(0.1..0.9))
                                    / m as f64;
                            let r = rng.random_range(0.3..2.5);
                            [
                                c[0] + r * munav::math::cos(a),
                                c[1] + r * munav::math::sin(a),
                            ]
                        })
                        .collect(),
                }
            }
            1 => Obstacle::Circle {
                center: c,
                radius: rng.random_range(0.1..2.0),
            },
            2 => Obstacle::Rect {
                min: c,
                max: [
                    c[0] + rng.random_range(0.1..3.0),
                    c[1] + rng.random_range(0.1..3.0),
                ],
            },
            _ => {
                let m = rng.random_range(1..6);
                let mut q = c;
                let mut points = vec![q];
                for _ in 1..m {
                    q = [
                        q[0] + rng.random_range(-2.0..2.0),
                        q[1] + rng.random_range(-2.0..2.0),
                    ];
                    points.push(q);
                }
                Obstacle::Wall {
                    points,
                    thickness: rng.random_range(0.05..0.6),
                }
            }
        });
    }
    let bounds = Bounds {
        min: [0.0, 0.0],
        max: [60.0, 40.0],
    };
    World::new(&obs, Some(&bounds))
}

fn random_point(rng: &mut ChaCha8Rng, w: &World) -> Point2<f64> {
    let (lo, hi) = w
        .bounds()
        .map_or(([0.0, 0.0], [100.0, 100.0]), |b| (b.min, b.max));
    // A little outside the arena too.
    Point2::new(
        rng.random_range(lo[0] - 1.0..hi[0] + 1.0),
        rng.random_range(lo[1] - 1.0..hi[1] + 1.0),
    )
}

fn check_closest(w: &World, queries: usize, seed: u64) {
    let r = Reference::new(w);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut inside = 0;
    for _ in 0..queries {
        let p = random_point(&mut rng, w);
        let expected = r.clearance(p);
        let Some(c) = w.closest(p, f64::INFINITY) else {
            panic!("no closest point at {p} in a bounded world");
        };
        assert!(
            (c.distance - expected).abs() <= EXACT,
            "at {p}: {} vs {expected}",
            c.distance
        );
        assert!(
            ((c.point - p).norm() - c.distance).abs() <= EXACT,
            "point not at distance"
        );
        assert!(
            r.clearance(c.point) <= EXACT,
            "closest point {} not on a surface",
            c.point
        );
        assert_eq!(w.contains(p), expected == 0.0, "contains at {p}");
        assert!((w.clearance(p) - expected).abs() <= EXACT);
        // The range limit is inclusive.
        assert_eq!(
            w.closest(p, expected + 1e-6).map(|c| c.point),
            Some(c.point)
        );
        if expected > 1e-6 {
            assert_eq!(w.closest(p, expected - 1e-6), None);
        }
        match w.obstacle_at(p) {
            Some(i) => {
                inside += 1;
                assert_eq!(r.distance(i, p), 0.0);
            }
            None => assert!((0..r.shapes.len()).all(|i| r.distance(i, p) > 0.0)),
        }
    }
    assert!(inside > 0, "some queries must land inside obstacles");
}

#[test]
fn closest_matches_brute_force_on_mixed_worlds() {
    let w = mixed_world(40, 1);
    assert!(
        w.edge_count() > 200 && w.edge_count() < 1000,
        "{}",
        w.edge_count()
    );
    check_closest(&w, 1500, 11);
    check_closest(&mixed_world(400, 2), 400, 12);
}

#[test]
fn closest_matches_brute_force_at_100_and_10000_edges() {
    let small = random_world(100, 5);
    assert_eq!(small.edge_count(), 100);
    check_closest(&small, 2000, 21);
    let large = random_world(10_000, 6);
    assert_eq!(large.edge_count(), 10_000);
    check_closest(&large, 100, 22);
}

#[test]
fn empty_unbounded_world_has_no_obstacle() {
    let w = World::new(&[], None);
    let p = Point2::new(3.0, -4.0);
    assert_eq!(w.closest(p, f64::INFINITY), None);
    assert_eq!(w.clearance(p), f64::INFINITY);
    assert!(!w.contains(p));
    assert!(w.segment_clear(p, Point2::new(100.0, 100.0), 5.0));
    assert_eq!(w.first_contact(p, Point2::new(100.0, 100.0), 5.0), 1.0);
}

/// Distance from segment a–b to the obstacles, by dense sampling plus the
/// exact distance at the sampled points (a lower bound to within the
/// sampling step).
fn sampled_segment_clearance(r: &Reference, a: Point2<f64>, b: Point2<f64>, samples: usize) -> f64 {
    (0..=samples)
        .map(|k| r.clearance(a + (b - a) * (k as f64 / samples as f64)))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn segment_clear_agrees_with_sampling() {
    let w = mixed_world(60, 3);
    let r = Reference::new(&w);
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let (mut clear, mut blocked) = (0, 0);
    for _ in 0..200 {
        let a = random_point(&mut rng, &w);
        let b = a + Vector2::new(rng.random_range(-6.0..6.0), rng.random_range(-6.0..6.0));
        let c = rng.random_range(0.0..0.5);
        let len = (b - a).norm();
        let samples = 300;
        let sampled = sampled_segment_clearance(&r, a, b, samples);
        // Sampling overestimates the true distance by at most half a step.
        let step = len / samples as f64;
        let answer = w.segment_clear(a, b, c);
        if sampled <= c {
            assert!(!answer, "{a}–{b} passes within {sampled} < {c}");
            blocked += 1;
        } else if sampled > c + step {
            assert!(answer, "{a}–{b} stays {sampled} > {c} away");
            clear += 1;
        }
    }
    assert!(
        clear > 50 && blocked > 50,
        "{clear} clear, {blocked} blocked"
    );
}

#[test]
fn first_contact_stops_exactly_at_contact() {
    let w = mixed_world(60, 4);
    let r = Reference::new(&w);
    let mut rng = ChaCha8Rng::seed_from_u64(41);
    let (mut clipped, mut free) = (0, 0);
    for _ in 0..400 {
        let a = random_point(&mut rng, &w);
        let radius = rng.random_range(0.05..0.5);
        if r.clearance(a) <= radius + 1e-6 {
            continue;
        }
        let b = a + Vector2::new(rng.random_range(-4.0..4.0), rng.random_range(-4.0..4.0));
        let t = w.first_contact(a, b, radius);
        assert!((0.0..=1.0).contains(&t));
        let stop = a + (b - a) * t;
        // No penetration anywhere on the clipped move.
        let on_path = sampled_segment_clearance(&r, a, stop, 100);
        assert!(
            on_path >= radius - EXACT,
            "{a}→{stop} penetrates: {on_path} < {radius}"
        );
        if t < 1.0 {
            clipped += 1;
            let gap = r.clearance(stop) - radius;
            assert!(gap.abs() <= EXACT, "clipped at {stop}, gap {gap}");
            // From the contact, pushing on is blocked.
            assert_eq!(w.first_contact(stop, b, radius), 0.0);
        } else {
            free += 1;
            assert!(r.clearance(b) >= radius - EXACT);
        }
    }
    assert!(clipped > 30 && free > 30, "{clipped} clipped, {free} free");
}

/// Unvalidated input (NaN, infinities, empty or degenerate shapes) gives
/// unspecified answers but never panics.
#[test]
fn invalid_worlds_do_not_panic() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let obstacles = vec![
        Obstacle::Polygon { points: vec![] },
        Obstacle::Polygon {
            points: vec![[0.0, 0.0], [1.0, 1.0]],
        },
        Obstacle::Polygon {
            points: vec![[nan, 0.0], [1.0, inf], [2.0, 0.0]],
        },
        Obstacle::Polygon {
            points: (0..40).map(|i| [f64::from(i % 3), nan]).collect(),
        },
        Obstacle::Circle {
            center: [nan, 1.0],
            radius: -1.0,
        },
        Obstacle::Circle {
            center: [1.0, 1.0],
            radius: inf,
        },
        Obstacle::Rect {
            min: [2.0, 2.0],
            max: [1.0, 1.0],
        },
        Obstacle::Wall {
            points: vec![],
            thickness: nan,
        },
        Obstacle::Wall {
            points: vec![[0.0, 0.0]],
            thickness: -3.0,
        },
    ];
    let bounds = [
        None,
        Some(Bounds {
            min: [5.0, 5.0],
            max: [0.0, 0.0],
        }),
        Some(Bounds {
            min: [nan, 0.0],
            max: [inf, 1.0],
        }),
    ];
    // Finite but huge: their extent overflowed to ∞, and a rectangle from
    // −1e308 to 1e308 panicked in the index's cell counts.
    let max = f64::MAX;
    let huge = vec![
        Obstacle::Rect {
            min: [-1e308, -1e308],
            max: [1e308, 1e308],
        },
        Obstacle::Circle {
            center: [max, -max],
            radius: max,
        },
        Obstacle::Wall {
            points: vec![[-max, 0.0], [max, 1.0], [0.0, max]],
            thickness: 1e300,
        },
        Obstacle::Polygon {
            points: vec![[-max, -max], [max, -max], [0.0, max]],
        },
        Obstacle::Circle {
            center: [0.0, 0.0],
            radius: 1.0,
        },
    ];
    let queries = [
        [0.5, 0.5],
        [nan, 0.0],
        [inf, -inf],
        [1e300, -1e300],
        [3.0, 3.0],
        [max, max],
    ];
    for (obstacles, b) in bounds
        .iter()
        .map(|b| (&obstacles, b))
        .chain(bounds.iter().map(|b| (&huge, b)))
    {
        let w = World::new(obstacles, b.as_ref());
        for &q in &queries {
            let p = pt(q);
            let _ = w.closest(p, 1.0);
            let _ = w.closest(p, nan);
            let _ = w.contains(p);
            let _ = w.obstacle_at(p);
            let _ = w.obstacle_near(p, nan);
            let _ = w.clearance(p);
            for &r in &queries {
                let _ = w.segment_clear(p, pt(r), 0.1);
                let t = w.first_contact(p, pt(r), nan);
                assert!((0.0..=1.0).contains(&t), "{t}");
            }
        }
    }
}

/// The simulation skips `first_contact` for moves shorter than
/// `sim::free_move` of the sensed clearance: on random worlds of every
/// obstacle type, every such move (in any direction, up to the bound
/// itself) is indeed free, for discs of several radii.
#[test]
fn moves_shorter_than_the_free_move_are_never_clipped() {
    let mut checked = 0;
    for (w, seed) in [(mixed_world(60, 8), 81), (random_world(2_000, 9), 82)] {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for _ in 0..3_000 {
            let a = random_point(&mut rng, &w);
            let radius = rng.random_range(0.0..0.4);
            let clearance = w.clearance(a);
            let free = munav::sim::free_move(clearance, radius, a);
            if free.is_nan() || free <= 0.0 {
                continue;
            }
            // Lengths up to just below the bound, biased towards it.
            let u: f64 = rng.random_range(0.0..1.0);
            let len = free * (1.0 - u * u * u * u) * (1.0 - 1e-15);
            let angle = rng.random_range(0.0..std::f64::consts::TAU);
            let b = a + Vector2::new(munav::math::cos(angle), munav::math::sin(angle)) * len;
            assert_eq!(
                w.first_contact(a, b, radius),
                1.0,
                "{a}→{b}, radius {radius}, clearance {clearance}"
            );
            checked += 1;
        }
    }
    assert!(checked > 2_000, "{checked}");
}

/// A world like an imported occupancy map: thousands of small rectangles
/// in a dense maze-like pattern (the grid index's hard case: many
/// primitives per sensing range), checked against brute force.
#[test]
fn closest_matches_brute_force_on_a_dense_rect_map() {
    let mut rng = ChaCha8Rng::seed_from_u64(91);
    let mut obstacles = Vec::new();
    let cell = 0.05;
    for j in 0..200 {
        for i in 0..200 {
            // Walls on a 10-cell lattice with gaps, plus clutter.
            let wall = (i % 10 == 0 || j % 10 == 0) && rng.random_range(0..4) != 0;
            if wall || rng.random_range(0..40) == 0 {
                let (x, y) = (f64::from(i) * cell, f64::from(j) * cell);
                obstacles.push(Obstacle::Rect {
                    min: [x, y],
                    max: [x + cell, y + cell],
                });
            }
        }
    }
    let bounds = Bounds {
        min: [-0.5, -0.5],
        max: [10.5, 10.5],
    };
    let w = World::new(&obstacles, Some(&bounds));
    assert!(w.edge_count() > 20_000, "{}", w.edge_count());
    check_closest(&w, 60, 92);
}

/// Whether two closest-obstacle answers are the same to the last bit.
fn same_bits(a: Option<munav::world::Closest>, b: Option<munav::world::Closest>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => {
            a.distance.to_bits() == b.distance.to_bits()
                && a.point.x.to_bits() == b.point.x.to_bits()
                && a.point.y.to_bits() == b.point.y.to_bits()
        }
        (None, None) => true,
        _ => false,
    }
}

/// `closest_hinted` answers exactly what `closest` answers (the same bits),
/// whatever the hint: fresh, carried along a walk, left by a far-away query,
/// or left by another world; and the walk's answers match brute force.
#[test]
fn hinted_closest_is_closest_whatever_the_hint() {
    let worlds = [
        mixed_world(40, 3),
        random_world(100, 7),
        random_world(3_000, 8),
        occupancy_world(9),
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    // A hint left by the last world's queries, to start the next world's.
    let mut foreign = ClosestHint::default();
    let mut found = 0;
    for w in &worlds {
        let r = Reference::new(w);
        for range in [0.05, 0.4, 1.0, 2.5, f64::INFINITY] {
            // A walk in steps of 2 cm, carrying the hint; jumps now and then.
            let mut hint = foreign;
            let mut p = random_point(&mut rng, w);
            for k in 0..400 {
                if k % 100 == 99 {
                    p = random_point(&mut rng, w);
                } else {
                    let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                    p += Vector2::new(munav::math::cos(a), munav::math::sin(a)) * 0.02;
                }
                let got = w.closest_hinted(p, range, &mut hint);
                let want = w.closest(p, range);
                assert!(
                    same_bits(got, want),
                    "at {p}, range {range}: {got:?} vs {want:?}"
                );
                let expected = r.clearance(p);
                match got {
                    Some(c) => {
                        found += 1;
                        assert!((c.distance - expected).abs() <= EXACT, "at {p}");
                        assert!(c.distance <= range);
                    }
                    None => assert!(expected > range - EXACT, "at {p}: missed {expected}"),
                }
                // A hint from an unrelated query elsewhere.
                let mut stale = ClosestHint::default();
                w.closest_hinted(random_point(&mut rng, w), f64::INFINITY, &mut stale);
                assert!(same_bits(w.closest_hinted(p, range, &mut stale), want));
            }
            foreign = hint;
        }
    }
    assert!(found > 2_000, "{found}");
}

/// A world of one occupancy map (random blocks of cells, some large enough
/// that their inside is farther than a short range from every edge) in an
/// arena, as the importers make.
fn occupancy_world(seed: u64) -> World {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (cols, rows) = (120, 80);
    let mut grid =
        munav::world::occupancy::Occupancy::new(cols, rows).unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..40 {
        let (c, r) = (rng.random_range(0..cols), rng.random_range(0..rows));
        let (w, h) = (rng.random_range(1..25), rng.random_range(1..25));
        for i in c..(c + w).min(cols) {
            for j in r..(r + h).min(rows) {
                grid.set(i, j, true);
            }
        }
    }
    let map = Obstacle::grid([0.3, -0.2], 0.5, &grid);
    let bounds = Bounds {
        min: [0.0, 0.0],
        max: [60.0, 40.0],
    };
    World::new(&[map], Some(&bounds))
}

/// Walks carrying the hint into and out of polygons, rectangles and
/// occupancy cells, with ranges shorter than the depth of their insides
/// (where the answer is the containment test's, not a primitive's), answer
/// as the unhinted query, to the last bit, and distance 0 exactly where
/// the world contains the point.
#[test]
fn hinted_containment_follows_walks_in_and_out() {
    let ring = |c: [f64; 2], r: f64, m: usize| {
        (0..m)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / m as f64;
                [
                    c[0] + r * munav::math::cos(a),
                    c[1] + r * munav::math::sin(a),
                ]
            })
            .collect::<Vec<_>>()
    };
    let shapes = World::new(
        &[
            Obstacle::Rect {
                min: [10.0, 10.0],
                max: [20.0, 20.0],
            },
            Obstacle::Polygon {
                points: ring([35.0, 15.0], 6.0, 7),
            },
            Obstacle::Polygon {
                points: ring([50.0, 25.0], 8.0, 100),
            },
        ],
        Some(&Bounds {
            min: [0.0, 0.0],
            max: [60.0, 40.0],
        }),
    );
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut inside = 0;
    for w in [&shapes, &occupancy_world(11)] {
        for range in [0.05, 0.3, 1.0, f64::INFINITY] {
            let mut hint = ClosestHint::default();
            let mut p = Point2::new(1.0, 1.0);
            // Long straight legs in random directions, 3 cm a step.
            let mut heading = Vector2::new(1.0, 0.0);
            for k in 0..6_000 {
                if k % 300 == 0 {
                    let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                    heading = Vector2::new(munav::math::cos(a), munav::math::sin(a));
                }
                p += heading * 0.03;
                if !(p.x > 0.0 && p.x < 60.0 && p.y > 0.0 && p.y < 40.0) {
                    p = Point2::new(30.0, 20.0);
                }
                let want = w.closest(p, range);
                let got = w.closest_hinted(p, range, &mut hint);
                assert!(
                    same_bits(got, want),
                    "at {p}, range {range}: {got:?} vs {want:?}"
                );
                let contained = w.contains(p);
                if contained {
                    inside += 1;
                }
                assert_eq!(
                    contained,
                    got.is_some_and(|c| c.distance == 0.0),
                    "at {p}, range {range}"
                );
            }
        }
    }
    assert!(inside > 1_000, "{inside}");
}

/// The hint's two-item shortcut (a robot between two walls, or at a
/// corner, where the nearest two swap): walks along a corridor's centre
/// line (both walls at exactly the same distance), just off it, and
/// around the inside of a corner, carrying the hint; every answer is the
/// unhinted one to the last bit.
#[test]
fn hinted_closest_between_two_walls_is_closest() {
    let obstacles = [
        Obstacle::Rect {
            min: [0.0, 0.0],
            max: [10.0, 1.0],
        },
        Obstacle::Rect {
            min: [0.0, 2.0],
            max: [10.0, 3.0],
        },
        Obstacle::Rect {
            min: [10.0, 0.0],
            max: [11.0, 3.0],
        },
    ];
    let bounds = Bounds {
        min: [-1.0, -1.0],
        max: [12.0, 4.0],
    };
    let w = World::new(&obstacles, Some(&bounds));
    for offset in [0.0, 1e-9, 0.01, 0.2] {
        for range in [0.4, 0.5, 0.6, 1.0, f64::INFINITY] {
            let mut hint = ClosestHint::default();
            // Along the centre line to the corner, then up its side.
            for k in 0..=500 {
                let t = f64::from(k) * 0.02;
                let p = if t <= 9.5 {
                    Point2::new(t, 1.5 + offset)
                } else {
                    Point2::new(9.5 - offset, 1.5 - (t - 9.5))
                };
                let want = w.closest(p, range);
                let got = w.closest_hinted(p, range, &mut hint);
                assert!(
                    same_bits(got, want),
                    "at {p}, range {range}: {got:?} vs {want:?}"
                );
            }
        }
    }
}

/// `World::first_contacts` (a range scan's fan of moves from one point)
/// gives each move's `first_contact` to the last bit: on sparse worlds
/// (the items near the fan gathered once), a dense one (each move walked),
/// a world with moving obstacles, for discs of radius 0 (rays) and more,
/// from free points, points on and inside obstacles and outside the arena.
#[test]
fn a_fan_of_moves_gives_each_moves_first_contact_to_the_bit() {
    let office = munav::scenario::presets::default_scenario("office")
        .unwrap_or_else(|e| panic!("office: {e}"));
    let mut moving = munav::scenario::presets::with_walkers(&office, 10, 0.5, 1).world();
    moving.advance(3.0, Point2::new(-100.0, -100.0), 0.1);
    assert!(moving.is_dynamic());
    let worlds = [
        (mixed_world(60, 4), 91),
        (mixed_world(12, 5), 92),
        (random_world(2_000, 9), 93),
        (office.world(), 94),
        (moving, 95),
    ];
    let (mut compared, mut clipped) = (0_usize, 0_usize);
    for (w, seed) in &worlds {
        let mut rng = ChaCha8Rng::seed_from_u64(*seed);
        for k in 0..300 {
            let mut a = random_point(&mut rng, w);
            // Every third start on an obstacle's surface, a little off it
            // or inside it: the touching and blocked cases.
            if k % 3 == 0 {
                if let Some(c) = w.closest(a, f64::INFINITY) {
                    a = c.point + (a - c.point) * rng.random_range(-0.01..0.01);
                }
            }
            let radius = match k % 4 {
                0 | 1 => 0.0,
                2 => rng.random_range(0.0..0.3),
                _ => 0.1,
            };
            let length = [0.05, 1.0, 2.5, 8.0][k % 4] * rng.random_range(0.5..1.0);
            let n = rng.random_range(1..40);
            let turn = rng.random_range(0.0..std::f64::consts::TAU);
            let ends: Vec<Point2<f64>> = (0..n)
                .map(|i| {
                    let angle = turn + std::f64::consts::TAU * i as f64 / n as f64;
                    a + Vector2::new(munav::math::cos(angle), munav::math::sin(angle)) * length
                })
                .collect();
            let mut fan = Vec::new();
            w.first_contacts(a, &ends, radius, &mut fan);
            assert_eq!(fan.len(), ends.len());
            for (&b, &t) in ends.iter().zip(&fan) {
                let one = w.first_contact(a, b, radius);
                assert_eq!(
                    t.to_bits(),
                    one.to_bits(),
                    "{a}→{b}, radius {radius}: {t} vs {one}"
                );
                compared += 1;
                clipped += usize::from(t < 1.0);
            }
        }
    }
    assert!(
        compared > 20_000 && clipped > 3_000,
        "{compared} compared, {clipped} clipped"
    );
}
