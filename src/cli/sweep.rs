//! The `sweep`, `merge` and `figures` commands: parsing, progress on stderr, and output files
//! written whole or not at all (opened before the work, so that a bad path fails at once; results
//! are kept in memory, written to a temporary file and renamed, so an interrupted run leaves no
//! half-written file).

use super::args::{
    apply_model_option, apply_stride_option, as_typed, grid_error, invalid, model_option, model_option_names, out_of_range, parse_number, parse_shard, scan,
    stride_option, Arg, UsageError, STRIDE_OPTIONS,
};
use crate::experiments::sweep::{self, Kind, Strategy, SweepSpec};
use crate::experiments::sweep_file::{self, axis_error, parse_axis, GRID_FORM};
use crate::model::params::{spec, ParamId, Params};
use crate::model::protocol::Strides;
use crate::output::{OutputFile, Progress};
use std::path::{Path, PathBuf};

#[derive(Debug, PartialEq)]
pub struct SweepArgs {
    pub spec: SweepSpec,
    /// (k, n), 1-based.
    pub shard: Option<(usize, usize)>,
    pub out: PathBuf,
}

#[derive(Debug, PartialEq)]
pub struct MergeArgs {
    pub out: PathBuf,
    pub inputs: Vec<PathBuf>,
}

#[derive(Debug, PartialEq)]
pub struct FiguresArgs {
    pub out: PathBuf,
    /// Cells per side of the Fig. 5 and 7 heatmaps (the other figures scale with it).
    pub grid: usize,
}

const PAIR_FORM: &str = "two strategies joined by + (bending+lateral-force)";
const OPPOSED_FORM: &str = "two different strategies joined by + (lateral-force+lateral-shift: the first at +t s Max1, the second at -t (1 - s) Max2)";

fn usage(msg: String) -> UsageError {
    UsageError(msg)
}

fn strategy(name: &str, text: &str) -> Result<Strategy, UsageError> {
    Strategy::parse(text).ok_or_else(|| invalid(name, text, "one of bending, lateral-force, lateral-shift"))
}

fn range(name: &str, text: &str) -> Result<Vec<f64>, UsageError> {
    Ok(parse_axis(name, text)?)
}

pub fn parse_sweep(args: &[String]) -> Result<SweepArgs, UsageError> {
    let value_opts = ["strategy", "pair", "opposed", "propulsion", "intensity", "t", "s", "axial-shift", "shard", "out"];
    let known = |name: &str| {
        if value_opts.contains(&name) {
            Some(Arg::Value(match name {
                "strategy" => "bending | lateral-force | lateral-shift".into(),
                "pair" => PAIR_FORM.into(),
                "opposed" => OPPOSED_FORM.into(),
                "axial-shift" => "A[,B,...] cm, or A:B:N".into(),
                "shard" => "K/N with 1 <= K <= N".into(),
                "out" => "a file path (.csv, or .json for JSON)".into(),
                _ => GRID_FORM.into(),
            }))
        } else {
            stride_option(name).or_else(|| model_option(name))
        }
    };
    let mut names: Vec<String> = value_opts.iter().map(|n| format!("--{n}")).collect();
    names.extend(STRIDE_OPTIONS.iter().map(|n| format!("--{n}")));
    names.extend(model_option_names());
    let (pairs, _) = scan(args, &known, &names, false)?;
    let get = |n: &str| pairs.iter().find(|(k, _)| k == n).and_then(|(_, v)| v.clone());
    let need = |n: &str, form: &str| get(n).ok_or_else(|| usage(format!("missing --{n}: valid range is {form}")));
    let mut base = Params::default();
    let mut strides = Strides::default();
    for (name, value) in &pairs {
        let value = value.as_deref().unwrap_or("");
        if !value_opts.contains(&name.as_str()) && !apply_stride_option(&mut strides, name, value)? {
            apply_model_option(&mut base, name, value)?;
        }
    }
    let two = |name: &str, form: &str| -> Result<Option<(Strategy, Strategy)>, UsageError> {
        let Some(p) = get(name) else { return Ok(None) };
        let (a, b) = p.split_once('+').ok_or_else(|| invalid(name, &p, form))?;
        let (a, b) = (strategy(name, a)?, strategy(name, b)?);
        if a == b {
            return Err(invalid(name, &p, "two different strategies joined by +"));
        }
        Ok(Some((a, b)))
    };
    let kind = match (get("strategy"), two("pair", PAIR_FORM)?, two("opposed", OPPOSED_FORM)?) {
        (Some(s), None, None) => Kind::Single(strategy("strategy", &s)?),
        (None, Some((a, b)), None) => Kind::Pair(a, b),
        (None, None, Some((a, b))) => Kind::Opposed(a, b),
        (None, None, None) => return Err(usage("missing --strategy, --pair or --opposed: valid range is one of bending, lateral-force, lateral-shift, or two joined by + such as bending+lateral-force".into())),
        _ => return Err(usage("give one of --strategy, --pair and --opposed, not several".into())),
    };
    let propulsion = range("propulsion", &need("propulsion", GRID_FORM)?)?;
    let (intensity, s) = match kind {
        Kind::Single(_) => {
            for n in ["t", "s"] {
                if get(n).is_some() {
                    return Err(usage(format!("--{n} is for --pair and --opposed sweeps; a --strategy sweep takes --intensity")));
                }
            }
            (range("intensity", &need("intensity", GRID_FORM)?)?, vec![])
        }
        Kind::Pair(..) | Kind::Opposed(..) => {
            if get("intensity").is_some() {
                return Err(usage("--intensity is for --strategy sweeps; a --pair or --opposed sweep takes --t and --s".into()));
            }
            (range("t", &need("t", GRID_FORM)?)?, range("s", &need("s", GRID_FORM)?)?)
        }
    };
    let axial_text = need("axial-shift", "A[,B,...] cm")?;
    let axial_shift = parse_axis("axial-shift", &axial_text)
        .map_err(|_| invalid("axial-shift", &axial_text, &format!("A[,B,...] or A:B:N, numbers in {}", spec(ParamId::AxialShift).range_text())))?;
    let shard = get("shard").map(|t| parse_shard(&t)).transpose()?;
    let out = PathBuf::from(need("out", "a file path")?);
    let spec = SweepSpec { kind, propulsion, intensity, s, axial_shift, base, strides };
    if let Some(e) = axis_error(&spec) {
        return Err(grid_error(e.axis, &get(e.axis).unwrap_or_default(), &e.error, e.strategy.map(|s| s.name())));
    }
    spec.validate().map_err(|e| as_typed(e, &pairs))?;
    Ok(SweepArgs { spec, shard, out })
}

pub fn parse_merge(args: &[String]) -> Result<MergeArgs, UsageError> {
    let known = |name: &str| (name == "out").then(|| Arg::Value("a file path".into()));
    let (pairs, inputs) = scan(args, &known, &["--out".into()], true)?;
    let out = pairs.into_iter().find_map(|(_, v)| v).ok_or_else(|| usage("missing --out: valid form is a file path".into()))?;
    if inputs.is_empty() {
        return Err(usage("missing shard files: give the outputs of `quadturn sweep --shard K/N` to merge".into()));
    }
    Ok(MergeArgs { out: PathBuf::from(out), inputs: inputs.into_iter().map(PathBuf::from).collect() })
}

pub fn parse_figures(args: &[String]) -> Result<FiguresArgs, UsageError> {
    let known = |name: &str| match name {
        "out" => Some(Arg::Value("a directory".into())),
        "grid" => Some(Arg::Value("[4, 100] cells per side".into())),
        _ => None,
    };
    let (pairs, _) = scan(args, &known, &["--out".into(), "--grid".into()], false)?;
    let get = |n: &str| pairs.iter().find(|(k, _)| k == n).and_then(|(_, v)| v.clone());
    let out = get("out").ok_or_else(|| usage("missing --out: valid form is a directory".into()))?;
    let grid = match get("grid") {
        None => 40,
        Some(t) => {
            let g = parse_number("grid", &t, "[4, 100] cells per side")?;
            if !(g.fract() == 0.0 && (4.0..=100.0).contains(&g)) {
                return Err(out_of_range("grid", &t, "[4, 100] cells per side (a whole number)"));
            }
            g as usize
        }
    };
    Ok(FiguresArgs { out: PathBuf::from(out), grid })
}

fn is_json(path: &Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

pub fn sweep(a: &SweepArgs) -> i32 {
    let cells = a.spec.cells();
    let total = cells.iter().filter(|c| sweep::in_shard(c.index, a.shard)).count();
    let shard = a.shard.map_or(String::new(), |(k, n)| format!(" (shard {k}/{n})"));
    let two = a.spec.kind.two().is_some();
    note!(
        "quadturn sweep: {}, {} propulsion x {} {} x {}{} axial shift = {} cells{shard} on {} threads -> {}",
        a.spec.kind.label(),
        a.spec.propulsion.len(),
        a.spec.intensity.len(),
        if two { "t" } else { "intensity" },
        if two { format!("{} s x ", a.spec.s.len()) } else { String::new() },
        a.spec.axial_shift.len(),
        total,
        rayon::current_num_threads(),
        a.out.display()
    );
    // Opened before the work: a bad path fails now, not after hours. About 400 bytes a row.
    let per_row = if is_json(&a.out) { 1600 } else { 400 };
    let out = match OutputFile::create(&a.out, (total * per_row) as u64) {
        Ok(f) => f,
        Err(e) => {
            note!("quadturn: cannot write {}: {e}", a.out.display());
            return 1;
        }
    };
    let progress = Progress::new("sweep");
    let results = match sweep::run(&a.spec, a.shard, &|d, t| progress.update(d, t)) {
        Ok(r) => r,
        Err(e) => {
            note!("quadturn: {e}");
            return 2;
        }
    };
    let stable = results.iter().filter(|r| r.stable).count();
    if let Err(e) = out.commit(&sweep_file::render(&a.spec, a.shard, &results, is_json(&a.out))) {
        note!("quadturn: cannot write {}: {e}", a.out.display());
        return 1;
    }
    note!("quadturn sweep: {stable} of {} cells stable; wrote {}", results.len(), a.out.display());
    0
}

/// Shard files put back together in the sweep's order (`sweep_file::merge`, which refuses a
/// broken set with exit code 2).
pub fn merge(a: &MergeArgs) -> i32 {
    let out = match OutputFile::create(&a.out, 0) {
        Ok(f) => f,
        Err(e) => {
            note!("quadturn: cannot write {}: {e}", a.out.display());
            return 1;
        }
    };
    let mut files = Vec::with_capacity(a.inputs.len());
    for path in &a.inputs {
        match std::fs::read_to_string(path) {
            Ok(t) => files.push((path.display().to_string(), t)),
            Err(e) => {
                note!("quadturn: cannot read {}: {e}", path.display());
                return 1;
            }
        }
    }
    let text = match sweep_file::merge(&files, is_json(&a.out)) {
        Ok(t) => t,
        Err(e) => {
            note!("quadturn: merge refused: {e}");
            return 2;
        }
    };
    if let Err(e) = out.commit(&text) {
        note!("quadturn: cannot write {}: {e}", a.out.display());
        return 1;
    }
    note!("quadturn merge: {} files -> {}", a.inputs.len(), a.out.display());
    0
}

pub fn figures(a: &FiguresArgs) -> i32 {
    match crate::experiments::figures::generate(&a.out, a.grid) {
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
