//! Control beyond the paper: courses, the pilot that steers the model along them from a turning
//! map of its own steady turns, sequenced control changes (schedules), and the report of every
//! policy on every course.
//!
//! Imports the model (and, natively, the output helpers); nothing of experiments or the front
//! doors.

pub mod configuration;
pub mod course;
pub mod course_run;
pub mod pilot;
pub mod policy;
#[cfg(not(target_arch = "wasm32"))]
pub mod report;
pub mod schedule;
pub mod turning_map;
#[rustfmt::skip]
mod turning_map_data;
