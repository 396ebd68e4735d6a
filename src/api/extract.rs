//! The request extractors. The JSON body: content type, size, syntax and
//! arrival-time problems become problem+json answers (415, 413, 400, 408),
//! and invalid content a 422 that names each field by JSON pointer. The query
//! string: a parameter given twice, or one that does not parse, is a 422
//! problem naming it, never axum's plain-text rejection.

use std::collections::BTreeSet;
use std::time::Duration;

use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use axum::http::{StatusCode, header};
use serde::de::DeserializeOwned;

use super::problem::Problem;
use crate::wire::diagnostics::ProblemType;
use crate::wire::{FieldError, InputError, from_json_strict};

/// How long a whole request body may take to arrive (a request extension,
/// set by the router): a client that trickles or stalls its body gets a 408
/// instead of holding a connection and a handler.
#[derive(Debug, Clone, Copy)]
pub struct BodyReadTimeout(pub Duration);

/// A request body parsed as `T`.
pub struct JsonBody<T>(pub T);

impl<S, T> FromRequest<S> for JsonBody<T>
where
    T: DeserializeOwned + utoipa::ToSchema,
    S: Send + Sync,
{
    type Rejection = Problem;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        let content_type = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_ascii_lowercase();
        let essence = content_type
            .split(';')
            .next()
            .unwrap_or("")
            .trim()
            .to_string();
        if !(essence == "application/json"
            || (essence.starts_with("application/") && essence.ends_with("+json")))
        {
            return Err(Problem::of(
                ProblemType::UnsupportedMediaType,
                format!(
                    "the body must be application/json, got {}",
                    if essence.is_empty() {
                        "no content type".to_string()
                    } else {
                        essence
                    }
                ),
            ));
        }
        let timeout = req.extensions().get::<BodyReadTimeout>().map(|t| t.0);
        let read = Bytes::from_request(req, state);
        let read = match timeout {
            Some(t) => tokio::time::timeout(t, read)
                .await
                .map_err(|_| Problem::body_timeout(t.as_secs_f64()))?,
            None => read.await,
        };
        let bytes = read.map_err(|rejection| {
            if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                Problem::of(
                    ProblemType::BodyTooLarge,
                    "the request body exceeds the service's limit",
                )
            } else {
                Problem::malformed(rejection.body_text())
            }
        })?;
        let text = std::str::from_utf8(&bytes)
            .map_err(|e| Problem::malformed(format!("the body is not UTF-8: {e}")))?;
        from_json_strict::<T>(text)
            .map(JsonBody)
            .map_err(Problem::from)
    }
}

/// The query string parsed as `T`; each parameter at most once.
pub struct QueryParams<T>(pub T);

impl<S, T> FromRequestParts<S> for QueryParams<T>
where
    T: DeserializeOwned,
    S: Send + Sync,
{
    type Rejection = Problem;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, Self::Rejection> {
        let query = parts.uri.query().unwrap_or("");
        let pairs: Vec<(String, String)> = serde_urlencoded::from_str(query).map_err(|e| {
            Problem::from(InputError::field(
                "",
                format!("the query string does not parse: {e}"),
            ))
        })?;
        let mut seen = BTreeSet::new();
        let mut repeated = BTreeSet::new();
        for (name, _) in &pairs {
            if !seen.insert(name.as_str()) {
                repeated.insert(name.as_str());
            }
        }
        if !repeated.is_empty() {
            return Err(Problem::invalid(
                repeated
                    .into_iter()
                    .map(|name| FieldError {
                        pointer: format!("/{}", name.replace('~', "~0").replace('/', "~1")),
                        message: format!("the query parameter {name} is given more than once"),
                    })
                    .collect(),
            ));
        }
        serde_urlencoded::from_str::<T>(query)
            .map(QueryParams)
            .map_err(|e| Problem::from(InputError::field("", e.to_string())))
    }
}
