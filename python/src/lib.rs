//! The Python front door of quadturn: the native module `quadturn._quadturn`, wrapped by the
//! pure-Python package `quadturn` (python/python/quadturn). Like the CLI and the wasm API it is
//! thin: it reads Python arguments into the layer types (`Params` by the parameter table,
//! `SweepSpec`, controls), calls the layers below, and returns their results through serde
//! (pythonize) or as numpy columns of the CLI's CSV schema. Every `ParamError` becomes a
//! `ValueError` with its one message style; the long calls (`run`, `sweep`,
//! `Simulation.advance`) release the GIL and stop at Ctrl-C (`interrupt`). `cli` is the
//! `quadturn` command itself, for the console script of the wheel.

mod columns;
mod convert;
mod interrupt;
mod readings;
mod simulation;
mod sweep;

use pyo3::prelude::*;

/// quadturn's native core (use the `quadturn` package, which wraps it).
#[pymodule]
mod _quadturn {
    use crate::columns::footfall_columns;
    use crate::convert::{given_text, optional_number, params_from, py_name, value_error, Accept};
    use crate::interrupt::{check, interruptible};
    use pyo3::exceptions::PyRuntimeError;
    use pyo3::prelude::*;
    use pyo3::types::{PyDict, PyList};
    use pythonize::pythonize;
    use quadturn::experiments::figures;
    use quadturn::experiments::sweep::Strategy;
    use quadturn::model::dynamics::MAX_PUSH;
    use quadturn::model::params::{spec, ParamId, TABLE};
    use quadturn::model::protocol::{self, Protocol, CONTROL_PERIOD};

    #[pymodule_export]
    use crate::simulation::Simulation;

    #[pymodule_export]
    use crate::sweep::{merge_files, run_sweep, write_file};

    /// The `quadturn` command line with these arguments (after the program's name): its exit
    /// code. Output goes to the process's stdout and stderr, as from the native binary.
    #[pyfunction]
    fn cli(py: Python<'_>, argv: Vec<String>) -> i32 {
        py.detach(|| quadturn::cli::main(&argv))
    }

    /// The parameter table: one dict per parameter with name (Python's spelling), cli_name,
    /// symbol (the paper's), unit, default, range (text), meaning, min, max, min_exclusive,
    /// max_exclusive, step (a suggested slider step) and group (controls, body, numerics).
    #[pyfunction]
    fn parameters(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
        let out = PyList::empty(py);
        for s in TABLE {
            let row = PyDict::new(py);
            row.set_item("name", py_name(s.name))?;
            row.set_item("cli_name", s.name)?;
            row.set_item("symbol", s.symbol)?;
            row.set_item("unit", s.unit)?;
            row.set_item("default", s.default)?;
            row.set_item("range", s.range_text())?;
            row.set_item("meaning", s.doc)?;
            // The rest as serde writes the row, so that a column added to the table appears.
            for (k, v) in pythonize(py, s)?.cast_into::<PyDict>()?.iter() {
                let k: String = k.extract()?;
                if !row.contains(&k)? && k != "id" && k != "doc" {
                    row.set_item(k, v)?;
                }
            }
            out.append(row)?;
        }
        Ok(out)
    }

    /// The paper's three turning strategies: name, cli_name, title, unit and max (the maximum
    /// magnitude of the paper's pair sweeps, in that unit).
    #[pyfunction]
    fn strategies(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
        let out = PyList::empty(py);
        for s in Strategy::ALL {
            let row = PyDict::new(py);
            row.set_item("name", py_name(s.name()))?;
            row.set_item("cli_name", s.name())?;
            row.set_item("title", s.title())?;
            row.set_item("unit", s.unit())?;
            row.set_item("max", s.max())?;
            out.append(row)?;
        }
        Ok(out)
    }

    /// One run of the paper's protocol (`quadturn.run` documents it): `values` by parameter
    /// name (and the protocol's phases in strides, `settle_strides` ...), `duration` the total
    /// simulated time (s) or None for the phases' own, `footfalls` whether to return the
    /// footfall record (as columns).
    #[pyfunction]
    #[pyo3(signature = (values=None, duration=None, footfalls=true))]
    fn run<'py>(py: Python<'py>, values: Option<&Bound<'py, PyDict>>, duration: Option<&Bound<'py, PyAny>>, footfalls: bool) -> PyResult<Bound<'py, PyDict>> {
        let parsed = params_from(values, Accept::Run)?;
        if !parsed.has(ParamId::Propulsion) {
            return Err(value_error(format!("missing propulsion: valid range is {}", spec(ParamId::Propulsion).range_text())));
        }
        parsed.validate()?;
        // As `quadturn run` builds it: the phases in strides, then scaled to the duration.
        let default = Protocol::in_strides(&parsed.params, &parsed.strides);
        // The protocol itself words the duration's range.
        let range = default.scaled_to(f64::NAN).map_or_else(|e| e.range, |_| String::new());
        let protocol = match optional_number("duration", duration, &range)? {
            Some(d) => default.scaled_to(d).map_err(|mut e| {
                e.value = duration.map_or_else(String::new, given_text);
                value_error(e)
            })?,
            None => default,
        };
        let params = parsed.params;
        let outcome = interruptible(py, |stop| protocol::run_cancellable(&params, &protocol, &check(stop)))?
            .map_err(|e| parsed.error(e))?
            .ok_or_else(|| PyRuntimeError::new_err("quadturn: the run was stopped"))?;
        let mut outcome = outcome;
        let events = std::mem::take(&mut outcome.footfalls);
        let out = pythonize(py, &outcome)?.cast_into::<PyDict>()?;
        out.set_item("steady_curvature", outcome.steady_curvature())?;
        if footfalls {
            out.set_item("footfalls", footfall_columns(py, &events)?)?;
        } else {
            out.set_item("footfalls", py.None())?;
        }
        Ok(out)
    }

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        // numpy's C API, loaded now: loaded at the first result instead, it is an import that a
        // pending Ctrl-C interrupts, and rust-numpy answers that with a panic.
        m.py().import("numpy")?;
        let _ = numpy::PyArray1::<f64>::zeros(m.py(), [0], false);
        m.add("MAX_PUSH", MAX_PUSH)?;
        m.add("CONTROL_PERIOD", CONTROL_PERIOD)?;
        // The grid of the paper's figures as `quadturn figures` draws them.
        m.add("FIGURE_PROPULSION", figures::PROPULSION)?;
        m.add("FIGURE_AXIAL_SHIFTS", figures::AXIAL_SHIFTS.to_vec())?;
        m.add("FIGURE_SPEED_BIN", figures::BIN)?;
        Ok(())
    }
}
