//! Experiments on the model: sweeps of the protocol over grids of propulsion, intensity and
//! axial shift (with shared warm-ups and shards), the confirmation of the maxima read off them,
//! and the paper's figures regenerated from them.
//!
//! Imports the model (and, natively, the output helpers); nothing of steering or the front doors.

#[cfg(not(target_arch = "wasm32"))]
pub mod claims;
pub mod colour;
#[cfg(not(target_arch = "wasm32"))]
pub mod confirm;
#[cfg(not(target_arch = "wasm32"))]
pub mod figures;
pub mod memo;
pub mod panels;
pub mod presets;
pub mod scaling;
pub mod sweep;
pub mod sweep_file;
