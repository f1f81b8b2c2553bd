//! `sweep` and `merge`: the grid from Python arguments into an `experiments::sweep::SweepSpec`,
//! run by `sweep::run` on a thread pool of the call's own (rayon; `RAYON_NUM_THREADS` caps it)
//! without the GIL and stopped by Ctrl-C, the results as the CLI's CSV columns; shards put back
//! together with the CLI's checks (`sweep_file::merge`).
//!
//! The pool is the call's, not rayon's global one, so that a process forked after a sweep (a
//! `multiprocessing` pool with the fork start method) sweeps too: a global pool's threads do not
//! survive a fork, and its next use would wait for them forever.

use crate::columns::columns;
use crate::convert::{given_text, invalid, number, params_from, py_name, value_error, Accept};
use crate::interrupt::{check, interruptible};
use pyo3::exceptions::{PyOSError, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use pythonize::pythonize;
use quadturn::experiments::sweep::{self, CellResult, Kind, Strategy, SweepSpec};
use quadturn::experiments::sweep_file::{self, axis_error, MAX_VALUES};
use quadturn::model::params::{spec, ParamError, ParamId};

/// A grid axis as Python takes it, for error messages.
pub const GRID_FORM: &str =
    "(A, B, N): N values from A to B inclusive (N from 2 to 1000, or 1 when A = B); a list or array of 1 to 1000 values; one number; or the CLI's text 'A:B:N' or 'A,B,...'";

/// A grid axis: a tuple `(a, b, n)` is n evenly spaced values from a to b inclusive, checked as
/// the CLI checks `A:B:N`; a list (or an array, or any other sequence) is its values, as given;
/// one number is itself; text is the CLI's (`"a:b:n"`, `"a,b,c"`). A tuple of another length is
/// refused rather than read as values, and a list is never read as a range.
fn grid(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let bad = || invalid(name, obj, GRID_FORM);
    if let Ok(s) = obj.cast::<PyString>() {
        return sweep_file::parse_axis(name, &s.to_string_lossy()).map_err(|_| bad());
    }
    if let Ok(x) = number(name, obj, "") {
        return Ok(vec![x]);
    }
    if let Ok(t) = obj.cast::<PyTuple>() {
        let [a, b, n] = &t.iter().collect::<Vec<_>>()[..] else { return Err(bad()) };
        let (a, b) = (number(name, a, "").map_err(|_| bad())?, number(name, b, "").map_err(|_| bad())?);
        let n: i64 = if n.is_instance_of::<pyo3::types::PyBool>() { return Err(bad()) } else { n.extract().map_err(|_| bad())? };
        // Rust prints each float in its shortest round-trip form, so parse_range reads back the
        // very same numbers and applies the very same checks as to the CLI's text.
        return sweep::parse_range(name, &format!("{a}:{b}:{n}")).map_err(|_| bad());
    }
    let items: Vec<Bound<'_, PyAny>> = obj.try_iter().map_err(|_| bad())?.collect::<PyResult<_>>().map_err(|_| bad())?;
    if items.is_empty() || items.len() > MAX_VALUES {
        return Err(bad());
    }
    items.iter().map(|x| number(name, x, "").ok().filter(|v| v.is_finite()).ok_or_else(bad)).collect()
}

/// A strategy by name, in either spelling.
fn strategy(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Strategy> {
    let names: Vec<String> = Strategy::ALL.iter().map(|s| py_name(s.name())).collect();
    let bad = || invalid(name, obj, &format!("one of {}", names.join(", ")));
    let text: String = obj.extract().map_err(|_| bad())?;
    Strategy::parse(&text.replace('_', "-")).ok_or_else(bad)
}

/// Two different strategies: `"bending+lateral_force"` or `("bending", "lateral_force")`.
fn two(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<(Strategy, Strategy)> {
    let form = "two different strategies joined by + (bending+lateral_force), or a pair of names";
    let bad = || invalid(name, obj, form);
    let (a, b): (Bound<'_, PyAny>, Bound<'_, PyAny>) = if let Ok(s) = obj.cast::<PyString>() {
        let text = s.to_string_lossy().into_owned();
        let (a, b) = text.split_once('+').ok_or_else(bad)?;
        (PyString::new(obj.py(), a).into_any(), PyString::new(obj.py(), b).into_any())
    } else {
        let items: Vec<Bound<'_, PyAny>> = obj.try_iter().map_err(|_| bad())?.collect::<PyResult<_>>().map_err(|_| bad())?;
        let [a, b] = &items[..] else { return Err(bad()) };
        (a.clone(), b.clone())
    };
    let (p, q) = (strategy(name, &a)?, strategy(name, &b)?);
    if p == q {
        return Err(bad());
    }
    Ok((p, q))
}

/// `(k, n)` or `"K/N"`: every n-th cell from the k-th, 1-based.
fn shard(obj: &Bound<'_, PyAny>) -> PyResult<(usize, usize)> {
    let bad = || invalid("shard", obj, "(K, N) or 'K/N' with 1 <= K <= N");
    let (k, n): (usize, usize) = if let Ok(s) = obj.cast::<PyString>() {
        let text = s.to_string_lossy().into_owned();
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?)
    } else {
        if obj.is_instance_of::<pyo3::types::PyBool>() {
            return Err(bad());
        }
        obj.extract().map_err(|_| bad())?
    };
    if k == 0 || n == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

fn given<'py>(obj: Option<&Bound<'py, PyAny>>) -> Option<Bound<'py, PyAny>> {
    obj.filter(|o| !o.is_none()).cloned()
}

fn missing(name: &str, form: &str) -> PyErr {
    value_error(format!("missing {name}: valid range is {form}"))
}

/// What the Python `quadturn.sweep` returns: the kind's label, the columns, the CLI's CSV text,
/// and the protocol's phases in strides (`Strides` by its field names: warmup, ramp, settle,
/// measure).
pub type SweepOut<'py> = (String, Bound<'py, PyDict>, String, Bound<'py, PyAny>);

/// A grid value out of its parameter's range, naming the axis as the caller gave it:
/// `invalid intensity = (0, 600, 8): valid range is [-500, 500] dyn for lateral_force
/// (514.2857142857143 is outside)`.
fn axis_message(axis: &str, given: &Bound<'_, PyAny>, e: &ParamError, strategy: Option<Strategy>) -> PyErr {
    let of = strategy.map_or(String::new(), |s| format!(" for {}", py_name(s.name())));
    let text = given_text(given);
    let single = number(axis, given, "").is_ok_and(|v| format!("{v}") == e.value);
    let outside = if single { String::new() } else { format!(" ({} is outside)", e.value) };
    value_error(format!("invalid {} = {text}: valid range is {}{of}{outside}", py_name(axis), e.range))
}

#[pyfunction]
#[pyo3(signature = (*, strategy=None, pair=None, opposed=None, propulsion=None, intensity=None, t=None, s=None, axial_shift=None, shard=None, options=None))]
#[allow(clippy::too_many_arguments)]
pub fn run_sweep<'py>(
    py: Python<'py>,
    strategy: Option<&Bound<'py, PyAny>>,
    pair: Option<&Bound<'py, PyAny>>,
    opposed: Option<&Bound<'py, PyAny>>,
    propulsion: Option<&Bound<'py, PyAny>>,
    intensity: Option<&Bound<'py, PyAny>>,
    t: Option<&Bound<'py, PyAny>>,
    s: Option<&Bound<'py, PyAny>>,
    axial_shift: Option<&Bound<'py, PyAny>>,
    shard: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<SweepOut<'py>> {
    let kind = match (given(strategy), given(pair), given(opposed)) {
        (Some(x), None, None) => Kind::Single(self::strategy("strategy", &x)?),
        (None, Some(x), None) => {
            let (a, b) = two("pair", &x)?;
            Kind::Pair(a, b)
        }
        (None, None, Some(x)) => {
            let (a, b) = two("opposed", &x)?;
            Kind::Opposed(a, b)
        }
        (None, None, None) => {
            return Err(missing("strategy, pair or opposed", "one of bending, lateral_force, lateral_shift, or two joined by + such as bending+lateral_force"))
        }
        _ => return Err(value_error("give one of strategy, pair and opposed, not several")),
    };
    let propulsion_given = given(propulsion).ok_or_else(|| missing("propulsion", GRID_FORM))?;
    let propulsion = grid("propulsion", &propulsion_given)?;
    let (intensity_given, intensity, weights) = match kind {
        Kind::Single(_) => {
            for (name, v) in [("t", t), ("s", s)] {
                if let Some(v) = given(v) {
                    return Err(value_error(format!("{name} = {} is for pair and opposed sweeps; a strategy sweep takes intensity", given_text(&v))));
                }
            }
            let i = given(intensity).ok_or_else(|| missing("intensity", GRID_FORM))?;
            (Some(i.clone()), grid("intensity", &i)?, vec![])
        }
        Kind::Pair(..) | Kind::Opposed(..) => {
            if let Some(v) = given(intensity) {
                return Err(value_error(format!("intensity = {} is for strategy sweeps; a pair or opposed sweep takes t and s", given_text(&v))));
            }
            let t = grid("t", &given(t).ok_or_else(|| missing("t", GRID_FORM))?)?;
            (None, t, grid("s", &given(s).ok_or_else(|| missing("s", GRID_FORM))?)?)
        }
    };
    let axial_form = format!("one number, a list of numbers in {}, or (A, B, N)", spec(ParamId::AxialShift).range_text());
    let axial_given = given(axial_shift).ok_or_else(|| missing("axial_shift", &axial_form))?;
    let axial = grid("axial_shift", &axial_given).map_err(|_| invalid("axial_shift", &axial_given, &axial_form))?;
    let shard = given(shard).map(|x| self::shard(&x)).transpose()?;
    let base = params_from(options, Accept::Sweep)?;
    base.validate()?;
    let spec = SweepSpec {
        kind,
        propulsion,
        intensity,
        s: weights,
        axial_shift: axial,
        base: base.params,
        strides: base.strides,
    };
    if let Some(e) = axis_error(&spec) {
        let given = match e.axis {
            "propulsion" => Some(&propulsion_given),
            "axial-shift" => Some(&axial_given),
            _ => intensity_given.as_ref(),
        };
        if let Some(g) = given {
            return Err(axis_message(e.axis, g, &e.error, e.strategy));
        }
    }
    spec.validate().map_err(|e| base.error(e))?;
    let results = run_interruptibly(py, &spec, shard).map_err(|e| match e {
        Stopped::Error(e) => base.error(e),
        Stopped::Py(e) => e,
    })?;
    // The file `quadturn sweep` writes for this grid and shard: identity line, header, rows.
    Ok((spec.kind.label(), columns(py, &results)?, sweep_file::render(&spec, shard, &results, false), pythonize(py, &spec.strides)?))
}

enum Stopped {
    Error(ParamError),
    Py(PyErr),
}

/// `sweep::run` on a pool of this call's own, on a thread of its own, stopped by Ctrl-C.
fn run_interruptibly(py: Python<'_>, spec: &SweepSpec, shard: Option<(usize, usize)>) -> Result<Vec<CellResult>, Stopped> {
    let outcome = interruptible(py, |stop| {
        let pool = rayon::ThreadPoolBuilder::new().build().map_err(|e| format!("cannot start the sweep's threads: {e}"))?;
        Ok::<_, String>(pool.install(|| sweep::run_cancellable(spec, shard, &|_, _| {}, &check(stop))))
    })
    .map_err(Stopped::Py)?;
    match outcome {
        Err(e) => Err(Stopped::Py(PyOSError::new_err(e))),
        Ok(Err(e)) => Err(Stopped::Error(e)),
        Ok(Ok(Some(results))) => Ok(results),
        // Stopped without a signal raised: nothing asks for that, but it is not a result.
        Ok(Ok(None)) => Err(Stopped::Py(PyRuntimeError::new_err("quadturn: the sweep was stopped"))),
    }
}

/// What the Python `quadturn.merge` gets back: the merged sweep's label, columns and CSV text,
/// the merged file in the shards' format (the CSV again for CSV shards), and the phases in
/// strides its identity line records.
pub type MergeOut<'py> = (String, Bound<'py, PyDict>, String, String, Bound<'py, PyAny>);

/// Shards put back together with the CLI's checks: `files` as (name, text), all CSV or all JSON
/// (`json`).
#[pyfunction]
pub fn merge_files<'py>(py: Python<'py>, files: Vec<(String, String)>, json: bool) -> PyResult<MergeOut<'py>> {
    let merged = py.detach(|| sweep_file::merge(&files, json)).map_err(value_error)?;
    let file = sweep_file::read("the merged sweep", &merged).map_err(|e| PyRuntimeError::new_err(format!("{e} (a bug: please report it)")))?;
    let csv = if json { sweep_file::render(&file.spec, None, &file.results, false) } else { merged.clone() };
    Ok((file.spec.kind.label(), columns(py, &file.results)?, csv, merged, pythonize(py, &file.spec.strides)?))
}

/// Write `text` to `path` as the CLI writes its files: whole or not at all, a symbolic link
/// followed to its target, a FIFO or a device written in place.
#[pyfunction]
pub fn write_file(py: Python<'_>, path: std::path::PathBuf, text: &str) -> PyResult<()> {
    py.detach(|| quadturn::output::write_atomic(&path, text)).map_err(|e| PyOSError::new_err(format!("cannot write {}: {e}", path.display())))
}
