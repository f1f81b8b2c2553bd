//! Bodies across mass scales, the paper's future work ("extending the model across mass scales",
//! Discussion): rules that turn a body mass into a full parameter set from the mouse of Table 1,
//! and the controls of that body equivalent to a mouse's (docs/SCALING.md).
//!
//! A rule gives each length a power of the mass ratio m / 25 g: the body length L (the trunk,
//! and with it the limb displacement D, which the paper defines as L/2), the limb (the COM
//! height H, the hip height) and the half width h. Friction follows one of two rules. Gravity stays 1000 cm/s^2. The controls scale with the
//! body (`params::Scaling`): propulsion and lateral force in body weights, the lateral shift in
//! half widths, the axial shift in limb displacements; bending is an angle.
//!
//! Under `similar` every length scales alike (m^(1/3)) and friction keeps the mouse's ratio of
//! friction time m / lambda to the pendulum time sqrt(H / g): then the equations are the
//! mouse's in the units L0 k, m, sqrt(L0 k / g), and a scaled body at the mouse's Froude number
//! walks exactly the mouse's gait (tests/scaling.rs).

use crate::model::params::{Body, Controls, Numerics, ParamError, Params};
use serde::Serialize;

/// Masses a rule covers (g): a shrew to a cat.
pub const MASS_RANGE: (f64, f64) = (10.0, 4000.0);

/// How friction follows the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Friction {
    /// The friction time m / lambda a fixed multiple of the limb's pendulum time sqrt(H / g):
    /// lambda = lambda0 (m / m0) sqrt(H0 / H). Dynamic similarity, when lengths are similar.
    PendulumTime,
    /// The mouse's lambda per unit weight: lambda = lambda0 m / m0.
    PerWeight,
}

/// A scaling rule: each length as a power of the mass ratio, and friction's rule.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Rule {
    pub name: &'static str,
    pub description: &'static str,
    /// Exponent of the body length L, and of D = L/2.
    pub trunk: f64,
    /// Exponent of the limb length: the COM height H.
    pub limb: f64,
    /// Exponent of the half width h.
    pub width: f64,
    pub friction: Friction,
}

const THIRD: f64 = 1.0 / 3.0;
/// Limb bones of 37 mammal species from shrews to elephant: lengths about m^0.35 (Alexander,
/// Jayes, Maloiy and Wathuta 1979, J. Zool. 189: 305-314).
const LIMB_ALLOMETRY: f64 = 0.35;
/// The trunk as a beam under its own weight, elastic similarity: lengths m^(1/4), diameters
/// m^(3/8) (McMahon 1973, Science 179: 1201-1204; 1975, J. Appl. Physiol. 39: 619-627).
const TRUNK_LENGTH_ALLOMETRY: f64 = 0.25;
const TRUNK_WIDTH_ALLOMETRY: f64 = 0.375;

/// The rules: geometric similarity, the allometric body, and the allometric body with one
/// departure from similarity at a time (to see which one moves a result).
pub const RULES: [Rule; 7] = [
    Rule { name: "similar", description: "geometric similarity: every length m^(1/3); friction for dynamic similarity", trunk: THIRD, limb: THIRD, width: THIRD, friction: Friction::PendulumTime },
    Rule {
        name: "allometric",
        description: "limbs m^0.35 (Alexander et al. 1979), trunk length m^0.25 and width m^0.375 (elastic similarity, McMahon 1975); friction for the limb's pendulum time",
        trunk: TRUNK_LENGTH_ALLOMETRY,
        limb: LIMB_ALLOMETRY,
        width: TRUNK_WIDTH_ALLOMETRY,
        friction: Friction::PendulumTime,
    },
    Rule { name: "allometric-per-weight", description: "the allometric body with the mouse's friction per unit weight", trunk: TRUNK_LENGTH_ALLOMETRY, limb: LIMB_ALLOMETRY, width: TRUNK_WIDTH_ALLOMETRY, friction: Friction::PerWeight },
    Rule { name: "limbs", description: "similar but for the limbs (m^0.35)", trunk: THIRD, limb: LIMB_ALLOMETRY, width: THIRD, friction: Friction::PendulumTime },
    Rule { name: "trunk", description: "similar but for the trunk's length (m^0.25)", trunk: TRUNK_LENGTH_ALLOMETRY, limb: THIRD, width: THIRD, friction: Friction::PendulumTime },
    Rule { name: "width", description: "similar but for the width (m^0.375)", trunk: THIRD, limb: THIRD, width: TRUNK_WIDTH_ALLOMETRY, friction: Friction::PendulumTime },
    Rule { name: "per-weight", description: "similar but with the mouse's friction per unit weight", trunk: THIRD, limb: THIRD, width: THIRD, friction: Friction::PerWeight },
];

/// Bodies a class can compare on the page's figure screen, under `PAGE_RULE`: (id, name, mass g).
pub const BODIES: [(&str, &str, f64); 5] = [
    ("shrew", "Shrew-sized, 10 g", 10.0),
    ("mouse", "Mouse, 25 g (Table 1)", 25.0),
    ("rat", "Rat-sized, 300 g", 300.0),
    ("guinea-pig", "Guinea-pig-sized, 1 kg", 1000.0),
    ("cat", "Cat-sized, 4 kg", 4000.0),
];
/// The rule the page's bodies follow.
pub const PAGE_RULE: &str = "allometric";

/// The rule with this name.
pub fn rule(name: &str) -> Result<&'static Rule, ParamError> {
    RULES.iter().find(|r| r.name == name).ok_or_else(|| {
        let names: Vec<&str> = RULES.iter().map(|r| r.name).collect();
        ParamError::text("rule", name, format!("one of {}", names.join(", ")))
    })
}

/// A check of a mass against `MASS_RANGE`.
pub fn check_mass(mass: f64) -> Result<(), ParamError> {
    let (lo, hi) = MASS_RANGE;
    if mass.is_finite() && (lo..=hi).contains(&mass) {
        Ok(())
    } else {
        Err(ParamError::new("mass", mass, format!("[{lo}, {hi}] g")))
    }
}

impl Rule {
    /// The body of this mass (g). For 25 g, Table 1's body exactly.
    pub fn body(&self, mass: f64) -> Result<Body, ParamError> {
        check_mass(mass)?;
        let t = Body::default();
        let r = mass / t.mass;
        // powf(1.0) of r is r, and 1.0 for r = 1 exactly: 25 g gives Table 1's numbers.
        let (trunk, limb, width) = (r.powf(self.trunk), r.powf(self.limb), r.powf(self.width));
        let height = t.height * limb;
        let friction = match self.friction {
            Friction::PendulumTime => t.friction * r * (t.height / height).sqrt(),
            Friction::PerWeight => t.friction * r,
        };
        Ok(Body {
            length: t.length * trunk,
            height,
            half_width: t.half_width * width,
            // The paper's D = L/2: the paw's excursion is tied to the frame, not the limb.
            max_displacement: t.max_displacement * trunk,
            mass,
            friction,
            gravity: t.gravity,
        })
    }

    /// The parameters of a body of this mass: its body, the readings of `base`, and the step
    /// scaled by the limb's time scale sqrt(H / g) (Table 1's step for 25 g).
    pub fn params(&self, mass: f64, base: &Params) -> Result<Params, ParamError> {
        let body = self.body(mass)?;
        let dt = base.numerics.dt * time_scale(&body) / time_scale(&Body::default());
        let p = Params {
            body,
            controls: scale_controls(&base.controls, &base.body, &body),
            numerics: Numerics { dt },
            ..*base
        };
        p.validate()?;
        Ok(p)
    }
}

/// The limb's pendulum time sqrt(H / g) (s).
pub fn time_scale(body: &Body) -> f64 {
    (body.height / body.gravity).sqrt()
}

/// The controls on `to` equivalent to `c` on `from`: propulsion and lateral force in body
/// weights, the lateral shift in half widths, the axial shift in limb displacements (each
/// control's `params::Scaling`), bending unchanged.
pub fn scale_controls(c: &Controls, from: &Body, to: &Body) -> Controls {
    let mut p = Params { controls: *c, ..Params::default() };
    for s in crate::model::params::TABLE.iter().filter(|s| s.group == crate::model::params::Group::Controls) {
        let k = s.factor(to) / s.factor(from);
        p.set(s.id, p.get(s.id) * k);
    }
    p.controls
}

/// The Froude number v^2 / (g H) of a speed v (cm/s) on `body`: speeds compared across sizes,
/// with the limb length as the length (Alexander and Jayes 1983).
pub fn froude(v: f64, body: &Body) -> f64 {
    v * v / (body.gravity * body.height)
}

/// The speed (cm/s) at Froude number `fr` on `body`.
pub fn speed_at_froude(fr: f64, body: &Body) -> f64 {
    (fr * body.gravity * body.height).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_rule_gives_table_one_for_25_grams_and_refuses_other_masses() {
        for r in &RULES {
            assert_eq!(r.body(25.0).unwrap(), Body::default(), "{}", r.name);
            let p = r.params(25.0, &Params::default()).unwrap();
            assert_eq!(p, Params::default(), "{}", r.name);
        }
        let similar = rule("similar").unwrap();
        for bad in [5.0, 9.99, 4000.5, f64::NAN, -25.0, f64::INFINITY] {
            let e = similar.body(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("invalid mass = {bad}: valid range is [10, 4000] g")), "{e}");
        }
        assert_eq!(
            rule("giant").unwrap_err().to_string(),
            "invalid rule = 'giant': valid range is one of similar, allometric, allometric-per-weight, limbs, trunk, width, per-weight"
        );
    }

    #[test]
    fn similar_scales_every_length_by_the_cube_root_and_friction_for_similarity() {
        let b = rule("similar").unwrap().body(200.0).unwrap();
        let k: f64 = 2.0; // (200 / 25)^(1/3)
        for (got, want) in [(b.length, 10.0 * k), (b.height, 3.0 * k), (b.half_width, k), (b.max_displacement, 5.0 * k), (b.friction, 100.0 * 8.0 / k.sqrt())] {
            assert!((got / want - 1.0).abs() < 1e-12, "{got} vs {want}");
        }
        let a = rule("allometric").unwrap().body(4000.0).unwrap();
        assert!((a.height / 3.0 - 160f64.powf(0.35)).abs() < 1e-9 && (a.length / 10.0 - 160f64.powf(0.25)).abs() < 1e-9);
        let w = rule("allometric-per-weight").unwrap().body(4000.0).unwrap();
        assert!((w.friction - 100.0 * 160.0).abs() < 1e-9);
    }

    #[test]
    fn controls_scale_with_the_body_like_their_ranges() {
        let mouse = Body::default();
        let cat = rule("similar").unwrap().body(3200.0).unwrap(); // k = 5.04..., weight x 128
        let c = Controls { propulsion: 330.0, bending: 0.4, lateral_force: 100.0, lateral_shift: 0.3, axial_shift: 1.0 };
        let s = scale_controls(&c, &mouse, &cat);
        let k = 128f64.powf(THIRD);
        assert!((s.propulsion - 330.0 * 128.0).abs() < 1e-9 && (s.lateral_force - 100.0 * 128.0).abs() < 1e-9);
        assert!((s.lateral_shift - 0.3 * k).abs() < 1e-12 && (s.axial_shift - 1.0 * k).abs() < 1e-12 && s.bending == 0.4);
        s.validate_against(&cat).unwrap();
        assert!(c.validate_against(&cat).is_err(), "the mouse's 330 dyn is below a cat's propulsion range");
        assert_eq!(scale_controls(&s, &cat, &mouse).propulsion, 330.0);
    }
}
