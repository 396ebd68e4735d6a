//! The best control setting: the lift coefficient, angle of attack or
//! elevator deflection that makes the balloon drift farthest across the wind
//! (to the right of it, [`State::cross_wind_drift_mps`]), within the sail's
//! limits, and which limit stops it.
//!
//! Why a search and not a formula: the closed forms of physics.md §8 say the
//! guidance is capped by the 45° optimum, by a taut tether or by
//! `CL_max·q·S`, but the full equilibrium adds drag, the third tension
//! component, the drift's rotation of the relative wind, section stall and
//! elevator saturation, and only the solver knows where those bite. The drift
//! is smooth in the control between the limits, so the search is cheap and
//! deterministic:
//!
//! 1. a coarse scan of evenly spaced settings, each solve warm-started from
//!    the previous converged state;
//! 2. around the best feasible sample, a bisection to each infeasible
//!    neighbour's feasibility boundary (its violated constraint names the
//!    binding);
//! 3. a one-probe check whether the drift still rises into that boundary (or
//!    the end of the control range); if not, Brent's method for the interior
//!    maximum between the bracket's ends;
//! 4. the best of the feasible points met on the way (a limit wins a tie).
//!
//! It assumes the drift has one local maximum within a scan step of the best
//! sample (no structure finer than 1/20 of the range).

use super::{ControlMode, Equilibrium, EquilibriumError, Problem, SailBody, SolverOptions, State};

/// Settings scanned evenly over the control's range (both ends included).
const SCAN_SAMPLES: usize = 21;
/// Bisection to a feasibility boundary: at most this many halvings…
const BISECTION_ITERATIONS: usize = 40;
/// …or until the bracket is this fraction of the range.
const BOUNDARY_TOLERANCE: f64 = 1e-7;
/// Brent's tolerance, and the probe step at a boundary, as fractions of the range.
const MAXIMUM_TOLERANCE: f64 = 1e-6;
/// Brent iterations at most (it needs ~20 at the tolerance above).
const BRENT_ITERATIONS: usize = 100;
/// Largest angle of attack searched either way, degrees (the limit
/// [`Problem::validate`] accepts; converted as it converts it).
const ALPHA_RANGE_DEG: f64 = 30.0;

/// Which control the search moves (the others follow from the equilibrium).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControlVariable {
    /// CL in [−cl_max, cl_max].
    LiftCoefficient,
    /// α in [−30°, 30°].
    Alpha,
    /// δe in [−elevator_limit, +elevator_limit].
    Elevator,
}

impl ControlVariable {
    /// The searched range of the control, in its own units (CL or rad).
    pub fn range(self, sail: &SailBody) -> (f64, f64) {
        match self {
            ControlVariable::LiftCoefficient => (-sail.cl_max, sail.cl_max),
            ControlVariable::Alpha => {
                let a = ALPHA_RANGE_DEG.to_radians();
                (-a, a)
            }
            ControlVariable::Elevator => (-sail.elevator_limit_rad, sail.elevator_limit_rad),
        }
    }

    /// The control mode that holds this variable at `value`.
    pub fn mode(self, value: f64) -> ControlMode {
        match self {
            ControlVariable::LiftCoefficient => ControlMode::LiftCoefficient(value),
            ControlVariable::Alpha => ControlMode::Alpha(value),
            ControlVariable::Elevator => ControlMode::Elevator(value),
        }
    }

    /// What stops the search at an end of the range: the sail's own limit
    /// when the range is that limit (CL_max, the elevator's travel), else the
    /// range itself.
    fn range_end_binding(self) -> Binding {
        match self {
            ControlVariable::LiftCoefficient => Binding::CLMax,
            ControlVariable::Alpha => Binding::ControlRange,
            ControlVariable::Elevator => Binding::ElevatorLimit,
        }
    }
}

/// What limits the best setting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Binding {
    /// Interior maximum of the drift (no constraint active).
    None,
    /// The sail's lift coefficient reaches CL_max.
    CLMax,
    /// A strip's section lift coefficient reaches the section cl_max.
    SectionClMax,
    /// The elevator reaches its travel.
    ElevatorLimit,
    /// The tether would go slack (its vertical pull on the balloon reaches zero).
    TautTether,
    /// End of the searched control range (α ±30°, or the full elevator/CL
    /// range when nothing else binds), or the edge of the part of it where
    /// the solver converges (a failure that names no constraint).
    ControlRange,
}

impl Binding {
    /// Snake-case name, as on the wire.
    pub fn as_str(&self) -> &'static str {
        match self {
            Binding::None => "none",
            Binding::CLMax => "cl_max",
            Binding::SectionClMax => "section_cl_max",
            Binding::ElevatorLimit => "elevator_limit",
            Binding::TautTether => "taut_tether",
            Binding::ControlRange => "control_range",
        }
    }
}

impl std::fmt::Display for Binding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The best setting found.
#[derive(Debug, Clone)]
pub struct Optimum {
    pub equilibrium: Equilibrium,
    /// The setting, in the variable's mode.
    pub control: ControlMode,
    pub binding: Binding,
    /// Equilibrium solves spent.
    pub solves: usize,
}

/// The setting of `variable` that maximises the signed cross-wind drift
/// [`State::cross_wind_drift_mps`] over its range, among the feasible
/// equilibria: converged, no stall, no section stall, no elevator
/// saturation, taut tether. `problem.control` is ignored.
///
/// Errors: the problem's own faults ([`EquilibriumError::Invalid`],
/// [`EquilibriumError::NoFloat`]) and [`EquilibriumError::Stopped`]
/// at once; when no scanned setting is feasible, the last solver error if
/// none converged, else [`EquilibriumError::NoFeasibleSetting`] naming the
/// constraints the samples violate.
pub fn maximize_cross_wind_drift(
    problem: &Problem,
    variable: ControlVariable,
    options: &SolverOptions,
) -> Result<Optimum, EquilibriumError> {
    let (lo, hi) = variable.range(&problem.sail);
    let mut p = problem.clone();
    p.control = variable.mode(0.5 * (lo + hi));
    p.validate()?;
    let mut search = Search {
        problem: p,
        variable,
        options,
        solves: 0,
        converged: Vec::new(),
        span: hi - lo,
        any_converged: false,
        last_error: None,
    };

    // 1. Coarse scan, low to high, each solve warm-started from the last converged state.
    let mut samples = Vec::with_capacity(SCAN_SAMPLES);
    for k in 0..SCAN_SAMPLES {
        let x = if k + 1 == SCAN_SAMPLES {
            hi
        } else {
            (lo + (hi - lo) * k as f64 / (SCAN_SAMPLES - 1) as f64).clamp(lo, hi)
        };
        samples.push((x, search.evaluate(x)?));
    }
    let best = samples
        .iter()
        .enumerate()
        .filter_map(|(i, (_, point))| match point {
            Point::Feasible(f) => Some((i, f)),
            Point::Infeasible(_) => None,
        })
        .reduce(|best, c| if c.1.drift > best.1.drift { c } else { best })
        .map(|(i, f)| (i, f.clone()));
    let Some((i, centre)) = best else {
        return Err(search.no_feasible_setting(lo, hi, &samples));
    };
    let centre_x = centre.x;
    let mut candidates: Vec<Candidate> = Vec::new();

    // 2. Each side of the best sample: a feasible neighbour, an end of the
    // range, or a feasibility boundary found by bisection.
    let left = if i == 0 {
        Edge::End
    } else {
        search.side(&centre, &samples[i - 1])?
    };
    let right = if i + 1 == SCAN_SAMPLES {
        Edge::End
    } else {
        search.side(&centre, &samples[i + 1])?
    };
    let end_binding = variable.range_end_binding();
    let (a, left_limit) = match left {
        Edge::End => (centre_x, Some((centre.clone(), end_binding))),
        Edge::Sample(x) => (x, None),
        Edge::Boundary(f, b) => (f.x, Some((f, b))),
    };
    let (c, right_limit) = match right {
        Edge::End => (centre_x, Some((centre.clone(), end_binding))),
        Edge::Sample(x) => (x, None),
        Edge::Boundary(f, b) => (f.x, Some((f, b))),
    };

    // 3. Does the drift still rise into a limit? One probe just inside it.
    let probe = MAXIMUM_TOLERANCE * search.span;
    let mut rising_into_limit = false;
    for (limit, inward) in [(&left_limit, 1.0), (&right_limit, -1.0)] {
        let Some((f, binding)) = limit else { continue };
        let inner = if inward > 0.0 {
            (f.x + probe).min(c)
        } else {
            (f.x - probe).max(a)
        };
        let rising = if inner == f.x {
            true
        } else {
            match search.evaluate(inner)? {
                Point::Feasible(g) => {
                    let rising = f.drift >= g.drift;
                    candidates.push(Candidate {
                        point: g,
                        binding: Binding::None,
                    });
                    rising
                }
                // Infeasible just inside a limit: the limit is all there is.
                Point::Infeasible(_) => true,
            }
        };
        if rising && f.drift >= centre.drift {
            rising_into_limit = true;
        }
        candidates.push(Candidate {
            point: f.clone(),
            binding: *binding,
        });
    }
    // Otherwise the maximum is inside [a, c]: Brent's method.
    let tolerance = MAXIMUM_TOLERANCE * search.span;
    if !rising_into_limit
        && c > a
        && let Some(interior) = search.brent_max(a, c, &centre, tolerance)?
    {
        candidates.push(Candidate {
            point: interior,
            binding: Binding::None,
        });
    }
    // 4. The best feasible point evaluated; of equals, a limit (the centre
    // itself is the limit when it sits at the end of the range).
    let best = candidates.into_iter().fold(
        Candidate {
            point: centre,
            binding: Binding::None,
        },
        |best, c| {
            let better = c.point.drift > best.point.drift
                || (c.point.drift == best.point.drift
                    && best.binding == Binding::None
                    && c.binding != Binding::None);
            if better { c } else { best }
        },
    );
    Ok(Optimum {
        control: variable.mode(best.point.x),
        equilibrium: *best.point.equilibrium,
        binding: best.binding,
        solves: search.solves,
    })
}

/// A converged equilibrium within every limit.
#[derive(Debug, Clone)]
struct Feasible {
    x: f64,
    drift: f64,
    equilibrium: Box<Equilibrium>,
}

/// Why a setting is infeasible.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Violation {
    Constraint(Binding),
    /// The solver failed for another reason (the error is kept as the search's last).
    Failed,
}

impl Violation {
    /// The binding named by the violation just past a feasibility boundary.
    /// A solver failure there (no constraint known) ends what the search
    /// can reach: reported as the end of the control range.
    fn binding(self) -> Binding {
        match self {
            Violation::Constraint(b) => b,
            Violation::Failed => Binding::ControlRange,
        }
    }
}

#[derive(Debug, Clone)]
enum Point {
    Feasible(Feasible),
    Infeasible(Violation),
}

/// One side of the best sample's bracket.
enum Edge {
    /// The best sample is at the end of the control range.
    End,
    /// A feasible neighbouring sample, at this setting.
    Sample(f64),
    /// The last feasible point before a violated constraint.
    Boundary(Feasible, Binding),
}

struct Candidate {
    point: Feasible,
    binding: Binding,
}

struct Search<'a> {
    problem: Problem,
    variable: ControlVariable,
    options: &'a SolverOptions,
    solves: usize,
    /// Every converged state (feasible or not) with its setting: warm starts.
    converged: Vec<(f64, State)>,
    span: f64,
    /// Whether any solve converged, and the last solver error.
    any_converged: bool,
    last_error: Option<EquilibriumError>,
}

impl Search<'_> {
    /// Solves at setting `x`, warm-started from the nearest converged state.
    fn evaluate(&mut self, x: f64) -> Result<Point, EquilibriumError> {
        self.problem.control = self.variable.mode(x);
        let nearest = self
            .converged
            .iter()
            .map(|(xs, s)| ((xs - x).abs(), s))
            .reduce(|best, c| if c.0 < best.0 { c } else { best })
            .map(|(_, s)| s);
        self.solves += 1;
        let result = match nearest {
            Some(s) => self.problem.solve_from(self.options, s),
            None => self.problem.solve(self.options),
        };
        let eq = match result {
            Ok(eq) => eq,
            Err(e @ EquilibriumError::Stopped { .. })
            | Err(e @ EquilibriumError::Invalid(_))
            | Err(e @ EquilibriumError::NoFloat(_)) => return Err(e),
            Err(e @ EquilibriumError::SlackTether { .. }) => {
                self.last_error = Some(e);
                return Ok(Point::Infeasible(Violation::Constraint(
                    Binding::TautTether,
                )));
            }
            Err(e) => {
                self.last_error = Some(e);
                return Ok(Point::Infeasible(Violation::Failed));
            }
        };
        self.any_converged = true;
        self.converged.push((x, eq.state.clone()));
        let flags = eq.flags;
        let violated = if flags.stall {
            Some(Binding::CLMax)
        } else if flags.section_stall {
            Some(Binding::SectionClMax)
        } else if flags.elevator_saturated {
            Some(Binding::ElevatorLimit)
        } else if eq.state.tension_on_balloon_n.z >= 0.0 {
            Some(Binding::TautTether)
        } else {
            None
        };
        Ok(match violated {
            Some(b) => Point::Infeasible(Violation::Constraint(b)),
            None => Point::Feasible(Feasible {
                x,
                drift: eq.state.cross_wind_drift_mps(),
                equilibrium: Box::new(eq),
            }),
        })
    }

    /// The side of the bracket towards `neighbour` from the feasible centre.
    fn side(
        &mut self,
        centre: &Feasible,
        neighbour: &(f64, Point),
    ) -> Result<Edge, EquilibriumError> {
        match &neighbour.1 {
            Point::Feasible(_) => Ok(Edge::Sample(neighbour.0)),
            Point::Infeasible(v) => {
                let (f, v) = self.bisect(centre, neighbour.0, *v)?;
                Ok(Edge::Boundary(f, v.binding()))
            }
        }
    }

    /// Bisection between a feasible and an infeasible setting to the
    /// feasibility boundary: the feasible end and the violation at the other.
    fn bisect(
        &mut self,
        feasible: &Feasible,
        mut infeasible_x: f64,
        mut violation: Violation,
    ) -> Result<(Feasible, Violation), EquilibriumError> {
        let mut good = feasible.clone();
        for _ in 0..BISECTION_ITERATIONS {
            if (infeasible_x - good.x).abs() < BOUNDARY_TOLERANCE * self.span {
                break;
            }
            let mid = 0.5 * (good.x + infeasible_x);
            match self.evaluate(mid)? {
                Point::Feasible(f) => good = f,
                Point::Infeasible(v) => {
                    infeasible_x = mid;
                    violation = v;
                }
            }
        }
        Ok((good, violation))
    }

    /// Brent's method for the largest drift on [a, b], starting from the
    /// feasible `start` inside it (infeasible probes count as −∞). The best
    /// feasible point it evaluated, if any.
    fn brent_max(
        &mut self,
        mut a: f64,
        mut b: f64,
        start: &Feasible,
        tol: f64,
    ) -> Result<Option<Feasible>, EquilibriumError> {
        const CGOLD: f64 = 0.381_966_011_250_105_1;
        let mut best: Option<Feasible> = None;
        // Minimise g = −drift.
        let (mut x, mut fx) = if start.x > a && start.x < b {
            (start.x, -start.drift)
        } else {
            let x = a + CGOLD * (b - a);
            let fx = self.value(x, &mut best)?;
            (x, fx)
        };
        let (mut w, mut fw, mut v, mut fv) = (x, fx, x, fx);
        let (mut d, mut e) = (0.0f64, 0.0f64);
        for _ in 0..BRENT_ITERATIONS {
            let xm = 0.5 * (a + b);
            let tol1 = tol + 1e-12 * x.abs();
            let tol2 = 2.0 * tol1;
            if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
                break;
            }
            let golden = |x: f64| {
                let e = if x >= xm { a - x } else { b - x };
                (e, CGOLD * e)
            };
            if e.abs() > tol1 {
                let r = (x - w) * (fx - fv);
                let mut q = (x - v) * (fx - fw);
                let mut p = (x - v) * q - (x - w) * r;
                q = 2.0 * (q - r);
                if q > 0.0 {
                    p = -p;
                }
                q = q.abs();
                let e_previous = e;
                e = d;
                let parabola_ok = p.is_finite()
                    && q.is_finite()
                    && p.abs() < (0.5 * q * e_previous).abs()
                    && p > q * (a - x)
                    && p < q * (b - x);
                if parabola_ok {
                    d = p / q;
                    let u = x + d;
                    if u - a < tol2 || b - u < tol2 {
                        d = tol1.copysign(xm - x);
                    }
                } else {
                    (e, d) = golden(x);
                }
            } else {
                (e, d) = golden(x);
            }
            let u = if d.abs() >= tol1 {
                x + d
            } else {
                x + tol1.copysign(d)
            };
            let fu = self.value(u, &mut best)?;
            if fu <= fx {
                if u >= x {
                    a = x;
                } else {
                    b = x;
                }
                (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
            } else {
                if u < x {
                    a = u;
                } else {
                    b = u;
                }
                if fu <= fw || w == x {
                    (v, fv, w, fw) = (w, fw, u, fu);
                } else if fu <= fv || v == x || v == w {
                    (v, fv) = (u, fu);
                }
            }
        }
        Ok(best)
    }

    /// −drift at `x` (+∞ when infeasible), keeping the best feasible point.
    fn value(&mut self, x: f64, best: &mut Option<Feasible>) -> Result<f64, EquilibriumError> {
        match self.evaluate(x)? {
            Point::Feasible(f) => {
                let g = -f.drift;
                if best.as_ref().is_none_or(|b| f.drift > b.drift) {
                    *best = Some(f);
                }
                Ok(g)
            }
            Point::Infeasible(_) => Ok(f64::INFINITY),
        }
    }
}

impl Search<'_> {
    /// The error when no scanned setting is feasible: the last solver error
    /// if none converged, else what the converged ones violate.
    fn no_feasible_setting(&self, lo: f64, hi: f64, samples: &[(f64, Point)]) -> EquilibriumError {
        if !self.any_converged
            && let Some(e) = &self.last_error
        {
            return e.clone();
        }
        let mut parts: Vec<String> = [
            Binding::CLMax,
            Binding::SectionClMax,
            Binding::ElevatorLimit,
            Binding::TautTether,
        ]
        .iter()
        .filter_map(|b| {
            let n = samples
                .iter()
                .filter(|(_, p)| matches!(p, Point::Infeasible(Violation::Constraint(c)) if c == b))
                .count();
            (n > 0).then(|| format!("{n} violate {}", b.as_str()))
        })
        .collect();
        let failed = samples
            .iter()
            .filter(|(_, p)| matches!(p, Point::Infeasible(Violation::Failed)))
            .count();
        if failed > 0 {
            parts.push(format!("{failed} do not converge"));
        }
        let (name, scale) = match self.variable {
            ControlVariable::LiftCoefficient => ("CL", 1.0),
            ControlVariable::Alpha => ("α (°)", 180.0 / std::f64::consts::PI),
            ControlVariable::Elevator => ("δe (°)", 180.0 / std::f64::consts::PI),
        };
        EquilibriumError::NoFeasibleSetting {
            reason: format!(
                "no {name} in [{:.4}, {:.4}] gives a feasible equilibrium: of {} settings scanned, {}",
                lo * scale,
                hi * scale,
                samples.len(),
                parts.join(", ")
            ),
        }
    }
}
