//! Shared by the equilibrium tests: the reference design of physics.md §10
//! (`sailtrim_physics::reference`: 50 kg sail, 8 m NACA 4412 wing 12 × 40
//! with a 3 m tail and elevator, tether at 25 % of the root chord, R = 50 m
//! balloon floating at 35 km, 10 → 30 m/s of east wind between 20 and
//! 35 km) and wind tables of other shears and headings.

use sailtrim_physics::equilibrium::{ControlMode, Problem};
use sailtrim_physics::geometry::parametric::ParametricSail;
use sailtrim_physics::reference;
use sailtrim_physics::wind::{WindProfile, WindRow};

/// Wind towards `heading` (east, north; unit) of `low` m/s at 20 km and
/// `high` m/s at 35 km, linear between and held beyond (the reference shear,
/// without its extension past the ends, when the heading is east, 10 and
/// 30 m/s).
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

/// The reference design's wind table turned to blow towards `heading`
/// (east, north; unit): `[1, 0]` gives the reference table itself.
pub fn reference_wind_towards(heading: [f64; 2]) -> WindProfile {
    let rows: Vec<WindRow> = reference::wind_rows()
        .into_iter()
        .map(|r| WindRow {
            altitude_m: r.altitude_m,
            east_mps: r.east_mps * heading[0],
            north_mps: r.east_mps * heading[1],
        })
        .collect();
    WindProfile::new(rows, 100).unwrap()
}

pub fn sphere_volume(radius_m: f64) -> f64 {
    4.0 / 3.0 * std::f64::consts::PI * radius_m.powi(3)
}

/// The reference design of physics.md §10 with the vortex lattice
/// (`sailtrim_physics::reference`, the one source of it).
pub fn reference_problem(control: ControlMode) -> Problem {
    reference::problem(control).expect("the reference design builds")
}

/// The reference design's parametric sail (physics.md §10).
pub fn reference_sail() -> ParametricSail {
    reference::sail()
}

/// The reference problem with `sail` in place of the reference sail.
pub fn problem_for(sail: &ParametricSail, control: ControlMode) -> Problem {
    reference::problem_for(sail, control).expect("the sail builds")
}
