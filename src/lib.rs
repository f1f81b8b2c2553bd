//! quadturn: the neuromechanical model of mouse walking and turning of "Speed-dependent turning
//! strategies in quadrupedal locomotion" (a planar rigid body on four limbs, each a stance/swing
//! state machine driven by load, extension and loss-of-balance feedback), with the paper's
//! three turning strategies, the axial-shift stride control, and the measures of its results.
//!
//! Units are CGS: cm, g, s, dyn, rad. Body frame: x forward from the COM, y to the left;
//! positive curvature turns left.
//!
//! The folders are the layers (docs/ARCHITECTURE.md); each imports only the ones below it:
//!
//! ```text
//!   cli/  wasm/              front doors: parse input, call the layers below, format output
//!   experiments/  steering/  what is done with the model: sweeps and figures; pilot, schedules
//!   model/                   the paper: parameters, geometry, loads, limbs, dynamics, protocol
//!   output                   file and progress helpers (no model knowledge)
//! ```

// `!(x > 0.0)` reads "not positive, or NaN" here, on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod experiments;
pub mod model;
#[cfg(not(target_arch = "wasm32"))]
pub mod output;
pub mod steering;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use model::dynamics::{Failure, FailureReason, Simulation, Snapshot, Stats};
pub use model::geometry::Limb;
pub use model::params::{Controls, ParamError, Params};
pub use model::protocol::{run, Outcome, Protocol};
