//! Results as numpy columns. A sweep's columns are the CLI's CSV schema itself
//! (`sweep::CSV_HEADER`, each row from `sweep::csv_row`), split and converted by the type the
//! schema gives each column (`sweep_file::column_kind`): so they are exactly the CLI's, value for
//! value, and follow any change of that schema. Whole numbers (`cell`, `strides_*`) are int64,
//! numbers float64 (NaN where the CSV is empty), true/false bool, names (`failure`) an object
//! array of str (None where empty). One column is added: the steadiness verdict computed here
//! (`CellResult::steady_curvature`).
//!
//! A run's footfall record is columns too, one row per event, a few dozen bytes each (a list of
//! dicts took some 700).

use numpy::PyArray1;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use quadturn::experiments::sweep::{csv_row, CellResult, CSV_HEADER};
use quadturn::experiments::sweep_file::{column_kind, ColumnKind};
use quadturn::model::geometry::Limb;
use quadturn::model::limbs::{LimbEvent, Transition};

/// Name of the added column: the curvature of a stable, steady turn, NaN otherwise (1/cm).
pub const STEADY: &str = "steady_curvature";

/// An object array of the strings `names[index(i)]`, each name one shared Python string.
fn names<'py>(py: Python<'py>, names: &[&str], index: impl Iterator<Item = usize>) -> Bound<'py, PyAny> {
    let strings: Vec<Py<PyAny>> = names.iter().map(|n| PyString::intern(py, n).into_any().unbind()).collect();
    PyArray1::from_vec(py, index.map(|i| strings[i].clone_ref(py)).collect()).into_any()
}

/// One column of the CSV values `values`, as its kind reads.
fn column<'py>(py: Python<'py>, name: &str, values: &[&str]) -> PyResult<Bound<'py, PyAny>> {
    let bad = |v: &str| PyRuntimeError::new_err(format!("column {name}: '{v}' is not of its kind (a bug: please report it)"));
    Ok(match column_kind(name) {
        ColumnKind::Integer => PyArray1::from_vec(py, values.iter().map(|v| v.parse::<i64>().map_err(|_| bad(v))).collect::<PyResult<Vec<i64>>>()?).into_any(),
        ColumnKind::Boolean => PyArray1::from_vec(py, values.iter().map(|v| *v == "true").collect()).into_any(),
        ColumnKind::Number => PyArray1::from_vec(
            py,
            values.iter().map(|v| if v.is_empty() { Ok(f64::NAN) } else { v.parse::<f64>().map_err(|_| bad(v)) }).collect::<PyResult<Vec<f64>>>()?,
        )
        .into_any(),
        ColumnKind::Text => {
            let objects: Vec<Py<PyAny>> = values.iter().map(|v| if v.is_empty() { py.None() } else { PyString::new(py, v).into_any().unbind() }).collect();
            PyArray1::from_vec(py, objects).into_any()
        }
    })
}

/// The columns of `results`, in the CSV's order, then `steady_curvature`.
pub fn columns<'py>(py: Python<'py>, results: &[CellResult]) -> PyResult<Bound<'py, PyDict>> {
    let header: Vec<&str> = CSV_HEADER.split(',').collect();
    let rows: Vec<String> = results.iter().map(csv_row).collect();
    let mut by_column: Vec<Vec<&str>> = vec![Vec::with_capacity(rows.len()); header.len()];
    for row in &rows {
        let fields: Vec<&str> = row.split(',').collect();
        if fields.len() != header.len() {
            return Err(PyRuntimeError::new_err(format!("a sweep row has {} fields, its header {}: {row}", fields.len(), header.len())));
        }
        for (column, field) in by_column.iter_mut().zip(fields) {
            column.push(field);
        }
    }
    let out = PyDict::new(py);
    for (name, values) in header.iter().zip(&by_column) {
        out.set_item(name, column(py, name, values)?)?;
    }
    let steady: Vec<f64> = results.iter().map(|r| r.steady_curvature().unwrap_or(f64::NAN)).collect();
    out.set_item(STEADY, PyArray1::from_vec(py, steady))?;
    Ok(out)
}

/// A footfall record as columns: limb (LF, RF, LH, RH), kind (touchdown, liftoff_unloaded,
/// liftoff_extended), t (s), paw_x, paw_y, com_x, com_y (world positions, cm), path (cm).
pub fn footfall_columns<'py>(py: Python<'py>, events: &[LimbEvent]) -> PyResult<Bound<'py, PyDict>> {
    let kinds = [Transition::Touchdown, Transition::LiftoffUnloaded, Transition::LiftoffExtended];
    let kind_names: Vec<String> = kinds.iter().map(|k| serde_json::to_value(k).ok().and_then(|v| v.as_str().map(String::from)).unwrap_or_default()).collect();
    let kind_names: Vec<&str> = kind_names.iter().map(String::as_str).collect();
    let limb_names: Vec<&str> = Limb::ALL.iter().map(|l| l.name()).collect();
    let out = PyDict::new(py);
    out.set_item("limb", names(py, &limb_names, events.iter().map(|e| e.limb.index())))?;
    out.set_item("kind", names(py, &kind_names, events.iter().map(|e| kinds.iter().position(|k| *k == e.kind).unwrap_or(0))))?;
    let number = |f: &dyn Fn(&LimbEvent) -> f64| PyArray1::from_vec(py, events.iter().map(f).collect());
    out.set_item("t", number(&|e| e.t))?;
    out.set_item("paw_x", number(&|e| e.paw.x))?;
    out.set_item("paw_y", number(&|e| e.paw.y))?;
    out.set_item("com_x", number(&|e| e.com.x))?;
    out.set_item("com_y", number(&|e| e.com.y))?;
    out.set_item("path", number(&|e| e.path))?;
    Ok(out)
}
