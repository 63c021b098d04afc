//! Seeded property test of the scenario entry point (issue 11): 20 000
//! generated scenario texts — valid ones, ones with extreme, wrong-typed,
//! missing or hostile fields, array forms, random obstacles (grids of
//! extreme or inconsistent sizes among them), motions, events, Bug2's
//! odometry and µNav's extensions — go through parsing, validation and
//! world building. No input panics; every refusal is one line naming a
//! field in the format's words (never serde's Rust types); every accepted
//! scenario is accepted by every algorithm and runs. (The same checks, unbounded, are the `scenario`
//! target of `cargo fuzz`, see `fuzz/Cargo.toml`.)

#![expect(clippy::panic, reason = "a test fails by panicking")]

use munav::sim::Simulation;
use munav::{Algorithm, Scenario};
use serde_json::{Value, json};

#[path = "../src/xorshift.rs"]
mod xorshift;

/// Scenarios drawn from a fixed, dependency-free stream
/// (`Gen(xorshift64(seed))`).
struct Gen<F>(F);

impl<F: FnMut() -> u64> Gen<F> {
    fn next(&mut self) -> u64 {
        (self.0)()
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    fn chance(&mut self, one_in: u64) -> bool {
        self.below(one_in) == 0
    }

    /// A number: usually ordinary, sometimes extreme.
    fn number(&mut self) -> Value {
        let x = match self.below(12) {
            0 => 0.0,
            1 => -1.0,
            2 => 1e308,
            3 => -1e200,
            4 => 1e-300,
            5 => 5e153,
            6 => 1e6 + 1.0,
            _ => (self.below(2000) as f64 - 1000.0) / 50.0,
        };
        json!(x)
    }

    /// Usually a small number, sometimes an extreme one.
    fn mostly_small(&mut self) -> Value {
        if self.chance(4) {
            self.number()
        } else {
            json!(self.small())
        }
    }

    fn small(&mut self) -> f64 {
        self.below(1000) as f64 / 100.0
    }

    fn xy(&mut self) -> Value {
        if self.chance(20) {
            return self.junk();
        }
        if self.chance(8) {
            return json!([self.number(), self.number()]);
        }
        json!([self.small(), self.small()])
    }

    /// A value of a random wrong type.
    fn junk(&mut self) -> Value {
        match self.below(8) {
            0 => Value::Null,
            1 => json!(true),
            2 => json!("x\n\u{2028}`"),
            3 => json!([1, 2, 3]),
            4 => json!({"a": 1}),
            5 => json!([]),
            6 => json!(-7),
            _ => json!("k".repeat(200)),
        }
    }

    fn points(&mut self) -> Value {
        let n = self.below(8);
        Value::Array((0..n).map(|_| self.xy()).collect())
    }

    /// A motion of any type, with ordinary or extreme numbers, or junk.
    fn motion(&mut self) -> Value {
        let mut m = match self.below(5) {
            0 => json!({"type": "linear", "velocity": self.xy()}),
            1 => {
                json!({"type": "linear", "velocity": [0.1, 0], "within": {"min": self.xy(), "max": self.xy()}})
            }
            2 => {
                json!({"type": "waypoints", "points": self.points(), "speed": self.mostly_small()})
            }
            3 => {
                json!({"type": "oscillate", "direction": self.xy(), "amplitude": self.mostly_small(),
                        "period": self.mostly_small(), "phase": self.mostly_small()})
            }
            _ => json!({"type": "rotate", "center": self.xy(), "rate": self.mostly_small()}),
        };
        if self.chance(10) {
            m = self.junk();
        }
        m
    }

    /// A grid obstacle: sizes and cells ordinary, extreme or inconsistent.
    fn grid(&mut self) -> Value {
        let sizes = [0_u64, 1, 2, 3, 4096, 4097, 1 << 24, 1 << 40];
        let (w, h) = if self.chance(3) {
            (sizes[self.below(8) as usize], sizes[self.below(8) as usize])
        } else {
            (1 + self.below(4), 1 + self.below(4))
        };
        let cells = match self.below(5) {
            0 => json!("AA=="),
            1 => json!("////"),
            2 => json!("!!"),
            3 => self.junk(),
            // Zero bits, of the right length when the size is small.
            _ => {
                let bytes = w.saturating_mul(h).min(64).div_ceil(8);
                let mut b64 = "AAAA".repeat((bytes / 3) as usize);
                b64.push_str(["", "AA==", "AAA="][(bytes % 3) as usize]);
                json!(b64)
            }
        };
        json!({"type": "grid", "origin": self.xy(), "resolution": self.mostly_small(),
               "width": w, "height": h, "cells": cells})
    }

    /// An event: a time or box trigger and any action, or junk.
    fn event(&mut self) -> Value {
        let when = match self.below(4) {
            0 => json!({"time": self.mostly_small()}),
            1 => json!({"enter": {"min": self.xy(), "max": self.xy()}}),
            2 => json!({"time": 1, "enter": {"min": [0, 0], "max": [1, 1]}}),
            _ => self.junk(),
        };
        let action = match self.below(6) {
            0 => json!({"type": "teleport", "to": self.xy()}),
            1 => json!({"type": "push", "by": self.xy()}),
            2 => json!({"type": "add_obstacle", "obstacle": self.obstacle()}),
            3 => json!({"type": "remove_obstacle", "index": self.mostly_small()}),
            4 => json!({"type": "move_goal", "to": self.xy()}),
            _ => self.junk(),
        };
        if self.chance(15) {
            return self.junk();
        }
        json!({"when": when, "do": action})
    }

    fn obstacle(&mut self) -> Value {
        let mut o = match self.below(6) {
            0 => json!({"type": "circle", "center": self.xy(), "radius": self.small()}),
            1 => {
                let (a, b) = (self.xy(), self.xy());
                json!({"type": "rect", "min": a, "max": b})
            }
            2 => json!({"type": "polygon", "points": self.points()}),
            3 => json!({"type": "wall", "points": self.points(), "thickness": self.small()}),
            4 => self.grid(),
            _ => json!({"type": self.junk()}),
        };
        if self.chance(5) {
            if let Value::Object(map) = &mut o {
                map.insert("motion".into(), self.motion());
            }
        }
        if self.chance(10) {
            o = self.junk();
        }
        if self.chance(15) {
            if let Value::Object(map) = &mut o {
                let key = ["radius", "unknown\nkey", "points", "thickness"][self.below(4) as usize];
                map.insert(key.into(), self.number());
            }
        }
        o
    }

    fn scenario(&mut self) -> Value {
        let mut s = json!({
            "version": 1,
            "start": [0.5, 0.5],
            "goal": [9.5, 9.5],
        });
        let Value::Object(map) = &mut s else {
            return s;
        };
        if self.chance(3) {
            map.insert(
                "bounds".into(),
                json!({"min": [0, 0], "max": [10 + self.below(20), 10 + self.below(20)]}),
            );
        }
        let n = self.below(6);
        map.insert(
            "obstacles".into(),
            Value::Array((0..n).map(|_| self.obstacle()).collect()),
        );
        if self.chance(5) {
            let n = self.below(4);
            map.insert(
                "events".into(),
                Value::Array((0..n).map(|_| self.event()).collect()),
            );
        }
        // Mutate a few fields.
        for _ in 0..self.below(4) {
            let (key, value) = match self.below(19) {
                0 => ("start", self.xy()),
                1 => ("goal", self.xy()),
                2 => ("dt", self.number()),
                3 => (
                    "robot",
                    json!({"radius": self.number(), "speed": self.small()}),
                ),
                4 => (
                    "robot",
                    json!({"speed": self.number(), "max_turn_rate": self.number()}),
                ),
                5 => (
                    "sensor",
                    json!({"range": self.number(), "bearing_noise": self.small() / 20.0}),
                ),
                6 => (
                    "sensor",
                    json!({"range_noise": self.number(), "dropout": self.small() / 5.0}),
                ),
                7 => ("max_steps", json!(self.below(3) * 5_000_000)),
                8 => ("goal_tolerance", self.number()),
                9 => ("version", self.junk()),
                10 => ("bounds", self.junk()),
                11 => ("robot", json!([0.1, 0.5])),
                12 => ("munav", json!({"ul0": self.number()})),
                13 => ("seed", self.number()),
                14 => ("extra\u{7}", json!(1)),
                15 => (
                    "bug2",
                    json!({"odometry": {"heading_drift": self.number(), "distance_noise": self.number()}}),
                ),
                16 => (
                    "munav",
                    json!({"extensions": {"keep_hand": self.junk(), "near_goal": true}}),
                ),
                17 => ("events", self.junk()),
                _ => ("obstacles", self.junk()),
            };
            map.insert(key.into(), value);
        }
        if self.chance(50) {
            return json!([1, [0, 0], [5, 0]]);
        }
        if self.chance(30) {
            map.remove(["version", "start", "goal"][self.below(3) as usize]);
        }
        s
    }
}

/// A refusal names a field: it starts with a JSON path (`start`,
/// `obstacles[2].radius`), or is a malformed-scenario message that names
/// one (a path, or a backtick-quoted field or type); for text that is not
/// JSON at all, the line and column.
fn names_a_field(message: &str) -> bool {
    let head = message.split(':').next().unwrap_or_default();
    let path = !head.is_empty()
        && head
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_.[]".contains(c));
    let malformed = message
        .strip_prefix("malformed scenario: ")
        .is_some_and(|rest| {
            rest.contains('`')
            || rest.contains(':')
            || rest.starts_with("the scenario")
            // Text that is not JSON has no field: its position is named.
            || rest.contains(" at line ")
        });
    path || malformed
}

/// A message in serde's words for Rust types (`expected f64`, `struct
/// Event`, `unknown variant`, `invalid type: sequence`), which these
/// messages were before 24 Dec 2026, rather than the format's.
fn speaks_rust(message: &str) -> bool {
    [
        "f64",
        "u64",
        "u32",
        "usize",
        "struct ",
        "variant",
        "sequence",
        "floating point",
        "invalid type",
        "integer `",
    ]
    .iter()
    .any(|w| message.contains(w))
}

#[test]
fn twenty_thousand_generated_scenarios_never_panic_and_refusals_name_a_field() {
    let mut g = Gen(xorshift::xorshift64(0x2545_f491_4f6c_dd1d));
    let (mut accepted, mut refused) = (0, 0);
    for case in 0..20_000 {
        let value = g.scenario();
        let text = if g.chance(40) {
            // Truncated text: malformed JSON.
            let t = value.to_string();
            t.chars().take(t.chars().count() / 2).collect()
        } else {
            value.to_string()
        };
        match Scenario::from_json(&text) {
            Ok(scenario) => {
                accepted += 1;
                for (k, algorithm) in Algorithm::ALL.into_iter().enumerate() {
                    let mut sim = Simulation::new(&scenario, algorithm).unwrap_or_else(|e| {
                        panic!(
                            "case {case}: validation accepts but {} refuses: {e}\n{text}",
                            algorithm.name()
                        )
                    });
                    // Run a few accepted scenarios per algorithm.
                    if case % 50 == k {
                        sim.set_recording(false);
                        sim.run(200);
                    }
                }
            }
            Err(e) => {
                refused += 1;
                let message = e.to_string();
                assert!(
                    !message.contains('\n') && !message.contains('\r'),
                    "case {case}: {message:?}"
                );
                assert!(message.chars().count() <= 700, "case {case}: {message:?}");
                assert!(
                    names_a_field(&message),
                    "case {case}: no field in {message:?}\n{text}"
                );
                assert!(
                    !speaks_rust(&message),
                    "case {case}: Rust's words in {message:?}\n{text}"
                );
            }
        }
        // The JSON value path agrees with the text path.
        if let Ok(v) = serde_json::from_str::<Value>(&text) {
            let problems = Scenario::problems_of_value(v);
            assert_eq!(
                problems.is_empty(),
                Scenario::from_json(&text).is_ok(),
                "case {case}: {problems:?}\n{text}"
            );
        }
    }
    assert!(
        accepted > 1_000 && refused > 2_000,
        "accepted {accepted}, refused {refused}"
    );
}
