//! APF: plain gradient descent on µNav's potential gets stuck in a U-shaped
//! trap facing the goal (a local minimum of the field), where Bug2 escapes;
//! in an open scene it reaches the goal.

use munav::Algorithm;
use munav::scenario::{Bounds, Obstacle, Scenario};
use munav::sim::{Simulation, Status};

type TestResult = Result<(), Box<dyn std::error::Error>>;

fn scene(obstacles: Vec<Obstacle>) -> Scenario {
    Scenario {
        bounds: Some(Bounds {
            min: [-5.0, -5.0],
            max: [15.0, 5.0],
        }),
        obstacles,
        seed: 5,
        max_steps: 20_000,
        ..Scenario::new([0.0, 0.0], [10.0, 0.0])
    }
}

/// A U open towards the start (−x), its bottom between start and goal.
fn u_trap() -> Obstacle {
    Obstacle::Wall {
        points: vec![[3.0, 1.5], [6.0, 1.5], [6.0, -1.5], [3.0, -1.5]],
        thickness: 0.2,
    }
}

#[test]
fn apf_is_trapped_in_a_u() -> TestResult {
    let s = scene(vec![u_trap()]);
    let mut sim = Simulation::new(&s, Algorithm::Apf)?;
    let o = sim.run(s.max_steps);
    assert_eq!(o.status, Status::Timeout, "{o:?}");
    assert_eq!(o.contacts, 0, "{o:?}");
    let p = sim.position();
    assert!(p.x > 3.0 && p.x < 6.0 && p.y.abs() < 1.5, "ended at {p}");
    // It has come to rest: the last thousand steps moved it by millimetres.
    let t = sim.recorder().trajectory();
    let n = t.len() / 2;
    let stride = sim.recorder().stride() as usize;
    let back = (1_000 / stride).min(n - 1);
    let (x0, y0) = (t[2 * (n - 1 - back)], t[2 * (n - 1 - back) + 1]);
    assert!(
        munav::math::hypot(x0 - p.x, y0 - p.y) < 0.01,
        "still moving"
    );
    // At the bottom of the U the potential is high and the field balanced.
    let u = sim.telemetry()[0];
    assert!(u > 1.0, "U = {u}");
    // The same trap does not hold Bug2.
    let mut bug2 = Simulation::new(&s, Algorithm::Bug2Left)?;
    assert_eq!(bug2.run(s.max_steps).status, Status::Reached);
    Ok(())
}

#[test]
fn apf_reaches_the_goal_past_a_round_obstacle_off_the_line() -> TestResult {
    let s = scene(vec![Obstacle::Circle {
        center: [5.0, 0.5],
        radius: 1.0,
    }]);
    let mut sim = Simulation::new(&s, Algorithm::Apf)?;
    let o = sim.run(s.max_steps);
    assert_eq!(o.status, Status::Reached, "{o:?}");
    assert_eq!(o.contacts, 0);
    assert!(o.min_clearance > 0.0);
    let u = sim.recorder().channel_by_name("u").ok_or("no u channel")?;
    assert!(u.iter().any(|&v| v > 0.0));
    assert_eq!(u.last(), Some(&0.0));
    Ok(())
}
