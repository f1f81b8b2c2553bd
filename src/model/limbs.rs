//! The rhythm generators: each limb is a two-state machine (stance, swing) switched by load,
//! extension and loss-of-balance feedback (Methods: Stance-to-swing and Swing-to-stance).

use crate::model::geometry::Limb;
use glam::DVec2;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    Stance,
    Swing,
}

/// Why a limb changed state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Transition {
    /// Swing to stance on loss of balance (dG_tot/dt < 0, or fewer than two limbs down).
    Touchdown,
    /// Stance to swing because the limb's load fell to zero (G_i <= 0).
    LiftoffUnloaded,
    /// Stance to swing because the paw passed the extension limit (|dr_i| > D).
    LiftoffExtended,
}

/// One entry of the footfall record.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LimbEvent {
    pub limb: Limb,
    pub kind: Transition,
    /// Time (s).
    pub t: f64,
    /// Paw position on the ground (cm, world frame).
    pub paw: DVec2,
    /// COM position (cm, world frame).
    pub com: DVec2,
    /// Distance the COM has travelled since the start (cm).
    pub path: f64,
}

/// One limb's rhythm-generator state.
#[derive(Clone, Copy, Debug)]
pub struct LimbState {
    pub phase: Phase,
    /// Paw position on the ground while in stance (cm, world frame).
    pub paw: DVec2,
    /// Where the extension limit is measured from, fixed at touchdown in body coordinates
    /// (`LimbGeometry::extension_reference`).
    pub reference: DVec2,
    /// Time of the last transition (s): for a swinging limb, when it lifted off.
    pub since: f64,
}

/// The swinging limb that lands on loss of balance: the one swinging longest. Limbs that
/// lifted off at this very instant (`since >= now`) cannot land again at once; ties go to the
/// lower limb number.
pub fn longest_swinging(limbs: &[LimbState; 4], now: f64) -> Option<Limb> {
    Limb::ALL
        .into_iter()
        .filter(|l| {
            let s = &limbs[l.index()];
            s.phase == Phase::Swing && s.since < now
        })
        .min_by(|a, b| limbs[a.index()].since.total_cmp(&limbs[b.index()].since))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limb(phase: Phase, since: f64) -> LimbState {
        LimbState { phase, paw: DVec2::ZERO, reference: DVec2::ZERO, since }
    }

    #[test]
    fn the_limb_swinging_longest_lands_first() {
        let limbs = [limb(Phase::Swing, 0.4), limb(Phase::Stance, 0.0), limb(Phase::Swing, 0.2), limb(Phase::Stance, 0.1)];
        assert_eq!(longest_swinging(&limbs, 1.0), Some(Limb::LH));
        // A limb that lifted at this instant is not eligible.
        let limbs = [limb(Phase::Swing, 1.0), limb(Phase::Stance, 0.0), limb(Phase::Stance, 0.0), limb(Phase::Stance, 0.1)];
        assert_eq!(longest_swinging(&limbs, 1.0), None);
    }
}
