//! Python values into the layer types. Names come from the parameter table, in Python's
//! spelling (`lateral_force`) or the CLI's (`lateral-force`); numbers must be real numbers
//! (not text, not bool) and are checked by the table and `Params::validate`; every
//! `ParamError` is raised as `ValueError` in its one style, naming the parameter as the caller
//! spelt it and quoting the value as given.

use crate::readings;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyString};
use quadturn::model::params::{spec_by_name, Group, ParamError, ParamId, Params, TABLE};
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
    /// Controls, body, numerics and the readings (run, Simulation).
    Everything,
    /// Body, numerics and the readings: a sweep sets the controls itself.
    AllButControls,
    /// The controls alone (a running Simulation's new controls).
    ControlsOnly,
}

impl Accept {
    fn takes(self, group: Group) -> bool {
        match self {
            Accept::Everything => true,
            Accept::AllButControls => group != Group::Controls,
            Accept::ControlsOnly => group == Group::Controls,
        }
    }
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
    rows.chain(readings).collect()
}

/// Parameters from keyword arguments: table names (either spelling) and readings; a value of
/// None means the table's default. Each value is checked as it is read, then all of them
/// together (`Params::validate`: the lateral shift against the half width, the axial shift
/// against D).
pub fn params_from(kwargs: Option<&Bound<'_, PyDict>>, accept: Accept) -> PyResult<Parsed> {
    let mut parsed = Parsed { params: Params::default(), given: Vec::new() };
    let mut chosen: Vec<(String, String)> = Vec::new();
    let Some(kwargs) = kwargs else { return Ok(parsed) };
    for (key, value) in kwargs.iter() {
        let key: String = key.extract().map_err(|_| value_error(format!("parameter names are text, not {}", given_text(&key))))?;
        if value.is_none() {
            continue;
        }
        let spec = spec_by_name(&key).filter(|s| accept.takes(s.group));
        if let Some(spec) = spec {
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
                (Accept::AllButControls, true) => format!("'{key}' is a control, set by the sweep itself"),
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
