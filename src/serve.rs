//! Running the service: settings from flags and environment, JSON logs,
//! the listener, and a graceful shutdown on SIGTERM or Ctrl-C that lets
//! in-flight requests finish. Also the `healthcheck` probe, which needs no
//! curl in a distroless image.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::sync::atomic::Ordering;
use std::time::Duration;

use clap::Args;

use crate::api::{AppState, Config, app};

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
    /// Per-request deadline, seconds.
    #[arg(long, env = "SAILTRIM_DEADLINE_S", default_value_t = 10.0)]
    pub deadline_s: f64,
    /// Largest request body, bytes.
    #[arg(long, env = "SAILTRIM_MAX_BODY_BYTES", default_value_t = 1 << 20)]
    pub max_body_bytes: usize,
    /// Most lattice panels per request.
    #[arg(long, env = "SAILTRIM_MAX_PANELS", default_value_t = 4000)]
    pub max_panels: usize,
    /// Most rows in a wind table.
    #[arg(long, env = "SAILTRIM_MAX_WIND_ROWS", default_value_t = 1000)]
    pub max_wind_rows: usize,
    /// Allowed CORS origins, comma-separated; empty or `*`: any origin (no credentials).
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
}

impl Default for ServeArgs {
    fn default() -> Self {
        ServeArgs {
            bind: std::env::var("SAILTRIM_BIND").unwrap_or_else(|_| "127.0.0.1:8080".into()),
            workers: std::env::var("SAILTRIM_WORKERS")
                .ok()
                .and_then(|v| v.parse().ok()),
            queue: std::env::var("SAILTRIM_QUEUE")
                .ok()
                .and_then(|v| v.parse().ok()),
            deadline_s: env_or("SAILTRIM_DEADLINE_S", 10.0),
            max_body_bytes: env_or("SAILTRIM_MAX_BODY_BYTES", 1 << 20),
            max_panels: env_or("SAILTRIM_MAX_PANELS", 4000),
            max_wind_rows: env_or("SAILTRIM_MAX_WIND_ROWS", 1000),
            cors_origins: std::env::var("SAILTRIM_CORS_ORIGINS").unwrap_or_else(|_| "*".into()),
            io_threads: env_or("SAILTRIM_IO_THREADS", 1),
            max_sweep_points: env_or("SAILTRIM_MAX_SWEEP_POINTS", 10_000),
            sweep_deadline_s: env_or("SAILTRIM_SWEEP_DEADLINE_S", 600.0),
        }
    }
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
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

impl ServeArgs {
    pub fn config(&self) -> Result<Config, ServeError> {
        let defaults = Config::default();
        if !(self.deadline_s.is_finite() && self.deadline_s > 0.0) {
            return Err(ServeError::Setting(format!(
                "deadline_s = {} (must be positive)",
                self.deadline_s
            )));
        }
        if !(self.sweep_deadline_s.is_finite() && self.sweep_deadline_s > 0.0) {
            return Err(ServeError::Setting(format!(
                "sweep_deadline_s = {} (must be positive)",
                self.sweep_deadline_s
            )));
        }
        let workers = self.workers.unwrap_or(defaults.workers);
        if workers == 0 {
            return Err(ServeError::Setting("workers = 0".into()));
        }
        let origins: Vec<String> = self
            .cors_origins
            .split(',')
            .map(|o| o.trim().to_string())
            .filter(|o| !o.is_empty() && o != "*")
            .collect();
        Ok(Config {
            workers,
            queue: self.queue.unwrap_or(workers),
            deadline_s: self.deadline_s,
            max_body_bytes: self.max_body_bytes,
            max_panels: self.max_panels,
            max_wind_rows: self.max_wind_rows,
            cors_origins: origins,
            max_sweep_points: self.max_sweep_points,
            sweep_deadline_s: self.sweep_deadline_s,
        })
    }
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
    let listener = tokio::net::TcpListener::bind(&args.bind)
        .await
        .map_err(|source| ServeError::Bind {
            addr: args.bind.clone(),
            source,
        })?;
    serve_on(listener, config, shutdown_signal()).await
}

/// Serves on `listener` until `shutdown` resolves (tests pass their own trigger).
pub async fn serve_on(
    listener: tokio::net::TcpListener,
    config: Config,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> Result<(), ServeError> {
    let addr = listener.local_addr()?;
    let state = AppState::new(config.clone());
    let draining = state.draining.clone();
    tracing::info!(%addr, workers = config.workers, queue = config.queue, deadline_s = config.deadline_s, "sailtrim listening");
    axum::serve(listener, app(state))
        .with_graceful_shutdown(async move {
            shutdown.await;
            draining.store(true, Ordering::SeqCst);
            tracing::info!("shutting down: draining in-flight requests");
        })
        .await?;
    tracing::info!("stopped");
    Ok(())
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
