//! The panel sums of the loads as bilinear forms of the superposition vector.
//!
//! With `Γ = Σₖ cₖ·Gₖ` and the velocity at bound midpoint `i`
//! `vᵢ = Σₗ cₗ·Wₗ,ᵢ` (`Wₗ` the unit solution's induced velocity plus, for the
//! six base units, the unit freestream or rotation itself), the
//! Kutta–Joukowski force `Σᵢ Γᵢ·vᵢ × lᵢ` and its moment are
//! `Σₖₗ cₖ·cₗ·Pₖₗ`: once the `U²` sums `Pₖₗ` are formed (a matrix product,
//! `Gᵀ·[W × l, r × (W × l)]`), a condition costs `O(U²)` instead of
//! `O(U·N)`. The equilibrium solvers evaluate the loads tens of times per
//! analysis (52 for the reference design's Newton solve); the derivatives,
//! asked for once, keep the panel loop of `evaluate.rs`, and the physics
//! tests (`avl_import::issue12`) compare the two on every AVL test file.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatRef, Par};

use super::system::{BASE_UNITS, VlmSystem, unit_velocity};
use crate::vector::Vec3;

/// Force and moment (about the rotation centre) of the panels, per unit ρ:
/// the part of the loads that the strips' polars and the Trefftz plane are
/// added to.
#[derive(Debug, Clone)]
pub(super) struct PanelSums {
    pub(super) force: Vec3,
    pub(super) moment: Vec3,
    /// Each strip's panel force, for the strips with a CD(CL) polar (zero
    /// for the others, which do not use it; empty from [`Bilinear`] when no
    /// strip has one).
    pub(super) strip_force: Vec<Vec3>,
}

/// The bilinear forms of one system.
#[derive(Debug, Clone)]
pub(crate) struct Bilinear {
    units: usize,
    /// `[k·U + l]`: force (0..3) and moment (3..6) of the panels that count
    /// loads for `cₖ = cₗ = 1` and the rest zero, before symmetrising.
    panels: Vec<[f64; 6]>,
    /// `[k·6 + m]`, `m` a base unit: the trailing legs' force and moment.
    legs: Vec<[f64; 6]>,
    /// `[s·U + k]`: strip `s`'s circulation in unit solution `k`.
    strip_gamma: Vec<f64>,
    /// The strips with a CD(CL) polar and their panel forces `[k·U + l]`.
    strip_forces: Vec<(usize, Vec<Vec3>)>,
    /// `[k·U + l]`: the Trefftz-plane drag per q of unit solutions `k`, `l`
    /// (`VlmSystem::trefftz_drag_per_q` of their strip circulations).
    trefftz: Vec<f64>,
}

impl Bilinear {
    pub(super) fn of(system: &VlmSystem) -> Bilinear {
        let lattice = &system.lattice;
        let n = lattice.panel_count();
        let units = system.unit_count();
        let center = system.rotation_center;
        let counts = |i: usize| lattice.strips[lattice.panels[i].strip].counts_loads;
        let gamma = MatRef::from_column_major_slice(&system.gamma, n, units);

        // Columns 6l..6l+6: W_l × l and r × (W_l × l) at each counting panel.
        // (Column by column: the six of one unit are filled down the panels.)
        let mut x = Mat::<f64>::zeros(n, 6 * units);
        for u in 0..units {
            for i in (0..n).filter(|&i| counts(i)) {
                let (mid, l) = (system.midpoints[i], system.bound_vectors[i]);
                let f = unit_field(system, u, i).cross(&l);
                let m = (mid - center).cross(&f);
                for (c, v) in [f.x, f.y, f.z, m.x, m.y, m.z].into_iter().enumerate() {
                    x[(i, 6 * u + c)] = v;
                }
            }
        }
        // The trailing legs see the freestream and rotation only (AVL's
        // SFFORC); as in `evaluate.rs`, every panel's legs are counted.
        let mut y = Mat::<f64>::zeros(n, 6 * BASE_UNITS);
        for m in 0..BASE_UNITS {
            for (i, panel) in lattice.panels.iter().enumerate() {
                let te = lattice.strips[panel.strip].trailing_edge_x_m;
                for (end, te_x, length) in [
                    (panel.bound_a, te[0], panel.bound_a.x - te[0]),
                    (panel.bound_b, te[1], te[1] - panel.bound_b.x),
                ] {
                    let at = Vec3::new(0.5 * (end.x + te_x), end.y, end.z);
                    let f = unit_velocity(m, at, center).cross(&Vec3::new(length, 0.0, 0.0));
                    let mo = (at - center).cross(&f);
                    for (c, v) in [f.x, f.y, f.z, mo.x, mo.y, mo.z].into_iter().enumerate() {
                        y[(i, 6 * m + c)] += v;
                    }
                }
            }
        }
        let product = |x: &Mat<f64>, width: usize| {
            let mut p = Mat::<f64>::zeros(units, 6 * width);
            matmul(
                p.as_mut(),
                Accum::Replace,
                gamma.transpose(),
                x.as_ref(),
                1.0,
                Par::Seq,
            );
            (0..units * width)
                .map(|kl| {
                    let (k, l) = (kl / width, kl % width);
                    std::array::from_fn(|c| p[(k, 6 * l + c)])
                })
                .collect::<Vec<[f64; 6]>>()
        };
        let panels = product(&x, units);
        let legs = product(&y, BASE_UNITS);

        let strips = &lattice.strips;
        let mut strip_gamma = vec![0.0; strips.len() * units];
        for (s, strip) in strips.iter().enumerate() {
            for k in 0..units {
                let g = &system.gamma[k * n..(k + 1) * n];
                strip_gamma[s * units + k] = g
                    [strip.first_panel..strip.first_panel + strip.panel_count]
                    .iter()
                    .sum();
            }
        }
        let strip_forces = strips
            .iter()
            .enumerate()
            .filter(|(_, s)| s.cd_cl.is_some() && s.counts_loads)
            .map(|(s, strip)| {
                let mut p = vec![Vec3::zeros(); units * units];
                for i in strip.first_panel..strip.first_panel + strip.panel_count {
                    for l in 0..units {
                        let f = unit_field(system, l, i).cross(&system.bound_vectors[i]);
                        for k in 0..units {
                            p[k * units + l] += f * system.gamma[k * n + i];
                        }
                    }
                }
                (s, p)
            })
            .collect();
        // VlmSystem::trefftz_drag_per_q(g_k, g_l) = Σ_s −½·g_k[s]·(T·g_l)[s]·w_s / q:
        // T·g_l once per unit, then the sums over strips.
        let ns = strips.len();
        let mut wash = vec![0.0; ns * units];
        for s in 0..ns {
            let row = &system.trefftz[s * ns..(s + 1) * ns];
            for (t, &ts) in row.iter().enumerate() {
                for l in 0..units {
                    wash[s * units + l] += ts * strip_gamma[t * units + l];
                }
            }
        }
        let mut trefftz = vec![0.0; units * units];
        for (s, strip) in strips.iter().enumerate() {
            let h = -0.5 * strip.width_m / super::evaluate::Q;
            for k in 0..units {
                let gk = strip_gamma[s * units + k] * h;
                for l in 0..units {
                    trefftz[k * units + l] += gk * wash[s * units + l];
                }
            }
        }
        Bilinear {
            units,
            panels,
            legs,
            strip_gamma,
            strip_forces,
            trefftz,
        }
    }

    /// The panel sums for superposition vector `coef`, with the trailing
    /// legs' force and moment when `legs`.
    pub(super) fn panel_sums(&self, coef: &[f64], legs: bool, strips: usize) -> PanelSums {
        let u = self.units;
        let mut t = [0.0; 6];
        for (k, &ck) in coef.iter().enumerate().filter(|(_, c)| **c != 0.0) {
            for (l, &cl) in coef.iter().enumerate().filter(|(_, c)| **c != 0.0) {
                let p = &self.panels[k * u + l];
                for c in 0..6 {
                    t[c] += ck * cl * p[c];
                }
            }
            if legs {
                for (m, &cm) in coef[..BASE_UNITS].iter().enumerate() {
                    let p = &self.legs[k * BASE_UNITS + m];
                    for c in 0..6 {
                        t[c] += ck * cm * p[c];
                    }
                }
            }
        }
        // Only CD(CL) strips read it: without any, no per-strip vector.
        let rows = if self.strip_forces.is_empty() {
            0
        } else {
            strips
        };
        let mut strip_force = vec![Vec3::zeros(); rows];
        for (s, p) in &self.strip_forces {
            for (k, &ck) in coef.iter().enumerate() {
                for (l, &cl) in coef.iter().enumerate() {
                    strip_force[*s] += p[k * u + l] * (ck * cl);
                }
            }
        }
        PanelSums {
            force: Vec3::new(t[0], t[1], t[2]),
            moment: Vec3::new(t[3], t[4], t[5]),
            strip_force,
        }
    }

    /// The Trefftz-plane drag per q for superposition vector `coef`.
    pub(super) fn trefftz_drag_per_q(&self, coef: &[f64]) -> f64 {
        let u = self.units;
        let mut d = 0.0;
        for (k, &ck) in coef.iter().enumerate().filter(|(_, c)| **c != 0.0) {
            for (l, &cl) in coef.iter().enumerate() {
                d += ck * cl * self.trefftz[k * u + l];
            }
        }
        d
    }

    /// Each strip's circulation for superposition vector `coef`.
    pub(super) fn strip_gamma(&self, coef: &[f64]) -> Vec<f64> {
        self.strip_gamma
            .chunks_exact(self.units.max(1))
            .map(|g| g.iter().zip(coef).map(|(g, c)| g * c).sum())
            .collect()
    }
}

/// `W_u` at bound midpoint `i`: the induced velocity of unit solution `u`,
/// plus the unit freestream or rotation for a base unit.
fn unit_field(system: &VlmSystem, u: usize, i: usize) -> Vec3 {
    let n = system.lattice.panel_count();
    let induced = system.induced[u * n + i];
    if u < BASE_UNITS {
        induced + unit_velocity(u, system.midpoints[i], system.rotation_center)
    } else {
        induced
    }
}
