//! AVL's own sample aircraft (the `runs/` folder of the AVL 3.52
//! distribution), unchanged, against AVL 3.52 (optvl) on the same files.
//!
//! Inputs and numbers are in `tests/data/avl/samples/` (`generate_samples.py`
//! wrote `avl352.json`): CL, CDff, Cm, CL_α and x_np at α = 0, 4 and 8°, each
//! within 1e-4 (relative, x_np relative to Cref), the issue-12 suite's
//! tolerance.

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

/// Compares the sample `name` with AVL at its file's Mach number; returns
/// the worst relative difference.
fn compare(name: &str, tol: f64) -> f64 {
    let refs = reference();
    let case = &refs[name.trim_end_matches(".avl")];
    let file = parse_sample(name);
    let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).expect("lattice");
    let controls = lattice.controls.len();
    let system = VlmSystem::new(lattice, file.mach).expect("system");
    let reference = &file.geometry.reference;
    let mut worst = 0.0f64;
    let mut failures = Vec::new();
    for run in case["runs"].as_array().expect("runs") {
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
            ("CL_alpha", d.alpha.coefficients.cl, num(run, "CL_alpha"), 1e-2),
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
                "{name} alpha {alpha:>4}: {q:<12} sailtrim {ours:>14.8} AVL {theirs:>14.8} rel {rel:.1e}"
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
    let worst = compare("supra.avl", 1e-4);
    println!("supra worst {worst:.1e}");
}
