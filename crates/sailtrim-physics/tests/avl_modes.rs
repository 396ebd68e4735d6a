//! Free flight against AVL 3.52 on AVL's own sample aircraft (issue 29):
//! Bubble Dancer (`bd`, `bd2`), SuperGee, Supra and `plane`, with their
//! `.avl` and `.mass` files as distributed with AVL (lengths in inches and
//! masses in grams for the first four, feet and slugs for `plane`), trimmed
//! in level flight at the airspeed of run case 1 of their `.run` files, with
//! the header CDp and with CDp = 0. AVL's eigenvalues come from optvl 2.5.0
//! (`avl_samples/generate_avl_samples.py`, `avl_samples.json`): an
//! independent reference, never our own output.
//!
//! As AVL runs them: no apparent mass, no trailing-leg forces, the elevation
//! angle equal to α, the controls other than the elevator at 0, and an
//! `AFILE` whose file is not distributed read as AVL reads a missing airfoil
//! file ("using default zero-camber airfoil").

use std::path::{Path, PathBuf};

use nalgebra::Complex;
use sailtrim_physics::dynamics::{self, AvlMass, DynamicsOptions, FreeFlightCondition};
use sailtrim_physics::equilibrium::{LatticeAero, SailAero};
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::avl::parse_avl_with;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::vlm::VlmSystem;

/// Every AVL eigenvalue within this share of its modulus of one of ours.
/// Measured (`cargo test -p sailtrim-physics --test physics -- avl_modes
/// --nocapture`): the largest |Δλ|/|λ| over the 80 eigenvalues of the ten
/// cases is 2.4e-8 (Bubble Dancer's phugoid; SuperGee 1.6e-8 on its
/// spiral, Supra 7.6e-9, `plane` 5.7e-9 on its roll), with the header CDp
/// as without it; the lattices agree to about 1e-8 in the derivatives
/// (issue 12). The issue asks 1e-4.
const TOLERANCE: f64 = 1e-6;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/dynamics/avl_samples")
}

fn read(name: &str) -> String {
    std::fs::read_to_string(dir().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A symmetric section: no camber (AVL's default for a missing airfoil).
const ZERO_CAMBER: &str = "zero camber\n1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n";

fn reference() -> serde_json::Value {
    serde_json::from_str(&read("avl_samples.json")).expect("avl_samples.json")
}

/// The sample's lattice model in SI units and its summed mass file, with
/// the header CDp replaced by `cdp`.
fn sample(name: &str, cdp: f64) -> (SailAero, AvlMass, f64) {
    let text = read(&format!("{name}.avl"));
    let files = |file: &str| {
        Some(std::fs::read_to_string(dir().join(file)).unwrap_or_else(|_| ZERO_CAMBER.into()))
    };
    let avl = parse_avl_with(&text, &files).unwrap_or_else(|e| panic!("{name}.avl: {e}"));
    let mass = dynamics::parse_avl_mass(&read(&format!("{name}.mass"))).expect("mass file");
    let mut geometry = avl.geometry.scaled(mass.length_unit_m);
    let cdp_of_file = geometry.reference.cd_parasite;
    geometry.reference.cd_parasite = cdp;
    let lattice = Lattice::new(&geometry, &GeometryLimits::default()).expect("lattice");
    let system = VlmSystem::new(lattice, avl.mach)
        .expect("factored")
        .with_trailing_leg_forces(false);
    let elevator = system.control_index("elevator").expect("an elevator");
    let aero = SailAero::Lattice(Box::new(LatticeAero {
        elevator: Some(elevator),
        fixed_controls_rad: vec![0.0; system.lattice().controls.len()],
        center_of_mass_m: mass.inertia.center_of_mass_m,
        system: std::sync::Arc::new(system),
    }));
    (aero, mass, cdp_of_file)
}

fn number(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("a number")
}

/// The largest |Δλ|/|λ| of AVL's eigenvalues of `sample`'s `case` against
/// ours, after checking the mass file, CDp and trim against AVL's.
fn worst_deviation(name: &str, case: &str) -> (f64, String) {
    let avl = &reference()["samples"][name][case];
    let (aero, mass, cdp_of_file) = sample(name, number(&avl["cdp"]));
    assert!((cdp_of_file - number(&avl["cdp_of_file"])).abs() < 1e-15);
    // AVL's numbers are in the mass file's named units; one named length
    // in metres is the file length in metres over `Lunit`.
    let named_length_m = mass.length_unit_m / number(&avl["unitl"]);
    let named_mass_kg = mass.inertia.mass_kg / number(&avl["mass"]);
    let expected_g = number(&avl["gravity"]) * named_length_m;
    let expected_rho = number(&avl["density"]) * named_mass_kg / named_length_m.powi(3);
    // The mass file's g and rho are in its named units (not scaled by Lunit).
    assert!(
        (mass.gravity_mps2 - expected_g).abs() < 1e-12 * expected_g,
        "{name}: g {} vs {expected_g}",
        mass.gravity_mps2
    );
    assert!(
        (mass.density_kg_m3 - expected_rho).abs() < 1e-12 * expected_rho,
        "{name}: rho {} vs {expected_rho}",
        mass.density_kg_m3
    );
    let cg = avl["cg_file_units"].as_array().expect("cg");
    for (ours, theirs) in mass.inertia.center_of_mass_m.iter().zip(cg) {
        let theirs = number(theirs) * mass.length_unit_m;
        assert!(
            (ours - theirs).abs() < 1e-12,
            "{name}: cg {ours} vs {theirs}"
        );
    }
    let condition = FreeFlightCondition {
        airspeed_mps: number(&avl["velocity"]) * named_length_m,
        density_kg_m3: mass.density_kg_m3,
        gravity_mps2: mass.gravity_mps2,
        altitude_m: 0.0,
    };
    let mut options = DynamicsOptions::default();
    // AVL's eigenmode analysis uses the near-field forces throughout.
    options.forces.near_field_forces = true;
    let free = dynamics::free_flight_modes(&aero, &mass.inertia, &condition, &options)
        .unwrap_or_else(|e| panic!("{name} {case}: {e}"));
    let alpha_avl = number(&avl["alpha_deg"]);
    let de_avl = number(&avl["elevator_deg"]);
    assert!(
        (free.alpha_rad.to_degrees() - alpha_avl).abs() < 1e-6 * (1.0 + alpha_avl.abs()),
        "{name} {case}: α {} vs AVL {alpha_avl}",
        free.alpha_rad.to_degrees()
    );
    assert!(
        (free.elevator_rad.to_degrees() - de_avl).abs() < 1e-6 * (1.0 + de_avl.abs()),
        "{name} {case}: elevator {} vs AVL {de_avl}",
        free.elevator_rad.to_degrees()
    );
    let ours: Vec<Complex<f64>> = free
        .modes
        .modes
        .iter()
        .map(|m| m.eigenvalue_per_s)
        .collect();
    let mut worst = (0.0, String::new());
    for e in avl["eigenvalues_per_s"].as_array().expect("eigenvalues") {
        // Our modes hold one eigenvalue of each conjugate pair.
        let t = Complex::new(number(&e[0]), number(&e[1]).abs());
        let nearest = ours
            .iter()
            .min_by(|a, b| (*a - t).norm().total_cmp(&(*b - t).norm()))
            .copied()
            .expect("modes");
        let d = (nearest - t).norm() / t.norm();
        if d >= worst.0 {
            worst = (d, format!("AVL {t:.6} vs ours {nearest:.6}"));
        }
    }
    worst
}

fn check(name: &str) {
    // The reference can tell a model without the header CDp: AVL's own
    // eigenvalues move by far more than the tolerance when CDp is set to 0
    // (Bubble Dancer's phugoid by 3.5 %), except on `plane`, which has none.
    let r = reference();
    let eigen = |case: &str| -> Vec<Complex<f64>> {
        r["samples"][name][case]["eigenvalues_per_s"]
            .as_array()
            .expect("eigenvalues")
            .iter()
            .map(|e| Complex::new(number(&e[0]), number(&e[1])))
            .collect()
    };
    let moved = eigen("with_cdp")
        .iter()
        .zip(eigen("cdp_zero"))
        .map(|(a, b)| (a - b).norm() / a.norm())
        .fold(0.0, f64::max);
    if number(&r["samples"][name]["with_cdp"]["cdp"]) > 0.0 {
        assert!(
            moved > 1e4 * TOLERANCE,
            "{name}: CDp moves AVL's modes by {moved:e}"
        );
    }
    for case in ["with_cdp", "cdp_zero"] {
        let (d, which) = worst_deviation(name, case);
        eprintln!("{name} {case}: largest |Δλ|/|λ| = {d:.2e} ({which})");
        assert!(d < TOLERANCE, "{name} {case}: {d:e} ({which})");
    }
}

#[test]
fn bubble_dancer_has_avls_eigenmodes() {
    check("bd");
}

#[test]
fn bubble_dancer_2_has_avls_eigenmodes() {
    check("bd2");
}

#[test]
fn supergee_has_avls_eigenmodes() {
    check("supergee");
}

#[test]
fn supra_has_avls_eigenmodes() {
    check("supra0");
}

#[test]
fn avls_plane_in_feet_and_slugs_has_avls_eigenmodes() {
    check("plane");
}

/// A feature of the mass files: AVL's `g` and `rho` are in the named units.
#[test]
fn a_mass_file_in_inches_and_grams_keeps_its_gravity_and_density() {
    let m = dynamics::parse_avl_mass(&read("bd.mass")).expect("bd.mass");
    assert!((m.gravity_mps2 - 9.81).abs() < 1e-12);
    assert!((m.density_kg_m3 - 1.225).abs() < 1e-12);
    assert!((m.length_unit_m - 0.0254).abs() < 1e-15);
}
