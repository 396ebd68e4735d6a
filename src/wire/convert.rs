//! The one conversion from an [`AnalysisRequest`] to the physics: wire types
//! become physics types without checks of their own, the physics validates
//! ([`Inputs::validate`] before the lattice is built, [`Problem::new`]
//! after), and every [`Input`] it names is mapped here to the request's JSON
//! pointer. Only the request's *shape* is checked here: which of two
//! alternative fields was given.

use std::collections::BTreeMap;

use sailtrim_physics::Stopped;
use sailtrim_physics::Vec3;
use sailtrim_physics::analysis::{DynamicsRequest, Options};
use sailtrim_physics::atmosphere::GravityModel;
use sailtrim_physics::dynamics::InertiaInput;
use sailtrim_physics::equilibrium::avl_st::{AvlStError, parse_avl_st};
use sailtrim_physics::equilibrium::optimum::ControlVariable as PhysicsVariable;
use sailtrim_physics::equilibrium::{
    BalloonMass, BalloonSpec, ControlMode as PhysicsMode, DerivativeAxes as PhysicsAxes,
    DerivativeModel, Input, Inputs, InvalidInput, LatticeAero, Problem, SailAero, SailBody,
    SolverOptions,
};
use sailtrim_physics::geometry::GeometryLimits;
use sailtrim_physics::tether::Cable;
use sailtrim_physics::vlm::{Budget, VlmError};
use sailtrim_physics::wind::{WindProfile, WindRow as PhysicsWindRow};

use super::request::{
    AeroModelKind, AnalysisRequest, Control, ControlMode, ControlVariable, DEFAULT_ELEVATOR,
    DerivativeAxes, Derivatives, WindRow,
};
use super::sounding;
use super::warning::Warning;
use super::{FieldError, InputError, pointer_token};
use crate::lattices::{BuildError, SystemSource};

/// Limits the edge enforces on a request.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisLimits {
    pub geometry: GeometryLimits,
    pub max_wind_rows: usize,
    pub max_iterations: usize,
}

impl Default for AnalysisLimits {
    fn default() -> Self {
        AnalysisLimits {
            geometry: GeometryLimits::default(),
            max_wind_rows: 1000,
            max_iterations: 200,
        }
    }
}

/// Why a request has no problem to solve.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConvertError {
    #[error(transparent)]
    Input(#[from] InputError),
    /// Building the lattice ran out of its budget (deadline or
    /// cancellation): the request may be fine, there was no time to find out.
    #[error(transparent)]
    Stopped(#[from] Stopped),
}

/// The largest meteorological direction accepted, in either sense. Far above
/// it a float cannot tell directions apart (its spacing passes 360° near
/// 1e16), and no data source writes more than one turn.
const MAX_DIRECTION_DEG: f64 = 3600.0;

/// A validated problem, how to analyse it, and what the conversion
/// approximated (the response's `warnings`).
#[derive(Debug, Clone)]
pub struct Converted {
    pub problem: Problem,
    pub options: Options,
    pub warnings: Vec<Warning>,
    /// The sounding the wind table was read from, as read (`None` for
    /// `wind.profile` rows): the response's `wind_source` without reading
    /// the text again.
    pub sounding: Option<sounding::SoundingSource>,
}

impl AnalysisRequest {
    /// Validates and converts, taking the factored lattice from `systems`
    /// (a sweep shares one factorization between points of one geometry)
    /// and giving up on its build when `budget` runs out. Called only by
    /// [`crate::run::convert`].
    pub fn to_problem_with(
        &self,
        limits: &AnalysisLimits,
        systems: &dyn SystemSource,
        budget: &Budget,
    ) -> Result<Converted, ConvertError> {
        let mut errors = Vec::new();
        let mut source = None;
        let inputs = self.inputs(limits, &mut errors, &mut source);
        let mut options = self.options();
        if self.dynamics {
            options.dynamics = self
                .inertia_input(&mut errors)
                .map(|inertia| DynamicsRequest {
                    inertia,
                    ..DynamicsRequest::default()
                });
        }
        // The rules that need no lattice first: a bad request costs no meshing.
        if let Some(Err(e)) = inputs.as_ref().map(Inputs::validate) {
            errors.extend(self.fields(&e));
        }
        if let Err(e) = options.solver.check(limits.max_iterations) {
            errors.extend(self.fields(&e));
        }
        let (Some(inputs), true) = (inputs, errors.is_empty()) else {
            return Err(InputError::Invalid(errors).into());
        };
        let mut warnings = Vec::new();
        let aero = self.aero(
            limits,
            systems,
            budget,
            inputs.sail.center_of_mass_m,
            &mut warnings,
        )?;
        let problem = Problem::new(inputs, aero).map_err(|e| self.invalid(&e))?;
        if options.search.is_some() && !problem.aero.has_elevator() {
            return Err(InputError::field(
                "/control/mode",
                "a sail without an elevator trims itself: there is no control setting to search; use the `elevator` mode with value 0",
            )
            .into());
        }
        Ok(Converted {
            problem,
            options,
            warnings,
            sounding: source,
        })
    }

    /// The sail's inertia input for the dynamics; `None` (with the shape
    /// error) when both forms are given.
    pub fn inertia_input(&self, shape: &mut Vec<FieldError>) -> Option<InertiaInput> {
        match (&self.sail.inertia_kg_m2, &self.sail.mass_avl) {
            (Some(t), None) => Some(InertiaInput::Components(t.components())),
            (None, Some(text)) => Some(InertiaInput::AvlMass(text.clone())),
            (None, None) => Some(InertiaInput::Estimate),
            (Some(_), Some(_)) => {
                shape.push(field(
                    "/sail",
                    "give at most one of `inertia_kg_m2` or `mass_avl`",
                ));
                None
            }
        }
    }

    /// The physics' issues as the request's fields.
    pub fn invalid(&self, e: &InvalidInput) -> InputError {
        InputError::Invalid(self.fields(e))
    }

    fn fields(&self, e: &InvalidInput) -> Vec<FieldError> {
        e.issues
            .iter()
            .map(|i| FieldError {
                pointer: self.pointer(&i.input),
                message: match &i.input {
                    // A listing's coefficients have no field of their own.
                    Input::Derivative(name) if self.derivatives_from_avl_st() => {
                        format!("{name} (from the listing): {}", i.message)
                    }
                    _ => i.message.clone(),
                },
            })
            .collect()
    }

    /// Whether the derivative model comes from an AVL `ST` listing.
    fn derivatives_from_avl_st(&self) -> bool {
        self.aero_model
            .as_ref()
            .is_some_and(|m| m.derivatives_avl_st.is_some())
    }

    /// Where `input` lives in this request.
    fn pointer(&self, input: &Input) -> String {
        let s = |p: &str| p.to_string();
        match input {
            Input::SailMass => s("/sail/mass_kg"),
            Input::SailCenterOfMass => s("/sail/center_of_mass_m"),
            Input::SailTetherPoint => s("/sail/tether_point_m"),
            Input::SailClMax => s("/sail/cl_max"),
            Input::SailSectionClMax => s("/sail/section_cl_max"),
            Input::SailElevatorLimit => s("/sail/elevator_limit_deg"),
            Input::SailInertia => s("/sail/inertia_kg_m2"),
            // The line is in the message: a pointer cannot enter a string.
            Input::SailMassFile { .. } => s("/sail/mass_avl"),
            Input::SailElevatorControl => s("/sail/elevator_control"),
            Input::SailFixedControl(name) => {
                format!("/sail/controls_deg/{}", pointer_token(name))
            }
            Input::BalloonMass => s("/balloon/mass_kg"),
            Input::BalloonFloatAltitude => s("/balloon/float_altitude_m"),
            // The field the request gave the size by.
            Input::BalloonSize if self.balloon.radius_m.is_some() => s("/balloon/radius_m"),
            Input::BalloonSize => s("/balloon/volume_m3"),
            Input::BalloonDragCoefficient => s("/balloon/drag_coefficient"),
            Input::TetherLength => s("/tether/length_m"),
            Input::TetherLinearDensity => s("/tether/linear_density_kg_m"),
            Input::TetherDiameter => s("/tether/diameter_m"),
            Input::TetherNormalDrag => s("/tether/normal_drag_coefficient"),
            Input::TetherTangentialDrag => s("/tether/tangential_drag_coefficient"),
            Input::TetherSteps => s("/tether/steps"),
            Input::Wind | Input::WindRow { .. } if self.wind.sounding.is_some() => {
                s(sounding::TEXT_POINTER)
            }
            Input::Wind => s("/wind/profile"),
            Input::WindRow { row, field } => self.wind_pointer(*row, field),
            Input::ControlMode => s("/control/mode"),
            Input::ControlValue => s("/control/value"),
            Input::Derivative(_) if self.derivatives_from_avl_st() => {
                s("/aero_model/derivatives_avl_st")
            }
            Input::Derivative(name) => format!("/aero_model/derivatives/{name}"),
            Input::GravitationalConstant => s("/constants/gravitational_constant"),
            Input::EarthMass => s("/constants/earth_mass_kg"),
            Input::EarthRadius => s("/constants/earth_radius_m"),
            Input::Mach => s("/aero_model/mach"),
            Input::SolverMaxIterations => s("/solver/max_iterations"),
            Input::SolverTolerance => s("/solver/tolerance"),
            Input::SolverContinuationSteps => s("/solver/continuation_steps"),
        }
    }

    /// A wind row's field, named as the row gave it (a speed/direction row
    /// has no `east_mps`: its components are the whole row's).
    fn wind_pointer(&self, row: usize, field: &str) -> String {
        let by_components = matches!(
            self.wind.profile.get(row),
            Some(WindRow::Components(_)) | None
        );
        match field {
            "east_mps" | "north_mps" if by_components => format!("/wind/profile/{row}/{field}"),
            "altitude_m" => format!("/wind/profile/{row}/altitude_m"),
            _ => format!("/wind/profile/{row}"),
        }
    }

    /// Everything but the aerodynamics, unchecked (the physics checks);
    /// `None` when the request's shape leaves a part undefined.
    fn inputs(
        &self,
        limits: &AnalysisLimits,
        shape: &mut Vec<FieldError>,
        source: &mut Option<sounding::SoundingSource>,
    ) -> Option<Inputs> {
        let s = &self.sail;
        let b = &self.balloon;
        let mass = match (b.mass_kg, b.float_altitude_m) {
            (Some(m), None) => Some(BalloonMass::Given(m)),
            (None, Some(h)) => Some(BalloonMass::FloatAltitude(h)),
            _ => {
                shape.push(field(
                    "/balloon",
                    "give exactly one of `mass_kg` or `float_altitude_m`",
                ));
                None
            }
        };
        let volume = match (b.volume_m3, b.radius_m) {
            (Some(v), None) => Some(v),
            (None, Some(r)) => Some(4.0 / 3.0 * std::f64::consts::PI * r.powi(3)),
            _ => {
                shape.push(field(
                    "/balloon",
                    "give exactly one of `volume_m3` or `radius_m`",
                ));
                None
            }
        };
        let wind = match &self.wind.sounding {
            None => self.wind_profile(limits, shape),
            Some(_) if !self.wind.profile.is_empty() => {
                shape.push(field(
                    "/wind",
                    "give exactly one of `profile` or `sounding`",
                ));
                None
            }
            Some(text) => match sounding::profile(text, limits.max_wind_rows) {
                Ok((profile, read)) => {
                    *source = Some(read);
                    Some(profile)
                }
                Err(e) => {
                    shape.push(e);
                    None
                }
            },
        };
        let control = self.control_mode(shape);
        let t = &self.tether;
        Some(Inputs {
            sail: SailBody {
                mass_kg: s.mass_kg,
                center_of_mass_m: Vec3::from(s.center_of_mass_m),
                tether_point_m: Vec3::from(s.tether_point_m),
                cl_max: s.cl_max,
                section_cl_max: s.section_cl_max,
                elevator_limit_rad: s.elevator_limit_deg.to_radians(),
            },
            balloon: BalloonSpec {
                mass: mass?,
                volume_m3: volume?,
                drag_coefficient: b.drag_coefficient,
            },
            tether_length_m: t.length_m,
            cable: Some(Cable {
                linear_density_kg_m: t.linear_density_kg_m,
                diameter_m: t.diameter_m,
                normal_drag_coefficient: t.normal_drag_coefficient,
                tangential_drag_coefficient: t.tangential_drag_coefficient,
                steps: t.steps,
            })
            .filter(|c| !c.is_ideal()),
            wind: wind?,
            control: control?,
            gravity: self.gravity(),
        })
    }

    fn wind_profile(
        &self,
        limits: &AnalysisLimits,
        shape: &mut Vec<FieldError>,
    ) -> Option<WindProfile> {
        let rows = self
            .wind
            .profile
            .iter()
            .map(|r| match *r {
                WindRow::Components(c) => PhysicsWindRow {
                    altitude_m: c.altitude_m,
                    east_mps: c.east_mps,
                    north_mps: c.north_mps,
                },
                WindRow::SpeedDirection(d) => {
                    PhysicsWindRow::from_speed_direction(d.altitude_m, d.speed_mps, d.direction_deg)
                }
            })
            .collect();
        let speeds = self
            .wind
            .profile
            .iter()
            .enumerate()
            .filter_map(|(i, r)| match r {
                WindRow::SpeedDirection(d)
                    if !(d.speed_mps.is_finite()
                        && d.speed_mps >= 0.0
                        && d.direction_deg.abs() <= MAX_DIRECTION_DEG) =>
                {
                    Some(field(
                        format!("/wind/profile/{i}"),
                        "speed_mps must be a finite number ≥ 0 and direction_deg within ±3600°",
                    ))
                }
                _ => None,
            });
        let bad: Vec<FieldError> = speeds.collect();
        if !bad.is_empty() {
            shape.extend(bad);
            return None;
        }
        match WindProfile::new(rows, limits.max_wind_rows) {
            Ok(w) => Some(w),
            Err(e) => {
                let pointer = match e.row() {
                    Some((row, f)) => self.wind_pointer(row, f),
                    None => "/wind/profile".into(),
                };
                shape.push(field(pointer, e.to_string()));
                None
            }
        }
    }

    /// The control's mode and value; `max_cross_wind_drift` holds a placeholder
    /// inside the limits (the search replaces it).
    fn control_mode(&self, shape: &mut Vec<FieldError>) -> Option<PhysicsMode> {
        let Control {
            mode,
            value,
            variable,
        } = self.control;
        let value = match (mode, value, variable) {
            (ControlMode::MaxCrossWindDrift, None, _) => 0.0,
            (ControlMode::MaxCrossWindDrift, Some(_), _) => {
                shape.push(field(
                    "/control/value",
                    "max_cross_wind_drift finds the setting itself: give `variable`, not `value`",
                ));
                return None;
            }
            (_, _, Some(_)) => {
                shape.push(field(
                    "/control/variable",
                    "only the max_cross_wind_drift mode takes a `variable`",
                ));
                return None;
            }
            (_, None, None) => {
                shape.push(field("/control/value", "the mode's setting is required"));
                return None;
            }
            (_, Some(v), None) => v,
        };
        Some(match mode {
            ControlMode::Alpha => PhysicsMode::Alpha(value.to_radians()),
            ControlMode::Cl => PhysicsMode::LiftCoefficient(value),
            ControlMode::Elevator | ControlMode::MaxCrossWindDrift => {
                PhysicsMode::Elevator(value.to_radians())
            }
        })
    }

    fn gravity(&self) -> GravityModel {
        let mut g = GravityModel::default();
        if let Some(c) = &self.constants {
            g.gravitational_constant = c.gravitational_constant.unwrap_or(g.gravitational_constant);
            g.earth_mass_kg = c.earth_mass_kg.unwrap_or(g.earth_mass_kg);
            g.earth_radius_m = c.earth_radius_m.unwrap_or(g.earth_radius_m);
        }
        g
    }

    fn options(&self) -> Options {
        let mut solver = SolverOptions::default();
        if let Some(sv) = &self.solver {
            solver.max_iterations = sv.max_iterations.unwrap_or(solver.max_iterations);
            solver.tolerance = sv.tolerance.unwrap_or(solver.tolerance);
            solver.continuation_steps = sv.continuation_steps.unwrap_or(solver.continuation_steps);
        }
        let search = (self.control.mode == ControlMode::MaxCrossWindDrift).then(|| {
            match self.control.variable.unwrap_or_default() {
                ControlVariable::Cl => PhysicsVariable::LiftCoefficient,
                ControlVariable::Alpha => PhysicsVariable::Alpha,
                ControlVariable::Elevator => PhysicsVariable::Elevator,
            }
        });
        Options {
            solver,
            search,
            compare_massless: self.tether.compare_massless,
            closed_form: false,
            dynamics: None,
        }
    }

    /// The aerodynamic model: the factored lattice of the geometry, or the
    /// derivatives; what it approximates goes to `warnings`.
    fn aero(
        &self,
        limits: &AnalysisLimits,
        systems: &dyn SystemSource,
        budget: &Budget,
        center_of_mass_m: Vec3,
        warnings: &mut Vec<Warning>,
    ) -> Result<SailAero, ConvertError> {
        let model = self.aero_model.clone().unwrap_or_default();
        match model.model {
            AeroModelKind::Vlm => {
                let geometry = self.sail.geometry.as_ref().ok_or_else(|| {
                    InputError::field(
                        "/sail/geometry",
                        "the `vlm` aerodynamic model needs the sail's geometry",
                    )
                })?;
                let converted = geometry.to_geometry("/sail/geometry", &limits.geometry)?;
                warnings.extend(converted.warnings.iter().cloned());
                let mach = model.mach.or(converted.avl_mach).unwrap_or(0.0);
                let system = systems
                    .system(
                        &converted.geometry,
                        mach,
                        model.trailing_leg_forces,
                        &limits.geometry,
                        budget,
                    )
                    .map_err(|e| match e {
                        BuildError::Vlm(VlmError::Stopped(s)) => ConvertError::Stopped(s),
                        BuildError::Geometry(g) => {
                            geometry.lattice_error(&g, "/sail/geometry").into()
                        }
                        BuildError::Vlm(VlmError::MachOutOfRange { mach }) => InputError::field(
                            if model.mach.is_some() {
                                "/aero_model/mach"
                            } else {
                                "/sail/geometry/avl"
                            },
                            format!("must be within [0, 0.9), got {mach}"),
                        )
                        .into(),
                        BuildError::Vlm(v) => {
                            InputError::field("/sail/geometry", v.to_string()).into()
                        }
                    })?;
                let s = &self.sail;
                let fixed: BTreeMap<String, f64> = s
                    .controls_deg
                    .iter()
                    .map(|(k, v)| (k.clone(), v.to_radians()))
                    .collect();
                let lattice = LatticeAero::new(
                    system,
                    &s.elevator_control,
                    s.elevator_control != DEFAULT_ELEVATOR,
                    &fixed,
                    center_of_mass_m,
                )
                .map_err(|e| self.invalid(&e))?;
                Ok(SailAero::Lattice(Box::new(lattice)))
            }
            AeroModelKind::Derivatives if model.trailing_leg_forces => Err(InputError::field(
                "/aero_model/trailing_leg_forces",
                "applies to the `vlm` model only: a derivative table's rate derivatives already hold whatever forces they were computed with",
            )
            .into()),
            AeroModelKind::Derivatives => match (&model.derivatives, &model.derivatives_avl_st) {
                (Some(d), None) => Ok(SailAero::Derivatives(derivative_model(d, center_of_mass_m))),
                (None, Some(text)) => {
                    let (d, warning) = self.avl_st_model(text, center_of_mass_m)?;
                    warnings.push(warning);
                    Ok(SailAero::Derivatives(d))
                }
                _ => Err(InputError::field(
                    "/aero_model",
                    "the `derivatives` model needs exactly one of `derivatives` (the coefficients) or `derivatives_avl_st` (AVL's ST listing)",
                )
                .into()),
            },
        }
    }
}

impl AnalysisRequest {
    /// The derivative model of an AVL `ST` listing, with the elevator the
    /// listing's control named `sail.elevator_control` (or its only control
    /// while that is the default name), and the warning of what the
    /// linearisation leaves out.
    fn avl_st_model(
        &self,
        text: &str,
        center_of_mass_m: Vec3,
    ) -> Result<(DerivativeModel, Warning), InputError> {
        const AT: &str = "/aero_model/derivatives_avl_st";
        let listing = |e: AvlStError| InputError::field(AT, format!("AVL ST listing: {e}"));
        let st = parse_avl_st(text).map_err(listing)?;
        let name = &self.sail.elevator_control;
        let named = st.controls.iter().any(|c| &c.name == name);
        let elevator = (named || name != DEFAULT_ELEVATOR).then_some(name.as_str());
        let model = st
            .derivative_model(elevator, center_of_mass_m)
            .map_err(|e| match e {
                AvlStError::UnknownControl { .. } | AvlStError::AmbiguousElevator { .. } => {
                    InputError::field("/sail/elevator_control", format!("AVL ST listing: {e}"))
                }
                other => listing(other),
            })?;
        let run = |n: &str| st.value(n).map_or("?".to_string(), |v| format!("{v}"));
        // A model was made, so one of the listing's controls (if any) is the elevator.
        let others = st.controls.len().saturating_sub(1);
        let mut message = format!(
            "AVL's derivatives are a linearisation about its run at alpha = {}°, beta = {}° \
             (CL = {}): away from it the forces and moments are linear in alpha, beta and the \
             elevator; the drag is AVL's CDff + CDvis there, extended as CD0 + k·CL² with \
             k = 1/(π·AR·e) from AVL's span efficiency, with no elevator drag term; the rate \
             derivatives are not used by the static equilibrium",
            run("Alpha"),
            run("Beta"),
            run("CLtot"),
        );
        if others > 0 {
            message.push_str(&format!(
                "; the listing's other {others} control(s) stay at the run's deflections"
            ));
        }
        Ok((model, Warning::field(AT, message)))
    }
}

fn field(pointer: impl Into<String>, message: impl Into<String>) -> FieldError {
    FieldError {
        pointer: pointer.into(),
        message: message.into(),
    }
}

/// The wire's derivative table as the physics' model: moments about
/// `moment_reference_m` (the centre of mass when absent), loads about the
/// centre of mass.
fn derivative_model(d: &Derivatives, center_of_mass_m: Vec3) -> DerivativeModel {
    DerivativeModel {
        area_m2: d.reference_area_m2,
        chord_m: d.reference_chord_m,
        span_m: d.reference_span_m,
        axes: match d.axes {
            DerivativeAxes::Stability => PhysicsAxes::Stability,
            DerivativeAxes::Body => PhysicsAxes::Body,
        },
        moment_reference_m: d.moment_reference_m.map_or(center_of_mass_m, Vec3::from),
        center_of_mass_m,
        cl0: d.CL0,
        cl_alpha: d.CL_alpha_per_rad,
        cl_beta: d.CL_beta_per_rad,
        cl_de: d.CL_elevator_per_rad,
        cd0: d.CD0,
        k: d.k,
        cd_de2: d.CD_elevator2_per_rad2,
        cy0: d.CY0,
        cy_alpha: d.CY_alpha_per_rad,
        cy_beta: d.CY_beta_per_rad,
        cy_de: d.CY_elevator_per_rad,
        roll0: d.Cl0,
        roll_alpha: d.Cl_alpha_per_rad,
        roll_beta: d.Cl_beta_per_rad,
        roll_de: d.Cl_elevator_per_rad,
        pitch0: d.Cm0,
        pitch_alpha: d.Cm_alpha_per_rad,
        pitch_beta: d.Cm_beta_per_rad,
        pitch_de: d.Cm_elevator_per_rad,
        yaw0: d.Cn0,
        yaw_alpha: d.Cn_alpha_per_rad,
        yaw_beta: d.Cn_beta_per_rad,
        yaw_de: d.Cn_elevator_per_rad,
    }
}
