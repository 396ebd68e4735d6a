//! The VLM alone on the wire: a geometry and a flow condition in, the
//! coefficients, derivatives and span loading out.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::vlm::{
    AeroAnalysis, Coefficients as PhysicsCoefficients, Condition, Derivatives, StripLoad, VlmError,
    VlmSystem,
};

use super::geometry::Geometry;
use super::warning::Warning;
use super::{InputError, finite, pointer_token};

/// A geometry and the condition to analyse it at.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct VlmRequest {
    /// The lifting surfaces.
    pub geometry: Geometry,
    /// The flow condition (default: all zero).
    #[serde(default)]
    pub condition: FlowCondition,
    /// Trim this control to Cm = 0 about the reference point at the given α.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trim: Option<String>,
    /// Include the forces on the trailing legs over the surface (AVL's `LTRFORCE`, OPER option `T`; AVL 3.52 starts with it off, AVL 3.40 on). Changes the side force, roll and yaw moments in sideslip and with roll or yaw rates, and so the lateral rate derivatives; not the lift, Cm or the Trefftz drag. Default false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub trailing_leg_forces: bool,
}

/// Flow condition. Angles in degrees; rates normalised (p·b/2V, q·c/2V, r·b/2V,
/// stability axes); control deflections by control name, degrees, positive by
/// the right-hand rule about the hinge axis (trailing edge towards −z for a
/// surface defined towards +y).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct FlowCondition {
    /// Angle of attack, geometry axes (AVL's convention), degrees; |α| < 90.
    #[serde(default)]
    pub alpha_deg: f64,
    /// Sideslip, degrees; |β| < 90.
    #[serde(default)]
    pub beta_deg: f64,
    /// Stability-axis roll rate p̂ = p·b/2V; |p̂| < 1.
    #[serde(default)]
    pub roll_rate: f64,
    /// Pitch rate q̂ = q·c/2V; |q̂| < 1.
    #[serde(default)]
    pub pitch_rate: f64,
    /// Stability-axis yaw rate r̂ = r·b/2V; |r̂| < 1.
    #[serde(default)]
    pub yaw_rate: f64,
    /// Control deflections by control name, degrees, within ±45 (positive by the right-hand rule about the hinge axis).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub controls_deg: BTreeMap<String, f64>,
    /// Freestream Mach number for the Prandtl–Glauert correction; default 0,
    /// or the Mach of an AVL file's header.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mach: Option<f64>,
}

/// A validated VLM problem: the lattice to factor and the condition.
#[derive(Debug, Clone)]
pub struct VlmProblem {
    pub lattice: sailtrim_physics::geometry::mesh::Lattice,
    pub mach: f64,
    pub condition: Condition,
    pub trim: Option<usize>,
    /// What the geometry's import approximated.
    pub warnings: Vec<Warning>,
}

impl VlmRequest {
    /// Validates, meshes and factors.
    pub fn to_problem(&self, limits: &GeometryLimits) -> Result<VlmProblem, InputError> {
        let (lattice, converted) = self.geometry.to_lattice("/geometry", limits)?;
        let avl_mach = converted.avl_mach;
        let c = &self.condition;
        let mach = finite("/condition/mach", c.mach.or(avl_mach).unwrap_or(0.0))?;
        if !(0.0..0.9).contains(&mach) {
            return Err(InputError::field(
                "/condition/mach",
                format!("must be within [0, 0.9) for the Prandtl–Glauert correction, got {mach}"),
            ));
        }
        let mut errors = Vec::new();
        for (field, v, limit) in [
            ("alpha_deg", c.alpha_deg, 90.0),
            ("beta_deg", c.beta_deg, 90.0),
            ("roll_rate", c.roll_rate, 1.0),
            ("pitch_rate", c.pitch_rate, 1.0),
            ("yaw_rate", c.yaw_rate, 1.0),
        ] {
            if !(v.is_finite() && v.abs() < limit) {
                errors.push(super::FieldError {
                    pointer: format!("/condition/{field}"),
                    message: format!("must be a number with magnitude below {limit}, got {v}"),
                });
            }
        }
        let mut controls = vec![0.0; lattice.controls.len()];
        for (name, deg) in &c.controls_deg {
            let pointer = format!("/condition/controls_deg/{}", pointer_token(name));
            match lattice.controls.iter().position(|n| n == name) {
                Some(i) if deg.is_finite() && deg.abs() <= 45.0 => controls[i] = deg.to_radians(),
                Some(_) => errors.push(super::FieldError {
                    pointer,
                    message: format!("must be a deflection within ±45°, got {deg}"),
                }),
                None => errors.push(super::FieldError {
                    pointer,
                    message: format!(
                        "no control named \"{name}\"; the geometry has: {}",
                        names(&lattice.controls)
                    ),
                }),
            }
        }
        let trim = match &self.trim {
            None => None,
            Some(name) => match lattice.controls.iter().position(|n| n == name) {
                Some(i) => Some(i),
                None => {
                    errors.push(super::FieldError {
                        pointer: "/trim".into(),
                        message: format!(
                            "no control named \"{name}\"; the geometry has: {}",
                            names(&lattice.controls)
                        ),
                    });
                    None
                }
            },
        };
        if !errors.is_empty() {
            return Err(InputError::Invalid(errors));
        }
        Ok(VlmProblem {
            lattice,
            mach,
            condition: Condition {
                alpha_rad: c.alpha_deg.to_radians(),
                beta_rad: c.beta_deg.to_radians(),
                roll_rate: c.roll_rate,
                pitch_rate: c.pitch_rate,
                yaw_rate: c.yaw_rate,
                controls_rad: controls,
            },
            trim,
            warnings: converted.warnings,
        })
    }
}

fn names(controls: &[String]) -> String {
    if controls.is_empty() {
        "no controls".into()
    } else {
        controls.join(", ")
    }
}

/// Coefficients on the wire (AVL's names and conventions).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct Coefficients {
    /// Lift, normal to the freestream in the x–z plane (stability axes).
    pub CL: f64,
    /// Total drag along the freestream: Trefftz induced + profile.
    pub CD: f64,
    /// Induced drag, Trefftz plane.
    pub CDi: f64,
    /// Induced drag from the near-field forces (for comparison).
    pub CDi_near_field: f64,
    /// Profile drag from the polars.
    pub CD_profile: f64,
    /// Side force along +y.
    pub CY: f64,
    /// Rolling moment, body axes (x forward), about the reference point.
    pub Cl: f64,
    /// Pitching moment, nose up positive.
    pub Cm: f64,
    /// Yawing moment, body axes (z down).
    pub Cn: f64,
}

impl From<&PhysicsCoefficients> for Coefficients {
    fn from(c: &PhysicsCoefficients) -> Self {
        Coefficients {
            CL: c.cl,
            CD: c.cd,
            CDi: c.cdi,
            CDi_near_field: c.cdi_near_field,
            CD_profile: c.cd_profile,
            CY: c.cy,
            Cl: c.roll,
            Cm: c.pitch,
            Cn: c.yaw,
        }
    }
}

/// One strip of the span loading.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Strip {
    /// Surface name index into `surfaces`.
    pub surface: usize,
    /// Quarter-chord point at mid-strip, geometry axes, m.
    pub position_m: [f64; 3],
    /// Strip chord, m.
    pub chord_m: f64,
    /// Strip width across the span, m.
    pub width_m: f64,
    /// Section lift coefficient 2Γ/(V·c).
    pub cl: f64,
    /// Span loading c·cl, m.
    pub c_cl_m: f64,
    /// Section profile drag coefficient from the surface's polar.
    pub cd_profile: f64,
}

/// Control trimmed to Cm = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct ControlTrim {
    /// The control trimmed.
    pub control: String,
    /// Its deflection for Cm = 0 about the reference point, degrees.
    pub deflection_deg: f64,
    /// Lift coefficient at the trim.
    pub CL: f64,
    /// Drag coefficient at the trim.
    pub CD: f64,
}

/// The VLM's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct VlmResponse {
    /// The condition analysed, with the lattice's control deflections (trimmed when asked) and its Mach number.
    pub condition: FlowCondition,
    /// Coefficients about the reference point.
    pub coefficients: Coefficients,
    /// The exact stability and control derivatives at the condition.
    pub derivatives: AeroDerivatives,
    /// x of the neutral point, geometry axes, m.
    pub neutral_point_x_m: f64,
    /// (CL² + CY²)/(π·AR·CDi) from the Trefftz plane; null without induced drag.
    pub span_efficiency: Option<f64>,
    /// Surface names, in the order `strips` index them (a mirrored copy counts as its own surface).
    pub surfaces: Vec<String>,
    /// The span loading, one entry per strip.
    pub strips: Vec<Strip>,
    /// The trimmed control (with `trim`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trim: Option<ControlTrim>,
    /// Vortex-lattice panels.
    pub panels: usize,
    /// Prandtl–Glauert Mach number of the solve.
    pub mach: f64,
    /// Whether the loads include the trailing-leg forces (the request's `trailing_leg_forces`).
    pub trailing_leg_forces: bool,
    /// What the input was accepted with but is approximated (e.g. an AVL BODY, modelled as AVL's slender body), in input order; empty when nothing is.
    #[serde(default)]
    pub warnings: Vec<Warning>,
}

/// The lattice's exact stability and control derivatives at a condition
/// (AVL's names and axes: coefficients as in [`Coefficients`], rates
/// normalised in stability axes). Control derivatives are the extra
/// properties `{coefficient}_{control}_per_deg`, per degree of the control.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct AeroDerivatives {
    /// dCL/dα: the lift coefficient's derivative, per rad.
    pub CL_alpha_per_rad: f64,
    /// dCD/dα: the drag coefficient's derivative, per rad.
    pub CD_alpha_per_rad: f64,
    /// dCY/dα: the side-force coefficient's derivative, per rad.
    pub CY_alpha_per_rad: f64,
    /// dCl/dα: the rolling-moment coefficient's derivative, per rad.
    pub Cl_alpha_per_rad: f64,
    /// dCm/dα: the pitching-moment coefficient's derivative, per rad.
    pub Cm_alpha_per_rad: f64,
    /// dCn/dα: the yawing-moment coefficient's derivative, per rad.
    pub Cn_alpha_per_rad: f64,
    /// dCL/dβ: the lift coefficient's derivative, per rad.
    pub CL_beta_per_rad: f64,
    /// dCD/dβ: the drag coefficient's derivative, per rad.
    pub CD_beta_per_rad: f64,
    /// dCY/dβ: the side-force coefficient's derivative, per rad.
    pub CY_beta_per_rad: f64,
    /// dCl/dβ: the rolling-moment coefficient's derivative, per rad.
    pub Cl_beta_per_rad: f64,
    /// dCm/dβ: the pitching-moment coefficient's derivative, per rad.
    pub Cm_beta_per_rad: f64,
    /// dCn/dβ: the yawing-moment coefficient's derivative, per rad.
    pub Cn_beta_per_rad: f64,
    /// dCL/dp̂: the lift coefficient's derivative, per unit p̂.
    pub CL_p: f64,
    /// dCD/dp̂: the drag coefficient's derivative, per unit p̂.
    pub CD_p: f64,
    /// dCY/dp̂: the side-force coefficient's derivative, per unit p̂.
    pub CY_p: f64,
    /// dCl/dp̂: the rolling-moment coefficient's derivative, per unit p̂.
    pub Cl_p: f64,
    /// dCm/dp̂: the pitching-moment coefficient's derivative, per unit p̂.
    pub Cm_p: f64,
    /// dCn/dp̂: the yawing-moment coefficient's derivative, per unit p̂.
    pub Cn_p: f64,
    /// dCL/dq̂: the lift coefficient's derivative, per unit q̂.
    pub CL_q: f64,
    /// dCD/dq̂: the drag coefficient's derivative, per unit q̂.
    pub CD_q: f64,
    /// dCY/dq̂: the side-force coefficient's derivative, per unit q̂.
    pub CY_q: f64,
    /// dCl/dq̂: the rolling-moment coefficient's derivative, per unit q̂.
    pub Cl_q: f64,
    /// dCm/dq̂: the pitching-moment coefficient's derivative, per unit q̂.
    pub Cm_q: f64,
    /// dCn/dq̂: the yawing-moment coefficient's derivative, per unit q̂.
    pub Cn_q: f64,
    /// dCL/dr̂: the lift coefficient's derivative, per unit r̂.
    pub CL_r: f64,
    /// dCD/dr̂: the drag coefficient's derivative, per unit r̂.
    pub CD_r: f64,
    /// dCY/dr̂: the side-force coefficient's derivative, per unit r̂.
    pub CY_r: f64,
    /// dCl/dr̂: the rolling-moment coefficient's derivative, per unit r̂.
    pub Cl_r: f64,
    /// dCm/dr̂: the pitching-moment coefficient's derivative, per unit r̂.
    pub Cm_r: f64,
    /// dCn/dr̂: the yawing-moment coefficient's derivative, per unit r̂.
    pub Cn_r: f64,
    /// Control derivatives `{coefficient}_{control}_per_deg`, per degree.
    #[serde(flatten)]
    pub controls: BTreeMap<String, f64>,
}

impl AeroDerivatives {
    /// The derivatives `d`, with the lattice's control names in order.
    pub fn new(d: &Derivatives, control_names: &[String]) -> AeroDerivatives {
        let alpha = &d.alpha.coefficients;
        let beta = &d.beta.coefficients;
        let roll_rate = &d.roll_rate.coefficients;
        let pitch_rate = &d.pitch_rate.coefficients;
        let yaw_rate = &d.yaw_rate.coefficients;
        let mut controls = BTreeMap::new();
        for (name, s) in control_names.iter().zip(&d.controls) {
            let c = &s.coefficients;
            let per_deg = 1f64.to_radians();
            for (coefficient, v) in [
                ("CL", c.cl),
                ("CD", c.cd),
                ("CY", c.cy),
                ("Cl", c.roll),
                ("Cm", c.pitch),
                ("Cn", c.yaw),
            ] {
                controls.insert(format!("{coefficient}_{name}_per_deg"), v * per_deg);
            }
        }
        AeroDerivatives {
            CL_alpha_per_rad: alpha.cl,
            CD_alpha_per_rad: alpha.cd,
            CY_alpha_per_rad: alpha.cy,
            Cl_alpha_per_rad: alpha.roll,
            Cm_alpha_per_rad: alpha.pitch,
            Cn_alpha_per_rad: alpha.yaw,
            CL_beta_per_rad: beta.cl,
            CD_beta_per_rad: beta.cd,
            CY_beta_per_rad: beta.cy,
            Cl_beta_per_rad: beta.roll,
            Cm_beta_per_rad: beta.pitch,
            Cn_beta_per_rad: beta.yaw,
            CL_p: roll_rate.cl,
            CD_p: roll_rate.cd,
            CY_p: roll_rate.cy,
            Cl_p: roll_rate.roll,
            Cm_p: roll_rate.pitch,
            Cn_p: roll_rate.yaw,
            CL_q: pitch_rate.cl,
            CD_q: pitch_rate.cd,
            CY_q: pitch_rate.cy,
            Cl_q: pitch_rate.roll,
            Cm_q: pitch_rate.pitch,
            Cn_q: pitch_rate.yaw,
            CL_r: yaw_rate.cl,
            CD_r: yaw_rate.cd,
            CY_r: yaw_rate.cy,
            Cl_r: yaw_rate.roll,
            Cm_r: yaw_rate.pitch,
            Cn_r: yaw_rate.yaw,
            controls,
        }
    }
}

impl VlmResponse {
    /// The response of `analysis` of `system` for `request`.
    pub fn new(
        system: &VlmSystem,
        analysis: &AeroAnalysis,
        request: &VlmRequest,
        warnings: Vec<Warning>,
    ) -> VlmResponse {
        let lattice = system.lattice();
        let result = &analysis.result;
        let mut condition = request.condition.clone();
        condition.controls_deg = lattice
            .controls
            .iter()
            .zip(&result.condition.controls_rad)
            .map(|(n, d)| (n.clone(), d.to_degrees()))
            .collect();
        condition.mach = Some(system.mach());
        let trim = request
            .trim
            .as_ref()
            .and_then(|name| lattice.controls.iter().position(|n| n == name))
            .map(|c| ControlTrim {
                control: lattice.controls[c].clone(),
                deflection_deg: result.condition.controls_rad[c].to_degrees(),
                CL: result.coefficients().cl,
                CD: result.coefficients().cd,
            });
        VlmResponse {
            condition,
            coefficients: result.coefficients().into(),
            derivatives: AeroDerivatives::new(&analysis.derivatives, &lattice.controls),
            neutral_point_x_m: analysis.neutral_point_x_m,
            span_efficiency: result.span_efficiency,
            surfaces: lattice.surfaces.iter().map(|s| s.name.clone()).collect(),
            strips: result.strips.iter().map(Strip::from).collect(),
            trim,
            panels: lattice.panel_count(),
            mach: system.mach(),
            trailing_leg_forces: system.trailing_leg_forces(),
            warnings,
        }
    }
}

impl From<&StripLoad> for Strip {
    fn from(s: &StripLoad) -> Strip {
        Strip {
            surface: s.surface,
            position_m: s.position_m.into(),
            chord_m: s.chord_m,
            width_m: s.width_m,
            cl: s.cl,
            c_cl_m: s.c_cl_m,
            cd_profile: s.cd_profile,
        }
    }
}

/// Where a VLM failure at a condition lies in the request.
pub fn vlm_error(e: &VlmError, trimmed: bool) -> InputError {
    InputError::field(if trimmed { "/trim" } else { "/condition" }, e.to_string())
}
