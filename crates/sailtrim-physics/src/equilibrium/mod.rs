//! The steady state of balloon + tether + sail (physics.md §4–§6): eleven
//! unknowns — sail attitude (θx, θy, θz), elevator δe, sail altitude h_S,
//! tether force on the balloon T (east, north, up), the balloon's drift
//! relative to its air (east, north) and its altitude h_B — and eleven
//! equations: sail forces (3) and moments about the centre of mass (3),
//! balloon forces (3), the straight massless tether (1), and the control (1).
//!
//! Solved by damped Newton on scaled variables in a fixed east–north–up
//! frame (see [`crate::frames`]); the aerodynamics at every iterate come from
//! the factored lattice by superposition (no refactorization) or from a
//! caller's derivatives.

mod aero;
pub mod avl_st;
mod input;
mod newton;
pub mod optimum;
pub mod stability;
mod state;
mod validate;

pub use aero::{AeroLoads, DerivativeAxes, DerivativeModel, LatticeAero, SailAero};
pub use input::{Input, InvalidInput, Issue};
pub use newton::{SolverOptions, SolverReport, StopReason};
pub use state::{State, UNKNOWNS};
pub use validate::{Inputs, MAX_ALPHA_RAD, MAX_ELEVATOR_LIMIT_RAD};

use crate::atmosphere::{AtmosphereError, GravityModel, us76};
use crate::balloon::Balloon;
use crate::vector::Vec3;
use crate::vlm::VlmError;
use crate::wind::WindProfile;

/// The sail as a rigid body. Points in geometry axes (x aft, y from the
/// tether end to the tip, z normal), m.
#[derive(Debug, Clone, PartialEq)]
pub struct SailBody {
    pub mass_kg: f64,
    pub center_of_mass_m: Vec3,
    pub tether_point_m: Vec3,
    /// Lift coefficient above which the sail stalls.
    pub cl_max: f64,
    /// Section lift coefficient above which a strip stalls.
    pub section_cl_max: f64,
    /// Largest elevator deflection either way, rad.
    pub elevator_limit_rad: f64,
}

/// The balloon's mass, or where it should float.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BalloonMass {
    /// Balloon + gondola + lift gas (sail excluded), kg.
    Given(f64),
    /// The mass that floats at this altitude (m) with the sail hanging at zero lift.
    FloatAltitude(f64),
}

/// The balloon: a constant-volume sphere with constant drag coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BalloonSpec {
    pub mass: BalloonMass,
    pub volume_m3: f64,
    pub drag_coefficient: f64,
}

/// The operating point the caller fixes (the eleventh equation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ControlMode {
    /// Angle of attack α of the lattice, rad.
    Alpha(f64),
    /// Lift coefficient CL.
    LiftCoefficient(f64),
    /// Elevator deflection, rad: the sail finds its own α.
    Elevator(f64),
}

/// A complete design candidate.
#[derive(Debug, Clone)]
pub struct Problem {
    pub sail: SailBody,
    pub aero: SailAero,
    pub balloon: BalloonSpec,
    pub tether_length_m: f64,
    /// The tether's mass and drag; `None` (or a line with neither) is the
    /// thesis's straight, massless tether.
    pub cable: Option<crate::tether::Cable>,
    pub wind: WindProfile,
    pub control: ControlMode,
    pub gravity: GravityModel,
}

/// Why no equilibrium is returned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    /// The problem breaks a rule (see [`Problem::validate`]).
    #[error(transparent)]
    Invalid(#[from] InvalidInput),
    #[error("the balloon cannot float: {0}")]
    NoFloat(FloatFailure),
    #[error("atmosphere: {0}")]
    Atmosphere(#[from] AtmosphereError),
    #[error(
        "the equilibrium solver did not converge ({reason}): largest scaled residual {residual_norm:e} after {iterations} iterations"
    )]
    NotConverged {
        reason: StopReason,
        iterations: usize,
        residual_norm: f64,
        /// The scaled residuals at the last iterate, in the order of [`UNKNOWNS`].
        residuals: [f64; 11],
    },
    #[error(
        "the tether would have to push (vertical pull on the balloon {vertical_pull_n:.3} N): the lift asked for exceeds what a taut tether can balance"
    )]
    SlackTether { vertical_pull_n: f64 },
    #[error("the sail would fly above the balloon")]
    SailAboveBalloon,
    #[error("the aerodynamic model failed: {0}")]
    Aero(#[from] VlmError),
    #[error("an iterate of the solver is not finite")]
    NonFiniteIterate,
    #[error("the sail meets no relative wind: the wind is the same at the sail and at the balloon")]
    NoRelativeWind,
    #[error("the eigenvalues of the attitude stiffness did not converge")]
    EigenvaluesNotConverged,
    /// A converged trim outside the range the aerodynamic model holds in.
    #[error(
        "the trim needs {quantity} = {value_deg:.1}°, outside the ±{limit_deg:.0}° in which the aerodynamic model holds"
    )]
    OutsideModelRange {
        quantity: &'static str,
        value_deg: f64,
        limit_deg: f64,
    },
    /// No setting of the searched control gives a feasible equilibrium.
    #[error("{reason}")]
    NoFeasibleSetting { reason: String },
    /// The request's budget ended the solve.
    #[error("{reason} after {iterations} iterations of the solve")]
    Stopped {
        reason: crate::budget::Stopped,
        iterations: usize,
    },
}

/// Why the balloon has no float altitude.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum FloatFailure {
    #[error("the balloon's {volume_m3:.0} m³ cannot carry the sail at {altitude_m:.0} m")]
    CannotCarry { volume_m3: f64, altitude_m: f64 },
    #[error("it sinks even at {altitude_m:.0} m, where the sail would touch the ground")]
    Sinks { altitude_m: f64 },
    #[error("it would rise above 86 km, the top of the standard atmosphere")]
    Rises,
}

/// Feasibility flags of a converged state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Flags {
    /// CL above the sail's CL_max.
    pub stall: bool,
    /// A strip's |cl| above the section cl_max (either side).
    pub section_stall: bool,
    /// |δe| beyond the elevator limit.
    pub elevator_saturated: bool,
    /// An altitude outside the wind table (the wind there was held).
    pub outside_wind_table: bool,
}

/// A converged equilibrium.
#[derive(Debug, Clone)]
pub struct Equilibrium {
    pub state: State,
    pub balloon_mass_kg: f64,
    pub flags: Flags,
    pub solver: SolverReport,
}

impl Problem {
    /// Balloon mass, kg: given, or what floats at the float altitude with
    /// the sail hanging straight below at zero lift.
    pub fn balloon_mass_kg(&self) -> Result<f64, EquilibriumError> {
        match self.balloon.mass {
            BalloonMass::Given(m) => Ok(m),
            BalloonMass::FloatAltitude(h) => {
                let g = &self.gravity;
                let hang = (self.sail.center_of_mass_m - self.sail.tether_point_m).norm();
                let h_sail = h - self.tether_length_m - hang;
                let load = self.sail.mass_kg * g.gravity_mps2(h_sail);
                let m = us76(h)?.density_kg_m3 * self.balloon.volume_m3 - load / g.gravity_mps2(h);
                if m <= 0.0 {
                    return Err(EquilibriumError::NoFloat(FloatFailure::CannotCarry {
                        volume_m3: self.balloon.volume_m3,
                        altitude_m: h,
                    }));
                }
                Ok(m)
            }
        }
    }

    /// Spanwise distance from the tether point to the centre of mass, m.
    pub fn mass_arm_m(&self) -> f64 {
        (self.sail.center_of_mass_m.y - self.sail.tether_point_m.y).abs()
    }

    /// Spanwise distance from the tether point to the planform's centre of
    /// area, m: the centre of lift of the closed forms and the solver's start.
    /// The derivative model has no planform: the line of action of the lift
    /// that α adds, from its own roll and yaw moments (half its reference
    /// span if α adds no lift).
    pub fn planform_lift_arm_m(&self) -> f64 {
        let y_t = self.sail.tether_point_m.y;
        match self.aero.lattice() {
            Some(l) => {
                let (moment, area) = l.strips.iter().fold((0.0, 0.0), |(m, a), s| {
                    (
                        m + s.area_m2 * (s.quarter_chord_m().y - y_t).abs(),
                        a + s.area_m2,
                    )
                });
                moment / area
            }
            None => match &self.aero {
                SailAero::Derivatives(d) => {
                    d.lift_increment_offset_m().map_or(0.5 * d.span_m, |y| {
                        (self.sail.center_of_mass_m.y + y - y_t).abs()
                    })
                }
                SailAero::Lattice(_) => 0.5 * self.aero.reference().2,
            },
        }
    }

    /// The balloon as a body of `mass_kg` (see [`crate::balloon`]).
    pub(crate) fn balloon_body(&self, mass_kg: f64) -> Balloon {
        Balloon {
            mass_kg,
            volume_m3: self.balloon.volume_m3,
            drag_coefficient: self.balloon.drag_coefficient,
        }
    }

    /// Altitude, m, where a balloon of `balloon_mass_kg` floats carrying `load_n` downwards.
    pub fn float_altitude_m(
        &self,
        balloon_mass_kg: f64,
        load_n: f64,
    ) -> Result<f64, EquilibriumError> {
        newton::float_altitude(self, balloon_mass_kg, load_n)
    }

    /// Solves for the equilibrium.
    pub fn solve(&self, options: &SolverOptions) -> Result<Equilibrium, EquilibriumError> {
        self.validate()?;
        newton::solve(self, options, None)
    }

    /// Solves starting from a neighbouring state (continuation along a
    /// sweep), falling back to the cold start when Newton fails from there.
    pub fn solve_from(
        &self,
        options: &SolverOptions,
        previous: &State,
    ) -> Result<Equilibrium, EquilibriumError> {
        self.validate()?;
        newton::solve(self, options, Some(previous))
    }
}
