//! Loads at a flow condition by superposing the unit solutions, and their
//! exact derivatives with respect to α, β, the body rates and each control.
//!
//! Everything is computed per unit freestream speed and unit density
//! (q = ½), so coefficients follow by dividing by `q·S`. The near-field
//! Kutta–Joukowski force gives lift, side force and moments; the drag is the
//! Trefftz-plane induced drag plus the strip-wise profile drag.
//!
//! Optionally (AVL's `LTRFORCE`, see [`VlmSystem::with_trailing_leg_forces`])
//! the near field also includes the Kutta–Joukowski force on the stretch of
//! each trailing leg that lies over the surface, from its bound-vortex end to
//! the trailing edge, in the freestream and rotation velocity alone (AVL
//! 3.52 `aero.f`, SFFORC, the block after "Add h.v. forces from the parts of
//! trailing legs which lie on the surface").

use super::bilinear::{Bilinear, PanelSums};
use super::system::{BASE_UNITS, VlmSystem};
use super::{Condition, VlmError};
use crate::vector::Vec3;

pub(super) const Q: f64 = 0.5;

/// Force and moment coefficients (see the conventions in [`crate::vlm`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coefficients {
    /// Lift, along `(−sin α, 0, cos α)`.
    pub cl: f64,
    /// Total drag along the freestream: Trefftz induced + profile.
    pub cd: f64,
    /// Induced drag in the Trefftz plane.
    pub cdi: f64,
    /// Induced drag from the near-field (Kutta–Joukowski) forces, for comparison.
    pub cdi_near_field: f64,
    /// Profile drag: the surfaces' polars plus the reference's parasite
    /// `cd_parasite` (AVL's CDv).
    pub cd_profile: f64,
    /// Side force along +y.
    pub cy: f64,
    /// Rolling moment, body x forward, / (q S b).
    pub roll: f64,
    /// Pitching moment, body y right (nose up positive), / (q S c).
    pub pitch: f64,
    /// Yawing moment, body z down, / (q S b).
    pub yaw: f64,
}

/// Loads (or their derivative with respect to one parameter).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sensitivity {
    pub coefficients: Coefficients,
    /// Total force divided by dynamic pressure, m², geometry axes, drag from
    /// the Trefftz plane and the polars.
    pub force_per_q_m2: Vec3,
    /// Moment about the reference point divided by dynamic pressure, m³,
    /// geometry axes, from the panel and strip forces.
    pub moment_per_q_m3: Vec3,
    /// Sum of the panel and strip forces (near-field drag), per q, m²: the
    /// force whose moments [`Sensitivity::moment_per_q_m3`] holds, used to
    /// move the moment to another point.
    pub applied_force_per_q_m2: Vec3,
}

/// Spanwise loading of one strip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripLoad {
    /// Index into the lattice's surfaces.
    pub surface: usize,
    /// Quarter-chord point at mid-strip, geometry axes, m.
    pub position_m: Vec3,
    pub chord_m: f64,
    pub width_m: f64,
    /// Strip circulation per unit freestream speed, Γ/V, m.
    pub circulation_m: f64,
    /// Section lift coefficient `2Γ/(V c)`.
    pub cl: f64,
    /// Span loading `c·cl`, m.
    pub c_cl_m: f64,
    /// Section profile drag coefficient from the surface's polar.
    pub cd_profile: f64,
}

/// Derivatives of the loads, per radian for angles and controls, per unit
/// normalised rate for the rates.
#[derive(Debug, Clone, PartialEq)]
pub struct Derivatives {
    pub alpha: Sensitivity,
    pub beta: Sensitivity,
    pub roll_rate: Sensitivity,
    pub pitch_rate: Sensitivity,
    pub yaw_rate: Sensitivity,
    /// One per lattice control, per radian.
    pub controls: Vec<Sensitivity>,
}

/// The VLM's answer at one condition.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroResult {
    pub condition: Condition,
    pub loads: Sensitivity,
    pub strips: Vec<StripLoad>,
    /// `(CL² + CY²)/(π·AR·CDi)` with `AR = b²/S`; `None` when there is no induced drag.
    pub span_efficiency: Option<f64>,
    /// Derivatives, when asked for.
    pub derivatives: Option<Derivatives>,
}

impl AeroResult {
    pub fn coefficients(&self) -> &Coefficients {
        &self.loads.coefficients
    }
}

/// The flow state that all loads are computed from: the superposition
/// coefficients of the unit solutions and the freestream and lift directions.
struct Inputs {
    coef: Vec<f64>,
    freestream: Vec3,
    lift_dir: Vec3,
    /// The bodies' force and moment about the rotation centre (`body.rs`).
    body_loads: (Vec3, Vec3),
}

/// Circulation and local velocity at each panel for a superposition vector.
struct Field {
    gamma: Vec<f64>,
    velocity: Vec<Vec3>,
    strip_gamma: Vec<f64>,
}

impl VlmSystem {
    /// Loads at `condition`, without derivatives.
    pub fn evaluate(&self, condition: &Condition) -> Result<AeroResult, VlmError> {
        self.run(condition, false)
    }

    /// Loads at `condition` with all stability and control derivatives.
    pub fn evaluate_with_derivatives(&self, condition: &Condition) -> Result<AeroResult, VlmError> {
        self.run(condition, true)
    }

    /// Includes (`true`) or leaves out (`false`, the default) the forces on
    /// the trailing legs over the surface, AVL's `LTRFORCE` switch. They act
    /// only where the local air crosses the legs: in sideslip-free flight
    /// without rates they are a side force of the two legs of each horseshoe
    /// that nearly cancel; with a roll or yaw rate they change the lateral
    /// rate derivatives (AVL 3.52 on `sail_reference.avl`: CY_p ×8.6,
    /// Cn_p by 2 %). AVL 3.52 as optvl 2.5.0 runs it starts with the switch
    /// off, and so does sailtrim; the lift, the Trefftz drag, Cm and the
    /// circulation are the same either way.
    pub fn with_trailing_leg_forces(mut self, on: bool) -> VlmSystem {
        self.trailing_leg_forces = on;
        self
    }

    /// Whether the loads include the trailing-leg forces.
    pub fn trailing_leg_forces(&self) -> bool {
        self.trailing_leg_forces
    }

    /// The force on the trailing legs of panel `i` over the surface and its
    /// moment about the reference point, per unit ρ, for circulation `gamma`
    /// in the freestream `free` with body rate `omega` (geometry axes). As
    /// AVL's SFFORC: each leg runs along x from its bound-vortex end to the
    /// strip's trailing edge there (the leg at `a` points upstream into `a`,
    /// the one at `b` downstream), acts at its middle, and sees the
    /// freestream and rotation only, not the induced velocity, which varies
    /// along it.
    fn leg_load(&self, i: usize, gamma: f64, free: Vec3, omega: Vec3) -> (Vec3, Vec3) {
        let panel = &self.lattice.panels[i];
        let te = self.lattice.strips[panel.strip].trailing_edge_x_m;
        let center = self.rotation_center;
        let mut force = Vec3::zeros();
        let mut moment = Vec3::zeros();
        for (end, te_x, length) in [
            (panel.bound_a, te[0], panel.bound_a.x - te[0]),
            (panel.bound_b, te[1], te[1] - panel.bound_b.x),
        ] {
            let at = Vec3::new(0.5 * (end.x + te_x), end.y, end.z);
            let v = free - omega.cross(&(at - center));
            let f = v.cross(&Vec3::new(length, 0.0, 0.0)) * gamma;
            force += f;
            moment += (at - center).cross(&f);
        }
        (force, moment)
    }

    /// Index of the control called `name`.
    pub fn control_index(&self, name: &str) -> Result<usize, VlmError> {
        self.lattice
            .controls
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| VlmError::UnknownControl {
                name: name.into(),
                available: if self.lattice.controls.is_empty() {
                    "no controls".into()
                } else {
                    self.lattice.controls.join(", ")
                },
            })
    }

    /// Sets control `control` so that Cm = 0 about the reference point at the
    /// other values of `condition`; returns the trimmed result (with derivatives).
    pub fn trim_pitch(
        &self,
        condition: &Condition,
        control: usize,
    ) -> Result<AeroResult, VlmError> {
        let mut c = condition.clone();
        let mut iterations = 0;
        loop {
            let r = self.evaluate_with_derivatives(&c)?;
            let cm = r.coefficients().pitch;
            let dcm = r
                .derivatives
                .as_ref()
                .map_or(0.0, |d| d.controls[control].coefficients.pitch);
            if cm.abs() < 1e-12 {
                return Ok(r);
            }
            iterations += 1;
            if iterations > 20 || dcm.abs() < 1e-12 || !cm.is_finite() {
                return Err(VlmError::TrimFailed {
                    control: self.lattice.controls[control].clone(),
                    residual: cm,
                    iterations,
                });
            }
            c.controls_rad[control] -= cm / dcm;
        }
    }

    fn check(&self, condition: &Condition) -> Result<(), VlmError> {
        let expected = self.lattice.controls.len();
        if condition.controls_rad.len() != expected {
            return Err(VlmError::ControlCount {
                given: condition.controls_rad.len(),
                expected,
            });
        }
        let fields = [
            ("alpha_rad", condition.alpha_rad),
            ("beta_rad", condition.beta_rad),
            ("roll_rate", condition.roll_rate),
            ("pitch_rate", condition.pitch_rate),
            ("yaw_rate", condition.yaw_rate),
        ];
        for (field, v) in fields {
            if !v.is_finite() {
                return Err(VlmError::NotFinite { field });
            }
        }
        if condition.controls_rad.iter().any(|d| !d.is_finite()) {
            return Err(VlmError::NotFinite {
                field: "controls_rad",
            });
        }
        Ok(())
    }

    fn run(&self, condition: &Condition, with_derivatives: bool) -> Result<AeroResult, VlmError> {
        self.check(condition)?;
        let inputs = self.inputs(condition);
        // The derivatives need the panel field; the loads alone come from
        // the bilinear forms (the same sums, in O(U²)).
        let (sums, strip_gamma, trefftz, derivatives) = if with_derivatives {
            let field = self.field(&inputs.coef);
            let sums = self.panel_sums(&inputs, &field);
            let derivatives = self.derivatives(condition, &inputs, &field);
            let g = &field.strip_gamma;
            let trefftz = self.trefftz_drag_per_q(g, g);
            (sums, field.strip_gamma, trefftz, Some(derivatives))
        } else {
            let b = self.bilinear.get_or_init(|| Bilinear::of(self));
            let strips = self.lattice.strips.len();
            let sums = b.panel_sums(&inputs.coef, self.trailing_leg_forces, strips);
            let trefftz = b.trefftz_drag_per_q(&inputs.coef);
            (sums, b.strip_gamma(&inputs.coef), trefftz, None)
        };
        let (loads, strips) = self.loads(&inputs, &sums, &strip_gamma, trefftz);
        let c = &loads.coefficients;
        let r = &self.lattice.reference;
        let aspect_ratio = r.span_m * r.span_m / r.area_m2;
        // Lift and side force of the Trefftz-plane wake (per q·S), so that
        // the efficiency compares far-field lift with far-field drag.
        let (mut lift_ff, mut side_ff) = (0.0, 0.0);
        for (s, strip) in self.lattice.strips.iter().enumerate() {
            if !strip.counts_loads {
                continue;
            }
            let g = strip_gamma[s] / (Q * r.area_m2);
            lift_ff += g * (strip.trefftz_b[0] - strip.trefftz_a[0]);
            side_ff -= g * (strip.trefftz_b[1] - strip.trefftz_a[1]);
        }
        let span_efficiency = (c.cdi > 1e-12).then(|| {
            (lift_ff * lift_ff + side_ff * side_ff) / (std::f64::consts::PI * aspect_ratio * c.cdi)
        });
        Ok(AeroResult {
            condition: condition.clone(),
            loads,
            strips,
            span_efficiency,
            derivatives,
        })
    }

    fn body_rates(&self, condition: &Condition, alpha: f64) -> Vec3 {
        let r = &self.lattice.reference;
        let p_s = condition.roll_rate * 2.0 / r.span_m;
        let q_s = condition.pitch_rate * 2.0 / r.chord_m;
        let r_s = condition.yaw_rate * 2.0 / r.span_m;
        let (sa, ca) = alpha.sin_cos();
        let p_b = p_s * ca - r_s * sa;
        let r_b = p_s * sa + r_s * ca;
        // Body axes (x forward, z down) to geometry axes (x aft, z up).
        Vec3::new(-p_b, q_s, -r_b)
    }

    fn inputs(&self, condition: &Condition) -> Inputs {
        let (sa, ca) = condition.alpha_rad.sin_cos();
        let (sb, cb) = condition.beta_rad.sin_cos();
        let freestream = Vec3::new(ca * cb, -sb, sa * cb);
        let omega = self.body_rates(condition, condition.alpha_rad);
        let base = [
            freestream.x,
            freestream.y,
            freestream.z,
            omega.x,
            omega.y,
            omega.z,
        ];
        Inputs {
            coef: self.expand(&base, &condition.controls_rad),
            freestream,
            lift_dir: Vec3::new(-sa, 0.0, ca),
            body_loads: self.bodies.loads(&base),
        }
    }

    /// The superposition vector `[base, δ₁·base, δ₂·base, …]`.
    fn expand(&self, base: &[f64; BASE_UNITS], controls: &[f64]) -> Vec<f64> {
        let mut coef = Vec::with_capacity(self.unit_count());
        coef.extend_from_slice(base);
        for d in controls {
            coef.extend(base.iter().map(|b| b * d));
        }
        coef
    }

    /// Circulation and local velocity for a superposition vector (linear in it).
    fn field(&self, coef: &[f64]) -> Field {
        let n = self.lattice.panel_count();
        let mut gamma = vec![0.0; n];
        let mut velocity = vec![Vec3::zeros(); n];
        let free = Vec3::new(coef[0], coef[1], coef[2]);
        let omega = Vec3::new(coef[3], coef[4], coef[5]);
        for (i, v) in velocity.iter_mut().enumerate() {
            *v = free - omega.cross(&(self.midpoints[i] - self.rotation_center));
        }
        for (k, &ck) in coef.iter().enumerate() {
            if ck == 0.0 {
                continue;
            }
            let gk = &self.gamma[k * n..(k + 1) * n];
            let uk = &self.induced[k * n..(k + 1) * n];
            for i in 0..n {
                gamma[i] += ck * gk[i];
                velocity[i] += uk[i] * ck;
            }
        }
        let strip_gamma = self
            .lattice
            .strips
            .iter()
            .map(|s| {
                gamma[s.first_panel..s.first_panel + s.panel_count]
                    .iter()
                    .sum()
            })
            .collect();
        Field {
            gamma,
            velocity,
            strip_gamma,
        }
    }

    /// Trefftz-plane induced drag per q·(unit V, ρ): `−½ Σ Γ_s w_s Δs_s / q`.
    fn trefftz_drag_per_q(&self, gamma_a: &[f64], gamma_b: &[f64]) -> f64 {
        let ns = gamma_a.len();
        let mut d = 0.0;
        for (s, strip) in self.lattice.strips.iter().enumerate() {
            let row = &self.trefftz[s * ns..(s + 1) * ns];
            let w: f64 = row.iter().zip(gamma_b).map(|(t, g)| t * g).sum();
            d -= 0.5 * gamma_a[s] * w * strip.width_m;
        }
        d / Q
    }

    /// AVL's viscous force on a strip with a CD(CL) polar (aero.f `SFFORC`),
    /// per unit V and ρ, and its derivative along `(dF, dcoef)`: the strip's
    /// cl is its near-field force `strip_force` along the local lift
    /// direction `unit(V∞ × (0, n_z, −n_y))` over `q·c·w` (chord at the
    /// control station), the drag `cd(cl)·q·c·w` acts along the onset
    /// velocity (freestream + rotation) at the quarter chord, scaled by its
    /// magnitude, with no moment about that point. Returns `(F, dF, cd)`.
    fn cd_cl_force(
        &self,
        v: &crate::geometry::mesh::StripCdCl,
        strip: &crate::geometry::mesh::Strip,
        strip_force: Vec3,
        coef: &[f64],
        derivative: Option<(Vec3, &[f64])>,
    ) -> (Vec3, Vec3, f64) {
        let qs = Q * v.area_m2;
        let arm = v.point_m - self.rotation_center;
        let v_inf = Vec3::new(coef[0], coef[1], coef[2]);
        let omega = Vec3::new(coef[3], coef[4], coef[5]);
        let veff = v_inf - omega.cross(&arm);
        let mag = veff.norm();
        let span = Vec3::new(0.0, strip.normal.z, -strip.normal.y);
        let w = v_inf.cross(&span);
        let wn = w.norm();
        let lift = if wn == 0.0 { Vec3::z() } else { w / wn };
        let cl = lift.dot(&strip_force) / qs;
        let (cd, dcd) = v.polar.drag(cl);
        let f = veff * (mag * cd * qs);
        let df = derivative.map_or(Vec3::zeros(), |(dstrip, dcoef)| {
            let dv_inf = Vec3::new(dcoef[0], dcoef[1], dcoef[2]);
            let domega = Vec3::new(dcoef[3], dcoef[4], dcoef[5]);
            let dveff = dv_inf - domega.cross(&arm);
            let dlift = if wn == 0.0 {
                Vec3::zeros()
            } else {
                let dw = dv_inf.cross(&span);
                (dw - lift * lift.dot(&dw)) / wn
            };
            let dcl = (lift.dot(&dstrip) + dlift.dot(&strip_force)) / qs;
            let dmag = if mag == 0.0 {
                0.0
            } else {
                veff.dot(&dveff) / mag
            };
            (dveff * mag + veff * dmag) * (cd * qs) + veff * (mag * dcd * dcl * qs)
        });
        (f, df, cd)
    }

    /// The onset velocity (freestream + rotation) at `point` per unit V, for
    /// the superposition vector `coef` (or its derivative).
    fn onset_at(&self, point: Vec3, coef: &[f64]) -> Vec3 {
        let arm = point - self.rotation_center;
        Vec3::new(coef[0], coef[1], coef[2]) - Vec3::new(coef[3], coef[4], coef[5]).cross(&arm)
    }

    /// The header parasite drag (AVL's CDp) per unit V and ρ: along the
    /// freestream, with no moment (aero.f AERO adds it to the totals only).
    fn parasite_drag(&self) -> f64 {
        let r = &self.lattice.reference;
        Q * r.area_m2 * r.cd_parasite
    }

    /// The panels' Kutta–Joukowski force and moment (and the trailing legs',
    /// when on) from the field: the sums that [`Bilinear`] forms directly.
    fn panel_sums(&self, inputs: &Inputs, field: &Field) -> PanelSums {
        let lattice = &self.lattice;
        let center = self.rotation_center;
        let mut force = Vec3::zeros();
        let mut moment = Vec3::zeros();
        let mut strip_force = vec![Vec3::zeros(); lattice.strips.len()];
        for i in 0..lattice.panel_count() {
            // AVL's NOLOAD: the surface is solved but left out of the totals.
            let s = lattice.panels[i].strip;
            if !lattice.strips[s].counts_loads {
                continue;
            }
            let f = field.velocity[i].cross(&self.bound_vectors[i]) * field.gamma[i];
            force += f;
            strip_force[s] += f;
            moment += (self.midpoints[i] - center).cross(&f);
        }
        if self.trailing_leg_forces {
            let (free, omega) = rates(&inputs.coef);
            for i in 0..lattice.panel_count() {
                let (f, m) = self.leg_load(i, field.gamma[i], free, omega);
                force += f;
                moment += m;
            }
        }
        PanelSums {
            force,
            moment,
            strip_force,
        }
    }

    fn loads(
        &self,
        inputs: &Inputs,
        sums: &PanelSums,
        strip_gamma: &[f64],
        trefftz_drag_per_q: f64,
    ) -> (Sensitivity, Vec<StripLoad>) {
        let lattice = &self.lattice;
        let center = self.rotation_center;
        let PanelSums {
            mut force,
            mut moment,
            ref strip_force,
        } = *sums;
        let near_field_drag = force.dot(&inputs.freestream);
        let mut strips = Vec::with_capacity(lattice.strips.len());
        let mut profile_drag = 0.0;
        for (s, strip) in lattice.strips.iter().enumerate() {
            let g = strip_gamma[s];
            let cl = 2.0 * g / strip.chord_m;
            let mut cd = strip.profile_polar.map_or(0.0, |p| p.cd0 + p.cd2 * cl * cl);
            if let Some(v) = strip.cd_cl.filter(|_| strip.counts_loads) {
                let (f, _, cdv) = self.cd_cl_force(&v, strip, strip_force[s], &inputs.coef, None);
                force += f;
                moment += (v.point_m - center).cross(&f);
                profile_drag += f.dot(&inputs.freestream);
                cd += cdv;
            }
            // The sail's polar as AVL applies a CDCL polar: along the onset
            // velocity (freestream + rotation) at the quarter chord, scaled
            // by its magnitude.
            let f = match strip.profile_polar.filter(|_| strip.counts_loads) {
                Some(p) => {
                    let veff = self.onset_at(strip.quarter_chord_m(), &inputs.coef);
                    veff * (veff.norm() * Q * strip.area_m2 * (p.cd0 + p.cd2 * cl * cl))
                }
                None => Vec3::zeros(),
            };
            force += f;
            moment += (strip.quarter_chord_m() - center).cross(&f);
            profile_drag += f.dot(&inputs.freestream);
            strips.push(StripLoad {
                surface: strip.surface,
                position_m: strip.quarter_chord_m(),
                chord_m: strip.chord_m,
                width_m: strip.width_m,
                circulation_m: g,
                cl,
                c_cl_m: cl * strip.chord_m,
                cd_profile: cd,
            });
        }
        let induced_drag = trefftz_drag_per_q * Q;
        let (body_force, body_moment) = inputs.body_loads;
        moment += body_moment;
        let applied = force + body_force;
        let total = applied
            + inputs.freestream * (induced_drag - near_field_drag)
            + inputs.freestream * self.parasite_drag();
        let loads = self.sensitivity(
            total,
            applied,
            moment,
            [
                induced_drag,
                near_field_drag,
                profile_drag + self.parasite_drag(),
            ],
            inputs,
            None,
        );
        (loads, strips)
    }

    /// Coefficients from dimensional (unit V, ρ) force and moment; with
    /// `derivative = Some((total, d_freestream, d_lift_dir))` the inputs are
    /// derivatives and the direction changes are added.
    fn sensitivity(
        &self,
        total: Vec3,
        applied: Vec3,
        moment: Vec3,
        drags: [f64; 3],
        inputs: &Inputs,
        derivative: Option<(Vec3, Vec3, Vec3)>,
    ) -> Sensitivity {
        let r = &self.lattice.reference;
        let qs = Q * r.area_m2;
        let [induced, near_field, profile] = drags;
        let (cl, cd) = match derivative {
            None => (total.dot(&inputs.lift_dir), total.dot(&inputs.freestream)),
            Some((value, dv, dl)) => (
                total.dot(&inputs.lift_dir) + value.dot(&dl),
                total.dot(&inputs.freestream) + value.dot(&dv),
            ),
        };
        Sensitivity {
            coefficients: Coefficients {
                cl: cl / qs,
                cd: cd / qs,
                cdi: induced / qs,
                cdi_near_field: near_field / qs,
                cd_profile: profile / qs,
                cy: total.y / qs,
                roll: -moment.x / (qs * r.span_m),
                pitch: moment.y / (qs * r.chord_m),
                yaw: -moment.z / (qs * r.span_m),
            },
            force_per_q_m2: total * (1.0 / Q),
            moment_per_q_m3: moment * (1.0 / Q),
            applied_force_per_q_m2: applied * (1.0 / Q),
        }
    }

    fn derivatives(&self, condition: &Condition, inputs: &Inputs, field: &Field) -> Derivatives {
        let (sa, ca) = condition.alpha_rad.sin_cos();
        let (sb, cb) = condition.beta_rad.sin_cos();
        let r = &self.lattice.reference;
        // Body rates turn with α through the stability axes: ∂Ω/∂α.
        let domega_dalpha = {
            let p_s = condition.roll_rate * 2.0 / r.span_m;
            let r_s = condition.yaw_rate * 2.0 / r.span_m;
            let dp_b = -p_s * sa - r_s * ca;
            let dr_b = p_s * ca - r_s * sa;
            Vec3::new(-dp_b, 0.0, -dr_b)
        };
        let base = |v: Vec3, w: Vec3| [v.x, v.y, v.z, w.x, w.y, w.z];
        let dv_alpha = Vec3::new(-sa * cb, 0.0, ca * cb);
        let dv_beta = Vec3::new(-ca * sb, -cb, -sa * sb);
        let dl_alpha = Vec3::new(-ca, 0.0, -sa);
        let two_b = 2.0 / r.span_m;
        let controls = &condition.controls_rad;
        let one = |dbase: [f64; BASE_UNITS], dv: Vec3, dl: Vec3| {
            self.directional(inputs, field, &self.expand(&dbase, controls), dv, dl)
        };
        let alpha = one(base(dv_alpha, domega_dalpha), dv_alpha, dl_alpha);
        let beta = one(base(dv_beta, Vec3::zeros()), dv_beta, Vec3::zeros());
        let roll_rate = one(
            base(Vec3::zeros(), Vec3::new(-ca, 0.0, -sa) * two_b),
            Vec3::zeros(),
            Vec3::zeros(),
        );
        let pitch_rate = one(
            base(Vec3::zeros(), Vec3::new(0.0, 2.0 / r.chord_m, 0.0)),
            Vec3::zeros(),
            Vec3::zeros(),
        );
        let yaw_rate = one(
            base(Vec3::zeros(), Vec3::new(sa, 0.0, -ca) * two_b),
            Vec3::zeros(),
            Vec3::zeros(),
        );
        let base_now: Vec<f64> = inputs.coef[..BASE_UNITS].to_vec();
        let controls = (0..controls.len())
            .map(|c| {
                let mut dcoef = vec![0.0; self.unit_count()];
                let block = (c + 1) * BASE_UNITS;
                dcoef[block..block + BASE_UNITS].copy_from_slice(&base_now);
                self.directional(inputs, field, &dcoef, Vec3::zeros(), Vec3::zeros())
            })
            .collect();
        Derivatives {
            alpha,
            beta,
            roll_rate,
            pitch_rate,
            yaw_rate,
            controls,
        }
    }

    /// Derivative of the loads along `dcoef` (the change of the superposition
    /// vector), with `dv`, `dl` the changes of the freestream and lift directions.
    fn directional(
        &self,
        inputs: &Inputs,
        field: &Field,
        dcoef: &[f64],
        dv: Vec3,
        dl: Vec3,
    ) -> Sensitivity {
        let lattice = &self.lattice;
        let center = self.rotation_center;
        let d = self.field(dcoef);
        let mut force = Vec3::zeros();
        let mut dforce = Vec3::zeros();
        let mut dmoment = Vec3::zeros();
        let mut strip_force = vec![(Vec3::zeros(), Vec3::zeros()); lattice.strips.len()];
        for i in 0..lattice.panel_count() {
            let s = lattice.panels[i].strip;
            if !lattice.strips[s].counts_loads {
                continue;
            }
            let l = self.bound_vectors[i];
            let f = field.velocity[i].cross(&l) * field.gamma[i];
            let df =
                field.velocity[i].cross(&l) * d.gamma[i] + d.velocity[i].cross(&l) * field.gamma[i];
            force += f;
            dforce += df;
            strip_force[s].0 += f;
            strip_force[s].1 += df;
            dmoment += (self.midpoints[i] - center).cross(&df);
        }
        if self.trailing_leg_forces {
            // Bilinear in (Γ, velocity): d(Γ·v × g) = dΓ·v × g + Γ·dv × g.
            let (free, omega) = rates(&inputs.coef);
            let (dfree, domega) = rates(dcoef);
            for i in 0..lattice.panel_count() {
                let (f, _) = self.leg_load(i, field.gamma[i], free, omega);
                let (df_g, dm_g) = self.leg_load(i, d.gamma[i], free, omega);
                let (df_v, dm_v) = self.leg_load(i, field.gamma[i], dfree, domega);
                force += f;
                dforce += df_g + df_v;
                dmoment += dm_g + dm_v;
            }
        }
        let near_field_drag = force.dot(&inputs.freestream);
        let d_near_field_drag = dforce.dot(&inputs.freestream) + force.dot(&dv);
        let mut profile = Vec3::zeros();
        let mut d_profile_drag = 0.0;
        for (s, strip) in lattice.strips.iter().enumerate() {
            if let Some(v) = strip.cd_cl.filter(|_| strip.counts_loads) {
                let (f, df, _) = self.cd_cl_force(
                    &v,
                    strip,
                    strip_force[s].0,
                    &inputs.coef,
                    Some((strip_force[s].1, dcoef)),
                );
                profile += f;
                dforce += df;
                dmoment += (v.point_m - center).cross(&df);
                d_profile_drag += df.dot(&inputs.freestream) + f.dot(&dv);
            }
            let Some(polar) = strip.profile_polar.filter(|_| strip.counts_loads) else {
                continue;
            };
            let cl = 2.0 * field.strip_gamma[s] / strip.chord_m;
            let dcl = 2.0 * d.strip_gamma[s] / strip.chord_m;
            let drag = Q * strip.area_m2 * (polar.cd0 + polar.cd2 * cl * cl);
            let ddrag = Q * strip.area_m2 * 2.0 * polar.cd2 * cl * dcl;
            let point = strip.quarter_chord_m();
            let veff = self.onset_at(point, &inputs.coef);
            let dveff = self.onset_at(point, dcoef);
            let mag = veff.norm();
            let dmag = if mag == 0.0 {
                0.0
            } else {
                veff.dot(&dveff) / mag
            };
            let f = veff * (mag * drag);
            let df = (dveff * mag + veff * dmag) * drag + veff * (mag * ddrag);
            profile += f;
            dforce += df;
            dmoment += (point - center).cross(&df);
            d_profile_drag += df.dot(&inputs.freestream) + f.dot(&dv);
        }
        let induced = self.trefftz_drag_per_q(&field.strip_gamma, &field.strip_gamma) * Q;
        let d_induced = (self.trefftz_drag_per_q(&d.strip_gamma, &field.strip_gamma)
            + self.trefftz_drag_per_q(&field.strip_gamma, &d.strip_gamma))
            * Q;
        // The bodies' force: no part in the near-field or Trefftz drag.
        let (body_force, _) = inputs.body_loads;
        let (d_body_force, d_body_moment) = self
            .bodies
            .loads_derivative(&inputs.coef[..BASE_UNITS], &dcoef[..BASE_UNITS]);
        dmoment += d_body_moment;
        let applied = force + profile + body_force;
        let d_applied = dforce + d_body_force;
        // total = applied + V̂ (D_T − D_nf)
        let parasite = self.parasite_drag();
        let total = applied
            + inputs.freestream * (induced - near_field_drag)
            + inputs.freestream * parasite;
        let d_total = d_applied
            + inputs.freestream * (d_induced - d_near_field_drag)
            + dv * (induced - near_field_drag + parasite);
        self.sensitivity(
            d_total,
            d_applied,
            dmoment,
            [d_induced, d_near_field_drag, d_profile_drag],
            inputs,
            Some((total, dv, dl)),
        )
    }
}

/// The freestream and body rate of a superposition vector (its base block).
fn rates(coef: &[f64]) -> (Vec3, Vec3) {
    (
        Vec3::new(coef[0], coef[1], coef[2]),
        Vec3::new(coef[3], coef[4], coef[5]),
    )
}

impl Derivatives {
    /// Neutral point x (geometry axes, m): where Cm no longer changes with α.
    pub fn neutral_point_x_m(&self, reference_x_m: f64, reference_chord_m: f64) -> f64 {
        let a = &self.alpha.coefficients;
        reference_x_m - reference_chord_m * a.pitch / a.cl
    }
}
