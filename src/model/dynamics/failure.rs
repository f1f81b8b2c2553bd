//! Failure: the loss of an admissible support or load configuration (docs/MODEL.md point 9).

use serde::{Deserialize, Serialize};
use std::fmt;

/// Why a run failed: the paper's loss of an admissible support configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureReason {
    /// Balance was lost (dG_tot/dt < 0 in two-limb support, or fewer than two limbs down) and
    /// no swinging limb could land to restore a support with positive loads.
    SupportLost,
    /// Total load in two-limb support fell to zero (Eq. 5): the body would leave the ground.
    TotalLoadLost,
    /// In two-limb support the COM dropped below half of H (the body rolls over).
    ComTooLow,
    /// Three or four stance paws on one line: the loads of Eqs. 3-4 have no solution.
    DegenerateSupport,
    /// The state stopped being finite.
    NonFinite,
}

impl FailureReason {
    pub fn describe(self) -> &'static str {
        match self {
            FailureReason::SupportLost => "support lost: balance lost and no swinging limb could land with positive loads",
            FailureReason::TotalLoadLost => "total load fell to zero in two-limb support",
            FailureReason::ComTooLow => "COM dropped below half its height in two-limb support",
            FailureReason::DegenerateSupport => "stance paws collinear: no load distribution",
            FailureReason::NonFinite => "state not finite",
        }
    }
}

/// When and why a run failed, and how many limbs were in stance then.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Failure {
    /// Time (s).
    pub time: f64,
    pub reason: FailureReason,
    /// Limbs in stance at the failure.
    pub stance_limbs: usize,
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({} limbs in stance) at t = {:.3} s", self.reason.describe(), self.stance_limbs, self.time)
    }
}
