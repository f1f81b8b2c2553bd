//! Python values into the layer types. Names come from the parameter table, in Python's
//! spelling (`lateral_force`) or the CLI's (`lateral-force`); numbers must be real numbers
//! (not text, not bool) and are checked by the table and `Params::validate`; the protocol's
//! phase lengths (`warmup_strides` ...) by `Strides::validate`, the check behind the CLI's
//! `--warmup-strides` ...; every `ParamError` is raised as `ValueError` in its one style, naming
//! the parameter as the caller spelt it and quoting the value as given.

use crate::readings;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};
use quadturn::model::params::{spec_by_name, Group, ParamError, ParamId, Params, TABLE};
use quadturn::model::protocol::Strides;
use quadturn::output::{did_you_mean, shortened};
use std::fmt::Display;

/// Python's spelling of a table name: `lateral-force` -> `lateral_force`.
pub fn py_name(name: &str) -> String {
    name.replace('-', "_")
}

/// A `ValueError` with this message.
pub fn value_error(message: impl Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// A value as given: text in quotes as typed, anything else as `str()` shows it; shortened
/// when long (`output::shortened`), so that a long list does not flood the message.
pub fn given_text(obj: &Bound<'_, PyAny>) -> String {
    if let Ok(s) = obj.cast::<PyString>() {
        return format!("'{}'", shortened(&s.to_string_lossy()));
    }
    obj.str().map_or_else(|_| "<unprintable>".to_string(), |s| shortened(&s.to_string_lossy()))
}

/// `invalid NAME = VALUE: valid range is RANGE` with VALUE exactly as `given_text` shows it.
pub fn invalid(name: &str, obj: &Bound<'_, PyAny>, range: &str) -> PyErr {
    let mut e = ParamError::text(name, "", range.to_string());
    e.value = given_text(obj);
    value_error(e)
}

/// A real number (a float, an int or a numpy scalar); bool and text are not numbers here.
pub fn number(name: &str, obj: &Bound<'_, PyAny>, range: &str) -> PyResult<f64> {
    if obj.is_instance_of::<PyBool>() || obj.is_instance_of::<PyString>() {
        return Err(invalid(name, obj, &format!("a number in {range}")));
    }
    obj.extract::<f64>().map_err(|_| invalid(name, obj, &format!("a number in {range}")))
}

/// Which table rows a front-door function takes as keyword arguments.
#[derive(Clone, Copy, PartialEq)]
pub enum Accept {
    /// Controls, body, numerics, the readings and the protocol's phases (run).
    Run,
    /// Body, numerics, the readings and the protocol's phases: a sweep sets the controls itself.
    Sweep,
    /// Controls, body, numerics and the readings (a new Simulation, which runs no protocol).
    Simulation,
    /// The controls alone (a running Simulation's new controls).
    ControlsOnly,
}

impl Accept {
    fn takes(self, group: Group) -> bool {
        match self {
            Accept::Run | Accept::Simulation => true,
            Accept::Sweep => group != Group::Controls,
            Accept::ControlsOnly => group == Group::Controls,
        }
    }

    fn takes_protocol(self) -> bool {
        matches!(self, Accept::Run | Accept::Sweep)
    }
}

/// A phase of the protocol (`protocol::Strides`) as a keyword argument: the CLI's option name
/// (`settle-strides`), its valid range, and its field.
struct Phase {
    name: String,
    range: String,
    field: fn(&mut Strides) -> &mut f64,
}

impl Phase {
    fn py_name(&self) -> String {
        py_name(&self.name)
    }
}

/// The protocol's phases, named and bounded as `Strides::validate` states them (the check the
/// CLI's `--warmup-strides` ... go through): each phase set to NaN, which no range holds, makes
/// it say its name and range, so that neither is written down twice.
fn phases() -> Vec<Phase> {
    let fields: [fn(&mut Strides) -> &mut f64; 4] = [|s| &mut s.warmup, |s| &mut s.ramp, |s| &mut s.settle, |s| &mut s.measure];
    fields
        .into_iter()
        .map(|field| {
            let mut s = Strides::default();
            *field(&mut s) = f64::NAN;
            let (name, range) = s.validate().err().map(|e| (e.name, e.range)).unwrap_or_default();
            Phase { name, range, field }
        })
        .collect()
}

/// The protocol's phase arguments in Python's spelling: `warmup_strides`, `ramp_strides`,
/// `settle_strides`, `measure_strides`.
pub fn phase_names() -> Vec<String> {
    phases().iter().map(Phase::py_name).collect()
}

/// One value the caller gave, kept to quote it back in an error.
struct Given {
    id: ParamId,
    key: String,
    text: String,
}

/// Parameters read from keyword arguments, with what was given for each.
pub struct Parsed {
    pub params: Params,
    /// The protocol's phases (the default unless a `run` or `sweep` was given them).
    pub strides: Strides,
    given: Vec<Given>,
}

impl Parsed {
    /// Whether the caller gave this parameter (a value other than None).
    pub fn has(&self, id: ParamId) -> bool {
        self.given.iter().any(|g| g.id == id)
    }

    /// A `ParamError` of these parameters as `ValueError`: a parameter the caller gave is named
    /// as they spelt it, with the value as given; any other in Python's spelling.
    pub fn error(&self, mut e: ParamError) -> PyErr {
        match spec_by_name(&e.name).and_then(|s| self.given.iter().find(|g| g.id == s.id)) {
            Some(g) => {
                e.name = g.key.clone();
                e.value = g.text.clone();
            }
            None => e.name = py_name(&e.name),
        }
        value_error(e)
    }

    /// `Params::validate` with errors as [`Parsed::error`] words them.
    pub fn validate(&self) -> PyResult<()> {
        self.params.validate().map_err(|e| self.error(e))
    }
}

/// The names a function of this kind accepts, in Python's spelling, for error messages.
pub fn accepted_names(accept: Accept) -> Vec<String> {
    let rows = TABLE.iter().filter(|s| accept.takes(s.group)).map(|s| py_name(s.name));
    let readings = readings::names().iter().filter(|_| accept != Accept::ControlsOnly).map(|n| n.to_string());
    let protocol = if accept.takes_protocol() { phase_names() } else { Vec::new() };
    rows.chain(readings).chain(protocol).collect()
}

/// Parameters from keyword arguments: table names (either spelling), readings and, for a run or
/// a sweep, the protocol's phases; a value of None means the default. Each value is checked as
/// it is read, then all of them together (`Params::validate`: the lateral shift against the
/// half width, the axial shift against D).
pub fn params_from(kwargs: Option<&Bound<'_, PyDict>>, accept: Accept) -> PyResult<Parsed> {
    let mut parsed = Parsed { params: Params::default(), strides: Strides::default(), given: Vec::new() };
    let mut chosen: Vec<(String, String)> = Vec::new();
    let phases = if accept.takes_protocol() { phases() } else { Vec::new() };
    let mut phases_given: Vec<(String, String)> = Vec::new();
    let Some(kwargs) = kwargs else { return Ok(parsed) };
    for (key, value) in kwargs.iter() {
        let key: String = key.extract().map_err(|_| value_error(format!("parameter names are text, not {}", given_text(&key))))?;
        if value.is_none() {
            continue;
        }
        let spec = spec_by_name(&key).filter(|s| accept.takes(s.group));
        let phase = phases.iter().find(|p| p.py_name() == py_name(&key));
        if let Some(phase) = phase {
            if let Some((_, first)) = phases_given.iter().find(|(n, _)| *n == phase.py_name()) {
                return Err(value_error(format!("{} given twice (as {first} and {key}): give each parameter once", phase.py_name())));
            }
            phases_given.push((phase.py_name(), key.clone()));
            let v = number(&key, &value, &phase.range)?;
            let mut next = parsed.strides;
            *(phase.field)(&mut next) = v;
            next.validate().map_err(|e| invalid(&key, &value, &e.range))?;
            parsed.strides = next;
        } else if let Some(spec) = spec {
            if let Some(g) = parsed.given.iter().find(|g| g.id == spec.id) {
                return Err(value_error(format!("{} given twice (as {} and {key}): give each parameter once", py_name(spec.name), g.key)));
            }
            let range = spec.range_text();
            let v = number(&key, &value, &range)?;
            parsed.given.push(Given { id: spec.id, key: key.clone(), text: given_text(&value) });
            // A control's range depends on the body (params::Scaling): checked with the whole
            // set once every keyword is read.
            if spec.group != Group::Controls {
                spec.check(v).map_err(|e| parsed.error(e))?;
            }
            parsed.params.set(spec.id, v);
        } else if accept != Accept::ControlsOnly && readings::is_reading(&key) {
            let values = readings::values(&py_name(&key));
            // A reading's valid values: its names, or (the bending frame) a share or its names.
            let range = if values.is_empty() { quadturn::model::params::bending_frame::RANGE.to_string() } else { format!("one of {}", values.join(", ")) };
            // A name as text, or a number (the bending frame's share), echoed as given.
            let (text, number): (String, Option<f64>) = match value.extract::<String>() {
                Ok(t) => (t, None),
                Err(_) => value.extract::<f64>().map(|v| (v.to_string(), Some(v))).map_err(|_| invalid(&key, &value, &range))?,
            };
            if chosen.iter().any(|(k, _)| py_name(k) == py_name(&key)) {
                return Err(value_error(format!("{} given twice: give each parameter once", py_name(&key))));
            }
            chosen.push((key.clone(), text.clone()));
            readings::variant(&chosen).map_err(|_| {
                value_error(match number {
                    Some(v) => ParamError::new(&key, v, range.clone()),
                    None => ParamError::text(&key, &text, range.clone()),
                })
            })?;
        } else {
            let what = match (accept, spec_by_name(&key).is_some() || readings::is_reading(&key)) {
                (Accept::Sweep, true) => format!("'{key}' is a control, set by the sweep itself"),
                (Accept::ControlsOnly, true) => format!("'{key}' is not a control: the body, dt and the readings are fixed when a Simulation is made"),
                _ => {
                    let names = accepted_names(accept);
                    let candidates: Vec<&str> = names.iter().map(String::as_str).collect();
                    let near = did_you_mean(&py_name(&key), &candidates).map_or(String::new(), |c| format!(" (did you mean {c}?)"));
                    format!("unknown parameter '{}'{near}", shortened(&key))
                }
            };
            return Err(value_error(format!("{what}: valid names are {}", accepted_names(accept).join(", "))));
        }
    }
    parsed.params.variant = readings::variant(&chosen).map_err(value_error)?;
    Ok(parsed)
}

/// A number or None, for an optional argument such as a duration.
pub fn optional_number(name: &str, obj: Option<&Bound<'_, PyAny>>, range: &str) -> PyResult<Option<f64>> {
    match obj {
        Some(o) if !o.is_none() => number(name, o, range).map(Some),
        _ => Ok(None),
    }
}
