//! Whole runs of the protocol from JS: one run (as `quadturn run --json`), and the page's heatmap
//! panels (`experiments::panels`): their plan, one column of cells at a time for a worker (the
//! cells of a column share a warm-up), the CSV of the computed cells exactly as `quadturn sweep`
//! writes it, and the heatmap colours (`experiments::colour`, the figures' table).

use super::convert::{get_field, js_err, js_text, params_from_js, to_js};
use crate::experiments::colour;
use crate::experiments::panels::{panel, speed_per_dyn};
use crate::experiments::scaling;
use crate::experiments::sweep::{csv_row, run_group, Cell, CellResult, Kind, SweepSpec, CSV_HEADER};
use crate::experiments::sweep_file::{self, Identity};
use crate::model::params::{Body, ParamError, Params};
use crate::model::protocol::{self, PerLimb, Protocol};
use crate::model::strategy::Strategy;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Run the paper's protocol (as `quadturn run --json`): straight walking, the turn ramped in,
/// settling, then the measurement; `duration` (s) scales it from its default length.
#[wasm_bindgen(js_name = runProtocol, unchecked_return_type = "Outcome")]
pub fn run_protocol(#[wasm_bindgen(unchecked_param_type = "ParamsInput")] params: JsValue, duration: Option<f64>) -> Result<JsValue, JsError> {
    let p = params_from_js(params)?;
    let default = Protocol::for_params(&p);
    let protocol = match duration {
        Some(d) => default.scaled_to(d).map_err(js_err)?,
        None => default,
    };
    to_js(&protocol::run(&p, &protocol).map_err(js_err)?)
}

/// The panel a request names: `{kind, n, axialShift, s, mass}` with `kind` as the CLI labels a
/// sweep (`bending`, `bending+lateral-force`, `lateral-force-vs-lateral-shift`), n cells per
/// side, the axial shift (cm), for a pair s, and optionally the body's mass (g): Table 1's body
/// without it, else the body the page's rule (`scaling::PAGE_RULE`) gives that mass.
fn panel_from_js(request: &JsValue) -> Result<SweepSpec, JsError> {
    if !request.is_object() {
        return Err(js_err(format!("invalid panel: expected an object {{kind, n, axialShift, s}}, got {}", js_text(request))));
    }
    let kind = get_field(request, "kind");
    let kind = Kind::parse(&kind.as_string().ok_or_else(|| js_err(ParamError::text("kind", &js_text(&kind), "a sweep label".into())))?).map_err(js_err)?;
    let number = |key: &str, range: &str| -> Result<Option<f64>, JsError> {
        let v = get_field(request, key);
        if v.is_undefined() || v.is_null() {
            return Ok(None);
        }
        v.as_f64().map(Some).ok_or_else(|| js_err(format!("invalid {key} = {}: valid range is a number in {range}", js_text(&v))))
    };
    let n = number("n", "[2, 100]")?.ok_or_else(|| js_err("missing n: cells per side, 2 to 100"))?;
    if n.fract() != 0.0 || n < 0.0 {
        return Err(js_err(ParamError::new("n", n, "[2, 100] cells per side (a whole number)".into())));
    }
    let axial = number("axialShift", "[0, 2] cm")?.ok_or_else(|| js_err("missing axialShift (cm)"))?;
    let s = number("s", "[0, 1]")?;
    let (lo, hi) = scaling::MASS_RANGE;
    let base = match number("mass", &format!("[{lo}, {hi}] g"))? {
        None => Params::default(),
        // The body and its step; the controls stay Table 1's defaults, as in `quadturn sweep`
        // given the body's flags (every cell sets propulsion, its strategies and the shift; the
        // others are 0 in any unit), so that the file's identity is the CLI's.
        Some(mass) => {
            let scaled = scaling::rule(scaling::PAGE_RULE).and_then(|r| r.params(mass, &Params::default())).map_err(js_err)?;
            Params { controls: Params::default().controls, ..scaled }
        }
    };
    panel(kind, n as usize, axial, s, base).map_err(js_err)
}

/// A panel's plan for the page: its grid (propulsion, intensity or t), the magnitudes of every
/// cell column by column, as controls by their table names (positive turns left), and what the
/// file of its results will say it is.
#[wasm_bindgen(js_name = panelPlan, unchecked_return_type = "PanelPlan")]
pub fn panel_plan(#[wasm_bindgen(unchecked_param_type = "PanelRequest")] request: JsValue) -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Plan {
        kind: String,
        propulsion: Vec<f64>,
        intensity: Vec<f64>,
        s: Option<f64>,
        axial_shift: f64,
        /// The body the panel runs on, and its integration step (s): Table 1's scaled by the
        /// body's time scale (`scaling::Rule::params`).
        body: Body,
        dt: f64,
        /// Each strategy's maximum on this body (the paper's for Table 1's).
        maxima: std::collections::BTreeMap<&'static str, f64>,
        speed_per_dyn: f64,
        /// Per column (propulsion), per row (intensity): the turning controls of the cell.
        columns: Vec<Vec<std::collections::BTreeMap<&'static str, f64>>>,
        identity: Identity,
        csv_header: &'static str,
    }
    let spec = panel_from_js(&request)?;
    let n = spec.intensity.len();
    let cells = spec.cells();
    let columns = cells
        .chunks(n)
        .map(|col| col.iter().map(|c| Strategy::ALL.iter().map(|s| (s.name(), s.value(&c.controls))).filter(|(_, v)| *v != 0.0).collect()).collect())
        .collect();
    to_js(&Plan {
        kind: spec.kind.label(),
        propulsion: spec.propulsion.clone(),
        intensity: spec.intensity.clone(),
        s: spec.s.first().copied(),
        axial_shift: spec.axial_shift[0],
        body: spec.base.body,
        dt: spec.base.numerics.dt,
        maxima: Strategy::ALL.iter().map(|s| (s.name(), s.max_for(&spec.base.body))).collect(),
        speed_per_dyn: speed_per_dyn(&spec.base.body),
        columns,
        identity: Identity::planned(&spec, None),
        csv_header: CSV_HEADER,
    })
}

/// One result of `panelColumn`: the cell's result with its CSV row, as `quadturn sweep` writes it.
#[derive(Serialize)]
struct ColumnResult<'a> {
    #[serde(flatten)]
    result: &'a CellResult,
    row: String,
}

/// Compute column `col` of a panel (cells sharing propulsion and axial shift, one warm-up):
/// each cell's result equals `runProtocol` of that cell, and its `row` is the CLI's CSV row.
#[wasm_bindgen(js_name = panelColumn, unchecked_return_type = "CellResult[]")]
pub fn panel_column(#[wasm_bindgen(unchecked_param_type = "PanelRequest")] request: JsValue, col: usize) -> Result<JsValue, JsError> {
    let spec = panel_from_js(&request)?;
    let n = spec.intensity.len();
    if col >= spec.propulsion.len() {
        return Err(js_err(ParamError::new("col", col as f64, format!("[0, {}]", spec.propulsion.len() - 1))));
    }
    let cells: Vec<Cell> = spec.cells()[col * n..(col + 1) * n].to_vec();
    let results = run_group(&spec.base, &spec.strides, &cells).map_err(js_err)?;
    let out = js_sys::Array::new();
    for r in &results {
        let v = to_js(&ColumnResult { result: r, row: csv_row(r) })?;
        // Per-limb values by limb, as `Outcome` and `Readout` have them (the sweep files keep
        // the CLI's arrays).
        for (key, value) in [
            ("dutyFactors", to_js(&PerLimb::from_array(r.duty_factors))?),
            ("strideFrequencies", to_js(&PerLimb::from_array(r.stride_frequencies))?),
            ("strides", to_js(&PerLimb::from_array(r.strides))?),
        ] {
            js_sys::Reflect::set(&v, &JsValue::from_str(key), &value).map_err(|_| js_err("cannot build a cell's result"))?;
        }
        out.push(&v);
    }
    Ok(out.into())
}

/// The CSV file of a panel's computed cells, byte for byte what `quadturn sweep` writes for the
/// same grid (its identity line, the header, the rows in cell order): `rows` are the `row`s of
/// `panelColumn` results, in any order. With every cell it merges like a sweep's file.
#[wasm_bindgen(js_name = panelCsv)]
pub fn panel_csv(#[wasm_bindgen(unchecked_param_type = "PanelRequest")] request: JsValue, rows: Vec<String>) -> Result<String, JsError> {
    let spec = panel_from_js(&request)?;
    let total = spec.cells().len();
    let mut indexed = Vec::with_capacity(rows.len());
    for (k, r) in rows.into_iter().enumerate() {
        let i = r.split(',').next().and_then(|c| c.parse::<usize>().ok()).filter(|&i| i < total);
        let i = i.ok_or_else(|| js_err(format!("invalid rows[{k}]: not a row of this panel (cell index 0 to {})", total - 1)))?;
        indexed.push((i, r));
    }
    indexed.sort_by_key(|r| r.0);
    if let Some(w) = indexed.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(js_err(format!("invalid rows: cell {} given twice", w[0].0)));
    }
    let rows: Vec<String> = indexed.into_iter().map(|(_, r)| r).collect();
    Ok(sweep_file::csv_file(&spec, None, &rows))
}

/// The heatmap colour of `x` as 0xRRGGBB: `sequential` (viridis, x in [0, 1]) or `diverging`
/// (RdBu, x in [-1, 1]), clamped; the figures' SVGs use the same table.
#[wasm_bindgen(js_name = heatmapColour)]
pub fn heatmap_colour(#[wasm_bindgen(unchecked_param_type = "'sequential' | 'diverging'")] scale: &str, x: f64) -> Result<u32, JsError> {
    let [r, g, b] = match scale {
        "sequential" => colour::sequential(x),
        "diverging" => colour::diverging(x),
        other => return Err(js_err(ParamError::text("scale", other, "one of sequential, diverging".into()))),
    };
    Ok(u32::from(r) << 16 | u32::from(g) << 8 | u32::from(b))
}
