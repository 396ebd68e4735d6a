//! The balloon–tether–sail equilibrium: closed-form limits, independent
//! balance checks, mode consistency, trends and bad inputs.
//!
//! References are computed here, from the thesis's chapter-3 closed forms
//! (physics.md §8) and from the balances of §4–§6 written out again, never
//! taken from the code under test.

use sailtrim_physics::Vec3;
use sailtrim_physics::atmosphere::{G0_MPS2, GravityModel};
use sailtrim_physics::equilibrium::avl_st::{AvlStError, parse_avl_st};
use sailtrim_physics::equilibrium::stability::{self, Stability};
use sailtrim_physics::equilibrium::{
    BalloonMass, BalloonSpec, ControlMode, DerivativeAxes, DerivativeModel, Equilibrium,
    EquilibriumError, Input, LatticeAero, Problem, SailAero, SailBody, SolverOptions, State,
    StopReason,
};
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::geometry::avl::parse_avl;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::vector::Vec2;
use sailtrim_physics::vlm::VlmSystem;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

use crate::common::{reference_problem, reference_wind_towards, shear_wind, sphere_volume};

/// One point of the α sweep: (α, CL, guidance, θx, tension, δe).
type SweepPoint = (f64, f64, f64, f64, f64, f64);
/// A named quantity read off a sweep point.
type Series = (&'static str, fn(&SweepPoint) -> f64);

/// The reference design with its centre of mass moved (the lattice's
/// moment reference moves with it).
fn with_center_of_mass(mut p: Problem, cm: Vec3) -> Problem {
    p.sail.center_of_mass_m = cm;
    if let SailAero::Lattice(l) = &mut p.aero {
        l.center_of_mass_m = cm;
    }
    p
}

/// A sail for the 2-D limit of physics.md §8, with the `derivatives` model.
///
/// - No profile, induced or elevator drag and no side force: the only
///   aerodynamic force is the lift, normal to the flow and to the span.
/// - The tether point lies on the spanwise line through the CM (same
///   chordwise x and normal z), `y_cm` from it.
/// - Pitch: Cm = −0.5·α − 1.0·δe about the CM; the tether, pulling along the
///   span line through the CM, adds no moment about the span, so the
///   elevator trims Cm = 0 and CL = 0.2 + 5.5·α is the lift at the commanded α.
/// - Roll and yaw in stability axes (the model's default, AVL's and the
///   thesis's eq 4.23), moments about the CM: "the lift acts at `y_l`" means
///   M_cm = (r_lift − r_cm) × F_lift with r_lift − r_cm = (y_l − y_cm)·ŷ
///   (geometry axes G: x aft, y root→tip, z normal) and F_lift along
///   (−sin α, 0, cos α). That moment lies along stability x (the flow), so
///   Cl' = CL·(y_cm − y_l)/b and Cn' = 0, exact at every α (Cl' > 0 for a
///   centre of lift above the CM). The stability analysis and the solver's
///   start read `y_l` back from these moments; the reference span `b` is
///   `3·y_l`, so that half of it (what they used to take) would be wrong.
fn two_d_problem(mass_kg: f64, y_cm: f64, y_l: f64, alpha_rad: f64, radius_m: f64) -> Problem {
    let (cl0, cl_alpha) = (0.2, 5.5);
    let span = 3.0 * y_l;
    let arm = (y_cm - y_l) / span;
    let (x, z) = (0.35, 0.02);
    Problem {
        sail: SailBody {
            mass_kg,
            center_of_mass_m: Vec3::new(x, y_cm, z),
            tether_point_m: Vec3::new(x, 0.0, z),
            cl_max: 1.0,
            section_cl_max: 1.2,
            elevator_limit_rad: 20f64.to_radians(),
        },
        aero: SailAero::Derivatives(DerivativeModel {
            area_m2: 10.4,
            chord_m: 1.3,
            span_m: span,
            cl0,
            cl_alpha,
            pitch_alpha: -0.5,
            pitch_de: -1.0,
            roll0: arm * cl0,
            roll_alpha: arm * cl_alpha,
            ..Default::default()
        }),
        balloon: BalloonSpec {
            mass: BalloonMass::FloatAltitude(35_000.0),
            volume_m3: sphere_volume(radius_m),
            drag_coefficient: 0.47,
        },
        tether_length_m: 15_000.0,
        cable: None,
        wind: shear_wind([1.0, 0.0], 10.0, 30.0),
        control: ControlMode::Alpha(alpha_rad),
        gravity: GravityModel::default(),
    }
}

fn solve(p: &Problem) -> Equilibrium {
    match p.solve(&SolverOptions::default()) {
        Ok(e) => e,
        Err(e) => panic!("no equilibrium: {e}"),
    }
}

/// The thesis's O frame in east–north–up: x̂o along the wind at the balloon,
/// ĵo up, k̂o = x̂o × ĵo (to the right looking downwind).
fn o_frame(s: &State) -> (Vec3, Vec3, Vec3) {
    let w = s.wind_balloon_mps;
    let n = w[0].hypot(w[1]);
    let x = Vec3::new(w[0] / n, w[1] / n, 0.0);
    let y = Vec3::z();
    (x, y, x.cross(&y))
}

/// Guidance: the tether force on the balloon across the wind, N.
fn guidance_n(s: &State) -> f64 {
    s.tension_on_balloon_n.dot(&o_frame(s).2)
}

/// |a − b| ≤ tol·max(|a|, |b|, floor).
fn close(a: f64, b: f64, tol: f64, floor: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(floor)
}

/// The scaled unknowns of a state (state.rs: angles in rad, altitudes in km,
/// tension in sail weights m·g0, drift in m/s), in the order of `UNKNOWNS`.
fn scaled_unknowns(p: &Problem, s: &State) -> [f64; 11] {
    let w = p.sail.mass_kg * G0_MPS2;
    let t = s.tension_on_balloon_n;
    [
        s.theta_rad[0],
        s.theta_rad[1],
        s.theta_rad[2],
        s.elevator_rad,
        s.sail_altitude_m / 1000.0,
        t.x / w,
        t.y / w,
        t.z / w,
        s.drift_mps[0],
        s.drift_mps[1],
        s.balloon_altitude_m / 1000.0,
    ]
}

// ---------------------------------------------------------------------------
// 1. The 2-D limit
// ---------------------------------------------------------------------------

#[test]
fn in_the_two_dimensional_limit_guidance_and_vertical_load_follow_the_chapter_3_closed_forms() {
    // (sail mass, y_cm, y_l): y_cm/y_l = 1.5 and 3, both well inside the
    // taut-tether range at this lift.
    for (mass, y_cm, y_l) in [(20.0, 4.8, 3.2), (8.0, 6.0, 2.0), (20.0, 6.0, 2.0)] {
        for alpha_deg in [2.0f64, 6.0] {
            // A 500 m balloon: its drift is ~1 % of the sail's airspeed, so
            // the sail's wind frame is within ~0.01 rad of O. (A 2000 m one
            // floats ~2.8e8 kg, and its buoyancy residual, scaled by a 200 N
            // sail weight, cannot reach 1e-9 in f64: the solver stalls at ~1e-8.)
            let p = two_d_problem(mass, y_cm, y_l, alpha_deg.to_radians(), 500.0);
            let eq = solve(&p);
            let s = &eq.state;
            let drift = s.drift_mps[0].hypot(s.drift_mps[1]);
            assert!(
                drift < 0.015 * s.airspeed_mps,
                "drift {drift} m/s is not negligible"
            );
            assert!(s.loads.cd == 0.0 && s.loads.cy == 0.0);

            let (area, _, _) = p.aero.reference();
            let lift = s.dynamic_pressure_pa * s.loads.cl * area;
            let weight = p.sail.mass_kg * p.gravity.gravity_mps2(s.sail_altitude_m);
            let r = y_l / y_cm;
            let t_zo = lift * (1.0 - (lift / weight * r).powi(2)).sqrt();
            let t_yo = weight - lift * lift / weight * r;

            let t = s.tension_on_balloon_n;
            let (_, _, ko) = o_frame(s);
            let guidance = t.dot(&ko);
            // The tether force on the balloon points down: −T_y is the vertical load.
            let vertical_load = -t.z;
            println!(
                "m {mass} y_cm/y_l {:.2} α {alpha_deg}°: L {lift:.4} W {weight:.4} guidance {guidance:.5} vs T_zo {t_zo:.5} ({:+.2e}); load {vertical_load:.6} vs T_yo {t_yo:.6} ({:+.2e}); drift {drift:.4}",
                1.0 / r,
                guidance / t_zo - 1.0,
                vertical_load / t_yo - 1.0
            );
            assert!(
                close(guidance, t_zo, 5e-3, 0.0),
                "guidance {guidance} vs {t_zo}"
            );
            assert!(
                close(vertical_load, t_yo, 5e-3, 0.0),
                "vertical load {vertical_load} vs {t_yo}"
            );

            // Tighter, in the sail's own wind frame (horizontal, along the
            // sail's air velocity, recomputed here): there the closed form is
            // exact, the O frame differing only by the drift angle ψ.
            let va = s.sail_air_velocity_mps;
            let n = va[0].hypot(va[1]);
            let xw = Vec3::new(va[0] / n, va[1] / n, 0.0);
            let kw = xw.cross(&Vec3::z());
            assert!(
                close(t.dot(&kw), t_zo, 1e-7, 0.0),
                "{} vs {t_zo}",
                t.dot(&kw)
            );
            assert!(
                t.dot(&xw).abs() < 1e-7 * t_zo,
                "along-flow tension {}",
                t.dot(&xw)
            );
            assert!(close(vertical_load, t_yo, 1e-7, 0.0));
            // Guidance to the right of the wind at positive lift (geometry +z).
            assert!(guidance > 0.0);

            // The span's tilt from the vertical: sin θx = (y_l/y_cm)·L/W.
            // Span direction tether → tip is geometry +y, body −y.
            let span_down = s.body_to_enu * Vec3::new(0.0, -1.0, 0.0);
            let tilt = (-span_down.z).clamp(-1.0, 1.0).acos();
            let expected = (r * lift / weight).asin();
            assert!(
                (tilt - expected).abs() < 1e-7,
                "tilt {} vs {}",
                tilt.to_degrees(),
                expected.to_degrees()
            );
            // The span leans across the flow, not along it (no drag to swing it).
            assert!(span_down.dot(&xw).abs() < 1e-7);
            assert!(s.beta_rad.abs() < 1e-7, "β {}", s.beta_rad);
        }
    }
}

// ---------------------------------------------------------------------------
// 3. Control modes
// ---------------------------------------------------------------------------

fn assert_same_state(a: &State, b: &State, tol: f64) {
    for i in 0..3 {
        assert!(
            close(a.theta_rad[i], b.theta_rad[i], tol, 1e-2),
            "θ{i}: {} vs {}",
            a.theta_rad[i],
            b.theta_rad[i]
        );
    }
    assert!(close(a.elevator_rad, b.elevator_rad, tol, 1e-2));
    assert!(close(a.alpha_rad, b.alpha_rad, tol, 1e-2));
    assert!(close(a.sail_altitude_m, b.sail_altitude_m, tol, 0.0));
    assert!(close(a.balloon_altitude_m, b.balloon_altitude_m, tol, 0.0));
    let (ta, tb) = (a.tension_on_balloon_n, b.tension_on_balloon_n);
    assert!(close(ta.norm(), tb.norm(), tol, 0.0));
    assert!((ta - tb).norm() <= tol * ta.norm(), "{ta:?} vs {tb:?}");
    for i in 0..2 {
        assert!(close(a.drift_mps[i], b.drift_mps[i], tol, 1e-2));
    }
    assert!(close(a.loads.cl, b.loads.cl, tol, 0.0));
}

#[test]
fn solving_by_alpha_by_the_elevator_it_returns_and_by_the_cl_it_returns_gives_one_state() {
    let by_alpha = solve(&reference_problem(ControlMode::Alpha(6f64.to_radians())));
    let a = &by_alpha.state;
    assert!((a.alpha_rad - 6f64.to_radians()).abs() < 1e-9);
    let by_elevator = solve(&reference_problem(ControlMode::Elevator(a.elevator_rad)));
    let by_cl = solve(&reference_problem(ControlMode::LiftCoefficient(a.loads.cl)));
    println!(
        "α 6°: δe {:.6}°, CL {:.6}; by δe: α {:.9}°, by CL: α {:.9}°",
        a.elevator_rad.to_degrees(),
        a.loads.cl,
        by_elevator.state.alpha_rad.to_degrees(),
        by_cl.state.alpha_rad.to_degrees()
    );
    assert_same_state(a, &by_elevator.state, 1e-6);
    assert_same_state(a, &by_cl.state, 1e-6);
}

// ---------------------------------------------------------------------------
// 4. Sweep
// ---------------------------------------------------------------------------

#[test]
fn an_alpha_sweep_up_to_cl_max_is_smooth_and_guidance_grows_with_diminishing_returns() {
    let step = 0.5f64.to_radians();
    let mut points = Vec::new(); // (α, CL, guidance, θx, tension, δe)
    for k in 0.. {
        let alpha = k as f64 * step;
        let eq = solve(&reference_problem(ControlMode::Alpha(alpha)));
        let s = &eq.state;
        if s.loads.cl > 1.0 {
            break;
        }
        assert!(!eq.flags.stall && !eq.flags.elevator_saturated);
        points.push((
            alpha,
            s.loads.cl,
            guidance_n(s),
            s.theta_rad[0],
            s.tension_on_balloon_n.norm(),
            s.elevator_rad,
        ));
    }
    for p in &points {
        println!(
            "α {:5.2}° CL {:.4} guidance {:8.4} N θx {:7.3}° |T| {:.3} δe {:7.3}°",
            p.0.to_degrees(),
            p.1,
            p.2,
            p.3.to_degrees(),
            p.4,
            p.5.to_degrees()
        );
    }
    assert!(
        points.len() >= 15,
        "only {} points below CL_max",
        points.len()
    );
    assert!(points[0].1 > 0.0, "the cambered sail lifts at α = 0");
    // Smooth: second differences of every quantity small against its range.
    let series: [Series; 5] = [
        ("CL", |p| p.1),
        ("guidance", |p| p.2),
        ("θx", |p| p.3),
        ("tension", |p| p.4),
        ("δe", |p| p.5),
    ];
    for (name, f) in series {
        let v: Vec<f64> = points.iter().map(f).collect();
        let range = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min);
        let first: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
        for (i, w) in v.windows(3).enumerate() {
            let d2 = w[2] - 2.0 * w[1] + w[0];
            assert!(
                d2.abs() < 0.02 * range,
                "{name} jumps at point {}: second difference {d2} against a range of {range}",
                i + 1
            );
        }
        // No sign change of the first difference (monotonic) except for
        // the tension, which need not be.
        if name != "tension" {
            assert!(
                first.iter().all(|d| d.signum() == first[0].signum()),
                "{name} is not monotonic: {first:?}"
            );
        }
    }
    // Guidance: positive, increasing in CL, with decreasing increments per
    // unit CL (concave in CL).
    let slopes: Vec<f64> = points
        .windows(2)
        .map(|w| (w[1].2 - w[0].2) / (w[1].1 - w[0].1))
        .collect();
    println!("d(guidance)/dCL: {slopes:?}");
    assert!(points.iter().all(|p| p.2 > 0.0));
    assert!(slopes.iter().all(|s| *s > 0.0));
    for w in slopes.windows(2) {
        assert!(w[1] < w[0], "guidance is not concave in CL: {slopes:?}");
    }
}

// ---------------------------------------------------------------------------
// 5. Bad and impossible inputs
// ---------------------------------------------------------------------------

fn solve_err(p: &Problem) -> EquilibriumError {
    match p.solve(&SolverOptions::default()) {
        Ok(e) => panic!("an answer where an error was expected: {:?}", e.state),
        Err(e) => e,
    }
}

#[test]
fn a_cl_above_cl_max_is_refused_as_unreachable() {
    for cl in [1.2, -1.01] {
        let e = solve_err(&reference_problem(ControlMode::LiftCoefficient(cl)));
        assert!(
            matches!(
                &e,
                EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == Input::ControlValue)
            ),
            "{e:?}"
        );
        assert!(e.to_string().contains("unreachable"), "{e}");
    }
}

#[test]
fn a_float_altitude_outside_the_standard_atmosphere_is_refused() {
    for h in [90_000.0, -100.0, f64::NAN] {
        let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
        p.balloon.mass = BalloonMass::FloatAltitude(h);
        let e = solve_err(&p);
        assert!(
            matches!(
                &e,
                EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == Input::BalloonFloatAltitude)
            ),
            "{h}: {e:?}"
        );
    }
    // Inside the atmosphere but with the sail below sea level.
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
    p.balloon.mass = BalloonMass::FloatAltitude(10_000.0);
    assert!(matches!(
        solve_err(&p),
        EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == Input::BalloonFloatAltitude)
    ));
}

#[test]
fn a_sail_without_mass_is_refused() {
    for m in [0.0, -5.0, f64::INFINITY] {
        let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
        p.sail.mass_kg = m;
        let e = solve_err(&p);
        assert!(
            matches!(
                &e,
                EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == Input::SailMass)
            ),
            "{m}: {e:?}"
        );
    }
}

#[test]
fn without_a_wind_difference_the_sail_has_no_airspeed_and_no_answer_is_made_up() {
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
    p.wind = shear_wind([1.0, 0.0], 20.0, 20.0);
    let e = solve_err(&p);
    assert!(matches!(&e, EquilibriumError::NoRelativeWind), "{e:?}");
}

/// Whether `e` is an invalid input naming `input`.
fn names(e: &EquilibriumError, input: Input) -> bool {
    matches!(e, EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == input))
}

#[test]
fn a_balloon_too_small_to_float_is_refused_as_an_input_error_on_its_size_or_mass() {
    // Issue 11: an input error at the balloon's size (or mass), not a failed solve.
    // 10 m radius: ρ(35 km)·V = 35 kg cannot carry a 50 kg sail.
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
    p.balloon.volume_m3 = sphere_volume(10.0);
    let e = solve_err(&p);
    assert!(names(&e, Input::BalloonSize), "{e:?}");
    // A given mass that sinks even with the sail on the ground
    // (ρ(15 km)·V ≈ 102 t).
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
    p.balloon.mass = BalloonMass::Given(200_000.0);
    let e = solve_err(&p);
    assert!(names(&e, Input::BalloonSize), "{e:?}");
    // A given mass so light it would rise above 86 km (ρ(86 km)·V ≈ 7 t).
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
    p.balloon.mass = BalloonMass::Given(1.0);
    p.balloon.volume_m3 = 1e9;
    let e = solve_err(&p);
    assert!(names(&e, Input::BalloonMass), "{e:?}");
}

#[test]
fn a_solve_cut_short_reports_non_convergence_with_its_residuals() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let options = SolverOptions {
        max_iterations: 1,
        continuation_steps: 0,
        ..SolverOptions::default()
    };
    match p.solve(&options) {
        Err(EquilibriumError::NotConverged {
            reason,
            iterations,
            residual_norm,
            residuals,
        }) => {
            assert_eq!(reason, StopReason::MaxIterations);
            assert_eq!(iterations, 1);
            assert_eq!(residuals.len(), 11);
            assert!(residual_norm > 1e-9 && residual_norm.is_finite());
            let largest = residuals.iter().fold(0.0f64, |m, r| m.max(r.abs()));
            assert_eq!(largest, residual_norm);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_lift_the_hanging_tether_cannot_hold_never_yields_a_pushing_tether() {
    // The 2-D sail with y_cm/y_l = 3, 50 g: at the 20 km conditions of the
    // start the closed form wants T_yo = W − (L²/W)(y_l/y_cm) far below zero
    // (L ≈ 140 N against W ≈ 0.5 N). The straight-tether model has no pushing
    // state: either the solver finds an equilibrium with the sail risen into
    // thin, slow air on a taut tether, or it reports a typed failure.
    let p = two_d_problem(0.05, 6.0, 2.0, 6f64.to_radians(), 50.0);
    let weight = 0.05 * p.gravity.gravity_mps2(20_000.0);
    let q20 = 0.5 * 0.088910 * 20.0f64.powi(2);
    let lift = q20 * (0.2 + 5.5 * 6f64.to_radians()) * 10.4;
    assert!(weight - lift * lift / weight / 3.0 < 0.0);
    match p.solve(&SolverOptions::default()) {
        Ok(eq) => {
            let s = &eq.state;
            println!(
                "taut: sail at {:.1} m, balloon at {:.1} m, T {:?}, q {:.5} Pa",
                s.sail_altitude_m,
                s.balloon_altitude_m,
                s.tension_on_balloon_n,
                s.dynamic_pressure_pa
            );
            assert!(s.tension_on_balloon_n.z < 0.0, "pushing tether {s:?}");
            assert!(s.sail_altitude_m < s.balloon_altitude_m);
            let lift = s.dynamic_pressure_pa * s.loads.cl * 10.4;
            let w = s.sail_weight_n;
            assert!(close(
                -s.tension_on_balloon_n.z,
                w - lift * lift / w / 3.0,
                1e-6,
                0.0
            ));
        }
        Err(
            e @ (EquilibriumError::SlackTether { .. }
            | EquilibriumError::NotConverged { .. }
            | EquilibriumError::SailAboveBalloon),
        ) => println!("{e}"),
        Err(e) => panic!("unexpected error {e:?}"),
    }
}

// ---------------------------------------------------------------------------
// 6. Invariants
// ---------------------------------------------------------------------------

#[test]
fn every_scaled_residual_vanishes_at_the_returned_state() {
    for control in [
        ControlMode::LiftCoefficient(0.8),
        ControlMode::Alpha(3f64.to_radians()),
        ControlMode::Elevator(-4f64.to_radians()),
    ] {
        let p = reference_problem(control);
        let eq = solve(&p);
        let x = scaled_unknowns(&p, &eq.state);
        let s = p.evaluate(&x, eq.balloon_mass_kg).unwrap();
        let worst = s.residuals.iter().fold(0.0f64, |m, r| m.max(r.abs()));
        println!(
            "{control:?}: largest residual {worst:e} (reported {:e})",
            eq.solver.residual_norm
        );
        assert!(worst <= 1e-9, "{:?}", s.residuals);
        assert!(eq.solver.residual_norm <= 1e-9);
        assert!(eq.solver.converged);
        // The re-evaluated state is the returned one.
        assert!((s.tension_on_balloon_n - eq.state.tension_on_balloon_n).norm() < 1e-9);
        assert_eq!(s.loads.cl, eq.state.loads.cl);
    }
}

#[test]
fn every_balance_holds_when_written_out_again_at_the_returned_state() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let eq = solve(&p);
    let s = &eq.state;
    let g = GravityModel::default();
    let t = s.tension_on_balloon_n;
    let h_b = s.balloon_altitude_m;
    let rho_b = sailtrim_physics::atmosphere::us76(h_b)
        .unwrap()
        .density_kg_m3;
    // Balloon, vertical: buoyancy against the tether's pull.
    let buoyancy = (rho_b * p.balloon.volume_m3 - eq.balloon_mass_kg) * g.gravity_mps2(h_b);
    assert!(close(buoyancy, -t.z, 1e-8, 0.0), "{buoyancy} vs {}", -t.z);
    // Balloon, horizontal: K·V·|V| = T_h with K = ½πC_Dρ R², R = 50 m.
    let k = 0.5 * std::f64::consts::PI * 0.47 * rho_b * 50.0 * 50.0;
    let v = s.drift_mps;
    let speed = v[0].hypot(v[1]);
    let th = t.x.hypot(t.y);
    assert!(close(k * v[0] * speed, t.x, 1e-8, th));
    assert!(close(k * v[1] * speed, t.y, 1e-8, th));
    // Sail: weight + aerodynamic force = tether force on the balloon (E frame).
    let weight = Vec3::new(0.0, 0.0, -50.0 * g.gravity_mps2(s.sail_altitude_m));
    let f = s.aero_force_enu_n + weight;
    assert!((f - t).norm() < 1e-8 * t.norm(), "{f:?} vs {t:?}");
    // Airspeed: the balloon's ground velocity minus the wind at the sail.
    let wb = p.wind.at(h_b).velocity_mps;
    let ws = p.wind.at(s.sail_altitude_m).velocity_mps;
    let va = [wb[0] + v[0] - ws[0], wb[1] + v[1] - ws[1]];
    let rho_s = sailtrim_physics::atmosphere::us76(s.sail_altitude_m)
        .unwrap()
        .density_kg_m3;
    assert!(close(
        s.dynamic_pressure_pa,
        0.5 * rho_s * (va[0] * va[0] + va[1] * va[1]),
        1e-12,
        0.0
    ));
    // Tether: straight from the balloon to the tether point, along T.
    let arm = p.sail.tether_point_m - p.sail.center_of_mass_m;
    let arm_body = Vec3::new(-arm.x, -arm.y, arm.z);
    let h_t = s.sail_altitude_m + (s.body_to_enu * arm_body).z;
    assert!(close(h_b - h_t, 15_000.0 * (-t.z) / t.norm(), 1e-9, 0.0));
    // The tether point is above the CM (the sail hangs).
    assert!(h_t > s.sail_altitude_m + 4.0);
}

/// The state of `s` in its own O frame: (guidance, along-wind pull, up pull,
/// cross-wind drift, along-wind drift).
fn o_components(s: &State) -> [f64; 5] {
    let (xo, yo, ko) = o_frame(s);
    let t = s.tension_on_balloon_n;
    let d = Vec3::new(s.drift_mps[0], s.drift_mps[1], 0.0);
    [t.dot(&ko), t.dot(&xo), t.dot(&yo), d.dot(&ko), d.dot(&xo)]
}

#[test]
fn wind_towards_the_west_or_the_north_gives_the_same_answer_turned_with_it() {
    let east = solve(&reference_problem(ControlMode::LiftCoefficient(0.8)));
    let e = &east.state;
    let ground_e = [
        e.wind_balloon_mps[0] + e.drift_mps[0],
        e.wind_balloon_mps[1] + e.drift_mps[1],
    ];
    for (heading, turn) in [
        ([-1.0, 0.0], [[-1.0, 0.0], [0.0, -1.0]]),
        ([0.0, 1.0], [[0.0, -1.0], [1.0, 0.0]]),
    ] {
        let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
        p.wind = reference_wind_towards(heading);
        let turned = solve(&p);
        let w = &turned.state;
        let (a, b) = (o_components(e), o_components(w));
        println!("heading {heading:?}: O components {b:?} (east {a:?})");
        for i in 0..5 {
            assert!(
                close(a[i], b[i], 1e-7, 1e-3),
                "component {i}: {} vs {}",
                a[i],
                b[i]
            );
        }
        assert!(close(guidance_n(e).abs(), guidance_n(w).abs(), 1e-7, 0.0));
        // Same side of the wind (to its right): the sail is the same sail.
        assert!(guidance_n(w) > 0.0);
        // Ground velocity turned with the wind.
        let ground = [
            w.wind_balloon_mps[0] + w.drift_mps[0],
            w.wind_balloon_mps[1] + w.drift_mps[1],
        ];
        for (i, row) in turn.iter().enumerate() {
            let expected = row[0] * ground_e[0] + row[1] * ground_e[1];
            assert!(
                close(ground[i], expected, 1e-7, 1e-3),
                "{ground:?} vs {ground_e:?}"
            );
        }
        assert!(close(w.sail_altitude_m, e.sail_altitude_m, 1e-9, 0.0));
        assert!(close(w.balloon_altitude_m, e.balloon_altitude_m, 1e-9, 0.0));
        for i in 0..3 {
            assert!(close(w.theta_rad[i], e.theta_rad[i], 1e-7, 1e-2));
        }
        assert!(close(w.elevator_rad, e.elevator_rad, 1e-7, 1e-2));
    }
    // Wind towards the east: the sail steers to the south (right of the wind).
    assert!(ground_e[1] < -1.0, "{ground_e:?}");
}

#[test]
fn a_stronger_shear_gives_more_guidance() {
    let mut last = 0.0;
    for high in [26.0, 30.0, 34.0, 38.0] {
        let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
        p.wind = shear_wind([1.0, 0.0], 10.0, high);
        let s = solve(&p).state;
        let g = guidance_n(&s);
        println!(
            "wind at 35 km {high} m/s: guidance {g:.4} N, q {:.4} Pa",
            s.dynamic_pressure_pa
        );
        assert!(g > last * 1.05, "{g} after {last}");
        last = g;
    }
}

// ---------------------------------------------------------------------------
// 7. Stability
// ---------------------------------------------------------------------------

fn stability_of(p: &Problem) -> (Equilibrium, Stability) {
    let eq = solve(p);
    let st = stability::analyze(p, &eq).unwrap();
    (eq, st)
}

#[test]
fn the_full_and_closed_form_static_margins_agree_on_the_reference_design() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let (_, st) = stability_of(&p);
    println!(
        "SM full {:.5}, closed form {:.5}, x_np {:.5}, x_eff {:.5}, y_l {:.5}, stable {}",
        st.static_margin,
        st.closed_form_static_margin,
        st.neutral_point_x_m,
        st.effective_pivot_x_m,
        st.lift_arm_m,
        st.stable
    );
    assert!(st.static_margin > 0.0 && st.closed_form_static_margin > 0.0 && st.stable);
    assert!((st.static_margin - st.closed_form_static_margin).abs() < 0.01);
    // The closed form's ingredients, recomputed: x_eff and the margin in the
    // mean aerodynamic chord of the 1.6/1.0 m wing.
    let r = st.lift_arm_m / 4.8;
    let x_eff = (1.0 - r) * 0.4 + r * 0.462;
    assert!((st.effective_pivot_x_m - x_eff).abs() < 1e-12);
    let taper: f64 = 1.0 / 1.6;
    let mac = 2.0 / 3.0 * 1.6 * (1.0 + taper + taper * taper) / (1.0 + taper);
    let (_, chord, _) = p.aero.reference();
    assert!(
        (chord - mac).abs() < 1e-3,
        "reference chord {chord} vs MAC {mac}"
    );
    assert!(close(
        st.closed_form_static_margin,
        (st.neutral_point_x_m - x_eff) / chord,
        1e-12,
        0.0
    ));
    // The centre of lift lies between the root and the tip, near mid-span.
    assert!(st.lift_arm_m > 3.0 && st.lift_arm_m < 4.5);
}

#[test]
fn moving_the_centre_of_mass_aft_past_the_tethered_limit_makes_the_sail_unstable() {
    let base = reference_problem(ControlMode::LiftCoefficient(0.8));
    let (_, st) = stability_of(&base);
    let (x_t, y_cm) = (0.4, 4.8);
    let y_l = st.lift_arm_m;
    let limit = x_t + y_cm / y_l * (st.neutral_point_x_m - x_t);
    let (_, chord, _) = base.aero.reference();
    println!(
        "CG limit {limit:.4} m (x_np {:.4}, y_l {y_l:.4})",
        st.neutral_point_x_m
    );
    // Past the limit by a tenth of the chord: both margins negative, unstable.
    let aft = with_center_of_mass(
        reference_problem(ControlMode::LiftCoefficient(0.8)),
        Vec3::new(limit + 0.1 * chord, y_cm, 0.0),
    );
    let (_, st_aft) = stability_of(&aft);
    println!(
        "x_cm {:.4}: SM full {:.5}, closed form {:.5}, stable {}",
        limit + 0.1 * chord,
        st_aft.static_margin,
        st_aft.closed_form_static_margin,
        st_aft.stable
    );
    assert!(st_aft.closed_form_static_margin < 0.0);
    assert!(st_aft.static_margin < 0.0);
    assert!(!st_aft.stable);
    // The closed-form margin is linear in x_cm with slope −(y_l/y_cm)/c and
    // vanishes at the limit (y_l and x_np shift a little with the trim).
    let expected = -(y_l / y_cm) * 0.1;
    assert!(
        (st_aft.closed_form_static_margin - expected).abs() < 0.02,
        "{} vs {expected}",
        st_aft.closed_form_static_margin
    );
    // Aft of the neutral point but ahead of the tethered limit: unstable
    // about the CM alone, stable on the tether (the margin and the flag agree).
    let between = 0.5 * (st.neutral_point_x_m + limit);
    let (_, st_between) = stability_of(&with_center_of_mass(
        reference_problem(ControlMode::LiftCoefficient(0.8)),
        Vec3::new(between, y_cm, 0.0),
    ));
    println!(
        "x_cm {between:.4}: SM full {:.5}, closed form {:.5}, stable {}",
        st_between.static_margin, st_between.closed_form_static_margin, st_between.stable
    );
    assert!(between > st_between.neutral_point_x_m + 0.02);
    assert!(st_between.closed_form_static_margin > 0.0);
    assert!(st_between.static_margin > 0.0);
    assert!(st_between.stable);
    // Just either side of the limit (±5 % of the chord): the sign flips there.
    for (dx, stable) in [(-0.05, true), (0.05, false)] {
        let (_, st_near) = stability_of(&with_center_of_mass(
            reference_problem(ControlMode::LiftCoefficient(0.8)),
            Vec3::new(limit + dx * chord, y_cm, 0.0),
        ));
        assert_eq!(st_near.stable, stable, "{dx}: {st_near:?}");
        assert_eq!(st_near.static_margin > 0.0, stable, "{dx}: {st_near:?}");
        assert_eq!(
            st_near.closed_form_static_margin > 0.0,
            stable,
            "{dx}: {st_near:?}"
        );
    }
    // Ahead of the limit and of the neutral point: stable.
    let fore = with_center_of_mass(
        reference_problem(ControlMode::LiftCoefficient(0.8)),
        Vec3::new(x_t, y_cm, 0.0),
    );
    let (_, st_fore) = stability_of(&fore);
    assert!(st_fore.static_margin > 0.0 && st_fore.closed_form_static_margin > 0.0);
    assert!(st_fore.stable);
}

#[test]
fn in_the_two_dimensional_limit_the_full_model_margin_is_the_tether_corrected_closed_form() {
    // The 2-D sail with the tether point ahead of or behind the CM and
    // Cm_α about the CM = CL_α·(x_cm − x_np)/c, x_np = 0.55 m. The first
    // case is the telling one: the CM lies aft of the neutral point (unstable
    // about the CM) but the pivot x_eff lies ahead of it (stable on the tether).
    let (x_np, chord) = (0.55, 1.3);
    let (y_cm, y_l) = (4.8, 3.2);
    for (x_t, x_cm) in [(0.2, 0.6), (0.4, 0.6), (0.5, 0.6), (0.7, 0.6), (0.8, 0.6)] {
        let mut p = two_d_problem(20.0, y_cm, y_l, 6f64.to_radians(), 500.0);
        p.sail.tether_point_m = Vec3::new(x_t, 0.0, 0.0);
        p.sail.center_of_mass_m = Vec3::new(x_cm, y_cm, 0.0);
        if let SailAero::Derivatives(d) = &mut p.aero {
            d.chord_m = chord;
            d.pitch_alpha = d.cl_alpha * (x_cm - x_np) / chord;
        }
        let (_, st) = stability_of(&p);
        let r = y_l / y_cm;
        let x_eff = (1.0 - r) * x_t + r * x_cm;
        let expected = (x_np - x_eff) / chord;
        println!(
            "x_T {x_t} x_cm {x_cm}: SM full {:.5}, closed form {expected:.5} (reported {:.5}), about the CM {:.5}, stable {}",
            st.static_margin,
            st.closed_form_static_margin,
            (x_np - x_cm) / chord,
            st.stable
        );
        assert!(
            (st.neutral_point_x_m - x_np).abs() < 1e-6,
            "x_np {}",
            st.neutral_point_x_m
        );
        assert!((st.lift_arm_m - y_l).abs() < 1e-12);
        assert!((st.closed_form_static_margin - expected).abs() < 1e-6);
        // The closed form neglects the fore–aft lean of the span, atan(Δx/y_cm):
        // a second-order difference, 0.007 c at Δx = 0.4 m.
        assert!(
            (st.static_margin - expected).abs() < 0.01,
            "full {} vs closed form {expected}",
            st.static_margin
        );
        assert_eq!(st.stable, expected > 0.0);
    }
}

// ---------- the tether with mass and drag (issue 6) ----------

mod cable {
    use super::*;
    use sailtrim_physics::atmosphere::GravityModel;
    use sailtrim_physics::tether::{Cable, LineStart, integrate};

    fn line(linear_density_kg_m: f64, diameter_m: f64, steps: usize) -> Cable {
        Cable {
            linear_density_kg_m,
            diameter_m,
            normal_drag_coefficient: Cable::DEFAULT_NORMAL_DRAG,
            tangential_drag_coefficient: Cable::DEFAULT_TANGENTIAL_DRAG,
            steps,
        }
    }

    fn solved(p: &Problem) -> sailtrim_physics::equilibrium::Equilibrium {
        p.solve(&SolverOptions::default())
            .expect("the reference design converges")
    }

    fn guidance(e: &sailtrim_physics::equilibrium::Equilibrium) -> f64 {
        // The reference wind blows towards the east: cross-wind right is south.
        -e.state.tension_on_balloon_n.y
    }

    /// Uniform gravity g0 (a huge, heavy Earth), for comparing with the analytic catenary.
    fn uniform_gravity() -> GravityModel {
        let radius = 1e15;
        GravityModel {
            gravitational_constant: 6.67430e-11,
            earth_mass_kg: 9.80665 * radius * radius / 6.67430e-11,
            earth_radius_m: radius,
        }
    }

    #[test]
    fn a_line_without_mass_or_drag_is_the_straight_tether_to_round_off() {
        // The march itself: a weightless, dragless line is straight with constant tension.
        let t0 = Vec3::new(-30.0, 110.0, 460.0);
        let wind = reference_problem(ControlMode::LiftCoefficient(0.8)).wind;
        let start = LineStart {
            length_m: 15_000.0,
            bottom_altitude_m: 20_000.0,
            bottom_tension_n: t0,
            ground_velocity_mps: Vec2::new(29.0, -2.0),
        };
        let sol = integrate(
            &line(0.0, 0.0, 200),
            &start,
            &wind,
            &GravityModel::default(),
            false,
        )
        .unwrap();
        assert!((sol.force_on_balloon_n + t0).norm() < 1e-12 * t0.norm());
        let expected = t0 * (15_000.0 / t0.norm());
        assert!((sol.top_m - Vec3::new(0.0, 0.0, 20_000.0) - expected).norm() < 1e-9 * 15_000.0);
        // The equilibrium: a line with a vanishing mass gives the straight tether's answer.
        let straight = solved(&reference_problem(ControlMode::LiftCoefficient(0.8)));
        let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
        p.cable = Some(line(1e-15, 0.0, 50));
        let nearly = solved(&p);
        assert!(nearly.state.cable.is_some(), "the cable model was used");
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(guidance(&nearly), guidance(&straight)) < 1e-9);
        assert!((nearly.state.sail_altitude_m - straight.state.sail_altitude_m).abs() < 1e-6);
    }

    #[test]
    fn a_heavy_line_without_drag_is_the_analytic_catenary() {
        let lambda = 0.002;
        let w = lambda * 9.80665;
        let length = 15_000.0;
        let t0 = Vec3::new(0.0, 120.0, 470.0);
        let wind = reference_problem(ControlMode::LiftCoefficient(0.8)).wind;
        let start = LineStart {
            length_m: length,
            bottom_altitude_m: 20_000.0,
            bottom_tension_n: t0,
            ground_velocity_mps: Vec2::zeros(),
        };
        let sol = integrate(
            &line(lambda, 0.0, 400),
            &start,
            &wind,
            &uniform_gravity(),
            true,
        )
        .unwrap();
        // Catenary with constant horizontal tension H and vertical V(s) = V0 + w·s.
        let h = t0.y;
        let v0 = t0.z;
        let x = |s: f64| h / w * (((v0 + w * s) / h).asinh() - (v0 / h).asinh());
        let z = |s: f64| {
            h / w * ((1.0 + ((v0 + w * s) / h).powi(2)).sqrt() - (1.0 + (v0 / h).powi(2)).sqrt())
        };
        for p in sol.points.iter().step_by(40) {
            let s = p.arc_m;
            assert!((p.position_m.y - x(s)).abs() < 1e-6, "x at s = {s}");
            assert!(
                (p.position_m.z - 20_000.0 - z(s)).abs() < 1e-6,
                "z at s = {s}"
            );
            assert!(
                (p.tension_n.y - h).abs() < 1e-9 * h
                    && (p.tension_n.z - (v0 + w * s)).abs() < 1e-9 * v0
            );
        }
        let top = -sol.force_on_balloon_n;
        assert!((top.z - (v0 + w * length)).abs() < 1e-9 * top.z);
    }

    #[test]
    fn the_end_tensions_differ_by_the_integrated_weight_and_drag() {
        let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
        p.cable = Some(line(0.0015, 0.0015, 200));
        let e = solved(&p);
        let c = e.state.cable.as_ref().unwrap();
        let bottom = -e.state.tension_at_sail_n; // T(0), up the line
        let top = -e.state.tension_on_balloon_n; // T(ℓ)
        let expected = bottom + Vec3::z() * c.weight_n - c.drag_n;
        assert!(
            (top - expected).norm() < 1e-9 * top.norm(),
            "{top:?} vs {expected:?}"
        );
        // The weight is λ·g integrated over the line: about λ·ℓ·g(h).
        assert!(
            (c.weight_n / (0.0015 * 15_000.0 * 9.73) - 1.0).abs() < 0.01,
            "{}",
            c.weight_n
        );
    }

    #[test]
    fn halving_the_step_changes_the_guidance_by_less_than_a_millionth() {
        let g = |steps| {
            let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
            p.cable = Some(line(0.0015, 0.0015, steps));
            guidance(&solved(&p))
        };
        let (coarse, fine) = (g(200), g(400));
        assert!(((coarse - fine) / fine).abs() < 1e-6, "{coarse} vs {fine}");
    }

    #[test]
    fn more_line_mass_lowers_the_sail_and_more_drag_lowers_the_guidance() {
        let solve_with = |lambda: f64, d: f64| {
            let mut p = reference_problem(ControlMode::LiftCoefficient(0.8));
            p.cable = Some(line(lambda, d, 200));
            solved(&p)
        };
        let light = solve_with(0.0005, 0.0);
        let heavy = solve_with(0.002, 0.0);
        assert!(heavy.state.sail_altitude_m < light.state.sail_altitude_m - 10.0);
        let thin = solve_with(0.0, 0.0008);
        let thick = solve_with(0.0, 0.0016);
        assert!(guidance(&thick) < guidance(&thin) - 1.0);
        let straight = solved(&reference_problem(ControlMode::LiftCoefficient(0.8)));
        assert!(guidance(&thin) < guidance(&straight));
    }
}

// ---------------------------------------------------------------------------
// 8. The derivative model in AVL's conventions, from AVL's ST listing
// ---------------------------------------------------------------------------

/// AVL's ST listing of `sail_reference.avl` at α = 4°, β = δe = 0, written
/// by AVL 3.52 (optvl; tests/data/avl/README.md), and the same run's numbers
/// in `reference.json`.
const SAIL_ST: &str = include_str!("data/avl/sail_reference_alpha4.st");
const AVL_REFERENCE: &str = include_str!("data/avl/reference.json");
const SAIL_AVL: &str = include_str!("data/avl/sail_reference.avl");

/// The reference design's centre of mass and tether point on `sail_reference.avl`.
const SAIL_CM: Vec3 = Vec3::new(0.462, 4.8, 0.0);

fn avl_run(path: &str) -> f64 {
    let v: serde_json::Value = serde_json::from_str(AVL_REFERENCE).unwrap();
    v.pointer(&format!("/sail_reference/runs/1{path}"))
        .and_then(serde_json::Value::as_f64)
        .unwrap_or_else(|| panic!("reference.json: no {path}"))
}

/// The sail of `sail_reference.avl` on its own lattice (which reproduces
/// AVL's numbers to 1e-8, tests/vlm.rs), as the equilibrium sees it.
fn avl_sail_lattice() -> LatticeAero {
    let file = parse_avl(SAIL_AVL).unwrap();
    let lattice = Lattice::new(&file.geometry, &GeometryLimits::default()).unwrap();
    LatticeAero {
        system: std::sync::Arc::new(VlmSystem::new(lattice, 0.0).unwrap()),
        elevator: Some(0),
        fixed_controls_rad: vec![0.0],
        center_of_mass_m: SAIL_CM,
    }
}

fn avl_sail_model() -> DerivativeModel {
    parse_avl_st(SAIL_ST)
        .unwrap()
        .derivative_model(Some("elevator"), SAIL_CM)
        .unwrap()
}

#[test]
fn avls_st_listing_parses_into_avls_numbers() {
    let st = parse_avl_st(SAIL_ST).unwrap();
    assert_eq!(st.controls.len(), 1);
    assert_eq!(st.controls[0].name, "elevator");
    assert_eq!(st.controls[0].deflection_deg, Some(0.0));
    // The listing and reference.json are the same AVL run (α = 4°, δe = 0).
    for (name, path) in [
        ("Alpha", "/alpha_deg"),
        ("CLtot", "/forces/CL"),
        ("CYtot", "/forces/CY"),
        ("Cl'tot", "/forces/Cl_stab"),
        ("Cmtot", "/forces/Cm"),
        ("Cn'tot", "/forces/Cn_stab"),
        ("CDff", "/forces/CDi_trefftz"),
        ("e", "/forces/e"),
        ("CLa", "/stability_derivatives/CL_alpha"),
        ("CYb", "/stability_derivatives/CY_beta"),
        ("Cla", "/stability_derivatives/Cl_alpha"),
        ("Cnb", "/stability_derivatives/Cn_beta"),
        ("Cmq", "/stability_derivatives/Cm_q"),
        ("Cnr", "/stability_derivatives/Cn_r"),
        ("Xnp", "/stability_derivatives/x_np"),
        ("CLd1", "/control_derivatives_per_deg/CL_delevator"),
        ("Cld1", "/control_derivatives_per_deg/Cl_stab_delevator"),
        ("Cmd1", "/control_derivatives_per_deg/Cm_delevator"),
        ("Cnd1", "/control_derivatives_per_deg/Cn_stab_delevator"),
    ] {
        let (ours, avl) = (st.value(name).unwrap(), avl_run(path));
        assert!(
            (ours - avl).abs() <= 1e-15 * avl.abs().max(1.0),
            "{name}: {ours} vs {avl}"
        );
    }

    // The model reproduces AVL's totals at AVL's run: forces in stability
    // axes, moments about Xref moved to the CM.
    let m = avl_sail_model();
    let a = 4f64.to_radians();
    let l = m.loads(a, 0.0, 0.0);
    assert!((l.cl - avl_run("/forces/CL")).abs() < 1e-12);
    assert!((l.cd - avl_run("/forces/CDi_trefftz")).abs() < 1e-12);
    assert!((l.cy - avl_run("/forces/CY")).abs() < 1e-12);
    let (area, chord, span) = (10.4, 1.3, 8.0);
    let (sa, ca) = a.sin_cos();
    // AVL's body-axis totals (x forward, z down) in geometry axes (x aft, z up).
    let force = Vec3::new(
        -avl_run("/forces/CX"),
        avl_run("/forces/CY"),
        -avl_run("/forces/CZ"),
    ) * area;
    let moment_ref = Vec3::new(
        -avl_run("/forces/Cl") * span,
        avl_run("/forces/Cm") * chord,
        -avl_run("/forces/Cn") * span,
    ) * area;
    // AVL's CX holds its near-field drag, the model's drag the Trefftz one:
    // compare the force without its component along the flow.
    let flow = Vec3::new(ca, 0.0, sa);
    let across = |f: Vec3| f - flow * f.dot(&flow);
    assert!(
        (across(l.force_per_q_m2) - across(force)).norm() < 1e-10,
        "{:?} vs {force:?}",
        l.force_per_q_m2
    );
    let moment_cm = moment_ref + (Vec3::new(0.4, 0.0, 0.0) - SAIL_CM).cross(&l.force_per_q_m2);
    assert!(
        (l.moment_cm_per_q_m3 - moment_cm).norm() < 1e-9 * moment_cm.norm(),
        "{:?} vs {moment_cm:?}",
        l.moment_cm_per_q_m3
    );
}

#[test]
fn a_bad_st_listing_is_a_typed_error_with_its_line() {
    let cut: String = SAIL_ST.lines().take(20).collect::<Vec<_>>().join("\n");
    assert!(matches!(
        parse_avl_st(&cut),
        Err(AvlStError::Missing { .. })
    ));
    let garbled = SAIL_ST.replacen("4.711579613289976E+00", "4.71x", 1);
    let e = parse_avl_st(&garbled).unwrap_err();
    let line = SAIL_ST
        .lines()
        .position(|l| l.contains("CLa, CLb"))
        .unwrap()
        + 1;
    assert_eq!(
        e,
        AvlStError::Malformed {
            line,
            reason: "\"4.71x\" is not a finite number".into()
        }
    );
    assert!(e.to_string().starts_with(&format!("line {line}:")));
    let short = SAIL_ST.replacen("| z' force CL  : CLa, CLb", "| z' force CL  : CLa", 1);
    assert!(
        matches!(parse_avl_st(&short), Err(AvlStError::Malformed { line: l, .. }) if l == line)
    );
    let geometric = SAIL_ST.replacen(
        "Standard axis orientation,  X fwd, Z down",
        "Geometric axis orientation,  X aft, Z up",
        1,
    );
    assert!(matches!(
        parse_avl_st(&geometric),
        Err(AvlStError::Unsupported { .. })
    ));
    let st = parse_avl_st(SAIL_ST).unwrap();
    assert!(matches!(
        st.derivative_model(Some("rudder"), SAIL_CM),
        Err(AvlStError::UnknownControl { .. })
    ));
    let no_sref = SAIL_ST.replacen("1.040000000000000E+01", "0.0", 1);
    let st = parse_avl_st(&no_sref).unwrap();
    assert!(matches!(
        st.derivative_model(None, SAIL_CM),
        Err(AvlStError::NotPositive { line: 8, .. })
    ));
}

#[test]
fn the_classic_st_layout_reads_the_same_numbers() {
    // AVL's human-readable DERMATS layout (aoutput.f FORMATs 7010–8402:
    // `name = value`, controls numbered `d1`), here with the listing's
    // numbers rounded as AVL prints them (F11.6).
    let text = "
 ---------------------------------------------------------------
 Vortex Lattice Output -- Total Forces
 Configuration: sail_reference
     # Surfaces =   2
 Sref =  10.400       Cref =  1.3000       Bref =  8.0000
 Xref = 0.40000       Yref =  0.0000       Zref =  0.0000
 Standard axis orientation,  X fwd, Z down
 Run case:  -unnamed-
  Alpha =   4.00000     pb/2V =  -0.00000     p'b/2V =  -0.00000
  Beta  =   0.00000     qc/2V =   0.00000
  Mach  =     0.000     rb/2V =  -0.00000     r'b/2V =  -0.00000
  CXtot =   0.02300     Cltot =  -0.30412     Cl'tot =  -0.30421
  CYtot =   0.00086     Cmtot =  -0.14142
  CZtot =  -0.62757     Cntot =  -0.01182     Cn'tot =   0.00942
  CLtot =   0.62765
  CDtot =   0.02084
  CDvis =   0.00000     CDind = 0.0208358
  Trefftz Plane: CLff =   0.62911   CDff = 0.0208823    CYff =   0.00000     e =    0.9803
   elevator        =   0.00000
 ---------------------------------------------------------------

 Stability-axis derivatives...

                             alpha                beta
                  ----------------    ----------------
 z' force CL |    CLa =   4.711580    CLb =  -0.022419
 y  force CY |    CYa =   0.010446    CYb =  -0.000060
 x' mom.  Cl'|    Cla =  -2.299203    Clb =   0.010746
 y  mom.  Cm |    Cma =  -1.450111    Cmb =   0.004540
 z' mom.  Cn'|    Cna =   0.140991    Cnb =  -0.000698

                     roll rate  p'      pitch rate  q'        yaw rate  r'
                  ----------------    ----------------    ----------------
 z' force CL |    CLp =   4.624836    CLq =   9.614142    CLr =  -1.213699
 y  force CY |    CYp =   0.010391    CYq =   0.007814    CYr =  -0.001679
 x' mom.  Cl'|    Clp =  -2.697427    Clq =  -4.624014    Clr =   0.738155
 y  mom.  Cm |    Cmp =  -1.462357    Cmq = -15.137824    Cmr =   0.258269
 z' mom.  Cn'|    Cnp =  -0.197199    Cnq =   0.136516    Cnr =  -0.024400

                  elevator     d1
                  ----------------
 z' force CL |   CLd1 =   0.010374
 y  force CY |   CYd1 =   0.000001
 x' mom.  Cl'|   Cld1 =  -0.005174
 y  mom.  Cm |   Cmd1 =  -0.029876
 z' mom.  Cn'|   Cnd1 =   0.000288
 Trefftz drag| CDffd1 =   0.000571
 span eff.   |    ed1 =   0.005634

 Neutral point  Xnp =   0.800109

 Clb Cnr / Clr Cnb  =   0.508790    (  > 1 if spirally stable )
";
    let classic = parse_avl_st(text).unwrap();
    let exact = parse_avl_st(SAIL_ST).unwrap();
    assert_eq!(classic.controls.len(), 1);
    assert_eq!(classic.controls[0].name, "elevator");
    assert_eq!(classic.controls[0].deflection_deg, Some(0.0));
    for name in [
        "Sref", "Xref", "Alpha", "CLtot", "Cl'tot", "Cn'tot", "CDff", "e", "CLa", "Cnb", "Cmq",
        "CLd1", "Cnd1", "Xnp",
    ] {
        let (c, e) = (classic.value(name).unwrap(), exact.value(name).unwrap());
        assert!(
            (c - e).abs() <= 5e-5 * e.abs().max(1.0),
            "{name}: {c} vs {e}"
        );
    }
    // Cnb is the derivative, not the spiral ratio that repeats its name.
    assert!((classic.value("Cnb").unwrap() + 0.000698).abs() < 1e-12);
    let (m, n) = (
        classic.derivative_model(None, SAIL_CM).unwrap(),
        exact.derivative_model(None, SAIL_CM).unwrap(),
    );
    assert!((m.cl_alpha - n.cl_alpha).abs() < 1e-6 && (m.roll_de - n.roll_de).abs() < 1e-4);
}

/// Largest difference of the model's loads from the lattice's at (α, β, δe),
/// relative to the size of each (force in m², moment in m³ about the CM).
fn load_error(m: &DerivativeModel, lattice: &SailAero, a: f64, b: f64, de: f64) -> (f64, f64) {
    let ours = m.loads(a, b, de);
    let want = lattice.loads(a, b, de).unwrap();
    (
        (ours.force_per_q_m2 - want.force_per_q_m2).norm() / want.force_per_q_m2.norm(),
        (ours.moment_cm_per_q_m3 - want.moment_cm_per_q_m3).norm() / want.moment_cm_per_q_m3.norm(),
    )
}

#[test]
fn avls_derivatives_in_stability_axes_give_the_lattices_loads_and_in_body_axes_do_not() {
    let lattice = SailAero::Lattice(Box::new(avl_sail_lattice()));
    let stab = avl_sail_model();
    let body = DerivativeModel {
        axes: DerivativeAxes::Body,
        ..stab
    };
    let d = 1f64.to_radians();
    let a0 = 4f64.to_radians();
    // At AVL's run the stability-axes model is the lattice: the force to
    // AVL's 1e-8; the moment about the CM to (CDff − CDi)·S·|r_ref − r_cm|,
    // because the lattice moves its moments with its near-field force and
    // the model with its own (Trefftz drag). Around the run the difference
    // grows as the square of the step (the model is linear, the lattice not).
    let (f, m) = load_error(&stab, &lattice, a0, 0.0, 0.0);
    let (fb, mb) = load_error(&body, &lattice, a0, 0.0, 0.0);
    println!(
        "at the run: stability axes force {f:.1e} moment {m:.1e}; body axes force {fb:.1e} moment {mb:.1e}"
    );
    assert!(f < 1e-7 && m < 1e-3);
    assert!(
        mb > 10.0 * m,
        "read as body axes, the roll and yaw moments are turned by α"
    );
    for (da, db, dde) in [
        (1.0, 0.0, 0.0),
        (-1.0, 0.0, 0.0),
        (0.0, 1.0, 0.0),
        (0.0, -1.0, 0.0),
        (0.0, 0.0, 2.0),
        (1.0, 1.0, -2.0),
    ] {
        let at = |m: &DerivativeModel, h: f64| {
            load_error(m, &lattice, a0 + h * da * d, h * db * d, h * dde * d)
        };
        let ((f1, m1), (f2, m2)) = (at(&stab, 1.0), at(&stab, 0.5));
        let (_, mb1) = at(&body, 1.0);
        println!(
            "step ({da}, {db}, {dde})°: force {f1:.2e} → {f2:.2e}, moment {m1:.2e} → {m2:.2e} at half the step; body axes moment {mb1:.2e}"
        );
        assert!(f1 < 2e-3 && m1 < 5e-3);
        // The model's drag is cd0 + k·CL² + cd_de2·δe² (physics.md §9): it
        // has no term linear in δe, where AVL has CDffd ≠ 2k·CL·CLd (the
        // tail's own induced drag); in δe the force differs to first order.
        if dde == 0.0 {
            assert!(f2 < 0.3 * f1 + 1e-7, "the force error is not second order");
        }
        assert!(mb1 > 3.0 * m1);
    }
}

/// The reference design's body, balloon and wind with `aero` and α = 4°,
/// the attitude AVL's listing is for.
fn avl_sail_problem(aero: SailAero) -> Problem {
    let mut p = reference_problem(ControlMode::Alpha(4f64.to_radians()));
    p.sail.center_of_mass_m = SAIL_CM;
    p.aero = aero;
    p
}

#[test]
fn avls_derivatives_in_stability_axes_give_the_lattices_equilibrium_and_its_centre_of_lift() {
    // Independent equilibria: the same sail, tether, balloon and wind, once
    // with the lattice, once with AVL's stability derivatives of that sail
    // (its ST listing) in the model's stability axes, and once with those
    // numbers read as body axes (the model's only convention before).
    let lattice = avl_sail_problem(SailAero::Lattice(Box::new(avl_sail_lattice())));
    let stab = avl_sail_problem(SailAero::Derivatives(avl_sail_model()));
    let body = avl_sail_problem(SailAero::Derivatives(DerivativeModel {
        axes: DerivativeAxes::Body,
        ..avl_sail_model()
    }));
    let (e_l, st_l) = stability_of(&lattice);
    let (e_s, st_s) = stability_of(&stab);
    let (e_b, _) = stability_of(&body);
    let theta = |e: &Equilibrium| e.state.theta_rad[0];
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    println!(
        "θx: lattice {:.5}°, stability axes {:.5}° ({:.2e}), body axes {:.5}° ({:.2e}); β {:.3}° ",
        theta(&e_l).to_degrees(),
        theta(&e_s).to_degrees(),
        rel(theta(&e_s), theta(&e_l)),
        theta(&e_b).to_degrees(),
        rel(theta(&e_b), theta(&e_l)),
        e_l.state.beta_rad.to_degrees()
    );
    // What is left is the linearisation: the trim has δe ≈ −4.7° and β ≈ 0.5°
    // where the listing is for δe = β = 0.
    assert!(rel(theta(&e_s), theta(&e_l)) < 1e-3);
    assert!(rel(theta(&e_b), theta(&e_l)) > 5.0 * rel(theta(&e_s), theta(&e_l)));
    for (what, a, b) in [
        ("guidance", guidance_n(&e_s.state), guidance_n(&e_l.state)),
        (
            "tension",
            e_s.state.tension_on_balloon_n.norm(),
            e_l.state.tension_on_balloon_n.norm(),
        ),
        ("elevator", e_s.state.elevator_rad, e_l.state.elevator_rad),
    ] {
        println!("{what}: model {a:.6} lattice {b:.6}");
        assert!(rel(a, b) < 2e-3, "{what}: {a} vs {b}");
    }

    // The centre of lift: the model's own roll and yaw moments put it where
    // the lattice's strip loads do, not at half the reference span.
    println!(
        "lift arm: lattice {:.4} m, model {:.4} m, half span {:.1} m; start {:.4} m",
        st_l.lift_arm_m,
        st_s.lift_arm_m,
        0.5 * 8.0,
        stab.planform_lift_arm_m()
    );
    assert!(rel(st_s.lift_arm_m, st_l.lift_arm_m) < 2e-3);
    assert!(rel(0.5 * 8.0, st_l.lift_arm_m) > 10.0 * rel(st_s.lift_arm_m, st_l.lift_arm_m));
    assert!(rel(stab.planform_lift_arm_m(), st_l.lift_arm_m) < 0.02);
}
