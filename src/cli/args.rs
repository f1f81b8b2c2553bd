//! What every command shares: option scanning, numbers with their ranges in error messages,
//! and the model options (Table 1, the step and the readings of ambiguous points).

use crate::model::params::{bending_frame, spec_by_name, BendingCom, DisplacementReference, Group, ParamError, Params, TABLE};
use crate::model::protocol::Strides;
use crate::output::{did_you_mean, shortened};

/// Bad command-line input: printed as one line on stderr, exit code 2.
#[derive(Debug, PartialEq)]
pub struct UsageError(pub String);

impl From<ParamError> for UsageError {
    fn from(mut e: ParamError) -> Self {
        e.value = shortened(&e.value);
        UsageError(e.to_string())
    }
}

/// Write a command's result to stdout: exit code 0, also when the reader has gone (a closed
/// pipe ends the output quietly, as `head` expects); 1 with a message for any other failure
/// (`> /dev/full`).
pub(crate) fn emit(text: &str) -> i32 {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => 0,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(e) => {
            note!("quadturn: cannot write to stdout: {e}");
            1
        }
    }
}

/// `invalid NAME = 'TEXT': valid range is RANGE`, the one error style (`ParamError`), with the
/// text as typed (shortened when long).
pub(crate) fn invalid(name: &str, text: &str, range: &str) -> UsageError {
    ParamError::text(name, &shortened(text), range.into()).into()
}

/// `invalid NAME = TEXT: valid range is RANGE` for a number that was read but is out of range:
/// the number as typed (`1e308`, not its 309 digits).
pub(crate) fn out_of_range(name: &str, text: &str, range: &str) -> UsageError {
    UsageError(format!("invalid {name} = {}: valid range is {range}", shortened(text.trim())))
}

/// A `ParamError` of the whole parameter set, with the value as the user typed it when one of
/// the options `pairs` gave it (the error names the option, and the text reads as that value).
pub(crate) fn as_typed(e: ParamError, pairs: &[(String, Option<String>)]) -> UsageError {
    let typed = pairs.iter().find(|(n, _)| *n == e.name).and_then(|(_, v)| v.as_deref());
    match typed {
        Some(t) if t.trim().parse::<f64>().is_ok_and(|v| format!("{v}") == e.value) => out_of_range(&e.name, t, &e.range),
        _ => e.into(),
    }
}

/// A grid option's range error (`--intensity 0:600:8`): the option as typed, the range of the
/// parameter it sets (`what`, when that is another name), and the value that is outside it.
pub(crate) fn grid_error(flag: &str, typed: &str, e: &ParamError, what: Option<&str>) -> UsageError {
    let typed = typed.trim();
    let single = typed.parse::<f64>().is_ok_and(|v| format!("{v}") == e.value);
    let of = what.map_or(String::new(), |w| format!(" for {w}"));
    if single {
        return UsageError(format!("invalid {flag} = {}: valid range is {}{of}", shortened(typed), e.range));
    }
    UsageError(format!("invalid {flag} = '{}': valid range is {}{of} ({} is outside)", shortened(typed), e.range, shortened(&e.value)))
}

/// ` (did you mean X?)` when `word` is close to one of `candidates`, else nothing.
pub(crate) fn suggestion(word: &str, candidates: &[&str]) -> String {
    did_you_mean(word, candidates).map_or(String::new(), |c| format!(" (did you mean {c}?)"))
}

pub(crate) const VARIANT_FLAGS: [(&str, &[&str], &str); 3] = [
    ("displacement-reference", &["touchdown", "nominal-target", "hybrid"], "where the extension limit D is measured from"),
    ("bending-frame", &["segment", "body", "a share from 0 to 1"], "frame of each limb's propulsion under bending: the share of its segment's turn"),
    ("bending-com", &["mass-centre", "apex"], "COM of the bent body"),
];

pub(crate) fn parse_number(name: &str, text: &str, range: &str) -> Result<f64, UsageError> {
    text.trim().parse::<f64>().map_err(|_| invalid(name, text, &format!("a number in {range}")))
}

/// `K/N`, 1 <= K <= N: every N-th cell from the K-th.
pub(crate) fn parse_shard(text: &str) -> Result<(usize, usize), UsageError> {
    let bad = || invalid("shard", text, "K/N with 1 <= K <= N");
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    let (k, n): (usize, usize) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if k == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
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
            return Err(UsageError(format!("unexpected argument '{}': options start with -- (see quadturn --help)", shortened(arg))));
        };
        let (name, inline) = match flag.split_once('=') {
            Some((n, v)) => (n, Some(v.to_string())),
            None => (flag, None),
        };
        let Some(kind) = known(name) else {
            let candidates: Vec<&str> = names.iter().map(String::as_str).collect();
            let typed = format!("--{name}");
            return Err(UsageError(format!("unknown option {}{}: valid options are {}", shortened(&typed), suggestion(&typed, &candidates), names.join(", "))));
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
/// The protocol's phase lengths as options of `run` and `sweep` (`protocol::Strides`).
pub(crate) const STRIDE_OPTIONS: [&str; 4] = ["warmup-strides", "ramp-strides", "settle-strides", "measure-strides"];

/// The valid range of a phase length, as `Strides::validate` checks it.
fn stride_range(name: &str) -> String {
    let lo = if name == "measure-strides" { 3 } else { 0 };
    format!("[{lo}, {}] strides", crate::model::protocol::MAX_STRIDES)
}

/// A phase-length option's form, or None if `name` is not one.
pub(crate) fn stride_option(name: &str) -> Option<Arg> {
    STRIDE_OPTIONS.contains(&name).then(|| Arg::Value(stride_range(name)))
}

/// Set a phase length from its option; false if `name` is not one.
pub(crate) fn apply_stride_option(strides: &mut Strides, name: &str, value: &str) -> Result<bool, UsageError> {
    let range = stride_range(name);
    let mut next = *strides;
    let field = match name {
        "warmup-strides" => &mut next.warmup,
        "ramp-strides" => &mut next.ramp,
        "settle-strides" => &mut next.settle,
        "measure-strides" => &mut next.measure,
        _ => return Ok(false),
    };
    *field = parse_number(name, value, &range)?;
    next.validate().map_err(|_| out_of_range(name, value, &range))?;
    *strides = next;
    Ok(true)
}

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
        // A control's range depends on the body (params::Scaling), which later options may set:
        // the whole set is validated once parsed.
        if p.group != Group::Controls {
            p.check(v).map_err(|e| out_of_range(&e.name, value, &e.range))?;
        }
        params.set(p.id, v);
        return Ok(true);
    }
    if VARIANT_FLAGS.iter().any(|v| v.0 == name) {
        set_variant(params, name, value)?;
        return Ok(true);
    }
    Ok(false)
}

fn set_variant(params: &mut Params, name: &str, value: &str) -> Result<(), UsageError> {
    let v = &mut params.variant;
    let bad = || {
        let values = VARIANT_FLAGS.iter().find(|f| f.0 == name).map_or(String::new(), |f| f.1.join(", "));
        invalid(name, value, &format!("one of {values}"))
    };
    match (name, value) {
        ("displacement-reference", "touchdown") => v.displacement_reference = DisplacementReference::Touchdown,
        ("displacement-reference", "nominal-target") => v.displacement_reference = DisplacementReference::NominalTarget,
        ("displacement-reference", "hybrid") => v.displacement_reference = DisplacementReference::Hybrid,
        ("bending-frame", share) => v.bending_frame = bending_frame::parse(share).ok_or_else(|| invalid(name, value, bending_frame::RANGE))?,
        ("bending-com", "mass-centre") => v.bending_com = BendingCom::MassCentre,
        ("bending-com", "apex") => v.bending_com = BendingCom::Apex,
        _ => return Err(bad()),
    }
    Ok(())
}
