//! US Standard Atmosphere 1976 (0–86 km) and gravity at altitude (design doc `physics.md` §3).
//!
//! This module owns:
//! - the conversion between geometric altitude `z` (height above sea level, what every other part of
//!   sailtrim means by "altitude") and geopotential altitude `H = r0·z/(r0 + z)`, the variable in which
//!   the 1976 standard defines its layers;
//! - [`us76`]: temperature, pressure, density, dynamic viscosity and speed of sound at a geometric
//!   altitude from 0 to 86 000 m, through the seven layers of the standard;
//! - [`GravityModel`]: the inverse-square gravity of the thesis (eq 4.7), `g(h) = G·Me/(Re + h)²`.
//!
//! Inputs outside 0–86 000 m (geometric), NaN and infinities are refused with an [`AtmosphereError`];
//! nothing is ever extrapolated. Evaluation is cheap and allocation-free (a search over seven layers
//! and one `powf` or `exp`), because the equilibrium solver calls it inside its Newton loop.
//!
//! Temperature is the molecular-scale temperature `T_M` of the standard, which equals the kinetic
//! temperature below 80 km; between 80 and 86 km the kinetic temperature of the printed 1976 tables is
//! lower by up to 0.04 %. Pressure and density are unaffected (the standard defines them through `T_M`).

/// Earth radius `r0` used by US76 to convert geometric to geopotential altitude, in metres.
pub const EARTH_RADIUS_US76_M: f64 = 6_356_766.0;

/// Standard sea-level gravity `g0` of US76 (also the constant in the geopotential definition), in m/s².
pub const G0_MPS2: f64 = 9.80665;

/// Specific gas constant of air, `R = R*/M0` in J/(kg·K), with the US76 values
/// `R* = 8.31432 J/(mol·K)` and `M0 = 0.0289644 kg/mol`.
///
/// It is the quotient itself (287.053 072…), usually quoted rounded as 287.0531; the rounded value
/// would shift the pressures above 11 km by up to 1e-6 relative from the standard's tables.
pub const GAS_CONSTANT_AIR_J_KG_K: f64 =
    UNIVERSAL_GAS_CONSTANT_US76_J_MOL_K / MOLAR_MASS_AIR_US76_KG_MOL;

/// Highest geometric altitude the model accepts, in metres (the top of the seven-layer region; the
/// geopotential altitude there is 84 852.05 m).
pub const MAX_ALTITUDE_M: f64 = 86_000.0;

/// `R*` of US76, in J/(mol·K).
const UNIVERSAL_GAS_CONSTANT_US76_J_MOL_K: f64 = 8.31432;
/// `M0` of US76 (sea-level mean molar mass of air), in kg/mol.
const MOLAR_MASS_AIR_US76_KG_MOL: f64 = 0.0289644;
/// Ratio of specific heats of air used for the speed of sound.
const HEAT_CAPACITY_RATIO_AIR: f64 = 1.4;
/// Sutherland's law constants of US76: `μ = β·T^1.5/(T + S)`, β in kg/(m·s·K^0.5), S in K.
const SUTHERLAND_BETA: f64 = 1.458e-6;
const SUTHERLAND_S_K: f64 = 110.4;

/// Gravity as a function of altitude: `g(h) = G·Me/(Re + h)²` (thesis eq 4.7).
///
/// The defaults are the constants of `physics.md` §3; a request may override them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GravityModel {
    /// Newtonian constant of gravitation `G`, in m³/(kg·s²) (default 6.67430e-11, CODATA 2018).
    pub gravitational_constant: f64,
    /// Mass of the Earth `Me`, in kg (default 5.9722e24).
    pub earth_mass_kg: f64,
    /// Radius of the Earth `Re` from which altitude is measured, in m (default 6.371e6, mean radius).
    pub earth_radius_m: f64,
}

impl Default for GravityModel {
    fn default() -> Self {
        Self {
            gravitational_constant: 6.67430e-11,
            earth_mass_kg: 5.9722e24,
            earth_radius_m: 6.371e6,
        }
    }
}

impl GravityModel {
    /// Gravitational acceleration in m/s² at geometric altitude `altitude_m` (metres above `Re`):
    /// `G·Me/(Re + h)²` (thesis eq 4.7). No range check: the formula holds for any `h > −Re`.
    #[inline]
    pub fn gravity_mps2(&self, altitude_m: f64) -> f64 {
        let r_m = self.earth_radius_m + altitude_m;
        self.gravitational_constant * self.earth_mass_kg / (r_m * r_m)
    }
}

/// The state of the US76 atmosphere at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtmosphereState {
    /// Geometric altitude `z` above sea level, in m (the input).
    pub altitude_m: f64,
    /// Geopotential altitude `H = r0·z/(r0 + z)`, in m.
    pub geopotential_altitude_m: f64,
    /// Temperature, in K (molecular-scale temperature; equal to kinetic temperature below 80 km).
    pub temperature_k: f64,
    /// Static pressure, in Pa.
    pub pressure_pa: f64,
    /// Density `ρ = p/(R·T)`, in kg/m³.
    pub density_kg_m3: f64,
    /// Dynamic viscosity (Sutherland) `μ = 1.458e-6·T^1.5/(T + 110.4)`, in Pa·s.
    pub dynamic_viscosity_pa_s: f64,
    /// Speed of sound `a = sqrt(1.4·R·T)`, in m/s.
    pub speed_of_sound_mps: f64,
}

/// Why the atmosphere could not be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AtmosphereError {
    /// The altitude is finite but below 0 m or above 86 000 m (geometric).
    #[error(
        "altitude {altitude_m} m is outside the US Standard Atmosphere 1976 model: \
         the valid range is 0–86 000 m (geometric altitude)"
    )]
    OutOfRange {
        /// The rejected geometric altitude, in m.
        altitude_m: f64,
    },
    /// The altitude is NaN or infinite.
    #[error(
        "altitude is not a finite number: the US Standard Atmosphere 1976 model needs a \
         geometric altitude in 0–86 000 m"
    )]
    NotFinite,
}

/// Geopotential altitude `H = r0·z/(r0 + z)` in m, from geometric altitude `z` in m
/// (`r0` = [`EARTH_RADIUS_US76_M`]). Pure conversion, valid for `z > −r0`; no range check.
#[inline]
pub fn geopotential_altitude_m(geometric_m: f64) -> f64 {
    EARTH_RADIUS_US76_M * geometric_m / (EARTH_RADIUS_US76_M + geometric_m)
}

/// Geometric altitude `z = r0·H/(r0 − H)` in m, from geopotential altitude `H` in m: the inverse of
/// [`geopotential_altitude_m`]. Pure conversion, valid for `H < r0`; no range check.
#[inline]
pub fn geometric_altitude_m(geopotential_m: f64) -> f64 {
    EARTH_RADIUS_US76_M * geopotential_m / (EARTH_RADIUS_US76_M - geopotential_m)
}

/// One layer of the standard: everything needed to evaluate it, fixed at compile time.
struct Layer {
    /// Geopotential altitude of the layer base `H_b`, in m.
    base_geopotential_m: f64,
    /// Temperature at the base `T_b`, in K.
    base_temperature_k: f64,
    /// Lapse rate `L_b = dT/dH`, in K/m (0 for an isothermal layer).
    lapse_k_per_m: f64,
    /// Pressure at the base `p_b`, in Pa (see [`LAYERS`] for where these come from).
    base_pressure_pa: f64,
    /// Gradient layer: the exponent `g0/(R·L_b)`; isothermal layer: `g0/(R·T_b)` in 1/m.
    exponent: f64,
}

impl Layer {
    const fn new(
        base_geopotential_m: f64,
        base_temperature_k: f64,
        lapse_k_per_m: f64,
        base_pressure_pa: f64,
    ) -> Self {
        let exponent = if lapse_k_per_m == 0.0 {
            G0_MPS2 / (GAS_CONSTANT_AIR_J_KG_K * base_temperature_k)
        } else {
            G0_MPS2 / (GAS_CONSTANT_AIR_J_KG_K * lapse_k_per_m)
        };
        Self {
            base_geopotential_m,
            base_temperature_k,
            lapse_k_per_m,
            base_pressure_pa,
            exponent,
        }
    }
}

/// The seven layers of US76 below 86 km, `physics.md` §3 (US76 Table 4).
///
/// `H_b`, `T_b` and `L_b` are the defining values of the standard. The base pressures are the table's
/// `p_b` (written beside each, 7 significant figures) carried to full `f64` precision: they were
/// obtained by chaining this module's own layer formulas up from the defining sea-level pressure
/// p0 = 101 325 Pa, and each rounds to the tabulated value (they agree to ≤ 1.8e-7 relative). The
/// rounded table values themselves would leave pressure and density jumping by up to 2.4e-7 relative
/// at the layer boundaries — a discontinuity inside the altitude range the Newton solver works in (the
/// 20 km boundary sits at z = 20 063 m, next to the sail). The test `tests/atmosphere.rs` checks both
/// the agreement with the table and the continuity.
const LAYERS: [Layer; 7] = [
    Layer::new(0.0, 288.15, -0.0065, 101_325.0), // table: 101 325
    Layer::new(11_000.0, 216.65, 0.0, 22_632.063_973_462_926), // table: 22 632.06
    Layer::new(20_000.0, 216.65, 0.0010, 5_474.888_669_677_781), // table: 5 474.889
    Layer::new(32_000.0, 228.65, 0.0028, 868.018_684_755_229_3), // table: 868.0187
    Layer::new(47_000.0, 270.65, 0.0, 110.906_305_554_966_31), // table: 110.9063
    Layer::new(51_000.0, 270.65, -0.0028, 66.938_873_118_687_52), // table: 66.93887
    Layer::new(71_000.0, 214.65, -0.0020, 3.956_420_428_040_742), // table: 3.956420
];

/// The US Standard Atmosphere 1976 at geometric altitude `altitude_m` (m above sea level).
///
/// Accepts `0 ≤ altitude_m ≤ 86 000` (both ends included); anything else — negative, above the top,
/// NaN, ±∞ — is an [`AtmosphereError`]. The layers are found and evaluated in geopotential altitude,
/// as the standard defines them.
pub fn us76(altitude_m: f64) -> Result<AtmosphereState, AtmosphereError> {
    if !altitude_m.is_finite() {
        return Err(AtmosphereError::NotFinite);
    }
    if !(0.0..=MAX_ALTITUDE_M).contains(&altitude_m) {
        return Err(AtmosphereError::OutOfRange { altitude_m });
    }

    let h_m = geopotential_altitude_m(altitude_m);
    // Highest layer whose base is at or below H (H ≥ 0, so layer 0 always qualifies).
    let layer = LAYERS
        .iter()
        .rev()
        .find(|layer| h_m >= layer.base_geopotential_m)
        .unwrap_or(&LAYERS[0]);

    let dh_m = h_m - layer.base_geopotential_m;
    let (temperature_k, pressure_pa) = if layer.lapse_k_per_m == 0.0 {
        let t_k = layer.base_temperature_k;
        (t_k, layer.base_pressure_pa * (-layer.exponent * dh_m).exp())
    } else {
        let t_k = layer.base_temperature_k + layer.lapse_k_per_m * dh_m;
        let p_pa = layer.base_pressure_pa * (layer.base_temperature_k / t_k).powf(layer.exponent);
        (t_k, p_pa)
    };

    Ok(AtmosphereState {
        altitude_m,
        geopotential_altitude_m: h_m,
        temperature_k,
        pressure_pa,
        density_kg_m3: pressure_pa / (GAS_CONSTANT_AIR_J_KG_K * temperature_k),
        dynamic_viscosity_pa_s: SUTHERLAND_BETA * temperature_k * temperature_k.sqrt()
            / (temperature_k + SUTHERLAND_S_K),
        speed_of_sound_mps: (HEAT_CAPACITY_RATIO_AIR * GAS_CONSTANT_AIR_J_KG_K * temperature_k)
            .sqrt(),
    })
}

/// Density in kg/m³ at geometric altitude `altitude_m` (m); the same range and errors as [`us76`].
#[inline]
pub fn density_kg_m3(altitude_m: f64) -> Result<f64, AtmosphereError> {
    us76(altitude_m).map(|state| state.density_kg_m3)
}
