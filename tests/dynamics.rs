//! Dynamics at the edge (issue 13): `"dynamics": true` in `/v1/analyze`,
//! the inertia inputs and their errors by JSON pointer, `/v1/simulate` in
//! its three formats, the least-damped mode's sweep columns, and the
//! `analyze --dynamics`, `modes` and `simulate` commands. The physics of the
//! modes is validated in `crates/sailtrim-physics/tests/dynamics.rs`; here
//! the wire must carry it faithfully.

use std::process::{Command, Output};

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

use sailtrim::api::{AppState, Config, app};

async fn call(req: Request<Body>) -> (StatusCode, String, Vec<u8>) {
    let config = Config {
        workers: 1,
        queue: 4,
        ..Config::default()
    };
    let response = app(AppState::new(config))
        .oneshot(req)
        .await
        .expect("the router answers");
    let status = response.status();
    let kind = response
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or_default()
        .to_string();
    let body = response
        .into_body()
        .collect()
        .await
        .expect("a body")
        .to_bytes()
        .to_vec();
    (status, kind, body)
}

async fn post(path: &str, body: &Value) -> (StatusCode, String, Vec<u8>) {
    let req = Request::post(path)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(body.to_string()))
        .expect("a request");
    call(req).await
}

async fn post_json(path: &str, body: &Value) -> (StatusCode, Value) {
    let (status, _, bytes) = post(path, body).await;
    let v = serde_json::from_slice(&bytes).expect("a JSON body");
    (status, v)
}

fn reference() -> Value {
    serde_json::to_value(sailtrim::reference::analysis_request()).expect("serialisable")
}

fn with_dynamics() -> Value {
    let mut r = reference();
    r["dynamics"] = json!(true);
    r
}

/// The pointers of a 422 problem's fields.
fn pointers(status: StatusCode, v: &Value) -> Vec<String> {
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    v["errors"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|e| e["pointer"].as_str().unwrap_or_default().to_string())
                .collect()
        })
        .unwrap_or_default()
}

fn eigenvalues(v: &Value) -> Vec<(f64, f64)> {
    v["dynamics"]["modes"]
        .as_array()
        .expect("modes")
        .iter()
        .map(|m| {
            (
                m["eigenvalue_per_s"][0].as_f64().expect("re"),
                m["eigenvalue_per_s"][1].as_f64().expect("im"),
            )
        })
        .collect()
}

#[tokio::test]
async fn a_plain_analysis_has_no_dynamics_and_a_null_verdict() {
    let (status, v) = post_json("/v1/analyze", &reference()).await;
    assert_eq!(status, StatusCode::OK, "{v}");
    assert!(v.get("dynamics").is_none());
    assert!(v["stability"]["dynamically_stable"].is_null());
}

#[tokio::test]
async fn the_modes_on_the_wire_keep_their_figures_consistent_with_the_eigenvalue() {
    let (status, v) = post_json("/v1/analyze", &with_dynamics()).await;
    assert_eq!(status, StatusCode::OK, "{v}");
    let d = &v["dynamics"];
    assert_eq!(d["inertia"]["source"], "planform_estimate");
    assert_eq!(d["inertia"]["estimated"], true);
    assert_eq!(d["inertia"]["mass_kg"], json!(50.0));
    let verdict = d["dynamically_stable"].as_bool().expect("a verdict");
    assert_eq!(v["stability"]["dynamically_stable"], json!(verdict));
    let modes = d["modes"].as_array().expect("modes");
    // 14 active states: 7 modes at most, each pair once.
    assert!(modes.len() >= 5 && modes.len() <= 14, "{}", modes.len());
    let mut all_decay = true;
    for (i, m) in modes.iter().enumerate() {
        assert_eq!(m["index"], json!(i));
        let (re, im) = (
            m["eigenvalue_per_s"][0].as_f64().expect("re"),
            m["eigenvalue_per_s"][1].as_f64().expect("im"),
        );
        let n = re.hypot(im);
        assert!((m["natural_frequency_rad_s"].as_f64().expect("ωn") - n).abs() <= 1e-12 * n);
        assert!((m["damping_ratio"].as_f64().expect("ζ") + re / n).abs() <= 1e-12);
        if im.abs() > 0.0 {
            let period = m["period_s"].as_f64().expect("a period");
            assert!((period - 2.0 * std::f64::consts::PI / im).abs() <= 1e-9 * period);
        } else {
            assert!(m["period_s"].is_null());
        }
        let ln2 = std::f64::consts::LN_2;
        if re < 0.0 {
            assert!((m["time_to_half_s"].as_f64().expect("half") + ln2 / re).abs() < 1e-9 / -re);
            assert!(m["time_to_double_s"].is_null());
        } else if re > 0.0 {
            assert!((m["time_to_double_s"].as_f64().expect("double") - ln2 / re).abs() < 1e-9 / re);
        }
        if m["neutral"] == json!(false) {
            all_decay &= re < 0.0;
        }
        assert!(!m["name"].as_str().expect("name").is_empty());
        let c = m["components"].as_array().expect("components");
        assert!(!c.is_empty());
        assert_eq!(c[0]["relative_magnitude"], json!(1.0));
        for comp in c {
            let state = comp["state"].as_str().expect("state");
            let unit = comp["unit"].as_str().expect("unit");
            assert!(
                (unit == "deg" && state.ends_with("_deg"))
                    || (unit == "m" && state.ends_with("_m")),
                "{state} in {unit}"
            );
        }
    }
    assert_eq!(all_decay, verdict);
    let least = d["least_damped_mode"].as_u64().expect("least damped") as usize;
    let zeta = |m: &Value| m["damping_ratio"].as_f64().unwrap_or(f64::INFINITY);
    let min = modes
        .iter()
        .filter(|m| m["neutral"] == json!(false))
        .map(zeta)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(zeta(&modes[least]), min);
}

/// The planform estimate of the reference sail, as the service reports it.
async fn estimated_tensor() -> Value {
    let (_, v) = post_json("/v1/analyze", &with_dynamics()).await;
    v["dynamics"]["inertia"]["inertia_kg_m2"].clone()
}

#[tokio::test]
async fn a_given_tensor_or_an_avl_mass_file_of_the_same_tensor_gives_the_same_modes() {
    let (_, estimated) = post_json("/v1/analyze", &with_dynamics()).await;
    let t = estimated_tensor().await;
    let mut given = with_dynamics();
    given["sail"]["inertia_kg_m2"] = t.clone();
    let (status, g) = post_json("/v1/analyze", &given).await;
    assert_eq!(status, StatusCode::OK, "{g}");
    assert_eq!(g["dynamics"]["inertia"]["source"], "given");
    assert_eq!(g["dynamics"]["inertia"]["estimated"], false);
    assert_eq!(eigenvalues(&g), eigenvalues(&estimated));
    // The same tensor as one item of an AVL mass file, in grams and
    // centimetres (AVL's Lunit/Munit scaling).
    let cm = &given["sail"]["center_of_mass_m"];
    let f = |k: &str| t[k].as_f64().expect("component") * 1000.0 * 1e4;
    let text = format!(
        "Lunit = 0.01 m\nMunit = 0.001 kg\nTunit = 1.0 s\n# mass x y z Ixx Iyy Izz Ixy Ixz Iyz\n{} {} {} {} {} {} {} {} {} {}\n",
        50_000.0,
        cm[0].as_f64().expect("x") * 100.0,
        cm[1].as_f64().expect("y") * 100.0,
        cm[2].as_f64().expect("z") * 100.0,
        f("ixx"),
        f("iyy"),
        f("izz"),
        f("ixy"),
        f("ixz"),
        f("iyz"),
    );
    let mut file = with_dynamics();
    file["sail"]["mass_avl"] = json!(text);
    let (status, m) = post_json("/v1/analyze", &file).await;
    assert_eq!(status, StatusCode::OK, "{m}");
    assert_eq!(m["dynamics"]["inertia"]["source"], "avl_mass_file");
    for (a, b) in eigenvalues(&m).iter().zip(eigenvalues(&estimated)) {
        let scale = b.0.hypot(b.1);
        assert!((a.0 - b.0).abs() <= 1e-7 * scale && (a.1 - b.1).abs() <= 1e-7 * scale);
    }
}

#[tokio::test]
async fn bad_inertia_inputs_are_422_with_their_pointers() {
    let mut triangle = with_dynamics();
    triangle["sail"]["inertia_kg_m2"] = json!({"ixx": 1.0, "iyy": 1.0, "izz": 5.0});
    let (s, v) = post_json("/v1/analyze", &triangle).await;
    assert_eq!(pointers(s, &v), ["/sail/inertia_kg_m2"]);

    let mut both = with_dynamics();
    both["sail"]["inertia_kg_m2"] = json!({"ixx": 1.0, "iyy": 1.0, "izz": 1.5});
    both["sail"]["mass_avl"] = json!("50 0 0 0\n");
    let (s, v) = post_json("/v1/analyze", &both).await;
    assert_eq!(pointers(s, &v), ["/sail"]);

    let mut other_mass = with_dynamics();
    other_mass["sail"]["mass_avl"] = json!("10 0.4 1 0 1 1 1\n");
    let (s, v) = post_json("/v1/analyze", &other_mass).await;
    assert_eq!(pointers(s, &v), ["/sail/mass_avl"]);
    assert!(v.to_string().contains("differ from the sail"), "{v}");

    let mut garbled = with_dynamics();
    garbled["sail"]["mass_avl"] = json!("Lunit = 1 m\n50 zero 0 0\n");
    let (s, v) = post_json("/v1/analyze", &garbled).await;
    assert_eq!(pointers(s, &v), ["/sail/mass_avl"]);
    assert!(v.to_string().contains("line 2"), "{v}");

    let mut unknown = with_dynamics();
    unknown["sail"]["inertia_kg_m2"] = json!({"ixx": 1.0, "iyy": 1.0, "izz": 1.5, "izy": 0.0});
    let (s, v) = post_json("/v1/analyze", &unknown).await;
    assert_eq!(pointers(s, &v), ["/sail/inertia_kg_m2/izy"]);

    let mut derivatives = with_dynamics();
    derivatives["sail"]["geometry"] = Value::Null;
    derivatives["aero_model"] = json!({"model": "derivatives", "derivatives": {
        "reference_area_m2": 10.4, "reference_chord_m": 1.3, "reference_span_m": 8.0,
        "CL_alpha_per_rad": 4.5, "Cm_alpha_per_rad": -1.2, "CL0": 0.3, "CL_elevator_per_rad": 0.4,
        "Cm_elevator_per_rad": -1.0, "CD0": 0.02, "k": 0.05
    }});
    let (s, v) = post_json("/v1/analyze", &derivatives).await;
    assert_eq!(pointers(s, &v), ["/sail/inertia_kg_m2"], "{v}");
}

fn simulation() -> Value {
    json!({
        "analysis": reference(),
        "perturbation": {"mode": 0, "amplitude_deg": 0.1},
        "duration_s": 2.0,
        "time_step_s": 0.01,
        "output_interval_s": 0.5
    })
}

#[tokio::test]
async fn a_simulation_answers_in_json_csv_and_svg() {
    let (status, v) = post_json("/v1/simulate", &simulation()).await;
    assert_eq!(status, StatusCode::OK, "{v}");
    // Its analysis is the one /v1/analyze gives, where the wind came from
    // included (it was answered without `wind_source` and warnings).
    let mut analyze = simulation()["analysis"].clone();
    analyze["dynamics"] = json!(true);
    let (_, alone) = post_json("/v1/analyze", &analyze).await;
    assert_eq!(v["analysis"]["wind_source"], alone["wind_source"], "{v}");
    assert_eq!(v["analysis"]["wind_source"]["kind"], "profile");
    assert_eq!(v["analysis"]["warnings"], alone["warnings"]);
    let names = v["state_names"].as_array().expect("names");
    assert_eq!(names.len(), 16);
    assert!(names.contains(&json!("tether_angle_downwind_deg")));
    let samples = v["samples"].as_array().expect("samples");
    assert_eq!(samples.len(), 5);
    assert_eq!(v["steps"], json!(200));
    assert_eq!(samples[0]["time_s"], json!(0.0));
    // The start is 0.1° on the mode's largest angle.
    let largest = names
        .iter()
        .zip(samples[0]["state"].as_array().expect("state"))
        .filter(|(n, _)| n.as_str().is_some_and(|n| n.ends_with("_deg")))
        .map(|(_, x)| x.as_f64().expect("number").abs())
        .fold(0.0, f64::max);
    assert!((largest - 0.1).abs() < 1e-12, "{largest}");
    assert!(v["analysis"]["dynamics"]["modes"].is_array());

    let (status, kind, body) = post("/v1/simulate?format=csv", &simulation()).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(kind, "text/csv");
    let text = String::from_utf8(body).expect("text");
    assert!(text.starts_with("time_s,balloon_east_m,"), "{text}");
    assert_eq!(text.lines().count(), 6);

    let (status, kind, body) = post("/v1/simulate?format=svg", &simulation()).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(kind, "image/svg+xml");
    assert!(String::from_utf8(body).expect("text").contains("<svg"));
}

#[tokio::test]
async fn a_named_state_perturbation_starts_there() {
    let mut r = simulation();
    r["perturbation"] = json!({"states": {"sail_rotation_span_y_deg": 0.5}});
    r["duration_s"] = json!(0.5);
    let (status, v) = post_json("/v1/simulate", &r).await;
    assert_eq!(status, StatusCode::OK, "{v}");
    let i = v["state_names"]
        .as_array()
        .expect("names")
        .iter()
        .position(|n| n == "sail_rotation_span_y_deg")
        .expect("the state");
    let x0 = v["samples"][0]["state"][i].as_f64().expect("number");
    assert!((x0 - 0.5).abs() < 1e-12, "{x0}");
}

#[tokio::test]
async fn bad_simulation_inputs_are_422_with_their_pointers() {
    let cases: Vec<(Value, &str)> = vec![
        (json!({"duration_s": -1.0}), "/duration_s"),
        (json!({"time_step_s": 0.0}), "/time_step_s"),
        (
            json!({"duration_s": 1e6, "time_step_s": 0.001}),
            "/time_step_s",
        ),
        (
            json!({"duration_s": 1000.0, "time_step_s": 0.01, "output_interval_s": 0.01}),
            "/output_interval_s",
        ),
        (
            json!({"gust": [{"time_s": 1.0, "east_mps": 1.0}, {"time_s": 0.5}]}),
            "/gust/1",
        ),
        (json!({"perturbation": {"mode": 99}}), "/perturbation/mode"),
        (
            json!({"perturbation": {"amplitude_deg": 1.0}}),
            "/perturbation/amplitude_deg",
        ),
        (
            json!({"perturbation": {"mode": 0, "states": {"sail_rotation_span_y_deg": 1.0}}}),
            "/perturbation",
        ),
        (
            json!({"perturbation": {"states": {"sail_rotation_span_y": 1.0}}}),
            "/perturbation/states/sail_rotation_span_y",
        ),
        (
            json!({"perturbation": {"states": {"no_such_state_deg": 1.0}}}),
            "/perturbation/states/no_such_state_deg",
        ),
        // A real state in the wrong unit is unknown, not converted wrongly.
        (
            json!({"perturbation": {"states": {"sail_rotation_span_y_m": 1.0}}}),
            "/perturbation/states/sail_rotation_span_y_m",
        ),
    ];
    for (edit, pointer) in cases {
        let mut r = simulation();
        for (k, v) in edit.as_object().expect("an object") {
            r[k] = v.clone();
        }
        let (s, v) = post_json("/v1/simulate", &r).await;
        assert_eq!(pointers(s, &v), [pointer], "{edit}");
    }
    let mut r = simulation();
    r["analysis"]["sail"]["mass_kg"] = json!(-1.0);
    let (s, v) = post_json("/v1/simulate", &r).await;
    assert_eq!(pointers(s, &v), ["/analysis/sail/mass_kg"]);
}

/// A design whose equilibrium stands but that has no dynamic model about
/// it (issue 25 item 1: a tiny isotropic inertia makes the trim no
/// equilibrium of the equations of motion; a 1e-200 tensor is singular) is
/// 422 "no dynamics for this design" with its reason and the input it
/// concerns, never a 500 — and `/v1/analyze` reports the same reason.
#[tokio::test]
async fn a_design_without_dynamics_is_a_422_with_its_reason_not_a_500() {
    for (inertia, reason) in [(1e-3, "not_an_equilibrium"), (1e-200, "singular_inertia")] {
        let mut r = simulation();
        r["analysis"]["sail"]["inertia_kg_m2"] =
            json!({"ixx": inertia, "iyy": inertia, "izz": inertia});
        let (s, v) = post_json("/v1/simulate", &r).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
        assert_eq!(v["type"], json!("/problems/no-dynamics"), "{v}");
        assert_eq!(v["no_dynamics"]["reason"], json!(reason), "{v}");
        if reason == "singular_inertia" {
            assert_eq!(
                v["no_dynamics"]["input"],
                json!("/analysis/sail/inertia_kg_m2"),
                "{v}"
            );
        } else {
            assert!(v["no_dynamics"]["residual_mps2"].as_f64().is_some(), "{v}");
        }
        let mut a = with_dynamics();
        a["sail"]["inertia_kg_m2"] = json!({"ixx": inertia, "iyy": inertia, "izz": inertia});
        let (s, v) = post_json("/v1/analyze", &a).await;
        assert_eq!(s, StatusCode::OK, "{v}");
        assert_eq!(v["dynamics"]["failure_reason"], json!(reason), "{v}");
    }
}

fn sailtrim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sailtrim"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_commands_analyze_dynamics_modes_and_simulate_agree_with_each_other() {
    let analysis: Value =
        serde_json::from_str(&stdout(&sailtrim(&["analyze", "--dynamics"]))).expect("JSON");
    let modes = analysis["dynamics"]["modes"].as_array().expect("modes");
    let table = stdout(&sailtrim(&["modes"]));
    assert!(table.contains("least damped"), "{table}");
    assert!(table.contains("estimated"), "{table}");
    // One line per mode with its name, plus its components.
    for m in modes {
        assert!(table.contains(m["name"].as_str().expect("name")), "{table}");
    }
    let dir = std::env::temp_dir().join(format!("sailtrim-dyn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch dir");
    let request = dir.join("simulate.json");
    std::fs::write(&request, simulation().to_string()).expect("write");
    let path = request.to_str().expect("a path");
    let csv = stdout(&sailtrim(&["simulate", path, "--format", "csv"]));
    assert!(csv.starts_with("time_s,"), "{csv}");
    assert_eq!(csv.lines().count(), 6);
    let svg_path = dir.join("motion.svg");
    stdout(&sailtrim(&[
        "simulate",
        path,
        "--format",
        "svg",
        "-o",
        svg_path.to_str().expect("a path"),
    ]));
    assert!(
        std::fs::read_to_string(&svg_path)
            .expect("the plot")
            .contains("<svg")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_with_dynamics_has_the_least_damped_columns_and_one_without_has_none() {
    let dir = std::env::temp_dir().join(format!("sailtrim-dyn-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch dir");
    let mut sweep = json!({
        "base": with_dynamics(),
        "grid": [{"pointer": "/control/value", "values": [0.6, 0.8]}],
        "output": "summary"
    });
    let run = |sweep: &Value| {
        let file = dir.join("sweep.json");
        std::fs::write(&file, sweep.to_string()).expect("write");
        let text = stdout(&sailtrim(&[
            "sweep",
            file.to_str().expect("a path"),
            "--threads",
            "1",
        ]));
        sailtrim::wire::table::Table::from_csv(&text).expect("CSV")
    };
    let with = run(&sweep);
    let zeta = with.numbers("least_damping_ratio").expect("the column");
    assert_eq!(zeta.len(), 2);
    assert!(zeta.iter().all(|z| z.is_finite()), "{zeta:?}");
    assert!(with.column("least_damped_mode").is_some());
    assert!(with.column("dynamically_stable").is_some());
    sweep["base"]["dynamics"] = json!(false);
    let without = run(&sweep);
    assert!(without.column("least_damping_ratio").is_none());
    assert!(without.column("dynamically_stable").is_none());
    let _ = std::fs::remove_dir_all(&dir);
}
