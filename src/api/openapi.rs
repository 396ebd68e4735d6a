//! The OpenAPI 3.1 contract, generated from the handlers and the wire types.
//! `openapi/openapi.json` is this document, committed; a test fails when they differ.

use utoipa::OpenApi;

use super::problem::Problem;
use super::routes;
use crate::wire::FieldError;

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
    components(schemas(Problem, FieldError)),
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
