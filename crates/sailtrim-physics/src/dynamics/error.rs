//! Why the dynamics returns no modes or trajectory, typed so that an edge
//! can answer each kind on its own terms without reading text:
//!
//! - an input is to blame: one of the problem's ([`DynamicsError::Input`],
//!   named by an [`Input`](crate::equilibrium::Input)) or one of the
//!   dynamics' own ([`DynamicsError::Invalid`], named by a
//!   [`DynamicsInput`]);
//! - the design has no dynamic model about its trim (a *model failure*:
//!   [`DynamicsError::is_model_failure`]) — a singular inertia tensor, a trim
//!   that is not an equilibrium of the equations of motion, no relative
//!   wind, the aerodynamics or the cable law failing at the trim, the
//!   eigenvalues not converging, the free-flight trim not converging;
//! - a simulation's motion left the model's coordinates ([`Chart`]) or the
//!   atmosphere, or ran out of its budget.
//!
//! The variants carry data, never wire spellings: the edge names them.

use std::fmt;

use super::cable::CableLawError;
use super::inertia::InertiaError;
use crate::atmosphere::AtmosphereError;
use crate::equilibrium::InvalidInput;
use crate::vlm::VlmError;

/// One input of the dynamics beyond the problem's own: the model's options,
/// the free-flight condition and the simulation's request.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DynamicsInput {
    /// [`super::DynamicsOptions::balloon_added_mass_coefficient`].
    BalloonAddedMassCoefficient,
    /// [`super::SimulationInput::duration_s`].
    SimulationDuration,
    /// [`super::SimulationInput::time_step_s`] (also when the step count
    /// exceeds its cap).
    SimulationTimeStep,
    /// [`super::SimulationInput::output_interval_s`].
    SimulationOutputInterval,
    /// Sample `.0` of the gust profile.
    GustSample(usize),
    /// The perturbation's offset of the named state (the physics' name).
    PerturbationState(String),
    /// The mode a perturbation starts along.
    PerturbationMode,
    /// The amplitude of a perturbation along a mode.
    PerturbationAmplitude,
    /// [`super::FreeFlightCondition::airspeed_mps`].
    FreeFlightAirspeed,
    /// [`super::FreeFlightCondition::density_kg_m3`].
    FreeFlightDensity,
    /// [`super::FreeFlightCondition::gravity_mps2`].
    FreeFlightGravity,
}

impl fmt::Display for DynamicsInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsInput::BalloonAddedMassCoefficient => {
                write!(f, "balloon added-mass coefficient")
            }
            DynamicsInput::SimulationDuration => write!(f, "duration"),
            DynamicsInput::SimulationTimeStep => write!(f, "time step"),
            DynamicsInput::SimulationOutputInterval => write!(f, "output interval"),
            DynamicsInput::GustSample(i) => write!(f, "gust sample {i}"),
            DynamicsInput::PerturbationState(name) => write!(f, "perturbation of \"{name}\""),
            DynamicsInput::PerturbationMode => write!(f, "perturbation mode"),
            DynamicsInput::PerturbationAmplitude => write!(f, "perturbation amplitude"),
            DynamicsInput::FreeFlightAirspeed => write!(f, "free-flight airspeed"),
            DynamicsInput::FreeFlightDensity => write!(f, "free-flight density"),
            DynamicsInput::FreeFlightGravity => write!(f, "free-flight gravity"),
        }
    }
}

/// A dynamics input that breaks a rule: which, and what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{input}: {message}")]
pub struct InvalidDynamicsInput {
    pub input: DynamicsInput,
    pub message: String,
}

impl InvalidDynamicsInput {
    pub fn new(input: DynamicsInput, message: impl Into<String>) -> InvalidDynamicsInput {
        InvalidDynamicsInput {
            input,
            message: message.into(),
        }
    }
}

/// The coordinates a motion left (the state's chart holds only near the trim).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Chart {
    /// The tether swung more than 87° from its trim direction.
    TetherSwung,
    /// The sail turned more than 170° from its trim attitude.
    SailTurned,
    /// The cable's chord shortened to less than half its trim length.
    ChordShortened,
    /// A state was not finite.
    NotFinite,
}

impl fmt::Display for Chart {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Chart::TetherSwung => "the tether swung more than 87° from its trim direction",
            Chart::SailTurned => "the sail turned more than 170° from its trim attitude",
            Chart::ChordShortened => {
                "the cable's chord shortened to less than half its trim length"
            }
            Chart::NotFinite => "the state is not finite",
        })
    }
}

/// Why no modes or trajectory are returned (see the module docs).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// An input of the problem breaks a rule (the inertia, the mass file:
    /// see [`super::resolve_inertia`]).
    #[error(transparent)]
    Input(InvalidInput),
    /// An input of the dynamics breaks a rule.
    #[error(transparent)]
    Invalid(#[from] InvalidDynamicsInput),
    /// Mass properties given straight to [`super::free_flight_modes`] are
    /// not a body's.
    #[error("inertia: {0}")]
    Inertia(#[from] InertiaError),
    /// A model failure: the inertia tensor has no inverse.
    #[error("the sail's inertia tensor is singular")]
    SingularInertia,
    /// The air was asked outside the standard atmosphere.
    #[error("atmosphere: {0}")]
    Atmosphere(#[from] AtmosphereError),
    /// A model failure: the aerodynamic model failed at a condition about
    /// the trim.
    #[error("the aerodynamic model failed: {0}")]
    Aero(#[from] VlmError),
    /// A model failure: the quasi-static law of the line has no stiffness.
    #[error("the tether's cable: {0}")]
    Cable(#[from] CableLawError),
    /// A model failure: the operating point is not an equilibrium of the
    /// dynamics.
    #[error(
        "the operating point is not an equilibrium of the dynamics: residual acceleration {residual_mps2:e} m/s²"
    )]
    NotAnEquilibrium { residual_mps2: f64 },
    /// A model failure: the sail meets no relative wind.
    #[error("the sail meets no relative wind")]
    NoAirspeed,
    /// A model failure: the eigenvalues of the state matrix did not converge.
    #[error("the eigenvalues of the state matrix did not converge")]
    EigenvaluesNotConverged,
    /// A model failure: the free-flight (level-flight) trim did not converge.
    #[error("the level-flight trim did not converge (residual {residual:e})")]
    TrimFailed { residual: f64 },
    /// A simulation's motion left the model's coordinates (at `time_s`
    /// when a simulation was running).
    #[error("the motion left the model's coordinates: {chart}{}", at(.time_s))]
    LeftChart { chart: Chart, time_s: Option<f64> },
    /// The request's budget ended the work (at `time_s` of the simulation).
    #[error("{reason} at t = {time_s:.3} s of the simulation")]
    Stopped {
        reason: crate::budget::Stopped,
        time_s: f64,
    },
    /// The caller handed [`super::Dynamics::derivative`] a state of the
    /// wrong size (a program error, not an input's).
    #[error("{given} values for {expected} states")]
    StateLength { given: usize, expected: usize },
}

fn at(time_s: &Option<f64>) -> String {
    time_s.map_or(String::new(), |t| format!(" at t = {t:.3} s"))
}

impl DynamicsError {
    /// Whether the design has no dynamic model about its trim (no input of
    /// the request is wrong, and the equilibrium stands).
    pub fn is_model_failure(&self) -> bool {
        match self {
            DynamicsError::SingularInertia
            | DynamicsError::Aero(_)
            | DynamicsError::Cable(_)
            | DynamicsError::NotAnEquilibrium { .. }
            | DynamicsError::NoAirspeed
            | DynamicsError::EigenvaluesNotConverged
            | DynamicsError::TrimFailed { .. } => true,
            DynamicsError::Input(_)
            | DynamicsError::Invalid(_)
            | DynamicsError::Inertia(_)
            | DynamicsError::Atmosphere(_)
            | DynamicsError::LeftChart { .. }
            | DynamicsError::Stopped { .. }
            | DynamicsError::StateLength { .. } => false,
        }
    }

    pub(crate) fn left_chart(chart: Chart) -> DynamicsError {
        DynamicsError::LeftChart {
            chart,
            time_s: None,
        }
    }
}
