//! Dynamic stability about the trim (issue 13), validated against
//! independent references:
//! - the pendulum limit (a closed form: the double pendulum of a compact
//!   sail on a long line below a fixed point);
//! - free flight against AVL 3.52's own eigenmodes (`tests/data/dynamics/`);
//! - energy conservation with aerodynamics and balloon drag off;
//! - the nonlinear simulation against the linearization;
//! - invariants: a mirrored sail, a rotated wind.

use nalgebra::{Complex, DMatrix, DVector};
use sailtrim_physics::Vec3;
use sailtrim_physics::dynamics::{
    self, BalloonMotion, Dynamics, DynamicsError, DynamicsInput, DynamicsOptions, ForceSwitches,
    FreeFlightCondition, Inertia, InertiaInput, InertiaSource, Modes, OperatingPoint, Perturbation,
    SimulationInput, parse_avl_mass,
};
use sailtrim_physics::equilibrium::{
    ControlMode, Equilibrium, Input, LatticeAero, Problem, SailAero, SolverOptions,
};
use sailtrim_physics::frames::Rotation;
use sailtrim_physics::geometry::avl::parse_avl;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{Camber, GeometryLimits};
use sailtrim_physics::vector::Vec2;
use sailtrim_physics::vlm::VlmSystem;

use crate::common::{self, reference_problem};

const GLIDER_AVL: &str = include_str!("data/dynamics/glider.avl");
const GLIDER_MASS: &str = include_str!("data/dynamics/glider.mass");
const EIGEN_REFERENCE: &str = include_str!("data/dynamics/eigen_reference.json");

fn reference() -> (Problem, Equilibrium) {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let eq = p.solve(&SolverOptions::default()).expect("reference trim");
    (p, eq)
}

fn no_forces(balloon: BalloonMotion) -> DynamicsOptions {
    DynamicsOptions {
        forces: ForceSwitches {
            aerodynamics: false,
            balloon_drag: false,
            near_field_forces: false,
        },
        balloon,
        ..DynamicsOptions::default()
    }
}

/// The sail hanging at rest straight below the balloon: CM under the tether
/// point, tether vertical, balloon floating with the sail's weight on it.
fn hanging_point(p: &Problem, balloon_altitude_m: f64) -> OperatingPoint {
    let arm =
        sailtrim_physics::frames::geometry_to_body(p.sail.tether_point_m - p.sail.center_of_mass_m);
    let attitude = Rotation::rotation_between(&arm, &Vec3::z()).expect("not antiparallel");
    let hang = arm.norm();
    let h_s = balloon_altitude_m - p.tether_length_m - hang;
    let g = p.gravity;
    let rho_b = sailtrim_physics::atmosphere::us76(balloon_altitude_m)
        .unwrap()
        .density_kg_m3;
    let load = p.sail.mass_kg * g.gravity_mps2(h_s);
    OperatingPoint {
        balloon_altitude_m,
        balloon_mass_kg: rho_b * p.balloon.volume_m3 - load / g.gravity_mps2(balloon_altitude_m),
        frame_velocity_mps: Vec2::zeros(),
        tether_direction: -Vec3::z(),
        tether_length_m: p.tether_length_m,
        body_to_enu: attitude,
        elevator_rad: 0.0,
        wind_direction: Vec2::new(1.0, 0.0),
        cable: None,
    }
}

fn eigenvalues(m: &Modes) -> Vec<Complex<f64>> {
    m.modes.iter().map(|m| m.eigenvalue_per_s).collect()
}

fn close(a: Complex<f64>, b: Complex<f64>, rel: f64) -> bool {
    (a - b).norm() <= rel * b.norm().max(1e-12)
}

// ---------------------------------------------------------------------------
// Pendulum limit
// ---------------------------------------------------------------------------

/// The double pendulum of a compact sail (mass m, CM a distance d below the
/// attachment, radius of gyration k about the CM) on a massless line of
/// length ℓ below a fixed point, in one plane. With θ₁ the line's angle and
/// θ₂ the sail's, the kinetic energy is ½m(ℓθ̇₁ + dθ̇₂)² + ½mk²θ̇₂² and the
/// potential ½mg(ℓθ₁² + dθ₂²), so det(K − ω²M) = 0 reads
/// `ℓk²·ω⁴ − g(ℓd + d² + k²)·ω² + g²d = 0`. For k → 0 the slow root is
/// `ω² = g/(ℓ + d)`: the simple pendulum `2π√(ℓ/g)` with the finite-arm
/// correction `√(1 + d/ℓ)` (the CM hangs d below the line's end), and the
/// inertia adds `O(k²/ℓd)`. Returns the (slow, fast) periods.
fn double_pendulum_periods(l: f64, d: f64, k: f64, g: f64) -> (f64, f64) {
    let a = l * k * k;
    let b = g * (l * d + d * d + k * k);
    let c = g * g * d;
    let disc = (b * b - 4.0 * a * c).sqrt();
    // Stable forms of the two roots ω².
    let slow = 2.0 * c / (b + disc);
    let fast = (b + disc) / (2.0 * a);
    let tau = 2.0 * std::f64::consts::PI;
    (tau / slow.sqrt(), tau / fast.sqrt())
}

#[test]
fn a_compact_sail_below_a_fixed_balloon_swings_with_the_pendulum_period() {
    let p = reference_problem(ControlMode::Elevator(0.0));
    let point = hanging_point(&p, 35_000.0);
    let k = 0.05; // radius of gyration about the CM, m: a compact body
    let i = p.sail.mass_kg * k * k;
    let inertia = InertiaInput::Components([i, i, i, 0.0, 0.0, 0.0]);
    let d = (p.sail.tether_point_m - p.sail.center_of_mass_m).norm();
    let h_s = point.balloon_altitude_m - p.tether_length_m - d;
    let g = p.gravity.gravity_mps2(h_s);
    let dynamics = Dynamics::at_point(&p, &point, &inertia, &no_forces(BalloonMotion::Fixed))
        .expect("hanging trim");
    let m = dynamics.modes().expect("modes");
    let (slow, fast) = double_pendulum_periods(p.tether_length_m, d, k, g);
    let simple = 2.0 * std::f64::consts::PI * (p.tether_length_m / g).sqrt();
    let corrected = simple * (1.0 + d / p.tether_length_m).sqrt();
    // The closed form's slow period is the corrected simple pendulum to O(k²).
    assert!(
        (slow / corrected - 1.0).abs() < 1e-6,
        "{slow} vs {corrected}"
    );
    let periods: Vec<f64> = m.modes.iter().filter_map(|m| m.period_s).collect();
    let slow_modes: Vec<&f64> = periods
        .iter()
        .filter(|&&t| (t / slow - 1.0).abs() < 1e-4)
        .collect();
    let fast_modes: Vec<&f64> = periods
        .iter()
        .filter(|&&t| (t / fast - 1.0).abs() < 1e-4)
        .collect();
    // One pendulum along the wind and one across, both planes the same.
    assert_eq!(slow_modes.len(), 2, "slow {slow} s among {periods:?}");
    assert_eq!(fast_modes.len(), 2, "fast {fast} s among {periods:?}");
    for mode in m
        .modes
        .iter()
        .filter(|m| m.period_s.is_some_and(|t| (t / slow - 1.0).abs() < 1e-4))
    {
        assert!(mode.name.starts_with("pendulum"), "{}", mode.name);
        assert!(mode.eigenvalue_per_s.re.abs() < 1e-9 * mode.natural_frequency_rad_s);
    }
    // Without the correction the period would be off by d/2ℓ = 1.6e-4.
    assert!((slow / simple - 1.0).abs() > 1e-4);
}

// ---------------------------------------------------------------------------
// Free flight against AVL 3.52
// ---------------------------------------------------------------------------

fn json() -> serde_json::Value {
    serde_json::from_str(EIGEN_REFERENCE).expect("reference JSON")
}

fn glider() -> (SailAero, Inertia, f64, f64) {
    glider_with(false)
}

/// The glider, with AVL's trailing-leg forces (`LTRFORCE`) on or off.
fn glider_with(trailing_leg_forces: bool) -> (SailAero, Inertia, f64, f64) {
    let avl = parse_avl(GLIDER_AVL).expect("glider.avl");
    let lattice = Lattice::new(&avl.geometry, &GeometryLimits::default()).expect("lattice");
    let system = VlmSystem::new(lattice, avl.mach)
        .expect("factored")
        .with_trailing_leg_forces(trailing_leg_forces);
    let elevator = system.control_index("elevator").expect("elevator");
    let mass = parse_avl_mass(GLIDER_MASS).expect("glider.mass");
    let aero = SailAero::Lattice(Box::new(LatticeAero {
        elevator: Some(elevator),
        fixed_controls_rad: vec![0.0; system.lattice().controls.len()],
        center_of_mass_m: mass.inertia.center_of_mass_m,
        system: std::sync::Arc::new(system),
    }));
    (aero, mass.inertia, mass.density_kg_m3, mass.gravity_mps2)
}

#[test]
fn the_mass_file_sums_as_avl_sums_it() {
    let (_, inertia, rho, g) = glider();
    let case = &json()["cases"]["rigid_body"];
    let avl = &case["inertia_avl_parval"];
    assert_eq!(inertia.source, InertiaSource::AvlMassFile);
    assert!((inertia.mass_kg - case["mass_kg"].as_f64().unwrap()).abs() < 1e-12);
    let [ixx, iyy, izz, ixy, ixz, iyz] = inertia.components_kg_m2;
    // AVL's run-case parameters hold the tensor's entries: Izx = −Ixz.
    for (ours, theirs) in [
        (ixx, avl["Ixx"].as_f64().unwrap()),
        (iyy, avl["Iyy"].as_f64().unwrap()),
        (izz, avl["Izz"].as_f64().unwrap()),
        (-ixy, avl["Ixy"].as_f64().unwrap()),
        (-ixz, avl["Izx"].as_f64().unwrap()),
        (-iyz, avl["Iyz"].as_f64().unwrap()),
    ] {
        assert!(
            (ours - theirs).abs() < 1e-9 * (1.0 + theirs.abs()),
            "{ours} vs {theirs}"
        );
    }
    let cg = case["cg_m"].as_array().unwrap();
    for (ours, theirs) in inertia.center_of_mass_m.iter().zip(cg) {
        assert!((ours - theirs.as_f64().unwrap()).abs() < 1e-12);
    }
    assert!((rho - case["density_kg_m3"].as_f64().unwrap()).abs() < 1e-12);
    assert!((g - case["gravity_mps2"].as_f64().unwrap()).abs() < 1e-12);
}

/// Free flight of the glider against AVL's eigenmodes of run case `case`
/// (tolerances on |Δλ|/|λ|: roll subsidence, Dutch roll, spiral, short
/// period, phugoid). With AVL's lattice (issue 12) every mode agrees to
/// about 6e-9, the spiral too, though it is a near-cancellation of roll and
/// yaw derivatives that amplifies any difference in them.
fn free_flight_matches_avl(case: &str, trailing_leg_forces: bool, tolerances: [f64; 5]) {
    let (aero, inertia, rho, g) = glider_with(trailing_leg_forces);
    let case = &json()["cases"][case];
    assert_eq!(
        case["trailing_leg_forces"].as_bool(),
        Some(trailing_leg_forces)
    );
    let condition = FreeFlightCondition {
        airspeed_mps: case["velocity_mps"].as_f64().unwrap(),
        density_kg_m3: rho,
        gravity_mps2: g,
        altitude_m: 20_000.0,
    };
    // AVL's eigenmode analysis uses the near-field forces throughout.
    let mut options = DynamicsOptions::default();
    options.forces.near_field_forces = true;
    let free = dynamics::free_flight_modes(&aero, &inertia, &condition, &options).expect("trim");
    let alpha_avl = case["alpha_deg"].as_f64().unwrap();
    let de_avl = case["elevator_deg"].as_f64().unwrap();
    // The lattices agree to about 1e-8 in CL (issue 12).
    assert!((free.alpha_rad.to_degrees() - alpha_avl).abs() < 1e-6 * alpha_avl.abs());
    assert!((free.elevator_rad.to_degrees() - de_avl).abs() < 1e-6 * de_avl.abs());
    let ours = eigenvalues(&free.modes);
    // (name, index in AVL's list).
    let names = [
        ("roll subsidence", 0),
        ("Dutch roll", 1),
        ("spiral", 3),
        ("short period", 4),
        ("phugoid", 6),
    ];
    let theirs: Vec<Complex<f64>> = case["eigenvalues_per_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| Complex::new(e[0].as_f64().unwrap(), e[1].as_f64().unwrap()))
        .collect();
    for ((name, k), tolerance) in names.into_iter().zip(tolerances) {
        let t = theirs[k];
        let mode = free
            .modes
            .modes
            .iter()
            .min_by(|a, b| {
                (a.eigenvalue_per_s - t)
                    .norm()
                    .total_cmp(&(b.eigenvalue_per_s - t).norm())
            })
            .unwrap();
        let o = mode.eigenvalue_per_s;
        assert!(
            close(o, t, tolerance),
            "{name}: ours {o} vs AVL {t} (all ours {ours:?})"
        );
        assert_eq!(mode.name, name, "{o}");
    }
}

#[test]
fn in_free_flight_the_sail_has_avls_eigenmodes() {
    free_flight_matches_avl("rigid_body", false, [1e-6; 5]);
}

/// AVL's LTRFORCE moves the Dutch roll by 8 % and the spiral from +0.038
/// to +0.013 /s on this glider (the fin's trailing legs carry side force in
/// yaw): the lattice's trailing-leg forces must move them as AVL's do.
#[test]
fn with_trailing_leg_forces_the_free_flight_modes_are_avls_too() {
    free_flight_matches_avl("rigid_body_trailing_legs", true, [1e-6; 5]);
}

// ---------------------------------------------------------------------------
// Conservation
// ---------------------------------------------------------------------------

#[test]
fn without_aerodynamics_and_balloon_drag_every_eigenvalue_is_imaginary() {
    let p = reference_problem(ControlMode::Elevator(0.0));
    let point = hanging_point(&p, 35_000.0);
    let d = Dynamics::at_point(
        &p,
        &point,
        &InertiaInput::Estimate,
        &no_forces(BalloonMotion::Free),
    )
    .expect("hanging trim");
    let m = d.modes().expect("modes");
    let radius = m
        .modes
        .iter()
        .map(|m| m.natural_frequency_rad_s)
        .fold(0.0, f64::max);
    let mut neutral = 0;
    for mode in &m.modes {
        let l = mode.eigenvalue_per_s;
        if l.norm() < 1e-6 * radius {
            // Two double zeros that rounding splits into ±√ε: the free
            // rotation about the hanging line, and (without drag) the
            // horizontal momentum of the whole system, east and north.
            neutral += if mode.oscillatory { 2 } else { 1 };
            continue;
        }
        assert!(l.re.abs() <= 1e-9 * l.norm(), "{}: {l}", mode.name);
    }
    assert!(neutral <= 4, "{neutral} near-zero eigenvalues");
    // The balloon bobs on its buoyancy: 2π√((m_B + ½ρV)/(V g |dρ/dh|)).
    let bob = m
        .modes
        .iter()
        .find(|m| m.name == "balloon heave")
        .expect("heave");
    let h = point.balloon_altitude_m;
    let rho = |z: f64| sailtrim_physics::atmosphere::us76(z).unwrap().density_kg_m3;
    let drho = (rho(h + 1.0) - rho(h - 1.0)) / 2.0;
    let v = p.balloon.volume_m3;
    let g = p.gravity.gravity_mps2(h);
    let mass = point.balloon_mass_kg + 0.5 * rho(h) * v;
    // The sail's weight rides on the balloon (ℓ inextensible): its mass too.
    let expected =
        2.0 * std::f64::consts::PI * ((mass + p.sail.mass_kg) / (v * g * drho.abs())).sqrt();
    let period = bob.period_s.unwrap();
    assert!(
        (period / expected - 1.0).abs() < 2e-3,
        "{period} vs {expected}"
    );
}

// ---------------------------------------------------------------------------
// Linear against nonlinear
// ---------------------------------------------------------------------------

/// Left eigenvector of `a` for `lambda` (a row `w` with `w·A = λ·w`).
fn left_eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = lambda + Complex::new(1e-9, 1e-9) * a.norm();
    let m = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(a[(j, i)], 0.0)
            - if i == j {
                shift.conj()
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    let lu = m.lu();
    let mut v = DVector::from_fn(n, |i, _| Complex::new(1.0, 0.1 * i as f64));
    for _ in 0..3 {
        v = lu.solve(&v).unwrap();
        let norm = v.norm();
        v /= Complex::new(norm, 0.0);
    }
    v.map(|c| c.conj())
}

/// σ + iω of mode `index` measured on a simulation started along it: the
/// mode's coordinate `z(t) = w·x(t)` (w the left eigenvector) decays or
/// grows as `e^{λt}`, so its log's slope over the run is λ.
fn measured_eigenvalue(
    d: &Dynamics,
    m: &Modes,
    index: usize,
    periods: f64,
) -> (Complex<f64>, Complex<f64>) {
    let mode = &m.modes[index];
    let lambda = mode.eigenvalue_per_s;
    let duration = periods * mode.period_s.unwrap_or(1.0 / lambda.re.abs());
    let step = (0.02 * mode.period_s.unwrap_or(f64::INFINITY)).min(0.05);
    let run = d
        .simulate(&SimulationInput {
            duration_s: duration,
            time_step_s: step,
            output_interval_s: step,
            perturbation: Perturbation::Mode {
                mode: index,
                amplitude_rad: 0.1f64.to_radians(),
            },
            ..SimulationInput::default()
        })
        .expect("simulation");
    let active = &m.active_states;
    let a = DMatrix::from_fn(active.len(), active.len(), |i, j| {
        m.state_matrix[(active[i], active[j])]
    });
    let w = left_eigenvector(&a, lambda);
    let z = |s: &dynamics::Sample| -> Complex<f64> {
        active
            .iter()
            .enumerate()
            .map(|(k, &i)| w[k] * s.state[i])
            .sum()
    };
    // Unwrap the phase along the run.
    let (mut phase, mut last) = (0.0, z(&run.samples[0]).arg());
    for s in &run.samples[1..] {
        let arg = z(s).arg();
        let mut d = arg - last;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        phase += d;
        last = arg;
    }
    let (first, end) = (&run.samples[0], run.samples.last().unwrap());
    let t = end.time_s - first.time_s;
    let sigma = (z(end).norm() / z(first).norm()).ln() / t;
    (Complex::new(sigma, phase / t), lambda)
}

#[test]
fn a_simulation_along_a_mode_decays_and_swings_as_its_eigenvalue_says() {
    let (p, eq) = reference();
    let d = Dynamics::new(
        &p,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .expect("dynamics");
    let m = d.modes().expect("modes");
    // A fast sail mode and a slow pendulum, oscillatory both.
    let pick = |name: &str| {
        m.modes
            .iter()
            .position(|x| x.name == name && x.oscillatory)
            .unwrap_or_else(|| {
                panic!(
                    "no oscillatory {name} in {:?}",
                    m.modes.iter().map(|x| &x.name).collect::<Vec<_>>()
                )
            })
    };
    for (index, periods) in [
        (pick("sail roll (about the chord)"), 3.0),
        (pick("sail yaw (about the normal)"), 3.0),
        (pick("pendulum across the wind"), 1.0),
    ] {
        let (measured, lambda) = measured_eigenvalue(&d, &m, index, periods);
        let name = &m.modes[index].name;
        assert!(
            (measured.re - lambda.re).abs() <= 0.01 * lambda.re.abs(),
            "{name}: decay {} vs {}",
            measured.re,
            lambda.re
        );
        assert!(
            (measured.im - lambda.im).abs() <= 0.01 * lambda.im.abs(),
            "{name}: frequency {} vs {}",
            measured.im,
            lambda.im
        );
    }
}

// ---------------------------------------------------------------------------
// Invariants
// ---------------------------------------------------------------------------

fn sorted(mut v: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
    v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    v
}

fn same_spectrum(a: &[Complex<f64>], b: &[Complex<f64>], rel: f64) {
    assert_eq!(a.len(), b.len());
    let (a, b) = (sorted(a.to_vec()), sorted(b.to_vec()));
    for (x, y) in a.iter().zip(&b) {
        assert!(close(*x, *y, rel), "{x} vs {y}");
    }
}

#[test]
fn rotating_the_wind_direction_leaves_the_modes_unchanged() {
    let (p, eq) = reference();
    let base = dynamics::modes(
        &p,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .unwrap();
    let (s, c) = 50f64.to_radians().sin_cos();
    let mut q = p.clone();
    q.wind = common::reference_wind_towards([c, s]);
    let eq_q = q.solve(&SolverOptions::default()).unwrap();
    let turned = dynamics::modes(
        &q,
        &eq_q,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .unwrap();
    same_spectrum(&eigenvalues(&base), &eigenvalues(&turned), 1e-6);
}

#[test]
fn a_mirrored_sail_has_the_same_modes() {
    // A sail with symmetric sections (flat wing and tail) flown at +CL and
    // at −CL: each trim is the other's mirror image through the sail's
    // chord–span plane (lift, elevator, sideways pull and drift reversed).
    let mut sail = common::reference_sail();
    sail.wing.camber = Camber::FlatPlate;
    let p = common::problem_for(&sail, ControlMode::LiftCoefficient(0.8));
    let q = common::problem_for(&sail, ControlMode::LiftCoefficient(-0.8));
    let eq_p = p.solve(&SolverOptions::default()).unwrap();
    let eq_q = q.solve(&SolverOptions::default()).unwrap();
    assert!((eq_p.state.elevator_rad + eq_q.state.elevator_rad).abs() < 1e-6);
    assert!(
        (eq_q.state.cross_wind_drift_mps() + eq_p.state.cross_wind_drift_mps()).abs() < 1e-6,
        "the mirror image drifts to the other side"
    );
    let options = DynamicsOptions::default();
    let base = dynamics::modes(&p, &eq_p, &InertiaInput::Estimate, &options).unwrap();
    let mirrored = dynamics::modes(&q, &eq_q, &InertiaInput::Estimate, &options).unwrap();
    same_spectrum(&eigenvalues(&base), &eigenvalues(&mirrored), 1e-6);
}

// ---------------------------------------------------------------------------
// Inputs and the reference design
// ---------------------------------------------------------------------------

#[test]
fn the_reference_design_is_dynamically_stable_and_its_modes_are_named() {
    let (p, eq) = reference();
    let m = dynamics::modes(
        &p,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .unwrap();
    assert_eq!(m.inertia.source, InertiaSource::PlanformEstimate);
    assert_eq!(m.active_states.len(), 14);
    // 14 states: complex pairs counted once.
    let count: usize = m
        .modes
        .iter()
        .map(|x| if x.oscillatory { 2 } else { 1 })
        .sum();
    assert_eq!(count, 14);
    assert!(m.trim_residual_mps2 < 1e-6);
    assert!(m.dynamically_stable);
    assert!(m.modes.iter().any(|x| x.name == "balloon heave"));
    for mode in &m.modes {
        let share: f64 = mode.energy_shares.iter().map(|s| s.share).sum();
        assert!((share - 1.0).abs() < 1e-9);
        assert!((mode.components[0].magnitude - 1.0).abs() < 1e-12);
    }
}

#[test]
fn a_point_that_is_not_an_equilibrium_is_refused() {
    let (p, eq) = reference();
    let mut point = OperatingPoint::from_equilibrium(&p, &eq);
    point.elevator_rad += 0.05;
    let e = Dynamics::at_point(
        &p,
        &point,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .err()
    .expect("refused");
    assert!(matches!(e, DynamicsError::NotAnEquilibrium { .. }), "{e}");
}

#[test]
fn bad_inertia_and_simulation_inputs_are_typed_errors() {
    let (p, eq) = reference();
    let bad = InertiaInput::Components([1.0, 1.0, 5.0, 0.0, 0.0, 0.0]);
    let blamed =
        |input: &InertiaInput| match dynamics::modes(&p, &eq, input, &DynamicsOptions::default()) {
            Err(DynamicsError::Input(e)) => e.issues[0].input.clone(),
            other => panic!("expected an input error, got {other:?}"),
        };
    assert_eq!(blamed(&bad), Input::SailInertia);
    let other_mass = InertiaInput::AvlMass("10 0 0 0 1 1 1\n".into());
    assert_eq!(blamed(&other_mass), Input::SailMassFile { line: None });
    let garbled = InertiaInput::AvlMass("Lunit = 1 m\n10 0 zero 0\n".into());
    assert_eq!(blamed(&garbled), Input::SailMassFile { line: Some(2) });
    let d = Dynamics::new(
        &p,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .unwrap();
    for (input, blamed) in [
        (
            SimulationInput {
                time_step_s: 0.0,
                ..SimulationInput::default()
            },
            DynamicsInput::SimulationTimeStep,
        ),
        (
            SimulationInput {
                duration_s: 1e9,
                ..SimulationInput::default()
            },
            DynamicsInput::SimulationTimeStep,
        ),
        (
            SimulationInput {
                output_interval_s: f64::NAN,
                ..SimulationInput::default()
            },
            DynamicsInput::SimulationOutputInterval,
        ),
        (
            SimulationInput {
                perturbation: Perturbation::States(vec![("no_such_state".into(), 1.0)]),
                ..SimulationInput::default()
            },
            DynamicsInput::PerturbationState("no_such_state".into()),
        ),
        (
            SimulationInput {
                perturbation: Perturbation::Mode {
                    mode: 999,
                    amplitude_rad: 0.01,
                },
                ..SimulationInput::default()
            },
            DynamicsInput::PerturbationMode,
        ),
    ] {
        match d.simulate(&input) {
            Err(DynamicsError::Invalid(e)) => assert_eq!(e.input, blamed, "{e}"),
            other => panic!("expected {blamed:?} to be blamed, got {other:?}"),
        }
    }
    // A state of the wrong size is the caller's program error, typed apart.
    assert!(matches!(
        d.derivative(&[0.0; 3], sailtrim_physics::Vec3::zeros()),
        Err(DynamicsError::StateLength { given: 3, .. })
    ));
    let late = SimulationInput {
        budget: sailtrim_physics::Budget::until(std::time::Instant::now()),
        ..SimulationInput::default()
    };
    assert!(matches!(
        d.simulate(&late),
        Err(DynamicsError::Stopped { .. })
    ));
}

#[test]
fn a_gust_moves_the_sail_and_the_trim_stays_put_without_one() {
    let (p, eq) = reference();
    let d = Dynamics::new(
        &p,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .unwrap();
    let still = d
        .simulate(&SimulationInput {
            duration_s: 20.0,
            time_step_s: 0.02,
            output_interval_s: 1.0,
            ..SimulationInput::default()
        })
        .unwrap();
    let worst = still
        .samples
        .iter()
        .flat_map(|s| s.state.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(worst < 1e-5, "the trim drifts by {worst}");
    let gust = dynamics::Gust {
        samples: vec![
            dynamics::GustSample {
                time_s: 1.0,
                wind_mps: Vec3::zeros(),
            },
            dynamics::GustSample {
                time_s: 2.0,
                wind_mps: Vec3::new(0.0, 2.0, 0.0),
            },
            dynamics::GustSample {
                time_s: 4.0,
                wind_mps: Vec3::zeros(),
            },
        ],
    };
    let hit = d
        .simulate(&SimulationInput {
            duration_s: 20.0,
            time_step_s: 0.02,
            output_interval_s: 1.0,
            gust,
            ..SimulationInput::default()
        })
        .unwrap();
    let alpha0 = still.samples[0].outputs.alpha_rad;
    let swing = hit
        .samples
        .iter()
        .map(|s| {
            (s.outputs.beta_rad - still.samples[0].outputs.beta_rad).abs()
                + (s.outputs.alpha_rad - alpha0).abs()
        })
        .fold(0.0f64, f64::max);
    assert!(
        swing > 1e-3,
        "a 2 m/s gust barely moved the sail ({swing} rad)"
    );
}

// ---------------------------------------------------------------------------
// A tether with mass or drag
// ---------------------------------------------------------------------------

fn cable(linear_density_kg_m: f64, diameter_m: f64) -> sailtrim_physics::tether::Cable {
    use sailtrim_physics::tether::Cable;
    Cable {
        linear_density_kg_m,
        diameter_m,
        normal_drag_coefficient: Cable::DEFAULT_NORMAL_DRAG,
        tangential_drag_coefficient: Cable::DEFAULT_TANGENTIAL_DRAG,
        steps: Cable::DEFAULT_STEPS,
    }
}

/// The inextensible catenary (uniform weight w per length, length L, no
/// drag): pulled at its bottom with H horizontally (along x) and V0 up, its
/// top sits at `X = (H/w)·[asinh(V1/H) − asinh(V0/H)]`,
/// `Z = (1/w)·[√(H² + V1²) − √(H² + V0²)]` with `V1 = V0 + wL`, and the
/// plane turns with the horizontal pull, so `∂Y/∂T_y = X/H`.
fn catenary_chord(t: Vec3, w: f64, l: f64) -> Vec3 {
    let h = t.x.hypot(t.y);
    let (v0, v1) = (t.z, t.z + w * l);
    let x = h / w * ((v1 / h).asinh() - (v0 / h).asinh());
    let z = ((h * h + v1 * v1).sqrt() - (h * h + v0 * v0).sqrt()) / w;
    Vec3::new(x * t.x / h, x * t.y / h, z)
}

#[test]
fn a_heavy_lines_stiffness_is_the_catenarys() {
    use sailtrim_physics::atmosphere::GravityModel;
    use sailtrim_physics::dynamics::cable::LineAtTrim;
    // Gravity held at 9.8 m/s² (an Earth so large that 15 km changes it by
    // 3e-11), so that the closed form applies.
    let g = 9.8;
    let gravity = GravityModel {
        earth_radius_m: 1e15,
        earth_mass_kg: g * 1e30 / GravityModel::default().gravitational_constant,
        ..GravityModel::default()
    };
    let (p, _) = reference();
    for (density, pull) in [
        (1e-3, Vec3::new(300.0, 40.0, 380.0)),
        (5e-3, Vec3::new(250.0, -60.0, -20.0)),
    ] {
        let line_cable = sailtrim_physics::tether::Cable {
            steps: 400,
            ..cable(density, 0.0)
        };
        let line = LineAtTrim {
            cable: &line_cable,
            length_m: 15_000.0,
            bottom_altitude_m: 20_000.0,
            bottom_tension_n: pull,
            ground_velocity_mps: Vec2::zeros(),
            wind: &p.wind,
            gravity: &gravity,
        };
        let law = line.law().expect("stiffness");
        let w = density * g;
        let l = 15_000.0;
        let chord = catenary_chord(pull, w, l);
        assert!(
            (law.chord0_m - chord).norm() <= 1e-8 * chord.norm(),
            "chord {:?} vs the catenary's {chord:?}",
            law.chord0_m
        );
        // The closed form's compliance ∂d/∂T by central differences.
        let mut j = nalgebra::Matrix3::zeros();
        for k in 0..3 {
            let mut e = Vec3::zeros();
            e[k] = 1e-3 * pull.norm();
            let col =
                (catenary_chord(pull + e, w, l) - catenary_chord(pull - e, w, l)) / (2.0 * e[k]);
            j.set_column(k, &col);
        }
        let ours = law.stiffness_n_m.try_inverse().expect("regular");
        assert!(
            (ours - j).norm() <= 1e-5 * j.norm(),
            "compliance {ours} vs the catenary's {j}"
        );
        // The balloon's end carries the pull plus the line's weight.
        let top = -(pull + Vec3::z() * (w * l));
        assert!((law.balloon_force0_n - top).norm() <= 1e-9 * top.norm());
        assert!(
            (law.balloon_per_tension + nalgebra::Matrix3::identity()).norm() <= 1e-7,
            "∂F_B/∂T = −I without drag: {}",
            law.balloon_per_tension
        );
        assert!(law.axial_stiffness_n_m() > 0.0);
    }
}

/// The modes of the straight line against the cable model's less its
/// chord-stretch oscillation (the fastest: a near-weightless line is nearly
/// rigid along its chord).
#[test]
fn a_nearly_weightless_cable_has_the_straight_lines_modes() {
    let (p, eq) = reference();
    let options = DynamicsOptions::default();
    let straight = dynamics::modes(&p, &eq, &InertiaInput::Estimate, &options).unwrap();
    assert!(!straight.cable_approximated());
    assert_eq!(straight.cable_axial_stiffness_n_m, None);
    let mut q = p.clone();
    // 1 mg/m: 0.15 N of line on a 478 N tension.
    q.cable = Some(cable(1e-6, 0.0));
    let eq_q = q.solve(&SolverOptions::default()).unwrap();
    let light = dynamics::modes(&q, &eq_q, &InertiaInput::Estimate, &options).unwrap();
    assert!(light.cable_approximated());
    assert!(light.trim_residual_mps2 < 1e-6);
    assert_eq!(light.state_names.len(), 18);
    let k = light.cable_axial_stiffness_n_m.expect("stiffness");
    let mut ours = eigenvalues(&light);
    ours.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    // The modes list one eigenvalue of each complex pair.
    let stretch = ours[0];
    assert!(
        stretch.norm() > 100.0 * ours[1].norm(),
        "the stretch mode {stretch} with K = {k:.3e} N/m, next {}",
        ours[1]
    );
    assert_eq!(ours.len(), straight.modes.len() + 1);
    for lambda in eigenvalues(&straight) {
        let nearest = ours[1..]
            .iter()
            .min_by(|a, b| (**a - lambda).norm().total_cmp(&(**b - lambda).norm()))
            .unwrap();
        assert!(
            (nearest - lambda).norm() <= 2e-3 * lambda.norm() + 1e-6,
            "straight-line mode {lambda} vs the light cable's nearest {nearest}"
        );
    }
}

/// A heavy, draggy line: its chord gives way (the stretch is a slow mode
/// of its own), the trim is an equilibrium of the model, and the
/// simulation along a mode follows its eigenvalue.
#[test]
fn a_heavy_cables_stiffness_enters_the_modes_and_the_simulation_follows_them() {
    let (p, _) = reference();
    let mut q = p.clone();
    // 1 g/m of 2 mm line: 147 N of weight on a 478 N tension, and drag.
    q.cable = Some(cable(1e-3, 0.002));
    let eq = q.solve(&SolverOptions::default()).unwrap();
    let d = Dynamics::new(
        &q,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .expect("dynamics");
    let m = d.modes().expect("modes");
    assert!(m.trim_residual_mps2 < 1e-6);
    let k = m.cable_axial_stiffness_n_m.expect("stiffness");
    assert!(k > 0.0 && k < 1e3, "axial stiffness {k} N/m");
    let stretch = m
        .modes
        .iter()
        .position(|x| {
            x.components
                .first()
                .is_some_and(|c| c.state == "cable_chord_stretch")
        })
        .expect("a mode led by the chord's stretch");
    for index in [stretch, m.least_damped.expect("a least-damped mode")] {
        let mode = &m.modes[index];
        let periods = if mode.oscillatory { 2.0 } else { 0.5 };
        let (measured, lambda) = measured_eigenvalue(&d, &m, index, periods);
        let name = &mode.name;
        assert!(
            (measured - lambda).norm() <= 0.01 * lambda.norm(),
            "{name}: simulated {measured} vs eigenvalue {lambda}"
        );
    }
}

#[test]
fn the_analysis_reports_the_modes_only_when_asked_and_refuses_a_bad_tensor_before_solving() {
    use sailtrim_physics::analysis::{self, AnalysisError, DynamicsRequest, Options};
    let (p, eq) = reference();
    let plain = analysis::analyze(&p, &Options::default()).expect("plain analysis");
    assert!(plain.dynamics.is_none());
    let asked = Options {
        dynamics: Some(DynamicsRequest::default()),
        ..Options::default()
    };
    let a = analysis::analyze(&p, &asked).expect("analysis with dynamics");
    let report = a.dynamics.expect("asked for");
    assert_eq!(report.inertia.source, InertiaSource::PlanformEstimate);
    let modes = report.modes.expect("modes");
    let direct = dynamics::modes(
        &p,
        &eq,
        &InertiaInput::Estimate,
        &DynamicsOptions::default(),
    )
    .expect("direct modes");
    same_spectrum(&eigenvalues(&modes), &eigenvalues(&direct), 1e-9);
    assert_eq!(modes.dynamically_stable, direct.dynamically_stable);
    // A tensor that breaks the triangle inequality: refused, naming the input,
    // with no solve spent (a one-iteration cap would fail the solve).
    let bad = Options {
        solver: SolverOptions {
            max_iterations: 1,
            ..SolverOptions::default()
        },
        dynamics: Some(DynamicsRequest {
            inertia: InertiaInput::Components([1.0, 1.0, 5.0, 0.0, 0.0, 0.0]),
            ..DynamicsRequest::default()
        }),
        ..Options::default()
    };
    match analysis::analyze(&p, &bad) {
        Err(AnalysisError::Invalid(e)) => assert_eq!(e.issues[0].input, Input::SailInertia),
        other => panic!("expected the tensor to be refused, got {other:?}"),
    }
}
