//! Whole runs of the protocol from JS: one run (as `quadturn run --json`) and the sweep cells the
//! figure workers compute, sharing a warm-up.

use super::convert::{js_err, js_text, params_from_js, to_js};
use crate::experiments::sweep::{run_group, Cell};
use crate::model::params::Controls;
use crate::model::protocol::{self, Protocol};
use crate::model::strategy::Strategy;
use wasm_bindgen::prelude::*;

/// Run the paper's protocol (as `quadturn run --json`); `duration` (s) scales it.
#[wasm_bindgen(js_name = runProtocol)]
pub fn run_protocol(params: JsValue, duration: Option<f64>) -> Result<JsValue, JsError> {
    let p = params_from_js(params)?;
    let default = Protocol::for_params(&p);
    let protocol = match duration {
        Some(d) => default.scaled_to(d).map_err(js_err)?,
        None => default,
    };
    to_js(&protocol::run(&p, &protocol).map_err(js_err)?)
}

/// Run sweep cells that share propulsion and axial shift, with one warm-up for all of them
/// (each result equals `runProtocol` of that cell). `base`: parameters as for `Simulation`
/// (propulsion, axial-shift, ...); `cells`: an array of objects giving `bending`,
/// `lateral-force` and `lateral-shift` (missing ones 0). Returns one result per cell.
#[wasm_bindgen(js_name = sweepGroup)]
pub fn sweep_group(base: JsValue, cells: JsValue) -> Result<JsValue, JsError> {
    let base = params_from_js(base)?;
    let list: &js_sys::Array = cells.dyn_ref().ok_or_else(|| js_err("cells: expected an array of objects"))?;
    let mut out = Vec::with_capacity(list.length() as usize);
    for (k, item) in list.iter().enumerate() {
        let mut c = Controls { bending: 0.0, lateral_force: 0.0, lateral_shift: 0.0, ..base.controls };
        for st in Strategy::ALL {
            let v = js_sys::Reflect::get(&item, &JsValue::from_str(st.name())).unwrap_or(JsValue::UNDEFINED);
            if v.is_undefined() {
                continue;
            }
            let x = v.as_f64().ok_or_else(|| js_err(format!("invalid cells[{k}].{} = {}: valid range is a number", st.name(), js_text(&v))))?;
            st.apply(&mut c, x);
        }
        out.push(Cell { index: k, controls: c, intensity: 0.0, s: None });
    }
    let results = run_group(&base, &out).map_err(js_err)?;
    to_js(&results)
}
