//! The regimes the paper discusses, as named controls: the page's presets, each with the regime it
//! claims to be in (checked by tests/presets.rs, natively and under wasm).

use crate::model::params::Controls;
use serde::Serialize;

/// What a preset must show when run through the protocol.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// Straight walking: stable, |curvature| below `STRAIGHT_CURVATURE`.
    Straight,
    /// A steady left turn of at least `MIN_TURN_CURVATURE`, at a speed in [low, high) cm/s: the
    /// band where the paper finds the preset's strategy best.
    Turn { low: f64, high: f64 },
}

/// Largest |curvature| (1/cm) of straight walking.
pub const STRAIGHT_CURVATURE: f64 = 1e-4;
/// Smallest curvature (1/cm) a turning preset must reach: a radius of 20 cm or less.
pub const MIN_TURN_CURVATURE: f64 = 0.05;

/// A named set of controls for the page.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Preset {
    pub id: &'static str,
    pub name: &'static str,
    pub description: &'static str,
    pub controls: Controls,
    pub regime: Regime,
}

const fn c(propulsion: f64, bending: f64, lateral_force: f64, lateral_shift: f64, axial_shift: f64) -> Controls {
    Controls { propulsion, bending, lateral_force, lateral_shift, axial_shift }
}

/// The paper's speed bands (cm/s): bending best below 5, lateral force at 5-15, lateral shift at
/// 15-40.
const SLOW: Regime = Regime::Turn { low: 0.0, high: 5.0 };
const MEDIUM: Regime = Regime::Turn { low: 5.0, high: 15.0 };
const FAST: Regime = Regime::Turn { low: 15.0, high: 40.0 };

#[rustfmt::skip]
pub const PRESETS: [Preset; 5] = [
    Preset { id: "straight", name: "Straight walking", regime: Regime::Straight, controls: c(330.0, 0.0, 0.0, 0.0, 1.0),
        description: "About 10 cm/s with a 1 cm axial shift: a symmetric lateral-sequence walk (LH, LF, RH, RF), three paws down most of the time." },
    Preset { id: "bending-slow", name: "Bending at low speed", regime: SLOW, controls: c(100.0, 0.8, 0.0, 0.0, 1.0),
        description: "About 2.9 cm/s: bending the body 0.8 rad turns sharply (radius about 11 cm); the paper's best strategy below 5 cm/s." },
    Preset { id: "lateral-force-medium", name: "Lateral force at medium speed", regime: MEDIUM, controls: c(330.0, 0.0, 200.0, 0.0, 1.0),
        description: "About 9 cm/s: 200 dyn pushed sideways by each forelimb in stance; the paper's best strategy at 5-15 cm/s." },
    Preset { id: "lateral-shift-fast", name: "Lateral shift at high speed", regime: FAST, controls: c(850.0, 0.0, 0.0, 0.44, 0.4),
        description: "About 22 cm/s: every paw lands 0.44 cm to the right, so propulsion pushes left (radius about 11 cm); the paper's best strategy at 15-40 cm/s, with 0.4 cm axial shift." },
    Preset { id: "bending-lateral-force", name: "Bending plus lateral force", regime: SLOW, controls: c(100.0, 0.8, 20.0, 0.0, 1.0),
        description: "About 2.8 cm/s: 0.8 rad of bending with 20 dyn of lateral force turns sharper than either alone (radius about 6.8 cm against 11 cm for the bend alone); no bend alone at this leg force gets as sharp." },
];

/// The preset with this id.
pub fn preset(id: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.id == id)
}
