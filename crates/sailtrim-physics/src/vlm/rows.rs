//! Row kernels: the velocity that every horseshoe of the lattice induces at
//! one point, as the normal wash of a row of the influence matrix or as the
//! three velocity components at a bound midpoint.
//!
//! The horseshoes are held as structure-of-arrays and the loops are written
//! without branches (a degenerate configuration is masked by a select, not
//! skipped), so that the compiler vectorises them. They run inside
//! [`pulp::Arch::dispatch`], which compiles them for AVX-512 (pulp's x86-v4:
//! AVX-512 F/BW/CD/DQ/VL, what Skylake-X and later have), AVX2 + FMA, or the
//! baseline, and picks the best the processor has at run time.
//! (`multiversion`, used before, adds Ice Lake's AVX-512 extensions to any
//! AVX-512 target, so a processor without VBMI or GFNI ran its AVX2 code.)
//! The arithmetic is that of [`super::kernel`], which stays the readable
//! reference and is checked against these rows in the tests.

use pulp::{Arch, Simd, WithSimd};

use super::kernel::ON_LINE;
use crate::geometry::mesh::Lattice;
use crate::vector::Vec3;

pub(super) const INV_FOUR_PI: f64 = 1.0 / (4.0 * std::f64::consts::PI);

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
    arch: Arch,
}

impl Horseshoes {
    pub(crate) fn new(lattice: &Lattice, inv_beta: f64, core_per_width: f64) -> Horseshoes {
        let order: Vec<usize> = (0..lattice.panel_count()).collect();
        Self::in_order(lattice, inv_beta, core_per_width, &order)
    }

    /// The horseshoes of the panels `order` (a permutation of the lattice's),
    /// in that order: the rows come out indexed by position in `order`.
    pub(crate) fn in_order(
        lattice: &Lattice,
        inv_beta: f64,
        core_per_width: f64,
        order: &[usize],
    ) -> Horseshoes {
        let n = order.len();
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
            arch: Arch::new(),
        };
        for &i in order {
            let p = &lattice.panels[i];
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
        let component = |k: usize| component_of(lattice, order[k]);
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

    /// The normal wash `v·n` at `p` from every horseshoe, into `out`; `own`
    /// is the component the point belongs to (no core there, AVL's cores
    /// elsewhere).
    pub(crate) fn normal_wash(&self, p: Vec3, normal: Vec3, own: usize, out: &mut [f64]) {
        // The x-velocity comes back from Prandtl–Glauert coordinates times 1/β.
        let n = [normal.x * self.inv_beta, normal.y, normal.z];
        self.each_component(p, own, |kernel| {
            let r = kernel.range.clone();
            self.row(kernel, Out::Normal(n, &mut out[r]))
        });
    }

    /// The velocities (u, v, w) at `p` from every horseshoe, per unit circulation.
    pub(crate) fn velocities(&self, p: Vec3, own: usize, out: [&mut [f64]; 3]) {
        let [u, v, w] = out;
        self.each_component(p, own, |kernel| {
            let r = kernel.range.clone();
            let out = [&mut u[r.clone()], &mut v[r.clone()], &mut w[r]];
            self.row(kernel, Out::Velocity(self.inv_beta, out))
        });
    }

    /// One kernel's row: in explicit AVX-512 where the processor has it
    /// (`rows_v4`, no divider), else vectorised by the compiler for the
    /// instruction set dispatched to.
    fn row(&self, kernel: Kernel<'_>, out: Out<'_>) {
        #[cfg(target_arch = "x86_64")]
        if let Arch::V4(simd) = self.arch {
            return super::rows_v4::rows(simd, kernel, out);
        }
        self.arch.dispatch(Rows { kernel, out })
    }

    fn each_component(&self, p: Vec3, own: usize, mut run: impl FnMut(Kernel<'_>)) {
        let p = [p.x * self.inv_beta, p.y, p.z];
        for (c, range) in self.components.iter().enumerate() {
            let r = range.clone();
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
            let form = if self.component_ids[c] == own {
                Form::Exact {
                    eps2: &self.eps2[r.clone()],
                    cross_eps: &self.cross_eps[r.clone()],
                }
            } else {
                Form::Cored {
                    core4: &self.core4[r.clone()],
                }
            };
            run(Kernel {
                p,
                a,
                b,
                form,
                range: r,
            });
        }
    }
}

/// The component ([`LatticeSurface::component`](crate::geometry::mesh::LatticeSurface::component)) of panel `i`.
pub(crate) fn component_of(lattice: &Lattice, i: usize) -> usize {
    lattice.surfaces[lattice.strips[lattice.panels[i].strip].surface].component
}

/// The horseshoes of one component seen from one point.
pub(super) struct Kernel<'a> {
    pub(super) p: [f64; 3],
    pub(super) a: [&'a [f64]; 3],
    pub(super) b: [&'a [f64]; 3],
    pub(super) form: Form<'a>,
    pub(super) range: std::ops::Range<usize>,
}

/// The point's own surface (no core, on-line tolerances) or another's (AVL's core).
#[derive(Clone, Copy)]
pub(super) enum Form<'a> {
    Exact {
        eps2: &'a [f64],
        cross_eps: &'a [f64],
    },
    Cored {
        core4: &'a [f64],
    },
}

/// What a row writes: the normal wash with the (x-scaled) normal, or the
/// three components with the x-velocity scale 1/β.
pub(super) enum Out<'a> {
    Normal([f64; 3], &'a mut [f64]),
    Velocity(f64, [&'a mut [f64]; 3]),
}

struct Rows<'a> {
    kernel: Kernel<'a>,
    out: Out<'a>,
}

impl WithSimd for Rows<'_> {
    type Output = ();

    // Inlined into pulp's target-feature functions, so the loops below are
    // vectorised for the instruction set dispatched to. Each loop calls the
    // kernel directly: a closure stayed an out-of-line scalar call per
    // horseshoe, at twice the time of the AVX2 code it replaced.
    #[inline(always)]
    fn with_simd<S: Simd>(self, _simd: S) -> Self::Output {
        let Kernel { p, a, b, form, .. } = self.kernel;
        macro_rules! rows {
            ($n:expr, |$j:ident| $kernel:expr) => {{
                let n = $n;
                match self.out {
                    Out::Normal(nrm, wash) => {
                        for ($j, o) in wash[..n].iter_mut().enumerate() {
                            let [u, v, w] = $kernel;
                            *o = u * nrm[0] + v * nrm[1] + w * nrm[2];
                        }
                    }
                    Out::Velocity(inv_beta, [ou, ov, ow]) => {
                        let (ou, ov, ow) = (&mut ou[..n], &mut ov[..n], &mut ow[..n]);
                        for $j in 0..n {
                            let [u, v, w] = $kernel;
                            ou[$j] = u * inv_beta;
                            ov[$j] = v;
                            ow[$j] = w;
                        }
                    }
                }
            }};
        }
        match form {
            Form::Exact { eps2, cross_eps } => {
                let n = eps2.len();
                let (eps2, cross_eps) = (&eps2[..n], &cross_eps[..n]);
                let a = [&a[0][..n], &a[1][..n], &a[2][..n]];
                let b = [&b[0][..n], &b[1][..n], &b[2][..n]];
                rows!(n, |j| exact(p, a, b, eps2[j], cross_eps[j], j))
            }
            Form::Cored { core4 } => {
                let n = core4.len();
                let a = [&a[0][..n], &a[1][..n], &a[2][..n]];
                let b = [&b[0][..n], &b[1][..n], &b[2][..n]];
                rows!(n, |j| cored(p, a, b, core4[j], j))
            }
        }
    }
}

/// [`super::kernel::horseshoe`] for horseshoe `j` (times 4π, x unscaled).
#[inline(always)]
pub(super) fn exact(
    p: [f64; 3],
    a: [&[f64]; 3],
    b: [&[f64]; 3],
    eps2: f64,
    cross_eps: f64,
    j: usize,
) -> [f64; 3] {
    let (rax, ray, raz) = (p[0] - a[0][j], p[1] - a[1][j], p[2] - a[2][j]);
    let (rbx, rby, rbz) = (p[0] - b[0][j], p[1] - b[1][j], p[2] - b[2][j]);
    let na = (rax * rax + ray * ray + raz * raz).sqrt();
    let nb = (rbx * rbx + rby * rby + rbz * rbz).sqrt();
    let cx = ray * rbz - raz * rby;
    let cy = raz * rbx - rax * rbz;
    let cz = rax * rby - ray * rbx;
    let cross2 = cx * cx + cy * cy + cz * cz;
    let dot = rax * rbx + ray * rby + raz * rbz;
    let perp_a = ray * ray + raz * raz;
    let perp_b = rby * rby + rbz * rbz;
    let bound_ok = cross2 > cross_eps;
    let (leg_a_ok, leg_b_ok) = (perp_a > eps2, perp_b > eps2);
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
    [
        cx * fbound * INV_FOUR_PI,
        (cy * fbound - rbz * fb + raz * fa) * INV_FOUR_PI,
        (cz * fbound + rby * fb - ray * fa) * INV_FOUR_PI,
    ]
}

/// [`super::kernel::horseshoe_cored`] for horseshoe `j` (x unscaled).
#[inline(always)]
pub(super) fn cored(p: [f64; 3], a: [&[f64]; 3], b: [&[f64]; 3], c4: f64, j: usize) -> [f64; 3] {
    let (rax, ray, raz) = (p[0] - a[0][j], p[1] - a[1][j], p[2] - a[2][j]);
    let (rbx, rby, rbz) = (p[0] - b[0][j], p[1] - b[1][j], p[2] - b[2][j]);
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
    [
        cx * t * INV_FOUR_PI,
        (cy * t - rbz * fb + raz * fa) * INV_FOUR_PI,
        (cz * t + rby * fb - ray * fa) * INV_FOUR_PI,
    ]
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

    /// Every instruction set this processor has, and the baseline.
    fn instruction_sets() -> Vec<Arch> {
        let mut sets = vec![Arch::Scalar];
        if let Some(v3) = pulp::x86::V3::try_new() {
            sets.push(Arch::V3(v3));
        }
        if let Some(v4) = pulp::x86::V4::try_new() {
            sets.push(Arch::V4(v4));
        }
        sets
    }

    #[test]
    fn the_vectorised_rows_equal_the_reference_kernels_on_every_instruction_set() {
        let lattice = lattice();
        let n = lattice.panel_count();
        for arch in instruction_sets() {
            for mach in [0.0, 0.5] {
                let inv_beta = 1.0 / (1.0f64 - mach * mach).sqrt();
                let mut h = Horseshoes::new(&lattice, inv_beta, 2.0);
                h.arch = arch;
                assert_eq!(h.components.len(), 2);
                let (mut u, mut v, mut w, mut wash) =
                    (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                // Control points and bound midpoints of both surfaces, and a point off the lattice.
                let mut points: Vec<(Vec3, usize)> = Vec::new();
                for (c, range) in h.components.iter().enumerate() {
                    for i in range.clone().step_by(7) {
                        points.push((lattice.panels[i].control_point, h.component_ids[c]));
                        points.push((lattice.panels[i].bound_midpoint(), h.component_ids[c]));
                    }
                }
                points.push((Vec3::new(2.0, 3.3, 0.7), h.component_ids[0]));
                let normal = Vec3::new(0.1, -0.2, 0.9).normalize();
                for (p, own) in points {
                    h.velocities(p, own, [&mut u, &mut v, &mut w]);
                    h.normal_wash(p, normal, own, &mut wash);
                    for (c, range) in h.components.iter().enumerate() {
                        for j in range.clone() {
                            let panel = &lattice.panels[j];
                            let expected = if h.component_ids[c] == own {
                                horseshoe(p, panel.bound_a, panel.bound_b, inv_beta)
                            } else {
                                let width = lattice.strips[panel.strip].width_m;
                                horseshoe_cored(
                                    p,
                                    panel.bound_a,
                                    panel.bound_b,
                                    inv_beta,
                                    2.0 * width,
                                )
                            };
                            let got = Vec3::new(u[j], v[j], w[j]);
                            let tolerance = 1e-12 * (1.0 + expected.norm());
                            assert!(
                                (got - expected).norm() <= tolerance,
                                "{arch:?}, panel {j} at {p:?}: {got:?} vs {expected:?}"
                            );
                            assert!(
                                (wash[j] - expected.dot(&normal)).abs() <= tolerance,
                                "{arch:?}, panel {j} at {p:?}: wash {} vs {}",
                                wash[j],
                                expected.dot(&normal)
                            );
                        }
                    }
                }
            }
        }
    }
}
