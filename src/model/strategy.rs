//! The paper's three turning strategies, each as one control of the parameter table, with the
//! maxima the paper's pair sweeps use (Combining strategies).

use crate::model::params::{spec, Body, Controls, ParamId, Params};
use serde::{Deserialize, Serialize};

/// A turning strategy, with the paper's maximum (Combining strategies: "2 rad for body bending,
/// 500 dyn for lateral force, and 1 cm for lateral shift").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Strategy {
    Bending,
    LateralForce,
    LateralShift,
}

impl Strategy {
    pub const ALL: [Strategy; 3] = [Strategy::Bending, Strategy::LateralForce, Strategy::LateralShift];

    pub fn name(self) -> &'static str {
        match self {
            Strategy::Bending => "bending",
            Strategy::LateralForce => "lateral-force",
            Strategy::LateralShift => "lateral-shift",
        }
    }
    pub fn title(self) -> &'static str {
        match self {
            Strategy::Bending => "Body bending",
            Strategy::LateralForce => "Lateral force",
            Strategy::LateralShift => "Lateral shift",
        }
    }
    pub fn parse(s: &str) -> Option<Strategy> {
        Strategy::ALL.into_iter().find(|x| x.name() == s)
    }
    fn id(self) -> ParamId {
        match self {
            Strategy::Bending => ParamId::Bending,
            Strategy::LateralForce => ParamId::LateralForce,
            Strategy::LateralShift => ParamId::LateralShift,
        }
    }
    pub fn unit(self) -> &'static str {
        spec(self.id()).unit
    }
    /// The paper's maximum magnitude. Lateral shift's 1 cm equals h, where the inner limbs would
    /// reach the midline (invalid), so 0.99 cm stands in for it.
    pub fn max(self) -> f64 {
        match self {
            Strategy::Bending => 2.0,
            Strategy::LateralForce => 500.0,
            Strategy::LateralShift => 0.99,
        }
    }
    /// The paper's maximum for `body`: scaled like the control's range (`params::Scaling`), so a
    /// lateral force of so many body weights or a shift of so many half widths; exactly
    /// `max()` for Table 1's body.
    pub fn max_for(self, body: &Body) -> f64 {
        self.max() * spec(self.id()).factor(body)
    }

    /// This strategy's magnitude in `c`.
    pub fn value(self, c: &Controls) -> f64 {
        Params { controls: *c, ..Params::default() }.get(self.id())
    }

    /// The controls with this strategy's magnitude set to `value`.
    pub fn apply(self, c: &mut Controls, value: f64) {
        let mut p = Params { controls: *c, ..Params::default() };
        p.set(self.id(), value);
        *c = p.controls;
    }
}
