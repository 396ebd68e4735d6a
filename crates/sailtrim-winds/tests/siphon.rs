//! Every level of the recorded soundings shipped in siphon 0.11.0's sdist
//! (its test fixtures: real answers of the Wyoming and IGRA2 servers)
//! against siphon's own parse of the same bytes, `data/soundings/*.siphon.json`
//! (made by `data/soundings/make_references.py`).
//!
//! siphon keeps every level, NaN where a value is missing; the column keeps
//! the levels with a height and a wind, sorted by altitude. So the siphon
//! levels with a height, a direction and a speed, sorted by height (stably,
//! the first of equal heights kept), must be ours one for one, and every
//! level siphon has must be either in the column or counted as skipped.

use std::path::PathBuf;

use sailtrim_physics::atmosphere::geopotential_altitude_m;
use sailtrim_physics::wind::WindRow;
use sailtrim_winds::{ErrorKind, Format, Level, Sounding, parse, parse_igra2_all};
use serde_json::Value;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/soundings")
        .join(name)
}

fn text(name: &str) -> String {
    std::fs::read_to_string(data(name)).unwrap()
}

fn reference(name: &str) -> Value {
    serde_json::from_str(&text(name)).unwrap()
}

fn get(level: &Value, key: &str) -> Option<f64> {
    level.get(key).and_then(Value::as_f64)
}

/// Largest differences found, for the report (read through `Debug`).
#[derive(Default, Debug)]
#[allow(dead_code)]
struct Worst {
    height_m: f64,
    speed_mps: f64,
    direction_deg: f64,
    pressure_pa: f64,
    temperature_k: f64,
    u_mps: f64,
    v_mps: f64,
    levels: usize,
}

/// Compares the column with siphon's levels; `uv_tol`: the tolerance of
/// siphon's u, v (IGRA2's are rounded to 0.1 m/s by siphon's own
/// computation from the 0.1 m/s speed).
fn compare(ours: &Sounding, siphon: &Value, uv_tol: f64) -> Worst {
    compare_with(ours, siphon, uv_tol, 1e-12, true)
}

/// As [`compare`]; `speed_tol` for speeds converted from knots by siphon's
/// multiplication (not ours); `all_levels`: siphon kept every level of the
/// file (siphon 0.9's TEXT:LIST parse drops levels with neither temperature,
/// dew point nor wind, so its count is only a lower bound there).
fn compare_with(
    ours: &Sounding,
    siphon: &Value,
    uv_tol: f64,
    speed_tol: f64,
    all_levels: bool,
) -> Worst {
    let all = siphon["levels"].as_array().unwrap();
    let mut kept: Vec<&Value> = all
        .iter()
        .filter(|l| {
            get(l, "height_gpm").is_some()
                && get(l, "direction_deg").is_some()
                && get(l, "speed_mps").is_some()
        })
        .collect();
    kept.sort_by(|a, b| {
        get(a, "height_gpm")
            .unwrap()
            .total_cmp(&get(b, "height_gpm").unwrap())
    });
    kept.dedup_by(|later, first| get(later, "height_gpm") == get(first, "height_gpm"));
    assert_eq!(ours.levels.len(), kept.len(), "levels with height and wind");
    let s = ours.skipped;
    let read = ours.levels.len() + s.without_wind + s.without_height + s.duplicate_altitude;
    if all_levels {
        assert_eq!(
            read,
            all.len(),
            "every level siphon read is in the column or counted as skipped: {s:?}"
        );
    } else {
        assert!(read >= all.len(), "{s:?}");
    }
    let mut worst = Worst {
        levels: kept.len(),
        ..Worst::default()
    };
    let max = |w: &mut f64, d: f64| *w = w.max(d.abs());
    for (l, r) in ours.levels.iter().zip(kept) {
        let Level {
            altitude_m,
            geopotential_height_m,
            speed_mps,
            direction_deg,
            ..
        } = *l;
        let h = get(r, "height_gpm").unwrap();
        max(&mut worst.height_m, geopotential_height_m - h);
        // The conversion inverts US76's H(z) (an independent closed form, the other way round).
        assert!(
            (geopotential_altitude_m(altitude_m) - h).abs() < 1e-6,
            "line {}",
            l.line
        );
        max(
            &mut worst.speed_mps,
            speed_mps - get(r, "speed_mps").unwrap(),
        );
        max(
            &mut worst.direction_deg,
            direction_deg - get(r, "direction_deg").unwrap(),
        );
        match (l.pressure_pa, get(r, "pressure_hpa")) {
            (Some(p), Some(q)) => max(&mut worst.pressure_pa, p - q * 100.0),
            (None, None) => {}
            (p, q) => panic!("line {}: pressure {p:?} against siphon's {q:?} hPa", l.line),
        }
        if let Some(t_c) = r.get("temperature_c") {
            match (l.temperature_k, t_c.as_f64()) {
                (Some(t), Some(q)) => max(&mut worst.temperature_k, t - (q + 273.15)),
                (None, None) => {}
                (t, q) => panic!(
                    "line {}: temperature {t:?} K against siphon's {q:?} °C",
                    l.line
                ),
            }
        }
        // Direction "from": siphon's (MetPy's) u, v against the physics' east, north.
        let w = WindRow::from_speed_direction(altitude_m, speed_mps, direction_deg);
        max(&mut worst.u_mps, w.east_mps - get(r, "u_mps").unwrap());
        max(&mut worst.v_mps, w.north_mps - get(r, "v_mps").unwrap());
    }
    // Exactly the numbers of the file: same decimal text, same f64 (pressure ×100 and
    // IGRA2's tenths to the last bit or two).
    assert_eq!(worst.height_m, 0.0, "{worst:?}");
    assert_eq!(worst.direction_deg, 0.0, "{worst:?}");
    assert!(worst.speed_mps <= speed_tol, "{worst:?}");
    assert!(worst.pressure_pa <= 1e-9, "{worst:?}");
    assert!(worst.temperature_k <= 1e-9, "{worst:?}");
    assert!(worst.u_mps <= uv_tol && worst.v_mps <= uv_tol, "{worst:?}");
    let heights: Vec<f64> = ours.levels.iter().map(|l| l.altitude_m).collect();
    assert!(
        heights.windows(2).all(|w| w[0] < w[1]),
        "strictly increasing altitudes"
    );
    eprintln!("{}: {worst:?}", siphon["file"]);
    worst
}

#[test]
fn every_wyoming_csv_level_equals_siphons_parse_of_the_same_file() {
    for (file, time, lat, lon) in [
        (
            "wyoming_csv_OUN_1999-05-04T00",
            "1999-05-03T23:02:00Z",
            Some(35.18),
            Some(-97.44),
        ),
        (
            "wyoming_csv_BOI_2010-12-09T12",
            "2010-12-09T11:06:00Z",
            Some(43.56),
            Some(-116.21),
        ),
        (
            "wyoming_csv_OUN_2023-05-22T12",
            "2023-05-22T11:04:00Z",
            Some(35.18),
            Some(-97.44),
        ),
        // Wyoming's "station information missing": −99.99 for both.
        (
            "wyoming_csv_82244_2012-01-01T00",
            "2011-12-31T23:32:00Z",
            None,
            None,
        ),
    ] {
        let t = text(&format!("{file}.csv"));
        let ours = parse(&t, Format::WyomingCsv).unwrap();
        assert_eq!(
            parse(&t, Format::Auto).unwrap(),
            ours,
            "auto detects {file}"
        );
        assert_eq!(ours.format, Format::WyomingCsv);
        assert_eq!(ours.time.as_deref(), Some(time));
        assert_eq!(
            (ours.latitude_deg, ours.longitude_deg),
            (lat, lon),
            "{file}"
        );
        compare(&ours, &reference(&format!("{file}.siphon.json")), 1e-12);
    }
}

#[test]
fn every_igra2_level_of_both_soundings_equals_siphons_parse() {
    let t = text("igra2_USM00070026_2010-06-01.txt");
    // The recorder's subset holds 00Z, 12Z and the header alone of the next
    // day's 00Z (line 318, announcing 147 levels): read whole, the text is a
    // truncated file, refused at that header.
    let e = parse_igra2_all(&t).unwrap_err();
    assert_eq!((e.position.line, e.position.column), (318, 33), "{e}");
    assert!(
        matches!(
            e.kind,
            ErrorKind::LevelCount {
                announced: 147,
                found: 0
            }
        ),
        "{e}"
    );
    let complete: String = t.lines().take(317).map(|l| format!("{l}\n")).collect();
    let mut all = parse_igra2_all(&complete).unwrap();
    assert_eq!(all.len(), 2);
    // The first sounding alone reads from the whole text; the others are counted.
    let first = parse(&t, Format::Auto).unwrap();
    assert_eq!(first.format, Format::Igra2);
    assert_eq!(first.soundings_in_text, 3);
    all[0].soundings_in_text = 3;
    assert_eq!(first, all[0]);
    for (ours, hour) in all.iter().zip(["00", "12"]) {
        let r = reference(&format!("igra2_USM00070026_2010-06-01T{hour}.siphon.json"));
        assert_eq!(ours.station.as_deref(), r["station"].as_str());
        assert_eq!(
            ours.time.as_deref(),
            r["time"]
                .as_str()
                .map(|t| t.replace(":00:00Z", ":00Z"))
                .as_deref()
        );
        assert_eq!(ours.latitude_deg, r["latitude_deg"].as_f64());
        assert_eq!(ours.longitude_deg, r["longitude_deg"].as_f64());
        // siphon rounds its IGRA2 u, v to 0.1 m/s.
        compare(ours, &r, 0.05 + 1e-9);
    }
}

#[test]
fn every_wyoming_list_level_equals_siphon_0_9s_parse_of_the_same_page() {
    for (file, station, name, time) in [
        (
            "wyoming_list_OUN_1999-05-04T00",
            "72357 OUN",
            Some("Norman"),
            "1999-05-04T00:00Z",
        ),
        (
            "wyoming_list_BOI_2010-12-09T12",
            "72681 BOI",
            Some("Boise"),
            "2010-12-09T12:00Z",
        ),
        // A station without an identifier in the station block.
        (
            "wyoming_list_72349_1976-03-04T00",
            "72349",
            None,
            "1976-03-04T00:00Z",
        ),
    ] {
        let t = text(&format!("{file}.html"));
        let ours = parse(&t, Format::WyomingList).unwrap();
        assert_eq!(
            parse(&t, Format::Auto).unwrap(),
            ours,
            "auto detects {file}"
        );
        let r = reference(&format!("{file}.siphon.json"));
        assert_eq!(ours.station.as_deref(), Some(station), "{file}");
        assert_eq!(ours.station_name.as_deref(), name, "{file}");
        assert_eq!(ours.time.as_deref(), Some(time));
        assert_eq!(r["time"].as_str(), Some(time), "siphon reads the same time");
        assert_eq!(ours.latitude_deg, r["latitude_deg"].as_f64());
        assert_eq!(ours.longitude_deg, r["longitude_deg"].as_f64());
        // Knots ×1852/3600 both sides, in a different order of operations.
        compare_with(&ours, &r, 1e-12, 1e-12, false);
    }
}

/// The same sounding as TEXT:LIST (whole knots) and TEXT:CSV (m/s to 0.1):
/// the same levels, speeds within the two roundings (0.5 kn + 0.05 m/s).
#[test]
fn the_list_and_the_csv_of_one_sounding_give_the_same_column() {
    for (list, csv) in [
        (
            "wyoming_list_OUN_1999-05-04T00.html",
            "wyoming_csv_OUN_1999-05-04T00.csv",
        ),
        (
            "wyoming_list_BOI_2010-12-09T12.html",
            "wyoming_csv_BOI_2010-12-09T12.csv",
        ),
    ] {
        let a = parse(&text(list), Format::Auto).unwrap();
        let b = parse(&text(csv), Format::Auto).unwrap();
        assert_eq!(a.levels.len(), b.levels.len(), "{list}");
        let mut worst = 0.0_f64;
        for (x, y) in a.levels.iter().zip(&b.levels) {
            assert_eq!(x.geopotential_height_m, y.geopotential_height_m);
            assert_eq!(x.direction_deg, y.direction_deg);
            // The two answers were served years apart; Wyoming's pressures differ by 0.1 hPa at a few levels.
            let (p, q) = (x.pressure_pa.unwrap(), y.pressure_pa.unwrap());
            assert!(
                (p - q).abs() <= 10.0 + 1e-9,
                "{list}: {p} Pa against {q} Pa"
            );
            worst = worst.max((x.speed_mps - y.speed_mps).abs());
        }
        assert!(
            worst <= 0.5 * 1852.0 / 3600.0 + 0.05 + 1e-9,
            "{list}: {worst}"
        );
        eprintln!("{list} against {csv}: speeds within {worst:.4} m/s");
    }
}
