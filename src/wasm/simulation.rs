//! The model stepping in the browser: the `Simulation` facade (controls, time, frame buffer,
//! COM trace, readouts, footfalls, pushes). Goals and schedules are in `steering.rs`.

use super::convert::{control_spec, get_field, js_err, js_text, keys, number, params_from_js, to_js};
use super::frame::{fill_frame, offsets, EVENTS_KEPT, TRACE_INTERVAL, TRACE_POINTS};
use crate::model::dynamics;
use crate::model::geometry::Limb;
use crate::model::interactive::Steering;
use crate::model::limbs::Transition;
use crate::model::metrics::{duty_ratios, recent};
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::{DutyFactors, CONTROL_PERIOD};
use crate::steering::pilot::Pilot;
use crate::steering::schedule::Runner;
use glam::DVec2;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Live readouts over the last strides (curvature from the last three reference touchdowns).
#[derive(Serialize)]
struct Readout {
    t: f64,
    speed: Option<f64>,
    curvature: Option<f64>,
    radius: Option<f64>,
    stride_frequency: Option<f64>,
    /// By limb, as `Outcome.dutyFactors` has them.
    duty_factors: DutyFactors,
    duty_ratio_fore: Option<f64>,
    duty_ratio_hind: Option<f64>,
    stance_count: usize,
    /// "warm-up", "ramp" or "steering": where the start-up protocol is.
    stage: &'static str,
    /// "manual", "goal" (the pilot steers) or "schedule".
    mode: &'static str,
    failure: Option<FailureReadout>,
    target: Controls,
    applied: Controls,
}

#[derive(Serialize)]
struct FailureReadout {
    time: f64,
    reason: dynamics::FailureReason,
    text: String,
    stance_limbs: usize,
}

#[derive(Serialize)]
struct FootfallOut {
    /// Position of this event in the run's whole record.
    index: usize,
    limb: &'static str,
    touchdown: bool,
    t: f64,
}

/// The model stepping in the browser, steered while it runs.
#[wasm_bindgen]
#[derive(Clone)]
pub struct Simulation {
    pub(super) params: Params,
    pub(super) sim: dynamics::Simulation,
    pub(super) steering: Steering,
    pub(super) frame: Vec<f64>,
    pub(super) trace: Vec<f64>,
    pub(super) trace_head: usize,
    pub(super) trace_count: usize,
    pub(super) next_trace: f64,
    /// Events dropped from the front of the record so far.
    pub(super) events_dropped: usize,
    /// Configuration tag at each trace point (parallel to `trace`).
    pub(super) trace_tags: Vec<u8>,
    pub(super) pilot: Option<Pilot>,
    pub(super) runner: Option<Runner>,
}

impl Simulation {
    pub(super) fn build(params: Params) -> Result<Simulation, ParamError> {
        let sim = dynamics::Simulation::with_start(&Params { controls: params.controls.with_asymmetry_gain(0.0), ..params }, params.controls.turn_sign())?;
        Ok(Simulation {
            params,
            sim,
            steering: Steering::new(&params),
            frame: vec![0.0; offsets::LEN],
            trace: vec![0.0; 2 * TRACE_POINTS],
            trace_head: 0,
            trace_count: 0,
            next_trace: 0.0,
            events_dropped: 0,
            trace_tags: vec![0; TRACE_POINTS],
            pilot: None,
            runner: None,
        })
    }

    fn push_trace(&mut self) {
        let p = self.sim.state().pos;
        self.trace[2 * self.trace_head] = p.x;
        self.trace[2 * self.trace_head + 1] = p.y;
        self.trace_tags[self.trace_head] = self.pilot.as_ref().map_or(0, |p| p.tag());
        self.trace_head = (self.trace_head + 1) % TRACE_POINTS;
        self.trace_count = (self.trace_count + 1).min(TRACE_POINTS);
    }

    fn tick(&mut self, h: f64) {
        let t = self.sim.time();
        let c = match &mut self.runner {
            Some(r) => {
                let c = r.update(&self.sim);
                self.steering.hold(c);
                c
            }
            None => self.steering.update(t, h),
        };
        self.sim.apply_controls(c);
        self.sim.advance(h);
        if let Some(p) = &mut self.pilot {
            p.update(&self.sim, &mut self.steering, h);
        }
        if self.sim.time() >= self.next_trace {
            self.push_trace();
            self.next_trace = self.sim.time() + TRACE_INTERVAL;
        }
        let n = self.sim.events().len();
        if n > 2 * EVENTS_KEPT {
            self.sim.discard_events_before(n - EVENTS_KEPT);
            self.events_dropped += n - EVENTS_KEPT;
        }
    }
}

#[wasm_bindgen]
impl Simulation {
    /// A simulation from parameters (a flat object of table names, or nested as `Params`;
    /// missing values take their defaults), starting with straight walking and ramping the
    /// turning asymmetry in, as the paper's protocol does. Call `free()` when done with it.
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_optional_param_type = "ParamsInput")] params: JsValue) -> Result<Simulation, JsError> {
        Simulation::build(params_from_js(params)?).map_err(js_err)
    }

    /// Start again from the same parameters and the current control targets.
    pub fn reset(&mut self) -> Result<(), JsError> {
        let params = Params { controls: *self.steering.target(), ..self.params };
        *self = Simulation::build(params).map_err(js_err)?;
        Ok(())
    }

    /// Set one control's target by its table name (`bending`, `lateral-force`, ...), in the
    /// control's unit. The model moves to it at a bounded rate.
    /// `value` must be a number: text such as `'0.3'` is refused, named as given, not coerced.
    #[wasm_bindgen(js_name = setControl)]
    pub fn set_control(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "ControlName")] name: &str,
        #[wasm_bindgen(unchecked_param_type = "number")] value: JsValue,
    ) -> Result<(), JsError> {
        let spec = control_spec(name)?;
        let mut p = Params { controls: *self.steering.target(), ..self.params };
        p.set(spec.id, number(&value, spec)?);
        p.controls.validate_against(&p.body).map_err(js_err)?;
        self.steering.set_target(p.controls);
        Ok(())
    }

    /// Set several controls' targets at once, by their table names; the others keep theirs.
    /// They are checked together: on an error none is set.
    #[wasm_bindgen(js_name = setControls)]
    pub fn set_controls(&mut self, #[wasm_bindgen(unchecked_param_type = "Partial<Controls>")] controls: JsValue) -> Result<(), JsError> {
        if !controls.is_object() || js_sys::Array::is_array(&controls) {
            return Err(js_err(format!("invalid controls: expected an object of controls by name, got {}", js_text(&controls))));
        }
        let mut p = Params { controls: *self.steering.target(), ..self.params };
        for name in keys(&controls) {
            let spec = control_spec(&name)?;
            p.set(spec.id, number(&get_field(&controls, &name), spec)?);
        }
        p.controls.validate_against(&p.body).map_err(js_err)?;
        self.steering.set_target(p.controls);
        Ok(())
    }

    /// Advance by `seconds` of simulated time (0 to 1 s per call). Stops at a fall.
    pub fn advance(&mut self, seconds: f64) -> Result<(), JsError> {
        if !(seconds.is_finite() && (0.0..=1.0).contains(&seconds)) {
            return Err(js_err(ParamError::new("seconds", seconds, "[0, 1] s".into())));
        }
        let end = self.sim.time() + seconds;
        while self.sim.failure().is_none() && self.sim.time() < end - 1e-12 {
            let mut h = CONTROL_PERIOD.min(end - self.sim.time());
            if let Some(r) = &self.runner {
                h = r.tick_length(self.sim.time(), self.params.numerics.dt, h);
            }
            self.tick(h);
        }
        Ok(())
    }

    /// Advance by one integration step.
    pub fn step(&mut self) {
        if self.sim.failure().is_none() {
            self.tick(self.params.numerics.dt);
        }
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Integration step (s).
    pub fn dt(&self) -> f64 {
        self.params.numerics.dt
    }

    /// Whether the model has fallen (it stays where it fell until `reset()`).
    pub fn failed(&self) -> bool {
        self.sim.failure().is_some()
    }

    /// Refresh the frame buffer and return its address in wasm memory: `frameLen()` f64 values
    /// at `frameLayout()` offsets. A view over it goes stale when memory grows (views.js).
    #[wasm_bindgen(js_name = framePtr)]
    pub fn frame_ptr(&mut self) -> *const f64 {
        let snap = self.sim.snapshot();
        fill_frame(&mut self.frame, &snap);
        self.frame.as_ptr()
    }

    /// Values in the frame buffer (`frameLayout().length`).
    #[wasm_bindgen(js_name = frameLen)]
    pub fn frame_len(&self) -> usize {
        self.frame.len()
    }

    /// Address of the COM trace ring in wasm memory: `tracePoints` (x, y) pairs of f64 (cm),
    /// a point every 0.02 s of simulated time.
    #[wasm_bindgen(js_name = tracePtr)]
    pub fn trace_ptr(&self) -> *const f64 {
        self.trace.as_ptr()
    }

    /// Index of the next trace point to be written (the oldest, once the ring is full).
    #[wasm_bindgen(js_name = traceHead)]
    pub fn trace_head(&self) -> usize {
        self.trace_head
    }

    /// Points written to the trace ring so far, at most `tracePoints`.
    #[wasm_bindgen(js_name = traceCount)]
    pub fn trace_count(&self) -> usize {
        self.trace_count
    }

    /// Live readouts from the last strides, the start-up stage and the failure, if any.
    #[wasm_bindgen(unchecked_return_type = "Readout")]
    pub fn readout(&self) -> Result<JsValue, JsError> {
        let target = *self.steering.target();
        let reference = if target.turn_sign() < 0.0 { Limb::RF } else { Limb::LF };
        let events = self.sim.events();
        // One window of the last three strides; its last curvature is the last three touchdowns'.
        let window = recent(events, reference, 3);
        let curv = window.as_ref().and_then(|w| w.curvatures.last().copied());
        let duty = window.as_ref().map_or([None; 4], |w| w.duty_factors);
        let (fore, hind) = curv.map_or((None, None), |k| duty_ratios(&duty, k));
        let t = self.sim.time();
        let r = Readout {
            t,
            speed: window.as_ref().map(|w| w.speed),
            curvature: curv,
            radius: curv.filter(|k| k.abs() > 1e-6).map(|k| 1.0 / k),
            stride_frequency: window.as_ref().map(|w| w.stride_frequency),
            duty_factors: DutyFactors::from_array(duty),
            duty_ratio_fore: fore,
            duty_ratio_hind: hind,
            stance_count: self.sim.stance_count(),
            stage: self.steering.stage(t),
            mode: if self.runner.is_some() {
                "schedule"
            } else if self.pilot.is_some() {
                "goal"
            } else {
                "manual"
            },
            failure: self.sim.failure().map(|f| FailureReadout {
                time: f.time,
                reason: f.reason,
                text: format!("{} ({} limbs in stance)", f.reason.describe(), f.stance_limbs),
                stance_limbs: f.stance_limbs,
            }),
            target,
            applied: *self.steering.applied(),
        };
        to_js(&r)
    }

    /// Footfall events from position `from` of the run's record on (for the diagram); the
    /// oldest are dropped after a few thousand, so an index may have gone.
    #[wasm_bindgen(unchecked_return_type = "Footfall[]")]
    pub fn footfalls(&self, from: usize) -> Result<JsValue, JsError> {
        let start = from.saturating_sub(self.events_dropped);
        let out: Vec<FootfallOut> = self.sim.events()[start.min(self.sim.events().len())..]
            .iter()
            .enumerate()
            .map(|(k, e)| FootfallOut {
                index: self.events_dropped + start + k,
                limb: e.limb.name(),
                touchdown: e.kind == Transition::Touchdown,
                t: e.t,
            })
            .collect();
        to_js(&out)
    }

    /// The parameters this simulation was built from, with the current control targets
    /// (valid input for `new Simulation()` and `runProtocol()`).
    #[wasm_bindgen(unchecked_return_type = "Params")]
    pub fn params(&self) -> Result<JsValue, JsError> {
        to_js(&Params { controls: *self.steering.target(), ..self.params })
    }

    /// Address of the trace's configuration tags: a `tracePoints` u8 ring parallel to the trace
    /// (`configurations()` tags: what the pilot was turning with at each point).
    #[wasm_bindgen(js_name = traceTagPtr)]
    pub fn trace_tag_ptr(&self) -> *const u8 {
        self.trace_tags.as_ptr()
    }

    /// A push: an impulse (g cm/s, world frame) on the body, at most `pushLimit()` in size.
    pub fn push(&mut self, jx: f64, jy: f64) -> Result<(), JsError> {
        self.sim.push(DVec2::new(jx, jy)).map_err(js_err)
    }

    /// An exact copy in the same state (trace, goal and schedule too) that runs on its own.
    pub fn fork(&self) -> Simulation {
        self.clone()
    }
}
