//! One request end to end, as the command line and the service both run it:
//! the wire request is converted once, the physics analyses it, the answer
//! is mapped back and checked for numbers that aren't ones. Every failure
//! comes back in the one vocabulary of [`Failure`], so the same input gets
//! the same class of answer from every endpoint and command.

use sailtrim_physics::Stopped;
use sailtrim_physics::analysis::{self, Analysis};
use sailtrim_physics::atmosphere::{GravityModel, us76};
use sailtrim_physics::equilibrium::State;
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::vlm::{self, Budget, VlmError, VlmSystem};

use crate::lattices::{BuildEach, SystemSource};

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

/// How one request runs: the limits it is checked against, its one
/// [`Budget`] (deadline, cancellation, threads) that every phase checks,
/// where its factored lattice comes from, and the neighbouring state a
/// sweep starts from.
pub struct Run<'a> {
    pub limits: &'a AnalysisLimits,
    pub budget: Budget,
    /// Each request meshes and factors its own lattice ([`BuildEach`]);
    /// a sweep shares one per geometry.
    pub systems: &'a dyn SystemSource,
    /// The solve starts from here when given (the previous point of a sweep).
    pub previous: Option<&'a State>,
    /// Add the chapter-3 closed forms to the analysis.
    pub closed_form: bool,
}

impl<'a> Run<'a> {
    /// A request of its own: its lattice built for it, a cold start.
    pub fn new(limits: &'a AnalysisLimits, budget: Budget) -> Run<'a> {
        Run {
            limits,
            budget,
            systems: &BuildEach,
            previous: None,
            closed_form: false,
        }
    }

    /// The answer once the budget is spent: a deadline (cancellation is
    /// reported alike: nobody waits for the answer any more).
    fn stopped(&self, _: Stopped) -> Failure {
        Failure::deadline(self.budget.allowed_s())
    }
}

/// Validates and converts `request`, building its lattice within the budget,
/// and hands the budget to every later phase: the one conversion of an
/// analysis request (the benchmarks and the reference's test use it too).
pub fn convert(request: &AnalysisRequest, run: &Run) -> Result<Converted, Failure> {
    run.budget.check().map_err(|s| run.stopped(s))?;
    let mut converted = request
        .to_problem_with(run.limits, run.systems, &run.budget)
        .map_err(|e| Failure::conversion(e, run.budget.allowed_s()))?;
    // The one place the budget enters the physics' options.
    converted.options.solver.budget = run.budget.clone();
    converted.options.closed_form |= run.closed_form;
    Ok(converted)
}

/// The physics' analysis of a converted request: the one caller of
/// `analyze*` in the service.
fn solve(request: &AnalysisRequest, converted: &Converted, run: &Run) -> Result<Analysis, Failure> {
    analysis::analyze_from(&converted.problem, &converted.options, run.previous)
        .map_err(|e| Failure::analysis(e, request, run.budget.allowed_s()))
}

/// `body` if every number in it is one; otherwise the bug is logged and
/// answered as an internal error (the input that caused it must be refused
/// earlier).
pub fn checked<T: serde::Serialize>(body: T) -> Result<T, Failure> {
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

/// The full analysis of `request`, and the physics' own result: the one
/// path of every analysis (handlers, the command line, sweep points,
/// simulate).
pub fn analysis(
    request: &AnalysisRequest,
    run: &Run,
) -> Result<(AnalysisResponse, Analysis), Failure> {
    let converted = convert(request, run)?;
    let a = solve(request, &converted, run)?;
    let response = respond(request, converted.warnings, converted.sounding.as_ref(), &a)?;
    Ok((response, a))
}

/// The answer of an analysis: the physics' result on the wire, with the
/// conversion's warnings and where the wind came from (and what of the
/// equilibrium lies beyond it), checked finite.
fn respond(
    request: &AnalysisRequest,
    warnings: Vec<crate::wire::warning::Warning>,
    sounding: Option<&crate::wire::sounding::SoundingSource>,
    a: &Analysis,
) -> Result<AnalysisResponse, Failure> {
    let mut response = AnalysisResponse::from(a);
    response.warnings = warnings;
    crate::wire::sounding::annotate(request, sounding, &mut response)?;
    checked(response)
}

/// The chapter-3 closed forms of `request` (validated as for an analysis).
pub fn estimate(request: &AnalysisRequest, run: &Run) -> Result<EstimateResponse, Failure> {
    let converted = convert(request, run)?;
    run.budget.check().map_err(|s| run.stopped(s))?;
    let e = analysis::estimate(&converted.problem)
        .map_err(|e| Failure::analysis(e, request, run.budget.allowed_s()))?;
    checked(EstimateResponse::from(&e))
}

/// The vortex lattice alone at one condition.
pub fn aero(
    request: &VlmRequest,
    limits: &GeometryLimits,
    budget: &Budget,
) -> Result<VlmResponse, Failure> {
    let stopped = |_| Failure::deadline(budget.allowed_s());
    budget.check().map_err(stopped)?;
    let p = request.to_problem(limits)?;
    budget.check().map_err(stopped)?;
    let system = VlmSystem::new_with(p.lattice, p.mach, budget)
        .map(|s| s.with_trailing_leg_forces(request.trailing_leg_forces))
        .map_err(|e| match e {
            VlmError::Stopped(s) => stopped(s),
            VlmError::MachOutOfRange { mach } => Failure::from(InputError::field(
                "/condition/mach",
                format!("must be within [0, 0.9), got {mach}"),
            )),
            other => InputError::field("/geometry", other.to_string()).into(),
        })?;
    budget.check().map_err(stopped)?;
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

/// The nonlinear simulation of `request`: its analysis (with the modes,
/// through the same [`convert`] and [`solve`] as every analysis, so its
/// lattice's build stops at the deadline too), then the motion from the
/// trim plus the perturbation, under the gust, within the same budget
/// (checked every 100 steps).
pub fn simulate(
    request: &SimulateRequest,
    run: &Run,
    simulation: &SimulationLimits,
) -> Result<SimulateResponse, Failure> {
    let mut input = request.to_input(simulation)?;
    let mut analysis_request = request.analysis.clone();
    analysis_request.dynamics = true;
    let converted = convert(&analysis_request, run).map_err(|e| under("/analysis", e))?;
    let a = solve(&analysis_request, &converted, run).map_err(|e| under("/analysis", e))?;
    run.budget.check().map_err(|s| run.stopped(s))?;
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
    dynamics::check_states(request, model.state_names())?;
    input.budget = run.budget.clone();
    let trajectory = model.simulate(&input).map_err(|e| match e {
        DynamicsError::Stopped { reason, .. } => run.stopped(reason),
        other => Failure::simulation(other, request),
    })?;
    // The same answer as `/v1/analyze` gives for the analysis.
    let analysis = respond(
        &analysis_request,
        converted.warnings,
        converted.sounding.as_ref(),
        &a,
    )
    .map_err(|e| under("/analysis", e))?;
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
