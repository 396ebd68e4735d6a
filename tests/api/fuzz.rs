//! A bounded, seeded fuzz harness for the request parsers, run as an
//! ordinary test: mutated JSON bodies for `/v1/analyze`, `/v1/aero`,
//! `/v1/estimate` and `/v1/sweep`, and mutated AVL text inside
//! `geometry.avl`, through the in-process router. Seeds are the built-in
//! reference request (as served by `GET /v1/examples/reference`) and the
//! committed AVL files of the physics crate's tests.
//!
//! Each case asserts: no panic (no 500), a status in the documented set, and
//! in a 200 body no `null` where the committed OpenAPI schema does not allow
//! one (serde_json writes a non-finite number as `null`).
//!
//! The mutator is a small xorshift generator, not a dependency: the seed of
//! each run is printed and `SAILTRIM_FUZZ_SEED` replays one. Each target runs
//! `SAILTRIM_FUZZ_CASES` cases (120) or for `SAILTRIM_FUZZ_SECONDS` (1),
//! whichever ends first, but at least [`MIN_CASES`]: a few seconds in all.
//! A long campaign: `SAILTRIM_FUZZ_CASES=3000 SAILTRIM_FUZZ_SECONDS=60`.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use axum::Router;
use axum::http::StatusCode;
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

use super::{get, post};
use sailtrim::api::{AppState, Config, app};

/// Cases each target runs whatever the time budget.
const MIN_CASES: usize = 40;

/// The statuses the OpenAPI document lists for these endpoints.
const DOCUMENTED: [u16; 7] = [200, 400, 413, 415, 422, 503, 504];

const AVL_FILES: [(&str, &str); 2] = [
    (
        "sail_reference.avl",
        include_str!("../../crates/sailtrim-physics/tests/data/avl/sail_reference.avl"),
    ),
    (
        "rect_ar6.avl",
        include_str!("../../crates/sailtrim-physics/tests/data/avl/rect_ar6.avl"),
    ),
];

/// xorshift64*: small, seedable, good enough to pick mutations.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn chance(&mut self, one_in: usize) -> bool {
        self.below(one_in) == 0
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Numbers at the edges: zero of both signs, subnormal, huge, negative,
/// integer-like beyond f64's exact range, tiny.
const NUMBERS: [f64; 16] = [
    0.0,
    -0.0,
    1e-320,
    5e-324,
    -1.0,
    1.0,
    1e308,
    -1e308,
    1e-9,
    9007199254740993.0,
    0.5,
    1e6,
    -1e-6,
    3.0,
    1e15,
    89.999,
];

fn random_scalar(rng: &mut Rng) -> Value {
    match rng.below(10) {
        0..=4 => json!(*rng.pick(&NUMBERS)),
        5 => json!(rng.next() as i64),
        6 => Value::Null,
        7 => json!(rng.chance(2)),
        8 => json!(*rng.pick(&["", "x", "alpha", "cl", "elevator", "∞", "NaN", "1e999"])),
        _ => match rng.below(3) {
            0 => json!([]),
            1 => json!({}),
            _ => json!([1.0, 2.0, 3.0, 4.0]),
        },
    }
}

/// Every JSON pointer in `v`.
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    out.push(at.clone());
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                pointers(
                    x,
                    format!("{at}/{}", k.replace('~', "~0").replace('/', "~1")),
                    out,
                );
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                pointers(x, format!("{at}/{i}"), out);
            }
        }
        _ => {}
    }
}

fn mutate_json(v: &mut Value, rng: &mut Rng) {
    let mut all = Vec::new();
    pointers(v, String::new(), &mut all);
    let at = rng.pick(&all).clone();
    let Some(node) = v.pointer_mut(&at) else {
        return;
    };
    match rng.below(8) {
        0..=2 => *node = random_scalar(rng),
        3 => {
            if let Some(x) = node.as_f64() {
                *node = json!(x * rng.pick(&[1e6, -1.0, 1e-6, 0.0, 1e300, 2.0]));
            } else {
                *node = random_scalar(rng);
            }
        }
        4 => match node {
            Value::Object(m) if !m.is_empty() => {
                let k = m
                    .keys()
                    .nth(rng.below(m.len()))
                    .cloned()
                    .unwrap_or_default();
                m.remove(&k);
            }
            Value::Array(a) if !a.is_empty() => {
                let i = rng.below(a.len());
                a.remove(i);
            }
            _ => *node = Value::Null,
        },
        5 => match node {
            Value::Array(a) if !a.is_empty() => {
                let i = rng.below(a.len());
                let x = a[i].clone();
                a.insert(i, x);
            }
            Value::Object(m) => {
                m.insert("unexpected".into(), random_scalar(rng));
            }
            other => *other = json!([other.clone()]),
        },
        6 => {
            // A struct as an array, an array as a struct.
            *node = match node.take() {
                Value::Object(m) => Value::Array(m.into_iter().map(|(_, x)| x).collect()),
                Value::Array(a) => Value::Object(
                    a.into_iter()
                        .enumerate()
                        .map(|(i, x)| (i.to_string(), x))
                        .collect(),
                ),
                x => x,
            }
        }
        _ => {
            if let Some(s) = node.as_str() {
                *node = json!(format!("{s}{s}"));
            } else {
                *node = random_scalar(rng);
            }
        }
    }
}

/// Byte-level damage to a body: truncation, a stray byte, a duplicated key.
fn mutate_text(text: &str, rng: &mut Rng) -> String {
    let mut b = text.as_bytes().to_vec();
    match rng.below(4) {
        0 => b.truncate(rng.below(b.len())),
        1 => {
            let i = rng.below(b.len());
            b.insert(i, *rng.pick(b"{}[],:\"\\0x\xff"));
        }
        2 => {
            let i = rng.below(b.len());
            b[i] = (rng.next() & 0xff) as u8;
        }
        _ => {
            return text.replacen("{\"", "{\"mass_kg\": 1, \"mass_kg\": 2, \"", 1);
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

const AVL_KEYWORDS: [&str; 12] = [
    "SURFACE",
    "SECTION",
    "NACA",
    "AFILE",
    "CONTROL",
    "YDUPLICATE",
    "ANGLE",
    "SCALE",
    "TRANSLATE",
    "COMPONENT",
    "NOWAKE",
    "AIRFOIL",
];

fn mutate_avl(text: &str, rng: &mut Rng) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..1 + rng.below(3) {
        if lines.is_empty() {
            break;
        }
        let i = rng.below(lines.len());
        match rng.below(7) {
            0 => {
                // One number replaced by an edge value.
                let mut tokens: Vec<String> =
                    lines[i].split_whitespace().map(String::from).collect();
                let numeric: Vec<usize> = (0..tokens.len())
                    .filter(|&k| tokens[k].parse::<f64>().is_ok())
                    .collect();
                if !numeric.is_empty() {
                    let k = *rng.pick(&numeric);
                    tokens[k] = rng
                        .pick(&[
                            "0", "-0", "1e-320", "1e308", "-1", "nan", "inf", "1e9", "3.5",
                        ])
                        .to_string();
                    lines[i] = tokens.join(" ");
                }
            }
            1 => {
                lines.remove(i);
            }
            2 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            3 => {
                let j = rng.below(lines.len());
                lines.swap(i, j);
            }
            4 => lines.insert(i, rng.pick(&AVL_KEYWORDS).to_string()),
            5 => lines.truncate(i),
            _ => lines[i] = "#!%? 1 2 x".into(),
        }
    }
    lines.join("\n")
}

/// The committed contract, whose schemas say where a success may hold `null`.
fn contract() -> &'static Value {
    static DOC: std::sync::OnceLock<Value> = std::sync::OnceLock::new();
    DOC.get_or_init(|| {
        serde_json::from_str(include_str!("../../openapi/openapi.json")).expect("the contract")
    })
}

/// The schema of a 200 answer of `POST path`.
fn success_schema(path: &str) -> &'static Value {
    &contract()["paths"][path]["post"]["responses"]["200"]["content"]["application/json"]["schema"]
}

fn resolve(schema: &Value) -> &Value {
    match schema["$ref"].as_str() {
        Some(r) => {
            let name = r.trim_start_matches("#/components/schemas/");
            resolve(&contract()["components"]["schemas"][name])
        }
        None => schema,
    }
}

fn allows_null(schema: &Value) -> bool {
    let s = resolve(schema);
    let typed = |t: &Value| match t {
        Value::String(t) => t == "null",
        Value::Array(ts) => ts.iter().any(|t| t == "null"),
        _ => false,
    };
    if s.get("type").is_some() {
        return typed(&s["type"]);
    }
    for key in ["oneOf", "anyOf"] {
        if let Some(alts) = s[key].as_array() {
            return alts.iter().any(allows_null);
        }
    }
    if let Some(all) = s["allOf"].as_array() {
        return all.iter().all(allows_null);
    }
    // No constraint at all (a free-form object): anything goes.
    true
}

/// Every place in `v` where `null` stands and `schema` does not allow it
/// (serde_json writes a non-finite number as `null`).
fn nulls_against(v: &Value, schema: &Value, at: &str, out: &mut Vec<String>) {
    let s = resolve(schema);
    match v {
        Value::Null if !allows_null(s) => out.push(at.to_string()),
        Value::Object(m) => {
            for key in ["oneOf", "anyOf", "allOf"] {
                if let Some(alts) = s[key].as_array() {
                    // The alternative that fits best: fewest violations.
                    let best = alts
                        .iter()
                        .filter(|a| resolve(a)["type"] != "null")
                        .map(|a| {
                            let mut found = Vec::new();
                            nulls_against(v, a, at, &mut found);
                            found
                        })
                        .min_by_key(Vec::len);
                    out.extend(best.unwrap_or_default());
                    return;
                }
            }
            for (k, x) in m {
                let child = &s["properties"][k];
                if !child.is_null() {
                    nulls_against(x, child, &format!("{at}/{k}"), out);
                } else if s["additionalProperties"].is_object() {
                    nulls_against(x, &s["additionalProperties"], &format!("{at}/{k}"), out);
                }
            }
        }
        Value::Array(a) => {
            let items = &s["items"];
            if items.is_object() {
                for (i, x) in a.iter().enumerate() {
                    nulls_against(x, items, &format!("{at}/{i}"), out);
                }
            }
        }
        _ => {}
    }
}

/// What a case found that it should not have.
#[derive(Debug)]
struct Finding {
    path: &'static str,
    status: u16,
    what: String,
    body: String,
}

async fn send(router: &Router, path: &'static str, body: String) -> (u16, Option<Finding>) {
    let response = router
        .clone()
        .oneshot(post(path, &body))
        .await
        .expect("the router answers");
    let status = response.status().as_u16();
    let bytes = response
        .into_body()
        .collect()
        .await
        .expect("a body")
        .to_bytes();
    let finding = |what: String| Finding {
        path,
        status,
        what,
        body: body.chars().take(4000).collect(),
    };
    if !DOCUMENTED.contains(&status) {
        let what = format!("undocumented status: {}", String::from_utf8_lossy(&bytes));
        return (status, Some(finding(what)));
    }
    if status == StatusCode::OK.as_u16() {
        let v: Value = match serde_json::from_slice(&bytes) {
            Ok(v) => v,
            Err(e) => {
                return (
                    status,
                    Some(finding(format!("a 200 that is not JSON: {e}"))),
                );
            }
        };
        let mut nulls = Vec::new();
        nulls_against(&v, success_schema(path), "", &mut nulls);
        if !nulls.is_empty() {
            let what = format!("null where the contract has a number: {}", nulls.join(", "));
            return (status, Some(finding(what)));
        }
    }
    (status, None)
}

impl std::fmt::Display for Finding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "POST {} -> {}: {}\n  body: {}",
            self.path, self.status, self.what, self.body
        )
    }
}

fn fuzz_config() -> Config {
    // Small limits keep each case cheap: a mutated panel count or sweep
    // size meets the limit instead of running for seconds.
    Config {
        workers: 2,
        queue: 64,
        deadline_s: 2.0,
        max_panels: 1200,
        max_sweep_points: 6,
        ..Config::default()
    }
}

/// Runs `cases` mutated bodies built by `make` against `path`, within
/// `budget`; returns the count of each status and the findings.
async fn campaign(
    router: &Router,
    path: &'static str,
    seed: u64,
    cases: usize,
    budget: Duration,
    make: &dyn Fn(&mut Rng) -> String,
) -> (BTreeMap<u16, usize>, Vec<Finding>) {
    let mut rng = Rng(seed | 1);
    let started = Instant::now();
    let mut findings = Vec::new();
    let mut statuses = BTreeMap::new();
    let mut ran = 0;
    while ran < cases && (ran < MIN_CASES || started.elapsed() < budget) {
        let body = make(&mut rng);
        ran += 1;
        let (status, found) = send(router, path, body).await;
        *statuses.entry(status).or_insert(0) += 1;
        findings.extend(found);
    }
    (statuses, findings)
}

/// Builds one case's body.
type MakeBody = dyn Fn(&mut Rng) -> String;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn fuzzed_requests_and_avl_files_never_panic_or_answer_a_null_number() {
    let seed = env_u64("SAILTRIM_FUZZ_SEED").unwrap_or(0x5A11_7121_0000_0011);
    let cases = env_u64("SAILTRIM_FUZZ_CASES").unwrap_or(120) as usize;
    let budget = Duration::from_secs(env_u64("SAILTRIM_FUZZ_SECONDS").unwrap_or(1));
    eprintln!("fuzz seed {seed:#x}, {cases} cases per target, {budget:?} each");
    let router = app(AppState::new(fuzz_config()));
    // The seed request as the service itself serves it.
    let served = router
        .clone()
        .oneshot(get("/v1/examples/reference"))
        .await
        .unwrap()
        .into_body()
        .collect()
        .await
        .unwrap()
        .to_bytes();
    let analysis: Value = serde_json::from_slice(&served).unwrap();
    let vlm = serde_json::to_value(sailtrim::reference::vlm_request()).unwrap();
    let sweep = json!({
        "base": analysis.clone(),
        "grid": [{"pointer": "/control/value", "values": [0.4, 0.8]}],
        "output": "full",
        "estimate": true
    });

    let json_case = |base: Value| {
        move |rng: &mut Rng| {
            let mut v = base.clone();
            for _ in 0..1 + rng.below(3) {
                mutate_json(&mut v, rng);
            }
            let text = v.to_string();
            if rng.chance(8) {
                mutate_text(&text, rng)
            } else {
                text
            }
        }
    };
    let avl_case = |base: Value, at: &'static str| {
        move |rng: &mut Rng| {
            let (_, file) = *rng.pick(&AVL_FILES);
            let mut v = base.clone();
            if let Some(g) = v.pointer_mut(at) {
                *g = json!({ "avl": mutate_avl(file, rng) });
            }
            v.to_string()
        }
    };

    let mut report = Vec::new();
    let mut findings = Vec::new();
    let mut successes = 0;
    let targets: Vec<(&'static str, Box<MakeBody>)> = vec![
        ("/v1/analyze", Box::new(json_case(analysis.clone()))),
        ("/v1/estimate", Box::new(json_case(analysis.clone()))),
        ("/v1/aero", Box::new(json_case(vlm.clone()))),
        ("/v1/sweep", Box::new(json_case(sweep))),
        (
            "/v1/analyze",
            Box::new(avl_case(analysis.clone(), "/sail/geometry")),
        ),
        ("/v1/aero", Box::new(avl_case(vlm, "/geometry"))),
    ];
    for (k, (path, make)) in targets.iter().enumerate() {
        let (statuses, mut found) = campaign(
            &router,
            path,
            seed.wrapping_add(k as u64),
            cases,
            budget,
            make.as_ref(),
        )
        .await;
        report.push(format!(
            "{path} #{k}: statuses {statuses:?}, {} findings",
            found.len()
        ));
        successes += statuses.get(&200).copied().unwrap_or(0);
        findings.append(&mut found);
    }
    eprintln!("{}", report.join("\n"));
    // The mutations must reach the solvers, not only the parsers.
    assert!(
        successes > 10,
        "only {successes} cases got past the parsers"
    );
    let new = findings;
    let listed: Vec<String> = new.iter().map(|f| f.to_string()).collect();
    assert!(
        new.is_empty(),
        "{} findings (seed {seed:#x}):\n{}",
        new.len(),
        listed.join("\n")
    );
}
