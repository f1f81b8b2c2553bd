#![allow(dead_code)]
use quadturn::{run, Controls, Outcome, Params, Protocol};

pub fn controls(propulsion: f64, bending: f64, lateral_force: f64, lateral_shift: f64, axial_shift: f64) -> Controls {
    Controls { propulsion, bending, lateral_force, lateral_shift, axial_shift }
}

pub fn params(c: Controls) -> Params {
    Params { controls: c, ..Params::default() }
}

/// The protocol's default run at these controls.
pub fn outcome(c: Controls) -> Outcome {
    let p = params(c);
    run(&p, &Protocol::for_params(&p)).expect("valid parameters")
}

/// The same protocol at a different integration step.
pub fn outcome_at_dt(c: Controls, dt: f64) -> Outcome {
    let mut p = params(c);
    let protocol = Protocol::for_params(&p);
    p.numerics.dt = dt;
    run(&p, &protocol).expect("valid parameters")
}

/// The keys of the standard run's outcome pinned by tests/fixtures/standard_run.json, compared
/// natively (tests/numerics.rs) and through the wasm API (tests/wasm.rs, in camelCase).
pub const PINNED_KEYS: [&str; 17] = [
    "stable",
    "speed",
    "curvature",
    "curvature_spread",
    "stride_frequency",
    "stride_frequencies",
    "strides",
    "gait_locked",
    "phase_lags",
    "straight_curvature",
    "straight_baseline",
    "steady",
    "duty_factors",
    "duty_ratio_fore",
    "duty_ratio_hind",
    "strides_measured",
    "duration",
];
