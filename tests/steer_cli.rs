//! `quadturn steer` and `quadturn sequence`: reports, trajectories, one-line errors.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

fn quadturn(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_quadturn")).args(args).output().expect("binary runs");
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn steer_reports_json_and_writes_the_trajectory() {
    let dir = std::env::temp_dir().join(format!("quadturn-steer-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("corner.csv");
    let (code, out, err) = quadturn(&["steer", "--course", "corner", "--policy", "best", "--trajectory", csv.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in
        ["course", "policy", "ending", "reached", "time_to_goal", "fell", "path_error_rms", "path_error_max", "progress", "mean_speed", "configuration_time"]
    {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["reached"], true);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,yaw,speed,progress,path_error,desired_curvature,configuration,propulsion,bending,lateral_force,lateral_shift,axial_shift"
    );
    let rows: Vec<&str> = lines.collect();
    // One row per 10-ms control tick on the course.
    let t_goal = v["time_to_goal"].as_f64().unwrap();
    assert!((rows.len() as f64 - t_goal / 0.01).abs() < 2.0, "{} rows for {t_goal} s", rows.len());
    assert!(rows.iter().all(|r| r.split(',').count() == 14));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sequence_applies_a_schedule_file() {
    let schedule = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/schedules/zigzag.json");
    let (code, out, err) = quadturn(&["sequence", "--schedule", schedule, "--propulsion", "330", "--axial-shift", "1", "--duration", "16"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["applied"].as_array().unwrap().len(), 4);
    assert_eq!(v["segments"].as_array().unwrap().len(), 5);
    assert_eq!(v["fell"], false);
    assert!((v["duration"].as_f64().unwrap() - 16.0).abs() < 1e-9);
}

#[test]
fn bad_input_gets_one_line_naming_parameter_value_and_range() {
    let one = |args: &[&str], want: &str| {
        let (code, out, err) = quadturn(args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(want), "{args:?}: {err}");
    };
    one(&["steer"], "missing --course: valid range is one of point:X,Y, corner, circle:R, eight");
    one(&["steer", "--course", "circle:1"], "invalid radius = 1: valid range is [2, 100] cm");
    one(&["steer", "--course", "square"], "invalid course = 'square': valid range is one of point:X,Y, corner");
    one(&["steer", "--course", "corner", "--policy", "fastest"], "invalid policy = 'fastest': valid range is one of fixed:bending");
    one(&["steer", "--course", "corner", "--cruise", "5000"], "invalid cruise = 5000: valid range is [60, 1120] dyn");
    one(&["steer", "--course", "corner", "--adapt-speed", "maybe"], "invalid adapt-speed = 'maybe': valid range is one of yes, no");
    one(&["steer", "--course", "corner", "--max-time", "0"], "invalid max-time = 0: valid range is (0, 10000] s");
    one(&["sequence"], "missing --schedule");
    one(&["sequence", "--schedule", "/nonexistent/s.json"], "cannot read --schedule");
    let dir = std::env::temp_dir().join(format!("quadturn-seq-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, r#"{"steps": [{"t": 1, "set": {"bending": 3}}]}"#).unwrap();
    one(&["sequence", "--schedule", bad.to_str().unwrap()], "steps[0].set.bending: invalid bending = 3: valid range is [-2, 2] rad");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn steer_map_regenerates_the_shipped_turning_map_byte_for_byte() {
    let dir = std::env::temp_dir().join(format!("quadturn-steer-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("turning_map_data.rs");
    let (code, _, err) = quadturn(&["steer-map", "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    // One capacity line per configuration on stderr.
    assert_eq!(err.lines().filter(|l| l.contains("capacity by propulsion")).count(), 5, "{err}");
    let shipped = include_str!("../src/steering/turning_map_data.rs");
    assert!(std::fs::read_to_string(&out).unwrap() == shipped, "run `quadturn steer-map --out src/steering/turning_map_data.rs`: the shipped map is stale");
    let (code, _, err) = quadturn(&["steer-map"]);
    assert_eq!((code, err.trim()), (2, "quadturn: missing --out: valid form is a file path"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn steer_report_regenerates_docs_steering() {
    let dir = std::env::temp_dir().join(format!("quadturn-steer-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (code, table, err) = quadturn(&["steer-report", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("courses x 5 policies"), "{err}");
    // Every file of docs/steering, byte for byte (the table printed is steering.csv's summary).
    let docs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/steering");
    let mut names: Vec<String> = std::fs::read_dir(&docs).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert!(names.len() >= 9, "{names:?}");
    for name in &names {
        let fresh = std::fs::read(dir.join(name)).unwrap_or_default();
        assert!(fresh == std::fs::read(docs.join(name)).unwrap(), "{name}: run `quadturn steer-report --out docs/steering`");
    }
    assert!(table.lines().count() > 40, "{table}");
    std::fs::remove_dir_all(&dir).ok();
}
