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

use super::analysis::{AnalysisError, AnalysisRequest, AnalysisResponse};
use super::estimate::EstimateResponse;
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
    pub candidates: Vec<CandidateDto>,
    /// Grid axes: every combination of their values (last axis fastest), for each candidate.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub grid: Vec<GridAxisDto>,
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
pub struct CandidateDto {
    /// A name for the candidate in the results (default: its position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// JSON pointer into the request → value to put there.
    #[schema(value_type = Object)]
    pub set: Map<String, Value>,
}

/// One axis of the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct GridAxisDto {
    /// JSON pointer into the request, e.g. `/control/value` or `/sail/mass_kg`.
    pub pointer: String,
    /// The values the axis takes, in order.
    #[schema(value_type = Vec<Object>)]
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
    pub fn plan_shard<'a>(
        &'a self,
        max_points: usize,
        shard: Option<(usize, usize)>,
    ) -> Result<SweepPlan, InputError> {
        if let Err(InputError::Invalid(errors)) = from_value::<AnalysisRequest>(self.base.clone()) {
            return Err(InputError::Invalid(
                errors
                    .into_iter()
                    .map(|e| FieldError {
                        pointer: format!("/base{}", e.pointer),
                        message: e.message,
                    })
                    .collect(),
            ));
        }
        // Sizes first: they are cheap, and they bound the work that follows.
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
        if !errors.is_empty() {
            return Err(InputError::Invalid(errors));
        }
        let cells = self
            .grid
            .iter()
            .try_fold(1usize, |n, a| n.checked_mul(a.values.len()));
        let total = cells.and_then(|n| n.checked_mul(self.candidates.len().max(1)));
        let total = match total {
            Some(n) if (1..=max_points).contains(&n) => n,
            _ => {
                return Err(InputError::field(
                    "",
                    format!(
                        "a sweep has 1–{max_points} points (candidates × grid values); this one has {}",
                        total.map_or("more than 2^64".to_string(), |n| n.to_string())
                    ),
                ));
            }
        };
        let cells = cells.unwrap_or(1);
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
        if !errors.is_empty() {
            return Err(InputError::Invalid(errors));
        }
        let range = match shard {
            None => 0..total,
            Some((index, count)) if count > 0 && index < count => {
                // In u128: index × total cannot overflow there.
                let at = |k: usize| (k as u128 * total as u128 / count as u128) as usize;
                at(index)..at(index + 1)
            }
            Some((index, count)) => {
                return Err(InputError::field(
                    "--shard",
                    format!("expected I/N with 0 ≤ I < N, got {index}/{count}"),
                ));
            }
        };
        let mut points = Vec::with_capacity(range.len());
        for index in range {
            let (c, cell) = (index / cells, index % cells);
            let candidate = (!self.candidates.is_empty()).then_some(c);
            let mut coordinates = Map::new();
            if let Some(c) = candidate {
                for (p, v) in &self.candidates[c].set {
                    coordinates.insert(p.clone(), v.clone());
                }
            }
            // Row-major: the last axis varies fastest.
            let mut rest = cell;
            let mut picks = vec![0; self.grid.len()];
            for (k, axis) in self.grid.iter().enumerate().rev() {
                picks[k] = rest % axis.values.len();
                rest /= axis.values.len();
            }
            for (axis, &k) in self.grid.iter().zip(&picks) {
                coordinates.insert(axis.pointer.clone(), axis.values[k].clone());
            }
            points.push(PlannedPoint {
                index,
                candidate,
                coordinates,
            });
        }
        Ok(SweepPlan {
            base: self.base.clone(),
            labels: self
                .candidates
                .iter()
                .enumerate()
                .map(|(i, c)| c.label.clone().unwrap_or_else(|| i.to_string()))
                .collect(),
            points,
            output: self.output,
            estimate: self.estimate,
            along_control: self
                .grid
                .last()
                .is_some_and(|a| a.pointer == "/control/value"),
        })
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

/// A point that produced no analysis: a problem-details object without the
/// HTTP status (the sweep itself succeeded).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct PointErrorDto {
    /// `/problems/invalid-request`, `/problems/malformed-json`, `/problems/no-equilibrium`,
    /// `/problems/deadline-exceeded`, `/problems/shutting-down` or `/problems/internal`.
    #[serde(rename = "type")]
    pub kind: String,
    pub title: String,
    pub detail: String,
    /// For an invalid point: each offending field by JSON pointer into the point's request.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub errors: Vec<FieldError>,
    /// For a point with no equilibrium: the solver's diagnostics.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub diagnostics: Option<Map<String, Value>>,
}

impl PointErrorDto {
    pub fn from_input(e: InputError) -> PointErrorDto {
        match e {
            InputError::Malformed(m) => PointErrorDto {
                kind: "/problems/malformed-json".into(),
                title: "Malformed JSON".into(),
                detail: m,
                errors: Vec::new(),
                diagnostics: None,
            },
            InputError::Invalid(errors) => PointErrorDto {
                kind: "/problems/invalid-request".into(),
                title: "Invalid request".into(),
                detail: super::InputError::Invalid(errors.clone()).to_string(),
                errors,
                diagnostics: None,
            },
        }
    }

    pub fn from_analysis(e: AnalysisError) -> PointErrorDto {
        match e {
            AnalysisError::Input(i) => PointErrorDto::from_input(i),
            AnalysisError::NoEquilibrium {
                message,
                diagnostics,
            } => PointErrorDto {
                kind: "/problems/no-equilibrium".into(),
                title: "No equilibrium".into(),
                detail: message,
                errors: Vec::new(),
                diagnostics: Some(diagnostics),
            },
            AnalysisError::Deadline => PointErrorDto::deadline(),
        }
    }

    pub fn shutting_down() -> PointErrorDto {
        PointErrorDto {
            kind: "/problems/shutting-down".into(),
            title: "Shutting down".into(),
            detail: "the service began shutting down before this point started; retry it".into(),
            errors: Vec::new(),
            diagnostics: None,
        }
    }

    pub fn deadline() -> PointErrorDto {
        PointErrorDto {
            kind: "/problems/deadline-exceeded".into(),
            title: "Deadline exceeded".into(),
            detail: "the point did not finish within the service's deadline".into(),
            errors: Vec::new(),
            diagnostics: None,
        }
    }
}

/// The headline numbers of one point (the CSV's columns).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct PointSummaryDto {
    pub alpha_deg: f64,
    pub elevator_deg: f64,
    pub CL: f64,
    pub CD: f64,
    pub theta_x_deg: f64,
    pub cross_wind_force_n: f64,
    pub tether_tension_n: f64,
    pub cross_wind_drift_mps: f64,
    pub along_wind_drift_mps: f64,
    pub static_margin: f64,
    pub closed_form_static_margin: f64,
    pub stable: bool,
    /// Spanwise distances from the tether point to the centres of mass and lift, m.
    pub mass_arm_m: f64,
    pub lift_arm_m: f64,
    pub sail_altitude_m: f64,
    pub balloon_altitude_m: f64,
    pub dynamic_pressure_pa: f64,
    pub airspeed_mps: f64,
    pub max_section_cl: f64,
    pub reference_area_m2: f64,
    pub stall: bool,
    pub section_stall: bool,
    pub elevator_saturated: bool,
    pub outside_wind_table: bool,
    pub iterations: usize,
    /// Control mode `max_cross_wind_drift`: the constraint that binds at the optimum.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub binding_constraint: Option<String>,
}

impl PointSummaryDto {
    pub fn of(r: &AnalysisResponse) -> PointSummaryDto {
        PointSummaryDto {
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
            binding_constraint: r.optimum.as_ref().map(|o| o.binding_constraint.clone()),
        }
    }
}

/// One point of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SweepResultDto {
    /// Position in input order (candidates outermost, the last grid axis fastest).
    pub index: usize,
    /// The candidate's label, when the sweep has candidates.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub candidate: Option<String>,
    /// JSON pointer → value of everything this point sets.
    #[schema(value_type = Object)]
    pub coordinates: Map<String, Value>,
    /// The analysis (`output: full`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub result: Option<AnalysisResponse>,
    /// The headline numbers (`output: summary`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub summary: Option<PointSummaryDto>,
    /// The closed-form estimate (`estimate: true`; absent when it has no answer).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub estimate: Option<EstimateResponse>,
    /// Why this point has no analysis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<PointErrorDto>,
}

/// A whole sweep, in input order (the answer without streaming).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SweepResponse {
    pub points: usize,
    pub succeeded: usize,
    pub failed: usize,
    /// Wall time of the sweep, s.
    pub elapsed_s: f64,
    pub results: Vec<SweepResultDto>,
}
