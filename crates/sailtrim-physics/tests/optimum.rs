//! The best control setting for cross-wind drift
//! ([`maximize_cross_wind_drift`]), and the warm start it relies on.
//!
//! References are independent fine sweeps of the control, solved here point
//! by point (warm-started from the previous point) and judged feasible from
//! the state's own numbers against the sail's limits — not the search's
//! output, and not its feasibility flags.

use std::time::Instant;

use sailtrim_physics::Vec3;
use sailtrim_physics::atmosphere::G0_MPS2;
use sailtrim_physics::equilibrium::optimum::{
    Binding, ControlVariable, Optimum, maximize_cross_wind_drift,
};
use sailtrim_physics::equilibrium::{
    ControlMode, Equilibrium, EquilibriumError, Input, Problem, SolverOptions, State,
};

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

use crate::common::{reference_problem, shear_wind};

/// The reference design with `mass_kg` and every limit lifted far beyond
/// what the 30° α range reaches (CL_max 3, section 4, elevator ±40°).
fn unlimited(mass_kg: f64) -> Problem {
    let mut p = reference_problem(ControlMode::Alpha(0.0));
    p.sail.mass_kg = mass_kg;
    p.sail.cl_max = 3.0;
    p.sail.section_cl_max = 4.0;
    p.sail.elevator_limit_rad = 40f64.to_radians();
    p
}

fn options() -> SolverOptions {
    SolverOptions::default()
}

const VARIABLES: [ControlVariable; 3] = [
    ControlVariable::LiftCoefficient,
    ControlVariable::Alpha,
    ControlVariable::Elevator,
];

fn mode(variable: ControlVariable, value: f64) -> ControlMode {
    match variable {
        ControlVariable::LiftCoefficient => ControlMode::LiftCoefficient(value),
        ControlVariable::Alpha => ControlMode::Alpha(value),
        ControlVariable::Elevator => ControlMode::Elevator(value),
    }
}

/// The variable's range, written out from the task statement.
fn range(p: &Problem, variable: ControlVariable) -> (f64, f64) {
    match variable {
        ControlVariable::LiftCoefficient => (-p.sail.cl_max, p.sail.cl_max),
        ControlVariable::Alpha => (-30f64.to_radians(), 30f64.to_radians()),
        ControlVariable::Elevator => (-p.sail.elevator_limit_rad, p.sail.elevator_limit_rad),
    }
}

/// The variable's value read off a state.
fn value_of(variable: ControlVariable, s: &State) -> f64 {
    match variable {
        ControlVariable::LiftCoefficient => s.loads.cl,
        ControlVariable::Alpha => s.alpha_rad,
        ControlVariable::Elevator => s.elevator_rad,
    }
}

fn setting(variable: ControlVariable, control: ControlMode) -> f64 {
    match (variable, control) {
        (ControlVariable::LiftCoefficient, ControlMode::LiftCoefficient(v))
        | (ControlVariable::Alpha, ControlMode::Alpha(v))
        | (ControlVariable::Elevator, ControlMode::Elevator(v)) => v,
        (v, c) => panic!("{c:?} is not in the mode of {v:?}"),
    }
}

/// Guidance: the tether force on the balloon across the wind (to the right
/// looking downwind), N.
fn guidance_n(s: &State) -> f64 {
    let w = s.wind_balloon_mps;
    let n = w[0].hypot(w[1]);
    let x = Vec3::new(w[0] / n, w[1] / n, 0.0);
    s.tension_on_balloon_n.dot(&x.cross(&Vec3::z()))
}

/// The limits a converged state violates, judged from its numbers (in the
/// order CL_max, section, elevator, tether).
fn violations(p: &Problem, s: &State) -> Vec<Binding> {
    let mut v = Vec::new();
    if s.loads.cl.abs() > p.sail.cl_max {
        v.push(Binding::CLMax);
    }
    if s.loads.max_section_cl > p.sail.section_cl_max {
        v.push(Binding::SectionClMax);
    }
    if s.elevator_rad.abs() > p.sail.elevator_limit_rad {
        v.push(Binding::ElevatorLimit);
    }
    if s.tension_on_balloon_n.z >= 0.0 {
        v.push(Binding::TautTether);
    }
    v
}

/// One point of a reference sweep.
struct SweepPoint {
    x: f64,
    /// The drift when feasible.
    drift: Option<f64>,
    /// What it violates (empty when feasible; empty and `drift` None when
    /// the solver failed for a reason that names no limit).
    violated: Vec<Binding>,
}

/// `n + 1` evenly spaced settings over the variable's range, each solved
/// from the previous converged state.
fn sweep(p: &Problem, variable: ControlVariable, n: usize) -> Vec<SweepPoint> {
    let (lo, hi) = range(p, variable);
    let mut previous: Option<State> = None;
    (0..=n)
        .map(|k| {
            let x = if k == n {
                hi
            } else {
                lo + (hi - lo) * k as f64 / n as f64
            };
            let mut q = p.clone();
            q.control = mode(variable, x);
            let r = match &previous {
                Some(s) => q.solve_from(&options(), s),
                None => q.solve(&options()),
            };
            match r {
                Ok(eq) => {
                    let violated = violations(p, &eq.state);
                    let drift = violated.is_empty().then(|| eq.state.cross_wind_drift_mps());
                    previous = Some(eq.state);
                    SweepPoint { x, drift, violated }
                }
                Err(EquilibriumError::SlackTether { .. }) => SweepPoint {
                    x,
                    drift: None,
                    violated: vec![Binding::TautTether],
                },
                Err(_) => SweepPoint {
                    x,
                    drift: None,
                    violated: Vec::new(),
                },
            }
        })
        .collect()
}

/// The sweep's best feasible point (index, drift) and the bindings it allows
/// for the optimum: the limits violated by an infeasible neighbour, else the
/// range end's limit at an end, else none (an interior maximum).
fn sweep_best(sweep: &[SweepPoint], variable: ControlVariable) -> (usize, f64, Vec<Binding>) {
    let (k, best) = sweep
        .iter()
        .enumerate()
        .filter_map(|(k, s)| s.drift.map(|d| (k, d)))
        .fold((usize::MAX, f64::NEG_INFINITY), |b, c| {
            if c.1 > b.1 { c } else { b }
        });
    assert!(k != usize::MAX, "no feasible point in the sweep");
    let mut expected = Vec::new();
    for j in [k.wrapping_sub(1), k + 1] {
        if let Some(s) = sweep.get(j)
            && s.drift.is_none()
        {
            expected.extend(s.violated.iter().copied());
        }
    }
    if expected.is_empty() {
        expected.push(if k == 0 || k + 1 == sweep.len() {
            match variable {
                ControlVariable::LiftCoefficient => Binding::CLMax,
                ControlVariable::Alpha => Binding::ControlRange,
                ControlVariable::Elevator => Binding::ElevatorLimit,
            }
        } else {
            Binding::None
        });
    }
    (k, best, expected)
}

fn optimum(p: &Problem, variable: ControlVariable) -> Optimum {
    let t = Instant::now();
    match maximize_cross_wind_drift(p, variable, &options()) {
        Ok(o) => {
            let s = &o.equilibrium.state;
            println!(
                "{variable:?}: {} at {:?}: CL {:.7}, max section cl {:.7}, α {:.5}°, δe {:.5}°, drift {:.7} m/s, guidance {:.4} N; {} solves in {:.1?}",
                o.binding.as_str(),
                o.control,
                s.loads.cl,
                s.loads.max_section_cl,
                s.alpha_rad.to_degrees(),
                s.elevator_rad.to_degrees(),
                s.cross_wind_drift_mps(),
                guidance_n(s),
                o.solves,
                t.elapsed()
            );
            o
        }
        Err(e) => panic!("{variable:?}: no optimum: {e}"),
    }
}

/// Checks an optimum against a fine sweep of `n` steps and returns it.
fn check_against_sweep(p: &Problem, variable: ControlVariable, n: usize) -> Optimum {
    let t = Instant::now();
    let sw = sweep(p, variable, n);
    let (k, best, expected) = sweep_best(&sw, variable);
    let step = sw[1].x - sw[0].x;
    println!(
        "{variable:?} sweep of {} points in {:.1?}: best feasible {:.7} m/s at {:.6}, allowed bindings {expected:?}",
        n + 1,
        t.elapsed(),
        best,
        sw[k].x
    );
    let o = optimum(p, variable);
    let s = &o.equilibrium.state;
    let drift = s.cross_wind_drift_mps();
    let x = setting(variable, o.control);
    assert!(
        violations(p, s).is_empty(),
        "{variable:?}: the optimum violates {:?}",
        violations(p, s)
    );
    assert!(
        (value_of(variable, s) - x).abs() < 1e-8,
        "{variable:?}: the state's control {} is not the setting {x}",
        value_of(variable, s)
    );
    assert!(
        drift >= best - 1e-6 * best.abs(),
        "{variable:?}: optimum drift {drift} below the sweep's {best}"
    );
    assert!(
        (x - sw[k].x).abs() <= step * (1.0 + 1e-9),
        "{variable:?}: optimum at {x}, sweep's best at {} (step {step})",
        sw[k].x
    );
    assert!(
        expected.contains(&o.binding),
        "{variable:?}: binding {:?}, the sweep allows {expected:?}",
        o.binding
    );
    assert!(o.solves > 0 && o.solves < 200, "{} solves", o.solves);
    o
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs())
}

fn drift(o: &Optimum) -> f64 {
    o.equilibrium.state.cross_wind_drift_mps()
}

fn solved(p: &Problem, control: ControlMode) -> Equilibrium {
    let mut q = p.clone();
    q.control = control;
    match q.solve(&options()) {
        Ok(e) => e,
        Err(e) => panic!("{control:?}: {e}"),
    }
}

// ---------------------------------------------------------------------------
// 1–2. Against fine sweeps, on the reference design
// ---------------------------------------------------------------------------

#[test]
fn by_lift_coefficient_the_optimum_beats_a_400_point_sweep_and_stops_at_section_stall() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.5));
    let o = check_against_sweep(&p, ControlVariable::LiftCoefficient, 400);
    // The reference design's strips stall (section cl 1.2) before the sail's
    // CL reaches 1.0: the search sits on that boundary.
    let s = &o.equilibrium.state;
    assert_eq!(o.binding, Binding::SectionClMax);
    assert!(
        (s.loads.max_section_cl - 1.2).abs() < 1e-6,
        "{}",
        s.loads.max_section_cl
    );
    assert!(s.loads.cl < 1.0);
    assert!(guidance_n(s) > 0.0 && drift(&o) > 0.0);
}

#[test]
fn by_alpha_the_optimum_beats_a_240_point_sweep() {
    let p = reference_problem(ControlMode::Alpha(0.0));
    let o = check_against_sweep(&p, ControlVariable::Alpha, 240);
    assert_eq!(o.binding, Binding::SectionClMax);
}

#[test]
fn by_elevator_the_optimum_beats_a_160_point_sweep() {
    let p = reference_problem(ControlMode::Elevator(0.0));
    let o = check_against_sweep(&p, ControlVariable::Elevator, 160);
    assert_eq!(o.binding, Binding::SectionClMax);
    // Trailing edge up (negative) raises the lift of this design.
    assert!(setting(ControlVariable::Elevator, o.control) < 0.0);
}

// ---------------------------------------------------------------------------
// 3. A tightened limit becomes the binding one
// ---------------------------------------------------------------------------

#[test]
fn a_cl_max_of_half_binds_in_every_variable_at_cl_half() {
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.0));
    p.sail.cl_max = 0.5;
    // At CL = 0.5 the strips are well below the section cl_max and the
    // elevator inside its travel: CL_max is the first limit met.
    let at_limit = solved(&p, ControlMode::LiftCoefficient(0.5));
    assert!(at_limit.state.loads.max_section_cl < p.sail.section_cl_max);
    assert!(at_limit.state.elevator_rad.abs() < p.sail.elevator_limit_rad);
    let reference = at_limit.state.cross_wind_drift_mps();
    for variable in VARIABLES {
        let o = optimum(&p, variable);
        let s = &o.equilibrium.state;
        assert_eq!(o.binding, Binding::CLMax, "{variable:?}");
        assert!(
            (s.loads.cl - 0.5).abs() < 1e-6,
            "{variable:?}: CL {}",
            s.loads.cl
        );
        assert!(
            close(drift(&o), reference, 1e-6),
            "{variable:?}: drift {} vs {reference} at CL 0.5",
            drift(&o)
        );
    }
}

#[test]
fn a_section_cl_max_of_0_8_binds_in_every_variable() {
    let mut p = reference_problem(ControlMode::LiftCoefficient(0.0));
    p.sail.section_cl_max = 0.8;
    for variable in VARIABLES {
        let o = optimum(&p, variable);
        let s = &o.equilibrium.state;
        assert_eq!(o.binding, Binding::SectionClMax, "{variable:?}");
        assert!(
            (s.loads.max_section_cl - 0.8).abs() < 1e-6,
            "{variable:?}: {}",
            s.loads.max_section_cl
        );
        assert!(s.loads.cl < p.sail.cl_max);
    }
}

#[test]
fn a_three_degree_elevator_limit_binds_in_every_variable_at_full_up_elevator() {
    let mut p = reference_problem(ControlMode::Elevator(0.0));
    let limit = 3f64.to_radians();
    p.sail.elevator_limit_rad = limit;
    // Full up elevator gives a CL well inside both lift limits.
    let at_limit = solved(&p, ControlMode::Elevator(-limit));
    assert!(violations(&p, &at_limit.state).is_empty());
    let reference = at_limit.state.cross_wind_drift_mps();
    for variable in VARIABLES {
        let o = optimum(&p, variable);
        let s = &o.equilibrium.state;
        assert_eq!(o.binding, Binding::ElevatorLimit, "{variable:?}");
        assert!(
            (s.elevator_rad + limit).abs() < 1e-6,
            "{variable:?}: δe {}°",
            s.elevator_rad.to_degrees()
        );
        assert!(close(drift(&o), reference, 1e-6), "{variable:?}");
    }
    // With the elevator as the variable the limit is the end of the range: exact.
    let o = optimum(&p, ControlVariable::Elevator);
    assert_eq!(o.control, ControlMode::Elevator(-limit));
}

// ---------------------------------------------------------------------------
// Interior maximum and the end of the α range
// ---------------------------------------------------------------------------

#[test]
fn a_light_sail_without_limits_has_an_interior_maximum_of_drift() {
    // A 5 kg sail rolls far over and climbs out of the shear as its lift
    // grows, losing airspeed: past CL ≈ 1.25 more lift buys less drift.
    let p = unlimited(5.0);
    for (variable, n) in [
        (ControlVariable::LiftCoefficient, 600),
        (ControlVariable::Alpha, 240),
    ] {
        let o = check_against_sweep(&p, variable, n);
        assert_eq!(o.binding, Binding::None, "{variable:?}");
        // A maximum: lower on both sides, by the cold solver.
        let x = setting(variable, o.control);
        let h = 0.01 * (range(&p, variable).1 - range(&p, variable).0);
        for side in [x - h, x + h] {
            let e = solved(&p, mode(variable, side));
            assert!(
                e.state.cross_wind_drift_mps() < drift(&o),
                "{variable:?}: drift at {side} is {} ≥ {}",
                e.state.cross_wind_drift_mps(),
                drift(&o)
            );
        }
    }
}

#[test]
fn with_the_lift_limits_lifted_the_heavy_sail_is_stopped_by_the_thirty_degree_alpha_range() {
    let p = unlimited(50.0);
    let o = check_against_sweep(&p, ControlVariable::Alpha, 120);
    assert_eq!(o.binding, Binding::ControlRange);
    assert_eq!(o.control, ControlMode::Alpha(30f64.to_radians()));
}

// ---------------------------------------------------------------------------
// 4. The three variables agree
// ---------------------------------------------------------------------------

#[test]
fn the_three_variables_find_the_same_optimum() {
    for (name, p, binding) in [
        (
            "reference",
            reference_problem(ControlMode::Alpha(0.0)),
            Binding::SectionClMax,
        ),
        ("5 kg, no limits", unlimited(5.0), Binding::None),
    ] {
        let found: Vec<Optimum> = VARIABLES.iter().map(|v| optimum(&p, *v)).collect();
        for (v, o) in VARIABLES.iter().zip(&found) {
            assert_eq!(o.binding, binding, "{name}, {v:?}");
        }
        let d0 = drift(&found[0]);
        let s0 = &found[0].equilibrium.state;
        for (v, o) in VARIABLES.iter().zip(&found).skip(1) {
            let s = &o.equilibrium.state;
            assert!(
                close(drift(o), d0, 1e-5),
                "{name}, {v:?}: drift {} vs {d0}",
                drift(o)
            );
            // At a boundary the setting is sharp; at an interior maximum the
            // drift is flat and the setting only good to ~√(its tolerance).
            let tol = if binding == Binding::None { 1e-4 } else { 1e-5 };
            assert!(
                close(s.loads.cl, s0.loads.cl, tol),
                "{name}, {v:?}: CL {} vs {}",
                s.loads.cl,
                s0.loads.cl
            );
            assert!(close(guidance_n(s), guidance_n(s0), 1e-5), "{name}, {v:?}");
        }
    }
}

// ---------------------------------------------------------------------------
// Determinism and errors
// ---------------------------------------------------------------------------

#[test]
fn the_search_is_deterministic() {
    let p = reference_problem(ControlMode::Alpha(0.0));
    let a = optimum(&p, ControlVariable::Alpha);
    let b = optimum(&p, ControlVariable::Alpha);
    assert_eq!(a.control, b.control);
    assert_eq!(a.binding, b.binding);
    assert_eq!(a.solves, b.solves);
    assert_eq!(drift(&a).to_bits(), drift(&b).to_bits());
}

#[test]
fn the_problems_own_control_is_ignored() {
    let a = optimum(
        &reference_problem(ControlMode::Alpha(0.0)),
        ControlVariable::LiftCoefficient,
    );
    let b = optimum(
        &reference_problem(ControlMode::Elevator(0.1)),
        ControlVariable::LiftCoefficient,
    );
    assert_eq!(a.control, b.control);
}

#[test]
fn a_deadline_already_past_is_returned_as_an_error_at_once() {
    let p = reference_problem(ControlMode::Alpha(0.0));
    let opts = SolverOptions {
        budget: sailtrim_physics::Budget::until(Instant::now()),
        ..options()
    };
    for variable in VARIABLES {
        let e = maximize_cross_wind_drift(&p, variable, &opts).unwrap_err();
        assert!(matches!(e, EquilibriumError::Stopped { .. }), "{e:?}");
    }
}

#[test]
fn when_no_setting_converges_the_solvers_error_is_returned() {
    let mut p = reference_problem(ControlMode::Alpha(0.0));
    p.wind = shear_wind([1.0, 0.0], 20.0, 20.0);
    let e = maximize_cross_wind_drift(&p, ControlVariable::Alpha, &options()).unwrap_err();
    assert!(matches!(e, EquilibriumError::NoRelativeWind), "{e:?}");
}

#[test]
fn an_invalid_problem_is_refused() {
    let mut p = reference_problem(ControlMode::Alpha(0.0));
    p.sail.mass_kg = 0.0;
    let e = maximize_cross_wind_drift(&p, ControlVariable::Elevator, &options()).unwrap_err();
    assert!(
        matches!(
            &e,
            EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == Input::SailMass)
        ),
        "{e:?}"
    );
    let mut p = reference_problem(ControlMode::Alpha(0.0));
    p.sail.cl_max = f64::NAN;
    let e =
        maximize_cross_wind_drift(&p, ControlVariable::LiftCoefficient, &options()).unwrap_err();
    assert!(
        matches!(
            &e,
            EquilibriumError::Invalid(i) if i.issues.iter().any(|i| i.input == Input::SailClMax)
        ),
        "{e:?}"
    );
}

#[test]
fn binding_names_are_snake_case() {
    let names: Vec<&str> = [
        Binding::None,
        Binding::CLMax,
        Binding::SectionClMax,
        Binding::ElevatorLimit,
        Binding::TautTether,
        Binding::ControlRange,
    ]
    .iter()
    .map(|b| b.as_str())
    .collect();
    assert_eq!(
        names,
        [
            "none",
            "cl_max",
            "section_cl_max",
            "elevator_limit",
            "taut_tether",
            "control_range"
        ]
    );
}

// ---------------------------------------------------------------------------
// 5. The warm start
// ---------------------------------------------------------------------------

/// The scaled unknowns (angles rad, altitudes km, tension in sail weights,
/// drift m/s): the solver's own units, where its tolerance applies.
fn scaled_unknowns(p: &Problem, s: &State) -> [f64; 11] {
    let w = p.sail.mass_kg * G0_MPS2;
    let u = s.unknowns();
    [
        u[0],
        u[1],
        u[2],
        u[3],
        u[4] / 1000.0,
        u[5] / w,
        u[6] / w,
        u[7] / w,
        u[8],
        u[9],
        u[10] / 1000.0,
    ]
}

/// Same state to `tol` relative in the solver's units (floor 1: absolute
/// below one unit), the cross-wind drift included; returns the largest
/// difference found.
fn assert_same_state(p: &Problem, a: &State, b: &State, tol: f64) -> f64 {
    let (ua, ub) = (scaled_unknowns(p, a), scaled_unknowns(p, b));
    let pairs = ua
        .iter()
        .zip(&ub)
        .map(|(x, y)| (*x, *y))
        .chain([(a.cross_wind_drift_mps(), b.cross_wind_drift_mps())]);
    let mut largest = 0.0f64;
    for (i, (x, y)) in pairs.enumerate() {
        let d = (x - y).abs() / x.abs().max(y.abs()).max(1.0);
        largest = largest.max(d);
        assert!(d <= tol, "quantity {i}: {x} vs {y} ({d:e} relative)");
    }
    largest
}

#[test]
fn a_warm_start_from_a_neighbour_gives_the_cold_state_in_fewer_evaluations() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let neighbour = solved(&p, ControlMode::LiftCoefficient(0.79));
    let cold = p.solve(&options()).unwrap();
    let warm = p.solve_from(&options(), &neighbour.state).unwrap();
    println!(
        "CL 0.8: cold {} evaluations ({} iterations), warm from CL 0.79 {} ({} iterations)",
        cold.solver.evaluations,
        cold.solver.iterations,
        warm.solver.evaluations,
        warm.solver.iterations
    );
    let d = assert_same_state(&p, &cold.state, &warm.state, 1e-9);
    println!("largest relative difference {d:e}");
    assert!((warm.state.loads.cl - 0.8).abs() < 1e-9);
    assert!(
        warm.solver.evaluations < cold.solver.evaluations,
        "warm {} vs cold {}",
        warm.solver.evaluations,
        cold.solver.evaluations
    );
    assert_eq!(warm.solver.continuation_steps, 0);
}

#[test]
fn a_warm_start_from_nonsense_falls_back_to_the_cold_start() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let cold = p.solve(&options()).unwrap();
    // A balloon 200 km up: outside the atmosphere, Newton cannot start there.
    let mut bad = solved(&p, ControlMode::LiftCoefficient(0.79)).state;
    bad.balloon_altitude_m = 200_000.0;
    let warm = p.solve_from(&options(), &bad).unwrap();
    assert_same_state(&p, &cold.state, &warm.state, 1e-9);
    assert!(warm.solver.evaluations > cold.solver.evaluations);
}

#[test]
fn when_every_scanned_setting_violates_a_limit_the_error_names_it() {
    // CL_max 0.01: feasible only for α within ~0.25° of the zero-lift angle
    // (−3.8°), a sliver narrower than the 3° scan step, which the search does
    // not look for; every scanned α stalls, and the error says so.
    let mut p = reference_problem(ControlMode::Alpha(0.0));
    p.sail.cl_max = 0.01;
    let e = maximize_cross_wind_drift(&p, ControlVariable::Alpha, &options()).unwrap_err();
    match &e {
        EquilibriumError::NoFeasibleSetting { reason } => {
            assert!(reason.contains("21 violate cl_max"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
    println!("{e}");
}

// ---------------------------------------------------------------------------
// 5. The taut-tether limit is out of a straight line's reach
// ---------------------------------------------------------------------------

/// physics.md §6 ("The taut-tether limit"): with a straight massless line the balloon's vertical
/// pull `t_u` cannot reach zero. The sail's horizontal pull equals the
/// balloon's drag, so it points along the balloon's drift; drag ≥ 0 on the
/// sail then needs `F_h·(w_sail − w_balloon) ≥ |F_h|·|drift| > 0`: the sail
/// pulls along the shear. `t_u → 0` would put the sail at the balloon's
/// altitude, where the shear is zero: no pull, no drag on the balloon, no
/// relative wind, and no lift to carry the sail's weight. This checks each
/// step of that argument on every converged equilibrium of fine sweeps of
/// light sails whose centre of mass sits near the tip (7.6 m of the 8 m span,
/// about twice the centre of lift's distance from the root: where the 2-D
/// closed form, with the wind fixed, has the taut-tether limit bind, eq
/// 3.6–3.7) and that the search never reports it.
#[test]
fn a_straight_line_never_goes_slack_the_sail_climbs_out_of_the_shear_first() {
    for mass_kg in [1.0, 5.0] {
        let mut p = unlimited(mass_kg);
        let cm = Vec3::new(0.5, 7.6, 0.0);
        p.sail.center_of_mass_m = cm;
        if let sailtrim_physics::equilibrium::SailAero::Lattice(l) = &mut p.aero {
            l.center_of_mass_m = cm;
        }
        let sweep_points = sweep(&p, ControlVariable::LiftCoefficient, 150);
        let mut converged = 0;
        let mut closest = f64::INFINITY;
        let mut max_tether_deg: f64 = 0.0;
        let mut previous: Option<State> = None;
        for point in &sweep_points {
            assert!(
                !point.violated.contains(&Binding::TautTether),
                "{mass_kg} kg: slack at CL {}",
                point.x
            );
            let mut q = p.clone();
            q.control = ControlMode::LiftCoefficient(point.x);
            let solved = match &previous {
                Some(s) => q.solve_from(&options(), s),
                None => q.solve(&options()),
            };
            let Ok(eq) = solved else { continue };
            let s = eq.state;
            converged += 1;
            let w = s.sail_weight_n;
            let t_u = s.tension_on_balloon_n.z;
            let f = s.aero_force_enu_n;
            assert!(t_u < 0.0 && s.sail_altitude_m < s.balloon_altitude_m);
            assert!(
                f.z < w,
                "{mass_kg} kg, CL {}: lift {} ≥ weight {w}",
                point.x,
                f.z
            );
            // Drag ≥ 0: the aerodynamic force has no component against the
            // sail's relative wind (horizontal).
            let u = s.sail_air_velocity_mps;
            let (ux, uy) = (-u.x, -u.y);
            let along = f.x * ux + f.y * uy;
            assert!(along >= -1e-9 * f.norm() * ux.hypot(uy), "drag {along}");
            // The sail pulls along the shear, at least by |F_h|·|drift|.
            let shear = [
                s.wind_sail_mps.x - s.wind_balloon_mps.x,
                s.wind_sail_mps.y - s.wind_balloon_mps.y,
            ];
            let fh = f.x.hypot(f.y);
            let pull = f.x * shear[0] + f.y * shear[1];
            let bound = fh * s.drift_mps.x.hypot(s.drift_mps.y);
            assert!(
                pull >= bound * (1.0 - 1e-6) && bound > 0.0,
                "{pull} < {bound}"
            );
            closest = closest.min(-t_u / w);
            let tether = s.tension_on_balloon_n;
            max_tether_deg = max_tether_deg.max(tether.x.hypot(tether.y).atan2(-t_u).to_degrees());
            previous = Some(s);
        }
        println!(
            "{mass_kg} kg: {converged} of {} converged; the balloon's least vertical pull {closest:.3} sail weights, tether at most {max_tether_deg:.2}° from vertical",
            sweep_points.len()
        );
        assert!(converged > 100, "{converged}");
        assert!(closest > 0.1, "{closest}");
        let o = optimum(&p, ControlVariable::LiftCoefficient);
        assert_ne!(o.binding, Binding::TautTether);
    }
}
