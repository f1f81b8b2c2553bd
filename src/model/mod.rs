//! The paper's model: the parameter table, body geometry and the turning asymmetries, limb
//! loads and the inverted pendulum, the limbs' state machines, the equations of motion with
//! event location, the measures, and the paper's protocol.
//!
//! This layer is the specification made executable. It imports nothing of the crate outside
//! `model/`: no experiments, steering, command line or wasm.

pub mod dynamics;
pub mod geometry;
pub mod interactive;
pub mod limbs;
pub mod metrics;
pub mod params;
pub mod protocol;
pub mod strategy;
pub mod support;
