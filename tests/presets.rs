//! The paper's scenario families (section VII): every generator gives a
//! valid, solvable scenario over its parameter range, deterministically.

#![expect(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use munav::Scenario;
use munav::scenario::Obstacle;
use munav::scenario::presets::{
    self, CLEARANCE, NAMES, connected, default_scenario, generate, presets,
};

fn set(pairs: &[(&str, f64)]) -> Vec<(String, f64)> {
    pairs.iter().map(|&(k, v)| (k.to_owned(), v)).collect()
}

fn check(name: &str, params: &[(&str, f64)]) -> Scenario {
    let s = generate(name, &set(params)).unwrap_or_else(|e| panic!("{name} {params:?}: {e}"));
    if let Err(e) = s.validate() {
        panic!("{name} {params:?} is invalid: {e}");
    }
    assert!(
        connected(&s, CLEARANCE),
        "{name} {params:?}: start and goal are not connected"
    );
    s
}

#[test]
fn names_match_presets() {
    let listed: Vec<&str> = presets().iter().map(|p| p.name).collect();
    assert_eq!(listed, presets::ALL_NAMES);
    let both: Vec<&str> = NAMES.into_iter().chain(presets::DYNAMIC_NAMES).collect();
    assert_eq!(listed, both);
    for p in presets() {
        assert!(!p.doc.is_empty());
        for spec in p.params {
            assert!(
                spec.min <= spec.default && spec.default <= spec.max,
                "{}.{}",
                p.name,
                spec.name
            );
            assert!(!spec.integer || spec.default.fract() == 0.0);
        }
    }
}

#[test]
fn every_default_is_valid_connected_and_bounded() {
    for name in presets::ALL_NAMES {
        let s = check(name, &[]);
        assert_eq!(s, default_scenario(name).unwrap());
        let b = s.bounds.expect("every family has an arena");
        assert_eq!(b.min, [0.0, 0.0]);
        let size = (b.max[0] - b.min[0]).max(b.max[1] - b.min[1]);
        assert!((8.0..=70.0).contains(&size), "{name}: arena {size} m");
        assert!(s.max_steps >= 60_000, "{name}: max_steps {}", s.max_steps);
        if name != "empty" {
            assert!(!s.obstacles.is_empty(), "{name} has no obstacles");
        }
    }
}

#[test]
fn defaults_are_not_trivial() {
    // Apart from `empty`, the straight line from start to goal is blocked.
    for name in presets::ALL_NAMES.into_iter().filter(|&n| n != "empty") {
        let s = default_scenario(name).unwrap();
        let w = s.world();
        let (a, b) = (
            munav::geometry::point(s.start),
            munav::geometry::point(s.goal),
        );
        assert!(
            !w.segment_clear(a, b, s.robot.radius),
            "{name}: straight path is free"
        );
    }
}

#[test]
fn blocks_sweep() {
    for n in 1..=8 {
        let s = check("blocks", &[("n", f64::from(n))]);
        assert_eq!(s.obstacles.len(), n as usize);
    }
    for d in [1.0, 2.0, 4.5, 8.0] {
        check("blocks", &[("d", d), ("n", 4.0)]);
    }
    for angle in [-90.0, -60.0, -30.0, 0.0, 15.0, 45.0, 75.0, 90.0] {
        let s = check("blocks", &[("angle", angle), ("d", 5.0)]);
        let rotated = s
            .obstacles
            .iter()
            .all(|o| matches!(o, Obstacle::Polygon { .. }));
        assert_eq!(rotated, angle != 0.0, "angle {angle}");
    }
}

#[test]
fn rooms_sweep() {
    for n in 1..=6 {
        let s = check("rooms", &[("n", f64::from(n))]);
        assert_eq!(s.obstacles.len(), n as usize);
    }
    for d in [2.0, 3.0, 6.0, 10.0] {
        check("rooms", &[("d", d), ("n", 3.0)]);
    }
    for s in 1..=4 {
        let sc = check("rooms", &[("s", f64::from(s)), ("n", 2.0)]);
        assert_eq!(sc.obstacles.len(), 2 * s as usize);
    }
    check("rooms", &[("s", 4.0), ("n", 6.0), ("d", 10.0)]);
}

#[test]
fn spirals_sweep() {
    for n in [1, 2, 4, 6] {
        for inside in 0..=2 {
            check(
                "spirals",
                &[("n", f64::from(n)), ("inside", f64::from(inside))],
            );
        }
    }
    for inside in 0..=2 {
        for angle in [-180.0, -90.0, 45.0, 135.0] {
            check(
                "spirals",
                &[("n", 2.0), ("inside", f64::from(inside)), ("angle", angle)],
            );
        }
    }
}

#[test]
fn s_shaped_sweep() {
    for start_inside in [0.0, 1.0] {
        for goal_inside in [0.0, 1.0] {
            let inside = [("start_inside", start_inside), ("goal_inside", goal_inside)];
            for d in [4.0, 9.0, 12.0] {
                check("s-shaped", &[inside[0], inside[1], ("d", d)]);
            }
            for angle in [-180.0, -45.0, 30.0, 90.0] {
                check("s-shaped", &[inside[0], inside[1], ("angle", angle)]);
            }
        }
    }
}

#[test]
fn office_sweep() {
    for n in 1..=8 {
        for configuration in [0.0, 1.0] {
            check(
                "office",
                &[("n", f64::from(n)), ("configuration", configuration)],
            );
        }
    }
}

#[test]
fn cluttered_sweep() {
    for density in [0.1, 0.3, 0.6, 0.8, 1.0] {
        for goal_inside in [0.0, 1.0] {
            for seed in [1.0, 2.0, 7.0] {
                check(
                    "cluttered",
                    &[
                        ("density", density),
                        ("goal_inside", goal_inside),
                        ("seed", seed),
                    ],
                );
            }
        }
    }
    let full = check("cluttered", &[("density", 1.0)]);
    assert_eq!(full.obstacles.len(), 24);
}

#[test]
fn random_sweep_and_seeding() {
    for base in [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 7.0] {
        for seed in [1.0, 2.0] {
            let s = check("random", &[("base", base), ("seed", seed), ("count", 20.0)]);
            let plain = default_scenario(presets::NAMES[base as usize]).unwrap();
            assert!(s.obstacles.len() > plain.obstacles.len(), "base {base}");
            assert_eq!(s.obstacles[..plain.obstacles.len()], plain.obstacles[..]);
            assert_eq!((s.start, s.goal), (plain.start, plain.goal));
        }
    }
    let a = generate("random", &set(&[("seed", 3.0)])).unwrap();
    let b = generate("random", &set(&[("seed", 3.0)])).unwrap();
    let c = generate("random", &set(&[("seed", 4.0)])).unwrap();
    assert_eq!(a.to_json(), b.to_json());
    assert_ne!(a.obstacles, c.obstacles);
    let none = check("random", &[("count", 0.0)]);
    assert_eq!(
        none.obstacles,
        default_scenario("blocks").unwrap().obstacles
    );
}

#[test]
fn random_refuses_itself_as_base() {
    let e = generate("random", &set(&[("base", 6.0)])).unwrap_err();
    assert!(e.to_string().contains("random.base"), "{e}");
}

#[test]
fn deterministic() {
    for name in presets::ALL_NAMES {
        let a = default_scenario(name).unwrap().to_json();
        let b = default_scenario(name).unwrap().to_json();
        assert_eq!(a, b, "{name}");
        let back = Scenario::from_json(&a).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(back, default_scenario(name).unwrap());
    }
}

#[test]
fn parameters_change_the_scenario() {
    for p in presets() {
        for spec in p.params {
            let other = if spec.default == spec.max {
                spec.min
            } else {
                spec.max
            };
            let a = default_scenario(p.name).unwrap();
            let b = generate(p.name, &set(&[(spec.name, other)])).unwrap();
            assert_ne!(a, b, "{}.{} has no effect", p.name, spec.name);
        }
    }
}

/// A generator call that must fail: name, parameters, text the error names.
type BadCase<'a> = (&'a str, &'a [(&'a str, f64)], &'a str);

#[test]
fn bad_parameters_are_named() {
    let cases: [BadCase; 7] = [
        ("nope", &[], "nope"),
        // A huge value is quoted with an exponent, not 301 digits.
        (
            "empty",
            &[("distance", 1e300)],
            "empty.distance: 1e300 is out of range",
        ),
        ("blocks", &[("size", 1.0)], "size"),
        ("blocks", &[("n", 0.0)], "blocks.n"),
        ("blocks", &[("n", 2.5)], "blocks.n"),
        ("rooms", &[("d", f64::NAN)], "rooms.d"),
        ("spirals", &[("inside", 3.0)], "spirals.inside"),
    ];
    for (name, params, needle) in cases {
        match generate(name, &set(params)) {
            Err(munav::ScenarioError::Preset(msg)) => {
                assert!(msg.contains(needle), "{name} {params:?}: {msg}");
            }
            other => panic!("{name} {params:?}: expected a preset error, got {other:?}"),
        }
    }
}

#[test]
fn connected_detects_a_closed_room() {
    // Close the innermost room's door: the start is shut in.
    let mut s = generate("rooms", &set(&[("n", 1.0)])).unwrap();
    if let Some(Obstacle::Wall { points, .. }) = s.obstacles.first_mut() {
        let first = points[0];
        points.push(first);
    }
    s.validate().unwrap();
    assert!(!connected(&s, CLEARANCE));
}

#[test]
fn maze_sweep_is_valid_and_connected() {
    for method in [0.0, 1.0] {
        for (cols, rows) in [(2.0, 2.0), (4.0, 4.0), (7.0, 3.0), (2.0, 9.0)] {
            for placement in 0..=3 {
                let s = check(
                    "maze",
                    &[
                        ("cols", cols),
                        ("rows", rows),
                        ("placement", f64::from(placement)),
                        ("method", method),
                        ("seed", 7.0 + f64::from(placement)),
                    ],
                );
                assert_ne!(s.start, s.goal, "{cols}×{rows} placement {placement}");
            }
        }
        for (cell, thickness) in [(1.25, 0.05), (1.5, 0.3), (3.0, 1.0), (4.3, 0.7)] {
            for braid in [0.0, 0.3, 1.0] {
                for rooms in [0.0, 4.0] {
                    check(
                        "maze",
                        &[
                            ("cell", cell),
                            ("thickness", thickness),
                            ("braid", braid),
                            ("rooms", rooms),
                            ("method", method),
                        ],
                    );
                }
            }
        }
    }
    // The extremes: the largest maze, the widest cells, braided rooms.
    check(
        "maze",
        &[
            ("cols", 40.0),
            ("rows", 40.0),
            ("cell", 1.25),
            ("thickness", 0.05),
        ],
    );
    check(
        "maze",
        &[("cell", 10.0), ("thickness", 0.2), ("braid", 0.3)],
    );
    check(
        "maze",
        &[
            ("cols", 16.0),
            ("rows", 16.0),
            ("rooms", 6.0),
            ("braid", 0.2),
        ],
    );
}

#[test]
fn maze_seeds_and_methods_differ_and_repeat() {
    let maze = |params: &[(&str, f64)]| generate("maze", &set(params)).unwrap();
    let a = maze(&[("seed", 3.0)]);
    assert_eq!(a, maze(&[("seed", 3.0)]));
    assert_ne!(a.obstacles, maze(&[("seed", 4.0)]).obstacles);
    assert_ne!(
        a.obstacles,
        maze(&[("seed", 3.0), ("method", 1.0)]).obstacles
    );
    // Random placement moves start and goal with the seed.
    let p = |seed| {
        let s = maze(&[
            ("placement", 1.0),
            ("seed", seed),
            ("cols", 9.0),
            ("rows", 9.0),
        ]);
        (s.start, s.goal)
    };
    let first = p(1.0);
    assert!((2..=5).any(|k| p(f64::from(k)) != first));
}

#[test]
fn maze_braid_removes_walls_and_rooms_open_space() {
    let walls = |params: &[(&str, f64)]| -> f64 {
        generate("maze", &set(params))
            .unwrap()
            .obstacles
            .iter()
            .map(|o| match o {
                Obstacle::Wall { points, .. } => {
                    (points[1][0] - points[0][0]).abs() + (points[1][1] - points[0][1]).abs()
                }
                other => panic!("maze walls are 2-point walls, got {other:?}"),
            })
            .sum()
    };
    let cell = 3.0;
    let (cols, rows) = (6.0, 5.0);
    let base = [("cols", cols), ("rows", rows), ("cell", cell)];
    // A perfect maze of n cells has n − 1 openings among its inner walls.
    let inner = (cols - 1.0) * rows + cols * (rows - 1.0);
    let perfect = walls(&base);
    assert!(
        (perfect - cell * (inner - (cols * rows - 1.0))).abs() < 1e-6,
        "{perfect}"
    );
    assert!(walls(&[base[0], base[1], base[2], ("braid", 0.5)]) < perfect);
    assert!(walls(&[base[0], base[1], base[2], ("rooms", 3.0)]) < perfect);
    assert_eq!(walls(&[base[0], base[1], base[2], ("braid", 1.0)]), 0.0);
}

#[test]
fn maze_corridors_are_cell_minus_thickness() {
    for (cell, t) in [(3.0, 0.3), (1.5, 0.3), (5.0, 1.0), (1.25, 0.05)] {
        for method in [0.0, 1.0] {
            let s = check(
                "maze",
                &[("cell", cell), ("thickness", t), ("method", method)],
            );
            let w = s.world();
            let b = s.bounds.unwrap();
            let (cols, rows) = (5, 5);
            assert!((b.max[0] - (cols as f64 * cell - t)).abs() < 1e-6);
            assert!((b.max[1] - (rows as f64 * cell - t)).abs() < 1e-6);
            let half = 0.5 * (cell - t);
            let mut least = f64::INFINITY;
            for j in 0..rows {
                for i in 0..cols {
                    let c = nalgebra::Point2::new(
                        i as f64 * cell + 0.5 * (cell - t),
                        j as f64 * cell + 0.5 * (cell - t),
                    );
                    let clear = w.clearance(c);
                    assert!(clear >= half - 1e-6, "cell ({i}, {j}): {clear} < {half}");
                    least = least.min(clear);
                }
            }
            // Every cell of a perfect maze has a wall or the arena's edge
            // on some side: the corridor is exactly cell − thickness wide.
            assert!((least - half).abs() < 1e-6, "{least} vs {half}");
            // Start and goal at cell centres (opposite corners by default).
            assert!((s.start[0] - half).abs() < 1e-6 && (s.start[1] - half).abs() < 1e-6);
            assert!((b.max[0] - s.goal[0] - half).abs() < 1e-6);
        }
    }
}

/// Every combination of the advertised ranges is a maze: walls too thick
/// for the cell (cell − thickness below 1.2 m; e.g. `cell`'s minimum 1.25
/// with the default thickness 0.3, a slider at its end on the page) are
/// thinned to cell − 1.2 m. They were refused (`maze.thickness: corridors
/// (cell − thickness = 0.95 m) must be at least 1.2 m wide`).
#[test]
fn maze_thins_walls_too_thick_for_the_cell() {
    let spec = |name: &str| {
        presets()
            .iter()
            .find(|p| p.name == "maze")
            .and_then(|p| p.params.iter().find(|s| s.name == name))
            .copied()
            .unwrap()
    };
    let (cell, thickness) = (spec("cell"), spec("thickness"));
    for c in [cell.min, 1.4, 1.7, 2.1] {
        let too_thick = [thickness.default, thickness.max, c - 1.19];
        for t in too_thick.into_iter().filter(|t| c - t < 1.2 - 1e-9) {
            let s = check("maze", &[("cell", c), ("thickness", t)]);
            // Walls as thick as the cell allows: corridors exactly 1.2 m.
            let b = s.bounds.unwrap();
            let thinned = c - 1.2;
            assert!(
                (b.max[0] - (5.0 * c - thinned)).abs() < 1e-9,
                "cell {c} thickness {t}"
            );
            assert!(s.obstacles.iter().all(|o| matches!(o,
                Obstacle::Wall { thickness, .. } if (thickness - thinned).abs() < 1e-12)));
            assert!(thinned >= thickness.min - 1e-9);
        }
    }
    // A thickness that fits is kept, to the bit (the scenarios of before).
    let s = check("maze", &[("cell", 1.25), ("thickness", 0.05)]);
    assert!(s.obstacles.iter().all(|o| matches!(o,
        Obstacle::Wall { thickness, .. } if *thickness == 0.05)));
}
