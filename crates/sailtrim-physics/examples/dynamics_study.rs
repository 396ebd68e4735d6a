//! The dynamic-stability study of issue 13 on the reference design: the
//! modes table, then the least damping ratio and the static margin against
//! the tether's chordwise position and the centre of mass's spanwise
//! position. Prints plain text tables (the lead turns them into a
//! docs/studies chapter). Run with
//! `cargo run --release -p sailtrim-physics --example dynamics_study`.

use sailtrim_physics::Vec3;
use sailtrim_physics::dynamics::{self, DynamicsOptions, InertiaInput, Modes};
use sailtrim_physics::equilibrium::stability;
use sailtrim_physics::equilibrium::{ControlMode, Problem, SailAero, SolverOptions};
use sailtrim_physics::reference;

fn print_modes(m: &Modes) {
    println!(
        "{:<32} {:>10} {:>10} {:>9} {:>10} {:>10} {:>7}  largest components",
        "mode", "re (1/s)", "im (1/s)", "period s", "t½ s", "t2 s", "zeta"
    );
    for mode in &m.modes {
        let l = mode.eigenvalue_per_s;
        let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.2}"));
        let comps: Vec<String> = mode
            .components
            .iter()
            .take(3)
            .map(|c| format!("{} {:.2}", c.state, c.magnitude))
            .collect();
        println!(
            "{:<32} {:>10.5} {:>10.5} {:>9} {:>10} {:>10} {:>7.4}  {}",
            mode.name,
            l.re,
            l.im,
            f(mode.period_s),
            f(mode.time_to_half_s),
            f(mode.time_to_double_s),
            mode.damping_ratio,
            comps.join(", ")
        );
    }
    println!(
        "dynamically stable: {}; inertia {:?} ({:?})",
        m.dynamically_stable, m.inertia.components_kg_m2, m.inertia.source
    );
}

fn with_points(mut p: Problem, tether: Vec3, cm: Vec3) -> Problem {
    p.sail.tether_point_m = tether;
    p.sail.center_of_mass_m = cm;
    if let SailAero::Lattice(l) = &mut p.aero {
        l.center_of_mass_m = cm;
    }
    p
}

fn main() {
    let base = reference::problem(ControlMode::LiftCoefficient(0.8)).expect("the reference design");
    let eq = base
        .solve(&SolverOptions::default())
        .expect("reference trim");
    let options = DynamicsOptions::default();
    let m = dynamics::modes(&base, &eq, &InertiaInput::Estimate, &options).expect("modes");
    println!("== reference design (CL 0.8), planform-estimated inertia");
    println!(
        "alpha {:.3} deg, elevator {:.3} deg, sail altitude {:.0} m, tension {:.1} N",
        eq.state.alpha_rad.to_degrees(),
        eq.state.elevator_rad.to_degrees(),
        eq.state.sail_altitude_m,
        eq.state.tension_at_sail_n.norm()
    );
    print_modes(&m);

    println!("\n== least damping ratio and static margin");
    println!(
        "{:>8} {:>8} {:>10} {:>8} {:>8} {:>10} {:>38} {:>9} {:>7}",
        "x_T (m)",
        "y_cm (m)",
        "static SM",
        "static",
        "dynamic",
        "least zeta",
        "least-damped mode",
        "re 1/s",
        "period"
    );
    let root_chord = 1.6;
    for frac in [0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0] {
        for y_cm in [2.4, 3.2, 4.0, 4.8, 5.6, 6.4, 7.2] {
            let x_t = frac * root_chord;
            // CM at 30 % of the local chord (leading edge x = 0.4 − c/4).
            let c = 1.6 - 0.6 * y_cm / 8.0;
            let cm = Vec3::new(0.4 - 0.25 * c + 0.3 * c, y_cm, 0.0);
            let p = with_points(base.clone(), Vec3::new(x_t, 0.0, 0.0), cm);
            let row = p
                .solve(&SolverOptions::default())
                .map_err(|e| e.to_string())
                .and_then(|eq| {
                    let st = stability::analyze(&p, &eq).map_err(|e| e.to_string())?;
                    let m = dynamics::modes(&p, &eq, &InertiaInput::Estimate, &options)
                        .map_err(|e| e.to_string())?;
                    Ok((st, m))
                });
            match row {
                Ok((st, m)) => {
                    let least = m.least_damped.map(|i| &m.modes[i]);
                    println!(
                        "{:>8.3} {:>8.2} {:>10.4} {:>8} {:>8} {:>10.5} {:>38} {:>9.5} {:>7}",
                        x_t,
                        y_cm,
                        st.static_margin,
                        st.stable,
                        m.dynamically_stable,
                        least.map_or(f64::NAN, |l| l.damping_ratio),
                        least.map_or("-", |l| l.name.as_str()),
                        least.map_or(f64::NAN, |l| l.eigenvalue_per_s.re),
                        least
                            .and_then(|l| l.period_s)
                            .map_or("-".into(), |p| format!("{p:.1}"))
                    );
                }
                Err(e) => println!("{:>8.3} {:>8.2}  no answer: {e}", x_t, y_cm),
            }
        }
    }
}
