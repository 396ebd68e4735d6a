//! One request end to end, as the command line and the service both run it:
//! the wire request is converted once, the physics analyses it, the answer
//! is mapped back and checked for numbers that aren't ones. Every failure
//! comes back in the one vocabulary of [`Failure`], so the same input gets
//! the same class of answer from every endpoint and command.

use std::time::Instant;

use sailtrim_physics::analysis::{self, Analysis};
use sailtrim_physics::atmosphere::{GravityModel, us76};
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::vlm::{self, VlmError, VlmSystem};

use crate::wire::InputError;
use crate::wire::atmosphere::AtmosphereResponse;
use crate::wire::convert::AnalysisLimits;
use crate::wire::diagnostics::{Failure, ProblemType};
use crate::wire::estimate::EstimateResponse;
use crate::wire::finite::first_non_finite;
use crate::wire::request::AnalysisRequest;
use crate::wire::response::AnalysisResponse;
use crate::wire::vlm::{VlmRequest, VlmResponse, vlm_error};

/// When the work must stop, and the deadline's length for the message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadline {
    pub at: Instant,
    pub seconds: f64,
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
    let mut converted = request.to_problem(limits)?;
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
    let converted = request.to_problem(limits)?;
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
    let system = VlmSystem::new(p.lattice, p.mach).map_err(|e| match e {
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
