//! The `claims` command: the paper's quantitative statements, each run and judged
//! (`experiments::claims`), as a readable list, JSON, or files for docs/REPRODUCTION.md.

use super::args::{apply_model_option, model_option, model_option_names, parse_number, scan, Arg, UsageError};
use crate::experiments::claims::{self, Grids};
use crate::model::params::Params;
use crate::output::write_atomic;
use std::path::PathBuf;

#[derive(Debug, PartialEq)]
pub struct ClaimsArgs {
    pub params: Params,
    pub grids: Grids,
    pub json: bool,
    /// Write claims.json and claims.md here as well.
    pub out: Option<PathBuf>,
}

pub fn help_usage() -> &'static str {
    "  quadturn claims [--quick | --grid N] [--json] [--out DIR] [model options]\n"
}

const GRID_RANGE: &str = "[6, 60] propulsions (a whole number)";

pub fn parse_claims(args: &[String]) -> Result<ClaimsArgs, UsageError> {
    let known = |name: &str| match name {
        "quick" | "json" => Some(Arg::Flag),
        "grid" => Some(Arg::Value(GRID_RANGE.into())),
        "out" => Some(Arg::Value("a directory".into())),
        _ => model_option(name),
    };
    let mut names: Vec<String> = ["--quick", "--grid", "--json", "--out"].iter().map(|s| s.to_string()).collect();
    names.extend(model_option_names());
    let (pairs, _) = scan(args, &known, &names, false)?;
    let mut params = Params::default();
    let (mut quick, mut json, mut grid, mut out) = (false, false, None, None);
    for (name, value) in &pairs {
        let value = value.as_deref().unwrap_or("");
        match name.as_str() {
            "quick" => quick = true,
            "json" => json = true,
            "out" => out = Some(PathBuf::from(value)),
            "grid" => {
                let g = parse_number("grid", value, GRID_RANGE)?;
                if !(g.fract() == 0.0 && (6.0..=60.0).contains(&g)) {
                    return Err(UsageError(format!("invalid grid = {g}: valid range is {GRID_RANGE}")));
                }
                grid = Some(g as usize);
            }
            _ => {
                apply_model_option(&mut params, name, value)?;
            }
        }
    }
    if quick && grid.is_some() {
        return Err(UsageError("--quick and --grid exclude each other: give one".into()));
    }
    params.validate().map_err(|e| UsageError(e.to_string()))?;
    let grids = match (quick, grid) {
        (true, _) => Grids::quick(),
        (false, Some(n)) => Grids::with(n),
        (false, None) => Grids::full(),
    };
    Ok(ClaimsArgs { params, grids, json, out })
}

pub fn claims(a: &ClaimsArgs) -> i32 {
    let report = match claims::evaluate(&a.params, &a.grids, &|stage| eprintln!("quadturn claims: {stage}")) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("quadturn: {e}");
            return 2;
        }
    };
    let json = serde_json::to_string_pretty(&report).unwrap_or_default();
    if let Some(dir) = &a.out {
        let written = std::fs::create_dir_all(dir)
            .and_then(|_| write_atomic(&dir.join("claims.json"), &format!("{json}\n")))
            .and_then(|_| write_atomic(&dir.join("claims.md"), &report.markdown()));
        if let Err(e) = written {
            eprintln!("quadturn: cannot write {}: {e}", dir.display());
            return 1;
        }
    }
    if a.json {
        println!("{json}");
    } else {
        print!("{}", report.text());
    }
    0
}
