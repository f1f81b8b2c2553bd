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
