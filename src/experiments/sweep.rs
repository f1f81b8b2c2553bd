//! Parameter sweeps: grids over propulsion x strategy intensity (x axial shift) for one
//! strategy, or over the paper's pairwise parameterisation (magnitudes t s Max1 and
//! t (1 - s) Max2) for two, with the same signs (Fig. 9) or opposite ones (the antagonistic
//! configurations the paper leaves to future work). Each cell is one run of the protocol;
//! cells that share propulsion and axial shift share their warm-up, which is identical for
//! them (the asymmetry is still zero), so a cell's result is bit for bit what `protocol::run`
//! gives alone.

use crate::experiments::memo;
use crate::model::dynamics::FailureReason;
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::{self, Outcome, Protocol, Strides};
pub use crate::model::strategy::Strategy;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// What a sweep varies besides propulsion and axial shift.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// One strategy; the intensity is in that strategy's unit.
    Single(Strategy),
    /// Two strategies at t s Max1 and t (1 - s) Max2.
    Pair(Strategy, Strategy),
    /// Two strategies against each other: the first at +t s Max1 (toward the left), the second
    /// at -t (1 - s) Max2 (toward the right). The net turn, and so the measured curvature, can
    /// have either sign.
    Opposed(Strategy, Strategy),
}

impl Kind {
    pub fn label(&self) -> String {
        match self {
            Kind::Single(s) => s.name().to_string(),
            Kind::Pair(a, b) => format!("{}+{}", a.name(), b.name()),
            Kind::Opposed(a, b) => format!("{}-vs-{}", a.name(), b.name()),
        }
    }

    /// The kind a label names: `bending`, `bending+lateral-force` or
    /// `lateral-force-vs-lateral-shift` (the CLI's and the figures' spelling).
    pub fn parse(label: &str) -> Result<Kind, ParamError> {
        let bad = || ParamError::text("kind", label, "one strategy (bending, lateral-force, lateral-shift), two joined by + or by -vs-".into());
        let two = |sep: &str| -> Option<(Strategy, Strategy)> {
            let (a, b) = label.split_once(sep)?;
            let (a, b) = (Strategy::parse(a)?, Strategy::parse(b)?);
            (a != b).then_some((a, b))
        };
        if let Some(s) = Strategy::parse(label) {
            Ok(Kind::Single(s))
        } else if label.contains("-vs-") {
            two("-vs-").map(|(a, b)| Kind::Opposed(a, b)).ok_or_else(bad)
        } else {
            two("+").map(|(a, b)| Kind::Pair(a, b)).ok_or_else(bad)
        }
    }

    /// The two strategies of a pair or an opposed pair.
    pub fn two(&self) -> Option<(Strategy, Strategy)> {
        match *self {
            Kind::Single(_) => None,
            Kind::Pair(a, b) | Kind::Opposed(a, b) => Some((a, b)),
        }
    }
}

/// A sweep: its kind, its grid, and the parameters every cell starts from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    pub kind: Kind,
    /// Propulsion values (dyn).
    pub propulsion: Vec<f64>,
    /// Single: intensities in the strategy's unit. Pair and opposed: values of t in [0, 1].
    pub intensity: Vec<f64>,
    /// Pair and opposed only: relative weights s in [0, 1] (ignored for a single strategy).
    pub s: Vec<f64>,
    /// Axial shifts (cm).
    pub axial_shift: Vec<f64>,
    /// Body, variant and numerics of every cell (controls other than the swept ones stay 0).
    pub base: Params,
    /// The protocol's phase lengths of every cell (left out of the file's fingerprint when they
    /// are the default, so that such a sweep is the one it always was).
    #[serde(default, skip_serializing_if = "Strides::is_default")]
    pub strides: Strides,
}

/// One cell of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Position in the sweep's stable order.
    pub index: usize,
    pub controls: Controls,
    /// The swept intensity (single) or t (pair, opposed).
    pub intensity: f64,
    /// Pair and opposed only: the relative weight s.
    pub s: Option<f64>,
}

/// What one cell measured (read back from a sweep's JSON file with serde).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellResult {
    pub cell: Cell,
    pub stable: bool,
    pub failure: Option<FailureReason>,
    pub failure_time: Option<f64>,
    pub speed: Option<f64>,
    pub straight_speed: Option<f64>,
    /// Curvature of the straight walking before the ramp (1/cm).
    pub straight_curvature: Option<f64>,
    /// That straight walking was straight and gait-locked (`metrics::straight_walk`).
    pub straight_baseline: bool,
    pub curvature: Option<f64>,
    pub curvature_spread: Option<f64>,
    pub stride_frequency: Option<f64>,
    /// Each limb's stride frequency over the measured window (Hz), LF, RF, LH, RH.
    pub stride_frequencies: [Option<f64>; 4],
    /// Each limb's complete strides in the measured window.
    pub strides: [usize; 4],
    /// The four limbs locked 1:1 (`metrics::Gait::locked`).
    pub gait_locked: bool,
    /// Stable, gait-locked and within the spread rule (`metrics::steady_curvature`).
    pub steady: bool,
    pub duty_factors: [Option<f64>; 4],
    pub duty_ratio_fore: Option<f64>,
    pub duty_ratio_hind: Option<f64>,
}

impl CellResult {
    /// The curvature of a steady turn (`metrics::steady_curvature`); None otherwise.
    pub fn steady_curvature(&self) -> Option<f64> {
        self.curvature.filter(|_| self.steady)
    }

    pub fn new(cell: Cell, o: &Outcome) -> CellResult {
        CellResult {
            cell,
            stable: o.stable,
            failure: o.failure_detail.map(|f| f.reason),
            failure_time: o.failure_detail.map(|f| f.time),
            speed: o.speed,
            straight_speed: o.straight_speed,
            straight_curvature: o.straight_curvature,
            straight_baseline: o.straight_baseline,
            curvature: o.curvature,
            curvature_spread: o.curvature_spread,
            stride_frequency: o.stride_frequency,
            stride_frequencies: o.stride_frequencies.to_array(),
            strides: o.strides.to_array(),
            gait_locked: o.gait_locked,
            steady: o.steady,
            duty_factors: o.duty_factors.to_array(),
            duty_ratio_fore: o.duty_ratio_fore,
            duty_ratio_hind: o.duty_ratio_hind,
        }
    }
}

/// The form of a range, for error messages.
pub const RANGE_FORM: &str = "A:B:N, N values from A to B inclusive, N from 1 to 1000";

/// `A:B:N`: N evenly spaced values from A to B inclusive.
pub fn parse_range(name: &str, text: &str) -> Result<Vec<f64>, ParamError> {
    let bad = || ParamError::text(name, text, RANGE_FORM.into());
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b, n] = parts[..] else { return Err(bad()) };
    let (a, b): (f64, f64) = (a.trim().parse().map_err(|_| bad())?, b.trim().parse().map_err(|_| bad())?);
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    if !(a.is_finite() && b.is_finite()) || n == 0 || n > 1000 || (n == 1 && a != b) {
        return Err(bad());
    }
    Ok(linspace(a, b, n))
}

/// N evenly spaced values from a to b inclusive.
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![a];
    }
    (0..n).map(|i| if i == n - 1 { b } else { a + (b - a) * i as f64 / (n - 1) as f64 }).collect()
}

impl SweepSpec {
    /// Every cell, in the stable order: axial shift, propulsion, s, intensity (innermost).
    /// Cells of one (axial shift, propulsion) pair are contiguous: they share a warm-up. A pair's
    /// maxima are the paper's for the base body (`Strategy::max_for`).
    pub fn cells(&self) -> Vec<Cell> {
        let body = &self.base.body;
        let weights: Vec<Option<f64>> = match self.kind {
            Kind::Single(_) => vec![None],
            Kind::Pair(..) | Kind::Opposed(..) => self.s.iter().map(|&s| Some(s)).collect(),
        };
        let mut out = Vec::new();
        for &a in &self.axial_shift {
            for &f0 in &self.propulsion {
                for &w in &weights {
                    for &x in &self.intensity {
                        let mut c = Controls { propulsion: f0, axial_shift: a, ..Controls::default() };
                        match (self.kind, w) {
                            (Kind::Single(st), _) => st.apply(&mut c, x),
                            (Kind::Pair(p, q), Some(s)) => {
                                p.apply(&mut c, x * s * p.max_for(body));
                                q.apply(&mut c, x * (1.0 - s) * q.max_for(body));
                            }
                            (Kind::Opposed(p, q), Some(s)) => {
                                p.apply(&mut c, x * s * p.max_for(body));
                                // + 0.0 turns the -0 of s = 1 or t = 0 into 0: a CSV row
                                // must not say "-0", which reads as a right turn.
                                q.apply(&mut c, -(x * (1.0 - s) * q.max_for(body)) + 0.0);
                            }
                            (Kind::Pair(..) | Kind::Opposed(..), None) => {}
                        }
                        out.push(Cell { index: out.len(), controls: c, intensity: x, s: w });
                    }
                }
            }
        }
        out
    }

    /// Check every cell's parameters before running any.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.strides.validate()?;
        if let Some((p, q)) = self.kind.two() {
            if p == q {
                let name = if matches!(self.kind, Kind::Opposed(..)) { "opposed" } else { "pair" };
                return Err(ParamError::text(name, &format!("{}+{}", p.name(), q.name()), "two different strategies joined by +".into()));
            }
            for &t in &self.intensity {
                check_unit("t", t)?;
            }
            for &s in &self.s {
                check_unit("s", s)?;
            }
        }
        for c in self.cells() {
            Params { controls: c.controls, ..self.base }.validate()?;
        }
        Ok(())
    }
}

fn check_unit(name: &str, v: f64) -> Result<(), ParamError> {
    if (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(ParamError::new(name, v, "[0, 1]".into()))
    }
}

/// Run cells, each under the protocol of `strides`, through the process's memo (`memo`):
/// cells that share propulsion and axial shift share one warm-up and one straight baseline, and
/// a cell run before is not run again.
pub fn run_group(base: &Params, strides: &Strides, cells: &[Cell]) -> Result<Vec<CellResult>, ParamError> {
    Ok(run_group_cancellable(base, strides, cells, protocol::NEVER)?.unwrap_or_default())
}

/// [`run_group`], asking `stop` before each cell (a few milliseconds of work): None when it
/// said stop. A cut-short run never reaches the memo.
pub fn run_group_cancellable(base: &Params, strides: &Strides, cells: &[Cell], stop: protocol::Stop) -> Result<Option<Vec<CellResult>>, ParamError> {
    strides.validate()?;
    let mut out = Vec::with_capacity(cells.len());
    for c in cells {
        if stop() {
            return Ok(None);
        }
        let p = Params { controls: c.controls, ..*base };
        out.push(CellResult::new(*c, &memo::outcome(&p, &Protocol::in_strides(&p, strides))?));
    }
    Ok(Some(out))
}

/// Which cells belong to shard `k` of `n` (1-based): every n-th cell, so that each shard gets
/// a share of the slow low-propulsion cells.
pub fn in_shard(index: usize, shard: Option<(usize, usize)>) -> bool {
    shard.is_none_or(|(k, n)| index % n == k - 1)
}

/// Run a sweep (or one shard of it) on every core. Results come in the sweep's stable order.
/// `progress(done, total)` is called as cells finish.
#[cfg(not(target_arch = "wasm32"))]
pub fn run(spec: &SweepSpec, shard: Option<(usize, usize)>, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<Vec<CellResult>, ParamError> {
    Ok(run_cancellable(spec, shard, progress, protocol::NEVER)?.unwrap_or_default())
}

/// [`run`], polling `stop` once per control tick of every cell: None when it said stop.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_cancellable(
    spec: &SweepSpec,
    shard: Option<(usize, usize)>,
    progress: &(dyn Fn(usize, usize) + Sync),
    stop: protocol::Stop,
) -> Result<Option<Vec<CellResult>>, ParamError> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    spec.validate()?;
    let cells: Vec<Cell> = spec.cells().into_iter().filter(|c| in_shard(c.index, shard)).collect();
    // Groups of cells sharing a warm-up.
    let mut groups: Vec<&[Cell]> = Vec::new();
    let mut start = 0;
    for i in 1..=cells.len() {
        let same = |a: &Cell, b: &Cell| a.controls.propulsion == b.controls.propulsion && a.controls.axial_shift == b.controls.axial_shift;
        if i == cells.len() || !same(&cells[i], &cells[start]) {
            groups.push(&cells[start..i]);
            start = i;
        }
    }
    let total = cells.len();
    let done = AtomicUsize::new(0);
    // Split big groups so that both cores stay busy: each chunk does its own warm-up.
    let chunk = (total / (4 * rayon::current_num_threads().max(1))).clamp(4, 64);
    let chunks: Vec<&[Cell]> = groups.iter().flat_map(|g| g.chunks(chunk)).collect();
    let results: Result<Option<Vec<Vec<CellResult>>>, ParamError> = chunks
        .par_iter()
        .map(|g| {
            let r = run_group_cancellable(&spec.base, &spec.strides, g, stop);
            progress(done.fetch_add(g.len(), Ordering::Relaxed) + g.len(), total);
            r
        })
        .collect();
    Ok(results?.map(|r| r.into_iter().flatten().collect()))
}

/// CSV columns, in order.
pub const CSV_HEADER: &str = "cell,propulsion,bending,lateral_force,lateral_shift,axial_shift,intensity,s,stable,failure,failure_time,speed,straight_speed,curvature,curvature_spread,stride_frequency,duty_LF,duty_RF,duty_LH,duty_RH,duty_ratio_fore,duty_ratio_hind,stride_frequency_LF,stride_frequency_RF,stride_frequency_LH,stride_frequency_RH,strides_LF,strides_RF,strides_LH,strides_RH,gait_locked,straight_curvature,straight_baseline,steady";

fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v}"))
}

/// One CSV row (no newline); numbers in Rust's shortest round-trip form.
pub fn csv_row(r: &CellResult) -> String {
    let c = &r.cell.controls;
    let mut s = String::new();
    let _ = write!(
        s,
        "{},{},{},{},{},{},{},{},{},{},{}",
        r.cell.index,
        c.propulsion,
        c.bending,
        c.lateral_force,
        c.lateral_shift,
        c.axial_shift,
        r.cell.intensity,
        opt(r.cell.s),
        r.stable,
        r.failure.map_or("", |f| failure_name(f)),
        opt(r.failure_time)
    );
    for x in [r.speed, r.straight_speed, r.curvature, r.curvature_spread, r.stride_frequency] {
        let _ = write!(s, ",{}", opt(x));
    }
    for x in r.duty_factors {
        let _ = write!(s, ",{}", opt(x));
    }
    let _ = write!(s, ",{},{}", opt(r.duty_ratio_fore), opt(r.duty_ratio_hind));
    for x in r.stride_frequencies {
        let _ = write!(s, ",{}", opt(x));
    }
    for n in r.strides {
        let _ = write!(s, ",{n}");
    }
    let _ = write!(s, ",{},{},{},{}", r.gait_locked, opt(r.straight_curvature), r.straight_baseline, r.steady);
    s
}

pub fn failure_name(f: FailureReason) -> &'static str {
    match f {
        FailureReason::SupportLost => "support_lost",
        FailureReason::TotalLoadLost => "total_load_lost",
        FailureReason::ComTooLow => "com_too_low",
        FailureReason::DegenerateSupport => "degenerate_support",
        FailureReason::NonFinite => "non_finite",
    }
}

/// The whole CSV text for results (header and a row per result).
pub fn to_csv(results: &[CellResult]) -> String {
    let mut s = String::with_capacity(200 * (results.len() + 1));
    s.push_str(CSV_HEADER);
    s.push('\n');
    for r in results {
        s.push_str(&csv_row(r));
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::protocol;

    fn spec(kind: Kind) -> SweepSpec {
        SweepSpec {
            kind,
            propulsion: vec![330.0, 700.0],
            intensity: vec![0.0, 0.5, 1.0],
            s: vec![0.0, 0.5, 1.0],
            axial_shift: vec![1.0],
            base: Params::default(),
            strides: Strides::default(),
        }
    }

    #[test]
    fn ranges_are_inclusive_and_checked() {
        assert_eq!(parse_range("propulsion", "10:30:3").unwrap(), vec![10.0, 20.0, 30.0]);
        assert_eq!(parse_range("x", "0:1:11").unwrap()[10], 1.0);
        assert_eq!(parse_range("x", "5:5:1").unwrap(), vec![5.0]);
        for bad in ["1:2", "a:2:3", "1:2:0", "1:2:1", "1:2:x", "1:inf:3"] {
            assert!(parse_range("x", bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn pair_cells_follow_the_paper_parameterisation() {
        let cells = spec(Kind::Pair(Strategy::Bending, Strategy::LateralForce)).cells();
        assert_eq!(cells.len(), 2 * 3 * 3);
        // s = 0.5, t = 1: half of each maximum.
        let c = cells.iter().find(|c| c.s == Some(0.5) && c.intensity == 1.0).unwrap();
        assert_eq!((c.controls.bending, c.controls.lateral_force), (1.0, 250.0));
        let c = cells.iter().find(|c| c.s == Some(1.0) && c.intensity == 1.0).unwrap();
        assert_eq!((c.controls.bending, c.controls.lateral_force), (2.0, 0.0));
        assert!(cells.iter().enumerate().all(|(i, c)| c.index == i));
    }

    #[test]
    fn a_group_gives_what_each_run_gives_alone() {
        let s = SweepSpec { intensity: vec![0.0, 100.0, 200.0], ..spec(Kind::Single(Strategy::LateralForce)) };
        let cells: Vec<Cell> = s.cells().into_iter().filter(|c| c.controls.propulsion == 330.0).collect();
        let group = run_group(&s.base, &s.strides, &cells).unwrap();
        for (c, r) in cells.iter().zip(&group) {
            let alone = {
                let p = Params { controls: c.controls, ..s.base };
                protocol::run(&p, &Protocol::for_params(&p)).unwrap()
            };
            assert_eq!(r, &CellResult::new(*c, &alone));
        }
        assert!(group[2].curvature.unwrap() > group[1].curvature.unwrap());
    }

    #[test]
    fn opposed_cells_give_the_second_strategy_the_negative_sign() {
        let s = spec(Kind::Opposed(Strategy::LateralForce, Strategy::LateralShift));
        assert_eq!(s.kind.label(), "lateral-force-vs-lateral-shift");
        let cells = s.cells();
        assert_eq!(cells.len(), 2 * 3 * 3);
        let at = |s: f64, t: f64| cells.iter().find(|c| c.s == Some(s) && c.intensity == t).unwrap().controls;
        let c = at(0.5, 1.0);
        assert_eq!((c.lateral_force, c.lateral_shift), (250.0, -0.495));
        assert_eq!(c.turn_sign(), 1.0);
        let c = at(0.0, 1.0);
        assert_eq!((c.lateral_force, c.lateral_shift), (0.0, -0.99));
        assert_eq!(c.turn_sign(), -1.0);
        // No negative zero: it would print as "-0" in the CSV.
        for c in [at(1.0, 1.0), at(0.5, 0.0)] {
            assert!(c.lateral_shift == 0.0 && c.lateral_shift.is_sign_positive(), "{c:?}");
        }
        assert!(s.validate().is_ok());
        let same = SweepSpec { kind: Kind::Opposed(Strategy::Bending, Strategy::Bending), ..s.clone() };
        assert_eq!(same.validate().unwrap_err().name, "opposed");
        let bad_t = SweepSpec { intensity: vec![0.0, 1.5], ..s.clone() };
        assert_eq!(bad_t.validate().unwrap_err().to_string(), "invalid t = 1.5: valid range is [0, 1]");
        let bad_s = SweepSpec { s: vec![-0.5], ..s };
        assert_eq!(bad_s.validate().unwrap_err().to_string(), "invalid s = -0.5: valid range is [0, 1]");
    }

    #[test]
    fn an_opposed_group_of_either_turn_sign_gives_what_each_run_gives_alone() {
        // t = 0.3 at 850 dyn, a = 0.4 cm: s = 0 is lateral shift alone toward the right (the
        // right-turn stagger and RF as the reference), so one group needs both warm-ups; s = 1 is
        // lateral force alone toward the left. At s = 0.3 (45 dyn against 0.21 cm) the shift
        // wins: the controls' turn sign (from the lateral force) is left, the turn itself right.
        let s = SweepSpec {
            propulsion: vec![850.0],
            intensity: vec![0.3],
            s: vec![0.0, 0.3, 1.0],
            axial_shift: vec![0.4],
            ..spec(Kind::Opposed(Strategy::LateralForce, Strategy::LateralShift))
        };
        let cells = s.cells();
        let group = run_group(&s.base, &s.strides, &cells).unwrap();
        for (c, r) in cells.iter().zip(&group) {
            let p = Params { controls: c.controls, ..s.base };
            let alone = protocol::run(&p, &Protocol::for_params(&p)).unwrap();
            assert_eq!(r, &CellResult::new(*c, &alone), "{:?}", c.controls);
        }
        let k: Vec<f64> = group.iter().map(|r| r.steady_curvature().expect("a steady turn")).collect();
        assert!(k[0] < k[1] && k[1] < 0.0 && k[2] > 0.0, "{k:?}");
        assert_eq!((cells[0].controls.turn_sign(), cells[1].controls.turn_sign()), (-1.0, 1.0));
        // s = 0 is the exact mirror image of lateral shift alone toward the left.
        let left = Controls { lateral_shift: -cells[0].controls.lateral_shift, ..cells[0].controls };
        let p = Params { controls: left, ..s.base };
        let mirror = protocol::run(&p, &Protocol::for_params(&p)).unwrap();
        assert_eq!(group[0].curvature.map(|k| -k), mirror.curvature);
        assert_eq!((group[0].duty_ratio_fore, group[0].duty_ratio_hind), (mirror.duty_ratio_fore, mirror.duty_ratio_hind));
    }
}
