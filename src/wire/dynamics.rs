//! Dynamics on the wire (issue 13): the sail's inertia input, the modes of
//! an analysis (`dynamics` in `/v1/analyze`), and the simulation request and
//! response of `/v1/simulate`, with its CSV table. Plain data and mapping:
//! the physics (`sailtrim_physics::dynamics`) computes and validates, and
//! its named inputs are mapped to JSON pointers here.
//!
//! States on the wire carry their unit in their name, angles in degrees:
//! the physics' `tether_angle_downwind` (rad) is `tether_angle_downwind_deg`,
//! `sail_rate_span_y` (rad/s) is `sail_rate_span_y_deg_s`,
//! `balloon_velocity_up` (m/s) is `balloon_velocity_up_mps`.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use sailtrim_physics::Vec3;
use sailtrim_physics::analysis::DynamicsReport;
use sailtrim_physics::dynamics::{
    self as physics, DynamicsInput, Gust, GustSample, InertiaSource, InvalidDynamicsInput,
    Perturbation, SimulationInput, Trajectory,
};

use super::diagnostics::{DynamicsReason, Failure, dynamics_reason};
use super::request::AnalysisRequest;
use super::response::AnalysisResponse;
use super::{FieldError, InputError};

/// The sail's inertia tensor about its centre of mass, geometry axes (x aft,
/// y from the root to the tip, z normal), kg·m². Products of inertia in AVL's
/// convention: `ixy = ∫x·y dm`, so the tensor is
/// `[[ixx, −ixy, −ixz], [−ixy, iyy, −iyz], [−ixz, −iyz, izz]]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct InertiaTensor {
    /// Moment of inertia about the chordwise axis x, kg·m².
    pub ixx: f64,
    /// Moment of inertia about the spanwise axis y, kg·m².
    pub iyy: f64,
    /// Moment of inertia about the normal axis z, kg·m².
    pub izz: f64,
    /// Product of inertia ∫x·y dm, kg·m².
    #[serde(default)]
    pub ixy: f64,
    /// Product of inertia ∫x·z dm, kg·m².
    #[serde(default)]
    pub ixz: f64,
    /// Product of inertia ∫y·z dm, kg·m².
    #[serde(default)]
    pub iyz: f64,
}

impl InertiaTensor {
    pub(crate) fn components(&self) -> [f64; 6] {
        [self.ixx, self.iyy, self.izz, self.ixy, self.ixz, self.iyz]
    }

    fn of(c: [f64; 6]) -> InertiaTensor {
        let [ixx, iyy, izz, ixy, ixz, iyz] = c;
        InertiaTensor {
            ixx,
            iyy,
            izz,
            ixy,
            ixz,
            iyz,
        }
    }
}

/// Where the inertia came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum InertiaSourceName {
    /// `sail.inertia_kg_m2`.
    Given,
    /// Summed from `sail.mass_avl`.
    AvlMassFile,
    /// Estimated from the planform and the sail's mass (mass spread over the strips' areas).
    PlanformEstimate,
}

/// The mass properties the dynamics used.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct InertiaUsed {
    /// Sail mass, kg.
    pub mass_kg: f64,
    /// Centre of mass, geometry axes [x aft, y root to tip, z normal], m.
    pub center_of_mass_m: [f64; 3],
    /// The tensor about the centre of mass, geometry axes.
    pub inertia_kg_m2: InertiaTensor,
    /// Where it came from.
    pub source: InertiaSourceName,
    /// True when estimated from the planform: give `sail.inertia_kg_m2` or `sail.mass_avl` for a real sail.
    pub estimated: bool,
}

impl From<&physics::Inertia> for InertiaUsed {
    fn from(i: &physics::Inertia) -> InertiaUsed {
        let source = match i.source {
            InertiaSource::Given => InertiaSourceName::Given,
            InertiaSource::AvlMassFile => InertiaSourceName::AvlMassFile,
            InertiaSource::PlanformEstimate => InertiaSourceName::PlanformEstimate,
        };
        InertiaUsed {
            mass_kg: i.mass_kg,
            center_of_mass_m: i.center_of_mass_m.into(),
            inertia_kg_m2: InertiaTensor::of(i.components_kg_m2),
            source,
            estimated: source == InertiaSourceName::PlanformEstimate,
        }
    }
}

/// A state's name and unit on the wire, and the factor from the physics' unit.
pub fn wire_state(name: &str, unit: &str) -> (String, &'static str, f64) {
    let deg = 180.0 / std::f64::consts::PI;
    match unit {
        "rad" => (format!("{name}_deg"), "deg", deg),
        "rad/s" => (format!("{name}_deg_s"), "deg/s", deg),
        "m/s" => (format!("{name}_mps"), "m/s", 1.0),
        "m" => (format!("{name}_m"), "m", 1.0),
        other => (format!("{name}_{other}"), "", 1.0),
    }
}

/// One displacement component of a mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct ModeComponent {
    /// The state, with its unit in its name (e.g. `tether_angle_downwind_deg`).
    pub state: String,
    /// The state's unit (`deg`, `m`).
    pub unit: String,
    /// The eigenvector's component [real, imaginary] in `unit`, the vector scaled so that its largest displacement (in metres of motion of a material point) is 1 m.
    pub value: [f64; 2],
    /// Size relative to the largest component, in metres of motion of a material point (tether angle × length; sail rotation × half span, or × chord about the span); 1 for the largest.
    pub relative_magnitude: f64,
    /// Phase relative to the largest component, degrees.
    pub phase_deg: f64,
}

/// One mode's share of the kinetic energy in one kind of motion.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct EnergyShare {
    /// `balloon_along_wind`, `balloon_across_wind`, `balloon_vertical`, `sail_along_wind`, `sail_across_wind`, `sail_vertical` (CM translation), `sail_rotation_chord_x`, `sail_rotation_span_y`, `sail_rotation_normal_z`.
    pub motion: String,
    /// Fraction of the mode's kinetic energy, 0–1.
    pub share: f64,
}

/// One mode of the linearized motion about the trim (a complex pair once, with positive frequency).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Mode {
    /// Position in `modes` (the index `/v1/simulate` perturbs along).
    pub index: usize,
    /// A plain name from the dominant motion, e.g. "pendulum along the wind", "sail pitch", "roll–yaw".
    pub name: String,
    /// σ + iω as [σ, ω], 1/s.
    pub eigenvalue_per_s: [f64; 2],
    /// ω ≠ 0.
    pub oscillatory: bool,
    /// 2π/ω, s (null for a real mode).
    pub period_s: Option<f64>,
    /// ln 2/(−σ), s, when the mode decays (else null).
    pub time_to_half_s: Option<f64>,
    /// ln 2/σ, s, when the mode grows (else null).
    pub time_to_double_s: Option<f64>,
    /// −σ/|λ| (1 for a decaying real mode, negative when it grows).
    pub damping_ratio: f64,
    /// |λ|, rad/s.
    pub natural_frequency_rad_s: f64,
    /// |λ| ≤ 1e-9·max|λ|: a conserved quantity or a free rotation, left out of the stability verdict.
    pub neutral: bool,
    /// Up to five largest displacement components (≥ 0.05 of the largest).
    pub components: Vec<ModeComponent>,
    /// The mode's kinetic energy by kind of motion.
    pub energy_shares: Vec<EnergyShare>,
}

fn mode(index: usize, m: &physics::Mode, modes: &physics::Modes) -> Mode {
    let position = |state: &str| modes.state_names.iter().position(|s| *s == state);
    Mode {
        index,
        name: m.name.clone(),
        eigenvalue_per_s: [m.eigenvalue_per_s.re, m.eigenvalue_per_s.im],
        oscillatory: m.oscillatory,
        period_s: m.period_s,
        time_to_half_s: m.time_to_half_s,
        time_to_double_s: m.time_to_double_s,
        damping_ratio: m.damping_ratio,
        natural_frequency_rad_s: m.natural_frequency_rad_s,
        neutral: m.neutral,
        components: m
            .components
            .iter()
            .map(|c| {
                let i = position(c.state);
                let unit = i.map_or("", |i| modes.state_units[i]);
                let (state, unit, factor) = wire_state(c.state, unit);
                let v = i
                    .and_then(|i| m.eigenvector.get(i))
                    .copied()
                    .unwrap_or_default();
                ModeComponent {
                    state,
                    unit: unit.into(),
                    value: [v.re * factor, v.im * factor],
                    relative_magnitude: c.magnitude,
                    phase_deg: c.phase_rad.to_degrees(),
                }
            })
            .collect(),
        energy_shares: m
            .energy_shares
            .iter()
            .map(|s| EnergyShare {
                motion: s.motion.into(),
                share: s.share,
            })
            .collect(),
    }
}

/// The modes of balloon + tether + sail about the trim (`"dynamics": true`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Dynamics {
    /// The mass properties used.
    pub inertia: InertiaUsed,
    /// Every mode that is not neutral decays (null when the modes could not be computed).
    pub dynamically_stable: Option<bool>,
    /// Index in `modes` of the non-neutral mode with the smallest damping ratio.
    pub least_damped_mode: Option<usize>,
    /// By decreasing real part of the eigenvalue (the least stable first).
    pub modes: Vec<Mode>,
    /// A tether with mass or drag entered as its quasi-static end-force law: the steady line's end forces as functions of where its ends are, linearized about the trim (the chord's length becomes the state `cable_chord_stretch`); the line's own inertia and the drag of its own motion are left out (docs/physics.md §12).
    pub cable_approximated: bool,
    /// With such a line: its stiffness along the chord at the trim, N/m (how hard it resists its ends moving apart; a sagging line gives way, a straight one would not). Null for the straight tether.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cable_axial_stiffness_n_m: Option<f64>,
    /// Largest acceleration the equations of motion leave at the trim, m/s² (null without modes).
    pub trim_residual_mps2: Option<f64>,
    /// Why the modes could not be computed (the equilibrium stands); null when they were.
    pub failure: Option<String>,
    /// The kind of that failure; null when the modes were computed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure_reason: Option<DynamicsReason>,
}

impl From<&DynamicsReport> for Dynamics {
    fn from(d: &DynamicsReport) -> Dynamics {
        let inertia = (&d.inertia).into();
        match &d.modes {
            Ok(m) => Dynamics {
                inertia,
                dynamically_stable: Some(m.dynamically_stable),
                least_damped_mode: m.least_damped,
                modes: m
                    .modes
                    .iter()
                    .enumerate()
                    .map(|(i, x)| mode(i, x, m))
                    .collect(),
                cable_approximated: m.cable_approximated(),
                cable_axial_stiffness_n_m: m.cable_axial_stiffness_n_m,
                trim_residual_mps2: Some(m.trim_residual_mps2),
                failure: None,
                failure_reason: None,
            },
            Err(e) => Dynamics {
                inertia,
                dynamically_stable: None,
                least_damped_mode: None,
                modes: Vec::new(),
                cable_approximated: false,
                cable_axial_stiffness_n_m: None,
                trim_residual_mps2: None,
                failure: Some(e.to_string()),
                failure_reason: dynamics_reason(e),
            },
        }
    }
}

impl Dynamics {
    /// The least-damped mode, when there is one.
    pub fn least_damped(&self) -> Option<&Mode> {
        self.least_damped_mode.and_then(|i| self.modes.get(i))
    }
}

/// Where a simulation starts: along a mode, or from named state offsets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PerturbationSpec {
    /// Index of the mode (as in the analysis' `dynamics.modes`) to start along: the real part of its eigenvector.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mode: Option<usize>,
    /// With `mode`: the largest angle (tether or attitude) of the start, degrees (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_deg: Option<f64>,
    /// Offsets of named states from the trim, in the units their names carry (e.g. `{"sail_rotation_span_y_deg": 1}`).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub states: BTreeMap<String, f64>,
}

/// One point of a gust: a uniform wind increment, linear between points, held before the first and after the last.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct GustPoint {
    /// Time from the start, s (strictly increasing).
    pub time_s: f64,
    /// Wind increment towards the east, m/s.
    #[serde(default)]
    pub east_mps: f64,
    /// Wind increment towards the north, m/s.
    #[serde(default)]
    pub north_mps: f64,
    /// Wind increment upwards, m/s.
    #[serde(default)]
    pub up_mps: f64,
}

fn default_duration() -> f64 {
    60.0
}
fn default_time_step() -> f64 {
    0.01
}
fn default_output_interval() -> f64 {
    0.1
}

/// A nonlinear simulation about the trim of a design candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateRequest {
    /// The design candidate, as for `/v1/analyze` (its `dynamics` flag is not needed).
    pub analysis: AnalysisRequest,
    /// Where the motion starts (default: at the trim; a gust then drives it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub perturbation: Option<PerturbationSpec>,
    /// A gust profile (default: none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub gust: Vec<GustPoint>,
    /// Simulated time, s (default 60).
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    /// Fixed step of the fourth-order Runge–Kutta integration, s (default 0.01).
    #[serde(default = "default_time_step")]
    pub time_step_s: f64,
    /// Interval between recorded samples, s, rounded to whole steps (default 0.1).
    #[serde(default = "default_output_interval")]
    pub output_interval_s: f64,
}

/// Caps on a simulation (blocking work: the deadline and these bound it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationLimits {
    pub max_steps: usize,
    pub max_samples: usize,
}

impl Default for SimulationLimits {
    fn default() -> Self {
        SimulationLimits {
            max_steps: 200_000,
            max_samples: 20_000,
        }
    }
}

/// The JSON pointer of a dynamics input in a simulation request; `None`
/// for the inputs a simulation request does not hold (the model's options
/// and the free-flight condition are not on it).
fn simulation_pointer(input: &DynamicsInput) -> Option<String> {
    let s = |p: &str| Some(p.to_string());
    match input {
        DynamicsInput::SimulationDuration => s("/duration_s"),
        DynamicsInput::SimulationTimeStep => s("/time_step_s"),
        DynamicsInput::SimulationOutputInterval => s("/output_interval_s"),
        DynamicsInput::GustSample(i) => Some(format!("/gust/{i}")),
        DynamicsInput::PerturbationMode => s("/perturbation/mode"),
        DynamicsInput::PerturbationAmplitude => s("/perturbation/amplitude_deg"),
        // The physics names the state without its unit; the wire's name
        // carries it, so the pointer stops at the map.
        DynamicsInput::PerturbationState(_) => s("/perturbation/states"),
        DynamicsInput::BalloonAddedMassCoefficient
        | DynamicsInput::FreeFlightAirspeed
        | DynamicsInput::FreeFlightDensity
        | DynamicsInput::FreeFlightGravity => None,
    }
}

/// An invalid dynamics input of a simulation request as its field.
pub(crate) fn invalid_simulation_input(e: &InvalidDynamicsInput) -> Failure {
    match simulation_pointer(&e.input) {
        Some(pointer) => InputError::field(pointer, e.message.clone()).into(),
        None => Failure::internal(format_args!(
            "a simulation set an input it does not hold: {e}"
        )),
    }
}

/// Prefixes every pointer of `e` (the analysis request sits at `/analysis`).
pub fn under(prefix: &str, e: InputError) -> InputError {
    match e {
        InputError::Invalid(fields) => InputError::Invalid(
            fields
                .into_iter()
                .map(|f| FieldError {
                    pointer: format!("{prefix}{}", f.pointer),
                    message: f.message,
                })
                .collect(),
        ),
        other => other,
    }
}

impl SimulateRequest {
    /// The physics' simulation input (its perturbation by physics state
    /// names, in radians), checked by the physics; `None` for the deadline.
    pub fn to_input(&self, limits: &SimulationLimits) -> Result<SimulationInput, Failure> {
        let perturbation = match &self.perturbation {
            None => Perturbation::None,
            Some(p) => match (p.mode, p.amplitude_deg, p.states.is_empty()) {
                (Some(mode), a, true) => Perturbation::Mode {
                    mode,
                    amplitude_rad: a.unwrap_or(0.1).to_radians(),
                },
                (None, None, false) => Perturbation::States(
                    p.states
                        .iter()
                        .map(|(k, v)| state_from_wire(k, *v))
                        .collect::<Result<_, InputError>>()?,
                ),
                (None, None, true) => Perturbation::None,
                (None, Some(_), _) => {
                    return Err(InputError::field(
                        "/perturbation/amplitude_deg",
                        "an amplitude goes with a `mode`",
                    )
                    .into());
                }
                (Some(_), _, false) => {
                    return Err(InputError::field(
                        "/perturbation",
                        "give a `mode` (with `amplitude_deg`) or `states`, not both",
                    )
                    .into());
                }
            },
        };
        let input = SimulationInput {
            duration_s: self.duration_s,
            time_step_s: self.time_step_s,
            output_interval_s: self.output_interval_s,
            perturbation,
            gust: Gust {
                samples: self
                    .gust
                    .iter()
                    .map(|g| GustSample {
                        time_s: g.time_s,
                        wind_mps: Vec3::new(g.east_mps, g.north_mps, g.up_mps),
                    })
                    .collect(),
            },
            max_steps: limits.max_steps,
            budget: sailtrim_physics::Budget::unlimited(),
        };
        input.check().map_err(|e| invalid_simulation_input(&e))?;
        let samples = (self.duration_s / self.output_interval_s.max(self.time_step_s)).ceil();
        if samples > limits.max_samples as f64 {
            return Err(InputError::field(
                "/output_interval_s",
                format!(
                    "{samples:.0} samples exceed the cap of {}: a longer interval or a shorter duration",
                    limits.max_samples
                ),
            )
            .into());
        }
        Ok(input)
    }
}

/// Every state a perturbation names is one of the model's, by its wire
/// name with its unit (a state given in the wrong unit is refused, not
/// converted wrongly); an unknown one is a 422 at its own key.
pub fn check_states(request: &SimulateRequest, names: &[(&str, &str)]) -> Result<(), InputError> {
    let Some(perturbation) = &request.perturbation else {
        return Ok(());
    };
    let known: Vec<String> = names.iter().map(|(n, u)| wire_state(n, u).0).collect();
    for key in perturbation.states.keys() {
        if !known.contains(key) {
            return Err(InputError::field(
                format!("/perturbation/states/{}", super::pointer_token(key)),
                format!(
                    "no state is named \"{key}\"; the states are: {}",
                    known.join(", ")
                ),
            ));
        }
    }
    Ok(())
}

/// A wire state name (`tether_angle_downwind_deg`) as the physics' name and value.
fn state_from_wire(name: &str, value: f64) -> Result<(String, f64), InputError> {
    let pointer = format!("/perturbation/states/{}", super::pointer_token(name));
    if !value.is_finite() {
        return Err(InputError::field(pointer, "must be a finite number"));
    }
    let deg = std::f64::consts::PI / 180.0;
    for (suffix, factor) in [("_deg_s", deg), ("_deg", deg), ("_mps", 1.0), ("_m", 1.0)] {
        if let Some(base) = name.strip_suffix(suffix) {
            return Ok((base.to_string(), value * factor));
        }
    }
    Err(InputError::field(
        pointer,
        "a state name ends in its unit: _deg, _deg_s, _m or _mps (e.g. sail_rotation_span_y_deg)",
    ))
}

/// One recorded instant of a simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SimulationSample {
    /// Time from the start, s.
    pub time_s: f64,
    /// Offsets from the trim, one per entry of `state_names`, in the units those names carry.
    pub state: Vec<f64>,
    /// Angle of attack of the sail, geometry axes, degrees.
    pub alpha_deg: f64,
    /// Sideslip of the sail, geometry axes, degrees.
    pub beta_deg: f64,
    /// Sail speed relative to its air, m/s.
    pub airspeed_mps: f64,
    /// Dynamic pressure at the sail, Pa.
    pub dynamic_pressure_pa: f64,
    /// Tether tension, N.
    pub tension_n: f64,
    /// Geometric altitude of the sail's centre of mass, m.
    pub sail_altitude_m: f64,
    /// Geometric altitude of the balloon, m.
    pub balloon_altitude_m: f64,
}

/// States over time from a nonlinear simulation about the trim.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct SimulateResponse {
    /// The analysis the simulation starts from (with its `dynamics`).
    pub analysis: AnalysisResponse,
    /// The states, each name carrying its unit (angles in degrees).
    pub state_names: Vec<String>,
    /// Runge–Kutta steps taken.
    pub steps: usize,
    /// The step, s.
    pub time_step_s: f64,
    /// The recorded instants.
    pub samples: Vec<SimulationSample>,
}

impl SimulateResponse {
    pub fn new(analysis: AnalysisResponse, t: &Trajectory) -> SimulateResponse {
        let wire: Vec<(String, &str, f64)> = t
            .state_names
            .iter()
            .zip(&t.state_units)
            .map(|(n, u)| wire_state(n, u))
            .collect();
        SimulateResponse {
            analysis,
            state_names: wire.iter().map(|w| w.0.clone()).collect(),
            steps: t.steps,
            time_step_s: t.time_step_s,
            samples: t
                .samples
                .iter()
                .map(|s| SimulationSample {
                    time_s: s.time_s,
                    state: s.state.iter().zip(&wire).map(|(v, w)| v * w.2).collect(),
                    alpha_deg: s.outputs.alpha_rad.to_degrees(),
                    beta_deg: s.outputs.beta_rad.to_degrees(),
                    airspeed_mps: s.outputs.airspeed_mps,
                    dynamic_pressure_pa: s.outputs.dynamic_pressure_pa,
                    tension_n: s.outputs.tension_n,
                    sail_altitude_m: s.outputs.sail_altitude_m,
                    balloon_altitude_m: s.outputs.balloon_altitude_m,
                })
                .collect(),
        }
    }

    /// The samples as CSV: `time_s`, each state, then the outputs.
    pub fn to_csv(&self) -> Result<String, csv::Error> {
        let mut w = csv::Writer::from_writer(Vec::new());
        let mut header = vec!["time_s".to_string()];
        header.extend(self.state_names.iter().cloned());
        header.extend(
            [
                "alpha_deg",
                "beta_deg",
                "airspeed_mps",
                "dynamic_pressure_pa",
                "tension_n",
                "sail_altitude_m",
                "balloon_altitude_m",
            ]
            .map(String::from),
        );
        w.write_record(&header)?;
        for s in &self.samples {
            let mut row = vec![s.time_s.to_string()];
            row.extend(s.state.iter().map(f64::to_string));
            row.extend(
                [
                    s.alpha_deg,
                    s.beta_deg,
                    s.airspeed_mps,
                    s.dynamic_pressure_pa,
                    s.tension_n,
                    s.sail_altitude_m,
                    s.balloon_altitude_m,
                ]
                .map(|v| v.to_string()),
            );
            w.write_record(&row)?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| csv::Error::from(e.into_error()))?;
        Ok(String::from_utf8_lossy(&bytes).into_owned())
    }

    /// The angles over time (degrees), one series each, for the plot.
    pub fn angle_series(&self) -> Vec<(String, Vec<(f64, f64)>)> {
        self.state_names
            .iter()
            .enumerate()
            .filter(|(_, n)| n.ends_with("_deg"))
            .map(|(i, n)| {
                (
                    n.clone(),
                    self.samples
                        .iter()
                        .map(|s| (s.time_s, s.state.get(i).copied().unwrap_or(f64::NAN)))
                        .collect(),
                )
            })
            .collect()
    }
}
