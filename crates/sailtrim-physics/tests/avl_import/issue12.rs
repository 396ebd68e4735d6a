//! Issue 12: every import mechanism on an AVL file of its own, and three
//! complete aircraft, against AVL 3.52 (optvl) on the same files.
//!
//! Inputs, airfoil files and numbers are in `tests/data/avl/issue12/`
//! (`generate_reference.py --issue12` wrote `reference.json`). A file with a
//! BODY is compared with AVL's run of the same file without the body (what
//! sailtrim models, with a warning); AVL's own body effect is printed.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::avl::{AvlFile, parse_avl_with};
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::vlm::{AeroResult, Condition, Sensitivity, VlmSystem};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/avl/issue12")
}

fn reference() -> serde_json::Value {
    let text = std::fs::read_to_string(dir().join("reference.json")).expect("reference.json");
    serde_json::from_str(&text).expect("reference.json parses")
}

/// Parses `name`, resolving AFILE names in the data folder as AVL would in its
/// working directory.
pub(crate) fn parse_case(name: &str) -> AvlFile {
    let text = std::fs::read_to_string(dir().join(name)).expect("case file");
    let airfoils = |file: &str| std::fs::read_to_string(dir().join(file)).ok();
    parse_avl_with(&text, &airfoils).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn solve(file: &AvlFile, alpha_deg: f64) -> (AeroResult, Vec<String>) {
    let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
    let controls = lattice.controls.clone();
    let system = VlmSystem::new(lattice, file.mach).expect("system");
    let condition = Condition {
        alpha_rad: alpha_deg.to_radians(),
        controls_rad: vec![0.0; controls.len()],
        ..Condition::default()
    };
    (
        system
            .evaluate_with_derivatives(&condition)
            .expect("evaluate"),
        controls,
    )
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v.get(key)
        .and_then(serde_json::Value::as_f64)
        .unwrap_or_else(|| panic!("no number {key}"))
}

/// `(quantity, sailtrim, AVL, scale)`: compared as |s − a| / max(|a|, scale).
type Row = (String, f64, f64, f64);

fn rows(file: &AvlFile, run: &serde_json::Value, lateral: bool) -> Vec<Row> {
    let alpha = num(run, "alpha_deg");
    let (r, controls) = solve(file, alpha);
    let c = r.coefficients();
    let d = r.derivatives.as_ref().expect("derivatives");
    let reference = &file.geometry.reference;
    let mut out: Vec<Row> = vec![
        ("CL".into(), c.cl, num(run, "CL"), 1e-2),
        ("CDi (CDff)".into(), c.cdi, num(run, "CDff"), 1e-4),
        // AVL's CDtot is the near field's: sailtrim's CD with its Trefftz
        // induced drag swapped for its near-field one (the body's drag, in
        // both, checks the body's force along the flow).
        (
            "CD (near field)".into(),
            c.cd - c.cdi + c.cdi_near_field,
            num(run, "CD"),
            1e-4,
        ),
        ("CDv (profile)".into(), c.cd_profile, num(run, "CDv"), 1e-4),
        ("Cm".into(), c.pitch, num(run, "Cm"), 1e-2),
        (
            "CL_alpha".into(),
            d.alpha.coefficients.cl,
            num(run, "CL_alpha"),
            1e-2,
        ),
        (
            "Cm_alpha".into(),
            d.alpha.coefficients.pitch,
            num(run, "Cm_alpha"),
            1e-2,
        ),
        (
            "x_np / Cref".into(),
            d.neutral_point_x_m(reference.point_m.x, reference.chord_m) / reference.chord_m,
            num(run, "x_np") / reference.chord_m,
            1.0,
        ),
    ];
    if lateral {
        out.push(("CY".into(), c.cy, num(run, "CY"), 1e-2));
        out.push(("Cl".into(), c.roll, num(run, "Cl"), 1e-2));
        out.push(("Cn".into(), c.yaw, num(run, "Cn"), 1e-2));
    }
    if let Some(cd) = run.get("control_derivatives_per_deg") {
        let per_deg = PI / 180.0;
        for (k, name) in controls.iter().enumerate() {
            let s = &d.controls[k].coefficients;
            let mut pairs = vec![("CL", s.cl), ("Cm", s.pitch)];
            if lateral {
                pairs.extend([("CY", s.cy), ("Cl", s.roll), ("Cn", s.yaw)]);
            }
            for (q, ours) in pairs {
                let key = format!("{q}_d{name}");
                out.push((format!("{key} /deg"), ours * per_deg, num(cd, &key), 1e-4));
            }
        }
    }
    out
}

fn compare(name: &str, tol: f64) -> f64 {
    compare_except(name, tol, &[])
}

/// As [`compare`], with looser tolerances `(quantity, alpha_deg, tol)` where
/// a known difference remains (each one is explained at its call).
fn compare_except(name: &str, tol: f64, except: &[(&str, f64, f64)]) -> f64 {
    let refs = reference();
    let case = &refs["cases"][name];
    let file = parse_case(name);
    let iysym = file.warnings.iter().any(|w| w.keyword == "iYsym");
    let avl = case;
    let mut worst = 0.0f64;
    let mut failures = Vec::new();
    for run in avl["runs"].as_array().expect("runs") {
        for (q, ours, theirs, scale) in rows(&file, run, !iysym) {
            let rel = (ours - theirs).abs() / theirs.abs().max(scale);
            worst = worst.max(rel);
            let line = format!(
                "{name} alpha {:>4}: {q:<22} sailtrim {ours:>14.8} AVL {theirs:>14.8} rel {rel:.1e}",
                num(run, "alpha_deg")
            );
            println!("{line}");
            let alpha = num(run, "alpha_deg");
            let tol = except
                .iter()
                .find(|(e, a, _)| q.starts_with(e) && *a == alpha)
                .map_or(tol, |e| e.2);
            if rel > tol {
                failures.push(line);
            }
        }
    }
    if let Some(bare) = case.get("without_body") {
        // AVL's body effect: with versus without its BODY.
        for (with, without) in case["runs"]
            .as_array()
            .unwrap()
            .iter()
            .zip(bare["runs"].as_array().unwrap())
        {
            for q in ["CL", "Cm", "CL_alpha", "Cm_alpha", "x_np"] {
                let (a, b) = (num(with, q), num(without, q));
                println!(
                    "{name} alpha {:>4}: AVL body effect on {q}: {a:.6} with, {b:.6} without ({:+.2e} relative)",
                    num(with, "alpha_deg"),
                    (a - b) / b.abs().max(1e-2)
                );
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    worst
}

#[test]
fn afile_camber_lines_match_avl() {
    compare("m01_afile.avl", 1e-4);
}

#[test]
fn per_section_and_surface_wide_nspan_match_avl() {
    compare("m02_nspan.avl", 1e-4);
}

#[test]
fn twist_camber_and_hinge_are_interpolated_by_chord_as_avl_does() {
    compare("m03_interp.avl", 1e-4);
}

#[test]
fn the_header_cdp_is_added_to_cd() {
    compare("m04_cdp.avl", 1e-4);
    let f = parse_case("m04_cdp.avl");
    assert_eq!(f.geometry.reference.cd_parasite, 0.0213);
}

#[test]
fn blended_spacing_parameters_match_avl() {
    compare("m05_spacing.avl", 1e-4);
}

#[test]
fn free_text_after_the_numbers_is_ignored_as_avl_does() {
    compare("m06_freetext.avl", 1e-4);
}

#[test]
fn surfaces_of_one_component_match_avl() {
    compare("m07_component.avl", 1e-4);
}

#[test]
fn claf_and_leading_edge_controls_match_avl() {
    compare("m08_claf_le.avl", 1e-4);
}

#[test]
fn noalbe_noload_design_and_sgndup_match_avl() {
    compare("m09_flags.avl", 1e-4);
    let f = parse_case("m09_flags.avl");
    assert!(
        f.warnings.iter().any(|w| w.keyword == "DESIGN"),
        "{:?}",
        f.warnings
    );
}

#[test]
fn a_surface_without_a_wake_matches_avl() {
    compare("m10_nowake.avl", 1e-4);
}

#[test]
fn cdcl_section_polars_match_avl_into_stall() {
    // Forces, moments, the alpha derivatives and CL per degree of elevator
    // match AVL's reported numbers to 1e-8, into the stall regions of the
    // polars. AVL's reported Cm per degree of elevator does not (7e-4 at 0
    // deg, 2.4e-3 at 4 deg, a factor 2.2 at 12 deg): optvl 2.5.0's SFFORC
    // adds an unassigned `ULIFT_D·CF` to the strip lift's control
    // sensitivity in the CDCL drag's derivative (elevator_fd.py says how this
    // was found). Those are checked against AVL's own finite differences in
    // the test below, so here they are left out.
    compare_except(
        "m11_cdcl.avl",
        1e-4,
        &[
            ("Cm_delevator", 0.0, f64::INFINITY),
            ("Cm_delevator", 4.0, f64::INFINITY),
            ("Cm_delevator", 12.0, f64::INFINITY),
        ],
    );
}

/// The elevator derivatives of Cm and CD with CDCL polars against central
/// differences of AVL 3.52's own forces (`m11_cdcl_elevator_fd.json`, from
/// `elevator_fd.py`): sailtrim's exact derivatives are the derivatives of
/// the forces both codes compute, stall branches included, where AVL's
/// reported ones are not.
#[test]
fn cdcl_control_derivatives_are_the_derivatives_of_avls_own_forces() {
    let text = std::fs::read_to_string(dir().join("m11_cdcl_elevator_fd.json")).expect("fd file");
    let fd: serde_json::Value = serde_json::from_str(&text).expect("fd json");
    let file = parse_case("m11_cdcl.avl");
    let per_deg = PI / 180.0;
    let mut avl_wrong = 0;
    for run in fd["runs"].as_array().expect("runs") {
        let alpha = num(run, "alpha_deg");
        let (r, controls) = solve(&file, alpha);
        let k = controls
            .iter()
            .position(|c| c == "elevator")
            .expect("elevator");
        let ours = &r.derivatives.as_ref().expect("derivatives").controls[k].coefficients;
        let avl = &run["central_difference_per_deg"]["0.001"];
        for (q, s, a) in [
            ("CL", ours.cl, num(avl, "CL")),
            ("Cm", ours.pitch, num(avl, "Cm")),
            ("CD", ours.cd, num(avl, "CDff_plus_CDv")),
        ] {
            let s = s * per_deg;
            let rel = (s - a).abs() / a.abs().max(1e-4);
            println!(
                "alpha {alpha:>4}: {q}_delevator sailtrim {s:.12} AVL FD {a:.12} rel {rel:.1e}"
            );
            assert!(
                rel <= 1e-6,
                "alpha {alpha}: {q}_delevator {s} vs AVL's FD {a}"
            );
            let reported = num(&run["avl_reported_per_deg"], q);
            if (reported - a).abs() > 1e-4 * a.abs() {
                avl_wrong += 1;
            }
        }
    }
    // The file still shows AVL's defect (Cm and CD at each alpha): if a new
    // optvl fixes it, compare with its reported numbers again.
    assert_eq!(avl_wrong, 6, "AVL's reported Cm/CD control derivatives");
}

#[test]
fn a_glider_with_airfoil_files_controls_and_a_body_matches_avl() {
    compare("a1_glider.avl", 1e-4);
    let f = parse_case("a1_glider.avl");
    let body: Vec<_> = f.warnings.iter().filter(|w| w.keyword == "BODY").collect();
    assert_eq!(body.len(), 1, "{:?}", f.warnings);
    assert!(
        body[0]
            .message
            .contains("modelled as AVL 3.52's slender body"),
        "{}",
        body[0].message
    );
}

#[test]
fn a_flying_wing_with_winglets_and_a_pod_matches_avl() {
    compare("a2_flying_wing.avl", 1e-4);
}

#[test]
fn a_canard_with_a_body_on_a_symmetry_plane_matches_avl() {
    compare("a3_canard.avl", 1e-4);
}

/// The loads without derivatives come from the bilinear forms of the unit
/// solutions (`vlm/bilinear.rs`), the ones with derivatives from the panel
/// loop: the two must agree on every file here — NOLOAD strips, CDCL
/// polars, NOWAKE, several components — at conditions with sideslip, body
/// rates and deflected controls, with AVL's trailing-leg forces off and on.
#[test]
fn the_loads_from_the_bilinear_forms_equal_the_panel_sums_on_every_file() {
    let mut files: Vec<_> = std::fs::read_dir(dir())
        .expect("data folder")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.ends_with(".avl"))
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{files:?}");
    let mut worst: f64 = 0.0;
    for name in &files {
        let file = parse_case(name);
        let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
        let controls = lattice.controls.len();
        let plain = VlmSystem::new(lattice, file.mach).expect("system");
        for legs in [false, true] {
            let system = plain.clone().with_trailing_leg_forces(legs);
            for (k, (alpha, beta, rates)) in [
                (3.0, 0.0, [0.0; 3]),
                (-4.0, 5.0, [0.02, -0.03, 0.04]),
                (12.0, -8.0, [-0.05, 0.01, 0.0]),
            ]
            .into_iter()
            .enumerate()
            {
                let condition = Condition {
                    alpha_rad: f64::to_radians(alpha),
                    beta_rad: f64::to_radians(beta),
                    roll_rate: rates[0],
                    pitch_rate: rates[1],
                    yaw_rate: rates[2],
                    controls_rad: (0..controls)
                        .map(|c| f64::to_radians(if k == 0 { 0.0 } else { 4.0 - 3.0 * c as f64 }))
                        .collect(),
                };
                let fast = system.evaluate(&condition).expect("evaluate");
                let slow = system
                    .evaluate_with_derivatives(&condition)
                    .expect("evaluate");
                let (a, b) = (fast.coefficients(), slow.coefficients());
                let pairs = [
                    ("CL", a.cl, b.cl),
                    ("CD", a.cd, b.cd),
                    ("CDi", a.cdi, b.cdi),
                    ("CDi near field", a.cdi_near_field, b.cdi_near_field),
                    ("CD profile", a.cd_profile, b.cd_profile),
                    ("CY", a.cy, b.cy),
                    ("Cl", a.roll, b.roll),
                    ("Cm", a.pitch, b.pitch),
                    ("Cn", a.yaw, b.yaw),
                ];
                let scale = pairs.iter().map(|p| p.2.abs()).fold(1e-3, f64::max);
                for (what, x, y) in pairs {
                    let e = (x - y).abs() / scale;
                    worst = worst.max(e);
                    assert!(
                        e < 1e-12,
                        "{name}, legs {legs}, case {k}: {what} {x} vs {y}"
                    );
                }
                assert_eq!(fast.strips.len(), slow.strips.len());
                for (s, (x, y)) in fast.strips.iter().zip(&slow.strips).enumerate() {
                    let e = (x.cl - y.cl).abs() / (1.0 + y.cl.abs());
                    assert!(e < 1e-12, "{name}, strip {s}: cl {} vs {}", x.cl, y.cl);
                    assert_eq!(x.position_m, y.position_m);
                }
            }
        }
    }
    println!(
        "largest relative difference {worst:.1e} over {} files",
        files.len()
    );
}

/// The three aircraft with their bodies at sideslip and rates against AVL
/// 3.52 (`body_derivatives.json`, from `body_derivatives.py`): forces, and
/// every derivative in α, β, p, q, r, and the glider again at Mach 0.4. The
/// α and β derivatives are compared
/// with central differences of AVL's forces, because AVL's reported ones
/// leave out the profile drag's side force (CY_β) and at non-zero rates
/// turn the body rates with α the wrong way (optvl 2.5.0; see the file's
/// notes); its p, q, r derivatives are compared as AVL reports them.
#[test]
fn sideslip_and_rate_derivatives_with_bodies_match_avl() {
    let refs = json_file("body_derivatives.json");
    let cases = refs["cases"].as_object().expect("cases").iter();
    let at_mach = refs["mach_cases"].as_object().expect("mach_cases").iter();
    let mut failures = Vec::new();
    for (name, case) in cases.chain(at_mach) {
        assert!(
            !parse_case(name).geometry.bodies.is_empty(),
            "{name} has a body"
        );
        failures.extend(compare_runs(name, case));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A NOALBE surface at sideslip and rates (`noalbe_rates.json`, from
/// `noalbe_rates.py`): AVL sets neither the freestream nor the rotation on
/// its control points, so its rate derivatives show whether the rotation is
/// left out too.
#[test]
fn a_noalbe_surface_ignores_the_rotation_as_avl_does() {
    let refs = json_file("noalbe_rates.json");
    let case = &refs["cases"]["m09_flags.avl"];
    let failures = compare_runs("m09_flags.avl", case);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn json_file(name: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(dir().join(name)).expect("json file");
    serde_json::from_str(&text).expect("parses")
}

/// The runs of `case` (forces, and derivatives in α, β, p, q, r) against
/// sailtrim on `name`: the failures beyond 1e-4 (the rows are printed). With
/// `without_body` runs, the glider's derivatives that its body moves most
/// must move by more than the tolerance.
fn compare_runs(name: &str, case: &serde_json::Value) -> Vec<String> {
    let mut failures = Vec::new();
    let mut worst = 0.0f64;
    {
        let file = parse_case(name);
        let lateral = !file.warnings.iter().any(|w| w.keyword == "iYsym");
        let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
        let controls = lattice.controls.len();
        // At M > 0 AVL's reported body-force derivatives are not those of
        // its forces (BDFORC leaves 1/β out of FB_U): differences only.
        let mach = case.get("mach").and_then(serde_json::Value::as_f64);
        let system = VlmSystem::new(lattice, mach.unwrap_or(file.mach)).expect("system");
        let runs = case["runs"].as_array().expect("runs");
        let bare = case["without_body"]["runs"].as_array();
        for (k, run) in runs.iter().enumerate() {
            let without = bare.map(|b| &b[k]);
            let alpha = num(run, "alpha_deg").to_radians();
            let condition = Condition {
                alpha_rad: alpha,
                beta_rad: num(run, "beta_deg").to_radians(),
                roll_rate: num(run, "pb_2V"),
                pitch_rate: num(run, "qc_2V"),
                yaw_rate: num(run, "rb_2V"),
                controls_rad: vec![0.0; controls],
            };
            let r = system
                .evaluate_with_derivatives(&condition)
                .expect("evaluate");
            let d = r.derivatives.as_ref().expect("derivatives");
            let (sa, ca) = alpha.sin_cos();
            let (sb, cb) = condition.beta_rad.sin_cos();
            // AVL's conventions: its forces are the near field's (sailtrim's
            // total has the Trefftz drag along the freestream instead), CD
            // is along the stability x axis with CDp added whole (sailtrim's
            // is along the freestream), CY is the y force, Cl', Cn' are
            // stability axes. `dv`, `dx`, `dz`: the turn of the freestream,
            // the stability x axis and the lift direction.
            let reference = &file.geometry.reference;
            let cdp = reference.cd_parasite;
            let v_hat = Vec3::new(ca * cb, -sb, sa * cb);
            let x_s = Vec3::new(ca, 0.0, sa);
            let z_l = Vec3::new(-sa, 0.0, ca);
            let near = |s: &Sensitivity| {
                s.force_per_q_m2 / reference.area_m2
                    - v_hat * (s.coefficients.cdi - s.coefficients.cdi_near_field)
            };
            let f0 = near(&r.loads);
            let avl = |s: &Sensitivity, turn: Option<(Vec3, Vec3, Vec3)>| {
                let c = &s.coefficients;
                let f = near(s);
                let (stab_roll, stab_yaw) = (c.roll * ca + c.yaw * sa, c.yaw * ca - c.roll * sa);
                match turn {
                    None => [
                        ("CL", f.dot(&z_l)),
                        ("CD", f.dot(&x_s) + cdp * (1.0 - v_hat.dot(&x_s))),
                        ("CY", f.y),
                        ("Cl'", stab_roll),
                        ("Cm", c.pitch),
                        ("Cn'", stab_yaw),
                    ],
                    Some((dv, dx, dz)) => {
                        let c0 = &r.loads.coefficients;
                        let df = f - dv * (c0.cdi - c0.cdi_near_field);
                        // The stability axes turn with α (dx ≠ 0 only then).
                        let turn_roll = dx.norm() * (c0.yaw * ca - c0.roll * sa);
                        let turn_yaw = -dx.norm() * (c0.roll * ca + c0.yaw * sa);
                        [
                            ("CL", df.dot(&z_l) + f0.dot(&dz)),
                            (
                                "CD",
                                df.dot(&x_s) + f0.dot(&dx) - cdp * (dv.dot(&x_s) + v_hat.dot(&dx)),
                            ),
                            ("CY", df.y),
                            ("Cl'", stab_roll + turn_roll),
                            ("Cm", c.pitch),
                            ("Cn'", stab_yaw + turn_yaw),
                        ]
                    }
                }
            };
            let mut rows: Vec<(String, f64, f64, f64)> = Vec::new();
            let forces = &run["forces"];
            let now = avl(&r.loads, None);
            let c = r.coefficients();
            for (q, ours) in now
                .into_iter()
                .chain([("CDff", c.cdi), ("Cl", c.roll), ("Cn", c.yaw)])
            {
                if matches!(q, "Cl'" | "Cn'") || (!lateral && matches!(q, "CY" | "Cl" | "Cn")) {
                    continue;
                }
                rows.push((q.into(), ours, num(forces, q), 1e-2));
            }
            let none = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
            for (v, s, turn) in [
                (
                    "alpha",
                    &d.alpha,
                    (Vec3::new(-sa * cb, 0.0, ca * cb), z_l, -x_s),
                ),
                (
                    "beta",
                    &d.beta,
                    (
                        Vec3::new(-ca * sb, -cb, -sa * sb),
                        Vec3::zeros(),
                        Vec3::zeros(),
                    ),
                ),
                ("p'", &d.roll_rate, none),
                ("q'", &d.pitch_rate, none),
                ("r'", &d.yaw_rate, none),
            ] {
                let ours = avl(s, Some(turn));
                let source = if mach.is_some() || matches!(v, "alpha" | "beta") {
                    "central_differences"
                } else {
                    "stability_derivatives"
                };
                for (q, value) in ours {
                    let key = format!("d{q}/d{v}");
                    let Some(avl) = run[source].get(&key).and_then(serde_json::Value::as_f64)
                    else {
                        continue;
                    };
                    if !lateral && matches!(v, "beta" | "p'" | "r'") {
                        continue;
                    }
                    if !lateral && matches!(q, "CY" | "Cl'" | "Cn'") {
                        continue;
                    }
                    if let Some(without) = without
                        && matches!(key.as_str(), "dCn'/dbeta" | "dCm/dq'" | "dCn'/dr'")
                        && name == "a1_glider.avl"
                    {
                        // The body matters here: without it the test fails.
                        let effect = avl - without[source][&key].as_f64().unwrap_or(avl);
                        assert!(effect.abs() > 1e-2 * avl.abs().max(1e-2), "{key}");
                    }
                    rows.push((key, value, avl, 1e-2));
                }
            }
            for (q, ours, theirs, scale) in rows {
                let rel = (ours - theirs).abs() / theirs.abs().max(scale);
                worst = worst.max(rel);
                let line = format!(
                    "{name} M {} alpha {} beta {} p {} q {} r {}: {q:<12} sailtrim {ours:>13.8} AVL {theirs:>13.8} rel {rel:.1e}",
                    num(run, "mach"),
                    num(run, "alpha_deg"),
                    num(run, "beta_deg"),
                    num(run, "pb_2V"),
                    num(run, "qc_2V"),
                    num(run, "rb_2V"),
                );
                println!("{line}");
                if rel > 1e-4 {
                    failures.push(line);
                }
            }
        }
    }
    println!("{name}: worst relative difference {worst:.1e}");
    failures
}
