//! The OpenAPI 3.1 contract, generated from the handlers and the wire types.
//! `openapi/openapi.json` is this document, committed; a test fails when they differ,
//! and another when it names a schema it does not define (`tests/api.rs`).
//! `clients/python` is generated from the committed document
//! (`scripts/gen-python-client.sh`); `.ci/contract` validates it, checks that
//! client fresh and runs it and a TypeScript one against the release server.
//!
//! The problem answers are declared here once ([`PROBLEMS`]): each handler's
//! `responses(...)` lists its success and one of the selections below, so a
//! status has the same text on every endpoint.

use std::collections::BTreeMap;

use utoipa::OpenApi;
use utoipa::openapi::schema::{ObjectBuilder, Type};
use utoipa::openapi::{ContentBuilder, HeaderBuilder, Ref, RefOr, Response, ResponseBuilder};

use super::problem::Problem;
use super::routes;
use crate::wire::FieldError;

/// Every problem status the service answers an API request with, and what the
/// contract says of it. Each is an `application/problem+json` [`Problem`].
pub const PROBLEMS: &[(u16, &str)] = &[
    (
        400,
        "Malformed JSON: the body does not parse, or a value has the wrong JSON type",
    ),
    (
        408,
        "The body did not arrive within the body-read timeout (`SAILTRIM_BODY_READ_TIMEOUT_S`); the connection is closed",
    ),
    (
        413,
        "The body is over the size limit (`SAILTRIM_MAX_BODY_BYTES`); the connection is closed",
    ),
    (415, "Not JSON: send `content-type: application/json`"),
    (
        422,
        "Invalid input: `errors` names each offending field by JSON pointer with what was expected. For a solve, also: no physical equilibrium, with the solver's `diagnostics` (reason, iterations, residuals); for a simulation, no dynamics for this design (`no-dynamics`: the reason and the input it concerns)",
    ),
    (
        500,
        "The service failed; the cause is in its log under the request's `x-request-id`",
    ),
    (
        503,
        "Overloaded (every solver worker and queue slot is taken), or shutting down. Retry after `Retry-After` seconds; the connection is closed",
    ),
    (
        504,
        "The work passed the per-request deadline (`SAILTRIM_DEADLINE_S`) and was stopped",
    ),
];

/// The responses of `statuses`, each from [`PROBLEMS`] (a status missing
/// there would be left out: a test checks that none is).
fn problems(statuses: &[u16]) -> BTreeMap<String, RefOr<Response>> {
    PROBLEMS
        .iter()
        .filter(|(status, _)| statuses.contains(status))
        .map(|&(status, description)| {
            let mut response = ResponseBuilder::new().description(description).content(
                "application/problem+json",
                ContentBuilder::new()
                    .schema(Some(Ref::from_schema_name("Problem")))
                    .build(),
            );
            if status == 503 {
                response = response.header(
                    "Retry-After",
                    HeaderBuilder::new()
                        .schema(Some(
                            ObjectBuilder::new()
                                .schema_type(Type::Integer)
                                .minimum(Some(0)),
                        ))
                        .description(Some("Seconds to wait before retrying."))
                        .build(),
                );
            }
            (status.to_string(), response.build().into())
        })
        .collect()
}

/// The problems of an endpoint that reads a JSON body and solves under the
/// request's deadline (`/v1/analyze`, `/v1/aero`, `/v1/estimate`, `/v1/simulate`).
pub struct SolveProblems;

impl utoipa::IntoResponses for SolveProblems {
    fn responses() -> BTreeMap<String, RefOr<Response>> {
        problems(&[400, 408, 413, 415, 422, 500, 503, 504])
    }
}

/// The problems of `/v1/sweep`: those of a solve but the 504, since a point
/// past its deadline is an entry of the answer, not a failed sweep.
pub struct SweepProblems;

impl utoipa::IntoResponses for SweepProblems {
    fn responses() -> BTreeMap<String, RefOr<Response>> {
        problems(&[400, 408, 413, 415, 422, 500, 503])
    }
}

/// The problems of an endpoint that reads only its query (`/v1/atmosphere`).
pub struct QueryProblems;

impl utoipa::IntoResponses for QueryProblems {
    fn responses() -> BTreeMap<String, RefOr<Response>> {
        problems(&[422])
    }
}

#[derive(OpenApi)]
#[openapi(
    info(
        title = "sailtrim",
        description = "Design analysis of aerodynamic sails that guide high-altitude balloons: vortex-lattice aerodynamics, the balloon–tether–sail equilibrium, guidance force, drift and stability. SI units; angles in degrees; every field name carries its unit.",
        license(name = "MIT OR Apache-2.0")
    ),
    paths(
        routes::analyze,
        routes::aero,
        routes::estimate,
        routes::simulate,
        super::sweep::sweep,
        routes::atmosphere_at,
        routes::reference_example,
        routes::healthz,
        routes::readyz,
        routes::metrics_text
    ),
    // SimulationFormat is a query parameter's schema, which utoipa does not
    // collect by itself: listed here, or the document refers to a schema it lacks.
    components(schemas(Problem, FieldError, routes::SimulationFormat)),
    tags(
        (name = "analysis", description = "Solves: each runs on the bounded solver pool"),
        (name = "reference", description = "Reference data"),
        (name = "operations", description = "Health, readiness and metrics")
    )
)]
pub struct ApiDoc;

/// The document as pretty JSON, as committed.
pub fn document_json() -> String {
    ApiDoc::openapi().to_pretty_json().unwrap_or_default() + "\n"
}

#[cfg(test)]
mod tests {
    use utoipa::IntoResponses;

    use super::*;

    use crate::wire::diagnostics::ProblemType;

    #[test]
    fn every_selection_names_only_statuses_of_the_table() {
        assert_eq!(SolveProblems::responses().len(), 8);
        assert_eq!(SweepProblems::responses().len(), 7);
        assert_eq!(QueryProblems::responses().len(), 1);
    }

    #[test]
    fn the_table_has_each_status_a_problem_type_answers_an_api_request_with() {
        // 404 and 405 answer a path or method the contract does not have.
        let mut statuses: Vec<u16> = ProblemType::ALL
            .iter()
            .map(|t| t.status())
            .filter(|s| ![404, 405].contains(s))
            .collect();
        statuses.sort_unstable();
        statuses.dedup();
        let table: Vec<u16> = PROBLEMS.iter().map(|(s, _)| *s).collect();
        assert_eq!(table, statuses);
    }
}
