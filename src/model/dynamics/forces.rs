//! The stance limbs' horizontal forces and yaw torques (Eqs. 1-2): propulsion of magnitude F0
//! from each paw toward its nominal target, turned into the limb's push frame, plus the lateral
//! force on the forelimbs.
//!
//! The limbs are stored one array per component (structure of arrays), so that the compiler
//! evaluates two limbs per SSE2 instruction, lane for lane the same IEEE operations as one limb
//! at a time: the bits are those of scalar code, on every target. Written with vector types, one
//! limb at a time, LLVM's SLP vectoriser instead packs each limb's x and y lanes together and
//! spends more on shuffles than it saves (docs/MODEL.md, Numerics).

use crate::model::geometry::Rot;
use glam::DVec2;

/// Below this paw-to-target distance (cm) the propulsion direction is the segment axis: at an
/// unshifted touchdown the displacement is zero and has no direction.
const MIN_DISPLACEMENT: f64 = 1e-9;

/// What the force law needs of each stance limb, in stance order (slot k is the k-th limb
/// down). Slots past the stance count hold stale values: they are computed and discarded.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Pushers {
    /// Paw on the ground, world frame (cm).
    paw_x: [f64; 4],
    paw_y: [f64; 4],
    /// Nominal target, body frame (cm): what propulsion points toward.
    target_x: [f64; 4],
    target_y: [f64; 4],
    /// The push frame's rotation (cos, sin): a share of the segment's (`Variant::bending_frame`).
    frame_c: [f64; 4],
    frame_s: [f64; 4],
    /// Lateral force (dyn): the control's value for forelimbs, zero for hindlimbs.
    lateral: [f64; 4],
}

/// Every slot's force (x, y; dyn) and yaw torque M_i = (r_i - r_c) x F_i (dyn cm).
pub(super) struct SlotForces {
    pub x: [f64; 4],
    pub y: [f64; 4],
    pub torque: [f64; 4],
}

impl Pushers {
    pub fn set(&mut self, k: usize, paw: DVec2, target: DVec2, frame: Rot, lateral: f64) {
        self.paw_x[k] = paw.x;
        self.paw_y[k] = paw.y;
        self.target_x[k] = target.x;
        self.target_y[k] = target.y;
        self.frame_c[k] = frame.0.x;
        self.frame_s[k] = frame.0.y;
        self.lateral[k] = lateral;
    }

    /// Slot k's lateral force (dyn).
    pub fn lateral(&self, k: usize) -> f64 {
        self.lateral[k]
    }

    /// The forces of all four slots with the body at `pos` and yaw `rot`, propulsion `f0` (dyn).
    #[inline(always)]
    pub fn forces(&self, rot: Rot, pos: DVec2, f0: f64) -> SlotForces {
        let (c, s) = (rot.0.x, rot.0.y);
        let mut out = SlotForces { x: [0.0; 4], y: [0.0; 4], torque: [0.0; 4] };
        for k in 0..4 {
            let (rel_x, rel_y) = (self.paw_x[k] - pos.x, self.paw_y[k] - pos.y);
            // Propulsion F0 points from the paw toward its nominal target in body coordinates
            // ("along paw displacement relative to the nominal target"), so a touchdown shift
            // gives a component opposite to the shift. Rotations commute in the plane, so the
            // segment-frame turn can be applied to the world-frame vector.
            let d_x = (c * self.target_x[k] - s * self.target_y[k]) - rel_x;
            let d_y = (s * self.target_x[k] + c * self.target_y[k]) - rel_y;
            let len = (d_x * d_x + d_y * d_y).sqrt();
            let scale = f0 / len;
            let moved = len > MIN_DISPLACEMENT;
            let u_x = if moved { d_x * scale } else { c * f0 };
            let u_y = if moved { d_y * scale } else { s * f0 };
            // Lateral force: forelimbs only, perpendicular to the body axis, toward the turn.
            let (pc, ps, lat) = (self.frame_c[k], self.frame_s[k], self.lateral[k]);
            let f_x = (pc * u_x - ps * u_y) + -s * lat;
            let f_y = (ps * u_x + pc * u_y) + c * lat;
            out.x[k] = f_x;
            out.y[k] = f_y;
            out.torque[k] = rel_x * f_y - rel_y * f_x;
        }
        out
    }
}
