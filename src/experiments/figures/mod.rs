//! `quadturn figures`: the paper's Figures 5-11 regenerated from sweeps, and one figure of its
//! future work (lateral force against lateral shift), as SVG (plotters) with the data behind
//! each as CSV, and an index with captions that say what was run.

use crate::experiments::confirm::{self, Confirmed};
use crate::experiments::memo;
use crate::experiments::sweep::{self, linspace, CellResult, Kind, Strategy, SweepSpec};
use crate::model::geometry::Limb;
use crate::model::limbs::Transition;
use crate::model::params::{Controls, Params};
use crate::model::protocol::{self, Protocol, Strides};
use crate::output::Progress;
use plotters::prelude::*;
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

pub use crate::experiments::panels::{PROPULSION, SPEED_PER_DYN};
/// Axial shifts of Fig. 6 (cm).
pub const AXIAL_SHIFTS: [f64; 8] = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.5];
/// Axial shifts of Fig. 7, per strategy: the paper's representative values.
pub const FIG7_AXIAL: [f64; 3] = [1.0, 1.0, 0.4];
/// Width of the speed bins of Figs. 6, 8 and 9 (cm/s).
pub const BIN: f64 = 2.0;
/// The antagonistic configuration drawn (the paper's future work): the medium-speed strategy
/// toward the left against the high-speed one toward the right, so that which one wins can
/// depend on speed.
pub const OPPOSED: (Strategy, Strategy) = (Strategy::LateralForce, Strategy::LateralShift);
/// Its values of t, one panel each, and its axial shift (cm): 1 cm, where lateral force works
/// best and the page starts.
pub const OPPOSED_T: [f64; 3] = [0.25, 0.5, 1.0];
pub const OPPOSED_AXIAL: f64 = 1.0;
const PAIRS: [(Strategy, Strategy); 3] =
    [(Strategy::Bending, Strategy::LateralForce), (Strategy::Bending, Strategy::LateralShift), (Strategy::LateralForce, Strategy::LateralShift)];

mod chart;
pub mod files;
pub mod scaling;
use chart::*;

type Res<T> = Result<T, String>;
/// Points of a curve: (speed or curvature, value).
type Curve = Vec<(f64, f64)>;
/// One maximum to confirm: figure, strategy index, speed band (cm/s), axial shift held (cm).
type MaximumJob = (&'static str, usize, (f64, f64), Option<f64>);

fn single(s: Strategy, n: usize, axial: &[f64]) -> SweepSpec {
    SweepSpec {
        kind: Kind::Single(s),
        propulsion: linspace(PROPULSION.0, PROPULSION.1, n),
        intensity: linspace(0.0, s.max(), n),
        s: vec![],
        axial_shift: axial.to_vec(),
        base: Params::default(),
        strides: Strides::default(),
    }
}

fn run(spec: &SweepSpec, label: &str) -> Res<Vec<CellResult>> {
    let p = Progress::new(label);
    sweep::run(spec, None, &|d, t| p.update(d, t)).map_err(|e| e.to_string())
}

/// Largest steady left-turn curvature per speed bin (measured speed), as (bin centre, value):
/// in each bin the best cell that holds with every protocol phase doubled
/// (`confirm::envelope`).
pub fn envelope<'a>(cells: impl Iterator<Item = &'a CellResult>) -> Res<Curve> {
    let cells: Vec<&CellResult> = cells.collect();
    Ok(confirm::envelope(&confirm::Setup { base: Params::default(), strides: Strides::default() }, &cells, BIN)
        .map_err(|er| er.to_string())?
        .into_iter()
        .map(|p| (p.speed, p.curvature))
        .collect())
}

/// The speed bands of the paper's ordering (cm/s) and the strategy it names best in each.
pub const BANDS: [(f64, f64, Strategy); 3] = [(0.0, 5.0, Strategy::Bending), (5.0, 15.0, Strategy::LateralForce), (15.0, 40.0, Strategy::LateralShift)];

/// Whether a cell's measured speed falls in a band, by the centre of its bin (as the curves
/// and docs/reproduction.py count it).
pub fn in_band(c: &CellResult, (lo, hi): (f64, f64)) -> bool {
    c.speed.is_some_and(|v| {
        let centre = ((v / BIN).floor() + 0.5) * BIN;
        centre >= lo && centre < hi
    })
}

/// A confirmed maximum that the figures mark and docs/REPRODUCTION.md quotes.
struct Maximum {
    figure: &'static str,
    /// Strategy or pair.
    subject: String,
    band: (f64, f64),
    /// The axial shift it is held at (cm), or None if refinement moved it freely.
    axial: Option<f64>,
    m: Confirmed,
}

const MAXIMA_HEADER: &str = "figure,subject,band_lo,band_hi,axial_shift_held,grid_curvature,grid_settled,grid_speed,grid_propulsion,grid_intensity,grid_s,grid_axial_shift,curvature,settled_curvature,speed,propulsion,bending,lateral_force,lateral_shift,axial_shift,intensity,s,duty_ratio_fore,duty_ratio_hind,rounds,converged,runs";

fn maxima_csv(maxima: &[Maximum]) -> String {
    let o = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
    let mut s = format!("{MAXIMA_HEADER}\n");
    for x in maxima {
        let (g, b) = (&x.m.grid, &x.m.best);
        let c = &b.cell.controls;
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            x.figure,
            x.subject,
            x.band.0,
            x.band.1,
            o(x.axial),
            o(g.steady_curvature()),
            x.m.grid_settled,
            o(g.speed),
            g.cell.controls.propulsion,
            g.cell.intensity,
            o(g.cell.s),
            g.cell.controls.axial_shift,
            o(b.steady_curvature()),
            x.m.best_settled,
            o(b.speed),
            c.propulsion,
            c.bending,
            c.lateral_force,
            c.lateral_shift,
            c.axial_shift,
            b.cell.intensity,
            o(b.cell.s),
            o(b.duty_ratio_fore),
            o(b.duty_ratio_hind),
            x.m.rounds,
            x.m.converged,
            x.m.runs
        );
    }
    s
}

/// Confirm and refine the maximum of a sweep's cells inside a band.
fn maximum(figure: &'static str, subject: String, spec: &SweepSpec, cells: &[CellResult], band: (f64, f64), axial: Option<f64>) -> Res<Option<Maximum>> {
    let steps = confirm::steps_of(spec, axial.is_none());
    let keep = |c: &CellResult| in_band(c, band) && axial.is_none_or(|a| c.cell.controls.axial_shift == a);
    let m = confirm::refine(spec.kind, &confirm::Setup::of(spec), cells, steps, &keep).map_err(|er| er.to_string())?;
    Ok(m.map(|m| Maximum { figure, subject, band, axial, m }))
}

/// The confirmed maxima as a Markdown table, for the figures' index.
fn maxima_summary(maxima: &[Maximum]) -> String {
    let mut s = String::from(
        "Each maximum below is the best cell of its sweep (in the band, at the axial shift if one is given) that is a steady turn again with every protocol phase doubled (curvature within 5%), \
         refined by local grids 3x finer around it until it moved less than 5% (docs/REPRODUCTION.md).\n\n\
         | figure | strategy or pair | band (cm/s) | axial shift | grid maximum (1/cm) | confirmed maximum (1/cm) | at |\n| --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for x in maxima {
        let (g, b) = (&x.m.grid, &x.m.best);
        let c = &b.cell.controls;
        let _ = writeln!(
            s,
            "| {} | {} | {}-{} | {} | {:.3} | {:.3}{} | {:.1} cm/s: F0 {:.0} dyn, bending {:.3} rad, lateral force {:.0} dyn, lateral shift {:.3} cm, a {:.2} cm |",
            x.figure,
            x.subject,
            x.band.0,
            x.band.1,
            x.axial.map_or("free".into(), |a| format!("{a} cm")),
            g.steady_curvature().unwrap_or(0.0),
            b.steady_curvature().unwrap_or(0.0),
            if x.m.converged { "" } else { " (not converged)" },
            b.speed.unwrap_or(0.0),
            c.propulsion,
            c.bending,
            c.lateral_force,
            c.lateral_shift,
            c.axial_shift
        );
    }
    s
}

/// The marks of one figure's panel: its maxima, coloured by the axial shift they are held at
/// (black if free).
fn marks(maxima: &[Maximum], figure: &str, subject: &str) -> Vec<Mark> {
    maxima
        .iter()
        .filter(|x| x.figure == figure && (x.subject == subject || x.subject == format!("{subject} mixed")))
        .map(|x| {
            let colour = match x.axial.filter(|_| figure == "fig6") {
                Some(a) => AXIAL_SHIFTS.iter().position(|&b| b == a).map_or(BLACK, |j| AXIAL_COLOURS[j]),
                None => BLACK,
            };
            Mark { point: mark_of(x), colour }
        })
        .collect()
}

fn mark_of(x: &Maximum) -> (f64, f64) {
    (x.m.best.speed.unwrap_or(0.0), x.m.best.steady_curvature().unwrap_or(0.0))
}

fn dedup(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

fn step(v: &[f64]) -> f64 {
    if v.len() > 1 {
        v[1] - v[0]
    } else {
        1.0
    }
}

fn k_max(sets: &[&[CellResult]]) -> f64 {
    let m = sets.iter().flat_map(|s| s.iter()).filter(|c| c.stable).filter_map(|c| c.curvature).fold(0.0, f64::max);
    if m > 0.0 {
        (m * 20.0).ceil() / 20.0
    } else {
        0.05
    }
}

/// Where the net turn changes sign along s at one t, for each propulsion: s interpolated
/// linearly between neighbouring steady cells on either side of zero (a curvature of exactly 0
/// counts as a left turn), as (propulsion, s) in propulsion order.
pub fn sign_changes(cells: &[CellResult], t: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for f0 in dedup(cells.iter().map(|c| c.cell.controls.propulsion)) {
        let mut column: Vec<(f64, Option<f64>)> = cells
            .iter()
            .filter(|c| c.cell.intensity == t && c.cell.controls.propulsion == f0)
            .filter_map(|c| Some((c.cell.s?, c.steady_curvature())))
            .collect();
        column.sort_by(|a, b| a.0.total_cmp(&b.0));
        for w in column.windows(2) {
            if let ((s0, Some(k0)), (s1, Some(k1))) = (w[0], w[1]) {
                if (k0 < 0.0) != (k1 < 0.0) {
                    out.push((f0, s0 + (s1 - s0) * k0 / (k0 - k1)));
                }
            }
        }
    }
    out
}

/// The sign changes as lines over (speed, s) across the grid's `propulsion` columns: columns
/// with one crossing each are joined; a column with none (its cells fell, or all turn one way)
/// breaks the line; one with several gives separate points.
fn sign_change_lines(changes: &[(f64, f64)], propulsion: &[f64]) -> Vec<Curve> {
    let mut lines = Vec::new();
    let mut current: Curve = Vec::new();
    for &f0 in propulsion {
        let here: Curve = changes.iter().filter(|c| c.0 == f0).map(|c| (c.0 * SPEED_PER_DYN, c.1)).collect();
        if here.len() == 1 {
            current.push(here[0]);
            continue;
        }
        if !current.is_empty() {
            lines.push(std::mem::take(&mut current));
        }
        lines.extend(here.into_iter().map(|p| vec![p]));
    }
    if !current.is_empty() {
        lines.push(current);
    }
    lines
}

/// The sign change at the grid's columns nearest to a few speeds, as text: "s = 0.19 at
/// 5.0 cm/s, ..." (a column with no single crossing is left out).
fn sign_change_summary(changes: &[(f64, f64)], propulsion: &[f64]) -> String {
    let mut columns: Vec<f64> = Vec::new();
    for v in [5.0, 10.0, 20.0, 30.0, 40.0] {
        let nearest = propulsion.iter().copied().min_by(|a, b| (a * SPEED_PER_DYN - v).abs().total_cmp(&(b * SPEED_PER_DYN - v).abs()));
        if let Some(f0) = nearest.filter(|f0| !columns.contains(f0)) {
            columns.push(f0);
        }
    }
    let parts: Vec<String> = columns
        .iter()
        .filter_map(|&f0| match changes.iter().filter(|c| c.0 == f0).collect::<Vec<_>>()[..] {
            [one] => Some(format!("s = {:.2} at {:.1} cm/s", one.1, f0 * SPEED_PER_DYN)),
            _ => None,
        })
        .collect();
    if parts.is_empty() {
        "no single sign change at these speeds".into()
    } else {
        parts.join(", ")
    }
}

/// The diverging scale's limit: the largest |curvature| of a stable cell, rounded up to 0.05.
fn k_limit(cells: &[CellResult]) -> f64 {
    let m = cells.iter().filter(|c| c.stable).filter_map(|c| c.curvature).fold(0.0, |m: f64, k| m.max(k.abs()));
    if m > 0.0 {
        (m * 20.0).ceil() / 20.0
    } else {
        0.05
    }
}

fn envelope_csv(rows: &[(String, String, Curve)], header: &str) -> String {
    let mut s = format!("{header},speed_bin_centre,max_curvature\n");
    for (a, b, pts) in rows {
        for (x, k) in pts {
            let _ = writeln!(s, "{a},{b},{x},{k}");
        }
    }
    s
}

/// Regenerate every figure into `out` with heatmaps of `grid` x `grid` cells.
pub fn generate(out: &Path, grid: usize) -> Res<String> {
    let t0 = Instant::now();
    // A fresh directory, renamed into place at the end (files::RunFiles).
    let files = files::RunFiles::create(out, grid)?;
    let write = |name: &str, text: &str| files.add(name, text);
    let svg = |name: &str| files.path(name);
    let half = (grid / 2).max(4);
    let mut index = String::from("# Figures regenerated by `quadturn figures`\n\n");
    let mut timings = Vec::new();

    // Figs. 5 and 7: heatmaps without and with axial shift.
    let mut maps: Vec<Vec<Vec<CellResult>>> = Vec::new();
    for (fig, axial) in [(5, [0.0; 3]), (7, FIG7_AXIAL)] {
        let tf = Instant::now();
        let mut sets = Vec::new();
        for (i, s) in Strategy::ALL.iter().enumerate() {
            let spec = single(*s, grid, &[axial[i]]);
            let r = run(&spec, &format!("Fig. {fig} {}", s.name()))?;
            write(&format!("fig{fig}_{}.csv", s.name()), &sweep::to_csv(&r))?;
            sets.push(r);
        }
        let km = k_max(&sets.iter().map(|v| v.as_slice()).collect::<Vec<_>>());
        let stable: Vec<usize> = sets.iter().map(|r| r.iter().filter(|c| c.stable).count()).collect();
        let caption = format!(
            "Curvature of stable left turns (colour, 1/cm, viridis) over straight-walking speed and intensity; grey hatched: unstable (support lost); white dot: stable but not steady.\n\
             {grid} x {grid} cells per panel, each one run of the protocol; axial shift {} cm; stable cells {} / {} / {} of {}.",
            if fig == 5 { "0".to_string() } else { format!("{} / {} / {}", axial[0], axial[1], axial[2]) },
            stable[0], stable[1], stable[2], grid * grid
        );
        let title = if fig == 5 { "Fig. 5 (regenerated): turning without stride control" } else { "Fig. 7 (regenerated): turning with axial shift" };
        figure(&svg(&format!("fig{fig}.svg")), 560, title, &caption, (1, 3), &mut |i, area| {
            let s = Strategy::ALL[i];
            let t = format!("{}  {} (axial shift {} cm)", panel_letter(i), s.title(), axial[i]);
            let axis = YAxis { desc: &format!("{} ({})", s.name(), s.unit()), max: s.max(), of: &|c| c.cell.intensity };
            heatmap(area, &t, &sets[i], axis, Scale::Sequential(km), &[])
        })?;
        let _ = writeln!(
            index,
            "## Fig. {fig}\n\n![Fig. {fig}](fig{fig}.svg)\n\n{}\n\nData: {}.\n",
            caption.replace('\n', " "),
            Strategy::ALL.map(|s| format!("fig{fig}_{}.csv", s.name())).join(", ")
        );
        timings.push((format!("Fig. {fig}"), tf.elapsed().as_secs_f64()));
        maps.push(sets);
    }

    // Fig. 6 (max curvature vs speed per axial shift) and Fig. 8 (per strategy, best shift).
    let tf = Instant::now();
    let mut fig6 = Vec::new();
    let mut specs6 = Vec::new();
    let mut raw6 = String::from("strategy,");
    raw6.push_str(sweep::CSV_HEADER);
    raw6.push('\n');
    for s in Strategy::ALL {
        let spec = single(s, half, &AXIAL_SHIFTS);
        let r = run(&spec, &format!("Fig. 6 {}", s.name()))?;
        for c in &r {
            let _ = writeln!(raw6, "{},{}", s.name(), sweep::csv_row(c));
        }
        fig6.push(r);
        specs6.push(spec);
    }
    write("fig6_cells.csv", &raw6)?;
    // Each strategy's largest curvature in its own speed band, per axial shift (held), and in
    // every band over all axial shifts (refined along the axial shift too), all confirmed at once.
    let mut jobs: Vec<MaximumJob> = Vec::new();
    for (i, s) in Strategy::ALL.iter().enumerate() {
        let own = BANDS.iter().find(|b| b.2 == *s).map_or((0.0, 40.0), |b| (b.0, b.1));
        jobs.extend(AXIAL_SHIFTS.iter().map(|&a| ("fig6", i, own, Some(a))));
        jobs.extend(BANDS.iter().map(|&(lo, hi, _)| ("fig8", i, (lo, hi), None)));
    }
    let p6 = Progress::new("confirming Fig. 6 and 8 maxima");
    let done = AtomicUsize::new(0);
    let found: Res<Vec<Option<Maximum>>> = jobs
        .par_iter()
        .map(|&(figure, i, band, axial)| {
            let m = maximum(figure, Strategy::ALL[i].name().to_string(), &specs6[i], &fig6[i], band, axial);
            p6.update(done.fetch_add(1, Ordering::Relaxed) + 1, jobs.len());
            m
        })
        .collect();
    let mut maxima: Vec<Maximum> = found?.into_iter().flatten().collect();
    let mut rows6 = Vec::new();
    let mut y6: f64 = 0.05;
    let mut series6: Vec<Vec<Series>> = Vec::new();
    for (i, s) in Strategy::ALL.iter().enumerate() {
        let mut v = Vec::new();
        for (j, &a) in AXIAL_SHIFTS.iter().enumerate() {
            let pts = envelope(fig6[i].iter().filter(|c| c.cell.controls.axial_shift == a))?;
            y6 = pts.iter().map(|p| p.1).fold(y6, f64::max);
            rows6.push((s.name().to_string(), format!("{a}"), pts.clone()));
            v.push(Series { name: format!("a = {a} cm"), colour: AXIAL_COLOURS[j], width: 2, points: pts });
        }
        series6.push(v);
    }
    y6 = maxima.iter().map(|x| mark_of(x).1).fold(y6, f64::max);
    write("fig6.csv", &envelope_csv(&rows6, "strategy,axial_shift"))?;
    let y6 = (y6 * 1.1 * 20.0).ceil() / 20.0;
    let cap6 = format!(
        "Largest steady left-turn curvature in {BIN} cm/s bins of measured speed, per axial shift; {half} propulsions x {half} intensities (0 to the paper's maximum) x {} axial shifts per strategy.\n\
         Each point is the best cell of its bin that is steady again with every protocol phase doubled; triangles: the strategy's maximum in its own speed band at each axial shift, confirmed and refined.",
        AXIAL_SHIFTS.len()
    );
    figure(&svg("fig6.svg"), 560, "Fig. 6 (regenerated): axial shift and the largest curvature", &cap6, (1, 3), &mut |i, area| {
        let s = Strategy::ALL[i];
        lines(area, &format!("{}  {}", panel_letter(i), s.title()), "speed (cm/s)", "max curvature (1/cm)", y6, &series6[i], &marks(&maxima, "fig6", s.name()))
    })?;
    let _ = writeln!(
        index,
        "## Fig. 6\n\n![Fig. 6](fig6.svg)\n\n{}\n\nData: fig6.csv (curves), fig6_cells.csv (every cell), maxima.csv (the confirmed maxima).\n",
        cap6.replace('\n', " ")
    );
    let mut series8 = Vec::new();
    for (i, s) in Strategy::ALL.iter().enumerate() {
        series8.push(Series {
            name: s.title().to_string(),
            colour: STRATEGY_COLOURS[i],
            width: 3,
            points: envelope(fig6[i].iter())?,
        });
    }
    let marks8: Vec<Mark> = maxima
        .iter()
        .filter(|x| x.figure == "fig8")
        .map(|x| Mark {
            point: mark_of(x),
            colour: Strategy::ALL.iter().position(|s| s.name() == x.subject).map_or(BLACK, |i| STRATEGY_COLOURS[i]),
        })
        .collect();
    let rows8: Vec<(String, String, Curve)> = series8.iter().map(|l| (l.name.clone(), "best axial shift".to_string(), l.points.clone())).collect();
    write("fig8.csv", &envelope_csv(&rows8, "strategy,axial_shift"))?;
    let cap8 = "Largest steady left-turn curvature per speed bin for each strategy, over every axial shift of Fig. 6 (the best one at each speed); every point steady again with the protocol doubled.\n\
                Triangles: each strategy's maximum in each speed band (0-5, 5-15, 15-40 cm/s), confirmed and refined on grids 3x finer, the axial shift free.".to_string();
    figure(&svg("fig8.svg"), 620, "Fig. 8 (regenerated): no strategy is best at every speed", &cap8, (1, 1), &mut |_, area| {
        let w = area.dim_in_pixel().0 as i32;
        let inner = area.margin(0, 0, (w - 900) / 2, (w - 900) / 2);
        lines(&inner, "Maximum curvature by strategy", "speed (cm/s)", "max curvature (1/cm)", y6, &series8, &marks8)
    })?;
    let _ = writeln!(index, "## Fig. 8\n\n![Fig. 8](fig8.svg)\n\n{}\n\nData: fig8.csv, maxima.csv.\n", cap8.replace('\n', " "));
    timings.push(("Figs. 6 and 8".to_string(), tf.elapsed().as_secs_f64()));

    // Fig. 9: pairs at t s Max1 and t (1 - s) Max2.
    let tf = Instant::now();
    let weights: Vec<f64> = (0..=10).map(|i| i as f64 / 10.0).collect();
    let t_values = linspace(0.0, 1.0, (grid / 4).max(4) + 1);
    let pair_axial = [0.4, 1.0];
    let mut fig9 = Vec::new();
    let mut raw9 = String::from("pair,");
    raw9.push_str(sweep::CSV_HEADER);
    raw9.push('\n');
    for (p, q) in PAIRS {
        let spec = SweepSpec {
            kind: Kind::Pair(p, q),
            propulsion: linspace(PROPULSION.0, PROPULSION.1, half),
            intensity: t_values.clone(),
            s: weights.clone(),
            axial_shift: pair_axial.to_vec(),
            base: Params::default(),
            strides: Strides::default(),
        };
        let r = run(&spec, &format!("Fig. 9 {}", spec.kind.label()))?;
        for c in &r {
            let _ = writeln!(raw9, "{},{}", spec.kind.label(), sweep::csv_row(c));
        }
        fig9.push((spec, r));
    }
    write("fig9_cells.csv", &raw9)?;
    // Each pair's upper envelope at its peak, confirmed and refined (propulsion, t and s; the
    // axial shift held at the peak's).
    // The envelope's peak (s = 0 and s = 1, each strategy alone, included), and the best
    // mixture (0 < s < 1): whether the pair beats its singles.
    let mixed = |c: &CellResult| c.cell.s.is_some_and(|s| s > 0.0 && s < 1.0);
    let p9 = Progress::new("confirming Fig. 9 maxima");
    let done = AtomicUsize::new(0);
    let jobs: Vec<(usize, bool)> = (0..fig9.len()).flat_map(|i| [(i, false), (i, true)]).collect();
    let found: Res<Vec<Option<Maximum>>> = jobs
        .par_iter()
        .map(|&(i, only_mixed)| {
            let (spec, r) = &fig9[i];
            let subject = if only_mixed { format!("{} mixed", spec.kind.label()) } else { spec.kind.label() };
            let setup = confirm::Setup::of(spec);
            let (peak, _) = confirm::best_holding(&setup, r.iter().filter(|c| !only_mixed || mixed(c))).map_err(|er| er.to_string())?;
            let mut out = None;
            if let Some((c, _)) = peak {
                let a = c.cell.controls.axial_shift;
                let keep = |c: &CellResult| c.cell.controls.axial_shift == a && (!only_mixed || mixed(c));
                let m = confirm::refine(spec.kind, &setup, std::slice::from_ref(c), confirm::steps_of(spec, true), &keep).map_err(|er| er.to_string())?;
                out = m.map(|m| Maximum { figure: "fig9", subject, band: (0.0, 42.0), axial: Some(a), m });
            }
            p9.update(done.fetch_add(1, Ordering::Relaxed) + 1, jobs.len());
            Ok(out)
        })
        .collect();
    maxima.extend(found?.into_iter().flatten());
    write("maxima.csv", &maxima_csv(&maxima))?;
    let mut rows9 = Vec::new();
    let mut y9: f64 = 0.05;
    let mut series9: Vec<Vec<Series>> = Vec::new();
    for (spec, r) in &fig9 {
        let (p, q) = spec.kind.two().unwrap_or((Strategy::Bending, Strategy::LateralForce));
        let mut v: Vec<Series> = Vec::new();
        for &w in &weights {
            let pts = envelope(r.iter().filter(|c| c.cell.s == Some(w)))?;
            rows9.push((format!("{}+{}", p.name(), q.name()), format!("{w}"), pts.clone()));
            v.push(Series { name: format!("s = {w}"), colour: viridis(w), width: 2, points: pts });
        }
        let env = envelope(r.iter())?;
        y9 = env.iter().map(|p| p.1).fold(y9, f64::max);
        rows9.push((format!("{}+{}", p.name(), q.name()), "envelope".into(), env.clone()));
        v.push(Series { name: "upper envelope".into(), colour: BLACK, width: 4, points: env });
        series9.push(v);
    }
    y9 = maxima.iter().filter(|x| x.figure == "fig9").map(|x| mark_of(x).1).fold(y9, f64::max);
    write("fig9.csv", &envelope_csv(&rows9, "pair,s"))?;
    let y9 = (y9 * 1.1 * 20.0).ceil() / 20.0;
    let cap9 = format!(
        "Largest steady curvature per speed bin for each relative weight s (first strategy t s Max1, second t (1 - s) Max2; maxima 2 rad, 500 dyn, 0.99 cm), over t ({} values),\n\
         {half} propulsions and axial shifts 0.4 and 1 cm; black: upper envelope; triangles: its peak and its best mixture (0 < s < 1), confirmed and refined. s = 1 is the first strategy alone, s = 0 the second.",
        t_values.len()
    );
    figure(&svg("fig9.svg"), 560, "Fig. 9 (regenerated): combining two strategies", &cap9, (1, 3), &mut |i, area| {
        let (p, q) = PAIRS[i];
        let label = format!("{}+{}", p.name(), q.name());
        lines(
            area,
            &format!("{}  {} + {}", panel_letter(i), p.title(), q.title()),
            "speed (cm/s)",
            "max curvature (1/cm)",
            y9,
            &series9[i],
            &marks(&maxima, "fig9", &label),
        )
    })?;
    let _ = writeln!(
        index,
        "## Fig. 9\n\n![Fig. 9](fig9.svg)\n\n{}\n\nData: fig9.csv (curves), fig9_cells.csv (every cell), maxima.csv.\n",
        cap9.replace('\n', " ")
    );
    let _ = writeln!(index, "## Confirmed maxima\n\n{}\n", maxima_summary(&maxima));
    timings.push(("Fig. 9".to_string(), tf.elapsed().as_secs_f64()));

    // Fig. 10: duty-factor ratios against curvature, from the Fig. 7 sweeps' stable turns.
    let tf = Instant::now();
    let fig7 = &maps[1];
    let mut csv10 = String::from("strategy,propulsion,intensity,curvature,duty_ratio_fore,duty_ratio_hind\n");
    let mut pts10 = Vec::new();
    let mut r_max: f64 = 2.0;
    for (i, s) in Strategy::ALL.iter().enumerate() {
        let mut fore = Vec::new();
        let mut hind = Vec::new();
        for c in fig7[i].iter() {
            if let (Some(k), Some(f), Some(h)) = (c.steady_curvature(), c.duty_ratio_fore, c.duty_ratio_hind) {
                if k > 0.002 {
                    let _ = writeln!(csv10, "{},{},{},{k},{f},{h}", s.name(), c.cell.controls.propulsion, c.cell.intensity);
                    fore.push((k, f));
                    hind.push((k, h));
                    r_max = r_max.max(f).max(h.min(6.0));
                }
            }
        }
        pts10.push((fore, hind));
    }
    write("fig10.csv", &csv10)?;
    let k10 = k_max(&fig7.iter().map(|v| v.as_slice()).collect::<Vec<_>>());
    let cap10 = format!(
        "Inner over outer duty factor of the forelimbs (purple) and hindlimbs (green) against curvature, every steady left turn of the Fig. 7 sweeps (axial shift {} / {} / {} cm).\n\
         A ratio above 1: the inner limb spends a larger fraction of its stride in stance. Hindlimb ratios above 6 are drawn at the top edge.",
        FIG7_AXIAL[0], FIG7_AXIAL[1], FIG7_AXIAL[2]
    );
    figure(&svg("fig10.svg"), 560, "Fig. 10 (regenerated): duty-factor ratios and curvature", &cap10, (1, 3), &mut |i, area| {
        let title = format!("{}  {}", panel_letter(i), Strategy::ALL[i].title());
        let mut chart = panel(area, &title, 0.0..k10, 0.0..r_max.min(6.0), "curvature (1/cm)", "inner / outer duty factor")?;
        chart.draw_series(LineSeries::new([(0.0, 1.0), (k10, 1.0)], BLACK.stroke_width(1))).map_err(e)?;
        let (fore, hind) = &pts10[i];
        let purple = RGBColor(128, 60, 170);
        let green = RGBColor(40, 150, 70);
        chart
            .draw_series(fore.iter().map(|p| Circle::new(*p, 3, purple.filled())))
            .map_err(e)?
            .label("forelimbs")
            .legend(move |(x, y)| Circle::new((x + 8, y), 4, purple.filled()));
        chart
            .draw_series(hind.iter().map(|&(k, h)| Circle::new((k, h.min(6.0)), 3, green.filled())))
            .map_err(e)?
            .label("hindlimbs")
            .legend(move |(x, y)| Circle::new((x + 8, y), 4, green.filled()));
        legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })?;
    let _ = writeln!(index, "## Fig. 10\n\n![Fig. 10](fig10.svg)\n\n{}\n\nData: fig10.csv.\n", cap10.replace('\n', " "));

    // Fig. 11: footfall diagrams.
    let runs: [(&str, Controls); 4] = [
        ("Straight walking (F0 330 dyn, a 1 cm)", Controls { propulsion: 330.0, axial_shift: 1.0, ..Controls::default() }),
        ("Body bending 0.5 rad (F0 100 dyn, a 1 cm)", Controls { propulsion: 100.0, bending: 0.5, axial_shift: 1.0, ..Controls::default() }),
        ("Lateral force 200 dyn (F0 330 dyn, a 1 cm)", Controls { propulsion: 330.0, lateral_force: 200.0, axial_shift: 1.0, ..Controls::default() }),
        ("Lateral shift 0.55 cm (F0 850 dyn, a 0.4 cm)", Controls { propulsion: 850.0, lateral_shift: 0.55, axial_shift: 0.4, ..Controls::default() }),
    ];
    let mut csv11 = String::from("panel,limb,touchdown,liftoff\n");
    let mut diagrams = Vec::new();
    for (i, (label, c)) in runs.iter().enumerate() {
        let p = Params { controls: *c, ..Params::default() };
        let proto = Protocol::for_params(&p);
        let o = protocol::run(&p, &proto).map_err(|er| er.to_string())?;
        if !o.steady {
            return Err(format!("Fig. 11 panel {}: {label} is not a steady walk ({:?})", panel_letter(i), o.failure));
        }
        let t1 = o.duration;
        let span = (3.0 / o.stride_frequency.unwrap_or(1.0)).min(proto.measure);
        let t0 = t1 - span;
        let mut bars: [Vec<(f64, f64)>; 4] = Default::default();
        for l in Limb::ALL {
            let mut down: Option<f64> = None;
            for ev in o.footfalls.iter().filter(|ev| ev.limb == l) {
                match ev.kind {
                    Transition::Touchdown => down = Some(ev.t),
                    _ => {
                        if let Some(td) = down.take() {
                            if ev.t > t0 {
                                bars[l.index()].push((td.max(t0), ev.t));
                                let _ = writeln!(csv11, "{},{},{td},{}", panel_letter(i), l.name(), ev.t);
                            }
                        }
                    }
                }
            }
            if let Some(td) = down {
                bars[l.index()].push((td.max(t0), t1));
                let _ = writeln!(csv11, "{},{},{td},", panel_letter(i), l.name());
            }
        }
        let k = o.curvature.unwrap_or(f64::NAN);
        diagrams.push((format!("{}  {label}: curvature {k:.3} /cm", panel_letter(i)), t0, t1, bars, o.stable));
    }
    write("fig11.csv", &csv11)?;
    let cap11 = "Stance (black) and swing (colour) of each limb over the last three strides of the measured window, left turns; rows as in the paper: HR, HL, FR, FL.\nIn D look for the overlap of the inner (left) hind and fore swings.".to_string();
    figure(&svg("fig11.svg"), 700, "Fig. 11 (regenerated): footfall diagrams", &cap11, (2, 2), &mut |i, area| {
        let (title, t0, t1, bars, _) = &diagrams[i];
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 17))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(*t0..*t1, 0.0..4.0)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("time (s)")
            .y_labels(9)
            // Ticks fall every 0.5: name the row at each row's middle (0.5, 1.5, ...).
            .y_label_formatter(&|y: &f64| {
                let half = (*y * 2.0).round() as i64;
                if half % 2 == 1 {
                    ["FL", "FR", "HL", "HR"].get((half / 2) as usize).map_or(String::new(), |s| s.to_string())
                } else {
                    String::new()
                }
            })
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(e)?;
        // Rows from the top: HR, HL, FR, FL.
        for (row, limb) in [Limb::RH, Limb::LH, Limb::RF, Limb::LF].iter().enumerate() {
            let y0 = 3.0 - row as f64;
            let colour = LIMB_COLOURS[limb.index()];
            chart.draw_series([Rectangle::new([(*t0, y0 + 0.15), (*t1, y0 + 0.85)], colour.filled())]).map_err(e)?;
            chart.draw_series(bars[limb.index()].iter().map(|&(a, b)| Rectangle::new([(a, y0 + 0.15), (b, y0 + 0.85)], BLACK.filled()))).map_err(e)?;
        }
        Ok(())
    })?;
    let _ = writeln!(index, "## Fig. 11\n\n![Fig. 11](fig11.svg)\n\n{}\n\nData: fig11.csv.\n", cap11.replace('\n', " "));
    timings.push(("Figs. 10 and 11".to_string(), tf.elapsed().as_secs_f64()));

    // Antagonistic configurations (future work in the paper): lateral force toward the left
    // against lateral shift toward the right, over speed and s, one panel per t.
    let tf = Instant::now();
    let (p, q) = OPPOSED;
    let spec = SweepSpec {
        kind: Kind::Opposed(p, q),
        propulsion: linspace(PROPULSION.0, PROPULSION.1, grid),
        intensity: OPPOSED_T.to_vec(),
        s: linspace(0.0, 1.0, half + 1),
        axial_shift: vec![OPPOSED_AXIAL],
        base: Params::default(),
        strides: Strides::default(),
    };
    let opposed = run(&spec, &format!("Antagonistic {}", spec.kind.label()))?;
    write("antagonistic.csv", &sweep::to_csv(&opposed))?;
    let mut csv_sign = String::from("t,propulsion,straight_walking_speed,s_sign_change\n");
    let mut zero_lines = Vec::new();
    let mut summary = Vec::new();
    for &t in &OPPOSED_T {
        let changes = sign_changes(&opposed, t);
        for (f0, s0) in &changes {
            let _ = writeln!(csv_sign, "{t},{f0},{},{s0}", f0 * SPEED_PER_DYN);
        }
        zero_lines.push(sign_change_lines(&changes, &spec.propulsion));
        summary.push(format!("t = {t}: {}", sign_change_summary(&changes, &spec.propulsion)));
    }
    write("antagonistic_sign_change.csv", &csv_sign)?;
    let by_t: Vec<Vec<CellResult>> = OPPOSED_T.iter().map(|&t| opposed.iter().filter(|c| c.cell.intensity == t).cloned().collect()).collect();
    let scale = Scale::Diverging(k_limit(&opposed));
    let stable: Vec<String> = by_t.iter().map(|v| v.iter().filter(|c| c.stable).count().to_string()).collect();
    let cap_opposed = format!(
        "Signed curvature (red: left, the lateral force's side; blue: right, the lateral shift's side) of lateral force +t s {} dyn against lateral shift -t (1 - s) {} cm; axial shift {OPPOSED_AXIAL} cm.\n\
         Black: where the net turn changes sign. {grid} propulsions x {} values of s per panel; grey hatched: unstable; black dot: stable, not steady; stable cells {} of {} each.",
        p.max(),
        q.max(),
        spec.s.len(),
        stable.join(" / "),
        grid * spec.s.len()
    );
    figure(
        &svg("antagonistic.svg"),
        560,
        "Antagonistic configurations (not in the paper): lateral force against lateral shift",
        &cap_opposed,
        (1, 3),
        &mut |i, area| {
            let t = OPPOSED_T[i];
            let title = format!("{}  t = {t}: s = 1 is {} dyn left, s = 0 is {} cm right", panel_letter(i), t * p.max(), t * q.max());
            // Every cell of an opposed sweep has its s: a NaN would only mark a bug, off the chart.
            let axis = YAxis {
                desc: "s (1: lateral force only, 0: lateral shift only)",
                max: 1.0,
                of: &|c| c.cell.s.unwrap_or(f64::NAN),
            };
            heatmap(area, &title, &by_t[i], axis, scale, &zero_lines[i])
        },
    )?;
    let _ = writeln!(
        index,
        "## Antagonistic configurations\n\n![Antagonistic configurations](antagonistic.svg)\n\n{}\n\nWhere the net turn changes sign (straight-walking speed of the column): {}.\n\nData: antagonistic.csv (every cell; intensity is t), antagonistic_sign_change.csv (the black lines).\n",
        cap_opposed.replace('\n', " "),
        summary.join("; ")
    );
    timings.push(("antagonistic".to_string(), tf.elapsed().as_secs_f64()));

    let total = t0.elapsed().as_secs_f64();
    let _ = writeln!(
        index,
        "## Run\n\n{grid} x {grid} heatmaps; {} threads; {total:.1} s in all ({}).",
        rayon::current_num_threads(),
        timings.iter().map(|(n, t)| format!("{n} {t:.1} s")).collect::<Vec<_>>().join(", ")
    );
    write("README.md", &index)?;
    files.finish()?;
    let work = memo::counts();
    Ok(format!(
        "quadturn figures: wrote {} in {total:.1} s ({}); {} runs asked for, {} computed, {} warm-ups and {} straight walks shared, {:.1} M RK4 steps",
        out.display(),
        timings.iter().map(|(n, t)| format!("{n} {t:.1} s")).collect::<Vec<_>>().join(", "),
        work.asked,
        work.computed,
        work.warm_ups,
        work.straights,
        work.steps as f64 / 1e6
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiments::sweep::Cell;

    fn cell(f0: f64, s: f64, t: f64, k: Option<f64>) -> CellResult {
        CellResult {
            cell: Cell { index: 0, controls: Controls { propulsion: f0, ..Controls::default() }, intensity: t, s: Some(s) },
            stable: k.is_some(),
            failure: None,
            failure_time: None,
            speed: k.map(|_| f0 * SPEED_PER_DYN),
            straight_speed: None,
            straight_curvature: None,
            straight_baseline: true,
            curvature: k,
            curvature_spread: k.map(|_| 0.0),
            stride_frequency: None,
            stride_frequencies: [None; 4],
            strides: [0; 4],
            gait_locked: k.is_some(),
            steady: k.is_some(),
            duty_factors: [None; 4],
            duty_ratio_fore: None,
            duty_ratio_hind: None,
        }
    }

    #[test]
    fn the_sign_change_is_interpolated_between_steady_neighbours_only() {
        let cells = vec![
            // 100 dyn: -0.03 at s = 0.25, +0.01 at s = 0.5: zero three quarters of the way.
            cell(100.0, 0.0, 0.5, Some(-0.06)),
            cell(100.0, 0.25, 0.5, Some(-0.03)),
            cell(100.0, 0.5, 0.5, Some(0.01)),
            // 200 dyn: the cell between the two signs fell, so nothing is claimed there.
            cell(200.0, 0.0, 0.5, Some(-0.06)),
            cell(200.0, 0.25, 0.5, None),
            cell(200.0, 0.5, 0.5, Some(0.01)),
            // 300 dyn: every cell turns right.
            cell(300.0, 0.0, 0.5, Some(-0.06)),
            cell(300.0, 0.5, 0.5, Some(-0.01)),
            // Another t, which is not asked for.
            cell(100.0, 0.0, 1.0, Some(0.02)),
            cell(100.0, 0.5, 1.0, Some(-0.02)),
        ];
        assert_eq!(sign_changes(&cells, 0.5), vec![(100.0, 0.4375)]);
        assert_eq!(sign_changes(&cells, 1.0), vec![(100.0, 0.25)]);
        // The 200 and 300 dyn columns have no crossing: the line ends at 100 dyn.
        let lines = sign_change_lines(&[(100.0, 0.4375), (400.0, 0.5), (500.0, 0.55)], &[100.0, 200.0, 300.0, 400.0, 500.0]);
        assert_eq!(lines, vec![vec![(100.0 * SPEED_PER_DYN, 0.4375)], vec![(400.0 * SPEED_PER_DYN, 0.5), (500.0 * SPEED_PER_DYN, 0.55)]]);
    }
}
