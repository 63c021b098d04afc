//! The JavaScript API (`src/wasm.rs`, contract in `docs/JS_API.md`) under
//! Node with `wasm-bindgen-test`: the exported functions are called
//! exactly as JavaScript calls them, with JavaScript values.
//!
//! Run with
//! `CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner scripts/wasm-cargo.sh test --test wasm_api`
//! (part of `make test`).

#![cfg(all(target_arch = "wasm32", feature = "wasm-core"))]

#[path = "wasm_parity.rs"]
mod parity;

use js_sys::{Array, Float64Array, JSON, Reflect};
use munav::wasm::{
    Simulation, munav_defaults, preset, presets, validate_scenario, version, wasm_memory,
};
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

type TestResult = Result<(), JsValue>;

/// Parses JSON text into a JavaScript value.
fn js(text: &str) -> Result<JsValue, JsValue> {
    JSON::parse(text)
}

/// `object[key]`.
fn get(object: &JsValue, key: &str) -> Result<JsValue, JsValue> {
    Reflect::get(object, &JsValue::from_str(key))
}

/// `object[key]` as a number (NaN when it is not one).
fn num(object: &JsValue, key: &str) -> Result<f64, JsValue> {
    Ok(get(object, key)?.as_f64().unwrap_or(f64::NAN))
}

/// `object[key] = value`.
fn set(object: &JsValue, key: &str, value: &JsValue) -> TestResult {
    Reflect::set(object, &JsValue::from_str(key), value)?;
    Ok(())
}

/// The message of a thrown error, as JavaScript sees it.
fn message(error: JsError) -> String {
    let value = JsValue::from(error);
    match value.dyn_ref::<js_sys::Error>() {
        Some(e) => String::from(e.message()),
        None => format!("not an Error: {value:?}"),
    }
}

/// Turns a JsError into a test failure that shows its message.
fn fail(error: JsError) -> JsValue {
    JsValue::from_str(&message(error))
}

/// A `[x, y]` array.
fn xy(x: f64, y: f64) -> JsValue {
    Array::of2(&JsValue::from_f64(x), &JsValue::from_f64(y)).into()
}

/// A fresh view of `len` f64s at `ptr` in the module's memory.
fn view(ptr: usize, len: usize) -> Result<Float64Array, JsValue> {
    let buffer = get(&wasm_memory(), "buffer")?;
    let buffer: js_sys::ArrayBuffer = buffer.dyn_into()?;
    Ok(Float64Array::new_with_byte_offset_and_length(
        &buffer, ptr as u32, len as u32,
    ))
}

/// A copy of `len` f64s at `ptr`, taken on the JavaScript side first: a
/// Rust allocation may grow the memory, which would detach a live view
/// before `to_vec` has copied out of it.
fn read(ptr: usize, len: usize) -> Result<Vec<f64>, JsValue> {
    let live: JsValue = view(ptr, len)?.into();
    Ok(Float64Array::new(&live).to_vec())
}

fn memory_bytes() -> Result<f64, JsValue> {
    num(&get(&wasm_memory(), "buffer")?, "byteLength")
}

fn family(name: &str) -> Result<JsValue, JsValue> {
    preset(JsValue::from_str(name), JsValue::UNDEFINED).map_err(fail)
}

fn simulation(scenario: &JsValue, algorithm: &str) -> Result<Simulation, JsValue> {
    Simulation::new(
        scenario.clone(),
        JsValue::from_str(algorithm),
        JsValue::UNDEFINED,
    )
    .map_err(fail)
}

/// Steps until the run finishes (the scenario's own step budget bounds it).
fn finish(sim: &mut Simulation) -> Result<f64, JsValue> {
    let mut total = 0.0;
    while sim.status() == "running" {
        total += sim.step(JsValue::from(10_000.0)).map_err(fail)?;
    }
    Ok(total)
}

#[wasm_bindgen_test]
fn same_trajectory_as_native() -> TestResult {
    let mut sim = simulation(&js(parity::SCENARIO)?, parity::ALGORITHM)?;
    let steps = finish(&mut sim)?;
    assert_eq!(sim.status(), "reached");
    assert_eq!(steps, parity::STEPS as f64);
    let state = sim.state().map_err(fail)?;
    let (x, y) = (num(&state, "x")?, num(&state, "y")?);
    assert!((x - parity::END[0]).abs() < parity::TOLERANCE, "x = {x:?}");
    assert!((y - parity::END[1]).abs() < parity::TOLERANCE, "y = {y:?}");
    let outcome = sim.outcome().map_err(fail)?;
    assert_eq!(num(&outcome, "steps")?, parity::STEPS as f64);
    assert_eq!(num(&outcome, "contacts")?, 0.0);
    assert!((num(&outcome, "path_length")? - parity::PATH_LENGTH).abs() < parity::TOLERANCE);
    // The last recorded sample is the final position.
    let trajectory = read(sim.trajectory_ptr(), sim.trajectory_len())?;
    assert_eq!(trajectory.len(), 2 * sim.len());
    assert_eq!(trajectory[trajectory.len() - 2..], [x, y]);
    Ok(())
}

#[wasm_bindgen_test]
fn bad_input_throws_its_message_and_the_module_keeps_working() -> TestResult {
    let good = family("blocks")?;
    let text = |v: &JsValue| -> Result<String, JsValue> { Ok(String::from(JSON::stringify(v)?)) };
    let good_text = text(&good)?;
    let with = |key: &str, value: JsValue| -> Result<JsValue, JsValue> {
        let copy = js(&good_text)?;
        set(&copy, key, &value)?;
        Ok(copy)
    };
    let cases: Vec<(JsValue, JsValue, JsValue, &str)> = vec![
        (
            js(r#"{"version": 1, "start": [0, 0]}"#)?,
            "munav".into(),
            JsValue::UNDEFINED,
            "missing field `goal`",
        ),
        (
            with("version", 7.into())?,
            "munav".into(),
            JsValue::UNDEFINED,
            "version: unsupported scenario version 7",
        ),
        (
            with("start", xy(f64::NAN, 1.0))?,
            "munav".into(),
            JsValue::UNDEFINED,
            "start[0]: must be a finite number",
        ),
        (
            with("dt", (-1).into())?,
            "bug2-left".into(),
            JsValue::UNDEFINED,
            "dt: must be > 0",
        ),
        (
            with(
                "obstacles",
                js(r#"[{"type": "circle", "center": [3, 3], "radius": -1}]"#)?,
            )?,
            "apf".into(),
            JsValue::UNDEFINED,
            "obstacles[0].radius: must be > 0",
        ),
        (
            with(
                "obstacles",
                js(r#"[{"type": "polygon", "points": [[1, 1], [2, 2]]}]"#)?,
            )?,
            "apf".into(),
            JsValue::UNDEFINED,
            "obstacles[0].points: needs at least 3 points",
        ),
        (
            with("obstacles", js(r#"[{"type": "hexagon"}]"#)?)?,
            "apf".into(),
            JsValue::UNDEFINED,
            "obstacles[0]",
        ),
        (
            good.clone(),
            "dijkstra".into(),
            JsValue::UNDEFINED,
            "algorithm: unknown algorithm \"dijkstra\"",
        ),
        (
            good.clone(),
            JsValue::from_f64(3.0),
            JsValue::UNDEFINED,
            "algorithm: must be a string (got a number)",
        ),
        (
            good.clone(),
            "munav".into(),
            js(r#"{"ul0": 100}"#)?,
            "munav.ul0",
        ),
        (
            good.clone(),
            "munav".into(),
            js(r#"{"k1": "four"}"#)?,
            "munav.k1: must be a number (got \"four\")",
        ),
        (
            good.clone(),
            "munav".into(),
            js(r#"{"rho": 1}"#)?,
            "munav.rho: unknown field",
        ),
        (
            JsValue::from_str("not a scenario"),
            "munav".into(),
            JsValue::UNDEFINED,
            "malformed scenario",
        ),
    ];
    for (scenario, algorithm, params, expected) in cases {
        match Simulation::new(scenario, algorithm, params) {
            Ok(_) => return Err(JsValue::from_str(&format!("no error for {expected:?}"))),
            Err(e) => {
                let got = message(e);
                assert!(got.contains(expected), "expected {expected:?} in {got:?}");
            }
        }
        // The module still works after the throw.
        let mut sim = simulation(&good, "bug2-left")?;
        assert_eq!(sim.step(JsValue::from(5.0)).map_err(fail)?, 5.0);
    }

    let cyclic = js(r#"{"version": 1}"#)?;
    set(&cyclic, "self", &cyclic)?;
    let got = Simulation::new(cyclic, "munav".into(), JsValue::UNDEFINED).map(|_| ());
    assert!(got.is_err_and(|e| message(e).contains("cyclic")));

    for (name, params, expected) in [
        ("nope", JsValue::UNDEFINED, "unknown preset \"nope\""),
        ("blocks", js(r#"{"zz": 1}"#)?, "unknown parameter \"zz\""),
        ("blocks", js(r#"{"n": "x"}"#)?, "blocks.n: must be a number"),
        ("blocks", js(r#"{"n": 1e9}"#)?, "out of range"),
    ] {
        let got = preset(JsValue::from_str(name), params).map(|_| ());
        assert!(
            got.is_err_and(|e| message(e).contains(expected)),
            "preset {name}: expected {expected:?}"
        );
    }

    let mut sim = simulation(&good, "bug2-left")?;
    sim.step(JsValue::from(10.0)).map_err(fail)?;
    let before = text(&sim.scenario().map_err(fail)?)?;
    let start = get(&good, "start")?;
    let edits: Vec<(Result<(), JsError>, &str)> = vec![
        (
            sim.set_start(xy(f64::INFINITY, 0.0)),
            "start[0]: must be a finite number",
        ),
        (
            sim.set_goal("x".into()),
            "goal: must be [x, y], an array of 2 numbers (got \"x\")",
        ),
        (
            sim.set_obstacles(js(&format!(
                r#"[{{"type": "circle", "center": {}, "radius": 1}}]"#,
                text(&start)?
            ))?),
            "start: start position is inside obstacle 0",
        ),
        (
            sim.set_obstacles(JsValue::from_f64(1.0)),
            "obstacles: must be an array (got 1)",
        ),
    ];
    for (result, expected) in edits {
        let got = result.map_or_else(message, |()| "no error".into());
        assert!(got.contains(expected), "expected {expected:?} in {got:?}");
    }
    // Failed edits keep the old world and the run where it was.
    assert_eq!(text(&sim.scenario().map_err(fail)?)?, before);
    assert_eq!(num(&sim.state().map_err(fail)?, "step")?, 10.0);
    for (result, expected) in [
        (
            sim.step(JsValue::from(-1.0)).map(|_| ()),
            "n: must be a number of steps",
        ),
        (
            sim.step(JsValue::from(f64::NAN)).map(|_| ()),
            "n: must be a number of steps",
        ),
        (
            sim.channel_ptr(JsValue::from(99)).map(|_| ()),
            "channel: index 99 out of range",
        ),
        (
            sim.channel_len(JsValue::from(3)).map(|_| ()),
            "channel: index 3 out of range",
        ),
        (
            sim.sample_field(
                js(r#"{"min": [1, 1], "max": [0, 0]}"#)?,
                JsValue::from(3),
                JsValue::from(3),
            )
            .map(|_| ()),
            "bounds: min must be smaller than max",
        ),
        (
            sim.sample_field(
                js(r#"{"min": [0, 0]}"#)?,
                JsValue::from(3),
                JsValue::from(3),
            )
            .map(|_| ()),
            "bounds: missing field `max`",
        ),
        (
            sim.sample_field(
                js(r#"{"min": [-1e300, -1], "max": [1e300, 1]}"#)?,
                JsValue::from(3),
                JsValue::from(3),
            )
            .map(|_| ()),
            "bounds.min: coordinates must be within ±1e9 m (got -1e300)",
        ),
        (
            sim.sample_field(
                js(r#"{"min": [0, 0], "max": [1, 1000000001]}"#)?,
                JsValue::from(3),
                JsValue::from(3),
            )
            .map(|_| ()),
            "bounds.max: coordinates must be within ±1e9 m (got 1000000001)",
        ),
        (
            sim.sample_field(
                js(r#"{"min": [0, 0], "max": [1, 1]}"#)?,
                JsValue::from(0),
                JsValue::from(3),
            )
            .map(|_| ()),
            "cols, rows: must be ≥ 1",
        ),
        (
            sim.sample_field(
                js(r#"{"min": [0, 0], "max": [1, 1]}"#)?,
                JsValue::from(4096),
                JsValue::from(4096),
            )
            .map(|_| ()),
            "cols, rows",
        ),
    ] {
        let got = result.map_or_else(message, |()| "no error".into());
        assert!(got.contains(expected), "expected {expected:?} in {got:?}");
    }
    assert_eq!(sim.step(JsValue::from(1.0)).map_err(fail)?, 1.0);
    Ok(())
}

#[wasm_bindgen_test]
fn validate_scenario_lists_every_problem_and_never_throws() -> TestResult {
    let problems = |v: JsValue| -> Vec<String> {
        validate_scenario(v)
            .iter()
            .map(|m| m.as_string().unwrap_or_default())
            .collect()
    };
    assert!(problems(family("spirals")?).is_empty());
    let bad = js(r#"{"version": 1, "start": [0, 0], "goal": [1, 1],
        "obstacles": [{"type": "circle", "center": [5, 5], "radius": -1}],
        "robot": {"radius": 0, "speed": 1}, "dt": 0}"#)?;
    assert_eq!(
        problems(bad),
        [
            "obstacles[0].radius: must be > 0 (got -1)",
            "robot.radius: must be > 0 (got 0)",
            "dt: must be > 0 (got 0)",
        ]
    );
    let nan = js(r#"{"version": 1, "start": [0, 0], "goal": [1, 1]}"#)?;
    set(&nan, "goal", &xy(1.0, f64::NAN))?;
    assert_eq!(problems(nan), ["goal[1]: must be a finite number"]);
    for garbage in [
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::from_f64(3.0),
        JsValue::from_str("{}"),
        js("[1, 2]")?,
        js("{}")?,
        js(r#"{"version": 2}"#)?,
    ] {
        let found = problems(garbage);
        assert_eq!(found.len(), 1, "{found:?}");
    }
    Ok(())
}

#[wasm_bindgen_test]
fn presets_list_the_twelve_families_and_generate_valid_scenarios() -> TestResult {
    let list = presets().map_err(fail)?;
    let list: Array = list.dyn_into()?;
    let names: Vec<String> = list
        .iter()
        .map(|p| get(&p, "name").map(|n| n.as_string().unwrap_or_default()))
        .collect::<Result<_, _>>()?;
    assert_eq!(
        names,
        [
            "blocks",
            "rooms",
            "spirals",
            "s-shaped",
            "office",
            "cluttered",
            "random",
            "empty",
            "maze",
            "corridor-walkers",
            "revolving-door",
            "kidnap"
        ]
    );
    for p in list.iter() {
        let params: Array = get(&p, "params")?.dyn_into()?;
        for spec in params.iter() {
            for key in ["name", "default", "min", "max", "integer", "doc"] {
                assert!(!get(&spec, key)?.is_undefined(), "{key} missing");
            }
        }
    }
    for name in &names {
        let scenario = family(name)?;
        assert_eq!(validate_scenario(scenario.clone()).length(), 0, "{name}");
        assert_eq!(num(&scenario, "version")?, 1.0);
    }
    // Parameters change the scenario; missing ones take their defaults.
    let three = preset(JsValue::from_str("blocks"), js(r#"{"n": 3}"#)?).map_err(fail)?;
    let five = preset(JsValue::from_str("blocks"), js(r#"{"n": 5}"#)?).map_err(fail)?;
    let count = |s: &JsValue| -> Result<u32, JsValue> {
        Ok(get(s, "obstacles")?.dyn_into::<Array>()?.length())
    };
    assert!(count(&five)? > count(&three)?);
    assert!(!version().is_empty());
    Ok(())
}

#[wasm_bindgen_test]
fn views_stay_correct_after_memory_grows() -> TestResult {
    let mut sim = simulation(&family("blocks")?, "bug2-left")?;
    sim.step(JsValue::from(200.0)).map_err(fail)?;
    let early_view = view(sim.trajectory_ptr(), sim.trajectory_len())?;
    let early = Float64Array::new(early_view.as_ref()).to_vec();
    let early_steps = read(sim.steps_ptr(), sim.steps_len())?;
    assert_eq!(early.len(), 2 * sim.len());
    assert_eq!(early_steps.len(), sim.len());
    let bytes_before = memory_bytes()?;

    // A long run of another simulation in between, then enough live data
    // to force the memory to grow whatever the allocator had in reserve.
    let mut long = simulation(&family("spirals")?, "apf")?;
    long.step(JsValue::from(50_000.0)).map_err(fail)?;
    let ballast = vec![1u8; 64 << 20];
    assert!(memory_bytes()? > bytes_before, "memory did not grow");
    assert_eq!(early_view.length(), 0, "the old view should be detached");

    // A view rebuilt from the pointers reads the same samples.
    let again = read(sim.trajectory_ptr(), sim.trajectory_len())?;
    assert_eq!(again, early);
    assert_eq!(read(sim.steps_ptr(), sim.steps_len())?, early_steps);

    // And keeps tracking the run as it goes on.
    sim.step(JsValue::from(300.0)).map_err(fail)?;
    let trajectory = read(sim.trajectory_ptr(), sim.trajectory_len())?;
    let state = sim.state().map_err(fail)?;
    let n = trajectory.len();
    assert_eq!(trajectory[n - 2..], [num(&state, "x")?, num(&state, "y")?]);
    assert_eq!(trajectory[..early.len()], early[..]);
    let names = sim.channels();
    let telemetry = get(&state, "telemetry")?;
    for (i, name) in names.iter().enumerate() {
        let channel = view(
            sim.channel_ptr(JsValue::from(i)).map_err(fail)?,
            sim.channel_len(JsValue::from(i)).map_err(fail)?,
        )?;
        assert_eq!(channel.length() as usize, sim.len());
        let last = channel.get_index(channel.length() - 1);
        let current = num(&telemetry, name)?;
        assert!(
            last == current || (last.is_nan() && current.is_nan()),
            "{name}: {last} vs {current}"
        );
    }
    drop(ballast);
    Ok(())
}

#[wasm_bindgen_test]
fn munav_and_bug2_reach_the_goal_on_two_families() -> TestResult {
    for name in ["blocks", "office"] {
        let scenario = family(name)?;
        for algorithm in ["munav", "bug2-left", "bug2-right"] {
            let mut sim = simulation(&scenario, algorithm)?;
            finish(&mut sim)?;
            let outcome = sim.outcome().map_err(fail)?;
            assert_eq!(
                sim.status(),
                "reached",
                "{name} {algorithm}: {:?}",
                JSON::stringify(&outcome)
            );
            assert_eq!(get(&outcome, "reached")?, JsValue::TRUE);
            assert_eq!(num(&outcome, "contacts")?, 0.0, "{name} {algorithm}");
            assert_eq!(sim.algorithm(), algorithm);
        }
    }
    Ok(())
}

#[wasm_bindgen_test]
fn state_reports_pose_percept_and_every_channel() -> TestResult {
    let mut sim = simulation(&family("blocks")?, "munav")?;
    let channels = sim.channels();
    for name in ["U", "UL", "alpha_hat", "alpha", "alpha_ub", "beta", "mode"] {
        assert!(channels.iter().any(|c| c == name), "{name} in {channels:?}");
    }
    sim.step(JsValue::from(50.0)).map_err(fail)?;
    let state = sim.state().map_err(fail)?;
    assert_eq!(num(&state, "step")?, 50.0);
    assert_eq!(
        get(&state, "status")?.as_string().as_deref(),
        Some("running")
    );
    let g: Array = get(&state, "goal_bearing")?.dyn_into()?;
    let (gx, gy) = (
        g.get(0).as_f64().unwrap_or(f64::NAN),
        g.get(1).as_f64().unwrap_or(f64::NAN),
    );
    assert!(
        (munav::math::hypot(gx, gy) - 1.0).abs() < 1e-9,
        "unit goal bearing"
    );
    let obstacle = get(&state, "obstacle")?;
    assert!(obstacle.is_null() || Array::is_array(&obstacle));
    let telemetry = get(&state, "telemetry")?;
    let keys: Vec<String> = js_sys::Object::keys(telemetry.unchecked_ref::<js_sys::Object>())
        .iter()
        .map(|k| k.as_string().unwrap_or_default())
        .collect();
    assert_eq!(keys, channels, "telemetry in channel order");
    assert_eq!(num(&state, "mode")?, num(&telemetry, "mode")?);

    // Editing: moving the goal resets the run; reset() starts over.
    let goal = get(&sim.scenario().map_err(fail)?, "goal")?;
    let gx = get(&goal, "0")?.as_f64().unwrap_or(f64::NAN);
    let gy = get(&goal, "1")?.as_f64().unwrap_or(f64::NAN);
    sim.set_goal(xy(gx, gy - 0.5)).map_err(fail)?;
    assert_eq!(num(&sim.state().map_err(fail)?, "step")?, 0.0);
    let moved = get(&sim.scenario().map_err(fail)?, "goal")?;
    assert_eq!(get(&moved, "1")?.as_f64(), Some(gy - 0.5));
    sim.step(JsValue::from(20.0)).map_err(fail)?;
    sim.reset();
    assert_eq!(num(&sim.state().map_err(fail)?, "step")?, 0.0);
    assert_eq!(sim.len(), 1);
    sim.set_obstacles(Array::new().into()).map_err(fail)?;
    finish(&mut sim)?;
    assert_eq!(sim.status(), "reached");
    Ok(())
}

#[wasm_bindgen_test]
fn sample_field_is_the_potential_at_cell_centres() -> TestResult {
    // One disc of radius 1 at (5, 5); ρmax = 2 via the params object.
    let scenario = js(r#"{"version": 1, "start": [1, 5], "goal": [9, 5],
        "obstacles": [{"type": "circle", "center": [5, 5], "radius": 1}]}"#)?;
    let sim = Simulation::new(scenario, "munav".into(), js(r#"{"rho_max": 2}"#)?).map_err(fail)?;
    // 10 × 1 cells over x ∈ [0, 10], y ∈ [4.5, 5.5]: centres at x = 0.5, 1.5, …
    let field = sim
        .sample_field(
            js(r#"{"min": [0, 4.5], "max": [10, 5.5]}"#)?,
            JsValue::from(10),
            JsValue::from(1),
        )
        .map_err(fail)?;
    assert_eq!(num(&field, "cols")?, 10.0);
    assert_eq!(num(&field, "rows")?, 1.0);
    assert_eq!(num(&field, "rho_max")?, 2.0);
    assert_eq!(num(&field, "ul")?, 1.0, "UL0 before the first step");
    let values: Float64Array = get(&field, "values")?.dyn_into()?;
    let values = values.to_vec();
    assert_eq!(values.len(), 10);
    let u = |rho: f64| (1.0 / rho - 1.0 / 2.0).powi(2);
    // x = 2.5: ρ = 1.5; x = 3.5: ρ = 0.5; x = 4.5, 5.5: inside; x = 6.5: ρ = 0.5.
    assert_eq!(values[0], 0.0);
    assert!((values[2] - u(1.5)).abs() < 1e-12, "{}", values[2]);
    assert!((values[3] - u(0.5)).abs() < 1e-12, "{}", values[3]);
    assert_eq!(values[4], f64::INFINITY);
    assert_eq!(values[5], f64::INFINITY);
    assert!((values[6] - u(0.5)).abs() < 1e-12, "{}", values[6]);
    assert_eq!(values[9], 0.0);
    // At the bounds' limit (±1e9 m) every value is still a number (each
    // centre is beyond ρmax: 0). Bounds past it, such as ±1e300 m, whose
    // values were Infinity or NaN, are refused.
    let far = sim
        .sample_field(
            js(r#"{"min": [-1e9, -1e9], "max": [1e9, 1e9]}"#)?,
            JsValue::from(3),
            JsValue::from(3),
        )
        .map_err(fail)?;
    let far: Float64Array = get(&far, "values")?.dyn_into()?;
    assert_eq!(far.to_vec(), [0.0; 9]);
    // Rows go up from min y.
    let field = sim
        .sample_field(
            js(r#"{"min": [4.5, 2], "max": [5.5, 8]}"#)?,
            JsValue::from(1),
            JsValue::from(6),
        )
        .map_err(fail)?;
    let column: Float64Array = get(&field, "values")?.dyn_into()?;
    let column = column.to_vec();
    assert!((column[0] - u(1.5)).abs() < 1e-12);
    assert!((column[1] - u(0.5)).abs() < 1e-12);
    assert_eq!(column[2], f64::INFINITY);
    Ok(())
}

#[wasm_bindgen_test]
fn freeing_many_simulations_does_not_grow_memory() -> TestResult {
    let scenario = family("rooms")?;
    let round = || -> TestResult {
        for algorithm in ["munav", "bug2-left", "bug2-right", "apf"] {
            let mut sim = simulation(&scenario, algorithm)?;
            sim.step(JsValue::from(100.0)).map_err(fail)?;
            sim.state().map_err(fail)?;
            // Dropping is what `sim.free()` does from JavaScript.
            drop(sim);
        }
        Ok(())
    };
    for _ in 0..3 {
        round()?;
    }
    let before = memory_bytes()?;
    for _ in 0..50 {
        round()?;
    }
    assert_eq!(memory_bytes()?, before);
    Ok(())
}

#[wasm_bindgen_test]
fn munav_defaults_are_the_cores() -> TestResult {
    let defaults = munav_defaults().map_err(fail)?;
    let core = munav::control::munav::Params::default();
    for (key, value) in [
        ("rho_max", core.rho_max),
        ("ul0", core.ul0),
        ("ul_max", core.ul_max),
        ("lambda1", core.lambda1),
        ("lambda2", core.lambda2),
        ("k1", core.k1),
        ("k_gain", core.k_gain),
        ("epsilon", core.epsilon),
        ("v_ref", core.v_ref),
    ] {
        assert_eq!(num(&defaults, key)?, value, "{key}");
    }
    Ok(())
}

/// A dynamic world through the JavaScript API: a walker on a waypoint loop,
/// live edits while the run plays (drag, replace, push), what a page draws
/// (`obstaclesNow`, `dynamicObstacles`, `motionPaths`), and the run going
/// on to `reached`.
#[wasm_bindgen_test]
fn live_edits_and_drawing_in_a_dynamic_world() -> TestResult {
    let scenario = js(r#"{
      "version": 1, "start": [1, 4], "goal": [11, 4],
      "bounds": { "min": [0, 0], "max": [12, 8] },
      "obstacles": [
        { "type": "rect", "min": [4, 6], "max": [5, 7] },
        { "type": "circle", "center": [6, 1], "radius": 0.4,
          "motion": { "type": "waypoints", "points": [[6, 1], [6, 7]], "speed": 0.5 } }
      ],
      "events": [ { "when": { "time": 1 }, "do": { "type": "add_obstacle",
        "obstacle": { "type": "circle", "center": [9, 7], "radius": 0.3 } } } ]
    }"#)?;
    let mut sim = simulation(&scenario, "munav")?;
    let dynamic: Vec<u32> = sim.dynamic_obstacles();
    assert_eq!(dynamic, vec![1, 2]);
    let now = Array::from(&sim.obstacles_now().map_err(fail)?);
    assert_eq!(now.length(), 3);
    assert!(now.get(2).is_null(), "not added yet");
    sim.step(JsValue::from(40.0)).map_err(fail)?;
    assert!((sim.time() - 2.0).abs() < 1e-12);
    let now = Array::from(&sim.obstacles_now().map_err(fail)?);
    assert!(!now.get(2).is_null(), "added at t = 1");
    // The walker moved 1 m up its loop.
    let walker = sim.obstacle_now(JsValue::from(1.0)).map_err(fail)?;
    let center = Array::from(&get(&walker, "center")?);
    assert!((center.get(1).as_f64().unwrap_or(f64::NAN) - 2.0).abs() < 1e-9);
    assert!(
        get(&walker, "motion")?.is_undefined(),
        "no motion key in what is drawn"
    );
    // Replay: the world as at earlier steps (the disc is added at the end of step 20, t = 1 s).
    let then = Array::from(&sim.obstacles_at(JsValue::from(19.0)).map_err(fail)?);
    assert_eq!(then.length(), 3);
    assert!(then.get(2).is_null(), "not added by step 19");
    let then = Array::from(&sim.obstacles_at(JsValue::from(20.0)).map_err(fail)?);
    assert!(!then.get(2).is_null(), "added at step 20");
    let walker_then = sim
        .obstacle_at(JsValue::from(1.0), JsValue::from(10.0))
        .map_err(fail)?;
    let c = Array::from(&get(&walker_then, "center")?);
    assert!((c.get(1).as_f64().unwrap_or(f64::NAN) - 1.25).abs() < 1e-9);
    assert_eq!(
        JSON::stringify(&sim.goal_at(JsValue::from(5.0)).map_err(fail)?)?,
        "[11,4]"
    );
    let e = message(sim.obstacles_at(JsValue::from(-1.0)).unwrap_err());
    assert!(e.starts_with("step:"), "{e}");
    let e = message(
        sim.obstacle_at(JsValue::from(1.0), JsValue::from(0.5))
            .unwrap_err(),
    );
    assert!(e.starts_with("step:"), "{e}");
    let e = message(sim.goal_at(JsValue::from_str("3")).unwrap_err());
    assert!(e.starts_with("step:"), "{e}");
    let paths = Array::from(&sim.motion_paths().map_err(fail)?);
    assert!(paths.get(0).is_null());
    assert_eq!(Array::from(&paths.get(1)).length(), 6, "the loop: 3 points");
    // Drag the static rectangle, replace the walker, push the robot.
    sim.move_obstacle(JsValue::from(0.0), JsValue::from(1.0), JsValue::from(-0.5))
        .map_err(fail)?;
    let rect = sim.obstacle_now(JsValue::from(0.0)).map_err(fail)?;
    assert_eq!(JSON::stringify(&get(&rect, "min")?)?, "[5,5.5]");
    let edited = js(r#"{ "type": "circle", "center": [8, 1], "radius": 0.3,
        "motion": { "type": "oscillate", "direction": [0, 1], "amplitude": 1, "period": 6 } }"#)?;
    sim.set_obstacle(JsValue::from(1.0), edited).map_err(fail)?;
    let before = num(&sim.state().map_err(fail)?, "y")?;
    sim.push_robot(JsValue::from(0.0), JsValue::from(0.5))
        .map_err(fail)?;
    let after = num(&sim.state().map_err(fail)?, "y")?;
    assert!((after - before - 0.5).abs() < 1e-9, "{before} → {after}");
    // Errors name the field and change nothing.
    let bad = js(r#"{ "type": "circle", "center": [8, 1], "radius": 0.3,
        "motion": { "type": "rotate", "center": [0, 0], "rate": 0 } }"#)?;
    let e = message(sim.set_obstacle(JsValue::from(1.0), bad).unwrap_err());
    assert!(e.starts_with("obstacles[1].motion.rate:"), "{e}");
    let e = message(
        sim.set_obstacle(JsValue::from(1.0), js("[1]")?)
            .unwrap_err(),
    );
    assert!(e.contains("obstacles[1]"), "{e}");
    let e = message(
        sim.set_obstacle(
            JsValue::from(1.0),
            js(r#"{ "type": "circle", "center": [1, 1], "radius": 1, "spin": 1 }"#)?,
        )
        .unwrap_err(),
    );
    assert!(e.starts_with("malformed scenario: obstacles[1]"), "{e}");
    let e = message(
        sim.move_obstacle(JsValue::from(9.0), JsValue::from(1.0), JsValue::from(0.0))
            .unwrap_err(),
    );
    assert!(e.starts_with("index:"), "{e}");
    let e = message(
        sim.push_robot(JsValue::from(f64::NAN), JsValue::from(0.0))
            .unwrap_err(),
    );
    assert!(e.starts_with("dx:"), "{e}");
    // Each shift argument is named: not finite, or beyond the coordinate limit.
    let e = message(
        sim.move_obstacle(
            JsValue::from(0.0),
            JsValue::from(0.0),
            JsValue::from(f64::INFINITY),
        )
        .unwrap_err(),
    );
    assert!(e.starts_with("dy:"), "{e}");
    let e = message(
        sim.push_robot(JsValue::from(0.0), JsValue::from(2e6))
            .unwrap_err(),
    );
    assert!(e.starts_with("dy:") && e.contains("1e6"), "{e}");
    let e = message(
        sim.push_robot(JsValue::from_str("1"), JsValue::from(0.0))
            .unwrap_err(),
    );
    assert!(e.starts_with("dx:"), "{e}");
    // The scenario keeps the edits; the run goes on to the goal.
    let kept = sim.scenario().map_err(fail)?;
    let motion = get(&Array::from(&get(&kept, "obstacles")?).get(1), "motion")?;
    assert_eq!(
        get(&motion, "type")?.as_string().as_deref(),
        Some("oscillate")
    );
    finish(&mut sim)?;
    assert_eq!(sim.status(), "reached");
    let outcome = sim.outcome().map_err(fail)?;
    assert_eq!(num(&outcome, "contacts")?, 0.0);
    assert!(num(&outcome, "obstacle_contacts")?.is_finite());
    let state = sim.state().map_err(fail)?;
    assert_eq!(JSON::stringify(&get(&state, "goal")?)?, "[11,4]");
    Ok(())
}
