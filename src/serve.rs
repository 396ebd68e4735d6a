//! Running the service: settings from flags and environment, JSON logs, the
//! listeners and their connection loop, and the shutdown. Also the
//! `healthcheck` probe, which needs no curl in a distroless image.
//!
//! The connection loop is ours (hyper's HTTP/1 connections under axum's
//! router) because the edge needs what `axum::serve` does not give:
//! - a cap on open connections, below the file-descriptor limit; a connection
//!   beyond it is closed at once;
//! - a header-read timeout (also the idle keep-alive timeout), and a timeout
//!   on a response that makes no progress because the client stopped reading;
//! - a lingering close: after a response that ends the connection (413, 503,
//!   408) the write side is shut and what the client is still sending is read
//!   and dropped for a moment, so that the client reads the answer instead of
//!   a connection reset;
//! - a shutdown that never hangs: on SIGTERM the listeners close, idle
//!   connections close, requests in flight finish, and whatever is still
//!   open after the drain timeout (a half-sent request, a stalled reader) is
//!   dropped.

use std::future::Future;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::task::{Context, Poll};
use std::time::Duration;

use axum::Router;
use clap::Args;
use hyper::body::Incoming;
use hyper_util::rt::{TokioIo, TokioTimer};
use tokio::io::{AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt, ReadBuf};
use tokio::sync::{OwnedSemaphorePermit, Semaphore, watch};
use tokio::task::JoinSet;
use tower::ServiceExt;

use crate::api::{AppState, Config, CorsOrigins, app, metrics_app};

/// The limits one request is held to, by the service and by the command
/// line alike; each also from the environment.
#[derive(Debug, Clone, Args)]
pub struct RequestLimits {
    /// Per-request deadline, seconds.
    #[arg(
        long,
        env = "SAILTRIM_DEADLINE_S",
        default_value_t = 10.0,
        allow_negative_numbers = true
    )]
    pub deadline_s: f64,
    /// Most lattice panels per request.
    #[arg(long, env = "SAILTRIM_MAX_PANELS", default_value_t = 4000)]
    pub max_panels: usize,
    /// Most rows in a wind table.
    #[arg(long, env = "SAILTRIM_MAX_WIND_ROWS", default_value_t = 1000)]
    pub max_wind_rows: usize,
}

impl RequestLimits {
    /// The analysis limits these settings give.
    pub fn analysis(&self) -> crate::wire::convert::AnalysisLimits {
        crate::wire::convert::AnalysisLimits {
            geometry: sailtrim_physics::geometry::GeometryLimits {
                max_panels: self.max_panels,
            },
            max_wind_rows: self.max_wind_rows,
            ..Default::default()
        }
    }

    /// The budget of a request that starts now; a message when the setting
    /// is not a positive number of seconds.
    pub fn budget_from_now(&self) -> Result<sailtrim_physics::Budget, String> {
        let s = self.deadline_s;
        if !(s.is_finite() && s > 0.0 && s < 1e9) {
            return Err(format!("must be a positive number of seconds, got {s}"));
        }
        Ok(sailtrim_physics::Budget::within(
            std::time::Duration::from_secs_f64(s),
        ))
    }
}

/// Settings of `sailtrim serve`; each also from the environment.
#[derive(Debug, Clone, Args)]
pub struct ServeArgs {
    /// Address to listen on.
    #[arg(long, env = "SAILTRIM_BIND", default_value = "127.0.0.1:8080")]
    pub bind: String,
    /// Solver worker threads (default: one per core).
    #[arg(long, env = "SAILTRIM_WORKERS")]
    pub workers: Option<usize>,
    /// Requests that may wait for a worker before new ones get 503 (default: one per worker).
    #[arg(long, env = "SAILTRIM_QUEUE")]
    pub queue: Option<usize>,
    /// The deadline and size limits of one request (the CLI's commands hold
    /// requests to the same ones).
    #[command(flatten)]
    pub limits: RequestLimits,
    /// Largest request body, bytes.
    #[arg(long, env = "SAILTRIM_MAX_BODY_BYTES", default_value_t = 1 << 20)]
    pub max_body_bytes: usize,
    /// Allowed CORS origins, comma-separated; `*`: any origin (no
    /// credentials); `none`: no cross-origin access.
    #[arg(long, env = "SAILTRIM_CORS_ORIGINS", default_value = "*")]
    pub cors_origins: String,
    /// Async runtime threads for HTTP I/O (the solves have their own pool): one is
    /// plenty, and leaves the cores to the solvers when a flood must be refused.
    #[arg(long, env = "SAILTRIM_IO_THREADS", default_value_t = 1)]
    pub io_threads: usize,
    /// Most points in one sweep.
    #[arg(long, env = "SAILTRIM_MAX_SWEEP_POINTS", default_value_t = 10_000)]
    pub max_sweep_points: usize,
    /// Longest a whole sweep may run, seconds; points not started by then are reported as past the deadline.
    #[arg(long, env = "SAILTRIM_SWEEP_DEADLINE_S", default_value_t = 600.0)]
    pub sweep_deadline_s: f64,
    /// Most open client connections; beyond it a new connection is closed at
    /// once. Lowered to fit the process's file-descriptor limit.
    #[arg(long, env = "SAILTRIM_MAX_CONNECTIONS", default_value_t = 2048)]
    pub max_connections: usize,
    /// Most open connections from one client address, so that one client
    /// (or one flood of half-open connections) cannot take the whole cap;
    /// beyond it that address's new connections are closed at once. 0: no
    /// per-address share (behind a reverse proxy every client is one address).
    #[arg(long, env = "SAILTRIM_MAX_CONNECTIONS_PER_PEER", default_value_t = 512)]
    pub max_connections_per_peer: usize,
    /// Longest wait for a request's header, seconds (also how long an idle
    /// keep-alive connection stays open).
    #[arg(long, env = "SAILTRIM_HEADER_READ_TIMEOUT_S", default_value_t = 10.0)]
    pub header_read_timeout_s: f64,
    /// Longest a whole request body may take to arrive, seconds (then 408).
    #[arg(long, env = "SAILTRIM_BODY_READ_TIMEOUT_S", default_value_t = 15.0)]
    pub body_read_timeout_s: f64,
    /// Longest a response may make no progress because the client does not
    /// read, seconds; then the connection is dropped (and a streamed sweep's
    /// points not yet run are cancelled).
    #[arg(long, env = "SAILTRIM_WRITE_TIMEOUT_S", default_value_t = 30.0)]
    pub write_timeout_s: f64,
    /// On SIGTERM, longest wait for requests in flight before the remaining
    /// connections are dropped, seconds.
    #[arg(long, env = "SAILTRIM_DRAIN_TIMEOUT_S", default_value_t = 15.0)]
    pub drain_timeout_s: f64,
    /// Serve `/metrics` on this address only (not on `--bind`); `off`: serve
    /// no metrics at all. Unset: `/metrics` on the main listener.
    #[arg(long, env = "SAILTRIM_METRICS_BIND")]
    pub metrics_bind: Option<String>,
}

impl ServeArgs {
    /// The settings of `sailtrim serve` with no flags: each from its
    /// environment variable, else the default written on its `#[arg]` above
    /// (the one place a default is written).
    pub fn from_environment() -> Result<ServeArgs, ServeError> {
        Self::parse_empty(true)
    }

    /// The defaults of the definition above, the environment ignored.
    pub fn defaults() -> ServeArgs {
        // An empty command line with no environment cannot fail to parse: every
        // field has a default or is optional (a test holds this).
        Self::parse_empty(false).unwrap_or_else(|e| panic!("ServeArgs defaults: {e}"))
    }

    fn parse_empty(environment: bool) -> Result<ServeArgs, ServeError> {
        use clap::FromArgMatches;
        let mut command = ServeArgs::augment_args(clap::Command::new("serve"));
        if !environment {
            command = command.mut_args(|a| a.env(None));
        }
        command
            .try_get_matches_from(["serve"])
            .and_then(|m| ServeArgs::from_arg_matches(&m))
            .map_err(|e| ServeError::Setting(e.to_string()))
    }
}

/// Why the service could not start.
#[derive(Debug, thiserror::Error)]
pub enum ServeError {
    #[error("invalid setting {0}")]
    Setting(String),
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        addr: String,
        source: std::io::Error,
    },
    #[error("server error: {0}")]
    Io(#[from] std::io::Error),
}

fn positive(name: &str, value: f64) -> Result<f64, ServeError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ServeError::Setting(format!(
            "{name} = {value} (must be positive)"
        )))
    }
}

impl ServeArgs {
    pub fn config(&self) -> Result<Config, ServeError> {
        positive("deadline_s", self.limits.deadline_s)?;
        positive("sweep_deadline_s", self.sweep_deadline_s)?;
        positive("header_read_timeout_s", self.header_read_timeout_s)?;
        positive("body_read_timeout_s", self.body_read_timeout_s)?;
        positive("write_timeout_s", self.write_timeout_s)?;
        positive("drain_timeout_s", self.drain_timeout_s)?;
        let workers = self.workers.unwrap_or_else(cores);
        if workers == 0 {
            return Err(ServeError::Setting("workers = 0".into()));
        }
        if self.max_connections == 0 {
            return Err(ServeError::Setting("max_connections = 0".into()));
        }
        Ok(Config {
            workers,
            queue: self.queue.unwrap_or(workers),
            deadline_s: self.limits.deadline_s,
            max_body_bytes: self.max_body_bytes,
            max_panels: self.limits.max_panels,
            max_wind_rows: self.limits.max_wind_rows,
            cors_origins: CorsOrigins::parse(&self.cors_origins),
            max_sweep_points: self.max_sweep_points,
            sweep_deadline_s: self.sweep_deadline_s,
            max_connections: self.max_connections,
            max_connections_per_peer: self.max_connections_per_peer,
            header_read_timeout_s: self.header_read_timeout_s,
            body_read_timeout_s: self.body_read_timeout_s,
            write_timeout_s: self.write_timeout_s,
            drain_timeout_s: self.drain_timeout_s,
            metrics_on_main: self.metrics_bind.is_none(),
        })
    }
}

/// The machine's cores: the default number of solver threads.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// JSON logs, one object per line, filtered by `RUST_LOG` (default `info`).
pub fn init_logging() {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let _ = tracing_subscriber::fmt()
        .json()
        .with_env_filter(filter)
        .with_current_span(true)
        .try_init();
}

/// Serves until SIGTERM or Ctrl-C, then drains.
pub async fn serve(args: ServeArgs) -> Result<(), ServeError> {
    let config = args.config()?;
    let listener = bind(&args.bind).await?;
    let metrics = match args.metrics_bind.as_deref().map(str::trim) {
        None | Some("off") => None,
        Some(addr) => Some(bind(addr).await?),
    };
    serve_with_metrics(listener, metrics, config, shutdown_signal()).await
}

async fn bind(addr: &str) -> Result<tokio::net::TcpListener, ServeError> {
    tokio::net::TcpListener::bind(addr)
        .await
        .map_err(|source| ServeError::Bind {
            addr: addr.to_string(),
            source,
        })
}

/// Serves on `listener` until `shutdown` resolves (tests pass their own trigger).
pub async fn serve_on(
    listener: tokio::net::TcpListener,
    config: Config,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> Result<(), ServeError> {
    serve_with_metrics(listener, None, config, shutdown).await
}

/// Serves the API on `listener` and, when given, `/metrics` alone on
/// `metrics` (then `config.metrics_on_main` should be false), until
/// `shutdown` resolves; then drains for at most the drain timeout.
pub async fn serve_with_metrics(
    listener: tokio::net::TcpListener,
    metrics: Option<tokio::net::TcpListener>,
    config: Config,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> Result<(), ServeError> {
    let addr = listener.local_addr()?;
    let max_connections = fit_to_fd_limit(config.max_connections);
    let state = AppState::new(config.clone());
    let draining = Arc::clone(&state.draining);
    let settings = ConnectionSettings::of(&config);
    let (stop_tx, stop_rx) = watch::channel(false);
    let open = Arc::new(Semaphore::new(max_connections));
    let mut loops = JoinSet::new();
    if let Some(m) = metrics {
        let metrics_addr = m.local_addr()?;
        tracing::info!(%metrics_addr, "metrics listening");
        // The metrics listener has its own small cap, so that a flood on the
        // API cannot lock the scraper out.
        loops.spawn(accept_loop(
            m,
            metrics_app(state.clone()),
            settings.clone(),
            stop_rx.clone(),
            Arc::new(Semaphore::new(16)),
            Peers::new(0),
        ));
    }
    tracing::info!(
        %addr,
        workers = config.workers,
        queue = config.queue,
        deadline_s = config.deadline_s,
        max_connections,
        "sailtrim listening"
    );
    let peers = Peers::new(config.max_connections_per_peer);
    loops.spawn(accept_loop(
        listener,
        app(state),
        settings,
        stop_rx,
        open,
        peers,
    ));
    shutdown.await;
    draining.store(true, Ordering::SeqCst);
    tracing::info!(
        drain_timeout_s = config.drain_timeout_s,
        "shutting down: draining in-flight requests"
    );
    let _ = stop_tx.send(true);
    while loops.join_next().await.is_some() {}
    tracing::info!("stopped");
    Ok(())
}

/// The per-connection settings, from the service's.
#[derive(Debug, Clone)]
struct ConnectionSettings {
    header_read_timeout: Duration,
    write_timeout: Duration,
    drain_timeout: Duration,
}

impl ConnectionSettings {
    fn of(config: &Config) -> ConnectionSettings {
        ConnectionSettings {
            header_read_timeout: Duration::from_secs_f64(config.header_read_timeout_s),
            write_timeout: Duration::from_secs_f64(config.write_timeout_s),
            drain_timeout: Duration::from_secs_f64(config.drain_timeout_s),
        }
    }
}

/// How long a closing connection keeps reading (and dropping) what the
/// client still sends, so that it reads our answer rather than a reset.
const LINGER: Duration = Duration::from_secs(2);

/// A lingering client quiet for this long has stopped sending.
const LINGER_QUIET: Duration = Duration::from_millis(500);

/// Accepts until `stop`, then lets the open connections finish for at most
/// the drain timeout and drops the rest.
async fn accept_loop(
    listener: tokio::net::TcpListener,
    router: Router,
    settings: ConnectionSettings,
    mut stop: watch::Receiver<bool>,
    open: Arc<Semaphore>,
    peers: Peers,
) {
    let mut connections = JoinSet::new();
    let mut accept_errors = RateLimited::new(Duration::from_secs(10));
    let for_connections = stop.clone();
    loop {
        tokio::select! {
            _ = stopped(&mut stop) => break,
            Some(_) = connections.join_next(), if !connections.is_empty() => {}
            accepted = listener.accept() => match accepted {
                Ok((stream, peer)) => {
                    // Over its address's share, or over the cap: closed at
                    // once, so that the file descriptors and memory stay
                    // bounded and one client cannot lock the others out.
                    let Some(share) = peers.enter(peer.ip()) else {
                        ::metrics::counter!("http_connections_refused_total", "reason" => "peer").increment(1);
                        drop(stream);
                        continue;
                    };
                    let Ok(permit) = Arc::clone(&open).try_acquire_owned() else {
                        ::metrics::counter!("http_connections_refused_total", "reason" => "cap").increment(1);
                        drop(stream);
                        continue;
                    };
                    let permit = (permit, share);
                    connections.spawn(connection(
                        stream,
                        router.clone(),
                        settings.clone(),
                        for_connections.clone(),
                        permit,
                    ));
                }
                Err(e) => {
                    // EMFILE and the like: back off instead of spinning.
                    if let Some(n) = accept_errors.note() {
                        tracing::warn!(error = %e, errors = n, "accept failed");
                    }
                    tokio::time::sleep(Duration::from_millis(50)).await;
                }
            },
        }
    }
    drop(listener);
    let drained = tokio::time::timeout(settings.drain_timeout, async {
        while connections.join_next().await.is_some() {}
    })
    .await;
    if drained.is_err() {
        tracing::warn!(
            open = connections.len(),
            "drain timeout: dropping the connections still open"
        );
        connections.abort_all();
        while connections.join_next().await.is_some() {}
    }
}

/// The open connections of each client address, for the per-address share
/// of the connection cap (a limit of 0 counts nothing).
#[derive(Clone)]
struct Peers {
    limit: usize,
    open: Arc<std::sync::Mutex<std::collections::HashMap<std::net::IpAddr, usize>>>,
}

impl Peers {
    fn new(limit: usize) -> Peers {
        Peers {
            limit,
            open: Arc::default(),
        }
    }

    /// A place for one more connection from `ip`, or `None` when the
    /// address already holds its share.
    fn enter(&self, ip: std::net::IpAddr) -> Option<PeerShare> {
        if self.limit == 0 {
            return Some(PeerShare(None));
        }
        let mut open = self.open.lock().unwrap_or_else(|e| e.into_inner());
        let n = open.entry(ip).or_insert(0);
        if *n >= self.limit {
            return None;
        }
        *n += 1;
        Some(PeerShare(Some((self.clone(), ip))))
    }
}

/// One connection's place in its address's share, given back on drop.
struct PeerShare(Option<(Peers, std::net::IpAddr)>);

impl Drop for PeerShare {
    fn drop(&mut self) {
        if let Some((peers, ip)) = self.0.take() {
            let mut open = peers.open.lock().unwrap_or_else(|e| e.into_inner());
            if let Some(n) = open.get_mut(&ip) {
                *n -= 1;
                if *n == 0 {
                    // The table holds only addresses with open connections.
                    open.remove(&ip);
                }
            }
        }
    }
}

/// Resolves once shutdown begins (or the service is gone).
async fn stopped(stop: &mut watch::Receiver<bool>) {
    let _ = stop.wait_for(|s| *s).await;
}

/// Serves one connection until it ends, the client stalls, or shutdown
/// closes it.
async fn connection(
    stream: tokio::net::TcpStream,
    router: Router,
    settings: ConnectionSettings,
    mut stop: watch::Receiver<bool>,
    _permit: (OwnedSemaphorePermit, PeerShare),
) {
    let _ = stream.set_nodelay(true);
    let io = TokioIo::new(WriteTimeout::new(stream, settings.write_timeout));
    let service = hyper::service::service_fn(move |request: axum::http::Request<Incoming>| {
        Box::pin(router.clone().oneshot(request))
    });
    let mut builder = hyper::server::conn::http1::Builder::new();
    builder
        .timer(TokioTimer::new())
        .header_read_timeout(settings.header_read_timeout);
    let mut conn = builder.serve_connection(io, service);
    let mut stopping = false;
    let ended = loop {
        tokio::select! {
            r = std::future::poll_fn(|cx| conn.poll_without_shutdown(cx)) => break r,
            _ = stopped(&mut stop), if !stopping => {
                stopping = true;
                // Idle: closes now. Mid-request: after the response.
                Pin::new(&mut conn).graceful_shutdown();
            }
        }
    };
    if ended.is_err() {
        // A header timeout, a stalled reader, a reset: nothing to say.
        return;
    }
    let stream = conn.into_parts().io.into_inner().into_inner();
    linger_close(stream).await;
}

/// Shuts the write side, then reads and drops what the client still sends
/// (the rest of a body we refused) for a moment before closing. Closing with
/// unread data would make the kernel answer with a reset, which can destroy
/// our response before the client has read it.
async fn linger_close(mut stream: tokio::net::TcpStream) {
    if stream.shutdown().await.is_err() {
        return;
    }
    let mut buf = vec![0u8; 16 * 1024];
    let give_up = tokio::time::Instant::now() + LINGER;
    // Until the client closes, goes quiet, or the linger is over.
    while let Ok(Ok(n)) = tokio::time::timeout(
        LINGER_QUIET.min(give_up.saturating_duration_since(tokio::time::Instant::now())),
        stream.read(&mut buf),
    )
    .await
    {
        if n == 0 {
            break;
        }
    }
}

/// A stream whose writes fail when they make no progress for `timeout`: a
/// client that stops reading its response is dropped instead of holding the
/// connection (and what it waits for) forever.
struct WriteTimeout {
    inner: tokio::net::TcpStream,
    timeout: Duration,
    stalled_since: Option<Pin<Box<tokio::time::Sleep>>>,
}

impl WriteTimeout {
    fn new(inner: tokio::net::TcpStream, timeout: Duration) -> WriteTimeout {
        WriteTimeout {
            inner,
            timeout,
            stalled_since: None,
        }
    }

    fn into_inner(self) -> tokio::net::TcpStream {
        self.inner
    }

    /// Maps a write's poll: progress clears the clock, a stall past the
    /// timeout becomes an error.
    fn watch<T>(
        &mut self,
        cx: &mut Context<'_>,
        poll: Poll<std::io::Result<T>>,
    ) -> Poll<std::io::Result<T>> {
        match poll {
            Poll::Pending => {
                let timeout = self.timeout;
                let sleep = self
                    .stalled_since
                    .get_or_insert_with(|| Box::pin(tokio::time::sleep(timeout)));
                if sleep.as_mut().poll(cx).is_ready() {
                    ::metrics::counter!("http_stalled_clients_dropped_total").increment(1);
                    return Poll::Ready(Err(std::io::Error::new(
                        std::io::ErrorKind::TimedOut,
                        "the client stopped reading",
                    )));
                }
                Poll::Pending
            }
            ready => {
                self.stalled_since = None;
                ready
            }
        }
    }
}

impl AsyncRead for WriteTimeout {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<std::io::Result<()>> {
        Pin::new(&mut self.inner).poll_read(cx, buf)
    }
}

impl AsyncWrite for WriteTimeout {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<std::io::Result<usize>> {
        let poll = Pin::new(&mut self.inner).poll_write(cx, buf);
        self.watch(cx, poll)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[std::io::IoSlice<'_>],
    ) -> Poll<std::io::Result<usize>> {
        let poll = Pin::new(&mut self.inner).poll_write_vectored(cx, bufs);
        self.watch(cx, poll)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
        let poll = Pin::new(&mut self.inner).poll_flush(cx);
        self.watch(cx, poll)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }
}

/// Counts events and says, at most once per period, how many there were.
pub(crate) struct RateLimited {
    period: Duration,
    last: Option<std::time::Instant>,
    count: u64,
}

impl RateLimited {
    pub(crate) fn new(period: Duration) -> RateLimited {
        RateLimited {
            period,
            last: None,
            count: 0,
        }
    }

    /// Counts one event; `Some(count since the last report)` when it is time to report.
    pub(crate) fn note(&mut self) -> Option<u64> {
        self.count += 1;
        let now = std::time::Instant::now();
        if self
            .last
            .is_some_and(|t| now.duration_since(t) < self.period)
        {
            return None;
        }
        self.last = Some(now);
        Some(std::mem::take(&mut self.count))
    }
}

/// Lowers the connection cap to fit the soft file-descriptor limit (with a
/// margin for the listeners, logs and the metrics scrape), so that a flood of
/// connections is refused by us rather than by `accept` with EMFILE.
fn fit_to_fd_limit(max_connections: usize) -> usize {
    const RESERVED: usize = 64;
    let Some(limit) = open_files_limit() else {
        return max_connections;
    };
    let fit = limit.saturating_sub(RESERVED).max(1);
    if max_connections > fit {
        tracing::warn!(
            max_connections,
            open_files_limit = limit,
            lowered_to = fit,
            "max_connections is above the file-descriptor limit: lowered"
        );
        fit
    } else {
        max_connections
    }
}

/// The soft limit on open files, from `/proc/self/limits` (Linux).
fn open_files_limit() -> Option<usize> {
    let text = std::fs::read_to_string("/proc/self/limits").ok()?;
    let line = text.lines().find(|l| l.starts_with("Max open files"))?;
    line.split_whitespace().nth(3)?.parse().ok()
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = terminate => {},
    }
}

/// GETs `url` (plain http://host:port/path) and reports whether it answered 200.
pub fn healthcheck(url: &str, timeout: Duration) -> Result<(), String> {
    let rest = url
        .strip_prefix("http://")
        .ok_or("only http:// URLs are supported")?;
    let (authority, path) = match rest.find('/') {
        Some(i) => (&rest[..i], &rest[i..]),
        None => (rest, "/"),
    };
    let addr: SocketAddr = authority
        .to_socket_addrs()
        .map_err(|e| format!("cannot resolve {authority}: {e}"))?
        .next()
        .ok_or("no address")?;
    let mut stream = TcpStream::connect_timeout(&addr, timeout)
        .map_err(|e| format!("cannot connect to {addr}: {e}"))?;
    stream
        .set_read_timeout(Some(timeout))
        .map_err(|e| e.to_string())?;
    stream
        .set_write_timeout(Some(timeout))
        .map_err(|e| e.to_string())?;
    write!(
        stream,
        "GET {path} HTTP/1.1\r\nHost: {authority}\r\nConnection: close\r\n\r\n"
    )
    .map_err(|e| e.to_string())?;
    let mut head = [0u8; 64];
    let n = stream.read(&mut head).map_err(|e| e.to_string())?;
    let line = String::from_utf8_lossy(&head[..n]);
    if line.starts_with("HTTP/1.1 200") || line.starts_with("HTTP/1.0 200") {
        Ok(())
    } else {
        Err(format!("unhealthy: {}", line.lines().next().unwrap_or("")))
    }
}

#[cfg(test)]
mod tests {
    use super::RateLimited;
    use std::time::Duration;

    #[test]
    fn a_rate_limited_report_comes_once_per_period_with_the_count() {
        let mut r = RateLimited::new(Duration::from_secs(3600));
        assert_eq!(r.note(), Some(1));
        for _ in 0..99 {
            assert_eq!(r.note(), None);
        }
        let mut r = RateLimited::new(Duration::ZERO);
        assert_eq!(r.note(), Some(1));
        assert_eq!(r.note(), Some(1));
    }
}
