//! The chapter-3 closed forms on the wire (physics.md §8, thesis ch. 3 with
//! its errata corrected): `sailtrim_physics::analysis::estimate`'s answer in
//! degrees. A pure mapping.

use serde::{Deserialize, Serialize};

use sailtrim_physics::analysis::{ClosedFormEstimate, ClosedTrim as PhysicsTrim};
use sailtrim_physics::closed_form::GuidanceLimit;

/// The 2-D trim at one lift.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct ClosedTrim {
    /// Lift L, N (positive towards the right of the wind).
    pub lift_n: f64,
    /// L/(q·S) on the reference area.
    pub CL: f64,
    /// Roll of the span from the vertical, degrees.
    pub theta_x_deg: f64,
    /// T_zo: the tether's cross-wind pull on the balloon, N.
    pub guidance_force_n: f64,
    /// T_yo: the tether's vertical load, N (≥ 0 for a taut tether).
    pub tether_vertical_load_n: f64,
    /// Tether tension √(T_zo² + T_yo²), N.
    pub tether_tension_n: f64,
    /// Cross-wind drift the guidance buys against the balloon's drag, m/s.
    pub cross_wind_drift_mps: f64,
}

/// Which limit sets the maximum guidance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum BindingLimit {
    /// The 45° optimum L* = W·y_cm/(√2·y_l) (y_cm/y_l ≤ 2).
    #[serde(rename = "optimum_45_deg")]
    Optimum45Deg,
    /// The tether would go slack (y_cm/y_l > 2).
    TautTether,
    /// The lift cap CL_max·q·S.
    LiftCap,
}

/// Closed-form estimate of a design candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct EstimateResponse {
    /// Sail weight at its altitude, N.
    pub sail_weight_n: f64,
    /// Geometric altitude of the sail's centre of mass, m.
    pub sail_altitude_m: f64,
    /// Geometric altitude of the balloon (at its float altitude, no drift), m.
    pub balloon_altitude_m: f64,
    /// q at the sail from the full wind difference, Pa.
    pub dynamic_pressure_pa: f64,
    /// y_cm / y_l: spanwise arms of the centre of mass and of lift from the tether point.
    pub span_ratio: f64,
    /// The maximum guidance and the trim that gives it.
    pub maximum: ClosedTrim,
    /// Which limit sets the maximum.
    pub binding_limit: BindingLimit,
    /// The lift the maximum would need without the CL_max cap, N.
    pub unconstrained_lift_n: f64,
    /// The CL the maximum would need without the CL_max cap.
    pub unconstrained_cl: f64,
    /// The trim at the requested CL (control mode `cl` only; null otherwise or when impossible).
    pub at_requested_cl: Option<ClosedTrim>,
    /// Why the requested CL has no 2-D trim (slack tether, no moment equilibrium).
    pub at_requested_cl_error: Option<String>,
    /// Static stability with the tether (corrected eq 3.23): estimated neutral point and the CG limit.
    pub stability: ClosedFormStability,
}

/// Static stability with the tether (corrected eq 3.23).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct ClosedFormStability {
    /// Planform estimate (Helmbold per surface, tail in the wing's downwash), geometry x, m.
    pub neutral_point_x_m: f64,
    /// The sail pitches as if pivoted here, geometry x, m.
    pub effective_pivot_x_m: f64,
    /// (x_np − x_eff)/c, > 0 stable.
    pub static_margin: f64,
    /// The centre of mass must lie ahead of (x below) this, geometry x, m.
    pub cg_limit_x_m: f64,
    /// Statically stable in pitch.
    pub stable: bool,
}

impl From<&PhysicsTrim> for ClosedTrim {
    fn from(t: &PhysicsTrim) -> ClosedTrim {
        ClosedTrim {
            lift_n: t.lift_n,
            CL: t.cl,
            theta_x_deg: t.theta_x_rad.to_degrees(),
            guidance_force_n: t.guidance_force_n,
            tether_vertical_load_n: t.tether_vertical_load_n,
            tether_tension_n: t.tether_tension_n,
            cross_wind_drift_mps: t.cross_wind_drift_mps,
        }
    }
}

impl From<&ClosedFormEstimate> for EstimateResponse {
    fn from(e: &ClosedFormEstimate) -> EstimateResponse {
        let (at_requested_cl, at_requested_cl_error) = match &e.at_requested_cl {
            Some(Ok(t)) => (Some(t.into()), None),
            Some(Err(err)) => (None, Some(err.to_string())),
            None => (None, None),
        };
        EstimateResponse {
            sail_weight_n: e.sail_weight_n,
            sail_altitude_m: e.sail_altitude_m,
            balloon_altitude_m: e.balloon_altitude_m,
            dynamic_pressure_pa: e.dynamic_pressure_pa,
            span_ratio: e.span_ratio,
            maximum: (&e.maximum).into(),
            binding_limit: match e.binding_limit {
                GuidanceLimit::Optimum45 => BindingLimit::Optimum45Deg,
                GuidanceLimit::TautTether => BindingLimit::TautTether,
                GuidanceLimit::LiftCap => BindingLimit::LiftCap,
            },
            unconstrained_lift_n: e.unconstrained_lift_n,
            unconstrained_cl: e.unconstrained_cl,
            at_requested_cl,
            at_requested_cl_error,
            stability: ClosedFormStability {
                neutral_point_x_m: e.stability.neutral_point_x_m,
                effective_pivot_x_m: e.stability.effective_pivot_x_m,
                static_margin: e.stability.static_margin,
                cg_limit_x_m: e.stability.cg_limit_x_m,
                stable: e.stability.stable,
            },
        }
    }
}
