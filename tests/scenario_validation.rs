//! Every malformed-input case of the scenario format returns its typed error,
//! naming the offending field; nothing panics on arbitrary input.

#![expect(
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use munav::error::ScenarioError;
use munav::scenario::{Obstacle, Scenario};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

/// A valid scenario exercising every obstacle type.
fn base() -> Value {
    json!({
        "version": 1,
        "start": [1.0, 1.0],
        "goal": [9.0, 9.0],
        "bounds": { "min": [0.0, 0.0], "max": [10.0, 10.0] },
        "obstacles": [
            { "type": "polygon", "points": [[3.0, 3.0], [5.0, 3.0], [4.0, 5.0]] },
            { "type": "circle", "center": [7.0, 2.0], "radius": 0.5 },
            { "type": "rect", "min": [2.0, 6.0], "max": [3.0, 8.0] },
            { "type": "wall", "points": [[6.0, 5.0], [8.0, 5.0], [8.0, 7.0]], "thickness": 0.2 }
        ],
        "robot": { "radius": 0.2, "speed": 0.5 },
        "sensor": { "range": 1.0, "bearing_noise": 0.01, "range_noise": 0.01, "dropout": 0.1 },
        "dt": 0.05, "seed": 3, "max_steps": 1000, "goal_tolerance": 0.1
    })
}

/// Applies `edit` to the base scenario and returns the error it must raise.
fn error_of(edit: impl FnOnce(&mut Value)) -> ScenarioError {
    let mut v = base();
    edit(&mut v);
    match Scenario::from_value(v.clone()) {
        Ok(_) => panic!("accepted an invalid scenario: {v}"),
        Err(e) => {
            // The text path gives the same answer as the value path (a
            // shape error's message also gives the line and column there).
            let from_text = Scenario::from_json(&v.to_string()).err();
            match (&e, &from_text) {
                (ScenarioError::Malformed(_), Some(ScenarioError::Malformed(_))) => {}
                _ => assert_eq!(from_text.as_ref(), Some(&e)),
            }
            e
        }
    }
}

fn assert_names(e: &ScenarioError, field: &str) {
    let msg = e.to_string();
    assert!(
        msg.contains(field),
        "message {msg:?} does not name {field:?}"
    );
}

#[test]
fn base_scenario_is_valid_and_round_trips() {
    let s = Scenario::from_value(base()).expect("base scenario is valid");
    assert_eq!(s.problems(), vec![]);
    assert_eq!(Scenario::from_json(&s.to_json()), Ok(s.clone()));
    assert_eq!(s.start_point(), nalgebra::Point2::new(1.0, 1.0));
    assert_eq!(s.goal_point(), nalgebra::Point2::new(9.0, 9.0));
}

#[test]
fn defaults_fill_optional_fields() {
    let s = Scenario::from_json(r#"{"version": 1, "start": [0, 0], "goal": [5, 0]}"#);
    let s = s.expect("minimal scenario is valid");
    assert!(s.bounds.is_none() && s.obstacles.is_empty() && s.munav.is_none());
    assert!(s.dt > 0.0 && s.max_steps > 0 && s.robot.radius > 0.0);
}

#[test]
fn unknown_version() {
    let e = error_of(|v| v["version"] = json!(2));
    assert_eq!(e, ScenarioError::UnsupportedVersion(2));
    assert_names(&e, "version");
}

#[test]
fn unknown_obstacle_type_names_the_obstacle() {
    let e = error_of(|v| v["obstacles"][1]["type"] = json!("hexagon"));
    assert!(matches!(e, ScenarioError::Malformed(_)), "{e:?}");
    assert_names(&e, "obstacles[1]");
    assert_names(&e, "hexagon");
}

#[test]
fn shape_errors_are_malformed_and_name_the_field() {
    let e = error_of(|v| {
        v.as_object_mut().map(|o| o.remove("start"));
    });
    assert!(matches!(e, ScenarioError::Malformed(_)), "{e:?}");
    assert_names(&e, "start");
    let e = error_of(|v| v["robot"]["wheels"] = json!(4));
    assert!(matches!(e, ScenarioError::Malformed(_)), "{e:?}");
    assert_names(&e, "wheels");
    let e = error_of(|v| v["robot"]["radius"] = json!("big"));
    assert_names(&e, "robot.radius");
    let e = error_of(|v| v["goal"] = json!([1.0]));
    assert_names(&e, "goal");
    for text in [
        "",
        "{",
        "[1, 2]",
        "null",
        "{\"version\": 1} trailing",
        "{\"version\": -1}",
    ] {
        let e = Scenario::from_json(text);
        assert!(
            matches!(e, Err(ScenarioError::Malformed(_))),
            "{text:?}: {e:?}"
        );
    }
}

/// A named edit of a scenario.
type Edit = Box<dyn Fn(&mut Scenario)>;

#[test]
fn non_finite_numbers() {
    // serde_json refuses NaN literals and out-of-range numbers at parse
    // time; either way the answer is an error, not an infinite goal.
    for text in [
        r#"{"version": 1, "start": [0, 0], "goal": [1e999, 0]}"#,
        r#"{"version": 1, "start": [0, 0], "goal": [NaN, 0]}"#,
        r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "dt": -1e400}"#,
    ] {
        let e = Scenario::from_json(text).expect_err(text);
        assert!(
            matches!(
                &e,
                ScenarioError::Malformed(_) | ScenarioError::NotFinite { .. }
            ),
            "{e:?}"
        );
        println!("{text}: {e}");
    }
    // Scenarios built in code are checked too.
    let s = Scenario::from_value(base()).expect("valid");
    let cases: [(&str, Edit); 6] = [
        ("start", Box::new(|s| s.start = [f64::NAN, f64::INFINITY])),
        ("robot.radius", Box::new(|s| s.robot.radius = f64::INFINITY)),
        ("dt", Box::new(|s| s.dt = f64::NAN)),
        ("sensor.dropout", Box::new(|s| s.sensor.dropout = f64::NAN)),
        (
            "obstacles[0].points[2]",
            Box::new(|s| {
                s.obstacles[0] = Obstacle::Polygon {
                    points: vec![[3.0, 3.0], [5.0, 3.0], [4.0, f64::NEG_INFINITY]],
                }
            }),
        ),
        (
            "bounds.max",
            Box::new(|s| {
                if let Some(b) = s.bounds.as_mut() {
                    b.max[1] = f64::INFINITY;
                }
            }),
        ),
    ];
    for (field, edit) in cases {
        let mut bad = s.clone();
        edit(&mut bad);
        assert_eq!(bad.problems().len(), 1, "{field}: {:?}", bad.problems());
        let e = bad.validate().expect_err(field);
        assert_eq!(
            e,
            ScenarioError::NotFinite {
                field: field.to_owned()
            }
        );
        assert_names(&e, field);
    }
}

#[test]
fn polygon_with_too_few_points() {
    let e = error_of(|v| v["obstacles"][0]["points"] = json!([[3.0, 3.0], [5.0, 3.0]]));
    assert_eq!(
        e,
        ScenarioError::TooFewPoints {
            field: "obstacles[0].points".into(),
            min: 3,
            got: 2
        }
    );
    assert_names(&e, "obstacles[0].points");
}

#[test]
fn zero_area_polygon() {
    let e = error_of(|v| {
        v["obstacles"][0]["points"] = json!([[3.0, 3.0], [4.0, 4.0], [5.0, 5.0], [3.5, 3.5]])
    });
    assert!(
        matches!(&e, ScenarioError::ZeroArea { field } if field == "obstacles[0].points")
            || matches!(&e, ScenarioError::SelfIntersecting { .. }),
        "{e:?}"
    );
    let e = error_of(|v| v["obstacles"][0]["points"] = json!([[3.0, 3.0], [4.0, 4.0], [5.0, 5.0]]));
    assert_eq!(
        e,
        ScenarioError::ZeroArea {
            field: "obstacles[0].points".into()
        }
    );
    assert_names(&e, "obstacles[0].points");
}

#[test]
fn repeated_vertex() {
    let e = error_of(|v| {
        v["obstacles"][0]["points"] = json!([[3.0, 3.0], [5.0, 3.0], [5.0, 3.0], [4.0, 5.0]])
    });
    assert_eq!(
        e,
        ScenarioError::RepeatedPoint {
            field: "obstacles[0].points".into(),
            index: 2
        }
    );
}

#[test]
fn self_intersecting_polygon_names_the_edges() {
    let e = error_of(|v| {
        v["obstacles"][0]["points"] = json!([[3.0, 3.0], [5.0, 5.0], [5.0, 3.0], [3.0, 5.0]])
    });
    assert_eq!(
        e,
        ScenarioError::SelfIntersecting {
            field: "obstacles[0].points".into(),
            first: 0,
            second: 2
        }
    );
    assert_names(&e, "edges 0 and 2");
}

#[test]
fn non_positive_radius_and_thickness() {
    for r in [0.0, -1.0] {
        let e = error_of(|v| v["obstacles"][1]["radius"] = json!(r));
        assert!(
            matches!(&e, ScenarioError::OutOfRange { field, value, .. }
                if field == "obstacles[1].radius" && *value == r),
            "{e:?}"
        );
        assert_names(&e, "obstacles[1].radius");
        let e = error_of(|v| v["obstacles"][3]["thickness"] = json!(r));
        assert!(
            matches!(&e, ScenarioError::OutOfRange { field, .. } if field == "obstacles[3].thickness"),
            "{e:?}"
        );
    }
    let e = error_of(|v| v["obstacles"][3]["points"] = json!([]));
    assert_eq!(
        e,
        ScenarioError::TooFewPoints {
            field: "obstacles[3].points".into(),
            min: 1,
            got: 0
        }
    );
}

#[test]
fn inverted_rect_and_bounds() {
    let e = error_of(|v| v["obstacles"][2]["max"] = json!([1.0, 8.0]));
    assert_eq!(
        e,
        ScenarioError::InvertedBox {
            field: "obstacles[2]".into()
        }
    );
    assert_names(&e, "obstacles[2]");
    let e = error_of(|v| v["bounds"]["max"] = json!([10.0, 0.0]));
    assert_eq!(
        e,
        ScenarioError::InvertedBox {
            field: "bounds".into()
        }
    );
}

#[test]
fn start_or_goal_inside_or_near_an_obstacle() {
    let e = error_of(|v| v["start"] = json!([4.0, 3.5]));
    assert_eq!(
        e,
        ScenarioError::InsideObstacle {
            field: "start".into(),
            which: "start position".into(),
            obstacle: 0
        }
    );
    assert_names(&e, "start");
    // 0.1 from the circle's surface, robot radius 0.2.
    let e = error_of(|v| v["goal"] = json!([7.0, 2.6]));
    assert!(
        matches!(&e, ScenarioError::InsideObstacle { field, obstacle: 1, .. } if field == "goal"),
        "{e:?}"
    );
    // Inside the wall's round joint region.
    let e = error_of(|v| v["goal"] = json!([8.05, 5.0]));
    assert!(
        matches!(&e, ScenarioError::InsideObstacle { obstacle: 3, .. }),
        "{e:?}"
    );
    let e = error_of(|v| v["goal"] = json!([2.5, 7.0]));
    assert!(
        matches!(&e, ScenarioError::InsideObstacle { obstacle: 2, .. }),
        "{e:?}"
    );
}

#[test]
fn start_or_goal_outside_the_bounds() {
    let e = error_of(|v| v["start"] = json!([-1.0, 5.0]));
    assert_eq!(
        e,
        ScenarioError::OutsideBounds {
            field: "start".into()
        }
    );
    assert_names(&e, "start");
    let e = error_of(|v| v["goal"] = json!([9.9, 5.0]));
    assert!(
        matches!(&e, ScenarioError::TooCloseToBounds { field, .. } if field == "goal"),
        "{e:?}"
    );
    assert_names(&e, "goal");
}

#[test]
fn out_of_range_parameters() {
    let cases: [(&str, &str, Value); 13] = [
        ("dt", "", json!(0.0)),
        ("dt", "", json!(-0.1)),
        ("robot", "radius", json!(0.0)),
        ("robot", "speed", json!(0.0)),
        ("robot", "speed", json!(-1.0)),
        ("robot", "max_turn_rate", json!(0.0)),
        ("sensor", "range", json!(0.0)),
        ("sensor", "bearing_noise", json!(-0.1)),
        ("sensor", "range_noise", json!(-0.1)),
        ("sensor", "dropout", json!(1.5)),
        ("sensor", "dropout", json!(-0.1)),
        ("goal_tolerance", "", json!(0.0)),
        ("max_steps", "", json!(0)),
    ];
    for (outer, inner, value) in cases {
        let field = if inner.is_empty() {
            outer.to_owned()
        } else {
            format!("{outer}.{inner}")
        };
        let e = error_of(|v| {
            if inner.is_empty() {
                v[outer] = value.clone();
            } else {
                v[outer][inner] = value.clone();
            }
        });
        assert!(
            matches!(&e, ScenarioError::OutOfRange { field: f, .. } if *f == field),
            "{field}: {e:?}"
        );
        assert_names(&e, &field);
    }
}

#[test]
fn problems_lists_every_fault() {
    let mut v = base();
    v["dt"] = json!(0.0);
    v["sensor"]["dropout"] = json!(2.0);
    v["obstacles"][1]["radius"] = json!(-1.0);
    let s: Scenario = serde_json::from_value(v).expect("shape is fine");
    let fields: Vec<String> = s
        .problems()
        .iter()
        .map(|e| match e {
            ScenarioError::OutOfRange { field, .. } => field.clone(),
            other => format!("{other:?}"),
        })
        .collect();
    assert_eq!(fields, ["obstacles[1].radius", "sensor.dropout", "dt"]);
}

/// Random edits of a valid scenario (numbers replaced by extreme values,
/// values deleted or retyped, text truncated or corrupted) never panic.
#[test]
fn malformed_inputs_never_panic() {
    let mut rng = ChaCha8Rng::seed_from_u64(2009);
    let text = base().to_string();
    let specials = [
        "0",
        "-0",
        "-1",
        "1e308",
        "-1e308",
        "1e-320",
        "null",
        "true",
        "\"x\"",
        "[]",
        "{}",
        "[1e308, -1e308]",
        "[[0,0],[0,0],[0,0]]",
        "18446744073709551615",
        "4294967297",
    ];
    let mut refused = 0;
    for _ in 0..3000 {
        let mut t: Vec<char> = text.chars().collect();
        match rng.random_range(0..3) {
            0 => {
                // Replace a number or token with a special value.
                let k = rng.random_range(0..t.len());
                let end = (k + rng.random_range(1..6)).min(t.len());
                let special = specials[rng.random_range(0..specials.len())];
                t.splice(k..end, special.chars());
            }
            1 => {
                t.truncate(rng.random_range(0..t.len()));
            }
            _ => {
                let k = rng.random_range(0..t.len());
                t[k] = ['"', ',', ']', '}', '9', '-', '.', 'e'][rng.random_range(0..8)];
            }
        }
        let t: String = t.into_iter().collect();
        if Scenario::from_json(&t).is_err() {
            refused += 1;
        }
    }
    assert!(
        refused > 1000,
        "most corruptions must be refused, {refused} were"
    );
}

#[test]
fn munav_parameters_are_checked() {
    let e = error_of(|v| v["munav"] = json!({ "ul0": 20.0, "ul_max": 16.0 }));
    assert!(matches!(e, ScenarioError::InvalidParameter { .. }), "{e:?}");
    assert_names(&e, "munav.");
    let e = error_of(|v| v["munav"] = json!({ "k1": 0.5 }));
    assert_names(&e, "munav.k1");
    assert!(
        Scenario::from_value({
            let mut v = base();
            v["munav"] = json!({ "k1": 5.0 });
            v
        })
        .is_ok()
    );
}

/// `with_field` (the page's edits of the start, the goal and the
/// obstacles) gives what reading the edited JSON document gives: the same
/// scenario, or the same message.
#[test]
fn with_field_reads_like_the_edited_document() {
    let mut doc = base();
    doc["obstacles"][1]["motion"] = json!({ "type": "linear", "velocity": [0.1, 0.0] });
    let scenario = Scenario::from_value(doc.clone()).expect("valid");
    let values = [
        ("start", json!([2.0, 1.5])),
        ("start", json!([2.0])),
        ("start", json!([2.0, 1.0, 3.0])),
        ("start", json!("x")),
        ("start", json!([2.0, "a"])),
        ("start", json!([4.0, 4.0])),
        ("goal", json!([8.5, 9.0])),
        ("goal", Value::Null),
        ("goal", json!([20.0, 9.0])),
        ("obstacles", json!([])),
        ("obstacles", Value::Null),
        ("obstacles", json!("x")),
        ("obstacles", json!([3])),
        (
            "obstacles",
            json!([{ "type": "circle", "center": [5.0, 5.0], "radius": 0.5 }]),
        ),
        (
            "obstacles",
            json!([{ "type": "circle", "center": [5.0, 5.0], "radius": -1 }]),
        ),
        (
            "obstacles",
            json!([{ "type": "circle", "center": [1.0, 1.0], "radius": 0.5 }]),
        ),
        (
            "obstacles",
            json!([{ "type": "rect", "min": [4.0, 4.0], "max": [5.0, 5.0],
                      "motion": { "type": "rotate", "center": [4.5, 4.5], "rate": 0.2 } }]),
        ),
        ("obstacles", json!([{ "type": "disc" }])),
    ];
    for (key, value) in values {
        let mut edited = serde_json::to_value(&scenario).expect("serialises");
        edited[key] = value.clone();
        let want = Scenario::from_value(edited);
        let got = scenario.with_field(key, value.clone());
        assert_eq!(got, want, "{key} = {value}");
    }
    assert!(scenario.with_field("seed", json!(3)).is_err());
}

/// A text reads natively as it reads in the browser, where `JSON.parse`
/// gives JavaScript numbers to the wasm module: a whole float is an
/// integer there (`"seed": 1e3`, `"max_steps": 5000.0`, `"version": 1.0`
/// were refused natively, as not whole numbers, and accepted on the page), and
/// `-0.0` is 0 (natively it stayed −0). Floats that are not whole, or
/// beyond 2^53, are refused by both.
#[test]
fn whole_floats_read_as_the_wasm_module_reads_them() {
    let text = r#"{"version": 1.0, "start": [-0.0, 1], "goal": [5e0, 0], "seed": 1e3, "max_steps": 5000.0,
        "obstacles": [{"type": "grid", "origin": [2, 2], "resolution": 0.5, "width": 2.0, "height": 1e0, "cells": "AQ=="}],
        "events": [{"when": {"time": 1}, "do": {"type": "remove_obstacle", "index": 0.0}}]}"#;
    let s = Scenario::from_json(text).expect("whole floats are integers");
    let integers = r#"{"version": 1, "start": [0, 1], "goal": [5, 0], "seed": 1000, "max_steps": 5000,
        "obstacles": [{"type": "grid", "origin": [2, 2], "resolution": 0.5, "width": 2, "height": 1, "cells": "AQ=="}],
        "events": [{"when": {"time": 1}, "do": {"type": "remove_obstacle", "index": 0}}]}"#;
    assert_eq!(s, Scenario::from_json(integers).expect("valid"));
    assert_eq!(s.start[0].to_bits(), 0.0_f64.to_bits(), "-0.0 reads as 0");
    // The parsed value reads the same (tests/property.rs checks it broadly).
    let value: Value = serde_json::from_str(text).expect("JSON");
    assert!(Scenario::problems_of_value(value.clone()).is_empty());
    assert_eq!(Scenario::from_value(value).expect("valid"), s);
    for (field, value) in [("seed", "1.5"), ("seed", "1e19"), ("max_steps", "-1.0")] {
        let text =
            format!(r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], "{field}": {value}}}"#);
        let e = Scenario::from_json(&text).expect_err(value).to_string();
        assert!(e.contains(field), "{value}: {e}");
    }
}

/// A number in a scenario text reads as the nearest float to its decimal
/// digits, as JavaScript's `JSON.parse` reads it (the page, and the wasm
/// module, which gets the parsed numbers). serde_json's default parser is
/// not correctly rounded: about 9 % of the shortest digits a float prints as
/// (`JSON.stringify`'s, the page's saved scenarios', `munav preset`'s) read
/// back one or two units in the last place off (`3.4832834817486558` as
/// `3.483283481748656`), so `munav run` of a scenario saved from the page,
/// or of a maze generated with a non-round `cell`, ran a different world
/// than the page and diverged from it (found by comparing native and wasm
/// runs on random maze parameters). The `float_roundtrip` feature reads
/// them exactly.
#[test]
fn every_number_reads_as_javascript_reads_it() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut misread = Vec::new();
    for _ in 0..400 {
        // Shortest round-trip digits, as JavaScript prints a number.
        let xs: Vec<f64> = (0..4).map(|_| rng.random_range(-1e4..1e4)).collect();
        let text = format!(
            r#"{{"version": 1, "start": [{:?}, {:?}], "goal": [{:?}, {:?}]}}"#,
            xs[0], xs[1], xs[2], xs[3]
        );
        let s = Scenario::from_json(&text).expect("valid");
        let value: Value = serde_json::from_str(&text).expect("JSON");
        let from_value = Scenario::from_value(value).expect("valid");
        for (k, read) in [s.start, s.goal, from_value.start, from_value.goal]
            .concat()
            .into_iter()
            .enumerate()
        {
            let x = xs[k % 4];
            if read.to_bits() != x.to_bits() {
                misread.push(format!("{x:?} read as {read:?}"));
            }
        }
    }
    assert!(
        misread.is_empty(),
        "{} misread: {:?}",
        misread.len(),
        &misread[..misread.len().min(5)]
    );
}

/// An integer beyond 2^53 − 1 reads as the float JavaScript makes of it
/// (`JSON.parse` holds no larger integer exactly: 2^53 + 1 becomes 2^53),
/// so a file is refused or accepted alike by `munav run` and the page:
/// `"seed": 9007199254740992` was a valid seed natively and refused on the
/// page (`seed: must be a whole number from 0 to 9007199254740991`), and a
/// large integer in the wrong place was named an integer natively, a float
/// on the page (found by a sweep comparing native and wasm
/// validation of mutated scenarios).
#[test]
fn integers_beyond_javascripts_read_as_javascript_reads_them() {
    let with = |field: &str, value: &str| {
        format!(r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], "{field}": {value}}}"#)
    };
    assert!(Scenario::from_json(&with("seed", "9007199254740991")).is_ok());
    for value in ["9007199254740992", "18446744073709551615"] {
        let e = Scenario::from_json(&with("seed", value)).expect_err(value);
        assert!(
            e.to_string()
                .contains("seed: must be a whole number from 0 to 9007199254740991 (got "),
            "{e}"
        );
        let problems =
            Scenario::problems_of_value(serde_json::from_str(&with("seed", value)).expect("JSON"));
        assert_eq!(
            problems.first().map(ToString::to_string),
            Some(e.to_string())
        );
    }
    // As the float it is in JavaScript, wherever it stands.
    let e = Scenario::from_json(&with("obstacles", r#"[{"type": -9007199254740993}]"#))
        .expect_err("not a type");
    let f = Scenario::from_json(&with("obstacles", r#"[{"type": -9007199254740992.0}]"#))
        .expect_err("not a type");
    assert_eq!(e.to_string(), f.to_string());
    assert!(
        e.to_string()
            .ends_with("obstacles[0].type: must be one of `polygon`, `circle`, `rect`, `wall`, `grid` (got -9007199254740992)"),
        "{e}"
    );
}

/// Inside `bounds` a message names the field with the dotted path every
/// other object has (`bounds.min[1]`, as `events[0].when.enter.min[1]`),
/// and a point with too many numbers says what it must be, as one with too
/// few does. Were `bounds: min[1]: …` and `start: invalid length 3,
/// expected fewer elements in array` (serde's old wording, kept by the
/// hand reader; seen in a sweep of mutated scenarios), then serde's Rust
/// words (`expected f64`).
#[test]
fn bounds_and_points_are_named_as_every_field() {
    let read = |extra: &str| {
        let text = format!(r#"{{"version": 1, "start": [0, 0], "goal": [1, 1], {extra}}}"#);
        Scenario::from_json(&text).expect_err(extra).to_string()
    };
    for (extra, message) in [
        (
            r#""bounds": {"min": [0, "q"], "max": [2, 2]}"#,
            r#"bounds.min[1]: must be a number (got "q")"#,
        ),
        (
            r#""bounds": {"min": [0], "max": [2, 2]}"#,
            "bounds.min: must be [x, y], an array of 2 numbers (got an array of 1)",
        ),
        (
            r#""bounds": {"min": [0, 0]}"#,
            "bounds: missing field `max`",
        ),
        (
            r#""bounds": {"min": [0, 0], "max": [2, 2, 2]}"#,
            "bounds.max: must be [x, y], an array of 2 numbers (got an array of 3)",
        ),
        (
            r#""events": [{"when": {"enter": {"min": [0, 0], "max": [1, 1, 1]}}, "do": {"type": "push", "by": [0, 0]}}]"#,
            "events[0].when.enter.max: must be [x, y], an array of 2 numbers (got an array of 3)",
        ),
    ] {
        let e = read(extra);
        assert!(e.ends_with(message), "{extra}: {e}");
    }
    let e = Scenario::from_json(r#"{"version": 1, "start": [0, 0, 0], "goal": [1, 1]}"#)
        .expect_err("three numbers");
    assert!(
        e.to_string()
            .ends_with("start: must be [x, y], an array of 2 numbers (got an array of 3)"),
        "{e}"
    );
}

/// A version the format does not know reads the same as text and as a
/// value (the page's path), and a version too large for the format's
/// integer is refused with its own value: `"version": 9007199254740992`
/// (a float in JavaScript) was `unsupported scenario version 4294967295`
/// natively and the next problem on the page, and `5000000000` was
/// `unsupported scenario version 4294967295` on both.
#[test]
fn an_unknown_version_reads_the_same_as_text_and_as_a_value() {
    for version in ["2", "2.0", "5000000000", "9007199254740992", "-1", "1.5"] {
        let text =
            format!(r#"{{"version": {version}, "start": [0, 0], "goal": [1, 0], "foo": 1}}"#);
        let e = Scenario::from_json(&text).expect_err(version).to_string();
        let value: Value = serde_json::from_str(&text).expect("JSON");
        let problems = Scenario::problems_of_value(value.clone());
        assert_eq!(
            problems.first().map(ToString::to_string),
            Some(e.clone()),
            "{version}"
        );
        let from_value = Scenario::from_value(value).expect_err(version).to_string();
        assert_eq!(from_value, e, "{version}");
        assert!(!e.contains("4294967295"), "{version}: {e}");
    }
    let e = Scenario::from_json(r#"{"version": 2, "start": [0, 0], "goal": [1, 0], "foo": 1}"#)
        .expect_err("version 2");
    assert_eq!(
        e.to_string(),
        "version: unsupported scenario version 2 (expected 1)"
    );
}

/// serde's `Deserialize` of the format's types (a Rust API user's
/// `serde_json::from_str::<Scenario>`, `from_value::<RobotConfig>`) reads
/// them as the format does, with its messages: it was serde's derived code,
/// whose messages named Rust types (`invalid type: string "a", expected
/// f64`, `struct RobotConfig`) and which took a scenario in serde's
/// sequence form (`[1, [0, 0], [5, 0]]`). Not validated (as before).
#[test]
fn serde_deserialize_reads_as_the_format_reads() {
    use munav::control::{RobotConfig, bug2, munav as m};
    use munav::sensor::SensorConfig;
    let text = r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "dt": -1, "seed": 1e3}"#;
    let s: Scenario = serde_json::from_str(text).expect("the shape is fine");
    assert_eq!((s.dt, s.seed), (-1.0, 1000));
    assert!(s.validate().is_err());
    let refused = |text: &str| -> String {
        serde_json::from_str::<Scenario>(text)
            .expect_err(text)
            .to_string()
    };
    for (text, message) in [
        (
            r#"{"version": 1, "start": [0, "a"], "goal": [5, 0]}"#,
            r#"start[1]: must be a number (got "a")"#,
        ),
        (
            r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "robot": {"radius": true}}"#,
            "robot.radius: must be a number (got true)",
        ),
        (
            r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "events": [3]}"#,
            r#"events[0]: must be an event object with "when" and "do" (got 3)"#,
        ),
        (
            r#"[1, [0, 0], [5, 0]]"#,
            "the scenario must be an object (got an array)",
        ),
    ] {
        let e = refused(text);
        assert!(e.contains(message), "{text}: {e}");
    }
    let e = serde_json::from_str::<RobotConfig>(r#"{"speed": "fast"}"#).expect_err("a string");
    assert_eq!(e.to_string(), r#"speed: must be a number (got "fast")"#);
    let e = serde_json::from_str::<SensorConfig>(r#"{"rang": 1}"#).expect_err("misspelt");
    assert!(
        e.to_string().starts_with("rang: unknown field `rang`"),
        "{e}"
    );
    let e = serde_json::from_str::<m::Params>(r#"{"extensions": {"keep_hand": 1}}"#)
        .expect_err("not a flag");
    assert_eq!(
        e.to_string(),
        "extensions.keep_hand: must be true or false (got 1)"
    );
    let c: bug2::Config =
        serde_json::from_str(r#"{"odometry": {"heading_noise": 0.01}}"#).expect("valid");
    assert_eq!(c.odometry.map(|o| o.heading_noise), Some(0.01));
    // What serde writes reads back.
    let p = m::Params::default();
    let again: m::Params =
        serde_json::from_value(serde_json::to_value(p).expect("serialises")).expect("reads back");
    assert_eq!(again, p);
}

/// A number beyond the largest float in a scenario text (`1e400`) is
/// refused as the page refuses it, where `JSON.parse` makes it Infinity:
/// `dt: must be a finite number`. It was serde_json's `malformed scenario:
/// dt: number out of range at line 1 column 50` natively.
#[test]
fn a_number_beyond_the_largest_float_reads_as_the_page_reads_it() {
    for (extra, field) in [
        (r#""dt": 1e400"#, "dt"),
        (
            r#""bounds": {"min": [0, -1e400], "max": [9, 9]}"#,
            "bounds.min[1]",
        ),
        (r#""robot": {"speed": 2e308}"#, "robot.speed"),
        (
            r#""obstacles": [{"type": "circle", "center": [1, 1], "radius": 1e999}]"#,
            "obstacles[0].radius",
        ),
    ] {
        let text = format!(r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], {extra}}}"#);
        let e = Scenario::from_json(&text).expect_err(extra);
        assert_eq!(
            e.to_string(),
            format!("{field}: must be a finite number"),
            "{text}"
        );
    }
}
