//! The scorecard of readings (docs/MODEL.md, "Readings by the paper's statements"): every
//! reading of the ambiguous points that the Model section allows, judged against every
//! statement `quadturn claims` checks, on the same grids.
//!
//!     cargo run --release --example readings [-- quick | N] [--only NAME,...]
//!
//! `quick` runs the claims' small grids (seconds a reading), N the full grids with N
//! propulsions (the default, 24, is `quadturn claims`'s own). It prints one Markdown table: a
//! row per statement, a column per reading, each cell the verdict (H holds, p partly, - fails),
//! and a count of the statements each reading meets; then each reading's measures in full.

// The sweeps run on threads: native only (`wasm-pack test` builds the examples for wasm too,
// where this one has nothing to run).
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

use quadturn::experiments::claims::{evaluate, Grids, Report, Verdict};
use quadturn::model::params::{BendingCom, DisplacementReference, Variant};
use quadturn::Params;

/// A reading by its name in the table.
struct Reading {
    name: &'static str,
    variant: Variant,
}

fn readings() -> Vec<Reading> {
    use BendingCom::{Apex, MassCentre};
    use DisplacementReference::{Hybrid, NominalTarget, Touchdown};
    let v = |frame: f64, com, reference| Variant { bending_frame: frame, bending_com: com, displacement_reference: reference };
    vec![
        Reading { name: "frame 1 (segment)", variant: v(1.0, MassCentre, Hybrid) },
        Reading { name: "frame 0.75", variant: v(0.75, MassCentre, Hybrid) },
        Reading { name: "frame 0.5", variant: v(0.5, MassCentre, Hybrid) },
        Reading { name: "frame 0.25", variant: v(0.25, MassCentre, Hybrid) },
        Reading { name: "frame 0 (body)", variant: v(0.0, MassCentre, Hybrid) },
        Reading { name: "frame 1, COM apex", variant: v(1.0, Apex, Hybrid) },
        Reading { name: "frame 0.5, COM apex", variant: v(0.5, Apex, Hybrid) },
        Reading { name: "frame 0.5, limit touchdown", variant: v(0.5, MassCentre, Touchdown) },
        Reading { name: "frame 0.5, limit nominal", variant: v(0.5, MassCentre, NominalTarget) },
        Reading { name: "frame 1, limit touchdown", variant: v(1.0, MassCentre, Touchdown) },
        Reading { name: "frame 1, limit nominal", variant: v(1.0, MassCentre, NominalTarget) },
    ]
}

fn mark(v: Verdict) -> &'static str {
    match v {
        Verdict::Holds => "H",
        Verdict::Partly => "p",
        Verdict::Fails => "-",
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut grids = Grids::full();
    let mut only: Option<Vec<String>> = None;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "quick" => grids = Grids::quick(),
            "--only" => {
                i += 1;
                only = args.get(i).map(|s| s.split(',').map(str::to_string).collect());
            }
            n => match n.parse::<usize>() {
                Ok(n) if n >= 4 => grids = Grids::with(n),
                _ => {
                    eprintln!("readings: invalid argument '{n}': valid are quick, a number of propulsions >= 4, or --only NAME,...");
                    std::process::exit(2);
                }
            },
        }
        i += 1;
    }
    let chosen: Vec<Reading> = readings().into_iter().filter(|r| only.as_ref().is_none_or(|o| o.iter().any(|n| r.name.contains(n.as_str())))).collect();
    let mut reports: Vec<(&str, Report)> = Vec::new();
    for r in &chosen {
        let base = Params { variant: r.variant, ..Params::default() };
        match evaluate(&base, &grids, &|_| {}) {
            Ok(report) => {
                eprintln!(
                    "{}: {} hold, {} partly ({} runs, {:.0} s)",
                    r.name,
                    report.count(Verdict::Holds),
                    report.count(Verdict::Partly),
                    report.runs,
                    report.seconds
                );
                reports.push((r.name, report));
            }
            Err(e) => eprintln!("{}: {e}", r.name),
        }
    }
    let Some((_, first)) = reports.first() else { return };
    println!("| statement | {} |", reports.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(" | "));
    println!("| --- |{}", " --- |".repeat(reports.len()));
    for c in &first.claims {
        let cells: Vec<&str> = reports.iter().map(|(_, r)| r.get(c.id).map_or("?", |x| mark(x.verdict))).collect();
        println!("| `{}` | {} |", c.id, cells.join(" | "));
    }
    let score = |r: &Report| format!("{} H + {} p", r.count(Verdict::Holds), r.count(Verdict::Partly));
    println!("| **met** | {} |", reports.iter().map(|(_, r)| score(r)).collect::<Vec<_>>().join(" | "));
    for (name, r) in &reports {
        println!("\n## {name}\n");
        for c in &r.claims {
            println!("- `{}` [{}]: {}", c.id, c.verdict.word(), c.measured);
        }
    }
}
