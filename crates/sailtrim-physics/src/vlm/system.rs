//! The factored vortex-lattice system of one lattice at one Mach number:
//! influence matrix, LU factors, unit circulation solutions, and the induced
//! velocities those solutions cause at the bound-vortex midpoints.
//!
//! The circulation is linear in the freestream and body rates, and (with
//! AVL's linearised control normals) in each control deflection times those:
//! `Γ = Σₖ cₖ·Gₖ + Σ_c δ_c Σₖ cₖ·G_{c,k}` with `c = (u, v, w, p, q, r)`.
//! So the `6·(1 + controls)` unit solutions are computed once and every
//! condition afterwards costs O(N).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Mat, Par};

use super::VlmError;
use super::kernel::trefftz_vortex;
use super::rows::{Horseshoes, Row, dot3};
use crate::geometry::mesh::Lattice;
use crate::vector::Vec3;

/// Number of base unit inputs: freestream (u, v, w) and body rates (p, q, r).
pub const BASE_UNITS: usize = 6;

/// A lattice with its influence matrix factored and its unit solutions.
#[derive(Debug, Clone)]
pub struct VlmSystem {
    pub(crate) lattice: Lattice,
    pub(crate) mach: f64,
    /// Point about which the unit body rates turn (the lattice reference point).
    pub(crate) rotation_center: Vec3,
    /// Unit circulations, `units × N`, row `k` at `[k * N..(k + 1) * N]`.
    pub(crate) gamma: Vec<f64>,
    /// Induced velocity at each bound midpoint for each unit solution, same layout.
    pub(crate) induced: Vec<Vec3>,
    /// Bound-vortex force points ([`Panel::force_point`](crate::geometry::mesh::Panel::force_point)) and vectors (b − a), per panel.
    pub(crate) midpoints: Vec<Vec3>,
    pub(crate) bound_vectors: Vec<Vec3>,
    /// Trefftz-plane normal wash at strip `s` per unit circulation of strip `t`, `[s * S + t]`.
    pub(crate) trefftz: Vec<f64>,
    /// Whether the loads include the forces on the trailing legs' stretch
    /// over the surface (AVL's `LTRFORCE`; see `VlmSystem::with_trailing_leg_forces`).
    pub(crate) trailing_leg_forces: bool,
}

/// Timings of the phases of [`VlmSystem::new`], for benches and logs.
#[derive(Debug, Clone, Copy, Default)]
pub struct PhaseTimes {
    pub assembly_s: f64,
    pub factorization_s: f64,
    pub unit_solves_s: f64,
    pub induced_s: f64,
}

impl VlmSystem {
    /// Assembles and factors the system for `lattice` at Mach `mach` (0 ≤ M < 0.9).
    pub fn new(lattice: Lattice, mach: f64) -> Result<VlmSystem, VlmError> {
        Self::with_times(lattice, mach).map(|(s, _)| s)
    }

    /// As [`VlmSystem::new`], also reporting how long each phase took.
    pub fn with_times(lattice: Lattice, mach: f64) -> Result<(VlmSystem, PhaseTimes), VlmError> {
        if !(0.0..0.9).contains(&mach) {
            return Err(VlmError::MachOutOfRange { mach });
        }
        let inv_beta = 1.0 / (1.0 - mach * mach).sqrt();
        let mut times = PhaseTimes::default();
        let clock = std::time::Instant::now();
        let aic = influence_matrix(&lattice, inv_beta);
        times.assembly_s = clock.elapsed().as_secs_f64();

        let clock = std::time::Instant::now();
        // `aic` holds Aᵀ; its LU solves A·Γ = b by a transposed solve.
        let lu = Lu::factor(aic)?;
        times.factorization_s = clock.elapsed().as_secs_f64();

        let clock = std::time::Instant::now();
        let rotation_center = lattice.reference.point_m;
        let mut rhs = unit_right_hand_sides(&lattice, rotation_center);
        lu.solve_transposed(&mut rhs);
        let n = lattice.panel_count();
        let units = rhs.ncols();
        let mut gamma = vec![0.0; units * n];
        for k in 0..units {
            for i in 0..n {
                gamma[k * n + i] = rhs[(i, k)];
            }
        }
        if gamma.iter().any(|g| !g.is_finite()) {
            return Err(VlmError::Singular);
        }
        times.unit_solves_s = clock.elapsed().as_secs_f64();

        let clock = std::time::Instant::now();
        let midpoints: Vec<Vec3> = lattice.panels.iter().map(|p| p.force_point()).collect();
        let bound_vectors: Vec<Vec3> = lattice
            .panels
            .iter()
            .map(|p| p.bound_b - p.bound_a)
            .collect();
        let induced = induced_at_midpoints(&lattice, &midpoints, &gamma, units, inv_beta);
        let trefftz = trefftz_matrix(&lattice);
        times.induced_s = clock.elapsed().as_secs_f64();
        Ok((
            VlmSystem {
                lattice,
                mach,
                rotation_center,
                gamma,
                induced,
                midpoints,
                bound_vectors,
                trefftz,
                trailing_leg_forces: false,
            },
            times,
        ))
    }

    pub fn lattice(&self) -> &Lattice {
        &self.lattice
    }

    pub fn mach(&self) -> f64 {
        self.mach
    }

    /// Number of unit solutions: `6·(1 + controls)`.
    pub fn unit_count(&self) -> usize {
        BASE_UNITS * (1 + self.lattice.controls.len())
    }
}

/// Vortex core radius between different surfaces, as a multiple of the
/// inducing strip's width: AVL's default (VRCOREW = 2, VRCOREC = 0). Within a
/// surface (and its mirror image) no core is used.
pub(crate) const CORE_PER_STRIP_WIDTH: f64 = 2.0;

/// The transposed influence matrix `Aᵀ`, at Mach 0, where `A[i][j]` is the
/// normal velocity at control point `i` induced by unit horseshoe `j`.
/// Public so that benches can time the assembly alone.
pub fn assemble_influence_matrix(lattice: &Lattice) -> Mat<f64> {
    influence_matrix(lattice, 1.0)
}

fn influence_matrix(lattice: &Lattice, inv_beta: f64) -> Mat<f64> {
    let panels = &lattice.panels;
    let n = panels.len();
    let horseshoes = Horseshoes::new(lattice, inv_beta, CORE_PER_STRIP_WIDTH);
    let own = component_indices(&horseshoes, n);
    // Row i of A (the normal wash at control point i) is column i of Aᵀ,
    // contiguous in faer's column-major storage: the system keeps Aᵀ.
    let mut at = Mat::<f64>::zeros(n, n);
    let mut row = Row::new(n);
    for (i, p) in panels.iter().enumerate() {
        let col = at.col_mut(i);
        if let Some(strip) = kutta_free(lattice, i) {
            // AVL's NOWAKE (asetup.f SETUP): this row is Σ_strip Γ = 0.
            for (j, a) in col.iter_mut().enumerate() {
                let k = j.wrapping_sub(strip.first_panel);
                *a = if k < strip.panel_count { 1.0 } else { 0.0 };
            }
            continue;
        }
        horseshoes.row(p.control_point, own[i], &mut row);
        let nrm = p.normal;
        for (j, a) in col.iter_mut().enumerate() {
            *a = row.u[j] * nrm.x + row.v[j] * nrm.y + row.w[j] * nrm.z;
        }
    }
    at
}

/// The strip of panel `i` if `i` is the trailing-edge panel of a strip that
/// sheds no wake: its equation is the strip's zero net circulation.
fn kutta_free(lattice: &Lattice, i: usize) -> Option<&crate::geometry::mesh::Strip> {
    let strip = &lattice.strips[lattice.panels[i].strip];
    (!strip.sheds_wake && i + 1 == strip.first_panel + strip.panel_count).then_some(strip)
}

/// The component id of every panel.
fn component_indices(horseshoes: &Horseshoes, n: usize) -> Vec<usize> {
    let mut own = vec![0; n];
    for (r, &id) in horseshoes.components.iter().zip(&horseshoes.component_ids) {
        own[r.clone()].iter_mut().for_each(|o| *o = id);
    }
    own
}

/// LU factors with partial pivoting, computed in place in the matrix itself
/// (no copies of L and U: at N = 1000 those would be 16 MB of fresh pages).
/// Single-threaded: the service runs one solve per core.
#[derive(Debug, Clone)]
pub struct Lu {
    factors: Mat<f64>,
    perm: Vec<usize>,
    perm_inverse: Vec<usize>,
}

impl Lu {
    /// Factors `matrix` in place; a zero or vanishing pivot is [`VlmError::Singular`].
    pub fn factor(mut matrix: Mat<f64>) -> Result<Lu, VlmError> {
        let n = matrix.nrows();
        let mut perm = vec![0usize; n];
        let mut perm_inverse = vec![0usize; n];
        let scratch = factor::lu_in_place_scratch::<usize, f64>(n, n, Par::Seq, Default::default());
        let mut buffer = MemBuffer::new(scratch);
        factor::lu_in_place(
            matrix.as_mut(),
            &mut perm,
            &mut perm_inverse,
            Par::Seq,
            MemStack::new(&mut buffer),
            Default::default(),
        );
        check_pivots((0..n).map(|i| matrix[(i, i)]))?;
        Ok(Lu {
            factors: matrix,
            perm,
            perm_inverse,
        })
    }

    /// Solves `Mᵀ·X = B` in place, where `M` is the factored matrix.
    pub fn solve_transposed(&self, rhs: &mut Mat<f64>) {
        let n = self.factors.nrows();
        let scratch =
            solve::solve_transpose_in_place_scratch::<usize, f64>(n, rhs.ncols(), Par::Seq);
        let mut buffer = MemBuffer::new(scratch);
        // The permutation came out of the factorization, so it is valid.
        let perm = PermRef::new_checked(&self.perm, &self.perm_inverse, n);
        let lu = self.factors.as_ref();
        solve::solve_transpose_in_place(
            lu,
            lu,
            perm,
            rhs.as_mut(),
            Par::Seq,
            MemStack::new(&mut buffer),
        );
    }
}

/// Rejects a factorization with a zero or vanishing pivot.
fn check_pivots(diagonal: impl Iterator<Item = f64>) -> Result<(), VlmError> {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for d in diagonal {
        if !d.is_finite() {
            return Err(VlmError::Singular);
        }
        lo = lo.min(d.abs());
        hi = hi.max(d.abs());
    }
    if hi == 0.0 || lo <= 1e-13 * hi {
        return Err(VlmError::Singular);
    }
    Ok(())
}

/// The relative air velocity at point `r` for base unit `k` about `center`:
/// k < 3 a unit freestream along axis k, k ≥ 3 a unit body rotation about
/// axis k − 3, which the air meets as `−Ω × (r − center)`.
pub(crate) fn unit_velocity(k: usize, r: Vec3, center: Vec3) -> Vec3 {
    let e = [Vec3::x(), Vec3::y(), Vec3::z()];
    if k < 3 {
        e[k]
    } else {
        -e[k - 3].cross(&(r - center))
    }
}

fn unit_right_hand_sides(lattice: &Lattice, center: Vec3) -> Mat<f64> {
    let n = lattice.panel_count();
    let nc = lattice.controls.len();
    let units = BASE_UNITS * (1 + nc);
    Mat::from_fn(n, units, |i, col| {
        let panel = &lattice.panels[i];
        let block = col / BASE_UNITS;
        let k = col % BASE_UNITS;
        let normal = if block == 0 {
            panel.normal
        } else {
            lattice.control_normal(i, block - 1)
        };
        // AVL's NOALBE: such a surface's tangency ignores the freestream.
        if (k < 3 && !lattice.strips[panel.strip].sees_freestream)
            || kutta_free(lattice, i).is_some()
        {
            return 0.0;
        }
        -unit_velocity(k, panel.control_point, center).dot(&normal)
    })
}

/// Induced velocity at every bound midpoint for every unit solution.
fn induced_at_midpoints(
    lattice: &Lattice,
    midpoints: &[Vec3],
    gamma: &[f64],
    units: usize,
    inv_beta: f64,
) -> Vec<Vec3> {
    let n = midpoints.len();
    let horseshoes = Horseshoes::new(lattice, inv_beta, CORE_PER_STRIP_WIDTH);
    let own = component_indices(&horseshoes, n);
    let mut induced = vec![Vec3::zeros(); units * n];
    let mut row = Row::new(n);
    for (i, &m) in midpoints.iter().enumerate() {
        horseshoes.row(m, own[i], &mut row);
        for k in 0..units {
            let g = &gamma[k * n..(k + 1) * n];
            let [u, v, w] = dot3(&row.u, &row.v, &row.w, g);
            induced[k * n + i] = Vec3::new(u, v, w);
        }
    }
    induced
}

/// Normal wash at each strip's centre in the Trefftz plane per unit
/// circulation of each strip (a +Γ vortex at its edge `b`, −Γ at edge `a`).
fn trefftz_matrix(lattice: &Lattice) -> Vec<f64> {
    let strips = &lattice.strips;
    let ns = strips.len();
    let mut t = vec![0.0; ns * ns];
    for (s, ss) in strips.iter().enumerate() {
        let centre = ss.trefftz_control;
        let comp_s = lattice.surfaces[ss.surface].component;
        for (u, su) in strips.iter().enumerate() {
            // AVL's TPFORC: a NOLOAD strip's wake still induces (the
            // LFLOAD test on inducers is commented out there, "Bug 6/13/14
            // HHY"), but its own drag is not counted.
            if !ss.counts_loads {
                continue;
            }
            // AVL's iYsym images induce on the real half without a core.
            let image = lattice.surfaces[ss.surface].symmetry_image
                != lattice.surfaces[su.surface].symmetry_image;
            let core = if image || lattice.surfaces[su.surface].component == comp_s {
                0.0
            } else {
                CORE_PER_STRIP_WIDTH * su.width_m
            };
            let vb = trefftz_vortex(centre, su.trefftz_b, core);
            let va = trefftz_vortex(centre, su.trefftz_a, core);
            let v = [vb[0] - va[0], vb[1] - va[1]];
            t[s * ns + u] = v[0] * ss.normal.y + v[1] * ss.normal.z;
        }
    }
    t
}
