//! `cargo bench --bench cli`: whole processes of the release CLI, as a user runs them (start-up
//! and output included): the standard turning controls (propulsion 330 dyn, lateral force 100
//! dyn, axial shift 1 cm) for 30 s and 300 s, its peak memory at 100,000 s, and one
//! `quadturn figures` (Figs. 5-11 and the antagonistic figure, 40 x 40 heatmaps, on every core)
//! with its CPU time beside its wall time, and whether it wrote docs/figures byte for byte.

mod common;

use common::{median, run_child, ChildRun};

const BIN: &str = env!("CARGO_BIN_EXE_quadturn");

fn standard(duration: &str) -> ChildRun {
    let r = run_child(BIN, &["run", "--propulsion", "330", "--lateral-force", "100", "--axial-shift", "1", "--duration", duration, "--json"]);
    assert!(r.ok, "quadturn run --duration {duration} failed");
    r
}

fn main() {
    for (duration, reps) in [("30", 21), ("300", 9)] {
        let runs: Vec<ChildRun> = (0..reps).map(|_| standard(duration)).collect();
        let seconds: f64 = duration.parse().unwrap();
        let wall = median(runs.iter().map(|r| r.wall).collect());
        let cpu = median(runs.iter().map(|r| r.cpu).collect());
        println!(
            "quadturn run --duration {duration} --json (standard controls): median {:.2} ms per process, {:.0}x real time; {:.2} ms CPU ({reps} processes)",
            wall * 1e3,
            seconds / wall,
            cpu * 1e3
        );
    }
    let long = standard("100000");
    println!("quadturn run --duration 100000 --json: peak resident memory {:.0} MB, {:.1} s wall, {:.1} s CPU", long.max_rss as f64 / 1e6, long.wall, long.cpu);
    let dir = std::env::temp_dir().join(format!("quadturn-bench-figures-{}", std::process::id()));
    let figures = run_child(BIN, &["figures", "--out", dir.to_str().expect("a UTF-8 temporary path")]);
    assert!(figures.ok, "quadturn figures failed");
    let same = same_as_committed(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "quadturn figures: {:.1} s wall, {:.1} s CPU on {} cores, peak resident memory {:.0} MB",
        figures.wall,
        figures.cpu,
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        figures.max_rss as f64 / 1e6
    );
    println!("quadturn figures against docs/figures: {same}");
}

/// Whether a figures run wrote what docs/figures holds: every file byte for byte but the index,
/// whose run line records the run's timings (speed work must leave the rest as it is).
fn same_as_committed(dir: &std::path::Path) -> String {
    let committed = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures");
    let Ok(entries) = std::fs::read_dir(&committed) else { return format!("{} not found", committed.display()) };
    let mut names: Vec<String> = entries.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| n != "README.md").collect();
    names.sort();
    let differ: Vec<&String> = names.iter().filter(|n| std::fs::read(committed.join(n)).ok() != std::fs::read(dir.join(n)).ok()).collect();
    if differ.is_empty() {
        format!("all {} data files and figures byte for byte the same", names.len())
    } else {
        format!("{} of {} files differ: {}", differ.len(), names.len(), differ.iter().map(|n| n.as_str()).collect::<Vec<_>>().join(", "))
    }
}
