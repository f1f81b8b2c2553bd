//! The readings of the paper's ambiguous points (`params::Variant`: where the extension limit
//! is measured from, the frame of propulsion and the COM under bending), read through serde by
//! the names `Variant` itself declares. A reading added to `Variant` is accepted here, with its
//! valid values in the error message, without a change to this file.

use quadturn::model::params::Variant;
use serde::de::value::MapDeserializer;
use serde::Deserialize;
use std::fmt;

/// Why a reading could not be read; serde hands over the names it expected.
#[derive(Debug)]
pub enum ReadError {
    /// Not a field of `Variant`; its fields are these.
    UnknownField(&'static [&'static str]),
    /// Not a value of this reading; its values are these.
    UnknownValue(&'static [&'static str]),
    Other(String),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::UnknownField(names) => write!(f, "expected one of {}", names.join(", ")),
            ReadError::UnknownValue(values) => write!(f, "expected one of {}", values.join(", ")),
            ReadError::Other(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for ReadError {}

impl serde::de::Error for ReadError {
    fn custom<T: fmt::Display>(message: T) -> Self {
        ReadError::Other(message.to_string())
    }
    fn unknown_field(_: &str, expected: &'static [&'static str]) -> Self {
        ReadError::UnknownField(expected)
    }
    fn unknown_variant(_: &str, expected: &'static [&'static str]) -> Self {
        ReadError::UnknownValue(expected)
    }
}

/// Serde's spelling of a name or value: `nominal-target` -> `nominal_target`.
fn serde_name(text: &str) -> String {
    text.replace('-', "_")
}

/// The readings given as (name, value), in either spelling, as one `Variant`; the rest default.
pub fn variant(readings: &[(String, String)]) -> Result<Variant, ReadError> {
    let pairs: Vec<(String, String)> = readings.iter().map(|(k, v)| (serde_name(k), serde_name(v))).collect();
    Variant::deserialize(MapDeserializer::<_, ReadError>::new(pairs.iter().map(|(k, v)| (k.as_str(), v.as_str()))))
}

/// The names of the readings (`Variant`'s fields, snake_case).
pub fn names() -> &'static [&'static str] {
    // A field that no struct has: serde answers with the ones it has.
    match variant(&[(String::new(), String::new())]) {
        Err(ReadError::UnknownField(names)) => names,
        _ => &[],
    }
}

/// Whether `name` (either spelling) is a reading.
pub fn is_reading(name: &str) -> bool {
    names().contains(&serde_name(name).as_str())
}

/// The valid values of reading `name` (snake_case), for error messages.
pub fn values(name: &str) -> &'static [&'static str] {
    match variant(&[(name.to_string(), String::new())]) {
        Err(ReadError::UnknownValue(values)) => values,
        _ => &[],
    }
}
