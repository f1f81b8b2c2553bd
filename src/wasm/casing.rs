//! The JS API's names, one rule for every value that crosses the boundary, applied here and
//! nowhere else: the keys of every object (struct fields and string map keys) are camelCase
//! (`stride_frequency` -> `strideFrequency`, `half_width` -> `halfWidth`), except the fields of
//! `Controls`, which are the parameter table's names (`lateral_force` -> `lateral-force`), the
//! names `setControl`, the sliders, the links and the CLI flags use for the controls. Values are
//! left as the model writes them (enum values such as `"support_lost"` are data, as in the
//! CLI's JSON).
//!
//! Outgoing, `JsWriter` is a serde serializer that writes any `Serialize` value as a plain JS
//! value (objects, arrays, numbers, strings, booleans, null; what JSON holds) with these names:
//! the Rust types keep their snake_case serde names for the CLI's JSON and Python, and a field
//! added to them crosses in camelCase with no change here. (It is a serializer of its own, not a
//! wrapper around serde-wasm-bindgen's, so each type's serialization is compiled once.)
//! Incoming, `model_key` undoes the rule for a key (`convert::from_js` checks the keys against
//! the JS form of a default value first).

use serde::ser::{self, Serialize};
use std::cell::RefCell;
use std::fmt;
use wasm_bindgen::prelude::*;

/// The struct whose fields are named as the parameter table names them.
const CONTROLS: &str = "Controls";

#[wasm_bindgen]
extern "C" {
    /// A plain object being filled in.
    #[wasm_bindgen(extends = js_sys::Object)]
    type Target;
    /// `object[key] = value`.
    #[wasm_bindgen(method, indexing_setter)]
    fn set(this: &Target, key: &JsValue, value: &JsValue);
}

#[inline(never)]
fn set(object: &js_sys::Object, key: &JsValue, value: &JsValue) {
    object.unchecked_ref::<Target>().set(key, value);
}

/// `snake_case` to `camelCase`; a name without an underscore is left as it is (`LF`, `dt`,
/// `lateral-force`).
pub(super) fn camel(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    let mut upper = false;
    for c in name.chars() {
        if c == '_' && !out.is_empty() {
            upper = true;
        } else if upper {
            out.push(c.to_ascii_uppercase());
            upper = false;
        } else {
            out.push(c);
        }
    }
    out
}

/// The model's field name for a key of the JS API: `halfWidth` -> `half_width`,
/// `lateral-force` -> `lateral_force` (the inverse of `camel` and of the controls' rule).
pub(super) fn model_key(key: &str) -> String {
    let mut out = String::with_capacity(key.len() + 4);
    for c in key.chars() {
        if c == '-' {
            out.push('_');
        } else if c.is_ascii_uppercase() {
            out.push('_');
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// A struct field's JS name as a JS string, made once per field (struct fields are `&'static`,
/// so the address names the field; a short list, searched in order).
#[inline(never)]
fn field_key(field: &'static str, controls: bool) -> JsValue {
    thread_local! {
        static KEYS: RefCell<Vec<(usize, bool, JsValue)>> = const { RefCell::new(Vec::new()) };
    }
    let at = field.as_ptr() as usize;
    KEYS.with(|keys| {
        let mut keys = keys.borrow_mut();
        if let Some((_, _, k)) = keys.iter().find(|(a, c, _)| *a == at && *c == controls) {
            return k.clone();
        }
        let name = if controls { field.replace('_', "-") } else { camel(field) };
        let k = JsValue::from_str(&name);
        keys.push((at, controls, k.clone()));
        k
    })
}

/// A value that cannot be written as a JS value.
#[derive(Debug)]
pub(super) struct WriteError(String);

impl fmt::Display for WriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for WriteError {}

impl ser::Error for WriteError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        WriteError(msg.to_string())
    }
}

/// Any `Serialize` value as a plain JS value with the JS API's names.
pub(super) fn write<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, WriteError> {
    value.serialize(JsWriter)
}

/// The serializer: each value becomes a JS value.
struct JsWriter;

/// An array being written (a sequence or a tuple), and the variant wrapping it, if any.
struct ArrayWriter {
    array: js_sys::Array,
    variant: Option<&'static str>,
}

/// An object being written (a struct or a map), and the variant wrapping it, if any.
struct ObjectWriter {
    object: js_sys::Object,
    controls: bool,
    variant: Option<&'static str>,
    key: Option<JsValue>,
}

/// `{variant: value}`: serde's external tagging, as the CLI's JSON writes an enum with data.
fn tagged(variant: Option<&'static str>, value: JsValue) -> JsValue {
    match variant {
        None => value,
        Some(v) => {
            let o = js_sys::Object::new();
            set(&o, &JsValue::from_str(v), &value);
            o.into()
        }
    }
}

impl ser::Serializer for JsWriter {
    type Ok = JsValue;
    type Error = WriteError;
    type SerializeSeq = ArrayWriter;
    type SerializeTuple = ArrayWriter;
    type SerializeTupleStruct = ArrayWriter;
    type SerializeTupleVariant = ArrayWriter;
    type SerializeMap = ObjectWriter;
    type SerializeStruct = ObjectWriter;
    type SerializeStructVariant = ObjectWriter;

    fn serialize_bool(self, v: bool) -> Result<JsValue, WriteError> {
        Ok(JsValue::from_bool(v))
    }
    fn serialize_i8(self, v: i8) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_i16(self, v: i16) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_i32(self, v: i32) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_i64(self, v: i64) -> Result<JsValue, WriteError> {
        self.serialize_f64(v as f64)
    }
    fn serialize_u8(self, v: u8) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_u16(self, v: u16) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_u32(self, v: u32) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_u64(self, v: u64) -> Result<JsValue, WriteError> {
        self.serialize_f64(v as f64)
    }
    fn serialize_f32(self, v: f32) -> Result<JsValue, WriteError> {
        self.serialize_f64(v.into())
    }
    fn serialize_f64(self, v: f64) -> Result<JsValue, WriteError> {
        Ok(JsValue::from_f64(v))
    }
    fn serialize_char(self, v: char) -> Result<JsValue, WriteError> {
        Ok(JsValue::from_str(v.encode_utf8(&mut [0; 4])))
    }
    fn serialize_str(self, v: &str) -> Result<JsValue, WriteError> {
        Ok(JsValue::from_str(v))
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<JsValue, WriteError> {
        Ok(v.iter().map(|&b| JsValue::from_f64(b.into())).collect::<js_sys::Array>().into())
    }
    fn serialize_none(self) -> Result<JsValue, WriteError> {
        Ok(JsValue::NULL)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<JsValue, WriteError> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<JsValue, WriteError> {
        Ok(JsValue::NULL)
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Result<JsValue, WriteError> {
        Ok(JsValue::NULL)
    }
    fn serialize_unit_variant(self, _name: &'static str, _index: u32, variant: &'static str) -> Result<JsValue, WriteError> {
        Ok(JsValue::from_str(variant))
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _name: &'static str, v: &T) -> Result<JsValue, WriteError> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(self, _name: &'static str, _index: u32, variant: &'static str, v: &T) -> Result<JsValue, WriteError> {
        Ok(tagged(Some(variant), v.serialize(self)?))
    }
    fn serialize_seq(self, _len: Option<usize>) -> Result<ArrayWriter, WriteError> {
        Ok(ArrayWriter { array: js_sys::Array::new(), variant: None })
    }
    fn serialize_tuple(self, len: usize) -> Result<ArrayWriter, WriteError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(self, _name: &'static str, len: usize) -> Result<ArrayWriter, WriteError> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(self, _name: &'static str, _index: u32, variant: &'static str, _len: usize) -> Result<ArrayWriter, WriteError> {
        Ok(ArrayWriter { array: js_sys::Array::new(), variant: Some(variant) })
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<ObjectWriter, WriteError> {
        Ok(ObjectWriter { object: js_sys::Object::new(), controls: false, variant: None, key: None })
    }
    fn serialize_struct(self, name: &'static str, _len: usize) -> Result<ObjectWriter, WriteError> {
        Ok(ObjectWriter { object: js_sys::Object::new(), controls: name == CONTROLS, variant: None, key: None })
    }
    fn serialize_struct_variant(self, _name: &'static str, _index: u32, variant: &'static str, _len: usize) -> Result<ObjectWriter, WriteError> {
        Ok(ObjectWriter { object: js_sys::Object::new(), controls: false, variant: Some(variant), key: None })
    }
}

impl ArrayWriter {
    fn push<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), WriteError> {
        self.array.push(&v.serialize(JsWriter)?);
        Ok(())
    }
    fn finish(self) -> Result<JsValue, WriteError> {
        Ok(tagged(self.variant, self.array.into()))
    }
}

macro_rules! array_writer {
    ($($trait:ident :: $method:ident),*) => {
        $(impl ser::$trait for ArrayWriter {
            type Ok = JsValue;
            type Error = WriteError;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), WriteError> {
                self.push(v)
            }
            fn end(self) -> Result<JsValue, WriteError> {
                self.finish()
            }
        })*
    };
}

array_writer!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

impl ObjectWriter {
    fn field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> Result<(), WriteError> {
        set(&self.object, &field_key(key, self.controls), &v.serialize(JsWriter)?);
        Ok(())
    }
    fn finish(self) -> Result<JsValue, WriteError> {
        Ok(tagged(self.variant, self.object.into()))
    }
}

impl ser::SerializeStruct for ObjectWriter {
    type Ok = JsValue;
    type Error = WriteError;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> Result<(), WriteError> {
        self.field(key, v)
    }
    fn end(self) -> Result<JsValue, WriteError> {
        self.finish()
    }
}

impl ser::SerializeStructVariant for ObjectWriter {
    type Ok = JsValue;
    type Error = WriteError;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> Result<(), WriteError> {
        self.field(key, v)
    }
    fn end(self) -> Result<JsValue, WriteError> {
        self.finish()
    }
}

impl ser::SerializeMap for ObjectWriter {
    type Ok = JsValue;
    type Error = WriteError;
    /// A map's keys are names too (a `#[serde(flatten)]`ed struct's fields arrive as map keys):
    /// a string key is renamed as a field is; a number becomes its text, as in JSON.
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), WriteError> {
        let k = k.serialize(JsWriter)?;
        let text = match (k.as_string(), k.as_f64()) {
            (Some(s), _) => camel(&s),
            (None, Some(x)) => format!("{x}"),
            _ => return Err(WriteError("a map key that is neither a string nor a number".into())),
        };
        self.key = Some(JsValue::from_str(&text));
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), WriteError> {
        let key = self.key.take().ok_or_else(|| WriteError("a map value without a key".into()))?;
        set(&self.object, &key, &v.serialize(JsWriter)?);
        Ok(())
    }
    fn end(self) -> Result<JsValue, WriteError> {
        self.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::{Controls, Params};
    use serde::Serialize;
    use std::collections::BTreeMap;
    use wasm_bindgen_test::*;

    fn get(v: &JsValue, path: &[&str]) -> JsValue {
        path.iter().fold(v.clone(), |o, k| js_sys::Reflect::get(&o, &JsValue::from_str(k)).unwrap())
    }

    fn keys(v: &JsValue) -> Vec<String> {
        js_sys::Object::keys(v.unchecked_ref::<js_sys::Object>()).iter().filter_map(|k| k.as_string()).collect()
    }

    #[wasm_bindgen_test]
    fn names_go_camel_case_and_controls_by_the_table() {
        #[derive(Serialize)]
        #[allow(non_snake_case)]
        struct Inner {
            duty_ratio_fore: f64,
            LF: u8,
        }
        #[derive(Serialize)]
        #[serde(rename_all = "snake_case")]
        enum Tagged {
            SomeThing { first_value: f64 },
            JustAName,
        }
        #[derive(Serialize)]
        struct Outer {
            stride_frequency: Option<f64>,
            missing_value: Option<f64>,
            inner: Vec<Inner>,
            pair: [f64; 2],
            controls: Controls,
            #[serde(flatten)]
            flat: BTreeMap<&'static str, &'static str>,
            tagged: Tagged,
            plain: Tagged,
        }
        let v = write(&Outer {
            stride_frequency: Some(2.0),
            missing_value: None,
            inner: vec![Inner { duty_ratio_fore: 1.0, LF: 1 }],
            pair: [1.0, 2.0],
            controls: Controls::default(),
            flat: BTreeMap::from([("flat_key", "kept_value")]),
            tagged: Tagged::SomeThing { first_value: 1.0 },
            plain: Tagged::JustAName,
        })
        .unwrap();
        assert_eq!(get(&v, &["strideFrequency"]).as_f64(), Some(2.0));
        assert!(get(&v, &["missingValue"]).is_null());
        assert_eq!(get(&v, &["inner", "0", "dutyRatioFore"]).as_f64(), Some(1.0));
        assert_eq!(get(&v, &["inner", "0", "LF"]).as_f64(), Some(1.0));
        assert_eq!(get(&v, &["pair", "1"]).as_f64(), Some(2.0));
        assert_eq!(keys(&get(&v, &["controls"])), ["propulsion", "bending", "lateral-force", "lateral-shift", "axial-shift"]);
        assert_eq!(get(&v, &["flatKey"]).as_string().as_deref(), Some("kept_value"), "a flattened field is a key too; values are data");
        assert_eq!(get(&v, &["tagged", "some_thing", "firstValue"]).as_f64(), Some(1.0), "variants are values, as the model names them");
        assert_eq!(get(&v, &["plain"]).as_string().as_deref(), Some("just_a_name"));
        assert!(keys(&v).iter().all(|k| !k.contains('_')), "{:?}", keys(&v));
    }

    #[wasm_bindgen_test]
    fn model_key_undoes_both_rules() {
        for field in ["half_width", "max_displacement", "displacement_reference", "dt", "lateral_force"] {
            assert_eq!(model_key(&camel(field)), field);
            assert_eq!(model_key(&field.replace('_', "-")), field);
        }
        let p = write(&Params::default()).unwrap();
        assert_eq!(get(&p, &["body", "halfWidth"]).as_f64(), Some(1.0));
        assert_eq!(get(&p, &["variant", "bendingFrame"]).as_f64(), Some(crate::model::params::bending_frame::DEFAULT));
    }
}
