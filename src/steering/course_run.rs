//! A whole course under one policy, from the library and the CLI: the start, the pilot at every
//! control tick, the trajectory and the report.

use crate::model::dynamics::Simulation;
use crate::model::geometry::Limb;
use crate::model::interactive::Steering;
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::CONTROL_PERIOD;
use crate::steering::configuration::CONFIGURATIONS;
use crate::steering::course::{Course, CourseSpec, OFF_COURSE};
use crate::steering::pilot::{Pilot, PILOT_SLEW_TIMES};
use crate::steering::policy::Policy;
use crate::steering::turning_map::turning_map;
use serde::Serialize;
use std::fmt::Write as _;

/// One sample of a steered run, every control tick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TrajectoryPoint {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
    pub speed: f64,
    pub progress: f64,
    /// Distance to the path (cm); 0 for a point goal.
    pub path_error: f64,
    pub desired_curvature: f64,
    /// Configuration tag (0: none yet).
    pub tag: u8,
    pub controls: Controls,
}

impl TrajectoryPoint {
    /// The simulation's state now, without a pilot.
    pub fn of(sim: &Simulation) -> TrajectoryPoint {
        let s = sim.state();
        TrajectoryPoint {
            t: sim.time(),
            x: s.pos.x,
            y: s.pos.y,
            yaw: s.yaw,
            speed: s.vel.length(),
            progress: 0.0,
            path_error: 0.0,
            desired_curvature: 0.0,
            tag: 0,
            controls: *sim.controls(),
        }
    }
}

/// Trajectory CSV; `steering` adds the pilot's columns (progress, path error, demand, configuration).
pub fn trajectory_csv(points: &[TrajectoryPoint], steering: bool) -> String {
    let mut s = String::with_capacity(120 * points.len() + 200);
    let pilot = if steering { "progress,path_error,desired_curvature,configuration," } else { "" };
    let _ = writeln!(s, "t,x,y,yaw,speed,{pilot}propulsion,bending,lateral_force,lateral_shift,axial_shift");
    for p in points {
        let _ = write!(s, "{:.3},{:.4},{:.4},{:.5},{:.4},", p.t, p.x, p.y, p.yaw, p.speed);
        if steering {
            let name = if p.tag == 0 { "none" } else { CONFIGURATIONS[p.tag as usize - 1].id };
            let _ = write!(s, "{:.4},{:.4},{:.5},{name},", p.progress, p.path_error, p.desired_curvature);
        }
        let c = &p.controls;
        let _ = writeln!(s, "{},{:.5},{:.4},{:.5},{:.4}", c.propulsion, c.bending, c.lateral_force, c.lateral_shift, c.axial_shift);
    }
    s
}

/// How a steered run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ending {
    Reached,
    /// Reached the end, but was more than OFF_COURSE cm off the path on the way.
    OffCourse,
    /// Crossed the end line farther than GOAL_RADIUS from the goal.
    Missed,
    Fell,
    TimeLimit,
}

/// The report of one course under one policy.
#[derive(Clone, Debug, Serialize)]
pub struct SteerReport {
    pub course: String,
    pub policy: String,
    pub cruise: f64,
    pub adapt_speed: bool,
    pub ending: Ending,
    pub reached: bool,
    /// Seconds from the start to the goal.
    pub time_to_goal: Option<f64>,
    pub fell: bool,
    pub failure: Option<String>,
    /// Path length (cm).
    pub path_length: f64,
    /// RMS and largest distance from the path (cm); None for a point goal.
    pub path_error_rms: Option<f64>,
    pub path_error_max: Option<f64>,
    /// Fraction of the path covered.
    pub progress: f64,
    /// Mean speed over the run (cm/s).
    pub mean_speed: f64,
    /// Lowest propulsion the pilot commanded (dyn).
    pub min_propulsion: f64,
    /// Seconds in each configuration.
    pub configuration_time: std::collections::BTreeMap<String, f64>,
    /// The COM left the arena (corner course).
    pub left_arena: bool,
    /// Seconds on the course.
    pub duration: f64,
    /// Where the course was laid out from: COM x, y (cm) and heading (rad).
    pub start_pose: [f64; 3],
}

/// Longest run allowed: 30 s plus four times the path at the cruise speed.
pub fn default_max_time(course: &Course, policy: &Policy) -> f64 {
    30.0 + 4.0 * course.length() / turning_map().speed(policy.cruise).max(1.0)
}

/// Steer a whole course: the start of the interactive steering (a few straight strides at the
/// cruise propulsion), then the course laid out from where that leaves the animal, with the
/// pilot at every control tick, until the goal, a fall or `max_time` seconds on the course.
pub fn run_course(base: &Params, spec: CourseSpec, policy: Policy, max_time: Option<f64>) -> Result<(SteerReport, Vec<TrajectoryPoint>), ParamError> {
    base.validate()?;
    spec.validate()?;
    let map = turning_map();
    let first = policy.kind.candidates(map, policy.cruise)[0];
    let params = Params { controls: CONFIGURATIONS[first].controls(policy.cruise, 0.0, 1.0), ..*base };
    let mut sim = Simulation::with_start(&params, 1.0)?;
    let mut steering = Steering::new(&params);
    steering.set_slew_times(PILOT_SLEW_TIMES);
    // The start walks straight until the gait has settled; the course begins where it ends.
    while sim.failure().is_none() && sim.time() < steering.start_end() - 1e-9 {
        let h = CONTROL_PERIOD.min(steering.start_end() - sim.time());
        let c = steering.update(sim.time(), h);
        sim.apply_controls(c);
        sim.advance(h);
    }
    let mut pilot = Pilot::new(spec, policy, &sim)?;
    let start_pose = [sim.state().pos.x, sim.state().pos.y, sim.state().yaw];
    let max_time = match max_time {
        Some(m) if !(m.is_finite() && m > 0.0 && m <= 1e4) => return Err(ParamError::new("max-time", m, "(0, 10000] s".into())),
        Some(m) => m,
        None => default_max_time(&pilot.course, &policy),
    };
    let start = sim.time();
    let start_path = sim.state().path;
    let max_time = start + max_time;
    let mut traj = Vec::new();
    let mut min_f0 = f64::INFINITY;
    let mut left_arena = false;
    while sim.failure().is_none() && pilot.finished.is_none() && sim.time() < max_time - 1e-9 {
        let h = CONTROL_PERIOD.min(max_time - sim.time());
        let c = steering.update(sim.time(), h);
        min_f0 = min_f0.min(c.propulsion);
        sim.apply_controls(c);
        sim.advance(h);
        pilot.update(&sim, &mut steering, h);
        let s = sim.state();
        if let Some(a) = pilot.course.arena {
            left_arena |= !(inside(&a, s.pos));
        }
        traj.push(TrajectoryPoint {
            progress: pilot.progress(&sim),
            path_error: if pilot.course.follow_path() { pilot.tracker.error } else { 0.0 },
            desired_curvature: pilot.decision.map_or(0.0, |d| d.desired_curvature),
            tag: pilot.tag(),
            ..TrajectoryPoint::of(&sim)
        });
    }
    let fell = sim.failure().is_some();
    let ending = match pilot.finished {
        Some((_, true)) if pilot.path_error_max().is_some_and(|m| m > OFF_COURSE) => Ending::OffCourse,
        Some((_, true)) => Ending::Reached,
        Some((_, false)) => Ending::Missed,
        None if fell => Ending::Fell,
        None => Ending::TimeLimit,
    };
    let report = SteerReport {
        course: spec.label(),
        policy: policy.kind.id(),
        cruise: policy.cruise,
        adapt_speed: policy.adapt_speed,
        ending,
        reached: ending == Ending::Reached,
        time_to_goal: pilot.finished.filter(|f| f.1).map(|f| micro(f.0 - start)),
        fell,
        failure: sim.failure().map(|f| f.to_string()),
        path_length: pilot.course.length(),
        path_error_rms: pilot.path_error_rms(),
        path_error_max: pilot.path_error_max(),
        progress: pilot.progress(&sim),
        mean_speed: (sim.state().path - start_path) / (sim.time() - start).max(1e-9),
        min_propulsion: min_f0,
        configuration_time: CONFIGURATIONS.iter().zip(pilot.time_in).filter(|(_, t)| *t > 0.0).map(|(c, t)| (c.id.to_string(), t)).collect(),
        left_arena,
        duration: micro(sim.time() - start),
        start_pose,
    };
    Ok((report, traj))
}

/// Seconds to the microsecond: control ticks add up 0.01 s at a time, and the last digits of
/// the sum are rounding, not information.
fn micro(t: f64) -> f64 {
    (t * 1e6).round() / 1e6
}

/// Whether p lies inside the convex quadrilateral q (counter-clockwise).
fn inside(q: &[glam::DVec2; 4], p: glam::DVec2) -> bool {
    (0..4).all(|k| (q[(k + 1) % 4] - q[k]).perp_dot(p - q[k]) >= 0.0)
}

/// The limb whose touchdowns measure a turn toward `sign`.
pub fn reference_limb(sign: f64) -> Limb {
    if sign < 0.0 {
        Limb::RF
    } else {
        Limb::LF
    }
}
