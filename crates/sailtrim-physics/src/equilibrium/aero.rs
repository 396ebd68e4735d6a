//! The sail's aerodynamics as the equilibrium sees them: loads in geometry
//! axes per unit dynamic pressure at an (α, β, δe), about the centre of mass,
//! from the vortex lattice or from a caller's table of derivatives (in
//! AVL's stability axes by default, as its `ST` listing gives them: see
//! [`super::avl_st`]).
//!
//! α and β are those of the lattice (AVL's conventions, geometry axes): α > 0
//! gives positive lift along the wing normal +z for a positively cambered
//! wing.

use std::sync::Arc;

use super::input::{Input, InvalidInput, Issues};
use crate::geometry::mesh::Lattice;
use crate::vector::Vec3;
use crate::vlm::{Condition, VlmError, VlmSystem};

/// Loads at one flow state, per unit dynamic pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroLoads {
    /// Total force / q, m², geometry axes.
    pub force_per_q_m2: Vec3,
    /// Moment about the centre of mass / q, m³, geometry axes.
    pub moment_cm_per_q_m3: Vec3,
    pub cl: f64,
    pub cd: f64,
    pub cy: f64,
    /// Largest and smallest section lift coefficient (the VLM's strips;
    /// the derivative model has none and reports CL for both).
    pub max_section_cl: f64,
    pub min_section_cl: f64,
}

/// The axes a [`DerivativeModel`]'s drag and its roll and yaw moments are
/// given in. Lift is along `(−sin α, 0, cos α)` (geometry axes) and the side
/// force along +y in both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DerivativeAxes {
    /// Stability axes, as AVL's stability-derivative output (`ST`: CLa, Cl'…,
    /// Cn'…) and the thesis's eq 4.23: x along the flow's projection on the
    /// sail's plane of symmetry, z down. Drag acts along stability x (aft,
    /// `(cos α, 0, sin α)` in geometry axes) and the side force is the whole
    /// y-force; Cl and Cn are Cl' and Cn', turned into body axes at each α
    /// (`Cl = Cl'·cos α − Cn'·sin α`, `Cn = Cl'·sin α + Cn'·cos α`).
    #[default]
    Stability,
    /// Body axes (AVL's: x forward along the chord, y right, z down) for the
    /// roll and yaw moments; the drag acts along the flow and CY is the whole
    /// y-force (the side term makes up what the drag adds along y).
    Body,
}

/// A caller's aerodynamic model: thesis eqs 4.19–4.26 with the elevator
/// drag even in δe (§9), plus the side-force and lift terms a one-sided sail
/// has (`cy0`, `cy_alpha`, `cl_beta`, as AVL's ST output gives them):
///
/// ```text
/// CL = cl0 + cl_alpha·α + cl_beta·β + cl_de·δe
/// CD = cd0 + k·CL² + cd_de2·δe²
/// CY = cy0 + cy_alpha·α + cy_beta·β + cy_de·δe
/// Cl = roll0 + roll_alpha·α + roll_beta·β + roll_de·δe     (Cm, Cn alike)
/// ```
///
/// Coefficients per radian, normalised by `q·S`, `q·S·b` (roll, yaw) and
/// `q·S·c` (pitch), signs as AVL's (Cl > 0 right wing down, Cm > 0 nose up,
/// Cn > 0 nose right), in the [`axes`](DerivativeModel::axes) chosen. The
/// moments are about `moment_reference_m` and the loads move them to
/// `center_of_mass_m` with the model's force; both zero (the default) means
/// moments about the centre of mass. Points in geometry axes, m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DerivativeModel {
    pub area_m2: f64,
    pub chord_m: f64,
    pub span_m: f64,
    /// Axes of the drag and of the roll and yaw moments; stability by default.
    pub axes: DerivativeAxes,
    /// Point the moments are about (AVL's Xref, Yref, Zref), m.
    pub moment_reference_m: Vec3,
    /// The sail's centre of mass, m: where the loads are reported.
    pub center_of_mass_m: Vec3,
    pub cl0: f64,
    pub cl_alpha: f64,
    pub cl_beta: f64,
    pub cl_de: f64,
    pub cd0: f64,
    /// Induced-drag factor: CD ∋ k·CL².
    pub k: f64,
    /// Elevator drag: CD ∋ cd_de2·δe².
    pub cd_de2: f64,
    pub cy0: f64,
    pub cy_alpha: f64,
    pub cy_beta: f64,
    pub cy_de: f64,
    pub roll0: f64,
    pub roll_alpha: f64,
    pub roll_beta: f64,
    pub roll_de: f64,
    pub pitch0: f64,
    pub pitch_alpha: f64,
    pub pitch_beta: f64,
    pub pitch_de: f64,
    pub yaw0: f64,
    pub yaw_alpha: f64,
    pub yaw_beta: f64,
    pub yaw_de: f64,
}

/// The vortex lattice with the elevator and the centre of mass picked out.
#[derive(Debug, Clone)]
pub struct LatticeAero {
    /// Shared: a sweep over anything but the geometry reuses one factorization.
    pub system: Arc<VlmSystem>,
    /// Index of the control that the equilibrium moves (the elevator).
    pub elevator: Option<usize>,
    /// Fixed deflections of every control (the elevator's entry is replaced).
    pub fixed_controls_rad: Vec<f64>,
    /// Centre of mass, geometry axes, m.
    pub center_of_mass_m: Vec3,
}

/// Which aerodynamics the equilibrium uses.
// One per problem and copied rarely: boxing the derivatives would only
// change every caller that builds one.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum SailAero {
    Lattice(Box<LatticeAero>),
    Derivatives(DerivativeModel),
}

impl SailAero {
    /// Reference area, chord, span.
    pub fn reference(&self) -> (f64, f64, f64) {
        match self {
            SailAero::Lattice(l) => {
                let r = &l.system.lattice().reference;
                (r.area_m2, r.chord_m, r.span_m)
            }
            SailAero::Derivatives(d) => (d.area_m2, d.chord_m, d.span_m),
        }
    }

    pub fn has_elevator(&self) -> bool {
        match self {
            SailAero::Lattice(l) => l.elevator.is_some(),
            SailAero::Derivatives(d) => d.cl_de != 0.0 || d.pitch_de != 0.0,
        }
    }

    pub fn lattice(&self) -> Option<&Lattice> {
        match self {
            SailAero::Lattice(l) => Some(l.system.lattice()),
            SailAero::Derivatives(_) => None,
        }
    }

    /// Loads at (α, β, δe).
    pub fn loads(
        &self,
        alpha_rad: f64,
        beta_rad: f64,
        elevator_rad: f64,
    ) -> Result<AeroLoads, VlmError> {
        match self {
            SailAero::Lattice(l) => l.loads(alpha_rad, beta_rad, elevator_rad),
            SailAero::Derivatives(d) => Ok(d.loads(alpha_rad, beta_rad, elevator_rad)),
        }
    }
}

/// Largest fixed deflection of a control, rad (45°).
pub const MAX_CONTROL_DEFLECTION_RAD: f64 = std::f64::consts::FRAC_PI_4;

impl LatticeAero {
    /// The lattice of `system` flown with the control named `elevator` as
    /// the equilibrium's elevator (`required`: the geometry must have it;
    /// otherwise a sail without it trims itself) and the other controls held
    /// at `fixed_rad` (by name).
    pub fn new(
        system: Arc<VlmSystem>,
        elevator: &str,
        required: bool,
        fixed_rad: &std::collections::BTreeMap<String, f64>,
        center_of_mass_m: Vec3,
    ) -> Result<LatticeAero, InvalidInput> {
        let controls = &system.lattice().controls;
        let mut fixed = vec![0.0; controls.len()];
        let mut issues = Issues::default();
        for (name, &rad) in fixed_rad {
            let input = Input::SailFixedControl(name.clone());
            match controls.iter().position(|n| n == name) {
                Some(_) if name == elevator => issues.push(
                    input,
                    "the elevator is set by the equilibrium; fix only the other controls",
                ),
                Some(i) if rad.is_finite() && rad.abs() <= MAX_CONTROL_DEFLECTION_RAD => {
                    fixed[i] = rad
                }
                Some(_) => issues.push(input, "must be within ±45°"),
                None => issues.push(input, format!("no control named \"{name}\"")),
            }
        }
        let elevator_index = controls.iter().position(|n| n == elevator);
        if elevator_index.is_none() && required {
            issues.push(
                Input::SailElevatorControl,
                format!("no control named \"{elevator}\" in the geometry"),
            );
        }
        issues.finish()?;
        Ok(LatticeAero {
            system,
            elevator: elevator_index,
            fixed_controls_rad: fixed,
            center_of_mass_m,
        })
    }

    pub fn condition(&self, alpha_rad: f64, beta_rad: f64, elevator_rad: f64) -> Condition {
        let mut controls = self.fixed_controls_rad.clone();
        if let Some(e) = self.elevator {
            controls[e] = elevator_rad;
        }
        Condition {
            alpha_rad,
            beta_rad,
            controls_rad: controls,
            ..Condition::default()
        }
    }

    fn loads(
        &self,
        alpha_rad: f64,
        beta_rad: f64,
        elevator_rad: f64,
    ) -> Result<AeroLoads, VlmError> {
        let r = self
            .system
            .evaluate(&self.condition(alpha_rad, beta_rad, elevator_rad))?;
        let reference = self.system.lattice().reference.point_m;
        let l = &r.loads;
        // Move the moment from the lattice reference point to the CM.
        let moment = l.moment_per_q_m3
            + (reference - self.center_of_mass_m).cross(&l.applied_force_per_q_m2);
        let (min_section_cl, max_section_cl) = r
            .strips
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.cl), hi.max(s.cl))
            });
        Ok(AeroLoads {
            force_per_q_m2: l.force_per_q_m2,
            moment_cm_per_q_m3: moment,
            cl: l.coefficients.cl,
            cd: l.coefficients.cd,
            cy: l.coefficients.cy,
            max_section_cl,
            min_section_cl,
        })
    }
}

impl DerivativeModel {
    /// Loads at (α, β, δe), moments about the centre of mass.
    pub fn loads(&self, a: f64, b: f64, de: f64) -> AeroLoads {
        let cl = self.cl0 + self.cl_alpha * a + self.cl_beta * b + self.cl_de * de;
        let cd = self.cd0 + self.k * cl * cl + self.cd_de2 * de * de;
        let cy = self.cy0 + self.cy_alpha * a + self.cy_beta * b + self.cy_de * de;
        let roll = self.roll0 + self.roll_alpha * a + self.roll_beta * b + self.roll_de * de;
        let pitch = self.pitch0 + self.pitch_alpha * a + self.pitch_beta * b + self.pitch_de * de;
        let yaw = self.yaw0 + self.yaw_alpha * a + self.yaw_beta * b + self.yaw_de * de;
        let (sa, ca) = a.sin_cos();
        let lift = Vec3::new(-sa, 0.0, ca);
        let (force, roll_body, yaw_body) = match self.axes {
            DerivativeAxes::Stability => {
                // Drag along stability x (aft), moments turned from the
                // stability axes into the body axes at this α.
                let drag = Vec3::new(ca, 0.0, sa);
                (
                    lift * cl + drag * cd + Vec3::y() * cy,
                    roll * ca - yaw * sa,
                    roll * sa + yaw * ca,
                )
            }
            DerivativeAxes::Body => {
                let (sb, cb) = b.sin_cos();
                let v = Vec3::new(ca * cb, -sb, sa * cb);
                // CY is the whole y-force: the side term makes up what drag adds along y.
                let side = cy + cd * sb;
                (lift * cl + v * cd + Vec3::y() * side, roll, yaw)
            }
        };
        let s = self.area_m2;
        let force = force * s;
        // AVL's body axes (x forward, z down) to geometry axes (x aft, z up).
        let moment = Vec3::new(
            -roll_body * self.span_m,
            pitch * self.chord_m,
            -yaw_body * self.span_m,
        ) * s
            + (self.moment_reference_m - self.center_of_mass_m).cross(&force);
        AeroLoads {
            force_per_q_m2: force,
            moment_cm_per_q_m3: moment,
            cl,
            cd,
            cy,
            max_section_cl: cl,
            min_section_cl: cl,
        }
    }

    /// Spanwise offset (m, geometry y) from the centre of mass of the line
    /// of action of the force's part across the span (its x and z
    /// components) at (α, β, δe): the spanwise centre of pressure that the
    /// model's own roll and yaw moments imply. A force `F⊥ = (Fx, 0, Fz)`
    /// through `y·ŷ` has the moment `y·(Fz, 0, −Fx)` about the centre of
    /// mass's spanwise line; `None` without such a force.
    pub fn centre_of_pressure_offset_m(&self, a: f64, b: f64, de: f64) -> Option<f64> {
        let l = self.loads(a, b, de);
        spanwise_arm(l.force_per_q_m2, l.moment_cm_per_q_m3)
    }

    /// As [`centre_of_pressure_offset_m`](Self::centre_of_pressure_offset_m)
    /// for the lift that α adds: the change of the loads from α = 0 to
    /// 0.1 rad at β = δe = 0, independent of the model's zero-lift terms
    /// (and, for a linear model in stability axes, of α). `None` when α adds
    /// no force across the span.
    pub fn lift_increment_offset_m(&self) -> Option<f64> {
        let (l0, l1) = (self.loads(0.0, 0.0, 0.0), self.loads(0.1, 0.0, 0.0));
        spanwise_arm(
            l1.force_per_q_m2 - l0.force_per_q_m2,
            l1.moment_cm_per_q_m3 - l0.moment_cm_per_q_m3,
        )
    }
}

/// Spanwise arm `y` from the point about which the force `f` has the moment
/// `m`: the least-squares `y` of `m ≈ y·ŷ × f⊥` with `f⊥ = (fx, 0, fz)`.
fn spanwise_arm(f: Vec3, m: Vec3) -> Option<f64> {
    let across = f.x * f.x + f.z * f.z;
    (across > 1e-300 && across.is_finite()).then(|| (m.x * f.z - m.z * f.x) / across)
}
