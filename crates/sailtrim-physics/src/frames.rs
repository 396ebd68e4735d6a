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

use crate::vector::Vec3;

/// A 3 × 3 rotation (or any) matrix, row-major.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mat3(pub [[f64; 3]; 3]);

impl Mat3 {
    pub const IDENTITY: Mat3 = Mat3([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);

    /// Right-hand rotation about x.
    pub fn rx(a: f64) -> Mat3 {
        let (s, c) = a.sin_cos();
        Mat3([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    }

    /// Right-hand rotation about y.
    pub fn ry(a: f64) -> Mat3 {
        let (s, c) = a.sin_cos();
        Mat3([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    }

    /// Right-hand rotation about z.
    pub fn rz(a: f64) -> Mat3 {
        let (s, c) = a.sin_cos();
        Mat3([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    }

    /// The matrix whose columns are `a`, `b`, `c`.
    pub fn from_columns(a: Vec3, b: Vec3, c: Vec3) -> Mat3 {
        Mat3([[a.x, b.x, c.x], [a.y, b.y, c.y], [a.z, b.z, c.z]])
    }

    pub fn column(&self, j: usize) -> Vec3 {
        Vec3::new(self.0[0][j], self.0[1][j], self.0[2][j])
    }

    pub fn transpose(&self) -> Mat3 {
        let m = &self.0;
        Mat3([
            [m[0][0], m[1][0], m[2][0]],
            [m[0][1], m[1][1], m[2][1]],
            [m[0][2], m[1][2], m[2][2]],
        ])
    }

    pub fn mul(&self, o: &Mat3) -> Mat3 {
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (0..3).map(|k| self.0[i][k] * o.0[k][j]).sum();
            }
        }
        Mat3(r)
    }

    pub fn apply(&self, v: Vec3) -> Vec3 {
        let m = &self.0;
        Vec3::new(
            m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
        )
    }
}

/// `W[c]F` for the 3-2-1 attitude angles (θx, θy, θz).
pub fn attitude(theta_x: f64, theta_y: f64, theta_z: f64) -> Mat3 {
    Mat3::rz(theta_z)
        .mul(&Mat3::ry(theta_y))
        .mul(&Mat3::rx(theta_x))
}

/// `E[c]W` for a sail whose velocity relative to its air points along the
/// horizontal direction `heading` (east, north; any length but zero).
pub fn wind_frame(heading: [f64; 2]) -> Mat3 {
    let n = heading[0].hypot(heading[1]);
    let x = Vec3::new(heading[0] / n, heading[1] / n, 0.0);
    let y = Vec3::Z;
    Mat3::from_columns(x, y, x.cross(y))
}

/// Geometry axes (G) to sail body axes (F), or back.
pub fn geometry_to_body(v: Vec3) -> Vec3 {
    Vec3::new(-v.x, -v.y, v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wind_frame_of_an_eastward_sail_has_its_normal_to_the_south() {
        let w = wind_frame([20.0, 0.0]);
        assert_eq!(w.column(2), Vec3::new(0.0, -1.0, 0.0));
    }

    #[test]
    fn attitude_matrices_are_orthonormal() {
        let m = attitude(0.3, -0.2, 0.1);
        let p = m.mul(&m.transpose());
        for i in 0..3 {
            for j in 0..3 {
                let e = if i == j { 1.0 } else { 0.0 };
                assert!((p.0[i][j] - e).abs() < 1e-15);
            }
        }
    }
}
