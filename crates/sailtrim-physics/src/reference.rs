//! The reference design of physics.md §10, in one place: the physics
//! crate's tests, benches and examples build it from here, and the service's
//! built-in example request (`src/reference.rs` of the service, the wire
//! form in degrees) is written from these values. It is a choice made from
//! the thesis's figures, not the thesis's own design, which does not give
//! sail area, span, tail or tether geometry.
//!
//! Where each number comes from:
//! - wing span 8 m, chords 1.6/1.0 m (10.4 m², AR ≈ 6.2): sized so that a
//!   50 kg sail has ≈ 4.8 kg/m², near the thesis's Helios-like 3.3 kg/m², and
//!   the chord Reynolds number at 20 km is ≈ 7e4 (the thesis's value);
//! - NACA 4412 camber: a common low-Reynolds cambered section (our choice);
//! - tail 3 m × 0.8 m, 4 m behind the wing root's leading edge, elevator on the
//!   aft 35 %: our choice, in proportion to the prototype's 2.4 m tail surface;
//! - profile drag cd0 = 0.012 (wing), 0.010 (tail): typical at Re ≈ 7e4;
//! - sail mass 50 kg: the thesis's heavier spanwise-CG case (its original
//!   design was ≈ 90 kg, its CG study used 10 and 50 kg);
//! - tether at the wing root (the upper end), 25 % of the root chord; centre
//!   of mass 60 % of the span below it at 30 % of the local chord (ballast
//!   near the lower end): our choice;
//! - CL_max 1.0 at Re ≈ 7e4 (thesis), section cl_max 1.2, elevator ±20° (our
//!   choice);
//! - balloon radius 50 m (volume 523 599 m³), drag coefficient 0.47, floating
//!   at 35 km with the sail hanging at zero lift; tether 15 km (thesis);
//! - wind 10 m/s at 20 km, 30 m/s at 35 km, from the west, linear between and
//!   continued a kilometre beyond both ends (so that the equilibrium stays
//!   inside the table): the thesis's 20 m/s difference between 35 and 20 km;
//! - control CL = 0.8: below CL_max with a margin (our choice).

use std::sync::Arc;

use crate::atmosphere::GravityModel;
use crate::balloon::Balloon;
use crate::equilibrium::{
    BalloonMass, BalloonSpec, ControlMode, LatticeAero, Problem, SailAero, SailBody,
};
use crate::geometry::mesh::Lattice;
use crate::geometry::parametric::{ParametricSail, TailParams, WingParams};
use crate::geometry::{
    Camber, Geometry, GeometryError, GeometryLimits, ProfilePolar, Reference, Section, Spacing,
    Surface,
};
use crate::vector::Vec3;
use crate::vlm::{VlmError, VlmSystem};
use crate::wind::{WindError, WindProfile, WindRow};

/// The wing's NACA 4-digit designation (cambered), as a request names it.
pub const WING_NACA: &str = "4412";
/// Sail mass, kg.
pub const SAIL_MASS_KG: f64 = 50.0;
/// Lift coefficient above which the sail stalls.
pub const CL_MAX: f64 = 1.0;
/// Section lift coefficient above which a strip stalls.
pub const SECTION_CL_MAX: f64 = 1.2;
/// Largest elevator deflection either way, degrees.
pub const ELEVATOR_LIMIT_DEG: f64 = 20.0;
/// The elevator's control name on the lattice.
pub const ELEVATOR_CONTROL: &str = "elevator";
/// Balloon radius, m.
pub const BALLOON_RADIUS_M: f64 = 50.0;
/// The altitude the balloon floats at with the sail hanging at zero lift, m.
pub const FLOAT_ALTITUDE_M: f64 = 35_000.0;
/// Balloon drag coefficient (sphere).
pub const BALLOON_DRAG_COEFFICIENT: f64 = 0.47;
/// Tether length, m.
pub const TETHER_LENGTH_M: f64 = 15_000.0;
/// The operating point: lift coefficient.
pub const CONTROL_CL: f64 = 0.8;

/// The reference sail's planform and lattice.
pub fn sail() -> ParametricSail {
    ParametricSail {
        wing: WingParams {
            span_m: 8.0,
            root_chord_m: 1.6,
            tip_chord_m: 1.0,
            quarter_chord_sweep_rad: 0.0,
            // NACA 4412: 4 % camber at 40 % of the chord (WING_NACA).
            camber: Camber::Naca4 {
                max_camber: 0.04,
                max_camber_position: 0.4,
            },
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

/// The tether point: the wing root (the sail's upper end), 25 % of the root chord.
pub fn tether_point_m() -> Vec3 {
    Vec3::new(0.25 * sail().wing.root_chord_m, 0.0, 0.0)
}

/// The centre of mass: 60 % of the span below the tether point, at 30 % of
/// the local chord (the wing's quarter-chord line is straight at
/// x = 0.25·root chord, so the leading edge there is 0.25·(root − local)).
pub fn center_of_mass_m() -> Vec3 {
    let w = sail().wing;
    let y = 0.6 * w.span_m;
    let chord = w.root_chord_m + (w.tip_chord_m - w.root_chord_m) * y / w.span_m;
    let leading_edge = 0.25 * w.root_chord_m - 0.25 * chord;
    Vec3::new(leading_edge + 0.3 * chord, y, 0.0)
}

/// The sail as a rigid body with its limits.
pub fn sail_body() -> SailBody {
    SailBody {
        mass_kg: SAIL_MASS_KG,
        center_of_mass_m: center_of_mass_m(),
        tether_point_m: tether_point_m(),
        cl_max: CL_MAX,
        section_cl_max: SECTION_CL_MAX,
        elevator_limit_rad: ELEVATOR_LIMIT_DEG.to_radians(),
    }
}

/// The balloon: floating at 35 km with the sail hanging at zero lift.
pub fn balloon() -> BalloonSpec {
    BalloonSpec {
        mass: BalloonMass::FloatAltitude(FLOAT_ALTITUDE_M),
        volume_m3: Balloon::volume_from_radius_m3(BALLOON_RADIUS_M),
        drag_coefficient: BALLOON_DRAG_COEFFICIENT,
    }
}

/// The VLM speed and deadline case (not the sail): a flat rectangular wing
/// of span 6 m (y = −3…3 m, one surface, no mirror) and chord 1 m, cosine
/// spacing both ways, `S = 6 m²`, `c = 1 m`, `b = 6 m`, moments about
/// x = 0.25 m — the lattice of `tests/data/avl/rect_ar6.avl` and of
/// `benches/peers` (AVL 3.52 at 160, 960 and 2 880 panels).
pub fn rectangular_plate(spanwise_panels: usize, chordwise_panels: usize) -> Geometry {
    let section = |y: f64| Section {
        leading_edge_m: Vec3::new(0.0, y, 0.0),
        chord_m: 1.0,
        twist_rad: 0.0,
        camber: Camber::FlatPlate,
        controls: vec![],
        options: Default::default(),
    };
    Geometry {
        bodies: Vec::new(),
        surfaces: vec![Surface {
            name: "wing".into(),
            sections: vec![section(-3.0), section(3.0)],
            chordwise_panels,
            chordwise_spacing: Spacing::Cosine,
            spanwise_panels,
            spanwise_spacing: Spacing::Cosine,
            mirror_y_m: None,
            profile_polar: None,
            options: Default::default(),
        }],
        reference: Reference {
            area_m2: 6.0,
            chord_m: 1.0,
            span_m: 6.0,
            point_m: Vec3::new(0.25, 0.0, 0.0),
            cd_parasite: 0.0,
        },
    }
}

/// The wind table's rows: east wind, 10 m/s at 20 km to 30 m/s at 35 km,
/// linear and continued a kilometre beyond both ends.
pub fn wind_rows() -> Vec<WindRow> {
    [19_000.0, 20_000.0, 35_000.0, 36_000.0]
        .into_iter()
        .map(|h| WindRow {
            altitude_m: h,
            east_mps: 10.0 + 20.0 * (h - 20_000.0) / 15_000.0,
            north_mps: 0.0,
        })
        .collect()
}

/// Why the reference problem could not be built (only with a sail that
/// is not the reference one).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Vlm(#[from] VlmError),
    #[error(transparent)]
    Wind(#[from] WindError),
}

/// The reference design with the vortex lattice, at `control`.
pub fn problem(control: ControlMode) -> Result<Problem, ReferenceError> {
    problem_for(&sail(), control)
}

/// The reference design with `sail` in place of the reference sail (the
/// centre of mass and tether point stay the reference's).
pub fn problem_for(sail: &ParametricSail, control: ControlMode) -> Result<Problem, ReferenceError> {
    let geometry = sail.to_geometry()?;
    let lattice = Lattice::new(&geometry, &GeometryLimits::default())?;
    let system = VlmSystem::new(lattice, 0.0)?;
    let elevator = system.control_index(ELEVATOR_CONTROL).ok();
    let cm = center_of_mass_m();
    let wind = WindProfile::new(wind_rows(), wind_rows().len())?;
    Ok(Problem {
        sail: sail_body(),
        aero: SailAero::Lattice(Box::new(LatticeAero {
            elevator,
            fixed_controls_rad: vec![0.0; system.lattice().controls.len()],
            center_of_mass_m: cm,
            system: Arc::new(system),
        })),
        balloon: balloon(),
        tether_length_m: TETHER_LENGTH_M,
        cable: None,
        wind,
        control,
        gravity: GravityModel::default(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wing_camber_is_its_naca_designation() {
        assert_eq!(Camber::naca(WING_NACA), Ok(sail().wing.camber));
    }

    #[test]
    fn the_centre_of_mass_is_where_physics_md_puts_it() {
        // §10: chord 1.24 m at 60 % of the span, leading edge at 0.4 − 0.31 m.
        let cm = center_of_mass_m();
        assert!((cm - Vec3::new(0.462, 4.8, 0.0)).norm() < 1e-12, "{cm:?}");
    }
}
