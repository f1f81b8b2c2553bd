//! The WebAssembly boundary: the one file that knows wasm-bindgen. Per-frame drawing data is a
//! flat `f64` buffer (and a COM-trace ring) that JavaScript reads through typed-array views
//! over wasm memory; low-rate data (parameter table, presets, readouts, footfalls, protocol
//! results) crosses as serde values. Every call that takes input returns `Result<_, JsError>`.

use crate::dynamics::{self, Snapshot};
use crate::geometry::Limb;
use crate::limbs::Phase;
use crate::metrics::{duty_ratios, recent};
use crate::params::{spec_by_name, Controls, Group, ParamError, Params, TABLE};
use crate::course::{CourseSpec, DEFAULT_RADIUS};
use crate::dynamics::MAX_PUSH;
use crate::protocol::{self, Protocol, Steering, CONTROL_PERIOD, SLEW_TIME};
use crate::schedule::{self, Runner, Schedule};
use crate::steer::{Pilot, Policy, PolicyKind, CONFIGURATIONS, PILOT_SLEW_TIMES};
use crate::sweep::{run_group, Cell, Strategy};
use glam::DVec2;
use serde::Serialize;
use std::collections::BTreeMap;
use wasm_bindgen::prelude::*;

// ---- private helpers -------------------------------------------------------------------

fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(js_err)
}

/// Parameters from a JS object: either full `Params` ({body, controls, variant, numerics}) or a
/// flat object of table names (`{propulsion: 330, "lateral-force": 100}`); missing values
/// take their defaults. Every value is validated.
fn params_from_js(value: JsValue) -> Result<Params, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(Params::default());
    }
    let nested = ["body", "controls", "variant", "numerics"]
        .iter()
        .any(|k| js_sys::Reflect::has(&value, &JsValue::from_str(k)).unwrap_or(false));
    let params = if nested {
        serde_wasm_bindgen::from_value::<Params>(value).map_err(|e| js_err(format!("invalid parameters: {e}")))?
    } else {
        if !value.is_object() {
            return Err(js_err(format!("invalid parameters: expected an object, got {}", js_text(&value))));
        }
        let mut p = Params::default();
        let object: &js_sys::Object = value.unchecked_ref();
        for key in js_sys::Object::keys(object).iter() {
            let name = key.as_string().unwrap_or_default();
            let v = js_sys::Reflect::get(&value, &key).unwrap_or(JsValue::UNDEFINED);
            let spec = spec_by_name(&name).ok_or_else(|| {
                let names: Vec<&str> = TABLE.iter().map(|s| s.name).collect();
                js_err(format!("unknown parameter '{name}': valid names are {}", names.join(", ")))
            })?;
            let x = v.as_f64().ok_or_else(|| {
                js_err(format!("invalid {} = {}: not a number; valid range is {}", spec.name, js_text(&v), spec.range_text()))
            })?;
            p.set(spec.id, x);
        }
        p
    };
    params.validate().map_err(js_err)?;
    Ok(params)
}

fn js_text(v: &JsValue) -> String {
    v.as_string().map(|s| format!("'{s}'")).unwrap_or_else(|| format!("{v:?}"))
}

fn control_spec(name: &str) -> Result<&'static crate::params::ParamSpec, JsError> {
    spec_by_name(name).filter(|s| s.group == Group::Controls).ok_or_else(|| {
        let names: Vec<&str> = TABLE.iter().filter(|s| s.group == Group::Controls).map(|s| s.name).collect();
        js_err(format!("unknown control '{name}': valid controls are {}", names.join(", ")))
    })
}

fn get_field(obj: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

fn number_field(obj: &JsValue, key: &str, range: &str) -> Result<Option<f64>, JsError> {
    let v = get_field(obj, key);
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    v.as_f64().map(Some).ok_or_else(|| js_err(format!("invalid {key} = {}: not a number; valid range is {range}", js_text(&v))))
}

/// A goal from JS: {course: "point", x, y} (world cm) | {course: "corner"} | {course: "circle" |
/// "eight", radius}, with `policy`, optional `cruise` (dyn) and `adaptSpeed`.
fn goal_from_js(goal: &JsValue, sim: &dynamics::Simulation, default_cruise: f64) -> Result<(CourseSpec, Policy), JsError> {
    if !goal.is_object() {
        return Err(js_err(format!("invalid goal: expected an object with course and policy, got {}", js_text(goal))));
    }
    let course = get_field(goal, "course").as_string().unwrap_or_default();
    let radius = || -> Result<f64, JsError> { Ok(number_field(goal, "radius", "[2, 100] cm")?.unwrap_or(DEFAULT_RADIUS)) };
    let spec = match course.as_str() {
        "point" => {
            let need = |k: &str| number_field(goal, k, "[-10000, 10000] cm")?.ok_or_else(|| js_err(format!("missing {k}: a point goal needs x and y (cm)")));
            let (x, y) = (need("x")?, need("y")?);
            let world = DVec2::new(x, y);
            if !world.is_finite() {
                return Err(js_err(ParamError::new("x", x, "[-10000, 10000] cm".into())));
            }
            // Point goals are laid out relative to the animal: x ahead, y to the left.
            let s = sim.state();
            let rel = DVec2::from_angle(-s.yaw).rotate(world - s.pos);
            CourseSpec::Point { x: rel.x, y: rel.y }
        }
        "corner" => CourseSpec::Corner,
        "circle" => CourseSpec::Circle { radius: radius()? },
        "eight" => CourseSpec::Eight { radius: radius()? },
        other => return Err(js_err(format!("invalid course = '{other}': valid courses are point, corner, circle, eight"))),
    };
    spec.validate().map_err(js_err)?;
    let policy_id = get_field(goal, "policy").as_string().unwrap_or_else(|| "paper".into());
    let kind = PolicyKind::parse(&policy_id).map_err(|_| js_err(format!("invalid policy = '{policy_id}': valid policies are {}", PolicyKind::NAMES)))?;
    let cruise = number_field(goal, "cruise", "the turning map's propulsion range, dyn")?.unwrap_or(default_cruise);
    let adapt = get_field(goal, "adaptSpeed");
    let adapt = if adapt.is_undefined() || adapt.is_null() {
        None
    } else {
        Some(adapt.as_bool().ok_or_else(|| js_err(format!("invalid adaptSpeed = {}: valid values are true, false", js_text(&adapt))))?)
    };
    Ok((spec, Policy::new(kind, cruise, adapt).map_err(js_err)?))
}

/// Frame buffer layout: offsets into the `f64` frame, shared with JavaScript by `frameLayout()`.
mod frame {
    pub const T: usize = 0;
    pub const X: usize = 1;
    pub const Y: usize = 2;
    pub const YAW: usize = 3;
    pub const VX: usize = 4;
    pub const VY: usize = 5;
    pub const OMEGA: usize = 6;
    pub const COM_HEIGHT: usize = 7;
    pub const TOTAL_LOAD: usize = 8;
    pub const FAILED: usize = 9;
    pub const STANCE_COUNT: usize = 10;
    pub const PENDULUM: usize = 11; // x, y
    pub const SPINE: usize = 13; // rear x, y, apex x, y, front x, y
    pub const SUPPORT_COUNT: usize = 19;
    pub const SUPPORT: usize = 20; // up to 4 points x, y
    pub const LIMBS: usize = 28;
    // Per limb, LF RF LH RH, LIMB_STRIDE values from LIMBS + i * LIMB_STRIDE:
    pub const PHASE: usize = 0; // 1 stance, 0 swing
    pub const PAW: usize = 1; // x, y
    pub const TARGET: usize = 3; // x, y
    pub const TOUCHDOWN: usize = 5; // x, y
    pub const LOAD: usize = 7;
    pub const FORCE: usize = 8; // x, y
    pub const PHASE_TIME: usize = 10;
    pub const LATERAL: usize = 11; // x, y: the lateral-force part of FORCE
    pub const LIMB_STRIDE: usize = 13;
    pub const LEN: usize = LIMBS + 4 * LIMB_STRIDE;
}

/// Capacity of the COM trace ring, in points.
const TRACE_POINTS: usize = 4000;
/// Simulated time (s) between COM trace points.
const TRACE_INTERVAL: f64 = 0.02;
/// Footfall events kept for readouts and the diagram.
const EVENTS_KEPT: usize = 4000;

fn fill_frame(buf: &mut [f64], s: &Snapshot) {
    use frame::*;
    buf.fill(0.0);
    buf[T] = s.t;
    buf[X] = s.pos.x;
    buf[Y] = s.pos.y;
    buf[YAW] = s.yaw;
    buf[VX] = s.vel.x;
    buf[VY] = s.vel.y;
    buf[OMEGA] = s.omega;
    buf[COM_HEIGHT] = s.com_height;
    buf[TOTAL_LOAD] = s.total_load;
    buf[FAILED] = if s.failure.is_some() { 1.0 } else { 0.0 };
    buf[STANCE_COUNT] = s.limbs.iter().filter(|l| l.phase == Phase::Stance).count() as f64;
    buf[PENDULUM] = s.pendulum_force.x;
    buf[PENDULUM + 1] = s.pendulum_force.y;
    for (k, p) in s.spine.iter().enumerate() {
        buf[SPINE + 2 * k] = p.x;
        buf[SPINE + 2 * k + 1] = p.y;
    }
    buf[SUPPORT_COUNT] = s.support.len().min(4) as f64;
    for (k, p) in s.support.iter().take(4).enumerate() {
        buf[SUPPORT + 2 * k] = p.x;
        buf[SUPPORT + 2 * k + 1] = p.y;
    }
    for (i, l) in s.limbs.iter().enumerate() {
        let o = LIMBS + i * LIMB_STRIDE;
        buf[o + PHASE] = if l.phase == Phase::Stance { 1.0 } else { 0.0 };
        for (off, v) in [(PAW, l.paw), (TARGET, l.target), (TOUCHDOWN, l.touchdown), (FORCE, l.force), (LATERAL, l.lateral)] {
            buf[o + off] = v.x;
            buf[o + off + 1] = v.y;
        }
        buf[o + LOAD] = l.load;
        buf[o + PHASE_TIME] = l.phase_time;
    }
}

/// Live readouts over the last strides (curvature from the last three reference touchdowns).
#[derive(Serialize)]
struct Readout {
    t: f64,
    speed: Option<f64>,
    curvature: Option<f64>,
    radius: Option<f64>,
    stride_frequency: Option<f64>,
    duty_factors: [Option<f64>; 4],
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

#[derive(Serialize)]
struct Preset {
    id: &'static str,
    name: &'static str,
    description: &'static str,
    controls: Controls,
}

fn preset_list() -> Vec<Preset> {
    let c = |propulsion, bending, lateral_force, lateral_shift, axial_shift| Controls { propulsion, bending, lateral_force, lateral_shift, axial_shift };
    vec![
        Preset { id: "straight", name: "Straight walking", description: "About 10 cm/s with a 1 cm axial shift: a symmetric lateral-sequence walk (LH, LF, RH, RF), three paws down most of the time.", controls: c(330.0, 0.0, 0.0, 0.0, 1.0) },
        Preset { id: "bending-slow", name: "Bending at low speed", description: "About 2.4 cm/s: bending the body 0.5 rad turns sharply (radius about 5 cm); the paper's best strategy below 5 cm/s.", controls: c(100.0, 0.5, 0.0, 0.0, 1.0) },
        Preset { id: "lateral-force-medium", name: "Lateral force at medium speed", description: "About 9 cm/s: 200 dyn pushed sideways by each forelimb in stance; the paper's best strategy at 5-15 cm/s.", controls: c(330.0, 0.0, 200.0, 0.0, 1.0) },
        Preset { id: "lateral-shift-fast", name: "Lateral shift at high speed", description: "About 22 cm/s: every paw lands 0.5 cm to the right, so propulsion pushes left; the paper's best strategy at 15-40 cm/s, with 0.4 cm axial shift.", controls: c(850.0, 0.0, 0.0, 0.5, 0.4) },
        Preset { id: "bending-lateral-force", name: "Bending plus lateral force", description: "About 2.2 cm/s: 0.5 rad of bending with 20 dyn of lateral force turns sharper than bending alone (radius about 3.7 cm).", controls: c(100.0, 0.5, 20.0, 0.0, 1.0) },
    ]
}

// ---- exported API ----------------------------------------------------------------------

/// Route Rust panics to the browser console with their message (never a bare "unreachable").
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&JsValue::from_str(&format!("quadturn panicked: {info}")));
    }));
}

/// The parameter table: name, symbol, unit, default, range, step, group, doc of every parameter.
#[wasm_bindgen(js_name = parameterTable)]
pub fn parameter_table() -> Result<JsValue, JsError> {
    to_js(&TABLE)
}

/// The controls' rows of the parameter table, for the sliders.
#[wasm_bindgen(js_name = controlTable)]
pub fn control_table() -> Result<JsValue, JsError> {
    let rows: Vec<_> = TABLE.iter().filter(|s| s.group == Group::Controls).collect();
    to_js(&rows)
}

/// Check one control value; the error names the parameter, the value and the valid range.
#[wasm_bindgen(js_name = checkControl)]
pub fn check_control(name: &str, value: f64) -> Result<(), JsError> {
    let spec = control_spec(name)?;
    let mut p = Params::default();
    p.set(spec.id, value);
    p.controls.validate_against(&p.body).map_err(js_err)
}

/// Presets for the regimes the paper discusses.
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&preset_list())
}

/// Offsets into the frame buffer, by name.
#[wasm_bindgen(js_name = frameLayout)]
pub fn frame_layout() -> Result<JsValue, JsError> {
    use frame::*;
    let pairs: Vec<(&str, usize)> = vec![
        ("t", T), ("x", X), ("y", Y), ("yaw", YAW), ("vx", VX), ("vy", VY), ("omega", OMEGA),
        ("comHeight", COM_HEIGHT), ("totalLoad", TOTAL_LOAD), ("failed", FAILED),
        ("stanceCount", STANCE_COUNT), ("pendulum", PENDULUM), ("spine", SPINE),
        ("supportCount", SUPPORT_COUNT), ("support", SUPPORT), ("limbs", LIMBS),
        ("phase", PHASE), ("paw", PAW), ("target", TARGET), ("touchdown", TOUCHDOWN),
        ("load", LOAD), ("force", FORCE), ("phaseTime", PHASE_TIME), ("lateral", LATERAL), ("limbStride", LIMB_STRIDE),
        ("length", LEN), ("tracePoints", TRACE_POINTS),
    ];
    to_js(&pairs.into_iter().collect::<BTreeMap<_, _>>())
}

/// Run the paper's protocol (as `quadturn run --json`); `duration` (s) scales it.
#[wasm_bindgen(js_name = runProtocol)]
pub fn run_protocol(params: JsValue, duration: Option<f64>) -> Result<JsValue, JsError> {
    let p = params_from_js(params)?;
    let default = Protocol::for_params(&p);
    let protocol = match duration {
        Some(d) => default.scaled_to(d).map_err(js_err)?,
        None => default,
    };
    to_js(&protocol::run(&p, &protocol).map_err(js_err)?)
}

/// The turning strategies and their maxima (the paper's), for the figures view.
#[wasm_bindgen]
pub fn strategies() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        name: &'static str,
        title: &'static str,
        unit: &'static str,
        max: f64,
    }
    let rows: Vec<Row> = Strategy::ALL.iter().map(|s| Row { name: s.name(), title: s.title(), unit: s.unit(), max: s.max() }).collect();
    to_js(&rows)
}

/// Run sweep cells that share propulsion and axial shift, with one warm-up for all of them
/// (each result equals `runProtocol` of that cell). `base`: parameters as for `Simulation`
/// (propulsion, axial-shift, ...); `cells`: an array of objects giving `bending`,
/// `lateral-force` and `lateral-shift` (missing ones 0). Returns one result per cell.
#[wasm_bindgen(js_name = sweepGroup)]
pub fn sweep_group(base: JsValue, cells: JsValue) -> Result<JsValue, JsError> {
    let base = params_from_js(base)?;
    let list: &js_sys::Array = cells.dyn_ref().ok_or_else(|| js_err("cells: expected an array of objects"))?;
    let mut out = Vec::with_capacity(list.length() as usize);
    for (k, item) in list.iter().enumerate() {
        let mut c = Controls { bending: 0.0, lateral_force: 0.0, lateral_shift: 0.0, ..base.controls };
        for st in Strategy::ALL {
            let v = js_sys::Reflect::get(&item, &JsValue::from_str(st.name())).unwrap_or(JsValue::UNDEFINED);
            if v.is_undefined() {
                continue;
            }
            let x = v.as_f64().ok_or_else(|| js_err(format!("cells[{k}]: invalid {} = {}: not a number", st.name(), js_text(&v))))?;
            st.apply(&mut c, x);
        }
        out.push(Cell { index: k, controls: c, intensity: 0.0, s: None });
    }
    let results = run_group(&base, &out).map_err(js_err)?;
    to_js(&results)
}

/// Courses the pilot can follow.
#[wasm_bindgen]
pub fn courses() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: &'static str,
        name: &'static str,
        description: &'static str,
        radius: Option<f64>,
    }
    to_js(&vec![
        Row { id: "point", name: "To a point", description: "Click the canvas: the animal walks to that point.", radius: None },
        Row { id: "corner", name: "Corner in a 40 x 40 cm arena", description: "Along a wall 8 cm from it, then a 90-degree left turn rounded to 6 cm, as in open-field arenas.", radius: None },
        Row { id: "circle", name: "Circle", description: "One counter-clockwise lap of a circle of the given radius.", radius: Some(DEFAULT_RADIUS) },
        Row { id: "eight", name: "Figure eight", description: "A left lap, then a right lap, of circles of the given radius.", radius: Some(DEFAULT_RADIUS) },
    ])
}

/// The pilot's policies.
#[wasm_bindgen]
pub fn policies() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: String,
        name: String,
        description: String,
    }
    let kinds = Strategy::ALL.map(PolicyKind::Fixed).into_iter().chain([PolicyKind::Paper, PolicyKind::Best]);
    let rows: Vec<Row> = kinds
        .map(|k| {
            let name = match k {
                PolicyKind::Fixed(s) => format!("{} only", s.title()),
                PolicyKind::Paper => "Paper: by speed".into(),
                PolicyKind::Best => "Best configuration".into(),
            };
            Row { id: k.id(), name, description: k.describe() }
        })
        .collect();
    to_js(&rows)
}

/// What the pilot can be turning with; `tag` colours the COM trace (0: no pilot).
#[wasm_bindgen]
pub fn configurations() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        tag: u8,
        id: &'static str,
        name: &'static str,
    }
    let rows: Vec<Row> = std::iter::once(Row { tag: 0, id: "manual", name: "No pilot" })
        .chain(CONFIGURATIONS.iter().map(|c| Row { tag: c.tag(), id: c.id, name: c.name }))
        .collect();
    to_js(&rows)
}

/// Example schedules: {id, name, description, start (controls), schedule (the object)}.
#[wasm_bindgen(js_name = exampleSchedules)]
pub fn example_schedules() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Row {
        id: &'static str,
        name: &'static str,
        description: &'static str,
        start: Controls,
        /// The schedule as JSON text (`JSON.parse` it).
        text: &'static str,
    }
    let rows: Vec<Row> = schedule::examples()
        .into_iter()
        .map(|(id, name, description, json)| Row { id, name, description, start: schedule::example_start(id), text: json })
        .collect();
    let out = js_sys::Array::new();
    for r in &rows {
        let o = to_js(r)?;
        let parsed = js_sys::JSON::parse(r.text).map_err(|_| js_err(format!("example schedule '{}' is not JSON", r.id)))?;
        js_sys::Reflect::set(&o, &JsValue::from_str("schedule"), &parsed).map_err(|_| js_err("cannot build the example list"))?;
        out.push(&o);
    }
    Ok(out.into())
}

/// Largest push impulse (g cm/s).
#[wasm_bindgen(js_name = pushLimit)]
pub fn push_limit() -> f64 {
    MAX_PUSH
}

/// The model stepping in the browser, steered while it runs.
#[wasm_bindgen]
#[derive(Clone)]
pub struct Simulation {
    params: Params,
    sim: dynamics::Simulation,
    steering: Steering,
    frame: Vec<f64>,
    trace: Vec<f64>,
    trace_head: usize,
    trace_count: usize,
    next_trace: f64,
    /// Events dropped from the front of the record so far.
    events_dropped: usize,
    /// Configuration tag at each trace point (parallel to `trace`).
    trace_tags: Vec<u8>,
    pilot: Option<Pilot>,
    runner: Option<Runner>,
}

impl Simulation {
    fn build(params: Params) -> Result<Simulation, ParamError> {
        let sim = dynamics::Simulation::with_start(&Params { controls: params.controls.with_asymmetry_gain(0.0), ..params }, params.controls.turn_sign())?;
        Ok(Simulation {
            params,
            sim,
            steering: Steering::new(&params),
            frame: vec![0.0; frame::LEN],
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
    /// A simulation from parameters (see `params_from_js`), starting with straight walking and
    /// ramping the turning asymmetry in, as the paper's protocol does.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue) -> Result<Simulation, JsError> {
        Simulation::build(params_from_js(params)?).map_err(js_err)
    }

    /// Start again from the same parameters and the current control targets.
    pub fn reset(&mut self) -> Result<(), JsError> {
        let params = Params { controls: *self.steering.target(), ..self.params };
        *self = Simulation::build(params).map_err(js_err)?;
        Ok(())
    }

    /// Set one control's target by its table name (`bending`, `lateral-force`, ...). The
    /// model moves to it at a bounded rate.
    #[wasm_bindgen(js_name = setControl)]
    pub fn set_control(&mut self, name: &str, value: f64) -> Result<(), JsError> {
        let spec = control_spec(name)?;
        let mut p = Params { controls: *self.steering.target(), ..self.params };
        p.set(spec.id, value);
        p.controls.validate_against(&p.body).map_err(js_err)?;
        self.steering.set_target(p.controls);
        Ok(())
    }

    /// Set every control's target at once (an object with the table names).
    #[wasm_bindgen(js_name = setControls)]
    pub fn set_controls(&mut self, controls: JsValue) -> Result<(), JsError> {
        let p = params_from_js(controls)?;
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

    pub fn failed(&self) -> bool {
        self.sim.failure().is_some()
    }

    /// Refresh the frame buffer and return its address in wasm memory (`frameLayout` offsets).
    #[wasm_bindgen(js_name = framePtr)]
    pub fn frame_ptr(&mut self) -> *const f64 {
        let snap = self.sim.snapshot();
        fill_frame(&mut self.frame, &snap);
        self.frame.as_ptr()
    }

    #[wasm_bindgen(js_name = frameLen)]
    pub fn frame_len(&self) -> usize {
        self.frame.len()
    }

    /// Address of the COM trace ring: `tracePoints` (x, y) pairs.
    #[wasm_bindgen(js_name = tracePtr)]
    pub fn trace_ptr(&self) -> *const f64 {
        self.trace.as_ptr()
    }

    /// Index of the next trace point to be written (the oldest, once the ring is full).
    #[wasm_bindgen(js_name = traceHead)]
    pub fn trace_head(&self) -> usize {
        self.trace_head
    }

    #[wasm_bindgen(js_name = traceCount)]
    pub fn trace_count(&self) -> usize {
        self.trace_count
    }

    /// Live readouts from the last strides, the start-up stage and the failure, if any.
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
            duty_factors: duty,
            duty_ratio_fore: fore,
            duty_ratio_hind: hind,
            stance_count: self.sim.stance_count(),
            stage: self.steering.stage(t),
            mode: if self.runner.is_some() { "schedule" } else if self.pilot.is_some() { "goal" } else { "manual" },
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

    /// Footfall events from position `from` of the run's record on (for the diagram).
    pub fn footfalls(&self, from: usize) -> Result<JsValue, JsError> {
        let start = from.saturating_sub(self.events_dropped);
        let out: Vec<FootfallOut> = self.sim.events()[start.min(self.sim.events().len())..]
            .iter()
            .enumerate()
            .map(|(k, e)| FootfallOut {
                index: self.events_dropped + start + k,
                limb: e.limb.name(),
                touchdown: e.kind == crate::limbs::Transition::Touchdown,
                t: e.t,
            })
            .collect();
        to_js(&out)
    }

    /// The parameters this simulation was built from, with the current control targets.
    pub fn params(&self) -> Result<JsValue, JsError> {
        to_js(&Params { controls: *self.steering.target(), ..self.params })
    }

    /// Address of the trace's configuration tags: a `tracePoints` u8 ring parallel to the trace.
    #[wasm_bindgen(js_name = traceTagPtr)]
    pub fn trace_tag_ptr(&self) -> *const u8 {
        self.trace_tags.as_ptr()
    }

    /// Hand the controls to the pilot, on a course laid out from the animal's current pose (see
    /// `goal_from_js`). A schedule that was running stops.
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(&mut self, goal: JsValue) -> Result<(), JsError> {
        let (spec, policy) = goal_from_js(&goal, &self.sim, self.steering.target().propulsion)?;
        let pilot = Pilot::new(spec, policy, &self.sim).map_err(js_err)?;
        self.runner = None;
        self.steering.set_slew_times(PILOT_SLEW_TIMES);
        self.pilot = Some(pilot);
        Ok(())
    }

    /// Back to the sliders; they start from what the pilot last applied.
    #[wasm_bindgen(js_name = clearGoal)]
    pub fn clear_goal(&mut self) {
        if self.pilot.take().is_some() {
            let applied = *self.steering.applied();
            self.steering.set_target(applied);
            self.steering.set_slew_times([SLEW_TIME; 5]);
        }
    }

    /// The course being followed: {points, arena, goal} (cm), or null.
    #[wasm_bindgen(js_name = coursePath)]
    pub fn course_path(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Path {
            points: Vec<[f64; 2]>,
            arena: Option<Vec<[f64; 2]>>,
            goal: [f64; 2],
        }
        let Some(p) = &self.pilot else { return Ok(JsValue::NULL) };
        let c = &p.course;
        let pts = c.points.iter().step_by(4).chain(c.points.last()).map(|q| [q.x, q.y]).collect();
        to_js(&Path { points: pts, arena: c.arena.map(|a| a.iter().map(|q| [q.x, q.y]).collect()), goal: [c.end().x, c.end().y] })
    }

    /// The pilot's state, or null without a goal.
    #[wasm_bindgen(js_name = steerStatus)]
    pub fn steer_status(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct Status {
            course: String,
            policy: String,
            configuration: &'static str,
            configuration_name: &'static str,
            tag: u8,
            desired_curvature: Option<f64>,
            progress: f64,
            path_error: Option<f64>,
            reached: bool,
            finished: bool,
            time_to_goal: Option<f64>,
            elapsed: f64,
            path_error_rms: Option<f64>,
            path_error_max: Option<f64>,
            fell: bool,
        }
        let Some(p) = &self.pilot else { return Ok(JsValue::NULL) };
        let conf = p.decision.map(|d| &CONFIGURATIONS[d.configuration]);
        to_js(&Status {
            course: p.course.spec.label(),
            policy: p.policy.kind.id(),
            configuration: conf.map_or("none", |c| c.id),
            configuration_name: conf.map_or("not yet", |c| c.name),
            tag: p.tag(),
            desired_curvature: p.decision.map(|d| d.desired_curvature),
            progress: p.progress(&self.sim),
            path_error: p.course.follow_path().then_some(p.tracker.error),
            reached: p.finished.is_some_and(|f| f.1),
            finished: p.finished.is_some(),
            time_to_goal: p.finished.filter(|f| f.1).map(|f| f.0 - p.started),
            elapsed: p.finished.map_or(self.sim.time(), |f| f.0) - p.started,
            path_error_rms: p.path_error_rms(),
            path_error_max: p.path_error_max(),
            fell: self.sim.failure().is_some(),
        })
    }

    /// A push: an impulse (g cm/s, world frame) on the body, at most `pushLimit()` in size.
    pub fn push(&mut self, jx: f64, jy: f64) -> Result<(), JsError> {
        self.sim.push(DVec2::new(jx, jy)).map_err(js_err)
    }

    /// An exact copy in the same state (trace, goal and schedule too) that runs on its own.
    pub fn fork(&self) -> Simulation {
        self.clone()
    }

    /// Start a schedule now (times and touchdown counts from now); it overrides the sliders and
    /// any goal until it is cleared. Errors name the step, the field, the value and the range.
    #[wasm_bindgen(js_name = setSchedule)]
    pub fn set_schedule(&mut self, schedule: JsValue) -> Result<(), JsError> {
        let v: schedule::Value = serde_wasm_bindgen::from_value(schedule).map_err(|e| js_err(format!("invalid schedule: {e}")))?;
        let s = Schedule::from_value(&v, &self.params.body).map_err(js_err)?;
        self.clear_goal();
        self.runner = Some(Runner::new(s, &self.sim));
        Ok(())
    }

    /// Stop the schedule; the sliders take over from the controls it left.
    #[wasm_bindgen(js_name = clearSchedule)]
    pub fn clear_schedule(&mut self) {
        self.runner = None;
    }

    /// {steps, applied: [{index, trigger, triggerTime, at}], done}, or null.
    #[wasm_bindgen(js_name = scheduleStatus)]
    pub fn schedule_status(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct AppliedOut {
            index: usize,
            trigger: String,
            trigger_time: f64,
            at: f64,
        }
        #[derive(Serialize)]
        struct Status {
            steps: usize,
            applied: Vec<AppliedOut>,
            done: bool,
        }
        let Some(r) = &self.runner else { return Ok(JsValue::NULL) };
        let applied = r
            .applied()
            .into_iter()
            .map(|a| AppliedOut { index: a.index, trigger: r.schedule.steps[a.index].trigger.describe(), trigger_time: a.trigger_time - r.start, at: a.applied_at - r.start })
            .collect();
        to_js(&Status { steps: r.schedule.steps.len(), applied, done: r.done() })
    }
}
