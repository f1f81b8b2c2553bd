//! The `quadturn` command line: argument parsing, help generated from the parameter table,
//! and the readable and JSON reports. `src/bin/quadturn.rs` only calls [`main`].

use crate::params::{spec, spec_by_name, BendingCom, BendingFrame, DisplacementReference, Group, ParamId, Params, TABLE};
use crate::protocol::{self, Outcome, Protocol};
use std::fmt::Write as _;

/// Bad command-line input: printed as one line on stderr, exit code 2.
#[derive(Debug, PartialEq)]
pub struct UsageError(pub String);

/// What the command line asked for.
#[derive(Debug, PartialEq)]
pub enum Command {
    Help(String),
    Run(RunArgs),
    Sweep(crate::cli_sweep::SweepArgs),
    Merge(crate::cli_sweep::MergeArgs),
    Figures(crate::cli_sweep::FiguresArgs),
    Steer(crate::cli_steer::SteerArgs),
    SteerMap(crate::cli_steer::MapArgs),
    Sequence(crate::cli_steer::SequenceArgs),
    SteerReport(crate::cli_steer::ReportArgs),
}

#[derive(Debug, PartialEq)]
pub struct RunArgs {
    pub params: Params,
    /// Total simulated time (s); None for the protocol's default.
    pub duration: Option<f64>,
    pub json: bool,
}

const VARIANT_FLAGS: [(&str, &[&str], &str); 3] = [
    ("displacement-reference", &["touchdown", "nominal-target"], "where the extension limit D is measured from"),
    ("bending-frame", &["segment", "body"], "frame of each limb's propulsion under bending"),
    ("bending-com", &["mass-centre", "apex"], "COM of the bent body"),
];

const DURATION_RANGE: &str = "(0, 100000] s";

/// The text of `quadturn --help`.
pub fn help() -> String {
    let mut s = String::new();
    let _ = writeln!(s, "quadturn: the neuromechanical model of mouse walking and turning (CGS units: cm, g, s, dyn).");
    let _ = writeln!(s);
    let _ = writeln!(s, "Usage:");
    let _ = writeln!(s, "  quadturn run --propulsion F0 [--bending RAD] [--lateral-force DYN] [--lateral-shift CM]");
    let _ = writeln!(s, "               [--axial-shift CM] [--duration S] [--json] [model options]");
    let _ = writeln!(s, "  quadturn sweep --strategy bending|lateral-force|lateral-shift --propulsion A:B:N --intensity A:B:N");
    let _ = writeln!(s, "                 --axial-shift A[,B,...] [--shard K/N] --out FILE [model options]");
    let _ = writeln!(s, "  quadturn sweep --pair S1+S2 --propulsion A:B:N --t A:B:N --s A:B:N --axial-shift A[,B,...]");
    let _ = writeln!(s, "                 [--shard K/N] --out FILE [model options]");
    let _ = writeln!(s, "  quadturn sweep --opposed S1+S2 --propulsion A:B:N --t A:B:N --s A:B:N --axial-shift A[,B,...]");
    let _ = writeln!(s, "                 [--shard K/N] --out FILE [model options]");
    let _ = writeln!(s, "  quadturn merge --out FILE SHARD_FILE...");
    let _ = writeln!(s, "  quadturn figures --out DIR [--grid N]");
    s.push_str(&crate::cli_steer::help_usage());
    let _ = writeln!(s, "  quadturn --help");
    let _ = writeln!(s);
    let _ = writeln!(s, "`run` walks straight at the given propulsion, ramps the turning asymmetry in, lets it settle");
    let _ = writeln!(s, "and measures speed, Menger curvature, stride frequency and duty factors. Positive bending,");
    let _ = writeln!(s, "lateral force and lateral shift turn left; negative values give the mirror-image right turn.");
    let _ = writeln!(s, "A run that falls is a result (stable: false), not an error. Bad input exits with code 2.");
    let _ = writeln!(s);
    let _ = writeln!(s, "`sweep` runs that protocol on every cell of a grid, on every core: A:B:N is N values from A to");
    let _ = writeln!(s, "B inclusive; the intensity is in the strategy's unit (rad, dyn, cm); a pair sets the first");
    let _ = writeln!(s, "strategy to t s Max1 and the second to t (1 - s) Max2 (maxima 2 rad, 500 dyn, 0.99 cm). FILE is");
    let _ = writeln!(s, "CSV (a header row, then one row per cell), or JSON if it ends in .json. --opposed sets the second");
    let _ = writeln!(s, "strategy to -t (1 - s) Max2 instead, against the first (the antagonistic configurations).");
    let _ = writeln!(s, "--shard K/N runs every N-th cell from the K-th; `merge` puts shards back in the sweep's order, equal");
    let _ = writeln!(s, "to the unsharded file. `figures` regenerates Figs. 5-11 and the antagonistic figure as SVG, with");
    let _ = writeln!(s, "their data as CSV (--grid: cells per side of the heatmaps, default 40, range [4, 100]). Files");
    let _ = writeln!(s, "are written whole or not at all.");
    let _ = writeln!(s);
    s.push_str(&crate::cli_steer::help_text());
    let section = |s: &mut String, title: &str, group: Group| {
        let _ = writeln!(s);
        let _ = writeln!(s, "{title}:");
        for p in TABLE.iter().filter(|p| p.group == group) {
            let flag = format!("--{} {}", p.name, p.unit.to_uppercase().replace("/", "_").replace("^2", "2"));
            let _ = writeln!(s, "  {flag:<26} {} ({}), range {}, default {}", p.doc, p.symbol, p.range_text(), p.default);
        }
    };
    section(&mut s, "Controls", Group::Controls);
    let _ = writeln!(s, "  {:<26} total simulated time: warm-up, ramp, settle and measurement together, range {},", "--duration S", DURATION_RANGE);
    let _ = writeln!(s, "  {:<26} default long enough for the protocol at that speed: {} strides of about", "", protocol::DEFAULT_STRIDES);
    let _ = writeln!(s, "  {:<26} 230 (D - a) / D / F0 s each (warm-up, ramp, settle, measure: {})", "", protocol::STRIDES_TEXT);
    let _ = writeln!(s, "  {:<26} print one JSON object instead of the summary", "--json");
    section(&mut s, "Body (Table 1 of the paper)", Group::Body);
    section(&mut s, "Numerics", Group::Numerics);
    let _ = writeln!(s);
    let _ = writeln!(s, "Model options (readings of ambiguous points; see docs/MODEL.md):");
    for (name, values, doc) in VARIANT_FLAGS {
        let _ = writeln!(s, "  --{name:<24} {doc}: {} (default {})", values.join(" | "), values[0]);
    }
    s
}

pub(crate) fn parse_number(name: &str, text: &str, range: &str) -> Result<f64, UsageError> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| UsageError(format!("invalid {name} = '{text}': not a number; valid range is {range}")))
}

/// What an option takes.
pub(crate) enum Arg {
    Flag,
    /// A value, with its valid range or form for error messages.
    Value(String),
}

/// `--name value`, `--name=value` and `--flag`, each name at most once, in order; the rest
/// positional (only where `positional` allows it).
/// Options as (name, value) in order, and the positional arguments.
pub(crate) type Scanned = (Vec<(String, Option<String>)>, Vec<String>);

pub(crate) fn scan(args: &[String], known: &dyn Fn(&str) -> Option<Arg>, names: &[String], positional: bool) -> Result<Scanned, UsageError> {
    let mut pairs: Vec<(String, Option<String>)> = Vec::new();
    let mut rest = Vec::new();
    let mut k = 0;
    while k < args.len() {
        let arg = args[k].as_str();
        k += 1;
        let Some(flag) = arg.strip_prefix("--") else {
            if positional {
                rest.push(arg.to_string());
                continue;
            }
            return Err(UsageError(format!("unexpected argument '{arg}': options start with -- (see quadturn --help)")));
        };
        let (name, inline) = match flag.split_once('=') {
            Some((n, v)) => (n, Some(v.to_string())),
            None => (flag, None),
        };
        let Some(kind) = known(name) else {
            return Err(UsageError(format!("unknown option --{name}: valid options are {}", names.join(", "))));
        };
        if pairs.iter().any(|(n, _)| n == name) {
            return Err(UsageError(format!("--{name} given twice: give each option once")));
        }
        let value = match kind {
            Arg::Flag if inline.is_some() => return Err(UsageError(format!("--{name} takes no value"))),
            Arg::Flag => None,
            Arg::Value(range) => Some(match inline {
                Some(v) => v,
                None => match args.get(k) {
                    Some(v) if !v.starts_with("--") => {
                        k += 1;
                        v.to_string()
                    }
                    _ => return Err(UsageError(format!("--{name} needs a value: valid range is {range}"))),
                },
            }),
        };
        pairs.push((name.to_string(), value));
    }
    Ok((pairs, rest))
}

/// Model options every command that runs the model accepts: Table 1, dt, the readings.
pub(crate) fn model_option(name: &str) -> Option<Arg> {
    if let Some(p) = spec_by_name(name).filter(|p| p.name == name && p.group != Group::Controls) {
        return Some(Arg::Value(p.range_text()));
    }
    VARIANT_FLAGS.iter().find(|v| v.0 == name).map(|v| Arg::Value(v.1.join(" | ")))
}

pub(crate) fn model_option_names() -> Vec<String> {
    TABLE.iter().filter(|p| p.group != Group::Controls).map(|p| format!("--{}", p.name)).chain(VARIANT_FLAGS.iter().map(|v| format!("--{}", v.0))).collect()
}

/// Apply a numeric table parameter or a reading; false if `name` is neither.
pub(crate) fn apply_model_option(params: &mut Params, name: &str, value: &str) -> Result<bool, UsageError> {
    if let Some(p) = spec_by_name(name).filter(|p| p.name == name) {
        let v = parse_number(p.name, value, &p.range_text())?;
        p.check(v).map_err(|e| UsageError(e.to_string()))?;
        params.set(p.id, v);
        return Ok(true);
    }
    if VARIANT_FLAGS.iter().any(|v| v.0 == name) {
        set_variant(params, name, value).map_err(UsageError)?;
        return Ok(true);
    }
    Ok(false)
}

/// Parse the arguments after the program name.
pub fn parse(args: &[String]) -> Result<Command, UsageError> {
    let Some(cmd) = args.first() else {
        return Ok(Command::Help(help()));
    };
    let rest = &args[1..];
    if rest.iter().any(|a| a == "-h" || a == "--help") {
        return Ok(Command::Help(help()));
    }
    match cmd.as_str() {
        "-h" | "--help" | "help" => Ok(Command::Help(help())),
        "run" => parse_run(rest),
        "sweep" => crate::cli_sweep::parse_sweep(rest),
        "merge" => crate::cli_sweep::parse_merge(rest),
        "figures" => crate::cli_sweep::parse_figures(rest),
        "steer" => crate::cli_steer::parse_steer(rest),
        "steer-map" => crate::cli_steer::parse_steer_map(rest),
        "sequence" => crate::cli_steer::parse_sequence(rest),
        "steer-report" => crate::cli_steer::parse_steer_report(rest),
        other => Err(UsageError(format!(
            "unknown command '{other}': valid commands are run, sweep, merge, figures, steer, sequence, steer-map, steer-report, help (see quadturn --help)"
        ))),
    }
}

fn parse_run(args: &[String]) -> Result<Command, UsageError> {
    let known = |name: &str| match name {
        "json" => Some(Arg::Flag),
        "duration" => Some(Arg::Value(DURATION_RANGE.into())),
        _ => spec_by_name(name).filter(|p| p.name == name).map(|p| Arg::Value(p.range_text())).or_else(|| model_option(name)),
    };
    let mut names: Vec<String> = TABLE.iter().filter(|p| p.group == Group::Controls).map(|p| format!("--{}", p.name)).collect();
    names.extend(["--duration".to_string(), "--json".to_string()]);
    names.extend(model_option_names());
    let (pairs, _) = scan(args, &known, &names, false)?;
    let mut params = Params::default();
    let (mut duration, mut json) = (None, false);
    for (name, value) in &pairs {
        let value = value.as_deref().unwrap_or("");
        match name.as_str() {
            "json" => json = true,
            "duration" => {
                let d = parse_number("duration", value, DURATION_RANGE)?;
                if !(d.is_finite() && d > 0.0 && d <= 1e5) {
                    return Err(UsageError(format!("invalid duration = {d}: valid range is {DURATION_RANGE}")));
                }
                duration = Some(d);
            }
            _ => {
                apply_model_option(&mut params, name, value)?;
            }
        }
    }
    if !pairs.iter().any(|(n, _)| n == "propulsion") {
        let p = spec(ParamId::Propulsion);
        return Err(UsageError(format!("missing --propulsion: valid range is {}", p.range_text())));
    }
    params.validate().map_err(|e| UsageError(e.to_string()))?;
    Ok(Command::Run(RunArgs { params, duration, json }))
}

fn set_variant(params: &mut Params, name: &str, value: &str) -> Result<(), String> {
    let v = &mut params.variant;
    let bad = || {
        let values = VARIANT_FLAGS.iter().find(|f| f.0 == name).map_or(String::new(), |f| f.1.join(" | "));
        format!("invalid {name} = '{value}': valid values are {values}")
    };
    match (name, value) {
        ("displacement-reference", "touchdown") => v.displacement_reference = DisplacementReference::Touchdown,
        ("displacement-reference", "nominal-target") => v.displacement_reference = DisplacementReference::NominalTarget,
        ("bending-frame", "segment") => v.bending_frame = BendingFrame::Segment,
        ("bending-frame", "body") => v.bending_frame = BendingFrame::Body,
        ("bending-com", "mass-centre") => v.bending_com = BendingCom::MassCentre,
        ("bending-com", "apex") => v.bending_com = BendingCom::Apex,
        _ => return Err(bad()),
    }
    Ok(())
}

/// Run the protocol for parsed arguments.
pub fn run(args: &RunArgs) -> Result<Outcome, UsageError> {
    let default = Protocol::for_params(&args.params);
    let protocol = match args.duration {
        Some(d) => default.scaled_to(d).map_err(|e| UsageError(e.to_string()))?,
        None => default,
    };
    protocol::run(&args.params, &protocol).map_err(|e| UsageError(e.to_string()))
}

fn num(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// The readable summary of a run.
pub fn summary(o: &Outcome) -> String {
    let c = &o.params.controls;
    let p = &o.protocol;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "quadturn run: propulsion {} dyn, bending {} rad, lateral force {} dyn, lateral shift {} cm, axial shift {} cm",
        c.propulsion, c.bending, c.lateral_force, c.lateral_shift, c.axial_shift
    );
    let _ = writeln!(
        s,
        "protocol: warm-up {:.2} s, ramp {:.2} s, settle {:.2} s, measure {:.2} s (total {:.2} s, dt {} s)",
        p.warmup, p.ramp, p.settle, p.measure, p.total(), o.params.numerics.dt
    );
    match (&o.failure, o.failure_stage) {
        (Some(f), Some(stage)) => {
            let _ = writeln!(s, "result: FELL during {}: {f}", stage.name());
        }
        _ => {
            let _ = writeln!(s, "result: stable");
        }
    }
    let _ = writeln!(s, "  straight-walking speed  {} cm/s", num(o.straight_speed, 3));
    if !o.stable {
        return s;
    }
    let radius = o.curvature.filter(|k| k.abs() > 1e-9).map(|k| 1.0 / k);
    let _ = writeln!(s, "  speed                   {} cm/s", num(o.speed, 3));
    let _ = writeln!(
        s,
        "  curvature               {} 1/cm (radius {} cm), stride-to-stride spread {}",
        num(o.curvature, 4),
        radius.map_or("-".into(), |r| if r.abs() > 1e4 { "> 10^4".into() } else { format!("{r:.1}") }),
        num(o.curvature_spread, 4)
    );
    let _ = writeln!(s, "  stride frequency        {} Hz over {} strides", num(o.stride_frequency, 3), o.strides_measured);
    let d = &o.duty_factors;
    let _ = writeln!(s, "  duty factors            LF {}  RF {}  LH {}  RH {}", num(d.LF, 3), num(d.RF, 3), num(d.LH, 3), num(d.RH, 3));
    let _ = writeln!(s, "  inner/outer duty ratio  fore {}  hind {}", num(o.duty_ratio_fore, 3), num(o.duty_ratio_hind, 3));
    s
}

/// The JSON report: one object.
pub fn json(o: &Outcome) -> String {
    serde_json::to_string_pretty(o).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// Entry point of the binary: returns the process exit code.
pub fn main(args: &[String]) -> i32 {
    let cmd = match parse(args) {
        Ok(c) => c,
        Err(UsageError(msg)) => {
            eprintln!("quadturn: {msg}");
            return 2;
        }
    };
    match cmd {
        Command::Help(text) => {
            print!("{text}");
            0
        }
        Command::Run(a) => match run(&a) {
            Ok(o) => {
                if a.json {
                    println!("{}", json(&o));
                } else {
                    print!("{}", summary(&o));
                }
                0
            }
            Err(UsageError(msg)) => {
                eprintln!("quadturn: {msg}");
                2
            }
        },
        Command::Sweep(a) => crate::cli_sweep::sweep(&a),
        Command::Merge(a) => crate::cli_sweep::merge(&a),
        Command::Figures(a) => crate::cli_sweep::figures(&a),
        Command::Steer(a) => crate::cli_steer::steer(&a),
        Command::SteerMap(a) => crate::cli_steer::steer_map(&a),
        Command::Sequence(a) => crate::cli_steer::sequence(&a),
        Command::SteerReport(a) => crate::cli_steer::steer_report(&a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    fn err(s: &str) -> String {
        parse(&args(s)).unwrap_err().0
    }

    #[test]
    fn parses_controls_and_flags() {
        let Command::Run(r) = parse(&args("run --propulsion 330 --lateral-force=100 --axial-shift 1 --json")).unwrap() else {
            panic!()
        };
        assert_eq!(r.params.controls.propulsion, 330.0);
        assert_eq!(r.params.controls.lateral_force, 100.0);
        assert_eq!(r.params.controls.axial_shift, 1.0);
        assert!(r.json && r.duration.is_none());
        let Command::Run(r) = parse(&args("run --propulsion 330 --bending -0.5 --bending-frame body")).unwrap() else {
            panic!()
        };
        assert_eq!(r.params.controls.bending, -0.5);
        assert_eq!(r.params.variant.bending_frame, BendingFrame::Body);
    }

    #[test]
    fn bad_input_names_parameter_value_and_range() {
        assert_eq!(err("run --propulsion -5"), "invalid propulsion = -5: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion NaN"), "invalid propulsion = NaN: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion abc"), "invalid propulsion = 'abc': not a number; valid range is [10, 2000] dyn");
        assert!(err("run --propulsion 330 --lateral-shift 1").starts_with("invalid lateral-shift = 1: valid range is (-1, 1) cm"));
        assert!(err("run --propulsion 330 --frobnicate 3").starts_with("unknown option --frobnicate: valid options are --propulsion"));
        assert_eq!(err("run"), "missing --propulsion: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion"), "--propulsion needs a value: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion 330 --duration 0"), "invalid duration = 0: valid range is (0, 100000] s");
        assert_eq!(err("run --propulsion 330 --propulsion 400"), "--propulsion given twice: give each option once");
        assert!(err("walk").starts_with("unknown command 'walk'"));
        assert_eq!(
            err("run --propulsion 330 --bending-com middle"),
            "invalid bending-com = 'middle': valid values are mass-centre | apex"
        );
    }

    #[test]
    fn help_documents_every_flag_with_unit_and_range() {
        let h = help();
        for p in TABLE {
            let documented = h.lines().filter(|l| l.trim_start().starts_with(&format!("--{} ", p.name))).any(|l| l.contains(&p.range_text()));
            assert!(documented, "--{} with its range {}", p.name, p.range_text());
        }
        for f in ["--duration", "--json", "--displacement-reference", "--bending-frame", "--bending-com"] {
            assert!(h.contains(f), "{f}");
        }
    }
}
