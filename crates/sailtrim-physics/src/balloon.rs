//! The balloon of `physics.md` §4: a super-pressure balloon treated as a point mass of constant
//! volume, with quadratic drag on a sphere, that floats where its buoyancy carries its own mass plus
//! the load hanging on the tether.
//!
//! Frames and signs (`physics.md` §2): ĵo is up, îo horizontal along the wind at the balloon, k̂o
//! horizontal cross-wind (to the right looking downwind). Horizontal vectors here are `[x, z]`, the
//! îo and k̂o components. `T` is the tether force **on the balloon** (it points down toward the sail);
//! `V_rel` is the balloon's velocity relative to its surrounding air.
//!
//! The balances of §4, with `K = ½·π·C_D·ρ(h_B)·R²` (reference area `π·R²`):
//!
//! ```text
//! x:  −K·V_rel,x·|V_rel| + T_x = 0
//! y:  (ρ(h_B)·V − m)·g(h_B) + T_y = 0          (the balloon neither climbs nor sinks)
//! z:  −K·V_rel,z·|V_rel| + T_z = 0
//! ```
//!
//! The horizontal pair inverts in closed form, `V_rel,h = T_h / sqrt(K·|T_h|)` (so
//! `|V_rel| = sqrt(|T_h|/K)`, along the pull), with zero pull giving zero drift; see
//! [`Balloon::drift_from_pull_mps`]. The vertical balance gives the mass that floats at a given
//! altitude under a given load, [`Balloon::mass_to_float_kg`].
//!
//! The methods of [`Balloon`] are plain arithmetic on `f64` and do not check their arguments; build
//! balloons with [`Balloon::new`] or [`Balloon::from_radius`] (or check one with
//! [`Balloon::validate`]) and check densities, gravities and loads with [`check_positive_finite`]
//! and [`check_finite`] where they come from outside. SI units throughout.

use std::f64::consts::PI;

use crate::vector::Vec2;

/// Drag coefficient of a sphere in the balloon's Reynolds-number range (≈1e3–1e5), the value the
/// thesis and `physics.md` §4 use.
pub const SPHERE_DRAG_COEFFICIENT: f64 = 0.47;

/// Why a balloon, or an input to one of its formulas, was refused.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum BalloonError {
    /// A quantity that must be a finite number greater than zero was not.
    #[error("{name} must be a finite number greater than zero, got {value}")]
    NotPositiveFinite {
        /// Which quantity (with its unit), e.g. `"balloon volume (m³)"`.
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
}

/// `value` if it is finite and `> 0`, else [`BalloonError::NotPositiveFinite`] naming `name`.
pub fn check_positive_finite(name: &'static str, value: f64) -> Result<f64, BalloonError> {
    crate::check::positive(value).map_err(|_| BalloonError::NotPositiveFinite { name, value })
}

/// `value` if it is finite, else [`BalloonError::NotFinite`] naming `name`.
pub fn check_finite(name: &'static str, value: f64) -> Result<f64, BalloonError> {
    crate::check::finite(value).map_err(|_| BalloonError::NotFinite { name, value })
}

/// A super-pressure balloon (`physics.md` §4): point mass, constant volume, spherical drag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Balloon {
    /// Balloon + gondola + lift gas, sail excluded, in kg.
    pub mass_kg: f64,
    /// Constant (super-pressure) volume, in m³.
    pub volume_m3: f64,
    /// Drag coefficient `C_D` on the reference area `π·R²` (dimensionless; usually
    /// [`SPHERE_DRAG_COEFFICIENT`]).
    pub drag_coefficient: f64,
}

impl Balloon {
    /// A balloon from its mass (kg), volume (m³) and drag coefficient, each checked to be finite
    /// and greater than zero.
    pub fn new(mass_kg: f64, volume_m3: f64, drag_coefficient: f64) -> Result<Self, BalloonError> {
        let balloon = Self {
            mass_kg,
            volume_m3,
            drag_coefficient,
        };
        balloon.validate()?;
        Ok(balloon)
    }

    /// A balloon from its mass (kg), sphere radius (m) and drag coefficient, with
    /// `V = 4/3·π·R³`; every input checked to be finite and greater than zero.
    pub fn from_radius(
        mass_kg: f64,
        radius_m: f64,
        drag_coefficient: f64,
    ) -> Result<Self, BalloonError> {
        let radius_m = check_positive_finite("balloon radius [m]", radius_m)?;
        Self::new(
            mass_kg,
            Self::volume_from_radius_m3(radius_m),
            drag_coefficient,
        )
    }

    /// Checks that mass, volume and drag coefficient are finite and greater than zero.
    pub fn validate(&self) -> Result<(), BalloonError> {
        check_positive_finite("balloon mass [kg]", self.mass_kg)?;
        check_positive_finite("balloon volume [m³]", self.volume_m3)?;
        check_positive_finite("balloon drag coefficient [-]", self.drag_coefficient)?;
        Ok(())
    }

    /// Radius of the sphere of this volume, `R = (3·V/(4·π))^(1/3)`, in m.
    pub fn radius_m(&self) -> f64 {
        (3.0 * self.volume_m3 / (4.0 * PI)).cbrt()
    }

    /// Volume of a sphere of radius `radius_m`, `V = 4/3·π·R³`, in m³.
    pub fn volume_from_radius_m3(radius_m: f64) -> f64 {
        4.0 / 3.0 * PI * radius_m.powi(3)
    }

    /// The drag constant `K = ½·π·C_D·ρ·R²` in kg/m, so that the drag force is `−K·V_rel·|V_rel|`
    /// (`physics.md` §4), at the air density `density_kg_m3` around the balloon.
    pub fn drag_constant_kg_m(&self, density_kg_m3: f64) -> f64 {
        let radius_m = self.radius_m();
        0.5 * PI * self.drag_coefficient * density_kg_m3 * radius_m * radius_m
    }

    /// Drag force on the balloon, `−K·V_rel·|V_rel|` in N, for a horizontal velocity relative to the
    /// air `velocity_rel_mps = [V_rel,x, V_rel,z]` in m/s. The inverse of
    /// [`drift_from_pull_mps`](Self::drift_from_pull_mps): at equilibrium drag + pull = 0.
    pub fn drag_n(&self, density_kg_m3: f64, velocity_rel_mps: Vec2) -> Vec2 {
        let k_kg_m = self.drag_constant_kg_m(density_kg_m3);
        let speed_mps = velocity_rel_mps.x.hypot(velocity_rel_mps.y);
        Vec2::new(
            -k_kg_m * velocity_rel_mps.x * speed_mps,
            -k_kg_m * velocity_rel_mps.y * speed_mps,
        )
    }

    /// Steady drift of the balloon relative to its air, `[V_rel,x, V_rel,z]` in m/s, under the
    /// horizontal tether pull on the balloon `horizontal_pull_n = [T_x, T_z]` in N:
    /// `V_rel = T_h / sqrt(K·|T_h|)` (`physics.md` §4), i.e. along the pull with speed
    /// `sqrt(|T_h|/K)`. Zero pull gives exactly zero drift (no division by zero).
    pub fn drift_from_pull_mps(&self, density_kg_m3: f64, horizontal_pull_n: Vec2) -> Vec2 {
        let pull_n = horizontal_pull_n.x.hypot(horizontal_pull_n.y);
        if pull_n == 0.0 {
            return Vec2::zeros();
        }
        let inverse_scale = 1.0 / (self.drag_constant_kg_m(density_kg_m3) * pull_n).sqrt();
        horizontal_pull_n * inverse_scale
    }

    /// Net upward force of buoyancy minus the balloon's own weight, `(ρ·V − m)·g` in N, at air
    /// density `density_kg_m3` and gravity `gravity_mps2`. At float it equals the load hanging on
    /// the tether, `−T_y` (`physics.md` §4, y balance).
    pub fn net_lift_n(&self, density_kg_m3: f64, gravity_mps2: f64) -> f64 {
        (density_kg_m3 * self.volume_m3 - self.mass_kg) * gravity_mps2
    }

    /// The balloon mass that floats with volume `volume_m3` at the altitude where the air density is
    /// `density_at_float_kg_m3` and gravity `gravity_at_float_mps2`, carrying the downward tether
    /// load `hanging_load_n` (= `−T_y`, e.g. the sail's weight at zero lift): from
    /// `(ρ·V − m)·g = load`, `m = ρ·V − load/g`, in kg. A result `≤ 0` means that no balloon of
    /// this volume can carry the load there.
    pub fn mass_to_float_kg(
        volume_m3: f64,
        density_at_float_kg_m3: f64,
        gravity_at_float_mps2: f64,
        hanging_load_n: f64,
    ) -> f64 {
        density_at_float_kg_m3 * volume_m3 - hanging_load_n / gravity_at_float_mps2
    }
}
