//! The balloon–tether–sail equilibrium: closed-form limits, independent
//! balance checks, mode consistency, trends and bad inputs.

use sailtrim_physics::Vec3;
use sailtrim_physics::atmosphere::GravityModel;
use sailtrim_physics::equilibrium::{
    BalloonMass, BalloonSpec, ControlMode, LatticeAero, Problem, SailAero, SailBody, SolverOptions,
};
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::parametric::{ParametricSail, TailParams, WingParams};
use sailtrim_physics::geometry::{Camber, GeometryLimits, ProfilePolar};
use sailtrim_physics::vlm::VlmSystem;
use sailtrim_physics::wind::{WindProfile, WindRow};

fn reference_problem(control: ControlMode) -> Problem {
    let sail = ParametricSail {
        wing: WingParams {
            span_m: 8.0,
            root_chord_m: 1.6,
            tip_chord_m: 1.0,
            quarter_chord_sweep_rad: 0.0,
            camber: Camber::naca("4412").unwrap(),
            tip_twist_rad: 0.0,
            profile_polar: Some(ProfilePolar {
                cd0: 0.012,
                cd2: 0.0,
            }),
            chordwise_panels: 12,
            spanwise_panels: 40,
        },
        tail: Some(TailParams {
            span_m: 3.0,
            chord_m: 0.8,
            arm_m: 4.0,
            spanwise_center_m: 4.0,
            normal_offset_m: 0.0,
            elevator_chord_fraction: 0.35,
            camber: Camber::FlatPlate,
            profile_polar: Some(ProfilePolar {
                cd0: 0.010,
                cd2: 0.0,
            }),
            chordwise_panels: 8,
            spanwise_panels: 16,
        }),
    };
    let geometry = sail.to_geometry().unwrap();
    let lattice = Lattice::new(&geometry, &GeometryLimits::default()).unwrap();
    let system = VlmSystem::new(lattice, 0.0).unwrap();
    let cm = Vec3::new(0.462, 4.8, 0.0);
    Problem {
        sail: SailBody {
            mass_kg: 50.0,
            center_of_mass_m: cm,
            tether_point_m: Vec3::new(0.4, 0.0, 0.0),
            cl_max: 1.0,
            section_cl_max: 1.2,
            elevator_limit_rad: 20f64.to_radians(),
        },
        aero: SailAero::Lattice(Box::new(LatticeAero {
            elevator: Some(0),
            fixed_controls_rad: vec![0.0],
            center_of_mass_m: cm,
            system,
        })),
        balloon: BalloonSpec {
            mass: BalloonMass::FloatAltitude(35_000.0),
            volume_m3: 4.0 / 3.0 * std::f64::consts::PI * 50f64.powi(3),
            drag_coefficient: 0.47,
        },
        tether_length_m: 15_000.0,
        wind: WindProfile::new(
            vec![
                WindRow {
                    altitude_m: 20_000.0,
                    east_mps: 10.0,
                    north_mps: 0.0,
                },
                WindRow {
                    altitude_m: 35_000.0,
                    east_mps: 30.0,
                    north_mps: 0.0,
                },
            ],
            100,
        )
        .unwrap(),
        control,
        gravity: GravityModel::default(),
    }
}

#[test]
fn scratch_reference_design_converges() {
    let p = reference_problem(ControlMode::LiftCoefficient(0.8));
    let eq = p.solve(&SolverOptions::default());
    match &eq {
        Ok(e) => {
            let s = &e.state;
            println!("{:?}", e.solver);
            println!(
                "theta {:?} de {} alpha {} beta {} hS {} hB {} T {:?} drift {:?} q {} CL {} V {}",
                s.theta_rad.map(f64::to_degrees),
                s.elevator_rad.to_degrees(),
                s.alpha_rad.to_degrees(),
                s.beta_rad.to_degrees(),
                s.sail_altitude_m,
                s.balloon_altitude_m,
                s.tension_on_balloon_n,
                s.drift_mps,
                s.dynamic_pressure_pa,
                s.loads.cl,
                s.airspeed_mps
            );
        }
        Err(e) => println!("error {e:?}"),
    }
    assert!(eq.is_ok());
}
