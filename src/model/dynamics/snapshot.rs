//! The full state for drawing and inspection, world frame.

use super::{Failure, Simulation};
use crate::model::geometry::Limb;
use crate::model::limbs::Phase;
use crate::model::support::support_polygon;
use glam::DVec2;
use serde::Serialize;

/// Full state for drawing and inspection.
#[derive(Clone, Debug, Serialize)]
pub struct Snapshot {
    /// Time (s).
    pub t: f64,
    /// COM position (cm).
    pub pos: DVec2,
    /// Yaw of the body axis (rad, counter-clockwise from world x).
    pub yaw: f64,
    /// COM velocity (cm/s).
    pub vel: DVec2,
    /// Yaw rate (rad/s).
    pub omega: f64,
    /// COM height h_c (cm).
    pub com_height: f64,
    pub limbs: [LimbSnapshot; 4],
    /// Convex hull of the stance paws, counter-clockwise (cm).
    pub support: Vec<DVec2>,
    /// The body axis as drawn: rear end, bend apex, front end (cm).
    pub spine: [DVec2; 3],
    /// Inverted-pendulum force F_p (dyn), zero unless two limbs are down.
    pub pendulum_force: DVec2,
    /// Sum of the vertical loads (dyn).
    pub total_load: f64,
    pub failure: Option<Failure>,
}

/// One limb in a [`Snapshot`], world frame.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct LimbSnapshot {
    pub phase: Phase,
    /// Paw position (cm): on the ground in stance, at its target in swing.
    pub paw: DVec2,
    /// Nominal target (cm).
    pub target: DVec2,
    /// Where the paw would touch down now: target plus axial and lateral shift (cm).
    pub touchdown: DVec2,
    /// Vertical load G_i (dyn).
    pub load: f64,
    /// Horizontal force on the body from this limb: propulsion plus lateral force (dyn).
    pub force: DVec2,
    /// The lateral-force part of `force` (dyn); zero for hindlimbs and in swing.
    pub lateral: DVec2,
    /// Time since the last transition (s).
    pub phase_time: f64,
}

impl Simulation {
    /// Everything needed to draw or inspect the model now.
    pub fn snapshot(&self) -> Snapshot {
        let (y, rot) = (&self.state, self.rot);
        let (loads, total) = self.loads_at(y.pos, y.vel).unwrap_or(([0.0; 4], 0.0));
        let forces = self.pushers.forces(rot, y.pos, self.params.controls.propulsion);
        let limbs = Limb::ALL.map(|l| {
            let i = l.index();
            let g = &self.geom.limbs[i];
            let s = &self.limbs[i];
            let target = y.pos + rot.apply(g.target);
            let stance = s.phase == Phase::Stance;
            let slot = self.stance[..self.n_stance].iter().position(|&k| k == i);
            LimbSnapshot {
                phase: s.phase,
                paw: if stance { s.paw } else { target },
                target,
                touchdown: y.pos + rot.apply(g.touchdown),
                load: if stance { loads[i] } else { 0.0 },
                force: slot.map_or(DVec2::ZERO, |k| DVec2::new(forces.x[k], forces.y[k])),
                lateral: slot.map_or(DVec2::ZERO, |k| rot.0.perp() * self.pushers.lateral(k)),
                phase_time: self.t - s.since,
            }
        });
        let paws: Vec<DVec2> = self.stance[..self.n_stance].iter().map(|&i| self.limbs[i].paw).collect();
        let b = &self.params.body;
        let (pendulum_force, com_height) = match &self.line {
            Some(line) => {
                let s = line.state(y.pos, y.vel);
                (line.pendulum_force(s.z, b.mass, b.gravity, b.height), s.com_height)
            }
            None => (DVec2::ZERO, b.height),
        };
        let half = 0.5 * b.length;
        let apex = y.pos + rot.apply(self.geom.apex);
        let (front_seg, rear_seg) = (self.geom.limbs[0].segment, self.geom.limbs[2].segment);
        let spine = [apex + rot.apply(rear_seg.apply(DVec2::new(-half, 0.0))), apex, apex + rot.apply(front_seg.apply(DVec2::new(half, 0.0)))];
        Snapshot {
            t: self.t,
            pos: y.pos,
            yaw: y.yaw,
            vel: y.vel,
            omega: y.omega,
            com_height,
            limbs,
            support: support_polygon(&paws),
            spine,
            pendulum_force,
            total_load: total,
            failure: self.failure,
        }
    }
}
