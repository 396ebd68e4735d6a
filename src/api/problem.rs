//! RFC 9457 problem details: the one error body of the API, and the one
//! place where every failure is mapped to a status.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde_json::{Map, Value};

use crate::wire::analysis::AnalysisError;
use crate::wire::{FieldError, InputError};

/// `application/problem+json` body.
#[derive(Debug, Clone, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Problem {
    /// A URI reference naming the kind of problem (relative to this service).
    #[serde(rename = "type")]
    pub kind: String,
    pub title: &'static str,
    pub status: u16,
    pub detail: String,
    /// For invalid requests: each offending field by JSON pointer.
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub errors: Vec<FieldError>,
    /// For a solve that found no equilibrium: the solver's diagnostics.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub diagnostics: Option<Box<Map<String, Value>>>,
    /// Seconds after which a retry may succeed (overload).
    #[serde(skip)]
    pub retry_after_s: Option<u64>,
}

impl Problem {
    pub fn new(
        status: StatusCode,
        kind: &str,
        title: &'static str,
        detail: impl Into<String>,
    ) -> Problem {
        Problem {
            kind: format!("/problems/{kind}"),
            title,
            status: status.as_u16(),
            detail: detail.into(),
            errors: Vec::new(),
            diagnostics: None,
            retry_after_s: None,
        }
    }

    pub fn malformed(detail: impl Into<String>) -> Problem {
        Problem::new(
            StatusCode::BAD_REQUEST,
            "malformed-json",
            "Malformed JSON",
            detail,
        )
    }

    pub fn invalid(errors: Vec<FieldError>) -> Problem {
        let detail = match errors.len() {
            1 => "1 field is invalid".to_string(),
            n => format!("{n} fields are invalid"),
        };
        Problem {
            errors,
            ..Problem::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "invalid-request",
                "Invalid request",
                detail,
            )
        }
    }

    pub fn overloaded(retry_after_s: u64) -> Problem {
        Problem {
            retry_after_s: Some(retry_after_s),
            ..Problem::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "overloaded",
                "Overloaded",
                "every solver worker and queue slot is taken; retry after the indicated delay",
            )
        }
    }

    pub fn deadline(seconds: f64) -> Problem {
        Problem::new(
            StatusCode::GATEWAY_TIMEOUT,
            "deadline-exceeded",
            "Deadline exceeded",
            format!(
                "the analysis did not finish within the service's deadline of {seconds} s and was stopped"
            ),
        )
    }

    pub fn internal() -> Problem {
        Problem::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            "Internal error",
            "the service failed; the cause is in its log under this request's id",
        )
    }

    pub fn not_found(path: &str) -> Problem {
        Problem::new(
            StatusCode::NOT_FOUND,
            "not-found",
            "Not found",
            format!("no route for {path}"),
        )
    }
}

impl From<InputError> for Problem {
    fn from(e: InputError) -> Problem {
        match e {
            InputError::Malformed(m) => Problem::malformed(m),
            InputError::Invalid(errors) => Problem::invalid(errors),
        }
    }
}

/// Maps an analysis failure; `deadline_s` is the service's deadline.
pub fn from_analysis(e: AnalysisError, deadline_s: f64) -> Problem {
    match e {
        AnalysisError::Input(i) => i.into(),
        AnalysisError::NoEquilibrium {
            message,
            diagnostics,
        } => Problem {
            diagnostics: Some(Box::new(diagnostics)),
            ..Problem::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "no-equilibrium",
                "No equilibrium",
                message,
            )
        },
        AnalysisError::Deadline => Problem::deadline(deadline_s),
    }
}

impl IntoResponse for Problem {
    fn into_response(self) -> Response {
        let status = StatusCode::from_u16(self.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        let retry = self.retry_after_s;
        let body = serde_json::to_vec(&self).unwrap_or_default();
        let mut response = (status, body).into_response();
        let headers = response.headers_mut();
        headers.insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if let Some(s) = retry {
            headers.insert(header::RETRY_AFTER, HeaderValue::from(s));
        }
        response
    }
}

impl Problem {
    /// A request body that did not arrive within the service's body-read
    /// timeout (issue 11: slow clients).
    pub fn body_timeout(seconds: f64) -> Problem {
        Problem::new(
            StatusCode::REQUEST_TIMEOUT,
            "body-timeout",
            "Request body timeout",
            format!("the request body did not arrive within the service's limit of {seconds} s"),
        )
    }
}
