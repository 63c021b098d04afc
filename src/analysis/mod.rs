//! What is computed *about* runs rather than during them: the shortest-path
//! yardstick, the yardstick of a planner that knows its position and maps
//! what it senses ([`explorer`]), the experiment harness behind `munav
//! experiments` (native only) and the SVG drawings of worlds and
//! trajectories.

#[cfg(not(target_arch = "wasm32"))]
pub mod experiments;
pub mod explorer;
pub mod shortest;
pub mod svg;
