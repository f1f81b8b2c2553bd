//! Values across the boundary: errors as `JsError`, results as JSON-compatible JS values,
//! parameters and goals read from JS objects with the parameter table's names and ranges.

use crate::model::params::{spec_by_name, Group, ParamSpec, Params, TABLE};
use serde::Serialize;
use wasm_bindgen::prelude::*;

pub(super) fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

pub(super) fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(js_err)
}

/// Parameters from a JS object: either full `Params` ({body, controls, variant, numerics}) or a
/// flat object of table names (`{propulsion: 330, "lateral-force": 100}`); missing values
/// take their defaults. Every value is validated.
pub(super) fn params_from_js(value: JsValue) -> Result<Params, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(Params::default());
    }
    let nested = ["body", "controls", "variant", "numerics"].iter().any(|k| js_sys::Reflect::has(&value, &JsValue::from_str(k)).unwrap_or(false));
    let params = if nested {
        serde_wasm_bindgen::from_value::<Params>(value).map_err(|e| js_err(format!("invalid parameters: {e}")))?
    } else {
        if !value.is_object() {
            return Err(js_err(format!("invalid parameters: expected an object, got {}", js_text(&value))));
        }
        let mut p = Params::default();
        let object: &js_sys::Object = value.unchecked_ref();
        for key in js_sys::Object::keys(object).iter() {
            let name = key.as_string().unwrap_or_default();
            let v = js_sys::Reflect::get(&value, &key).unwrap_or(JsValue::UNDEFINED);
            let spec = spec_by_name(&name).ok_or_else(|| {
                let names: Vec<&str> = TABLE.iter().map(|s| s.name).collect();
                js_err(format!("unknown parameter '{name}': valid names are {}", names.join(", ")))
            })?;
            let x = v.as_f64().ok_or_else(|| js_err(format!("invalid {} = {}: valid range is a number in {}", spec.name, js_text(&v), spec.range_text())))?;
            p.set(spec.id, x);
        }
        p
    };
    params.validate().map_err(js_err)?;
    Ok(params)
}

pub(super) fn js_text(v: &JsValue) -> String {
    v.as_string().map(|s| format!("'{s}'")).unwrap_or_else(|| format!("{v:?}"))
}

pub(super) fn control_spec(name: &str) -> Result<&'static ParamSpec, JsError> {
    spec_by_name(name).filter(|s| s.group == Group::Controls).ok_or_else(|| {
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
