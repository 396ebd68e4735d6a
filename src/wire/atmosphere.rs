//! Atmosphere properties on the wire.

use sailtrim_physics::atmosphere::{GravityModel, us76};

use super::InputError;

/// US Standard Atmosphere 1976 at one altitude.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
pub struct AtmosphereResponse {
    /// Geometric altitude above mean sea level, m.
    pub altitude_m: f64,
    /// Geopotential altitude, m (the 1976 standard's independent variable).
    pub geopotential_altitude_m: f64,
    /// Molecular-scale temperature, K.
    pub temperature_k: f64,
    pub pressure_pa: f64,
    pub density_kg_m3: f64,
    /// Sutherland's law, Pa·s.
    pub dynamic_viscosity_pa_s: f64,
    pub speed_of_sound_mps: f64,
    /// Gravity at altitude, G·Me/(Re + h)², m/s².
    pub gravity_mps2: f64,
}

/// Properties at `altitude_m`; `pointer` names the field for errors.
pub fn atmosphere(altitude_m: f64, pointer: &str) -> Result<AtmosphereResponse, InputError> {
    let s = us76(altitude_m).map_err(|e| InputError::field(pointer, e.to_string()))?;
    Ok(AtmosphereResponse {
        altitude_m: s.altitude_m,
        geopotential_altitude_m: s.geopotential_altitude_m,
        temperature_k: s.temperature_k,
        pressure_pa: s.pressure_pa,
        density_kg_m3: s.density_kg_m3,
        dynamic_viscosity_pa_s: s.dynamic_viscosity_pa_s,
        speed_of_sound_mps: s.speed_of_sound_mps,
        gravity_mps2: GravityModel::default().gravity_mps2(altitude_m),
    })
}
