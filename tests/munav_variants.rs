//! The two µNav variants: `munav-paper` (the paper's algorithm exactly,
//! every extension off) and `munav` (the extensions chosen by measurement).

use munav::munav::{Extensions, MuNav, Params};
use munav::sim::Simulation;
use munav::{Algorithm, Controller, Scenario, ScenarioError};

#[test]
fn munav_paper_is_a_named_algorithm() -> Result<(), ScenarioError> {
    assert_eq!(
        Algorithm::from_name("munav-paper"),
        Some(Algorithm::MuNavPaper)
    );
    assert_eq!(Algorithm::MuNavPaper.name(), "munav-paper");
    assert!(Algorithm::ALL.contains(&Algorithm::MuNavPaper));
    let nav = MuNav::paper(Params::default())?;
    assert_eq!(nav.name(), "munav-paper");
    assert_eq!(nav.params().extensions, Extensions::NONE);
    Ok(())
}

#[test]
fn munav_paper_ignores_the_scenario_extensions() -> Result<(), ScenarioError> {
    let s = Scenario::from_json(
        r#"{ "version": 1, "start": [0, 0], "goal": [8, 0],
             "obstacles": [{ "type": "rect", "min": [3, -1], "max": [5, 1] }] }"#,
    )?;
    let mut sim = Simulation::new(&s, Algorithm::MuNavPaper)?;
    let o = sim.run(s.max_steps);
    assert!(o.reached, "{o:?}");
    assert_eq!(o.contacts, 0);
    assert_eq!(sim.algorithm_name(), "munav-paper");
    Ok(())
}
