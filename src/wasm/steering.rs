//! Goals and schedules on the browser's `Simulation`: the pilot on a course, and sequenced
//! control changes.

use super::convert::{de_text, get_field, js_err, js_text, number_field, to_js};
use super::simulation::Simulation;
use crate::model::dynamics;
use crate::model::geometry::unit;
use crate::model::interactive::SLEW_TIME;
use crate::model::params::ParamError;
use crate::steering::configuration::CONFIGURATIONS;
use crate::steering::course::{CourseSpec, DEFAULT_RADIUS};
use crate::steering::pilot::{Pilot, PILOT_SLEW_TIMES};
use crate::steering::policy::{Policy, PolicyKind};
use crate::steering::schedule::{self, Runner, Schedule};
use glam::DVec2;
use serde::Serialize;
use wasm_bindgen::prelude::*;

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
            let rel = unit(-s.yaw).rotate(world - s.pos);
            CourseSpec::Point { x: rel.x, y: rel.y }
        }
        "corner" => CourseSpec::Corner,
        "circle" => CourseSpec::Circle { radius: radius()? },
        "eight" => CourseSpec::Eight { radius: radius()? },
        other => return Err(js_err(ParamError::text("course", other, "one of point, corner, circle, eight".into()))),
    };
    spec.validate().map_err(js_err)?;
    let policy_id = get_field(goal, "policy").as_string().unwrap_or_else(|| "paper".into());
    let kind = PolicyKind::parse(&policy_id).map_err(js_err)?;
    let cruise = number_field(goal, "cruise", "the turning map's propulsion range, dyn")?.unwrap_or(default_cruise);
    let adapt = get_field(goal, "adaptSpeed");
    let adapt = if adapt.is_undefined() || adapt.is_null() {
        None
    } else {
        Some(adapt.as_bool().ok_or_else(|| js_err(format!("invalid adaptSpeed = {}: valid range is one of true, false", js_text(&adapt))))?)
    };
    Ok((spec, Policy::new(kind, cruise, adapt).map_err(js_err)?))
}

#[wasm_bindgen]
impl Simulation {
    /// Hand the controls to the pilot, on a course laid out from the animal's current pose (see
    /// `goal_from_js`). A schedule that was running stops.
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(&mut self, #[wasm_bindgen(unchecked_param_type = "Goal")] goal: JsValue) -> Result<(), JsError> {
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

    /// The course being followed: {points, arena, goal} (cm, world frame), or null.
    #[wasm_bindgen(js_name = coursePath, unchecked_return_type = "CoursePath | null")]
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
        to_js(&Path {
            points: pts,
            arena: c.arena.map(|a| a.iter().map(|q| [q.x, q.y]).collect()),
            goal: [c.end().x, c.end().y],
        })
    }

    /// The pilot's state, or null without a goal.
    #[wasm_bindgen(js_name = steerStatus, unchecked_return_type = "SteerStatus | null")]
    pub fn steer_status(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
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

    /// Start a schedule now (times and touchdown counts from now); it overrides the sliders and
    /// any goal until it is cleared. Errors name the step, the field, the value and the range.
    #[wasm_bindgen(js_name = setSchedule)]
    pub fn set_schedule(&mut self, #[wasm_bindgen(unchecked_param_type = "Schedule")] schedule: JsValue) -> Result<(), JsError> {
        let v: schedule::Value = serde_wasm_bindgen::from_value(schedule).map_err(|e| js_err(format!("invalid schedule: {}", de_text(e))))?;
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

    /// The schedule's state: {steps, applied: [{index, trigger, triggerTime, at}], done}, or null.
    #[wasm_bindgen(js_name = scheduleStatus, unchecked_return_type = "ScheduleStatus | null")]
    pub fn schedule_status(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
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
            .map(|a| AppliedOut {
                index: a.index,
                trigger: r.schedule.steps[a.index].trigger.describe(),
                trigger_time: a.trigger_time - r.start,
                at: a.applied_at - r.start,
            })
            .collect();
        to_js(&Status { steps: r.schedule.steps.len(), applied, done: r.done() })
    }
}
