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
mod newton;
pub mod optimum;
pub mod stability;
mod state;

pub use aero::{AeroLoads, DerivativeAxes, DerivativeModel, LatticeAero, SailAero};
pub use newton::{SolverOptions, SolverReport, StopReason};
pub use state::{State, UNKNOWNS};

use crate::atmosphere::{AtmosphereError, GravityModel, us76};
use crate::balloon::Balloon;
use crate::vector::Vec3;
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
    #[error("{field}: {reason}")]
    Invalid { field: &'static str, reason: String },
    #[error("the balloon cannot float: {0}")]
    NoFloat(String),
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
        residuals: Vec<f64>,
    },
    #[error(
        "the tether would have to push (vertical pull on the balloon {vertical_pull_n:.3} N): the lift asked for exceeds what a taut tether can balance"
    )]
    SlackTether { vertical_pull_n: f64 },
    #[error("the sail would fly above the balloon")]
    SailAboveBalloon,
    #[error("the aerodynamic model failed: {0}")]
    Aero(String),
    #[error("the sail meets no relative wind: the wind is the same at the sail and at the balloon")]
    NoRelativeWind,
    #[error("the eigenvalues of the attitude stiffness did not converge")]
    EigenvaluesNotConverged,
    #[error("the solve ran past its deadline after {iterations} iterations")]
    DeadlineExceeded { iterations: usize },
}

/// Feasibility flags of a converged state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Flags {
    /// CL above the sail's CL_max.
    pub stall: bool,
    /// A strip's cl above the section cl_max.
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
    /// Checks the inputs the solver relies on.
    pub fn validate(&self) -> Result<(), EquilibriumError> {
        let positive = |field: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(EquilibriumError::Invalid {
                    field,
                    reason: format!("must be a positive number, got {v}"),
                })
            }
        };
        positive("sail.mass_kg", self.sail.mass_kg)?;
        positive("sail.cl_max", self.sail.cl_max)?;
        positive("sail.section_cl_max", self.sail.section_cl_max)?;
        positive("sail.elevator_limit_deg", self.sail.elevator_limit_rad)?;
        positive("balloon.volume_m3", self.balloon.volume_m3)?;
        positive("balloon.drag_coefficient", self.balloon.drag_coefficient)?;
        positive("tether.length_m", self.tether_length_m)?;
        if self.tether_length_m > 80_000.0 {
            return Err(EquilibriumError::Invalid {
                field: "tether.length_m",
                reason: "must be shorter than the 86 km atmosphere".into(),
            });
        }
        for (field, v) in [
            ("sail.center_of_mass_m", self.sail.center_of_mass_m),
            ("sail.tether_point_m", self.sail.tether_point_m),
        ] {
            if !crate::vector::is_finite(&v) {
                return Err(EquilibriumError::Invalid {
                    field,
                    reason: "must be finite".into(),
                });
            }
        }
        if (self.sail.center_of_mass_m - self.sail.tether_point_m).norm() < 1e-6 {
            return Err(EquilibriumError::Invalid {
                field: "sail.center_of_mass_m",
                reason: "must differ from the tether point: a sail hung at its centre of mass has no attitude".into(),
            });
        }
        match self.balloon.mass {
            BalloonMass::Given(m) => positive("balloon.mass_kg", m)?,
            BalloonMass::FloatAltitude(h) => {
                us76(h).map_err(|e| EquilibriumError::Invalid {
                    field: "balloon.float_altitude_m",
                    reason: e.to_string(),
                })?;
                if h - self.tether_length_m < 0.0 {
                    return Err(EquilibriumError::Invalid {
                        field: "balloon.float_altitude_m",
                        reason: format!(
                            "the sail would hang {:.0} m below sea level on a {:.0} m tether",
                            self.tether_length_m - h,
                            self.tether_length_m
                        ),
                    });
                }
            }
        }
        let cmd = match self.control {
            ControlMode::Alpha(a) => a,
            ControlMode::LiftCoefficient(c) => c,
            ControlMode::Elevator(d) => d,
        };
        if !cmd.is_finite() {
            return Err(EquilibriumError::Invalid {
                field: "control.value",
                reason: "must be a finite number".into(),
            });
        }
        match self.control {
            ControlMode::Alpha(a) if a.abs() > 30f64.to_radians() => Err(EquilibriumError::Invalid {
                field: "control.value",
                reason: format!("an angle of attack within ±30° is expected, got {:.3}°", a.to_degrees()),
            }),
            ControlMode::LiftCoefficient(c) if c > self.sail.cl_max || c < -self.sail.cl_max => {
                Err(EquilibriumError::Invalid {
                    field: "control.value",
                    reason: format!(
                        "CL = {c} is unreachable: beyond the sail's CL_max of ±{}",
                        self.sail.cl_max
                    ),
                })
            }
            ControlMode::Elevator(d) if d.abs() > self.sail.elevator_limit_rad => Err(EquilibriumError::Invalid {
                field: "control.value",
                reason: format!(
                    "an elevator deflection within the limit of ±{:.2}° is expected, got {:.3}°",
                    self.sail.elevator_limit_rad.to_degrees(),
                    d.to_degrees()
                ),
            }),
            ControlMode::Alpha(_) | ControlMode::LiftCoefficient(_) if !self.aero.has_elevator() => {
                Err(EquilibriumError::Invalid {
                    field: "control.mode",
                    reason: "a sail without an elevator trims itself: use the `elevator` mode with value 0".into(),
                })
            }
            _ => Ok(()),
        }
    }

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
                    return Err(EquilibriumError::NoFloat(format!(
                        "the balloon's {:.0} m³ cannot carry the sail at {h:.0} m",
                        self.balloon.volume_m3
                    )));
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
