//! The `steer`, `steer-map` and `sequence` commands: a course under a policy, the turning map
//! the pilot reads, and a schedule of control changes.

use super::args::emit;
use super::args::{apply_model_option, as_typed, invalid, model_option, model_option_names, out_of_range, parse_number, scan, Arg, UsageError};
use crate::model::params::{spec_by_name, Group, ParamError, Params, TABLE};
use crate::output::OutputFile;
use crate::steering::configuration::CONFIGURATIONS;
use crate::steering::course::{CourseSpec, DEFAULT_RADIUS};
use crate::steering::course_run::{self, TrajectoryPoint};
use crate::steering::policy::{Policy, PolicyKind, DEFAULT_CRUISE};
use crate::steering::report;
use crate::steering::schedule::{self, Schedule};
use crate::steering::turning_map;
use std::path::{Path, PathBuf};

#[derive(Debug, PartialEq)]
pub struct SteerArgs {
    pub params: Params,
    pub course: CourseSpec,
    pub policy: Policy,
    pub max_time: Option<f64>,
    pub trajectory: Option<PathBuf>,
}

#[derive(Debug, PartialEq)]
pub struct MapArgs {
    pub params: Params,
    pub out: PathBuf,
}

#[derive(Debug, PartialEq)]
pub struct ReportArgs {
    pub out: PathBuf,
}

#[derive(Debug, PartialEq)]
pub struct SequenceArgs {
    pub params: Params,
    pub schedule: Schedule,
    pub duration: f64,
    pub trajectory: Option<PathBuf>,
}

fn usage(msg: String) -> UsageError {
    UsageError(msg)
}

fn err(e: impl std::fmt::Display) -> UsageError {
    UsageError(e.to_string())
}

/// Options as (name, value), in order.
type Options = Vec<(String, Option<String>)>;

/// Scan the options of a command that runs the model: its own `opts`, then `extra` (the
/// controls, where the command takes them) and the model options, which set the parameters.
fn scan_with_model(args: &[String], opts: &[&str], known: &dyn Fn(&str) -> Option<Arg>, extra: &[String]) -> Result<(Options, Params), UsageError> {
    let mut names: Vec<String> = opts.iter().map(|o| format!("--{o}")).collect();
    names.extend(extra.iter().cloned());
    names.extend(model_option_names());
    let (pairs, _) = scan(args, known, &names, false)?;
    let mut params = Params::default();
    for (name, value) in &pairs {
        if !opts.contains(&name.as_str()) {
            apply_model_option(&mut params, name, value.as_deref().unwrap_or(""))?;
        }
    }
    params.validate().map_err(|e| as_typed(e, &pairs))?;
    Ok((pairs, params))
}

const MAX_TIME_RANGE: &str = "(0, 10000] s";
const YES_NO: &str = "yes, no";

pub fn parse_steer(args: &[String]) -> Result<SteerArgs, UsageError> {
    let opts = ["course", "policy", "cruise", "adapt-speed", "max-time", "trajectory"];
    let known = |name: &str| match name {
        "course" => Some(Arg::Value(CourseSpec::NAMES.into())),
        "policy" => Some(Arg::Value(PolicyKind::NAMES.into())),
        "cruise" => Some(Arg::Value("the turning map's propulsion range, dyn".into())),
        "adapt-speed" => Some(Arg::Value(YES_NO.into())),
        "max-time" => Some(Arg::Value(MAX_TIME_RANGE.into())),
        "trajectory" => Some(Arg::Value("a file path".into())),
        _ => model_option(name),
    };
    let (pairs, params) = scan_with_model(args, &opts, &known, &[])?;
    let get = |n: &str| pairs.iter().find(|(k, _)| k == n).and_then(|(_, v)| v.clone());
    let course =
        CourseSpec::parse(&get("course").ok_or_else(|| usage(format!("missing --course: valid range is one of {}", CourseSpec::NAMES)))?).map_err(err)?;
    let kind = PolicyKind::parse(&get("policy").unwrap_or_else(|| "paper".into())).map_err(err)?;
    let cruise = match get("cruise") {
        Some(v) => parse_number("cruise", &v, "the turning map's propulsion range, dyn")?,
        None => DEFAULT_CRUISE,
    };
    let adapt = match get("adapt-speed").as_deref() {
        None => None,
        Some("yes") => Some(true),
        Some("no") => Some(false),
        Some(v) => return Err(invalid("adapt-speed", v, &format!("one of {YES_NO}"))),
    };
    let policy = Policy::new(kind, cruise, adapt).map_err(err)?;
    let max_time = match get("max-time") {
        Some(v) => {
            let m = parse_number("max-time", &v, MAX_TIME_RANGE)?;
            if !(m.is_finite() && m > 0.0 && m <= 1e4) {
                return Err(out_of_range("max-time", &v, MAX_TIME_RANGE));
            }
            Some(m)
        }
        None => None,
    };
    Ok(SteerArgs { params, course, policy, max_time, trajectory: get("trajectory").map(PathBuf::from) })
}

pub fn parse_steer_map(args: &[String]) -> Result<MapArgs, UsageError> {
    let known = |name: &str| if name == "out" { Some(Arg::Value("a file path".into())) } else { model_option(name) };
    let mut names = vec!["--out".to_string()];
    names.extend(model_option_names());
    let (pairs, _) = scan(args, &known, &names, false)?;
    let mut params = Params::default();
    let mut out = None;
    for (name, value) in &pairs {
        let value = value.as_deref().unwrap_or("");
        if name == "out" {
            out = Some(PathBuf::from(value));
        } else {
            apply_model_option(&mut params, name, value)?;
        }
    }
    params.validate().map_err(|e| as_typed(e, &pairs))?;
    let out = out.ok_or_else(|| usage("missing --out: valid form is a file path".into()))?;
    Ok(MapArgs { params, out })
}

pub fn parse_steer_report(args: &[String]) -> Result<ReportArgs, UsageError> {
    let known = |name: &str| (name == "out").then(|| Arg::Value("a directory".into()));
    let (pairs, _) = scan(args, &known, &["--out".to_string()], false)?;
    let out = pairs.into_iter().find_map(|(_, v)| v).ok_or_else(|| usage("missing --out: valid form is a directory".into()))?;
    Ok(ReportArgs { out: PathBuf::from(out) })
}

pub fn steer_report(a: &ReportArgs) -> i32 {
    let t0 = std::time::Instant::now();
    match report::write(&a.out) {
        Ok(table) => {
            let code = emit(&table);
            note!(
                "steer-report: {} courses x 5 policies x {} cruise speeds in {:.1} s, written to {}",
                report::COURSES.len(),
                report::CRUISES.len(),
                t0.elapsed().as_secs_f64(),
                a.out.display()
            );
            code
        }
        Err(e) => {
            note!("quadturn: {e}");
            1
        }
    }
}

pub fn parse_sequence(args: &[String]) -> Result<SequenceArgs, UsageError> {
    let opts = ["schedule", "duration", "trajectory"];
    let known = |name: &str| match name {
        "schedule" => Some(Arg::Value("a JSON file path".into())),
        "duration" => Some(Arg::Value(schedule::DURATION_RANGE.into())),
        "trajectory" => Some(Arg::Value("a file path".into())),
        _ => spec_by_name(name).filter(|p| p.name == name).map(|p| Arg::Value(p.range_text())).or_else(|| model_option(name)),
    };
    let controls: Vec<String> = TABLE.iter().filter(|p| p.group == Group::Controls).map(|p| format!("--{}", p.name)).collect();
    let (pairs, params) = scan_with_model(args, &opts, &known, &controls)?;
    let get = |n: &str| pairs.iter().find(|(k, _)| k == n).and_then(|(_, v)| v.clone());
    let path = get("schedule").ok_or_else(|| usage("missing --schedule: valid form is a JSON file path".into()))?;
    let text = std::fs::read_to_string(&path).map_err(|e| usage(format!("cannot read --schedule '{path}': {e}")))?;
    let schedule = Schedule::from_json(&text, &params.body).map_err(|e| usage(format!("{path}: {e}")))?;
    let duration = match get("duration") {
        Some(v) => {
            let d = parse_number("duration", &v, schedule::DURATION_RANGE)?;
            schedule::check_duration(d).map_err(|e| out_of_range(&e.name, &v, &e.range))?;
            d
        }
        None => schedule.default_duration(&params),
    };
    Ok(SequenceArgs { params, schedule, duration, trajectory: get("trajectory").map(PathBuf::from) })
}

/// The output file at `path`, opened before the work (a bad path fails at once); None, with the
/// message printed, if it cannot be.
fn open_output(path: &Path, size_hint: u64) -> Result<OutputFile, i32> {
    OutputFile::create(path, size_hint).map_err(|e| {
        note!("quadturn: cannot write '{}': {e}", path.display());
        1
    })
}

fn commit_or_report(out: OutputFile, text: &str) -> i32 {
    let path = out.target().to_path_buf();
    match out.commit(text) {
        Ok(()) => 0,
        Err(e) => {
            note!("quadturn: cannot write '{}': {e}", path.display());
            1
        }
    }
}

/// Run `work` with the trajectory file (if asked for) opened first, then print its JSON report
/// and write the trajectory; the exit code.
fn report<R: serde::Serialize>(work: impl FnOnce() -> Result<(R, Vec<TrajectoryPoint>), ParamError>, trajectory: Option<&Path>, steering: bool) -> i32 {
    let out = match trajectory.map(|p| open_output(p, 1 << 20)).transpose() {
        Ok(o) => o,
        Err(code) => return code,
    };
    let (report, traj) = match work() {
        Ok(r) => r,
        Err(e) => {
            note!("quadturn: {e}");
            return 2;
        }
    };
    if let Some(out) = out {
        let code = commit_or_report(out, &course_run::trajectory_csv(&traj, steering));
        if code != 0 {
            return code;
        }
    }
    emit(&format!("{}\n", serde_json::to_string_pretty(&report).unwrap_or_default()))
}

pub fn steer(a: &SteerArgs) -> i32 {
    report(|| course_run::run_course(&a.params, a.course, a.policy, a.max_time), a.trajectory.as_deref(), true)
}

pub fn steer_map(a: &MapArgs) -> i32 {
    let out = match open_output(&a.out, 1 << 16) {
        Ok(o) => o,
        Err(code) => return code,
    };
    let map = match turning_map::measure_map(&a.params) {
        Ok(m) => m,
        Err(e) => {
            note!("quadturn: {e}");
            return 2;
        }
    };
    let text = map.to_rust_source();
    let code = commit_or_report(out, &text);
    if code == 0 {
        for (c, rows) in CONFIGURATIONS.iter().zip(&map.rows) {
            let caps: Vec<String> = rows.iter().map(|r| format!("{:.3}", r.capacity())).collect();
            note!("{:<28} capacity by propulsion: {}", c.id, caps.join(" "));
        }
    }
    code
}

pub fn sequence(a: &SequenceArgs) -> i32 {
    report(|| schedule::run(&a.params, &a.schedule, a.duration), a.trajectory.as_deref(), false)
}

/// Help lines for these commands.
pub fn help_usage() -> String {
    "  quadturn steer --course corner|circle:R|eight[:R]|point:X,Y [--policy P] [--cruise F0]\n\
     \x20                [--adapt-speed yes|no] [--max-time S] [--trajectory FILE.csv] [model options]\n\
     \x20 quadturn sequence --schedule FILE.json [--duration S] [--trajectory FILE.csv] [controls] [model options]\n\
     \x20 quadturn steer-map --out FILE.rs [model options]\n\
     \x20 quadturn steer-report --out DIR\n"
        .to_string()
}

pub fn help_text() -> String {
    format!(
        "`steer` walks a course with the pilot: a 90-degree corner in a 40 x 40 cm arena, one lap of a\n\
         circle of radius R cm, a figure eight of two laps of radius R (default {DEFAULT_RADIUS}), or to a point.\n\
         Policies: {} (default paper); the cruise propulsion\n\
         defaults to {DEFAULT_CRUISE} dyn; speed adaptation (slowing for sharp turns) is on for paper and best.\n\
         It prints a JSON report (time to goal, path error, falls) and writes the trajectory as CSV.\n\
         `sequence` applies a JSON schedule of control changes at given times or touchdowns (see\n\
         docs/STEERING.md) from a start at the given controls, and reports each segment.\n\
         `steer-map` measures the turning map the pilot reads (as Rust source: src/steering/turning_map_data.rs); `steer-report`\n\
         runs every policy on every course and writes a table and one SVG per course.\n",
        PolicyKind::NAMES
    )
}
