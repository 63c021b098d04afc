//! Scenario JSON: parse, validate, build the world, run every algorithm
//! 1000 steps. Nothing may panic; a refusal must be one line.
#![no_main]

use libfuzzer_sys::fuzz_target;
use munav::sim::Simulation;
use munav::{Algorithm, Scenario};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Scenario::from_json(text) {
        Ok(scenario) => {
            for algorithm in Algorithm::ALL {
                let mut sim = match Simulation::new(&scenario, algorithm) {
                    Ok(sim) => sim,
                    Err(e) => panic!("validation accepted what {} refuses: {e}", algorithm.name()),
                };
                sim.set_recording(false);
                sim.run(1000);
            }
        }
        Err(e) => assert!(!e.to_string().contains('\n')),
    }
});
