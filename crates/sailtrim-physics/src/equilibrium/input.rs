//! Where an input of a problem lives and what is wrong with it. The
//! physics owns every rule a problem must satisfy and names the input that
//! breaks it (an [`Input`]); the edge turns that name into its own address
//! (a JSON pointer, a command-line flag). Validation collects every broken
//! rule it can find before it stops, so a caller sees them all at once.

use std::fmt;

use crate::check::OutOfRange;

/// One input of a [`Problem`](super::Problem).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Input {
    SailMass,
    SailCenterOfMass,
    SailTetherPoint,
    SailClMax,
    SailSectionClMax,
    SailElevatorLimit,
    /// The name of the control that the equilibrium moves.
    SailElevatorControl,
    /// A fixed deflection of the named control.
    SailFixedControl(String),
    BalloonMass,
    BalloonFloatAltitude,
    /// The balloon's size (its volume, or the radius it was given by).
    BalloonSize,
    BalloonDragCoefficient,
    TetherLength,
    TetherLinearDensity,
    TetherDiameter,
    TetherNormalDrag,
    TetherTangentialDrag,
    TetherSteps,
    /// The whole wind table (its size).
    Wind,
    /// One field (`altitude_m`, `east_mps`, `north_mps`) of row `row`, or
    /// the whole row (`field` empty).
    WindRow {
        row: usize,
        field: &'static str,
    },
    ControlMode,
    ControlValue,
    /// A coefficient of the derivative model, by its name on the wire.
    Derivative(&'static str),
    GravitationalConstant,
    EarthMass,
    EarthRadius,
    Mach,
    SolverMaxIterations,
    SolverTolerance,
    SolverContinuationSteps,
}

impl fmt::Display for Input {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Input::SailFixedControl(name) => write!(f, "fixed deflection of \"{name}\""),
            Input::WindRow { row, field: "" } => write!(f, "wind row {row}"),
            Input::WindRow { row, field } => write!(f, "wind row {row} {field}"),
            Input::Derivative(name) => write!(f, "derivative {name}"),
            other => write!(f, "{other:?}"),
        }
    }
}

/// One broken rule: where, and what was expected.
#[derive(Debug, Clone, PartialEq)]
pub struct Issue {
    pub input: Input,
    pub message: String,
}

impl Issue {
    pub fn new(input: Input, message: impl Into<String>) -> Issue {
        Issue {
            input,
            message: message.into(),
        }
    }
}

/// Every broken rule of a problem (never empty).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", display(.issues))]
pub struct InvalidInput {
    pub issues: Vec<Issue>,
}

fn display(issues: &[Issue]) -> String {
    issues
        .iter()
        .map(|i| format!("{}: {}", i.input, i.message))
        .collect::<Vec<_>>()
        .join("; ")
}

impl InvalidInput {
    pub fn one(input: Input, message: impl Into<String>) -> InvalidInput {
        InvalidInput {
            issues: vec![Issue::new(input, message)],
        }
    }
}

/// Collects issues while a validation runs.
#[derive(Debug, Default)]
pub(crate) struct Issues(pub(crate) Vec<Issue>);

impl Issues {
    pub(crate) fn push(&mut self, input: Input, message: impl Into<String>) {
        self.0.push(Issue::new(input, message));
    }

    /// Records a failed [`crate::check`] against `input`.
    pub(crate) fn check(&mut self, input: Input, result: Result<f64, OutOfRange>) {
        if let Err(e) = result {
            self.push(input, e.to_string());
        }
    }

    pub(crate) fn finish(self) -> Result<(), InvalidInput> {
        if self.0.is_empty() {
            Ok(())
        } else {
            Err(InvalidInput { issues: self.0 })
        }
    }
}
