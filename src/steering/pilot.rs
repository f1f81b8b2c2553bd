//! Goal-directed steering on top of the model: a pilot that, at every forelimb touchdown (twice
//! a stride), sets propulsion and the turning asymmetries so that the animal follows a course.
//!
//! The path demand is pure pursuit: the curvature of the arc through a point `lookahead` cm
//! ahead on the path, kappa* = 2 sin(alpha) / l. What delivers that curvature comes from the
//! turning map, the model's own steady-turn sweeps: for each configuration (one strategy or a
//! combination, at the axial shift the paper uses with it) and propulsion, the steady curvature
//! at each intensity. A configuration is only used up to the intensity below which the map
//! shows every cell stable and steady for `MARGIN_STEPS` further steps (the stability margin).
//! A policy picks the configuration; with speed adaptation it also slows down when the demand
//! ahead exceeds what it can deliver at the cruise speed, and speeds up again after.

use crate::model::dynamics::Simulation;
use crate::model::geometry::unit;
use crate::model::interactive::Steering;
use crate::model::limbs::{LimbEvent, Transition};
use crate::model::params::{Controls, ParamError};
use crate::steering::configuration::CONFIGURATIONS;
use crate::steering::course::{Course, CourseSpec, Tracker, GOAL_RADIUS};
use crate::steering::policy::{Policy, PolicyKind};
use crate::steering::turning_map::{turning_map, TurningMap};
use serde::Serialize;

/// Seconds for each control (propulsion, bending, lateral force, lateral shift, axial shift) to
/// cross its whole range under the pilot. Propulsion, bending and lateral force move four times
/// faster than under a person's sliders, or a turn's asymmetry outlasts the turn; the shifts
/// move touchdown targets, and faster than this they make the model fall.
pub const PILOT_SLEW_TIMES: [f64; 5] = [2.0, 1.0, 2.0, 4.0, 4.0];
/// Demand headroom: the speed is chosen so that the policy can deliver this much more than asked
/// (the map is of steady turns; a turn being entered lags its command by half a second). On the
/// report's courses at 700 dyn cruise, 1.3 leaves the best policy up to 6.7 cm off the path, 2
/// up to 5.4 cm.
const HEADROOM: f64 = 2.0;
/// Pure-pursuit look-ahead: LOOKAHEAD_BASE cm plus LOOKAHEAD_TIME seconds of travel.
const LOOKAHEAD_BASE: f64 = 6.0;
const LOOKAHEAD_TIME: f64 = 0.5;
/// How far ahead (s of travel, plus cm) the pilot looks for sharp path stretches to slow for.
const ANTICIPATE_TIME: f64 = 1.5;
/// Seconds ahead the pursuit aims from (see `Pilot::decide`).
const PREDICTION: f64 = 0.3;
const ANTICIPATE_BASE: f64 = 6.0;

/// One decision of the pilot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Decision {
    /// Index into CONFIGURATIONS.
    pub configuration: usize,
    /// Pure-pursuit curvature demand (1/cm, signed).
    pub desired_curvature: f64,
    pub controls: Controls,
}

/// A pilot following one course, fed the simulation every control tick.
#[derive(Clone, Debug)]
pub struct Pilot {
    pub course: Course,
    pub policy: Policy,
    pub tracker: Tracker,
    /// The last decision (None before the first forelimb touchdown).
    pub decision: Option<Decision>,
    /// Time of the last footfall event seen (s).
    seen_until: f64,
    pub started: f64,
    /// Path error statistics: sum of squares, samples, maximum (cm).
    err_sq: f64,
    err_n: u64,
    err_max: f64,
    /// Seconds spent in each configuration.
    pub time_in: [f64; CONFIGURATIONS.len()],
    /// Time the course ended and whether the goal was reached.
    pub finished: Option<(f64, bool)>,
}

impl Pilot {
    /// A pilot for a course laid out from the simulation's current pose.
    pub fn new(spec: CourseSpec, policy: Policy, sim: &Simulation) -> Result<Pilot, ParamError> {
        let s = sim.state();
        let course = Course::new(spec, s.pos, s.yaw)?;
        Ok(Pilot {
            course,
            policy,
            tracker: Tracker::new(),
            decision: None,
            seen_until: sim.time(),
            started: sim.time(),
            err_sq: 0.0,
            err_n: 0,
            err_max: 0.0,
            time_in: [0.0; CONFIGURATIONS.len()],
            finished: None,
        })
    }

    /// Configuration tag in use now (0 before the first decision).
    pub fn tag(&self) -> u8 {
        self.decision.map_or(0, |d| CONFIGURATIONS[d.configuration].tag())
    }

    pub fn path_error_rms(&self) -> Option<f64> {
        (self.course.follow_path() && self.err_n > 0).then(|| (self.err_sq / self.err_n as f64).sqrt())
    }
    pub fn path_error_max(&self) -> Option<f64> {
        (self.course.follow_path() && self.err_n > 0).then_some(self.err_max)
    }
    pub fn progress(&self, sim: &Simulation) -> f64 {
        if self.course.follow_path() {
            self.tracker.progress(&self.course)
        } else {
            let total = self.course.points[0].distance(self.course.end());
            let left = sim.state().pos.distance(self.course.end());
            if total > 0.0 {
                (1.0 - left / total).clamp(0.0, 1.0)
            } else {
                1.0
            }
        }
    }

    /// Follow the simulation over the control tick that just ended (`h` seconds); at a new
    /// forelimb touchdown, decide and hand the new target to `steering`.
    pub fn update(&mut self, sim: &Simulation, steering: &mut Steering, h: f64) {
        if self.finished.is_some() {
            return;
        }
        let pos = sim.state().pos;
        self.tracker.update(&self.course, pos);
        if self.course.follow_path() {
            self.err_sq += self.tracker.error * self.tracker.error;
            self.err_n += 1;
            self.err_max = self.err_max.max(self.tracker.error);
        }
        if let Some(d) = self.decision {
            self.time_in[d.configuration] += h;
        }
        let t = sim.time();
        let done = if self.course.follow_path() {
            self.tracker.past_end.then(|| pos.distance(self.course.end()) <= GOAL_RADIUS)
        } else {
            (pos.distance(self.course.end()) <= GOAL_RADIUS).then_some(true)
        };
        if let Some(reached) = done {
            self.finished = Some((t, reached));
            // Walk on straight at the speed reached, turning asymmetries off.
            let now = *steering.target();
            steering.set_target(now.with_asymmetry_gain(0.0));
            return;
        }
        let events = sim.events();
        let new_touchdown = events.iter().rev().take_while(|e| e.t > self.seen_until).any(|e: &LimbEvent| e.kind == Transition::Touchdown && e.limb.is_fore());
        if let Some(last) = events.last() {
            self.seen_until = self.seen_until.max(last.t);
        }
        if new_touchdown || self.decision.is_none() {
            let d = self.decide(sim, steering.target().propulsion);
            steering.set_target(d.controls);
            self.decision = Some(d);
        }
    }

    fn decide(&self, sim: &Simulation, propulsion_now: f64) -> Decision {
        let map = turning_map();
        let s = sim.state();
        let speed = s.vel.length().max(map.speed(propulsion_now));
        let look = LOOKAHEAD_BASE + LOOKAHEAD_TIME * speed;
        let i = self.tracker.index;
        // Pursue from where the animal will be when a new command has taken hold: the turn
        // answers a command within about half a second (docs/STEERING.md), so aim from the pose
        // PREDICTION seconds on along the arc it is turning on now.
        let travel = speed * PREDICTION;
        let turning = if speed > 1e-6 { s.omega / speed } else { 0.0 };
        let (pos, yaw) = along_arc(s.pos, s.yaw, turning, travel);
        let ip = if self.course.follow_path() { self.course.nearest_from(i, pos) } else { i };
        let target = if self.course.follow_path() { self.course.point_ahead(ip, look) } else { self.course.end() };
        let to = target - pos;
        let alpha = wrap(to.y.atan2(to.x) - yaw);
        let dist = to.length().max(1e-6).min(look);
        let policy = &self.policy;
        // Behind the animal, pure pursuit asks for little; turn as sharply as it can instead.
        let wanted = if alpha.abs() > std::f64::consts::FRAC_PI_2 { f64::INFINITY } else { 2.0 * alpha.sin().abs() / dist };
        let ahead = if self.course.follow_path() { self.course.curvature_ahead(i, ANTICIPATE_BASE + ANTICIPATE_TIME * speed) } else { 0.0 };
        let need = wanted.max(ahead) * HEADROOM;
        let f0 = if policy.adapt_speed { choose_propulsion(map, &policy.kind, policy.cruise, need) } else { policy.cruise };
        let kappa = wanted.min(policy.kind.capacity(map, f0));
        let sign = if alpha >= 0.0 { 1.0 } else { -1.0 };
        let current = self.decision.map(|d| d.configuration);
        let c = choose_configuration(map, &policy.kind, f0, kappa, current);
        // While slowing down, the body still walks at the propulsion applied now: ask of the
        // configuration no more than it delivers there too, or a turn meant for the slower walk
        // starts at the faster one (a sharp bend entered at speed falls).
        let applied = sim.controls().propulsion;
        let kappa = if applied > f0 { kappa.min(map.capacity(c, applied)) } else { kappa };
        let t = map.intensity(c, f0, kappa);
        Decision { configuration: c, desired_curvature: sign * kappa, controls: CONFIGURATIONS[c].controls(f0, t, sign) }
    }
}

/// The pose after `length` cm along an arc of curvature `k` from (pos, heading).
fn along_arc(pos: glam::DVec2, heading: f64, k: f64, length: f64) -> (glam::DVec2, f64) {
    let turn = k * length;
    let chord = if turn.abs() < 1e-9 { length } else { 2.0 * (0.5 * turn).sin() / k };
    (pos + unit(heading + 0.5 * turn) * chord, heading + turn)
}

fn wrap(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    (a + std::f64::consts::PI).rem_euclid(two_pi) - std::f64::consts::PI
}

/// The fastest map propulsion (or the cruise itself) at or below cruise whose policy capacity
/// covers `need`; if none does, the one with the largest capacity.
fn choose_propulsion(map: &TurningMap, kind: &PolicyKind, cruise: f64, need: f64) -> f64 {
    let mut levels: Vec<f64> = map.propulsion.iter().copied().filter(|&p| p < cruise).collect();
    levels.push(cruise);
    if let Some(&p) = levels.iter().rev().find(|&&p| kind.capacity(map, p) >= need) {
        return p;
    }
    levels
        .into_iter()
        .fold((cruise, -1.0), |(bp, bc), p| {
            let c = kind.capacity(map, p);
            if c > bc {
                (p, c)
            } else {
                (bp, bc)
            }
        })
        .0
}

/// The policy's configuration for curvature kappa at f0: the candidate that needs the smallest
/// share of its usable intensity (the most margin), keeping the current one while it can
/// deliver, so the pilot does not flap between near-equal choices.
fn choose_configuration(map: &TurningMap, kind: &PolicyKind, f0: f64, kappa: f64, current: Option<usize>) -> usize {
    let cands = kind.candidates(map, f0);
    if let Some(c) = current.filter(|c| cands.contains(c)) {
        if map.capacity(c, f0) >= kappa * HEADROOM && kappa > 0.0 {
            return c;
        }
    }
    let share = |c: usize| {
        let cap = map.capacity(c, f0);
        if cap <= 0.0 {
            f64::INFINITY
        } else {
            kappa / cap
        }
    };
    cands.into_iter().min_by(|&a, &b| share(a).total_cmp(&share(b))).unwrap_or(0)
}
