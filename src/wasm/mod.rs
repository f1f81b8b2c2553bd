//! The WebAssembly boundary: the one folder that knows wasm-bindgen. Per-frame drawing data is a
//! flat `f64` buffer (and a COM-trace ring) that JavaScript reads through typed-array views
//! over wasm memory; low-rate data (parameter table, presets, readouts, footfalls, protocol
//! results) crosses as serde values, named by one rule (`casing`: camelCase keys, controls by
//! the parameter table's names). Every call that takes input returns `Result<_, JsError>`.
//!
//! A front door: each file one concern, all thin over the layers below. `casing` names the
//! values that cross; `convert` reads and writes JS values; `tables` the parameter table and the
//! lists the page builds controls from; `frame` the per-frame buffer; `simulation` the stepping
//! model; `steering` its goals and schedules; `sweeps` whole protocol runs for the figure
//! workers. `types.d.ts` declares the data objects for TypeScript (the exports name them with
//! `unchecked_return_type` and `unchecked_param_type`); tests/types/ keeps it in sync.

mod casing;
mod convert;
mod frame;
mod simulation;
mod steering;
mod sweeps;
mod tables;

pub use simulation::Simulation;
pub use sweeps::{heatmap_colour, panel_column, panel_csv, panel_plan, run_protocol};
pub use tables::*;

use wasm_bindgen::prelude::*;

/// The TypeScript declarations of the data objects, placed into quadturn.d.ts by wasm-bindgen
/// (the text stays out of the .wasm file).
#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = include_str!("types.d.ts");

/// Run by `init()`: Rust panics go to the console with their message (never a bare
/// "unreachable"). Calling it again changes nothing.
#[wasm_bindgen(start)]
fn start() {
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&JsValue::from_str(&format!("quadturn panicked: {info}")));
    }));
}
