//! The command line, end to end: the binary's JSON output and its answers to
//! bad input (a message naming the field by JSON pointer or the AVL line,
//! exit status 2, never a panic).

use std::io::Write;
use std::process::{Command, Output, Stdio};

use serde_json::Value;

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
