//! Confirmed curvatures. A largest curvature read off a sweep can be a transient that a longer
//! run would not keep, or an accident of the grid: a step of propulsion or intensity beside it
//! may turn much sharper. So a curvature is quoted only if
//!
//! - its cell is a steady turn again with the settle phase `SETTLE_FACTOR` times as long (the
//!   ramp, so its rate, unchanged), with a curvature within `HOLD_TOLERANCE` of the sweep's
//!   (`holds`); where the best cell does not hold, the next best is tried;
//! - a maximum has also been refined (`refine`): first on a local grid `REFINE_FACTOR` times
//!   finer than the sweep's, one sweep step either side on every axis the sweep varies; then on a
//!   stencil at +-`NEIGHBOURHOOD` of the maximum's value on every swept axis, moving to a
//!   neighbour that holds and turns more than `IMPROVEMENT` more sharply, until none does. It
//!   climbs from each of up to `MAX_STARTS` hills of the grid, so that a lower grid cell on
//!   another hill whose summit is higher is not missed.

use crate::experiments::memo;
use crate::experiments::sweep::{self, linspace, CellResult, Kind, SweepSpec};
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::{Protocol, Strides};
use crate::model::strategy::Strategy;
use serde::Serialize;

/// The confirming run's settle phase, in multiples of the sweep's.
pub const SETTLE_FACTOR: f64 = 10.0;
/// Largest relative change of the curvature with the long settle.
pub const HOLD_TOLERANCE: f64 = 0.02;
/// The first local grid's spacing is the sweep's over this.
pub const REFINE_FACTOR: f64 = 3.0;
/// The refined maximum's neighbours: this fraction of its value either side on every swept axis.
pub const NEIGHBOURHOOD: f64 = 0.07;
/// A neighbour replaces the maximum only if it turns more sharply than this, relative.
pub const IMPROVEMENT: f64 = 0.02;
/// Stencil rounds at most.
pub const MAX_ROUNDS: usize = 12;
/// Refinement starts from at most this many hills of the grid (`refine`).
pub const MAX_STARTS: usize = 3;
/// A further start must turn within this fraction of the grid's best, as swept.
pub const START_WITHIN: f64 = 0.15;
/// Cells within this many sweep steps of a start on every swept axis are on its hill.
pub const STARTS_APART: f64 = 2.0;
/// The largest axial shift a refinement may reach (cm): the sweeps' range.
pub const MAX_AXIAL_SHIFT: f64 = 1.8;

/// What cells are run with: the body, readings and step, and the protocol's phases.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    pub base: Params,
    pub strides: Strides,
}

impl Setup {
    pub fn of(spec: &SweepSpec) -> Setup {
        Setup { base: spec.base, strides: spec.strides }
    }

    /// The confirming protocol for parameters `p`: the phases with the settle `SETTLE_FACTOR`
    /// times as long.
    pub fn confirming(&self, p: &Params) -> Protocol {
        Protocol::in_strides(p, &self.strides.with_settle_times(SETTLE_FACTOR))
    }
}

/// The steady curvature of these controls with the long settle; None if that run is not a
/// steady turn.
pub fn settled(setup: &Setup, controls: &Controls) -> Result<Option<f64>, ParamError> {
    let p = Params { controls: *controls, ..setup.base };
    Ok(memo::outcome(&p, &setup.confirming(&p))?.steady_curvature())
}

/// The long-settle curvature of a steady cell if it holds: steady again with the long settle,
/// within `HOLD_TOLERANCE` of its own curvature.
pub fn holds(setup: &Setup, cell: &CellResult) -> Result<Option<f64>, ParamError> {
    let Some(k) = cell.steady_curvature() else { return Ok(None) };
    Ok(settled(setup, &cell.cell.controls)?.filter(|k2| (k2 - k).abs() <= HOLD_TOLERANCE * k.abs()))
}

/// A cell that holds, with its long-settle curvature (1/cm).
pub type Held<'a> = (&'a CellResult, f64);

/// The cell of largest steady left-turn curvature that holds, with its long-settle curvature,
/// and the number of confirming runs it took.
pub fn best_holding<'a>(setup: &Setup, cells: impl Iterator<Item = &'a CellResult>) -> Result<(Option<Held<'a>>, usize), ParamError> {
    let mut ranked: Vec<(&CellResult, f64)> = cells.filter_map(|c| Some((c, c.steady_curvature()?))).filter(|(_, k)| *k > 0.0).collect();
    ranked.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cell.index.cmp(&b.0.cell.index)));
    for (n, (c, _)) in ranked.iter().enumerate() {
        if let Some(k2) = holds(setup, c)? {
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
    /// Relative weight s (pairs), if the maximum is over several.
    pub s: Option<f64>,
}

/// A maximum: where the sweep put it, and where refinement took it.
#[derive(Clone, Debug, Serialize)]
pub struct Confirmed {
    /// The sweep's best cell that holds, and its long-settle curvature.
    pub grid: CellResult,
    pub grid_settled: f64,
    /// The refined maximum, and its long-settle curvature.
    pub best: CellResult,
    pub best_settled: f64,
    /// Rounds run (the finer grid and the stencils), and whether the last stencil found no
    /// neighbour that holds and turns more than `IMPROVEMENT` more sharply.
    pub rounds: usize,
    pub converged: bool,
    /// Runs spent (local grids and confirming runs).
    pub runs: usize,
}

/// Values around `x` at `step / REFINE_FACTOR` spacing, one `step` either side, inside [lo, hi].
fn around(x: f64, step: f64, lo: f64, hi: f64) -> Vec<f64> {
    let n = REFINE_FACTOR as i32;
    let mut v: Vec<f64> = (-n..=n).map(|j| if j == 0 { x } else { x + step * j as f64 / REFINE_FACTOR }).filter(|v| *v >= lo && *v <= hi).collect();
    v.dedup();
    v
}

/// `x` and its neighbours at +-`NEIGHBOURHOOD` of its value, inside [lo, hi] (only `x` at 0).
fn stencil(x: f64, lo: f64, hi: f64) -> Vec<f64> {
    let mut v: Vec<f64> = [x * (1.0 - NEIGHBOURHOOD), x, x * (1.0 + NEIGHBOURHOOD)].into_iter().filter(|v| *v >= lo && *v <= hi).collect();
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

/// A local sweep around `c` with `values(x, step, lo, hi)` on every axis that `steps` varies.
fn local(kind: Kind, setup: &Setup, c: &CellResult, steps: Steps, values: &dyn Fn(f64, f64, f64, f64) -> Vec<f64>) -> SweepSpec {
    let propulsion = crate::model::params::spec(crate::model::params::ParamId::Propulsion);
    let controls = &c.cell.controls;
    SweepSpec {
        kind,
        propulsion: values(controls.propulsion, steps.propulsion, propulsion.min, propulsion.max),
        intensity: values(c.cell.intensity, steps.intensity, 0.0, intensity_max(&kind)),
        s: match (steps.s, c.cell.s) {
            (Some(ds), Some(s)) => values(s, ds, 0.0, 1.0),
            (_, s) => s.into_iter().collect(),
        },
        axial_shift: match steps.axial_shift {
            Some(da) => values(controls.axial_shift, da, 0.0, MAX_AXIAL_SHIFT),
            None => vec![controls.axial_shift],
        },
        base: setup.base,
        strides: setup.strides,
    }
}

/// Whether `a` lies within `STARTS_APART` sweep steps of `b` on every axis the sweep varies:
/// the same hill of the grid, which one refinement climbs.
fn same_hill(a: &CellResult, b: &CellResult, steps: Steps) -> bool {
    let near = |x: f64, y: f64, step: f64| (x - y).abs() <= STARTS_APART * step;
    let (ca, cb) = (&a.cell.controls, &b.cell.controls);
    near(ca.propulsion, cb.propulsion, steps.propulsion)
        && near(a.cell.intensity, b.cell.intensity, steps.intensity)
        && steps.axial_shift.is_none_or(|da| near(ca.axial_shift, cb.axial_shift, da))
        && match (steps.s, a.cell.s, b.cell.s) {
            (Some(ds), Some(sa), Some(sb)) => near(sa, sb, ds),
            _ => true,
        }
}

/// Where refinement starts: the best cell that holds, then up to `MAX_STARTS - 1` more, each
/// the best that holds on another hill of the grid and turns within `START_WITHIN` of the best
/// as swept. Also the confirming runs it took.
fn starts<'a>(setup: &Setup, cells: impl Iterator<Item = &'a CellResult>, steps: Steps) -> Result<(Vec<Held<'a>>, usize), ParamError> {
    let mut ranked: Vec<(&CellResult, f64)> = cells.filter_map(|c| Some((c, c.steady_curvature()?))).filter(|(_, k)| *k > 0.0).collect();
    ranked.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cell.index.cmp(&b.0.cell.index)));
    let (mut found, mut runs): (Vec<Held>, usize) = (Vec::new(), 0);
    for (c, k) in ranked {
        if found.len() == MAX_STARTS || found.first().is_some_and(|(b, _)| k < (1.0 - START_WITHIN) * b.steady_curvature().unwrap_or(0.0)) {
            break;
        }
        if found.iter().any(|(s, _)| same_hill(c, s, steps)) {
            continue;
        }
        runs += 1;
        if let Some(k2) = holds(setup, c)? {
            found.push((c, k2));
        }
    }
    Ok((found, runs))
}

/// Climb from one start: round 0 the finer grid, one sweep step either side; then the stencils,
/// until no neighbour within NEIGHBOURHOOD holds and turns more than IMPROVEMENT more sharply.
fn climb(kind: Kind, setup: &Setup, (start, settled): Held, steps: Steps, keep: &(dyn Fn(&CellResult) -> bool + Sync)) -> Result<Confirmed, ParamError> {
    let (mut best, mut best_settled) = (start.clone(), settled);
    let (mut rounds, mut converged, mut runs) = (0, false, 0);
    while rounds <= MAX_ROUNDS && !converged {
        let first = rounds == 0;
        rounds += 1;
        let grid = if first { local(kind, setup, &best, steps, &around) } else { local(kind, setup, &best, steps, &|x, _, lo, hi| stencil(x, lo, hi)) };
        let found = sweep::run(&grid, None, &|_, _| {})?;
        runs += found.len();
        let k = best.steady_curvature().unwrap_or(0.0);
        let better = |c: &&CellResult| keep(c) && c.steady_curvature().is_some_and(|kc| kc > (1.0 + IMPROVEMENT) * k);
        let (next, tried) = best_holding(setup, found.iter().filter(better))?;
        runs += tried;
        match next {
            Some((cell, k2)) => {
                best = cell.clone();
                best_settled = k2;
            }
            None => converged = !first,
        }
    }
    Ok(Confirmed { grid: start.clone(), grid_settled: settled, best, best_settled, rounds, converged, runs })
}

/// Confirm and refine the maximum of `cells` (a sweep of `kind` run with `setup`, with spacing
/// `steps`) among the cells `keep` admits; the refined cells must pass `keep` too (a speed band,
/// say). Refinement climbs from each of the grid's leading hills (`starts`, in parallel) and
/// keeps the sharpest summit; `grid` is the grid's best cell that holds. None if no cell holds.
pub fn refine(
    kind: Kind,
    setup: &Setup,
    cells: &[CellResult],
    steps: Steps,
    keep: &(dyn Fn(&CellResult) -> bool + Sync),
) -> Result<Option<Confirmed>, ParamError> {
    use rayon::prelude::*;
    let (starts, tried) = starts(setup, cells.iter().filter(|c| keep(c)), steps)?;
    let Some(&(grid, grid_settled)) = starts.first() else { return Ok(None) };
    let climbs: Vec<Confirmed> = starts.into_par_iter().map(|s| climb(kind, setup, s, steps, keep)).collect::<Result<_, _>>()?;
    let runs = tried + climbs.iter().map(|c| c.runs).sum::<usize>();
    let rounds = climbs.iter().map(|c| c.rounds).sum();
    let converged = climbs.iter().all(|c| c.converged);
    // The sharpest summit; the first (the grid's best hill) on a tie.
    let top = climbs.into_iter().reduce(|a, b| if b.best.steady_curvature() > a.best.steady_curvature() { b } else { a }).expect("one start");
    Ok(Some(Confirmed { grid: grid.clone(), grid_settled, rounds, converged, runs, ..top }))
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
/// cell of its bin that holds with the long settle (bins run in parallel).
pub fn envelope<'a>(setup: &Setup, cells: &[&'a CellResult], width: f64) -> Result<Vec<EnvelopePoint<'a>>, ParamError> {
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
            let (found, _) = best_holding(setup, members.iter().copied())?;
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
    use crate::model::protocol;

    #[test]
    fn a_cell_beyond_two_sweep_steps_on_one_swept_axis_is_another_hill() {
        // Lateral force at 300-400 dyn (25-dyn steps) x 0-500 dyn (100-dyn steps), a = 0.8, 1:
        // cells within two steps on every axis share a hill; three steps on one axis do not.
        let spec = single_grid(Strategy::LateralForce, (300.0, 400.0), 5, 6, &[0.8, 1.0], Params::default());
        let steps = steps_of(&spec, true);
        assert_eq!((steps.propulsion, steps.intensity), (25.0, 100.0));
        assert!((steps.axial_shift.unwrap() - 0.2).abs() < 1e-12);
        let cells = sweep::run(&spec, None, &|_, _| {}).unwrap();
        let at = |f0: f64, x: f64, a: f64| {
            cells.iter().find(|c| c.cell.controls.propulsion == f0 && c.cell.intensity == x && c.cell.controls.axial_shift == a).unwrap()
        };
        let home = at(300.0, 100.0, 1.0);
        assert!(same_hill(home, at(350.0, 300.0, 0.8), steps));
        assert!(!same_hill(home, at(375.0, 100.0, 1.0), steps), "three propulsion steps away");
        assert!(!same_hill(home, at(300.0, 400.0, 1.0), steps), "three intensity steps away");
        // With the axial shift held, cells at another one are never compared; the rule ignores it.
        assert!(same_hill(home, at(300.0, 100.0, 0.8), Steps { axial_shift: None, ..steps }));
    }

    #[test]
    fn local_grids_are_three_times_finer_and_stencils_seven_percent_wide_inside_the_range() {
        let v = around(0.3, 0.3, 0.0, 1.0);
        assert_eq!(v.len(), 7);
        assert!((v[1] - v[0] - 0.1).abs() < 1e-12 && v[3] == 0.3);
        let edge = around(0.0, 0.3, 0.0, 1.0);
        assert_eq!(edge.len(), 4, "{edge:?}");
        assert!(edge.iter().zip([0.0, 0.1, 0.2, 0.3]).all(|(a, b)| (a - b).abs() < 1e-12), "{edge:?}");
        let close = |a: Vec<f64>, b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
        assert!(close(stencil(100.0, 0.0, 500.0), &[93.0, 100.0, 107.0]));
        assert!(close(stencil(1.0, 0.0, 1.0), &[0.93, 1.0]));
        assert_eq!(stencil(0.0, 0.0, 1.0), vec![0.0]);
        assert_eq!(spacing(&[3.0, 1.0, 2.0, 2.0]), 1.0);
    }

    #[test]
    fn the_confirming_run_is_the_protocol_with_a_ten_times_longer_settle() {
        let p = Params {
            controls: Controls { propulsion: 330.0, lateral_force: 150.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        let setup = Setup { base: Params::default(), strides: Strides::default() };
        let (normal, long) = (Protocol::for_params(&p), setup.confirming(&p));
        assert_eq!((long.warmup, long.ramp, long.measure), (normal.warmup, normal.ramp, normal.measure));
        assert!((long.settle - 10.0 * normal.settle).abs() < 1e-12 * long.settle);
        // Against an explicit run of that protocol, not the memo's own.
        let explicit = protocol::run(&p, &long).unwrap();
        assert_eq!(settled(&setup, &p.controls).unwrap(), explicit.steady_curvature());
        assert!(explicit.steady_curvature().is_some(), "{explicit:?}");
    }

    #[test]
    fn a_transient_turn_does_not_hold() {
        // The former lateral-force maximum at 5-15 cm/s (588 dyn, 474 dyn of lateral force,
        // a = 1.13 cm): steady at 0.269 /cm in the default protocol, and 0.281 with every phase
        // doubled (the former rule kept it, within 5%), but no steady turn after a ten times
        // longer settle.
        let c = Controls {
            propulsion: 588.1052631578947,
            lateral_force: 473.6842105263158,
            axial_shift: 1.1333333333333333,
            ..Controls::default()
        };
        let p = Params { controls: c, ..Params::default() };
        let default = Protocol::for_params(&p);
        let swept = protocol::run(&p, &default).unwrap();
        let k = swept.steady_curvature().expect("steady in the default protocol");
        assert!((k - 0.269).abs() < 0.001, "{k}");
        let doubled = protocol::run(&p, &default.scaled_to(2.0 * default.total()).unwrap()).unwrap().steady_curvature().expect("steady doubled");
        assert!((doubled - k).abs() <= 0.05 * k, "{doubled}");
        let setup = Setup { base: Params::default(), strides: Strides::default() };
        assert_eq!(protocol::run(&p, &setup.confirming(&p)).unwrap().steady_curvature(), None);
        let cell = CellResult::new(sweep::Cell { index: 0, controls: c, intensity: c.lateral_force, s: None }, &swept);
        assert_eq!(holds(&setup, &cell).unwrap(), None);
        // A steady cell whose long settle agrees within 2% holds, with that curvature.
        let q = Params {
            controls: Controls { lateral_force: 150.0, propulsion: 330.0, axial_shift: 1.0, ..Controls::default() },
            ..Params::default()
        };
        // Its long settle written out here: the default phases with ten times the settle.
        let normal = Protocol::for_params(&q);
        let o = protocol::run(&q, &normal).unwrap();
        let ten_times = Protocol { settle: 10.0 * normal.settle, ..normal };
        let long = protocol::run(&q, &ten_times).unwrap().steady_curvature().expect("steady with the long settle");
        let k = o.steady_curvature().unwrap();
        assert!(long != k && (long - k).abs() <= 0.02 * k, "the long settle moves the curvature a little: {k} -> {long}");
        let cell = CellResult::new(sweep::Cell { index: 0, controls: q.controls, intensity: 150.0, s: None }, &o);
        assert_eq!(holds(&setup, &cell).unwrap(), Some(long), "the long run's curvature, not the swept one");
    }

    #[test]
    fn a_refined_maximum_holds_and_no_neighbour_within_seven_percent_turns_more_sharply() {
        // Bending at about 3-5 cm/s with a = 1 cm on a coarse grid (0.5 rad steps): the grid
        // misses the sharpest turn, which lies between its intensities. Each limb pushes in its
        // segment's frame, a reading whose sharp bending turns lie between those steps.
        let mut base = Params::default();
        base.variant.bending_frame = crate::model::params::bending_frame::SEGMENT;
        let spec = single_grid(Strategy::Bending, (120.0, 180.0), 2, 5, &[1.0], base);
        let setup = Setup::of(&spec);
        let cells = sweep::run(&spec, None, &|_, _| {}).unwrap();
        let m = refine(spec.kind, &setup, &cells, steps_of(&spec, false), &|_| true).unwrap().expect("a maximum");
        let (grid, best) = (m.grid.steady_curvature().unwrap(), m.best.steady_curvature().unwrap());
        assert!(best > 1.05 * grid, "grid {grid}, refined {best}");
        assert!(m.converged, "{m:?}");
        assert!((m.best_settled - best).abs() <= HOLD_TOLERANCE * best, "{m:?}");
        // Off the coarse grid: an intensity between its steps.
        assert!((m.best.cell.intensity / 0.5).fract() > 1e-9, "{:?}", m.best.cell);
        // Its neighbours at +-7% in propulsion and bending, run alone: none holds more than 2%
        // higher.
        let c = m.best.cell.controls;
        for f0 in [0.93, 1.0, 1.07].map(|x| x * c.propulsion) {
            for delta in [0.93, 1.0, 1.07].map(|x| x * c.bending) {
                let q = Params { controls: Controls { propulsion: f0, bending: delta, ..c }, ..base };
                let o = protocol::run(&q, &Protocol::for_params(&q)).unwrap();
                let Some(k) = o.steady_curvature() else { continue };
                let long = protocol::run(&q, &setup.confirming(&q)).unwrap().steady_curvature();
                let holds = long.is_some_and(|k2| (k2 - k).abs() <= HOLD_TOLERANCE * k);
                assert!(!(holds && k > 1.02 * best), "neighbour F0 {f0} delta {delta}: {k} against {best}");
            }
        }
    }
}
