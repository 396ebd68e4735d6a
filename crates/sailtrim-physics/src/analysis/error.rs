//! Why an analysis gives no answer, in three classes that every caller maps
//! the same way: the input breaks a rule (with where), the candidate has no
//! physical equilibrium (with why and the solver's diagnostics), or the
//! deadline passed.

use crate::equilibrium::{EquilibriumError, InvalidInput, StopReason, UNKNOWNS};

/// Why no equilibrium: a closed set, each with its own diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoEquilibriumReason {
    /// Newton stopped without converging, for this reason.
    NotConverged(StopReason),
    SlackTether,
    SailAboveBalloon,
    NoRelativeWind,
    /// The balloon has no float altitude for the load it carries.
    BalloonCannotFloat,
    /// An iterate or the trim left the standard atmosphere.
    OutsideAtmosphere,
    /// The trim lies outside the range the aerodynamic model holds in.
    OutsideModelRange,
    /// No setting of the searched control is feasible.
    NoFeasibleSetting,
    /// The aerodynamic model failed (e.g. a singular lattice at a condition).
    Aerodynamics,
    NonFiniteIterate,
    EigenvaluesNotConverged,
    /// The closed forms have no answer (e.g. no moment equilibrium in 2-D).
    ClosedForm,
}

/// No physical equilibrium, with what the solver knows of why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct NoEquilibrium {
    pub reason: NoEquilibriumReason,
    pub message: String,
    /// Newton iterations, when Newton ran.
    pub iterations: Option<usize>,
    /// Largest scaled residual at the last iterate, when finite.
    pub residual_norm: Option<f64>,
    /// The scaled residuals at the last iterate, by equation name (the
    /// names of [`RESIDUALS`]); a residual that is not finite is left out.
    pub residuals: Vec<(&'static str, f64)>,
    /// For a slack tether: the vertical pull on the balloon, N (≤ 0).
    pub vertical_pull_n: Option<f64>,
}

/// Names of the eleven equations, in the order of the residuals and of
/// [`UNKNOWNS`].
pub const RESIDUALS: [&str; 11] = [
    "sail_force_x",
    "sail_force_y",
    "sail_force_z",
    "sail_moment_x",
    "sail_moment_y",
    "sail_moment_z",
    "balloon_force_east",
    "balloon_force_north",
    "balloon_force_up",
    "tether_geometry",
    "control",
];

const _: () = assert!(RESIDUALS.len() == UNKNOWNS.len());

impl NoEquilibrium {
    pub(crate) fn new(reason: NoEquilibriumReason, message: impl Into<String>) -> NoEquilibrium {
        NoEquilibrium {
            reason,
            message: message.into(),
            iterations: None,
            residual_norm: None,
            residuals: Vec::new(),
            vertical_pull_n: None,
        }
    }
}

/// Why an analysis gave no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The input breaks a rule; each issue names its input.
    #[error(transparent)]
    Invalid(#[from] InvalidInput),
    #[error(transparent)]
    NoEquilibrium(#[from] NoEquilibrium),
    /// The request's budget (deadline or cancellation) ended the analysis.
    #[error(transparent)]
    Stopped(#[from] crate::budget::Stopped),
}

impl From<EquilibriumError> for AnalysisError {
    fn from(e: EquilibriumError) -> AnalysisError {
        use NoEquilibriumReason as R;
        let message = e.to_string();
        let reason = match e {
            EquilibriumError::Invalid(i) => return AnalysisError::Invalid(i),
            EquilibriumError::Stopped { reason, .. } => return AnalysisError::Stopped(reason),
            EquilibriumError::NotConverged {
                reason,
                iterations,
                residual_norm,
                residuals,
            } => {
                return AnalysisError::NoEquilibrium(NoEquilibrium {
                    iterations: Some(iterations),
                    residual_norm: residual_norm.is_finite().then_some(residual_norm),
                    residuals: RESIDUALS
                        .iter()
                        .zip(residuals)
                        .filter(|(_, v)| v.is_finite())
                        .map(|(n, v)| (*n, v))
                        .collect(),
                    ..NoEquilibrium::new(R::NotConverged(reason), message)
                });
            }
            EquilibriumError::SlackTether { vertical_pull_n } => {
                return AnalysisError::NoEquilibrium(NoEquilibrium {
                    vertical_pull_n: Some(vertical_pull_n),
                    ..NoEquilibrium::new(R::SlackTether, message)
                });
            }
            EquilibriumError::NoFloat(_) => R::BalloonCannotFloat,
            EquilibriumError::Atmosphere(_) => R::OutsideAtmosphere,
            EquilibriumError::SailAboveBalloon => R::SailAboveBalloon,
            EquilibriumError::Aero(_) => R::Aerodynamics,
            EquilibriumError::NonFiniteIterate => R::NonFiniteIterate,
            EquilibriumError::NoRelativeWind => R::NoRelativeWind,
            EquilibriumError::EigenvaluesNotConverged => R::EigenvaluesNotConverged,
            EquilibriumError::OutsideModelRange { .. } => R::OutsideModelRange,
            EquilibriumError::NoFeasibleSetting { .. } => R::NoFeasibleSetting,
        };
        AnalysisError::NoEquilibrium(NoEquilibrium::new(reason, message))
    }
}
