//! Policies: which configuration the pilot may turn with at a given speed, and its settings
//! (cruise propulsion, speed adaptation).

use crate::model::params::ParamError;
use crate::model::strategy::Strategy;
use crate::steering::configuration::CONFIGURATIONS;
use crate::steering::turning_map::{turning_map, TurningMap};
use serde::Serialize;

/// How the pilot chooses what to turn with.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PolicyKind {
    /// One strategy throughout.
    Fixed(Strategy),
    /// The paper's conclusion: bending below 5 cm/s, lateral force at 5-15 cm/s, lateral shift
    /// above 15 cm/s.
    Paper,
    /// At each moment the configuration, single or combined, with the most margin for the demand.
    Best,
}

/// Speeds (cm/s) at which the paper's best strategy changes.
pub const PAPER_BANDS: (f64, f64) = (5.0, 15.0);

impl PolicyKind {
    pub const NAMES: &'static str = "fixed:bending, fixed:lateral-force, fixed:lateral-shift, paper, best";

    pub fn parse(text: &str) -> Result<PolicyKind, ParamError> {
        let bad = || ParamError::text("policy", text, format!("one of {}", PolicyKind::NAMES));
        match text {
            "paper" => Ok(PolicyKind::Paper),
            "best" => Ok(PolicyKind::Best),
            _ => text.strip_prefix("fixed:").and_then(Strategy::parse).map(PolicyKind::Fixed).ok_or_else(bad),
        }
    }

    pub fn id(&self) -> String {
        match self {
            PolicyKind::Fixed(s) => format!("fixed:{}", s.name()),
            PolicyKind::Paper => "paper".into(),
            PolicyKind::Best => "best".into(),
        }
    }

    pub fn describe(&self) -> String {
        match self {
            PolicyKind::Fixed(s) => format!("{} only, at any speed", s.title()),
            PolicyKind::Paper => "the paper's speed-dependent choice: bending below 5 cm/s, lateral force at 5-15 cm/s, lateral shift above".into(),
            PolicyKind::Best => "whichever configuration, single or combined, has the most margin at this speed".into(),
        }
    }

    /// Whether speed adaptation is on unless asked otherwise.
    pub fn adapts_speed_by_default(&self) -> bool {
        !matches!(self, PolicyKind::Fixed(_))
    }

    /// Configurations this policy may use at propulsion f0.
    pub fn candidates(&self, map: &TurningMap, f0: f64) -> Vec<usize> {
        let single = |s: Strategy| CONFIGURATIONS.iter().position(|c| c.parts.len() == 1 && c.parts[0].0 == s).unwrap_or(0);
        match self {
            PolicyKind::Fixed(s) => vec![single(*s)],
            PolicyKind::Paper => {
                let v = map.speed(f0);
                let s = if v < PAPER_BANDS.0 {
                    Strategy::Bending
                } else if v <= PAPER_BANDS.1 {
                    Strategy::LateralForce
                } else {
                    Strategy::LateralShift
                };
                vec![single(s)]
            }
            PolicyKind::Best => (0..CONFIGURATIONS.len()).collect(),
        }
    }

    /// Largest curvature the policy can deliver at f0 (1/cm).
    pub fn capacity(&self, map: &TurningMap, f0: f64) -> f64 {
        self.candidates(map, f0).into_iter().map(|c| map.capacity(c, f0)).fold(0.0, f64::max)
    }
}

/// A pilot's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Policy {
    pub kind: PolicyKind,
    /// Propulsion on straight stretches (dyn).
    pub cruise: f64,
    /// Slow down when the demand ahead is more than the policy can deliver at cruise speed.
    pub adapt_speed: bool,
}

/// Default cruise propulsion (dyn): about 20 cm/s, where only lateral shift is the paper's
/// choice and a sharp corner asks for slowing down.
pub const DEFAULT_CRUISE: f64 = 700.0;

impl Policy {
    pub fn new(kind: PolicyKind, cruise: f64, adapt_speed: Option<bool>) -> Result<Policy, ParamError> {
        let (lo, hi) = turning_map().propulsion_range();
        if !(cruise.is_finite() && (lo..=hi).contains(&cruise)) {
            return Err(ParamError::new("cruise", cruise, format!("[{lo}, {hi}] dyn (the turning map's propulsion range)")));
        }
        Ok(Policy { kind, cruise, adapt_speed: adapt_speed.unwrap_or(kind.adapts_speed_by_default()) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn policies_parse_with_clear_errors() {
        assert_eq!(PolicyKind::parse("fixed:lateral-force").unwrap(), PolicyKind::Fixed(Strategy::LateralForce));
        assert_eq!(PolicyKind::parse("best").unwrap().id(), "best");
        let e = PolicyKind::parse("fastest").unwrap_err().to_string();
        assert!(e.contains("policy") && e.contains("fixed:bending"), "{e}");
        let e = Policy::new(PolicyKind::Paper, 5000.0, None).unwrap_err().to_string();
        assert!(e.starts_with("invalid cruise = 5000: valid range is [60, 1120] dyn"), "{e}");
    }
}
