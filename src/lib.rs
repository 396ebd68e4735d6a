//! sailtrim: design analysis of the aerodynamic sails that guide
//! high-altitude balloons. This crate is the edge — wire format, built-in
//! reference design and command line — over the pure physics of
//! [`sailtrim_physics`].

pub mod api;
pub mod cli;
pub mod lattices;
pub mod plot;
pub mod reference;
pub mod run;
pub mod serve;
pub mod study;
pub mod sweep;
pub mod wire;
