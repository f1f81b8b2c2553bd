//! Ways of turning the pilot can use: one strategy or two in fixed proportions, each at the
//! axial shift the paper uses with it.

use crate::model::params::Controls;
use crate::model::strategy::Strategy;
use serde::Serialize;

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
    Configuration {
        id: "lateral-force",
        name: "Lateral force",
        axial_shift: 1.0,
        parts: &[(Strategy::LateralForce, 1.0)],
    },
    Configuration {
        id: "lateral-shift",
        name: "Lateral shift",
        axial_shift: 0.4,
        parts: &[(Strategy::LateralShift, 1.0)],
    },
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
}
