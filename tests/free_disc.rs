//! No controller steps out of the disc its reading proves free
//! (`munav::control::within_sensed_disc`): with valid parameters beyond the
//! defaults (a long time step, a high speed, a thin body, a short ρmax, a
//! turn-rate limit, a body larger than µNav's innermost equipotential) no
//! run of any algorithm makes a contact, and each ends with a status of the
//! simulation's. Before the guard (and before Bug2 filled dropped readings
//! in and µNav kept the free disc past its hold) every scene here had
//! contacts, except two that check the guard's own edge cases: a start
//! touching a wall is still left, and a sensor shorter than ρmax is not
//! taken for dropouts.

#![expect(clippy::panic, reason = "a test fails by panicking")]

use munav::Algorithm;
use munav::Scenario;
use munav::scenario::presets;
use munav::sim::{Simulation, Status};

fn family(name: &str) -> Scenario {
    presets::default_scenario(name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Runs every algorithm on `scenario` for at most `steps` steps and
/// asserts no contact; returns the statuses.
fn no_contacts(label: &str, scenario: &Scenario, steps: u64) -> Vec<(Algorithm, Status)> {
    let mut statuses = Vec::new();
    let mut scenario = scenario.clone();
    scenario.max_steps = scenario.max_steps.min(steps);
    for algorithm in Algorithm::ALL {
        let mut sim = Simulation::new(&scenario, algorithm)
            .unwrap_or_else(|e| panic!("{label} {}: {e}", algorithm.name()));
        sim.set_recording(false);
        let outcome = sim.run(scenario.max_steps);
        assert_eq!(
            (outcome.contacts, outcome.obstacle_contacts),
            (0, 0),
            "{label}, {}: {outcome:?}",
            algorithm.name()
        );
        assert!(
            outcome.min_clearance >= 0.0,
            "{label}, {}",
            algorithm.name()
        );
        assert_ne!(outcome.status, Status::Running, "{label}");
        statuses.push((algorithm, outcome.status));
    }
    statuses
}

#[test]
fn a_long_time_step_makes_no_contact() {
    // dt = 1 s: a step of 0.5 m, more than the bugs' follow margin (0.1 m)
    // and µNav's clearance at ULmax (0.1 m).
    for name in ["blocks", "rooms"] {
        let mut s = family(name);
        s.dt = 1.0;
        let statuses = no_contacts(name, &s, 10_000);
        for (a, status) in statuses {
            // At dt = 1 s µNav's laws are far from the paper's continuous
            // time: in `rooms` it wanders (a timeout), in `blocks` it reaches.
            if name == "blocks" && matches!(a, Algorithm::MuNav | Algorithm::MuNavPaper) {
                assert_eq!(status, Status::Reached, "{name} {}", a.name());
            }
        }
    }
}

#[test]
fn a_high_speed_makes_no_contact() {
    let mut s = family("blocks");
    s.robot.speed = 10.0;
    let mut p = s.munav.unwrap_or_default();
    p.v_ref = 10.0;
    s.munav = Some(p);
    for (a, status) in no_contacts("blocks at 10 m/s", &s, 20_000) {
        if matches!(
            a,
            Algorithm::MuNav | Algorithm::MuNavPaper | Algorithm::Bug2Left
        ) {
            assert_eq!(status, Status::Reached, "{}", a.name());
        }
    }
}

#[test]
fn a_thin_body_makes_no_contact() {
    // Radius 0.02 m: Bug2's follow margin (0.02 m) is below its step (0.025 m).
    let mut s = family("s-shaped");
    s.robot.radius = 0.02;
    for (a, status) in no_contacts("s-shaped, radius 0.02", &s, 30_000) {
        if matches!(a, Algorithm::Bug2Left | Algorithm::Bug2Right) {
            assert_eq!(status, Status::Reached, "{}", a.name());
        }
    }
}

#[test]
fn a_short_rho_max_makes_no_contact() {
    // ρmax = 0.15 m: µNav's equipotentials and APF's standoff lie inside the
    // body (radius 0.1 m at ULmax 16 gives ρ_L ≈ 0.068 m). The robot cannot
    // follow them; it must not touch either (module docs of `munav`).
    let mut s = family("blocks");
    let mut p = s.munav.unwrap_or_default();
    p.rho_max = 0.15;
    s.munav = Some(p);
    no_contacts("blocks, rho_max 0.15", &s, 10_000);
}

#[test]
fn a_body_larger_than_the_equipotential_makes_no_contact() {
    let mut s = family("rooms");
    s.robot.radius = 0.3;
    no_contacts("rooms, radius 0.3", &s, 10_000);
}

#[test]
fn a_turn_rate_limit_makes_no_contact() {
    for name in ["blocks", "office"] {
        let mut s = family(name);
        s.robot.max_turn_rate = Some(1.0);
        no_contacts(name, &s, 20_000);
    }
}

#[test]
fn a_start_touching_a_wall_leaves_it_without_contact() {
    // The start a nanometre more than one radius from the wall (validation
    // refuses less): the body touches it.
    let s = Scenario::from_json(
        r#"{ "version": 1, "start": [0, 0.100000001], "goal": [6, 2],
             "bounds": { "min": [-2, -2], "max": [8, 4] },
             "obstacles": [{ "type": "rect", "min": [-1, -1], "max": [4, 0] }] }"#,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    for (a, status) in no_contacts("start touching", &s, 20_000) {
        if a != Algorithm::Apf {
            assert_eq!(status, Status::Reached, "{}", a.name());
        }
    }
}

#[test]
fn a_sensor_that_drops_nine_readings_in_ten_makes_no_contact() {
    // Bug2 fills a dropped reading in from the last point seen, as the
    // other bugs do; µNav (`hold_dropouts`) keeps the body in the last
    // proven-free disc past the hold. The paper's µNav reads a dropout as
    // U = 0 and touches (a limit, module docs of `munav`).
    let mut s = family("blocks");
    s.sensor.dropout = 0.9;
    s.max_steps = 30_000;
    for algorithm in [
        Algorithm::MuNav,
        Algorithm::Bug2Left,
        Algorithm::Bug2Right,
        Algorithm::Bug1,
        Algorithm::DistBug,
    ] {
        let mut sim = Simulation::new(&s, algorithm).unwrap_or_else(|e| panic!("{e}"));
        sim.set_recording(false);
        let outcome = sim.run(s.max_steps);
        assert_eq!(outcome.contacts, 0, "{}: {outcome:?}", algorithm.name());
        assert_eq!(outcome.status, Status::Reached, "{}", algorithm.name());
    }
    // APF keeps the body in the last proven-free disc too (its local
    // minima leave it short of the goal: a timeout).
    let mut sim = Simulation::new(&s, Algorithm::Apf).unwrap_or_else(|e| panic!("{e}"));
    sim.set_recording(false);
    let outcome = sim.run(s.max_steps);
    assert_eq!(outcome.contacts, 0, "apf: {outcome:?}");
}

#[test]
fn a_sensor_shorter_than_rho_max_is_no_dropout() {
    // Sensor range 0.15 m, ρmax 1 m: every obstacle vanishes from the
    // reading at 0.15 m, which `hold_dropouts` must not take for a dropout
    // (it would keep the robot in the last disc for the whole blind time).
    let mut s = family("blocks");
    s.sensor.range = 0.15;
    s.max_steps = 10_000;
    let mut sim = Simulation::new(&s, Algorithm::MuNav).unwrap_or_else(|e| panic!("{e}"));
    let outcome = sim.run(s.max_steps);
    assert_eq!(outcome.contacts, 0, "{outcome:?}");
    assert_eq!(outcome.status, Status::Reached, "{outcome:?}");
}

#[test]
fn a_robot_pushed_against_a_wall_leaves_it() {
    // A push stops the body CONTACT_MARGIN short of the wall: the disc's
    // edge is then within rounding of it, and the guard must still let the
    // robot move away (it stayed there for the rest of the run).
    let s = Scenario::from_json(
        r#"{ "version": 1, "start": [0, 1], "goal": [6, 1], "max_steps": 20000,
             "bounds": { "min": [-2, -2], "max": [8, 4] },
             "obstacles": [{ "type": "rect", "min": [-1, -1], "max": [5, 0] }],
             "events": [{ "when": { "time": 1 }, "do": { "type": "push", "by": [0, -3] } }] }"#,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    for (a, status) in no_contacts("pushed against a wall", &s, 20_000) {
        if matches!(a, Algorithm::MuNav | Algorithm::MuNavPaper) {
            assert_eq!(status, Status::Reached, "{}", a.name());
        }
    }
}
