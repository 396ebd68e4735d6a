//! Row kernels: the velocity that every horseshoe of the lattice induces at
//! one point, for the influence matrix and the bound-midpoint velocities.
//!
//! The horseshoes are held as structure-of-arrays and the loops are written
//! without branches (a degenerate configuration is masked by a select, not
//! skipped), so that the compiler vectorises them; each kernel is compiled
//! for AVX-512 and AVX2 as well as the baseline and picked at run time. The
//! arithmetic is that of [`super::kernel`], which stays the readable reference
//! and is checked against these rows in the tests.

use multiversion::multiversion;

use super::kernel::ON_LINE;
use crate::geometry::mesh::Lattice;
use crate::vector::Vec3;

const INV_FOUR_PI: f64 = 1.0 / (4.0 * std::f64::consts::PI);

/// All horseshoes of a lattice in Prandtl–Glauert coordinates (x / β).
#[derive(Debug, Clone)]
pub(crate) struct Horseshoes {
    ax: Vec<f64>,
    ay: Vec<f64>,
    az: Vec<f64>,
    bx: Vec<f64>,
    by: Vec<f64>,
    bz: Vec<f64>,
    /// Squared bound length times ON_LINE², the on-line tolerance of each leg.
    eps2: Vec<f64>,
    /// ON_LINE²·length⁴: the tolerance on |r_a × r_b|² of each bound segment.
    cross_eps: Vec<f64>,
    /// Core radius⁴ used when the point belongs to another surface.
    core4: Vec<f64>,
    /// Runs of consecutive panels of one component (a geometry surface and
    /// its mirror image, or the surfaces of one AVL `COMPONENT`).
    pub(crate) components: Vec<std::ops::Range<usize>>,
    /// The component ([`LatticeSurface::component`](crate::geometry::mesh::LatticeSurface::component)) of each run.
    pub(crate) component_ids: Vec<usize>,
    inv_beta: f64,
}

/// Velocities (u, v, w) induced at one point by each horseshoe, per unit circulation.
#[derive(Debug, Clone)]
pub(crate) struct Row {
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub w: Vec<f64>,
}

impl Row {
    pub(crate) fn new(n: usize) -> Row {
        Row {
            u: vec![0.0; n],
            v: vec![0.0; n],
            w: vec![0.0; n],
        }
    }
}

impl Horseshoes {
    pub(crate) fn new(lattice: &Lattice, inv_beta: f64, core_per_width: f64) -> Horseshoes {
        let n = lattice.panel_count();
        let mut h = Horseshoes {
            ax: Vec::with_capacity(n),
            ay: Vec::with_capacity(n),
            az: Vec::with_capacity(n),
            bx: Vec::with_capacity(n),
            by: Vec::with_capacity(n),
            bz: Vec::with_capacity(n),
            eps2: Vec::with_capacity(n),
            cross_eps: Vec::with_capacity(n),
            core4: Vec::with_capacity(n),
            components: Vec::new(),
            component_ids: Vec::new(),
            inv_beta,
        };
        for p in &lattice.panels {
            let (a, b) = (p.bound_a, p.bound_b);
            h.ax.push(a.x * inv_beta);
            h.ay.push(a.y);
            h.az.push(a.z);
            h.bx.push(b.x * inv_beta);
            h.by.push(b.y);
            h.bz.push(b.z);
            let l2 = Vec3::new((b.x - a.x) * inv_beta, b.y - a.y, b.z - a.z).norm_squared();
            h.eps2.push(ON_LINE * ON_LINE * l2);
            h.cross_eps.push(ON_LINE * ON_LINE * l2 * l2);
            let width = lattice.strips[p.strip].width_m;
            h.core4.push((core_per_width * width).powi(4));
        }
        let component = |panel: usize| {
            lattice.surfaces[lattice.strips[lattice.panels[panel].strip].surface].component
        };
        let mut start = 0;
        for j in 1..=n {
            if j == n || component(j) != component(start) {
                h.components.push(start..j);
                h.component_ids.push(component(start));
                start = j;
            }
        }
        h
    }

    /// Velocities at `p` from every horseshoe; `own` is the component id the
    /// point belongs to (no core there, AVL's cores elsewhere).
    pub(crate) fn row(&self, p: Vec3, own: usize, out: &mut Row) {
        let p = [p.x * self.inv_beta, p.y, p.z];
        for (c, range) in self.components.iter().enumerate() {
            let r = range.clone();
            let (u, v, w) = (
                &mut out.u[r.clone()],
                &mut out.v[r.clone()],
                &mut out.w[r.clone()],
            );
            let a = [
                &self.ax[r.clone()],
                &self.ay[r.clone()],
                &self.az[r.clone()],
            ];
            let b = [
                &self.bx[r.clone()],
                &self.by[r.clone()],
                &self.bz[r.clone()],
            ];
            if self.component_ids[c] == own {
                exact(
                    p,
                    a,
                    b,
                    [&self.eps2[r.clone()], &self.cross_eps[r]],
                    [u, v, w],
                );
            } else {
                cored(p, a, b, &self.core4[r], [u, v, w]);
            }
            for x in out.u[range.clone()].iter_mut() {
                *x *= self.inv_beta;
            }
        }
    }
}

#[multiversion(targets("x86_64+avx512f+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
fn exact(
    p: [f64; 3],
    a: [&[f64]; 3],
    b: [&[f64]; 3],
    tolerances: [&[f64]; 2],
    out: [&mut [f64]; 3],
) {
    let [eps2, cross_eps] = tolerances;
    let n = eps2.len();
    let cross_eps = &cross_eps[..n];
    let [ax, ay, az] = a;
    let [bx, by, bz] = b;
    let (ax, ay, az, bx, by, bz) = (&ax[..n], &ay[..n], &az[..n], &bx[..n], &by[..n], &bz[..n]);
    let [ou, ov, ow] = out;
    let (ou, ov, ow) = (&mut ou[..n], &mut ov[..n], &mut ow[..n]);
    for j in 0..n {
        let (rax, ray, raz) = (p[0] - ax[j], p[1] - ay[j], p[2] - az[j]);
        let (rbx, rby, rbz) = (p[0] - bx[j], p[1] - by[j], p[2] - bz[j]);
        let na = (rax * rax + ray * ray + raz * raz).sqrt();
        let nb = (rbx * rbx + rby * rby + rbz * rbz).sqrt();
        let cx = ray * rbz - raz * rby;
        let cy = raz * rbx - rax * rbz;
        let cz = rax * rby - ray * rbx;
        let cross2 = cx * cx + cy * cy + cz * cz;
        let dot = rax * rbx + ray * rby + raz * rbz;
        let perp_a = ray * ray + raz * raz;
        let perp_b = rby * rby + rbz * rbz;
        let bound_ok = cross2 > cross_eps[j];
        let (leg_a_ok, leg_b_ok) = (perp_a > eps2[j], perp_b > eps2[j]);
        // One division for the three factors: with d_b = |a||b|(|a||b| + a·b),
        // d_a = |a|·perp_a and d_bb = |b|·perp_b (each kept away from zero
        // where its term is masked anyway), 1/(d_b·d_a·d_bb) gives all three.
        let d_bound = if bound_ok {
            na * nb * (na * nb + dot)
        } else {
            1.0
        };
        let d_a = na * if leg_a_ok { perp_a } else { 1.0 };
        let d_b = nb * if leg_b_ok { perp_b } else { 1.0 };
        let inv = 1.0 / (d_bound * d_a * d_b);
        let fbound = if bound_ok {
            (na + nb) * d_a * d_b * inv
        } else {
            0.0
        };
        let fa = if leg_a_ok {
            (na + rax) * d_bound * d_b * inv
        } else {
            0.0
        };
        let fb = if leg_b_ok {
            (nb + rbx) * d_bound * d_a * inv
        } else {
            0.0
        };
        ou[j] = cx * fbound * INV_FOUR_PI;
        ov[j] = (cy * fbound - rbz * fb + raz * fa) * INV_FOUR_PI;
        ow[j] = (cz * fbound + rby * fb - ray * fa) * INV_FOUR_PI;
    }
}

#[multiversion(targets("x86_64+avx512f+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
fn cored(p: [f64; 3], a: [&[f64]; 3], b: [&[f64]; 3], core4: &[f64], out: [&mut [f64]; 3]) {
    let n = core4.len();
    let [ax, ay, az] = a;
    let [bx, by, bz] = b;
    let (ax, ay, az, bx, by, bz) = (&ax[..n], &ay[..n], &az[..n], &bx[..n], &by[..n], &bz[..n]);
    let [ou, ov, ow] = out;
    let (ou, ov, ow) = (&mut ou[..n], &mut ov[..n], &mut ow[..n]);
    for j in 0..n {
        let c4 = core4[j];
        let (rax, ray, raz) = (p[0] - ax[j], p[1] - ay[j], p[2] - az[j]);
        let (rbx, rby, rbz) = (p[0] - bx[j], p[1] - by[j], p[2] - bz[j]);
        let asq = rax * rax + ray * ray + raz * raz;
        let bsq = rbx * rbx + rby * rby + rbz * rbz;
        let na = asq.sqrt();
        let nb = bsq.sqrt();
        let cx = ray * rbz - raz * rby;
        let cy = raz * rbx - rax * rbz;
        let cz = rax * rby - ray * rbx;
        let cross2 = cx * cx + cy * cy + cz * cz;
        let adb = rax * rbx + ray * rby + raz * rbz;
        let lsq = asq + bsq - 2.0 * adb;
        let t = ((bsq - adb) / (bsq * bsq + c4).sqrt().sqrt()
            + (asq - adb) / (asq * asq + c4).sqrt().sqrt())
            / (cross2 * cross2 + lsq * lsq * c4).sqrt();
        let t = if cross2 > 0.0 { t } else { 0.0 };
        let perp_a = ray * ray + raz * raz;
        let perp_b = rby * rby + rbz * rbz;
        let fa = (1.0 + rax / na) / (perp_a * perp_a + c4).sqrt();
        let fa = if na > 0.0 { fa } else { 0.0 };
        let fb = (1.0 + rbx / nb) / (perp_b * perp_b + c4).sqrt();
        let fb = if nb > 0.0 { fb } else { 0.0 };
        ou[j] = cx * t * INV_FOUR_PI;
        ov[j] = (cy * t - rbz * fb + raz * fa) * INV_FOUR_PI;
        ow[j] = (cz * t + rby * fb - ray * fa) * INV_FOUR_PI;
    }
}

/// The three dot products of `u`, `v`, `w` with `g` in one pass over `g`.
#[multiversion(targets("x86_64+avx512f+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
pub(crate) fn dot3(u: &[f64], v: &[f64], w: &[f64], g: &[f64]) -> [f64; 3] {
    let n = g.len().min(u.len()).min(v.len()).min(w.len());
    let (u, v, w, g) = (&u[..n], &v[..n], &w[..n], &g[..n]);
    let mut acc = [[0.0f64; 8]; 3];
    let chunks = n / 8;
    let lanes = u
        .chunks_exact(8)
        .zip(v.chunks_exact(8))
        .zip(w.chunks_exact(8))
        .zip(g.chunks_exact(8));
    for (((cu, cv), cw), cg) in lanes {
        for l in 0..8 {
            acc[0][l] += cu[l] * cg[l];
            acc[1][l] += cv[l] * cg[l];
            acc[2][l] += cw[l] * cg[l];
        }
    }
    let mut out = [
        acc[0].iter().sum::<f64>(),
        acc[1].iter().sum::<f64>(),
        acc[2].iter().sum::<f64>(),
    ];
    for j in chunks * 8..n {
        out[0] += u[j] * g[j];
        out[1] += v[j] * g[j];
        out[2] += w[j] * g[j];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::mesh::Lattice;
    use crate::geometry::parametric::{ParametricSail, TailParams, WingParams};
    use crate::geometry::{Camber, GeometryLimits};
    use crate::vlm::kernel::{horseshoe, horseshoe_cored};

    /// A wing and a tail: two components, so both row kernels run.
    fn lattice() -> Lattice {
        let sail = ParametricSail {
            wing: WingParams {
                span_m: 8.0,
                root_chord_m: 1.6,
                tip_chord_m: 1.0,
                quarter_chord_sweep_rad: 0.1,
                camber: Camber::FlatPlate,
                tip_twist_rad: 0.0,
                profile_polar: None,
                chordwise_panels: 4,
                spanwise_panels: 9,
            },
            tail: Some(TailParams {
                span_m: 3.0,
                chord_m: 0.8,
                arm_m: 4.0,
                spanwise_center_m: 4.0,
                normal_offset_m: 0.05,
                elevator_chord_fraction: 0.35,
                camber: Camber::FlatPlate,
                profile_polar: None,
                chordwise_panels: 3,
                spanwise_panels: 5,
            }),
        };
        Lattice::new(&sail.to_geometry().unwrap(), &GeometryLimits::default()).unwrap()
    }

    #[test]
    fn the_vectorised_rows_equal_the_reference_kernels() {
        let lattice = lattice();
        for mach in [0.0, 0.5] {
            let inv_beta = 1.0 / (1.0f64 - mach * mach).sqrt();
            let h = Horseshoes::new(&lattice, inv_beta, 2.0);
            assert_eq!(h.components.len(), 2);
            let mut row = Row::new(lattice.panel_count());
            // Control points and bound midpoints of both surfaces, and a point off the lattice.
            let mut points: Vec<(Vec3, usize)> = Vec::new();
            for (c, range) in h.components.iter().enumerate() {
                for i in range.clone().step_by(7) {
                    points.push((lattice.panels[i].control_point, h.component_ids[c]));
                    points.push((lattice.panels[i].bound_midpoint(), h.component_ids[c]));
                }
            }
            points.push((Vec3::new(2.0, 3.3, 0.7), h.component_ids[0]));
            for (p, own) in points {
                h.row(p, own, &mut row);
                for (c, range) in h.components.iter().enumerate() {
                    for j in range.clone() {
                        let panel = &lattice.panels[j];
                        let expected = if h.component_ids[c] == own {
                            horseshoe(p, panel.bound_a, panel.bound_b, inv_beta)
                        } else {
                            let width = lattice.strips[panel.strip].width_m;
                            horseshoe_cored(p, panel.bound_a, panel.bound_b, inv_beta, 2.0 * width)
                        };
                        let got = Vec3::new(row.u[j], row.v[j], row.w[j]);
                        assert!(
                            (got - expected).norm() <= 1e-12 * (1.0 + expected.norm()),
                            "panel {j} at {p:?}: {got:?} vs {expected:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_fused_dot_products_equal_plain_sums() {
        let n = 37;
        let f = |k: usize, s: f64| {
            (0..n)
                .map(|j| ((j * k) as f64 * s).sin())
                .collect::<Vec<_>>()
        };
        let (u, v, w, g) = (f(1, 0.3), f(2, 0.7), f(3, 1.1), f(5, 0.2));
        let plain = |a: &[f64]| a.iter().zip(&g).map(|(x, y)| x * y).sum::<f64>();
        let got = dot3(&u, &v, &w, &g);
        for (d, e) in got.iter().zip([plain(&u), plain(&v), plain(&w)]) {
            assert!((d - e).abs() < 1e-13);
        }
    }
}
