//! Confirmed maxima. A largest curvature read off a sweep can be a transient that a longer run
//! would not keep, or an accident of the grid: a step of propulsion or intensity beside it may
//! turn much sharper. So a maximum is quoted only if
//!
//! - its cell is a steady turn again with every protocol phase doubled, with a curvature within
//!   `DOUBLED_TOLERANCE` of the sweep's (`holds`); where the best cell does not hold, the next
//!   best is tried;
//! - it has been refined (`refine`): a local grid 3 times finer than the sweep's, one sweep step
//!   either side of the maximum on every axis the sweep varies, is run around it, its best cell
//!   that holds becomes the maximum, and this is repeated around the new maximum until the
//!   maximum moves by less than `REFINE_TOLERANCE`.

use crate::experiments::memo;
use crate::experiments::sweep::{self, linspace, CellResult, Kind, SweepSpec};
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::{Protocol, Strides};
use crate::model::strategy::Strategy;
use serde::Serialize;

/// Largest relative change of the curvature when every protocol phase is doubled.
pub const DOUBLED_TOLERANCE: f64 = 0.05;
/// A refinement stops when the maximum moves by less than this, relative.
pub const REFINE_TOLERANCE: f64 = 0.05;
/// Finer grids: the local grid's spacing is the sweep's over this.
pub const REFINE_FACTOR: f64 = 3.0;
/// Refinement rounds at most.
pub const MAX_ROUNDS: usize = 6;
/// The largest axial shift a refinement may reach (cm): the figures' range.
pub const MAX_AXIAL_SHIFT: f64 = 1.5;

/// The steady curvature of these controls with every protocol phase doubled; None if that run is
/// not a steady turn.
pub fn doubled(base: &Params, controls: &Controls) -> Result<Option<f64>, ParamError> {
    let p = Params { controls: *controls, ..*base };
    let proto = Protocol::for_params(&p);
    Ok(memo::outcome(&p, &proto.scaled_to(2.0 * proto.total())?)?.steady_curvature())
}

/// The doubled curvature of a steady cell if it holds: steady again with every phase doubled,
/// within `DOUBLED_TOLERANCE` of its own curvature.
pub fn holds(base: &Params, cell: &CellResult) -> Result<Option<f64>, ParamError> {
    let Some(k) = cell.steady_curvature() else { return Ok(None) };
    Ok(doubled(base, &cell.cell.controls)?.filter(|k2| (k2 - k).abs() <= DOUBLED_TOLERANCE * k.abs()))
}

/// A cell that holds, with its doubled curvature (1/cm).
pub type Held<'a> = (&'a CellResult, f64);

/// The cell of largest steady left-turn curvature that holds, with its doubled curvature, and
/// the number of doubled runs it took.
pub fn best_holding<'a>(base: &Params, cells: impl Iterator<Item = &'a CellResult>) -> Result<(Option<Held<'a>>, usize), ParamError> {
    let mut ranked: Vec<(&CellResult, f64)> = cells.filter_map(|c| Some((c, c.steady_curvature()?))).filter(|(_, k)| *k > 0.0).collect();
    ranked.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cell.index.cmp(&b.0.cell.index)));
    for (n, (c, _)) in ranked.iter().enumerate() {
        if let Some(k2) = holds(base, c)? {
            return Ok((Some((*c, k2)), n + 1));
        }
    }
    Ok((None, ranked.len()))
}

/// The spacing of the sweep a maximum was found in, along each axis it varies (None: fixed).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Steps {
    /// Propulsion (dyn).
    pub propulsion: f64,
    /// Intensity (single strategy, its unit) or t (pairs).
    pub intensity: f64,
    /// Axial shift (cm), if the maximum is over several.
    pub axial_shift: Option<f64>,
    /// Relative weight s (pairs).
    pub s: Option<f64>,
}

/// A maximum: where the sweep put it, and where refinement took it.
#[derive(Clone, Debug, Serialize)]
pub struct Confirmed {
    /// The sweep's best cell that holds, and its doubled curvature.
    pub grid: CellResult,
    pub grid_doubled: f64,
    /// The refined maximum, and its doubled curvature.
    pub best: CellResult,
    pub best_doubled: f64,
    /// Refinement rounds run, and whether the last moved the maximum by less than
    /// `REFINE_TOLERANCE`.
    pub rounds: usize,
    pub converged: bool,
    /// Runs spent (refinement grids and doubled runs).
    pub runs: usize,
}

/// Values around `x` at `step / REFINE_FACTOR` spacing, one `step` either side, inside [lo, hi].
fn around(x: f64, step: f64, lo: f64, hi: f64) -> Vec<f64> {
    let n = REFINE_FACTOR as i32;
    let mut v: Vec<f64> = (-n..=n).map(|j| if j == 0 { x } else { x + step * j as f64 / REFINE_FACTOR }).filter(|v| *v >= lo && *v <= hi).collect();
    v.dedup();
    v
}

/// The intensity range of a kind: the strategy's [0, max], or t in [0, 1].
fn intensity_max(kind: &Kind) -> f64 {
    match kind {
        Kind::Single(s) => s.max(),
        Kind::Pair(..) | Kind::Opposed(..) => 1.0,
    }
}

/// Confirm and refine the maximum of `cells` (a sweep of `kind` over `base`, with spacing
/// `steps`) among the cells `keep` admits; the refined cells must pass `keep` too (a speed band,
/// say). None if no cell holds.
pub fn refine(
    kind: Kind,
    base: &Params,
    cells: &[CellResult],
    steps: Steps,
    keep: &(dyn Fn(&CellResult) -> bool + Sync),
) -> Result<Option<Confirmed>, ParamError> {
    let (start, mut runs) = best_holding(base, cells.iter().filter(|c| keep(c)))?;
    let Some((grid, grid_doubled)) = start else { return Ok(None) };
    let (mut best, mut best_doubled) = (grid.clone(), grid_doubled);
    let (mut rounds, mut converged) = (0, false);
    let propulsion = crate::model::params::spec(crate::model::params::ParamId::Propulsion);
    while rounds < MAX_ROUNDS && !converged {
        rounds += 1;
        let c = &best.cell;
        let (a, f0) = (c.controls.axial_shift, c.controls.propulsion);
        let spec = SweepSpec {
            kind,
            propulsion: around(f0, steps.propulsion, propulsion.min, propulsion.max),
            intensity: around(c.intensity, steps.intensity, 0.0, intensity_max(&kind)),
            s: match (steps.s, c.s) {
                (Some(ds), Some(s)) => around(s, ds, 0.0, 1.0),
                (_, s) => s.into_iter().collect(),
            },
            axial_shift: match steps.axial_shift {
                Some(da) => around(a, da, 0.0, MAX_AXIAL_SHIFT),
                None => vec![a],
            },
            base: *base,
            strides: Strides::default(),
        };
        let local = sweep::run(&spec, None, &|_, _| {})?;
        runs += local.len();
        let (found, tried) = best_holding(base, local.iter().filter(|c| keep(c)))?;
        runs += tried;
        let Some((cell, k2)) = found else { break };
        let (old, new) = (best.steady_curvature().unwrap_or(0.0), cell.steady_curvature().unwrap_or(0.0));
        converged = (new - old).abs() < REFINE_TOLERANCE * old.abs();
        if new > old {
            best = cell.clone();
            best_doubled = k2;
        }
    }
    Ok(Some(Confirmed { grid: grid.clone(), grid_doubled, best, best_doubled, rounds, converged, runs }))
}

/// A point of a confirmed envelope: the best cell of one speed bin that holds.
#[derive(Clone, Debug)]
pub struct EnvelopePoint<'a> {
    /// Bin centre (cm/s).
    pub speed: f64,
    /// The cell's steady curvature (1/cm), as swept.
    pub curvature: f64,
    pub cell: &'a CellResult,
}

/// Largest steady left-turn curvature per bin of measured speed (`width` cm/s), each the best
/// cell of its bin that holds with the protocol doubled (bins run in parallel).
pub fn envelope<'a>(base: &Params, cells: &[&'a CellResult], width: f64) -> Result<Vec<EnvelopePoint<'a>>, ParamError> {
    use rayon::prelude::*;
    let mut bins: Vec<Vec<&CellResult>> = Vec::new();
    for c in cells {
        if let (Some(v), Some(k)) = (c.speed, c.steady_curvature()) {
            let b = (v / width).floor();
            if k > 0.0 && (0.0..1000.0).contains(&b) {
                let b = b as usize;
                if bins.len() <= b {
                    bins.resize(b + 1, Vec::new());
                }
                bins[b].push(c);
            }
        }
    }
    let points: Result<Vec<Option<EnvelopePoint>>, ParamError> = bins
        .par_iter()
        .enumerate()
        .map(|(b, members)| {
            let (found, _) = best_holding(base, members.iter().copied())?;
            Ok(found.map(|(cell, _)| EnvelopePoint { speed: (b as f64 + 0.5) * width, curvature: cell.steady_curvature().unwrap_or(0.0), cell }))
        })
        .collect();
    Ok(points?.into_iter().flatten().collect())
}

/// The steps of a grid: the spacing of sorted distinct values (1 for a single value).
pub fn spacing(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v.dedup();
    if v.len() > 1 {
        v[1] - v[0]
    } else {
        1.0
    }
}

/// The steps of a sweep spec, with the axial shift free or fixed.
pub fn steps_of(spec: &SweepSpec, axial_free: bool) -> Steps {
    Steps {
        propulsion: spacing(&spec.propulsion),
        intensity: spacing(&spec.intensity),
        axial_shift: (axial_free && spec.axial_shift.len() > 1).then(|| spacing(&spec.axial_shift)),
        s: match spec.kind {
            Kind::Single(_) => None,
            Kind::Pair(..) | Kind::Opposed(..) => (spec.s.len() > 1).then(|| spacing(&spec.s)),
        },
    }
}

/// A single-strategy grid, for examples and tests: `n` propulsions over [lo, hi] dyn by `m`
/// intensities from 0 to the strategy's maximum, at these axial shifts.
pub fn single_grid(s: Strategy, (lo, hi): (f64, f64), n: usize, m: usize, axial: &[f64], base: Params) -> SweepSpec {
    SweepSpec {
        kind: Kind::Single(s),
        propulsion: linspace(lo, hi, n),
        intensity: linspace(0.0, s.max(), m),
        s: vec![],
        axial_shift: axial.to_vec(),
        base,
        strides: Strides::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_local_grid_is_three_times_finer_and_stays_in_range() {
        let v = around(0.3, 0.3, 0.0, 1.0);
        assert_eq!(v.len(), 7);
        assert!((v[1] - v[0] - 0.1).abs() < 1e-12 && v[3] == 0.3);
        let edge = around(0.0, 0.3, 0.0, 1.0);
        assert_eq!(edge.len(), 4, "{edge:?}");
        assert!(edge.iter().zip([0.0, 0.1, 0.2, 0.3]).all(|(a, b)| (a - b).abs() < 1e-12), "{edge:?}");
        assert_eq!(spacing(&[3.0, 1.0, 2.0, 2.0]), 1.0);
    }

    #[test]
    fn a_refined_maximum_holds_with_the_protocol_doubled_and_is_no_lower_than_the_grids() {
        // Bending at about 3-5 cm/s with a = 1 cm on a coarse grid (0.5 rad steps): the grid
        // misses the sharpest turn, which lies between its intensities.
        let spec = single_grid(Strategy::Bending, (120.0, 180.0), 2, 5, &[1.0], Params::default());
        let cells = sweep::run(&spec, None, &|_, _| {}).unwrap();
        let m = refine(spec.kind, &spec.base, &cells, steps_of(&spec, false), &|_| true).unwrap().expect("a maximum");
        let (grid, best) = (m.grid.steady_curvature().unwrap(), m.best.steady_curvature().unwrap());
        assert!(best > 1.1 * grid, "grid {grid}, refined {best}");
        assert!((m.best_doubled - best).abs() <= DOUBLED_TOLERANCE * best && m.converged, "{m:?}");
        // Off the coarse grid: an intensity between its steps.
        assert!((m.best.cell.intensity / 0.5).fract() > 1e-9, "{:?}", m.best.cell);
        assert_eq!(holds(&spec.base, &m.best).unwrap(), Some(m.best_doubled));
    }
}
