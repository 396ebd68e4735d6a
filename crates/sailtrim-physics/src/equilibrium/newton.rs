//! Damped Newton on the scaled equilibrium equations: a starting point from
//! the chapter-3 closed forms, a finite-difference Jacobian, a backtracking
//! line search, and continuation in the control when a direct solve fails.

use nalgebra::{SMatrix, SVector};

use super::input::{Input, InvalidInput, Issues};
use super::state::KM;
use super::validate::{MAX_ALPHA_RAD, MAX_ELEVATOR_LIMIT_RAD};
use super::{ControlMode, Equilibrium, EquilibriumError, Flags, FloatFailure, Problem, State};
use crate::atmosphere::{MAX_ALTITUDE_M, us76};
use crate::budget::{Budget, Stopped};
use crate::frames::{attitude, geometry_to_body, wind_frame};
use crate::vector::{Vec2, Vec3};

/// Caps on the solve; blocking work cannot be cancelled from outside, so
/// the request's budget is checked between iterations.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverOptions {
    pub max_iterations: usize,
    /// Largest scaled residual accepted.
    pub tolerance: f64,
    /// The request's one budget (deadline and cancellation).
    pub budget: Budget,
    /// Steps of continuation in the control if a direct solve fails (0: none).
    pub continuation_steps: usize,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            max_iterations: 60,
            tolerance: 1e-9,
            budget: Budget::unlimited(),
            continuation_steps: 4,
        }
    }
}

impl SolverOptions {
    /// The caps a caller may set: 1–`max_iterations` iterations, a
    /// tolerance in (0, 1e-9] (looser answers are not returned), at most 50
    /// continuation steps.
    pub fn check(&self, max_iterations: usize) -> Result<(), InvalidInput> {
        let mut issues = Issues::default();
        if self.max_iterations == 0 || self.max_iterations > max_iterations {
            issues.push(
                Input::SolverMaxIterations,
                format!("must be within 1–{max_iterations}"),
            );
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0 && self.tolerance <= 1e-9) {
            issues.push(
                Input::SolverTolerance,
                "must be within (0, 1e-9]: looser answers are not returned",
            );
        }
        if self.continuation_steps > 50 {
            issues.push(Input::SolverContinuationSteps, "must be at most 50");
        }
        issues.finish()
    }
}

/// How far past a limit (in CL, or rad) a state must be to be flagged.
pub(crate) const LIMIT_MARGIN: f64 = 1e-9;

/// Why the solver stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    Converged,
    MaxIterations,
    /// The line search found no step that lowers the residual.
    Stalled,
    /// The iterate left the domain (non-finite or outside the atmosphere) and could not be brought back.
    Diverged,
    /// The Jacobian is singular (or its solve not finite): no Newton direction.
    SingularJacobian,
    /// The request's budget ran out (deadline) or was cancelled.
    Stopped(Stopped),
}

impl StopReason {
    /// Whether the budget, not the problem, ended the solve.
    pub fn is_stopped(&self) -> bool {
        matches!(self, StopReason::Stopped(_))
    }
}

/// In words, for messages (the wire has its own names).
impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StopReason::Converged => f.write_str("converged"),
            StopReason::MaxIterations => f.write_str("iteration limit reached"),
            StopReason::Stalled => f.write_str("stalled"),
            StopReason::Diverged => f.write_str("diverged"),
            StopReason::SingularJacobian => f.write_str("singular Jacobian"),
            StopReason::Stopped(s) => write!(f, "{s}"),
        }
    }
}

/// How the solve went.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverReport {
    pub converged: bool,
    pub iterations: usize,
    /// Largest scaled residual at the answer.
    pub residual_norm: f64,
    pub reason: StopReason,
    /// Continuation steps used (0: the direct solve converged).
    pub continuation_steps: usize,
    /// Residual evaluations (each one aerodynamic evaluation).
    pub evaluations: usize,
}

fn max_abs(r: &[f64; 11]) -> f64 {
    r.iter().fold(0.0, |m, v| m.max(v.abs()))
}

fn norm2(r: &[f64; 11]) -> f64 {
    r.iter().map(|v| v * v).sum::<f64>().sqrt()
}

struct Outcome {
    x: [f64; 11],
    state: Option<State>,
    iterations: usize,
    reason: StopReason,
    residual_norm: f64,
    residuals: [f64; 11],
}

pub(super) fn solve(
    problem: &Problem,
    options: &SolverOptions,
    warm: Option<&State>,
) -> Result<Equilibrium, EquilibriumError> {
    let mass = problem.balloon_mass_kg()?;
    let mut evaluations = 0;
    // A neighbouring answer (the previous point of a sweep) is tried first;
    // if Newton fails from there, the cold start below takes over.
    if let Some(previous) = warm {
        let x = problem.scale(&previous.unknowns());
        let out = newton(problem, mass, x, options, &mut evaluations);
        if out.reason.is_stopped() {
            return finish(problem, mass, out, 0, evaluations);
        }
        if out.reason == StopReason::Converged {
            // A root that is no answer (a slack tether, the sail above the
            // balloon) may be a neighbour's branch: the cold start decides.
            if let Ok(eq) = finish(problem, mass, out, 0, evaluations) {
                return Ok(eq);
            }
        }
    }
    let x0 = start(problem, mass, &mut evaluations)?;
    let mut out = newton(problem, mass, x0, options, &mut evaluations);
    let mut steps_used = 0;
    if out.reason != StopReason::Converged && !out.reason.is_stopped() && problem.cable.is_some() {
        // A line with mass and drag: start again from the straight tether's answer.
        let mut straight = problem.clone();
        straight.cable = None;
        let s = newton(&straight, mass, x0, options, &mut evaluations);
        if s.reason == StopReason::Converged {
            let o = newton(problem, mass, s.x, options, &mut evaluations);
            if o.reason == StopReason::Converged || o.reason.is_stopped() {
                out = o;
                steps_used = 1;
            }
        }
    }
    if out.reason != StopReason::Converged
        && !out.reason.is_stopped()
        && options.continuation_steps > 0
    {
        // Continuation: approach the commanded control from a gentle one.
        let target = problem.control;
        let n = options.continuation_steps;
        let mut x = x0;
        let mut failed = None;
        for k in 1..=n {
            let s = k as f64 / n as f64;
            let mut p = problem.clone();
            p.control = match target {
                ControlMode::Alpha(a) => ControlMode::Alpha(a * s),
                ControlMode::LiftCoefficient(c) => ControlMode::LiftCoefficient(c * s),
                ControlMode::Elevator(d) => ControlMode::Elevator(d * s),
            };
            if k == 1 {
                // No start for the gentlest control: keep the direct solve's failure.
                let Ok(x1) = start(&p, mass, &mut evaluations) else {
                    break;
                };
                x = x1;
            }
            let o = newton(&p, mass, x, options, &mut evaluations);
            steps_used = k;
            if o.reason != StopReason::Converged {
                failed = Some(o);
                break;
            }
            x = o.x;
            if k == n {
                out = o;
            }
        }
        if let Some(f) = failed.filter(|f| f.reason.is_stopped()) {
            out = f;
        }
    }
    finish(problem, mass, out, steps_used, evaluations)
}

/// The equilibrium from a finished Newton run, or why there is none.
fn finish(
    problem: &Problem,
    mass: f64,
    out: Outcome,
    steps_used: usize,
    evaluations: usize,
) -> Result<Equilibrium, EquilibriumError> {
    if let StopReason::Stopped(reason) = out.reason {
        return Err(EquilibriumError::Stopped {
            reason,
            iterations: out.iterations,
        });
    }
    let state = match (out.reason, out.state) {
        (StopReason::Converged, Some(s)) => s,
        (reason, _) => {
            return Err(EquilibriumError::NotConverged {
                reason,
                iterations: out.iterations,
                residual_norm: out.residual_norm,
                residuals: out.residuals,
            });
        }
    };
    let t_u = state.tension_on_balloon_n.z;
    if t_u >= 0.0 {
        return Err(EquilibriumError::SlackTether {
            vertical_pull_n: -t_u,
        });
    }
    if state.sail_altitude_m >= state.balloon_altitude_m {
        return Err(EquilibriumError::SailAboveBalloon);
    }
    // A linear aerodynamic model answers at any angle; a trim it gives far
    // outside the range it was built for is not an answer.
    for (quantity, value, limit) in [
        ("α", state.alpha_rad, MAX_ALPHA_RAD),
        ("β", state.beta_rad, MAX_ALPHA_RAD),
        ("δe", state.elevator_rad, MAX_ELEVATOR_LIMIT_RAD),
    ] {
        if value.abs() > limit + LIMIT_MARGIN {
            return Err(EquilibriumError::OutsideModelRange {
                quantity,
                value_deg: value.to_degrees(),
                limit_deg: limit.to_degrees(),
            });
        }
    }
    let sail = &problem.sail;
    // A state at a limit (CL = CL_max asked for) is not past it: the
    // margin keeps the flags from hanging on the solver's last digits.
    let flags = Flags {
        stall: state.loads.cl.abs() > sail.cl_max + LIMIT_MARGIN,
        // Either side: a strip stalls at −cl_max as at +cl_max.
        section_stall: state.loads.max_section_cl > sail.section_cl_max + LIMIT_MARGIN
            || state.loads.min_section_cl < -(sail.section_cl_max + LIMIT_MARGIN),
        elevator_saturated: state.elevator_rad.abs() > sail.elevator_limit_rad + LIMIT_MARGIN,
        outside_wind_table: !state.wind_in_range,
    };
    Ok(Equilibrium {
        state,
        balloon_mass_kg: mass,
        flags,
        solver: SolverReport {
            converged: true,
            iterations: out.iterations,
            residual_norm: out.residual_norm,
            reason: StopReason::Converged,
            continuation_steps: steps_used,
            evaluations,
        },
    })
}

/// Altitude where the balloon floats carrying `load_n` downwards.
pub(super) fn float_altitude(
    problem: &Problem,
    mass: f64,
    load_n: f64,
) -> Result<f64, EquilibriumError> {
    let g = &problem.gravity;
    let net = |h: f64| -> Result<f64, EquilibriumError> {
        Ok(
            (us76(h)?.density_kg_m3 * problem.balloon.volume_m3 - mass) * g.gravity_mps2(h)
                - load_n,
        )
    };
    let (mut lo, mut hi) = (problem.tether_length_m.min(MAX_ALTITUDE_M), MAX_ALTITUDE_M);
    if net(lo)? < 0.0 {
        return Err(EquilibriumError::NoFloat(FloatFailure::Sinks {
            altitude_m: lo,
        }));
    }
    if net(hi)? > 0.0 {
        return Err(EquilibriumError::NoFloat(FloatFailure::Rises));
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if net(mid)? > 0.0 { lo = mid } else { hi = mid }
    }
    Ok(0.5 * (lo + hi))
}

/// The starting point: balloon at its float altitude with the sail's weight,
/// sail straight below, α and δe from the lattice, θx and the tension from
/// the chapter-3 closed form, drift from the balloon's drag.
fn start(
    problem: &Problem,
    mass: f64,
    evaluations: &mut usize,
) -> Result<[f64; 11], EquilibriumError> {
    let sail = &problem.sail;
    let g = &problem.gravity;
    let arm_g = sail.tether_point_m - sail.center_of_mass_m;
    let hang = arm_g.norm();
    let aero = |a: f64, b: f64, d: f64, n: &mut usize| {
        *n += 1;
        problem.aero.loads(a, b, d).map_err(EquilibriumError::from)
    };
    // Pitching moment about the tether point (weight hangs along the span, so
    // this is nearly the whole pitch balance of a hanging sail).
    let pitch_t =
        |l: &super::AeroLoads| l.moment_cm_per_q_m3.y + (-arm_g).cross(&l.force_per_q_m2).y;
    let (alpha, de) = {
        let h = 0.02;
        match problem.control {
            ControlMode::Alpha(a) => (a, trim_elevator(problem, a, &pitch_t, evaluations)?),
            ControlMode::LiftCoefficient(c) => {
                let mut a = 0.0;
                let mut d = 0.0;
                for _ in 0..3 {
                    let l0 = aero(a, 0.0, d, evaluations)?;
                    let l1 = aero(a + h, 0.0, d, evaluations)?;
                    let slope = (l1.cl - l0.cl) / h;
                    if slope.abs() > 1e-9 {
                        a += (c - l0.cl) / slope;
                    }
                    a = a.clamp(-0.5, 0.5);
                    d = trim_elevator(problem, a, &pitch_t, evaluations)?;
                }
                (a, d)
            }
            ControlMode::Elevator(d) => {
                let m0 = pitch_t(&aero(0.0, 0.0, d, evaluations)?);
                let m1 = pitch_t(&aero(h, 0.0, d, evaluations)?);
                let slope = (m1 - m0) / h;
                let a = if slope.abs() > 1e-12 {
                    (-m0 / slope).clamp(-0.3, 0.3)
                } else {
                    0.05
                };
                (a, d)
            }
        }
    };
    let weight0 = sail.mass_kg * g.gravity_mps2(problem.tether_length_m.max(0.0));
    let mut h_b = float_altitude(problem, mass, weight0)?;
    let mut drift = Vec2::zeros();
    let mut x = [0.0; 11];
    for _ in 0..3 {
        let h_s = (h_b - problem.tether_length_m - hang).max(0.0);
        let wb = problem.wind.at(h_b).velocity_mps;
        let ws = problem.wind.at(h_s).velocity_mps;
        let va = Vec2::new(wb.x + drift.x - ws.x, wb.y + drift.y - ws.y);
        let speed = va.x.hypot(va.y);
        if speed < 1e-6 {
            return Err(EquilibriumError::NoRelativeWind);
        }
        let air = us76(h_s)?;
        let q = 0.5 * air.density_kg_m3 * speed * speed;
        let loads = aero(alpha, 0.0, de, evaluations)?;
        let weight = sail.mass_kg * g.gravity_mps2(h_s);
        let lift = loads.cl * q * problem.aero.reference().0;
        let ratio = problem.planform_lift_arm_m() / problem.mass_arm_m().max(1e-6);
        let theta_x = -(ratio * lift / weight).clamp(-0.95, 0.95).asin();
        let theta_y = -alpha;
        let e_f = wind_frame(va) * attitude(theta_x, theta_y, 0.0);
        let force_e = e_f * (geometry_to_body(loads.force_per_q_m2) * q);
        let mut t = Vec3::new(0.0, 0.0, -weight) + force_e;
        if t.z > -0.05 * weight {
            t.z = -0.05 * weight;
        }
        drift = problem
            .balloon_body(mass)
            .drift_from_pull_mps(us76(h_b)?.density_kg_m3, Vec2::new(t.x, t.y));
        h_b = float_altitude(problem, mass, -t.z)?;
        let h_s = h_b - problem.tether_length_m * (-t.z) / t.norm() - hang;
        x = problem.scale(&[
            theta_x, theta_y, 0.0, de, h_s, t.x, t.y, t.z, drift.x, drift.y, h_b,
        ]);
    }
    Ok(x)
}

/// Elevator that zeroes the pitching moment about the tether point at α.
fn trim_elevator(
    problem: &Problem,
    alpha: f64,
    pitch_t: &dyn Fn(&super::AeroLoads) -> f64,
    evaluations: &mut usize,
) -> Result<f64, EquilibriumError> {
    if !problem.aero.has_elevator() {
        return Ok(0.0);
    }
    let h = 0.02;
    *evaluations += 2;
    let l0 = problem.aero.loads(alpha, 0.0, 0.0)?;
    let l1 = problem.aero.loads(alpha, 0.0, h)?;
    let slope = (pitch_t(&l1) - pitch_t(&l0)) / h;
    Ok(if slope.abs() > 1e-12 {
        (-pitch_t(&l0) / slope).clamp(-0.4, 0.4)
    } else {
        0.0
    })
}

fn newton(
    problem: &Problem,
    mass: f64,
    x0: [f64; 11],
    options: &SolverOptions,
    evaluations: &mut usize,
) -> Outcome {
    let mut x = x0;
    let eval = |x: &[f64; 11], n: &mut usize| {
        *n += 1;
        problem.evaluate(x, mass)
    };
    let mut state = match eval(&x, evaluations) {
        Ok(s) => s,
        Err(_) => {
            return Outcome {
                x,
                state: None,
                iterations: 0,
                reason: StopReason::Diverged,
                residual_norm: f64::INFINITY,
                residuals: [f64::NAN; 11],
            };
        }
    };
    let mut iterations = 0;
    loop {
        let r = state.residuals;
        let rmax = max_abs(&r);
        let stop = |reason, state: Option<State>, x: [f64; 11], iterations| Outcome {
            x,
            state,
            iterations,
            reason,
            residual_norm: rmax,
            residuals: r,
        };
        if rmax <= options.tolerance {
            return stop(StopReason::Converged, Some(state), x, iterations);
        }
        if iterations >= options.max_iterations {
            return stop(StopReason::MaxIterations, None, x, iterations);
        }
        if let Err(reason) = options.budget.check() {
            return stop(StopReason::Stopped(reason), None, x, iterations);
        }
        iterations += 1;
        // Forward-difference Jacobian of the scaled system.
        let mut jac = SMatrix::<f64, 11, 11>::zeros();
        for j in 0..11 {
            let h = 1e-7 * x[j].abs().max(1.0);
            let mut xp = x;
            xp[j] += h;
            let rp = match eval(&xp, evaluations) {
                Ok(s) => s.residuals,
                Err(_) => {
                    xp[j] = x[j] - h;
                    match eval(&xp, evaluations) {
                        Ok(s) => s.residuals.map(|v| -v),
                        Err(_) => return stop(StopReason::Diverged, None, x, iterations),
                    }
                }
            };
            let sign_adjusted = xp[j] > x[j];
            for i in 0..11 {
                jac[(i, j)] = if sign_adjusted {
                    (rp[i] - r[i]) / h
                } else {
                    (rp[i] + r[i]) / h
                };
            }
        }
        let Some(dx) = jac.lu().solve(&-SVector::from(r)) else {
            return stop(StopReason::SingularJacobian, None, x, iterations);
        };
        let mut step: [f64; 11] = dx.into();
        if step.iter().any(|s| !s.is_finite()) {
            return stop(StopReason::SingularJacobian, None, x, iterations);
        }
        // Keep one step within half a radian of attitude and 5 km of altitude.
        let limit = (0..4)
            .map(|i| step[i].abs() / 0.5)
            .chain([step[4].abs() * KM / 5000.0, step[10].abs() * KM / 5000.0])
            .fold(1.0f64, f64::max);
        step.iter_mut().for_each(|s| *s /= limit);
        let base = norm2(&r);
        let mut lambda = 1.0;
        let mut accepted = None;
        while lambda > 1.0 / 4096.0 {
            let trial: [f64; 11] = std::array::from_fn(|i| x[i] + lambda * step[i]);
            if let Ok(s) = eval(&trial, evaluations)
                && norm2(&s.residuals) <= (1.0 - 1e-4 * lambda) * base
            {
                accepted = Some((trial, s));
                break;
            }
            lambda *= 0.5;
        }
        match accepted {
            Some((xn, s)) => {
                x = xn;
                state = s;
            }
            None => return stop(StopReason::Stalled, None, x, iterations),
        }
    }
}
