//! The full analysis on the wire: a design candidate (sail, balloon, tether,
//! wind, control) in; trim, guidance, drift, stability and state out.
//!
//! Frames of the response (see `crate::frames` of the physics crate):
//! - `O` (the thesis's): x along the wind at the balloon, y up, z cross-wind,
//!   to the right of the wind looking downwind;
//! - east–north–up for ground velocities and the wind table.
//!
//! Sail points (`center_of_mass_m`, `tether_point_m`) are in the geometry's
//! axes: x aft along the chord, y from the wing root (the tether end) to the
//! tip, z the wing normal.

use std::collections::BTreeMap;
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use sailtrim_physics::Vec3;
use sailtrim_physics::atmosphere::GravityModel;
use sailtrim_physics::equilibrium::optimum::{ControlVariable, maximize_cross_wind_drift};
use sailtrim_physics::equilibrium::stability::{Stability, analyze as stability_of};
use sailtrim_physics::equilibrium::{
    BalloonMass, BalloonSpec, ControlMode, DerivativeModel, Equilibrium, EquilibriumError,
    LatticeAero, Problem, SailAero, SailBody, SolverOptions, State,
};
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::vlm::VlmSystem;
use sailtrim_physics::wind::{WindError, WindProfile, WindRow};

use super::geometry::GeometryDto;
use super::vlm::{CoefficientsDto, derivatives_map};
use super::{FieldError, InputError, pointer_token};

fn default_cl_max() -> f64 {
    1.0
}
fn default_section_cl_max() -> f64 {
    1.2
}
fn default_elevator_limit() -> f64 {
    20.0
}
fn default_drag_coefficient() -> f64 {
    0.47
}
fn default_elevator_name() -> String {
    "elevator".into()
}

/// A design candidate to analyse.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AnalysisRequest {
    pub sail: SailDto,
    pub balloon: BalloonDto,
    pub tether: TetherDto,
    pub wind: WindDto,
    pub control: ControlDto,
    /// Aerodynamic model: the geometry's vortex lattice (default) or derivatives.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aero_model: Option<AeroModelDto>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constants: Option<ConstantsDto>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<SolverDto>,
}

/// The sail: mass properties, attachment, geometry and limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SailDto {
    pub mass_kg: f64,
    /// Centre of mass, geometry axes, m.
    pub center_of_mass_m: [f64; 3],
    /// Tether attachment point, geometry axes, m.
    pub tether_point_m: [f64; 3],
    /// Required with the `vlm` aerodynamic model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geometry: Option<GeometryDto>,
    #[serde(default = "default_cl_max")]
    pub cl_max: f64,
    #[serde(default = "default_section_cl_max")]
    pub section_cl_max: f64,
    /// Largest elevator deflection either way, degrees.
    #[serde(default = "default_elevator_limit")]
    pub elevator_limit_deg: f64,
    /// Name of the geometry's control that trims the sail.
    #[serde(default = "default_elevator_name")]
    pub elevator_control: String,
    /// Fixed deflections of the geometry's other controls, degrees.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub controls_deg: BTreeMap<String, f64>,
}

/// The balloon: `mass_kg` or `float_altitude_m`, and `volume_m3` or `radius_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct BalloonDto {
    /// Balloon + gondola + lift gas, sail excluded, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Choose the mass so the balloon floats here with the sail hanging at zero lift, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub float_altitude_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub volume_m3: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    #[serde(default = "default_drag_coefficient")]
    pub drag_coefficient: f64,
}

fn default_normal_drag() -> f64 {
    sailtrim_physics::tether::Cable::DEFAULT_NORMAL_DRAG
}
fn default_tangential_drag() -> f64 {
    sailtrim_physics::tether::Cable::DEFAULT_TANGENTIAL_DRAG
}
fn default_cable_steps() -> usize {
    sailtrim_physics::tether::Cable::DEFAULT_STEPS
}

/// The tether. With no mass and no diameter it is the thesis's straight,
/// massless line; otherwise a steady cable with weight and drag in the local
/// relative wind.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TetherDto {
    pub length_m: f64,
    /// Mass per unit length, kg/m.
    #[serde(default)]
    pub linear_density_kg_m: f64,
    /// Line diameter (drag reference), m.
    #[serde(default)]
    pub diameter_m: f64,
    /// Cross-flow drag coefficient (default 1.2: a cylinder's subcritical plateau).
    #[serde(default = "default_normal_drag")]
    pub normal_drag_coefficient: f64,
    /// Along-line friction coefficient on the diameter (default 0.02 ≈ π·0.006).
    #[serde(default = "default_tangential_drag")]
    pub tangential_drag_coefficient: f64,
    /// RK4 steps over the length.
    #[serde(default = "default_cable_steps")]
    pub steps: usize,
    /// Also solve with a massless, dragless line and report the guidance lost (one extra solve).
    #[serde(default)]
    pub compare_massless: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct WindDto {
    /// Rows in increasing altitude; linear between rows, held outside.
    pub profile: Vec<WindRowDto>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct WindRowDto {
    pub altitude_m: f64,
    /// Wind towards the east, m/s.
    pub east_mps: f64,
    /// Wind towards the north, m/s.
    pub north_mps: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControlModeDto {
    /// `value` is the lattice angle of attack, degrees.
    Alpha,
    /// `value` is the lift coefficient.
    Cl,
    /// `value` is the elevator deflection, degrees.
    Elevator,
    /// No `value`: the setting of `variable` that maximizes the cross-wind
    /// drift (to the right of the wind) within CL_max, section cl_max, the
    /// elevator limit and a taut tether; the answer's `optimum` says which binds.
    MaxCrossWindDrift,
}

/// The control that `max_cross_wind_drift` searches over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControlVariableDto {
    #[default]
    Cl,
    Alpha,
    Elevator,
}

impl ControlVariableDto {
    fn physics(self) -> ControlVariable {
        match self {
            ControlVariableDto::Cl => ControlVariable::LiftCoefficient,
            ControlVariableDto::Alpha => ControlVariable::Alpha,
            ControlVariableDto::Elevator => ControlVariable::Elevator,
        }
    }

    fn name(self) -> &'static str {
        match self {
            ControlVariableDto::Cl => "cl",
            ControlVariableDto::Alpha => "alpha",
            ControlVariableDto::Elevator => "elevator",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ControlDto {
    pub mode: ControlModeDto,
    /// The setting (modes `alpha`, `cl`, `elevator`; absent for `max_cross_wind_drift`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
    /// Mode `max_cross_wind_drift`: the control to search over (default `cl`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variable: Option<ControlVariableDto>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AeroModelKind {
    #[default]
    Vlm,
    Derivatives,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AeroModelDto {
    #[serde(default)]
    pub model: AeroModelKind,
    /// Prandtl–Glauert Mach number of the lattice (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mach: Option<f64>,
    /// Required with `model: derivatives`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<DerivativesDto>,
}

/// Thesis eqs 4.19–4.26 with the elevator drag even in δe. Coefficients in
/// the VLM's conventions, moments about the centre of mass; derivatives per
/// radian (of α, β and δe).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct DerivativesDto {
    pub reference_area_m2: f64,
    pub reference_chord_m: f64,
    pub reference_span_m: f64,
    #[serde(default)]
    pub CL0: f64,
    pub CL_alpha_per_rad: f64,
    #[serde(default)]
    pub CL_elevator_per_rad: f64,
    #[serde(default)]
    pub CD0: f64,
    /// CD ∋ k·CL².
    #[serde(default)]
    pub k: f64,
    /// CD ∋ CD_elevator2·δe².
    #[serde(default)]
    pub CD_elevator2_per_rad2: f64,
    #[serde(default)]
    pub CY_beta_per_rad: f64,
    #[serde(default)]
    pub CY_elevator_per_rad: f64,
    #[serde(default)]
    pub Cl0: f64,
    #[serde(default)]
    pub Cl_alpha_per_rad: f64,
    #[serde(default)]
    pub Cl_beta_per_rad: f64,
    #[serde(default)]
    pub Cl_elevator_per_rad: f64,
    #[serde(default)]
    pub Cm0: f64,
    pub Cm_alpha_per_rad: f64,
    #[serde(default)]
    pub Cm_beta_per_rad: f64,
    #[serde(default)]
    pub Cm_elevator_per_rad: f64,
    #[serde(default)]
    pub Cn0: f64,
    #[serde(default)]
    pub Cn_alpha_per_rad: f64,
    #[serde(default)]
    pub Cn_beta_per_rad: f64,
    #[serde(default)]
    pub Cn_elevator_per_rad: f64,
}

/// Gravity constants (thesis eq 4.7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ConstantsDto {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravitational_constant: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub earth_mass_kg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub earth_radius_m: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SolverDto {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_iterations: Option<usize>,
    /// Largest scaled residual accepted (≤ 1e-9 is required for an answer).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continuation_steps: Option<usize>,
}

/// Limits the edge enforces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisLimits {
    pub geometry: GeometryLimits,
    pub max_wind_rows: usize,
    pub max_iterations: usize,
}

impl Default for AnalysisLimits {
    fn default() -> Self {
        AnalysisLimits {
            geometry: GeometryLimits::default(),
            max_wind_rows: 1000,
            max_iterations: 200,
        }
    }
}

/// A validated problem and its solver options.
#[derive(Debug, Clone)]
pub struct AnalysisProblem {
    pub problem: Problem,
    pub options: SolverOptions,
    /// Solve again with a massless tether and report the guidance lost.
    pub compare_massless: bool,
    /// Control mode `max_cross_wind_drift`: the control to search over.
    pub optimize: Option<ControlVariableDto>,
}

fn field(pointer: impl Into<String>, message: impl Into<String>) -> FieldError {
    FieldError {
        pointer: pointer.into(),
        message: message.into(),
    }
}

fn positive(errors: &mut Vec<FieldError>, pointer: &str, v: f64) {
    if !(v.is_finite() && v > 0.0) {
        errors.push(field(
            pointer,
            format!("must be a positive number, got {v}"),
        ));
    }
}

impl AnalysisRequest {
    /// Validates and converts into a problem (meshing and factoring the lattice).
    pub fn to_problem(&self, limits: &AnalysisLimits) -> Result<AnalysisProblem, InputError> {
        self.to_problem_with(limits, &BuildEach)
    }

    /// As [`Self::to_problem`], taking the factored lattice from `systems`
    /// (a sweep shares one factorization between points of one geometry).
    pub fn to_problem_with(
        &self,
        limits: &AnalysisLimits,
        systems: &dyn SystemSource,
    ) -> Result<AnalysisProblem, InputError> {
        let mut errors = Vec::new();
        let s = &self.sail;
        positive(&mut errors, "/sail/mass_kg", s.mass_kg);
        positive(&mut errors, "/sail/cl_max", s.cl_max);
        positive(&mut errors, "/sail/section_cl_max", s.section_cl_max);
        if !(s.elevator_limit_deg.is_finite()
            && s.elevator_limit_deg > 0.0
            && s.elevator_limit_deg <= 45.0)
        {
            errors.push(field(
                "/sail/elevator_limit_deg",
                format!(
                    "must be within (0, 45] degrees, got {}",
                    s.elevator_limit_deg
                ),
            ));
        }
        let b = &self.balloon;
        let mass = match (b.mass_kg, b.float_altitude_m) {
            (Some(m), None) => {
                positive(&mut errors, "/balloon/mass_kg", m);
                BalloonMass::Given(m)
            }
            (None, Some(h)) => {
                if !(h.is_finite() && (0.0..=86_000.0).contains(&h)) {
                    errors.push(field(
                        "/balloon/float_altitude_m",
                        format!("must be within 0–86 000 m (US 1976), got {h}"),
                    ));
                }
                BalloonMass::FloatAltitude(h)
            }
            _ => {
                errors.push(field(
                    "/balloon",
                    "give exactly one of `mass_kg` or `float_altitude_m`",
                ));
                BalloonMass::Given(f64::NAN)
            }
        };
        let volume = match (b.volume_m3, b.radius_m) {
            (Some(v), None) => {
                positive(&mut errors, "/balloon/volume_m3", v);
                v
            }
            (None, Some(r)) => {
                positive(&mut errors, "/balloon/radius_m", r);
                4.0 / 3.0 * std::f64::consts::PI * r.powi(3)
            }
            _ => {
                errors.push(field(
                    "/balloon",
                    "give exactly one of `volume_m3` or `radius_m`",
                ));
                f64::NAN
            }
        };
        positive(&mut errors, "/balloon/drag_coefficient", b.drag_coefficient);
        positive(&mut errors, "/tether/length_m", self.tether.length_m);
        let t = &self.tether;
        for (p, v) in [
            ("/tether/linear_density_kg_m", t.linear_density_kg_m),
            ("/tether/diameter_m", t.diameter_m),
            ("/tether/normal_drag_coefficient", t.normal_drag_coefficient),
            (
                "/tether/tangential_drag_coefficient",
                t.tangential_drag_coefficient,
            ),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                errors.push(field(p, format!("must be a finite number ≥ 0, got {v}")));
            }
        }
        if t.diameter_m > 0.1 || t.linear_density_kg_m > 1.0 {
            errors.push(field(
                "/tether",
                "a line over 0.1 m thick or 1 kg/m is not a balloon tether",
            ));
        }
        if !(10..=5000).contains(&t.steps) {
            errors.push(field(
                "/tether/steps",
                format!("must be within 10–5000, got {}", t.steps),
            ));
        }
        let wind = WindProfile::new(
            self.wind
                .profile
                .iter()
                .map(|r| WindRow {
                    altitude_m: r.altitude_m,
                    east_mps: r.east_mps,
                    north_mps: r.north_mps,
                })
                .collect(),
            limits.max_wind_rows,
        );
        let wind = match wind {
            Ok(w) => Some(w),
            Err(e) => {
                let p = match &e {
                    WindError::NotFinite { row, field } => format!("/wind/profile/{row}/{field}"),
                    WindError::NotIncreasing { row, .. } => {
                        format!("/wind/profile/{row}/altitude_m")
                    }
                    _ => "/wind/profile".into(),
                };
                errors.push(field(p, e.to_string()));
                None
            }
        };
        if let Some(w) = &wind {
            for (i, r) in w.rows().iter().enumerate() {
                if !(-1000.0..=86_000.0).contains(&r.altitude_m) {
                    errors.push(field(
                        format!("/wind/profile/{i}/altitude_m"),
                        "must be within the atmosphere, 0–86 000 m",
                    ));
                }
                if r.east_mps.hypot(r.north_mps) > 300.0 {
                    errors.push(field(
                        format!("/wind/profile/{i}"),
                        "a wind above 300 m/s is not physical",
                    ));
                }
            }
        }
        let value = match (self.control.mode, self.control.value, self.control.variable) {
            (ControlModeDto::MaxCrossWindDrift, None, _) => 0.0,
            (ControlModeDto::MaxCrossWindDrift, Some(_), _) => {
                errors.push(field(
                    "/control/value",
                    "max_cross_wind_drift finds the setting itself: give `variable`, not `value`",
                ));
                0.0
            }
            (_, _, Some(_)) => {
                errors.push(field(
                    "/control/variable",
                    "only the max_cross_wind_drift mode takes a `variable`",
                ));
                0.0
            }
            (_, None, None) => {
                errors.push(field("/control/value", "the mode's setting is required"));
                0.0
            }
            (_, Some(v), None) => {
                if !v.is_finite() {
                    errors.push(field("/control/value", "must be a finite number"));
                }
                v
            }
        };
        let model = self.aero_model.clone().unwrap_or_default();
        let cm = Vec3::from(s.center_of_mass_m);
        let tp = Vec3::from(s.tether_point_m);
        for (p, v) in [("/sail/center_of_mass_m", cm), ("/sail/tether_point_m", tp)] {
            if !sailtrim_physics::vector::is_finite(&v) {
                errors.push(field(p, "must be finite"));
            }
        }
        if !errors.is_empty() {
            return Err(InputError::Invalid(errors));
        }
        let aero = match model.model {
            AeroModelKind::Vlm => {
                let geometry = s.geometry.as_ref().ok_or_else(|| {
                    InputError::field(
                        "/sail/geometry",
                        "the `vlm` aerodynamic model needs the sail's geometry",
                    )
                })?;
                let system = systems.system(geometry, model.mach, &limits.geometry)?;
                let lattice = system.lattice();
                let mut fixed = vec![0.0; lattice.controls.len()];
                let mut errors = Vec::new();
                for (name, deg) in &s.controls_deg {
                    let p = format!("/sail/controls_deg/{}", pointer_token(name));
                    match lattice.controls.iter().position(|n| n == name) {
                        Some(_) if name == &s.elevator_control => errors.push(field(
                            p,
                            "the elevator is set by the equilibrium; fix only the other controls",
                        )),
                        Some(i) if deg.is_finite() && deg.abs() <= 45.0 => {
                            fixed[i] = deg.to_radians()
                        }
                        Some(_) => errors.push(field(p, "must be within ±45°")),
                        None => errors.push(field(p, format!("no control named \"{name}\""))),
                    }
                }
                let elevator = lattice
                    .controls
                    .iter()
                    .position(|n| n == &s.elevator_control);
                if elevator.is_none() && s.elevator_control != default_elevator_name() {
                    errors.push(field(
                        "/sail/elevator_control",
                        format!(
                            "no control named \"{}\" in the geometry",
                            s.elevator_control
                        ),
                    ));
                }
                if !errors.is_empty() {
                    return Err(InputError::Invalid(errors));
                }
                SailAero::Lattice(Box::new(LatticeAero {
                    system,
                    elevator,
                    fixed_controls_rad: fixed,
                    center_of_mass_m: cm,
                }))
            }
            AeroModelKind::Derivatives => {
                let d = model.derivatives.ok_or_else(|| {
                    InputError::field(
                        "/aero_model/derivatives",
                        "the `derivatives` model needs its coefficients",
                    )
                })?;
                let mut errors = Vec::new();
                positive(
                    &mut errors,
                    "/aero_model/derivatives/reference_area_m2",
                    d.reference_area_m2,
                );
                positive(
                    &mut errors,
                    "/aero_model/derivatives/reference_chord_m",
                    d.reference_chord_m,
                );
                positive(
                    &mut errors,
                    "/aero_model/derivatives/reference_span_m",
                    d.reference_span_m,
                );
                let all = serde_json::to_value(d).unwrap_or(Value::Null);
                if let Value::Object(m) = all {
                    for (k, v) in m {
                        if !v.as_f64().is_some_and(f64::is_finite) {
                            errors.push(field(
                                format!("/aero_model/derivatives/{k}"),
                                "must be a finite number",
                            ));
                        }
                    }
                }
                if !errors.is_empty() {
                    return Err(InputError::Invalid(errors));
                }
                SailAero::Derivatives(DerivativeModel {
                    area_m2: d.reference_area_m2,
                    chord_m: d.reference_chord_m,
                    span_m: d.reference_span_m,
                    cl0: d.CL0,
                    cl_alpha: d.CL_alpha_per_rad,
                    cl_de: d.CL_elevator_per_rad,
                    cd0: d.CD0,
                    k: d.k,
                    cd_de2: d.CD_elevator2_per_rad2,
                    cy_beta: d.CY_beta_per_rad,
                    cy_de: d.CY_elevator_per_rad,
                    roll0: d.Cl0,
                    roll_alpha: d.Cl_alpha_per_rad,
                    roll_beta: d.Cl_beta_per_rad,
                    roll_de: d.Cl_elevator_per_rad,
                    pitch0: d.Cm0,
                    pitch_alpha: d.Cm_alpha_per_rad,
                    pitch_beta: d.Cm_beta_per_rad,
                    pitch_de: d.Cm_elevator_per_rad,
                    yaw0: d.Cn0,
                    yaw_alpha: d.Cn_alpha_per_rad,
                    yaw_beta: d.Cn_beta_per_rad,
                    yaw_de: d.Cn_elevator_per_rad,
                    // The wire's moments are body axes until it exposes `axes`.
                    axes: sailtrim_physics::equilibrium::DerivativeAxes::Body,
                    ..DerivativeModel::default()
                })
            }
        };
        let mut gravity = GravityModel::default();
        if let Some(c) = &self.constants {
            let mut errors = Vec::new();
            for (p, v, target) in [
                (
                    "/constants/gravitational_constant",
                    c.gravitational_constant,
                    &mut gravity.gravitational_constant,
                ),
                (
                    "/constants/earth_mass_kg",
                    c.earth_mass_kg,
                    &mut gravity.earth_mass_kg,
                ),
                (
                    "/constants/earth_radius_m",
                    c.earth_radius_m,
                    &mut gravity.earth_radius_m,
                ),
            ] {
                if let Some(v) = v {
                    positive(&mut errors, p, v);
                    *target = v;
                }
            }
            if !errors.is_empty() {
                return Err(InputError::Invalid(errors));
            }
        }
        let optimize = (self.control.mode == ControlModeDto::MaxCrossWindDrift)
            .then(|| self.control.variable.unwrap_or_default());
        let control = match self.control.mode {
            ControlModeDto::Alpha => ControlMode::Alpha(value.to_radians()),
            ControlModeDto::Cl => ControlMode::LiftCoefficient(value),
            ControlModeDto::Elevator => ControlMode::Elevator(value.to_radians()),
            // A placeholder inside the limits: the search replaces it.
            ControlModeDto::MaxCrossWindDrift => ControlMode::Elevator(0.0),
        };
        let mut options = SolverOptions::default();
        if let Some(sv) = &self.solver {
            if let Some(m) = sv.max_iterations {
                if m == 0 || m > limits.max_iterations {
                    return Err(InputError::field(
                        "/solver/max_iterations",
                        format!("must be within 1–{}", limits.max_iterations),
                    ));
                }
                options.max_iterations = m;
            }
            if let Some(t) = sv.tolerance {
                if !(t.is_finite() && t > 0.0 && t <= 1e-9) {
                    return Err(InputError::field(
                        "/solver/tolerance",
                        "must be within (0, 1e-9]: looser answers are not returned",
                    ));
                }
                options.tolerance = t;
            }
            if let Some(c) = sv.continuation_steps {
                if c > 50 {
                    return Err(InputError::field(
                        "/solver/continuation_steps",
                        "must be at most 50",
                    ));
                }
                options.continuation_steps = c;
            }
        }
        let problem = Problem {
            sail: SailBody {
                mass_kg: s.mass_kg,
                center_of_mass_m: cm,
                tether_point_m: tp,
                cl_max: s.cl_max,
                section_cl_max: s.section_cl_max,
                elevator_limit_rad: s.elevator_limit_deg.to_radians(),
            },
            aero,
            balloon: BalloonSpec {
                mass,
                volume_m3: volume,
                drag_coefficient: b.drag_coefficient,
            },
            tether_length_m: self.tether.length_m,
            cable: Some(sailtrim_physics::tether::Cable {
                linear_density_kg_m: t.linear_density_kg_m,
                diameter_m: t.diameter_m,
                normal_drag_coefficient: t.normal_drag_coefficient,
                tangential_drag_coefficient: t.tangential_drag_coefficient,
                steps: t.steps,
            })
            .filter(|c| !c.is_ideal()),
            wind: wind.ok_or_else(|| InputError::field("/wind/profile", "invalid"))?,
            control,
            gravity,
        };
        problem.validate().map_err(|e| problem_error(&e))?;
        if optimize.is_some() && !problem.aero.has_elevator() {
            return Err(InputError::field(
                "/control/mode",
                "a sail without an elevator trims itself: there is no control setting to search; use the `elevator` mode with value 0",
            ));
        }
        Ok(AnalysisProblem {
            problem,
            options,
            compare_massless: self.tether.compare_massless,
            optimize,
        })
    }
}

/// Where [`AnalysisRequest::to_problem_with`] gets the factored lattice of a
/// geometry at a Mach number (the request's `aero_model.mach`, else the AVL
/// file's, else 0).
pub trait SystemSource {
    fn system(
        &self,
        geometry: &GeometryDto,
        mach: Option<f64>,
        limits: &GeometryLimits,
    ) -> Result<Arc<VlmSystem>, InputError>;
}

/// Meshes and factors every time.
#[derive(Debug, Clone, Copy, Default)]
pub struct BuildEach;

impl SystemSource for BuildEach {
    fn system(
        &self,
        geometry: &GeometryDto,
        mach: Option<f64>,
        limits: &GeometryLimits,
    ) -> Result<Arc<VlmSystem>, InputError> {
        build_system(geometry, mach, limits)
    }
}

/// Meshes the geometry and factors its influence matrix.
pub fn build_system(
    geometry: &GeometryDto,
    mach: Option<f64>,
    limits: &GeometryLimits,
) -> Result<Arc<VlmSystem>, InputError> {
    let (lattice, avl_mach) = geometry.to_lattice("/sail/geometry", limits)?;
    let mach = mach.or(avl_mach).unwrap_or(0.0);
    if !(0.0..0.9).contains(&mach) {
        return Err(InputError::field(
            "/aero_model/mach",
            format!("must be within [0, 0.9), got {mach}"),
        ));
    }
    VlmSystem::new(lattice, mach)
        .map(Arc::new)
        .map_err(|e| InputError::field("/sail/geometry", e.to_string()))
}

/// Maps a validation failure of the physics to the wire's pointer.
fn problem_error(e: &EquilibriumError) -> InputError {
    match e {
        EquilibriumError::Invalid { field: f, reason } => {
            InputError::field(format!("/{}", f.replace('.', "/")), reason.clone())
        }
        other => InputError::field("", other.to_string()),
    }
}

/// Trim of the sail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct TrimDto {
    /// Lattice angle of attack (geometry axes, AVL's convention), degrees.
    pub alpha_deg: f64,
    /// Lattice sideslip, degrees.
    pub beta_deg: f64,
    /// Elevator deflection, degrees (positive: trailing edge towards −z of the geometry).
    pub elevator_deg: f64,
    /// Roll of the span out of the vertical (3-2-1 attitude in the wind frame), degrees.
    pub theta_x_deg: f64,
    /// Rotation of the chord about the span, degrees (≈ −α).
    pub theta_y_deg: f64,
    /// Fore–aft swing of the span, degrees.
    pub theta_z_deg: f64,
    /// Heading of the sail's relative wind from the O frame's x axis, about up (O[c]W = Ry(ψ)), degrees.
    pub psi_deg: f64,
    pub CL: f64,
    pub CD: f64,
}

/// What the sail does for the balloon.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct GuidanceDto {
    /// Tether pull on the balloon across the wind (O frame z: right of the wind looking downwind), N.
    pub cross_wind_force_n: f64,
    /// Tether pull on the balloon along the wind at the balloon, N (negative: against the wind).
    pub along_wind_force_n: f64,
    pub tether_tension_n: f64,
    /// Tether force on the balloon, O frame [x along the wind, y up, z cross-wind], N.
    pub tether_force_on_balloon_n: [f64; 3],
    /// "right of the wind", "left of the wind" or "none", looking downwind.
    pub side: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct DriftDto {
    /// Balloon velocity relative to its air, across the wind (O frame z), m/s.
    pub cross_wind_mps: f64,
    /// Balloon velocity relative to its air, along the wind, m/s.
    pub along_wind_mps: f64,
    /// Balloon velocity over the ground, east, m/s.
    pub ground_velocity_east_mps: f64,
    /// Balloon velocity over the ground, north, m/s.
    pub ground_velocity_north_mps: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct StabilityDto {
    /// Full model: −Cm_α(total)/CL_α, reference chords; > 0 stable.
    pub static_margin: f64,
    /// Tether-corrected closed form (physics.md §8): (x_np − x_eff)/c; > 0 stable.
    pub closed_form_static_margin: f64,
    /// d(total pitching moment about the CM, aero + tether)/dα / (q·S·c), per rad.
    pub cm_alpha_per_rad: f64,
    pub cl_alpha_per_rad: f64,
    /// Neutral point of the aerodynamics, geometry x, m.
    pub neutral_point_x_m: f64,
    /// Pivot the tethered sail pitches about, geometry x, m.
    pub effective_pivot_x_m: f64,
    /// Spanwise distances from the tether point to the centres of lift and mass, m.
    pub lift_arm_m: f64,
    pub mass_arm_m: f64,
    /// K = −∂M/∂φ, N·m/rad, body axes (x forward along the chord, y up the span, z normal); rows moment, columns rotation.
    pub stiffness_nm_per_rad: [[f64; 3]; 3],
    /// Eigenvalues of K as [real, imaginary], N·m/rad.
    pub stiffness_eigenvalues: Vec<[f64; 2]>,
    /// Statically stable in all three axes (every eigenvalue's real part > 0).
    pub stable: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct StateDto {
    pub balloon_altitude_m: f64,
    /// Altitude of the sail's centre of mass, m.
    pub sail_altitude_m: f64,
    pub tether_point_altitude_m: f64,
    pub balloon_mass_kg: f64,
    pub balloon_volume_m3: f64,
    /// At the sail, Pa.
    pub dynamic_pressure_pa: f64,
    /// Sail speed relative to its air, m/s.
    pub airspeed_mps: f64,
    /// Tether angle from the vertical, degrees.
    pub tether_inclination_deg: f64,
    /// Horizontal offset of the tether point from the balloon, O frame [along wind, cross wind], m.
    pub sail_offset_m: [f64; 2],
    /// ρ·V·c_ref/μ at the sail.
    pub chord_reynolds_number: f64,
    pub mach: f64,
    /// Wind at the balloon and at the sail (east, north), m/s.
    pub wind_at_balloon_mps: [f64; 2],
    pub wind_at_sail_mps: [f64; 2],
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct AeroDto {
    pub coefficients: CoefficientsDto,
    /// Derivatives of the aerodynamics at the trim (VLM only; empty for the derivative model).
    #[schema(value_type = Object)]
    pub derivatives: Map<String, Value>,
    pub span_efficiency: Option<f64>,
    /// Largest section cl (VLM) or CL (derivative model).
    pub max_section_cl: f64,
    /// The area the coefficients refer to, m².
    pub reference_area_m2: f64,
}

/// One point of the tether's shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct TetherPointDto {
    pub altitude_m: f64,
    /// Horizontal offset from the balloon along the wind (O frame x), m.
    pub along_wind_offset_m: f64,
    /// Horizontal offset from the balloon across the wind (O frame z), m.
    pub cross_wind_offset_m: f64,
}

/// The tether with mass and drag (present when the line has either).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct TetherReportDto {
    /// The line's force on the balloon, O frame [along wind, up, cross wind], N.
    pub top_tension_n: [f64; 3],
    pub top_tension_magnitude_n: f64,
    /// The line's pull on the sail, O frame, N.
    pub bottom_tension_n: [f64; 3],
    pub bottom_tension_magnitude_n: f64,
    /// The line's weight, N.
    pub weight_n: f64,
    /// Magnitude of the air's total force on the line, N, and its O-frame components.
    pub drag_n: f64,
    pub drag_vector_n: [f64; 3],
    /// Angles of the line from the vertical at the balloon and at the sail, degrees.
    pub top_inclination_deg: f64,
    pub bottom_inclination_deg: f64,
    /// Eleven points from the sail up to the balloon.
    pub shape: Vec<TetherPointDto>,
    /// Guidance of the same request with a massless, dragless line minus this one, N
    /// (when `tether.compare_massless`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guidance_lost_n: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct FlagsDto {
    pub stall: bool,
    pub section_stall: bool,
    pub elevator_saturated: bool,
    pub outside_wind_table: bool,
    pub slack_tether: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SolverReportDto {
    pub converged: bool,
    pub iterations: usize,
    /// Largest scaled residual.
    pub residual_norm: f64,
    pub reason: String,
    pub continuation_steps: usize,
    pub evaluations: usize,
}

/// The analysis of one candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct AnalysisResponse {
    pub trim: TrimDto,
    pub guidance: GuidanceDto,
    pub drift: DriftDto,
    pub stability: StabilityDto,
    pub state: StateDto,
    pub aero: AeroDto,
    pub flags: FlagsDto,
    pub solver: SolverReportDto,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tether: Option<TetherReportDto>,
    /// Control mode `max_cross_wind_drift`: the setting found and what limits it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimum: Option<OptimumDto>,
}

/// The control setting that maximizes the cross-wind drift.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct OptimumDto {
    /// The control searched: `cl`, `alpha` or `elevator`.
    pub variable: String,
    /// The best setting: CL, or degrees for `alpha` and `elevator`.
    pub value: f64,
    /// What stops the drift growing: `none` (an interior maximum), `cl_max`,
    /// `section_cl_max`, `elevator_limit`, `taut_tether` or `control_range`.
    pub binding_constraint: String,
    /// Equilibrium solves the search spent.
    pub solves: usize,
}

/// Why an analysis produced no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    #[error("{0}")]
    Input(#[from] InputError),
    /// No physical equilibrium: non-convergence, slack tether, …, with diagnostics.
    #[error("{message}")]
    NoEquilibrium {
        message: String,
        diagnostics: Map<String, Value>,
    },
    #[error("the solve ran past its deadline")]
    Deadline,
}

fn no_equilibrium(e: EquilibriumError) -> AnalysisError {
    let mut d = Map::new();
    match &e {
        EquilibriumError::NotConverged {
            reason,
            iterations,
            residual_norm,
            residuals,
        } => {
            d.insert("reason".into(), Value::from(reason.to_string()));
            d.insert("iterations".into(), Value::from(*iterations));
            d.insert("residual_norm".into(), Value::from(*residual_norm));
            let r: Map<String, Value> = EQUATIONS
                .iter()
                .zip(residuals)
                .map(|(n, v)| {
                    (
                        n.to_string(),
                        if v.is_finite() {
                            Value::from(*v)
                        } else {
                            Value::Null
                        },
                    )
                })
                .collect();
            d.insert("residuals".into(), Value::Object(r));
        }
        EquilibriumError::SlackTether { vertical_pull_n } => {
            d.insert("reason".into(), Value::from("slack_tether"));
            d.insert("vertical_pull_n".into(), Value::from(*vertical_pull_n));
        }
        EquilibriumError::DeadlineExceeded { .. } => return AnalysisError::Deadline,
        EquilibriumError::Invalid { .. } => {
            d.insert("reason".into(), Value::from("invalid_input"));
        }
        EquilibriumError::NoFloat(_) => {
            d.insert("reason".into(), Value::from("balloon_cannot_float"));
        }
        EquilibriumError::Atmosphere(_) => {
            d.insert("reason".into(), Value::from("outside_atmosphere"));
        }
        EquilibriumError::SailAboveBalloon => {
            d.insert("reason".into(), Value::from("sail_above_balloon"));
        }
        EquilibriumError::Aero(_) => {
            d.insert("reason".into(), Value::from("aerodynamics"));
        }
        EquilibriumError::EigenvaluesNotConverged => {
            d.insert("reason".into(), Value::from("eigenvalues_not_converged"));
        }
        EquilibriumError::NoRelativeWind => {
            d.insert("reason".into(), Value::from("no_relative_wind"));
        }
    }
    AnalysisError::NoEquilibrium {
        message: e.to_string(),
        diagnostics: d,
    }
}

/// Names of the eleven equations, in the order of the residuals.
const EQUATIONS: [&str; 11] = [
    "sail_force_x",
    "sail_force_y",
    "sail_force_z",
    "sail_moment_x",
    "sail_moment_y",
    "sail_moment_z",
    "balloon_force_east",
    "balloon_force_north",
    "balloon_force_up",
    "tether_geometry",
    "control",
];

/// Solves and builds the response.
pub fn analyze(p: &AnalysisProblem) -> Result<AnalysisResponse, AnalysisError> {
    analyze_from(p, None).map(|(r, _)| r)
}

/// As [`analyze`], starting the solver from a neighbouring state (the
/// previous point of a sweep) when given; also returns the state reached.
pub fn analyze_from(
    p: &AnalysisProblem,
    previous: Option<&State>,
) -> Result<(AnalysisResponse, State), AnalysisError> {
    if let Some(variable) = p.optimize {
        let best = maximize_cross_wind_drift(&p.problem, variable.physics(), &p.options)
            .map_err(no_equilibrium)?;
        let mut fixed = p.clone();
        fixed.problem.control = best.control;
        fixed.optimize = None;
        let (mut r, state) = finish(&fixed, best.equilibrium)?;
        r.optimum = Some(OptimumDto {
            variable: variable.name().into(),
            value: match best.control {
                ControlMode::LiftCoefficient(c) => c,
                ControlMode::Alpha(a) | ControlMode::Elevator(a) => a.to_degrees(),
            },
            binding_constraint: best.binding.as_str().into(),
            solves: best.solves,
        });
        return Ok((r, state));
    }
    let eq = match previous {
        Some(s) => p.problem.solve_from(&p.options, s),
        None => p.problem.solve(&p.options),
    }
    .map_err(no_equilibrium)?;
    finish(p, eq)
}

/// Stability, the response and the massless-tether comparison of a solved problem.
fn finish(
    p: &AnalysisProblem,
    eq: Equilibrium,
) -> Result<(AnalysisResponse, State), AnalysisError> {
    let stability = stability_of(&p.problem, &eq).map_err(no_equilibrium)?;
    let mut r = response(&p.problem, &eq, &stability);
    if let Some(report) = r.tether.as_mut()
        && p.compare_massless
    {
        let mut straight = p.problem.clone();
        straight.cable = None;
        let massless = straight.solve(&p.options).map_err(no_equilibrium)?;
        let straight_response = response(&straight, &massless, &stability);
        report.guidance_lost_n =
            Some(straight_response.guidance.cross_wind_force_n - r.guidance.cross_wind_force_n);
    }
    Ok((r, eq.state))
}

/// The tether report of a line with mass or drag, from a march that keeps its points.
fn tether_report(
    problem: &Problem,
    eq: &Equilibrium,
    to_o: &dyn Fn(Vec3) -> [f64; 3],
) -> Option<TetherReportDto> {
    let cable = problem.cable.filter(|c| !c.is_ideal())?;
    let s = &eq.state;
    let ground = s.wind_balloon_mps + s.drift_mps;
    let start = sailtrim_physics::tether::LineStart {
        length_m: problem.tether_length_m,
        bottom_altitude_m: s.tether_point_altitude_m,
        bottom_tension_n: -s.tension_at_sail_n,
        ground_velocity_mps: ground,
    };
    let line =
        sailtrim_physics::tether::integrate(&cable, &start, &problem.wind, &problem.gravity, true)
            .ok()?;
    let top = line.points.last()?.position_m;
    let inclination = |t: Vec3| (t.z.abs() / t.norm()).clamp(-1.0, 1.0).acos().to_degrees();
    let n = line.points.len() - 1;
    let shape = (0..=10)
        .map(|k| {
            let p = line.points[k * n / 10].position_m;
            let o = to_o(p - top);
            TetherPointDto {
                altitude_m: p.z,
                along_wind_offset_m: o[0],
                cross_wind_offset_m: o[2],
            }
        })
        .collect();
    let bottom = -s.tension_at_sail_n;
    let top_force = line.force_on_balloon_n;
    Some(TetherReportDto {
        top_tension_n: to_o(top_force),
        top_tension_magnitude_n: top_force.norm(),
        bottom_tension_n: to_o(bottom),
        bottom_tension_magnitude_n: bottom.norm(),
        weight_n: line.weight_n,
        drag_n: line.drag_n.norm(),
        drag_vector_n: to_o(line.drag_n),
        top_inclination_deg: inclination(top_force),
        bottom_inclination_deg: inclination(bottom),
        shape,
        guidance_lost_n: None,
    })
}

fn response(problem: &Problem, eq: &Equilibrium, st: &Stability) -> AnalysisResponse {
    let s = &eq.state;
    // The O frame: x along the wind at the balloon (east if calm), y up, z = x × y.
    let wb = s.wind_balloon_mps;
    let (ox, oz) = s.o_frame_axes();
    let along = |v: [f64; 2]| v[0] * ox.x + v[1] * ox.y;
    let across = |v: [f64; 2]| v[0] * oz.x + v[1] * oz.y;
    let t = s.tension_on_balloon_n;
    let th = [t.x, t.y];
    let tension = t.norm();
    let iw = [s.wind_to_enu[(0, 0)], s.wind_to_enu[(1, 0)]];
    let psi = (-across(iw)).atan2(along(iw));
    let guidance = across(th);
    let (_, chord, _) = problem.aero.reference();
    let offset = problem.tether_length_m / tension;
    let cross = guidance;
    let side = if cross > 1e-9 {
        "right of the wind"
    } else if cross < -1e-9 {
        "left of the wind"
    } else {
        "none"
    };
    let to_o = |v: Vec3| [along([v.x, v.y]), v.z, across([v.x, v.y])];
    let tether = tether_report(problem, eq, &to_o);
    let (coefficients, derivatives, span_efficiency) = match &problem.aero {
        SailAero::Lattice(l) => {
            let c = l.condition(s.alpha_rad, s.beta_rad, s.elevator_rad);
            match l.system.evaluate_with_derivatives(&c) {
                Ok(r) => (
                    CoefficientsDto::from(r.coefficients()),
                    r.derivatives
                        .as_ref()
                        .map(|d| derivatives_map(d, &l.system.lattice().controls))
                        .unwrap_or_default(),
                    r.span_efficiency,
                ),
                Err(_) => (derivative_coefficients(problem, s), Map::new(), None),
            }
        }
        SailAero::Derivatives(_) => (derivative_coefficients(problem, s), Map::new(), None),
    };
    AnalysisResponse {
        trim: TrimDto {
            alpha_deg: s.alpha_rad.to_degrees(),
            beta_deg: s.beta_rad.to_degrees(),
            elevator_deg: s.elevator_rad.to_degrees(),
            theta_x_deg: s.theta_rad[0].to_degrees(),
            theta_y_deg: s.theta_rad[1].to_degrees(),
            theta_z_deg: s.theta_rad[2].to_degrees(),
            psi_deg: psi.to_degrees(),
            CL: s.loads.cl,
            CD: s.loads.cd,
        },
        guidance: GuidanceDto {
            cross_wind_force_n: guidance,
            along_wind_force_n: along(th),
            tether_tension_n: tension,
            tether_force_on_balloon_n: [along(th), t.z, across(th)],
            side: side.into(),
        },
        drift: DriftDto {
            cross_wind_mps: across(s.drift_mps.into()),
            along_wind_mps: along(s.drift_mps.into()),
            ground_velocity_east_mps: wb.x + s.drift_mps.x,
            ground_velocity_north_mps: wb.y + s.drift_mps.y,
        },
        stability: StabilityDto {
            static_margin: st.static_margin,
            closed_form_static_margin: st.closed_form_static_margin,
            cm_alpha_per_rad: st.cm_alpha_per_rad,
            cl_alpha_per_rad: st.cl_alpha_per_rad,
            neutral_point_x_m: st.neutral_point_x_m,
            effective_pivot_x_m: st.effective_pivot_x_m,
            lift_arm_m: st.lift_arm_m,
            mass_arm_m: st.mass_arm_m,
            stiffness_nm_per_rad: st.stiffness_nm_per_rad.transpose().into(),
            stiffness_eigenvalues: st
                .stiffness_eigenvalues
                .iter()
                .map(|c| [c.re, c.im])
                .collect(),
            stable: st.stable,
        },
        state: StateDto {
            balloon_altitude_m: s.balloon_altitude_m,
            sail_altitude_m: s.sail_altitude_m,
            tether_point_altitude_m: s.tether_point_altitude_m,
            balloon_mass_kg: eq.balloon_mass_kg,
            balloon_volume_m3: problem.balloon.volume_m3,
            dynamic_pressure_pa: s.dynamic_pressure_pa,
            airspeed_mps: s.airspeed_mps,
            // A cable's chord from the balloon to the sail; a straight tether's direction.
            tether_inclination_deg: match &tether {
                Some(r) => {
                    let sail = &r.shape[0];
                    let drop = s.balloon_altitude_m - sail.altitude_m;
                    sail.along_wind_offset_m
                        .hypot(sail.cross_wind_offset_m)
                        .atan2(drop)
                        .to_degrees()
                }
                None => (-t.z / tension).clamp(-1.0, 1.0).acos().to_degrees(),
            },
            sail_offset_m: match &tether {
                Some(r) => [
                    r.shape[0].along_wind_offset_m,
                    r.shape[0].cross_wind_offset_m,
                ],
                None => [along(th) * offset, across(th) * offset],
            },
            chord_reynolds_number: s.sail_density_kg_m3 * s.airspeed_mps * chord
                / s.sail_viscosity_pa_s,
            mach: s.airspeed_mps / s.sail_speed_of_sound_mps,
            wind_at_balloon_mps: wb.into(),
            wind_at_sail_mps: s.wind_sail_mps.into(),
        },
        aero: AeroDto {
            coefficients,
            derivatives,
            span_efficiency,
            max_section_cl: s.loads.max_section_cl,
            reference_area_m2: problem.aero.reference().0,
        },
        flags: FlagsDto {
            stall: eq.flags.stall,
            section_stall: eq.flags.section_stall,
            elevator_saturated: eq.flags.elevator_saturated,
            outside_wind_table: eq.flags.outside_wind_table,
            slack_tether: false,
        },
        solver: SolverReportDto {
            converged: eq.solver.converged,
            iterations: eq.solver.iterations,
            residual_norm: eq.solver.residual_norm,
            reason: eq.solver.reason.to_string(),
            continuation_steps: eq.solver.continuation_steps,
            evaluations: eq.solver.evaluations,
        },
        tether,
        optimum: None,
    }
}

/// Coefficients of the derivative model at the trim (moments about the CM;
/// the model does not split its drag, so all of it is reported as CD).
fn derivative_coefficients(
    problem: &Problem,
    s: &sailtrim_physics::equilibrium::State,
) -> CoefficientsDto {
    let (area, chord, span) = problem.aero.reference();
    let m = s.loads.moment_cm_per_q_m3;
    CoefficientsDto {
        CL: s.loads.cl,
        CD: s.loads.cd,
        CDi: 0.0,
        CDi_near_field: 0.0,
        CD_profile: 0.0,
        CY: s.loads.cy,
        Cl: -m.x / (area * span),
        Cm: m.y / (area * chord),
        Cn: -m.z / (area * span),
    }
}
