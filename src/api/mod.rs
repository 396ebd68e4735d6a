//! The HTTP service: routes, middleware, the solver pool and the OpenAPI
//! contract. `app` builds the router so that tests drive it in-process;
//! `metrics_app` is the router of a separate metrics listener.

pub mod explorer;
pub mod extract;
pub mod metrics;
pub mod openapi;
pub mod pool;
pub mod problem;
pub mod routes;
pub mod sweep;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderName, HeaderValue, Method, Request, StatusCode, header};
use axum::routing::{get, post};
use axum::{Extension, Router};
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::classify::ServerErrorsFailureClass;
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
use extract::BodyReadTimeout;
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
    /// Which browser origins may read the answers.
    pub cors_origins: CorsOrigins,
    pub max_sweep_points: usize,
    pub sweep_deadline_s: f64,
    /// Most open client connections (the serve loop's cap).
    pub max_connections: usize,
    /// Most open connections from one client address (0: no per-address
    /// share), so that one client cannot take the whole cap.
    pub max_connections_per_peer: usize,
    /// Longest wait for a request's header, s; also the idle keep-alive time.
    pub header_read_timeout_s: f64,
    /// Longest a whole request body may take to arrive, s (then 408).
    pub body_read_timeout_s: f64,
    /// Longest a response may make no progress (the client does not read), s.
    pub write_timeout_s: f64,
    /// Longest the shutdown waits for requests in flight, s.
    pub drain_timeout_s: f64,
    /// Whether `/metrics` is served with the API (false when it has its own
    /// listener, or is off).
    pub metrics_on_main: bool,
}

/// The CORS policy.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CorsOrigins {
    /// `Access-Control-Allow-Origin: *` (without credentials).
    Any,
    /// Only these origins; none at all when empty.
    Only(Vec<String>),
}

impl CorsOrigins {
    /// From the setting: `*` (or empty) is any origin, `none` no cross-origin
    /// access, otherwise a comma-separated allow-list.
    pub fn parse(setting: &str) -> CorsOrigins {
        let entries: Vec<&str> = setting
            .split(',')
            .map(str::trim)
            .filter(|o| !o.is_empty())
            .collect();
        if entries.is_empty() || entries.contains(&"*") {
            CorsOrigins::Any
        } else if entries.iter().all(|o| o.eq_ignore_ascii_case("none")) {
            CorsOrigins::Only(Vec::new())
        } else {
            CorsOrigins::Only(entries.into_iter().map(String::from).collect())
        }
    }
}

impl Default for Config {
    /// The defaults of `sailtrim serve`'s command-line definition
    /// ([`crate::serve::ServeArgs`]), the environment ignored.
    fn default() -> Self {
        match crate::serve::ServeArgs::defaults().config() {
            Ok(config) => config,
            Err(e) => panic!("the command-line defaults are not a valid configuration: {e}"),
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
    let origin = match &config.cors_origins {
        CorsOrigins::Any => AllowOrigin::any(),
        CorsOrigins::Only(list) => {
            AllowOrigin::list(list.iter().filter_map(|o| HeaderValue::from_str(o).ok()))
        }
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

/// The longest `x-request-id` we accept from a client.
pub const MAX_REQUEST_ID_BYTES: usize = 128;

/// Drops a client's `x-request-id` that is too long or has characters
/// outside `[A-Za-z0-9._:-]`, so that one is generated instead: an id is
/// echoed and written on every log line, and must not carry a payload.
async fn sanitize_request_id(mut req: axum::extract::Request) -> axum::extract::Request {
    let acceptable = |v: &HeaderValue| {
        let b = v.as_bytes();
        !b.is_empty()
            && b.len() <= MAX_REQUEST_ID_BYTES
            && b.iter()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, b'-' | b'_' | b'.' | b':'))
    };
    let headers = req.headers_mut();
    let values: Vec<&HeaderValue> = headers.get_all("x-request-id").iter().collect();
    if values.len() != 1 || !acceptable(values[0]) {
        headers.remove("x-request-id");
    }
    req
}

/// A response that refuses a request before its body was read (413, 503,
/// 408) ends the connection: `Connection: close` tells a keep-alive client
/// so, and the serve loop lingers to read what the client still sends, so
/// that it reads this answer (and its `Retry-After`) rather than a reset.
async fn close_after_refusal(mut res: axum::response::Response) -> axum::response::Response {
    if matches!(
        res.status(),
        StatusCode::PAYLOAD_TOO_LARGE
            | StatusCode::SERVICE_UNAVAILABLE
            | StatusCode::REQUEST_TIMEOUT
    ) {
        res.headers_mut()
            .insert(header::CONNECTION, HeaderValue::from_static("close"));
    }
    res
}

/// A body whose declared `Content-Length` is over the limit is refused
/// before a byte of it is read: at once, not after the body-read timeout,
/// and before hyper answers `Expect: 100-continue` (it does so only once the
/// body is polled). Chunked bodies are measured as they are read.
async fn refuse_declared_oversize(
    limit: usize,
    req: Request<axum::body::Body>,
    next: axum::middleware::Next,
) -> axum::response::Response {
    let declared = req
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    match declared {
        Some(n) if n > limit as u64 => axum::response::IntoResponse::into_response(Problem::of(
            crate::wire::diagnostics::ProblemType::BodyTooLarge,
            format!("the declared body of {n} bytes exceeds the service's limit of {limit} bytes"),
        )),
        _ => next.run(req).await,
    }
}

/// The router of a separate metrics listener: `/metrics` only.
pub fn metrics_app(state: AppState) -> Router {
    let _ = metrics::handle();
    Router::new()
        .route("/metrics", get(routes::metrics_text))
        .with_state(state)
        .fallback(|uri: axum::http::Uri| async move { Problem::not_found(uri.path()) })
}

/// The router with every route and layer.
pub fn app(state: AppState) -> Router {
    let _ = metrics::handle();
    let request_id = HeaderName::from_static("x-request-id");
    let body_limit = state.config.max_body_bytes;
    let body_timeout = BodyReadTimeout(Duration::from_secs_f64(
        state.config.body_read_timeout_s.max(0.0),
    ));
    let metrics_on_main = state.config.metrics_on_main;
    let cors = cors(&state.config);
    // Solves are refused before their body is read when the pool is full, so
    // that a flood of rejected requests costs as little CPU as possible.
    let solves = Router::new()
        .route("/v1/analyze", post(routes::analyze))
        .route("/v1/aero", post(routes::aero))
        .route("/v1/estimate", post(routes::estimate))
        .route("/v1/simulate", post(routes::simulate))
        .route("/v1/sweep", post(sweep::sweep))
        .route_layer(axum::middleware::from_fn_with_state(
            state.clone(),
            admission,
        ));
    let mut api = Router::new()
        .merge(solves)
        .route("/v1/atmosphere", get(routes::atmosphere_at))
        .route("/v1/examples/reference", get(routes::reference_example))
        .route("/healthz", get(routes::healthz))
        .route("/readyz", get(routes::readyz));
    if metrics_on_main {
        api = api.route("/metrics", get(routes::metrics_text));
    }
    let api = api
        .with_state(state)
        .merge(SwaggerUi::new("/docs").url("/openapi.json", openapi::ApiDoc::openapi()))
        .merge(explorer::routes())
        .fallback(|uri: axum::http::Uri| async move { Problem::not_found(uri.path()) })
        .method_not_allowed_fallback(|| async {
            Problem::of(
                crate::wire::diagnostics::ProblemType::MethodNotAllowed,
                "this route does not accept that method",
            )
        });
    api.layer(axum::middleware::from_fn(move |req, next| {
        refuse_declared_oversize(body_limit, req, next)
    }))
    .layer(axum::middleware::from_fn(metrics::track))
        .layer(DefaultBodyLimit::max(body_limit))
        .layer(Extension(body_timeout))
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
                        // Refusals under overload are counted in the metrics and
                        // summarised in the log at most every 10 s, not one line each.
                        if res.status() == StatusCode::SERVICE_UNAVAILABLE {
                            tracing::debug!(status = 503, latency_ms = latency.as_secs_f64() * 1e3, "response");
                        } else {
                            tracing::info!(status = res.status().as_u16(), latency_ms = latency.as_secs_f64() * 1e3, "response");
                        }
                    },
                )
                // A 503 or 504 is the service working as designed; only a
                // failure (a panic's 500, a broken body) is an error.
                .on_failure(
                    |class: ServerErrorsFailureClass, latency: std::time::Duration, _span: &tracing::Span| {
                        let expected = matches!(
                            class,
                            ServerErrorsFailureClass::StatusCode(s)
                                if s == StatusCode::SERVICE_UNAVAILABLE || s == StatusCode::GATEWAY_TIMEOUT
                        );
                        if !expected {
                            tracing::error!(classification = %class, latency_ms = latency.as_secs_f64() * 1e3, "response failed");
                        }
                    },
                ),
        )
        .layer(PropagateRequestIdLayer::new(request_id.clone()))
        .layer(SetRequestIdLayer::new(request_id, UuidRequestId))
        .layer(axum::middleware::map_request(sanitize_request_id))
        .layer(cors)
        .layer(axum::middleware::map_response(close_after_refusal))
}
