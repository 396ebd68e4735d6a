//! Sweeps on the wire: a base analysis request and the points to vary it at
//! — a grid (JSON pointers into the request × value lists), a list of
//! candidates (each a set of pointer → value), or candidates crossed with a
//! grid — and one entry per point: its coordinates and either the analysis
//! or an error, so that one failed point never fails the sweep.
//!
//! Points are numbered in input order: candidates outermost, then the grid
//! axes with the last one varying fastest (row-major, like nested loops).

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use super::diagnostics::Failure;
use super::estimate::EstimateResponse;
use super::request::AnalysisRequest;
use super::response::AnalysisResponse;
use super::{FieldError, InputError, from_value};

/// A parametric study: `base` varied over `candidates` × `grid`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    /// The analysis request every point starts from.
    #[schema(value_type = AnalysisRequest)]
    pub base: Value,
    /// Explicit candidates, each a set of JSON pointers into `base` with their values.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub candidates: Vec<Candidate>,
    /// Grid axes: every combination of their values (last axis fastest), for each candidate.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub grid: Vec<GridAxis>,
    /// What each point reports.
    #[serde(default)]
    pub output: SweepOutput,
    /// Also give the chapter-3 closed-form estimate at each point.
    #[serde(default)]
    pub estimate: bool,
}

/// One candidate: the values it sets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Candidate {
    /// A name for the candidate in the results (default: its position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// JSON pointer into the request → value to put there.
    #[schema(value_type = std::collections::BTreeMap<String, Value>)]
    pub set: Map<String, Value>,
}

/// One axis of the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct GridAxis {
    /// JSON pointer into the request, e.g. `/control/value` or `/sail/mass_kg`.
    pub pointer: String,
    /// The values the axis takes, in order.
    #[schema(value_type = Vec<Value>)]
    pub values: Vec<Value>,
}

/// The report of each point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SweepOutput {
    /// The whole analysis response.
    #[default]
    Full,
    /// A flat record of the headline numbers (as in the CSV).
    Summary,
}

/// Most distinct fields one sweep may set.
pub const MAX_FIELDS: usize = 64;

/// One planned point: where it sits in the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedPoint {
    pub index: usize,
    pub candidate: Option<usize>,
    /// Pointer → value of everything this point sets, candidate first.
    pub coordinates: Map<String, Value>,
}

/// A validated sweep: its base and its points.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    pub base: Value,
    pub labels: Vec<String>,
    pub points: Vec<PlannedPoint>,
    pub output: SweepOutput,
    pub estimate: bool,
    /// The base or a point asks for the dynamics: the table gets the least-damped mode's columns.
    pub dynamics: bool,
    /// The grid's last axis is the control value: neighbours continue from each other.
    pub along_control: bool,
}

impl SweepRequest {
    /// Checks the base and every pointer and lists the points.
    pub fn plan(&self, max_points: usize) -> Result<SweepPlan, InputError> {
        self.plan_shard(max_points, None)
    }

    /// As [`Self::plan`], listing only shard `I` of `N`: a contiguous block
    /// of the points (continuation along the control still works), indices kept.
    pub fn plan_shard(
        &self,
        max_points: usize,
        shard: Option<(usize, usize)>,
    ) -> Result<SweepPlan, InputError> {
        self.check_base()?;
        // Sizes first: they are cheap, and they bound the work that follows.
        self.check_sizes()?;
        let (cells, total) = self.count(max_points)?;
        self.check_fields()?;
        let range = shard_range(total, shard)?;
        Ok(SweepPlan {
            base: self.base.clone(),
            labels: self
                .candidates
                .iter()
                .enumerate()
                .map(|(i, c)| c.label.clone().unwrap_or_else(|| i.to_string()))
                .collect(),
            points: range.map(|index| self.point(index, cells)).collect(),
            output: self.output,
            estimate: self.estimate,
            dynamics: self.base.get("dynamics") == Some(&Value::Bool(true))
                || self
                    .candidates
                    .iter()
                    .any(|c| c.set.contains_key("/dynamics"))
                || self.grid.iter().any(|a| a.pointer == "/dynamics"),
            along_control: self
                .grid
                .last()
                .is_some_and(|a| a.pointer == "/control/value"),
        })
    }

    /// The base must be a valid request on its own; its errors point under `/base`.
    fn check_base(&self) -> Result<(), InputError> {
        match from_value::<AnalysisRequest>(self.base.clone()) {
            Err(InputError::Invalid(errors)) => Err(InputError::Invalid(
                errors
                    .into_iter()
                    .map(|e| FieldError {
                        pointer: format!("/base{}", e.pointer),
                        message: e.message,
                    })
                    .collect(),
            )),
            _ => Ok(()),
        }
    }

    /// No empty axis, no candidate that sets nothing.
    fn check_sizes(&self) -> Result<(), InputError> {
        let mut errors = Vec::new();
        for (i, axis) in self.grid.iter().enumerate() {
            if axis.values.is_empty() {
                errors.push(FieldError {
                    pointer: format!("/grid/{i}/values"),
                    message: "an axis needs at least one value".into(),
                });
            }
        }
        for (c, cand) in self.candidates.iter().enumerate() {
            if cand.set.is_empty() {
                errors.push(FieldError {
                    pointer: format!("/candidates/{c}/set"),
                    message: "a candidate sets at least one field".into(),
                });
            }
        }
        invalid_if_any(errors)
    }

    /// The grid cells and all the points (cells × candidates), within `1..=max_points`.
    fn count(&self, max_points: usize) -> Result<(usize, usize), InputError> {
        let cells = self
            .grid
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.values.len()));
        let total = cells.and_then(|n| n.checked_mul(self.candidates.len().max(1)));
        match (cells, total) {
            (Some(cells), Some(n)) if (1..=max_points).contains(&n) => Ok((cells, n)),
            _ => Err(InputError::field(
                "",
                format!(
                    "a sweep has 1–{max_points} points (candidates × grid values); this one has {}",
                    total.map_or("more than 2^64".to_string(), |n| n.to_string())
                ),
            )),
        }
    }

    /// Every field an axis or a candidate sets can be set, and none is set twice.
    fn check_fields<'a>(&'a self) -> Result<(), InputError> {
        let mut errors = Vec::new();
        // Each distinct field is checked once (a probe parses the whole base).
        let mut checked: Vec<(&str, Result<(), String>)> = Vec::new();
        let mut check = |pointer: &'a str, probe: Option<&Value>| -> Result<(), String> {
            if let Some((_, r)) = checked.iter().find(|(p, _)| *p == pointer) {
                return r.clone();
            }
            let r = if checked.len() >= MAX_FIELDS {
                Err(format!("a sweep sets at most {MAX_FIELDS} distinct fields"))
            } else {
                settable(&self.base, pointer, probe)
            };
            checked.push((pointer, r.clone()));
            r
        };
        let mut seen: Vec<&str> = Vec::new();
        for (i, axis) in self.grid.iter().enumerate() {
            let at = format!("/grid/{i}/pointer");
            if let Err(m) = check(&axis.pointer, axis.values.first()) {
                errors.push(FieldError {
                    pointer: at.clone(),
                    message: m,
                });
            }
            if seen.contains(&axis.pointer.as_str()) {
                errors.push(FieldError {
                    pointer: at,
                    message: format!("{} is already an axis", axis.pointer),
                });
            }
            seen.push(&axis.pointer);
        }
        for (c, cand) in self.candidates.iter().enumerate() {
            for (p, v) in &cand.set {
                let at = format!("/candidates/{c}/set/{}", super::pointer_token(p));
                if let Err(m) = check(p, Some(v)) {
                    errors.push(FieldError {
                        pointer: at.clone(),
                        message: m,
                    });
                }
                if seen.contains(&p.as_str()) {
                    errors.push(FieldError {
                        pointer: at,
                        message: format!("{p} is also a grid axis"),
                    });
                }
            }
            if errors.len() > 100 {
                break;
            }
        }
        invalid_if_any(errors)
    }

    /// Point `index`: its candidate's values and its grid cell's (row-major:
    /// the last axis varies fastest).
    fn point(&self, index: usize, cells: usize) -> PlannedPoint {
        let (c, cell) = (index / cells, index % cells);
        let candidate = (!self.candidates.is_empty()).then_some(c);
        let mut coordinates = Map::new();
        if let Some(c) = candidate {
            for (p, v) in &self.candidates[c].set {
                coordinates.insert(p.clone(), v.clone());
            }
        }
        let mut rest = cell;
        let mut picks = vec![0; self.grid.len()];
        for (k, axis) in self.grid.iter().enumerate().rev() {
            picks[k] = rest % axis.values.len();
            rest /= axis.values.len();
        }
        for (axis, &k) in self.grid.iter().zip(&picks) {
            coordinates.insert(axis.pointer.clone(), axis.values[k].clone());
        }
        PlannedPoint {
            index,
            candidate,
            coordinates,
        }
    }
}

fn invalid_if_any(errors: Vec<FieldError>) -> Result<(), InputError> {
    if errors.is_empty() {
        Ok(())
    } else {
        Err(InputError::Invalid(errors))
    }
}

/// The points of shard `I` of `N`: a contiguous block (continuation along the
/// control still works), indices kept.
fn shard_range(
    total: usize,
    shard: Option<(usize, usize)>,
) -> Result<std::ops::Range<usize>, InputError> {
    match shard {
        None => Ok(0..total),
        Some((index, count)) if count > 0 && index < count => {
            // In u128: index × total cannot overflow there.
            let at = |k: usize| (k as u128 * total as u128 / count as u128) as usize;
            Ok(at(index)..at(index + 1))
        }
        Some((index, count)) => Err(InputError::field(
            "--shard",
            format!("expected I/N with 0 ≤ I < N, got {index}/{count}"),
        )),
    }
}

impl SweepPlan {
    /// The request of one point: the base with the point's values put in.
    pub fn request(&self, point: &PlannedPoint) -> Result<AnalysisRequest, InputError> {
        let mut v = self.base.clone();
        for (p, value) in &point.coordinates {
            set(&mut v, p, value.clone());
        }
        from_value(v)
    }

    pub fn label(&self, point: &PlannedPoint) -> Option<String> {
        point.candidate.and_then(|c| self.labels.get(c).cloned())
    }
}

/// Whether `pointer` names a field of `base`, or a field the request knows
/// but `base` leaves to its default (checked by putting `probe` there).
fn settable(base: &Value, pointer: &str, probe: Option<&Value>) -> Result<(), String> {
    if !pointer.starts_with('/') {
        return Err(format!(
            "a JSON pointer into the request starting with '/' is expected, got \"{pointer}\""
        ));
    }
    if base.pointer(pointer).is_some() {
        return Ok(());
    }
    let (parent, _) = pointer.rsplit_once('/').unwrap_or(("", pointer));
    if !matches!(base.pointer(parent), Some(Value::Object(_))) {
        return Err(format!(
            "{pointer} is not in the base request, and its parent {parent} is not an object there"
        ));
    }
    let mut doc = base.clone();
    set(&mut doc, pointer, probe.cloned().unwrap_or(Value::Null));
    match from_value::<AnalysisRequest>(doc) {
        Err(InputError::Invalid(errors))
            if errors.iter().any(|e| {
                e.message.contains("unknown field") && pointer.starts_with(&e.pointer)
            }) =>
        {
            Err(format!("{pointer} is not a field of the analysis request"))
        }
        _ => Ok(()),
    }
}

/// Puts `value` at `pointer` (checked by [`settable`]).
fn set(doc: &mut Value, pointer: &str, value: Value) {
    if let Some(slot) = doc.pointer_mut(pointer) {
        *slot = value;
        return;
    }
    let (parent, last) = pointer.rsplit_once('/').unwrap_or(("", pointer));
    let key = last.replace("~1", "/").replace("~0", "~");
    if let Some(Value::Object(m)) = doc.pointer_mut(parent) {
        m.insert(key, value);
    }
}

/// The headline numbers of one point (the CSV's columns).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct PointSummary {
    /// Lattice angle of attack at the trim, degrees (`trim.alpha_deg`).
    pub alpha_deg: f64,
    /// Elevator deflection at the trim, degrees (`trim.elevator_deg`).
    pub elevator_deg: f64,
    /// Lift coefficient at the trim (`trim.CL`).
    pub CL: f64,
    /// Drag coefficient at the trim (`trim.CD`).
    pub CD: f64,
    /// Roll of the span out of the vertical, degrees (`trim.theta_x_deg`).
    pub theta_x_deg: f64,
    /// Tether pull on the balloon across the wind, N (`guidance.cross_wind_force_n`).
    pub cross_wind_force_n: f64,
    /// Tether tension at the balloon, N (`guidance.tether_tension_n`).
    pub tether_tension_n: f64,
    /// Balloon velocity relative to its air across the wind, m/s (`drift.cross_wind_mps`).
    pub cross_wind_drift_mps: f64,
    /// Balloon velocity relative to its air along the wind, m/s (`drift.along_wind_mps`).
    pub along_wind_drift_mps: f64,
    /// Full-model static margin, reference chords (`stability.static_margin`).
    pub static_margin: f64,
    /// Tether-corrected closed-form static margin (`stability.closed_form_static_margin`).
    pub closed_form_static_margin: f64,
    /// Statically stable in all three axes (`stability.stable`).
    pub stable: bool,
    /// Spanwise distance from the tether point to the centre of mass, m.
    pub mass_arm_m: f64,
    /// Spanwise distance from the tether point to the centre of lift, m.
    pub lift_arm_m: f64,
    /// Geometric altitude of the sail's centre of mass, m.
    pub sail_altitude_m: f64,
    /// Geometric altitude of the balloon, m.
    pub balloon_altitude_m: f64,
    /// Dynamic pressure at the sail, Pa.
    pub dynamic_pressure_pa: f64,
    /// Sail speed relative to its air, m/s.
    pub airspeed_mps: f64,
    /// Largest section cl (VLM) or CL (derivative model).
    pub max_section_cl: f64,
    /// The area the coefficients refer to, m².
    pub reference_area_m2: f64,
    /// |CL| above `cl_max`.
    pub stall: bool,
    /// A strip's |cl| above `section_cl_max`.
    pub section_stall: bool,
    /// |δe| beyond the elevator limit.
    pub elevator_saturated: bool,
    /// An altitude outside the wind table.
    pub outside_wind_table: bool,
    /// Newton iterations of the final solve.
    pub iterations: usize,
    /// Control mode `max_cross_wind_drift`: the constraint that binds at the optimum.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub binding_constraint: Option<super::response::BindingConstraint>,
    /// With dynamics: every non-neutral mode decays (`stability.dynamically_stable`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dynamically_stable: Option<bool>,
    /// With dynamics: the name of the least-damped mode.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damped_mode: Option<String>,
    /// With dynamics: the least-damped mode's damping ratio −σ/|λ| (negative when it grows).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damping_ratio: Option<f64>,
    /// With dynamics: the least-damped mode's σ, 1/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damped_real_per_s: Option<f64>,
    /// With dynamics: the least-damped mode's ω, rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damped_imaginary_per_s: Option<f64>,
    /// With dynamics: the least-damped mode's period, s (absent for a real mode).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damped_period_s: Option<f64>,
    /// With dynamics: the least-damped mode's time to half amplitude, s (absent when it grows).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damped_time_to_half_s: Option<f64>,
    /// With dynamics: the least-damped mode's time to double amplitude, s (absent when it decays).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_damped_time_to_double_s: Option<f64>,
}

impl PointSummary {
    pub fn of(r: &AnalysisResponse) -> PointSummary {
        let least = r.dynamics.as_ref().and_then(|d| d.least_damped());
        PointSummary {
            alpha_deg: r.trim.alpha_deg,
            elevator_deg: r.trim.elevator_deg,
            CL: r.trim.CL,
            CD: r.trim.CD,
            theta_x_deg: r.trim.theta_x_deg,
            cross_wind_force_n: r.guidance.cross_wind_force_n,
            tether_tension_n: r.guidance.tether_tension_n,
            cross_wind_drift_mps: r.drift.cross_wind_mps,
            along_wind_drift_mps: r.drift.along_wind_mps,
            static_margin: r.stability.static_margin,
            closed_form_static_margin: r.stability.closed_form_static_margin,
            stable: r.stability.stable,
            mass_arm_m: r.stability.mass_arm_m,
            lift_arm_m: r.stability.lift_arm_m,
            sail_altitude_m: r.state.sail_altitude_m,
            balloon_altitude_m: r.state.balloon_altitude_m,
            dynamic_pressure_pa: r.state.dynamic_pressure_pa,
            airspeed_mps: r.state.airspeed_mps,
            max_section_cl: r.aero.max_section_cl,
            reference_area_m2: r.aero.reference_area_m2,
            stall: r.flags.stall,
            section_stall: r.flags.section_stall,
            elevator_saturated: r.flags.elevator_saturated,
            outside_wind_table: r.flags.outside_wind_table,
            iterations: r.solver.iterations,
            binding_constraint: r.optimum.as_ref().map(|o| o.binding_constraint),
            dynamically_stable: r.stability.dynamically_stable,
            least_damped_mode: least.map(|m| m.name.clone()),
            least_damping_ratio: least.map(|m| m.damping_ratio),
            least_damped_real_per_s: least.map(|m| m.eigenvalue_per_s[0]),
            least_damped_imaginary_per_s: least.map(|m| m.eigenvalue_per_s[1]),
            least_damped_period_s: least.and_then(|m| m.period_s),
            least_damped_time_to_half_s: least.and_then(|m| m.time_to_half_s),
            least_damped_time_to_double_s: least.and_then(|m| m.time_to_double_s),
        }
    }
}

/// One point of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SweepResult {
    /// Position in input order (candidates outermost, the last grid axis fastest).
    pub index: usize,
    /// The candidate's label, when the sweep has candidates.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub candidate: Option<String>,
    /// JSON pointer → value of everything this point sets.
    #[schema(value_type = std::collections::BTreeMap<String, Value>)]
    pub coordinates: Map<String, Value>,
    /// The analysis (`output: full`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub result: Option<AnalysisResponse>,
    /// The headline numbers (`output: summary`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub summary: Option<PointSummary>,
    /// The closed-form estimate (`estimate: true`; absent when it has no answer).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub estimate: Option<EstimateResponse>,
    /// Why this point has no analysis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<Failure>,
}

/// A whole sweep, in input order (the answer without streaming).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SweepResponse {
    /// Points in the sweep.
    pub points: usize,
    /// Points with an analysis.
    pub succeeded: usize,
    /// Points with an `error` entry.
    pub failed: usize,
    /// Wall time of the sweep, s.
    pub elapsed_s: f64,
    /// One entry per point, in input order.
    pub results: Vec<SweepResult>,
}
