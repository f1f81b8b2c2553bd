//! The limb transitions at one instant (docs/MODEL.md point 8): extension liftoffs, then the most
//! unloaded limb, then a touchdown on loss of balance, repeated until the configuration is
//! admissible or no swinging limb can restore it.

use super::events::EV_BALANCE;
use super::{Failure, FailureReason, Simulation, LOAD_TOL, MIN_COM_HEIGHT_FRACTION};
use crate::model::geometry::Limb;
use crate::model::limbs::{longest_swinging, LimbEvent, Phase, Transition};
use crate::model::support::{LoadMap, SupportLine};
use glam::DVec2;

/// Most transitions applied at one instant before the configuration counts as inadmissible.
const MAX_CASCADE: usize = 16;

impl Simulation {
    pub(super) fn fail(&mut self, reason: FailureReason) {
        if self.failure.is_none() {
            self.failure = Some(Failure { time: self.t, reason, stance_limbs: self.n_stance });
        }
    }

    pub(super) fn rebuild_stance(&mut self) {
        self.n_stance = 0;
        self.n_fore = (self.limbs[0].phase == Phase::Stance) as usize + (self.limbs[1].phase == Phase::Stance) as usize;
        for i in 0..4 {
            if self.limbs[i].phase == Phase::Stance {
                self.stance[self.n_stance] = i;
                self.n_stance += 1;
            }
        }
        self.rebuild_pushers();
        let paws: [Option<DVec2>; 4] = std::array::from_fn(|i| (self.limbs[i].phase == Phase::Stance).then_some(self.limbs[i].paw));
        self.load_map = LoadMap::new(&paws, self.weight);
        self.line = if self.n_stance == 2 {
            let (a, b) = (self.limbs[self.stance[0]].paw, self.limbs[self.stance[1]].paw);
            // A new two-limb phase starts at h_c = H (MODEL-NOTES point 6).
            Some(SupportLine::new(a, b, self.state.pos, self.params.body.height))
        } else {
            None
        };
    }

    pub(super) fn rebuild_pushers(&mut self) {
        self.net_at_state = None;
        for k in 0..self.n_stance {
            let i = self.stance[k];
            let g = &self.geom.limbs[i];
            let lateral = if Limb::ALL[i].is_fore() { self.params.controls.lateral_force } else { 0.0 };
            self.pushers.set(k, self.limbs[i].paw, g.target, g.push_frame, lateral);
        }
    }

    pub(super) fn record(&mut self, i: usize, kind: Transition) {
        self.events.push(LimbEvent {
            limb: Limb::ALL[i],
            kind,
            t: self.t,
            paw: self.limbs[i].paw,
            com: self.state.pos,
            path: self.state.path,
        });
    }

    pub(super) fn lift(&mut self, i: usize, kind: Transition) {
        self.record(i, kind);
        self.limbs[i].phase = Phase::Swing;
        self.limbs[i].since = self.t;
        self.rebuild_stance();
    }

    pub(super) fn touch_down(&mut self, i: usize) {
        let rot = self.rot;
        let g = &self.geom.limbs[i];
        let (td, reference) = (g.touchdown, g.extension_reference(self.params.variant.displacement_reference));
        let l = &mut self.limbs[i];
        l.phase = Phase::Stance;
        l.paw = self.state.pos + rot.apply(td);
        l.reference = reference;
        l.since = self.t;
        self.record(i, Transition::Touchdown);
        self.rebuild_stance();
    }

    /// Apply every transition due at this instant, in a fixed order: extension liftoffs, then
    /// the most-unloaded limb, then (with fewer than three limbs down) a touchdown on loss of
    /// balance; repeat until the configuration is admissible, or fail.
    pub(super) fn cascade(&mut self) {
        for _ in 0..MAX_CASCADE {
            if self.failure.is_some() {
                return;
            }
            let (y, rot) = (self.state, self.rot);
            // 1. Extension: |dr_i| >= D_i.
            let extended: Vec<usize> =
                self.stance[..self.n_stance].iter().copied().filter(|&i| self.displacement(i, rot, y.pos) >= self.geom.limbs[i].max_displacement).collect();
            if !extended.is_empty() {
                for i in extended {
                    self.lift(i, Transition::LiftoffExtended);
                }
                continue;
            }
            // 2. Unloading: G_i <= 0, the most negative first (lifting it changes the others).
            let Some((loads, total)) = self.loads_at(y.pos, y.vel) else {
                self.fail(FailureReason::DegenerateSupport);
                return;
            };
            if self.n_stance == 2 {
                let b = &self.params.body;
                let s = self.line.as_ref().map(|l| l.state(y.pos, y.vel));
                if total <= 0.0 {
                    self.fail(FailureReason::TotalLoadLost);
                    return;
                }
                if s.is_some_and(|s| s.com_height <= MIN_COM_HEIGHT_FRACTION * b.height) {
                    self.fail(FailureReason::ComTooLow);
                    return;
                }
            }
            if self.n_stance >= 2 {
                let tol = LOAD_TOL * self.weight;
                let rates = self.load_rates(y.vel, total);
                let unloaded = |i: usize| loads[i] <= -tol || (loads[i] <= tol && rates[i] <= 0.0);
                let worst = self.stance[..self.n_stance].iter().copied().filter(|&i| unloaded(i)).min_by(|&a, &b| loads[a].total_cmp(&loads[b]));
                if let Some(i) = worst {
                    self.lift(i, Transition::LiftoffUnloaded);
                    continue;
                }
            }
            // 3. Loss of balance: fewer than two limbs down, or dG_tot/dt <= 0 with two.
            let balance_lost = match self.n_stance {
                0 | 1 => true,
                2 => self.event_values(&y, rot, None).0[EV_BALANCE] <= 0.0,
                _ => false,
            };
            if !balance_lost {
                return;
            }
            match longest_swinging(&self.limbs, self.t) {
                Some(limb) => self.touch_down(limb.index()),
                None => {
                    self.fail(FailureReason::SupportLost);
                    return;
                }
            }
        }
        self.fail(FailureReason::SupportLost);
    }
}
