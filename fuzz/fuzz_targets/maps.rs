//! Map files: MovingAI `.map` (with a `.scen`), ROS YAML (with its
//! image), PGM and PNG pictures through `import`, a scenario on the map
//! (the default pair, or the `.scen`'s first problem), its validation and
//! 100 steps of µNav. Nothing may panic; a refusal must be one line.
//!
//! The first byte picks the format and options; the rest is the file, and
//! for a ROS map or a `.scen` the part after the first NUL byte is the
//! image or the `.scen` text.
#![no_main]

use libfuzzer_sys::fuzz_target;
use munav::scenario::import::{Kind, Options, Pair, import};
use munav::sim::Simulation;
use munav::Algorithm;

fn one_line(e: &dyn std::fmt::Display) {
    let text = e.to_string();
    assert!(!text.contains('\n') && !text.is_empty(), "{text:?}");
}

fuzz_target!(|data: &[u8]| {
    let Some((&pick, rest)) = data.split_first() else {
        return;
    };
    let kind = match pick % 3 {
        0 => Kind::MovingAi,
        1 => Kind::Ros,
        _ => Kind::Image,
    };
    let options = Options {
        cell: (pick & 0x08 != 0).then_some(0.5),
        invert: pick & 0x10 != 0,
        unknown_free: pick & 0x20 != 0,
        ..Options::default()
    };
    let (file, second) = match rest.iter().position(|&b| b == 0) {
        Some(at) if kind != Kind::Image => (&rest[..at], Some(&rest[at + 1..])),
        _ => (rest, None),
    };
    let image = if kind == Kind::Ros { second } else { None };
    let map = match import(kind, file, image, &options) {
        Ok(map) => map,
        Err(e) => return one_line(&e),
    };
    let scen = second
        .filter(|_| kind == Kind::MovingAi)
        .and_then(|s| std::str::from_utf8(s).ok());
    let pair = match scen {
        Some(text) => Pair::Scen { text, index: 0 },
        None => Pair::Default,
    };
    let scenario = match map.scenario_for(pair) {
        Ok(s) => s,
        Err(e) => return one_line(&e),
    };
    match Simulation::new(&scenario, Algorithm::MuNav) {
        Ok(mut sim) => {
            sim.set_recording(false);
            sim.run(100);
        }
        Err(e) => one_line(&e),
    }
});
