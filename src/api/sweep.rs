//! `POST /v1/sweep`: a parametric sweep on the solver pool. The sweep is
//! admitted as up to one unit per worker; each unit runs one point and
//! queues itself again, so single analyses keep being served between the
//! points. With `Accept: application/x-ndjson` each result is one line,
//! sent as it finishes; otherwise the answer is one document in input order.
//! A client that goes away cancels the points not yet started.

use std::convert::Infallible;
use std::sync::Arc;
use std::time::{Duration, Instant};

use axum::Json;
use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use tokio::sync::mpsc;

use super::AppState;
use super::extract::JsonBody;
use super::problem::Problem;
use crate::sweep::{Slot, SweepJob, SweepSettings};
use crate::wire::sweep::{SweepRequest, SweepResponse, SweepResult};

pub const NDJSON: &str = "application/x-ndjson";

/// What a finished point sends to the handler.
enum Message {
    Line(Bytes),
    Result(Box<SweepResult>),
}

/// A parametric sweep of a base request.
#[utoipa::path(
    post, path = "/v1/sweep", tag = "analysis",
    request_body(content = SweepRequest, description = "A base request and the points to vary it at", example = json!(crate::reference::sweep_request())),
    responses(
        (status = 200, description = "Every point, in input order (or one JSON line per point as it finishes, with `Accept: application/x-ndjson`); a failed point is an entry with `error`", body = SweepResponse,
            content(
                (SweepResponse = "application/json"),
                (SweepResult = "application/x-ndjson"),
            )),
        (status = 400, description = "Malformed JSON", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid sweep: the base, a pointer, or too many points", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Overloaded: retry after `Retry-After` seconds", body = Problem, content_type = "application/problem+json"),
    )
)]
pub async fn sweep(
    State(state): State<AppState>,
    headers: HeaderMap,
    JsonBody(request): JsonBody<SweepRequest>,
) -> Result<Response, Problem> {
    let streamed = headers
        .get_all(header::ACCEPT)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .any(accepts_ndjson);
    let plan = request
        .plan(state.config.max_sweep_points)
        .map_err(Problem::from)?;
    let n = plan.points.len();
    let started = Instant::now();
    let settings = SweepSettings {
        limits: state.config.analysis_limits(),
        point_deadline_s: state.config.deadline_s,
        deadline: Some(started + Duration::from_secs_f64(state.config.sweep_deadline_s)),
        stop: Some(Arc::clone(&state.draining)),
    };
    let (tx, mut rx) = mpsc::unbounded_channel::<Message>();
    // Lines are serialised on the worker, keeping the runtime free.
    let sink: crate::sweep::Sink = if streamed {
        Box::new(move |r| {
            let mut line = serde_json::to_vec(&r).unwrap_or_default();
            line.push(b'\n');
            tx.send(Message::Line(Bytes::from(line))).is_ok()
        })
    } else {
        Box::new(move |r| tx.send(Message::Result(Box::new(r))).is_ok())
    };
    let workers = state.pool.workers();
    let job = Arc::new(SweepJob::new(plan, settings, workers, sink));
    let units = workers.min(job.segments()).max(1);
    let step_job = Arc::clone(&job);
    let admitted = state.pool.run_batch(
        units,
        Slot::default,
        Arc::new(move |slot: &mut Slot| step_job.step(slot)),
    );
    // The job lives on in the units; the handler keeps only the receiver.
    drop(job);
    if admitted.is_err() {
        ::metrics::counter!("solver_pool_rejections_total").increment(1);
        return Err(Problem::overloaded(1));
    }
    ::metrics::counter!("sweep_points_total").increment(n as u64);
    if streamed {
        let stream = futures_util::stream::unfold(rx, |mut rx| async move {
            loop {
                match rx.recv().await? {
                    Message::Line(b) => return Some((Ok::<Bytes, Infallible>(b), rx)),
                    Message::Result(_) => continue,
                }
            }
        });
        let mut response = Body::from_stream(stream).into_response();
        response
            .headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(NDJSON));
        return Ok(response);
    }
    let mut results = Vec::with_capacity(n);
    while let Some(m) = rx.recv().await {
        if let Message::Result(r) = m {
            results.push(*r);
        }
    }
    results.sort_by_key(|r| r.index);
    let failed = results.iter().filter(|r| r.error.is_some()).count();
    Ok(Json(SweepResponse {
        points: n,
        succeeded: results.len() - failed,
        failed,
        elapsed_s: started.elapsed().as_secs_f64(),
        results,
    })
    .into_response())
}

/// Whether one media range of `Accept` asks for NDJSON (and not with `q=0`).
fn accepts_ndjson(range: &str) -> bool {
    let mut parts = range.split(';').map(|p| p.trim().to_ascii_lowercase());
    let is_ndjson = parts.next().is_some_and(|t| t == NDJSON);
    let refused = parts.any(|p| {
        p.strip_prefix("q=")
            .and_then(|q| q.trim().parse::<f64>().ok())
            .is_some_and(|q| q <= 0.0)
    });
    is_ndjson && !refused
}

#[cfg(test)]
mod tests {
    use super::accepts_ndjson;

    #[test]
    fn ndjson_is_streamed_only_when_accepted() {
        assert!(accepts_ndjson("application/x-ndjson"));
        assert!(accepts_ndjson(" Application/X-NDJSON ; q=0.5"));
        assert!(!accepts_ndjson("application/x-ndjson;q=0"));
        assert!(!accepts_ndjson("application/json"));
        assert!(!accepts_ndjson("application/x-ndjsonx"));
    }
}
