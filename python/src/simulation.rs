//! `quadturn.Simulation`: the model stepping under a controller written in Python. A thin
//! wrapper of `model::dynamics::Simulation`: controls change at once (validated), time moves on
//! by `advance` or `step` (without the GIL), pushes are impulses, and the state, the limbs'
//! phases, the snapshot, the footfall record and the failure are read back.

use crate::columns::footfall_columns;
use crate::convert::{invalid, number, params_from, py_name, value_error, Accept, Parsed};
use crate::interrupt::{check, interruptible};
use glam::DVec2;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pythonize::pythonize;
use quadturn::model::dynamics::{self, MAX_PUSH};
use quadturn::model::geometry::Limb;
use quadturn::model::params::{Group, Params, TABLE};
use quadturn::model::protocol::Protocol;

/// Longest `advance` in one call (s): as long as the longest run the CLI takes.
const MAX_ADVANCE: f64 = 1e5;

/// Advances longer than this (simulated s) run where Ctrl-C stops them.
const INTERRUPTIBLE_FROM: f64 = 1.0;

/// The model stepping under your control: a planar body on four limbs, from Eqs. 1-6 of the
/// paper. Units are CGS: cm, g, s, dyn, rad; world frame x, y with yaw counter-clockwise from x.
///
/// Simulation(*, warm_up=False, **parameters)
///
/// parameters: any of `quadturn.parameters()` by name (propulsion, bending, lateral_force,
/// lateral_shift, axial_shift, the body of Table 1, dt; the CLI's `lateral-force` spelling too)
/// and the readings (displacement_reference, bending_frame, bending_com); defaults from the
/// table. The model starts on four staggered paws at about its straight-walking speed.
///
/// warm_up: if True, first walk straight (turning controls zero, propulsion and axial shift as
/// given) through the warm-up of the paper's protocol (8 strides; `time` is then its length),
/// then apply the turning controls given, at once. The start is that of `quadturn.run`'s
/// protocol in length, stepped in one piece (so not bit for bit its warm-up).
///
/// A fall is a state, not an error: `failure` says when and why, and time stops there.
#[pyclass(module = "quadturn", name = "Simulation")]
#[derive(Clone)]
pub struct Simulation {
    sim: dynamics::Simulation,
}

impl Simulation {
    /// Controls changed by the keyword arguments, checked against the body, applied at once.
    fn change_controls(&mut self, values: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        let parsed = params_from(values, Accept::ControlsOnly)?;
        let mut p = Params { controls: *self.sim.controls(), ..*self.sim.params() };
        for s in TABLE.iter().filter(|s| parsed.has(s.id)) {
            p.set(s.id, parsed.params.get(s.id));
        }
        self.sim.set_controls(p.controls).map_err(|e| parsed.error(e))
    }
}

fn build(py: Python<'_>, parsed: &Parsed, warm_up: bool) -> PyResult<dynamics::Simulation> {
    parsed.validate()?;
    let p = parsed.params;
    if !warm_up {
        return dynamics::Simulation::new(&p).map_err(|e| parsed.error(e));
    }
    // The protocol's warm-up: straight walking, with the stagger of the turn to come.
    let straight = Params { controls: p.controls.with_asymmetry_gain(0.0), ..p };
    let mut sim = dynamics::Simulation::with_start(&straight, p.controls.turn_sign()).map_err(|e| parsed.error(e))?;
    let warmup = Protocol::for_params(&p).warmup;
    py.detach(|| sim.advance(warmup));
    sim.set_controls(p.controls).map_err(|e| parsed.error(e))?;
    Ok(sim)
}

#[pymethods]
impl Simulation {
    #[new]
    #[pyo3(signature = (*, warm_up=false, **parameters))]
    fn new(py: Python<'_>, warm_up: bool, parameters: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let parsed = params_from(parameters, Accept::Simulation)?;
        Ok(Simulation { sim: build(py, &parsed, warm_up)? })
    }

    /// Advance by `seconds` of simulated time (s, 0 to 100000), in integration steps of at
    /// most `dt`; events inside a step are located and applied there. Stops at a fall; Ctrl-C
    /// stops it between two steps (KeyboardInterrupt, the model where it got to).
    fn advance(&mut self, py: Python<'_>, seconds: &Bound<'_, PyAny>) -> PyResult<()> {
        let range = format!("[0, {MAX_ADVANCE}] s");
        let d = number("seconds", seconds, &range)?;
        if !(0.0..=MAX_ADVANCE).contains(&d) {
            return Err(invalid("seconds", seconds, &range));
        }
        let sim = &mut self.sim;
        // A short advance (a controller's tick) returns in well under a millisecond; a long one
        // runs where Ctrl-C can stop it, between two steps.
        if d <= INTERRUPTIBLE_FROM {
            py.detach(|| sim.advance(d));
            return Ok(());
        }
        interruptible(py, |stop| sim.advance_until_stopped(d, &check(stop)))
    }

    /// Advance by one integration step of `dt` seconds.
    fn step(&mut self) {
        self.sim.step();
    }

    /// Set one control at once: `set_control("lateral_force", 100)` (dyn; the table's units:
    /// propulsion dyn, bending rad, lateral_force dyn, lateral_shift cm, axial_shift cm). Stance
    /// paws stay where they are; the next touchdowns follow the new controls.
    fn set_control(&mut self, py: Python<'_>, name: &Bound<'_, PyAny>, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let values = PyDict::new(py);
        values.set_item(name, value)?;
        self.change_controls(Some(&values))
    }

    /// Set several controls at once, together: `set_controls(bending=0.5, axial_shift=1)`.
    /// Controls not named keep their values.
    #[pyo3(signature = (**controls))]
    fn set_controls(&mut self, controls: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        self.change_controls(controls)
    }

    /// A push: a horizontal impulse (jx, jy) in g cm/s (= dyn s), world frame, on the body: the
    /// COM velocity jumps by (jx, jy) / m. Its magnitude is at most `quadturn.MAX_PUSH`.
    fn push(&mut self, jx: &Bound<'_, PyAny>, jy: &Bound<'_, PyAny>) -> PyResult<()> {
        let range = format!("[-{MAX_PUSH}, {MAX_PUSH}] g cm/s");
        let (x, y) = (number("jx", jx, &range)?, number("jy", jy, &range)?);
        for (name, obj, v) in [("jx", jx, x), ("jy", jy, y)] {
            if !v.is_finite() {
                return Err(invalid(name, obj, &range));
            }
        }
        self.sim.push(DVec2::new(x, y)).map_err(value_error)
    }

    /// Simulated time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Integration step (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.sim.params().numerics.dt
    }

    /// The controls in force, by Python name: propulsion (dyn), bending (rad), lateral_force
    /// (dyn), lateral_shift (cm), axial_shift (cm).
    #[getter]
    fn controls<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize(py, self.sim.controls())?)
    }

    /// Every parameter in force, as `run()["params"]` gives them: body, controls, variant
    /// (the readings), numerics.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize(py, self.sim.params())?)
    }

    /// The body's state: t (s), x, y (COM, cm), yaw (rad), vx, vy (cm/s), omega (rad/s), path
    /// (distance the COM has travelled, cm).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.sim.state();
        let out = PyDict::new(py);
        for (k, v) in
            [("t", self.sim.time()), ("x", s.pos.x), ("y", s.pos.y), ("yaw", s.yaw), ("vx", s.vel.x), ("vy", s.vel.y), ("omega", s.omega), ("path", s.path)]
        {
            out.set_item(k, v)?;
        }
        Ok(out)
    }

    /// Each limb's phase, "stance" or "swing", by limb: LF, RF, LH, RH.
    #[getter]
    fn phases<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let out = PyDict::new(py);
        for l in Limb::ALL {
            out.set_item(l.name(), pythonize(py, &self.sim.phase(l))?)?;
        }
        Ok(out)
    }

    /// Everything needed to draw or inspect the model now (world frame): t, pos, yaw, vel,
    /// omega, com_height, limbs (phase, paw, target, touchdown in cm; load, force, lateral in
    /// dyn; phase_time in s), support (the stance paws' hull), spine, pendulum_force,
    /// total_load, failure.
    fn snapshot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize(py, &self.sim.snapshot())?)
    }

    /// The footfall record from event number `start` on (0: all of it), in time order, as numpy
    /// columns of one row per event: limb (LF, RF, LH, RH), kind (touchdown, liftoff_unloaded,
    /// liftoff_extended), t (s), paw_x, paw_y, com_x, com_y (world positions, cm) and path (cm).
    /// Read new events with `footfalls(n)`, n the events read so far.
    #[pyo3(signature = (start=0))]
    fn footfalls<'py>(&self, py: Python<'py>, start: usize) -> PyResult<Bound<'py, PyDict>> {
        let events = self.sim.events();
        footfall_columns(py, &events[start.min(events.len())..])
    }

    /// None while the model stands; after a fall, when and why: time (s), reason,
    /// stance_limbs, and text (the reason in words).
    #[getter]
    fn failure<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let Some(f) = self.sim.failure() else { return Ok(None) };
        let out = pythonize(py, &f)?.cast_into::<PyDict>()?;
        out.set_item("text", f.to_string())?;
        Ok(Some(out.into_any()))
    }

    /// An independent copy at this instant (to try a control ahead without touching this one).
    fn copy(&self) -> Simulation {
        self.clone()
    }

    fn __copy__(&self) -> Simulation {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Simulation {
        self.clone()
    }

    fn __repr__(&self) -> String {
        let s = self.sim.state();
        let c = self.sim.controls();
        let controls: Vec<String> = TABLE
            .iter()
            .filter(|r| r.group == Group::Controls)
            .map(|r| format!("{}={}", py_name(r.name), Params { controls: *c, ..Params::default() }.get(r.id)))
            .collect();
        let fell = self.sim.failure().map_or(String::new(), |f| format!(", fell: {f}"));
        format!("Simulation(t={:.4} s, x={:.3} cm, y={:.3} cm, yaw={:.4} rad; {}{fell})", self.sim.time(), s.pos.x, s.pos.y, s.yaw, controls.join(", "))
    }
}
