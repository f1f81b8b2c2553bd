//! quadturn: the neuromechanical model of mouse walking and turning of "Speed-dependent turning
//! strategies in quadrupedal locomotion" (a planar rigid body on four limbs, each a stance/swing
//! state machine driven by load, extension and loss-of-balance feedback), with the paper's
//! three turning strategies, the axial-shift stride control, and the measures of its results.
//!
//! Units are CGS: cm, g, s, dyn, rad. Body frame: x forward from the COM, y to the left;
//! positive curvature turns left.

// `!(x > 0.0)` reads "not positive, or NaN" here, on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli_steer;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli_sweep;
#[cfg(not(target_arch = "wasm32"))]
pub mod figures;
pub mod course;
pub mod dynamics;
pub mod geometry;
pub mod limbs;
pub mod metrics;
pub mod params;
pub mod protocol;
pub mod schedule;
pub mod steer;
#[cfg(not(target_arch = "wasm32"))]
pub mod steer_report;
pub mod support;
pub mod sweep;
mod turning_map;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use dynamics::{Failure, FailureReason, Simulation, Snapshot, Stats};
pub use geometry::Limb;
pub use params::{Controls, ParamError, Params};
pub use protocol::{run, Outcome, Protocol};
