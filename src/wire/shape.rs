//! What serde's derived deserializers let through or misreport, checked on
//! the JSON itself:
//! - an object with a repeated key (a map silently keeps the last value);
//! - an array where the contract says object (a derived struct also accepts
//!   the sequence of its fields, which no client means);
//! - valid JSON that serde_json reports as a syntax error (an enum given a
//!   number or null, an array one element too long): these are data errors at
//!   a field, reported with its pointer and, for enums, the allowed names.
//!
//! The object/array check reads the contract's own schemas (utoipa's), so it
//! cannot disagree with the published document.

use std::collections::{BTreeMap, HashSet};

use serde::de::{DeserializeOwned, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::Value;

use super::{FieldError, InputError, pointer_token};

/// Where the JSON text has a repeated key, and where it has arrays.
#[derive(Default)]
pub(crate) struct Scan {
    /// The pointer of the first repeated key.
    pub duplicate: Option<String>,
    /// The pointer of every array, outermost first.
    pub arrays: Vec<String>,
}

/// Scans `text` (already known to parse) for repeated keys and arrays.
pub(crate) fn scan(text: &str) -> Scan {
    let mut out = Scan::default();
    let mut path = Vec::new();
    let mut de = serde_json::Deserializer::from_str(text);
    // A text the typed parse accepted also scans; if not, the scan is skipped.
    let _ = Walker {
        path: &mut path,
        out: &mut out,
    }
    .deserialize(&mut de);
    out
}

struct Walker<'a> {
    path: &'a mut Vec<String>,
    out: &'a mut Scan,
}

impl Walker<'_> {
    fn pointer(&self, last: Option<&str>) -> String {
        let mut p: String = self
            .path
            .iter()
            .map(|t| format!("/{}", pointer_token(t)))
            .collect();
        if let Some(t) = last {
            p.push('/');
            p.push_str(&pointer_token(t));
        }
        p
    }
}

impl<'de> DeserializeSeed<'de> for Walker<'_> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Walker<'_> {
    type Value = ();
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E>(self, _: bool) -> Result<(), E> {
        Ok(())
    }
    fn visit_i64<E>(self, _: i64) -> Result<(), E> {
        Ok(())
    }
    fn visit_u64<E>(self, _: u64) -> Result<(), E> {
        Ok(())
    }
    fn visit_f64<E>(self, _: f64) -> Result<(), E> {
        Ok(())
    }
    fn visit_str<E>(self, _: &str) -> Result<(), E> {
        Ok(())
    }
    fn visit_unit<E>(self) -> Result<(), E> {
        Ok(())
    }
    fn visit_none<E>(self) -> Result<(), E> {
        Ok(())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let at = self.pointer(None);
        self.out.arrays.push(at);
        let mut index = 0usize;
        loop {
            self.path.push(index.to_string());
            let next = seq.next_element_seed(Walker {
                path: &mut *self.path,
                out: &mut *self.out,
            })?;
            self.path.pop();
            if next.is_none() {
                return Ok(());
            }
            index += 1;
        }
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let mut keys = HashSet::new();
        while let Some(key) = map.next_key::<String>()? {
            if self.out.duplicate.is_none() && !keys.insert(key.clone()) {
                self.out.duplicate = Some(self.pointer(Some(&key)));
            }
            self.path.push(key);
            map.next_value_seed(Walker {
                path: &mut *self.path,
                out: &mut *self.out,
            })?;
            self.path.pop();
        }
        Ok(())
    }
}

/// The contract's schemas of `T`: its own and every one it refers to, as JSON.
pub(crate) struct Schemas {
    root: Value,
    named: BTreeMap<String, Value>,
}

impl Schemas {
    pub(crate) fn of<T: utoipa::ToSchema>() -> Schemas {
        let mut all = Vec::new();
        T::schemas(&mut all);
        let json = |s: &utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>| {
            serde_json::to_value(s).unwrap_or(Value::Null)
        };
        let mut named: BTreeMap<String, Value> =
            all.iter().map(|(n, s)| (n.clone(), json(s))).collect();
        named.insert(T::name().into_owned(), json(&T::schema()));
        Schemas {
            root: json(&T::schema()),
            named,
        }
    }

    fn resolve<'a>(&'a self, schema: &'a Value) -> &'a Value {
        let mut s = schema;
        // References are followed a bounded number of times (no cycles here).
        for _ in 0..16 {
            match s.get("$ref").and_then(Value::as_str) {
                Some(r) => match r.rsplit('/').next().and_then(|n| self.named.get(n)) {
                    Some(next) => s = next,
                    None => return s,
                },
                None => return s,
            }
        }
        s
    }

    /// The alternatives a value at `schema` may take, references followed.
    fn alternatives<'a>(&'a self, schema: &'a Value) -> Vec<&'a Value> {
        let s = self.resolve(schema);
        for key in ["oneOf", "anyOf", "allOf"] {
            if let Some(list) = s.get(key).and_then(Value::as_array) {
                return list.iter().flat_map(|a| self.alternatives(a)).collect();
            }
        }
        vec![s]
    }

    /// The schemas at `tokens` below the root (several when alternatives branch).
    fn at(&self, tokens: &[&str]) -> Vec<&Value> {
        let mut here = vec![&self.root];
        for token in tokens {
            let mut next = Vec::new();
            for s in here.iter().flat_map(|s| self.alternatives(s)) {
                if let Some(p) = s.get("properties").and_then(|p| p.get(*token)) {
                    next.push(p);
                } else if let Some(items) = s.get("items") {
                    next.push(items);
                } else if let Some(a) = s.get("additionalProperties").filter(|a| a.is_object()) {
                    next.push(a);
                } else if let Some(p) = s.get("prefixItems").and_then(Value::as_array) {
                    next.extend(token.parse::<usize>().ok().and_then(|i| p.get(i)));
                }
            }
            here = next;
        }
        here
    }

    /// True when every schema the contract allows at `tokens` is an object.
    fn wants_object(&self, tokens: &[&str]) -> bool {
        let alternatives: Vec<&Value> = self
            .at(tokens)
            .into_iter()
            .flat_map(|s| self.alternatives(s))
            .filter(|s| s.get("type") != Some(&Value::String("null".into())))
            .collect();
        !alternatives.is_empty()
            && alternatives
                .iter()
                .all(|s| s.get("type") == Some(&Value::String("object".into())))
    }
}

/// The first array in `arrays` where the contract of `T` says object.
pub(crate) fn array_for_object(schemas: &Schemas, arrays: &[String]) -> Option<FieldError> {
    arrays.iter().find_map(|pointer| {
        let tokens: Vec<String> = pointer
            .split('/')
            .skip(1)
            .map(|t| t.replace("~1", "/").replace("~0", "~"))
            .collect();
        let tokens: Vec<&str> = tokens.iter().map(String::as_str).collect();
        schemas.wants_object(&tokens).then(|| FieldError {
            pointer: pointer.clone(),
            message: "expected an object with named fields, not an array".into(),
        })
    })
}

/// A data error at a field for valid JSON that serde_json reported as a
/// syntax error; `None` when the text is not JSON at all.
pub(crate) fn data_error<T: DeserializeOwned>(text: &str) -> Option<InputError> {
    let value: Value = serde_json::from_str(text).ok()?;
    let Err(e) = serde_path_to_error::deserialize::<_, T>(value.clone()) else {
        return None;
    };
    let pointer = super::to_pointer(e.path());
    let message = super::strip_position(&e.inner().to_string());
    let message = match allowed_names::<T>(&value, &pointer) {
        Some(names) => format!(
            "{}, expected one of {names}",
            message.split(", expected").next().unwrap_or(&message)
        ),
        None => message,
    };
    Some(InputError::field(pointer, message))
}

/// The names an enum field accepts, found by offering it a name it cannot have.
fn allowed_names<T: DeserializeOwned>(value: &Value, pointer: &str) -> Option<String> {
    let mut probe = value.clone();
    *probe.pointer_mut(pointer)? = Value::String("\u{1}".into());
    let Err(e) = serde_path_to_error::deserialize::<_, T>(probe) else {
        return None;
    };
    let message = e.inner().to_string();
    (super::to_pointer(e.path()) == pointer && message.starts_with("unknown variant"))
        .then(|| message.split("expected one of ").nth(1).map(str::to_string))
        .flatten()
}
