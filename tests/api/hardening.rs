//! Issue 11, the HTTP edge: slow and stalled clients, the shutdown, bounded
//! metrics and memory, refusals a keep-alive client can read, and request
//! ids. Every test drives a real socket: raw TCP where the client must
//! misbehave, reqwest where it is an ordinary one, and the `sailtrim` binary
//! itself where the test needs a signal, the process's memory or its log.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde_json::{Value, json};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

use super::{NDJSON, Server, config, heavy_request, reference, start};
use sailtrim::api::{Config, CorsOrigins};

// ---------- helpers ----------

/// Reads until the server closes the connection (EOF or reset) or `within`
/// passes; `Ok` with what was read when it closed, `Err` if still open.
async fn read_until_closed(s: &mut TcpStream, within: Duration) -> Result<Vec<u8>, Vec<u8>> {
    let mut got = Vec::new();
    let mut buf = [0u8; 8192];
    let give_up = tokio::time::Instant::now() + within;
    loop {
        match tokio::time::timeout_at(give_up, s.read(&mut buf)).await {
            Err(_) => return Err(got),
            Ok(Ok(0)) | Ok(Err(_)) => return Ok(got),
            Ok(Ok(n)) => got.extend_from_slice(&buf[..n]),
        }
    }
}

fn host(server: &Server) -> String {
    server.base.trim_start_matches("http://").to_string()
}

/// A `sailtrim serve` process on an ephemeral port, with its log.
struct Process {
    child: Child,
    addr: String,
    log: Arc<Mutex<Vec<String>>>,
}

impl Process {
    fn spawn(args: &[&str]) -> Process {
        let mut child = Command::new(env!("CARGO_BIN_EXE_sailtrim"))
            .arg("serve")
            .args(["--bind", "127.0.0.1:0"])
            .args(args)
            .env("RUST_LOG", "info")
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("the binary starts");
        let log = Arc::new(Mutex::new(Vec::new()));
        let stdout = child.stdout.take().expect("piped");
        let sink = Arc::clone(&log);
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                sink.lock().unwrap().push(line);
            }
        });
        let started = Instant::now();
        let addr = loop {
            let found = log.lock().unwrap().iter().find_map(|l| {
                let v: Value = serde_json::from_str(l).ok()?;
                (v["fields"]["message"] == "sailtrim listening")
                    .then(|| v["fields"]["addr"].as_str().map(String::from))
                    .flatten()
            });
            if let Some(a) = found {
                break a;
            }
            assert!(
                started.elapsed() < Duration::from_secs(20),
                "the server did not say where it listens: {:?}",
                log.lock().unwrap()
            );
            std::thread::sleep(Duration::from_millis(20));
        };
        Process { child, addr, log }
    }

    fn base(&self) -> String {
        format!("http://{}", self.addr)
    }

    /// Resident memory of the server process, bytes.
    fn rss_bytes(&self) -> u64 {
        let status = std::fs::read_to_string(format!("/proc/{}/status", self.child.id()))
            .expect("a Linux /proc");
        let kb: u64 = status
            .lines()
            .find(|l| l.starts_with("VmRSS:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse().ok())
            .expect("VmRSS");
        kb * 1024
    }

    fn log_lines(&self) -> Vec<String> {
        self.log.lock().unwrap().clone()
    }

    fn sigterm(&self) {
        let ok = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status()
            .expect("kill runs")
            .success();
        assert!(ok, "SIGTERM delivered");
    }

    /// Waits up to `within` for the process to exit.
    fn wait_exit(&mut self, within: Duration) -> Option<std::process::ExitStatus> {
        let started = Instant::now();
        while started.elapsed() < within {
            if let Ok(Some(status)) = self.child.try_wait() {
                return Some(status);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    }
}

impl Drop for Process {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A long streamed sweep along the control: cheap points, a line each.
fn control_sweep(points: usize, output: &str) -> Value {
    let values: Vec<f64> = (0..points)
        .map(|i| 0.3 + 0.6 * i as f64 / points as f64)
        .collect();
    json!({
        "base": reference(),
        "grid": [{"pointer": "/control/value", "values": values}],
        "output": output
    })
}

fn post_head(path: &str, host: &str, length: usize, extra: &str) -> String {
    format!(
        "POST {path} HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\nContent-Length: {length}\r\n{extra}\r\n"
    )
}

// ---------- 1. the shutdown never hangs ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_with_half_sent_requests_exits_within_the_drain_timeout_after_the_solve_in_flight()
{
    let mut server = Process::spawn(&[
        "--workers",
        "2",
        "--drain-timeout-s",
        "10",
        // Longer than the drain: the drain is what must end these.
        "--header-read-timeout-s",
        "60",
        "--body-read-timeout-s",
        "60",
    ]);
    let addr = server.addr.clone();
    // A partial header, and a header whose body never comes.
    let mut partial = TcpStream::connect(&addr).await.unwrap();
    partial
        .write_all(b"POST /v1/analyze HTTP/1.1\r\nHost: x\r\nContent-Le")
        .await
        .unwrap();
    let mut bodiless = TcpStream::connect(&addr).await.unwrap();
    bodiless
        .write_all(post_head("/v1/analyze", "x", 5000, "").as_bytes())
        .await
        .unwrap();
    // A solve in flight when the signal comes.
    let url = format!("{}/v1/analyze", server.base());
    let in_flight = tokio::spawn(async move {
        reqwest::Client::new()
            .post(url)
            .json(&heavy_request())
            .send()
            .await
            .map(|r| r.status().as_u16())
    });
    tokio::time::sleep(Duration::from_millis(300)).await;
    let signalled = Instant::now();
    server.sigterm();
    let exited = tokio::task::spawn_blocking(move || {
        let status = server.wait_exit(Duration::from_secs(20));
        (status, server)
    })
    .await
    .unwrap();
    let took = signalled.elapsed();
    let (status, _server) = exited;
    let status = status.unwrap_or_else(|| panic!("still running {took:?} after SIGTERM"));
    assert!(status.success(), "{status:?}");
    assert!(
        took < Duration::from_secs(10 + 3),
        "the drain took {took:?} with a 10 s drain timeout"
    );
    assert_eq!(
        in_flight.await.unwrap().expect("answered"),
        200,
        "the solve in flight finished"
    );
    // Both half-sent requests were dropped.
    assert!(
        read_until_closed(&mut partial, Duration::from_secs(1))
            .await
            .is_ok()
    );
    assert!(
        read_until_closed(&mut bodiless, Duration::from_secs(1))
            .await
            .is_ok()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_shutdown_future_with_a_stalled_header_returns_within_the_drain_timeout() {
    let mut server = start(Config {
        drain_timeout_s: 1.0,
        header_read_timeout_s: 60.0,
        ..config()
    })
    .await;
    let mut stalled = TcpStream::connect(host(&server)).await.unwrap();
    stalled
        .write_all(b"GET /healthz HTTP/1.1\r\nHo")
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(100)).await;
    let stopping = Instant::now();
    let _ = server.stop.take().unwrap().send(());
    tokio::time::timeout(Duration::from_secs(10), &mut server.handle)
        .await
        .expect("serve_on returns despite the stalled client")
        .unwrap();
    assert!(
        stopping.elapsed() < Duration::from_secs(3),
        "{:?}",
        stopping.elapsed()
    );
    assert!(
        read_until_closed(&mut stalled, Duration::from_secs(1))
            .await
            .is_ok()
    );
}

// ---------- 2. slowloris ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn stalled_connections_are_closed_after_the_read_timeouts_while_others_are_served() {
    let server = start(Config {
        header_read_timeout_s: 1.0,
        body_read_timeout_s: 1.0,
        ..config()
    })
    .await;
    let host = host(&server);
    let opened = Instant::now();
    let mut stalled = Vec::new();
    for i in 0..30 {
        let mut s = TcpStream::connect(&host).await.unwrap();
        match i % 3 {
            0 => {} // says nothing
            1 => s
                .write_all(b"POST /v1/analyze HTTP/1.1\r\nHost: x\r\n")
                .await
                .unwrap(),
            _ => {
                let head = post_head("/v1/analyze", "x", 4000, "");
                s.write_all(head.as_bytes()).await.unwrap();
                s.write_all(b"{\"sail\": ").await.unwrap();
            }
        }
        stalled.push(s);
    }
    // Meanwhile an ordinary client is served.
    let client = reqwest::Client::new();
    let ok = server
        .post(&client, "/v1/analyze", &reference(), None)
        .await;
    assert_eq!(ok.status(), 200);
    for (i, s) in stalled.iter_mut().enumerate() {
        let got = read_until_closed(s, Duration::from_secs(8))
            .await
            .unwrap_or_else(|_| panic!("stalled connection {i} still open after 8 s"));
        if i % 3 == 2 {
            // The body that never came: a problem, then the close.
            let text = String::from_utf8_lossy(&got).to_ascii_lowercase();
            assert!(text.starts_with("http/1.1 408"), "{text}");
            assert!(text.contains("connection: close"), "{text}");
            assert!(text.contains("application/problem+json"), "{text}");
        }
    }
    // 1 s to time out, up to 2 s of lingering after a 408, and a margin.
    assert!(
        opened.elapsed() < Duration::from_secs(8),
        "{:?}",
        opened.elapsed()
    );
    let ok = server.post(&client, "/healthz", &json!({}), None).await;
    assert_eq!(ok.status(), 405, "still serving");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn connections_beyond_the_cap_are_closed_at_once() {
    let server = start(Config {
        max_connections: 8,
        header_read_timeout_s: 2.0,
        ..config()
    })
    .await;
    let host = host(&server);
    let mut held = Vec::new();
    for _ in 0..8 {
        held.push(TcpStream::connect(&host).await.unwrap());
    }
    tokio::time::sleep(Duration::from_millis(100)).await;
    // The ninth is accepted by the kernel and closed by the server at once.
    let mut extra = TcpStream::connect(&host).await.unwrap();
    let _ = extra
        .write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        .await;
    let got = read_until_closed(&mut extra, Duration::from_millis(1500))
        .await
        .expect("closed at once");
    assert!(got.is_empty(), "{}", String::from_utf8_lossy(&got));
    // Once the idle ones time out, new clients get in again.
    for s in &mut held {
        read_until_closed(s, Duration::from_secs(5))
            .await
            .expect("idle connection closed by the header timeout");
    }
    let r = reqwest::get(format!("{}/healthz", server.base))
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn one_address_holding_its_share_of_connections_does_not_lock_out_another() {
    let server = start(Config {
        max_connections: 64,
        max_connections_per_peer: 16,
        header_read_timeout_s: 10.0,
        ..config()
    })
    .await;
    let host = host(&server);
    let target: std::net::SocketAddr = host.parse().unwrap();
    // One client's half-open connections: its whole share, and one more.
    let mut held = Vec::new();
    for _ in 0..16 {
        held.push(TcpStream::connect(target).await.unwrap());
    }
    tokio::time::sleep(Duration::from_millis(100)).await;
    let mut extra = TcpStream::connect(target).await.unwrap();
    let _ = extra
        .write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
        .await;
    let got = read_until_closed(&mut extra, Duration::from_millis(1500))
        .await
        .expect("the address's 17th connection is closed at once");
    assert!(got.is_empty(), "{}", String::from_utf8_lossy(&got));
    // Another address (127.0.0.2 reaches the loopback listener too) is
    // served meanwhile, within its own share.
    for i in 0..20 {
        let socket = tokio::net::TcpSocket::new_v4().unwrap();
        socket.bind("127.0.0.2:0".parse().unwrap()).unwrap();
        let mut other = socket.connect(target).await.unwrap();
        other
            .write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
            .await
            .unwrap();
        let got = read_until_closed(&mut other, Duration::from_secs(5))
            .await
            .expect("answered and closed");
        let text = String::from_utf8_lossy(&got);
        assert!(text.starts_with("HTTP/1.1 200"), "request {i}: {text}");
    }
    drop(held);
    server.stop().await;
}

// ---------- 3. /metrics stays bounded ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn thousands_of_random_methods_and_paths_leave_the_metrics_bounded() {
    let server = start(config()).await;
    let client = reqwest::Client::new();
    let metrics = || async {
        client
            .get(format!("{}/metrics", server.base))
            .send()
            .await
            .unwrap()
            .text()
            .await
            .unwrap()
    };
    // Warm up the labels an ordinary run produces.
    for m in ["XWARM", "YWARM"] {
        let method = reqwest::Method::from_bytes(m.as_bytes()).unwrap();
        let _ = client
            .request(method, format!("{}/healthz", server.base))
            .send()
            .await;
        let _ = client
            .get(format!("{}/nothing/{m}", server.base))
            .send()
            .await;
    }
    let before = metrics().await.len();
    let mut tasks = Vec::new();
    for t in 0..4u64 {
        let (client, base) = (client.clone(), server.base.clone());
        tasks.push(tokio::spawn(async move {
            let mut x = 0x9E37_79B9_7F4A_7C15u64 ^ t;
            for i in 0..1000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let token = format!("M{x:X}");
                let method = reqwest::Method::from_bytes(token.as_bytes()).unwrap();
                let path = if i % 2 == 0 {
                    "/healthz".to_string()
                } else {
                    format!("/r/{x:x}")
                };
                let r = client
                    .request(method, format!("{base}{path}"))
                    .send()
                    .await
                    .unwrap();
                assert!(r.status().is_client_error(), "{}", r.status());
                let _ = client
                    .get(format!("{base}/v1/{x:x}?q={i}"))
                    .send()
                    .await
                    .unwrap();
            }
        }));
    }
    for t in tasks {
        t.await.unwrap();
    }
    let text = metrics().await;
    let grown = text.len().saturating_sub(before);
    assert!(
        grown < 64 * 1024,
        "8000 requests with random methods and paths grew /metrics by {grown} bytes"
    );
    assert!(
        text.contains("method=\"OTHER\""),
        "unknown methods collapse"
    );
    assert!(
        text.contains("route=\"unmatched\""),
        "unknown paths collapse"
    );
    assert!(!text.contains("M9E37"), "no client token is a label");
    server.stop().await;
}

// ---------- 6. a streamed sweep to a client that stops reading ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_sweep_client_that_stops_reading_is_dropped_with_memory_bounded_and_the_worker_freed() {
    let server = Process::spawn(&["--workers", "1", "--queue", "0", "--write-timeout-s", "2"]);
    let client = reqwest::Client::new();
    let warm = client
        .post(format!("{}/v1/analyze", server.base()))
        .json(&reference())
        .send()
        .await
        .unwrap();
    assert_eq!(warm.status(), 200);
    let baseline = server.rss_bytes();
    // A client with a small receive window that never reads.
    let socket = tokio::net::TcpSocket::new_v4().unwrap();
    socket.set_recv_buffer_size(4096).unwrap();
    let mut stalled = socket.connect(server.addr.parse().unwrap()).await.unwrap();
    let body = control_sweep(10_000, "full").to_string();
    let head = post_head(
        "/v1/sweep",
        &server.addr,
        body.len(),
        &format!("Accept: {NDJSON}\r\n"),
    );
    stalled.write_all(head.as_bytes()).await.unwrap();
    stalled.write_all(body.as_bytes()).await.unwrap();
    // The worker comes back for others once the stalled client is dropped.
    let started = Instant::now();
    let mut peak = baseline;
    let freed = loop {
        peak = peak.max(server.rss_bytes());
        let r = client
            .post(format!("{}/v1/analyze", server.base()))
            .json(&reference())
            .send()
            .await
            .unwrap();
        if r.status() == 200 {
            break started.elapsed();
        }
        assert_eq!(r.status(), 503);
        // Generous for a loaded machine: the points that fill the socket
        // buffers come first, then the 2 s stall.
        assert!(
            started.elapsed() < Duration::from_secs(45),
            "the sweep still holds the worker after {:?}",
            started.elapsed()
        );
        tokio::time::sleep(Duration::from_millis(250)).await;
    };
    peak = peak.max(server.rss_bytes());
    // The worker is back as soon as the unit parks (it gives its slot up);
    // the connection is dropped once the client has read nothing for the
    // 2 s write timeout. Still not reading, wait for that.
    tokio::time::sleep(Duration::from_secs(5)).await;
    peak = peak.max(server.rss_bytes());
    // What reached the client: far fewer than all the points, and a stream
    // that was cut (no final chunk), not a clean end.
    let got = read_until_closed(&mut stalled, Duration::from_secs(5))
        .await
        .expect("the server closed the stalled connection");
    let lines = got
        .split(|b| *b == b'\n')
        .filter(|l| l.starts_with(b"{"))
        .count();
    assert!(
        lines < 2000,
        "{lines} lines were computed for a client that read none"
    );
    assert!(
        !got.ends_with(b"0\r\n\r\n"),
        "the stream was cut, not ended"
    );
    let grown = peak.saturating_sub(baseline);
    assert!(
        grown < 24 << 20,
        "server RSS grew by {} MB for one stalled sweep",
        grown >> 20
    );
    eprintln!(
        "stalled sweep: {lines} lines delivered, RSS +{} KB, worker freed after {freed:?}",
        grown >> 10
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_streamed_sweep_nobody_reads_does_not_hold_the_pool_from_other_sweeps() {
    // One worker: one batch slot in all. The stalled stream's unit parks
    // once the socket buffers are full; parked, it must give its slot back.
    let server = start(Config {
        workers: 1,
        queue: 1,
        write_timeout_s: 30.0,
        ..config()
    })
    .await;
    let host = host(&server);
    let socket = tokio::net::TcpSocket::new_v4().unwrap();
    socket.set_recv_buffer_size(4096).unwrap();
    let mut stalled = socket.connect(host.parse().unwrap()).await.unwrap();
    let body = control_sweep(2_000, "full").to_string();
    let head = post_head(
        "/v1/sweep",
        &host,
        body.len(),
        &format!("Accept: {NDJSON}\r\n"),
    );
    stalled.write_all(head.as_bytes()).await.unwrap();
    stalled.write_all(body.as_bytes()).await.unwrap();
    // Let it be admitted, fill the socket buffers and park (about 0.3 s
    // here); before, its unit kept the one batch slot until the write
    // timeout dropped it.
    tokio::time::sleep(Duration::from_secs(2)).await;
    let client = reqwest::Client::new();
    let small = control_sweep(2, "summary");
    let started = std::time::Instant::now();
    let served = loop {
        let r = server.post(&client, "/v1/sweep", &small, None).await;
        if r.status() == 200 {
            let v: Value = r.json().await.unwrap();
            assert_eq!(v["failed"], 0, "{v}");
            break started.elapsed();
        }
        assert_eq!(r.status(), 503);
        // Well before the stalled client's 30 s write timeout would free
        // the slot (a loaded machine fills the socket buffers slowly).
        assert!(
            started.elapsed() < Duration::from_secs(20),
            "the stalled stream still holds the pool after {:?}",
            started.elapsed()
        );
        tokio::time::sleep(Duration::from_millis(250)).await;
    };
    // And the gauges say the pool is free again once the sweep is done.
    let metrics = reqwest::get(format!("{}/readyz", server.base))
        .await
        .unwrap();
    assert_eq!(metrics.status(), 200);
    eprintln!("second sweep served {served:?} after the first attempt");
    drop(stalled);
    server.stop().await;
}

// ---------- 9. refusals a keep-alive client can read ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_over_the_limit_gets_a_readable_413_with_connection_close() {
    let server = start(Config {
        max_body_bytes: 64 * 1024,
        ..config()
    })
    .await;
    let client = reqwest::Client::new();
    let big = vec![b' '; 2 << 20];
    for i in 0..10 {
        let r = client
            .post(format!("{}/v1/analyze", server.base))
            .header("content-type", "application/json")
            .body(big.clone())
            .send()
            .await
            .unwrap_or_else(|e| panic!("request {i}: {e:?}"));
        assert_eq!(r.status(), 413);
        assert_eq!(r.headers()["connection"], "close");
        assert_eq!(r.headers()["content-type"], "application/problem+json");
        let v: Value = r.json().await.unwrap();
        assert_eq!(v["type"], "/problems/body-too-large");
    }
    // Chunked, so the limit is found while reading.
    let stream = futures_util::stream::iter((0..64).map(|_| {
        Ok::<_, std::io::Error>(hyper::body::Frame::data(axum::body::Bytes::from(
            vec![b' '; 64 * 1024],
        )))
    }));
    let r = client
        .post(format!("{}/v1/analyze", server.base))
        .header("content-type", "application/json")
        .body(reqwest::Body::wrap(http_body_util::StreamBody::new(stream)))
        .send()
        .await
        .expect("the 413 is read, not a reset");
    assert_eq!(r.status(), 413);
    assert_eq!(r.headers()["connection"], "close");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_declared_gigabyte_is_refused_at_once_and_100_continue_is_not_sent() {
    let server = start(Config {
        max_body_bytes: 64 * 1024,
        body_read_timeout_s: 15.0,
        ..config()
    })
    .await;
    for extra in ["", "Expect: 100-continue\r\n"] {
        let mut s = TcpStream::connect(host(&server)).await.unwrap();
        let head = post_head("/v1/analyze", &host(&server), 1 << 30, extra);
        s.write_all(head.as_bytes()).await.unwrap();
        let started = std::time::Instant::now();
        // Nothing of the body is sent: the answer must not wait for it.
        let got = read_until_closed(&mut s, Duration::from_secs(5))
            .await
            .unwrap_or_else(|partial| partial);
        let text = String::from_utf8_lossy(&got);
        assert!(
            started.elapsed() < Duration::from_secs(1),
            "answered after {:?}",
            started.elapsed()
        );
        assert!(text.starts_with("HTTP/1.1 413"), "{extra:?}: {text}");
        assert!(!text.contains("100 Continue"), "{text}");
        assert!(text.contains("application/problem+json"), "{text}");
        assert!(text.contains("1073741824 bytes"), "{text}");
    }
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_early_503_reaches_a_keep_alive_client_with_retry_after_and_connection_close() {
    let server = start(Config {
        workers: 1,
        queue: 0,
        ..Config::default()
    })
    .await;
    let client = reqwest::Client::new();
    let mut sweep = server
        .post(
            &client,
            "/v1/sweep",
            &control_sweep(3000, "summary"),
            Some(NDJSON),
        )
        .await;
    assert_eq!(sweep.status(), 200);
    let _ = sweep.chunk().await.unwrap();
    // Bodies under the limit, refused before they are read.
    let mut body = reference();
    body["padding"] = json!(" ".repeat(900 * 1024));
    let body = body.to_string();
    for i in 0..10 {
        let r = client
            .post(format!("{}/v1/analyze", server.base))
            .header("content-type", "application/json")
            .body(body.clone())
            .send()
            .await
            .unwrap_or_else(|e| panic!("request {i}: {e:?}"));
        assert_eq!(r.status(), 503);
        assert_eq!(r.headers()["retry-after"], "1");
        assert_eq!(r.headers()["connection"], "close");
    }
    drop(sweep);
    server.stop().await;
}

// ---------- 10. query strings, request ids, the log under overload ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_duplicated_query_parameter_is_a_problem_naming_it() {
    let server = start(config()).await;
    let r = reqwest::get(format!(
        "{}/v1/atmosphere?altitude_m=1&altitude_m=2",
        server.base
    ))
    .await
    .unwrap();
    assert_eq!(r.status(), 422);
    assert_eq!(r.headers()["content-type"], "application/problem+json");
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["type"], "/problems/invalid-request");
    assert_eq!(v["errors"][0]["pointer"], "/altitude_m");
    let r = reqwest::get(format!(
        "{}/v1/atmosphere?altitude_m=1&other=2",
        server.base
    ))
    .await
    .unwrap();
    assert_eq!(r.status(), 200);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn overload_is_counted_and_summarised_not_logged_per_request_and_long_request_ids_are_replaced()
 {
    let server = Process::spawn(&["--workers", "1", "--queue", "0"]);
    let client = reqwest::Client::new();
    let mut sweep = client
        .post(format!("{}/v1/sweep", server.base()))
        .header("accept", NDJSON)
        .json(&control_sweep(3000, "summary"))
        .send()
        .await
        .unwrap();
    assert_eq!(sweep.status(), 200);
    let _ = sweep.chunk().await.unwrap();
    let long_id = "x".repeat(64 * 1024);
    let mut refused = 0;
    for i in 0..200 {
        let mut request = client
            .post(format!("{}/v1/analyze", server.base()))
            .json(&reference());
        if i == 0 {
            request = request.header("x-request-id", &long_id);
        }
        let r = request.send().await.unwrap();
        if i == 0 {
            let id = r.headers()["x-request-id"].to_str().unwrap();
            assert_eq!(id.len(), 36, "a generated id, not the client's 64 KiB");
        }
        if r.status() == 503 {
            refused += 1;
        }
    }
    assert!(refused >= 190, "{refused} refused");
    let bad = client
        .get(format!("{}/healthz", server.base()))
        .header("x-request-id", "a b<script>")
        .send()
        .await
        .unwrap();
    assert_ne!(bad.headers()["x-request-id"], "a b<script>");
    let metrics = client
        .get(format!("{}/metrics", server.base()))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let rejections: f64 = metrics
        .lines()
        .find(|l| l.starts_with("solver_pool_rejections_total"))
        .and_then(|l| l.split_whitespace().last())
        .and_then(|v| v.parse().ok())
        .expect("the rejections are counted");
    assert!(rejections >= refused as f64);
    drop(sweep);
    tokio::time::sleep(Duration::from_millis(200)).await;
    let log = server.log_lines();
    let errors = log
        .iter()
        .filter(|l| l.contains("\"level\":\"ERROR\""))
        .count();
    let summaries = log.iter().filter(|l| l.contains("answering 503")).count();
    let per_request_503 = log.iter().filter(|l| l.contains("\"status\":503")).count();
    assert_eq!(errors, 0, "{} ERROR lines for {refused} refusals", errors);
    assert!(summaries <= 2, "{summaries} summary lines");
    assert_eq!(per_request_503, 0);
    assert!(
        !log.iter().any(|l| l.contains(&long_id[..1024])),
        "the long request id is not logged"
    );
}

// ---------- CORS and the metrics listener ----------

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn metrics_can_move_to_their_own_listener_and_cors_can_be_off() {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let metrics = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let (base, metrics_base) = (
        format!("http://{}", listener.local_addr().unwrap()),
        format!("http://{}", metrics.local_addr().unwrap()),
    );
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let handle = tokio::spawn(sailtrim::serve::serve_with_metrics(
        listener,
        Some(metrics),
        Config {
            metrics_on_main: false,
            cors_origins: CorsOrigins::parse("none"),
            ..config()
        },
        async move {
            let _ = rx.await;
        },
    ));
    let client = reqwest::Client::new();
    let main = client.get(format!("{base}/metrics")).send().await.unwrap();
    assert_eq!(main.status(), 404);
    let scraped = client
        .get(format!("{metrics_base}/metrics"))
        .send()
        .await
        .unwrap();
    assert_eq!(scraped.status(), 200);
    assert!(
        scraped
            .text()
            .await
            .unwrap()
            .contains("http_requests_total")
    );
    let api = client
        .get(format!("{metrics_base}/v1/examples/reference"))
        .send()
        .await
        .unwrap();
    assert_eq!(
        api.status(),
        404,
        "the metrics listener serves nothing else"
    );
    let preflight = client
        .request(reqwest::Method::OPTIONS, format!("{base}/v1/analyze"))
        .header("origin", "https://evil.example")
        .header("access-control-request-method", "POST")
        .send()
        .await
        .unwrap();
    assert!(
        preflight
            .headers()
            .get("access-control-allow-origin")
            .is_none()
    );
    let _ = tx.send(());
    handle.await.unwrap().unwrap();
}

#[test]
fn cors_settings_parse_to_any_none_or_a_list() {
    assert_eq!(CorsOrigins::parse("*"), CorsOrigins::Any);
    assert_eq!(CorsOrigins::parse(""), CorsOrigins::Any);
    assert_eq!(CorsOrigins::parse("none"), CorsOrigins::Only(vec![]));
    assert_eq!(
        CorsOrigins::parse(" https://a.example , https://b.example"),
        CorsOrigins::Only(vec!["https://a.example".into(), "https://b.example".into()])
    );
}
