//! sailtrim-physics: the pure physics of sails that guide high-altitude
//! balloons — US 1976 atmosphere, lifting-surface geometry, and a
//! vortex-lattice method with exact stability and control derivatives.
//!
//! This crate does no I/O and knows nothing of HTTP, async runtimes or
//! serialisation: inputs are validated domain values, outputs plain structs,
//! errors typed enums. SI units throughout, angles in radians.

pub mod analysis;
pub mod atmosphere;
pub mod balloon;
pub mod budget;
pub mod check;
pub mod closed_form;
pub mod dynamics;
pub mod equilibrium;
pub mod frames;
pub mod geometry;
pub mod reference;
pub mod tether;
pub mod vector;
pub mod vlm;
pub mod wind;

pub use budget::{Budget, Stopped};
pub use vector::Vec3;
