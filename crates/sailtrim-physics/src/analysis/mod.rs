//! One analysis of a design candidate, everything it is: the best control
//! setting when asked for, the equilibrium solve, its static stability, the
//! tether report from the solve's own cable solution, the guidance a
//! massless line would give, the guidance and drift in the wind's frame, the
//! state report, the aerodynamics at the trim and, on request, the
//! chapter-3 closed forms and the modes of the dynamics about the trim
//! (issue 13). The command line, the HTTP service and sweeps
//! all call [`analyze`]; the edge only converts its inputs and outputs.
//!
//! The walk of one request is: validated [`Problem`] → [`analyze`] →
//! [`Analysis`] (SI units, radians, physics frames) → the edge's response.

mod error;
mod estimate;
mod report;

pub use error::{AnalysisError, NoEquilibrium, NoEquilibriumReason};
pub use estimate::{ClosedFormEstimate, ClosedFormStability, ClosedTrim, estimate};
pub use report::{AeroReport, Drift, Guidance, Side, StateReport, TetherPoint, TetherReport, Trim};

use crate::dynamics::{self, DynamicsError, DynamicsOptions, Inertia, InertiaInput, Modes};
use crate::equilibrium::optimum::{Binding, ControlVariable, maximize_cross_wind_drift};
use crate::equilibrium::stability::{self, Stability};
use crate::equilibrium::{ControlMode, Equilibrium, Problem, SolverOptions, State};

/// The modes about the trim, and what they need (see [`crate::dynamics`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DynamicsRequest {
    /// The sail's mass properties: given, an AVL `.mass` text, or the
    /// planform estimate.
    pub inertia: InertiaInput,
    /// The dynamic model's choices (the physical model by default).
    pub model: DynamicsOptions,
}

/// The dynamics of an analysis: the mass properties used and the modes.
#[derive(Debug, Clone)]
pub struct DynamicsReport {
    /// The sail's mass properties (with where they came from).
    pub inertia: Inertia,
    /// The modes about the trim, or why the dynamics could not be
    /// linearized there (the equilibrium stands either way).
    pub modes: Result<Modes, DynamicsError>,
}

/// What to analyse besides the equilibrium, and how to solve it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Options {
    pub solver: SolverOptions,
    /// Find the setting of this control that maximizes the cross-wind
    /// drift (the problem's own control is then ignored).
    pub search: Option<ControlVariable>,
    /// Solve again with a massless, dragless line and report the guidance
    /// the real line costs (a line with mass or drag only).
    pub compare_massless: bool,
    /// Add the chapter-3 closed forms of the problem.
    pub closed_form: bool,
    /// Linearize the dynamics about the equilibrium and report its modes
    /// (off by default: a plain analysis does no dynamics work at all).
    pub dynamics: Option<DynamicsRequest>,
}

/// The setting the search found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptimumReport {
    pub variable: ControlVariable,
    /// The best setting, in the variable's mode (CL, or rad).
    pub control: ControlMode,
    /// What stops the drift growing.
    pub binding: Binding,
    /// Equilibrium solves the search spent.
    pub solves: usize,
}

/// Everything an analysis reports (SI units, radians).
#[derive(Debug, Clone)]
pub struct Analysis {
    pub equilibrium: Equilibrium,
    pub stability: Stability,
    pub trim: Trim,
    pub guidance: Guidance,
    pub drift: Drift,
    pub state: StateReport,
    pub aero: AeroReport,
    /// A line with mass or drag.
    pub tether: Option<TetherReport>,
    /// Control mode `max_cross_wind_drift`.
    pub optimum: Option<OptimumReport>,
    /// With [`Options::closed_form`]: the closed forms, or why the problem
    /// has none (the analysis itself stands either way).
    pub closed_form: Option<Result<ClosedFormEstimate, NoEquilibrium>>,
    /// With [`Options::dynamics`]: the inertia and the modes about the
    /// trim (a bad inertia input is refused before solving instead).
    pub dynamics: Option<DynamicsReport>,
}

/// Analyses `problem`.
pub fn analyze(problem: &Problem, options: &Options) -> Result<Analysis, AnalysisError> {
    analyze_from(problem, options, None)
}

/// As [`analyze`], starting the solver from a neighbouring state (the
/// previous point of a sweep) when given.
pub fn analyze_from(
    problem: &Problem,
    options: &Options,
    previous: Option<&State>,
) -> Result<Analysis, AnalysisError> {
    problem.validate()?;
    let inertia = match &options.dynamics {
        Some(d) => Some(dynamics::resolve_inertia(problem, &d.inertia)?),
        None => None,
    };
    // The closed forms of the problem as given (a search's starting point, not its result).
    let closed_form = match options.closed_form.then(|| estimate(problem)) {
        None => None,
        Some(Ok(c)) => Some(Ok(c)),
        Some(Err(AnalysisError::NoEquilibrium(e))) => Some(Err(e)),
        Some(Err(e)) => return Err(e),
    };
    let (problem, equilibrium, optimum) = match options.search {
        Some(variable) => {
            let best = maximize_cross_wind_drift(problem, variable, &options.solver)?;
            let mut fixed = problem.clone();
            fixed.control = best.control;
            let optimum = OptimumReport {
                variable,
                control: best.control,
                binding: best.binding,
                solves: best.solves,
            };
            (
                std::borrow::Cow::Owned(fixed),
                best.equilibrium,
                Some(optimum),
            )
        }
        None => {
            let eq = match previous {
                Some(s) => problem.solve_from(&options.solver, s),
                None => problem.solve(&options.solver),
            }?;
            (std::borrow::Cow::Borrowed(problem), eq, None)
        }
    };
    let problem = problem.as_ref();
    // The one budget is checked between phases as well as inside them.
    options.solver.budget.check()?;
    let stability = stability::analyze(problem, &equilibrium)?;
    let frame = equilibrium.state.o_frame();
    let guidance = Guidance::of(&equilibrium.state, &frame);
    let mut tether = TetherReport::of(problem, &equilibrium.state, &frame);
    if let Some(report) = tether.as_mut()
        && options.compare_massless
    {
        let mut straight = problem.clone();
        straight.cable = None;
        let massless = straight.solve(&options.solver)?;
        let massless_guidance = Guidance::of(&massless.state, &massless.state.o_frame());
        report.guidance_lost_n =
            Some(massless_guidance.cross_wind_force_n - guidance.cross_wind_force_n);
    }
    let dynamics = match (&options.dynamics, inertia) {
        (Some(d), Some(inertia)) => {
            options.solver.budget.check()?;
            let modes = dynamics::modes(problem, &equilibrium, &d.inertia, &d.model);
            if let Err(DynamicsError::Input(e)) = &modes {
                return Err(e.clone().into());
            }
            Some(DynamicsReport { inertia, modes })
        }
        _ => None,
    };
    Ok(Analysis {
        dynamics,
        trim: Trim::of(&equilibrium.state, &frame),
        drift: Drift::of(&equilibrium.state, &frame),
        state: StateReport::of(problem, &equilibrium, &guidance, tether.as_ref()),
        aero: AeroReport::of(problem, &equilibrium.state)
            .map_err(crate::equilibrium::EquilibriumError::from)?,
        guidance,
        tether,
        optimum,
        closed_form,
        stability,
        equilibrium,
    })
}
