//! Event functions and their location inside a step: each crosses zero at a limb transition or a
//! failure (docs/MODEL.md, Numerics). When one has crossed, the Illinois method finds the
//! earliest crossing on the RK4 solution from the step's start.

use super::{Simulation, State, LOAD_TOL, MIN_COM_HEIGHT_FRACTION};
use crate::model::geometry::Rot;
use glam::DVec2;

/// Event functions: each is positive while nothing happens and crosses zero at its event.
pub(super) const EV_UNLOAD: usize = 0; // + limb index: the load G_i
pub(super) const EV_EXTEND: usize = 4; // + limb index: D_i - |dr_i|
pub(super) const EV_BALANCE: usize = 8; // dG_tot/dt (two-limb support)
pub(super) const EV_TOTAL_LOAD: usize = 9; // G_tot (two-limb support)
pub(super) const EV_HEIGHT: usize = 10; // h_c - h_min (two-limb support)
pub(super) const N_EV: usize = 11;

/// Width (s) to which an event time is located.
pub(super) const EVENT_TIME_TOL: f64 = 1e-10;

impl Simulation {
    /// Earliest time in (0, h] at which one of the `hit` event functions reaches zero, and the
    /// RK4 state there; `y1` is the step's end (the RK4 solution at h, already computed). Also
    /// returns the number of trial steps taken.
    pub(super) fn locate(&self, y0: &State, rot0: Rot, f0: &State, h: f64, y1: &State, hit: &[bool; N_EV]) -> (f64, State, u64) {
        let min_hit = |g: [f64; N_EV]| (0..N_EV).filter(|&k| hit[k]).map(|k| g[k]).fold(f64::INFINITY, f64::min);
        let at = |y: &State| min_hit(self.event_values(y, Rot::near(rot0, y0.yaw, y.yaw), Some(hit)).0);
        let phi = |tau: f64| {
            let y = self.rk4(y0, rot0, f0, tau);
            (at(&y), y)
        };
        let (mut lo, mut hi) = (0.0, h);
        let mut g_lo = min_hit(self.event_values(y0, rot0, Some(hit)).0);
        // The trial at h is the step itself: the same RK4 solution, not computed again.
        let (mut g_hi, mut y_hi) = (at(y1), *y1);
        if !(g_lo > 0.0) {
            return (0.0, self.rk4(y0, rot0, f0, 0.0), 1);
        }
        let mut side = 0i8;
        let mut trials = 0;
        for _ in 0..60 {
            if hi - lo <= EVENT_TIME_TOL {
                break;
            }
            // Illinois: regula falsi with the stale end's value halved.
            let mut tau = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
            if !(tau > lo && tau < hi) {
                tau = 0.5 * (lo + hi);
            }
            let (g, y) = phi(tau);
            trials += 1;
            if g > 0.0 {
                lo = tau;
                g_lo = g;
                if side == -1 {
                    g_hi *= 0.5;
                }
                side = -1;
            } else {
                hi = tau;
                g_hi = g;
                y_hi = y;
                if side == 1 {
                    g_lo *= 0.5;
                }
                side = 1;
            }
        }
        (hi, y_hi, trials)
    }

    /// The event functions at state `y` (+inf where inactive). With `only`, just those. Also the
    /// net force and torque at `y` when the balance rule needed them (two-limb support).
    pub(super) fn event_values(&self, y: &State, rot: Rot, only: Option<&[bool; N_EV]>) -> ([f64; N_EV], Option<(DVec2, f64)>) {
        let want = |k: usize| only.is_none_or(|m| m[k]);
        let mut g = [f64::INFINITY; N_EV];
        let mut net = None;
        let n = self.n_stance;
        for &i in &self.stance[..n] {
            if want(EV_EXTEND + i) {
                g[EV_EXTEND + i] = self.geom.limbs[i].max_displacement - self.displacement(i, rot, y.pos);
            }
        }
        let need_loads = n >= 2 && (want(EV_TOTAL_LOAD) || self.stance[..n].iter().any(|&i| want(EV_UNLOAD + i)));
        if need_loads {
            if let Some((loads, total)) = self.loads_at(y.pos, y.vel) {
                for &i in &self.stance[..n] {
                    g[EV_UNLOAD + i] = loads[i] + LOAD_TOL * self.weight;
                }
                if n == 2 {
                    g[EV_TOTAL_LOAD] = total;
                }
            }
        }
        if let (2, Some(line)) = (n, &self.line) {
            let b = &self.params.body;
            let s = line.state(y.pos, y.vel);
            g[EV_HEIGHT] = s.com_height - MIN_COM_HEIGHT_FRACTION * b.height;
            if want(EV_BALANCE) {
                let (force, torque) = self.net_force(rot, y);
                let a_perp = force.dot(line.normal) / b.mass;
                g[EV_BALANCE] = s.total_load_rate(line, a_perp, b.mass, b.gravity, b.height);
                net = Some((force, torque));
            }
        }
        (g, net)
    }
}
