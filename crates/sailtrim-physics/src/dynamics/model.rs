//! The equations of motion of balloon + tether + sail, and of the sail alone
//! in free flight: the states, the tether constraint and the right-hand side
//! `ẋ = f(t, x)` that both the linearization and the simulation use.
//!
//! # Frame
//! East–north–up axes translating with the balloon's equilibrium ground
//! velocity `V₀` (winds that vary only with altitude make this frame
//! inertial). Positions are offsets from the balloon's trim position, except
//! the vertical component, which is the geometric altitude.
//!
//! # Tethered states (16; 18 with a cable)
//! | index | state | unit |
//! |---|---|---|
//! | 0–2 | balloon position east, north, altitude offset | m |
//! | 3–5 | balloon velocity east, north, up (relative to `V₀`) | m/s |
//! | 6–7 | tether angles `θa` (towards downwind), `θc` (towards the right of the wind) | rad |
//! | 8–9 | their rates | rad/s |
//! | 10–12 | sail attitude `φ`: `E[c]F = E[c]F₀·exp([φ]×)`, body axes F | rad |
//! | 13–15 | sail angular velocity ω, body axes F (x forward, y up the span, z normal) | rad/s |
//!
//! The tether direction (balloon → attachment) is the gnomonic chart about
//! its trim direction `û₀`: `û = (û₀ + θa·êa + θc·êc)/|…|`, with `êa` the
//! wind direction at the balloon made normal to `û₀` and `êc = û₀ × êa`. The
//! attachment is at `r_B + ℓ·û`, the CM at `r_T − E[c]F·a` (a: CM → tether
//! point, body axes).
//!
//! # Constraint: minimal coordinates, tension as the multiplier
//! The state holds only the two tether angles, so the line is inextensible
//! by construction: there is no constraint drift in a simulation and no
//! spurious eigenvalue in the linearization (an axial spring would add a
//! fast, stiff pair; a redundant state with a multiplier would add a zero
//! pair). The accelerations, though, are found the Newton–Euler way with the
//! tension λ as a Lagrange multiplier: every body's acceleration is affine in
//! λ, and the acceleration-level constraint `û·(a_T − a_B) + ℓ·|û̇|² = 0`
//! fixes it. This avoids differentiating a mass matrix in the angles and
//! gives the tension as an output.
//!
//! # Forces
//! - Sail: weight `m·g(h)`, quasi-steady aerodynamics at the air velocity of
//!   the lattice's reference point (the point its rate solutions turn about)
//!   with the wind and density at the CM altitude, body rates as AVL's
//!   stability-axis `p̂, q̂, r̂`, elevator fixed; the tether's pull `−λ·û` at
//!   the attachment.
//! - Balloon: net buoyancy `(ρ(h)·V − m_B)·g(h)`, drag `−K(h)·|v_r|·v_r` on the
//!   3-D velocity relative to the local wind, the tether's pull `λ·û`, and
//!   inertia `m_B + C_a·ρ(h_B₀)·V` (added mass of a sphere, C_a = ½, at the
//!   trim altitude).
//! - A cable with mass or drag: its quasi-static end-force law
//!   ([`super::cable::CableLaw`], the steady line's end forces as affine
//!   functions of its chord and the attachment's altitude). The chord's
//!   length is then free (states 16–17: its stretch from the trim length and
//!   the rate), the tension is no multiplier, and both bodies feel the law's
//!   forces directly.
//!
//! # Free-flight states (12)
//! CM position (east, north, altitude offset), CM velocity, attitude φ and ω
//! as above; a constant body-axis force and moment cancel the trim's
//! residual (AVL's eigenmode analysis drops it: thrust = drag).

use nalgebra::{DVector, Matrix3};

use super::{Chart, DynamicsError};
use crate::atmosphere::{GravityModel, us76};
use crate::equilibrium::SailAero;
use crate::frames::{Rotation, geometry_to_body};
use crate::vector::{Vec2, Vec3};
use crate::wind::WindProfile;

/// Rate derivatives for the derivative aerodynamic model (which has none of
/// its own), per unit `p̂ = p·b/2V`, `q̂ = q·c/2V`, `r̂ = r·b/2V` of
/// stability-axis rates, in the derivative model's coefficient conventions.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RateDerivatives {
    pub cl_p: f64,
    pub cl_q: f64,
    pub cl_r: f64,
    pub cy_p: f64,
    pub cy_q: f64,
    pub cy_r: f64,
    pub roll_p: f64,
    pub roll_q: f64,
    pub roll_r: f64,
    pub pitch_p: f64,
    pub pitch_q: f64,
    pub pitch_r: f64,
    pub yaw_p: f64,
    pub yaw_q: f64,
    pub yaw_r: f64,
}

/// Which forces the model includes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceSwitches {
    pub aerodynamics: bool,
    pub balloon_drag: bool,
    /// Near-field (Kutta–Joukowski) drag instead of the Trefftz plane's, as
    /// AVL's eigenmode analysis uses.
    pub near_field_forces: bool,
}

/// What the sail is and where it is.
#[derive(Debug, Clone)]
pub(crate) struct SailRigidBody {
    pub mass_kg: f64,
    pub inertia_body: Matrix3<f64>,
    pub inertia_body_inv: Matrix3<f64>,
    /// CM → tether point, body axes F, m.
    pub arm_body_m: Vec3,
    /// CM → lattice reference point (where the rates turn), body axes, m.
    pub reference_arm_body_m: Vec3,
    pub center_of_mass_m: Vec3,
}

/// The balloon as the dynamics sees it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BalloonBody {
    pub mass_kg: f64,
    /// Mass plus added mass, kg.
    pub inertial_mass_kg: f64,
    pub volume_m3: f64,
    pub drag_coefficient: f64,
}

#[derive(Debug, Clone)]
pub(crate) struct Tether {
    pub length_m: f64,
    /// `None`: the balloon is held fixed (pendulum checks).
    pub balloon: Option<BalloonBody>,
    pub balloon_altitude_m: f64,
    pub direction0: Vec3,
    pub along_wind: Vec3,
    pub across_wind: Vec3,
    /// A line with mass or drag: its end forces from the chord (then the
    /// chord's length is a state); `None` for the straight line.
    pub cable: Option<Box<super::cable::CableLaw>>,
}

#[derive(Debug, Clone)]
pub(crate) struct FreeFlight {
    pub altitude_m: f64,
    pub force_body_n: Vec3,
    pub moment_body_nm: Vec3,
}

#[derive(Debug, Clone)]
pub(crate) enum Configuration {
    Tethered(Tether),
    Free(FreeFlight),
}

/// Density and gravity: the standard atmosphere, or held constant (as AVL
/// assumes) for the free-flight comparison.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Air {
    Standard(GravityModel),
    Constant {
        density_kg_m3: f64,
        gravity_mps2: f64,
    },
}

/// The whole model.
#[derive(Debug, Clone)]
pub(crate) struct Model<'a> {
    pub aero: &'a SailAero,
    pub rates: RateDerivatives,
    pub sail: SailRigidBody,
    pub wind: Option<&'a WindProfile>,
    pub air: Air,
    pub elevator_rad: f64,
    pub switches: ForceSwitches,
    pub frame_velocity_mps: Vec2,
    pub body_to_enu0: Rotation,
    pub config: Configuration,
}

/// Quantities a simulation reports besides the state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub airspeed_mps: f64,
    pub dynamic_pressure_pa: f64,
    /// Tether tension λ, N (0 in free flight).
    pub tension_n: f64,
    pub sail_altitude_m: f64,
    /// Balloon altitude, m (the CM's in free flight).
    pub balloon_altitude_m: f64,
    /// Sail CM position (east, north offsets, altitude), m.
    pub sail_position_m: Vec3,
}

/// The tethered states: the first 16 for the straight line; a line with
/// mass or drag adds its chord's stretch from the trim length and its rate.
pub(crate) const TETHERED_STATES: [(&str, &str); 18] = [
    ("balloon_east", "m"),
    ("balloon_north", "m"),
    ("balloon_altitude_offset", "m"),
    ("balloon_velocity_east", "m/s"),
    ("balloon_velocity_north", "m/s"),
    ("balloon_velocity_up", "m/s"),
    ("tether_angle_downwind", "rad"),
    ("tether_angle_cross_wind", "rad"),
    ("tether_rate_downwind", "rad/s"),
    ("tether_rate_cross_wind", "rad/s"),
    ("sail_rotation_chord_x", "rad"),
    ("sail_rotation_span_y", "rad"),
    ("sail_rotation_normal_z", "rad"),
    ("sail_rate_chord_x", "rad/s"),
    ("sail_rate_span_y", "rad/s"),
    ("sail_rate_normal_z", "rad/s"),
    ("cable_chord_stretch", "m"),
    ("cable_chord_stretch_rate", "m/s"),
];

pub(crate) const FREE_STATES: [(&str, &str); 12] = [
    ("sail_east", "m"),
    ("sail_north", "m"),
    ("sail_altitude_offset", "m"),
    ("sail_velocity_east", "m/s"),
    ("sail_velocity_north", "m/s"),
    ("sail_velocity_up", "m/s"),
    ("sail_rotation_chord_x", "rad"),
    ("sail_rotation_span_y", "rad"),
    ("sail_rotation_normal_z", "rad"),
    ("sail_rate_chord_x", "rad/s"),
    ("sail_rate_span_y", "rad/s"),
    ("sail_rate_normal_z", "rad/s"),
];

/// The kinematics of one state of the tethered system.
pub(crate) struct TetherKinematics {
    pub balloon_position: Vec3,
    pub balloon_velocity: Vec3,
    pub direction: Vec3,
    pub direction_rate: Vec3,
    /// Chord length balloon → attachment and its rate.
    pub length_m: f64,
    pub length_rate_mps: f64,
    pub tether_point: Vec3,
    pub body_to_enu: Rotation,
    pub omega: Vec3,
    pub cm_position: Vec3,
    pub cm_velocity: Vec3,
}

/// Loads on the sail at one state.
struct SailLoads {
    force_enu_n: Vec3,
    moment_body_nm: Vec3,
    outputs: Outputs,
}

fn v3(x: &DVector<f64>, i: usize) -> Vec3 {
    Vec3::new(x[i], x[i + 1], x[i + 2])
}

/// `J_r(φ)⁻¹`: maps the body rate to the rate of the rotation vector of
/// `R₀·exp([φ]×)` (the right Jacobian of SO(3)).
fn inverse_right_jacobian(phi: Vec3) -> Matrix3<f64> {
    let t = phi.norm();
    let k = phi.cross_matrix();
    let c = if t < 1e-4 {
        1.0 / 12.0 + t * t / 720.0
    } else {
        1.0 / (t * t) - (1.0 + t.cos()) / (2.0 * t * t.sin())
    };
    Matrix3::identity() + k * 0.5 + k * k * c
}

impl Model<'_> {
    pub fn state_count(&self) -> usize {
        match &self.config {
            Configuration::Tethered(t) if t.cable.is_some() => 18,
            Configuration::Tethered(_) => 16,
            Configuration::Free(_) => 12,
        }
    }

    pub fn state_names(&self) -> &'static [(&'static str, &'static str)] {
        match &self.config {
            Configuration::Tethered(t) if t.cable.is_some() => &TETHERED_STATES,
            Configuration::Tethered(_) => &TETHERED_STATES[..16],
            Configuration::Free(_) => &FREE_STATES,
        }
    }

    /// Density and gravity at `h`.
    fn air_at(&self, h: f64) -> Result<(f64, f64), DynamicsError> {
        match self.air {
            Air::Standard(g) => Ok((us76(h)?.density_kg_m3, g.gravity_mps2(h))),
            Air::Constant {
                density_kg_m3,
                gravity_mps2,
            } => Ok((density_kg_m3, gravity_mps2)),
        }
    }

    /// Wind at `h` plus the gust, east–north–up, m/s.
    fn wind_at(&self, h: f64, gust: Vec3) -> Vec3 {
        let w = self.wind.map_or(Vec2::zeros(), |p| p.at(h).velocity_mps);
        Vec3::new(w.x, w.y, 0.0) + gust
    }

    fn frame_velocity(&self) -> Vec3 {
        Vec3::new(self.frame_velocity_mps.x, self.frame_velocity_mps.y, 0.0)
    }

    /// Aerodynamic and gravity loads on the sail.
    fn sail_loads(
        &self,
        cm_position: Vec3,
        cm_velocity: Vec3,
        body_to_enu: &Rotation,
        omega: Vec3,
        gust: Vec3,
    ) -> Result<SailLoads, DynamicsError> {
        let h = cm_position.z;
        let (rho, g) = self.air_at(h)?;
        let weight = Vec3::new(0.0, 0.0, -self.sail.mass_kg * g);
        let reference_velocity =
            cm_velocity + body_to_enu * omega.cross(&self.sail.reference_arm_body_m);
        let air_relative = self.frame_velocity() + reference_velocity - self.wind_at(h, gust);
        let v_body = body_to_enu.inverse() * air_relative;
        let speed = v_body.norm();
        let mut outputs = Outputs {
            sail_altitude_m: h,
            sail_position_m: cm_position,
            airspeed_mps: speed,
            ..Outputs::default()
        };
        if !self.switches.aerodynamics {
            return Ok(SailLoads {
                force_enu_n: weight,
                moment_body_nm: Vec3::zeros(),
                outputs,
            });
        }
        if speed < 1e-6 {
            return Err(DynamicsError::NoAirspeed);
        }
        let air_g = geometry_to_body(-v_body);
        let alpha = air_g.z.atan2(air_g.x);
        let beta = (-air_g.y / speed).clamp(-1.0, 1.0).asin();
        let q = 0.5 * rho * speed * speed;
        let (_, chord, span) = self.aero.reference();
        // Body rates in AVL's body axes (x forward, y right, z down) from
        // geometry axes (x aft, y right, z up), then stability axes.
        let w_g = geometry_to_body(omega);
        let (p_b, q_b, r_b) = (-w_g.x, w_g.y, -w_g.z);
        let (sa, ca) = alpha.sin_cos();
        let p_s = p_b * ca + r_b * sa;
        let r_s = -p_b * sa + r_b * ca;
        let rates = [
            p_s * span / (2.0 * speed),
            q_b * chord / (2.0 * speed),
            r_s * span / (2.0 * speed),
        ];
        let (force_g, moment_g) = self.aero_per_q(alpha, beta, rates)?;
        outputs.alpha_rad = alpha;
        outputs.beta_rad = beta;
        outputs.dynamic_pressure_pa = q;
        // The header parasite drag (AVL's CDp), as AVL's eigenmode analysis
        // applies it (aero.f AERO with XYZREF at the CG, amode.f): along the
        // air velocity at the centre of mass, with no moment about it.
        let air_cm = self.frame_velocity() + cm_velocity - self.wind_at(h, gust);
        let parasite = -air_cm * (0.5 * rho * air_cm.norm() * self.parasite_area_m2());
        Ok(SailLoads {
            force_enu_n: weight + parasite + body_to_enu * (geometry_to_body(force_g) * q),
            moment_body_nm: geometry_to_body(moment_g) * q,
            outputs,
        })
    }

    /// `S·CDp` of the lattice's header parasite drag, m² (0 for the
    /// derivative model, whose coefficients hold their own drag).
    fn parasite_area_m2(&self) -> f64 {
        match self.aero {
            SailAero::Lattice(l) => {
                let r = &l.system.lattice().reference;
                r.area_m2 * r.cd_parasite
            }
            SailAero::Derivatives(_) => 0.0,
        }
    }

    /// Force and moment about the CM per unit q, geometry axes, at (α, β)
    /// and the normalised stability-axis rates.
    fn aero_per_q(
        &self,
        alpha: f64,
        beta: f64,
        rates: [f64; 3],
    ) -> Result<(Vec3, Vec3), DynamicsError> {
        match self.aero {
            SailAero::Lattice(l) => {
                let mut c = l.condition(alpha, beta, self.elevator_rad);
                c.roll_rate = rates[0];
                c.pitch_rate = rates[1];
                c.yaw_rate = rates[2];
                let r = l.system.evaluate(&c)?;
                let reference = l.system.lattice().reference.point_m;
                let loads = &r.loads;
                let moment = loads.moment_per_q_m3
                    + (reference - self.sail.center_of_mass_m).cross(&loads.applied_force_per_q_m2);
                // Without the parasite drag, which `sail_loads` adds at the
                // centre of mass (the lattice adds it along the freestream
                // at its reference point).
                let force = if self.switches.near_field_forces {
                    loads.applied_force_per_q_m2
                } else {
                    let (sa, ca) = alpha.sin_cos();
                    let (sb, cb) = beta.sin_cos();
                    let freestream = Vec3::new(ca * cb, -sb, sa * cb);
                    loads.force_per_q_m2 - freestream * self.parasite_area_m2()
                };
                Ok((force, moment))
            }
            SailAero::Derivatives(d) => {
                let l = self.aero.loads(alpha, beta, self.elevator_rad)?;
                let k = &self.rates;
                let [p, q, r] = rates;
                let dcl = k.cl_p * p + k.cl_q * q + k.cl_r * r;
                let dcy = k.cy_p * p + k.cy_q * q + k.cy_r * r;
                let droll = k.roll_p * p + k.roll_q * q + k.roll_r * r;
                let dpitch = k.pitch_p * p + k.pitch_q * q + k.pitch_r * r;
                let dyaw = k.yaw_p * p + k.yaw_q * q + k.yaw_r * r;
                let (sa, ca) = alpha.sin_cos();
                let lift = Vec3::new(-sa, 0.0, ca);
                let s = d.area_m2;
                let force = l.force_per_q_m2 + (lift * dcl + Vec3::y() * dcy) * s;
                let moment = l.moment_cm_per_q_m3
                    + Vec3::new(-droll * d.span_m, dpitch * d.chord_m, -dyaw * d.span_m) * s;
                Ok((force, moment))
            }
        }
    }

    /// Positions and velocities of the tethered system at `x`.
    pub fn tether_kinematics(
        &self,
        tether: &Tether,
        x: &DVector<f64>,
    ) -> Result<TetherKinematics, DynamicsError> {
        let rb = Vec3::new(x[0], x[1], tether.balloon_altitude_m + x[2]);
        let vb = v3(x, 3);
        let s = tether.direction0 + tether.along_wind * x[6] + tether.across_wind * x[7];
        let n = s.norm();
        let u = s / n;
        if u.dot(&tether.direction0) < 0.05 {
            return Err(DynamicsError::left_chart(Chart::TetherSwung));
        }
        let sd = tether.along_wind * x[8] + tether.across_wind * x[9];
        let ud = (sd - u * u.dot(&sd)) / n;
        let phi = v3(x, 10);
        if phi.norm() > 3.0 {
            return Err(DynamicsError::left_chart(Chart::SailTurned));
        }
        let r = self.body_to_enu0 * Rotation::new(phi);
        let omega = v3(x, 13);
        let (ell, ell_dot) = match tether.cable {
            Some(_) => (tether.length_m + x[16], x[17]),
            None => (tether.length_m, 0.0),
        };
        if ell < 0.5 * tether.length_m {
            return Err(DynamicsError::left_chart(Chart::ChordShortened));
        }
        let rt = rb + u * ell;
        let vt = vb + ud * ell + u * ell_dot;
        let a = self.sail.arm_body_m;
        Ok(TetherKinematics {
            balloon_position: rb,
            balloon_velocity: vb,
            direction: u,
            direction_rate: ud,
            length_m: ell,
            length_rate_mps: ell_dot,
            tether_point: rt,
            cm_position: rt - r * a,
            cm_velocity: vt - r * omega.cross(&a),
            body_to_enu: r,
            omega,
        })
    }

    /// `ẋ = f(x)` with a uniform gust `gust` (east–north–up, m/s) added to
    /// the wind, and the outputs at `x`.
    pub fn derivative(
        &self,
        x: &DVector<f64>,
        gust: Vec3,
    ) -> Result<(DVector<f64>, Outputs), DynamicsError> {
        if x.iter().any(|v| !v.is_finite()) {
            return Err(DynamicsError::left_chart(Chart::NotFinite));
        }
        match &self.config {
            Configuration::Tethered(t) => self.tethered(t, x, gust),
            Configuration::Free(f) => self.free(f, x, gust),
        }
    }

    fn tethered(
        &self,
        t: &Tether,
        x: &DVector<f64>,
        gust: Vec3,
    ) -> Result<(DVector<f64>, Outputs), DynamicsError> {
        let k = self.tether_kinematics(t, x)?;
        let r = &k.body_to_enu;
        let u = k.direction;
        let a = self.sail.arm_body_m;
        let w = k.omega;
        let loads = self.sail_loads(k.cm_position, k.cm_velocity, r, w, gust)?;
        let m = self.sail.mass_kg;
        let inv_i = &self.sail.inertia_body_inv;
        // A cable's end forces follow from its chord (attachment → balloon).
        let (line_on_sail, line_on_balloon) = match &t.cable {
            Some(law) => law.forces(-u * k.length_m, k.tether_point.z),
            None => (Vec3::zeros(), Vec3::zeros()),
        };
        let f_s = loads.force_enu_n + line_on_sail;
        let m_s = loads.moment_body_nm + a.cross(&(r.inverse() * line_on_sail))
            - w.cross(&(self.sail.inertia_body * w));
        // Accelerations affine in the tension λ: value + λ·slope.
        let wdot0 = inv_i * m_s;
        let wdot1 = inv_i * a.cross(&(r.inverse() * -u));
        let centripetal = r * w.cross(&w.cross(&a));
        let at0 = f_s / m + r * wdot0.cross(&a) + centripetal;
        let at1 = -u / m + r * wdot1.cross(&a);
        let (ab0, ab1) = match t.balloon {
            Some(b) => {
                let h = k.balloon_position.z;
                let (rho, g) = self.air_at(h)?;
                let mut f = Vec3::new(0.0, 0.0, (rho * b.volume_m3 - b.mass_kg) * g);
                if self.switches.balloon_drag {
                    let radius = (3.0 * b.volume_m3 / (4.0 * std::f64::consts::PI)).cbrt();
                    let kd =
                        0.5 * std::f64::consts::PI * b.drag_coefficient * rho * radius * radius;
                    let vr = self.frame_velocity() + k.balloon_velocity - self.wind_at(h, gust);
                    f -= vr * (kd * vr.norm());
                }
                f += line_on_balloon;
                (f / b.inertial_mass_kg, u / b.inertial_mass_kg)
            }
            None => (Vec3::zeros(), Vec3::zeros()),
        };
        let ell = k.length_m;
        let ud2 = k.direction_rate.norm_squared();
        let (ab, wdot, at, lambda, ell_dd) = if t.cable.is_some() {
            // No constraint: the chord's length moves with the line's stiffness.
            let ell_dd = u.dot(&(at0 - ab0)) + ell * ud2;
            (ab0, wdot0, at0, -u.dot(&line_on_sail), ell_dd)
        } else {
            // Accelerations affine in the tension λ: the inextensible line.
            let c0 = u.dot(&(at0 - ab0)) + ell * ud2;
            let c1 = u.dot(&(at1 - ab1));
            let lambda = -c0 / c1;
            (
                ab0 + ab1 * lambda,
                wdot0 + wdot1 * lambda,
                at0 + at1 * lambda,
                lambda,
                0.0,
            )
        };
        let udd = (at - ab - u * ell_dd - k.direction_rate * (2.0 * k.length_rate_mps)) / ell;
        // θ = (ê·û)/(û₀·û) and its time derivatives.
        let u0 = t.direction0;
        let (g0, g1, g2) = (u0.dot(&u), u0.dot(&k.direction_rate), u0.dot(&udd));
        let theta_dd = |e: Vec3| {
            let (f0, f1, f2) = (e.dot(&u), e.dot(&k.direction_rate), e.dot(&udd));
            f2 / g0 - 2.0 * f1 * g1 / (g0 * g0) - f0 * g2 / (g0 * g0)
                + 2.0 * f0 * g1 * g1 / (g0 * g0 * g0)
        };
        let phi_dot = inverse_right_jacobian(v3(x, 10)) * w;
        let mut dx = DVector::zeros(self.state_count());
        if t.cable.is_some() {
            dx[16] = x[17];
            dx[17] = ell_dd;
        }
        if t.balloon.is_some() {
            dx.fixed_rows_mut::<3>(0).copy_from(&k.balloon_velocity);
            dx.fixed_rows_mut::<3>(3).copy_from(&ab);
        }
        dx[6] = x[8];
        dx[7] = x[9];
        dx[8] = theta_dd(t.along_wind);
        dx[9] = theta_dd(t.across_wind);
        dx.fixed_rows_mut::<3>(10).copy_from(&phi_dot);
        dx.fixed_rows_mut::<3>(13).copy_from(&wdot);
        let mut outputs = loads.outputs;
        outputs.tension_n = lambda;
        outputs.balloon_altitude_m = k.balloon_position.z;
        Ok((dx, outputs))
    }

    fn free(
        &self,
        f: &FreeFlight,
        x: &DVector<f64>,
        gust: Vec3,
    ) -> Result<(DVector<f64>, Outputs), DynamicsError> {
        let position = Vec3::new(x[0], x[1], f.altitude_m + x[2]);
        let velocity = v3(x, 3);
        let phi = v3(x, 6);
        if phi.norm() > 3.0 {
            return Err(DynamicsError::left_chart(Chart::SailTurned));
        }
        let r = self.body_to_enu0 * Rotation::new(phi);
        let w = v3(x, 9);
        let loads = self.sail_loads(position, velocity, &r, w, gust)?;
        let force = loads.force_enu_n + r * f.force_body_n;
        let moment =
            loads.moment_body_nm + f.moment_body_nm - w.cross(&(self.sail.inertia_body * w));
        let mut dx = DVector::zeros(12);
        dx.fixed_rows_mut::<3>(0).copy_from(&velocity);
        dx.fixed_rows_mut::<3>(3)
            .copy_from(&(force / self.sail.mass_kg));
        dx.fixed_rows_mut::<3>(6)
            .copy_from(&(inverse_right_jacobian(phi) * w));
        dx.fixed_rows_mut::<3>(9)
            .copy_from(&(self.sail.inertia_body_inv * moment));
        let mut outputs = loads.outputs;
        outputs.balloon_altitude_m = position.z;
        Ok((dx, outputs))
    }

    /// The states the eigenproblem keeps: the horizontal position is always
    /// neutral (nothing depends on it), and a fixed balloon has no states.
    pub fn active_states(&self) -> Vec<usize> {
        match &self.config {
            Configuration::Tethered(t) if t.balloon.is_none() => (6..self.state_count()).collect(),
            _ => (2..self.state_count()).collect(),
        }
    }

    /// A typical acceleration for the equilibrium check, m/s².
    pub fn acceleration_scale(&self) -> f64 {
        crate::atmosphere::G0_MPS2
    }

    /// The largest residual acceleration at `x`, m/s² (rotations times the
    /// reference span, tether angles times the tether length).
    pub fn residual_acceleration(&self, dx: &DVector<f64>) -> f64 {
        let (_, _, span) = self.aero.reference();
        let names = self.state_names();
        let mut worst = 0.0f64;
        for (i, (name, unit)) in names.iter().enumerate() {
            if !unit.ends_with("/s") {
                continue;
            }
            let scale = if name.starts_with("tether") {
                match &self.config {
                    Configuration::Tethered(t) => t.length_m,
                    Configuration::Free(_) => 1.0,
                }
            } else if unit.starts_with("rad") {
                span
            } else {
                1.0
            };
            worst = worst.max(dx[i].abs() * scale);
        }
        worst
    }
}
