//! Hostile and extreme scenarios (issue 11, items 4–8): the documented
//! limits (`docs/LIMITS.md`) are refused by name, messages stay on one
//! line, array forms are refused, every algorithm accepts what validation
//! accepts, and polygon validation stays fast at the limits.

#![expect(clippy::panic, reason = "a test fails by panicking")]

use munav::scenario::limits;
use munav::sim::Simulation;
use munav::{Algorithm, Scenario, ScenarioError};

/// Seconds of work done by the calling thread since an arbitrary start: its
/// CPU time where the platform has that clock (unix), else the wall clock.
/// The time bounds below guard against runs of minutes; the wall clock of a
/// machine loaded by parallel builds (each test thread getting a fraction of
/// a core) would make them a matter of the load instead. The work measured is
/// single-threaded (validation and stepping).
fn work_seconds() -> f64 {
    #[cfg(unix)]
    {
        let t = rustix::time::clock_gettime(rustix::time::ClockId::ThreadCPUTime);
        t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
    }
    #[cfg(not(unix))]
    {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
    }
}

/// The scenario refused, with a one-line message starting with `field`.
fn refused(text: &str, field: &str) -> String {
    match Scenario::from_json(text) {
        Ok(_) => panic!("accepted: {}", &text[..text.len().min(200)]),
        Err(e) => {
            let msg = e.to_string();
            assert!(
                msg.starts_with(field),
                "{field:?} is not the start of {msg:?}"
            );
            assert!(!msg.contains('\n') && !msg.contains('\r'), "{msg:?}");
            assert!(msg.chars().count() <= 700, "{} chars", msg.chars().count());
            msg
        }
    }
}

/// A scenario from (0, 0) to (5, 0) with the fields of `extra` (`, "key":
/// value...`) added or replaced.
fn with(extra: &str) -> String {
    let base = r#"{"version": 1, "start": [0, 0], "goal": [5, 0]}"#;
    let extra = format!("{{{}}}", extra.trim_start().trim_start_matches(','));
    let (Ok(serde_json::Value::Object(mut map)), Ok(serde_json::Value::Object(extra))) = (
        serde_json::from_str::<serde_json::Value>(base),
        serde_json::from_str::<serde_json::Value>(&extra),
    ) else {
        panic!("not a JSON object: {extra}");
    };
    map.extend(extra);
    serde_json::Value::Object(map).to_string()
}

#[test]
fn extreme_numbers_are_refused_by_name() {
    for (extra, field) in [
        (r#", "start": [1e308, 0]"#, "start"),
        (r#", "goal": [0, -2e6]"#, "goal"),
        (
            r#", "obstacles": [{"type": "wall", "points": [[-1e308, 0], [1e308, 0]], "thickness": 1}]"#,
            "obstacles[0].points[0]",
        ),
        (
            r#", "obstacles": [{"type": "rect", "min": [-1e200, 3], "max": [1e200, 4]}]"#,
            "obstacles[0].min",
        ),
        (
            r#", "obstacles": [{"type": "circle", "center": [9, 9], "radius": 1e7}]"#,
            "obstacles[0].radius",
        ),
        (r#", "dt": 5e153"#, "dt"),
        (r#", "dt": 1.5"#, "dt"),
        (r#", "robot": {"radius": 1e-300}"#, "robot.radius"),
        (r#", "robot": {"radius": 1000}"#, "robot.radius"),
        (r#", "robot": {"speed": 1e9}"#, "robot.speed"),
        (
            r#", "robot": {"max_turn_rate": 1e9}"#,
            "robot.max_turn_rate",
        ),
        (r#", "sensor": {"range": 1e6}"#, "sensor.range"),
        (
            r#", "sensor": {"bearing_noise": 10}"#,
            "sensor.bearing_noise",
        ),
        (r#", "sensor": {"range_noise": 1e5}"#, "sensor.range_noise"),
        (r#", "goal_tolerance": 1e9"#, "goal_tolerance"),
        (r#", "max_steps": 100000000000"#, "max_steps"),
        (
            r#", "bounds": {"min": [-1e7, -1], "max": [10, 10]}"#,
            "bounds.min",
        ),
    ] {
        refused(&with(extra), field);
    }
}

#[test]
fn the_limits_themselves_are_accepted() {
    let edge = format!(
        r#"{{"version": 1, "start": [-{m}, 0], "goal": [{m}, 0], "dt": 1,
            "robot": {{"radius": 0.001, "speed": 100}}, "max_steps": 10000000,
            "sensor": {{"range": 1000, "bearing_noise": 3.14, "range_noise": 1000}}}}"#,
        m = limits::MAX_COORDINATE
    );
    if let Err(e) = Scenario::from_json(&edge) {
        panic!("{e}");
    }
}

#[test]
fn a_range_within_the_robot_is_refused_by_validation_not_by_bug2() {
    let msg = refused(
        &with(r#", "robot": {"radius": 0.5}, "sensor": {"range": 0.4}"#),
        "sensor.range",
    );
    assert!(msg.contains("robot.radius"), "{msg}");
    refused(
        &with(r#", "robot": {"radius": 0.5}, "sensor": {"range": 0.5}"#),
        "sensor.range",
    );
}

#[test]
fn every_algorithm_accepts_what_validation_accepts() {
    // Small and large robots and ranges near the limits.
    for (radius, range, speed, dt) in [
        (0.001, 0.0011, 0.01, 1.0),
        (0.5, 0.5001, 100.0, 1.0),
        (100.0, 1000.0, 100.0, 0.001),
        (0.1, 1000.0, 1e-6, 1e-6),
    ] {
        let text = with(&format!(
            r#", "goal": [500, 0], "robot": {{"radius": {radius}, "speed": {speed}}},
                "sensor": {{"range": {range}}}, "dt": {dt}"#
        ));
        let s = Scenario::from_json(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
        for algorithm in Algorithm::ALL {
            if let Err(e) = Simulation::new(&s, algorithm) {
                panic!("{} refuses {text}: {e}", algorithm.name());
            }
        }
    }
}

#[test]
fn array_forms_are_refused() {
    refused(
        "[1, [0, 0], [5, 0]]",
        "malformed scenario: the scenario must be an object",
    );
    refused(
        &with(r#", "bounds": [[-1, -1], [9, 9]]"#),
        "malformed scenario: bounds",
    );
    refused(
        &with(r#", "robot": [0.1, 0.5]"#),
        "malformed scenario: robot",
    );
    refused(
        &with(r#", "sensor": [1, 0, 0, 0]"#),
        "malformed scenario: sensor",
    );
    refused(&with(r#", "munav": [1, 16]"#), "malformed scenario: munav");
    refused(
        &with(r#", "obstacles": [["circle", [2, 2], 1]]"#),
        "malformed scenario: obstacles[0]",
    );
    let value = serde_json::json!([1, [0, 0], [5, 0]]);
    assert!(matches!(
        Scenario::from_value(value),
        Err(ScenarioError::Malformed(_))
    ));
}

#[test]
fn quoted_input_is_escaped_and_cut() {
    let key = format!("evil\n\u{2028}\u{202e}{}", "k".repeat(10_000));
    let text = with(&format!(r#", {}: 1"#, serde_json::Value::String(key)));
    let msg = refused(&text, "malformed scenario");
    assert!(msg.contains("evil\\n\\u2028\\u202e"), "{msg}");
    let kind = format!(
        r#", "obstacles": [{{"type": {}}}]"#,
        serde_json::Value::String("x\r\n".repeat(5000))
    );
    let msg = refused(&with(&kind), "malformed scenario: obstacles[0]");
    assert!(msg.contains("x\\r\\n"), "{msg}");
}

fn ring(points: &[[f64; 2]]) -> String {
    let obstacle = serde_json::json!({"type": "polygon", "points": points});
    with(&format!(
        r#", "start": [-1000, -1000], "goal": [-990, -1000], "obstacles": [{obstacle}]"#
    ))
}

/// A star with `n` vertices alternating between radii 10 and 20.
fn star(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let r = if k % 2 == 0 { 20.0 } else { 10.0 };
            [r * munav::math::cos(a), r * munav::math::sin(a)]
        })
        .collect()
}

/// A simple polygon of `n` long, nearly parallel diagonal edges whose boxes
/// all overlap: the R-tree's worst case.
fn zigzag(n: usize) -> Vec<[f64; 2]> {
    let teeth = n / 2;
    let e = 1e-3;
    let mut points = Vec::with_capacity(2 * teeth + 2);
    for k in 0..teeth {
        let k = k as f64;
        points.push([0.0, 2.0 * k * e]);
        points.push([100.0, 100.0 + (2.0 * k + 1.0) * e]);
    }
    points.push([100.0, 100.0 + 2.0 * teeth as f64 * e + 5.0]);
    points.push([-5.0, 2.0 * teeth as f64 * e + 5.0]);
    points
}

#[test]
fn polygon_validation_is_bounded_at_the_vertex_limit() {
    // At the limit, a star is accepted; one more vertex is refused by name.
    let n = limits::MAX_SHAPE_VERTICES;
    let start = work_seconds();
    if let Err(e) = Scenario::from_json(&ring(&star(n))) {
        panic!("{e}");
    }
    let star_time = work_seconds() - start;
    let msg = refused(&ring(&star(n + 2)), "obstacles[0].points");
    assert!(msg.contains("too many vertices"), "{msg}");
    // The R-tree's worst case (every box overlaps every other) is still
    // decided, by the sweep line, in O(n log n).
    let start = work_seconds();
    if let Err(e) = Scenario::from_json(&ring(&zigzag(n - 2))) {
        panic!("{e}");
    }
    let zigzag_time = work_seconds() - start;
    let mut crossed = zigzag(n - 2);
    crossed.swap(5000, 5002);
    refused(
        &ring(&crossed),
        "obstacles[0].points: polygon intersects itself",
    );
    // A guard against runs of minutes, not a speed measurement: generous
    // bounds of the test thread's work for a debug build (its wall clock
    // exceeded 20 s at load 13); the release numbers are in docs/LIMITS.md.
    assert!(star_time < 60.0, "{star_time} s");
    assert!(zigzag_time < 60.0, "{zigzag_time} s");
}

#[test]
fn obstacle_counts_are_limited() {
    let circle = r#"{"type": "circle", "center": [100, 100], "radius": 1}"#;
    let many = vec![circle; limits::MAX_OBSTACLES + 1].join(",");
    let msg = refused(&with(&format!(r#", "obstacles": [{many}]"#)), "obstacles");
    assert!(msg.contains("too many obstacles"), "{msg}");
    let wall = format!(
        r#"{{"type": "wall", "points": {}, "thickness": 0.1}}"#,
        serde_json::json!(vec![[100.0, 100.0]; 15_000])
    );
    let walls = [wall.as_str(); 7].join(",");
    let msg = refused(&with(&format!(r#", "obstacles": [{walls}]"#)), "obstacles");
    assert!(msg.contains("too many vertices in all obstacles"), "{msg}");
}

/// A text's values are counted before it is parsed, as the wasm module
/// counts an object's (the root, every container and every item), and the
/// lists by their length: a parsed text of small objects took 25 to 90
/// times its size in memory (tests/cli.rs checks the memory).
#[test]
fn values_and_lists_are_counted_before_the_text_is_parsed() {
    let base = r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "x": ["#;
    // The root, version, start and its 2 items, goal and its 2, x: 9.
    let zeros = |n: usize| format!("{base}{}]}}", vec!["0"; n].join(","));
    let at_limit = limits::MAX_JSON_VALUES - 9;
    let msg = message_of(&zeros(at_limit));
    assert!(msg.contains("unknown field `x`"), "{msg}");
    let msg = message_of(&zeros(at_limit + 1));
    assert_eq!(
        msg,
        format!(
            "malformed scenario: x[{at_limit}]: more than {} values in all (see docs/LIMITS.md)",
            limits::MAX_JSON_VALUES
        )
    );
    // The count of a list is the whole list's, and comes before the
    // problems of its items.
    let event = r#"{"when": {"time": 1}, "do": {"type": "push", "by": [0.1, 0]}}"#;
    let events = vec![event; 200_000].join(",");
    let msg = refused(&with(&format!(r#", "events": [{events}]"#)), "events");
    assert_eq!(msg, "events: too many events (200000; at most 1000)");
    let circle = r#"{"type": "circle", "center": [100, 100], "radius": -1}"#;
    let many = vec![circle; 300_000].join(",");
    let msg = refused(&with(&format!(r#", "obstacles": [{many}]"#)), "obstacles");
    assert_eq!(msg, "obstacles: too many obstacles (300000; at most 10000)");
    // A list given twice is refused for the repeated key, not counted twice.
    let circle = r#"{"type": "circle", "center": [100, 100], "radius": 1}"#;
    let half = vec![circle; 6_000].join(",");
    let text = format!(
        r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], "obstacles": [{half}], "obstacles": [{half}]}}"#
    );
    let msg = message_of(&text);
    assert!(msg.contains("duplicate field `obstacles`"), "{msg}");
}

#[test]
fn oversized_text_is_refused_before_parsing() {
    let text = " ".repeat(limits::MAX_JSON_BYTES + 1);
    refused(&text, "malformed scenario: the scenario text is");
}

/// The message for `text`, which must be refused.
fn message_of(text: &str) -> String {
    match Scenario::from_json(text) {
        Ok(_) => panic!("accepted: {}", &text[..text.len().min(200)]),
        Err(e) => {
            let msg = e.to_string();
            assert!(!msg.contains('\n'), "{msg:?}");
            msg
        }
    }
}

/// A text that is not JSON names the field being read where the text went
/// wrong (before: only the line and column), and says why `NaN` and
/// `Infinity` are refused.
#[test]
fn json_syntax_errors_name_the_field() {
    for (text, prefix, suffix) in [
        (
            r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "dt": NaN}"#,
            "malformed scenario: dt: expected value at line 1 column ",
            " (JSON has no NaN or Infinity; write a finite number)",
        ),
        (
            r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "sensor": {"range": 1e400}}"#,
            // As the page reads it (`JSON.parse`: Infinity); was serde_json's
            // `sensor.range: number out of range at line 1 column …`.
            "sensor.range: must be a finite number",
            "",
        ),
        (
            "{\"version\": 1, \"start\": [0, 0],\n \"goal\": [5, -Infinity]}",
            "malformed scenario: goal[1]: invalid number at line 2 column ",
            " (JSON has no NaN or Infinity; write a finite number)",
        ),
        (
            r#"{"version": 1, "start": [0, 0], "goal": [5, 0], "obstacles": [{"type": "circle", "center": [1, 1] "radius": 1}]}"#,
            "malformed scenario: obstacles[0]: expected `,` or `}` at line 1 column ",
            "",
        ),
    ] {
        let msg = message_of(text);
        assert!(
            msg.starts_with(prefix) && msg.ends_with(suffix),
            "{msg:?} should start with {prefix:?} and end with {suffix:?}"
        );
    }
    // Deep nesting: the path is cut, the problem stays in the message.
    let deep = format!(
        r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], "x": {}{}}}"#,
        "[".repeat(5000),
        "]".repeat(5000)
    );
    let msg = message_of(&deep);
    assert!(msg.contains("…: recursion limit exceeded"), "{msg}");
    assert!(msg.chars().count() < 250, "{msg}");
}

/// A UTF-8 byte-order mark (what Windows editors write) is read past.
#[test]
fn a_byte_order_mark_is_read_past() {
    let text = "\u{feff}{\"version\": 1, \"start\": [0, 0], \"goal\": [5, 0]}";
    if let Err(e) = Scenario::from_json(text) {
        panic!("{e}");
    }
}

/// Huge and tiny numbers are quoted with an exponent, not hundreds of
/// digits that push the rest of the message out.
#[test]
fn numbers_in_messages_are_short() {
    let msg = refused(&with(r#", "dt": 5e153"#), "dt");
    assert_eq!(msg, "dt: must be ≤ 1 s (got 5e153)");
    let msg = refused(&with(r#", "robot": {"radius": 1e-300}"#), "robot.radius");
    assert_eq!(msg, "robot.radius: must be ≥ 0.001 m (got 1e-300)");
}

/// Moving discs, each tested at every step: 2 000 of them (the vertex
/// limit) and 10 000 000 steps ran for about 40 minutes natively (23.6 s
/// per 100 000 steps, measured). The step budget now shrinks with the
/// number of per-step obstacles, and the refusal says how far; `max_steps`
/// given at the limit is accepted and runs within seconds.
#[test]
fn many_moving_obstacles_bound_the_step_budget() {
    let scenario = |n: usize, max_steps: u64, events: &str| {
        let discs: Vec<String> = (0..n)
            .map(|i| {
                let (x, y) = (-5.0 - (i % 40) as f64, -20.0 + (i / 40) as f64 * 0.8);
                format!(
                    r#"{{"type": "circle", "center": [{x}, {y}], "radius": 0.05,
                        "motion": {{"type": "waypoints", "points": [[{x}, {y}], [{}, {y}]], "speed": 0.1}}}}"#,
                    x + 0.5
                )
            })
            .collect();
        format!(
            r#"{{"version": 1, "start": [0, 0], "goal": [500, 0], "max_steps": {max_steps},
                "obstacles": [{}], "events": [{events}]}}"#,
            discs.join(",")
        )
    };
    let msg = refused(&scenario(2000, 10_000_000, ""), "max_steps");
    assert_eq!(
        msg,
        "max_steps: must be ≤ 50000 with 2000 moving, added or removed obstacles (each is tested at every step; at most 100000000 steps × obstacles) (got 10000000)"
    );
    let at_limit = scenario(2000, limits::MAX_DYNAMIC_STEPS / 2000, "");
    let s = Scenario::from_json(&at_limit).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.dynamic_obstacle_count(), 2000);
    refused(
        &scenario(2000, limits::MAX_DYNAMIC_STEPS / 2000 + 1, ""),
        "max_steps",
    );
    // Few moving obstacles keep the whole step budget.
    let few = scenario(10, limits::MAX_STEPS, "");
    if let Err(e) = Scenario::from_json(&few) {
        panic!("{e}");
    }
    // Added and removed obstacles count too (a removed one once).
    let events = r#"{"when": {"time": 1}, "do": {"type": "add_obstacle", "obstacle": {"type": "circle", "center": [3, 3], "radius": 0.1}}},
        {"when": {"time": 2}, "do": {"type": "remove_obstacle", "index": 10}},
        {"when": {"time": 3}, "do": {"type": "remove_obstacle", "index": 10}},
        {"when": {"time": 4}, "do": {"type": "remove_obstacle", "index": 0}}"#;
    let text = scenario(10, 1000, events);
    let s = Scenario::from_json(&text).unwrap_or_else(|e| panic!("{e}"));
    // 10 moving (obstacle 0 among them) + 1 added (index 10, removed too).
    assert_eq!(s.dynamic_obstacle_count(), 11);
    let msg = refused(&scenario(10, limits::MAX_STEPS, events), "max_steps");
    assert!(
        msg.contains("with 11 moving, added or removed obstacles"),
        "{msg}"
    );
    // Without `max_steps` the default 100 000 applies, and the refusal
    // says so (1 500 moving discs allow 66 666 steps).
    let text = scenario(1500, 1, "").replace(r#""max_steps": 1,"#, "");
    assert!(!text.contains("max_steps"));
    let msg = refused(&text, "max_steps");
    assert_eq!(
        msg,
        "max_steps: not given, so the default 100000 applies, and it must be ≤ 66666 with 1500 moving, added or removed obstacles (each is tested at every step; at most 100000000 steps × obstacles) (got 100000)"
    );
    // At the limit the scenario runs (its cost per step is what the budget
    // bounds: steps × obstacles, above; the time is `munav bench`'s
    // dynamic row, not a timed test's, which a loaded machine fails).
    let s = Scenario::from_json(&at_limit).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(&s, Algorithm::MuNav).unwrap_or_else(|e| panic!("{e}"));
    sim.set_recording(false);
    let o = sim.run(200);
    assert_eq!(o.steps, 200);
}

/// Events are tested at every step until they fire: 1 000 time events and
/// 10 000 000 steps took about 80 s (0.81 s per 100 000 steps, measured).
/// Every 8 events count as one per-step obstacle in the step budget.
#[test]
fn many_events_bound_the_step_budget() {
    let scenario = |events: usize, max_steps: u64| {
        let list: Vec<String> = (0..events)
            .map(|i| {
                format!(
                    r#"{{"when": {{"time": {}}}, "do": {{"type": "move_goal", "to": [5, 0]}}}}"#,
                    1e6 + i as f64
                )
            })
            .collect();
        format!(
            r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], "max_steps": {max_steps},
                "events": [{}]}}"#,
            list.join(",")
        )
    };
    let msg = refused(&scenario(1000, 10_000_000), "max_steps");
    assert_eq!(
        msg,
        "max_steps: must be ≤ 800000 with 0 moving, added or removed obstacles and 1000 events (each is tested at every step; at most 100000000 steps × (obstacles + events ÷ 8)) (got 10000000)"
    );
    for (events, max_steps) in [
        (1000, 800_000),
        (8, limits::MAX_STEPS),
        (3, limits::MAX_STEPS),
    ] {
        if let Err(e) = Scenario::from_json(&scenario(events, max_steps)) {
            panic!("{events} events, {max_steps} steps: {e}");
        }
    }
    refused(&scenario(81, limits::MAX_STEPS), "max_steps");
}

/// Every obstacle edited during a run is tested at every step from then
/// on, so edits count toward the step budget too: in a static scenario
/// with `max_steps` 10 000 000 (10 per-step obstacles allowed), the 11th
/// distinct obstacle edited is refused, naming the budget; editing one
/// already edited again is not counted twice.
#[test]
fn edits_during_a_run_bound_the_step_budget() {
    let discs: Vec<String> = (0..30)
        .map(|i| {
            format!(
                r#"{{"type": "circle", "center": [{}, 10], "radius": 0.1}}"#,
                i as f64
            )
        })
        .collect();
    let text = format!(
        r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], "max_steps": {},
            "obstacles": [{}]}}"#,
        limits::MAX_STEPS,
        discs.join(",")
    );
    let s = Scenario::from_json(&text).unwrap_or_else(|e| panic!("{e}"));
    let allowed = usize::try_from(limits::MAX_DYNAMIC_STEPS / limits::MAX_STEPS).unwrap_or(0);
    assert_eq!(allowed, 10);
    let mut sim = Simulation::new(&s, Algorithm::MuNav).unwrap_or_else(|e| panic!("{e}"));
    sim.run(3);
    for i in 0..allowed {
        if let Err(e) = sim.move_obstacle(i, [0.0, 0.01]) {
            panic!("edit {i}: {e}");
        }
        // Again: still one per-step obstacle.
        if let Err(e) = sim.move_obstacle(i, [0.0, 0.01]) {
            panic!("edit {i} again: {e}");
        }
    }
    let Err(e) = sim.move_obstacle(allowed, [0.0, 0.01]) else {
        panic!("edit {allowed} accepted");
    };
    assert_eq!(
        e.to_string(),
        "max_steps: must be ≤ 9090909 with 11 moving, added, removed or edited obstacles (each is tested at every step; at most 100000000 steps × obstacles) (got 10000000)"
    );
    // The refused edit changed nothing; an edited one may still be edited.
    if let Err(e) = sim.move_obstacle(0, [0.0, 0.01]) {
        panic!("{e}");
    }
}

/// A `grid` obstacle of `n × n` cells at `origin` whose occupied cells are
/// isolated dots (even column and row): 5 primitives per dot, its four
/// sides and its rectangle, the most a grid has per cell.
fn dots(n: usize, origin: [f64; 2]) -> serde_json::Value {
    use munav::world::occupancy::Occupancy;
    let mut g = Occupancy::new(n, n).unwrap_or_else(|e| panic!("{e:?}"));
    for r in (0..n).step_by(2) {
        for c in (0..n).step_by(2) {
            g.set(c, r, true);
        }
    }
    serde_json::json!({"type": "grid", "origin": origin, "resolution": 0.1,
        "width": n, "height": n, "cells": g.encode()})
}

#[test]
fn grid_primitives_are_limited_before_the_world_is_built() {
    use munav::world::occupancy::{MAX_GRID_PRIMITIVES, Occupancy};
    let scenario = |grids: &[serde_json::Value]| {
        serde_json::json!({"version": 1, "start": [-5, -5], "goal": [-5, -1],
            "obstacles": grids})
        .to_string()
    };
    // 512² dots: 1 310 720 primitives, past the limit on its own.
    let one = dots(1024, [0.0, 0.0]);
    let msg = refused(&scenario(&[one]), "obstacles[0].cells");
    assert!(
        msg.contains("make 1310720 primitives, more than the limit 1048576"),
        "{msg}"
    );
    // 362² dots (655 220 primitives) pass alone; a second one is refused,
    // by the count of both.
    let half = dots(724, [0.0, 0.0]);
    let cells = half["cells"].as_str().unwrap_or_default();
    let g = Occupancy::decode(724, 724, cells).unwrap_or_else(|e| panic!("{e:?}"));
    assert_eq!(g.primitive_count(), 362 * 362 * 5);
    assert!(g.primitive_count() <= MAX_GRID_PRIMITIVES);
    let msg = refused(
        &scenario(&[half, dots(724, [80.0, 0.0])]),
        "obstacles[1].cells",
    );
    assert!(
        msg.contains("655220 primitives, 1310440 with the grids before it"),
        "{msg}"
    );
}

/// Obstacles far smaller than their coordinates (a 1e-15 m triangle at
/// (1, 1), a 1e-12 m grid cell, a circle of radius 5e-324) are valid, and
/// build and run like any other. Before, the world's index sized its cells
/// for the obstacles' extent, not for the frame around them padded by 1e-9
/// of the coordinates: trillions of cells (a failed allocation, an abort of
/// the process or a trap in wasm) or tens of millions (gigabytes, and
/// seconds per step as every query scanned them), and a subnormal extent
/// gave cells of width 0 (a run that never ended).
#[test]
fn tiny_obstacles_build_and_run_in_bounded_time() {
    let started = work_seconds();
    for e in [1e-9, 1e-12, 1e-15] {
        let triangle = serde_json::json!([[1.0, 1.0], [1.0 + e, 1.0], [1.0, 1.0 + e]]);
        for obstacle in [
            serde_json::json!({"type": "polygon", "points": triangle}),
            serde_json::json!({"type": "rect", "min": [1, 1], "max": [1.0 + e, 1.0 + e]}),
            serde_json::json!({"type": "wall", "points": [[1, 1], [1.0 + e, 1]], "thickness": e}),
            serde_json::json!({"type": "wall", "points": [[1, 1]], "thickness": e}),
            serde_json::json!({"type": "circle", "center": [1, 1], "radius": e}),
            serde_json::json!({"type": "grid", "origin": [1, 1], "resolution": e,
                "width": 1, "height": 1, "cells": "AQ=="}),
            serde_json::json!({"type": "polygon", "points": triangle,
                "motion": {"type": "rotate", "center": [1, 1], "rate": 1}}),
            serde_json::json!({"type": "circle", "center": [5e5, 1], "radius": e * 1e5}),
        ] {
            let text = with(&format!(r#", "obstacles": [{obstacle}]"#));
            let s = Scenario::from_json(&text).unwrap_or_else(|err| panic!("{text}: {err}"));
            for algorithm in Algorithm::ALL {
                let mut sim = Simulation::new(&s, algorithm)
                    .unwrap_or_else(|err| panic!("{} refuses {text}: {err}", algorithm.name()));
                sim.run(20);
            }
        }
    }
    let subnormal = with(
        r#", "start": [5, 0], "goal": [9, 0],
            "obstacles": [{"type": "circle", "center": [0, 0], "radius": 5e-324}]"#,
    );
    let s = Scenario::from_json(&subnormal).unwrap_or_else(|e| panic!("{e}"));
    for algorithm in Algorithm::ALL {
        let mut sim = Simulation::new(&s, algorithm).unwrap_or_else(|e| panic!("{e}"));
        sim.run(20);
    }
    // Obstacles of 1e-200 m and less at the origin, where the frame's pad
    // is as small as they are: the area the index sized its cells by
    // underflowed to 0, giving 4097 × 4097 cells per build (6.8 s and
    // 2.1 GB natively for one run).
    for e in [1e-160, 1e-200, 1e-300, 1e-320] {
        let text = with(&format!(
            r#", "start": [5, 0], "goal": [9, 0], "obstacles": [
                {{"type": "circle", "center": [0, 0], "radius": {e:e}}},
                {{"type": "circle", "center": [{e:e}, {e:e}], "radius": {e:e}}}]"#
        ));
        let s = Scenario::from_json(&text).unwrap_or_else(|err| panic!("{text}: {err}"));
        for algorithm in Algorithm::ALL {
            let mut sim = Simulation::new(&s, algorithm).unwrap_or_else(|err| panic!("{err}"));
            sim.run(20);
        }
    }
    // Each world has one obstacle: a guard against runs of minutes, with a
    // debug build's slack (release: well under 1 s).
    let t = work_seconds() - started;
    assert!(t < 60.0, "{t} s");
}
