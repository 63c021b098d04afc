//! The JavaScript binding (wasm-bindgen), compiled for `wasm32` only.
//!
//! The only module that imports `wasm_bindgen`. It holds no algorithm: it
//! converts JavaScript values to the core's types and back, delegates to
//! [`crate::sim`], [`crate::scenario::presets`] and [`crate::scenario`], and hands out
//! zero-copy views of the recorder's buffers. The contract it implements,
//! with the buffer layouts, is `docs/JS_API.md`.
//!
//! # Two modules
//!
//! The exports are in two submodules, each behind a cargo feature (both on
//! by default, which gives one module with every export):
//! `core_api` (`wasm-core`: presets, validation, µNav's defaults and
//! `Simulation`) and `maps_api` (`wasm-maps`: `importMap`, `parseScen`,
//! `shortestLength`). `scripts/build-wasm.sh` builds the crate once per
//! feature, so the page loads the core at start and the maps module only
//! when a map function is first called (the package's entries make those
//! asynchronous). The two share no memory: what crosses between them is a
//! JavaScript value, such as the scenario object `importMap` returns and
//! `new Simulation` reads. This file holds what both use: the conversion
//! of JavaScript values to JSON and back, and the argument checks.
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
//! by the core ([`crate::Scenario::from_value`]), so that a scenario from
//! JavaScript and one from a file go through the same checks. Results
//! cross back through `serde-wasm-bindgen` with
//! [`Serializer::json_compatible`]: maps become plain objects, `None`
//! becomes `null`, integers become numbers.
//!
//! # Buffers
//!
//! `trajectoryPtr`/`stepsPtr`/`channelPtr` return byte offsets into the
//! module's memory (`wasmMemory`) of the recorder's `f64` vectors (native
//! little-endian, 8-byte aligned), valid until the next call that steps,
//! edits or resets the simulation, or frees it. JavaScript builds
//! `new Float64Array(memory().buffer, ptr, len)` afresh each frame, since a
//! memory growth detaches every existing view.

use serde::Serialize;
use serde_json::{Map, Value};
use serde_wasm_bindgen::Serializer;
use wasm_bindgen::prelude::*;

use crate::error::ScenarioError;
#[cfg(feature = "wasm-maps")]
use crate::scenario::MAX_SAFE_INTEGER;

#[cfg(feature = "wasm-core")]
mod core_api;
#[cfg(feature = "wasm-core")]
pub use core_api::*;

#[cfg(feature = "wasm-maps")]
mod maps_api;
#[cfg(feature = "wasm-maps")]
pub use maps_api::*;

/// Deepest nesting accepted in an object from JavaScript; the scenario
/// format needs 4 (`obstacles[i].points[j][k]`). Protects against cyclic
/// objects.
const MAX_DEPTH: usize = 32;

/// Most values (numbers, strings, array items, object entries, counted
/// at every level) one conversion from JavaScript reads before giving up;
/// enough for a scenario at the format's limits (100 000 vertices are
/// 300 000 values). An array's length is checked against what is left
/// before any item is read, so `new Array(2 ** 32 - 1)` is refused at once.
const MAX_JS_VALUES: usize = crate::scenario::limits::MAX_JSON_VALUES;

/// Longest key, string argument or quoted exception message (UTF-16
/// units) read from JavaScript.
const MAX_JS_STRING: u32 = 4096;

/// Longest string value inside a scenario (UTF-16 units): the base64 cells
/// of a `grid` obstacle at the format's limit of 2^24 cells take 2.8 M
/// characters.
const MAX_JS_TEXT: u32 = 1 << 22;

/// Most characters (UTF-16 units) of all string values of one conversion,
/// as much as the 32 MiB of JSON text a scenario file may have.
const MAX_JS_CHARS: usize = 1 << 25;

/// What one conversion may still read: values and string characters.
struct Budget {
    values: usize,
    chars: usize,
}

#[wasm_bindgen]
extern "C" {
    /// `Array.isArray(v)`, which throws for a revoked proxy.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    fn js_is_array(v: &JsValue) -> Result<bool, JsValue>;
    /// `Object.keys(v)`: own enumerable string keys (what `JSON.stringify`
    /// reads); a proxy's `ownKeys` trap may throw.
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    fn js_object_keys(v: &JsValue) -> Result<js_sys::Array, JsValue>;
}

/// Converts a JavaScript value into JSON. `path` is the JSON path of
/// `value` (empty at the root), used in error messages.
///
/// Every read that can run JavaScript (a getter, a proxy trap) goes
/// through a `catch` import (`Reflect.get`, `Object.keys`,
/// `Array.isArray`), so an exception becomes an error here instead of
/// unwinding through the module; sizes are bounded by [`MAX_JS_VALUES`],
/// [`MAX_JS_STRING`] (keys), [`MAX_JS_TEXT`] and [`MAX_JS_CHARS`] (string
/// values) and [`MAX_DEPTH`] before anything is iterated.
///
/// # Errors
/// [`ScenarioError::NotFinite`] for NaN or ±Infinity, and
/// [`ScenarioError::Malformed`] for functions, symbols, BigInts, a thrown
/// exception, or anything past the size limits.
fn from_js(value: &JsValue, path: &str) -> Result<Value, ScenarioError> {
    // A whole scenario (the root) that JSON cannot hold either (NaN, a
    // BigInt, a function) is named as the others are by the core
    // (`new Simulation(NaN)` said "value: must be a finite number").
    if path.is_empty()
        && (value.as_f64().is_some_and(|x| !x.is_finite())
            || value.is_bigint()
            || value.is_symbol()
            || value.is_function())
    {
        return Err(ScenarioError::Malformed(format!(
            "the scenario must be an object (got {})",
            js_kind(value)
        )));
    }
    let mut budget = Budget {
        values: MAX_JS_VALUES,
        chars: MAX_JS_CHARS,
    };
    from_js_at(value, path, 0, &mut budget)
}

/// `field: reading it threw: message`.
fn threw(field: &str, e: &JsValue) -> ScenarioError {
    ScenarioError::Malformed(format!("{field}: reading it threw: {}", exception(e)))
}

/// The message of a JavaScript exception, escaped and cut.
fn exception(e: &JsValue) -> String {
    let text = e
        .dyn_ref::<js_sys::Error>()
        .and_then(|e| {
            let m = e.message();
            (m.length() <= MAX_JS_STRING).then(|| String::from(m))
        })
        .or_else(|| e.as_string().filter(|s| s.len() <= MAX_JS_STRING as usize))
        .unwrap_or_else(|| "an exception".into());
    crate::error::one_line(&text)
}

/// `Malformed`: `path: problem`, or the problem alone at the root (one
/// function for the many refusals of [`from_js_at`]).
#[inline(never)]
fn malformed_at(path: &str, problem: &str) -> ScenarioError {
    if path.is_empty() {
        ScenarioError::Malformed(problem.to_owned())
    } else {
        ScenarioError::Malformed(format!("{path}: {problem}"))
    }
}

fn from_js_at(
    value: &JsValue,
    path: &str,
    depth: usize,
    budget: &mut Budget,
) -> Result<Value, ScenarioError> {
    let at = |problem: &str| malformed_at(path, problem);
    if depth > MAX_DEPTH {
        return Err(ScenarioError::Malformed(format!(
            "nested more than {MAX_DEPTH} levels deep (is the object cyclic?)"
        )));
    }
    if budget.values == 0 {
        return Err(at(&format!(
            "more than {MAX_JS_VALUES} values in all (see docs/LIMITS.md)"
        )));
    }
    budget.values -= 1;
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
        let number = crate::scenario::js_number(x).ok_or_else(|| at("not a finite number"))?;
        return Ok(Value::Number(number));
    }
    if let Some(s) = value.dyn_ref::<js_sys::JsString>() {
        if s.length() > MAX_JS_TEXT {
            return Err(at(&format!(
                "a string of {} characters (at most {MAX_JS_TEXT})",
                s.length()
            )));
        }
        let length = s.length() as usize;
        if length > budget.chars {
            return Err(at(&format!(
                "more than {MAX_JS_CHARS} characters in all strings (see docs/LIMITS.md)"
            )));
        }
        budget.chars -= length;
        return Ok(Value::String(String::from(s)));
    }
    if value.is_function() || !value.is_object() {
        return Err(at(
            "must be JSON data (an object, array, string, number, boolean or null)",
        ));
    }
    let thrown = |e: JsValue| at(&format!("reading it threw: {}", exception(&e)));
    if js_is_array(value).map_err(thrown)? {
        let length = js_sys::Reflect::get(value, &JsValue::from_str("length"))
            .map_err(thrown)?
            .as_f64()
            .unwrap_or(0.0);
        // The scenario's lists by their length, as the text's are
        // (`Scenario::from_json`), before their items are read.
        let list_max = match path {
            "obstacles" => Some(crate::scenario::limits::MAX_OBSTACLES),
            "events" => Some(crate::scenario::limits::MAX_EVENTS),
            _ => None,
        };
        if let Some(max) = list_max.filter(|&max| length > max as f64) {
            return Err(ScenarioError::TooMany {
                field: path.to_owned(),
                what: path.to_owned(),
                max,
                got: length as usize,
            });
        }
        if length > budget.values as f64 {
            return Err(at(&format!(
                "an array of {} items is too long (see docs/LIMITS.md)",
                crate::error::Number(length)
            )));
        }
        let length = length as u32;
        let mut items = Vec::with_capacity(length as usize);
        for i in 0..length {
            let child = format!("{path}[{i}]");
            let item = js_sys::Reflect::get_u32(value, i).map_err(|e| threw(&child, &e))?;
            items.push(from_js_at(&item, &child, depth + 1, budget)?);
        }
        return Ok(Value::Array(items));
    }
    let keys = js_object_keys(value).map_err(thrown)?;
    if keys.length() as usize > budget.values {
        return Err(at(&format!(
            "an object with {} keys is too large (see docs/LIMITS.md)",
            keys.length()
        )));
    }
    let mut map = Map::new();
    for i in 0..keys.length() {
        let key = keys.get(i);
        if key
            .dyn_ref::<js_sys::JsString>()
            .is_some_and(|k| k.length() > MAX_JS_STRING)
        {
            return Err(at(&format!("a key longer than {MAX_JS_STRING} characters")));
        }
        let Some(name) = key.as_string() else {
            continue;
        };
        let shown = crate::error::quote_key(&name);
        let child = if path.is_empty() {
            shown
        } else {
            format!("{path}.{shown}")
        };
        let item = js_sys::Reflect::get(value, &key).map_err(|e| threw(&child, &e))?;
        map.insert(name, from_js_at(&item, &child, depth + 1, budget)?);
    }
    Ok(Value::Object(map))
}

// The TypeScript types the signatures below name (`Scenario`, `Outcome`,
// ...): copied into the generated `.d.ts` by wasm-bindgen. Without this
// section the signatures name types that do not exist (tests/packages fails).
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &str = include_str!("wasm_types.d.ts");

/// Serializes a result for JavaScript (plain objects, `null` for `None`).
fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    Ok(value.serialize(&Serializer::json_compatible())?)
}

/// "a number", "a Symbol"…: what a JavaScript argument is, for messages.
fn js_kind(value: &JsValue) -> &'static str {
    if value.is_undefined() {
        "undefined"
    } else if value.is_null() {
        "null"
    } else if value.as_bool().is_some() {
        "a boolean"
    } else if value.as_f64().is_some() {
        "a number"
    } else if value.is_string() {
        "a string"
    } else if value.is_symbol() {
        "a Symbol"
    } else if value.is_bigint() {
        "a BigInt"
    } else if value.is_function() {
        "a function"
    } else {
        "an object"
    }
}

/// A wrong argument: names it and says what it must be.
fn bad_argument(name: &str, expected: &str, value: &JsValue) -> ScenarioError {
    ScenarioError::InvalidParameter {
        field: name.to_owned(),
        problem: format!("must be {expected} (got {})", js_kind(value)),
    }
}

/// A string argument (at most [`MAX_JS_STRING`] characters).
fn string_arg(value: &JsValue, name: &str) -> Result<String, ScenarioError> {
    match value.dyn_ref::<js_sys::JsString>() {
        Some(s) if s.length() <= MAX_JS_STRING => Ok(String::from(s)),
        Some(_) => Err(bad_argument(name, "a short string", value)),
        None => Err(bad_argument(name, "a string", value)),
    }
}
