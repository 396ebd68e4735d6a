//! Static stability of a converged equilibrium.
//!
//! Two margins are reported:
//! - the closed-form, tether-corrected margin of physics.md §8 (the corrected
//!   thesis eq 3.23): the sail pitches as if pivoted at
//!   `x_eff = (1 − y_l/y_cm)·x_T + (y_l/y_cm)·x_cm`, and `SM = (x_np − x_eff)/c`;
//! - the full-model margin from the derivative of the total pitching moment
//!   (aerodynamic + tether) about the centre of mass with respect to α, with
//!   the sail's roll and yaw left to re-trim (the Schur complement of the
//!   attitude stiffness on the pitch axis): in the 2-D limit this is the
//!   closed form's pivot at `x_eff`.
//!
//! The full-model derivatives rotate the sail's attitude by a small angle
//! while holding fixed: the tether force vector (magnitude and direction in
//! the east–north–up frame), the sail's velocity relative to its air (so q
//! and the flow direction in space), its altitude and the elevator. They are
//! central differences of the same equations the solver balances.

use super::{Equilibrium, EquilibriumError, Problem};
use nalgebra::{Complex, Matrix3};

use crate::frames::{Rotation, geometry_to_body, rx, ry, rz};
use crate::vector::Vec3;

/// Stability numbers at an equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Stability {
    /// −Cm_α(full)/CL_α, in reference chords; > 0 stable.
    pub static_margin: f64,
    /// (x_np − x_eff)/c of physics.md §8; > 0 stable.
    pub closed_form_static_margin: f64,
    /// d(total pitching moment)/dα / (q S c), per rad, total moment about the
    /// CM, roll and yaw re-trimmed.
    pub cm_alpha_per_rad: f64,
    /// dCL/dα of the aerodynamics at the trim, per rad.
    pub cl_alpha_per_rad: f64,
    /// Neutral point x (geometry axes, m) of the aerodynamics alone.
    pub neutral_point_x_m: f64,
    /// Effective pivot x_eff (geometry axes, m).
    pub effective_pivot_x_m: f64,
    /// Spanwise distances from the tether point to the centre of lift and of mass, m.
    pub lift_arm_m: f64,
    pub mass_arm_m: f64,
    /// Attitude stiffness K = −∂M/∂φ (N·m/rad) for small rotations φ about
    /// the body axes (x forward along the chord, y up the span, z normal),
    /// moments about the CM; row i is the moment component, column j the rotation axis.
    pub stiffness_nm_per_rad: Matrix3<f64>,
    /// Eigenvalues of K, N·m/rad, by increasing real part.
    pub stiffness_eigenvalues: [Complex<f64>; 3],
    /// All eigenvalues with positive real part: statically stable in all three axes.
    pub stable: bool,
}

/// Total moment about the CM in body axes at attitude `e_f`, the rest held.
fn total_moment(
    problem: &Problem,
    eq: &Equilibrium,
    e_f: &Rotation,
) -> Result<(Vec3, f64), EquilibriumError> {
    let s = &eq.state;
    let f_e = e_f.transpose();
    let va = Vec3::new(s.sail_air_velocity_mps.x, s.sail_air_velocity_mps.y, 0.0);
    let air_g = geometry_to_body(-(f_e * va));
    let alpha = air_g.z.atan2(air_g.x);
    let beta = (-air_g.y / s.airspeed_mps).clamp(-1.0, 1.0).asin();
    let loads = problem.aero.loads(alpha, beta, s.elevator_rad)?;
    let moment = geometry_to_body(loads.moment_cm_per_q_m3) * s.dynamic_pressure_pa;
    let arm = geometry_to_body(problem.sail.tether_point_m - problem.sail.center_of_mass_m);
    let tension_f = f_e * s.tension_at_sail_n;
    Ok((moment + arm.cross(&-tension_f), loads.cl))
}

/// Stability of `eq`.
pub fn analyze(problem: &Problem, eq: &Equilibrium) -> Result<Stability, EquilibriumError> {
    let s = &eq.state;
    let (area, chord, _) = problem.aero.reference();
    let qsc = s.dynamic_pressure_pa * area * chord;
    let h = 1e-5;
    let axes = [rx, ry, rz];
    let mut k = Matrix3::zeros();
    for (j, rot) in axes.iter().enumerate() {
        let (mp, _) = total_moment(problem, eq, &(s.body_to_enu * rot(h)))?;
        let (mm, _) = total_moment(problem, eq, &(s.body_to_enu * rot(-h)))?;
        k.set_column(j, &((mp - mm) * (-0.5 / h)));
    }
    // Pitch: a rotation about geometry +y (body −y) raises α by the same angle.
    let (_, clp) = total_moment(problem, eq, &(s.body_to_enu * ry(-h)))?;
    let (_, clm) = total_moment(problem, eq, &(s.body_to_enu * ry(h)))?;
    // The pitching moment about geometry +y is −(body y), so Cm_α = −K₁₁/(qSc)
    // with everything else held. But the roll and yaw
    // that a pitch rotation excites (the lift's arm along the span, the
    // tether's along the chord) are stiff and re-trim: the pitch stiffness is
    // the Schur complement of K on the span axis. With roll held instead the
    // sail would pivot about its CM, not about x_eff (physics.md §8).
    let cm_alpha = -pitch_stiffness(&k).unwrap_or(k[(1, 1)]) / qsc;
    let cl_alpha = (clp - clm) / (2.0 * h);
    let eigen = eigenvalues(&k).ok_or(EquilibriumError::EigenvaluesNotConverged)?;
    let stable = eigen.iter().all(|e| e.re > 0.0);

    let sail = &problem.sail;
    let lift_arm = centre_of_lift_arm(problem, eq)?;
    let mass_arm = problem.mass_arm_m();
    let ratio = lift_arm / mass_arm;
    let x_np = neutral_point(problem, eq, cl_alpha)?;
    let x_eff = (1.0 - ratio) * sail.tether_point_m.x + ratio * sail.center_of_mass_m.x;
    Ok(Stability {
        static_margin: -cm_alpha / cl_alpha,
        closed_form_static_margin: (x_np - x_eff) / chord,
        cm_alpha_per_rad: cm_alpha,
        cl_alpha_per_rad: cl_alpha,
        neutral_point_x_m: x_np,
        effective_pivot_x_m: x_eff,
        lift_arm_m: lift_arm,
        mass_arm_m: mass_arm,
        stiffness_nm_per_rad: k,
        stiffness_eigenvalues: eigen,
        stable,
    })
}

/// K₁₁ − K₁ᵣ·K_rr⁻¹·K_r₁ (r: roll and yaw, axes 0 and 2): the pitch
/// stiffness with roll and yaw in equilibrium; `None` if K_rr is singular.
fn pitch_stiffness(k: &Matrix3<f64>) -> Option<f64> {
    let (a, b, c, d) = (k[(0, 0)], k[(0, 2)], k[(2, 0)], k[(2, 2)]);
    let det = a * d - b * c;
    // NaN fails the comparison too and is refused with it.
    if det
        .abs()
        .partial_cmp(&(1e-12 * (a.abs() + d.abs()).powi(2)))
        != Some(std::cmp::Ordering::Greater)
    {
        return None;
    }
    // Roll and yaw that cancel the roll and yaw moments of a unit pitch rotation.
    let (u0, u1) = (k[(0, 1)], k[(2, 1)]);
    let x0 = (d * u0 - b * u1) / det;
    let x1 = (a * u1 - c * u0) / det;
    Some(k[(1, 1)] - (k[(1, 0)] * x0 + k[(1, 2)] * x1))
}

/// Neutral point of the aerodynamics alone: x where dCm/dα = 0.
fn neutral_point(
    problem: &Problem,
    eq: &Equilibrium,
    cl_alpha: f64,
) -> Result<f64, EquilibriumError> {
    let s = &eq.state;
    let h = 1e-5;
    let (area, chord, _) = problem.aero.reference();
    let m = |a: f64| {
        problem
            .aero
            .loads(a, s.beta_rad, s.elevator_rad)
            .map(|l| l.moment_cm_per_q_m3.y / (area * chord))
    };
    let cm_alpha_cm = (m(s.alpha_rad + h)? - m(s.alpha_rad - h)?) / (2.0 * h);
    Ok(problem.sail.center_of_mass_m.x - chord * cm_alpha_cm / cl_alpha)
}

/// Spanwise distance from the tether point to the centre of lift, m: from
/// the strip loads of the lattice at the trim, or the line of action that
/// the derivative model's own roll and yaw moments give its force at the
/// trim (mid-span of its reference span if it has no force across the span).
fn centre_of_lift_arm(problem: &Problem, eq: &Equilibrium) -> Result<f64, EquilibriumError> {
    let y_t = problem.sail.tether_point_m.y;
    match &problem.aero {
        super::SailAero::Lattice(l) => {
            let s = &eq.state;
            let r = l
                .system
                .evaluate(&l.condition(s.alpha_rad, s.beta_rad, s.elevator_rad))?;
            let (num, den) = r.strips.iter().fold((0.0, 0.0), |(n, d), st| {
                let lift = st.circulation_m * st.width_m;
                (n + lift * (st.position_m.y - y_t).abs(), d + lift)
            });
            Ok(if den.abs() > 1e-12 {
                num / den
            } else {
                0.5 * problem.aero.reference().2
            })
        }
        super::SailAero::Derivatives(d) => {
            let s = &eq.state;
            let y_cm = problem.sail.center_of_mass_m.y;
            Ok(
                d.centre_of_pressure_offset_m(s.alpha_rad, s.beta_rad, s.elevator_rad)
                    .map_or(0.5 * d.span_m, |y| (y_cm + y - y_t).abs()),
            )
        }
    }
}

/// Eigenvalues of a real 3 × 3 matrix, by increasing real part (then
/// imaginary part); `None` if the Schur iteration does not converge or the
/// matrix is not finite.
fn eigenvalues(k: &Matrix3<f64>) -> Option<[Complex<f64>; 3]> {
    if !k.iter().all(|v| v.is_finite()) {
        return None;
    }
    let schur = k.try_schur(f64::EPSILON, 500)?;
    let mut e: [Complex<f64>; 3] = schur.complex_eigenvalues().into();
    e.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    Some(e)
}
