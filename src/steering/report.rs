//! `quadturn steer-report`: every policy on every course, as a table (CSV and Markdown) and one
//! SVG per course with the course and each policy's COM path (docs/STEERING.md).

use crate::model::geometry::unit;
use crate::model::params::Params;
use crate::model::strategy::Strategy;
use crate::output::write_atomic;
use crate::steering::course::{Course, CourseSpec};
use crate::steering::course_run::{run_course, Ending, SteerReport, TrajectoryPoint};
use crate::steering::policy::{Policy, PolicyKind, DEFAULT_CRUISE};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

/// The courses of the report.
pub const COURSES: [&str; 4] = ["corner", "circle:10", "circle:6", "eight:10"];
/// Cruise propulsions (dyn): about 20 cm/s, where the paper's choice is lateral shift, and about
/// 6 cm/s, where it is lateral force and bending is close.
pub const CRUISES: [f64; 2] = [DEFAULT_CRUISE, 200.0];

fn kinds() -> Vec<PolicyKind> {
    Strategy::ALL.map(PolicyKind::Fixed).into_iter().chain([PolicyKind::Paper, PolicyKind::Best]).collect()
}

const COLOURS: [RGBColor; 5] =
    [RGBColor(0x8e, 0x44, 0xad), RGBColor(0x16, 0xa0, 0x85), RGBColor(0xd3, 0x54, 0x00), RGBColor(0x1f, 0x5f, 0xbf), RGBColor(0xc0, 0x39, 0x2b)];

fn num(x: Option<f64>, d: usize) -> String {
    x.map_or("-".into(), |v| format!("{v:.d$}"))
}

fn ending(e: Ending) -> &'static str {
    match e {
        Ending::Reached => "reached",
        Ending::OffCourse => "reached, off course on the way",
        Ending::Missed => "missed the goal",
        Ending::Fell => "fell",
        Ending::TimeLimit => "time limit",
    }
}

/// Run the report into `out`; returns the Markdown table.
pub fn write(out: &Path) -> Result<String, String> {
    use rayon::prelude::*;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create '{}': {e}", out.display()))?;
    let jobs: Vec<(f64, &str, PolicyKind)> =
        CRUISES.iter().flat_map(|&f| COURSES.iter().flat_map(move |c| kinds().into_iter().map(move |k| (f, *c, k)))).collect();
    let base = Params::default();
    let runs: Result<Vec<(SteerReport, Vec<TrajectoryPoint>)>, String> = jobs
        .par_iter()
        .map(|&(f, c, k)| {
            let spec = CourseSpec::parse(c).map_err(|e| e.to_string())?;
            let policy = Policy::new(k, f, None).map_err(|e| e.to_string())?;
            run_course(&base, spec, policy, None).map_err(|e| e.to_string())
        })
        .collect();
    let runs = runs?;
    let mut csv =
        String::from("cruise,course,policy,adapt_speed,ending,time_to_goal,path_error_rms,path_error_max,progress,mean_speed,min_propulsion,configurations\n");
    let mut md = String::from("| cruise (dyn) | course | policy | ending | time to goal (s) | path error RMS / max (cm) | progress | mean speed (cm/s) | slowest F0 (dyn) | used (s) |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (r, _) in &runs {
        let used: Vec<String> = r.configuration_time.iter().map(|(k, t)| format!("{k} {t:.1}")).collect();
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{:.3},{:.2},{:.1},{}",
            r.cruise,
            r.course,
            r.policy,
            r.adapt_speed,
            ending(r.ending),
            num(r.time_to_goal, 2),
            num(r.path_error_rms, 2),
            num(r.path_error_max, 2),
            r.progress,
            r.mean_speed,
            r.min_propulsion,
            used.join("; ")
        );
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} / {} | {:.2} | {:.1} | {:.1} | {} |",
            r.cruise,
            r.course,
            r.policy,
            ending(r.ending),
            num(r.time_to_goal, 2),
            num(r.path_error_rms, 1),
            num(r.path_error_max, 1),
            r.progress,
            r.mean_speed,
            r.min_propulsion,
            used.join(", ")
        );
    }
    write_atomic(&out.join("steering.csv"), &csv).map_err(|e| e.to_string())?;
    for f in CRUISES {
        for c in COURSES {
            let label = CourseSpec::parse(c).map(|s| s.label()).unwrap_or_default();
            let mine: Vec<&(SteerReport, Vec<TrajectoryPoint>)> = runs.iter().filter(|(r, _)| r.course == label && r.cruise == f).collect();
            plot(&out.join(format!("steer-{}-{f}.svg", c.replace(':', "-"))), c, f, &mine)?;
        }
    }
    Ok(md)
}

fn plot(path: &Path, course: &str, cruise: f64, runs: &[&(SteerReport, Vec<TrajectoryPoint>)]) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<std::io::Error>| x.to_string();
    let spec = CourseSpec::parse(course).map_err(|x| x.to_string())?;
    // Every run lays the course out from its own start pose; draw each path in its course's
    // frame, so that all of them overlay one course drawn from the origin heading +x.
    let frames: Vec<(glam::DVec2, f64)> = runs.iter().map(|(r, _)| (glam::DVec2::new(r.start_pose[0], r.start_pose[1]), r.start_pose[2])).collect();
    let reference = Course::new(spec, glam::DVec2::ZERO, 0.0).map_err(|x| x.to_string())?;
    let local = |p: glam::DVec2, (o, yaw): (glam::DVec2, f64)| unit(-yaw).rotate(p - o);
    let mut lo = glam::DVec2::splat(f64::INFINITY);
    let mut hi = glam::DVec2::splat(f64::NEG_INFINITY);
    for p in reference.points.iter().chain(reference.arena.iter().flatten()) {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let pad = 0.15 * (hi - lo).max_element() + 2.0;
    let (lo, hi) = (lo - pad, hi + pad);
    // Equal scales on both axes: widen whichever range is short for the plot's 0.84 aspect.
    const ASPECT: f64 = 0.84;
    let (c, d) = (0.5 * (lo + hi), hi - lo);
    let side = d.x.max(d.y / ASPECT);
    let lo = glam::DVec2::new(c.x - 0.5 * side, c.y - 0.5 * side * ASPECT);
    let root = SVGBackend::new(path, (760, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("{course} at {cruise} dyn cruise: the course (grey) and each policy's COM path"), ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(44)
        .right_y_label_area_size(0)
        .build_cartesian_2d(lo.x..lo.x + side, lo.y..lo.y + side * ASPECT)
        .map_err(e)?;
    chart.configure_mesh().x_desc("x (cm)").y_desc("y (cm)").light_line_style(WHITE.mix(0.0)).draw().map_err(e)?;
    if let Some(a) = reference.arena {
        let mut pts: Vec<(f64, f64)> = a.iter().map(|p| (p.x, p.y)).collect();
        pts.push(pts[0]);
        chart
            .draw_series(LineSeries::new(pts, BLACK.stroke_width(3)))
            .map_err(e)?
            .label("arena walls")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLACK.stroke_width(3)));
    }
    chart
        .draw_series(LineSeries::new(reference.points.iter().map(|p| (p.x, p.y)), BLACK.mix(0.5).stroke_width(6)))
        .map_err(e)?
        .label("course")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLACK.mix(0.5).stroke_width(6)));
    for (k, ((r, traj), frame)) in runs.iter().zip(&frames).enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let label = format!("{}: {}{}", r.policy, ending(r.ending), r.time_to_goal.map_or(String::new(), |t| format!(" in {t:.1} s")));
        let pts: Vec<glam::DVec2> = traj.iter().map(|p| local(glam::DVec2::new(p.x, p.y), *frame)).collect();
        // Only the parts inside the plot: plotters would draw the rest along its border.
        let inside = |p: &glam::DVec2| p.x >= lo.x && p.x <= lo.x + side && p.y >= lo.y && p.y <= lo.y + side * ASPECT;
        let runs_inside = pts.split(|p| !inside(p)).filter(|r| r.len() > 1);
        for (n, part) in runs_inside.enumerate() {
            let series = chart.draw_series(LineSeries::new(part.iter().map(|p| (p.x, p.y)), colour.stroke_width(2))).map_err(e)?;
            if n == 0 {
                series.label(label.clone()).legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], colour.stroke_width(2)));
            }
        }
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).position(SeriesLabelPosition::UpperLeft).draw().map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}
