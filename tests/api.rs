//! The HTTP service: in-process with `oneshot` for breadth, and end to end
//! against the real server on an ephemeral port with a real HTTP client.

use std::time::Duration;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

use sailtrim::api::{AppState, Config, app};

mod fuzz;
mod hardening;

/// An edit of the reference request.
type Edit = Box<dyn Fn(&mut Value)>;

fn config() -> Config {
    Config {
        workers: 2,
        queue: 2,
        ..Config::default()
    }
}

async fn call(config: Config, req: Request<Body>) -> (StatusCode, axum::http::HeaderMap, Vec<u8>) {
    let response = app(AppState::new(config))
        .oneshot(req)
        .await
        .expect("the router answers");
    let status = response.status();
    let headers = response.headers().clone();
    let body = response
        .into_body()
        .collect()
        .await
        .expect("a body")
        .to_bytes()
        .to_vec();
    (status, headers, body)
}

fn post(path: &str, body: &str) -> Request<Body> {
    Request::post(path)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(body.to_string()))
        .expect("a request")
}

fn get(path: &str) -> Request<Body> {
    Request::get(path).body(Body::empty()).expect("a request")
}

fn json_of(body: &[u8]) -> Value {
    serde_json::from_slice(body).expect("JSON body")
}

fn reference() -> Value {
    serde_json::to_value(sailtrim::reference::analysis_request()).expect("serialisable")
}

/// A problem body: content type, status field, and the fields RFC 9457 asks for.
fn assert_problem(
    status: StatusCode,
    headers: &axum::http::HeaderMap,
    body: &[u8],
    expected: StatusCode,
    kind: &str,
) -> Value {
    assert_eq!(status, expected, "{}", String::from_utf8_lossy(body));
    assert_eq!(
        headers
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok()),
        Some("application/problem+json")
    );
    let v = json_of(body);
    assert_eq!(v["status"], expected.as_u16());
    assert_eq!(v["type"], format!("/problems/{kind}"));
    assert!(v["title"].is_string() && v["detail"].is_string());
    v
}

/// A geometry heavy enough (≈ 2 300 panels) that a solve takes a noticeable time.
fn heavy_request() -> Value {
    let mut r = reference();
    r["sail"]["geometry"]["parametric"]["wing"]["spanwise_panels"] = json!(110);
    r["sail"]["geometry"]["parametric"]["wing"]["chordwise_panels"] = json!(20);
    r["sail"]["geometry"]["parametric"]["tail"]["spanwise_panels"] = json!(20);
    r["sail"]["geometry"]["parametric"]["tail"]["chordwise_panels"] = json!(5);
    r
}

#[tokio::test]
async fn health_and_readiness_answer() {
    let (s, _, b) = call(config(), get("/healthz")).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(json_of(&b)["status"], "ok");
    let (s, _, b) = call(config(), get("/readyz")).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(json_of(&b)["status"], "ready");
}

#[tokio::test]
async fn the_reference_example_posts_back_to_an_analysis() {
    let (s, _, example) = call(config(), get("/v1/examples/reference")).await;
    assert_eq!(s, StatusCode::OK);
    let (s, _, b) = call(
        config(),
        post("/v1/analyze", std::str::from_utf8(&example).unwrap()),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let v = json_of(&b);
    assert!(v["guidance"]["cross_wind_force_n"].as_f64().unwrap() > 50.0);
    assert_eq!(v["solver"]["converged"], true);
    assert!(v["solver"]["residual_norm"].as_f64().unwrap() <= 1e-9);
}

#[tokio::test]
async fn aero_and_estimate_answer_for_the_reference_design() {
    let vlm = serde_json::to_string(&sailtrim::reference::vlm_request()).unwrap();
    let (s, _, b) = call(config(), post("/v1/aero", &vlm)).await;
    assert_eq!(s, StatusCode::OK);
    assert!(
        json_of(&b)["derivatives"]["CL_alpha_per_rad"]
            .as_f64()
            .unwrap()
            > 4.0
    );
    let (s, _, b) = call(config(), post("/v1/estimate", &reference().to_string())).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(json_of(&b)["binding_limit"], "lift_cap");
}

#[tokio::test]
async fn the_atmosphere_endpoint_checks_its_parameter() {
    let (s, _, b) = call(config(), get("/v1/atmosphere?altitude_m=35000")).await;
    assert_eq!(s, StatusCode::OK);
    assert!((json_of(&b)["density_kg_m3"].as_f64().unwrap() / 0.0084634 - 1.0).abs() < 1e-4);
    for q in ["altitude_m=90000", "altitude_m=-1", "altitude_m=high", ""] {
        let (s, h, b) = call(config(), get(&format!("/v1/atmosphere?{q}"))).await;
        let v = assert_problem(
            s,
            &h,
            &b,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-request",
        );
        assert_eq!(v["errors"][0]["pointer"], "/altitude_m", "{q}");
    }
}

#[tokio::test]
async fn malformed_json_is_400() {
    let (s, h, b) = call(config(), post("/v1/analyze", "{\"sail\": ")).await;
    assert_problem(s, &h, &b, StatusCode::BAD_REQUEST, "malformed-json");
}

#[tokio::test]
async fn a_wrong_content_type_is_415() {
    let req = Request::post("/v1/analyze")
        .header(header::CONTENT_TYPE, "text/plain")
        .body(Body::from(reference().to_string()))
        .unwrap();
    let (s, h, b) = call(config(), req).await;
    assert_problem(
        s,
        &h,
        &b,
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
        "unsupported-media-type",
    );
}

#[tokio::test]
async fn a_body_over_the_limit_is_413() {
    let small = Config {
        max_body_bytes: 512,
        ..config()
    };
    let (s, h, b) = call(small, post("/v1/analyze", &reference().to_string())).await;
    assert_problem(s, &h, &b, StatusCode::PAYLOAD_TOO_LARGE, "body-too-large");
}

#[tokio::test]
async fn invalid_fields_are_422_with_their_json_pointers() {
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|r| r["sail"]["mass_kg"] = json!(-5.0)),
            "/sail/mass_kg",
        ),
        (
            Box::new(|r| r["sail"]["mass_kg"] = json!(0.0)),
            "/sail/mass_kg",
        ),
        (
            Box::new(|r| r["balloon"]["colour"] = json!("red")),
            "/balloon",
        ),
        (
            Box::new(|r| r["balloon"]["float_altitude_m"] = json!(90000.0)),
            "/balloon/float_altitude_m",
        ),
        (
            Box::new(|r| r["wind"]["profile"][1]["altitude_m"] = json!(1000.0)),
            "/wind/profile/1/altitude_m",
        ),
        (
            Box::new(|r| r["control"]["value"] = json!(1.7)),
            "/control/value",
        ),
        // Meaningless far above a turn: the float spacing passes 360° near 1e16.
        (
            Box::new(|r| {
                let altitude = r["wind"]["profile"][0]["altitude_m"].clone();
                r["wind"]["profile"][0] =
                    json!({"altitude_m": altitude, "speed_mps": 5.0, "direction_deg": 1e308})
            }),
            "/wind/profile/0",
        ),
        (
            Box::new(|r| r["sail"]["geometry"]["parametric"]["wing"]["tip_chord_m"] = json!(0.0)),
            "/sail/geometry/parametric/wing/tip_chord_m",
        ),
        (
            Box::new(|r| {
                r["sail"]["geometry"]["parametric"]["wing"]["spanwise_panels"] = json!(5000)
            }),
            "/sail/geometry/parametric",
        ),
        (
            Box::new(|r| r["control"]["mode"] = json!("thrust")),
            "/control/mode",
        ),
        (Box::new(|r| r["sail"]["mass_kg"] = Value::Null), ""),
    ];
    for (edit, pointer) in cases {
        let mut r = reference();
        edit(&mut r);
        let text = r.to_string().replace("null", "1e999");
        let (s, h, b) = call(config(), post("/v1/analyze", &text)).await;
        if pointer.is_empty() {
            // An overflowing literal: serde_json rejects it as a number out of range.
            assert!(
                s == StatusCode::UNPROCESSABLE_ENTITY || s == StatusCode::BAD_REQUEST,
                "{s}"
            );
            continue;
        }
        let v = assert_problem(
            s,
            &h,
            &b,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-request",
        );
        let pointers: Vec<String> = v["errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["pointer"].as_str().unwrap().to_string())
            .collect();
        assert!(
            pointers.iter().any(|p| p.starts_with(pointer)),
            "{pointer} not in {pointers:?}"
        );
    }
}

#[tokio::test]
async fn an_impossible_equilibrium_is_422_with_the_solver_diagnostics() {
    // The same wind at both altitudes: the sail never meets a relative wind.
    let mut r = reference();
    for row in r["wind"]["profile"].as_array_mut().unwrap() {
        row["east_mps"] = json!(30.0);
    }
    let (s, h, b) = call(config(), post("/v1/analyze", &r.to_string())).await;
    let v = assert_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        "no-equilibrium",
    );
    assert!(v["diagnostics"]["reason"].is_string(), "{v}");
}

#[tokio::test]
async fn unknown_routes_and_methods_are_problems() {
    let (s, h, b) = call(config(), get("/v1/nothing")).await;
    assert_problem(s, &h, &b, StatusCode::NOT_FOUND, "not-found");
    let (s, h, b) = call(config(), get("/v1/analyze")).await;
    assert_problem(
        s,
        &h,
        &b,
        StatusCode::METHOD_NOT_ALLOWED,
        "method-not-allowed",
    );
}

#[tokio::test]
async fn request_ids_are_returned_and_generated() {
    let req = Request::get("/healthz")
        .header("x-request-id", "abc-123")
        .body(Body::empty())
        .unwrap();
    let (_, h, _) = call(config(), req).await;
    assert_eq!(h.get("x-request-id").unwrap(), "abc-123");
    let (_, h, _) = call(config(), get("/healthz")).await;
    assert_eq!(h.get("x-request-id").unwrap().len(), 36);
}

#[tokio::test]
async fn cors_preflight_allows_any_origin_and_exposes_the_headers() {
    let req = Request::options("/v1/analyze")
        .header(header::ORIGIN, "https://planner.example")
        .header(header::ACCESS_CONTROL_REQUEST_METHOD, "POST")
        .header(header::ACCESS_CONTROL_REQUEST_HEADERS, "content-type")
        .body(Body::empty())
        .unwrap();
    let (s, h, _) = call(config(), req).await;
    assert!(s.is_success(), "{s}");
    assert_eq!(h.get(header::ACCESS_CONTROL_ALLOW_ORIGIN).unwrap(), "*");
    let req = Request::get("/healthz")
        .header(header::ORIGIN, "https://planner.example")
        .body(Body::empty())
        .unwrap();
    let (_, h, _) = call(config(), req).await;
    let exposed = h
        .get(header::ACCESS_CONTROL_EXPOSE_HEADERS)
        .unwrap()
        .to_str()
        .unwrap()
        .to_ascii_lowercase();
    assert!(
        exposed.contains("x-request-id") && exposed.contains("retry-after"),
        "{exposed}"
    );
    assert!(h.get(header::ACCESS_CONTROL_ALLOW_CREDENTIALS).is_none());
}

#[tokio::test]
async fn configured_origins_are_the_only_ones_allowed() {
    let c = Config {
        cors_origins: sailtrim::api::CorsOrigins::Only(vec!["https://ok.example".into()]),
        ..config()
    };
    let req = |origin: &str| {
        Request::options("/v1/analyze")
            .header(header::ORIGIN, origin)
            .header(header::ACCESS_CONTROL_REQUEST_METHOD, "POST")
            .body(Body::empty())
            .unwrap()
    };
    let (_, h, _) = call(c.clone(), req("https://ok.example")).await;
    assert_eq!(
        h.get(header::ACCESS_CONTROL_ALLOW_ORIGIN).unwrap(),
        "https://ok.example"
    );
    let (_, h, _) = call(c, req("https://evil.example")).await;
    assert!(h.get(header::ACCESS_CONTROL_ALLOW_ORIGIN).is_none());
}

#[tokio::test]
async fn responses_are_gzipped_when_asked() {
    let req = Request::get("/openapi.json")
        .header(header::ACCEPT_ENCODING, "gzip")
        .body(Body::empty())
        .unwrap();
    let (s, h, _) = call(config(), req).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(h.get(header::CONTENT_ENCODING).unwrap(), "gzip");
}

#[tokio::test]
async fn metrics_count_requests_by_route_and_status() {
    let _ = call(config(), get("/healthz")).await;
    let (s, _, b) = call(config(), get("/metrics")).await;
    assert_eq!(s, StatusCode::OK);
    let text = String::from_utf8(b).unwrap();
    assert!(
        text.contains("http_requests_total{route=\"/healthz\",method=\"GET\",status=\"200\"}"),
        "{text}"
    );
    assert!(text.contains("solver_pool_queue_depth"));
}

#[tokio::test]
async fn the_docs_page_is_served_without_the_internet() {
    let (s, _, b) = call(config(), get("/docs/")).await;
    assert_eq!(s, StatusCode::OK);
    assert!(String::from_utf8_lossy(&b).contains("swagger"));
    let (s, _, b) = call(config(), get("/docs/swagger-ui-bundle.js")).await;
    assert_eq!(s, StatusCode::OK);
    assert!(b.len() > 100_000, "the vendored bundle is served");
}

#[tokio::test]
async fn the_explorer_page_and_its_assets_are_served_with_their_content_types() {
    let (s, h, b) = call(config(), get("/")).await;
    assert_eq!(s, StatusCode::OK);
    let header = |h: &axum::http::HeaderMap, name: header::HeaderName| {
        h.get(name)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string()
    };
    assert_eq!(header(&h, header::CONTENT_TYPE), "text/html; charset=utf-8");
    assert!(header(&h, header::CONTENT_SECURITY_POLICY).contains("connect-src 'self'"));
    let page = String::from_utf8(b).expect("UTF-8 HTML");
    // Every asset the page names is served from the binary, with its type.
    let mut named = Vec::new();
    for attr in ["src=\"", "href=\""] {
        for (i, _) in page.match_indices(attr) {
            let rest = &page[i + attr.len()..];
            let url = &rest[..rest.find('"').expect("a closed attribute")];
            if url.starts_with("/explorer/") && !named.contains(&url.to_string()) {
                named.push(url.to_string());
            }
        }
    }
    named.sort();
    assert_eq!(
        named,
        [
            "/explorer/app.js",
            "/explorer/charts.js",
            "/explorer/icon.svg",
            "/explorer/style.css"
        ]
    );
    for (path, content_type) in [
        ("/explorer/app.js", "text/javascript; charset=utf-8"),
        ("/explorer/charts.js", "text/javascript; charset=utf-8"),
        ("/explorer/style.css", "text/css; charset=utf-8"),
        ("/explorer/icon.svg", "image/svg+xml"),
    ] {
        let (s, h, b) = call(config(), get(path)).await;
        assert_eq!(s, StatusCode::OK, "{path}");
        assert_eq!(header(&h, header::CONTENT_TYPE), content_type, "{path}");
        assert_eq!(header(&h, header::X_CONTENT_TYPE_OPTIONS), "nosniff");
        assert_eq!(header(&h, header::CACHE_CONTROL), "no-cache", "{path}");
        assert!(b.len() > 100, "{path} has content");
        // An unchanged asset revalidates to a 304 without a body.
        let etag = header(&h, header::ETAG);
        assert!(etag.starts_with('"') && etag.len() == 18, "{path}: {etag}");
        let again = Request::get(path)
            .header(header::IF_NONE_MATCH, &etag)
            .body(Body::empty())
            .expect("a request");
        let (s, _, b) = call(config(), again).await;
        assert_eq!(s, StatusCode::NOT_MODIFIED, "{path}");
        assert!(b.is_empty());
    }
    let (s, _, _) = call(config(), get("/explorer/missing.js")).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
}

#[test]
fn the_committed_openapi_document_is_the_generated_one() {
    let committed = include_str!("../openapi/openapi.json");
    let generated = sailtrim::api::openapi::document_json();
    assert!(
        committed == generated,
        "openapi/openapi.json is stale: regenerate it with `cargo run --bin openapi`"
    );
    let v: Value = serde_json::from_str(committed).unwrap();
    assert_eq!(v["openapi"], "3.1.0");
    assert!(
        v["paths"]["/v1/analyze"]["post"]["requestBody"]["content"]["application/json"]["example"]
            ["sail"]
            .is_object()
    );
}

/// Every `$ref` under `node` (recursively), with the JSON pointer of where it is.
fn refs<'a>(node: &'a Value, at: &str, out: &mut Vec<(String, &'a str)>) {
    match node {
        Value::Object(m) => {
            for (k, v) in m {
                match (k.as_str(), v) {
                    ("$ref", Value::String(target)) => out.push((at.to_string(), target.as_str())),
                    _ => refs(
                        v,
                        &format!("{at}/{}", k.replace('~', "~0").replace('/', "~1")),
                        out,
                    ),
                }
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                refs(v, &format!("{at}/{i}"), out);
            }
        }
        _ => {}
    }
}

/// The `$ref`s of `doc` that do not name something under its `components`
/// (a reference outside the document, or to a component it lacks).
fn dangling_refs(doc: &Value) -> Vec<String> {
    let mut all = Vec::new();
    refs(doc, "", &mut all);
    all.into_iter()
        .filter(|(_, target)| {
            !(target.starts_with("#/components/")
                && target
                    .strip_prefix('#')
                    .and_then(|pointer| doc.pointer(pointer))
                    .is_some())
        })
        .map(|(at, target)| format!("{at} -> {target}"))
        .collect()
}

#[test]
fn every_ref_of_the_contract_names_one_of_its_components() {
    for (name, text) in [
        (
            "the committed document",
            include_str!("../openapi/openapi.json").to_string(),
        ),
        (
            "the generated document",
            sailtrim::api::openapi::document_json(),
        ),
    ] {
        let doc: Value = serde_json::from_str(&text).expect("JSON");
        let dangling = dangling_refs(&doc);
        assert!(
            dangling.is_empty(),
            "{name} refers to what it does not define: {dangling:#?}"
        );
    }
    // The walk itself finds what it should: a reference to a missing schema.
    let broken = json!({
        "paths": {"/x": {"get": {"parameters": [{"schema": {"$ref": "#/components/schemas/Missing"}}]}}},
        "components": {"schemas": {"Here": {"type": "string"}}},
        "other": {"$ref": "#/components/schemas/Here"},
    });
    assert_eq!(
        dangling_refs(&broken),
        ["/paths/~1x/get/parameters/0/schema -> #/components/schemas/Missing"]
    );
}

/// Every property of `schema` (recursively) that has neither a description
/// nor a `$ref` (whose schema documents itself), by path.
fn undocumented(schema: &Value, path: &str, out: &mut Vec<String>) {
    match schema {
        Value::Object(m) => {
            if let Some(Value::Object(props)) = m.get("properties") {
                for (name, p) in props {
                    let described =
                        |v: &Value| v.get("description").is_some() || v.get("$ref").is_some();
                    let documented = described(p)
                        || p.get("oneOf")
                            .and_then(Value::as_array)
                            .is_some_and(|alts| alts.iter().any(described));
                    if !documented {
                        out.push(format!("{path}.{name}"));
                    }
                }
            }
            for (k, v) in m {
                let next = if k == "properties" {
                    path.to_string()
                } else {
                    format!("{path}/{k}")
                };
                undocumented(v, &next, out);
            }
        }
        Value::Array(items) => items.iter().for_each(|v| undocumented(v, path, out)),
        _ => {}
    }
}

#[test]
fn every_property_of_the_contract_is_described_and_no_schema_is_named_after_its_rust_type() {
    let v: Value = serde_json::from_str(&sailtrim::api::openapi::document_json()).unwrap();
    let schemas = v["components"]["schemas"].as_object().expect("schemas");
    let mut missing = Vec::new();
    for (name, schema) in schemas {
        undocumented(schema, name, &mut missing);
    }
    assert!(
        missing.is_empty(),
        "properties without a description: {missing:#?}"
    );
    let internal: Vec<&String> = schemas.keys().filter(|k| k.ends_with("Dto")).collect();
    assert!(
        internal.is_empty(),
        "schemas named after their Rust type: {internal:?}"
    );
}

// ---------- end to end, over a real socket ----------

struct Server {
    base: String,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    handle: tokio::task::JoinHandle<()>,
}

async fn start(config: Config) -> Server {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let base = format!("http://{}", listener.local_addr().unwrap());
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let handle = tokio::spawn(async move {
        sailtrim::serve::serve_on(listener, config, async move {
            let _ = rx.await;
        })
        .await
        .expect("the server runs");
    });
    Server {
        base,
        stop: Some(tx),
        handle,
    }
}

const NDJSON: &str = "application/x-ndjson";

impl Server {
    /// POSTs `body` as JSON to `path`, with `accept` when given.
    async fn post(
        &self,
        client: &reqwest::Client,
        path: &str,
        body: &Value,
        accept: Option<&str>,
    ) -> reqwest::Response {
        let mut request = client.post(format!("{}{path}", self.base)).json(body);
        if let Some(a) = accept {
            request = request.header("accept", a);
        }
        request.send().await.expect("the server answers")
    }

    async fn stop(mut self) {
        if let Some(tx) = self.stop.take() {
            let _ = tx.send(());
        }
        let _ = tokio::time::timeout(Duration::from_secs(30), self.handle).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_reference_design_over_http_equals_the_cli_answer() {
    let server = start(config()).await;
    let client = reqwest::Client::new();
    let http: Value = server
        .post(&client, "/v1/analyze", &reference(), None)
        .await
        .json()
        .await
        .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sailtrim"))
        .arg("analyze")
        .output()
        .unwrap();
    assert!(out.status.success());
    let cli: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(http, cli);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn overload_gives_fast_503s_with_retry_after_and_nothing_else() {
    let server = start(Config {
        workers: 1,
        queue: 1,
        // Admission is under test, not the deadline, which now stops the
        // lattice build too: a loaded machine must not turn a 200 into a 504.
        deadline_s: 120.0,
        ..Config::default()
    })
    .await;
    let client = reqwest::Client::new();
    let body = heavy_request();
    let mut tasks = Vec::new();
    for _ in 0..8 {
        let (client, url, body) = (
            client.clone(),
            format!("{}/v1/analyze", server.base),
            body.clone(),
        );
        tasks.push(tokio::spawn(async move {
            let start = std::time::Instant::now();
            let r = client.post(url).json(&body).send().await.unwrap();
            let retry = r
                .headers()
                .get("retry-after")
                .map(|v| v.to_str().unwrap().to_string());
            (r.status().as_u16(), retry, start.elapsed())
        }));
    }
    let mut ok = 0;
    let mut rejected = 0;
    for t in tasks {
        let (status, retry, elapsed) = t.await.unwrap();
        match status {
            200 => ok += 1,
            503 => {
                rejected += 1;
                assert_eq!(retry.as_deref(), Some("1"));
                assert!(
                    elapsed < Duration::from_secs(2),
                    "a 503 must be immediate, took {elapsed:?}"
                );
            }
            other => panic!("unexpected status {other}"),
        }
    }
    assert!(ok >= 1 && rejected >= 1, "ok {ok}, rejected {rejected}");
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_deadline_that_expires_stops_the_work_with_a_problem() {
    let server = start(Config {
        deadline_s: 0.01,
        ..config()
    })
    .await;
    let r = server
        .post(
            &reqwest::Client::new(),
            "/v1/analyze",
            &heavy_request(),
            None,
        )
        .await;
    assert_eq!(r.status().as_u16(), 504);
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["type"], "/problems/deadline-exceeded");
    server.stop().await;
}

/// The reference design on the service's largest lattice: 4 000 panels,
/// whose kernels and LU take seconds (issue 11, item 5).
fn largest_request() -> Value {
    let mut r = reference();
    r["sail"]["geometry"]["parametric"]["wing"]["spanwise_panels"] = json!(150);
    r["sail"]["geometry"]["parametric"]["wing"]["chordwise_panels"] = json!(20);
    r["sail"]["geometry"]["parametric"]["tail"]["spanwise_panels"] = json!(50);
    r["sail"]["geometry"]["parametric"]["tail"]["chordwise_panels"] = json!(20);
    r
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_short_deadline_stops_the_lattice_build_on_every_endpoint() {
    let server = start(Config {
        deadline_s: 0.05,
        ..config()
    })
    .await;
    let client = reqwest::Client::new();
    let analysis = largest_request();
    let aero = json!({
        "geometry": analysis["sail"]["geometry"],
        "condition": {"alpha_deg": 4.0},
    });
    // The simulation's lattice is built under the same budget (it was once
    // built unlimited, and the deadline looked at only after the work).
    let simulate = json!({
        "analysis": analysis,
        "perturbation": {"mode": 0, "amplitude_deg": 0.1},
        "duration_s": 20.0,
        "time_step_s": 0.01,
        "output_interval_s": 0.5,
    });
    for (path, body) in [
        ("/v1/analyze", &analysis),
        ("/v1/estimate", &analysis),
        ("/v1/aero", &aero),
        ("/v1/simulate", &simulate),
    ] {
        let start = std::time::Instant::now();
        let r = server.post(&client, path, body, None).await;
        let elapsed = start.elapsed();
        let status = r.status().as_u16();
        let v: Value = r.json().await.unwrap();
        assert_eq!(status, 504, "{path}: {v}");
        assert_eq!(v["type"], "/problems/deadline-exceeded", "{path}");
        // Before the first look at the clock comes the 128 MB influence
        // matrix's allocation; without the checks this took 15 s on the
        // loaded 2-core machine (1.7 s with them).
        assert!(
            elapsed < Duration::from_secs(3),
            "{path} answered after {elapsed:?}, its deadline was 0.05 s"
        );
    }
    // A sweep point's deadline stops its build too, and the next point of
    // the same geometry is not handed the stopped build.
    let sweep = json!({
        "base": analysis,
        "grid": [{"pointer": "/sail/mass_kg", "values": [10.0, 12.0]}],
        "output": "summary"
    });
    let start = std::time::Instant::now();
    let r = server.post(&client, "/v1/sweep", &sweep, None).await;
    let elapsed = start.elapsed();
    assert_eq!(r.status().as_u16(), 200);
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["failed"], 2, "{v}");
    for p in v["results"].as_array().unwrap() {
        assert_eq!(p["error"]["type"], "/problems/deadline-exceeded", "{p}");
    }
    assert!(
        elapsed < Duration::from_secs(4),
        "the sweep answered after {elapsed:?}, its points' deadline was 0.05 s"
    );
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn graceful_shutdown_finishes_the_request_in_flight() {
    let mut server = start(config()).await;
    let client = reqwest::Client::new();
    let url = format!("{}/v1/analyze", server.base);
    let body = heavy_request();
    let in_flight = tokio::spawn(async move {
        client
            .post(url)
            .json(&body)
            .send()
            .await
            .map(|r| r.status().as_u16())
    });
    tokio::time::sleep(Duration::from_millis(100)).await;
    if let Some(tx) = server.stop.take() {
        let _ = tx.send(());
    }
    let status = in_flight
        .await
        .unwrap()
        .expect("the request in flight is answered");
    assert_eq!(status, 200);
    tokio::time::timeout(Duration::from_secs(30), server.handle)
        .await
        .expect("the server stops after draining")
        .unwrap();
}

#[tokio::test]
async fn a_tether_with_mass_and_drag_is_reported_with_the_guidance_it_costs() {
    let mut r = reference();
    r["tether"]["linear_density_kg_m"] = json!(0.0015);
    r["tether"]["diameter_m"] = json!(0.0015);
    r["tether"]["compare_massless"] = json!(true);
    let (s, _, b) = call(config(), post("/v1/analyze", &r.to_string())).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let v = json_of(&b);
    let t = &v["tether"];
    assert_eq!(t["shape"].as_array().unwrap().len(), 11);
    assert!(t["top_tension_magnitude_n"].as_f64() > t["bottom_tension_magnitude_n"].as_f64());
    // 15 km of 1.5 g/m weighs about 220 N.
    assert!((t["weight_n"].as_f64().unwrap() - 219.0).abs() < 5.0);
    assert!(t["guidance_lost_n"].as_f64().unwrap() > 0.0);
    // The shape ends at the balloon.
    let top = &t["shape"][10];
    assert!(
        (top["altitude_m"].as_f64().unwrap() - v["state"]["balloon_altitude_m"].as_f64().unwrap())
            .abs()
            < 1e-3
    );
    assert!(top["cross_wind_offset_m"].as_f64().unwrap().abs() < 1e-6);
    // Without mass and drag, no tether report.
    let (_, _, b) = call(config(), post("/v1/analyze", &reference().to_string())).await;
    assert!(json_of(&b).get("tether").is_none());
}

// ---------- sweeps ----------

/// A sweep that factors a new lattice at every point (the wing's span
/// changes), so that each point costs a full analysis.
fn geometry_sweep(points: usize) -> Value {
    let spans: Vec<f64> = (0..points).map(|i| 7.0 + 0.01 * i as f64).collect();
    json!({
        "base": reference(),
        "grid": [{"pointer": "/sail/geometry/parametric/wing/span_m", "values": spans}],
        "output": "summary"
    })
}

#[tokio::test]
async fn a_sweep_answers_every_point_in_input_order() {
    let body = json!({
        "base": reference(),
        "grid": [
            {"pointer": "/sail/mass_kg", "values": [10.0, 50.0]},
            {"pointer": "/control/value", "values": [0.4, 0.8, 1.4]}
        ],
        "output": "summary"
    });
    let (s, _, b) = call(config(), post("/v1/sweep", &body.to_string())).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let v = json_of(&b);
    assert_eq!(v["points"], 6);
    assert_eq!(v["failed"], 2, "CL 1.4 is beyond CL_max for both masses");
    let results = v["results"].as_array().unwrap();
    for (i, r) in results.iter().enumerate() {
        assert_eq!(r["index"], i);
    }
    assert_eq!(results[1]["coordinates"]["/sail/mass_kg"], 10.0);
    assert_eq!(results[4]["coordinates"]["/control/value"], 0.8);
    assert!(
        results[4]["summary"]["cross_wind_drift_mps"]
            .as_f64()
            .unwrap()
            > 2.0
    );
    assert_eq!(results[5]["error"]["type"], "/problems/invalid-request");
    assert_eq!(
        results[5]["error"]["errors"][0]["pointer"],
        "/control/value"
    );
}

#[tokio::test]
async fn an_invalid_sweep_is_422_with_the_pointer() {
    let body = json!({"base": reference(), "grid": [{"pointer": "/nope", "values": [1]}]});
    let (s, h, b) = call(config(), post("/v1/sweep", &body.to_string())).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(h[header::CONTENT_TYPE], "application/problem+json");
    assert_eq!(json_of(&b)["errors"][0]["pointer"], "/grid/0/pointer");
    let small = Config {
        max_sweep_points: 3,
        ..config()
    };
    let (s, _, b) = call(small, post("/v1/sweep", &geometry_sweep(4).to_string())).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(
        json_of(&b)["errors"][0]["message"]
            .as_str()
            .unwrap()
            .contains("1–3 points")
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_streamed_sweep_sends_each_point_as_it_finishes() {
    let server = start(config()).await;
    let started = std::time::Instant::now();
    let mut r = reqwest::Client::new()
        .post(format!("{}/v1/sweep", server.base))
        .header("accept", "application/x-ndjson")
        .header("accept-encoding", "gzip")
        .json(&geometry_sweep(24))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    assert_eq!(r.headers()["content-type"], "application/x-ndjson");
    assert!(
        r.headers().get("content-encoding").is_none(),
        "a stream is not gzipped"
    );
    let mut text = String::new();
    let mut first = None;
    while let Some(chunk) = r.chunk().await.unwrap() {
        first.get_or_insert(started.elapsed());
        text.push_str(std::str::from_utf8(&chunk).unwrap());
    }
    let total = started.elapsed();
    let first = first.unwrap();
    assert!(
        first < total / 2,
        "the first line came after {first:?} of {total:?}"
    );
    let mut seen: Vec<u64> = text
        .lines()
        .map(|l| {
            let v: Value = serde_json::from_str(l).expect("one JSON object per line");
            assert!(v["summary"]["CL"].as_f64().is_some(), "{l}");
            v["index"].as_u64().unwrap()
        })
        .collect();
    seen.sort_unstable();
    assert_eq!(seen, (0..24).collect::<Vec<u64>>());
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn single_analyses_are_served_between_the_points_of_a_sweep() {
    let server = start(Config {
        workers: 1,
        queue: 2,
        ..Config::default()
    })
    .await;
    let client = reqwest::Client::new();
    let sweep = tokio::spawn({
        let (client, url) = (client.clone(), format!("{}/v1/sweep", server.base));
        async move {
            client
                .post(url)
                .json(&geometry_sweep(60))
                .send()
                .await
                .unwrap()
                .json::<Value>()
                .await
                .unwrap()
        }
    });
    tokio::time::sleep(Duration::from_millis(100)).await;
    let r = server
        .post(&client, "/v1/analyze", &reference(), None)
        .await;
    assert_eq!(r.status(), 200);
    assert!(
        !sweep.is_finished(),
        "the analysis did not wait for the sweep"
    );
    let done = sweep.await.unwrap();
    assert_eq!(done["succeeded"], 60);
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_that_leaves_cancels_its_sweep() {
    let server = start(Config {
        workers: 1,
        queue: 0,
        ..Config::default()
    })
    .await;
    let client = reqwest::Client::new();
    let mut r = server
        .post(&client, "/v1/sweep", &geometry_sweep(2000), Some(NDJSON))
        .await;
    assert_eq!(r.status(), 200);
    let _ = r.chunk().await.unwrap();
    // While the sweep holds the only slot, analyses are refused.
    let busy = server
        .post(&client, "/v1/analyze", &reference(), None)
        .await;
    assert_eq!(busy.status(), 503);
    drop(r);
    // Once the server notices, the slot frees within a point or two.
    let deadline = std::time::Instant::now() + Duration::from_secs(10);
    loop {
        let s = server
            .post(&client, "/v1/analyze", &reference(), None)
            .await
            .status();
        if s == 200 {
            break;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "the sweep kept running"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    server.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn shutdown_ends_a_long_sweep_with_the_points_not_started_refused() {
    let server = start(config()).await;
    let mut r = server
        .post(
            &reqwest::Client::new(),
            "/v1/sweep",
            &geometry_sweep(400),
            Some(NDJSON),
        )
        .await;
    let mut text = String::from_utf8(r.chunk().await.unwrap().unwrap().to_vec()).unwrap();
    let stopping = std::time::Instant::now();
    let stop = tokio::spawn(server.stop());
    while let Some(chunk) = r.chunk().await.unwrap() {
        text.push_str(std::str::from_utf8(&chunk).unwrap());
    }
    stop.await.unwrap();
    let drained = stopping.elapsed();
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 400, "every point is answered");
    let refused = lines
        .iter()
        .filter(|l| l["error"]["type"] == "/problems/shutting-down")
        .count();
    assert!(refused > 100, "{refused} refused");
    assert!(
        drained < Duration::from_secs(2),
        "the drain took {drained:?}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_second_sweep_is_refused_while_single_analyses_still_get_through() {
    let server = start(config()).await;
    let client = reqwest::Client::new();
    let mut first = server
        .post(&client, "/v1/sweep", &geometry_sweep(300), Some(NDJSON))
        .await;
    assert_eq!(first.status(), 200);
    let _ = first.chunk().await.unwrap();
    // The first sweep holds one unit per worker; the queue stays for single requests.
    let second = server
        .post(&client, "/v1/sweep", &geometry_sweep(4), None)
        .await;
    assert_eq!(second.status(), 503);
    for _ in 0..2 {
        let r = server
            .post(&client, "/v1/analyze", &reference(), None)
            .await;
        assert_eq!(r.status(), 200);
    }
    drop(first);
    server.stop().await;
}

// ---------------------------------------------------------------------------
// Issue 12: AVL files with their airfoil files, warnings, AVL's ST listing
// ---------------------------------------------------------------------------

fn avl_data(path: &str) -> String {
    let full = format!(
        "{}/crates/sailtrim-physics/tests/data/avl/{path}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"))
}

/// The airfoil files the glider's AFILE lines name, by name.
fn glider_airfoils() -> Value {
    json!({
        "naca2412.dat": avl_data("issue12/naca2412.dat"),
        "naca6409_plain.dat": avl_data("issue12/naca6409_plain.dat"),
        "naca4415_clockwise.dat": avl_data("issue12/naca4415_clockwise.dat"),
        "fuselage.dat": avl_data("issue12/fuselage.dat"),
    })
}

fn glider_request(airfoils: Value) -> Value {
    json!({
        "geometry": {"avl": avl_data("issue12/a1_glider.avl"), "airfoils": airfoils},
        "condition": {"alpha_deg": 0.0}
    })
}

/// The glider with these airfoil files over `/v1/aero`: a 422, its problem.
async fn glider_refused(airfoils: Value) -> Value {
    let (status, _, body) = call(
        config(),
        post("/v1/aero", &glider_request(airfoils).to_string()),
    )
    .await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    json_of(&body)
}

/// AVL 3.52's run of `name` at its first α (bodies included).
fn avl_reference_run(name: &str) -> Value {
    let refs: Value = serde_json::from_str(&avl_data("issue12/reference.json")).unwrap();
    refs["cases"][name]["runs"][0].clone()
}

#[tokio::test]
async fn an_avl_aircraft_with_airfoil_files_gives_avls_numbers_over_the_api_with_its_warnings() {
    let (status, _, body) = call(
        config(),
        post("/v1/aero", &glider_request(glider_airfoils()).to_string()),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{}", String::from_utf8_lossy(&body));
    let v = json_of(&body);
    let avl = avl_reference_run("a1_glider.avl");
    assert_eq!(avl["alpha_deg"], 0.0);
    let cref = 0.36;
    let per_deg = [
        ("CL_flap_per_deg", "CL_dflap"),
        ("Cm_flap_per_deg", "Cm_dflap"),
        ("CL_elevator_per_deg", "CL_delevator"),
        ("Cm_elevator_per_deg", "Cm_delevator"),
        ("Cl_aileron_per_deg", "Cl_daileron"),
        ("Cn_rudder_per_deg", "Cn_drudder"),
    ];
    let mut rows = vec![
        (
            "CL",
            v["coefficients"]["CL"].clone(),
            avl["CL"].clone(),
            1e-2,
        ),
        (
            "CDi",
            v["coefficients"]["CDi"].clone(),
            avl["CDff"].clone(),
            1e-4,
        ),
        (
            "Cm",
            v["coefficients"]["Cm"].clone(),
            avl["Cm"].clone(),
            1e-2,
        ),
        (
            "CL_alpha",
            v["derivatives"]["CL_alpha_per_rad"].clone(),
            avl["CL_alpha"].clone(),
            1e-2,
        ),
        (
            "Cm_alpha",
            v["derivatives"]["Cm_alpha_per_rad"].clone(),
            avl["Cm_alpha"].clone(),
            1e-2,
        ),
        (
            "x_np / Cref",
            json!(v["neutral_point_x_m"].as_f64().unwrap() / cref),
            json!(avl["x_np"].as_f64().unwrap() / cref),
            1.0,
        ),
    ];
    for (ours, theirs) in per_deg {
        rows.push((
            ours,
            v["derivatives"][ours].clone(),
            avl["control_derivatives_per_deg"][theirs].clone(),
            1e-4,
        ));
    }
    for (q, ours, theirs, scale) in rows {
        let (s, a) = (ours.as_f64().unwrap(), theirs.as_f64().unwrap());
        let rel = (s - a).abs() / a.abs().max(scale);
        assert!(
            rel <= 1e-4,
            "{q}: sailtrim {s}, AVL 3.52 {a}, relative {rel:.1e}"
        );
    }
    // CD: the Trefftz-plane drag, the header's CDp (AVL's CDv here) and the
    // body's drag; AVL's own CDtot holds its near-field induced drag instead.
    let c = &v["coefficients"];
    let near_field = c["CD"].as_f64().unwrap() - c["CDi"].as_f64().unwrap()
        + c["CDi_near_field"].as_f64().unwrap();
    let avl_cd = avl["CD"].as_f64().unwrap();
    assert!(
        (near_field - avl_cd).abs() <= 1e-4 * avl_cd,
        "CD (near field) {near_field} vs {avl_cd}"
    );

    // The fuselage is modelled as AVL's slender body, and the answer says
    // so, by line.
    let warnings = v["warnings"].as_array().expect("warnings");
    let body_line = avl_data("issue12/a1_glider.avl")
        .lines()
        .position(|l| l.trim() == "BODY")
        .unwrap()
        + 1;
    let body: Vec<&Value> = warnings.iter().filter(|w| w["keyword"] == "BODY").collect();
    assert_eq!(body.len(), 1, "{warnings:?}");
    assert_eq!(body[0]["pointer"], "/geometry/avl");
    assert_eq!(body[0]["avl_line"], body_line);
    assert!(
        body[0]["message"]
            .as_str()
            .unwrap()
            .contains("slender body"),
        "{}",
        body[0]
    );

    // Without the body's file: a 422 at its entry of `airfoils`, naming the
    // BFILE line.
    let mut airfoils = glider_airfoils();
    airfoils.as_object_mut().unwrap().remove("fuselage.dat");
    let v = glider_refused(airfoils).await;
    let error = &v["errors"][0];
    assert_eq!(error["pointer"], "/geometry/airfoils/fuselage.dat", "{v}");
    let message = error["message"].as_str().unwrap();
    assert!(message.contains("BFILE \"fuselage.dat\""), "{message}");
}

#[tokio::test]
async fn a_missing_airfoil_file_is_422_naming_the_afile_line_and_the_file() {
    let mut airfoils = glider_airfoils();
    airfoils
        .as_object_mut()
        .unwrap()
        .remove("naca6409_plain.dat");
    let (status, headers, body) = call(
        config(),
        post("/v1/aero", &glider_request(airfoils).to_string()),
    )
    .await;
    let v = assert_problem(
        status,
        &headers,
        &body,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid-request",
    );
    let text = avl_data("issue12/a1_glider.avl");
    let line = text
        .lines()
        .position(|l| l.trim() == "naca6409_plain.dat")
        .unwrap()
        + 1;
    let e = &v["errors"][0];
    assert_eq!(e["pointer"], "/geometry/airfoils/naca6409_plain.dat", "{v}");
    let message = e["message"].as_str().unwrap();
    assert!(message.contains(&format!("line {line}")), "{message}");
    assert!(
        message.contains("AFILE \"naca6409_plain.dat\""),
        "{message}"
    );

    // Airfoil text that is not an airfoil: the same place, with the reason.
    let mut airfoils = glider_airfoils();
    airfoils["naca2412.dat"] = json!("not an airfoil\n");
    let v = glider_refused(airfoils).await;
    assert_eq!(
        v["errors"][0]["pointer"], "/geometry/airfoils/naca2412.dat",
        "{v}"
    );

    // Airfoil files belong to an AVL geometry.
    let mut r = reference();
    r["sail"]["geometry"]["airfoils"] = glider_airfoils();
    let (status, _, body) = call(config(), post("/v1/analyze", &r.to_string())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(
        json_of(&body)["errors"][0]["pointer"],
        "/sail/geometry/airfoils"
    );
}

/// The reference design on `sail_reference.avl` (the same sail as an AVL
/// file) at α = 4°, where AVL's ST listing was written.
fn avl_sail_request() -> Value {
    let mut r = reference();
    r["sail"]["geometry"] = json!({"avl": avl_data("sail_reference.avl")});
    r["sail"]["center_of_mass_m"] = json!([0.462, 4.8, 0.0]);
    r["control"] = json!({"mode": "alpha", "value": 4.0});
    r
}

/// AVL's `LTRFORCE` as a switch on the wire: the sail's file in `/v1/aero`
/// gives AVL 3.52's derivatives with the trailing-leg forces off (AVL 3.52's
/// default, and sailtrim's) and on (`trailing_leg_forces: true`), from the
/// committed optvl runs of `reference.json`; `/v1/analyze` takes it as
/// `aero_model.trailing_leg_forces`.
#[tokio::test]
async fn the_trailing_leg_switch_gives_avls_ltrforce_derivatives_over_the_api() {
    let refs: Value = serde_json::from_str(&avl_data("reference.json")).unwrap();
    let run = &refs["sail_reference"]["runs"][0];
    assert_eq!(run["alpha_deg"], 0.0);
    assert_eq!(run["elevator_deg"], 0.0);
    // At α = 0 the stability axes are the body axes; the α and β
    // derivatives of Cl and Cn in AVL's stability axes also turn with α, so
    // only those that do not are compared.
    let names = [
        ("CY_alpha_per_rad", "CY_alpha"),
        ("CL_beta_per_rad", "CL_beta"),
        ("Cl_beta_per_rad", "Cl_beta"),
        ("Cm_beta_per_rad", "Cm_beta"),
        ("CY_p", "CY_p"),
        ("Cn_p", "Cn_p"),
        ("CY_q", "CY_q"),
        ("Cn_q", "Cn_q"),
        ("Cl_r", "Cl_r"),
        ("Cm_r", "Cm_r"),
        ("CL_r", "CL_r"),
    ];
    let mut moved = 0;
    for legs in [false, true] {
        let mut request = json!({
            "geometry": {"avl": avl_data("sail_reference.avl")},
            "condition": {"alpha_deg": 0.0},
        });
        if legs {
            request["trailing_leg_forces"] = json!(true);
        }
        let (status, _, body) = call(config(), post("/v1/aero", &request.to_string())).await;
        assert_eq!(status, StatusCode::OK, "{}", String::from_utf8_lossy(&body));
        let v = json_of(&body);
        assert_eq!(v["trailing_leg_forces"], json!(legs));
        let avl = if legs {
            &run["trailing_leg_forces"]["stability_derivatives"]
        } else {
            &run["stability_derivatives"]
        };
        for (ours, theirs) in names {
            let (a, b) = (
                v["derivatives"][ours].as_f64().unwrap(),
                avl[theirs].as_f64().unwrap(),
            );
            assert!(
                (a - b).abs() <= 1e-4 * b.abs().max(1e-3),
                "legs {legs}: {ours} {a} vs AVL's {theirs} {b}"
            );
            let other = if legs {
                &run["stability_derivatives"][theirs]
            } else {
                &run["trailing_leg_forces"]["stability_derivatives"][theirs]
            };
            if legs && (b - other.as_f64().unwrap()).abs() > 1e-3 * b.abs() {
                moved += 1;
            }
        }
    }
    assert!(moved >= 8, "the switch moves most of these: {moved}");

    // The analysis takes it in its aero model, and only for the lattice.
    let mut on = avl_sail_request();
    on["aero_model"] = json!({"trailing_leg_forces": true});
    let (s_on, _, b_on) = call(config(), post("/v1/analyze", &on.to_string())).await;
    let (s_off, _, b_off) = call(
        config(),
        post("/v1/analyze", &avl_sail_request().to_string()),
    )
    .await;
    assert_eq!(s_on, StatusCode::OK, "{}", String::from_utf8_lossy(&b_on));
    assert_eq!(s_off, StatusCode::OK);
    let cy_p = |b: &[u8]| json_of(b)["aero"]["derivatives"]["CY_p"].as_f64().unwrap();
    assert!(
        cy_p(&b_on) > 5.0 * cy_p(&b_off),
        "CY_p with the legs {} vs without {}",
        cy_p(&b_on),
        cy_p(&b_off)
    );
    let mut table = on.clone();
    table["aero_model"] = json!({
        "model": "derivatives",
        "trailing_leg_forces": true,
        "derivatives_avl_st": avl_data("sail_reference_alpha4.st"),
    });
    let (status, _, body) = call(config(), post("/v1/analyze", &table.to_string())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(
        json_of(&body)["errors"][0]["pointer"],
        "/aero_model/trailing_leg_forces"
    );
}

#[tokio::test]
async fn avls_st_listing_as_the_aero_model_gives_the_lattices_equilibrium_with_a_warning() {
    let lattice = avl_sail_request();
    let mut st = avl_sail_request();
    st["aero_model"] = json!({
        "model": "derivatives",
        "derivatives_avl_st": avl_data("sail_reference_alpha4.st"),
    });
    let (s1, _, b1) = call(config(), post("/v1/analyze", &lattice.to_string())).await;
    let (s2, _, b2) = call(config(), post("/v1/analyze", &st.to_string())).await;
    assert_eq!(s1, StatusCode::OK, "{}", String::from_utf8_lossy(&b1));
    assert_eq!(s2, StatusCode::OK, "{}", String::from_utf8_lossy(&b2));
    let (l, m) = (json_of(&b1), json_of(&b2));
    // Independent models of one sail: the lattice, and AVL's derivatives of
    // it in stability axes. What is left is AVL's linearisation (the trim has
    // δe ≈ −4.7° and β ≈ 0.5° where the listing is for δe = β = 0).
    for (what, tol) in [("theta_x_deg", 1e-3), ("elevator_deg", 2e-3)] {
        let (a, b) = (
            m["trim"][what].as_f64().unwrap(),
            l["trim"][what].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= tol * b.abs(),
            "{what}: ST {a} vs lattice {b}"
        );
    }
    assert_eq!(
        l["warnings"],
        json!([]),
        "the AVL file has nothing approximated"
    );
    let w = m["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0]["pointer"], "/aero_model/derivatives_avl_st");
    assert!(w[0]["message"].as_str().unwrap().contains("linearisation"));

    // A control the listing does not have, and a listing cut short.
    let mut bad = st.clone();
    bad["sail"]["elevator_control"] = json!("rudder");
    let (status, _, body) = call(config(), post("/v1/analyze", &bad.to_string())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    let v = json_of(&body);
    assert_eq!(v["errors"][0]["pointer"], "/sail/elevator_control", "{v}");
    let mut cut = st.clone();
    let text = avl_data("sail_reference_alpha4.st");
    cut["aero_model"]["derivatives_avl_st"] = json!(text[..text.len() / 3]);
    let (status, _, body) = call(config(), post("/v1/analyze", &cut.to_string())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    let v = json_of(&body);
    assert_eq!(
        v["errors"][0]["pointer"], "/aero_model/derivatives_avl_st",
        "{v}"
    );
    // Both forms of the derivatives at once.
    let mut both = st.clone();
    both["aero_model"]["derivatives"] = json!({
        "reference_area_m2": 10.4, "reference_chord_m": 1.3, "reference_span_m": 8.0,
        "CL_alpha_per_rad": 5.0, "Cm_alpha_per_rad": -1.0
    });
    let (status, _, body) = call(config(), post("/v1/analyze", &both.to_string())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(json_of(&body)["errors"][0]["pointer"], "/aero_model");
}

#[tokio::test]
async fn a_derivative_table_is_in_stability_axes_unless_it_says_body() {
    // AVL's ST listing of the sail at α = 4° (sail_reference_alpha4.st) as
    // a designer would copy it into a table: the constants are the totals
    // less the α terms, control derivatives per radian, k = S/(π·b²·e),
    // moments about AVL's Xref. Read in stability axes (the default), the
    // table gives the lattice's equilibrium; read in body axes it does not.
    let table = |axes: Option<&str>| {
        let mut r = avl_sail_request();
        let mut d = json!({
            "reference_area_m2": 10.4, "reference_chord_m": 1.3, "reference_span_m": 8.0,
            "moment_reference_m": [0.4, 0.0, 0.0],
            "CL0": 0.2987201771779485, "CL_alpha_per_rad": 4.711579613289976,
            "CL_beta_per_rad": -0.02241906057655448, "CL_elevator_per_rad": 0.5943842731604715,
            "CD0": 9.661244509934566e-05, "k": 0.05276278267482146,
            "CY0": 0.0001342504185070757, "CY_alpha_per_rad": 0.01044641821761959,
            "CY_beta_per_rad": -5.996670950672198e-05, "CY_elevator_per_rad": 8.414348335665082e-05,
            "Cl0": -0.14369384704953342, "Cl_alpha_per_rad": -2.299203404638121,
            "Cl_beta_per_rad": 0.01074553564819593, "Cl_elevator_per_rad": -0.296472872834078,
            "Cm0": -0.04017942183588591, "Cm_alpha_per_rad": -1.450111415512451,
            "Cm_beta_per_rad": 0.004539746335687305, "Cm_elevator_per_rad": -1.7117844780221432,
            "Cn0": -0.0004200879382575892, "Cn_alpha_per_rad": 0.14099142891944,
            "Cn_beta_per_rad": -0.0006981212020808183, "Cn_elevator_per_rad": 0.016529350768113633
        });
        if let Some(a) = axes {
            d["axes"] = json!(a);
        }
        r["aero_model"] = json!({"model": "derivatives", "derivatives": d});
        r
    };
    let theta_x = |body: &[u8]| json_of(body)["trim"]["theta_x_deg"].as_f64().unwrap();
    let (status, _, body) = call(
        config(),
        post("/v1/analyze", &avl_sail_request().to_string()),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{}", String::from_utf8_lossy(&body));
    let lattice = theta_x(&body);
    let mut answers = Vec::new();
    for axes in [None, Some("stability"), Some("body")] {
        let (status, _, body) = call(config(), post("/v1/analyze", &table(axes).to_string())).await;
        assert_eq!(
            status,
            StatusCode::OK,
            "{axes:?}: {}",
            String::from_utf8_lossy(&body)
        );
        answers.push(theta_x(&body));
    }
    let rel = |a: f64| (a - lattice).abs() / lattice.abs();
    assert_eq!(answers[0], answers[1], "stability axes are the default");
    assert!(
        rel(answers[0]) < 1e-3,
        "stability axes: {} vs lattice {lattice}",
        answers[0]
    );
    assert!(
        rel(answers[2]) > 5.0 * rel(answers[0]),
        "body axes: {} vs lattice {lattice}",
        answers[2]
    );
}

/// Valid JSON of the wrong shape is a 422 at the field, never "malformed":
/// enums given null or a number (with the allowed names), an array one
/// element too long, a struct sent as an array, a repeated key.
#[tokio::test]
async fn wrong_shapes_are_422_at_the_field_with_what_is_allowed() {
    let cases: Vec<(Edit, &str, &str)> = vec![
        (
            Box::new(|r| r["control"]["mode"] = json!(null)),
            "/control/mode",
            "`alpha`",
        ),
        (
            Box::new(|r| r["control"]["mode"] = json!(7)),
            "/control/mode",
            "expected one of",
        ),
        (
            Box::new(|r| r["sail"]["center_of_mass_m"] = json!([0.4, 4.8, 0.0, 1.0])),
            "/sail/center_of_mass_m",
            "length",
        ),
        (
            Box::new(|r| r["balloon"] = json!([35000.0, 50.0, 0.47])),
            "/balloon",
            "object",
        ),
    ];
    for (edit, pointer, says) in cases {
        let mut r = reference();
        edit(&mut r);
        let (s, h, b) = call(config(), post("/v1/analyze", &r.to_string())).await;
        let v = assert_problem(
            s,
            &h,
            &b,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-request",
        );
        assert_eq!(v["errors"][0]["pointer"], pointer, "{v}");
        let message = v["errors"][0]["message"].as_str().unwrap_or_default();
        assert!(message.contains(says), "{pointer}: {message}");
    }
    // A repeated key: serde would keep the last silently.
    let text = reference().to_string();
    let text = text.replacen("\"mass_kg\":50.0", "\"mass_kg\":50.0,\"mass_kg\":60.0", 1);
    assert!(text.contains("\"mass_kg\":60.0"), "the edit applies");
    let (s, h, b) = call(config(), post("/v1/analyze", &text)).await;
    let v = assert_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid-request",
    );
    assert!(
        v["errors"][0]["pointer"]
            .as_str()
            .is_some_and(|p| p.starts_with("/sail")),
        "{v}"
    );
    // Not JSON at all stays malformed.
    let (s, h, b) = call(config(), post("/v1/analyze", "{\"sail\": [1, 2")).await;
    assert_problem(s, &h, &b, StatusCode::BAD_REQUEST, "malformed-json");
}

/// Inputs whose answer would not be a number (issue 11, item 4) are refused
/// as invalid input at the field, not answered with nulls or a 500.
#[tokio::test]
async fn inputs_whose_answers_are_not_numbers_are_422_at_the_field() {
    let avl = include_str!("../crates/sailtrim-physics/tests/data/avl/rect_ar6.avl");
    let tiny_sref = avl.replacen("6.0     1.0    6.0", "1e-320  1.0    6.0", 1);
    assert_ne!(tiny_sref, avl, "the edit applies");
    let tiny_bref = avl.replacen("6.0     1.0    6.0", "6.0     1.0    1e-320", 1);
    // A CONTROL gain of 1e308 made every control derivative infinite (a 500).
    let reference_avl =
        include_str!("../crates/sailtrim-physics/tests/data/avl/sail_reference.avl");
    let huge_gain = reference_avl.replacen("elevator   1.0", "elevator   1e308", 1);
    assert_ne!(huge_gain, reference_avl, "the edit applies");
    let mut huge_cd0 = serde_json::to_value(sailtrim::reference::vlm_request()).unwrap();
    huge_cd0["geometry"]["parametric"]["wing"]["profile_polar"]["cd0"] = json!(1e308);
    let cases = [
        (
            json!({"geometry": {"avl": tiny_sref}, "condition": {"alpha_deg": 4.0}}),
            "/geometry/avl",
            "reference.area_m2",
        ),
        (
            json!({"geometry": {"avl": tiny_bref}, "condition": {"alpha_deg": 4.0}}),
            "/geometry/avl",
            "reference.span_m",
        ),
        (
            json!({"geometry": {"avl": huge_gain}, "condition": {"alpha_deg": 4.0}}),
            "/geometry/avl",
            "line 41",
        ),
        (
            huge_cd0,
            "/geometry/parametric/wing/profile_polar/cd0",
            "10",
        ),
    ];
    for (body, pointer, says) in cases {
        let (s, h, b) = call(config(), post("/v1/aero", &body.to_string())).await;
        let v = assert_problem(
            s,
            &h,
            &b,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-request",
        );
        assert_eq!(v["errors"][0]["pointer"], pointer, "{v}");
        let message = v["errors"][0]["message"].as_str().unwrap_or_default();
        assert!(message.contains(says), "{pointer}: {message}");
    }
}

/// An AVL file asking for a billion panels is refused at the line that asks,
/// with the service's own panel limit (not the library's default), before
/// anything is allocated.
#[tokio::test]
async fn an_avl_file_over_the_services_panel_limit_names_its_line_and_the_limit() {
    let avl = include_str!("../crates/sailtrim-physics/tests/data/avl/rect_ar6.avl");
    let huge = avl.replacen("16           1.0     60 ", "100000       1.0     10000 ", 1);
    assert_ne!(huge, avl, "the edit applies");
    let body = json!({"geometry": {"avl": huge}, "condition": {"alpha_deg": 4.0}});
    let limit = config().max_panels;
    let (s, h, b) = call(config(), post("/v1/aero", &body.to_string())).await;
    let v = assert_problem(
        s,
        &h,
        &b,
        StatusCode::UNPROCESSABLE_ENTITY,
        "invalid-request",
    );
    assert_eq!(v["errors"][0]["pointer"], "/geometry/avl", "{v}");
    let message = v["errors"][0]["message"].as_str().unwrap_or_default();
    assert!(message.contains("line 15"), "{message}");
    let limit_text = [limit.to_string(), format!("{limit}").replace("000", ",000")];
    assert!(
        limit_text.iter().any(|l| message.contains(l.as_str())),
        "{message} should name the limit {limit}"
    );
    assert!(
        !message.contains("20000") && !message.contains("20,000"),
        "{message}"
    );
}

/// The same impossible design gets the same class of answer from the full
/// analysis and the closed forms: no equilibrium, with diagnostics, never
/// "invalid request" (issue 11, item 8). Without shear the sail has no wind.
#[tokio::test]
async fn an_impossible_design_is_no_equilibrium_on_every_endpoint() {
    let mut r = reference();
    for row in r["wind"]["profile"].as_array_mut().unwrap() {
        row["east_mps"] = json!(20.0);
    }
    for path in ["/v1/analyze", "/v1/estimate"] {
        let (s, h, b) = call(config(), post(path, &r.to_string())).await;
        let v = assert_problem(
            s,
            &h,
            &b,
            StatusCode::UNPROCESSABLE_ENTITY,
            "no-equilibrium",
        );
        assert!(v["diagnostics"]["reason"].is_string(), "{path}: {v}");
    }
}

/// Wind rows as a mission planner has them: speed and the direction the wind
/// blows from (meteorological). The reference's westerly shear given that way
/// gives the same analysis as its components, to 1e-12 (issue 15).
#[tokio::test]
async fn a_west_wind_as_speed_and_direction_gives_the_same_analysis_as_its_components() {
    let components = reference();
    let mut met = components.clone();
    for row in met["wind"]["profile"].as_array_mut().unwrap() {
        let east = row["east_mps"].as_f64().unwrap();
        assert_eq!(row["north_mps"], json!(0.0), "a west wind");
        *row = json!({"altitude_m": row["altitude_m"], "speed_mps": east, "direction_deg": 270.0});
    }
    let (s1, _, b1) = call(config(), post("/v1/analyze", &components.to_string())).await;
    let (s2, _, b2) = call(config(), post("/v1/analyze", &met.to_string())).await;
    assert_eq!(
        (s1, s2),
        (StatusCode::OK, StatusCode::OK),
        "{}",
        String::from_utf8_lossy(&b2)
    );
    let (a, b) = (json_of(&b1), json_of(&b2));
    for pointer in [
        "/guidance/cross_wind_force_n",
        "/drift/cross_wind_mps",
        "/trim/alpha_deg",
        "/stability/static_margin",
    ] {
        let (x, y) = (a.pointer(pointer), b.pointer(pointer));
        let (Some(x), Some(y)) = (x.and_then(Value::as_f64), y.and_then(Value::as_f64)) else {
            continue;
        };
        assert!(
            (x - y).abs() <= 1e-12 * x.abs().max(1.0),
            "{pointer}: {x} vs {y}"
        );
    }
    assert_eq!(a["guidance"], b["guidance"]);
    assert_eq!(a["drift"], b["drift"]);
}

/// AVL's Bubble Dancer sample (`samples/bd.avl`, inches) and its airfoil
/// and body files, with the length unit `unit` (none: not given).
fn bubble_dancer(file: &str, body: &str, unit: Option<f64>) -> Value {
    let mut geometry = json!({
        "avl": avl_data(&format!("samples/{file}")),
        "airfoils": {
            "ag35.dat": avl_data("samples/ag35.dat"),
            "ag36.dat": avl_data("samples/ag36.dat"),
            "ag37.dat": avl_data("samples/ag37.dat"),
            body: avl_data(&format!("samples/{body}")),
        },
    });
    if let Some(u) = unit {
        geometry["avl_length_unit_m"] = json!(u);
    }
    json!({"geometry": geometry, "condition": {"alpha_deg": 4.0}})
}

async fn aero(request: &Value) -> Value {
    let (status, _, body) = call(config(), post("/v1/aero", &request.to_string())).await;
    assert_eq!(status, StatusCode::OK, "{}", String::from_utf8_lossy(&body));
    json_of(&body)
}

fn size_warnings(v: &Value) -> Vec<Value> {
    v["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter(|w| w["pointer"] == "/geometry/avl_length_unit_m")
        .cloned()
        .collect()
}

/// An AVL file in inches read with `avl_length_unit_m` = 0.0254 is the same
/// sail as the file written in metres number by number
/// (`samples/write_bd_metres.py`); read without it, it is a 117 m sail and
/// the answer says so.
#[tokio::test]
async fn an_avl_file_in_inches_with_its_unit_is_the_sail_written_in_metres() {
    let inches = aero(&bubble_dancer("bd.avl", "fuseBD.dat", Some(0.0254))).await;
    let metres = aero(&bubble_dancer("bd_metres.avl", "fuseBD_metres.dat", None)).await;
    let close = |a: &Value, b: &Value, what: &str| {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1e-3),
            "{what}: inches {a}, metres {b}"
        );
    };
    for q in ["CL", "CDi", "CD", "Cm", "CY", "Cl", "Cn"] {
        close(&inches["coefficients"][q], &metres["coefficients"][q], q);
    }
    for q in [
        "CL_alpha_per_rad",
        "Cm_alpha_per_rad",
        "Cm_q",
        "Cl_p",
        "Cn_r",
    ] {
        if metres["derivatives"].get(q).is_some() {
            close(&inches["derivatives"][q], &metres["derivatives"][q], q);
        }
    }
    close(
        &inches["neutral_point_x_m"],
        &metres["neutral_point_x_m"],
        "x_np",
    );
    let (si, sm) = (
        inches["strips"].as_array().unwrap(),
        metres["strips"].as_array().unwrap(),
    );
    assert_eq!(si.len(), sm.len());
    for (a, b) in si.iter().zip(sm) {
        for k in 0..3 {
            close(&a["position_m"][k], &b["position_m"][k], "strip position");
        }
        close(&a["chord_m"], &b["chord_m"], "strip chord");
        close(&a["width_m"], &b["width_m"], "strip width");
    }
    assert!(size_warnings(&inches).is_empty(), "{}", inches["warnings"]);
    assert!(size_warnings(&metres).is_empty(), "{}", metres["warnings"]);

    // The same file without its unit: taken as metres, and warned about
    // with the plausible range. Coefficients do not depend on the unit.
    let bare = aero(&bubble_dancer("bd.avl", "fuseBD.dat", None)).await;
    close(
        &bare["coefficients"]["CL"],
        &metres["coefficients"]["CL"],
        "CL",
    );
    close(
        &json!(bare["neutral_point_x_m"].as_f64().unwrap() * 0.0254),
        &metres["neutral_point_x_m"],
        "x_np in inches",
    );
    let w = size_warnings(&bare);
    assert_eq!(w.len(), 1, "{}", bare["warnings"]);
    let message = w[0]["message"].as_str().unwrap();
    for part in ["0.5–50 m", "0.1–500 m²", "avl_length_unit_m", "0.0254"] {
        assert!(message.contains(part), "{message}");
    }
}

#[tokio::test]
async fn a_bad_avl_length_unit_is_422_at_its_pointer() {
    for bad in [json!(0.0), json!(-0.0254)] {
        let mut r = bubble_dancer("bd.avl", "fuseBD.dat", None);
        r["geometry"]["avl_length_unit_m"] = bad.clone();
        let (status, headers, body) = call(config(), post("/v1/aero", &r.to_string())).await;
        let v = assert_problem(
            status,
            &headers,
            &body,
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid-request",
        );
        assert_eq!(
            v["errors"][0]["pointer"], "/geometry/avl_length_unit_m",
            "{v}"
        );
    }
    // Only an AVL file has a unit of its own.
    let mut r = reference();
    r["sail"]["geometry"]["avl_length_unit_m"] = json!(0.0254);
    let (status, _, body) = call(config(), post("/v1/analyze", &r.to_string())).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(
        json_of(&body)["errors"][0]["pointer"],
        "/sail/geometry/avl_length_unit_m"
    );
}
