//! The paper's heatmap panels: propulsion from 34 to 1350 dyn (about 1 to 40 cm/s) against one
//! strategy's intensity from 0 to the paper's maximum, or a pair's t from 0 to 1 at one s, at one
//! axial shift, n x n cells. `quadturn figures` draws its Figs. 5 and 7 from these grids and the
//! page's figure screen computes them, so the page's cells are the CLI's, index for index. For
//! another body than Table 1's it is the same panel in that body's units: propulsion in body
//! weights, intensities to the body's maxima (`Strategy::max_for`).

use crate::experiments::sweep::{linspace, Kind, SweepSpec};
use crate::model::params::{spec, Body, ParamError, ParamId, Params};
use crate::model::protocol::Strides;

/// Propulsion range of the heatmaps (dyn): about 1 to 40 cm/s.
pub const PROPULSION: (f64, f64) = (34.0, 1350.0);
/// Straight-walking speed per dyn of propulsion (cm/s/dyn), docs/MODEL.md point 1: the speed
/// axis of the heatmaps.
pub const SPEED_PER_DYN: f64 = 0.0297;
/// Cells per side a panel may have.
pub const SIDE: (usize, usize) = (2, 100);

/// Straight-walking speed per dyn of propulsion on `body` (cm/s/dyn): 2.97 / lambda.
pub fn speed_per_dyn(body: &Body) -> f64 {
    SPEED_PER_DYN * (Body::default().friction / body.friction)
}

/// The n x n panel of `kind` on `base`'s body at one axial shift (cm) and, for a pair, one s.
pub fn panel(kind: Kind, n: usize, axial_shift: f64, s: Option<f64>, base: Params) -> Result<SweepSpec, ParamError> {
    if !(SIDE.0..=SIDE.1).contains(&n) {
        return Err(ParamError::new("n", n as f64, format!("[{}, {}] cells per side", SIDE.0, SIDE.1)));
    }
    let weight = spec(ParamId::Propulsion).factor(&base.body);
    let (intensity, s) = match (kind, s) {
        (Kind::Single(st), _) => (linspace(0.0, st.max_for(&base.body), n), vec![]),
        (Kind::Pair(..) | Kind::Opposed(..), Some(s)) => (linspace(0.0, 1.0, n), vec![s]),
        (Kind::Pair(..) | Kind::Opposed(..), None) => return Err(ParamError::text("s", "", "[0, 1] (a pair needs s)".into())),
    };
    // Table 1's 34-1350 dyn in body weights (the weight factor is exactly 1 for Table 1's body).
    let propulsion = linspace(PROPULSION.0 * weight, PROPULSION.1 * weight, n);
    let spec = SweepSpec { kind, propulsion, intensity, s, axial_shift: vec![axial_shift], base, strides: Strides::default() };
    spec.validate()?;
    Ok(spec)
}
