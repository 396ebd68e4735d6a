//! Every rule a [`Problem`] must satisfy before it is solved, in one place.
//! The edge converts its wire types into physics types without checking
//! them and then asks [`Problem::validate`] (or [`Inputs::validate`], which
//! needs no lattice, to refuse a bad request before meshing it); each broken
//! rule names its [`Input`].

use super::input::{Input, InvalidInput, Issues};
use super::{BalloonMass, BalloonSpec, ControlMode, DerivativeModel, Problem, SailAero, SailBody};
use crate::atmosphere::{GravityModel, MAX_ALTITUDE_M, us76};
use crate::check;
use crate::tether::Cable;
use crate::vector::is_finite;
use crate::wind::WindProfile;

/// Largest elevator limit accepted, rad (45°: beyond that a plain flap is no longer one).
pub const MAX_ELEVATOR_LIMIT_RAD: f64 = std::f64::consts::FRAC_PI_4;
/// Largest angle of attack a setting may ask for, rad (±30°).
pub const MAX_ALPHA_RAD: f64 = std::f64::consts::FRAC_PI_6;
/// Longest tether, m: it must fit in the 86 km atmosphere.
pub const MAX_TETHER_LENGTH_M: f64 = 80_000.0;
/// Thickest line, m, and heaviest, kg/m, that is still a balloon tether.
pub const MAX_TETHER_DIAMETER_M: f64 = 0.1;
pub const MAX_TETHER_DENSITY_KG_M: f64 = 1.0;
/// RK4 steps of a cable march.
pub const TETHER_STEPS: std::ops::RangeInclusive<usize> = 10..=5000;

/// Everything of a problem but its aerodynamics: what can be checked before
/// a lattice is meshed and factored.
#[derive(Debug, Clone)]
pub struct Inputs {
    pub sail: SailBody,
    pub balloon: BalloonSpec,
    pub tether_length_m: f64,
    pub cable: Option<Cable>,
    pub wind: WindProfile,
    pub control: ControlMode,
    pub gravity: GravityModel,
}

/// The parts of a problem the rules read (borrowed from a [`Problem`] or
/// from [`Inputs`]).
struct Parts<'a> {
    sail: &'a SailBody,
    balloon: &'a BalloonSpec,
    tether_length_m: f64,
    cable: Option<&'a Cable>,
    control: ControlMode,
    gravity: &'a GravityModel,
}

impl Inputs {
    /// The rules that need no aerodynamics.
    pub fn validate(&self) -> Result<(), InvalidInput> {
        let mut issues = Issues::default();
        self.parts().check(&mut issues);
        issues.finish()
    }

    fn parts(&self) -> Parts<'_> {
        Parts {
            sail: &self.sail,
            balloon: &self.balloon,
            tether_length_m: self.tether_length_m,
            cable: self.cable.as_ref(),
            control: self.control,
            gravity: &self.gravity,
        }
    }
}

impl Problem {
    /// A problem of `inputs` flown with `aero`, if it satisfies every rule.
    pub fn new(inputs: Inputs, aero: SailAero) -> Result<Problem, InvalidInput> {
        let problem = Problem {
            sail: inputs.sail,
            aero,
            balloon: inputs.balloon,
            tether_length_m: inputs.tether_length_m,
            cable: inputs.cable.filter(|c| !c.is_ideal()),
            wind: inputs.wind,
            control: inputs.control,
            gravity: inputs.gravity,
        };
        problem.validate()?;
        Ok(problem)
    }

    /// Checks every rule the solver relies on (cheap: no solve).
    pub fn validate(&self) -> Result<(), InvalidInput> {
        let mut issues = Issues::default();
        let parts = Parts {
            sail: &self.sail,
            balloon: &self.balloon,
            tether_length_m: self.tether_length_m,
            cable: self.cable.as_ref(),
            control: self.control,
            gravity: &self.gravity,
        };
        parts.check(&mut issues);
        if let SailAero::Derivatives(d) = &self.aero {
            d.check(&mut issues);
        }
        let setting = matches!(
            self.control,
            ControlMode::Alpha(_) | ControlMode::LiftCoefficient(_)
        );
        if setting && !self.aero.has_elevator() {
            issues.push(
                Input::ControlMode,
                "a sail without an elevator trims itself: use the `elevator` mode with value 0",
            );
        }
        issues.finish()
    }
}

impl Parts<'_> {
    fn check(&self, issues: &mut Issues) {
        let s = self.sail;
        issues.check(Input::SailMass, check::positive(s.mass_kg));
        issues.check(Input::SailClMax, check::positive(s.cl_max));
        issues.check(Input::SailSectionClMax, check::positive(s.section_cl_max));
        if check::above_at_most(s.elevator_limit_rad, 0.0, MAX_ELEVATOR_LIMIT_RAD).is_err() {
            issues.push(
                Input::SailElevatorLimit,
                format!(
                    "must be within (0, 45] degrees, got {}",
                    s.elevator_limit_rad.to_degrees()
                ),
            );
        }
        let mut points_finite = true;
        for (input, p) in [
            (Input::SailCenterOfMass, s.center_of_mass_m),
            (Input::SailTetherPoint, s.tether_point_m),
        ] {
            if !is_finite(&p) {
                issues.push(input, "must be finite");
                points_finite = false;
            }
        }
        if points_finite && (s.center_of_mass_m - s.tether_point_m).norm() < 1e-6 {
            issues.push(
                Input::SailCenterOfMass,
                "must differ from the tether point: a sail hung at its centre of mass has no attitude",
            );
        }
        self.check_balloon(issues);
        self.check_tether(issues);
        self.check_gravity(issues);
        self.check_control(issues);
        if issues.0.is_empty() {
            self.check_float(issues);
        }
    }

    fn check_balloon(&self, issues: &mut Issues) {
        let b = self.balloon;
        issues.check(Input::BalloonSize, check::positive(b.volume_m3));
        issues.check(
            Input::BalloonDragCoefficient,
            check::positive(b.drag_coefficient),
        );
        match b.mass {
            BalloonMass::Given(m) => issues.check(Input::BalloonMass, check::positive(m)),
            BalloonMass::FloatAltitude(h) => {
                if let Err(e) = us76(h) {
                    issues.push(Input::BalloonFloatAltitude, e.to_string());
                } else if h - self.tether_length_m < 0.0 && self.tether_length_m.is_finite() {
                    issues.push(
                        Input::BalloonFloatAltitude,
                        format!(
                            "the sail would hang {:.0} m below sea level on a {:.0} m tether",
                            self.tether_length_m - h,
                            self.tether_length_m
                        ),
                    );
                }
            }
        }
    }

    fn check_tether(&self, issues: &mut Issues) {
        issues.check(Input::TetherLength, check::positive(self.tether_length_m));
        if self.tether_length_m.is_finite() && self.tether_length_m > MAX_TETHER_LENGTH_M {
            issues.push(
                Input::TetherLength,
                "must be shorter than the 86 km atmosphere",
            );
        }
        let Some(c) = self.cable else { return };
        for (input, v) in [
            (Input::TetherLinearDensity, c.linear_density_kg_m),
            (Input::TetherDiameter, c.diameter_m),
            (Input::TetherNormalDrag, c.normal_drag_coefficient),
            (Input::TetherTangentialDrag, c.tangential_drag_coefficient),
        ] {
            issues.check(input, check::non_negative(v));
        }
        if c.diameter_m > MAX_TETHER_DIAMETER_M {
            issues.push(
                Input::TetherDiameter,
                "a line over 0.1 m thick is not a balloon tether",
            );
        }
        if c.linear_density_kg_m > MAX_TETHER_DENSITY_KG_M {
            issues.push(
                Input::TetherLinearDensity,
                "a line over 1 kg/m is not a balloon tether",
            );
        }
        if !TETHER_STEPS.contains(&c.steps) {
            issues.push(
                Input::TetherSteps,
                format!("must be within 10–5000, got {}", c.steps),
            );
        }
    }

    fn check_gravity(&self, issues: &mut Issues) {
        let g = self.gravity;
        issues.check(
            Input::GravitationalConstant,
            check::positive(g.gravitational_constant),
        );
        issues.check(Input::EarthMass, check::positive(g.earth_mass_kg));
        issues.check(Input::EarthRadius, check::positive(g.earth_radius_m));
    }

    fn check_control(&self, issues: &mut Issues) {
        let s = self.sail;
        let value = match self.control {
            ControlMode::Alpha(a) => a,
            ControlMode::LiftCoefficient(c) => c,
            ControlMode::Elevator(d) => d,
        };
        if !value.is_finite() {
            issues.push(Input::ControlValue, "must be a finite number");
            return;
        }
        match self.control {
            ControlMode::Alpha(a) if a.abs() > MAX_ALPHA_RAD => issues.push(
                Input::ControlValue,
                format!(
                    "an angle of attack within ±30° is expected, got {:.3}°",
                    a.to_degrees()
                ),
            ),
            ControlMode::LiftCoefficient(c) if c > s.cl_max || c < -s.cl_max => issues.push(
                Input::ControlValue,
                format!(
                    "CL = {c} is unreachable: beyond the sail's CL_max of ±{}",
                    s.cl_max
                ),
            ),
            ControlMode::Elevator(d) if d.abs() > s.elevator_limit_rad => issues.push(
                Input::ControlValue,
                format!(
                    "an elevator deflection within the limit of ±{:.2}° is expected, got {:.3}°",
                    s.elevator_limit_rad.to_degrees(),
                    d.to_degrees()
                ),
            ),
            _ => {}
        }
    }

    /// The balloon must float somewhere in the atmosphere with the sail
    /// hanging from it: a balloon too small (or too heavy, or too light) is
    /// an input error, not a failed solve.
    fn check_float(&self, issues: &mut Issues) {
        let g = self.gravity;
        let b = self.balloon;
        let sail = self.sail;
        let hang = (sail.center_of_mass_m - sail.tether_point_m).norm();
        match b.mass {
            BalloonMass::FloatAltitude(h) => {
                let load = sail.mass_kg * g.gravity_mps2(h - self.tether_length_m - hang);
                let Ok(air) = us76(h) else { return };
                let m = air.density_kg_m3 * b.volume_m3 - load / g.gravity_mps2(h);
                if m <= 0.0 {
                    issues.push(
                        Input::BalloonSize,
                        format!(
                            "a balloon of {:.0} m³ displaces {:.1} kg of air at {h:.0} m: it cannot carry the {:.1} kg sail there",
                            b.volume_m3,
                            air.density_kg_m3 * b.volume_m3,
                            sail.mass_kg
                        ),
                    );
                }
            }
            BalloonMass::Given(m) => {
                let weight = sail.mass_kg * g.gravity_mps2(self.tether_length_m.max(0.0));
                let net = |h: f64| {
                    us76(h)
                        .map(|a| (a.density_kg_m3 * b.volume_m3 - m) * g.gravity_mps2(h) - weight)
                };
                let low = self.tether_length_m.min(MAX_ALTITUDE_M);
                if net(low).is_ok_and(|n| n < 0.0) {
                    issues.push(
                        Input::BalloonSize,
                        format!(
                            "a balloon of {:.0} m³ and {m} kg sinks with the sail even at {low:.0} m, where the sail would touch the ground",
                            b.volume_m3
                        ),
                    );
                } else if net(MAX_ALTITUDE_M).is_ok_and(|n| n > 0.0) {
                    issues.push(
                        Input::BalloonMass,
                        format!(
                            "a balloon of {:.0} m³ and {m} kg would rise above 86 km, the top of the standard atmosphere",
                            b.volume_m3
                        ),
                    );
                }
            }
        }
    }
}

impl DerivativeModel {
    /// The derivative model's own rules: positive reference quantities, a
    /// positive lift slope (a sail that gains no lift with α cannot be
    /// trimmed by it), every coefficient finite.
    pub(crate) fn check(&self, issues: &mut Issues) {
        issues.check(
            Input::Derivative("reference_area_m2"),
            check::positive(self.area_m2),
        );
        issues.check(
            Input::Derivative("reference_chord_m"),
            check::positive(self.chord_m),
        );
        issues.check(
            Input::Derivative("reference_span_m"),
            check::positive(self.span_m),
        );
        for (name, v) in self.coefficients() {
            issues.check(Input::Derivative(name), check::finite(v));
        }
        for (name, point) in [
            ("moment_reference_m", self.moment_reference_m),
            ("center_of_mass_m", self.center_of_mass_m),
        ] {
            if !point.iter().all(|v| v.is_finite()) {
                issues.push(Input::Derivative(name), "must be finite coordinates");
            }
        }
        if self.cl_alpha.is_finite() && self.cl_alpha <= 0.0 {
            issues.push(
                Input::Derivative("CL_alpha_per_rad"),
                format!(
                    "must be a positive lift slope, got {}: a sail whose lift does not grow with α has no trim",
                    self.cl_alpha
                ),
            );
        }
    }

    /// Every coefficient with its name on the wire.
    fn coefficients(&self) -> [(&'static str, f64); 23] {
        [
            ("CL0", self.cl0),
            ("CL_alpha_per_rad", self.cl_alpha),
            ("CL_beta_per_rad", self.cl_beta),
            ("CL_elevator_per_rad", self.cl_de),
            ("CD0", self.cd0),
            ("k", self.k),
            ("CD_elevator2_per_rad2", self.cd_de2),
            ("CY0", self.cy0),
            ("CY_alpha_per_rad", self.cy_alpha),
            ("CY_beta_per_rad", self.cy_beta),
            ("CY_elevator_per_rad", self.cy_de),
            ("Cl0", self.roll0),
            ("Cl_alpha_per_rad", self.roll_alpha),
            ("Cl_beta_per_rad", self.roll_beta),
            ("Cl_elevator_per_rad", self.roll_de),
            ("Cm0", self.pitch0),
            ("Cm_alpha_per_rad", self.pitch_alpha),
            ("Cm_beta_per_rad", self.pitch_beta),
            ("Cm_elevator_per_rad", self.pitch_de),
            ("Cn0", self.yaw0),
            ("Cn_alpha_per_rad", self.yaw_alpha),
            ("Cn_beta_per_rad", self.yaw_beta),
            ("Cn_elevator_per_rad", self.yaw_de),
        ]
    }
}
