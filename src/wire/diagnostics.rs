//! The error vocabulary of the wire, in one table: every kind of problem the
//! API answers with (its type URI, title and status), the typed diagnostics
//! of a candidate without equilibrium, and [`Failure`] — the body that a
//! single request (as RFC 9457 problem+json, with its status) and a sweep
//! entry (without it) share.

use serde::{Deserialize, Serialize};

use sailtrim_physics::analysis::{AnalysisError, NoEquilibrium, NoEquilibriumReason};
use sailtrim_physics::equilibrium::StopReason;

use super::convert::ConvertError;
use super::request::AnalysisRequest;
use super::{FieldError, InputError};

/// Every kind of problem, with its type URI (`/problems/<slug>`), title and
/// HTTP status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProblemType {
    MalformedJson,
    InvalidRequest,
    NoEquilibrium,
    DeadlineExceeded,
    ShuttingDown,
    Overloaded,
    BodyTooLarge,
    BodyTimeout,
    UnsupportedMediaType,
    NotFound,
    MethodNotAllowed,
    Internal,
}

impl ProblemType {
    /// Every kind, for the contract and for tests.
    pub const ALL: [ProblemType; 12] = [
        ProblemType::MalformedJson,
        ProblemType::InvalidRequest,
        ProblemType::NoEquilibrium,
        ProblemType::DeadlineExceeded,
        ProblemType::ShuttingDown,
        ProblemType::Overloaded,
        ProblemType::BodyTooLarge,
        ProblemType::BodyTimeout,
        ProblemType::UnsupportedMediaType,
        ProblemType::NotFound,
        ProblemType::MethodNotAllowed,
        ProblemType::Internal,
    ];

    /// (slug, title, status).
    fn row(self) -> (&'static str, &'static str, u16) {
        match self {
            ProblemType::MalformedJson => ("malformed-json", "Malformed JSON", 400),
            ProblemType::InvalidRequest => ("invalid-request", "Invalid request", 422),
            ProblemType::NoEquilibrium => ("no-equilibrium", "No equilibrium", 422),
            ProblemType::DeadlineExceeded => ("deadline-exceeded", "Deadline exceeded", 504),
            ProblemType::ShuttingDown => ("shutting-down", "Shutting down", 503),
            ProblemType::Overloaded => ("overloaded", "Overloaded", 503),
            ProblemType::BodyTooLarge => ("body-too-large", "Body too large", 413),
            ProblemType::BodyTimeout => ("body-timeout", "Request body timeout", 408),
            ProblemType::UnsupportedMediaType => {
                ("unsupported-media-type", "Unsupported media type", 415)
            }
            ProblemType::NotFound => ("not-found", "Not found", 404),
            ProblemType::MethodNotAllowed => ("method-not-allowed", "Method not allowed", 405),
            ProblemType::Internal => ("internal", "Internal error", 500),
        }
    }

    /// The type URI, relative to the service.
    pub fn uri(self) -> String {
        format!("/problems/{}", self.row().0)
    }

    pub fn title(self) -> &'static str {
        self.row().1
    }

    pub fn status(self) -> u16 {
        self.row().2
    }
}

/// Why a candidate has no equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Reason {
    /// Newton used its iterations without converging.
    MaxIterations,
    /// The line search found no step that lowers the residual.
    Stalled,
    /// The iterate left the domain (non-finite or outside the atmosphere).
    Diverged,
    /// The Jacobian is singular: no Newton direction.
    SingularJacobian,
    /// The tether would have to push.
    SlackTether,
    /// The sail would fly above the balloon.
    SailAboveBalloon,
    /// The wind is the same at the sail and at the balloon.
    NoRelativeWind,
    /// The balloon has no float altitude for its load.
    BalloonCannotFloat,
    /// The trim left the standard atmosphere (0–86 km).
    OutsideAtmosphere,
    /// The trim lies outside the range the aerodynamic model holds in (|α|, |β| ≤ 30°, |δe| ≤ 45°).
    OutsideModelRange,
    /// No setting of the searched control gives a feasible equilibrium.
    NoFeasibleSetting,
    /// The aerodynamic model failed at a condition.
    Aerodynamics,
    /// A solver iterate was not finite.
    NonFiniteIterate,
    /// The eigenvalues of the attitude stiffness did not converge.
    EigenvaluesNotConverged,
    /// The chapter-3 closed forms have no answer for this candidate.
    ClosedForm,
}

impl From<NoEquilibriumReason> for Reason {
    fn from(r: NoEquilibriumReason) -> Reason {
        use NoEquilibriumReason as N;
        match r {
            N::NotConverged(StopReason::MaxIterations) => Reason::MaxIterations,
            N::NotConverged(StopReason::Stalled) => Reason::Stalled,
            N::NotConverged(StopReason::SingularJacobian) => Reason::SingularJacobian,
            // Converged and deadline never reach here; a failed solve that
            // says neither diverged.
            N::NotConverged(_) => Reason::Diverged,
            N::SlackTether => Reason::SlackTether,
            N::SailAboveBalloon => Reason::SailAboveBalloon,
            N::NoRelativeWind => Reason::NoRelativeWind,
            N::BalloonCannotFloat => Reason::BalloonCannotFloat,
            N::OutsideAtmosphere => Reason::OutsideAtmosphere,
            N::OutsideModelRange => Reason::OutsideModelRange,
            N::NoFeasibleSetting => Reason::NoFeasibleSetting,
            N::Aerodynamics => Reason::Aerodynamics,
            N::NonFiniteIterate => Reason::NonFiniteIterate,
            N::EigenvaluesNotConverged => Reason::EigenvaluesNotConverged,
            N::ClosedForm => Reason::ClosedForm,
        }
    }
}

/// The scaled residuals of the eleven equations at the solver's last
/// iterate: forces / sail weight, moments / (sail weight × reference span),
/// the tether line in km, the control in its own unit (rad or CL). A
/// residual that was not finite is absent.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Residuals {
    /// Sail force balance, body x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sail_force_x: Option<f64>,
    /// Sail force balance, body y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sail_force_y: Option<f64>,
    /// Sail force balance, body z.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sail_force_z: Option<f64>,
    /// Sail moment balance about the CM, body x.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sail_moment_x: Option<f64>,
    /// Sail moment balance about the CM, body y.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sail_moment_y: Option<f64>,
    /// Sail moment balance about the CM, body z.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sail_moment_z: Option<f64>,
    /// Balloon force balance, east.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub balloon_force_east: Option<f64>,
    /// Balloon force balance, north.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub balloon_force_north: Option<f64>,
    /// Balloon force balance, up.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub balloon_force_up: Option<f64>,
    /// The tether's length condition, km.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tether_geometry: Option<f64>,
    /// The control equation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<f64>,
}

/// What the solver knows of why a candidate has no equilibrium.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Diagnostics {
    /// Why there is no equilibrium.
    pub reason: Reason,
    /// Newton iterations spent, when Newton ran.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<usize>,
    /// Largest scaled residual at the last iterate, when finite.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_norm: Option<f64>,
    /// The scaled residuals at the last iterate, when Newton ran.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residuals: Option<Residuals>,
    /// For a slack tether: the vertical pull on the balloon, N (≤ 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertical_pull_n: Option<f64>,
}

impl From<&NoEquilibrium> for Diagnostics {
    fn from(e: &NoEquilibrium) -> Diagnostics {
        let residuals = (!e.residuals.is_empty()).then(|| {
            let mut r = Residuals::default();
            for &(name, v) in &e.residuals {
                let slot = match name {
                    "sail_force_x" => &mut r.sail_force_x,
                    "sail_force_y" => &mut r.sail_force_y,
                    "sail_force_z" => &mut r.sail_force_z,
                    "sail_moment_x" => &mut r.sail_moment_x,
                    "sail_moment_y" => &mut r.sail_moment_y,
                    "sail_moment_z" => &mut r.sail_moment_z,
                    "balloon_force_east" => &mut r.balloon_force_east,
                    "balloon_force_north" => &mut r.balloon_force_north,
                    "balloon_force_up" => &mut r.balloon_force_up,
                    "tether_geometry" => &mut r.tether_geometry,
                    _ => &mut r.control,
                };
                *slot = Some(v);
            }
            r
        });
        Diagnostics {
            reason: e.reason.into(),
            iterations: e.iterations,
            residual_norm: e.residual_norm,
            residuals,
            vertical_pull_n: e.vertical_pull_n,
        }
    }
}

/// A failed request or sweep point: what kind, in words, each offending
/// field (invalid requests) and the diagnostics (no equilibrium).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Failure {
    /// A URI reference naming the kind of problem, relative to the service (`/problems/…`).
    #[serde(rename = "type")]
    pub kind: String,
    /// The kind of problem, in words.
    pub title: String,
    /// What happened, for a person.
    pub detail: String,
    /// For invalid requests: each offending field by JSON pointer, with what was expected.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldError>,
    /// For a candidate without equilibrium: the solver's diagnostics.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diagnostics: Option<Box<Diagnostics>>,
}

impl Failure {
    pub fn new(kind: ProblemType, detail: impl Into<String>) -> Failure {
        Failure {
            kind: kind.uri(),
            title: kind.title().into(),
            detail: detail.into(),
            errors: Vec::new(),
            diagnostics: None,
        }
    }

    /// The kind this failure is (by its type URI).
    pub fn problem_type(&self) -> ProblemType {
        ProblemType::ALL
            .into_iter()
            .find(|k| k.uri() == self.kind)
            .unwrap_or(ProblemType::Internal)
    }

    pub fn shutting_down() -> Failure {
        Failure::new(
            ProblemType::ShuttingDown,
            "the service began shutting down before this point started; retry it",
        )
    }

    /// Past `seconds` of deadline (`None`: a sweep point's own deadline).
    pub fn deadline(seconds: Option<f64>) -> Failure {
        Failure::new(
            ProblemType::DeadlineExceeded,
            match seconds {
                Some(s) => format!(
                    "the analysis did not finish within the service's deadline of {s} s and was stopped"
                ),
                None => "the point did not finish within the service's deadline".into(),
            },
        )
    }

    pub fn no_equilibrium(e: &NoEquilibrium) -> Failure {
        Failure {
            diagnostics: Some(Box::new(e.into())),
            ..Failure::new(ProblemType::NoEquilibrium, e.to_string())
        }
    }

    /// An analysis failure of `request` (its invalid inputs named by pointer);
    /// `deadline_s` is the deadline that applied, if known.
    pub fn analysis(
        e: AnalysisError,
        request: &AnalysisRequest,
        deadline_s: Option<f64>,
    ) -> Failure {
        match e {
            AnalysisError::Invalid(i) => request.invalid(&i).into(),
            AnalysisError::NoEquilibrium(n) => Failure::no_equilibrium(&n),
            AnalysisError::Stopped(_) => Failure::deadline(deadline_s),
        }
    }
}

impl From<ConvertError> for Failure {
    /// A stopped build as a deadline of unknown length (a sweep point's);
    /// [`Failure::conversion`] names the length.
    fn from(e: ConvertError) -> Failure {
        Failure::conversion(e, None)
    }
}

impl Failure {
    /// A request that could not be converted: invalid, or its lattice's
    /// build stopped by the deadline of `deadline_s` (or cancelled, which is
    /// reported alike: nobody waits for the answer any more).
    pub fn conversion(e: ConvertError, deadline_s: Option<f64>) -> Failure {
        match e {
            ConvertError::Input(i) => i.into(),
            ConvertError::Stopped(_) => Failure::deadline(deadline_s),
        }
    }
}

impl From<InputError> for Failure {
    fn from(e: InputError) -> Failure {
        match e {
            InputError::Malformed(m) => Failure::new(ProblemType::MalformedJson, m),
            InputError::Invalid(errors) => {
                let detail = match errors.len() {
                    1 => "1 field is invalid".to_string(),
                    n => format!("{n} fields are invalid"),
                };
                Failure {
                    errors,
                    ..Failure::new(ProblemType::InvalidRequest, detail)
                }
            }
        }
    }
}
