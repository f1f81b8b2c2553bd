//! The `scaling` command: the turning strategies across body sizes (experiments::scaling and
//! experiments::figures::scaling), sharded like a sweep.

use super::args::{invalid, out_of_range, parse_number, parse_shard, scan, Arg, UsageError};
use crate::experiments::figures::scaling::{generate, Study, MASSES};
use crate::experiments::scaling::{check_mass, rule, Rule};
use std::path::PathBuf;

#[derive(Debug, PartialEq)]
pub struct ScalingArgs {
    pub rule: &'static Rule,
    pub masses: Vec<f64>,
    pub grid: usize,
    pub shard: Option<(usize, usize)>,
    pub from_shards: bool,
    pub out: PathBuf,
}

const GRID: (usize, usize, usize) = (16, 4, 60);

pub fn parse_scaling(args: &[String]) -> Result<ScalingArgs, UsageError> {
    let known = |name: &str| match name {
        "rule" => Some(Arg::Value("similar | allometric | allometric-per-weight | limbs | trunk | width | per-weight".into())),
        "masses" => Some(Arg::Value("A[,B,...] g, from 10 to 4000".into())),
        "grid" => Some(Arg::Value(format!("[{}, {}] cells per side", GRID.1, GRID.2))),
        "shard" => Some(Arg::Value("K/N with 1 <= K <= N".into())),
        "from-shards" => Some(Arg::Flag),
        "out" => Some(Arg::Value("a directory".into())),
        _ => None,
    };
    let names: Vec<String> = ["--rule", "--masses", "--grid", "--shard", "--from-shards", "--out"].map(String::from).to_vec();
    let (pairs, _) = scan(args, &known, &names, false)?;
    let get = |n: &str| pairs.iter().find(|(k, _)| k == n).and_then(|(_, v)| v.clone());
    let rule = rule(&get("rule").unwrap_or_else(|| "allometric".into()))?;
    let masses = match get("masses") {
        None => MASSES.to_vec(),
        Some(text) => {
            let mut m = Vec::new();
            for x in text.split(',') {
                let v = parse_number("masses", x, "[10, 4000] g")?;
                check_mass(v).map_err(|e| out_of_range(&e.name, x, &e.range))?;
                m.push(v);
            }
            m
        }
    };
    let grid = match get("grid") {
        None => GRID.0,
        Some(t) => {
            let g = parse_number("grid", &t, "[4, 60] cells per side")?;
            if !(g.fract() == 0.0 && (GRID.1 as f64..=GRID.2 as f64).contains(&g)) {
                return Err(invalid("grid", &t, &format!("[{}, {}] cells per side (a whole number)", GRID.1, GRID.2)));
            }
            g as usize
        }
    };
    let shard = get("shard").map(|t| parse_shard(&t)).transpose()?;
    let from_shards = pairs.iter().any(|(k, _)| k == "from-shards");
    if from_shards && shard.is_some() {
        return Err(UsageError("give --shard (run one shard) or --from-shards (merge them and draw), not both".into()));
    }
    let out = PathBuf::from(get("out").ok_or_else(|| UsageError("missing --out: valid range is a directory".into()))?);
    Ok(ScalingArgs { rule, masses, grid, shard, from_shards, out })
}

pub fn scaling(a: &ScalingArgs) -> i32 {
    let study = Study { rule: a.rule, masses: a.masses.clone(), grid: a.grid };
    match generate(&study, &a.out, a.shard, a.from_shards) {
        Ok(report) => {
            note!("{report}");
            0
        }
        Err(e) => {
            note!("quadturn: {e}");
            1
        }
    }
}

pub fn help_usage() -> &'static str {
    "  quadturn scaling [--rule R] [--masses A,B,...] [--grid N] [--shard K/N | --from-shards] --out DIR\n"
}

pub fn help_text() -> String {
    format!(
        "`scaling` runs the three strategies and bending + lateral force on bodies from a shrew to a cat, in\n\
         each body's units (docs/SCALING.md): rules similar, allometric (default), allometric-per-weight, and\n\
         the allometric body's single departures limbs, trunk, width, per-weight; masses default to {} g;\n\
         --grid cells per side of each sweep (default {}). It writes every cell (cells/, sweep files), the\n\
         best curvature per speed bin (scaling.csv), the winner per band (bands.csv) and two figures.\n\
         --shard K/N runs one shard of every sweep; --from-shards merges them and draws.\n",
        MASSES.map(|m| m.to_string()).join(", "),
        GRID.0
    )
}
