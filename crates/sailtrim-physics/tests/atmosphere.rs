//! Tests of `sailtrim_physics::atmosphere` (US Standard Atmosphere 1976 and gravity) against the
//! reference table `tests/data/us76.csv` (provenance in `tests/data/README.md`) and the hand-checkable
//! values of `physics.md` §3 and §11.

use sailtrim_physics::atmosphere::{
    AtmosphereError, EARTH_RADIUS_US76_M, G0_MPS2, GAS_CONSTANT_AIR_J_KG_K, GravityModel,
    MAX_ALTITUDE_M, density_kg_m3, geometric_altitude_m, geopotential_altitude_m, us76,
};

const US76_CSV: &str = include_str!("data/us76.csv");

/// Layer bases of `physics.md` §3: geopotential altitude [m], T_b [K], p_b [Pa] as printed there.
const LAYER_BASES: [(f64, f64, f64); 7] = [
    (0.0, 288.15, 101_325.0),
    (11_000.0, 216.65, 22_632.06),
    (20_000.0, 216.65, 5_474.889),
    (32_000.0, 228.65, 868.0187),
    (47_000.0, 270.65, 110.9063),
    (51_000.0, 270.65, 66.93887),
    (71_000.0, 214.65, 3.956420),
];

fn rel_err(actual: f64, expected: f64) -> f64 {
    ((actual - expected) / expected).abs()
}

#[track_caller]
fn assert_rel(what: &str, actual: f64, expected: f64, tol: f64) {
    let err = rel_err(actual, expected);
    assert!(
        err <= tol,
        "{what}: got {actual:e}, expected {expected:e}, relative error {err:e} > {tol:e}"
    );
}

struct CsvRow {
    altitude_m: f64,
    temperature_k: f64,
    pressure_pa: f64,
    density_kg_m3: f64,
    speed_of_sound_mps: f64,
    dynamic_viscosity_pa_s: f64,
}

fn csv_rows() -> Vec<CsvRow> {
    let mut lines = US76_CSV.lines();
    let header = lines.next().expect("us76.csv has a header");
    assert_eq!(
        header,
        "altitude_m,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_mps,dynamic_viscosity_pa_s"
    );
    lines
        .filter(|line| !line.trim().is_empty())
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .map(|field| field.trim().parse().expect("numeric field in us76.csv"))
                .collect();
            assert_eq!(v.len(), 6, "six columns in us76.csv row {line:?}");
            CsvRow {
                altitude_m: v[0],
                temperature_k: v[1],
                pressure_pa: v[2],
                density_kg_m3: v[3],
                speed_of_sound_mps: v[4],
                dynamic_viscosity_pa_s: v[5],
            }
        })
        .collect()
}

#[test]
fn every_row_of_the_reference_table_is_reproduced() {
    let rows = csv_rows();
    assert_eq!(
        rows.len(),
        93,
        "0..=86 km in 1 km steps plus six layer-base rows"
    );

    // Largest relative error per quantity, below/at 80 km and above 80 km.
    let names = ["T", "p", "rho", "mu", "a"];
    let mut worst_low = [0.0_f64; 5];
    let mut worst_high = [0.0_f64; 5];
    for row in &rows {
        let s = us76(row.altitude_m).expect("every table altitude is in range");
        assert_eq!(s.altitude_m, row.altitude_m);
        let errs = [
            rel_err(s.temperature_k, row.temperature_k),
            rel_err(s.pressure_pa, row.pressure_pa),
            rel_err(s.density_kg_m3, row.density_kg_m3),
            rel_err(s.dynamic_viscosity_pa_s, row.dynamic_viscosity_pa_s),
            rel_err(s.speed_of_sound_mps, row.speed_of_sound_mps),
        ];
        // Up to 80 km every quantity to 1e-5. Above, the file's temperature is molecular-scale
        // (as is ours), but allow for the kinetic/molecular difference of the printed tables:
        // p and ρ to 1e-5, T and the quantities derived from T alone (μ, a) to 5e-4.
        let tols = if row.altitude_m <= 80_000.0 {
            [1e-5; 5]
        } else {
            [5e-4, 1e-5, 1e-5, 5e-4, 5e-4]
        };
        let worst = if row.altitude_m <= 80_000.0 {
            &mut worst_low
        } else {
            &mut worst_high
        };
        for (i, (&err, &tol)) in errs.iter().zip(&tols).enumerate() {
            assert!(
                err <= tol,
                "{} at {} m: relative error {err:e} > {tol:e} (got {s:?})",
                names[i],
                row.altitude_m
            );
            worst[i] = worst[i].max(err);
        }
    }
    for (i, name) in names.iter().enumerate() {
        eprintln!(
            "us76 vs us76.csv, max relative error of {name}: {:.2e} (0-80 km), {:.2e} (81-86 km)",
            worst_low[i], worst_high[i]
        );
    }
}

#[test]
fn pinned_values_of_the_design_document_are_reproduced() {
    // physics.md §11: 5-significant-figure tables, so 1e-4 relative.
    let tol = 1e-4;
    assert_rel(
        "rho(20 km)",
        us76(20_000.0).unwrap().density_kg_m3,
        0.088910,
        tol,
    );
    let s35 = us76(35_000.0).unwrap();
    assert_rel("rho(35 km)", s35.density_kg_m3, 0.0084634, tol);
    assert_rel("T(35 km)", s35.temperature_k, 236.513, tol);
    assert_rel("p(35 km)", s35.pressure_pa, 574.59, tol);
    assert_rel(
        "rho(25 km)",
        us76(25_000.0).unwrap().density_kg_m3,
        0.040084,
        tol,
    );
    assert_rel(
        "rho(30 km)",
        us76(30_000.0).unwrap().density_kg_m3,
        0.018410,
        tol,
    );
    // Sea level, the defining values.
    let s0 = us76(0.0).unwrap();
    assert_eq!(s0.temperature_k, 288.15);
    assert_eq!(s0.pressure_pa, 101_325.0);
    assert_rel("rho(0)", s0.density_kg_m3, 1.2250, tol);
    assert_rel("a(0)", s0.speed_of_sound_mps, 340.294, tol);
    assert_rel("mu(0)", s0.dynamic_viscosity_pa_s, 1.7894e-5, tol);
}

#[test]
fn the_layer_base_values_are_those_of_the_design_table() {
    for &(h_b, t_b, p_b) in &LAYER_BASES {
        let z_b = geometric_altitude_m(h_b);
        let s = us76(z_b).unwrap();
        assert!(
            (s.geopotential_altitude_m - h_b).abs() <= 1e-8,
            "H at layer base {h_b} m"
        );
        assert_rel(&format!("T_b at H = {h_b} m"), s.temperature_k, t_b, 1e-12);
        // The table's p_b have 7 significant figures: its rounding is up to 2.2e-7 relative.
        assert_rel(&format!("p_b at H = {h_b} m"), s.pressure_pa, p_b, 2.5e-7);
        assert_rel(
            &format!("rho_b at H = {h_b} m"),
            s.density_kg_m3,
            p_b / (GAS_CONSTANT_AIR_J_KG_K * t_b),
            2.5e-7,
        );
    }
    // The top of the model: z = 86 km is H = 84 852.05 m, T = 186.946 K (molecular-scale).
    let top = us76(MAX_ALTITUDE_M).unwrap();
    assert_rel("H(86 km)", top.geopotential_altitude_m, 84_852.05, 1e-7);
    assert_rel("T(86 km)", top.temperature_k, 186.946, 1e-6);
    // The constants themselves.
    assert_rel("R", GAS_CONSTANT_AIR_J_KG_K, 287.0531, 2e-7);
    assert_eq!(GAS_CONSTANT_AIR_J_KG_K, 8.31432 / 0.0289644);
    assert_eq!(G0_MPS2, 9.80665);
    assert_eq!(EARTH_RADIUS_US76_M, 6_356_766.0);
}

/// The layer formulas of `physics.md` §3 evaluated at a geopotential altitude, reached through the
/// public API: `us76(geometric_altitude_m(x))` evaluates them at `H = x`.
fn density_with_geopotential_altitude(h_m: f64) -> f64 {
    let s = us76(geometric_altitude_m(h_m)).unwrap();
    assert_rel("H", s.geopotential_altitude_m, h_m, 1e-12);
    s.density_kg_m3
}

#[test]
fn feeding_geometric_altitude_as_geopotential_would_be_caught() {
    for (z_m, table_rho, min_wrong) in [(20_000.0, 0.088910, 0.005), (35_000.0, 0.0084634, 0.02)] {
        // The mistake: the geometric altitude used as H in the layer formulas.
        let wrong = density_with_geopotential_altitude(z_m);
        let wrong_err = rel_err(wrong, table_rho);
        assert!(
            wrong_err > min_wrong,
            "at {z_m} m the geometric-as-geopotential density {wrong} differs from the table \
             {table_rho} by only {wrong_err:e}; the test could not tell the two apart"
        );
        // What us76() does: convert first. It must match the reference table to 1e-5.
        let row = csv_rows()
            .into_iter()
            .find(|row| row.altitude_m == z_m)
            .expect("table row");
        assert_rel(
            &format!("rho({z_m} m) vs us76.csv"),
            density_kg_m3(z_m).unwrap(),
            row.density_kg_m3,
            1e-5,
        );
        assert_rel(
            &format!("rho({z_m} m) vs physics.md"),
            density_kg_m3(z_m).unwrap(),
            table_rho,
            1e-4,
        );
    }
}

#[test]
fn geopotential_and_geometric_altitude_are_inverse_conversions() {
    // Known values (physics.md §9): z = 20 km is H = 19.937 km; H = 20 km is z = 20.063 km.
    assert_rel(
        "H(20 km)",
        geopotential_altitude_m(20_000.0),
        19_937.27,
        1e-6,
    );
    assert_rel(
        "z(H = 20 km)",
        geometric_altitude_m(20_000.0),
        20_063.12,
        1e-6,
    );
    assert_eq!(geopotential_altitude_m(0.0), 0.0);
    assert_eq!(geometric_altitude_m(0.0), 0.0);
    let mut z_m: f64 = 0.0;
    while z_m <= MAX_ALTITUDE_M {
        let h_m = geopotential_altitude_m(z_m);
        assert!(h_m <= z_m, "H ≤ z at {z_m} m");
        let back = geometric_altitude_m(h_m);
        assert!(
            (back - z_m).abs() <= 1e-8,
            "round trip at {z_m} m gave {back} m"
        );
        let there = geopotential_altitude_m(geometric_altitude_m(z_m));
        assert!(
            (there - z_m).abs() <= 1e-8,
            "reverse round trip at {z_m} m gave {there} m"
        );
        z_m += 250.0;
    }
}

#[test]
fn gravity_follows_the_inverse_square_law_with_the_design_constants() {
    let g = GravityModel::default();
    assert_eq!(g.gravitational_constant, 6.67430e-11);
    assert_eq!(g.earth_mass_kg, 5.9722e24);
    assert_eq!(g.earth_radius_m, 6.371e6);
    assert_rel("g(20 km)", g.gravity_mps2(20_000.0), 9.758935, 1e-6);
    assert_rel("g(35 km)", g.gravity_mps2(35_000.0), 9.713286, 1e-6);
    assert_rel(
        "g(0)",
        g.gravity_mps2(0.0),
        6.67430e-11 * 5.9722e24 / (6.371e6 * 6.371e6),
        1e-15,
    );
    // Overrides are honoured.
    let bigger = GravityModel {
        earth_radius_m: 2.0 * 6.371e6,
        ..g
    };
    assert_rel(
        "g with doubled radius",
        bigger.gravity_mps2(0.0),
        g.gravity_mps2(0.0) / 4.0,
        1e-15,
    );
}

#[test]
fn altitudes_outside_the_model_and_non_numbers_are_refused_with_a_typed_error() {
    // Both ends are inside.
    assert!(us76(0.0).is_ok());
    assert!(us76(MAX_ALTITUDE_M).is_ok());
    for bad in [
        -1.0,
        -1e-9,
        -100_000.0,
        86_000.001,
        100_000.0,
        1e300,
        f64::MAX,
        f64::MIN,
    ] {
        assert_eq!(
            us76(bad),
            Err(AtmosphereError::OutOfRange { altitude_m: bad })
        );
        assert_eq!(
            density_kg_m3(bad),
            Err(AtmosphereError::OutOfRange { altitude_m: bad })
        );
    }
    let just_above = MAX_ALTITUDE_M.next_up();
    assert_eq!(
        us76(just_above),
        Err(AtmosphereError::OutOfRange {
            altitude_m: just_above
        })
    );
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(us76(bad), Err(AtmosphereError::NotFinite));
        assert_eq!(density_kg_m3(bad), Err(AtmosphereError::NotFinite));
    }
    // The messages state the valid range.
    let out = AtmosphereError::OutOfRange { altitude_m: -5.0 }.to_string();
    assert!(
        out.contains("0–86 000 m") && out.contains("geometric") && out.contains("-5"),
        "{out}"
    );
    let nan = AtmosphereError::NotFinite.to_string();
    assert!(
        nan.contains("0–86 000 m") && nan.contains("geometric"),
        "{nan}"
    );
}

#[test]
fn every_layer_boundary_is_continuous() {
    let delta_m = 1e-6;
    for &(h_b, _, _) in &LAYER_BASES[1..] {
        let z_b = geometric_altitude_m(h_b);
        let below = us76(z_b - delta_m).unwrap();
        let above = us76(z_b + delta_m).unwrap();
        // Make sure the two points really are in different layers.
        assert!(below.geopotential_altitude_m < h_b && above.geopotential_altitude_m > h_b);
        let pairs = [
            ("T", below.temperature_k, above.temperature_k),
            ("p", below.pressure_pa, above.pressure_pa),
            ("rho", below.density_kg_m3, above.density_kg_m3),
            (
                "mu",
                below.dynamic_viscosity_pa_s,
                above.dynamic_viscosity_pa_s,
            ),
            ("a", below.speed_of_sound_mps, above.speed_of_sound_mps),
        ];
        for (name, left, right) in pairs {
            assert_rel(
                &format!("{name} across the layer base at H = {h_b} m"),
                left,
                right,
                1e-9,
            );
        }
    }
}

#[test]
fn pressure_and_density_decrease_monotonically_with_altitude() {
    let mut previous = us76(0.0).unwrap();
    let mut z_m = 100.0;
    while z_m <= MAX_ALTITUDE_M {
        let s = us76(z_m).unwrap();
        assert!(s.pressure_pa < previous.pressure_pa, "p at {z_m} m");
        assert!(s.density_kg_m3 < previous.density_kg_m3, "rho at {z_m} m");
        assert!(
            s.temperature_k > 180.0 && s.temperature_k <= 288.15,
            "T at {z_m} m"
        );
        previous = s;
        z_m += 100.0;
    }
}
