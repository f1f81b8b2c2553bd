//! `quadturn scaling`: the three turning strategies, and bending with lateral force, on bodies
//! from a shrew to a cat (experiments::scaling), swept like the paper's heatmaps in each body's
//! own units, and where each strategy wins (docs/SCALING.md).
//!
//! For each mass the sweeps are the paper's at the body's scale: propulsion over the mouse's
//! 34-1350 dyn in body weights; each strategy's intensity from 0 to its maximum for the body
//! (`Strategy::max_for`); Fig. 6's axial shifts, 0-1.5 cm, in units of D (0-0.3 D); the pair
//! at s = 0.3, 0.5 and 0.7 with 0.2 D (the mouse's 1 cm). A cell counts where it is a steady
//! turn (`metrics::steady_curvature`) that holds a ten times longer settle, as on
//! Figs. 6, 8 and 9 (`confirm::envelope`). Speeds compare across sizes by
//! their Froude number v^2 / (g H), shown as the mouse's speed at the same Froude number (the
//! "mouse-equivalent speed"); curvatures by curvature x L.

use super::chart::*;
use super::{Curve, Res, AXIAL_SHIFTS, BIN};
use crate::experiments::confirm;
use crate::experiments::scaling::{froude, speed_at_froude, Rule};
use crate::experiments::sweep::{self, linspace, CellResult, Kind, SweepSpec};
use crate::experiments::sweep_file;
use crate::model::params::{Body, Params};
use crate::model::protocol::Strides;
use crate::output::{write_atomic, Progress};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The masses of the study by default (g).
pub const MASSES: [f64; 6] = [10.0, 25.0, 100.0, 300.0, 1000.0, 4000.0];
/// The mouse's heatmap propulsions (dyn) and the pair's axial shift (cm), scaled to each body
/// like Fig. 6's axial shifts.
const MOUSE_PROPULSION: (f64, f64) = (34.0, 1350.0);
const MOUSE_PAIR_AXIAL: f64 = 1.0;
/// The pair's weights s.
const PAIR_S: [f64; 3] = [0.3, 0.5, 0.7];
/// The paper's speed bands, mouse-equivalent (cm/s): bending best below 5, lateral force to 15,
/// lateral shift to 40.
const BANDS: [(f64, f64); 3] = [(0.0, 5.0), (5.0, 15.0), (15.0, 40.0)];
/// The kinds of the study, in this order in files and figures.
const KINDS: [&str; 4] = ["bending", "lateral-force", "lateral-shift", "bending+lateral-force"];
const KIND_COLOURS: [RGBColor; 4] = [RGBColor(27, 158, 119), RGBColor(217, 95, 2), RGBColor(117, 112, 179), RGBColor(231, 41, 138)];
const MASS_COLOURS: [RGBColor; 6] =
    [RGBColor(68, 1, 84), RGBColor(59, 82, 139), RGBColor(33, 145, 140), RGBColor(94, 201, 98), RGBColor(190, 190, 40), RGBColor(230, 120, 20)];

/// What to run: a rule, its masses, cells per side of each sweep, and a shard of every sweep.
pub struct Study<'a> {
    pub rule: &'a Rule,
    pub masses: Vec<f64>,
    pub grid: usize,
}

fn mass_label(m: f64) -> String {
    format!("{m}g")
}

/// The sweeps of one mass, each with its file name.
pub fn sweeps(rule: &Rule, mass: f64, grid: usize) -> Result<Vec<(String, SweepSpec)>, String> {
    let base = rule.params(mass, &Params::default()).map_err(|e| e.to_string())?;
    let b = &base.body;
    let t = Body::default();
    let weight = (b.mass * b.gravity) / (t.mass * t.gravity);
    let in_d = |a: f64| a * b.max_displacement / t.max_displacement;
    let axial: Vec<f64> = AXIAL_SHIFTS.iter().map(|&a| in_d(a)).collect();
    let propulsion = linspace(MOUSE_PROPULSION.0 * weight, MOUSE_PROPULSION.1 * weight, grid);
    let mut out = Vec::new();
    for kind in KINDS {
        let k = Kind::parse(kind).map_err(|e| e.to_string())?;
        let spec = match k {
            Kind::Single(s) => SweepSpec {
                kind: k,
                propulsion: propulsion.clone(),
                intensity: linspace(0.0, s.max_for(b), grid),
                s: vec![],
                axial_shift: axial.clone(),
                base,
                strides: Strides::default(),
            },
            _ => SweepSpec {
                kind: k,
                propulsion: propulsion.clone(),
                intensity: linspace(0.0, 1.0, grid),
                s: PAIR_S.to_vec(),
                axial_shift: vec![in_d(MOUSE_PAIR_AXIAL)],
                base,
                strides: Strides::default(),
            },
        };
        spec.validate().map_err(|e| format!("{kind} at {mass} g: {e}"))?;
        out.push((format!("{}-{kind}.json", mass_label(mass)), spec));
    }
    Ok(out)
}

/// One mass's best steady curvature per mouse-equivalent speed bin, per kind: (bin centre,
/// curvature x L, curvature).
struct MassSummary {
    mass: f64,
    body: Body,
    best: Vec<Vec<(f64, f64, f64)>>,
}

/// Each kind's best cell per 2-cm/s bin of mouse-equivalent speed that holds a ten times
/// longer settle (`confirm::envelope`, as Figs. 6, 8 and 9 count): the mouse-equivalent
/// speed is v sqrt(H0 / H), so those bins are bins of the body's own speed
/// BIN sqrt(H / H0) wide.
fn summarise(mass: f64, base: &Params, by_kind: &[Vec<CellResult>]) -> Res<MassSummary> {
    let body = base.body;
    let width = BIN * (body.height / Body::default().height).sqrt();
    let best = by_kind
        .iter()
        .map(|cells| {
            let cells: Vec<&CellResult> = cells.iter().collect();
            let setup = confirm::Setup { base: *base, strides: Strides::default() };
            let points = confirm::envelope(&setup, &cells, width).map_err(|er| er.to_string())?;
            Ok(points.iter().map(|p| ((p.speed / width) * BIN, p.curvature * body.length, p.curvature)).collect())
        })
        .collect::<Res<_>>()?;
    Ok(MassSummary { mass, body, best })
}

/// The best of `kinds` (indices into KINDS) in a band: (kind, curvature x L), or None.
fn winner(s: &MassSummary, (lo, hi): (f64, f64), kinds: &[usize]) -> Option<(usize, f64)> {
    kinds
        .iter()
        .filter_map(|&k| s.best[k].iter().filter(|(v, _, _)| *v >= lo && *v < hi).map(|&(_, kl, _)| (k, kl)).max_by(|a, b| a.1.total_cmp(&b.1)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The single strategy with the best curvature x L in each bin (index into KINDS), as (bin
/// centre, kind).
fn bin_winners(s: &MassSummary) -> Vec<(f64, usize)> {
    let mut out: Vec<(f64, usize, f64)> = Vec::new();
    for k in 0..3 {
        for &(v, kl, _) in &s.best[k] {
            match out.iter_mut().find(|w| w.0 == v) {
                Some(w) if kl > w.2 => *w = (v, k, kl),
                Some(_) => {}
                None => out.push((v, k, kl)),
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out.into_iter().map(|(v, k, _)| (v, k)).collect()
}

/// The lowest mouse-equivalent speed bin (its centre, cm/s) from `from` up in which strategy `b`
/// turns at least as sharply as strategy `a` (indices into KINDS), or in which `a` no longer
/// turns steadily at all while `b` does: where the paper's ordering hands over from `a` to `b`.
fn overtakes(s: &MassSummary, a: usize, b: usize, from: f64) -> Option<f64> {
    s.best[b]
        .iter()
        .filter(|(v, _, _)| *v >= from)
        .find(|(v, kb, _)| s.best[a].iter().find(|(u, _, _)| u == v).is_none_or(|(_, ka, _)| kb >= ka))
        .map(|(v, _, _)| *v)
}

/// Run (or, with `from_files`, read back) the study and write its cells, tables and figures to
/// `out`; the report line.
pub fn generate(study: &Study, out: &Path, shard: Option<(usize, usize)>, from_files: bool) -> Res<String> {
    let t0 = Instant::now();
    let cells_dir = out.join("cells");
    std::fs::create_dir_all(&cells_dir).map_err(|er| format!("cannot create {}: {er}", cells_dir.display()))?;
    let mut summaries = Vec::new();
    let mut runs = 0;
    for &mass in &study.masses {
        let mut by_kind = Vec::new();
        for (name, spec) in sweeps(study.rule, mass, study.grid)? {
            let path = cells_dir.join(&name);
            if from_files {
                let shards = shard_files(&cells_dir, &name)?;
                let text = if shards.is_empty() {
                    std::fs::read_to_string(&path).map_err(|er| format!("cannot read {}: {er}", path.display()))?
                } else {
                    let merged = sweep_file::merge(&shards, true)?;
                    write_atomic(&path, &merged).map_err(|er| format!("cannot write {}: {er}", path.display()))?;
                    merged
                };
                let (id, results) = sweep_file::read_json_results(&path.display().to_string(), &text)?;
                if id.spec != sweep_file::fingerprint(&spec) {
                    return Err(format!("{}: the cells of another sweep than {} at {mass} g with grid {}", path.display(), study.rule.name, study.grid));
                }
                by_kind.push(results);
                continue;
            }
            let label = format!("{} {mass} g {}", study.rule.name, name.trim_end_matches(".json"));
            let p = Progress::new(&label);
            let results = sweep::run(&spec, shard, &|d, t| p.update(d, t)).map_err(|er| er.to_string())?;
            runs += results.len();
            let file = match shard {
                Some((k, n)) => cells_dir.join(format!("{}.shard-{k}-of-{n}.json", name.trim_end_matches(".json"))),
                None => path,
            };
            write_atomic(&file, &sweep_file::render(&spec, shard, &results, true)).map_err(|er| format!("cannot write {}: {er}", file.display()))?;
            by_kind.push(results);
        }
        if shard.is_none() {
            let base = study.rule.params(mass, &Params::default()).map_err(|e| e.to_string())?;
            summaries.push(summarise(mass, &base, &by_kind)?);
        }
    }
    if let Some((k, n)) = shard {
        return Ok(format!(
            "quadturn scaling: shard {k}/{n}, {runs} cells in {:.1} s, in {}; when every shard is there, `quadturn scaling ... --from-shards` merges them and draws the figures",
            t0.elapsed().as_secs_f64(),
            cells_dir.display()
        ));
    }
    write_outputs(study, out, &summaries)?;
    let what = if from_files { "read back".to_string() } else { format!("{runs} cells run") };
    Ok(format!(
        "quadturn scaling: {} rule, {} masses, {what}, {:.1} s; wrote {}",
        study.rule.name,
        study.masses.len(),
        t0.elapsed().as_secs_f64(),
        out.display()
    ))
}

/// The shard files of sweep file `name` in `dir`, as (name, text), sorted.
fn shard_files(dir: &Path, name: &str) -> Res<Vec<(String, String)>> {
    let stem = format!("{}.shard-", name.trim_end_matches(".json"));
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|er| format!("cannot read {}: {er}", dir.display()))? {
        let p = entry.map_err(|er| er.to_string())?.path();
        if p.file_name().is_some_and(|f| f.to_string_lossy().starts_with(&stem)) {
            let text = std::fs::read_to_string(&p).map_err(|er| format!("cannot read {}: {er}", p.display()))?;
            out.push((p.display().to_string(), text));
        }
    }
    out.sort();
    Ok(out)
}

fn kind_title(k: usize) -> String {
    match Kind::parse(KINDS[k]) {
        Ok(Kind::Single(s)) => s.title().to_string(),
        _ => "Bending + lateral force".to_string(),
    }
}

fn write_outputs(study: &Study, out: &Path, summaries: &[MassSummary]) -> Res<()> {
    let write = |name: &str, text: &str| write_atomic(&out.join(name), text).map_err(|er| format!("cannot write {name}: {er}"));
    let rule = study.rule.name;
    // Every bin of every kind and mass.
    let mut csv = String::from("rule,mass,length,height,kind,equivalent_speed,froude,speed,max_curvature,max_curvature_x_length\n");
    for s in summaries {
        for (k, bins) in s.best.iter().enumerate() {
            for &(v, kl, kappa) in bins {
                let fr = froude(v, &Body::default());
                let _ =
                    writeln!(csv, "{rule},{},{},{},{},{v},{fr},{},{kappa},{kl}", s.mass, s.body.length, s.body.height, KINDS[k], speed_at_froude(fr, &s.body));
            }
        }
    }
    write("scaling.csv", &csv)?;
    // The winner of each band among the single strategies, and the pair's best there.
    let mut bands = String::from("rule,mass,band,winner,winner_curvature_x_length,runner_up,runner_up_curvature_x_length,pair_curvature_x_length\n");
    let mut table = String::new();
    let mut per_bin = String::new();
    for s in summaries {
        let mut cells = Vec::new();
        for &band in &BANDS {
            let w = winner(s, band, &[0, 1, 2]);
            let second = w.and_then(|(k, _)| winner(s, band, &[0, 1, 2].into_iter().filter(|&j| j != k).collect::<Vec<_>>()));
            let pair = winner(s, band, &[3]).map_or(String::new(), |(_, kl)| format!("{kl:.3}"));
            let name = |x: Option<(usize, f64)>| x.map_or(("none".to_string(), String::new()), |(k, kl)| (KINDS[k].to_string(), format!("{kl:.3}")));
            let ((wn, wk), (rn, rk)) = (name(w), name(second));
            let _ = writeln!(bands, "{rule},{},{}-{},{wn},{wk},{rn},{rk},{pair}", s.mass, band.0, band.1);
            cells.push(if wk.is_empty() { "none".to_string() } else { format!("{wn} {wk}") });
        }
        let first = overtakes(s, 0, 1, 0.0);
        let second = first.and_then(|v| overtakes(s, 1, 2, v));
        let at = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.0}"));
        let _ = writeln!(table, "| {} g | {} | {} | {} |", s.mass, cells.join(" | "), at(first), at(second));
        let letters: String = bin_winners(s).iter().map(|&(v, k)| format!("{v:.0}{}", ["B", "F", "S"][k])).collect::<Vec<_>>().join(" ");
        let _ = writeln!(per_bin, "| {} g | {letters} |", s.mass);
    }
    write("bands.csv", &bands)?;
    draw_bands(&out.join("bands.svg"), study, summaries)?;
    draw_curvature(&out.join("curvature.svg"), study, summaries)?;
    let mut index = String::new();
    let _ = writeln!(index, "# Turning strategies across body sizes: {rule}\n\n{}.\n", study.rule.description);
    let _ = writeln!(index, "Generated by `quadturn scaling --rule {rule} --grid {} --out DIR`. The winning single strategy and its best steady curvature x L (of the cells that hold a ten times longer settle) in each of the paper's bands (mouse-equivalent speed, cm/s), and the lowest speed bin (centre, mouse-equivalent cm/s) from which lateral force turns at least as sharply as bending, and lateral shift as lateral force:\n", study.grid);
    let _ = writeln!(index, "| mass | below 5 | 5-15 | 15-40 | lateral force >= bending from | lateral shift >= lateral force from |\n| --- | --- | --- | --- | --- | --- |\n{table}");
    let _ = writeln!(
        index,
        "The winner of every 2-cm/s bin of mouse-equivalent speed with a steady turn, by the bin's centre (cm/s; B bending, F lateral force, S lateral shift):\n\n| mass | bins |\n| --- | --- |\n{per_bin}"
    );
    let _ = writeln!(
        index,
        "![Bands](bands.svg)\n\n![Curvature](curvature.svg)\n\nData: scaling.csv (every bin), bands.csv (the table), cells/ (every cell, as sweep files)."
    );
    write("README.md", &index)
}

/// The winning single strategy per speed bin, one row per mass: over absolute speed (A) and
/// over the Froude number (B).
fn draw_bands(path: &Path, study: &Study, summaries: &[MassSummary]) -> Res<()> {
    let caption = format!(
        "Rule {}: the single strategy with the largest steady curvature x L in each speed bin (2 cm/s of mouse-equivalent speed), one row per body mass.\nA: absolute speed (log). B: Froude number v^2 / (g H) (log); the mouse's bands, 5 and 15 cm/s, are at Fr = 0.0083 and 0.075.",
        study.rule.name
    );
    let n = summaries.len() as f64;
    // The lowest bin drawn from a quarter of its width (a log axis has no 0).
    let left = |v: f64| (v - BIN / 2.0).max(BIN / 4.0);
    figure(path, 640, &format!("Which strategy turns sharpest, by body mass ({})", study.rule.name), &caption, (1, 2), &mut |i, area| {
        let x_of = |s: &MassSummary, v: f64| if i == 0 { speed_at_froude(froude(v, &Body::default()), &s.body) } else { froude(v, &Body::default()) };
        // From the slowest bin's left edge to the fastest one's right edge, over every mass.
        let edges = summaries.iter().flat_map(|s| bin_winners(s).into_iter().flat_map(move |(v, _)| [x_of(s, left(v)), x_of(s, v + BIN / 2.0)]));
        let (lo, hi) = edges.fold((f64::INFINITY, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
        let (lo, hi) = if lo < hi { (lo / 1.2, hi * 1.2) } else { (0.1, 1.0) };
        let x_desc = if i == 0 { "speed (cm/s)" } else { "Froude number v^2 / (g H)" };
        // A row per mass, each labelled, and room above the top one for the key.
        let rows = -0.6..n + 0.9;
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{} {}", panel_letter(i), if i == 0 { "absolute speed" } else { "Froude number" }), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d((lo..hi).log_scale(), rows)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_y_mesh()
            .x_desc(x_desc)
            // Ticks a unit apart (a row each); a tick off a row, if any, stays blank.
            .y_labels(summaries.len() + 2)
            .y_label_formatter(&|y| {
                let row = y.round();
                let s = summaries.get(row.max(0.0) as usize).filter(|_| (y - row).abs() < 1e-6);
                s.map_or(String::new(), |s| format!("{} g", s.mass))
            })
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        for (row, s) in summaries.iter().enumerate() {
            let y = row as f64;
            chart
                .draw_series(bin_winners(s).into_iter().map(|(v, k)| {
                    let (a, b) = (x_of(s, left(v)), x_of(s, v + BIN / 2.0));
                    Rectangle::new([(a, y - 0.4), (b, y + 0.4)], KIND_COLOURS[k].filled())
                }))
                .map_err(e)?;
        }
        for (k, &colour) in KIND_COLOURS.iter().enumerate().take(3) {
            chart
                .draw_series(std::iter::once(Circle::new((1e9, 1e9), 0, colour.filled())))
                .map_err(e)?
                .label(kind_title(k))
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(e)
    })
}

/// The best steady curvature x L over the mouse-equivalent speed, one line per mass, one panel
/// per kind.
fn draw_curvature(path: &Path, study: &Study, summaries: &[MassSummary]) -> Res<()> {
    let caption = format!(
        "Rule {}: the largest steady curvature x L per 2-cm/s bin of mouse-equivalent speed (the mouse's speed at the same Froude number), one line per body mass.\nUnder geometric similarity every line would be the mouse's; departures from it move them.",
        study.rule.name
    );
    let y_max = summaries.iter().flat_map(|s| s.best.iter().flatten().map(|b| b.1)).fold(0.5_f64, f64::max) * 1.1;
    figure(path, 980, &format!("Turning sharpness across body sizes ({})", study.rule.name), &caption, (2, 2), &mut |i, area| {
        let series: Vec<Series> = summaries
            .iter()
            .enumerate()
            .map(|(m, s)| Series {
                name: format!("{} g", s.mass),
                colour: MASS_COLOURS[m % MASS_COLOURS.len()],
                width: if s.mass == 25.0 { 3 } else { 2 },
                points: s.best[i].iter().map(|&(v, kl, _)| (v, kl)).collect::<Curve>(),
            })
            .collect();
        lines(area, &format!("{} {}", panel_letter(i), kind_title(i)), "mouse-equivalent speed (cm/s)", "curvature x L", y_max, &series, &[])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiments::scaling::rule;

    #[test]
    fn the_sweeps_of_a_mass_are_the_mouses_in_body_units() {
        let mouse = sweeps(rule("similar").unwrap(), 25.0, 5).unwrap();
        assert_eq!(
            mouse.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(),
            ["25g-bending.json", "25g-lateral-force.json", "25g-lateral-shift.json", "25g-bending+lateral-force.json"]
        );
        let (_, lf) = &mouse[1];
        assert_eq!((lf.propulsion[0], lf.propulsion[4], lf.intensity[4], lf.axial_shift.clone()), (34.0, 1350.0, 500.0, AXIAL_SHIFTS.to_vec()));
        let cat = sweeps(rule("similar").unwrap(), 3200.0, 5).unwrap();
        let (_, lf) = &cat[1];
        assert!((lf.propulsion[0] - 34.0 * 128.0).abs() < 1e-9 && (lf.intensity[4] - 500.0 * 128.0).abs() < 1e-6);
        let k = 128f64.powf(1.0 / 3.0);
        assert!((lf.axial_shift[5] - k).abs() < 1e-12 && (cat[3].1.axial_shift[0] - k).abs() < 1e-12);
        assert!(sweeps(rule("similar").unwrap(), 5000.0, 5).unwrap_err().contains("invalid mass = 5000"));
    }
}
