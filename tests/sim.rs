//! The simulation loop: determinism, noise, collision clipping, goal
//! detection, the turn-rate limit, the recorder's memory bound and the
//! scenario setters.

mod common;
use common::Constant;

use munav::control::{Controller, Decision, Localized};
use munav::scenario::{Bounds, Obstacle, Scenario};
use munav::sensor::Percept;
use munav::sim::{RECORDER_CAPACITY, Simulation, Status, wrap_angle};
use munav::{Algorithm, ScenarioError};
use nalgebra::Vector2;
use rand_chacha::ChaCha8Rng;

type TestResult = Result<(), Box<dyn std::error::Error>>;

fn scene(start: [f64; 2], goal: [f64; 2], obstacles: Vec<Obstacle>) -> Scenario {
    Scenario {
        bounds: Some(Bounds {
            min: [-5.0, -5.0],
            max: [15.0, 5.0],
        }),
        obstacles,
        seed: 7,
        max_steps: 20_000,
        ..Scenario::new(start, goal)
    }
}

fn block_scene() -> Scenario {
    scene(
        [0.0, 0.0],
        [10.0, 0.0],
        vec![
            Obstacle::Rect {
                min: [3.0, -1.0],
                max: [4.0, 1.5],
            },
            Obstacle::Circle {
                center: [7.0, 0.3],
                radius: 0.8,
            },
        ],
    )
}

fn noisy(mut s: Scenario, seed: u64) -> Scenario {
    s.sensor.bearing_noise = 0.1;
    s.sensor.range_noise = 0.02;
    s.sensor.dropout = 0.1;
    s.seed = seed;
    s
}

/// Drives towards a fixed world direction (rad), using the true heading.
#[derive(Clone, Debug)]
struct WorldDirection(f64);

impl Controller for WorldDirection {
    type Input = Localized;
    fn name(&self) -> &'static str {
        "world-direction"
    }
    fn channels(&self) -> &'static [&'static str] {
        &[]
    }
    fn step(&mut self, input: &Localized, _rng: &mut ChaCha8Rng) -> Decision {
        let a = self.0 - input.truth.heading;
        Decision::Move(Vector2::new(munav::math::cos(a), munav::math::sin(a)) * 10.0)
    }
    fn telemetry(&self, _out: &mut [f64]) {}
}

/// Gives up after a number of steps.
#[derive(Clone, Debug)]
struct GiveUp(u32);

impl Controller for GiveUp {
    type Input = Percept;
    fn name(&self) -> &'static str {
        "give-up"
    }
    fn channels(&self) -> &'static [&'static str] {
        &[]
    }
    fn step(&mut self, input: &Percept, _rng: &mut ChaCha8Rng) -> Decision {
        if self.0 == 0 {
            return Decision::Unreachable;
        }
        self.0 -= 1;
        Decision::Move(input.goal_bearing * 0.1)
    }
    fn telemetry(&self, _out: &mut [f64]) {}
}

#[test]
fn same_seed_gives_the_same_trajectory() -> TestResult {
    for algorithm in [Algorithm::Bug2Left, Algorithm::Apf, Algorithm::MuNav] {
        let s = noisy(block_scene(), 3);
        let mut a = Simulation::new(&s, algorithm)?;
        let mut b = Simulation::new(&s, algorithm)?;
        let oa = a.run(5_000);
        let ob = b.run(5_000);
        assert_eq!(oa, ob);
        assert!(oa.steps > 100);
        assert_eq!(a.recorder().trajectory(), b.recorder().trajectory());
        // A reset replays the run exactly.
        a.reset();
        assert_eq!(a.recorder().len(), 1);
        assert_eq!(a.run(5_000), oa);
        assert_eq!(a.recorder().trajectory(), b.recorder().trajectory());
    }
    Ok(())
}

#[test]
fn noise_depends_on_the_seed_and_its_absence_does_not() -> TestResult {
    let run = |s: &Scenario| -> Result<Vec<f64>, ScenarioError> {
        let mut sim = Simulation::new(s, Algorithm::Bug2Right)?;
        sim.run(2_000);
        Ok(sim.recorder().trajectory().to_vec())
    };
    assert_ne!(
        run(&noisy(block_scene(), 1))?,
        run(&noisy(block_scene(), 2))?
    );
    let mut quiet = block_scene();
    quiet.seed = 1;
    let first = run(&quiet)?;
    quiet.seed = 2;
    assert_eq!(first, run(&quiet)?);
    assert_ne!(first, run(&noisy(block_scene(), 1))?);
    Ok(())
}

#[test]
fn a_robot_driven_into_a_wall_is_stopped_and_counts_contacts() -> TestResult {
    let wall = Obstacle::Rect {
        min: [2.0, -3.0],
        max: [3.0, 3.0],
    };
    // Head-on: nothing of the move runs along the wall, so the robot stays
    // where it first touched, one contact per step.
    let s = scene([0.0, 0.0], [10.0, 0.0], vec![wall.clone()]);
    let mut sim = Simulation::with_controller(&s, WorldDirection(0.0))?;
    let o = sim.run(400);
    assert_eq!(o.status, Status::Running);
    assert!(o.contacts > 300, "{o:?}");
    assert!(o.min_clearance >= 0.0, "{o:?}");
    assert!((sim.position().x - 1.9).abs() < 1e-3, "{}", sim.position());
    assert!(sim.position().y.abs() < 1e-9, "{}", sim.position());
    assert!(sim.world().clearance(sim.position()) >= s.robot.radius);
    Ok(())
}

#[test]
fn a_robot_driven_into_a_wall_at_a_slant_slides_along_it() -> TestResult {
    let wall = Obstacle::Rect {
        min: [2.0, -3.0],
        max: [3.0, 3.0],
    };
    for angle in [0.3_f64, -0.7] {
        let s = scene([0.0, 0.0], [10.0, 0.0], vec![wall.clone()]);
        let mut sim = Simulation::with_controller(&s, WorldDirection(angle))?;
        let step = s.robot.speed * s.dt;
        let mut contacts = 0;
        let mut passed = false;
        for _ in 0..2_000 {
            let y = sim.position().y;
            sim.step();
            let o = sim.outcome();
            let p = sim.position();
            assert!(sim.world().clearance(p) >= s.robot.radius, "{p}");
            if o.contacts > contacts {
                contacts = o.contacts;
                // Against the wall's face, the slide moves the robot along
                // it by the move's tangential part (less the bit spent
                // reaching the wall on the first contact).
                if p.y.abs() < 3.0 {
                    assert!(p.x <= 2.0 - s.robot.radius + 1e-9, "{p}");
                    let dy = (p.y - y) * angle.signum();
                    assert!(
                        dy > 0.0 && dy <= step * munav::math::sin(angle).abs() + 1e-9,
                        "{dy}"
                    );
                }
            }
            if p.x > 3.0 {
                passed = true;
                break;
            }
        }
        assert!(contacts > 0, "angle {angle}");
        assert!(passed, "angle {angle}: {}", sim.position());
        assert!(sim.outcome().min_clearance >= 0.0);
    }
    Ok(())
}

#[test]
fn a_robot_pressed_into_a_concave_corner_slides_out() -> TestResult {
    // Two walls meeting at a right angle; the robot starts touching both,
    // the right one nearer (6e-7 m against 7e-7 m off), and is driven
    // diagonally into the lower one at 45°: it must slide along the lower
    // wall (the one it ran into), not along the right one (the one nearest
    // its centre), which would send it straight into the lower wall.
    let right = Obstacle::Rect {
        min: [2.0, -3.0],
        max: [3.0, 3.0],
    };
    let below = Obstacle::Rect {
        min: [-3.0, -3.0],
        max: [2.0, -1.0],
    };
    let r = Scenario::new([0.0, 0.0], [0.0, 0.0]).robot.radius;
    let start = [2.0 - r - 6e-7, -1.0 + r + 7e-7];
    let s = scene(start, [-4.0, 4.0], vec![right, below]);
    let mut sim = Simulation::with_controller(&s, WorldDirection(-0.75 * std::f64::consts::PI))?;
    let o = sim.run(40);
    assert!(o.contacts > 0, "{o:?}");
    assert!(sim.position().x < start[0] - 0.5, "{}", sim.position());
    assert!(sim.world().clearance(sim.position()) >= s.robot.radius);
    Ok(())
}

#[test]
fn no_algorithm_ever_penetrates_an_obstacle() -> TestResult {
    for algorithm in Algorithm::ALL {
        let s = noisy(block_scene(), 11);
        let mut sim = Simulation::new(&s, algorithm)?;
        let o = sim.run(20_000);
        assert!(o.min_clearance >= 0.0, "{algorithm:?}: {o:?}");
        let t = sim.recorder().trajectory();
        for xy in t.chunks_exact(2) {
            let p = nalgebra::Point2::new(xy[0], xy[1]);
            assert!(sim.world().clearance(p) >= s.robot.radius - 1e-9);
        }
    }
    Ok(())
}

#[test]
fn the_goal_counts_as_reached_when_a_fast_step_passes_it() -> TestResult {
    let mut s = scene([0.0, 0.05], [5.0, 0.0], vec![]);
    s.robot.speed = 10.0;
    s.goal_tolerance = 0.06;
    // 0.5 m per step along y = 0.05: no step ends within 0.06 m of the goal.
    let mut sim = Simulation::with_controller(&s, WorldDirection(0.0))?;
    let o = sim.run(100);
    assert_eq!(o.status, Status::Reached, "{o:?}");
    assert!((sim.position() - nalgebra::Point2::new(5.0, 0.0)).norm() <= 0.06);
    assert!((o.path_length - 5.0).abs() < 1e-9, "{o:?}");
    assert_eq!(o.steps, 10);
    assert!((o.time - 0.5).abs() < 1e-12);
    Ok(())
}

#[test]
fn timeout_and_unreachable_end_the_run() -> TestResult {
    let mut s = scene([0.0, 0.0], [10.0, 0.0], vec![]);
    s.max_steps = 30;
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::zeros()))?;
    assert_eq!(sim.run(1_000).status, Status::Timeout);
    assert_eq!(sim.outcome().steps, 30);
    assert_eq!(sim.step(), Status::Timeout);
    assert_eq!(sim.outcome().steps, 30);

    let s = scene([0.0, 0.0], [10.0, 0.0], vec![]);
    let mut sim = Simulation::with_controller(&s, GiveUp(5))?;
    let o = sim.run(1_000);
    assert_eq!(o.status, Status::Unreachable);
    assert_eq!(o.steps, 5);
    assert!(!o.reached);
    // reset starts a fresh copy of the controller.
    sim.reset();
    assert_eq!(sim.status(), Status::Running);
    assert_eq!(sim.run(1_000).steps, 5);
    Ok(())
}

#[test]
fn the_turn_rate_limit_is_respected() -> TestResult {
    let mut s = scene([0.0, 0.0], [10.0, 0.0], vec![]);
    let rate = 1.0;
    s.robot.max_turn_rate = Some(rate);
    // Always asks to go backwards-left: an instant turn would be 2.4 rad.
    let command = Vector2::new(-0.5, 0.35);
    let mut sim = Simulation::with_controller(&s, Constant(command))?;
    let mut previous = sim.heading();
    let mut total = 0.0;
    for _ in 0..200 {
        sim.step();
        let turn = wrap_angle(sim.heading() - previous);
        assert!(turn.abs() <= rate * s.dt + 1e-12, "turned {turn}");
        total += turn;
        previous = sim.heading();
    }
    // It keeps turning at the limit (the command is relative to the heading).
    assert!((total - 200.0 * rate * s.dt).abs() < 1e-9, "{total}");

    // Without the limit the heading jumps to the commanded direction.
    s.robot.max_turn_rate = None;
    let mut sim = Simulation::with_controller(&s, Constant(command))?;
    sim.step();
    assert!((wrap_angle(sim.heading()) - munav::math::atan2(command.y, command.x)).abs() < 1e-12);
    Ok(())
}

#[test]
fn the_recorder_stays_bounded_over_a_long_run() -> TestResult {
    let mut s = scene([0.0, 0.0], [10.0, 0.0], vec![]);
    s.max_steps = 200_000;
    // Turns in a circle forever (heading-relative command).
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.5, 0.05)))?;
    let o = sim.run(200_000);
    assert_eq!(o.status, Status::Timeout);
    let r = sim.recorder();
    assert!(r.len() <= RECORDER_CAPACITY, "{}", r.len());
    assert!(r.len() > RECORDER_CAPACITY / 4, "{}", r.len());
    assert!(r.stride() >= 8, "{}", r.stride());
    assert_eq!(r.trajectory().len(), 2 * r.len());
    assert_eq!(r.channel(0).len(), r.len());
    assert_eq!(r.channel_by_name("step").map(<[f64]>::len), Some(r.len()));
    assert_eq!(r.steps().first(), Some(&0.0));
    assert_eq!(r.steps().last(), Some(&200_000.0));
    let stride = r.stride() as f64;
    assert!(r.steps().windows(2).all(|w| w[1] - w[0] == stride));
    // Turning recording off records nothing more.
    let mut sim = Simulation::with_controller(&s, Constant(Vector2::new(0.5, 0.05)))?;
    sim.set_recording(false);
    sim.run(1_000);
    assert_eq!(sim.recorder().len(), 1);
    Ok(())
}

#[test]
fn setters_validate_and_keep_the_old_state_on_error() -> TestResult {
    let s = block_scene();
    let mut sim = Simulation::new(&s, Algorithm::Bug2Left)?;
    sim.run(100);
    assert!(sim.set_goal([3.5, 0.0]).is_err(), "goal inside the block");
    assert_eq!(sim.outcome().steps, 100);
    assert_eq!(sim.scenario().goal, [10.0, 0.0]);
    let bad = vec![Obstacle::Circle {
        center: [0.0, 0.0],
        radius: -1.0,
    }];
    assert!(sim.set_obstacles(bad).is_err());
    assert_eq!(sim.world().obstacles().len(), 2);

    sim.set_obstacles(vec![])?;
    assert_eq!(sim.outcome().steps, 0);
    assert_eq!(sim.world().obstacles().len(), 0);
    sim.set_start([1.0, 1.0])?;
    assert_eq!(sim.position(), nalgebra::Point2::new(1.0, 1.0));
    sim.set_goal([1.0, 4.0])?;
    let o = sim.run(10_000);
    assert_eq!(o.status, Status::Reached);
    assert!((o.path_length - 2.9).abs() < 0.03, "{o:?}");
    Ok(())
}

#[test]
fn status_names_are_lowercase() -> TestResult {
    assert_eq!(
        serde_json::to_string(&Status::Unreachable)?,
        "\"unreachable\""
    );
    assert_eq!(Status::Timeout.to_string(), "timeout");
    let sim = Simulation::new(&block_scene(), Algorithm::Apf)?;
    let json = serde_json::to_value(sim.outcome())?;
    assert_eq!(json["status"], "running");
    assert_eq!(sim.algorithm_name(), "apf");
    assert_eq!(sim.channels(), &["u", "grad_u"]);
    Ok(())
}

/// The outcome's minimum clearance is the exact minimum, over every sensed
/// position, of the distance to the nearest obstacle less the radius, even
/// where nothing is within the sensing range (the `empty` family, and the
/// open parts of others), to the last bit.
#[test]
fn min_clearance_is_the_exact_minimum_over_the_path() -> TestResult {
    for family in ["empty", "blocks", "cluttered", "office"] {
        let scenario = munav::scenario::presets::default_scenario(family)?;
        let world = scenario.validated_world()?;
        let mut sim = Simulation::new(&scenario, Algorithm::MuNav)?;
        let o = sim.run(scenario.max_steps);
        let radius = scenario.robot.radius;
        let t = sim.recorder().trajectory();
        assert_eq!(
            t.len() as u64,
            2 * (o.steps + 1),
            "{family}: the whole path"
        );
        let exact = t
            .chunks_exact(2)
            .map(|q| world.clearance(nalgebra::Point2::new(q[0], q[1])) - radius)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(
            o.min_clearance.to_bits(),
            exact.to_bits(),
            "{family}: {o:?}"
        );
    }
    Ok(())
}

/// A command is clipped to the speed limit whatever its length: one whose
/// length overflows (components past about 1e154 m/s) moves the robot
/// like a command of the same direction at the limit; before, it was a
/// stop, as for a command with a NaN or an infinite component, which
/// still does not move it. With and without a turn-rate limit.
#[test]
fn an_overflowing_command_is_clipped_like_any_other() -> TestResult {
    for rate in [None, Some(2.0)] {
        let mut s = scene([0.0, 0.0], [10.0, 0.0], vec![]);
        s.robot.max_turn_rate = rate;
        let run = |v: Vector2<f64>| -> Result<_, ScenarioError> {
            let mut sim = Simulation::with_controller(&s, Constant(v))?;
            // Not a multiple of 8 steps: a constant 45° command turns
            // the robot round an octagon back to its start.
            sim.run(37);
            Ok((sim.position(), sim.heading()))
        };
        for (x, y) in [(1.0, 1.0), (1.0, -0.25), (0.3, 1.0), (1.0, 0.0)] {
            let reference = run(Vector2::new(x, y))?;
            assert!(reference.0.coords.norm() > 0.01, "{x}, {y}: {reference:?}");
            // f64::MAX: its rotation into the world frame overflows once
            // the robot has turned (it stopped the robot).
            for scale in [1e154, 1e200, 1e300, f64::MAX / 4.0, f64::MAX] {
                // The same moves but for the last bits of their rounding.
                let huge = run(Vector2::new(x * scale, y * scale))?;
                let off = (huge.0 - reference.0).norm() + (huge.1 - reference.1).abs();
                assert!(
                    off < 1e-9,
                    "{x}, {y} × {scale:e}, rate {rate:?}: {huge:?}, {reference:?}"
                );
            }
        }
        for bad in [
            Vector2::new(f64::NAN, 1.0),
            Vector2::new(f64::INFINITY, 0.0),
            Vector2::new(1.0, f64::NEG_INFINITY),
        ] {
            let (p, _) = run(bad)?;
            assert_eq!([p.x, p.y], [0.0, 0.0], "{bad:?}");
        }
    }
    Ok(())
}
