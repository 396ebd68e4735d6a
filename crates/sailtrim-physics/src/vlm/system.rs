//! The factored vortex-lattice system of one lattice at one Mach number:
//! influence matrix, LU factors, unit circulation solutions, and the induced
//! velocities those solutions cause at the bound-vortex midpoints; and the
//! [`Budget`] (deadline, cancellation, threads) that building one may be given.
//!
//! The circulation is linear in the freestream and body rates, and (with
//! AVL's linearised control normals) in each control deflection times those:
//! `Γ = Σₖ cₖ·Gₖ + Σ_c δ_c Σₖ cₖ·G_{c,k}` with `c = (u, v, w, p, q, r)`.
//! So the `6·(1 + controls)` unit solutions are computed once and every
//! condition afterwards costs O(N).
//!
//! Where the time goes (N panels, U unit solutions): the kernels are
//! 2·N² horseshoe evaluations (the influence matrix at the control points,
//! the velocities at the bound midpoints), the LU ⅔·N³ flop, the unit solves
//! 2·U·N² and the midpoint velocities of the unit solutions 6·U·N², the last
//! a matrix product. The LU is blocked (faer's kernels on each panel of
//! columns and on the trailing update) so that the budget is checked between
//! blocks; the kernels check it every few rows.

use std::cell::RefCell;

use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::solve_unit_lower_triangular_in_place;
use faer::perm::PermRef;
use faer::reborrow::{Reborrow, ReborrowMut};
use faer::{Accum, Mat, MatRef, Par};

use super::VlmError;
use super::body::BodyLines;
use super::dense::DenseMatrix;
use super::kernel::trefftz_vortex;
use super::mirror::Mirror;
use super::parallel;
use super::rows::Horseshoes;
pub use crate::budget::Budget;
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
    /// The loads' panel sums as bilinear forms, formed at the first
    /// evaluation without derivatives (`bilinear.rs`).
    pub(crate) bilinear: std::sync::OnceLock<super::bilinear::Bilinear>,
    /// The lattice's AVL bodies with their unit strengths (`body.rs`).
    pub(crate) bodies: BodyLines,
}

/// Timings of the phases of [`VlmSystem::new`], for benches and logs.
#[derive(Debug, Clone, Copy, Default)]
pub struct PhaseTimes {
    /// The influence matrix (N² horseshoe evaluations).
    pub assembly_s: f64,
    pub factorization_s: f64,
    pub unit_solves_s: f64,
    /// The midpoint velocities of the unit solutions (N² horseshoe
    /// evaluations and a matrix product) and the Trefftz plane.
    pub induced_s: f64,
}

impl PhaseTimes {
    /// The Biot–Savart work: the influence matrix, the velocities at the
    /// bound midpoints and the Trefftz plane.
    pub fn kernels_s(&self) -> f64 {
        self.assembly_s + self.induced_s
    }
}

/// Panels per thread below which a build stays on fewer threads than its
/// budget lends: at 608 panels a second thread cost more CPU (its stack,
/// its allocator's fresh pages, the LU's serial panels) than it saved in
/// time; from about a thousand panels it shortens the build (`vlm_phases`).
const MIN_PANELS_PER_THREAD: usize = 512;

/// Rows of the kernels between two looks at the budget: at 4 000 panels,
/// 64 rows are about 3 ms.
pub(super) const ROWS_PER_CHECK: usize = 64;

impl VlmSystem {
    /// Assembles and factors the system for `lattice` at Mach `mach` (0 ≤ M < 0.9).
    pub fn new(lattice: Lattice, mach: f64) -> Result<VlmSystem, VlmError> {
        Self::new_with(lattice, mach, &Budget::unlimited())
    }

    /// As [`VlmSystem::new`], giving up with [`VlmError::Stopped(Stopped::DeadlineExceeded)`]
    /// (or [`VlmError::Stopped(Stopped::Cancelled)`]) when `budget` runs out.
    pub fn new_with(lattice: Lattice, mach: f64, budget: &Budget) -> Result<VlmSystem, VlmError> {
        Self::build(lattice, mach, budget).map(|(s, _)| s)
    }

    /// As [`VlmSystem::new`], also reporting how long each phase took.
    pub fn with_times(lattice: Lattice, mach: f64) -> Result<(VlmSystem, PhaseTimes), VlmError> {
        Self::build(lattice, mach, &Budget::unlimited())
    }

    /// As [`VlmSystem::new_with`], also reporting how long each phase took.
    pub fn build(
        lattice: Lattice,
        mach: f64,
        budget: &Budget,
    ) -> Result<(VlmSystem, PhaseTimes), VlmError> {
        Self::build_as(lattice, mach, budget, true)
    }

    /// As [`VlmSystem::build`], solving a mirror-symmetric lattice whole
    /// rather than as its two halves (`mirror.rs`): the same answer to
    /// rounding, for the tests and benches that compare the two.
    pub fn build_whole(
        lattice: Lattice,
        mach: f64,
        budget: &Budget,
    ) -> Result<(VlmSystem, PhaseTimes), VlmError> {
        Self::build_as(lattice, mach, budget, false)
    }

    fn build_as(
        lattice: Lattice,
        mach: f64,
        budget: &Budget,
        use_mirror: bool,
    ) -> Result<(VlmSystem, PhaseTimes), VlmError> {
        if !(0.0..0.9).contains(&mach) {
            return Err(VlmError::MachOutOfRange { mach });
        }
        budget.check()?;
        let threads = budget
            .threads()
            .min((lattice.panel_count() / MIN_PANELS_PER_THREAD).max(1));
        let budget = &budget.clone().with_threads(threads);
        let inv_beta = 1.0 / (1.0 - mach * mach).sqrt();
        let mut times = PhaseTimes::default();
        let clock = Instant::now();
        let mirror = use_mirror.then(|| Mirror::of(&lattice)).flatten();
        // A mirrored solve reads its rows in its own order of the panels.
        let horseshoes = match &mirror {
            Some(m) => Horseshoes::in_order(&lattice, inv_beta, CORE_PER_STRIP_WIDTH, m.order()),
            None => Horseshoes::new(&lattice, inv_beta, CORE_PER_STRIP_WIDTH),
        };
        let own = components(&lattice);
        let rotation_center = lattice.reference.point_m;
        let bodies = BodyLines::new(&lattice.bodies, rotation_center, inv_beta);
        let midpoints: Vec<Vec3> = lattice.panels.iter().map(|p| p.force_point()).collect();
        times.assembly_s = clock.elapsed().as_secs_f64();
        let setup = Setup {
            lattice: &lattice,
            horseshoes: &horseshoes,
            own: &own,
            bodies: &bodies,
            rotation_center,
            midpoints: &midpoints,
            budget,
        };
        let (rhs, induced) = match mirror {
            Some(mirror) => mirror.solution(&setup, &mut times)?,
            None => setup.solution(&mut times)?,
        };
        let n = lattice.panel_count();
        let units = rhs.ncols();
        let mut gamma = vec![0.0; units * n];
        for (k, g) in gamma.chunks_exact_mut(n.max(1)).enumerate().take(units) {
            g.copy_from_slice(rhs.col_as_slice(k));
        }
        if gamma.iter().any(|g| !g.is_finite()) {
            return Err(VlmError::Singular);
        }
        let clock = Instant::now();
        let bound_vectors: Vec<Vec3> = lattice
            .panels
            .iter()
            .map(|p| p.bound_b - p.bound_a)
            .collect();
        let trefftz = trefftz_matrix(&lattice);
        times.induced_s += clock.elapsed().as_secs_f64();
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
                bilinear: std::sync::OnceLock::new(),
                bodies,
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

/// The component of every panel.
fn components(lattice: &Lattice) -> Vec<usize> {
    (0..lattice.panel_count())
        .map(|i| super::rows::component_of(lattice, i))
        .collect()
}

/// What both ways of solving a lattice ([`Setup::solution`] and the
/// mirrored [`Mirror::solution`]) start from.
pub(super) struct Setup<'a> {
    pub(super) lattice: &'a Lattice,
    pub(super) horseshoes: &'a Horseshoes,
    /// The component of each panel (no core within it).
    pub(super) own: &'a [usize],
    pub(super) bodies: &'a BodyLines,
    pub(super) rotation_center: Vec3,
    /// The bound-vortex force points, where the induced velocity is wanted.
    pub(super) midpoints: &'a [Vec3],
    pub(super) budget: &'a Budget,
}

impl Setup<'_> {
    /// The unit circulations (N × units) and their induced velocities at
    /// the bound midpoints, from the whole influence matrix.
    fn solution(&self, times: &mut PhaseTimes) -> Result<(Mat<f64>, Vec<Vec3>), VlmError> {
        let clock = Instant::now();
        let aic = influence_matrix(self.lattice, self.horseshoes, self.own, self.budget)?;
        times.assembly_s += clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        // `aic` holds Aᵀ; its LU solves A·Γ = b by a transposed solve.
        let lu = Lu::factor_with(aic, self.budget)?;
        times.factorization_s = clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        let mut rhs = self.unit_right_hand_sides()?;
        lu.solve_transposed_on(rhs.as_mut());
        spare_matrix::give_back(lu.factors);
        times.unit_solves_s = clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        let induced = induced_at_midpoints(
            self.horseshoes,
            self.own,
            self.midpoints,
            rhs.as_ref(),
            self.budget,
        )?;
        times.induced_s = clock.elapsed().as_secs_f64();
        Ok((rhs, induced))
    }

    pub(super) fn unit_right_hand_sides(&self) -> Result<Mat<f64>, VlmError> {
        unit_right_hand_sides(self.lattice, self.rotation_center, self.bodies, self.budget)
    }
}

/// Vortex core radius between different surfaces, as a multiple of the
/// inducing strip's width: AVL's default (VRCOREW = 2, VRCOREC = 0). Within a
/// surface (and its mirror image) no core is used.
pub(crate) const CORE_PER_STRIP_WIDTH: f64 = 2.0;

/// The transposed influence matrix `Aᵀ`, at Mach 0, where `A[i][j]` is the
/// normal velocity at control point `i` induced by unit horseshoe `j`.
/// Public so that benches can time the assembly alone.
pub fn assemble_influence_matrix(lattice: &Lattice) -> Result<DenseMatrix, VlmError> {
    let horseshoes = Horseshoes::new(lattice, 1.0, CORE_PER_STRIP_WIDTH);
    let own = components(lattice);
    influence_matrix(lattice, &horseshoes, &own, &Budget::unlimited())
}

fn influence_matrix(
    lattice: &Lattice,
    horseshoes: &Horseshoes,
    own: &[usize],
    budget: &Budget,
) -> Result<DenseMatrix, VlmError> {
    let panels = &lattice.panels;
    let n = panels.len();
    // Row i of A (the normal wash at control point i) is column i of Aᵀ,
    // contiguous in faer's column-major storage: the system keeps Aᵀ.
    // Every entry is written below, so a spare matrix needs no clearing.
    let mut at = spare_matrix::take(n)?;
    let parts = parallel::record_parts(at.as_slice_mut(), n, budget.threads());
    parallel::run(parts, |(first, columns)| {
        for (k, column) in columns.chunks_exact_mut(n).enumerate() {
            let i = first + k;
            if k % ROWS_PER_CHECK == 0 {
                budget.check()?;
            }
            if let Some(strip) = kutta_free(lattice, i) {
                // AVL's NOWAKE (asetup.f SETUP): this row is Σ_strip Γ = 0.
                for (j, a) in column.iter_mut().enumerate() {
                    let k = j.wrapping_sub(strip.first_panel);
                    *a = if k < strip.panel_count { 1.0 } else { 0.0 };
                }
                continue;
            }
            let p = &panels[i];
            horseshoes.normal_wash(p.control_point, p.normal, own[i], column);
        }
        Ok::<(), crate::budget::Stopped>(())
    })?;
    Ok(at)
}

/// The storage of the last influence matrix this thread factored, kept for
/// the next: a sweep builds one system after another, and a fresh N² matrix
/// costs its first touch (a page fault and the kernel's clearing per 4 KiB:
/// at 608 panels about 700 faults, a fifth of the assembly's time).
pub(super) mod spare_matrix {
    use super::{DenseMatrix, RefCell, VlmError};

    /// Larger matrices (over about 2 000 panels) are given back to the
    /// allocator: a worker thread keeps at most [`KEPT`] of this much.
    const MAX_BYTES: usize = 32 << 20;

    /// A mirrored lattice factors two matrices at once.
    const KEPT: usize = 2;

    thread_local! {
        static SPARE: RefCell<Vec<DenseMatrix>> = const { RefCell::new(Vec::new()) };
    }

    /// An `n × n` matrix, on the smallest spare's storage that holds it
    /// when there is one; its entries are unspecified (zero, or what the
    /// last system left).
    pub(in crate::vlm) fn take(n: usize) -> Result<DenseMatrix, VlmError> {
        let fitting = SPARE.with(|s| {
            let mut spare = s.borrow_mut();
            let best = (0..spare.len())
                .filter(|&k| spare[k].holds(n))
                .min_by_key(|&k| spare[k].mapped_bytes())?;
            Some(spare.swap_remove(best))
        });
        match fitting {
            Some(m) => m.reshaped(n),
            None => DenseMatrix::zeros(n),
        }
    }

    /// Keeps `m`'s storage for a later [`take`] on this thread (the
    /// [`KEPT`] largest).
    pub(in crate::vlm) fn give_back(m: DenseMatrix) {
        if m.mapped_bytes() <= MAX_BYTES {
            SPARE.with(|s| {
                let mut spare = s.borrow_mut();
                spare.push(m);
                if spare.len() > KEPT
                    && let Some(smallest) =
                        (0..spare.len()).min_by_key(|&k| spare[k].mapped_bytes())
                {
                    spare.swap_remove(smallest);
                }
            });
        }
    }
}

/// The strip of panel `i` if `i` is the trailing-edge panel of a strip that
/// sheds no wake: its equation is the strip's zero net circulation.
fn kutta_free(lattice: &Lattice, i: usize) -> Option<&crate::geometry::mesh::Strip> {
    let strip = &lattice.strips[lattice.panels[i].strip];
    (!strip.sheds_wake && i + 1 == strip.first_panel + strip.panel_count).then_some(strip)
}

/// LU factors with partial pivoting, computed in place in the matrix itself
/// (no copies of L and U: at N = 1000 those would be 16 MB of fresh pages).
/// On the threads a [`Budget`] lends (the service's pool: one per solve).
#[derive(Debug)]
pub struct Lu {
    pub(super) factors: DenseMatrix,
    perm: Vec<usize>,
    perm_inverse: Vec<usize>,
}

/// Columns per panel of the blocked LU: wide enough that the trailing
/// updates run at faer's matrix-product rate, narrow enough that a block of
/// a 4 000-panel matrix (4000² × 128 × 2 flop) takes about 0.1 s.
const LU_PANEL: usize = 128;
/// Columns of the trailing update between two looks at the budget.
const LU_UPDATE_COLUMNS: usize = 512;

impl Lu {
    /// Factors `matrix` in place; a zero or vanishing pivot is [`VlmError::Singular`].
    pub fn factor(matrix: DenseMatrix) -> Result<Lu, VlmError> {
        Self::factor_with(matrix, &Budget::unlimited())
    }

    /// As [`Lu::factor`], checking `budget` between blocks. Right-looking
    /// and blocked: each panel of [`LU_PANEL`] columns is factored by faer
    /// (pivoting over all rows below), its row swaps are applied to the
    /// columns on both sides, then `U₁₂ = L₁₁⁻¹A₁₂` and `A₂₂ −= L₂₁U₁₂`,
    /// the columns right of the panel shared out to the budget's threads.
    pub fn factor_with(mut matrix: DenseMatrix, budget: &Budget) -> Result<Lu, VlmError> {
        let n = matrix.nrows();
        // perm[i]: the row of the original matrix now at row i (faer's convention).
        let mut perm: Vec<usize> = (0..n).collect();
        let mut panel_perm = vec![0usize; n];
        let mut panel_perm_inverse = vec![0usize; n];
        let mut moved = vec![0.0f64; n];
        let mut moved_rows = vec![0usize; n];
        let scratch = factor::lu_in_place_scratch::<usize, f64>(
            n,
            LU_PANEL.min(n),
            Par::Seq,
            Default::default(),
        );
        let mut buffer = MemBuffer::new(scratch);
        let mut k = 0;
        while k < n {
            budget.check()?;
            let width = LU_PANEL.min(n - k);
            let rows = n - k;
            let (pp, ppi) = (&mut panel_perm[..rows], &mut panel_perm_inverse[..rows]);
            factor::lu_in_place(
                matrix.as_mut().submatrix_mut(k, k, rows, width),
                pp,
                ppi,
                Par::Seq,
                MemStack::new(&mut buffer),
                Default::default(),
            );
            let pp = &panel_perm[..rows];
            let swapped = pp.iter().enumerate().any(|(r, &p)| r != p);
            if swapped {
                for (m, &p) in moved_rows.iter_mut().zip(pp) {
                    *m = perm[k + p];
                }
                perm[k..].copy_from_slice(&moved_rows[..rows]);
            }
            let (left, rest) = matrix.as_mut().split_at_col_mut(k);
            let (panel, right) = rest.split_at_col_mut(width);
            if swapped {
                // The panel's row swaps on the columns left of it; those
                // right of it are swapped by the part that updates them.
                swap_rows(left, k, pp, &mut moved);
            }
            let (l11, l21) = panel.rb().subrows(k, rows).split_at_row(width);
            // Each group of the columns right of the panel is swapped,
            // solved (U₁₂ = L₁₁⁻¹A₁₂) and updated (A₂₂ −= L₂₁U₁₂) by one
            // thread: the groups need nothing from each other.
            let groups = parallel::column_parts(right, budget.threads());
            parallel::run(groups, |(_, mut group)| {
                if swapped {
                    swap_rows(group.rb_mut(), k, pp, &mut vec![0.0; rows]);
                }
                let (mut a12, mut a22) = group.subrows_mut(k, rows).split_at_row_mut(width);
                solve_unit_lower_triangular_in_place(l11, a12.rb_mut(), Par::Seq);
                let mut c = 0;
                while c < a22.ncols() {
                    budget.check()?;
                    let w = LU_UPDATE_COLUMNS.min(a22.ncols() - c);
                    matmul(
                        a22.rb_mut().subcols_mut(c, w),
                        Accum::Add,
                        l21,
                        a12.rb().subcols(c, w),
                        -1.0,
                        Par::Seq,
                    );
                    c += w;
                }
                Ok::<(), crate::budget::Stopped>(())
            })?;
            k += width;
        }
        check_pivots((0..n).map(|i| matrix.as_ref()[(i, i)]))?;
        let mut perm_inverse = vec![0usize; n];
        for (i, &p) in perm.iter().enumerate() {
            perm_inverse[p] = i;
        }
        Ok(Lu {
            factors: matrix,
            perm,
            perm_inverse,
        })
    }

    /// Factors `matrix` in place with faer's own (recursive) LU, without
    /// budget checks: the reference that [`Lu::factor_with`] is compared
    /// with, in its tests and in the benches.
    pub fn factor_unblocked(mut matrix: DenseMatrix) -> Result<Lu, VlmError> {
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
        check_pivots((0..n).map(|i| matrix.as_ref()[(i, i)]))?;
        Ok(Lu {
            factors: matrix,
            perm,
            perm_inverse,
        })
    }

    /// Solves `Mᵀ·X = B` in place, where `M` is the factored matrix.
    pub fn solve_transposed(&self, rhs: &mut Mat<f64>) {
        self.solve_transposed_on(rhs.as_mut());
    }

    /// As [`Lu::solve_transposed`], on a view. (Sharing the right-hand sides
    /// out to threads was measured slower: each part loses the blocked
    /// solve's reuse of the factors.)
    pub fn solve_transposed_on(&self, rhs: faer::MatMut<'_, f64>) {
        let n = self.factors.nrows();
        let scratch =
            solve::solve_transpose_in_place_scratch::<usize, f64>(n, rhs.ncols(), Par::Seq);
        let mut buffer = MemBuffer::new(scratch);
        // The permutation came out of the factorization, so it is valid.
        let perm = PermRef::new_checked(&self.perm, &self.perm_inverse, n);
        let lu = self.factors.as_ref();
        solve::solve_transpose_in_place(lu, lu, perm, rhs, Par::Seq, MemStack::new(&mut buffer));
    }

    /// Solves `M·X = B` in place, where `M` is the factored matrix.
    pub fn solve(&self, rhs: &mut Mat<f64>) {
        let n = self.factors.nrows();
        let scratch = solve::solve_in_place_scratch::<usize, f64>(n, rhs.ncols(), Par::Seq);
        let mut buffer = MemBuffer::new(scratch);
        let perm = PermRef::new_checked(&self.perm, &self.perm_inverse, n);
        let lu = self.factors.as_ref();
        solve::solve_in_place(
            lu,
            lu,
            perm,
            rhs.as_mut(),
            Par::Seq,
            MemStack::new(&mut buffer),
        );
    }
}

/// Applies a panel's row permutation `pp` (row `k + r` takes row `k + pp[r]`)
/// to every column of `m`; `moved` is scratch of at least `pp.len()`.
fn swap_rows(mut m: faer::MatMut<'_, f64>, k: usize, pp: &[usize], moved: &mut [f64]) {
    for j in 0..m.ncols() {
        let Some(col) = m.rb_mut().col_mut(j).try_as_col_major_mut() else {
            unreachable!("the columns of a dense matrix are contiguous")
        };
        let col = &mut col.as_slice_mut()[k..];
        for (m, &p) in moved.iter_mut().zip(pp) {
            *m = col[p];
        }
        col.copy_from_slice(&moved[..pp.len()]);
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

/// The unit solutions' right-hand sides: minus the normal onset velocity at
/// each control point, the bodies' velocity included (AVL's `GUCALC` adds it
/// on NOALBE surfaces too).
fn unit_right_hand_sides(
    lattice: &Lattice,
    center: Vec3,
    bodies: &BodyLines,
    budget: &Budget,
) -> Result<Mat<f64>, VlmError> {
    let n = lattice.panel_count();
    let nc = lattice.controls.len();
    let units = BASE_UNITS * (1 + nc);
    let mut body_velocity: Vec<[Vec3; BASE_UNITS]> = Vec::new();
    if !bodies.is_empty() {
        for (i, p) in lattice.panels.iter().enumerate() {
            if i % ROWS_PER_CHECK == 0 {
                budget.check()?;
            }
            body_velocity.push(bodies.velocity_per_unit(p.control_point));
        }
    }
    Ok(Mat::from_fn(n, units, |i, col| {
        let panel = &lattice.panels[i];
        let block = col / BASE_UNITS;
        let k = col % BASE_UNITS;
        let normal = if block == 0 {
            panel.normal
        } else {
            lattice.control_normal(i, block - 1)
        };
        if kutta_free(lattice, i).is_some() {
            return 0.0;
        }
        let body = body_velocity.get(i).map_or(0.0, |w| -w[k].dot(&normal));
        // AVL's NOALBE: such a surface's tangency ignores the freestream and
        // the rotation (asetup.f GUCALC sets neither for it).
        if !lattice.strips[panel.strip].sees_freestream {
            return body;
        }
        body - unit_velocity(k, panel.control_point, center).dot(&normal)
    }))
}

/// Midpoints whose velocity rows go into one matrix product.
const MIDPOINTS_PER_PRODUCT: usize = 32;

/// Induced velocity at every bound midpoint for every unit solution
/// (`gamma`: N × units): for a block of midpoints, the rows of velocities
/// per unit circulation of each horseshoe, times the unit circulations.
fn induced_at_midpoints(
    horseshoes: &Horseshoes,
    own: &[usize],
    midpoints: &[Vec3],
    gamma: MatRef<'_, f64>,
    budget: &Budget,
) -> Result<Vec<Vec3>, VlmError> {
    let n = midpoints.len();
    let units = gamma.ncols();
    let groups = parallel::ranges(n, budget.threads());
    let parts = parallel::run(groups, |range| {
        induced_on(horseshoes, own, midpoints, range, gamma, budget)
    })?;
    let mut induced = vec![Vec3::zeros(); units * n];
    for (range, part) in parts {
        for k in 0..units {
            induced[k * n + range.start..k * n + range.end]
                .copy_from_slice(&part[k * range.len()..(k + 1) * range.len()]);
        }
    }
    Ok(induced)
}

/// [`induced_at_midpoints`] of the midpoints in `range`, laid out as its
/// answer for those midpoints alone (`units × range.len()`).
fn induced_on(
    horseshoes: &Horseshoes,
    own: &[usize],
    midpoints: &[Vec3],
    range: std::ops::Range<usize>,
    gamma: MatRef<'_, f64>,
    budget: &Budget,
) -> Result<(std::ops::Range<usize>, Vec<Vec3>), VlmError> {
    let units = gamma.ncols();
    let len = range.len();
    let mut induced = vec![Vec3::zeros(); units * len];
    let mut product = MidpointProduct::new(midpoints.len(), len, units);
    midpoint_blocks(len, budget, |start, count| {
        for b in 0..count {
            let i = range.start + start + b;
            horseshoes.velocities(midpoints[i], own[i], product.columns(b));
        }
        product.multiply(count, gamma);
        for k in 0..units {
            for b in 0..count {
                induced[k * len + start + b] = product.velocity(b, k);
            }
        }
    })?;
    Ok((range, induced))
}

/// Runs `block(start, count)` over `0..len` in blocks of
/// [`MIDPOINTS_PER_PRODUCT`] midpoints, looking at the budget every
/// [`ROWS_PER_CHECK`] or so.
pub(super) fn midpoint_blocks(
    len: usize,
    budget: &Budget,
    mut block: impl FnMut(usize, usize),
) -> Result<(), VlmError> {
    let size = MIDPOINTS_PER_PRODUCT.min(len.max(1));
    let mut start = 0;
    while start < len {
        if start % ROWS_PER_CHECK < size {
            budget.check()?;
        }
        let count = size.min(len - start);
        block(start, count);
        start += count;
    }
    Ok(())
}

/// The velocity rows of a block of midpoints (column 3b + c: component c at
/// midpoint b, one row per unknown) and their product with the unit
/// circulations, so that a block's velocities are one matrix product.
pub(super) struct MidpointProduct {
    rows: Mat<f64>,
    product: Mat<f64>,
}

impl MidpointProduct {
    /// For `unknowns` circulations, blocks of up to `len` midpoints and `units` solutions.
    pub(super) fn new(unknowns: usize, len: usize, units: usize) -> MidpointProduct {
        let block = MIDPOINTS_PER_PRODUCT.min(len.max(1));
        MidpointProduct {
            rows: Mat::zeros(unknowns, 3 * block),
            product: Mat::zeros(3 * block, units),
        }
    }

    /// The (u, v, w) rows of midpoint `b` of the block, to be written.
    pub(super) fn columns(&mut self, b: usize) -> [&mut [f64]; 3] {
        let (uv, w) = self.rows.as_mut().split_at_col_mut(3 * b + 2);
        let (u, v) = uv.split_at_col_mut(3 * b + 1);
        let (Some(u), Some(v), Some(w)) = (
            u.col_mut(3 * b).try_as_col_major_mut(),
            v.col_mut(0).try_as_col_major_mut(),
            w.col_mut(0).try_as_col_major_mut(),
        ) else {
            unreachable!("the columns of an owned matrix are contiguous")
        };
        [u.as_slice_mut(), v.as_slice_mut(), w.as_slice_mut()]
    }

    /// The velocities of the block's first `count` midpoints for the unit
    /// circulations `x` (unknowns × units).
    pub(super) fn multiply(&mut self, count: usize, x: MatRef<'_, f64>) {
        matmul(
            self.product.as_mut().subrows_mut(0, 3 * count),
            Accum::Replace,
            self.rows.as_ref().subcols(0, 3 * count).transpose(),
            x,
            1.0,
            Par::Seq,
        );
    }

    /// The velocity at midpoint `b` of the last product for solution `k`.
    pub(super) fn velocity(&self, b: usize, k: usize) -> Vec3 {
        let p = &self.product;
        Vec3::new(p[(3 * b, k)], p[(3 * b + 1, k)], p[(3 * b + 2, k)])
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::budget::Stopped;
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;

    /// A well-conditioned, non-symmetric matrix that needs pivoting: the
    /// large entries sit where `i + 3j ≡ 0 (mod n)`, a permutation only
    /// when 3 does not divide `n`.
    fn matrix(n: usize) -> Mat<f64> {
        assert!(
            !n.is_multiple_of(3),
            "the large entries must form a permutation"
        );
        Mat::from_fn(n, n, |i, j| {
            let x = ((i * 7919 + j * 104_729) % 1000) as f64 / 1000.0 - 0.5;
            if (i + 3 * j) % n == 0 { x + 4.0 } else { x }
        })
    }

    #[test]
    fn the_blocked_lu_solves_as_faer_s_own_lu_does() {
        // One panel, a partial last panel, several panels.
        for n in [5, LU_PANEL, LU_PANEL + 38, 3 * LU_PANEL + 1] {
            let a = matrix(n);
            let b = Mat::from_fn(n, 3, |i, k| ((i + 1) * (k + 2)) as f64 % 7.0 - 3.0);
            let dense = || DenseMatrix::copy_of(a.as_ref()).expect("memory");
            let blocked = Lu::factor(dense()).expect("regular");
            let reference = Lu::factor_unblocked(dense()).expect("regular");
            for transposed in [false, true] {
                let (mut x, mut y) = (b.clone(), b.clone());
                if transposed {
                    blocked.solve_transposed(&mut x);
                    reference.solve_transposed(&mut y);
                } else {
                    blocked.solve(&mut x);
                    reference.solve(&mut y);
                }
                let at = if transposed {
                    a.transpose().to_owned()
                } else {
                    a.clone()
                };
                let residual = &at * &x - &b;
                let scale = b.norm_max();
                assert!(
                    residual.norm_max() < 1e-12 * scale,
                    "n = {n}: residual {}",
                    residual.norm_max()
                );
                assert!(
                    (&x - &y).norm_max() < 1e-12 * y.norm_max(),
                    "n = {n}: blocked and faer's LU differ by {}",
                    (&x - &y).norm_max()
                );
            }
        }
    }

    /// Largest |a − b| over largest |a|.
    fn relative_difference(a: impl Iterator<Item = (f64, f64)>) -> f64 {
        let (mut d, mut m) = (0.0f64, 0.0f64);
        for (x, y) in a {
            d = d.max((x - y).abs());
            m = m.max(x.abs());
        }
        d / m
    }

    #[test]
    fn a_build_on_several_threads_gives_the_sequential_answer() {
        use crate::geometry::GeometryLimits;
        use crate::reference::rectangular_plate;
        // Over 1 024 panels, so that the build does share its work: a plate
        // solved as mirror halves (an odd count: the plane cuts the middle
        // strip), and one whose tip twist breaks the mirror (solved whole).
        let mirrored = rectangular_plate(65, 16);
        let mut whole = rectangular_plate(64, 16);
        whole.surfaces[0].sections[1].twist_rad = 0.01;
        for (name, g) in [("mirrored", mirrored), ("whole", whole)] {
            let lattice = Lattice::new(&g, &GeometryLimits::default()).expect("lattice");
            assert!(lattice.panel_count() >= 2 * MIN_PANELS_PER_THREAD);
            let build = |threads| {
                let budget = Budget::unlimited().with_threads(threads);
                VlmSystem::build(lattice.clone(), 0.3, &budget)
                    .expect("regular")
                    .0
            };
            let one = build(1);
            for threads in [2, 3] {
                let many = build(threads);
                let dg =
                    relative_difference(one.gamma.iter().copied().zip(many.gamma.iter().copied()));
                let dw = relative_difference(
                    one.induced
                        .iter()
                        .zip(&many.induced)
                        .flat_map(|(a, b)| (0..3).map(move |c| (a[c], b[c]))),
                );
                assert!(
                    dg <= 1e-13 && dw <= 1e-13,
                    "{name}, {threads} threads: Γ {dg:e}, w {dw:e}"
                );
            }
        }
    }

    #[test]
    fn a_singular_matrix_is_an_error_for_the_blocked_lu() {
        let mut a = matrix(LU_PANEL + 11);
        for i in 0..a.nrows() {
            a[(i, 7)] = 2.0 * a[(i, 3)];
        }
        let a = DenseMatrix::copy_of(a.as_ref()).expect("memory");
        assert_eq!(Lu::factor(a).err(), Some(VlmError::Singular));
    }

    #[test]
    fn a_spent_budget_stops_the_factorization() {
        let past = Budget::until(Instant::now());
        assert_eq!(
            Lu::factor_with(
                DenseMatrix::copy_of(matrix(10).as_ref()).expect("memory"),
                &past
            )
            .err(),
            Some(VlmError::Stopped(Stopped::DeadlineExceeded))
        );
        let flag = Arc::new(AtomicBool::new(true));
        let cancelled = Budget::unlimited().cancelled_by(flag);
        assert_eq!(
            Lu::factor_with(
                DenseMatrix::copy_of(matrix(10).as_ref()).expect("memory"),
                &cancelled
            )
            .err(),
            Some(VlmError::Stopped(Stopped::Cancelled))
        );
    }
}
