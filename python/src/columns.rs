//! A sweep's results as numpy columns. The columns are the CLI's CSV schema itself
//! (`sweep::CSV_HEADER`, each row from `sweep::csv_row`), split and converted, so they are
//! exactly the CLI's, value for value, and follow any change of that schema. A column is bool
//! if every value is `true` or `false`; float64 if every value is a number or empty (NaN; so
//! also a column with no value at all, as pandas reads it); otherwise text (an object array of
//! str, None where empty). One column is added: the steadiness verdict computed here
//! (`CellResult::steady_curvature`).

use numpy::PyArray1;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadturn::experiments::sweep::{csv_row, CellResult, CSV_HEADER};

/// Name of the added column: the curvature of a stable, steady turn, NaN otherwise (1/cm).
pub const STEADY: &str = "steady_curvature";

fn is_bool(v: &str) -> bool {
    v == "true" || v == "false"
}

fn is_number(v: &str) -> bool {
    v.is_empty() || v.parse::<f64>().is_ok()
}

/// One column of the CSV values `values` as a numpy array.
fn column<'py>(py: Python<'py>, values: &[&str]) -> Bound<'py, PyAny> {
    if !values.is_empty() && values.iter().all(|v| is_bool(v)) {
        PyArray1::from_vec(py, values.iter().map(|v| *v == "true").collect()).into_any()
    } else if values.iter().all(|v| is_number(v)) {
        PyArray1::from_vec(py, values.iter().map(|v| v.parse().unwrap_or(f64::NAN)).collect()).into_any()
    } else {
        let objects: Vec<Py<PyAny>> =
            values.iter().map(|v| if v.is_empty() { py.None() } else { pyo3::types::PyString::new(py, v).into_any().unbind() }).collect();
        PyArray1::from_vec(py, objects).into_any()
    }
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
        out.set_item(name, column(py, values))?;
    }
    let steady: Vec<f64> = results.iter().map(|r| r.steady_curvature().unwrap_or(f64::NAN)).collect();
    out.set_item(STEADY, PyArray1::from_vec(py, steady))?;
    Ok(out)
}
