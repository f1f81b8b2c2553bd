//! `sweep`: the grid from Python arguments into an `experiments::sweep::SweepSpec`, run by
//! `sweep::run` on every core (rayon; `RAYON_NUM_THREADS` caps it) without the GIL, the results
//! as the CLI's CSV columns.

use crate::columns::columns;
use crate::convert::{given_text, invalid, number, params_from, py_name, value_error, Accept};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use quadturn::experiments::sweep::{self, Kind, Strategy, SweepSpec, RANGE_FORM};
use quadturn::experiments::sweep_file;
use quadturn::model::params::{spec, ParamId};

/// A range as Python takes it, for error messages: the CLI's form with a tuple for `A:B:N`.
fn range_form() -> String {
    format!("{} (or one number, or the CLI's text 'A:B:N')", RANGE_FORM.replacen("A:B:N", "(A, B, N)", 1))
}

/// `(a, b, n)`: n evenly spaced values from a to b inclusive, checked as the CLI checks
/// `A:B:N` (`sweep::parse_range`: finite a and b, n from 1 to 1000); one number; or the CLI's
/// text itself.
fn grid(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let bad = || invalid(name, obj, &range_form());
    // The tuple becomes the CLI's text: Rust prints each float in its shortest round-trip form,
    // so parse_range reads back the very same numbers and applies the very same checks.
    let text = if let Ok(s) = obj.cast::<PyString>() {
        s.to_string_lossy().into_owned()
    } else if let Ok(x) = number(name, obj, "") {
        format!("{x}:{x}:1")
    } else {
        let items: Vec<Bound<'_, PyAny>> = obj.try_iter().map_err(|_| bad())?.collect::<PyResult<_>>().map_err(|_| bad())?;
        let [a, b, n] = &items[..] else { return Err(bad()) };
        let (a, b) = (number(name, a, "").map_err(|_| bad())?, number(name, b, "").map_err(|_| bad())?);
        let n: i64 = if n.is_instance_of::<pyo3::types::PyBool>() { return Err(bad()) } else { n.extract().map_err(|_| bad())? };
        format!("{a}:{b}:{n}")
    };
    sweep::parse_range(name, &text).map_err(|_| bad())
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

/// Axial shifts (cm): one number or a sequence of them.
fn axial_shifts(obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let range = spec(ParamId::AxialShift).range_text();
    let form = format!("one number or a sequence of numbers in {range}");
    if let Ok(x) = number("axial_shift", obj, &range) {
        return Ok(vec![x]);
    }
    if obj.is_instance_of::<PyString>() {
        return Err(invalid("axial_shift", obj, &form));
    }
    let items: Vec<Bound<'_, PyAny>> = obj.try_iter().map_err(|_| invalid("axial_shift", obj, &form))?.collect::<PyResult<_>>()?;
    if items.is_empty() {
        return Err(invalid("axial_shift", obj, &form));
    }
    items.iter().map(|x| number("axial_shift", x, &range)).collect()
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

/// What the Python `quadturn.sweep` returns: the kind's label, the columns, the CLI's CSV text.
pub type SweepOut<'py> = (String, Bound<'py, PyDict>, String);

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
    let form = range_form();
    let propulsion = grid("propulsion", &given(propulsion).ok_or_else(|| missing("propulsion", &form))?)?;
    let (intensity, weights) = match kind {
        Kind::Single(_) => {
            for (name, v) in [("t", t), ("s", s)] {
                if let Some(v) = given(v) {
                    return Err(value_error(format!("{name} = {} is for pair and opposed sweeps; a strategy sweep takes intensity", given_text(&v))));
                }
            }
            (grid("intensity", &given(intensity).ok_or_else(|| missing("intensity", &form))?)?, vec![])
        }
        Kind::Pair(..) | Kind::Opposed(..) => {
            if let Some(v) = given(intensity) {
                return Err(value_error(format!("intensity = {} is for strategy sweeps; a pair or opposed sweep takes t and s", given_text(&v))));
            }
            let t = grid("t", &given(t).ok_or_else(|| missing("t", &form))?)?;
            (t, grid("s", &given(s).ok_or_else(|| missing("s", &form))?)?)
        }
    };
    let axial = axial_shifts(
        &given(axial_shift)
            .ok_or_else(|| missing("axial_shift", &format!("one number or a sequence of numbers in {}", spec(ParamId::AxialShift).range_text())))?,
    )?;
    let shard = given(shard).map(|x| self::shard(&x)).transpose()?;
    let base = params_from(options, Accept::AllButControls)?;
    base.validate()?;
    let spec = SweepSpec {
        kind,
        propulsion,
        intensity,
        s: weights,
        axial_shift: axial,
        base: base.params,
        strides: Default::default(),
    };
    spec.validate().map_err(|e| base.error(e))?;
    let results = py.detach(|| sweep::run(&spec, shard, &|_, _| {})).map_err(|e| base.error(e))?;
    // The file `quadturn sweep` writes for this grid and shard: identity line, header, rows.
    Ok((spec.kind.label(), columns(py, &results)?, sweep_file::render(&spec, shard, &results, false)))
}
