//! Body-frame geometry: the limbs' nominal targets, body bending, and the axial and lateral
//! shifts of touchdown. Body frame: x forward from the COM, y to the left.

use crate::model::params::bending_frame::{BODY, SEGMENT};
use crate::model::params::{BendingCom, Body, Controls, DisplacementReference, Variant};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// The four limbs, numbered 1-4 in the paper's Methods.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Limb {
    LF = 0,
    RF = 1,
    LH = 2,
    RH = 3,
}

impl Limb {
    pub const ALL: [Limb; 4] = [Limb::LF, Limb::RF, Limb::LH, Limb::RH];

    pub fn index(self) -> usize {
        self as usize
    }
    pub fn is_fore(self) -> bool {
        matches!(self, Limb::LF | Limb::RF)
    }
    pub fn is_left(self) -> bool {
        matches!(self, Limb::LF | Limb::LH)
    }
    pub fn name(self) -> &'static str {
        ["LF", "RF", "LH", "RH"][self.index()]
    }
    /// The same limb on the other side.
    pub fn mirror(self) -> Limb {
        [Limb::RF, Limb::LF, Limb::RH, Limb::LH][self.index()]
    }
}

/// The unit vector at `angle` (rad) from the x axis, from libm's sincos: the same bits on every
/// target (glam's `DVec2::from_angle` would use the platform's sin and cos).
#[inline]
pub fn unit(angle: f64) -> DVec2 {
    Rot::new(angle).0
}

/// A planar rotation stored as (cos, sin).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rot(pub DVec2);

impl Rot {
    pub const IDENTITY: Rot = Rot(DVec2::new(1.0, 0.0));

    /// libm keeps the result identical on every target (native and wasm).
    #[inline]
    pub fn new(angle: f64) -> Rot {
        let (s, c) = libm::sincos(angle);
        Rot(DVec2::new(c, s))
    }
    /// The rotation by `angle`, given the rotation `base` by `base_angle` close to it: a
    /// Taylor series in the small difference replaces the full sincos (RK4 stages).
    #[inline]
    pub fn near(base: Rot, base_angle: f64, angle: f64) -> Rot {
        let d = angle - base_angle;
        if d.abs() > 0.05 {
            return Rot::new(angle);
        }
        // |d| <= 0.05: the next terms are below 1e-17 relative.
        let d2 = d * d;
        let s = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
        let c = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0 * (1.0 - d2 / 56.0)));
        base.compose(Rot(DVec2::new(c, s)))
    }
    #[inline]
    pub fn compose(self, other: Rot) -> Rot {
        Rot(self.apply(other.0))
    }
    #[inline]
    pub fn apply(self, v: DVec2) -> DVec2 {
        DVec2::new(self.0.x * v.x - self.0.y * v.y, self.0.y * v.x + self.0.x * v.y)
    }
    #[inline]
    pub fn inverse_apply(self, v: DVec2) -> DVec2 {
        DVec2::new(self.0.x * v.x + self.0.y * v.y, -self.0.y * v.x + self.0.x * v.y)
    }
}

/// Per-limb geometry for one set of controls, in the body frame (origin at the COM).
#[derive(Clone, Copy, Debug)]
pub struct LimbGeometry {
    /// Nominal target: where the paw waits in swing and what propulsion points toward.
    pub target: DVec2,
    /// Touchdown point: the target shifted back by a and sideways by -s, in the segment frame.
    pub touchdown: DVec2,
    /// The target shifted sideways by -s only: the hybrid reading's extension reference.
    pub lateral_touchdown: DVec2,
    /// Orientation of the limb's segment relative to the body axis (+delta/2 fore, -delta/2 hind).
    pub segment: Rot,
    /// Rotation applied to the propulsion direction: the segment's turn times the
    /// `bending_frame` share.
    pub push_frame: Rot,
    /// Extension limit D (cm): reduced by the axial shift for forelimbs.
    pub max_displacement: f64,
}

impl LimbGeometry {
    /// The point the extension limit is measured from, as fixed at a touchdown (Model
    /// description: "from its touchdown reference position"; MODEL-NOTES point 3). The nominal
    /// target is not fixed at touchdown: the limit then follows the target.
    pub fn extension_reference(&self, reading: DisplacementReference) -> DVec2 {
        match reading {
            DisplacementReference::Touchdown => self.touchdown,
            DisplacementReference::Hybrid => self.lateral_touchdown,
            DisplacementReference::NominalTarget => self.target,
        }
    }
}

/// The geometry of all four limbs.
#[derive(Clone, Copy, Debug)]
pub struct Geometry {
    pub limbs: [LimbGeometry; 4],
    /// Bend apex (the rod's middle) relative to the COM, body frame.
    pub apex: DVec2,
}

impl Geometry {
    pub fn new(body: &Body, controls: &Controls, variant: &Variant) -> Geometry {
        let half_bend = 0.5 * controls.bending;
        let fore = Rot::new(half_bend);
        let hind = Rot::new(-half_bend);
        // The bent rod's mass centre lies (L/4) sin(delta/2) to the inside of the apex.
        let apex = match variant.bending_com {
            BendingCom::MassCentre => DVec2::new(0.0, -0.25 * body.length * fore.0.y),
            BendingCom::Apex => DVec2::ZERO,
        };
        // Left-turn lateral shift moves every paw toward -y: left limbs inward, right outward.
        let shift = DVec2::new(-controls.axial_shift, -controls.lateral_shift);
        let limbs = Limb::ALL.map(|limb| {
            let side = if limb.is_left() { 1.0 } else { -1.0 };
            let (segment, x, d) =
                if limb.is_fore() { (fore, 0.5 * body.length, body.max_displacement - controls.axial_shift) } else { (hind, 0.0, body.max_displacement) };
            let local = DVec2::new(x, side * body.half_width);
            LimbGeometry {
                target: apex + segment.apply(local),
                touchdown: apex + segment.apply(local + shift),
                lateral_touchdown: apex + segment.apply(local + DVec2::new(0.0, shift.y)),
                segment,
                push_frame: match variant.bending_frame {
                    BODY => Rot::IDENTITY,
                    SEGMENT => segment,
                    share => Rot::new(share * if limb.is_fore() { half_bend } else { -half_bend }),
                },
                max_displacement: d,
            }
        });
        Geometry { limbs, apex }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::Params;

    fn close(a: DVec2, b: DVec2) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotation_near_a_base_matches_sincos() {
        for base in [0.0, 1.0, -2.5, 40.0] {
            for d in [0.0, 1e-6, -0.01, 0.049, 0.3] {
                let r = Rot::near(Rot::new(base), base, base + d);
                assert!((r.0 - Rot::new(base + d).0).length() < 4e-16, "{base} {d}");
            }
        }
    }

    #[test]
    fn nominal_targets_are_the_frame_corners() {
        let p = Params::default();
        let g = Geometry::new(&p.body, &p.controls, &p.variant);
        let want = [(5.0, 1.0), (5.0, -1.0), (0.0, 1.0), (0.0, -1.0)];
        for (l, (x, y)) in g.limbs.iter().zip(want) {
            assert!(close(l.target, DVec2::new(x, y)));
            assert!(close(l.touchdown, l.target));
            assert_eq!(l.max_displacement, 5.0);
        }
    }

    #[test]
    fn shifts_move_touchdown_not_target() {
        let mut p = Params::default();
        p.controls.axial_shift = 1.0;
        p.controls.lateral_shift = 0.3;
        let g = Geometry::new(&p.body, &p.controls, &p.variant);
        // Left turn: inner (left) limbs at h - s, outer (right) at h + s, all a further back.
        assert!(close(g.limbs[Limb::LF.index()].touchdown, DVec2::new(4.0, 0.7)));
        assert!(close(g.limbs[Limb::RF.index()].touchdown, DVec2::new(4.0, -1.3)));
        assert!(close(g.limbs[Limb::LH.index()].touchdown, DVec2::new(-1.0, 0.7)));
        assert!(close(g.limbs[Limb::RH.index()].touchdown, DVec2::new(-1.0, -1.3)));
        assert_eq!(g.limbs[Limb::LF.index()].max_displacement, 4.0);
        assert_eq!(g.limbs[Limb::LH.index()].max_displacement, 5.0);
    }

    #[test]
    fn bending_turns_front_left_and_shifts_com_inward() {
        let mut p = Params::default();
        p.controls.bending = 1.0;
        let g = Geometry::new(&p.body, &p.controls, &p.variant);
        let lf = g.limbs[Limb::LF.index()].target;
        let rf = g.limbs[Limb::RF.index()].target;
        // Shoulder midpoint swings left; the COM lies inside the bend, left of the apex.
        assert!((lf + rf).y > 0.0);
        assert!(g.apex.y < 0.0);
        // Shoulder and hip axes are no longer parallel: they differ by delta.
        let shoulder = lf - rf;
        let hip = g.limbs[Limb::LH.index()].target - g.limbs[Limb::RH.index()].target;
        let angle = libm::atan2(shoulder.perp_dot(hip), shoulder.dot(hip));
        assert!((angle + 1.0).abs() < 1e-12, "{angle}");
    }
}
