//! AVL 3.52's slender bodies in the lattice: each body is a line of segments
//! carrying a source and a cross-flow doublet whose strengths are set by the
//! onset flow alone (freestream and rotation), with no unknowns of their own.
//!
//! What follows AVL 3.52 (aic.f `SRDSET`, `SRDVELC`, `VSRD`; asetup.f
//! `GUCALC`; aero.f `BDFORC`; docs/physics.md §13):
//! - per unit onset component (u, v, w, p, q, r about the reference point)
//!   segment `s` from node 1 to node 2 carries the source `π(r₂² − r₁²)·U_s`
//!   and the doublet `2·π·½(r₁² + r₂²)·ℓ·U_n`, with `U_s`, `U_n` the onset
//!   velocity at the segment's midpoint along and across its axis, all in
//!   Prandtl–Glauert coordinates (x divided by β), times the body's
//!   [`Body::strength`];
//! - their velocity, spread uniformly along the segment and softened by a
//!   core of the segment's rms radius (AVL's `SRCORE = 1`), is added to the
//!   onset flow at every control point's tangency condition (NOALBE
//!   surfaces too, and through the control normals the control solutions);
//! - the surfaces' forces do not see that velocity (3.52's default,
//!   `LNFLD_WV` off), nor does the Trefftz plane;
//! - the body's own force is `U_n × source` per segment, applied at its
//!   midpoint: the doublets make no force.

use nalgebra::Matrix3;

use super::system::{BASE_UNITS, unit_velocity};
use crate::geometry::Body;
use crate::vector::Vec3;

/// `1/(4π)`.
const FOUR_PI_INV: f64 = 0.25 * std::f64::consts::FRAC_1_PI;

/// One segment of a body line with its strengths per base unit.
#[derive(Debug, Clone)]
struct Segment {
    start: Vec3,
    end: Vec3,
    /// Core radius of its velocity field, m.
    core_m: f64,
    /// Unit axis in Prandtl–Glauert space (zero for a zero-length segment).
    axis: Vec3,
    /// Midpoint minus the rotation centre, m.
    arm: Vec3,
    /// Total source per base unit.
    source: [f64; BASE_UNITS],
    /// Total doublet moment per base unit.
    doublet: [Vec3; BASE_UNITS],
}

/// The bodies of a lattice, ready for the unit solutions and the loads.
#[derive(Debug, Clone, Default)]
pub(crate) struct BodyLines {
    segments: Vec<Segment>,
    inv_beta: f64,
}

impl BodyLines {
    /// `SRDSET`: the segments' unit strengths, rotations about `center`,
    /// with `inv_beta = 1/√(1 − M²)`.
    pub(crate) fn new(bodies: &[Body], center: Vec3, inv_beta: f64) -> BodyLines {
        let mut segments = Vec::new();
        for body in bodies {
            for k in 1..body.nodes_m.len() {
                let (p1, p2) = (body.nodes_m[k - 1], body.nodes_m[k]);
                let (r1, r2) = (body.radii_m[k - 1], body.radii_m[k]);
                if r1 == 0.0 && r2 == 0.0 {
                    // No source, no doublet: nothing to induce or feel.
                    continue;
                }
                let d = pg(p2 - p1, inv_beta);
                let length = d.norm();
                let axis = if length == 0.0 { d } else { d / length };
                let area_change = std::f64::consts::PI * (r2 * r2 - r1 * r1) * body.strength;
                let mean_area = std::f64::consts::PI * 0.5 * (r2 * r2 + r1 * r1) * body.strength;
                let arm = 0.5 * (p1 + p2) - center;
                let mut source = [0.0; BASE_UNITS];
                let mut doublet = [Vec3::zeros(); BASE_UNITS];
                for u in 0..BASE_UNITS {
                    let onset = pg(unit_velocity(u, arm, Vec3::zeros()), inv_beta);
                    let along = onset.dot(&axis);
                    source[u] = area_change * along;
                    doublet[u] = (onset - axis * along) * (mean_area * length * 2.0);
                }
                segments.push(Segment {
                    start: p1,
                    end: p2,
                    core_m: (0.5 * (r1 * r1 + r2 * r2)).sqrt(),
                    axis,
                    arm,
                    source,
                    doublet,
                });
            }
        }
        BodyLines { segments, inv_beta }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The bodies' velocity at `point` per base unit (`VSRD`).
    pub(crate) fn velocity_per_unit(&self, point: Vec3) -> [Vec3; BASE_UNITS] {
        let mut out = [Vec3::zeros(); BASE_UNITS];
        let beta = 1.0 / self.inv_beta;
        for s in &self.segments {
            let (source, doublet) = source_doublet_velocity(point, s.start, s.end, beta, s.core_m);
            for (u, v) in out.iter_mut().enumerate() {
                *v += source * s.source[u] + doublet * s.doublet[u];
            }
        }
        out
    }

    /// The bodies' force and moment about the rotation centre (per unit ρ,
    /// geometry axes) for the base superposition `u` (freestream, rotation).
    pub(crate) fn loads(&self, u: &[f64]) -> (Vec3, Vec3) {
        let (mut force, mut moment) = (Vec3::zeros(), Vec3::zeros());
        for s in &self.segments {
            let f = self.normal_onset(s, u) * strength(&s.source, u);
            force += f;
            moment += s.arm.cross(&f);
        }
        (force, moment)
    }

    /// The derivative of [`BodyLines::loads`] along `du`: exact, unlike
    /// AVL's `FB_U`, which at M > 0 leaves the 1/β out of the onset's x
    /// derivative.
    pub(crate) fn loads_derivative(&self, u: &[f64], du: &[f64]) -> (Vec3, Vec3) {
        let (mut force, mut moment) = (Vec3::zeros(), Vec3::zeros());
        for s in &self.segments {
            let f = self.normal_onset(s, du) * strength(&s.source, u)
                + self.normal_onset(s, u) * strength(&s.source, du);
            force += f;
            moment += s.arm.cross(&f);
        }
        (force, moment)
    }

    /// The onset velocity across segment `s` (Prandtl–Glauert x) for `u`.
    fn normal_onset(&self, s: &Segment, u: &[f64]) -> Vec3 {
        let v = Vec3::new(u[0], u[1], u[2]) + s.arm.cross(&Vec3::new(u[3], u[4], u[5]));
        let v = pg(v, self.inv_beta);
        v - s.axis * v.dot(&s.axis)
    }
}

fn strength(per_unit: &[f64; BASE_UNITS], u: &[f64]) -> f64 {
    per_unit.iter().zip(u).map(|(a, b)| a * b).sum()
}

/// x divided by β (Prandtl–Glauert coordinates).
fn pg(v: Vec3, inv_beta: f64) -> Vec3 {
    Vec3::new(v.x * inv_beta, v.y, v.z)
}

/// AVL's `SRDVELC` (aic.f): the velocity at `x` of a unit total source
/// spread uniformly along the segment `p1 → p2` in Prandtl–Glauert space,
/// and (columns `j`) of a unit total doublet moment along axis `j`, with
/// core radius `core` (`potential (m·r)/(4π|r|³)` per element, the sign of
/// a cylinder's cross-flow disturbance). A point on the line of a segment
/// without a core gets zero, where AVL divides by zero.
pub(crate) fn source_doublet_velocity(
    x: Vec3,
    p1: Vec3,
    p2: Vec3,
    beta: f64,
    core: f64,
) -> (Vec3, Matrix3<f64>) {
    let r1 = Vec3::new((p1.x - x.x) / beta, p1.y - x.y, p1.z - x.z);
    let r2 = Vec3::new((p2.x - x.x) / beta, p2.y - x.y, p2.z - x.z);
    let c2 = core * core;
    let r1sq = r1.norm_squared();
    let r2sq = r2.norm_squared();
    let e1 = (r1sq + c2).sqrt();
    let e2 = (r2sq + c2).sqrt();
    let d = r1.dot(&r2);
    let cross = r1.cross(&r2).norm_squared();
    let along = r1sq + r2sq - 2.0 * d;
    let den = c2 * along + cross;
    if den == 0.0 || e1 == 0.0 || e2 == 0.0 {
        return (Vec3::zeros(), Matrix3::zeros());
    }
    let ai1 = ((d + c2) / e1 - e2) / den;
    let ai2 = ((d + c2) / e2 - e1) / den;
    let mut source = r1 * ai1 + r2 * ai2;
    let mut doublet = Matrix3::zeros();
    for k in 0..3 {
        let rr1 = (r1[k] + r2[k]) / e1 - r1[k] * (d + c2) / (e1 * e1 * e1) - r2[k] / e2;
        let rr2 = (r1[k] + r2[k]) / e2 - r2[k] * (d + c2) / (e2 * e2 * e2) - r1[k] / e1;
        let rrt = 2.0 * r1[k] * (r2sq - d) + 2.0 * r2[k] * (r1sq - d);
        let aj1 = (rr1 - ai1 * rrt) / den;
        let aj2 = (rr2 - ai2 * rrt) / den;
        for j in 0..3 {
            doublet[(k, j)] = -aj1 * r1[j] - aj2 * r2[j];
        }
        doublet[(k, k)] -= ai1 + ai2;
    }
    source *= FOUR_PI_INV;
    source.x /= beta;
    doublet *= FOUR_PI_INV;
    for j in 0..3 {
        doublet[(0, j)] /= beta;
    }
    (source, doublet)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Velocity of `n` point sources (or doublets along `axis`) of total
    /// strength 1 spread along `p1 → p2` (midpoint rule), incompressible, no
    /// core: the independent reference for the kernel's closed form.
    fn quadrature(x: Vec3, p1: Vec3, p2: Vec3, axis: Option<Vec3>) -> Vec3 {
        let n = 20_000;
        let mut v = Vec3::zeros();
        for k in 0..n {
            let p = p1 + (p2 - p1) * ((k as f64 + 0.5) / n as f64);
            let r = x - p;
            let d = r.norm();
            v += match axis {
                // φ = −q/(4π|r|): u = q r/(4π|r|³)
                None => r / (d * d * d),
                // φ = (m·r)/(4π|r|³): u = (m/|r|³ − 3 (m·r) r/|r|⁵)/(4π)
                Some(m) => m / (d * d * d) - r * (3.0 * m.dot(&r) / (d * d * d * d * d)),
            } * (FOUR_PI_INV / n as f64);
        }
        v
    }

    #[test]
    fn the_kernel_is_the_integral_of_point_sources_and_doublets() {
        let cases = [
            (
                Vec3::new(0.3, 0.4, 0.2),
                Vec3::zeros(),
                Vec3::new(1.0, 0.0, 0.0),
            ),
            (
                Vec3::new(1.5, -0.3, 0.25),
                Vec3::new(0.2, 0.0, 0.05),
                Vec3::new(0.9, 0.1, -0.02),
            ),
        ];
        for (x, p1, p2) in cases {
            let (s, d) = source_doublet_velocity(x, p1, p2, 1.0, 0.0);
            let q = quadrature(x, p1, p2, None);
            assert!((s - q).norm() < 1e-7 * q.norm(), "source {s} vs {q}");
            for j in 0..3 {
                let e = [Vec3::x(), Vec3::y(), Vec3::z()][j];
                let q = quadrature(x, p1, p2, Some(e));
                let col = d.column(j).into_owned();
                assert!(
                    (col - q).norm() < 1e-6 * q.norm(),
                    "doublet {j}: {col} vs {q}"
                );
            }
        }
    }

    /// The Fortran transcribed to Python double precision (a helper's,
    /// from aic.f `SRDVELC`, not from this code): compressible and cored.
    #[test]
    fn the_kernel_gives_avls_srdvelc_with_mach_and_core() {
        // AVL's `PI4INV = 0.079577472` is 1/(4π) to 5.7e-9, hence 1e-8.
        let close = |a: Vec3, b: [f64; 3]| {
            let b = Vec3::from(b);
            (a - b).norm() < 1e-8 * b.norm()
        };
        let x = Vec3::new(0.7, 0.4, 0.2);
        let (p1, p2) = (Vec3::zeros(), Vec3::new(2.0, 0.0, 0.0));
        let (s, d) = source_doublet_velocity(x, p1, p2, 0.8, 0.0);
        assert!(close(s, [-0.0168830831, 0.1180670104, 0.0590335052]), "{s}");
        assert!(close(
            d.column(1).into_owned(),
            [0.0134485772, -0.2092256951, -0.2521966106]
        ));
        let (s, d) = source_doublet_velocity(x, p1, p2, 1.0, 0.1);
        assert!(close(s, [-0.0186908526, 0.1348860244, 0.0674430122]), "{s}");
        assert!(close(
            d.column(1).into_owned(),
            [0.0210982134, -0.2279179144, -0.2825664877]
        ));
        let (s, d) = source_doublet_velocity(
            Vec3::new(1.5, -0.3, 0.25),
            Vec3::new(0.2, 0.0, 0.05),
            Vec3::new(0.9, 0.1, -0.02),
            0.9,
            0.07,
        );
        assert!(close(s, [0.0661877339, -0.0229907788, 0.0154625231]), "{s}");
        assert!(close(
            d.column(0).into_owned(),
            [-0.0975250657, 0.0601244522, -0.0404498858]
        ));
    }

    /// The helper's toy of `SRDSET` + `BDFORC` (three nodes, M = 0, α = 5°,
    /// a pitch rate): strengths and forces.
    #[test]
    fn strengths_and_forces_of_a_three_node_body_are_avls() {
        let body = Body {
            name: "toy".into(),
            nodes_m: vec![
                Vec3::zeros(),
                Vec3::new(1.0, 0.0, 0.05),
                Vec3::new(2.0, 0.0, 0.0),
            ],
            radii_m: vec![0.0, 0.2, 0.1],
            strength: 1.0,
        };
        let lines = BodyLines::new(&[body], Vec3::new(0.5, 0.0, 0.0), 1.0);
        let expect = [0.12550692, 0.0, 0.00627535, 0.0, -0.00313767, 0.0];
        for (a, b) in lines.segments[0].source.iter().zip(expect) {
            assert!((a - b).abs() < 1e-8, "{a} vs {b}");
        }
        let (sa, ca) = 5f64.to_radians().sin_cos();
        let u = [ca, 0.0, sa, 0.0, 0.03, 0.0];
        let (f, m) = lines.loads(&u);
        // CF = 2F/S with S = 1.
        let cl = 2.0 * (-f.x * sa + f.z * ca);
        let cd = 2.0 * (f.x * ca + f.z * sa);
        assert!((cl - -0.02140420).abs() < 1e-8, "{cl}");
        assert!((cd - -0.00389932).abs() < 1e-8, "{cd}");
        assert!((2.0 * m.y - 0.03097066).abs() < 1e-8, "{}", 2.0 * m.y);
    }
}
