//! # munav
//!
//! µNav — *Robust Navigation in an Unknown Environment With Minimal Sensing
//! and Representation* (F. Mastrogiovanni, A. Sgorbissa, R. Zaccaria, IEEE
//! Trans. SMC-B 39(1), 2009) — with the Bug2 and artificial-potential-field
//! baselines it is compared against (and Bug1, DistBug, TangentBug and wall
//! following), a 2-D world to run them in, and the paper's scenario
//! families.
//!
//! The core is plain Rust on [`nalgebra`] types and does not know it may run
//! in a browser; the only module that touches `wasm-bindgen` is `wasm`
//! (compiled for `wasm32` only).
//!
//! Units: metres, seconds, radians; angles are positive counter-clockwise.
//! Two frames appear: the **world frame** (fixed, the scenario's coordinates)
//! and the **robot frame F_R** (origin on the robot, x axis along its current
//! direction of motion). Every vector's doc says which frame it lives in.
//!
//! Module map, in layers: each module uses only the layers above it in this
//! list (checked by `tests/layers.rs`; `ARCHITECTURE.md` draws it).
//!
//! - [`math`], [`error`], [`geometry`]: the one implementation of sin,
//!   atan2, exp… (libm) on every target; the crate's error type; points,
//!   segments and capsules.
//! - [`world`]: obstacles, the arena and the occupancy-grid obstacle
//!   ([`world::occupancy`]); closest-obstacle and collision queries.
//! - [`sensor`]: the percept (what the robot senses, in F_R) and its noise
//!   model.
//! - [`control`]: the interface every navigation algorithm implements, and
//!   the algorithms, one module each: [`control::munav`], [`control::bug2`],
//!   [`control::apf`], [`control::bug1`], [`control::distbug`],
//!   [`control::tangent_bug`], [`control::wall_follower`]
//!   ([`control::boundary`]: the boundary following the bug family shares).
//! - [`scenario`]: the JSON scenario format and its validation,
//!   deterministic generators for the paper's scenario families
//!   ([`scenario::presets`]) and the MovingAI, ROS map_server and picture
//!   importers ([`scenario::import`]).
//! - [`sim`]: the fixed-step simulation loop, outcome and recorder.
//! - [`analysis`]: the shortest-path yardstick, the experiment harness
//!   (native only) and SVG drawings.
//! - front ends: `wasm` (the JavaScript binding, `wasm32` only) and the
//!   `munav` command-line tool (`src/main.rs`, `src/cli/`).
//!
//! # Example
//!
//! Run µNav around a box between start and goal (the same snippet is in the
//! README):
//!
//! ```
//! use munav::sim::{Simulation, Status};
//! use munav::{Algorithm, Scenario};
//!
//! let scenario = Scenario::from_json(
//!     r#"{ "version": 1, "start": [0, 0], "goal": [8, 0],
//!          "obstacles": [{ "type": "rect", "min": [3, -1], "max": [5, 1] }] }"#,
//! )?;
//! let mut sim = Simulation::new(&scenario, Algorithm::MuNav)?;
//! let outcome = sim.run(scenario.max_steps);
//! assert_eq!(outcome.status, Status::Reached);
//! assert_eq!(outcome.contacts, 0);
//! // The recorder holds the path (world frame, m) and every detector.
//! let alpha_hat = sim.recorder().channel_by_name("alpha_hat");
//! assert_eq!(alpha_hat.map(<[f64]>::len), Some(sim.recorder().len()));
//! println!("{} steps, {:.2} m", outcome.steps, outcome.path_length);
//! # Ok::<(), munav::ScenarioError>(())
//! ```
//!
//! # Targets
//!
//! What the crate compiles depends on the target. Its two cargo features,
//! `wasm-core` and `wasm-maps` (both default), choose what the wasm32
//! binding exports (the core module and the maps module of the npm package,
//! built one feature at a time by `scripts/build-wasm.sh`); natively they
//! change nothing. Natively it is the library plus `analysis::experiments` (the harness behind
//! `munav experiments`) and the `munav` command-line tool (`cargo install
//! munav`; its `rayon` and `clap` dependencies are native-only). On
//! `wasm32-unknown-unknown` it is the library plus the `wasm` module, the
//! JavaScript binding (wasm-bindgen), which the npm package `munav` wraps;
//! the `wasm-bindgen`, `js-sys` and `serde-wasm-bindgen` dependencies exist
//! only there. docs.rs documents both targets. The scenario format's version
//! policy and the crate's semver policy are in `docs/FORMAT.md` and
//! `CHANGELOG.md`.

#![forbid(unsafe_code)]

pub mod analysis;
pub mod control;
pub mod error;
pub mod geometry;
pub mod math;
pub mod scenario;
pub mod sensor;
pub mod sim;
pub mod world;

#[cfg(all(
    target_arch = "wasm32",
    any(feature = "wasm-core", feature = "wasm-maps")
))]
pub mod wasm;

pub use control::{Algorithm, Controller, Decision};
pub use error::ScenarioError;
pub use scenario::Scenario;
pub use sim::{Outcome, Simulation, Status};

// The crates whose types the public API names, at the versions it uses.
/// The `nalgebra` the crate's types are made of (points and vectors), at
/// the version it uses: a controller of one's own names its `Vector2`.
pub use nalgebra;
/// The `rand_chacha` whose `ChaCha8Rng` [`Controller::step`] is given (the
/// simulation's seeded generator), at the version the crate uses.
pub use rand_chacha;

#[cfg(test)]
mod xorshift;
#[cfg(test)]
pub(crate) use xorshift::xorshift64;
