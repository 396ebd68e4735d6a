//! The error vocabulary of the wire, in one table: every kind of problem the
//! API answers with (its type URI, title and status), the typed diagnostics
//! of a candidate without equilibrium, and [`Failure`] — the body that a
//! single request (as RFC 9457 problem+json, with its status) and a sweep
//! entry (without it) share.
//!
//! A dynamics failure is mapped here by its type, never by its text: an
//! invalid input is 422 "invalid request" at its JSON pointer; a design
//! with an equilibrium but no dynamic model about it (singular inertia, a
//! trim that is no equilibrium of the equations of motion, eigenvalues not
//! converged, the free-flight trim, the cable law, a simulated motion that
//! left the model) is 422 "no dynamics for this design" with a
//! [`DynamicsReason`] and the input it concerns; a program error is a 500
//! whose body says nothing of its cause (the cause goes to the log).

use serde::{Deserialize, Serialize};

use sailtrim_physics::analysis::{AnalysisError, NoEquilibrium, NoEquilibriumReason};
use sailtrim_physics::dynamics::{Chart, DynamicsError};
use sailtrim_physics::equilibrium::StopReason;

use super::convert::ConvertError;
use super::dynamics::{SimulateRequest, invalid_simulation_input, under};
use super::request::AnalysisRequest;
use super::{FieldError, InputError};

/// Every kind of problem, with its type URI (`/problems/<slug>`), title and
/// HTTP status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProblemType {
    MalformedJson,
    InvalidRequest,
    NoEquilibrium,
    /// The design has an equilibrium but no dynamic model about it.
    NoDynamics,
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
    pub const ALL: [ProblemType; 13] = [
        ProblemType::MalformedJson,
        ProblemType::InvalidRequest,
        ProblemType::NoEquilibrium,
        ProblemType::NoDynamics,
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
            ProblemType::NoDynamics => ("no-dynamics", "No dynamics for this design", 422),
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

/// Why a design has no dynamic model about its trim (the equilibrium
/// stands; no input of the request is wrong as such).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum DynamicsReason {
    /// The sail's inertia tensor has no inverse.
    SingularInertia,
    /// The trim is not an equilibrium of the equations of motion (their residual acceleration exceeds 1e-6 g).
    NotAnEquilibrium,
    /// The sail meets no relative wind at the trim.
    NoAirspeed,
    /// The eigenvalues of the state matrix did not converge.
    EigenvaluesNotConverged,
    /// The level-flight trim of a free flight did not converge.
    TrimNotConverged,
    /// The aerodynamic model failed at a condition about the trim.
    Aerodynamics,
    /// The tether's quasi-static end-force law has no stiffness at the trim.
    Cable,
    /// The linearization or the motion left the standard atmosphere.
    OutsideAtmosphere,
    /// The motion left the model's coordinates (tether swung past 87°, sail turned past 170°, chord halved, or a state not finite).
    LeftModelCoordinates,
}

/// The reason of a dynamics failure that is no input's fault; `None` for
/// an invalid input, a deadline or a program error.
pub fn dynamics_reason(e: &DynamicsError) -> Option<DynamicsReason> {
    use DynamicsReason as R;
    match e {
        DynamicsError::SingularInertia => Some(R::SingularInertia),
        DynamicsError::NotAnEquilibrium { .. } => Some(R::NotAnEquilibrium),
        DynamicsError::NoAirspeed => Some(R::NoAirspeed),
        DynamicsError::EigenvaluesNotConverged => Some(R::EigenvaluesNotConverged),
        DynamicsError::TrimFailed { .. } => Some(R::TrimNotConverged),
        DynamicsError::Aero(_) => Some(R::Aerodynamics),
        DynamicsError::Cable(_) => Some(R::Cable),
        DynamicsError::Atmosphere(_) => Some(R::OutsideAtmosphere),
        DynamicsError::LeftChart { .. } => Some(R::LeftModelCoordinates),
        DynamicsError::Input(_)
        | DynamicsError::Invalid(_)
        | DynamicsError::Inertia(_)
        | DynamicsError::Stopped { .. }
        | DynamicsError::StateLength { .. } => None,
    }
}

/// What the service knows of why a design has no dynamics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct DynamicsDiagnostics {
    /// Why.
    pub reason: DynamicsReason,
    /// The JSON pointer of the input the failure concerns, when one does (e.g. the inertia for a singular tensor, the tether for its cable law).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input: Option<String>,
    /// The residual acceleration of the equations at the trim, m/s² (`not_an_equilibrium`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_mps2: Option<f64>,
    /// When a simulated motion left the model, s from its start (`left_model_coordinates`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_s: Option<f64>,
}

/// The input of `request` a model failure of the dynamics concerns.
fn concerned_input(e: &DynamicsError, request: &AnalysisRequest) -> Option<String> {
    let s = |p: &str| Some(p.to_string());
    match e {
        DynamicsError::SingularInertia => {
            match (&request.sail.inertia_kg_m2, &request.sail.mass_avl) {
                (Some(_), _) => s("/sail/inertia_kg_m2"),
                (None, Some(_)) => s("/sail/mass_avl"),
                // The planform estimate: the sail's geometry.
                (None, None) => s("/sail/geometry"),
            }
        }
        DynamicsError::NoAirspeed => s("/wind"),
        DynamicsError::Aero(_) => match request.aero_model {
            Some(_) => s("/aero_model"),
            None => s("/sail/geometry"),
        },
        DynamicsError::Cable(_) => s("/tether"),
        DynamicsError::NotAnEquilibrium { .. }
        | DynamicsError::EigenvaluesNotConverged
        | DynamicsError::TrimFailed { .. }
        | DynamicsError::Atmosphere(_)
        | DynamicsError::LeftChart { .. }
        | DynamicsError::Input(_)
        | DynamicsError::Invalid(_)
        | DynamicsError::Inertia(_)
        | DynamicsError::Stopped { .. }
        | DynamicsError::StateLength { .. } => None,
    }
}

/// The whole detail of a 500: its cause is logged, never answered.
pub const INTERNAL_DETAIL: &str =
    "the service failed; the cause is in its log under this request's id";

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
    /// For a design without dynamics: why, and the input it concerns.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub no_dynamics: Option<Box<DynamicsDiagnostics>>,
}

impl Failure {
    pub fn new(kind: ProblemType, detail: impl Into<String>) -> Failure {
        Failure {
            kind: kind.uri(),
            title: kind.title().into(),
            detail: detail.into(),
            errors: Vec::new(),
            diagnostics: None,
            no_dynamics: None,
        }
    }

    /// A defect of the service (500): the body says only that; `cause`
    /// goes to the log.
    pub fn internal(cause: impl std::fmt::Display) -> Failure {
        tracing::error!(%cause, "internal failure");
        Failure::new(ProblemType::Internal, INTERNAL_DETAIL)
    }

    /// "No dynamics for this design" (422) for a model failure of
    /// `request`'s dynamics, `prefix` before the pointer of the input it
    /// concerns; an error that is no model failure is a defect here.
    pub fn no_dynamics(e: &DynamicsError, request: &AnalysisRequest, prefix: &str) -> Failure {
        let Some(reason) = dynamics_reason(e) else {
            return Failure::internal(e);
        };
        let (residual_mps2, time_s) = match e {
            DynamicsError::NotAnEquilibrium { residual_mps2 } => (Some(*residual_mps2), None),
            DynamicsError::LeftChart { time_s, .. } => (None, *time_s),
            _ => (None, None),
        };
        Failure {
            no_dynamics: Some(Box::new(DynamicsDiagnostics {
                reason,
                input: concerned_input(e, request).map(|p| format!("{prefix}{p}")),
                residual_mps2,
                time_s,
            })),
            ..Failure::new(ProblemType::NoDynamics, e.to_string())
        }
    }

    /// A failure of `request`'s dynamics (building the model about the trim,
    /// or integrating it): an invalid input at its pointer, a model failure
    /// as "no dynamics for this design" (a motion that left the model
    /// concerns the perturbation, or the time step when the state blew up),
    /// a defect as opaque. The caller maps the deadline with its length.
    pub fn simulation(e: DynamicsError, request: &SimulateRequest) -> Failure {
        match e {
            DynamicsError::Input(i) => under("/analysis", request.analysis.invalid(&i)).into(),
            DynamicsError::Invalid(i) => invalid_simulation_input(&i),
            DynamicsError::Stopped { .. } => Failure::deadline(None),
            DynamicsError::Inertia(_) | DynamicsError::StateLength { .. } => Failure::internal(e),
            DynamicsError::LeftChart { chart, .. } => {
                let (input, advice) = match chart {
                    Chart::NotFinite => ("/time_step_s", "a shorter time step"),
                    Chart::TetherSwung | Chart::SailTurned | Chart::ChordShortened => (
                        "/perturbation",
                        "a smaller perturbation or gust, or a shorter duration",
                    ),
                };
                let mut f = Failure::no_dynamics(&e, &request.analysis, "/analysis");
                f.detail = format!("{}: {advice}", f.detail);
                if let Some(d) = f.no_dynamics.as_mut() {
                    d.input = Some(input.into());
                }
                f
            }
            DynamicsError::Atmosphere(_) => {
                let mut f = Failure::no_dynamics(&e, &request.analysis, "/analysis");
                f.detail = format!(
                    "{}: a smaller perturbation or gust, or a shorter duration",
                    f.detail
                );
                if let Some(d) = f.no_dynamics.as_mut() {
                    d.input = Some("/perturbation".into());
                }
                f
            }
            DynamicsError::SingularInertia
            | DynamicsError::Aero(_)
            | DynamicsError::Cable(_)
            | DynamicsError::NotAnEquilibrium { .. }
            | DynamicsError::NoAirspeed
            | DynamicsError::EigenvaluesNotConverged
            | DynamicsError::TrimFailed { .. } => {
                Failure::no_dynamics(&e, &request.analysis, "/analysis")
            }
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
