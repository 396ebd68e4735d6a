//! One request end to end, as the command line and the service both run it:
//! the wire request is converted once, the physics analyses it, the answer
//! is mapped back and checked for numbers that aren't ones. Every failure
//! comes back in the one vocabulary of [`Failure`], so the same input gets
//! the same class of answer from every endpoint and command.

use std::time::Instant;

use sailtrim_physics::analysis::{self, Analysis};
use sailtrim_physics::atmosphere::{GravityModel, us76};
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::vlm::{self, Budget, VlmError, VlmSystem};

use crate::lattices::BuildEach;

use crate::wire::InputError;
use sailtrim_physics::dynamics::{Dynamics, DynamicsError};

use crate::wire::atmosphere::AtmosphereResponse;
use crate::wire::convert::{AnalysisLimits, Converted};
use crate::wire::diagnostics::{Failure, ProblemType};
use crate::wire::dynamics::{self, SimulateRequest, SimulateResponse, SimulationLimits};
use crate::wire::estimate::EstimateResponse;
use crate::wire::finite::first_non_finite;
use crate::wire::request::AnalysisRequest;
use crate::wire::response::AnalysisResponse;
use crate::wire::vlm::{VlmRequest, VlmResponse, vlm_error};

/// When the work must stop, the deadline's length for the message, and the
/// threads the lattice's build may use: the command line lends one request
/// the machine's cores, the service's pool one core per request.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadline {
    pub at: Instant,
    pub seconds: f64,
    pub threads: usize,
}

/// The lattice's build stops at the deadline too: at the service's panel
/// cap the kernels and the LU take seconds.
fn budget(deadline: Option<Deadline>) -> Budget {
    deadline.map_or_else(Budget::unlimited, |d| {
        Budget::until(d.at).with_threads(d.threads)
    })
}

/// Validates and converts `request`, building its lattice within `deadline`.
fn convert(
    request: &AnalysisRequest,
    limits: &AnalysisLimits,
    deadline: Option<Deadline>,
) -> Result<Converted, Failure> {
    request
        .to_problem_with(limits, &BuildEach, &budget(deadline))
        .map_err(|e| Failure::conversion(e, deadline.map(|d| d.seconds)))
}

fn past(deadline: Option<Deadline>) -> Result<(), Failure> {
    match deadline {
        Some(d) if Instant::now() >= d.at => Err(Failure::deadline(Some(d.seconds))),
        _ => Ok(()),
    }
}

/// `body` if every number in it is one; otherwise the bug is logged and
/// answered as an internal error (the input that caused it must be refused
/// earlier).
fn checked<T: serde::Serialize>(body: T) -> Result<T, Failure> {
    match first_non_finite(&body) {
        None => Ok(body),
        Some(path) => {
            tracing::error!(field = %path, "a response carried a non-finite number");
            Err(Failure::new(
                ProblemType::Internal,
                "the analysis produced a number that is not finite; the cause is in the service's log",
            ))
        }
    }
}

/// The full analysis of `request`, and the physics' own result.
pub fn analysis(
    request: &AnalysisRequest,
    limits: &AnalysisLimits,
    deadline: Option<Deadline>,
) -> Result<(AnalysisResponse, Analysis), Failure> {
    let mut converted = convert(request, limits, deadline)?;
    past(deadline)?;
    converted.options.solver.deadline = deadline.map(|d| d.at);
    let a = analysis::analyze(&converted.problem, &converted.options)
        .map_err(|e| Failure::analysis(e, request, deadline.map(|d| d.seconds)))?;
    let mut response = checked(AnalysisResponse::from(&a))?;
    response.warnings = converted.warnings;
    Ok((response, a))
}

/// The chapter-3 closed forms of `request` (validated as for an analysis).
pub fn estimate(
    request: &AnalysisRequest,
    limits: &AnalysisLimits,
    deadline: Option<Deadline>,
) -> Result<EstimateResponse, Failure> {
    let converted = convert(request, limits, deadline)?;
    past(deadline)?;
    let e = analysis::estimate(&converted.problem)
        .map_err(|e| Failure::analysis(e, request, deadline.map(|d| d.seconds)))?;
    checked(EstimateResponse::from(&e))
}

/// The vortex lattice alone at one condition.
pub fn aero(
    request: &VlmRequest,
    limits: &GeometryLimits,
    deadline: Option<Deadline>,
) -> Result<VlmResponse, Failure> {
    let p = request.to_problem(limits)?;
    past(deadline)?;
    let system = VlmSystem::new_with(p.lattice, p.mach, &budget(deadline))
        .map(|s| s.with_trailing_leg_forces(request.trailing_leg_forces))
        .map_err(|e| match e {
            VlmError::DeadlineExceeded | VlmError::Cancelled => {
                Failure::deadline(deadline.map(|d| d.seconds))
            }
            VlmError::MachOutOfRange { mach } => Failure::from(InputError::field(
                "/condition/mach",
                format!("must be within [0, 0.9), got {mach}"),
            )),
            other => InputError::field("/geometry", other.to_string()).into(),
        })?;
    past(deadline)?;
    let a = vlm::analyze(&system, &p.condition, p.trim)
        .map_err(|e| Failure::from(vlm_error(&e, p.trim.is_some())))?;
    checked(VlmResponse::new(&system, &a, request, p.warnings))
}

/// US 1976 at `altitude_m`; `pointer` names the field for errors.
pub fn atmosphere(altitude_m: f64, pointer: &str) -> Result<AtmosphereResponse, Failure> {
    let s = us76(altitude_m).map_err(|e| InputError::field(pointer, e.to_string()))?;
    checked(AtmosphereResponse::new(
        &s,
        GravityModel::default().gravity_mps2(altitude_m),
    ))
}

/// Prefixes the pointers of a failure's fields (a request nested at `prefix`).
fn under(prefix: &str, mut f: Failure) -> Failure {
    for e in &mut f.errors {
        e.pointer = format!("{prefix}{}", e.pointer);
    }
    f
}

/// The nonlinear simulation of `request`: its analysis (with the modes),
/// then the motion from the trim plus the perturbation, under the gust.
/// Simulation inputs are checked before the solve; the deadline applies to
/// the solve and to the integration (checked every 100 steps).
pub fn simulate(
    request: &SimulateRequest,
    limits: &AnalysisLimits,
    simulation: &SimulationLimits,
    deadline: Option<Deadline>,
) -> Result<SimulateResponse, Failure> {
    let mut input = request.to_input(simulation)?;
    let mut analysis_request = request.analysis.clone();
    analysis_request.dynamics = true;
    let mut converted = analysis_request
        .to_problem(limits)
        .map_err(|e| under("/analysis", e.into()))?;
    past(deadline)?;
    converted.options.solver.deadline = deadline.map(|d| d.at);
    let seconds = deadline.map(|d| d.seconds);
    let a = analysis::analyze(&converted.problem, &converted.options).map_err(|e| {
        under(
            "/analysis",
            Failure::analysis(e, &analysis_request, seconds),
        )
    })?;
    past(deadline)?;
    // A search solved the problem at the setting it found.
    let mut problem = converted.problem;
    if let Some(o) = &a.optimum {
        problem.control = o.control;
    }
    let dynamics_request = converted.options.dynamics.unwrap_or_default();
    let model = Dynamics::new(
        &problem,
        &a.equilibrium,
        &dynamics_request.inertia,
        &dynamics_request.model,
    )
    .map_err(|e| Failure::simulation(e, request))?;
    dynamics::check_states(&input, model.state_names())?;
    input.deadline = deadline.map(|d| d.at);
    let trajectory = model.simulate(&input).map_err(|e| match e {
        DynamicsError::DeadlineExceeded { .. } => Failure::deadline(seconds),
        other => Failure::simulation(other, request),
    })?;
    let analysis = checked(AnalysisResponse::from(&a))?;
    checked(SimulateResponse::new(analysis, &trajectory))
}

/// The angles of a simulation over time as an SVG line chart.
pub fn simulation_svg(response: &SimulateResponse) -> Result<String, Failure> {
    let chart = crate::plot::Chart {
        title: "Motion about the trim".into(),
        x_label: "time, s".into(),
        y_label: "angle offset from the trim, degrees".into(),
        series: response
            .angle_series()
            .into_iter()
            .map(|(label, points)| crate::plot::Series { label, points })
            .collect(),
        width_px: 820,
        height_px: 480,
    };
    crate::plot::render_svg(&chart).map_err(|e| Failure::new(ProblemType::Internal, e.to_string()))
}
