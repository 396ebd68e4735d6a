//! One evaluation of the equilibrium equations: from the unknowns to every
//! derived quantity and the eleven scaled residuals.
//!
//! Scaling: angles in rad, altitudes in km, tension in sail weights, drift
//! in m/s; residuals are forces / sail weight, moments / (sail weight ×
//! reference span), the tether line in km, and the control in its own units
//! (rad or CL).

use super::aero::AeroLoads;
use super::{ControlMode, EquilibriumError, Problem};
use crate::atmosphere::us76;
use crate::frames::{OFrame, Rotation, attitude, geometry_to_body, wind_frame};
use crate::tether::{LineStart, integrate};
use crate::vector::{Vec2, Vec3};

/// Names of the unknowns (and of the residual rows in the same order:
/// sail forces x y z, sail moments x y z, balloon east, north, up, tether, control).
pub const UNKNOWNS: [&str; 11] = [
    "theta_x",
    "theta_y",
    "theta_z",
    "elevator",
    "sail_altitude",
    "tension_east",
    "tension_north",
    "tension_up",
    "drift_east",
    "drift_north",
    "balloon_altitude",
];

pub(crate) const KM: f64 = 1000.0;

/// Everything one evaluation computes.
#[derive(Debug, Clone)]
pub struct State {
    /// θx, θy, θz, rad.
    pub theta_rad: [f64; 3],
    pub elevator_rad: f64,
    pub sail_altitude_m: f64,
    pub balloon_altitude_m: f64,
    /// Tether force on the balloon, east–north–up, N.
    pub tension_on_balloon_n: Vec3,
    /// The tether's pull at the sail end in the same convention (the sail
    /// feels its negative), N; equal to the force on the balloon for a
    /// massless, dragless tether.
    pub tension_at_sail_n: Vec3,
    /// The line with mass and drag, when modelled.
    pub cable: Option<crate::tether::CableSolution>,
    /// Balloon velocity relative to its surrounding air (east, north), m/s.
    pub drift_mps: Vec2,
    /// Wind at the balloon and at the sail (east, north), m/s.
    pub wind_balloon_mps: Vec2,
    pub wind_sail_mps: Vec2,
    pub wind_in_range: bool,
    /// Sail velocity relative to its air (east, north), m/s.
    pub sail_air_velocity_mps: Vec2,
    pub airspeed_mps: f64,
    pub dynamic_pressure_pa: f64,
    pub sail_density_kg_m3: f64,
    pub sail_viscosity_pa_s: f64,
    pub sail_speed_of_sound_mps: f64,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub loads: AeroLoads,
    /// `E[c]F`: sail body axes to east–north–up.
    pub body_to_enu: Rotation,
    /// `E[c]W`.
    pub wind_to_enu: Rotation,
    /// Altitude of the tether attachment point, m.
    pub tether_point_altitude_m: f64,
    /// Sail weight at its altitude, N.
    pub sail_weight_n: f64,
    /// Balloon drag constant K = ½πC_Dρ(h_B)R², kg/m.
    pub balloon_drag_constant_kg_m: f64,
    /// Aerodynamic force on the sail, E, N; moment about the CM, F axes, N·m.
    pub aero_force_enu_n: Vec3,
    pub aero_moment_body_nm: Vec3,
    pub residuals: [f64; 11],
}

impl State {
    /// The eleven unknowns (unscaled, in the order of [`UNKNOWNS`]): the
    /// point a neighbouring solve can start from.
    pub fn unknowns(&self) -> [f64; 11] {
        let [tx, ty, tz] = self.theta_rad;
        let t = self.tension_at_sail_n;
        [
            tx,
            ty,
            tz,
            self.elevator_rad,
            self.sail_altitude_m,
            t.x,
            t.y,
            t.z,
            self.drift_mps.x,
            self.drift_mps.y,
            self.balloon_altitude_m,
        ]
    }

    /// The O frame of this state (x̂ along the wind at the balloon).
    pub fn o_frame(&self) -> OFrame {
        OFrame::of_wind(self.wind_balloon_mps)
    }

    /// The balloon's velocity through its air across the wind (O frame z,
    /// right of the wind looking downwind), m/s: what the sail is for.
    pub fn cross_wind_drift_mps(&self) -> f64 {
        self.o_frame().across(self.drift_mps)
    }
}

impl Problem {
    /// Scale of the residual forces: the sail's weight at standard gravity, N.
    pub(crate) fn weight_scale_n(&self) -> f64 {
        self.sail.mass_kg * crate::atmosphere::G0_MPS2
    }

    /// The unknowns from their scaled form.
    pub(crate) fn unscale(&self, x: &[f64; 11]) -> [f64; 11] {
        let w = self.weight_scale_n();
        [
            x[0],
            x[1],
            x[2],
            x[3],
            x[4] * KM,
            x[5] * w,
            x[6] * w,
            x[7] * w,
            x[8],
            x[9],
            x[10] * KM,
        ]
    }

    pub(crate) fn scale(&self, u: &[f64; 11]) -> [f64; 11] {
        let w = self.weight_scale_n();
        [
            u[0],
            u[1],
            u[2],
            u[3],
            u[4] / KM,
            u[5] / w,
            u[6] / w,
            u[7] / w,
            u[8],
            u[9],
            u[10] / KM,
        ]
    }

    /// Evaluates the equations at the scaled unknowns `x`.
    pub fn evaluate(&self, x: &[f64; 11], balloon_mass_kg: f64) -> Result<State, EquilibriumError> {
        let u = self.unscale(x);
        let [tx, ty, tz, de, h_s, t_e, t_n, t_u, v_e, v_n, h_b] = u;
        if u.iter().any(|v| !v.is_finite()) {
            return Err(EquilibriumError::NonFiniteIterate);
        }
        let g = &self.gravity;
        let air_s = us76(h_s)?;
        let air_b = us76(h_b)?;
        let wind_b = self.wind.at(h_b);
        let wind_s = self.wind.at(h_s);
        let va = Vec2::new(
            wind_b.velocity_mps.x + v_e - wind_s.velocity_mps.x,
            wind_b.velocity_mps.y + v_n - wind_s.velocity_mps.y,
        );
        let speed = va.x.hypot(va.y);
        if speed < 1e-6 {
            return Err(EquilibriumError::NoRelativeWind);
        }
        let q = 0.5 * air_s.density_kg_m3 * speed * speed;
        let e_w = wind_frame(va);
        let e_f = e_w * attitude(tx, ty, tz);
        let f_e = e_f.transpose();
        // Air velocity relative to the sail, in geometry axes.
        let sail_velocity_f = f_e * Vec3::new(va.x, va.y, 0.0);
        let air_g = geometry_to_body(-sail_velocity_f);
        let alpha = air_g.z.atan2(air_g.x);
        let beta = (-air_g.y / speed).clamp(-1.0, 1.0).asin();
        let loads = self.aero.loads(alpha, beta, de)?;
        let force_f = geometry_to_body(loads.force_per_q_m2) * q;
        let moment_f = geometry_to_body(loads.moment_cm_per_q_m3) * q;
        let tension = Vec3::new(t_e, t_n, t_u);
        let tension_f = f_e * tension;
        let weight = self.sail.mass_kg * g.gravity_mps2(h_s);
        let weight_f = f_e * Vec3::new(0.0, 0.0, -weight);
        let arm_g = self.sail.tether_point_m - self.sail.center_of_mass_m;
        let arm_f = geometry_to_body(arm_g);
        let sail_force = weight_f - tension_f + force_f;
        let sail_moment = moment_f + arm_f.cross(&-tension_f);

        let k = self
            .balloon_body(balloon_mass_kg)
            .drag_constant_kg_m(air_b.density_kg_m3);
        let drift = v_e.hypot(v_n);
        let buoyancy =
            (air_b.density_kg_m3 * self.balloon.volume_m3 - balloon_mass_kg) * g.gravity_mps2(h_b);
        let h_t = h_s + (e_f * arm_f).z;
        let t_norm = tension.norm();
        // The balloon feels the tether's top force; the line ends at its altitude.
        let (top, tether, cable) = match self.cable.filter(|c| !c.is_ideal()) {
            None => {
                let tether = if t_norm > 0.0 {
                    h_b - h_t - self.tether_length_m * (-t_u) / t_norm
                } else {
                    h_b - h_t - self.tether_length_m
                };
                (tension, tether, None)
            }
            Some(c) => {
                let ground = Vec2::new(wind_b.velocity_mps.x + v_e, wind_b.velocity_mps.y + v_n);
                let start = LineStart {
                    length_m: self.tether_length_m,
                    bottom_altitude_m: h_t,
                    bottom_tension_n: -tension,
                    ground_velocity_mps: ground,
                };
                let line = integrate(&c, &start, &self.wind, g, true)?;
                (line.force_on_balloon_n, h_b - line.top_m.z, Some(line))
            }
        };
        let (t_e, t_n, t_u) = (top.x, top.y, top.z);
        let control = match self.control {
            ControlMode::Alpha(a) => alpha - a,
            ControlMode::LiftCoefficient(c) => loads.cl - c,
            ControlMode::Elevator(d) => de - d,
        };
        let w0 = self.weight_scale_n();
        let (_, _, span) = self.aero.reference();
        let m0 = w0 * span;
        let residuals = [
            sail_force.x / w0,
            sail_force.y / w0,
            sail_force.z / w0,
            sail_moment.x / m0,
            sail_moment.y / m0,
            sail_moment.z / m0,
            (t_e - k * v_e * drift) / w0,
            (t_n - k * v_n * drift) / w0,
            (buoyancy + t_u) / w0,
            tether / KM,
            control,
        ];
        Ok(State {
            theta_rad: [tx, ty, tz],
            elevator_rad: de,
            sail_altitude_m: h_s,
            balloon_altitude_m: h_b,
            tension_on_balloon_n: top,
            tension_at_sail_n: tension,
            cable,
            drift_mps: Vec2::new(v_e, v_n),
            wind_balloon_mps: wind_b.velocity_mps,
            wind_sail_mps: wind_s.velocity_mps,
            wind_in_range: wind_b.in_range && wind_s.in_range,
            sail_air_velocity_mps: va,
            airspeed_mps: speed,
            dynamic_pressure_pa: q,
            sail_density_kg_m3: air_s.density_kg_m3,
            sail_viscosity_pa_s: air_s.dynamic_viscosity_pa_s,
            sail_speed_of_sound_mps: air_s.speed_of_sound_mps,
            alpha_rad: alpha,
            beta_rad: beta,
            loads,
            body_to_enu: e_f,
            wind_to_enu: e_w,
            tether_point_altitude_m: h_t,
            sail_weight_n: weight,
            balloon_drag_constant_kg_m: k,
            aero_force_enu_n: e_f * force_f,
            aero_moment_body_nm: moment_f,
            residuals,
        })
    }
}
