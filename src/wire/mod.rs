//! The wire format: JSON request and response types and the one
//! conversion layer between them and the validated physics types. Nothing
//! here computes physics: a request is converted ([`convert`]), analysed by
//! the physics crate, and its answer mapped ([`response`]).
//!
//! Angles are degrees on the wire and radians inside; every field name carries
//! its unit. Every rejection names the offending field by JSON pointer
//! (RFC 6901) and says what was expected.

pub mod atmosphere;
pub mod convert;
pub mod diagnostics;
pub mod dynamics;
pub mod estimate;
pub mod finite;
pub mod geometry;
pub mod request;
pub mod response;
mod shape;
pub mod sounding;
pub mod sweep;
pub mod table;
pub mod vlm;
pub mod warning;
pub mod wind_csv;

use serde::de::DeserializeOwned;

/// One problem with one field of a request.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
pub struct FieldError {
    /// JSON pointer to the offending field ("" for the whole document).
    pub pointer: String,
    /// What is wrong and what was expected.
    pub message: String,
}

/// Why a request could not be turned into a problem to solve.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    /// The text is not JSON at all (or is truncated).
    #[error("malformed JSON: {0}")]
    Malformed(String),
    /// Well-formed JSON that does not describe a valid problem.
    #[error("{}", display_fields(.0))]
    Invalid(Vec<FieldError>),
}

fn display_fields(errors: &[FieldError]) -> String {
    errors
        .iter()
        .map(|e| {
            if e.pointer.is_empty() {
                e.message.clone()
            } else {
                format!("{}: {}", e.pointer, e.message)
            }
        })
        .collect::<Vec<_>>()
        .join("; ")
}

impl InputError {
    /// A single invalid field.
    pub fn field(pointer: impl Into<String>, message: impl Into<String>) -> InputError {
        InputError::Invalid(vec![FieldError {
            pointer: pointer.into(),
            message: message.into(),
        }])
    }
}

/// Escapes one reference token of a JSON pointer.
pub fn pointer_token(token: &str) -> String {
    token.replace('~', "~0").replace('/', "~1")
}

/// Parses `text` as `T`; a type mismatch, an unknown field or a repeated key
/// is reported with the JSON pointer of the field, text that is not JSON as
/// malformed.
pub fn from_json<T: DeserializeOwned>(text: &str) -> Result<T, InputError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let parsed: Result<T, _> = serde_path_to_error::deserialize(&mut de);
    let value = match parsed {
        Ok(v) => v,
        Err(e) => {
            let inner = e.inner();
            if inner.is_syntax() || inner.is_eof() {
                // serde_json calls some type errors syntax errors (an enum
                // given a number, an array one element too long).
                return Err(shape::data_error::<T>(text)
                    .unwrap_or_else(|| InputError::Malformed(inner.to_string())));
            }
            // A data error can come before the end of text that is not JSON
            // at all (`{"sail": [1, 2`): that is malformed, not a field's fault.
            if serde_json::from_str::<serde::de::IgnoredAny>(text).is_err() {
                return Err(InputError::Malformed(inner.to_string()));
            }
            return Err(InputError::field(
                to_pointer(e.path()),
                strip_position(&inner.to_string()),
            ));
        }
    };
    de.end().map_err(|e| InputError::Malformed(e.to_string()))?;
    if let Some(pointer) = shape::scan(text).duplicate {
        return Err(InputError::field(
            pointer,
            "this key appears more than once",
        ));
    }
    Ok(value)
}

/// As [`from_json`], and an array where the contract of `T` says object is
/// refused (a derived struct would take the sequence of its fields).
pub fn from_json_strict<T: DeserializeOwned + utoipa::ToSchema>(
    text: &str,
) -> Result<T, InputError> {
    let value = from_json::<T>(text)?;
    let scan = shape::scan(text);
    if !scan.arrays.is_empty()
        && let Some(e) = shape::array_for_object(&shape::Schemas::of::<T>(), &scan.arrays)
    {
        return Err(InputError::Invalid(vec![e]));
    }
    Ok(value)
}

/// As [`from_json`], from an already parsed value (a sweep's point).
pub fn from_value<T: DeserializeOwned>(value: serde_json::Value) -> Result<T, InputError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        InputError::field(to_pointer(e.path()), strip_position(&e.inner().to_string()))
    })
}

fn to_pointer(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut out = String::new();
    for segment in path.iter() {
        match segment {
            Segment::Seq { index } => out.push_str(&format!("/{index}")),
            Segment::Map { key } => out.push_str(&format!("/{}", pointer_token(key))),
            Segment::Enum { variant } => out.push_str(&format!("/{}", pointer_token(variant))),
            Segment::Unknown => {}
        }
    }
    out
}

/// serde_json appends " at line L column C" to data errors; the pointer says where.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

/// Checks a finite number; JSON cannot carry NaN but overflowing literals and
/// programmatic callers can.
pub(crate) fn finite(pointer: &str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InputError::field(pointer, "must be a finite number"))
    }
}
