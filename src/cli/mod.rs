//! The `quadturn` command line, a front door: it parses arguments, calls the layers below and
//! formats what they return. `src/bin/quadturn.rs` only calls [`main`]. One file per command
//! group (run; sweep, merge, figures; steer, steer-map, sequence, steer-report), sharing
//! `args`; this file dispatches and assembles the help from the parameter table.
//!
//! Nothing here panics on a closed or full stdout or stderr: output goes through `args::emit`
//! (a closed pipe, `quadturn run --json | head -c1`, ends the command quietly with exit code 0;
//! any other write error, a full disk, is reported with exit code 1), messages through `note!`,
//! which drops what stderr cannot take.

/// `eprintln!` that never panics: a message stderr cannot take is dropped.
macro_rules! note {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

mod args;
mod claims;
mod run;
mod scaling;
mod steer;
mod sweep;

use crate::model::params::{Group, TABLE};
pub use args::UsageError;
use args::{emit, suggestion, Arg, VARIANT_FLAGS};
use std::fmt::Write as _;

/// The commands, for messages.
const COMMANDS: [&str; 11] = ["run", "sweep", "merge", "figures", "claims", "steer", "sequence", "steer-map", "steer-report", "scaling", "help"];

/// What the command line asked for.
#[derive(Debug, PartialEq)]
pub enum Command {
    Help(String),
    Version,
    Run(run::RunArgs),
    Sweep(sweep::SweepArgs),
    Merge(sweep::MergeArgs),
    Figures(sweep::FiguresArgs),
    Steer(steer::SteerArgs),
    SteerMap(steer::MapArgs),
    Sequence(steer::SequenceArgs),
    SteerReport(steer::ReportArgs),
    Scaling(scaling::ScalingArgs),
    Claims(claims::ClaimsArgs),
}

/// The text of `quadturn --help`.
pub fn help() -> String {
    let mut s = String::new();
    let _ = writeln!(s, "quadturn: the neuromechanical model of mouse walking and turning (CGS units: cm, g, s, dyn).");
    let _ = writeln!(s);
    let _ = writeln!(s, "Usage:");
    let _ = writeln!(s, "  quadturn run --propulsion F0 [--bending RAD] [--lateral-force DYN] [--lateral-shift CM]");
    let _ = writeln!(s, "               [--axial-shift CM] [--duration S] [protocol options] [--json] [model options]");
    let _ = writeln!(s, "  quadturn sweep --strategy bending|lateral-force|lateral-shift --propulsion A:B:N --intensity A:B:N");
    let _ = writeln!(s, "                 --axial-shift A[,B,...] [--shard K/N] --out FILE [protocol options] [model options]");
    let _ = writeln!(s, "  quadturn sweep --pair S1+S2 --propulsion A:B:N --t A:B:N --s A:B:N --axial-shift A[,B,...]");
    let _ = writeln!(s, "                 [--shard K/N] --out FILE [protocol options] [model options]");
    let _ = writeln!(s, "  quadturn sweep --opposed S1+S2 --propulsion A:B:N --t A:B:N --s A:B:N --axial-shift A[,B,...]");
    let _ = writeln!(s, "                 [--shard K/N] --out FILE [model options]");
    let _ = writeln!(s, "  quadturn merge --out FILE SHARD_FILE...");
    let _ = writeln!(s, "  quadturn figures --out DIR [--grid N]");
    s.push_str(&steer::help_usage());
    s.push_str(scaling::help_usage());
    s.push_str(claims::help_usage());
    let _ = writeln!(s, "  quadturn --help | --version");
    let _ = writeln!(s);
    let _ = writeln!(s, "`run` walks straight at the given propulsion, ramps the turning asymmetry in, lets it settle");
    let _ = writeln!(s, "and measures speed, Menger curvature, stride frequency and duty factors. Positive bending,");
    let _ = writeln!(s, "lateral force and lateral shift turn left; negative values give the mirror-image right turn.");
    let _ = writeln!(s, "A run that falls is a result (stable: false), not an error. Bad input exits with code 2.");
    let _ = writeln!(s);
    let _ = writeln!(s, "`sweep` runs that protocol on every cell of a grid, on every core: A:B:N is N values from A to");
    let _ = writeln!(s, "B inclusive, A,B,C the values themselves; the intensity is in the strategy's unit (rad, dyn,");
    let _ = writeln!(s, "cm); a pair sets the first strategy to t s Max1 and the second to t (1 - s) Max2 (maxima 2 rad,");
    let _ = writeln!(s, "500 dyn, 0.99 cm). FILE is CSV (a header row, then one row per cell), or JSON if it ends in");
    let _ = writeln!(s, ".json. --opposed sets the second strategy to -t (1 - s) Max2 instead, against the first (the");
    let _ = writeln!(s, "antagonistic configurations).");
    let _ = writeln!(s, "--shard K/N runs every N-th cell from the K-th; `merge` puts shards back in the sweep's order, equal");
    let _ = writeln!(s, "to the unsharded file, after reading every row against the schema, the grid and the digest of the");
    let _ = writeln!(s, "file's identity line. `figures` regenerates Figs. 5-11 and the antagonistic figure as SVG, with");
    let _ = writeln!(s, "their data as CSV (--grid: cells per side of the heatmaps, default 40, range [4, 100]); the maxima");
    let _ = writeln!(s, "they quote hold a ten times longer settle within 2%, are refined until no neighbour within 7%");
    let _ = writeln!(s, "is 2% sharper, and are listed in maxima.csv. A cell counts as a turn only if steady: stable, gait-locked (each limb");
    let _ = writeln!(s, "at least 3 strides, stride frequencies within 2%), within the spread rule, from a straight");
    let _ = writeln!(s, "baseline. Files are written whole or not at all, opened before the work (a bad path fails at once);");
    let _ = writeln!(s, "a symbolic link is followed, a FIFO or a device (/dev/stdout) written in place; `figures` fills a");
    let _ = writeln!(s, "fresh directory and renames it into place.");
    let _ = writeln!(s);
    s.push_str(&steer::help_text());
    s.push_str(&scaling::help_text());
    let section = |s: &mut String, title: &str, group: Group| {
        let _ = writeln!(s);
        let _ = writeln!(s, "{title}:");
        for p in TABLE.iter().filter(|p| p.group == group) {
            let flag = format!("--{} {}", p.name, p.unit.to_uppercase().replace("/", "_").replace("^2", "2"));
            let _ = writeln!(s, "  {flag:<26} {} ({}), range {}, default {}", p.doc, p.symbol, p.range_text(), p.default);
        }
    };
    section(&mut s, "Controls", Group::Controls);
    let _ = writeln!(s, "  {:<26} total simulated time: warm-up, ramp, settle and measurement together, range {},", "--duration S", run::DURATION_RANGE);
    let _ = writeln!(s, "  {:<26} default long enough for the protocol at that speed: {} strides of about", "", crate::model::protocol::DEFAULT_STRIDES);
    let _ = writeln!(s, "  {:<26} 230 (D - a) / D / F0 s each (warm-up, ramp, settle, measure: {})", "", crate::model::protocol::STRIDES_TEXT);
    let _ = writeln!(s, "  {:<26} print one JSON object instead of the summary", "--json");
    let _ = writeln!(s);
    let _ = writeln!(s, "Protocol options (run and sweep; the phases in strides of the straight walk, default {}):", crate::model::protocol::STRIDES_TEXT);
    for (name, doc) in [
        ("warmup-strides", "straight walking with the axial shift on"),
        ("ramp-strides", "the turning asymmetry ramped in"),
        ("settle-strides", "full asymmetry, not measured (x10: the confirmation's long settle)"),
        ("measure-strides", "full asymmetry, measured"),
    ] {
        let Some(Arg::Value(range)) = args::stride_option(name) else { continue };
        let _ = writeln!(s, "  {:<26} {doc}, range {range}", format!("--{name} N"));
    }
    section(&mut s, "Body (Table 1 of the paper)", Group::Body);
    section(&mut s, "Numerics", Group::Numerics);
    let _ = writeln!(s);
    let _ = writeln!(s, "Model options (readings of ambiguous points; see docs/MODEL.md):");
    // The defaults are Variant::default()'s, by its serde names (snake_case; the flags' are kebab).
    let defaults = serde_json::to_value(crate::model::params::Variant::default()).unwrap_or_default();
    for (name, values, doc) in VARIANT_FLAGS {
        let value = &defaults[name.replace('-', "_")];
        let default = value.as_str().map_or_else(|| value.to_string(), |v| v.replace('_', "-"));
        let _ = writeln!(s, "  --{name:<24} {doc}: {} (default {default})", values.join(" | "));
    }
    s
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
        "-V" | "--version" | "version" => Ok(Command::Version),
        "run" => run::parse_run(rest).map(Command::Run),
        "sweep" => sweep::parse_sweep(rest).map(Command::Sweep),
        "merge" => sweep::parse_merge(rest).map(Command::Merge),
        "figures" => sweep::parse_figures(rest).map(Command::Figures),
        "steer" => steer::parse_steer(rest).map(Command::Steer),
        "steer-map" => steer::parse_steer_map(rest).map(Command::SteerMap),
        "sequence" => steer::parse_sequence(rest).map(Command::Sequence),
        "steer-report" => steer::parse_steer_report(rest).map(Command::SteerReport),
        "scaling" => scaling::parse_scaling(rest).map(Command::Scaling),
        "claims" => claims::parse_claims(rest).map(Command::Claims),
        other => Err(UsageError(format!(
            "unknown command '{}'{}: valid commands are {} (see quadturn --help)",
            crate::output::shortened(other),
            suggestion(other, &COMMANDS),
            COMMANDS.join(", ")
        ))),
    }
}

/// Entry point of the binary: returns the process exit code.
pub fn main(args: &[String]) -> i32 {
    let cmd = match parse(args) {
        Ok(c) => c,
        Err(UsageError(msg)) => {
            note!("quadturn: {msg}");
            return 2;
        }
    };
    match cmd {
        Command::Help(text) => emit(&text),
        Command::Version => emit(&format!("quadturn {}\n", env!("CARGO_PKG_VERSION"))),
        Command::Run(a) => match run::run(&a) {
            Ok(o) if a.json => emit(&format!("{}\n", run::json(&o))),
            Ok(o) => emit(&run::summary(&o)),
            Err(UsageError(msg)) => {
                note!("quadturn: {msg}");
                2
            }
        },
        Command::Sweep(a) => sweep::sweep(&a),
        Command::Merge(a) => sweep::merge(&a),
        Command::Figures(a) => sweep::figures(&a),
        Command::Steer(a) => steer::steer(&a),
        Command::SteerMap(a) => steer::steer_map(&a),
        Command::Sequence(a) => steer::sequence(&a),
        Command::SteerReport(a) => steer::steer_report(&a),
        Command::Scaling(a) => scaling::scaling(&a),
        Command::Claims(a) => claims::claims(&a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::bending_frame;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    fn err(s: &str) -> String {
        parse(&args(s)).unwrap_err().0
    }

    #[test]
    fn parses_controls_and_flags() {
        let Command::Run(r) = parse(&args("run --propulsion 330 --lateral-force=100 --axial-shift 1 --json")).unwrap() else { panic!() };
        assert_eq!(r.params.controls.propulsion, 330.0);
        assert_eq!(r.params.controls.lateral_force, 100.0);
        assert_eq!(r.params.controls.axial_shift, 1.0);
        assert!(r.json && r.duration.is_none());
        let Command::Run(r) = parse(&args("run --propulsion 330 --bending -0.5 --bending-frame body")).unwrap() else { panic!() };
        assert_eq!(r.params.controls.bending, -0.5);
        assert_eq!(r.params.variant.bending_frame, bending_frame::BODY);
        let Command::Run(r) = parse(&args("run --propulsion 330 --bending 0.5 --bending-frame 0.25")).unwrap() else { panic!() };
        assert_eq!(r.params.variant.bending_frame, 0.25);
        assert_eq!(
            err("run --propulsion 330 --bending-frame 1.5"),
            "invalid bending-frame = '1.5': valid range is a share from 0 (body) to 1 (segment), or one of segment, body"
        );
    }

    #[test]
    fn run_and_sweep_take_the_protocol_phases_in_strides() {
        let Command::Run(r) = parse(&args("run --propulsion 330 --bending 0.5 --settle-strides 40 --measure-strides 12")).unwrap() else { panic!() };
        assert_eq!(r.strides, crate::model::protocol::Strides { settle: 40.0, measure: 12.0, ..Default::default() });
        let Command::Run(plain) = parse(&args("run --propulsion 330 --bending 0.5")).unwrap() else { panic!() };
        assert!(plain.strides.is_default());
        let Command::Sweep(s) =
            parse(&args("sweep --strategy bending --propulsion 100:200:2 --intensity 0:1:2 --axial-shift 1 --warmup-strides 12 --out x.csv")).unwrap()
        else {
            panic!()
        };
        assert_eq!(s.spec.strides.warmup, 12.0);
        assert_eq!(err("run --propulsion 330 --measure-strides 2"), "invalid measure-strides = 2: valid range is [3, 10000] strides");
        assert_eq!(err("run --propulsion 330 --settle-strides -1"), "invalid settle-strides = -1: valid range is [0, 10000] strides");
        assert_eq!(err("run --propulsion 330 --ramp-strides x"), "invalid ramp-strides = 'x': valid range is a number in [0, 10000] strides");
        assert!(help().contains("--settle-strides N"));
    }

    #[test]
    fn bad_input_names_parameter_value_and_range() {
        assert_eq!(err("run --propulsion -5"), "invalid propulsion = -5: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion NaN"), "invalid propulsion = NaN: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion abc"), "invalid propulsion = 'abc': valid range is a number in [10, 2000] dyn");
        assert!(err("run --propulsion 330 --lateral-shift 1").starts_with("invalid lateral-shift = 1: valid range is (-1, 1) cm"));
        assert!(err("run --propulsion 330 --frobnicate 3").starts_with("unknown option --frobnicate: valid options are --propulsion"));
        assert_eq!(err("run"), "missing --propulsion: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion"), "--propulsion needs a value: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion 330 --duration 0"), "invalid duration = 0: valid range is (0, 100000] s");
        assert_eq!(err("run --propulsion 330 --propulsion 400"), "--propulsion given twice: give each option once");
        assert!(err("walk").starts_with("unknown command 'walk'"));
        // Text values are quoted as typed, never NaN.
        assert_eq!(err("steer --course zigzag"), "invalid course = 'zigzag': valid range is one of point:X,Y, corner, circle:R, eight or eight:R");
        assert_eq!(
            err("steer --course corner --policy magic"),
            "invalid policy = 'magic': valid range is one of fixed:bending, fixed:lateral-force, fixed:lateral-shift, paper, best"
        );
        assert_eq!(err("steer --course circle:big"), "invalid radius = 'big': valid range is a number (in course 'circle:big')");
        assert_eq!(err("sweep --strategy twist"), "invalid strategy = 'twist': valid range is one of bending, lateral-force, lateral-shift");
        assert_eq!(err("sweep --pair bending+bending"), "invalid pair = 'bending+bending': valid range is two different strategies joined by +");
        assert_eq!(
            err("sweep --strategy bending --propulsion 1:2 --intensity 0:1:3 --axial-shift 1 --out x.csv"),
            "invalid propulsion = '1:2': valid range is A:B:N (N values from A to B inclusive, N from 2 to 1000, or 1 when A = B), or the values A,B,..."
        );
        for cmd in ["steer --course zigzag", "steer --course corner --policy magic", "sweep --strategy twist", "run --propulsion abc"] {
            assert!(!err(cmd).contains("NaN"), "{cmd}");
        }
        assert_eq!(err("run --propulsion 330 --bending-com middle"), "invalid bending-com = 'middle': valid range is one of mass-centre, apex");
    }

    #[test]
    fn values_are_echoed_as_typed_shortened_when_long() {
        assert_eq!(err("run --propulsion 1e308"), "invalid propulsion = 1e308: valid range is [10, 2000] dyn");
        assert_eq!(err("run --propulsion 330 --mass 1e300"), "invalid mass = 1e300: valid range is [5, 5000] g");
        assert_eq!(err("run --propulsion 330 --duration 1e308"), "invalid duration = 1e308: valid range is (0, 100000] s");
        // A control checked with the whole set (its range depends on the body) is typed too.
        assert_eq!(
            err("run --propulsion 330 --lateral-shift 0.90e0 --half-width 0.5"),
            "invalid lateral-shift = 0.90e0: valid range is (-0.5, 0.5) cm (for this body's half width)"
        );
        let long = format!("run --propulsion {}", "9".repeat(500));
        assert_eq!(err(&long), format!("invalid propulsion = {}...99999999 (500 characters): valid range is [10, 2000] dyn", "9".repeat(24)));
        let text = format!("run --propulsion x{}", "y".repeat(5000));
        assert!(err(&text).len() < 200, "{}", err(&text));
    }

    #[test]
    fn near_misses_are_named() {
        assert!(err("run --propulsoin 330").starts_with("unknown option --propulsoin (did you mean --propulsion?): valid options are --propulsion"));
        assert!(err("sweep --strategy bending --intensty 0:1:2").starts_with("unknown option --intensty (did you mean --intensity?)"));
        assert!(err("run --propulsion 330 --frobnicate 3").starts_with("unknown option --frobnicate: valid options"));
        assert!(err("swep --out x").starts_with("unknown command 'swep' (did you mean sweep?): valid commands are run, sweep,"));
        assert!(err("walk").starts_with("unknown command 'walk': valid commands"));
        assert_eq!(parse(&args("--version")).unwrap(), Command::Version);
        assert_eq!(parse(&args("-V")).unwrap(), Command::Version);
    }

    #[test]
    fn a_grid_error_names_the_option_as_typed() {
        let sweep = |grid: &str| err(&format!("sweep --strategy lateral-force {grid} --out x.csv"));
        assert_eq!(
            sweep("--propulsion 300:600:2 --intensity 0:600:8 --axial-shift 1"),
            "invalid intensity = '0:600:8': valid range is [-500, 500] dyn for lateral-force (514.2857142857143 is outside)"
        );
        assert_eq!(
            sweep("--propulsion 300:600:2 --intensity 600 --axial-shift 1"),
            "invalid intensity = 600: valid range is [-500, 500] dyn for lateral-force"
        );
        assert_eq!(
            sweep("--propulsion 1:600:3 --intensity 0:1:2 --axial-shift 1"),
            "invalid propulsion = '1:600:3': valid range is [10, 2000] dyn (1 is outside)"
        );
        assert_eq!(sweep("--propulsion 300:600:2 --intensity 0:1:2 --axial-shift 0,3"), "invalid axial-shift = '0,3': valid range is [0, 2] cm (3 is outside)");
        // One value where A and B differ: the message says what N must be.
        assert_eq!(
            sweep("--propulsion 100:200:1 --intensity 0:1:2 --axial-shift 1"),
            format!("invalid propulsion = '100:200:1': valid range is {}", crate::experiments::sweep_file::GRID_FORM)
        );
        assert!(crate::experiments::sweep_file::GRID_FORM.contains("or 1 when A = B"));
        // Values as a list.
        let Command::Sweep(a) = parse(&args("sweep --strategy bending --propulsion 10,50,100 --intensity 0:1:2 --axial-shift 1 --out x.csv")).unwrap() else {
            panic!()
        };
        assert_eq!(a.spec.propulsion, vec![10.0, 50.0, 100.0]);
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
