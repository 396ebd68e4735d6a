//! AVL's own sample aircraft (the `runs/` folder of the AVL 3.52
//! distribution), unchanged, against AVL 3.52 (optvl) on the same files.
//!
//! Inputs and numbers are in `tests/data/avl/samples/` (`generate_samples.py`
//! wrote `avl352.json`): CL, CDff, Cm, CL_α and x_np at α = 0, 4 and 8°, each
//! within 1e-4 (relative, x_np relative to Cref), the issue-12 suite's
//! tolerance, at the file's Mach number and (b737) at Mach 0; and every
//! strip's circulation at α = 4° within 1e-5 of the file's largest.

use std::path::{Path, PathBuf};

use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::avl::{AvlFile, parse_avl_with};
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::vlm::{Condition, VlmSystem};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/avl/samples")
}

fn reference() -> serde_json::Value {
    let text = std::fs::read_to_string(dir().join("avl352.json")).expect("avl352.json");
    serde_json::from_str(&text).expect("avl352.json parses")
}

/// Parses `name`, resolving AFILE and BFILE names in the data folder as AVL
/// does in its working directory.
pub(crate) fn parse_sample(name: &str) -> AvlFile {
    let text = std::fs::read_to_string(dir().join(name)).expect("sample file");
    let files = |file: &str| std::fs::read_to_string(dir().join(file)).ok();
    parse_avl_with(&text, &files).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v.get(key)
        .and_then(serde_json::Value::as_f64)
        .unwrap_or_else(|| panic!("no number {key}"))
}

/// Compares the sample `name` with AVL's `runs` (`runs_mach0`: with Mach 0
/// in both); returns the worst relative difference.
fn compare(name: &str, runs: &str, tol: f64) -> f64 {
    let refs = reference();
    let case = &refs[name.trim_end_matches(".avl")];
    let file = parse_sample(name);
    let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
    let controls = lattice.controls.len();
    let mach = if runs == "runs_mach0" { 0.0 } else { file.mach };
    let system = VlmSystem::new(lattice, mach).expect("system");
    let reference = &file.geometry.reference;
    let mut worst = 0.0f64;
    let mut failures = Vec::new();
    for run in case[runs].as_array().expect("runs") {
        let alpha = num(run, "alpha_deg");
        let r = system
            .evaluate_with_derivatives(&Condition {
                alpha_rad: alpha.to_radians(),
                controls_rad: vec![0.0; controls],
                ..Condition::default()
            })
            .expect("evaluate");
        let c = r.coefficients();
        let d = r.derivatives.as_ref().expect("derivatives");
        let rows = [
            ("CL", c.cl, num(run, "CL"), 1e-2),
            ("CDi (CDff)", c.cdi, num(run, "CDff"), 1e-4),
            ("Cm", c.pitch, num(run, "Cm"), 1e-2),
            (
                "CL_alpha",
                d.alpha.coefficients.cl,
                num(run, "CL_alpha"),
                1e-2,
            ),
            (
                "x_np / Cref",
                d.neutral_point_x_m(reference.point_m.x, reference.chord_m) / reference.chord_m,
                num(run, "x_np") / reference.chord_m,
                1.0,
            ),
        ];
        for (q, ours, theirs, scale) in rows {
            let rel = (ours - theirs).abs() / theirs.abs().max(scale);
            worst = worst.max(rel);
            let line = format!(
                "{name} {runs} alpha {alpha:>4}: {q:<12} sailtrim {ours:>14.8} AVL {theirs:>14.8} rel {rel:.1e}"
            );
            println!("{line}");
            if rel > tol {
                failures.push(line);
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    worst
}

#[test]
fn supra_with_a_repeated_body_point_matches_avl() {
    // fuseSupra.dat gives its point (13, -0.425) twice: a corner where
    // AVL's SEGSPL splits the contour spline.
    let worst = compare("supra.avl", "runs", 1e-4);
    println!("supra worst {worst:.1e}");
}

#[test]
fn b737_with_a_surface_scaled_unequally_in_y_and_z_matches_avl() {
    // The wing's SCALE 1 1 0.07 with a surface-wide Nspan: AVL shares the
    // strips among the sections by the unscaled y-z arc.
    for runs in ["runs", "runs_mach0"] {
        let worst = compare("b737.avl", runs, 1e-4);
        println!("b737 {runs} worst {worst:.1e}");
    }
}

/// Every strip's circulation at α = 4° against AVL's (the sum of its
/// chordwise vortices' GAM), strip by strip; returns the worst difference
/// relative to the file's largest circulation.
fn compare_strips(name: &str, tol: f64) -> f64 {
    let refs = reference();
    let case = &refs[name.trim_end_matches(".avl")]["strips"];
    let theirs = case["strips"].as_array().expect("strips");
    let file = parse_sample(name);
    let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
    let controls = lattice.controls.len();
    // AVL's order: each surface's strips, a YDUPLICATE image's in the order
    // of the surface it copies (sailtrim lays a mirror copy root to tip
    // from the other side, so its strips run the other way).
    let mut order = Vec::new();
    for s in &lattice.surfaces {
        let range = s.first_strip..s.first_strip + s.strip_count;
        if s.mirrored {
            order.extend(range.rev());
        } else {
            order.extend(range);
        }
    }
    let system = VlmSystem::new(lattice, file.mach).expect("system");
    let r = system
        .evaluate(&Condition {
            alpha_rad: num(case, "alpha_deg").to_radians(),
            controls_rad: vec![0.0; controls],
            ..Condition::default()
        })
        .expect("evaluate");
    assert_eq!(order.len(), theirs.len(), "{name}: strip count");
    let largest = theirs
        .iter()
        .map(|s| num(s, "circulation").abs())
        .fold(0.0, f64::max);
    let mut worst = 0.0f64;
    for (k, (&i, t)) in order.iter().zip(theirs).enumerate() {
        let ours = &r.strips[i];
        // The same strip: sailtrim's mid-strip point and AVL's control
        // point lie within half a strip of each other.
        let dy = ours.position_m.y - num(t, "y_le");
        let dz = ours.position_m.z - num(t, "z_le");
        assert!(
            dy.hypot(dz) <= 0.5 * ours.width_m + 1e-9,
            "{name} strip {k} ({}): at y {} z {}, AVL's at y {} z {}",
            t["surface"],
            ours.position_m.y,
            ours.position_m.z,
            num(t, "y_le"),
            num(t, "z_le")
        );
        let rel = (ours.circulation_m - num(t, "circulation")).abs() / largest;
        worst = worst.max(rel);
        assert!(
            rel <= tol,
            "{name} strip {k} ({}): circulation {} against AVL's {} (rel {rel:.1e})",
            t["surface"],
            ours.circulation_m,
            num(t, "circulation")
        );
    }
    worst
}

#[test]
fn the_samples_strip_circulations_match_avl() {
    for name in ["b737.avl", "supra.avl", "bd.avl"] {
        let worst = compare_strips(name, 1e-5);
        println!("{name} strips: worst circulation difference {worst:.1e} of the largest");
    }
}

#[test]
fn bubble_dancer_in_inches_matches_avl() {
    let worst = compare("bd.avl", "runs", 1e-4);
    println!("bd worst {worst:.1e}");
}
