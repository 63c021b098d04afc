//! µNav reaches the goal with zero contacts on every scenario family's
//! default scenario (`presets::default_scenario`), without noise and with
//! the hexapod's 5° bearing noise (section VII: photodiodes with ±5°
//! precision), under several seeds.

use munav::munav::MuNav;
use munav::presets;
use munav::sim::{Outcome, Simulation};
use munav::{Scenario, ScenarioError};

fn run(scenario: &Scenario) -> Result<Outcome, ScenarioError> {
    let nav = MuNav::new(scenario.munav.unwrap_or_default())?.with_time_step(scenario.dt)?;
    let mut sim = Simulation::with_controller(scenario, nav)?;
    Ok(sim.run(scenario.max_steps))
}

fn check(name: &str, label: &str, scenario: &Scenario) -> Result<(), ScenarioError> {
    let outcome = run(scenario)?;
    println!(
        "{name} ({label}): {} in {} steps, {:.1} m, min clearance {:.3} m",
        outcome.status, outcome.steps, outcome.path_length, outcome.min_clearance
    );
    assert!(outcome.reached, "{name} ({label}): {outcome:?}");
    assert_eq!(outcome.contacts, 0, "{name} ({label}): {outcome:?}");
    assert!(outcome.min_clearance > 0.0, "{name} ({label})");
    Ok(())
}

#[test]
fn every_family_without_noise() -> Result<(), ScenarioError> {
    for name in presets::NAMES {
        let s = presets::default_scenario(name)?;
        assert_eq!(s.sensor.bearing_noise, 0.0);
        check(name, "no noise", &s)?;
    }
    Ok(())
}

#[test]
fn every_family_with_five_degrees_of_bearing_noise() -> Result<(), ScenarioError> {
    for name in presets::NAMES {
        let mut s = presets::default_scenario(name)?;
        s.sensor.bearing_noise = 5f64.to_radians();
        let base = s.seed;
        for seed in base..base + 3 {
            s.seed = seed;
            check(name, &format!("5° noise, seed {seed}"), &s)?;
        }
    }
    Ok(())
}
