//! Prometheus metrics: request counts and latencies by route and status, the
//! solver pool's queue depth, and solver iterations.
//!
//! Every label is bounded: a client chooses the method and the path, so the
//! route is the matched template (`unmatched` for any other path) and the
//! method one of the standard ones (`OTHER` for any other token). Refusals
//! (503) are counted here and summarised in the log at most once per period.

use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

use axum::extract::{MatchedPath, Request};
use axum::http::{Method, StatusCode};
use axum::middleware::Next;
use axum::response::Response;
use metrics_exporter_prometheus::{PrometheusBuilder, PrometheusHandle};

use crate::serve::RateLimited;

/// The process-wide recorder (installed once; every app in the process shares it).
pub fn handle() -> Option<&'static PrometheusHandle> {
    static HANDLE: OnceLock<Option<PrometheusHandle>> = OnceLock::new();
    HANDLE
        .get_or_init(|| {
            let recorder = PrometheusBuilder::new()
                .set_buckets(&[
                    0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0,
                ])
                .ok()?
                .build_recorder();
            let handle = recorder.handle();
            metrics::set_global_recorder(recorder).ok()?;
            Some(handle)
        })
        .as_ref()
}

/// The method as a label: the standard methods by name, anything else `OTHER`.
pub fn method_label(method: &Method) -> &'static str {
    match *method {
        Method::GET => "GET",
        Method::POST => "POST",
        Method::HEAD => "HEAD",
        Method::OPTIONS => "OPTIONS",
        Method::PUT => "PUT",
        Method::DELETE => "DELETE",
        Method::PATCH => "PATCH",
        Method::TRACE => "TRACE",
        Method::CONNECT => "CONNECT",
        _ => "OTHER",
    }
}

/// The route label of a path that matched no route.
pub const UNMATCHED: &str = "unmatched";

/// How often the log may say how many requests were refused.
const REFUSAL_SUMMARY_PERIOD: Duration = Duration::from_secs(10);

/// Records each request's count and latency by route template, method and status.
pub async fn track(req: Request, next: Next) -> Response {
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map(|p| p.as_str().to_string())
        .unwrap_or_else(|| UNMATCHED.into());
    let method = method_label(req.method());
    let start = Instant::now();
    let response = next.run(req).await;
    let status = response.status();
    if status == StatusCode::SERVICE_UNAVAILABLE {
        note_refusal();
    }
    let labels = [
        ("route", route),
        ("method", method.to_string()),
        ("status", status.as_u16().to_string()),
    ];
    metrics::counter!("http_requests_total", &labels).increment(1);
    metrics::histogram!("http_request_duration_seconds", &labels)
        .record(start.elapsed().as_secs_f64());
    response
}

/// Counts a 503 and, at most once per period, logs how many there were.
fn note_refusal() {
    static REFUSALS: OnceLock<Mutex<RateLimited>> = OnceLock::new();
    let summary = REFUSALS
        .get_or_init(|| Mutex::new(RateLimited::new(REFUSAL_SUMMARY_PERIOD)))
        .lock()
        .ok()
        .and_then(|mut r| r.note());
    if let Some(refused) = summary {
        tracing::warn!(
            refused,
            period_s = REFUSAL_SUMMARY_PERIOD.as_secs(),
            "answering 503: overloaded or draining (count since the last such line)"
        );
    }
}
