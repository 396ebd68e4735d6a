//! The design studies of `docs/studies/`, run again: the thesis's chapter-5
//! conclusions hold on their results, the closed form bounds the full model
//! from above, and the committed CSV files are what the code gives now.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use sailtrim::study;
use sailtrim::wire::table::Table;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/studies")
}

/// Each study runs once for all the tests that read it.
fn table(name: &str) -> &'static Table {
    static TABLES: OnceLock<Vec<(String, Table)>> = OnceLock::new();
    let tables = TABLES.get_or_init(|| {
        study::files(&dir())
            .expect("the studies directory")
            .into_iter()
            .map(|path| {
                let s = study::read(&path).expect("a study file");
                let out = study::run(&s, &path, 2).expect("the study runs");
                let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
                (stem, out.table)
            })
            .collect()
    });
    &tables
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no study {name}"))
        .1
}

/// The rows of one value of `column`, as (key, row) with cells by name.
struct View<'a> {
    t: &'a Table,
}

impl View<'_> {
    fn get(&self, row: &[String], column: &str) -> f64 {
        let i = self
            .t
            .column(column)
            .unwrap_or_else(|| panic!("no column {column}"));
        row[i].parse().unwrap_or(f64::NAN)
    }

    fn text<'r>(&self, row: &'r [String], column: &str) -> &'r str {
        let i = self
            .t
            .column(column)
            .unwrap_or_else(|| panic!("no column {column}"));
        &row[i]
    }

    /// `y` against `x` for the rows whose `key` column equals `value`, sorted by x.
    fn line(&self, key: &str, value: &str, x: &str, y: &str) -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = self
            .t
            .rows
            .iter()
            .filter(|r| self.text(r, key) == value && self.text(r, "status") == "ok")
            .map(|r| (self.get(r, x), self.get(r, y)))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    }

    fn keys(&self, key: &str) -> Vec<String> {
        let mut k: Vec<String> = Vec::new();
        for r in &self.t.rows {
            let v = self.text(r, key).to_string();
            if !k.contains(&v) {
                k.push(v);
            }
        }
        k
    }
}

/// Linear interpolation of y at x on a line sorted by x.
fn at(line: &[(f64, f64)], x: f64) -> f64 {
    let w = line
        .windows(2)
        .find(|w| (w[0].0..=w[1].0).contains(&x))
        .unwrap_or_else(|| panic!("{x} outside {:?}", line.first().zip(line.last())));
    w[0].1 + (w[1].1 - w[0].1) * (x - w[0].0) / (w[1].0 - w[0].0)
}

#[test]
fn induced_drag_raises_the_angle_of_attack_needed_for_a_drift() {
    let t = table("aspect-ratio");
    let v = View { t };
    let ars = v.keys("candidate");
    assert_eq!(ars.len(), 6);
    // In order of aspect ratio: α at a given drift falls, and the drift at a
    // given CL rises, as the span grows and the downwash (and induced drag) shrinks.
    let mut previous: Option<(f64, f64, f64)> = None;
    for ar in &ars {
        let alpha_at_drift = at(
            &v.line("candidate", ar, "cross_wind_drift_mps", "alpha_deg"),
            2.5,
        );
        let drift = v.line("candidate", ar, "/control/value", "cross_wind_drift_mps");
        let drift_at = at(&drift, 0.8);
        let cd = at(&v.line("candidate", ar, "/control/value", "CD"), 0.8);
        if let Some((a, d, c)) = previous {
            assert!(
                alpha_at_drift < a - 0.2,
                "{ar}: α {alpha_at_drift:.3}° not below {a:.3}°"
            );
            assert!(drift_at > d, "{ar}: drift {drift_at} not above {d}");
            assert!(cd < c, "{ar}: CD {cd} not below {c}");
        }
        previous = Some((alpha_at_drift, drift_at, cd));
    }
}

#[test]
fn tether_location_moves_the_trim_elevator_and_the_drift_only_at_high_cl() {
    let t = table("tether-location");
    let v = View { t };
    let xs = v.keys("/sail/tether_point_m/0");
    assert_eq!(xs.len(), 5);
    let at_cl = |x: &str, col: &str, cl: f64| {
        at(
            &v.line("/sail/tether_point_m/0", x, "/control/value", col),
            cl,
        )
    };
    // The elevator: a tether further aft needs less down-elevator, by degrees.
    let elevators: Vec<f64> = xs.iter().map(|x| at_cl(x, "elevator_deg", 0.8)).collect();
    for w in elevators.windows(2) {
        assert!(w[1] > w[0] + 0.5, "elevator at CL 0.8 {elevators:?}");
    }
    // The drift: a spread of parts in ten thousand at low CL, ten times more at CL 1.
    let spread = |cl: f64| {
        let d: Vec<f64> = xs
            .iter()
            .map(|x| at_cl(x, "cross_wind_drift_mps", cl))
            .collect();
        let (lo, hi) = d
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
        (hi - lo) / hi
    };
    let (low, high) = (spread(0.3), spread(1.0));
    assert!(low < 1e-3, "drift spread at CL 0.3: {low:e}");
    assert!(
        high > 10.0 * low,
        "drift spread at CL 1.0 {high:e} against {low:e} at 0.3"
    );
    assert!(high < 0.01, "still marginal at CL 1.0: {high:e}");
}

#[test]
fn more_mass_and_more_area_both_help_with_diminishing_returns() {
    let t = table("mass-area");
    let v = View { t };
    let masses = ["10 kg", "20 kg", "40 kg", "60 kg", "90 kg"];
    // Area at each mass: the best drift rises, by less per m² each step.
    for m in masses {
        let line = v.line("candidate", m, "reference_area_m2", "cross_wind_drift_mps");
        assert_eq!(line.len(), 5, "{m}");
        let slopes: Vec<f64> = line
            .windows(2)
            .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
            .collect();
        assert!(slopes.iter().all(|s| *s > 0.0), "{m}: {line:?}");
        for s in slopes.windows(2) {
            assert!(
                s[1] < s[0],
                "{m}: returns not diminishing, slopes {slopes:?}"
            );
        }
    }
    // Mass at each area.
    let areas = v.keys("reference_area_m2");
    let mut checked = 0;
    for a in &areas {
        let mut line: Vec<(f64, f64)> = v
            .line(
                "reference_area_m2",
                a,
                "/sail/mass_kg",
                "cross_wind_drift_mps",
            )
            .into_iter()
            .collect();
        line.dedup_by(|p, q| p.0 == q.0);
        if line.len() < 5 {
            continue;
        }
        checked += 1;
        let slopes: Vec<f64> = line
            .windows(2)
            .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
            .collect();
        assert!(slopes.iter().all(|s| *s > 0.0), "S {a}: {line:?}");
        for s in slopes.windows(2) {
            assert!(s[1] < s[0], "S {a}: slopes {slopes:?}");
        }
    }
    assert_eq!(checked, 5);
    // Every point is at a limit of the sail, never an interior optimum here.
    for r in &t.rows {
        assert_eq!(v.text(r, "binding_constraint"), "section_cl_max");
    }
    // The Helios-like ratio (3.3 kg/m²) also gains with size.
    let helios = v.line(
        "candidate",
        "Helios-like 3.3 kg/m²",
        "reference_area_m2",
        "cross_wind_drift_mps",
    );
    assert!(helios.windows(2).all(|w| w[1].1 > w[0].1), "{helios:?}");
}

#[test]
fn a_longer_mass_arm_rights_the_sail_and_raises_drift_and_margin() {
    let t = table("spanwise-cm");
    let v = View { t };
    for m in ["10 kg", "50 kg"] {
        for y in ["cross_wind_drift_mps", "static_margin"] {
            let line = v.line("candidate", m, "mass_arm_m", y);
            assert!(line.len() >= 7, "{m}: {line:?}");
            assert!(
                line.windows(2).all(|w| w[1].1 > w[0].1),
                "{m} {y}: {line:?}"
            );
        }
    }
    // The heavier sail drifts further at every arm both can fly.
    let light = v.line("candidate", "10 kg", "mass_arm_m", "cross_wind_drift_mps");
    let heavy = v.line("candidate", "50 kg", "mass_arm_m", "cross_wind_drift_mps");
    for (x, d) in &light {
        assert!(at(&heavy, *x) > *d);
    }
}

#[test]
fn the_closed_form_bounds_the_full_model_from_above() {
    let mut compared = 0;
    for name in [
        "aspect-ratio",
        "tether-location",
        "mass-area",
        "spanwise-cm",
    ] {
        let t = table(name);
        let v = View { t };
        for r in t.rows.iter().filter(|r| v.text(r, "status") == "ok") {
            let drift = v.get(r, "cross_wind_drift_mps");
            let best = v.get(r, "closed_form_max_drift_mps");
            assert!(
                drift < best,
                "{name} row {}: {drift} ≥ closed-form maximum {best}",
                r[0]
            );
            let same_cl = v.get(r, "closed_form_drift_mps");
            if same_cl.is_finite() {
                assert!(
                    drift < same_cl,
                    "{name} row {}: {drift} ≥ closed form {same_cl}",
                    r[0]
                );
            }
            compared += 1;
        }
    }
    assert!(compared > 200, "{compared} points compared");
}

#[test]
fn the_committed_tables_are_what_the_code_gives() {
    for path in study::files(&dir()).expect("studies") {
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let csv = path.with_extension("csv");
        let text = std::fs::read_to_string(&csv).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; run `cargo run --release -- studies`",
                csv.display()
            )
        });
        let committed = Table::from_csv(&text).expect("a CSV table");
        let now = table(&stem);
        assert_eq!(
            committed.header, now.header,
            "{stem}: columns changed; regenerate"
        );
        assert_eq!(
            committed.rows.len(),
            now.rows.len(),
            "{stem}: rows changed; regenerate"
        );
        for (a, b) in committed.rows.iter().zip(&now.rows) {
            for ((h, x), y) in committed.header.iter().zip(a).zip(b) {
                let same = match (x.parse::<f64>(), y.parse::<f64>()) {
                    // Solver tolerance and SIMD paths differ in the last digits.
                    (Ok(p), Ok(q)) => (p - q).abs() <= 1e-6 * p.abs().max(q.abs()).max(1.0),
                    _ => x == y || h == "error_detail" || h == "iterations",
                };
                assert!(
                    same || h == "iterations",
                    "{stem} row {} column {h}: committed {x}, now {y}; regenerate with `cargo run --release -- studies`",
                    a[0]
                );
            }
        }
    }
}

/// Issue 13: statically stable is not dynamically stable. On the reference
/// sail at CL 0.8, every centre of mass from 30 % to 100 % of the span has a
/// positive static margin for every tether position, yet with the mass far
/// out (≥ 80 % of the span) a roll oscillation grows; with the mass at
/// 40–70 % of the span every mode decays, the least-damped one the lightly
/// damped yaw of the sail about its normal.
#[test]
fn a_statically_stable_sail_can_be_dynamically_unstable() {
    let t = table("dynamic-stability");
    let v = View { t };
    let mut disagree = 0;
    for tether in v.keys("/sail/tether_point_m/0") {
        let rows: Vec<&Vec<String>> = t
            .rows
            .iter()
            .filter(|r| v.text(r, "/sail/tether_point_m/0") == tether)
            .collect();
        assert_eq!(rows.len(), 9);
        for r in &rows {
            assert_eq!(v.text(r, "status"), "ok", "tether {tether} row {}", r[0]);
            let arm = v.get(r, "mass_arm_m");
            let margin = v.get(r, "static_margin");
            let zeta = v.get(r, "least_damping_ratio");
            let dynamic = v.text(r, "dynamically_stable") == "true";
            // The verdict and the least damping ratio say the same thing.
            assert_eq!(dynamic, zeta > 0.0, "row {}", r[0]);
            if arm >= 6.3 {
                assert!(
                    margin > 0.1 && !dynamic,
                    "row {}: margin {margin}, ζ {zeta}",
                    r[0]
                );
                assert!(v.text(r, "least_damped_mode").contains("roll"));
                disagree += 1;
            }
            if (3.1..=5.7).contains(&arm) {
                assert!(
                    margin > 0.0 && dynamic,
                    "row {}: margin {margin}, ζ {zeta}",
                    r[0]
                );
                assert!(zeta < 0.01, "row {}: ζ {zeta}", r[0]);
            }
        }
        // Moving the mass out from 80 % to 100 % of the span, the roll mode's
        // damping falls further while the static margin stays well above 0.1.
        let zeta = v.line(
            "/sail/tether_point_m/0",
            &tether,
            "mass_arm_m",
            "least_damping_ratio",
        );
        let outer: Vec<f64> = zeta.iter().filter(|p| p.0 >= 6.3).map(|p| p.1).collect();
        assert!(outer.windows(2).all(|w| w[1] < w[0]), "{zeta:?}");
    }
    assert_eq!(disagree, 15);
}
