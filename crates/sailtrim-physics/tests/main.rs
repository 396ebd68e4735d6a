//! The physics crate's integration tests, one binary with a module per
//! model; `common` builds the reference problem they share.

mod common;

mod atmosphere;
mod avl_import;
mod avl_modes;
mod closed_form;
mod dynamics;
mod equilibrium;
mod optimum;
mod vlm;
mod vlm_body;
mod vlm_budget;
