//! The `quadturn` binary: output formats, exit codes, one-line errors.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

fn quadturn(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_quadturn")).args(args).output().expect("binary runs");
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn json_run_has_every_documented_key() {
    let (code, out, err) = quadturn(&["run", "--propulsion", "330", "--lateral-force", "100", "--axial-shift", "1", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    for key in
        ["stable", "failure", "speed", "curvature", "curvature_spread", "stride_frequency", "duty_factors", "duty_ratio_fore", "duty_ratio_hind", "params"]
    {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["stable"], true);
    assert!(v["failure"].is_null());
    assert!(v["curvature"].as_f64().unwrap() > 0.0);
    for limb in ["LF", "RF", "LH", "RH"] {
        assert!(v["duty_factors"][limb].as_f64().unwrap() > 0.5);
    }
    assert_eq!(v["params"]["controls"]["lateral_force"], 100.0);
    assert_eq!(v["params"]["body"]["length"], 10.0);
}

#[test]
fn a_fall_is_a_result_not_an_error() {
    let (code, out, _) = quadturn(&["run", "--propulsion", "100", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["stable"], false);
    assert!(v["failure"].as_str().unwrap().contains("support lost"));
    assert!(v["curvature"].is_null());
}

#[test]
fn duration_is_the_total_simulated_time() {
    let (code, out, _) = quadturn(&["run", "--propulsion", "600", "--axial-shift", "1", "--duration", "5", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["duration"].as_f64().unwrap() - 5.0).abs() < 1e-9);
    let p = &v["protocol"];
    let total: f64 = ["warmup", "ramp", "settle", "measure"].iter().map(|k| p[k].as_f64().unwrap()).sum();
    assert!((total - 5.0).abs() < 1e-9);
}

#[test]
fn readable_summary_names_the_measures() {
    let (code, out, _) = quadturn(&["run", "--propulsion", "330", "--bending", "-0.2", "--axial-shift", "1"]);
    assert_eq!(code, 0);
    assert!(out.contains("result: stable") && out.contains("curvature") && out.contains("inner/outer"));
    // A negative bending is a right turn: negative curvature.
    let line = out.lines().find(|l| l.trim_start().starts_with("curvature")).unwrap();
    assert!(line.split_whitespace().nth(1).unwrap().starts_with('-'), "{line}");
}

#[test]
fn bad_input_exits_2_with_one_line_naming_parameter_value_and_range() {
    let cases: [(&[&str], &[&str]); 8] = [
        (&["run", "--propulsion", "-5"], &["propulsion", "-5", "[10, 2000] dyn"]),
        (&["run", "--propulsion", "nan"], &["propulsion = nan:", "[10, 2000] dyn"]),
        (&["run", "--propulsion", "330", "--lateral-shift", "1"], &["lateral-shift", "1", "(-1, 1) cm"]),
        (&["run", "--propulsion", "330", "--lateral-shift", "-1.5"], &["lateral-shift", "-1.5", "(-1, 1) cm"]),
        (&["run", "--propulsion", "330", "--bending", "3"], &["bending", "3", "[-2, 2] rad"]),
        (&["run", "--propulsion", "330", "--wobble", "1"], &["--wobble", "--propulsion"]),
        (&["run", "--propulsion", "330", "--axial-shift", "x"], &["axial-shift", "'x'", "[0, 2] cm"]),
        (&["run", "--propulsion", "330", "--duration", "-1"], &["duration", "-1", "(0, 100000] s"]),
    ];
    for (args, wanted) in cases {
        let (code, out, err) = quadturn(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        for w in wanted {
            assert!(err.contains(w), "{args:?}: '{err}' lacks '{w}'");
        }
    }
}

#[test]
fn help_lists_every_flag() {
    let (code, out, _) = quadturn(&["--help"]);
    assert_eq!(code, 0);
    for flag in ["--propulsion", "--bending", "--lateral-force", "--lateral-shift", "--axial-shift", "--duration", "--json"] {
        assert!(out.contains(flag), "{flag}");
    }
    // The readings' defaults are the model's (the extension limit's once read "touchdown" here
    // after the default became hybrid).
    let line = |flag: &str| out.lines().find(|l| l.trim_start().starts_with(flag)).unwrap_or_default().to_string();
    assert!(line("--displacement-reference").ends_with("(default hybrid)"), "{}", line("--displacement-reference"));
    assert!(line("--bending-frame").ends_with("(default segment)"));
    assert!(line("--bending-com").ends_with("(default mass-centre)"));
}
