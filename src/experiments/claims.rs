//! The paper's quantitative statements, each run on its grid and judged: `quadturn claims`.
//!
//! Every statement carries the paper's words and where they are, what the model measured and a
//! verdict (`holds`, `partly`, `fails`) by a rule written next to it. The evidence is computed
//! once for all of them: sweeps of the three strategies over propulsion x intensity x axial
//! shift, the three pairs over propulsion x t x s x axial shift (as the paper sweeps them for
//! Fig. 9), straight walks, and a few single runs. Every curvature a statement quotes is a
//! steady turn that holds with a ten times longer settle (`confirm`); the sharpest turns are
//! also refined. The grids are the claims' own (propulsion log-spaced), not the figures'.
//!
//! The readings of the paper's ambiguous points are chosen by how many of these statements they
//! meet (docs/MODEL.md): `evaluate` takes the parameters (and so the readings) to judge.

use crate::experiments::confirm::{self, Confirmed, Setup, Steps};
use crate::experiments::sweep::{self, CellResult, Kind, SweepSpec};
use crate::model::geometry::Limb;
use crate::model::limbs::Transition;
use crate::model::params::{Controls, ParamError, Params};
use crate::model::protocol::{self, Protocol, Strides};
use crate::model::strategy::Strategy;
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;

/// Width of the speed bins (cm/s), as in Figs. 6, 8 and 9.
pub const BIN: f64 = 2.0;
/// The paper's speed bands (cm/s) and the strategy it names best in each.
pub const BANDS: [(f64, f64, Strategy); 3] = [(0.0, 5.0, Strategy::Bending), (5.0, 15.0, Strategy::LateralForce), (15.0, 40.0, Strategy::LateralShift)];
/// The representative axial shift of each strategy (Fig. 7), for the duty ratios of Fig. 10.
pub const REPRESENTATIVE_AXIAL: [f64; 3] = [1.0, 1.0, 0.4];

/// How a statement came out.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Holds,
    Partly,
    Fails,
}

impl Verdict {
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Partly => "partly",
            Verdict::Fails => "fails",
        }
    }

    fn of(full: bool, part: bool) -> Verdict {
        if full {
            Verdict::Holds
        } else if part {
            Verdict::Partly
        } else {
            Verdict::Fails
        }
    }
}

/// One statement of the paper, judged.
#[derive(Clone, Debug, Serialize)]
pub struct Claim {
    /// A short stable name (`ranking`, `synergy`, ...).
    pub id: &'static str,
    /// Where the paper says it.
    pub source: &'static str,
    /// The paper's words.
    pub paper: &'static str,
    /// The rule the verdict follows.
    pub rule: &'static str,
    /// What the model measured, in words and numbers.
    pub measured: String,
    pub verdict: Verdict,
}

/// The grids of a run of the claims.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Grids {
    /// Single strategies: propulsions (dyn, log-spaced), intensities from 0 to the paper's
    /// maximum, axial shifts (cm).
    pub propulsion: Vec<f64>,
    pub intensities: usize,
    pub axial_shift: Vec<f64>,
    /// Pairs: propulsions, values of t, values of s, axial shifts.
    pub pair_propulsion: Vec<f64>,
    pub t: Vec<f64>,
    pub s: Vec<f64>,
    pub pair_axial_shift: Vec<f64>,
    /// Whether the sharpest turns are refined (`confirm::refine`).
    pub refine: bool,
}

/// `n` values from `lo` to `hi`, evenly spaced in the logarithm.
pub fn logspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![lo];
    }
    (0..n).map(|i| if i == n - 1 { hi } else { lo * (hi / lo).powf(i as f64 / (n - 1) as f64) }).collect()
}

impl Grids {
    /// The full grids: 24 propulsions from 30 to 1400 dyn, 21 intensities and Fig. 6's axial
    /// shifts for each strategy; 16 propulsions, 11 values of t and of s (the paper's) and the
    /// axial shifts up to 1.8 cm for each pair.
    pub fn full() -> Grids {
        Grids::with(24)
    }

    /// The full grids with `n` propulsions for the single strategies (and 2n/3 for the pairs).
    pub fn with(n: usize) -> Grids {
        Grids {
            propulsion: logspace(30.0, 1400.0, n),
            intensities: 21,
            axial_shift: vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.5],
            pair_propulsion: logspace(30.0, 1400.0, (2 * n / 3).max(4)),
            t: sweep::linspace(0.0, 1.0, 11),
            s: sweep::linspace(0.0, 1.0, 11),
            pair_axial_shift: vec![0.4, 0.8, 1.0, 1.2, 1.5, 1.8],
            refine: true,
        }
    }

    /// Small grids for a check in under a minute (`tests/claims.rs`): coarser everywhere, and no
    /// refinement; the verdicts that need fine grids can differ from the full run's.
    pub fn quick() -> Grids {
        Grids {
            propulsion: logspace(30.0, 1400.0, 10),
            intensities: 9,
            axial_shift: vec![0.0, 0.4, 1.0, 1.2],
            pair_propulsion: logspace(60.0, 700.0, 6),
            t: sweep::linspace(0.0, 1.0, 5),
            s: vec![0.0, 0.5, 0.75, 1.0],
            pair_axial_shift: vec![1.2, 1.5],
            refine: false,
        }
    }

    fn single(&self, s: Strategy, base: Params) -> SweepSpec {
        SweepSpec {
            kind: Kind::Single(s),
            propulsion: self.propulsion.clone(),
            intensity: sweep::linspace(0.0, s.max(), self.intensities),
            s: vec![],
            axial_shift: self.axial_shift.clone(),
            base,
            strides: Strides::default(),
        }
    }

    fn pair(&self, (p, q): (Strategy, Strategy), base: Params) -> SweepSpec {
        SweepSpec {
            kind: Kind::Pair(p, q),
            propulsion: self.pair_propulsion.clone(),
            intensity: self.t.clone(),
            s: self.s.clone(),
            axial_shift: self.pair_axial_shift.clone(),
            base,
            strides: Strides::default(),
        }
    }
}

/// The pairs of Fig. 9.
pub const PAIRS: [(Strategy, Strategy); 3] =
    [(Strategy::Bending, Strategy::LateralForce), (Strategy::Bending, Strategy::LateralShift), (Strategy::LateralForce, Strategy::LateralShift)];

/// Every statement judged, with what was run.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub claims: Vec<Claim>,
    pub grids: Grids,
    pub params: Params,
    /// Protocol runs computed for it, and its wall time (s).
    pub runs: u64,
    pub seconds: f64,
}

impl Report {
    pub fn count(&self, v: Verdict) -> usize {
        self.claims.iter().filter(|c| c.verdict == v).count()
    }

    pub fn get(&self, id: &str) -> Option<&Claim> {
        self.claims.iter().find(|c| c.id == id)
    }

    /// A Markdown table of the statements (docs/REPRODUCTION.md's summary).
    pub fn markdown(&self) -> String {
        let mut s = String::from("| statement | the paper | this model | verdict |\n| --- | --- | --- | --- |\n");
        for c in &self.claims {
            let _ = writeln!(s, "| `{}` ({}) | \"{}\" | {} | **{}** |", c.id, c.source, c.paper, c.measured.replace('|', "/"), c.verdict.word());
        }
        let _ = writeln!(
            s,
            "\n{} statements: {} hold, {} partly, {} fail.",
            self.claims.len(),
            self.count(Verdict::Holds),
            self.count(Verdict::Partly),
            self.count(Verdict::Fails)
        );
        s
    }

    /// The readable summary `quadturn claims` prints.
    pub fn text(&self) -> String {
        let mut s = String::new();
        for c in &self.claims {
            let _ = writeln!(s, "[{}] {} ({})\n  paper: \"{}\"\n  rule: {}\n  model: {}\n", c.verdict.word(), c.id, c.source, c.paper, c.rule, c.measured);
        }
        let _ = writeln!(
            s,
            "{} statements: {} hold, {} partly, {} fail ({} runs, {:.1} s)",
            self.claims.len(),
            self.count(Verdict::Holds),
            self.count(Verdict::Partly),
            self.count(Verdict::Fails),
            self.runs,
            self.seconds
        );
        s
    }
}

/// The centre of a measured speed's bin (cm/s).
fn bin_centre(v: f64) -> f64 {
    ((v / BIN).floor() + 0.5) * BIN
}

/// Whether a cell's measured speed falls in a band, by the centre of its bin.
pub fn in_band(c: &CellResult, (lo, hi): (f64, f64)) -> bool {
    c.speed.is_some_and(|v| {
        let centre = bin_centre(v);
        centre >= lo && centre < hi
    })
}

/// A confirmed turn: its curvature as swept, its speed and controls.
#[derive(Clone, Copy, Debug)]
struct Turn {
    curvature: f64,
    speed: f64,
    controls: Controls,
    s: Option<f64>,
}

impl Turn {
    fn of(c: &CellResult) -> Turn {
        Turn {
            curvature: c.steady_curvature().unwrap_or(0.0),
            speed: c.speed.unwrap_or(0.0),
            controls: c.cell.controls,
            s: c.cell.s,
        }
    }

    fn describe(&self) -> String {
        let c = &self.controls;
        let mut parts = vec![format!("F0 {:.0} dyn", c.propulsion)];
        if c.bending != 0.0 {
            parts.push(format!("bending {:.2} rad", c.bending));
        }
        if c.lateral_force != 0.0 {
            parts.push(format!("lateral force {:.0} dyn", c.lateral_force));
        }
        if c.lateral_shift != 0.0 {
            parts.push(format!("lateral shift {:.2} cm", c.lateral_shift));
        }
        parts.push(format!("a {:.2} cm", c.axial_shift));
        if let Some(w) = self.s {
            parts.push(format!("s {w:.2}"));
        }
        format!("{:.3} /cm at {:.1} cm/s ({})", self.curvature, self.speed, parts.join(", "))
    }
}

/// The largest of some turns.
fn sharpest(turns: impl Iterator<Item = Turn>) -> Option<Turn> {
    turns.max_by(|a, b| a.curvature.total_cmp(&b.curvature))
}

/// What the statements are judged on.
struct Evidence {
    setup: Setup,
    singles: Vec<(SweepSpec, Vec<CellResult>)>,
    /// Per strategy: the envelope (bin centre, confirmed turn) over every axial shift.
    envelopes: Vec<Vec<(f64, Turn)>>,
    /// Per pair: the envelope over every s, t and axial shift.
    pair_envelopes: Vec<Vec<(f64, Turn)>>,
    /// Per strategy: its sharpest confirmed turn with an axial shift, at any speed (refined if
    /// the grids say so).
    best: Vec<Option<Turn>>,
    /// Per strategy: its sharpest confirmed turn without axial shift.
    no_shift: Vec<Option<Turn>>,
    /// Per strategy and axial shift of the grid: the sharpest confirmed turn in the strategy's
    /// own band.
    per_axial: Vec<Vec<(f64, Option<Turn>)>>,
    /// Per pair: the envelope's peak (refined if the grids say so), and bending + lateral
    /// force's peak below 5 cm/s.
    pair_peaks: Vec<Option<Turn>>,
    pair_low_peak: Option<Turn>,
}

type Job<'a> = Box<dyn Fn() -> Result<Option<Turn>, ParamError> + Sync + 'a>;

fn refined_or_best(
    setup: &Setup,
    spec: &SweepSpec,
    cells: &[CellResult],
    refine: bool,
    keep: &(dyn Fn(&CellResult) -> bool + Sync),
) -> Result<Option<Turn>, ParamError> {
    if refine {
        let steps: Steps = confirm::steps_of(spec, true);
        let m: Option<Confirmed> = confirm::refine(spec.kind, setup, cells, steps, keep)?;
        Ok(m.map(|m| Turn::of(&m.best)))
    } else {
        let (found, _) = confirm::best_holding(setup, cells.iter().filter(|c| keep(c)))?;
        Ok(found.map(|(c, _)| Turn::of(c)))
    }
}

fn envelope_of(setup: &Setup, cells: &[CellResult]) -> Result<Vec<(f64, Turn)>, ParamError> {
    let refs: Vec<&CellResult> = cells.iter().collect();
    Ok(confirm::envelope(setup, &refs, BIN)?.into_iter().map(|p| (p.speed, Turn::of(p.cell))).collect())
}

fn gather(base: &Params, grids: &Grids, progress: &(dyn Fn(&str) + Sync)) -> Result<Evidence, ParamError> {
    let setup = Setup { base: *base, strides: Strides::default() };
    let mut singles = Vec::new();
    for s in Strategy::ALL {
        progress(&format!("sweeping {}", s.name()));
        let spec = grids.single(s, *base);
        let cells = sweep::run(&spec, None, &|_, _| {})?;
        singles.push((spec, cells));
    }
    let mut pairs = Vec::new();
    for pair in PAIRS {
        let spec = grids.pair(pair, *base);
        progress(&format!("sweeping {}", spec.kind.label()));
        let cells = sweep::run(&spec, None, &|_, _| {})?;
        pairs.push((spec, cells));
    }
    progress("confirming envelopes");
    let envelopes = singles.iter().map(|(_, c)| envelope_of(&setup, c)).collect::<Result<Vec<_>, _>>()?;
    let pair_envelopes = pairs.iter().map(|(_, c)| envelope_of(&setup, c)).collect::<Result<Vec<_>, _>>()?;
    progress("confirming maxima");
    let shifted = |c: &CellResult| c.cell.controls.axial_shift > 0.0;
    let unshifted = |c: &CellResult| c.cell.controls.axial_shift == 0.0;
    let low = |c: &CellResult| in_band(c, (0.0, 5.0));
    let results: Vec<Option<Turn>> = {
        let mut jobs: Vec<Job> = Vec::new();
        for (spec, cells) in &singles {
            jobs.push(Box::new(move || refined_or_best(&setup, spec, cells, grids.refine, &shifted)));
        }
        for (spec, cells) in &singles {
            jobs.push(Box::new(move || refined_or_best(&setup, spec, cells, false, &unshifted)));
        }
        for (i, (_, cells)) in singles.iter().enumerate() {
            let own = (BANDS[i].0, BANDS[i].1);
            for &a in &grids.axial_shift {
                jobs.push(Box::new(move || {
                    let (found, _) = confirm::best_holding(&setup, cells.iter().filter(|c| c.cell.controls.axial_shift == a && in_band(c, own)))?;
                    Ok(found.map(|(c, _)| Turn::of(c)))
                }));
            }
        }
        for (spec, cells) in &pairs {
            jobs.push(Box::new(move || refined_or_best(&setup, spec, cells, grids.refine, &|_| true)));
        }
        let (spec, cells) = &pairs[0];
        jobs.push(Box::new(move || refined_or_best(&setup, spec, cells, grids.refine, &low)));
        jobs.par_iter().map(|j| j()).collect::<Result<_, _>>()?
    };
    let mut it = results.into_iter();
    let mut take = |n: usize| -> Vec<Option<Turn>> { it.by_ref().take(n).collect() };
    let best = take(3);
    let no_shift = take(3);
    let per_axial = (0..3).map(|_| grids.axial_shift.iter().copied().zip(take(grids.axial_shift.len())).collect()).collect();
    let pair_peaks = take(3);
    let pair_low_peak = take(1).into_iter().next().flatten();
    Ok(Evidence { setup, singles, envelopes, pair_envelopes, best, no_shift, per_axial, pair_peaks, pair_low_peak })
}

/// The best strategy (index) and its curvature in each bin, from the envelopes.
fn winners(e: &Evidence) -> Vec<(f64, usize, f64)> {
    let mut centres: Vec<f64> = e.envelopes.iter().flat_map(|env| env.iter().map(|p| p.0)).collect();
    centres.sort_by(f64::total_cmp);
    centres.dedup();
    centres
        .into_iter()
        .filter_map(|v| {
            let ks: Vec<f64> = e.envelopes.iter().map(|env| env.iter().find(|p| p.0 == v).map_or(0.0, |p| p.1.curvature)).collect();
            let (i, k) = ks.iter().copied().enumerate().max_by(|a, b| a.1.total_cmp(&b.1))?;
            Some((v, i, k))
        })
        .collect()
}

fn at(env: &[(f64, Turn)], v: f64) -> f64 {
    env.iter().find(|p| p.0 == v).map_or(0.0, |p| p.1.curvature)
}

fn fmt_k(t: &Option<Turn>) -> String {
    t.map_or("no steady turn that holds".into(), |t| t.describe())
}

/// Medians of `values` in `n` groups by curvature (turns sorted by curvature).
fn medians_by_curvature(mut turns: Vec<(f64, f64)>, n: usize) -> Vec<(f64, f64)> {
    turns.sort_by(|a, b| a.0.total_cmp(&b.0));
    let size = turns.len() / n;
    if size == 0 {
        return Vec::new();
    }
    (0..n)
        .map(|g| {
            let part = &turns[g * size..if g == n - 1 { turns.len() } else { (g + 1) * size }];
            let mut v: Vec<f64> = part.iter().map(|x| x.1).collect();
            v.sort_by(f64::total_cmp);
            (part[part.len() / 2].0, v[v.len() / 2])
        })
        .collect()
}

/// Fraction of the inner hindlimb's swing time that overlaps the inner forelimb's swing, over
/// the measured window of a run (left turn: LH and LF).
fn swing_overlap(p: &Params) -> Result<Option<f64>, ParamError> {
    let proto = Protocol::for_params(p);
    let o = protocol::run(p, &proto)?;
    if !o.steady {
        return Ok(None);
    }
    let (t0, t1) = (proto.measure_start(), proto.total());
    let swings = |limb: Limb| -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let mut lift: Option<f64> = None;
        for e in o.footfalls.iter().filter(|e| e.limb == limb) {
            match e.kind {
                Transition::Touchdown => {
                    if let Some(l) = lift.take() {
                        if l >= t0 && e.t <= t1 {
                            out.push((l, e.t));
                        }
                    }
                }
                _ => lift = Some(e.t),
            }
        }
        out
    };
    let (hind, fore) = (swings(Limb::LH), swings(Limb::LF));
    let total: f64 = hind.iter().map(|(a, b)| b - a).sum();
    let shared: f64 = hind.iter().map(|&(a, b)| fore.iter().map(|&(c, d)| (b.min(d) - a.max(c)).max(0.0)).sum::<f64>()).sum();
    Ok((total > 0.0).then(|| shared / total))
}

fn judge(e: &Evidence) -> Result<Vec<Claim>, ParamError> {
    let mut out = Vec::new();
    let names = ["bending", "lateral force", "lateral shift"];
    let win = winners(e);
    // 1-3: the speed bands.
    for (b, (lo, hi, s)) in BANDS.iter().enumerate() {
        let i = Strategy::ALL.iter().position(|x| x == s).unwrap_or(0);
        let bins: Vec<&(f64, usize, f64)> = win.iter().filter(|w| w.0 >= *lo && w.0 < *hi && w.2 > 0.0).collect();
        let won = bins.iter().filter(|w| w.1 == i).count();
        let lost: Vec<String> = bins.iter().filter(|w| w.1 != i).map(|w| format!("{:.0} cm/s: {}", w.0, names[w.1])).collect();
        let (id, source, paper) = [
            ("bending-low-speed", "Results, Figs. 7A and 8", "body bending allows sharp turns at low speeds"),
            ("lateral-force-medium-speed", "Results, Figs. 7B and 8", "lateral force is most effective at medium speeds"),
            ("lateral-shift-high-speed", "Results, Figs. 7C and 8", "lateral shifting performs best at higher speeds"),
        ][b];
        out.push(Claim {
            id,
            source,
            paper,
            rule: "the strategy has the sharpest confirmed turn in every 2 cm/s bin of its band (holds), in most of them (partly)",
            measured: format!(
                "{} wins {won} of {} bins in {lo}-{hi} cm/s{}",
                names[i],
                bins.len(),
                if lost.is_empty() { String::new() } else { format!(" (others: {})", lost.join(", ")) }
            ),
            verdict: Verdict::of(!bins.is_empty() && won == bins.len(), 2 * won > bins.len()),
        });
    }
    // The switch to lateral shift: from which bin on it is never beaten by lateral force.
    let switch = {
        // Bins are centred on odd speeds (`bin_centre`); the paper's band ends at 40 cm/s.
        let fast: Vec<&(f64, usize, f64)> = win.iter().filter(|w| w.0 >= 11.0 && w.0 < 40.0 && w.2 > 0.0).collect();
        let mut from = None;
        for w in fast.iter().rev() {
            if at(&e.envelopes[2], w.0) >= at(&e.envelopes[1], w.0) && at(&e.envelopes[2], w.0) > 0.0 {
                from = Some(w.0);
            } else {
                break;
            }
        }
        from
    };
    out.push(Claim {
        id: "switch-at-15",
        source: "Results, Fig. 7C",
        paper: "shifting the optimal turning capability from intermediate speeds to higher speeds (15–40 cm/s)",
        rule: "lateral shift turns at least as sharply as lateral force in every 2 cm/s bin below 40 cm/s from the 16-18 cm/s bin (centre 17, the first wholly above 15) up (holds), from the 20-22 bin up (partly)",
        measured: match switch {
            Some(v) => format!(
                "lateral shift at least lateral force from the bin centred at {v:.0} cm/s up; at 15 cm/s {:.3} against {:.3} /cm, at 17 cm/s {:.3} against {:.3}",
                at(&e.envelopes[2], 15.0),
                at(&e.envelopes[1], 15.0),
                at(&e.envelopes[2], 17.0),
                at(&e.envelopes[1], 17.0)
            ),
            None => "lateral force beats lateral shift in the fastest bin below 40 cm/s".into(),
        },
        verdict: Verdict::of(switch.is_some_and(|v| v <= 17.0), switch.is_some_and(|v| v <= 21.0)),
    });
    // The ranking.
    let best: Vec<f64> = e.best.iter().map(|t| t.map_or(0.0, |t| t.curvature)).collect();
    out.push(Claim {
        id: "ranking",
        source: "Results, Fig. 7B; Fig. 8",
        paper: "With the axial shift applied, this strategy [lateral force] is capable of generating the highest maximum curvatures of all three methods",
        rule: "lateral force's sharpest confirmed turn with axial shift is at least each other strategy's (holds), at least 90% of the sharpest (partly)",
        measured: format!("sharpest with axial shift: bending {}; lateral force {}; lateral shift {}", fmt_k(&e.best[0]), fmt_k(&e.best[1]), fmt_k(&e.best[2])),
        verdict: Verdict::of(best[1] > 0.0 && best[1] >= best[0] && best[1] >= best[2], best[1] >= 0.9 * best[0].max(best[2])),
    });
    out.push(Claim {
        id: "lateral-force-at-medium-speed",
        source: "Results, Fig. 7B",
        paper: "the axial shift facilitates turning primarily at medium speeds (5–15 cm/s)",
        rule: "lateral force's sharpest confirmed turn with axial shift lies at 5-15 cm/s (holds), at 4-17 cm/s (partly)",
        measured: fmt_k(&e.best[1]),
        verdict: e.best[1].map_or(Verdict::Fails, |t| Verdict::of((5.0..15.0).contains(&t.speed), (4.0..17.0).contains(&t.speed))),
    });
    // Without axial shift.
    let no: Vec<f64> = e.no_shift.iter().map(|t| t.map_or(0.0, |t| t.curvature)).collect();
    let low_share = (0..3).filter(|&i| no[i] < 0.5 * best[i].max(1e-9)).count();
    out.push(Claim {
        id: "no-shift-no-sharp-turns",
        source: "Results, Fig. 5",
        paper: "none of the turning strategies yield high curvatures when the limbs are set to their default position",
        rule: "without axial shift each strategy's sharpest confirmed turn is under half of its sharpest with it (holds for all three, partly for two)",
        measured: format!(
            "without axial shift: bending {:.3}, lateral force {:.3}, lateral shift {:.3} /cm; with it {:.3}, {:.3}, {:.3}",
            no[0], no[1], no[2], best[0], best[1], best[2]
        ),
        verdict: Verdict::of(low_share == 3, low_share == 2),
    });
    let bending_low_a0: Vec<&CellResult> = e.singles[0]
        .1
        .iter()
        .filter(|c| c.cell.controls.axial_shift == 0.0 && in_band(c, (0.0, 5.0)) && c.steady_curvature().is_some_and(|k| k > 0.0))
        .collect();
    let stable_low_a0 = e.singles[0]
        .1
        .iter()
        .filter(|c| c.cell.controls.axial_shift == 0.0 && c.stable && c.cell.controls.propulsion * crate::experiments::panels::SPEED_PER_DYN < 5.0)
        .count();
    out.push(Claim {
        id: "bending-needs-axial-shift",
        source: "Results, Figs. 5A and 7A",
        paper: "Without this shift, body bending is ineffective at slow speeds due to instability",
        rule: "without axial shift bending has no steady turn below 5 cm/s (holds); only a few, under 0.05 /cm (partly)",
        measured: format!(
            "{} steady bending turns below 5 cm/s without axial shift; {stable_low_a0} stable cells below 5 cm/s of straight-walking speed",
            bending_low_a0.len()
        ),
        verdict: Verdict::of(bending_low_a0.is_empty(), bending_low_a0.iter().all(|c| c.steady_curvature().unwrap_or(0.0) < 0.05)),
    });
    // Axial-shift optima.
    let profile =
        |i: usize| -> String { e.per_axial[i].iter().map(|(a, t)| format!("{a}: {:.3}", t.map_or(0.0, |t| t.curvature))).collect::<Vec<_>>().join(", ") };
    let best_a = |i: usize| -> (f64, f64) {
        e.per_axial[i].iter().map(|(a, t)| (*a, t.map_or(0.0, |t| t.curvature))).max_by(|x, y| x.1.total_cmp(&y.1)).unwrap_or((0.0, 0.0))
    };
    let value_at = |i: usize, a: f64| e.per_axial[i].iter().find(|x| x.0 == a).map_or(0.0, |x| x.1.map_or(0.0, |t| t.curvature));
    let (a_b, k_b) = best_a(0);
    out.push(Claim {
        id: "bending-saturates-near-1cm",
        source: "Results, Fig. 6A",
        paper: "The performance benefits for this strategy increase with the magnitude of the shift up to a saturation point of approximately 1 cm",
        rule: "bending's sharpest turn below 5 cm/s, per axial shift, peaks at 0.8-1.2 cm and is within 10% of that at 1 cm (holds); peaks at 0.6-1.5 cm (partly)",
        measured: format!("by axial shift (cm: 1/cm) {}; best at {a_b} cm", profile(0)),
        verdict: Verdict::of((0.8..=1.2).contains(&a_b) && value_at(0, 1.0) >= 0.9 * k_b, (0.6..=1.5).contains(&a_b)),
    });
    let (a_f, k_f) = best_a(1);
    let beyond = e.per_axial[1].iter().filter(|x| x.0 > 1.0).map(|x| x.1.map_or(0.0, |t| t.curvature)).fold(0.0, f64::max);
    out.push(Claim {
        id: "lateral-force-saturates-near-1cm",
        source: "Results, Fig. 6B",
        paper: "the efficiency gains for lateral force saturate at an axial shift of approximately 1 cm, ... beyond which no further improvement in curvature is observed",
        rule: "lateral force's sharpest turn at 5-15 cm/s at 1 cm is within 10% of its best over all axial shifts and beyond 1 cm never more than 10% above it (holds); its best lies at 0.8-1.5 cm (partly)",
        measured: format!("by axial shift (cm: 1/cm) {}; best at {a_f} cm", profile(1)),
        verdict: Verdict::of(value_at(1, 1.0) >= 0.9 * k_f && beyond <= 1.1 * value_at(1, 1.0), (0.8..=1.5).contains(&a_f)),
    });
    let (a_s, _) = best_a(2);
    out.push(Claim {
        id: "lateral-shift-peaks-near-0.4cm",
        source: "Results, Fig. 6C",
        paper: "the turning curvature maximizes at approximately 0.4 cm of axial shift",
        rule: "lateral shift's sharpest turn at 15-40 cm/s, per axial shift, is best at 0.3-0.5 cm (holds), at 0.2-0.6 cm (partly)",
        measured: format!("by axial shift (cm: 1/cm) {}; best at {a_s} cm", profile(2)),
        verdict: Verdict::of((0.3..=0.5).contains(&a_s), (0.2..=0.6).contains(&a_s)),
    });
    // Pairs.
    let single_low = |i: usize| e.envelopes[i].iter().filter(|p| p.0 < 5.0).map(|p| p.1.curvature).fold(0.0, f64::max);
    let best_single_low = single_low(0).max(single_low(1)).max(single_low(2)).max(e.best[0].filter(|t| t.speed < 5.0).map_or(0.0, |t| t.curvature));
    let pair_low = e.pair_low_peak.map_or(0.0, |t| t.curvature);
    let peaks: Vec<f64> = e.pair_peaks.iter().map(|t| t.map_or(0.0, |t| t.curvature)).collect();
    let best_single = best.iter().copied().fold(0.0, f64::max);
    out.push(Claim {
        id: "synergy",
        source: "Results, Fig. 9A; Discussion",
        paper: "the two strategies work together to reach substantially higher turning curvatures than what either method can achieve on its own, pushing the model's maneuverability to a new peak level at low speed",
        rule: "bending + lateral force's sharpest confirmed turn below 5 cm/s is more than 1.1x any single strategy's below 5 cm/s, and its peak is the sharpest turn of all (holds); only the first (partly)",
        measured: format!(
            "pair below 5 cm/s {}; best single below 5 cm/s {best_single_low:.3} /cm (x{:.2}); pair peak {} against the best single {best_single:.3}",
            fmt_k(&e.pair_low_peak),
            pair_low / best_single_low.max(1e-9),
            fmt_k(&e.pair_peaks[0])
        ),
        verdict: Verdict::of(pair_low > 1.1 * best_single_low && peaks[0] >= peaks[1].max(peaks[2]).max(best_single), pair_low > 1.1 * best_single_low),
    });
    let span = |env: &[(f64, Turn)], level: f64| env.iter().filter(|p| p.1.curvature >= level).count();
    let level = 0.1;
    let wider = span(&e.pair_envelopes[1], level) > span(&e.envelopes[0], level).max(span(&e.envelopes[2], level));
    let not_sharper = peaks[1] <= 1.05 * best[0].max(best[2]);
    out.push(Claim {
        id: "bending-lateral-shift-range",
        source: "Results, Fig. 9B",
        paper: "combining body bending and lateral shift does not make the turns any sharper (i.e., increase maximal curvature). Instead, this pairing helps the model produce higher curvatures over a wider range of speeds",
        rule: "the pair's peak is within 5% of the better single's at most, and its envelope reaches 0.1 /cm in more speed bins than either single's (holds); one of the two (partly)",
        measured: format!(
            "peak {:.3} against bending {:.3} and lateral shift {:.3}; bins at or above 0.1 /cm: pair {}, bending {}, lateral shift {}",
            peaks[1],
            best[0],
            best[2],
            span(&e.pair_envelopes[1], level),
            span(&e.envelopes[0], level),
            span(&e.envelopes[2], level)
        ),
        verdict: Verdict::of(not_sharper && wider, not_sharper || wider),
    });
    let bridges =
        e.pair_envelopes[2].iter().filter(|p| p.0 >= 11.0 && p.0 <= 21.0 && p.1.curvature >= at(&e.envelopes[1], p.0).max(at(&e.envelopes[2], p.0))).count();
    let transition = e.pair_envelopes[2].iter().filter(|p| p.0 >= 11.0 && p.0 <= 21.0).count();
    let capped = peaks[2] <= 1.05 * best[1].max(best[2]);
    out.push(Claim {
        id: "lateral-force-lateral-shift-bridge",
        source: "Results, Fig. 9C",
        paper: "the interaction between lateral force and lateral shift mostly serves to bridge the gaps between the two strategies ... the upper envelope across the explored pairwise combinations does not exceed the best individual-strategy limits",
        rule: "the pair's peak is within 5% of the better single's at most, and at 11-21 cm/s its envelope is at least both singles' in most bins (holds); one of the two (partly)",
        measured: format!("peak {:.3} against lateral force {:.3} and lateral shift {:.3}; at least both singles in {bridges} of {transition} bins at 11-21 cm/s", peaks[2], best[1], best[2]),
        verdict: Verdict::of(capped && 2 * bridges > transition, capped || 2 * bridges > transition),
    });
    // The scale.
    let all = sharpest(e.best.iter().flatten().copied().chain(e.pair_peaks.iter().flatten().copied()).chain(e.pair_low_peak));
    let top = all.map_or(0.0, |t| t.curvature);
    out.push(Claim {
        id: "scale",
        source: "Discussion",
        paper: "the highest curvatures produced by the model reach approximately 0.3–0.35/cm",
        rule: "the sharpest confirmed turn of all lies in 0.27-0.40 /cm (holds), in 0.2-0.5 (partly)",
        measured: format!("sharpest: {}", fmt_k(&all)),
        verdict: Verdict::of((0.27..=0.40).contains(&top), (0.2..=0.5).contains(&top)),
    });
    // Fig. 10: duty-factor ratios of the steady turns at each strategy's representative shift.
    let turns = |i: usize| -> Vec<(f64, f64, f64)> {
        e.singles[i]
            .1
            .iter()
            .filter(|c| c.cell.controls.axial_shift == REPRESENTATIVE_AXIAL[i])
            .filter_map(|c| Some((c.steady_curvature()?, c.duty_ratio_fore?, c.duty_ratio_hind?)))
            .filter(|t| t.0 > 0.002)
            .collect()
    };
    let fore_ok: Vec<(usize, usize, bool)> = (0..3)
        .map(|i| {
            let t = turns(i);
            let m = medians_by_curvature(t.iter().map(|x| (x.0, x.1)).collect(), 3);
            (t.iter().filter(|x| x.1 > 1.0).count(), t.len(), m.len() == 3 && m[2].1 > m[0].1)
        })
        .collect();
    out.push(Claim {
        id: "forelimb-ratio",
        source: "Results, Fig. 10",
        paper: "Across all three turning strategies ... the forelimbs exhibit a progressive, linear increase in duty factor asymmetry as the turn becomes sharper",
        rule: "in every strategy the inner/outer forelimb ratio is above 1 in every steady turn and its median rises from the gentlest to the sharpest third (holds); above 1 in 95% (partly)",
        measured: fore_ok.iter().enumerate().map(|(i, (a, n, r))| format!("{}: above 1 in {a} of {n}, {}", names[i], if *r { "rising" } else { "not rising" })).collect::<Vec<_>>().join("; "),
        verdict: Verdict::of(fore_ok.iter().all(|(a, n, r)| *n > 0 && a == n && *r), fore_ok.iter().all(|(a, n, _)| *n > 0 && 20 * a >= 19 * n)),
    });
    let hind = |i: usize| medians_by_curvature(turns(i).iter().map(|x| (x.0, x.2)).collect(), 4);
    let show = |m: &[(f64, f64)]| m.iter().map(|(k, r)| format!("{r:.2} at {k:.3}")).collect::<Vec<_>>().join(", ");
    let hb = hind(0);
    out.push(Claim {
        id: "hindlimb-ratio-bending",
        source: "Results, Fig. 10A",
        paper: "In the body bending strategy, hindlimb asymmetry develops in the opposite direction, with the inner limb duty factor decreasing relative to the outer limb as curvature increases",
        rule: "bending's hindlimb ratio (medians by quarter of curvature) is below 1 and falls from the first quarter to the last (holds); below 1 (partly)",
        measured: format!("hindlimb ratio medians (ratio at curvature /cm): {}", show(&hb)),
        verdict: Verdict::of(hb.len() == 4 && hb.iter().all(|x| x.1 < 1.0) && hb[3].1 < hb[0].1, !hb.is_empty() && hb.iter().all(|x| x.1 < 1.0)),
    });
    let hf = hind(1);
    let dip = hf.iter().enumerate().min_by(|a, b| a.1 .1.total_cmp(&b.1 .1)).map_or(0, |x| x.0);
    out.push(Claim {
        id: "hindlimb-ratio-lateral-force",
        source: "Results, Fig. 10B",
        paper: "The lateral force strategy shows a non-monotonic pattern: hindlimb asymmetry initially tracks with body bending at low curvatures but reverses trend as the turn tightens",
        rule: "lateral force's hindlimb ratio (medians by quarter of curvature) first falls below 1, then rises: its lowest median is neither the first nor the last (holds); it falls below 1 (partly)",
        measured: format!("hindlimb ratio medians: {}", show(&hf)),
        verdict: Verdict::of(hf.len() == 4 && dip > 0 && dip < 3 && hf[dip].1 < 1.0, hf.iter().any(|x| x.1 < 1.0)),
    });
    let ls = turns(2);
    let hs = hind(2);
    let sharpest_ls = ls.iter().copied().max_by(|a, b| a.0.total_cmp(&b.0));
    let exceeds = sharpest_ls.is_some_and(|(_, f, h)| (h - 1.0).abs() > (f - 1.0).abs());
    out.push(Claim {
        id: "hindlimb-ratio-lateral-shift",
        source: "Results, Fig. 10C",
        paper: "the lateral shift strategy produces a sharp, distinct reversal; while it initially resembles the other strategies, at higher curvatures the hindlimb asymmetry spikes dramatically, eventually exceeding the magnitude of asymmetry observed in the forelimbs",
        rule: "at lateral shift's sharpest steady turn the hindlimb ratio's distance from 1 exceeds the forelimb's, and at the gentlest quarter the hindlimb ratio is below 1 like the others' (holds); the first (partly)",
        measured: format!(
            "hindlimb ratio medians: {}; at the sharpest ({:.3} /cm) fore {:.2}, hind {:.2}",
            show(&hs),
            sharpest_ls.map_or(0.0, |x| x.0),
            sharpest_ls.map_or(0.0, |x| x.1),
            sharpest_ls.map_or(0.0, |x| x.2)
        ),
        verdict: Verdict::of(exceeds && hs.first().is_some_and(|x| x.1 < 1.0), exceeds),
    });
    // Fig. 11: the inner swings' overlap under strong lateral shift, against bending and lateral
    // force at their sharpest steady turns at the representative shift.
    let sharpest_at = |i: usize| -> Option<Controls> {
        e.singles[i]
            .1
            .iter()
            .filter(|c| c.cell.controls.axial_shift == REPRESENTATIVE_AXIAL[i])
            .filter(|c| c.steady_curvature().is_some_and(|k| k > 0.0))
            .max_by(|a, b| a.steady_curvature().unwrap_or(0.0).total_cmp(&b.steady_curvature().unwrap_or(0.0)))
            .map(|c| c.cell.controls)
    };
    let overlaps: Vec<Option<f64>> = (0..3)
        .map(|i| match sharpest_at(i) {
            Some(c) => swing_overlap(&Params { controls: c, ..e.setup.base }),
            None => Ok(None),
        })
        .collect::<Result<_, _>>()?;
    let ov = |i: usize| overlaps[i].unwrap_or(0.0);
    out.push(Claim {
        id: "lateral-shift-swing-overlap",
        source: "Results, Fig. 11D",
        paper: "the high-curvature lateral-shift condition produces a substantial overlap between the swing phases of the inner HL and inner FL",
        rule: "at lateral shift's sharpest steady turn (a = 0.4 cm) at least 20% of the inner hind swing overlaps the inner fore swing, more than under bending and lateral force (holds); 10% (partly)",
        measured: format!("inner swings' overlap at each strategy's sharpest steady turn: bending {:.0}%, lateral force {:.0}%, lateral shift {:.0}%", 100.0 * ov(0), 100.0 * ov(1), 100.0 * ov(2)),
        verdict: Verdict::of(ov(2) >= 0.2 && ov(2) > ov(0).max(ov(1)), ov(2) >= 0.1),
    });
    // Straight walking.
    let straight_cells: Vec<&CellResult> = e.singles[1].1.iter().filter(|c| c.cell.intensity == 0.0 && c.stable).collect();
    let straight_ok = straight_cells.iter().filter(|c| c.straight_baseline).count();
    let circling: Vec<String> = straight_cells
        .iter()
        .filter(|c| !c.straight_baseline)
        .map(|c| format!("F0 {:.0}, a {}", c.cell.controls.propulsion, c.cell.controls.axial_shift))
        .collect();
    out.push(Claim {
        id: "straight-baseline",
        source: "Model description",
        paper: "In its baseline configuration, without intentional asymmetries, the model produces stable, symmetrical gaits that result in straight-line locomotion",
        rule: "every stable straight walk of the grid is locked 1:1 and within 1e-4 /cm of straight (holds); 90% of them (partly)",
        measured: format!(
            "{straight_ok} of {} stable straight walks are straight and locked{}",
            straight_cells.len(),
            if circling.is_empty() { String::new() } else { format!("; not: {}", circling.join("; ")) }
        ),
        verdict: Verdict::of(straight_ok == straight_cells.len(), 10 * straight_ok >= 9 * straight_cells.len()),
    });
    out.push(coordination(&e.setup.base)?);
    out.push(cadence(&e.setup.base)?);
    // Stride control widens what is stable.
    let widened = (0..3)
        .filter(|&i| {
            let steady = |a0: bool| {
                e.singles[i].1.iter().filter(|c| (c.cell.controls.axial_shift == 0.0) == a0 && c.steady_curvature().is_some_and(|k| k > 0.0)).count()
            };
            steady(false) > steady(true) && best[i] > no[i]
        })
        .count();
    out.push(Claim {
        id: "stride-control-widens",
        source: "Results",
        paper: "the addition of stride control significantly expands the range of velocities and curvatures available for stable locomotion",
        rule: "for every strategy, the grid's axial shifts give more steady turns and a sharper confirmed turn than no axial shift (holds); for two (partly)",
        measured: format!("{widened} of 3 strategies"),
        verdict: Verdict::of(widened == 3, widened == 2),
    });
    out.push(mirror(&e.setup.base, &e.best)?);
    Ok(out)
}

/// A locked gait's duty factors and phase lags, by limb.
type GaitFigures = ([f64; 4], [f64; 4]);

/// Fore-hind coordination in straight walking under axial shift (Methods, Axial shift).
fn coordination(base: &Params) -> Result<Claim, ParamError> {
    let run = |f0: f64, a: f64| -> Result<Option<GaitFigures>, ParamError> {
        let p = Params { controls: Controls { propulsion: f0, axial_shift: a, ..Controls::default() }, ..*base };
        let o = protocol::run(&p, &Protocol::for_params(&p))?;
        Ok((o.stable && o.gait_locked)
            .then(|| (o.duty_factors.to_array().map(|x| x.unwrap_or(f64::NAN)), o.phase_lags.to_array().map(|x| x.unwrap_or(f64::NAN)))))
    };
    let (mut worst, mut n) = (0.0_f64, 0);
    for f0 in [250.0, 330.0, 500.0, 700.0, 1000.0, 1350.0] {
        if let (Some((d0, l0)), Some((d1, l1))) = (run(f0, 0.0)?, run(f0, 1.0)?) {
            n += 1;
            for k in [d1[0] - d0[0], d1[2] - d0[2], l1[1] - l0[1], l1[2] - l0[2], l1[3] - l0[3]] {
                worst = worst.max(k.abs());
            }
        }
    }
    Ok(Claim {
        id: "fore-hind-coordination",
        source: "Methods, Axial shift; Results",
        paper: "Reducing the allowable forelimb stance excursion helps preserve fore-hind temporal coordination under axial shift",
        rule: "straight walking at a = 1 cm keeps the fore and hind duty factors and the phase lags within 0.03 of a = 0 at 7-40 cm/s (holds), within 0.06 (partly)",
        measured: format!("largest change over {n} speeds: {worst:.3}"),
        verdict: Verdict::of(n > 0 && worst <= 0.03, n > 0 && worst <= 0.06),
    })
}

/// The axial shift's effect on stepping frequency (Model description, Axial shift).
fn cadence(base: &Params) -> Result<Claim, ParamError> {
    let mut rows = Vec::new();
    let mut faster = 0;
    for f0 in [330.0, 700.0] {
        let freq = |a: f64| -> Result<Option<f64>, ParamError> {
            let p = Params { controls: Controls { propulsion: f0, axial_shift: a, ..Controls::default() }, ..*base };
            Ok(protocol::run(&p, &Protocol::for_params(&p))?.stride_frequency)
        };
        let (f_0, f_1) = (freq(0.0)?, freq(1.0)?);
        if let (Some(x), Some(y)) = (f_0, f_1) {
            rows.push(format!("F0 {f0:.0} dyn: {x:.2} Hz -> {y:.2} Hz"));
            faster += usize::from(y > x);
        }
    }
    Ok(Claim {
        id: "axial-shift-cadence",
        source: "Model description, Axial shift",
        paper: "This axial shift effectively shortens the stride length without altering the propulsion force magnitude, thereby allowing modulation of gait parameters such as effective step frequency",
        rule: "at the same propulsion, straight walking with a = 1 cm steps faster than with none, at 330 and 700 dyn (holds), at one (partly)",
        measured: rows.join("; "),
        verdict: Verdict::of(faster == 2, faster == 1),
    })
}

/// Right turns are mirror images of left turns (Methods, Calculation of turning curvature).
fn mirror(base: &Params, best: &[Option<Turn>]) -> Result<Claim, ParamError> {
    let mut exact = 0;
    let mut tried = 0;
    for t in best.iter().flatten() {
        let p = Params { controls: t.controls, ..*base };
        let q = Params { controls: t.controls.mirrored(), ..*base };
        let (l, r) = (protocol::run(&p, &Protocol::for_params(&p))?, protocol::run(&q, &Protocol::for_params(&q))?);
        tried += 1;
        exact += usize::from(l.curvature.map(|k| -k) == r.curvature && l.duty_ratio_fore == r.duty_ratio_fore && l.duty_ratio_hind == r.duty_ratio_hind);
    }
    Ok(Claim {
        id: "mirror-symmetry",
        source: "Methods, Calculation of turning curvature",
        paper: "Positive values of κ indicate left turns, negative values indicate right turns",
        rule: "each strategy's sharpest turn, mirrored, gives exactly the negative curvature and the same inner/outer ratios (holds)",
        measured: format!("{exact} of {tried} mirrored turns exact to the bit"),
        verdict: Verdict::of(tried > 0 && exact == tried, exact > 0),
    })
}

/// Judge every statement at these parameters on these grids; `progress` hears what is running.
pub fn evaluate(base: &Params, grids: &Grids, progress: &(dyn Fn(&str) + Sync)) -> Result<Report, ParamError> {
    base.validate()?;
    let t0 = std::time::Instant::now();
    let before = crate::experiments::memo::counts().computed;
    let evidence = gather(base, grids, progress)?;
    progress("judging");
    let claims = judge(&evidence)?;
    Ok(Report {
        claims,
        grids: grids.clone(),
        params: *base,
        runs: crate::experiments::memo::counts().computed - before,
        seconds: t0.elapsed().as_secs_f64(),
    })
}
