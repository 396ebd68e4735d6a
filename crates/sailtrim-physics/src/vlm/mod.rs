//! The vortex-lattice method: horseshoe vortices on the ¼-chord lines of a
//! [`Lattice`](crate::geometry::mesh::Lattice), flow tangency at the ¾-chord
//! points, forces by Kutta–Joukowski on the bound vortices, induced drag in
//! the Trefftz plane, and exact stability and control derivatives from the
//! unit solutions. AVL's slender bodies (`body.rs`) add their onset-set
//! sources and doublets to the flow tangency and their own force to the loads.
//!
//! Conventions (as AVL's, so that its numbers compare directly):
//! - geometry axes x aft, y right (spanwise), z up; the freestream in those
//!   axes is `V̂ = (cos α cos β, −sin β, sin α cos β)`;
//! - `CL` is the force along `(−sin α, 0, cos α)` (stability-axis lift),
//!   `CD` along `V̂`, `CY` along +y;
//! - `Cl, Cm, Cn` are moments about the reference point in body axes
//!   (x forward, y right, z down), normalised by `q·S·b`, `q·S·c`, `q·S·b`;
//! - body rates are stability-axis rates normalised as `p·b/2V`, `q·c/2V`,
//!   `r·b/2V`, turning about the reference point;
//! - control deflections in radians, positive by the right-hand rule about
//!   the hinge axis (see [`crate::geometry`]).

mod bilinear;
mod body;
mod dense;
mod evaluate;
pub mod kernel;
mod mirror;
mod parallel;
mod rows;
mod rows_v4;
mod system;

pub use dense::DenseMatrix;
pub use evaluate::{AeroResult, Coefficients, Derivatives, Sensitivity, StripLoad};
pub use system::{Budget, Lu, PhaseTimes, VlmSystem, assemble_influence_matrix};

/// A flow condition for the lattice.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Condition {
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Sideslip, rad.
    pub beta_rad: f64,
    /// Stability-axis roll rate `p·b/2V`.
    pub roll_rate: f64,
    /// Stability-axis pitch rate `q·c/2V`.
    pub pitch_rate: f64,
    /// Stability-axis yaw rate `r·b/2V`.
    pub yaw_rate: f64,
    /// Deflection of each lattice control (in [`Lattice::controls`](crate::geometry::mesh::Lattice::controls) order), rad.
    pub controls_rad: Vec<f64>,
}

/// Why the VLM could not produce an answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VlmError {
    #[error("Mach number {mach} is outside the Prandtl–Glauert range [0, 0.9)")]
    MachOutOfRange { mach: f64 },
    #[error(
        "the influence matrix is singular: panels coincide or a surface lies in another's wake"
    )]
    Singular,
    #[error("the condition gives {given} control deflections, the lattice has {expected}")]
    ControlCount { given: usize, expected: usize },
    #[error("{field} must be a finite number")]
    NotFinite { field: &'static str },
    #[error("no control named \"{name}\"; the lattice has: {available}")]
    UnknownControl { name: String, available: String },
    #[error(
        "trimming \"{control}\" to Cm = 0 did not converge (Cm = {residual} after {iterations} iterations)"
    )]
    TrimFailed {
        control: String,
        residual: f64,
        iterations: usize,
    },
    /// The budget ran out (deadline or cancellation) while the system was built.
    #[error("building the vortex-lattice system stopped: {0}")]
    Stopped(#[from] crate::budget::Stopped),
    #[error("the influence matrix needs {bytes} bytes, more memory than is available")]
    OutOfMemory { bytes: usize },
}

/// The lattice alone at one condition, as `/v1/aero` and `sailtrim vlm`
/// report it: the loads with every derivative, trimmed first when asked.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroAnalysis {
    /// The loads at the condition (with the trimmed deflection in its
    /// `condition`), with derivatives.
    pub result: AeroResult,
    pub derivatives: Derivatives,
    /// Neutral point x, geometry axes, m.
    pub neutral_point_x_m: f64,
}

/// Evaluates `system` at `condition`, first setting control `trim` so that
/// Cm = 0 about the reference point when given.
pub fn analyze(
    system: &VlmSystem,
    condition: &Condition,
    trim: Option<usize>,
) -> Result<AeroAnalysis, VlmError> {
    let mut result = match trim {
        Some(c) => system.trim_pitch(condition, c),
        None => system.evaluate_with_derivatives(condition),
    }?;
    // Both paths ask for derivatives; a result without them is a bug here.
    let derivatives = result.derivatives.take().ok_or(VlmError::Singular)?;
    let reference = &system.lattice().reference;
    Ok(AeroAnalysis {
        neutral_point_x_m: derivatives.neutral_point_x_m(reference.point_m.x, reference.chord_m),
        derivatives,
        result,
    })
}
