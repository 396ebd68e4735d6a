//! Frames and rotations of the equilibrium.
//!
//! - **E**: fixed east–north–up, the frame the equilibrium is solved in.
//! - **O**: the thesis's Earth frame: x̂ along the wind at the balloon, ŷ up,
//!   ẑ = x̂ × ŷ cross-wind (to the right looking downwind). Reported only.
//! - **W**: the sail's wind frame: x̂ along the sail's velocity relative to its
//!   local air (horizontal), ŷ up, ẑ = x̂ × ŷ.
//! - **F**: the sail body: `W[c]F = Rz(θz)·Ry(θy)·Rx(θx)`; x̂ forward along the
//!   chord, ŷ along the span towards the tether end (up when hanging), ẑ = x̂ × ŷ.
//! - **G**: the geometry axes of the lattice (AVL's: x aft, y from the wing
//!   root, the tether end, to the tip, z the wing normal). G and F differ by a
//!   half-turn about the normal: `v_F = (−v_G.x, −v_G.y, v_G.z)`, its own
//!   inverse, for vectors and pseudovectors alike (it is a proper rotation).
//!
//! A rotation `A[c]B` is a [`Rotation`]: it takes components in B to
//! components in A (`v_A = A[c]B · v_B`).

use crate::vector::{Vec2, Vec3};

/// A proper rotation of 3-space (nalgebra's, orthonormal by construction).
pub type Rotation = nalgebra::Rotation3<f64>;

/// Right-hand rotation about x by `a` rad.
pub fn rx(a: f64) -> Rotation {
    Rotation::from_axis_angle(&Vec3::x_axis(), a)
}

/// Right-hand rotation about y by `a` rad.
pub fn ry(a: f64) -> Rotation {
    Rotation::from_axis_angle(&Vec3::y_axis(), a)
}

/// Right-hand rotation about z by `a` rad.
pub fn rz(a: f64) -> Rotation {
    Rotation::from_axis_angle(&Vec3::z_axis(), a)
}

/// `W[c]F` for the 3-2-1 attitude angles (θx, θy, θz): `Rz(θz)·Ry(θy)·Rx(θx)`.
pub fn attitude(theta_x: f64, theta_y: f64, theta_z: f64) -> Rotation {
    rz(theta_z) * ry(theta_y) * rx(theta_x)
}

/// `E[c]W` for a sail whose velocity relative to its air points along the
/// horizontal direction `heading` (east, north; any length but zero).
pub fn wind_frame(heading: Vec2) -> Rotation {
    let n = heading.x.hypot(heading.y);
    let x = Vec3::new(heading.x / n, heading.y / n, 0.0);
    let y = Vec3::z();
    Rotation::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[x, y, x.cross(&y)]))
}

/// Geometry axes (G) to sail body axes (F), or back.
pub fn geometry_to_body(v: Vec3) -> Vec3 {
    Vec3::new(-v.x, -v.y, v.z)
}

/// The horizontal part (east, north) of an east–north–up vector.
pub fn horizontal(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// The O frame's horizontal axes (east, north): x̂ along the wind at the
/// balloon (east in a calm), ẑ across it, to the right looking downwind;
/// ŷ is up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OFrame {
    pub x: Vec2,
    pub z: Vec2,
}

impl OFrame {
    /// The frame of a wind `wind_at_balloon_mps` (east, north).
    pub fn of_wind(wind_at_balloon_mps: Vec2) -> OFrame {
        let w = wind_at_balloon_mps;
        let speed = w.x.hypot(w.y);
        let x = if speed > 1e-9 {
            Vec2::new(w.x / speed, w.y / speed)
        } else {
            Vec2::new(1.0, 0.0)
        };
        OFrame {
            x,
            z: Vec2::new(x.y, -x.x),
        }
    }

    /// Component of a horizontal vector along the wind.
    pub fn along(&self, v: Vec2) -> f64 {
        v.x * self.x.x + v.y * self.x.y
    }

    /// Component of a horizontal vector across the wind (O frame z).
    pub fn across(&self, v: Vec2) -> f64 {
        v.x * self.z.x + v.y * self.z.y
    }

    /// An east–north–up vector in O components `[along, up, across]`.
    pub fn from_enu(&self, v: Vec3) -> Vec3 {
        let h = horizontal(v);
        Vec3::new(self.along(h), v.z, self.across(h))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wind_frame_of_an_eastward_sail_has_its_normal_to_the_south() {
        let w = wind_frame(Vec2::new(20.0, 0.0));
        assert_eq!(w * Vec3::z(), Vec3::new(0.0, -1.0, 0.0));
    }

    #[test]
    fn attitude_matrices_are_orthonormal() {
        let m = attitude(0.3, -0.2, 0.1);
        let p = m.matrix() * m.matrix().transpose();
        assert!((p - nalgebra::Matrix3::identity()).abs().max() < 1e-15);
    }

    #[test]
    fn the_attitude_is_nalgebras_roll_pitch_yaw() {
        let (r, p, y) = (0.3, -0.2, 0.1);
        let ours = attitude(r, p, y);
        let theirs = Rotation::from_euler_angles(r, p, y);
        assert!((ours.matrix() - theirs.matrix()).abs().max() < 1e-15);
    }

    #[test]
    fn the_o_frame_of_a_west_wind_has_its_cross_wind_axis_to_the_south() {
        let o = OFrame::of_wind(Vec2::new(10.0, 0.0));
        assert_eq!(o.z, Vec2::new(0.0, -1.0));
        assert_eq!(
            o.from_enu(Vec3::new(2.0, -3.0, 1.0)),
            Vec3::new(2.0, 1.0, 3.0)
        );
        // x̂ × ŷ = ẑ with ŷ up: the frame is right-handed.
        let (x, z) = (Vec3::new(o.x.x, o.x.y, 0.0), Vec3::new(o.z.x, o.z.y, 0.0));
        assert_eq!(x.cross(&Vec3::z()), z);
    }

    #[test]
    fn rotation_about_z_turns_x_into_y() {
        let r = rz(std::f64::consts::FRAC_PI_2) * Vec3::x();
        assert!((r - Vec3::y()).norm() < 1e-15);
    }
}
