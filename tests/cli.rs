//! The command line, end to end: the binary's JSON output and its answers to
//! bad input (a message naming the field by JSON pointer or the AVL line,
//! exit status 2, never a panic).

use std::io::Write;
use std::process::{Command, Output, Stdio};

use serde_json::Value;

/// A named edit of the example request and the words its error must contain.
type InvalidCase = (&'static str, fn(&mut Value), &'static [&'static str]);

fn sailtrim(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sailtrim"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    if let Some(text) = stdin {
        child
            .stdin
            .take()
            .expect("stdin")
            .write_all(text.as_bytes())
            .expect("write stdin");
    }
    drop(child.stdin.take());
    child.wait_with_output().expect("the binary ends")
}

fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

fn fails_with(out: &Output, needles: &[&str]) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "exit status; stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    for n in needles {
        assert!(stderr.contains(n), "stderr lacks {n:?}: {stderr}");
    }
}

fn manifest(path: &str) -> String {
    format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn atmosphere_prints_every_property_of_the_1976_standard() {
    let v = json(&sailtrim(&["atmosphere", "35000"], None));
    for key in [
        "altitude_m",
        "geopotential_altitude_m",
        "temperature_k",
        "pressure_pa",
        "density_kg_m3",
        "dynamic_viscosity_pa_s",
        "speed_of_sound_mps",
        "gravity_mps2",
    ] {
        assert!(v[key].is_f64(), "{key} missing");
    }
    assert!((v["density_kg_m3"].as_f64().unwrap() / 0.0084634 - 1.0).abs() < 1e-4);
    assert!((v["temperature_k"].as_f64().unwrap() / 236.513 - 1.0).abs() < 1e-5);
}

#[test]
fn atmosphere_outside_0_to_86_km_is_refused() {
    fails_with(
        &sailtrim(&["atmosphere", "90000"], None),
        &["altitude_m", "86"],
    );
    fails_with(&sailtrim(&["atmosphere", "-5"], None), &["altitude_m"]);
}

#[test]
fn vlm_without_arguments_analyses_the_reference_sail() {
    let v = json(&sailtrim(&["vlm"], None));
    let cl = v["coefficients"]["CL"].as_f64().unwrap();
    assert!(cl > 0.4 && cl < 0.9, "CL {cl}");
    assert!(v["derivatives"]["CL_alpha_per_rad"].as_f64().unwrap() > 4.0);
    assert!(v["derivatives"]["Cm_elevator_per_deg"].as_f64().unwrap() < 0.0);
    assert!(v["strips"].as_array().unwrap().len() == 56);
    assert!(v["neutral_point_x_m"].as_f64().is_some());
}

#[test]
fn the_example_request_round_trips_through_the_vlm_command() {
    let example = sailtrim(&["example", "vlm"], None);
    let text = String::from_utf8(example.stdout).unwrap();
    let from_file = json(&sailtrim(&["vlm", "-"], Some(&text)));
    let default = json(&sailtrim(&["vlm"], None));
    assert_eq!(from_file["coefficients"], default["coefficients"]);
}

#[test]
fn an_avl_file_is_analysed_and_trimmed_to_zero_pitching_moment() {
    let file = manifest("crates/sailtrim-physics/tests/data/avl/sail_reference.avl");
    let v = json(&sailtrim(
        &[
            "vlm",
            "--avl",
            &file,
            "--alpha-deg",
            "4",
            "--trim",
            "elevator",
        ],
        None,
    ));
    assert!(v["coefficients"]["Cm"].as_f64().unwrap().abs() < 1e-10);
    let d = v["trim"]["deflection_deg"].as_f64().unwrap();
    // AVL 3.52 trims this case at −4.733°: see the physics crate's AVL tests.
    assert!((d - -4.733).abs() < 0.25, "trim {d}");
}

#[test]
fn control_flags_override_the_request() {
    let up = json(&sailtrim(&["vlm", "--control", "elevator=5"], None));
    let neutral = json(&sailtrim(&["vlm"], None));
    assert!(up["coefficients"]["CL"].as_f64() > neutral["coefficients"]["CL"].as_f64());
    fails_with(
        &sailtrim(&["vlm", "--control", "rudder=5"], None),
        &["/condition/controls_deg/rudder", "elevator"],
    );
    fails_with(
        &sailtrim(&["vlm", "--control", "elevator"], None),
        &["NAME=DEG"],
    );
}

#[test]
fn malformed_json_is_reported_as_such() {
    fails_with(
        &sailtrim(&["vlm", "-"], Some("{\"geometry\": ")),
        &["malformed JSON"],
    );
}

#[test]
fn invalid_fields_are_named_by_json_pointer() {
    let example = String::from_utf8(sailtrim(&["example", "vlm"], None).stdout).unwrap();
    let mut v: Value = serde_json::from_str(&example).unwrap();
    v["geometry"]["parametric"]["wing"]["root_chord_m"] = Value::from(-1.0);
    fails_with(
        &sailtrim(&["vlm", "-"], Some(&v.to_string())),
        &["/geometry/parametric/wing/root_chord_m", "positive"],
    );

    let mut v: Value = serde_json::from_str(&example).unwrap();
    v["geometry"]["parametric"]["wing"]["colour"] = Value::from("red");
    fails_with(
        &sailtrim(&["vlm", "-"], Some(&v.to_string())),
        &["/geometry/parametric/wing", "colour"],
    );

    let mut v: Value = serde_json::from_str(&example).unwrap();
    v["condition"]["alpha_deg"] = Value::from("four");
    fails_with(
        &sailtrim(&["vlm", "-"], Some(&v.to_string())),
        &["/condition/alpha_deg"],
    );

    let mut v: Value = serde_json::from_str(&example).unwrap();
    v["geometry"]["parametric"]["wing"]["spanwise_panels"] = Value::from(100000);
    fails_with(
        &sailtrim(&["vlm", "-"], Some(&v.to_string())),
        &["/geometry/parametric", "limit"],
    );
}

#[test]
fn explicit_surfaces_report_the_offending_section() {
    let request = r#"{
      "geometry": {
        "surfaces": [{
          "name": "wing", "chordwise_panels": 4, "spanwise_panels": 10,
          "sections": [
            {"leading_edge_m": [0, -3, 0], "chord_m": 1},
            {"leading_edge_m": [0, 3, 0], "chord_m": 0}
          ]
        }],
        "reference": {"area_m2": 6, "chord_m": 1, "span_m": 6, "point_m": [0.25, 0, 0]}
      },
      "condition": {"alpha_deg": 5}
    }"#;
    fails_with(
        &sailtrim(&["vlm", "-"], Some(request)),
        &["/geometry/surfaces/0/sections/1/chord_m"],
    );
    let ok = request.replace("\"chord_m\": 0}", "\"chord_m\": 1}");
    let v = json(&sailtrim(&["vlm", "-"], Some(&ok)));
    // The AR 6 plate on this coarse lattice: CL(5°) ≈ 0.36 (AVL 0.3666 on 20×8).
    let cl = v["coefficients"]["CL"].as_f64().unwrap();
    assert!((cl - 0.366).abs() < 0.01, "CL {cl}");
}

#[test]
fn avl_errors_name_the_line() {
    let dir = std::env::temp_dir().join(format!("sailtrim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.avl");
    std::fs::write(
        &path,
        "bad\n0.0\n0 0 0\n1 1 1\n0 0 0\nSURFACE\nwing\n4 1.0 8 1.0\nBODY\n",
    )
    .unwrap();
    fails_with(
        &sailtrim(&["vlm", "--avl", path.to_str().unwrap()], None),
        &["line 9", "BODY"],
    );
    fails_with(
        &sailtrim(&["vlm", "--avl", "/nonexistent.avl"], None),
        &["cannot read"],
    );
}

/// The issue-12 AVL files, their airfoil files and AVL 3.52's numbers.
fn issue12(path: &str) -> String {
    manifest(&format!(
        "crates/sailtrim-physics/tests/data/avl/issue12/{path}"
    ))
}

#[test]
fn an_avl_file_reads_its_airfoil_files_beside_it_and_gives_avls_numbers_with_warnings() {
    let v = json(&sailtrim(
        &[
            "vlm",
            "--avl",
            &issue12("a1_glider.avl"),
            "--alpha-deg",
            "3",
        ],
        None,
    ));
    let refs: Value =
        serde_json::from_str(&std::fs::read_to_string(issue12("reference.json")).unwrap()).unwrap();
    // AVL 3.52 on the same file, its BODY included.
    let avl = refs["cases"]["a1_glider.avl"]["runs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["alpha_deg"] == 3.0)
        .expect("AVL's run at 3°")
        .clone();
    for (ours, theirs, scale) in [
        (&v["coefficients"]["CL"], &avl["CL"], 1e-2),
        (&v["coefficients"]["Cm"], &avl["Cm"], 1e-2),
        (&v["coefficients"]["CDi"], &avl["CDff"], 1e-4),
        (
            &v["derivatives"]["CL_alpha_per_rad"],
            &avl["CL_alpha"],
            1e-2,
        ),
        (
            &v["derivatives"]["Cm_alpha_per_rad"],
            &avl["Cm_alpha"],
            1e-2,
        ),
    ] {
        let (s, a) = (ours.as_f64().unwrap(), theirs.as_f64().unwrap());
        assert!(
            (s - a).abs() <= 1e-4 * a.abs().max(scale),
            "sailtrim {s}, AVL {a}"
        );
    }
    let warnings = v["warnings"].as_array().expect("warnings");
    assert!(
        warnings
            .iter()
            .any(|w| w["keyword"] == "BODY" && w["avl_line"].is_u64()),
        "{warnings:?}"
    );

    // The same file elsewhere, without its airfoil files: the AFILE line,
    // the name and the path tried.
    let dir = std::env::temp_dir().join(format!("sailtrim-cli-afile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(issue12("a1_glider.avl")).unwrap();
    let path = dir.join("glider.avl");
    std::fs::write(&path, &text).unwrap();
    let line = text
        .lines()
        .position(|l| l.trim() == "naca2412.dat")
        .unwrap()
        + 1;
    let out = sailtrim(&["vlm", "--avl", path.to_str().unwrap()], None);
    fails_with(
        &out,
        &[
            &format!("line {line}"),
            "AFILE \"naca2412.dat\"",
            &dir.join("naca2412.dat").display().to_string(),
        ],
    );
    std::fs::remove_dir_all(&dir).ok();
}

// ---------------------------------------------------------------------------
// `sailtrim analyze`: the equilibrium end to end.
// ---------------------------------------------------------------------------

/// The example analysis request (the reference design), as JSON.
fn analysis_example() -> Value {
    let out = sailtrim(&["example", "analyze"], None);
    serde_json::from_slice(&out.stdout).expect("the example is JSON")
}

/// Runs `sailtrim analyze FILE` on `request` written to a fresh file.
fn analyze_file(request: &Value, name: &str) -> Output {
    let dir = std::env::temp_dir().join(format!("sailtrim-cli-analyze-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.json"));
    std::fs::write(&path, request.to_string()).unwrap();
    sailtrim(&["analyze", path.to_str().unwrap()], None)
}

fn f(v: &Value, pointer: &str) -> f64 {
    v.pointer(pointer)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{pointer} missing or not a number"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

/// Exit status 3 and the diagnostics object printed after the message.
fn no_equilibrium(out: &Output, needles: &[&str]) -> Value {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "exit status; stderr: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        out.stdout.is_empty(),
        "an answer was printed: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(stderr.contains("no equilibrium"), "{stderr}");
    for n in needles {
        assert!(stderr.contains(n), "stderr lacks {n:?}: {stderr}");
    }
    let start = stderr.find('{').expect("diagnostics follow the message");
    let d: Value = serde_json::from_str(&stderr[start..]).expect("diagnostics are JSON");
    assert!(d["reason"].is_string(), "{d}");
    d
}

#[test]
fn the_balloon_balances_recomputed_from_the_analysis_fields_alone_hold() {
    let request = analysis_example();
    let v = json(&sailtrim(&["analyze"], None));
    let from_file = json(&analyze_file(&request, "reference"));
    assert_eq!(
        v, from_file,
        "the example file and the built-in design differ"
    );

    let radius = f(&request, "/balloon/radius_m");
    let cd = f(&request, "/balloon/drag_coefficient");
    let length = f(&request, "/tether/length_m");
    let h_b = f(&v, "/state/balloon_altitude_m");
    let h_t = f(&v, "/state/tether_point_altitude_m");
    let m_b = f(&v, "/state/balloon_mass_kg");
    let volume = f(&v, "/state/balloon_volume_m3");
    assert!(rel(volume, 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3)) < 1e-12);
    let t = [
        f(&v, "/guidance/tether_force_on_balloon_n/0"),
        f(&v, "/guidance/tether_force_on_balloon_n/1"),
        f(&v, "/guidance/tether_force_on_balloon_n/2"),
    ];
    let drift = [
        f(&v, "/drift/along_wind_mps"),
        f(&v, "/drift/cross_wind_mps"),
    ];

    // Air and gravity at the balloon: US 1976 (checked elsewhere against
    // the standard's tables) and thesis eq 4.7 with physics.md's constants.
    let atmosphere = json(&sailtrim(&["atmosphere", &h_b.to_string()], None));
    let rho = atmosphere["density_kg_m3"].as_f64().unwrap();
    let rho_crate = sailtrim_physics::atmosphere::us76(h_b)
        .unwrap()
        .density_kg_m3;
    assert_eq!(rho, rho_crate);
    let g = 6.67430e-11 * 5.9722e24 / (6.371e6 + h_b).powi(2);

    // Vertical: buoyancy less the balloon's weight against the tether's pull.
    let buoyancy = (rho * volume - m_b) * g;
    assert!(
        rel(buoyancy, -t[1]) < 1e-6,
        "buoyancy {buoyancy} vs pull {}",
        -t[1]
    );
    // Horizontal: drag K·V_rel·|V_rel| against the pull, K = ½πC_Dρ R².
    let k = 0.5 * std::f64::consts::PI * cd * rho * radius * radius;
    let speed = drift[0].hypot(drift[1]);
    let pull_h = t[0].hypot(t[2]);
    assert!(((k * drift[0] * speed) - t[0]).abs() < 1e-6 * pull_h);
    assert!(((k * drift[1] * speed) - t[2]).abs() < 1e-6 * pull_h);
    assert!(rel(k * speed * speed, pull_h) < 1e-6);
    // Tether: straight from the balloon to the tether point along T.
    let tension = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
    let cos_inclination = -t[1] / tension;
    assert!(rel(h_b - h_t, length * cos_inclination) < 1e-6);
    assert!(
        (f(&v, "/state/tether_inclination_deg").to_radians().cos() - cos_inclination).abs() < 1e-9
    );
    let offset = [
        f(&v, "/state/sail_offset_m/0"),
        f(&v, "/state/sail_offset_m/1"),
    ];
    assert!(
        rel(
            offset[0].hypot(offset[1]),
            length * (1.0 - cos_inclination.powi(2)).sqrt()
        ) < 1e-6
    );

    // The sail's balance is not in the response; its pull on the balloon is
    // consistent with the guidance fields.
    assert!(rel(tension, f(&v, "/guidance/tether_tension_n")) < 1e-12);
    assert_eq!(t[2], f(&v, "/guidance/cross_wind_force_n"));
    assert_eq!(t[0], f(&v, "/guidance/along_wind_force_n"));
    // Positive cross-wind pull is to the right of the wind: with the wind
    // towards the east, to the south.
    assert!(t[2] > 0.0);
    assert_eq!(v["guidance"]["side"], "right of the wind");
    let wind_b = [
        f(&v, "/state/wind_at_balloon_mps/0"),
        f(&v, "/state/wind_at_balloon_mps/1"),
    ];
    // The reference table is the linear shear 10 m/s (20 km) to 30 m/s (35 km), continued.
    let expected_east = 10.0 + 20.0 * (h_b - 20_000.0) / 15_000.0;
    assert!(
        (wind_b[0] - expected_east).abs() < 1e-9 && wind_b[1] == 0.0,
        "{wind_b:?}"
    );
    assert!((f(&v, "/drift/ground_velocity_east_mps") - (wind_b[0] + drift[0])).abs() < 1e-12);
    assert!((f(&v, "/drift/ground_velocity_north_mps") - -drift[1]).abs() < 1e-12);
    assert!(v["solver"]["converged"].as_bool().unwrap());
    assert!(f(&v, "/solver/residual_norm") <= 1e-9);
    // physics.md §10's rough check: guidance ≈ 120 N, drift ≈ 2.8 m/s.
    assert!((t[2] - 120.0).abs() < 10.0 && (drift[1] - 2.8).abs() < 0.3);
}

#[test]
fn invalid_analysis_inputs_are_named_by_json_pointer_with_exit_status_2() {
    let cases: [InvalidCase; 6] = [
        (
            "mass",
            |v| v["sail"]["mass_kg"] = Value::from(0.0),
            &["/sail/mass_kg", "positive"],
        ),
        (
            "cl",
            |v| v["control"]["value"] = Value::from(1.2),
            &["/control/value", "unreachable"],
        ),
        (
            "float",
            |v| v["balloon"]["float_altitude_m"] = Value::from(90_000.0),
            &["/balloon/float_altitude_m", "86"],
        ),
        (
            "float_low",
            |v| v["balloon"]["float_altitude_m"] = Value::from(-10.0),
            &["/balloon/float_altitude_m"],
        ),
        (
            "wind_order",
            |v| v["wind"]["profile"][1]["altitude_m"] = Value::from(10_000.0),
            &["/wind/profile/1/altitude_m"],
        ),
        (
            "radius_and_volume",
            |v| v["balloon"]["volume_m3"] = Value::from(5e5),
            &["/balloon", "exactly one"],
        ),
    ];
    for (name, edit, needles) in cases {
        let mut request = analysis_example();
        edit(&mut request);
        let out = analyze_file(&request, name);
        assert!(out.stdout.is_empty(), "{name}: an answer was printed");
        fails_with(&out, needles);
    }
}

#[test]
fn an_analysis_without_an_equilibrium_exits_with_status_3_and_diagnostics() {
    // Cut short: the last residuals, one per equation.
    let mut request = analysis_example();
    request["solver"] = serde_json::json!({"max_iterations": 1, "continuation_steps": 0});
    let d = no_equilibrium(&analyze_file(&request, "cut_short"), &["did not converge"]);
    assert_eq!(d["reason"], "max_iterations");
    assert_eq!(d["iterations"], 1);
    let residuals = d["residuals"].as_object().expect("residuals");
    assert_eq!(residuals.len(), 11);
    let largest = residuals
        .values()
        .map(|r| r.as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert_eq!(largest, d["residual_norm"].as_f64().unwrap());
    assert!(largest > 1e-9);

    // A 50 g sail with the reference lift: the hanging closed form wants a
    // pushing tether. No answer that looks like one: a typed failure.
    let mut request = analysis_example();
    request["sail"]["mass_kg"] = Value::from(0.05);
    let out = analyze_file(&request, "light");
    if out.status.success() {
        let v = json(&out);
        assert!(f(&v, "/guidance/tether_force_on_balloon_n/1") < 0.0);
        assert!(f(&v, "/state/sail_altitude_m") < f(&v, "/state/balloon_altitude_m"));
    } else {
        let d = no_equilibrium(&out, &[]);
        let reason = d["reason"].as_str().unwrap();
        assert!(
            ["slack_tether", "stalled", "max_iterations", "diverged"].contains(&reason),
            "{reason}"
        );
    }

    // No wind difference between the sail and the balloon: no airspeed.
    let mut request = analysis_example();
    for row in request["wind"]["profile"].as_array_mut().unwrap() {
        row["east_mps"] = Value::from(10.0);
    }
    no_equilibrium(&analyze_file(&request, "calm"), &["no relative wind"]);

    // A balloon that cannot carry the sail: an input error on the field it
    // was sized by (issue 11), not a failed solve.
    let mut request = analysis_example();
    request["balloon"]["radius_m"] = Value::from(10.0);
    fails_with(
        &analyze_file(&request, "small"),
        &["/balloon/radius_m", "cannot carry"],
    );
}

fn sweep_file(name: &str, body: &Value) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sailtrim-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let path = dir.join("sweep.json");
    std::fs::write(&path, body.to_string()).expect("written");
    path
}

fn reference_value() -> Value {
    json(&sailtrim(&["example"], None))
}

#[test]
fn sweep_writes_csv_rows_in_input_order_and_a_summary_line() {
    let body = serde_json::json!({
        "base": reference_value(),
        "grid": [{"pointer": "/control/value", "values": [0.3, 0.6, 1.3, 0.9]}]
    });
    let path = sweep_file("csv", &body);
    let out = sailtrim(&["sweep", path.to_str().unwrap()], None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "{text}");
    assert!(lines[0].starts_with("index,candidate,/control/value,status,"));
    for (i, l) in lines[1..].iter().enumerate() {
        assert!(l.starts_with(&format!("{i},")), "{l}");
    }
    assert!(lines[3].contains(",error,") && lines[3].contains("/problems/invalid-request"));
    // Not a terminal: no progress bar, only the summary line.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("3 of 4 points solved, 1 failed"),
        "{stderr}"
    );
}

#[test]
fn sweep_writes_ndjson_and_json_and_shards() {
    let body = serde_json::json!({
        "base": reference_value(),
        "grid": [
            {"pointer": "/sail/mass_kg", "values": [20.0, 50.0]},
            {"pointer": "/control/value", "values": [0.4, 0.8]}
        ],
        "output": "summary"
    });
    let path = sweep_file("nd", &body);
    let p = path.to_str().unwrap();
    let out = sailtrim(&["sweep", p, "--format", "ndjson", "--shard", "1/2"], None);
    assert!(out.status.success());
    let lines: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON lines"))
        .collect();
    assert_eq!(
        lines
            .iter()
            .map(|l| l["index"].as_u64().unwrap())
            .collect::<Vec<_>>(),
        [2, 3]
    );
    assert_eq!(lines[0]["coordinates"]["/sail/mass_kg"], 50.0);
    let doc = json(&sailtrim(&["sweep", p, "--format", "json"], None));
    assert_eq!(doc["points"], 4);
    assert_eq!(doc["succeeded"], 4);
    fails_with(
        &sailtrim(&["sweep", p, "--shard", "2/2"], None),
        &["--shard"],
    );
}

#[test]
fn an_invalid_sweep_names_its_field() {
    let body = serde_json::json!({"base": reference_value(), "grid": [{"pointer": "/x/y", "values": [1]}]});
    let path = sweep_file("bad", &body);
    fails_with(
        &sailtrim(&["sweep", path.to_str().unwrap()], None),
        &["/grid/0/pointer"],
    );
}

#[test]
fn the_best_control_setting_reports_what_binds() {
    let mut r = reference_value();
    r["control"] = serde_json::json!({"mode": "max_cross_wind_drift", "variable": "alpha"});
    let v = json(&sailtrim(&["analyze", "-"], Some(&r.to_string())));
    assert_eq!(v["optimum"]["variable"], "alpha");
    assert_eq!(v["optimum"]["binding_constraint"], "section_cl_max");
    assert!((v["aero"]["max_section_cl"].as_f64().unwrap() - 1.2).abs() < 1e-5);
    assert!(
        (v["optimum"]["value"].as_f64().unwrap() - v["trim"]["alpha_deg"].as_f64().unwrap()).abs()
            < 1e-6
    );
    // Better than the reference design's CL 0.8.
    let base = json(&sailtrim(&["analyze"], None));
    assert!(
        v["drift"]["cross_wind_mps"].as_f64().unwrap()
            > base["drift"]["cross_wind_mps"].as_f64().unwrap()
    );
    r["control"]["value"] = serde_json::json!(0.5);
    fails_with(
        &sailtrim(&["analyze", "-"], Some(&r.to_string())),
        &["/control/value"],
    );
}

/// The README's settings table and `sailtrim serve`'s definition agree: every
/// flag has a row with its environment variable, and each row's default is
/// the definition's (the one place defaults are written).
#[test]
fn the_readme_settings_table_is_the_command_line_definition() {
    use clap::Args;
    let readme = include_str!("../README.md");
    let command = sailtrim::serve::ServeArgs::augment_args(clap::Command::new("serve"));
    let rows: Vec<Vec<&str>> = readme
        .lines()
        .filter(|l| l.starts_with("| `--"))
        .map(|l| l.trim_matches('|').split('|').map(str::trim).collect())
        .collect();
    let mut seen = 0;
    for arg in command.get_arguments() {
        let Some(long) = arg.get_long() else { continue };
        if long == "help" {
            continue;
        }
        seen += 1;
        let env = arg.get_env().map(|e| e.to_string_lossy().into_owned());
        let name = format!("`--{long}` / `{}`", env.clone().unwrap_or_default());
        let row = rows
            .iter()
            .find(|r| r[0] == name)
            .unwrap_or_else(|| panic!("README has no settings row {name}"));
        let written = row[1].trim_matches('`').replace([' ', '\u{202f}'], "");
        let written = written.replace("1MiB", &(1u64 << 20).to_string());
        match arg.get_default_values().first() {
            Some(d) => {
                let d = d.to_string_lossy();
                let same = written == d
                    || matches!((written.parse::<f64>(), d.parse::<f64>()), (Ok(a), Ok(b)) if a == b);
                assert!(same, "{name}: README says {written}, the definition {d}");
            }
            None => assert!(
                written.parse::<f64>().is_err(),
                "{name}: README gives {written} but the definition has no default"
            ),
        }
    }
    assert_eq!(seen, rows.len(), "a README row names no flag");
}

/// Defaults parse on their own, without the environment, into a valid configuration.
#[test]
fn the_serve_defaults_are_a_valid_configuration() {
    let config = sailtrim::serve::ServeArgs::defaults()
        .config()
        .expect("valid defaults");
    assert_eq!(config.deadline_s, 10.0);
    assert_eq!(config.workers, sailtrim::serve::cores());
    assert_eq!(config.queue, config.workers);
}

/// The command line holds a request to the service's limits, overridable by
/// flags: a deadline (exit 4), a panel count (exit 2 naming the limit).
#[test]
fn the_commands_have_the_service_limits_and_flags_to_change_them() {
    let out = sailtrim(&["analyze", "--deadline-s", "0.000001"], None);
    assert_eq!(
        out.status.code(),
        Some(4),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = sailtrim(&["vlm", "--max-panels", "100"], None);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("100"), "{err}");
    let out = sailtrim(&["analyze", "--deadline-s", "-1"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--deadline-s"));
    // The default limit is the service's 4000 panels, not the library's.
    let avl = include_str!("../crates/sailtrim-physics/tests/data/avl/rect_ar6.avl").replacen(
        "16           1.0     60         1.0",
        "16           1.0     600        1.0",
        1,
    );
    let dir = std::env::temp_dir().join(format!("sailtrim-cli-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let path = dir.join("big.avl");
    std::fs::write(&path, avl).expect("written");
    let out = sailtrim(&["vlm", "--avl", path.to_str().expect("utf-8 path")], None);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("9600") && err.contains("4000"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every number of two answers agrees to `rel` (relative, with a floor of 1
/// for quantities that are zero in one of them); the rest is equal.
fn assert_same_numbers(a: &Value, b: &Value, rel: f64, at: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap_or(0.0), y.as_f64().unwrap_or(0.0));
            assert!(
                (x - y).abs() <= rel * x.abs().max(y.abs()).max(1.0),
                "{at}: {x} vs {y}"
            );
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{at}"
            );
            for (k, v) in x {
                assert_same_numbers(v, &y[k], rel, &format!("{at}/{k}"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                assert_same_numbers(p, q, rel, &format!("{at}/{i}"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

/// Issue 15: a forecast's wind as CSV, speed and meteorological direction
/// (270°: from the west), gives the analysis of the same wind as east/north
/// components to 1e-12; a bad table is refused naming its line and column.
#[test]
fn analyze_takes_the_wind_as_a_csv_of_speed_and_direction() {
    let dir = std::env::temp_dir().join(format!("sailtrim-cli-wind-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    // The reference wind: 10 m/s at 20 km to 30 m/s at 35 km towards the
    // east, a kilometre beyond both ends (src/reference.rs).
    let mut text = String::from(
        "# the reference shear as a sounding gives it\naltitude_m,speed_mps,direction_deg\n",
    );
    for h in [19_000.0f64, 20_000.0, 35_000.0, 36_000.0] {
        let speed = 10.0 + 20.0 * (h - 20_000.0) / 15_000.0;
        text.push_str(&format!("{h},{speed},270\n"));
    }
    let wind = dir.join("west.csv");
    std::fs::write(&wind, &text).expect("write the table");
    let wind = wind.to_string_lossy().into_owned();
    let by_components = json(&sailtrim(&["analyze"], None));
    let by_csv = json(&sailtrim(&["analyze", "--wind", &wind], None));
    assert_same_numbers(&by_components, &by_csv, 1e-12, "");

    let bad = dir.join("bad.csv");
    std::fs::write(
        &bad,
        "altitude_m,speed_mps,direction_deg\n20000,10,270\n35000,fast,270\n",
    )
    .expect("write the table");
    let bad = bad.to_string_lossy().into_owned();
    fails_with(
        &sailtrim(&["analyze", "--wind", &bad], None),
        &["line 3", "`speed_mps` must be a number", "bad.csv"],
    );
    // The rows are the request's: their rules are the JSON rows' rules.
    let falling = dir.join("falling.csv");
    std::fs::write(
        &falling,
        "altitude_m,east_mps,north_mps\n35000,30,0\n20000,10,0\n",
    )
    .expect("write the table");
    let falling = falling.to_string_lossy().into_owned();
    fails_with(
        &sailtrim(&["analyze", "--wind", &falling], None),
        &["/wind/profile/1/altitude_m"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
