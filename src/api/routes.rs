//! The handlers. Each hands its work to the solver pool through [`solve`]
//! and never calls a solver on the async runtime.

use std::time::{Duration, Instant};

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

use super::AppState;
use super::extract::{JsonBody, QueryParams};
use super::pool::PoolError;
use super::problem::Problem;
use crate::reference;
use crate::run::{self, Deadline};
use crate::wire::InputError;
use crate::wire::atmosphere::AtmosphereResponse;
use crate::wire::dynamics::{SimulateRequest, SimulateResponse, SimulationLimits};
use crate::wire::estimate::EstimateResponse;
use crate::wire::request::AnalysisRequest;
use crate::wire::response::AnalysisResponse;
use crate::wire::vlm::{VlmRequest, VlmResponse};

/// Runs `f` on the pool with the request's deadline; maps pool failures.
async fn solve<T, F>(state: &AppState, f: F) -> Result<T, Problem>
where
    T: Send + 'static,
    F: FnOnce(Deadline) -> Result<T, Problem> + Send + 'static,
{
    let seconds = state.config.deadline_s;
    let deadline = Deadline {
        at: Instant::now() + Duration::from_secs_f64(seconds),
        seconds,
        // The pool already runs one request per core.
        threads: 1,
    };
    let result = state
        .pool
        .run(move || {
            // A job that waited in the queue past its deadline is not started.
            if Instant::now() >= deadline.at {
                return Err(Problem::deadline(seconds));
            }
            f(deadline)
        })
        .await;
    metrics::gauge!("solver_pool_queue_depth").set(state.pool.queue_depth() as f64);
    match result {
        Ok(r) => r,
        Err(PoolError::Overloaded) => {
            metrics::counter!("solver_pool_rejections_total").increment(1);
            Err(Problem::overloaded(1))
        }
        Err(e) => {
            tracing::error!(error = %e, "solver job failed");
            Err(Problem::internal())
        }
    }
}

/// Full equilibrium analysis of one candidate.
#[utoipa::path(
    post, path = "/v1/analyze", tag = "analysis",
    request_body(content = AnalysisRequest, description = "A design candidate", example = json!(crate::reference::analysis_request())),
    responses(
        (status = 200, description = "The equilibrium", body = AnalysisResponse),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request, or no equilibrium (with diagnostics)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded: retry after `Retry-After` seconds", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "The solve passed the service's deadline", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn analyze(
    State(state): State<AppState>,
    JsonBody(request): JsonBody<AnalysisRequest>,
) -> Result<Json<AnalysisResponse>, Problem> {
    let limits = state.config.analysis_limits();
    let response = solve(&state, move |deadline| {
        let (mut r, _) = run::analysis(&request, &limits, Some(deadline))?;
        crate::wire::sounding::annotate(&request, &mut r)?;
        metrics::histogram!("solver_iterations").record(r.solver.iterations as f64);
        Ok(r)
    })
    .await?;
    Ok(Json(response))
}

/// The output format of `/v1/simulate`.
#[derive(Debug, Clone, Copy, Default, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SimulationFormat {
    /// The states over time as JSON (`SimulateResponse`).
    #[default]
    Json,
    /// One row per sample: `time_s`, each state, then the outputs.
    Csv,
    /// A plot of the angles over time.
    Svg,
}

/// Query of the simulate endpoint.
#[derive(Debug, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
pub struct SimulateQuery {
    /// `json` (default), `csv` or `svg`.
    #[serde(default)]
    format: SimulationFormat,
}

/// Nonlinear simulation about the trim: a perturbation (along a mode, or of named states) or a gust, states over time.
#[utoipa::path(
    post, path = "/v1/simulate", tag = "analysis",
    params(SimulateQuery),
    request_body(content = SimulateRequest, description = "A design candidate and the motion to simulate", example = json!(crate::reference::simulate_request())),
    responses(
        (status = 200, description = "States over time (JSON; CSV or SVG with `format`)", body = SimulateResponse),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request, or no equilibrium (with diagnostics)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "The solve or the integration passed the service's deadline", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn simulate(
    State(state): State<AppState>,
    QueryParams(query): QueryParams<SimulateQuery>,
    JsonBody(request): JsonBody<SimulateRequest>,
) -> Result<Response, Problem> {
    let limits = state.config.analysis_limits();
    let format = query.format;
    let response = solve(&state, move |deadline| {
        let r = run::simulate(
            &request,
            &limits,
            &SimulationLimits::default(),
            Some(deadline),
        )?;
        Ok(match format {
            SimulationFormat::Json => Json(r).into_response(),
            SimulationFormat::Csv => {
                let text = r.to_csv().map_err(|_| Problem::internal())?;
                ([(axum::http::header::CONTENT_TYPE, "text/csv")], text).into_response()
            }
            SimulationFormat::Svg => {
                let svg = run::simulation_svg(&r)?;
                ([(axum::http::header::CONTENT_TYPE, "image/svg+xml")], svg).into_response()
            }
        })
    })
    .await?;
    Ok(response)
}

/// The vortex-lattice method alone at one condition.
#[utoipa::path(
    post, path = "/v1/aero", tag = "analysis",
    request_body(content = VlmRequest, description = "A geometry and a flow condition", example = json!(crate::reference::vlm_request())),
    responses(
        (status = 200, description = "Coefficients, derivatives and span loading", body = VlmResponse),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "Deadline exceeded", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn aero(
    State(state): State<AppState>,
    JsonBody(request): JsonBody<VlmRequest>,
) -> Result<Json<VlmResponse>, Problem> {
    let limits = state.config.analysis_limits().geometry;
    let response = solve(&state, move |deadline| {
        Ok(run::aero(&request, &limits, Some(deadline))?)
    })
    .await?;
    Ok(Json(response))
}

/// The chapter-3 closed forms (no vortex lattice).
#[utoipa::path(
    post, path = "/v1/estimate", tag = "analysis",
    request_body(content = AnalysisRequest, description = "A design candidate", example = json!(crate::reference::analysis_request())),
    responses(
        (status = 200, description = "Closed-form estimate", body = EstimateResponse),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid request, or no equilibrium (with diagnostics)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded", body = Problem, content_type = "application/problem+json"),
        (status = 504, description = "Deadline exceeded", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn estimate(
    State(state): State<AppState>,
    JsonBody(request): JsonBody<AnalysisRequest>,
) -> Result<Json<EstimateResponse>, Problem> {
    let limits = state.config.analysis_limits();
    let response = solve(&state, move |deadline| {
        Ok(run::estimate(&request, &limits, Some(deadline))?)
    })
    .await?;
    Ok(Json(response))
}

/// Query of the atmosphere endpoint.
#[derive(Debug, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
pub struct AtmosphereQuery {
    /// Geometric altitude above mean sea level, 0–86 000 m.
    altitude_m: Option<String>,
}

/// US Standard Atmosphere 1976 at one altitude.
#[utoipa::path(
    get, path = "/v1/atmosphere", tag = "reference",
    params(AtmosphereQuery),
    responses(
        (status = 200, description = "Properties at the altitude", body = AtmosphereResponse),
        (status = 422, description = "Missing or invalid altitude", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn atmosphere_at(
    QueryParams(q): QueryParams<AtmosphereQuery>,
) -> Result<Json<AtmosphereResponse>, Problem> {
    let raw = q.altitude_m.ok_or_else(|| {
        Problem::from(InputError::field(
            "/altitude_m",
            "the query parameter altitude_m (m, 0–86 000) is required",
        ))
    })?;
    let value: f64 = raw.trim().parse().map_err(|_| {
        Problem::from(InputError::field(
            "/altitude_m",
            format!("expected a number of metres, got \"{raw}\""),
        ))
    })?;
    run::atmosphere(value, "/altitude_m")
        .map(Json)
        .map_err(Problem::from)
}

/// The built-in reference request, ready to POST to `/v1/analyze`.
#[utoipa::path(
    get, path = "/v1/examples/reference", tag = "reference",
    responses((status = 200, description = "The reference design", body = AnalysisRequest))
)]
pub async fn reference_example() -> Json<AnalysisRequest> {
    Json(reference::analysis_request())
}

/// Health status.
#[derive(Debug, Serialize, utoipa::ToSchema)]
pub struct Health {
    /// `ok` (alive), `ready`, `draining` (shutting down) or `saturated` (pool full).
    pub status: String,
}

/// Alive.
#[utoipa::path(get, path = "/healthz", tag = "operations", responses((status = 200, description = "The process is alive", body = Health)))]
pub async fn healthz() -> Json<Health> {
    Json(Health {
        status: "ok".into(),
    })
}

/// Ready to take work: not shutting down and the pool not full.
#[utoipa::path(
    get, path = "/readyz", tag = "operations",
    responses(
        (status = 200, description = "Ready", body = Health),
        (status = 503, description = "Draining or saturated", body = Health),
    )
)]
pub async fn readyz(State(state): State<AppState>) -> Response {
    let draining = state.draining.load(std::sync::atomic::Ordering::SeqCst);
    if draining || state.pool.is_full() {
        let status = if draining { "draining" } else { "saturated" };
        (
            StatusCode::SERVICE_UNAVAILABLE,
            Json(Health {
                status: status.into(),
            }),
        )
            .into_response()
    } else {
        Json(Health {
            status: "ready".into(),
        })
        .into_response()
    }
}

/// Prometheus metrics.
#[utoipa::path(get, path = "/metrics", tag = "operations", responses((status = 200, description = "Prometheus text format", body = String, content_type = "text/plain")))]
pub async fn metrics_text(State(state): State<AppState>) -> Response {
    metrics::gauge!("solver_pool_queue_depth").set(state.pool.queue_depth() as f64);
    metrics::gauge!("solver_pool_in_flight").set(state.pool.in_flight() as f64);
    let body = super::metrics::handle()
        .map(|h| h.render())
        .unwrap_or_default();
    (
        [(
            axum::http::header::CONTENT_TYPE,
            "text/plain; version=0.0.4",
        )],
        body,
    )
        .into_response()
}
