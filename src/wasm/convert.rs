//! Values across the boundary: errors as `JsError`, results as JSON-compatible JS values with
//! the JS API's names (`casing`), parameters and goals read from JS objects with the parameter
//! table's names and ranges.

use super::casing::{self, model_key};
use crate::model::params::{spec_by_name, Group, ParamSpec, Params, TABLE};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

pub(super) fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A Rust value as a plain JS value (objects, arrays, numbers, strings, null), its keys named
/// by the JS API's rule (`casing`).
pub(super) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    casing::write(value).map_err(js_err)
}

fn is_plain_object(v: &JsValue) -> bool {
    v.is_object() && !js_sys::Array::is_array(v)
}

pub(super) fn keys(v: &JsValue) -> Vec<String> {
    js_sys::Object::keys(v.unchecked_ref::<js_sys::Object>()).iter().filter_map(|k| k.as_string()).collect()
}

/// A copy of `given` with its keys as the model names its fields, checked against `schema`, the
/// JS form of a default value: a key the schema does not have, or a number given as something
/// else, is an error naming it with its path (`body.halfWidth`) and what is valid there.
fn model_keys(given: &JsValue, schema: &JsValue, path: &str) -> Result<JsValue, JsError> {
    if is_plain_object(schema) {
        let fields = keys(schema);
        if !is_plain_object(given) {
            return Err(js_err(format!("invalid {path} = {}: valid range is an object with {}", js_text(given), fields.join(", "))));
        }
        let out = js_sys::Object::new();
        for key in keys(given) {
            let at = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
            if !fields.contains(&key) {
                let place = if path.is_empty() { String::new() } else { format!(" in {path}") };
                return Err(js_err(format!("unknown field '{key}'{place}: valid fields are {}", fields.join(", "))));
            }
            let value = model_keys(&get_field(given, &key), &get_field(schema, &key), &at)?;
            js_sys::Reflect::set(&out, &JsValue::from_str(&model_key(&key)), &value).map_err(|_| js_err("cannot read the parameters"))?;
        }
        return Ok(out.into());
    }
    if schema.as_f64().is_some() && given.as_f64().is_none() {
        let leaf = path.rsplit('.').next().unwrap_or(path);
        // The bending frame is a share that also takes its names ('segment', 'body'): serde reads
        // them (params::bending_frame), and names the valid ones for any other text.
        if leaf == "bendingFrame" && given.as_string().is_some() {
            return Ok(given.clone());
        }
        let range = spec_by_name(&model_key(leaf)).map_or("a number".to_string(), |s| format!("a number in {}", s.range_text()));
        return Err(js_err(format!("invalid {path} = {}: valid range is {range}", js_text(given))));
    }
    Ok(given.clone())
}

/// A Rust value from a JS object written with the JS API's names (as `to_js` writes them);
/// missing fields take their defaults.
fn from_js<T: Serialize + DeserializeOwned + Default>(value: &JsValue) -> Result<T, JsError> {
    let schema = to_js(&T::default())?;
    let renamed = model_keys(value, &schema, "")?;
    serde_wasm_bindgen::from_value(renamed).map_err(|e| js_err(format!("invalid parameters: {}", de_text(e))))
}

/// A serde-wasm-bindgen error's message (its Display is a JS Error's, "Error: ...").
pub(super) fn de_text(e: serde_wasm_bindgen::Error) -> String {
    let v = JsValue::from(e);
    v.dyn_ref::<js_sys::Error>().map_or_else(|| js_text(&v), |e| String::from(e.message()))
}

/// Parameters from a JS object: either full `Params` (`{body, controls, variant, numerics}`,
/// as `Simulation.params()` gives them: `body.halfWidth`, `controls["lateral-force"]`) or a
/// flat object of table names (`{propulsion: 330, "lateral-force": 100, "half-width": 1}`);
/// missing values take their defaults. Every value is validated.
pub(super) fn params_from_js(value: JsValue) -> Result<Params, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(Params::default());
    }
    if !is_plain_object(&value) {
        return Err(js_err(format!("invalid parameters: expected an object, got {}", js_text(&value))));
    }
    let nested = ["body", "controls", "variant", "numerics"].iter().any(|k| js_sys::Reflect::has(&value, &JsValue::from_str(k)).unwrap_or(false));
    let params = if nested {
        from_js::<Params>(&value)?
    } else {
        let mut p = Params::default();
        for name in keys(&value) {
            let spec = spec_by_name(&name).filter(|s| s.name == name).ok_or_else(|| {
                let names: Vec<&str> = TABLE.iter().map(|s| s.name).collect();
                js_err(format!("unknown parameter '{name}': valid names are {}", names.join(", ")))
            })?;
            p.set(spec.id, number(&get_field(&value, &name), spec)?);
        }
        p
    };
    params.validate().map_err(js_err)?;
    Ok(params)
}

/// A number for the table's parameter `spec`, or the error naming it, the value and the range.
pub(super) fn number(v: &JsValue, spec: &ParamSpec) -> Result<f64, JsError> {
    v.as_f64().ok_or_else(|| js_err(format!("invalid {} = {}: valid range is a number in {}", spec.name, js_text(v), spec.range_text())))
}

/// A decimal number as text (`12`, `-0.5`, `.5`, `1e-3`; white space around it ignored), as
/// JSON and the CLI's flags write numbers; `None` for anything else (`0x10`, `1,5`, `''`).
/// Read by JavaScript's `parseFloat`, so the wasm carries no float parser of its own.
pub(super) fn decimal(text: &str) -> Option<f64> {
    let t = text.trim();
    let (mantissa, exponent) = t.split_once(['e', 'E']).unwrap_or((t, "0"));
    let unsigned = |s: &str| s.strip_prefix(['+', '-']).unwrap_or(s).to_string();
    let m = unsigned(mantissa);
    let (int, frac) = m.split_once('.').unwrap_or((&m, ""));
    let digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
    let e = unsigned(exponent);
    let ok = digits(int) && digits(frac) && !(int.is_empty() && frac.is_empty()) && !e.is_empty() && digits(&e);
    let x = js_sys::parse_float(t);
    (ok && x.is_finite()).then_some(x)
}

/// A JS value in an error message: text quoted as typed, numbers and the rest as JSON has them.
pub(super) fn js_text(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        format!("'{s}'")
    } else if let Some(x) = v.as_f64() {
        format!("{x}")
    } else if let Some(b) = v.as_bool() {
        b.to_string()
    } else if v.is_null() {
        "null".into()
    } else if v.is_undefined() {
        "undefined".into()
    } else if js_sys::Array::is_array(v) {
        "an array".into()
    } else {
        "an object".into()
    }
}

pub(super) fn control_spec(name: &str) -> Result<&'static ParamSpec, JsError> {
    spec_by_name(name).filter(|s| s.group == Group::Controls && s.name == name).ok_or_else(|| {
        let names: Vec<&str> = TABLE.iter().filter(|s| s.group == Group::Controls).map(|s| s.name).collect();
        js_err(format!("unknown control '{name}': valid controls are {}", names.join(", ")))
    })
}

pub(super) fn get_field(obj: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

pub(super) fn number_field(obj: &JsValue, key: &str, range: &str) -> Result<Option<f64>, JsError> {
    let v = get_field(obj, key);
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    v.as_f64().map(Some).ok_or_else(|| js_err(format!("invalid {key} = {}: valid range is a number in {range}", js_text(&v))))
}
