//! Dynamic stability about the trim (issue 13): the modes of balloon +
//! tether + sail, the nonlinear simulation of the same equations, and the
//! sail alone in free flight (the check against AVL's eigenmodes).
//!
//! - [`model`]: states, constraint and equations of motion (its docs hold
//!   the state table and the modelling choices);
//! - [`linear`]: the state matrix and the eigenproblem;
//! - [`simulate`]: fourth-order Runge–Kutta integration;
//! - [`inertia`]: mass properties (caller's tensor, AVL `.mass` text, or a
//!   planform estimate).
//!
//! Entry points: [`modes`] and [`simulate`] take a problem, its converged
//! equilibrium and the inertia input; [`Dynamics`] builds the model once for
//! several uses; [`free_flight_modes`] trims the sail in level flight and
//! linearizes it without tether and balloon.
//!
//! Conventions: SI, radians; eigenvalues in 1/s; positions east–north–up in
//! a frame moving with the balloon's trim ground velocity; sail rotations
//! and rates in body axes F (x forward along the chord, y up the span
//! towards the tether end, z the wing normal).
//!
//! Stability verdict: `dynamically_stable` is true when every mode that is
//! not neutral has a negative real part. A mode is *neutral* when
//! `|λ| ≤ 1e-9·max|λ|` (a conserved quantity or a free rotation, e.g. the
//! heading of a sail in free flight); neutral modes are listed and flagged
//! but do not decide. An undamped oscillation (`Re λ = 0`, `Im λ ≠ 0`) is
//! not neutral and makes the verdict false. The horizontal position of the
//! whole system, on which no force depends, is left out of the eigenproblem
//! altogether (it would only add two zeros).

pub mod cable;
mod error;
pub mod inertia;
mod linear;
pub mod model;
mod simulate;

use nalgebra::{Complex, DMatrix, DVector, Matrix3};

pub use error::{Chart, DynamicsError, DynamicsInput, InvalidDynamicsInput};
pub use inertia::{AvlMass, Inertia, InertiaError, InertiaInput, InertiaSource, parse_avl_mass};
pub use model::{ForceSwitches, Outputs, RateDerivatives};
pub use simulate::{Gust, GustSample, Perturbation, Sample, SimulationInput, Trajectory};

use crate::equilibrium::{Equilibrium, Input, InvalidInput, Problem, SailAero};
use crate::frames::{Rotation, geometry_to_body};
use crate::vector::{Vec2, Vec3};
use model::{Air, BalloonBody, Configuration, FreeFlight, Model, SailRigidBody, Tether};

/// Whether the balloon moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BalloonMotion {
    #[default]
    Free,
    /// Held in place (a check: the sail then swings below a fixed point).
    Fixed,
}

/// Choices of the dynamic model; the defaults are the physical model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsOptions {
    pub forces: ForceSwitches,
    pub balloon: BalloonMotion,
    /// Added-mass coefficient of the balloon (½ for a sphere).
    pub balloon_added_mass_coefficient: f64,
    /// Rate derivatives of the derivative aerodynamic model (the lattice
    /// computes its own).
    pub rate_derivatives: RateDerivatives,
}

impl Default for DynamicsOptions {
    fn default() -> Self {
        DynamicsOptions {
            forces: ForceSwitches {
                aerodynamics: true,
                balloon_drag: true,
                near_field_forces: false,
            },
            balloon: BalloonMotion::Free,
            balloon_added_mass_coefficient: 0.5,
            rate_derivatives: RateDerivatives::default(),
        }
    }
}

/// The trim the dynamics linearizes about (built from an [`Equilibrium`], or
/// by hand for checks).
#[derive(Debug, Clone, PartialEq)]
pub struct OperatingPoint {
    /// Balloon altitude, m.
    pub balloon_altitude_m: f64,
    pub balloon_mass_kg: f64,
    /// The balloon's ground velocity (east, north), m/s: the moving frame's.
    pub frame_velocity_mps: Vec2,
    /// Unit vector from the balloon to the tether point, east–north–up.
    pub tether_direction: Vec3,
    /// Straight length between balloon and tether point, m.
    pub tether_length_m: f64,
    /// `E[c]F` of the sail.
    pub body_to_enu: Rotation,
    pub elevator_rad: f64,
    /// Wind direction at the balloon (east, north; unit): the "along the wind" axis.
    pub wind_direction: Vec2,
    /// A line with mass or drag, which enters as its quasi-static end-force
    /// law (the line's own inertia and motion left out): where that law is
    /// taken. `None` for the straight massless line.
    pub cable: Option<CableTrim>,
}

/// The ends of a line with mass or drag at the trim.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableTrim {
    /// The line's pull on the sail at the attachment (up the line), N.
    pub pull_on_sail_n: Vec3,
    /// The attachment's altitude, m.
    pub attachment_altitude_m: f64,
}

impl OperatingPoint {
    /// The operating point of a converged equilibrium of `problem`.
    pub fn from_equilibrium(problem: &Problem, eq: &Equilibrium) -> OperatingPoint {
        let s = &eq.state;
        let ox = s.o_frame().x;
        let mut point = OperatingPoint {
            balloon_altitude_m: s.balloon_altitude_m,
            balloon_mass_kg: eq.balloon_mass_kg,
            frame_velocity_mps: s.wind_balloon_mps + s.drift_mps,
            tether_direction: s.tension_at_sail_n.normalize(),
            tether_length_m: problem.tether_length_m,
            body_to_enu: s.body_to_enu,
            elevator_rad: s.elevator_rad,
            wind_direction: ox,
            cable: None,
        };
        if let Some(line) = &s.cable {
            // The chord from the balloon to the attachment.
            let chord = -Vec3::new(
                line.top_m.x,
                line.top_m.y,
                line.top_m.z - s.tether_point_altitude_m,
            );
            point.tether_direction = chord.normalize();
            point.tether_length_m = chord.norm();
            point.cable = Some(CableTrim {
                pull_on_sail_n: -s.tension_at_sail_n,
                attachment_altitude_m: s.tether_point_altitude_m,
            });
        }
        point
    }
}

/// One mode's share of the kinetic energy in one kind of motion.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionShare {
    /// `balloon_along_wind`, `balloon_across_wind`, `balloon_vertical`,
    /// `sail_along_wind`, `sail_across_wind`, `sail_vertical` (CM
    /// translation), `sail_rotation_chord_x`, `…_span_y`, `…_normal_z`.
    pub motion: &'static str,
    /// Fraction of the mode's kinetic energy, 0–1.
    pub share: f64,
}

impl MotionShare {
    fn new(motion: &'static str, energy: f64) -> MotionShare {
        MotionShare {
            motion,
            share: energy,
        }
    }
}

/// One displacement component of a mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeComponent {
    pub state: &'static str,
    /// Relative to the largest component, in metres of motion of a material
    /// point (tether angle × ℓ; sail rotation × half span, or × chord about
    /// the span); 1 for the largest.
    pub magnitude: f64,
    /// Phase relative to the largest component, rad.
    pub phase_rad: f64,
}

/// One mode (a complex pair is reported once, with positive frequency).
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// `σ + iω`, 1/s.
    pub eigenvalue_per_s: Complex<f64>,
    /// Plain name from the dominant motion.
    pub name: String,
    pub oscillatory: bool,
    /// `2π/ω`, s (oscillatory modes).
    pub period_s: Option<f64>,
    /// `ln 2/(−σ)`, s, when it decays.
    pub time_to_half_s: Option<f64>,
    /// `ln 2/σ`, s, when it grows.
    pub time_to_double_s: Option<f64>,
    /// `−σ/|λ|`.
    pub damping_ratio: f64,
    /// `|λ|`, rad/s.
    pub natural_frequency_rad_s: f64,
    pub neutral: bool,
    pub energy_shares: Vec<MotionShare>,
    /// Up to five largest displacement components (≥ 0.05 of the largest).
    pub components: Vec<ModeComponent>,
    /// The eigenvector over all states (zero on those left out), scaled so
    /// that its largest displacement component (in metres of motion) is 1.
    pub eigenvector: Vec<Complex<f64>>,
}

/// The modal analysis of a trim.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// By decreasing real part (the least stable first).
    pub modes: Vec<Mode>,
    pub dynamically_stable: bool,
    /// Index of the non-neutral mode with the smallest damping ratio.
    pub least_damped: Option<usize>,
    pub state_names: Vec<&'static str>,
    pub state_units: Vec<&'static str>,
    /// `∂ẋ/∂x` over all states (row: derivative of state i).
    pub state_matrix: DMatrix<f64>,
    /// The states the eigenproblem keeps (indices into the state names).
    pub active_states: Vec<usize>,
    pub inertia: Inertia,
    /// With a cable of mass or drag (its quasi-static end-force law): its
    /// stiffness along the chord at the trim, N/m; `None` for the straight line.
    pub cable_axial_stiffness_n_m: Option<f64>,
    /// Largest acceleration the equations leave at the trim, m/s².
    pub trim_residual_mps2: f64,
}

/// The model of one trim, built once.
pub struct Dynamics<'a> {
    model: Model<'a>,
    inertia: Inertia,
    trim_residual_mps2: f64,
}

/// The mass properties of `problem`'s sail from `input`, checked against
/// the sail's own mass and centre of mass, each failure naming its input
/// ([`Input::SailInertia`] for the tensor or a missing planform,
/// [`Input::SailMassFile`] for the mass file's text). Cheap: the analysis
/// calls it before solving, so a bad tensor costs no solve.
pub fn resolve_inertia(problem: &Problem, input: &InertiaInput) -> Result<Inertia, InvalidInput> {
    let sail = &problem.sail;
    let blame = |e: &InertiaError| match (input, e) {
        (InertiaInput::AvlMass(_), InertiaError::MassFile { line, .. }) => {
            Input::SailMassFile { line: Some(*line) }
        }
        (InertiaInput::AvlMass(_), _) => Input::SailMassFile { line: None },
        _ => Input::SailInertia,
    };
    let inertia = inertia::resolve(
        input,
        sail.mass_kg,
        sail.center_of_mass_m,
        problem.aero.lattice(),
    )
    .map_err(|e| InvalidInput::one(blame(&e), e.to_string()))?;
    if (inertia.mass_kg - sail.mass_kg).abs() > 1e-3 * sail.mass_kg
        || (inertia.center_of_mass_m - sail.center_of_mass_m).norm() > 1e-3
    {
        return Err(InvalidInput::one(
            Input::SailMassFile { line: None },
            format!(
                "the mass file's mass {:.4} kg and centre of mass ({:.4}, {:.4}, {:.4}) m differ from the sail's {:.4} kg at ({:.4}, {:.4}, {:.4}) m",
                inertia.mass_kg,
                inertia.center_of_mass_m.x,
                inertia.center_of_mass_m.y,
                inertia.center_of_mass_m.z,
                sail.mass_kg,
                sail.center_of_mass_m.x,
                sail.center_of_mass_m.y,
                sail.center_of_mass_m.z
            ),
        ));
    }
    Ok(inertia)
}

/// Relative tolerance on the trim's residual acceleration (of g0).
const TRIM_TOLERANCE: f64 = 1e-6;

fn rigid_body(
    aero: &SailAero,
    inertia: &Inertia,
    tether_point_m: Vec3,
) -> Result<SailRigidBody, DynamicsError> {
    let inertia_body = inertia.tensor_body();
    let inertia_body_inv = inertia_body
        .try_inverse()
        .ok_or(DynamicsError::SingularInertia)?;
    let cm = inertia.center_of_mass_m;
    let reference = match aero {
        SailAero::Lattice(l) => l.system.lattice().reference.point_m,
        SailAero::Derivatives(_) => cm,
    };
    Ok(SailRigidBody {
        mass_kg: inertia.mass_kg,
        inertia_body,
        inertia_body_inv,
        arm_body_m: geometry_to_body(tether_point_m - cm),
        reference_arm_body_m: geometry_to_body(reference - cm),
        center_of_mass_m: cm,
    })
}

impl Modes {
    /// Whether a cable with mass or drag entered as its quasi-static
    /// end-force law (see [`cable`]).
    pub fn cable_approximated(&self) -> bool {
        self.cable_axial_stiffness_n_m.is_some()
    }
}

impl<'a> Dynamics<'a> {
    /// The tethered model of `problem` about its equilibrium `eq`.
    pub fn new(
        problem: &'a Problem,
        eq: &Equilibrium,
        inertia: &InertiaInput,
        options: &DynamicsOptions,
    ) -> Result<Dynamics<'a>, DynamicsError> {
        let point = OperatingPoint::from_equilibrium(problem, eq);
        Self::at_point(problem, &point, inertia, options)
    }

    /// The tethered model of `problem` about `point` (which must be an
    /// equilibrium of the model with these options).
    pub fn at_point(
        problem: &'a Problem,
        point: &OperatingPoint,
        inertia: &InertiaInput,
        options: &DynamicsOptions,
    ) -> Result<Dynamics<'a>, DynamicsError> {
        let inertia = resolve_inertia(problem, inertia).map_err(DynamicsError::Input)?;
        let c_a = options.balloon_added_mass_coefficient;
        if !(c_a.is_finite() && c_a >= 0.0) {
            return Err(InvalidDynamicsInput::new(
                DynamicsInput::BalloonAddedMassCoefficient,
                format!("must be a non-negative number, got {c_a}"),
            )
            .into());
        }
        let body = rigid_body(&problem.aero, &inertia, problem.sail.tether_point_m)?;
        let rho_b = crate::atmosphere::us76(point.balloon_altitude_m)?.density_kg_m3;
        let balloon = match options.balloon {
            BalloonMotion::Free => Some(BalloonBody {
                mass_kg: point.balloon_mass_kg,
                inertial_mass_kg: point.balloon_mass_kg + c_a * rho_b * problem.balloon.volume_m3,
                volume_m3: problem.balloon.volume_m3,
                drag_coefficient: problem.balloon.drag_coefficient,
            }),
            BalloonMotion::Fixed => None,
        };
        let mut u0 = point.tether_direction;
        let mut length_m = point.tether_length_m;
        let cable = match (&problem.cable, &point.cable) {
            (Some(c), Some(trim)) if !c.is_ideal() => {
                let line = cable::LineAtTrim {
                    cable: c,
                    length_m: problem.tether_length_m,
                    bottom_altitude_m: trim.attachment_altitude_m,
                    bottom_tension_n: trim.pull_on_sail_n,
                    ground_velocity_mps: point.frame_velocity_mps,
                    wind: &problem.wind,
                    gravity: &problem.gravity,
                };
                let law = line.law()?;
                // The model's direction runs from the balloon to the attachment.
                u0 = -law.chord0_m.normalize();
                length_m = law.chord0_m.norm();
                Some(Box::new(law))
            }
            _ => None,
        };
        let wind = Vec3::new(point.wind_direction.x, point.wind_direction.y, 0.0);
        let along = (wind - u0 * wind.dot(&u0))
            .try_normalize(1e-9)
            .or_else(|| (Vec3::x() - u0 * u0.x).try_normalize(1e-9))
            .unwrap_or_else(Vec3::y);
        let tether = Tether {
            length_m,
            balloon,
            balloon_altitude_m: point.balloon_altitude_m,
            direction0: u0,
            along_wind: along,
            across_wind: u0.cross(&along),
            cable,
        };
        let model = Model {
            aero: &problem.aero,
            rates: options.rate_derivatives,
            sail: body,
            wind: Some(&problem.wind),
            air: Air::Standard(problem.gravity),
            elevator_rad: point.elevator_rad,
            switches: options.forces,
            frame_velocity_mps: point.frame_velocity_mps,
            body_to_enu0: point.body_to_enu,
            config: Configuration::Tethered(tether),
        };
        Self::checked(model, inertia)
    }

    fn checked(model: Model<'a>, inertia: Inertia) -> Result<Dynamics<'a>, DynamicsError> {
        let x0 = DVector::zeros(model.state_count());
        let (dx, _) = model.derivative(&x0, Vec3::zeros())?;
        let residual = model.residual_acceleration(&dx);
        if residual > TRIM_TOLERANCE * model.acceleration_scale() {
            return Err(DynamicsError::NotAnEquilibrium {
                residual_mps2: residual,
            });
        }
        Ok(Dynamics {
            model,
            inertia,
            trim_residual_mps2: residual,
        })
    }

    /// The modes about the trim.
    pub fn modes(&self) -> Result<Modes, DynamicsError> {
        let x0 = DVector::zeros(self.model.state_count());
        let a = linear::state_matrix(&self.model, &x0)?;
        let modes = linear::modes(&self.model, &a)?;
        let dynamically_stable = modes
            .iter()
            .filter(|m| !m.neutral)
            .all(|m| m.eigenvalue_per_s.re < 0.0);
        let least_damped = modes
            .iter()
            .enumerate()
            .filter(|(_, m)| !m.neutral)
            .min_by(|a, b| a.1.damping_ratio.total_cmp(&b.1.damping_ratio))
            .map(|(i, _)| i);
        let names = self.model.state_names();
        Ok(Modes {
            modes,
            dynamically_stable,
            least_damped,
            state_names: names.iter().map(|n| n.0).collect(),
            state_units: names.iter().map(|n| n.1).collect(),
            state_matrix: a,
            active_states: self.model.active_states(),
            inertia: self.inertia.clone(),
            cable_axial_stiffness_n_m: match &self.model.config {
                Configuration::Tethered(t) => t.cable.as_ref().map(|c| c.axial_stiffness_n_m()),
                Configuration::Free(_) => None,
            },
            trim_residual_mps2: self.trim_residual_mps2,
        })
    }

    /// The state derivative at `x` (offsets from the trim) under a uniform
    /// gust, and the outputs there.
    pub fn derivative(
        &self,
        x: &[f64],
        gust_mps: Vec3,
    ) -> Result<(Vec<f64>, Outputs), DynamicsError> {
        if x.len() != self.model.state_count() {
            return Err(DynamicsError::StateLength {
                given: x.len(),
                expected: self.model.state_count(),
            });
        }
        let (dx, out) = self
            .model
            .derivative(&DVector::from_column_slice(x), gust_mps)?;
        Ok((dx.iter().copied().collect(), out))
    }

    /// The nonlinear response from the trim plus `input.perturbation`.
    pub fn simulate(&self, input: &SimulationInput) -> Result<Trajectory, DynamicsError> {
        let n = self.model.state_count();
        let names = self.model.state_names();
        let x0 = match &input.perturbation {
            Perturbation::None => DVector::zeros(n),
            Perturbation::States(list) => {
                let mut x = DVector::zeros(n);
                for (name, value) in list {
                    let state = || DynamicsInput::PerturbationState(name.clone());
                    let i = names.iter().position(|s| s.0 == name).ok_or_else(|| {
                        InvalidDynamicsInput::new(
                            state(),
                            format!(
                                "no state named \"{name}\"; the states are: {}",
                                names.iter().map(|s| s.0).collect::<Vec<_>>().join(", ")
                            ),
                        )
                    })?;
                    if !value.is_finite() {
                        return Err(InvalidDynamicsInput::new(state(), "must be finite").into());
                    }
                    x[i] = *value;
                }
                x
            }
            Perturbation::Mode {
                mode,
                amplitude_rad,
            } => {
                let modes = self.modes()?;
                let m = modes.modes.get(*mode).ok_or_else(|| {
                    InvalidDynamicsInput::new(
                        DynamicsInput::PerturbationMode,
                        format!("there are {} modes, got index {mode}", modes.modes.len()),
                    )
                })?;
                mode_perturbation(m, names, *amplitude_rad)?
            }
        };
        simulate::integrate(&self.model, x0, input)
    }

    pub fn inertia(&self) -> &Inertia {
        &self.inertia
    }

    /// The model's states as (name, unit), in the order of the state vector.
    pub fn state_names(&self) -> &'static [(&'static str, &'static str)] {
        self.model.state_names()
    }
}

/// The real part of a mode's eigenvector scaled to `amplitude_rad` on its
/// largest angle.
pub fn mode_perturbation(
    mode: &Mode,
    names: &[(&str, &str)],
    amplitude_rad: f64,
) -> Result<DVector<f64>, DynamicsError> {
    if !amplitude_rad.is_finite() {
        return Err(InvalidDynamicsInput::new(
            DynamicsInput::PerturbationAmplitude,
            "must be finite",
        )
        .into());
    }
    let re: Vec<f64> = mode.eigenvector.iter().map(|c| c.re).collect();
    let largest = names
        .iter()
        .zip(&re)
        .filter(|((_, unit), _)| *unit == "rad")
        .map(|(_, v)| v.abs())
        .fold(0.0, f64::max);
    if largest <= 0.0 {
        return Err(InvalidDynamicsInput::new(
            DynamicsInput::PerturbationMode,
            "the mode moves no angle",
        )
        .into());
    }
    Ok(DVector::from_vec(re) * (amplitude_rad / largest))
}

/// The modes of `problem` about `eq` (see [`Dynamics`]).
pub fn modes(
    problem: &Problem,
    eq: &Equilibrium,
    inertia: &InertiaInput,
    options: &DynamicsOptions,
) -> Result<Modes, DynamicsError> {
    Dynamics::new(problem, eq, inertia, options)?.modes()
}

/// The nonlinear response of `problem` about `eq` (see [`Dynamics::simulate`]).
pub fn simulate(
    problem: &Problem,
    eq: &Equilibrium,
    inertia: &InertiaInput,
    options: &DynamicsOptions,
    input: &SimulationInput,
) -> Result<Trajectory, DynamicsError> {
    Dynamics::new(problem, eq, inertia, options)?.simulate(input)
}

/// Steady level flight of the sail alone, in still air of constant density
/// and gravity (AVL's eigenmode assumptions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeFlightCondition {
    pub airspeed_mps: f64,
    pub density_kg_m3: f64,
    pub gravity_mps2: f64,
    /// Altitude reported in the outputs, m (density and gravity are held).
    pub altitude_m: f64,
}

impl FreeFlightCondition {
    /// Checks that the airspeed, density and gravity are positive numbers.
    pub fn check(&self) -> Result<(), InvalidDynamicsInput> {
        for (value, input) in [
            (self.airspeed_mps, DynamicsInput::FreeFlightAirspeed),
            (self.density_kg_m3, DynamicsInput::FreeFlightDensity),
            (self.gravity_mps2, DynamicsInput::FreeFlightGravity),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(InvalidDynamicsInput::new(
                    input,
                    format!("must be a positive number, got {value}"),
                ));
            }
        }
        Ok(())
    }
}

/// Free-flight modes and the trim they are about.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeFlightModes {
    pub modes: Modes,
    pub alpha_rad: f64,
    pub elevator_rad: f64,
    /// The constant body-axis force that stands in for thrust (= −residual), N.
    pub thrust_body_n: Vec3,
}

/// Trims the sail (mass and CM from `inertia`, elevator control `elevator`
/// of the lattice) in level flight toward the east with wings level, lift =
/// weight and zero pitching moment about the CM, and returns its modes.
pub fn free_flight_modes(
    aero: &SailAero,
    inertia: &Inertia,
    condition: &FreeFlightCondition,
    options: &DynamicsOptions,
) -> Result<FreeFlightModes, DynamicsError> {
    condition.check()?;
    inertia.validate()?;
    let body = rigid_body(aero, inertia, inertia.center_of_mass_m)?;
    let attitude = |alpha: f64| {
        let (sa, ca) = alpha.sin_cos();
        Rotation::from_matrix_unchecked(Matrix3::from_columns(&[
            Vec3::new(ca, 0.0, sa),
            Vec3::y(),
            Vec3::new(-sa, 0.0, ca),
        ]))
    };
    let build = |alpha: f64, elevator: f64, force: Vec3, moment: Vec3| Model {
        aero,
        rates: options.rate_derivatives,
        sail: body.clone(),
        wind: None,
        air: Air::Constant {
            density_kg_m3: condition.density_kg_m3,
            gravity_mps2: condition.gravity_mps2,
        },
        elevator_rad: elevator,
        switches: options.forces,
        frame_velocity_mps: Vec2::new(condition.airspeed_mps, 0.0),
        body_to_enu0: attitude(alpha),
        config: Configuration::Free(FreeFlight {
            altitude_m: condition.altitude_m,
            force_body_n: force,
            moment_body_nm: moment,
        }),
    };
    // Residuals: vertical acceleration and pitch acceleration (body y).
    let residual = |alpha: f64, elevator: f64| -> Result<(f64, f64, DVector<f64>), DynamicsError> {
        let m = build(alpha, elevator, Vec3::zeros(), Vec3::zeros());
        let (dx, _) = m.derivative(&DVector::zeros(12), Vec3::zeros())?;
        Ok((dx[5], dx[10], dx))
    };
    let (mut alpha, mut elevator) = (0.05, 0.0);
    let h = 1e-6;
    let mut converged = false;
    let mut last = f64::INFINITY;
    for _ in 0..30 {
        let (fz, fm, _) = residual(alpha, elevator)?;
        last = fz.abs() / condition.gravity_mps2 + fm.abs();
        if last < 1e-13 {
            converged = true;
            break;
        }
        let (za, ma, _) = residual(alpha + h, elevator)?;
        let (zd, md, _) = residual(alpha, elevator + h)?;
        let j = nalgebra::Matrix2::new((za - fz) / h, (zd - fz) / h, (ma - fm) / h, (md - fm) / h);
        let step = j
            .try_inverse()
            .ok_or(DynamicsError::TrimFailed { residual: last })?
            * nalgebra::Vector2::new(fz, fm);
        alpha -= step.x;
        elevator -= step.y;
    }
    if !converged {
        return Err(DynamicsError::TrimFailed { residual: last });
    }
    // The remaining residual (drag, mainly) is cancelled by a constant
    // body-axis force and moment, as AVL's eigenmode analysis implicitly does.
    let (_, _, dx) = residual(alpha, elevator)?;
    let r = attitude(alpha);
    let force = r.inverse() * (-Vec3::new(dx[3], dx[4], dx[5]) * inertia.mass_kg);
    let moment = -(body.inertia_body * Vec3::new(dx[9], dx[10], dx[11]));
    let model = build(alpha, elevator, force, moment);
    let dynamics = Dynamics::checked(model, inertia.clone())?;
    Ok(FreeFlightModes {
        modes: dynamics.modes()?,
        alpha_rad: alpha,
        elevator_rad: elevator,
        thrust_body_n: force,
    })
}
