//! The analysis request on the wire: a design candidate (sail, balloon,
//! tether, wind, control) and how to analyse it. Plain data with serde and
//! OpenAPI schemas; [`super::convert`] turns it into physics types.
//!
//! Frames: sail points (`center_of_mass_m`, `tether_point_m`) are in the
//! geometry's axes (AVL's): x aft along the chord, y from the wing root (the
//! tether end) to the tip, z the wing normal. Winds are east/north, m/s.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::geometry::Geometry;

pub(crate) const DEFAULT_ELEVATOR: &str = "elevator";

fn default_cl_max() -> f64 {
    1.0
}
fn default_section_cl_max() -> f64 {
    1.2
}
fn default_elevator_limit() -> f64 {
    20.0
}
fn default_drag_coefficient() -> f64 {
    0.47
}
fn default_elevator_name() -> String {
    DEFAULT_ELEVATOR.into()
}
fn default_normal_drag() -> f64 {
    sailtrim_physics::tether::Cable::DEFAULT_NORMAL_DRAG
}
fn default_tangential_drag() -> f64 {
    sailtrim_physics::tether::Cable::DEFAULT_TANGENTIAL_DRAG
}
fn default_cable_steps() -> usize {
    sailtrim_physics::tether::Cable::DEFAULT_STEPS
}

/// A design candidate to analyse.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AnalysisRequest {
    /// The sail: mass properties, attachment, geometry and limits.
    pub sail: Sail,
    /// The balloon that carries the sail.
    pub balloon: Balloon,
    /// The line between the balloon and the sail's tether point.
    pub tether: Tether,
    /// The wind as a function of altitude.
    pub wind: Wind,
    /// The operating point: what the eleventh equation holds fixed.
    pub control: Control,
    /// Aerodynamic model: the geometry's vortex lattice (default) or a table of derivatives.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aero_model: Option<AeroModel>,
    /// Gravity constants of thesis eq 4.7 (default: CODATA 2018 and the mean Earth).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub constants: Option<Constants>,
    /// Caps of the equilibrium solver.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<Solver>,
    /// Also linearize the motion of balloon + tether + sail about the equilibrium and report its modes (`dynamics` and `stability.dynamically_stable` in the answer); off by default.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub dynamics: bool,
}

/// The sail: mass properties, attachment, geometry and limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Sail {
    /// Sail mass (structure and ballast), kg; > 0.
    pub mass_kg: f64,
    /// Centre of mass, geometry axes [x aft, y from the root to the tip, z normal], m.
    pub center_of_mass_m: [f64; 3],
    /// Tether attachment point, geometry axes [x aft, y from the root to the tip, z normal], m.
    pub tether_point_m: [f64; 3],
    /// The lifting surfaces; required with the `vlm` aerodynamic model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geometry: Option<Geometry>,
    /// Sail lift coefficient above which it is flagged as stalled (default 1.0).
    #[serde(default = "default_cl_max")]
    pub cl_max: f64,
    /// Section lift coefficient, either sign, above which a strip is flagged as stalled (default 1.2).
    #[serde(default = "default_section_cl_max")]
    pub section_cl_max: f64,
    /// Largest elevator deflection either way, degrees, in (0, 45] (default 20).
    #[serde(default = "default_elevator_limit")]
    pub elevator_limit_deg: f64,
    /// Name of the geometry's control that trims the sail (default "elevator").
    #[serde(default = "default_elevator_name")]
    pub elevator_control: String,
    /// Fixed deflections of the geometry's other controls, by name, degrees, within ±45.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub controls_deg: BTreeMap<String, f64>,
    /// For the dynamics: the inertia tensor about the centre of mass, geometry axes (default: estimated from the planform and flagged). Not with `mass_avl`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_kg_m2: Option<super::dynamics::InertiaTensor>,
    /// For the dynamics: the text of an AVL `.mass` file, whose total mass and centre of mass must match `mass_kg` and `center_of_mass_m` (within 0.1 % and 1 mm). Not with `inertia_kg_m2`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_avl: Option<String>,
}

/// The balloon: a constant-volume sphere. Give `mass_kg` or `float_altitude_m`,
/// and `volume_m3` or `radius_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Balloon {
    /// Balloon + gondola + lift gas, sail excluded, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Choose the mass so that the balloon floats at this geometric altitude, m, with the sail hanging at zero lift (0–86 000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub float_altitude_m: Option<f64>,
    /// Envelope volume, m³.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub volume_m3: Option<f64>,
    /// Radius of the spherical envelope, m (sets the volume and the drag area).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Drag coefficient on the frontal area πR² (default 0.47, a sphere's subcritical value).
    #[serde(default = "default_drag_coefficient")]
    pub drag_coefficient: f64,
}

/// The tether. With no mass and no diameter it is the thesis's straight,
/// massless line; otherwise a steady cable with weight and drag in the local
/// relative wind.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Tether {
    /// Length from the balloon to the sail's tether point, m (< 80 000).
    pub length_m: f64,
    /// Mass per unit length, kg/m, at most 1 (default 0: massless).
    #[serde(default)]
    pub linear_density_kg_m: f64,
    /// Line diameter (its drag reference), m, at most 0.1 (default 0: no drag).
    #[serde(default)]
    pub diameter_m: f64,
    /// Cross-flow drag coefficient on the diameter (default 1.2: a cylinder's subcritical plateau).
    #[serde(default = "default_normal_drag")]
    pub normal_drag_coefficient: f64,
    /// Along-line friction coefficient on the diameter (default 0.02 ≈ π·0.006).
    #[serde(default = "default_tangential_drag")]
    pub tangential_drag_coefficient: f64,
    /// RK4 steps of the cable march over its length, 10–5000 (default 200).
    #[serde(default = "default_cable_steps")]
    pub steps: usize,
    /// Also solve with a massless, dragless line and report the guidance the real one costs (one extra solve).
    #[serde(default)]
    pub compare_massless: bool,
}

/// The wind: a table of rows, or a radiosonde sounding as its text (exactly one of the two).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Wind {
    /// Rows in strictly increasing altitude; linear between rows, held outside the table.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub profile: Vec<WindRow>,
    /// A sounding as the server sent it; its levels with a wind become the rows (geometric altitude from the geopotential height, US76's `z = r0·H/(r0 − H)`, r0 = 6 356 766 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sounding: Option<Sounding>,
    /// What to do where the balloon or the sail is beyond the altitudes of the data (default `hold`).
    #[serde(default, skip_serializing_if = "BeyondData::is_hold")]
    pub beyond_data: BeyondData,
}

/// Beyond the altitudes the wind data cover.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum BeyondData {
    /// The wind of the nearest altitude with data is held; the response says so (`flags.outside_wind_table`, `wind_source.held`, a warning naming the altitudes).
    #[default]
    Hold,
    /// The request is refused (422 at `/wind/beyond_data`) when the balloon or the sail is beyond the data.
    Refuse,
}

impl BeyondData {
    /// Whether this is the default, `hold`.
    pub fn is_hold(&self) -> bool {
        *self == BeyondData::Hold
    }
}

/// A radiosonde sounding's text.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Sounding {
    /// How the text is laid out (default `auto`: detected by content).
    #[serde(default)]
    pub format: SoundingFormat,
    /// The whole text: a Wyoming TEXT:LIST page, a Wyoming TEXT:CSV answer, or IGRA2 v2 data records (the first sounding of the text is used).
    pub text: String,
}

/// The layouts a sounding's text may have.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SoundingFormat {
    /// Detected by content.
    #[default]
    Auto,
    /// University of Wyoming TYPE=TEXT:LIST (the HTML page or its `<PRE>` text).
    WyomingList,
    /// University of Wyoming TYPE=TEXT:CSV.
    WyomingCsv,
    /// IGRA2 version 2 data records (NOAA NCEI).
    Igra2,
}

/// One row of the wind table: the wind as east/north components, or as a
/// speed and the meteorological direction it blows from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged, try_from = "WindRowFields")]
pub enum WindRow {
    Components(WindComponents),
    SpeedDirection(WindSpeedDirection),
}

/// Any of the fields a wind row may have: read first, so that a row with
/// the wrong set of fields is refused with a message naming both forms.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WindRowFields {
    altitude_m: f64,
    east_mps: Option<f64>,
    north_mps: Option<f64>,
    speed_mps: Option<f64>,
    direction_deg: Option<f64>,
}

impl TryFrom<WindRowFields> for WindRow {
    type Error = &'static str;

    fn try_from(f: WindRowFields) -> Result<WindRow, Self::Error> {
        match (f.east_mps, f.north_mps, f.speed_mps, f.direction_deg) {
            (Some(east_mps), Some(north_mps), None, None) => {
                Ok(WindRow::Components(WindComponents {
                    altitude_m: f.altitude_m,
                    east_mps,
                    north_mps,
                }))
            }
            (None, None, Some(speed_mps), Some(direction_deg)) => {
                Ok(WindRow::SpeedDirection(WindSpeedDirection {
                    altitude_m: f.altitude_m,
                    speed_mps,
                    direction_deg,
                }))
            }
            _ => Err(
                "a wind row is {altitude_m, east_mps, north_mps} or {altitude_m, speed_mps, direction_deg}",
            ),
        }
    }
}

/// A wind row by components.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct WindComponents {
    /// Geometric altitude, m (−1 000 to 86 000).
    pub altitude_m: f64,
    /// Wind towards the east, m/s.
    pub east_mps: f64,
    /// Wind towards the north, m/s.
    pub north_mps: f64,
}

/// A wind row as forecasts and soundings give it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct WindSpeedDirection {
    /// Geometric altitude, m (−1 000 to 86 000).
    pub altitude_m: f64,
    /// Wind speed, m/s (≥ 0).
    pub speed_mps: f64,
    /// Meteorological direction: where the wind blows FROM, degrees clockwise from north (270: a west wind, blowing towards the east).
    pub direction_deg: f64,
}

/// The operating point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControlMode {
    /// `value` is the lattice angle of attack, degrees (within ±30).
    Alpha,
    /// `value` is the lift coefficient (within ±`cl_max`).
    Cl,
    /// `value` is the elevator deflection, degrees (within the elevator limit).
    Elevator,
    /// No `value`: the setting of `variable` that maximizes the cross-wind
    /// drift (to the right of the wind) within CL_max, section cl_max, the
    /// elevator limit and a taut tether; the answer's `optimum` says which binds.
    MaxCrossWindDrift,
}

/// The control that `max_cross_wind_drift` searches over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControlVariable {
    /// The lift coefficient, over ±`cl_max`.
    #[default]
    Cl,
    /// The angle of attack, over ±30°.
    Alpha,
    /// The elevator, over ± its limit.
    Elevator,
}

/// The operating point the equilibrium holds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Control {
    /// What `value` fixes, or `max_cross_wind_drift` to search for the best setting.
    pub mode: ControlMode,
    /// The setting: degrees for `alpha` and `elevator`, the lift coefficient for `cl`; absent for `max_cross_wind_drift`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
    /// Mode `max_cross_wind_drift` only: the control to search over (default `cl`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variable: Option<ControlVariable>,
}

/// Which aerodynamics the equilibrium uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum AeroModelKind {
    /// The vortex lattice of `sail.geometry`.
    #[default]
    Vlm,
    /// The table of `aero_model.derivatives`.
    Derivatives,
}

/// The aerodynamic model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AeroModel {
    /// `vlm` (default) or `derivatives`.
    #[serde(default)]
    pub model: AeroModelKind,
    /// Prandtl–Glauert Mach number of the lattice, in [0, 0.9) (default: an AVL file's header Mach, else 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mach: Option<f64>,
    /// `vlm` only: include the Kutta–Joukowski forces on each horseshoe's trailing legs over the surface, from the bound vortex to the trailing edge (AVL's `LTRFORCE`, its OPER option `T`). AVL 3.52 starts with them off, AVL 3.40 and earlier on. They leave the lift, the Trefftz drag, Cm and the circulation unchanged and move the side force, roll and yaw moments in sideslip and with roll or yaw rates (on the reference sail CY_p by ×12, Cn_p by 0.6 %), so the lateral rate derivatives and the dynamics' lateral modes. Default false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub trailing_leg_forces: bool,
    /// The coefficients; with `model: derivatives`, give this or `derivatives_avl_st`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub derivatives: Option<Derivatives>,
    /// With `model: derivatives`, instead of `derivatives`: the text AVL's OPER command `ST` writes (its stability-derivative listing, stability axes), linearised about AVL's run; the moments are AVL's about its Xref, Yref, Zref (the geometry axes of `sail.center_of_mass_m`), and the elevator is the listing's control named `sail.elevator_control` (or its only control).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub derivatives_avl_st: Option<String>,
}

/// The axes of a derivative table's drag and of its roll and yaw moments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum DerivativeAxes {
    /// Stability axes, as AVL's stability derivatives (Cl', Cn') and the thesis's eq 4.23: drag along stability x (the flow's projection on the plane of symmetry), Cl and Cn about stability x and z.
    #[default]
    Stability,
    /// Body axes (x forward along the chord, z down) for Cl and Cn, drag along the flow (sailtrim's convention before issue 12).
    Body,
}

/// Thesis eqs 4.19–4.26 with the elevator drag even in δe, plus the terms a
/// one-sided sail has (CY0, CY_alpha, CL_beta). CL is normal to the flow in
/// the x–z plane and CY along +y; CD and Cl, Cn are in the `axes` chosen
/// (default stability, AVL's and the thesis's); signs as AVL's (Cl > 0 right
/// wing down, Cm > 0 nose up, Cn > 0 nose right); moments about
/// `moment_reference_m` (default the centre of mass); derivatives per radian
/// of α, β and δe.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Derivatives {
    /// Reference area S of the coefficients, m².
    pub reference_area_m2: f64,
    /// Reference chord c (of Cm), m.
    pub reference_chord_m: f64,
    /// Reference span b (of Cl and Cn), m.
    pub reference_span_m: f64,
    /// Axes of CD, Cl and Cn (default `stability`).
    #[serde(default)]
    pub axes: DerivativeAxes,
    /// Point the moments are about, geometry axes (as `sail.center_of_mass_m`), m; absent: the centre of mass.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moment_reference_m: Option<[f64; 3]>,
    /// Lift coefficient at α = δe = 0.
    #[serde(default)]
    pub CL0: f64,
    /// dCL/dα, per rad (> 0).
    pub CL_alpha_per_rad: f64,
    /// dCL/dβ, per rad.
    #[serde(default)]
    pub CL_beta_per_rad: f64,
    /// dCL/dδe, per rad.
    #[serde(default)]
    pub CL_elevator_per_rad: f64,
    /// Drag coefficient at zero lift.
    #[serde(default)]
    pub CD0: f64,
    /// Induced-drag factor: CD ∋ k·CL².
    #[serde(default)]
    pub k: f64,
    /// Elevator drag: CD ∋ CD_elevator2·δe², per rad².
    #[serde(default)]
    pub CD_elevator2_per_rad2: f64,
    /// Side-force coefficient at α = β = δe = 0.
    #[serde(default)]
    pub CY0: f64,
    /// dCY/dα, per rad.
    #[serde(default)]
    pub CY_alpha_per_rad: f64,
    /// dCY/dβ, per rad.
    #[serde(default)]
    pub CY_beta_per_rad: f64,
    /// dCY/dδe, per rad.
    #[serde(default)]
    pub CY_elevator_per_rad: f64,
    /// Rolling-moment coefficient at α = β = δe = 0.
    #[serde(default)]
    pub Cl0: f64,
    /// dCl/dα, per rad.
    #[serde(default)]
    pub Cl_alpha_per_rad: f64,
    /// dCl/dβ, per rad.
    #[serde(default)]
    pub Cl_beta_per_rad: f64,
    /// dCl/dδe, per rad.
    #[serde(default)]
    pub Cl_elevator_per_rad: f64,
    /// Pitching-moment coefficient at α = β = δe = 0.
    #[serde(default)]
    pub Cm0: f64,
    /// dCm/dα, per rad.
    pub Cm_alpha_per_rad: f64,
    /// dCm/dβ, per rad.
    #[serde(default)]
    pub Cm_beta_per_rad: f64,
    /// dCm/dδe, per rad.
    #[serde(default)]
    pub Cm_elevator_per_rad: f64,
    /// Yawing-moment coefficient at α = β = δe = 0.
    #[serde(default)]
    pub Cn0: f64,
    /// dCn/dα, per rad.
    #[serde(default)]
    pub Cn_alpha_per_rad: f64,
    /// dCn/dβ, per rad.
    #[serde(default)]
    pub Cn_beta_per_rad: f64,
    /// dCn/dδe, per rad.
    #[serde(default)]
    pub Cn_elevator_per_rad: f64,
}

/// Gravity constants (thesis eq 4.7: g = G·Me/(Re + h)²).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Constants {
    /// Newtonian constant of gravitation G, m³/(kg·s²) (default 6.67430e-11).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravitational_constant: Option<f64>,
    /// Mass of the Earth Me, kg (default 5.9722e24).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub earth_mass_kg: Option<f64>,
    /// Radius from which altitude is measured, Re, m (default 6.371e6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub earth_radius_m: Option<f64>,
}

/// Caps of the equilibrium solver.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Solver {
    /// Newton iterations at most, 1 to the service's limit (default 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_iterations: Option<usize>,
    /// Largest scaled residual accepted, in (0, 1e-9] (default 1e-9: looser answers are not returned).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Steps of continuation in the control when a direct solve fails, 0–50 (default 4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continuation_steps: Option<usize>,
}
