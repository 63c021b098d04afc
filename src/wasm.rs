//! The JavaScript binding (wasm-bindgen), compiled for `wasm32` only.
//!
//! The only module that imports `wasm_bindgen`. It holds no algorithm: it
//! converts JavaScript values to the core's types and back, delegates to
//! [`crate::sim`], [`crate::presets`] and [`crate::scenario`], and hands out
//! zero-copy views of the recorder's buffers. The contract it implements,
//! with the buffer layouts, is `docs/JS_API.md`.
//!
//! # Errors
//!
//! Every fallible export returns `Result<_, JsError>`: JavaScript sees a
//! thrown `Error` whose message is the core's [`ScenarioError`] text (it
//! names the field, as a JSON path such as `obstacles[2].radius`, and the
//! problem). Nothing here unwraps, indexes or recurses without bound on a
//! value that came from JavaScript, so bad input never traps the module.
//!
//! # Input conversion
//!
//! Objects from JavaScript are converted to `serde_json::Value` by
//! `from_js` (not by `serde-wasm-bindgen`, which would turn NaN into
//! `null` and recurse without limit into a cyclic object) and then parsed
//! by the core ([`Scenario::from_value`]), so that a scenario from
//! JavaScript and one from a file go through the same checks. Results
//! cross back through `serde-wasm-bindgen` with
//! [`Serializer::json_compatible`]: maps become plain objects, `None`
//! becomes `null`, integers become numbers.
//!
//! # Buffers
//!
//! `trajectoryPtr`/`stepsPtr`/`channelPtr` return byte offsets into the
//! module's memory ([`wasm_memory`]) of the recorder's `f64` vectors (native
//! little-endian, 8-byte aligned), valid until the next call that steps,
//! edits or resets the simulation, or frees it. JavaScript builds
//! `new Float64Array(memory().buffer, ptr, len)` afresh each frame, since a
//! memory growth detaches every existing view.

use serde::Serialize;
use serde_json::{Map, Number, Value};
use serde_wasm_bindgen::Serializer;
use wasm_bindgen::prelude::*;

use crate::controller::Algorithm;
use crate::error::ScenarioError;
use crate::munav;
use crate::presets;
use crate::scenario::{Bounds, Scenario};
use crate::sim::{self, Status};
use crate::world::World;

/// Deepest nesting accepted in an object from JavaScript; the scenario
/// format needs 4 (`obstacles[i].points[j][k]`). Protects against cyclic
/// objects.
const MAX_DEPTH: usize = 32;

/// Most cells [`Simulation::sample_field`] computes in one call (a
/// 2048 × 2048 grid), so a typo in JavaScript cannot exhaust memory.
const MAX_FIELD_CELLS: usize = 1 << 22;

/// Largest integer a JavaScript number holds exactly (2^53 − 1).
const MAX_SAFE_INTEGER: f64 = 9_007_199_254_740_991.0;

/// Converts a JavaScript value into JSON. `path` is the JSON path of
/// `value` (empty at the root), used in error messages.
///
/// # Errors
/// [`ScenarioError::NotFinite`] for NaN or ±Infinity, and
/// [`ScenarioError::Malformed`] for functions, symbols, BigInts or
/// nesting deeper than [`MAX_DEPTH`].
fn from_js(value: &JsValue, path: &str) -> Result<Value, ScenarioError> {
    from_js_at(value, path, 0)
}

fn from_js_at(value: &JsValue, path: &str, depth: usize) -> Result<Value, ScenarioError> {
    let at = |problem: &str| {
        if path.is_empty() {
            ScenarioError::Malformed(problem.to_owned())
        } else {
            ScenarioError::Malformed(format!("{path}: {problem}"))
        }
    };
    if depth > MAX_DEPTH {
        return Err(ScenarioError::Malformed(format!(
            "nested more than {MAX_DEPTH} levels deep (is the object cyclic?)"
        )));
    }
    if value.is_null() || value.is_undefined() {
        return Ok(Value::Null);
    }
    if let Some(b) = value.as_bool() {
        return Ok(Value::Bool(b));
    }
    if let Some(x) = value.as_f64() {
        if !x.is_finite() {
            return Err(ScenarioError::NotFinite {
                field: if path.is_empty() {
                    "value".into()
                } else {
                    path.into()
                },
            });
        }
        let number = if x.fract() == 0.0 && x.abs() <= MAX_SAFE_INTEGER {
            if x >= 0.0 {
                Number::from(x as u64)
            } else {
                Number::from(x as i64)
            }
        } else {
            Number::from_f64(x).ok_or_else(|| at("not a finite number"))?
        };
        return Ok(Value::Number(number));
    }
    if let Some(s) = value.as_string() {
        return Ok(Value::String(s));
    }
    if js_sys::Array::is_array(value) {
        let array = js_sys::Array::from(value);
        let mut items = Vec::with_capacity(array.length() as usize);
        for (i, item) in array.iter().enumerate() {
            items.push(from_js_at(&item, &format!("{path}[{i}]"), depth + 1)?);
        }
        return Ok(Value::Array(items));
    }
    if value.is_object() && !value.is_function() {
        let mut map = Map::new();
        for entry in js_sys::Object::entries(value.unchecked_ref()).iter() {
            let pair = js_sys::Array::from(&entry);
            let key = pair.get(0).as_string().unwrap_or_default();
            let child = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            map.insert(key, from_js_at(&pair.get(1), &child, depth + 1)?);
        }
        return Ok(Value::Object(map));
    }
    Err(at(
        "must be JSON data (an object, array, string, number, boolean or null)",
    ))
}

// The TypeScript types the signatures below name (`Scenario`, `Outcome`,
// ...): copied into the generated `.d.ts` by wasm-bindgen.
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &str = include_str!("wasm_types.d.ts");

/// Serializes a result for JavaScript (plain objects, `null` for `None`).
fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    Ok(value.serialize(&Serializer::json_compatible())?)
}

/// Parses an algorithm name from JavaScript.
fn algorithm_from_js(value: &JsValue) -> Result<Algorithm, ScenarioError> {
    let name = value.as_string().ok_or_else(|| {
        ScenarioError::UnknownAlgorithm(
            value.as_f64().map_or_else(|| "?".into(), |x| x.to_string()),
        )
    })?;
    Algorithm::from_name(&name).ok_or(ScenarioError::UnknownAlgorithm(name))
}

/// Builds and validates a scenario from JavaScript, with `params` (a
/// possibly partial µNav parameter object, or `undefined`) in place of
/// `scenario.munav`.
fn scenario_from_js(scenario: &JsValue, params: &JsValue) -> Result<Scenario, ScenarioError> {
    let mut doc = from_js(scenario, "")?;
    if !(params.is_undefined() || params.is_null()) {
        let params = from_js(params, "munav")?;
        match doc.as_object_mut() {
            Some(map) => {
                map.insert("munav".into(), params);
            }
            None => {
                return Err(ScenarioError::Malformed(
                    "the scenario must be an object".into(),
                ));
            }
        }
    }
    Scenario::from_value(doc)
}

/// The scenario families: `[{name, doc, params: [{name, default, min, max,
/// integer, doc}]}]`, in the order of the paper's section VII.
///
/// # Errors
/// Only if serialization fails (it does not for these plain data).
#[wasm_bindgen(unchecked_return_type = "PresetInfo[]")]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(presets::presets())
}

/// The scenario of family `name` with `params` (`{n: 3, ...}`, numbers
/// only; missing ones take their defaults; `undefined` for all defaults),
/// as a scenario object.
///
/// # Errors
/// An unknown family or parameter, a parameter that is not a number or is
/// out of its range.
#[wasm_bindgen(unchecked_return_type = "ResolvedScenario")]
pub fn preset(
    name: &str,
    #[wasm_bindgen(unchecked_optional_param_type = "Record<string, number>")] params: JsValue,
) -> Result<JsValue, JsError> {
    let mut pairs = Vec::new();
    match from_js(&params, "params")? {
        Value::Null => {}
        Value::Object(map) => {
            for (key, value) in map {
                let x = value.as_f64().ok_or_else(|| {
                    ScenarioError::Preset(format!("{name}.{key}: must be a number (got {value})"))
                })?;
                pairs.push((key, x));
            }
        }
        other => {
            return Err(ScenarioError::Preset(format!(
                "params must be an object like {{n: 3}} (got {other})"
            ))
            .into());
        }
    }
    to_js(&presets::generate(name, &pairs)?)
}

/// Every problem of a scenario object, one message per problem naming the
/// field (`[]` when it is valid). Never throws.
#[wasm_bindgen(js_name = validateScenario, unchecked_return_type = "string[]")]
pub fn validate_scenario(
    #[wasm_bindgen(unchecked_param_type = "unknown")] scenario: JsValue,
) -> js_sys::Array {
    let messages: Vec<String> = match from_js(&scenario, "") {
        Err(e) => vec![e.to_string()],
        Ok(doc) => match Scenario::from_value(doc.clone()) {
            Ok(s) => s.problems().iter().map(ToString::to_string).collect(),
            // The shape is wrong: that is the one problem to report. When
            // the shape is right but a value is not, `from_value` stops at
            // the first problem; list them all instead.
            Err(e) => match serde_json::from_value::<Scenario>(doc) {
                Ok(s) if !s.problems().is_empty() => {
                    s.problems().iter().map(ToString::to_string).collect()
                }
                _ => vec![e.to_string()],
            },
        },
    };
    messages.into_iter().map(JsValue::from).collect()
}

/// The module's `WebAssembly.Memory`, over which the buffer views of a
/// `Simulation` are built (`new Float64Array(memory().buffer, ptr, len)`).
///
/// Exported to JavaScript as `wasmMemory`, because an export called
/// `memory` would clash with the wasm file's own export of its linear
/// memory (wasm-bindgen issue 1116); `www/pkg/munav.js`, written by
/// `scripts/build-wasm.sh`, re-exports it as `memory`.
#[wasm_bindgen(js_name = wasmMemory, unchecked_return_type = "WebAssembly.Memory")]
pub fn wasm_memory() -> JsValue {
    wasm_bindgen::memory()
}

/// µNav's default parameters (`munav::Params::default()`) as a plain
/// object `{rho_max, ul0, ul_max, lambda1, lambda2, k1, k_gain, epsilon,
/// v_ref}`, so that a page shows and resets to the defaults the core uses.
///
/// # Errors
/// Only if serialization fails (it does not for these plain numbers).
#[wasm_bindgen(js_name = munavDefaults, unchecked_return_type = "MunavParams")]
pub fn munav_defaults() -> Result<JsValue, JsError> {
    to_js(&crate::munav::Params::default())
}

/// The crate version (`CARGO_PKG_VERSION`), e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_owned()
}

/// The telemetry of one step as a `{name: value}` object, in channel order.
struct Telemetry<'a> {
    names: &'a [&'static str],
    values: &'a [f64],
}

impl Serialize for Telemetry<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_map(self.names.iter().zip(self.values))
    }
}

/// What `state()` returns.
#[derive(Serialize)]
struct State<'a> {
    /// Steps simulated.
    step: u64,
    /// Robot centre, world frame (m).
    x: f64,
    y: f64,
    /// Direction of motion, world frame (rad).
    heading: f64,
    status: Status,
    /// The `mode` channel's current value, if the controller has one.
    mode: Option<f64>,
    /// Unit goal bearing, robot frame F_R.
    goal_bearing: [f64; 2],
    /// Closest-obstacle vector, robot frame F_R (m), when sensed.
    obstacle: Option<[f64; 2]>,
    telemetry: Telemetry<'a>,
}

/// What `sampleField()` returns besides the values.
#[derive(Serialize)]
struct FieldInfo {
    cols: u32,
    rows: u32,
    ul: f64,
    rho_max: f64,
}

/// A scenario being run by one algorithm: the JavaScript handle on a
/// [`sim::Simulation`]. See `docs/JS_API.md`.
#[wasm_bindgen]
pub struct Simulation {
    inner: sim::Simulation,
}

impl Simulation {
    /// Validates an edited copy of the scenario (field `key` replaced by
    /// `value`) and, when valid, runs it from the start; otherwise nothing
    /// changes.
    fn edit(&mut self, key: &str, value: &JsValue) -> Result<(), ScenarioError> {
        let replacement = from_js(value, key)?;
        let mut doc = serde_json::to_value(self.inner.scenario())
            .map_err(|e| ScenarioError::Malformed(e.to_string()))?;
        if let Some(map) = doc.as_object_mut() {
            map.insert(key.to_owned(), replacement);
        }
        let scenario = Scenario::from_value(doc)?;
        self.inner.set_scenario(&scenario)
    }

    /// µNav's parameters for this scenario (its own, or the defaults).
    fn munav_params(&self) -> munav::Params {
        self.inner.scenario().munav.unwrap_or_default()
    }

    fn channel_slice(&self, i: usize) -> Result<&[f64], ScenarioError> {
        let count = self.inner.channels().len();
        if i < count {
            Ok(self.inner.recorder().channel(i))
        } else {
            Err(ScenarioError::InvalidParameter {
                field: "channel".into(),
                problem: format!("index {i} out of range ({count} channels)"),
            })
        }
    }
}

#[wasm_bindgen]
impl Simulation {
    /// `new Simulation(scenario, algorithm, params?)`: validates the
    /// scenario object and sets up a run of `algorithm` (`munav`,
    /// `munav-paper`, `bug2-left`, `bug2-right` or `apf`). `params`, when given, is a
    /// µNav parameter object that replaces `scenario.munav`; missing fields
    /// take their defaults.
    ///
    /// # Errors
    /// The first problem of the scenario or parameters, or an unknown
    /// algorithm.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "AlgorithmName")] algorithm: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "MunavParamsInput")] params: JsValue,
    ) -> Result<Simulation, JsError> {
        let algorithm = algorithm_from_js(&algorithm)?;
        let scenario = scenario_from_js(&scenario, &params)?;
        let inner = sim::Simulation::new(&scenario, algorithm)?;
        Ok(Simulation { inner })
    }

    /// Advances up to `n` steps (1 when omitted), stopping early when the
    /// run finishes; returns the number of steps done.
    ///
    /// # Errors
    /// `n` negative or NaN.
    pub fn step(&mut self, n: Option<f64>) -> Result<f64, JsError> {
        let n = n.unwrap_or(1.0);
        if n.is_nan() || n < 0.0 {
            return Err(ScenarioError::OutOfRange {
                field: "n".into(),
                problem: "must be a number of steps ≥ 0".into(),
                value: n,
            }
            .into());
        }
        let mut done = 0.0;
        while done < n.floor() && self.inner.status() == Status::Running {
            self.inner.step();
            done += 1.0;
        }
        Ok(done)
    }

    /// `'running'`, `'reached'`, `'unreachable'` or `'timeout'`.
    #[wasm_bindgen(unchecked_return_type = "Status")]
    pub fn status(&self) -> String {
        self.inner.status().name().to_owned()
    }

    /// `{status, reached, steps, path_length, time, contacts,
    /// min_clearance}` (m, s; `min_clearance` is `Infinity` when no
    /// obstacle was ever in range of an unbounded world).
    ///
    /// # Errors
    /// Only if serialization fails.
    #[wasm_bindgen(unchecked_return_type = "Outcome")]
    pub fn outcome(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.outcome())
    }

    /// The algorithm's stable name.
    #[wasm_bindgen(unchecked_return_type = "AlgorithmName")]
    pub fn algorithm(&self) -> String {
        self.inner.algorithm_name().to_owned()
    }

    /// The telemetry channel names, in the order of `channelPtr(i)`.
    pub fn channels(&self) -> Vec<String> {
        self.inner
            .channels()
            .iter()
            .map(|name| (*name).to_owned())
            .collect()
    }

    /// Number of recorded samples.
    pub fn len(&self) -> usize {
        self.inner.recorder().len()
    }

    /// Whether nothing is recorded (never, after construction: sample 0 is
    /// the start).
    #[wasm_bindgen(js_name = isEmpty)]
    pub fn is_empty(&self) -> bool {
        self.inner.recorder().is_empty()
    }

    /// Steps between recorded samples (a power of two).
    pub fn stride(&self) -> f64 {
        self.inner.recorder().stride() as f64
    }

    /// Byte offset in [`wasm_memory`] of the trajectory: `trajectoryLen()`
    /// `f64`s `x0, y0, x1, y1, …` (world frame, m).
    #[wasm_bindgen(js_name = trajectoryPtr)]
    pub fn trajectory_ptr(&self) -> usize {
        self.inner.recorder().trajectory().as_ptr() as usize
    }

    /// Number of `f64`s in the trajectory (`2 · len()`).
    #[wasm_bindgen(js_name = trajectoryLen)]
    pub fn trajectory_len(&self) -> usize {
        self.inner.recorder().trajectory().len()
    }

    /// Byte offset in [`wasm_memory`] of the step index of each sample
    /// (`stepsLen()` `f64`s).
    #[wasm_bindgen(js_name = stepsPtr)]
    pub fn steps_ptr(&self) -> usize {
        self.inner.recorder().steps().as_ptr() as usize
    }

    /// Number of samples in the steps buffer (`len()`).
    #[wasm_bindgen(js_name = stepsLen)]
    pub fn steps_len(&self) -> usize {
        self.inner.recorder().steps().len()
    }

    /// Byte offset in [`wasm_memory`] of channel `i` (one `f64` per sample).
    ///
    /// # Errors
    /// `i` is not below `channels().length`.
    #[wasm_bindgen(js_name = channelPtr)]
    pub fn channel_ptr(&self, i: usize) -> Result<usize, JsError> {
        Ok(self.channel_slice(i)?.as_ptr() as usize)
    }

    /// Number of `f64`s in channel `i` (`len()`).
    ///
    /// # Errors
    /// `i` is not below `channels().length`.
    #[wasm_bindgen(js_name = channelLen)]
    pub fn channel_len(&self, i: usize) -> Result<usize, JsError> {
        Ok(self.channel_slice(i)?.len())
    }

    /// `{step, x, y, heading, status, mode, goal_bearing, obstacle,
    /// telemetry}`: the pose (world frame, m, rad), the `mode` channel
    /// (`null` without one), the percept the controller sees next (robot
    /// frame F_R; `obstacle` is `null` when nothing is in range) and every
    /// channel's current value (NaN before the first step).
    ///
    /// # Errors
    /// Only if serialization fails.
    #[wasm_bindgen(unchecked_return_type = "SimState")]
    pub fn state(&self) -> Result<JsValue, JsError> {
        let sim = &self.inner;
        let names = sim.channels();
        let values = sim.telemetry();
        let percept = sim.percept();
        let state = State {
            step: sim.outcome().steps,
            x: sim.position().x,
            y: sim.position().y,
            heading: sim.heading(),
            status: sim.status(),
            mode: names
                .iter()
                .position(|n| *n == "mode")
                .and_then(|i| values.get(i).copied()),
            goal_bearing: [percept.goal_bearing.x, percept.goal_bearing.y],
            obstacle: percept.obstacle.map(|r| [r.x, r.y]),
            telemetry: Telemetry { names, values },
        };
        to_js(&state)
    }

    /// Moves the start to `[x, y]` (world frame, m) and resets.
    ///
    /// # Errors
    /// The edited scenario's problem; the simulation is unchanged.
    #[wasm_bindgen(js_name = setStart)]
    pub fn set_start(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Vec2")] start: JsValue,
    ) -> Result<(), JsError> {
        Ok(self.edit("start", &start)?)
    }

    /// Moves the goal to `[x, y]` (world frame, m) and resets.
    ///
    /// # Errors
    /// The edited scenario's problem; the simulation is unchanged.
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Vec2")] goal: JsValue,
    ) -> Result<(), JsError> {
        Ok(self.edit("goal", &goal)?)
    }

    /// Replaces the obstacle list (the scenario format's `obstacles`) and
    /// resets.
    ///
    /// # Errors
    /// The edited scenario's problem; the simulation is unchanged.
    #[wasm_bindgen(js_name = setObstacles)]
    pub fn set_obstacles(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Obstacle[]")] obstacles: JsValue,
    ) -> Result<(), JsError> {
        Ok(self.edit("obstacles", &obstacles)?)
    }

    /// Starts the run again from the start, with the same seed.
    pub fn reset(&mut self) {
        self.inner.reset();
    }

    /// The current scenario object (with any edits).
    ///
    /// # Errors
    /// Only if serialization fails.
    #[wasm_bindgen(unchecked_return_type = "ResolvedScenario")]
    pub fn scenario(&self) -> Result<JsValue, JsError> {
        to_js(self.inner.scenario())
    }

    /// Samples the obstacle potential `U(ρ) = (1/ρ − 1/ρmax)²` (ρ: distance
    /// from a point to the closest obstacle, m) on a `cols × rows` grid of
    /// cell centres covering `bounds` (`{min: [x, y], max: [x, y]}`, world
    /// frame, m). Returns `{values, cols, rows, ul, rho_max}`: `values` a
    /// `Float64Array` of `rows · cols` values, row-major, row 0 at `min` y,
    /// 0 beyond ρmax and `Infinity` inside obstacles; `ul` the equipotential
    /// µNav currently follows (its `UL` channel, else UL0) and `rho_max`
    /// µNav's ρmax (m).
    ///
    /// # Errors
    /// Malformed bounds, `cols` or `rows` of 0, or more than 2²² cells.
    #[wasm_bindgen(js_name = sampleField, unchecked_return_type = "FieldSample")]
    pub fn sample_field(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Bounds")] bounds: JsValue,
        cols: u32,
        rows: u32,
    ) -> Result<JsValue, JsError> {
        let bounds: Bounds = serde_json::from_value(from_js(&bounds, "bounds")?)
            .map_err(|e| ScenarioError::Malformed(format!("bounds: {e}")))?;
        if !(bounds.min[0] < bounds.max[0] && bounds.min[1] < bounds.max[1]) {
            return Err(ScenarioError::InvertedBox {
                field: "bounds".into(),
            }
            .into());
        }
        let cells = (cols as usize).saturating_mul(rows as usize);
        if cols == 0 || rows == 0 || cells > MAX_FIELD_CELLS {
            return Err(ScenarioError::InvalidParameter {
                field: "cols, rows".into(),
                problem: format!(
                    "must be ≥ 1 with cols · rows ≤ {MAX_FIELD_CELLS} (got {cols} × {rows})"
                ),
            }
            .into());
        }
        let params = self.munav_params();
        let rho_max = params.rho_max;
        let world: &World = self.inner.world();
        let dx = (bounds.max[0] - bounds.min[0]) / f64::from(cols);
        let dy = (bounds.max[1] - bounds.min[1]) / f64::from(rows);
        let mut values = Vec::with_capacity(cells);
        for row in 0..rows {
            let y = bounds.min[1] + (f64::from(row) + 0.5) * dy;
            for col in 0..cols {
                let x = bounds.min[0] + (f64::from(col) + 0.5) * dx;
                let p = nalgebra::Point2::new(x, y);
                // Inside an obstacle (or on its surface) the distance is 0.
                let u = world.closest(p, rho_max).map_or(0.0, |c| {
                    if c.distance > 0.0 {
                        munav::potential(c.distance, rho_max)
                    } else {
                        f64::INFINITY
                    }
                });
                values.push(u);
            }
        }
        let ul = self
            .inner
            .channels()
            .iter()
            .position(|n| *n == "UL")
            .and_then(|i| self.inner.telemetry().get(i).copied())
            .filter(|u| u.is_finite())
            .unwrap_or(params.ul0);
        let info = FieldInfo {
            cols,
            rows,
            ul,
            rho_max,
        };
        let result = to_js(&info)?;
        js_sys::Reflect::set(
            &result,
            &JsValue::from_str("values"),
            &js_sys::Float64Array::from(values.as_slice()),
        )
        .map_err(|_| JsError::new("sampleField: cannot build the result object"))?;
        Ok(result)
    }
}
