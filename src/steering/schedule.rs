//! Sequenced steering commands: a timeline of control changes applied during a run, each at a
//! given time or at a given touchdown (and phase of that limb's stride), optionally ramped.
//!
//! A schedule is JSON:
//! `{"steps": [{"t": 3, "set": {"propulsion": 150}, "ramp": 1},
//!             {"touchdown": "LF", "count": 12, "phase": 0.5, "set": {"bending": 0.6}}]}`.
//! Times and touchdown counts start when the schedule starts.

use crate::model::dynamics::Simulation;
use crate::model::geometry::Limb;
use crate::model::limbs::Transition;
use crate::model::metrics::{mean_and_spread, measure_window};
use crate::model::params::{spec_by_name, Body, Controls, Group, ParamError, ParamId, Params, TABLE};
use crate::model::protocol::{estimated_stride_period, CONTROL_PERIOD};
use crate::steering::course_run::{reference_limb, TrajectoryPoint};
use serde::{de, Deserialize, Deserializer, Serialize};
use std::collections::BTreeMap;
use std::fmt;

/// A schedule that cannot be used: the message names the step, the field, the value and what
/// is valid.
#[derive(Clone, Debug, PartialEq)]
pub struct ScheduleError(pub String);

impl fmt::Display for ScheduleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ScheduleError {}

/// When a step applies.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Trigger {
    /// Seconds after the schedule starts.
    Time(f64),
    /// The `count`-th touchdown of `limb` after the start, plus `phase` of that limb's stride
    /// period (the time since its previous touchdown).
    Touchdown { limb: Limb, count: u32, phase: f64 },
}

impl Trigger {
    pub fn describe(&self) -> String {
        match *self {
            Trigger::Time(t) => format!("t = {t} s"),
            Trigger::Touchdown { limb, count, phase } => {
                let delay = if phase > 0.0 { format!(" + {phase} stride") } else { String::new() };
                format!("{} touchdown {count}{delay}", limb.name())
            }
        }
    }
}

/// One change of the controls.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    pub trigger: Trigger,
    /// New values of some controls.
    pub set: Vec<(ParamId, f64)>,
    /// Seconds over which they move linearly from their values at the trigger (0: at once).
    pub ramp: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Schedule {
    pub steps: Vec<Step>,
}

pub const DURATION_RANGE: &str = "(0, 100000] s";
const MAX_STEPS: usize = 1000;
const TIME_RANGE: (f64, f64) = (0.0, 1e5);
const RAMP_RANGE: (f64, f64) = (0.0, 1e4);
const COUNT_RANGE: (u32, u32) = (1, 100_000);

pub fn check_duration(d: f64) -> Result<(), ParamError> {
    if d.is_finite() && d > 0.0 && d <= 1e5 {
        Ok(())
    } else {
        Err(ParamError::new("duration", d, DURATION_RANGE.into()))
    }
}

/// A JSON value as any serde format gives it (serde_json natively, a JS object through
/// serde-wasm-bindgen), so the browser build carries no JSON parser of its own.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Null,
    Bool(bool),
    Number(f64),
    String(String),
    Array(Vec<Value>),
    Object(BTreeMap<String, Value>),
}

impl Value {
    fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            _ => None,
        }
    }
    fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(s) => Some(s),
            _ => None,
        }
    }
    fn as_array(&self) -> Option<&Vec<Value>> {
        match self {
            Value::Array(a) => Some(a),
            _ => None,
        }
    }
    fn as_object(&self) -> Option<&BTreeMap<String, Value>> {
        match self {
            Value::Object(o) => Some(o),
            _ => None,
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Null => f.write_str("null"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Number(x) => write!(f, "{x}"),
            Value::String(s) => write!(f, "\"{s}\""),
            Value::Array(_) => f.write_str("an array"),
            Value::Object(_) => f.write_str("an object"),
        }
    }
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
        struct V;
        impl<'de> de::Visitor<'de> for V {
            type Value = Value;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a JSON value")
            }
            fn visit_unit<E>(self) -> Result<Value, E> {
                Ok(Value::Null)
            }
            fn visit_none<E>(self) -> Result<Value, E> {
                Ok(Value::Null)
            }
            fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
                Value::deserialize(d)
            }
            fn visit_bool<E>(self, b: bool) -> Result<Value, E> {
                Ok(Value::Bool(b))
            }
            fn visit_f64<E>(self, x: f64) -> Result<Value, E> {
                Ok(Value::Number(x))
            }
            fn visit_i64<E>(self, x: i64) -> Result<Value, E> {
                Ok(Value::Number(x as f64))
            }
            fn visit_u64<E>(self, x: u64) -> Result<Value, E> {
                Ok(Value::Number(x as f64))
            }
            fn visit_str<E>(self, s: &str) -> Result<Value, E> {
                Ok(Value::String(s.to_string()))
            }
            fn visit_string<E>(self, s: String) -> Result<Value, E> {
                Ok(Value::String(s))
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut a: A) -> Result<Value, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = a.next_element()? {
                    v.push(x);
                }
                Ok(Value::Array(v))
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut a: A) -> Result<Value, A::Error> {
                let mut m = BTreeMap::new();
                while let Some((k, x)) = a.next_entry::<String, Value>()? {
                    m.insert(k, x);
                }
                Ok(Value::Object(m))
            }
        }
        d.deserialize_any(V)
    }
}

fn number(v: &Value, at: &str, (lo, hi): (f64, f64), unit: &str) -> Result<f64, ScheduleError> {
    let range = format!("[{lo}, {hi}]{unit}");
    let x = v.as_f64().ok_or_else(|| ScheduleError(format!("invalid {at} = {v}: valid range is a number in {range}")))?;
    if (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(ScheduleError(format!("invalid {at} = {x}: valid range is {range}")))
    }
}

impl Schedule {
    /// Parse and check a schedule for a body (the limits of lateral and axial shift depend on it).
    pub fn from_json(text: &str, body: &Body) -> Result<Schedule, ScheduleError> {
        let v: Value = serde_json::from_str(text).map_err(|e| ScheduleError(format!("invalid schedule: not JSON ({e})")))?;
        Schedule::from_value(&v, body)
    }

    pub fn from_value(v: &Value, body: &Body) -> Result<Schedule, ScheduleError> {
        let obj = v.as_object().ok_or_else(|| ScheduleError("invalid schedule: expected an object {\"steps\": [...]}".into()))?;
        if let Some(k) = obj.keys().find(|k| *k != "steps") {
            return Err(ScheduleError(format!("unknown schedule field '{k}': the valid field is steps")));
        }
        let steps = obj.get("steps").and_then(Value::as_array).ok_or_else(|| ScheduleError("invalid schedule: missing steps (an array)".into()))?;
        if steps.is_empty() || steps.len() > MAX_STEPS {
            return Err(ScheduleError(format!("invalid steps: {} entries; valid is 1 to {MAX_STEPS}", steps.len())));
        }
        let out: Result<Vec<Step>, ScheduleError> = steps.iter().enumerate().map(|(i, s)| parse_step(i, s, body)).collect();
        Ok(Schedule { steps: out? })
    }

    /// A duration that covers the schedule: 5 s past the last timed step and its ramp, and for
    /// touchdown steps their count of strides at the starting controls' stride period.
    pub fn default_duration(&self, params: &Params) -> f64 {
        let stride = estimated_stride_period(params);
        self.steps
            .iter()
            .map(|s| {
                s.ramp
                    + match s.trigger {
                        Trigger::Time(t) => t,
                        Trigger::Touchdown { count, phase, .. } => (count as f64 + phase) * stride,
                    }
            })
            .fold(0.0, f64::max)
            + 5.0
    }
}

fn parse_step(i: usize, v: &Value, body: &Body) -> Result<Step, ScheduleError> {
    let at = |f: &str| format!("steps[{i}].{f}");
    let obj = v.as_object().ok_or_else(|| ScheduleError(format!("invalid steps[{i}]: expected an object with t or touchdown, and set")))?;
    const FIELDS: [&str; 6] = ["t", "touchdown", "count", "phase", "set", "ramp"];
    if let Some(k) = obj.keys().find(|k| !FIELDS.contains(&k.as_str())) {
        return Err(ScheduleError(format!("unknown field {}: valid fields are {}", at(k), FIELDS.join(", "))));
    }
    let trigger = match (obj.get("t"), obj.get("touchdown")) {
        (Some(t), None) => {
            if obj.contains_key("count") || obj.contains_key("phase") {
                return Err(ScheduleError(format!("{}: count and phase go with touchdown, not with t", at("t"))));
            }
            Trigger::Time(number(t, &at("t"), TIME_RANGE, " s")?)
        }
        (None, Some(l)) => {
            let name = l.as_str().unwrap_or("");
            let limb = Limb::ALL
                .into_iter()
                .find(|x| x.name() == name)
                .ok_or_else(|| ScheduleError(format!("invalid {} = {l}: valid range is one of LF, RF, LH, RH", at("touchdown"))))?;
            let (lo, hi) = COUNT_RANGE;
            let c = obj.get("count").ok_or_else(|| ScheduleError(format!("missing {}: the touchdown's number, {lo} to {hi}", at("count"))))?;
            let count =
                c.as_f64()
                    .filter(|n| n.fract() == 0.0 && (lo as f64..=hi as f64).contains(n))
                    .ok_or_else(|| ScheduleError(format!("invalid {} = {c}: valid range is whole numbers {lo} to {hi}", at("count"))))? as u32;
            let phase = match obj.get("phase") {
                None => 0.0,
                Some(p) => {
                    let x = p.as_f64().filter(|x| (0.0..1.0).contains(x));
                    x.ok_or_else(|| ScheduleError(format!("invalid {} = {p}: valid range is [0, 1) of a stride", at("phase"))))?
                }
            };
            Trigger::Touchdown { limb, count, phase }
        }
        (Some(_), Some(_)) => return Err(ScheduleError(format!("steps[{i}]: give t or touchdown, not both"))),
        (None, None) => return Err(ScheduleError(format!("steps[{i}]: missing its trigger: t (s) or touchdown (LF, RF, LH, RH) with count"))),
    };
    let ramp = obj.get("ramp").map_or(Ok(0.0), |r| number(r, &at("ramp"), RAMP_RANGE, " s"))?;
    let set = obj.get("set").and_then(Value::as_object).ok_or_else(|| ScheduleError(format!("missing {}: an object of control values", at("set"))))?;
    if set.is_empty() {
        return Err(ScheduleError(format!("invalid {}: it sets no control", at("set"))));
    }
    let mut out = Vec::new();
    for (name, value) in set {
        let controls: Vec<&str> = TABLE.iter().filter(|s| s.group == Group::Controls).map(|s| s.name).collect();
        let spec = spec_by_name(name)
            .filter(|s| s.group == Group::Controls)
            .ok_or_else(|| ScheduleError(format!("unknown control {}: valid controls are {}", at(&format!("set.{name}")), controls.join(", "))))?;
        let where_ = at(&format!("set.{}", spec.name));
        let x = value.as_f64().ok_or_else(|| ScheduleError(format!("invalid {where_} = {value}: valid range is a number in {}", spec.range_text())))?;
        // Each value on its own, against the table and this body (|s| < h, a < D): every value
        // a ramp passes through then lies between two valid ones, and so is valid too.
        let mut p = Params { body: *body, ..Params::default() };
        p.controls = Controls { lateral_shift: 0.0, axial_shift: 0.0, ..p.controls };
        p.set(spec.id, x);
        p.controls.validate_against(body).map_err(|e| ScheduleError(format!("{where_}: {e}")))?;
        out.push((spec.id, x));
    }
    Ok(Step { trigger, set: out, ramp })
}

/// A step that has applied.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Applied {
    pub index: usize,
    /// When its trigger happened (s, simulation time).
    pub trigger_time: f64,
    /// When the change was applied: the trigger time for timed steps (ticks are split at it),
    /// at most one integration step after a touchdown.
    pub applied_at: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Ramp {
    id: ParamId,
    from: f64,
    to: f64,
    t0: f64,
    length: f64,
}

/// A schedule running on a simulation.
#[derive(Clone, Debug)]
pub struct Runner {
    pub schedule: Schedule,
    pub start: f64,
    controls: Controls,
    /// Touchdowns seen since the start, per limb, and the last two touchdown times.
    counts: [u32; 4],
    last_touchdown: [Option<f64>; 4],
    /// Due time of each step once known (timed steps at once, touchdown steps when it happens).
    due: Vec<Option<(f64, f64)>>,
    fired: Vec<Option<Applied>>,
    ramps: Vec<Ramp>,
    seen_until: f64,
    stride_estimate: f64,
}

impl Runner {
    /// Start `schedule` now on `sim`, from its current controls.
    pub fn new(schedule: Schedule, sim: &Simulation) -> Runner {
        let start = sim.time();
        let mut last_touchdown = [None; 4];
        for e in sim.events().iter().filter(|e| e.kind == Transition::Touchdown) {
            last_touchdown[e.limb.index()] = Some(e.t);
        }
        let due = schedule
            .steps
            .iter()
            .map(|s| match s.trigger {
                Trigger::Time(t) => Some((start + t, start + t)),
                Trigger::Touchdown { .. } => None,
            })
            .collect();
        let n = schedule.steps.len();
        Runner {
            schedule,
            start,
            controls: *sim.controls(),
            counts: [0; 4],
            last_touchdown,
            due,
            fired: vec![None; n],
            ramps: Vec::new(),
            seen_until: start,
            stride_estimate: estimated_stride_period(sim.params()),
        }
    }

    /// Length of the next control tick from time t: at most `max`, ending at the next known due
    /// time, and one integration step while a touchdown step waits for its touchdown.
    pub fn tick_length(&self, t: f64, dt: f64, max: f64) -> f64 {
        let mut h = max;
        for (d, f) in self.due.iter().zip(&self.fired) {
            match (d, f) {
                (Some((_, at)), None) if *at > t + 1e-12 => h = h.min(at - t),
                (None, None) => h = h.min(dt),
                _ => {}
            }
        }
        h
    }

    /// See the touchdowns since the last call, apply every step due by now, and return the
    /// controls for the tick that starts now.
    pub fn update(&mut self, sim: &Simulation) -> Controls {
        let now = sim.time();
        let new: Vec<(Limb, f64)> =
            sim.events().iter().rev().take_while(|e| e.t > self.seen_until).filter(|e| e.kind == Transition::Touchdown).map(|e| (e.limb, e.t)).collect();
        for &(limb, t) in new.iter().rev() {
            let i = limb.index();
            self.counts[i] += 1;
            let period = self.last_touchdown[i].map_or(self.stride_estimate, |prev| t - prev);
            self.last_touchdown[i] = Some(t);
            for (k, step) in self.schedule.steps.iter().enumerate() {
                if let Trigger::Touchdown { limb: l, count, phase } = step.trigger {
                    if l == limb && count == self.counts[i] && self.due[k].is_none() {
                        let at = t + phase * period;
                        self.due[k] = Some((at, at.max(now)));
                    }
                }
            }
        }
        if let Some(last) = sim.events().last() {
            self.seen_until = self.seen_until.max(last.t);
        }
        // Fire in trigger order; a later step overrides an earlier one on the same control.
        let mut ready: Vec<usize> = (0..self.due.len()).filter(|&k| self.fired[k].is_none() && self.due[k].is_some_and(|(_, at)| at <= now + 1e-12)).collect();
        ready.sort_by(|&a, &b| self.due[a].map(|d| d.0).unwrap_or(0.0).total_cmp(&self.due[b].map(|d| d.0).unwrap_or(0.0)).then(a.cmp(&b)));
        for k in ready {
            let (trigger_time, _) = self.due[k].unwrap_or((now, now));
            self.fired[k] = Some(Applied { index: k, trigger_time, applied_at: now });
            let step = &self.schedule.steps[k];
            for &(id, to) in &step.set {
                let from = self.value(id, now);
                self.ramps.retain(|r| r.id != id);
                self.ramps.push(Ramp { id, from, to, t0: now, length: step.ramp });
            }
        }
        let mut p = Params { controls: self.controls, ..Params::default() };
        for r in &self.ramps {
            p.set(r.id, ramp_value(r, now));
        }
        self.ramps.retain(|r| now < r.t0 + r.length);
        self.controls = p.controls;
        self.controls
    }

    fn value(&self, id: ParamId, now: f64) -> f64 {
        self.ramps.iter().find(|r| r.id == id).map_or_else(|| Params { controls: self.controls, ..Params::default() }.get(id), |r| ramp_value(r, now))
    }

    /// Steps applied so far, in the order they applied.
    pub fn applied(&self) -> Vec<Applied> {
        let mut a: Vec<Applied> = self.fired.iter().flatten().copied().collect();
        a.sort_by(|x, y| x.applied_at.total_cmp(&y.applied_at).then(x.index.cmp(&y.index)));
        a
    }

    /// Every step has applied and every ramp has ended.
    pub fn done(&self) -> bool {
        self.fired.iter().all(Option::is_some) && self.ramps.is_empty()
    }
}

fn ramp_value(r: &Ramp, now: f64) -> f64 {
    if r.length <= 0.0 || now >= r.t0 + r.length {
        r.to
    } else {
        r.from + (r.to - r.from) * ((now - r.t0) / r.length).max(0.0)
    }
}

/// What the run did between two applied steps (or the start and the end).
#[derive(Clone, Debug, Serialize)]
pub struct Segment {
    pub from: f64,
    pub to: f64,
    /// The controls at the end of the segment.
    pub controls: Controls,
    /// Mean speed (cm/s) and Menger curvature (1/cm, positive left) at the touchdowns of the
    /// reference forelimb (LF, or RF when the controls turn right); None with too few strides.
    pub speed: Option<f64>,
    pub curvature: Option<f64>,
    pub strides: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct SequenceReport {
    pub applied: Vec<AppliedReport>,
    /// Steps whose trigger never came.
    pub not_applied: Vec<usize>,
    pub segments: Vec<Segment>,
    pub fell: bool,
    pub failure: Option<String>,
    pub duration: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct AppliedReport {
    pub index: usize,
    pub trigger: String,
    pub trigger_time: f64,
    pub applied_at: f64,
}

/// Run a schedule from a start at `params` for `duration` seconds (or until a fall).
pub fn run(params: &Params, schedule: &Schedule, duration: f64) -> Result<(SequenceReport, Vec<TrajectoryPoint>), ParamError> {
    check_duration(duration)?;
    let mut sim = Simulation::new(params)?;
    let mut runner = Runner::new(schedule.clone(), &sim);
    let mut traj: Vec<TrajectoryPoint> = Vec::new();
    while sim.failure().is_none() && sim.time() < duration - 1e-9 {
        let h = runner.tick_length(sim.time(), params.numerics.dt, CONTROL_PERIOD.min(duration - sim.time()));
        let c = runner.update(&sim);
        sim.apply_controls(c);
        sim.advance(h);
        traj.push(TrajectoryPoint::of(&sim));
    }
    runner.update(&sim);
    let applied = runner.applied();
    let mut bounds: Vec<f64> = std::iter::once(0.0).chain(applied.iter().map(|a| a.applied_at)).collect();
    bounds.push(sim.time());
    bounds.dedup();
    let controls_at = |t: f64| traj.iter().rev().find(|p| p.t <= t + 1e-12).map_or(params.controls, |p| p.controls);
    let segments = bounds
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| {
            let controls = controls_at(w[1]);
            let m = measure_window(sim.events(), reference_limb(controls.turn_sign()), w[0], w[1]);
            Segment {
                from: w[0],
                to: w[1],
                controls,
                speed: m.as_ref().map(|m| m.speed),
                curvature: m.as_ref().and_then(|m| mean_and_spread(&m.curvatures)).map(|x| x.0),
                strides: m.as_ref().map_or(0, |m| m.strides),
            }
        })
        .collect();
    let report = SequenceReport {
        applied: applied
            .iter()
            .map(|a| AppliedReport {
                index: a.index,
                trigger: schedule.steps[a.index].trigger.describe(),
                trigger_time: a.trigger_time,
                applied_at: a.applied_at,
            })
            .collect(),
        not_applied: (0..schedule.steps.len()).filter(|k| !applied.iter().any(|a| a.index == *k)).collect(),
        segments,
        fell: sim.failure().is_some(),
        failure: sim.failure().map(|f| f.to_string()),
        duration: sim.time(),
    };
    Ok((report, traj))
}

/// Example schedules for the page and the docs: the experiments the paper proposes.
pub fn examples() -> Vec<(&'static str, &'static str, &'static str, &'static str)> {
    vec![
        (
            "slow-bend-speed-up",
            "Slow down, bend, speed up",
            "Walk at about 20 cm/s, slow to about 4 cm/s, turn sharply with 0.9 rad of bending (radius about 11 cm), straighten and speed up again, as animals do around a sharp turn.",
            r#"{"steps": [
  {"t": 3, "set": {"propulsion": 150}, "ramp": 1},
  {"t": 5, "set": {"bending": 0.9}, "ramp": 1},
  {"t": 11, "set": {"bending": 0}, "ramp": 1},
  {"t": 12.5, "set": {"propulsion": 700}, "ramp": 2}
]}"#,
        ),
        (
            "switch-at-touchdown",
            "Switch strategy mid-stride",
            "Turn with 200 dyn of lateral force, then at half a stride after the 16th LF touchdown hand the turn over to 0.25 rad of bending.",
            r#"{"steps": [
  {"touchdown": "LF", "count": 4, "set": {"lateral-force": 200}, "ramp": 1},
  {"touchdown": "LF", "count": 16, "phase": 0.5, "set": {"lateral-force": 0, "bending": 0.25}, "ramp": 0.5}
]}"#,
        ),
        (
            "zigzag",
            "Left, right, left",
            "Lateral force to the left, then to the right, then left again, every 4 s: how fast does the turn follow a reversed command?",
            r#"{"steps": [
  {"t": 2, "set": {"lateral-force": 150}, "ramp": 0.5},
  {"t": 6, "set": {"lateral-force": -150}, "ramp": 1},
  {"t": 10, "set": {"lateral-force": 150}, "ramp": 1},
  {"t": 14, "set": {"lateral-force": 0}, "ramp": 0.5}
]}"#,
        ),
    ]
}

/// The controls each example starts from.
pub fn example_start(id: &str) -> Controls {
    let propulsion = if id == "slow-bend-speed-up" { 700.0 } else { 330.0 };
    Controls { propulsion, bending: 0.0, lateral_force: 0.0, lateral_shift: 0.0, axial_shift: 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Schedule, ScheduleError> {
        Schedule::from_json(s, &Body::default())
    }

    #[test]
    fn errors_name_the_step_field_value_and_range() {
        let e = |s: &str| parse(s).unwrap_err().0;
        assert_eq!(e(r#"{"steps": [{"t": -1, "set": {"bending": 0.1}}]}"#), "invalid steps[0].t = -1: valid range is [0, 100000] s");
        assert_eq!(e(r#"{"steps": [{"t": 1, "set": {"bending": 5}}]}"#), "steps[0].set.bending: invalid bending = 5: valid range is [-2, 2] rad");
        assert!(e(r#"{"steps": [{"t": 1, "set": {"speed": 5}}]}"#).starts_with("unknown control steps[0].set.speed: valid controls are propulsion"));
        assert_eq!(
            e(r#"{"steps": [{"touchdown": "LX", "count": 1, "set": {"bending": 0}}]}"#),
            "invalid steps[0].touchdown = \"LX\": valid range is one of LF, RF, LH, RH"
        );
        assert!(e(r#"{"steps": [{"touchdown": "LF", "count": 0, "set": {"bending": 0}}]}"#).contains("steps[0].count = 0"));
        assert!(e(r#"{"steps": [{"touchdown": "LF", "count": 2, "phase": 1, "set": {"bending": 0}}]}"#).contains("[0, 1)"));
        assert!(e(r#"{"steps": [{"t": 1}]}"#).starts_with("missing steps[0].set"));
        assert!(e(r#"{"steps": [{"set": {"bending": 1}}]}"#).contains("missing its trigger"));
        assert!(e(r#"{"steps": [{"t": 1, "set": {"bending": 1}, "when": 2}]}"#).starts_with("unknown field steps[0].when"));
        assert!(e(r#"{"steps": []}"#).contains("1 to 1000"));
        assert!(e("[1, 2").contains("not JSON"));
        let narrow = Body { half_width: 0.5, ..Body::default() };
        let e2 = Schedule::from_json(r#"{"steps": [{"t": 1, "set": {"lateral-shift": 0.6}}]}"#, &narrow).unwrap_err().0;
        assert!(e2.contains("lateral-shift = 0.6") && e2.contains("(-0.5, 0.5) cm"), "{e2}");
    }

    #[test]
    fn examples_parse() {
        for (id, _, _, json) in examples() {
            parse(json).unwrap_or_else(|e| panic!("{id}: {e}"));
        }
    }

    #[test]
    fn timed_steps_apply_exactly_at_their_time_and_ramps_are_linear() {
        let params = Params {
            controls: Controls { propulsion: 330.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let s = parse(r#"{"steps": [{"t": 1.234, "set": {"lateral-force": 100}, "ramp": 0.5}, {"t": 2.5, "set": {"propulsion": 200}}]}"#).unwrap();
        let mut sim = Simulation::new(&params).unwrap();
        let mut r = Runner::new(s, &sim);
        let mut seen = Vec::new();
        while sim.time() < 3.0 - 1e-9 {
            let h = r.tick_length(sim.time(), 0.002, CONTROL_PERIOD.min(3.0 - sim.time()));
            let c = r.update(&sim);
            seen.push((sim.time(), c));
            sim.apply_controls(c);
            sim.advance(h);
        }
        let a = r.applied();
        assert_eq!(a.len(), 2);
        assert_eq!(a[0].index, 0);
        assert!((a[0].applied_at - 1.234).abs() < 1e-9, "{a:?}");
        assert!((a[1].applied_at - 2.5).abs() < 1e-9);
        for (t, c) in &seen {
            let want = if *t < 1.234 - 1e-9 { 0.0 } else { (100.0 * (t - 1.234) / 0.5).min(100.0) };
            assert!((c.lateral_force - want).abs() < 1e-6, "t {t}: {} vs {want}", c.lateral_force);
            assert_eq!(c.propulsion, if *t < 2.5 - 1e-9 { 330.0 } else { 200.0 }, "t {t}");
        }
        assert!(r.done());
    }

    #[test]
    fn touchdown_steps_apply_within_one_step_of_the_touchdown_and_phase_delays_them() {
        let params = Params {
            controls: Controls { propulsion: 330.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let s = parse(
            r#"{"steps": [{"touchdown": "LF", "count": 3, "set": {"bending": 0.1}},
                                   {"touchdown": "RH", "count": 4, "phase": 0.5, "set": {"lateral-force": 50}}]}"#,
        )
        .unwrap();
        let (report, _) = run(&params, &s, 6.0).unwrap();
        assert!(!report.fell);
        assert_eq!(report.not_applied, Vec::<usize>::new());
        // The same run by hand, to read its footfalls.
        let mut sim = Simulation::new(&params).unwrap();
        let mut r = Runner::new(s, &sim);
        while sim.time() < 6.0 - 1e-9 {
            let h = r.tick_length(sim.time(), params.numerics.dt, CONTROL_PERIOD.min(6.0 - sim.time()));
            let c = r.update(&sim);
            sim.apply_controls(c);
            sim.advance(h);
        }
        let applied = r.applied();
        assert_eq!(
            applied.iter().map(|a| (a.index, a.trigger_time, a.applied_at)).collect::<Vec<_>>(),
            report.applied.iter().map(|a| (a.index, a.trigger_time, a.applied_at)).collect::<Vec<_>>()
        );
        let tds = |l: Limb| -> Vec<f64> { sim.events().iter().filter(|e| e.limb == l && e.kind == Transition::Touchdown && e.t > 0.0).map(|e| e.t).collect() };
        // No phase: the third LF touchdown triggers, applied within one step of it.
        let lf3 = tds(Limb::LF)[2];
        let a0 = &applied[0];
        assert_eq!((a0.index, a0.trigger_time), (0, lf3));
        assert!(a0.applied_at >= lf3 && a0.applied_at - lf3 <= 0.002 + 1e-12, "{a0:?}");
        // Phase 0.5: half of RH's last stride period after its fourth touchdown, applied then.
        let rh = tds(Limb::RH);
        let want = rh[3] + 0.5 * (rh[3] - rh[2]);
        let a1 = &applied[1];
        assert_eq!(a1.index, 1);
        assert!((a1.trigger_time - want).abs() < 1e-12, "{a1:?}, want {want} (RH touchdowns {rh:?})");
        assert!((a1.applied_at - want).abs() < 1e-9, "{a1:?}");
        assert!(a1.trigger_time - rh[3] > 0.4 * (rh[3] - rh[2]), "the delay is half a stride, not less");
    }
}
