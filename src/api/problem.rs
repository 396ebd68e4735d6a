//! RFC 9457 problem details: the one error body of the API, and the one
//! place where every failure is mapped to a status. The kinds, titles and
//! statuses come from the wire's one table ([`ProblemType`]), which sweep
//! entries use too.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::wire::diagnostics::DynamicsDiagnostics;
use crate::wire::diagnostics::{Diagnostics, Failure, INTERNAL_DETAIL, ProblemType};
use crate::wire::{FieldError, InputError};

/// `application/problem+json` body.
#[derive(Debug, Clone, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Problem {
    /// A URI reference naming the kind of problem, relative to the service (`/problems/…`).
    #[serde(rename = "type")]
    pub kind: String,
    /// The kind of problem, in words.
    pub title: String,
    /// The HTTP status of this answer.
    pub status: u16,
    /// What happened, for a person.
    pub detail: String,
    /// For invalid requests: each offending field by JSON pointer, with what was expected.
    #[serde(skip_serializing_if = "Vec::is_empty", default)]
    pub errors: Vec<FieldError>,
    /// For a candidate without equilibrium: the solver's diagnostics.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diagnostics: Option<Box<Diagnostics>>,
    /// For a design without dynamics: why, and the input it concerns.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub no_dynamics: Option<Box<DynamicsDiagnostics>>,
    /// Seconds after which a retry may succeed (overload; u16 keeps the
    /// problem under clippy's large-error bound).
    #[serde(skip)]
    pub retry_after_s: Option<u16>,
}

impl Problem {
    /// A problem of kind `kind`.
    pub fn of(kind: ProblemType, detail: impl Into<String>) -> Problem {
        Failure::new(kind, detail).into()
    }

    pub fn malformed(detail: impl Into<String>) -> Problem {
        Problem::of(ProblemType::MalformedJson, detail)
    }

    pub fn invalid(errors: Vec<FieldError>) -> Problem {
        Failure::from(InputError::Invalid(errors)).into()
    }

    pub fn overloaded(retry_after_s: u32) -> Problem {
        Problem {
            retry_after_s: Some(u16::try_from(retry_after_s).unwrap_or(u16::MAX)),
            ..Problem::of(
                ProblemType::Overloaded,
                "every solver worker and queue slot is taken; retry after the indicated delay",
            )
        }
    }

    pub fn deadline(seconds: f64) -> Problem {
        Failure::deadline(Some(seconds)).into()
    }

    pub fn internal() -> Problem {
        Problem::of(ProblemType::Internal, INTERNAL_DETAIL)
    }

    pub fn not_found(path: &str) -> Problem {
        Problem::of(ProblemType::NotFound, format!("no route for {path}"))
    }

    pub fn status_code(&self) -> StatusCode {
        StatusCode::from_u16(self.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR)
    }
}

impl From<Failure> for Problem {
    /// A defect's cause stays in the log: a 500 says only that the service
    /// failed.
    fn from(f: Failure) -> Problem {
        let kind = f.problem_type();
        let status = kind.status();
        let detail = if kind == ProblemType::Internal {
            if f.detail != INTERNAL_DETAIL {
                tracing::error!(cause = %f.detail, "internal failure answered as a 500");
            }
            INTERNAL_DETAIL.to_string()
        } else {
            f.detail
        };
        Problem {
            kind: f.kind,
            title: f.title,
            status,
            detail,
            errors: f.errors,
            diagnostics: f.diagnostics,
            no_dynamics: f.no_dynamics,
            retry_after_s: None,
        }
    }
}

impl From<InputError> for Problem {
    fn from(e: InputError) -> Problem {
        Failure::from(e).into()
    }
}

impl IntoResponse for Problem {
    fn into_response(self) -> Response {
        let status = self.status_code();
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
        Problem::of(
            ProblemType::BodyTimeout,
            format!("the request body did not arrive within the service's limit of {seconds} s"),
        )
    }
}
