//! `POST /v1/sweep`: a parametric sweep on the solver pool. The sweep is
//! admitted as up to one unit per worker; each unit runs one point and
//! queues itself again, so single analyses keep being served between the
//! points. With `Accept: application/x-ndjson` each result is one line,
//! sent as it finishes; otherwise the answer is one document in input order.
//! A client that goes away cancels the points not yet started.
//!
//! Memory is bounded whatever the client does: results pass through a
//! channel of [`CHANNEL_RESULTS`] entries. A unit whose result finds the
//! channel full keeps it aside (one per unit at most) and parks off the
//! workers until the client has read enough to make room; a client that
//! reads nothing for the write timeout is dropped and its points cancelled.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use axum::Json;
use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use tokio::sync::mpsc;

use super::AppState;
use super::extract::JsonBody;
use super::pool::Step;
use super::problem::Problem;
use crate::sweep::{Slot, SweepJob, SweepSettings};
use crate::wire::sweep::{SweepRequest, SweepResponse, SweepResult};
use sailtrim_physics::Budget;

pub const NDJSON: &str = "application/x-ndjson";

/// What a finished point sends to the handler.
enum Message {
    Line(Bytes),
    Result(Box<SweepResult>),
}

/// Results that may wait for the client in the channel (a streamed line of
/// a full analysis is a few KB).
pub const CHANNEL_RESULTS: usize = 32;

/// The way from the units to the handler: the bounded channel, the results
/// set aside while it was full, and whether the sweep was given up.
struct Delivery {
    tx: mpsc::Sender<Message>,
    overflow: Mutex<VecDeque<Message>>,
    abandoned: AtomicBool,
    /// Set when the client read nothing for the write timeout (apart, so
    /// that the response stream can see it without keeping the sender).
    stalled: Arc<AtomicBool>,
}

impl Delivery {
    /// Offers one result; `false` once nobody listens.
    fn offer(&self, m: Message) -> bool {
        match self.tx.try_send(m) {
            Ok(()) => true,
            Err(mpsc::error::TrySendError::Full(m)) => {
                if let Ok(mut o) = self.overflow.lock() {
                    o.push_back(m);
                }
                true
            }
            Err(mpsc::error::TrySendError::Closed(_)) => false,
        }
    }

    /// Moves what was set aside into the channel; `true` when nothing is left.
    fn flush(&self) -> bool {
        let Ok(mut o) = self.overflow.lock() else {
            return true;
        };
        while let Some(m) = o.pop_front() {
            match self.tx.try_send(m) {
                Ok(()) => {}
                Err(mpsc::error::TrySendError::Full(m)) => {
                    o.push_front(m);
                    return false;
                }
                Err(mpsc::error::TrySendError::Closed(_)) => {
                    o.clear();
                    return true;
                }
            }
        }
        true
    }

    fn is_empty(&self) -> bool {
        self.overflow.lock().map_or(true, |o| o.is_empty())
    }

    /// Waits, off the workers, until the channel has room for what was set
    /// aside; `false` if the client went away or read nothing for `stall`.
    async fn room(self: Arc<Self>, stall: Duration) -> bool {
        let give_up = tokio::time::Instant::now() + stall;
        loop {
            if self.abandoned.load(Ordering::SeqCst) {
                return false;
            }
            let permit = match tokio::time::timeout_at(give_up, self.tx.reserve()).await {
                Ok(Ok(permit)) => permit,
                Ok(Err(_)) => {
                    self.abandoned.store(true, Ordering::SeqCst);
                    return false;
                }
                Err(_) => {
                    if !self.stalled.swap(true, Ordering::SeqCst) {
                        ::metrics::counter!("sweep_clients_stalled_total").increment(1);
                        tracing::warn!(
                            stall_s = stall.as_secs_f64(),
                            "a streamed sweep's client read nothing: dropped, its points cancelled"
                        );
                    }
                    self.abandoned.store(true, Ordering::SeqCst);
                    return false;
                }
            };
            let next = self.overflow.lock().ok().and_then(|mut o| o.pop_front());
            match next {
                Some(m) => permit.send(m),
                None => return true,
            }
            if self.is_empty() {
                return true;
            }
        }
    }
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
        super::openapi::SweepProblems,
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
        budget: Budget::within(Duration::from_secs_f64(state.config.sweep_deadline_s)),
        stop: Some(Arc::clone(&state.draining)),
    };
    let (tx, mut rx) = mpsc::channel::<Message>(CHANNEL_RESULTS);
    let delivery = Arc::new(Delivery {
        tx,
        overflow: Mutex::new(VecDeque::new()),
        abandoned: AtomicBool::new(false),
        stalled: Arc::new(AtomicBool::new(false)),
    });
    // Lines are serialised on the worker, keeping the runtime free.
    let sink: crate::sweep::Sink = {
        let delivery = Arc::clone(&delivery);
        if streamed {
            Box::new(move |r| {
                let mut line = serde_json::to_vec(&r).unwrap_or_default();
                line.push(b'\n');
                delivery.offer(Message::Line(Bytes::from(line)))
            })
        } else {
            Box::new(move |r| delivery.offer(Message::Result(Box::new(r))))
        }
    };
    let workers = state.pool.workers();
    let job = Arc::new(SweepJob::new(plan, settings, workers, sink));
    let units = workers.min(job.segments()).max(1);
    let step_job = Arc::clone(&job);
    let step_delivery = Arc::clone(&delivery);
    let stall = Duration::from_secs_f64(state.config.write_timeout_s);
    let admitted = state.pool.run_batch(
        units,
        Slot::default,
        Arc::new(move |slot: &mut Slot| {
            let d = &step_delivery;
            if d.abandoned.load(Ordering::SeqCst) {
                step_job.cancel();
                return Step::Done;
            }
            // A result still waiting for room: no new point until it is
            // delivered, and the worker goes to other requests meanwhile.
            if !d.flush() {
                return Step::Park(Box::pin(Arc::clone(d).room(stall)));
            }
            if step_job.step(slot) || !d.is_empty() {
                Step::Continue
            } else {
                Step::Done
            }
        }),
    );
    // The job lives on in the units; the handler keeps only the receiver.
    drop(job);
    let stalled = Arc::clone(&delivery.stalled);
    drop(delivery);
    if admitted.is_err() {
        ::metrics::counter!("solver_pool_rejections_total").increment(1);
        return Err(Problem::overloaded(1));
    }
    ::metrics::counter!("sweep_points_total").increment(n as u64);
    if streamed {
        // A client dropped for stalling gets a broken stream, not a clean end
        // that would read as a complete answer.
        let stream = futures_util::stream::unfold(Some(rx), move |rx| {
            let stalled = Arc::clone(&stalled);
            async move {
                let mut rx = rx?;
                loop {
                    match rx.recv().await {
                        Some(Message::Line(b)) => return Some((Ok(b), Some(rx))),
                        Some(Message::Result(_)) => continue,
                        None if stalled.load(Ordering::SeqCst) => {
                            return Some((
                                Err(std::io::Error::new(
                                    std::io::ErrorKind::TimedOut,
                                    "the client stopped reading",
                                )),
                                None,
                            ));
                        }
                        None => return None,
                    }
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
