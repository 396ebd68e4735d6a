//! What an analysis reports about a converged equilibrium, in the frames a
//! designer reads: the trim, the guidance and drift in the wind's O frame,
//! the state, the aerodynamics at the trim and the tether with mass or drag.
//! Everything here is read off the solve's own state (no second solve, no
//! second cable march); SI units and radians.

use crate::equilibrium::{Equilibrium, Problem, SailAero, State};
use crate::frames::{OFrame, horizontal};
use crate::vector::{Vec2, Vec3};
use crate::vlm::{Coefficients, Derivatives, StripLoad, VlmError};

/// The sail's trim.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trim {
    /// Lattice angle of attack and sideslip (geometry axes, AVL's signs), rad.
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub elevator_rad: f64,
    /// 3-2-1 attitude (θx, θy, θz) of the body in the sail's wind frame, rad.
    pub theta_rad: [f64; 3],
    /// Heading of the sail's relative wind from the O frame's x axis, about
    /// up (`O[c]W = Ry(ψ)`), rad.
    pub psi_rad: f64,
    pub cl: f64,
    pub cd: f64,
}

/// Which side of the wind the sail pulls the balloon to, looking downwind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Right,
    Left,
    /// No cross-wind pull (|pull| ≤ 1e-9 N).
    None,
}

/// What the sail does for the balloon (the tether's pull on it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guidance {
    /// Across the wind (O frame z: right of the wind looking downwind), N.
    pub cross_wind_force_n: f64,
    /// Along the wind at the balloon, N (negative: against the wind).
    pub along_wind_force_n: f64,
    pub tether_tension_n: f64,
    /// The tether's force on the balloon, O frame [along, up, across], N.
    pub force_on_balloon_o_n: Vec3,
    pub side: Side,
}

/// The balloon's motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drift {
    /// Velocity relative to its air, across and along the wind, m/s.
    pub cross_wind_mps: f64,
    pub along_wind_mps: f64,
    /// Velocity over the ground (east, north), m/s.
    pub ground_velocity_mps: Vec2,
}

/// Where everything is and what the air does there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateReport {
    pub balloon_altitude_m: f64,
    /// Altitude of the sail's centre of mass, m.
    pub sail_altitude_m: f64,
    pub tether_point_altitude_m: f64,
    pub balloon_mass_kg: f64,
    pub balloon_volume_m3: f64,
    /// At the sail, Pa.
    pub dynamic_pressure_pa: f64,
    /// Sail speed relative to its air, m/s.
    pub airspeed_mps: f64,
    /// Angle from the vertical of the line from the balloon to the sail
    /// (a cable's chord; a straight tether's direction), rad.
    pub tether_inclination_rad: f64,
    /// Horizontal offset of the tether point from the balloon, O frame
    /// (along, across), m.
    pub sail_offset_o_m: Vec2,
    /// ρ·V·c_ref/μ at the sail.
    pub chord_reynolds_number: f64,
    pub mach: f64,
    /// Wind (east, north) at the balloon and at the sail, m/s.
    pub wind_at_balloon_mps: Vec2,
    pub wind_at_sail_mps: Vec2,
}

/// The aerodynamics at the trim.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroReport {
    /// The lattice's coefficients about its reference point, or the
    /// derivative model's about the centre of mass (whose drag is all CD).
    pub coefficients: Coefficients,
    /// The lattice's exact derivatives (none for the derivative model).
    pub derivatives: Option<Derivatives>,
    /// The lattice's control names, in the order of `derivatives.controls`.
    pub controls: Vec<String>,
    pub span_efficiency: Option<f64>,
    /// The span loading (the lattice's strips; none for the derivative model).
    pub strips: Vec<StripLoad>,
    /// Largest and smallest section cl (the derivative model: CL).
    pub max_section_cl: f64,
    pub min_section_cl: f64,
    pub reference_area_m2: f64,
}

/// One point of a cable's shape, relative to the balloon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TetherPoint {
    pub altitude_m: f64,
    /// Horizontal offset from the balloon along and across the wind, m.
    pub along_wind_offset_m: f64,
    pub cross_wind_offset_m: f64,
}

/// A tether with mass or drag.
#[derive(Debug, Clone, PartialEq)]
pub struct TetherReport {
    /// The line's force on the balloon and its pull on the sail, O frame, N.
    pub top_tension_o_n: Vec3,
    pub bottom_tension_o_n: Vec3,
    /// The line's weight, N.
    pub weight_n: f64,
    /// The air's total force on the line, O frame, N.
    pub drag_o_n: Vec3,
    /// Angles of the line from the vertical at the balloon and at the sail, rad.
    pub top_inclination_rad: f64,
    pub bottom_inclination_rad: f64,
    /// Eleven points from the sail up to the balloon.
    pub shape: Vec<TetherPoint>,
    /// Guidance with a massless, dragless line minus this one's, N (on request).
    pub guidance_lost_n: Option<f64>,
}

impl Trim {
    pub(crate) fn of(s: &State, frame: &OFrame) -> Trim {
        let x_w = s.wind_to_enu * Vec3::x();
        let iw = horizontal(x_w);
        Trim {
            alpha_rad: s.alpha_rad,
            beta_rad: s.beta_rad,
            elevator_rad: s.elevator_rad,
            theta_rad: s.theta_rad,
            psi_rad: (-frame.across(iw)).atan2(frame.along(iw)),
            cl: s.loads.cl,
            cd: s.loads.cd,
        }
    }
}

impl Guidance {
    pub(crate) fn of(s: &State, frame: &OFrame) -> Guidance {
        let t = s.tension_on_balloon_n;
        let th = horizontal(t);
        let cross = frame.across(th);
        let side = if cross > 1e-9 {
            Side::Right
        } else if cross < -1e-9 {
            Side::Left
        } else {
            Side::None
        };
        Guidance {
            cross_wind_force_n: cross,
            along_wind_force_n: frame.along(th),
            tether_tension_n: t.norm(),
            force_on_balloon_o_n: Vec3::new(frame.along(th), t.z, cross),
            side,
        }
    }
}

impl Drift {
    pub(crate) fn of(s: &State, frame: &OFrame) -> Drift {
        let wb = s.wind_balloon_mps;
        Drift {
            cross_wind_mps: frame.across(s.drift_mps),
            along_wind_mps: frame.along(s.drift_mps),
            ground_velocity_mps: Vec2::new(wb.x + s.drift_mps.x, wb.y + s.drift_mps.y),
        }
    }
}

impl StateReport {
    pub(crate) fn of(
        problem: &Problem,
        eq: &Equilibrium,
        guidance: &Guidance,
        tether: Option<&TetherReport>,
    ) -> StateReport {
        let s = &eq.state;
        let (_, chord, _) = problem.aero.reference();
        let t = s.tension_on_balloon_n;
        let tension = guidance.tether_tension_n;
        let (inclination, offset) = match tether {
            // A cable's chord from the balloon to the sail.
            Some(r) => {
                let sail = &r.shape[0];
                let drop = s.balloon_altitude_m - sail.altitude_m;
                (
                    sail.along_wind_offset_m
                        .hypot(sail.cross_wind_offset_m)
                        .atan2(drop),
                    Vec2::new(sail.along_wind_offset_m, sail.cross_wind_offset_m),
                )
            }
            // A straight tether's direction.
            None => {
                let per_newton = problem.tether_length_m / tension;
                (
                    (-t.z / tension).clamp(-1.0, 1.0).acos(),
                    Vec2::new(
                        guidance.along_wind_force_n * per_newton,
                        guidance.cross_wind_force_n * per_newton,
                    ),
                )
            }
        };
        StateReport {
            balloon_altitude_m: s.balloon_altitude_m,
            sail_altitude_m: s.sail_altitude_m,
            tether_point_altitude_m: s.tether_point_altitude_m,
            balloon_mass_kg: eq.balloon_mass_kg,
            balloon_volume_m3: problem.balloon.volume_m3,
            dynamic_pressure_pa: s.dynamic_pressure_pa,
            airspeed_mps: s.airspeed_mps,
            tether_inclination_rad: inclination,
            sail_offset_o_m: offset,
            chord_reynolds_number: s.sail_density_kg_m3 * s.airspeed_mps * chord
                / s.sail_viscosity_pa_s,
            mach: s.airspeed_mps / s.sail_speed_of_sound_mps,
            wind_at_balloon_mps: s.wind_balloon_mps,
            wind_at_sail_mps: s.wind_sail_mps,
        }
    }
}

impl AeroReport {
    pub(crate) fn of(problem: &Problem, s: &State) -> Result<AeroReport, VlmError> {
        let reference_area_m2 = problem.aero.reference().0;
        Ok(match &problem.aero {
            SailAero::Lattice(l) => {
                let r = l.system.evaluate_with_derivatives(&l.condition(
                    s.alpha_rad,
                    s.beta_rad,
                    s.elevator_rad,
                ))?;
                AeroReport {
                    coefficients: *r.coefficients(),
                    derivatives: r.derivatives,
                    controls: l.system.lattice().controls.clone(),
                    span_efficiency: r.span_efficiency,
                    strips: r.strips,
                    max_section_cl: s.loads.max_section_cl,
                    min_section_cl: s.loads.min_section_cl,
                    reference_area_m2,
                }
            }
            SailAero::Derivatives(_) => AeroReport {
                coefficients: derivative_coefficients(problem, s),
                derivatives: None,
                controls: Vec::new(),
                span_efficiency: None,
                strips: Vec::new(),
                max_section_cl: s.loads.max_section_cl,
                min_section_cl: s.loads.min_section_cl,
                reference_area_m2,
            },
        })
    }
}

/// Coefficients of the derivative model at the trim (moments about the CM;
/// the model does not split its drag, so all of it is reported as CD).
fn derivative_coefficients(problem: &Problem, s: &State) -> Coefficients {
    let (area, chord, span) = problem.aero.reference();
    let m = s.loads.moment_cm_per_q_m3;
    Coefficients {
        cl: s.loads.cl,
        cd: s.loads.cd,
        cdi: 0.0,
        cdi_near_field: 0.0,
        cd_profile: 0.0,
        cy: s.loads.cy,
        roll: -m.x / (area * span),
        pitch: m.y / (area * chord),
        yaw: -m.z / (area * span),
    }
}

impl TetherReport {
    /// The report of a line with mass or drag, from the solve's own march.
    pub(crate) fn of(problem: &Problem, s: &State, frame: &OFrame) -> Option<TetherReport> {
        problem.cable.filter(|c| !c.is_ideal())?;
        let line = s.cable.as_ref()?;
        let top = line.points.last()?.position_m;
        let inclination = |t: Vec3| (t.z.abs() / t.norm()).clamp(-1.0, 1.0).acos();
        let n = line.points.len() - 1;
        let shape = (0..=10)
            .map(|k| {
                let p = line.points[k * n / 10].position_m;
                let o = frame.from_enu(p - top);
                TetherPoint {
                    altitude_m: p.z,
                    along_wind_offset_m: o.x,
                    cross_wind_offset_m: o.z,
                }
            })
            .collect();
        let bottom = -s.tension_at_sail_n;
        let top_force = line.force_on_balloon_n;
        Some(TetherReport {
            top_tension_o_n: frame.from_enu(top_force),
            bottom_tension_o_n: frame.from_enu(bottom),
            weight_n: line.weight_n,
            drag_o_n: frame.from_enu(line.drag_n),
            top_inclination_rad: inclination(top_force),
            bottom_inclination_rad: inclination(bottom),
            shape,
            guidance_lost_n: None,
        })
    }
}
