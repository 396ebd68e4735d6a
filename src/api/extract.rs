//! The JSON body extractor: content type, size and syntax problems become
//! problem+json answers (415, 413, 400), and invalid content a 422 that names
//! each field by JSON pointer.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{StatusCode, header};
use serde::de::DeserializeOwned;

use super::problem::Problem;
use crate::wire::diagnostics::ProblemType;
use crate::wire::from_json;

/// A request body parsed as `T`.
pub struct JsonBody<T>(pub T);

impl<S, T> FromRequest<S> for JsonBody<T>
where
    T: DeserializeOwned,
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
        let bytes = Bytes::from_request(req, state).await.map_err(|rejection| {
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
        from_json::<T>(text).map(JsonBody).map_err(Problem::from)
    }
}
