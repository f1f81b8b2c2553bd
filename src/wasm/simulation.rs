//! The model stepping in the browser: the `Simulation` facade (controls, time, frame buffer,
//! COM trace, readouts and their steady-turn verdict, footfalls, pushes, the settled start).
//! Goals and schedules are in `steering.rs`.

use super::convert::{control_spec, get_field, js_err, js_text, keys, number, params_from_js, to_js};
use super::frame::{fill_frame, offsets, EVENTS_KEPT, TRACE_INTERVAL, TRACE_POINTS};
use crate::model::dynamics;
use crate::model::geometry::Limb;
use crate::model::interactive::{self, Judgement, LiveRun, Steering, Unsteady, Verdict, MEASURE_STRIDES, PATIENCE_STRIDES, SETTLE_STRIDES};
use crate::model::limbs::Transition;
use crate::model::metrics::{duty_ratios, recent};
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::{estimated_stride_period, DutyFactors, CONTROL_PERIOD};
use crate::steering::pilot::Pilot;
use crate::steering::schedule::Runner;
use glam::DVec2;
use serde::Serialize;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// Live readouts over the last strides, judged by the figures' steady-turn rule
/// (`interactive::judge`).
#[derive(Serialize)]
struct Readout {
    t: f64,
    /// Over the last three reference strides; None after a fall.
    speed: Option<f64>,
    /// The mean curvature of the judged strides, for a steady gait only.
    curvature: Option<f64>,
    radius: Option<f64>,
    state: Verdict,
    unsteady: Option<Unsteady>,
    spread: Option<f64>,
    strides: usize,
    strides_needed: usize,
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
    /// Time (s) of the last push: the gait is judged again from there.
    pub(super) pushed_at: f64,
}

/// Straight baselines already run (`interactive::straight_baseline`), by the straight
/// parameters: a few per page, and each costs a run of the protocol.
const BASELINES_KEPT: usize = 64;
thread_local! {
    static BASELINES: RefCell<Vec<(Params, bool)>> = const { RefCell::new(Vec::new()) };
}

fn straight_baseline(params: &Params) -> bool {
    let key = Params { controls: params.controls.with_asymmetry_gain(0.0), ..*params };
    if let Some(known) = BASELINES.with_borrow(|b| b.iter().find(|(p, _)| *p == key).map(|(_, v)| *v)) {
        return known;
    }
    let v = interactive::straight_baseline(&key);
    BASELINES.with_borrow_mut(|b| {
        if b.len() >= BASELINES_KEPT {
            b.remove(0);
        }
        b.push((key, v));
    });
    v
}

/// Longest a settled start runs off-screen, in estimated strides past the protocol's start
/// (its settling, measured and patience strides, twice over).
const SETTLE_LIMIT_STRIDES: f64 = 2.0 * (SETTLE_STRIDES + MEASURE_STRIDES + PATIENCE_STRIDES) as f64;
/// Longest one `advanceStride()` goes on without a touchdown of the reference forelimb (s).
const STRIDE_LIMIT: f64 = 10.0;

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
            pushed_at: 0.0,
        })
    }

    /// The reference forelimb of the readouts: LF, RF for a right turn (as the protocol).
    fn reference(&self) -> Limb {
        if self.steering.target().turn_sign() < 0.0 {
            Limb::RF
        } else {
            Limb::LF
        }
    }

    /// The live verdict on the gait (`interactive::judge`).
    fn judgement(&self) -> Judgement {
        let applied = *self.steering.applied();
        let params = Params { controls: applied, ..self.params };
        let t = self.sim.time();
        let run = LiveRun {
            events: self.sim.events(),
            reference: self.reference(),
            since: self.steering.changed_at().max(self.pushed_at),
            now: t,
            starting: t < self.steering.start_end(),
            fallen: self.sim.failure().is_some(),
            straight: applied.is_straight(),
            body_length: self.params.body.length,
            stride_period: estimated_stride_period(&params),
        };
        interactive::judge(&run, || straight_baseline(&params))
    }

    /// Ticks until the next touchdown of `limb` (or `limit` s, or a fall); seconds advanced.
    fn until_touchdown(&mut self, limb: Limb, limit: f64) -> f64 {
        let (t0, n0) = (self.sim.time(), self.touchdowns(limb));
        while self.sim.failure().is_none() && self.touchdowns(limb) == n0 && self.sim.time() < t0 + limit {
            self.tick(CONTROL_PERIOD);
        }
        self.sim.time() - t0
    }

    /// Touchdowns of `limb` in the whole run (those dropped from the record included).
    fn touchdowns(&self, limb: Limb) -> usize {
        self.events_dropped + self.sim.events().iter().filter(|e| e.limb == limb && e.kind == Transition::Touchdown).count()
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
                self.steering.hold(c, t);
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

    /// Advance by `seconds` of simulated time (0 to 1 s per call), in the protocol's control
    /// ticks. Stops at a fall. A run advanced in whole ticks is the same however its time is
    /// split into calls.
    pub fn advance(&mut self, seconds: f64) -> Result<(), JsError> {
        if !(seconds.is_finite() && (0.0..=1.0).contains(&seconds)) {
            return Err(js_err(ParamError::new("seconds", seconds, "[0, 1] s".into())));
        }
        // Whole control ticks where `seconds` is a number of them: then any split of a run into
        // calls (a frame's, a trial run's) takes the same ticks, and gives the same run.
        let ticks = (seconds / CONTROL_PERIOD).round();
        if self.runner.is_none() && (ticks * CONTROL_PERIOD - seconds).abs() < 1e-9 {
            for _ in 0..ticks as usize {
                if self.sim.failure().is_some() {
                    break;
                }
                self.tick(CONTROL_PERIOD);
            }
            return Ok(());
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

    /// Advance to the next touchdown of the reference forelimb (LF, RF in a right turn): one
    /// stride, or less the first time. Stops at a fall, and after 10 s without one. Returns the
    /// seconds advanced.
    #[wasm_bindgen(js_name = advanceStride)]
    pub fn advance_stride(&mut self) -> f64 {
        let limb = self.reference();
        self.until_touchdown(limb, STRIDE_LIMIT)
    }

    /// Start again from the same parameters and the current control targets, and run the start
    /// off-screen as the measuring protocol does (8 strides of straight walking, the turn ramped
    /// in over 6), then on until the readout can judge the gait (its settling and measured
    /// strides, longer while it waits for a steady one), and to at least `at_least` seconds:
    /// what a person then sees is the settled gait. It takes a few milliseconds; the readout's
    /// verdict (`state`) is then `straight`, `turning`, `not_steady` or `fallen` (or still
    /// `settling` past the longest pre-run, 48 strides).
    pub fn settle(&mut self, at_least: Option<f64>) -> Result<(), JsError> {
        let at_least = at_least.unwrap_or(0.0);
        if !(at_least.is_finite() && (0.0..=600.0).contains(&at_least)) {
            return Err(js_err(ParamError::new("at_least", at_least, "[0, 600] s".into())));
        }
        let params = Params { controls: *self.steering.target(), ..self.params };
        *self = Simulation::build(params).map_err(js_err)?;
        self.steering = Steering::protocol_start(&params);
        let limit = (self.steering.start_end() + SETTLE_LIMIT_STRIDES * estimated_stride_period(&params)).max(at_least);
        let limb = self.reference();
        // The verdict changes at the reference forelimb's touchdowns: judged there only.
        let (mut seen, mut judged) = (usize::MAX, false);
        while self.sim.failure().is_none() && self.sim.time() < limit {
            if self.sim.time() >= self.steering.start_end() && self.touchdowns(limb) != seen {
                seen = self.touchdowns(limb);
                judged = !matches!(self.judgement().verdict, Verdict::Starting | Verdict::Settling);
            }
            if judged && self.sim.time() >= at_least - 1e-9 {
                break;
            }
            self.tick(CONTROL_PERIOD);
        }
        Ok(())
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

    /// Live readouts: speed, stride frequency and duty factors over the last three strides; the
    /// verdict on the gait by the figures' steady-turn rule over the last strides, and the
    /// curvature and radius of a steady one; the start-up stage, who drives the controls and
    /// the failure, if any. After a fall every measure is null.
    #[wasm_bindgen(unchecked_return_type = "Readout")]
    pub fn readout(&self) -> Result<JsValue, JsError> {
        let target = *self.steering.target();
        let failed = self.sim.failure().is_some();
        // One window of the last three strides, for the measures that are not judged.
        let window = recent(self.sim.events(), self.reference(), 3).filter(|_| !failed);
        let j = self.judgement();
        let duty = window.as_ref().map_or([None; 4], |w| w.duty_factors);
        let (fore, hind) = j.curvature.map_or((None, None), |k| duty_ratios(&duty, k));
        let t = self.sim.time();
        let r = Readout {
            t,
            speed: window.as_ref().map(|w| w.speed),
            curvature: j.curvature,
            radius: j.curvature.filter(|k| k.abs() > 1e-6).map(|k| 1.0 / k),
            state: j.verdict,
            unsteady: j.why,
            spread: j.spread,
            strides: j.strides,
            strides_needed: j.needed,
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
    /// The readout judges the gait again from the push on.
    pub fn push(&mut self, jx: f64, jy: f64) -> Result<(), JsError> {
        self.sim.push(DVec2::new(jx, jy)).map_err(js_err)?;
        self.pushed_at = self.sim.time();
        Ok(())
    }

    /// An exact copy in the same state (trace, goal and schedule too) that runs on its own.
    pub fn fork(&self) -> Simulation {
        self.clone()
    }
}
