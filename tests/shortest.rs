//! The shortest path of the robot's disc (`munav::analysis::shortest`) against worlds
//! whose answer is known in closed form, and its guarantees: the path it
//! returns is valid for the disc and never shorter than the optimum.

#![expect(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test fails by panicking"
)]

use munav::analysis::shortest::{Limits, Path, shortest_path};
use munav::math::{acos, atan2, hypot};
use munav::scenario::{Bounds, Obstacle};
use munav::world::World;
use nalgebra::Point2;

const R: f64 = 0.1;

fn solve(obstacles: &[Obstacle], bounds: Option<Bounds>, s: [f64; 2], g: [f64; 2]) -> Option<Path> {
    let world = World::new(obstacles, bounds.as_ref());
    let path = shortest_path(
        &world,
        Point2::new(s[0], s[1]),
        Point2::new(g[0], g[1]),
        R,
        &Limits::default(),
    )?;
    // Valid for the disc: every segment swept clear at the robot's radius.
    for w in path.points.windows(2) {
        assert!(world.segment_clear(w[0], w[1], R), "{:?}", w);
    }
    assert_eq!(path.points.first(), Some(&Point2::new(s[0], s[1])));
    assert_eq!(path.points.last(), Some(&Point2::new(g[0], g[1])));
    Some(path)
}

/// Length of the taut string from `p` around a circle (centre `c`, radius
/// `rho`) to `q`, wrapping it on the side where the arc between the two
/// points' directions (seen from `c`) measures `span` radians.
fn around(p: [f64; 2], c: [f64; 2], rho: f64, q: [f64; 2], span: f64) -> f64 {
    let d = |a: [f64; 2]| hypot(a[0] - c[0], a[1] - c[1]);
    let (dp, dq) = (d(p), d(q));
    let arc = span - acos(rho / dp) - acos(rho / dq);
    (dp * dp - rho * rho).sqrt() + (dq * dq - rho * rho).sqrt() + rho * arc
}

/// A path `length` that the closed-form optimum `exact` bounds from below,
/// within 0.02 % above it (`case` names the world in the messages).
fn assert_near_optimum(case: &str, length: f64, exact: f64) {
    let error = (length - exact) / exact;
    eprintln!("{case}: {length} vs {exact} ({:.4} %)", 100.0 * error);
    assert!(
        error > -1e-9,
        "{case}: shorter than the optimum: {length} < {exact}"
    );
    assert!(error < 2e-4, "{case}: {length} vs {exact}");
}

#[test]
fn empty_world_is_the_straight_line() {
    let bounds = Bounds {
        min: [0.0, 0.0],
        max: [20.0, 10.0],
    };
    let p = solve(&[], Some(bounds), [1.0, 1.0], [19.0, 8.0]).unwrap();
    assert_eq!(p.points.len(), 2);
    assert!((p.length - hypot(18.0, 7.0)).abs() < 1e-12);
}

#[test]
fn around_a_disc() {
    for (radius, start, goal) in [
        (1.0, [0.0, 0.0], [10.0, 0.0]),
        (2.5, [0.0, 0.3], [10.0, -0.3]),
        (0.4, [3.0, 0.0], [7.0, 0.0]),
    ] {
        let disc = Obstacle::Circle {
            center: [5.0, 0.0],
            radius,
        };
        let p = solve(&[disc], None, start, goal).unwrap();
        let rho = radius + R;
        // Directions from the centre to start and goal: the arc over the
        // top spans the angle between them the short way round.
        let a = atan2(start[1], start[0] - 5.0);
        let b = atan2(goal[1], goal[0] - 5.0);
        let span = (a - b)
            .abs()
            .min(2.0 * std::f64::consts::PI - (a - b).abs());
        let exact = around(start, [5.0, 0.0], rho, goal, span);
        assert_near_optimum(&format!("disc r={radius}"), p.length, exact);
    }
}

#[test]
fn through_a_gap_in_a_wall() {
    // A thin wall along x = 5 with a 1.2 m gap between y = 2.4 and 3.6:
    // the taut string wraps the lower wall's rounded end.
    let t = 0.1;
    let walls = [
        Obstacle::Wall {
            points: vec![[5.0, -10.0], [5.0, 2.4]],
            thickness: t,
        },
        Obstacle::Wall {
            points: vec![[5.0, 3.6], [5.0, 12.0]],
            thickness: t,
        },
    ];
    let bounds = Bounds {
        min: [-2.0, -10.0],
        max: [12.0, 12.0],
    };
    for (start, goal) in [([0.0, 0.0], [10.0, 0.0]), ([1.0, -3.0], [9.0, 1.0])] {
        let p = solve(&walls, Some(bounds), start, goal).unwrap();
        let c = [5.0, 2.4];
        let angle = |q: [f64; 2]| atan2(q[1] - c[1], q[0] - c[0]);
        // Both directions point below the wall's end; the string goes over
        // it, the long way round the circle.
        let inner = (angle(start) - angle(goal)).abs();
        let inner = inner.min(2.0 * std::f64::consts::PI - inner);
        let exact = around(
            start,
            c,
            0.5 * t + R,
            goal,
            2.0 * std::f64::consts::PI - inner,
        );
        assert_near_optimum(&format!("gap {start:?}→{goal:?}"), p.length, exact);
    }
}

#[test]
fn closed_room_has_no_path() {
    let ring = Obstacle::Wall {
        points: vec![[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0], [4.0, 4.0]],
        thickness: 0.2,
    };
    let bounds = Bounds {
        min: [0.0, 0.0],
        max: [10.0, 10.0],
    };
    assert!(
        solve(
            std::slice::from_ref(&ring),
            Some(bounds),
            [1.0, 1.0],
            [5.0, 5.0]
        )
        .is_none()
    );
    // A gap narrower than the disc: still no path.
    let gap = Obstacle::Wall {
        points: vec![[0.0, 5.0], [4.9, 5.0]],
        thickness: 0.2,
    };
    let gap2 = Obstacle::Wall {
        points: vec![[5.2, 5.0], [10.0, 5.0]],
        thickness: 0.2,
    };
    assert!(solve(&[gap, gap2], Some(bounds), [5.0, 1.0], [5.0, 9.0]).is_none());
}

#[test]
fn a_maze_path_is_at_least_the_straight_line_and_bounded_by_the_corridors() {
    let s = munav::scenario::presets::default_scenario("maze").unwrap();
    let p = munav::analysis::shortest::for_scenario(&s).expect("a default maze is solvable");
    let straight = (s.goal_point() - s.start_point()).norm();
    assert!(p.length > straight);
    // No longer than visiting every cell centre once (25 cells, 3 m apart).
    assert!(p.length < 25.0 * 3.0, "{}", p.length);
}

#[test]
fn bad_input_gives_none() {
    let world = World::new(&[], None);
    let l = Limits::default();
    let o = Point2::new(0.0, 0.0);
    assert!(shortest_path(&world, Point2::new(f64::NAN, 0.0), o, R, &l).is_none());
    assert!(shortest_path(&world, o, Point2::new(1.0, 1.0), f64::NAN, &l).is_none());
    let zero = Limits { spacing: 0.0, ..l };
    let disc = [Obstacle::Circle {
        center: [5.0, 0.0],
        radius: 1.0,
    }];
    let w = World::new(&disc, None);
    assert!(shortest_path(&w, o, Point2::new(10.0, 0.0), R, &zero).is_none());
}

/// Obstacles stacked on one another (the same numbers) are one obstacle to
/// the reference: the same path to the last bit as with one copy of each,
/// a circle and a rectangle, once the world merges its copies
/// (`World::merge_copies`, which `for_scenario` does), in a handful of
/// queries' time (each copy was distance-tested by every query: 10,000
/// copies took seconds).
#[test]
fn stacked_copies_give_the_one_copys_path() {
    let one = [
        Obstacle::Circle {
            center: [0.0, 0.3],
            radius: 2.0,
        },
        Obstacle::Rect {
            min: [3.0, -2.0],
            max: [4.0, 1.5],
        },
    ];
    let stacked: Vec<Obstacle> = (0..3000).flat_map(|_| one.clone()).collect();
    let bounds = Some(Bounds {
        min: [-6.0, -5.0],
        max: [8.0, 5.0],
    });
    let (s, g) = ([-4.0, 0.0], [7.0, 0.2]);
    let a = solve(&one, bounds, s, g).unwrap();
    let mut world = World::new(&stacked, bounds.as_ref());
    world.merge_copies();
    let (s, g) = (Point2::new(s[0], s[1]), Point2::new(g[0], g[1]));
    let b = shortest_path(&world, s, g, R, &Limits::default()).unwrap();
    assert_eq!(a.length.to_bits(), b.length.to_bits());
    assert_eq!(a.points, b.points);
}
