//! Dynamic worlds: obstacle motion in the format, the world's per-step
//! structure (exact against brute force), contact attribution, pushes,
//! events, live edits and determinism.

#![expect(
    clippy::expect_used,
    clippy::panic,
    clippy::unwrap_used,
    reason = "a test fails by panicking"
)]

mod common;
use common::Constant;

use munav::scenario::{Action, Bounds, Event, Motion, Obstacle, ObstacleEntry, Scenario, Trigger};
use munav::sim::{Simulation, Status};
use munav::world::World;
use munav::{Algorithm, ScenarioError};
use nalgebra::{Point2, Vector2};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn arena() -> Bounds {
    Bounds {
        min: [-10.0, -10.0],
        max: [10.0, 10.0],
    }
}

fn scene(obstacles: Vec<Obstacle>, motions: Vec<Option<Motion>>) -> Scenario {
    Scenario {
        bounds: Some(arena()),
        obstacles,
        motions,
        max_steps: 2000,
        ..Scenario::new([0.0, 0.0], [9.0, 9.0])
    }
}

fn disc(x: f64, y: f64, r: f64) -> Obstacle {
    Obstacle::Circle {
        center: [x, y],
        radius: r,
    }
}

#[test]
fn motion_round_trips_through_json_inside_the_obstacle() {
    let text = r#"{ "version": 1, "start": [0, 0], "goal": [5, 0],
        "bounds": { "min": [-10, -10], "max": [10, 10] },
        "obstacles": [
          { "type": "rect", "min": [2, 2], "max": [3, 3] },
          { "type": "circle", "center": [2, -3], "radius": 0.3,
            "motion": { "type": "waypoints", "points": [[2, -3], [2, 3]], "speed": 0.5 } }
        ],
        "events": [ { "when": { "time": 1.5 }, "do": { "type": "push", "by": [0, 1] } } ] }"#;
    let s = Scenario::from_json(text).expect("valid");
    assert_eq!(s.motions.len(), 2);
    assert_eq!(s.motion(0), None);
    assert!(matches!(s.motion(1), Some(Motion::Waypoints { speed, .. }) if *speed == 0.5));
    assert_eq!(s.events.len(), 1);
    let json = s.to_json();
    let back = Scenario::from_json(&json).expect("its own JSON reads back");
    assert_eq!(back, s);
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(value["obstacles"][1]["motion"]["type"], "waypoints");
    assert!(value["obstacles"][0].get("motion").is_none());
    // A static scenario's JSON has neither key.
    let plain = Scenario::new([0.0, 0.0], [1.0, 0.0]).to_json();
    assert!(
        !plain.contains("motion") && !plain.contains("events"),
        "{plain}"
    );
}

fn refused(text: &str, starts: &str) {
    let e = Scenario::from_json(text).expect_err(text).to_string();
    assert!(e.starts_with(starts), "{e:?} should start with {starts:?}");
    assert!(!e.contains('\n'));
}

fn with_obstacle(obstacle: &str) -> String {
    format!(
        r#"{{ "version": 1, "start": [0, 0], "goal": [5, 0],
        "bounds": {{ "min": [-10, -10], "max": [10, 10] }}, "obstacles": [ {obstacle} ] }}"#
    )
}

#[test]
fn motion_validation_names_the_field() {
    let circle = r#""type": "circle", "center": [3, 3], "radius": 0.5"#;
    for (motion, starts) in [
        (
            r#"{ "type": "linear", "velocity": [1, "x"] }"#,
            "malformed scenario: obstacles[0].motion",
        ),
        (
            r#"{ "type": "spin", "rate": 1 }"#,
            "malformed scenario: obstacles[0].motion",
        ),
        (
            r#"{ "type": "rotate", "center": [0, 0], "rate": 0 }"#,
            "obstacles[0].motion.rate: must be non-zero",
        ),
        (
            r#"{ "type": "waypoints", "points": [[1, 1]], "speed": 1 }"#,
            "obstacles[0].motion.points: needs at least 2 points",
        ),
        (
            r#"{ "type": "waypoints", "points": [[1, 1], [2, 2]], "speed": -1 }"#,
            "obstacles[0].motion.speed: must be > 0",
        ),
        (
            r#"{ "type": "oscillate", "direction": [0, 0], "amplitude": 1, "period": 2 }"#,
            "obstacles[0].motion.direction: must not be the zero vector",
        ),
        (
            r#"{ "type": "oscillate", "direction": [1, 0], "amplitude": 1, "period": 0 }"#,
            "obstacles[0].motion.period: must be in",
        ),
        (
            r#"{ "type": "linear", "velocity": [1e3, 0] }"#,
            "obstacles[0].motion.velocity: speed must be ≤ 100 m/s",
        ),
        (
            r#"{ "type": "linear", "velocity": [1, 0], "within": { "min": [4, 4], "max": [5, 5] } }"#,
            "obstacles[0].motion.within: the obstacle must start inside",
        ),
    ] {
        refused(
            &with_obstacle(&format!(r#"{{ {circle}, "motion": {motion} }}"#)),
            starts,
        );
    }
    // A linear motion needs a box.
    refused(
        &format!(
            r#"{{ "version": 1, "start": [0, 0], "goal": [5, 0], "obstacles": [
            {{ {circle}, "motion": {{ "type": "linear", "velocity": [1, 0] }} }} ] }}"#
        ),
        "obstacles[0].motion.within: a linear motion needs a box",
    );
    // A grid cannot move.
    refused(
        &with_obstacle(
            r#"{ "type": "grid", "origin": [1, 1], "resolution": 1, "width": 1, "height": 1,
                 "cells": "AQ==", "motion": { "type": "rotate", "center": [0, 0], "rate": 1 } }"#,
        ),
        "obstacles[0].motion: a grid obstacle cannot move",
    );
    // Shape errors are unchanged by the motion beside them.
    refused(
        &with_obstacle(
            r#"{ "type": "circle", "center": [3, 3], "radius": -1,
                 "motion": { "type": "rotate", "center": [0, 0], "rate": 1 } }"#,
        ),
        "obstacles[0].radius: must be > 0",
    );
    refused(
        &with_obstacle(r#"{ "type": "circle", "center": [3, 3], "radius": 1, "speed": 2 }"#),
        "malformed scenario: obstacles[0]",
    );
}

#[test]
fn event_validation_names_the_field() {
    let base = |events: &str| {
        format!(
            r#"{{ "version": 1, "start": [0, 0], "goal": [5, 0],
            "bounds": {{ "min": [-10, -10], "max": [10, 10] }},
            "obstacles": [ {{ "type": "rect", "min": [2, 2], "max": [3, 3] }} ],
            "events": [ {events} ] }}"#
        )
    };
    for (event, starts) in [
        (
            r#"{ "when": { "time": -1 }, "do": { "type": "push", "by": [1, 0] } }"#,
            "events[0].when.time: must be ≥ 0 s",
        ),
        (
            r#"{ "when": { "enter": { "min": [1, 1], "max": [0, 0] } }, "do": { "type": "push", "by": [1, 0] } }"#,
            "events[0].when.enter: min must be smaller",
        ),
        (
            r#"{ "when": { "time": 1 }, "do": { "type": "teleport", "to": [2.5, 2.5] } }"#,
            "events[0].do.to: teleport target is inside obstacle 0",
        ),
        (
            r#"{ "when": { "time": 1 }, "do": { "type": "move_goal", "to": [20, 0] } }"#,
            "events[0].do.to: outside the bounds",
        ),
        // Within the robot's radius (0.1 m) of the arena's wall, as the
        // start and goal are checked: the robot was put overlapping it.
        (
            r#"{ "when": { "time": 1 }, "do": { "type": "teleport", "to": [-9.95, 0] } }"#,
            "events[0].do.to: teleport target is closer to the arena walls than the robot radius",
        ),
        (
            r#"{ "when": { "time": 1 }, "do": { "type": "move_goal", "to": [0, 9.9] } }"#,
            "events[0].do.to: moved goal is closer to the arena walls than the robot radius",
        ),
        (
            r#"{ "when": { "time": 1 }, "do": { "type": "remove_obstacle", "index": 1 } }"#,
            "events[0].do.index: no obstacle 1",
        ),
        (
            r#"{ "when": { "time": 1 }, "do": { "type": "add_obstacle", "obstacle": { "type": "circle", "center": [1, 1], "radius": 0 } } }"#,
            "events[0].do.obstacle.radius: must be > 0",
        ),
        (
            r#"{ "when": { "soon": 1 }, "do": { "type": "push", "by": [1, 0] } }"#,
            "malformed scenario: events[0].when",
        ),
    ] {
        refused(&base(event), starts);
    }
    // An added obstacle can be removed by index.
    let ok = base(
        r#"{ "when": { "time": 1 }, "do": { "type": "add_obstacle", "obstacle": { "type": "circle", "center": [-3, 1], "radius": 0.2 } } },
           { "when": { "time": 2 }, "do": { "type": "remove_obstacle", "index": 1 } }"#,
    );
    Scenario::from_json(&ok).expect("index 1 is the added obstacle");
}

/// A world built from the obstacles as they are now, all static: the
/// brute-force reference of a dynamic world's queries.
fn reference(world: &World, bounds: &Bounds) -> (World, Vec<usize>) {
    let mut shapes = Vec::new();
    let mut index = Vec::new();
    for i in 0..world.obstacles().len() {
        if let Some(o) = world.obstacle_now(i) {
            shapes.push(o);
            index.push(i);
        }
    }
    (World::new(&shapes, Some(bounds)), index)
}

#[test]
fn queries_combine_the_grid_and_the_moving_obstacles_exactly() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let bounds = arena();
    for round in 0..12 {
        let mut obstacles = Vec::new();
        let mut motions = Vec::new();
        for k in 0..14 {
            let (x, y) = (rng.random_range(-7.0..7.0), rng.random_range(-7.0..7.0));
            let shape = match k % 4 {
                0 => disc(x, y, rng.random_range(0.2..0.8)),
                1 => Obstacle::Rect {
                    min: [x, y],
                    max: [
                        x + rng.random_range(0.3..1.5),
                        y + rng.random_range(0.3..1.5),
                    ],
                },
                2 => Obstacle::Wall {
                    points: vec![[x, y], [x + 1.0, y + 0.5], [x + 1.5, y - 0.5]],
                    thickness: 0.2,
                },
                _ => Obstacle::Polygon {
                    points: vec![[x, y], [x + 1.0, y], [x + 0.4, y + 0.3], [x + 0.5, y + 1.0]],
                },
            };
            let motion = match (k + round) % 5 {
                0 => Some(Motion::Linear {
                    velocity: [rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0)],
                    within: None,
                }),
                1 => Some(Motion::Rotate {
                    center: [x + 0.3, y - 0.2],
                    rate: rng.random_range(-2.0..2.0),
                }),
                2 => Some(Motion::Oscillate {
                    direction: [1.0, 2.0],
                    amplitude: 1.5,
                    period: 3.0,
                    phase: 0.3,
                }),
                3 => Some(Motion::Waypoints {
                    points: vec![[x, y], [x + 2.0, y], [x + 1.0, y + 2.0]],
                    speed: 1.3,
                }),
                _ => None,
            };
            obstacles.push(shape);
            motions.push(motion);
        }
        let s = scene(obstacles, motions);
        let mut world = s.world();
        assert!(world.is_dynamic());
        for step in 0..6 {
            let t = f64::from(round) * 1.7 + f64::from(step) * 0.37;
            world.set_time(t);
            let (flat, index) = reference(&world, &bounds);
            for _ in 0..150 {
                let p = Point2::new(rng.random_range(-9.5..9.5), rng.random_range(-9.5..9.5));
                for range in [0.5, 1.0, 3.0, f64::INFINITY] {
                    let a = world.closest(p, range);
                    let b = flat.closest(p, range);
                    match (a, b) {
                        (None, None) => {}
                        (Some(a), Some(b)) => {
                            assert!(
                                (a.distance - b.distance).abs() < 1e-9,
                                "{p} {range}: {a:?} {b:?}"
                            );
                            assert!(
                                (a.point - b.point).norm() < 1e-6
                                    || a.distance > 0.0 && (a.point - p).norm() - a.distance < 1e-9
                            );
                        }
                        _ => panic!("{p} {range}: {a:?} vs {b:?}"),
                    }
                }
                let near = world.obstacle_near(p, 0.3);
                let flat_near = flat.obstacle_near(p, 0.3).map(|k| index[k]);
                assert_eq!(near.is_some(), flat_near.is_some(), "{p}");
                assert_eq!(world.contains(p), flat.contains(p), "{p}");
                let q = p + Vector2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
                let ta = world.first_contact(p, q, 0.1);
                let tb = flat.first_contact(p, q, 0.1);
                assert!((ta - tb).abs() < 1e-9, "{p} → {q}: {ta} vs {tb}");
                assert_eq!(
                    world.segment_clear(p, q, 0.1),
                    flat.segment_clear(p, q, 0.1),
                    "{p} → {q}"
                );
            }
        }
    }
}

#[test]
fn a_moving_obstacle_hitting_a_standing_robot_is_the_obstacles_contact() {
    // A disc walking along y = 0 through the robot at (0, 0), 1 m/s.
    let walker = disc(-3.0, 0.0, 0.3);
    let motion = Motion::Waypoints {
        points: vec![[-3.0, 0.0], [6.0, 0.0]],
        speed: 1.0,
    };
    let s = scene(vec![walker], vec![Some(motion)]);
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    let mut pushed = false;
    for _ in 0..200 {
        sim.step();
        let clearance = sim.world().clearance(sim.position());
        assert!(
            clearance >= 0.1 - 1e-6,
            "the robot is never overlapped ({clearance})"
        );
        pushed |= sim.position().x > 1e-3;
    }
    let o = sim.outcome();
    assert_eq!(o.contacts, 0, "the robot did not move");
    assert!(o.obstacle_contacts > 0, "{o:?}");
    assert!(pushed, "the walker pushed the robot ahead of it");
    assert!(o.min_clearance >= -1e-9);
}

#[test]
fn a_fast_thin_obstacle_cannot_pass_through_the_robot() {
    // A 2 cm wall sweeping at 40 m/s: 2 m per step, far more than the robot.
    let wall = Obstacle::Wall {
        points: vec![[-5.0, -1.0], [-5.0, 1.0]],
        thickness: 0.02,
    };
    let motion = Motion::Linear {
        velocity: [40.0, 0.0],
        within: None,
    };
    let s = Scenario {
        dt: 0.05,
        ..scene(vec![wall], vec![Some(motion)])
    };
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    sim.step();
    sim.step();
    sim.step();
    // The wall reached x = 1 and carried the robot ahead of it.
    let x = sim.position().x;
    assert!(x > 1.0, "the robot was carried, not passed: {x}");
    assert!(sim.outcome().obstacle_contacts >= 1);
    let now = sim.world().obstacle_now(0).unwrap();
    if let Obstacle::Wall { points, .. } = now {
        assert!(points[0][0] < x, "the wall is behind the robot");
    }
}

#[test]
fn driving_into_an_obstacle_is_the_robots_contact() {
    let mut s = scene(vec![disc(2.0, 0.0, 0.5)], Vec::new());
    s.goal = [9.0, 0.0];
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.5, 0.0))).unwrap();
    sim.run(200);
    let o = sim.outcome();
    assert!(o.contacts > 0);
    assert_eq!(o.obstacle_contacts, 0);
}

#[test]
fn a_robot_pinned_by_a_moving_obstacle_makes_no_contact_of_its_own() {
    // The robot presses forward against a wall at x = 0.5 (its own
    // contacts, one a step); a disc walking along y = 0 pins it there and
    // overlaps it. From then on its forward moves are still clipped, but
    // the obstacle put it there: obstacle-caused contacts, not its own
    // (until the walker has passed over it).
    let wall = Obstacle::Rect {
        min: [0.5, -2.0],
        max: [0.7, 2.0],
    };
    let walker = disc(-3.0, 0.0, 0.3);
    let motion = Motion::Waypoints {
        points: vec![[-3.0, 0.0], [3.0, 0.0]],
        speed: 1.0,
    };
    let s = Scenario {
        start: [0.39, 0.0],
        goal: [9.0, 0.0],
        ..scene(vec![wall, walker], vec![None, Some(motion)])
    };
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.5, 0.0))).unwrap();
    let (mut clear_steps, mut pinned_steps) = (0, 0);
    for _ in 0..120 {
        let overlapped = sim.world().clearance(sim.position()) - 0.1 < -1e-9;
        if pinned_steps > 0 && !overlapped {
            // The walker has passed over the robot.
            break;
        }
        let before = sim.outcome();
        sim.step();
        let after = sim.outcome();
        if overlapped {
            pinned_steps += 1;
            assert_eq!(after.contacts, before.contacts, "pinned: {after:?}");
            assert_eq!(
                after.obstacle_contacts,
                before.obstacle_contacts + 1,
                "{after:?}"
            );
        } else if after.obstacle_contacts == before.obstacle_contacts {
            clear_steps += 1;
            assert_eq!(after.contacts, before.contacts + 1, "pressing: {after:?}");
        }
    }
    assert!(
        clear_steps >= 20 && pinned_steps >= 5,
        "{clear_steps} {pinned_steps}"
    );
}

#[test]
fn a_rotating_bar_sweeps_the_robot_around() {
    // A 3 m bar turning about the origin; the robot stands at (1, 0.5).
    let bar = Obstacle::Rect {
        min: [-1.5, -0.05],
        max: [1.5, 0.05],
    };
    let motion = Motion::Rotate {
        center: [0.0, 0.0],
        rate: 1.0,
    };
    let s = Scenario {
        start: [1.0, -0.5],
        ..scene(vec![bar], vec![Some(motion)])
    };
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    for _ in 0..120 {
        sim.step();
        let c = sim.world().clearance(sim.position());
        assert!(c >= 0.1 - 1e-6, "clearance {c} at {}", sim.position());
    }
    assert!(sim.outcome().obstacle_contacts > 0);
    // Pushed round: the bar at 6 rad turned it well away from the start.
    assert!((sim.position() - Point2::new(1.0, -0.5)).norm() > 0.5);
}

#[test]
fn time_events_fire_once_at_their_step() {
    let mut s = scene(vec![disc(5.0, 5.0, 0.5)], Vec::new());
    s.events = vec![
        Event {
            when: Trigger::Time(0.1),
            action: Action::Teleport { to: [-3.0, 0.0] },
        },
        Event {
            when: Trigger::Time(0.26),
            action: Action::Push { by: [0.0, 1.0] },
        },
        Event {
            when: Trigger::Time(0.3),
            action: Action::MoveGoal { to: [-8.0, -8.0] },
        },
        Event {
            when: Trigger::Time(0.3),
            action: Action::RemoveObstacle { index: 0 },
        },
    ];
    assert_eq!(s.events[0].when.step(s.dt), Some(2));
    assert_eq!(s.events[1].when.step(s.dt), Some(6));
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    sim.step();
    assert_eq!(sim.position(), Point2::new(0.0, 0.0));
    sim.step();
    assert_eq!(
        sim.position(),
        Point2::new(-3.0, 0.0),
        "teleported at the end of step 2"
    );
    for _ in 0..3 {
        sim.step();
        assert_eq!(sim.position(), Point2::new(-3.0, 0.0));
    }
    assert!(sim.world().is_present(0));
    sim.step();
    assert_eq!(sim.outcome().steps, 6);
    assert_eq!(
        sim.position(),
        Point2::new(-3.0, 1.0),
        "pushed at step 6, once"
    );
    assert_eq!(sim.goal(), Point2::new(-8.0, -8.0));
    assert!(!sim.world().is_present(0));
    assert_eq!(sim.world().obstacle_now(0), None);
    for _ in 0..20 {
        sim.step();
    }
    assert_eq!(
        sim.position(),
        Point2::new(-3.0, 1.0),
        "nothing fires twice"
    );
    // Reset undoes the events.
    sim.reset();
    assert!(sim.world().is_present(0));
    assert_eq!(sim.goal(), Point2::new(9.0, 9.0));
}

#[test]
fn region_events_fire_when_the_robot_enters() {
    let mut s = scene(Vec::new(), Vec::new());
    s.goal = [9.0, 0.0];
    s.events = vec![
        Event {
            when: Trigger::Enter(Bounds {
                min: [2.99, -1.0],
                max: [4.0, 1.0],
            }),
            action: Action::AddObstacle {
                obstacle: ObstacleEntry {
                    shape: Obstacle::Rect {
                        min: [1.0, -2.0],
                        max: [1.2, 2.0],
                    },
                    motion: None,
                },
            },
        },
        Event {
            when: Trigger::Enter(Bounds {
                min: [2.99, -1.0],
                max: [4.0, 1.0],
            }),
            action: Action::Push { by: [-1.5, 0.0] },
        },
    ];
    s.validate().unwrap();
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.5, 0.0))).unwrap();
    // The added obstacle is index 0: the scenario has none.
    assert!(!sim.world().is_present(0));
    let mut entered_at = None;
    for _ in 0..200 {
        sim.step();

        if entered_at.is_none() && sim.world().is_present(0) {
            entered_at = Some(sim.outcome().steps);
            // The door closed behind it; the push threw it back towards it.
            assert!(
                (sim.position().x - (3.0 - 1.5)).abs() < 1e-9,
                "{}",
                sim.position()
            );
        }
    }
    // 0.025 m per step: x = 3.0 (to rounding) at step 120.
    assert_eq!(entered_at, Some(120));
    // Driving on, it came back into the box: the push did not fire again.
    assert!(sim.position().x > 3.0);
}

#[test]
fn a_door_that_appears_on_the_robot_is_the_obstacles_contact() {
    let mut s = scene(Vec::new(), Vec::new());
    s.events = vec![Event {
        when: Trigger::Time(0.5),
        action: Action::AddObstacle {
            obstacle: ObstacleEntry {
                shape: disc(0.0, 0.0, 0.5),
                motion: None,
            },
        },
    }];
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    sim.run(20);
    assert_eq!(sim.outcome().obstacle_contacts, 1);
}

/// A bug following a wall that an event removes (a door opening) carries
/// on: it held the wall's last point seen as a dropped reading, waited for
/// a reading that never came, and stood still until the budget ran out
/// (Bug1, Bug2, DistBug and the wall followers). Now a held point is
/// forgotten after `munav::BLIND_TIME` of missing readings. Bug1 is then
/// left circling the arena for the hit point it cannot return to (a
/// static-world algorithm), but it moves.
#[test]
fn a_bug_following_a_removed_wall_does_not_wait_for_ever() {
    let s = Scenario::from_json(
        r#"{"version": 1, "start": [1, 5], "goal": [19, 5], "max_steps": 4000,
            "bounds": {"min": [0, 0], "max": [20, 10]},
            "obstacles": [{"type": "rect", "min": [8, 2], "max": [10, 8]}],
            "events": [{"when": {"time": 25}, "do": {"type": "remove_obstacle", "index": 0}}]}"#,
    )
    .unwrap();
    for algorithm in [
        Algorithm::Bug2Left,
        Algorithm::Bug2Right,
        Algorithm::DistBug,
        Algorithm::WallLeft,
        Algorithm::WallRight,
        Algorithm::Bug1,
    ] {
        let mut sim = Simulation::new(&s, algorithm).unwrap();
        // Following the wall when it goes (step 500).
        sim.run(500);
        assert_eq!(sim.status(), Status::Running, "{algorithm:?}");
        let at = sim.position();
        // Beside the wall (by its follow distance) as it goes.
        let gap = Vector2::new(
            (8.0 - at.x).max(at.x - 10.0).max(0.0),
            (2.0 - at.y).max(at.y - 8.0).max(0.0),
        );
        assert!(gap.norm() < 0.5, "{algorithm:?} at {at}");
        let outcome = sim.run(4000);
        assert!(
            (sim.position() - at).norm() > 1.0,
            "{algorithm:?} stood at {at}"
        );
        if algorithm != Algorithm::Bug1 {
            assert_eq!(outcome.status, Status::Reached, "{algorithm:?}");
        }
    }
}

fn hash(sim: &mut Simulation) -> (u64, Status) {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    while sim.status() == Status::Running {
        sim.step();
        for v in [sim.position().x, sim.position().y, sim.heading()] {
            h = (h ^ v.to_bits()).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    (h, sim.status())
}

#[test]
fn the_same_dynamic_scenario_gives_the_same_run() {
    for name in ["corridor-walkers", "revolving-door", "kidnap"] {
        let s = munav::scenario::presets::generate(name, &[]).unwrap();
        for algorithm in [Algorithm::MuNav, Algorithm::Bug2Left] {
            let mut a = Simulation::new(&s, algorithm).unwrap();
            let mut b = Simulation::new(&s, algorithm).unwrap();
            let ra = hash(&mut a);
            assert_eq!(ra, hash(&mut b), "{name} {algorithm:?}");
            a.reset();
            assert_eq!(ra, hash(&mut a), "{name} {algorithm:?} after reset");
        }
    }
}

#[test]
fn live_edits_change_the_world_without_a_reset() {
    let s = scene(vec![disc(3.0, 0.0, 0.5), disc(-4.0, 4.0, 0.5)], Vec::new());
    let mut sim = Simulation::new(&s, Algorithm::MuNav).unwrap();
    sim.run(10);
    let at = sim.outcome().steps;
    // Drag the static disc 0 by (0, 2): now it is there, the run goes on.
    sim.move_obstacle(0, [0.0, 2.0]).unwrap();
    assert_eq!(sim.outcome().steps, at);
    assert_eq!(sim.world().obstacle_now(0), Some(disc(3.0, 2.0, 0.5)));
    assert!(sim.world().contains(Point2::new(3.0, 2.2)));
    assert!(!sim.world().contains(Point2::new(3.0, 0.2)));
    assert_eq!(sim.scenario().obstacles[0], disc(3.0, 2.0, 0.5));
    // Give disc 1 a motion; it is placed by it at the current time.
    let entry = ObstacleEntry {
        shape: disc(-4.0, 4.0, 0.5),
        motion: Some(Motion::Oscillate {
            direction: [1.0, 0.0],
            amplitude: 1.0,
            period: 4.0,
            phase: std::f64::consts::FRAC_PI_2,
        }),
    };
    sim.set_obstacle(1, entry).unwrap();
    let Some(Obstacle::Circle { center, .. }) = sim.world().obstacle_now(1) else {
        panic!("a circle");
    };
    let t = sim.time();
    let expected =
        -4.0 + munav::math::sin(std::f64::consts::TAU * t / 4.0 + std::f64::consts::FRAC_PI_2);
    assert!((center[0] - expected).abs() < 1e-12);
    assert!(sim.motion_path(1).is_some_and(|p| p.len() >= 8));
    assert_eq!(sim.motion_path(0), None);
    // Bad edits are refused by field, and change nothing.
    let bad = ObstacleEntry {
        shape: disc(1.0, 1.0, -1.0),
        motion: None,
    };
    let e = sim.set_obstacle(0, bad).unwrap_err();
    assert!(e.to_string().starts_with("obstacles[0].radius"), "{e}");
    assert!(matches!(
        sim.set_obstacle(
            7,
            ObstacleEntry {
                shape: disc(1.0, 1.0, 1.0),
                motion: None
            }
        ),
        Err(ScenarioError::InvalidParameter { .. })
    ));
    assert!(sim.push_robot([f64::NAN, 0.0]).is_err());
    assert_eq!(sim.world().obstacle_now(0), Some(disc(3.0, 2.0, 0.5)));
    // A push during the run, stopped by an obstacle on the way.
    let before = sim.position();
    sim.push_robot([0.0, -30.0]).unwrap();
    assert!(
        (sim.position().y - (-10.0 + 0.1)).abs() < 1e-5,
        "stopped at the arena wall"
    );
    // Straight into the wall: nothing left to slide along it.
    assert!((sim.position().x - before.x).abs() < 1e-9);
    // The run goes on to the goal.
    assert_eq!(sim.run(20_000).status, Status::Reached);
    assert_eq!(sim.outcome().contacts, 0);
}

/// Replay: `obstacles_at(k)` and `goal_at(k)` give the world exactly as
/// the run saw it after step `k` (what `obstacles_now` and `goal` said
/// then), through moving obstacles, events that add and remove obstacles
/// and move the goal, and live drags and replacements made mid-run.
#[test]
fn past_steps_give_the_obstacles_where_they_were() {
    let bar = Obstacle::Rect {
        min: [-1.0, 3.0],
        max: [1.0, 3.2],
    };
    let mut s = scene(
        vec![
            disc(0.0, 5.0, 0.5),
            bar,
            disc(-5.0, -5.0, 0.4),
            disc(6.0, -6.0, 0.3),
        ],
        vec![
            Some(Motion::Linear {
                velocity: [1.5, 0.7],
                within: None,
            }),
            Some(Motion::Rotate {
                center: [0.0, 3.1],
                rate: 0.8,
            }),
            None,
            Some(Motion::Waypoints {
                points: vec![[6.0, -6.0], [8.0, -6.0], [8.0, -4.0]],
                speed: 0.9,
            }),
        ],
    );
    s.events = vec![
        Event {
            when: Trigger::Time(0.5),
            action: Action::AddObstacle {
                obstacle: ObstacleEntry {
                    shape: disc(-7.0, 7.0, 0.5),
                    motion: Some(Motion::Oscillate {
                        direction: [1.0, 1.0],
                        amplitude: 0.6,
                        period: 2.0,
                        phase: 0.3,
                    }),
                },
            },
        },
        Event {
            when: Trigger::Time(1.2),
            action: Action::RemoveObstacle { index: 2 },
        },
        Event {
            when: Trigger::Time(1.5),
            action: Action::MoveGoal { to: [8.0, 8.5] },
        },
        Event {
            when: Trigger::Time(2.0),
            action: Action::RemoveObstacle { index: 4 },
        },
    ];
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.05, 0.0))).unwrap();
    let mut seen = vec![(sim.obstacles_now(), sim.goal())];
    for k in 1..=80u64 {
        // Live edits between steps, as the page makes them while the run plays.
        match k {
            10 => sim.move_obstacle(0, [0.5, -0.3]).unwrap(),
            20 => sim.move_obstacle(2, [1.0, 1.0]).unwrap(),
            25 => sim.move_obstacle(2, [0.25, 0.0]).unwrap(),
            30 => sim
                .set_obstacle(
                    3,
                    ObstacleEntry {
                        shape: disc(5.0, -7.0, 0.6),
                        motion: Some(Motion::Oscillate {
                            direction: [0.0, 1.0],
                            amplitude: 1.0,
                            period: 3.0,
                            phase: 0.0,
                        }),
                    },
                )
                .unwrap(),
            45 => sim.move_obstacle(1, [-0.5, 0.0]).unwrap(),
            _ => {}
        }
        assert_eq!(sim.step(), Status::Running);
        seen.push((sim.obstacles_now(), sim.goal()));
    }
    assert_eq!(sim.obstacles_now().len(), 5);
    for (k, (obstacles, goal)) in seen.iter().enumerate() {
        let k = k as u64;
        assert_eq!(&sim.obstacles_at(k), obstacles, "obstacles at step {k}");
        assert_eq!(sim.goal_at(k), *goal, "goal at step {k}");
        assert_eq!(sim.obstacle_at(1, k), obstacles[1]);
    }
    // The added obstacle: absent before its event (step 10), gone after step 40.
    assert!(seen[9].0[4].is_none() && seen[10].0[4].is_some() && seen[40].0[4].is_none());
    assert!(seen[23].0[2].is_some() && seen[24].0[2].is_none());
    // The future is not known: a later step gives the world now; past the end, nothing.
    assert_eq!(sim.obstacles_at(10_000), sim.obstacles_now());
    assert_eq!(sim.obstacle_at(5, 3), None);
    // A reset starts a new run from the edited scenario: nothing to undo.
    sim.reset();
    assert_eq!(sim.obstacles_at(0), sim.obstacles_now());
    assert_eq!(sim.obstacle_at(0, 0), sim.world().obstacle_now(0));
}

#[test]
fn dragging_a_bouncing_obstacle_moves_it_where_it_is_now() {
    let s = scene(
        vec![disc(0.0, 5.0, 0.5)],
        vec![Some(Motion::Linear {
            velocity: [3.0, 0.0],
            within: None,
        })],
    );
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    // 120 steps = 6 s: 18 m, on the way back from the wall at x = 9.5.
    sim.run(120);
    let now = |sim: &Simulation| match sim.world().obstacle_now(0) {
        Some(Obstacle::Circle { center, .. }) => center,
        other => panic!("{other:?}"),
    };
    let before = now(&sim);
    sim.move_obstacle(0, [0.5, -1.0]).unwrap();
    let after = now(&sim);
    assert!(
        (after[0] - before[0] - 0.5).abs() < 1e-9,
        "{before:?} → {after:?}"
    );
    assert!((after[1] - before[1] + 1.0).abs() < 1e-9);
}

#[test]
fn static_scenarios_are_untouched_by_the_dynamic_machinery() {
    let s = munav::scenario::presets::generate("office", &[]).unwrap();
    assert!(!s.is_dynamic());
    let world = s.world();
    assert!(!world.is_dynamic());
    let mut sim = Simulation::new(&s, Algorithm::MuNav).unwrap();
    let o = sim.run(3000);
    assert_eq!(o.obstacle_contacts, 0);
}

#[test]
fn munav_reaches_on_every_dynamic_preset_without_driving_into_anything() {
    for name in munav::scenario::presets::DYNAMIC_NAMES {
        let s = munav::scenario::presets::generate(name, &[]).unwrap();
        let mut sim = Simulation::new(&s, Algorithm::MuNav).unwrap();
        sim.set_recording(false);
        let o = sim.run(s.max_steps);
        assert_eq!(o.status, Status::Reached, "{name}: {o:?}");
        assert_eq!(o.contacts, 0, "{name}: robot-caused contacts");
    }
}

/// A ring of `n` vertices, radius `r` (m), centred at (`x`, `y`).
fn ring(x: f64, y: f64, r: f64, n: usize) -> Obstacle {
    Obstacle::Polygon {
        points: (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                [x + r * munav::math::cos(a), y + r * munav::math::sin(a)]
            })
            .collect(),
    }
}

/// Replay under many live edits, several at one step and none at others,
/// drags and replacements of every obstacle kind (a grid, moving
/// obstacles), at step 0 and after the run's last step:
/// `obstacles_at(k)` is what `obstacles_now()` said after step `k`, and a
/// later step gives the world as it is now.
#[test]
fn replay_stays_exact_under_many_edits_at_one_step() {
    let mut cells = munav::world::occupancy::Occupancy::new(6, 4).unwrap();
    for (c, r) in [(0, 0), (1, 0), (2, 1), (5, 3), (4, 2)] {
        cells.set(c, r, true);
    }
    let obstacles = vec![
        ring(-5.0, 5.0, 1.0, 300),
        Obstacle::Wall {
            points: vec![[2.0, -6.0], [4.0, -5.0], [5.0, -7.0]],
            thickness: 0.2,
        },
        Obstacle::Rect {
            min: [-7.0, -3.0],
            max: [-6.0, -2.0],
        },
        disc(6.0, 6.0, 0.4),
        Obstacle::grid([-8.0, -9.0], 0.25, &cells),
        disc(0.0, 7.0, 0.3),
    ];
    let motions = vec![
        None,
        Some(Motion::Rotate {
            center: [3.0, -6.0],
            rate: 0.4,
        }),
        None,
        Some(Motion::Waypoints {
            points: vec![[6.0, 6.0], [8.0, 6.0], [8.0, 8.0]],
            speed: 0.7,
        }),
        None,
        Some(Motion::Linear {
            velocity: [1.1, 0.3],
            within: None,
        }),
    ];
    let mut s = scene(obstacles.clone(), motions.clone());
    s.max_steps = 300;
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.02, 0.0))).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut seen = Vec::new();
    let mut edits = 0;
    loop {
        seen.push(sim.obstacles_now());
        // 0 to 5 edits after this step's sample (a burst of 40 at a few steps).
        let burst = if rng.random_bool(0.03) {
            40
        } else {
            rng.random_range(0..6)
        };
        for _ in 0..burst {
            let i = rng.random_range(0..obstacles.len());
            let by = [rng.random_range(-0.05..0.05), rng.random_range(-0.05..0.05)];
            if rng.random_bool(0.8) {
                sim.move_obstacle(i, by).unwrap();
            } else {
                // Back to its first shape, with or without its motion.
                let motion = if rng.random_bool(0.5) {
                    motions[i].clone()
                } else {
                    None
                };
                let entry = ObstacleEntry {
                    shape: munav::world::motion::translated(&obstacles[i], by),
                    motion,
                };
                sim.set_obstacle(i, entry).unwrap();
            }
            edits += 1;
        }
        if sim.status() != Status::Running {
            break;
        }
        sim.step();
    }
    assert_eq!(sim.outcome().steps, 300);
    assert!(edits > 900, "{edits} edits");
    for (k, obstacles) in seen.iter().enumerate() {
        assert_eq!(&sim.obstacles_at(k as u64), obstacles, "step {k}");
    }
    // Edits made after the last step's sample show only later, and a later
    // step gives the world now.
    assert_eq!(sim.obstacles_at(301), sim.obstacles_now());
    assert_eq!(sim.obstacles_at(u64::MAX), sim.obstacles_now());
}

/// A long drag of a large polygon, one shift per step (logged as shifts,
/// and now and then as the replacement they amount to): replay gives the
/// polygon where it was at every step.
#[test]
fn a_long_drag_of_a_large_polygon_replays_exactly() {
    let mut s = scene(vec![ring(-5.0, 5.0, 1.0, 1990)], Vec::new());
    s.max_steps = 150;
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.02, 0.0))).unwrap();
    let mut seen = vec![sim.obstacles_now()];
    for k in 0..150 {
        let a = f64::from(k) * 0.1;
        sim.move_obstacle(0, [0.01 * munav::math::cos(a), 0.013 * munav::math::sin(a)])
            .unwrap();
        sim.step();
        seen.push(sim.obstacles_now());
    }
    for (k, obstacles) in seen.iter().enumerate() {
        assert_eq!(&sim.obstacles_at(k as u64), obstacles, "step {k}");
    }
}

/// An edit of an obstacle an event added (listed by `obstacles_now`) is
/// refused saying so; one past every obstacle, as not there.
#[test]
fn editing_an_obstacle_an_event_added_is_refused_saying_so() {
    let mut s = scene(vec![disc(3.0, 3.0, 0.5)], Vec::new());
    s.events = vec![Event {
        when: Trigger::Time(0.1),
        action: Action::AddObstacle {
            obstacle: ObstacleEntry {
                shape: disc(-3.0, 3.0, 0.5),
                motion: None,
            },
        },
    }];
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros())).unwrap();
    sim.run(5);
    assert!(sim.obstacles_now()[1].is_some());
    let entry = ObstacleEntry {
        shape: disc(-3.0, 2.0, 0.5),
        motion: None,
    };
    let set = sim.set_obstacle(1, entry.clone()).unwrap_err().to_string();
    let drag = sim.move_obstacle(1, [0.5, 0.0]).unwrap_err().to_string();
    for e in [set, drag] {
        assert_eq!(
            e,
            "index: obstacle 1 is added by an event and cannot be edited (only the scenario's own 1 can)"
        );
    }
    let past = sim.set_obstacle(2, entry).unwrap_err().to_string();
    assert_eq!(past, "index: no obstacle 2 in the scenario (it has 1)");
    assert_eq!(sim.obstacles_now()[1], Some(disc(-3.0, 3.0, 0.5)));
}
