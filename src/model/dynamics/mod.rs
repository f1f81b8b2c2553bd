//! Equations of motion (Eqs. 1-2), the integration step, and the events that switch limbs.
//!
//! Between events the limb configuration is fixed and the body obeys a smooth ODE, integrated
//! with classical RK4. Every event function (loads, extension, dG_tot/dt, the failure limits)
//! is checked at the end of each step; when one has crossed zero its time is located inside
//! the step by the Illinois method on the RK4 solution, the state is advanced to that time and
//! the transitions are applied there. The event functions and their location are in `events`,
//! the transitions in `transitions`, the drawing state in `snapshot`.

mod events;
mod failure;
mod forces;
mod snapshot;
mod transitions;

pub use failure::{Failure, FailureReason};
pub use snapshot::{LimbSnapshot, Snapshot};

use crate::model::geometry::{Geometry, Limb, Rot};
use crate::model::limbs::{LimbEvent, LimbState, Phase};
use crate::model::params::{Controls, DisplacementReference, ParamError, Params};
use crate::model::support::{LoadMap, SupportLine};
use events::N_EV;
use forces::Pushers;
use glam::DVec2;
use serde::Serialize;

/// COM height, as a fraction of H, below which two-limb support counts as a fall.
pub const MIN_COM_HEIGHT_FRACTION: f64 = 0.5;
/// Largest axial shift the starting stagger is laid out for, as a fraction of D: 1 cm for the
/// mouse of Table 1 (a length, so that a geometrically scaled body starts alike).
pub const START_AXIAL_SHIFT: f64 = 0.2;
/// Loads within this fraction of mg of zero count as zero: the limb lifts only if its load is
/// not rising. A limb that lands just as the COM crosses the opposite support edge starts at
/// G = 0 exactly, and rounding alone must not decide whether it stays down.
const LOAD_TOL: f64 = 1e-9;
/// Largest push impulse (g cm/s): 40 cm/s of velocity change for the default 25 g body.
pub const MAX_PUSH: f64 = 1000.0;

/// The body's state: COM position, yaw, their rates, and the distance travelled.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct State {
    pub pos: DVec2,
    pub yaw: f64,
    pub vel: DVec2,
    pub omega: f64,
    pub path: f64,
}

impl State {
    #[inline]
    fn add_scaled(&self, d: &State, h: f64) -> State {
        State {
            pos: self.pos + d.pos * h,
            yaw: self.yaw + d.yaw * h,
            vel: self.vel + d.vel * h,
            omega: self.omega + d.omega * h,
            path: self.path + d.path * h,
        }
    }
    fn is_finite(&self) -> bool {
        self.pos.is_finite() && self.yaw.is_finite() && self.vel.is_finite() && self.omega.is_finite()
    }
}

/// A simulation you build, step, steer and read.
#[derive(Clone, Debug)]
pub struct Simulation {
    params: Params,
    geom: Geometry,
    state: State,
    /// Rot::new(state.yaw), kept with the state so each step computes one sincos.
    rot: Rot,
    t: f64,
    limbs: [LimbState; 4],
    /// Stance limbs in limb order; `n_stance` of them are valid.
    stance: [usize; 4],
    n_stance: usize,
    /// The support line while exactly two limbs are down.
    line: Option<SupportLine>,
    /// What the force law needs of each stance limb, in `stance` order.
    pushers: Pushers,
    /// Net force and torque at the current state, when the last step's balance check computed
    /// them; cleared by anything that changes the state or the support.
    net_at_state: Option<(DVec2, f64)>,
    /// Loads of Eqs. 3-4 as an affine map of the COM position, with three or four limbs
    /// down; None otherwise or if the paws are collinear.
    load_map: Option<LoadMap>,
    failure: Option<Failure>,
    events: Vec<LimbEvent>,
    stats: Stats,
    // Derived constants.
    weight: f64,
    /// 1/m, 1/I with I = m L^2 / 12, and lambda I / m: the hot loop multiplies.
    inv_mass: f64,
    inv_inertia: f64,
    yaw_friction: f64,
    /// Stance forelimbs: they come first in `stance`.
    n_fore: usize,
}

/// Work counters, for benchmarks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// RK4 steps taken (full and partial).
    pub steps: u64,
    /// Events located inside a step.
    pub events_located: u64,
    /// Trial RK4 steps spent locating them.
    pub locate_steps: u64,
}

impl Simulation {
    /// A simulation from validated parameters, standing on four staggered paws and moving
    /// forward at about the straight-walking speed, so the gait settles within a few strides.
    /// The stance is the lateral-sequence stagger for a left turn (or straight walking) and its
    /// mirror image for a right turn (`Controls::turn_sign`).
    pub fn new(params: &Params) -> Result<Simulation, ParamError> {
        Simulation::with_start(params, params.controls.turn_sign())
    }

    /// As [`Simulation::new`], with the starting stagger chosen by `turn_sign` (< 0: mirrored).
    pub fn with_start(params: &Params, turn_sign: f64) -> Result<Simulation, ParamError> {
        params.validate()?;
        let p = *params;
        let geom = Geometry::new(&p.body, &p.controls, &p.variant);
        // A lateral-sequence stagger (RH just landed, then LF, LH, RF): fractions of the stance
        // excursion already covered. A right turn starts from its mirror image, so that every
        // right turn is exactly the mirror image of the left one.
        // The stagger is laid out for an axial shift of at most START_AXIAL_SHIFT: with more, the
        // first liftoff of this layout leaves no admissible support, though the gait at that
        // shift is stable once reached (docs/MODEL.md point 10).
        let covered = [0.25, 0.75, 0.5, 0.0];
        let right = turn_sign < 0.0;
        let layout = Controls { axial_shift: p.controls.axial_shift.min(START_AXIAL_SHIFT * p.body.max_displacement), ..p.controls };
        let start_geom = Geometry::new(&p.body, &layout, &p.variant);
        let limbs = Limb::ALL.map(|l| {
            let g = &start_geom.limbs[l.index()];
            let phase_of = if right { l.mirror() } else { l };
            let back = DVec2::new(covered[phase_of.index()] * g.max_displacement, 0.0);
            let reference = g.extension_reference(p.variant.displacement_reference);
            LimbState { phase: Phase::Stance, paw: g.touchdown - back, reference, since: 0.0 }
        });
        let b = &p.body;
        let mut sim = Simulation {
            params: p,
            geom,
            state: State { vel: DVec2::new(3.0 * p.controls.propulsion / b.friction, 0.0), ..State::default() },
            rot: Rot::IDENTITY,
            t: 0.0,
            limbs,
            stance: [0, 1, 2, 3],
            n_stance: 4,
            line: None,
            pushers: Pushers::default(),
            net_at_state: None,
            load_map: None,
            failure: None,
            events: Vec::new(),
            stats: Stats::default(),
            weight: b.mass * b.gravity,
            inv_mass: 1.0 / b.mass,
            inv_inertia: 12.0 / (b.mass * b.length * b.length),
            yaw_friction: b.friction * b.length * b.length / 12.0,
            n_fore: 4,
        };
        sim.rebuild_stance();
        sim.cascade();
        Ok(sim)
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn controls(&self) -> &Controls {
        &self.params.controls
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn failure(&self) -> Option<Failure> {
        self.failure
    }

    /// The footfall record: every touchdown and liftoff so far, in time order.
    pub fn events(&self) -> &[LimbEvent] {
        &self.events
    }

    /// Keep only the footfalls `keep` accepts (a long run drops those it will not read).
    pub fn retain_events(&mut self, keep: impl FnMut(&LimbEvent) -> bool) {
        self.events.retain(keep);
    }

    /// The footfall record, moved out (the simulation's is left empty).
    pub fn take_events(&mut self) -> Vec<LimbEvent> {
        std::mem::take(&mut self.events)
    }

    /// Forget the footfall record before index `keep_from` (for long interactive runs).
    pub fn discard_events_before(&mut self, keep_from: usize) {
        self.events.drain(..keep_from.min(self.events.len()));
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    pub fn phase(&self, limb: Limb) -> Phase {
        self.limbs[limb.index()].phase
    }

    pub fn stance_count(&self) -> usize {
        self.n_stance
    }

    /// A push: a horizontal impulse `impulse` (g cm/s = dyn s, world frame) on the body, as a
    /// jump of the COM velocity by impulse / m. The limb rules are then checked at once, as after
    /// any event: a push can unbalance two-limb support or unload a limb on the spot.
    pub fn push(&mut self, impulse: DVec2) -> Result<(), ParamError> {
        for (name, v) in [("impulse x", impulse.x), ("impulse y", impulse.y)] {
            if !v.is_finite() {
                return Err(ParamError::new(name, v, format!("[-{MAX_PUSH}, {MAX_PUSH}] g cm/s")));
            }
        }
        let size = impulse.length();
        if size > MAX_PUSH {
            return Err(ParamError::new("impulse", size, format!("[0, {MAX_PUSH}] g cm/s (its magnitude)")));
        }
        if self.failure.is_none() {
            self.state.vel += impulse * self.inv_mass;
            self.net_at_state = None;
            self.cascade();
        }
        Ok(())
    }

    /// Change the controls while running; stance paws stay where they are.
    pub fn set_controls(&mut self, controls: Controls) -> Result<(), ParamError> {
        controls.validate_against(&self.params.body)?;
        self.apply_controls(controls);
        Ok(())
    }

    /// `set_controls` for controls already known to be valid (the protocol's ramp).
    pub(crate) fn apply_controls(&mut self, controls: Controls) {
        if controls == self.params.controls {
            return;
        }
        self.params.controls = controls;
        self.geom = Geometry::new(&self.params.body, &controls, &self.params.variant);
        self.rebuild_pushers();
        // A shorter extension limit can be passed at once.
        if self.failure.is_none() {
            self.cascade();
        }
    }

    /// Advance by one step of `numerics.dt`.
    pub fn step(&mut self) {
        self.integrate(self.params.numerics.dt);
    }

    /// Advance by `duration` seconds in steps of at most `numerics.dt`. Stops at a failure.
    pub fn advance(&mut self, duration: f64) {
        let dt = self.params.numerics.dt;
        let end = self.t + duration;
        while self.failure.is_none() && self.t < end - 1e-12 {
            self.integrate(dt.min(end - self.t));
        }
    }

    /// [`Simulation::advance`] with `stop` polled before each step: true ends it where it is (a
    /// caller's interruption, such as Ctrl-C in Python); the steps taken are `advance`'s.
    pub fn advance_until_stopped(&mut self, duration: f64, stop: &dyn Fn() -> bool) {
        let dt = self.params.numerics.dt;
        let end = self.t + duration;
        while self.failure.is_none() && self.t < end - 1e-12 && !stop() {
            self.integrate(dt.min(end - self.t));
        }
    }

    /// Integrate over `h` seconds, stopping at each event inside to apply it.
    fn integrate(&mut self, h: f64) {
        let mut remaining = h;
        // Each pass either finishes the interval or applies at least one transition.
        let mut passes = 0;
        while remaining > 0.0 && self.failure.is_none() {
            passes += 1;
            if passes > 1000 {
                self.fail(FailureReason::SupportLost);
                return;
            }
            let (y0, rot0) = (self.state, self.rot);
            // The force at the step's start was already computed if the last step's balance
            // check needed it, with the same state, rotation and support.
            let f0 = match self.net_at_state.take() {
                Some(net) => self.deriv_from(&y0, net),
                None => self.deriv_at(rot0, &y0),
            };
            let y1 = self.rk4(&y0, rot0, &f0, remaining);
            self.stats.steps += 1;
            if !y1.is_finite() {
                self.fail(FailureReason::NonFinite);
                return;
            }
            let rot1 = Rot::new(y1.yaw);
            let (g1, net1) = self.event_values(&y1, rot1, None);
            let mut hit = [false; N_EV];
            let mut any = false;
            for k in 0..N_EV {
                hit[k] = g1[k] <= 0.0;
                any |= hit[k];
            }
            if !any {
                self.state = y1;
                self.rot = rot1;
                self.t += remaining;
                self.net_at_state = net1;
                return;
            }
            let (tau, y_tau, trials) = self.locate(&y0, rot0, &f0, remaining, &y1, &hit);
            self.stats.events_located += 1;
            self.stats.locate_steps += trials;
            self.state = y_tau;
            self.rot = Rot::new(self.state.yaw);
            // The last part of the interval is the rest; snap tiny remainders to the grid.
            if remaining - tau <= 1e-12 {
                self.t += remaining;
                remaining = 0.0;
            } else {
                self.t += tau;
                remaining -= tau;
            }
            self.cascade();
        }
    }

    #[inline]
    fn rk4(&self, y: &State, base: Rot, k1: &State, h: f64) -> State {
        let at = |s: State| self.deriv_at(Rot::near(base, y.yaw, s.yaw), &s);
        let k2 = at(y.add_scaled(k1, 0.5 * h));
        let k3 = at(y.add_scaled(&k2, 0.5 * h));
        let k4 = at(y.add_scaled(&k3, h));
        State {
            pos: y.pos + (k1.pos + 2.0 * (k2.pos + k3.pos) + k4.pos) * (h / 6.0),
            yaw: y.yaw + (k1.yaw + 2.0 * (k2.yaw + k3.yaw) + k4.yaw) * (h / 6.0),
            vel: y.vel + (k1.vel + 2.0 * (k2.vel + k3.vel) + k4.vel) * (h / 6.0),
            omega: y.omega + (k1.omega + 2.0 * (k2.omega + k3.omega) + k4.omega) * (h / 6.0),
            path: y.path + (k1.path + 2.0 * (k2.path + k3.path) + k4.path) * (h / 6.0),
        }
    }

    /// Net horizontal force (dyn) and yaw torque (dyn cm) on the body; `rot` is its yaw.
    #[inline]
    fn net_force(&self, rot: Rot, y: &State) -> (DVec2, f64) {
        let b = &self.params.body;
        // Every slot's force (the slots past `n_stance` are discarded), then the stance slots
        // summed in order as (forelimbs) + (hindlimbs), like `pair_sum`, so mirror images stay
        // exact.
        let f = self.pushers.forces(rot, y.pos, self.params.controls.propulsion);
        let sum = |slots: std::ops::Range<usize>| {
            let (mut f_x, mut f_y, mut m) = (0.0, 0.0, 0.0);
            for k in slots {
                f_x += f.x[k];
                f_y += f.y[k];
                m += f.torque[k];
            }
            (f_x, f_y, m)
        };
        let (fore, hind) = (sum(0..self.n_fore), sum(self.n_fore..self.n_stance));
        let mut force = DVec2::new(fore.0 + hind.0, fore.1 + hind.1);
        let mut torque = fore.2 + hind.2;
        force -= y.vel * b.friction; // viscous friction (Eq. 1)
        if let Some(line) = &self.line {
            let z = line.z(y.pos);
            force += line.pendulum_force(z, b.mass, b.gravity, b.height); // F_p (Eq. 1)
        }
        torque -= self.yaw_friction * y.omega; // M_f = lambda I omega / m (Eq. 2)
        (force, torque)
    }

    /// Time derivative of the state: Eqs. 1 and 2.
    #[inline]
    fn deriv_at(&self, rot: Rot, y: &State) -> State {
        self.deriv_from(y, self.net_force(rot, y))
    }

    /// Eqs. 1 and 2 from the net force and torque at `y`.
    #[inline]
    fn deriv_from(&self, y: &State, (force, torque): (DVec2, f64)) -> State {
        State {
            pos: y.vel,
            yaw: y.omega,
            vel: force * self.inv_mass,
            omega: torque * self.inv_inertia,
            path: y.vel.length(),
        }
    }

    /// Loads of the stance limbs at `pos` (dyn), indexed by limb; None if degenerate. Also
    /// returns G_tot.
    fn loads_at(&self, pos: DVec2, vel: DVec2) -> Option<([f64; 4], f64)> {
        let mut out = [0.0; 4];
        let b = &self.params.body;
        match self.n_stance {
            0 | 1 => Some((out, 0.0)),
            2 => {
                let line = self.line.as_ref()?;
                let s = line.state(pos, vel);
                let total = s.total_load(line, b.mass, b.gravity, b.height);
                let (ga, gb) = s.split(total);
                out[self.stance[0]] = ga;
                out[self.stance[1]] = gb;
                Some((out, total))
            }
            n => {
                let map = self.load_map.as_ref()?;
                for &i in &self.stance[..n] {
                    out[i] = map.load(i, pos);
                }
                Some((out, self.weight))
            }
        }
    }

    /// Rates dG_i/dt of the stance limbs' loads (dyn/s), from the COM velocity alone: exact
    /// for three or four limbs (the loads are affine in the COM position); for two limbs the
    /// change of G_tot is left out.
    fn load_rates(&self, vel: DVec2, total: f64) -> [f64; 4] {
        let mut out = [0.0; 4];
        match (self.n_stance, &self.line, &self.load_map) {
            (2, Some(line), _) => {
                let rate = line.offset_rate(vel);
                out[self.stance[0]] = -total * rate;
                out[self.stance[1]] = total * rate;
            }
            (n, _, Some(map)) if n >= 3 => {
                for &i in &self.stance[..n] {
                    out[i] = map.rate(i, vel);
                }
            }
            _ => {}
        }
        out
    }

    /// Paw displacement |dr_i| from its reference in body coordinates (cm).
    fn displacement(&self, i: usize, rot: Rot, pos: DVec2) -> f64 {
        let pb = rot.inverse_apply(self.limbs[i].paw - pos);
        let reference = match self.params.variant.displacement_reference {
            DisplacementReference::Touchdown | DisplacementReference::Hybrid => self.limbs[i].reference,
            DisplacementReference::NominalTarget => self.geom.limbs[i].target,
        };
        (pb - reference).length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The force of limb `i` (propulsion plus lateral force, and its lateral part) with its paw
    /// placed at `paw_body` (body frame) and the body at yaw `yaw`, through the simulation's own
    /// path: its stance pushers rebuilt by `rebuild_pushers`, read back by `snapshot`.
    fn force_with_paw(controls: Controls, i: usize, paw_body: DVec2, yaw: f64) -> (DVec2, DVec2) {
        let mut sim = Simulation::new(&Params { controls, ..Params::default() }).unwrap();
        assert_eq!(sim.stance_count(), 4, "every limb starts in stance");
        sim.state.pos = DVec2::ZERO;
        sim.state.yaw = yaw;
        sim.rot = Rot::new(yaw);
        sim.limbs[i].paw = sim.rot.apply(paw_body);
        sim.rebuild_pushers();
        let l = sim.snapshot().limbs[i];
        (l.force, l.lateral)
    }

    #[test]
    fn propulsion_pushes_toward_the_nominal_target() {
        let c = Controls::default();
        for yaw in [0.0, 0.7] {
            // Paw drifted 1 cm back from its target: the force is F0 along the body axis.
            let (f, _) = force_with_paw(c, Limb::LH.index(), DVec2::new(-1.0, 1.0), yaw);
            assert!((f - Rot::new(yaw).apply(DVec2::X) * c.propulsion).length() < 1e-9, "{f}");
            // No displacement at all (an unshifted touchdown): along the body axis too.
            let (f, _) = force_with_paw(c, Limb::RF.index(), DVec2::new(5.0, -1.0), yaw);
            assert!((f - Rot::new(yaw).apply(DVec2::X) * c.propulsion).length() < 1e-9, "{f}");
        }
    }

    #[test]
    fn a_lateral_shift_gives_a_lateral_push_opposite_to_the_shift() {
        // Left turn: every paw lands 0.3 cm to the right of its target, then drifts back.
        let c = Controls { lateral_shift: 0.3, ..Controls::default() };
        let sim = Simulation::new(&Params { controls: c, ..Params::default() }).unwrap();
        for i in 0..4 {
            let td = sim.geom.limbs[i].touchdown;
            assert!((td - sim.geom.limbs[i].target - DVec2::new(0.0, -0.3)).length() < 1e-12);
            let (f, _) = force_with_paw(c, i, td + DVec2::new(-1.0, 0.0), 0.0);
            assert!(f.y > 0.0 && f.x > 0.0, "{f}");
            assert!((f.length() - c.propulsion).abs() < 1e-9);
            assert!((f.y / f.x - 0.3).abs() < 1e-12, "direction paw -> target");
        }
    }

    #[test]
    fn lateral_force_acts_on_forelimbs_only_across_the_body_axis() {
        let c = Controls { lateral_force: 100.0, ..Controls::default() };
        let yaw = 0.3;
        let axis = Rot::new(yaw).apply(DVec2::X);
        for (limb, paw) in [(Limb::LF, DVec2::new(4.0, 1.0)), (Limb::RF, DVec2::new(4.0, -1.0))] {
            let (f, lateral) = force_with_paw(c, limb.index(), paw, yaw);
            assert!((f - (axis * 330.0 + axis.perp() * 100.0)).length() < 1e-9, "{limb:?}: {f}");
            assert!((lateral - axis.perp() * 100.0).length() < 1e-9, "{limb:?}: {lateral}");
        }
        for (limb, paw) in [(Limb::LH, DVec2::new(-1.0, 1.0)), (Limb::RH, DVec2::new(-1.0, -1.0))] {
            let (f, lateral) = force_with_paw(c, limb.index(), paw, yaw);
            assert!((f - axis * 330.0).length() < 1e-9, "{limb:?}: {f}");
            assert_eq!(lateral, DVec2::ZERO, "{limb:?}: hindlimbs get no lateral force");
        }
    }

    #[test]
    fn straight_walking_start_is_admissible() {
        let sim = Simulation::new(&Params::default()).unwrap();
        assert!(sim.failure().is_none());
        let snap = sim.snapshot();
        assert_eq!(sim.stance_count(), 4);
        assert!((snap.total_load - 25_000.0).abs() < 1e-9);
        assert!(snap.limbs.iter().all(|l| l.load > 0.0));
    }
}
