//! Atmosphere properties on the wire: a US 1976 state in, its response out.

use sailtrim_physics::atmosphere::AtmosphereState;

/// US Standard Atmosphere 1976 at one altitude.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
pub struct AtmosphereResponse {
    /// Geometric altitude above mean sea level, m.
    pub altitude_m: f64,
    /// Geopotential altitude, m (the 1976 standard's independent variable).
    pub geopotential_altitude_m: f64,
    /// Molecular-scale temperature, K.
    pub temperature_k: f64,
    /// Static pressure, Pa.
    pub pressure_pa: f64,
    /// Air density, kg/m³.
    pub density_kg_m3: f64,
    /// Dynamic viscosity by Sutherland's law, Pa·s.
    pub dynamic_viscosity_pa_s: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound_mps: f64,
    /// Gravity at altitude, G·Me/(Re + h)², m/s².
    pub gravity_mps2: f64,
}

impl AtmosphereResponse {
    /// The response of a state, with gravity `gravity_mps2` there.
    pub fn new(s: &AtmosphereState, gravity_mps2: f64) -> AtmosphereResponse {
        AtmosphereResponse {
            altitude_m: s.altitude_m,
            geopotential_altitude_m: s.geopotential_altitude_m,
            temperature_k: s.temperature_k,
            pressure_pa: s.pressure_pa,
            density_kg_m3: s.density_kg_m3,
            dynamic_viscosity_pa_s: s.dynamic_viscosity_pa_s,
            speed_of_sound_mps: s.speed_of_sound_mps,
            gravity_mps2,
        }
    }
}
