//! Bug2 (left and right): reaches the goal without contact on simple scenes
//! and on every scenario family's default scenario, and reports
//! `unreachable` for a goal enclosed by a closed ring.

use munav::Algorithm;
use munav::presets;
use munav::scenario::{Bounds, FORMAT_VERSION, Obstacle, RobotConfig, Scenario, SensorConfig};
use munav::sim::{Outcome, Simulation, Status};

fn scene(start: [f64; 2], goal: [f64; 2], obstacles: Vec<Obstacle>) -> Scenario {
    Scenario {
        version: FORMAT_VERSION,
        start,
        goal,
        bounds: Some(Bounds {
            min: [-5.0, -5.0],
            max: [15.0, 5.0],
        }),
        obstacles,
        robot: RobotConfig::default(),
        sensor: SensorConfig::default(),
        dt: 0.05,
        seed: 1,
        max_steps: 20_000,
        goal_tolerance: 0.1,
        munav: None,
    }
}

fn run(scenario: &Scenario, algorithm: Algorithm) -> Result<Outcome, Box<dyn std::error::Error>> {
    let mut sim = Simulation::new(scenario, algorithm)?;
    Ok(sim.run(scenario.max_steps))
}

const BUG2: [Algorithm; 2] = [Algorithm::Bug2Left, Algorithm::Bug2Right];

fn assert_clean_reach(name: &str, algorithm: Algorithm, o: &Outcome) {
    assert_eq!(o.status, Status::Reached, "{name} {algorithm:?}: {o:?}");
    assert_eq!(o.contacts, 0, "{name} {algorithm:?}: {o:?}");
    assert!(o.min_clearance > 0.0, "{name} {algorithm:?}: {o:?}");
}

#[test]
fn reaches_goal_in_free_space_straight() -> Result<(), Box<dyn std::error::Error>> {
    let s = scene([0.0, 0.0], [10.0, 0.0], vec![]);
    for a in BUG2 {
        let o = run(&s, a)?;
        assert_clean_reach("free", a, &o);
        assert!((o.path_length - 9.9).abs() < 0.05, "{o:?}");
    }
    Ok(())
}

#[test]
fn goes_around_a_block_on_the_chosen_side() -> Result<(), Box<dyn std::error::Error>> {
    let s = scene(
        [0.0, 0.0],
        [10.0, 0.0],
        vec![Obstacle::Rect {
            min: [4.0, -1.0],
            max: [6.0, 2.0],
        }],
    );
    for a in BUG2 {
        let mut sim = Simulation::new(&s, a)?;
        let o = sim.run(s.max_steps);
        assert_clean_reach("block", a, &o);
        let ys: Vec<f64> = sim
            .recorder()
            .trajectory()
            .iter()
            .skip(1)
            .step_by(2)
            .copied()
            .collect();
        let (lo, hi) = ys
            .iter()
            .fold((0.0_f64, 0.0_f64), |(lo, hi), &y| (lo.min(y), hi.max(y)));
        match a {
            // Left turns left (+y side of the block, obstacle on the right).
            Algorithm::Bug2Left => assert!(hi > 2.0 && lo > -0.05, "{lo} {hi}"),
            _ => assert!(lo < -1.0 && hi < 0.05, "{lo} {hi}"),
        }
        // Boundary following was used and has ended.
        let mode = sim
            .recorder()
            .channel_by_name("mode")
            .ok_or("no mode channel")?;
        assert!(mode.contains(&1.0));
        assert_eq!(mode.last(), Some(&0.0));
    }
    Ok(())
}

#[test]
fn escapes_a_u_trap() -> Result<(), Box<dyn std::error::Error>> {
    let u = Obstacle::Wall {
        points: vec![[3.0, 2.0], [6.0, 2.0], [6.0, -2.0], [3.0, -2.0]],
        thickness: 0.2,
    };
    let s = scene([0.0, 0.0], [10.0, 0.0], vec![u]);
    for a in BUG2 {
        assert_clean_reach("u-trap", a, &run(&s, a)?);
    }
    Ok(())
}

#[test]
fn goal_inside_closed_ring_is_unreachable() -> Result<(), Box<dyn std::error::Error>> {
    let ring = Obstacle::Wall {
        points: vec![
            [6.0, -2.0],
            [12.0, -2.0],
            [12.0, 2.0],
            [6.0, 2.0],
            [6.0, -2.0],
        ],
        thickness: 0.2,
    };
    for goal in [[9.0, 0.0], [11.0, 0.5]] {
        let s = scene([0.0, 0.0], goal, vec![ring.clone()]);
        for a in BUG2 {
            let o = run(&s, a)?;
            assert_eq!(o.status, Status::Unreachable, "{a:?} {goal:?}: {o:?}");
            assert!(!o.reached);
            assert_eq!(o.contacts, 0);
            // It went once around the ring (perimeter ≈ 20 m at its safety distance).
            assert!(o.path_length > 20.0 && o.path_length < 30.0, "{o:?}");
        }
    }
    Ok(())
}

#[test]
fn reaches_every_family_default_scenario_without_contact() -> Result<(), Box<dyn std::error::Error>>
{
    for name in presets::NAMES {
        let s = presets::default_scenario(name)?;
        for a in BUG2 {
            let o = run(&s, a)?;
            eprintln!("{name} {a:?}: {o:?}");
            assert_clean_reach(name, a, &o);
        }
    }
    Ok(())
}
