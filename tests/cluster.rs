//! examples/cluster: the Slurm recipe run as Slurm would run it (its scripts under bash with the
//! job array's variables set, `sbatch` itself a stand-in that records what it is asked).
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const BIN: &str = env!("CARGO_BIN_EXE_quadturn");
const GRID: &str = "--strategy lateral-force --propulsion 200:800:3 --intensity 0:300:4 --axial-shift 0,1";

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadturn-cluster-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn script(name: &str) -> String {
    format!("{ROOT}/examples/cluster/{name}")
}

/// The shard count and the array range the array script declares.
fn declared() -> (String, String) {
    let text = std::fs::read_to_string(script("sweep-array.sbatch")).unwrap();
    let shards = text.lines().find_map(|l| l.strip_prefix("SHARDS=")).expect("SHARDS=N").to_string();
    let array = text.lines().find_map(|l| l.strip_prefix("#SBATCH --array=")).expect("#SBATCH --array=").to_string();
    (shards, array)
}

/// Array task `k` as Slurm starts it, in an array of `count` tasks (what `--array` selected).
fn task(dir: &Path, k: usize, count: usize) -> std::process::Child {
    Command::new("bash")
        .arg(script("sweep-array.sbatch"))
        .env("SLURM_ARRAY_TASK_ID", k.to_string())
        .env("SLURM_ARRAY_TASK_COUNT", count.to_string())
        .env("SLURM_CPUS_PER_TASK", "1")
        .env("QUADTURN", BIN)
        .env("SWEEP_ARGS", GRID)
        .env("SWEEP_DIR", dir)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("bash runs")
}

fn finish(t: std::process::Child) -> (bool, String) {
    let out = t.wait_with_output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn merge(dir: &Path) -> String {
    let out = Command::new("bash").arg(script("merge.sbatch")).env("QUADTURN", BIN).env("SWEEP_DIR", dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read_to_string(dir.join("sweep.csv")).unwrap()
}

fn unsharded(dir: &Path) -> String {
    let whole = dir.join("whole.csv");
    let mut args: Vec<&str> = vec!["sweep"];
    args.extend(GRID.split(' '));
    let w = whole.to_str().unwrap();
    args.extend(["--out", w]);
    let out = Command::new(BIN).args(&args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    std::fs::read_to_string(whole).unwrap()
}

#[test]
fn the_array_merges_to_the_unsharded_sweep_and_any_subset_of_its_tasks_can_be_rerun() {
    let (shards, array) = declared();
    assert_eq!(array, format!("1-{shards}"), "one shard count for the array and the tasks");
    let n: usize = shards.parse().unwrap();
    let dir = tmp("array");
    let tasks: Vec<_> = (1..=n).map(|k| task(&dir, k, n)).collect();
    for t in tasks {
        let (ok, log) = finish(t);
        assert!(ok, "{log}");
        // Not a terminal: plain progress lines, no carriage returns.
        assert!(!log.contains('\r') && log.contains("cells"), "{log}");
    }
    let whole = unsharded(&tmp("whole"));
    assert_eq!(merge(&dir), whole);
    // Two tasks fail; `sbatch --array=3,7` runs them again, an array of two tasks.
    for k in [3, 7] {
        std::fs::remove_file(dir.join(format!("shard-{k}-of-{n}.csv"))).unwrap();
    }
    std::fs::remove_file(dir.join("sweep.csv")).unwrap();
    let rerun: Vec<_> = [3, 7].into_iter().map(|k| task(&dir, k, 2)).collect();
    for t in rerun {
        let (ok, log) = finish(t);
        assert!(ok, "a rerun task: {log}");
    }
    assert_eq!(merge(&dir), whole);
    // A task outside the shards is refused, naming them.
    let (ok, log) = finish(task(&dir, n + 1, n + 1));
    assert!(!ok && log.contains(&format!("is not one of the {n} shards")), "{log}");
}

#[test]
fn submit_sends_the_declared_array_and_a_merge_that_dies_with_a_failed_task() {
    let dir = tmp("submit");
    // A stand-in for sbatch: it records its arguments and answers a job id, as --parsable does.
    let log = dir.join("sbatch.log");
    let fake = dir.join("sbatch");
    std::fs::write(&fake, format!("#!/bin/bash\necho \"$*\" >> '{}'\necho 4242\n", log.display())).unwrap();
    assert!(Command::new("chmod").arg("+x").arg(&fake).status().unwrap().success());
    let path = format!("{}:{}", dir.display(), std::env::var("PATH").unwrap_or_default());
    let out = Command::new("bash").arg(script("submit.sh")).env("PATH", &path).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let calls = std::fs::read_to_string(&log).unwrap();
    let lines: Vec<&str> = calls.lines().collect();
    let (shards, _) = declared();
    assert_eq!(lines.len(), 2, "{calls}");
    assert!(lines[0].starts_with(&format!("--parsable --array=1-{shards} ")) && lines[0].ends_with("sweep-array.sbatch"), "{calls}");
    assert!(lines[1].starts_with("--dependency=afterok:4242 --kill-on-invalid-dep=yes ") && lines[1].ends_with("merge.sbatch"), "{calls}");
    // Submitted by hand, the merge job carries the option itself.
    let merge = std::fs::read_to_string(script("merge.sbatch")).unwrap();
    assert!(merge.lines().any(|l| l == "#SBATCH --kill-on-invalid-dep=yes"), "{merge}");
}
