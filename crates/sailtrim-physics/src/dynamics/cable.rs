//! The quasi-static stiffness of a tether with mass or drag: how the line's
//! end forces change as its ends move.
//!
//! The line is the steady inextensible cable of [`crate::tether`]: given its
//! pull on the sail `T₀` (up the line) at the attachment's altitude `h`, the
//! march gives the chord `d` from the attachment to the top (the balloon) and
//! the line's force on the balloon `F_B`. Quasi-static means the line takes
//! the steady shape of its current ends at once: its own inertia, the drag
//! of its own motion through the air and its waves are left out (valid for
//! motions slower than the line's transverse wave time `L/√(T/μ)`, about
//! 22 s for 15 km of 1 g/m line at 478 N; docs/physics.md §12 says which
//! modes are not). The dynamics needs the inverse map: the end forces
//! for given ends. Linearized about the trim,
//!
//! `δT₀ = J⁻¹·(δd − d_h·δh)`, `δF_B = B·δT₀ + b_h·δh`,
//!
//! with `J = ∂d/∂T₀`, `d_h = ∂d/∂h`, `B = ∂F_B/∂T₀`, `b_h = ∂F_B/∂h` from
//! central differences of the march. `J` is the line's compliance: a
//! sagging line gives way along its chord (finite axial stiffness), a
//! straight massless one would not (`J` singular along the chord). The
//! chord's length is therefore a state of the model with a cable (the
//! straight line keeps it fixed by construction).

use nalgebra::{Matrix3, Vector6};

use super::linear::central_difference;
use crate::atmosphere::{AtmosphereError, GravityModel};
use crate::tether::{Cable, LineStart, integrate};
use crate::vector::{Vec2, Vec3};
use crate::wind::WindProfile;

/// The end forces of the line as affine functions of its chord and the
/// attachment's altitude (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct CableLaw {
    /// Chord from the attachment to the balloon at the trim, m (east–north–up).
    pub chord0_m: Vec3,
    /// Attachment altitude at the trim, m.
    pub bottom_altitude0_m: f64,
    /// The line's pull on the sail at the trim, N.
    pub sail_force0_n: Vec3,
    /// The line's force on the balloon at the trim, N.
    pub balloon_force0_n: Vec3,
    /// `J⁻¹ = ∂T₀/∂d`, N/m: the stiffness seen at the attachment.
    pub stiffness_n_m: Matrix3<f64>,
    /// `∂d/∂h` at fixed `T₀`.
    pub chord_per_altitude: Vec3,
    /// `∂F_B/∂T₀`.
    pub balloon_per_tension: Matrix3<f64>,
    /// `∂F_B/∂h` at fixed `T₀`, N/m.
    pub balloon_per_altitude_n_m: Vec3,
}

/// Why the line has no stiffness at the trim.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CableLawError {
    #[error(transparent)]
    Atmosphere(#[from] AtmosphereError),
    #[error("the line's compliance ∂chord/∂tension is singular at the trim")]
    Singular,
}

/// The steady line of `cable`, `length_m` long, from an attachment at
/// `bottom_altitude_m` pulled with `bottom_tension_n`, moving with
/// `ground_velocity_mps`.
pub struct LineAtTrim<'a> {
    pub cable: &'a Cable,
    pub length_m: f64,
    pub bottom_altitude_m: f64,
    pub bottom_tension_n: Vec3,
    pub ground_velocity_mps: Vec2,
    pub wind: &'a WindProfile,
    pub gravity: &'a GravityModel,
}

impl LineAtTrim<'_> {
    /// Chord and balloon force for pull `t` at attachment altitude `h`.
    pub fn ends(&self, t: Vec3, h: f64) -> Result<(Vec3, Vec3), AtmosphereError> {
        let start = LineStart {
            length_m: self.length_m,
            bottom_altitude_m: h,
            bottom_tension_n: t,
            ground_velocity_mps: self.ground_velocity_mps,
        };
        let line = integrate(self.cable, &start, self.wind, self.gravity, false)?;
        let chord = Vec3::new(line.top_m.x, line.top_m.y, line.top_m.z - h);
        Ok((chord, line.force_on_balloon_n))
    }

    /// The linearized end-force law about this trim.
    pub fn law(&self) -> Result<CableLaw, CableLawError> {
        let t0 = self.bottom_tension_n;
        let h0 = self.bottom_altitude_m;
        let (d0, fb0) = self.ends(t0, h0)?;
        // Fourth-order central differences of (chord, balloon force): the
        // march is smooth in both the pull and the altitude.
        let both = |t: Vec3, h: f64| -> Result<Vector6<f64>, AtmosphereError> {
            let (d, f) = self.ends(t, h)?;
            Ok(Vector6::new(d.x, d.y, d.z, f.x, f.y, f.z))
        };
        let dt = 1e-4 * t0.norm().max(1e-6);
        let mut j = Matrix3::zeros();
        let mut b = Matrix3::zeros();
        for k in 0..3 {
            let mut e = Vec3::zeros();
            e[k] = 1.0;
            let col = central_difference(|s| both(t0 + e * s, h0), dt)?;
            j.set_column(k, &col.fixed_rows::<3>(0));
            b.set_column(k, &col.fixed_rows::<3>(3));
        }
        let col = central_difference(|s| both(t0, h0 + s), 1.0)?;
        let (d_h, b_h): (Vec3, Vec3) =
            (col.fixed_rows::<3>(0).into(), col.fixed_rows::<3>(3).into());
        let stiffness = j.try_inverse().ok_or(CableLawError::Singular)?;
        if stiffness.iter().any(|v| !v.is_finite()) {
            return Err(CableLawError::Singular);
        }
        Ok(CableLaw {
            chord0_m: d0,
            bottom_altitude0_m: h0,
            sail_force0_n: t0,
            balloon_force0_n: fb0,
            stiffness_n_m: stiffness,
            chord_per_altitude: d_h,
            balloon_per_tension: b,
            balloon_per_altitude_n_m: b_h,
        })
    }
}

impl CableLaw {
    /// The line's pull on the sail and its force on the balloon for chord
    /// `chord_m` (attachment → balloon) with the attachment at altitude
    /// `bottom_altitude_m`.
    pub fn forces(&self, chord_m: Vec3, bottom_altitude_m: f64) -> (Vec3, Vec3) {
        let dh = bottom_altitude_m - self.bottom_altitude0_m;
        let dt = self.stiffness_n_m * (chord_m - self.chord0_m - self.chord_per_altitude * dh);
        (
            self.sail_force0_n + dt,
            self.balloon_force0_n
                + self.balloon_per_tension * dt
                + self.balloon_per_altitude_n_m * dh,
        )
    }

    /// The stiffness along the chord, N/m: how hard the line resists
    /// stretching its chord with the direction held.
    pub fn axial_stiffness_n_m(&self) -> f64 {
        let u = self.chord0_m.normalize();
        u.dot(&(self.stiffness_n_m * u))
    }
}
