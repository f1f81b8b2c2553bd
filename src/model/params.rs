//! The one table of parameters: meaning, unit, default and valid range of every number the
//! model reads. The CLI, validation and (later) the browser sliders all read [`TABLE`].
//!
//! Units are the paper's CGS: cm, g, s, dyn (= g cm/s^2), rad.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Body and environment, Table 1 of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Body {
    /// Body length L (cm). Default 10.
    pub length: f64,
    /// COM height H (cm). Default 3.
    pub height: f64,
    /// Half width h: lateral distance of shoulders and hips from the body axis (cm). Default 1.
    pub half_width: f64,
    /// Maximal limb displacement D (cm). Default 5.
    pub max_displacement: f64,
    /// Mass m (g). Default 25.
    pub mass: f64,
    /// Viscous friction coefficient lambda (g/s). Default 100.
    pub friction: f64,
    /// Gravitational acceleration g (cm/s^2). Default 1000.
    pub gravity: f64,
}

/// The user's controls: propulsion, the three turning asymmetries and the stride control.
/// Positive bending, lateral force and lateral shift turn left.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Controls {
    /// Propulsion force F0 of each stance limb (dyn). Default 330.
    pub propulsion: f64,
    /// Body bending delta: angle between front and rear segments (rad). Default 0.
    pub bending: f64,
    /// Lateral force on each stance forelimb, perpendicular to the body axis (dyn). Default 0.
    pub lateral_force: f64,
    /// Lateral shift s of touchdown: inner limbs to h-s, outer to h+s (cm). Default 0.
    pub lateral_shift: f64,
    /// Axial (posterior) shift a of touchdown; forelimb D is reduced by a (cm). Default 0.
    pub axial_shift: f64,
}

/// Where the extension limit |dr| > D is measured from (MODEL-NOTES point 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DisplacementReference {
    /// From the actual (shifted) touchdown point, fixed in body coordinates at touchdown.
    Touchdown,
    /// From the limb's nominal (unshifted) target.
    NominalTarget,
    /// The axial part from the nominal target, the lateral part from the touchdown point: the
    /// reference is the target moved by the lateral shift only (fixed at touchdown).
    Hybrid,
}

/// In which frame a limb's propulsion acts when the body is bent: the share of its segment's
/// turn (delta/2) by which the paw-to-target direction is turned (docs/MODEL.md choice 4).
pub mod bending_frame {
    use serde::{de, Deserializer};
    use std::fmt;

    /// Each limb pushes in its own segment's frame: turned by +delta/2 (forelimbs) or -delta/2
    /// (hindlimbs).
    pub const SEGMENT: f64 = 1.0;
    /// All limbs push in the single body frame.
    pub const BODY: f64 = 0.0;
    /// The default: the body's frame, the share that meets the most of the paper's statements
    /// (docs/MODEL.md, the scorecard); the bent targets alone give the push its "slight lateral
    /// components".
    pub const DEFAULT: f64 = BODY;
    /// The valid range, as error messages give it.
    pub const RANGE: &str = "a share from 0 (body) to 1 (segment), or one of segment, body";

    /// A share as named or written: `segment`, `body` or a number in [0, 1] (or its text).
    pub fn parse(text: &str) -> Option<f64> {
        match text.trim() {
            "segment" => Some(SEGMENT),
            "body" => Some(BODY),
            t => t.parse::<f64>().ok().filter(|v| (0.0..=1.0).contains(v)),
        }
    }

    /// Serde: a number in [0, 1], or `segment`, `body` or a number as text.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        struct Share;
        impl de::Visitor<'_> for Share {
            type Value = f64;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(RANGE)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<f64, E> {
                if (0.0..=1.0).contains(&v) {
                    Ok(v)
                } else {
                    Err(E::invalid_value(de::Unexpected::Float(v), &self))
                }
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<f64, E> {
                self.visit_f64(v as f64)
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<f64, E> {
                self.visit_f64(v as f64)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<f64, E> {
                parse(v).ok_or_else(|| E::invalid_value(de::Unexpected::Str(v), &self))
            }
        }
        d.deserialize_any(Share)
    }
}

/// Where the COM sits on the bent body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BendingCom {
    /// At the mass centre of the bent rod: (L/4) sin(delta/2) toward the inside of the bend.
    MassCentre,
    /// At the bend apex (the middle of the rod), as in the unbent body.
    Apex,
}

/// Readings of the paper's ambiguous points; docs/MODEL.md says why the defaults were chosen.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Variant {
    /// Reference of the extension limit. Default hybrid.
    pub displacement_reference: DisplacementReference,
    /// Share of its segment's turn (delta/2) by which a limb's propulsion is turned under
    /// bending: 1 the segment's frame, 0 the body's (`bending_frame`). Default 0.
    #[serde(deserialize_with = "bending_frame::deserialize")]
    pub bending_frame: f64,
    /// COM position under bending. Default mass centre.
    pub bending_com: BendingCom,
}

/// Integration settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Numerics {
    /// RK4 step (s). Events are located inside the step. Default 0.002.
    pub dt: f64,
}

/// Everything a simulation reads.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    pub body: Body,
    pub controls: Controls,
    pub variant: Variant,
    pub numerics: Numerics,
}

impl Default for Body {
    fn default() -> Self {
        Body {
            length: spec(ParamId::Length).default,
            height: spec(ParamId::Height).default,
            half_width: spec(ParamId::HalfWidth).default,
            max_displacement: spec(ParamId::MaxDisplacement).default,
            mass: spec(ParamId::Mass).default,
            friction: spec(ParamId::Friction).default,
            gravity: spec(ParamId::Gravity).default,
        }
    }
}

impl Default for Controls {
    fn default() -> Self {
        Controls {
            propulsion: spec(ParamId::Propulsion).default,
            bending: spec(ParamId::Bending).default,
            lateral_force: spec(ParamId::LateralForce).default,
            lateral_shift: spec(ParamId::LateralShift).default,
            axial_shift: spec(ParamId::AxialShift).default,
        }
    }
}

impl Default for Variant {
    fn default() -> Self {
        Variant {
            displacement_reference: DisplacementReference::Hybrid,
            bending_frame: bending_frame::DEFAULT,
            bending_com: BendingCom::MassCentre,
        }
    }
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics { dt: spec(ParamId::Dt).default }
    }
}

/// Identifies one numeric parameter of [`Params`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ParamId {
    Propulsion,
    Bending,
    LateralForce,
    LateralShift,
    AxialShift,
    Length,
    Height,
    HalfWidth,
    MaxDisplacement,
    Mass,
    Friction,
    Gravity,
    Dt,
}

/// Which part of [`Params`] a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    Controls,
    Body,
    Numerics,
}

/// How a control's valid range follows the body: the table's range is that of Table 1's body
/// (the page's sliders), and a larger or smaller body scales it, so that a propulsion of so
/// many body weights or a shift of so many half widths is valid at any size.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Scaling {
    /// The same range for every body.
    Fixed,
    /// With the body's weight m g.
    Weight,
    /// With the half width h.
    HalfWidth,
    /// With the maximal limb displacement D.
    MaxDisplacement,
}

/// One row of the parameter table.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ParamSpec {
    pub id: ParamId,
    /// Name used by the CLI flag (`--lateral-force`), the URL query and the JSON output.
    pub name: &'static str,
    /// The paper's symbol.
    pub symbol: &'static str,
    pub unit: &'static str,
    pub default: f64,
    /// Inclusive lower bound, unless `min_exclusive`.
    pub min: f64,
    /// Inclusive upper bound, unless `max_exclusive`.
    pub max: f64,
    pub min_exclusive: bool,
    pub max_exclusive: bool,
    /// A suggested slider step.
    pub step: f64,
    pub group: Group,
    /// How the range scales with the body (`Fixed` for the body's own parameters).
    pub scaling: Scaling,
    pub doc: &'static str,
}

#[allow(clippy::too_many_arguments)]
const fn row(
    id: ParamId,
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    default: f64,
    (min, max): (f64, f64),
    step: f64,
    group: Group,
    doc: &'static str,
) -> ParamSpec {
    ParamSpec {
        id,
        name,
        symbol,
        unit,
        default,
        min,
        max,
        min_exclusive: false,
        max_exclusive: false,
        step,
        group,
        scaling: Scaling::Fixed,
        doc,
    }
}

const fn scaled(mut s: ParamSpec, scaling: Scaling) -> ParamSpec {
    s.scaling = scaling;
    s
}

const fn open(mut s: ParamSpec, min_exclusive: bool, max_exclusive: bool) -> ParamSpec {
    s.min_exclusive = min_exclusive;
    s.max_exclusive = max_exclusive;
    s
}

use Group::{Body as B, Controls as C, Numerics as N};

/// The parameter table. Controls first, in the order the paper introduces them.
#[rustfmt::skip]
pub const TABLE: &[ParamSpec] = &[
    scaled(row(ParamId::Propulsion, "propulsion", "F0", "dyn", 330.0, (10.0, 2000.0), 10.0, C,
        "propulsion force of each limb in stance; sets the speed (about 0.03 cm/s per dyn)"), Scaling::Weight),
    row(ParamId::Bending, "bending", "delta", "rad", 0.0, (-2.0, 2.0), 0.05, C,
        "body bending: front segment turned by +delta/2, rear by -delta/2; positive turns left"),
    scaled(row(ParamId::LateralForce, "lateral-force", "F_lat", "dyn", 0.0, (-500.0, 500.0), 10.0, C,
        "lateral force on each stance forelimb, perpendicular to the body axis; positive pushes left"), Scaling::Weight),
    scaled(open(row(ParamId::LateralShift, "lateral-shift", "s", "cm", 0.0, (-1.0, 1.0), 0.02, C,
        "lateral shift of touchdown: left limbs to h-s, right to h+s; positive turns left; |s| < h"),
        true, true), Scaling::HalfWidth),
    scaled(row(ParamId::AxialShift, "axial-shift", "a", "cm", 0.0, (0.0, 2.0), 0.05, C,
        "posterior shift of every touchdown (stride control); forelimb D is reduced by a"), Scaling::MaxDisplacement),
    // The body's ranges span shrews to cats, for the scaling study (docs/SCALING.md).
    row(ParamId::Length, "length", "L", "cm", 10.0, (2.0, 100.0), 0.5, B, "body length"),
    row(ParamId::Height, "height", "H", "cm", 3.0, (0.5, 30.0), 0.1, B, "COM height"),
    row(ParamId::HalfWidth, "half-width", "h", "cm", 1.0, (0.1, 15.0), 0.1, B,
        "lateral distance of shoulders and hips from the body axis"),
    row(ParamId::MaxDisplacement, "max-displacement", "D", "cm", 5.0, (1.0, 50.0), 0.1, B,
        "maximal limb displacement in stance"),
    row(ParamId::Mass, "mass", "m", "g", 25.0, (5.0, 5000.0), 1.0, B, "body mass"),
    row(ParamId::Friction, "friction", "lambda", "g/s", 100.0, (1.0, 100000.0), 5.0, B,
        "viscous friction coefficient (translation; rotation uses lambda I / m)"),
    row(ParamId::Gravity, "gravity", "g", "cm/s^2", 1000.0, (100.0, 3000.0), 10.0, B,
        "gravitational acceleration"),
    row(ParamId::Dt, "dt", "dt", "s", 0.002, (1e-5, 0.01), 1e-4, N,
        "integration step (RK4; events located inside the step)"),
];

/// The table row of a parameter.
pub fn spec(id: ParamId) -> &'static ParamSpec {
    // The table lists every ParamId exactly once (checked by a unit test).
    TABLE.iter().find(|s| s.id == id).unwrap_or(&TABLE[0])
}

/// The table row with this name (CLI and URL spelling, `-` or `_` accepted).
pub fn spec_by_name(name: &str) -> Option<&'static ParamSpec> {
    TABLE.iter().find(|s| s.name == name || s.name.replace('-', "_") == name)
}

impl ParamSpec {
    /// The factor this row's range is scaled by for `body`: exactly 1 for Table 1's body.
    pub fn factor(&self, body: &Body) -> f64 {
        let t = Body::default();
        match self.scaling {
            Scaling::Fixed => 1.0,
            Scaling::Weight => (body.mass * body.gravity) / (t.mass * t.gravity),
            Scaling::HalfWidth => body.half_width / t.half_width,
            Scaling::MaxDisplacement => body.max_displacement / t.max_displacement,
        }
    }

    /// The valid range for `body` (the table's for Table 1's body).
    pub fn range_for(&self, body: &Body) -> (f64, f64) {
        let k = self.factor(body);
        (self.min * k, self.max * k)
    }

    /// The valid range as text, e.g. `[10, 2000] dyn` or `(-1, 1) cm`: Table 1's body's.
    pub fn range_text(&self) -> String {
        self.range_text_for(&Body::default())
    }

    /// The valid range for `body` as text; a scaled one says so.
    pub fn range_text_for(&self, body: &Body) -> String {
        let (min, max) = self.range_for(body);
        let k = self.factor(body);
        let scaled = match self.scaling {
            _ if k == 1.0 => "",
            Scaling::Fixed => "",
            Scaling::Weight => " (for this body's weight)",
            Scaling::HalfWidth => " (for this body's half width)",
            Scaling::MaxDisplacement => " (for this body's maximal limb displacement D)",
        };
        // A scaled bound is shown to 4 significant digits, rounded toward the inside of the
        // range: every value the text calls valid is (7.113 for 0.4 D = 7.11311... cm).
        let (min, max) = if k == 1.0 { (min, max) } else { (inward(min, true), inward(max, false)) };
        format!(
            "{}{}, {}{} {}{scaled}",
            if self.min_exclusive { '(' } else { '[' },
            fmt_num(min),
            fmt_num(max),
            if self.max_exclusive { ')' } else { ']' },
            self.unit
        )
    }

    /// Check a value against this row's range for Table 1's body.
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        self.check_for(value, &Body::default())
    }

    /// Check a value against this row's range for `body`.
    pub fn check_for(&self, value: f64, body: &Body) -> Result<(), ParamError> {
        let (min, max) = self.range_for(body);
        let low_ok = if self.min_exclusive { value > min } else { value >= min };
        let high_ok = if self.max_exclusive { value < max } else { value <= max };
        if value.is_finite() && low_ok && high_ok {
            Ok(())
        } else {
            Err(ParamError::new(self.name, value, self.range_text_for(body)))
        }
    }
}

/// `x` to 4 significant digits, rounded up (`up`) or down.
fn inward(x: f64, up: bool) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let p = 10f64.powi(3 - x.abs().log10().floor() as i32);
    let y = if up { (x * p).ceil() } else { (x * p).floor() };
    y / p
}

fn fmt_num(x: f64) -> String {
    if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A value outside its valid range, or not of a valid form. Its message is the one error style
/// of every front door: `invalid NAME = VALUE: valid range is RANGE`, with the value as given
/// (a number as parsed, text in quotes as typed).
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: String,
    /// The value as given: a number, or text in single quotes.
    pub value: String,
    pub range: String,
}

impl ParamError {
    /// A number out of range.
    pub fn new(name: &str, value: f64, range: String) -> Self {
        ParamError { name: name.to_string(), value: format!("{value}"), range }
    }
    /// Text that is not a valid value (a name, a list, a malformed number), quoted as typed.
    pub fn text(name: &str, text: &str, range: String) -> Self {
        ParamError { name: name.to_string(), value: format!("'{text}'"), range }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid {} = {}: valid range is {}", self.name, self.value, self.range)
    }
}

impl std::error::Error for ParamError {}

impl Params {
    /// Read one numeric parameter.
    pub fn get(&self, id: ParamId) -> f64 {
        let (b, c, n) = (&self.body, &self.controls, &self.numerics);
        match id {
            ParamId::Propulsion => c.propulsion,
            ParamId::Bending => c.bending,
            ParamId::LateralForce => c.lateral_force,
            ParamId::LateralShift => c.lateral_shift,
            ParamId::AxialShift => c.axial_shift,
            ParamId::Length => b.length,
            ParamId::Height => b.height,
            ParamId::HalfWidth => b.half_width,
            ParamId::MaxDisplacement => b.max_displacement,
            ParamId::Mass => b.mass,
            ParamId::Friction => b.friction,
            ParamId::Gravity => b.gravity,
            ParamId::Dt => n.dt,
        }
    }

    /// Write one numeric parameter (unchecked: call [`Params::validate`] after).
    pub fn set(&mut self, id: ParamId, value: f64) {
        let (b, c, n) = (&mut self.body, &mut self.controls, &mut self.numerics);
        let slot = match id {
            ParamId::Propulsion => &mut c.propulsion,
            ParamId::Bending => &mut c.bending,
            ParamId::LateralForce => &mut c.lateral_force,
            ParamId::LateralShift => &mut c.lateral_shift,
            ParamId::AxialShift => &mut c.axial_shift,
            ParamId::Length => &mut b.length,
            ParamId::Height => &mut b.height,
            ParamId::HalfWidth => &mut b.half_width,
            ParamId::MaxDisplacement => &mut b.max_displacement,
            ParamId::Mass => &mut b.mass,
            ParamId::Friction => &mut b.friction,
            ParamId::Gravity => &mut b.gravity,
            ParamId::Dt => &mut n.dt,
        };
        *slot = value;
    }

    /// Check every value against the table, then the limits that depend on other parameters.
    pub fn validate(&self) -> Result<(), ParamError> {
        for s in TABLE.iter().filter(|s| s.group != Group::Controls) {
            s.check(self.get(s.id))?;
        }
        let share = self.variant.bending_frame;
        if !(0.0..=1.0).contains(&share) {
            return Err(ParamError::new("bending-frame", share, bending_frame::RANGE.into()));
        }
        self.controls.validate_against(&self.body)
    }
}

impl Controls {
    /// Check the controls against the table, with the ranges scaled to the body they will drive
    /// (`Scaling`). The lateral shift's range, |s| < h, keeps an inner limb from crossing the
    /// midline; the axial shift's, a <= 0.4 D, keeps the forelimb's stance excursion D - a
    /// positive.
    pub fn validate_against(&self, body: &Body) -> Result<(), ParamError> {
        let p = Params { controls: *self, ..Params::default() };
        for s in TABLE.iter().filter(|s| s.group == Group::Controls) {
            s.check_for(p.get(s.id), body)?;
        }
        Ok(())
    }

    /// The same controls with the three turning asymmetries scaled by `gain` (the ramp).
    pub fn with_asymmetry_gain(&self, gain: f64) -> Controls {
        Controls {
            bending: self.bending * gain,
            lateral_force: self.lateral_force * gain,
            lateral_shift: self.lateral_shift * gain,
            ..*self
        }
    }

    /// No turning asymmetry: straight walking.
    pub fn is_straight(&self) -> bool {
        self.bending == 0.0 && self.lateral_force == 0.0 && self.lateral_shift == 0.0
    }

    /// Direction of the commanded turn: the sign (+1 left, -1 right) of the first non-zero
    /// of bending, lateral force and lateral shift; +1 when all are zero.
    pub fn turn_sign(&self) -> f64 {
        [self.bending, self.lateral_force, self.lateral_shift].into_iter().find(|v| *v != 0.0).map_or(1.0, |v| v.signum())
    }

    /// The mirror image: every turning asymmetry with its sign flipped.
    pub fn mirrored(&self) -> Controls {
        Controls {
            bending: -self.bending,
            lateral_force: -self.lateral_force,
            lateral_shift: -self.lateral_shift,
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[rustfmt::skip]
    fn table_lists_every_id_once_and_defaults_are_valid() {
        let ids = [
            ParamId::Propulsion, ParamId::Bending, ParamId::LateralForce, ParamId::LateralShift,
            ParamId::AxialShift, ParamId::Length, ParamId::Height, ParamId::HalfWidth,
            ParamId::MaxDisplacement, ParamId::Mass, ParamId::Friction, ParamId::Gravity,
            ParamId::Dt,
        ];
        assert_eq!(TABLE.len(), ids.len());
        for id in ids {
            assert_eq!(TABLE.iter().filter(|s| s.id == id).count(), 1, "{id:?}");
        }
        Params::default().validate().unwrap();
    }

    #[test]
    fn table_one_defaults() {
        let b = Body::default();
        assert_eq!((b.length, b.height, b.half_width, b.max_displacement, b.mass, b.friction, b.gravity), (10.0, 3.0, 1.0, 5.0, 25.0, 100.0, 1000.0));
    }

    #[test]
    fn errors_name_parameter_value_and_range() {
        let mut p = Params::default();
        p.controls.propulsion = -5.0;
        let e = p.validate().unwrap_err();
        assert_eq!(e.to_string(), "invalid propulsion = -5: valid range is [10, 2000] dyn");
        p.controls.propulsion = f64::NAN;
        assert!(p.validate().unwrap_err().to_string().contains("propulsion = NaN"));
        let mut p = Params::default();
        p.controls.lateral_shift = 1.0;
        assert!(p.validate().unwrap_err().to_string().starts_with("invalid lateral-shift = 1"));
        p.controls.lateral_shift = 0.6;
        p.body.half_width = 0.5;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("lateral-shift = 0.6") && e.contains("(-0.5, 0.5) cm"), "{e}");
    }

    #[test]
    fn control_ranges_scale_with_the_body() {
        // Ten times the weight: ten times the propulsion and lateral force; twice h, twice the
        // lateral shift; the same bending.
        let body = Body { mass: 250.0, half_width: 2.0, ..Body::default() };
        let c = Controls { propulsion: 5000.0, lateral_force: -4000.0, lateral_shift: 1.5, ..Controls::default() };
        c.validate_against(&body).unwrap();
        assert!(c.validate_against(&Body::default()).is_err());
        let e = Controls { propulsion: 30000.0, ..c }.validate_against(&body).unwrap_err().to_string();
        assert_eq!(e, "invalid propulsion = 30000: valid range is [100, 20000] dyn (for this body's weight)");
        let e = Controls { lateral_shift: 2.0, ..c }.validate_against(&body).unwrap_err().to_string();
        assert_eq!(e, "invalid lateral-shift = 2: valid range is (-2, 2) cm (for this body's half width)");
        let e =
            Controls { axial_shift: 0.81, ..Controls::default() }.validate_against(&Body { max_displacement: 2.0, ..Body::default() }).unwrap_err().to_string();
        assert_eq!(e, "invalid axial-shift = 0.81: valid range is [0, 0.8] cm (for this body's maximal limb displacement D)");
        // A scaled bound to 4 digits, inside the range: the cat's 0.4 D = 7.11311... cm.
        let cat = Body { max_displacement: 5.0 * 160f64.powf(0.25), ..Body::default() };
        let e = Controls { axial_shift: 9.0, ..Controls::default() }.validate_against(&cat).unwrap_err().to_string();
        assert_eq!(e, "invalid axial-shift = 9: valid range is [0, 7.113] cm (for this body's maximal limb displacement D)");
        assert!(Controls { axial_shift: 7.113, ..Controls::default() }.validate_against(&cat).is_ok());
        let e = Controls { lateral_shift: -0.71, ..Controls::default() }.validate_against(&Body { half_width: 0.4f64.powf(0.375), ..Body::default() });
        assert_eq!(e.unwrap_err().to_string(), "invalid lateral-shift = -0.71: valid range is (-0.7092, 0.7092) cm (for this body's half width)");
        // Table 1's body: the table's ranges, unmarked.
        assert_eq!(spec(ParamId::Propulsion).range_text_for(&Body::default()), "[10, 2000] dyn");
    }

    #[test]
    fn lookup_by_cli_and_snake_names() {
        assert_eq!(spec_by_name("lateral-force").unwrap().id, ParamId::LateralForce);
        assert_eq!(spec_by_name("lateral_force").unwrap().id, ParamId::LateralForce);
        assert!(spec_by_name("lateral").is_none());
    }
}
