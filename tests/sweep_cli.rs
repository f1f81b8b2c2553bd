//! `quadturn sweep`, `merge` and `figures`: determinism, shards, files, errors.
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};
use std::process::Command;

fn quadturn(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_quadturn")).args(args).output().expect("binary runs");
    (out.status.code().unwrap_or(-1), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadturn-test-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn sweep(out: &Path, extra: &[&str]) -> String {
    let o = out.to_str().unwrap();
    let mut args = vec!["sweep", "--strategy", "lateral-force", "--propulsion", "200:800:3", "--intensity", "0:300:4", "--axial-shift", "0,1", "--out", o];
    args.extend_from_slice(extra);
    let (code, _, err) = quadturn(&args);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("24 cells") || err.contains("cells (shard"), "{err}");
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn a_sweep_is_deterministic_and_its_shards_merge_back_exactly() {
    let whole = sweep(&tmp("whole.csv"), &[]);
    assert_eq!(whole, sweep(&tmp("again.csv"), &[]));
    let lines: Vec<&str> = whole.lines().skip(1).collect();
    assert!(whole.starts_with("# quadturn-sweep version=") && whole.lines().next().unwrap().contains(" shard=1/1 cells=24 rows=24 digest="), "{whole}");
    assert_eq!(lines.len(), 1 + 2 * 3 * 4);
    for col in [
        "propulsion",
        "bending",
        "lateral_force",
        "lateral_shift",
        "axial_shift",
        "stable",
        "failure",
        "speed",
        "curvature",
        "duty_ratio_fore",
        "duty_ratio_hind",
    ] {
        assert!(lines[0].split(',').any(|c| c == col), "missing column {col}");
    }
    assert!(lines.iter().skip(1).any(|l| l.contains(",true,")) && lines.iter().skip(1).any(|l| l.contains(",false,")));
    let shards: Vec<PathBuf> = (1..=3).map(|k| tmp(&format!("shard{k}.csv"))).collect();
    for (k, p) in shards.iter().enumerate() {
        sweep(p, &["--shard", &format!("{}/3", k + 1)]);
    }
    let merged = tmp("merged.csv");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    args.extend(shards.iter().map(|p| p.to_str().unwrap()));
    let (code, _, err) = quadturn(&args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), whole);
}

#[test]
fn json_output_and_pair_sweeps() {
    let out = tmp("pair.json");
    let (code, _, err) = quadturn(&[
        "sweep",
        "--pair",
        "bending+lateral-force",
        "--propulsion",
        "330:330:1",
        "--t",
        "0:0.2:2",
        "--s",
        "0:1:3",
        "--axial-shift",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!((v["sweep"]["shard"].as_str(), v["sweep"]["cells"].as_u64(), v["sweep"]["rows"].as_u64()), (Some("1/1"), Some(6), Some(6)));
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 6);
    // s = 0.5, t = 0.2: 0.2 rad of bending and 50 dyn of lateral force.
    let c = &cells[3]["cell"];
    assert_eq!((c["s"].as_f64(), c["controls"]["bending"].as_f64(), c["controls"]["lateral_force"].as_f64()), (Some(0.5), Some(0.2), Some(50.0)));
}

/// A CSV file as rows of (column name -> text); a sweep file's identity line is skipped.
fn csv_rows(text: &str) -> Vec<std::collections::HashMap<String, String>> {
    let mut lines = text.lines().skip_while(|l| l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines.map(|l| header.iter().map(|h| h.to_string()).zip(l.split(',').map(String::from)).collect()).collect()
}

#[test]
fn an_opposed_sweep_gives_the_second_strategy_the_negative_sign_and_each_cell_is_its_run() {
    let out = tmp("opposed.csv");
    let (code, _, err) = quadturn(&[
        "sweep",
        "--opposed",
        "lateral-force+lateral-shift",
        "--propulsion",
        "850:850:1",
        "--t",
        "0.3:0.3:1",
        "--s",
        "0:1:3",
        "--axial-shift",
        "0.4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("lateral-force-vs-lateral-shift") && err.contains("3 cells"), "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(!text.contains(",-0,"), "a negative zero in {text}");
    let rows = csv_rows(&text);
    let col = |r: usize, name: &str| rows[r][name].parse::<f64>().unwrap_or_else(|_| panic!("{name} of row {r}: '{}'", rows[r][name]));
    // s = 0, 0.5, 1: 0 dyn with -0.297 cm, 75 dyn with -0.1485 cm, 150 dyn with 0 cm.
    let magnitudes = [0, 1, 2].map(|r| (col(r, "lateral_force"), col(r, "lateral_shift")));
    for (got, want) in magnitudes.iter().zip([(0.0, -0.297), (75.0, -0.1485), (150.0, 0.0)]) {
        assert!((got.0 - want.0).abs() < 1e-12 && (got.1 - want.1).abs() < 1e-12, "{magnitudes:?}");
    }
    assert!(col(0, "curvature") < 0.0 && col(2, "curvature") > 0.0, "{text}");
    // The middle cell (both against each other) is what `quadturn run` gives for its controls.
    let (lf, ls) = (rows[1]["lateral_force"].as_str(), rows[1]["lateral_shift"].as_str());
    let (code, json, err) = quadturn(&["run", "--propulsion", "850", "--lateral-force", lf, "--lateral-shift", ls, "--axial-shift", "0.4", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    for (csv_name, json_name) in
        [("curvature", "curvature"), ("speed", "speed"), ("duty_ratio_fore", "duty_ratio_fore"), ("duty_ratio_hind", "duty_ratio_hind")]
    {
        assert_eq!(Some(col(1, csv_name)), v[json_name].as_f64(), "{csv_name}");
    }
}

#[test]
fn bad_opposed_input_is_one_line_with_exit_2_and_writes_nothing() {
    let out = tmp("never-opposed.csv");
    let o = out.to_str().unwrap();
    let grid = ["--propulsion", "850:850:1", "--t", "0:1:2", "--s", "0:1:3", "--axial-shift", "1", "--out", o];
    let with = |extra: &[&'static str]| -> Vec<&str> { [&["sweep"][..], extra, &grid[..]].concat() };
    for (args, wanted) in [
        (with(&["--opposed", "lateral-force"]), "invalid opposed = 'lateral-force': valid range is two different strategies joined by +"),
        (
            with(&["--opposed", "lateral-force+lateral-force"]),
            "invalid opposed = 'lateral-force+lateral-force': valid range is two different strategies joined by +",
        ),
        (with(&["--opposed", "lateral-force+wiggle"]), "invalid opposed = 'wiggle': valid range is one of bending, lateral-force, lateral-shift"),
        (with(&["--opposed", "lateral-force+lateral-shift", "--pair", "bending+lateral-force"]), "give one of --strategy, --pair and --opposed"),
        (with(&["--opposed", "lateral-force+lateral-shift", "--intensity", "0:1:2"]), "--intensity is for --strategy sweeps"),
        // Every cell's controls are checked against the body: a pair's maxima follow it (0.99 h
        // of lateral shift), so an axial shift past 0.4 D is what fails here.
        (
            with(&["--opposed", "lateral-force+lateral-shift", "--max-displacement", "2"]),
            "invalid axial-shift = 1: valid range is [0, 0.8] cm (for this body's maximal limb displacement D)",
        ),
        (
            vec![
                "sweep",
                "--opposed",
                "bending+lateral-force",
                "--propulsion",
                "850:850:1",
                "--t",
                "0:1.5:2",
                "--s",
                "0:1:3",
                "--axial-shift",
                "1",
                "--out",
                o,
            ],
            "invalid t = 1.5: valid range is [0, 1]",
        ),
        (
            vec!["sweep", "--opposed", "bending+lateral-force", "--propulsion", "850:850:1", "--t", "0:1:2", "--s", "-1:1:3", "--axial-shift", "1", "--out", o],
            "invalid s = -1: valid range is [0, 1]",
        ),
        (vec!["sweep", "--opposed", "bending+lateral-force", "--propulsion", "850:850:1", "--s", "0:1:3", "--axial-shift", "1", "--out", o], "missing --t"),
        (vec!["sweep", "--opposed", "--propulsion", "850:850:1"], "--opposed needs a value"),
    ] {
        let (code, _, err) = quadturn(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(wanted), "{err} lacks {wanted}");
        assert!(!err.contains("panicked"), "{err}");
    }
    assert!(!out.exists());
}

#[test]
fn bad_sweep_input_is_one_line_with_exit_2_and_writes_nothing() {
    let out = tmp("never.csv");
    let o = out.to_str().unwrap();
    for (args, wanted) in [
        (vec!["sweep", "--strategy", "wiggle", "--propulsion", "1:2:2", "--intensity", "0:1:2", "--axial-shift", "0", "--out", o], "strategy = 'wiggle'"),
        (vec!["sweep", "--strategy", "bending", "--propulsion", "300:500", "--intensity", "0:1:2", "--axial-shift", "0", "--out", o], "propulsion = '300:500'"),
        (
            vec!["sweep", "--strategy", "bending", "--propulsion", "300:500:2", "--intensity", "0:3:2", "--axial-shift", "0", "--out", o],
            "intensity = '0:3:2': valid range is [-2, 2] rad for bending (3 is outside)",
        ),
        (
            vec!["sweep", "--strategy", "bending", "--propulsion", "300:500:2", "--intensity", "0:1:2", "--axial-shift", "0", "--shard", "4/3", "--out", o],
            "shard = '4/3'",
        ),
        (
            vec!["sweep", "--pair", "bending+bending", "--propulsion", "300:500:2", "--t", "0:1:2", "--s", "0:1:2", "--axial-shift", "0", "--out", o],
            "invalid pair = 'bending+bending': valid range is two different strategies",
        ),
        (vec!["sweep", "--strategy", "bending", "--propulsion", "300:500:2", "--intensity", "0:1:2", "--out", o], "missing --axial-shift"),
    ] {
        let (code, _, err) = quadturn(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(wanted), "{err} lacks {wanted}");
    }
    assert!(!out.exists());
}

#[test]
fn figures_writes_every_figure_with_its_data() {
    let dir = tmp("figures");
    // Over an earlier run's directory with a note of the user's: the run replaces the one and
    // keeps the other.
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("fig6.csv"), "earlier").unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let (code, _, err) = quadturn(&["figures", "--out", dir.to_str().unwrap(), "--grid", "4"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
    // Every data file and the index carry the run's identity line, one for the whole run.
    let mut ids = std::collections::BTreeSet::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        let first = std::fs::read_to_string(&p).unwrap().lines().next().unwrap_or_default().to_string();
        match p.extension().and_then(|e| e.to_str()) {
            Some("csv") => ids.insert(first.trim_start_matches("# ").to_string()),
            Some("md") => ids.insert(first.trim_start_matches("<!-- ").trim_end_matches(" -->").to_string()),
            _ => false,
        };
    }
    assert_eq!(ids.len(), 1, "one run: {ids:?}");
    let id = ids.pop_first().unwrap();
    assert!(id.starts_with(&format!("quadturn-figures version={} grid=4 files=", env!("CARGO_PKG_VERSION"))) && id.contains(" digest="), "{id}");
    for f in [
        "fig5.svg",
        "fig6.svg",
        "fig7.svg",
        "fig8.svg",
        "fig9.svg",
        "fig10.svg",
        "fig11.svg",
        "antagonistic.svg",
        "fig5_bending.csv",
        "fig6.csv",
        "fig9.csv",
        "fig10.csv",
        "fig11.csv",
        "antagonistic.csv",
        "README.md",
    ] {
        let text = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|_| panic!("{f} missing"));
        assert!(text.len() > 100, "{f} too short");
        if f.ends_with(".svg") {
            // The paper's figures say they are regenerated; the new one says it is not the paper's.
            let mark = if f == "antagonistic.svg" { "(not in the paper)" } else { "(regenerated)" };
            assert!(text.starts_with("<svg") && text.contains(mark), "{f}");
        }
    }
    assert!(!std::fs::read_dir(&dir).unwrap().any(|e| e.unwrap().file_name().to_string_lossy().contains(".tmp-")));
    assert!(
        !std::fs::read_dir(dir.parent().unwrap()).unwrap().any(|e| e.unwrap().file_name().to_string_lossy().starts_with(".figures.")),
        "nothing left beside it"
    );
    // Every quoted maximum holds with the protocol doubled and refinement never lowers it.
    let maxima = csv_rows(&std::fs::read_to_string(dir.join("maxima.csv")).unwrap());
    for r in &maxima {
        let num = |k: &str| r[k].parse::<f64>().unwrap_or_else(|_| panic!("{k}: {r:?}"));
        assert!((num("doubled_curvature") - num("curvature")).abs() <= 0.05 * num("curvature"), "{r:?}");
        assert!((num("grid_doubled") - num("grid_curvature")).abs() <= 0.05 * num("grid_curvature"), "{r:?}");
        assert!(num("curvature") >= num("grid_curvature") && num("curvature") > 0.0, "{r:?}");
    }
    // The antagonistic figure: both turn directions among its cells, every sign change
    // inside [0, 1], and the index lists it with its data.
    let rows = csv_rows(&std::fs::read_to_string(dir.join("antagonistic.csv")).unwrap());
    let k: Vec<f64> = rows.iter().filter(|r| r["stable"] == "true").filter_map(|r| r["curvature"].parse().ok()).collect();
    assert!(k.iter().any(|&k| k > 0.0) && k.iter().any(|&k| k < 0.0), "{k:?}");
    assert!(rows.iter().all(|r| r["lateral_force"].parse::<f64>().unwrap() >= 0.0 && r["lateral_shift"].parse::<f64>().unwrap() <= 0.0));
    let changes = std::fs::read_to_string(dir.join("antagonistic_sign_change.csv")).unwrap();
    assert!(
        changes.starts_with("# quadturn-figures version=") && changes.lines().nth(1) == Some("t,propulsion,straight_walking_speed,s_sign_change"),
        "{changes}"
    );
    for r in csv_rows(&changes) {
        let s: f64 = r["s_sign_change"].parse().unwrap();
        assert!((0.0..=1.0).contains(&s), "{r:?}");
    }
    let index = std::fs::read_to_string(dir.join("README.md")).unwrap();
    assert!(index.contains("![Antagonistic configurations](antagonistic.svg)") && index.contains("antagonistic_sign_change.csv"), "{index}");
}

/// The small lateral-force sweep of these tests, whole or as shard K/N, written to `name`.
fn small(name: &str, shard: Option<&str>) -> (PathBuf, String) {
    let p = tmp(name);
    let text = match shard {
        Some(s) => sweep(&p, &["--shard", s]),
        None => sweep(&p, &[]),
    };
    (p, text)
}

fn merge_of(out: &Path, inputs: &[&Path]) -> (i32, String) {
    let mut args = vec!["merge".to_string(), "--out".into(), out.to_str().unwrap().into()];
    args.extend(inputs.iter().map(|p| p.to_str().unwrap().to_string()));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, _, err) = quadturn(&args);
    (code, err)
}

#[test]
fn json_shards_merge_back_byte_for_byte_in_cell_order() {
    let (_, whole) = small("whole.json", None);
    let shards: Vec<PathBuf> = (1..=3).map(|k| small(&format!("j{k}.json"), Some(&format!("{k}/3"))).0).collect();
    // Given in reverse order: the merge must sort the cells, not concatenate the files.
    let out = tmp("jmerged.json");
    let (code, err) = merge_of(&out, &[&shards[2], &shards[0], &shards[1]]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), whole);
    let v: serde_json::Value = serde_json::from_str(&whole).unwrap();
    let order: Vec<u64> = v["cells"].as_array().unwrap().iter().map(|c| c["cell"]["index"].as_u64().unwrap()).collect();
    assert_eq!(order, (0..24).collect::<Vec<u64>>());
}

#[test]
fn merge_refuses_every_broken_set_of_shards_with_exit_2_naming_the_file() {
    let shard = |k: usize| small(&format!("m{k}.csv"), Some(&format!("{k}/3"))).0;
    let (s1, s2, s3) = (shard(1), shard(2), shard(3));
    let out = tmp("refused.csv");
    let refused = |inputs: &[&Path], wanted: &str| {
        let _ = std::fs::remove_file(&out);
        let (code, err) = merge_of(&out, inputs);
        assert_eq!(code, 2, "{inputs:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(wanted), "{err} lacks {wanted}");
        assert!(!out.exists(), "a refused merge writes nothing");
    };
    refused(&[&s1, &s3], "missing shard 2/3");
    refused(&[&s1, &s2, &s2, &s3], "shard 2/3 given twice");
    // A shard of another sweep: same grid, another axial shift.
    let other = tmp("other.csv");
    let (code, _, err) = quadturn(&[
        "sweep",
        "--strategy",
        "lateral-force",
        "--propulsion",
        "200:800:3",
        "--intensity",
        "0:300:4",
        "--axial-shift",
        "0,0.5",
        "--shard",
        "2/3",
        "--out",
        other.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    refused(&[&s1, &other, &s3], &format!("{}: a shard of another sweep", other.display()));
    // Truncated: cut in the middle of a row, and cut at a row's end.
    let text = std::fs::read_to_string(&s2).unwrap();
    let cut = tmp("cut.csv");
    std::fs::write(&cut, &text[..text.len() - 20]).unwrap();
    refused(&[&s1, &cut, &s3], &format!("{}: truncated", cut.display()));
    let last_row = text.trim_end().rfind('\n').unwrap() + 1;
    std::fs::write(&cut, &text[..last_row]).unwrap();
    refused(&[&s1, &cut, &s3], &format!("{}: truncated: 7 rows where its identity line says 8", cut.display()));
    // CSV and JSON mixed; a file that is not a sweep file.
    let j2 = small("mj2.json", Some("2/3")).0;
    refused(&[&s1, &j2, &s3], &format!("{}: a JSON file among CSV files", j2.display()));
    let plain = tmp("plain.csv");
    std::fs::write(&plain, "cell,propulsion\n0,330\n").unwrap();
    refused(&[&s1, &plain, &s3], &format!("{}: not a sweep file", plain.display()));
    // All well: exit 0, byte for byte the unsharded file.
    let (code, err) = merge_of(&out, &[&s3, &s1, &s2]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), small("mwhole.csv", None).1);
}

#[test]
fn the_scaling_study_runs_in_shards_and_merges_to_the_unsharded_study() {
    let root = tmp("scaling");
    let _ = std::fs::remove_dir_all(&root);
    let (whole, sharded) = (root.join("whole"), root.join("sharded"));
    let common = ["scaling", "--rule", "allometric", "--masses", "25,300", "--grid", "4"];
    let run = |extra: &[&str], out: &Path| {
        let mut args: Vec<&str> = common.to_vec();
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--out", out.to_str().unwrap()]);
        let (code, _, err) = quadturn(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        err
    };
    let report = run(&[], &whole);
    assert!(report.contains("allometric rule, 2 masses, "), "{report}");
    for k in 1..=2 {
        run(&["--shard", &format!("{k}/2")], &sharded);
    }
    // Before every shard is merged, nothing is drawn; then the same study.
    assert!(!sharded.join("scaling.csv").exists());
    run(&["--from-shards"], &sharded);
    for name in ["scaling.csv", "bands.csv", "cells/300g-lateral-shift.json"] {
        assert_eq!(std::fs::read_to_string(sharded.join(name)).unwrap(), std::fs::read_to_string(whole.join(name)).unwrap(), "{name}");
    }
    let bands = std::fs::read_to_string(whole.join("bands.csv")).unwrap();
    assert_eq!(bands.lines().count(), 1 + 2 * 3, "{bands}");
    assert!(std::fs::read_to_string(whole.join("README.md")).unwrap().contains("| 300 g |"));
    // A missing shard is refused when merging.
    std::fs::remove_file(sharded.join("cells/25g-bending.shard-2-of-2.json")).unwrap();
    std::fs::remove_file(sharded.join("cells/25g-bending.json")).unwrap();
    let (code, _, err) = quadturn(&[&common[..], &["--from-shards", "--out", sharded.to_str().unwrap()]].concat());
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("missing shard 2/2"), "{err}");
    // Bad input is one line with exit code 2.
    for (args, wanted) in [
        (vec!["scaling", "--rule", "giant", "--out", "x"], "invalid rule = 'giant': valid range is one of similar, allometric"),
        (vec!["scaling", "--masses", "25,9000", "--out", "x"], "invalid mass = 9000: valid range is [10, 4000] g"),
        (vec!["scaling", "--grid", "2", "--out", "x"], "invalid grid = '2': valid range is [4, 60] cells per side"),
    ] {
        let (code, _, err) = quadturn(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(wanted), "{err} lacks {wanted}");
    }
}
