//! The chapter-3 closed forms on the wire (physics.md §8, thesis ch. 3 with
//! its errata corrected): the guidance a sail can give at most, the lift and
//! roll for it, the tether load, which limit binds, and the static-stability
//! condition — from the analysis request, without the vortex lattice.
//!
//! Assumptions, all of the thesis's 2-D model: the balloon at its float
//! altitude does not drift (the sail meets the full wind difference between
//! the two altitudes), the sail hangs a tether length below it, the lift acts
//! at the planform's centre of area, and — for the stability condition only —
//! the neutral point and lift slope come from a classical planform estimate
//! (Helmbold's slope per surface, the tail in the wing's downwash).

use serde::{Deserialize, Serialize};

use sailtrim_physics::atmosphere::us76;
use sailtrim_physics::balloon::Balloon;
use sailtrim_physics::closed_form::{
    GuidanceLimit, drift_from_guidance_mps, maximum_guidance, static_stability, trim_at_lift,
};
use sailtrim_physics::equilibrium::{ControlMode, Problem};

use super::InputError;
use super::analysis::{AnalysisLimits, AnalysisRequest};

/// The 2-D trim at one lift.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[allow(non_snake_case)]
pub struct ClosedTrimDto {
    pub lift_n: f64,
    pub CL: f64,
    /// Roll of the span from the vertical, degrees.
    pub theta_x_deg: f64,
    /// T_zo: the tether's cross-wind pull on the balloon, N.
    pub guidance_force_n: f64,
    /// T_yo: the tether's vertical load, N.
    pub tether_vertical_load_n: f64,
    pub tether_tension_n: f64,
    /// Cross-wind drift the guidance buys against the balloon's drag, m/s.
    pub cross_wind_drift_mps: f64,
}

/// Closed-form estimate of a design candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct EstimateResponse {
    /// Sail weight at its altitude, N.
    pub sail_weight_n: f64,
    pub sail_altitude_m: f64,
    pub balloon_altitude_m: f64,
    /// q at the sail from the full wind difference, Pa.
    pub dynamic_pressure_pa: f64,
    /// y_cm / y_l: spanwise arms of the centre of mass and of lift from the tether point.
    pub span_ratio: f64,
    /// The maximum guidance and the trim that gives it.
    pub maximum: ClosedTrimDto,
    /// `optimum_45_deg` (L* = W·y_cm/(√2·y_l)), `taut_tether` (y_cm/y_l > 2), or `lift_cap` (CL_max·q·S).
    pub binding_limit: String,
    /// The lift the maximum would need without the CL_max cap, N, and its CL.
    pub unconstrained_lift_n: f64,
    pub unconstrained_cl: f64,
    /// The trim at the requested CL (control mode `cl` only; null otherwise or when impossible).
    pub at_requested_cl: Option<ClosedTrimDto>,
    /// Why the requested CL has no 2-D trim (slack tether, no moment equilibrium).
    pub at_requested_cl_error: Option<String>,
    /// Static stability with the tether (corrected eq 3.23): estimated neutral point and the CG limit.
    pub stability: ClosedStabilityDto,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct ClosedStabilityDto {
    /// Planform estimate (Helmbold per surface, tail in the wing's downwash), geometry x, m.
    pub neutral_point_x_m: f64,
    /// The sail pitches as if pivoted here, geometry x, m.
    pub effective_pivot_x_m: f64,
    /// (x_np − x_eff)/c, > 0 stable.
    pub static_margin: f64,
    /// The centre of mass must lie ahead of (x below) this, m.
    pub cg_limit_x_m: f64,
    pub stable: bool,
}

fn limit_name(l: GuidanceLimit) -> &'static str {
    match l {
        GuidanceLimit::Optimum45 => "optimum_45_deg",
        GuidanceLimit::TautTether => "taut_tether",
        GuidanceLimit::LiftCap => "lift_cap",
    }
}

/// Closed-form estimate; the request is validated as for an analysis.
pub fn estimate(
    request: &AnalysisRequest,
    limits: &AnalysisLimits,
) -> Result<EstimateResponse, InputError> {
    let p = request.to_problem(limits)?.problem;
    closed_forms(&p).map_err(|m| InputError::field("", m))
}

/// The closed forms of a validated problem.
pub fn closed_forms(p: &Problem) -> Result<EstimateResponse, String> {
    let sail = &p.sail;
    let mass_b = p.balloon_mass_kg().map_err(|e| e.to_string())?;
    let g = &p.gravity;
    let hang = (sail.center_of_mass_m - sail.tether_point_m).norm();
    let w_guess = sail.mass_kg * g.gravity_mps2(p.tether_length_m);
    let h_b = p
        .float_altitude_m(mass_b, w_guess)
        .map_err(|e| e.to_string())?;
    let h_s = h_b - p.tether_length_m - hang;
    let air_s = us76(h_s).map_err(|e| e.to_string())?;
    let air_b = us76(h_b).map_err(|e| e.to_string())?;
    let wb = p.wind.at(h_b).velocity_mps;
    let ws = p.wind.at(h_s).velocity_mps;
    let v = (wb[0] - ws[0]).hypot(wb[1] - ws[1]);
    let q = 0.5 * air_s.density_kg_m3 * v * v;
    let weight = sail.mass_kg * g.gravity_mps2(h_s);
    let (area, chord, _) = p.aero.reference();
    let y_cm = p.mass_arm_m();
    let y_l = p.planform_lift_arm_m();
    let ratio = y_cm / y_l;
    let balloon = Balloon::new(mass_b, p.balloon.volume_m3, p.balloon.drag_coefficient)
        .map_err(|e| e.to_string())?;
    let cap = sail.cl_max * q * area;
    let max = maximum_guidance(weight, ratio, Some(cap)).map_err(|e| e.to_string())?;
    let trim_dto = |t: &sailtrim_physics::closed_form::Trim2d| -> Result<ClosedTrimDto, String> {
        Ok(ClosedTrimDto {
            lift_n: t.lift_n,
            CL: t.lift_n / (q * area),
            theta_x_deg: t.theta_x_rad.to_degrees(),
            guidance_force_n: t.guidance_force_n,
            tether_vertical_load_n: t.vertical_load_n,
            tether_tension_n: t.tension_n,
            cross_wind_drift_mps: drift_from_guidance_mps(
                &balloon,
                air_b.density_kg_m3,
                t.guidance_force_n,
            )
            .map_err(|e| e.to_string())?,
        })
    };
    let (at_requested_cl, at_requested_cl_error) = match p.control {
        ControlMode::LiftCoefficient(cl) => match trim_at_lift(weight, cl * q * area, ratio) {
            Ok(t) => (Some(trim_dto(&t)?), None),
            Err(e) => (None, Some(e.to_string())),
        },
        _ => (None, None),
    };
    let (x_np, cl_alpha) = planform_neutral_point(p, chord);
    let st = static_stability(
        cl_alpha,
        chord,
        x_np,
        sail.tether_point_m.x,
        sail.center_of_mass_m.x,
        1.0 / ratio,
    )
    .map_err(|e| e.to_string())?;
    Ok(EstimateResponse {
        sail_weight_n: weight,
        sail_altitude_m: h_s,
        balloon_altitude_m: h_b,
        dynamic_pressure_pa: q,
        span_ratio: ratio,
        maximum: trim_dto(&max.trim)?,
        binding_limit: limit_name(max.limit).into(),
        unconstrained_lift_n: max.unconstrained_lift_n,
        unconstrained_cl: max.unconstrained_lift_n / (q * area),
        at_requested_cl,
        at_requested_cl_error,
        stability: ClosedStabilityDto {
            neutral_point_x_m: x_np,
            effective_pivot_x_m: st.effective_pivot_m,
            static_margin: st.static_margin,
            cg_limit_x_m: st.cg_limit_m,
            stable: st.stable,
        },
    })
}

/// Classical planform estimate of the neutral point and lift slope (no
/// lattice solve): each surface lifts with Helmbold's slope for its own
/// aspect ratio at the area-weighted quarter chord of its strips; surfaces
/// after the first sit in the first one's downwash, dε/dα = 2·a₁/(π·A₁).
/// Returns (x_np in geometry axes, CL_α per rad on the reference area).
fn planform_neutral_point(p: &Problem, chord: f64) -> (f64, f64) {
    let helmbold = |ar: f64| 2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt());
    let (area_ref, _, span_ref) = p.aero.reference();
    let Some(lattice) = p.aero.lattice() else {
        // Derivative model: its own slope, and the neutral point it implies about the CM.
        if let sailtrim_physics::equilibrium::SailAero::Derivatives(d) = &p.aero {
            let x = p.sail.center_of_mass_m.x - chord * d.pitch_alpha / d.cl_alpha;
            return (x, d.cl_alpha);
        }
        return (
            p.sail.tether_point_m.x,
            helmbold(span_ref * span_ref / area_ref),
        );
    };
    let mut downwash = 0.0;
    let (mut num, mut den) = (0.0, 0.0);
    for (k, surface) in lattice.surfaces.iter().enumerate() {
        let strips =
            &lattice.strips[surface.first_strip..surface.first_strip + surface.strip_count];
        let area: f64 = strips.iter().map(|s| s.area_m2).sum();
        let span: f64 = strips.iter().map(|s| s.width_m).sum();
        if area <= 0.0 {
            continue;
        }
        let x_ac = strips
            .iter()
            .map(|s| s.area_m2 * s.quarter_chord_m().x)
            .sum::<f64>()
            / area;
        let a = helmbold(span * span / area);
        let effectiveness = if k == 0 { 1.0 } else { 1.0 - downwash };
        if k == 0 {
            downwash = 2.0 * a / (std::f64::consts::PI * span * span / area);
        }
        num += a * area * effectiveness * x_ac;
        den += a * area * effectiveness;
    }
    (num / den, den / area_ref)
}
