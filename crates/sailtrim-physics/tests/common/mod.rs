//! Shared by the equilibrium tests: the reference design of physics.md §10
//! (50 kg sail, 8 m NACA 4412 wing 12 × 40 with a 3 m tail and elevator,
//! tether at 25 % of the root chord, R = 50 m balloon floating at 35 km,
//! 10 → 30 m/s of east wind between 20 and 35 km) and its parts.

use sailtrim_physics::Vec3;
use sailtrim_physics::atmosphere::GravityModel;
use sailtrim_physics::equilibrium::{
    BalloonMass, BalloonSpec, ControlMode, LatticeAero, Problem, SailAero, SailBody,
};
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::parametric::{ParametricSail, TailParams, WingParams};
use sailtrim_physics::geometry::{Camber, GeometryLimits, ProfilePolar};
use sailtrim_physics::vlm::VlmSystem;
use sailtrim_physics::wind::{WindProfile, WindRow};

/// Wind towards `heading` (east, north; unit) of `low` m/s at 20 km and
/// `high` m/s at 35 km, linear between (the reference profile when the
/// heading is east, 10 and 30 m/s).
pub fn shear_wind(heading: [f64; 2], low: f64, high: f64) -> WindProfile {
    WindProfile::new(
        vec![
            WindRow {
                altitude_m: 20_000.0,
                east_mps: low * heading[0],
                north_mps: low * heading[1],
            },
            WindRow {
                altitude_m: 35_000.0,
                east_mps: high * heading[0],
                north_mps: high * heading[1],
            },
        ],
        100,
    )
    .unwrap()
}

pub fn sphere_volume(radius_m: f64) -> f64 {
    4.0 / 3.0 * std::f64::consts::PI * radius_m.powi(3)
}

/// The reference design of physics.md §10 with the vortex lattice.
pub fn reference_problem(control: ControlMode) -> Problem {
    problem_for(&reference_sail(), control)
}

/// The reference design's parametric sail (physics.md §10).
pub fn reference_sail() -> ParametricSail {
    ParametricSail {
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
    }
}

/// The reference problem with `sail` in place of the reference sail.
pub fn problem_for(sail: &ParametricSail, control: ControlMode) -> Problem {
    let geometry = sail.to_geometry().unwrap();
    let lattice = Lattice::new(&geometry, &GeometryLimits::default()).unwrap();
    let system = VlmSystem::new(lattice, 0.0).unwrap();
    // 60 % of the span below the tether point, 30 % of the local chord
    // (chord 1.24 m there, leading edge at 0.4 − 0.31 = 0.09 m).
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
            system: std::sync::Arc::new(system),
        })),
        balloon: BalloonSpec {
            mass: BalloonMass::FloatAltitude(35_000.0),
            volume_m3: sphere_volume(50.0),
            drag_coefficient: 0.47,
        },
        tether_length_m: 15_000.0,
        cable: None,
        wind: shear_wind([1.0, 0.0], 10.0, 30.0),
        control,
        gravity: GravityModel::default(),
    }
}
