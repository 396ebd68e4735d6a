//! The analysis response on the wire: an [`Analysis`] in degrees and the
//! frames a designer reads, with every field's unit and frame in its
//! description. A pure mapping: nothing here computes physics.
//!
//! Frames (see `sailtrim_physics::frames`):
//! - `O` (the thesis's): x along the wind at the balloon, y up, z cross-wind,
//!   to the right of the wind looking downwind;
//! - east–north–up for ground velocities and the wind table;
//! - the geometry's axes (x aft, y from the root to the tip, z normal) for
//!   sail points and strips.

use serde::{Deserialize, Serialize};

use sailtrim_physics::analysis::{self as physics, Analysis, OptimumReport};
use sailtrim_physics::equilibrium::StopReason;
use sailtrim_physics::equilibrium::optimum::{Binding, ControlVariable as PhysicsVariable};
use sailtrim_physics::equilibrium::{ControlMode as PhysicsMode, Flags as PhysicsFlags};

use super::dynamics::Dynamics;
use super::estimate::EstimateResponse;
use super::request::ControlVariable;
use super::vlm::{AeroDerivatives, Coefficients, Strip};
use super::warning::Warning;

/// The analysis of one candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct AnalysisResponse {
    /// The sail's trim at the equilibrium.
    pub trim: Trim,
    /// What the sail does for the balloon: the tether's pull on it.
    pub guidance: Guidance,
    /// The balloon's motion.
    pub drift: Drift,
    /// Static stability of the tethered sail.
    pub stability: Stability,
    /// Where everything is, and the air there.
    pub state: State,
    /// The aerodynamics at the trim.
    pub aero: Aero,
    /// Feasibility flags (limits passed; the answer is still an equilibrium).
    pub flags: Flags,
    /// How the solve went.
    pub solver: SolverReport,
    /// A tether with mass or drag (absent for the straight, massless line).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tether: Option<TetherReport>,
    /// Control mode `max_cross_wind_drift`: the setting found and what limits it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimum: Option<Optimum>,
    /// With `"dynamics": true`: the inertia used and the modes about the trim.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dynamics: Option<Dynamics>,
    /// What the request was accepted with but is approximated (e.g. an AVL BODY, modelled as AVL's slender body, or the linearisation of an AVL ST listing), in input order; empty when nothing is.
    #[serde(default)]
    pub warnings: Vec<Warning>,
    /// Where the wind column came from (the rows of `wind.profile`, or a sounding's station and time), the altitudes its data cover, and the altitudes at which the wind of the nearest data was held.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind_source: Option<super::sounding::WindSource>,
}

/// Trim of the sail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct Trim {
    /// Lattice angle of attack (geometry axes, AVL's convention), degrees.
    pub alpha_deg: f64,
    /// Lattice sideslip (geometry axes, AVL's convention), degrees.
    pub beta_deg: f64,
    /// Elevator deflection, degrees (positive: trailing edge towards −z of the geometry).
    pub elevator_deg: f64,
    /// Roll of the span out of the vertical (3-2-1 attitude in the sail's wind frame), degrees.
    pub theta_x_deg: f64,
    /// Rotation of the chord about the span (3-2-1 attitude), degrees (≈ −α).
    pub theta_y_deg: f64,
    /// Fore–aft swing of the span (3-2-1 attitude), degrees.
    pub theta_z_deg: f64,
    /// Heading of the sail's relative wind from the O frame's x axis, about up (O[c]W = Ry(ψ)), degrees.
    pub psi_deg: f64,
    /// Lift coefficient of the sail at the trim (the model's reference area).
    pub CL: f64,
    /// Drag coefficient of the sail at the trim (induced + profile).
    pub CD: f64,
}

/// Which side of the wind the sail pulls the balloon to, looking downwind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
pub enum Side {
    #[serde(rename = "right of the wind")]
    Right,
    #[serde(rename = "left of the wind")]
    Left,
    /// No cross-wind pull (within 1e-9 N).
    #[serde(rename = "none")]
    None,
}

/// What the sail does for the balloon.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Guidance {
    /// Tether pull on the balloon across the wind (O frame z: right of the wind looking downwind), N.
    pub cross_wind_force_n: f64,
    /// Tether pull on the balloon along the wind at the balloon (O frame x), N (negative: against the wind).
    pub along_wind_force_n: f64,
    /// Tension of the tether at the balloon, N.
    pub tether_tension_n: f64,
    /// Tether force on the balloon, O frame [x along the wind, y up, z cross-wind], N.
    pub tether_force_on_balloon_n: [f64; 3],
    /// The side the pull is to, looking downwind.
    pub side: Side,
}

/// The balloon's motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Drift {
    /// Balloon velocity relative to its air, across the wind (O frame z), m/s.
    pub cross_wind_mps: f64,
    /// Balloon velocity relative to its air, along the wind (O frame x), m/s.
    pub along_wind_mps: f64,
    /// Balloon velocity over the ground, east, m/s.
    pub ground_velocity_east_mps: f64,
    /// Balloon velocity over the ground, north, m/s.
    pub ground_velocity_north_mps: f64,
}

/// Static stability at the equilibrium.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Stability {
    /// Full model: −Cm_α(total)/CL_α with roll and yaw re-trimmed, in reference chords; > 0 stable.
    pub static_margin: f64,
    /// Tether-corrected closed form (physics.md §8): (x_np − x_eff)/c; > 0 stable.
    pub closed_form_static_margin: f64,
    /// d(total pitching moment about the CM, aero + tether)/dα / (q·S·c), per rad.
    pub cm_alpha_per_rad: f64,
    /// dCL/dα of the aerodynamics at the trim, per rad.
    pub cl_alpha_per_rad: f64,
    /// Neutral point of the aerodynamics alone, geometry x, m.
    pub neutral_point_x_m: f64,
    /// Pivot the tethered sail pitches about, x_eff, geometry x, m.
    pub effective_pivot_x_m: f64,
    /// Spanwise distance from the tether point to the centre of lift, m.
    pub lift_arm_m: f64,
    /// Spanwise distance from the tether point to the centre of mass, m.
    pub mass_arm_m: f64,
    /// K = −∂M/∂φ, N·m/rad, body axes (x forward along the chord, y up the span, z normal); rows moment, columns rotation.
    pub stiffness_nm_per_rad: [[f64; 3]; 3],
    /// Eigenvalues of K as [real, imaginary], N·m/rad, by increasing real part.
    pub stiffness_eigenvalues: Vec<[f64; 2]>,
    /// Statically stable in all three axes (every eigenvalue's real part > 0).
    pub stable: bool,
    /// Every mode of the motion about the trim that is not neutral decays (`dynamics.modes`); null when dynamics were not requested or could not be computed.
    pub dynamically_stable: Option<bool>,
}

/// Where everything is, and the air there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct State {
    /// Geometric altitude of the balloon, m.
    pub balloon_altitude_m: f64,
    /// Geometric altitude of the sail's centre of mass, m.
    pub sail_altitude_m: f64,
    /// Geometric altitude of the tether point, m.
    pub tether_point_altitude_m: f64,
    /// Balloon mass (given, or the one that floats at `float_altitude_m`), kg.
    pub balloon_mass_kg: f64,
    /// Balloon volume, m³.
    pub balloon_volume_m3: f64,
    /// Dynamic pressure at the sail, Pa.
    pub dynamic_pressure_pa: f64,
    /// Sail speed relative to its air, m/s.
    pub airspeed_mps: f64,
    /// Angle from the vertical of the line from the balloon to the sail (a cable's chord), degrees.
    pub tether_inclination_deg: f64,
    /// Horizontal offset of the tether point from the balloon, O frame [along wind, cross wind], m.
    pub sail_offset_m: [f64; 2],
    /// ρ·V·c_ref/μ at the sail.
    pub chord_reynolds_number: f64,
    /// Mach number of the sail's airspeed at its altitude.
    pub mach: f64,
    /// Wind at the balloon [east, north], m/s.
    pub wind_at_balloon_mps: [f64; 2],
    /// Wind at the sail [east, north], m/s.
    pub wind_at_sail_mps: [f64; 2],
}

/// The aerodynamics at the trim.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Aero {
    /// Coefficients of the lattice about its reference point (the derivative model: about the CM, all drag in CD).
    pub coefficients: Coefficients,
    /// The lattice's exact derivatives at the trim (null for the derivative model).
    #[serde(default)]
    pub derivatives: Option<AeroDerivatives>,
    /// (CL² + CY²)/(π·AR·CDi) from the Trefftz plane; null for the derivative model or without induced drag.
    pub span_efficiency: Option<f64>,
    /// Largest section cl (VLM) or CL (derivative model).
    pub max_section_cl: f64,
    /// Smallest (most negative) section cl (VLM) or CL (derivative model).
    pub min_section_cl: f64,
    /// The area the coefficients refer to, m².
    pub reference_area_m2: f64,
    /// The span loading at the trim, one entry per strip (empty for the derivative model).
    pub strips: Vec<Strip>,
}

/// One point of the tether's shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct TetherPoint {
    /// Geometric altitude, m.
    pub altitude_m: f64,
    /// Horizontal offset from the balloon along the wind (O frame x), m.
    pub along_wind_offset_m: f64,
    /// Horizontal offset from the balloon across the wind (O frame z), m.
    pub cross_wind_offset_m: f64,
}

/// The tether with mass and drag (present when the line has either).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct TetherReport {
    /// The line's force on the balloon, O frame [along wind, up, cross wind], N.
    pub top_tension_n: [f64; 3],
    /// Magnitude of the line's force on the balloon, N.
    pub top_tension_magnitude_n: f64,
    /// The line's pull on the sail, O frame [along wind, up, cross wind], N.
    pub bottom_tension_n: [f64; 3],
    /// Magnitude of the line's pull on the sail, N.
    pub bottom_tension_magnitude_n: f64,
    /// The line's weight, N.
    pub weight_n: f64,
    /// Magnitude of the air's total force on the line, N.
    pub drag_n: f64,
    /// The air's total force on the line, O frame [along wind, up, cross wind], N.
    pub drag_vector_n: [f64; 3],
    /// Angle of the line from the vertical at the balloon, degrees.
    pub top_inclination_deg: f64,
    /// Angle of the line from the vertical at the sail, degrees.
    pub bottom_inclination_deg: f64,
    /// Eleven points from the sail up to the balloon.
    pub shape: Vec<TetherPoint>,
    /// Guidance of the same request with a massless, dragless line minus this one, N (with `tether.compare_massless`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guidance_lost_n: Option<f64>,
}

/// Feasibility flags.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Flags {
    /// |CL| above the sail's `cl_max`.
    pub stall: bool,
    /// A strip's |cl| above `section_cl_max` (either sign).
    pub section_stall: bool,
    /// |δe| beyond `elevator_limit_deg`.
    pub elevator_saturated: bool,
    /// An altitude outside the wind table (the wind there was held).
    pub outside_wind_table: bool,
    /// Always false in an answer: a slack tether is no equilibrium (kept for compatibility).
    pub slack_tether: bool,
}

/// Why the solver stopped (an answer always has `converged`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StopReasonName {
    Converged,
    MaxIterations,
    /// The line search found no step that lowers the residual.
    Stalled,
    /// The iterate left the domain and could not be brought back.
    Diverged,
    /// The Jacobian is singular: no Newton direction.
    SingularJacobian,
    DeadlineExceeded,
}

impl From<StopReason> for StopReasonName {
    fn from(r: StopReason) -> Self {
        match r {
            StopReason::Converged => StopReasonName::Converged,
            StopReason::MaxIterations => StopReasonName::MaxIterations,
            StopReason::Stalled => StopReasonName::Stalled,
            StopReason::Diverged => StopReasonName::Diverged,
            StopReason::SingularJacobian => StopReasonName::SingularJacobian,
            // A stopped solve is answered as a deadline before any report
            // is made; a cancelled one has nobody to answer.
            StopReason::Stopped(_) => StopReasonName::DeadlineExceeded,
        }
    }
}

/// How the solve went.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SolverReport {
    /// True in every answer.
    pub converged: bool,
    /// Newton iterations of the final solve.
    pub iterations: usize,
    /// Largest scaled residual (≤ the tolerance, at most 1e-9).
    pub residual_norm: f64,
    /// Why the solver stopped: `converged` in every answer.
    pub reason: StopReasonName,
    /// Continuation steps used (0: the direct solve converged).
    pub continuation_steps: usize,
    /// Residual evaluations (each one aerodynamic evaluation).
    pub evaluations: usize,
}

/// What stops the drift growing at the best setting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum BindingConstraint {
    /// An interior maximum of the drift.
    None,
    /// The sail's CL reaches `cl_max`.
    ClMax,
    /// A strip's section cl reaches `section_cl_max`.
    SectionClMax,
    /// The elevator reaches its limit.
    ElevatorLimit,
    /// The tether would go slack.
    TautTether,
    /// The end of the searched range, or of the part of it where the solver converges.
    ControlRange,
}

/// The control setting that maximizes the cross-wind drift.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Optimum {
    /// The control searched.
    pub variable: ControlVariable,
    /// The best setting: CL, or degrees for `alpha` and `elevator`.
    pub value: f64,
    /// What stops the drift growing.
    pub binding_constraint: BindingConstraint,
    /// Equilibrium solves the search spent.
    pub solves: usize,
}

fn o3(v: sailtrim_physics::Vec3) -> [f64; 3] {
    v.into()
}

impl From<&Analysis> for AnalysisResponse {
    fn from(a: &Analysis) -> AnalysisResponse {
        AnalysisResponse {
            trim: (&a.trim).into(),
            guidance: (&a.guidance).into(),
            drift: Drift {
                cross_wind_mps: a.drift.cross_wind_mps,
                along_wind_mps: a.drift.along_wind_mps,
                ground_velocity_east_mps: a.drift.ground_velocity_mps.x,
                ground_velocity_north_mps: a.drift.ground_velocity_mps.y,
            },
            stability: Stability {
                dynamically_stable: a
                    .dynamics
                    .as_ref()
                    .and_then(|d| d.modes.as_ref().ok())
                    .map(|m| m.dynamically_stable),
                ..stability(&a.stability)
            },
            state: (&a.state).into(),
            aero: (&a.aero).into(),
            flags: (&a.equilibrium.flags).into(),
            solver: SolverReport {
                converged: a.equilibrium.solver.converged,
                iterations: a.equilibrium.solver.iterations,
                residual_norm: a.equilibrium.solver.residual_norm,
                reason: a.equilibrium.solver.reason.into(),
                continuation_steps: a.equilibrium.solver.continuation_steps,
                evaluations: a.equilibrium.solver.evaluations,
            },
            tether: a.tether.as_ref().map(TetherReport::from),
            optimum: a.optimum.as_ref().map(Optimum::from),
            dynamics: a.dynamics.as_ref().map(Dynamics::from),
            warnings: Vec::new(),
            wind_source: None,
        }
    }
}

impl From<&physics::Trim> for Trim {
    fn from(t: &physics::Trim) -> Trim {
        Trim {
            alpha_deg: t.alpha_rad.to_degrees(),
            beta_deg: t.beta_rad.to_degrees(),
            elevator_deg: t.elevator_rad.to_degrees(),
            theta_x_deg: t.theta_rad[0].to_degrees(),
            theta_y_deg: t.theta_rad[1].to_degrees(),
            theta_z_deg: t.theta_rad[2].to_degrees(),
            psi_deg: t.psi_rad.to_degrees(),
            CL: t.cl,
            CD: t.cd,
        }
    }
}

impl From<&physics::Guidance> for Guidance {
    fn from(g: &physics::Guidance) -> Guidance {
        Guidance {
            cross_wind_force_n: g.cross_wind_force_n,
            along_wind_force_n: g.along_wind_force_n,
            tether_tension_n: g.tether_tension_n,
            tether_force_on_balloon_n: o3(g.force_on_balloon_o_n),
            side: match g.side {
                physics::Side::Right => Side::Right,
                physics::Side::Left => Side::Left,
                physics::Side::None => Side::None,
            },
        }
    }
}

fn stability(s: &sailtrim_physics::equilibrium::stability::Stability) -> Stability {
    Stability {
        static_margin: s.static_margin,
        closed_form_static_margin: s.closed_form_static_margin,
        cm_alpha_per_rad: s.cm_alpha_per_rad,
        cl_alpha_per_rad: s.cl_alpha_per_rad,
        neutral_point_x_m: s.neutral_point_x_m,
        effective_pivot_x_m: s.effective_pivot_x_m,
        lift_arm_m: s.lift_arm_m,
        mass_arm_m: s.mass_arm_m,
        // nalgebra's array form is by columns: transposed, the rows are moments.
        stiffness_nm_per_rad: s.stiffness_nm_per_rad.transpose().into(),
        stiffness_eigenvalues: s
            .stiffness_eigenvalues
            .iter()
            .map(|c| [c.re, c.im])
            .collect(),
        stable: s.stable,
        dynamically_stable: None,
    }
}

impl From<&physics::StateReport> for State {
    fn from(s: &physics::StateReport) -> State {
        State {
            balloon_altitude_m: s.balloon_altitude_m,
            sail_altitude_m: s.sail_altitude_m,
            tether_point_altitude_m: s.tether_point_altitude_m,
            balloon_mass_kg: s.balloon_mass_kg,
            balloon_volume_m3: s.balloon_volume_m3,
            dynamic_pressure_pa: s.dynamic_pressure_pa,
            airspeed_mps: s.airspeed_mps,
            tether_inclination_deg: s.tether_inclination_rad.to_degrees(),
            sail_offset_m: s.sail_offset_o_m.into(),
            chord_reynolds_number: s.chord_reynolds_number,
            mach: s.mach,
            wind_at_balloon_mps: s.wind_at_balloon_mps.into(),
            wind_at_sail_mps: s.wind_at_sail_mps.into(),
        }
    }
}

impl From<&physics::AeroReport> for Aero {
    fn from(a: &physics::AeroReport) -> Aero {
        Aero {
            coefficients: (&a.coefficients).into(),
            derivatives: a
                .derivatives
                .as_ref()
                .map(|d| AeroDerivatives::new(d, &a.controls)),
            span_efficiency: a.span_efficiency,
            max_section_cl: a.max_section_cl,
            min_section_cl: a.min_section_cl,
            reference_area_m2: a.reference_area_m2,
            strips: a.strips.iter().map(Strip::from).collect(),
        }
    }
}

impl From<&PhysicsFlags> for Flags {
    fn from(f: &PhysicsFlags) -> Flags {
        Flags {
            stall: f.stall,
            section_stall: f.section_stall,
            elevator_saturated: f.elevator_saturated,
            outside_wind_table: f.outside_wind_table,
            slack_tether: false,
        }
    }
}

impl From<&physics::TetherReport> for TetherReport {
    fn from(t: &physics::TetherReport) -> TetherReport {
        TetherReport {
            top_tension_n: o3(t.top_tension_o_n),
            top_tension_magnitude_n: t.top_tension_o_n.norm(),
            bottom_tension_n: o3(t.bottom_tension_o_n),
            bottom_tension_magnitude_n: t.bottom_tension_o_n.norm(),
            weight_n: t.weight_n,
            drag_n: t.drag_o_n.norm(),
            drag_vector_n: o3(t.drag_o_n),
            top_inclination_deg: t.top_inclination_rad.to_degrees(),
            bottom_inclination_deg: t.bottom_inclination_rad.to_degrees(),
            shape: t
                .shape
                .iter()
                .map(|p| TetherPoint {
                    altitude_m: p.altitude_m,
                    along_wind_offset_m: p.along_wind_offset_m,
                    cross_wind_offset_m: p.cross_wind_offset_m,
                })
                .collect(),
            guidance_lost_n: t.guidance_lost_n,
        }
    }
}

impl From<&OptimumReport> for Optimum {
    fn from(o: &OptimumReport) -> Optimum {
        Optimum {
            variable: match o.variable {
                PhysicsVariable::LiftCoefficient => ControlVariable::Cl,
                PhysicsVariable::Alpha => ControlVariable::Alpha,
                PhysicsVariable::Elevator => ControlVariable::Elevator,
            },
            value: match o.control {
                PhysicsMode::LiftCoefficient(c) => c,
                PhysicsMode::Alpha(a) | PhysicsMode::Elevator(a) => a.to_degrees(),
            },
            binding_constraint: match o.binding {
                Binding::None => BindingConstraint::None,
                Binding::CLMax => BindingConstraint::ClMax,
                Binding::SectionClMax => BindingConstraint::SectionClMax,
                Binding::ElevatorLimit => BindingConstraint::ElevatorLimit,
                Binding::TautTether => BindingConstraint::TautTether,
                Binding::ControlRange => BindingConstraint::ControlRange,
            },
            solves: o.solves,
        }
    }
}

/// The closed forms of an analysis, when asked for and when they have an answer.
pub fn closed_form(a: &Analysis) -> Option<EstimateResponse> {
    a.closed_form
        .as_ref()
        .and_then(|c| c.as_ref().ok())
        .map(EstimateResponse::from)
}
