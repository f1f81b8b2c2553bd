//! The `run` command: one run of the paper's protocol, as a readable summary or JSON.

use super::args::{
    apply_model_option, apply_stride_option, as_typed, model_option, model_option_names, out_of_range, parse_number, scan, stride_option, Arg, UsageError,
    STRIDE_OPTIONS,
};
use crate::model::metrics::{unsteady_reasons, Steadiness};
use crate::model::params::{spec, spec_by_name, Group, ParamId, Params, TABLE};
use crate::model::protocol::{self, Outcome, Protocol, Strides};
use std::fmt::Write as _;

#[derive(Debug, PartialEq)]
pub struct RunArgs {
    pub params: Params,
    /// Total simulated time (s); None for the protocol's default.
    pub duration: Option<f64>,
    /// The protocol's phases in strides (`--warmup-strides` ...).
    pub strides: Strides,
    pub json: bool,
}

pub(crate) const DURATION_RANGE: &str = "(0, 100000] s";

pub fn parse_run(args: &[String]) -> Result<RunArgs, UsageError> {
    let known = |name: &str| match name {
        "json" => Some(Arg::Flag),
        "duration" => Some(Arg::Value(DURATION_RANGE.into())),
        _ => spec_by_name(name).filter(|p| p.name == name).map(|p| Arg::Value(p.range_text())).or_else(|| stride_option(name)).or_else(|| model_option(name)),
    };
    let mut names: Vec<String> = TABLE.iter().filter(|p| p.group == Group::Controls).map(|p| format!("--{}", p.name)).collect();
    names.extend(["--duration".to_string(), "--json".to_string()]);
    names.extend(STRIDE_OPTIONS.iter().map(|n| format!("--{n}")));
    names.extend(model_option_names());
    let (pairs, _) = scan(args, &known, &names, false)?;
    let mut params = Params::default();
    let (mut duration, mut json, mut strides) = (None, false, Strides::default());
    for (name, value) in &pairs {
        let value = value.as_deref().unwrap_or("");
        match name.as_str() {
            "json" => json = true,
            "duration" => {
                let d = parse_number("duration", value, DURATION_RANGE)?;
                if !(d.is_finite() && d > 0.0 && d <= 1e5) {
                    return Err(out_of_range("duration", value, DURATION_RANGE));
                }
                duration = Some(d);
            }
            _ => {
                if !apply_stride_option(&mut strides, name, value)? {
                    apply_model_option(&mut params, name, value)?;
                }
            }
        }
    }
    if !pairs.iter().any(|(n, _)| n == "propulsion") {
        let p = spec(ParamId::Propulsion);
        return Err(UsageError(format!("missing --propulsion: valid range is {}", p.range_text())));
    }
    params.validate().map_err(|e| as_typed(e, &pairs))?;
    Ok(RunArgs { params, duration, json, strides })
}

/// Run the protocol for parsed arguments.
pub fn run(args: &RunArgs) -> Result<Outcome, UsageError> {
    let default = Protocol::in_strides(&args.params, &args.strides);
    let protocol = match args.duration {
        Some(d) => default.scaled_to(d).map_err(|e| UsageError(e.to_string()))?,
        None => default,
    };
    // The summary and its JSON read only the measures, not the footfall record.
    protocol::run_keeping(&args.params, &protocol, protocol::Footfalls::Measured).map_err(|e| UsageError(e.to_string()))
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
        p.warmup,
        p.ramp,
        p.settle,
        p.measure,
        p.total(),
        o.params.numerics.dt
    );
    match (&o.failure, o.failure_stage) {
        (Some(f), Some(stage)) => {
            let _ = writeln!(s, "result: FELL during {}: {f}", stage.name());
        }
        _ => {
            // The verdict of the figures' steady-turn rule (metrics::steady_curvature).
            let walk = if o.params.controls.is_straight() { "walk" } else { "turn" };
            if o.steady {
                let _ = writeln!(s, "result: stable, a steady {walk}");
            } else {
                let why = unsteady_reasons(Steadiness {
                    stable: o.stable,
                    gait_locked: o.gait_locked,
                    straight_baseline: o.straight_baseline,
                    curvature: o.curvature,
                    spread: o.curvature_spread,
                });
                let _ = writeln!(s, "result: stable, but not a steady {walk}: {}", why.join("; "));
            }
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
