//! Hostile JavaScript values against the wasm API (issue 11, items 1–2):
//! wrong argument types, getters and proxies that throw, revoked proxies,
//! huge and sparse arrays. Every call returns an `Error` naming the
//! argument or field, nothing traps, and a `Simulation` stays usable after
//! a failed call.
//!
//! Run with
//! `CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner scripts/wasm-cargo.sh test --test wasm_hostile`
//! (part of `make test`).

#![cfg(all(target_arch = "wasm32", feature = "wasm-core"))]

use js_sys::{Array, Function, JSON};
use munav::wasm::{Simulation, preset, validate_scenario};
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

type TestResult = Result<(), JsValue>;

/// The value of a JavaScript expression.
fn eval(expr: &str) -> Result<JsValue, JsValue> {
    Function::new_no_args(&format!("return ({expr});")).call0(&JsValue::UNDEFINED)
}

fn message(e: JsError) -> String {
    JsValue::from(e)
        .dyn_into::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_default()
}

/// `result` is an error whose one-line message contains `needle`.
fn refused<T>(result: Result<T, JsError>, needle: &str, what: &str) -> TestResult {
    match result {
        Ok(_) => Err(JsValue::from_str(&format!("{what}: accepted"))),
        Err(e) => {
            let m = message(e);
            if m.contains(needle) && !m.contains('\n') {
                Ok(())
            } else {
                Err(JsValue::from_str(&format!(
                    "{what}: {needle:?} not in {m:?}"
                )))
            }
        }
    }
}

const GOOD: &str = r#"{"version": 1, "start": [0, 0], "goal": [5, 0],
    "obstacles": [{"type": "circle", "center": [2.5, 1.5], "radius": 0.5}]}"#;

fn good_sim() -> Result<Simulation, JsValue> {
    Simulation::new(
        JSON::parse(GOOD)?,
        JsValue::from_str("munav"),
        JsValue::UNDEFINED,
    )
    .map_err(JsValue::from)
}

/// Values of every wrong type.
const WRONG: [&str; 8] = [
    "5",
    "true",
    "({})",
    "Symbol('s')",
    "null",
    "undefined",
    "10n",
    "(() => 1)",
];

#[wasm_bindgen_test]
fn preset_checks_its_name_argument() -> TestResult {
    for expr in WRONG {
        refused(preset(eval(expr)?, JsValue::UNDEFINED), "name", expr)?;
    }
    refused(
        preset(JsValue::from_str(&"x".repeat(100_000)), JsValue::UNDEFINED),
        "name",
        "a long name",
    )?;
    // Still works.
    preset(JsValue::from_str("blocks"), JsValue::UNDEFINED).map_err(JsValue::from)?;
    Ok(())
}

#[wasm_bindgen_test]
fn constructor_and_methods_check_their_arguments() -> TestResult {
    let scenario = JSON::parse(GOOD)?;
    for expr in WRONG {
        refused(
            Simulation::new(scenario.clone(), eval(expr)?, JsValue::UNDEFINED),
            "algorithm",
            expr,
        )?;
    }
    let mut sim = good_sim()?;
    for expr in ["'5'", "Symbol()", "null", "({})", "10n"] {
        refused(sim.step(eval(expr)?), "n", expr)?;
        refused(sim.channel_ptr(eval(expr)?), "i", expr)?;
        refused(sim.channel_len(eval(expr)?), "i", expr)?;
        let bounds = eval("({min: [0, 0], max: [1, 1]})")?;
        refused(
            sim.sample_field(bounds.clone(), eval(expr)?, JsValue::from(3)),
            "cols",
            expr,
        )?;
        refused(
            sim.sample_field(bounds, JsValue::from(3), eval(expr)?),
            "rows",
            expr,
        )?;
    }
    refused(sim.channel_ptr(JsValue::from(-1)), "i", "-1")?;
    refused(sim.channel_ptr(JsValue::from(1.5)), "i", "1.5")?;
    refused(
        sim.channel_ptr(JsValue::from(f64::INFINITY)),
        "(got Infinity)",
        "Infinity",
    )?;
    refused(
        sim.channel_ptr(JsValue::from(1e300)),
        "(got 1e300)",
        "1e300",
    )?;
    // setRecording took any value and read its truthiness: a string
    // "false" turned the recorder on. Now only a boolean.
    for expr in ["'false'", "0", "null", "undefined", "({})"] {
        refused(
            sim.set_recording(eval(expr)?),
            "on: must be true or false",
            expr,
        )?;
    }
    sim.set_recording(JsValue::FALSE).map_err(JsValue::from)?;
    let before = sim.len();
    sim.step(JsValue::from(3)).map_err(JsValue::from)?;
    assert_eq!(sim.len(), before, "recorder off: no samples");
    sim.set_recording(JsValue::TRUE).map_err(JsValue::from)?;
    // undefined is the default step count.
    assert_eq!(sim.step(JsValue::UNDEFINED).map_err(JsValue::from)?, 1.0);
    Ok(())
}

/// A scenario whose `field` getter throws.
fn throwing(field: &str) -> String {
    format!(
        "{{version: 1, start: [0, 0], goal: [5, 0], get {field}() {{ throw new Error('boom\\nline two'); }}}}"
    )
}

#[wasm_bindgen_test]
fn throwing_getters_become_errors_and_the_simulation_stays_usable() -> TestResult {
    let mut sim = good_sim()?;
    for round in 0..300 {
        let hostile = eval(&throwing("obstacles"))?;
        refused(
            Simulation::new(hostile, JsValue::from_str("munav"), JsValue::UNDEFINED),
            "obstacles: reading it threw: boom\\nline two",
            "constructor",
        )?;
        let obstacles = eval("[{type: 'circle', center: [1, 1], get radius() { throw 7; }}]")?;
        refused(
            sim.set_obstacles(obstacles),
            "obstacles[0].radius: reading it threw",
            "setObstacles",
        )?;
        refused(
            sim.set_goal(eval(
                "new Proxy([], { get() { throw new Error('trap'); } })",
            )?),
            "goal",
            "setGoal proxy",
        )?;
        if round % 100 == 0 {
            sim.step(JsValue::from(5)).map_err(JsValue::from)?;
        }
    }
    // The simulation still steps and still takes a valid edit.
    sim.set_goal(eval("[6, 0]")?).map_err(JsValue::from)?;
    let done = sim.step(JsValue::from(10)).map_err(JsValue::from)?;
    assert_eq!(done, 10.0);
    Ok(())
}

#[wasm_bindgen_test]
fn validate_scenario_never_throws_and_never_runs_long() -> TestResult {
    let cases = [
        (
            "({version: 1, start: [0, 0], goal: [5, 0], obstacles: new Array(2 ** 32 - 1)})",
            "obstacles",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], obstacles: new Array(1e7)})",
            "obstacles",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], obstacles: [,,]})",
            "obstacles[0]",
        ),
        (
            "new Proxy({}, { ownKeys() { throw new Error('keys'); } })",
            "keys",
        ),
        (
            "(() => { const r = Proxy.revocable({}, {}); r.revoke(); return r.proxy; })()",
            "threw",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], obstacles: (() => { const r = Proxy.revocable([], {}); r.revoke(); return r.proxy; })()})",
            "obstacles",
        ),
        (&throwing("start"), "start: reading it threw"),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], seed: 10n})",
            "seed",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], [Symbol('k')]: 1, robot: Symbol()})",
            "robot",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], robot: () => 1})",
            "robot",
        ),
        ("[1, [0, 0], [5, 0]]", "must be an object"),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], bounds: [[-1, -1], [9, 9]]})",
            "bounds: must be an object",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], ['k\\n'.repeat(1000)]: 1})",
            "\\n",
        ),
        (
            "(() => { const o = {version: 1, start: [0, 0], goal: [5, 0]}; o.self = o; return o; })()",
            "nested",
        ),
        (
            "({version: 1, start: [0, 0], goal: [5, 0], obstacles: [{type: 'x'.repeat(5e6)}]})",
            "string of",
        ),
        // A 1024 × 1024 grid of isolated dots: 1 310 720 primitives, refused
        // by counting them (docs/LIMITS.md), before a world is built.
        (
            "({version: 1, start: [-5, -5], goal: [-5, -1], obstacles: [{type: 'grid', origin: [0, 0], resolution: 0.1, width: 1024, height: 1024, cells: btoa(('U'.repeat(128) + '\\0'.repeat(128)).repeat(512))}]})",
            "obstacles[0].cells: the grid's boundary and interior make 1310720 primitives",
        ),
    ];
    for (expr, needle) in cases {
        let started = js_sys::Date::now();
        let messages: Array = validate_scenario(eval(expr)?);
        let elapsed = js_sys::Date::now() - started;
        let text: Vec<String> = messages.iter().filter_map(|m| m.as_string()).collect();
        if text.is_empty() || !text.iter().any(|m| m.contains(needle)) {
            return Err(JsValue::from_str(&format!(
                "{expr}: {needle:?} not in {text:?}"
            )));
        }
        if text
            .iter()
            .any(|m| m.contains('\n') || m.chars().count() > 700)
        {
            return Err(JsValue::from_str(&format!(
                "{expr}: not one line: {text:?}"
            )));
        }
        if elapsed > 6000.0 {
            return Err(JsValue::from_str(&format!("{expr}: {elapsed} ms")));
        }
    }
    Ok(())
}

/// A 20 000-vertex polygon (the per-polygon limit) of spikes, the R-tree's
/// bad case, validated from a JavaScript object: measured in this (debug)
/// wasm build and bounded loosely; docs/LIMITS.md quotes the number.
#[wasm_bindgen_test]
fn a_polygon_at_the_vertex_limit_validates_in_bounded_time() -> TestResult {
    let scenario = eval(
        "(() => { const n = 20000, points = [];
           for (let k = 0; k < n; k++) {
             const a = 2 * Math.PI * k / n, r = k % 2 ? 10 : 20;
             points.push([r * Math.cos(a), r * Math.sin(a)]);
           }
           return {version: 1, start: [-100, -100], goal: [-90, -100],
                   obstacles: [{type: 'polygon', points}]}; })()",
    )?;
    let started = js_sys::Date::now();
    let messages = validate_scenario(scenario.clone());
    let validate = js_sys::Date::now() - started;
    let started = js_sys::Date::now();
    let sim = Simulation::new(scenario, JsValue::from_str("munav"), JsValue::UNDEFINED);
    let build = js_sys::Date::now() - started;
    web_sys_log(&format!(
        "20 000-vertex star: validateScenario {validate:.0} ms, new Simulation {build:.0} ms (debug wasm)"
    ));
    if messages.length() != 0 || sim.is_err() {
        return Err(JsValue::from_str("the star is refused"));
    }
    // A guard against runs of minutes (debug wasm, possibly a loaded
    // machine), not a speed measurement.
    if validate > 45_000.0 || build > 45_000.0 {
        return Err(JsValue::from_str(&format!("{validate} ms, {build} ms")));
    }
    Ok(())
}

fn web_sys_log(text: &str) {
    wasm_bindgen_test::console_log!("{}", text);
}

/// `step(1e12)` returns after a bounded chunk, not at the end of the run:
/// with 10⁷ steps allowed and a far goal it ran every one of them in one
/// call (2 s in the release module, minutes in this debug build; hours on a
/// world whose steps take a millisecond). The steps are the same however
/// the calls split them, and the next call goes on.
#[wasm_bindgen_test]
fn a_huge_step_count_returns_after_a_bounded_chunk() -> TestResult {
    let far = r#"{"version": 1, "start": [0, 0], "goal": [999999, 0], "max_steps": 10000000}"#;
    let make = || {
        Simulation::new(
            JSON::parse(far)?,
            JsValue::from_str("munav"),
            JsValue::UNDEFINED,
        )
        .map_err(JsValue::from)
    };
    let mut sim = make()?;
    sim.set_recording(JsValue::FALSE).map_err(JsValue::from)?;
    let started = js_sys::Date::now();
    let done = sim.step(JsValue::from(1e12)).map_err(JsValue::from)?;
    let elapsed = js_sys::Date::now() - started;
    web_sys_log(&format!(
        "step(1e12): {done} steps in {elapsed:.0} ms (debug wasm)"
    ));
    if sim.status() != "running" || !(1.0..1e7).contains(&done) {
        return Err(JsValue::from_str(&format!(
            "step(1e12) did {done} steps, status {}",
            sim.status()
        )));
    }
    // About 1 s, plus up to 64 steps; loosely, for a loaded machine.
    if elapsed > 20_000.0 {
        return Err(JsValue::from_str(&format!("step(1e12) took {elapsed} ms")));
    }
    let more = sim.step(JsValue::from(1e12)).map_err(JsValue::from)?;
    if more < 1.0 {
        return Err(JsValue::from_str("the next call did no step"));
    }
    // The same run in calls of 100 steps (never timed) is at the same place.
    let mut other = make()?;
    other.set_recording(JsValue::FALSE).map_err(JsValue::from)?;
    let total = done + more;
    let mut k = 0.0;
    while k < total {
        k += other
            .step(JsValue::from((total - k).min(100.0)))
            .map_err(JsValue::from)?;
    }
    let (a, b) = (
        sim.state().map_err(JsValue::from)?,
        other.state().map_err(JsValue::from)?,
    );
    if JSON::stringify(&a)? != JSON::stringify(&b)? {
        return Err(JsValue::from_str("a different state after the same steps"));
    }
    Ok(())
}

/// A whole scenario that is NaN, Infinity, a BigInt, a Symbol or a
/// function is refused as the other non-objects are, by
/// `new Simulation`, `validateScenario` and (in the maps module)
/// `shortestLength`: `new Simulation(NaN)` said "value: must be a finite
/// number", and a BigInt "malformed scenario: must be JSON data (…)",
/// neither naming the scenario.
#[wasm_bindgen_test]
fn a_scenario_that_is_not_an_object_is_named() -> TestResult {
    for (expr, kind) in [
        ("NaN", "a number"),
        ("-Infinity", "a number"),
        ("10n", "a BigInt"),
        ("Symbol('s')", "a Symbol"),
        ("(() => 1)", "a function"),
        ("5", "a number"),
    ] {
        let want = format!("malformed scenario: the scenario must be an object (got {kind})");
        refused(
            Simulation::new(eval(expr)?, JsValue::from_str("munav"), JsValue::UNDEFINED),
            &want,
            expr,
        )?;
        let messages = validate_scenario(eval(expr)?);
        let first = messages.get(0).as_string().unwrap_or_default();
        if messages.length() != 1 || first != want {
            return Err(JsValue::from_str(&format!("{expr}: {first:?}")));
        }
    }
    Ok(())
}

/// A getter that frees the simulation whose call reads it: `free()` throws
/// (the call holds the simulation), the call refuses the obstacle, and the
/// simulation is freed when the call returns, not leaked (wasm-bindgen
/// 0.2.130's handles count the call's borrow; docs/JS_API.md): 40 such
/// simulations of 2 000 discs (≈ 0.5 MB each) leave the memory as it was.
/// A getter that steps it gets wasm-bindgen's aliasing error.
#[wasm_bindgen_test]
fn a_getter_that_frees_its_simulation_frees_it_once_the_call_returns() -> TestResult {
    let scenario = "({version: 1, start: [0, 0], goal: [5, 0], obstacles: Array.from({length: 2000}, (_, i) => ({type: 'circle', center: [10 + i % 50, 10 + Math.floor(i / 50)], radius: 0.2}))})";
    let edit = Function::new_with_args(
        "sim, reenter",
        "const o = {type: 'circle', center: [3, 3]};
         let inner = '';
         Object.defineProperty(o, 'radius', {enumerable: true, get() {
             try { reenter(sim); } catch (e) { inner = e.message; }
             return 0.5;
         }});
         let outer = '';
         try { sim.setObstacles([o]); } catch (e) { outer = e.message; }
         let after = '';
         try { sim.step(1); } catch (e) { after = e.message; }
         return [inner, outer, after];",
    );
    let free = eval("(sim) => sim.free()")?;
    let step = eval("(sim) => sim.step(1)")?;
    let run = |reenter: &JsValue| -> Result<Vec<String>, JsValue> {
        let sim = Simulation::new(
            eval(scenario)?,
            JsValue::from_str("munav"),
            JsValue::UNDEFINED,
        )
        .map_err(JsValue::from)?;
        let out: Array = edit
            .call2(&JsValue::UNDEFINED, &JsValue::from(sim), reenter)?
            .into();
        Ok(out
            .iter()
            .map(|m| m.as_string().unwrap_or_default())
            .collect())
    };
    let stepped = run(&step)?;
    if !(stepped[0].contains("recursive use of an object")
        && stepped[1].is_empty()
        && stepped[2].is_empty())
    {
        return Err(JsValue::from_str(&format!(
            "a getter that steps: {stepped:?}"
        )));
    }
    let memory = || {
        wasm_bindgen::memory()
            .dyn_into::<js_sys::WebAssembly::Memory>()
            .map(|m| {
                m.buffer()
                    .dyn_into::<js_sys::ArrayBuffer>()
                    .map(|b| b.byte_length())
            })
    };
    let before = memory()??;
    for _ in 0..40 {
        let freed = run(&free)?;
        // A later call throws: `null pointer passed to rust` (release
        // glue) or `Attempt to use a moved value` (this debug glue).
        if !(freed[0] == "attempted to take ownership of Rust value while it was borrowed"
            && freed[1].is_empty()
            && !freed[2].is_empty())
        {
            return Err(JsValue::from_str(&format!(
                "a getter that frees: {freed:?}"
            )));
        }
    }
    let grown = memory()?? - before;
    if grown > 4 << 20 {
        return Err(JsValue::from_str(&format!(
            "the memory grew by {grown} bytes: the freed simulations leaked"
        )));
    }
    Ok(())
}

/// The scenario's lists are refused by their length, before their items
/// are read, with the message a text gets natively (`Scenario::from_json`,
/// tests/limits.rs): 300 000 events were read until the values ran out
/// (`events[124999].do.by[0]: more than 1000000 values in all`).
#[wasm_bindgen_test]
fn the_lists_are_refused_by_their_length_as_in_a_text() -> TestResult {
    let event = "({when: {time: 1}, do: {type: 'push', by: [0.1, 0]}})";
    let circle = "({type: 'circle', center: [100, 100], radius: -1})";
    for (key, item, n, want) in [
        (
            "events",
            event,
            300_000,
            "events: too many events (300000; at most 1000)",
        ),
        (
            "obstacles",
            circle,
            300_000,
            "obstacles: too many obstacles (300000; at most 10000)",
        ),
    ] {
        let scenario = eval(&format!(
            "{{version: 1, start: [0, 0], goal: [5, 0], {key}: Array.from({{length: {n}}}, () => {item})}}"
        ))?;
        refused(
            Simulation::new(
                scenario.clone(),
                JsValue::from_str("munav"),
                JsValue::UNDEFINED,
            ),
            want,
            key,
        )?;
        let messages = validate_scenario(scenario);
        let first = messages.get(0).as_string().unwrap_or_default();
        if first != want {
            return Err(JsValue::from_str(&format!("{key}: {first:?}")));
        }
        let native = match munav::Scenario::from_json(&String::from(JSON::stringify(&eval(
            &format!(
                "{{version: 1, start: [0, 0], goal: [5, 0], {key}: Array.from({{length: {n}}}, () => {item})}}"
            ),
        )?)?)) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        };
        if native != want {
            return Err(JsValue::from_str(&format!("{key}, from text: {native:?}")));
        }
    }
    Ok(())
}

/// A call of fewer steps than the clock's period is bounded too when each
/// step is slow: tangent-bug's 37 rays through a knot of 60 000 wall
/// vertices within its 1000 m range take milliseconds per step (a knot of
/// 10 000 took 3.7 ms in the release module before 25 Dec 2026's faster
/// ray walk, and 3.2 ms in this debug build after it, too few for 200
/// steps to pass the 1 s bound), and `step(200)` ran all 200 without a
/// look at the clock (a knot of 100 000 vertices: 50 ms per step, 13 s for
/// the first 256).
#[wasm_bindgen_test]
fn slow_steps_are_bounded_from_the_first_one() -> TestResult {
    let scenario = eval(
        "(() => { let seed = 1; const rnd = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
           const obstacles = [];
           for (let k = 0; k < 5; k++) {
             const points = [];
             for (let i = 0; i < 12000; i++) points.push([5 + rnd(), 5 + rnd()]);
             obstacles.push({type: 'wall', points, thickness: 0.01});
           }
           return {version: 1, start: [0, 0], goal: [20, 20], obstacles, sensor: {range: 1000}}; })()",
    )?;
    let mut sim = Simulation::new(
        scenario,
        JsValue::from_str("tangent-bug"),
        JsValue::UNDEFINED,
    )
    .map_err(JsValue::from)?;
    let started = js_sys::Date::now();
    let done = sim.step(JsValue::from(200)).map_err(JsValue::from)?;
    let elapsed = js_sys::Date::now() - started;
    web_sys_log(&format!(
        "knot: step(200) did {done} in {elapsed:.0} ms (debug wasm)"
    ));
    if sim.status() != "running" || !(1.0..200.0).contains(&done) || elapsed > 15_000.0 {
        return Err(JsValue::from_str(&format!(
            "step(200) did {done} steps in {elapsed} ms, status {}",
            sim.status()
        )));
    }
    Ok(())
}

/// A malformed scenario gets the same message from JavaScript
/// (`validateScenario`, `new Simulation`) as its JSON text gets natively
/// (`Scenario::from_json`, the CLI's reader), in the format's words: the
/// cases are the kinds of value the reader names (a number, a whole
/// number, a point, an object of each kind, a list, a type, a trigger),
/// each once wrong.
#[wasm_bindgen_test]
fn malformed_scenarios_get_the_text_s_message_in_the_format_s_words() -> TestResult {
    let base = "version: 1, start: [0, 0], goal: [5, 0]";
    let cases = [
        ("start: [0, 'a']", r#"start[1]: must be a number (got "a")"#),
        (
            "start: [0, 0, 0]",
            "start: must be [x, y], an array of 2 numbers (got an array of 3)",
        ),
        ("seed: -1", "seed: must be a whole number ≥ 0 (got -1)"),
        ("seed: 1.5", "seed: must be a whole number ≥ 0 (got 1.5)"),
        (
            "robot: {radius: true}",
            "robot.radius: must be a number (got true)",
        ),
        (
            "munav: {extensions: {keep_hand: 1}}",
            "munav.extensions.keep_hand: must be true or false (got 1)",
        ),
        (
            "obstacles: {}",
            "obstacles: must be an array (got an object)",
        ),
        (
            "obstacles: [{type: 'hexagon'}]",
            "obstacles[0].type: unknown type `hexagon`",
        ),
        (
            "obstacles: [{type: 3}]",
            "obstacles[0].type: must be one of `polygon`",
        ),
        (
            "obstacles: [{type: 'polygon', points: 3}]",
            "obstacles[0].points: must be an array of points [x, y] (got 3)",
        ),
        (
            "events: [[]]",
            r#"events[0]: must be an event object with "when" and "do" (got an array)"#,
        ),
        (
            "events: [{when: {soon: 1}, do: {type: 'push', by: [0, 0]}}]",
            "events[0].when: unknown trigger `soon`",
        ),
        (
            "events: [{when: {time: 1}, do: {type: 'remove_obstacle', index: -2}}]",
            "events[0].do.index: must be a whole number ≥ 0 (got -2)",
        ),
        (
            "bounds: {min: [0, 0], max: [1, 'x']}",
            r#"bounds.max[1]: must be a number (got "x")"#,
        ),
    ];
    for (field, want) in cases {
        let scenario = eval(&format!("{{{base}, {field}}}"))?;
        let first = validate_scenario(scenario.clone())
            .get(0)
            .as_string()
            .unwrap_or_default();
        let native = match munav::Scenario::from_json(&String::from(JSON::stringify(&scenario)?)) {
            Ok(_) => String::from("accepted"),
            Err(e) => e.to_string(),
        };
        if first != native || !first.contains(want) {
            return Err(JsValue::from_str(&format!(
                "{field}: from JavaScript {first:?}, from text {native:?}, want {want:?}"
            )));
        }
        refused(
            Simulation::new(scenario, JsValue::from_str("munav"), JsValue::UNDEFINED),
            want,
            field,
        )?;
    }
    Ok(())
}
