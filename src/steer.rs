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

use crate::course::{Course, CourseSpec, Tracker, GOAL_RADIUS, OFF_COURSE};
use crate::dynamics::Simulation;
use crate::geometry::Limb;
use crate::limbs::{LimbEvent, Transition};
use crate::params::{Controls, ParamError, Params};
use crate::protocol::{Steering, CONTROL_PERIOD};
use crate::sweep::{Cell, Strategy};
use serde::Serialize;
use std::fmt::Write as _;
use std::sync::OnceLock;

/// A way of turning: strategies in fixed proportions, at one axial shift.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Configuration {
    pub id: &'static str,
    pub name: &'static str,
    /// Axial shift used with it (cm): 1 cm for bending and lateral force, 0.4 cm for lateral
    /// shift (the paper's Fig. 7 choices).
    pub axial_shift: f64,
    /// Each strategy's magnitude at intensity t is t * weight * Strategy::max.
    pub parts: &'static [(Strategy, f64)],
}

/// The configurations the pilot can use. Their index + 1 is their tag (0: no pilot).
pub const CONFIGURATIONS: [Configuration; 5] = [
    Configuration { id: "bending", name: "Body bending", axial_shift: 1.0, parts: &[(Strategy::Bending, 1.0)] },
    Configuration { id: "lateral-force", name: "Lateral force", axial_shift: 1.0, parts: &[(Strategy::LateralForce, 1.0)] },
    Configuration { id: "lateral-shift", name: "Lateral shift", axial_shift: 0.4, parts: &[(Strategy::LateralShift, 1.0)] },
    Configuration {
        id: "bending+lateral-force",
        name: "Bending + lateral force",
        axial_shift: 1.0,
        parts: &[(Strategy::Bending, 0.5), (Strategy::LateralForce, 0.5)],
    },
    Configuration {
        id: "lateral-force+lateral-shift",
        name: "Lateral force + lateral shift",
        axial_shift: 0.4,
        parts: &[(Strategy::LateralForce, 0.5), (Strategy::LateralShift, 0.5)],
    },
];

impl Configuration {
    /// Controls at intensity t (0 to 1) turning toward `sign` (+1 left, -1 right).
    pub fn controls(&self, propulsion: f64, t: f64, sign: f64) -> Controls {
        let mut c = Controls { propulsion, bending: 0.0, lateral_force: 0.0, lateral_shift: 0.0, axial_shift: self.axial_shift };
        for &(s, w) in self.parts {
            s.apply(&mut c, sign * t * w * s.max());
        }
        c
    }
    pub fn tag(&self) -> u8 {
        CONFIGURATIONS.iter().position(|c| c.id == self.id).map_or(0, |i| i as u8 + 1)
    }
}

/// The configuration with this id (`bending`, `bending+lateral-force`, ...).
pub fn configuration(id: &str) -> Option<&'static Configuration> {
    CONFIGURATIONS.iter().find(|c| c.id == id)
}

// ---- the turning map ---------------------------------------------------------------------

/// Propulsion levels (dyn) and intensities of the turning map.
pub const MAP_PROPULSION: [f64; 13] = [60.0, 80.0, 110.0, 150.0, 200.0, 260.0, 330.0, 420.0, 520.0, 640.0, 780.0, 940.0, 1120.0];
pub const MAP_STEPS: usize = 40;
/// Cells beyond the usable intensity that must also be stable and steady.
pub const MARGIN_STEPS: usize = 2;

/// Steady curvatures of one configuration at one propulsion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MapRow {
    /// Straight-walking speed (cm/s).
    pub speed: f64,
    /// Steady curvature (1/cm) at t = k / MAP_STEPS, or None where the run fell or wandered.
    pub curvature: Vec<Option<f64>>,
}

/// The model's steady turns, measured by the paper's protocol.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TurningMap {
    pub propulsion: Vec<f64>,
    pub steps: usize,
    /// By configuration (in CONFIGURATIONS order), by propulsion.
    pub rows: Vec<Vec<MapRow>>,
}

/// The shipped turning map: src/turning_map.rs, written by `quadturn steer-map` and checked
/// against the model by a test. It is Rust source rather than JSON so that the browser build
/// carries no parser for it (50 KB of wasm) and every value reads back bit for bit.
pub fn turning_map() -> &'static TurningMap {
    use crate::turning_map as data;
    static MAP: OnceLock<TurningMap> = OnceLock::new();
    MAP.get_or_init(|| TurningMap {
        propulsion: data::PROPULSION.to_vec(),
        steps: data::STEPS,
        rows: (0..CONFIGURATIONS.len())
            .map(|c| {
                (0..data::PROPULSION.len())
                    .map(|j| MapRow { speed: data::SPEED[c][j], curvature: data::CURVATURE[c][j].iter().map(|k| (!k.is_nan()).then_some(*k)).collect() })
                    .collect()
            })
            .collect(),
    })
}

impl TurningMap {
    /// The map as the Rust source of src/turning_map.rs (NaN where a cell fell or wandered).
    pub fn to_rust_source(&self) -> String {
        let (n, m) = (self.propulsion.len(), self.steps + 1);
        let list = |xs: &mut dyn Iterator<Item = f64>| xs.map(|x| if x.is_nan() { "f64::NAN".to_string() } else { format!("{x:?}") }).collect::<Vec<_>>().join(", ");
        let mut s = String::new();
        let _ = writeln!(s, "//! The turning map: steady curvature of each configuration (steer::CONFIGURATIONS) at each");
        let _ = writeln!(s, "//! propulsion and intensity t = k / STEPS, measured by the paper's protocol. Generated by");
        let _ = writeln!(s, "//! `quadturn steer-map --out src/turning_map.rs`; do not edit (tests/steering.rs checks it).");
        let _ = writeln!(s);
        let _ = writeln!(s, "/// Propulsion levels (dyn).");
        let _ = writeln!(s, "pub const PROPULSION: [f64; {n}] = [{}];", list(&mut self.propulsion.iter().copied()));
        let _ = writeln!(s, "pub const STEPS: usize = {};", self.steps);
        let _ = writeln!(s, "/// Straight-walking speed (cm/s), by configuration and propulsion.");
        let _ = writeln!(s, "pub const SPEED: [[f64; {n}]; {}] = [", self.rows.len());
        for rows in &self.rows {
            let _ = writeln!(s, "    [{}],", list(&mut rows.iter().map(|r| r.speed)));
        }
        let _ = writeln!(s, "];");
        let _ = writeln!(s, "/// Steady curvature (1/cm), NaN where the run fell or wandered.");
        let _ = writeln!(s, "pub static CURVATURE: [[[f64; {m}]; {n}]; {}] = [", self.rows.len());
        for rows in &self.rows {
            let _ = writeln!(s, "    [");
            for r in rows {
                let _ = writeln!(s, "        [{}],", list(&mut r.curvature.iter().map(|k| k.unwrap_or(f64::NAN))));
            }
            let _ = writeln!(s, "    ],");
        }
        let _ = writeln!(s, "];");
        s
    }
}

/// The cells of one map row: configuration c at propulsion f0, every intensity.
pub fn map_cells(c: &Configuration, f0: f64, steps: usize) -> Vec<Cell> {
    (0..=steps)
        .map(|k| {
            let t = k as f64 / steps as f64;
            Cell { index: k, controls: c.controls(f0, t, 1.0), intensity: t, s: None }
        })
        .collect()
}

/// Measure one map row.
pub fn map_row(base: &Params, c: &Configuration, f0: f64, steps: usize) -> Result<MapRow, ParamError> {
    let results = crate::sweep::run_group(base, &map_cells(c, f0, steps))?;
    Ok(MapRow {
        speed: results[0].straight_speed.unwrap_or(0.0),
        curvature: results.iter().map(|r| r.steady_curvature()).collect(),
    })
}

/// Measure the whole map on every core.
#[cfg(not(target_arch = "wasm32"))]
pub fn measure_map(base: &Params) -> Result<TurningMap, ParamError> {
    use rayon::prelude::*;
    let jobs: Vec<(usize, f64)> = (0..CONFIGURATIONS.len()).flat_map(|c| MAP_PROPULSION.map(|f| (c, f))).collect();
    let rows: Result<Vec<MapRow>, ParamError> =
        jobs.par_iter().map(|&(c, f)| map_row(base, &CONFIGURATIONS[c], f, MAP_STEPS)).collect();
    let rows = rows?;
    let n = MAP_PROPULSION.len();
    Ok(TurningMap { propulsion: MAP_PROPULSION.to_vec(), steps: MAP_STEPS, rows: rows.chunks(n).map(|r| r.to_vec()).collect() })
}

impl MapRow {
    /// The usable part: the largest step k such that steps 0..=k+MARGIN_STEPS are all steady.
    fn usable(&self) -> Option<usize> {
        let n = self.curvature.iter().take_while(|k| k.is_some()).count();
        n.checked_sub(MARGIN_STEPS + 1)
    }

    /// Largest curvature reachable within the margin (1/cm).
    pub fn capacity(&self) -> f64 {
        self.usable().map_or(0.0, |u| self.envelope(u).last().copied().unwrap_or(0.0))
    }

    /// Running maximum of the curvature up to step u: inverting it gives the smallest
    /// intensity that reaches a curvature.
    fn envelope(&self, u: usize) -> Vec<f64> {
        let mut m = 0.0_f64;
        self.curvature[..=u].iter().map(|k| {
            m = m.max(k.unwrap_or(0.0));
            m
        }).collect()
    }

    /// Intensity (0 to 1) for curvature `kappa` >= 0, at most the usable intensity.
    pub fn intensity_for(&self, kappa: f64, steps: usize) -> f64 {
        let Some(u) = self.usable() else { return 0.0 };
        let env = self.envelope(u);
        let step = 1.0 / steps as f64;
        match env.iter().position(|&k| k >= kappa) {
            Some(0) => 0.0,
            Some(j) => {
                let (a, b) = (env[j - 1], env[j]);
                let frac = if b > a { (kappa - a) / (b - a) } else { 1.0 };
                (j as f64 - 1.0 + frac) * step
            }
            None => u as f64 * step,
        }
    }
}

impl TurningMap {
    /// Rows bracketing propulsion f0 and the weight of the upper one.
    fn bracket(&self, f0: f64) -> (usize, usize, f64) {
        let p = &self.propulsion;
        let hi = p.iter().position(|&x| x >= f0).unwrap_or(p.len() - 1);
        if hi == 0 || p[hi] <= f0 {
            return (hi, hi, 0.0);
        }
        (hi - 1, hi, (f0 - p[hi - 1]) / (p[hi] - p[hi - 1]))
    }

    /// What configuration `c` can deliver at f0: capacity (1/cm), the lower of the two rows.
    pub fn capacity(&self, c: usize, f0: f64) -> f64 {
        let (a, b, _) = self.bracket(f0);
        self.rows[c][a].capacity().min(self.rows[c][b].capacity())
    }

    /// Intensity for curvature `kappa` (>= 0) of configuration c at f0, interpolated in
    /// propulsion and kept within both rows' usable intensities.
    pub fn intensity(&self, c: usize, f0: f64, kappa: f64) -> f64 {
        let (a, b, w) = self.bracket(f0);
        let k = kappa.min(self.capacity(c, f0));
        let (ra, rb) = (&self.rows[c][a], &self.rows[c][b]);
        let t = (1.0 - w) * ra.intensity_for(k, self.steps) + w * rb.intensity_for(k, self.steps);
        let cap = |r: &MapRow| r.usable().map_or(0.0, |u| u as f64 / self.steps as f64);
        t.min(cap(ra)).min(cap(rb))
    }

    /// Straight-walking speed at f0 (cm/s), interpolated.
    pub fn speed(&self, f0: f64) -> f64 {
        let (a, b, w) = self.bracket(f0);
        (1.0 - w) * self.rows[0][a].speed + w * self.rows[0][b].speed
    }

    /// NaN when the map is empty, so that no cruise passes the check.
    pub fn propulsion_range(&self) -> (f64, f64) {
        (self.propulsion.first().copied().unwrap_or(f64::NAN), self.propulsion.last().copied().unwrap_or(f64::NAN))
    }
}

// ---- policies ------------------------------------------------------------------------------

/// How the pilot chooses what to turn with.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PolicyKind {
    /// One strategy throughout.
    Fixed(Strategy),
    /// The paper's conclusion: bending below 5 cm/s, lateral force at 5-15 cm/s, lateral shift
    /// above 15 cm/s.
    Paper,
    /// At each moment the configuration, single or combined, with the most margin for the demand.
    Best,
}

/// Speeds (cm/s) at which the paper's best strategy changes.
pub const PAPER_BANDS: (f64, f64) = (5.0, 15.0);

impl PolicyKind {
    pub const NAMES: &'static str = "fixed:bending, fixed:lateral-force, fixed:lateral-shift, paper, best";

    pub fn parse(text: &str) -> Result<PolicyKind, ParamError> {
        let bad = || ParamError::new("policy", f64::NAN, format!("one of {}", PolicyKind::NAMES));
        match text {
            "paper" => Ok(PolicyKind::Paper),
            "best" => Ok(PolicyKind::Best),
            _ => text.strip_prefix("fixed:").and_then(Strategy::parse).map(PolicyKind::Fixed).ok_or_else(bad),
        }
    }

    pub fn id(&self) -> String {
        match self {
            PolicyKind::Fixed(s) => format!("fixed:{}", s.name()),
            PolicyKind::Paper => "paper".into(),
            PolicyKind::Best => "best".into(),
        }
    }

    pub fn describe(&self) -> String {
        match self {
            PolicyKind::Fixed(s) => format!("{} only, at any speed", s.title()),
            PolicyKind::Paper => "the paper's speed-dependent choice: bending below 5 cm/s, lateral force at 5-15 cm/s, lateral shift above".into(),
            PolicyKind::Best => "whichever configuration, single or combined, has the most margin at this speed".into(),
        }
    }

    /// Whether speed adaptation is on unless asked otherwise.
    pub fn adapts_speed_by_default(&self) -> bool {
        !matches!(self, PolicyKind::Fixed(_))
    }

    /// Configurations this policy may use at propulsion f0.
    fn candidates(&self, map: &TurningMap, f0: f64) -> Vec<usize> {
        let single = |s: Strategy| CONFIGURATIONS.iter().position(|c| c.parts.len() == 1 && c.parts[0].0 == s).unwrap_or(0);
        match self {
            PolicyKind::Fixed(s) => vec![single(*s)],
            PolicyKind::Paper => {
                let v = map.speed(f0);
                let s = if v < PAPER_BANDS.0 {
                    Strategy::Bending
                } else if v <= PAPER_BANDS.1 {
                    Strategy::LateralForce
                } else {
                    Strategy::LateralShift
                };
                vec![single(s)]
            }
            PolicyKind::Best => (0..CONFIGURATIONS.len()).collect(),
        }
    }

    /// Largest curvature the policy can deliver at f0 (1/cm).
    fn capacity(&self, map: &TurningMap, f0: f64) -> f64 {
        self.candidates(map, f0).into_iter().map(|c| map.capacity(c, f0)).fold(0.0, f64::max)
    }
}

/// A pilot's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Policy {
    pub kind: PolicyKind,
    /// Propulsion on straight stretches (dyn).
    pub cruise: f64,
    /// Slow down when the demand ahead is more than the policy can deliver at cruise speed.
    pub adapt_speed: bool,
}

/// Default cruise propulsion (dyn): about 20 cm/s, where only lateral shift is the paper's
/// choice and a sharp corner asks for slowing down.
pub const DEFAULT_CRUISE: f64 = 700.0;

impl Policy {
    pub fn new(kind: PolicyKind, cruise: f64, adapt_speed: Option<bool>) -> Result<Policy, ParamError> {
        let (lo, hi) = turning_map().propulsion_range();
        if !(cruise.is_finite() && (lo..=hi).contains(&cruise)) {
            return Err(ParamError::new("cruise", cruise, format!("[{lo}, {hi}] dyn (the turning map's propulsion range)")));
        }
        Ok(Policy { kind, cruise, adapt_speed: adapt_speed.unwrap_or(kind.adapts_speed_by_default()) })
    }
}

// ---- the pilot ---------------------------------------------------------------------------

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
            if total > 0.0 { (1.0 - left / total).clamp(0.0, 1.0) } else { 1.0 }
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
        let new_touchdown = events
            .iter()
            .rev()
            .take_while(|e| e.t > self.seen_until)
            .any(|e: &LimbEvent| e.kind == Transition::Touchdown && e.limb.is_fore());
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
        let ahead = if self.course.follow_path() {
            self.course.curvature_ahead(i, ANTICIPATE_BASE + ANTICIPATE_TIME * speed)
        } else {
            0.0
        };
        let need = wanted.max(ahead) * HEADROOM;
        let f0 = if policy.adapt_speed { choose_propulsion(map, &policy.kind, policy.cruise, need) } else { policy.cruise };
        let kappa = wanted.min(policy.kind.capacity(map, f0));
        let sign = if alpha >= 0.0 { 1.0 } else { -1.0 };
        let current = self.decision.map(|d| d.configuration);
        let c = choose_configuration(map, &policy.kind, f0, kappa, current);
        let t = map.intensity(c, f0, kappa);
        Decision { configuration: c, desired_curvature: sign * kappa, controls: CONFIGURATIONS[c].controls(f0, t, sign) }
    }
}

/// The pose after `length` cm along an arc of curvature `k` from (pos, heading).
fn along_arc(pos: glam::DVec2, heading: f64, k: f64, length: f64) -> (glam::DVec2, f64) {
    let turn = k * length;
    let chord = if turn.abs() < 1e-9 { length } else { 2.0 * (0.5 * turn).sin() / k };
    (pos + glam::DVec2::from_angle(heading + 0.5 * turn) * chord, heading + turn)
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
    levels.into_iter().fold((cruise, -1.0), |(bp, bc), p| {
        let c = kind.capacity(map, p);
        if c > bc { (p, c) } else { (bp, bc) }
    }).0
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
        if cap <= 0.0 { f64::INFINITY } else { kappa / cap }
    };
    cands.into_iter().min_by(|&a, &b| share(a).total_cmp(&share(b))).unwrap_or(0)
}

// ---- a whole course, from the library and the CLI ---------------------------------------------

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
    if sign < 0.0 { Limb::RF } else { Limb::LF }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn configurations_set_their_strategies_and_tags() {
        let c = configuration("bending+lateral-force").unwrap();
        let u = c.controls(200.0, 0.4, -1.0);
        assert_eq!((u.bending, u.lateral_force, u.lateral_shift, u.axial_shift), (-0.4, -100.0, 0.0, 1.0));
        assert_eq!(CONFIGURATIONS.map(|c| c.tag()), [1, 2, 3, 4, 5]);
    }

    #[test]
    fn policies_parse_with_clear_errors() {
        assert_eq!(PolicyKind::parse("fixed:lateral-force").unwrap(), PolicyKind::Fixed(Strategy::LateralForce));
        assert_eq!(PolicyKind::parse("best").unwrap().id(), "best");
        let e = PolicyKind::parse("fastest").unwrap_err().to_string();
        assert!(e.contains("policy") && e.contains("fixed:bending"), "{e}");
        let e = Policy::new(PolicyKind::Paper, 5000.0, None).unwrap_err().to_string();
        assert!(e.starts_with("invalid cruise = 5000: valid range is [60, 1120] dyn"), "{e}");
    }

    #[test]
    fn map_row_inversion_respects_the_margin() {
        let row = MapRow { speed: 5.0, curvature: vec![Some(0.0), Some(0.05), Some(0.1), Some(0.15), Some(0.2), None] };
        // Steps 0..=4 are steady; with two steps of margin, step 2 is the last usable.
        assert_eq!(row.usable(), Some(2));
        assert!((row.capacity() - 0.1).abs() < 1e-12);
        let steps = 5;
        assert!((row.intensity_for(0.075, steps) - 1.5 / 5.0).abs() < 1e-12);
        assert!((row.intensity_for(0.5, steps) - 2.0 / 5.0).abs() < 1e-12);
        assert_eq!(row.intensity_for(0.0, steps), 0.0);
        let unstable = MapRow { speed: 5.0, curvature: vec![Some(0.0), None, None] };
        assert_eq!(unstable.capacity(), 0.0);
    }
}

