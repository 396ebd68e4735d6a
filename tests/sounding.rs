//! Soundings as the analysis's wind (`wind.sounding`, `--wind FILE`): the
//! same conversion as the wind table, errors at `/wind/sounding/text` with
//! the line and column, and a warning saying what the data cover.

use std::process::Command;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

use sailtrim::api::{AppState, Config, app};

fn sounding(name: &str) -> String {
    let path = format!(
        "{}/crates/sailtrim-winds/tests/data/soundings/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).expect("a recorded sounding")
}

fn reference() -> Value {
    serde_json::to_value(sailtrim::reference::analysis_request()).expect("serialisable")
}

async fn analyze(body: &Value) -> (StatusCode, Value) {
    let req = Request::post("/v1/analyze")
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(body.to_string()))
        .expect("a request");
    let config = Config {
        workers: 1,
        queue: 2,
        ..Config::default()
    };
    let response = app(AppState::new(config))
        .oneshot(req)
        .await
        .expect("an answer");
    let status = response.status();
    let bytes = response
        .into_body()
        .collect()
        .await
        .expect("a body")
        .to_bytes();
    (status, serde_json::from_slice(&bytes).expect("JSON"))
}

fn with_sounding(format: &str, text: &str) -> Value {
    let mut r = reference();
    r["wind"] = json!({"sounding": {"format": format, "text": text}});
    r
}

/// The sounding's levels as a `wind.profile` of speed/direction rows, read by
/// the winds crate directly.
fn as_rows(text: &str) -> Value {
    let s = sailtrim_winds::parse(text, sailtrim_winds::Format::Auto).unwrap();
    let rows: Vec<Value> = s
        .levels
        .iter()
        .map(|l| json!({"altitude_m": l.altitude_m, "speed_mps": l.speed_mps, "direction_deg": l.direction_deg}))
        .collect();
    let mut r = reference();
    r["wind"] = json!({ "profile": rows });
    r
}

#[tokio::test]
async fn a_sounding_gives_the_analysis_of_its_levels_as_rows_and_says_what_its_data_cover() {
    // Boise 2010-12-09 12Z: winds up to 32 309 gpm (32 474 m), below the balloon's 35 km.
    let text = sounding("wyoming_csv_BOI_2010-12-09T12.csv");
    let (s, by_sounding) = analyze(&with_sounding("auto", &text)).await;
    assert_eq!(s, StatusCode::OK, "{by_sounding}");
    let (s, by_rows) = analyze(&as_rows(&text)).await;
    assert_eq!(s, StatusCode::OK, "{by_rows}");
    for part in ["trim", "guidance", "drift", "flags"] {
        assert_eq!(by_sounding[part], by_rows[part], "{part}");
    }
    assert_eq!(by_sounding["flags"]["outside_wind_table"], true);
    // Where the column came from, and what of the answer is beyond it.
    let src = &by_sounding["wind_source"];
    assert_eq!(src["kind"], "sounding", "{src}");
    assert_eq!(src["sounding"]["format"], "wyoming_csv");
    assert_eq!(src["sounding"]["time"], "2010-12-09T11:06:00Z");
    assert_eq!(src["beyond_data"], "hold");
    let top = src["data_altitude_range_m"][1].as_f64().unwrap();
    // 32 309 gpm at r0 = 6 356 766 m: z = r0·H/(r0 − H).
    let r0 = 6_356_766.0;
    assert!(
        (top - r0 * 32_309.0 / (r0 - 32_309.0)).abs() < 1e-6,
        "{top}"
    );
    let held = src["held"].as_array().unwrap();
    let balloon = by_sounding["state"]["balloon_altitude_m"].as_f64().unwrap();
    assert!(balloon > top);
    assert_eq!(held[0]["at"], "balloon");
    assert_eq!(held[0]["altitude_m"].as_f64(), Some(balloon));
    assert_eq!(held[0]["wind_of_altitude_m"].as_f64(), Some(top));
    // The rows give the same column and say so as rows.
    assert_eq!(by_rows["wind_source"]["kind"], "profile");
    assert_eq!(by_rows["wind_source"]["rows"], src["rows"]);
    assert_eq!(by_rows["wind_source"]["held"], src["held"]);
    let w = by_sounding["warnings"].as_array().unwrap();
    let m: Vec<&str> = w
        .iter()
        .filter(|w| w["pointer"] == "/wind/sounding")
        .map(|w| w["message"].as_str().unwrap())
        .collect();
    let m = m.join(" | ");
    for needle in [
        "wyoming_csv",
        "2010-12-09T11:06:00Z",
        "to 32474 m",
        &format!("the balloon at {balloon:.0} m (the wind of 32474 m held)"),
    ] {
        assert!(m.contains(needle), "{needle:?} not in {m}");
    }
    // `refuse`: the same request is a 422 naming the altitudes.
    let mut refuse = with_sounding("auto", &text);
    refuse["wind"]["beyond_data"] = json!("refuse");
    let (s, v) = analyze(&refuse).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["pointer"], "/wind/beyond_data");
    let m = v["errors"][0]["message"].as_str().unwrap();
    assert!(m.contains(&format!("the balloon at {balloon:.0} m")), "{m}");
    // The IGRA2 sounding of Utqiaġvik, by its format's name.
    let (s, v) = analyze(&with_sounding(
        "igra2",
        &sounding("igra2_USM00070026_2010-06-01.txt"),
    ))
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let m = v["warnings"].to_string();
    assert!(
        m.contains("station USM00070026 at 2010-06-01T00:00Z"),
        "{m}"
    );
}

#[tokio::test]
async fn the_built_in_table_covers_the_reference_design_and_refuse_lets_it_through() {
    let mut r = reference();
    r["wind"]["beyond_data"] = json!("refuse");
    let (s, v) = analyze(&r).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let src = &v["wind_source"];
    assert_eq!(src["kind"], "profile", "{src}");
    assert_eq!(src["beyond_data"], "refuse");
    assert_eq!(src["held"], json!([]));
    assert_eq!(v["flags"]["outside_wind_table"], false);
    let [lo, hi] = [0, 1].map(|i| src["data_altitude_range_m"][i].as_f64().unwrap());
    for at in ["balloon_altitude_m", "sail_altitude_m"] {
        let z = v["state"][at].as_f64().unwrap();
        assert!(lo <= z && z <= hi, "{at} {z} in {lo}..{hi}");
    }
}

#[tokio::test]
async fn a_malformed_sounding_is_a_422_at_its_text_naming_the_line_and_column() {
    let text = sounding("wyoming_list_OUN_1999-05-04T00.html").replacen("  160 ", "  1x0 ", 1);
    for format in ["auto", "wyoming_list"] {
        let (s, v) = analyze(&with_sounding(format, &text)).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
        let e = &v["errors"][0];
        assert_eq!(e["pointer"], "/wind/sounding/text");
        let m = e["message"].as_str().unwrap();
        assert!(
            m.contains("wyoming_list sounding: line 12, column 47: DRCT must be a number"),
            "{m}"
        );
    }
    // The wrong format named: no CSV header in a list page.
    let (s, v) = analyze(&with_sounding("wyoming_csv", &text)).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["pointer"], "/wind/sounding/text");
    // Both a table and a sounding: which one?
    let mut both = with_sounding("auto", &sounding("wyoming_csv_BOI_2010-12-09T12.csv"));
    both["wind"]["profile"] = reference()["wind"]["profile"].clone();
    let (s, v) = analyze(&both).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["pointer"], "/wind");
    // An unknown format name is the request's shape.
    let (s, _) = analyze(&with_sounding("grib2", "x")).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
}

#[test]
fn the_cli_reads_a_sounding_file_by_its_content() {
    let dir = format!(
        "{}/crates/sailtrim-winds/tests/data/soundings",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = Command::new(env!("CARGO_BIN_EXE_sailtrim"))
        .args([
            "analyze",
            "--wind",
            &format!("{dir}/wyoming_list_BOI_2010-12-09T12.html"),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = v["warnings"].to_string();
    assert!(
        m.contains("wyoming_list sounding of station 72681 BOI at 2010-12-09T12:00Z"),
        "{m}"
    );
    let src = &v["wind_source"]["sounding"];
    assert_eq!(src["station"], "72681 BOI", "{src}");
    assert_eq!(src["station_name"], "Boise");
    assert_eq!(src["time"], "2010-12-09T12:00Z");

    let bad =
        std::env::temp_dir().join(format!("sailtrim-bad-sounding-{}.txt", std::process::id()));
    let text =
        sounding("igra2_USM00070026_2010-06-01.txt").replacen("   12     0B", "   12     #B", 1);
    std::fs::write(&bad, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sailtrim"))
        .args(["analyze", "--wind", bad.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--wind") && stderr.contains("igra2 sounding: line 2, column 27"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}
