//! The HTTP service: routes, middleware, the solver pool and the OpenAPI
//! contract. `app` builds the router so that tests drive it in-process.

pub mod extract;
pub mod metrics;
pub mod openapi;
pub mod pool;
pub mod problem;
pub mod routes;
pub mod sweep;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderName, HeaderValue, Method, Request, header};
use axum::routing::{get, post};
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::compression::predicate::{NotForContentType, Predicate};
use tower_http::compression::{CompressionLayer, DefaultPredicate};
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::request_id::{
    MakeRequestId, PropagateRequestIdLayer, RequestId, SetRequestIdLayer,
};
use tower_http::trace::TraceLayer;
use utoipa::OpenApi;
use utoipa_swagger_ui::SwaggerUi;

use crate::wire::convert::AnalysisLimits;
use pool::SolverPool;
use problem::Problem;

/// Every setting of the service (flags and environment, see `serve`).
#[derive(Debug, Clone)]
pub struct Config {
    pub workers: usize,
    pub queue: usize,
    pub deadline_s: f64,
    pub max_body_bytes: usize,
    pub max_panels: usize,
    pub max_wind_rows: usize,
    /// Allowed CORS origins; empty: any origin (no credentials).
    pub cors_origins: Vec<String>,
    pub max_sweep_points: usize,
    pub sweep_deadline_s: f64,
}

impl Default for Config {
    fn default() -> Self {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        Config {
            workers: cores,
            queue: cores,
            deadline_s: 10.0,
            max_body_bytes: 1 << 20,
            max_panels: 4000,
            max_wind_rows: 1000,
            cors_origins: Vec::new(),
            max_sweep_points: 10_000,
            sweep_deadline_s: 600.0,
        }
    }
}

impl Config {
    pub fn analysis_limits(&self) -> AnalysisLimits {
        AnalysisLimits {
            geometry: sailtrim_physics::geometry::GeometryLimits {
                max_panels: self.max_panels,
            },
            max_wind_rows: self.max_wind_rows,
            ..AnalysisLimits::default()
        }
    }
}

/// Shared state of the handlers.
#[derive(Debug, Clone)]
pub struct AppState {
    pub config: Arc<Config>,
    pub pool: SolverPool,
    /// Set when shutdown begins: `/readyz` answers 503.
    pub draining: Arc<AtomicBool>,
}

impl AppState {
    pub fn new(config: Config) -> AppState {
        AppState {
            pool: SolverPool::new(config.workers, config.queue),
            config: Arc::new(config),
            draining: Arc::new(AtomicBool::new(false)),
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct UuidRequestId;

impl MakeRequestId for UuidRequestId {
    fn make_request_id<B>(&mut self, _: &Request<B>) -> Option<RequestId> {
        HeaderValue::from_str(&uuid::Uuid::new_v4().to_string())
            .ok()
            .map(RequestId::new)
    }
}

fn cors(config: &Config) -> CorsLayer {
    let origin = if config.cors_origins.is_empty() {
        AllowOrigin::any()
    } else {
        AllowOrigin::list(
            config
                .cors_origins
                .iter()
                .filter_map(|o| HeaderValue::from_str(o).ok()),
        )
    };
    CorsLayer::new()
        .allow_origin(origin)
        .allow_methods([Method::GET, Method::POST, Method::OPTIONS])
        .allow_headers([
            header::CONTENT_TYPE,
            header::ACCEPT,
            HeaderName::from_static("x-request-id"),
        ])
        .expose_headers([HeaderName::from_static("x-request-id"), header::RETRY_AFTER])
}

/// Answers 503 at once when every worker and queue slot is taken.
async fn admission(
    axum::extract::State(state): axum::extract::State<AppState>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> axum::response::Response {
    if state.pool.is_full() {
        ::metrics::counter!("solver_pool_rejections_total").increment(1);
        return axum::response::IntoResponse::into_response(Problem::overloaded(1));
    }
    next.run(req).await
}

/// The router with every route and layer.
pub fn app(state: AppState) -> Router {
    let _ = metrics::handle();
    let request_id = HeaderName::from_static("x-request-id");
    let body_limit = state.config.max_body_bytes;
    let cors = cors(&state.config);
    // Solves are refused before their body is read when the pool is full, so
    // that a flood of rejected requests costs as little CPU as possible.
    let solves = Router::new()
        .route("/v1/analyze", post(routes::analyze))
        .route("/v1/aero", post(routes::aero))
        .route("/v1/estimate", post(routes::estimate))
        .route("/v1/sweep", post(sweep::sweep))
        .route_layer(axum::middleware::from_fn_with_state(
            state.clone(),
            admission,
        ));
    let api = Router::new()
        .merge(solves)
        .route("/v1/atmosphere", get(routes::atmosphere_at))
        .route("/v1/examples/reference", get(routes::reference_example))
        .route("/healthz", get(routes::healthz))
        .route("/readyz", get(routes::readyz))
        .route("/metrics", get(routes::metrics_text))
        .with_state(state)
        .merge(SwaggerUi::new("/docs").url("/openapi.json", openapi::ApiDoc::openapi()))
        .fallback(|uri: axum::http::Uri| async move { Problem::not_found(uri.path()) })
        .method_not_allowed_fallback(|| async {
            Problem::of(
                crate::wire::diagnostics::ProblemType::MethodNotAllowed,
                "this route does not accept that method",
            )
        });
    api.layer(axum::middleware::from_fn(metrics::track))
        .layer(DefaultBodyLimit::max(body_limit))
        // Streamed sweeps are not compressed: gzip would hold lines back.
        .layer(
            CompressionLayer::new().gzip(true).compress_when(
                DefaultPredicate::new().and(NotForContentType::const_new(sweep::NDJSON)),
            ),
        )
        .layer(CatchPanicLayer::custom(|_: Box<dyn std::any::Any + Send>| {
            tracing::error!("a handler panicked");
            axum::response::IntoResponse::into_response(Problem::internal())
        }))
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(|req: &Request<axum::body::Body>| {
                    let id = req
                        .headers()
                        .get("x-request-id")
                        .and_then(|v| v.to_str().ok())
                        .unwrap_or("")
                        .to_string();
                    tracing::info_span!("request", method = %req.method(), path = %req.uri().path(), request_id = %id)
                })
                .on_response(
                    |res: &axum::http::Response<axum::body::Body>, latency: std::time::Duration, _span: &tracing::Span| {
                        tracing::info!(status = res.status().as_u16(), latency_ms = latency.as_secs_f64() * 1e3, "response");
                    },
                ),
        )
        .layer(PropagateRequestIdLayer::new(request_id.clone()))
        .layer(SetRequestIdLayer::new(request_id, UuidRequestId))
        .layer(cors)
}
