//! A lattice that is its own mirror image in the plane y = 0 (a YDUPLICATE'd
//! or `iYsym` aircraft, a wing meshed tip to tip), and the solve that uses it.
//!
//! Let `m(i)` be the image of panel `i` and `τᵢ = +1` when the image's bound
//! vortex runs the mirrored way back (a wing and its mirror half, or a panel
//! the plane cuts in two), `−1` when it runs the same way (a panel lying in
//! the plane, such as a fin's). Biot–Savart changes sign under a reflection,
//! so horseshoe `m(j)` induces at the mirrored point the mirrored velocity
//! times `τⱼ`; the image's normal is the mirrored normal times `τᵢ` as well.
//! Hence `A[m(i)][m(j)] = τᵢτⱼ·A[i][j]`: the influence matrix commutes with
//! the signed mirror, and every circulation splits into a symmetric part
//! (`Γ_m(j) = τⱼΓⱼ`) and an antisymmetric one (`Γ_m(j) = −τⱼΓⱼ`) that solve
//! two independent half-size systems,
//! `Σⱼ (A[i][j] ± τⱼ·A[i][m(j)])·Γⱼ = (bᵢ ± τᵢ·b_m(i))/2` over one panel of
//! each pair (and the panels that are their own image, each in the half its
//! sign allows). That is the same answer from half the kernel rows, two LUs
//! of an eighth of the flops each, and half the midpoint product; any
//! onset (sideslip, roll and yaw rates, asymmetric controls) is split, so
//! nothing is assumed about the flow, unlike AVL's `iYsym` image walls.
//!
//! The mirror is found from the panels themselves, to a few units in the
//! last place of the lattice's size: a mesh that is symmetric only up to
//! its arithmetic is solved as the symmetric mesh it is meant to be.

use std::time::Instant;

use faer::{Mat, MatRef};

use super::VlmError;
use super::parallel;
use super::system::{
    Lu, MidpointProduct, PhaseTimes, ROWS_PER_CHECK, Setup, midpoint_blocks, spare_matrix,
};
use crate::geometry::mesh::Lattice;
use crate::vector::Vec3;

/// How far apart (in units of the lattice's largest coordinate) a panel's
/// points and its image's may be: a few dozen rounding errors.
const POSITION_TOLERANCE: f64 = 64.0 * f64::EPSILON;
/// The same for the unit normals and the strip widths (relative), which
/// come from differences of nearby points.
const DIRECTION_TOLERANCE: f64 = 1e-12;

/// The panels' mirror images and signs, and the two halves they give.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Mirror {
    image: Vec<usize>,
    sign: Vec<f64>,
    /// The panels in the order the horseshoes are read: the first of each
    /// pair, their images in the same order, the panels that are their own
    /// image with τ = +1, then those with τ = −1. A row in this order folds
    /// onto the halves by contiguous slices.
    order: Vec<usize>,
    /// Pairs, and own images with τ = +1 and −1.
    pairs: usize,
    own_plus: usize,
    /// τ of the first panel of each pair, in `order`.
    pair_sign: Vec<f64>,
    /// The rows (control points, bound midpoints) that are computed: the
    /// first of each pair and every own image, as in `order`.
    rows: Vec<usize>,
    /// The rows and unknowns of the symmetric half (pairs, own images with
    /// τ = +1) and the antisymmetric half (pairs, own images with τ = −1).
    symmetric: Vec<usize>,
    antisymmetric: Vec<usize>,
}

fn reflect(v: Vec3) -> Vec3 {
    Vec3::new(v.x, -v.y, v.z)
}

impl Mirror {
    /// The lattice's mirror symmetry about y = 0, if it has one that pays:
    /// every panel has an image that matches in control point, bound vortex,
    /// normal, force point, strip width and component, and some panels
    /// pair up. A lattice with NOWAKE strips is solved whole (their rows
    /// are sums over a strip, not washes).
    pub(super) fn of(lattice: &Lattice) -> Option<Mirror> {
        let panels = &lattice.panels;
        let n = panels.len();
        if n == 0 || lattice.strips.iter().any(|s| !s.sheds_wake) {
            return None;
        }
        let scale = panels
            .iter()
            .flat_map(|p| [p.control_point, p.bound_a, p.bound_b])
            .map(|v| v.amax())
            .fold(0.0, f64::max);
        let tol = POSITION_TOLERANCE * scale;
        let near = |a: Vec3, b: Vec3| (a - b).amax() <= tol;

        let mut by_x: Vec<usize> = (0..n).collect();
        by_x.sort_by(|&i, &j| {
            panels[i]
                .control_point
                .x
                .total_cmp(&panels[j].control_point.x)
        });
        let xs: Vec<f64> = by_x.iter().map(|&i| panels[i].control_point.x).collect();
        let mut image = Vec::with_capacity(n);
        for p in panels {
            let target = reflect(p.control_point);
            let lo = xs.partition_point(|&x| x < target.x - tol);
            let hi = xs.partition_point(|&x| x <= target.x + tol);
            let found = by_x[lo..hi]
                .iter()
                .copied()
                .find(|&j| near(panels[j].control_point, target))?;
            image.push(found);
        }

        let component =
            |i: usize| lattice.surfaces[lattice.strips[panels[i].strip].surface].component;
        let mut component_image = std::collections::HashMap::new();
        let mut sign = Vec::with_capacity(n);
        for (i, p) in panels.iter().enumerate() {
            let j = image[i];
            let q = &panels[j];
            if image[j] != i {
                return None;
            }
            let tau = if near(q.bound_a, reflect(p.bound_b)) && near(q.bound_b, reflect(p.bound_a))
            {
                1.0
            } else if near(q.bound_a, reflect(p.bound_a)) && near(q.bound_b, reflect(p.bound_b)) {
                -1.0
            } else {
                return None;
            };
            let (wi, wj) = (
                lattice.strips[p.strip].width_m,
                lattice.strips[q.strip].width_m,
            );
            if (q.normal - tau * reflect(p.normal)).amax() > DIRECTION_TOLERANCE
                || (wi - wj).abs() > DIRECTION_TOLERANCE * wi.abs()
                || !near(q.force_point(), reflect(p.force_point()))
                || *component_image.entry(component(i)).or_insert(component(j)) != component(j)
            {
                return None;
            }
            sign.push(tau);
        }
        // Within a component no core is used and between two a core is, so
        // the image of a component must be one component.
        let mut images: Vec<usize> = component_image.values().copied().collect();
        images.sort_unstable();
        images.dedup();
        if images.len() != component_image.len() {
            return None;
        }

        let firsts: Vec<usize> = (0..n).filter(|&i| i < image[i]).collect();
        if firsts.is_empty() {
            return None;
        }
        let own =
            |s: f64| -> Vec<usize> { (0..n).filter(|&i| image[i] == i && sign[i] == s).collect() };
        let (plus, minus) = (own(1.0), own(-1.0));
        let images = firsts.iter().map(|&i| image[i]);
        let order: Vec<usize> = firsts
            .iter()
            .copied()
            .chain(images)
            .chain(plus.iter().copied())
            .chain(minus.iter().copied())
            .collect();
        let join = |a: &[usize], b: &[usize]| [a, b].concat();
        Some(Mirror {
            pair_sign: firsts.iter().map(|&i| sign[i]).collect(),
            pairs: firsts.len(),
            own_plus: plus.len(),
            rows: [&firsts[..], &plus, &minus].concat(),
            symmetric: join(&firsts, &plus),
            antisymmetric: join(&firsts, &minus),
            order,
            image,
            sign,
        })
    }

    /// The order the horseshoes are read in (see [`Mirror`]).
    pub(super) fn order(&self) -> &[usize] {
        &self.order
    }

    /// A row over the horseshoes in [`Mirror::order`] folded onto the
    /// symmetric half (`Σ_j (row_j + τ_j·row_m(j))` per pair) and the
    /// antisymmetric half (`row_j − τ_j·row_m(j)`), either left out.
    fn fold(&self, row: &[f64], sym: Option<&mut [f64]>, anti: Option<&mut [f64]>) {
        let p = self.pairs;
        let (firsts, rest) = row.split_at(p);
        let (images, own) = rest.split_at(p);
        let (plus, minus) = own.split_at(self.own_plus);
        let tau = &self.pair_sign[..p];
        if let Some(sym) = sym {
            let (pairs, own) = sym.split_at_mut(p);
            for (((o, f), i), t) in pairs.iter_mut().zip(firsts).zip(images).zip(tau) {
                *o = f + t * i;
            }
            own.copy_from_slice(plus);
        }
        if let Some(anti) = anti {
            let (pairs, own) = anti.split_at_mut(p);
            for (((o, f), i), t) in pairs.iter_mut().zip(firsts).zip(images).zip(tau) {
                *o = f - t * i;
            }
            own.copy_from_slice(minus);
        }
    }

    /// As `Setup::solution`: the unit circulations (N × units) and their
    /// induced velocities at the bound midpoints, from the two halves.
    pub(super) fn solution(
        &self,
        setup: &Setup<'_>,
        times: &mut PhaseTimes,
    ) -> Result<(Mat<f64>, Vec<Vec3>), VlmError> {
        let budget = setup.budget;
        let clock = Instant::now();
        let (ns, na) = (self.symmetric.len(), self.antisymmetric.len());
        let mut sym = spare_matrix::take(ns)?;
        let mut anti = spare_matrix::take(na)?;
        self.assemble(setup, sym.as_slice_mut(), anti.as_slice_mut())?;
        times.assembly_s += clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        // Each matrix holds its half's Aᵀ, as the whole system's does.
        let [sym, anti] = if budget.threads() > 1 {
            let one = budget.clone().with_threads(1);
            let mut lus = parallel::run(vec![sym, anti], |m| Lu::factor_with(m, &one))?;
            let anti = lus.pop();
            let sym = lus.pop();
            match (sym, anti) {
                (Some(s), Some(a)) => [s, a],
                _ => unreachable!("two matrices give two factorizations"),
            }
        } else {
            [
                Lu::factor_with(sym, budget)?,
                Lu::factor_with(anti, budget)?,
            ]
        };
        times.factorization_s = clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        let full = setup.unit_right_hand_sides()?;
        let (n, units) = (full.nrows(), full.ncols());
        let half_rhs = |half: &[usize], parity: f64| {
            Mat::from_fn(half.len(), units, |r, k| {
                let j = half[r];
                let m = self.image[j];
                if m == j {
                    full[(j, k)]
                } else {
                    0.5 * (full[(j, k)] + parity * self.sign[j] * full[(m, k)])
                }
            })
        };
        let (mut xs, mut xa) = (
            half_rhs(&self.symmetric, 1.0),
            half_rhs(&self.antisymmetric, -1.0),
        );
        sym.solve_transposed_on(xs.as_mut());
        anti.solve_transposed_on(xa.as_mut());
        spare_matrix::give_back(sym.factors);
        spare_matrix::give_back(anti.factors);
        let mut gamma = Mat::<f64>::zeros(n, units);
        for (half, x, parity) in [
            (&self.symmetric, &xs, 1.0),
            (&self.antisymmetric, &xa, -1.0),
        ] {
            for (r, &j) in half.iter().enumerate() {
                let m = self.image[j];
                for k in 0..units {
                    gamma[(j, k)] += x[(r, k)];
                    if m != j {
                        gamma[(m, k)] += parity * self.sign[j] * x[(r, k)];
                    }
                }
            }
        }
        times.unit_solves_s = clock.elapsed().as_secs_f64();

        let clock = Instant::now();
        let induced = self.induced(setup, xs.as_ref(), xa.as_ref(), n)?;
        times.induced_s = clock.elapsed().as_secs_f64();
        Ok((gamma, induced))
    }

    /// The two halves' transposed matrices (`sym`: ns × ns, `anti`: na × na,
    /// column-major), a half's column per row of that half, the rows shared
    /// out to the budget's threads.
    fn assemble(
        &self,
        setup: &Setup<'_>,
        sym: &mut [f64],
        anti: &mut [f64],
    ) -> Result<(), VlmError> {
        let (ns, na) = (self.symmetric.len(), self.antisymmetric.len());
        let n = self.image.len();
        // `rows` is the firsts, then the τ = +1 own images, then the τ = −1
        // ones: row k is column k of the symmetric half (k < ns) and column
        // k or k − own_plus of the antisymmetric one.
        let in_sym = |k: usize| k < ns;
        let in_anti = |k: usize| k < self.pairs || k >= ns;
        let (mut sym_rest, mut anti_rest) = (sym, anti);
        let mut parts = Vec::new();
        for range in parallel::ranges(self.rows.len(), setup.budget.threads()) {
            let s = range.clone().filter(|&k| in_sym(k)).count();
            let a = range.clone().filter(|&k| in_anti(k)).count();
            let (sp, st) = sym_rest.split_at_mut(s * ns);
            let (ap, at) = anti_rest.split_at_mut(a * na);
            (sym_rest, anti_rest) = (st, at);
            parts.push((range, sp, ap));
        }
        parallel::run(parts, |(range, sp, ap)| {
            let mut wash = vec![0.0; n];
            let (mut sp, mut ap) = (sp.chunks_exact_mut(ns), ap.chunks_exact_mut(na));
            for k in range.clone() {
                if (k - range.start) % ROWS_PER_CHECK == 0 {
                    setup.budget.check()?;
                }
                let i = self.rows[k];
                let p = &setup.lattice.panels[i];
                setup
                    .horseshoes
                    .normal_wash(p.control_point, p.normal, setup.own[i], &mut wash);
                let sym = if in_sym(k) { sp.next() } else { None };
                let anti = if in_anti(k) { ap.next() } else { None };
                self.fold(&wash, sym, anti);
            }
            Ok::<(), crate::budget::Stopped>(())
        })?;
        Ok(())
    }

    /// The induced velocity at every bound midpoint for every unit solution
    /// (laid out as `VlmSystem::induced`), from the rows of one panel of
    /// each pair: the symmetric part `w_s` and the antisymmetric `w_a` give
    /// `w_s + w_a` there and the mirror image of `w_s − w_a` at its image.
    fn induced(
        &self,
        setup: &Setup<'_>,
        xs: MatRef<'_, f64>,
        xa: MatRef<'_, f64>,
        n: usize,
    ) -> Result<Vec<Vec3>, VlmError> {
        let units = xs.ncols();
        let parts = parallel::run(
            parallel::ranges(self.rows.len(), setup.budget.threads()),
            |range| self.induced_on(setup, &self.rows[range], xs, xa),
        )?;
        let mut induced = vec![Vec3::zeros(); units * n];
        for (rows, part) in parts {
            for (b, &i) in rows.iter().enumerate() {
                for k in 0..units {
                    let [ws, wa] = part[k * rows.len() + b];
                    induced[k * n + i] = ws + wa;
                    if self.image[i] != i {
                        induced[k * n + self.image[i]] = reflect(ws - wa);
                    }
                }
            }
        }
        Ok(induced)
    }

    /// The symmetric and antisymmetric induced velocities at the midpoints
    /// of `rows`, `units × rows.len()`.
    fn induced_on<'r>(
        &self,
        setup: &Setup<'_>,
        rows: &'r [usize],
        xs: MatRef<'_, f64>,
        xa: MatRef<'_, f64>,
    ) -> Result<(&'r [usize], Vec<[Vec3; 2]>), VlmError> {
        let n = self.image.len();
        let units = xs.ncols();
        let len = rows.len();
        let mut out = vec![[Vec3::zeros(); 2]; units * len];
        let (mut u, mut v, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        // Each midpoint's rows folded onto each half's unknowns.
        let mut sym = MidpointProduct::new(xs.nrows(), len, units);
        let mut anti = MidpointProduct::new(xa.nrows(), len, units);
        midpoint_blocks(len, setup.budget, |start, count| {
            for b in 0..count {
                let i = rows[start + b];
                setup.horseshoes.velocities(
                    setup.midpoints[i],
                    setup.own[i],
                    [&mut u, &mut v, &mut w],
                );
                for ((full, s), a) in [&u, &v, &w]
                    .into_iter()
                    .zip(sym.columns(b))
                    .zip(anti.columns(b))
                {
                    self.fold(full, Some(s), Some(a));
                }
            }
            sym.multiply(count, xs);
            anti.multiply(count, xa);
            for k in 0..units {
                for b in 0..count {
                    out[k * len + start + b] = [sym.velocity(b, k), anti.velocity(b, k)];
                }
            }
        })?;
        Ok((rows, out))
    }

    /// How many panels pair up with another (for tests and logs).
    #[cfg(test)]
    pub(super) fn pairs(&self) -> usize {
        self.image
            .iter()
            .enumerate()
            .filter(|&(i, &m)| i < m)
            .count()
    }

    /// The panels that are their own image, by sign (for tests).
    #[cfg(test)]
    pub(super) fn own_images(&self) -> (usize, usize) {
        let own = |s: f64| {
            (0..self.image.len())
                .filter(|&i| self.image[i] == i && self.sign[i] == s)
                .count()
        };
        (own(1.0), own(-1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::GeometryLimits;
    use crate::geometry::avl::parse_avl_with;
    use crate::reference;
    use crate::vlm::{Budget, Condition, VlmSystem};

    /// AVL 3.52 test aircraft of issue 12: a YDUPLICATE'd wing (Sspace −1.1,
    /// so its mirror half is spaced from the other end) with flap and
    /// aileron, a YDUPLICATE'd stabiliser and a fin in the plane sharing a
    /// component, and a fuselage body.
    fn glider() -> Lattice {
        let files = |name: &str| {
            Some(
                match name {
                    "naca2412.dat" => include_str!("../../tests/data/avl/issue12/naca2412.dat"),
                    "naca6409_plain.dat" => {
                        include_str!("../../tests/data/avl/issue12/naca6409_plain.dat")
                    }
                    "fuselage.dat" => include_str!("../../tests/data/avl/issue12/fuselage.dat"),
                    _ => return None,
                }
                .to_string(),
            )
        };
        let text = include_str!("../../tests/data/avl/issue12/a1_glider.avl");
        let avl = parse_avl_with(text, &files).expect("the glider parses");
        Lattice::new(&avl.geometry, &GeometryLimits::default()).expect("lattice")
    }

    fn plate(spanwise: usize, chordwise: usize) -> Lattice {
        let g = reference::rectangular_plate(spanwise, chordwise);
        Lattice::new(&g, &GeometryLimits::default()).expect("lattice")
    }

    #[test]
    fn the_mirror_is_found_where_the_lattice_has_one_and_only_there() {
        let g = glider();
        let m = Mirror::of(&g).expect("the glider is symmetric");
        // Wing 10 × 26 and stabiliser 7 × 10 per side; the fin (7 × 9)
        // lies in the plane, its bound vortices unchanged by the mirror.
        assert_eq!(m.pairs(), 10 * 26 + 7 * 10);
        assert_eq!(m.own_images(), (0, 7 * 9));
        // An odd spanwise count: the middle strip is cut in two by the plane.
        let m = Mirror::of(&plate(21, 4)).expect("the plate is symmetric");
        assert_eq!((m.pairs(), m.own_images()), (40, (4, 0)));
        let m = Mirror::of(&plate(20, 4)).expect("the plate is symmetric");
        assert_eq!((m.pairs(), m.own_images()), (40, (0, 0)));

        // The reference sail hangs from its root: nothing to pair.
        let sail = reference::sail().to_geometry().expect("valid");
        let sail = Lattice::new(&sail, &GeometryLimits::default()).expect("lattice");
        assert!(Mirror::of(&sail).is_none());
        // A plate whose left tip is a micrometre out is solved whole.
        let mut g = reference::rectangular_plate(20, 4);
        g.surfaces[0].sections[0].leading_edge_m.y -= 1e-6;
        let lattice = Lattice::new(&g, &GeometryLimits::default()).expect("lattice");
        assert!(Mirror::of(&lattice).is_none());
        // So is one twisted at one tip only: same points, other normals.
        let mut g = reference::rectangular_plate(20, 4);
        g.surfaces[0].sections[1].twist_rad = 1e-3;
        let lattice = Lattice::new(&g, &GeometryLimits::default()).expect("lattice");
        assert!(Mirror::of(&lattice).is_none());
    }

    fn largest(values: impl Iterator<Item = f64>) -> f64 {
        values.map(f64::abs).fold(0.0, f64::max)
    }

    #[test]
    fn a_mirrored_solve_gives_the_whole_solve_s_answer_for_any_onset() {
        for (name, lattice) in [("glider", glider()), ("plate 21 × 4", plate(21, 4))] {
            for mach in [0.0, 0.5] {
                let (whole, _) =
                    VlmSystem::build_whole(lattice.clone(), mach, &Budget::unlimited())
                        .expect("whole");
                let (mirrored, _) = VlmSystem::build(lattice.clone(), mach, &Budget::unlimited())
                    .expect("mirrored");
                let case = format!("{name}, M = {mach}");
                let scale = largest(whole.gamma.iter().copied());
                let error = largest(whole.gamma.iter().zip(&mirrored.gamma).map(|(a, b)| a - b));
                assert!(
                    error <= 1e-12 * scale,
                    "{case}: Γ differs by {error:e} of {scale:e}"
                );
                let scale = largest(whole.induced.iter().map(|v| v.amax()));
                let error = largest(
                    whole
                        .induced
                        .iter()
                        .zip(&mirrored.induced)
                        .map(|(a, b)| (a - b).amax()),
                );
                assert!(
                    error <= 1e-12 * scale,
                    "{case}: w differs by {error:e} of {scale:e}"
                );

                // Sideslip, roll and yaw rates and every control (the
                // aileron antisymmetric): the loads and derivatives too.
                let condition = Condition {
                    alpha_rad: 4f64.to_radians(),
                    beta_rad: 3f64.to_radians(),
                    roll_rate: 0.02,
                    pitch_rate: 0.01,
                    yaw_rate: -0.015,
                    controls_rad: (0..lattice.controls.len())
                        .map(|c| (1.0 + c as f64).to_radians())
                        .collect(),
                };
                let a = whole.evaluate_with_derivatives(&condition).expect("whole");
                let b = mirrored
                    .evaluate_with_derivatives(&condition)
                    .expect("mirrored");
                let (ca, cb) = (a.coefficients(), b.coefficients());
                for (what, x, y) in [
                    ("CL", ca.cl, cb.cl),
                    ("CD", ca.cd, cb.cd),
                    ("CY", ca.cy, cb.cy),
                    ("Cl", ca.roll, cb.roll),
                    ("Cm", ca.pitch, cb.pitch),
                    ("Cn", ca.yaw, cb.yaw),
                ] {
                    assert!(
                        (x - y).abs() <= 1e-12 * (1.0 + x.abs()),
                        "{case}: {what} {x} vs {y}"
                    );
                }
                assert!(
                    ca.roll.abs() > 1e-4 && ca.yaw.abs() > 1e-5,
                    "{case}: the onset is asymmetric"
                );
            }
        }
    }
}
