//! Closed forms of the thesis's chapter 3 (`physics.md` §8): the 2-D trim of a sail hanging on its
//! tether, the lift that gives the most guidance and which limit binds it, the tethered sail's
//! static pitch stability, and the balloon drift that the guidance buys.
//!
//! These are the quick, hand-checkable answers (and the Newton starting point of the full
//! equilibrium, `physics.md` §6); they ignore drag, the third tension component and the rotation of
//! the relative wind by the balloon's drift, all of which lower the real guidance a little.
//!
//! # Errata applied (`physics.md` §9)
//!
//! - eq 3.2, missing from the thesis text, is `T_yo + L·sin θx − W = 0`;
//! - it is `T_zo` (horizontal, cross-wind) that guides the balloon; `T_yo` is the vertical load
//!   (§3.1 text says the opposite);
//! - eq 3.23 is `x_cm < x_T + (y_cm/y_l)·(x_np − x_T)`, not `x_T + (y_l/y_cm)·(x_np − x_T)`;
//! - in §3.2 cases 1 and 3 the sign of `x_T − x_np` is negative when `x_np > x_T` and positive when
//!   `x_np < x_T`;
//! - the "maximum" guidance `½·(y_cm/y_l)·W` of eq 3.7 needs `y_cm/y_l ≤ 2`; beyond that it would
//!   need a tether that pushes, and the taut-tether bound applies instead ([`maximum_guidance`]).
//!
//! # Front view and signs
//!
//! Looking downwind (the relative wind goes into the page), tether point `T` at the origin, span
//! along the sail from `T` to the lower tip, `y_l` and `y_cm` the distances along the span from `T`
//! to the centre of lift and to the centre of mass, `W = m_S·g` the sail's weight:
//!
//! ```text
//!   balloon (far above, on the −k̂o side of the sail)
//!        ╲
//!         ╲  tether; its force on the sail is −T_zo·k̂o + T_yo·ĵo
//!          ╲
//!           ● T   tether point (origin), upper end of the span
//!           │╲
//!           │θx╲  span, rolled by θx from straight down toward +k̂o
//!           │    ● centre of lift, y_l along the span:  L ⟂ span, L·(cos θx·k̂o + sin θx·ĵo)
//!           │      ╲
//!                    ● centre of mass, y_cm along the span:  weight −W·ĵo
//!
//!   ĵo ↑
//!      └──→ k̂o   (looking downwind: cross-wind, to the right; the guidance side for L > 0)
//! ```
//!
//! The thesis's Fig. 3.1 draws the lift toward −k̂o; this module mirrors it so that positive lift,
//! positive roll `θx`, positive guidance `T_zo` and positive drift all point the same way, +k̂o.
//! Magnitudes are unchanged. `T_zo` and `T_yo` are the components of the tether force **on the
//! balloon** along +k̂o and −ĵo (`physics.md` §2's `T`), which is the same as the tether force on
//! the sail with both signs flipped. The 2-D balances of the sail are then
//!
//! ```text
//! Σ F_z = L·cos θx − T_zo = 0                          (eq 3.1)
//! Σ F_y = T_yo + L·sin θx − W = 0                      (eq 3.2, missing in the thesis)
//! Σ M_T = y_l·L − W·y_cm·sin θx = 0                    (eq 3.3, about the tether point)
//! ```
//!
//! so that
//!
//! ```text
//! sin θx = (y_l/y_cm)·L/W
//! T_zo   = L·cos θx = L·sqrt(1 − (L/W)²·(y_l/y_cm)²)   (eq 3.4)  guidance force
//! T_yo   = W − (L²/W)·(y_l/y_cm)                        (eq 3.5)  vertical tether load, ≥ 0 taut
//! ```
//!
//! Lift may be negative (steering to the other side): `θx` and `T_zo` change sign, `T_yo` does not.
//! Only the hanging branch `|θx| ≤ 90°` is returned (the other root of `sin θx` would put the sail
//! above its tether point).
//!
//! Stability positions `x` are measured aft along the chord from any common origin.

use std::f64::consts::FRAC_PI_4;

use crate::balloon::{Balloon, BalloonError};
use crate::check;
use crate::geometry::mesh::Lattice;

/// Why a closed form refused to give a number.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ClosedFormError {
    /// A quantity that must be a finite number greater than zero was not.
    #[error("{name} must be a finite number greater than zero, got {value}")]
    NotPositiveFinite {
        /// Which quantity (with its unit).
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A quantity that must be finite was NaN or infinite.
    #[error("{name} must be a finite number, got {value}")]
    NotFinite {
        /// Which quantity (with its unit).
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// The lift's moment about the tether point exceeds the largest the weight can balance
    /// (`W·y_cm`, with the span horizontal): eq 3.3 has no solution, `|sin θx| > 1`.
    #[error(
        "no moment equilibrium: a lift of {lift_n} N needs sin θx = {sin_theta_x}, beyond ±1; \
         the weight can balance at most |L| = W·y_cm/y_l = {max_lift_n} N"
    )]
    NoMomentEquilibrium {
        /// The requested lift, in N.
        lift_n: f64,
        /// `(y_l/y_cm)·L/W`, which would have to be `sin θx`.
        sin_theta_x: f64,
        /// `W·y_cm/y_l`, in N.
        max_lift_n: f64,
    },
    /// The vertical tether load `T_yo` would be negative: the lift's upward component exceeds the
    /// weight, so the tether would have to pull the sail down (push it away from the balloon above
    /// it). The tether goes slack; there is no steady state.
    #[error(
        "slack tether: a lift of {lift_n} N would need a vertical tether load T_yo = \
         {vertical_load_n} N < 0 (a tether that pushes); the tether stays taut only for \
         |L| ≤ W·sqrt(y_cm/y_l) = {max_lift_n} N"
    )]
    SlackTether {
        /// The requested lift, in N.
        lift_n: f64,
        /// `T_yo = W − (L²/W)·(y_l/y_cm)`, in N (negative).
        vertical_load_n: f64,
        /// `W·sqrt(y_cm/y_l)`, the largest taut-tether lift, in N.
        max_lift_n: f64,
    },
    /// The balloon given for a drift was invalid.
    #[error(transparent)]
    Balloon(#[from] BalloonError),
}

fn positive_finite(name: &'static str, value: f64) -> Result<f64, ClosedFormError> {
    check::positive(value).map_err(|_| ClosedFormError::NotPositiveFinite { name, value })
}

fn finite(name: &'static str, value: f64) -> Result<f64, ClosedFormError> {
    check::finite(value).map_err(|_| ClosedFormError::NotFinite { name, value })
}

/// The 2-D trim of a tethered sail at a given lift (front view of the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trim2d {
    /// Lift `L`, in N (positive toward +k̂o).
    pub lift_n: f64,
    /// Roll of the span from straight down, `θx = asin((y_l/y_cm)·L/W)`, in rad (positive toward
    /// +k̂o, in [−π/2, π/2]).
    pub theta_x_rad: f64,
    /// Guidance force `T_zo = L·cos θx` (eq 3.4): the horizontal cross-wind pull of the tether on
    /// the balloon along +k̂o, in N.
    pub guidance_force_n: f64,
    /// Vertical tether load `T_yo = W − L·sin θx` (eq 3.5): the tether's upward pull on the sail =
    /// its downward pull on the balloon, in N (`≥ 0`; `0` is the taut-tether limit).
    pub vertical_load_n: f64,
    /// Tether tension magnitude `sqrt(T_zo² + T_yo²)`, in N.
    pub tension_n: f64,
    /// Angle of the tether from the vertical, `atan2(T_zo, T_yo)`, in rad: positive when the sail
    /// hangs out on the +k̂o side of the balloon; `π/2` (horizontal) at the taut-tether limit.
    pub tether_angle_from_vertical_rad: f64,
}

impl Trim2d {
    /// Assemble a trim from `L`, `θx`, `T_zo`, `T_yo`.
    fn from_components(
        lift_n: f64,
        theta_x_rad: f64,
        guidance_force_n: f64,
        vertical_load_n: f64,
    ) -> Self {
        Self {
            lift_n,
            theta_x_rad,
            guidance_force_n,
            vertical_load_n,
            tension_n: guidance_force_n.hypot(vertical_load_n),
            tether_angle_from_vertical_rad: guidance_force_n.atan2(vertical_load_n),
        }
    }
}

/// The 2-D trim at lift `lift_n` of a sail of weight `weight_n` (`W = m_S·g`, N) whose spanwise
/// distances from the tether point satisfy `y_cm/y_l = ycm_over_yl`:
///
/// ```text
/// sin θx = (y_l/y_cm)·L/W          (eq 3.3)
/// T_zo   = L·cos θx                (eqs 3.1, 3.4)
/// T_yo   = W − L·sin θx            (eqs 3.2, 3.5)
/// ```
///
/// Errors: [`ClosedFormError::NoMomentEquilibrium`] when `|sin θx| > 1`,
/// [`ClosedFormError::SlackTether`] when `T_yo < 0` (checked in that order; for
/// `y_cm/y_l ≥ 1` the slack tether always comes first as the lift grows, for `y_cm/y_l < 1` the
/// moment limit does); invalid inputs (`W`, ratio not finite and positive, `L` not finite).
pub fn trim_at_lift(
    weight_n: f64,
    lift_n: f64,
    ycm_over_yl: f64,
) -> Result<Trim2d, ClosedFormError> {
    let weight_n = positive_finite("sail weight [N]", weight_n)?;
    let lift_n = finite("lift [N]", lift_n)?;
    let ycm_over_yl = positive_finite("span ratio y_cm/y_l [-]", ycm_over_yl)?;

    let sin_theta_x = lift_n / (weight_n * ycm_over_yl);
    if sin_theta_x.abs() > 1.0 {
        return Err(ClosedFormError::NoMomentEquilibrium {
            lift_n,
            sin_theta_x,
            max_lift_n: weight_n * ycm_over_yl,
        });
    }
    let vertical_load_n = weight_n - lift_n * sin_theta_x;
    if vertical_load_n < 0.0 {
        return Err(ClosedFormError::SlackTether {
            lift_n,
            vertical_load_n,
            max_lift_n: weight_n * ycm_over_yl.sqrt(),
        });
    }
    let cos_theta_x = (1.0 - sin_theta_x * sin_theta_x).sqrt();
    Ok(Trim2d::from_components(
        lift_n,
        sin_theta_x.asin(),
        lift_n * cos_theta_x,
        vertical_load_n,
    ))
}

/// Which limit sets the maximum guidance force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GuidanceLimit {
    /// The unconstrained optimum of eqs 3.6–3.7: `L* = W·y_cm/(√2·y_l)`, `θx = 45°`,
    /// `T_zo = ½·(y_cm/y_l)·W`, `T_yo = W·(1 − ½·y_cm/y_l) ≥ 0`; needs `y_cm/y_l ≤ 2`.
    Optimum45,
    /// `y_cm/y_l > 2`: the 45° optimum would need `T_yo < 0`, so the best is the taut-tether limit
    /// `T_yo = 0`: `L = W·sqrt(y_cm/y_l)`, `sin θx = sqrt(y_l/y_cm)`, `T_zo = W·sqrt(y_cm/y_l − 1)`.
    /// The tether is horizontal there, the edge of slackness: a supremum, not a margin.
    TautTether,
    /// The lift cap `CL_max·q·S` is below the lift of the unconstrained optimum (either of the
    /// above), so the best is to fly at the cap: `L = CL_max·q·S` (the sail at stall).
    LiftCap,
}

/// The largest guidance force a sail can give and which limit sets it ([`maximum_guidance`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaximumGuidance {
    /// The trim at the lift of maximum guidance.
    pub trim: Trim2d,
    /// Which limit binds.
    pub limit: GuidanceLimit,
    /// The lift the maximum would need without the lift cap ([`GuidanceLimit::Optimum45`] or
    /// [`GuidanceLimit::TautTether`]), in N; divide by `q·S` for the lift coefficient it needs.
    pub unconstrained_lift_n: f64,
}

/// The lift that maximises the guidance `T_zo` of a sail of weight `weight_n` (N) with
/// `y_cm/y_l = ycm_over_yl`, optionally capped by `lift_cap_n` = `CL_max·q·S` (N), and which limit
/// binds.
///
/// Derivation: with `sin θx = (y_l/y_cm)·L/W`, `T_zo = L·cos θx = ½·(y_cm/y_l)·W·sin 2θx`, which
/// grows with `θx` up to 45°. At 45° (`L* = W·y_cm/(√2·y_l)`, eq 3.6; `T_zo = ½·(y_cm/y_l)·W`,
/// eq 3.7) the vertical load is `T_yo = W − L*·sin 45° = W·(1 − ½·y_cm/y_l)`, which is `≥ 0` only
/// for `y_cm/y_l ≤ 2`. Beyond, the tether stays taut only while `T_yo = W − (L²/W)·(y_l/y_cm) ≥ 0`,
/// i.e. `L ≤ W·sqrt(y_cm/y_l)`; there `sin θx = sqrt(y_l/y_cm) < sin 45°`, so `T_zo` is still
/// growing and the bound is the maximum: `T_zo = L·cos θx = W·sqrt(y_cm/y_l)·sqrt(1 − y_l/y_cm) =
/// W·sqrt(y_cm/y_l − 1)`, `T_yo = 0`. A lift cap below that lift binds instead; `T_zo` grows with
/// `L` all the way up to the optimum, so the capped best is the cap itself.
pub fn maximum_guidance(
    weight_n: f64,
    ycm_over_yl: f64,
    lift_cap_n: Option<f64>,
) -> Result<MaximumGuidance, ClosedFormError> {
    let weight_n = positive_finite("sail weight [N]", weight_n)?;
    let ycm_over_yl = positive_finite("span ratio y_cm/y_l [-]", ycm_over_yl)?;
    let lift_cap_n = lift_cap_n
        .map(|cap| positive_finite("lift cap CL_max·q·S [N]", cap))
        .transpose()?;

    let (unconstrained, limit) = if ycm_over_yl <= 2.0 {
        let lift_n = weight_n * ycm_over_yl / std::f64::consts::SQRT_2;
        (
            Trim2d::from_components(
                lift_n,
                FRAC_PI_4,
                0.5 * ycm_over_yl * weight_n,
                weight_n * (1.0 - 0.5 * ycm_over_yl),
            ),
            GuidanceLimit::Optimum45,
        )
    } else {
        (
            Trim2d::from_components(
                weight_n * ycm_over_yl.sqrt(),
                (1.0 / ycm_over_yl).sqrt().asin(),
                weight_n * (ycm_over_yl - 1.0).sqrt(),
                0.0,
            ),
            GuidanceLimit::TautTether,
        )
    };
    let unconstrained_lift_n = unconstrained.lift_n;

    match lift_cap_n {
        Some(cap_n) if cap_n < unconstrained_lift_n => Ok(MaximumGuidance {
            trim: trim_at_lift(weight_n, cap_n, ycm_over_yl)?,
            limit: GuidanceLimit::LiftCap,
            unconstrained_lift_n,
        }),
        _ => Ok(MaximumGuidance {
            trim: unconstrained,
            limit,
            unconstrained_lift_n,
        }),
    }
}

/// Dynamic pressure `q = ½·ρ·V²`, in Pa, at air density `density_kg_m3` and airspeed
/// `airspeed_mps`.
pub fn dynamic_pressure_pa(density_kg_m3: f64, airspeed_mps: f64) -> Result<f64, ClosedFormError> {
    let density_kg_m3 = positive_finite("air density [kg/m³]", density_kg_m3)?;
    let airspeed_mps = finite("airspeed [m/s]", airspeed_mps)?;
    Ok(0.5 * density_kg_m3 * airspeed_mps * airspeed_mps)
}

/// Lift `L = CL·q·S` (eq 3.8), in N, from the lift coefficient, the dynamic pressure (Pa) and the
/// reference (projected wing) area (m²). With `CL = CL_max` it is the `lift_cap_n` of
/// [`maximum_guidance`].
pub fn lift_n(
    lift_coefficient: f64,
    dynamic_pressure_pa: f64,
    reference_area_m2: f64,
) -> Result<f64, ClosedFormError> {
    let lift_coefficient = finite("lift coefficient [-]", lift_coefficient)?;
    let dynamic_pressure_pa = positive_finite("dynamic pressure [Pa]", dynamic_pressure_pa)?;
    let reference_area_m2 = positive_finite("reference area [m²]", reference_area_m2)?;
    Ok(lift_coefficient * dynamic_pressure_pa * reference_area_m2)
}

/// Static pitch stability of the tethered sail ([`static_stability`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stability {
    /// `Cm_α = (CL_α/c)·[x_T − x_np + (y_l/y_cm)·(x_cm − x_T)]` (eq 3.22), per rad; `< 0` stable.
    pub cm_alpha_per_rad: f64,
    /// The effective pivot `x_eff = (1 − y_l/y_cm)·x_T + (y_l/y_cm)·x_cm`, in m (same origin as
    /// the inputs): the sail pitches as if pivoted there; `Cm_α = (CL_α/c)·(x_eff − x_np)`.
    pub effective_pivot_m: f64,
    /// Static margin `SM = (x_np − x_eff)/c = −Cm_α/CL_α`, as a fraction of the chord; `> 0` stable.
    pub static_margin: f64,
    /// `Cm_α < 0` (equivalently `SM > 0`, equivalently `x_cm` ahead of [`Self::cg_limit_m`]).
    pub stable: bool,
    /// The aft limit of the centre of mass, `x_T + (y_cm/y_l)·(x_np − x_T)` (corrected eq 3.23), in
    /// m: stable iff `x_cm` is strictly ahead of (less than) it.
    pub cg_limit_m: f64,
}

/// Static pitch stability of a tethered sail (thesis §3.2 with the corrections of `physics.md` §9).
///
/// Inputs: lift-curve slope `CL_α` (1/rad) (> 0), reference chord `c` (m), chordwise positions of
/// the neutral point, tether point and centre of mass (`x` aft from a common origin) (m), and
/// `y_l/y_cm = yl_over_ycm` (> 0).
///
/// From eq 3.20, `Cm = Cm0 + CL·(x_cm − x_np)/c + CL·(1 − y_l/y_cm)·(x_T − x_cm)/c` (lift at the
/// neutral point, the tether's normal force `T_zs = L·(1 − y_l/y_cm)`, eq 3.13, at the tether point,
/// moments about the centre of mass), so
///
/// ```text
/// Cm_α = (CL_α/c)·[x_T − x_np + (y_l/y_cm)·(x_cm − x_T)] = (CL_α/c)·(x_eff − x_np)     (eq 3.22)
/// Cm_α < 0  ⇔  (y_l/y_cm)·(x_cm − x_T) < x_np − x_T  ⇔  x_cm < x_T + (y_cm/y_l)·(x_np − x_T)
/// ```
///
/// The last form is the corrected eq 3.23 (the thesis prints `y_l/y_cm` in place of `y_cm/y_l`).
/// When `x_np > x_T` (case 1) `x_T − x_np < 0` and the centre of mass may lie aft of the tether
/// point; when `x_np = x_T` (case 2) the condition is `x_cm < x_np` whatever `y_l/y_cm`; when
/// `x_np < x_T` (case 3) `x_T − x_np > 0` and the centre of mass must lie ahead of the tether point.
pub fn static_stability(
    cl_alpha_per_rad: f64,
    chord_m: f64,
    x_np_m: f64,
    x_t_m: f64,
    x_cm_m: f64,
    yl_over_ycm: f64,
) -> Result<Stability, ClosedFormError> {
    let cl_alpha_per_rad = positive_finite("lift-curve slope CL_α [1/rad]", cl_alpha_per_rad)?;
    let chord_m = positive_finite("reference chord [m]", chord_m)?;
    let x_np_m = finite("neutral point x_np [m]", x_np_m)?;
    let x_t_m = finite("tether point x_T [m]", x_t_m)?;
    let x_cm_m = finite("centre of mass x_cm [m]", x_cm_m)?;
    let yl_over_ycm = positive_finite("span ratio y_l/y_cm [-]", yl_over_ycm)?;

    let cm_alpha_per_rad =
        cl_alpha_per_rad / chord_m * (x_t_m - x_np_m + yl_over_ycm * (x_cm_m - x_t_m));
    let effective_pivot_m = (1.0 - yl_over_ycm) * x_t_m + yl_over_ycm * x_cm_m;
    Ok(Stability {
        cm_alpha_per_rad,
        effective_pivot_m,
        static_margin: (x_np_m - effective_pivot_m) / chord_m,
        stable: cm_alpha_per_rad < 0.0,
        cg_limit_m: x_t_m + (x_np_m - x_t_m) / yl_over_ycm,
    })
}

/// Cross-wind drift of the balloon relative to its air, in m/s (positive toward +k̂o), bought by the
/// guidance force `guidance_force_n` (`T_zo`, N) against the balloon's drag at the air density
/// `density_at_balloon_kg_m3` around it: [`Balloon::drift_from_pull_mps`] with the horizontal pull
/// `[0, T_zo]` (the 2-D model has no along-wind pull), i.e. `sign(T_zo)·sqrt(|T_zo|/K)`,
/// `K = ½·π·C_D·ρ·R²`.
pub fn drift_from_guidance_mps(
    balloon: &Balloon,
    density_at_balloon_kg_m3: f64,
    guidance_force_n: f64,
) -> Result<f64, ClosedFormError> {
    balloon.validate()?;
    let density_at_balloon_kg_m3 = positive_finite(
        "air density at the balloon [kg/m³]",
        density_at_balloon_kg_m3,
    )?;
    let guidance_force_n = finite("guidance force [N]", guidance_force_n)?;
    Ok(balloon
        .drift_from_pull_mps(
            density_at_balloon_kg_m3,
            crate::vector::Vec2::new(0.0, guidance_force_n),
        )
        .y)
}

/// Classical planform estimate of the neutral point and lift slope (no
/// lattice solve): each surface lifts with Helmbold's slope for its own
/// aspect ratio, `a = 2π·A/(2 + √(A² + 4))`, at the area-weighted quarter
/// chord of its strips; surfaces after the first sit in the first one's
/// downwash, `dε/dα = 2·a₁/(π·A₁)`. Returns (x_np in geometry axes, m;
/// CL_α per rad on the lattice's reference area).
pub fn planform_neutral_point(lattice: &Lattice) -> (f64, f64) {
    let helmbold = |ar: f64| 2.0 * std::f64::consts::PI * ar / (2.0 + (ar * ar + 4.0).sqrt());
    let area_ref = lattice.reference.area_m2;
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
