//! Nonlinear time integration of the same equations the modes linearize:
//! classical fourth-order Runge–Kutta at a fixed step, from the trim plus a
//! perturbation (along a mode, or of named states), optionally under a
//! uniform gust (a wind increment, the same everywhere, varying in time).

use nalgebra::DVector;

use super::model::{Model, Outputs};
use super::{DynamicsError, DynamicsInput, InvalidDynamicsInput};
use crate::vector::Vec3;

/// One point of a gust profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GustSample {
    pub time_s: f64,
    /// Wind increment, east–north–up, m/s, added to the wind table everywhere.
    pub wind_mps: Vec3,
}

/// A gust: linear between samples in strictly increasing time, held at the
/// first sample's value before it and at the last's after it (end a gust
/// with a zero sample).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Gust {
    pub samples: Vec<GustSample>,
}

impl Gust {
    /// The increment at `t`, m/s.
    pub fn at(&self, t: f64) -> Vec3 {
        let s = &self.samples;
        match s.len() {
            0 => Vec3::zeros(),
            _ if t <= s[0].time_s => s[0].wind_mps,
            _ if t >= s[s.len() - 1].time_s => s[s.len() - 1].wind_mps,
            _ => {
                let k = s.windows(2).position(|w| t <= w[1].time_s).unwrap_or(0);
                let (a, b) = (&s[k], &s[k + 1]);
                let f = (t - a.time_s) / (b.time_s - a.time_s);
                a.wind_mps + (b.wind_mps - a.wind_mps) * f
            }
        }
    }

    fn validate(&self) -> Result<(), InvalidDynamicsInput> {
        for (i, s) in self.samples.iter().enumerate() {
            if !s.time_s.is_finite() || !crate::vector::is_finite(&s.wind_mps) {
                return Err(InvalidDynamicsInput::new(
                    DynamicsInput::GustSample(i),
                    "must be finite",
                ));
            }
            if i > 0 && s.time_s <= self.samples[i - 1].time_s {
                return Err(InvalidDynamicsInput::new(
                    DynamicsInput::GustSample(i),
                    "times must increase strictly",
                ));
            }
        }
        Ok(())
    }
}

/// Where the simulation starts.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Perturbation {
    /// At the trim (a gust then drives it).
    #[default]
    None,
    /// Along mode `mode` (an index into [`super::Modes::modes`]): the real
    /// part of its eigenvector, scaled so that its largest angle (tether or
    /// attitude) is `amplitude_rad`.
    Mode { mode: usize, amplitude_rad: f64 },
    /// Offsets of named states (see [`super::Modes::state_names`]), in their units.
    States(Vec<(String, f64)>),
}

/// What to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationInput {
    pub duration_s: f64,
    pub time_step_s: f64,
    /// Interval between recorded samples (rounded to whole steps), s.
    pub output_interval_s: f64,
    pub perturbation: Perturbation,
    pub gust: Gust,
    /// Cap on the number of steps (blocking work cannot be cancelled from outside).
    pub max_steps: usize,
    /// The request's budget, checked every 100 steps: once spent the run
    /// stops with [`DynamicsError::Stopped`].
    pub budget: crate::budget::Budget,
}

impl Default for SimulationInput {
    fn default() -> Self {
        SimulationInput {
            duration_s: 60.0,
            time_step_s: 0.01,
            output_interval_s: 0.1,
            perturbation: Perturbation::None,
            gust: Gust::default(),
            max_steps: 2_000_000,
            budget: crate::budget::Budget::unlimited(),
        }
    }
}

/// One recorded instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub time_s: f64,
    /// The state, offsets from the trim in the units of [`Trajectory::state_units`].
    pub state: Vec<f64>,
    pub outputs: Outputs,
}

/// States over time.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub state_names: Vec<&'static str>,
    pub state_units: Vec<&'static str>,
    pub samples: Vec<Sample>,
    pub steps: usize,
    pub time_step_s: f64,
}

impl SimulationInput {
    /// Checks the times, the step count against its cap and the gust (the
    /// perturbation's state names are checked against the model when it runs).
    pub fn check(&self) -> Result<(), InvalidDynamicsInput> {
        let bad = |input, reason: &str| Err(InvalidDynamicsInput::new(input, reason));
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return bad(
                DynamicsInput::SimulationDuration,
                "must be a positive number",
            );
        }
        if !(self.time_step_s.is_finite() && self.time_step_s > 0.0) {
            return bad(
                DynamicsInput::SimulationTimeStep,
                "must be a positive number",
            );
        }
        if !(self.output_interval_s.is_finite() && self.output_interval_s > 0.0) {
            return bad(
                DynamicsInput::SimulationOutputInterval,
                "must be a positive number",
            );
        }
        let steps = (self.duration_s / self.time_step_s).ceil();
        if steps > self.max_steps as f64 {
            return Err(InvalidDynamicsInput::new(
                DynamicsInput::SimulationTimeStep,
                format!(
                    "{steps:.0} steps exceed the cap of {}: a longer step or a shorter duration",
                    self.max_steps
                ),
            ));
        }
        self.gust.validate()
    }
}

/// Integrates `model` from `x0` (offsets from the trim).
pub(crate) fn integrate(
    model: &Model,
    x0: DVector<f64>,
    input: &SimulationInput,
) -> Result<Trajectory, DynamicsError> {
    input.check()?;
    let h = input.time_step_s;
    let steps = (input.duration_s / h).ceil() as usize;
    let every = ((input.output_interval_s / h).round() as usize).max(1);
    let names = model.state_names();
    let mut samples = Vec::with_capacity(steps / every + 2);
    let mut x = x0;
    let mut t = 0.0;
    let f = |t: f64, x: &DVector<f64>| model.derivative(x, input.gust.at(t));
    for k in 0..=steps {
        let (k1, outputs) = f(t, &x).map_err(|e| at_time(e, t))?;
        if k % every == 0 || k == steps {
            samples.push(Sample {
                time_s: t,
                state: x.iter().copied().collect(),
                outputs,
            });
        }
        if k == steps {
            break;
        }
        if k % 100 == 0 {
            input
                .budget
                .check()
                .map_err(|reason| DynamicsError::Stopped { reason, time_s: t })?;
        }
        let (k2, _) = f(t + 0.5 * h, &(&x + &k1 * (0.5 * h))).map_err(|e| at_time(e, t))?;
        let (k3, _) = f(t + 0.5 * h, &(&x + &k2 * (0.5 * h))).map_err(|e| at_time(e, t))?;
        let (k4, _) = f(t + h, &(&x + &k3 * h)).map_err(|e| at_time(e, t))?;
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        t = (k + 1) as f64 * h;
    }
    Ok(Trajectory {
        state_names: names.iter().map(|n| n.0).collect(),
        state_units: names.iter().map(|n| n.1).collect(),
        samples,
        steps,
        time_step_s: h,
    })
}

fn at_time(e: DynamicsError, t: f64) -> DynamicsError {
    match e {
        DynamicsError::LeftChart { chart, .. } => DynamicsError::LeftChart {
            chart,
            time_s: Some(t),
        },
        other => other,
    }
}
