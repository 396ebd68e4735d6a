//! The chapter-3 closed forms of a whole problem (physics.md §8, thesis ch. 3
//! with its errata corrected): the guidance a sail can give at most, the
//! lift and roll for it, the tether load, which limit binds, and the static
//! stability condition — without the vortex lattice.
//!
//! Assumptions, all of the thesis's 2-D model: the balloon at its float
//! altitude does not drift (the sail meets the full wind difference between
//! the two altitudes), the sail hangs a tether length below it, the lift acts
//! at the planform's centre of area, and — for the stability condition only —
//! the neutral point and lift slope come from a classical planform estimate
//! ([`closed_form::planform_neutral_point`]).

use super::error::{AnalysisError, NoEquilibrium, NoEquilibriumReason};
use crate::atmosphere::us76;
use crate::balloon::Balloon;
use crate::closed_form::{
    self, ClosedFormError, GuidanceLimit, Trim2d, drift_from_guidance_mps, maximum_guidance,
    static_stability, trim_at_lift,
};
use crate::equilibrium::{ControlMode, Problem, SailAero};

/// The 2-D trim at one lift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedTrim {
    pub lift_n: f64,
    pub cl: f64,
    /// Roll of the span from the vertical, rad.
    pub theta_x_rad: f64,
    /// T_zo: the tether's cross-wind pull on the balloon, N.
    pub guidance_force_n: f64,
    /// T_yo: the tether's vertical load, N.
    pub tether_vertical_load_n: f64,
    pub tether_tension_n: f64,
    /// Cross-wind drift the guidance buys against the balloon's drag, m/s.
    pub cross_wind_drift_mps: f64,
}

/// Static stability with the tether (corrected eq 3.23).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedFormStability {
    /// Planform estimate of the neutral point, geometry x, m.
    pub neutral_point_x_m: f64,
    /// The sail pitches as if pivoted here, geometry x, m.
    pub effective_pivot_x_m: f64,
    /// (x_np − x_eff)/c, > 0 stable.
    pub static_margin: f64,
    /// The centre of mass must lie ahead of (x below) this, m.
    pub cg_limit_x_m: f64,
    pub stable: bool,
}

/// The closed forms of a problem.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedFormEstimate {
    /// Sail weight at its altitude, N.
    pub sail_weight_n: f64,
    pub sail_altitude_m: f64,
    pub balloon_altitude_m: f64,
    /// q at the sail from the full wind difference, Pa.
    pub dynamic_pressure_pa: f64,
    /// y_cm / y_l: spanwise arms of the centre of mass and of lift from the tether point.
    pub span_ratio: f64,
    /// The maximum guidance and the trim that gives it.
    pub maximum: ClosedTrim,
    pub binding_limit: GuidanceLimit,
    /// The lift the maximum would need without the CL_max cap, N, and its CL.
    pub unconstrained_lift_n: f64,
    pub unconstrained_cl: f64,
    /// The trim at the requested CL (control mode CL only), or why it has none.
    pub at_requested_cl: Option<Result<ClosedTrim, ClosedFormError>>,
    pub stability: ClosedFormStability,
}

fn closed_form_failure(e: ClosedFormError) -> AnalysisError {
    AnalysisError::NoEquilibrium(NoEquilibrium::new(
        NoEquilibriumReason::ClosedForm,
        format!("the closed forms have no answer: {e}"),
    ))
}

/// The closed forms of `problem` (validated first).
pub fn estimate(problem: &Problem) -> Result<ClosedFormEstimate, AnalysisError> {
    problem.validate()?;
    let p = problem;
    let sail = &p.sail;
    let mass_b = p.balloon_mass_kg()?;
    let g = &p.gravity;
    let hang = (sail.center_of_mass_m - sail.tether_point_m).norm();
    let w_guess = sail.mass_kg * g.gravity_mps2(p.tether_length_m);
    let h_b = p.float_altitude_m(mass_b, w_guess)?;
    let h_s = h_b - p.tether_length_m - hang;
    let air_s = us76(h_s).map_err(crate::equilibrium::EquilibriumError::from)?;
    let air_b = us76(h_b).map_err(crate::equilibrium::EquilibriumError::from)?;
    let wb = p.wind.at(h_b).velocity_mps;
    let ws = p.wind.at(h_s).velocity_mps;
    let v = (wb.x - ws.x).hypot(wb.y - ws.y);
    if v < 1e-6 {
        // As the full model says of the same input.
        return Err(crate::equilibrium::EquilibriumError::NoRelativeWind.into());
    }
    let q = 0.5 * air_s.density_kg_m3 * v * v;
    let weight = sail.mass_kg * g.gravity_mps2(h_s);
    let (area, chord, _) = p.aero.reference();
    let y_cm = p.mass_arm_m();
    let y_l = p.planform_lift_arm_m();
    let ratio = y_cm / y_l;
    let balloon = Balloon::new(mass_b, p.balloon.volume_m3, p.balloon.drag_coefficient)
        .map_err(|e| closed_form_failure(ClosedFormError::from(e)))?;
    let cap = sail.cl_max * q * area;
    let max = maximum_guidance(weight, ratio, Some(cap)).map_err(closed_form_failure)?;
    let trim = |t: &Trim2d| -> Result<ClosedTrim, ClosedFormError> {
        Ok(ClosedTrim {
            lift_n: t.lift_n,
            cl: t.lift_n / (q * area),
            theta_x_rad: t.theta_x_rad,
            guidance_force_n: t.guidance_force_n,
            tether_vertical_load_n: t.vertical_load_n,
            tether_tension_n: t.tension_n,
            cross_wind_drift_mps: drift_from_guidance_mps(
                &balloon,
                air_b.density_kg_m3,
                t.guidance_force_n,
            )?,
        })
    };
    let at_requested_cl = match p.control {
        ControlMode::LiftCoefficient(cl) => {
            Some(trim_at_lift(weight, cl * q * area, ratio).and_then(|t| trim(&t)))
        }
        _ => None,
    };
    let (x_np, cl_alpha) = match &p.aero {
        SailAero::Lattice(l) => closed_form::planform_neutral_point(l.system.lattice()),
        // The derivative model's own slope, and the neutral point it implies about the CM.
        SailAero::Derivatives(d) => (
            p.sail.center_of_mass_m.x - chord * d.pitch_alpha / d.cl_alpha,
            d.cl_alpha,
        ),
    };
    let st = static_stability(
        cl_alpha,
        chord,
        x_np,
        sail.tether_point_m.x,
        sail.center_of_mass_m.x,
        1.0 / ratio,
    )
    .map_err(closed_form_failure)?;
    Ok(ClosedFormEstimate {
        sail_weight_n: weight,
        sail_altitude_m: h_s,
        balloon_altitude_m: h_b,
        dynamic_pressure_pa: q,
        span_ratio: ratio,
        maximum: trim(&max.trim).map_err(closed_form_failure)?,
        binding_limit: max.limit,
        unconstrained_lift_n: max.unconstrained_lift_n,
        unconstrained_cl: max.unconstrained_lift_n / (q * area),
        at_requested_cl,
        stability: ClosedFormStability {
            neutral_point_x_m: x_np,
            effective_pivot_x_m: st.effective_pivot_m,
            static_margin: st.static_margin,
            cg_limit_x_m: st.cg_limit_m,
            stable: st.stable,
        },
    })
}
